"""Performance indices of eq. (30)-(32): IAE, ISE, RMSE per channel, over a run and after t_on."""
import json
import os
import sys
import textwrap
import warnings
from pathlib import Path

import numpy as np

from ..errors import ShortWindowWarning
from ..models.registry import native

#: The paper's Table 2 (disturbance estimation, section 6.3), for magnitudes it does not state.
PAPER_TABLE_2 = {"iae": 1.49, "ise": 0.84, "rmse": 0.20}
#: the paper's scenarios (sections 6.1-6.3, on exo2): the printed table cites Table 2 beside theirs only
PAPER_SCENARIOS = ("nominal", "do-full-state", "hgo-do")
#: the fewest samples a metric window needs: IAE and ISE integrate between samples, one sample spans no time
MIN_SAMPLES = 2
#: exogen's folder: short_window warns at the first caller outside it
PACKAGE = os.path.dirname(os.path.dirname(os.path.abspath(__file__))) + os.sep   # exogen/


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
    """iae = int |e| dt (30), ise = int e^2 dt (31), rmse = sqrt(mean e^2) (32), per column of e.

    The compiled metrics of the batch (exogen._native.indices), on stored samples. Fewer than MIN_SAMPLES
    samples: NaN, with a "note" (short_window).
    """
    t = np.ascontiguousarray(t, dtype=float)
    e = np.asarray(e, dtype=float)
    e = np.ascontiguousarray(e.reshape(len(t), -1) if len(t) else e.reshape(0, int(np.prod(e.shape[1:]))))
    note = short_window(len(t), what)
    if note:
        nan = [float("nan")] * e.shape[1]
        return {"iae": nan, "ise": list(nan), "rmse": list(nan), "note": note}
    iae, ise, rmse = native().indices(t, e)
    return {"iae": iae.tolist(), "ise": ise.tolist(), "rmse": rmse.tolist()}


#: version of metrics.json's layout: 2 (exogen 0.3) machine keys; 1 (exogen 0.2) prose keys, read by read_metrics
SCHEMA_VERSION = 2
#: the channels: key, (the error's formula in the public names, its unit); windows: key
CHANNELS = {"tracking": ("q - q_d", "rad"), "velocity_estimate": ("qdothat - qdot", "rad/s"),
            "disturbance_estimate": ("tau_d - tauhat_d", "N m")}
WINDOWS = ("whole_run", "after_t_on")
SATURATION = "saturation"


def channels(result):
    """The error signals a run has: tracking always, velocity estimate with an HGO, disturbance with a DO."""
    out = {"tracking": result.error}
    if result.xhat is not None:
        out["velocity_estimate"] = result.xhat[:, 1::2] - result.x[:, 1::2]
    if result.tauhat_d is not None:
        out["disturbance_estimate"] = result.tau_d - result.tauhat_d
    return out


def saturation(result):
    """Per joint, the fraction of samples with the torque at its limit (None without actuator.tau_max)."""
    params = result.scenario.params()
    if "tau_max" not in params.dtype.names:
        return None
    tau_max = params["tau_max"]
    if not np.isfinite(tau_max).any():
        return None
    return (np.abs(result.tau) >= tau_max * (1 - 1e-12)).mean(axis=0).tolist()


def _units(unit):
    """The units of a channel's iae, ise and rmse for an error in unit."""
    return {"iae": f"{unit} s", "ise": f"({unit})^2 s" if " " in unit or "/" in unit else f"{unit}^2 s",
            "rmse": unit}


def metrics(result):
    """metrics.json's layout (schema_version 2, docs/results.md): {channel: {"error", "units", "whole_run",
    "after_t_on"}}, each window {"iae", "ise", "rmse": [joint 1, joint 2, ...]} (a window of fewer than
    MIN_SAMPLES samples: NaN and a "note"); with actuator.tau_max, "saturation": {"fraction_at_limit": [...]};
    with a gait reference, "cycles": a row per gait cycle (exogen.scenario.wearer.cycle_metrics, also cycles.csv).
    """
    t, t_on = result.t, result.scenario.t_on
    after = t >= t_on
    out: dict = {"schema_version": SCHEMA_VERSION}
    for name, e in channels(result).items():
        error, unit = CHANNELS[name]
        out[name] = {"error": error, "units": _units(unit), "whole_run": indices(t, e, "the whole run"),
                     "after_t_on": indices(t[after], e[after], f"the window t >= t_on = {t_on:g} s")}
    sat = saturation(result)
    if sat is not None:
        out[SATURATION] = {"fraction_at_limit": sat}
    if result.scenario.data["reference"].get("kind") == "gait":
        from ..scenario.wearer import cycle_metrics
        out["cycles"] = cycle_metrics(result)
    return out


#: schema_version 1's prose keys -> schema 2's
_V1 = {"tracking error q - q_d [rad]": "tracking", "velocity estimate error what - qdot [rad/s]": "velocity_estimate",
       "disturbance estimate error tau_d - tauhat_d [N m]": "disturbance_estimate",
       "actuator saturation": SATURATION, "whole run": "whole_run", "t >= t_on": "after_t_on", "IAE": "iae",
       "ISE": "ise", "RMSE": "rmse", "fraction of samples at the limit": "fraction_at_limit"}


def read_metrics(source):
    """A metrics.json (a path, or its parsed dict) in schema 2: schema 1 (exogen 0.2's prose keys, no
    schema_version) is converted, with a DeprecationWarning; ValueError on any other version."""
    doc = source if isinstance(source, dict) else json.loads(Path(source).read_text(encoding="utf-8"))
    version = doc.get("schema_version", 1)
    if version == SCHEMA_VERSION:
        return doc
    if version != 1:
        raise ValueError(f"metrics.json: schema_version {version!r}; allowed: 1, {SCHEMA_VERSION}")
    warnings.warn("metrics.json of exogen 0.2 (prose keys, schema 1): read as schema 2; schema 1 is read until "
                  "exogen 0.4", DeprecationWarning, stacklevel=2)

    def convert(node):
        return {_V1.get(k, k): convert(v) for k, v in node.items()} if isinstance(node, dict) else node
    out = {"schema_version": SCHEMA_VERSION, **convert(doc)}
    for name, (error, unit) in CHANNELS.items():
        if name in out:
            out[name] = {"error": error, "units": _units(unit), **out[name]}
    return out


WIDTH = 100


def paper_scenario(scenario):
    """Is this one of the paper's scenarios on its leg (PAPER_SCENARIOS, model file exo2)?"""
    return scenario.model_file == "exo2" and scenario.name in PAPER_SCENARIOS


def table(m, paper=False):
    """The metrics (metrics(), schema 2) as a text table of at most WIDTH columns: a heading per channel (with
    paper=True, for one of the paper's scenarios, the paper's Table 2 beside the disturbance's), a row per
    window and joint, and a window's note (short_window) below its rows."""
    rows = [f"{'signal, window':24s} {'joint':>5s} {'IAE':>12s} {'ISE':>12s} {'RMSE':>12s}"]
    for name in (c for c in CHANNELS if c in m):
        cite = "  (paper Table 2: IAE {iae}, ISE {ise}, RMSE {rmse})".format(**PAPER_TABLE_2)
        rows.append(f"{name}: {m[name]['error']} [{m[name]['units']['rmse']}]"
                    + (cite if paper and name == "disturbance_estimate" else ""))
        for window in WINDOWS:
            ix = m[name][window]
            rows += [f"  {window:22s} {j + 1:5d} {ix['iae'][j]:12.4g} {ix['ise'][j]:12.4g} {ix['rmse'][j]:12.4g}"
                     for j in range(len(ix["iae"]))]
            if "note" in ix:
                rows += textwrap.wrap(f"note: {ix['note']}", WIDTH, initial_indent="    ", subsequent_indent="      ")
    if SATURATION in m:
        frac = m[SATURATION]["fraction_at_limit"]
        rows.append(f"{SATURATION}: share of the samples with the torque at its limit")
        rows += [f"  {'':22s} {j + 1:5d} {100 * f:10.1f} %" for j, f in enumerate(frac)]
    return "\n".join(rows)


def worst_rmse_on(spec, row):
    """The largest tracking RMSE after t_on over the joints of one row of a sweep (spec: its SweepSpec)."""
    return max(row[f"rmse_on{j + 1}"] for j in range(spec.base.n_joints))
