"""The hgo-do closed loop of docs/design.md, written once for the peers of `make bench` (issue 16).

Written by hand from docs/design.md sections 2-6 (eq. 1-2 with erratum 1
for the Lagrangian M12 and G2, eq. 7-9 with erratum 4 for tau_d, eq. 12 the
DO, eq. 18-19/28-29 the flatness controller on the estimate, eq. 27 the HGO
as printed: Phi = M^-1 (tau - c - G), hgo_uses_tauhat = 0), over a flat
parameter vector (PARAMS) so that the same function serves every peer:
numba compiles it with math.sin/cos, CasADi and SymForce trace it with their
symbolic sin/cos (`specialise`). State order as exogen's hgo_do kernel:
[q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2].
"""
import types

import numpy as np

MODEL = ["m1", "m2", "l1", "l2", "d1", "d2", "I1", "I2", "g"]
GAINS = ["kp1", "kp2", "kd1", "kd2", "alpha1", "alpha2", "theta1", "theta2", "amp1", "amp2", "freq1", "freq2",
         "offset1", "offset2", "k11", "k12", "k21", "k22", "r11", "r12", "r21", "r22", "tau_load1", "tau_load2"]
#: the rhs's parameter vector: the plant's model, the controller's model, then the gains
PARAMS = [f"plant_{k}" for k in MODEL] + [f"ctrl_{k}" for k in MODEL] + GAINS
N_STATE = 10


def model_terms(m1, m2, l1, d1, d2, I1, I2, g, q1, w1, q2, w2):
    """(M11, M12, M22, c1, c2, G1, G2) of the Lagrangian model (section 2, erratum 1: phi2 = q1 - q2)."""
    s2, c2 = sin(q2), cos(q2)  # noqa: F821 (bound by specialise)
    s1 = sin(q1)  # noqa: F821
    s12 = sin(q1 - q2)  # noqa: F821
    b = m2 * l1 * d2
    M11 = m1 * d1 * d1 + I1 + m2 * (l1 * l1 + d2 * d2 + 2.0 * l1 * d2 * c2) + I2
    M12 = -(m2 * (d2 * d2 + l1 * d2 * c2) + I2)
    M22 = m2 * d2 * d2 + I2
    return (M11, M12, M22, -b * s2 * w2 * (2.0 * w1 - w2), b * s2 * w1 * w1,
            (m1 * g * d1 + m2 * g * l1) * s1 + m2 * g * d2 * s12, -m2 * g * d2 * s12)


def rhs(t, x, p, on):
    """The hgo-do closed-loop derivative (10 entries) at time t, the load on (1.0) or off (0.0)."""
    q1, w1, q2, w2, qh1, wh1, qh2, wh2, z1, z2 = (x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8], x[9])
    Mh11, Mh12, Mh22, ch1, ch2, Gh1, Gh2 = model_terms(p[9], p[10], p[11], p[13], p[14], p[15], p[16], p[17],
                                                       qh1, wh1, qh2, wh2)
    A1, A2, f1, f2, o1, o2 = p[26], p[27], p[28], p[29], p[30], p[31]
    sr1, sr2 = sin(f1 * t), sin(f2 * t)  # noqa: F821
    cr1, cr2 = cos(f1 * t), cos(f2 * t)  # noqa: F821
    th1, th2 = z1 + p[22] * wh1, z2 + p[23] * wh2                                          # eq. 12
    v1 = -A1 * f1 * f1 * sr1 - p[20] * (wh1 - A1 * f1 * cr1) - p[18] * (qh1 - A1 * sr1 - o1) - th1   # eq. 18, 29
    v2 = -A2 * f2 * f2 * sr2 - p[21] * (wh2 - A2 * f2 * cr2) - p[19] * (qh2 - A2 * sr2 - o2) - th2
    tau1 = Mh11 * v1 + Mh12 * v2 + ch1 + Gh1                                               # eq. 19, 28
    tau2 = Mh12 * v1 + Mh22 * v2 + ch2 + Gh2
    M11, M12, M22, c1, c2, G1, G2 = model_terms(p[0], p[1], p[2], p[4], p[5], p[6], p[7], p[8], q1, w1, q2, w2)
    l1, l2 = p[2], p[3]
    Fx = p[32] * (q1 - p[36] * w1) + p[34] * (q2 - p[38] * w2)                             # eq. 7-8
    Fy = p[33] * (q1 - p[37] * w1) + p[35] * (q2 - p[39] * w2)
    cq1, sq1, cq12, sq12 = cos(q1), sin(q1), cos(q1 - q2), sin(q1 - q2)  # noqa: F821
    td1 = on * ((l1 * cq1 + l2 * cq12) * Fx + (l1 * sq1 + l2 * sq12) * Fy + p[40])          # erratum 4
    td2 = on * (-l2 * cq12 * Fx - l2 * sq12 * Fy + p[41])
    r1, r2 = tau1 + td1 - c1 - G1, tau2 + td2 - c2 - G2
    det = M11 * M22 - M12 * M12                                                             # eq. 1, 4
    a1, a2 = (M22 * r1 - M12 * r2) / det, (M11 * r2 - M12 * r1) / det
    u1, u2 = tau1 - ch1 - Gh1, tau2 - ch2 - Gh2
    deth = Mh11 * Mh22 - Mh12 * Mh12
    Phi1, Phi2 = (Mh22 * u1 - Mh12 * u2) / deth, (Mh11 * u2 - Mh12 * u1) / deth            # eq. 10
    e1, e2 = qh1 - q1, qh2 - q2
    return (w1, a1, w2, a2,
            wh1 - 2.0 * p[24] * e1, Phi1 - p[24] * p[24] * e1,                              # eq. 27
            wh2 - 2.0 * p[25] * e2, Phi2 - p[25] * p[25] * e2,
            -p[22] * th1 - p[22] * Phi1, -p[23] * th2 - p[23] * Phi2)                      # eq. 12


def specialise(sin, cos, wrap=lambda f: f):
    """rhs with these sin and cos (math's, CasADi's, SymForce's); wrap each function (numba.njit)."""
    ns = {"sin": sin, "cos": cos}
    ns["model_terms"] = wrap(types.FunctionType(model_terms.__code__, ns, "model_terms"))
    return wrap(types.FunctionType(rhs.__code__, ns, "rhs"))


def supported(sc) -> str | None:
    """Why the peers cannot run scenario sc (None: they can): they implement hgo-do on exo2 as printed."""
    p = sc.params()
    if sc.kernel_mode != "hgo_do" or sc.model != "lagrangian" or sc.n_joints != 2:
        return f"the peers implement exo2's Lagrangian hgo_do closed loop, not {sc.kernel_mode}/{sc.model}"
    if float(p["hgo_uses_tauhat"]) != 0.0 or np.any(p["friction_b"] != 0) or np.any(p["friction_fc"] != 0) \
            or np.any(np.isfinite(p["tau_max"])):
        return "the peers implement the ideal loop: no friction, no actuator limit, HGO as printed"
    if sc.rate_hz or sc.data["interaction"]["delay"] == "exact":
        return "the peers implement the continuous controller and the Taylor delay (eq. 9)"
    return None


def vector(sc) -> np.ndarray:
    """The scenario's parameters in PARAMS order."""
    p = sc.params()
    model = [np.concatenate([p[where][k] for k in "mldI"] + [[p[where]["g"]]]) for where in ("plant", "ctrl")]
    gains = [p[k] for k in ("kp", "kd", "alpha", "theta", "ref_amp", "ref_freq", "ref_offset")]
    out = np.concatenate(model + gains + [p["k"].ravel(), p["r"].ravel(), p["tau_load"]]).astype(float)
    assert out.shape == (len(PARAMS),)
    return out
