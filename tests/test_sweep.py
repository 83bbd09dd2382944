"""Sweeps over scenario keys in the compiled batch (issue 7, the sweep part)."""
import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import exogen
import exogen.results.plot
from exogen.sim import batch
from exogen.models import lanes
from exogen.errors import UsageError
from exogen.results.metrics import indices
from exogen.sweep import draws, load_spec, parse_spec, read_rows, run_chunk, sweep
from exogen.sweep.checkpoint import Checkpoint, WriterLock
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
        want = indices(r.t[on], r.error[on])["rmse"]
        got = [res.rows[i]["rmse_on1"], res.rows[i]["rmse_on2"]]
        assert np.allclose(got, want, rtol=1e-9, atol=0)
        assert res.rows[i]["plant.m1"] == inputs[i]["plant.m"][0]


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
    sp = spec(vary=[{"key": "parameters.d", "dist": "uniform", "low": 0.5, "high": 8000.0}])   # d beyond 1000 m
    res = sweep(sp, threads=1)
    bad = [r for r in res.rows if r["status"] == "invalid"]
    assert bad and all("parameters.d" in r["error"] and "must be <= 1000" in r["error"] and "rmse_on1" not in r
                       for r in bad)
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
    assert names == ["delay-sweep.toml", "gain-grid.toml", "mass-inertia-mc.toml", "mass-inertia-sobol.toml",
                     "noise-sweep.toml"]
    from exogen.sweep import load_spec
    for n in names:
        assert load_spec(root / n).vary


def test_dask_local_cluster_gives_the_local_result(tmp_path):
    distributed = pytest.importorskip("distributed")     # installed by the test extras
    sp = spec(samples=150, vary=[{"key": "plant.m", "dist": "uniform", "low": 0.8, "high": 1.2},
                                 {"key": "plant.friction_b", "dist": "uniform", "scale": "absolute",
                                  "low": 0.0, "high": 0.3}])
    local, small = sweep(sp, threads=1), spec(samples=2 * lanes.module().LANES)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        cp = Checkpoint(tmp_path / "r", sp, budget=None)
        remote = sweep(sp, dask=cluster.scheduler_address, checkpoint=cp)
        with distributed.Client(cluster) as client, distributed.get_task_stream(client) as ts:
            remote_small = sweep(small, dask=client)
    assert remote.complete and remote.rows == local.rows
    assert sorted((r for _, rows in cp.chunks() for r in rows), key=lambda r: r["sample"]) == local.rows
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
                       indices(one.t[on], one.error[on])["rmse"], rtol=1e-15)
    assert res.rows[0]["rmse_on1"] != res.rows[1]["rmse_on1"]
    with pytest.raises(exogen.ScenarioError, match="sample by sample"):
        parse_spec({"base": "hgo-do-fb", "vary": [{"key": "sensor.noise_std_rad", "dist": "grid",
                                                    "values": [0.0]}]})


@pytest.mark.skipif(not exogen.results.plot.available(), reason="matplotlib (exogen[plot]) not installed")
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


# --- durable sweeps (issue 33 item 1): checkpoints, SIGTERM, resume after a kill, one writer --------------

KILL_SPEC = ('name = "k"\nbase = "nominal"\nsamples = 4000\nseed = 3\n[[vary]]\nkey = "plant.m"\n'
             'dist = "uniform"\nlow = 0.8\nhigh = 1.2\n')


def sweep_cli(cwd, *args, **kw):
    return subprocess.Popen([sys.executable, "-m", "exogen.sweep", *map(str, args)], cwd=cwd,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)


def wait_for(predicate, proc, timeout=60):
    deadline = time.monotonic() + timeout
    while not predicate():
        assert proc.poll() is None, "the sweep ended before the test could interrupt it"
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.005)


def files(folder):
    """{name: bytes} of a result folder, summary.json without its wall time `seconds`."""
    out = {p.name: p.read_bytes() for p in folder.iterdir()}
    summary = json.loads(out.pop("summary.json"))
    assert summary.pop("seconds") > 0
    return out, summary


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory):
    """The spec KILL_SPEC and its result written by one uninterrupted sweep."""
    root = tmp_path_factory.mktemp("uninterrupted")
    (root / "k.toml").write_text(KILL_SPEC)
    p = sweep_cli(root, "k.toml", "--out", "ref", "--quiet", "--threads", "1")
    assert p.wait(timeout=300) == 0, p.stderr.read()
    return root / "k.toml", files(root / "ref" / "k")


@pytest.mark.parametrize("sig, status", [(signal.SIGKILL, -signal.SIGKILL), (signal.SIGTERM, 1)])
def test_resume_after_a_kill_or_sigterm_is_byte_identical(tmp_path, uninterrupted, sig, status):
    spec_file, want = uninterrupted
    checkpoints = tmp_path / "out" / ".k.checkpoint"
    p = sweep_cli(tmp_path, spec_file, "--out", "out", "--quiet", "--threads", "1")
    wait_for(lambda: any(checkpoints.glob("rows-*.json")), p)
    p.send_signal(sig)
    err = p.stderr.read()
    assert p.wait(timeout=120) == status, err
    out = tmp_path / "out"
    if sig == signal.SIGKILL:                                 # nothing but the checkpoint (and a stale lock file)
        assert not (out / "k").exists() and sorted(p.name for p in out.iterdir()) == [".k.checkpoint", ".k.lock"]
        kept = sum(len(rows) for _, rows in Checkpoint(out / "k", load_spec(spec_file)).chunks())
    else:                                                     # as Ctrl-C: the finished samples written, exit 1
        assert "Traceback" not in err and "--resume" in err.splitlines()[-1], err
        assert sorted(p.name for p in out.iterdir()) == ["k"]
        assert not json.loads((out / "k" / "summary.json").read_text())["complete"]
        kept = len(read_rows(out / "k" / "samples.csv"))
    assert 0 < kept < 4000
    p = sweep_cli(tmp_path, spec_file, "--out", "out", "--resume", "--threads", "1")
    stdout, err = p.communicate(timeout=300)
    assert p.returncode == 0, err
    assert f"resuming: {kept} of 4000 samples kept" in stdout
    assert sorted(p.name for p in out.iterdir()) == ["k"]    # checkpoint and lock gone
    assert files(out / "k") == want


def test_a_second_writer_is_refused_before_it_starts_and_writes_nothing(tmp_path, uninterrupted):
    spec_file, want = uninterrupted
    first = sweep_cli(tmp_path, spec_file, "--out", "out", "--quiet", "--threads", "1")
    lock = tmp_path / "out" / ".k.lock"
    wait_for(lambda: lock.exists() and lock.read_text().strip(), first)
    second = sweep_cli(tmp_path, spec_file, "--out", "out", "--quiet", "--force", "--threads", "1")
    _, err = second.communicate(timeout=120)
    assert second.returncode == 2 and err.count("\n") == 1
    assert err.startswith("error: out/k: another exogen sweep is writing it") and f"pid {first.pid}" in err
    assert first.wait(timeout=300) == 0, first.stderr.read()
    assert files(tmp_path / "out" / "k") == want             # the first's result, untouched by the second
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["k"]


def test_a_killed_runs_checkpoint_needs_resume_or_force(tmp_path, uninterrupted):
    spec_file, want = uninterrupted
    sp = load_spec(spec_file)
    (tmp_path / "out").mkdir()
    cp = Checkpoint(tmp_path / "out" / "k", sp, budget=None)
    inputs = draws(sp)
    cp.save(run_chunk(sp.base, list(range(64)), inputs[:64]))
    assert not cp.pending and sorted(p.name for p in cp.folder.iterdir()) == ["rows-000000000.json"]
    before = sorted((p.name, p.read_bytes()) for p in cp.folder.iterdir())
    p = sweep_cli(tmp_path, spec_file, "--out", "out", "--quiet")
    _, err = p.communicate(timeout=120)
    assert p.returncode == 2 and err.count("\n") == 1 and "--resume" in err and "--force" in err
    assert sorted((p.name, p.read_bytes()) for p in cp.folder.iterdir()) == before
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == [".k.checkpoint"]
    p = sweep_cli(tmp_path, spec_file, "--out", "out", "--quiet", "--force", "--threads", "1")
    assert p.wait(timeout=300) == 0
    assert files(tmp_path / "out" / "k") == want and not cp.exists()


def test_checkpoint_writes_atomically_within_its_budget_with_umask_modes(tmp_path, monkeypatch):
    sp = spec()
    rows = sweep(sp, threads=1).rows
    old = os.umask(0o027)
    try:
        cp = Checkpoint(tmp_path / "r", sp, budget=None)
        cp.save(rows[:8])
        cp.save(rows[8:16])
    finally:
        os.umask(old)
    names = sorted(p.name for p in cp.folder.iterdir())
    assert names == ["rows-000000000.json", "rows-000000008.json"]
    assert {oct(p.stat().st_mode & 0o777) for p in cp.folder.iterdir()} == {oct(0o640)}
    assert [r for _, chunk in cp.chunks() for r in chunk] == rows[:16]
    # a write that fails leaves no temporary file and keeps the rows waiting for the next write
    engine = sys.modules["exogen.sweep.checkpoint"]

    def full(rows, digest):
        raise OSError(28, "No space left on device")
    monkeypatch.setattr(engine, "encode", full)
    with pytest.raises(UsageError, match="No space left on device.*kept for --resume"):
        cp.save(rows[16:])
    assert sorted(p.name for p in cp.folder.iterdir()) == names and len(cp.pending) == 8
    # a tiny budget: after the first write the next chunks wait (and go together)
    slow = Checkpoint(tmp_path / "s", sp, budget=1e-9)
    monkeypatch.undo()
    for lo in range(0, 24, 8):
        slow.save(rows[lo:lo + 8])
    assert [p.name for p in slow.folder.glob("rows-*")] == ["rows-000000000.json"] and len(slow.pending) == 16
    slow.flush()
    assert sorted(p.name for p in slow.folder.glob("rows-*")) == ["rows-000000000.json", "rows-000000008.json"]


def test_checkpoint_of_another_spec_is_refused(tmp_path):
    cp = Checkpoint(tmp_path / "r", spec(), budget=None)
    cp.save(sweep(spec(), threads=1).rows[:4])
    other = Checkpoint(tmp_path / "r", spec(seed=6))
    with pytest.raises(UsageError, match="different spec"):
        other.chunks()
    (cp.folder / ".rows-000000004.json.x.part").write_text("cut short by a kill")
    assert len(cp.chunks()[0][1]) == 4 and not list(cp.folder.glob("*.part"))


def test_writer_lock_is_exclusive_and_removed_on_release(tmp_path):
    a, b = WriterLock().acquire(tmp_path / "r"), WriterLock()
    with pytest.raises(UsageError, match=f"another exogen sweep is writing it \\(pid {os.getpid()}\\)"):
        b.acquire(tmp_path / "r")
    a.release()
    assert not (tmp_path / ".r.lock").exists()
    b.acquire(tmp_path / "r")
    assert (tmp_path / ".r.lock").read_text() == f"{os.getpid()}\n"
    b.release()


def test_a_failing_checkpoint_is_one_line_exit_2_and_keeps_what_it_wrote(tmp_path, monkeypatch, capsys):
    (tmp_path / "s.toml").write_text(KILL_SPEC.replace("4000", "400"))
    engine = sys.modules["exogen.sweep.checkpoint"]
    monkeypatch.setattr(engine.Checkpoint.__init__, "__defaults__", (None,))      # every chunk written
    real, calls = engine.encode, []

    def second_fails(rows, digest):
        calls.append(len(rows))
        if len(calls) == 2:
            raise OSError(28, "No space left on device")
        return real(rows, digest)
    monkeypatch.setattr(engine, "encode", second_fails)
    assert main([str(tmp_path / "s.toml"), "--out", str(tmp_path / "out"), "--quiet", "--threads", "1"]) == 2
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and err[0].startswith("error: ") and "No space left" in err[0]
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == [".k.checkpoint"]     # lock released
    monkeypatch.setattr(engine, "encode", real)
    assert main([str(tmp_path / "s.toml"), "--out", str(tmp_path / "out"), "--quiet", "--resume"]) == 0
    assert len(read_rows(tmp_path / "out" / "k" / "samples.csv")) == 400


# --- bundled specs by name (issue 34 item 1) ------------------------------------------------------------

def test_bundled_spec_by_name_from_any_folder_and_list(tmp_path):
    (tmp_path / "delay-sweep").mkdir()                       # a folder of that name does not shadow it
    p = sweep_cli(tmp_path, "delay-sweep", "--out", "o", "--quiet", "--threads", "1")
    assert p.wait(timeout=120) == 0, p.stderr.read()
    summary = json.loads((tmp_path / "o" / "delay-sweep" / "summary.json").read_text())
    assert summary["samples"] == 11 and summary["base"] == "hgo-do-fb"
    out, err = sweep_cli(tmp_path, "--list").communicate(timeout=60)
    lines = out.splitlines()
    assert [ln.split()[0] for ln in lines] == sys.modules["exogen.sweep"].available_specs() == \
        ["delay-sweep", "gain-grid", "mass-inertia-mc", "mass-inertia-sobol", "noise-sweep"]
    assert all(len(ln.split(None, 1)[1]) > 20 for ln in lines) and "Monte Carlo" in lines[2] and err == ""
    p = sweep_cli(tmp_path, "mass-inertia", "--out", "o")
    _, err = p.communicate(timeout=60)
    assert p.returncode == 2 and err.count("\n") == 1 and "unknown sweep spec 'mass-inertia'" in err
    assert "mass-inertia-mc" in err and sorted(x.name for x in (tmp_path / "o").iterdir()) == ["delay-sweep"]


def test_a_relative_base_path_is_found_beside_the_spec(tmp_path, monkeypatch):
    studies = tmp_path / "studies"
    studies.mkdir()
    text = (exogen.scenario.scenario_dir() / "nominal.toml").read_text().replace('name = "nominal"',
                                                                                 'name = "mine"')
    (studies / "mine.toml").write_text(text)
    (studies / "s.toml").write_text(KILL_SPEC.replace('"nominal"', '"mine.toml"'))
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    assert load_spec(studies / "s.toml").base.name == "mine"          # beside the spec, from any folder
    (studies / "t.toml").write_text(KILL_SPEC.replace('"nominal"', '"studies/mine.toml"'))
    with pytest.raises(exogen.ScenarioError, match="studies/mine.toml: no such scenario file"):
        load_spec(studies / "t.toml")
    monkeypatch.chdir(tmp_path)                # not beside it: from the working folder, as before
    assert load_spec("studies/t.toml").base.name == "mine"


def test_checkpoint_rows_come_back_exactly_in_their_order_and_damage_is_one_line(tmp_path):
    from exogen.sweep.checkpoint import decode, encode
    sp = spec(vary=[{"key": "parameters.d", "dist": "uniform", "low": 0.5, "high": 8000.0}])   # d beyond 1000 m
    rows = sweep(sp, threads=1).rows
    assert {r["status"] for r in rows} == {"ok", "invalid"}
    odd = dict(rows[[r["status"] for r in rows].index("ok")], sample=99, status="diverged", t_diverged=-0.0,
               rmse1=float("nan"), iae2=float("inf"))
    rows = [*rows, odd]
    path = tmp_path / "rows-000000000.json"
    path.write_text(encode(rows, "abc"))
    back = decode(path, "abc")
    assert [list(r.items()) for r in back][:-1] == [list(r.items()) for r in rows][:-1]
    assert repr(list(back[-1].items())) == repr(list(odd.items()))          # nan, inf, -0.0 as they were
    with pytest.raises(UsageError, match="different spec"):
        decode(path, "other")
    text = path.read_text()
    for bad in (text[:-30], text.replace('"ok"', '"fine"', 1), text.replace('"numbers": "', '"numbers": "AAAA', 1)):
        path.write_text(bad)
        with pytest.raises(exogen.ScenarioError, match="damaged checkpoint") as info:
            decode(path, "abc")
        assert "\n" not in str(info.value)


def test_a_failed_result_write_keeps_every_finished_sample_for_resume(tmp_path, monkeypatch, capsys):
    (tmp_path / "s.toml").write_text(KILL_SPEC.replace("4000", "400"))
    engine = sys.modules["exogen.sweep.checkpoint"]
    monkeypatch.setattr(engine.Checkpoint.__init__, "__defaults__", (1e-9,))     # one write; the rest wait
    cli = sys.modules["exogen.sweep.__main__"]

    def refused(*a, **k):
        raise UsageError("out/k: cannot write the results (No space left on device); nothing written")
    monkeypatch.setattr(cli, "write", refused)
    assert main([str(tmp_path / "s.toml"), "--out", str(tmp_path / "out"), "--quiet", "--threads", "1"]) == 2
    assert capsys.readouterr().err.startswith("error: out/k: cannot write the results")
    chunks = Checkpoint(tmp_path / "out" / "k", load_spec(tmp_path / "s.toml")).chunks()
    assert len(chunks) == 2 and sum(len(rows) for _, rows in chunks) == 400
