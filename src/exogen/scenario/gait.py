"""The recorded walking cycle of [reference] kind = "gait" (docs/references.md, "gait").

One measured walking cycle from MyoSuite (scenarios/myosuite_sample_gait_cycle.csv, Apache-2.0,
"Copyright (c) MyoSuite Authors"; scenarios/NOTICE-myosuite.md and LICENSE-myosuite-Apache-2.0.txt
beside it): 247 evenly spaced samples of the left leg's OpenSim coordinates in radians. Row i is at
phase i / 247 of the cycle (the last row is one sample before the cycle closes: it differs from the
first by one sample's motion, 0.8, 1.0 and 0.6 degrees). The cycle is fitted by least squares with a
Fourier series of HARMONICS harmonics, a0 + sum_k a_k cos(k w t) + b_k sin(k w t), w = 2 pi / cycle_s,
which the compiled evaluator runs as the fourier kind (src/exogen/native/reference.h).

Mapping onto a model's joints, by the joint's name (every sign +1, the models' conventions match
OpenSim's): hip -> hip_flexion_l (flexion positive, the thigh forward of the downward vertical),
knee -> knee_angle_l (flexion positive; models/exo2.toml's q2), ankle -> ankle_angle_l (dorsiflexion
positive; models/exo3.toml's q3). The pelvis's pitch is not applied: the models' hip is fixed upright.
"""
import functools
import io
from importlib import resources

import numpy as np

#: the data file, in the bundled scenarios' folder
FILE = "myosuite_sample_gait_cycle.csv"
#: a model joint's name -> the data's column (sign +1)
COLUMNS = {"hip": "hip_flexion_l", "knee": "knee_angle_l", "ankle": "ankle_angle_l"}
#: harmonics of the fit: the fewest with at most 1 degree RMS error at every joint (docs/references.md)
HARMONICS = 12
#: a normal cadence's cycle [s]
CYCLE_S = 1.1


@functools.lru_cache(maxsize=1)
def data() -> dict[str, np.ndarray]:
    """The recorded cycle, {column: (247,) angles [rad]}, read from the bundled CSV."""
    text = resources.files("exogen.scenarios").joinpath(FILE).read_text()
    table = np.genfromtxt(io.StringIO(text), delimiter=",", names=True)
    return {name: np.asarray(table[name], dtype=float) for name in table.dtype.names}


def phase() -> np.ndarray:
    """(N,) the rows' phases in [0, 1): row i at i / N."""
    n = len(data()[COLUMNS["hip"]])
    return np.arange(n) / n


def fit(joints, harmonics: int = HARMONICS) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(a0 (J,), a (J, K), b (J, K)) of the least-squares Fourier series of the named joints' columns over
    the cycle's phase (a0 + sum_k a_k cos(2 pi k phase) + b_k sin(2 pi k phase))."""
    x = 2 * np.pi * phase()
    k = np.arange(1, harmonics + 1)
    basis = np.column_stack([np.ones_like(x), np.cos(np.outer(x, k)), np.sin(np.outer(x, k))])
    y = np.column_stack([data()[COLUMNS[j]] for j in joints])
    coef = np.linalg.lstsq(basis, y, rcond=None)[0].T
    return coef[:, 0].copy(), coef[:, 1:1 + harmonics].copy(), coef[:, 1 + harmonics:].copy()


def fit_errors(joints=tuple(COLUMNS), harmonics: int = HARMONICS) -> dict[str, tuple[float, float]]:
    """{joint: (RMS, largest) error of the fit at the data's rows [deg]}."""
    a0, a, b = fit(joints, harmonics)
    x = 2 * np.pi * phase()
    k = np.arange(1, harmonics + 1)
    q = a0[:, None] + a @ np.cos(np.outer(k, x)) + b @ np.sin(np.outer(k, x))
    out = {}
    for i, j in enumerate(joints):
        e = np.degrees(q[i] - data()[COLUMNS[j]])
        out[j] = (float(np.sqrt(np.mean(e**2))), float(np.max(np.abs(e))))
    return out
