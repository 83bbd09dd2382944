"""The Lagrangian of any planar serial chain: the hip-knee-ankle chain of models/exo3.toml (issue 8)."""
from pathlib import Path

import numpy as np
import sympy as sp
from sympy.physics import mechanics as me

from derive.model import Chain, ModelParams, lagrangian_model
from derive.model_file import load_model
import exogen

from conftest import random_params

ROOT = Path(__file__).resolve().parents[1]
EXO3 = load_model(ROOT / "models" / "exo3.toml")
CHAIN3 = EXO3.chain                     # hip +1, knee -1, ankle +1 with the foot at right angles


def independent(chain, par):
    """M and the forcing from sympy.physics.mechanics.LagrangesMethod, built with frames and rigid bodies."""
    n = chain.n
    q = me.dynamicsymbols(f"q1:{n + 1}")
    qd = [qi.diff(me.dynamicsymbols._t) for qi in q]
    N = me.ReferenceFrame("N")
    hip = me.Point("O")
    hip.set_vel(N, 0)
    joint, angle, bodies = hip, 0, []
    for i in range(n):
        angle = angle + chain.signs[i] * q[i] + chain.rest[i]
        A = N.orientnew(f"A{i}", "Axis", (angle, N.z))
        down = -A.y                       # the link hangs along -y when its absolute angle is 0
        com = joint.locatenew(f"C{i}", par.d[i] * down + par.d_perp[i] * A.x)    # across: A.x, x at angle 0
        com.v2pt_theory(joint, N, A)
        body = me.RigidBody(f"B{i}", com, A, par.m[i], (me.inertia(A, 0, 0, par.I[i]), com))
        body.potential_energy = par.m[i] * par.g * com.pos_from(hip).dot(N.y)
        bodies.append(body)
        nxt = joint.locatenew(f"J{i}", par.l[i] * down)
        nxt.v2pt_theory(joint, N, A)
        joint = nxt
    L = me.Lagrangian(N, *bodies)
    lm = me.LagrangesMethod(L, q)
    lm.form_lagranges_equations()
    sub = {**{qd[i]: sp.Symbol(f"q{i + 1}dot", real=True) for i in range(n)},
           **{q[i]: sp.Symbol(f"q{i + 1}", real=True) for i in range(n)}}
    return lm.mass_matrix.xreplace(sub), lm.forcing.xreplace(sub)


def off_the_line(rng, p):
    """Record p with the plant's centres of mass anywhere in the plane: behind the joint or beyond the next one,
    on either side of the line (docs/design.md section 1)."""
    pl = p["plant"]
    pl["d"] = rng.uniform(-0.5, 1.5, pl["l"].shape) * pl["l"]
    pl["d_perp"] = rng.uniform(-0.3, 0.3, pl["l"].shape) * pl["l"]
    return p


def test_three_link_chain_agrees_with_lagranges_method_at_random_states():
    par = ModelParams.symbols(3)
    mdl = lagrangian_model(CHAIN3, par)
    M_ref, forcing = independent(CHAIN3, par)
    syms = [*mdl.q, *mdl.qdot, *par.all()]
    ours = sp.lambdify(syms, [mdl.M, -(mdl.c + mdl.G)], "numpy")
    theirs = sp.lambdify(syms, [M_ref, forcing], "numpy")
    rng = np.random.default_rng(3)
    for _ in range(1000):
        x = [*rng.uniform(-np.pi, np.pi, 3), *rng.uniform(-3, 3, 3), *rng.uniform(0.5, 5, 3),
             *rng.uniform(0.2, 1, 3), *rng.uniform(-0.3, 0.6, 3), *rng.uniform(-0.2, 0.2, 3),
             *rng.uniform(0.01, 0.2, 3), 9.81]
        (Ma, fa), (Mb, fb) = ours(*x), theirs(*x)
        assert np.allclose(Ma, Mb, rtol=1e-12, atol=1e-12 * np.abs(Mb).max())
        assert np.allclose(np.ravel(fa), np.ravel(fb), rtol=1e-12, atol=1e-12 * np.abs(fb).max())


def test_three_link_M_spd_and_Mdot_minus_2C_skew_at_random_states():
    par = ModelParams.symbols(3)
    mdl = lagrangian_model(CHAIN3, par)
    Mdot = sp.Matrix(3, 3, lambda i, j: sum(mdl.M[i, j].diff(qk) * qdk for qk, qdk in zip(mdl.q, mdl.qdot)))
    syms = [*mdl.q, *mdl.qdot, *par.all()]
    f = sp.lambdify(syms, [mdl.M, Mdot - 2 * mdl.C], "numpy")
    rng = np.random.default_rng(4)
    for _ in range(1000):
        x = [*rng.uniform(-np.pi, np.pi, 3), *rng.uniform(-3, 3, 3), *rng.uniform(0.5, 5, 3),
             *rng.uniform(0.2, 1, 3), *rng.uniform(-0.3, 0.6, 3), *rng.uniform(-0.2, 0.2, 3),
             *rng.uniform(0.01, 0.2, 3), 9.81]
        M, S = (np.array(a, dtype=float) for a in f(*x))
        assert np.all(np.linalg.eigvalsh(M) > 0)
        assert np.abs(S + S.T).max() <= 1e-12 * max(1.0, np.abs(S).max())


def test_five_link_chain_derives_with_relative_angles_only():
    """The planar identity gives M in relative angles directly (trigsimp took minutes at n = 5)."""
    mdl = lagrangian_model(Chain(signs=(1, -1, 1, -1, 1)), ModelParams.symbols(5))
    assert mdl.M.shape == (5, 5) and mdl.M.is_symmetric()
    assert mdl.q[0] not in mdl.M.free_symbols                # M never depends on the hip angle
    par = mdl.params
    assert sp.expand(mdl.M[4, 4] - (par.m[4] * (par.d[4] ** 2 + par.d_perp[4] ** 2) + par.I[4])) == 0


def test_model_file_chain_is_hip_knee_ankle_with_the_foot_forward():
    assert CHAIN3.signs == (1, -1, 1) and CHAIN3.rest == (0, 0, sp.pi / 2) and CHAIN3.contact == (2, "com")
    mdl = lagrangian_model(CHAIN3, ModelParams.symbols(3))
    q0 = {s: 0 for s in mdl.q}
    x_foot = mdl.foot[0].xreplace(q0)                           # the foot plate ahead of the ankle at q = 0
    assert sp.simplify(x_foot - mdl.params.d[2]) == 0


def test_compiled_exo3_acceleration_equals_lagranges_method_solved_by_numpy(rng):
    """The whole pipeline, independently: model file -> Lagrangian -> LDL^T in C, against
    LagrangesMethod's M and forcing solved by numpy.linalg.solve, at 1,000 random states and parameter sets."""
    par = ModelParams.symbols(3, "plant_")
    M_ref, forcing = independent(CHAIN3, par)
    q, qd = [sp.Symbol(f"q{i + 1}", real=True) for i in range(3)], [sp.Symbol(f"q{i + 1}dot", real=True) for i in range(3)]
    f = sp.lambdify([*q, *qd, *par.all()], [M_ref, forcing], "numpy")
    m = exogen.model("exo3")
    worst = 0.0
    for _ in range(1000):
        p = off_the_line(rng, random_params(rng, m.dtype))
        x = np.column_stack([rng.uniform(-np.pi, np.pi, 3), rng.uniform(-3, 3, 3)]).ravel()
        out, _ = m.closed_loop("passive", 0.0, x, p)
        pl = p["plant"]
        M, F = f(*x[0::2], *x[1::2], *pl["m"], *pl["l"], *pl["d"], *pl["d_perp"], *pl["I"],
                 float(pl["g"]))
        qddot = np.linalg.solve(np.array(M, dtype=float), np.array(F, dtype=float).ravel())
        assert np.array_equal(out[0::2], x[1::2])
        worst = max(worst, np.abs(out[1::2] - qddot).max() / max(1.0, np.abs(qddot).max()))
    assert worst <= 1e-10, worst


def lagranges_terms(chain):
    """M, c, G of `chain` from LagrangesMethod (independent), lambdified in (q, qdot, m, l, d, I, g)."""
    n = chain.n
    par = ModelParams.symbols(n, "plant_")
    M_ref, forcing = independent(chain, par)
    q = [sp.Symbol(f"q{i + 1}", real=True) for i in range(n)]
    qd = [sp.Symbol(f"q{i + 1}dot", real=True) for i in range(n)]
    G = -forcing.xreplace({w: 0 for w in qd})                 # forcing = -(c + G): no tau, no friction
    c = -forcing - G
    return sp.lambdify([*q, *qd, *par.all()], [M_ref, c, G], "numpy")


def test_compiled_exo3_M_c_G_qddot_equal_lagranges_method(rng):
    """exogen.model("exo3").M, c, G and qddot against sympy.physics.mechanics, 1,000 random states and
    parameter sets, to 1e-12 of each term's scale."""
    f = lagranges_terms(CHAIN3)
    m = exogen.model("exo3")
    for _ in range(1000):
        p = off_the_line(rng, random_params(rng, m.dtype))
        q, w, tau = rng.uniform(-np.pi, np.pi, 3), rng.uniform(-3, 3, 3), rng.uniform(-5, 5, 3)
        pl = p["plant"]
        M, c, G = (np.array(a, dtype=float).reshape(-1) for a in f(*q, *w, *pl["m"], *pl["l"], *pl["d"],
                                                                     *pl["d_perp"], *pl["I"], float(pl["g"])))
        M = M.reshape(3, 3)
        for got, want in ((m.M(q, params=p), M), (m.c(q, w, params=p), c), (m.G(q, params=p), G),
                          (m.qddot(q, w, tau, params=p), np.linalg.solve(M, tau - c - G))):
            assert np.abs(got - want).max() <= 1e-12 * max(np.abs(want).max(), 1e-300), (got, want)
