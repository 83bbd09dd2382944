"""RK4's stability for a scenario's whole closed loop: the linearisation's eigenvalues against RK4's region.

RK4 multiplies a mode exp(lambda t) by R(h lambda) = 1 + z + z^2/2 + z^3/6 +
z^4/24 per step. A mode the loop damps (Re lambda <= 0) needs |R| <= 1, or
RK4 makes it grow where the physics does not; a mode that grows must still
be resolved (|h lambda| <= 1). The closed loop is linearised at the initial
state (`linearize`, exact: src/exogen/sim/jacobian.py); kp, kd, alpha, theta,
the plant and the interaction all enter it.
"""
import numpy as np
from numpy.typing import ArrayLike

from .. import models
from ..errors import ScenarioError
from ..scenario import desired
from ..scenario.file import Scenario, _touches
from .jacobian import closed_loop_jacobian


def amplification(z):
    """|R(z)| of classical RK4 at z = h lambda."""
    return np.abs(1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24)


def linearize(scenario: "Scenario", t: float, state: ArrayLike, params: np.ndarray | None = None) -> np.ndarray:
    """A = d(dx)/dx of the scenario's closed loop at time t and closed-loop state `state`, (k, k), exact
    (docs/linearize.md: the chain rule over pieces derive/ emits): the loop the run integrates (for
    sampled-data runs the driven plant), the disturbance on from t_on (section 3), the Taylor delay
    (eq. 7-8), the ideal or extended loop as the record needs (section 10.4); params: a record of the
    scenario's model file (default: the scenario's)."""
    if not isinstance(scenario, Scenario):
        raise TypeError(f"scenario: expected an exogen.Scenario (exogen.load_scenario), got {type(scenario).__name__}")
    m = models.model(scenario.model_file)
    p = scenario.params() if params is None else params
    models.check_record(scenario.model_file, p)
    p = np.asarray(p).reshape(())
    t = float(models.as_vector(t, 1, "t")[0])
    x = models.as_vector(state, len(m.states(scenario.loop_mode)), "state")
    return closed_loop_jacobian(m, scenario.loop_mode, scenario.model, t, x, p, int(t >= scenario.t_on),
                                desired.from_scenario(scenario).native(p.dtype))


def _unresolved(lam, h):
    """The eigenvalues RK4 at step h gets wrong: damped ones it amplifies, growing ones it cannot resolve."""
    z = h * lam
    bad = np.where(lam.real <= 0, amplification(z) > 1 + 1e-12, np.abs(z) > 1)
    return lam[bad]


def largest_safe_h(lam, h):
    """The largest step <= h at which RK4 resolves every eigenvalue (bisection; the region is star-shaped)."""
    lo, hi = 0.0, h
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if len(_unresolved(lam, mid)) == 0 else (lo, mid)
    return lo


#: the scenario keys that enter the closed loop's linearisation
SECTIONS = ("mode", "model", "model_file", "gains", "parameters", "plant", "actuator", "reference", "controller",
            "initial", "interaction", "disturbance", "simulation")


def check(scenario, overrides=None):
    """ScenarioError naming the fastest mode and the largest safe h when RK4 at simulation.h cannot
    integrate the scenario's closed loop (its linearisation at the initial state); it blames --set when
    the overrides set a key that enters the loop."""
    if scenario.cache.get("rk4_stable"):
        return
    if scenario.sampled:             # sampled: the plant alone between samples, its own modes are slow
        if scenario.state_feedback:
            from .feedback import check as check_gain
            check_gain(scenario, overrides)
            scenario.cache["rk4_stable"] = True
        return
    lam = np.linalg.eigvals(linearize(scenario, 0.0, scenario.initial_state()))
    if not np.all(np.isfinite(lam)):
        raise ScenarioError(f"{scenario.source}: initial: the closed loop's linearisation at the initial state "
                            f"is not finite")
    bad = _unresolved(lam, scenario.h)
    if len(bad):
        fastest = bad[np.argmax(np.abs(bad))]
        source = "--set" if _touches(overrides, SECTIONS) else scenario.source
        raise ScenarioError(
            f"{source}: simulation.h: {scenario.h:g} s is outside RK4's stability region for the closed "
            f"loop's fastest mode lambda = {fastest.real:.4g}{fastest.imag:+.4g}j 1/s (h lambda = "
            f"{scenario.h * abs(fastest):.3g}); allowed h <= {largest_safe_h(lam, scenario.h):.3g} s, or smaller "
            f"gains")
    scenario.cache["rk4_stable"] = True
