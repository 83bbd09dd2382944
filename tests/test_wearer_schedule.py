"""Issue 30, the rest: capability per joint and its ramp, spasticity, tau_w in the outputs, assist-as-needed
(Emken et al. 2007), per-cycle metrics (metrics.json, cycles.csv), each against an independent formulation:
the leg's equation of motion M q'' + c + G = tau + tau_d + tau_w with q'' by central differences of the
recorded velocity, and the per-cycle numbers by hand from trajectory.csv."""
import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import exogen
from exogen.scenario import wearer
from exogen.errors import ScenarioError

T = 1.1
DOCS = Path(__file__).resolve().parents[1] / "docs" / "wearer.md"


def _run(*overrides, duration=6.6):
    return exogen.simulate(exogen.load_scenario("gait", [*overrides, f"simulation.duration={duration}"]))


def _rms(v, sel):
    return np.sqrt(np.mean(v[sel] ** 2, axis=0))


def _cycles(r, first=3, last=6):
    return (r.t >= (first - 1) * T - 1e-12) & (r.t < last * T - 1e-12)


def _id(m, rec, q, qdot, qddot):
    """Model.inverse_dynamics row by row."""
    return np.array([m.inverse_dynamics(a, b, c, params=rec) for a, b, c in zip(q, qdot, qddot)])


def test_the_plant_obeys_the_whole_legs_dynamics_with_the_wearers_torque_as_input():
    """Per-joint capability on a ramp, with spasticity: at every sample away from a ramp's stair, M q'' + c + G
    of the exoskeleton with the whole leg (capability 0) at q'' by central differences equals tau + tau_d +
    tau_w, and tau_w = sum_i c_i(t) ID_w^(i) - B (qdot - v tanh(qdot / v)) written here from its definition."""
    ov = ["wearer.capability=[0.2, 0.8]", "wearer.capability_end=[0.8, 0.3]", "wearer.spasticity=[3.0, 1.5]",
          "wearer.spasticity_speed=1.0"]
    r = _run(*ov, duration=2.2)
    sc, m = r.scenario, exogen.model("exo2")
    whole = exogen.load_scenario("gait", ["wearer.capability=0.0"]).params()
    step = int(round(wearer.RAMP_S / sc.h))
    k = np.arange(len(r.t))
    keep = np.flatnonzero((k % step > 1) & (k % step < step - 1) & (k > 1200) & (k < len(k) - 2))[::37]
    q, qdot = r.x[:, 0::2], r.x[:, 1::2]
    qddot = (qdot[keep + 1] - qdot[keep - 1]) / (2 * sc.h)
    lhs = _id(m, whole, q[keep], qdot[keep], qddot)
    np.testing.assert_allclose(lhs, r.tau[keep] + r.tau_d[keep] + r.tau_w[keep], atol=2e-3 * np.abs(lhs).max())
    B, v = np.array([3.0, 1.5]), 1.0
    c0, c1 = np.array([0.2, 0.8]), np.array([0.8, 0.3])
    expected = []
    for j, kk in enumerate(keep):
        c = c0 + (c1 - c0) * min(1.0, ((kk // step + 0.5) * step) / sc.n_steps)
        per = [wearer.inverse_dynamics_wearer(sc, q[kk], qdot[kk], qddot[j], share=e) for e in np.eye(2)]
        expected.append(c @ np.array(per) - B * (qdot[kk] - v * np.tanh(qdot[kk] / v)))
    np.testing.assert_allclose(r.tau_w[keep], expected, atol=2e-3 * np.abs(expected).max())


def test_a_ramp_that_does_not_change_runs_as_the_constant_capability():
    """The scheduled run (the Stepper's segments, the record set between them) equals simulate()'s one run."""
    a = _run("wearer.capability=0.4", duration=1.1)
    b = _run("wearer.capability=0.4", "wearer.capability_end=0.4", duration=1.1)
    np.testing.assert_allclose(b.x, a.x, rtol=0, atol=1e-9)
    np.testing.assert_allclose(b.tau_w, a.tau_w, rtol=0, atol=1e-6)


#: docs/wearer.md's intention detection with in_model = false, cycles 3-6 at capability 0.5: RMS error of the
#: DO's wearer-torque estimate, RMS tau_w [N m] per joint
DETECT = ((6.37, 1.77), (31.73, 9.54))


def test_with_the_leg_left_out_the_do_estimate_gives_the_wearers_torque():
    """in_model = false: the DO's torque-unit estimate is tau_d + tau_w - ID_leg (the leg is mismatch); so
    tauhat_d - tau_d + ID_leg(q, qdot, q'') recovers tau_w (q'' by central differences) to the DO's lag."""
    r = _run("wearer.capability=0.5")
    sc, m = r.scenario, exogen.model("exo2")
    sel = np.flatnonzero(_cycles(r))
    qddot = (r.x[sel + 1, 1::2] - r.x[sel - 1, 1::2]) / (2 * sc.h)
    with_leg, without = wearer.wearer_records(sc)
    leg = _id(m, with_leg, r.x[sel, 0::2], r.x[sel, 1::2], qddot) - _id(m, without, r.x[sel, 0::2], r.x[sel, 1::2], qddot)
    est = r.tauhat_d[sel] - r.tau_d[sel] + leg
    e, w = _rms(est - r.tau_w[sel], slice(None)), _rms(r.tau_w[sel], slice(None))
    assert (tuple(np.round(e, 2)), tuple(np.round(w, 2))) == DETECT
    assert np.all(e < 0.25 * w)
    assert f"RMS error {DETECT[0][0]}, {DETECT[0][1]} N m against tau_w's {DETECT[1][0]}, {DETECT[1][1]} N m" \
        in " ".join(DOCS.read_text().split())


#: docs/wearer.md's table: assist -> (RMSE [deg], RMS exoskeleton torque [N m]), cycles 3-6, capability 0.5
ASSIST = {"full": ((0.123, 0.589), (60.18, 15.97)), "as-needed": ((0.360, 0.820), (54.64, 14.85))}


def test_as_needed_gives_less_torque_for_more_error_than_full_assistance():
    """At the same capability (0.5, in_model = false) as-needed lowers the exoskeleton's RMS torque and lets
    the error grow; its levels follow Emken's update from the cycles' RMSE and stay in [lambda_min, 1]."""
    got = {}
    for assist in ASSIST:
        r = _run("wearer.capability=0.5", f"controller.assist={assist}")
        sel = _cycles(r)
        got[assist] = (tuple(np.round(np.degrees(_rms(r.error, sel)), 3)), tuple(np.round(_rms(r.tau, sel), 2)))
        if assist == "as-needed":
            level = np.array(r.schedule["level"])
            assert np.all((level >= 0.1) & (level <= 1.0)) and np.all(level[0] == 1.0)
            for j in range(5):                       # lambda[j + 1] = clip(f lambda[j] + g e[j]), e of cycle j + 1
                c = (r.t >= j * T - 1e-12) & (r.t < (j + 1) * T - 1e-12)
                e = np.degrees(_rms(r.error, c))
                np.testing.assert_allclose(level[j + 1], np.clip(0.7 * level[j] + 0.3 * e, 0.1, 1.0), rtol=1e-9)
    assert got == ASSIST
    assert all(np.array(got["as-needed"][1]) < np.array(got["full"][1]))
    assert all(np.array(got["as-needed"][0]) > np.array(got["full"][0]))
    text = DOCS.read_text()
    for assist, (rmse, tau) in ASSIST.items():
        assert f"| {assist} | {rmse[0]:.3f}, {rmse[1]:.3f} | {tau[0]:.2f}, {tau[1]:.2f} |" in text


def test_exogen_run_writes_tau_w_and_cycles_csv(tmp_path):
    """trajectory.csv's tau1_w, tau2_w; cycles.csv's rows are metrics.json's cycles, and cycle 2's RMSE and RMS
    torques by hand from trajectory.csv."""
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, "-m", "exogen.run", "gait", "--set", "wearer.capability=0.5", "--set",
                        "simulation.duration=3.3", "--set", "controller.assist=as-needed", "--out", str(out), "--quiet"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    run = out / "gait"
    tr = np.genfromtxt(run / "trajectory.csv", delimiter=",", names=True)
    with open(run / "cycles.csv") as f:
        rows = list(csv.DictReader(f))
    cyc = json.loads((run / "metrics.json").read_text())["cycles"]
    assert [int(float(row["cycle"])) for row in rows] == [1, 2, 3] == [c["cycle"] for c in cyc]
    sel = (tr["t"] >= T - 1e-12) & (tr["t"] < 2 * T - 1e-12)
    for i in (1, 2):
        e = tr[f"q{i}"][sel] - tr[f"q{i}_d"][sel]
        tau, tw = np.sqrt(np.mean(tr[f"tau{i}"][sel] ** 2)), np.sqrt(np.mean(tr[f"tau{i}_w"][sel] ** 2))
        assert float(rows[1][f"rmse{i}"]) == pytest.approx(np.sqrt(np.mean(e**2)), rel=1e-9)
        assert float(rows[1][f"tau_rms{i}"]) == pytest.approx(tau, rel=1e-9)
        assert float(rows[1][f"tau_w_rms{i}"]) == pytest.approx(tw, rel=1e-9)
        assert float(rows[1][f"assistance{i}"]) == pytest.approx(tau / (tau + tw), rel=1e-9)
        assert float(rows[1][f"level{i}"]) == pytest.approx(cyc[1]["level"][i - 1], rel=1e-12)


def test_the_gait_cycle_figure(tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, "-m", "exogen.run", "gait", "--set", "simulation.duration=2.2", "--plot",
                        "--out", str(out), "--quiet"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert (out / "gait" / "cycle.png").stat().st_size > 10_000


@pytest.mark.parametrize("override, key", [
    ("wearer.capability=[0.5, 1.2]", "wearer.capability2"), ("wearer.capability_end=-0.1", "wearer.capability_end"),
    ("wearer.spasticity=2.0", "wearer.spasticity_speed"), ("wearer.spasticity_speed=1.0", "wearer.spasticity_speed"),
    ("wearer.spasticity=-1.0", "wearer.spasticity"), ("controller.assist=some", "controller.assist"),
    ("controller.assist_gain=0.5", "controller.assist_gain"), ("controller.assist_forgetting=1.0",
                                                                "controller.assist_forgetting"),
    ("mode=nominal", "controller.assist")])
def test_bad_input_names_the_key(override, key):
    extra = ["controller.assist=as-needed"] if override == "mode=nominal" else []
    with pytest.raises(ScenarioError, match=key.replace(".", r"\.")) as e:
        exogen.load_scenario("gait", [override, *extra])
    assert "\n" not in str(e.value)


def test_paths_that_run_one_record_refuse_a_schedule():
    sc = exogen.load_scenario("gait", ["wearer.capability_end=1.0", "simulation.duration=1.1"])
    for make in (exogen.Stepper, exogen.Plant, lambda s: exogen.simulate_batch(s, s.params()[None])):
        with pytest.raises(ValueError, match="wearer.capability_end"):
            make(sc)


def test_a_bad_schedule_from_the_cli_exits_2_and_writes_nothing(tmp_path):
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, "-m", "exogen.run", "gait", "--set", "controller.assist=as-needed", "--set",
                        "mode=nominal", "--out", str(out)], capture_output=True, text=True)
    assert r.returncode == 2 and "controller.assist" in r.stderr and len(r.stderr.strip().splitlines()) == 1
    assert not out.exists()


@pytest.mark.parametrize("decimate", [1, 7, 1000])
def test_segments_store_the_samples_of_one_record(decimate):
    """Stepper.segment in uneven pieces stores the steps k % decimate == 0, as one simulate() does."""
    sc = exogen.load_scenario("nominal", ["simulation.duration=1.0"])
    whole = exogen.simulate(sc, decimate=decimate)
    core = exogen.Stepper(sc)._core
    parts = [core.segment(k, decimate) for k in (3, 500, 501, 999, sc.n_steps + 1)]
    t = np.concatenate([p[0] for p in parts])
    x = np.concatenate([p[1] for p in parts])
    np.testing.assert_array_equal(t, whole.t)
    np.testing.assert_array_equal(x[:, :4], whole.x)
