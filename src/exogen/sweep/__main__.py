"""python -m exogen.sweep SPEC.toml: run a sweep, print its summary, write DIR/NAME/.

Exit status: 0 done, 1 interrupted (the samples finished so far are written;
rerun with --resume), 2 bad input (nothing written), 130 interrupted outside
the sweep's loop (nothing written).
"""
import argparse
import sys
from pathlib import Path

from .. import lanes, plot
from ..errors import ScenarioError, UsageError
from ..folders import check_target
from ..safety import Parser, check_memory, fail, guard
from . import METRICS, load_spec, n_samples, sweep, sweep_bytes, write

METRIC_PREFIXES = tuple(METRICS)


def parser():
    ap = Parser(prog="python -m exogen.sweep", description=__doc__,
                formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("spec", help="a sweep spec (.toml), e.g. scenarios/sweeps/mass-inertia-mc.toml")
    ap.add_argument("--out", default="results/sweeps", metavar="DIR", help="results folder (default results/sweeps)")
    ap.add_argument("--threads", type=int, default=None, help="batch threads (default: all cores)")
    ap.add_argument("--force", action="store_true", help="replace an existing DIR/NAME (one exogen wrote)")
    ap.add_argument("--resume", action="store_true", help="keep the finished samples of DIR/NAME, run the rest")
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


def _prepare(args):
    """(spec, target, done rows, client): everything checked before the first sample runs."""
    from .resume import load_done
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
    done = None
    if args.resume:
        if not target.exists():
            raise UsageError(f"--resume: no {target} to resume from")
        done = load_done(target, spec)
    client = None
    if args.dask:
        from .cluster import connect
        client = connect(args.dask, args.dask_timeout)
    return spec, target, done, client


def _main(argv):
    args = parser().parse_args(argv)
    try:
        spec, target, done, client = _prepare(args)
    except (ScenarioError, UsageError) as e:
        return fail(str(e))
    try:
        result = sweep(spec, threads=args.threads, done=done, progress=not args.quiet, dask=client)
    finally:
        if client is not None:
            client.close()
    figs = plot.sweep_figures(result, spec) if args.plot else None
    try:
        write(target, spec, result, force=args.force or args.resume, figures=figs, fig_format=args.format)
    except UsageError as e:
        return fail(str(e))
    return _report(args, spec, target, result)


def _inputs(row):
    """A sample's drawn inputs, for one line: parameters.m[0] = 3.1, ..."""
    return ", ".join(f"{k} = {v:.4g}" for k, v in row.items()
                     if k not in ("sample", "status", "error", "t_diverged") and not k.startswith(METRIC_PREFIXES))


def _rmse_on(spec, row):
    return " / ".join(f"{row[f'rmse_on{j}']:.4g}" for j in range(1, spec.base.n_joints + 1)) + " rad"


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
