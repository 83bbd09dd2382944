"""The generated embedded controller and the sampled-data simulation (issue 6)."""
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import exogen
from exogen import sampled

ROOT = Path(__file__).resolve().parents[1]
GEN = ROOT / "generated"
CONTROLLERS = ["exo_controller.c", "exo_controller_f32.c"]
needs_gcc = pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")


@needs_gcc
@pytest.mark.parametrize("source", CONTROLLERS)
def test_controller_uses_nothing_but_sin_cos_and_has_no_globals(source, tmp_path):
    obj = tmp_path / "c.o"
    subprocess.run(["gcc", "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-Wdouble-promotion", "-O2",
                    "-c", str(GEN / source), "-o", str(obj)], check=True)
    syms = subprocess.run(["nm", str(obj)], capture_output=True, text=True, check=True).stdout.split("\n")
    undefined = sorted(line.split()[-1] for line in syms if line.strip().startswith("U "))
    allowed = {"sin", "cos", "sqrt", "sinf", "cosf", "sqrtf", "sincos", "sincosf"}
    assert set(undefined) <= allowed, undefined
    # mutable data (bss, data, common), global or static: none. Read-only literal pools (r .LC*) are constants.
    data = [line for line in syms if len(line.split()) == 3 and line.split()[1] in "BbDdC"]
    assert data == [], data
    if source.endswith("f32.c"):
        assert "sinf" in (GEN / source).read_text() and " sin(" not in (GEN / source).read_text()


def sampled_run(name, rate, extra=()):
    return exogen.simulate(exogen.load_scenario(name, ["simulation.h=0.0001", f"controller.rate_hz={rate}",
                                                       *extra]))


@pytest.mark.parametrize("name", ["nominal", "do-full-state", "hgo-do", "hgo-do-fb"])
def test_sampled_data_approaches_continuous_at_least_linearly(name):
    ref = exogen.simulate(exogen.load_scenario(name, ["simulation.h=0.0001"]))
    rates = np.array([100.0, 1000.0, 10000.0])
    errs = np.array([np.abs(sampled_run(name, r).x[:, 0::2] - ref.x[:, 0::2]).max() for r in rates])
    assert np.all(np.diff(errs) < 0)
    slope = np.polyfit(np.log(1 / rates), np.log(errs), 1)[0]
    # zero-order hold is first order in the sample period (measured slope 0.97 to 1.00)
    assert slope >= 0.95, (slope, errs)
    assert errs[-1] < 1e-3


def test_float_controller_within_1e4_of_double():
    base = ["controller.rate_hz=1000"]
    d = exogen.simulate(exogen.load_scenario("hgo-do", base))
    f = exogen.simulate(exogen.load_scenario("hgo-do", base + ["controller.precision=float"]))
    diff = np.abs(f.x[:, 0::2] - d.x[:, 0::2]).max()
    assert 0 < diff < 1e-4


@pytest.mark.parametrize("name", ["hgo-do", "hgo-do-fb"])
def test_16_bit_encoder_tracks_within_2x_of_ideal(name):
    base = ["controller.rate_hz=1000"]
    ideal = exogen.simulate(exogen.load_scenario(name, base))
    enc = exogen.simulate(exogen.load_scenario(name, base + [f"sensor.quantization_rad={2 * np.pi / 2**16}"]))
    rmse = lambda r: np.sqrt(np.mean(r.error**2, axis=0))   # noqa: E731
    assert not np.array_equal(ideal.x, enc.x)
    assert np.all(rmse(enc) <= 2 * rmse(ideal))


def test_noise_is_reproducible_from_the_seed():
    base = ["controller.rate_hz=1000", "sensor.noise_std_rad=0.001", "simulation.duration=2.0"]
    a = exogen.simulate(exogen.load_scenario("hgo-do", base + ["sensor.seed=1"]))
    b = exogen.simulate(exogen.load_scenario("hgo-do", base + ["sensor.seed=1"]))
    c = exogen.simulate(exogen.load_scenario("hgo-do", base + ["sensor.seed=2"]))
    assert np.array_equal(a.x, b.x) and not np.array_equal(a.x, c.x)


def test_euler_discretization_runs_and_differs_from_rk4():
    base = ["controller.rate_hz=100", "simulation.duration=5.0"]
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
#include "exo_controller.h"
int main(void)
{
    exo_controller_params p;
    exo_controller c;
    double s[6], q[2], w[2], tau[2], t;
    int i, cfg, n;
    for (i = 0; i < 2; ++i) if (scanf("%lf %lf %lf %lf", &p.model.m[i], &p.model.l[i], &p.model.d[i],
                                      &p.model.I[i]) != 4) return 1;
    if (scanf("%lf", &p.model.g) != 1) return 1;
    for (i = 0; i < 2; ++i) if (scanf("%lf %lf %lf %lf %lf %lf %lf", &p.kp[i], &p.kd[i], &p.alpha[i],
                                      &p.theta[i], &p.ref_amp[i], &p.ref_freq[i], &p.ref_offset[i]) != 7) return 1;
    if (scanf("%lf %d %d", &p.Ts, &cfg, &p.method) != 3) return 1;
    p.config = cfg;
    for (i = 0; i < 6; ++i) if (scanf("%lf", &s[i]) != 1) return 1;
    if (scanf("%d", &n) != 1) return 1;
    q[0] = q[1] = 0;
    exo_controller_init(&c, &p, q);
    for (i = 0; i < 6; ++i) c.s[i] = s[i];
    while (n-- > 0) {
        if (scanf("%lf %lf %lf %lf %lf", &t, &q[0], &q[1], &w[0], &w[1]) != 5) return 1;
        exo_controller_step(&c, &p, t, q, w, tau);
        printf("%.17g %.17g\n", tau[0], tau[1]);
    }
    return 0;
}
"""


@needs_gcc
@pytest.mark.parametrize("name", ["nominal", "do-full-state", "hgo-do", "hgo-do-fb"])
def test_c_harness_gives_the_simulations_torques(name, tmp_path):
    sc = exogen.load_scenario(name, ["controller.rate_hz=1000", "simulation.duration=12.0"])
    res = exogen.simulate(sc)
    n_sub = int(round(1 / (sc.rate_hz * sc.h)))
    idx = np.arange(0, sc.n_steps + 1, n_sub)
    cp = sampled.controller_params(sc)
    xhat0 = np.array(sc.data["initial"]["xhat"])
    s0 = np.concatenate([xhat0, -np.array(cp["alpha"]) * xhat0[1::2]])
    lines = [" ".join(repr(float(cp[k][i])) for k in ("m", "l", "d", "I")) for i in range(2)] + [repr(cp["g"])]
    lines += [" ".join(repr(float(cp[k][i])) for k in ("kp", "kd", "alpha", "theta", "ref_amp", "ref_freq",
                                                          "ref_offset")) for i in range(2)]
    lines += [f"{cp['Ts']!r} {exogen._core.CONFIGS[cp['config']]} 0", " ".join(repr(float(v)) for v in s0),
              str(len(idx))]
    lines += [" ".join(repr(float(v)) for v in (res.t[k], res.x[k, 0], res.x[k, 2], res.x[k, 1], res.x[k, 3]))
              for k in idx]
    exe = tmp_path / "harness"
    (tmp_path / "harness.c").write_text(HARNESS)
    subprocess.run(["gcc", "-std=c99", "-O2", "-I", str(GEN), str(tmp_path / "harness.c"),
                    str(GEN / "exo_controller.c"), "-lm", "-o", str(exe)], check=True)
    out = subprocess.run([str(exe)], input="\n".join(lines) + "\n", capture_output=True, text=True, check=True)
    tau_c = np.array([[float(v) for v in line.split()] for line in out.stdout.splitlines()])
    assert tau_c.shape == (len(idx), 2)
    assert np.abs(tau_c - res.tau[idx]).max() <= 1e-12 * max(1.0, np.abs(res.tau).max())


def test_controller_class_steps_like_the_board():
    sc = exogen.load_scenario("hgo-do-fb", ["controller.rate_hz=1000"])
    c = exogen.Controller(sampled.controller_params(sc), [0.1, 0.1])
    first = c.step(0.0, [0.1, 0.1])
    again = c.step(0.001, [0.1, 0.1])
    assert first.shape == (2,) and np.all(np.isfinite(first)) and not np.array_equal(first, again)
    f = exogen.Controller(sampled.controller_params(sc), [0.1, 0.1], single=True)
    assert np.allclose(f.step(0.0, [0.1, 0.1]), first, rtol=1e-5)


ARM = shutil.which("arm-none-eabi-gcc")


@pytest.mark.skipif(ARM is None, reason="gcc-arm-none-eabi not installed")
@pytest.mark.parametrize("source", CONTROLLERS)
def test_builds_for_cortex_m4f(source, tmp_path):
    obj = tmp_path / "c.o"
    subprocess.run([ARM, "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2", "-mcpu=cortex-m4",
                    "-mthumb", "-mfpu=fpv4-sp-d16", "-mfloat-abi=hard", "-fstack-usage", "-c", str(GEN / source),
                    "-o", str(obj)], check=True, cwd=tmp_path)
    size = subprocess.run(["arm-none-eabi-size", str(obj)], capture_output=True, text=True, check=True).stdout
    stack = (tmp_path / "c.su").read_text()
    assert "controller_step" in stack
    print(f"\n{source}:\n{size}{stack}")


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
    # paired runs (the same noise for both): lower on every seed; measured 3 to 7 % lower at theta 45 vs 30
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
def test_the_board_example_builds_strict_and_runs(tmp_path):
    exe = tmp_path / "example"
    subprocess.run(["gcc", "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2", "-I", str(GEN),
                    str(ROOT / "examples" / "embedded" / "main.c"), str(GEN / "exo_controller.c"), "-lm",
                    "-o", str(exe)], check=True)
    out = subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout
    assert out.count("tau = [") == 5
