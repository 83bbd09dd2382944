"""C99 backend: prints the kernel catalogue with SymPy's CSE and C99 code printer.

Per kernel: the inputs it uses are loaded into const locals, sin/cos of every
angle it needs are computed once (so each state vector costs one sin and one
cos per distinct angle), the outputs are put through common-subexpression
elimination together, small integer powers become multiplications, and
SymPy's C99 printer writes the statements.

Each backend prints a kernel's typed reads (derive/kernels.py Arg, Param, Is,
Delayed) its own way: the model kernels and the controller read their
arguments and the record (SCALAR); a closed loop's body is printed once
(NAME_loops.h) with a macro per read kind (BODY: EXO_STATE(i), EXO_PC(i),
EXO_QDEL(k, taylor), ...), which the scalar kernels (NAME_kernels.c) and the
SIMD lanes (NAME_lanes.c) define through their template files
(templates/loop_scalar.c, loop_lanes.c) and include; the loops' parameter-only
values are one vector per model (NAME_constants.c, _Pool).
"""
import functools
import re
from dataclasses import dataclass, replace
from pathlib import Path
from string import Template

import sympy as sp
from sympy.codegen.ast import (Assignment, CodeBlock, Declaration, Element,
                               FunctionPrototype, Pointer, Type, Variable, intc, real, value_const)
from sympy.codegen.cnodes import restrict
from sympy.codegen.rewriting import create_expand_pow_optimization, optimize
from sympy.printing.c import C99CodePrinter

from . import constants, latency
from .kernels import Arg, Delayed, Is, Param, XSel, angle_states, member, pick, twin
from .linalg import needed as _needed, ordered

GENERATED_BY = "derive/ (python -m derive, `make derive`)"


def c_comment(text):
    """text made safe inside a C block comment: no comment end or start, printable ASCII only, one line."""
    out = []
    for ch in str(text):
        if ch in "\t\n\r":
            out.append(" ")
        elif " " <= ch <= "~":
            out.append(ch)
        else:
            out.append(f"\\u{ord(ch):04x}" if ord(ch) <= 0xFFFF else f"\\U{ord(ch):08x}")
    s = "".join(out)
    while "*/" in s or "/*" in s or "??" in s:          # comment ends and starts, trigraphs (??/ splices lines)
        s = s.replace("*/", "* /").replace("/*", "/ *").replace("??", "? ?")
    return s + " " if s.endswith("\\") else s           # a trailing backslash would splice the next line


def banner(what):
    return (f"/* {c_comment(what)}\n"
            f" *\n"
            f" * GENERATED FILE: written by exogen's {GENERATED_BY} from the\n"
            f" * Euler-Lagrange model of docs/design.md. Do not edit by hand:\n"
            f" * change derive/ or models/ and run `make derive`.\n"
            f" */\n")


@dataclass
class Stats:
    """Per-kernel cost after CSE: arithmetic operations and sin/cos calls."""

    name: str
    ops: int
    trig: int
    consts: int | None = None      # a closed loop's constants (derive/constants.py), their operations
    const_ops: int = 0
    cycles: int | None = None      # a closed loop's critical path (derive/latency.py)


def _ident(expr):
    """A C identifier for an angle expression: q1 - q2 -> q1_m_q2."""
    s = str(expr).replace(" - ", "_m_").replace(" + ", "_p_").replace("*", "")
    return re.sub(r"[^0-9A-Za-z_]", "_", s)


def _split(a, avail):
    """(b, c) with a = b + c and both b and +-c among avail, or None."""
    if not isinstance(a, sp.Add):
        return None
    for term in a.args:
        rest = a - term
        if rest in avail and (term in avail or -term in avail):
            return rest, term
    return None


#: pi as a number: a rest angle (docs/design.md section 1) such as 191 pi / 720 prints as a literal, since
#: C99 has no M_PI
PI = {sp.pi: sp.Float(sp.pi.evalf(30), 30)}


def hoist_trig(exprs):
    """Replace sin(a), cos(a) by locals: one sin and one cos per distinct angle a.

    An angle that is the sum of two angles already at hand (a link angle
    q1 - q2 from q1 and q2) gets its sin and cos by the addition formula,
    with no further call.
    """
    args = set()
    for e in exprs:
        for f in e.atoms(sp.sin, sp.cos):
            a = f.args[0]
            args.add(-a if a.could_extract_minus_sign() else a)
    decls, sub, avail = [], {}, {}
    for a in sorted(args, key=lambda a: (len(sp.Add.make_args(a)), sp.default_sort_key(a))):
        s, c = sp.Symbol(f"sin_{_ident(a)}", real=True), sp.Symbol(f"cos_{_ident(a)}", real=True)
        split = _split(a, avail)
        if split is None:
            decls += [(s, sp.sin(a)), (c, sp.cos(a))]
        else:
            (sb, cb), t = avail[split[0]], split[1]
            st, ct = avail[t] if t in avail else (-avail[-t][0], avail[-t][1])
            decls += [(s, sb * ct + cb * st), (c, cb * ct - sb * st)]
        avail[a] = (s, c)
        sub.update({sp.sin(a): s, sp.cos(a): c, sp.sin(-a): -s, sp.cos(-a): c})
    out = [e.xreplace(sub) for e in exprs]
    for e in out:
        assert not e.atoms(sp.sin, sp.cos), e.atoms(sp.sin, sp.cos)
    return decls, out


#: C argument lists of the kernel signatures (the ABI the runtime's tables assume)
SIGNATURES = {
    "block": [("in", "const double *"), ("params", "const void *"), ("out", "double *")],
    "loop": [("t", "double"), ("state", "const double *"), ("params", "const void *"), ("dist_on", "int"),
             ("trig", "const double *"), ("ref", "const double *"), ("qdel", "const double *"), ("dx", "double *"),
             ("out", "double *")],
    # structure of arrays, EXO_LANES runs side by side: x[i] of lane l at x[i * EXO_LANES + l]; pc: each
    # lane's values of its closed loop's constants (NAME_LOOP_constants), a row per constant. The angles'
    # sin and cos are carried from the state x_from, where they were sc_from, to state (exo_carry,
    # exo_series.h) and written to sc; big[l] is 1 where an increment exceeds EXO_SERIES_MAX or is not
    # finite (the caller then takes libm)
    "lanes": [("t", "double"), ("state", "const double *restrict"), ("x_from", "const double *restrict"),
              ("sc_from", "const double *restrict"), ("pc", "const double *restrict"),
              ("dist_on", "const double *restrict"), ("ref", "const double *restrict"), ("dx", "double *restrict"),
              ("sc", "double *restrict"), ("big", "double *restrict")],
}
#: the closed loops' mark: empty, plain C99; exogen._native defines it (setup.py) as GCC's target_clones
HOT = ("/* EXO_HOT marks the closed loops. Empty by default (plain C99); exogen._native's build defines it\n"
       " * as GCC's target_clones, a copy for x86-64-v3 and one for the baseline, the CPU's picked at load. */\n"
       "#ifndef EXO_HOT\n#define EXO_HOT\n#endif\n\n")
#: where each signature writes its outputs and (optionally) its extra outputs
TARGETS = {"block": "out", "loop": "dx", "lanes": "dx", "ctrl": "out"}
TEMPLATES = Path(__file__).with_name("templates")


#: sp.count_ops per expression, once: a statement counted in both the kernel's costs (with and without
#: out), in its lane kernel (unchanged by the Taylor delay) and in both precisions of the controller
_count_ops = functools.lru_cache(maxsize=None)(sp.count_ops)

#: id(kernel) -> (kernel, _cse's result); id(closed loop) -> (loop, _optimized's result)
_OPTIMIZED, _SPLIT = {}, {}


# --- the backends' reads ------------------------------------------------------

def scalar_read(r):
    """C of a read in a plain function: in[3], t, p->plant.m[0], (p->config == 3), the given or Taylor angle."""
    if isinstance(r, Arg):
        return r.array if r.index is None else f"{r.array}[{r.index}]"
    if isinstance(r, Param):
        return member(r.path)
    if isinstance(r, Is):
        return f"({member(r.path)} == {r.value})"
    return f"qdel ? qdel[{r.slot}] : {_taylor(r, scalar_read)}"


def body_read(r):
    """C of a read in a closed loop's shared body: a macro per argument (EXO_STATE(3), EXO_PC(17), EXO_T),
    which the scalar and the lane template define; a delayed angle EXO_QDEL(k, its Taylor form)."""
    if isinstance(r, Arg):
        return f"EXO_{r.array.upper()}" + ("" if r.index is None else f"({r.index})")
    if isinstance(r, Delayed):
        return f"EXO_QDEL({r.slot}, {_taylor(r, body_read)})"
    raise TypeError(f"a closed loop's body reads {r}: its parameters are constants (_Pool)")


def _taylor(r, read):
    """The first-order Taylor delay q_i - r_ij qdot_i (eq. 7-8) of a Delayed read."""
    return f"{read(r.q)} - {read(r.r)} * {read(r.qdot)}"


def _group(r):
    """Reads of one argument array or record member are declared together (_const_reads)."""
    if isinstance(r, Arg):
        return r.array
    return ".".join(str(x) for x in r.path if isinstance(x, str))


class _Printer(C99CodePrinter):
    """SymPy's C99 printer, with the symbols of names printed as the text given (_Order: aliases, inlined
    reads); the order of a sum's or product's terms is still the symbols' own, so the arithmetic is unchanged."""

    def __init__(self, settings, names=None):
        super().__init__(settings=dict(settings))       # SymPy pops type_aliases from the dict it is given
        self.names = names or {}

    def _print_Symbol(self, expr):
        return self.names[expr] if expr in self.names else super()._print_Symbol(expr)


def _uses(exprs):
    """{symbol: occurrences} in exprs, each occurrence counted (x*x twice)."""
    out = {}
    for e in exprs:
        for a in sp.preorder_traversal(e):
            if isinstance(a, sp.Symbol):
                out[a] = out.get(a, 0) + 1
    return out


class _Order:
    """A kernel body in use order: each read and temporary just before the first statement that needs it,
    depth first from each output in turn, so that values live briefly and few are spilled to the stack
    (the arithmetic is CSE's, unchanged). Statements already printed (the required outputs' part) are
    not printed again for the extra outputs. An alias (a temporary that is another symbol, M_D1 = M1_1)
    is printed as that symbol; a read used once is printed in its use (x2 + pc[17]), not declared."""

    def __init__(self, gen, decls, reads, exprs, read, only=None):
        """decls [(sym, expr)] in CSE order; reads {sym: typed read}; exprs: all that will be printed; read:
        the backend's printer of a read (scalar_read, body_read); only {sym: 0 or 1}: a twin's symbols
        that its ideal (0) or its extended loop (1) alone needs."""
        self.only = only or {}
        self.alias = {s: e for s, e in decls if isinstance(e, sp.Symbol)}
        decls = [(s, e) for s, e in decls if s not in self.alias]
        self.expr, self.rank, self.reads, self.read = dict(decls), {s: i for i, (s, _) in enumerate(decls)}, reads, read
        self.done, self.printed = set(), set()
        # a read used once, and a scalar argument (t, dist_on), is printed in its use; a delayed angle (a
        # branch) and a test never are. A twin's: used once by its ideal loop, or by the extended alone once
        ideal, ext = (self._count(decls, [pick(e, x) for e in exprs]) for x in (False, True))
        self.inline = {s for s, r in reads.items() if isinstance(r, (Arg, Param)) and (
            ideal.get(s, 0) == 1 or (ideal.get(s, 0) == 0 and ext.get(s) == 1) or (isinstance(r, Arg) and r.index is None))}
        names = {s: read(reads[s]) for s in self.inline}
        names.update({a: names.get(self.root(a), str(self.root(a))) for a in self.alias})
        self.printer = type(gen.printer)(gen.settings, names)     # the generator's printer class

    def _count(self, decls, exprs):
        """{symbol: its uses} in exprs and the decls they need, through aliases."""
        keep = {self.root(s) for e in exprs for s in e.free_symbols}
        for s, e in reversed(decls):
            keep |= {self.root(a) for a in e.free_symbols} if s in keep else set()
        count = {}
        for s, n in _uses([e for s, e in decls if s in keep] + list(exprs)).items():
            count[self.root(s)] = count.get(self.root(s), 0) + n
        return count

    def root(self, s):
        """The symbol s stands for, through aliases."""
        while s in self.alias:
            s = self.alias[s]
        return s

    def _deps(self, e):
        syms = {self.root(s) for s in e.free_symbols}
        syms = [s for s in syms if s in self.expr or s in self.reads]
        return sorted(syms, key=lambda s: (s in self.expr, self.rank.get(s, 0), str(s)))

    def _needed(self, root):
        """The undefined symbols root needs, each after what it needs (iterative depth-first post-order)."""
        order, stack = [], [(None, iter(self._deps(root)))]
        while stack:
            sym, it = stack[-1]
            child = next(it, None)
            if child is None:
                stack.pop()
                if sym is not None:
                    order.append(sym)
            elif child not in self.done:
                self.done.add(child)
                stack.append((child, iter(self._deps(self.expr[child]) if child in self.expr else ())))
        return order

    def _delayed(self):
        """The delayed angles' reads not yet printed: printed together, as one branch (CGenerator._reads)."""
        rest = [s for s, r in self.reads.items() if isinstance(r, Delayed) and s not in self.printed]
        self.printed.update(rest)
        return [(s, self.reads[s]) for s in sorted(rest, key=str)]

    def text(self, gen, assignments):
        """The statements of assignments [(target, expr)] and of what they need, as C; in a twin's body
        (kernels.twin) those that one of its loops alone needs inside #if EXO_X or #if !EXO_X (self.only)."""
        lines, reads = [], []

        def statement(node, only=None):
            for g in dict.fromkeys(self.only.get(s) for s, _ in reads):   # the reads just before it, in as
                part = [(s, r) for s, r in reads if self.only.get(s) == g]    # few declarations as fit
                lines.append((g, gen._reads(part, self.read).rstrip("\n")))
            reads.clear()
            lines.append((only, self.printer.doprint(CodeBlock(node))))
        # a twin's: what its ideal loop needs first, in the ideal loop's own order, then what the extended adds
        parts = (lambda e: [pick(e, False), pick(e, True)]) if self.only else (lambda e: [e])
        for target, e in assignments:
            for sym in (sym for part in parts(e) for sym in self._needed(part)):
                if sym in self.inline:
                    continue
                if sym not in self.reads:
                    statement(gen._const(sym, self.expr[sym]), self.only.get(sym))
                elif isinstance(self.reads[sym], Delayed):
                    reads += self._delayed()
                else:
                    reads.append((sym, self.reads[sym]))
            statement(Assignment(target, e))
        return _guarded(lines)


def _guarded(lines):
    """Lines [(only, C)] as C, each run of one `only` inside #if EXO_X (1: the extended loop's alone) or
    #if !EXO_X (0: the ideal loop's alone)."""
    out, at = [], None
    for only, text in lines:
        if only != at:
            if at is not None and only is not None:
                out.append("#else")
            else:
                out += ["#endif"] if at is not None else ["#if EXO_X" if only else "#if !EXO_X"]
            at = only
        out.append(text)
    return "\n".join(out + (["#endif"] if at is not None else []))


class _Pool:
    """The closed loops' parameter-only values of one model, one vector for all of them (NAME_constants):
    the record's doubles a loop reads as they are (copied: copies, [slot, flat index]) and each distinct
    value of derive/constants.py once (values, [slot, expr]), an expression of record members (params) and
    earlier slots; a loop reads its own by slot (EXO_PC(slot))."""

    def __init__(self, paths):
        self.flat = {path: i for i, path in enumerate(paths)}
        self.params, self.slot, self.copies, self.values, self.memo = {}, {}, [], [], {}
        self.n = 0

    def _param(self, path):
        if path not in self.params:
            self.params[path] = sp.Symbol("p_" + "_".join(map(str, path)), real=True)
        return self.params[path]

    def _slot(self, sym, path=None):
        """The slot of a pool symbol (a record double: copied on first use)."""
        if sym not in self.slot:
            self.slot[sym], self.n = self.n, self.n + 1
            self.copies.append((self.slot[sym], self.flat[path]))
        return self.slot[sym]

    def add(self, k, consts, reads, need):
        """The reads of loop k with its record members and its constants (consts, need: the symbols its body
        needs) as slots of the pool (Arg("pc", slot)), a delayed angle's r too."""
        local = {s: self._param(r.path) for s, r in k.inputs.items() if isinstance(r, Param)}
        path = {sym: p for p, sym in self.params.items()}
        for s, e in consts:
            # the value in the pool's names, the same in every loop; a value that equals another (M22 = R22)
            # keeps a row of its own: reading one row for both made some loops' machine code longer
            key = e.xreplace(local)
            key = ("alias", key) if isinstance(key, sp.Symbol) else key
            if key not in self.memo:
                self.memo[key] = sym = sp.Symbol(f"pool{len(self.values)}", real=True)
                self.slot[sym], self.n = self.n, self.n + 1
                self.values.append((self.slot[sym], e, dict(local)))      # printed as the loop has it
            local[s] = self.memo[key]
        out = {s: r for s, r in reads.items() if s not in local}
        for s in need:
            if s in local:
                out[s] = Arg("pc", self._slot(local[s], path.get(local[s])))
        for s, r in out.items():
            if isinstance(r, Delayed):
                out[s] = replace(r, r=Arg("pc", self._slot(self._param(r.r.path), r.r.path)))
        return out

    def source(self, gen):
        """The C function NAME_constants(params, c) of the pool (c NULL: the count)."""
        record = {sym: member(p) for p, sym in self.params.items()}
        rows = {sym: f"c[{slot}]" for sym, slot in self.slot.items() if sym not in record}

        def value(slot, e, local):
            names = {s: record.get(v, rows.get(v)) for s, v in local.items()}
            return _Printer(gen.settings, names).doprint(Assignment(sp.Symbol(f"c[{slot}]"), e))
        pairs = [f"{{{a}, {b}}}" for a, b in self.copies]
        lines, line = [], ""
        for item in pairs:
            if line and len(line) + len(item) > 100:
                lines.append(line.rstrip())
                line = ""
            line += item + ", "
        table = "".join(f"      {r}\n" for r in lines + [line.rstrip(", ")])
        values = "".join(f"   {value(*v)}\n" for v in self.values)
        return _template("constants.c").substitute(
            PREFIX=gen.prefix, N=self.n, N_COPIES=len(self.copies), COPIES=table, VALUES=values)


def _template(name):
    return Template((TEMPLATES / name).read_text())


class CGenerator:
    """Prints kernels as C99 functions; `real` is the floating type (double, or float for boards)."""

    SIGNATURES = SIGNATURES

    def __init__(self, prefix="exo_", real_type="double"):
        """real_type: the C type of locals (the board controller prints neither precision: emit_controller.py)."""
        self.prefix = prefix
        self.real = Type(real_type)
        # unknown functions print by name: fmin, fmax (derive/systems.py) are C99's
        self.settings = {"allow_unknown_functions": True}
        self.printer = _Printer(self.settings)
        self.pow = [create_expand_pow_optimization(4)]
        self.pool = None

    def _args(self, signature):
        out = []
        for name, ctype in self.SIGNATURES[signature]:
            if ctype == "double":
                out.append(Variable(sp.Symbol(name), type=real))
            elif ctype == "int":
                out.append(Variable(sp.Symbol(name), type=intc))
            else:
                word = ctype.replace("const", "").replace("*", "").replace("restrict", "").split()[0]
                base = real if word == "double" else Type(word)
                attrs = {value_const} if ctype.startswith("const") else set()
                if ctype.endswith("restrict"):
                    attrs.add(restrict)
                out.append(Pointer(sp.Symbol(name), base, attrs=attrs))
        return out

    def prototype(self, k):
        """The C prototype; a closed loop's carries EXO_HOT (HOT's note)."""
        proto = FunctionPrototype(Type("void"), self.prefix + self._cname(k), self._args(k.signature))
        return ("EXO_HOT " if k.signature == "loop" else "") + self.printer.doprint(proto) + ";"

    def _cname(self, k):
        return f"lanes_{k.name}" if k.signature.startswith("lanes") else k.name

    def _optimized(self, k):
        """(decls, outputs, extra, consts) after hoisting sin/cos and CSE: decls [(sym, expr)] in order;
        consts: a closed loop's parameter-only values (derive/constants.py), None for other kernels.

        The kernel's defs (derive/linalg.py) go through CSE with the outputs, each kept as its own
        assignment; temporaries and defs are then put in dependency order (linalg.ordered). Each kernel
        is put through CSE once (_cse: both precisions of the controller), a closed loop split once: a lane
        kernel is its loop's (k.source), constants and all. Memoised.
        """
        if k.signature == "lanes":
            return self._optimized(k.source)
        if id(k) in _SPLIT:
            return _SPLIT[id(k)][1]
        trig, decls, outs, extra = self._cse(k)
        consts = None
        if k.signature == "loop":
            params = [s for s, r in k.inputs.items() if isinstance(r, Param)]
            consts, decls, exprs = constants.split(decls, outs + extra, params)
            outs, extra = exprs[:len(outs)], exprs[len(outs):]
            consts = [(s, optimize(e, self.pow)) for s, e in consts]
        decls = trig + [(s, optimize(e, self.pow)) for s, e in decls]
        out = decls, [optimize(e, self.pow) for e in outs], [optimize(e, self.pow) for e in extra], consts
        _SPLIT[id(k)] = (k, out)                # the kernel kept alive: its id is not reused
        return out

    def _cse(self, k):
        """(trig, decls, outputs, extra) after hoisting sin/cos and CSE, before the power expansion; memoised.
        First every free symbol is checked to be an input (Kernel.check)."""
        if id(k) in _OPTIMIZED:
            return _OPTIMIZED[id(k)][1]
        k.check()
        if k.ideal is not None:
            out = self._cse_twin(k)
            _OPTIMIZED[id(k)] = (k, out)
            return out
        required, extra = [sp.sympify(e) for e in k.outputs], [sp.sympify(e) for e in k.extra]
        names, values = [s for s, _ in k.defs], [e for _, e in k.defs]
        trig, exprs = hoist_trig(values + required + extra)
        trig, exprs = [(s, e.xreplace(PI)) for s, e in trig], [e.xreplace(PI) for e in exprs]
        tmps, exprs = sp.cse(exprs, symbols=sp.numbered_symbols("x", real=True), order="canonical")
        decls = ordered(tmps + list(zip(names, exprs[:len(names)])))
        exprs = exprs[len(names):]
        out = trig, decls, exprs[:len(required)], exprs[len(required):]
        _OPTIMIZED[id(k)] = (k, out)            # the kernel kept alive: its id is not reused
        return out

    def _cse_twin(self, k):
        """_cse of a twin (kernels.twin): the ideal loop's CSE as it is (so its arithmetic is the ideal
        loop's, statement for statement), then a CSE of what the extended loop adds, its subexpressions that
        are the ideal's temporaries read from them, its own numbered after them."""
        trig, decls, outs, extra = self._cse(k.ideal)
        mine = {s for s, _ in k.ideal.defs}
        own = [(s, e) for s, e in k.defs if s not in mine]
        rev = {e: s for s, e in decls if not e.is_Atom}

        def shared(e):              # the ideal's temporaries in e, innermost first, until none is left
            while True:
                done = e.xreplace(rev)
                if done == e:
                    return e
                e = done
        ext = [e.args[1] for e in k.outputs + k.extra if isinstance(e, XSel)]
        trig2, exprs = hoist_trig([e for _, e in own] + ext)
        exprs = [shared(e.xreplace(PI)) for e in exprs]
        start = 1 + max((int(s.name[1:]) for s, _ in decls if re.fullmatch(r"x\d+", s.name)), default=-1)
        tmps, exprs = sp.cse(exprs, symbols=sp.numbered_symbols("x", start=start, real=True), order="canonical")
        alias, more = {}, []
        for s, e in tmps:               # a temporary that is one of the ideal's: an alias of it
            e = e.xreplace(alias)
            if e in rev:
                alias[s] = rev[e]
            else:
                more.append((s, e))
        exprs = [e.xreplace(alias) for e in exprs]
        more += [(s, e) for (s, _), e in zip(own, exprs)]
        picked = iter(exprs[len(own):])

        def both(e, ideal):
            return XSel(ideal, next(picked)) if isinstance(e, XSel) else ideal
        outs2 = [both(e, a) for e, a in zip(k.outputs, outs)]
        extra2 = [both(e, a) for e, a in zip(k.extra, extra)]
        known = {s for s, _ in trig}
        return trig + [(s, e.xreplace(PI)) for s, e in trig2 if s not in known], ordered(decls + more), outs2, extra2

    def function(self, k):
        """The C definition of kernel k (a closed loop's body, NAME_loops.h), and its cost.

        The outputs go to the signature's target (dx or out); a loop
        kernel's extra outputs go to out, computed only when out != NULL
        (the temporaries only they need inside the guard).
        """
        if k.signature == "loop" and self.pool is None:     # a loop on its own: a pool of its own
            self.pool = _Pool(_record_paths(k))
            try:
                return self._parts(k)
            finally:
                self.pool = None
        return self._parts(k)

    def _parts(self, k, plants=None):
        """(C of kernel k, its cost); a closed loop's is its shared body (EXO_LOOP(name) ...), its parameter-only
        values added to the model's pool (self.pool). plants: the (ideal, extended) loops that k is the twin of
        (kernels.twin), whose costs it returns, each of its own selection."""
        decls, outs, extra, consts = self._optimized(k)
        need_req = _needed(decls, set().union(*(e.free_symbols for e in outs)))
        need_all = _needed(decls, need_req.union(*(e.free_symbols for e in extra)))
        reads = {s: r for s, r in k.inputs.items() if s in need_all}
        loop = k.signature == "loop"
        if loop:
            reads = self.pool.add(k, consts, reads, need_all)
        read = body_read if loop else scalar_read
        target = (lambda i: sp.Symbol(f"EXO_DX({i})")) if loop else (lambda i: Element(TARGETS.get(k.signature, "out"), [i]))
        only = {}
        if plants is not None:
            need = [_needed(decls, set().union(*(pick(e, x).free_symbols for e in outs + extra))) for x in (0, 1)]
            only = {**{s: 0 for s in need[0] - need[1]}, **{s: 1 for s in need[1] - need[0]}}
        order = _Order(self, decls, reads, outs + extra, read, only)
        text = order.text(self, [(target(i), e) for i, e in enumerate(outs)])
        if extra:
            inner = order.text(self, [(Element("out", [i]), e) for i, e in enumerate(extra)])
            text += "\nif (out) {\n" + "\n".join("   " + line for line in inner.splitlines()) + "\n}"
        if not loop:
            return self._assemble(k, text, reads.values()), self._stats(k, decls, outs, extra, need_req, need_all)
        if plants is None:
            return self._body(k, text), self._loop_stats(k, decls, outs, extra, consts)
        return self._body(k, text), [self._loop_stats(kx, *([(s, pick(e, x)) for s, e in decls],
                                                           [pick(e, x) for e in outs], [pick(e, x) for e in extra]),
                                                         consts) for x, kx in enumerate(plants)]

    def _loop_stats(self, k, decls, outs, extra, consts):
        """A closed loop's costs: its operations, constants (those it reads) and critical path."""
        need_req = _needed(decls, set().union(*(e.free_symbols for e in outs)))
        need_all = _needed(decls, need_req.union(*(e.free_symbols for e in extra)))
        reads = _needed(consts, need_all)
        consts = [(s, e) for s, e in consts if s in reads]
        st = self._stats(k, decls, outs, extra, need_req, need_all)
        st.consts, st.const_ops = len(consts), sum(_count_ops(e) for _, e in consts)
        st.cycles = latency.critical_path(decls, outs)
        return st

    def _reads(self, reads, read):
        """The kernel's input reads [(sym, typed read)] as const locals, those of one argument or record member
        together (_const_reads); the delayed angles (systems.closed_loop) one conditional each, the given angle
        or its Taylor form (eq. 7-8): the compiler makes them one branch."""
        plain = [(s, r) for s, r in reads if not isinstance(r, Delayed)]
        real = self.printer.doprint(self.real)
        return self._const_reads(plain, read) + "".join(
            f"const {real} {s} = {read(r)};\n" for s, r in reads if isinstance(r, Delayed))

    def _const_reads(self, reads, read):
        """The reads as const locals, those of one struct member or array together, in declarations of at
        most 110 characters."""
        groups = {}
        for sym, r in reads:
            groups.setdefault(_group(r), []).append(f"{sym} = {read(r)}")
        real = self.printer.doprint(self.real)
        lines, line = [], ""
        for item in (item for items in groups.values() for item in items):
            if line and len(line) + len(item) > 110:
                lines.append(line[:-2] + ";")
                line = ""
            line = (line or f"const {real} ") + item + ", "
        return "".join(f"{line}\n" for line in lines + ([line[:-2] + ";"] if line else []))

    def _body(self, k, text):
        """A closed loop's body for NAME_loops.h: EXO_LOOP(name), EXO_BEGIN, the lanes' carried sin and cos of
        its angles (EXO_CARRY(state row, sin row, cos row), EXO_BIG: an increment past the series), the
        statements, EXO_END (the templates' macros: templates/loop_scalar.c, loop_lanes.c)."""
        angles = angle_states(k.in_names)
        carry = [f"EXO_CARRY({i}, {2 * j}, {2 * j + 1})" for j, i in enumerate(angles)]
        fits = " && ".join(f"EXO_FIT({2 * j})" for j in range(len(angles))) or "1"
        body = "\n".join(["EXO_BEGIN", *carry, f"EXO_BIG({fits})", text, "EXO_END"])
        inner = "\n".join("   " + line for line in body.splitlines())
        return f"{self._doc(k)}EXO_LOOP({k.name})\n{{\n{inner}\n}}\n"

    def _assemble(self, k, text, reads):
        """Head, (void) casts of the arguments the kernel does not read, the params cast, and the body."""
        sig, reads = k.signature, list(reads)
        used = {r.array for r in reads if isinstance(r, Arg)} | {TARGETS.get(sig, "out")}
        record = any(isinstance(r, (Param, Is)) for r in reads)
        pre = "".join(f"   (void){nm};\n" for nm, _ in self.SIGNATURES[sig]
                      if nm not in used and not (record and nm in ("params", "p")))
        if record and any(t == "const void *" and nm == "params" for nm, t in self.SIGNATURES[sig]):
            pre += f"   const {self.prefix}params *p = (const {self.prefix}params *)params;\n"
        body = "\n".join("   " + line for line in text.splitlines())
        return f"{self._doc(k)}{self.prototype(k)[:-1]}\n{{\n{pre}{body}\n}}\n"

    def _stats(self, k, decls, outs, extra, need_req, need_all):
        def ops(exprs, keep):
            return sum(_count_ops(e) for e in exprs) + sum(
                _count_ops(e) for s, e in decls if s in keep and not isinstance(e, (sp.sin, sp.cos)))
        calls = sum(1 for s, e in decls if s in need_all and isinstance(e, (sp.sin, sp.cos)))
        st = Stats(self._cname(k), ops(outs, need_req), calls)
        st.ops_out = ops(outs + extra, need_all) - st.ops
        return st

    def _const(self, sym, value):
        return Declaration(Variable(sym, type=self.real, attrs={value_const}, value=value))

    def _doc(self, k):
        ins = ", ".join(k.in_names)
        if k.signature == "loop":         # dx: the state's derivative; out: the outputs NAME_loops.h's head lists
            return f"/* {c_comment(k.doc)}\n *   state[{k.n_in}] (dx: its derivative): {ins} */\n"
        extra = f"\n *   out[{len(k.extra)}] (optional, NULL: not computed): {', '.join(k.extra_names)}" if k.extra else ""
        return (f"/* {c_comment(k.doc)}\n"
                f" *   in[{k.n_in}]: {ins}\n"
                f" *   {TARGETS.get(k.signature, 'out')}[{k.n_out}]: {', '.join(k.out_names)}{extra}\n"
                f" */\n")

    def params_header(self, model_fields, param_fields):
        def member(name, shape, doc):
            dims = "" if shape is None else "".join(f"[{d}]" for d in (shape if isinstance(shape, tuple) else (shape,)))
            return f"    double {name}{dims};  /* {c_comment(doc)} */\n"

        model = "".join(member(*f) for f in model_fields)
        params = "".join(f"    {self.prefix}{shape} {name};  /* {c_comment(doc)} */\n" if isinstance(shape, str)
                         else member(name, shape, doc)
                         for name, shape, doc in param_fields)
        guard = f"{self.prefix.upper()}PARAMS_H"
        return (banner("Parameter structs of the exogen kernels (docs/design.md sections 2-7).") +
                f"#ifndef {guard}\n#define {guard}\n\n"
                f"typedef struct {{\n{model}}} {self.prefix}model;\n\n"
                f"typedef struct {{\n{params}}} {self.prefix}params;\n\n#endif\n")

    def module(self, what, stem, kernels, note=""):
        """Header and source text of a C module of kernels (not closed loops: model_module), and their costs
        (note: a line for the ops comment, the solve form of M x = b)."""
        texts, stats = zip(*[self.function(k) for k in kernels]) if kernels else ((), ())
        header = self._header(what, stem, kernels, stats, note, "\n".join(self.prototype(k) for k in kernels))
        source = banner(what) + f"#include <math.h>\n\n#include \"{stem}.h\"\n\n" + "\n".join(texts)
        return header, source, list(stats)

    def _header(self, what, stem, kernels, stats, note, protos, extra=""):
        costs = "\n".join(f" *   {self.prefix}{st.name}: {st.ops} ops"
                          + (f" (+{st.ops_out} with out)" if st.ops_out else "") + f", {st.trig} sin/cos"
                          + (f"; {st.consts} constants ({st.const_ops} ops per parameter set)"
                             if st.consts is not None else "")
                          for st in stats)
        note_text = f" ({c_comment(note)})" if note else ""
        guard = f"{stem.upper()}_H"
        return (banner(what) + f"#ifndef {guard}\n#define {guard}\n\n#include \"{self.prefix}params.h\"\n\n"
                f"{extra}/* Operations after CSE per kernel{note_text}:\n{costs}\n */\n{protos}\n\n#endif\n")

    def _twins(self, loops):
        """(bodies, costs in loops' order) of a model's closed loops: one body per ideal loop NAME and its
        extended twin NAME_x (kernels.twin), compiled once with EXO_X 0 and once with EXO_X 1."""
        by_name, bodies, stats = {k.name: k for k in loops}, [], {}
        for k in loops:
            if k.name.endswith("_x") and k.name[:-2] in by_name:
                continue
            ext = by_name[k.name + "_x"]
            text, (stats[k.name], stats[ext.name]) = self._parts(twin(k, ext), (k, ext))
            bodies.append((k, text))
        return bodies, tuple(stats[k.name] for k in loops)

    def model_module(self, what, paths, blocks, loops, lanes, note="", width=8):
        """{file: text} of a model's kernels and its closed loops, and their costs: NAME_kernels.{h,c} (the
        model kernels, the loops' scalar instances), NAME_loops.h (each loop's body, once), NAME_constants.c
        (the loops' pool of parameter-only values), NAME_lanes.{h,c} (the lane instances, width runs per
        call); paths: the record's member paths (kernels.param_paths)."""
        p, self.pool = self.prefix, _Pool(paths)
        try:
            block_texts, block_stats = zip(*[self.function(k) for k in blocks])
            bodies, loop_stats = self._twins(loops)
            consts = self.pool.source(self)
            n_consts = self.pool.n
        finally:
            self.pool = None
        pool_proto = f"int {p}constants(const void * params, double * c);"
        protos = "\n".join(self.prototype(k) for k in blocks + loops)
        counts = (f"/* The closed loops' parameter-only values, one vector for all (NAME_constants, a loop's table\n"
                  f" * entry): doubles per parameter set. */\n{pool_proto}\n#define {p.upper()}CONSTANTS {n_consts}\n")
        lane_of = {id(k.source): k for k in lanes}
        lane_stats = [_lane_stats(st) for k, st in zip(loops, loop_stats) if id(k) in lane_of]
        skip = {k.name for k in loops if id(k) not in lane_of}
        fills = dict(PREFIX=p, NAME=p[:-1], LOOPS=f"{p}loops.h", WIDTH=width)
        files = {
            f"{p}kernels.h": self._header(what + ": model kernels and closed loops.", f"{p}kernels", blocks + loops,
                                          block_stats + loop_stats, note, protos + "\n\n" + counts, HOT),
            f"{p}kernels.c": banner(what + ": model kernels and closed loops.") + f"#include <math.h>\n\n#include \"{p}kernels.h\"\n\n"
                             + "\n".join(block_texts) + "\n" + _template("loop_scalar.c").substitute(fills),
            f"{p}loops.h": banner(what + ": the closed loops' bodies, included by the scalar kernels and the lanes.")
                           + f"/* Every loop's optional outputs out[{len(loops[0].extra)}] (NULL: not computed): "
                           + c_comment(", ".join(loops[0].extra_names)) + " */\n" + _template("loops.h").template
                           + "\n".join(f"#ifndef EXO_LANES_BODY\n{b}#endif\n" if k.name in skip else b
                                        for k, b in bodies),
            f"{p}constants.c": banner(what + ": the closed loops' parameter-only values.")
                               + f"#include <math.h>\n\n#include \"{p}kernels.h\"\n\n" + consts,
            f"{p}lanes.h": self._header(what + ": closed loops, structure of arrays (batches).", f"{p}lanes", lanes,
                                        lane_stats, note, "\n".join(self.prototype(k) for k in lanes),
                                        f"/* Runs side by side per call; arrays are [entry][lane]. */\n#ifndef EXO_LANES\n"
                                        f"#define EXO_LANES {width}\n#endif\n\n"),
            f"{p}lanes.c": banner(what + ": closed loops, structure of arrays (batches).")
                           + _template("loop_lanes.c").substitute(fills),
        }
        return files, list(block_stats + loop_stats) + lane_stats


def _lane_stats(st):
    """A lane kernel's costs: its loop's, dx only."""
    out = replace(st, name=f"lanes_{st.name}")
    out.ops_out = 0
    return out


def _record_paths(k):
    """The record paths a kernel reads (a pool for one loop on its own: CGenerator.function)."""
    paths = {r.path for r in k.inputs.values() if isinstance(r, Param)}
    return sorted(paths, key=str)
