"""Hypothesis fuzz of the scenario loader and of the array arguments of every public call (issue 13).

Each fuzz runs in a subprocess, so that a crash of the interpreter (a
segfault, an abort) fails the test instead of killing pytest. Allowed
outcomes of a bad input: a result, or exogen.ScenarioError, ValueError,
TypeError, KeyError or SimulationDiverged with a one-line message.
"""
import subprocess
import sys
import textwrap

import pytest

pytest.importorskip("hypothesis")

PRELUDE = '''
import math, sys
import numpy as np
from hypothesis import given, settings, strategies as st, HealthCheck
import exogen
from exogen import models

ALLOWED = (exogen.ScenarioError, ValueError, TypeError, KeyError, exogen.SimulationDiverged)
CFG = settings(max_examples=int(sys.argv[1]), deadline=None, suppress_health_check=list(HealthCheck),
               derandomize=True)
numbers = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**30, 10**30),
                    st.just(10**400), st.booleans(), st.text(max_size=3), st.none())
arrays = st.one_of(numbers, st.lists(numbers, max_size=12), st.lists(st.lists(numbers, max_size=4), max_size=4),
                   st.builds(lambda n, v: np.full(n, v), st.integers(0, 12), st.floats(-1e3, 1e3)),
                   st.builds(lambda n: np.zeros(n, dtype=np.int8), st.integers(0, 12)),
                   st.builds(lambda s: np.zeros(s), st.tuples(st.integers(0, 4), st.integers(0, 4))))


def survive(fn, *args, **kwargs):
    """Call fn; an allowed exception must carry a one-line message."""
    try:
        return fn(*args, **kwargs)
    except ALLOWED as e:
        assert "\\n" not in str(e).strip(), repr(e)
        return None
'''

SCENARIOS = PRELUDE + '''
keys = st.sampled_from(["mode", "model", "model_file", "gains", "name", "parameters.m", "parameters.g",
                        "controller.alpha", "controller.theta", "controller.rate_hz", "controller.kp",
                        "initial.x", "initial.xhat", "interaction.k", "interaction.r", "interaction.delay",
                        "disturbance.t_on", "disturbance.tau_load", "simulation.h", "simulation.duration",
                        "plant.friction_b", "actuator.tau_max", "sensor.noise_std_rad", "reference.amp",
                        "bogus.key", "controller"])


@CFG
@given(st.sampled_from(exogen.available()), st.dictionaries(keys, arrays, max_size=4))
def fuzz(name, overrides):
    doc = {}
    for k, v in sorted(overrides.items()):
        section, _, sub = k.partition(".")
        if not sub:
            doc[section] = v
        elif isinstance(doc.setdefault(section, {}), dict):
            doc[section][sub] = v
    survive(exogen.load_scenario, name, doc)
    survive(exogen.load_scenario, name, [f"{k}={v!r}" for k, v in overrides.items()])
    survive(exogen.scenario.from_document, doc)


fuzz()
'''

ARRAYS = PRELUDE + '''
sc2 = exogen.load_scenario("hgo-do-fb", ["simulation.duration=0.05"])
sc3 = exogen.load_scenario("exo3-do-full-state", ["simulation.duration=0.05"])


@CFG
@given(st.sampled_from(["exo2", "exo3"]), arrays, arrays, arrays)
def fuzz_model(name, a, b, c):
    m = exogen.model(name)
    for call in (lambda: m.M(a), lambda: m.G(a), lambda: m.J(a), lambda: m.foot(a), lambda: m.c(a, b),
                 lambda: m.qddot(a, b, c), lambda: m.M(a, m=b), lambda: m.params(m=a, g=b),
                 lambda: m.closed_loop("hgo_do", 0.0, a, m.params(), qdel=b),
                 lambda: m.closed_loop("nominal", a, np.zeros(2 * m.n), m.params()),
                 lambda: m.M(np.zeros(m.n), params=a)):
        survive(call)


@CFG
@given(st.sampled_from([sc2, sc3]), arrays, arrays, st.integers(-3, 40), arrays)
def fuzz_batch(sc, x0, field, n, threads):
    p = np.repeat(sc.params()[None], max(1, min(n, 20)))
    survive(exogen.simulate_batch, sc, p, x0=x0)
    survive(exogen.simulate_batch, sc, p, x0=x0, simd=True)
    survive(exogen.simulate_batch, sc, p, threads=threads)
    survive(exogen.simulate_batch, sc, x0)
    q = p.copy()
    try:
        q["alpha"] = field
    except (ValueError, TypeError, OverflowError):
        return
    survive(exogen.simulate_batch, sc, q, simd=True)


@CFG
@given(st.sampled_from(["exo2", "exo3"]), arrays, arrays, arrays, arrays)
def fuzz_controller(name, q, w, ref, gains):
    n = exogen.model(name).n
    c = survive(exogen.Controller, name, q, kp=gains, kd=5.0, alpha=8.0, theta=30.0, Ts=1e-3, tau_max=w)
    c = c or exogen.Controller(name, np.zeros(n), kp=10.0, kd=5.0, alpha=8.0, theta=30.0, Ts=1e-3)
    survive(c.step, q, w, ref, ref, ref)
    survive(c.step, q)
    survive(c.set_observer, q)
    survive(c.reset, w)


@CFG
@given(st.sampled_from([sc2, sc3]), st.one_of(st.integers(-5, 100), numbers))
def fuzz_stepper(sc, n):
    s = exogen.Stepper(sc)
    survive(s.step, n)
    survive(exogen.simulate, sc, decimate=n)


@CFG
@given(st.sampled_from([sc2, sc3]), arrays, arrays, st.one_of(st.integers(-5, 100), numbers))
def fuzz_plant(sc, tau, x, n):
    p = exogen.Plant(sc)
    survive(p.step, tau)
    survive(p.step, tau, n)
    survive(p.set_state, x)
    survive(exogen.Plants(sc, 2).step, tau)
    survive(exogen.to_control, sc, 0.0, x)


fuzz_model()
fuzz_batch()
fuzz_controller()
fuzz_stepper()
fuzz_plant()
'''


INTEGRATOR = PRELUDE + '''
import time, warnings
from exogen.errors import ShortWindowWarning
SEED = int(sys.argv[2]) if len(sys.argv) > 2 else 0
RUN = settings(CFG, derandomize=SEED == 0, database=None)
count = {"valid": 0, "all": 0}

# plausible values (most examples are valid scenarios that reach RK4), now and then one hostile one
plausible = {"parameters.m": st.floats(0.3, 8.0), "parameters.l": st.floats(0.3, 0.6),
             "plant.m": st.floats(0.3, 8.0), "controller.Tp": st.floats(0.2, 1.5),
             "controller.alpha": st.floats(1.0, 60.0), "controller.theta": st.floats(5.0, 200.0),
             "interaction.r": st.floats(0.0, 0.05).map(lambda r: [[r, r]] * 2),
             "disturbance.tau_load": st.floats(-20.0, 20.0), "plant.friction_b": st.floats(0.0, 2.0),
             "actuator.tau_max": st.floats(5.0, 200.0), "reference.amp": st.floats(0.0, 1.0),
             "initial.x": st.lists(st.floats(-0.5, 0.5), min_size=4, max_size=4)}
hostile = st.sampled_from(list(plausible)).flatmap(lambda k: st.tuples(st.just(k), numbers))


@RUN
@given(st.sampled_from(["nominal", "hgo-do", "hgo-do-fb", "do-full-state"]),
       st.dictionaries(st.sampled_from(list(plausible)), st.none(), max_size=5).flatmap(
           lambda ks: st.fixed_dictionaries({k: plausible[k] for k in ks})),
       st.sampled_from([0.001, 0.002, 0.005]), st.integers(10, 200), st.one_of(st.none(), st.none(), st.none(), hostile))
def fuzz_integrator(base, values, h, steps, bad):
    doc = {"simulation": {"h": h, "duration": h * steps}, "disturbance": {"t_on": h * (steps // 2)}}
    items = list(values.items()) + ([bad] if bad is not None else [])
    for k, v in items:
        section, _, sub = k.partition(".")
        doc.setdefault(section, {})[sub] = v
    count["all"] += 1
    sc = survive(exogen.load_scenario, base, doc)
    if sc is None:
        return
    count["valid"] += 1
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ShortWindowWarning)
        res = survive(exogen.simulate, sc)
        assert res is None or (res.t[-1] == sc.n_steps * sc.h and np.all(np.isfinite(res.x)))
        p = np.repeat(sc.params()[None], 3)
        p["t_on"][1] = np.inf
        batch = survive(exogen.simulate_batch, sc, p)
        if batch is not None and res is not None:
            assert np.array_equal(batch.final_state[0], res.state[-1])


fuzz_integrator()
print(f"valid {count['valid']} of {count['all']}")
assert count["valid"] >= count["all"] / 2, count
'''


@pytest.mark.parametrize("what, script, examples", [("scenario loader", SCENARIOS, 300),
                                                     ("array arguments", ARRAYS, 150),
                                                     ("integrator", INTEGRATOR, 60)],
                         ids=["scenarios", "arrays", "integrator"])
def test_fuzz_never_crashes_the_interpreter(what, script, examples):
    res = subprocess.run([sys.executable, "-c", textwrap.dedent(script), str(examples)], capture_output=True,
                         text=True, timeout=600)
    errors = [line for line in res.stderr.splitlines() if "Error" in line][-3:]
    assert res.returncode == 0, f"{what}: exit {res.returncode}: {errors}\n{res.stderr[-2000:]}"
    if what == "integrator":
        valid, total = map(int, res.stdout.split()[1::2])
        print(res.stdout.strip())
        assert total == examples and valid >= total / 2


def fuzz_for(seconds, examples=200):
    """`make fuzz`: the integrator's property test in rounds of `examples` with fresh seeds until `seconds`
    have passed; exit 1 at the first failing round."""
    import time
    start, seed, valid, total = time.monotonic(), 1, 0, 0
    while time.monotonic() - start < seconds:
        res = subprocess.run([sys.executable, "-c", textwrap.dedent(INTEGRATOR), str(examples), str(seed)],
                             capture_output=True, text=True)
        if res.returncode != 0:
            print(f"round {seed}: exit {res.returncode}\n{res.stderr[-3000:]}", file=sys.stderr)
            return 1
        v, t = map(int, res.stdout.split()[1::2])
        valid, total, seed = valid + v, total + t, seed + 1
        print(f"round {seed - 1}: valid {v} of {t}; {valid} of {total} in {time.monotonic() - start:.0f} s",
              flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(fuzz_for(float(sys.argv[1]) if len(sys.argv) > 1 else 300.0))
