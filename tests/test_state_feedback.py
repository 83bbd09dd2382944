"""State feedback in the loop (controller.mode = "state-feedback", docs/state-feedback.md), against oracles:
a numpy RK4 of the plant (the Model's M, c, G) with the same law, the linearisation A - B K of the Model's
own (A, B), a numpy HGO + DO written from docs/design.md eq. (12), (27); and its bad input."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import exogen
from exogen.sim import feedback
from exogen.results.metrics import read_metrics

control = pytest.importorskip("control")
ROOT = Path(__file__).resolve().parents[1]

#: a plant with nothing but M, c, G (no interaction, no load, no friction): the oracle's
BARE = {"interaction": {"k": [[0.0, 0.0], [0.0, 0.0]], "r": [[0.0, 0.0], [0.0, 0.0]]},
        "disturbance": {"tau_load": [0.0, 0.0]}, "simulation": {"duration": 2.0}}
K0 = [[40.0, 8.0, 5.0, 1.0], [4.0, 1.0, 30.0, 6.0]]


def scenario(extra=None, base="nominal"):
    sc = exogen.load_scenario(base, BARE)
    return sc.replace({"controller": {"mode": "state-feedback", "K": K0, **(extra or {})}})


def rk4_oracle(sc, law):
    """x_k of RK4 at h with tau = law(k, x_k) held over each step, xdot = (qdot, M^-1 (tau - c - G))."""
    m, p = exogen.model(sc.model_file), sc.params()
    n, h = m.n, sc.h

    def f(x, tau):
        q, w = x[0::2], x[1::2]
        a = np.linalg.solve(m.M(q, params=p), tau - m.c(q, w, params=p) - m.G(q, params=p))
        dx = np.empty(2 * n)
        dx[0::2], dx[1::2] = w, a
        return dx
    x = np.array(sc.data["initial"]["x"], dtype=float)
    out = [x]
    for k in range(sc.n_steps):
        tau = law(k, x)
        k1 = f(x, tau)
        k2 = f(x + h / 2 * k1, tau)
        k3 = f(x + h / 2 * k2, tau)
        k4 = f(x + h * k3, tau)
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        out.append(x)
    return np.array(out)


def test_true_state_loop_is_the_rk4_of_the_law():
    x_eq, u_eq = [0.3, 0.0, 0.5, 0.0], [2.0, 1.0]
    sc = scenario({"x_eq": x_eq, "u_eq": u_eq})
    r = exogen.simulate(sc)
    K = np.array(K0)
    ref = rk4_oracle(sc, lambda k, x: np.array(u_eq) - K @ (x - np.array(x_eq)))
    assert np.max(np.abs(r.x - ref)) < 1e-10
    assert np.allclose(r.tau[:-1], np.array(u_eq) - (K @ (ref[:-1] - np.array(x_eq)).T).T, atol=1e-10)


def test_reference_feedforward_is_computed_torque_at_the_reference():
    sc = scenario({"feedforward": "reference"})
    m, p, n = exogen.model(sc.model_file), sc.params(), 2
    amp, freq, off = (np.array(sc.data["reference"][k]) for k in ("amp", "freq", "offset"))
    K = np.array(K0)

    def law(k, x):
        t = k * sc.h
        qd, wd, ad = amp * np.sin(freq * t) + off, amp * freq * np.cos(freq * t), -amp * freq**2 * np.sin(freq * t)
        xd = np.empty(2 * n)
        xd[0::2], xd[1::2] = qd, wd
        u = m.M(qd, params=p) @ ad + m.c(qd, wd, params=p) + m.G(qd, params=p)
        return u - K @ (x - xd)
    assert np.max(np.abs(exogen.simulate(sc).x - rk4_oracle(sc, law))) < 1e-10


def test_the_sampled_loop_linearises_to_a_minus_bk():
    """Central differences of one compiled sample of the loop against RK4's Phi - Gamma K from the Model's
    (A, B), and its continuous limit (F - I) / h against A - B K."""
    x_eq = np.array([0.3, 0.0, 0.5, 0.0])
    m = exogen.model("exo2")
    sc0 = scenario({"x_eq": x_eq.tolist()})
    u_eq = m.G(x_eq[0::2], params=sc0.params())
    P = m.to_control(x_eq[0::2], x_eq[1::2], u_eq, params=sc0.params())
    K, _, _ = control.lqr(P.A, P.B, np.diag([1e4, 1e2, 1e4, 1e2]), np.eye(2) / 25)
    sc = sc0.replace({"controller": {"K": np.asarray(K).tolist(), "u_eq": u_eq.tolist()}})

    def one_sample(x):
        st = exogen.Stepper(sc)
        st._core.set_state(np.concatenate([x, np.zeros(2)]))
        st.step(1)
        return st.state[:4]
    eps = 1e-6
    F = np.array([(one_sample(x_eq + eps * e) - one_sample(x_eq - eps * e)) / (2 * eps) for e in np.eye(4)]).T
    assert np.allclose(F, feedback.sampled_loop(P.A, P.B, np.asarray(K), sc.h, 1), atol=1e-7)
    assert np.allclose((F - np.eye(4)) / sc.h, P.A - P.B @ K, rtol=0.05, atol=0.05 * np.abs(P.A - P.B @ K).max())


def test_hgo_fed_law_with_do_feedforward_against_numpy_observers():
    sc = scenario({"feedback": "hgo", "do_feedforward": True}, base="hgo-do-fb").replace(
        {"initial": {"xhat": [0.1, 0.0, 0.1, 0.0]}, "simulation": {"duration": 0.5}})
    """The HGO-fed law with the DO feed-forward, every step, in numpy from docs/design.md: the HGO (27) fed
    tauhat (section 6) and the DO (12) in z, integrated by RK4 over Ts = h with q and tau held, then tau =
    -K xhat - M(qhat) tauhat (eq. 17); the plant by RK4 as rk4_oracle."""
    m, p, n, h = exogen.model(sc.model_file), sc.params(), 2, sc.h
    th, al = np.array(sc.data["controller"]["theta"]), np.array(sc.data["controller"]["alpha"])
    K = np.array(K0)

    def obs(s, q, u):
        qh, wh, z = s[0:4:2], s[1:4:2], s[4:6]
        a = m.qddot(qh, wh, u, params=p)
        tauhat = z + al * wh
        ds = np.zeros(8)
        ds[0:4:2] = wh + 2 * th * (q - qh)
        ds[1:4:2] = a + tauhat + th**2 * (q - qh)
        ds[4:6] = -al * (a + tauhat)
        return ds
    state = {"s": np.array([0.1, 0.0, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0]), "u": np.zeros(n)}

    def law(k, x):
        s, u, q = state["s"], state["u"], x[0::2]
        if k > 0:
            k1 = obs(s, q, u)
            k2 = obs(s + h / 2 * k1, q, u)
            k3 = obs(s + h / 2 * k2, q, u)
            k4 = obs(s + h * k3, q, u)
            s = s + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        tauhat = s[4:6] + al * s[1:4:2]
        u = -K @ s[:4] - m.M(s[0:4:2], params=p) @ tauhat
        state["s"], state["u"] = s, u
        return u
    ref = rk4_oracle(sc, law)
    r = exogen.simulate(sc)
    assert np.max(np.abs(r.x - ref)) < 1e-9
    assert np.allclose(r.xhat[-2], state["s"][:4], atol=1e-9)      # the last law: at step n_steps - 1


def test_lqr_example_runs_and_the_doc_prints_its_numbers():
    sys.path.insert(0, str(ROOT / "examples" / "state_feedback"))
    try:
        import lqr_vs_cascade as ex
    finally:
        sys.path.pop(0)
    rows = ex.compare()
    assert [r[0] for r in rows] == ["hgo-do-fb", "lqr-state", "lqr-hgo-do"]
    assert all(np.all(np.isfinite(r[1:])) for r in rows)
    assert ex.table(rows) in (ROOT / "docs" / "state-feedback.md").read_text()


@pytest.mark.parametrize("extra, message", [
    ({"K": [[1.0, 2.0]]}, "controller.K: expected 2 rows of 4 numbers"),
    ({"K": [[1.0, 2.0, 3.0, float("nan")], [1.0, 2.0, 3.0, 4.0]]}, "controller.K[0][3]: must be finite"),
    ({"x_eq": [0.0, 0.0]}, "controller.x_eq: expected a list of 4 numbers"),
    ({"u_eq": [0.0, float("inf")]}, "controller.u_eq2: must be finite"),
    ({"feedback": "hgo"}, "controller.feedback: 'hgo' needs the HGO"),
    ({"do_feedforward": True}, "controller.do_feedforward: needs the DO"),
    ({"feedforward": "reference", "x_eq": [0.0] * 4}, "controller.x_eq: only used with feedforward = 'none'"),
])
def test_bad_keys_are_one_line_errors(extra, message):
    with pytest.raises(exogen.ScenarioError, match=message.replace("[", r"\[").replace("]", r"\]")) as e:
        scenario(extra)
    assert "\n" not in str(e.value)


def test_k_without_the_mode_and_the_mode_without_k():
    with pytest.raises(exogen.ScenarioError, match="controller.K: only used with controller.mode"):
        exogen.load_scenario("nominal", {"controller": {"K": K0}})
    with pytest.raises(exogen.ScenarioError, match="controller.K: missing"):
        exogen.load_scenario("nominal", {"controller": {"mode": "state-feedback"}})


def test_a_k_unstable_at_h_names_the_bound():
    sc = scenario({"K": [[4e5, 2e3, 0.0, 0.0], [0.0, 0.0, 4e5, 2e3]]})
    with pytest.raises(exogen.ScenarioError, match=r"controller.K: the sampled loop at h = 0.001 s .* spectral "
                                                   r"radius .* > 1; allowed h <= ") as e:
        exogen.simulate(sc)
    assert "\n" not in str(e.value)
    safe = float(str(e.value).split("allowed h <= ")[1].split(" s")[0])
    assert 0 < safe < 1e-3
    h = 0.9 * safe
    exogen.simulate(sc.replace({"simulation": {"h": h, "duration": 1000 * h}, "disturbance": {"t_on": 0.0}}))


def test_a_destabilising_k_is_refused():
    with pytest.raises(exogen.ScenarioError, match="controller.K: does not stabilise the plant at x_eq"):
        exogen.simulate(scenario({"K": [[-100.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]]}))


def test_cli_exit_2_and_nothing_written(tmp_path):
    out = tmp_path / "out"
    proc = subprocess.run([sys.executable, "-m", "exogen.run", "nominal", "--set", "controller.mode=state-feedback",
                           "--set", "controller.K=[[1.0, 2.0]]", "--out", str(out)], capture_output=True, text=True)
    assert proc.returncode == 2
    assert "controller.K: expected 2 rows of 4 numbers" in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1
    assert not out.exists()


def test_cli_runs_state_feedback(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "exogen.run", "nominal", "--set", "controller.mode=state-feedback",
                           "--set", f"controller.K={K0}", "--set", "controller.feedforward=reference",
                           "--set", "simulation.duration=2.0", "--set", "disturbance.t_on=1.0",
                           "--out", str(tmp_path / "o"), "--quiet"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    metrics = read_metrics(next((tmp_path / "o").rglob("metrics.json")))
    assert max(metrics["tracking"]["after_t_on"]["rmse"]) < 0.05


# ---- exogen.to_control's noise input, the plant as a NonlinearIOSystem, the sampled controller (item 3) ----

def test_noise_enters_the_hgo_innovation_only():
    """hgo-do: the angle noise enters qhat_i' with 2 theta_i and what_i' with theta_i^2 (eq. 27), nothing else."""
    sc = exogen.load_scenario("hgo-do-fb")
    sys_ = exogen.to_control(sc, 12.0, sc.initial_state())
    names, th = sys_.state_labels, sc.data["controller"]["theta"]
    Bn = sys_.B[:, [sys_.input_labels.index(f"noise{i + 1}") for i in range(2)]]
    expect = np.zeros_like(Bn)
    for i in range(2):
        expect[names.index(f"qhat{i + 1}"), i], expect[names.index(f"what{i + 1}"), i] = 2 * th[i], th[i] ** 2
    assert np.allclose(Bn, expect, atol=1e-6 * th[0] ** 2)
    assert not np.any(sys_.D[:, -2:])


def test_noise_of_the_nominal_loop_is_the_flatness_laws_sensitivity():
    """nominal: tau = M(q) (qddot_d + kd (qdot_d - qdot) + kp (q_d - q)) + c + G (eq. 18) reads q + noise:
    D of tau in the noise is dtau/dq of that law (numpy, the Model's M, c, G), B of qddot M^-1 of it."""
    sc = exogen.load_scenario("nominal")
    m, p, t = exogen.model(sc.model_file), sc.params(), 3.0
    x = np.array([0.3, -0.4, 0.7, 0.2])
    amp, freq, off = (np.array(sc.data["reference"][k]) for k in ("amp", "freq", "offset"))
    qd, wd, ad = amp * np.sin(freq * t) + off, amp * freq * np.cos(freq * t), -amp * freq**2 * np.sin(freq * t)

    def law(q):
        v = ad + p["kd"] * (wd - x[1::2]) + p["kp"] * (qd - q)
        return m.M(q, params=p) @ v + m.c(q, x[1::2], params=p) + m.G(q, params=p)
    dtau = np.array([(law(x[0::2] + 1e-6 * e) - law(x[0::2] - 1e-6 * e)) / 2e-6 for e in np.eye(2)]).T
    sys_ = exogen.to_control(sc, t, x)
    cols = [sys_.input_labels.index(f"noise{i + 1}") for i in range(2)]
    rows = [sys_.output_labels.index(f"tau{i + 1}") for i in range(2)]
    assert np.allclose(sys_.D[np.ix_(rows, cols)], dtau, rtol=1e-6, atol=1e-6)
    Minv = np.linalg.inv(m.M(x[0::2], params=p))
    assert np.allclose(sys_.B[[1, 3]][:, cols], Minv @ dtau, rtol=1e-6, atol=1e-6)
    assert np.allclose(sys_.B[[0, 2]][:, cols], 0.0)


def test_plant_system_steps_as_the_plant():
    """RK4 in numpy of plant_system's update with a held torque and load against exogen.Plant.step."""
    sc = exogen.load_scenario("hgo-do-fb", {"disturbance": {"t_on": 0.0}})
    P, plant, h = exogen.plant_system(sc), exogen.Plant(sc), sc.h
    tau, load = np.array([3.0, -1.0]), np.asarray(sc.params()["tau_load"], dtype=float)
    u = np.concatenate([tau, load])
    x = np.array(sc.data["initial"]["x"], dtype=float)
    for k in range(200):
        t = k * h
        k1 = P.updfcn(t, x, u, None)
        k2 = P.updfcn(t + h / 2, x + h / 2 * k1, u, None)
        k3 = P.updfcn(t + h / 2, x + h / 2 * k2, u, None)
        k4 = P.updfcn(t + h, x + h * k3, u, None)
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    plant.step(tau, 200)
    assert np.max(np.abs(plant.state - x)) < 1e-11
    assert P.input_labels == ["tau1", "tau2", "tau_load1", "tau_load2"] and P.state_labels[1] == "q1dot"


def test_controller_system_is_the_flatness_law_in_the_reference():
    """NOMINAL at 1 kHz: D of tau in q_d, qdot_d, qddot_d is M kp, M kd, M (eq. 18) of the Model's M."""
    sc = exogen.load_scenario("nominal", ["controller.rate_hz=1000"])
    m, p, x = exogen.model(sc.model_file), sc.params(), np.array([0.3, -0.4, 0.7, 0.2])
    Cd = exogen.controller_system(sc, 2.0, x)
    assert Cd.dt == pytest.approx(1e-3) and "q1dot_meas" in Cd.input_labels
    M = m.M(x[0::2], params=p)
    D = Cd.D
    for block, gain in (("", p["kp"]), ("_dot", p["kd"]), ("_ddot", np.ones(2))):
        cols = [Cd.input_labels.index(f"q{i + 1}d{block}") for i in range(2)]
        assert np.allclose(D[:, cols], M * gain[None, :], rtol=1e-6, atol=1e-6)


def _doc_block(path, marker):
    text = (ROOT / "docs" / path).read_text()
    start = text.index("```python", text.index(marker)) + len("```python")
    return text[start:text.index("```", start)], text


def test_the_margin_example_prints_what_the_doc_says(capsys):
    code, text = _doc_block("linearize.md", "margins and sensitivity")
    scope = {}
    exec(code, scope)
    line = capsys.readouterr().out.strip()
    assert line.startswith("Ms = ") and f"    {line}\n" in text
    # the assembled sampled loop against the continuous loop: its slow poles are exp(lambda Ts)
    S, Ts, t, x = scope["S"], scope["Ts"], scope["t"], scope["x"]
    sc = exogen.load_scenario("hgo-do-fb")
    x0 = np.concatenate([x, x, -np.array(sc.data["controller"]["alpha"]) * x[1::2]])
    lam = np.linalg.eigvals(exogen.linearize(sc, t, x0))
    z = S.poles()
    assert max(abs(z)) < 1
    s_plane = np.log(z[np.abs(z) > 1e-6]) / Ts          # the held torque's poles at z = 0 have no s
    assert len(s_plane) == len(lam)
    for lm in lam:
        assert np.min(np.abs(s_plane - lm)) < 0.05 * abs(lm)


def test_a_batch_of_state_feedback_runs_is_simulate_per_record():
    """simulate_batch on a state-feedback scenario: each run's metrics and final state are simulate()'s with
    that run's parameters (the plant's link masses varied)."""
    sc = scenario({"feedback": "hgo", "do_feedforward": True, "feedforward": "reference"}, base="hgo-do-fb").replace(
        {"disturbance": {"t_on": 1.0, "tau_load": [0.5, 0.1]}})
    p = np.repeat(sc.params()[None], 3)
    p["plant"]["m"][:, 0] = [3.0, 3.5, 4.0]
    b = exogen.simulate_batch(sc, p, threads=2, trajectories=True, decimate=10)
    for i, m1 in enumerate([3.0, 3.5, 4.0]):
        r = exogen.simulate(sc.replace({"plant": {"m": [m1, 2.0]}}))
        after = r.t >= sc.t_on
        e = r.error[after]
        assert np.allclose(b.rmse_on[i], np.sqrt(np.mean(e**2, axis=0)), rtol=1e-12, atol=0)
        assert np.allclose(b.final_state[i][:4], r.x[-1], rtol=0, atol=1e-13)
        assert np.allclose(b.states[i][:, :4], r.x[::10], rtol=0, atol=1e-13)
    assert len(set(np.round(b.rmse_on[:, 0], 12))) == 3


def test_a_sweep_over_a_state_feedback_base(tmp_path):
    """A sweep of the sensor's noise on an HGO-fed LQR-like law: each row is simulate()'s metrics."""
    from exogen.results.metrics import indices
    from exogen.sweep import parse_spec, sweep
    sp = parse_spec({"base": "hgo-do-fb", "set": ["controller.mode=state-feedback", f"controller.K={K0}",
                                                  "controller.feedback=hgo", "controller.feedforward=reference",
                                                  "simulation.duration=11.0"],
                     "vary": [{"key": "sensor.noise_std_rad", "dist": "grid", "scale": "absolute",
                               "values": [0.0, 1e-3]}]}, str(tmp_path / "sf.toml"))
    res = sweep(sp, threads=1)
    assert [r["status"] for r in res.rows] == ["ok", "ok"]
    one = exogen.simulate(sp.base.replace(["sensor.noise_std_rad=0.001"]))
    on = one.t >= one.scenario.t_on
    assert np.allclose([res.rows[1]["rmse_on1"], res.rows[1]["rmse_on2"]],
                       indices(one.t[on], one.error[on])["rmse"], rtol=1e-15)
    assert res.rows[0]["rmse_on1"] != res.rows[1]["rmse_on1"]


def test_bad_input_to_the_control_systems():
    sc = exogen.load_scenario("hgo-do-fb", ["controller.rate_hz=1000"])
    with pytest.raises(ValueError, match=r"state: expected shape \(4,\), got \(2,\)"):
        exogen.controller_system(sc, 0.0, [0.1, 0.2])
    with pytest.raises(ValueError, match="t: must be finite"):
        exogen.controller_system(sc, float("nan"), np.zeros(4))
    with pytest.raises(ValueError, match="needs controller.rate_hz"):
        exogen.controller_system(exogen.load_scenario("hgo-do-fb"), 0.0, np.zeros(4))
    with pytest.raises(TypeError, match="plant_system: expected an exogen.Scenario"):
        exogen.plant_system("hgo-do-fb")
    P = exogen.plant_system(sc)
    with pytest.raises(ValueError, match=r"state: expected shape \(4,\), got \(2,\)"):
        P.updfcn(0.0, np.zeros(2), np.zeros(4), None)
    with pytest.raises(ValueError, match=r"u \(tau, tau_load\): must be finite"):
        P.updfcn(0.0, np.zeros(4), [0.0, np.inf, 0.0, 0.0], None)
    with pytest.raises(ValueError, match="to_control: the scenario has"):
        exogen.to_control(scenario(), 0.0, np.zeros(6))


def test_the_controller_without_qdot_where_it_reads_it():
    """The DO and nominal configurations read the measured qdot: without it one line, not a crash."""
    c = exogen.Controller("exo2", [0.0, 0.0], kp=[1, 1], kd=[1, 1], alpha=[1, 1], theta=[1, 1], Ts=1e-3, config="DO")
    with pytest.raises(ValueError, match="qdot: the DO configuration reads the measured qdot"):
        c.step([0.0, 0.0])
    assert np.all(np.isfinite(c.step([0.0, 0.0], [0.0, 0.0])))


def test_the_closed_loop_fmu_runs_the_law_as_simulate(tmp_path):
    """The closed-loop FMU of an HGO-fed law with both feed-forwards: FMPy's run against exogen.simulate."""
    fmpy = pytest.importorskip("fmpy")
    from exogen import fmu
    sets = ["controller.mode=state-feedback", f"controller.K={K0}", "controller.feedback=hgo",
            "controller.feedforward=reference", "controller.do_feedforward=true", "simulation.duration=3",
            "disturbance.t_on=1.5"]
    path = fmu.build("hgo-do-fb", "closed-loop", tmp_path / "sf.fmu", sets)
    names = [f"{k}{i}" for k in ("q", "tau") for i in (1, 2)]
    r = fmpy.simulate_fmu(str(path), start_time=0.0, stop_time=3.0, step_size=1e-3, output_interval=1e-3,
                          output=names)
    res = exogen.simulate(exogen.load_scenario("hgo-do-fb", sets))
    assert np.abs(np.stack([r["q1"], r["q2"]], axis=1) - res.x[:, 0::2]).max() < 1e-9
    assert np.abs(np.stack([r["tau1"], r["tau2"]], axis=1) - res.tau).max() < 1e-9
    with pytest.raises(exogen.ScenarioError, match="controller.mode: the controller FMU runs the flatness law"):
        fmu.build("hgo-do-fb", "controller", tmp_path / "c.fmu", sets)
    assert not (tmp_path / "c.fmu").exists()


def test_the_python_controller_runs_the_law_as_simulate():
    """exogen.Controller.from_scenario of a sampled HGO-fed law with both feed-forwards, stepped on the run's
    measurements: the run's torques, and at every sample u_eq - K (xhat - x_eq) - M tauhat in numpy with
    u_eq = M(q_d) qddot_d + c(q_d, qdot_d) + G(q_d) of the Model."""
    from exogen.sim import sampled
    sc = scenario({"feedback": "hgo", "feedforward": "reference", "do_feedforward": True}, base="hgo-do-fb").replace(
        {"controller": {"rate_hz": 1000.0}, "simulation": {"duration": 1.0}})
    res, m, p, n, K = exogen.simulate(sc), exogen.model(sc.model_file), sc.params(), 2, np.array(K0)
    amp, freq, off = (np.array(sc.data["reference"][k]) for k in ("amp", "freq", "offset"))
    c = exogen.Controller.from_scenario(sc)
    c.set_observer(sampled.Sampling(sc).s0)
    for k in range(0, sc.n_steps, int(round(sc.sample_period / sc.h))):
        t = res.t[k]
        qd, wd, ad = amp * np.sin(freq * t) + off, amp * freq * np.cos(freq * t), -amp * freq**2 * np.sin(freq * t)
        tau = c.step(res.x[k, 0::2], None, qd, wd, ad)
        assert np.allclose(tau, res.tau[k], rtol=0, atol=1e-12 * np.abs(res.tau).max()), k
        x_eq, xhat = np.empty(2 * n), c.observer[:2 * n]
        x_eq[0::2], x_eq[1::2] = qd, wd
        u_eq = m.M(qd, params=p) @ ad + m.c(qd, wd, params=p) + m.G(qd, params=p)
        assert np.allclose(tau, u_eq - K @ (xhat - x_eq) - c.tauhat[1], rtol=1e-9, atol=1e-9), k
        assert c.status == "OK"
    fed_state = exogen.Controller.from_scenario(sc.replace({"controller": {"feedback": "state"}}))
    with pytest.raises(ValueError, match="qdot: the state feedback fed the state reads the measured qdot"):
        fed_state.step([0.0, 0.0])
