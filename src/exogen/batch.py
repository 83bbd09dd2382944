"""N simulations with per-run parameters, in compiled code, on one or more threads."""
import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from . import _core, _lanes
from .scenario import Scenario


@dataclass
class BatchResult:
    """Per-run results of simulate_batch, arrays over N runs.

    final_state (N, k); tracking-error metrics over the whole run and over
    t >= t_on: iae, ise, rmse (N, 2) and iae_on, ise_on, rmse_on (N, 2);
    diverged (N,) and t_diverged (N,) (NaN where finite; a diverged run's
    metrics cover what it computed); t (samples,) and states (N, samples, k)
    when trajectories were asked for; params (N,) the records that ran.
    """

    final_state: np.ndarray
    iae: np.ndarray
    ise: np.ndarray
    rmse: np.ndarray
    iae_on: np.ndarray
    ise_on: np.ndarray
    rmse_on: np.ndarray
    t_diverged: np.ndarray
    params: np.ndarray
    t: np.ndarray = None
    states: np.ndarray = None

    @property
    def diverged(self):
        return np.isfinite(self.t_diverged)


def initial_states(scenario, params):
    """Per-run closed-loop initial states: the DO's state from each run's own alpha and model."""
    return scenario.initial_state(np.asarray(params))


def trajectory_bytes(scenario, n_runs, decimate=1):
    """Memory the stored trajectories of a batch take: N x samples x states x 8 bytes."""
    return n_runs * (scenario.n_steps // decimate + 1) * len(scenario.initial_state()) * 8


def simulate_batch(scenario, params, threads=1, trajectories=False, decimate=1, x0=None, simd=False):
    """Run the scenario's closed loop once per parameter record, in compiled code.

    params: a record array (N,) of exogen.PARAMS_DTYPE (start from
    np.repeat(scenario.params()[None], N) and change any field per run).
    threads: worker threads over chunks of runs (None: all cores); the GIL is
    released, and results do not depend on the thread count. trajectories:
    also keep every decimate-th state of every run, which costs
    trajectory_bytes(scenario, N, decimate). Each run's numbers equal
    simulate() with that run's parameters bit for bit. simd=True runs
    exogen._lanes.LANES runs side by side in SIMD lanes (vector sin/cos):
    several times faster, and equal to the scalar loop to rounding (the
    tests hold it to 1e-12), not bit for bit. Each run's disturbance starts
    at its own record's t_on (rounded to the step grid).
    """
    if not isinstance(scenario, Scenario):
        raise TypeError(f"simulate_batch() takes a Scenario, got {type(scenario).__name__}")
    if not scenario.full:
        raise ValueError(f"simulate_batch runs the full 2-DoF build (model_file = 'exo2'); model_file "
                         f"{scenario.model_file!r} runs in simulate()")
    params = np.ascontiguousarray(np.atleast_1d(params))
    if params.dtype != _core.PARAMS_DTYPE or params.ndim != 1 or len(params) == 0:
        raise ValueError("params must be a non-empty 1-d record array of exogen.PARAMS_DTYPE")
    threads = os.cpu_count() if threads is None else int(threads)
    if threads < 1:
        raise ValueError(f"threads must be >= 1, got {threads}")
    if decimate < 1:
        raise ValueError(f"decimate must be >= 1, got {decimate}")
    if scenario.data["interaction"]["delay"] == "exact":
        raise ValueError("simulate_batch runs the Taylor or no delay; interaction.delay = 'exact' runs in simulate()")
    n = len(params)
    x = np.ascontiguousarray(initial_states(scenario, params) if x0 is None else np.array(x0, dtype=float))
    met = np.zeros((n, 12))
    t_bad = np.full(n, np.nan)
    samples = scenario.n_steps // decimate + 1
    traj = np.empty((n, samples, x.shape[1])) if trajectories else None
    k_on = np.ascontiguousarray(np.rint(params["t_on"] / scenario.h), dtype=np.int_)
    if simd:
        flat = np.ascontiguousarray(params.view(np.float64).reshape(n, -1))
        ext = any(_core.extended(p) for p in params)     # one kernel family for the whole batch
        runner, first = (lambda *a: _lanes.run_lanes_chunk(*a, ext)), flat
        step = _lanes.LANES
    else:
        runner, first, step = _core.run_batch_chunk, params, 1
    args = (scenario.kernel_mode, scenario.model, first, x, scenario.h, scenario.n_steps, k_on, decimate, traj,
            met, t_bad)
    # chunk boundaries on whole groups of lanes, so that results do not depend on the thread count
    groups = -(-n // step)
    bounds = np.minimum(np.linspace(0, groups, min(threads, groups) + 1).astype(int) * step, n)
    if len(bounds) == 2:
        runner(*args, 0, n)
    else:
        with ThreadPoolExecutor(len(bounds) - 1) as pool:
            list(pool.map(lambda ab: runner(*args, ab[0], ab[1]), zip(bounds[:-1], bounds[1:])))
    n_all = scenario.n_steps + 1
    n_on = np.maximum(scenario.n_steps - k_on + 1, 1)[:, None]
    return BatchResult(final_state=x, iae=met[:, 0:2], ise=met[:, 2:4], rmse=np.sqrt(met[:, 4:6] / n_all),
                       iae_on=met[:, 6:8], ise_on=met[:, 8:10], rmse_on=np.sqrt(met[:, 10:12] / n_on),
                       t_diverged=t_bad, params=params,
                       t=np.arange(samples) * decimate * scenario.h if trajectories else None, states=traj)
