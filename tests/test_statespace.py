"""exogen.to_control: the closed loop's StateSpace with the load and the reference in, q, tau and estimates out
(issue 32, item 3; docs/linearize.md)."""
import sys

import numpy as np
import pytest

import exogen

control = pytest.importorskip("control")


def mass_matrix(p, q2):
    """exo2's M(q) from T of docs/design.md sections 1-2 (the energy of tests/test_simulate.py): with
    a = q1dot, b = q1dot - q2dot, T = 1/2 [a b] Mab [a b]^T, M = P^T Mab P."""
    m1, m2 = p["m"]
    l1, _ = p["l"]
    d1, d2 = p["d"]
    I1, I2 = p["I"]
    c = m2 * l1 * d2 * np.cos(q2)
    Mab = np.array([[m1 * d1**2 + I1 + m2 * l1**2, c], [c, m2 * d2**2 + I2]])
    P = np.array([[1.0, 0.0], [1.0, -1.0]])
    return P.T @ Mab @ P


def test_nominal_loop_inputs_follow_the_flatness_law():
    """Nominal: tau = M (qddot_d + kd (qdot_d - qdot) + kp (q_d - q)) + c + G (eq. 18), so D of tau in the
    reference is (M kp, M kd, M); the load adds to tau_d (eq. 9), so B of qddot in it is M^-1, from t_on."""
    sc = exogen.load_scenario("nominal")
    x = np.array([0.3, -0.4, 0.7, 0.2])
    sys_ = exogen.to_control(sc, sc.t_on + 1.0, x)
    p = sc.params()
    M = mass_matrix(p["plant"], x[2])
    kp, kd = p["kp"], p["kd"]
    tau, ref = [sys_.output_labels.index(f"tau{i}") for i in (1, 2)], slice(2, 8)
    assert sys_.input_labels == ["tau_load1", "tau_load2", "q1d", "q2d", "q1d_dot", "q2d_dot", "q1d_ddot",
                                 "q2d_ddot", "noise1", "noise2"]
    assert np.allclose(sys_.D[tau][:, ref], np.hstack([M * kp, M * kd, M]), rtol=1e-8, atol=1e-9)
    assert np.allclose(sys_.B[1::2, :2], np.linalg.inv(M), rtol=1e-7, atol=1e-9)
    assert np.allclose(sys_.B[1::2, ref], np.linalg.inv(M) @ sys_.D[tau][:, ref], rtol=1e-7, atol=1e-8)
    assert np.array_equal(sys_.C[:2], np.eye(4)[0::2]) and not np.any(sys_.D[:2])
    assert np.array_equal(sys_.A, exogen.linearize(sc, sc.t_on + 1.0, x))
    before = exogen.to_control(sc, 0.5 * sc.t_on, x)
    assert not np.any(before.B[:, :2])                   # no load before t_on


@pytest.mark.parametrize("name", ["hgo-do-fb", "do-full-state", "exo3-hgo-do-fb"])
def test_state_space_predicts_the_nonlinear_loop(name):
    """A dx + B dw and C dx + D dw against the nonlinear loop's change (exogen.model(...).closed_loop, the
    reference from the record's sine: offset and amp moved, so q_d, qdot_d, qddot_d all move), to O(delta)."""
    sc = exogen.load_scenario(name, ["actuator.tau_max=1000.0"] if name == "do-full-state" else [])
    m, p = exogen.model(sc.model_file), sc.params()
    rng = np.random.default_rng(5)
    k, t = len(m.states(sc.loop_mode)), sc.t_on + 0.7
    x = sc.initial_state() + rng.uniform(-0.2, 0.2, k)
    sys_ = exogen.to_control(sc, t, x)
    n, delta = m.n, 1e-5
    dx, dload, doff, damp = (delta * rng.uniform(-1, 1, s) for s in (k, n, n, n))
    moved = p.copy()
    moved["tau_load"] = p["tau_load"] + dload
    moved["ref_offset"] = p["ref_offset"] + doff
    moved["ref_amp"] = p["ref_amp"] + damp
    f = p["ref_freq"]
    dref = np.concatenate([doff + damp * np.sin(f * t), damp * f * np.cos(f * t), -damp * f**2 * np.sin(f * t)])
    dw = np.concatenate([dload, dref, np.zeros(n)])      # no noise: the model's loop reads the true q
    ext = bool(np.isfinite(p["tau_max"]).any())
    f0, y0 = m.closed_loop(sc.loop_mode, t, x, p, True, sc.model, ext)
    f1, y1 = m.closed_loop(sc.loop_mode, t, x + dx, moved, True, sc.model, ext)
    pred = sys_.A @ dx + sys_.B @ dw
    assert np.abs(f1 - f0 - pred).max() <= 1e-4 * np.abs(pred).max()
    names = m.states(sc.loop_mode)
    y = lambda s, out: np.array([s[names.index(o)] if o in names else out[m.outputs.index(o)]  # noqa: E731
                                 for o in sys_.output_labels])
    change, pred_y = y(x + dx, y1) - y(x, y0), sys_.C @ dx + sys_.D @ dw
    assert np.abs(change - pred_y).max() <= 1e-4 * np.abs(pred_y).max()
    assert sys_.state_labels == names and "tauhat1" in sys_.output_labels


def test_load_sensitivity_shows_the_feedbacks_offset():
    """docs/linearize.md's example and design.md section 6: with the DO estimate fed to the HGO a constant
    load leaves no offset (dc gain tau_load -> q ~ 0), the printed cascade (hgo-do) leaves one."""
    sc = exogen.load_scenario("hgo-do-fb")
    sys_ = exogen.to_control(sc, 12.0, sc.initial_state())
    assert np.all(sys_.poles().real < 0)
    assert np.abs(control.dcgain(sys_[["q1", "q2"], ["tau_load1", "tau_load2"]])).max() < 1e-9
    assert abs(control.dcgain(sys_["q1", "q1d"]) - 1.0) < 1e-6
    printed = exogen.load_scenario("hgo-do")
    offset = control.dcgain(exogen.to_control(printed, 12.0, printed.initial_state())[["q1", "q2"],
                                                                                      ["tau_load1", "tau_load2"]])
    assert np.abs(offset).min() > 0.05


def test_bad_input():
    sc = exogen.load_scenario("nominal")
    with pytest.raises(ValueError, match="rate_hz"):
        exogen.to_control(sc.replace(["controller.rate_hz=1000"]), 0.0, [0.0] * 6)
    with pytest.raises(ValueError, match="state"):
        exogen.to_control(sc, 0.0, [0.0] * 3)
    with pytest.raises(ValueError, match="not finite"):
        exogen.to_control(sc, 0.0, [1e300, 1e300, 0.0, 0.0])
    with pytest.raises(ValueError, match="eps"):
        exogen.to_control(sc, 0.0, [0.0] * 4, eps=0.5)
    with pytest.raises(TypeError, match="Scenario"):
        exogen.to_control("nominal", 0.0, [0.0] * 4)


def test_without_python_control(monkeypatch):
    monkeypatch.setitem(sys.modules, "control", None)
    with pytest.raises(ImportError, match=r"exogen\[control\]"):
        exogen.to_control(exogen.load_scenario("nominal"), 0.0, [0.0] * 4)
