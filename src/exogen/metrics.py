"""Performance indices of eq. (30)-(32): IAE, ISE, RMSE per channel, over a run and after t_on."""
import os
import sys
import textwrap
import warnings

import numpy as np

from .errors import ShortWindowWarning
from .models import native

#: The paper's Table 2 (disturbance estimation, section 6.3), for magnitudes it does not state.
PAPER_TABLE_2 = {"IAE": 1.49, "ISE": 0.84, "RMSE": 0.20}
#: the paper's scenarios (sections 6.1-6.3, on exo2): the printed table cites Table 2 beside theirs only
PAPER_SCENARIOS = ("nominal", "do-full-state", "hgo-do")
#: the fewest samples a metric window needs: IAE and ISE integrate between samples, one sample spans no time
MIN_SAMPLES = 2
#: exogen's folder: short_window warns at the first caller outside it
PACKAGE = os.path.dirname(os.path.abspath(__file__)) + os.sep


def short_window(n, what):
    """None for a window of n >= MIN_SAMPLES samples; else a note that its metrics are NaN, also warned
    (ShortWindowWarning) at the first caller outside exogen."""
    if n >= MIN_SAMPLES:
        return None
    note = f"{what}: {n} sample{'' if n == 1 else 's'}, fewer than {MIN_SAMPLES}: its IAE, ISE and RMSE are NaN"
    level, frame = 1, sys._getframe()
    while frame is not None and frame.f_code.co_filename.startswith(PACKAGE):
        level, frame = level + 1, frame.f_back
    warnings.warn(note, ShortWindowWarning, stacklevel=level)
    return note


def indices(t, e, what="a metric window"):
    """IAE = int |e| dt (30), ISE = int e^2 dt (31), RMSE = sqrt(mean e^2) (32), per column of e.

    The compiled metrics of the batch (exogen._native.indices), on stored samples. Fewer than MIN_SAMPLES
    samples: NaN, with a "note" (short_window).
    """
    t = np.ascontiguousarray(t, dtype=float)
    e = np.asarray(e, dtype=float)
    e = np.ascontiguousarray(e.reshape(len(t), -1) if len(t) else e.reshape(0, int(np.prod(e.shape[1:]))))
    note = short_window(len(t), what)
    if note:
        nan = [float("nan")] * e.shape[1]
        return {"IAE": nan, "ISE": list(nan), "RMSE": list(nan), "note": note}
    iae, ise, rmse = native().indices(t, e)
    return {"IAE": iae.tolist(), "ISE": ise.tolist(), "RMSE": rmse.tolist()}


def channels(result):
    """The error signals a run has: tracking always, velocity estimate with an HGO, disturbance with a DO."""
    out = {"tracking error q - q_d [rad]": result.error}
    if result.xhat is not None:
        out["velocity estimate error what - qdot [rad/s]"] = result.xhat[:, 1::2] - result.x[:, 1::2]
    if result.tauhat_d is not None:
        out["disturbance estimate error tau_d - tauhat_d [N m]"] = result.tau_d - result.tauhat_d
    return out


SATURATION = "actuator saturation"


def saturation(result):
    """Per joint, the fraction of samples with the torque at its limit (None without actuator.tau_max)."""
    params = result.scenario.params()
    if "tau_max" not in params.dtype.names:
        return None
    tau_max = params["tau_max"]
    if not np.isfinite(tau_max).any():
        return None
    return (np.abs(result.tau) >= tau_max * (1 - 1e-12)).mean(axis=0).tolist()


def metrics(result):
    """{channel: {"whole run": indices, "t >= t_on": indices}} for the result's channels (a window of fewer
    than MIN_SAMPLES samples: NaN and a "note").

    With actuator.tau_max, also {"actuator saturation": {"fraction of samples at the limit": [j1, j2]}}.
    """
    t, t_on = result.t, result.scenario.t_on
    after = t >= t_on
    out = {}
    for name, e in channels(result).items():
        out[name] = {"whole run": indices(t, e, "the whole run"),
                     "t >= t_on": indices(t[after], e[after], f"the window t >= t_on = {t_on:g} s")}
    sat = saturation(result)
    if sat is not None:
        out[SATURATION] = {"fraction of samples at the limit": sat}
    return out


WIDTH = 100


def paper_scenario(scenario):
    """Is this one of the paper's scenarios on its leg (PAPER_SCENARIOS, model file exo2)?"""
    return scenario.model_file == "exo2" and scenario.name in PAPER_SCENARIOS


def table(m, paper=False):
    """The metrics as a text table of at most WIDTH columns: a heading per channel (with paper=True, for one
    of the paper's scenarios, the paper's Table 2 beside the disturbance's), a row per window and joint, and
    a window's note (short_window) below its rows."""
    rows = [f"{'signal, window':24s} {'joint':>5s} {'IAE':>12s} {'ISE':>12s} {'RMSE':>12s}"]
    for name, windows in m.items():
        if name == SATURATION:
            continue
        cite = "  (paper Table 2: IAE {IAE}, ISE {ISE}, RMSE {RMSE})".format(**PAPER_TABLE_2)
        rows.append(name + (cite if paper and name.startswith("disturbance") else ""))
        for window, ix in windows.items():
            rows += [f"  {window:22s} {j + 1:5d} {ix['IAE'][j]:12.4g} {ix['ISE'][j]:12.4g} {ix['RMSE'][j]:12.4g}"
                     for j in range(len(ix["IAE"]))]
            if "note" in ix:
                rows += textwrap.wrap(f"note: {ix['note']}", WIDTH, initial_indent="    ", subsequent_indent="      ")
    if SATURATION in m:
        frac = m[SATURATION]["fraction of samples at the limit"]
        rows.append(f"{SATURATION}: share of the samples with the torque at its limit")
        rows += [f"  {'':22s} {j + 1:5d} {100 * f:10.1f} %" for j, f in enumerate(frac)]
    return "\n".join(rows)
