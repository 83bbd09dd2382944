"""RK4 driver, Stepper, threads, divergence and parameter checks (issue 3)."""
import inspect
import threading

import numpy as np
import pytest

import exogen
from exogen.sim import reference

from conftest import run_loop


def passive_params(scenario="nominal"):
    """Table 1 plant with no interaction and no load: the undamped, unactuated leg."""
    p = exogen.load_scenario(scenario).params()
    p["k"] = 0.0
    p["tau_load"] = 0.0
    return p


def passive_run(h, duration, x0, variant="lagrangian"):
    n = int(round(duration / h))
    t, x, _, _, bad = run_loop("exo2", "passive", passive_params(), x0, h, n, n, 0, variant)
    assert bad is None
    return x[-1]


def energy(p, x):
    """T + V of the lagrangian plant, written from docs/design.md sections 1-2 (not from derive/)."""
    m1, m2 = p["plant"]["m"]
    l1, _ = p["plant"]["l"]
    d1, d2 = p["plant"]["d"]
    I1, I2 = p["plant"]["I"]
    g = p["plant"]["g"]
    q1, w1, q2, w2 = x.T
    phi2, phi2dot = q1 - q2, w1 - w2
    vc1sq = (d1 * w1) ** 2
    vx2 = l1 * np.cos(q1) * w1 + d2 * np.cos(phi2) * phi2dot
    vy2 = l1 * np.sin(q1) * w1 + d2 * np.sin(phi2) * phi2dot
    T = 0.5 * m1 * vc1sq + 0.5 * I1 * w1**2 + 0.5 * m2 * (vx2**2 + vy2**2) + 0.5 * I2 * phi2dot**2
    V = -m1 * g * d1 * np.cos(q1) - m2 * g * (l1 * np.cos(q1) + d2 * np.cos(phi2))
    return T + V


def test_rk4_is_fourth_order():
    x0 = [0.8, 0.0, 0.5, 0.0]
    exact = passive_run(1e-4, 2.0, x0)
    hs = np.array([0.01, 0.005, 0.0025, 0.00125])   # the asymptotic range for this swing
    errs = np.array([np.abs(passive_run(h, 2.0, x0) - exact).max() for h in hs])
    slope = np.polyfit(np.log(hs), np.log(errs), 1)[0]
    assert abs(slope - 4.0) <= 0.3, (slope, errs)


def test_energy_conserved_without_torque():
    p = passive_params()
    t, x, _, _, bad = run_loop("exo2", "passive", p, [0.8, 0.0, 0.5, 0.0], 1e-3, 10000, 1, 0)
    E = energy(p, x)
    drift = np.abs(E - E[0]).max() / abs(E[0])
    assert drift < 1e-8, drift


def test_paper_variant_is_not_energy_consistent():
    """The paper's printed M12 and G2 do not come from one T and V: the same check fails for it.

    The drift is the model's, not RK4's: the run follows the hand-written reference of eq. (2) as
    printed, and halving h leaves the drift as it is.
    """
    p = passive_params()
    x0 = [0.8, 0.0, 0.5, 0.0]
    _, x, _, _, bad = run_loop("exo2", "passive", p, x0, 1e-3, 10000, 1, 0, "paper")
    assert bad is None and np.all(np.isfinite(x))
    _, ref, _ = reference._run("passive", "paper", reference.prepare(p), x0, 1e-3, 2000, 0, True)
    err = np.abs(np.array(ref) - x[:2001]).max(axis=1)
    assert err[:501].max() <= 1e-12
    # this spinning-up plant amplifies any rounding difference (about 6e4-fold over 2 s), so over 2 s
    # the bound is the reference's own spread when its x0 moves by a few ulp (1e-15 relative)
    _, moved, _ = reference._run("passive", "paper", reference.prepare(p), [v * (1 + 1e-15) for v in x0], 1e-3,
                                 2000, 0, True)
    spread = np.abs(np.array(ref) - np.array(moved)).max()
    assert 1e-12 < spread and err.max() <= 10 * spread
    _, fine, _, _, _ = run_loop("exo2", "passive", p, x0, 5e-4, 20000, 2, 0, "paper")
    E, E_fine = energy(p, x), energy(p, fine)
    drift = np.abs(E - E[0]).max() / abs(E[0])
    assert drift > 1e-3
    assert abs(np.abs(E_fine - E_fine[0]).max() / abs(E[0]) - drift) <= 1e-3 * drift


@pytest.mark.parametrize("name", ["nominal", "do-full-state", "hgo-do", "hgo-do-fb"])
def test_stepper_equals_simulate_bit_for_bit(name):
    sc = exogen.load_scenario(name, ["simulation.duration=11.0"])   # spans the load step at 10 s
    res = exogen.simulate(sc)
    st = exogen.Stepper(sc)
    states, outputs = [st.state], [st.outputs()]
    for _ in range(sc.n_steps):
        st.step()
        states.append(st.state)
        outputs.append(st.outputs())
    assert np.array_equal(np.array(states), res.state)
    assert np.array_equal(np.array(outputs)[:, :2], res.tau)
    assert st.t == res.t[-1]


def test_decimate_stores_every_kth_step():
    sc = exogen.load_scenario("hgo-do", ["simulation.duration=2.0"])
    full, dec = exogen.simulate(sc), exogen.simulate(sc, decimate=10)
    assert len(dec.t) == 201
    assert np.array_equal(dec.state, full.state[::10]) and np.array_equal(dec.t, full.t[::10])
    with pytest.raises(ValueError, match="decimate"):
        exogen.simulate(sc, decimate=0)


def test_threads_give_serial_results():
    scs = [exogen.load_scenario(n) for n in ("hgo-do", "do-full-state", "hgo-do", "nominal")]
    serial = [exogen.simulate(s) for s in scs]
    out = [None] * len(scs)

    def work(i):
        out[i] = exogen.simulate(scs[i])

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(scs))]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    for a, b in zip(serial, out):
        assert np.array_equal(a.state, b.state) and np.array_equal(a.tau_d, b.tau_d)


def test_disturbance_switch_is_per_step():
    """A step starting before t_on has tau_d = 0 in all stages; one starting at t_on has it on."""
    sc = exogen.load_scenario("nominal", ["simulation.duration=10.5"])
    res = exogen.simulate(sc)
    on = res.t >= sc.t_on
    assert np.all(res.tau_d[~on] == 0.0)
    assert np.all(np.abs(res.tau_d[on][:, 0] - 0.5) < 0.2)


def test_disturbance_switches_exactly_at_the_step_boundary():
    """Against a run whose t_on is one step later: the states agree bit for bit up to step k_on (so the
    last stage of step k_on - 1, at t = t_on, had the disturbance off) and differ from k_on + 1 on."""
    sc = exogen.load_scenario("nominal", ["simulation.duration=10.5"])
    k = sc.k_on
    late = exogen.simulate(sc.replace([f"disturbance.t_on={(k + 1) * sc.h!r}"]))
    res = exogen.simulate(sc)
    assert late.scenario.k_on == k + 1
    assert np.array_equal(res.state[:k + 1], late.state[:k + 1])
    assert np.all(res.state[k + 1] != late.state[k + 1])
    assert np.all(res.tau_d[k] != 0.0) and np.all(late.tau_d[k] == 0.0) and np.all(late.tau_d[k + 1] != 0.0)


def divergent():
    # stable at t = 0 (RK4's check passes), then a huge load step on a mismatched plant: the loop blows up
    return exogen.load_scenario("nominal", ["gains=custom", "controller.kp=13.0", "controller.kd=5.0",
                                            "simulation.h=0.01", "plant.m=[6.0, 4.0]",
                                            "disturbance.tau_load=[1e5, 1e5]", "disturbance.t_on=1.0"])


def test_divergence_raises_with_time_state_and_partial_result():
    with pytest.raises(exogen.SimulationDiverged) as info:
        exogen.simulate(divergent())
    e = info.value
    assert 0 < e.t < 30
    assert not np.all(np.isfinite(e.state))
    assert len(e.result.t) >= 1 and np.all(np.isfinite(e.result.state))
    assert e.result.t[-1] < e.t
    assert f"{e.t:.6g}" in str(e)


def test_stepper_divergence():
    st = exogen.Stepper(divergent())
    with pytest.raises(exogen.SimulationDiverged):
        for _ in range(3000):
            st.step()


def test_stepper_step_counts_and_refuses_bad_n():
    """step(n) takes any whole number (a numpy integer, one past int64: the rest of the run) and returns the
    steps taken, the state then simulate's at that step; a bool, a float or a negative n is refused with
    nothing advanced."""
    sc = exogen.load_scenario("hgo-do", ["simulation.duration=0.05"])
    res = exogen.simulate(sc)
    st = exogen.Stepper(sc)
    assert str(inspect.signature(st.step)) == "(n=1)"
    assert (st.step(), st.step(np.int64(3)), st.step(n=0)) == (1, 3, 0)
    assert np.array_equal(st.state, res.state[4])
    for bad, error in ((True, TypeError), (1.0, TypeError), ("2", TypeError), (-1, ValueError),
                       (np.int32(-2), ValueError), (-2 ** 70, ValueError)):
        with pytest.raises(error, match="n must be a whole number >= 0"):
            st.step(bad)
        assert st.k == 4
    assert st.step(2 ** 70) == sc.n_steps - 4 and st.step() == 0
    assert np.array_equal(st.state, res.state[-1])


@pytest.mark.parametrize("override, field", [
    ("parameters.m=[-3.0, 2.0]", "parameters.m1"),
    ("parameters.m=0", "parameters.m1"),
    ("plant.m=[3.0, -1.0]", "plant.m2"),
    ("parameters.l=[0.5, 0.0]", "parameters.l2"),
    ("parameters.I=[-0.05, 0.02]", "parameters.I1"),
    ("parameters.d=[nan, 0.2]", "parameters.d1"),
    ("parameters.d=[0.25, -2000.0]", "parameters.d2"),
    ("plant.d_perp=[0.0, inf]", "plant.d_perp2"),
    ("parameters.g=0", "parameters.g"),
    ("controller.alpha=[8, -1]", "controller.alpha2"),
    ("controller.theta=0", "controller.theta1"),
    ("controller.Tp=-0.5", "controller.Tp"),
    ("simulation.h=0", "simulation.h"),
    ("simulation.h=-0.001", "simulation.h"),
    ("simulation.duration=0", "simulation.duration"),
    ("simulation.h=40.0", "simulation.h"),
    ("controller.theta=3000", "controller.theta1"),
    ("controller.alpha=[8, 2800]", "controller.alpha2"),
    ("disturbance.t_on=10.0005", "disturbance.t_on"),
])
def test_bad_parameters_raise_value_error_naming_the_field(override, field):
    name = "hgo-do"
    with pytest.raises(ValueError) as info:
        exogen.load_scenario(name, [override])
    assert field in str(info.value)
    assert "\n" not in str(info.value)


def _set(p, field, run, value):
    """p[field] (a dotted path) of record `run`, entry 0, set to value."""
    *path, leaf = field.split(".")
    rec = p[run]
    for key in path:
        rec = rec[key]
    if np.ndim(rec[leaf]):
        rec[leaf].flat[0] = value
    else:
        rec[leaf] = value


@pytest.mark.parametrize("field, value, says", [
    ("plant.m", np.nan, "plant.m: must be finite"),
    ("ctrl.I", np.inf, "ctrl.I: must be finite"),
    ("kd", -np.inf, "kd: must be finite"),
    ("k", np.nan, "k: must be finite"),
    ("t_on", np.nan, "t_on: must be finite"),
    ("tau_max", np.nan, "tau_max: must be finite and > 0"),
    ("tau_max", 0.0, "tau_max: must be finite and > 0"),
    ("plant.g", 0.0, "plant.g: gravity must be within [1e-06, 1000] m/s^2 (physical bounds)"),
    ("ctrl.l", -0.5, "ctrl.l: link length must be within [0.0001, 1000] m (physical bounds)"),
    ("plant.m", 1e-300, "plant.m: link mass must be within [1e-06, 1e+06] kg (physical bounds)"),
    ("ctrl.I", 1e300, "ctrl.I: link inertia about the centre of mass must be within [1e-12, 1e+06] kg m^2"),
    ("t_on", 0.02, "t_on: must be within [0, 0.01] s (simulation.duration) or +inf (never)"),
    ("plant.d_perp", np.nan, "plant.d_perp: must be finite"),
    ("ctrl.d", -np.inf, "ctrl.d: must be finite"),
    ("plant.d_perp", 2e3, "plant.d_perp: centre of mass across the link must be within [-1000, 1000] m"),
    ("alpha", 0.0, "alpha: must be in (0, 2785] at h = 0.001 s"),
    ("theta", 5000.0, "theta: must be in (0, 2785] at h = 0.001 s"),
    ("t_on", -1.0, "t_on: must be >= 0 s"),
])
def test_batch_records_are_checked_naming_the_first_bad_run_and_field(field, value, says):
    sc = exogen.load_scenario("hgo-do", ["simulation.duration=0.01"])
    p = np.repeat(sc.params()[None], 40)
    _set(p, field, 23, value)
    _set(p, field, 31, value)
    for simd in (False, True):
        with pytest.raises(exogen.ScenarioError) as info:
            exogen.simulate_batch(sc, p, simd=simd)
        assert str(info.value).startswith(f"params[23]: {says}"), str(info.value)
    p["tau_max"] = np.inf                                   # no actuator limit: accepted
    p["plant"]["d"] = -0.5 * p["plant"]["l"]                # the centre of mass behind the joint, off the line:
    p["plant"]["d_perp"] = [0.1, -0.05]                     # anywhere in the plane (docs/design.md section 1)
    assert exogen.simulate_batch(sc, p[:2]).final_state.shape[0] == 2


def test_custom_gain_checks():
    with pytest.raises(ValueError, match=r"controller\.kp1"):
        exogen.load_scenario("nominal", ["gains=custom", "controller.kp=[-1, 1]", "controller.kd=1"])
    with pytest.raises(ValueError, match=r"controller\.kd2"):
        exogen.load_scenario("nominal", ["gains=custom", "controller.kp=1", "controller.kd=[1, 0]"])
    with pytest.raises(ValueError, match="gains = 'custom'"):
        exogen.load_scenario("nominal", ["controller.kp=5"])


def test_rk4_bound_applies_only_where_the_observer_runs():
    exogen.load_scenario("nominal", ["controller.theta=3000"])            # no HGO: accepted
    with pytest.raises(ValueError, match="stability bound"):
        exogen.load_scenario("do-full-state", ["controller.alpha=3000"])
