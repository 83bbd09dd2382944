"""`exogen.symbolic(NAME)`: a model's SymPy matrices, parsed from the plain data derive/ writes.

generated/NAME_symbolic.py holds M, C, G, adj(M) and det(M) as SymPy srepr
strings (derive/symbolic.py); sympy is imported here only, on the first call
(the optional extra `exogen[symbolic]`).
"""
import functools
from pathlib import Path
from dataclasses import dataclass

from .cache import read_literal
from .registry import model, optional


@dataclass(frozen=True)
class Symbolic:
    """One model variant in SymPy (docs/design.md section 2): M(q) qddot + C(q, qdot) qdot + G(q) = tau.

    C is the Coriolis matrix (Christoffel symbols, c = C qdot); x = [q1, q1dot, ...] (section 1) and
    xdot = f(x) + g(x) tau with f = [qdot_i; -(M^-1 (c + G))_i], g = [0; M^-1] interleaved (eq. 2-4),
    M^-1 = adj(M) / det(M); for n > 3 f and g are None (the closed-form M^-1 grows as n!: solve with M).
    q, qdot, params: the Symbols (params: m1.., l1.., d1.., I1.., g).
    """

    M: object
    C: object
    G: object
    c: object
    f: object
    g: object
    x: object
    q: object
    qdot: object
    params: tuple


@functools.lru_cache(maxsize=None)
def symbolic(name: str, variant: str = "lagrangian") -> Symbolic:
    """The SymPy model of model file `name` (exogen.symbolic("exo3")): M, C, G, c and the f/g form."""
    m = model(name)
    info = m.meta
    if variant not in info["variants"]:
        raise ValueError(f"model {name!r} has variants {', '.join(map(repr, info['variants']))}, not {variant!r}")
    sp = optional("sympy", "symbolic")
    data = read_literal(Path(str(m.src / f"{m.name}_symbolic.py")), "SYMBOLIC")
    ex = {k: sp.sympify(v) for k, v in data["variants"][variant].items()}
    by_name = {str(s): s for e in ex.values() for s in e.free_symbols}
    q, qdot = (sp.Matrix([by_name.get(nm, sp.Symbol(nm, real=True)) for nm in data[k]]) for k in ("q", "qdot"))
    params = tuple(by_name.get(nm, sp.Symbol(nm, positive=True)) for nm in data["params"])
    n = len(q)
    c = ex["C"] * qdot
    x = sp.Matrix([v for i in range(n) for v in (q[i], qdot[i])])
    if "adjM" not in ex:            # n > 3: no closed-form M^-1 is written (derive/symbolic.py)
        return Symbolic(ex["M"], ex["C"], ex["G"], c, None, None, x, q, qdot, params)
    Minv = ex["adjM"] / ex["detM"]
    acc = -Minv * (c + ex["G"])
    f, g = sp.zeros(2 * n, 1), sp.zeros(2 * n, n)
    for i in range(n):
        f[2 * i], f[2 * i + 1] = qdot[i], acc[i]
        g[2 * i + 1, :] = Minv[i, :]
    return Symbolic(ex["M"], ex["C"], ex["G"], c, f, g, x, q, qdot, params)
