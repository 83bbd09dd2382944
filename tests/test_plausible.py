"""Plausibility and arithmetic holes (issue 33, items 4 and 5): absurd finite input is refused in one line
naming the key, validation never raises an ArithmeticError, and text inputs are regular files under a cap.

The command-line forms of these cases are in tests/test_hostile.py (RUN_CASES); here the Python API.
"""
import math
import os
import subprocess
import sys
import warnings

import numpy as np
import pytest

import exogen
from exogen import bounds, safety
from exogen.sim import stability
from exogen.errors import ScenarioError, ShortWindowWarning

SHORT = ["simulation.duration=1.0", "simulation.h=0.001", "disturbance.t_on=0.5"]


def one_line_error(call, *words, kind=(ScenarioError, ValueError)):
    with pytest.raises(kind) as info:
        call()
    msg = str(info.value)
    assert "\n" not in msg and all(w in msg for w in words), msg
    return msg


# --- item 5: validation arithmetic ---------------------------------------------------------------------------

@pytest.mark.parametrize("overrides, key", [
    (["controller.Tp=1e200"], "controller.Tp"),                 # Tp**2 overflows: was OverflowError
    (["controller.Tp=1e-170"], "controller.Tp"),                # Tp**2 underflows to 0: was ZeroDivisionError
    (["simulation.h=5e-324", "simulation.duration=5e-324"], "disturbance.t_on"),  # t_on / h = inf: was OverflowError
    (["simulation.h=5e-324", "simulation.duration=1e-320"], "disturbance.t_on"),
    (["controller.rate_hz=1e-320"], "controller.rate_hz"),      # 1 / (rate h)
    (["controller.rate_hz=1e300", "simulation.h=1e10", "simulation.duration=1e10"], "controller.rate_hz"),
])
def test_validation_arithmetic_never_raises_and_names_the_key(overrides, key):
    one_line_error(lambda: exogen.load_scenario("hgo-do-fb", overrides), key, kind=ScenarioError)


def test_gains_at_a_plain_tp_are_chen_s():
    """kp = 10/(3 Tp^2), kd = 5/(2 Tp) (docs/design.md section 5), unchanged by the guarded arithmetic."""
    p = exogen.load_scenario("nominal", ["controller.Tp=0.3"]).params()
    assert np.all(p["kp"] == 10.0 / (3.0 * 0.09)) and np.all(p["kd"] == 5.0 / 0.6)


# --- item 5: text inputs ---------------------------------------------------------------------------------------

def _fifo(path):
    os.mkfifo(path)
    return path


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs here")
@pytest.mark.parametrize("what", ["scenario", "table"])
def test_a_fifo_is_refused_at_once_not_read(tmp_path, what):
    """In a subprocess with a timeout: a hang (open() waiting for a writer) fails instead of blocking."""
    if what == "scenario":
        _fifo(tmp_path / "s.toml")
        code = "exogen.load_scenario('s.toml')"
    else:
        _fifo(tmp_path / "t.csv")
        code = ("from exogen.scenario import from_document; d = dict(exogen.load_scenario('nominal').data); "
                "d['reference'] = {'kind': 'table', 'file': 't.csv'}; from_document(d, folder='.')")
    script = f"import exogen\ntry:\n    {code}\nexcept exogen.ScenarioError as e:\n    print(e)\n"
    res = subprocess.run([sys.executable, "-c", script], cwd=tmp_path, capture_output=True, text=True, timeout=60)
    assert res.returncode == 0, res.stderr
    assert "not a regular file" in res.stdout and len(res.stdout.strip().splitlines()) == 1, res.stdout


def test_dev_zero_is_refused_at_once():
    one_line_error(lambda: exogen.load_scenario("/dev/zero"), "/dev/zero", "not a regular file", kind=ScenarioError)


def test_text_inputs_have_a_size_cap(tmp_path, monkeypatch):
    (tmp_path / "big.toml").write_text("# " + "x" * 200 + "\n")
    monkeypatch.setattr(safety, "MAX_TEXT_BYTES", 100)
    one_line_error(lambda: exogen.load_scenario(tmp_path / "big.toml"), "big.toml", "larger than 100 B",
                   kind=ScenarioError)
    monkeypatch.setattr(safety, "MAX_TEXT_BYTES", 10**6)
    assert safety.read_text(tmp_path / "big.toml", "scenario file").startswith("# xxx")


# --- item 4: tables against h ------------------------------------------------------------------------------------

def _table_scenario(tmp_path, t, q, h=0.001):
    pytest.importorskip("scipy")
    from exogen.scenario.file import from_document
    lines = ["t,q1,q2"] + [",".join(repr(float(v)) for v in row) for row in zip(t, q[:, 0], q[:, 1])]
    (tmp_path / "t.csv").write_text("\n".join(lines) + "\n")
    d = dict(exogen.load_scenario("nominal", [f"simulation.h={h}", "simulation.duration=1.0",
                                              "disturbance.t_on=0.5"]).data)
    d["reference"] = {"kind": "table", "file": "t.csv"}
    return lambda: from_document(d, folder=str(tmp_path))


def test_a_table_rows_closer_than_h_with_jitter_is_refused(tmp_path):
    """Rows 1e-5 s apart (h = 1e-3 s) with 1e-3 rad of jitter: the quintic spline's acceleration is ~1e7 rad/s^2,
    h^2 max|qddot_d| ~ 10 rad per step; the issue's tries ran it to an RMSE of 1e11 rad."""
    t = np.concatenate([np.linspace(0, 1.0, 21), [0.30001, 0.30002, 0.30003]])
    t.sort()
    q = np.stack([0.3 * np.sin(t), 0.2 * np.cos(t)], axis=1)
    q[np.searchsorted(t, 0.30002)] += 1e-3
    msg = one_line_error(_table_scenario(tmp_path, t, q), "reference.file", "closer than the step h = 0.001 s",
                         "allowed at most 0.1 rad", kind=ScenarioError)
    assert "h^2 max|qddot_d|" in msg or "h max|qdot_d|" in msg


def test_a_smooth_table_finer_than_h_loads_and_tracks_its_numbers(tmp_path):
    """2 kHz rows of a slow sine at h = 1e-3 s: finer than the step but smooth, so it passes; the spline's
    q_d then equals the sine to 1e-9 (the same rule reads derivatives, not spacing alone)."""
    t = np.linspace(0.0, 1.0, 2001)
    q = np.stack([0.3 * np.sin(2 * t), 0.2 * np.cos(3 * t)], axis=1)
    sc = _table_scenario(tmp_path, t, q)()
    from exogen.scenario import desired
    out = desired.evaluate(desired.from_scenario(sc), np.array([0.25, 0.5]), sc.params(), sc.model_file)
    assert np.allclose(out[:, :2], [[0.3 * np.sin(0.5), 0.2 * np.cos(0.75)], [0.3 * np.sin(1.0), 0.2 * np.cos(1.5)]],
                       atol=1e-9)


def test_a_table_too_fast_for_h_is_refused(tmp_path):
    """A 200 rad/s sine, 1 rad amplitude, at h = 0.01 s: h max|qdot_d| = 2 rad per step."""
    t = np.linspace(0.0, 1.0, 4001)
    q = np.stack([np.sin(200 * t), np.zeros_like(t)], axis=1)
    one_line_error(_table_scenario(tmp_path, t, q, h=0.01), "reference.file", "in one step h = 0.01 s",
                   kind=ScenarioError)


# --- item 4: t_on in batches -----------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def sc():
    return exogen.load_scenario("hgo-do", SHORT)


@pytest.mark.parametrize("t_on", [1.5, 1e300, -0.1, math.nan, -math.inf])
def test_batch_t_on_outside_the_run_is_refused(sc, t_on):
    p = np.repeat(sc.params()[None], 2)
    p["t_on"][1] = t_on
    one_line_error(lambda: exogen.simulate_batch(sc, p), "params[1]", "t_on", kind=ScenarioError)


def test_batch_t_on_inf_is_never(sc):
    """t_on = +inf: the load and the interaction never start; the run equals simulate() of a scenario whose
    t_on is the end (the last step, k = n_steps - 1, is before it), and the window t >= t_on is empty: NaN."""
    p = np.repeat(sc.params()[None], 2)
    p["t_on"] = [0.25, np.inf]
    with pytest.warns(ShortWindowWarning):
        r = exogen.simulate_batch(sc, p)
    late = exogen.simulate(sc.replace(["disturbance.t_on=1.0"]))
    early = exogen.simulate(sc.replace(["disturbance.t_on=0.25"]))
    assert np.allclose(r.final_state[1][:4], late.x[-1], rtol=0, atol=1e-12)
    assert np.allclose(r.final_state[0][:4], early.x[-1], rtol=0, atol=1e-12)
    assert not np.allclose(r.final_state[0][:4], r.final_state[1][:4])
    assert np.all(np.isnan(r.rmse_on[1])) and np.all(np.isfinite(r.rmse_on[0]))


# --- item 4: every call that takes a record validates it, and physical bounds ----------------------------------

def _bad_records(m):
    out = {}
    p = m.params()
    p["alpha"] = np.nan
    out["alpha"] = p
    p = m.params()
    p["plant"]["m"][0] = 1e-300                       # the near-zero mass: qddot was inf
    out["plant.m"] = p
    p = m.params()
    p["ctrl"]["I"][1] = 1e308
    out["ctrl.I"] = p
    p = m.params()
    p["plant"]["d_perp"][0] = -2e3                     # a centre of mass 2 km across the link
    out["plant.d_perp"] = p
    return out


@pytest.mark.parametrize("name", ["exo2", "exo3"])
def test_every_call_with_a_record_validates_it(name):
    m = exogen.model(name)
    n, z = m.n, np.zeros(m.n)
    calls = {"M": lambda p: m.M(z, params=p), "c": lambda p: m.c(z, z, params=p), "G": lambda p: m.G(z, params=p),
             "J": lambda p: m.J(z, params=p), "foot": lambda p: m.foot(z, params=p),
             "qddot": lambda p: m.qddot(z, z, z, params=p), "linearize": lambda p: m.linearize(z, z, z, params=p),
             "closed_loop": lambda p: m.closed_loop("nominal", 0.0, np.zeros(2 * n), p)}
    for field, rec in _bad_records(m).items():
        for call in calls.values():
            one_line_error(lambda: call(rec), field, kind=ScenarioError)
    sc = exogen.load_scenario("exo3-hgo-do-fb" if n == 3 else "hgo-do", SHORT)
    for field, rec in _bad_records(m).items():
        one_line_error(lambda: stability.linearize(sc, 0.0, sc.initial_state(), rec), field, kind=ScenarioError)


@pytest.mark.parametrize("key, value", [("m", 1e-300), ("m", 1e308), ("l", 1e-9), ("I", 0.0), ("g", 1e9)])
def test_link_numbers_outside_the_physical_bounds_are_refused_where_they_enter(key, value):
    m = exogen.model("exo2")
    one_line_error(lambda: m.params(**{key: value}), key, bounds.allowed(key), kind=ValueError)
    one_line_error(lambda: exogen.load_scenario("nominal", [f"parameters.{key}={value!r}"]), f"parameters.{key}",
                   kind=ScenarioError)
    if key != "g":
        one_line_error(lambda: exogen.load_scenario("nominal", [f"plant.{key}={value!r}"]), f"plant.{key}",
                       kind=ScenarioError)


def test_at_the_physical_bounds_the_dynamics_stay_finite():
    """The corners of the bounds: M positive definite and qddot finite for a unit torque (the point of the
    bounds), M symmetric; at the lower corner M^-1 from numpy agrees with the kernel's qddot."""
    m = exogen.model("exo2")
    q, w, tau = np.array([0.3, -0.4]), np.array([0.5, -0.2]), np.array([1.0, -1.0])
    for corner in (0, 1):
        links = {k: bounds.LINK_BOUNDS[k][corner] for k in ("m", "l", "I", "g")}
        links["d"] = links["l"] / 2
        M = m.M(q, **links)
        assert np.all(np.linalg.eigvalsh(M) > 0) and np.allclose(M, M.T)
        a = m.qddot(q, w, tau, **links)
        assert np.all(np.isfinite(a))
        ref = np.linalg.solve(M, tau - m.c(q, w, **links) - m.G(q, **links))
        assert np.allclose(a, ref, rtol=1e-6, atol=0)
