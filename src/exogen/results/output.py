"""Writing a run's results atomically: DIR/NAME/ appears complete or not at all."""
import sys
from pathlib import Path

import numpy as np

from ..folders import atomic_dir
from ..names import entry
from ..safety import strict_json
from .plot import save
from .tables import array_columns, named, state_names, unit

#: version of trajectory.json's layout (docs/results.md)
TRAJECTORY_SCHEMA = 1


def npz_arrays(result):
    out = {"t": result.t, "x": result.x, "x_ref": result.x_ref, "tau": result.tau, "tau_d": result.tau_d,
           "state": result.state}
    for name in ("xhat", "tauhat", "tauhat_d", "tau_w"):
        if getattr(result, name) is not None:
            out[name] = getattr(result, name)
    return out


#: cycles.csv's columns after `cycle`: metrics.json's per-cycle keys, one column per joint (exogen.names.entry)
CYCLE_KEYS = ("rmse", "tau_rms", "tau_w_rms", "assistance", "level")


def cycle_table(cycles):
    """(names, rows) of cycles.csv from metrics.json's "cycles" (exogen.scenario.wearer.cycle_metrics): a row per gait
    cycle, its number, then per key of CYCLE_KEYS it has its joints' values (docs/wearer.md)."""
    keys = [k for k in CYCLE_KEYS if cycles and k in cycles[0]]
    n = len(cycles[0]["rmse"]) if cycles else 0
    names = ["cycle"] + [entry(k, (i,)) for k in keys for i in range(n)]
    rows = np.array([[c["cycle"]] + [v for k in keys for v in c[k]] for c in cycles], dtype=float)
    return names, rows.reshape(len(cycles), len(names))


def sidecar(result, names):
    """trajectory.json: the units of trajectory.csv's columns (names) and the column names of each array of
    trajectory.npz, with the scenario it ran (docs/results.md)."""
    sc = result.scenario
    arrays = array_columns(sc.n_joints)
    npz = {k: ["t"] if k == "t" else state_names(result) if k == "state" else arrays[k] for k in npz_arrays(result)}
    return {"schema_version": TRAJECTORY_SCHEMA, "scenario": sc.name, "model_file": sc.model_file, "model": sc.model,
            "mode": sc.mode, "columns": names, "units": {name: unit(name) for name in [*names, *npz["state"]]},
            "npz_columns": npz}


def write_results(directory, result, metrics, force=False, figures=None, extra=None, fig_format="png",
                  animate=False):
    """Write trajectory.csv (its units in trajectory.json), trajectory.npz, metrics.json, scenario.toml (and
    figures, as fig_format; with animate, the stick-figure animation) into directory, atomically."""
    with atomic_dir(directory, force, kind="run") as tmp:
        cols = named(result)
        names = [n for n, _ in cols]
        np.savetxt(tmp / "trajectory.csv", np.column_stack([c for _, c in cols]), delimiter=",", fmt="%.17g",
                   header=",".join(names), comments="")
        (tmp / "trajectory.json").write_text(strict_json(sidecar(result, names)))
        np.savez(tmp / "trajectory.npz", **npz_arrays(result))
        (tmp / "metrics.json").write_text(strict_json({**metrics, **(extra or {})}))
        if "cycles" in metrics:
            names, rows = cycle_table(metrics["cycles"])
            np.savetxt(tmp / "cycles.csv", rows, delimiter=",", fmt="%.17g", header=",".join(names), comments="")
        (tmp / "scenario.toml").write_text(result.scenario.to_toml())
        save(figures, tmp, fig_format)
        if animate:                   # the stick figure beside the figures (results.animate)
            from .animate import write
            note = write(result, tmp)
            if not note.startswith("animation."):
                print(note, file=sys.stderr)
    return Path(directory)


def run_bytes(scenario):
    """Memory a run takes about: the stored trajectory (samples x (t, states, outputs) x 8 B), twice
    (the simulation's arrays and the table written to trajectory.csv)."""
    n = scenario.n_joints
    return 2 * 8 * (scenario.n_steps + 1) * (1 + len(scenario.initial_state()) + 6 * n + 8)
