"""Shared helpers: random parameter records and states for property checks, a direct run of one closed loop,
and every model file's derived catalogue (derived once per session)."""
import functools
from pathlib import Path

import numpy as np
import pytest

import exogen
from exogen import _native, models

ROOT = Path(__file__).resolve().parents[1]


def random_params(rng, dtype=None):
    """A random, physically valid parameter record (positive masses, d <= l) of dtype (default exo2's).

    Any model's record: the joints come from the dtype. Friction and the
    actuator limit are random too (the extended closed loops read them).
    """
    dtype = dtype or exogen.model("exo2").dtype
    n = dtype["kp"].shape[0]
    p = np.zeros((), dtype=dtype)
    for where in ("plant", "ctrl"):
        p[where]["m"] = rng.uniform(0.5, 5.0, n)
        p[where]["l"] = rng.uniform(0.2, 1.0, n)
        p[where]["d"] = rng.uniform(0.1, 0.9, n) * p[where]["l"]
        p[where]["I"] = rng.uniform(0.01, 0.2, n)
        p[where]["g"] = rng.uniform(9.0, 10.0)
    for k in ("kp", "kd", "alpha", "theta"):
        p[k] = rng.uniform(1.0, 30.0, n)
    p["ref_amp"], p["ref_freq"], p["ref_offset"] = rng.uniform(-1, 1, n), rng.uniform(0.1, 2, n), rng.uniform(-1, 1, n)
    p["k"], p["r"] = rng.uniform(-1, 1, (n, 2)), rng.uniform(0, 0.2, (n, 2))
    p["tau_load"], p["t_on"] = rng.uniform(-1, 1, n), rng.uniform(0, 20)
    p["hgo_uses_tauhat"] = float(rng.integers(0, 2))
    p["friction_b"] = rng.uniform(0, 0.5, n)
    p["friction_fc"] = rng.uniform(0, 0.5, n) * rng.integers(0, 2, n)      # Fc = 0 half the time
    p["friction_eps"] = rng.uniform(0.01, 0.1)
    p["tau_max"] = np.where(rng.integers(0, 2, n) == 1, rng.uniform(1, 50, n), np.inf)
    return p


def ideal(p):
    """A copy of record(s) p without plant friction and actuator limit (what the ideal loops assume)."""
    q = np.array(p, copy=True)
    q["friction_b"], q["friction_fc"], q["tau_max"] = 0.0, 0.0, np.inf
    return q


def run_loop(name, mode, params, x0, h, n_steps, decimate=1, k_on=0, variant="lagrangian", extended=False,
             delay=None):
    """One closed loop of model `name` through the compiled run loop: (t, states, outputs, log, bad)."""
    m = exogen.model(name)
    spec = _native.Run(m.kernels, m.loop_index(mode, variant, extended), models.check_record(name, params),
                       np.ascontiguousarray(x0, dtype=float), n_out=len(m.outputs), h=float(h), k_on=int(k_on),
                       delay=delay, reference=exogen.scenario.desired.Desired("sine", m.n).native(m.dtype))
    return _native.run(spec, int(n_steps), int(decimate))


@functools.lru_cache(maxsize=None)
def model_specs():
    """Every model file of the repository (models/*.toml), as derive reads them."""
    from derive.model_file import load_models
    return tuple(load_models(ROOT / "models"))


@functools.lru_cache(maxsize=None)
def catalogue(name):
    """derive.systems.catalogue of model `name`: (blocks, keys, loops, lanes)."""
    from derive.systems import catalogue as derive_catalogue
    return derive_catalogue(next(s for s in model_specs() if s.name == name))


@pytest.fixture
def rng():
    return np.random.default_rng(20261214)


def assert_lanes_match_scalar(sc, p):
    """simulate_batch(simd=True) equals the scalar batch to 1e-12 of each state's scale, metrics to 1e-12."""
    b = exogen.simulate_batch(sc, p, trajectories=True, decimate=10, simd=True)
    assert_matches_scalar(sc, p, b)


def assert_matches_scalar(sc, p, b):
    """A SIMD batch b of (sc, p) at decimate=10 (from any process) equals the scalar batch as above."""
    a = exogen.simulate_batch(sc, p, trajectories=True, decimate=10)
    scale = np.abs(a.states).max(axis=(0, 1))
    assert np.all(np.abs(a.states - b.states).max(axis=(0, 1)) <= 1e-12 * scale)
    for field in ("iae", "ise", "rmse", "iae_on", "ise_on", "rmse_on"):
        assert np.allclose(getattr(a, field), getattr(b, field), rtol=1e-12, atol=0)
    assert not b.diverged.any()
