"""An independent numpy oracle of every closed loop (the DO, the momentum DO, the HGO, the flatness law, the
interaction torque, friction and the actuator limit) of any planar serial chain, written from docs/design.md
sections 1-6, 10.1 and 10.4, not from derive/ or generated/; M, c and G from tests/chain_oracle.py.

A chain is read from its model file (signs, rest angles, the interaction point); the numbers come from a
parameter record (the plant's and the controller's). States are laid out as section 1 says:
x = [q1, q1', ..., qn, qn'], then xhat = [qhat1, what1, ...] with an HGO, then z (or xi), or the held
torque u in the driven loop. Outputs: tau, tau_d, tauhat, tauhat_d (n each), then q_d,i and q_d,i' per joint.
"""
import tomllib
from pathlib import Path

import numpy as np

from chain_oracle import point_jacobian, terms


def chain_of(model_file):
    """{signs, rest, contact: (link index, "end" | "com")} of a model file (docs/design.md section 9)."""
    spec = tomllib.loads(Path(model_file).read_text())
    links = [link["name"] for link in spec["links"]]
    return {"signs": [j["sign"] for j in spec["joints"]],
            "rest": [np.deg2rad(j.get("rest_deg", 0.0)) for j in spec["joints"]],
            "contact": (links.index(spec["interaction"]["link"]), spec["interaction"]["point"])}


def bodies(chain, rec):
    """The chain with the numbers of one model set of the record (rec["plant"] or rec["ctrl"])."""
    return {**chain, **{k: np.asarray(rec[k], float) for k in ("m", "l", "d", "d_perp", "I")}, "g": float(rec["g"])}


def interaction_torque(plant, q, qdot, p, on, qdel):
    """tau_d = on (J^T F + tau_load), F_j = sum_i k_ij q_i(t - r_ij) (section 3); q_i(t - r_ij) is qdel[i, j],
    or the Taylor form q_i - r_ij q_i' when qdel is None (eq. 7-8)."""
    k, r = np.asarray(p["k"], float), np.asarray(p["r"], float)
    delayed = q[:, None] - r * qdot[:, None] if qdel is None else np.asarray(qdel, float)
    F = (k * delayed).sum(axis=0)
    link, point = plant["contact"]
    along, across = (plant["l"][link], 0.0) if point == "end" else (plant["d"][link], plant["d_perp"][link])
    J, _ = point_jacobian(plant, q, link, along, across)
    return on * (J.T @ F + np.asarray(p["tau_load"], float))


def coriolis_transpose(ctrl, q, w):
    """C(q, w)^T w = dT/dq at qdot = w (section 2: M' = C + C^T), T = 1/2 sum m_i |J_i w|^2 + rotations."""
    out = np.zeros(len(q))
    for i in range(len(q)):
        J, dJ = point_jacobian(ctrl, q, i, ctrl["d"][i], ctrl["d_perp"][i])
        out += ctrl["m"][i] * np.einsum("a,kab,b->k", J @ w, dJ, w)
    return out


def reference(p, t):
    """q_d, q_d', q_d'' of the record's sine (section 5): A sin(w t) + o and its derivatives."""
    A, w, o = (np.asarray(p[k], float) for k in ("ref_amp", "ref_freq", "ref_offset"))
    return A * np.sin(w * t) + o, A * w * np.cos(w * t), -A * w**2 * np.sin(w * t)


def plant_acceleration(plant, x, tau, tau_d, p, extended):
    """q'' = M^-1 (tau + tau_d - c - G - friction) (eq. 1; friction b q' + Fc tanh(q'/eps), section 10.4)."""
    q, qdot = x[0::2], x[1::2]
    M, c, G = terms(plant, q, qdot)
    rhs = tau + tau_d - c - G
    if extended:
        rhs -= p["friction_b"] * qdot + p["friction_fc"] * np.tanh(qdot / p["friction_eps"])
    return np.linalg.solve(M, rhs)


def closed_loop(chain, mode, t, state, p, on, extended=False, qdel=None):
    """(dx, outputs) of closed loop `mode` (passive, driven, nominal, do_full_state, hgo_do, and the
    *_momentum DOs) at `state`, record p (beta = p["hgo_uses_tauhat"]), the disturbance on or off."""
    momentum = mode.endswith("_momentum")
    mode = mode.removesuffix("_momentum")
    n = len(chain["signs"])
    plant, ctrl = bodies(chain, p["plant"]), bodies(chain, p["ctrl"])
    s = np.asarray(state, float)
    x = s[:2 * n]
    hgo, do = mode == "hgo_do", mode in ("do_full_state", "hgo_do")
    view = s[2 * n:4 * n] if hgo else x                            # the controller's (q_c, w)
    qc, w = view[0::2], view[1::2]
    Mc, cc, Gc = terms(ctrl, qc, w)
    qd, qd_dot, qd_ddot = reference(p, t)
    alpha, theta = np.asarray(p["alpha"], float), np.asarray(p["theta"], float)
    zeta = s[-n:]
    if do and momentum:
        r = alpha * (Mc @ w - zeta)                                # section 10.1: r = K (M_c w - xi)
        tauhat = np.linalg.solve(Mc, r)
    elif do:
        tauhat = zeta + alpha * w                                  # eq. 12
    else:
        tauhat = np.zeros(n)
    if mode == "passive":
        tau_cmd = np.zeros(n)
    elif mode == "driven":
        tau_cmd = s[2 * n:3 * n]                                   # the held torque
    else:
        v = qd_ddot - p["kd"] * (w - qd_dot) - p["kp"] * (qc - qd) - tauhat     # eq. 18, 29
        tau_cmd = Mc @ v + cc + Gc                                 # eq. 19, 28
    tau = np.clip(tau_cmd, -p["tau_max"], p["tau_max"]) if extended else tau_cmd      # `_x`: the limit
    tau_d = interaction_torque(plant, x[0::2], x[1::2], p, on, qdel)
    qddot = plant_acceleration(plant, x, tau, tau_d, p, extended)
    dx = [np.column_stack([x[1::2], qddot]).ravel()]
    if mode == "driven":
        dx.append(np.zeros(n))
    if do:
        Phi = np.linalg.solve(Mc, tau - cc - Gc)                   # eq. 10, on the applied torque
    if hgo:
        e = qc - s[0:2 * n:2]
        dx.append(np.column_stack([w - 2 * theta * e,               # eq. 27
                                   Phi + p["hgo_uses_tauhat"] * tauhat - theta**2 * e]).ravel())
    if do and momentum:
        dx.append(tau + coriolis_transpose(ctrl, qc, w) - Gc + r)  # xi' = u + C_c^T w - G_c + r
    elif do:
        dx.append(-alpha * (zeta + alpha * w) - alpha * Phi)       # eq. 12
    outputs = np.concatenate([tau, tau_d, tauhat, Mc @ tauhat, np.column_stack([qd, qd_dot]).ravel()])
    return np.concatenate(dx), outputs
