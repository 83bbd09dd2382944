"""Model files (models/*.toml), every model's own namespace, and the 3-DoF scenarios (issues 8, 12)."""
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import re

import pytest

import exogen
from derive.model_file import load_model
from exogen.errors import ScenarioError
from exogen.run import main as run_main

import chain_oracle
import loop_oracle
from conftest import run_loop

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


VARIANT_FILES = [
    ("paper variant on another chain", EXO2_TEXT.replace("sign = -1 ", "sign = 1 "),
     "variants: 'paper' is eq. (2)-(3) as printed, for the paper's chain only"),
    ("unknown variant", EXO2_TEXT.replace('variants = ["lagrangian", "paper"]', 'variants = ["lagrangian", "euler"]'),
     "variants: expected a list from 'lagrangian', 'paper'"),
    ("no lagrangian", EXO2_TEXT.replace('variants = ["lagrangian", "paper"]', 'variants = ["paper"]'),
     "variants: 'lagrangian' (the derived model) is always derived"),
]


@pytest.mark.parametrize("what, text, message", VARIANT_FILES, ids=[v[0] for v in VARIANT_FILES])
def test_bad_variants_are_rejected_by_derive_with_one_line(what, text, message, tmp_path):
    models = tmp_path / "models"
    models.mkdir()
    (models / "exo2.toml").write_text(text)
    res = derive_models(models, tmp_path / "out")
    assert res.returncode == 2, res.stderr
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and message in lines[0], res.stderr
    assert not (tmp_path / "out").exists()


def test_model_files_with_and_without_variants(tmp_path):
    """exo2 lists both variants; a model file without the key gets the derived model only."""
    assert load_model(ROOT / "models" / "exo2.toml").variants == ("lagrangian", "paper")
    assert load_model(ROOT / "models" / "exo3.toml").variants == ("lagrangian",)
    path = tmp_path / "leg.toml"
    path.write_text(EXO2_TEXT.replace('variants = ["lagrangian", "paper"]', "").replace('"exo2"', '"leg"'))
    assert load_model(path).variants == ("lagrangian",)
    assert exogen.model("exo2").variants == ("lagrangian", "paper") and exogen.model("exo3").variants == ("lagrangian",)


def test_paper_variant_outside_exo2_is_an_error():
    m = exogen.model("exo3")
    with pytest.raises(ValueError, match="model 'exo3' has variants 'lagrangian', not 'paper'"):
        m.M([0.1, 0.2, 0.3], "paper")
    with pytest.raises(ValueError, match="not 'paper'"):
        m.loop_index("nominal", "paper")
    with pytest.raises(ScenarioError, match="model: 'paper': model_file 'exo3' has the variants 'lagrangian'"):
        exogen.load_scenario("exo3-nominal", ["model=paper"])
    assert exogen.model("exo2").M([0.1, 0.2], "paper")[0, 1] > 0 > exogen.model("exo2").M([0.1, 0.2])[0, 1]


def test_exo2_model_file_numbers_are_the_papers_table_1():
    """Table 1 of the paper, as printed, against the model file and the generated defaults."""
    table_1 = {"m": [3.0, 2.0], "l": [0.5, 0.4], "d": [0.25, 0.2], "I": [0.05, 0.02], "g": 9.81,
               "k": [[0.1, 0.1], [0.2, 0.2]]}
    spec = load_model(ROOT / "models" / "exo2.toml")
    assert {k: list(getattr(spec, k)) if k != "g" else spec.g for k in ("m", "l", "d", "I", "g")} == \
        {k: v for k, v in table_1.items() if k != "k"}
    assert [list(r) for r in spec.k] == table_1["k"]
    assert exogen.models.meta("exo2")["defaults"] == {**table_1, "d_perp": [0.0, 0.0]}    # on the links' lines
    p = exogen.load_scenario("nominal").params()
    for k in ("m", "l", "d", "I", "g"):
        assert np.array_equal(p["plant"][k], table_1[k]) and np.array_equal(p["ctrl"][k], table_1[k])
    assert np.array_equal(p["k"], table_1["k"])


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
    dflt = exogen.models.meta("exo3")["defaults"]
    p = exogen.model("exo3").params()
    p["k"] = 0.0
    x0 = np.array([0.6, 0.0, 0.4, 1.0, -0.3, 2.0])
    t, xs, _, _, bad = run_loop("exo3", "passive", p, x0, 1e-3, 10_000, 10, 10**9)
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
    with pytest.raises(ScenarioError, match=r"model_file: no model 'exo9'; shipped: exo2, exo3, or a model file's path"):
        exogen.load_scenario("nominal", ["model_file=exo9"])


@pytest.mark.parametrize("override, field, value", [
    ("controller.do=momentum", None, None), ("actuator.tau_max=20", "tau_max", [20.0] * 3),
    ("plant.friction_b=0.1", "friction_b", [0.1] * 3), ("plant.friction_fc=[0.1, 0.2, 0.3]", "friction_fc",
                                                         [0.1, 0.2, 0.3]),
    ("interaction.delay=exact", None, None)])
def test_exo3_accepts_every_feature(override, field, value):
    sc = exogen.load_scenario("exo3-do-full-state", [override])
    assert sc.params().dtype == exogen.model("exo3").dtype
    if field:
        assert sc.params()[field].tolist() == value
    assert sc.kernel_mode == ("do_full_state_momentum" if "momentum" in override else "do_full_state")


def mismatch_prediction(r):
    """The DO's estimate of a run with full state before t_on, predicted from its recorded x and applied tau by
    the numpy oracle (tests/chain_oracle.py) and docs/design.md section 4: tau_bar = q'' - Phi(x, u) =
    M^-1 (u - c - G) - M_c^-1 (u - c_c - G_c) (no tau_d yet: only the model's error), and tauhat' =
    alpha (tau_bar - tauhat) from tauhat(0) = 0, solved exactly over each step with tau_bar linear in it."""
    sc, p = r.scenario, r.scenario.params()
    chain = loop_oracle.chain_of(ROOT / "models" / f"{sc.model_file}.toml")          # a shipped model
    plant, ctrl = loop_oracle.bodies(chain, p["plant"]), loop_oracle.bodies(chain, p["ctrl"])
    k = r.t < sc.t_on
    bar = []
    for x, u in zip(r.x[k], r.tau[k]):
        (Mp, cp, Gp), (Mc, cc, Gc) = (chain_oracle.terms(b, x[0::2], x[1::2]) for b in (plant, ctrl))
        bar.append(np.linalg.solve(Mp, u - cp - Gp) - np.linalg.solve(Mc, u - cc - Gc))
    alpha, h = np.asarray(p["alpha"]), sc.h
    decay, est = np.exp(-alpha * h), [np.zeros(len(alpha))]
    for b0, b1 in zip(bar[:-1], bar[1:]):
        slope = (b1 - b0) / h / alpha
        est.append(b1 - slope + (est[-1] - b0 + slope) * decay)
    return r.tauhat[k], np.array(est)


def test_exo3_plant_mismatch_is_a_parameter_and_the_do_estimates_its_error():
    """A [plant] mass mismatch is a parameter (no rebuild), and its effect is the predicted one: before the
    load the DO's tauhat is the filtered model error (1e-5 of its size: the prediction's own step error is
    ~1e-6), several rad/s^2 here, where the matched model's stays at rounding."""
    sc = exogen.load_scenario("exo3-do-full-state", ["plant.m=[3.3, 2.2, 0.7]"])
    p = sc.params()
    assert list(p["plant"]["m"]) == [3.3, 2.2, 0.7] and list(p["ctrl"]["m"]) == [3.0, 2.0, 0.62]
    tauhat, predicted = mismatch_prediction(exogen.simulate(sc))
    scale = np.abs(predicted).max(axis=0)
    assert np.all(scale > 1.0), scale
    assert np.all(np.abs(tauhat - predicted).max(axis=0) <= 1e-5 * scale)
    matched, zero = mismatch_prediction(exogen.simulate(exogen.load_scenario("exo3-do-full-state")))
    assert np.abs(matched).max() < 1e-12 and np.abs(zero).max() < 1e-12


def test_run_cli_writes_a_3dof_scenario(tmp_path, capsys):
    assert run_main(["exo3-hgo-do-fb", "--out", str(tmp_path), "--quiet"]) == 0
    header = (tmp_path / "exo3-hgo-do-fb" / "trajectory.csv").read_text().splitlines()[0]
    assert {"q3", "q3dothat", "tau3_d"} <= set(header.split(","))


def test_resolved_scenario_writes_the_model_files_numbers_and_reloads_the_same(tmp_path):
    sc = exogen.load_scenario("exo3-do-full-state")
    path = tmp_path / "resolved.toml"
    path.write_text(sc.to_toml())
    again = exogen.load_scenario(path)
    assert again.data["parameters"]["m"] == [3.0, 2.0, 0.62] and len(again.data["interaction"]["k"]) == 3
    assert again.params().tobytes() == sc.params().tobytes()


@pytest.mark.parametrize("edit, says", [
    (('name = "shank"', 'name = "thigh"'), "link 2: name: 'thigh' is taken by an earlier one"),
    (('name = "knee"', 'name = "hip"'), "joint 2: name: 'hip' is taken by an earlier one"),
    (('name = "shank"', 'name = "sh\\nank"'), "link 2: name: 'sh\\nank'; allowed: a letter or digit"),
    (('name = "shank"', "name = 3"), "link 2: name: '3'; allowed"),
    (("mass = 2.0", "mass = " + "9" * 400), "link 2 (shank): mass: an integer too large for a float"),
])
def test_a_model_file_is_refused_in_one_line(tmp_path, edit, says):
    """Duplicate or malformed link and joint names, a 400-digit number (issue 33): one line, no traceback."""
    from derive.model_file import ModelFileError, load_model
    text = (ROOT / "models" / "exo2.toml").read_text()
    assert edit[0] in text
    (tmp_path / "exo2.toml").write_text(text.replace(edit[0], edit[1], 1))
    with pytest.raises(ModelFileError) as info:
        load_model(tmp_path / "exo2.toml")
    assert says in str(info.value) and "\n" not in str(info.value), str(info.value)


def test_a_model_file_must_be_a_regular_file(tmp_path):
    import os
    from derive.model_file import ModelFileError, load_model
    os.mkfifo(tmp_path / "exo2.toml")
    with pytest.raises(ModelFileError, match="not a regular file"):
        load_model(tmp_path / "exo2.toml")


def test_a_model_files_numbers_are_within_the_physical_bounds(tmp_path):
    """A mass of 1e308 (issue 33) is refused where it is written, with the bounds the runtime checks too."""
    from derive.model_file import ModelFileError, load_model
    from exogen.bounds import allowed
    text = (ROOT / "models" / "exo2.toml").read_text()
    (tmp_path / "exo2.toml").write_text(text.replace("mass = 2.0", "mass = 1e308", 1))
    with pytest.raises(ModelFileError, match=rf"link 2 \(shank\): mass: 1e\+308 is outside the physical bounds; "
                                             rf"allowed: {re.escape(allowed('m'))}"):
        load_model(tmp_path / "exo2.toml")
