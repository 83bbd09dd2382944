"""The derived model against docs/design.md section 2 and the paper's eq. (2); its structure (issue 2);
the interaction point and torque against sympy.physics.mechanics point kinematics (issue 13)."""
import dataclasses
from pathlib import Path

import numpy as np
import sympy as sp
from sympy.physics import mechanics as me

import chain_oracle
import exogen
from derive import interaction
from derive.model import EXO2, ModelParams, lagrangian_model, paper_model
from derive.model_file import load_model
from derive.linalg import FORMS, Factor
from derive.observers import phi
from derive.controller import flatness_tau

P = ModelParams.symbols(2)
m1, m2 = P.m
l1, l2 = P.l
d1, d2 = P.d
I1, I2 = P.I
g = P.g


def zero(expr):
    return sp.simplify(sp.expand(expr)) == 0


def on_the_line(mdl):
    """mdl with every d_perp = 0: the paper's links, whose centres of mass lie on the links' lines."""
    at0 = {s: 0 for s in mdl.params.d_perp}
    return dataclasses.replace(mdl, M=mdl.M.xreplace(at0), C=mdl.C.xreplace(at0), G=mdl.G.xreplace(at0))


def test_lagrangian_equals_design_section_2():
    mdl = on_the_line(lagrangian_model())
    q1, q2 = mdl.q
    q1d, q2d = mdl.qdot
    b = m2 * l1 * d2
    M = sp.Matrix([[m1 * d1**2 + I1 + m2 * (l1**2 + d2**2 + 2 * l1 * d2 * sp.cos(q2)) + I2,
                    -(m2 * (d2**2 + l1 * d2 * sp.cos(q2)) + I2)],
                   [-(m2 * (d2**2 + l1 * d2 * sp.cos(q2)) + I2), m2 * d2**2 + I2]])
    c = sp.Matrix([-b * sp.sin(q2) * q2d * (2 * q1d - q2d), b * sp.sin(q2) * q1d**2])
    G = sp.Matrix([(m1 * g * d1 + m2 * g * l1) * sp.sin(q1) + m2 * g * d2 * sp.sin(q1 - q2),
                   -m2 * g * d2 * sp.sin(q1 - q2)])
    assert all(zero(e) for e in mdl.M - M)
    assert all(zero(e) for e in mdl.c - c)
    assert all(zero(e) for e in mdl.G - G)


def test_lagrangian_is_euler_lagrange_of_T_and_V():
    """d/dt dL/dqdot - dL/dq = M qddot + c + G, with L written out from docs/design.md section 1."""
    mdl = on_the_line(lagrangian_model())
    t = sp.Symbol("t")
    q1f, q2f = sp.Function("q1")(t), sp.Function("q2")(t)
    xc1, yc1 = d1 * sp.sin(q1f), -d1 * sp.cos(q1f)
    xc2, yc2 = l1 * sp.sin(q1f) + d2 * sp.sin(q1f - q2f), -l1 * sp.cos(q1f) - d2 * sp.cos(q1f - q2f)
    T = (m1 * (xc1.diff(t)**2 + yc1.diff(t)**2) + I1 * q1f.diff(t)**2
         + m2 * (xc2.diff(t)**2 + yc2.diff(t)**2) + I2 * (q1f - q2f).diff(t)**2) / 2
    L = T - g * (m1 * yc1 + m2 * yc2)
    qdd = sp.Matrix(sp.symbols("a1 a2"))
    lhs = mdl.M * qdd + mdl.c + mdl.G
    sub = {q1f.diff(t, 2): qdd[0], q2f.diff(t, 2): qdd[1], q1f.diff(t): mdl.qdot[0], q2f.diff(t): mdl.qdot[1]}
    for i, qf in enumerate((q1f, q2f)):
        el = (L.diff(qf.diff(t)).diff(t) - L.diff(qf)).subs(sub).subs({q1f: mdl.q[0], q2f: mdl.q[1]})
        assert zero(el - lhs[i])


def test_paper_is_the_lagrangian_with_erratum_1s_signs_and_its_printed_c():
    """The paper variant against tests/chain_oracle.py (the chain's kinematics in numpy, not derive/): M and G
    are the Lagrangian ones with M12, M21 and G2 of the opposite sign (docs/design.md section 8, erratum 1),
    c is the Lagrangian one, at 200 random states and parameter sets (to 1e-13 of the size of their terms);
    and c is eq. (2)'s as printed."""
    mdl = paper_model()
    q1, q2 = mdl.q
    q1d, q2d = mdl.qdot
    args = [*mdl.q, *mdl.qdot, *P.m, *P.l, *P.d, *P.I, g]
    M, c, G = (sp.lambdify(args, e, modules="numpy") for e in (mdl.M, mdl.c, mdl.G))
    flip = np.array([1.0, -1.0])
    rng = np.random.default_rng(63)
    for _ in range(200):
        q, qd = rng.uniform(-np.pi, np.pi, 2), rng.uniform(-5, 5, 2)
        m, ln, I = rng.uniform(0.5, 5, 2), rng.uniform(0.2, 1, 2), rng.uniform(0.01, 0.2, 2)
        d, gv = rng.uniform(-0.5, 1.5, 2) * ln, rng.uniform(9, 10)
        chain = {"signs": [1, -1], "rest": [0.0, 0.0], "m": m, "l": ln, "d": d, "I": I, "g": gv}
        want_M, want_c, want_G = chain_oracle.terms(chain, q, qd)
        at = [*q, *qd, *m, *ln, *d, *I, gv]
        lever = ln + np.abs(d)                     # the size of the terms that c and G sum (and cancel)
        c_size, G_size = m @ lever**2 * np.max(qd**2), gv * m @ lever
        assert np.abs(np.array(M(*at), float) - np.outer(flip, flip) * want_M).max() <= 1e-13 * want_M.max()
        assert np.abs(np.array(G(*at), float).ravel() - flip * want_G).max() <= 1e-13 * G_size
        assert np.abs(np.array(c(*at), float).ravel() - want_c).max() <= 1e-13 * c_size
    assert zero(mdl.c[0] + m2 * l1 * d2 * sp.sin(q2) * q2d * (2 * q1d - q2d))
    assert zero(mdl.c[1] - m2 * l1 * d2 * sp.sin(q2) * q1d**2)


def test_M_symmetric_positive_definite_for_positive_parameters():
    for mdl in (on_the_line(lagrangian_model()), paper_model()):
        M = mdl.M
        assert zero(M[0, 1] - M[1, 0])
        q2 = mdl.q[1]
        A, B, b = I1 + m1 * d1**2 + m2 * l1**2, I2 + m2 * d2**2, m2 * l1 * d2
        # det M = A B - b^2 cos^2 q2 >= A B - b^2, a sum of positive terms
        assert zero(M.det() - (A * B - b**2 * sp.cos(q2) ** 2))
        assert sp.expand(A * B - b**2).is_positive
        assert M[1, 1].is_positive


def test_Mdot_minus_2C_skew_for_lagrangian_not_for_paper():
    for mdl, skew in ((lagrangian_model(), True), (paper_model(), False)):
        Mdot = sp.Matrix(2, 2, lambda i, j: sum(mdl.M[i, j].diff(qk) * qdk for qk, qdk in zip(mdl.q, mdl.qdot)))
        N = Mdot - 2 * mdl.C
        S = (N + N.T).applyfunc(lambda e: sp.simplify(e))
        assert (S == sp.zeros(2, 2)) is skew, S


def test_C_qdot_is_the_coriolis_vector():
    mdl = lagrangian_model()
    assert all(zero(e) for e in mdl.C * mdl.qdot - mdl.c)


def contact_point(chain, par):
    """The interaction point of `chain` by sympy.physics.mechanics point kinematics (one frame per link,
    not derive/): its position (x, y) with the hip at (0, sum l), and its velocity in N, both in the
    plain symbols q_i, q_idot."""
    n = chain.n
    q = me.dynamicsymbols(f"q1:{n + 1}")
    N, hip = me.ReferenceFrame("N"), me.Point("O")
    hip.set_vel(N, 0)
    joint, frame = hip, N
    for i in range(chain.contact[0] + 1):
        frame = frame.orientnew(f"A{i}", "Axis", (chain.signs[i] * q[i] + chain.rest[i], frame.z))
        com = joint.locatenew(f"C{i}", par.d[i] * -frame.y + par.d_perp[i] * frame.x)     # across: frame.x
        end = joint.locatenew(f"E{i}", par.l[i] * -frame.y)
        for pt in (com, end):
            pt.v2pt_theory(joint, N, frame)
        joint = end
    point = com if chain.contact[1] == "com" else end
    sub = {**{qi.diff(me.dynamicsymbols._t): sp.Symbol(f"q{i + 1}dot", real=True) for i, qi in enumerate(q)},
           **{qi: sp.Symbol(f"q{i + 1}", real=True) for i, qi in enumerate(q)}}
    pos = point.pos_from(hip).to_matrix(N)[:2, 0] + sp.Matrix([0, sum(par.l)])
    vel = point.vel(N).to_matrix(N)[:2, 0]
    return pos.xreplace(sub), vel.xreplace(sub)


CHAINS = {"exo2": EXO2, "exo3": load_model(Path(__file__).resolve().parents[1] / "models" / "exo3.toml").chain}


def test_foot_and_J_equal_mechanics_point_kinematics():
    """The derived foot equals the mechanics point; J dq equals the point's velocity for qdot = dq."""
    for name, chain in CHAINS.items():
        par = ModelParams.symbols(chain.n)
        mdl = lagrangian_model(chain, par)
        pos, vel = contact_point(chain, par)
        assert all(zero(e) for e in mdl.foot - pos), name
        assert all(zero(e) for e in interaction.jacobian(mdl) * mdl.qdot - vel), name


def independent_foot(m, q):
    """The interaction point of exogen.model(name) written out here from its model file's chain (numpy)."""
    chain, l, d = CHAINS[m.name], m.meta["defaults"]["l"], m.meta["defaults"]["d"]
    phi = np.cumsum([s * qi + float(r) for s, qi, r in zip(chain.signs, q, chain.rest)])
    joint = np.array([0.0, sum(l)])
    for i in range(chain.contact[0] + 1):
        axis = np.array([np.sin(phi[i]), -np.cos(phi[i])])
        point, joint = joint + d[i] * axis, joint + l[i] * axis
    return point if chain.contact[1] == "com" else joint


def test_compiled_J_is_a_finite_difference_of_an_independent_foot():
    """exogen.model(...).J against a central difference of the foot written here, and foot against it."""
    rng = np.random.default_rng(98)
    for name in CHAINS:
        m = exogen.model(name)
        for _ in range(200):
            q = rng.uniform(-np.pi, np.pi, m.n)
            assert np.abs(m.foot(q) - independent_foot(m, q)).max() <= 1e-14
            eps = 1e-6
            fd = np.column_stack([(independent_foot(m, q + eps * e) - independent_foot(m, q - eps * e)) / (2 * eps)
                                  for e in np.eye(m.n)])
            assert np.abs(m.J(q) - fd).max() <= 1e-8, (name, m.J(q), fd)


def test_J_equals_erratum_4():
    mdl = lagrangian_model()
    q1, q2 = mdl.q
    J = interaction.jacobian(mdl)
    c1, s1, c12, s12 = sp.cos(q1), sp.sin(q1), sp.cos(q1 - q2), sp.sin(q1 - q2)
    expected = sp.Matrix([[l1 * c1 + l2 * c12, -l2 * c12], [l1 * s1 + l2 * s12, -l2 * s12]])
    assert all(zero(e) for e in J - expected)
    # erratum 3: the foot is on the ground with the leg straight
    assert zero(mdl.foot[1].subs({q1: 0, q2: 0}))


def test_tau_d_is_J_transpose_F_with_taylor_delay():
    mdl = lagrangian_model()
    ip = interaction.InteractionParams.symbols(2)
    F = interaction.force_taylor(ip, mdl.q, mdl.qdot)
    q1, q2 = mdl.q
    q1d, q2d = mdl.qdot
    k, r = ip.k, ip.r
    Fx = k[0, 0] * q1 - k[0, 0] * r[0, 0] * q1d + k[1, 0] * q2 - k[1, 0] * r[1, 0] * q2d   # eq. 7
    Fy = k[0, 1] * q1 - k[0, 1] * r[0, 1] * q1d + k[1, 1] * q2 - k[1, 1] * r[1, 1] * q2d   # eq. 8
    assert zero(F[0] - Fx) and zero(F[1] - Fy)


def test_tau_d_does_the_virtual_work_of_the_foot_force():
    """Principle of virtual work: tau_d . dq = on (F . d(foot) + tau_load . dq) for every dq, with d(foot)
    the mechanics point's displacement (its velocity at qdot = dq), for exo2 and exo3."""
    for name, chain in CHAINS.items():
        n = chain.n
        par = ModelParams.symbols(n)
        mdl = lagrangian_model(chain, par)
        ip = interaction.InteractionParams.symbols(n)
        on = sp.Symbol("on")
        F = sp.Matrix(sp.symbols("Fx Fy", real=True))
        tau = interaction.tau_d(interaction.jacobian(mdl), F, ip, on)
        _, vel = contact_point(chain, par)
        work = on * ((F.T * vel)[0] + (ip.tau_load.T * mdl.qdot)[0])
        assert zero((tau.T * mdl.qdot)[0] - work), name
        assert tau.xreplace({on: 0}) == sp.zeros(n, 1)


def test_phi_of_the_flatness_torque_is_v():
    """eq. (20): with u = M v + c + G (M's entries opaque), Phi = Minv (u - c - G) = v exactly, with no solve,
    for both variants and both solve forms; for a general u, Phi is Minv (u - c - G) (M.inv() by SymPy; on the
    links' lines, which keeps SymPy's simplification in seconds: the identity does not depend on M's entries)."""
    for mdl in (on_the_line(lagrangian_model()), paper_model()):
        for form in FORMS:
            defs = []
            F = Factor(mdl.M, defs, "M", form)
            v = sp.Matrix(sp.symbols("v1 v2"))
            assert phi(F, mdl.c, mdl.G, flatness_tau(F.Ms, mdl.c, mdl.G, v)) == v and not F.factored
            w = sp.Matrix(sp.symbols("u1 u2"))
            Phi = phi(F, mdl.c, mdl.G, w)
            for sym, value in reversed(defs):           # each definition reads earlier ones only
                Phi = Phi.xreplace({sym: value})
            diff = Phi - mdl.M.inv() * (w - mdl.c - mdl.G)
            assert all(zero(e) for e in diff), form
