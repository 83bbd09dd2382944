"""C99 backend: prints the kernel catalogue with SymPy's CSE and C99 code printer.

Per kernel: the inputs it uses are loaded into const locals, sin/cos of every
angle it needs are computed once (so each state vector costs one sin and one
cos per distinct angle), the outputs are put through common-subexpression
elimination together, small integer powers become multiplications, and
SymPy's C99 printer writes the statements.
"""
import re
from dataclasses import dataclass

import sympy as sp
from sympy.codegen.ast import (Assignment, CodeBlock, Declaration, Element, FunctionDefinition,
                               FunctionPrototype, Pointer, Type, Variable, float32, intc, real, value_const)
from sympy.codegen.cnodes import restrict
from sympy.codegen.rewriting import create_expand_pow_optimization, optimize
from sympy.printing.c import C99CodePrinter

GENERATED_BY = "derive/ (python -m derive, `make derive`)"


def banner(what):
    return (f"/* {what}\n"
            f" *\n"
            f" * GENERATED FILE: written by exogen's {GENERATED_BY} from the\n"
            f" * Euler-Lagrange model of ../shared/DESIGN.md. Do not edit by hand:\n"
            f" * change derive/ and run `make derive`.\n"
            f" */\n")


@dataclass
class Stats:
    """Per-kernel cost after CSE: arithmetic operations and sin/cos calls."""

    name: str
    ops: int
    trig: int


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


class CGenerator:
    """Prints kernels as C99 functions; `real` is the floating type (double, or float for boards)."""

    SIGNATURES = {
        "block": [("in", "const double *"), ("p", "const params *"), ("out", "double *")],
        "loop": [("t", "double"), ("state", "const double *"), ("p", "const params *"),
                 ("dist_on", "int"), ("out", "double *")],
        "loopref": [("t", "double"), ("state", "const double *"), ("p", "const params *"),
                    ("dist_on", "int"), ("trig", "const double *"), ("out", "double *")],
        "trig": [("t", "double"), ("p", "const params *"), ("out", "double *")],
        "delayed": [("t", "double"), ("state", "const double *"), ("p", "const params *"),
                    ("dist_on", "int"), ("qdel", "const double *"), ("out", "double *")],
        # structure of arrays, EXO_LANES runs side by side: x[i] of lane l at x[i * EXO_LANES + l]
        "lanes": [("t", "double"), ("state", "const double *restrict"), ("p", "const double *restrict"),
                  ("dist_on", "const double *restrict"), ("trig", "const double *restrict"),
                  ("out", "double *restrict")],
    }
    LANES, LANE = sp.Symbol("EXO_LANES", integer=True), sp.Symbol("l", integer=True)

    def __init__(self, prefix="exo_", real_type="double", single=False):
        """real_type: the C type of locals (a typedef such as exo_real); single: float literals and sinf/cosf."""
        self.prefix = prefix
        self.real = Type(real_type)
        # unknown functions print by name: fmin, fmax (derive/kernels.py) are C99's
        self.printer = C99CodePrinter(settings={"allow_unknown_functions": True,
                                                **({"type_aliases": {real: float32}} if single else {})})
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
                base = real if word == "double" else Type(self.prefix + word if word == "params" else word)
                attrs = {value_const} if ctype.startswith("const") else set()
                if ctype.endswith("restrict"):
                    attrs.add(restrict)
                out.append(Pointer(sp.Symbol(name), base, attrs=attrs))
        return out

    def prototype(self, k, flat=None):
        sig, name = self._name(k, flat)
        proto = FunctionPrototype(Type("void"), name, self._args(sig))
        return self.printer.doprint(proto) + ";"

    def _name(self, k, flat):
        return ("lanes", f"{self.prefix}lanes_{k.name}") if flat else (k.signature, self.prefix + k.name)

    def _lane_access(self, access, flat):
        """The structure-of-arrays read of what `access` reads in the scalar kernel."""
        m = re.fullmatch(r"(state|trig)\[(\d+)\]", access)
        if m:
            return f"{m.group(1)}[{m.group(2)}*EXO_LANES + l]"
        if access == "dist_on":
            return "dist_on[l]"
        if access.startswith("p->"):
            return f"p[{flat.index(access)}*EXO_LANES + l]"
        return access

    def function(self, k, flat=None):
        """The C definition of kernel k, and its cost.

        flat: the exo_params layout (kernels.flat_layout()) to print the
        structure-of-arrays variant of a loop kernel, EXO_LANES runs per call.
        """
        if k.calls:
            return self._wrapper(k), Stats(k.name, 0, 0)
        exprs = [sp.sympify(e) for e in k.outputs]
        trig, exprs = hoist_trig(exprs)
        tmps, exprs = sp.cse(exprs, symbols=sp.numbered_symbols("x", real=True), order="canonical")
        tmps = [(s, optimize(e, self.pow)) for s, e in tmps]
        exprs = [optimize(e, self.pow) for e in exprs]
        needed = set().union(*(x.free_symbols for x in [*exprs, *(t for _, t in tmps)]))
        trig_used = []
        for s, e in reversed(trig):
            if s in needed:
                trig_used.insert(0, (s, e))
                needed |= e.free_symbols
        sig, name = self._name(k, flat)
        body = []
        params = {name for name, _ in self.SIGNATURES[k.signature]}
        for sym, access in k.loads.items():
            if sym in needed and access not in params:
                body.append(self._const(sym, sp.Symbol(self._lane_access(access, flat) if flat else access)))
            elif sym in needed and flat and access == "dist_on":
                body.append(self._const(sp.Symbol("on"), sp.Symbol("dist_on[l]")))
        if flat:
            exprs = [e.xreplace({sp.Symbol("dist_on", real=True): sp.Symbol("on")}) for e in exprs]
            tmps = [(s, e.xreplace({sp.Symbol("dist_on", real=True): sp.Symbol("on")})) for s, e in tmps]
        body += [self._const(s, e) for s, e in trig_used]
        body += [self._const(s, e) for s, e in tmps]
        out_index = (lambda i: i * self.LANES + self.LANE) if flat else (lambda i: i)
        body += [Assignment(Element("out", [out_index(i)]), e) for i, e in enumerate(exprs)]
        text = self.printer.doprint(CodeBlock(*body))
        unused = [nm for nm, _ in self.SIGNATURES[sig] if nm != "out" and not re.search(rf"\b{nm}\b", text)]
        voids = "".join(f"   (void){nm};\n" for nm in unused)
        if flat:
            inner = "\n".join("   " + line for line in text.splitlines())
            fdef = self.printer.doprint(FunctionDefinition(Type("void"), name, self._args(sig), CodeBlock()))
            head = fdef.split("{", 1)[0]
            rest = f"EXO_SIMD\n   for (int l = 0; l < EXO_LANES; ++l) {{\n{inner}\n   }}\n}}"
        else:
            fdef = self.printer.doprint(FunctionDefinition(Type("void"), name, self._args(sig), CodeBlock(*body)))
            head, rest = fdef.split("{", 1)
        ops = sum(sp.count_ops(e) for e in [*exprs, *(e for _, e in tmps),
                                            *(e for _, e in trig_used if not isinstance(e, (sp.sin, sp.cos)))])
        doc = self._doc(k)
        calls = sum(1 for _, e in trig_used if isinstance(e, (sp.sin, sp.cos)))
        return f"{doc}{head.rstrip()}\n{{\n{voids}{rest.lstrip(chr(10))}\n", Stats(name[len(self.prefix):], ops, calls)

    def _wrapper(self, k):
        """NAME(t, state, p, dist_on, out): the reference's sin and cos, then NAME_ref (kernels.stage_kernels)."""
        callee, n_trig = k.calls
        head = self.prototype(k)[:-1]
        p = self.prefix
        return (f"{self._doc(k)}{head}\n{{\n   double trig[{n_trig}];\n   {p}reference_trig(t, p, trig);\n"
                f"   {p}{callee}(t, state, p, dist_on, trig, out);\n}}\n")

    def _const(self, sym, value):
        return Declaration(Variable(sym, type=self.real, attrs={value_const}, value=value))

    def _doc(self, k):
        ins = ", ".join(k.in_names) if k.in_names else ""
        where = "state" if k.signature in ("loop", "delayed") else "in"
        return (f"/* {k.doc}\n"
                f" *   {where}[{k.n_in}]: {ins}\n"
                f" *   out[{k.n_out}]: {', '.join(k.out_names)}\n"
                f" */\n")

    def params_header(self, model_fields, param_fields):
        def member(name, shape, doc):
            dims = "" if shape is None else "".join(f"[{d}]" for d in (shape if isinstance(shape, tuple) else (shape,)))
            return f"    double {name}{dims};  /* {doc} */\n"

        model = "".join(member(*f) for f in model_fields)
        params = "".join(f"    {self.prefix}{shape} {name};  /* {doc} */\n" if isinstance(shape, str)
                         else member(name, shape, doc)
                         for name, shape, doc in param_fields)
        guard = f"{self.prefix.upper()}PARAMS_H"
        return (banner("Parameter structs of the exogen kernels (DESIGN.md sections 2-7).") +
                f"#ifndef {guard}\n#define {guard}\n\n"
                f"typedef struct {{\n{model}}} {self.prefix}model;\n\n"
                f"typedef struct {{\n{params}}} {self.prefix}params;\n\n#endif\n")

    def module(self, what, stem, kernels, flat=None, lanes=8):
        """Header and source text of one C module, and the kernels' costs.

        With flat (the exo_params layout), the module holds the structure-of-
        arrays variants of the loop kernels, `lanes` runs per call.
        """
        guard = f"{stem.upper()}_H"
        protos = "\n".join(self.prototype(k, flat) for k in kernels)
        extra = (f"/* Runs side by side per call; arrays are [entry][lane]. */\n#define EXO_LANES {lanes}\n\n"
                 if flat else "")
        header = (banner(what) + f"#ifndef {guard}\n#define {guard}\n\n#include \"{self.prefix}params.h\"\n\n"
                  f"{extra}{protos}\n\n#endif\n")
        parts, stats = [], []
        for k in kernels:
            text, st = self.function(k, flat)
            parts.append(text)
            if not k.calls:                    # a wrapper's cost is its NAME_ref's and reference_trig's
                stats.append(st)
        prelude = ""
        if flat:
            prelude = ("/* Built with -DEXO_OMP_SIMD -fopenmp-simd the lane loops are vectorised; with\n"
                       " * -DEXO_LIBMVEC (GCC on x86-64 glibc >= 2.35, with -fno-builtin-sin, -cos, -tanh and\n"
                       " * -lmvec) sin, cos and tanh are glibc's vector variants. errno is not read. */\n"
                       "#if defined(EXO_LIBMVEC) && defined(__GNUC__)\n"
                       "__attribute__((simd(\"notinbranch\"), const)) double sin(double);\n"
                       "__attribute__((simd(\"notinbranch\"), const)) double cos(double);\n"
                       "__attribute__((simd(\"notinbranch\"), const)) double tanh(double);\n#endif\n"
                       "#ifdef EXO_OMP_SIMD\n#define EXO_SIMD _Pragma(\"omp simd\")\n#else\n#define EXO_SIMD\n#endif\n\n")
        source = banner(what) + f"#include <math.h>\n\n#include \"{stem}.h\"\n\n" + prelude + "\n".join(parts)
        return header, source, stats
