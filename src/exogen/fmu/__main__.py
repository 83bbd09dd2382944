"""python -m exogen.fmu SCENARIO [--set KEY=VALUE ...] --kind closed-loop|controller|plant --out FILE.fmu [--force]

Exit status: 0 built, 2 bad input or a build that failed (one `error:` line; nothing written), 130
interrupted (nothing written). An existing FILE is replaced only with --force, and a folder never.
"""
import argparse
import sys

from . import FmuError, KINDS, build
from ..errors import ScenarioError, UsageError
from ..safety import Parser, fail, guard


def parser():
    """The command line of python -m exogen.fmu (exogen-fmu)."""
    p = Parser(script="exogen-fmu", module="exogen.fmu", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scenario", help="a bundled scenario name or a .toml path")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a scenario key, e.g. controller.rate_hz=1000 (repeatable)")
    p.add_argument("--kind", choices=KINDS, default="closed-loop", help="what the FMU simulates (default: %(default)s)")
    p.add_argument("--out", required=True, help="the .fmu file to write")
    p.add_argument("--force", action="store_true", help="replace an existing --out file (never a folder)")
    return p


def main(argv=None):
    """Build the FMU; exit status as the module says."""
    return guard(_main, argv)


def _main(argv):
    args = parser().parse_args(argv)
    try:
        path = build(args.scenario, args.kind, args.out, args.overrides, force=args.force)
    except (ScenarioError, UsageError, FmuError, ValueError) as e:
        return fail(str(e))
    print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
