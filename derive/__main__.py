"""`python -m derive [--out DIR]`: derive every kernel and write the C into DIR (generated/).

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


def main(argv=None):
    if os.environ.get("PYTHONHASHSEED") != "0":
        os.environ["PYTHONHASHSEED"] = "0"
        os.execv(sys.executable, [sys.executable, "-m", "derive", *(sys.argv[1:] if argv is None else argv)])
    ap = argparse.ArgumentParser(prog="python -m derive", description=__doc__)
    ap.add_argument("--out", default="generated", help="output folder (default: generated)")
    ap.add_argument("--quiet", action="store_true", help="do not print the per-kernel cost table")
    args = ap.parse_args(argv)

    from .embedded import controller_kernels
    from .emit import CGenerator
    from .emit_controller import ControllerGenerator
    from .emit_cython import CythonGenerator
    from .kernels import MODEL_FIELDS, MODES, PARAM_FIELDS, all_kernels, flat_layout

    start = time.perf_counter()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    blocks, loops, delayed = all_kernels()
    c = CGenerator()
    files = {"exo_params.h": c.params_header(MODEL_FIELDS, PARAM_FIELDS)}
    stats = []
    for stem, what, kernels in [("exo_model", "Model, interaction, observer and controller kernels.", blocks),
                                ("exo_closed_loop", "Closed-loop right-hand sides and recorded outputs.",
                                 loops + delayed)]:
        header, source, st = c.module(what, stem, kernels)
        files[f"{stem}.h"], files[f"{stem}.c"] = header, source
        stats += st
    header, source, st = c.module("Closed loops, structure of arrays: EXO_LANES runs side by side (batches).",
                                  "exo_lanes", loops, flat=flat_layout())
    files["exo_lanes.h"], files["exo_lanes.c"] = header, source
    stats += st
    files["exo_kernels.pxi"] = CythonGenerator().pxi(MODEL_FIELDS, PARAM_FIELDS,
                                                     [("exo_model", blocks), ("exo_closed_loop", loops + delayed)],
                                                     MODES)
    files["exo_lanes.pxi"] = CythonGenerator().lanes_pxi(loops)
    ctrl = controller_kernels()
    files.update(ControllerGenerator("exo").files("exo_controller", ctrl))
    files.update(ControllerGenerator("exof", single=True).files("exo_controller_f32", ctrl))
    files["exo_controller.pxi"] = CythonGenerator().controller_pxi()
    for name, text in sorted(files.items()):
        _write(out / name, text)
    for stale in sorted(out.iterdir()):
        if stale.suffix in (".c", ".h", ".pxi") and stale.name not in files:
            stale.unlink()
    elapsed = time.perf_counter() - start
    if not args.quiet:
        print(f"{'kernel':34s} {'ops after CSE':>14s} {'sin/cos':>8s}")
        for s in stats:
            print(f"{s.name:34s} {s.ops:14d} {s.trig:8d}")
        print(f"derived {len(stats)} kernels into {out}/ in {elapsed:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
