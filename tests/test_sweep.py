"""Sweeps over scenario keys in the compiled batch (issue 7, the sweep part)."""
import json
import subprocess
import sys

import numpy as np
import pytest

import exogen
import exogen.plot
from exogen import batch, lanes
from exogen.metrics import indices
from exogen.sweep import draws, parse_spec, read_rows, sweep
from exogen.sweep.__main__ import main

BASE = {"base": "do-full-state", "set": ["simulation.duration=12.0"], "samples": 24, "seed": 5,
        "vary": [{"key": "plant.m", "dist": "uniform", "low": 0.8, "high": 1.2}]}


def spec(**changes):
    return parse_spec({**BASE, **changes}, "test.toml")


def test_each_sample_equals_its_own_simulation():
    sp = spec()
    res = sweep(sp, threads=1)
    assert res.complete and len(res.rows) == 24
    inputs = draws(sp)
    for i in (0, 7, 23):
        sc = sp.base.replace({"plant": {"m": inputs[i]["plant.m"]}})
        r = exogen.simulate(sc)
        on = r.t >= sc.t_on
        want = indices(r.t[on], r.error[on])["RMSE"]
        got = [res.rows[i]["rmse_on1"], res.rows[i]["rmse_on2"]]
        assert np.allclose(got, want, rtol=1e-9, atol=0)
        assert res.rows[i]["plant.m[0]"] == inputs[i]["plant.m"][0]


def test_same_seed_same_samples_other_seed_other():
    a, b, c = draws(spec()), draws(spec()), draws(spec(seed=6))
    assert a == b and a != c
    m = np.array([d["plant.m"] for d in a])
    assert np.all((m >= 0.8 * np.array([3.0, 2.0])) & (m <= 1.2 * np.array([3.0, 2.0])))


def test_grid_is_the_product_times_samples():
    sp = spec(samples=2, vary=[{"key": "controller.alpha", "dist": "grid", "scale": "absolute", "values": [4, 8, 16]},
                               {"key": "controller.Tp", "dist": "grid", "scale": "absolute", "values": [0.5, 1.0]},
                               {"key": "plant.m", "dist": "normal", "std": 0.05}])
    d = draws(sp)
    assert len(d) == 12
    assert sorted({x["controller.alpha"][0] for x in d}) == [4.0, 8.0, 16.0]
    assert sorted({x["controller.Tp"] for x in d}) == [0.5, 1.0]


def test_invalid_samples_are_reported_not_run():
    sp = spec(vary=[{"key": "parameters.d", "dist": "uniform", "low": 0.5, "high": 3.0}])
    res = sweep(sp, threads=1)
    bad = [r for r in res.rows if r["status"] == "invalid"]
    assert bad and all("d = " in r["error"] and "rmse_on1" not in r for r in bad)
    assert res.summary["invalid"] == len(bad) and res.summary["valid"] == 24 - len(bad)


def test_summary_percentiles_worst_and_threshold():
    res = sweep(spec(threshold=0.012), threads=2)
    s = res.summary
    col = np.array([r["rmse_on2"] for r in res.rows])
    assert np.isclose(s["percentiles"]["rmse_on2"]["p50"], np.median(col))
    assert s["worst"]["rmse_on2"] == max(max(r["rmse_on1"], r["rmse_on2"]) for r in res.rows)
    assert s["fraction_meeting_threshold"] == np.mean([max(r["rmse_on1"], r["rmse_on2"]) <= 0.012 for r in res.rows])


def test_resume_gives_the_uninterrupted_result(monkeypatch):
    sp = spec()
    full = sweep(sp, threads=1)
    engine = sys.modules["exogen.sweep"]
    ran, real = [], batch.simulate_batch

    def counting(scenario, params, *a, **k):
        ran.append(len(params))
        return real(scenario, params, *a, **k)

    monkeypatch.setattr(engine, "simulate_batch", counting)
    kept = [dict(r, kept=True) for r in full.rows[:8]]      # marked: a kept row must come back as it was
    part = sweep(sp, threads=1, done=kept)
    assert ran == [16]                                     # the resume ran only the 16 unfinished samples
    assert part.complete and part.rows[:8] == kept
    assert part.rows[8:] == full.rows[8:]


def test_interrupt_keeps_finished_samples_and_cli_resumes(tmp_path, monkeypatch, capsys):
    spec_file = tmp_path / "s.toml"
    spec_file.write_text('name = "s"\nbase = "nominal"\nset = ["simulation.duration=11.0"]\nsamples = 200\n'
                         '[[vary]]\nkey = "disturbance.tau_load"\ndist = "uniform"\nlow = 0.5\nhigh = 1.5\n')
    calls = {"n": 0}
    real = batch.simulate_batch

    def flaky(*a, **k):
        calls["n"] += 1
        if calls["n"] == 3:
            raise KeyboardInterrupt
        return real(*a, **k)

    engine = sys.modules["exogen.sweep"]          # the package (exogen.sweep itself is the function)
    monkeypatch.setattr(engine, "simulate_batch", flaky)
    assert main([str(spec_file), "--out", str(tmp_path), "--quiet"]) == 1
    assert "--resume" in capsys.readouterr().err
    kept = read_rows(tmp_path / "s" / "samples.csv")
    assert 0 < len(kept) < 200
    monkeypatch.setattr(engine, "simulate_batch", real)
    assert main([str(spec_file), "--out", str(tmp_path), "--quiet", "--resume"]) == 0
    resumed = read_rows(tmp_path / "s" / "samples.csv")
    assert len(resumed) == 200 and json.loads((tmp_path / "s" / "summary.json").read_text())["complete"]
    fresh = sweep(parse_spec({"base": "nominal", "set": ["simulation.duration=11.0"], "samples": 200,
                              "vary": [{"key": "disturbance.tau_load", "dist": "uniform", "low": 0.5, "high": 1.5}]}),
                  threads=1)
    assert [r["rmse_on1"] for r in resumed] == pytest.approx([r["rmse_on1"] for r in fresh.rows], rel=1e-15)


@pytest.mark.parametrize("changes, words", [
    ({"samples": 0}, "samples: must be a whole number > 0"),
    ({"vary": []}, "one or more [[vary]]"),
    ({"bogus": 1}, "bogus: unknown key"),
    ({"vary": [{"key": "plant.m", "dist": "uniform", "low": 1.2, "high": 0.8}]}, "empty distribution"),
    ({"vary": [{"key": "plant.m", "dist": "grid", "values": []}]}, "empty distribution"),
    ({"vary": [{"key": "plant.mass", "dist": "grid", "values": [1]}]}, "not a scenario key"),
    ({"vary": [{"key": "simulation.h", "dist": "grid", "values": [1]}]}, "cannot vary within a batch"),
    ({"vary": [{"key": "plant.m", "dist": "beta"}]}, "'beta' is not allowed"),
    ({"vary": [{"key": "plant.m", "dist": "normal", "std": -1}]}, "must be > 0"),
    ({"base": "nope"}, "unknown scenario"),
])
def test_bad_specs(changes, words):
    with pytest.raises(exogen.ScenarioError) as info:
        spec(**changes)
    assert words in str(info.value) and "\n" not in str(info.value)


def test_cli_bad_spec_exits_2_one_line(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('base = "nominal"\nsamples = -3\n[[vary]]\nkey = "plant.m"\ndist = "grid"\nvalues = [1]\n')
    res = subprocess.run([sys.executable, "-m", "exogen.sweep", str(bad), "--out", str(tmp_path / "o")],
                         capture_output=True, text=True)
    assert res.returncode == 2 and len(res.stderr.strip().splitlines()) == 1 and "samples" in res.stderr
    assert not (tmp_path / "o").exists()


def test_bundled_example_specs_parse():
    root = exogen.scenario.scenario_dir() / "sweeps"
    names = sorted(p.name for p in root.iterdir() if p.name.endswith(".toml"))
    assert names == ["delay-sweep.toml", "gain-grid.toml", "mass-inertia-mc.toml", "noise-sweep.toml"]
    from exogen.sweep import load_spec
    for n in names:
        assert load_spec(root / n).vary


def test_dask_local_cluster_gives_the_local_result():
    distributed = pytest.importorskip("distributed")     # installed by the test extras
    sp = spec(samples=150, vary=[{"key": "plant.m", "dist": "uniform", "low": 0.8, "high": 1.2},
                                 {"key": "plant.friction_b", "dist": "uniform", "scale": "absolute",
                                  "low": 0.0, "high": 0.3}])
    local, small = sweep(sp, threads=1), spec(samples=2 * lanes.module().LANES)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        remote = sweep(sp, dask=cluster.scheduler_address)
        with distributed.Client(cluster) as client, distributed.get_task_stream(client) as ts:
            remote_small = sweep(small, dask=client)
    assert remote.complete and remote.rows == local.rows
    # a small sweep (two groups of lanes, below the local 64-sample chunk) still splits across both workers
    assert remote_small.complete and remote_small.rows == sweep(small, threads=1).rows
    assert len(ts.data) >= 2 and len({t["worker"] for t in ts.data}) == 2


def test_sampled_data_base_runs_sample_by_sample():
    sp = parse_spec({"base": "hgo-do-fb", "set": ["controller.rate_hz=1000", "simulation.duration=11.0"],
                     "vary": [{"key": "sensor.noise_std_rad", "dist": "grid", "scale": "absolute",
                               "values": [0.0, 1e-3]}]}, "noise.toml")
    res = sweep(sp, threads=1)
    assert [r["status"] for r in res.rows] == ["ok", "ok"]
    one = exogen.simulate(sp.base.replace(["sensor.noise_std_rad=0.001"]))
    on = one.t >= one.scenario.t_on
    assert np.allclose([res.rows[1]["rmse_on1"], res.rows[1]["rmse_on2"]],
                       indices(one.t[on], one.error[on])["RMSE"], rtol=1e-15)
    assert res.rows[0]["rmse_on1"] != res.rows[1]["rmse_on1"]
    with pytest.raises(exogen.ScenarioError, match="sample by sample"):
        parse_spec({"base": "hgo-do-fb", "vary": [{"key": "sensor.noise_std_rad", "dist": "grid",
                                                    "values": [0.0]}]})


@pytest.mark.skipif(not exogen.plot.available(), reason="matplotlib (exogen[plot]) not installed")
def test_plot_writes_histograms_line_and_heatmap(tmp_path):
    one = tmp_path / "one.toml"
    one.write_text('base = "nominal"\nset = ["simulation.duration=11.0"]\n[[vary]]\nkey = "controller.Tp"\n'
                   'dist = "grid"\nvalues = [0.8, 1.0]\n')
    two = tmp_path / "two.toml"
    two.write_text('base = "hgo-do-fb"\nset = ["simulation.duration=11.0"]\n[[vary]]\nkey = "controller.alpha"\n'
                   'dist = "grid"\nscale = "absolute"\nvalues = [4, 8]\n[[vary]]\nkey = "controller.theta"\n'
                   'dist = "grid"\nscale = "absolute"\nvalues = [20, 30]\n')
    assert main([str(one), "--out", str(tmp_path), "--quiet", "--plot"]) == 0
    assert main([str(two), "--out", str(tmp_path), "--quiet", "--plot"]) == 0
    assert {p.name for p in (tmp_path / "one").glob("*.png")} == {"histograms.png", "sweep.png"}
    assert {p.name for p in (tmp_path / "two").glob("*.png")} == {"histograms.png", "heatmap.png"}
