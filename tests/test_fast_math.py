"""The board controller's fault contract under -ffast-math and -ffinite-math-only (issue 33, item 3).

The controllers of generated/ are compiled here with the strict flags, with and
without the flags that let a compiler assume no NaN and no infinity, and driven
through ctypes with NaN and infinite measurements and with a finite measurement
whose update overflows: the status must be BAD_MEASUREMENT or BAD_STATE and the
torque the last good one, finite. A control build shows that the same flags do
fold isfinite() away on this compiler, so the test would catch a controller
that relied on it.
"""
import ctypes
import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from test_embedded_c import SIZES, STRICT, Controller, model_params, stems

ROOT = Path(__file__).resolve().parents[1]
GCC = shutil.which("gcc")
pytestmark = pytest.mark.skipif(GCC is None, reason="gcc not installed")
OK, SATURATED, BAD_MEASUREMENT, BAD_STATE = 0, 1, 2, 3
NOMINAL, DO, HGO_DO, HGO_DO_FB = 0, 1, 2, 3
FLAGS = {"strict": [], "fast-math": ["-ffast-math"], "finite-math-only": ["-ffinite-math-only"],
         "fast-math-O3": ["-ffast-math", "-O3", "-march=native"]}


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """{(model, flags): ctypes library} of generated/'s two precisions, one library per model and flag set."""
    out = {}
    for name in ("exo2", "exo3"):
        d = tmp_path_factory.mktemp(name)
        srcs = []
        for stem in stems(name).values():
            ns = stem.replace("_controller", "")
            (d / f"sizes_{ns}.c").write_text(SIZES.format(stem=stem, ns=ns))
            srcs += [str(ROOT / "generated" / f"{stem}.c"), str(d / f"sizes_{ns}.c")]
        for label, extra in FLAGS.items():
            so = d / f"lib{name}-{label}.so"
            objs = [compile_object(src, d / f"{Path(src).stem}-{label}.o", [*STRICT, *extra, "-fPIC", "-I",
                                                                              str(ROOT / "generated")])
                    for src in srcs]
            link(objs, so)
            out[name, label] = ctypes.CDLL(str(so))
    return out


def compile_object(src, obj, flags):
    """src compiled with flags into obj (the flags, -ffast-math among them, at compile time only)."""
    subprocess.run([GCC, *flags, "-c", str(src), "-o", str(obj)], check=True, capture_output=True, text=True)
    return obj


def link(objs, so):
    """A shared library of objs, linked without -ffast-math: linked with it, GCC 12 adds crtfastmath.o,
    which sets flush-to-zero in this whole test process when the library loads (and 5e-324 reads as 0)."""
    subprocess.run([GCC, "-shared", *map(str, objs), "-lm", "-o", str(so)], check=True, capture_output=True,
                   text=True)


def test_the_flags_do_remove_isfinite_on_this_compiler(tmp_path):
    """The control: with -ffast-math, gcc folds isfinite(NaN) to 1; the integer exponent test keeps 0."""
    src = tmp_path / "probe.c"
    src.write_text("#include <math.h>\n#include <stdint.h>\n#include <string.h>\n"
                   "int libc_test(double x) { return isfinite(x) != 0; }\n"
                   "int bit_test(double x) { union { double f; uint64_t u; } b; b.f = x;\n"
                   "  return (b.u & 0x7FF0000000000000u) != 0x7FF0000000000000u; }\n")
    so = tmp_path / "probe.so"
    link([compile_object(src, tmp_path / "probe.o", ["-std=c99", "-O2", "-ffast-math", "-fPIC"])], so)
    lib = ctypes.CDLL(str(so))
    for f in (lib.libc_test, lib.bit_test):
        f.argtypes = [ctypes.c_double]
    if lib.libc_test(math.nan) != 1:
        pytest.skip("this gcc keeps isfinite() under -ffast-math: the control shows nothing")
    assert [lib.bit_test(v) for v in (math.nan, math.inf, -math.inf, 1.0, 1e308, 5e-324)] == [0, 0, 0, 1, 1, 1]


def _settled(lib, name, precision, config):
    par = model_params(name, config)
    ctl = Controller(lib, name, precision, par)
    n = par["n"]
    ref = [np.full(n, 0.1), np.zeros(n), np.zeros(n)]
    ctl.init(np.full(n, 0.1))
    for _ in range(5):
        assert ctl.step(np.full(n, 0.1), np.zeros(n), ref)[0] == OK
    return ctl, ref, n


@pytest.mark.parametrize("flags", list(FLAGS))
@pytest.mark.parametrize("precision", ["double", "float"])
@pytest.mark.parametrize("name", ["exo2", "exo3"])
@pytest.mark.parametrize("config", [DO, HGO_DO_FB])
def test_nan_and_inf_measurements_are_bad_and_the_torque_finite(built, name, precision, flags, config):
    ctl, ref, n = _settled(built[name, flags], name, precision, config)
    held = np.array(ctl.c.tau[:], dtype=float)
    assert np.all(np.isfinite(held))
    readings = [math.nan, math.inf, -math.inf]
    for joint in range(n):
        for bad in readings:
            q = np.full(n, 0.1)
            q[joint] = bad
            st, tau = ctl.step(q, np.zeros(n), ref)
            assert st == BAD_MEASUREMENT, (joint, bad, st)
            assert np.all(np.isfinite(tau)) and np.array_equal(tau, held)
            if config == DO:                                  # the velocity is read: bad too
                w = np.zeros(n)
                w[joint] = bad
                st, tau = ctl.step(np.full(n, 0.1), w, ref)
                assert st == BAD_MEASUREMENT and np.array_equal(tau, held), (joint, bad, st)
    # a finite reading whose update overflows: rolled back, the torque held
    huge = np.full(n, 1e300 if precision == "double" else 1e38)     # c(q, qdot) and the HGO's innovation overflow
    st, tau = ctl.step(huge, huge, ref)
    assert st == BAD_STATE and np.array_equal(tau, held)
    assert ctl.step(np.full(n, 0.1), np.zeros(n), ref)[0] == OK


@pytest.mark.parametrize("flags", ["fast-math", "finite-math-only"])
@pytest.mark.parametrize("precision", ["double", "float"])
def test_randomized_steps_keep_the_contract(built, precision, flags):
    """500 random readings, a fifth of them non-finite: never OK with a non-finite entry, torque always finite
    (the issue's 500,000-step try broke this 279,555 times with isfinite())."""
    rng = np.random.default_rng(7)
    ctl, ref, n = _settled(built["exo3", flags], "exo3", precision, DO)
    for _ in range(500):
        q, w = rng.normal(0.1, 0.05, n), rng.normal(0.0, 0.5, n)
        bad = rng.random(2 * n) < 0.1
        x = np.concatenate([q, w])
        x[bad] = rng.choice([math.nan, math.inf, -math.inf], bad.sum())
        st, tau = ctl.step(x[:n], x[n:], ref)
        assert np.all(np.isfinite(tau))
        assert st == (BAD_MEASUREMENT if bad.any() else st) and (st in (OK, SATURATED)) == (not bad.any())
