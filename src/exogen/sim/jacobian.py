"""`exogen.linearize(scenario, t, state)`: the exact A = d(dx)/dx of a scenario's closed loop (docs/linearize.md).

Symbolic Jacobians of every closed loop do not fit the generated C (the
measurements are in docs/linearize.md), so A is composed by the chain rule
from symbolic pieces derive/ emits per model variant, evaluated at the
loop's own values (its recorded outputs):

- `linearize`: the plant's (A, B) of qddot = M^-1 (tau - c - G - F), at the
  plant (with its friction) and, on the controller's parameters without
  friction, at the controller's view (qc, wc); at the acceleration v the
  inverse dynamics M v + c + G has d/dx = -M A_lower (implicit differentiation);
- `tau_d_jacobian`: d tau_d/dx of the interaction torque (Taylor delay, eq. 7-8);
- `momentum_jacobian`: d(M y)/dq and d(C^T qdot - G)/dx (section 10.1).

The loop's equations are those of docs/design.md sections 3-6 and 10.1-10.4;
tests/test_linearize.py checks A against central differences of every
compiled loop.
"""
import numpy as np

from .. import models
from ..models.record import extended


def _selectors(m, mode):
    """d(q, qc, wc, tail, x, xc)/ds as 0/1 matrices of the closed-loop state of `mode` (section 1): qc, wc
    the controller's view (qhat, what with an HGO, else q, qdot), tail the DO's z or xi (or the held u)."""
    n, k = m.n, len(m.states(mode))
    eye = np.eye(k)
    c = 2 * n if mode.startswith("hgo_do") else 0
    tail = eye[4 * n:] if c else eye[2 * n:]
    return eye[0:2 * n:2], eye[c:c + 2 * n:2], eye[c + 1:c + 2 * n:2], tail, eye[:2 * n], eye[c:c + 2 * n]


class _Pieces:
    """The model kernels of one variant on one record, at the points the chain rule needs."""

    def __init__(self, m, variant, record):
        self.m, self.variant, self.p, self.n = m, variant, record, m.n

    def kernel(self, what, inp):
        return self.m._block(what, self.variant, np.ascontiguousarray(inp, dtype=float), self.p, {})

    def AB(self, x, tau):
        out, k = self.kernel("linearize", np.concatenate([x, tau])), 2 * self.n
        return out[:k * k].reshape(k, k), out[k * k:].reshape(k, self.n)

    def momentum(self, x, y):
        out, n = self.kernel("momentum_jacobian", np.concatenate([x, y])), self.n
        return out[:n * n].reshape(n, n), out[n * n:].reshape(n, 2 * n)


def _controller_record(p):
    """The record with the controller's model as the plant and no friction: the pieces at (qc, wc)."""
    pc = p.copy()
    pc["plant"] = p["ctrl"]
    pc["friction_b"] = pc["friction_fc"] = 0.0
    return pc


def _command(mode, m, p, pieces, s, sel, out_ideal):
    """(d tau_cmd/ds, dr/ds or None, r or None): the commanded torque's Jacobian (eq. 18-19, 28-29, 10.1)."""
    n, k = m.n, len(s)
    Q, Qc, Wc, Z, X, Xc = sel
    if mode == "passive":
        return np.zeros((n, k)), None, None
    if mode == "driven":
        return Z.copy(), None, None
    xc = Xc @ s
    qc, wc = xc[0::2], xc[1::2]
    Mc = pieces.m.M(qc, variant=pieces.variant, params=pieces.p)
    tau_cmd = out_ideal[m.columns(m.outputs, "tau{i}")]
    dv = -p["kd"][:, None] * Wc - p["kp"][:, None] * Qc
    dr = r = None
    if mode.endswith("_momentum"):
        r = out_ideal[m.columns(m.outputs, "tauhat_d{i}")]          # r, the momentum DO's torque
        DMw, _ = pieces.momentum(xc, wc)
        dr = p["alpha"][:, None] * (DMw @ Qc + Mc @ Wc - Z)
    elif mode != "nominal":
        dv -= Z + p["alpha"][:, None] * Wc                         # tauhat = z + alpha w (eq. 12)
    Ac, _ = pieces.AB(xc, tau_cmd + (r if r is not None else 0.0))  # qddot = v there
    dtau = -Mc @ Ac[1::2] @ Xc + Mc @ dv
    return (dtau - dr if dr is not None else dtau), dr, r


def _observers(mode, m, p, pieces, s, sel, T_app, applied, dr, r):
    """The rows of xhat, z / xi of the closed loop (eq. 12, 27, section 10.1), given d(applied)/ds."""
    n = m.n
    Q, Qc, Wc, Z, X, Xc = sel
    xc = Xc @ s
    Ac, Bc = pieces.AB(xc, applied)
    dPhi = Ac[1::2] @ Xc + Bc[1::2] @ T_app                         # Phi = M_c^-1 (u - c_c - G_c) (eq. 10)
    rows = []
    if r is not None:
        Mc = pieces.m.M(xc[0::2], variant=pieces.variant, params=pieces.p)
        DMy, _ = pieces.momentum(xc, np.linalg.solve(Mc, r))
        dtauhat = np.linalg.solve(Mc, dr - DMy @ Qc)                # tauhat = M_c^-1 r
    elif mode != "nominal":
        dtauhat = Z + p["alpha"][:, None] * Wc
    if mode.startswith("hgo_do"):
        theta, beta = p["theta"][:, None], float(p["hgo_uses_tauhat"])
        hat = np.empty((2 * n, len(s)))
        hat[0::2] = Wc - 2 * theta * (Qc - Q)
        hat[1::2] = dPhi + beta * dtauhat - theta**2 * (Qc - Q)
        rows.append(hat)
    if r is not None:
        _, Dp = pieces.momentum(xc, np.zeros(n))
        rows.append(T_app + Dp @ Xc + dr)                           # xi' = u + C^T w - G + r
    elif mode != "nominal":
        alpha = p["alpha"][:, None]
        rows.append(-alpha * (Z + alpha * Wc) - alpha * dPhi)        # z' (eq. 12)
    return rows


def closed_loop_jacobian(m, mode, variant, t, s, p, dist_on, ref):
    """A of closed loop (mode, variant) at (t, s) with record p, the Taylor delay and the reference ref (a
    compiled _Reference: the recorded outputs depend on it, A's entries through them) (docs/linearize.md)."""
    n, ext = m.n, extended(p)
    raw, run, n_out = models.check_record(m.id, p), models.native().closed_loop, len(m.outputs)
    out = run(m.kernels, m.loop_index(mode, variant, ext), t, s, raw, dist_on, n_out, None, ref)[1]
    out_ideal = out if not ext else run(m.kernels, m.loop_index(mode, variant, False), t, s, raw, dist_on, n_out,
                                        None, ref)[1]
    sel = _selectors(m, mode)
    Z, X = sel[3], sel[4]
    ctrl = _Pieces(m, variant, _controller_record(p))
    T_cmd, dr, r = _command(mode, m, p, ctrl, s, sel, out_ideal)
    applied, tau_d = out[m.columns(m.outputs, "tau{i}")], out[m.columns(m.outputs, "tau_d{i}")]
    T_app = T_cmd
    if ext and mode != "passive":
        tau_cmd = out_ideal[m.columns(m.outputs, "tau{i}")] if mode != "driven" else Z @ s
        T_app = (np.abs(tau_cmd) < p["tau_max"])[:, None] * T_cmd   # the actuator limit (section 10.4)
    plant = _Pieces(m, variant, p)
    x = X @ s
    dtau_d = dist_on * plant.kernel("tau_d_jacobian", x).reshape(n, 2 * n) @ X
    Ap, Bp = plant.AB(x, applied + tau_d)
    rows = [Ap @ X + Bp @ (T_app + dtau_d)]
    if mode == "driven":
        rows.append(np.zeros((n, len(s))))
    elif mode != "passive":
        rows += _observers(mode, m, p, ctrl, s, sel, T_app, applied, dr, r)
    return np.vstack(rows)
