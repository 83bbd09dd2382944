"""Writing a run's results atomically: DIR/NAME/ appears complete or not at all."""
from pathlib import Path

import numpy as np

from .folders import atomic_dir, check_target  # noqa: F401  (check_target: the CLIs' check before a run)
from .plot import save
from .safety import strict_json
from .tables import named, unit


def columns(result):
    """[(column name with unit, array)] of the trajectory, in CSV order (exogen.tables.named, UNITS)."""
    return [(f"{name} [{unit(name)}]", arr) for name, arr in named(result)]


def npz_arrays(result):
    out = {"t": result.t, "x": result.x, "x_ref": result.x_ref, "tau": result.tau, "tau_d": result.tau_d,
           "state": result.state}
    for name in ("xhat", "tauhat", "tauhat_d"):
        if getattr(result, name) is not None:
            out[name] = getattr(result, name)
    return out


def write_results(directory, result, metrics, force=False, figures=None, extra=None, fig_format="png"):
    """Write trajectory.csv, trajectory.npz, metrics.json, scenario.toml (and figures, as fig_format) into
    directory, atomically."""
    with atomic_dir(directory, force, kind="run") as tmp:
        cols = columns(result)
        data = np.column_stack([c for _, c in cols])
        np.savetxt(tmp / "trajectory.csv", data, delimiter=",", fmt="%.17g",
                   header=",".join(n for n, _ in cols), comments="")
        np.savez(tmp / "trajectory.npz", **npz_arrays(result))
        (tmp / "metrics.json").write_text(strict_json({**metrics, **(extra or {})}))
        (tmp / "scenario.toml").write_text(result.scenario.to_toml())
        save(figures, tmp, fig_format)
    return Path(directory)


def run_bytes(scenario):
    """Memory a run takes about: the stored trajectory (samples x (t, states, outputs) x 8 B), twice
    (the simulation's arrays and the table written to trajectory.csv)."""
    n = scenario.n_joints
    return 2 * 8 * (scenario.n_steps + 1) * (1 + len(scenario.initial_state()) + 6 * n + 8)
