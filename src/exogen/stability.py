"""RK4's stability for a scenario's whole closed loop: the linearisation's eigenvalues against RK4's region.

RK4 multiplies a mode exp(lambda t) by R(h lambda) = 1 + z + z^2/2 + z^3/6 +
z^4/24 per step. A mode the loop damps (Re lambda <= 0) needs |R| <= 1, or
RK4 makes it grow where the physics does not; a mode that grows must still
be resolved (|h lambda| <= 1). The closed loop is linearised at the initial
state (central differences of the compiled right-hand side); kp, kd, alpha,
theta, the plant and the interaction all enter it.
"""
import numpy as np

from . import desired, models
from .errors import ScenarioError
from .params import extended


def amplification(z):
    """|R(z)| of classical RK4 at z = h lambda."""
    return np.abs(1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24)


def jacobian(scenario, t, x, params=None):
    """d(dx)/dx of the scenario's closed loop at (t, x), by central differences, (k, k)."""
    m = models.model(scenario.model_file)
    p = scenario.params() if params is None else params
    index = m.loop_index(scenario.kernel_mode, scenario.model, extended(p))
    raw, on, n_out = models.check_record(scenario.model_file, p), int(t >= scenario.t_on), len(m.outputs)
    run, ref = models.native().closed_loop, desired.from_scenario(scenario).native(p.dtype)
    x = np.array(x, dtype=float)
    A = np.empty((len(x), len(x)))
    for j in range(len(x)):
        e = np.zeros(len(x))
        e[j] = 1e-6 * max(1.0, abs(x[j]))
        f = [run(m.index, index, float(t), x + s * e, raw, on, n_out, None, ref)[0] for s in (1, -1)]
        A[:, j] = (f[0] - f[1]) / (2 * e[j])
    return A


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
    if scenario.rate_hz is not None or scenario.cache.get("rk4_stable"):
        return                       # sampled: the plant alone between samples, its own modes are slow
    lam = np.linalg.eigvals(jacobian(scenario, 0.0, scenario.initial_state()))
    if not np.all(np.isfinite(lam)):
        raise ScenarioError(f"{scenario.source}: initial: the closed loop's linearisation at the initial state "
                            f"is not finite")
    bad = _unresolved(lam, scenario.h)
    if len(bad):
        fastest = bad[np.argmax(np.abs(bad))]
        from .scenario import _touches
        source = "--set" if _touches(overrides, SECTIONS) else scenario.source
        raise ScenarioError(
            f"{source}: simulation.h: {scenario.h:g} s is outside RK4's stability region for the closed "
            f"loop's fastest mode lambda = {fastest.real:.4g}{fastest.imag:+.4g}j 1/s (h lambda = "
            f"{scenario.h * abs(fastest):.3g}); allowed h <= {largest_safe_h(lam, scenario.h):.3g} s, or smaller "
            f"gains")
    scenario.cache["rk4_stable"] = True
