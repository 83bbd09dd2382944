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
from .jacobian import closed_loop_jacobian
from .stability import linearize

if TYPE_CHECKING:
    from ..scenario.file import Scenario


def _names(m, sc):
    """(input names, output names, output selector) of the scenario's closed loop."""
    n, mode = m.n, sc.loop_mode
    inputs = [f"tau_load{i + 1}" for i in range(n)] + [f"q{i + 1}d{s}" for s in ("", "_dot", "_ddot")
                                                       for i in range(n)] + [f"noise{i + 1}" for i in range(n)]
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
                                       None, ref, np.ascontiguousarray(w[n:4 * n]))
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


def _noise(m, sc, t, x, p, ref, A, B, C, D):
    """B and D with their noise columns: the angle noise n enters what the controller reads as q (q + n),
    never the plant. The controller's states read q only as a measurement: their rows of A in q's columns;
    the plant's rows take it through the torque: B_u dtau/dq, B_u the driven plant's, dtau/dq C's tau rows
    (zero for hgo-do, whose law reads the estimates); the outputs as their rows."""
    n, states = m.n, m.states(sc.loop_mode)
    qcol = [states.index(f"q{i + 1}") for i in range(n)]
    _, outputs, _ = _names(m, sc)
    dtau = C[[outputs.index(f"tau{i + 1}") for i in range(n)]][:, qcol]
    u = np.concatenate([x[:2 * n], native().closed_loop(m.kernels, m.loop_index(sc.loop_mode, sc.model, extended(p)), t,
                                                        x, models.check_record(sc.model_file, p), int(t >= sc.t_on),
                                                        len(m.outputs), None, ref)[1][:n]])
    Bu = closed_loop_jacobian(m, "driven", sc.model, t, u, np.asarray(p).reshape(()), int(t >= sc.t_on),
                              ref)[:2 * n, 2 * n:]
    Bn = np.zeros((len(states), n))
    Bn[:2 * n] = Bu @ dtau
    Bn[2 * n:] = A[2 * n:][:, qcol]
    Dn = np.zeros((D.shape[0], n))
    for row, name in enumerate(outputs):
        if name.startswith("tau") and not name.startswith("tauhat"):
            Dn[row] = dtau[int(name[3:]) - 1]
        elif name.startswith("tauhat"):
            Dn[row] = C[row][qcol]
    return np.hstack([B[:, :4 * n], Bn]), np.hstack([D[:, :4 * n], Dn])


def to_control(scenario: "Scenario", t: float, state: ArrayLike, eps: float = 1e-6) -> Any:
    """The continuous closed loop linearised at (t, state) as control.StateSpace(A, B, C, D), states, inputs
    and outputs named (docs/linearize.md); needs exogen[control]. eps: the central differences' relative step."""
    from ..scenario.file import Scenario
    control = optional("control", "control")
    if isinstance(scenario, Scenario) and scenario.sampled:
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
                         desired.evaluate(desired.from_scenario(sc), t, p, sc.model_file)[0], np.zeros(m.n)])
    f = _loop(m, sc, t, p, ref)
    with np.errstate(all="ignore"):
        B = _central(lambda w: f(x, w)[0], w0, eps)
        C = _central(lambda z: f(z, w0)[1], x, eps)
        D = _central(lambda w: f(x, w)[1], w0, eps)
    B, D = _noise(m, sc, t, x, p, ref, A, B, C, D)
    if not all(np.all(np.isfinite(M)) for M in (A, B, C, D)):
        raise ValueError(f"state: the closed loop's linearisation at t = {t:g} and this state is not finite")
    inputs, outputs, picks = _names(m, sc)
    for row, (kind, i) in enumerate(picks):       # a state out: its row exactly
        if kind == "x":
            C[row], D[row] = np.eye(len(x))[i], 0.0
    return control.ss(A, B, C, D, states=m.states(sc.loop_mode), inputs=inputs, outputs=outputs,
                      name=f"{sc.name}_closed_loop")


def _scenario(scenario, what):
    """scenario, or TypeError naming what takes one."""
    from ..scenario.file import Scenario
    if not isinstance(scenario, Scenario):
        raise TypeError(f"{what}: expected an exogen.Scenario (exogen.load_scenario), got {type(scenario).__name__}")
    return scenario


def plant_system(scenario: "Scenario") -> Any:
    """The scenario's plant as a control.NonlinearIOSystem: states x = [q1, q1dot, ...], inputs tau1..n and
    tau_load1..n (the load, eq. 9, on from t_on with the interaction), outputs the state; its update is the
    compiled driven plant (exogen.Plant's kernel, Taylor delay), friction and mismatch as the scenario's."""
    control = optional("control", "control")
    sc = _scenario(scenario, "plant_system")
    m = models.model(sc.model_file)
    p, n = sc.params(), m.n
    index, ref = m.loop_index("driven", sc.model, extended(p)), desired.from_scenario(sc).native(p.dtype)
    names = m.states("passive")

    def update(t, x, u, params=None):
        rec, u = p.copy(), as_vector(u, 2 * n, "u (tau, tau_load)")
        rec["tau_load"] = u[n:]
        z = np.concatenate([as_vector(x, 2 * n, "state"), u[:n]])
        return native().closed_loop(m.kernels, index, float(t), z, models.check_record(sc.model_file, rec),
                                    int(t >= sc.t_on), len(m.outputs), None, ref)[0][:2 * n]

    return control.NonlinearIOSystem(update, lambda t, x, u, params=None: np.asarray(x), states=names,
                                     inputs=[f"tau{i + 1}" for i in range(n)] + [f"tau_load{i + 1}" for i in range(n)],
                                     outputs=names, name=f"{sc.name}_plant")


def _controller_map(sc, n, w_in):
    """(xi, w) -> (xi', tau): one sample of the scenario's embedded controller from the state xi = (observer
    state, 4 n; the torque held, n) on the inputs w = (q measured, [qdot measured,] q_d, qdot_d, qddot_d)."""
    from .sampled import Controller

    def step(xi, w):
        c = Controller.from_scenario(sc)
        c.step(np.zeros(n), np.zeros(n))    # one sample first: the observers advance from the second on
        c.set_observer(xi[:4 * n])
        c._c.set_torque(np.ascontiguousarray(xi[4 * n:]))
        q, rest = w[:n], w[n:]
        qdot, rest = (rest[:n], rest[n:]) if w_in else (None, rest)
        tau = c.step(q, qdot, rest[:n], rest[n:2 * n], rest[2 * n:])
        return np.concatenate([c.observer, tau]), tau
    return step


def controller_system(scenario: "Scenario", t: float, state: ArrayLike, eps: float = 1e-6) -> Any:
    """The scenario's sampled controller (controller.rate_hz: the embedded HGO, DO and flatness law) linearised
    at the plant state `state` ([q1, q1dot, ...]: the estimates at it, tauhat = 0) and the reference at t, as a
    discrete control.StateSpace with dt = 1 / rate_hz: states the observer's (qhat1, what1, ..., z1, ..., eta1,
    ...) and the torque held (u1, ...); inputs the measured q1_meas.. (and q1dot_meas.. in the DO and nominal
    configurations), the reference q1d.., q1d_dot.., q1d_ddot..; output tau1.. (central differences)."""
    from .sampled import config
    control = optional("control", "control")
    sc = _scenario(scenario, "controller_system")
    m = models.model(sc.model_file)
    if sc.rate_hz is None or sc.state_feedback:
        raise ValueError("controller_system: needs controller.rate_hz and the flatness law (controller.mode)")
    n, p = m.n, sc.params()
    x, t = as_vector(state, 2 * n, "state"), float(as_vector(t, 1, "t")[0])
    w_in = config(sc) in ("NOMINAL", "DO")
    ref = desired.evaluate(desired.from_scenario(sc), t, p, sc.model_file)[0]
    s0 = np.concatenate([x, -np.asarray(p["alpha"], dtype=float).reshape(-1) * x[1::2], np.zeros(n)])
    w0 = np.concatenate([x[0::2], x[1::2] if w_in else [], ref])
    step = _controller_map(sc, n, w_in)
    xi0 = np.concatenate([s0, step(np.concatenate([s0, np.zeros(n)]), w0)[1]])
    f = lambda xi, w: np.concatenate(step(xi, w))          # noqa: E731
    k = len(xi0)
    A = _central(lambda xi: f(xi, w0)[:k], xi0, eps)
    B = _central(lambda w: f(xi0, w)[:k], w0, eps)
    C = _central(lambda xi: f(xi, w0)[k:], xi0, eps)
    D = _central(lambda w: f(xi0, w)[k:], w0, eps)
    obs = [f"{k}{i + 1}" for i in range(n) for k in ("qhat", "what")]
    states = obs + [f"z{i + 1}" for i in range(n)] + [f"eta{i + 1}" for i in range(n)] + [f"u{i + 1}" for i in range(n)]
    inputs = [f"q{i + 1}_meas" for i in range(n)] + ([f"q{i + 1}dot_meas" for i in range(n)] if w_in else []) \
        + [f"q{i + 1}d{s}" for s in ("", "_dot", "_ddot") for i in range(n)]
    keep = [i for i, nm in enumerate(states) if not (nm.startswith("eta") and sc.data["controller"]["observer"] == "hgo")]
    A, B, C = A[np.ix_(keep, keep)], B[keep], C[:, keep]          # the plain HGO's eta: unused, eta' = 0
    return control.ss(A, B, C, D, 1.0 / sc.rate_hz, states=[states[i] for i in keep], inputs=inputs,
                      outputs=[f"tau{i + 1}" for i in range(n)], name=f"{sc.name}_controller")
