"""The derived model against DESIGN.md section 2 and the paper's eq. (2); its structure (issue 2)."""
import sympy as sp

from derive import interaction
from derive.model import ModelParams, lagrangian_model, paper_model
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


def test_lagrangian_equals_design_section_2():
    mdl = lagrangian_model()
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
    """d/dt dL/dqdot - dL/dq = M qddot + c + G, with L written out from DESIGN.md section 1."""
    mdl = lagrangian_model()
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


def test_paper_equals_eq_2_as_printed():
    mdl = paper_model()
    q1, q2 = mdl.q
    q1d, q2d = mdl.qdot
    M12 = m2 * (d2**2 + l1 * d2 * sp.cos(q2)) + I2
    assert zero(mdl.M[0, 1] - M12) and zero(mdl.M[1, 0] - M12)
    assert zero(mdl.M[0, 0] - (m1 * d1**2 + I1 + m2 * (l1**2 + d2**2 + 2 * l1 * d2 * sp.cos(q2)) + I2))
    assert zero(mdl.M[1, 1] - (m2 * d2**2 + I2))
    assert zero(mdl.c[0] + m2 * l1 * d2 * sp.sin(q2) * q2d * (2 * q1d - q2d))
    assert zero(mdl.c[1] - m2 * l1 * d2 * sp.sin(q2) * q1d**2)
    assert zero(mdl.G[0] - ((m1 * g * d1 + m2 * g * l1) * sp.sin(q1) + m2 * g * d2 * sp.sin(q1 - q2)))
    assert zero(mdl.G[1] - m2 * g * d2 * sp.sin(q1 - q2))


def test_M_symmetric_positive_definite_for_positive_parameters():
    for mdl in (lagrangian_model(), paper_model()):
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


def test_J_is_the_derivative_of_the_foot_and_equals_erratum_4():
    mdl = lagrangian_model()
    q1, q2 = mdl.q
    J = interaction.jacobian(mdl)
    assert all(zero(e) for e in J - mdl.foot.jacobian(mdl.q))
    c1, s1, c12, s12 = sp.cos(q1), sp.sin(q1), sp.cos(q1 - q2), sp.sin(q1 - q2)
    expected = sp.Matrix([[l1 * c1 + l2 * c12, -l2 * c12], [l1 * s1 + l2 * s12, -l2 * s12]])
    assert all(zero(e) for e in J - expected)
    # erratum 3: the foot is on the ground with the leg straight
    assert zero(mdl.foot[1].subs({q1: 0, q2: 0}))


def test_tau_d_is_J_transpose_F_with_taylor_delay():
    mdl = lagrangian_model()
    ip = interaction.InteractionParams.symbols(2)
    J = interaction.jacobian(mdl)
    on = sp.Symbol("on")
    F = interaction.force_taylor(ip, mdl.q, mdl.qdot)
    q1, q2 = mdl.q
    q1d, q2d = mdl.qdot
    k, r = ip.k, ip.r
    Fx = k[0, 0] * q1 - k[0, 0] * r[0, 0] * q1d + k[1, 0] * q2 - k[1, 0] * r[1, 0] * q2d   # eq. 7
    Fy = k[0, 1] * q1 - k[0, 1] * r[0, 1] * q1d + k[1, 1] * q2 - k[1, 1] * r[1, 1] * q2d   # eq. 8
    assert zero(F[0] - Fx) and zero(F[1] - Fy)
    tau = interaction.tau_d(J, F, ip, on)
    assert all(zero(e) for e in tau - on * (J.T * sp.Matrix([Fx, Fy]) + ip.tau_load))


def test_phi_of_the_flatness_torque_is_v():
    """eq. (20): with u = M v + c + G, Phi = Minv (u - c - G) = v exactly, for both variants."""
    for mdl in (lagrangian_model(), paper_model()):
        v = sp.Matrix(sp.symbols("v1 v2"))
        u = flatness_tau(mdl.M, mdl.c, mdl.G, v)
        assert phi(mdl.M, mdl.c, mdl.G, u) == v
        # and for a general u it is Minv (u - c - G)
        w = sp.Matrix(sp.symbols("u1 u2"))
        diff = phi(mdl.M, mdl.c, mdl.G, w) - mdl.M.inv() * (w - mdl.c - mdl.G)
        assert all(zero(e) for e in diff)
