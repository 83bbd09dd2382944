"""The command line: outputs, errors and exit codes, atomic writes; the loader under random input (issue 4)."""
import json
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import exogen
from exogen import scenario
from exogen.scenario import schema
from exogen.results import plot
from exogen.run import main

SHORT = ["--set", "simulation.duration=11.0"]


def run(*args):
    return subprocess.run([sys.executable, "-m", "exogen.run", *args], capture_output=True, text=True)


def test_run_writes_all_outputs(tmp_path, capsys):
    assert main(["hgo-do", "--out", str(tmp_path), *SHORT]) == 0
    out = capsys.readouterr().out
    assert "paper Table 2: IAE 1.49, ISE 0.84, RMSE 0.2" in out
    assert "velocity_estimate: qdothat - qdot [rad/s]" in out and "after_t_on" in out
    d = tmp_path / "hgo-do"
    assert sorted(p.name for p in d.iterdir()) == [".exogen-result.json", "metrics.json", "scenario.toml", "trajectory.csv",
                                                     "trajectory.json", "trajectory.npz"]
    m = json.loads((d / "metrics.json").read_text())
    assert set(m) == {"schema_version", "tracking", "velocity_estimate", "disturbance_estimate"}
    assert m["schema_version"] == 2 and m["tracking"]["units"] == {"iae": "rad s", "ise": "rad^2 s", "rmse": "rad"}
    assert all(len(m[c][w][k]) == 2 for c in ("tracking", "velocity_estimate", "disturbance_estimate")
               for w in ("whole_run", "after_t_on") for k in ("iae", "ise", "rmse"))
    # the resolved scenario reloads to the same scenario
    again, first = exogen.load_scenario(d / "scenario.toml"), exogen.load_scenario("hgo-do", ["simulation.duration=11.0"])
    assert again.to_toml() == first.to_toml() and again.params().tobytes() == first.params().tobytes()
    assert {k: v for k, v in again.data.items() if k != "parameters"} == \
        {k: v for k, v in first.data.items() if k != "parameters"}        # [parameters] gains the defaults (d_perp)


def test_csv_round_trips_to_the_npz(tmp_path):
    assert main(["do-full-state", "--out", str(tmp_path), "--quiet", *SHORT]) == 0
    d = tmp_path / "do-full-state"
    header = (d / "trajectory.csv").read_text().splitlines()[0].split(",")
    assert header[:3] == ["t", "q1", "q1dot"]
    side = json.loads((d / "trajectory.json").read_text())
    assert side["columns"] == header and side["units"]["q1dot"] == "rad/s" and side["units"]["tau2_d"] == "N m"
    assert side["units"]["z1"] == "rad/s^2" and side["npz_columns"]["x_ref"] == ["q1_d", "q1dot_d", "q2_d", "q2dot_d"]
    csv = np.loadtxt(d / "trajectory.csv", delimiter=",", skiprows=1)
    npz = np.load(d / "trajectory.npz")
    assert np.array_equal(csv[:, 0], npz["t"])
    assert np.array_equal(csv[:, 1:5], npz["x"])
    assert np.array_equal(csv[:, header.index("tau1hat_d")], npz["tauhat_d"][:, 0])
    assert np.array_equal(csv[:, header.index("tau2_d")], npz["tau_d"][:, 1])
    for name, cols in side["npz_columns"].items():          # every npz array's columns named, in CSV order
        arr = npz[name].reshape(len(npz["t"]), -1)
        assert arr.shape[1] == len(cols)
        assert all(np.array_equal(arr[:, k], csv[:, header.index(c)]) for k, c in enumerate(cols) if c in header)


def test_existing_results_are_kept_unless_force(tmp_path, capsys):
    assert main(["nominal", "--out", str(tmp_path), "--quiet", *SHORT]) == 0
    marker = tmp_path / "nominal" / "mine.txt"
    marker.write_text("keep")
    assert main(["nominal", "--out", str(tmp_path), "--quiet", *SHORT]) == 2
    assert "--force" in capsys.readouterr().err and marker.exists()
    assert main(["nominal", "--out", str(tmp_path), "--quiet", "--force", *SHORT]) == 0
    assert not marker.exists() and (tmp_path / "nominal" / "trajectory.npz").exists()
    assert [p.name for p in tmp_path.iterdir()] == ["nominal"]          # no temporary left behind


@pytest.mark.parametrize("args, words", [
    (["nominal", "--set", "controller.alpah=3"], ["controller.alpah", "unknown key", "controller.alpha"]),
    (["nominal", "--set", "simulation.h=fast"], ["simulation.h", "expected a number"]),
    (["nominal", "--set", "simulation.h=-1"], ["simulation.h", "must be > 0"]),
    (["nominal", "--set", "controller.alpha=[8,"], ["cannot parse value"]),
    (["nominal", "--set", "noequals"], ["expected KEY=VALUE"]),
    (["nominal", "--set", "mode=fancy"], ["mode", "allowed", "'hgo-do'"]),
    (["no-such-scenario"], ["unknown scenario", "hgo-do", "nominal"]),
    (["missing/file.toml"], ["no such scenario file"]),
    ([], ["no scenario given"]),
])
def test_bad_input_exits_2_with_one_line_and_writes_nothing(tmp_path, args, words):
    res = run(*args, "--out", str(tmp_path / "out"))
    assert res.returncode == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1, res.stderr
    for w in words:
        assert w in lines[0]
    assert not (tmp_path / "out").exists()


def test_unknown_key_in_a_file_names_the_file(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text((exogen.scenario.scenario_dir() / "nominal.toml").read_text() + "\n[extra]\nfoo = 1\n")
    res = run(str(bad), "--out", str(tmp_path / "out"))
    assert res.returncode == 2 and str(bad) in res.stderr and "extra" in res.stderr
    bad.write_text("mode = [")
    res = run(str(bad), "--out", str(tmp_path / "out"))
    assert res.returncode == 2 and "not valid TOML" in res.stderr


def test_list_and_model_flag(tmp_path, capsys):
    assert main(["--list"]) == 0
    listing = capsys.readouterr().out
    assert all(name in listing for name in exogen.available())
    assert main(["nominal", "--model", "paper", "--out", str(tmp_path), "--quiet", *SHORT]) == 0
    assert 'model = "paper"' in (tmp_path / "nominal" / "scenario.toml").read_text()


def test_diverging_run_exits_1_and_keeps_what_it_computed(tmp_path):
    # stable at t = 0 (RK4's check passes), then a huge load step on a mismatched plant
    res = run("nominal", "--out", str(tmp_path), "--set", "simulation.h=0.01", "--set", "plant.m=[6.0, 4.0]",
              "--set", "disturbance.tau_load=[1e5, 1e5]", "--set", "disturbance.t_on=1.0")
    assert res.returncode == 1 and "diverged at t =" in res.stderr
    m = json.loads((tmp_path / "nominal" / "metrics.json").read_text())
    assert m["diverged"]["t"] > 0
    assert len(np.load(tmp_path / "nominal" / "trajectory.npz")["t"]) > 1


def test_step_outside_rk4s_stability_region_exits_2_with_one_line(tmp_path):
    """RK4's stability check (the closed loop's linearisation) is a scenario error, not a traceback."""
    res = run("nominal", "--out", str(tmp_path), "--set", "gains=custom", "--set", "controller.kp=1e5",
              "--set", "controller.kd=1e3", "--set", "simulation.h=0.01")
    assert res.returncode == 2, res.stderr
    assert len(res.stderr.strip().splitlines()) == 1 and "simulation.h" in res.stderr
    assert not (tmp_path / "nominal").exists()


def test_plot_without_matplotlib_says_how_and_writes_nothing(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(plot, "available", lambda: False)
    assert main(["nominal", "--plot", "--out", str(tmp_path / "out")]) == 2
    assert "pip install 'exogen[plot]'" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()


@pytest.mark.skipif(not plot.available(), reason="matplotlib (exogen[plot]) not installed")
def test_plot_writes_the_paper_figures(tmp_path):
    assert main(["hgo-do", "--plot", "--quiet", "--out", str(tmp_path), *SHORT]) == 0
    names = {p.name for p in (tmp_path / "hgo-do").glob("*.png")}
    assert names == {"angles.png", "torques.png", "disturbance.png", "velocity.png"}


# --- the loader under random input ------------------------------------------------------------

keys = st.sampled_from(schema._all_keys() + ["mode", "model", "gains", "name", "bogus", "controller.bogus"])
values = st.recursive(st.none() | st.booleans() | st.integers(-10**6, 10**6) | st.floats(allow_nan=True)
                      | st.text(max_size=8), lambda c: st.lists(c, max_size=4), max_leaves=8)
toml_values = st.sampled_from(["20", "0", "-1", "1e400", "[8, 8]", "[8]", "[[0.1, 0.1], [0.2, 0.2]]", "true",
                               "\"paper\"", "paper", "nan", "inf", "[", "\"", "{a = 1}", "hgo-do", "1.5e-3"])


@settings(max_examples=300, deadline=None)
@given(st.dictionaries(keys, values, max_size=6))
def test_random_documents_give_a_scenario_or_a_scenario_error(entries):
    base = exogen.load_scenario("hgo-do").data
    doc = {k: (dict(v) if isinstance(v, dict) else v) for k, v in base.items()}
    for key, value in entries.items():
        if "." in key:
            section, sub = key.split(".")
            sec = doc.get(section)
            if isinstance(sec, dict):
                sec[sub] = value
            else:
                doc[section] = {sub: value}
        else:
            doc[key] = value
    try:
        sc = scenario.from_document(doc, "random.toml")
    except exogen.ScenarioError as e:
        assert str(e) and "\n" not in str(e)
    else:
        assert sc.params().dtype == exogen.model(sc.model_file).dtype


@settings(max_examples=300, deadline=None)
@given(st.lists(st.tuples(keys, toml_values), max_size=4))
def test_random_set_values_give_a_scenario_or_a_scenario_error(pairs):
    try:
        exogen.load_scenario("do-full-state", [f"{k}={v}" for k, v in pairs])
    except exogen.ScenarioError as e:
        assert str(e) and "\n" not in str(e)


def test_list_names_every_bundled_scenario_even_without_scipy():
    """--list loads each scenario; one it cannot load here (a table reference needs scipy) is listed with
    the one-line reason, and the listing still exits 0 (a fresh `pip install exogen` has no scipy)."""
    code = ("import sys; sys.modules['scipy'] = None; sys.modules['scipy.interpolate'] = None\n"
            "from exogen.run import main; sys.exit(main(['--list']))")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert [ln.split()[0] for ln in lines] == exogen.available()
    table = [ln for ln in lines if ln.startswith("exo3-gait-table")]
    assert len(table) == 1 and "cannot load here" in table[0] and "scipy" in table[0]
