"""Linearisation and symbolic access (docs/linearize.md): the plant's emitted Jacobians A, B against central
differences of Model.qddot and of the extended driven loop, the closed loop's A, the hanging leg's poles,
python-control, and exogen.symbolic against the compiled kernels."""
import sys

import numpy as np
import pytest

import exogen
from exogen.scenario import desired
from exogen.models.record import extended

PLANTS = [("exo2", "lagrangian"), ("exo2", "paper"), ("exo3", "lagrangian")]
#: the hanging leg at rest (docs/design.md section 1): every link along the downward vertical
HANGING = {"exo2": [0.0, 0.0], "exo3": [0.0, 0.0, -np.pi / 2]}


def random_state(rng, n):
    return rng.uniform(-1.2, 1.2, n), rng.uniform(-2, 2, n), rng.uniform(-3, 3, n)


def central(f, x, h=1e-6):
    """Columns df/dx_j by central differences, the step relative to |x_j|."""
    cols = []
    for j in range(len(x)):
        e = np.zeros(len(x))
        e[j] = h * max(1.0, abs(x[j]))
        cols.append((f(x + e) - f(x - e)) / (2 * e[j]))
    return np.array(cols).T


def close(a, b, rel=1e-7):
    """|a - b| within rel of the entries' scale."""
    assert a.shape == b.shape
    scale = max(1.0, np.max(np.abs(b)))
    assert np.max(np.abs(a - b)) <= rel * scale, np.max(np.abs(a - b)) / scale


@pytest.mark.parametrize("name,variant", PLANTS)
def test_plant_jacobians_match_central_differences_of_qddot(name, variant):
    m = exogen.model(name)
    n, rng = m.n, np.random.default_rng(15)
    for _ in range(5):
        q, qdot, tau = random_state(rng, n)
        A, B = m.linearize(q, qdot, tau, variant=variant)
        assert A.shape == (2 * n, 2 * n) and B.shape == (2 * n, n)

        def xdot(v):
            x, u = v[:2 * n], v[2 * n:]
            out = np.empty(2 * n)
            out[0::2], out[1::2] = x[1::2], m.qddot(x[0::2], x[1::2], u, variant=variant)
            return out

        x = np.empty(2 * n)
        x[0::2], x[1::2] = q, qdot
        D = central(xdot, np.concatenate([x, tau]))
        close(A, D[:, :2 * n])
        close(B, D[:, 2 * n:])


@pytest.mark.parametrize("name,variant", PLANTS)
def test_plant_jacobians_carry_the_friction_of_the_extended_plant(name, variant):
    """With friction in the record, A is that of the plant the extended loops integrate (section 10.4): the
    driven_x loop with the torque held, no disturbance, no limit."""
    m = exogen.model(name)
    n, rng = m.n, np.random.default_rng(16)
    p = m.params()
    p["friction_b"], p["friction_fc"], p["friction_eps"] = rng.uniform(0.1, 1, n), rng.uniform(0.1, 1, n), 0.5
    q, qdot, tau = random_state(rng, n)
    A, B = m.linearize(q, qdot, tau, variant=variant, params=p)
    x = np.empty(2 * n)
    x[0::2], x[1::2] = q, qdot
    D = central(lambda s: m.closed_loop("driven", 0.0, s, p, variant=variant, extended=True)[0],
                np.concatenate([x, tau]))
    close(A, D[:2 * n, :2 * n])
    close(B, D[:2 * n, 2 * n:])
    A0, _ = m.linearize(q, qdot, tau, variant=variant)
    assert np.max(np.abs(A - A0)) > 1e-3          # the friction is in A


def scenarios():
    """Every closed loop a scenario can run: each bundled scenario, its momentum-DO form, a sampled-data
    one (the driven plant), and each with plant friction and an actuator limit (the extended loops)."""
    out = []
    for name in exogen.available():
        base = exogen.load_scenario(name)
        variants = [[]]
        if base.has_do:
            variants.append(["controller.do=momentum"])
        if base.model_file == "exo2":
            variants.append(["model=paper"])
        for extra in variants:
            out.append((name, extra))
            out.append((name, extra + ["plant.friction_b=0.3", "plant.friction_fc=0.2", "actuator.tau_max=40"]))
    out.append(("hgo-do-fb", ["controller.rate_hz=1000"]))
    out.append(("hgo-do-fb", ["controller.rate_hz=1000", "plant.friction_b=0.3", f"actuator.tau_max={CLIP}"]))
    out += [(name, [f"actuator.tau_max={CLIP}"]) for name in exogen.available()]
    return out


#: an actuator limit that clips some joints at the test's states
CLIP = 3.0


@pytest.mark.parametrize("name,overrides", scenarios())
def test_closed_loop_linearization(name, overrides):
    """exogen.linearize against central differences (another step) of the compiled closed loop, before and
    after the disturbance's onset, at a state off the initial one."""
    sc = exogen.load_scenario(name, overrides)
    m = exogen.model(sc.model_file)
    p = sc.params()
    rng = np.random.default_rng(17)
    size = len(m.states(sc.loop_mode))
    for t in (0.5 * sc.t_on, sc.t_on + 1.0):
        state = rng.uniform(-0.5, 0.5, size)
        A = exogen.linearize(sc, t, state)
        assert A.shape == (size, size)
        f = lambda s: m.closed_loop(sc.loop_mode, t, s, p, dist_on=t >= sc.t_on, variant=sc.model,  # noqa: E731
                                    extended=extended(p), reference=desired.from_scenario(sc))[0]
        close(A, central(f, state, h=1e-5))


def test_the_limit_clips_in_the_closed_loop_cases():
    """The cases with tau_max = CLIP do exercise the limit's derivative: some joint is clipped."""
    clipped = 0
    for name, overrides in scenarios():
        if f"actuator.tau_max={CLIP}" in overrides and "controller.rate_hz=1000" not in overrides:
            sc = exogen.load_scenario(name, overrides)
            m, rng = exogen.model(sc.model_file), np.random.default_rng(17)
            state = rng.uniform(-0.5, 0.5, len(m.states(sc.loop_mode)))
            out = m.closed_loop(sc.loop_mode, 0.5 * sc.t_on, state, sc.params(), variant=sc.model, extended=True)[1]
            clipped += int(np.any(np.abs(out[m.columns(m.outputs, "tau{i}")]) == CLIP))
    assert clipped >= 3


def test_closed_loop_linearization_is_exact_where_the_loop_is_linear():
    """Nominal, exact model, full state, no disturbance: q'' = v, so A is the error dynamics
    s^2 + kd s + kp per joint (eq. 20-23), independently of the state."""
    sc = exogen.load_scenario("exo3-nominal")
    A = exogen.linearize(sc, 1.0, np.random.default_rng(3).uniform(-0.5, 0.5, 6))
    p = sc.params()
    expect = np.zeros((6, 6))
    for i in range(3):
        expect[2 * i, 2 * i + 1] = 1
        expect[2 * i + 1, 2 * i], expect[2 * i + 1, 2 * i + 1] = -p["kp"][i], -p["kd"][i]
    close(A, expect, rel=1e-7)


def test_sampled_data_loop_is_the_exact_plant():
    """A sampled-data run integrates the driven plant (x, held u): before the onset its A is
    [[A_p, B_p], [0, 0]] with the plant's exact Jacobians at tau = u."""
    sc = exogen.load_scenario("exo3-hgo-do-fb", ["controller.rate_hz=500"])
    m = exogen.model("exo3")
    s = np.random.default_rng(4).uniform(-1, 1, 9)
    A = exogen.linearize(sc, 0.5 * sc.t_on, s)
    Ap, Bp = m.linearize(s[0:6:2], s[1:6:2], s[6:], params=sc.params())
    close(A[:6, :6], Ap)
    close(A[:6, 6:], Bp)
    assert np.all(A[6:] == 0)


def hanging_poles(name):
    """Eigenvalues of the plant hanging at rest: q along the vertical, qdot = 0, tau = G(q) = 0."""
    m = exogen.model(name)
    q = np.array(HANGING[name])
    tau = m.G(q)
    assert np.max(np.abs(tau)) < 1e-12
    A, _ = m.linearize(q, np.zeros(m.n), tau)
    return np.linalg.eigvals(A)


@pytest.mark.parametrize("name", ["exo2", "exo3"])
def test_hanging_leg_has_a_pure_imaginary_pair_per_joint(name):
    m = exogen.model(name)
    lam = hanging_poles(name)
    assert len(lam) == 2 * m.n
    assert np.all(np.abs(lam.real) <= 1e-9 * np.abs(lam.imag))
    assert np.all(np.abs(lam.imag) > 1.0)
    # the frequencies: M omega^2 = K, K = dG/dq (from the compiled G, by central differences)
    q = np.array(HANGING[name])
    K = central(m.G, q)
    omega = np.sqrt(np.sort(np.linalg.eigvals(np.linalg.solve(m.M(q), K)).real))
    np.testing.assert_allclose(np.sort(lam.imag[lam.imag > 0]), omega, rtol=1e-7)


def test_print_hanging_poles():
    """The poles docs/linearize.md quotes: python -m pytest -q -s -k print_hanging tests/test_linearize.py."""
    for name in ("exo2", "exo3"):
        lam = hanging_poles(name)
        lam = lam[np.argsort(lam.imag)]
        assert len(lam) == 2 * exogen.model(name).n
        print(f"\n{name} hanging at q = {HANGING[name]}: " + ", ".join(f"{z.real:+.2e}{z.imag:+.4f}j" for z in lam))


@pytest.mark.parametrize("name,variant", PLANTS)
def test_to_control(name, variant):
    control = pytest.importorskip("control")
    m = exogen.model(name)
    q, qdot, tau = random_state(np.random.default_rng(5), m.n)
    sys_ = m.to_control(q, qdot, tau, variant=variant)
    A, B = m.linearize(q, qdot, tau, variant=variant)
    assert isinstance(sys_, control.StateSpace)
    np.testing.assert_array_equal(sys_.A, A)
    np.testing.assert_array_equal(sys_.B, B)
    np.testing.assert_array_equal(sys_.C, np.eye(2 * m.n))
    np.testing.assert_array_equal(sys_.D, np.zeros((2 * m.n, m.n)))
    assert sys_.state_labels == m.states("passive") == sys_.output_labels
    assert sys_.input_labels == [f"tau{i + 1}" for i in range(m.n)]
    poles = sys_.poles()
    lam = np.linalg.eigvals(A)
    np.testing.assert_allclose(np.sort_complex(poles), np.sort_complex(lam), rtol=1e-10, atol=1e-10)


def test_to_control_without_python_control(monkeypatch):
    monkeypatch.setitem(sys.modules, "control", None)
    with pytest.raises(ImportError) as err:
        exogen.model("exo2").to_control([0, 0], [0, 0], [0, 0])
    assert str(err.value) == "control is not installed: pip install 'exogen[control]'"


def test_symbolic_without_sympy(monkeypatch):
    monkeypatch.setitem(sys.modules, "sympy", None)
    exogen.symbolic.cache_clear()
    with pytest.raises(ImportError) as err:
        exogen.symbolic("exo2")
    assert "\n" not in str(err.value) and "exogen[symbolic]" in str(err.value)
    exogen.symbolic.cache_clear()


@pytest.mark.parametrize("bad,kind", [(([0, 0, 0], [0, 0], [0, 0]), ValueError),
                                      (([0, np.nan], [0, 0], [0, 0]), ValueError),
                                      (([0, 0], [0, 0], "x"), TypeError),
                                      (([0, 0], [0, 0], None), TypeError)])
def test_linearize_checks_its_arguments(bad, kind):
    with pytest.raises(kind):
        exogen.model("exo2").linearize(*bad)
    with pytest.raises(kind):
        exogen.model("exo2").to_control(*bad)


def test_closed_loop_linearize_checks_its_arguments():
    sc = exogen.load_scenario("nominal")
    with pytest.raises(TypeError):
        exogen.linearize("nominal", 0.0, np.zeros(4))
    with pytest.raises(ValueError):
        exogen.linearize(sc, 0.0, np.zeros(5))
    with pytest.raises(ValueError):
        exogen.linearize(sc, np.inf, np.zeros(4))
    with pytest.raises(ValueError):
        exogen.linearize(sc, 0.0, [0, 0, np.nan, 0])
    with pytest.raises(TypeError):
        exogen.linearize(sc, 0.0, np.zeros(4), params=np.zeros(3))
    with pytest.raises(ValueError):
        exogen.model("exo2").linearize([0, 0], [0, 0], [0, 0], variant="nope")


@pytest.mark.parametrize("name,variant", PLANTS)
def test_symbolic_matches_the_compiled_model(name, variant):
    sp = pytest.importorskip("sympy")
    m = exogen.model(name)
    s = exogen.symbolic(name, variant)
    n = m.n
    assert s.M.shape == (n, n) and s.C.shape == (n, n) and s.G.shape == (n, 1)
    assert s.f.shape == (2 * n, 1) and s.g.shape == (2 * n, n)
    d = m.meta["defaults"]
    values = {**{f"{k}{i + 1}": d[k][i] for k in ("m", "l", "d", "d_perp", "I") for i in range(n)}, "g": d["g"]}
    par = [values[str(p)] for p in s.params]
    args = [*s.q, *s.qdot, *s.params]
    fM, fC, fG, fc, ff, fg = (sp.lambdify(args, e, "numpy") for e in (s.M, s.C, s.G, s.c, s.f, s.g))
    rng = np.random.default_rng(6)
    for _ in range(5):
        q, qdot, tau = random_state(rng, n)
        a = [*q, *qdot, *par]
        close(np.array(fM(*a), dtype=float), m.M(q, variant=variant), rel=1e-12)
        close(np.array(fG(*a), dtype=float).ravel(), m.G(q, variant=variant), rel=1e-12)
        close(np.array(fc(*a), dtype=float).ravel(), m.c(q, qdot, variant=variant), rel=1e-12)
        close((np.array(fC(*a), dtype=float) @ qdot), m.c(q, qdot, variant=variant), rel=1e-12)
        xdot = np.array(ff(*a), dtype=float).ravel() + np.array(fg(*a), dtype=float) @ tau
        close(xdot[1::2], m.qddot(q, qdot, tau, variant=variant), rel=1e-12)
        np.testing.assert_array_equal(xdot[0::2], qdot)


def test_symbolic_checks_its_arguments():
    with pytest.raises(exogen.ModelError, match="no model 'nope'; shipped: exo2, exo3"):
        exogen.symbolic("nope")
    with pytest.raises(ValueError):
        exogen.symbolic("exo3", "paper")
