"""C99 backend: prints the kernel catalogue with SymPy's CSE and C99 code printer.

Per kernel: the inputs it uses are loaded into const locals, sin/cos of every
angle it needs are computed once (so each state vector costs one sin and one
cos per distinct angle), the outputs are put through common-subexpression
elimination together, small integer powers become multiplications, and
SymPy's C99 printer writes the statements.
"""
import functools
import re
from dataclasses import dataclass

import sympy as sp
from sympy.codegen.ast import (Assignment, CodeBlock, Declaration, Element,
                               FunctionPrototype, Pointer, Type, Variable, intc, real, value_const)
from sympy.codegen.cnodes import restrict
from sympy.codegen.rewriting import create_expand_pow_optimization, optimize
from sympy.printing.c import C99CodePrinter

from . import constants, latency
from .kernels import angle_states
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


#: sp.count_ops per expression, once: a statement counted in both the kernel's costs (with and without
#: out), in its lane kernel (unchanged by the Taylor delay) and in both precisions of the controller
_count_ops = functools.lru_cache(maxsize=None)(sp.count_ops)

#: id(kernel) -> (kernel, _cse's result); id(closed loop) -> (loop, _optimized's result)
_OPTIMIZED, _SPLIT = {}, {}


#: an access that C parses as one postfix expression (state[3], pc[17], p->plant.l[0], pc[3*EXO_LANES + l]):
#: safe to print in place of a symbol, with no parentheses
_POSTFIX = re.compile(r"[A-Za-z_]\w*((->|\.)[A-Za-z_]\w*|\[[^\[\]?]*\])*")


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

    def __init__(self, gen, decls, reads, exprs, inline=None, carried=()):
        """decls [(sym, expr)] in CSE order; reads {sym: (name, access, scalar)} (CGenerator._reads); exprs:
        all that will be printed; inline: the reads printed in their uses (None: those used once); carried:
        reads defined before the body (a lane kernel's sin and cos), never declared."""
        self.alias = {s: e for s, e in decls if isinstance(e, sp.Symbol)}
        decls = [(s, e) for s, e in decls if s not in self.alias]
        self.expr, self.rank, self.reads = dict(decls), {s: i for i, (s, _) in enumerate(decls)}, reads
        self.done, self.printed = set(), set()
        keep = {self.root(s) for e in exprs for s in e.free_symbols}
        for s, e in reversed(decls):
            keep |= {self.root(a) for a in e.free_symbols} if s in keep else set()
        uses = _uses([e for s, e in decls if s in keep] + list(exprs))
        count = {}
        for s, n in uses.items():
            count[self.root(s)] = count.get(self.root(s), 0) + n
        if inline is None:
            inline = {s for s, r in reads.items() if count.get(s) == 1 and _POSTFIX.fullmatch(r[1])}
        self.inline = set(inline) | set(carried)
        names = {s: reads[s][1] for s in self.inline}
        names.update({a: names.get(self.root(a), str(self.root(a))) for a in self.alias})
        self.printer = type(gen.printer)(gen.settings, names)     # the generator's printer class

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
        rest = [s for s, r in self.reads.items() if r[1].startswith("(qdel ?") and s not in self.printed]
        self.printed.update(rest)
        return [self.reads[s] for s in sorted(rest, key=str)]

    def text(self, gen, assignments):
        """The statements of assignments [(target, expr)] and of what they need, as C."""
        lines, reads = [], []

        def statement(node):
            if reads:                       # the reads just before it, in as few declarations as fit
                lines.append(gen._reads(reads).rstrip("\n"))
                reads.clear()
            lines.append(self.printer.doprint(CodeBlock(node)))
        for target, e in assignments:
            for sym in self._needed(e):
                if sym in self.inline:
                    continue
                if sym not in self.reads:
                    statement(gen._const(sym, self.expr[sym]))
                elif self.reads[sym][1].startswith("(qdel ?"):
                    reads += self._delayed()
                else:
                    reads.append(self.reads[sym])
            statement(Assignment(target, e))
        return "\n".join(lines)


class CGenerator:
    """Prints kernels as C99 functions; `real` is the floating type (double, or float for boards)."""

    SIGNATURES = SIGNATURES
    LANES, LANE = sp.Symbol("EXO_LANES", integer=True), sp.Symbol("l", integer=True)

    def __init__(self, prefix="exo_", real_type="double"):
        """real_type: the C type of locals (the board controller prints neither precision: emit_controller.py)."""
        self.prefix = prefix
        self.real = Type(real_type)
        # unknown functions print by name: fmin, fmax (derive/systems.py) are C99's
        self.settings = {"allow_unknown_functions": True}
        self.printer = _Printer(self.settings)
        self.pow = [create_expand_pow_optimization(4)]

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

    def _lane_access(self, access):
        """The structure-of-arrays read of what `access` reads in the scalar kernel (not trig[i]: a lane kernel
        carries its sin and cos itself, _carry)."""
        m = re.fullmatch(r"(state|ref)\[(\d+)\]", access)
        if m:
            return f"{m.group(1)}[{m.group(2)}*EXO_LANES + l]"
        if access == "dist_on":
            return "dist_on[l]"
        return access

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
            params = [s for s, access in k.loads.items() if access.startswith("p->")]
            consts, decls, exprs = constants.split(decls, outs + extra, params)
            outs, extra = exprs[:len(outs)], exprs[len(outs):]
            consts = [(s, optimize(e, self.pow)) for s, e in consts]
        decls = trig + [(s, optimize(e, self.pow)) for s, e in decls]
        out = decls, [optimize(e, self.pow) for e in outs], [optimize(e, self.pow) for e in extra], consts
        _SPLIT[id(k)] = (k, out)                # the kernel kept alive: its id is not reused
        return out

    def _cse(self, k):
        """(trig, decls, outputs, extra) after hoisting sin/cos and CSE, before the power expansion; memoised."""
        if id(k) in _OPTIMIZED:
            return _OPTIMIZED[id(k)][1]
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

    def function(self, k):
        """The C definition of kernel k (a closed loop's after its constants function), and its cost.

        The outputs go to the signature's target (dx or out); a loop
        kernel's extra outputs go to out, computed only when out != NULL
        (the temporaries only they need inside the guard).
        """
        head, text, st = self._parts(k)
        return head + text, st

    def _parts(self, k):
        """(C of a closed loop's constants function or "", C of kernel k, its cost): function's. A lane kernel
        reads its loop's constants (the loop prints their function), and computes dx only."""
        decls, outs, extra, consts = self._optimized(k)
        lanes = k.signature.startswith("lanes")
        need_req = _needed(decls, set().union(*(e.free_symbols for e in outs)))
        need_all = _needed(decls, need_req.union(*(e.free_symbols for e in extra)))
        params = {name for name, _ in self.SIGNATURES[k.signature]}
        reads, carried = {}, {}
        for sym, access in k.loads.items():
            row = re.fullmatch(r"trig\[(\d+)\]", access)
            if sym in need_all and lanes and row:        # the lane kernel's own (_carry)
                reads[sym], carried[int(row.group(1))] = (str(sym), str(sym), access), sym
            elif sym in need_all and access not in params:
                reads[sym] = (str(sym), self._lane_access(access) if lanes else access, access)
            elif sym in need_all and lanes and access == "dist_on":
                reads[sp.Symbol("on")] = ("on", "dist_on[l]", access)
        head = ""
        if consts is not None:
            reads, head, n_consts = self._constants(k, consts, reads, need_all)
        if lanes:
            extra, need_all = [], need_req
            on = {sp.Symbol("dist_on", real=True): sp.Symbol("on")}
            decls = [(s, e.xreplace(on)) for s, e in decls]
            outs = [e.xreplace(on) for e in outs]
        index = (lambda i: i * self.LANES + self.LANE) if lanes else (lambda i: i)
        target = TARGETS.get(k.signature, "out")
        order = _Order(self, decls, reads, outs + extra, carried=carried.values())
        text = order.text(self, [(Element(target, [index(i)]), e) for i, e in enumerate(outs)])
        if extra:
            inner = order.text(self, [(Element("out", [i]), e) for i, e in enumerate(extra)])
            text += "\nif (out) {\n" + "\n".join("   " + line for line in inner.splitlines()) + "\n}"
        st = self._stats(k, decls, outs, extra, need_req, need_all)
        if k.signature == "loop":
            st.consts, st.const_ops = n_consts, sum(_count_ops(e) for _, e in consts)
            st.cycles = latency.critical_path(decls, outs)
        return head, self._assemble(k, text, lanes, {row: str(s) for row, s in carried.items()}), st

    def _constants(self, k, consts, reads, need):
        """A closed loop's reads of its constants (pc[i]; its lane kernel's pc[i*EXO_LANES + l], a row per
        constant, and the delayed angles by their Taylor form alone), and the C of NAME_LOOP_constants: the
        values the kernel needs (need) among consts, the parameters it reads as they are, and the record
        members of its delayed angles' Taylor form (eq. 7-8), one statement each: c[16] = p->plant.l[0]*x0,
        the record read in place, a value stored before read back as c[i], a local only for a value not
        stored. Returns (reads, C text (none for a lane kernel), number of constants)."""
        params = {s: (str(s), a, a) for s, a in k.loads.items() if a.startswith("p->")}
        slots = [s for s in params if s in need] + [s for s, _ in consts if s in need]
        out = {s: r for s, r in reads.items() if s not in params}
        row = "pc[{}*EXO_LANES + l]" if k.signature == "lanes" else "pc[{}]"
        out.update({s: (str(s), row.format(i), "pc") for i, s in enumerate(slots)})
        members = []

        def slot(m):
            members.extend([m.group(0)] if m.group(0) not in members else [])
            return f"pc[{len(slots) + members.index(m.group(0))}]"
        for s, (name, access, scalar) in list(out.items()):
            if access.startswith("(qdel ?"):
                access = re.sub(r"p->[A-Za-z_][\w.]*(\[\d+\])*", slot, access)
                if k.signature == "lanes":
                    taylor = re.fullmatch(r"\(qdel \? qdel\[\d+\] : (.*)\)", access).group(1)
                    access = "(" + re.sub(r"\b(state|pc)\[(\d+)\]", r"\1[\2*EXO_LANES + l]", taylor) + ")"
                out[s] = (name, access, scalar)
        if k.signature == "lanes":              # the loop's own call prints the function
            return out, "", len(slots) + len(members)
        stored = {s: (f"c[{i}]", f"c[{i}]", "c") for i, s in enumerate(slots) if s not in params}
        unstored = [(s, e) for s, e in consts if s not in stored]
        values = [dict(consts).get(s, s) for s in slots]
        body = _Order(self, unstored, {**params, **stored}, values, set(params) | set(stored)).text(
            self, [(Element("c", [i]), e) for i, e in enumerate(values)])
        body += "".join(f"\nc[{len(slots) + j}] = {m};" for j, m in enumerate(members))
        n = len(slots) + len(members)
        cast = f"const {self.prefix}params *p = (const {self.prefix}params *)params;\n" if "p->" in body else "(void)params;\n"
        text = (f"/* {self.prefix}{k.name}'s parameter-only values into c[{n}] (derive/constants.py); c NULL: the count */\n"
                f"{self.constants_prototype(k)[:-1]}\n{{\n   if (!c) return {n};\n"
                + "".join(f"   {line}\n" for line in (cast + body).splitlines()) + f"   return {n};\n}}\n\n")
        return out, text, n

    def constants_source(self, what, header, texts):
        """The source of the closed loops' constants functions (module's constants), declared in header: one
        per loop, called by the scalar loop and the SIMD lanes alike."""
        return banner(what) + f"#include <math.h>\n\n#include \"{header}\"\n\n" + "".join(texts)

    def constants_prototype(self, k):
        """The prototype of a closed loop's constants function (_constants)."""
        return f"int {self.prefix}{k.name}_constants(const void * params, double * c);"

    def _reads(self, reads):
        """The kernel's input reads as const locals (_const_reads).

        Reads of the form "(qdel ? qdel[k] : taylor)" (the delayed angles, systems.closed_loop) are one
        conditional each: the given angles, or their Taylor form (eq. 7-8); the compiler makes them one branch.
        """
        delayed = [(name, re.fullmatch(r"\(qdel \? (qdel\[\d+\]) : (.*)\)", access)) for name, access, _ in reads]
        delayed = [(name, m.group(1), m.group(2)) for name, m in delayed if m]
        reads = [r for r in reads if not r[1].startswith("(qdel ?")]
        return self._const_reads(reads) + self._delayed_reads(delayed)

    def _delayed_reads(self, delayed):
        if not delayed:
            return ""
        real = self.printer.doprint(self.real)
        return "".join(f"const {real} {n} = qdel ? {given} : {taylor};\n" for n, given, taylor in delayed)

    def _const_reads(self, reads):
        """The reads as const locals, those of one struct member or array together, in declarations of at
        most 110 characters."""
        groups = {}
        for name, access, scalar in reads:
            groups.setdefault(re.sub(r"\[[^\]]*\]", "", scalar.split("(")[0]) or scalar, []).append(
                f"{name} = {access}")
        real = self.printer.doprint(self.real)
        lines, line = [], ""
        for item in (item for items in groups.values() for item in items):
            if line and len(line) + len(item) > 110:
                lines.append(line[:-2] + ";")
                line = ""
            line = (line or f"const {real} ") + item + ", "
        return "".join(f"{line}\n" for line in lines + ([line[:-2] + ";"] if line else []))

    def _carry(self, k, names):
        """A lane kernel's sin and cos of its angles (the scalar kernel's trig[i], named names[i], else trig_i),
        carried from x_from and sc_from by exo_carry and stored to sc (unconditionally: a masked vector store
        is slow on AMD's cores); big[l] = 1 where an increment is past the series."""
        lines, stores, fits = [], [], []
        for j, i in enumerate(angle_states(k.in_names)):
            s, c = (f"{r}*EXO_LANES + l" for r in (2 * j, 2 * j + 1))
            sn, cn = (names.get(r, f"trig_{r}") for r in (2 * j, 2 * j + 1))
            lines += [f"double {sn}, {cn};",
                      f"const double carry_{j} = state[{i}*EXO_LANES + l] - x_from[{i}*EXO_LANES + l];",
                      f"exo_carry(carry_{j}, sc_from[{s}], sc_from[{c}], &{sn}, &{cn});"]
            stores += [f"sc[{s}] = {sn};", f"sc[{c}] = {cn};"]
            fits.append(f"fabs(carry_{j}) <= EXO_SERIES_MAX")
        flag = f"{' && '.join(fits)} ? 0.0 : 1.0" if fits else "0.0"
        return "\n".join(lines + stores + [f"big[l] = {flag};"]) + "\n"

    def _assemble(self, k, text, lanes, carried=None):
        """Head, (void) casts of unused arguments, the params cast, and the body (a lane kernel's after its
        carried sin and cos, named by carried: {trig row: name})."""
        sig = k.signature
        if lanes:
            text = self._carry(k, carried or {}) + text
        unused = [nm for nm, _ in self.SIGNATURES[sig] if not re.search(rf"\b{nm}\b", text)
                  and nm != TARGETS.get(sig, "out") and not (nm == "params" and re.search(r"\bp->|\bpc\[", text))]
        pre = "".join(f"   (void){nm};\n" for nm in unused)
        if any(t == "const void *" and nm == "params" for nm, t in self.SIGNATURES[sig]) and "p->" in text:
            pre += f"   const {self.prefix}params *p = (const {self.prefix}params *)params;\n"
        if re.search(r"\bpc\[", text) and not lanes:
            pre += "   const double *pc = (const double *)params;\n"
        head = self.prototype(k)[:-1]
        if lanes:
            inner = "\n".join("      " + line for line in text.splitlines())
            text = f"   EXO_SIMD\n   for (int l = 0; l < EXO_LANES; ++l) {{\n{inner}\n   }}"
        else:
            text = "\n".join("   " + line for line in text.splitlines())
        return f"{self._doc(k)}{head}\n{{\n{pre}{text}\n}}\n"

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

    def module(self, what, stem, kernels, lanes=None, note="", constants=None):
        """Header and source text of one C module, and the kernels' costs (lanes: runs per call; note: a
        line for the ops comment, the solve form of M x = b; constants: a list that takes the closed loops'
        constants functions, for constants_source, instead of the module's source)."""
        guard = f"{stem.upper()}_H"
        stats, parts = [], []
        for k in kernels:
            head, text, st = self._parts(k)
            (parts if constants is None else constants).append(head)
            parts.append(text)
            stats.append(st)
        costs = "\n".join(f" *   {self.prefix}{st.name}: {st.ops} ops"
                          + (f" (+{st.ops_out} with out)" if st.ops_out else "") + f", {st.trig} sin/cos"
                          + (f"; {st.consts} constants ({st.const_ops} ops per parameter set)"
                             if st.consts is not None else "")
                          for st in stats)
        note_text = f" ({c_comment(note)})" if note else ""
        protos = "\n".join(self.prototype(k) + (f"\n{self.constants_prototype(k)}" if k.signature == "loop" else "")
                           for k in kernels)
        counts = "".join(f"#define {(self.prefix + st.name).upper()}_CONSTANTS {st.consts}\n"
                         for st in stats if st.consts is not None)
        extra = (f"/* Runs side by side per call; arrays are [entry][lane]. */\n#ifndef EXO_LANES\n"
                 f"#define EXO_LANES {lanes}\n#endif\n\n" if lanes else "")
        if any(k.signature == "loop" for k in kernels):
            extra += HOT
        header = (banner(what) + f"#ifndef {guard}\n#define {guard}\n\n#include \"{self.prefix}params.h\"\n\n"
                  f"{extra}/* Operations after CSE per kernel{note_text}:\n{costs}\n */\n{protos}\n\n"
                  + (f"/* The closed loops' constants (NAME_LOOP_constants): doubles per parameter set. */\n{counts}\n"
                     if counts else "") + "#endif\n")
        prelude = ""
        if lanes:
            prelude = ("/* Built with -DEXO_OMP_SIMD -fopenmp-simd the lane loops are vectorised; with\n"
                       " * -DEXO_LIBMVEC (GCC on x86-64 glibc >= 2.35, with -fno-builtin-tanh and -lmvec)\n"
                       " * tanh is glibc's vector variant. errno is not read. */\n"
                       "#if defined(EXO_LIBMVEC) && defined(__GNUC__)\n"
                       "__attribute__((simd(\"notinbranch\"), const)) double tanh(double);\n#endif\n"
                       "#ifdef EXO_OMP_SIMD\n#define EXO_SIMD _Pragma(\"omp simd\")\n#else\n#define EXO_SIMD\n#endif\n\n")
        include = f"#include \"{stem}.h\"\n" + ("#include \"exo_series.h\"\n" if lanes else "")
        source = banner(what) + f"#include <math.h>\n\n{include}\n" + prelude + "\n".join(parts)
        return header, source, stats
