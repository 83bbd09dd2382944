"""The catalogue of kernels: symbolic expressions and where each input comes from.

Every kernel is a SymPy description only (inputs, outputs); `emit.py` prints it.
Two C signatures exist:

- block:  void NAME(const double *in, const exo_params *p, double *out)
- loop:   void NAME(double t, const double *state, const exo_params *p,
                    int dist_on, double *out)

Model kernels (M, c, G, Minv, f, g, foot, J, tau_d) read the plant's
parameters `p->plant`; controller and observer kernels (Phi, flatness, DO,
HGO) read the controller's model `p->ctrl`. Closed loops use both, so
plant/model mismatch needs no regeneration.
"""
import functools
import re
from dataclasses import dataclass, field

import sympy as sp

from . import controller, interaction, observers
from .linalg import inverse, solve
from .model import EXO2, VARIANTS, ModelParams, model

#: joints of the full 2-DoF build (models/exo2.toml); every other function takes n
N = EXO2.n


@dataclass
class Kernel:
    """One emitted C function: `loads` maps each input symbol to the C that reads it."""

    name: str
    doc: str
    signature: str                  # "block" or "loop"
    loads: dict
    outputs: list
    out_names: list
    in_names: list = field(default_factory=list)
    calls: tuple = None             # a wrapper: (kernel it calls, sin/cos it computes for it) (stage_kernels)

    @property
    def n_in(self):
        return len(self.in_names)

    @property
    def n_out(self):
        return len(self.outputs)


# --- the parameter struct ---------------------------------------------------

def model_fields(n):
    """Members of the model struct NAME_model (one set of link parameters)."""
    return [("m", n, "link masses [kg]"), ("l", n, "link lengths [m]"),
            ("d", n, "centre-of-mass distances from the proximal joint [m]"),
            ("I", n, "link inertias about the centre of mass [kg m^2]"),
            ("g", None, "gravity [m/s^2]")]


#: members of the full build's parameter struct that only the extended kernels (rhsx_, recordx_) read
EXTENDED_FIELDS = ("friction_b", "friction_fc", "friction_eps", "tau_max")


def param_fields(n, extended=True):
    """Members of the parameter struct NAME_params; extended=False: the ideal plant and actuator only."""
    fields = [("plant", "model", "the simulated plant"),
              ("ctrl", "model", "the controller's and observers' model of it"),
              ("kp", n, "position gains [1/s^2]"), ("kd", n, "velocity gains [1/s]"),
              ("alpha", n, "disturbance observer gains [1/s]"), ("theta", n, "high-gain observer gains [1/s]"),
              ("ref_amp", n, "reference amplitudes [rad]"), ("ref_freq", n, "reference frequencies [rad/s]"),
              ("ref_offset", n, "reference offsets [rad]"),
              ("k", (n, 2), "k[i][j]: stiffness of joint i's angle in force component j (x, y) [N/rad]"),
              ("r", (n, 2), "r[i][j]: delay of joint i's angle in force component j [s]"),
              ("tau_load", n, "load torque step [N m]"), ("t_on", None, "disturbance onset [s]"),
              ("friction_b", n, "plant viscous friction b [N m s/rad] (unmodelled by the controller)"),
              ("friction_fc", n, "plant Coulomb friction Fc [N m]: Fc tanh(qdot / eps)"),
              ("friction_eps", None, "velocity scale eps of the smooth Coulomb term [rad/s]"),
              ("tau_max", n, "actuator limit: |tau| <= tau_max [N m] (infinity: none)"),
              ("hgo_uses_tauhat", None, "1: HGO fed by the DO estimate, 0: as printed (DESIGN.md section 6)")]
    return [f for f in fields if extended or f[0] not in EXTENDED_FIELDS]


MODEL_FIELDS, PARAM_FIELDS = model_fields(N), param_fields(N)


def flat_layout():
    """C access of every double in the full build's exo_params, in memory order (the struct has doubles only)."""
    out = []
    for name, shape, _ in PARAM_FIELDS:
        if isinstance(shape, str):
            for fname, fshape, _ in MODEL_FIELDS:
                out += [f"p->{name}.{fname}"] if fshape is None else [f"p->{name}.{fname}[{i}]" for i in range(fshape)]
        elif shape is None:
            out.append(f"p->{name}")
        elif isinstance(shape, tuple):
            out += [f"p->{name}[{i}][{j}]" for i in range(shape[0]) for j in range(shape[1])]
        else:
            out += [f"p->{name}[{i}]" for i in range(shape)]
    return out


def model_loads(par, where):
    loads = {}
    for i in range(len(par.m)):
        loads[par.m[i]] = f"{where}.m[{i}]"
        loads[par.l[i]] = f"{where}.l[{i}]"
        loads[par.d[i]] = f"{where}.d[{i}]"
        loads[par.I[i]] = f"{where}.I[{i}]"
    loads[par.g] = f"{where}.g"
    return loads


def vec(name, n=N):
    return sp.Matrix([sp.Symbol(f"{name}{i + 1}", real=True) for i in range(n)])


@dataclass(eq=False)
class Syms:
    """The symbols of one n-joint parameter struct, and the C that reads each (loads)."""

    n: int
    plant: ModelParams
    ctrl: ModelParams
    ip: interaction.InteractionParams
    kp: sp.Matrix
    kd: sp.Matrix
    alpha: sp.Matrix
    theta: sp.Matrix
    ref_amp: sp.Matrix
    ref_freq: sp.Matrix
    ref_offset: sp.Matrix
    friction_b: sp.Matrix
    friction_fc: sp.Matrix
    tau_max: sp.Matrix
    t_on: sp.Symbol = sp.Symbol("t_on", real=True)
    uses_tauhat: sp.Symbol = sp.Symbol("hgo_uses_tauhat", real=True)
    friction_eps: sp.Symbol = sp.Symbol("friction_eps", positive=True)

    @property
    def loads(self):
        out = {**model_loads(self.plant, "p->plant"), **model_loads(self.ctrl, "p->ctrl"), self.t_on: "p->t_on",
               self.uses_tauhat: "p->hgo_uses_tauhat", self.friction_eps: "p->friction_eps"}
        for i in range(self.n):
            for name in ("kp", "kd", "alpha", "theta", "ref_amp", "ref_freq", "ref_offset", "tau_load", "friction_b",
                         "friction_fc", "tau_max"):
                sym = self.ip.tau_load if name == "tau_load" else getattr(self, name)
                out[sym[i]] = f"p->{name}[{i}]"
            for j in range(2):
                out[self.ip.k[i, j]] = f"p->k[{i}][{j}]"
                out[self.ip.r[i, j]] = f"p->r[{i}][{j}]"
        return out


@functools.lru_cache(maxsize=None)
def syms(n):
    """The parameter symbols of an n-joint chain (the same Symbols on every call)."""
    return Syms(n, ModelParams.symbols(n, "plant_"), ModelParams.symbols(n, "ctrl_"),
                interaction.InteractionParams.symbols(n), *(vec(name, n) for name in (
                    "kp", "kd", "alpha", "theta", "ref_amp", "ref_freq", "ref_offset", "friction_b", "friction_fc",
                    "tau_max")))


T, ON = sp.Symbol("t", real=True), sp.Symbol("dist_on", real=True)


# --- evaluating a model at a state with a parameter set ---------------------

class Evaluated:
    """A model's terms at one state vector (q, qdot) with one parameter set; Minv and det on demand."""

    def __init__(self, mdl, q, qdot, par):
        sub = {mdl.q[i]: q[i] for i in range(mdl.n)}
        sub.update({mdl.qdot[i]: qdot[i] for i in range(mdl.n)})
        sub.update(dict(zip(mdl.params.all(), par.all())))
        self.M, self.C, self.c, self.G = (e.xreplace(sub) for e in (mdl.M, mdl.C, mdl.c, mdl.G))
        self.foot, self.J = mdl.foot.xreplace(sub), interaction.jacobian(mdl).xreplace(sub)

    @functools.cached_property
    def _inverse(self):
        return inverse(self.M)

    @property
    def Minv(self):
        return self._inverse[0]

    @property
    def det(self):
        return self._inverse[1]


def evaluate(variant, q, qdot, par, chain=EXO2):
    return Evaluated(model(variant, chain), q, qdot, par)


def interleave(q, w):
    return [e for pair in zip(q, w) for e in pair]


def in_loads(name, symbols):
    return {s: f"{name}[{i}]" for i, s in enumerate(symbols)}


def flat(mat):
    return list(mat.reshape(mat.shape[0] * mat.shape[1], 1))


# --- building-block kernels -------------------------------------------------

def block(name, doc, inputs, outputs, out_names):
    loads = {**syms(N).loads, **in_loads("in", inputs)}
    return Kernel(name, doc, "block", loads, list(outputs), out_names, [str(s) for s in inputs])


def matrix_names(name, rows, cols):
    return [f"{name}{i + 1}{j + 1}" for i in range(rows) for j in range(cols)]


def block_kernels(variant):
    """The full build's building blocks of one variant (2-DoF): model, observers, controller, interaction."""
    S = syms(N)
    PLANT, CTRL, IP, THETA, ALPHA, KP, KD = S.plant, S.ctrl, S.ip, S.theta, S.alpha, S.kp, S.kd
    q, qdot, u = vec("q"), vec("qdot"), vec("u")
    x = interleave(q, qdot)
    e = evaluate(variant, q, qdot, PLANT)
    ec = evaluate(variant, q, qdot, CTRL)
    Phi = observers.phi(ec.M, ec.c, ec.G, u)
    z, tauhat = vec("z"), vec("tauhat")
    qhat, what, qm = vec("qhat"), vec("what"), vec("qm")
    xhat = interleave(qhat, what)
    eh = evaluate(variant, qhat, what, CTRL)
    Phi_hat = observers.phi(eh.M, eh.c, eh.G, u)
    qhat_dot, what_dot = observers.hgo_rhs(qhat, what, qm, Phi_hat, THETA, tauhat, S.uses_tauhat)
    ref = controller.reference(T, S.ref_amp, S.ref_freq, S.ref_offset)
    v = controller.flatness_v(q, qdot, ref, KP, KD, tauhat)
    tau = controller.flatness_tau(ec.M, ec.c, ec.G, v)
    names = [f"q{i + 1}" for i in range(N)]
    v_ = variant
    return [
        block(f"{v_}_M", "inertia matrix M(q), row-major (eq. 1)", list(q), flat(e.M), matrix_names("M", N, N)),
        block(f"{v_}_c", "Coriolis vector c(q, qdot) = C qdot (eq. 1)", [*q, *qdot], list(e.c),
              [f"c{i + 1}" for i in range(N)]),
        block(f"{v_}_G", "gravity vector G(q) (eq. 1)", list(q), list(e.G), [f"G{i + 1}" for i in range(N)]),
        block(f"{v_}_det", "det M(q) (eq. 4)", list(q), [e.det], ["det"]),
        block(f"{v_}_Minv", "M(q)^-1, row-major (eq. 4)", list(q), flat(e.Minv), matrix_names("Minv", N, N)),
        block(f"{v_}_f", "f = -Minv (c + G): f2, f4 (eq. 3-4)", x, list(-e.Minv * (e.c + e.G)),
              [f"f{2 * i + 2}" for i in range(N)]),
        block(f"{v_}_g", "g = Minv: g21, g22, g41, g42 (eq. 3-4)", list(q), flat(e.Minv),
              [f"g{2 * i + 2}{j + 1}" for i in range(N) for j in range(N)]),
        block(f"{v_}_Phi", "Phi(x, u) = Minv (u - c - G), controller's model (eq. 10)", [*x, *u], list(Phi),
              [f"Phi{i + 1}" for i in range(N)]),
        block(f"{v_}_do_rhs", "disturbance observer zdot (eq. 12, DESIGN.md section 4), w = qdot input",
              [*z, *x, *u], list(observers.do_rhs(z, qdot, Phi, ALPHA)), [f"z{i + 1}dot" for i in range(N)]),
        block(f"{v_}_hgo_rhs", "high-gain observer xhat_dot (eq. 27, DESIGN.md section 6), qm measured",
              [*xhat, *qm, *u, *tauhat], interleave(qhat_dot, what_dot),
              interleave([f"qhat{i + 1}dot" for i in range(N)], [f"what{i + 1}dot" for i in range(N)])),
        block(f"{v_}_flatness", "flatness torque tau = M v + c + G, controller's model (eq. 18-19, 28-29)",
              [T, *x, *tauhat], list(tau), [f"tau{i + 1}" for i in range(N)]),
    ] + ([] if variant != VARIANTS[0] else [
        block("foot", "interaction point (x, y) relative to the hip's x (eq. 5, erratum 3)", list(q), list(e.foot),
              ["x", "y"]),
        block("J", "J = d(x, y)/dq, row-major (eq. 6, erratum 4)", list(q), flat(e.J), matrix_names("J", 2, N)),
        block("tau_d_taylor", "tau_d = on (J^T F + tau_load), Taylor delay (eq. 7-9)", [*x, ON],
              list(interaction.tau_d(e.J, interaction.force_taylor(IP, q, qdot), IP, ON)),
              [f"tau_d{i + 1}" for i in range(N)]),
        block("tau_d_delayed", "tau_d = on (J^T F + tau_load), F from q_i(t - r_ij) inputs (eq. 5-6)",
              [*q, *flat(interaction.delayed_symbols(N)), ON],
              list(interaction.tau_d(e.J, interaction.force_delayed(IP, interaction.delayed_symbols(N)), IP, ON)),
              [f"tau_d{i + 1}" for i in range(N)]),
        block("reference", "q_d, qdot_d per joint (interleaved), then qddot_d (section 6.1)", [T],
              [*interleave(ref[0], ref[1]), *ref[2]],
              [*interleave([f"{s}d" for s in names], [f"{s}d_dot" for s in names]), *[f"{s}d_ddot" for s in names]]),
    ])


# --- closed loops -----------------------------------------------------------

def friction(S, qdot):
    """Unmodelled plant friction b qdot + Fc tanh(qdot / eps); the tanh only where Fc != 0."""
    return sp.Matrix([S.friction_b[i] * qdot[i] + sp.Piecewise(
        (0, sp.Eq(S.friction_fc[i], 0)), (S.friction_fc[i] * sp.tanh(qdot[i] / S.friction_eps), True))
        for i in range(S.n)])


class fmin(sp.Function):
    """C99 fmin (numpy.fmin when lambdified): no symbolic sign analysis, unlike sympy.Min."""

    nargs = 2


class fmax(sp.Function):
    """C99 fmax (numpy.fmax when lambdified)."""

    nargs = 2


def saturate(S, tau):
    """Actuator limit: tau clipped to [-tau_max, tau_max] per joint."""
    return sp.Matrix([fmin(fmax(tau[i], -S.tau_max[i]), S.tau_max[i]) for i in range(S.n)])


def state_layouts(n=N):
    """Names of the closed-loop state entries per mode: x, then xhat (hgo_do), then z (or u, xi)."""
    x = interleave([f"q{i + 1}" for i in range(n)], [f"q{i + 1}dot" for i in range(n)])
    xhat = interleave([f"qhat{i + 1}" for i in range(n)], [f"what{i + 1}" for i in range(n)])
    z = [f"z{i + 1}" for i in range(n)]
    u = [f"u{i + 1}" for i in range(n)]
    xi = [f"xi{i + 1}" for i in range(n)]
    return {"passive": x, "driven": x + u, "nominal": x, "do_full_state": x + z, "hgo_do": x + xhat + z,
            "do_full_state_momentum": x + xi, "hgo_do_momentum": x + xhat + xi}


MODES = {mode: len(names) for mode, names in state_layouts().items()}
#: the closed loops of every model's own namespace (the ideal plant, lagrangian variant)
CHAIN_MODES = ("passive", "nominal", "do_full_state", "hgo_do")


def output_names(n=N):
    """The recorded outputs: tau, tau_d, tauhat, tauhat_d, then (q_d, qdot_d) per joint."""
    return [*[f"tau{i + 1}" for i in range(n)], *[f"tau_d{i + 1}" for i in range(n)],
            *[f"tauhat{i + 1}" for i in range(n)], *[f"tauhat_d{i + 1}" for i in range(n)],
            *interleave([f"q{i + 1}d" for i in range(n)], [f"q{i + 1}d_dot" for i in range(n)])]


def closed_loop(mode, variant, extended=False, delayed=False, chain=EXO2):
    """Right-hand side and recorded outputs of one closed loop (DESIGN.md sections 3-6).

    extended: with the plant's unmodelled friction and the actuator limit
    (kernels rhsx_, recordx_); without, the ideal plant and actuator (rhs_,
    record_), which the loops use whenever a run has neither, since the limit
    costs the observers an inverse of M.
    delayed: the interaction force from the true delayed angles q_i(t - r_ij),
    an input array qdel[i][j] (kernels rhsd_, recordd_; DESIGN.md section 3).
    chain: the planar chain (n joints); the plant's qddot = M^-1 (...) is
    solved as linalg.solve chooses by n.
    """
    n = chain.n
    S = syms(n)
    names = state_layouts(n)[mode]
    momentum = mode.endswith("_momentum")
    base = mode[:-len("_momentum")] if momentum else mode
    s = sp.Matrix([sp.Symbol(nm, real=True) for nm in names])
    q = sp.Matrix([s[2 * i] for i in range(n)])
    qdot = sp.Matrix([s[2 * i + 1] for i in range(n)])
    zero = sp.zeros(n, 1)
    if base == "hgo_do":
        qc = sp.Matrix([s[2 * n + 2 * i] for i in range(n)])
        wc = sp.Matrix([s[2 * n + 2 * i + 1] for i in range(n)])
        z = sp.Matrix(s[4 * n:])
    else:
        qc, wc = q, qdot
        z = sp.Matrix(s[2 * n:]) if base == "do_full_state" else None
    plant = evaluate(variant, q, qdot, S.plant, chain)
    ctrl = evaluate(variant, qc, wc, S.ctrl, chain)
    # opaque symbols, resolved in this order once the observers' Phi is cancelled over them
    later = []
    if momentum:
        # z holds the momentum observer's xi; its estimate r is in torque units, tauhat = Minv r
        r_opaque = sp.Matrix([sp.Dummy(f"r{i}") for i in range(n)])
        tauhat = ctrl.Minv * r_opaque
    else:
        tauhat = zero if z is None else observers.do_estimate(z, wc, S.alpha)
    ref = controller.reference(T, S.ref_amp, S.ref_freq, S.ref_offset)
    if mode == "passive":
        tau = applied = zero
    elif mode == "driven":
        # the torque a sampled-data controller holds; the actuator limits it, the controller does not know
        tau = sp.Matrix(s[2 * n:])
        applied = saturate(S, tau) if extended else tau
    else:
        # the momentum DO compensates in torque: M (v - Minv r) + c + G = M v + c + G - r
        v = controller.flatness_v(qc, wc, ref, S.kp, S.kd, zero if momentum else tauhat)
        tau_cmd = controller.flatness_tau(ctrl.M, ctrl.c, ctrl.G, v) - (r_opaque if momentum else zero)
        tau = applied = tau_cmd
        if extended:
            # the observers see the applied torque tau_cmd - excess; with the excess opaque,
            # Phi cancels to v - Minv excess instead of a full inverse
            excess = sp.Matrix([sp.Dummy(f"excess{i}") for i in range(n)])
            tau, applied = tau_cmd - excess, saturate(S, tau_cmd)
            later.append({excess[i]: tau_cmd[i] - applied[i] for i in range(n)})
    if delayed:
        F = interaction.force_delayed(S.ip, interaction.delayed_symbols(n))
    else:
        F = interaction.force_taylor(S.ip, q, qdot)
    tau_d = interaction.tau_d(plant.J, F, S.ip, ON)
    qddot = solve(plant.M, applied + tau_d - plant.c - plant.G - (friction(S, qdot) if extended else zero))
    rhs = interleave(qdot, qddot)
    if mode == "driven":
        rhs += [sp.Integer(0)] * n
    if base == "hgo_do":
        Phi_hat = observers.phi(ctrl.M, ctrl.c, ctrl.G, tau)
        qhat_dot, what_dot = observers.hgo_rhs(qc, wc, q, Phi_hat, S.theta, tauhat, S.uses_tauhat)
        rhs += interleave(qhat_dot, what_dot)
    if momentum:
        xi_dot, r = observers.momentum_rhs(z, ctrl.M, ctrl.C, ctrl.G, wc, tau, S.alpha)
        rhs += list(xi_dot)
        later.append({r_opaque[i]: r[i] for i in range(n)})
        estimate_d = r_opaque
    elif z is not None:
        rhs += list(observers.do_rhs(z, wc, observers.phi(ctrl.M, ctrl.c, ctrl.G, tau), S.alpha))
    if not momentum:
        estimate_d = ctrl.M * tauhat

    def resolve(e):
        e = sp.sympify(e)
        for sub in later:
            e = e.xreplace(sub)
        return e

    outputs = [resolve(e) for e in [*applied, *tau_d, *tauhat, *estimate_d, *interleave(ref[0], ref[1])]]
    rhs = [resolve(e) for e in rhs]
    loads = {**S.loads, **in_loads("state", list(s)), T: "t", ON: "dist_on"}
    if delayed:
        loads.update(in_loads("qdel", flat(interaction.delayed_symbols(n))))
    cite = {"passive": "the plant alone, tau = 0 (eq. 1)",
            "driven": "the plant with a held torque u (a sampled-data controller's zero-order hold)",
            "nominal": "section 6.1: flatness law (18-19) without DO",
            "do_full_state": "section 6.2: flatness law with DO (12), full state",
            "hgo_do": "section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)",
            "do_full_state_momentum": "beyond the paper: momentum DO, full state",
            "hgo_do_momentum": "beyond the paper: HGO (27) -> momentum DO -> flatness law"}[mode]
    x, what = ("x", ", with plant friction and actuator limit") if extended else ("", "")
    if delayed:
        x, what = "d", ", interaction force from the delayed angles qdel[i][j] = q_i(t - r_ij)"
    sig = "delayed" if delayed else "loop"
    return [
        Kernel(f"rhs{x}_{mode}_{variant}", f"closed-loop state derivative{what}, {cite}", sig, loads, rhs,
               [f"d{nm}" for nm in names], names),
        Kernel(f"record{x}_{mode}_{variant}", f"state derivative, then the recorded outputs{what}, {cite}",
               sig, loads, rhs + outputs, [f"d{nm}" for nm in names] + output_names(n), names),
    ]


def all_kernels():
    """The full 2-DoF build (prefix exo_, the paper's chain): building blocks and closed loops, in emission order."""
    blocks = [k for v in VARIANTS for k in block_kernels(v)]
    loops = [k for ext in (False, True) for mode in MODES for v in VARIANTS for k in closed_loop(mode, v, ext)]
    delayed = [k for mode in DELAY_MODES for v in VARIANTS for k in closed_loop(mode, v, delayed=True)]
    return blocks, loops, delayed


def reference_trig(n=N):
    """sin and cos of ref_freq_i t per joint (eq. of section 6.1): the reference's only transcendental terms."""
    S = syms(n)
    return [f(S.ref_freq[i] * T) for i in range(n) for f in (sp.sin, sp.cos)]


def reference_trig_kernel(signature, n=N):
    """The kernel reference_trig: sin, cos of ref_freq_i t per joint (what reference_input kernels read)."""
    trig = reference_trig(n)
    return Kernel("reference_trig", "sin, cos of ref_freq_i t per joint: the trig input of the _ref and lane kernels",
                  signature, {**syms(n).loads, T: "t"}, trig, [str(e) for e in trig], [])


def reference_input(k, name=None, signature=None, n=N):
    """Kernel k with the reference's sin and cos read from the input trig[j] (reference_trig's order)."""
    trig = reference_trig(n)
    symbols = [sp.Symbol(f"trig{j}", real=True) for j in range(len(trig))]
    sub = dict(zip(trig, symbols))
    outputs = [sp.sympify(e).xreplace(sub) for e in k.outputs]
    assert not any(T in e.free_symbols for e in outputs), k.name
    return Kernel(name or k.name, k.doc, signature or k.signature,
                  {**k.loads, **{s: f"trig[{j}]" for j, s in enumerate(symbols)}}, outputs, k.out_names, k.in_names)


def stage_kernels(loops, n=N):
    """The closed loops as the RK4 loops call them, sharing the reference's sin and cos between stages.

    A step's stages run at t, t + h/2 (twice) and t + h, and the next step's
    first stage at that t + h again: computed once per distinct time
    (reference_trig), 20 sin/cos pairs per hgo_do step instead of 24. Each
    loop kernel NAME becomes NAME_ref (signature loopref: the sin and cos as
    an input, trig) and NAME itself a wrapper that computes them and calls
    NAME_ref, with the same numbers as the kernel written out whole.
    """
    out = [reference_trig_kernel("trig", n)]
    for k in loops:
        out.append(reference_input(k, f"{k.name}_ref", "loopref", n))
        out.append(Kernel(k.name, k.doc, "loop", k.loads, k.outputs, k.out_names, k.in_names,
                          calls=(f"{k.name}_ref", len(out[0].outputs))))
    return out


def angle_states(names):
    """Indices of the state entries that are joint angles (q_i, qhat_i), in state order."""
    return [i for i, nm in enumerate(names) if re.fullmatch(r"q(hat)?\d+", nm)]


def lane_kernels(loops):
    """The loop kernels as the SIMD lanes take them: every sin and cos an input, trig[j].

    trig holds the reference's sin and cos (reference_trig's order), then sin
    and cos of each angle of the state (angle_states) in turn; sin(q1 - q2)
    and its kind are expanded by the addition formula. The lane loop computes
    the reference's once per distinct time, and the angles' at the step's
    start with libmvec and at the later stages by the addition formula from
    there (src/exogen/_lanes.pyx), so the kernels call no sin or cos.
    """
    first = reference_trig_kernel("loop")
    n_ref = len(first.outputs)
    out = [first]
    for k in loops:
        k = reference_input(k)
        angles = [sp.Symbol(k.in_names[i], real=True) for i in angle_states(k.in_names)]
        sub, loads = {}, dict(k.loads)
        for j, a in enumerate(angles):
            for row, f in ((n_ref + 2 * j, sp.sin), (n_ref + 2 * j + 1, sp.cos)):
                sym = sp.Symbol(f"{f.__name__}_{a}", real=True)
                sub[f(a)] = sym
                loads[sym] = f"trig[{row}]"
        outputs = []
        for e in k.outputs:
            e = sp.sympify(e)
            e = e.xreplace({f: sp.expand_trig(f) for f in e.atoms(sp.sin, sp.cos) if not f.args[0].is_Symbol})
            e = e.xreplace(sub)
            assert not e.atoms(sp.sin, sp.cos), (k.name, e.atoms(sp.sin, sp.cos))
            outputs.append(e)
        out.append(Kernel(k.name, k.doc, k.signature, loads, outputs, k.out_names, k.in_names))
    return out


def chain_kernels(chain):
    """A model's own namespace (prefix NAME_): the closed loops of CHAIN_MODES, ideal plant, derived model,
    as stage_kernels gives them (NAME_ref kernels for the RK4 loop, NAME wrappers, reference_trig)."""
    loops = [k for mode in CHAIN_MODES for k in closed_loop(mode, "lagrangian", chain=chain)]
    return stage_kernels(loops, chain.n)


#: closed loops with exact delays (the paper's three, ideal plant)
DELAY_MODES = ("nominal", "do_full_state", "hgo_do")
