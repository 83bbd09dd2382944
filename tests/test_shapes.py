"""The run loop's specialised steps (docs/design.md section 7): loop.h compiles exo_advance with constant sizes
for every shape generated/exo_shapes.h lists, and with the sizes read at run time for any other. Both builds of
one closed loop, in a C harness of loop.h (tests/data/shape_harness.c), agree with exogen.simulate to 1e-12 of
each state's scale, and the header lists exactly the shapes of every model's closed loops (NAME_meta.py)."""
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import exogen
from exogen.models.registry import meta
from exogen.sim.simulate import Loop

ROOT = Path(__file__).resolve().parents[1]
HARNESS = ROOT / "tests" / "data" / "shape_harness.c"
SCENARIOS = ["nominal", "do-full-state", "hgo-do", "exo3-nominal", "exo3-hgo-do-fb"]


def listed():
    text = (ROOT / "generated" / "exo_shapes.h").read_text()
    body = re.search(r"#define EXO_SHAPES\(X\)(.*)", text).group(1)
    return {tuple(int(v) for v in m) for m in re.findall(r"X\((\d+), (\d+), (\d+)\)", body)}


def test_the_header_lists_every_closed_loops_shape():
    """Every shipped model's closed loops, and no model's in particular: chains of 2..4 joints."""
    want = set()
    for name in exogen.models.names():
        info = meta(name)
        want |= {(len(info["modes"][m]), len(info["angles"][m]), info["n"]) for m in info["modes"]}
    assert want <= listed()
    # design.md sections 1, 4, 6: the plant (q, qdot per joint), + the DO's z, + the HGO's qhat, what and z
    assert listed() >= {(2 * J, J, J) for J in (2, 3, 4)} | {(3 * J, J, J) for J in (2, 3, 4)} \
        | {(5 * J, 2 * J, J) for J in (2, 3, 4)}
    assert {j for _, _, j in listed()} == {2, 3, 4}


def build(loop, shaped, where):
    """The harness for the scenario's closed loop, with or without exo_shapes.h: the executable's path."""
    info = loop.model.meta
    mode, variant, ext = info["loops"][loop.index]
    name = info["name"]
    angles = info["angles"][mode]
    exe = where / f"{name}_{mode}_{variant}_{int(ext)}_{int(shaped)}"
    cmd = ["gcc", "-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-fno-math-errno",
           f"-DLOOP={name}_{mode}_{variant}{'_x' if ext else ''}", f"-DPARAMS={name}_params",
           f"-DCONSTS={info['symbols']['loops'][loop.index][1]}",
           f'-DKERNELS="{name}_kernels.h"', f"-DN_OUT={len(info['outputs'])}", f"-DN_ANGLES={len(angles)}",
           "-DANGLES={" + ", ".join(map(str, angles)) + "}", *([] if shaped else ["-DNO_SHAPES"]),
           f"-I{ROOT / 'generated'}", f"-I{ROOT / 'src' / 'exogen' / 'native'}", str(HARNESS),
           str(ROOT / "generated" / f"{name}_kernels.c"), str(ROOT / "generated" / f"{name}_constants.c"), "-o",
           str(exe), "-lm"]
    done = subprocess.run(cmd, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-3000:]
    return exe


@pytest.mark.skipif(shutil.which("gcc") is None, reason="no gcc")
@pytest.mark.parametrize("name", SCENARIOS)
def test_the_shaped_and_the_general_steps_agree_with_simulate(name, tmp_path):
    sc = exogen.load_scenario(name, ["simulation.duration=2"])
    loop = Loop(sc)
    assert loop.sampler is None and loop.delay() is None
    shape = (len(loop.x0), len(loop.model.meta["angles"][loop.model.meta["loops"][loop.index][0]]), loop.model.n)
    assert shape in listed()
    record = tmp_path / "record.bin"
    record.write_bytes(np.ascontiguousarray(loop.raw).tobytes())
    want = exogen.simulate(sc).state
    scale = np.abs(want).max(axis=0)
    for shaped in (True, False):
        exe = build(loop, shaped, tmp_path)
        out = subprocess.run([str(exe), str(record), repr(sc.h), str(sc.n_steps), str(sc.k_on),
                              *map(repr, map(float, loop.x0))], capture_output=True, text=True, timeout=300)
        assert out.returncode == 0, out.stderr
        got = np.array(out.stdout.split(), dtype=float)
        assert np.all(np.abs(got - want[-1]) <= 1e-12 * scale), (shaped, got - want[-1])
