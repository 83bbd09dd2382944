"""The cost of a sweep's checkpoints: a bundled sweep with and without them, alternately, and the time in
Checkpoint.save itself.

    .venv/bin/python bench/checkpoint_cost.py [SPEC] [--repeats N] [--threads N] [--samples N] [--every-chunk]

SPEC defaults to mass-inertia-mc (1,000 runs of 30 s). Prints the median wall time of each, the time in
the checkpoint writes (rows CSV, fsync, rename), and the share of the sweep they take.
"""
import argparse
import dataclasses
import statistics
import tempfile
import time
from pathlib import Path

from exogen.sweep import load_spec, sweep
from exogen.sweep.checkpoint import Checkpoint


class Timed(Checkpoint):
    """A Checkpoint that adds up the seconds its saves take."""

    seconds = 0.0

    def save(self, rows):
        t = time.perf_counter()
        super().save(rows)
        self.seconds += time.perf_counter() - t


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("spec", nargs="?", default="mass-inertia-mc")
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--samples", type=int, default=None, help="replace the spec's samples")
    ap.add_argument("--every-chunk", action="store_true", help="write every chunk (no time budget)")
    args = ap.parse_args()
    spec = load_spec(args.spec)
    if args.samples:
        spec = dataclasses.replace(spec, samples=args.samples)
    plain, checked, saves, n_saves = [], [], [], 0
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(args.repeats):
            t = time.perf_counter()
            sweep(spec, threads=args.threads)
            plain.append(time.perf_counter() - t)
            cp = Timed(Path(tmp) / spec.name, spec, **({"budget": None} if args.every_chunk else {}))
            t = time.perf_counter()
            res = sweep(spec, threads=args.threads, checkpoint=cp)
            checked.append(time.perf_counter() - t)
            saves.append(cp.seconds)
            n_saves = len(list(cp.folder.glob("rows-*.json")))
            cp.remove()
    a, b, s = statistics.median(plain), statistics.median(checked), statistics.median(saves)
    print(f"{spec.name}: {len(res.rows)} samples, {n_saves} checkpoints, {args.repeats} repeats, medians")
    print(f"  without checkpoints {a:.3f} s, with {b:.3f} s: {100 * (b - a) / a:+.2f} % "
          f"(min {min(plain):.3f} / {min(checked):.3f} s)")
    print(f"  in Checkpoint.save: {1000 * s:.1f} ms = {100 * s / b:.2f} % of the sweep")


if __name__ == "__main__":
    main()
