"""NAME_symbolic.py: a model's M, C, G and adj(M), det(M) as SymPy srepr strings, for `exogen.symbolic`.

adj(M) and det(M) only for n <= linalg.ADJUGATE_MAX_N: in closed form they grow as n! (det of a 4 x 4 M
is 105 kB of srepr, its adjugate 590 kB); larger models carry M, C and G (docs/linearize.md).

The runtime never imports derive/ (it is not in the wheel): the expressions
travel as plain data, every string printed with repr, and exogen.symbolic
parses them with sympy. Symbols: q1.., q1dot.. (real), m1.., l1.., d1..,
I1.., g (positive), the model file's link parameters (docs/design.md 1-2).
"""
import pprint

import sympy as sp

from .emit import GENERATED_BY
from .linalg import ADJUGATE_MAX_N, inverse
from .model import model


def symbolic_data(spec):
    """{variant: {M, C, G[, adjM, detM]: srepr}} and the symbol names of one model file (eq. 1-4)."""
    out = {}
    for variant in spec.variants:
        mdl = model(variant, spec.chain)
        out[variant] = {"M": sp.srepr(mdl.M), "C": sp.srepr(mdl.C), "G": sp.srepr(mdl.G)}
        if spec.n <= ADJUGATE_MAX_N:
            out[variant].update(adjM=sp.srepr(mdl.M.adjugate()), detM=sp.srepr(inverse(mdl.M)[1]))
    mdl = model(spec.variants[0], spec.chain)
    return {"q": [str(s) for s in mdl.q], "qdot": [str(s) for s in mdl.qdot],
            "params": [str(s) for s in mdl.params.all()], "variants": out}


def symbolic_py(spec):
    """The text of generated/NAME_symbolic.py (imports nothing; strings are repr-escaped by pprint)."""
    return (f'"""GENERATED FILE: written by exogen\'s {GENERATED_BY}. Do not edit by hand.\n\n'
            f"Model {spec.name}: M, C (Coriolis matrix, c = C qdot), G, adj(M), det(M) as SymPy srepr strings\n"
            f'(docs/design.md section 2), parsed by exogen.symbolic.\n"""\n'
            f"SYMBOLIC = {pprint.pformat(symbolic_data(spec), width=110, sort_dicts=False)}\n")
