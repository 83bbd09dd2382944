"""Writing a run's results atomically: DIR/NAME/ appears complete or not at all."""
from pathlib import Path

import numpy as np

from .folders import atomic_dir, check_target  # noqa: F401  (check_target: the CLIs' check before a run)
from .safety import strict_json


def columns(result):
    """[(column name with unit, array)] of the trajectory, in CSV order."""
    joints = range(1, result.tau.shape[1] + 1)
    cols = [("t [s]", result.t)]
    for i in joints:
        cols += [(f"q{i} [rad]", result.x[:, 2 * i - 2]), (f"q{i}dot [rad/s]", result.x[:, 2 * i - 1])]
    for i in joints:
        cols += [(f"q{i}d [rad]", result.x_ref[:, 2 * i - 2]), (f"q{i}d_dot [rad/s]", result.x_ref[:, 2 * i - 1])]
    if result.xhat is not None:
        for i in joints:
            cols += [(f"qhat{i} [rad]", result.xhat[:, 2 * i - 2]), (f"what{i} [rad/s]", result.xhat[:, 2 * i - 1])]
    if result.tauhat is not None:
        cols += [(f"tauhat{i} [rad/s^2]", result.tauhat[:, i - 1]) for i in joints]
        cols += [(f"tauhat_d{i} [N m]", result.tauhat_d[:, i - 1]) for i in joints]
    cols += [(f"tau{i} [N m]", result.tau[:, i - 1]) for i in joints]
    cols += [(f"tau_d{i} [N m]", result.tau_d[:, i - 1]) for i in joints]
    return cols


def npz_arrays(result):
    out = {"t": result.t, "x": result.x, "x_ref": result.x_ref, "tau": result.tau, "tau_d": result.tau_d,
           "state": result.state}
    for name in ("xhat", "tauhat", "tauhat_d"):
        if getattr(result, name) is not None:
            out[name] = getattr(result, name)
    return out


def write_results(directory, result, metrics, force=False, figures=None, extra=None):
    """Write trajectory.csv, trajectory.npz, metrics.json, scenario.toml (and figures) into directory, atomically."""
    with atomic_dir(directory, force, kind="run") as tmp:
        cols = columns(result)
        data = np.column_stack([c for _, c in cols])
        np.savetxt(tmp / "trajectory.csv", data, delimiter=",", fmt="%.17g",
                   header=",".join(n for n, _ in cols), comments="")
        np.savez(tmp / "trajectory.npz", **npz_arrays(result))
        (tmp / "metrics.json").write_text(strict_json({**metrics, **(extra or {})}))
        (tmp / "scenario.toml").write_text(result.scenario.to_toml())
        for name, fig in (figures or {}).items():
            fig.savefig(tmp / name)
    return Path(directory)


def run_bytes(scenario):
    """Memory a run takes about: the stored trajectory (samples x (t, states, outputs) x 8 B), twice
    (the simulation's arrays and the table written to trajectory.csv)."""
    n = scenario.n_joints
    return 2 * 8 * (scenario.n_steps + 1) * (1 + len(scenario.initial_state()) + 6 * n + 8)
