"""Derive time and operation counts of n-link chains, n = 2..7 (issues 8, 16): `make bench-derive`.

For each n: the Lagrangian (M, C, G), then the closed loops passive and
hgo_do built and printed to C (CSE included), timed; the operations after
CSE and the sin/cos calls of each; and at n = 3, the same with the symbolic
inverse in place of the unrolled LDL^T, the choice derive/linalg.py makes by
size. Writes bench/derive_scaling.json (--sizes, --out: other chains, another file).
"""
import argparse
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from sympy.core.cache import clear_cache  # noqa: E402

from derive import linalg, systems  # noqa: E402
from derive.emit import CGenerator  # noqa: E402
from derive.model import Chain, lagrangian_model, model  # noqa: E402

MODES = ("passive", "hgo_do")


def chain(n):
    """The n-link chain of the scaling rows: hip-like and knee-like joints alternating (signs +1, -1)."""
    return Chain(signs=tuple((1, -1)[i % 2] for i in range(n)))


def measure(n, adjugate_max=linalg.ADJUGATE_MAX_N):
    chain_n = chain(n)
    model.cache_clear()
    clear_cache()                               # SymPy's own cache: every row derives from scratch
    linalg.ADJUGATE_MAX_N, saved = adjugate_max, linalg.ADJUGATE_MAX_N
    try:
        t0 = time.perf_counter()
        lagrangian_model(chain_n)
        t_model = time.perf_counter() - t0
        row = {"n": n, "solve": "adjugate" if n <= adjugate_max else "LDL^T", "lagrangian_s": round(t_model, 3)}
        gen = CGenerator(f"chain{n}_")
        for mode in MODES:
            t0 = time.perf_counter()
            loop = systems.angle_input(systems.closed_loop(systems.LoopKey(mode, "lagrangian", False), chain_n), n)
            _, stats = gen.function(loop)
            row[f"{mode}_s"] = round(time.perf_counter() - t0, 3)
            row[f"{mode}_ops"], row[f"{mode}_trig"] = stats.ops, stats.trig
    finally:
        linalg.ADJUGATE_MAX_N = saved
        model.cache_clear()
    return row


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=int, nargs="+", default=[2, 3, 4, 5], help="chain sizes (default 2..5; 6 and 7 take tens of minutes to derive today)")
    ap.add_argument("--out", default=str(ROOT / "bench" / "derive_scaling.json"))
    args = ap.parse_args(argv)
    rows = []
    for n in args.sizes:
        rows.append(measure(n))
        print(rows[-1], flush=True)
    if 3 in args.sizes:
        rows.append(measure(3, adjugate_max=3))
    head = f"{'n':>2} {'solve':>8} {'Lagrangian':>11} " + " ".join(
        f"{m + ' derive':>16} {'ops':>6} {'sin/cos':>7}" for m in MODES)
    print(head)
    for r in rows:
        print(f"{r['n']:>2} {r['solve']:>8} {r['lagrangian_s']:>10.2f}s " + " ".join(
            f"{r[m + '_s']:>15.2f}s {r[m + '_ops']:>6} {r[m + '_trig']:>7}" for m in MODES))
    Path(args.out).write_text(json.dumps(rows, indent=1) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
