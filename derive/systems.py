"""The systems a model file gives: its model kernels and its closed loops, as Kernels (docs/design.md 2-7).

Every model (models/NAME.toml) gets the same catalogue (`catalogue`):

- model kernels (signature block, the plant's parameters): M, c, G, J, foot
  and qddot = M^-1 (tau - c - G) per variant, the public model API;
- closed loops (signature loop) per mode, variant and plant: the state
  derivative dx always, the recorded outputs (OUTPUTS) when asked; the
  interaction force from the delayed angles qdel[i][j] = q_i(t - r_ij) when
  given, else the first-order Taylor delay of eq. (7-8); the reference
  q_d, qdot_d, qddot_d an input (`ref`, reference_input: the runtime's
  evaluator, src/exogen/native/reference.h); every angle's sin and cos an
  input (trig, angle_input); extended: with the plant's friction and the
  actuator limit;
- the same closed loops for SIMD lanes (signature lanes): the Taylor delay,
  no recorded outputs.
"""
import functools
from dataclasses import dataclass

import sympy as sp

from . import controller, interaction, observers
from .kernels import (ON, T, Arg, Delayed, Kernel, Param, angle_states, array_inputs, evaluate, flat, interleave,
                      jacobian, matrix_names, syms, vec, diff)
from .emit import CGenerator, _ident
from .linalg import ADJUGATE_MAX_N, FORMS, Factor, opaque, ordered, used

#: every closed loop; the SIMD batch runs the controlled ones (LANE_MODES)
MODES = ("passive", "driven", "nominal", "do_full_state", "hgo_do", "do_full_state_momentum", "hgo_do_momentum")
LANE_MODES = MODES[2:]

CITE = {"passive": "the plant alone, tau = 0 (eq. 1)",
        "driven": "the plant with a held torque u (a sampled-data controller's zero-order hold)",
        "nominal": "section 6.1: flatness law (18-19) without DO",
        "do_full_state": "section 6.2: flatness law with DO (12), full state",
        "hgo_do": "section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)",
        "do_full_state_momentum": "beyond the paper: momentum DO, full state",
        "hgo_do_momentum": "beyond the paper: HGO (27) -> momentum DO -> flatness law"}


@dataclass(frozen=True)
class LoopKey:
    """What a closed-loop kernel is: its mode, model variant and plant (extended: friction and limit)."""

    mode: str
    variant: str
    extended: bool

    @property
    def name(self):
        return f"{self.mode}_{self.variant}{'_x' if self.extended else ''}"


def state_names(mode, n):
    """Names of the closed-loop state entries: x, then xhat (hgo_do), then z (or u, xi)."""
    x = interleave([f"q{i + 1}" for i in range(n)], [f"q{i + 1}dot" for i in range(n)])
    xhat = interleave([f"qhat{i + 1}" for i in range(n)], [f"what{i + 1}" for i in range(n)])
    tail = {"passive": [], "driven": [f"u{i + 1}" for i in range(n)], "nominal": [],
            "do_full_state": [f"z{i + 1}" for i in range(n)], "hgo_do": [f"z{i + 1}" for i in range(n)],
            "do_full_state_momentum": [f"xi{i + 1}" for i in range(n)],
            "hgo_do_momentum": [f"xi{i + 1}" for i in range(n)]}[mode]
    return x + (xhat if mode.startswith("hgo_do") else []) + tail


def output_names(n):
    """The recorded outputs: tau, tau_d, tauhat, tauhat_d, then (q_d, qdot_d) per joint."""
    return [*[f"tau{i + 1}" for i in range(n)], *[f"tau_d{i + 1}" for i in range(n)],
            *[f"tauhat{i + 1}" for i in range(n)], *[f"tauhat_d{i + 1}" for i in range(n)],
            *interleave([f"q{i + 1}d" for i in range(n)], [f"q{i + 1}d_dot" for i in range(n)])]


# --- model kernels ----------------------------------------------------------

def model_kernels(variant, chain, form=None):
    """M, c, G, J, foot and the forward dynamics qddot of one variant, on the plant's parameters (eq. 1-6);
    form: how M x = b is solved (linalg.FORMS; default: solve_form's choice)."""
    n = chain.n
    form = form or solve_form(chain, (variant,))[0]
    S = syms(n)
    q, qdot, tau, y = vec("q", n), vec("qdot", n), vec("tau", n), vec("y", n)
    e = evaluate(variant, q, qdot, S.plant, chain)

    def block(name, doc, inputs, outputs, out_names, defs=()):
        return Kernel(f"{variant}_{name}", doc, "block", {**S.inputs, **array_inputs("in", inputs)}, list(outputs),
                      out_names, [str(s) for s in inputs], defs=list(defs))

    x = interleave(q, qdot)
    # M, c, G and qddot from the named terms (derive/recursive.py); the Jacobians differentiate e's expressions
    t, lin_defs = e.terms, []
    qddot_defs = list(t.defs)
    qddot = Factor(t.M, qddot_defs, "M", form).solve(tau - t.c - t.G)
    lin = plant_jacobians(e, S, q, qdot, tau, Factor(e.M, lin_defs, "M", form))
    return [
        block("M", "inertia matrix M(q), row-major (eq. 1-2)", list(q), flat(t.M), matrix_names("M", n, n),
              used(t.defs, t.M)),
        block("c", "Coriolis and centrifugal vector c(q, qdot) = C(q, qdot) qdot (eq. 1-2)", x, list(t.c),
              [f"c{i + 1}" for i in range(n)], used(t.defs, t.c)),
        block("G", "gravity vector G(q) = dV/dq (eq. 1-2)", list(q), list(t.G), [f"G{i + 1}" for i in range(n)],
              used(t.defs, t.G)),
        block("J", "J = d(x, y)/dq of the interaction point, row-major (eq. 6, erratum 4)", list(q), flat(e.J),
              matrix_names("J", 2, n)),
        block("foot", "interaction point (x, y), the hip at (0, sum l) (eq. 5, erratum 3)", list(q), list(e.foot),
              ["x", "y"]),
        block("qddot", "forward dynamics qddot = M^-1 (tau - c - G), no interaction (eq. 1, 4)", [*x, *tau],
              list(qddot), [f"q{i + 1}ddot" for i in range(n)], qddot_defs),
        block("linearize", "plant Jacobians A = df/dx + dg/dx tau (2n x 2n) and B = g (2n x n), row-major, of "
              "xdot = f(x) + g(x) tau with the plant's friction (eq. 1-4, section 10.4)", [*x, *tau],
              lin, [*matrix_names("A", 2 * n, 2 * n), *matrix_names("B", 2 * n, n)], lin_defs),
        # the pieces exogen.linearize composes a closed loop's A from by the chain rule (docs/linearize.md)
        block("tau_d_jacobian", "d tau_d/dx, n x 2n row-major, of J^T F + tau_load, F with the Taylor delay "
              "(eq. 6-9); the loops scale it by dist_on", x,
              flat(jacobian(interaction.tau_d(e.J, interaction.force_taylor(S.ip, q, qdot), S.ip, 1), x)),
              matrix_names("Dtau_d", n, 2 * n)),
        block("momentum_jacobian", "d(M(q) y)/dq (n x n), then d(C(q, qdot)^T qdot - G(q))/dx (n x 2n), row-major: "
              "the momentum DO's terms (section 10.1)", [*x, *y], [*flat(jacobian(e.M * y, q)),
                                                                    *flat(jacobian(e.C.T * qdot - e.G, x))],
              [*matrix_names("DMy", n, n), *matrix_names("Dp", n, 2 * n)]),
    ]


def plant_jacobians(e, S, q, qdot, tau, F):
    """A (2n x 2n) then B (2n x n), row-major, of x = [q1, q1dot, ...] (docs/design.md section 1), exactly.

    qddot = M^-1 (tau - c - G - F(qdot)), F the plant's friction (section 10.4); by implicit
    differentiation of M qddot = rhs, d qddot/dx_k = M^-1 (d rhs/dx_k - dM/dx_k qddot) and
    d qddot/dtau = M^-1, so every column is one solve with the one factorisation F of M
    (linalg.Factor; qddot an opaque symbol, never differentiated itself).
    """
    n = len(q)
    rhs = tau - e.c - e.G - friction(S, qdot)
    qddot = F.solve(rhs)
    x = interleave(q, qdot)
    A, B = sp.zeros(2 * n, 2 * n), sp.zeros(2 * n, n)
    for k, xk in enumerate(x):
        dM = e.M.applyfunc(lambda m: diff(m, xk))
        col = F.solve(rhs.applyfunc(lambda r: diff(r, xk)) - dM * qddot)
        for i in range(n):
            A[2 * i, k] = 1 if k == 2 * i + 1 else 0
            A[2 * i + 1, k] = col[i]
    for k in range(n):
        col = F.solve(sp.eye(n)[:, k])
        for i in range(n):
            B[2 * i + 1, k] = col[i]
    return [*flat(A), *flat(B)]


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


def _split_state(mode, s, n):
    """(q, qdot, qc, wc, z) of a closed-loop state: the plant's state, the controller's view, the DO's state."""
    q = sp.Matrix([s[2 * i] for i in range(n)])
    qdot = sp.Matrix([s[2 * i + 1] for i in range(n)])
    if mode.startswith("hgo_do"):
        qc = sp.Matrix([s[2 * n + 2 * i] for i in range(n)])
        wc = sp.Matrix([s[2 * n + 2 * i + 1] for i in range(n)])
        return q, qdot, qc, wc, sp.Matrix(s[4 * n:])
    z = sp.Matrix(s[2 * n:]) if mode.startswith("do_full_state") else None
    return q, qdot, q, qdot, z


def _controller(key, S, s, cc, Gc, Fc, qc, wc, z, defs):
    """(tau seen by the observers, applied torque, tauhat, r) of the mode's control law (eq. 12, 18-19).

    Fc: the linalg.Factor of the controller's M, cc and Gc its c and G as symbols; they and the opaque
    entries Fc.Ms enter the flatness torque, so that Phi of it cancels to v (observers.phi). r: the momentum
    DO's estimate, symbols assigned in the caller.
    """
    n, momentum = S.n, key.mode.endswith("_momentum")
    zero = sp.zeros(n, 1)
    r = sp.Matrix([sp.Symbol(f"r_do{i + 1}", real=True) for i in range(n)]) if momentum else None
    # the momentum DO's estimate r is in torque units, tauhat = Minv r
    tauhat = Fc.solve(r) if momentum else (zero if z is None else observers.do_estimate(z, wc, S.alpha))
    if key.mode == "passive":
        return zero, zero, tauhat, r
    if key.mode == "driven":
        # the torque a sampled-data controller holds; the actuator limits it, the controller does not know
        tau = sp.Matrix(s[2 * n:])
        return tau, (saturate(S, tau) if key.extended else tau), tauhat, r
    ref = reference_input(n)[0]
    # the momentum DO compensates in torque: M (v - Minv r) + c + G = M v + c + G - r
    v = controller.flatness_v(qc, wc, ref, S.kp, S.kd, zero if momentum else tauhat)
    tau_cmd = controller.flatness_tau(Fc.Ms, cc, Gc, v) - (r if momentum else zero)
    if not key.extended:
        return tau_cmd, tau_cmd, tauhat, r
    # the observers see the applied torque tau_cmd - excess; with the excess a symbol of its own,
    # Phi cancels to v - Minv excess instead of a full solve
    applied = saturate(S, tau_cmd)
    excess = sp.Matrix([sp.Symbol(f"excess{i + 1}", real=True) for i in range(n)])
    defs += [(excess[i], tau_cmd[i] - applied[i]) for i in range(n)]
    return tau_cmd - excess, applied, tauhat, r


def closed_loop(key, chain, form=None):
    """The closed loop of `key` on `chain`: dx always, the recorded outputs optional (docs/design.md 3-6).

    qddot = M^-1 (...) and the observers' Phi are solved in `form` (linalg.Factor, one factorisation of
    the plant's M and one of the controller's, shared by every solve); the delayed angles qdel are opaque
    symbols, read from qdel or, without it, the Taylor form q_i - r_ij qdot_i (eq. 7-8). form: default
    solve_form's choice.
    """
    n = chain.n
    form = form or solve_form(chain, (key.variant,))[0]
    S = syms(n)
    names = state_names(key.mode, n)
    s = sp.Matrix([sp.Symbol(nm, real=True) for nm in names])
    q, qdot, qc, wc, z = _split_state(key.mode, s, n)
    plant = evaluate(key.variant, q, qdot, S.plant, chain)
    pt, ct = plant.terms, evaluate(key.variant, qc, wc, S.ctrl, chain).terms
    defs = [*pt.defs, *ct.defs]
    Fp, Fc = Factor(pt.M, defs, "M", form), Factor(ct.M, defs, "Mc", form)
    # c and G as symbols of their own: flatness torque and Phi cancel them symbol by symbol (eq. 20)
    c, G, cc, Gc = (opaque(defs, nm, v) for nm, v in (("c_", pt.c), ("G_", pt.G), ("cc_", ct.c), ("Gc_", ct.G)))
    tau, applied, tauhat, r = _controller(key, S, s, cc, Gc, Fc, qc, wc, z, defs)
    qdel = interaction.delayed_symbols(n)
    tau_d = interaction.tau_d(plant.J, interaction.force_delayed(S.ip, qdel), S.ip, ON)
    drag = friction(S, qdot) if key.extended else sp.zeros(n, 1)
    rhs = interleave(qdot, Fp.solve(applied + tau_d - c - G - drag))
    if key.mode == "driven":
        rhs += [sp.Integer(0)] * n
    if key.mode.startswith("hgo_do"):
        Phi_hat = observers.phi(Fc, cc, Gc, tau)
        rhs += interleave(*observers.hgo_rhs(qc, wc, q, Phi_hat, S.theta, tauhat, S.uses_tauhat))
    if r is not None:
        xi_dot, r_value = observers.momentum_rhs(z, Fc.Ms, ct.CTw, Gc, wc, tau, S.alpha)
        rhs += list(xi_dot)
        defs += [(r[i], r_value[i]) for i in range(n)]
    elif z is not None:
        rhs += list(observers.do_rhs(z, wc, observers.phi(Fc, cc, Gc, tau), S.alpha))
    estimate_d = r if r is not None else (Fc.Ms * tauhat if z is not None else sp.zeros(n, 1))
    ref, ref_inputs = reference_input(n)
    outputs = [*applied, *tau_d, *tauhat, *estimate_d, *interleave(ref[0], ref[1])]
    inputs = {**S.inputs, **array_inputs("state", list(s)), **ref_inputs, T: Arg("t"), ON: Arg("dist_on")}
    for i in range(n):
        for j in range(2):
            inputs[qdel[i, j]] = Delayed(2 * i + j, Arg("state", 2 * i), Arg("state", 2 * i + 1), Param(("r", i, j)))
    what = ", with plant friction and actuator limit" if key.extended else ""
    rhs, outputs = [sp.sympify(e) for e in rhs], [sp.sympify(e) for e in outputs]
    return Kernel(key.name, f"closed loop{what}, {CITE[key.mode]}", "loop", inputs, rhs, [f"d{nm}" for nm in names],
                  names, outputs, output_names(n), used(defs, rhs + outputs))


# --- the reference as an input -----------------------------------------------

def reference_layout(n):
    """Names of the `ref` input's 3n entries: q_d per joint, then qdot_d, then qddot_d."""
    return ([f"q{i + 1}d" for i in range(n)] + [f"q{i + 1}d_dot" for i in range(n)]
            + [f"q{i + 1}d_ddot" for i in range(n)])


def reference_input(n):
    """((q_d, qdot_d, qddot_d) as symbols, their reads ref[j]): the reference the runtime evaluates
    (src/exogen/native/reference.h; sine, fourier or table, section 6.1 and docs/references.md)."""
    syms_ = [sp.Symbol(nm, real=True) for nm in reference_layout(n)]
    ref = tuple(sp.Matrix(syms_[k * n:(k + 1) * n]) for k in range(3))
    return ref, array_inputs("ref", syms_)


def angle_input(k, n):
    """Kernel k with the sin and cos of each angle of the state read from trig (no sin or cos left).

    trig holds sin and cos of each angle of the state (angle_states) in turn. A sum of angles
    (a link angle q1 - q2 + q3, a rest angle) gets its sin and cos as defs by the addition formula,
    one term at a time from the sum without its last term, so a chain's O(n^2) contiguous sums
    cost O(n^2) products and are never expanded into products of n factors. The run loops supply
    trig (src/exogen/native/loop.h, lanes.pxi): libm at a step's start, the addition formula at
    the later stages.
    """
    angles = tuple(sp.Symbol(k.in_names[i], real=True) for i in angle_states(k.in_names))
    inputs = dict(k.inputs)
    for j, a in enumerate(angles):
        for row, f in ((2 * j, sp.sin), (2 * j + 1, sp.cos)):
            inputs[sp.Symbol(f"{f.__name__}_{a}", real=True)] = Arg("trig", row)
    sums = {}

    def rewrite(e):
        e, used = _trig_input(angles, sp.sympify(e))
        sums.update(used)
        assert not e.atoms(sp.sin, sp.cos), (k.name, e.atoms(sp.sin, sp.cos))
        return e

    outputs, extra = [rewrite(e) for e in k.outputs], [rewrite(e) for e in k.extra]
    defs = [(s, rewrite(e)) for s, e in k.defs]
    trig, done = [], set()
    for a in sorted(sums, key=lambda a: (len(sp.Add.make_args(a)), sp.default_sort_key(a))):
        _sum_trig(a, set(angles), trig, done)
    return Kernel(k.name, k.doc, k.signature, inputs, outputs, k.out_names, k.in_names, extra, k.extra_names,
                  ordered(trig + defs))


@functools.lru_cache(maxsize=None)
def _trig_pair(a):
    """(sin_a, cos_a): the symbols of a sum of angles a (sign-normalised: a, not -a)."""
    return (sp.Symbol(f"sin_{_ident(a)}", real=True), sp.Symbol(f"cos_{_ident(a)}", real=True))


def _signed_pair(a):
    """(sin a, cos a) for any sum a, through the symbols of a or of -a."""
    if a.could_extract_minus_sign():
        s, c = _trig_pair(-a)
        return -s, c
    return _trig_pair(a)


def _sum_trig(a, base, defs, done):
    """Append to defs sin and cos of the sum a by the addition formula: a = b + t, t its last term
    (a constant, a rest angle, first), b defined first; base: the angles read from trig; done: the sums
    defined already."""
    if a in base or a in done:
        return
    done.add(a)
    const = sp.Add(*[t for t in sp.Add.make_args(a) if not t.free_symbols])      # a rest angle: pi/2, 55 pi/144
    lin = a - const
    if const != 0 and lin != 0:
        b, t_sin, t_cos = lin, sp.sin(const), sp.cos(const)
        t_sin, t_cos = (v if v.is_Rational else v.evalf(20) for v in (t_sin, t_cos))
    else:
        terms = sorted(sp.Add.make_args(a), key=sp.default_sort_key)
        if len(terms) < 2:
            raise ValueError(f"angle {a}: the kernels take sums of the state's angles and constants only")
        b = a - terms[-1]
        t_sin, t_cos = _signed_pair(terms[-1])
    for part in (b, -b):
        if part in base or not part.could_extract_minus_sign():
            _sum_trig(part, base, defs, done)
            break
    b_sin, b_cos = _signed_pair(b)
    s, c = _trig_pair(a)
    defs += [(s, b_sin * t_cos + b_cos * t_sin), (c, b_cos * t_cos - b_sin * t_sin)]


@functools.lru_cache(maxsize=None)
def _trig_input(angles, e):
    """(e with sin(a), cos(a) replaced by symbols, {sum a: True} of the sums of angles it needs) (angle_input);
    the same expression (an entry of M, shared by the loops of a model) is rewritten once."""
    sub, used = {}, {}
    for f in e.atoms(sp.sin, sp.cos):
        a = f.args[0]
        if not a.free_symbols:          # a rest angle's sin and cos (sin(191*pi/720)) are constants, as numbers
            sub[f] = f.evalf(20)
            continue
        if not a.free_symbols <= set(angles):
            continue
        s, c = _signed_pair(a)
        sub[f] = s if f.func is sp.sin else c
        norm = -a if a.could_extract_minus_sign() else a
        if norm not in angles:
            used[norm] = True
    return e.xreplace(sub), used


def lane_kernel(k):
    """The loop kernel k (angle_input's) as the SIMD lanes take it: printed from k's CSE with k's constants
    (emit.py), the delayed angles by their Taylor form (eq. 7-8), dx only."""
    return Kernel(k.name, k.doc, "lanes", k.inputs, k.outputs, k.out_names, k.in_names, defs=k.defs, source=k)


def loop_keys(variants):
    """The closed loops of a model, in table order."""
    return [LoopKey(mode, v, ext) for mode in MODES for v in variants for ext in (False, True)]


def catalogue(spec, form=None):
    """Every kernel of one model: (model kernels, closed loops, lane kernels), each in table order;
    form: how M x = b is solved (default: solve_form's choice for the model)."""
    n = spec.n
    form = form or solve_form(spec.chain, spec.variants)[0]
    blocks = [k for v in spec.variants for k in model_kernels(v, spec.chain, form)]
    keys = loop_keys(spec.variants)
    loops = [angle_input(closed_loop(key, spec.chain, form), n) for key in keys]
    lanes = [lane_kernel(k) for key, k in zip(keys, loops) if key.mode in LANE_MODES]
    return blocks, keys, loops, lanes


@functools.lru_cache(maxsize=None)
def solve_form(chain, variants):
    """(form, {form: (cycles, ops)}) for a model: the form of M x = b (linalg.FORMS) whose closed loop waits
    least, the shorter critical path, then the fewer operations; LDL^T and {} for n > ADJUGATE_MAX_N.

    Both forms are printed (derive/emit.py) for the forward dynamics and the hgo_do loop of the model's
    first variant: cycles, the loop's critical path (derive/latency.py); ops, the operations of both
    after CSE. The adjugate is a candidate for n <= ADJUGATE_MAX_N only.
    """
    if chain.n > ADJUGATE_MAX_N:
        return FORMS[1], {}
    n, variant, gen, costs = chain.n, variants[0], CGenerator(), {}
    for form in FORMS:
        qddot = next(k for k in model_kernels(variant, chain, form) if k.name.endswith("_qddot"))
        loop = gen.function(angle_input(closed_loop(LoopKey("hgo_do", variant, False), chain, form), n))[1]
        costs[form] = (loop.cycles, gen.function(qddot)[1].ops + loop.ops)
    return min(FORMS, key=lambda f: (*costs[f], FORMS.index(f))), costs
