"""Fixed-step RK4 simulation of a scenario's closed loop (compiled: exogen._native), and its Result."""
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from . import sampled, schedule, stability
from .. import models
from ..errors import SimulationDiverged
from ..models.record import extended
from ..models.registry import native, shown
from ..scenario import assist, desired, wearer
from ..scenario.file import Scenario

if TYPE_CHECKING:                  # the optional extras, for type checkers only
    import pandas
    import xarray


@dataclass
class Result:
    """A simulated run: numpy arrays over n stored samples, and the scenario it ran.

    With J joints: t (n,); x (n, 2J) plant state [q1, q1dot, q2, q2dot, ...];
    x_ref (n, 2J) [q1_d, q1dot_d, ...]; xhat (n, 2J) HGO estimate [q1hat, q1dothat, ...] or None;
    tauhat (n, J) DO estimate in acceleration units (Minv tau_d) or None;
    tauhat_d (n, J) its torque-unit form M tauhat (eq. 17) or None; tau (n, J)
    applied torque; tau_d (n, J) disturbance torque the plant received;
    state (n, k) the whole closed-loop state.
    """

    t: np.ndarray
    x: np.ndarray
    x_ref: np.ndarray
    xhat: np.ndarray | None
    tauhat: np.ndarray | None
    tauhat_d: np.ndarray | None
    tau: np.ndarray
    tau_d: np.ndarray
    state: np.ndarray
    scenario: Scenario
    tau_w: np.ndarray | None = None
    schedule: dict | None = None

    @property
    def error(self) -> np.ndarray:
        """Tracking error q - q_d, (n, J)."""
        return self.x[:, 0::2] - self.x_ref[:, 0::2]

    def to_pandas(self) -> "pandas.DataFrame":
        """A pandas DataFrame indexed by t [s], one column per signal (q1, q1dot, q1_d, ..., tau1_d, then the
        rest of the closed-loop state: z1 or xi1, a sampled run's eta1; exogen.names); units in df.attrs["units"], the
        scenario's name, model_file, model and mode in df.attrs (docs/results.md). Needs exogen[pandas]."""
        from ..results.tables import result_frame
        return result_frame(self)

    def to_xarray(self) -> "xarray.Dataset":
        """An xarray Dataset over dimension t with the columns of to_pandas() as variables, each with
        attrs["units"] (docs/results.md). Needs exogen[xarray]."""
        from ..results.tables import result_dataset
        return result_dataset(self)


class Loop:
    """What the compiled loop needs of a scenario: its model's closed loop, record, initial state, hooks.

    plant=True: the driven plant alone (exogen.Plant), its torque the caller's, no controller and no sampler;
    params: a record in place of the scenario's (a batch's run of a sampled-data scenario)."""

    def __init__(self, scenario, plant=False, params=None):
        if not isinstance(scenario, Scenario):
            raise TypeError(f"expected a Scenario (exogen.load_scenario), got {type(scenario).__name__}")
        self.scenario = sc = scenario
        if not plant:
            stability.check(sc)
        self.model = models.model(sc.model_file)
        self.params = sc.params() if params is None else params
        mode = "driven" if plant else sc.loop_mode
        self.index = self.model.loop_index(mode, sc.model, extended(self.params))
        self.raw = models.check_record(sc.model_file, self.params)
        self.reference = desired.from_scenario(sc).native(self.params.dtype)
        self.n_out = len(self.model.outputs)
        self.sampler = sampled.Sampling(sc, self.params) if sc.sampled and not plant else None
        self.x0 = sampled.driven_state(sc) if mode == "driven" else sc.initial_state()

    def spec(self, x0=None, k_on=None, sampler=None):
        """The compiled run's typed spec (exogen._native.Run): this loop from x0 (default its initial state),
        the load's first step k_on (default the scenario's), a fresh delay history and the given sampler."""
        sc = self.scenario
        return native().Run(self.model.kernels, self.index, self.raw,
                            np.ascontiguousarray(self.x0 if x0 is None else x0, dtype=float), n_out=self.n_out,
                            h=sc.h, k_on=sc.k_on if k_on is None else int(k_on), reference=self.reference,
                            delay=self.delay(), sampler=sampler)

    def delay(self):
        """A fresh exact-delay history for one run (interaction.delay = "exact"), or None."""
        sc = self.scenario
        if sc.data["interaction"]["delay"] != "exact":
            return None
        return native()._Delay(self.model.n, np.ascontiguousarray(self.params["r"], dtype=float).reshape(-1),
                              np.ascontiguousarray(self.x0, dtype=float), sc.h)

    def result(self, t, states, outputs, log):
        """The Result of a run: its columns by name from the generated layouts (exogen.models)."""
        sc, m = self.scenario, self.model
        out = {k: outputs[:, m.view(m.outputs, k + "{i}")] for k in ("tau", "tau_d", "tauhat", "tauhat_d")}
        names = m.states("driven" if log is not None else sc.kernel_mode)
        x = states[:, m.view(names, "q{i}", "q{i}dot")]
        common = dict(t=t, x=x, x_ref=outputs[:, m.view(m.outputs, "q{i}d", "q{i}d_dot")], tau=out["tau"],
                      tau_d=out["tau_d"], scenario=sc)
        if log is not None:            # the board's estimates, held between samples
            part = m.log_slices()
            return Result(**common, xhat=log[:, part["s"]][:, :2 * m.n] if sc.has_hgo else None,
                          tauhat=log[:, part["tauhat"]] if sc.has_do else None,
                          tauhat_d=log[:, part["tauhat_d"]] if sc.has_do else None, state=np.hstack([x, log]))
        return Result(**common, xhat=states[:, m.view(names, "qhat{i}", "what{i}")] if sc.has_hgo else None,
                      tauhat=out["tauhat"] if sc.has_do else None, tauhat_d=out["tauhat_d"] if sc.has_do else None,
                      state=states)


def simulate(scenario: Scenario, decimate: int = 1) -> Result:
    """Integrate the scenario's closed loop with classical RK4 at step scenario.h.

    The loop runs in compiled code with the GIL released. decimate=k stores
    every k-th step (the first and, when k divides the steps, the last).
    Raises SimulationDiverged, carrying the partial Result, if the state
    stops being finite.
    """
    loop = Loop(scenario)
    if isinstance(decimate, bool) or not isinstance(decimate, (int, np.integer)) or decimate < 1:
        raise ValueError(f"decimate must be a whole number >= 1, got {shown(decimate)}")
    sc = loop.scenario
    if assist.needed(sc):
        try:
            result = schedule.simulate(loop, int(min(decimate, sc.n_steps + 1)))
        except SimulationDiverged as e:
            e.result.tau_w = wearer.wearer_torque(e.result)
            raise
        result.tau_w = wearer.wearer_torque(result)
        return result
    sampler = None if loop.sampler is None else loop.sampler.fresh()
    t, states, outputs, log, bad = native().run(loop.spec(sampler=sampler), sc.n_steps,
                                                int(min(decimate, sc.n_steps + 1)))
    result = loop.result(t, states, outputs, log)
    if sc.data.get("wearer"):
        result.tau_w = wearer.wearer_torque(result)
    if bad is not None:
        raise SimulationDiverged(bad[0], bad[1], result)
    return result


class Clock:
    """k and t of a compiled stepper (self._core) over a scenario's step h: the Stepper's and the Plant's."""

    _core: Any
    scenario: Scenario

    @property
    def k(self) -> int:
        """Steps taken."""
        return self._core.k

    @property
    def t(self) -> float:
        """Time of the current state: k h."""
        return self._core.k * self.scenario.h


class Stepper(Clock):
    """The integrator of simulate(), one RK4 step per call; its numbers equal simulate()'s bit for bit.

    stepper.step() advances by h, stepper.step(n) by n steps in one call
    (raising SimulationDiverged on a non-finite state); .t, .k, .state (a
    copy) and .outputs() read the current sample. The run ends at the
    scenario's duration.
    """

    def __init__(self, scenario: Scenario) -> None:
        if isinstance(scenario, Scenario):
            schedule.refuse(scenario, "exogen.Stepper")
        self._loop = loop = Loop(scenario)
        self.scenario = sc = loop.scenario
        self._sampler = None if loop.sampler is None else loop.sampler.fresh()
        self._core = native().Stepper(loop.spec(sampler=self._sampler), sc.n_steps)
        self.step = self._core.step  # type: ignore[method-assign]  # the compiled step itself: no Python frame per call

    def step(self, n: int = 1) -> int:
        """Advance n steps (default 1); returns the number taken (fewer at the end of the run)."""
        return self._core.step(n)

    @property
    def state(self) -> np.ndarray:
        """A copy of the current closed-loop state."""
        return self._core.state

    def outputs(self) -> np.ndarray:
        """Recorded outputs (exogen.model(...).outputs) at the current state, as simulate() stores them."""
        return self._core.outputs()
