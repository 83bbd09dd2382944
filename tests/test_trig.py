"""The run loops' carried sin and cos (src/exogen/native/trig.h) against libm, in ulps (issue 16).

The stage values come from the step's start by the addition formula with a series in the increment;
they must stay within a few ulp of libm's sin and cos at the same argument, or the trajectories would
drift from the ones pinned before the change (tests/test_pinned.py). Both builds of the scalar core:
portable, and x86-64-v3 with FMA contraction (setup.py's target_clones).
"""
import shutil
import subprocess

import numpy as np
import pytest

from exogen import _cpu

from conftest import ROOT

HARNESS = r"""
#include <stdio.h>
#include <stdlib.h>
#include "trig.h"
/* argv: N [M]; stdin: N lines "a d"; stdout: x, sin x, cos x after M steps (default 1) x <- x + d from
 * a, each by exo_sincos_from from the last step's (sin, cos), the first from libm's. N = 0: EXO_REFRESH and
 * EXO_SERIES_MAX. */
int main(int argc, char **argv)
{
    const long n = atol(argv[1]), m = argc > 2 ? atol(argv[2]) : 1;
    const int idx[1] = {0};
    if (n == 0)
        printf("%d %.17g\n", EXO_REFRESH, EXO_SERIES_MAX);
    for (long i = 0; i < n; ++i) {
        double a, d, x[1], xs[1], sc0[2], sc[2];
        if (scanf("%lf %lf", &a, &d) != 2)
            return 1;
        x[0] = a;
        exo_sincos_rows(1, 1, idx, x, sc0);
        for (long k = 0; k < m; ++k) {
            xs[0] = x[0] + d;
            exo_sincos_from(1, 1, idx, x, xs, sc0, sc);
            x[0] = xs[0];
            sc0[0] = sc[0];
            sc0[1] = sc[1];
        }
        printf("%.17g %.17g %.17g\n", x[0], sc0[0], sc0[1]);
    }
    return 0;
}
"""


#: the portable build, and the x86-64-v3 copy of the scalar core (setup.py: FMA contraction)
FLAGS = {"portable": [], "v3-fma": ["-march=x86-64-v3", "-ffp-contract=fast"]}


@pytest.fixture(scope="module", params=sorted(FLAGS))
def harness(request, tmp_path_factory):
    if shutil.which("gcc") is None:
        pytest.skip("no gcc")
    if request.param != "portable" and not (_cpu.supports("avx2") and _cpu.supports("fma")):
        pytest.skip("this CPU does not run x86-64-v3")
    d = tmp_path_factory.mktemp("trig")
    (d / "t.c").write_text(HARNESS)
    exe = d / "t"
    subprocess.run(["gcc", "-std=c99", "-O3", "-fno-math-errno", *FLAGS[request.param],
                    "-I", str(ROOT / "src/exogen/native"), "-I", str(ROOT / "generated"),  # exo_series.h
                    str(d / "t.c"), "-o", str(exe), "-lm"], check=True)
    return exe


def ulps(got, want):
    """|got - want| in units of the last place of want (at least the spacing at 2^-1022)."""
    return np.abs(got - want) / np.maximum(np.spacing(np.abs(want)), np.spacing(2.0 ** -1022))


def constants(harness):
    """(EXO_REFRESH, EXO_SERIES_MAX) as the harness was built with them."""
    refresh, top = subprocess.run([str(harness), "0"], capture_output=True, text=True, check=True).stdout.split()
    return int(refresh), float(top)


@pytest.mark.parametrize("scale", [1e-6, 1e-3, "max", 0.1])
def test_addition_formula_is_within_two_ulp_of_libm(harness, rng, scale):
    """20,000 angles in [-20, 20] rad, increments up to `scale` (max: the series' limit, EXO_SERIES_MAX; 0.1:
    most of them past it, where libm takes over)."""
    scale = constants(harness)[1] if scale == "max" else scale
    n = 20000
    a, d = rng.uniform(-20, 20, n), rng.uniform(-scale, scale, n)
    xs, s, c = carried(harness, a, d, 1)
    # against |sin| and |cos| of order one: an ulp of 1 (not of a value near zero) bounds the absolute error
    for got, want in ((s, np.sin(xs)), (c, np.cos(xs))):
        err = np.abs(got - want) / np.spacing(1.0)
        assert err.max() <= 2.0, err.max()
    assert ulps(s, np.sin(xs))[np.abs(np.sin(xs)) > 0.1].max() <= 4.0


def carried(harness, a, d, steps):
    """(x, sin, cos) from the harness after `steps` carried steps from each a by d."""
    text = "\n".join(f"{float(x)!r} {float(y)!r}" for x, y in zip(a, d))
    out = subprocess.run([str(harness), str(len(a)), str(steps)], input=text, capture_output=True, text=True,
                         check=True).stdout
    return np.loadtxt(out.splitlines()).T


def test_carried_values_stay_within_four_ulp_between_refreshes(harness, rng):
    """The scalar loop and the lanes carry sin and cos EXO_REFRESH - 1 steps between libm's: 20,000 angles
    in [-20, 20] rad, steps of up to EXO_SERIES_MAX (2^-6 rad: 15.6 rad/s at 1 ms), all by the series, each
    step's error adding at most about half an ulp of 1; after the last carried step, within 4 ulps of 1 of
    libm's (2 after one step)."""
    refresh, top = constants(harness)
    n = 20000
    a, d = rng.uniform(-20, 20, n), rng.uniform(-top, top, n)
    for steps, bound in ((1, 2.0), (refresh - 1, 4.0)):
        xs, s, c = carried(harness, a, d, steps)
        for got, want in ((s, np.sin(xs)), (c, np.cos(xs))):
            err = np.abs(got - want) / np.spacing(1.0)
            assert err.max() <= bound, (steps, err.max())

