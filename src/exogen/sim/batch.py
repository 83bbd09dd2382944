"""N simulations with per-run parameters, in compiled code, on one or more threads (any model)."""
import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from . import schedule, stability
from .. import models
from ..models import lanes
from ..models.record import extended
from ..models.registry import native, shown
from ..results.metrics import MIN_SAMPLES, short_window
from ..scenario import desired
from ..scenario.file import Scenario
from ..scenario.params import validate_records

if TYPE_CHECKING:                  # the optional extras, for type checkers only
    import pandas

#: the batch's metrics of the tracking error (eq. 30-32), after t_on and over the whole run
METRICS = ("rmse_on", "iae_on", "ise_on", "rmse", "iae", "ise")


@dataclass
class BatchResult:
    """Per-run results of simulate_batch, arrays over N runs.

    final_state (N, k); tracking-error metrics over the whole run and over
    t >= t_on: iae, ise, rmse (N, J) and iae_on, ise_on, rmse_on (N, J);
    diverged (N,) and t_diverged (N,) (NaN where finite; a diverged run's
    metrics cover what it computed); t (samples,) and states (N, samples, k)
    when trajectories were asked for; params (N,) the records that ran;
    scenario the base Scenario.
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
    t: np.ndarray | None = None
    states: np.ndarray | None = None
    scenario: Scenario | None = None

    @property
    def diverged(self) -> np.ndarray:
        return np.isfinite(self.t_diverged)

    def metric_columns(self) -> dict:
        """{rmse_on1: (N,), ...}: each metric of METRICS per joint (1-based), as the sweep's rows name them."""
        return {f"{m}{j + 1}": getattr(self, m)[:, j] for m in METRICS for j in range(self.iae.shape[1])}

    def to_pandas(self, params: str = "varied") -> "pandas.DataFrame":
        """A pandas DataFrame, one row per run (index "run"): the parameter record's entries that differ
        between runs (params="all": every entry), the metrics (metric_columns), diverged, t_diverged and
        the final state (final_q1, ...); units in df.attrs["units"] (docs/results.md). Needs exogen[pandas]."""
        from ..results.tables import batch_frame
        return batch_frame(self, params)


def initial_states(scenario: Scenario, params: np.ndarray) -> np.ndarray:
    """Per-run closed-loop initial states: the DO's state from each run's own alpha and model."""
    return scenario.initial_state(np.asarray(params))


def trajectory_bytes(scenario: Scenario, n_runs: int, decimate: int = 1) -> int:
    """Memory the stored trajectories of a batch take: N x samples x states x 8 bytes."""
    return n_runs * (scenario.n_steps // decimate + 1) * len(scenario.initial_state()) * 8


def _check(scenario, params, threads, decimate, x0):
    """The batch's records, thread count and initial states, checked before anything is compiled."""
    if not isinstance(scenario, Scenario):
        raise TypeError(f"simulate_batch() takes a Scenario, got {type(scenario).__name__}")
    schedule.refuse(scenario, "simulate_batch")
    if scenario.data["interaction"]["delay"] == "exact" and not scenario.sampled:
        raise ValueError("simulate_batch runs the Taylor or no delay; interaction.delay = 'exact' runs in simulate()")
    params = np.ascontiguousarray(np.atleast_1d(params))
    dt = models.params_dtype(scenario.model_file)
    if params.dtype != dt or params.ndim != 1 or len(params) == 0:
        raise ValueError(f"params must be a non-empty 1-d record array of exogen.model({scenario.model_file!r})"
                         f".dtype, got {params.dtype} with shape {params.shape}")
    validate_records(scenario, params)
    stability.check(scenario)
    threads = os.cpu_count() if threads is None else threads
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or threads < 1:
        raise ValueError(f"threads must be a whole number >= 1, got {shown(threads)}")
    if isinstance(decimate, bool) or not isinstance(decimate, (int, np.integer)) or decimate < 1:
        raise ValueError(f"decimate must be a whole number >= 1, got {shown(decimate)}")
    n_state = 2 * scenario.n_joints if scenario.sampled else len(scenario.initial_state())
    try:
        x = (np.tile(np.asarray(scenario.data["initial"]["x"], dtype=float), (len(params), 1)) if scenario.sampled
             else initial_states(scenario, params)) if x0 is None else np.array(x0, dtype=float)
    except (TypeError, ValueError, OverflowError):
        raise ValueError(f"x0 must be numbers, shape ({len(params)}, {n_state}) (one initial state per run)") from None
    if x.shape != (len(params), n_state) or not np.all(np.isfinite(x)):
        raise ValueError(f"x0 must be finite with shape ({len(params)}, {n_state}) (one initial state per run), "
                         f"got {x.shape}")
    return params, int(min(threads, 1024)), int(min(decimate, scenario.n_steps + 1)), np.ascontiguousarray(x)


def simulate_batch(scenario: Scenario, params: np.ndarray, threads: int | None = 1, trajectories: bool = False,
                   decimate: int = 1, x0: ArrayLike | None = None, simd: bool = False) -> BatchResult:
    """Run the scenario's closed loop once per parameter record, in compiled code.

    params: a record array (N,) of exogen.model(model_file).dtype (start from
    np.repeat(scenario.params()[None], N) and change any field per run);
    every record is validated as a scenario's would be. threads: worker
    threads over chunks of runs (None: all cores); the GIL is released, and
    results do not depend on the thread count. trajectories: also keep every
    decimate-th state of every run, which costs trajectory_bytes(scenario, N,
    decimate). Each run's numbers equal simulate() with that run's parameters
    bit for bit. simd=True runs LANES runs side by side in SIMD lanes
    (vector sin/cos), built for the CPU target that exogen.models.lanes picks:
    several times faster, and equal to the scalar loop to rounding (the
    tests hold it to 1e-12), not bit for bit. Each run's
    disturbance starts at its own record's t_on (rounded to the step grid), within [0, duration], or never
    for t_on = +inf (its metric window t >= t_on is then empty: NaN, with a ShortWindowWarning). A sampled-data
    scenario (controller.rate_hz, state feedback) runs each record in simulate()'s loop (_sampled).
    """
    params, threads, decimate, x = _check(scenario, params, threads, decimate, x0)
    if scenario.sampled:
        return _sampled(scenario, params, threads, trajectories, decimate, x)
    m = models.model(scenario.model_file)
    n, J = len(params), m.n
    met, t_bad = np.zeros((n, 6 * J)), np.full(n, np.nan)
    samples = scenario.n_steps // decimate + 1
    traj = np.empty((n, samples, x.shape[1])) if trajectories else None
    # t_on >= 0 (validate_records); from after the end (+inf: never) the sample past the last step, no cast overflow
    k_on = np.ascontiguousarray(np.minimum(np.rint(params["t_on"] / scenario.h), scenario.n_steps + 1), dtype=np.int_)
    states = m.states(scenario.kernel_mode)
    q_index = np.array([states.index(f"q{i + 1}") for i in range(J)], dtype=np.intc)
    if simd:
        flat = np.ascontiguousarray(params.view(np.float64).reshape(n, -1))
        ext = bool(extended(params).any())            # one kernel family for the whole batch
        angles = np.array(m.meta["angles"][scenario.kernel_mode], dtype=np.intc)
        kernels = lanes.module()
        args: tuple = (m.lane_kernels(kernels, lanes.target()), m.lane_index(scenario.kernel_mode, scenario.model, ext), flat, x, scenario.h,
                       scenario.n_steps, k_on, decimate, traj, met, t_bad, angles, q_index,
                       desired.from_scenario(scenario).native(params.dtype, kernels))
        runner, step = kernels.run_lanes_chunk, kernels.LANES
    else:
        use_ext = np.ascontiguousarray(extended(params), dtype=np.uint8)
        qd_index = np.array([m.outputs.index(f"q{i + 1}d") for i in range(J)], dtype=np.intc)
        spec = native().Batch(m.kernels, m.loop_index(scenario.kernel_mode, scenario.model, False),
                              m.loop_index(scenario.kernel_mode, scenario.model, True),
                              models.check_record(scenario.model_file, params, n), use_extended=use_ext,
                              h=scenario.h, n_steps=scenario.n_steps, k_on=k_on, decimate=decimate,
                              n_out=len(m.outputs), q_index=q_index, qd_index=qd_index,
                              reference=desired.from_scenario(scenario).native(params.dtype))
        args = (spec, x, traj, met, t_bad)
        runner, step = native().run_batch_chunk, 1
    # chunk boundaries on whole groups of lanes, so that results do not depend on the thread count
    groups = -(-n // step)
    bounds = np.minimum(np.linspace(0, groups, min(threads, groups) + 1).astype(int) * step, n)
    if len(bounds) == 2:
        runner(*args, 0, n)
    else:
        with ThreadPoolExecutor(len(bounds) - 1) as pool:
            list(pool.map(lambda ab: runner(*args, int(ab[0]), int(ab[1])), zip(bounds[:-1], bounds[1:])))
    return BatchResult(final_state=x, **_metrics(met, J, scenario.n_steps, k_on), t_diverged=t_bad, params=params,
                       t=np.arange(samples) * decimate * scenario.h if trajectories else None, states=traj,
                       scenario=scenario)


def _sampled(scenario, params, threads, trajectories, decimate, x):
    """simulate_batch of a sampled-data scenario (controller.rate_hz, state feedback): run i is simulate()'s
    loop on record i (its plant, reference, observers and law; the driven plant from x[i]), on `threads`
    threads; the metrics from every step, as the compiled batch's. x: (N, 2 n) plant states, final_state the
    driven plant's [x, u]."""
    from .simulate import Loop
    sc, J, n = scenario, scenario.n_joints, len(params)
    loops = [Loop(sc, params=p) for p in params]
    k_on = np.ascontiguousarray(np.minimum(np.rint(params["t_on"] / sc.h), sc.n_steps + 1), dtype=np.int_)

    def one(i):
        lp = loops[i]
        x0 = np.concatenate([x[i], np.zeros(J)])
        return native().run(lp.spec(x0, k_on[i], lp.sampler.fresh()), sc.n_steps, 1)
    with ThreadPoolExecutor(max(1, min(threads, n))) as pool:
        runs = list(pool.map(one, range(n)))
    m = loops[0].model
    qi, qdi = m.view(m.states("driven"), "q{i}"), m.view(m.outputs, "q{i}d")
    met, t_bad = np.zeros((n, 6 * J)), np.full(n, np.nan)
    final = np.empty((n, 3 * J))
    samples = sc.n_steps // decimate + 1
    traj = np.empty((n, samples, 3 * J)) if trajectories else None
    for i, (t, states, outputs, _, bad) in enumerate(runs):
        e = states[:, qi] - outputs[:, qdi]
        on = t >= k_on[i] * sc.h - 0.5 * sc.h
        for at, rows in ((0, slice(None)), (3 * J, on)):
            if len(t[rows]):                 # the sums of eq. (30)-(32) over the window (_metrics divides)
                iae, ise, rmse = native().indices(np.ascontiguousarray(t[rows]), np.ascontiguousarray(e[rows]))
                met[i, at:at + 3 * J] = np.concatenate([iae, ise, rmse**2 * len(t[rows])])
        final[i] = states[-1] if bad is None else bad[1]
        t_bad[i] = np.nan if bad is None else bad[0]
        if traj is not None:
            traj[i, :len(states[::decimate])] = states[::decimate]
            traj[i, len(states[::decimate]):] = np.nan
    return BatchResult(final_state=final, **_metrics(met, J, sc.n_steps, k_on), t_diverged=t_bad, params=params,
                       t=np.arange(samples) * decimate * sc.h if trajectories else None, states=traj, scenario=sc)


def _metrics(met, J, n_steps, k_on):
    """The six metrics of METRICS from the compiled loops' sums (N, 6 J); each run's window t >= t_on from
    its sample k_on on: NaN where it has fewer than metrics.MIN_SAMPLES samples (warned once)."""
    n_on = np.maximum(n_steps - k_on + 1, 0)
    out = {"iae": met[:, 0:J], "ise": met[:, J:2 * J], "rmse": np.sqrt(met[:, 2 * J:3 * J] / (n_steps + 1)),
           "iae_on": met[:, 3 * J:4 * J], "ise_on": met[:, 4 * J:5 * J],
           "rmse_on": np.sqrt(met[:, 5 * J:6 * J] / np.maximum(n_on, 1)[:, None])}
    short = n_on < MIN_SAMPLES
    if short.any():
        short_window(int(n_on[short].max()), f"the window t >= t_on of {short.sum()} of {len(n_on)} runs")
        for key in ("iae_on", "ise_on", "rmse_on"):
            out[key][short] = np.nan
    return out
