"""The paper's scenarios end to end: what section 6 shows, and what docs/design.md section 6-7 adds (issue 4)."""
import numpy as np
import pytest

import exogen


@pytest.fixture(scope="module")
def runs():
    return {name: exogen.simulate(exogen.load_scenario(name)) for name in exogen.available()}


def window(r, lo, hi=np.inf):
    return (r.t >= lo) & (r.t < hi)


def rmse(e):
    return np.sqrt(np.mean(e**2, axis=0))


def tau_bar(r):
    """Minv(q) tau_d: the disturbance in acceleration units the DO estimates (plant model)."""
    p, m = r.scenario.params(), exogen.model(r.scenario.model_file)
    Minv = np.linalg.inv(np.array([m.M(x[0::2], r.scenario.model, p) for x in r.x]))
    return np.einsum("nij,nj->ni", Minv, r.tau_d)


def test_bundled_scenarios():
    assert exogen.available() == ["do-full-state", "exo3-do-full-state", "exo3-hgo-do-fb", "exo3-nominal", "hgo-do",
                                  "hgo-do-fb", "nominal"]


def test_nominal_tracks_before_the_load_and_not_after(runs):
    nom, do = runs["nominal"], runs["do-full-state"]
    assert np.abs(nom.error[window(nom, 8, 10.0)]).max() < 1e-3
    ratio = rmse(nom.error[window(nom, 15)]) / rmse(do.error[window(do, 15)])
    assert np.all(ratio >= 10), ratio


def test_do_full_state_recovers_tracking(runs):
    r = runs["do-full-state"]
    t_on = r.scenario.t_on
    assert np.abs(r.error[window(r, t_on + 1.5)]).max() < 0.03
    assert np.all(np.abs(r.error[window(r, 20, 30.0001)]).mean(axis=0) < 0.015)


def test_do_obeys_theorem_1_bound(runs):
    """eq. (15): |tt(t)| <= |tt(t_on)| e^{-alpha s} + (delta/alpha)(1 - e^{-alpha s}), s = t - t_on."""
    r = runs["do-full-state"]
    k = r.scenario.k_on
    tb = tau_bar(r)
    tt = tb - r.tauhat
    s = r.t[k:] - r.t[k]
    alpha = np.array(r.scenario.data["controller"]["alpha"])
    # delta-bar: the run's own sup |d tau_bar / dt| after the step (the step itself excluded)
    delta = np.abs(np.diff(tb[k:], axis=0) / np.diff(r.t[k:])[:, None]).max(axis=0)
    decay = np.exp(-alpha * s[:, None])
    bound = np.abs(tt[k]) * decay + delta / alpha * (1 - decay)
    assert np.all(np.abs(tt[k:]) <= bound * (1 + 1e-9))
    # and the bound is not vacuous: the estimate error does fall from the step to delta/alpha
    assert np.all(np.abs(tt[k + 2000:]).max(axis=0) <= 1.05 * delta / alpha)
    assert np.all(np.abs(tt[k]) > 5 * delta / alpha)


def test_hgo_converges_then_printed_cascade_keeps_a_bias(runs):
    r, nom = runs["hgo-do"], runs["nominal"]
    theta = np.array(r.scenario.data["controller"]["theta"])
    vel_err = r.xhat[:, 1::2] - r.x[:, 1::2]
    assert np.abs(vel_err[window(r, 0.5, 10.0)]).max() < 0.05
    after = window(r, 15)
    tb = tau_bar(r)[after]
    eq = (r.xhat[:, 0::2] - r.x[:, 0::2])[after].mean(axis=0)
    ew = vel_err[after].mean(axis=0)
    for measured, predicted in ((eq, (-tb / theta**2).mean(axis=0)), (ew, (-2 * tb / theta).mean(axis=0))):
        assert np.all(np.sign(measured) == np.sign(predicted))
        assert np.all((measured / predicted > 0.5) & (measured / predicted < 2.0)), (measured, predicted)
    offset = np.abs(r.error[after]).mean(axis=0)
    assert np.all(offset >= 0.5 * np.abs(nom.error[window(nom, 15)]).mean(axis=0))


def test_hgo_fed_by_do_removes_the_offset(runs):
    fb, do = runs["hgo-do-fb"], runs["do-full-state"]
    assert np.all(rmse(fb.error[window(fb, 15)]) <= 2 * rmse(do.error[window(do, 15)]))
    assert np.abs((fb.xhat[:, 1::2] - fb.x[:, 1::2])[window(fb, 12)]).max() < 0.05


@pytest.mark.parametrize("name", ["nominal", "do-full-state", "hgo-do", "hgo-do-fb"])
@pytest.mark.parametrize("model", ["lagrangian", "paper"])
@pytest.mark.parametrize("gains", ["chen", "paper-literal"])
def test_model_variants_and_gain_sets_run(name, model, gains):
    r = exogen.simulate(exogen.load_scenario(name, [f"model={model}", f"gains={gains}"]))
    assert np.all(np.isfinite(r.state))
    # before the load every combination tracks the reference (the paper-literal slow pole needs time)
    assert np.abs(r.error[window(r, 9, 10.0)]).max() < 0.05


def test_gain_sets():
    p = exogen.load_scenario("nominal").params()
    assert np.allclose((p["kp"], p["kd"]), ([40 / 3] * 2, [5.0] * 2))
    p = exogen.load_scenario("nominal", ["gains=paper-literal"]).params()
    assert np.allclose((p["kp"], p["kd"]), ([5.0] * 2, [13.2] * 2))


def test_paper_model_variant_differs_from_lagrangian():
    a = exogen.simulate(exogen.load_scenario("nominal", ["simulation.duration=12.0"]))
    b = exogen.simulate(exogen.load_scenario("nominal", ["model=paper", "simulation.duration=12.0"]))
    assert np.abs(a.tau - b.tau).max() > 0.1


def test_plant_section_makes_a_mismatch():
    base = exogen.load_scenario("do-full-state", ["simulation.duration=5.0"])
    mism = base.replace(["plant.m=[3.6, 2.4]"])
    p = mism.params()
    assert np.allclose(p["plant"]["m"], [3.6, 2.4]) and np.allclose(p["ctrl"]["m"], [3.0, 2.0])
    assert not np.array_equal(exogen.simulate(base).x, exogen.simulate(mism).x)
