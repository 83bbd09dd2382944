"""The embedded controller in the sampled-data simulation and from Python, every model (issues 6, 12, 14).

The controller's C itself (strict builds, the board, status, saturation,
reset against numpy plants) is tested in tests/test_embedded_c.py.
"""
import shutil
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest

import exogen
from exogen.sim import feedback, sampled

ROOT = Path(__file__).resolve().parents[1]
GEN = ROOT / "generated"
needs_gcc = pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")


def sampled_run(name, rate, extra=()):
    return exogen.simulate(exogen.load_scenario(name, ["simulation.h=0.0001", f"controller.rate_hz={rate}",
                                                       *extra]))


@pytest.mark.parametrize("name", ["nominal", "do-full-state", "hgo-do", "hgo-do-fb", "exo3-hgo-do-fb"])
def test_sampled_data_approaches_continuous_at_least_linearly(name):
    ref = exogen.simulate(exogen.load_scenario(name, ["simulation.h=0.0001"]))
    rates = np.array([100.0, 1000.0, 10000.0])
    errs = np.array([np.abs(sampled_run(name, r).x[:, 0::2] - ref.x[:, 0::2]).max() for r in rates])
    assert np.all(np.diff(errs) < 0)
    slope = np.polyfit(np.log(1 / rates), np.log(errs), 1)[0]
    # zero-order hold is first order in the sample period (measured slope 0.97 to 1.00)
    assert slope >= 0.95, (slope, errs)
    assert errs[-1] < 1e-3


@pytest.mark.parametrize("name", ["hgo-do", "exo3-hgo-do-fb"])
def test_float_controller_within_1e4_of_double(name):
    base = ["controller.rate_hz=1000"]
    d = exogen.simulate(exogen.load_scenario(name, base))
    f = exogen.simulate(exogen.load_scenario(name, base + ["controller.precision=float"]))
    diff = np.abs(f.x[:, 0::2] - d.x[:, 0::2]).max()
    assert 0 < diff < 1e-4


@pytest.mark.parametrize("name", ["hgo-do", "hgo-do-fb", "exo3-hgo-do-fb"])
def test_16_bit_encoder_tracks_within_2x_of_ideal(name):
    base = ["controller.rate_hz=1000"]
    ideal = exogen.simulate(exogen.load_scenario(name, base))
    enc = exogen.simulate(exogen.load_scenario(name, base + [f"sensor.quantization_rad={2 * np.pi / 2**16}"]))
    rmse = lambda r: np.sqrt(np.mean(r.error**2, axis=0))   # noqa: E731
    assert not np.array_equal(ideal.x, enc.x)
    assert np.all(rmse(enc) <= 2 * rmse(ideal))


def test_noise_is_reproducible_from_the_seed():
    base = ["controller.rate_hz=1000", "sensor.noise_std_rad=0.001", "simulation.duration=2.0", "disturbance.t_on=1.0"]
    a = exogen.simulate(exogen.load_scenario("exo3-hgo-do-fb", base + ["sensor.seed=1"]))
    b = exogen.simulate(exogen.load_scenario("exo3-hgo-do-fb", base + ["sensor.seed=1"]))
    c = exogen.simulate(exogen.load_scenario("exo3-hgo-do-fb", base + ["sensor.seed=2"]))
    assert np.array_equal(a.x, b.x) and not np.array_equal(a.x, c.x)


def test_euler_discretization_runs_and_differs_from_rk4():
    base = ["controller.rate_hz=100", "simulation.duration=5.0", "disturbance.t_on=4.0"]
    rk4 = exogen.simulate(exogen.load_scenario("hgo-do-fb", base))
    euler = exogen.simulate(exogen.load_scenario("hgo-do-fb", base + ["controller.discretization=euler"]))
    assert not np.array_equal(rk4.x, euler.x)
    assert np.abs(euler.error[euler.t > 3]).max() < 0.1


@pytest.mark.parametrize("override, words", [
    (["controller.rate_hz=300"], "not a whole number of steps"),
    (["controller.rate_hz=1000", "model=paper"], "needs model = 'lagrangian'"),
    (["sensor.noise_std_rad=0.001"], "set controller.rate_hz"),
    (["controller.rate_hz=1000", "sensor.seed=1.5"], "whole number"),
    (["controller.rate_hz=-5"], "must be > 0"),
])
def test_sampled_scenario_errors(override, words):
    with pytest.raises(exogen.ScenarioError, match=words):
        exogen.load_scenario("hgo-do", override)


HARNESS = r"""
#include <stdio.h>
#include "NAME_controller.h"
#define N NJOINTS
int main(void)
{
    NAME_controller_params p;
    NAME_controller c;
    double s[4 * N], q[N], w[N], tau[N], amp[N], freq[N], off[N], qd[N], qdd[N], qddd[N], t;
    double *fields[] = {p.model.m, p.model.l, p.model.d, p.model.d_perp, p.model.I, p.kp, p.kd, p.alpha, p.theta,
                        p.tau_max, amp, freq, off};
    int i, j, n;
    for (j = 0; j < 13; ++j) for (i = 0; i < N; ++i) if (scanf("%lf", &fields[j][i]) != 1) return 1;
    if (scanf("%lf %lf %d %d %d", &p.model.g, &p.Ts, &p.config, &p.method, &p.observer) != 5) return 1;
    if (scanf("%d %d %d %d", &p.law, &p.feedback, &p.feedforward, &p.do_ff) != 4) return 1;
    for (i = 0; i < 2 * N * N; ++i) if (scanf("%lf", &p.K[i]) != 1) return 1;
    for (i = 0; i < 2 * N; ++i) if (scanf("%lf", &p.x_eq[i]) != 1) return 1;
    for (i = 0; i < N; ++i) if (scanf("%lf", &p.u_eq[i]) != 1) return 1;
    for (i = 0; i < 4 * N; ++i) if (scanf("%lf", &s[i]) != 1) return 1;
    if (scanf("%d", &n) != 1) return 1;
    for (i = 0; i < N; ++i) q[i] = 0;
    NAME_controller_init(&c, &p, q);
    for (i = 0; i < 4 * N; ++i) c.s[i] = s[i];
    while (n-- > 0) {
        if (scanf("%lf", &t) != 1) return 1;
        for (i = 0; i < N; ++i) if (scanf("%lf %lf", &q[i], &w[i]) != 2) return 1;
        NAME_controller_sine_reference(t, amp, freq, off, qd, qdd, qddd);
        NAME_controller_step(&c, &p, q, w, qd, qdd, qddd, tau);
        for (i = 0; i < N; ++i) printf("%.17g ", tau[i]);
        printf("\n");
    }
    return 0;
}
"""


def law_lines(sc):
    """The harness's law lines: law, feedback, feedforward, do_ff, then K, x_eq, u_eq (zeros: the flatness law)."""
    n, c = sc.n_joints, sc.data["controller"]
    if not sc.state_feedback:
        return ["0 0 0 0", " ".join(["0.0"] * 2 * n * n), " ".join(["0.0"] * 2 * n), " ".join(["0.0"] * n)]
    K, reference = np.array(c["K"], dtype=float), c.get("feedforward") == "reference"
    x_eq, u_eq = (np.zeros(2 * n), np.zeros(n)) if reference else feedback.gains(sc)[1:]
    flags = [1, feedback.SOURCES.index(c.get("feedback", "state")), int(reference),
             int(bool(c.get("do_feedforward", False)))]
    return [" ".join(map(str, flags))] + [" ".join(repr(float(v)) for v in np.ravel(a)) for a in (K, x_eq, u_eq)]


def harness_input(sc, res, idx):
    """The harness's stdin: the scenario's controller parameters, the initial observer state, the samples."""
    p, c, n = sc.params(), sc.data["controller"], sc.n_joints
    rows = [p["ctrl"][k] for k in ("m", "l", "d", "d_perp", "I")] + [p[k] for k in ("kp", "kd", "alpha", "theta")]
    rows += [np.where(np.isfinite(p["tau_max"]), p["tau_max"], 1e300)] + [p[k] for k in ("ref_amp", "ref_freq",
                                                                                         "ref_offset")]
    lines = [" ".join(repr(float(v)) for v in r) for r in rows]
    lines.append(f"{float(p['ctrl']['g'])!r} {1 / sc.rate_hz!r} {sampled.CONFIGS.index(sampled.config(sc))} "
                 f"{sampled.METHODS.index(c['discretization'])} {sampled.OBSERVERS.index(c['observer'])}")
    lines += law_lines(sc)
    lines += [" ".join(repr(float(v)) for v in sampled.Sampling(sc).s0), str(len(idx))]
    lines += [" ".join([repr(float(res.t[k]))] + [repr(float(v)) for v in res.x[k]]) for k in idx]
    return "\n".join(lines) + "\n"


@needs_gcc
@pytest.mark.parametrize("name", ["nominal", "do-full-state", "hgo-do", "hgo-do-fb", "exo3-do-full-state",
                                  "exo3-hgo-do-fb"])
def test_the_c_controller_alone_gives_the_simulations_torques(name, tmp_path):
    """The generated controller in a C program of its own, fed the simulated measurements: the same torques."""
    board_matches_simulate(exogen.load_scenario(name, ["controller.rate_hz=1000", "simulation.duration=12.0"]),
                           tmp_path)


#: a state-feedback gain per model: 100 N m/rad and 20 N m s/rad per joint, a little coupling to the next joint
def sf_gain(n):
    K = np.zeros((n, 2 * n))
    for i in range(n):
        K[i, 2 * i], K[i, 2 * i + 1] = 100.0, 20.0
        K[i, (2 * i + 2) % (2 * n)] = 5.0
    return K.tolist()


@needs_gcc
@pytest.mark.parametrize("name, extra", [
    ("hgo-do-fb", {"feedback": "hgo", "feedforward": "reference", "do_feedforward": True}),
    ("hgo-do", {"feedback": "hgo"}),
    ("exo3-hgo-do-fb", {"feedback": "hgo", "feedforward": "reference", "do_feedforward": True}),
    ("do-full-state", {"feedback": "state", "do_feedforward": True, "x_eq": [0.3, 0.0, 0.6, 0.0],
                       "u_eq": [5.0, 2.0]}),
    ("hgo-do-fb", {"feedback": "state", "feedforward": "reference"}),
])
def test_the_board_s_state_feedback_gives_the_simulations_torques(name, extra, tmp_path):
    """The board controller's state-feedback law (NAME_STATE_FEEDBACK), compiled alone and fed the measurements
    of exogen.simulate's sampled run of the same scenario (native/feedback.h): the same torques to rounding."""
    n = exogen.load_scenario(name).n_joints
    sc = exogen.load_scenario(name, ["controller.rate_hz=1000", "simulation.duration=12.0"]).replace(
        {"controller": {"mode": "state-feedback", "K": sf_gain(n), **extra}})
    board_matches_simulate(sc, tmp_path)


def board_matches_simulate(sc, tmp_path):
    """Run the harness on sc's simulated measurements at every sample; its torques are the simulation's."""
    res = exogen.simulate(sc)
    idx = np.arange(0, sc.n_steps + 1, int(round(1 / (sc.rate_hz * sc.h))))
    model = sc.model_file
    (tmp_path / "harness.c").write_text(HARNESS.replace("NAME", model).replace("NJOINTS", str(sc.n_joints)))
    exe = tmp_path / "harness"
    subprocess.run(["gcc", "-std=c99", "-O2", "-I", str(GEN), str(tmp_path / "harness.c"),
                    str(GEN / f"{model}_controller.c"), "-lm", "-o", str(exe)], check=True)
    out = subprocess.run([str(exe)], input=harness_input(sc, res, idx), capture_output=True, text=True, check=True)
    tau_c = np.array([[float(v) for v in line.split()] for line in out.stdout.splitlines()])
    assert tau_c.shape == (len(idx), sc.n_joints)
    assert np.abs(tau_c - res.tau[idx]).max() <= 1e-12 * max(1.0, np.abs(res.tau).max())


@pytest.mark.parametrize("name", ["hgo-do-fb", "exo3-hgo-do-fb"])
def test_controller_class_status_saturation_nan_and_reset(name):
    sc = exogen.load_scenario(name, ["controller.rate_hz=1000"])
    n, q = sc.n_joints, np.array(sc.data["initial"]["x"])[0::2]
    ref = dict(q_d=q + 0.3, qdot_d=np.zeros(n), qddot_d=np.zeros(n))
    c = exogen.Controller.from_scenario(sc)
    first = c.step(q, **ref)
    again = c.step(q, **ref)
    assert first.shape == (n,) and np.all(np.isfinite(first)) and not np.array_equal(first, again)
    f = exogen.Controller.from_scenario(sc, single=True)
    assert np.allclose(f.step(q, **ref), first, rtol=1e-5)
    limit = float(0.5 * np.abs(again).min())
    lim = exogen.Controller.from_scenario(sc.replace([f"actuator.tau_max={limit!r}"]))
    lim.step(q, **ref)
    tau = lim.step(q, **ref)
    assert lim.status == "SATURATED" and np.all(np.abs(tau) <= limit)
    held = c.step(np.full(n, np.nan), **ref)
    assert c.status == "BAD_MEASUREMENT" and np.array_equal(held, again)
    c.reset(q)
    assert np.all(np.isfinite(c.step(q, **ref))) and c.status == "OK"


@pytest.mark.parametrize("bad, words", [
    (dict(q0=[0.1]), "q0"), (dict(kp=[1.0]), "kp"), (dict(Ts=0.0), "Ts"), (dict(config="FAST"), "config"),
    (dict(tau_max=-1.0), "tau_max"), (dict(kp=float("nan")), "kp"),
])
def test_controller_rejects_bad_arguments(bad, words):
    args = {**dict(q0=[0.1, 0.1], kp=10.0, kd=5.0, alpha=8.0, theta=30.0, Ts=1e-3), **bad}
    with pytest.raises((TypeError, ValueError), match=words):
        exogen.Controller("exo2", args.pop("q0"), **args)


def convergence_time(r, tol=0.05):
    """First time after which the velocity estimates stay within tol of the truth (before the load)."""
    e = np.abs(r.xhat[:, 1::2] - r.x[:, 1::2]).max(axis=1)
    bad = np.flatnonzero((e > tol) & (r.t < 10))
    return r.t[bad[-1] + 1] if len(bad) else 0.0


def test_filtered_hgo_lowers_velocity_noise_at_equal_convergence_time():
    base = ["controller.rate_hz=1000"]
    vel_rmse = lambda r: np.sqrt(np.mean((r.xhat[:, 1::2] - r.x[:, 1::2])[(r.t >= 2) & (r.t < 10)] ** 2,  # noqa: E731
                                         axis=0))
    hgo = ["controller.observer=hgo", "controller.theta=30"]
    t_hgo = convergence_time(exogen.simulate(exogen.load_scenario("hgo-do-fb", base + hgo)))
    # the smallest filtered theta that converges no slower than the HGO
    for theta in (35, 40, 45, 50, 60):
        filt = ["controller.observer=filtered-hgo", f"controller.theta={theta}"]
        if convergence_time(exogen.simulate(exogen.load_scenario("hgo-do-fb", base + filt))) <= t_hgo:
            break
    else:
        pytest.fail("no filtered theta converges as fast as the HGO")
    # paired runs (the same noise for both): lower on every seed over 2-10 s
    for seed in (1, 2, 3):
        noise = ["sensor.noise_std_rad=0.001", f"sensor.seed={seed}"]
        noisy_hgo = exogen.simulate(exogen.load_scenario("hgo-do-fb", base + hgo + noise))
        noisy_filt = exogen.simulate(exogen.load_scenario("hgo-do-fb", base + filt + noise))
        assert np.all(vel_rmse(noisy_filt) < vel_rmse(noisy_hgo)), (seed, theta, vel_rmse(noisy_filt),
                                                                    vel_rmse(noisy_hgo))


def test_filtered_hgo_needs_the_embedded_controller():
    with pytest.raises(exogen.ScenarioError, match="controller.rate_hz"):
        exogen.load_scenario("hgo-do", ["controller.observer=filtered-hgo"])


@needs_gcc
def test_float_controller_fmu_builds_from_its_sources_and_agrees_with_simulate(tmp_path):
    """The float build in an FMU: sources/ holds the wrapper NAME_controller_f32.c and the one source it includes
    (copied, not listed), and the closed loop's numbers are exogen.simulate's with controller.precision=float."""
    fmpy = pytest.importorskip("fmpy")
    from exogen import fmu
    over = ["controller.rate_hz=1000", "simulation.duration=1", "controller.precision=float"]
    path = fmu.build("exo3-hgo-do-fb", "closed-loop", tmp_path / "f.fmu", over)
    files = set(zipfile.ZipFile(path).namelist())
    assert {"sources/exo3_controller_f32.c", "sources/exo3_controller.c", "sources/exo3_controller_f32.h"} <= files
    listed = zipfile.ZipFile(path).read("modelDescription.xml").decode()
    assert 'name="exo3_controller_f32.c"' in listed and 'name="exo3_controller.c"' not in listed
    sc = exogen.load_scenario("exo3-hgo-do-fb", over)
    res = exogen.simulate(sc)
    names = [f"q{i + 1}" for i in range(3)] + [f"tau{i + 1}" for i in range(3)]
    r = fmpy.simulate_fmu(str(path), start_time=0.0, stop_time=1.0, step_size=1e-3, output_interval=1e-3,
                          output=names)
    q = np.stack([r[f"q{i + 1}"] for i in range(3)], axis=1)
    tau = np.stack([r[f"tau{i + 1}"] for i in range(3)], axis=1)
    assert len(r["time"]) == len(res.t)
    assert np.abs(q - res.x[:, 0:6:2]).max() <= 1e-9 and np.abs(tau - res.tau).max() <= 1e-9
