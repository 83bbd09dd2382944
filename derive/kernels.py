"""The kernel IR: typed inputs (where each symbol is read from) -> SymPy outputs, no C text.

A Kernel is what a backend prints (derive/emit.py for C99: the scalar kernels,
the SIMD lanes, the parameter constants). Its signature names the C argument
list (emit.SIGNATURES); `inputs` maps each input symbol to a typed read (Arg:
an argument or an element of an argument array; Param: a double of the
parameter record; Delayed: a delayed angle, given or its Taylor form), which
each backend prints its own way; `outputs` are
always written, `extra` (the recorded outputs of a closed loop) only when the
caller passes an output buffer; `defs` are intermediate symbols (M's entries,
its factorisation, the solutions of M x = b: derive/linalg.py), each assigned
once, that outputs and each other refer to.

The parameter struct NAME_params is the same for every model (n joints):
the simulated plant's link parameters, the controller's model of them, the
gains, the reference, the interaction, the load, friction and the actuator
limit (docs/design.md sections 2-7). Model kernels read `p->plant`;
controller and observer terms read `p->ctrl`.
"""
import functools
import re
from dataclasses import dataclass, field

import sympy as sp

from . import interaction, recursive
from .model import ModelParams, model


def angle_states(names):
    """Indices of the state entries that are joint angles (q_i, qhat_i), in state order."""
    return [i for i, nm in enumerate(names) if re.fullmatch(r"q(hat)?\d+", nm)]


# --- the typed reads of a kernel's inputs -------------------------------------

@dataclass(frozen=True)
class Arg:
    """A read of argument `array`: its element `index`, or the scalar argument itself (index None)."""

    array: str
    index: int | None = None


@dataclass(frozen=True)
class Param:
    """A double of a parameter record, by its member path: ("plant", "m", 0) is p->plant.m[0]."""

    path: tuple


@dataclass(frozen=True)
class Is:
    """1 where the record's integer member `path` equals `value`, else 0 (the controller's configuration)."""

    path: tuple
    value: int


@dataclass(frozen=True)
class Delayed:
    """The delayed angle q_i(t - r_ij) (eq. 7-8): qdel[slot] when the caller gives it, else q - r qdot."""

    slot: int
    q: Arg
    qdot: Arg
    r: Param


@dataclass(frozen=True)
class Array:
    """An argument array of a kernel: its name, its size and whether the kernel reads or writes it."""

    name: str
    size: int
    kind: str           # "read" or "write"


class UnknownSymbol(ValueError):
    """An expression of a kernel reads a symbol that is neither an input nor an intermediate."""


@dataclass
class Kernel:
    """One emitted C function: `inputs` maps each input symbol to its typed read (Arg, Param, Delayed)."""

    name: str
    doc: str
    signature: str
    inputs: dict
    outputs: list
    out_names: list
    in_names: list = field(default_factory=list)
    extra: list = field(default_factory=list)          # optional outputs (written when out != NULL)
    extra_names: list = field(default_factory=list)
    defs: list = field(default_factory=list)           # [(symbol, expr)]: intermediate assignments (linalg.Factor)
    source: "Kernel" = None     # a lane kernel's closed loop: printed from that loop's CSE and constants
    ideal: "Kernel" = None      # a twin (twin()): the ideal loop, whose CSE it extends

    @property
    def n_in(self):
        return len(self.in_names)

    @property
    def n_out(self):
        return len(self.outputs)

    def arrays(self, target="out"):
        """The argument arrays the kernel reads (from its inputs) and writes (its outputs to target, its extra
        outputs to out), with their sizes."""
        sizes = {}
        for r in self.inputs.values():
            for a in ((r.q, r.qdot, Arg("qdel", r.slot)) if isinstance(r, Delayed) else (r,)):
                if isinstance(a, Arg) and a.index is not None:
                    sizes[a.array] = max(sizes.get(a.array, 0), a.index + 1)
        writes = [(target, self.n_out)] + ([("out", len(self.extra))] if self.extra else [])
        return [Array(nm, size, "read") for nm, size in sizes.items()] + [Array(nm, n, "write") for nm, n in writes]

    def check(self):
        """Every free symbol of every expression is an input or an intermediate (PyDy's C printer checks the
        same); else UnknownSymbol, one line naming the symbol."""
        known = set(self.inputs) | {s for s, _ in self.defs}
        for what, exprs in (("an intermediate", [e for _, e in self.defs]), ("an output", self.outputs + self.extra)):
            for e in exprs:
                unknown = sp.sympify(e).free_symbols - known
                if unknown:
                    raise UnknownSymbol(f"kernel {self.name}: {what} reads {sorted(map(str, unknown))[0]}, which is "
                                        f"neither an input nor an intermediate of the kernel")


# --- the parameter struct ---------------------------------------------------

def model_fields(n):
    """Members of the struct NAME_model (one set of link parameters)."""
    return [("m", n, "link masses [kg]"), ("l", n, "link lengths [m]"),
            ("d", n, "centre of mass along the link from the proximal joint [m]"),
            ("d_perp", n, "centre of mass across the link, positive towards its turning side [m] (docs/design.md 1)"),
            ("I", n, "link inertias about the centre of mass [kg m^2]"),
            ("g", None, "gravity [m/s^2]")]


def param_fields(n):
    """Members of the struct NAME_params, in memory order (the struct holds doubles only)."""
    return [("plant", "model", "the simulated plant"),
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
            ("hgo_uses_tauhat", None, "1: HGO fed by the DO estimate, 0: as printed (docs/design.md section 6)")]


def param_paths(n):
    """The member path (Param.path) of every double of NAME_params, in memory order."""
    out = []
    for name, shape, _ in param_fields(n):
        if isinstance(shape, str):
            for fname, fshape, _ in model_fields(n):
                out += [(name, fname)] if fshape is None else [(name, fname, i) for i in range(fshape)]
        elif shape is None:
            out.append((name,))
        elif isinstance(shape, tuple):
            out += [(name, i, j) for i in range(shape[0]) for j in range(shape[1])]
        else:
            out += [(name, i) for i in range(shape)]
    return out


def member(path):
    """The C access of a record member path: ("plant", "m", 0) -> p->plant.m[0]."""
    names = [str(x) for x in path if isinstance(x, str)]
    return "p->" + ".".join(names) + "".join(f"[{x}]" for x in path if not isinstance(x, str))


def flat_layout(n):
    """C access of every double of NAME_params, in memory order."""
    return [member(path) for path in param_paths(n)]


def model_inputs(par, where):
    """The reads of one set of link parameters, the record's member `where` (plant, ctrl, model)."""
    out = {}
    for i in range(len(par.m)):
        for name in ("m", "l", "d", "d_perp", "I"):
            out[getattr(par, name)[i]] = Param((where, name, i))
    out[par.g] = Param((where, "g"))
    return out


def vec(name, n):
    return sp.Matrix([sp.Symbol(f"{name}{i + 1}", real=True) for i in range(n)])


@dataclass(eq=False)
class Syms:
    """The symbols of one n-joint parameter struct, and the record member each is read from (inputs)."""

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
    def inputs(self):
        out = {**model_inputs(self.plant, "plant"), **model_inputs(self.ctrl, "ctrl"), self.t_on: Param(("t_on",)),
               self.uses_tauhat: Param(("hgo_uses_tauhat",)), self.friction_eps: Param(("friction_eps",))}
        for i in range(self.n):
            for name in ("kp", "kd", "alpha", "theta", "ref_amp", "ref_freq", "ref_offset", "tau_load", "friction_b",
                         "friction_fc", "tau_max"):
                sym = self.ip.tau_load if name == "tau_load" else getattr(self, name)
                out[sym[i]] = Param((name, i))
            for j in range(2):
                out[self.ip.k[i, j]] = Param(("k", i, j))
                out[self.ip.r[i, j]] = Param(("r", i, j))
        return out


@functools.lru_cache(maxsize=None)
def syms(n):
    """The parameter symbols of an n-joint chain (the same Symbols on every call)."""
    return Syms(n, ModelParams.symbols(n, "plant_"), ModelParams.symbols(n, "ctrl_"),
                interaction.InteractionParams.symbols(n), *(vec(name, n) for name in (
                    "kp", "kd", "alpha", "theta", "ref_amp", "ref_freq", "ref_offset", "friction_b", "friction_fc",
                    "tau_max")))


T, ON = sp.Symbol("t", real=True), sp.Symbol("dist_on", real=True)


# --- derivatives ------------------------------------------------------------

def diff(e, x):
    """de/dx by the sum, product, power and sin/cos rules, SymPy's diff for anything else.

    The same derivative as e.diff(x), without SymPy's Derivative machinery per node: the model's
    expanded trigonometric polynomials (c, C^T qdot) have thousands of terms at n = 7, where
    e.diff takes seconds per column (docs/design.md section 10.6).
    """
    if x not in e.free_symbols:
        return sp.Integer(0)
    if e == x:
        return sp.Integer(1)
    if e.is_Add:
        return sp.Add(*[diff(t, x) for t in e.args])
    if e.is_Mul:
        args = e.args
        return sp.Add(*[sp.Mul(*args[:i], diff(f, x), *args[i + 1:]) for i, f in enumerate(args)
                        if x in f.free_symbols])
    if e.is_Pow and e.exp.is_Number:
        return e.exp * e.base ** (e.exp - 1) * diff(e.base, x)
    if isinstance(e, sp.sin):
        return sp.cos(e.args[0]) * diff(e.args[0], x)
    if isinstance(e, sp.cos):
        return -sp.sin(e.args[0]) * diff(e.args[0], x)
    return e.diff(x)


def jacobian(exprs, xs):
    """d exprs / d xs as a Matrix (len(exprs) x len(xs)), by diff."""
    exprs = list(exprs)
    return sp.Matrix(len(exprs), len(xs), lambda i, j: diff(sp.sympify(exprs[i]), xs[j]))


# --- evaluating a model at a state with a parameter set ---------------------

class Evaluated:
    """A model's terms at one state vector (q, qdot) with one parameter set, each substituted when first read."""

    def __init__(self, mdl, q, qdot, par, chain):
        self.mdl, self.q, self.qdot, self.par, self.chain = mdl, q, qdot, par, chain
        self.sub = {mdl.q[i]: q[i] for i in range(mdl.n)}
        self.sub.update({mdl.qdot[i]: qdot[i] for i in range(mdl.n)})
        self.sub.update(dict(zip(mdl.params.all(), par.all())))

    # M, C, c, G and the interaction point, substituted when first read
    M, C, c, G, foot = (functools.cached_property(lambda self, name=name: getattr(self.mdl, name).xreplace(self.sub))
                        for name in ("M", "C", "c", "G", "foot"))

    @functools.cached_property
    def J(self):
        return interaction.jacobian(self.mdl).xreplace(self.sub)

    @functools.cached_property
    def terms(self):
        """M, c, G and C^T qdot for the generated C: the Lagrangian variant's in O(n^2) named terms
        (derive/recursive.py, defs named by the parameter set and the state), the printed variant as it is."""
        if self.mdl.name != "lagrangian":
            return recursive.expanded(self, self.qdot)
        base = str(self.q[0]).rstrip("0123456789") if isinstance(self.q[0], sp.Symbol) else "x"
        return recursive.terms(self.chain, self.q, self.qdot, self.par, f"{str(self.par.g)[:-1]}{base}_")


def evaluate(variant, q, qdot, par, chain):
    """The model of `variant` on `chain` at (q, qdot) with parameters par (the same object for the same call)."""
    return _evaluate(variant, tuple(q), tuple(qdot), par, chain)


@functools.lru_cache(maxsize=None)
def _evaluate(variant, q, qdot, par, chain):
    return Evaluated(model(variant, chain), q, qdot, par, chain)


def interleave(q, w):
    return [e for pair in zip(q, w) for e in pair]


def array_inputs(name, symbols):
    """symbols[i] read from name[i]."""
    return {s: Arg(name, i) for i, s in enumerate(symbols)}


def flat(mat):
    return list(mat.reshape(mat.shape[0] * mat.shape[1], 1))


def matrix_names(name, rows, cols):
    return [f"{name}{i + 1}{j + 1}" for i in range(rows) for j in range(cols)]


# --- one body for a closed loop's ideal and extended plant ----------------------

class XSel(sp.Function):
    """EXO_XSEL(ideal, extended): the ideal loop's value where the body is compiled with EXO_X 0, the
    extended loop's (plant friction, actuator limit) with EXO_X 1 (NAME_loops.h, included once for each)."""

    nargs = 2

    def _ccode(self, printer):
        return f"EXO_XSEL({printer._print(self.args[0])}, {printer._print(self.args[1])})"


def pick(e, extended):
    """e with every XSel(ideal, extended) replaced by its ideal or its extended value."""
    return e.replace(lambda a: isinstance(a, XSel), lambda a: a.args[int(extended)]) if e.has(XSel) else e


def twin(ideal, extended):
    """One kernel of a closed loop for both plants: the defs and outputs the two loops share once, where
    they differ XSel(ideal's, extended's), an extended def that differs from the ideal one of its name
    renamed NAME_x. pick(., False) of each expression is the ideal loop's exactly, so its cancellations
    (Phi = v, docs/design.md section 6) stay; the kernel is named as the ideal one."""
    mine, rename, defs = dict(ideal.defs), {}, list(ideal.defs)
    for s, e in extended.defs:
        e = e.xreplace(rename)
        if s not in mine:
            defs.append((s, e))
        elif mine[s] != e:
            rename[s] = sp.Symbol(f"{s.name}_x", real=True)
            defs.append((rename[s], e))

    def both(a, b):
        a, b = sp.sympify(a), sp.sympify(b).xreplace(rename)
        return a if a == b else XSel(a, b)
    outputs = [both(a, b) for a, b in zip(ideal.outputs, extended.outputs)]
    extra = [both(a, b) for a, b in zip(ideal.extra, extended.extra)]
    doc = f"{ideal.doc}; {extended.name} (EXO_X 1): with plant friction and actuator limit"
    return Kernel(ideal.name, doc, ideal.signature, {**ideal.inputs, **extended.inputs}, outputs,
                  ideal.out_names, ideal.in_names, extra, ideal.extra_names, defs, ideal=ideal)
