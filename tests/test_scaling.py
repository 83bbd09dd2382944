"""A chain beyond exo3 through the derive path of issue 16 (derive/linalg.py: M x = b over opaque symbols,
LDL^T, derivatives by the shared factorisation): its compiled forward dynamics and plant linearisation against
Pinocchio's aba and computeABADerivatives on the same chain (an independent formulation, docs/design.md 10.6)."""
import ctypes
import shutil
import subprocess

import numpy as np
import pytest
import sympy as sp

from derive import systems
from derive.emit import CGenerator
from derive.kernels import flat_layout, model_fields, param_fields
from derive.linalg import FORMS, Factor, split_M_v
from derive.model import Chain

N = 5
SIGNS = (1, -1, 1, -1, 1)
G = 9.81
LINKS = [(3.0 - 0.3 * i, 0.5 - 0.04 * i) for i in range(N)]           # (m, l); d = 0.45 l, I = m l^2 / 12


def pinocchio_chain(pin):
    """The chain as a pinocchio::Model: revolute z joints, link i's body at (0, -d_i) from joint i, gravity -y;
    Pinocchio's joint angle is sign_i q_i (docs/design.md section 1: phi_i = sum sign_j q_j)."""
    model = pin.Model()
    parent = 0
    for i, (m, length) in enumerate(LINKS):
        at = pin.SE3(np.eye(3), np.array([0.0, -LINKS[i - 1][1] if i else 0.0, 0.0]))
        parent = model.addJoint(parent, pin.JointModelRZ(), at, f"joint{i + 1}")
        inertia = np.eye(3) * (m * length**2 / 12.0)
        body = pin.Inertia(m, np.array([0.0, -0.45 * length, 0.0]), inertia)
        model.appendBodyToJoint(parent, body, pin.SE3.Identity())
    model.gravity.linear = np.array([0.0, -G, 0.0])
    return model


@pytest.fixture(scope="module")
def compiled(tmp_path_factory):
    """The chain's qddot and linearize kernels, derived, printed and compiled into a shared library."""
    if shutil.which("gcc") is None:
        pytest.skip("gcc not installed")
    chain = Chain(signs=SIGNS)
    form, _ = systems.solve_form(chain, ("lagrangian",))
    assert form == "LDL^T"                                   # n > 3: the factorisation, never the adjugate
    kernels = [k for k in systems.model_kernels("lagrangian", chain, form)
               if k.name in ("lagrangian_qddot", "lagrangian_linearize")]
    gen = CGenerator("chain5_")
    work = tmp_path_factory.mktemp("chain5")
    header, source, _ = gen.module("test chain", "chain5_kernels", kernels)
    (work / "chain5_params.h").write_text(gen.params_header(model_fields(N), param_fields(N)))
    (work / "chain5_kernels.h").write_text(header)
    (work / "chain5_kernels.c").write_text(source)
    lib = work / "libchain5.so"
    subprocess.run(["gcc", "-std=c99", "-O2", "-shared", "-fPIC", "-o", str(lib), str(work / "chain5_kernels.c"),
                    "-lm"], check=True, capture_output=True)
    dll = ctypes.CDLL(str(lib))
    flat = flat_layout(N)
    params = np.zeros(len(flat))
    for i, (m, length) in enumerate(LINKS):
        for name, value in (("m", m), ("l", length), ("d", 0.45 * length), ("I", m * length**2 / 12.0)):
            params[flat.index(f"p->plant.{name}[{i}]")] = value
    params[flat.index("p->plant.g")] = G
    params[flat.index("p->friction_eps")] = 1.0              # no friction: b = Fc = 0

    def call(name, x, size):
        x, out = np.ascontiguousarray(x, dtype=float), np.zeros(size)
        dp = ctypes.POINTER(ctypes.c_double)
        getattr(dll, f"chain5_{name}")(x.ctypes.data_as(dp), params.ctypes.data_as(ctypes.c_void_p),
                                       out.ctypes.data_as(dp))
        return out

    return call


def states(seed, count=50):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        yield rng.uniform(-np.pi, np.pi, N), rng.uniform(-4, 4, N), rng.uniform(-20, 20, N)


def inputs(q, qdot, tau):
    x = np.empty(2 * N)
    x[0::2], x[1::2] = q, qdot
    return np.concatenate([x, tau])


def rel(a, b):
    return float(np.abs(a - b).max() / np.abs(b).max())


def test_chain5_qddot_equals_pinocchio_aba(compiled):
    pin = pytest.importorskip("pinocchio")
    model = pinocchio_chain(pin)
    data = model.createData()
    s = np.array(SIGNS, dtype=float)
    worst = 0.0
    for q, qdot, tau in states(5):
        theirs = s * pin.aba(model, data, s * q, s * qdot, s * tau)     # qddot_i = sign_i qddot_pin,i
        worst = max(worst, rel(compiled("lagrangian_qddot", inputs(q, qdot, tau), N), theirs))
    assert worst <= 1e-12, worst


def test_chain5_linearisation_equals_pinocchio_aba_derivatives(compiled):
    """A's qddot rows (d qddot/dq, d qddot/dqdot) and B's (M^-1) against computeABADerivatives."""
    pin = pytest.importorskip("pinocchio")
    model = pinocchio_chain(pin)
    data = model.createData()
    S = np.diag(np.array(SIGNS, dtype=float))
    worst = {"dq": 0.0, "dv": 0.0, "B": 0.0}
    for q, qdot, tau in states(6, 20):
        dq, dv, dtau = (np.array(a) for a in pin.computeABADerivatives(model, data, S @ q, S @ qdot, S @ tau))
        out = compiled("lagrangian_linearize", inputs(q, qdot, tau), 4 * N * N + 2 * N * N)
        A, B = out[:4 * N * N].reshape(2 * N, 2 * N), out[4 * N * N:].reshape(2 * N, N)
        for key, mine, theirs in (("dq", A[1::2, 0::2], S @ dq @ S), ("dv", A[1::2, 1::2], S @ dv @ S),
                                  ("B", B[1::2], S @ dtau @ S)):
            worst[key] = max(worst[key], rel(mine, theirs))
        assert np.array_equal(A[0::2], np.eye(2 * N)[1::2]) and not B[0::2].any()
    assert max(worst.values()) <= 1e-12, worst


@pytest.mark.parametrize("form", FORMS)
def test_factor_solves_with_one_reciprocal_per_pivot(form):
    """M x = b over opaque entries: x M^-1 b (SymPy's LUsolve of a numeric M), one 1/D_j per pivot (or 1/det),
    and M v read off M v + rest exactly."""
    rng = np.random.default_rng(1)
    A = rng.uniform(-1, 1, (3, 3))
    M = sp.Matrix(A @ A.T + 3 * np.eye(3)).applyfunc(sp.nsimplify)
    defs = []
    F = Factor(M, defs, "M", form)
    b = sp.Matrix([1, -2, sp.Rational(1, 3)])
    x = F.solve(b)
    for sym, value in reversed(defs):
        x = x.xreplace({sym: value})
    assert sp.simplify(x - M.LUsolve(b)) == sp.zeros(3, 1)
    divisions = [e for _, e in defs if any(p.exp.is_negative for p in e.atoms(sp.Pow))]
    assert len(divisions) == (1 if form == "adjugate" else 3)
    assert all(sp.fraction(e)[0] == 1 for e in divisions)
    v, rest = sp.symbols("v1:4"), sp.Symbol("w")
    got = split_M_v(F.Ms, F.Ms * sp.Matrix(v) + sp.Matrix([rest, 0, 0]))
    assert got == (sp.Matrix(v), sp.Matrix([rest, 0, 0]))
    assert split_M_v(F.Ms, sp.Matrix([F.Ms[0, 0] * v[0], 0, 0])) is None       # not M v: no shortcut
