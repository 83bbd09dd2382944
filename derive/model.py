"""Euler-Lagrange model of a planar serial chain (docs/design.md sections 1-2, eq. 1-4).

The chain is described by its links (mass, length, centre of mass along and
across the link, inertia) and by the sign with which each joint angle adds to the previous
link's absolute angle. Nothing here assumes two links, except `paper_model`,
which is eq. (2) exactly as printed.
"""
import functools
from dataclasses import dataclass

import sympy as sp


@dataclass(frozen=True)
class Chain:
    """A planar serial chain hanging from the hip.

    signs: per joint, how its angle adds to the previous link's absolute
    angle; rest: per joint, the link's absolute angle at q = 0 relative to the
    previous link's (a foot at right angles to the shank: pi/2), default 0;
    contact: (link index, "end" or "com"), where the wearer's force acts.
    """

    signs: tuple
    rest: tuple = ()
    contact: tuple = None

    def __post_init__(self):
        if not self.rest:
            object.__setattr__(self, "rest", (sp.Integer(0),) * len(self.signs))
        if self.contact is None:
            object.__setattr__(self, "contact", (len(self.signs) - 1, "end"))

    @property
    def n(self):
        return len(self.signs)


#: The paper's exoskeleton: hip (+1) and knee (-1), phi2 = q1 - q2, force at the foot (docs/design.md section 1).
EXO2 = Chain(signs=(1, -1))


@dataclass(frozen=True)
class ModelParams:
    """Symbols of one set of model parameters (the plant's, or the controller's model).

    d, d_perp: the centre of mass along the link from its joint and across it, positive on the side the
    link turns to as its angle grows (docs/design.md section 1); both of any sign.
    """

    m: tuple
    l: tuple
    d: tuple
    d_perp: tuple
    I: tuple
    g: sp.Symbol

    @classmethod
    def symbols(cls, n, prefix=""):
        def vec(name, **kind):
            return tuple(sp.Symbol(f"{prefix}{name}{i + 1}", **kind) for i in range(n))

        return cls(vec("m", positive=True), vec("l", positive=True), vec("d", real=True), vec("d_perp", real=True),
                   vec("I", positive=True), sp.Symbol(f"{prefix}g", positive=True))

    def all(self):
        return [*self.m, *self.l, *self.d, *self.d_perp, *self.I, self.g]


@dataclass
class Model:
    """M(q) qddot + c(q, qdot) + G(q) = tau + tau_d  (eq. 1), with its kinematics."""

    name: str
    q: sp.Matrix
    qdot: sp.Matrix
    params: ModelParams
    M: sp.Matrix
    C: sp.Matrix          # Coriolis matrix, c = C qdot
    G: sp.Matrix
    phi: tuple            # absolute link angles
    foot: sp.Matrix       # interaction point (x, y), hip at (0, sum l)

    @property
    def n(self):
        return self.q.shape[0]

    @functools.cached_property
    def c(self):
        return (self.C * self.qdot).applyfunc(sp.expand)


def state_symbols(n):
    q = sp.Matrix([sp.Symbol(f"q{i + 1}", real=True) for i in range(n)])
    qdot = sp.Matrix([sp.Symbol(f"q{i + 1}dot", real=True) for i in range(n)])
    return q, qdot


def link_angles(chain, q):
    """phi_i = sum_{j <= i} (sign_j q_j + rest_j)  (docs/design.md section 1)."""
    phi, acc = [], sp.Integer(0)
    for sign, rest, qi in zip(chain.signs, chain.rest, q):
        acc = acc + sign * qi + rest
        phi.append(acc)
    return tuple(phi)


def kinematics(chain, q, par):
    """Centre-of-mass positions of the links and the interaction point (chain.contact): link i's centre is
    its joint + d_i e(phi_i) + d_perp_i e'(phi_i), e = (sin, -cos) along the link, e' = (cos, sin) across."""
    phi = link_angles(chain, q)
    height = sum(par.l)
    joint = sp.Matrix([0, height])
    centres = []
    for i, ph in enumerate(phi):
        axis, across = sp.Matrix([sp.sin(ph), -sp.cos(ph)]), sp.Matrix([sp.cos(ph), sp.sin(ph)])
        centres.append(joint + par.d[i] * axis + par.d_perp[i] * across)
        joint = joint + par.l[i] * axis
        if i == chain.contact[0]:
            contact = joint if chain.contact[1] == "end" else centres[-1]
    return phi, centres, contact


def christoffel_C(M, q, qdot):
    """C_ij = sum_k Gamma_ijk qdot_k with Gamma_ijk = (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i)/2."""
    n = M.shape[0]
    C = sp.zeros(n, n)
    for i in range(n):
        for j in range(n):
            C[i, j] = sp.expand(sum(
                sp.Rational(1, 2) * (M[i, j].diff(q[k]) + M[i, k].diff(q[j]) - M[j, k].diff(q[i])) * qdot[k]
                for k in range(n)))
    return C


def lagrangian_model(chain=EXO2, par=None):
    """Derive M, C, G from T and V (docs/design.md section 2): M = d^2 T / dqdot^2, G = dV/dq.

    For a planar chain the centre-of-mass velocity of link k is sum_a phidot_a (alpha_a e'(phi_a) + beta_a
    e(phi_a)), alpha_a = l_a, beta_a = 0 for a < k, alpha_k = d_k, beta_k = -d_perp_k (e along a link, e' =
    de/dphi across it), and its square is written with e'_a.e'_b = e_a.e_b = cos(phi_a - phi_b), e_a.e'_b =
    sin(phi_a - phi_b), so that M comes out in relative angles without trigonometric simplification, which
    for n >= 4 links takes minutes.
    """
    n = chain.n
    par = par or ModelParams.symbols(n)
    q, qdot = state_symbols(n)
    phi, centres, foot = kinematics(chain, q, par)
    phidot = [sum(ph.diff(qj) * qdj for qj, qdj in zip(q, qdot)) for ph in phi]
    T = sp.Integer(0)
    V = sp.Integer(0)
    for k in range(n):
        alpha = [par.l[a] for a in range(k)] + [par.d[k]]     # lever of link a in the centre of link k
        beta = [sp.Integer(0)] * k + [-par.d_perp[k]]
        vsq = sum(((alpha[a] * alpha[b] + beta[a] * beta[b]) * sp.cos(phi[a] - phi[b])
                   + (beta[a] * alpha[b] - alpha[a] * beta[b]) * sp.sin(phi[a] - phi[b])) * phidot[a] * phidot[b]
                  for a in range(k + 1) for b in range(k + 1))
        T += sp.Rational(1, 2) * par.m[k] * vsq + sp.Rational(1, 2) * par.I[k] * phidot[k] ** 2
        V += par.m[k] * par.g * centres[k][1]
    M = sp.hessian(T, qdot).applyfunc(sp.expand)
    G = sp.Matrix([sp.expand(V.diff(qi)) for qi in q])
    return Model("lagrangian", q, qdot, par, M, christoffel_C(M, q, qdot), G, phi, foot)


def paper_model(par=None):
    """Eq. (2)-(3) as printed (M12 and G2 with the paper's sign); not energy-consistent; no d_perp.

    The paper prints the Coriolis vector only; its C matrix here is the
    Christoffel factorisation of that vector (the printed C1, C2 equal the
    Lagrangian ones), so that Mdot - 2C can be checked.
    """
    par = par or ModelParams.symbols(2)
    base = lagrangian_model(EXO2, par)
    m1, m2 = par.m
    l1, _ = par.l
    d1, d2 = par.d
    I1, I2 = par.I
    g = par.g
    q1, q2 = base.q
    M11 = m1 * d1**2 + I1 + m2 * (l1**2 + d2**2 + 2 * l1 * d2 * sp.cos(q2)) + I2
    M12 = m2 * (d2**2 + l1 * d2 * sp.cos(q2)) + I2
    M22 = m2 * d2**2 + I2
    M = sp.Matrix([[M11, M12], [M12, M22]]).applyfunc(sp.expand)
    G = sp.Matrix([(m1 * g * d1 + m2 * g * l1) * sp.sin(q1) + m2 * g * d2 * sp.sin(q1 - q2),
                   m2 * g * d2 * sp.sin(q1 - q2)]).applyfunc(sp.expand)
    on_line = {s: 0 for s in par.d_perp}                 # the paper's links: centres of mass on their lines
    return Model("paper", base.q, base.qdot, par, M, base.C.xreplace(on_line), G, base.phi,
                 base.foot.xreplace(on_line))


@functools.lru_cache(maxsize=None)
def model(variant, chain=EXO2):
    """The model of one variant: 'lagrangian' (derived) or 'paper' (as printed, the paper's chain only)."""
    if variant == "lagrangian":
        return lagrangian_model(chain)
    if variant == "paper":
        if chain != EXO2:
            raise ValueError("model variant 'paper' is eq. (2) as printed: the paper's hip-knee chain only")
        return paper_model()
    raise ValueError(f"model variant {variant!r}: allowed 'lagrangian', 'paper'")


VARIANTS = ("lagrangian", "paper")

