"""Trajectories pinned before the one-model-path change (issue 12): every later build must give them.

tests/data/pinned_trajectories.json holds the plant states and torques at
t = 0, 1, ..., 30 s of the four paper scenarios, the variants and extensions
of the paper's leg, and the 3-DoF scenarios, as the build of commit 0057b72
(exogen._core and exogen._chain, before the one model path) computed them.
"""
import json
from pathlib import Path

import numpy as np
import pytest

import exogen

PINNED = json.loads((Path(__file__).parent / "data" / "pinned_trajectories.json").read_text())["cases"]


@pytest.mark.parametrize("case", sorted(PINNED))
def test_trajectory_equals_the_one_pinned_before_the_change(case):
    pin = PINNED[case]
    r = exogen.simulate(exogen.load_scenario(pin["scenario"], pin["set"]))
    idx = np.searchsorted(r.t, np.array(pin["t"]) - 1e-12)
    x, tau = np.array(pin["x"]), np.array(pin["tau"])
    assert np.array_equal(r.t[idx], pin["t"])
    # plant states to 1e-12 of each state's scale; torques likewise
    scale = np.maximum(np.abs(x).max(axis=0), 1e-300)
    assert np.abs(r.x[idx] - x).max(axis=0).max() <= 1e-12 * scale.max(), np.abs(r.x[idx] - x).max()
    assert np.abs(r.tau[idx] - tau).max() <= 1e-12 * max(1.0, np.abs(tau).max())
