"""Monte Carlo and grid sweeps over scenario keys, run in the compiled batch (issue: beyond the paper).

A sweep spec (TOML) names a base scenario, overrides on it, and the keys to
vary, each with a distribution:

    base = "hgo-do-fb"                 # a scenario name or path
    set = ["simulation.duration=20.0"] # overrides on the base (optional)
    samples = 1000                     # random draws (per grid point, when there is a grid)
    seed = 1
    threshold = 0.02                   # tracking RMSE after t_on [rad] a run must meet
    design = "lhs"                     # random (default) | lhs | sobol | halton (exogen[sweep]; designs.py)
    sensitivity = false                # true: Saltelli's design, Sobol indices S1, ST of the metrics

    [[vary]]
    key = "parameters.m"               # a per-joint key varies per joint
    dist = "uniform"                   # uniform (low, high) | normal (mean, std) | grid (values)
    scale = "relative"                 # relative: a factor on the base value; absolute: the value
    low = 0.8
    high = 1.2

Every sample is a validated Scenario (so a sample with, say, d > l is
reported as invalid, not run); the valid ones run in simulate_batch on all
cores by default. A base that the batch cannot run (the sampled-data
controller, controller.rate_hz, or exact delays) runs sample by sample through
simulate(), and then any numeric key may vary, the sensor's included.
"""
import copy
import csv
import dataclasses
import hashlib
import itertools
import json
import math
import os
import time
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from . import designs
from ..errors import ScenarioError, SimulationDiverged
from ..models.record import friction_defaults
from ..names import entry, legacy_entry
from ..results.metrics import indices, worst_rmse_on
from ..results.output import atomic_dir
from ..results.plot import save
from ..safety import huge_int, is_path, name_problem, read_named, strict_json
from ..scenario.file import check_t_on, load_scenario, scenario_dir
from ..scenario.schema import SCHEMA
from ..sim import stability
from ..sim.batch import METRICS, simulate_batch
from ..sim.simulate import simulate
from .designs import DESIGNS

SPEC_KEYS = {"base", "set", "samples", "seed", "threshold", "vary", "name", "description", "design", "sensitivity"}
VARY_KEYS = {"key", "dist", "scale", "low", "high", "mean", "std", "values"}
#: keys that a batch cannot vary: all runs of a batch share the loop, step and duration
FIXED = {"mode", "model", "gains", "name", "description", "simulation.h", "simulation.duration",
         "controller.rate_hz", "controller.discretization", "controller.precision", "interaction.delay",
         "sensor.quantization_rad", "sensor.noise_std_rad", "sensor.seed"}
#: numeric keys a batch cannot vary but a sample-by-sample sweep can
PER_SAMPLE_OK = {"simulation.h", "simulation.duration", "controller.rate_hz", "sensor.quantization_rad",
                 "sensor.noise_std_rad", "sensor.seed"}


def batchable(scenario):
    """Can simulate_batch run the scenario (no sampled-data controller, no exact delays)?"""
    return not scenario.sampled and scenario.data["interaction"]["delay"] != "exact"


def _metric_row(result):
    """The sweep's metrics of one simulate() Result: tracking IAE, ISE, RMSE, whole and after t_on."""
    t, e = result.t, result.error
    on = t >= result.scenario.t_on
    whole, after = indices(t, e), indices(t[on], e[on]) if on.any() else indices(t[:1], e[:1])
    row = {}
    for name, ix in (("", whole), ("_on", after)):
        for m in ("rmse", "iae", "ise"):
            row.update({f"{m}{name}{j + 1}": float(v) for j, v in enumerate(ix[m])})
    return row


@dataclass
class Vary:
    """One varied key and its distribution."""

    key: str
    dist: str
    scale: str = "relative"
    low: float | None = None
    high: float | None = None
    mean: float | None = None
    std: float | None = None
    values: list | None = None


@dataclass
class Spec:
    name: str
    base: object
    vary: list
    samples: int = 1
    seed: int = 0
    threshold: float | None = None
    overrides: list = field(default_factory=list)
    design: str = "random"
    sensitivity: bool = False


def _fail(source, key, message):
    raise ScenarioError(f"{source}: {key}: {message}")


def _number(source, key, v, positive=False):
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        _fail(source, key, f"expected a finite number, got {v!r}")
    if positive and v <= 0:
        _fail(source, key, f"must be > 0, got {v!r}")
    return float(v)


def parse_spec(doc, source="<spec>", folder=None):
    """Validate a sweep document (as tomllib gives) into a Spec; ScenarioError on anything wrong.

    folder: the spec file's folder, where a relative path in `base` is looked up first.
    """
    if not isinstance(doc, dict):
        _fail(source, "(document)", "expected a table of keys")
    if huge_int(doc):
        _fail(source, huge_int(doc), "integer too large for a float; allowed: finite numbers")
    for key in doc:
        if key not in SPEC_KEYS:
            _fail(source, key, f"unknown key; allowed: {', '.join(sorted(SPEC_KEYS))}")
    if "base" not in doc or not isinstance(doc["base"], str):
        _fail(source, "base", "missing: the base scenario's name or path")
    samples = doc.get("samples", 1)
    if isinstance(samples, bool) or not isinstance(samples, int) or samples <= 0:
        _fail(source, "samples", f"must be a whole number > 0, got {samples!r}")
    seed = doc.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        _fail(source, "seed", f"must be a whole number >= 0, got {seed!r}")
    threshold = doc.get("threshold")
    if threshold is not None:
        threshold = _number(source, "threshold", threshold, positive=True)
    overrides = doc.get("set", [])
    if not isinstance(overrides, list) or not all(isinstance(s, str) for s in overrides):
        _fail(source, "set", "expected a list of 'section.key=value' strings")
    vary_docs = doc.get("vary", [])
    if not isinstance(vary_docs, list) or not vary_docs:
        _fail(source, "vary", "expected one or more [[vary]] tables")
    valid_keys = [f"{s}.{k}" for s, f in SCHEMA.items() if isinstance(f, dict) for k in f]
    vary = []
    for i, v in enumerate(vary_docs):
        where = f"vary[{i}]"
        if not isinstance(v, dict):
            _fail(source, where, "expected a table")
        for k in v:
            if k not in VARY_KEYS:
                _fail(source, f"{where}.{k}", f"unknown key; allowed: {', '.join(sorted(VARY_KEYS))}")
        key = v.get("key")
        if key not in valid_keys:
            _fail(source, f"{where}.key", f"{key!r} is not a scenario key (e.g. parameters.m, controller.alpha)")
        if key in FIXED and key not in PER_SAMPLE_OK:
            _fail(source, f"{where}.key", f"{key} cannot vary within a batch (all runs share it)")
        if SCHEMA[key.split(".")[0]][key.split(".")[1]].kind not in ("number", "joints", "vector", "matrix"):
            _fail(source, f"{where}.key", f"{key} is not numeric")
        dist = v.get("dist")
        scale = v.get("scale", "relative")
        if scale not in ("relative", "absolute"):
            _fail(source, f"{where}.scale", f"{scale!r} is not allowed; allowed: 'relative', 'absolute'")
        if dist == "uniform":
            low, high = (_number(source, f"{where}.{k}", v.get(k)) for k in ("low", "high"))
            if not low < high:
                _fail(source, where, f"empty distribution: low = {low:g} must be < high = {high:g}")
            vary.append(Vary(key, dist, scale, low=low, high=high))
        elif dist == "normal":
            mean = _number(source, f"{where}.mean", v.get("mean", 1.0 if scale == "relative" else None))
            std = _number(source, f"{where}.std", v.get("std"), positive=True)
            vary.append(Vary(key, dist, scale, mean=mean, std=std))
        elif dist == "grid":
            values = v.get("values")
            if not isinstance(values, list) or not values:
                _fail(source, f"{where}.values", "empty distribution: a grid needs a non-empty list of values")
            vary.append(Vary(key, dist, scale, values=[_number(source, f"{where}.values", x) for x in values]))
        else:
            _fail(source, f"{where}.dist", f"{dist!r} is not allowed; allowed: 'uniform', 'normal', 'grid'")
    base = load_scenario(_base_ref(doc["base"], folder), overrides)
    if batchable(base):
        for v in vary:
            if v.key in FIXED:
                _fail(source, "vary", f"{v.key} cannot vary within a batch (all runs share it); "
                                      f"a sampled-data base (controller.rate_hz) runs sample by sample")
            kind = base.data["reference"].get("kind", "sine")
            if kind != "sine" and v.key.startswith("reference."):
                _fail(source, "vary", f"{v.key} cannot vary within a batch: its runs share the {kind} reference "
                                      f"(docs/references.md); only a sine's amp, freq, offset vary per run")
    spec = Spec(name=_spec_name(doc, source), base=base, vary=vary, samples=samples, seed=seed,
                threshold=threshold, overrides=overrides, **_design(doc, source, vary, samples))
    _check_base(spec, source)
    return spec


def _design(doc, source, vary, samples):
    """{design, sensitivity} of a spec, checked: a quasi-random design or Saltelli's needs a uniform or normal
    key; Sobol points and Saltelli's base points come in powers of 2 (their balance); no grid with sensitivity."""
    design, sensitivity = doc.get("design", "random"), doc.get("sensitivity", False)
    if design not in DESIGNS:
        _fail(source, "design", f"{design!r} is not allowed; allowed: {', '.join(map(repr, DESIGNS))}")
    if not isinstance(sensitivity, bool):
        _fail(source, "sensitivity", f"expected true or false, got {sensitivity!r}")
    if (design != "random" or sensitivity) and all(v.dist == "grid" for v in vary):
        _fail(source, "design", "a design or sensitivity needs a key with dist = 'uniform' or 'normal'")
    if sensitivity and any(v.dist == "grid" for v in vary):
        _fail(source, "sensitivity", "cannot combine with a grid; vary every key as uniform or normal")
    if sensitivity and design not in ("random", "sobol"):
        _fail(source, "design", f"sensitivity = true runs Saltelli's Sobol design; {design!r} is not allowed with it")
    if (design == "sobol" or sensitivity) and samples & (samples - 1):
        _fail(source, "samples", f"{samples} is not a power of 2, which Sobol points need for their balance; "
                                 f"allowed e.g. {1 << (samples.bit_length() - 1)} or {1 << samples.bit_length()}")
    return {"design": "sobol" if sensitivity else design, "sensitivity": sensitivity}


def _spec_name(doc, source):
    """The sweep's name (its folder): `name`, else the spec file's stem; a safe file name."""
    name = doc.get("name", "sweep" if source.startswith("<") else Path(source).stem)
    if name_problem(name):
        _fail(source, "name", name_problem(name) + ("" if "name" in doc else " (from the spec's file name; set name)"))
    return name


def _check_base(spec, source):
    """The base's disturbance starts within the run, and every relative key has a base value to scale."""
    try:
        check_t_on(spec.base, spec.overrides)
        stability.check(spec.base, spec.overrides)
    except ScenarioError as e:
        _fail(source, "base", str(e))
    for i, v in enumerate(spec.vary):
        try:
            _base_value(spec, v)
        except ScenarioError:
            _fail(source, f"vary[{i}].scale", f"'relative' needs the base's value of {v.key}, and the base has "
                                              f"none; use scale = \"absolute\"")


def spec_dir():
    """The folder of the bundled sweep specs (scenarios/sweeps/ in the repository)."""
    return scenario_dir() / "sweeps"


def available_specs() -> list[str]:
    """Names of the bundled sweep specs."""
    return sorted(p.name[:-5] for p in spec_dir().iterdir() if p.name.endswith(".toml"))


def _read_spec(name_or_path):
    """(source, text, folder) of a spec: a path (a .toml suffix or a path separator) or a bundled name."""
    return read_named(name_or_path, spec_dir(), "sweep spec", "scenarios/sweeps", available_specs())


def load_spec(name_or_path: str | os.PathLike[str]) -> Spec:
    """Read and validate a sweep spec, a bundled one by name or a file; ScenarioError (one line) on
    anything wrong."""
    source, text, folder = _read_spec(name_or_path)
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise ScenarioError(f"{source}: not valid TOML: {e}") from None
    return parse_spec(doc, source, folder)


def _base_ref(base, folder):
    """The base scenario to load: a name as it is; a relative path beside the spec when a file is there
    (else as given, from the working folder)."""
    if folder is None or not is_path(base) or os.path.isabs(base):
        return base
    beside = os.path.join(folder, base)
    return beside if os.path.isfile(beside) else base


def n_samples(spec):
    """How many samples the spec draws: samples x the grid points; with sensitivity, samples x (D + 2)."""
    if spec.sensitivity:
        return spec.samples * (len(entries(spec)) + 2)
    return spec.samples * math.prod(len(v.values) for v in spec.vary if v.dist == "grid")


def sweep_bytes(spec):
    """Memory a sweep takes about: per sample its drawn inputs and its row (measured: ~3 kB with 17
    columns), and one stored trajectory when the base runs sample by sample."""
    inputs = sum(int(np.size(_base_value(spec, v))) for v in spec.vary)
    per_sample = 1300 + 250 * inputs + 150 * (len(METRICS) * 2 + 2)
    one_run = 0 if batchable(spec.base) else 2 * 8 * (spec.base.n_steps + 1) * 40
    return n_samples(spec) * per_sample + one_run


def spec_hash(spec):
    """SHA-256 of what decides the samples: the resolved base, the distributions, samples and seed."""
    doc = {"base": spec.base.to_toml(), "vary": [dataclasses.asdict(v) for v in spec.vary],
           "samples": spec.samples, "seed": spec.seed}
    if spec.design != "random" or spec.sensitivity:          # a random sweep's hash is exogen 0.2's (--resume)
        doc.update(design=spec.design, sensitivity=spec.sensitivity)
    return hashlib.sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest()


def _base_value(spec, v):
    """The base scenario's value of v.key: a plant key falls back to [parameters] or the friction
    defaults; with scale = "absolute" a key the base lacks takes its shape from the schema."""
    section, sub = v.key.split(".")
    data = spec.base.data
    if sub in data.get(section, {}):
        return data[section][sub]
    friction = friction_defaults(spec.base.n_joints)
    if section == "plant" and (sub in spec.base.parameters or sub in friction):
        return spec.base.parameters.get(sub, friction.get(sub))
    if v.scale == "absolute":
        f, n = SCHEMA[section][sub], spec.base.n_joints
        return {"number": 0.0, "matrix": [[0.0, 0.0] for _ in range(n)]}.get(f.kind, [0.0] * f.size * n)
    raise ScenarioError(f"sweep: {v.key}: the base scenario has no value to scale; use scale = \"absolute\"")


def draws(spec):
    """The sample inputs: [{key: value}] in sample order, deterministic for the spec's seed: numpy's draws
    (design "random"), or a design's points (designs.py), per grid point."""
    grids = [v for v in spec.vary if v.dist == "grid"]
    points = list(itertools.product(*(v.values for v in grids))) or [()]
    fixed = [{v.key: _apply(v, _base_value(spec, v), lambda shape, x=x: np.full(shape, x))
              for v, x in zip(grids, point)} for point in points]
    if spec.design == "random":
        return _random_draws(spec, fixed)
    names = entries(spec)
    if spec.sensitivity:
        u = designs.saltelli_points(spec.samples, names, spec.seed)
    else:
        u = designs.unit_points(spec.design, spec.samples, len(names), spec.seed)
    out = []
    for sample in fixed:
        for row in u:
            at, drawn = 0, copy.deepcopy(sample)
            for v in (v for v in spec.vary if v.dist != "grid"):
                base = _base_value(spec, v)
                k = int(np.size(base))
                part = row[at:at + k]
                drawn[v.key] = _apply(v, base, lambda shape, v=v, part=part: designs.to_value(
                    v.dist, part.reshape(shape), v.low, v.high, v.mean, v.std))
                at += k
            out.append(drawn)
    return out


def _random_draws(spec, fixed):
    """numpy's seeded draws (design "random"), the keys in spec order per sample, samples per grid point."""
    rng = np.random.default_rng(spec.seed)
    randoms = [v for v in spec.vary if v.dist != "grid"]
    out = []
    for grid_values in fixed:
        for _ in range(spec.samples):
            sample = copy.deepcopy(grid_values)
            for v in randoms:
                if v.dist == "uniform":
                    gen = lambda shape, v=v: rng.uniform(v.low, v.high, shape)   # noqa: E731
                else:
                    gen = lambda shape, v=v: rng.normal(v.mean, v.std, shape)    # noqa: E731
                sample[v.key] = _apply(v, _base_value(spec, v), gen)
            out.append(sample)
    return out


def entries(spec):
    """The names of the drawn (non-grid) entries, in a design point's coordinate order: plant.m1, plant.m2, ..."""
    out = []
    for v in spec.vary:
        if v.dist != "grid":
            out += list(_flat(v.key, _base_value(spec, v)))
    return out


def _apply(v, base, gen):
    """A drawn value: per element of the base value, relative (factor) or absolute."""
    b = np.asarray(base, dtype=float)
    x = gen(b.shape)
    value = b * x if v.scale == "relative" else x
    return value.tolist() if b.shape else float(value)


def _flat(key, value):
    """CSV columns of one input, by joint from 1 (exogen.names.entry): parameters.m -> parameters.m1,
    parameters.m2; interaction.k -> interaction.k1_x, ..."""
    a = np.asarray(value, dtype=float)
    return {entry(key, idx): float(a[idx]) for idx in np.ndindex(a.shape)}


@dataclass
class SweepResult:
    """Per-sample inputs and metrics (rows), the summary, and whether every sample ran."""

    rows: list
    summary: dict
    complete: bool


def _summary(spec, rows, elapsed):
    """Counts, percentiles over the runs that finished, the worst case and the threshold's share.

    A diverged run is worse than any that finished: "worst" is then the run that diverged first (its
    status and t_diverged say so), and "worst_finished" the worst of those that finished.
    """
    ok = [r for r in rows if r["status"] == "ok"]
    diverged = [r for r in rows if r["status"] == "diverged"]
    out = {"name": spec.name, "base": spec.base.name, "samples": len(rows), "valid": len(ok),
           "invalid": sum(r["status"] == "invalid" for r in rows), "diverged": len(diverged), "seconds": elapsed,
           "percentiles": {}}
    for m in METRICS:
        for j in range(1, spec.base.n_joints + 1):
            col = np.array([r[f"{m}{j}"] for r in ok])
            if len(col):
                out["percentiles"][f"{m}{j}"] = dict(zip(("p5", "p50", "p95", "max"),
                                                         np.percentile(col, [5, 50, 95, 100]).tolist()))
    finished = max(ok, key=lambda r: worst_rmse_on(spec, r)) if ok else None
    if diverged:
        out["worst"] = dict(min(diverged, key=lambda r: (r["t_diverged"], r["sample"])))
        if finished is not None:
            out["worst_finished"] = dict(finished)
    elif finished is not None:
        out["worst"] = dict(finished)
    if spec.threshold is not None and rows:
        meets = [r for r in ok if worst_rmse_on(spec, r) <= spec.threshold]
        out["threshold"] = spec.threshold
        out["fraction_meeting_threshold"] = len(meets) / len(rows)
    if spec.sensitivity:
        out["sensitivity"] = sensitivity(spec, rows)
    return out


def sensitivity(spec, rows):
    """Sobol indices of each metric (rmse_on1, ...) over the drawn entries (designs.indices), or a "note"
    when some sample did not run or finish (the estimators need every run of Saltelli's design)."""
    names = entries(spec)
    bad = n_samples(spec) - sum(r["status"] == "ok" for r in rows)
    about = {"method": "Saltelli 2010 S1, Jansen 1999 ST (SALib), 95 % bootstrap half-widths", "inputs": names}
    if bad:
        return {**about, "note": f"{bad} of {n_samples(spec)} samples did not run or finish: no indices"}
    ordered = sorted(rows, key=lambda r: r["sample"])
    return {**about, "metrics": {f"{m}{j}": designs.indices([r[f"{m}{j}"] for r in ordered], names, spec.seed)
                                 for m in METRICS for j in range(1, spec.base.n_joints + 1)}}


def run_chunk(base, ids, inputs, threads=1, simd=True):
    """Rows of samples ids (with their inputs) on the base scenario: validated, then one batch.

    A pure function of its arguments, so that a dask worker computes what a
    local run computes.
    """
    scs, rows = {}, {}
    for i, sample in zip(ids, inputs):
        row = {"sample": i}
        for key, value in sample.items():
            row.update(_flat(key, value))
        try:
            sc = base.replace(_nest(sample))
            check_t_on(sc, _nest(sample))
            scs[i], row["status"] = sc, "ok"          # an invalid sample is not run
        except ScenarioError as e:
            row.update(status="invalid", error=str(e))
        rows[i] = row
    run_ids = [i for i in ids if i in scs]
    if run_ids and not batchable(base):
        for i in run_ids:
            try:
                rows[i].update(_metric_row(simulate(scs[i])))
            except SimulationDiverged as e:
                rows[i].update(_metric_row(e.result), status="diverged", t_diverged=float(e.t))
    elif run_ids:
        params = np.concatenate([scs[i].params()[None] for i in run_ids])
        x0 = np.stack([scs[i].initial_state() for i in run_ids])
        b = simulate_batch(base, params, threads=threads, x0=x0, simd=simd)
        metrics = b.metric_columns()
        for k, i in enumerate(run_ids):
            r = rows[i]
            r.update({name: float(v[k]) for name, v in metrics.items()})
            if b.diverged[k]:
                r.update(status="diverged", t_diverged=float(b.t_diverged[k]))
    return [rows[i] for i in ids]


def chunks(n, todo, size=None):
    """Fixed blocks of sample indices (their size depends on n only, or is given), restricted to todo."""
    size = size or max(64, min(4096, n // 20 + 1))
    todo = set(todo)
    out = []
    for lo in range(0, n, size):
        ids = [i for i in range(lo, min(lo + size, n)) if i in todo]
        if ids:
            out.append(ids)
    return out


def sweep(spec: "Spec | str | os.PathLike[str]", threads: int | None = None, done: list[dict] | None = None,
          progress: bool = False, simd: bool = True, dask: Any = None, checkpoint: Any = None) -> SweepResult:
    """Run a Spec (or a bundled spec's name, or a path to one): returns a SweepResult.

    threads: batch threads (None: all cores). done: rows already finished (to
    resume); they are kept and not run again. dask: a dask.distributed
    scheduler address or Client; chunks of samples then run on its workers,
    with the same results as locally. checkpoint: an
    exogen.sweep.checkpoint.Checkpoint that gets each finished chunk's rows
    (written atomically while the sweep runs). A KeyboardInterrupt returns
    what finished, with complete=False.
    """
    if not isinstance(spec, Spec):
        spec = load_spec(spec)
    inputs = draws(spec)
    rows = {r["sample"]: r for r in (done or [])}
    todo = [i for i in range(len(inputs)) if i not in rows]
    threads = os.cpu_count() if threads is None else threads
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=len(inputs), initial=len(rows), unit="run", desc=spec.name)
    start = time.perf_counter()
    complete = True
    client = None
    try:
        if dask is None:
            for ids in chunks(len(inputs), todo):
                _finished(run_chunk(spec.base, ids, [inputs[i] for i in ids], threads, simd), rows, bar,
                          checkpoint)
        else:
            client = _client(dask)
            _run_on(client, spec, inputs, todo, simd, rows, bar, checkpoint)
    except KeyboardInterrupt:
        complete = False
    finally:
        if bar is not None:
            bar.close()
        if client is not None and client is not dask:
            client.close()
    ordered = [rows[i] for i in sorted(rows)]
    return SweepResult(ordered, _summary(spec, ordered, time.perf_counter() - start),
                       complete and len(ordered) == len(inputs))


def _finished(chunk_rows, rows, bar, checkpoint):
    """A chunk is done: its rows join rows, the checkpoint and the progress bar."""
    rows.update((r["sample"], r) for r in chunk_rows)
    if checkpoint is not None:
        checkpoint.save(chunk_rows)
    if bar is not None:
        bar.update(len(chunk_rows))


def _client(dask):
    """A checked Client: the given one, or one connected to an address (cluster.connect)."""
    from . import cluster
    if isinstance(dask, str):
        return cluster.connect(dask)
    cluster.check_workers(dask)
    return dask


def _run_on(client, spec, inputs, todo, simd, rows, bar, checkpoint=None):
    """Run the todo samples on a dask cluster in chunks sized by its worker threads, into rows."""
    from distributed import as_completed

    from ..models import lanes
    from . import cluster
    size = cluster.chunk_size(len(inputs), cluster.cores(client), lanes.module().LANES)
    futures = [client.submit(run_chunk, spec.base, ids, [inputs[i] for i in ids], 1, simd, pure=False)
               for ids in chunks(len(inputs), todo, size)]
    try:
        for fut in as_completed(futures):
            _finished(fut.result(), rows, bar, checkpoint)
    except KeyboardInterrupt:
        client.cancel(futures)
        raise


def _nest(sample):
    out: dict = {}
    for k, v in sample.items():
        section, sub = k.split(".")
        out.setdefault(section, {})[sub] = v
    return out


def columns(rows):
    cols = []
    for r in rows:
        for k in r:
            if k not in cols:
                cols.append(k)
    return cols


def write_csv(path, rows):
    """Rows as CSV (floats as repr, which read_rows gives back exactly), the columns in order of appearance."""
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns(rows), restval="")
        w.writeheader()
        for r in rows:
            w.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in r.items()})


def write(directory, spec, result, force=False, figures=None, fig_format="png"):
    """samples.csv (and samples.parquet with pyarrow), summary.json, spec inputs; atomically.

    The folder's manifest and summary.json carry spec_hash(spec), which --resume checks.
    """
    digest = spec_hash(spec)
    with atomic_dir(directory, force, kind="sweep", info={"spec_sha256": digest}) as tmp:
        write_csv(tmp / "samples.csv", result.rows)
        try:
            import pyarrow as pa
            import pyarrow.parquet as pq
        except ImportError:
            pass
        else:
            pq.write_table(pa.Table.from_pylist(result.rows), tmp / "samples.parquet")
        (tmp / "summary.json").write_text(strict_json({**result.summary, "complete": result.complete,
                                                       "spec_sha256": digest}))
        (tmp / "base_scenario.toml").write_text(spec.base.to_toml())
        save(figures, tmp, fig_format)


STATUSES = ("ok", "invalid", "diverged")


def read_rows(path):
    """Rows of an earlier samples.csv, to resume a sweep; ScenarioError naming the line if it is damaged."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            text = f.read()
    except UnicodeDecodeError as e:
        raise ScenarioError(f"{path}: not UTF-8 text ({e.reason} at byte {e.start}); cannot resume") from None
    except OSError as e:
        raise ScenarioError(f"{path}: cannot read it ({e.strerror or e}); cannot resume") from None
    if not text.endswith("\n"):
        raise ScenarioError(f"{path}: truncated (no line end at the end of the file); cannot resume")
    reader = csv.DictReader(text.splitlines(keepends=True))
    rows = []
    try:
        if not reader.fieldnames or not {"sample", "status"} <= set(reader.fieldnames):
            raise ValueError("the header lacks the sample and status columns")
        reader.fieldnames = [legacy_entry(k) for k in reader.fieldnames]    # exogen 0.2's plant.m[0]: plant.m1
        for r in reader:
            rows.append(_parse_row(r))
    except (ValueError, csv.Error) as e:
        raise ScenarioError(f"{path}: line {reader.line_num}: {e}; cannot resume") from None
    return rows


def _parse_row(r):
    if None in r or None in r.values():
        raise ValueError("wrong number of fields")
    row: dict[str, Any] = {}
    for k, v in r.items():
        if v == "":
            continue
        if k == "sample":
            row[k] = int(v)
        elif k in ("status", "error"):
            row[k] = v
        else:
            row[k] = float(v)
    if row.get("status") not in STATUSES:
        raise ValueError(f"status {row.get('status')!r}; allowed: {', '.join(STATUSES)}")
    if "sample" not in row:
        raise ValueError("no sample number")
    return row
