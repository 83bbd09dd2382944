"""The embedded controller's kernels: observers and flatness law of one sample (DESIGN.md sections 4-6).

The board measures q (and, for the full-state configurations, qdot) once per
sample period Ts and holds the torque in between. Its observers are the
continuous ones of observers.py integrated over Ts with the torque u held, so
Phi(xhat, u) is evaluated in full: u is the held torque, not the flatness
torque of the current estimate, and does not cancel to v.
"""
import sympy as sp

from . import controller, observers
from .kernels import Kernel, N, evaluate, interleave, syms, vec

_S = syms(N)
ALPHA, CTRL, KD, KP, THETA = _S.alpha, _S.ctrl, _S.kd, _S.kp, _S.theta
REF_AMP, REF_FREQ, REF_OFFSET = _S.ref_amp, _S.ref_freq, _S.ref_offset

MODEL_FIELDS = [("m", N, "link masses [kg]"), ("l", N, "link lengths [m]"),
                ("d", N, "centre-of-mass distances [m]"), ("I", N, "link inertias [kg m^2]"),
                ("g", None, "gravity [m/s^2]")]
PARAM_FIELDS = [("model", "model", "the controller's model of the leg"),
                ("kp", N, "position gains [1/s^2]"), ("kd", N, "velocity gains [1/s]"),
                ("alpha", N, "disturbance observer gains [1/s]"), ("theta", N, "high-gain observer gains [1/s]"),
                ("ref_amp", N, "reference amplitudes [rad]"), ("ref_freq", N, "reference frequencies [rad/s]"),
                ("ref_offset", N, "reference offsets [rad]"), ("Ts", None, "sample period [s]")]
CONFIGS = ["NOMINAL", "DO", "HGO_DO", "HGO_DO_FB"]     # the scenarios' four controller configurations
N_OBS = 4 * N                                           # qhat, what per joint, then z, then eta (filtered HGO)


def loads():
    out = {}
    for i in range(N):
        for sym, name in [(CTRL.m, "model.m"), (CTRL.l, "model.l"), (CTRL.d, "model.d"), (CTRL.I, "model.I"),
                          (KP, "kp"), (KD, "kd"), (ALPHA, "alpha"), (THETA, "theta"), (REF_AMP, "ref_amp"),
                          (REF_FREQ, "ref_freq"), (REF_OFFSET, "ref_offset")]:
            out[sym[i]] = f"p->{name}[{i}]"
    out[CTRL.g] = "p->model.g"
    return out


def kernel(name, doc, inputs, outputs, out_names):
    ld = {**loads(), **{s: f"in[{i}]" for i, s in enumerate(inputs)}}
    return Kernel(name, doc, "ctrl", ld, list(outputs), out_names, [str(s) for s in inputs])


def controller_kernels():
    """obs_hgo, obs_fhgo, obs_do, estimates and flatness, for the lagrangian model."""
    qhat, what, z, qm, u = vec("qhat"), vec("what"), vec("z"), vec("qm"), vec("u")
    q, w, tauhat = vec("q"), vec("w"), vec("tauhat")
    beta, t = sp.Symbol("beta", real=True), sp.Symbol("t", real=True)
    eh = evaluate("lagrangian", qhat, what, CTRL)
    Phi_hat = observers.phi(eh.M, eh.c, eh.G, u)
    th_hat = observers.do_estimate(z, what, ALPHA)
    qhat_dot, what_dot = observers.hgo_rhs(qhat, what, qm, Phi_hat, THETA, th_hat, beta)
    zdot_hat = observers.do_rhs(z, what, Phi_hat, ALPHA)
    eta = vec("eta")
    fq_dot, fw_dot, eta_dot = observers.filtered_hgo_rhs(qhat, what, eta, qm, Phi_hat, THETA, th_hat, beta)
    em = evaluate("lagrangian", q, w, CTRL)
    Phi_m = observers.phi(em.M, em.c, em.G, u)
    th = observers.do_estimate(z, w, ALPHA)
    ref = controller.reference(t, REF_AMP, REF_FREQ, REF_OFFSET)
    v = controller.flatness_v(q, w, ref, KP, KD, tauhat)
    tau = controller.flatness_tau(em.M, em.c, em.G, v)
    names = lambda base: [f"{base}{i + 1}" for i in range(N)]   # noqa: E731
    return [
        kernel("obs_hgo", "HGO (27) and DO (12) on the estimate, torque u held; beta: HGO fed tauhat",
               [*interleave(qhat, what), *z, *qm, *u, beta], [*interleave(qhat_dot, what_dot), *zdot_hat],
               [*interleave(names("qhat_dot"), names("what_dot")), *names("zdot")]),
        kernel("obs_fhgo", "filtered HGO (innovation low-pass, triple pole at -theta) and DO (12), torque u held",
               [*interleave(qhat, what), *z, *eta, *qm, *u, beta], [*interleave(fq_dot, fw_dot), *zdot_hat, *eta_dot],
               [*interleave(names("qhat_dot"), names("what_dot")), *names("zdot"), *names("eta_dot")]),
        kernel("obs_do", "DO (12) on measured q, qdot, torque u held", [*z, *interleave(q, w), *u],
               list(observers.do_rhs(z, w, Phi_m, ALPHA)), names("zdot")),
        kernel("estimates", "tauhat = z + alpha w (12) and its torque form M(q) tauhat (17)",
               [*z, *interleave(q, w)], [*th, *(em.M * th)], [*names("tauhat"), *names("tauhat_d")]),
        kernel("flatness", "flatness torque (18-19, 28-29) at time t from (q, w) and tauhat",
               [t, *interleave(q, w), *tauhat], list(tau), names("tau")),
    ]
