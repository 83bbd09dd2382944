"""The hand-written C of the board controller's templates (derive/templates/controller.{c,h}, controller_f32.c)
and of the SIMD lanes (src/exogen/native/lanes.h), compiled on their own with the strict flags of `make embedded`.

The templates are filled here with stand-ins written by hand (a two-joint chain's struct members, linear observer
kernels, a proportional flatness law), not by derive/, so that a warning or a fault in the hand-written sample
step shows without any generated code. The step's arithmetic is checked against the textbook forms: forward
Euler and RK4 of the linear ODE x' = -a (x - c) (RK4 multiplies x - c by 1 - ah + (ah)^2/2 - (ah)^3/6 +
(ah)^4/24), the actuator limit, the status codes, the held torque (docs/embedded.md) and the state-feedback law
(tau = u_eq - K (x - x_eq) - M tauhat, docs/state-feedback.md).
"""
import shutil
import subprocess
from pathlib import Path
from string import Template

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
TEMPLATES = ROOT / "derive" / "templates"
NATIVE = ROOT / "src" / "exogen" / "native"
STRICT = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-Wconversion", "-Wshadow", "-Wdouble-promotion",
          "-Wcast-qual", "-Wstrict-prototypes", "-O2"]
GCC = shutil.which("gcc")
pytest.importorskip("numpy")
pytestmark = pytest.mark.skipif(GCC is None, reason="gcc not installed")
A, TS = 50.0, 1e-2          # the stand-in observers' rate [1/s] and the sample period [s]

HEADER_FILL = {
    "BANNER": "/* test stand-in */\n", "N": 2, "N_OBS": 8, "JOINTS": "q1 a, q2 b", "SOURCE": "none",
    "MODEL": "    {ns}_real m[2];\n    {ns}_real g;\n", "MODEL_VALUES": "{{1, 2}, 9.81}",
    "PARAMS": ("    {ns}_controller_model model;\n    {ns}_real alpha[2];\n    {ns}_real tau_max[2];\n"
               "    {ns}_real Ts;\n"),
}

# Stand-in kernels, in the generated kernels' names and signatures: every observer state relaxes to the
# measurement at rate A (the DO configuration's to wm), tauhat = z, the law's torque is 100 q_d.
KERNELS = """
static void ctrl_relax(const ctrl_real *s, const ctrl_real *c, const ctrl_params *p, ctrl_real *out)
{
    int i;
    for (i = 0; i < CTRL_N_OBS; ++i) {
        out[i] = -p->model.g * (s[i] - c[i % CTRL_N]);
    }
}
static void ctrl_obs_hgo(const ctrl_real *s, const ctrl_real *qm, const ctrl_real *wm, const ctrl_real *u,
                         const ctrl_params *p, ctrl_real *out)
{
    (void)wm;
    (void)u;
    ctrl_relax(s, qm, p, out);
}
static void ctrl_obs_fhgo(const ctrl_real *s, const ctrl_real *qm, const ctrl_real *wm, const ctrl_real *u,
                          const ctrl_params *p, ctrl_real *out)
{
    ctrl_obs_hgo(s, qm, wm, u, p, out);
}
static void ctrl_obs_do(const ctrl_real *s, const ctrl_real *qm, const ctrl_real *wm, const ctrl_real *u,
                        const ctrl_params *p, ctrl_real *out)
{
    (void)qm;
    (void)u;
    ctrl_relax(s, wm, p, out);
}
static void ctrl_estimates(const ctrl_real *x, const ctrl_real *z, const ctrl_params *p, ctrl_real *out)
{
    int i;
    (void)x;
    (void)p;
    for (i = 0; i < CTRL_N; ++i) {
        out[i] = z[i];
        out[CTRL_N + i] = 2 * z[i];
    }
}
static void ctrl_flatness(const ctrl_real *x, const ctrl_real *tauhat, const ctrl_real *qd, const ctrl_real *qd_dot,
                          const ctrl_real *qd_ddot, const ctrl_params *p, ctrl_real *out)
{
    int i;
    (void)x;
    (void)tauhat;
    (void)qd_dot;
    (void)qd_ddot;
    (void)p;
    for (i = 0; i < CTRL_N; ++i) {
        out[i] = CTRL_R(100.0) * qd[i];
    }
}
"""
COPIES = """
static void ctrl_copy_obs(ctrl_real *dst, const ctrl_real *src)
{
    int i;
    for (i = 0; i < CTRL_N_OBS; ++i) {
        dst[i] = src[i];
    }
}
static void ctrl_copy_joints(ctrl_real *dst, const ctrl_real *src)
{
    int i;
    for (i = 0; i < CTRL_N; ++i) {
        dst[i] = src[i];
    }
}
"""
RESET = """    {
        int i;
        for (i = 0; i < CTRL_N_OBS; ++i) {
            c->s[i] = i < 2 * CTRL_N && i % 2 == 0 ? q[i / 2] : 0;
        }
        for (i = 0; i < CTRL_N; ++i) {
            c->tau[i] = c->tauhat[i] = c->tauhat_d[i] = 0;
        }
    }
"""

# The driver: one step from the reset state per (method, observer), then the limit, a NaN measurement and an
# infinite torque; every result printed, one line each.
MAIN = r"""
#include <math.h>
#include <stdio.h>
#include "tpl_controller${SUFFIX}.h"
#define NS(x) tpl${NSX}_##x
typedef NS(real) real;
static void show(const char *what, int st, const NS(controller) *c, const real *tau)
{
    int i;
    printf("%s %d", what, st);
    for (i = 0; i < 8; ++i) printf(" %.17g", (double)c->s[i]);
    printf(" %.17g %.17g %.17g %.17g %ld\n", (double)tau[0], (double)tau[1], (double)c->tauhat[0],
           (double)c->tauhat_d[1], c->k);
}
int main(void)
{
    NS(controller_params) p = {{{1, 2}, (real)${A}}, {0, 0}, {1000, 1000}, (real)${TS}, ${HGO_DO}, 0, 0,
                               0, 0, 0, 0, {0}, {0}, {0}};
    NS(controller) c;
    const real q0[2] = {(real)0.5, (real)-0.25}, q[2] = {(real)1.5, (real)0.75}, w[2] = {(real)2, (real)-1};
    const real qd[2] = {(real)0.125, (real)-0.0625}, big[2] = {(real)40, (real)-40}, zero[2] = {0, 0};
    real tau[2], bad[2];
    int method, observer, st, i;
    for (method = 0; method < 2; ++method) {
        for (observer = 0; observer < 2; ++observer) {
            char name[8];
            p.method = method;
            p.observer = observer;
            NS(controller_init)(&c, &p, q0);
            st = (int)NS(controller_step)(&c, &p, q0, NULL, qd, zero, zero, tau);   /* k = 0: no advance */
            st = (int)NS(controller_step)(&c, &p, q, NULL, qd, zero, zero, tau);
            sprintf(name, "m%do%d", method, observer);
            show(name, st, &c, tau);
        }
    }
    p.method = 0;
    p.config = ${DO};
    NS(controller_reset)(&c, &p, q0);
    st = (int)NS(controller_step)(&c, &p, q0, w, qd, zero, zero, tau);
    st = (int)NS(controller_step)(&c, &p, q, w, qd, zero, zero, tau);
    show("do", st, &c, tau);
    p.config = ${HGO_DO};
    st = (int)NS(controller_step)(&c, &p, q, NULL, big, zero, zero, tau);
    show("limit", st, &c, tau);
    bad[0] = (real)NAN;
    bad[1] = 0;
    st = (int)NS(controller_step)(&c, &p, bad, NULL, qd, zero, zero, tau);
    show("nan", st, &c, tau);
    p.tau_max[0] = (real)INFINITY;
    bad[0] = (real)INFINITY;
    st = (int)NS(controller_step)(&c, &p, q, NULL, bad, zero, zero, tau);
    show("inf", st, &c, tau);
    /* the state feedback on the HGO's estimate minus M tauhat, then on the measured state with the reference's
     * feed-forward (the stand-in flatness law at x = (q_d, qdot_d): 100 q_d), then without qdot */
    p.tau_max[0] = 1000;
    p.law = 1;
    p.feedback = 1;
    p.do_ff = 1;
    for (i = 0; i < 8; ++i) p.K[i] = (real)(i + 1);
    for (i = 0; i < 4; ++i) p.x_eq[i] = (real)(0.125 * i);
    p.u_eq[0] = 3;
    p.u_eq[1] = -2;
    NS(controller_reset)(&c, &p, q0);
    st = (int)NS(controller_step)(&c, &p, q0, NULL, qd, zero, zero, tau);
    st = (int)NS(controller_step)(&c, &p, q, NULL, qd, zero, zero, tau);
    show("sf", st, &c, tau);
    p.feedback = 0;
    p.feedforward = 1;
    st = (int)NS(controller_step)(&c, &p, q, w, qd, w, zero, tau);
    show("sfref", st, &c, tau);
    st = (int)NS(controller_step)(&c, &p, q, NULL, qd, w, zero, tau);
    show("sfnull", st, &c, tau);
    return 0;
}
"""


def fill(folder):
    """The three templates filled with the stand-ins: tpl_controller{,_f32}.h, tpl_controller.c, its float build."""
    for ns, real in (("tpl", "double"), ("tpl_f32", "float")):
        NS = ns.upper()
        text = Template((TEMPLATES / "controller.h").read_text()).substitute(
            {k: str(v).replace("{ns}", ns) for k, v in HEADER_FILL.items()}, ns=ns, NS=NS, REAL=real,
            CONFIGS=", ".join(f"{NS}_CTRL_{c} = {i}" for i, c in enumerate(["NOMINAL", "DO", "HGO_DO", "HGO_DO_FB"])),
            STATUS=f"{NS}_OK = 0, {NS}_SATURATED = 1, {NS}_BAD_MEASUREMENT = 2, {NS}_BAD_STATE = 3")
        (folder / f"{ns.replace('_f32', '')}_controller{'_f32' if real == 'float' else ''}.h").write_text(text)
    source = Template((TEMPLATES / "controller.c").read_text()).substitute(
        BANNER="/* test stand-in */\n", ns="tpl", NS="TPL", KERNELS=KERNELS, COPIES=COPIES, RESET=RESET)
    (folder / "tpl_controller.c").write_text(source)
    (folder / "tpl_controller_f32.c").write_text(Template((TEMPLATES / "controller_f32.c").read_text()).substitute(
        BANNER="/* test stand-in */\n", ns="tpl"))


def run(folder, single, how):
    """Build the stand-in controller in one precision (how: "macro", -DEXO_SINGLE on the one source, or
    "wrapper", controller_f32.c) with the strict flags and run the driver: {line name: (status, values)}."""
    suffix = "_f32" if single else ""
    main = Template(MAIN).substitute(SUFFIX=suffix, NSX=suffix, A=A, TS=TS, HGO_DO=2, DO=1)
    (folder / f"main{suffix}.c").write_text(main)
    src = folder / ("tpl_controller_f32.c" if single and how == "wrapper" else "tpl_controller.c")
    flags = ["-DEXO_SINGLE"] if single and how == "macro" else []
    exe = folder / f"tpl{suffix}_{how}"
    # the driver calls printf with (double) casts, so it too builds with the strict flags
    subprocess.run([GCC, *STRICT, *flags, "-I", str(folder), str(folder / f"main{suffix}.c"), str(src), "-lm",
                    "-o", str(exe)], check=True, capture_output=True, text=True)
    out = subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout
    rows = [line.split() for line in out.splitlines()]
    return {r[0]: (int(r[1]), np.array([float(v) for v in r[2:]])) for r in rows}


def _expected_state(euler, s0, c):
    """One sample of x' = -A (x - c) from s0: forward Euler or RK4 (their textbook increments)."""
    ah = A * TS
    factor = 1 - ah if euler else 1 - ah + ah ** 2 / 2 - ah ** 3 / 6 + ah ** 4 / 24
    return c + (s0 - c) * factor


@pytest.mark.parametrize("single,how", [(False, "macro"), (True, "macro"), (True, "wrapper")])
def test_the_templates_build_strict_and_step_as_written(tmp_path, single, how):
    fill(tmp_path)
    got = run(tmp_path, single, how)
    tol = 1e-6 if single else 1e-14
    s0 = np.array([0.5, 0, -0.25, 0, 0, 0, 0, 0])
    c = np.array([1.5, 0.75] * 4)
    for method in (0, 1):
        for observer in (0, 1):
            st, v = got[f"m{method}o{observer}"]
            assert st == 0
            # s is (qhat1, what1, qhat2, what2, z1, z2, eta1, eta2); the stand-in relaxes s[i] to q[i % 2]
            assert np.allclose(v[:8], _expected_state(method == 1, s0, c), rtol=0, atol=tol)
            assert np.allclose(v[8:10], [12.5, -6.25], rtol=0, atol=tol)          # tau = 100 q_d
            assert np.allclose(v[10:12], [v[4], 2 * v[5]], rtol=0, atol=tol)      # tauhat = z, tauhat_d = 2 z
            assert v[12] == 2
    st, v = got["do"]                        # the DO configuration: s starts at z = -alpha w = 0, relaxes to w
    assert st == 0 and np.allclose(v[:8], _expected_state(False, s0, np.array([2.0, -1.0] * 4)), rtol=0, atol=tol)
    st, v = got["limit"]
    assert st == 1 and np.allclose(v[8:10], [1000, -1000], rtol=0, atol=0)     # clipped to tau_max, SATURATED
    st_nan, v_nan = got["nan"]
    assert st_nan == 2 and np.array_equal(v_nan, v)                           # nothing advanced, torque held
    st, v_inf = got["inf"]
    assert st == 3 and np.array_equal(v_inf, v)                               # rolled back, torque held
    K, x_eq, u_eq = np.arange(1.0, 9.0).reshape(2, 4), 0.125 * np.arange(4.0), np.array([3.0, -2.0])
    st, v = got["sf"]                        # tau = u_eq - K (xhat - x_eq) - M tauhat, M tauhat = 2 z here
    assert st == 0 and np.allclose(v[8:10], u_eq - K @ (v[:4] - x_eq) - 2 * v[4:6], rtol=1e-6 if single else 1e-14)
    st, v = got["sfref"]                     # x = (q, w) measured, x_eq = (q_d, qdot_d), u_eq = 100 q_d
    x, xd = np.array([1.5, 2.0, 0.75, -1.0]), np.array([0.125, 2.0, -0.0625, -1.0])
    assert st == 0 and np.allclose(v[8:10], 100 * xd[0::2] - K @ (x - xd) - 2 * v[4:6], rtol=1e-6 if single else 1e-14)
    st_null, v_null = got["sfnull"]          # the law fed the state reads qdot: NULL is a bad measurement
    assert st_null == 2 and np.array_equal(v_null, v)


LANES_MAIN = r"""
#include <stdio.h>
#include "lanes.h"
int main(void)
{
    enum { LN = 4, ROWS = 3 };
    double x[ROWS * LN], k1[ROWS * LN], k2[ROWS * LN], k3[ROWS * LN], k4[ROWS * LN], xn[ROWS * LN], fin[LN];
    int i, bad;
    for (i = 0; i < ROWS * LN; ++i) {
        x[i] = 0.5 * i;
        k1[i] = 1.0 + i;
        k2[i] = -0.25 * i;
        k3[i] = 3.0 - i;
        k4[i] = 0.125 * i * i;
    }
    bad = exo_lanes_rk4_update(ROWS, LN, x, 0.1, k1, k2, k3, k4, xn, fin);
    printf("%d", bad);
    for (i = 0; i < ROWS * LN; ++i) printf(" %.17g", xn[i]);
    x[5] = NAN;
    bad = exo_lanes_rk4_update(ROWS, LN, x, 0.1, k1, k2, k3, k4, xn, fin);
    printf(" %d %d %d\n", bad, fin[1] != fin[1], fin[0] == 0.0);
    return 0;
}
"""


@pytest.mark.parametrize("flags", [[], ["-DEXO_OMP_SIMD=1", "-fopenmp-simd", "-DEXO_LANES=4"], ["-DEXO_LIBMVEC=1"]])
def test_lanes_header_builds_strict_alone(tmp_path, flags):
    """src/exogen/native/lanes.h, as lanes.pxi includes it, in a program of its own: the RK4 update of every
    lane against the formula, and a NaN entry flagged in its lane only."""
    (tmp_path / "main.c").write_text(LANES_MAIN)
    exe = tmp_path / "lanes"
    subprocess.run([GCC, *STRICT, *flags, "-I", str(NATIVE), "-I", str(ROOT / "generated"),
                    str(tmp_path / "main.c"), "-lm", "-o", str(exe)], check=True, capture_output=True, text=True)
    out = subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout.split()
    i = np.arange(12.0)
    want = 0.5 * i + 0.1 / 6 * ((1 + i) + 2 * (-0.25 * i) + 2 * (3 - i) + 0.125 * i * i)
    assert out[0] == "0"
    assert np.allclose([float(v) for v in out[1:13]], want, rtol=1e-15, atol=0)
    assert out[13:] == ["1", "1", "1"]


def test_make_embedded_builds_the_board_example_for_a_model_by_path(tmp_path):
    """`make embedded` on a user's four-link model file (tests/data/chain4.toml, derived here into tmp_path): the one
    board example builds strict in both precisions and both laws, holds the torque through the encoder dropout,
    resets, and the float build's torques are the double build's to single-precision accuracy."""
    if shutil.which("make") is None:
        pytest.skip("make not installed")
    from derive.emit_controller import controller_files
    from derive.model_file import load_model
    for name, text in controller_files(load_model(ROOT / "tests" / "data" / "chain4.toml")).items():
        (tmp_path / name).write_text(text)
    out = subprocess.run(["make", "-s", "-C", str(ROOT), "embedded", "EMBEDDED_MODELS=chain4",
                          f"EMBEDDED_SRC={tmp_path}", f"EMBEDDED_OUT={tmp_path}", f"CC={GCC}"],
                         check=True, capture_output=True, text=True).stdout
    runs, which = {}, None
    for line in out.splitlines():
        if line.endswith("-board:"):
            which = Path(line[:-1]).name
            runs[which] = {}
        elif line.startswith("sample") and "tau = [" in line:
            k, st = int(line.split()[1].rstrip(":")), int(line.split("status ")[1].split(",")[0])
            runs[which][k] = (st, [float(v) for v in line.split("[")[1].split("]")[0].split(",")])
    assert sorted(runs) == ["chain4-board", "chain4-sf-board", "chain4_f32-board", "chain4_f32-sf-board"]
    for run in runs.values():
        assert [k for k, (st, _) in run.items() if st == 2] == [600, 601, 602]     # BAD_MEASUREMENT: held
        assert run[600][1] == run[601][1] == run[602][1]
        assert all(len(tau) == 4 and all(np.isfinite(tau)) for _, tau in run.values())
    assert "encoders back after 3 bad samples: reset" in out
    for law in ("", "-sf"):    # the flatness law and the state feedback (-DEXO_BOARD_STATE_FEEDBACK)
        d, f = (np.array([tau for _, tau in runs[f"chain4{p}{law}-board"].values()]) for p in ("", "_f32"))
        assert np.abs(d - f).max() <= 1e-3 * np.abs(d).max()
    assert runs["chain4-board"] != runs["chain4-sf-board"]
