"""Issue 30: the recorded walking cycle (kind = "gait"), the wearer's leg (Winter 2009 Table 4.1) strapped to
the links, the wearer's capability, and the gait researcher's inverse dynamics, each against an independent
formulation: the published table's fractions, the DFT of the data, kinetic and potential energy written here
in numpy, Pinocchio's rnea."""
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import exogen
from exogen.scenario import desired
from exogen.scenario import gait
from exogen.scenario import wearer
from exogen.errors import ScenarioError

SCENARIOS = Path(__file__).resolve().parents[1] / "scenarios"


def test_winter_segments_of_a_70_kg_175_m_subject():
    """Winter (2009) Table 4.1 fractions by hand: mass / M, length / H (Fig. 4.1), com / length from the
    proximal end, radius of gyration about the com / length."""
    seg = exogen.wearer_segments(70.0, 1.75)
    expected = {"thigh": (0.100 * 70, 0.245 * 1.75, 0.433, 0.323),
                "shank": (0.0465 * 70, 0.246 * 1.75, 0.433, 0.302),
                "foot": (0.0145 * 70, 0.152 * 1.75, 0.50, 0.475)}
    assert set(seg) == set(expected)
    for name, (m, L, com, rg) in expected.items():
        s = seg[name]
        assert s["mass"] == pytest.approx(m, rel=1e-12)
        assert s["length"] == pytest.approx(L, rel=1e-12)
        assert s["com"] == pytest.approx(com * L, rel=1e-12)
        assert s["inertia"] == pytest.approx(m * (rg * L) ** 2, rel=1e-12)
    # the numbers themselves, to the table's precision: 7.0 kg thigh, 0.429 m, 0.186 m, 0.1342 kg m^2
    assert (seg["thigh"]["mass"], round(seg["thigh"]["length"], 3), round(seg["thigh"]["com"], 3)) == (7.0, 0.429, 0.186)
    assert round(seg["thigh"]["inertia"], 4) == 0.1342
    assert round(seg["shank"]["mass"], 3) == 3.255 and round(seg["foot"]["mass"], 3) == 1.015


@pytest.mark.parametrize("mass, height", [(10.0, 1.75), (300.0, 1.75), (70.0, 0.5), (70.0, 2.5), (float("nan"), 1.7)])
def test_wearer_segments_refuses_out_of_range(mass, height):
    with pytest.raises(ValueError, match="mass|height"):
        exogen.wearer_segments(mass, height)


def _positions(q, l, d_w, foot_at_end):
    """Planar positions of the wearer's thigh, shank (and foot) centres of mass, exo2's convention: hip at the
    origin, phi1 = q1, phi2 = q1 - q2 from the downward vertical (docs/design.md section 1)."""
    p1, p2 = q[0], q[0] - q[1]
    knee = l[0] * np.array([np.sin(p1), -np.cos(p1)])
    pts = [d_w[0] * np.array([np.sin(p1), -np.cos(p1)]), knee + d_w[1] * np.array([np.sin(p2), -np.cos(p2)])]
    if foot_at_end:
        pts.append(knee + l[1] * np.array([np.sin(p2), -np.cos(p2)]))
    return pts


@pytest.mark.parametrize("d_perp", [(0.0, 0.0), (0.04, -0.03)])
def test_the_strapped_leg_adds_its_kinetic_and_potential_energy_on_exo2(d_perp):
    """M and G of exo2 with a 70 kg, 1.75 m wearer, less the exoskeleton's own, equal the wearer's segments'
    sum_k m_k Jv_k^T Jv_k + I_k Jw_k^T Jw_k and dV/dq of V = g sum_k m_k y_k, written here from positions (the
    foot carried at the shank's end, exogen.scenario.wearer's rule for a segment without a link); also with the links'
    centres of mass off the line (d_perp), where the merged body's centre and inertia take both components."""
    sc = exogen.load_scenario("gait", [f"parameters.d_perp={list(d_perp)}"])
    m = exogen.model("exo2")
    exo = m.params(d_perp=list(d_perp))
    seg = exogen.wearer_segments(70.0, 1.75)
    l = np.array([0.5, 0.4])
    masses = [seg["thigh"]["mass"], seg["shank"]["mass"], seg["foot"]["mass"]]
    inert = [seg["thigh"]["inertia"], seg["shank"]["inertia"], seg["foot"]["inertia"]]
    Jw = [np.array([1.0, 0.0]), np.array([1.0, -1.0]), np.array([1.0, -1.0])]
    full = sc.params()
    body = wearer.body_parameters("exo2", {k: exo["plant"][k] for k in ("m", "l", "d", "d_perp", "I")},
                                  sc.data["wearer"])
    for k, v in body.items():
        full["plant"][k] = v
    rng = np.random.default_rng(3)
    for q in rng.uniform(-1.2, 1.2, (5, 2)):
        def pos(qq):
            return _positions(qq, l, [seg["thigh"]["com"], seg["shank"]["com"]], True)
        eps = 1e-6
        Jv = [np.column_stack([(pos(q + eps * e)[k] - pos(q - eps * e)[k]) / (2 * eps) for e in np.eye(2)])
              for k in range(3)]
        M_w = sum(mk * J.T @ J + Ik * np.outer(w, w) for mk, Ik, J, w in zip(masses, inert, Jv, Jw))
        V = lambda qq: 9.81 * sum(mk * p[1] for mk, p in zip(masses, pos(qq)))   # noqa: E731
        G_w = np.array([(V(q + eps * e) - V(q - eps * e)) / (2 * eps) for e in np.eye(2)])
        np.testing.assert_allclose(m.M(q, params=full) - m.M(q, params=exo), M_w, atol=1e-7)
        np.testing.assert_allclose(m.G(q, params=full) - m.G(q, params=exo), G_w, atol=1e-6)


def test_combine_off_the_line_against_point_masses():
    """combine: two bodies, each a ring of point masses about its centre (mass, centre, inertia), merged; the
    result's mass, centre and inertia about it summed here over the points."""
    def ring(mass, c, inertia, k=8):
        r = np.sqrt(inertia / mass)
        a = 2 * np.pi * np.arange(k) / k
        return np.full(k, mass / k), np.column_stack([c[0] + r * np.cos(a), c[1] + r * np.sin(a)])
    pts = [ring(2.0, (0.2, 0.05), 0.03), ring(7.0, (0.18, 0.0), 0.13)]
    mk = np.concatenate([p[0] for p in pts])
    xy = np.vstack([p[1] for p in pts])
    com = mk @ xy / mk.sum()
    got = wearer.combine((2.0, 0.2, 0.05, 0.03), (7.0, 0.18, 0.0, 0.13))
    np.testing.assert_allclose(got[:3], [mk.sum(), *com], rtol=1e-12)
    np.testing.assert_allclose(got[3], mk @ np.sum((xy - com) ** 2, axis=1), rtol=1e-12)


def test_capability_scales_the_legs_share_in_the_plant():
    """capability c: the plant's M is the exoskeleton's plus (1 - c) the wearer's (linear in the bodies)."""
    q = np.array([0.4, 0.7])
    m = exogen.model("exo2")
    M = {c: m.M(q, params=exogen.load_scenario("gait", [f"wearer.capability={c}"]).params()) for c in (0.0, 0.3, 1.0)}
    np.testing.assert_allclose(M[1.0], m.M(q), rtol=1e-12)
    np.testing.assert_allclose(M[0.3] - M[1.0], 0.7 * (M[0.0] - M[1.0]), rtol=1e-12)
    ctrl = exogen.load_scenario("gait", ["wearer.in_model=true", "wearer.capability=0.3"]).params()
    ctrl["plant"] = ctrl["ctrl"]
    np.testing.assert_allclose(m.M(q, params=ctrl), M[0.0], rtol=1e-12)


def _pinocchio(pin, links, signs, rest):
    model = pin.Model()
    parent = 0
    for i, (mass, length, d, inertia) in enumerate(links):
        at = pin.SE3(pin.utils.rotate("z", rest[i]), np.array([0.0, -links[i - 1][1] if i else 0.0, 0.0]))
        parent = model.addJoint(parent, pin.JointModelRZ(), at, f"joint{i + 1}")
        model.appendBodyToJoint(parent, pin.Inertia(mass, np.array([0.0, -d, 0.0]), np.eye(3) * inertia),
                                pin.SE3.Identity())
    model.gravity.linear = np.array([0.0, -9.81, 0.0])
    return model


@pytest.mark.parametrize("name, signs, rest", [("exo2", (1, -1), (0.0, 0.0)), ("exo3", (1, -1, 1), (0.0, 0.0, np.pi / 2))])
def test_inverse_dynamics_against_pinocchio_rnea(name, signs, rest):
    pin = pytest.importorskip("pinocchio")
    m = exogen.model(name)
    p = m.params()["plant"]
    model = _pinocchio(pin, list(zip(p["m"], p["l"], p["d"], p["I"])), signs, rest)
    data = model.createData()
    s = np.array(signs, dtype=float)
    rng = np.random.default_rng(1)
    for _ in range(5):
        q, qd, qdd = rng.uniform(-1, 1, (3, m.n))
        tau_pin = pin.rnea(model, data, s * q, s * qd, s * qdd)
        np.testing.assert_allclose(m.inverse_dynamics(q, qd, qdd), s * tau_pin, rtol=1e-10, atol=1e-10)


def _dft_series(y, harmonics, phase):
    """The truncated DFT of evenly spaced samples y (the least-squares Fourier fit for K < N / 2) at phase."""
    F = np.fft.rfft(y) / len(y)
    k = np.arange(1, harmonics + 1)
    return (F[0].real + 2 * (F[k].real @ np.cos(2 * np.pi * np.outer(k, phase)))
            - 2 * (F[k].imag @ np.sin(2 * np.pi * np.outer(k, phase))))


def _csv():
    return np.genfromtxt(SCENARIOS / "myosuite_sample_gait_cycle.csv", delimiter=",", names=True)


#: docs/references.md's table of the fit (12 harmonics): joint -> (RMS, largest error) [deg]
FIT_DOC = {"hip": (0.59, 1.80), "knee": (0.42, 0.96), "ankle": (0.87, 2.49)}


def test_the_fitted_cycle_against_the_data_per_joint():
    """exo3-gait's compiled reference, past the blend, at the rows' times of its third cycle: the DFT series
    of the data, and at most 1 degree RMS from the data (the numbers docs/references.md prints)."""
    sc = exogen.load_scenario("exo3-gait")
    data = _csv()
    N = len(data)
    T = sc.data["reference"]["cycle_s"]
    ph = np.arange(N) / N
    ref = desired.evaluate(desired.from_scenario(sc), 2 * T + ph * T, sc.params(), sc.model_file)
    for i, (joint, col) in enumerate(gait.COLUMNS.items()):
        y = data[col]
        np.testing.assert_allclose(ref[:, i], _dft_series(y, gait.HARMONICS, ph), atol=1e-9)
        e = np.degrees(ref[:, i] - y)
        rms, top = np.sqrt(np.mean(e**2)), np.max(np.abs(e))
        assert rms <= 1.0
        assert (round(rms, 2), round(top, 2)) == FIT_DOC[joint]
    text = (Path(__file__).resolve().parents[1] / "docs" / "references.md").read_text()
    for joint, (rms, top) in FIT_DOC.items():
        assert f"| {joint} | {gait.COLUMNS[joint]} | {rms:.2f} | {top:.2f} |" in text


def test_the_blend_starts_at_the_posture_at_rest_and_joins_the_cycle():
    """q_d(0) = initial posture, qdot_d(0) = qddot_d(0) = 0; qdot_d and qddot_d are the derivatives of q_d
    (central differences) through the blend; at t = blend_s q_d is the series itself (continuous)."""
    sc = exogen.load_scenario("gait", ["initial.x=[0.2, 0.0, 0.1, 0.0]"])
    d = desired.from_scenario(sc)
    h = 1e-5
    t = np.linspace(0.0, 1.2, 241)
    f = lambda tt: desired.evaluate(d, tt, sc.params(), sc.model_file)   # noqa: E731
    r0 = f(np.array([0.0]))[0]
    np.testing.assert_allclose(r0, [0.2, 0.1, 0, 0, 0, 0], atol=1e-15)
    mid = t[1:]
    np.testing.assert_allclose((f(mid + h)[:, :2] - f(mid - h)[:, :2]) / (2 * h), f(mid)[:, 2:4], atol=2e-5)
    np.testing.assert_allclose((f(mid + h)[:, 2:4] - f(mid - h)[:, 2:4]) / (2 * h), f(mid)[:, 4:6], atol=2e-3)
    data = _csv()
    T, B = sc.data["reference"]["cycle_s"], sc.data["reference"]["blend_s"]
    series = [_dft_series(data[c], gait.HARMONICS, np.array([B / T])) for c in ("hip_flexion_l", "knee_angle_l")]
    np.testing.assert_allclose(f(np.array([B]))[0, :2], np.ravel(series), atol=1e-9)


@pytest.mark.parametrize("override, key", [
    ("wearer.capability=1.5", "wearer.capability"), ("wearer.capability=-0.1", "wearer.capability"),
    ("wearer.mass=300", "wearer.mass"), ("wearer.mass=10", "wearer.mass"), ("wearer.height=0.5", "wearer.height"),
    ("wearer.height=2.5", "wearer.height"), ("wearer.segments=[\"thigh\", \"calf\"]", "wearer.segments"),
    ("reference.cycle_s=0", "reference.cycle_s"), ("reference.blend_s=20", "reference.blend_s")])
def test_bad_input_names_the_key(override, key):
    with pytest.raises(ScenarioError, match=key.replace(".", r"\.")) as e:
        exogen.load_scenario("gait", [override])
    assert "\n" not in str(e.value)


def test_bad_input_from_the_cli_exits_2_and_writes_nothing(tmp_path):
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, "-m", "exogen.run", "gait", "--set", "wearer.capability=2", "--out", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 2
    assert "wearer.capability" in r.stderr and len(r.stderr.strip().splitlines()) == 1
    assert not out.exists()


def _run(name, *overrides):
    return exogen.simulate(exogen.load_scenario(name, list(overrides)))


def _over(result, first=3, last=10):
    T = result.scenario.data["reference"]["cycle_s"]
    return (result.t >= (first - 1) * T) & (result.t < last * T)


def test_per_cycle_metrics_against_the_run():
    """wearer.cycle_metrics: RMSE and RMS torque of cycle 4, from the run's arrays by hand."""
    r = _run("gait", "wearer.capability=0.5")
    rows = wearer.cycle_metrics(r)
    assert [row["cycle"] for row in rows] == list(range(1, 11))
    T = 1.1
    sel = (r.t >= 3 * T - 1e-12) & (r.t < 4 * T - 1e-12)
    np.testing.assert_allclose(rows[3]["rmse"], np.sqrt(np.mean(r.error[sel] ** 2, axis=0)), rtol=1e-12)
    np.testing.assert_allclose(rows[3]["tau_rms"], np.sqrt(np.mean(r.tau[sel] ** 2, axis=0)), rtol=1e-12)
    assert all(0 < a < 1 for a in rows[3]["assistance"])


def _rms(v, sel):
    return np.sqrt(np.mean(v[sel] ** 2, axis=0))


#: docs/wearer.md's table, cycles 3-10 of `gait`: capability -> (RMSE [deg], RMS exoskeleton torque [N m]) per joint
SHOWN = {0.0: ((0.259, 1.235), (89.73, 24.68)), 0.5: ((0.123, 0.589), (60.18, 15.97)),
         1.0: ((0.001, 0.003), (28.17, 6.42))}


def test_the_exoskeleton_carries_a_passive_leg_and_its_torque_falls_with_capability():
    """gait (in_model = false): RMSE and RMS torque over cycles 3-10 as docs/wearer.md prints them; the
    torque falls monotonically as capability rises from 0 to 1."""
    text = (Path(__file__).resolve().parents[1] / "docs" / "wearer.md").read_text()
    last = None
    for cap, (rmse, torque) in SHOWN.items():
        r = _run("gait", f"wearer.capability={cap}")
        sel = _over(r)
        assert tuple(np.round(np.degrees(_rms(r.error, sel)), 3)) == rmse
        tau = _rms(r.tau, sel)
        assert tuple(np.round(tau, 2)) == torque
        assert last is None or np.all(tau < last)
        last = tau
        assert (f"| {cap:.1f} | {rmse[0]:.3f}, {rmse[1]:.3f} | {torque[0]:.2f}, {torque[1]:.2f} |") in text


def test_with_the_leg_in_the_model_the_do_estimate_follows_the_wearer_torque():
    """in_model = true: the DO's torque-unit estimate M tauhat follows tau_w = c ID_w (the lumped disturbance
    is the wearer's torque and the weak foot spring); RMS error as docs/wearer.md prints it, well below tau_w."""
    for cap, (err, tw) in {0.5: ((6.39, 1.79), (30.76, 9.18)), 1.0: ((12.51, 3.48), (60.22, 17.96))}.items():
        r = _run("gait", f"wearer.capability={cap}", "wearer.in_model=true")
        sel = _over(r)
        tau_w = wearer.wearer_torque(r)
        e, w = _rms(r.tauhat_d - tau_w, sel), _rms(tau_w, sel)
        assert tuple(np.round(e, 2)) == err and tuple(np.round(w, 2)) == tw
        assert np.all(e < 0.25 * w)
        # and tau_w itself: c times Model.inverse_dynamics of the segments alone at one sample
        k = int(np.flatnonzero(sel)[100])
        qdd = (r.x[k + 1, 1::2] - r.x[k - 1, 1::2]) / (r.t[k + 1] - r.t[k - 1])
        # (tau_w takes the plant's exact acceleration; central differences are second order in h)
        np.testing.assert_allclose(tau_w[k], cap * wearer.inverse_dynamics_wearer(r.scenario, r.x[k, 0::2],
                                                                                   r.x[k, 1::2], qdd), rtol=0,
                                   atol=1e-3 * np.abs(tau_w).max())
