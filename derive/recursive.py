"""M, c, G of a planar chain in O(n^2) named terms, for the generated C (docs/design.md section 2.1).

In the absolute link angles phi (phi = P q + rest, P_ai = sign_i for i <= a)
and their rates w = P qdot, the chain's Euler-Lagrange equations are

    sum_b Mphi_ab phiddot_b + sum_b A_ab w_b^2 + g (s_a sin(phi_a) + h_a cos(phi_a)) = Q_a,
    Mphi_ab = K_ab cos(phi_a - phi_b) + H_ab sin(phi_a - phi_b),
    A_ab = K_ab sin(phi_a - phi_b) - H_ab cos(phi_a - phi_b)      (-dMphi_ab/dphi_a),

with mu_a = sum_{k>a} m_k (the mass beyond link a), s_a = m_a d_a + l_a mu_a
and h_a = m_a d_perp_a (its first moment about joint a along and across the
link), K_aa = I_a + m_a (d_a^2 + d_perp_a^2) + l_a^2 mu_a, K_ab = l_min(a,b)
s_max(a,b), H_ab = l_a h_b for a < b, H_ab = -H_ba (A and H antisymmetric).
The joint coordinates take the generalized forces Q = P^T (...): M = P^T Mphi
P, c = P^T cphi, G = P^T gphi, each (P^T v)_i = sign_i sum_{a>=i} v_a a suffix
sum; and C(q, qdot)^T qdot = dT/dq = P^T (-w_a sum_b A_ab w_b). Every suffix
sum, rate and product is a symbol of its own (defs, as derive/linalg.py's
Factor), so nothing is expanded: M in about 3 n^2 operations, c, G and C^T
qdot in about 4 n^2, plus the sin and cos of the n(n-1)/2 relative angles
(systems.angle_input). derive/model.py's Euler-Lagrange model is the
independent check (tests/test_recursive.py).
"""
from dataclasses import dataclass

import sympy as sp

from .model import Chain, ModelParams, link_angles


@dataclass
class Terms:
    """M, c, G and C^T qdot of one model at one state, over the symbols assigned in defs (in order)."""

    M: sp.Matrix
    c: sp.Matrix
    G: sp.Matrix
    CTw: sp.Matrix        # C(q, qdot)^T qdot (the momentum DO, docs/design.md section 10.1)
    defs: list


def expanded(e, qdot) -> Terms:
    """The Terms of an evaluated model's own expressions (the printed 'paper' variant): no defs."""
    return Terms(e.M, e.c, e.G, e.C.T * sp.Matrix(qdot), [])


class _Named:
    """Symbols TAG_NAME, each assigned once in defs; a Number or a lone symbol is used as it is."""

    def __init__(self, tag):
        self.tag, self.defs = tag, []

    def __call__(self, name, expr):
        expr = sp.sympify(expr)
        if expr.is_Number or expr.is_Symbol:
            return expr
        s = sp.Symbol(f"{self.tag}{name}", real=True)
        self.defs.append((s, expr))
        return s

    def suffix(self, name, sign, v):
        """(P^T v)_i = sign_i (v_i + v_{i+1} + ... + v_n): the suffix sums named, then signed."""
        n, acc, out = len(v), sp.Integer(0), [None] * len(v)
        for i in reversed(range(n)):
            acc = self(f"{name}{i + 1}", v[i] + acc)
            out[i] = sign[i] * acc
        return sp.Matrix(out)


def _inertia(chain, par, named):
    """(K, H, s, h): K_ab (symmetric), H_ab (antisymmetric), s_a and h_a of the header, parameter-only
    (derive/constants.py lifts them)."""
    n = chain.n
    mu = [sp.Integer(0)] * n
    for a in reversed(range(n - 1)):
        mu[a] = named(f"mu{a + 1}", par.m[a + 1] + mu[a + 1])
    s = [named(f"s{a + 1}", par.m[a] * par.d[a] + par.l[a] * mu[a]) for a in range(n)]
    h = [named(f"h{a + 1}", par.m[a] * par.d_perp[a]) for a in range(n)]
    K = sp.Matrix(n, n, lambda a, b: par.I[a] + par.m[a] * (par.d[a] ** 2 + par.d_perp[a] ** 2)
                  + par.l[a] ** 2 * mu[a] if a == b else par.l[min(a, b)] * s[max(a, b)])
    H = sp.Matrix(n, n, lambda a, b: 0 if a == b else par.l[a] * h[b] if a < b else -par.l[b] * h[a])
    return K, H, s, h


def _mass_matrix(chain, K, H, phi, named):
    """M_ij = sign_i sign_j R_ij, R_ij = sum_{a>=i, b>=j} Mphi_ab, by
    R_ij = Mphi_ij + R_i+1,j + R_i,j+1 - R_i+1,j+1 over i <= j (R symmetric)."""
    n, sign = chain.n, chain.signs
    R = {}

    def r(i, j):
        return R.get((min(i, j), max(i, j)), sp.Integer(0)) if max(i, j) < n else sp.Integer(0)

    for i in reversed(range(n)):
        for j in reversed(range(i, n)):
            mphi = K[i, j] if i == j else K[i, j] * sp.cos(phi[i] - phi[j]) + H[i, j] * sp.sin(phi[i] - phi[j])
            R[i, j] = named(f"R{i + 1}_{j + 1}", mphi + r(i + 1, j) + r(i, j + 1) - r(i + 1, j + 1))
    return sp.Matrix(n, n, lambda i, j: sign[i] * sign[j] * R[min(i, j), max(i, j)])


def terms(chain: Chain, q, qdot, par: ModelParams, tag: str) -> Terms:
    """The Terms of `chain` at (q, qdot) with parameters par (derive/model.py ModelParams), named TAG..."""
    n, sign = chain.n, chain.signs
    named = _Named(tag)
    phi = link_angles(chain, q)
    w, acc = [], sp.Integer(0)
    for a in range(n):
        acc = named(f"w{a + 1}", acc + sign[a] * qdot[a])
        w.append(acc)
    K, H, s, h = _inertia(chain, par, named)
    A = {}                                   # A_ab = K_ab sin(phi_a - phi_b) - H_ab cos(phi_a - phi_b), antisymmetric
    for a in range(n):
        for b in range(a + 1, n):
            A[a, b] = named(f"A{a + 1}_{b + 1}", K[a, b] * sp.sin(phi[a] - phi[b]) - H[a, b] * sp.cos(phi[a] - phi[b]))
            A[b, a] = -A[a, b]
    w2 = [named(f"wsq{b + 1}", w[b] ** 2) for b in range(n)]
    cphi = [sum((A[a, b] * w2[b] for b in range(n) if b != a), sp.Integer(0)) for a in range(n)]
    tphi = [-w[a] * sum((A[a, b] * w[b] for b in range(n) if b != a), sp.Integer(0)) for a in range(n)]
    gphi = [par.g * (s[a] * sp.sin(phi[a]) + h[a] * sp.cos(phi[a])) for a in range(n)]
    M = _mass_matrix(chain, K, H, phi, named)
    c, G, CTw = (named.suffix(nm, sign, v) for nm, v in (("csum", cphi), ("Gsum", gphi), ("tsum", tphi)))
    return Terms(M, c, G, CTw, named.defs)
