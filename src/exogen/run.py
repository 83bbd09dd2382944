"""exogen-run SCENARIO (or python -m exogen.run): simulate a scenario, print its metrics, write its results.

Exit status: 0 done, 1 the simulation diverged (what it computed is written),
2 bad input (nothing written), 130 interrupted (nothing written).
"""
import argparse
import sys
import textwrap
from pathlib import Path

from .errors import ScenarioError, SimulationDiverged, UsageError
from .folders import check_target
from .results import output, plot
from .results.metrics import WIDTH, metrics, paper_scenario, table
from .safety import Parser, check_memory, fail as _fail, guard
from .scenario.file import available, check_t_on, load_scenario
from .sim import stability
from .sim.simulate import simulate


def parser():
    ap = Parser(script="exogen-run", module="exogen.run", description=__doc__,
                formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario", nargs="?", help="a name from scenarios/ (see --list) or a path to a .toml file")
    ap.add_argument("--list", action="store_true", help="list the bundled scenarios and exit")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="override a scenario value, e.g. --set controller.alpha=20 (repeatable)")
    ap.add_argument("--model", choices=("lagrangian", "paper"), help="model variant (overrides the scenario's)")
    ap.add_argument("--out", default="results", metavar="DIR", help="results folder (default: results/)")
    ap.add_argument("--plot", action="store_true", help="also write the figures (needs exogen[plot])")
    ap.add_argument("--format", choices=plot.FORMATS, default="png",
                    help="file format of the figures with --plot: png, svg or pdf (default png), at 150 dpi")
    ap.add_argument("--animate", action="store_true", help="also write a stick-figure animation of the run "
                    "(animation.gif with Pillow, else .mp4 with ffmpeg; needs exogen[plot])")
    ap.add_argument("--force", action="store_true", help="replace an existing DIR/SCENARIO")
    ap.add_argument("--quiet", action="store_true", help="print nothing but errors")
    return ap


def fail(message):
    return _fail(message)


def main(argv=None):
    """The command line; exit status as the module says."""
    return guard(_main, argv)


def _main(argv):
    args = parser().parse_args(argv)
    if args.list:
        for name in available():
            try:
                what = load_scenario(name).data["description"]
            except ScenarioError as e:          # e.g. a table reference without scipy: say why, list the rest
                what = f"(cannot load here: {e})"
            print(f"{name:16s} {what}")
        return 0
    if not args.scenario:
        return fail("no scenario given; choose one of: " + ", ".join(available()) + " (or a .toml path)")
    overrides = list(args.set) + ([f"model={args.model}"] if args.model else [])
    if (args.plot or args.animate) and not plot.available():
        return fail(plot.INSTALL_HINT)
    try:
        sc = load_scenario(args.scenario, overrides)
        check_t_on(sc, overrides)
        stability.check(sc, overrides)
        check_memory(output.run_bytes(sc), f"{sc.name}: a run of {sc.n_steps + 1:.4g} samples")
        target = Path(args.out) / sc.name
        check_target(target, "run", args.force)
    except (ScenarioError, UsageError) as e:
        return fail(str(e))

    status, extra = 0, {}
    try:
        result = simulate(sc)
    except SimulationDiverged as e:
        print(f"error: {e}", file=sys.stderr)
        result, status = e.result, 1
        extra = {"diverged": {"t": e.t, "state": [float(v) for v in e.state]}}
    m = metrics(result)
    figs = plot.figures(result) if args.plot else None
    try:
        output.write_results(target, result, m, force=args.force, figures=figs, extra=extra,
                             fig_format=args.format, animate=args.animate)
    except UsageError as e:
        return fail(str(e))
    if not args.quiet:
        print(textwrap.fill(f"{sc.name}: {sc.mode}, {sc.model_file} ({sc.n_joints} joints), model {sc.model}, "
                            f"gains {sc.data['gains']}, {len(result.t)} samples to t = {result.t[-1]:g} s",
                            WIDTH, subsequent_indent="  "))
        print(table(m, paper_scenario(sc)))
        print(f"wrote {target}/")
    return status


if __name__ == "__main__":
    sys.exit(main())
