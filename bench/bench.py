"""Generated kernels against the numpy reference (`make bench`): prints a table, writes bench/results.json.

Per scenario, 30 s at h = 1 ms, median of 5 runs in this one process:
compiled loop (simulate), Python loop over the compiled step (Stepper), the
numpy reference loop, and scipy's solve_ivp (RK45, rtol 1e-8, atol 1e-10) on
the numpy right-hand side. Then the batch: simulate_batch against the batched
numpy reference with jittered parameters, for N runs of BATCH_DURATION, in
interleaved rounds (each round times all three), the speed-ups the median of
the rounds' ratios. Single-threaded unless --threads is given. Ratios are
within one run.
"""
import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

import exogen
from exogen import _chain, reference, sampled

SCENARIOS = ["nominal", "do-full-state", "hgo-do", "hgo-do-fb"]
BATCH_SIZES = [1, 10, 100, 1000, 10000]
BATCH_DURATION = 1.0
CONTROLLER_CALLS = 200000


def median_time(fn, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def stepper_loop(sc):
    st = exogen.Stepper(sc)
    step = st.step
    for _ in range(sc.n_steps):
        step()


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


def handwritten(sc):
    """bench/handwritten_hgo_do.c, built with exogen._core's flags: (final state, median ns per RK4 step)."""
    exe = Path(__file__).resolve().parents[1] / "build" / "handwritten_hgo_do"
    exe.parent.mkdir(exist_ok=True)
    src = Path(__file__).with_name("handwritten_hgo_do.c")
    subprocess.run(["gcc", "-std=c99", "-O3", "-fno-math-errno", str(src), "-o", str(exe), "-lm"], check=True)
    p = sc.params()
    c, r = p["ctrl"], sc.data
    nums = [*c["m"], *c["l"], *c["d"], *c["I"], c["g"], *p["kp"], *p["kd"], *p["alpha"], *p["theta"],
            *p["ref_amp"], *p["ref_freq"], *p["ref_offset"], *p["k"].ravel(), *p["r"].ravel(), *p["tau_load"],
            p["t_on"], sc.h, sc.duration, *sc.initial_state()]
    assert r["controller"]["hgo_uses_tauhat"] is False and sc.mode == "hgo-do" and not r.get("plant")
    out = subprocess.run([str(exe), *map(repr, map(float, nums))], check=True, capture_output=True, text=True)
    state, ns = out.stdout.split("\n")[:2]
    return np.array(state.split(), dtype=float), float(ns)


def jittered(sc, n, rng):
    p = np.repeat(sc.params()[None], n)
    for where in ("plant", "ctrl"):
        p[where]["m"] *= rng.uniform(0.9, 1.1, (n, 2))
        p[where]["I"] *= rng.uniform(0.9, 1.1, (n, 2))
    p["tau_load"] *= rng.uniform(0.5, 1.5, (n, 2))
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
    out = {"what": name, "wall_s": seconds, "us_per_step": us, "steps_per_s": steps / seconds}
    if base is not None or ratio is not None:
        out["speedup_vs_numpy"] = base / seconds if ratio is None else ratio
    return out


def fmt(r):
    sp = f"{r['speedup_vs_numpy']:10.1f}x" if "speedup_vs_numpy" in r else f"{'':11s}"
    return f"  {r['what']:38s} {r['wall_s']:10.4f} {r['us_per_step']:12.4f} {r['steps_per_s']:14.4g} {sp}"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--threads", type=int, default=1, help="simulate_batch threads (default 1)")
    ap.add_argument("--quick", action="store_true", help="hgo-do only, batch up to N = 1000")
    ap.add_argument("--out", default=str(Path(__file__).with_name("results.json")))
    args = ap.parse_args(argv)
    scenarios = ["hgo-do"] if args.quick else SCENARIOS
    sizes = [n for n in BATCH_SIZES if not args.quick or n <= 1000]
    head = f"  {'':38s} {'wall [s]':>10s} {'us/RK4 step':>12s} {'RK4 steps/s':>14s} {'vs numpy':>11s}"
    results = {"machine": {"python": sys.version.split()[0], "numpy": np.__version__, "platform": platform.platform(),
                           "cpus": os.cpu_count()}, "repeats": args.repeats, "scenarios": {}, "batch": {}}
    for name in scenarios:
        sc = exogen.load_scenario(name)
        n = sc.n_steps
        exogen.simulate(sc)                       # warm up
        t_np = median_time(lambda: reference.simulate(sc, store=False), args.repeats)
        nfev = solve_ivp_run(sc)
        rows = [row("simulate (compiled loop)", median_time(lambda: exogen.simulate(sc), args.repeats), n, t_np),
                row("Stepper.step() from Python", median_time(lambda: stepper_loop(sc), args.repeats), n, t_np),
                row("numpy reference loop", t_np, n, t_np),
                row(f"solve_ivp RK45 (numpy rhs, {nfev} rhs evals)",
                    median_time(lambda: solve_ivp_run(sc), args.repeats), n, t_np)]
        rows[-1]["rhs_evals"] = nfev
        if name == "hgo-do":
            final, ns = handwritten(sc)
            deviation = float(np.abs(final - exogen.simulate(sc).state[-1]).max())
            rows.append(row("hand-written C (bench/handwritten_hgo_do.c)", ns * 1e-9 * n, n, t_np))
            rows[-1]["final_state_vs_simulate"] = deviation
            rows[-1]["simulate_vs_handwritten"] = rows[0]["us_per_step"] / rows[-1]["us_per_step"]
        results["scenarios"][name] = rows
        print(f"{name}: {sc.duration:g} s at h = {sc.h:g} s ({n} RK4 steps), median of {args.repeats}\n{head}")
        for r in rows:
            print(fmt(r))
        if name == "hgo-do":
            print(f"  simulate / hand-written C: {rows[-1]['simulate_vs_handwritten']:.2f}x; final states agree to "
                  f"{rows[-1]['final_state_vs_simulate']:.1e}")
    sc = exogen.load_scenario("hgo-do", [f"simulation.duration={BATCH_DURATION}"])
    rng = np.random.default_rng(0)
    print(f"\nbatch, hgo-do, {BATCH_DURATION:g} s per run ({sc.n_steps} steps), jittered mass/inertia/load, "
          f"threads = {args.threads}; {args.repeats} interleaved rounds (3 at N = 10000), medians\n{head}")
    for n in sizes:
        p = jittered(sc, n, rng)
        x0 = exogen.batch.initial_states(sc, p)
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
        results["batch"][str(n)] = rows
        for r in rows:
            print(fmt(r))
    print(f"\nper model (models/*.toml): the full 2-DoF build (exo_), the same leg in its own namespace (exo2_, "
          f"exogen._chain), the 3-DoF leg (exo3_); median of {args.repeats}\n{head}")
    results["models"] = {}
    for two, three in (("nominal", "exo3-nominal"), ("hgo-do-fb", "exo3-hgo-do-fb")):
        sc2, sc3 = exogen.load_scenario(two), exogen.load_scenario(three)
        p2 = np.zeros((), _chain.params_dtype("exo2"))
        for field in p2.dtype.names:
            p2[field] = sc2.params()[field]
        x2 = sc2.initial_state()
        own = (lambda: _chain.run("exo2", sc2.kernel_mode, p2, x2, sc2.h, sc2.n_steps, 1, sc2.k_on))
        rows = [row(f"{two} exo_ (simulate)", median_time(lambda: exogen.simulate(sc2), args.repeats), sc2.n_steps),
                row(f"{two} exo2_ (_chain.run)", median_time(own, args.repeats), sc2.n_steps),
                row(f"{three} exo3_ (simulate)", median_time(lambda: exogen.simulate(sc3), args.repeats),
                    sc3.n_steps)]
        results["models"][two] = rows
        for r in rows:
            print(fmt(r))
    print(f"\nembedded controller step (generated/exo_controller*.c), {CONTROLLER_CALLS} calls in a C loop, "
          f"median of {args.repeats}")
    results["controller_step_ns"] = {}
    for name in SCENARIOS:
        sc = exogen.load_scenario(name, ["controller.rate_hz=1000"])
        cp = sampled.controller_params(sc)
        for single in (False, True):
            ns = median_time(lambda: exogen._core.time_controller(cp, single, CONTROLLER_CALLS),
                             args.repeats) / CONTROLLER_CALLS * 1e9
            label = f"{cp['config']:10s} {'float' if single else 'double':6s}"
            results["controller_step_ns"][label.replace("  ", " ").strip()] = ns
            print(f"  {label} {ns:8.1f} ns per step ({ns / 1e6 * 100:.4f} % of a 1 kHz period)")
    Path(args.out).write_text(json.dumps(results, indent=2) + "\n")
    print(f"\nwrote {args.out}")


if __name__ == "__main__":
    main()
