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


#: the model whose 2-DoF closed loops are also built in full (prefix exo_: every variant and extension)
FULL_BUILD = "exo2"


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
    ap.add_argument("--models", default="models", help="folder of model files (default: models)")
    args = ap.parse_args(argv)
    from .model_file import ModelFileError, load_models
    try:
        specs = load_models(args.models)
    except ModelFileError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    from .model import EXO2
    full = [s for s in specs if s.name == FULL_BUILD]
    if not full or full[0].chain != EXO2:
        print(f"error: {args.models}/{FULL_BUILD}.toml: the full 2-DoF build (variant 'paper', the embedded "
              f"controller) is the paper's chain: links thigh, shank; joints hip +1, knee -1; force at the shank's "
              f"end (DESIGN.md section 1)", file=sys.stderr)
        return 2

    from .embedded import controller_kernels
    from .emit import CGenerator
    from .emit_controller import ControllerGenerator
    from .emit_cython import CythonGenerator, chains_pxi
    from .kernels import (CHAIN_MODES, MODEL_FIELDS, MODES, PARAM_FIELDS, all_kernels, chain_kernels, flat_layout,
                          lane_kernels, model_fields, output_names, param_fields, stage_kernels,
                          state_layouts)

    start = time.perf_counter()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    derive_times = {}
    blocks, loops, delayed = all_kernels()
    c = CGenerator()
    files = {"exo_params.h": c.params_header(MODEL_FIELDS, PARAM_FIELDS)}
    stats = []
    stages = stage_kernels(loops)
    for stem, what, kernels in [("exo_model", "Model, interaction, observer and controller kernels.", blocks),
                                ("exo_closed_loop", "Closed-loop right-hand sides and recorded outputs.",
                                 stages + delayed)]:
        header, source, st = c.module(what, stem, kernels)
        files[f"{stem}.h"], files[f"{stem}.c"] = header, source
        stats += st
    lanes = lane_kernels(loops)
    header, source, st = c.module("Closed loops, structure of arrays: EXO_LANES runs side by side (batches).",
                                  "exo_lanes", lanes, flat=flat_layout())
    files["exo_lanes.h"], files["exo_lanes.c"] = header, source
    stats += st
    files["exo_kernels.pxi"] = CythonGenerator().pxi(MODEL_FIELDS, PARAM_FIELDS,
                                                     [("exo_model", blocks), ("exo_closed_loop", stages + delayed)],
                                                     MODES)
    files["exo_lanes.pxi"] = CythonGenerator().lanes_pxi(lanes)
    ctrl = controller_kernels()
    files.update(ControllerGenerator("exo").files("exo_controller", ctrl))
    files.update(ControllerGenerator("exof", single=True).files("exo_controller_f32", ctrl))
    files["exo_controller.pxi"] = CythonGenerator().controller_pxi()
    chains = []
    for spec in specs:
        t0 = time.perf_counter()
        kernels = chain_kernels(spec.chain)
        mf, pf = model_fields(spec.n), param_fields(spec.n, extended=False)
        c = CGenerator(spec.prefix)
        files[f"{spec.prefix}params.h"] = c.params_header(mf, pf)
        header, source, st = c.module(f"Model {spec.name} ({spec.description}): closed loops of models/{spec.name}.toml.",
                                      f"{spec.prefix}closed_loop", kernels)
        files[f"{spec.prefix}closed_loop.h"], files[f"{spec.prefix}closed_loop.c"] = header, source
        stats += [type(s)(f"{spec.prefix}{s.name}", s.ops, s.trig) for s in st]
        derive_times[spec.name] = time.perf_counter() - t0
        chains.append((spec, mf, pf, {m: state_layouts(spec.n)[m] for m in CHAIN_MODES}, output_names(spec.n),
                       kernels))
    files["exo_chains.pxi"] = chains_pxi(chains)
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
        for name, seconds in derive_times.items():
            print(f"model {name}: derived and printed in {seconds:.2f} s")
        print(f"derived {len(stats)} kernels into {out}/ in {elapsed:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
