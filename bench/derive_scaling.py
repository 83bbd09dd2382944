"""Derive time and operation counts of n-link chains, n = 2..7 (issues 8, 16): `make bench-derive`.

For each n (CPU seconds, from an empty SymPy cache): the Lagrangian (M, C, G),
then the closed loops passive and hgo_do built and printed to C (CSE
included), with the operations after CSE and the sin/cos calls of each; the
form of M x = b the generator chooses (derive/systems.py solve_form: both
forms' operations for n <= 3); and the whole derive of the chain as a model
file (`python -m derive`'s model_files: every model kernel, closed loop, lane
kernel, the embedded controller in both precisions and the symbolic file),
with the operations of its forward dynamics qddot. Over the sizes, the growth
exponent of each operation count: the slope of the log-log least-squares line
(ops ~ n^p, issue 16). Writes bench/derive_scaling.json ({"rows", "growth"})
and the derive section of docs/benchmarks.md (--sizes, --out, --docs).
"""
import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from sympy.core.cache import clear_cache  # noqa: E402

from derive import emit, kernels, systems  # noqa: E402
from derive.__main__ import model_files  # noqa: E402
from derive.emit import CGenerator  # noqa: E402
from derive.model import Chain, lagrangian_model, model  # noqa: E402
from derive.model_file import ModelSpec  # noqa: E402
from compare_builds import machine  # noqa: E402
from peers import section_file, write_section  # noqa: E402

MODES = ("passive", "hgo_do")
#: the operation counts whose growth exponent is fitted
GROWTH = ("qddot_ops", "passive_ops", "hgo_do_ops")


def chain(n):
    """The n-link chain of the scaling rows: hip-like and knee-like joints alternating (signs +1, -1)."""
    return Chain(signs=tuple((1, -1)[i % 2] for i in range(n)))


def spec(n):
    """chain(n) as a model file would give it (made-up numbers; the derivation is symbolic in them)."""
    return ModelSpec(f"chain{n}", f"an {n}-link chain", chain(n), tuple(f"link{i + 1}" for i in range(n)),
                     tuple(f"joint{i + 1}" for i in range(n)), (1.0,) * n, (0.4,) * n, (0.2,) * n, (0.02,) * n,
                     9.81, ((0.1, 0.1),) * n)


def fresh():
    """Empty the caches (SymPy's and derive/'s), so that every row derives from scratch."""
    for cached in (model, systems.solve_form, systems._trig_input, systems._trig_pair, kernels._evaluate):
        cached.cache_clear()
    emit._OPTIMIZED.clear()
    emit._SPLIT.clear()
    clear_cache()


def measure(n):
    fresh()
    t0 = time.process_time()
    lagrangian_model(chain(n))
    row = {"n": n, "lagrangian_s": round(time.process_time() - t0, 3)}
    form, costs = systems.solve_form(chain(n), ("lagrangian",))
    row.update(solve=form, **{f"{f}_ops" if f == "adjugate" else "ldl_ops": o for f, (_, o) in costs.items()})
    gen = CGenerator(f"chain{n}_")
    for mode in MODES:
        t0 = time.process_time()
        loop = systems.angle_input(systems.closed_loop(systems.LoopKey(mode, "lagrangian", False), chain(n), form),
                                   n)
        _, stats = gen.function(loop)
        row[f"{mode}_s"] = round(time.process_time() - t0, 3)
        row[f"{mode}_ops"], row[f"{mode}_trig"] = stats.ops, stats.trig
    fresh()
    t0 = time.process_time()
    files, stats = model_files(spec(n))
    row["derive_all_s"], row["kernels"] = round(time.process_time() - t0, 3), len(stats)
    row["qddot_ops"] = next(st.ops for st in stats if st.name.endswith("lagrangian_qddot"))
    return row


def growth(rows):
    """{ops key: p} of ops ~ n^p, the least-squares slope of log ops over log n (two sizes at least)."""
    if len(rows) < 2:
        return {}
    logn = np.log([r["n"] for r in rows])
    return {key: round(float(np.polyfit(logn, np.log([r[key] for r in rows]), 1)[0]), 2) for key in GROWTH}


def markdown(rows, fit, command):
    """The derive section of docs/benchmarks.md: one row per n, then the growth exponents."""
    info = machine()
    lines = [f"Measured by `{command}` on {info['cpu']} ({info['cpus']} cpus), CPU seconds (the machine is shared: "
             "wall time is longer).", "",
             "| n | solve (ops adjugate / LDL^T) | Lagrangian [s] | passive [s] | ops | hgo_do [s] | ops "
             "| qddot ops | whole derive [s] | kernels |", "|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        forms = f"{r['solve']} ({r['adjugate_ops']} / {r['ldl_ops']})" if "adjugate_ops" in r else r["solve"]
        lines.append(f"| {r['n']} | {forms} | {r['lagrangian_s']:.2f} | {r['passive_s']:.2f} | {r['passive_ops']} "
                     f"| {r['hgo_do_s']:.2f} | {r['hgo_do_ops']} | {r['qddot_ops']} | {r['derive_all_s']:.1f} "
                     f"| {r['kernels']} |")
    if fit:
        sizes = f"n = {rows[0]['n']}..{rows[-1]['n']}"
        lines += ["", f"Growth of the operations over {sizes} (log-log least squares, ops ~ n^p): "
                  + ", ".join(f"{key[:-4]} p = {p:.2f}" for key, p in fit.items()) + "."]
    return "\n".join(lines) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=int, nargs="+", default=[2, 3, 4, 5, 6, 7], help="chain sizes (default 2..7)")
    ap.add_argument("--out", default=str(ROOT / "bench" / "derive_scaling.json"))
    ap.add_argument("--docs", type=section_file("derive"), default=str(ROOT / "docs" / "benchmarks.md"))
    args = ap.parse_args(argv)
    rows = []
    for n in args.sizes:
        rows.append(measure(n))
        print(rows[-1], flush=True)
    head = f"{'n':>2} {'solve':>8} {'Lagrangian':>11} " + " ".join(
        f"{m + ' derive':>16} {'ops':>6} {'sin/cos':>7}" for m in MODES) + f" {'whole derive':>13} {'kernels':>7}"
    print(head)
    for r in rows:
        print(f"{r['n']:>2} {r['solve']:>8} {r['lagrangian_s']:>10.2f}s " + " ".join(
            f"{r[m + '_s']:>15.2f}s {r[m + '_ops']:>6} {r[m + '_trig']:>7}" for m in MODES)
            + f" {r['derive_all_s']:>12.1f}s {r['kernels']:>7}")
    fit = growth(rows)
    print("growth exponents (ops ~ n^p): " + ", ".join(f"{k} {p:.2f}" for k, p in fit.items()))
    Path(args.out).write_text(json.dumps({"rows": rows, "growth": fit}, indent=1) + "\n")
    print(f"wrote {args.out} (CPU seconds)")
    command = "python bench/derive_scaling.py " + " ".join(sys.argv[1:] if argv is None else argv)
    write_section(Path(args.docs), "derive", markdown(rows, fit, command.strip()))


if __name__ == "__main__":
    main()
