"""Exact delays from the simulated history against the Taylor form of eq. (7)-(8) (issue 7)."""
import numpy as np
import pytest

import exogen


def runs(name, r, extra=()):
    R = f"interaction.r=[[{r}, {r}], [{r}, {r}]]"
    taylor = exogen.simulate(exogen.load_scenario(name, [R, *extra]))
    exact = exogen.simulate(exogen.load_scenario(name, [R, "interaction.delay=exact", *extra]))
    return taylor, exact


def interaction_error(taylor, exact):
    """max |Taylor - exact| of the interaction torque (tau_d less the load), relative to its size."""
    load = np.array(exact.scenario.data["disturbance"]["tau_load"])
    on = exact.t >= exact.scenario.t_on
    a, b = (taylor.tau_d - load)[on], (exact.tau_d - load)[on]
    return np.abs(a - b).max() / np.abs(b).max()


@pytest.mark.parametrize("name", ["nominal", "do-full-state", "hgo-do-fb"])
def test_taylor_agrees_with_exact_as_r_goes_to_zero(name):
    errs = np.array([interaction_error(*runs(name, r)) for r in (0.2, 0.1, 0.05, 0.025)])
    # the Taylor form's error is r^2/2 qddot: each halving of r divides it by about 4
    assert np.all(errs[:-1] / errs[1:] > 2.5), errs
    assert errs[-1] < 5e-4


def test_taylor_breaks_down_at_long_delays():
    """Measured: 0.3 % at r = 0.1 s (the default), 2.5 % at 0.4 s, over 20 % at 1.6 s (r * 0.7 rad/s ~ 1)."""
    assert interaction_error(*runs("hgo-do-fb", 0.1)) < 0.005
    assert interaction_error(*runs("hgo-do-fb", 1.6)) > 0.15


def test_history_before_zero_is_the_initial_state():
    sc = exogen.load_scenario("nominal", ["interaction.delay=exact", "interaction.r=[[0.5, 0.5], [0.5, 0.5]]",
                                          "disturbance.t_on=0.0", "disturbance.tau_load=0.0",
                                          "simulation.duration=1.0"])
    res = exogen.simulate(sc)
    k = int(round(0.3 / sc.h))                       # t = 0.3 s < r: q(t - r) = q(0)
    q0 = np.array(sc.data["initial"]["x"])[0::2]
    m, p = exogen.model("exo2"), sc.params()
    _, out = m.closed_loop("nominal", res.t[k], res.state[k], p, True, qdel=np.repeat(q0[:, None], 2, axis=1))
    assert np.allclose(res.tau_d[k], out[2:4], rtol=1e-14, atol=1e-15)
    # and by hand: J(q)^T F with F_j = sum_i k_ij q_i(0) (eq. 5-6, erratum 4)
    (l1, l2), (q1, q2) = p["plant"]["l"], res.x[k, 0::2]
    J = np.array([[l1 * np.cos(q1) + l2 * np.cos(q1 - q2), -l2 * np.cos(q1 - q2)],
                  [l1 * np.sin(q1) + l2 * np.sin(q1 - q2), -l2 * np.sin(q1 - q2)]])
    assert np.allclose(res.tau_d[k], J.T @ (p["k"].T @ q0), rtol=1e-14, atol=1e-15)


def test_exact_delay_limits():
    """Exact delays run in simulate() and the Stepper, with every feature; the batch refuses them."""
    sc = exogen.load_scenario("hgo-do", ["interaction.delay=exact", "simulation.duration=1.0"])
    with pytest.raises(ValueError, match="simulate"):
        exogen.simulate_batch(sc, np.repeat(sc.params()[None], 2))
    st = exogen.Stepper(sc)
    assert st.step(10) == 10
    for extra in (["controller.do=momentum"], ["plant.friction_b=0.1"], ["actuator.tau_max=5.0"]):
        res = exogen.simulate(exogen.load_scenario("hgo-do", ["interaction.delay=exact", "simulation.duration=1.0",
                                                              *extra]))
        assert np.all(np.isfinite(res.state))
