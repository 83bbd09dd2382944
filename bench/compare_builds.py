"""This tree's build against an older revision's, in one run (`make bench-compare REF=<git rev>`).

Checks REF out in a temporary git worktree (git worktree add --detach), builds
its extensions in place there (setup.py build_ext --inplace, EXOGEN_MARCH
--march, default "native": older revisions' default; this tree's build has
the portable targets of exogen.models.lanes and picks one at run time), then times both builds in interleaved
rounds: old, new, old, new, ..., each round a fresh subprocess per build with
PYTHONPATH at that build's src/ (the subprocess reports exogen.__file__, the
scenario folder it read and every exogen module it loaded, all checked to be
that build's; the extensions' mtimes flag a rebuild during the run). Each
subprocess times (process CPU time beside wall time),
median of --inner runs: exogen.simulate of the paper's four scenarios and the
three exo3 scenarios (ns per RK4 step), a one-step simulate of hgo-do (the
fixed cost of a call, ns), the compiled run function alone (without
simulate's preparation and Result) for hgo-do and exo3-hgo-do-fb,
simulate_batch(simd=True) of hgo-do at
N = 1000 runs x 1 s (ns per run-step), and Stepper.step() one step a call
from Python (the paper's scenarios; the old Stepper runs the 2-DoF build
only). The table gives the per-build median over the rounds and the median
of the rounds' ratios new/old (> 1: the new build is slower). Writes
bench/compare.json. With --callgrind, also counts instructions per RK4 step
in each build (valgrind --tool=callgrind, which the machine's load does not
disturb): simulate of each scenario from a 1 s and an 11 s run, counted in the
compiled run function, the difference over the 10000 extra steps, and
Stepper.step() of hgo-do from a 1 s and a 61 s run, the whole process (the
SIMD batch from 16 and 80 runs of 1 s with --callgrind-batch, for builds
without AVX-512: valgrind does not decode it; this tree's build picks its
avx2 target under valgrind, whose CPU has no AVX-512). The worktree is
removed at the end, also on error.
"""
import argparse
import json
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PAPER = ["nominal", "do-full-state", "hgo-do", "hgo-do-fb"]
EXO3 = ["exo3-nominal", "exo3-do-full-state", "exo3-hgo-do-fb"]
BATCH_N, BATCH_DURATION = 1000, 1.0
BATCH_OVERRIDES = [f"simulation.duration={BATCH_DURATION}", f"disturbance.t_on={BATCH_DURATION / 2}"]


# --- the worker: runs inside one build (PYTHONPATH=<build>/src) --------------------------------------------

def _median_times(fn, repeats):
    """(median wall time, median CPU time of this process) of `repeats` calls; the CPU time leaves out
    the time the process waits for a core while other jobs run."""
    wall, cpu = [], []
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        out = fn()
        c1, t1 = time.process_time(), time.perf_counter()
        del out                          # the result freed after the clocks stop (bench.py median_time)
        wall.append(t1 - t0)
        cpu.append(c1 - c0)
    return statistics.median(wall), statistics.median(cpu)


def _stepper_loop(exogen, sc):
    st = exogen.Stepper(sc)
    step = st.step
    for _ in range(sc.n_steps):
        step()


def _jittered(sc, n):
    import numpy as np
    rng = np.random.default_rng(0)
    p = np.repeat(sc.params()[None], n)
    J = p["plant"]["m"].shape[1]
    for where in ("plant", "ctrl"):
        p[where]["m"] *= rng.uniform(0.9, 1.1, (n, J))
        p[where]["I"] *= rng.uniform(0.9, 1.1, (n, J))
    p["tau_load"] *= rng.uniform(0.5, 1.5, (n, J))
    return p


def _run_loop(exogen, sc):
    """The compiled run function alone (what simulate calls, without preparing and the Result), prepared."""
    import numpy as np
    # by the build's own files: this tree's editable install would find a module missing from the old
    # build (exogen._native) in this tree
    if any(Path(exogen.__file__).parent.glob("_core*.so")):
        from exogen import _chain, _core     # the old: the full 2-DoF build, or the model's own namespace
        p, x0 = sc.params(), sc.initial_state()
        if sc.full:
            return lambda: _core.run(sc.kernel_mode, sc.model, p, x0, sc.h, sc.n_steps, 1, sc.k_on)
        return lambda: _chain.run(sc.model_file, sc.kernel_mode, p, x0, sc.h, sc.n_steps, 1, sc.k_on)
    from exogen import _native               # the new build: one run loop for every model
    loop = sys.modules[exogen.simulate.__module__].Loop(sc)
    m, x0 = loop.model, np.ascontiguousarray(loop.x0, dtype=float)
    ref = (loop.reference,) if hasattr(loop, "reference") else ()      # the reference's evaluator (issue 15)
    if hasattr(loop, "spec"):                                          # the typed spec (issue 31)
        return lambda: _native.run(loop.spec(), sc.n_steps, 1)
    return lambda: _native.run(getattr(m, "kernels", None) or m.index, loop.index, loop.raw, x0, loop.n_out, m.n, sc.h,
                               sc.n_steps, 1, sc.k_on, loop.delay(), None, *ref)


RUN_LOOP = ["hgo-do", "exo3-hgo-do-fb"]


def quantities():
    """The quantities the rounds time, in table order."""
    return ([f"simulate {name}" for name in PAPER + EXO3] + [f"run loop only {name}" for name in RUN_LOOP]
            + [ONE_STEP_WHAT] + [f"Stepper.step() {name}" for name in PAPER] + [BATCH_WHAT])


BATCH_WHAT = f"simulate_batch simd hgo-do N={BATCH_N} x {BATCH_DURATION:g} s"
ONE_STEP_WHAT = "simulate hgo-do, 1 step (ns per call)"


def worker(inner):
    """One build's timings, ns per step (wall and CPU) per quantity, as a dict (printed as JSON by main)."""
    from importlib import resources

    import exogen
    simulate = exogen.simulate
    so = {p.name: p.stat().st_mtime for p in sorted(Path(exogen.__file__).parent.glob("*.so"))}
    out = {"exogen": exogen.__file__, "scenarios_dir": str(resources.files("exogen.scenarios")),
           "extensions_mtime": so, "wall_ns": {}, "cpu_ns": {}, "final_state": {}}

    def put(what, times, steps):
        out["wall_ns"][what], out["cpu_ns"][what] = (t / steps * 1e9 for t in times)

    for name in PAPER + EXO3:
        sc = exogen.load_scenario(name)
        out["final_state"][name] = [float(v) for v in simulate(sc).state[-1]]      # also the warm-up
        put(f"simulate {name}", _median_times(lambda: simulate(sc), inner), sc.n_steps)
    for name in RUN_LOOP:
        sc = exogen.load_scenario(name)
        fn = _run_loop(exogen, sc)
        fn()
        put(f"run loop only {name}", _median_times(fn, inner), sc.n_steps)
    sc = exogen.load_scenario("hgo-do", ["simulation.duration=0.001"])       # the fixed cost of a call
    simulate(sc)
    put(ONE_STEP_WHAT, _median_times(lambda: simulate(sc), 10 * inner), 1)
    for name in PAPER:
        sc = exogen.load_scenario(name)
        _stepper_loop(exogen, sc)
        put(f"Stepper.step() {name}", _median_times(lambda: _stepper_loop(exogen, sc), inner), sc.n_steps)
    sc = exogen.load_scenario("hgo-do", BATCH_OVERRIDES)
    p = _jittered(sc, BATCH_N)
    res = exogen.simulate_batch(sc, p, simd=True)
    out["batch_final_state"] = [float(v) for v in res.final_state[-1]]
    put(BATCH_WHAT, _median_times(lambda: exogen.simulate_batch(sc, p, simd=True), inner), BATCH_N * sc.n_steps)
    out["modules"] = sorted({str(Path(m.__file__).resolve()) for k, m in sys.modules.items()
                             if (k == "exogen" or k.startswith("exogen.")) and getattr(m, "__file__", None)})
    return out


def callgrind_target(spec):
    """One run under valgrind: "simulate:NAME:SECONDS", "stepper:NAME:SECONDS" (a step() a call),
    "advance:NAME:SECONDS" (one step(n) call) or "batch:hgo-do:RUNS"."""
    import exogen
    kind, name, size = spec.split(":")
    if kind == "batch":
        sc = exogen.load_scenario(name, BATCH_OVERRIDES)
        exogen.simulate_batch(sc, _jittered(sc, int(size)), simd=True)
        return
    sc = exogen.load_scenario(name, [f"simulation.duration={float(size)}"])
    if kind == "simulate":
        exogen.simulate(sc)
    elif kind == "advance":
        exogen.Stepper(sc).step(sc.n_steps)
    else:
        _stepper_loop(exogen, sc)


# (kind, scenario, short size, long size, extra steps of the long run); seconds at h = 1 ms, or runs of 1 s.
# simulate and the batch count inside the compiled run function only (--toggle-collect), so that the
# interpreter's start-up, which varies by a few million instructions from run to run, stays out;
# the Stepper's Python loop counts the whole process (PYTHONHASHSEED=0) over 60000 extra steps.
# The SIMD batch only with --callgrind-batch: valgrind cannot decode the AVX-512 (EVEX) instructions
# that gcc emits for _lanes at EXOGEN_MARCH=native on an AVX-512 machine (exogen.models.lanes picks avx2 under it).
CALLGRIND_RUNS = [("simulate", name, 1, 11, 10000) for name in PAPER + EXO3] + [("stepper", "hgo-do", 1, 61, 60000)]
CALLGRIND_BATCH = ("batch", "hgo-do", 16, 80, 64000)
TOGGLES = {"simulate": ["__pyx_pw_6exogen_*run"], "batch": ["__pyx_pw_6exogen_*_lanes*run_lanes_chunk"],
           "stepper": [], "advance": ["__pyx_pw_6exogen_*Stepper_*step"]}


# --- the driver ---------------------------------------------------------------------------------------------

def run(cmd, **kw):
    print("+", " ".join(map(str, cmd)), flush=True)
    return subprocess.run(cmd, check=True, **kw)


def build_env(src):
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env.update(PYTHONPATH=str(src), PYTHONDONTWRITEBYTECODE="1")
    return env


def build_ref(ref, worktree, march):
    """Check REF out at `worktree` and build its extensions in place; returns its commit."""
    run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(worktree), ref], stdout=subprocess.DEVNULL)
    commit = subprocess.run(["git", "-C", str(worktree), "rev-parse", "HEAD"], check=True, capture_output=True,
                            text=True).stdout.strip()
    env = {**os.environ, "EXOGEN_MARCH": march}
    t0 = time.perf_counter()
    cmd = [sys.executable, "setup.py", "-q", "build_ext", "--inplace"]
    print(f"+ (cd {worktree} && EXOGEN_MARCH={march} {' '.join(cmd)})", flush=True)
    done = subprocess.run(cmd, cwd=worktree, env=env, capture_output=True, text=True)
    if done.returncode != 0:
        sys.stderr.write(done.stdout + done.stderr)
        raise RuntimeError(f"building {ref} failed")
    print(f"built {ref} ({commit[:10]}) in {time.perf_counter() - t0:.0f} s", flush=True)
    # the editable install of this tree maps exogen.scenarios (and exogen.generated) to this tree's
    # folders; links inside the old package make its own folders win (the path finder comes first)
    for pkg in ("scenarios", "generated"):
        link = worktree / "src" / "exogen" / pkg
        if (worktree / pkg / "__init__.py").exists() and not link.exists():
            link.symlink_to(worktree / pkg, target_is_directory=True)
    return commit


def one_round(label, src, inner):
    """A fresh subprocess in one build: its worker's timings, its exogen checked to be that build's."""
    for attempt in (1, 2):          # once more if it fails (others may be rebuilding this tree)
        out = subprocess.run([sys.executable, __file__, "--worker", "--inner", str(inner)], env=build_env(src),
                             cwd=tempfile.gettempdir(), capture_output=True, text=True)
        if out.returncode == 0:
            break
        sys.stderr.write(f"{label}: the worker failed (attempt {attempt}):\n{out.stderr}")
    else:
        raise RuntimeError(f"{label}: the worker failed twice")
    data = json.loads(out.stdout.strip().splitlines()[-1])
    root = Path(src).resolve().parent
    for where in [data["exogen"], data["scenarios_dir"], *data["modules"]]:
        if not Path(where).resolve().is_relative_to(root):      # every exogen module from this build
            raise RuntimeError(f"{label}: {where} is not under {root}")
    return data


def count_ir(cmd, where, env=None, toggles=()):
    """Instructions (Ir) of one command under valgrind --tool=callgrind: in the functions named by
    `toggles` (--toggle-collect), or all of it; None if it failed twice."""
    out_file = Path(where) / f"callgrind.{os.getpid()}.out"
    for attempt in (1, 2):          # once more if it fails (others may be rebuilding this tree)
        done = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out_file}",
                               *[f"--toggle-collect={t}" for t in toggles], *map(str, cmd)],
                              env=env, cwd=tempfile.gettempdir(), capture_output=True, text=True)
        if done.returncode == 0:
            break
        sys.stderr.write(f"callgrind {' '.join(map(str, cmd[:4]))} failed (attempt {attempt}):\n{done.stderr[-3000:]}")
    else:
        return None
    text = out_file.read_text()
    match = re.search(r"^(?:summary|totals):\s+(\d+)", text, re.M)
    out_file.unlink()
    return int(match.group(1))


def callgrind_ir(src, spec, where):
    """Instructions (Ir) of callgrind_target(spec) in one build: in its TOGGLES functions, or all of it."""
    return count_ir([sys.executable, __file__, "--callgrind-target", spec], where,
                    {**build_env(src), "PYTHONHASHSEED": "0"}, TOGGLES[spec.split(":")[0]])


def callgrind(builds, where, batch=False):
    """Instructions per step (per run-step for the batch): the long run's Ir less the short run's, over the
    extra steps, so that start-up cancels."""
    print("\ncallgrind: instructions per RK4 step (long run - short run) / extra steps")
    print(f"  {'':44s} {'old Ir/step':>12s} {'new Ir/step':>12s} {'new/old':>8s}")
    out = {}
    for kind, name, short, long, extra in CALLGRIND_RUNS + ([CALLGRIND_BATCH] if batch else []):
        what = {"simulate": f"simulate {name}", "stepper": f"Stepper.step() {name}", "batch": BATCH_WHAT}[kind]
        r = {}
        for label, src in builds.items():
            a = callgrind_ir(src, f"{kind}:{name}:{short}", where)
            b = callgrind_ir(src, f"{kind}:{name}:{long}", where)
            r[label] = {"ir_short": a, "ir_long": b, "extra_steps": extra,
                        "ir_per_step": None if a is None or b is None else (b - a) / extra}
        if r["old"]["ir_per_step"] is None or r["new"]["ir_per_step"] is None:
            print(f"  {what:44s} failed", flush=True)
            continue
        r["new_over_old"] = r["new"]["ir_per_step"] / r["old"]["ir_per_step"]
        out[what] = r
        print(f"  {what:44s} {r['old']['ir_per_step']:12.0f} {r['new']['ir_per_step']:12.0f} "
              f"{r['new_over_old']:8.3f}", flush=True)
    return out


def summarise(rounds):
    """Per quantity: per-build medians over the rounds and the median of the rounds' ratios new/old,
    of wall time and of CPU time."""
    table = []
    for what in quantities():
        r = {"what": what}
        for clock in ("wall", "cpu"):
            old = [x["old"][f"{clock}_ns"][what] for x in rounds]
            new = [x["new"][f"{clock}_ns"][what] for x in rounds]
            ratios = [n / o for n, o in zip(new, old)]
            r[clock] = {"old_ns_per_step": statistics.median(old), "new_ns_per_step": statistics.median(new),
                        "new_over_old": statistics.median(ratios), "ratio_min": min(ratios),
                        "ratio_max": max(ratios)}
        table.append(r)
    return table


def agreement(first):
    """Max |final state new - old| per scenario (and the batch's last run), from one round."""
    old, new = first["old"], first["new"]
    out = {name: max(abs(a - b) for a, b in zip(old["final_state"][name], new["final_state"][name]))
           for name in PAPER + EXO3}
    out["batch"] = max(abs(a - b) for a, b in zip(old["batch_final_state"], new["batch_final_state"]))
    return out


def print_table(table, rounds, ref, commit):
    print(f"\nnew (this tree) vs old ({ref} = {commit[:10]}): {rounds} interleaved rounds (old, new, ...), "
          f"per-build medians of ns per step, medians of the rounds' ratios new/old (> 1: new slower); "
          f"wall clock, then CPU time of the process")
    print(f"  {'':44s} {'old wall':>9s} {'new wall':>9s} {'new/old':>8s} {'(min..max)':>12s}  "
          f"{'old cpu':>8s} {'new cpu':>8s} {'new/old':>8s} {'(min..max)':>12s}")
    for r in table:
        w, c = r["wall"], r["cpu"]
        flag = "  <-- slower" if min(w["new_over_old"], c["new_over_old"]) > 1.03 else ""
        print(f"  {r['what']:44s} {w['old_ns_per_step']:9.1f} {w['new_ns_per_step']:9.1f} {w['new_over_old']:8.3f} "
              f"{w['ratio_min']:5.2f}..{w['ratio_max']:<5.2f}  {c['old_ns_per_step']:8.1f} {c['new_ns_per_step']:8.1f} "
              f"{c['new_over_old']:8.3f} {c['ratio_min']:5.2f}..{c['ratio_max']:<5.2f}{flag}")


def compare(args):
    tmp = Path(tempfile.mkdtemp(prefix="exogen-compare-"))
    worktree = tmp / "ref"
    try:
        commit = build_ref(args.ref, worktree, args.march)
        builds = {"old": worktree / "src", "new": Path(args.new).resolve() / "src"}
        if args.rounds == 0:         # instruction counts only, added to the results of an earlier run
            result = json.loads(Path(args.out).read_text()) if Path(args.out).exists() else {}
            result["callgrind"] = callgrind(builds, tmp, args.callgrind_batch)
            result["callgrind_run"] = {"separate_run": True, "ref_commit": commit, "at": time.ctime()}
            Path(args.out).write_text(json.dumps(result, indent=2) + "\n")
            return
        rounds = []
        for i in range(args.rounds):
            rounds.append({label: one_round(label, src, args.inner) for label, src in builds.items()})
            last = {k: rounds[-1][k]["cpu_ns"]["simulate hgo-do"] for k in builds}
            print(f"round {i + 1}/{args.rounds}: hgo-do simulate, CPU ns/step: old {last['old']:.0f}, "
                  f"new {last['new']:.0f}", flush=True)
        table = summarise(rounds)
        rebuilt = [k for k in builds if any(r[k]["extensions_mtime"] != rounds[0][k]["extensions_mtime"]
                                            for r in rounds)]
        if rebuilt:
            print(f"WARNING: the extensions of {', '.join(rebuilt)} changed during the run (rebuilt)")
        result = {"ref": args.ref, "ref_commit": commit, "new": str(builds["new"]), "march": args.march,
                  "rounds": args.rounds, "inner": args.inner, "machine": machine(),
                  "exogen": {k: rounds[0][k]["exogen"] for k in builds},
                  "scenarios_dir": {k: rounds[0][k]["scenarios_dir"] for k in builds},
                  "final_state_max_abs_diff": agreement(rounds[0]), "rebuilt_during_run": rebuilt,
                  "table": table, "per_round": rounds}
        for label in builds:
            print(f"{label}: exogen from {result['exogen'][label]}, scenarios from {result['scenarios_dir'][label]}")
        print_table(table, args.rounds, args.ref, commit)
        print("final states, max |new - old|: " + ", ".join(f"{k} {v:.1e}" for k, v in
                                                            result["final_state_max_abs_diff"].items()))
        Path(args.out).write_text(json.dumps(result, indent=2) + "\n")
        if args.callgrind:
            result["callgrind"] = callgrind(builds, tmp, args.callgrind_batch) if shutil.which("valgrind") else "valgrind not found"
            Path(args.out).write_text(json.dumps(result, indent=2) + "\n")
        print(f"\nwrote {args.out}")
    finally:
        subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(worktree)], check=False)
        shutil.rmtree(tmp, ignore_errors=True)


def machine():
    cpu = next((line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text().splitlines()
                if line.startswith("model name")), "unknown")
    return {"cpu": cpu, "cpus": os.cpu_count(), "python": sys.version.split()[0], "platform": platform.platform()}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ref", default="0057b72", help="the old revision (default 0057b72, before the one model path)")
    ap.add_argument("--new", default=str(ROOT), help="the new build's tree (default this one, as built)")
    ap.add_argument("--rounds", type=int, default=9, help="0: only the instruction counts (with --callgrind), "
                    "added to --out")
    ap.add_argument("--inner", type=int, default=3, help="runs per quantity in each subprocess (median)")
    ap.add_argument("--march", default=os.environ.get("EXOGEN_MARCH", "native"),
                    help="EXOGEN_MARCH for the old build (default native, older revisions' default)")
    ap.add_argument("--callgrind", action="store_true", help="also count instructions per step (valgrind)")
    ap.add_argument("--callgrind-batch", action="store_true",
                    help="with --callgrind, the SIMD batch too (needs an EXOGEN_MARCH valgrind decodes, not AVX-512)")
    ap.add_argument("--out", default=str(Path(__file__).with_name("compare.json")))
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--callgrind-target", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.worker:
        print(json.dumps(worker(args.inner)))
    elif args.callgrind_target is not None:
        callgrind_target(args.callgrind_target)
    else:
        compare(args)


if __name__ == "__main__":
    main()
