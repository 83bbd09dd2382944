"""Recorded references (issue 15): [reference] kind = sine | fourier | table (docs/references.md).

The C evaluator (src/exogen/native/reference.h) against the series written out
here and against scipy's own spline object; the closed loops with fourier and
table references through simulate, Stepper, the scalar and SIMD batches and a
sampled-data run, against the numpy reference (exogen.sim.reference) or each
other; and every validation error from the CLI (exit 2, one line, nothing
written).
"""
import subprocess
import sys

import numpy as np
import pytest

import exogen
from exogen.scenario import desired
from exogen.sim import reference
from exogen.errors import ScenarioError

from conftest import assert_lanes_match_scalar

pytest.importorskip("scipy")

FOURIER = {"kind": "fourier", "freq": 1.3, "a0": None, "a": None, "b": None}


def fourier_doc(n, rng):
    """A random 3-harmonic fourier [reference] for n joints."""
    return {"kind": "fourier", "freq": 1.3, "a0": rng.uniform(-0.3, 0.5, n).tolist(),
            "a": rng.uniform(-0.2, 0.2, (n, 3)).tolist(), "b": rng.uniform(-0.2, 0.2, (n, 3)).tolist()}


def write_table(folder, n, periodic, rows=25, period=2.0, name="table.csv", t0=0.0):
    """A smooth table of n joints over [t0, t0 + period] (the last row repeating the first when periodic)."""
    t = t0 + np.linspace(0.0, period, rows)
    w = 2 * np.pi / period
    q = np.stack([0.3 + 0.2 * np.cos(w * (t - t0) + i) + 0.05 * np.sin(2 * w * (t - t0)) * (i + 1)
                  for i in range(n)], axis=1)
    if not periodic:
        q += 0.1 * (t[:, None] - t0) / period          # not a cycle
    else:
        q[-1] = q[0]
    lines = ["# a test table", "t," + ",".join(f"q{i + 1}" for i in range(n))]
    lines += [",".join(repr(float(v)) for v in row) for row in np.column_stack([t, q])]
    (folder / name).write_text("\n".join(lines) + "\n")
    return name


def scenario_file(folder, base, ref, overrides=()):
    """A scenario file in folder: the bundled scenario `base` with overrides and its [reference] replaced
    by ref."""
    data = dict(exogen.load_scenario(base, list(overrides)).data)
    data["reference"] = ref
    data["name"] = "ref-test"
    from exogen.scenario.file import from_document
    path = folder / "ref-test.toml"
    path.write_text(from_document(data, folder=str(folder)).to_toml())
    return path


# --- the C evaluator --------------------------------------------------------

def test_sine_and_fourier_evaluators_equal_the_series(rng):
    t = np.linspace(-3.0, 40.0, 997)
    for n in (2, 3):
        doc = fourier_doc(n, rng)
        d = desired.Desired("fourier", n, w=doc["freq"], a0=np.array(doc["a0"]), a=np.array(doc["a"]),
                            b=np.array(doc["b"]))
        name = "exo2" if n == 2 else "exo3"
        got = desired.evaluate(d, t, exogen.model(name).params(), name)
        for i in range(n):
            q = np.full_like(t, doc["a0"][i])
            qd, qdd = np.zeros_like(t), np.zeros_like(t)
            for k in range(3):
                w = (k + 1) * doc["freq"]
                a, b = doc["a"][i][k], doc["b"][i][k]
                q += a * np.cos(w * t) + b * np.sin(w * t)
                qd += -a * w * np.sin(w * t) + b * w * np.cos(w * t)
                qdd += -a * w * w * np.cos(w * t) - b * w * w * np.sin(w * t)
            for j, want in enumerate((q, qd, qdd)):
                assert np.abs(got[:, j * n + i] - want).max() <= 1e-12 * max(1.0, np.abs(want).max())
        p = exogen.model(name).params()
        p["ref_amp"], p["ref_freq"], p["ref_offset"] = rng.uniform(0.1, 1, n), rng.uniform(0.1, 2, n), rng.uniform(-1, 1, n)
        got = desired.evaluate(desired.Desired("sine", n), t, p, name)
        A, w, o = p["ref_amp"], p["ref_freq"], p["ref_offset"]
        want = np.hstack([A * np.sin(np.outer(t, w)) + o, A * w * np.cos(np.outer(t, w)),
                          -A * w**2 * np.sin(np.outer(t, w))])
        assert np.abs(got - want).max() <= 1e-12 * np.abs(want).max()


@pytest.mark.parametrize("periodic", [True, False])
@pytest.mark.parametrize("name", ["exo2", "exo3"])
def test_table_evaluator_equals_scipys_spline(tmp_path, name, periodic):
    n = exogen.model(name).n
    write_table(tmp_path, n, periodic, t0=-0.5 if periodic else -0.5, period=2.5 if periodic else 40.0,
                rows=25 if periodic else 200)
    path = scenario_file(tmp_path, "exo3-nominal" if n == 3 else "nominal",
                         {"kind": "table", "file": "table.csv", "periodic": periodic})
    sc = exogen.load_scenario(path)
    d = desired.from_scenario(sc)
    t = np.linspace(0.0, sc.duration, 3001)
    got = desired.evaluate(d, t, sc.params(), name)
    for nu in range(3):
        want = d.spline(t, nu, extrapolate="periodic" if periodic else True)
        scale = max(1.0, np.abs(want).max())
        assert np.abs(got[:, nu * n:(nu + 1) * n] - want).max() <= 1e-12 * scale, nu
    # the spline interpolates the table's rows
    rows = d.table
    inside = rows[:, 0] >= 0
    at = desired.evaluate(d, rows[inside, 0], sc.params(), name)[:, :n]
    assert np.abs(at - rows[inside, 1:]).max() <= 1e-12


# --- the closed loops --------------------------------------------------------

def test_fourier_and_table_loops_equal_the_numpy_reference(tmp_path, rng):
    """exo2 (the numpy reference's leg): simulate with each kind against exogen.sim.reference.simulate."""
    cases = [fourier_doc(2, rng), {"kind": "table", "file": write_table(tmp_path, 2, True), "periodic": True},
             {"kind": "table", "file": write_table(tmp_path, 2, False, rows=60, period=3.5, name="open.csv"),
              "periodic": False}]
    for ref in cases:
        sc = exogen.load_scenario(scenario_file(tmp_path, "hgo-do", ref, ["simulation.duration=3.0",
                                                                           "disturbance.t_on=1.0"]))
        t, states, outputs = reference.simulate(sc)
        res = exogen.simulate(sc)
        assert np.abs(states - res.state).max() <= 1e-10, ref["kind"]
        assert np.abs(outputs[:, 0:2] - res.tau).max() <= 1e-10
        assert np.abs(outputs[:, 8:12] - res.x_ref).max() <= 1e-10
        assert np.ptp(res.x_ref[:, 0]) > 0.1                      # it moves


@pytest.mark.parametrize("name", ["exo2", "exo3"])
@pytest.mark.parametrize("kind", ["fourier", "periodic", "open"])
def test_every_path_tracks_the_same_reference(tmp_path, rng, name, kind):
    """simulate, Stepper and the scalar batch agree bit for bit, the SIMD batch to 1e-12."""
    n = exogen.model(name).n
    ref = (fourier_doc(n, rng) if kind == "fourier" else
           {"kind": "table", "file": write_table(tmp_path, n, kind == "periodic", rows=30,
                                                   period=1.7 if kind == "periodic" else 2.5),
            "periodic": kind == "periodic"})
    base = "exo3-do-full-state" if n == 3 else "do-full-state"
    sc = exogen.load_scenario(scenario_file(tmp_path, base, ref, ["simulation.duration=2.0", "disturbance.t_on=0.5"]))
    res = exogen.simulate(sc)
    st = exogen.Stepper(sc)
    st.step(sc.n_steps)
    assert np.array_equal(st.state, res.state[-1])
    # the recorded q_d is the evaluator's, at step k's t carried from step k - 1's t + h
    at = np.r_[0.0, np.arange(sc.n_steps) * sc.h + sc.h]
    q_d = desired.evaluate(desired.from_scenario(sc), at, sc.params(), name)
    assert np.array_equal(res.x_ref[:, 0::2], q_d[:, :n])
    p = np.repeat(sc.params()[None], 5)
    p["kp"] *= np.linspace(0.8, 1.2, 5)[:, None]
    b = exogen.simulate_batch(sc, p)
    assert np.array_equal(b.final_state[2], exogen.simulate(sc.replace(
        {"gains": "custom", "controller": {"kp": p["kp"][2].tolist(), "kd": p["kd"][2].tolist()}})).state[-1])
    assert_lanes_match_scalar(sc, p)


def test_simd_batch_with_per_run_sine_equals_the_scalar_batch():
    """Runs of one lane group with different reference.amp (sweeps): the per-lane sine path."""
    for base in ("hgo-do", "exo3-hgo-do-fb"):
        sc = exogen.load_scenario(base, ["simulation.duration=2.0", "disturbance.t_on=0.5"])
        p = np.repeat(sc.params()[None], 11)
        p["ref_amp"] *= np.linspace(0.5, 1.5, 11)[:, None]
        p["ref_freq"] *= np.linspace(0.9, 1.1, 11)[:, None]
        assert_lanes_match_scalar(sc, p)
        b = exogen.simulate_batch(sc, p)
        one = exogen.simulate(sc.replace({"reference": {"amp": p["ref_amp"][7].tolist(),
                                                        "freq": p["ref_freq"][7].tolist()}}))
        assert np.array_equal(b.final_state[7], one.state[-1])


@pytest.mark.parametrize("base", ["hgo-do-fb", "exo3-hgo-do-fb"])
def test_sampled_controller_reads_the_evaluator(tmp_path, base):
    """A one-harmonic fourier equal to the sine reference gives the sine's sampled run (to rounding); a
    table's sampled run records the spline's q_d."""
    sc = exogen.load_scenario(base, ["controller.rate_hz=1000", "simulation.duration=2.0", "disturbance.t_on=0.5"])
    r = sc.data["reference"]
    same = [w == r["freq"][0] for w in r["freq"]]
    sine = sc.replace({"reference": {"freq": [r["freq"][0]] * len(same)}})
    ref = {"kind": "fourier", "freq": r["freq"][0], "a0": r["offset"], "a": [[0.0] for _ in r["amp"]],
           "b": [[a] for a in r["amp"]]}
    short = ["controller.rate_hz=1000", "simulation.duration=2.0", "disturbance.t_on=0.5"]
    four = exogen.load_scenario(scenario_file(tmp_path, base, ref, short))
    a, b = exogen.simulate(sine), exogen.simulate(four)
    assert np.abs(a.x - b.x).max() <= 1e-10 and np.abs(a.tau - b.tau).max() <= 1e-9
    n = sc.n_joints
    tab = exogen.load_scenario(scenario_file(tmp_path, base, {"kind": "table", "periodic": True,
                                                              "file": write_table(tmp_path, n, True)}, short))
    res = exogen.simulate(tab)
    d = desired.from_scenario(tab)
    assert np.abs(res.x_ref[:, 0::2] - d.spline(res.t, 0, extrapolate="periodic")).max() <= 1e-12
    assert np.abs(res.error[res.t > 1.5]).max() < 0.05                # the board tracks it


def test_shipped_examples_run():
    for name in ("exo3-gait-table", "do-full-state-fourier"):
        sc = exogen.load_scenario(name, ["simulation.duration=6.0"])
        res = exogen.simulate(sc, decimate=10)
        assert np.all(np.isfinite(res.state))
        assert np.abs(res.error[res.t > 4.0]).max() < 0.05, name
    sc = exogen.load_scenario("exo3-gait-table")
    assert desired.from_scenario(sc).periodic and "SYNTHETIC" in (exogen.scenario.scenario_dir()
                                                                 / "exo3-gait-table.csv").read_text()


def test_a_fourier_equal_to_the_sine_runs_as_the_sine(tmp_path):
    """An independent check on exo3 (the numpy reference has two joints): the same q_d by two kinds."""
    sc = exogen.load_scenario("exo3-do-full-state", ["simulation.duration=3.0", "reference.freq=0.7"])
    r = sc.data["reference"]
    four = exogen.load_scenario(scenario_file(tmp_path, "exo3-do-full-state", {
        "kind": "fourier", "freq": 0.7, "a0": r["offset"], "a": [[0.0, 0.0]] * 3, "b": [[a, 0.0] for a in r["amp"]]},
        ["simulation.duration=3.0"]))
    a, b = exogen.simulate(sc), exogen.simulate(four)
    assert np.abs(a.state - b.state).max() <= 1e-10
    assert np.abs(a.x_ref - b.x_ref).max() <= 1e-12


# --- validation ---------------------------------------------------------------

def cli(tmp_path, path):
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, "-m", "exogen.run", str(path), "--out", str(out), "--quiet"],
                       capture_output=True, text=True, cwd=tmp_path)
    return r, out


def table_text(rows, header="t,q1,q2"):
    return header + "\n" + "\n".join(",".join(str(v) for v in r) for r in rows) + "\n"


GOOD = [[0.1 * i, 0.3 + 0.01 * i * i, 0.5 - 0.02 * i] for i in range(40)]
CYCLE = [[0.1 * i, np.cos(0.5 * i), np.sin(0.5 * i) ** 2] for i in range(12)] + [[1.2, 1.0, 0.0]]

BAD = {
    "decreasing": (table_text(GOOD[:5] + [[0.3, 0, 0]] + GOOD[6:]), {}, "reference.file: data row 6"),
    "repeated-t": (table_text(GOOD[:5] + [GOOD[4]] + GOOD[6:]), {}, "does not increase"),
    "few-rows": (table_text(GOOD[:5]), {"simulation": {"duration": 0.4, "h": 0.001}}, "needs at least 6"),
    "not-finite": (table_text(GOOD[:3] + [[0.3, "nan", 0.1]] + GOOD[4:]), {}, "must be finite"),
    "columns": (table_text([r + [0.0] for r in GOOD], "t,q1,q2,q3"), {}, "the header must name 3 columns"),
    "ragged": (table_text(GOOD[:3] + [[0.3, 0.1]] + GOOD[4:]), {}, "every row needs 3 numbers"),
    "periodic-mismatch": (table_text(CYCLE[:-1] + [[1.2, 0.9, 0.0]]), {"periodic": True}, "reference.periodic"),
    "too-short": (table_text(GOOD), {"simulation": {"duration": 30.0, "h": 0.001}}, "covers t = 0 .. 3.9 s"),
    "outside": (None, {"file": "../outside.csv"}, "relative to the scenario's folder"),
    "absolute": (None, {"file": "/etc/passwd.csv"}, "relative to the scenario's folder"),
    "missing-file": (None, {"file": "none.csv"}, "no such reference table"),
    "not-csv": (None, {"file": "table.txt"}, "a .csv, .mot or .sto path"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_tables_exit_2_with_one_line(tmp_path, case):
    text, extra, expect = BAD[case]
    folder = tmp_path / "sc"
    folder.mkdir()
    if text is not None:
        (folder / "table.csv").write_text(text)
    (tmp_path / "outside.csv").write_text(table_text(GOOD))
    ref = {"kind": "table", "file": extra.get("file", "table.csv"), "periodic": extra.get("periodic", False)}
    sim = extra.get("simulation", {"duration": 3.0, "h": 0.001})
    doc = (f'name = "bad"\nmode = "nominal"\n[reference]\nkind = "table"\nfile = "{ref["file"]}"\n'
           f'periodic = {str(ref["periodic"]).lower()}\n[controller]\nTp = 0.5\nalpha = 8.0\ntheta = 10.0\n'
           f'[initial]\nx = [0.1, 0.0, 0.1, 0.0]\n[interaction]\nr = [[0.1, 0.1], [0.1, 0.1]]\n'
           f'[disturbance]\ntau_load = 0.0\nt_on = 0.0\n[simulation]\nh = {sim["h"]}\nduration = {sim["duration"]}\n')
    (folder / "bad.toml").write_text(doc)
    r, out = cli(tmp_path, folder / "bad.toml")
    assert r.returncode == 2, r.stderr
    assert r.stderr.count("\n") == 1 and r.stderr.startswith("error: ") and expect in r.stderr, r.stderr
    assert not out.exists()


FOURIER_BAD = {
    "freqs": ({"freq": [1.0, 2.0]}, "reference.freq: kind = 'fourier' takes one base frequency"),
    "shape": ({"b": [[0.1, 0.2], [0.1, 0.2]]}, "reference.b: a and b need the same number"),
    "ragged": ({"a": [[0.1], [0.1, 0.2]]}, "reference.a: expected 2 rows"),
    "rows": ({"a": [[0.1]]}, "reference.a: expected 2 rows"),
    "amp": ({"amp": [0.1, 0.1]}, "reference.amp: not used with kind = 'fourier'"),
    "missing": ({"a0": None}, "reference.a0: missing"),
    "not-finite": ({"a0": [0.1, "nan"]}, "reference.a0_2"),
}


@pytest.mark.parametrize("case", sorted(FOURIER_BAD))
def test_bad_fourier_exit_2_with_one_line(tmp_path, case):
    change, expect = FOURIER_BAD[case]
    ref = {"kind": '"fourier"', "freq": "1.0", "a0": "[0.1, 0.2]", "a": "[[0.1], [0.2]]", "b": "[[0.0], [0.1]]"}
    for k, v in change.items():
        if v is None:
            ref.pop(k)
        else:
            ref[k] = str(v).replace("'", "") if k != "a0" or "nan" not in str(v) else "[0.1, nan]"
    doc = ('name = "bad"\nmode = "nominal"\n[reference]\n' + "".join(f"{k} = {v}\n" for k, v in ref.items())
           + '[controller]\nTp = 0.5\nalpha = 8.0\ntheta = 10.0\n[initial]\nx = [0.1, 0.0, 0.1, 0.0]\n'
           '[interaction]\nr = [[0.1, 0.1], [0.1, 0.1]]\n[disturbance]\ntau_load = 0.0\nt_on = 0.0\n'
           '[simulation]\nh = 0.001\nduration = 1.0\n')
    (tmp_path / "bad.toml").write_text(doc)
    r, out = cli(tmp_path, tmp_path / "bad.toml")
    assert r.returncode == 2, r.stderr
    assert r.stderr.count("\n") == 1 and expect in r.stderr, r.stderr
    assert not out.exists()


def test_table_needs_scipy_with_a_one_line_error(tmp_path, monkeypatch):
    write_table(tmp_path, 2, True)
    path = scenario_file(tmp_path, "nominal", {"kind": "table", "file": "table.csv", "periodic": True})
    monkeypatch.setitem(sys.modules, "scipy.interpolate", None)
    with pytest.raises(ScenarioError, match=r"needs scipy: pip install 'exogen\[reference\]'"):
        exogen.load_scenario(path)


def test_sine_keys_of_other_kinds_and_the_fmu_are_refused(tmp_path):
    with pytest.raises(ScenarioError, match="reference.file: not used with kind = 'sine'"):
        exogen.load_scenario("nominal", ["reference.file=\"x.csv\""])
    from exogen import fmu
    sc = exogen.load_scenario("do-full-state-fourier", ["controller.rate_hz=1000"])
    with pytest.raises(ScenarioError, match="reference.kind: 'fourier'; the FMUs take kind = 'sine' only"):
        fmu.check(sc, "closed-loop")


def test_a_sweep_cannot_vary_a_shared_reference_within_a_batch(tmp_path):
    spec = tmp_path / "sweep.toml"
    spec.write_text('base = "do-full-state-fourier"\nsamples = 4\nset = ["simulation.duration=1.0"]\n'
                    '[[vary]]\nkey = "reference.a0"\ndist = "uniform"\nlow = 0.9\nhigh = 1.1\n')
    r = subprocess.run([sys.executable, "-m", "exogen.sweep", str(spec), "--out", str(tmp_path / "out")],
                       capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 2 and r.stderr.count("\n") == 1, r.stderr
    assert "reference.a0 cannot vary within a batch: its runs share the fourier reference" in r.stderr
    assert not (tmp_path / "out").exists()
