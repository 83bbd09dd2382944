"""Generated forward dynamics against Pinocchio's ABA in C++, n = 2..7 (issue 16): `make bench-pinocchio`.

For each n, the n-link chain of bench/derive_scaling.py: its Lagrangian model
and the forward-dynamics kernel qddot = M^-1 (tau - c - G) alone derived
(CPU time from an empty SymPy cache; derive_scaling.py times the closed loops)
and printed to C by exogen's generator, compiled with exogen's flags, and
linked with bench/pinocchio_aba.cc against the pin wheel's Pinocchio (its
C++ headers and libraries under cmeel.prefix; Eigen from libeigen3-dev). The
harness builds the same chain as a pinocchio::Model (addJoint,
appendBodyToJoint), checks both on 64 inputs to 1e-10 relative, and times
both in interleaved rounds in one process (CPU ns per evaluation: medians;
the ratio: the median of the rounds' ratios); callgrind counts instructions
per evaluation ((11000 - 1000 evaluations) difference). Skips with a line
when pin or Eigen is missing. Writes bench/pinocchio.json and the pinocchio
section of docs/benchmarks.md.
"""
import argparse
import hashlib
import json
import shutil
import subprocess
import sys
import sysconfig
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from compare_builds import count_ir, machine  # noqa: E402
from derive_scaling import chain  # noqa: E402
from peers import CFLAGS, section_file, write_section  # noqa: E402

EIGEN = Path("/usr/include/eigen3")
BOOST_FLAGS = ["-DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS", "-DBOOST_MPL_LIMIT_LIST_SIZE=30",
               "-DBOOST_MPL_LIMIT_VECTOR_SIZE=30"]
IR_EVALS = (1000, 11000)
G = 9.81


def links(n):
    """Link parameters of the n-chain (sign, m, l, d, I): thigh-like links getting lighter down the chain."""
    out = []
    for i, sign in enumerate(chain(n).signs):
        m, length = 3.0 - 0.3 * i, 0.5 - 0.04 * i
        out.append((float(sign), m, length, 0.45 * length, m * length * length / 12.0))
    return out


def cmeel_prefix():
    """The pin wheel's cmeel.prefix (headers and libraries), or None."""
    prefix = Path(sysconfig.get_paths()["purelib"]) / "cmeel.prefix"
    return prefix if (prefix / "include" / "pinocchio" / "algorithm" / "aba.hpp").exists() else None


def derive_tree():
    """A fingerprint of derive/ (its sources), which a derived kernel in build/ must match to be reused."""
    return hashlib.sha256(b"".join(p.read_bytes() for p in sorted((ROOT / "derive").glob("*.py")))).hexdigest()


def derived(n, work):
    """(seconds, ops, sin/cos) of the n-chain's qddot kernel: derived now, or by an earlier run (`--derive N`,
    which can run beside others) of the same derive/, its C and derive time kept in work."""
    record = work / f"chain{n}_derive.json"
    if record.exists():
        got = json.loads(record.read_text())
        if got["derive_tree"] == derive_tree() and (work / f"chain{n}_kernels.c").exists():
            return got["seconds"], got["ops"], got["trig"]
    tree = derive_tree()                      # before deriving: derive/ may change meanwhile
    seconds, ops, trig = derive_qddot(n, work)
    record.write_text(json.dumps({"derive_tree": tree, "seconds": seconds, "ops": ops, "trig": trig}))
    return seconds, ops, trig


def derive_qddot(n, work):
    """Derive the n-chain's qddot kernel and write its C (chainN_params.h, chainN_kernels.[ch]); seconds, ops."""
    from sympy.core.cache import clear_cache

    from derive import kernels, systems
    from derive.emit import CGenerator
    from derive.model import model
    model.cache_clear()
    clear_cache()
    t0 = time.process_time()             # CPU time: on a loaded machine wall time counts the waits
    form = systems.solve_form(chain(n), ("lagrangian",))[0]      # the generator's choice for this model
    k = next(k for k in systems.model_kernels("lagrangian", chain(n), form) if k.name == "lagrangian_qddot")
    gen = CGenerator(f"chain{n}_")
    header, source, stats = gen.module(f"The {n}-link chain's forward dynamics (bench/pinocchio_aba.py).",
                                       f"chain{n}_kernels", [k])
    seconds = time.process_time() - t0
    (work / f"chain{n}_params.h").write_text(gen.params_header(kernels.model_fields(n), kernels.param_fields(n)))
    (work / f"chain{n}_kernels.h").write_text(header)
    (work / f"chain{n}_kernels.c").write_text(source)
    return seconds, stats[0].ops, stats[0].trig


def compile_(cmd):
    """Run one compiler command; a failure raises with the compiler's last lines."""
    done = subprocess.run(list(map(str, cmd)), capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{cmd[0]} failed:\n{done.stderr.strip()[-3000:]}")


def harness(work, prefix):
    """bench/pinocchio_aba.cc compiled once against Pinocchio (its headers take minutes), kept while newer."""
    src, obj = ROOT / "bench" / "pinocchio_aba.cc", work / "pinocchio_aba.o"
    if not obj.exists() or obj.stat().st_mtime < src.stat().st_mtime:
        compile_(["g++", "-std=c++17", *CFLAGS, "-DNDEBUG", *BOOST_FLAGS, f"-I{prefix / 'include'}", f"-I{EIGEN}",
                  "-c", src, "-o", obj])
    return obj


def build(n, work, prefix, harness_obj):
    """The n-chain's kernel (exogen's flags, named chain_qddot) and glue, linked with the harness."""
    exe = work / f"pinocchio_aba_{n}"
    kernel = f"chain{n}_lagrangian_qddot"
    compile_(["gcc", "-std=c99", *CFLAGS, f"-D{kernel}=chain_qddot", "-c", work / f"chain{n}_kernels.c",
              "-o", work / f"chain{n}_kernels.o"])
    compile_(["gcc", "-std=c99", *CFLAGS, f"-DCHAIN_N={n}", f'-DCHAIN_HEADER="chain{n}_params.h"',
              f"-DCHAIN_PARAMS=chain{n}_params", f"-I{work}", "-c", ROOT / "bench" / "pinocchio_chain.c",
              "-o", work / f"chain{n}_glue.o"])
    lib = prefix / "lib"
    compile_(["g++", harness_obj, work / f"chain{n}_kernels.o", work / f"chain{n}_glue.o", f"-L{lib}",
              "-lpinocchio_default", f"-Wl,-rpath,{lib}", "-o", exe])
    return exe


def numbers(n):
    return [repr(G), *(repr(v) for link in links(n) for v in link)]


def measure(n, work, prefix, harness_obj, rounds, evals, callgrind):
    """One row: derive time, agreement, ns per evaluation of both, instructions per evaluation of both."""
    seconds, ops, trig = derived(n, work)
    exe = build(n, work, prefix, harness_obj)
    out = subprocess.run([str(exe), "time", str(rounds), str(evals), *numbers(n)], capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError(f"n = {n}: {out.stderr.strip() or out.stdout.strip()}")
    got = dict(line.split() for line in out.stdout.split("\n") if line)
    row = {"n": n, "derive_qddot_s": seconds, "qddot_ops": ops, "qddot_trig": trig,
           "agreement": float(got["agree"]), "exo_ns": float(got["exo"]), "pin_ns": float(got["pin"]),
           "exo_over_pin": float(got["ratio"])}
    if callgrind:
        for side in ("exo", "pin"):
            a, b = (count_ir([exe, "count", side, e, *numbers(n)], work, toggles=[f"loop_{side}*"])
                    for e in IR_EVALS)
            row[f"{side}_ir"] = None if a is None or b is None else (b - a) / (IR_EVALS[1] - IR_EVALS[0])
    return row


def markdown(rows, info, command):
    lines = [f"Measured by `{command}` on {info['cpu']} ({info['cpus']} cpus, {info['platform']}), one thread.",
             "", "| n | derive qddot [CPU s] | ops | exogen qddot [ns] | Pinocchio aba [ns] | exogen / aba (time) "
             "| exogen instructions | aba instructions |", "|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        ir = [f"{r[k]:,.0f}" if r.get(k) is not None else "-" for k in ("exo_ir", "pin_ir")]
        lines.append(f"| {r['n']} | {r['derive_qddot_s']:.1f} | {r['qddot_ops']} | {r['exo_ns']:.0f} | "
                     f"{r['pin_ns']:.0f} | {r['exo_over_pin']:.2f} | {ir[0]} | {ir[1]} |")
    lost = [r["n"] for r in rows if r["exo_over_pin"] >= 1.0]
    lines += ["", "Both sides on the same inputs agree to 1e-10 relative (checked on 64 random states and torques "
              f"per n; worst here {max(r['agreement'] for r in rows):.1e}). Time: CPU time of the thread, medians of "
              "interleaved rounds; "
              f"instructions: callgrind, ({IR_EVALS[1]} - {IR_EVALS[0]} evaluations) difference per evaluation. "
              "derive qddot: CPU time of the Lagrangian model and the qddot kernel alone, printed to C, from an empty "
              "SymPy cache. "
              + ("The generated kernel is faster at every n measured." if not lost else
                 f"The generated kernel stops winning at n = {lost[0]} (slower at n = {', '.join(map(str, lost))}).")]
    return "\n".join(lines) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="n = 2..4, 5 rounds: a check of the harness")
    ap.add_argument("--sizes", type=int, nargs="+", default=[2, 3, 4, 5, 6, 7], help="chain sizes (default 2..7)")
    ap.add_argument("--rounds", type=int, default=15)
    ap.add_argument("--evals", type=int, default=20000, help="evaluations per round and side")
    ap.add_argument("--no-callgrind", action="store_true")
    ap.add_argument("--derive", type=int, metavar="N", help="only derive the N-chain's kernel into build/ (for a "
                    "later run; several can run side by side)")
    ap.add_argument("--out", default=str(ROOT / "bench" / "pinocchio.json"))
    ap.add_argument("--docs", type=section_file("pinocchio"), default=str(ROOT / "docs" / "benchmarks.md"))
    args = ap.parse_args(argv)
    work = ROOT / "build" / "pinocchio"
    work.mkdir(parents=True, exist_ok=True)
    if args.derive is not None:
        print(f"n = {args.derive}: qddot derived in {derived(args.derive, work)[0]:.1f} s")
        return 0
    prefix = cmeel_prefix()
    if prefix is None:
        print("Pinocchio vs generated forward dynamics: skipped: the pin wheel is not installed "
              "(pip install -e '.[bench]')")
        return 0
    if not (EIGEN / "Eigen" / "Core").exists():
        print(f"Pinocchio vs generated forward dynamics: skipped: no Eigen headers in {EIGEN} "
              "(apt-get install libeigen3-dev)")
        return 0
    sizes, rounds = ((2, 3, 4), 5) if args.quick else (args.sizes, args.rounds)
    callgrind = not args.no_callgrind and shutil.which("valgrind") is not None
    print(f"generated qddot vs Pinocchio aba (pin's C++ from {prefix}), {rounds} interleaved rounds of "
          f"{args.evals} evaluations" + ("" if callgrind else "; no callgrind"))
    print(f"  {'n':>2} {'derive [s]':>10} {'ops':>5} {'agree':>8} {'exogen ns':>10} {'aba ns':>8} {'exo/aba':>8} "
          f"{'exogen Ir':>10} {'aba Ir':>8}")
    rows, harness_obj = [], harness(work, prefix)
    for n in sizes:
        r = measure(n, work, prefix, harness_obj, rounds, args.evals, callgrind)
        rows.append(r)
        ir = [f"{r[k]:.0f}" if r.get(k) is not None else "-" for k in ("exo_ir", "pin_ir")]
        print(f"  {n:>2} {r['derive_qddot_s']:10.1f} {r['qddot_ops']:5d} {r['agreement']:8.1e} {r['exo_ns']:10.1f} "
              f"{r['pin_ns']:8.1f} {r['exo_over_pin']:8.2f} {ir[0]:>10} {ir[1]:>8}", flush=True)
    info = machine()
    result = {"machine": info, "rounds": rounds, "evals": args.evals, "quick": args.quick, "rows": rows,
              "links": {n: links(n) for n in sizes}}
    Path(args.out).write_text(json.dumps(result, indent=2) + "\n")
    command = "python bench/pinocchio_aba.py " + " ".join(sys.argv[1:] if argv is None else argv)
    write_section(Path(args.docs), "pinocchio", markdown(rows, info, command.strip()))
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
