"""The paper's scenarios end to end: what section 6 shows, and what docs/design.md section 6-7 adds (issue 4).

Every number README.md prints under "What the runs show" and docs/guide.md under "Reproducing the paper" (the
metrics table) and "Beyond the paper" checked here is asserted at its printed precision, over the window the
text states (issue 13); test_printed_where_they_live checks that each stands in the document named.
"""
import re
from pathlib import Path

import numpy as np
import pytest

import exogen
from exogen.results.metrics import PAPER_TABLE_2, metrics

_CACHE = {}


def run(name, *overrides):
    """One simulate per scenario and overrides for the whole module."""
    key = (name, overrides)
    if key not in _CACHE:
        _CACHE[key] = exogen.simulate(exogen.load_scenario(name, list(overrides)))
    return _CACHE[key]


@pytest.fixture(scope="module")
def runs():
    return {name: run(name) for name in exogen.available()}


def window(r, lo, hi=np.inf):
    return (r.t >= lo) & (r.t < hi)


END = 30.0001          # "20-30 s", "15-30 s": up to and including the last sample at 30 s


def rmse(e):
    return np.sqrt(np.mean(e**2, axis=0))


def tau_bar(r):
    """Minv(q) tau_d: the disturbance in acceleration units the DO estimates (plant model)."""
    p, m = r.scenario.params(), exogen.model(r.scenario.model_file)
    Minv = np.linalg.inv(np.array([m.M(x[0::2], r.scenario.model, p) for x in r.x]))
    return np.einsum("nij,nj->ni", Minv, r.tau_d)


def assert_printed(value, printed):
    """value, rounded to printed's last digit, is printed: |value - printed| <= half a unit of that digit.

    printed is one number ("0.100", "2.6e-4", "23") or joints separated by " / " ("0.100 / 0.263").
    """
    parts = printed.split(" / ")
    values = np.atleast_1d(np.asarray(value, dtype=float))
    assert len(values) == len(parts), (value, printed)
    for v, p in zip(values, parts):
        mantissa, _, exp = p.lower().partition("e")
        decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
        half = 0.5 * 10.0 ** (int(exp or 0) - decimals)
        assert abs(v - float(p)) <= half * (1 + 1e-9), f"measured {v!r}, the docs print {p}"


@pytest.mark.parametrize("value, printed", [(0.1000291, "0.100"), (0.262566, "0.263"), (2.588e-4, "2.6e-4"),
                                            (0.0696, "0.070"), (22.48, "22"), (3.9757e-6, "4.0e-6")])
def test_assert_printed_accepts(value, printed):
    assert_printed(value, printed)


@pytest.mark.parametrize("value, printed", [(0.1006, "0.100"), (0.26, "0.263"), (2.66e-4, "2.6e-4"),
                                            (22.6, "22"), (1.7e-6, "4.0e-6")])
def test_assert_printed_rejects(value, printed):
    with pytest.raises(AssertionError):
        assert_printed(value, printed)


def test_bundled_scenarios():
    assert exogen.available() == ["do-full-state", "do-full-state-fourier", "exo3-do-full-state", "exo3-gait",
                                  "exo3-gait-table", "exo3-hgo-do-fb", "exo3-nominal", "gait", "hgo-do", "hgo-do-fb",
                                  "nominal", "solo-leg"]


# docs/guide.md's metrics table: (scenario, channel, window, IAE, ISE, RMSE), joint 1 / joint 2.
TABLE = [
    ("nominal", "tracking", "whole run", "2.10 / 5.53", "0.230 / 1.64", "0.088 / 0.234"),
    ("do-full-state", "tracking", "whole run", "0.198 / 0.542", "0.031 / 0.168", "0.032 / 0.075"),
    ("do-full-state", "tracking", "t >= t_on", "0.051 / 0.202", "2.6e-4 / 3.5e-3", "0.0036 / 0.013"),
    ("do-full-state", "disturbance", "whole run", "0.188 / 0.114", "0.021 / 0.0022", "0.026 / 0.0086"),
    ("hgo-do", "tracking", "whole run", "1.95 / 4.95", "0.204 / 1.31", "0.082 / 0.209"),
    ("hgo-do", "velocity", "whole run", "4.26 / 10.9", "0.91 / 6.19", "0.174 / 0.454"),
    ("hgo-do", "disturbance", "whole run", "2.63 / 0.81", "0.70 / 0.060", "0.152 / 0.045"),
    ("hgo-do-fb", "tracking", "t >= t_on", "0.069 / 0.273", "5.0e-4 / 6.6e-3", "0.0050 / 0.018"),
    ("hgo-do-fb", "disturbance", "whole run", "1.35 / 0.37", "4.77 / 0.22", "0.40 / 0.086"),
]


@pytest.mark.parametrize("name, channel, win, iae, ise, rms", TABLE)
def test_readme_metrics_table(name, channel, win, iae, ise, rms):
    r = run(name)
    assert r.scenario.t_on == 10.0                       # the table's "t >= 10 s"
    (m,) = [v for k, v in metrics(r).items() if k.startswith(channel)]
    ix = m[{"whole run": "whole_run", "t >= t_on": "after_t_on"}[win]]
    for key, printed in (("iae", iae), ("ise", ise), ("rmse", rms)):
        assert_printed(ix[key], printed)


def test_table_defaults_and_the_hgo_do_fb_start_up():
    """"tau_load = [0.5, 0.1] N m from t = 10 s, r_ij = 0.1 s"; "the hgo-do-fb disturbance ISE is dominated by the
    first second, while the observers converge from xhat(0) = 0"."""
    for name in ("nominal", "do-full-state", "hgo-do", "hgo-do-fb"):
        d = run(name).scenario.data
        assert d["disturbance"]["tau_load"] == [0.5, 0.1] and d["disturbance"]["t_on"] == 10.0
        assert np.array_equal(d["interaction"]["r"], [[0.1, 0.1], [0.1, 0.1]])
    r = run("hgo-do-fb")
    assert np.allclose(r.scenario.data["initial"]["xhat"], 0.0)
    e2 = (r.tau_d - r.tauhat_d) ** 2
    assert np.all(e2[window(r, 0, 1.0)].sum(axis=0) >= 0.9 * e2.sum(axis=0))


def test_paper_table_2_as_printed():
    assert PAPER_TABLE_2 == {"iae": 1.49, "ise": 0.84, "rmse": 0.20}


def test_nominal_tracks_before_the_load_and_not_after(runs):
    nom, do = runs["nominal"], runs["do-full-state"]
    assert nom.scenario.t_on == 10.0
    # "below 1e-9 rad on 8-10 s (4.0e-6 on 5-10 s)"
    assert np.abs(nom.error[window(nom, 8, 10.0)]).max() < 1e-9
    assert_printed(np.abs(nom.error[window(nom, 5, 10.0)]).max(), "4.0e-6")
    # "mean |e| over 20-30 s: 0.100 / 0.263 rad"
    assert_printed(np.abs(nom.error[window(nom, 20, END)]).mean(axis=0), "0.100 / 0.263")
    ratio = rmse(nom.error[window(nom, 15)]) / rmse(do.error[window(do, 15)])
    assert np.all(ratio >= 10), ratio


def test_do_full_state_recovers_tracking(runs):
    r = runs["do-full-state"]
    t_on = r.scenario.t_on
    # "removes it within about 1.5 s of the step"
    assert np.abs(r.error[window(r, t_on + 1.5)]).max() < 0.03
    # "mean |e| over 20-30 s: 0.0020 / 0.0087 rad"
    assert_printed(np.abs(r.error[window(r, 20, END)]).mean(axis=0), "0.0020 / 0.0087")


def test_do_obeys_theorem_1_bound(runs):
    """eq. (15): |tt(t)| <= |tt(t_on)| e^{-alpha s} + (delta/alpha)(1 - e^{-alpha s}), s = t - t_on."""
    r = runs["do-full-state"]
    k = r.scenario.k_on
    tb = tau_bar(r)
    tt = tb - r.tauhat
    s = r.t[k:] - r.t[k]
    alpha = np.array(r.scenario.data["controller"]["alpha"])
    assert np.all(alpha == 8)                                            # "on do-full-state (alpha = 8)"
    # delta-bar: the run's own sup |d tau_bar / dt| after the step (the step itself excluded)
    delta = np.abs(np.diff(tb[k:], axis=0) / np.diff(r.t[k:])[:, None]).max(axis=0)
    decay = np.exp(-alpha * s[:, None])
    bound = np.abs(tt[k]) * decay + delta / alpha * (1 - decay)
    assert np.all(np.abs(tt[k:]) <= bound * (1 + 1e-9))
    # and the bound is not vacuous: the estimate error does fall from the step to delta/alpha
    assert np.all(np.abs(tt[k + 2000:]).max(axis=0) <= 1.05 * delta / alpha)
    assert np.all(np.abs(tt[k]) > 5 * delta / alpha)
    # erratum: the printed simplification (|tt(t_on)| + delta)/alpha is violated right after the step, for
    # "the first 0.20 s (joint 1) and 0.19 s (joint 2)", and holds from then on
    above = np.abs(tt[k:]) > (np.abs(tt[k]) + delta) / alpha
    last = np.array([np.flatnonzero(above[:, j])[-1] for j in range(above.shape[1])])
    assert np.all(above[: last.min() + 1])                               # violated on the whole stretch
    assert_printed(s[last + 1], "0.20 / 0.19")


def test_hgo_converges_then_printed_cascade_keeps_a_bias(runs):
    r, nom = runs["hgo-do"], runs["nominal"]
    theta = np.array(r.scenario.data["controller"]["theta"])
    vel_err = r.xhat[:, 1::2] - r.x[:, 1::2]
    # "error under 0.02 rad/s on 0.5-10 s"
    assert np.abs(vel_err[window(r, 0.5, 10.0)]).max() < 0.02
    # "measured 0.70-0.76 of those predictions over 15-30 s"
    after = window(r, 15, END)
    tb = tau_bar(r)[after]
    eq = (r.xhat[:, 0::2] - r.x[:, 0::2])[after].mean(axis=0)
    ew = vel_err[after].mean(axis=0)
    ratios = []
    for measured, predicted in ((eq, (-tb / theta**2).mean(axis=0)), (ew, (-2 * tb / theta).mean(axis=0))):
        assert np.all(np.sign(measured) == np.sign(predicted))
        ratios.extend(measured / predicted)
    assert_printed(min(ratios), "0.70")
    assert_printed(max(ratios), "0.76")
    # "mean |e| 0.089 / 0.231 rad over 20-30 s, about as large as with no compensation at all"
    offset = np.abs(r.error[window(r, 20, END)]).mean(axis=0)
    assert_printed(offset, "0.089 / 0.231")
    assert np.all(offset >= 0.5 * np.abs(nom.error[window(nom, 20, END)]).mean(axis=0))


def test_hgo_fed_by_do_removes_the_offset(runs):
    fb, do = runs["hgo-do-fb"], runs["do-full-state"]
    assert np.all(np.array(fb.scenario.data["controller"]["theta"]) == 30)   # "at theta = 30"
    # "RMSE over 15-30 s is 0.0035 / 0.0155 rad, within 1.35x of full-state feedback with the DO (0.0026 / 0.0115)"
    rf, rd = rmse(fb.error[window(fb, 15, END)]), rmse(do.error[window(do, 15, END)])
    assert_printed(rf, "0.0035 / 0.0155")
    assert_printed(rd, "0.0026 / 0.0115")
    assert np.all(rf <= 1.35 * rd), rf / rd
    assert np.abs((fb.xhat[:, 1::2] - fb.x[:, 1::2])[window(fb, 12)]).max() < 0.05


# "Beyond the paper: robustness studies"

def delayed(name, r, delay="taylor"):
    return run(name, f"interaction.r=[[{r}, {r}], [{r}, {r}]]", f"interaction.delay={delay}")


def interaction_error(name, r):
    """max |Taylor - exact| of the interaction torque (tau_d less the load) for t >= t_on, relative to its size."""
    taylor, exact = delayed(name, r), delayed(name, r, "exact")
    load = np.array(exact.scenario.data["disturbance"]["tau_load"])
    on = exact.t >= exact.scenario.t_on
    a, b = (taylor.tau_d - load)[on], (exact.tau_d - load)[on]
    return np.abs(a - b).max() / np.abs(b).max()


def test_taylor_error_per_halving_of_r():
    # "falls 2.5-3.7x per halving of r from 0.2 to 0.025 s (nominal, do-full-state, hgo-do-fb)"
    falls = []
    for name in ("nominal", "do-full-state", "hgo-do-fb"):
        errs = np.array([interaction_error(name, r) for r in (0.2, 0.1, 0.05, 0.025)])
        falls.extend(errs[:-1] / errs[1:])
    assert_printed(min(falls), "2.5")
    assert_printed(max(falls), "3.7")


def test_taylor_breaks_down_at_long_delays():
    # "0.3 % at r = 0.1 s, 2.5 % at 0.4 s, 6 % at 0.8 s and 22 % at 1.6 s" (hgo-do-fb, t >= t_on)
    for r, printed in ((0.1, "0.3"), (0.4, "2.5"), (0.8, "6"), (1.6, "22")):
        assert_printed(100 * interaction_error("hgo-do-fb", r), printed)
    # "tracking RMSE over 15-30 s 0.0035 / 0.0155 rad either way at r = 0.1 s; at 0.4 s 0.0035 / 0.0156 (Taylor)
    # and 0.0035 / 0.0155 (exact)"
    for r, taylor, exact in ((0.1, "0.0035 / 0.0155", "0.0035 / 0.0155"), (0.4, "0.0035 / 0.0156", "0.0035 / 0.0155")):
        for delay, printed in (("taylor", taylor), ("exact", exact)):
            x = delayed("hgo-do-fb", r, delay)
            assert_printed(rmse(x.error[window(x, 15, END)]), printed)


def test_filtered_hgo_against_the_hgo():
    base = ("controller.rate_hz=1000",)
    hgo, filt = base + ("controller.observer=hgo", "controller.theta=30"), \
        base + ("controller.observer=filtered-hgo", "controller.theta=45")

    def converged(r, tol=0.05):
        e = np.abs(r.xhat[:, 1::2] - r.x[:, 1::2]).max(axis=1)
        bad = np.flatnonzero((e > tol) & (r.t < 10))
        return r.t[bad[-1] + 1] if len(bad) else 0.0

    # "converges as fast from xhat(0) = 0 (0.40 s against the HGO's 0.41 s)"
    assert_printed(converged(run("hgo-do-fb", *filt)), "0.40")
    assert_printed(converged(run("hgo-do-fb", *hgo)), "0.41")

    def lower(lo, hi):
        """Per seed and joint, how much lower (%) the filtered HGO's velocity-estimate RMSE is on [lo, hi)."""
        out = []
        for seed in (1, 2, 3, 4):
            noise = ("sensor.noise_std_rad=0.001", f"sensor.seed={seed}")
            h, f = run("hgo-do-fb", *hgo, *noise), run("hgo-do-fb", *filt, *noise)
            v = [rmse((x.xhat[:, 1::2] - x.x[:, 1::2])[window(x, lo, hi)]) for x in (h, f)]
            out.extend(100 * (1 - v[1] / v[0]))
        return np.array(out)

    # "3-7 % lower velocity-estimate RMSE on 2-10 s ... over 2-30 s up to 2 % higher"
    on = lower(2, 10.0)
    assert_printed(on.min(), "3")
    assert_printed(on.max(), "7")
    whole = lower(2, END)
    assert_printed(-whole.min(), "2")


def test_momentum_do():
    def dist_rmse(x, lo):
        return rmse((x.tau_d - x.tauhat_d)[window(x, lo)])

    falls = {10: [], 11: []}
    for name in ("do-full-state", "hgo-do-fb"):
        do, mom = run(name), run(name, "controller.do=momentum")
        assert do.scenario.t_on == 10.0
        for lo in falls:
            falls[lo].extend(100 * (1 - dist_rmse(mom, lo) / dist_rmse(do, lo)))
    # "falls by 24-43 % for t >= 11 s, but only by 0.3-7.5 % over t >= t_on"
    assert_printed(min(falls[11]), "24")
    assert_printed(max(falls[11]), "43")
    assert_printed(min(falls[10]), "0.3")
    assert_printed(max(falls[10]), "7.5")
    # "the tracking RMSE over 15-30 s from 0.0026 / 0.0115 to 0.00074 / 0.0033 rad (full state)"
    do, mom = run("do-full-state"), run("do-full-state", "controller.do=momentum")
    assert_printed(rmse(do.error[window(do, 15, END)]), "0.0026 / 0.0115")
    assert_printed(rmse(mom.error[window(mom, 15, END)]), "0.00074 / 0.0033")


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


# docs/guide.md's table of the 3-DoF scenarios: tracking RMSE over 15-30 s, hip / knee / ankle.
EXO3 = [("exo3-nominal", "0.090 / 0.219 / 0.321"), ("exo3-do-full-state", "0.0032 / 0.0111 / 0.0079"),
        ("exo3-hgo-do-fb", "0.0043 / 0.0150 / 0.0106")]


@pytest.mark.parametrize("name, printed", EXO3)
def test_exo3_tracking_table(name, printed):
    r = run(name)
    assert r.scenario.model_file == "exo3" and r.scenario.t_on == 10.0
    assert_printed(rmse(r.error[window(r, 15, END)]), printed)


# Where each number asserted above is printed: the phrase as the document words it (white space and bold folded).
PRINTED = {
    "README.md": [
        "below 1e-9 rad on 8-10 s (max |e| 4.0e-6 rad on 5-10 s)", "mean |e| over 20-30 s: 0.100 / 0.263 rad",
        "within about 1.5 s of the step (mean |e| over 20-30 s: 0.0020 / 0.0087 rad)",
        "fails for the first 0.20 / 0.19 s after the step", "0.70-0.76 of the predicted bias over 15-30 s",
        "mean |e| 0.089 / 0.231 rad over 20-30 s", "(theta = 30): tracking RMSE over 15-30 s is 0.0035 / 0.0155 rad",
        "within 1.35x of full-state feedback with the DO (0.0026 / 0.0115)",
        "tau_load = [0.5, 0.1] N m from t = 10 s", "r_ij = 0.1 s",
        "IAE 1.49, ISE 0.84, RMSE 0.20; exogen measures 2.63 / 0.81, 0.70 / 0.060 and 0.152 / 0.045"],
    "docs/guide.md": [
        *(f"| {iae} | {ise} | {rms} |" for *_, iae, ise, rms in TABLE), "| 1.49 | 0.84 | 0.20 |",
        *(f"| {printed} |" for _, printed in EXO3),
        "tau_load = [0.5, 0.1] N m from t = 10 s and r_ij = 0.1 s",
        "falls 2.5-3.7x per halving of r from 0.2 to 0.025 s (nominal, do-full-state, hgo-do-fb)",
        "0.3 % at r = 0.1 s, 2.5 % at 0.4 s, 6 % at 0.8 s and 22 % at 1.6 s",
        "RMSE over 15-30 s is 0.0035 / 0.0155 rad either way at r = 0.1 s, and at 0.4 s 0.0035 / 0.0156 with the "
        "Taylor form against 0.0035 / 0.0155 exact",
        "the filtered HGO at theta = 45 converges from xhat(0) = 0 to within 0.05 rad/s by 0.40 s, the HGO at "
        "theta = 30 by 0.41 s", "is 3-7 % lower over 2-10 s", "it is up to 2 % higher",
        "falls by 24-43 % over t >= 11 s, but only by 0.3-7.5 % over t >= t_on = 10 s",
        "from 0.0026 / 0.0115 to 0.00074 / 0.0033 rad"],
}


@pytest.mark.parametrize("doc", sorted(PRINTED))
def test_printed_where_they_live(doc):
    text = re.sub(r"\s+", " ", (Path(__file__).resolve().parents[1] / doc).read_text(encoding="utf-8"))
    text = text.replace("**", "")
    missing = [phrase for phrase in PRINTED[doc] if phrase not in text]
    assert not missing, f"{doc} no longer prints: {missing}"
