"""numpy reference of the closed loops and RK4, written by hand from docs/design.md sections 2-6.

Not lambdified from derive/: it is the independent check of the generator.
The equations are written once over state components, so that the same code
runs on Python floats (a single run: `simulate`) and on numpy arrays of shape
(N,) (a batch: `run_batch`, one vectorized RK4 step for all N runs).
"""
import math
from types import SimpleNamespace

import numpy as np


def prepare(params, desired=None):
    """Parameters as plain numbers: floats for one record, (N,) arrays for a record array; desired: the
    scenario's exogen.scenario.desired.Desired (None: the record's sine)."""
    p = np.asarray(params)
    one = p.ndim == 0
    get = (lambda a: float(a)) if one else (lambda a: np.ascontiguousarray(a, dtype=float))
    P = SimpleNamespace(scalar=one, desired=None if desired is None or desired.kind == "sine" else desired)
    for where in ("plant", "ctrl"):
        m = p[where]
        setattr(P, where, SimpleNamespace(**{f"{k}{i + 1}": get(m[k][..., i]) for k in "mldI" for i in range(2)},
                                          g=get(m["g"])))
    for k in ("kp", "kd", "alpha", "theta", "ref_amp", "ref_freq", "ref_offset", "tau_load", "friction_b",
              "friction_fc", "tau_max"):
        for i in range(2):
            setattr(P, f"{k}{i + 1}", get(p[k][..., i]))
    for k in ("k", "r"):
        for i in range(2):
            for j in range(2):
                setattr(P, f"{k}{i + 1}{j + 1}", get(p[k][..., i, j]))
    P.beta = get(p["hgo_uses_tauhat"])
    P.eps = get(p["friction_eps"])
    P.sin, P.cos = (math.sin, math.cos) if one else (np.sin, np.cos)
    P.tanh = math.tanh if one else np.tanh
    P.clip = (lambda x, m: min(max(x, -m), m)) if one else (lambda x, m: np.minimum(np.maximum(x, -m), m))
    return P


def model_terms(P, m, variant, q1, q1dot, q2, q2dot):
    """(M11, M12, M22, c1, c2, G1, G2): docs/design.md section 2, or eq. (2) as printed (variant 'paper')."""
    sign = -1.0 if variant == "lagrangian" else 1.0          # erratum 1: M12 and G2
    b = m.m2 * m.l1 * m.d2
    c2_, s2_ = P.cos(q2), P.sin(q2)
    M11 = m.m1 * m.d1**2 + m.I1 + m.m2 * (m.l1**2 + m.d2**2 + 2 * m.l1 * m.d2 * c2_) + m.I2
    M12 = sign * (m.m2 * (m.d2**2 + m.l1 * m.d2 * c2_) + m.I2)
    M22 = m.m2 * m.d2**2 + m.I2
    c1 = -b * s2_ * q2dot * (2 * q1dot - q2dot)
    c2 = b * s2_ * q1dot**2
    s12 = P.sin(q1 - q2)
    G1 = (m.m1 * m.g * m.d1 + m.m2 * m.g * m.l1) * P.sin(q1) + m.m2 * m.g * m.d2 * s12
    G2 = sign * m.m2 * m.g * m.d2 * s12
    return M11, M12, M22, c1, c2, G1, G2


def solve(M11, M12, M22, r1, r2):
    """M^-1 r for the symmetric 2x2 M (eq. 4: g22 = g41 = -M12/det)."""
    det = M11 * M22 - M12**2
    return (M22 * r1 - M12 * r2) / det, (M11 * r2 - M12 * r1) / det


def desired_signal(d, t):
    """(q_d, qdot_d, qddot_d), arrays (J,), of a fourier or table reference at t (docs/references.md):
    the series and its derivatives written out; the table by scipy's own spline object."""
    if d.kind == "fourier":
        kw = d.w * np.arange(1, d.a.shape[1] + 1)
        c, s = np.cos(kw * t), np.sin(kw * t)
        q = d.a0 + d.a @ c + d.b @ s, d.b @ (kw * c) - d.a @ (kw * s), -(d.a @ (kw**2 * c) + d.b @ (kw**2 * s))
        return blend(d, t, *q) if d.blend > 0 and t < d.blend else q
    ext = "periodic" if d.periodic else True
    return tuple(np.asarray(d.spline(t, nu, extrapolate=ext)) for nu in range(3))


def blend(d, t, q, v, a):
    """q0 + s (q - q0) and its derivatives by the product rule, s(u) = 10 u^3 - 15 u^4 + 6 u^5, u = t / blend
    (docs/references.md, "gait": s, s', s'' are 0 at u = 0; 1, 0, 0 at u = 1)."""
    u, T = max(t, 0.0) / d.blend, d.blend
    s, ds, dds = 10 * u**3 - 15 * u**4 + 6 * u**5, (30 * u**2 - 60 * u**3 + 30 * u**4) / T, \
        (60 * u - 180 * u**2 + 120 * u**3) / T**2
    e = q - d.q0
    return d.q0 + s * e, ds * e + s * v, dds * e + 2 * ds * v + s * a


def reference_signal(P, t, i):
    """q_d,i = amp sin(freq t) + offset, and its first two derivatives (section 6.1); or the scenario's
    fourier or table reference (desired_signal)."""
    if P.desired is not None:
        return tuple(float(v[i - 1]) for v in desired_signal(P.desired, t))
    A, w, o = getattr(P, f"ref_amp{i}"), getattr(P, f"ref_freq{i}"), getattr(P, f"ref_offset{i}")
    s, c = P.sin(w * t), P.cos(w * t)
    return A * s + o, A * w * c, -A * w**2 * s


def interaction_torque(P, q1, q1dot, q2, q2dot, on):
    """tau_d = on (J^T F + tau_load): J differentiated from the foot (erratum 4), F with Taylor delay (eq. 7-9)."""
    l1, l2 = P.plant.l1, P.plant.l2
    Fx = P.k11 * (q1 - P.r11 * q1dot) + P.k21 * (q2 - P.r21 * q2dot)
    Fy = P.k12 * (q1 - P.r12 * q1dot) + P.k22 * (q2 - P.r22 * q2dot)
    c1, s1, c12, s12 = P.cos(q1), P.sin(q1), P.cos(q1 - q2), P.sin(q1 - q2)
    J11, J12 = l1 * c1 + l2 * c12, -l2 * c12
    J21, J22 = l1 * s1 + l2 * s12, -l2 * s12
    return on * (J11 * Fx + J21 * Fy + P.tau_load1), on * (J12 * Fx + J22 * Fy + P.tau_load2)


def closed_loop(mode, variant, t, s, P, on):
    """(state derivative, outputs) of one closed loop, as lists of components.

    s: [q1, q1dot, q2, q2dot] (+ [qhat1, what1, qhat2, what2] for hgo_do) (+ [z1, z2] with a DO).
    Outputs in the generated kernels' order: tau, tau_d, tauhat, tauhat_d, q1d, q1d_dot, q2d, q2d_dot.
    """
    momentum = mode.endswith("_momentum")
    mode = mode[:-len("_momentum")] if momentum else mode
    q1, q1dot, q2, q2dot = s[0], s[1], s[2], s[3]
    if mode == "hgo_do":
        qc1, wc1, qc2, wc2 = s[4], s[5], s[6], s[7]
    else:
        qc1, wc1, qc2, wc2 = q1, q1dot, q2, q2dot
    has_do = mode in ("do_full_state", "hgo_do")
    Mc11, Mc12, Mc22, cc1, cc2, Gc1, Gc2 = model_terms(P, P.ctrl, variant, qc1, wc1, qc2, wc2)
    if has_do and momentum:
        z1, z2 = s[-2], s[-1]                                                  # xi, momentum integrator
        r1 = P.alpha1 * (Mc11 * wc1 + Mc12 * wc2 - z1)                         # r = K (M w - xi)
        r2 = P.alpha2 * (Mc12 * wc1 + Mc22 * wc2 - z2)
        th1, th2 = solve(Mc11, Mc12, Mc22, r1, r2)                              # tauhat = Minv r
    elif has_do:
        z1, z2 = s[-2], s[-1]
        th1, th2 = z1 + P.alpha1 * wc1, z2 + P.alpha2 * wc2                    # eq. 12
    else:
        th1 = th2 = 0.0 * q1
    qd1, qd1_dot, qd1_ddot = reference_signal(P, t, 1)
    qd2, qd2_dot, qd2_ddot = reference_signal(P, t, 2)
    if mode == "passive":
        tau1 = tau2 = 0.0 * q1
    elif mode == "driven":
        tau1, tau2 = P.clip(s[4], P.tau_max1), P.clip(s[5], P.tau_max2)       # the held torque, limited
    else:
        v1 = qd1_ddot - P.kd1 * (wc1 - qd1_dot) - P.kp1 * (qc1 - qd1) - th1  # eq. 18, 29
        v2 = qd2_ddot - P.kd2 * (wc2 - qd2_dot) - P.kp2 * (qc2 - qd2) - th2
        tau1 = P.clip(Mc11 * v1 + Mc12 * v2 + cc1 + Gc1, P.tau_max1)          # eq. 19, 28; actuator limit
        tau2 = P.clip(Mc12 * v1 + Mc22 * v2 + cc2 + Gc2, P.tau_max2)
    td1, td2 = interaction_torque(P, q1, q1dot, q2, q2dot, on)
    M11, M12, M22, c1, c2, G1, G2 = model_terms(P, P.plant, variant, q1, q1dot, q2, q2dot)
    f1 = P.friction_b1 * q1dot + P.friction_fc1 * P.tanh(q1dot / P.eps)        # unmodelled plant friction
    f2 = P.friction_b2 * q2dot + P.friction_fc2 * P.tanh(q2dot / P.eps)
    a1, a2 = solve(M11, M12, M22, tau1 + td1 - c1 - G1 - f1, tau2 + td2 - c2 - G2 - f2)  # eq. 1
    d = [q1dot, a1, q2dot, a2] + ([0.0 * q1, 0.0 * q1] if mode == "driven" else [])
    if has_do:
        Phi1, Phi2 = solve(Mc11, Mc12, Mc22, tau1 - cc1 - Gc1, tau2 - cc2 - Gc2)  # eq. 10
        if mode == "hgo_do":
            e1, e2 = qc1 - q1, qc2 - q2                                        # eq. 27, docs/design.md 6
            d += [wc1 - 2 * P.theta1 * e1, Phi1 + P.beta * th1 - P.theta1**2 * e1,
                  wc2 - 2 * P.theta2 * e2, Phi2 + P.beta * th2 - P.theta2**2 * e2]
        if momentum:
            # xi_dot = u + C^T w - G + r, with C^T w = b sin q2 [0, w1 (w2 - w1)] for both variants
            b = P.ctrl.m2 * P.ctrl.l1 * P.ctrl.d2 * P.sin(qc2)
            d += [tau1 - Gc1 + r1, tau2 + b * wc1 * (wc2 - wc1) - Gc2 + r2]
        else:
            d += [-P.alpha1 * (z1 + P.alpha1 * wc1) - P.alpha1 * Phi1,             # eq. 12
                  -P.alpha2 * (z2 + P.alpha2 * wc2) - P.alpha2 * Phi2]
    outputs = [tau1, tau2, td1, td2, th1, th2, Mc11 * th1 + Mc12 * th2, Mc12 * th1 + Mc22 * th2,  # eq. 17
               qd1, qd1_dot, qd2, qd2_dot]
    return d, outputs


def rk4_step(mode, variant, t, s, P, on, h):
    """One classical RK4 step: s + h/6 (k1 + 2 k2 + 2 k3 + k4), componentwise."""
    def f(tt, ss):
        return closed_loop(mode, variant, tt, ss, P, on)[0]
    half = 0.5 * h
    k1 = f(t, s)
    k2 = f(t + half, [x + half * k for x, k in zip(s, k1)])
    k3 = f(t + half, [x + half * k for x, k in zip(s, k2)])
    k4 = f(t + h, [x + h * k for x, k in zip(s, k3)])
    return [x + (h / 6.0) * (a + 2.0 * b + 2.0 * c + d) for x, a, b, c, d in zip(s, k1, k2, k3, k4)]


def _run(mode, variant, P, s, h, n_steps, k_on, store):
    states, outputs = [], []
    for k in range(n_steps + 1):
        on = 1.0 if k >= k_on else 0.0
        if store:
            states.append(s)
            outputs.append(closed_loop(mode, variant, k * h, s, P, on)[1])
        if k < n_steps:
            s = rk4_step(mode, variant, k * h, s, P, on, h)
    return s, states, outputs


def simulate(scenario, store=True):
    """One scenario on the reference, in Python floats: (t, states (n+1, k), outputs (n+1, 12))."""
    from ..scenario.desired import from_scenario
    P = prepare(scenario.params(), from_scenario(scenario))
    s = [float(v) for v in scenario.initial_state()]
    final, states, outputs = _run(scenario.kernel_mode, scenario.model, P, s, scenario.h, scenario.n_steps,
                                  scenario.k_on, store)
    if not store:
        return np.array(final)
    return np.arange(scenario.n_steps + 1) * scenario.h, np.array(states), np.array(outputs)


def run_batch(mode, variant, params, x0, h, n_steps, k_on, store=False):
    """A batch in one vectorized RK4: params (N,) records, x0 (N, k).

    Returns the final states (N, k), and with store=True also the states
    (N, n_steps+1, k) and outputs (N, n_steps+1, 12).
    """
    P = prepare(np.atleast_1d(params))
    x0 = np.asarray(x0, dtype=float)
    s = [np.ascontiguousarray(x0[:, i]) for i in range(x0.shape[1])]
    final, states, outputs = _run(mode, variant, P, s, h, n_steps, k_on, store)
    final = np.column_stack(final)
    if not store:
        return final
    return (final, np.stack([np.column_stack(x) for x in states], axis=1),
            np.stack([np.column_stack(y) for y in outputs], axis=1))
