"""Generated kernels against the numpy reference (`make bench`): prints a table, writes bench/results.json.

Per scenario, 30 s at h = 1 ms, median of 5 runs in this one process:
compiled loop (simulate), Python loop over the compiled step (Stepper.step()
one step a call), the whole run in one call (Stepper.step(n)), the numpy
reference loop, and scipy's solve_ivp (RK45, rtol 1e-8, atol 1e-10) on the
numpy right-hand side. Then the peers on hgo-do (bench/peers/table.py: numba,
CasADi's and SymForce's generated code in a C/C++ RK4 loop, the hand-written C
loop, each skipped when not installed; final states checked against
simulate's, interleaved rounds, callgrind instructions per step), written also
as a markdown table into docs/benchmarks.md. Then the passive plant per
right-hand side against PyDy's generated C (bench/passive_pydy.py; its own
table and JSON come from `make bench-passive`). Then the
batch: simulate_batch (scalar and simd=True) against the batched numpy
reference with jittered parameters, for N runs of BATCH_DURATION, in
interleaved rounds (each round times all three), the speed-ups the median of
the rounds' ratios. Then per model (exo2, exo3): ns per RK4 step of simulate
and simulate_batch(simd=True) run-steps per second; the cost of the extended
kernel (friction, actuator limit) with zero friction and no limit against
the ideal kernel, interleaved; and the embedded controller's ns per step
call per model, configuration and precision. Single-threaded unless
--threads is given. Ratios are within one run. Last, the README's
performance paragraph is rewritten from the results (bench/readme.py).
"""
import argparse
import json
import os
import platform
import statistics
import sys
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

import exogen
from exogen import _native
from exogen.sim import batch
from exogen.sim import reference
from exogen.sim import sampled
import passive_pydy
import readme
from peers import section_file, table as peers_table, write_section

# exogen.simulate is the function (loaded lazily); importing the module exogen.simulate by name first
# would rebind the package attribute to the module, so its Loop is taken from sys.modules after
Loop = sys.modules[exogen.simulate.__module__].Loop

SCENARIOS = ["nominal", "do-full-state", "hgo-do", "hgo-do-fb"]
BATCH_SIZES = [1, 10, 100, 1000, 10000]
BATCH_DURATION = 1.0
# a batch record's t_on must lie in the run (simulate_batch validates every record): the load at half time
BATCH_OVERRIDES = [f"simulation.duration={BATCH_DURATION}", f"disturbance.t_on={BATCH_DURATION / 2}"]
CONTROLLER_CALLS = 200000
MODEL_PAIRS = {"exo2": ("nominal", "hgo-do-fb"), "exo3": ("exo3-nominal", "exo3-hgo-do-fb")}
MODEL_BATCH_N = 1000
# per model, the scenario (and overrides) of each embedded configuration
CONTROLLER_SCENARIOS = {
    "exo2": {"NOMINAL": ("nominal", []), "DO": ("do-full-state", []), "HGO_DO": ("hgo-do", []),
             "HGO_DO_FB": ("hgo-do-fb", [])},
    "exo3": {"NOMINAL": ("exo3-nominal", []), "DO": ("exo3-do-full-state", []),
             "HGO_DO": ("exo3-hgo-do-fb", ["controller.hgo_uses_tauhat=false"]),
             "HGO_DO_FB": ("exo3-hgo-do-fb", [])}}
EXTENDED_SCENARIOS = {"exo2": "hgo-do", "exo3": "exo3-hgo-do-fb"}
HEAD = f"  {'':44s} {'wall [s]':>10s} {'us/RK4 step':>12s} {'RK4 steps/s':>14s} {'vs numpy':>11s}"


def machine():
    """The CPU's model name and x86 family (/proc/cpuinfo; a VM may name no more than the vendor's line),
    the versions and the lane target."""
    info = {"model name": "unknown", "cpu family": "unknown"}
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            key, _, value = line.partition(":")
            if key.strip() in info and info[key.strip()] == "unknown":
                info[key.strip()] = value.strip()
    except OSError:
        pass
    return {"cpu": info["model name"], "family": info["cpu family"], "python": sys.version.split()[0],
            "numpy": np.__version__, "platform": platform.platform(), "cpus": os.cpu_count(),
            "exogen": exogen.__file__, "lanes": exogen.native_info()}


def median_time(fn, repeats):
    """Median wall time of `repeats` calls; each call's result is released after the clock stops (freeing a
    30 s run's arrays costs about as much as 10 s of steps on this VM, and is not the run's work)."""
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
        del out
    return statistics.median(times)


def stepper_loop(sc):
    st = exogen.Stepper(sc)
    step = st.step
    for _ in range(sc.n_steps):
        step()


def stepper_bulk(sc):
    assert exogen.Stepper(sc).step(sc.n_steps) == sc.n_steps


def solve_ivp_run(sc):
    """RK45 on the numpy right-hand side, in two pieces so that no step straddles the load switch."""
    P = reference.prepare(sc.params())
    mode, variant = sc.kernel_mode, sc.model
    nfev = 0
    y = sc.initial_state()
    for t0, t1, on in ((0.0, sc.t_on, 0.0), (sc.t_on, sc.duration, 1.0)):
        if t1 <= t0:
            continue
        sol = solve_ivp(lambda t, s: reference.closed_loop(mode, variant, t, list(s), P, on)[0], (t0, t1), y,
                        method="RK45", rtol=1e-8, atol=1e-10)
        y, nfev = sol.y[:, -1], nfev + sol.nfev
    return nfev


def jittered(sc, n, rng):
    p = np.repeat(sc.params()[None], n)
    J = sc.n_joints
    for where in ("plant", "ctrl"):
        p[where]["m"] *= rng.uniform(0.9, 1.1, (n, J))
        p[where]["I"] *= rng.uniform(0.9, 1.1, (n, J))
    p["tau_load"] *= rng.uniform(0.5, 1.5, (n, J))
    return p


def interleaved(*fns):
    """One round: the wall time of each function, run one after the other."""
    out = []
    for fn in fns:
        t0 = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t0)
    return out


def row(name, seconds, steps, base=None, ratio=None):
    """A table row; the speed-up over numpy is base / seconds, or ratio when the rounds were interleaved."""
    us = seconds / steps * 1e6
    out = {"what": name, "wall_s": seconds, "us_per_step": us, "ns_per_step": us * 1e3, "steps_per_s": steps / seconds}
    if base is not None or ratio is not None:
        out["speedup_vs_numpy"] = base / seconds if ratio is None else ratio
    return out


def fmt(r):
    sp = f"{r['speedup_vs_numpy']:10.1f}x" if "speedup_vs_numpy" in r else f"{'':11s}"
    return f"  {r['what']:44s} {r['wall_s']:10.4f} {r['us_per_step']:12.4f} {r['steps_per_s']:14.4g} {sp}"


def scenario_rows(name, repeats):
    """The rows of one scenario: compiled loop, Stepper, numpy, solve_ivp."""
    sc = exogen.load_scenario(name)
    n = sc.n_steps
    exogen.simulate(sc)                       # warm up
    t_np = median_time(lambda: reference.simulate(sc, store=False), repeats)
    nfev = solve_ivp_run(sc)
    rows = [row("simulate (compiled loop)", median_time(lambda: exogen.simulate(sc), repeats), n, t_np),
            row("Stepper.step() from Python, one step a call", median_time(lambda: stepper_loop(sc), repeats), n,
                t_np),
            row("Stepper.step(n), the whole run in one call", median_time(lambda: stepper_bulk(sc), repeats), n,
                t_np),
            row("numpy reference loop", t_np, n, t_np),
            row(f"solve_ivp RK45 (numpy rhs, {nfev} rhs evals)", median_time(lambda: solve_ivp_run(sc), repeats),
                n, t_np)]
    rows[-1]["rhs_evals"] = nfev
    print(f"{name}: {sc.duration:g} s at h = {sc.h:g} s ({n} RK4 steps), median of {repeats}\n{HEAD}")
    for r in rows:
        print(fmt(r))
    return rows


def batch_section(args, sizes):
    sc = exogen.load_scenario("hgo-do", BATCH_OVERRIDES)
    rng = np.random.default_rng(0)
    print(f"\nbatch, hgo-do, {BATCH_DURATION:g} s per run ({sc.n_steps} steps, load on at {sc.t_on:g} s), "
          f"jittered mass/inertia/load, "
          f"threads = {args.threads}; {args.repeats} interleaved rounds (3 at N = 10000), medians\n{HEAD}")
    out = {}
    for n in sizes:
        p = jittered(sc, n, rng)
        x0 = batch.initial_states(sc, p)
        reps = args.repeats if n <= 1000 else 3
        # interleaved rounds: each round times all three, so that a slow spell of the machine slows
        # them alike; the speed-ups are medians of the rounds' ratios
        rounds = [interleaved(lambda: reference.run_batch(sc.kernel_mode, sc.model, p, x0, sc.h, sc.n_steps,
                                                          sc.k_on),
                              lambda: exogen.simulate_batch(sc, p, threads=args.threads),
                              lambda: exogen.simulate_batch(sc, p, threads=args.threads, simd=True))
                  for _ in range(reps)]
        t_np, t_c, t_s = (statistics.median(r[i] for r in rounds) for i in range(3))
        rows = [row(f"simulate_batch N={n}", t_c, n * sc.n_steps, ratio=statistics.median(r[0] / r[1] for r in rounds)),
                row(f"simulate_batch N={n} simd=True", t_s, n * sc.n_steps,
                    ratio=statistics.median(r[0] / r[2] for r in rounds)),
                row(f"numpy batched reference N={n}", t_np, n * sc.n_steps, ratio=1.0)]
        out[str(n)] = rows
        for r in rows:
            print(fmt(r))
    return out


def models_section(args):
    """Per model: ns per RK4 step of simulate (nominal, hgo-do-fb) and SIMD batch run-steps per second."""
    print(f"\nper model (models/*.toml): simulate, median of {args.repeats}; simulate_batch(simd=True, "
          f"threads = {args.threads}) at N = {MODEL_BATCH_N} x {BATCH_DURATION:g} s, median of {args.repeats}")
    print(f"  {'model':6s} {'scenario':16s} {'simulate ns/step':>17s} {'batch simd run-steps/s':>23s} "
          f"{'batch ns/run-step':>18s}")
    out = {}
    for model, names in MODEL_PAIRS.items():
        out[model] = {}
        for name in names:
            sc = exogen.load_scenario(name)
            exogen.simulate(sc)
            t = median_time(lambda: exogen.simulate(sc), args.repeats)
            sb = exogen.load_scenario(name, BATCH_OVERRIDES)
            p = jittered(sb, MODEL_BATCH_N, np.random.default_rng(0))
            exogen.simulate_batch(sb, p, threads=args.threads, simd=True)
            tb = median_time(lambda: exogen.simulate_batch(sb, p, threads=args.threads, simd=True), args.repeats)
            steps = MODEL_BATCH_N * sb.n_steps
            out[model][name] = {"simulate": row(f"{name} simulate", t, sc.n_steps),
                                "batch_simd": row(f"{name} simulate_batch simd N={MODEL_BATCH_N}", tb, steps)}
            print(f"  {model:6s} {name:16s} {t / sc.n_steps * 1e9:17.1f} {steps / tb:23.4g} {tb / steps * 1e9:18.2f}")
    return out


def extended_section(args):
    """The extended closed loop (friction, actuator limit) at zero friction and no limit vs the ideal one."""
    rounds_n = max(2 * args.repeats, 7)
    print(f"\nextended kernel (plant friction, actuator limit) with zero friction and tau_max = inf vs the ideal "
          f"kernel: _native.run, {rounds_n} interleaved rounds (order alternating), medians")
    print(f"  {'model':6s} {'scenario':16s} {'ideal ns/step':>14s} {'extended ns/step':>17s} {'extended/ideal':>15s} "
          f"{'max |diff|':>11s}")
    out = {}
    for model, name in EXTENDED_SCENARIOS.items():
        sc = exogen.load_scenario(name)
        loop = Loop(sc)
        m = loop.model
        x0 = np.ascontiguousarray(loop.x0, dtype=float)
        idx = {ext: m.loop_index(sc.kernel_mode, sc.model, extended=ext) for ext in (False, True)}
        assert loop.index == idx[False], "the scenario should pick the ideal kernel"

        def run(ext):
            spec = _native.Run(m.kernels, idx[ext], loop.raw, x0, n_out=loop.n_out, h=sc.h, k_on=sc.k_on,
                               delay=loop.delay(), reference=loop.reference)
            return _native.run(spec, sc.n_steps, 1)

        diff = float(np.abs(run(True)[1][-1] - run(False)[1][-1]).max())
        # interleaved rounds, the order alternating (ideal first, then extended first), so that which
        # runs first in a round (fresh pages, a warm cache) favours neither
        rounds = [interleaved(lambda: run(False), lambda: run(True)) if i % 2 == 0
                  else interleaved(lambda: run(True), lambda: run(False))[::-1] for i in range(rounds_n)]
        ti, te = (statistics.median(r[i] for r in rounds) for i in range(2))
        ratio = statistics.median(r[1] / r[0] for r in rounds)
        out[model] = {"scenario": name, "ideal_ns_per_step": ti / sc.n_steps * 1e9,
                      "extended_ns_per_step": te / sc.n_steps * 1e9, "extended_over_ideal": ratio,
                      "rounds": rounds_n, "final_state_max_abs_diff": diff}
        print(f"  {model:6s} {name:16s} {ti / sc.n_steps * 1e9:14.1f} {te / sc.n_steps * 1e9:17.1f} "
              f"{ratio:14.3f}x {diff:11.1e}")
    return out


def controller_section(args):
    print(f"\nembedded controller step (generated/NAME_controller*.c), {CONTROLLER_CALLS} calls in a C loop "
          f"(Controller._c.time_steps), median of {args.repeats}")
    out = {}
    for model, configs in CONTROLLER_SCENARIOS.items():
        for config, (name, overrides) in configs.items():
            for precision in ("double", "float"):
                sc = exogen.load_scenario(name, [*overrides, "controller.rate_hz=1000",
                                                 f"controller.precision={precision}"])
                c = exogen.Controller.from_scenario(sc)
                assert sampled.config(sc) == config
                p, J = sc.params(), sc.n_joints
                q = np.ascontiguousarray(np.array(sc.data["initial"]["x"], dtype=float)[0::2])
                ref = [np.ascontiguousarray(v, dtype=float) for v in (p["ref_offset"], np.zeros(J), np.zeros(J))]
                c._c.time_steps(CONTROLLER_CALLS // 10, q, *ref)
                ns = median_time(lambda: c._c.time_steps(CONTROLLER_CALLS, q, *ref), args.repeats) \
                    / CONTROLLER_CALLS * 1e9
                label = f"{model} {config} {precision}"
                out[label] = ns
                print(f"  {model:5s} {config:10s} {precision:6s} {ns:8.1f} ns per step "
                      f"({ns / 1e6 * 100:.4f} % of a 1 kHz period)")
    return out


DOCS = Path(__file__).resolve().parents[1] / "docs" / "benchmarks.md"
README = DOCS.parents[1] / "README.md"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--threads", type=int, default=1, help="simulate_batch threads (default 1)")
    ap.add_argument("--quick", action="store_true", help="hgo-do only, batch up to N = 1000")
    ap.add_argument("--no-callgrind", action="store_true", help="no instruction counts in the peers table")
    ap.add_argument("--peers-only", action="store_true", help="only the peers table (into --out's earlier results)")
    ap.add_argument("--out", default=str(Path(__file__).with_name("results.json")))
    ap.add_argument("--docs", type=section_file("peers"), default=str(DOCS),
                    help="the markdown file whose peers section is rewritten")
    ap.add_argument("--readme", type=section_file(readme.SECTION), default=str(README),
                    help="the markdown file whose performance paragraph is rewritten (not with --peers-only)")
    args = ap.parse_args(argv)
    scenarios = ["hgo-do"] if args.quick else SCENARIOS
    sizes = [n for n in BATCH_SIZES if not args.quick or n <= 1000]
    results = {"machine": machine(), "repeats": args.repeats, "quick": args.quick, "threads": args.threads}
    print(f"machine: {results['machine']['cpu']}, {results['machine']['cpus']} cpus, "
          f"{results['machine']['platform']}; SIMD lanes: {results['machine']['lanes']['lanes']}\n")
    command = "make bench" if argv is None and sys.argv[1:] == [] else "python bench/bench.py " + " ".join(
        sys.argv[1:] if argv is None else argv)
    if args.peers_only:           # the peers table alone, into the results of an earlier run
        old = json.loads(Path(args.out).read_text()) if Path(args.out).exists() else {}
        old["peers"] = peers_table.peers_section(args)
        old["peers"]["machine"], old["peers"]["command"] = results["machine"], command
        write_section(Path(args.docs), "peers", peers_table.markdown(old["peers"], results["machine"], command))
        Path(args.out).write_text(json.dumps(old, indent=2) + "\n")
        return
    results["scenarios"] = {name: scenario_rows(name, args.repeats) for name in scenarios}
    results["peers"] = peers_table.peers_section(args)
    write_section(Path(args.docs), "peers", peers_table.markdown(results["peers"], results["machine"], command))
    print()
    results["passive_pydy"] = passive_pydy.section(args.quick, not args.no_callgrind, command)
    results["batch"] = batch_section(args, sizes)
    results["models"] = models_section(args)
    results["extended_kernel"] = extended_section(args)
    results["controller_step_ns"] = controller_section(args)
    Path(args.out).write_text(json.dumps(results, indent=2) + "\n")
    print(f"\nwrote {args.out}")
    write_section(Path(args.readme), readme.SECTION, readme.paragraph(results))


if __name__ == "__main__":
    main()
