"""The SIMD batch under each lane target of this build, in one process (docs/install.md, CPU dispatch).

    python bench/lanes_targets.py [--rounds 15] [--extra NAME=PATH.so ...]

Every target this CPU runs (exogen.native_info()["runnable"]), and any other
build's lane module given by --extra (e.g. an older -march=native build's
_lanes*.so), are loaded side by side and called in turn, round after round:
simulate_batch(simd=True) of hgo-do at N = 1000 runs x 1 s, single thread.
Prints per module the median and best run-steps per second in CPU time of
the calling thread, which runs the batch (threads = 1): a shared machine
disturbs it less than the wall clock, and unlike the process's CPU time it
leaves out other threads (OpenBLAS's idle workers spin). Writes nothing.
"""
import argparse
import importlib
import importlib.util
import statistics
import time
from pathlib import Path

import numpy as np

import exogen
from exogen.models import lanes


def extra_module(spec):
    """NAME=PATH: the extension module at PATH, imported under its own init name (exogen.<file stem>)."""
    label, _, path = spec.rpartition("=")
    name = "exogen." + Path(path).name.split(".")[0]
    found = importlib.util.spec_from_file_location(name, path)
    if not path or found is None:
        raise SystemExit(f"--extra {spec!r}: expected NAME=PATH to a built lane module (.so)")
    mod = importlib.util.module_from_spec(found)
    found.loader.exec_module(mod)
    return label, mod


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rounds", type=int, default=15)
    ap.add_argument("--extra", action="append", default=[], metavar="NAME=PATH")
    args = ap.parse_args(argv)
    info = exogen.native_info()
    mods = {t: importlib.import_module(f"exogen._lanes_{t}") for t in info["runnable"]}
    mods.update(extra_module(s) for s in args.extra)
    sc = exogen.load_scenario("hgo-do", ["simulation.duration=1.0"])
    p = np.repeat(sc.params()[None], 1000)
    p["plant"]["m"] *= np.random.default_rng(0).uniform(0.9, 1.1, p["plant"]["m"].shape)
    times = {k: [] for k in mods}
    pick = lanes.module
    try:
        for _ in range(args.rounds):
            for k, mod in mods.items():
                lanes.module = lambda mod=mod: mod
                t0 = time.thread_time()
                exogen.simulate_batch(sc, p, simd=True)
                times[k].append(time.thread_time() - t0)
    finally:
        lanes.module = pick
    steps = len(p) * sc.n_steps
    print(f"default pick: {info['lanes']}; hgo-do, N = {len(p)} x 1 s, {args.rounds} rounds, "
          f"CPU time of the calling thread")
    for k, v in times.items():
        print(f"  {k:32s} median {steps / statistics.median(v) / 1e6:6.2f} M run-steps/s   "
              f"best {steps / min(v) / 1e6:6.2f} M")


if __name__ == "__main__":
    main()
