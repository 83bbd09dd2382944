"""`python -m derive [MODEL.toml ...] [--out DIR]` (installed: `exogen-derive`): derive every kernel of the
model files (default: every file of models/) and write the C into DIR (generated/).

Output is deterministic: the process re-executes itself with PYTHONHASHSEED=0
so that SymPy's set iteration, and so the emitted text, never varies.
"""
import argparse
import os
import sys
import tempfile
import time
from pathlib import Path


def _write(path, text):
    """Write atomically (a temporary file renamed into place); leave an identical file untouched."""
    if path.exists() and path.read_text() == text:
        return
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.")
    with os.fdopen(fd, "w", newline="\n") as f:
        f.write(text)
    os.replace(tmp, path)


def _stale(out, files):
    """Generated files of an earlier derivation that this one no longer writes (never anything else)."""
    for path in sorted(out.iterdir()):
        if path.is_file() and path.suffix in (".c", ".h", ".pxi", ".py") and path.name not in files:
            head = path.read_text(errors="replace")[:400]
            if "GENERATED FILE" in head:
                yield path


def model_files(spec):
    """{file name: text} of one model: its kernels, controller, kernel tables and metadata (docs/design.md).

    The derivation hash (derive/emit_table.py) is of every file but the tables and the metadata, which
    carry it. Returns (files, kernel costs)."""
    from .emit import CGenerator
    from .emit_controller import controller_files, controller_meta
    from .emit_meta import meta, meta_py
    from .emit_table import derivation_hash, lanes_table_c, table_c
    from .symbolic import symbolic_py
    from .kernels import model_fields, param_fields, param_paths
    from .linalg import ADJUGATE_MAX_N
    from .systems import catalogue, solve_form
    n, p = spec.n, spec.prefix
    form, costs = solve_form(spec.chain, spec.variants)
    note = (f"M x = b by {form}: critical path of hgo_do (cycles) and ops of qddot + hgo_do after CSE "
            + ", ".join(f"{f} {c} and {o}" for f, (c, o) in costs.items())
            if costs else f"M x = b by {form}: the adjugate is a candidate for n <= {ADJUGATE_MAX_N} only")
    blocks, keys, loops, lanes = catalogue(spec, form)
    c = CGenerator(p)
    files = {f"{p}params.h": c.params_header(model_fields(n), param_fields(n))}
    what = f"Model {spec.name} ({spec.description}) of {spec.name}.toml"
    more, stats = c.model_module(what, param_paths(n), blocks, loops, lanes, note=note)
    files.update(more)
    files.update(controller_files(spec))
    files[f"{spec.name}_symbolic.py"] = symbolic_py(spec)
    digest = derivation_hash(files)
    files[f"{p}table.c"] = table_c(spec, blocks, keys, loops, digest)
    files[f"{p}lanes_table.c"] = lanes_table_c(spec, lanes, digest)
    info = meta(spec, digest, blocks, keys, loops, lanes, {"controller": controller_meta(spec)})
    files[f"{spec.name}_meta.py"] = meta_py(info)
    return files, stats


def write_files(out, files, prune=True):
    """Write {name: text} into the folder out (atomically, identical files untouched); with prune, remove the
    generated files of an earlier derivation that this one no longer writes."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    for name, text in sorted(files.items()):
        _write(out / name, text)
    if prune:
        for path in _stale(out, files):
            path.unlink()


def version():
    """exogen's installed version, for --version (derive/ runs from a checkout without exogen too)."""
    from importlib.metadata import PackageNotFoundError
    from importlib.metadata import version as installed
    try:
        return installed("exogen")
    except PackageNotFoundError:
        return "(exogen not installed)"


def _parser():
    ap = argparse.ArgumentParser(prog="exogen-derive", description=__doc__)
    ap.add_argument("--version", action="version", version=f"%(prog)s {version()}",
                    help="print the name and version of exogen and exit")
    ap.add_argument("model_file", nargs="*", help="model files (.toml) to derive (default: every file of --models)")
    ap.add_argument("--out", default="generated", help="output folder (default: generated)")
    ap.add_argument("--quiet", action="store_true", help="print nothing but errors")
    ap.add_argument("--costs", action="store_true", help="print the per-kernel cost table")
    ap.add_argument("--models", default="models", help="folder of model files (default: models)")
    return ap


def main(argv=None):
    """The command line: derive model files into --out; 0, or 2 with one error line for a bad model file."""
    if os.environ.get("PYTHONHASHSEED") != "0":
        os.environ["PYTHONHASHSEED"] = "0"
        os.execv(sys.executable, [sys.executable, "-m", __package__, *(sys.argv[1:] if argv is None else argv)])
    args = _parser().parse_args(argv)
    from .model_file import ModelFileError, load_model, load_models
    try:
        specs = [load_model(f) for f in args.model_file] if args.model_file else load_models(args.models)
    except ModelFileError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    from .emit_meta import package_init
    from .emit_series import series_h
    from .emit_shapes import shapes_h
    start = time.perf_counter()
    files, stats = {}, []
    for spec in specs:
        t0 = time.perf_counter()
        more, st = model_files(spec)
        files.update(more)
        stats += st
        if not args.quiet:
            print(f"model {spec.name}: {spec.n} joints, {len(st)} kernels in {time.perf_counter() - t0:.1f} s",
                  file=sys.stderr, flush=True)
    files["__init__.py"] = package_init()
    files["exo_shapes.h"] = shapes_h()
    files["exo_series.h"] = series_h()
    write_files(args.out, files)
    if args.costs:
        print(f"{'kernel':40s} {'ops':>8s} {'+out':>8s} {'sin/cos':>8s}")
        for s in stats:
            print(f"{s.name:40s} {s.ops:8d} {s.ops_out:8d} {s.trig:8d}")
    if not args.quiet:
        print(f"derived {len(stats)} kernels of {len(specs)} models into {args.out}/ in "
              f"{time.perf_counter() - start:.1f} s", file=sys.stderr)
    return 0


def urdf(argv=None):
    """exogen-urdf: derive.urdf.main, and --version (its parser, in derive/urdf.py, has none)."""
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv == ["--version"]:
        print(f"exogen-urdf {version()}")
        return 0
    from .urdf import main as urdf_main
    return urdf_main(argv)


if __name__ == "__main__":
    sys.exit(main())
