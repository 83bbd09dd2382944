"""The embedded controller's kernels: observers and flatness law of one sample (docs/design.md sections 4-6).

The board measures q (and, for the full-state configurations, qdot) once per
sample period Ts and holds the torque in between. Its observers are the
continuous ones of observers.py integrated over Ts with the torque u held, so
Phi(xhat, u) is evaluated in full: u is the held torque, not the flatness
torque of the current estimate, and does not cancel to v.

`controller_kernels(spec)` derives them for any model file's chain (n joints;
the reference q_d, qdot_d, qddot_d of the sample is an input of the flatness
kernel).
"""
import sympy as sp

from . import controller, observers
from .emit import scalar_read
from .kernels import Arg, Is, Kernel, Param, evaluate, interleave, syms, vec
from .linalg import Factor, used
from .systems import solve_form

CONFIGS = ["NOMINAL", "DO", "HGO_DO", "HGO_DO_FB"]     # the scenarios' four controller configurations
STATUS = {"OK": 0, "SATURATED": 1, "BAD_MEASUREMENT": 2, "BAD_STATE": 3}


def param_fields(n):
    """Members of NAME_controller_params before the three ints (config, method, observer)."""
    return [("model", "model", "the controller's model of the chain"),
            ("kp", n, "position gains [1/s^2]"), ("kd", n, "velocity gains [1/s]"),
            ("alpha", n, "disturbance observer gains [1/s]"), ("theta", n, "high-gain observer gains [1/s]"),
            ("tau_max", n, "actuator limit |tau_i| <= tau_max_i [N m] (INFINITY or a large number: none)"),
            ("Ts", None, "sample period [s]")]


def loads(n):
    """The record members of the controller's parameter symbols: p->model.m[i], p->kp[i], ..."""
    S = syms(n)
    out = {}
    for i in range(n):
        for sym, path in [(S.ctrl.m, ("model", "m")), (S.ctrl.l, ("model", "l")), (S.ctrl.d, ("model", "d")),
                          (S.ctrl.d_perp, ("model", "d_perp")), (S.ctrl.I, ("model", "I")), (S.kp, ("kp",)),
                          (S.kd, ("kd",)), (S.alpha, ("alpha",)), (S.theta, ("theta",))]:
            out[sym[i]] = Param((*path, i))
    out[S.ctrl.g] = Param(("model", "g"))
    return out


def kernel(name, doc, signature, inputs, outputs, out_names, n, defs=()):
    """A controller kernel; inputs: [(symbol, its read)] (the arrays of the signature, derive/emit_controller.py);
    defs: its intermediate assignments (linalg.Factor)."""
    ld = {**loads(n), **dict(inputs)}
    return Kernel(name, doc, signature, ld, list(outputs), out_names, [f"{s}={scalar_read(a)}" for s, a in inputs],
                  defs=list(defs))


def _reads(array, symbols, stride=1, offset=0):
    return [(s, Arg(array, offset + stride * i)) for i, s in enumerate(symbols)]


def observer_kernels(spec):
    """obs_hgo (HGO eq. 27 + DO eq. 12), obs_fhgo (filtered HGO + DO), obs_do (DO eq. 12 on measurements).

    Each reads the observer state s[4n], the measurement qm (and wm), the held torque u, and writes the
    whole derivative ds[4n] (zero for the states it does not use). beta = 1: the HGO fed tauhat (HGO_DO_FB).
    """
    n, chain = spec.n, spec.chain
    S = syms(n)
    form = solve_form(chain, spec.variants)[0]
    qhat, what, z, qm, u, eta = (vec(s, n) for s in ("qhat", "what", "z", "qm", "u", "eta"))
    w = vec("w", n)
    beta = sp.Symbol("beta", real=True)
    eh = evaluate("lagrangian", qhat, what, S.ctrl, chain).terms
    em = evaluate("lagrangian", qm, w, S.ctrl, chain).terms
    hat_defs, m_defs = list(eh.defs), list(em.defs)
    Phi_hat = observers.phi(Factor(eh.M, hat_defs, "M", form), eh.c, eh.G, u)
    th_hat = observers.do_estimate(z, what, S.alpha)
    qhat_dot, what_dot = observers.hgo_rhs(qhat, what, qm, Phi_hat, S.theta, th_hat, beta)
    zdot_hat = observers.do_rhs(z, what, Phi_hat, S.alpha)
    fq_dot, fw_dot, eta_dot = observers.filtered_hgo_rhs(qhat, what, eta, qm, Phi_hat, S.theta, th_hat, beta)
    Phi_m = observers.phi(Factor(em.M, m_defs, "M", form), em.c, em.G, u)
    names = lambda base: [f"{base}{i + 1}" for i in range(n)]   # noqa: E731
    ds = [*interleave(names("qhat_dot"), names("what_dot")), *names("zdot"), *names("eta_dot")]
    state = (_reads("s", qhat, 2) + _reads("s", what, 2, 1) + _reads("s", z, 1, 2 * n) + _reads("s", eta, 1, 3 * n))
    common = _reads("qm", qm) + _reads("u", u) + [(beta, Is(("config",), CONFIGS.index("HGO_DO_FB")))]
    zero = [sp.Integer(0)] * n
    return [
        kernel("obs_hgo", "HGO (27) and DO (12) on the estimate, torque u held; beta: HGO fed tauhat", "obs",
               state + common, [*interleave(qhat_dot, what_dot), *zdot_hat, *zero], ds, n, hat_defs),
        kernel("obs_fhgo", "filtered HGO (innovation low-pass, triple pole at -theta) and DO (12), torque u held",
               "obs", state + common, [*interleave(fq_dot, fw_dot), *zdot_hat, *eta_dot], ds, n, hat_defs),
        kernel("obs_do", "DO (12) on the measured q, qdot, torque u held", "obs",
               _reads("s", z, 1, 2 * n) + _reads("qm", qm) + _reads("wm", w) + _reads("u", u),
               [*zero, *zero, *observers.do_rhs(z, w, Phi_m, S.alpha), *zero], ds, n, m_defs),
    ]


def controller_kernels(spec):
    """The kernels of model `spec` (a ModelSpec): observers, estimates (eq. 12, 17), flatness law (eq. 18-19,
    28-29) with the sample's reference q_d, qdot_d, qddot_d as inputs; the controller's model is spec.chain."""
    n = spec.n
    S = syms(n)
    z, q, w, tauhat = vec("z", n), vec("q", n), vec("w", n), vec("tauhat", n)
    qd, qd_dot, qd_ddot = vec("qd", n), vec("qd_dot", n), vec("qd_ddot", n)
    em = evaluate("lagrangian", q, w, S.ctrl, spec.chain).terms
    th = observers.do_estimate(z, w, S.alpha)
    v = controller.flatness_v(q, w, (qd, qd_dot, qd_ddot), S.kp, S.kd, tauhat)
    tau = controller.flatness_tau(em.M, em.c, em.G, v)
    names = lambda base: [f"{base}{i + 1}" for i in range(n)]   # noqa: E731
    x = _reads("x", q, 2) + _reads("x", w, 2, 1)
    return observer_kernels(spec) + [
        kernel("estimates", "tauhat = z + alpha w (12) and its torque form M(q) tauhat (17)", "est",
               x + _reads("z", z), [*th, *(em.M * th)], [*names("tauhat"), *names("tauhat_d")], n,
               used(em.defs, em.M)),
        kernel("flatness", "flatness torque (18-19, 28-29) from (q, w), tauhat and the reference q_d, qdot_d, qddot_d",
               "flat", x + _reads("tauhat", tauhat) + _reads("qd", qd) + _reads("qd_dot", qd_dot)
               + _reads("qd_ddot", qd_ddot), list(tau), names("tau"), n, used(em.defs, tau)),
    ]


# --- legacy: the 2-DoF exo_controller.{c,h} of the runtime (reference inside the step) ---
