"""`exogen.to_control(scenario, t, state)`: a scenario's closed loop, linearised, as a python-control StateSpace.

x' = A x + B w, y = C x + D w at (t, state) (docs/linearize.md): A the exact
Jacobian of exogen.linearize; B, C, D central differences of the compiled
closed loop (its dx and recorded outputs) in the inputs and, for C, the state.
Inputs w: the load tau_load (eq. 9, on from t_on) and the reference q_d,
qdot_d, qddot_d (the kernels' reference input, section 6.1); outputs y: q, the
applied torque tau, and the estimates (qhat, what of the HGO; tauhat of the DO).
"""
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from .. import models
from ..models.record import extended
from ..models.registry import as_vector, native, optional
from ..scenario import desired
from .stability import linearize

if TYPE_CHECKING:
    from ..scenario.file import Scenario


def _names(m, sc):
    """(input names, output names, output selector) of the scenario's closed loop."""
    n, mode = m.n, sc.loop_mode
    inputs = [f"tau_load{i + 1}" for i in range(n)] + [f"q{i + 1}d{s}" for s in ("", "_dot", "_ddot")
                                                       for i in range(n)]
    outputs = [f"q{i + 1}" for i in range(n)] + [f"tau{i + 1}" for i in range(n)]
    if sc.has_hgo:
        outputs += [f"qhat{i + 1}" for i in range(n)] + [f"what{i + 1}" for i in range(n)]
    if sc.has_do:
        outputs += [f"tauhat{i + 1}" for i in range(n)]
    states = m.states(mode)
    picks = [("x", states.index(nm)) if nm in states else ("y", m.outputs.index(nm)) for nm in outputs]
    return inputs, outputs, picks


def _loop(m, sc, t, p, ref):
    """f(x, w) -> (dx, y) of the compiled closed loop with the load and the reference as inputs w."""
    n, index = m.n, m.loop_index(sc.loop_mode, sc.model, extended(p))
    on, n_out = int(t >= sc.t_on), len(m.outputs)
    _, _, picks = _names(m, sc)

    def f(x, w):
        rec = p.copy()
        rec["tau_load"] = w[:n]
        dx, out = native().closed_loop(m.kernels, index, t, x, models.check_record(sc.model_file, rec), on, n_out,
                                       None, ref, np.ascontiguousarray(w[n:]))
        return dx, np.array([x[i] if kind == "x" else out[i] for kind, i in picks])
    return f


def _central(f, z, eps):
    """d f/dz by central differences, step eps max(1, |z_j|) per entry."""
    cols = []
    for j in range(len(z)):
        dz = np.zeros(len(z))
        dz[j] = eps * max(1.0, abs(z[j]))
        cols.append((f(z + dz) - f(z - dz)) / (2 * dz[j]))
    return np.array(cols).T


def to_control(scenario: "Scenario", t: float, state: ArrayLike, eps: float = 1e-6) -> Any:
    """The continuous closed loop linearised at (t, state) as control.StateSpace(A, B, C, D), states, inputs
    and outputs named (docs/linearize.md); needs exogen[control]. eps: the central differences' relative step."""
    from ..scenario.file import Scenario
    control = optional("control", "control")
    if isinstance(scenario, Scenario) and scenario.rate_hz is not None:
        raise ValueError("to_control: the scenario has controller.rate_hz (a sampled-data controller); "
                         "allowed: the continuous closed loop (no rate_hz)")
    eps = float(as_vector(eps, 1, "eps")[0])
    if not 0 < eps < 1e-2:
        raise ValueError(f"eps: must be in (0, 0.01), got {eps:g}")
    A = linearize(scenario, t, state)
    sc, m = scenario, models.model(scenario.model_file)
    t, p = float(t), sc.params()
    x = as_vector(state, A.shape[0], "state")
    ref = desired.from_scenario(sc).native(p.dtype)
    w0 = np.concatenate([np.asarray(p["tau_load"], dtype=float).reshape(-1),
                         desired.evaluate(desired.from_scenario(sc), t, p, sc.model_file)[0]])
    f = _loop(m, sc, t, p, ref)
    with np.errstate(all="ignore"):
        B = _central(lambda w: f(x, w)[0], w0, eps)
        C = _central(lambda z: f(z, w0)[1], x, eps)
        D = _central(lambda w: f(x, w)[1], w0, eps)
    if not all(np.all(np.isfinite(M)) for M in (A, B, C, D)):
        raise ValueError(f"state: the closed loop's linearisation at t = {t:g} and this state is not finite")
    inputs, outputs, picks = _names(m, sc)
    for row, (kind, i) in enumerate(picks):       # a state out: its row exactly
        if kind == "x":
            C[row], D[row] = np.eye(len(x))[i], 0.0
    return control.ss(A, B, C, D, states=m.states(sc.loop_mode), inputs=inputs, outputs=outputs,
                      name=f"{sc.name}_closed_loop")
