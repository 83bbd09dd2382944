"""Shared helpers: random parameter records and states for property checks."""
import numpy as np
import pytest

import exogen


def random_params(rng):
    """A random, physically valid parameter record (positive masses, d <= l)."""
    p = np.zeros((), dtype=exogen.PARAMS_DTYPE)
    for where in ("plant", "ctrl"):
        p[where]["m"] = rng.uniform(0.5, 5.0, 2)
        p[where]["l"] = rng.uniform(0.2, 1.0, 2)
        p[where]["d"] = rng.uniform(0.1, 0.9, 2) * p[where]["l"]
        p[where]["I"] = rng.uniform(0.01, 0.2, 2)
        p[where]["g"] = rng.uniform(9.0, 10.0)
    for k in ("kp", "kd", "alpha", "theta"):
        p[k] = rng.uniform(1.0, 30.0, 2)
    p["ref_amp"], p["ref_freq"], p["ref_offset"] = rng.uniform(-1, 1, 2), rng.uniform(0.1, 2, 2), rng.uniform(-1, 1, 2)
    p["k"], p["r"] = rng.uniform(-1, 1, (2, 2)), rng.uniform(0, 0.2, (2, 2))
    p["tau_load"], p["t_on"] = rng.uniform(-1, 1, 2), rng.uniform(0, 20)
    p["hgo_uses_tauhat"] = float(rng.integers(0, 2))
    p["friction_b"] = rng.uniform(0, 0.5, 2)
    p["friction_fc"] = rng.uniform(0, 0.5, 2) * rng.integers(0, 2, 2)      # Fc = 0 half the time
    p["friction_eps"] = rng.uniform(0.01, 0.1)
    p["tau_max"] = np.where(rng.integers(0, 2, 2) == 1, rng.uniform(1, 50, 2), np.inf)
    return p


@pytest.fixture
def rng():
    return np.random.default_rng(20261214)
