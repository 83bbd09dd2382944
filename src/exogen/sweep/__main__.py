"""python -m exogen.sweep SPEC.toml: run a sweep, print its summary, write DIR/NAME/.

Exit status: 0 done, 1 interrupted (the samples finished so far are written;
rerun with --resume), 2 bad input (nothing written).
"""
import argparse
import sys
from pathlib import Path

from .. import plot
from ..errors import ScenarioError
from . import METRICS, load_spec, read_rows, sweep, write

METRIC_PREFIXES = tuple(METRICS)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m exogen.sweep", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("spec", help="a sweep spec (.toml), e.g. scenarios/sweeps/mass-inertia-mc.toml")
    ap.add_argument("--out", default="results/sweeps", metavar="DIR", help="results folder (default results/sweeps)")
    ap.add_argument("--threads", type=int, default=None, help="batch threads (default: all cores)")
    ap.add_argument("--force", action="store_true", help="replace an existing DIR/NAME")
    ap.add_argument("--resume", action="store_true", help="keep the finished samples of DIR/NAME, run the rest")
    ap.add_argument("--plot", action="store_true", help="also write histograms (and a heatmap for 2-D grids)")
    ap.add_argument("--dask", metavar="ADDRESS", help="run chunks on a dask.distributed scheduler (exogen[dask])")
    ap.add_argument("--quiet", action="store_true", help="no progress bar or summary")
    args = ap.parse_args(argv)

    def fail(message):
        print(f"error: {message}", file=sys.stderr)
        return 2

    try:
        spec = load_spec(args.spec)
    except ScenarioError as e:
        return fail(str(e))
    if args.threads is not None and args.threads < 1:
        return fail(f"--threads must be >= 1, got {args.threads}")
    target = Path(args.out) / spec.name
    done = None
    if args.resume:
        if not (target / "samples.csv").exists():
            return fail(f"--resume: no {target / 'samples.csv'} to resume from")
        done = read_rows(target / "samples.csv")
    elif target.exists() and not args.force:
        return fail(f"{target} exists; pass --force to replace it or --resume to continue it")
    if args.plot and not plot.available():
        return fail(plot.INSTALL_HINT)
    if args.dask:
        try:
            import distributed  # noqa: F401
        except ImportError:
            return fail("--dask needs dask.distributed: pip install 'exogen[dask]'")
    result = sweep(spec, threads=args.threads, done=done, progress=not args.quiet, dask=args.dask)
    figs = plot.sweep_figures(result, spec) if args.plot else None
    write(target, spec, result, force=True, figures=figs)
    s = result.summary
    if not args.quiet:
        print(f"{spec.name}: {s['samples']} samples ({s['valid']} valid, {s['invalid']} invalid, "
              f"{s['diverged']} diverged) in {s['seconds']:.2f} s")
        for key in ("rmse_on1", "rmse_on2"):
            if key in s["percentiles"]:
                p = s["percentiles"][key]
                print(f"  tracking RMSE after t_on, joint {key[-1]}: p5 {p['p5']:.4g}  p50 {p['p50']:.4g}  "
                      f"p95 {p['p95']:.4g}  max {p['max']:.4g} rad")
        if "fraction_meeting_threshold" in s:
            print(f"  meeting RMSE <= {s['threshold']:g} rad on both joints: {100 * s['fraction_meeting_threshold']:.1f} %")
        if "worst" in s:
            w = s["worst"]
            inputs = ", ".join(f"{k} = {v:.4g}" for k, v in w.items()
                               if k not in ("sample", "error", "t_diverged") and not k.startswith(METRIC_PREFIXES))
            print(f"  worst case (sample {w['sample']}): {inputs}; RMSE after t_on "
                  f"{w['rmse_on1']:.4g} / {w['rmse_on2']:.4g} rad")
        print(f"wrote {target}/")
    if not result.complete:
        print(f"interrupted: {len(result.rows)} samples kept in {target}/; continue with "
              f"python -m exogen.sweep {args.spec} --out {args.out} --resume", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
