"""Shared helpers: random parameter records and states for property checks."""
import numpy as np
import pytest

import exogen


def random_params(rng, dtype=None):
    """A random, physically valid parameter record (positive masses, d <= l) of dtype (default exogen.PARAMS_DTYPE).

    Any model's record: the joints come from the dtype; fields it lacks (the
    extended ones, outside the full build) are skipped.
    """
    dtype = dtype or exogen.PARAMS_DTYPE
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
    if "tau_max" not in dtype.names:
        return p
    p["friction_b"] = rng.uniform(0, 0.5, n)
    p["friction_fc"] = rng.uniform(0, 0.5, n) * rng.integers(0, 2, n)      # Fc = 0 half the time
    p["friction_eps"] = rng.uniform(0.01, 0.1)
    p["tau_max"] = np.where(rng.integers(0, 2, n) == 1, rng.uniform(1, 50, n), np.inf)
    return p


@pytest.fixture
def rng():
    return np.random.default_rng(20261214)
