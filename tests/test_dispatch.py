"""The SIMD lanes' CPU targets (exogen.models.lanes, docs/install.md): the probe, the pick, each target's results,
and the baseline and AVX2 targets on emulated older CPUs (qemu-x86_64 -cpu, where installed)."""
import json
import os
import platform
import re
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import exogen
from conftest import ROOT, assert_matches_scalar
from exogen import _cpu
from exogen.models import lanes
from exogen.sim.batch import BatchResult
from exogen.errors import UsageError

FIELDS = ("final_state", "iae", "ise", "rmse", "iae_on", "ise_on", "rmse_on", "t_diverged", "t", "states")
LINUX_X86 = sys.platform.startswith("linux") and platform.machine() == "x86_64"
QEMU = shutil.which("qemu-x86_64") if LINUX_X86 else None

# a SIMD batch twice in this process's target: argv scenario, duration, records .npy, results .npz
BATCH = r'''
import json, sys
import numpy as np
import exogen
name, duration, src, dst = sys.argv[1:5]
sc = exogen.load_scenario(name, [f"simulation.duration={duration}"])
p = np.load(src)
runs = [exogen.simulate_batch(sc, p, trajectories=True, decimate=10, simd=True) for _ in range(2)]
np.savez(dst, **{f"{k}{i}": getattr(r, k) for i, r in enumerate(runs) for k in FIELDS})
print(json.dumps(exogen.native_info()))
'''.replace("FIELDS", repr(FIELDS))


def cpuinfo_flags():
    """The CPU's flags as the kernel lists them (independent of the probe's __builtin_cpu_supports)."""
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("flags"):
            return set(line.split(":", 1)[1].split())
    return set()


def records(sc, n, seed):
    """n of the scenario's records with the plant's masses, the load and its onset jittered (the onset at
    least 1 s before the end: the *_on metrics of a window of a few steps are sums too short for 1e-12)."""
    rng = np.random.default_rng(seed)
    p = np.repeat(sc.params()[None], n)
    p["plant"]["m"] *= rng.uniform(0.9, 1.1, p["plant"]["m"].shape)
    p["tau_load"] *= rng.uniform(0.5, 2.0, p["tau_load"].shape)
    p["t_on"] = rng.uniform(0.0, max(sc.duration - 1.0, 0.0), n)
    return p


def batch_in(prefix, env, name, duration, p, tmp_path):
    """Run BATCH under `prefix` (e.g. qemu) with `env`; (native_info, first result, second result)."""
    np.save(tmp_path / "p.npy", p)
    out = tmp_path / "b.npz"
    res = subprocess.run([*prefix, sys.executable, "-c", BATCH, name, str(duration), str(tmp_path / "p.npy"),
                          str(out)], env=env, cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stderr[-3000:]
    z = np.load(out)
    runs = [BatchResult(params=p, **{k: z[f"{k}{i}"] for k in FIELDS}) for i in range(2)]
    return json.loads(res.stdout.strip().splitlines()[-1]), runs[0], runs[1]


def assert_bit_equal(a, b):
    for k in FIELDS:
        assert np.array_equal(getattr(a, k), getattr(b, k), equal_nan=True), k


def emulated(cpu):
    """The command prefix that runs a program on QEMU's `cpu` model. OpenBLAS (numpy's matmul) is told its
    SSE3 kernels: under qemu-user its own CPU detection picks kernels the emulated model lacks."""
    return [QEMU, "-cpu", cpu, "-E", "OPENBLAS_CORETYPE=Prescott"]


def lanes_env(**kw):
    """This process's environment without EXOGEN_LANES, plus kw."""
    env = {k: v for k, v in os.environ.items() if k != lanes.ENV}
    env.update(kw)
    return env


# --- the probe and the pick --------------------------------------------------------------------------------

@pytest.mark.skipif(not LINUX_X86, reason="x86-64 Linux only (/proc/cpuinfo)")
def test_the_probe_agrees_with_the_kernels_cpu_flags():
    flags = cpuinfo_flags()
    for feature in sorted({f for t in lanes.TARGETS.values() for f in t}):
        assert _cpu.supports(feature) == (feature in flags), feature
    with pytest.raises(ValueError, match="unknown CPU feature"):
        _cpu.supports("sse9")


@pytest.mark.skipif(not LINUX_X86, reason="x86-64 Linux only (/proc/cpuinfo)")
def test_the_default_pick_is_the_best_target_the_cpu_lists(monkeypatch):
    monkeypatch.delenv(lanes.ENV, raising=False)
    flags = cpuinfo_flags()
    built = _cpu.BUILT
    expect = [t for t in lanes.TARGETS if t in built and set(lanes.TARGETS[t]) <= flags][-1] \
        if lanes.MARCH not in built else lanes.MARCH
    info = exogen.native_info()
    assert info["lanes"] == expect and info["built"] == list(built) and info["forced"] is None
    assert info["width"] == lanes.module().LANES >= 1


def test_a_forced_target_the_cpu_lacks_or_the_build_has_not_is_a_one_line_error():
    built = ("base", "avx2", "avx512")
    assert lanes.pick(built, lambda f: False, None) == "base"
    assert lanes.pick(built, lambda f: f in ("avx2", "fma"), None) == "avx2"
    assert lanes.pick(built, lambda f: True, None) == "avx512"
    assert lanes.pick(built, lambda f: True, "avx2") == "avx2"
    assert lanes.pick(("native",), lambda f: False, None) == "native"
    with pytest.raises(UsageError, match=r"^EXOGEN_LANES=avx2: this CPU lacks avx2, fma; it runs base$"):
        lanes.pick(built, lambda f: False, "avx2")                   # an older CPU: no AVX at all
    with pytest.raises(UsageError, match=r"this CPU lacks avx512f, avx512dq, avx512cd, avx512bw, avx512vl; "
                                         r"it runs base, avx2$"):
        lanes.pick(built, lambda f: f in ("avx2", "fma"), "avx512")
    for bad in ("avx9", "native"):
        with pytest.raises(UsageError, match=r"not a target of this build; it has base, avx2, avx512"):
            lanes.pick(built, lambda f: True, bad)
    with pytest.raises(UsageError, match=r"it has native"):
        lanes.pick(("native",), lambda f: True, "base")


def test_the_sweep_cli_names_a_bad_exogen_lanes_and_writes_nothing(tmp_path):
    env = lanes_env(**{lanes.ENV: "avx9"})
    res = subprocess.run([sys.executable, "-m", "exogen.sweep", str(ROOT / "scenarios/sweeps/mass-inertia-mc.toml"),
                          "--out", str(tmp_path / "out"), "--quiet"], env=env, capture_output=True, text=True)
    assert res.returncode == 2, res.stderr
    assert res.stderr.count("\n") == 1 and res.stderr.startswith("error: EXOGEN_LANES='avx9': not a target")
    assert not (tmp_path / "out").exists()


# --- each target's results ---------------------------------------------------------------------------------

@pytest.mark.parametrize("target", list(lanes.TARGETS) + [lanes.MARCH])
@pytest.mark.parametrize("name", ["hgo-do", "exo3-hgo-do-fb"])
def test_each_target_is_bit_equal_run_to_run_and_equals_the_scalar_batch(target, name, tmp_path):
    info = exogen.native_info()
    if target not in info["runnable"]:
        pytest.skip(f"target {target} not built or not runnable here (built {info['built']}, cpu {info['cpu']})")
    sc = exogen.load_scenario(name, ["simulation.duration=11.0"])
    p = records(sc, 11, 15)                # one full group of 8 lanes and a part one
    got, a, b = batch_in([], lanes_env(**{lanes.ENV: target}), name, 11.0, p, tmp_path)
    assert got["lanes"] == target and got["forced"] == target
    assert_bit_equal(a, b)
    assert_matches_scalar(sc, p, a)


# --- emulated older CPUs -----------------------------------------------------------------------------------

def qemu_version():
    out = subprocess.run([QEMU, "--version"], capture_output=True, text=True).stdout
    m = re.search(r"version (\d+)\.(\d+)", out)
    return (int(m.group(1)), int(m.group(2))) if m else (0, 0)


# a CPU model without AVX2 and FMA: Sandy Bridge (AVX only), since numpy 2.4's wheels die of an illegal
# instruction on the older Nehalem and Westmere models before exogen is imported; less the two features
# QEMU's TCG lacks, which it would warn of on stderr
NO_AVX2 = "SandyBridge,-x2apic,-tsc-deadline"
# the CPU model, the target it must pick; TCG runs AVX2 from QEMU 7.2 on
EMULATED = [(NO_AVX2, "base", (0, 0)), ("Haswell", "avx2", (7, 2))]


@pytest.mark.skipif(QEMU is None, reason="qemu-x86_64 not installed (Debian: qemu-user)")
@pytest.mark.parametrize("cpu, target, since", EMULATED, ids=[c for c, _, _ in EMULATED])
def test_an_emulated_older_cpu_picks_its_target_and_equals_the_scalar_batch(cpu, target, since, tmp_path):
    if lanes.MARCH in _cpu.BUILT:
        pytest.skip("an EXOGEN_MARCH build has one target, for the build machine")
    if target not in _cpu.BUILT:
        pytest.skip(f"target {target} not built here")
    if qemu_version() < since:
        pytest.skip(f"qemu {qemu_version()} cannot run {cpu}'s instructions")
    sc = exogen.load_scenario("hgo-do", ["simulation.duration=0.05"])
    p = records(sc, 3, 16)
    got, a, b = batch_in(emulated(cpu), lanes_env(), "hgo-do", 0.05, p, tmp_path)
    assert got["lanes"] == target and got["forced"] is None
    assert set(got["cpu"]) == set(lanes.TARGETS[target]), got["cpu"]
    assert_bit_equal(a, b)
    assert_matches_scalar(sc, p, a)


@pytest.mark.skipif(QEMU is None, reason="qemu-x86_64 not installed (Debian: qemu-user)")
def test_the_emulated_cpu_without_avx2_lacks_it_and_a_forced_avx2_is_refused(tmp_path):
    """The control: on the emulated CPU the AVX2 module itself dies of an illegal instruction (the issue's
    crash), so the test above runs where the portable path matters; forcing it is a one-line error."""
    if "avx2" not in _cpu.BUILT:
        pytest.skip("no avx2 target in this build")
    direct = ("import importlib, numpy as np, exogen; from exogen.models import lanes\n"
              "mod = importlib.import_module('exogen._lanes_avx2'); lanes.module = lambda: mod\n"
              "sc = exogen.load_scenario('hgo-do', ['simulation.duration=0.01'])\n"
              "exogen.simulate_batch(sc, np.repeat(sc.params()[None], 2), simd=True)\n")
    res = subprocess.run([*emulated(NO_AVX2), sys.executable, "-c", direct], env=lanes_env(),
                         cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert res.returncode in (-signal.SIGILL, 128 + signal.SIGILL), (res.returncode, res.stderr[-2000:])
    res = subprocess.run([*emulated(NO_AVX2), sys.executable, "-m", "exogen.sweep",
                          str(ROOT / "scenarios/sweeps/mass-inertia-mc.toml"), "--out", str(tmp_path / "out")],
                         env=lanes_env(**{lanes.ENV: "avx2"}), cwd=tmp_path, capture_output=True, text=True,
                         timeout=600)
    assert res.returncode == 2, res.stderr[-2000:]
    assert res.stderr.strip() == "error: EXOGEN_LANES=avx2: this CPU lacks avx2, fma; it runs base"
    assert not (tmp_path / "out").exists()
