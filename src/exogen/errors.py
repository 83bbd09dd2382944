"""Errors exogen raises on purpose."""
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import numpy as np


class ScenarioError(ValueError):
    """A scenario file, override or parameter is wrong: the message says what and what is allowed.

    Always one line: any line break in the message (a value's repr) becomes a space.
    """

    def __init__(self, message: object) -> None:
        super().__init__(" ".join(str(message).split()))


class SimulationDiverged(RuntimeError):
    """The closed loop left the finite numbers: `t` and `state` where, `result` what was computed before (an
    exogen.Result, or None)."""

    def __init__(self, t: float, state: "np.ndarray", result: Any) -> None:
        self.t, self.state, self.result = t, state, result
        super().__init__(f"simulation diverged at t = {t:.6g} s: state = {[float(v) for v in state]}; "
                         f"{0 if result is None else len(result.t)} samples kept")


class UsageError(ValueError):
    """A request exogen cannot honour: the output folder, the memory, the cluster; the message says why."""


class ModelError(ScenarioError):
    """A model file is wrong, or its kernels could not be built or loaded: one line, saying what and how to mend
    it (a compiler failure names its log)."""


class ShortWindowWarning(RuntimeWarning):
    """A metric window has fewer than two samples (exogen.results.metrics.MIN_SAMPLES): its IAE, ISE and RMSE are NaN."""
