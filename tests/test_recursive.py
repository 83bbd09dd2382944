"""The O(n^2) named terms of derive/recursive.py against the Euler-Lagrange model of derive/model.py (issue 16).

M, c, G, C^T qdot and qddot (M x = b solved by derive/linalg.py's Factor in both forms) of the named
terms equal those of lagrangian_model (M the Hessian of T, C from Christoffel symbols, G = dV/dq):
symbolically for the models' chains, numerically to 1e-13 relative for n = 2..7 with mixed signs and
rest angles, at random states and parameters (centres of mass off the links' lines on either side).
"""
import sys
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from derive.linalg import Factor
from derive.model import Chain, lagrangian_model
from derive.model_file import load_models
from derive.recursive import terms

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))
from derive_scaling import chain as bench_chain  # noqa: E402

MODELS = load_models(ROOT / "models")
RNG = np.random.default_rng(16)
SAMPLES = 64


def mixed(n):
    """An n-link chain with signs and rest angles drawn at random (fixed seed), constants included."""
    rng = np.random.default_rng(100 + n)
    signs = tuple(int(s) for s in rng.choice((1, -1), n))
    rest = tuple(sp.Rational(int(r), 8) * sp.pi for r in rng.integers(-8, 9, n))
    return Chain(signs=signs, rest=rest)


CHAINS = ([pytest.param(spec.chain, id=spec.name) for spec in MODELS]
          + [pytest.param(bench_chain(n), id=f"bench{n}") for n in range(2, 8)]
          + [pytest.param(mixed(n), id=f"mixed{n}") for n in range(2, 8)])


def numeric(defs, exprs, args, values):
    """exprs evaluated at values (arrays, one per arg) through defs, each def lambdified in order."""
    env = dict(zip(args, values))

    def at(e):
        names = sorted(sp.sympify(e).free_symbols, key=str)
        return np.broadcast_to(sp.lambdify(names, e, "numpy")(*[env[x] for x in names]), values[0].shape)

    for s, e in defs:
        env[s] = at(e)
    return np.array([at(e) for e in exprs])


def close(got, want):
    """Relative agreement to 1e-13 of the largest entry, per sample."""
    scale = np.max(np.abs(want), axis=0)
    assert np.all(np.abs(got - want) <= 1e-13 * scale + 1e-300), np.max(np.abs(got - want) / scale)


@pytest.mark.parametrize("chain", CHAINS)
def test_named_terms_equal_euler_lagrange(chain):
    n = chain.n
    mdl = lagrangian_model(chain)
    t = terms(chain, mdl.q, mdl.qdot, mdl.params, "T_")
    tau = sp.Matrix([sp.Symbol(f"tau{i + 1}", real=True) for i in range(n)])
    args = [*mdl.q, *mdl.qdot, *tau, *mdl.params.all()]
    signed = set(mdl.params.d_perp)                   # across the link: either side (docs/design.md section 1)
    values = ([RNG.uniform(-np.pi, np.pi, SAMPLES) for _ in range(n)] + [RNG.uniform(-5, 5, SAMPLES)
              for _ in range(2 * n)] + [RNG.uniform(-1.5, 1.5, SAMPLES) if s in signed else
                                        RNG.uniform(0.05, 3.0, SAMPLES) for s in mdl.params.all()])
    # the expanded Euler-Lagrange sums (thousands of terms at n = 7) in extended precision: their own rounding
    # is not what is compared
    wide = [v.astype(np.longdouble) for v in values]
    want = numeric([], [*mdl.M, *mdl.c, *mdl.G, *(mdl.C.T * mdl.qdot)], args, wide).astype(np.float64)
    got = numeric(t.defs, [*t.M, *t.c, *t.G, *t.CTw], args, values)
    for k in range(4):
        rows = slice(k * n * n, (k + 1) * n * n) if k == 0 else slice(n * n + (k - 1) * n, n * n + k * n)
        close(got[rows], want[rows])
    # qddot: the generator's solve (both forms for n <= 3) against numpy's on the Euler-Lagrange M
    Mw = want[:n * n].reshape(n, n, SAMPLES).transpose(2, 0, 1)
    rhs = (np.array(values[2 * n:3 * n]) - want[n * n:n * n + n] - want[n * n + n:n * n + 2 * n]).T
    qddot = np.linalg.solve(Mw, rhs[..., None])[..., 0].T
    for form in (("adjugate", "LDL^T") if n <= 3 else ("LDL^T",)):
        defs = list(t.defs)
        x = Factor(t.M, defs, "M", form).solve(tau - t.c - t.G)
        close(numeric(defs, list(x), args, values), qddot)


@pytest.mark.parametrize("spec", MODELS, ids=[s.name for s in MODELS])
def test_named_terms_symbolically(spec):
    """For the models' chains the named terms, substituted back, are the Euler-Lagrange ones exactly."""
    mdl = lagrangian_model(spec.chain)
    t = terms(spec.chain, mdl.q, mdl.qdot, mdl.params, "T_")
    sub = {}
    for s, e in t.defs:
        sub[s] = e.xreplace(sub)
    for got, want in ((t.M, mdl.M), (t.c, mdl.c), (t.G, mdl.G), (t.CTw, mdl.C.T * mdl.qdot)):
        for a, b in zip(got, want):
            assert sp.expand(sp.expand_trig(a.xreplace(sub) - b)) == 0

