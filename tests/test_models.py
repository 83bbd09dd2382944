"""Model files (models/*.toml), every model's own namespace, and the 3-DoF scenarios (issue 8)."""
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import exogen
from exogen import _chain, _core
from exogen.errors import ScenarioError
from exogen.run import main as run_main

ROOT = Path(__file__).resolve().parents[1]
EXO2_TEXT = (ROOT / "models" / "exo2.toml").read_text()


def derive_models(folder, out):
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.run([sys.executable, "-m", "derive", "--models", str(folder), "--out", str(out), "--quiet"],
                          capture_output=True, text=True, env=env, cwd=ROOT)


BAD_MODELS = [
    ("missing field", EXO2_TEXT.replace("com = 0.2\n", ""), "link 2 (shank): com: missing"),
    ("negative mass", EXO2_TEXT.replace("mass = 3.0", "mass = -3.0"), "link 1 (thigh): mass: must be a finite number > 0"),
    ("unknown joint sign", EXO2_TEXT.replace("sign = -1 ", "sign = 2 "), "joint 2 (knee): sign: 2 is not a joint sign"),
    ("zero links", EXO2_TEXT.split("# Links from")[0] + "links = []\njoints = []\n"
     "[interaction]\nlink = 'shank'\npoint = 'end'\nk = []\n", "links: zero links"),
]


@pytest.mark.parametrize("what, text, message", BAD_MODELS, ids=[b[0] for b in BAD_MODELS])
def test_bad_model_file_is_rejected_by_derive_with_one_line_naming_file_link_and_field(what, text, message,
                                                                                       tmp_path):
    models, out = tmp_path / "models", tmp_path / "out"
    models.mkdir()
    (models / "exo2.toml").write_text(text)
    res = derive_models(models, out)
    assert res.returncode == 2, res.stderr
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and f"{models / 'exo2.toml'}: {message}" in lines[0], res.stderr
    assert not out.exists()                       # nothing derived, nothing written


def test_model_file_that_is_not_the_papers_chain_cannot_be_the_full_build(tmp_path):
    models = tmp_path / "models"
    models.mkdir()
    (models / "exo2.toml").write_text(EXO2_TEXT.replace("sign = -1 ", "sign = 1 "))
    res = derive_models(models, tmp_path / "out")
    assert res.returncode == 2 and "full 2-DoF build" in res.stderr and len(res.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize("mode", ["passive", "nominal", "do_full_state", "hgo_do"])
def test_exo2_model_file_reproduces_the_full_build(mode):
    """models/exo2.toml's own namespace (exo2_) against the full build (exo_): 30 s, the same numbers."""
    sc = exogen.load_scenario("hgo-do" if mode == "hgo_do" else "do-full-state" if mode == "do_full_state"
                              else "nominal")
    p = sc.params()
    q = np.zeros((), _chain.params_dtype("exo2"))
    for name in q.dtype.names:
        q[name] = p[name]
    x0 = sc.initial_state()
    full = _core.run(mode, "lagrangian", p, x0, sc.h, sc.n_steps, 1, sc.k_on)
    own = _chain.run("exo2", mode, q, x0, sc.h, sc.n_steps, 1, sc.k_on)
    assert np.abs(full[1] - own[1]).max() <= 1e-14
    assert np.abs(full[2] - own[2]).max() <= 1e-14 * np.abs(full[2]).max()


def test_exo2_model_file_numbers_are_the_papers_table_1():
    d = _chain.CHAIN_MODELS["exo2"]["defaults"]
    nominal = exogen.load_scenario("nominal").data
    for k in ("m", "l", "d", "I", "g"):
        assert d[k] == nominal["parameters"][k]
    assert d["k"] == nominal["interaction"]["k"]


def energy_chain(x, m, l, d, I, g, signs, rest):
    """T + V of a planar chain written out here from its absolute angles (not from derive/)."""
    n = len(m)
    q, qd = x[0::2], x[1::2]
    phi = np.cumsum(np.asarray(signs) * q + np.asarray(rest))
    phid = np.cumsum(np.asarray(signs) * qd)
    joint, joint_v, T, V = np.zeros(2), np.zeros(2), 0.0, 0.0
    for i in range(n):
        axis, axis_d = np.array([np.sin(phi[i]), -np.cos(phi[i])]), np.array([np.cos(phi[i]), np.sin(phi[i])])
        com, com_v = joint + d[i] * axis, joint_v + d[i] * axis_d * phid[i]
        T += 0.5 * m[i] * com_v @ com_v + 0.5 * I[i] * phid[i] ** 2
        V += m[i] * g * com[1]
        joint, joint_v = joint + l[i] * axis, joint_v + l[i] * axis_d * phid[i]
    return T + V


def test_exo3_conserves_energy_with_zero_torque():
    """Passive 3-link chain, 10 s at h = 1 ms from a swing: relative energy drift below 1e-8."""
    info = _chain.CHAIN_MODELS["exo3"]
    dflt = info["defaults"]
    p = np.zeros((), _chain.params_dtype("exo3"))
    for k in ("m", "l", "d", "I", "g"):
        p["plant"][k] = dflt[k]
    x0 = np.array([0.6, 0.0, 0.4, 1.0, -0.3, 2.0])
    t, xs, _, _, bad = _chain.run("exo3", "passive", p, x0, 1e-3, 10_000, 10, 10**9)
    assert bad is None
    E = np.array([energy_chain(x, dflt["m"], dflt["l"], dflt["d"], dflt["I"], dflt["g"], (1, -1, 1),
                               (0, 0, np.pi / 2)) for x in xs])
    assert np.ptp(xs[:, 4]) > 0.5                      # the ankle really swings
    assert np.abs(E - E[0]).max() / abs(E[0]) < 1e-8, np.abs(E - E[0]).max() / abs(E[0])


def rmse(result, t0, t1):
    k = (result.t >= t0) & (result.t <= t1)
    return np.sqrt(np.mean(result.error[k] ** 2, axis=0))


@pytest.fixture(scope="module")
def exo3_runs():
    return {name: exogen.simulate(exogen.load_scenario(f"exo3-{name}"))
            for name in ("nominal", "do-full-state", "hgo-do-fb")}


def test_exo3_nominal_tracks_then_loses_tracking_at_t_on(exo3_runs):
    r = exo3_runs["nominal"]
    assert r.x.shape[1] == 6 and r.tau.shape[1] == 3
    before = np.abs(r.error[(r.t >= 8) & (r.t < 10)]).max(axis=0)
    after = np.abs(r.error[(r.t >= 20)]).mean(axis=0)
    assert np.all(before < 1e-8), before
    assert np.all(after > 0.05), after                 # every joint, the ankle too, is pushed off


def test_exo3_do_recovers_tracking_on_every_joint(exo3_runs):
    nominal, do = rmse(exo3_runs["nominal"], 15, 30), rmse(exo3_runs["do-full-state"], 15, 30)
    assert np.all(do * 10 < nominal), (do, nominal)
    assert np.all(np.abs(exo3_runs["do-full-state"].error[exo3_runs["do-full-state"].t >= 20]).mean(axis=0) < 0.015)


def test_exo3_hgo_fed_by_do_recovers_tracking_from_angles_only(exo3_runs):
    r = exo3_runs["hgo-do-fb"]
    assert r.xhat is not None and r.scenario.data["controller"]["hgo_uses_tauhat"]
    fb, do = rmse(r, 15, 30), rmse(exo3_runs["do-full-state"], 15, 30)
    assert np.all(fb < 2.0 * do), (fb, do)
    k = r.t >= 12
    assert np.abs(r.xhat[k, 1::2] - r.x[k, 1::2]).max() < 0.1


def test_exo3_scenario_checks_sizes_against_the_models_joints():
    with pytest.raises(ScenarioError, match=r"reference\.amp: expected a list of 3 numbers"):
        exogen.load_scenario("exo3-nominal", ["reference.amp=[0.5, 0.6]"])
    with pytest.raises(ScenarioError, match=r"parameters\.m: expected a list of 3 numbers"):
        exogen.load_scenario("nominal", ["model_file=exo3"])
    with pytest.raises(ScenarioError, match=r"model_file: 'exo9' is not allowed; allowed: 'exo2', 'exo3'"):
        exogen.load_scenario("nominal", ["model_file=exo9"])


@pytest.mark.parametrize("override", ["model=paper", "controller.rate_hz=1000", "controller.do=momentum",
                                      "actuator.tau_max=20", "plant.friction_b=0.1", "interaction.delay=exact"])
def test_exo3_rejects_what_only_the_full_build_has(override):
    with pytest.raises(ScenarioError, match="need model_file = 'exo2'"):
        exogen.load_scenario("exo3-do-full-state", [override])


def test_exo3_plant_mismatch_is_a_parameter_not_a_rebuild():
    sc = exogen.load_scenario("exo3-do-full-state", ["plant.m=[3.3, 2.2, 0.7]"])
    p = sc.params()
    assert list(p["plant"]["m"]) == [3.3, 2.2, 0.7] and list(p["ctrl"]["m"]) == [3.0, 2.0, 0.62]
    assert exogen.simulate(sc).x.shape == (30001, 6)


def test_run_cli_writes_a_3dof_scenario(tmp_path, capsys):
    assert run_main(["exo3-hgo-do-fb", "--out", str(tmp_path), "--quiet"]) == 0
    header = (tmp_path / "exo3-hgo-do-fb" / "trajectory.csv").read_text().splitlines()[0]
    assert "q3 [rad]" in header and "what3 [rad/s]" in header and "tau_d3 [N m]" in header


def test_batches_and_sweeps_say_they_run_the_full_build(tmp_path):
    sc = exogen.load_scenario("exo3-nominal")
    with pytest.raises(ValueError, match="simulate_batch runs the full 2-DoF build"):
        exogen.simulate_batch(sc, np.repeat(sc.params()[None], 2))
    with pytest.raises(ValueError, match="Stepper runs the full 2-DoF build"):
        exogen.Stepper(sc)
    spec = tmp_path / "s.toml"
    spec.write_text('base = "exo3-nominal"\nsamples = 2\n[[vary]]\nkey = "controller.alpha"\n'
                    'dist = "uniform"\nlow = 5.0\nhigh = 10.0\n')
    from exogen.sweep import load_spec
    with pytest.raises(ScenarioError, match="base: sweeps run the full 2-DoF build"):
        load_spec(spec)


def test_resolved_scenario_writes_the_model_files_numbers_and_reloads_the_same(tmp_path):
    sc = exogen.load_scenario("exo3-do-full-state")
    path = tmp_path / "resolved.toml"
    path.write_text(sc.to_toml())
    again = exogen.load_scenario(path)
    assert again.data["parameters"]["m"] == [3.0, 2.0, 0.62] and len(again.data["interaction"]["k"]) == 3
    assert again.params().tobytes() == sc.params().tobytes()
