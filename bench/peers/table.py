"""The peers table of `make bench` (issue 16): exogen.simulate against every peer on hgo-do, one run.

Each peer is built, its final state at t = 30 s checked against
exogen.simulate's (relative max-norm deviation <= TOL, else that peer's row
is an error), then all are timed in interleaved rounds (the order rotating
each round), CPU ns per RK4 step of the timing thread (on a loaded machine
wall time counts the waits for a core) the median over the rounds and the ratio
simulate / peer the median of the rounds' ratios; then callgrind
instructions per RK4 step (the long run's less the short run's over the extra
steps) for exogen.simulate (bench/compare_builds.py's count) and the
compiled peers (in peer_run alone).
"""
import shutil
import statistics
import subprocess
import time
from pathlib import Path

import numpy as np

import exogen

from . import MODULES, Skipped, build, equations

ROOT = Path(__file__).resolve().parents[2]
TOL = 1e-12
SCENARIO = "hgo-do"
SIMULATE = "exogen.simulate"
#: exogen's loop as the peers run theirs: one Stepper.step(n) call, the final state only (no stored samples)
ADVANCE = "exogen Stepper.step(n), final state only"
#: callgrind: the short and the long run, in steps of h (the difference cancels start-up)
IR_STEPS = (1000, 11000)


def deviation(final, ref):
    """max |final - ref| / max |ref|: the relative deviation of a final state, in the max norm."""
    return float(np.max(np.abs(np.asarray(final) - ref)) / np.max(np.abs(ref)))


def built_peers(sc, ref, work):
    """{label: runner} of the peers that build and agree with ref; {label: info} of every peer."""
    runners, info = {}, {}
    for name in MODULES:
        label = __import__(f"{__package__}.{name}", fromlist=["LABEL"]).LABEL
        try:
            t0 = time.perf_counter()
            runner = build(name, work)
            final, _ = runner.run(sc, 1)
        except Skipped as e:
            print(f"  {label}: skipped: {e}")
            info[label] = {"skipped": str(e)}
            continue
        except subprocess.CalledProcessError as e:
            print(f"  {label}: ERROR: {' '.join(map(str, e.cmd[:3]))} failed: {(e.stderr or '').strip()[-400:]}")
            info[label] = {"error": f"build or run failed: {(e.stderr or '').strip()[-2000:]}"}
            continue
        dev = deviation(final, ref)
        info[label] = {"build_s": time.perf_counter() - t0, "final_state_rel_dev": dev}
        if not dev <= TOL:
            print(f"  {label}: ERROR: its final state differs from exogen.simulate's by {dev:.1e} relative "
                  f"(> {TOL:g}): row dropped")
            info[label]["error"] = f"final state deviates by {dev:.3e} relative (> {TOL:g})"
            continue
        runners[label] = runner
    return runners, info


def rounds_of(sc, runners, n_rounds):
    """n_rounds interleaved rounds: per round, ns per RK4 step of simulate and of every peer."""
    def simulate():
        t0 = time.thread_time()
        res = exogen.simulate(sc)
        dt = time.thread_time() - t0
        del res                          # its arrays freed after the clock stops (bench.py median_time)
        return dt / sc.n_steps * 1e9

    def advance():
        st = exogen.Stepper(sc)
        t0 = time.thread_time()
        st.step(sc.n_steps)
        return (time.thread_time() - t0) / sc.n_steps * 1e9

    fns = {SIMULATE: simulate, ADVANCE: advance, **{k: (lambda r=r: r.run(sc, 1)[1]) for k, r in runners.items()}}
    names = list(fns)
    out = []
    for i in range(n_rounds):
        order = names[i % len(names):] + names[:i % len(names)]
        out.append({k: fns[k]() for k in order})
    return out


def instructions(sc, runners, where):
    """Callgrind instructions per RK4 step of exogen.simulate and of the compiled peers ({} without valgrind)."""
    if shutil.which("valgrind") is None:
        print("  callgrind: skipped: valgrind is not installed")
        return {}
    from compare_builds import callgrind_ir, count_ir
    short, long = IR_STEPS
    extra = long - short
    h = sc.h
    a = callgrind_ir(ROOT / "src", f"simulate:{SCENARIO}:{short * h:g}", where)
    b = callgrind_ir(ROOT / "src", f"simulate:{SCENARIO}:{long * h:g}", where)
    out = {SIMULATE: None if a is None or b is None else (b - a) / extra}
    a = callgrind_ir(ROOT / "src", f"advance:{SCENARIO}:{short * h:g}", where)
    b = callgrind_ir(ROOT / "src", f"advance:{SCENARIO}:{long * h:g}", where)
    out[ADVANCE] = None if a is None or b is None else (b - a) / extra
    for label, r in runners.items():
        if hasattr(r, "argv"):
            a, b = (count_ir(r.argv(sc, 1, n), where, toggles=["peer_run*"]) for n in IR_STEPS)
            out[label] = None if a is None or b is None else (b - a) / extra
    return out


def peers_section(args):
    """The peers table: agreement, ns per RK4 step (interleaved rounds), instructions per step."""
    sc = exogen.load_scenario(SCENARIO)
    n_rounds = max(2 * args.repeats + 1, 5)
    print(f"\npeers, {SCENARIO} ({sc.duration:g} s at h = {sc.h:g} s, {sc.n_steps} RK4 steps), same equations; "
          f"final states checked to {TOL:g} relative; {n_rounds} interleaved rounds, medians")
    why = equations.supported(sc)
    if why:
        print(f"  skipped: {why}")
        return {"skipped": why}
    ref = exogen.simulate(sc).state[-1]
    work = ROOT / "build" / "peers"
    work.mkdir(parents=True, exist_ok=True)
    runners, info = built_peers(sc, ref, work)
    st = exogen.Stepper(sc)
    st.step(sc.n_steps)
    info = {ADVANCE: {"final_state_rel_dev": deviation(st.state, ref)}, **info}
    rounds = rounds_of(sc, runners, n_rounds)
    ir = instructions(sc, runners, work) if not args.no_callgrind else {}
    rows = []
    for label in [SIMULATE, *info]:
        r = {"what": label, **info.get(label, {})}
        if label in runners or label in (SIMULATE, ADVANCE):
            r["ns_per_step"] = statistics.median(x[label] for x in rounds)
            r["simulate_over_peer"] = statistics.median(x[SIMULATE] / x[label] for x in rounds)
            r["advance_over_peer"] = statistics.median(x[ADVANCE] / x[label] for x in rounds)
            r["ir_per_step"] = ir.get(label)
        rows.append(r)
    print(f"  {'':44s} {'ns/step':>9s} {'simulate/peer':>14s} {'step(n)/peer':>13s} {'Ir/step':>9s} "
          f"{'final vs simulate':>18s}")
    for r in rows:
        if "ns_per_step" in r:
            ir_s = f"{r['ir_per_step']:9.0f}" if r.get("ir_per_step") is not None else f"{'-':>9s}"
            dev = f"{r['final_state_rel_dev']:18.1e}" if "final_state_rel_dev" in r else f"{'':18s}"
            print(f"  {r['what']:44s} {r['ns_per_step']:9.1f} {r['simulate_over_peer']:14.2f} "
                  f"{r['advance_over_peer']:13.2f} {ir_s} {dev}")
    return {"scenario": SCENARIO, "rounds": n_rounds, "tolerance": TOL, "ir_steps": IR_STEPS, "rows": rows}


def markdown(result, machine, command):
    """The peers table as markdown (docs/benchmarks.md)."""
    lines = [f"Measured by `{command}` on {machine['cpu']} ({machine['cpus']} cpus, {machine['platform']}), "
             f"one thread; {result.get('scenario', SCENARIO)}, 30 s at 1 ms."]
    if "skipped" in result:
        return "\n".join(lines + ["", f"Skipped: {result['skipped']}."]) + "\n"
    lines += ["", "| what | ns per RK4 step | simulate / peer (time) | step(n) / peer (time) | instructions per step "
              "| final state vs simulate |", "|---|---:|---:|---:|---:|---:|"]
    for r in result["rows"]:
        if "ns_per_step" not in r:
            lines.append(f"| {r['what']} | {r.get('skipped') or r.get('error')} | | | | |")
            continue
        ir = f"{r['ir_per_step']:,.0f}" if r.get("ir_per_step") is not None else "-"
        dev = f"{r['final_state_rel_dev']:.1e}" if "final_state_rel_dev" in r else "(reference)"
        ratio = f"{r['advance_over_peer']:.2f}" if "advance_over_peer" in r else "-"
        lines.append(f"| {r['what']} | {r['ns_per_step']:.0f} | {r['simulate_over_peer']:.2f} | {ratio} | {ir} | {dev} |")
    lines += ["", f"ns per step: CPU time of the running thread (simulate's result freed after the clock stops), medians of {result['rounds']} interleaved rounds; simulate / peer: the median of the "
              f"rounds' ratios (< 1: exogen faster); step(n) / peer: the same for one Stepper.step(n_steps) call, "
              f"which like the peers keeps the final state only (simulate stores the state and outputs of every "
              f"step); instructions: callgrind, ({IR_STEPS[1]}-step run - "
              f"{IR_STEPS[0]}-step run) / {IR_STEPS[1] - IR_STEPS[0]}, in the compiled run function only; "
              f"final state: max |x - x_simulate| / max |x_simulate| at t = 30 s."]
    return "\n".join(lines) + "\n"
