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
                               FunctionPrototype, Pointer, Type, Variable, intc, real, value_const)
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


def hoist_trig(exprs):
    """Replace sin(a), cos(a) by locals, one sin and one cos per distinct angle a."""
    args = set()
    for e in exprs:
        for f in e.atoms(sp.sin, sp.cos):
            a = f.args[0]
            args.add(-a if a.could_extract_minus_sign() else a)
    decls, sub = [], {}
    for a in sorted(args, key=sp.default_sort_key):
        s, c = sp.Symbol(f"sin_{_ident(a)}", real=True), sp.Symbol(f"cos_{_ident(a)}", real=True)
        sub.update({sp.sin(a): s, sp.cos(a): c, sp.sin(-a): -s, sp.cos(-a): c})
        decls += [(s, sp.sin(a)), (c, sp.cos(a))]
    out = [e.xreplace(sub) for e in exprs]
    for e in out:
        assert not e.atoms(sp.sin, sp.cos), e.atoms(sp.sin, sp.cos)
    return decls, out


class CGenerator:
    """Prints kernels as C99 functions; `real` is the floating type (double, or float for boards)."""

    SIGNATURES = {
        "block": [("in", "const double *"), ("p", "const exo_params *"), ("out", "double *")],
        "loop": [("t", "double"), ("state", "const double *"), ("p", "const exo_params *"),
                 ("dist_on", "int"), ("out", "double *")],
    }

    def __init__(self, prefix="exo_"):
        self.prefix = prefix
        self.printer = C99CodePrinter()
        self.pow = [create_expand_pow_optimization(4)]

    def _args(self, signature):
        out = []
        for name, ctype in self.SIGNATURES[signature]:
            if ctype == "double":
                out.append(Variable(sp.Symbol(name), type=real))
            elif ctype == "int":
                out.append(Variable(sp.Symbol(name), type=intc))
            else:
                base = Type(ctype.split()[-2]) if "exo_params" in ctype else real
                attrs = {value_const} if ctype.startswith("const") else set()
                out.append(Pointer(sp.Symbol(name), base, attrs=attrs))
        return out

    def prototype(self, k):
        proto = FunctionPrototype(Type("void"), self.prefix + k.name, self._args(k.signature))
        return self.printer.doprint(proto) + ";"

    def function(self, k):
        """The C definition of kernel k, and its cost."""
        exprs = [sp.sympify(e) for e in k.outputs]
        trig, exprs = hoist_trig(exprs)
        tmps, exprs = sp.cse(exprs, symbols=sp.numbered_symbols("x"), order="canonical")
        tmps = [(s, optimize(e, self.pow)) for s, e in tmps]
        exprs = [optimize(e, self.pow) for e in exprs]
        used = set()
        for e in [*exprs, *(e for _, e in tmps), *(e for _, e in trig)]:
            used |= e.free_symbols
        body = []
        params = {name for name, _ in self.SIGNATURES[k.signature]}
        for sym, access in k.loads.items():
            if sym in used and access not in params:
                body.append(self._const(sym, sp.Symbol(access)))
        trig_used = [(s, e) for s, e in trig if any(s in x.free_symbols for x in [*exprs, *(t for _, t in tmps)])]
        body += [self._const(s, e) for s, e in trig_used]
        body += [self._const(s, e) for s, e in tmps]
        body += [Assignment(Element("out", [i]), e) for i, e in enumerate(exprs)]
        text = self.printer.doprint(CodeBlock(*body))
        unused = [name for name, _ in self.SIGNATURES[k.signature]
                  if name != "out" and not re.search(rf"\b{name}\b", text)]
        voids = "".join(f"   (void){name};\n" for name in unused)
        fdef = self.printer.doprint(FunctionDefinition(Type("void"), self.prefix + k.name,
                                                       self._args(k.signature), CodeBlock(*body)))
        head, rest = fdef.split("{", 1)
        ops = sum(sp.count_ops(e) for e in [*exprs, *(e for _, e in tmps)])
        doc = self._doc(k)
        return f"{doc}{head.rstrip()}\n{{\n{voids}{rest.lstrip(chr(10))}\n", Stats(k.name, ops, len(trig_used))

    def _const(self, sym, value):
        return Declaration(Variable(sym, type=real, attrs={value_const}, value=value))

    def _doc(self, k):
        ins = ", ".join(k.in_names) if k.in_names else ""
        where = {"block": "in", "loop": "state"}[k.signature]
        return (f"/* {k.doc}\n"
                f" *   {where}[{k.n_in}]: {ins}\n"
                f" *   out[{k.n_out}]: {', '.join(k.out_names)}\n"
                f" */\n")

    def params_header(self, model_fields, param_fields):
        def member(name, shape, doc):
            dims = "" if shape is None else "".join(f"[{d}]" for d in (shape if isinstance(shape, tuple) else (shape,)))
            return f"    double {name}{dims};  /* {doc} */\n"

        model = "".join(member(*f) for f in model_fields)
        params = "".join(f"    {shape} {name};  /* {doc} */\n" if isinstance(shape, str) else member(name, shape, doc)
                         for name, shape, doc in param_fields)
        guard = f"{self.prefix.upper()}PARAMS_H"
        return (banner("Parameter structs of the exogen kernels (DESIGN.md sections 2-7).") +
                f"#ifndef {guard}\n#define {guard}\n\n"
                f"typedef struct {{\n{model}}} {self.prefix}model;\n\n"
                f"typedef struct {{\n{params}}} {self.prefix}params;\n\n#endif\n")

    def module(self, what, stem, kernels):
        """Header and source text of one C module, and the kernels' costs."""
        guard = f"{stem.upper()}_H"
        protos = "\n".join(self.prototype(k) for k in kernels)
        header = (banner(what) + f"#ifndef {guard}\n#define {guard}\n\n#include \"{self.prefix}params.h\"\n\n"
                  f"{protos}\n\n#endif\n")
        parts, stats = [], []
        for k in kernels:
            text, st = self.function(k)
            parts.append(text)
            stats.append(st)
        source = banner(what) + f"#include <math.h>\n\n#include \"{stem}.h\"\n\n" + "\n".join(parts)
        return header, source, stats
