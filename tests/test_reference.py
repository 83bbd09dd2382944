"""The hand-written numpy reference against the generated loop; the compiled batch (issue 5)."""
import numpy as np
import pytest
from scipy.integrate import solve_ivp

import exogen
import exogen.sim.batch
from exogen.sim import reference
from exogen.results.metrics import indices

from conftest import run_loop, assert_lanes_match_scalar


@pytest.mark.parametrize("name", ["nominal", "do-full-state", "hgo-do", "hgo-do-fb"])
@pytest.mark.parametrize("model", ["lagrangian", "paper"])
def test_generated_loop_equals_reference(name, model):
    sc = exogen.load_scenario(name, [f"model={model}"])
    t, states, outputs = reference.simulate(sc)
    res = exogen.simulate(sc)
    assert np.array_equal(t, res.t)
    assert np.abs(states - res.state).max() <= 1e-10
    assert np.abs(outputs[:, 0:2] - res.tau).max() <= 1e-10
    assert np.abs(outputs[:, 2:4] - res.tau_d).max() <= 1e-10
    assert np.abs(outputs[:, 8:12] - res.x_ref).max() <= 1e-10
    if res.tauhat is not None:
        assert np.abs(outputs[:, 4:6] - res.tauhat).max() <= 1e-10
        assert np.abs(outputs[:, 6:8] - res.tauhat_d).max() <= 1e-10


def jittered(sc, n, seed=7):
    rng = np.random.default_rng(seed)
    p = np.repeat(sc.params()[None], n)
    for where in ("plant", "ctrl"):
        p[where]["m"] *= rng.uniform(0.8, 1.2, (n, 2))
        p[where]["I"] *= rng.uniform(0.8, 1.2, (n, 2))
    p["alpha"] *= rng.uniform(0.5, 2.0, (n, 2))
    p["tau_load"] *= rng.uniform(0.0, 2.0, (n, 2))
    return p


def leg_energy(p, s):
    """T + V of the lagrangian 2-link plant from its link kinematics (absolute angles q1, q1 - q2)."""
    pl = p["plant"]
    m1, m2 = pl["m"]
    l1, d1, d2 = pl["l"][0], pl["d"][0], pl["d"][1]
    I1, I2 = pl["I"]
    q1, w1, q2, w2 = (np.asarray(c) for c in s[:4])
    phi2, phi2dot = q1 - q2, w1 - w2
    v2sq = (l1 * np.cos(q1) * w1 + d2 * np.cos(phi2) * phi2dot) ** 2 + \
        (l1 * np.sin(q1) * w1 + d2 * np.sin(phi2) * phi2dot) ** 2
    T = 0.5 * (m1 * (d1 * w1) ** 2 + I1 * w1**2 + m2 * v2sq + I2 * phi2dot**2)
    return T - pl["g"] * (m1 * d1 * np.cos(q1) + m2 * (l1 * np.cos(q1) + d2 * np.cos(phi2)))


def test_batched_reference_conserves_the_passive_legs_energy():
    """The reference's vectorised RK4 on the passive plant (no interaction): T + V constant to 1e-8."""
    sc = exogen.load_scenario("nominal")
    p = jittered(sc, 4)
    p["k"], p["tau_load"] = 0.0, 0.0
    x0 = np.array([[0.8, 0.0, 0.5, 0.0], [0.3, 1.0, -0.4, 0.5], [-0.6, -1.0, 0.2, 2.0], [1.2, 0.0, 1.0, 0.0]])
    _, states, _ = reference.run_batch("passive", "lagrangian", p, x0, 1e-3, 5000, 0, store=True)
    for i in range(len(p)):
        E = leg_energy(p[i], states[i].T)
        assert np.ptp(states[i][:, 0]) > 0.1                          # it swings
        assert np.abs(E - E[0]).max() / np.abs(E).max() < 1e-8


@pytest.mark.parametrize("name", ["nominal", "do-full-state", "hgo-do"])
def test_batched_reference_agrees_with_scipy_solve_ivp(name):
    """The reference's RK4 (batched, h = 1 ms) against scipy's DOP853 at rtol 1e-12 on the same right-hand
    side, integrated piecewise around the load step at t_on: the difference is RK4's error, below 1e-8."""
    sc = exogen.load_scenario(name, ["simulation.duration=2.5", "disturbance.t_on=1.0"])
    p = jittered(sc, 3)
    x0 = exogen.sim.batch.initial_states(sc, p)
    final = reference.run_batch(sc.kernel_mode, sc.model, p, x0, sc.h, sc.n_steps, sc.k_on)
    for i in range(len(p)):
        P = reference.prepare(p[i])
        x = x0[i]
        for t0, t1, on in ((0.0, sc.t_on, 0.0), (sc.t_on, sc.duration, 1.0)):
            def f(t, s, on=on):
                return reference.closed_loop(sc.kernel_mode, sc.model, t, list(s), P, on)[0]
            x = solve_ivp(f, (t0, t1), x, method="DOP853", rtol=1e-12, atol=1e-12).y[:, -1]
        assert np.abs(final[i] - x).max() <= 1e-8 * max(1.0, np.abs(x).max()), np.abs(final[i] - x).max()


def trapezoid_indices(t, e):
    """IAE, ISE (trapezoid rule) and RMSE over samples, written out in numpy (eq. 30-32)."""
    dt = np.diff(t)[:, None]
    return (np.sum(dt * (np.abs(e[1:]) + np.abs(e[:-1])) / 2, axis=0),
            np.sum(dt * (e[1:] ** 2 + e[:-1] ** 2) / 2, axis=0), np.sqrt(np.mean(e**2, axis=0)))


@pytest.mark.parametrize("name", ["nominal", "do-full-state", "hgo-do", "hgo-do-fb"])
def test_batch_equals_single_runs_bit_for_bit(name):
    sc = exogen.load_scenario(name, ["simulation.duration=12.0"])
    p = jittered(sc, 5)
    b = exogen.simulate_batch(sc, p, trajectories=True)
    x0 = exogen.sim.batch.initial_states(sc, p)
    for i in range(len(p)):
        t, states, outputs, _, bad = run_loop("exo2", sc.kernel_mode, p[i], x0[i], sc.h, sc.n_steps, 1, sc.k_on,
                                              sc.model)
        assert bad is None
        assert np.array_equal(b.states[i], states) and np.array_equal(b.final_state[i], states[-1])
        e = states[:, 0:4:2] - outputs[:, 8:12:2]
        on = t >= sc.t_on
        whole, after = indices(t, e), indices(t[on], e[on])
        for got, want in ((b.iae[i], whole["iae"]), (b.ise[i], whole["ise"]), (b.rmse[i], whole["rmse"]),
                          (b.iae_on[i], after["iae"]), (b.ise_on[i], after["ise"]), (b.rmse_on[i], after["rmse"])):
            assert np.allclose(got, want, rtol=1e-12, atol=0)
        mine = trapezoid_indices(t, e) + trapezoid_indices(t[on], e[on])      # independent of _native.indices
        for got, want in zip((b.iae[i], b.ise[i], b.rmse[i], b.iae_on[i], b.ise_on[i], b.rmse_on[i]), mine):
            assert np.allclose(got, want, rtol=1e-12, atol=0)
    assert np.array_equal(b.t, t)


def test_batch_threads_equal_one_thread():
    sc = exogen.load_scenario("hgo-do", ["simulation.duration=3.0", "disturbance.t_on=1.0"])  # windows of 2 s
    p = jittered(sc, 9)
    one, two = exogen.simulate_batch(sc, p, threads=1), exogen.simulate_batch(sc, p, threads=2)
    for field in ("final_state", "iae", "ise", "rmse", "iae_on", "rmse_on"):
        assert np.array_equal(getattr(one, field), getattr(two, field))


def test_batch_reports_divergence_per_run():
    sc = exogen.load_scenario("nominal", ["gains=custom", "controller.kp=13.0", "controller.kd=5.0",
                                          "simulation.h=0.01"])
    p = np.repeat(sc.params()[None], 3)
    p["kp"][1] = 1e5
    p["kd"][1] = 1e3
    p["plant"]["m"][1] = [6.0, 4.0]        # a mismatch: without it the runaway saturates near 1e30 (rounding)
    b = exogen.simulate_batch(sc, p)
    assert list(b.diverged) == [False, True, False]
    assert 0 < b.t_diverged[1] < sc.duration


def test_batch_bad_input():
    sc = exogen.load_scenario("nominal")
    with pytest.raises(ValueError, match=r"exogen\.model\('exo2'\)\.dtype"):
        exogen.simulate_batch(sc, np.zeros(3))
    with pytest.raises(ValueError, match="threads"):
        exogen.simulate_batch(sc, np.repeat(sc.params()[None], 2), threads=0)
    assert exogen.sim.batch.trajectory_bytes(sc, 1000) == 1000 * 30001 * 4 * 8


SIMD_CASES = [(n, m) for m in ("lagrangian", "paper") for n in ("nominal", "do-full-state", "hgo-do", "hgo-do-fb")
              if (n, m) != ("hgo-do", "paper")]


@pytest.mark.parametrize("name, model", SIMD_CASES)
def test_simd_batch_equals_scalar_batch_to_1e12(name, model):
    """SIMD lanes (vector sin/cos) against the scalar loop: 1e-12 of each state's scale over the run.

    (hgo-do on the paper's printed model is ill-conditioned: see the next test.)
    """
    sc = exogen.load_scenario(name, [f"model={model}"])
    p = jittered(sc, 11)                      # not a multiple of the lane count
    assert_lanes_match_scalar(sc, p)


def test_simd_on_the_printed_hgo_do_stays_within_the_loops_own_rounding_sensitivity():
    """On the paper's model the printed cascade amplifies any last-bit change ~1e3-fold over 30 s.

    The scalar loop alone turns a 1-ulp change of x(0) into more than 1e-13 for
    some runs, so no implementation with other rounding can meet 1e-12 there;
    the SIMD lanes (libmvec sin/cos, up to 4 ulp, every step) stay within 30x of
    that sensitivity, run by run.
    """
    sc = exogen.load_scenario("hgo-do", ["model=paper"])
    p = jittered(sc, 11)
    x0 = exogen.sim.batch.initial_states(sc, p)
    a = exogen.simulate_batch(sc, p, trajectories=True, decimate=10)
    b = exogen.simulate_batch(sc, p, trajectories=True, decimate=10, simd=True)
    scale = np.abs(a.states).max(axis=1)
    dev = lambda c: (np.abs(a.states - c.states).max(axis=1) / scale).max(axis=1)   # noqa: E731
    # the loop's own sensitivity, run by run: the largest effect of a 1-ulp change of one entry of x0
    # (one entry alone can be a lucky direction: q1(0) moves some runs by 1e-17 and others by 1e-11)
    ulp = np.zeros(len(p))
    for i in range(x0.shape[1]):
        nudged = x0.copy()
        nudged[:, i] = np.nextafter(nudged[:, i], np.inf)
        ulp = np.maximum(ulp, dev(exogen.simulate_batch(sc, p, trajectories=True, decimate=10, x0=nudged)))
    assert ulp.max() > 1e-13
    assert np.all(dev(b) <= 30 * np.maximum(ulp, 1e-15))


def test_simd_large_stage_increments_agree_with_the_scalar_loop():
    """The lanes take the stages' sin and cos by the addition formula from the step's start while every
    increment is at most 0.05 rad, else from libmvec: runs with increments of 0.1 rad take the latter."""
    sc = exogen.load_scenario("nominal", ["simulation.h=0.01", "simulation.duration=3.0",
                                          "initial.x=[0.1, 10.0, 0.1, -10.0]"])
    p = jittered(sc, 11)
    a = exogen.simulate_batch(sc, p, trajectories=True)
    b = exogen.simulate_batch(sc, p, trajectories=True, simd=True)
    assert np.abs(np.diff(a.states[:, :2, 0], axis=1)).max() > 0.05          # q1 moves > 0.05 rad in one step
    scale = np.abs(a.states).max(axis=(0, 1))
    assert np.all(np.abs(a.states - b.states).max(axis=(0, 1)) <= 1e-12 * scale)


def test_simd_batch_threads_and_divergence():
    sc = exogen.load_scenario("nominal", ["gains=custom", "controller.kp=13.0", "controller.kd=5.0",
                                          "simulation.h=0.01"])
    p = np.repeat(sc.params()[None], 19)
    p["kp"][[1, 17]] = 1e5
    p["kd"][[1, 17]] = 1e3
    p["plant"]["m"][[1, 17]] = [6.0, 4.0]  # a mismatch, so that the runaway overflows (see above)
    one = exogen.simulate_batch(sc, p, simd=True)
    two = exogen.simulate_batch(sc, p, simd=True, threads=2)
    assert list(np.flatnonzero(one.diverged)) == [1, 17]
    scalar = exogen.simulate_batch(sc, p)
    # past 1e300 libmvec's sin/cos give NaN a few steps before glibc's: the same runs, nearly the same time
    assert np.array_equal(one.diverged, scalar.diverged)
    assert np.all(np.abs(one.t_diverged - scalar.t_diverged)[one.diverged] <= 5 * sc.h)
    for field in ("final_state", "iae", "rmse_on"):
        assert np.array_equal(getattr(one, field), getattr(two, field), equal_nan=True)
    ok = ~one.diverged
    assert np.allclose(one.final_state[ok], scalar.final_state[ok], rtol=0, atol=1e-12)


def test_batch_uses_each_runs_onset():
    sc = exogen.load_scenario("nominal", ["simulation.duration=12.0"])
    p = np.repeat(sc.params()[None], 2)
    p["t_on"][1] = 11.0
    b = exogen.simulate_batch(sc, p, trajectories=True)
    late = exogen.simulate(sc.replace(["disturbance.t_on=11.0"]))
    assert np.array_equal(b.states[1], late.state)


@pytest.mark.parametrize("name", ["nominal", "do-full-state", "hgo-do-fb"])
def test_friction_and_actuator_limit_equal_reference(name):
    sc = exogen.load_scenario(name, ["plant.friction_b=[0.2, 0.1]", "plant.friction_fc=[0.3, 0.2]",
                                     "plant.friction_eps=0.05", "actuator.tau_max=[4.0, 2.0]",
                                     "simulation.duration=15.0"])
    res = exogen.simulate(sc)
    t, states, outputs = reference.simulate(sc)
    assert np.abs(states - res.state).max() <= 1e-10
    assert np.abs(outputs[:, 0:2] - res.tau).max() <= 1e-10
    frac = exogen.results.metrics.saturation(res)
    assert 0 < max(frac) < 1                                   # the limit is hit, not always
    assert np.all(np.abs(res.tau) <= np.array([4.0, 2.0]) * (1 + 1e-15))


def test_friction_is_unmodelled_and_the_do_compensates_it():
    base = ["simulation.duration=20.0", "disturbance.tau_load=0.0"]
    fric = ["plant.friction_b=[0.5, 0.3]", "plant.friction_fc=[0.4, 0.2]"]
    nominal = exogen.simulate(exogen.load_scenario("nominal", base + fric))
    do = exogen.simulate(exogen.load_scenario("do-full-state", base + fric))
    late = lambda r: np.abs(r.error[r.t >= 15]).mean(axis=0)   # noqa: E731
    assert np.all(late(nominal) > 5 * late(do))


def test_mixed_batch_takes_each_runs_kernels():
    """Runs with and without friction in one batch: each equals its own simulate() bit for bit."""
    sc = exogen.load_scenario("do-full-state", ["simulation.duration=11.0"])
    p = np.repeat(sc.params()[None], 3)
    p["friction_b"][1] = [0.3, 0.2]
    p["tau_max"][2] = [6.0, 3.0]
    b = exogen.simulate_batch(sc, p, trajectories=True)
    assert [bool(np.any(r["friction_b"] != 0) or np.isfinite(r["tau_max"]).any()) for r in p] == [False, True, True]
    for i, over in enumerate([[], ["plant.friction_b=[0.3, 0.2]"], ["actuator.tau_max=[6.0, 3.0]"]]):
        assert np.array_equal(b.states[i], exogen.simulate(sc.replace(over)).state)
    s = exogen.simulate_batch(sc, p, trajectories=True, simd=True)
    scale = np.abs(b.states).max(axis=(0, 1))
    assert np.all(np.abs(s.states - b.states).max(axis=(0, 1)) <= 1e-12 * scale)


@pytest.mark.parametrize("name", ["do-full-state", "hgo-do", "hgo-do-fb"])
@pytest.mark.parametrize("model", ["lagrangian", "paper"])
def test_momentum_observer_equals_reference(name, model):
    sc = exogen.load_scenario(name, ["controller.do=momentum", f"model={model}", "simulation.duration=15.0"])
    res = exogen.simulate(sc)
    t, states, outputs = reference.simulate(sc)
    assert np.abs(states - res.state).max() <= 1e-10
    assert np.abs(outputs[:, 4:8] - np.hstack([res.tauhat, res.tauhat_d])).max() <= 1e-10
    assert np.all(res.tauhat_d[0] == 0.0)                   # xi(0) = M(q0) w0: no estimate at t = 0


@pytest.mark.parametrize("name", ["do-full-state", "hgo-do-fb"])
def test_momentum_observer_lags_less_than_the_acceleration_do(name):
    """The momentum DO tracks tau_d itself; eq. (12) tracks Minv tau_d, which moves with q."""
    acc = exogen.simulate(exogen.load_scenario(name))
    mom = exogen.simulate(exogen.load_scenario(name, ["controller.do=momentum"]))
    est = lambda r: np.sqrt(np.mean((r.tau_d - r.tauhat_d)[r.t >= 11] ** 2, axis=0))   # noqa: E731
    trk = lambda r: np.sqrt(np.mean(r.error[r.t >= 15] ** 2, axis=0))                   # noqa: E731
    assert np.all(est(mom) < 0.9 * est(acc))
    assert np.all(trk(mom) < 0.5 * trk(acc))


def test_momentum_batch_and_errors():
    sc = exogen.load_scenario("do-full-state", ["controller.do=momentum", "simulation.duration=11.0"])
    p = jittered(sc, 3)
    b = exogen.simulate_batch(sc, p, trajectories=True)
    x0 = exogen.sim.batch.initial_states(sc, p)
    for i in range(3):
        _, states, _, _, _ = run_loop("exo2", sc.kernel_mode, p[i], x0[i], sc.h, sc.n_steps, 1, sc.k_on, sc.model)
        assert np.array_equal(b.states[i], states)
    with pytest.raises(exogen.ScenarioError, match="do = 'acceleration'"):
        exogen.load_scenario("hgo-do", ["controller.do=momentum", "controller.rate_hz=1000"])
