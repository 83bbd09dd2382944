"""One model path (issue 12): every model file gets every feature, through the same loop.

Each feature on exo2 and exo3: plant friction and actuator limit, exact
delays, the momentum DO, the Stepper, the scalar and SIMD batch, sweeps; a
parameter's one way from scenario to record to kernel; and a model file the
repository does not ship (a 4-link chain), derived, built and run in a copy.
"""
import json
import os
import re
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import exogen
from derive.model_file import load_model
from exogen.sim import reference
from exogen.results.metrics import indices
from exogen.sweep import draws, load_spec, sweep

from conftest import ROOT, run_loop, assert_lanes_match_scalar

BASES = {"exo2": "do-full-state", "exo3": "exo3-do-full-state"}
NOMINAL = {"exo2": "nominal", "exo3": "exo3-nominal"}


def rows(name, value):
    """A TOML matrix of `value`, two per joint of model `name` (interaction.k, interaction.r)."""
    return "[" + ", ".join([f"[{value!r}, {value!r}]"] * exogen.model(name).n) + "]"


def chain_energy(spec, p, x):
    """T + V of a planar chain from its absolute angles, written out here (not from derive/), per sample."""
    pl, n = p["plant"], spec.n
    q, qd = x[:, 0:2 * n:2], x[:, 1:2 * n:2]
    phi = np.cumsum(np.array(spec.chain.signs) * q + np.array([float(r) for r in spec.chain.rest]), axis=1)
    phid = np.cumsum(np.array(spec.chain.signs) * qd, axis=1)
    joint, joint_v = np.zeros((len(x), 2)), np.zeros((len(x), 2))
    E = np.zeros(len(x))
    for i in range(n):
        axis = np.column_stack([np.sin(phi[:, i]), -np.cos(phi[:, i])])
        axis_d = np.column_stack([np.cos(phi[:, i]), np.sin(phi[:, i])]) * phid[:, i:i + 1]
        v = joint_v + pl["d"][i] * axis_d
        E += 0.5 * pl["m"][i] * np.sum(v**2, axis=1) + 0.5 * pl["I"][i] * phid[:, i] ** 2
        E += pl["m"][i] * pl["g"] * (joint[:, 1] + pl["d"][i] * axis[:, 1])
        joint, joint_v = joint + pl["l"][i] * axis, joint_v + pl["l"][i] * axis_d
    return E


# --- the public names ---------------------------------------------------------

def test_public_names_are_the_functions_in_any_access_order():
    """exogen.simulate is the function even when exogen.Stepper (same module) is read first."""
    code = "import exogen; exogen.Stepper; exogen.Result; print(callable(exogen.simulate), callable(exogen.sweep))"
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert res.stdout.split() == ["True", "True"], res.stdout + res.stderr


# --- each feature on exo2 and exo3 --------------------------------------------

@pytest.mark.parametrize("name", ["exo2", "exo3"])
def test_actuator_limit_is_respected_and_reached(name):
    sc = exogen.load_scenario(BASES[name], ["simulation.duration=15.0"])
    free = exogen.simulate(sc)
    limit = 0.6 * np.abs(free.tau).max(axis=0)
    res = exogen.simulate(sc.replace({"actuator": {"tau_max": limit.tolist()}}))
    assert np.array_equal(res.scenario.params()["tau_max"], limit)
    assert np.all(np.abs(res.tau) <= limit * (1 + 1e-15))
    at = np.abs(res.tau) >= limit * (1 - 1e-12)
    assert np.all(at.any(axis=0)) and not at.all()                # every joint hits it, not always
    assert np.abs(res.x - free.x).max() > 1e-3                    # and the plant feels it


@pytest.mark.parametrize("name", ["exo2", "exo3"])
def test_friction_dissipates_energy_in_the_passive_plant(name):
    """The extended passive loop: T + V never rises and falls markedly; without friction it stays."""
    spec = load_model(ROOT / "models" / f"{name}.toml")
    m = exogen.model(name)
    p = m.params()
    p["k"] = 0.0
    x0 = np.zeros(2 * m.n)
    x0[0::2], x0[1::2] = 0.6, np.linspace(1.0, -1.0, m.n)
    ideal = run_loop(name, "passive", p, x0, 1e-3, 5000, 10, 10**9)[1]
    p["friction_b"], p["friction_fc"] = 0.05, 0.02
    _, x, _, _, bad = run_loop(name, "passive", p, x0, 1e-3, 5000, 10, 10**9, extended=True)
    assert bad is None
    E, E_ideal = chain_energy(spec, p, x), chain_energy(spec, p, ideal)
    scale = np.abs(E).max()
    assert np.abs(E_ideal - E_ideal[0]).max() < 1e-8 * scale
    assert np.diff(E).max() <= 1e-9 * scale
    assert E[0] - E[-1] > 0.05 * (E[0] - chain_energy(spec, p, np.zeros((1, 2 * m.n)))[0])


def interaction_error(taylor, exact):
    """max |Taylor - exact| of the interaction torque (tau_d less the load) after t_on, relative to its size."""
    load = np.array(exact.scenario.data["disturbance"]["tau_load"])
    on = exact.t >= exact.scenario.t_on
    a, b = (taylor.tau_d - load)[on], (exact.tau_d - load)[on]
    return np.abs(a - b).max() / np.abs(b).max()


@pytest.mark.parametrize("name", ["exo2", "exo3"])
def test_exact_delays_agree_with_taylor_as_r_goes_to_zero(name):
    sc = exogen.load_scenario(BASES[name], ["simulation.duration=15.0"])
    errs = []
    for r in (0.1, 0.05, 0.025):
        R = sc.replace([f"interaction.r={rows(name, r)}"])
        errs.append(interaction_error(exogen.simulate(R), exogen.simulate(R.replace(["interaction.delay=exact"]))))
    errs = np.array(errs)
    assert np.all(errs[:-1] / errs[1:] > 2.5), errs                 # the Taylor error is r^2/2 qddot
    assert errs[-1] < 1e-3, errs


@pytest.mark.parametrize("name", ["exo2", "exo3"])
def test_momentum_do_rejects_the_load(name):
    nominal = exogen.simulate(exogen.load_scenario(NOMINAL[name]))
    mom = exogen.simulate(exogen.load_scenario(BASES[name], ["controller.do=momentum"]))
    assert mom.scenario.kernel_mode == "do_full_state_momentum"
    late = lambda r: np.sqrt(np.mean(r.error[r.t >= r.scenario.t_on + 5] ** 2, axis=0))   # noqa: E731
    assert np.all(late(mom) < 0.1 * late(nominal)), (late(mom), late(nominal))


def stepped(sc):
    """Every state and output of a Stepper run, one step a call for the first 100, then in chunks."""
    st = exogen.Stepper(sc)
    states, outputs = [st.state], [st.outputs()]
    while st.k < sc.n_steps:
        assert st.step(1 if st.k < 100 else 7) >= 1
        states.append(st.state)
        outputs.append(st.outputs())
    return st, np.array(states), np.array(outputs)


@pytest.mark.parametrize("name, extra", [("exo3", []), ("exo3", ["interaction.delay=exact"]),
                                         ("exo2", ["interaction.delay=exact", "controller.do=momentum"]),
                                         ("exo3", ["plant.friction_b=0.1", "actuator.tau_max=3.0"])])
def test_stepper_equals_simulate_bit_for_bit(name, extra):
    sc = exogen.load_scenario(BASES[name], ["simulation.duration=10.5", *extra])   # spans the load step
    res = exogen.simulate(sc)
    st, states, outputs = stepped(sc)
    k = np.concatenate([np.arange(100), np.arange(100, sc.n_steps + 1, 7)])
    k = np.append(k, sc.n_steps) if k[-1] != sc.n_steps else k
    assert np.array_equal(states, res.state[k])
    n = exogen.model(name).n
    assert np.array_equal(outputs[:, :n], res.tau[k]) and np.array_equal(outputs[:, n:2 * n], res.tau_d[k])
    assert np.array_equal(outputs[:, 2 * n:3 * n], res.tauhat[k])
    assert st.t == res.t[-1] and st.step() == 0


MIXED = [{}, {"plant": {"friction_b": 0.2}}, {"actuator": {"tau_max": 2.0}},
         {"plant": {"friction_fc": 0.1}, "disturbance": {"tau_load": 1.0}}, {"disturbance": {"tau_load": 0.2}}]


def mixed_records(sc):
    """Records of sc with each of MIXED applied (ideal and extended), and the scenarios they are."""
    scs = [sc.replace(over) for over in MIXED]
    return np.array([s.params() for s in scs]), scs


@pytest.mark.parametrize("name", ["exo2", "exo3"])
def test_scalar_batch_equals_simulate_per_run_bit_for_bit(name):
    sc = exogen.load_scenario(BASES[name], ["simulation.duration=11.0"])
    p, scs = mixed_records(sc)
    b = exogen.simulate_batch(sc, p, trajectories=True, threads=2)
    for i, s in enumerate(scs):
        r = exogen.simulate(s)
        assert np.array_equal(b.states[i], r.state), i
        on = r.t >= s.t_on
        assert np.allclose(b.rmse_on[i], indices(r.t[on], r.error[on])["rmse"], rtol=1e-12, atol=0)


@pytest.mark.parametrize("mode", ["do-full-state", "hgo-do", "nominal"])
def test_exo3_simd_batch_equals_the_scalar_batch_to_1e12(mode):
    sc = exogen.load_scenario(BASES["exo3"], [f"mode={mode}", "simulation.duration=12.0"])
    rng = np.random.default_rng(12)
    for p in (np.repeat(sc.params()[None], 11), mixed_records(sc)[0]):
        p = p.copy()
        p["tau_load"] *= rng.uniform(0.5, 2.0, p["tau_load"].shape)
        p["plant"]["m"] *= rng.uniform(0.9, 1.1, p["plant"]["m"].shape)
        assert_lanes_match_scalar(sc, p)


def test_sweep_on_an_exo3_base_equals_its_own_simulations(tmp_path):
    path = tmp_path / "exo3-sweep.toml"
    path.write_text(textwrap.dedent('''\
        base = "exo3-do-full-state"
        set = ["simulation.duration=11.0"]
        samples = 6
        seed = 3
        [[vary]]
        key = "plant.m"
        dist = "uniform"
        low = 0.8
        high = 1.2
        '''))
    sp = load_spec(path)
    res = sweep(sp, threads=1)
    assert res.complete and len(res.rows) == 6
    inputs = draws(sp)
    for i in (0, 5):
        sc = sp.base.replace({"plant": {"m": inputs[i]["plant.m"]}})
        assert sc.model_file == "exo3"
        r = exogen.simulate(sc)
        on = r.t >= sc.t_on
        want = indices(r.t[on], r.error[on])["rmse"]
        assert np.allclose([res.rows[i][f"rmse_on{j + 1}"] for j in range(3)], want, rtol=1e-9, atol=0)


# --- one parameter, one way ----------------------------------------------------

def test_theta_travels_scenario_record_kernel_once():
    """controller.theta changes the record's theta and nothing else; the hgo_do kernel follows it as the
    numpy reference does at that theta, in the HGO's rows only."""
    sc = exogen.load_scenario("hgo-do")
    other = sc.replace(["controller.theta=[45.0, 20.0]"])
    a, b = sc.params(), other.params()
    assert b["theta"].tolist() == [45.0, 20.0] and a["theta"].tolist() != [45.0, 20.0]
    for f in a.dtype.names:
        assert np.array_equal(a[f], b[f]) == (f != "theta"), f
    m = exogen.model("exo2")
    x = np.array([0.3, -0.2, 0.5, 0.1, 0.31, -0.25, 0.48, 0.12, 0.4, -0.6])
    dx_a, _ = m.closed_loop("hgo_do", 10.5, x, a, True)
    dx_b, _ = m.closed_loop("hgo_do", 10.5, x, b, True)
    want, _ = reference.closed_loop("hgo_do", "lagrangian", 10.5, list(x), reference.prepare(b), 1.0)
    assert np.abs(dx_b - np.array(want)).max() <= 1e-12 * np.abs(want).max()
    changed = np.flatnonzero(dx_a != dx_b)
    assert changed.tolist() == [4, 5, 6, 7]                          # qhat, what: the HGO (eq. 27)


# --- a model file the repository does not ship ----------------------------------

SCENARIO4 = '''\
name = "chain4-do"
description = "the 4-link chain with the DO, full state"
model_file = "chain4.toml"
mode = "do-full-state"
gains = "chen"

[reference]
amp = [0.5, 0.6, 0.2, 0.1]
freq = [0.4, 0.7, 0.7, 0.5]
offset = [0.4, 0.8, 0.0, 0.1]

[controller]
Tp = 0.5
alpha = [8.0, 8.0, 8.0, 8.0]
theta = [30.0, 30.0, 30.0, 30.0]
hgo_uses_tauhat = true

[initial]
x = [0.1, 0.0, 0.1, 0.0, 0.0, 0.0, 0.1, 0.0]

[interaction]
delay = "taylor"
r = [[0.1, 0.1], [0.1, 0.1], [0.1, 0.1], [0.1, 0.1]]

[disturbance]
tau_load = [0.5, 0.1, 0.05, 0.02]
t_on = 5.0

[simulation]
h = 0.001
duration = 12.0
'''


def chain4_terms(spec, rng, count):
    """Random states and link parameters, and M, c, G there from sympy.physics.mechanics (test_chain)."""
    from test_chain import lagranges_terms
    f = lagranges_terms(spec.chain)
    points, want = [], []
    for _ in range(count):
        l = rng.uniform(0.2, 1.0, 4)
        links = {"m": rng.uniform(0.5, 5, 4), "l": l, "d": rng.uniform(-0.2, 1.2, 4) * l,
                 "d_perp": rng.uniform(-0.2, 0.2, 4) * l, "I": rng.uniform(0.01, 0.2, 4), "g": rng.uniform(9.0, 10.0)}
        q, w = rng.uniform(-np.pi, np.pi, 4), rng.uniform(-3, 3, 4)
        M, c, G = f(*q, *w, *(links[k][i] for k in ("m", "l", "d", "d_perp", "I") for i in range(4)), links["g"])
        points.append({"q": q.tolist(), "qdot": w.tolist(), "links": {k: np.asarray(v).tolist()
                                                                         for k, v in links.items()}})
        want.append([np.array(M, dtype=float), np.array(c, dtype=float).ravel(), np.array(G, dtype=float).ravel()])
    return points, want


def test_a_model_file_the_repository_does_not_ship(tmp_path):
    """A 4-link model file beside its scenario (model_file = "chain4.toml"), loaded by path by the installed
    exogen: derived and compiled into an empty cache, and every feature run on it (tests/chain4_checks.py)."""
    work, cache = tmp_path / "study", tmp_path / "cache"
    work.mkdir()
    (work / "chain4.toml").write_text((ROOT / "tests" / "data" / "chain4.toml").read_text())
    spec = load_model(work / "chain4.toml")
    points, want = chain4_terms(spec, np.random.default_rng(44), 1000)
    (work / "chain4-do.toml").write_text(SCENARIO4)
    (tmp_path / "points.json").write_text(json.dumps(points))
    res = subprocess.run([sys.executable, str(ROOT / "tests" / "chain4_checks.py"), str(work / "chain4-do.toml"),
                          str(tmp_path / "points.json")], cwd=tmp_path, capture_output=True, text=True,
                         env={**os.environ, "EXOGEN_CACHE": str(cache)}, timeout=900)
    assert res.returncode == 0, res.stderr[-3000:]
    r = json.loads(res.stdout)
    assert r["model_file"] == str(work / "chain4.toml") and r["n"] == 4 and "chain4" not in r["models"]
    assert r["library"].startswith(str(cache / "models" / "chain4-")), r["library"]
    check_chain4_runs(spec, r)
    for (M, c, G), got in zip(want, zip(r["terms"]["M"], r["terms"]["c"], r["terms"]["G"])):
        for a, b in zip((M, c, G), got):
            assert np.abs(np.array(b) - a).max() <= 1e-12 * max(np.abs(a).max(), 1e-300), (a, b)


def check_chain4_runs(spec, r):
    """What chain4_checks.py measured: every mode tracks, the DOs reject the load, the rest agrees."""
    modes = r["modes"]
    for mode in ("nominal", "do_full_state", "hgo_do", "do_full_state_momentum", "hgo_do_momentum"):
        assert modes[mode]["kernel_mode"] == mode and modes[mode]["finite"], mode
        assert np.all(np.array(modes[mode]["before"]) < 1e-3), (mode, modes[mode]["before"])
        if mode != "nominal":
            assert np.all(np.array(modes[mode]["after"]) < 0.2 * np.array(modes["nominal"]["after"])), mode
    assert not modes["passive"]["bad"]
    x = np.array(modes["passive"]["x"])
    pl = {k: np.array(v, dtype=float) for k, v in
          {"m": spec.m, "l": spec.l, "d": spec.d, "I": spec.I, "g": spec.g}.items()}
    E = chain_energy(spec, {"plant": pl}, x)
    assert np.ptp(x[:, 6]) > 0.3 and np.abs(E - E[0]).max() < 1e-8 * np.abs(E).max()
    assert r["stepper"] and r["stepper_exact"]
    b = r["batch"]
    assert b["scalar_equal"] and b["simd_ideal"] <= 1e-12, b
    # with friction and limit (one kernel family for the lanes) the loop's own 1-ulp sensitivity exceeds
    # 1e-12 (measured 1.9e-12): the lanes are held to 30x of it, as the printed hgo-do is (test_reference)
    assert b["simd_mixed"] <= max(1e-12, 30 * b["ulp_mixed"]), b
    errs = np.array(r["delays"])
    assert np.all(errs[:-1] / errs[1:] > 2.5) and errs[-1] < 5e-3, errs        # measured 2.1e-3 at r = 0.025
    assert r["limits"]["within"] and all(r["limits"]["hit"]) and r["limits"]["changed"] > 1e-3


#: issue 12's budget: the generated C of the models shipped (exo2 and exo3), each fully featured
GENERATED_C_LINES = 16_000


def test_generated_c_is_within_issue_12s_line_budget():
    files = sorted((ROOT / "generated").glob("*.c")) + sorted((ROOT / "generated").glob("*.h"))
    for model in ("exo2", "exo3"):          # fully featured: every kind of generated file of each model
        for kind in ("params.h", "kernels.c", "constants.c", "lanes.c", "controller.c", "controller_f32.c"):
            assert ROOT / "generated" / f"{model}_{kind}" in files
    lines = sum(f.read_text().count("\n") for f in files)          # as wc -l counts them
    assert lines <= GENERATED_C_LINES, f"generated C is {lines} lines, over issue 12's {GENERATED_C_LINES}"


#: issue 28's budget (item 6): the generated C (.c + .h) of each shipped model, every feature
MODEL_C_LINES = 4_000


@pytest.mark.parametrize("model", ["exo2", "exo3"])
def test_each_models_generated_c_is_within_issue_28s_line_budget(model):
    files = sorted((ROOT / "generated").glob(f"{model}_*.c")) + sorted((ROOT / "generated").glob(f"{model}_*.h"))
    for kind in ("params.h", "kernels.c", "kernels.h", "loops.h", "constants.c", "lanes.c", "lanes.h", "table.c",
                 "lanes_table.c", "controller.c", "controller.h", "controller_f32.c"):
        assert ROOT / "generated" / f"{model}_{kind}" in files
    lines = sum(f.read_text().count("\n") for f in files)          # as cat ... | wc -l counts them
    assert lines <= MODEL_C_LINES, f"{model}'s generated C is {lines} lines, over issue 28's {MODEL_C_LINES}"


def test_an_extended_loop_is_its_ideal_loops_body_compiled_again():
    """NAME_loops.h prints each closed loop's body once for the ideal plant and its extended twin NAME_x
    (EXO_X 0 and 1), and the scalar kernels and the lanes include it once for each."""
    for model in ("exo2", "exo3"):
        info = exogen.models.meta(model)
        loops_h = (ROOT / "generated" / f"{model}_loops.h").read_text()
        bodies = re.findall(r"^EXO_LOOP\((\w+)\)$", loops_h, re.M)
        ideal = [f"{m}_{v}" for m, v, ext in info["loops"] if not ext]
        assert bodies == ideal and len(info["loops"]) == 2 * len(ideal)
        for kind in ("kernels.c", "lanes.c"):
            text = (ROOT / "generated" / f"{model}_{kind}").read_text()
            assert re.findall(r"#define EXO_X (\d)\n.*?#include \"([\w.]+)\"", text, re.S) == [
                ("0", f"{model}_loops.h"), ("1", f"{model}_loops.h")], kind


def test_generated_bodies_declare_no_alias_and_no_read_used_once():
    """derive/emit.py's printing (docs/design.md section 9): an alias (M_D1 = M1_1) is printed as the symbol it
    stands for, and a read used once is printed in its use, so every declared read is used at least twice."""
    decl = re.compile(r"^\s*const \w+ (\w+ = [^;]*);$", re.M)
    read = re.compile(r"(\w+) = ([A-Za-z_]\w*(?:(?:->|\.)[A-Za-z_]\w*|\[[^\[\]?]*\])+|EXO_\w+\(\d+\))$")
    checked = 0
    for path in sorted((ROOT / "generated").glob("*.c")) + sorted((ROOT / "generated").glob("*_loops.h")):
        for body in re.findall(r"\n\{\n(.*?)\n\}\n", path.read_text(), re.S):
            for items in decl.findall(body):
                for item in re.split(r", (?=\w+ = )", items):
                    assert not re.fullmatch(r"\w+ = [A-Za-z_]\w*", item), (path.name, item)
                    m = read.fullmatch(item)
                    if m:
                        checked += 1
                        uses = len(re.findall(rf"\b{m.group(1)}\b", body)) - 1
                        assert uses >= 2, (path.name, item, uses)
    assert checked > 900        # NAME_loops.h prints each loop's body once for both plants (issue 28 item 6)
