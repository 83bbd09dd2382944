"""The README's performance paragraph, from bench/results.json (bench.py writes it; tests/test_bench_docs.py
checks that the README's is the one its results give)."""
import textwrap

SECTION = "performance"


def _rows(rows):
    return {r["what"]: r for r in rows}


def paragraph(results: dict, width: int = 78) -> str:
    """The paragraph between the README's <!-- performance:begin --> and <!-- performance:end -->, in lines
    of at most `width` characters."""
    m, hgo = results["machine"], _rows(results["scenarios"]["hgo-do"])
    sim, one = hgo["simulate (compiled loop)"], hgo["Stepper.step() from Python, one step a call"]
    adv = hgo["Stepper.step(n), the whole run in one call"]
    rows = _rows(results["peers"]["rows"])
    peers = [w for w in rows if not w.startswith("exogen")]
    sym = rows[next(w for w in peers if w.startswith("SymForce"))]
    span = {k: (min(rows[w][k] for w in peers), max(rows[w][k] for w in peers))
            for k in ("simulate_over_peer", "advance_over_peer")}
    own = rows["exogen.simulate"]["ir_per_step"], rows["exogen Stepper.step(n), final state only"]["ir_per_step"]
    simd = _rows(results["batch"]["1000"])["simulate_batch N=1000 simd=True"]
    lanes = m["lanes"]
    command = "`make bench`" if not results["quick"] else "`bench/bench.py --quick`"
    text = (
        f"Performance, from one {command} run on a {m['cpus']}-core {m['cpu']} (x86 family "
        f"{m['family']}, `{lanes['lanes']}` lanes; hgo-do, 30 s at h = 1 ms): `simulate` takes "
        f"{sim['ns_per_step']:.1f} ns per RK4 step, {sim['speedup_vs_numpy']:.1f}x faster than the numpy "
        f"reference loop, `Stepper.step()` {one['ns_per_step']:.1f} ns a call and `Stepper.step(n)` "
        f"{adv['ns_per_step']:.1f} ns a step. In its peers table (same equations, final states agreeing to "
        f"1e-12) `simulate`, which stores every step, takes {'%.2f-%.2f' % span['simulate_over_peer']} of the "
        f"time of numba, CasADi and SymForce generated code and a hand-written C loop, which keep the final "
        f"state only; `Stepper.step(n)`, which keeps the final state only too, takes "
        f"{'%.2f-%.2f' % span['advance_over_peer']} of it (SymForce: {sym['simulate_over_peer']:.2f} and "
        f"{sym['advance_over_peer']:.2f}), at {own[0]:,.0f} and {own[1]:,.0f} instructions per step "
        f"(callgrind) against SymForce's {sym['ir_per_step']:,.0f}. The SIMD batch "
        f"(`simulate_batch(simd=True)`, 1,000 one-second runs, one thread, {lanes['width']} runs per group) runs "
        f"{simd['steps_per_s'] / 1e6:.1f} M RK4 steps per second, {simd['speedup_vs_numpy']:.1f}x the batched "
        f"numpy reference. The tables, the peers and the machine are in "
        f"[docs/benchmarks.md](docs/benchmarks.md).")
    return textwrap.fill(text, width, break_on_hyphens=False, break_long_words=False) + "\n"
