"""The passive plant of bench/passive_pydy.py, built independently in sympy.physics.mechanics (Kane's method,
a frame per link), against exogen's qddot (docs/design.md sections 1-2), for every model file; and, with pydy
installed, PyDy's generated C against exogen's passive kernel in exogen's loop (bench/passive_pydy.c)."""
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

import exogen
from exogen import models

from conftest import random_params

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))
passive_pydy = pytest.importorskip("passive_pydy")     # bench/passive_pydy.py (needs sympy, as derive/ does)
TOL = 1e-12


@pytest.fixture(scope="module", params=models.names())
def chain(request):
    """(name, model file spec, lambdified M(theta), F(theta, u) of the mechanics model)."""
    import sympy as sp
    name = request.param
    s = passive_pydy.spec(name)
    consts, theta, u, M, F = passive_pydy.mechanics(s.n)
    return name, s, sp.lambdify([consts, theta, u], M), sp.lambdify([consts, theta, u], F)


def mechanics_qddot(chain, mapping, values, x):
    """qddot of the mechanics model at exogen's state x, mapped by `mapping`."""
    _, s, fM, fF = chain
    y = mapping.to_pydy(x)
    theta, u = y[:s.n], y[s.n:]
    udot = np.linalg.solve(np.array(fM(values, theta, u), float), np.array(fF(values, theta, u), float).ravel())
    return mapping.qddot(np.concatenate([u, udot]))


def test_kane_matches_exogen_qddot(chain):
    """At random states and random parameters: theta_j = s_j q_j + rest_j makes Kane's equations exogen's."""
    name, s, _, _ = chain
    model, mapping, rng = exogen.model(name), passive_pydy.Mapping.of(s.chain), np.random.default_rng(7)
    records = [model.params()] + [random_params(rng, model.dtype) for _ in range(3)]
    for rec in records:
        plant = rec["plant"]
        values = [*plant["m"], *plant["l"], *plant["d"], *plant["I"], float(plant["g"])]
        for x in passive_pydy.random_states(s.n, 16, seed=int(rng.integers(1 << 30))):
            ref = model.qddot(x[0::2], x[1::2], np.zeros(s.n), params=rec)
            got = mechanics_qddot(chain, mapping, values, x)
            assert np.max(np.abs(got - ref)) <= TOL * np.max(np.abs(ref)), (name, x)


def test_the_mapping_matters(chain):
    """Without the joint signs and rest angles (theta = q) the equations differ: the check can fail."""
    name, s, _, _ = chain
    model, mapping = exogen.model(name), passive_pydy.Mapping.of(s.chain)
    naive = passive_pydy.Mapping(np.ones(s.n), np.zeros(s.n))
    assert np.any(mapping.signs != naive.signs) or np.any(mapping.rest != naive.rest)
    x = passive_pydy.random_states(s.n, 1)[0]
    ref = model.qddot(x[0::2], x[1::2], np.zeros(s.n))
    got = mechanics_qddot(chain, naive, passive_pydy.constants(s), x)
    assert np.max(np.abs(got - ref)) > 1e-3 * np.max(np.abs(ref))


@pytest.mark.skipif(shutil.which("gcc") is None, reason="no gcc")
def test_pydy_c_against_exogen_loop(chain, tmp_path):
    """PyDy's generated C and exogen's passive kernel: the same qddot, and the same state after 2 s of RK4."""
    pytest.importorskip("pydy", reason="pydy is not installed (pip install -e '.[bench]')")
    name = chain[0]
    exe, s = passive_pydy.build(name, tmp_path, "none")
    h = passive_pydy.Harness(exe, s, passive_pydy.initial_state(s.n))
    qddot_dev, kernel_dev = passive_pydy.check_conventions(name, h)
    assert qddot_dev <= TOL and kernel_dev <= TOL
    y, x = (np.array(line.split(), dtype=float) for line in h.call("final", 2000))
    assert np.max(np.abs(x - h.x0)) > 0.1                # it moved
    assert passive_pydy.deviation(h.map.to_exo(y), x) <= TOL
