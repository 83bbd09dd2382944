"""The scalar core's copies (setup.py hot(): GCC's target_clones, one copy of the closed loops and the run
loop per x86-64 level, the CPU's picked at load; docs/install.md): the copy this CPU runs, and on emulated
older CPUs (qemu-x86_64 -cpu) the one each picks. In every copy simulate, the Stepper and the scalar batch
agree bit for bit, and each copy agrees with this process's to 1e-12 of each state's scale (copies
differ in rounding only: FMA contraction in x86-64-v3)."""
import json
import subprocess
import sys

import numpy as np
import pytest

import exogen
from test_dispatch import LINUX_X86, NO_AVX2, QEMU, cpuinfo_flags, emulated, lanes_env, qemu_version

# simulate, the Stepper and the scalar batch of a scenario in one process: argv scenario, duration
PATHS = r'''
import json, sys
import numpy as np
import exogen
sc = exogen.load_scenario(sys.argv[1], [f"simulation.duration={sys.argv[2]}"])
res = exogen.simulate(sc)
st = exogen.Stepper(sc)
st.step(sc.n_steps)
b = exogen.simulate_batch(sc, np.repeat(sc.params()[None], 2), simd=False)
print(json.dumps({"scalar": exogen.native_info()["scalar"], "simulate": res.state[-1].tolist(),
                  "stepper": st.state.tolist(), "batch": b.final_state.tolist()}))
'''
V3 = {"avx2", "fma", "bmi1", "bmi2", "f16c", "movbe", "abm"}


def paths_in(prefix, name, duration, tmp_path):
    res = subprocess.run([*prefix, sys.executable, "-c", PATHS, name, str(duration)], env=lanes_env(),
                         cwd=tmp_path, capture_output=True, text=True, timeout=900)
    assert res.returncode == 0, res.stderr[-3000:]
    return json.loads(res.stdout.strip().splitlines()[-1])


def assert_paths(got, sc):
    """simulate, Stepper and batch bit-equal in the copy; within 1e-12 of scale of this process's simulate."""
    assert got["simulate"] == got["stepper"] == got["batch"][0] == got["batch"][1]
    ref = exogen.simulate(sc).state
    scale = np.abs(ref).max(axis=0)
    assert np.all(np.abs(np.array(got["simulate"]) - ref[-1]) <= 1e-12 * scale)


@pytest.mark.skipif(not LINUX_X86, reason="x86-64 Linux only (/proc/cpuinfo)")
def test_this_cpu_runs_the_copy_of_its_level():
    """The copy the resolver picks, told apart by the kernel's own CPU flags (not by __builtin_cpu_supports)."""
    got = exogen.native_info()["scalar"]
    if got == "portable":
        pytest.skip("this build made one copy (EXOGEN_MARCH)")
    flags = cpuinfo_flags()
    want = "x86-64-v3" if V3 <= flags else "default"
    assert got == want, (got, sorted(flags & V3))


@pytest.mark.parametrize("name", ["hgo-do", "exo3-hgo-do-fb"])
def test_simulate_stepper_and_batch_agree_bit_for_bit_in_this_copy(name, tmp_path):
    sc = exogen.load_scenario(name, ["simulation.duration=0.5"])
    assert_paths(paths_in([], name, 0.5, tmp_path), sc)


# the CPU model and the copy it must run; TCG runs AVX2 from QEMU 7.2 on
EMULATED = [(NO_AVX2, "default", (0, 0)), ("Haswell", "x86-64-v3", (7, 2))]


@pytest.mark.skipif(QEMU is None, reason="qemu-x86_64 not installed (Debian: qemu-user)")
@pytest.mark.parametrize("cpu, copy, since", EMULATED, ids=[c for c, _, _ in EMULATED])
def test_an_emulated_older_cpu_runs_its_copy_and_agrees(cpu, copy, since, tmp_path):
    if exogen.native_info()["scalar"] == "portable":
        pytest.skip("this build made one copy (EXOGEN_MARCH)")
    if qemu_version() < since:
        pytest.skip(f"qemu {qemu_version()} cannot run {cpu}'s instructions")
    sc = exogen.load_scenario("hgo-do", ["simulation.duration=0.05"])
    got = paths_in(emulated(cpu), "hgo-do", 0.05, tmp_path)
    assert got["scalar"] == copy
    assert_paths(got, sc)
