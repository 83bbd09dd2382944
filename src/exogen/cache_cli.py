"""exogen-cache: show or empty the model cache (exogen.models.cache), where model files loaded by path are built.

    exogen-cache list      every entry: its model, size, when and how long it took to build, its folder
    exogen-cache clear     remove every entry (and what builds left half-way); nothing else in the folder
    exogen-cache path      the cache folder ($EXOGEN_CACHE, else the user cache folder)
"""
import argparse
import sys

from .models import cache
from .safety import Parser, guard


def _size(path):
    return sum(p.stat().st_size for p in path.rglob("*") if p.is_file())


def _main(argv):
    ap = Parser(script="exogen-cache", module="exogen.cache_cli", description=__doc__,
                formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("command", choices=("list", "clear", "path"), help="what to do")
    args = ap.parse_args(argv)
    if args.command == "path":
        print(cache.folder())
    elif args.command == "clear":
        print(f"removed {cache.clear()} entries from {cache.folder() / 'models'}")
    else:
        rows = cache.entries()
        for path, manifest in rows:
            if manifest is None:
                print(f"{path.name}: incomplete or not exogen's (no manifest)  {path}")
                continue
            print(f"{manifest.get('name', '?'):12s} {_size(path) / 1e6:7.1f} MB  built {manifest.get('built', '?')} "
                  f"in {manifest.get('seconds', float('nan')):.1f} s  {path}")
        print(f"{len(rows)} entries in {cache.folder() / 'models'}")
    return 0


def main(argv=None):
    """The command line: 0, or 2 for a usage error."""
    return guard(_main, argv)


if __name__ == "__main__":
    sys.exit(main())
