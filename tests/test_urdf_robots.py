"""Published robots through `exogen-urdf` (issue 29, docs/urdf.md): imported with joints locked, loaded with
exogen.model(PATH), and checked against Pinocchio's reduced model of the same URDF.

The URDFs are example-robot-data's (tests/data/urdf/NOTICE.md, scenarios/robots/NOTICE.md): Solo-12's front-left leg (FL_HAA locked),
the SolidWorks double pendulum (centres of mass off the links' lines; TIP is the last moving link), a UR5
cut to its three parallel axes (shoulder pan and two wrist joints locked at non-zero positions) and its
wrist joints held off the chain, and Romeo's left leg (hip yaw, hip roll and ankle roll locked). Pinocchio
(`pin`, the test extra) is the independent rigid-body library: `buildReducedModel` with every joint but
the model's locked at the same positions, the same gravity; M (crba), c (rnea(q, v, 0) - rnea(q, 0, 0))
and G at random states, to 1e-12 of each quantity's largest entry.
"""
import tomllib
from pathlib import Path

import numpy as np
import pytest

import exogen
from exogen.results.metrics import metrics
from derive.urdf import main
from test_scenarios import assert_printed
from test_urdf import worst_relative

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "tests" / "data" / "urdf"
ROBOTS_DIR = ROOT / "scenarios" / "robots"       # the shipped robot (Solo-12) and the model file it imports to
STATES = 40

#: name: (URDF, --chain, --lock options, the model's joints, --allow-lateral)
ROBOTS = {
    "sololeg": (ROBOTS_DIR / "solo12.urdf", "base_link:FL_FOOT", ["FL_HAA"], ["FL_HFE", "FL_KFE"]),
    "pendulum": ("double_pendulum.urdf", "base_link:link2", [], ["joint1", "joint2"]),
    "urarm": ("ur5_robot.urdf", "world:ee_link", ["shoulder_pan_joint=0.4", "wrist_2_joint=0.7",
                                                   "wrist_3_joint=-0.3"],
              ["shoulder_lift_joint", "elbow_joint", "wrist_1_joint"]),
    "romeoleg": ("romeo_small.urdf", "base_link:l_sole", ["LHipYaw=0.25", "LHipRoll", "LAnkleRoll=0.1"],
                 ["LHipPitch", "LKneePitch", "LAnklePitch"]),
}


def import_robot(name, out, *extra):
    urdf, chain, locks, _ = ROBOTS[name]
    args = [str(DATA / urdf), "--chain", chain, "--name", name, "--out", str(out), "--allow-lateral"]
    for lock in locks:
        args += ["--lock", lock]
    return main(args + list(extra)), out / f"{name}.toml"


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """{name: (model file text, exogen.model of it)}: each robot imported and compiled once (EXOGEN_CACHE in a
    temporary folder)."""
    folder = tmp_path_factory.mktemp("robots")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("EXOGEN_CACHE", str(folder / "cache"))
        out = {}
        for name in ROBOTS:
            status, path = import_robot(name, folder / "models")
            assert status == 0
            out[name] = (path.read_text(), exogen.model(path))
        yield out


def pinocchio_reduced(name):
    """Pinocchio's model of the whole URDF with every joint but the model's locked: the --lock positions,
    0 elsewhere (a continuous joint's neutral); the model's joint indices in it."""
    pin = pytest.importorskip("pinocchio")
    urdf, _, locks, joints = ROBOTS[name]
    full = pin.buildModelFromUrdf(str(DATA / urdf))
    q_ref = pin.neutral(full)
    for lock in locks:
        joint, _, position = lock.partition("=")
        q_ref[full.idx_qs[full.getJointId(joint)]] = float(position or 0.0)
    keep = set(joints)
    locked = [full.getJointId(j) for j in full.names[1:] if j not in keep]
    reduced = pin.buildReducedModel(full, locked, q_ref)
    assert reduced.nq == reduced.nv == len(joints)
    return pin, reduced, [reduced.idx_qs[reduced.getJointId(j)] for j in joints]


def worst_against_pinocchio(name, model, seed):
    """Worst relative difference of model's M, c, G against Pinocchio's reduced model at STATES states."""
    pin, pm, order = pinocchio_reduced(name)
    assert np.allclose(pm.gravity.linear, [0.0, 0.0, -9.81])            # --gravity's default, the same g
    return worst_relative(pin, pm, order, lambda q, v: (model.M(q), model.c(q, v), model.G(q)), seed, STATES)


@pytest.mark.parametrize("name", list(ROBOTS))
def test_imported_robot_matches_pinocchios_reduced_model(built, name):
    text, model = built[name]
    assert model.joints == tuple(ROBOTS[name][3])
    worst = worst_against_pinocchio(name, model, seed=len(name))
    print(f"{name} vs Pinocchio's reduced model, worst relative difference over {STATES} states: {worst}")
    assert max(worst.values()) < 1e-12, worst


def test_the_check_is_not_vacuous(built):
    """Dropping the across offset of the double pendulum's first link (2.2e-6 m) fails the comparison."""
    _, model = built["pendulum"]
    p = model.params()
    assert p["plant"]["d_perp"][0] != 0
    p["plant"]["d_perp"][0] = 0.0
    pin, pm, order = pinocchio_reduced("pendulum")
    data = pm.createData()
    q = np.array([0.3, -0.4])
    G = pin.computeGeneralizedGravity(pm, data, q[np.argsort(order)]).copy()[order]
    assert np.abs(model.G(q) - G).max() / np.abs(G).max() < 1e-12
    assert np.abs(model.G(q, params=p) - G).max() / np.abs(G).max() > 1e-6


def test_the_written_files_say_what_was_held(built):
    """Locked joints with their positions, the off-chain joints held at 0, and the end point, in the comment."""
    solo = built["sololeg"][0]
    assert "# Locked (held rigid, bodies merged): FL_HAA = 0.0." in solo
    ur = built["urarm"][0]
    assert "shoulder_pan_joint = 0.4, wrist_2_joint = 0.7, wrist_3_joint = -0.3" in ur
    pendulum = tomllib.loads(built["pendulum"][0])
    assert "# The last link's end is its centre of mass" in built["pendulum"][0]
    last = pendulum["links"][-1]
    assert last["com"] == last["length"]                                  # on the line, at the end
    assert isinstance(pendulum["links"][0]["com"], list)                  # 2.2e-6 m across: kept
    assert abs(pendulum["links"][0]["com"][1] + 2.1727e-6) < 1e-12


def test_wrist_joints_off_the_chain_are_held_at_zero_and_listed(tmp_path):
    """TIP = wrist_1_link: wrist_2 and wrist_3 hang off the chain from a moving body, held at 0, merged: the
    same numbers as the chain to ee_link with both locked at 0 (TIP then at wrist_3's frame, so compare the
    bodies, not the last length)."""
    args = [str(DATA / "ur5_robot.urdf"), "--allow-lateral", "--lock", "shoulder_pan_joint", "--out", str(tmp_path)]
    assert main(args + ["--chain", "world:wrist_1_link", "--name", "held"]) == 0
    assert main(args + ["--chain", "world:wrist_3_link", "--name", "locked", "--lock", "wrist_2_joint",
                        "--lock", "wrist_3_joint"]) == 0
    held_text = (tmp_path / "held.toml").read_text()
    assert "# Off the chain, held at 0 and merged: wrist_2_joint, wrist_3_joint." in held_text
    held, locked = (tomllib.loads((tmp_path / f"{n}.toml").read_text()) for n in ("held", "locked"))
    for a, b in zip(held["links"], locked["links"]):
        assert a["mass"] == pytest.approx(b["mass"], rel=1e-14)
        assert a["inertia"] == pytest.approx(b["inertia"], rel=1e-12)
    assert held["links"][-1]["mass"] == pytest.approx(1.219 + 1.219 + 0.1879, rel=1e-14)


def test_the_shipped_solo_leg_is_what_exogen_urdf_writes(tmp_path):
    """scenarios/robots/sololeg.toml is the importer's output for the shipped URDF, byte for byte (docs/urdf.md's
    first command), so the scenario solo-leg runs the robot that test_imported_robot_matches_... checks."""
    status, path = import_robot("sololeg", tmp_path)
    assert status == 0
    assert path.read_bytes() == (ROBOTS_DIR / "sololeg.toml").read_bytes()


def _printed(text, label):
    """What docs/urdf.md prints on the line that starts with label: "joint 1 / joint 2"."""
    line = next(row for row in text.splitlines() if row.strip().lstrip("- ").startswith(label))
    return line.split(":", 1)[1].strip()


def test_solo_leg_scenario_tracks_as_docs_urdf_prints():
    """The shipped scenario (hgo-do, the HGO fed by the DO estimate) on the imported leg: after the load step,
    tracking RMSE per joint and the DO's RMSE (metrics.json's), at the precision docs/urdf.md prints them."""
    r = exogen.simulate(exogen.load_scenario("solo-leg"))
    assert exogen.model(r.scenario.model_file).joints == ("FL_HFE", "FL_KFE")
    m = metrics(r)
    text = (ROOT / "docs" / "urdf.md").read_text()
    for label, channel in (("tracking RMSE", "tracking"), ("disturbance RMSE", "disturbance_estimate")):
        assert_printed(m[channel]["after_t_on"]["rmse"], _printed(text, label))
    assert np.all(np.array(m["tracking"]["after_t_on"]["rmse"]) < 0.005)     # the leg follows to a few mrad
