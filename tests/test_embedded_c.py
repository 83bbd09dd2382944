"""The firmware controllers of every model file, NAME_controller.c (both precisions) and its headers (issue 14).

Generated into tmp_path by derive.emit_controller.controller_files, compiled with
the strict flags in both precisions, checked for globals and library calls, for
cppcheck and for the Cortex-M4F build, then driven through ctypes in closed loop
with a plant integrated here with numpy (written from the textbook equations,
independently of derive/).
"""
import ctypes
import math
import platform
import shutil
import subprocess
import tomllib
from pathlib import Path

import numpy as np
import pytest

from derive.emit_controller import c_comment, controller_files, controller_meta
from derive.model_file import load_model

ROOT = Path(__file__).resolve().parents[1]
MODELS = ["exo2", "exo3"]
STRICT = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-Wconversion", "-Wshadow", "-Wdouble-promotion",
          "-Wcast-qual", "-Wstrict-prototypes", "-O2"]
M4 = ["-mcpu=cortex-m4", "-mthumb", "-mfpu=fpv4-sp-d16", "-mfloat-abi=hard"]
GCC, ARM, CPPCHECK = shutil.which("gcc"), shutil.which("arm-none-eabi-gcc"), shutil.which("cppcheck")
needs_gcc = pytest.mark.skipif(GCC is None, reason="gcc not installed")
OK, SATURATED, BAD_MEASUREMENT, BAD_STATE = 0, 1, 2, 3
NOMINAL, DO, HGO_DO, HGO_DO_FB = 0, 1, 2, 3
TS = 1e-3


def stems(name):
    return {"double": f"{name}_controller", "float": f"{name}_controller_f32"}


@pytest.fixture(scope="module")
def gen(tmp_path_factory):
    """{model: folder} with the four generated files of each model."""
    out = {}
    for name in MODELS:
        d = tmp_path_factory.mktemp(name)
        for fname, text in controller_files(load_model(ROOT / "models" / f"{name}.toml")).items():
            (d / fname).write_text(text)
        out[name] = d
    return out


def compile_object(cc, src, obj, extra=()):
    subprocess.run([cc, *STRICT, *extra, "-c", str(src), "-o", str(obj)], check=True, capture_output=True, text=True)
    return obj


def symbols(nm, obj):
    lines = subprocess.run([nm, str(obj)], capture_output=True, text=True, check=True).stdout.splitlines()
    undefined = {ln.split()[-1] for ln in lines if ln.split()[0] == "U"}
    data = [ln for ln in lines if len(ln.split()) == 3 and ln.split()[1] in "BbDdC"]
    return undefined, data


# --- the C itself -------------------------------------------------------------------------------------------

@needs_gcc
@pytest.mark.parametrize("name", MODELS)
@pytest.mark.parametrize("precision", ["double", "float"])
def test_strict_build_has_no_globals_and_calls_only_sin_cos_sqrt(gen, name, precision):
    stem = stems(name)[precision]
    obj = compile_object(GCC, gen[name] / f"{stem}.c", gen[name] / f"{stem}.o", ["-fstack-usage"])
    undefined, data = symbols("nm", obj)
    allowed = {"sinf", "cosf", "sqrtf", "sincosf"} | (set() if precision == "float" else {"sin", "cos", "sqrt",
                                                                                          "sincos"})
    assert undefined <= allowed, undefined
    assert data == [], data
    stack = (gen[name] / f"{stem}.su").read_text()
    assert f"{stem.replace('_controller', '')}_controller_step" in stack
    if precision == "float" and platform.machine() == "x86_64":
        asm = subprocess.run(["objdump", "-d", str(obj)], capture_output=True, text=True, check=True).stdout
        doubles = [ln for ln in asm.splitlines() if any(f"\t{op}" in ln for op in (
            "cvtss2sd", "cvtsd2ss", "mulsd", "addsd", "subsd", "divsd", "comisd", "ucomisd"))]
        assert doubles == [], doubles[:5]


@pytest.mark.skipif(CPPCHECK is None, reason="cppcheck not installed")
@pytest.mark.parametrize("name", MODELS)
def test_cppcheck_clean(gen, name):
    # one preprocessor configuration per build: the one source as it is (double, -UEXO_SINGLE, else cppcheck
    # mixes both precisions' sizes), and the float wrapper, which defines EXO_SINGLE
    for precision, stem in stems(name).items():
        config = ["-UEXO_SINGLE"] if precision == "double" else []
        r = subprocess.run([CPPCHECK, "-q", "--enable=warning,performance,portability", "--error-exitcode=1",
                            "--std=c99", *config, "-I", str(gen[name]), str(gen[name] / f"{stem}.c")],
                           capture_output=True, text=True)
        assert r.returncode == 0, r.stdout + r.stderr


@pytest.mark.skipif(ARM is None, reason="gcc-arm-none-eabi not installed")
@pytest.mark.parametrize("name", MODELS)
def test_cortex_m4f_float_build_has_no_double_operation(gen, name):
    stem = stems(name)["float"]
    obj = compile_object(ARM, gen[name] / f"{stem}.c", gen[name] / f"{stem}.arm.o", M4)
    undefined, data = symbols("arm-none-eabi-nm", obj)
    assert undefined <= {"sinf", "cosf", "sqrtf"}, undefined
    assert data == []
    asm = subprocess.run(["arm-none-eabi-objdump", "-d", str(obj)], capture_output=True, text=True, check=True).stdout
    assert "__aeabi_d" not in asm and ".f64" not in asm


def test_c_comment_neutralises_comment_ends_and_unprintables():
    s = c_comment("a */ b /* c */*/ d\x00e\u00e9\tf\n g ??/ h ???/")
    assert "*/" not in s and "/*" not in s and "??" not in s
    assert all(" " <= ch <= "~" for ch in s)
    assert not c_comment("ends in a backslash \\").endswith("\\")


@needs_gcc
def test_a_description_with_a_comment_end_still_compiles(tmp_path):
    text = (ROOT / "models" / "exo2.toml").read_text().replace('name = "exo2"', 'name = "evil"')
    text = text.replace('description = "hip and knee', 'description = "*/ int oops; /* \\u0007 hip and knee')
    (tmp_path / "evil.toml").write_text(text)
    files = controller_files(load_model(tmp_path / "evil.toml"))
    for fname, body in files.items():
        (tmp_path / fname).write_text(body)
        assert "*/ int oops" not in body
    for stem in ("evil_controller", "evil_controller_f32"):
        obj = compile_object(GCC, tmp_path / f"{stem}.c", tmp_path / f"{stem}.o")
        assert symbols("nm", obj)[1] == []


@pytest.mark.parametrize("name", MODELS)
def test_meta_and_table_shims(name):
    spec = load_model(ROOT / "models" / f"{name}.toml")
    n = spec.n
    meta = controller_meta(spec)
    assert meta["n_obs"] == 4 * n
    assert [v for v, _ in meta["param_values"]] == ["m", "l", "d", "d_perp", "I", "g", "kp", "kd", "alpha",
                                                    "theta", "tau_max", "Ts"]
    assert sum(k for _, k in meta["param_values"]) == 10 * n + 2
    assert meta["status"] == {"OK": 0, "SATURATED": 1, "BAD_MEASUREMENT": 2, "BAD_STATE": 3}
    table = (ROOT / "generated" / f"{name}_table.c").read_text()
    for ns in (name, f"{name}_f32"):
        assert f"sizeof({ns}_controller_params), sizeof({ns}_controller)" in table
    for verb in ("params", "init", "reset", "step", "log", "set_observer"):
        for suffix in ("d", "f"):
            assert f"static int {name}_ctrl_{verb}_{suffix}(" in table


# --- ctypes driver ------------------------------------------------------------------------------------------

SIZES = """
#include <stddef.h>
#include "{stem}.h"
size_t {ns}_sizeof(int which);
size_t {ns}_sizeof(int which)
{{
    return which == 0 ? sizeof({ns}_controller_params) : sizeof({ns}_controller);
}}
"""


@pytest.fixture(scope="module")
def libs(gen):
    """{(model, precision): ctypes library} of the double and the float build, one shared library per model."""
    if GCC is None:
        pytest.skip("gcc not installed")
    out = {}
    for name in MODELS:
        d = gen[name]
        srcs = []
        for precision, stem in stems(name).items():
            ns = stem.replace("_controller", "")
            (d / f"sizes_{ns}.c").write_text(SIZES.format(stem=stem, ns=ns))
            srcs += [str(d / f"{stem}.c"), str(d / f"sizes_{ns}.c")]
        so = d / f"lib{name}_controller.so"
        subprocess.run([GCC, *STRICT, "-shared", "-fPIC", "-I", str(d), *srcs, "-lm", "-o", str(so)], check=True)
        lib = ctypes.CDLL(str(so))
        for precision in ("double", "float"):
            out[name, precision] = lib
    return out


#: the members of NAME_controller_model before g, in order (the generated header)
LINK = ("m", "l", "d", "d_perp", "I")

class Controller:
    """One controller (model, precision) through ctypes, with the struct layouts of the header."""

    def __init__(self, lib, name, precision, par):
        self.n = n = par["n"]
        self.real = ctypes.c_double if precision == "double" else ctypes.c_float
        self.dtype = np.float64 if precision == "double" else np.float32
        self.ns = name if precision == "double" else f"{name}_f32"
        R = self.real
        Model = type("Model", (ctypes.Structure,), {"_fields_": [(f, R * n) for f in LINK] + [("g", R)]})
        Params = type("Params", (ctypes.Structure,), {"_fields_": [("model", Model)] + [
            (f, R * n) for f in ("kp", "kd", "alpha", "theta", "tau_max")] + [
            ("Ts", R), ("config", ctypes.c_int), ("method", ctypes.c_int), ("observer", ctypes.c_int)] + [
            (f, ctypes.c_int) for f in ("law", "feedback", "feedforward", "do_ff")] + [
            ("K", R * (2 * n * n)), ("x_eq", R * (2 * n)), ("u_eq", R * n)]})
        State = type("State", (ctypes.Structure,), {"_fields_": [("s", R * (4 * n)), ("tau", R * n), (
            "tauhat", R * n), ("tauhat_d", R * n), ("k", ctypes.c_long)]})
        sizeof = getattr(lib, f"{self.ns}_sizeof")
        sizeof.restype = ctypes.c_size_t
        assert (sizeof(0), sizeof(1)) == (ctypes.sizeof(Params), ctypes.sizeof(State))
        self.p, self.c = Params(), State()
        for f in LINK:
            getattr(self.p.model, f)[:] = par[f]
        self.p.model.g = par["g"]
        for f in ("kp", "kd", "alpha", "theta", "tau_max"):
            getattr(self.p, f)[:] = par[f]
        self.p.Ts, self.p.config, self.p.method, self.p.observer = par["Ts"], par["config"], par["method"], par[
            "observer"]
        for f in ("law", "feedback", "feedforward", "do_ff"):
            setattr(self.p, f, par.get(f, 0))
        for f, size in (("K", 2 * n * n), ("x_eq", 2 * n), ("u_eq", n)):
            getattr(self.p, f)[:] = np.ravel(par.get(f, np.zeros(size))).tolist()
        self._step = getattr(lib, f"{self.ns}_controller_step")
        self._step.restype = ctypes.c_int
        self._init = getattr(lib, f"{self.ns}_controller_init")
        self._reset = getattr(lib, f"{self.ns}_controller_reset")

    def arr(self, x):
        return (self.real * self.n)(*[float(v) for v in x]) if x is not None else None

    def init(self, q0):
        self._init(ctypes.byref(self.c), ctypes.byref(self.p), self.arr(q0))

    def reset(self, q):
        self._reset(ctypes.byref(self.c), ctypes.byref(self.p), self.arr(q))

    def step(self, q, w, ref):
        tau = (self.real * self.n)()
        st = self._step(ctypes.byref(self.c), ctypes.byref(self.p), self.arr(q), self.arr(w),
                        *(self.arr(r) for r in ref), tau)
        return st, np.array(tau[:], dtype=float)

    @property
    def s(self):
        return np.array(self.c.s[:], dtype=float)


def model_params(name, config=HGO_DO_FB, tau_max=math.inf, method=0, observer=0, folder=ROOT / "models"):
    spec = load_model(folder / f"{name}.toml")
    n = spec.n
    return {"n": n, "m": spec.m, "l": spec.l, "d": spec.d, "d_perp": spec.d_perp, "I": spec.I, "g": spec.g,
            "kp": [13.333333333333334] * n, "kd": [5.0] * n, "alpha": [8.0] * n, "theta": [30.0] * n,
            "tau_max": [tau_max] * n, "Ts": TS, "config": config, "method": method, "observer": observer}


# --- the plant, independent of derive/ -----------------------------------------------------------------------

def plant_exo2(par):
    """The textbook 2-link leg (hip +1, knee -1: the shank's absolute angle q1 - q2): M, c, G."""
    m1, m2 = par["m"]
    l1 = par["l"][0]
    d1, d2 = par["d"]
    I1, I2 = par["I"]
    g = par["g"]
    b = m2 * l1 * d2

    def terms(q, w):
        c2 = math.cos(q[1])
        s2 = math.sin(q[1])
        M11 = m1 * d1 ** 2 + I1 + m2 * (l1 ** 2 + d2 ** 2 + 2 * l1 * d2 * c2) + I2
        M12 = -(m2 * (d2 ** 2 + l1 * d2 * c2) + I2)
        M22 = m2 * d2 ** 2 + I2
        c = np.array([-b * s2 * w[1] * (2 * w[0] - w[1]), b * s2 * w[0] ** 2])
        G = np.array([(m1 * d1 + m2 * l1) * g * math.sin(q[0]) + m2 * g * d2 * math.sin(q[0] - q[1]),
                      -m2 * g * d2 * math.sin(q[0] - q[1])])
        return np.array([[M11, M12], [M12, M22]]), c, G
    return terms


def plant_chain(name, par, folder=ROOT / "models"):
    """Any planar chain of a model file: M = sum m J^T J + I a a^T from the links' absolute angles
    phi_i = sum_j<=i (sign_j q_j + rest_j), G = dV/dq, c from Christoffel symbols of M by central differences."""
    doc = tomllib.loads((folder / f"{name}.toml").read_text())
    signs = np.array([j["sign"] for j in doc["joints"]], dtype=float)
    rest = np.radians([j.get("rest_deg", 0.0) for j in doc["joints"]])
    n = len(signs)
    m, l, d, I = (np.array(par[k], dtype=float) for k in "mldI")
    g = par["g"]
    A = np.tril(np.ones((n, n))) * signs      # dphi_i/dq_k = sign_k for k <= i
    R = np.tril(np.tile(np.array(l, dtype=float), (n, 1)), -1) + np.diag(d)   # the lever of link j in centre i

    def jacobians(q):
        phi = np.cumsum(signs * q + rest)
        return (R * np.cos(phi)) @ A, (R * np.sin(phi)) @ A     # d(x_i, y_i)/dq of the centres of mass

    def mass(q):
        Jx, Jy = jacobians(q)
        return Jx.T @ (m[:, None] * Jx) + Jy.T @ (m[:, None] * Jy) + A.T @ (I[:, None] * A)

    def terms(q, w):
        G = jacobians(q)[1].T @ (m * g)
        h = 1e-6
        dM = np.array([(mass(q + h * e) - mass(q - h * e)) / (2 * h) for e in np.eye(n)])   # dM[k] = dM/dq_k
        c = np.einsum("kij,j,k->i", dM, w, w) - 0.5 * np.einsum("ijk,j,k->i", dM, w, w)
        return mass(q), c, G
    return terms


def test_chain_plant_is_the_textbook_leg_for_exo2():
    rng = np.random.default_rng(14)
    par = model_params("exo2")
    a, b = plant_exo2(par), plant_chain("exo2", par)
    for _ in range(5):
        q, w = rng.uniform(-1, 1, 2), rng.uniform(-2, 2, 2)
        for x, y in zip(a(q, w), b(q, w)):
            assert np.allclose(x, y, rtol=1e-7, atol=1e-8)


def plant_step(terms, q, w, tau, h, sub=1):
    """RK4 of M qddot + c + G = tau over h with tau held (sub steps)."""
    def f(x):
        M, c, G = terms(x[0], x[1])
        return np.array([x[1], np.linalg.solve(M, tau - c - G)])
    x = np.array([q, w])
    dt = h / sub
    for _ in range(sub):
        k1 = f(x)
        k2 = f(x + dt / 2 * k1)
        k3 = f(x + dt / 2 * k2)
        k4 = f(x + dt * k3)
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return x[0], x[1]


def gait(n, t, ramp=0.5):
    """Synthetic, smooth, periodic gait-like cycle (a few Fourier harmonics per joint, 1.1 s period; not
    recorded data), blended in from standing still over `ramp` s by a quintic smoothstep b(t):
    q_d = g(0) + b (g - g(0)). Returns q_d, qdot_d, qddot_d at the times t, exact derivatives."""
    coef = [(0.10, [(0.30, 0.0), (0.06, 1.2), (0.02, 2.1)]),      # hip
            (0.45, [(0.35, -1.4), (0.12, 0.7), (0.04, 2.8)]),     # knee
            (0.05, [(0.15, 0.9), (0.05, -0.5), (0.02, 1.7)])]     # ankle
    coef += [(0.0, [(0.1, 0.3 * i), (0.02, 0.1)]) for i in range(max(0, n - 3))]
    w0 = 2 * np.pi / 1.1
    t = np.asarray(t, dtype=float)
    g, gd, gdd, g0 = (np.zeros((len(t), n)) for _ in range(4))
    for i in range(n):
        off, harm = coef[i]
        g[:, i] = g0[:, i] = off
        for k, (a, ph) in enumerate(harm, start=1):
            g[:, i] += a * np.sin(k * w0 * t + ph)
            g0[:, i] += a * np.sin(ph)
            gd[:, i] += a * k * w0 * np.cos(k * w0 * t + ph)
            gdd[:, i] -= a * (k * w0) ** 2 * np.sin(k * w0 * t + ph)
    x = np.clip(t / ramp, 0, 1)[:, None]
    inside = (t < ramp)[:, None]
    b = x ** 3 * (10 - 15 * x + 6 * x ** 2)
    bd = np.where(inside, 30 * x ** 2 * (1 - x) ** 2 / ramp, 0)
    bdd = np.where(inside, 60 * x * (1 - x) * (1 - 2 * x) / ramp ** 2, 0)
    return g0 + b * (g - g0), bd * (g - g0) + b * gd, bdd * (g - g0) + 2 * bd * gd + b * gdd


def plant_for(name, par):
    return plant_exo2(par) if name == "exo2" else plant_chain(name, par)


def closed_loop(ctl, terms, duration, q0=None, hook=None, ts=TS):
    """The board loop against the plant: measure, step, hold the torque for Ts. Returns t, q, q_d, tau, status."""
    n, steps = ctl.n, int(round(duration / ts))
    t = np.arange(steps) * ts
    ref = gait(n, t)
    q = ref[0][0].copy() if q0 is None else np.array(q0, dtype=float)
    w = np.zeros(n)
    ctl.init(q)
    qs, taus, status = np.zeros((steps, n)), np.zeros((steps, n)), np.zeros(steps, dtype=int)
    for k in range(steps):
        qm, wm = q.copy(), w.copy()
        if hook:
            qm, wm = hook(k, ctl, qm, wm)
        status[k], tau = ctl.step(qm, wm, (ref[0][k], ref[1][k], ref[2][k]))
        qs[k], taus[k] = q, tau
        q, w = plant_step(terms, q, w, tau, ts)
    return t, qs, ref[0], taus, status


def rmse_after(t, q, qd, t0=2.0):
    return np.sqrt(np.mean((q[t >= t0] - qd[t >= t0]) ** 2, axis=0))


# Measured at Ts = 1 ms (exact model, no disturbance, plant and reference starting at rest), RMSE after 2 s per
# joint: NOMINAL 0.4e-3 to 1.4e-3 rad, DO 1.4e-3 to 2.4e-3, HGO_DO 0.6e-3 to 1.1e-3, HGO_DO_FB 0.9e-3 to 1.2e-3,
# exo2 and exo3 alike. What is left is the zero-order hold's: the torque of sample k is held over [t_k, t_k + Ts]
# while the reference and the state move on, first order in Ts (test_tracking_error_is_the_hold_s below halves
# it at 2 kHz). 3e-3 rad is 1.25x the largest, against a knee swing of 0.9 rad.
TRACK_BOUND = 3e-3


@pytest.mark.parametrize("name", MODELS)
@pytest.mark.parametrize("config", [NOMINAL, DO, HGO_DO, HGO_DO_FB])
def test_tracks_a_gait_table_in_closed_loop(libs, name, config):
    par = model_params(name, config)
    ctl = Controller(libs[name, "double"], name, "double", par)
    t, q, qd, tau, status = closed_loop(ctl, plant_for(name, par), 3.0)
    assert np.all(status == OK)
    err = rmse_after(t, q, qd)
    print(f"{name} config {config}: RMSE after 2 s {err}")
    assert np.all(err < TRACK_BOUND), err
    assert np.ptp(q, axis=0).max() > 0.5          # the leg did move through the cycle


@pytest.mark.parametrize("config", [DO, HGO_DO_FB])
def test_tracking_error_is_the_hold_s_first_order_in_ts(libs, config):
    err = []
    for ts in (TS, TS / 2):
        par = model_params("exo2", config)
        par["Ts"] = ts
        ctl = Controller(libs["exo2", "double"], "exo2", "double", par)
        t, q, qd, _, status = closed_loop(ctl, plant_exo2(par), 3.0, ts=ts)
        assert np.all(status == OK)
        err.append(rmse_after(t, q, qd))
    ratio = err[1] / err[0]
    assert np.all((0.4 < ratio) & (ratio < 0.6)), ratio


@pytest.mark.parametrize("name", MODELS)
def test_float_agrees_with_double_over_a_run(libs, name):
    par = model_params(name)
    terms = plant_for(name, par)
    _, qd_, _, _, _ = closed_loop(Controller(libs[name, "double"], name, "double", par), terms, 2.0)
    _, qf_, _, _, st = closed_loop(Controller(libs[name, "float"], name, "float", par), terms, 2.0)
    assert np.all(st == OK)
    diff = np.abs(qf_ - qd_).max()
    print(f"{name}: float vs double max |dq| {diff:.2e} rad")
    assert 0 < diff < 1e-4


@pytest.mark.parametrize("name", MODELS)
@pytest.mark.parametrize("precision", ["double", "float"])
def test_saturation_clips_and_the_observers_see_the_clipped_torque(libs, name, precision):
    lim = 2.0
    par = model_params(name, HGO_DO_FB, tau_max=lim)
    a = Controller(libs[name, precision], name, precision, par)
    t, q, qd, tau, status = closed_loop(a, plant_for(name, par), 0.5, q0=gait(par["n"], [0.0])[0][0] + 0.3)
    assert np.any(status == SATURATED) and set(status) <= {OK, SATURATED}
    assert np.abs(tau).max() <= lim
    assert np.all((np.abs(tau).max(axis=1) == lim) == (status == SATURATED))
    # replay the same measurements through an unlimited controller whose held torque is overwritten with the
    # clipped one before every step: the observer state must be the limited controller's, step by step
    b = Controller(libs[name, precision], name, precision, model_params(name, HGO_DO_FB))
    free = Controller(libs[name, precision], name, precision, model_params(name, HGO_DO_FB))
    ref = gait(par["n"], t)
    a.init(q[0])
    b.init(q[0])
    free.init(q[0])
    diverged = False
    for k in range(len(t)):
        r = (ref[0][k], ref[1][k], ref[2][k])
        a.step(q[k], None, r)
        b.step(q[k], None, r)
        free.step(q[k], None, r)
        assert np.array_equal(a.s, b.s), k
        diverged |= not np.allclose(free.s, a.s, rtol=1e-6, atol=1e-9)
        b.c.tau[:] = a.c.tau[:]
    assert diverged      # the unclipped torque would have driven the observers elsewhere


@pytest.mark.parametrize("name", MODELS)
@pytest.mark.parametrize("precision", ["double", "float"])
def test_nan_measurement_holds_the_torque_and_reset_recovers(libs, name, precision):
    par = model_params(name, HGO_DO_FB)
    ctl = Controller(libs[name, precision], name, precision, par)
    bad = {}

    def hook(k, c, qm, wm):
        if 1000 <= k < 1010:            # ten samples of a dead encoder
            qm[0] = math.nan
            bad.setdefault("s", c.s)
            bad.setdefault("k", c.c.k)
            bad.setdefault("tau", np.array(c.c.tau[:], dtype=float))
        if k == 1010:                   # the encoder is back: restart the observers from it
            assert np.array_equal(c.s, bad["s"]) and c.c.k == bad["k"]
            c.reset(qm)
        return qm, wm
    t, q, qd, tau, status = closed_loop(ctl, plant_for(name, par), 4.0, hook=hook)
    assert np.all(status[1000:1010] == BAD_MEASUREMENT)
    assert np.all(tau[1000:1010] == bad["tau"])
    assert np.all(status[:1000] == OK) and np.all(status[1010:] == OK)
    # the HGO restarts with what = 0 while the leg moves: a transient, then tracking as before
    print(f"{name} {precision}: max error after the reset {np.abs(q - qd)[1010:].max():.3g} rad, "
          f"RMSE over the last 0.5 s {rmse_after(t, q, qd, 3.5)}")
    assert np.abs(q - qd)[1010:1500].max() > np.abs(q - qd)[:1000].max()
    assert np.all(rmse_after(t, q, qd, 3.5) < TRACK_BOUND)


@pytest.mark.parametrize("name", MODELS)
@pytest.mark.parametrize("config", [NOMINAL, DO])
def test_nan_velocity_is_bad_only_where_it_is_read(libs, name, config):
    par = model_params(name, config)
    ctl = Controller(libs[name, "double"], name, "double", par)
    n = par["n"]
    ref = [np.zeros(n)] * 3
    ctl.init(np.zeros(n))
    assert ctl.step(np.zeros(n), np.zeros(n), ref)[0] == OK
    w = np.zeros(n)
    w[-1] = math.inf
    assert ctl.step(np.zeros(n), w, ref)[0] == BAD_MEASUREMENT
    hgo = Controller(libs[name, "double"], name, "double", model_params(name, HGO_DO))
    hgo.init(np.zeros(n))
    assert hgo.step(np.zeros(n), None, ref)[0] == OK      # NULL qdot: not read
    assert hgo.step(np.zeros(n), w, ref)[0] == OK


def sf_params(name, config, feedback, feedforward, do_ff, tau_max=math.inf):
    """model_params with the state-feedback law: K of 60 N m/rad and 12 N m s/rad per joint, a coupling of
    4 N m/rad to the next joint's angle; x_eq, u_eq a posture and a torque (read with FEEDFORWARD_NONE)."""
    par = model_params(name, config, tau_max=tau_max)
    n = par["n"]
    K = np.zeros((n, 2 * n))
    for i in range(n):
        K[i, 2 * i], K[i, 2 * i + 1], K[i, (2 * i + 2) % (2 * n)] = 60.0, 12.0, 4.0
    x_eq = np.zeros(2 * n)
    x_eq[0::2] = 0.2
    return {**par, "law": 1, "feedback": feedback, "feedforward": feedforward, "do_ff": do_ff, "K": K,
            "x_eq": x_eq, "u_eq": np.linspace(3.0, 1.0, n)}


@pytest.mark.parametrize("name", MODELS)
@pytest.mark.parametrize("precision", ["double", "float"])
@pytest.mark.parametrize("config, feedback, feedforward, do_ff", [
    (HGO_DO_FB, 1, 1, 1), (HGO_DO, 1, 0, 0), (DO, 0, 1, 1), (NOMINAL, 0, 0, 0), (HGO_DO_FB, 0, 1, 0)])
def test_state_feedback_is_u_eq_minus_k_x_in_closed_loop(libs, name, precision, config, feedback, feedforward,
                                                         do_ff):
    """Every sample of a closed loop against the numpy plant: tau = clip(u_eq - K (x - x_eq) - do_ff M tauhat),
    x the measured (q, qdot) or the HGO's estimate after the step, x_eq = (q_d, qdot_d) and u_eq = M(q_d)
    qddot_d + c(q_d, qdot_d) + G(q_d) of the numpy plant with FEEDFORWARD_REFERENCE (docs/state-feedback.md)."""
    par = sf_params(name, config, feedback, feedforward, do_ff, tau_max=25.0)
    ctl, terms, n = Controller(libs[name, precision], name, precision, par), plant_for(name, par), par["n"]
    K, seen, tol = np.asarray(par["K"]), [], (1e-9 if precision == "double" else 2e-4)

    def hook(k, c, qm, wm):
        seen.append((qm.copy(), wm.copy()))
        return qm, wm
    t, q, qd, tau, status = closed_loop(ctl, terms, 3.0, hook=hook)
    # replay: the same measurements, the oracle after each step
    ctl2, ref = Controller(libs[name, precision], name, precision, par), gait(n, t)
    ctl2.init(seen[0][0])
    for k, (qm, wm) in enumerate(seen):
        st, got = ctl2.step(qm, wm, (ref[0][k], ref[1][k], ref[2][k]))
        x = np.empty(2 * n)
        x[0::2], x[1::2] = (qm, wm) if feedback == 0 else (ctl2.s[0:2 * n:2], ctl2.s[1:2 * n:2])
        x_eq, u_eq = np.asarray(par["x_eq"]), np.asarray(par["u_eq"])
        if feedforward:
            x_eq = np.empty(2 * n)
            x_eq[0::2], x_eq[1::2] = ref[0][k], ref[1][k]
            M, c, G = terms(ref[0][k], ref[1][k])
            u_eq = M @ ref[2][k] + c + G
        want = u_eq - K @ (x - x_eq) - (np.array(ctl2.c.tauhat_d[:], dtype=float) if do_ff else 0.0)
        assert np.allclose(got, np.clip(want, -25.0, 25.0), rtol=tol, atol=tol * 25.0), (k, got, want)
        assert st == (SATURATED if np.abs(want).max() > 25.0 else OK), k
        assert np.array_equal(got, tau[k])
    if feedforward:      # the computed torque at the reference plus K: the loop tracks the gait
        assert np.all(rmse_after(t, q, qd, 2.0) < 0.05), rmse_after(t, q, qd, 2.0)


@pytest.mark.parametrize("name", MODELS)
def test_state_feedback_fed_the_state_needs_qdot(libs, name):
    """NULL qdot is a BAD_MEASUREMENT for the state feedback fed the state, even in an HGO configuration, and
    not read when it is fed the HGO's estimate."""
    n = model_params(name)["n"]
    ref = [np.zeros(n)] * 3
    for feedback, want in ((0, BAD_MEASUREMENT), (1, OK)):
        ctl = Controller(libs[name, "double"], name, "double", sf_params(name, HGO_DO_FB, feedback, 0, 0))
        ctl.init(np.zeros(n))
        assert ctl.step(np.zeros(n), None, ref)[0] == want


@pytest.mark.parametrize("name", MODELS)
@pytest.mark.parametrize("precision", ["double", "float"])
def test_non_finite_update_is_rolled_back(libs, name, precision):
    par = model_params(name, HGO_DO_FB)
    ctl = Controller(libs[name, precision], name, precision, par)
    n = par["n"]
    ref = [np.full(n, 0.1), np.zeros(n), np.zeros(n)]
    ctl.init(np.full(n, 0.1))
    for _ in range(5):
        assert ctl.step(np.full(n, 0.1), None, ref)[0] == OK
    before, k, held = ctl.s, ctl.c.k, np.array(ctl.c.tau[:], dtype=float)
    huge = np.full(n, 1e300 if precision == "double" else 1e38)     # finite, but the HGO's innovation overflows
    st, tau = ctl.step(huge, None, ref)
    assert st == BAD_STATE
    assert np.array_equal(tau, held) and np.array_equal(ctl.s, before) and ctl.c.k == k
    assert ctl.step(np.full(n, 0.1), None, ref)[0] == OK


ONE_LINK = """name = "one"
description = "a user's model: one link"
[[links]]
name = "arm"
mass = 1.2
length = 0.3
com = 0.15
inertia = 0.01
[[joints]]
name = "shoulder"
sign = 1
[interaction]
link = "arm"
point = "end"
k = [[0.1, 0.1]]
"""


@needs_gcc
@pytest.mark.parametrize("method", [0, 1])
@pytest.mark.parametrize("observer", [0, 1])
def test_a_user_s_one_link_model_builds_strict_and_tracks(tmp_path, method, observer):
    """Any model file: a chain of one link; HGO or filtered HGO, RK4 or forward Euler, the DO fed back."""
    (tmp_path / "one.toml").write_text(ONE_LINK)
    for fname, text in controller_files(load_model(tmp_path / "one.toml")).items():
        (tmp_path / fname).write_text(text)
    so = tmp_path / "libone.so"
    (tmp_path / "sizes.c").write_text(SIZES.format(stem="one_controller", ns="one"))
    subprocess.run([GCC, *STRICT, "-shared", "-fPIC", "-I", str(tmp_path), str(tmp_path / "one_controller.c"),
                    str(tmp_path / "sizes.c"), "-lm", "-o", str(so)], check=True)
    par = model_params("one", HGO_DO_FB, method=method, observer=observer, folder=tmp_path)
    ctl = Controller(ctypes.CDLL(str(so)), "one", "double", par)
    t, q, qd, _, status = closed_loop(ctl, plant_chain("one", par, tmp_path), 3.0)
    assert np.all(status == OK)
    # measured RMSE after 2 s: RK4 4.2e-4 (filtered) to 4.9e-4 rad; forward Euler of the observers 2.9e-3 to
    # 3.0e-3, both first order in Ts (halved at 2 kHz). Bounds: TRACK_BOUND, and twice it for Euler.
    bound = TRACK_BOUND * (2 if method == 1 else 1)
    assert np.all(rmse_after(t, q, qd) < bound), rmse_after(t, q, qd)


QEMU = shutil.which("qemu-system-arm")
M4_DIR = ROOT / "examples" / "embedded" / "m4"


def c_float(x):
    x = float(np.float32(x))
    return (x.hex() + "f") if math.isfinite(x) else ("INFINITY" if x > 0 else "-INFINITY")


def c_floats(xs):
    return "{" + ", ".join(c_float(v) for v in xs) + "}"


def replay_header(name, par, q, ref):
    """replay.h for examples/embedded/m4/replay.c: the parameters, the recorded angles q[k] and the reference
    ref = (q_d, qdot_d, qddot_d), [k][i] each, as float literals (hexadecimal: exact)."""
    ns = f"{name}_f32"
    p = (f"{{{{{', '.join(c_floats(par[k]) for k in LINK)}, "
         f"{c_float(par['g'])}}}, {c_floats(par['kp'])}, {c_floats(par['kd'])}, {c_floats(par['alpha'])}, "
         f"{c_floats(par['theta'])}, {c_floats(par['tau_max'])}, {c_float(par['Ts'])}, {par['config']}, "
         f"{par['method']}, {par['observer']}, {par.get('law', 0)}, {par.get('feedback', 0)}, "
         f"{par.get('feedforward', 0)}, {par.get('do_ff', 0)}, "
         + ", ".join(c_floats(np.ravel(par.get(k, np.zeros(size)))) for k, size in (
             ("K", 2 * par["n"] ** 2), ("x_eq", 2 * par["n"]), ("u_eq", par["n"]))) + "}")
    rows_q = ",\n    ".join(c_floats(r) for r in q)
    rows_r = ",\n    ".join("{" + ", ".join(c_floats(ref[j][k]) for j in range(3)) + "}" for k in range(len(q)))
    return (f"#include <math.h>\n#include \"{name}_controller_f32.h\"\n"
            f"#define REPLAY_N {par['n']}\n#define REPLAY_K {len(q)}\n#define CTRL(x) {ns}_##x\n"
            f"static const {ns}_controller_params replay_params = {p};\n"
            f"static const float replay_q[REPLAY_K][REPLAY_N] = {{\n    {rows_q}}};\n"
            f"static const float replay_ref[REPLAY_K][3][REPLAY_N] = {{\n    {rows_r}}};\n")


@pytest.mark.skipif(ARM is None or QEMU is None, reason="gcc-arm-none-eabi or qemu-system-arm not installed")
@pytest.mark.parametrize("name", MODELS)
@pytest.mark.parametrize("law", ["flatness", "state-feedback"])
def test_qemu_cortex_m4f_replay_matches_the_host_float_build(gen, libs, name, law, tmp_path):
    """A measurement sequence recorded in closed loop on the host, replayed through the float controller on an
    emulated Cortex-M4F: its torques are the host float build's to float precision (libm's sinf, cosf differ);
    the flatness law and the state feedback on the HGO's estimate with both feed-forwards."""
    par = model_params(name, HGO_DO_FB) if law == "flatness" else sf_params(name, HGO_DO_FB, 1, 1, 1)
    host = Controller(libs[name, "float"], name, "float", par)
    t, q, _, _, _ = closed_loop(host, plant_for(name, par), 1.0)
    q = q.astype(np.float32)
    ref = [r.astype(np.float32) for r in gait(par["n"], t)]
    host.init(q[0])
    want = np.array([host.step(q[k], None, (ref[0][k], ref[1][k], ref[2][k]))[1] for k in range(len(t))])
    header = replay_header(name, par, q, ref)
    (tmp_path / "replay.h").write_text(header)
    elf = tmp_path / "replay.elf"
    subprocess.run([ARM, *STRICT, *M4, "-I", str(tmp_path), "-I", str(M4_DIR), "-I", str(gen[name]),
                    str(M4_DIR / "startup.c"), str(M4_DIR / "replay.c"), str(gen[name] / f"{name}_controller_f32.c"),
                    "-T", str(M4_DIR / "link.ld"), "-nostartfiles", "--specs=nosys.specs", "-lm", "-o", str(elf)],
                   check=True, capture_output=True, text=True)
    run = subprocess.run([QEMU, "-M", "mps2-an386", "-cpu", "cortex-m4", "-nographic", "-monitor", "none",
                          "-serial", "none", "-semihosting-config", "enable=on,target=native", "-kernel", str(elf)],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr[-2000:]
    lines = [ln.split() for ln in (run.stdout + run.stderr).splitlines() if len(ln.split()) == 2 + par["n"]]
    assert [int(ln[0], 16) for ln in lines] == list(range(len(t)))
    assert all(int(ln[1], 16) == OK for ln in lines)
    got = np.array([[np.uint32(int(h, 16)).view(np.float32) for h in ln[2:]] for ln in lines], dtype=float)
    # the yardstick of float precision here: the host's float build against its double build on the same input
    dbl = Controller(libs[name, "double"], name, "double", par)
    dbl.init(q[0])
    exact = np.array([dbl.step(q[k], None, (ref[0][k], ref[1][k], ref[2][k]))[1] for k in range(len(t))])
    rel = lambda a, b: np.max(np.abs(a - b) / np.maximum(1.0, np.abs(b)))   # noqa: E731
    worst, host_err, m4_err = rel(got, want), rel(want, exact), rel(got, exact)
    print(f"{name}: {len(t)} samples on the M4F, {100 * np.mean(got == want):.1f} % of torques bit-identical to "
          f"the host float build's, worst relative difference {worst:.2e}; against the double build: host float "
          f"{host_err:.2e}, M4F {m4_err:.2e}")
    # once one sinf differs by an ulp the observers carry it on: not bit-identical, but as close to the double
    # build as the host's float build is (measured 9e-6 to 1.3e-5 apart, each 2e-5 to 3e-5 from double)
    assert worst < 1e-4 and m4_err < 2 * host_err


# --- the kernel table's shims (derive/emit_table.py) ------------------------------------------------------------


def shim_run(name, values, config, qs, refs, single, observer=None):
    """Drive the shims of model `name`'s compiled kernel table (exogen._native.Controller): (status of the
    params shim, [(status, tau) per step], the log), as a runtime loop of either precision does."""
    import exogen
    from exogen.models.registry import native
    m = exogen.model(name)
    n_log = sum(size for _, size in m.meta["controller"]["log"])
    try:
        c = native().Controller(m.kernels, int(single), m.n, n_log, np.asarray(values, dtype=float), config, 0, 0,
                                np.asarray(qs[0], dtype=float))
    except ValueError:
        return -1, None, None
    if observer is not None:
        c.set_observer(np.asarray(observer, dtype=float))
    res = []
    for q, r in zip(qs, refs):
        r = np.asarray(r, dtype=float)
        tau, st = c.step(np.asarray(q, dtype=float), None, r[:m.n].copy(), r[m.n:2 * m.n].copy(), r[2 * m.n:].copy())
        res.append((st, tau.tolist()))
    return 0, res, c.log().tolist()


def test_table_shims_drive_both_precisions_like_the_c(libs):
    """The shims of exo3's compiled kernel table (what exogen._native runs) against the controller's C driven
    directly through ctypes: the same statuses, torques and logs bit for bit, in both precisions."""
    name = "exo3"
    spec = load_model(ROOT / "models" / f"{name}.toml")
    n = spec.n
    par = model_params(name, HGO_DO_FB, tau_max=5.0)
    meta = controller_meta(spec)
    values = [v for key, size in meta["param_values"] for v in (par[key] if size > 1 else [par[key]])]
    t = np.arange(300) * TS
    ref = gait(n, t)
    qs = (ref[0] + 0.02 * np.sin(7 * t)[:, None]).tolist()
    refs = np.concatenate(ref, axis=1).tolist()
    for precision in ("double", "float"):
        rc, res, log = shim_run(name, values, HGO_DO_FB, qs, refs, precision == "float")
        assert rc == 0
        c = Controller(libs[name, precision], name, precision, par)
        c.init(qs[0])
        for k, (st, tau) in enumerate(res):
            st_c, tau_c = c.step(qs[k], None, (ref[0][k], ref[1][k], ref[2][k]))
            assert st == st_c and np.array_equal(tau, tau_c), (precision, k)
        assert np.array_equal(log, np.concatenate([c.s, c.c.tauhat[:], c.c.tauhat_d[:], c.c.tau[:]]))
        s0 = np.linspace(0.1, 1.2, 4 * n).tolist()
        rc, _, log = shim_run(name, values, HGO_DO_FB, qs[:1], refs[:1], precision == "float", s0)
        c.init(qs[0])
        c.c.s[:] = s0
        c.step(qs[0], None, (ref[0][0], ref[1][0], ref[2][0]))
        assert np.array_equal(log[:4 * n], c.s)     # the first step of a set state does not advance it
    bad_ts = values[:-1] + [0.0]
    assert shim_run(name, bad_ts, HGO_DO_FB, qs, refs, False)[0] == -1
    assert shim_run(name, values, 4, qs, refs, True)[0] == -1
