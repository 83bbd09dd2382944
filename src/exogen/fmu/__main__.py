"""python -m exogen.fmu SCENARIO [--set KEY=VALUE ...] --kind closed-loop|controller|plant --out FILE.fmu"""
import argparse
import sys

from ..errors import ScenarioError
from . import KINDS, FmuError, build


def parser():
    """The command line of python -m exogen.fmu."""
    p = argparse.ArgumentParser(prog="python -m exogen.fmu",
                                description="Build an FMI 2.0 Co-Simulation FMU of a scenario (linux64, gcc).")
    p.add_argument("scenario", help="a bundled scenario name or a .toml path")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a scenario key, e.g. controller.rate_hz=1000 (repeatable)")
    p.add_argument("--kind", choices=KINDS, default="closed-loop", help="what the FMU simulates (default: %(default)s)")
    p.add_argument("--out", required=True, help="the .fmu file to write")
    return p


def main(argv=None):
    """Build the FMU; 0 on success, 2 (and a one-line message) for a scenario or build error."""
    args = parser().parse_args(argv)
    try:
        path = build(args.scenario, args.kind, args.out, args.overrides)
    except (ScenarioError, FmuError, ValueError) as e:
        print(f"exogen.fmu: {e}", file=sys.stderr)
        return 2
    print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
