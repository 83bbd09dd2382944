"""python -m exogen.sweep SPEC: run a sweep, print its summary, write DIR/NAME/.

SPEC is a bundled spec's name (see --list) or a .toml path. While it runs,
finished chunks are checkpointed in DIR/.NAME.checkpoint/, and DIR/.NAME.lock
keeps a second sweep of DIR/NAME out.

Exit status: 0 done, 1 interrupted by SIGINT or SIGTERM (the samples finished
so far are written; rerun with --resume, which also continues a killed run
from its checkpoint), 2 bad input (nothing written), 130 interrupted outside
the sweep's loop (nothing written).
"""
import argparse
import contextlib
import sys
import tomllib
from pathlib import Path

from . import METRICS, available_specs, load_spec, n_samples, spec_dir, sweep, sweep_bytes, write
from ..errors import ScenarioError, UsageError
from ..folders import check_target
from ..models import lanes
from ..results import plot
from ..safety import Parser, check_memory, fail, guard
from .checkpoint import Checkpoint, WriterLock

METRIC_PREFIXES = tuple(METRICS)


def parser():
    ap = Parser(script="exogen-sweep", module="exogen.sweep", description=__doc__,
                formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("spec", nargs="?", help="a bundled sweep spec's name (see --list), e.g. mass-inertia-mc, "
                                            "or a path to a .toml file")
    ap.add_argument("--list", action="store_true", help="list the bundled sweep specs and exit")
    ap.add_argument("--out", default="results/sweeps", metavar="DIR", help="results folder (default results/sweeps)")
    ap.add_argument("--threads", type=int, default=None, help="batch threads (default: all cores)")
    ap.add_argument("--force", action="store_true", help="replace an existing DIR/NAME (one exogen wrote) and "
                                                         "its checkpoint")
    ap.add_argument("--resume", action="store_true", help="keep the finished samples of DIR/NAME and of its "
                                                          "checkpoint, run the rest")
    ap.add_argument("--plot", action="store_true", help="also write histograms (and a heatmap for 2-D grids)")
    ap.add_argument("--format", choices=plot.FORMATS, default="png",
                    help="file format of the figures with --plot: png, svg or pdf (default png), at 150 dpi")
    ap.add_argument("--dask", metavar="ADDRESS", help="run chunks on a dask.distributed scheduler (exogen[dask])")
    ap.add_argument("--dask-timeout", type=float, default=10.0, metavar="SECONDS",
                    help="give up on the scheduler and its workers after this long (default 10)")
    ap.add_argument("--quiet", action="store_true", help="no progress bar or summary")
    return ap


def main(argv=None):
    """The command line; exit status as the module says."""
    return guard(_main, argv)


def _describe(name):
    """A bundled spec's one line: its description, else its first comment line."""
    text = (spec_dir() / f"{name}.toml").read_text(encoding="utf-8")
    try:
        what = tomllib.loads(text).get("description")
    except tomllib.TOMLDecodeError as e:
        return f"(not valid TOML: {e})"
    comments = [ln.lstrip("#").strip() for ln in text.splitlines() if ln.startswith("#")]
    return what or (comments[0] if comments else "")


def _check(args):
    """(spec, target): the spec and the options, checked before anything is written."""
    spec = load_spec(args.spec)
    lanes.module()                  # the SIMD lanes' target: UsageError if EXOGEN_LANES names one not runnable
    if args.threads is not None and args.threads < 1:
        raise UsageError(f"--threads must be >= 1, got {args.threads}")
    if not args.dask_timeout > 0:
        raise UsageError(f"--dask-timeout must be > 0, got {args.dask_timeout}")
    if args.plot and not plot.available():
        raise UsageError(plot.INSTALL_HINT)
    check_memory(sweep_bytes(spec), f"{spec.name}: a sweep of {n_samples(spec):.4g} samples")
    target = Path(args.out) / spec.name
    check_target(target, "sweep", args.force, keep=args.resume)
    return spec, target


def _prepare(args, lock):
    """(spec, target, checkpoint, done rows, client): everything checked, and the lock taken, before the
    first sample runs."""
    from .resume import load_done
    spec, target = _check(args)
    lock.acquire(target)
    checkpoint = Checkpoint(target, spec)
    done = None
    if args.resume:
        done = load_done(target, spec, checkpoint)
    elif checkpoint.exists() and not args.force:
        raise UsageError(f"{checkpoint.folder}: a killed sweep of {spec.name} left its finished samples there; "
                         f"continue it with --resume, or pass --force to start over")
    client = None
    if args.dask:
        from .cluster import connect
        client = connect(args.dask, args.dask_timeout)
    if args.force and not args.resume:
        checkpoint.remove()
    return spec, target, checkpoint, done, client


def _main(argv):
    args = parser().parse_args(argv)
    if args.list:
        for name in available_specs():
            print(f"{name:18s} {_describe(name)}")
        return 0
    if not args.spec:
        return fail(f"a sweep spec is required: a bundled name ({', '.join(available_specs())}; see --list) "
                    f"or a .toml path")
    lock = WriterLock()
    try:
        try:
            spec, target, checkpoint, done, client = _prepare(args, lock)
        except (ScenarioError, UsageError) as e:
            return fail(str(e))
        return _run(args, spec, target, checkpoint, done, client)
    finally:
        lock.release()


def _run(args, spec, target, checkpoint, done, client):
    """Run the sweep (checkpointed), write its folder, then drop the checkpoint."""
    if done is not None and not args.quiet:
        print(f"{spec.name}: resuming: {len(done)} of {n_samples(spec)} samples kept, running the rest")
    try:
        result = sweep(spec, threads=args.threads, done=done, progress=not args.quiet, dask=client,
                       checkpoint=checkpoint)
    except UsageError as e:
        return fail(str(e))
    finally:
        if client is not None:
            client.close()
    figs = plot.sweep_figures(result, spec) if args.plot else None
    try:
        write(target, spec, result, force=args.force or args.resume, figures=figs, fig_format=args.format)
    except BaseException as e:
        with contextlib.suppress(UsageError):
            checkpoint.flush()              # what waited for the budget, kept for --resume
        if isinstance(e, UsageError):
            return fail(str(e))
        raise
    checkpoint.remove()
    return _report(args, spec, target, result)


def _inputs(row):
    """A sample's drawn inputs, for one line: parameters.m[0] = 3.1, ..."""
    return ", ".join(f"{k} = {v:.4g}" for k, v in row.items()
                     if k not in ("sample", "status", "error", "t_diverged") and not k.startswith(METRIC_PREFIXES))


def _rmse_on(spec, row):
    return " / ".join(f"{row[f'rmse_on{j}']:.4g}" for j in range(1, spec.base.n_joints + 1)) + " rad"


def _report_sensitivity(spec, sens):
    """The Sobol indices of the tracking RMSE after t_on per joint, one line each (summary.json has all)."""
    if sens is None:
        return
    if "note" in sens:
        print(f"  Sobol indices: {sens['note']}")
        return
    for j in range(1, spec.base.n_joints + 1):
        ix = sens["metrics"][f"rmse_on{j}"]
        print(f"  Sobol indices of the tracking RMSE after t_on, joint {j} (S1 / ST): "
              + ", ".join(f"{n} {ix['S1'][n]:.3f} / {ix['ST'][n]:.3f}" for n in sens["inputs"]))


def _report(args, spec, target, result):
    s = result.summary
    if not args.quiet:
        print(f"{spec.name}: {s['samples']} samples ({s['valid']} valid, {s['invalid']} invalid, "
              f"{s['diverged']} diverged) in {s['seconds']:.2f} s")
        for j in range(1, spec.base.n_joints + 1):
            if f"rmse_on{j}" in s["percentiles"]:
                p = s["percentiles"][f"rmse_on{j}"]
                print(f"  tracking RMSE after t_on, joint {j} ({s['valid']} finished runs): p5 {p['p5']:.4g}  "
                      f"p50 {p['p50']:.4g}  p95 {p['p95']:.4g}  max {p['max']:.4g} rad")
        _report_sensitivity(spec, s.get("sensitivity"))
        if "fraction_meeting_threshold" in s:
            print(f"  meeting RMSE <= {s['threshold']:g} rad on every joint (a diverged run does not): "
                  f"{100 * s['fraction_meeting_threshold']:.1f} %")
        w = s.get("worst")
        if w is not None and w["status"] == "diverged":
            print(f"  worst case: {s['diverged']} of {s['samples']} runs diverged, the first at t = "
                  f"{w['t_diverged']:.4g} s (sample {w['sample']}): {_inputs(w)}")
        if "worst_finished" in s:
            w = s["worst_finished"]
            print(f"  worst finished run (sample {w['sample']}): {_inputs(w)}; RMSE after t_on {_rmse_on(spec, w)}")
        elif w is not None and w["status"] == "ok":
            print(f"  worst case (sample {w['sample']}): {_inputs(w)}; RMSE after t_on {_rmse_on(spec, w)}")
        print(f"wrote {target}/")
    if not result.complete:
        print(f"interrupted: {len(result.rows)} samples kept in {target}/; continue with "
              f"python -m exogen.sweep {args.spec} --out {args.out} --resume", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
