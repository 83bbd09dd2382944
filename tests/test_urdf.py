"""URDF import (issue 15, docs/urdf.md): `python -m derive.urdf` against the shipped models and Pinocchio.

The URDFs are written here from the model files' numbers with the geometry
of docs/design.md section 1 (x forward, z up, links hanging along -z),
independently of derive/urdf.py. Pinocchio (`pin`, in the test extra) is the
independent rigid-body library the compiled M, c, G are compared with.
"""
import math
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

import exogen
from derive.model_file import load_model
from derive.urdf import main

ROOT = Path(__file__).resolve().parents[1]
EXO3 = tomllib.loads((ROOT / "models" / "exo3.toml").read_text())
STATES = 50
EXO3_JOINTS = [j["name"] for j in EXO3["joints"]]


def fmt(v):
    return " ".join(repr(float(x)) for x in v)


def link_xml(name, mass=None, xyz=(0, 0, 0), rpy=(0, 0, 0), inertia=(0, 0, 0, 0, 0, 0)):
    """A <link>; with mass, its <inertial> (inertia: ixx ixy ixz iyy iyz izz in the inertial frame)."""
    if mass is None:
        return f'<link name="{name}"/>'
    i = dict(zip(("ixx", "ixy", "ixz", "iyy", "iyz", "izz"), inertia))
    return (f'<link name="{name}"><inertial><origin xyz="{fmt(xyz)}" rpy="{fmt(rpy)}"/><mass value="{mass!r}"/>'
            f'<inertia {" ".join(f"{k}={chr(34)}{v!r}{chr(34)}" for k, v in i.items())}/></inertial></link>')


def joint_xml(name, kind, parent, child, xyz=(0, 0, 0), rpy=(0, 0, 0), axis=None, extra=""):
    ax = "" if axis is None else f'<axis xyz="{fmt(axis)}"/>'
    limit = '<limit effort="100" velocity="10" lower="-6" upper="6"/>' if kind in ("revolute", "prismatic") else ""
    return (f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{fmt(xyz)}" rpy="{fmt(rpy)}"/>{ax}{limit}{extra}</joint>')


def robot(parts, name="robot"):
    return '<?xml version="1.0"?>\n<robot name="%s">\n  %s\n</robot>\n' % (name, "\n  ".join(parts))


def swap(text, old, new):
    """text with old (which must be there) replaced by new."""
    assert old in text, old
    return text.replace(old, new, 1)


def chain_urdf(model, d_perp=None):
    """A model file's chain as URDF: link i's frame pitched by its rest angle so that the link runs along its
    own -z; joint axis (0, -sign, 0) (a positive angle about -y swings a hanging link forward, +x); the tip
    frame `tip` fixed at the last link's end; link i's centre of mass at (d_perp[i], 0, -com) in its frame
    (x: the across direction e'(phi) of a link at angle phi; d_perp default 0)."""
    parts, parent, before = [link_xml("base")], "base", 0.0
    across = [0.0] * len(model["links"]) if d_perp is None else d_perp
    for i, (link, joint) in enumerate(zip(model["links"], model["joints"])):
        I = link["inertia"]
        parts.append(link_xml(link["name"], link["mass"], (across[i], 0, -link["com"]), (0, 0, 0),
                              (1.2 * I, 0.1 * I, 0.05 * I, I, 0.05 * I, 0.4 * I)))
        rest = math.radians(joint.get("rest_deg", 0))
        parts.append(joint_xml(joint["name"], "revolute", parent, link["name"], (0, 0, -before), (0, -rest, 0),
                               (0, -joint["sign"], 0)))
        parent, before = link["name"], link["length"]
    parts += [link_xml("tip"), joint_xml("tip_frame", "fixed", parent, "tip", (0, 0, -before))]
    return robot(parts, model["name"])


def two_link_urdf(lateral=0.0, com_off=0.0):
    """A different 2-link leg with exo2's structure: a yawed, offset mount, joint frames rolled so the axes
    are the links' local z, a rotated inertial frame with a full tensor, a motor fixed to the thigh (merged),
    the shank's frame turned about the axis; `lateral` moves the knee and the shank's centre of mass along
    the axes, `com_off` moves the shank's centre of mass off its line."""
    half = math.pi / 2
    parts = [link_xml("world"), link_xml("pelvis", 8.0, (0.02, 0.01, 0.05), (0, 0, 0), (0.1, 0, 0, 0.1, 0, 0.1)),
             joint_xml("mount", "fixed", "world", "pelvis", (0.1, -0.2, 1.0), (0, 0, 0.3)),
             link_xml("thigh", 4.2, (0, -0.21, 0), (0.2, -0.4, 0.7), (0.07, 0.004, -0.003, 0.06, 0.002, 0.05)),
             joint_xml("hip", "revolute", "pelvis", "thigh", (0.05, 0.08, -0.1), (half, 0, 0), (0, 0, 1)),
             link_xml("motor", 0.4, (0, 0, 0), (0, 0, 0), (0.001, 0, 0, 0.002, 0, 0.003)),
             joint_xml("motor_mount", "fixed", "thigh", "motor", (0, -0.12, 0)),
             link_xml("shank", 2.6, (-0.19, com_off, lateral), (0, 0, 0), (0.03, 0.001, 0, 0.035, 0, 0.025)),
             joint_xml("knee", "revolute", "thigh", "shank", (0, -0.45, lateral), (0, 0, half), (0, 0, -1)),
             link_xml("heel"),
             joint_xml("ankle_frame", "fixed", "shank", "heel", (-0.42, 0, 0))]
    return robot(parts, "leg2")


def two_link_expected():
    """The 2-link leg's model numbers by hand: mass, com and inertia (about the axis, local z) of thigh + motor."""
    m1, d1, I1 = 4.2, 0.21, None
    R = rpy(0.2, -0.4, 0.7)
    I_thigh = (R @ np.array([[0.07, 0.004, -0.003], [0.004, 0.06, 0.002], [-0.003, 0.002, 0.05]]) @ R.T)[2, 2]
    m = m1 + 0.4
    d = (m1 * d1 + 0.4 * 0.12) / m
    I1 = I_thigh + m1 * (d1 - d) ** 2 + 0.003 + 0.4 * (0.12 - d) ** 2
    return {"m": [m, 2.6], "l": [0.45, 0.42], "d": [d, 0.19], "I": [I1, 0.025], "g": 9.81}


def rpy(r, p, y):
    cx, sx, cy, sy, cz, sz = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    Rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    Ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    Rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def run_import(tmp_path, text, *args, chain="base:tip", name="imported"):
    """(exit status, stderr, out folder) of one import into tmp_path/out."""
    src = tmp_path / "robot.urdf"
    src.write_text(text)
    out = tmp_path / "out"
    status = main([str(src), "--chain", chain, "--name", name, "--out", str(out), *args])
    return status, out


def imported(tmp_path, text, *args, chain="base:tip", name="imported"):
    status, out = run_import(tmp_path, text, *args, chain=chain, name=name)
    assert status == 0
    return tomllib.loads((out / f"{name}.toml").read_text()), out / f"{name}.toml"


def links_of(doc):
    return {k: [link[f] for link in doc["links"]] for k, f in
            (("m", "mass"), ("l", "length"), ("d", "com"), ("I", "inertia"))} | {"g": doc["g"]}


# ---------------------------------------------------------------------------- the shipped models

def test_exo3_urdf_imports_to_the_shipped_exo3_numbers_and_structure(tmp_path):
    doc, path = imported(tmp_path, chain_urdf(EXO3), "--contact", "foot:com", name="exo3")
    assert doc["g"] == EXO3["g"]
    for got, want in zip(doc["links"], EXO3["links"]):
        assert got["name"] == want["name"]
        for f in ("mass", "length", "com", "inertia"):
            assert got[f] == pytest.approx(want[f], rel=1e-14, abs=0), (want["name"], f)
    for got, want in zip(doc["joints"], EXO3["joints"]):
        assert (got["name"], got["sign"]) == (want["name"], want["sign"])
        assert got["rest_deg"] == pytest.approx(want.get("rest_deg", 0), abs=1e-12)
    assert load_model(path).chain == load_model(ROOT / "models" / "exo3.toml").chain


def mounted(text, rpy_):
    """The URDF hung from a new root `world` by a fixed joint rotated by rpy_."""
    return swap(text, '<link name="base"/>', link_xml("world") + link_xml("base")
                + joint_xml("mount", "fixed", "world", "base", (0.3, -0.1, 0.2), rpy_))


def test_gravity_in_a_rotated_root_frame(tmp_path):
    """A root frame with y up (the chain's base rolled by -90 deg): --gravity 0,-9.81,0 gives exo3 again."""
    (tmp_path / "a").mkdir(), (tmp_path / "b").mkdir()
    doc, _ = imported(tmp_path / "a", chain_urdf(EXO3))
    rolled, _ = imported(tmp_path / "b", mounted(chain_urdf(EXO3), (-math.pi / 2, 0, 0)), "--gravity", "0,-9.81,0",
                         chain="world:tip")
    assert links_of(rolled) == pytest.approx(links_of(doc), rel=1e-14)
    assert [j["sign"] for j in rolled["joints"]] == [1, -1, 1]
    assert [j["rest_deg"] for j in rolled["joints"]] == [0, 0, 90]


def test_a_continuous_joint_imports_as_its_revolute_twin(tmp_path):
    text = chain_urdf(EXO3)
    twin = text.replace('type="revolute"', 'type="continuous"', 1)
    assert twin != text
    (tmp_path / "a").mkdir(), (tmp_path / "b").mkdir()
    assert imported(tmp_path / "a", text)[0] == imported(tmp_path / "b", twin)[0]


# ---------------------------------------------------------------------------- against Pinocchio

def compiled(model, numbers):
    """(q, v) -> (M, c, G) of a compiled model with the imported numbers."""
    return lambda q, v: (model.M(q, **numbers), model.c(q, v, **numbers), model.G(q, **numbers))


def pinocchio_worst(urdf_text, ours, joints, g, seed, down=(0.0, 0.0, -1.0)):
    """Worst relative difference of ours(q, v) = (M, c, G) against Pinocchio's model of urdf_text (worst_relative)."""
    pin = pytest.importorskip("pinocchio")
    pm = pin.buildModelFromXML(urdf_text)
    assert pm.nq == pm.nv == len(joints)
    pm.gravity.linear = g * np.array(down)                            # the model's gravity, in the root's frame
    order = [pm.idx_qs[pm.getJointId(j)] for j in joints]            # Pinocchio's index of each model joint
    return worst_relative(pin, pm, order, ours, seed)


def worst_relative(pin, pm, order, ours, seed, states=STATES):
    """Worst relative difference (to each quantity's largest entry) of ours(q, v) = (M, c, G) against
    Pinocchio's crba, rnea(q, v, 0) - rnea(q, 0, 0) and computeGeneralizedGravity of pm at random states;
    order: Pinocchio's index of each of our joints."""
    data, n = pm.createData(), len(order)
    rng = np.random.default_rng(seed)
    worst = {"M": 0.0, "c": 0.0, "G": 0.0}
    zero = np.zeros(n)
    for _ in range(states):
        q, v = rng.uniform(-math.pi, math.pi, n), rng.uniform(-5, 5, n)
        qp, vp = np.empty(n), np.empty(n)
        qp[order], vp[order] = q, v                                   # the same angles: no sign, no offset
        M = pin.crba(pm, data, qp).copy()
        M = np.triu(M) + np.triu(M, 1).T
        c = pin.rnea(pm, data, qp, vp, zero) - pin.rnea(pm, data, qp, zero, zero)
        G = pin.computeGeneralizedGravity(pm, data, qp).copy()
        theirs = {"M": M[np.ix_(order, order)], "c": c[order], "G": G[order]}
        for k, mine in zip(worst, ours(q, v)):
            mine = np.asarray(mine, dtype=float).reshape(theirs[k].shape)
            worst[k] = max(worst[k], float(np.abs(mine - theirs[k]).max() / np.abs(theirs[k]).max()))
    return worst


def test_exo3_compiled_model_matches_pinocchio_on_its_urdf(tmp_path):
    pytest.importorskip("pinocchio")
    text = chain_urdf(EXO3)
    doc, _ = imported(tmp_path, text, name="exo3")
    worst = pinocchio_worst(text, compiled(exogen.model("exo3"), links_of(doc)), EXO3_JOINTS, 9.81, seed=3)
    print(f"exo3 vs Pinocchio, worst relative difference over {STATES} states: {worst}")
    assert max(worst.values()) < 1e-12, worst


@pytest.mark.parametrize("lateral", [0.0, 0.07])
def test_a_different_two_link_urdf_matches_exo2_compiled_and_pinocchio(tmp_path, lateral):
    pytest.importorskip("pinocchio")
    text = two_link_urdf(lateral)
    flags = ("--allow-lateral",) if lateral else ()
    doc, path = imported(tmp_path, text, *flags, chain="world:heel", name="leg")
    numbers = links_of(doc)
    for k, want in two_link_expected().items():
        assert numbers[k] == pytest.approx(want, rel=1e-13), k
    assert [j["sign"] for j in doc["joints"]] == [1, -1] and [j["rest_deg"] for j in doc["joints"]] == [0, 0]
    assert load_model(path).chain == load_model(ROOT / "models" / "exo2.toml").chain
    worst = pinocchio_worst(text, compiled(exogen.model("exo2"), numbers), ["hip", "knee"], numbers["g"], seed=2)
    print(f"2-link (lateral {lateral} m) vs Pinocchio, worst relative difference over {STATES} states: {worst}")
    assert max(worst.values()) < 1e-12, worst


def test_rotated_root_matches_pinocchio_with_its_gravity(tmp_path):
    pytest.importorskip("pinocchio")
    text = mounted(chain_urdf(EXO3), (-math.pi / 2, 0, 0))
    doc, _ = imported(tmp_path, text, "--gravity", "0,-9.81,0", chain="world:tip")
    worst = pinocchio_worst(text, compiled(exogen.model("exo3"), links_of(doc)), EXO3_JOINTS, 9.81, seed=4,
                            down=(0.0, -1.0, 0.0))
    print(f"exo3 under a rolled root vs Pinocchio, worst relative difference over {STATES} states: {worst}")
    assert max(worst.values()) < 1e-12, worst


def test_pinocchio_check_can_fail(tmp_path):
    """The comparison is not vacuous: a 1e-9 change of one imported number shows against Pinocchio."""
    pytest.importorskip("pinocchio")
    text = chain_urdf(EXO3)
    doc, _ = imported(tmp_path, text, name="exo3")
    numbers = links_of(doc)
    numbers["d"] = [numbers["d"][0], numbers["d"][1] * (1 + 1e-9), numbers["d"][2]]
    worst = pinocchio_worst(text, compiled(exogen.model("exo3"), numbers), EXO3_JOINTS, 9.81, seed=3)
    assert max(worst.values()) > 1e-11


# ---------------------------------------------------------------------------- hostile and unsupported URDFs

E3 = chain_urdf(EXO3)
KNEE = E3[E3.index('<joint name="knee"'):E3.index("</joint>", E3.index('<joint name="knee"')) + 8]
SHANK = E3[E3.index('<link name="shank"'):E3.index("</link>", E3.index('<link name="shank"')) + 7]
LAUGHS = ('<?xml version="1.0"?>\n<!DOCTYPE robot [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;">]>\n'
          '<robot name="r"><link name="&b;"/></robot>\n')


BAD = [
    ("entity expansion", LAUGHS, (), "base:tip", "DTD or entity"),
    ("external entity", swap(E3, '<robot', '<!DOCTYPE robot [<!ENTITY x SYSTEM "file:///etc/passwd">]>\n<robot'),
     (), "base:tip", "DTD or entity"),
    ("not XML", "<robot><link name='a'></robot>", (), "base:tip", "not valid XML"),
    ("not a robot", '<?xml version="1.0"?><sdf/>', (), "base:tip", "top element is <sdf>; allowed: <robot>"),
    ("axes not parallel", swap(E3, KNEE, swap(KNEE, '<axis xyz="0.0 1.0 0.0"/>', '<axis xyz="1 1 0"/>')),
     (), "base:tip", "joint 'knee': axis"),
    ("origin out of the plane", swap(E3, KNEE, swap(KNEE, 'xyz="0.0 0.0 -0.5"', 'xyz="0.0 0.05 -0.5"')),
     (), "base:tip", "joint 'knee': origin: 0.05 m off the chain's plane"),
    ("prismatic joint", swap(E3, KNEE, swap(KNEE, 'type="revolute"', 'type="prismatic"')), (), "base:tip",
     "joint 'knee': a moving prismatic joint is not supported yet; allowed: revolute and continuous joints, or "
     "hold it with --lock knee"),
    ("lock off the chain", E3, ("--lock", "elbow"), "base:tip",
     "--lock elbow: not a revolute, continuous or prismatic joint of the chain base:tip"),
    ("lock outside the limits", E3, ("--lock", "knee=7"), "base:tip",
     "--lock knee=7: outside the joint's limits [-6, 6]"),
    ("lock position not a number", E3, ("--lock", "knee=1_0"), "base:tip",
     "--lock 'knee=1_0'; allowed: JOINT or JOINT=POSITION"),
    ("everything locked", E3, ("--lock", "hip", "--lock", "knee", "--lock", "ankle"), "base:tip",
     "no moving joint between them (locked: hip, knee, ankle)"),
    ("a number with an underscore", swap(E3, SHANK, swap(SHANK, 'mass value="2.0"', 'mass value="2_0"')), (),
     "base:tip", "link 'shank' <mass>: value='2_0'; allowed: 1 finite number"),
    ("inf as a number", swap(E3, KNEE, swap(KNEE, 'xyz="0.0 0.0 -0.5"', 'xyz="0.0 0.0 -inf"')), (),
     "base:tip", "joint 'knee' <origin>: xyz='0.0 0.0 -inf'; allowed: 3 finite numbers"),
    ("inertia breaks the triangle inequality", swap(E3, SHANK, swap(SHANK, 'izz="0.008"', 'izz="0.06"')), (),
     "base:tip", "link 'shank': inertia tensor's principal moments"),
    ("inertia not positive definite", swap(E3, SHANK, swap(SHANK, 'iyy="0.02"', 'iyy="-0.02"')), (),
     "base:tip", "link 'shank': inertia tensor not positive definite"),
    ("a link name outside the alphabet", E3.replace('"shank"', '"shank&#10;name = 1"'), (), "base:tip",
     "link 2: name: 'shank\\nname = 1'; allowed: a letter"),
    ("floating joint", swap(E3, KNEE, swap(KNEE, 'type="revolute"', 'type="floating"')), (), "base:tip",
     "joint 'knee': floating joint in the chain"),
    ("unknown joint type", swap(E3, KNEE, swap(KNEE, 'type="revolute"', 'type="ball"')), (), "base:tip",
     "joint 'knee': type 'ball'; allowed: revolute, continuous, prismatic, fixed"),
    ("mimic joint", swap(E3, KNEE, swap(KNEE, "</joint>", '<mimic joint="hip"/></joint>')), (), "base:tip",
     "joint 'knee': <mimic>"),
    ("zero axis", swap(E3, KNEE, swap(KNEE, '<axis xyz="0.0 1.0 0.0"/>', '<axis xyz="0 0 0"/>')),
     (), "base:tip", "joint 'knee': <axis xyz> is zero"),
    ("missing inertial", swap(E3, SHANK, '<link name="shank"/>'), (), "base:tip",
     "link 'shank' (moved by joint 'knee'): no <inertial>"),
    ("negative mass", swap(E3, SHANK, swap(SHANK, 'mass value="2.0"', 'mass value="-2.0"')), (), "base:tip",
     "link 'shank': <mass value> missing or not a finite number >= 0"),
    ("nan inertia", swap(E3, SHANK, swap(SHANK, 'iyy="0.02"', 'iyy="nan"')), (), "base:tip",
     "link 'shank' <inertia>: iyy='nan'"),
    ("lateral offset without the flag", two_link_urdf(lateral=0.07), (), "world:heel",
     "joint 'knee': origin: 0.07 m off the chain's plane"),
    ("duplicate link", swap(E3, "</robot>", '<link name="thigh"/></robot>'), (), "base:tip",
     "link 'thigh': defined twice"),
    ("two parents", swap(E3, "</robot>", joint_xml("again", "fixed", "base", "shank") + "</robot>"), (),
     "base:tip", "link 'shank': child of joints 'knee' and 'again'"),
    ("undefined link", swap(E3, "</robot>", joint_xml("j", "fixed", "base", "ghost") + "</robot>"), (),
     "base:tip", "joint 'j': link 'ghost' is not defined"),
    ("a loop", swap(E3, "</robot>", joint_xml("back", "fixed", "tip", "base") + "</robot>"), (), "base:tip",
     "joint 'back': closes a loop at link 'base'"),
    ("no path", E3, (), "thigh:base", "--chain thigh:base: link 'thigh' is not an ancestor of 'base'"),
    ("unknown chain link", E3, (), "base:toe", "--chain: link 'toe' is not in the URDF"),
    ("no revolute joint", E3, (), "foot:tip", "no moving joint between them"),
    ("gravity along the axes", E3, ("--gravity", "0,9.81,0"), "base:tip",
     "--gravity (0 9.81 0) is along the joint axes (0 -1 0): no torque in the chain's plane"),
    ("gravity not in the plane", E3, ("--gravity", "0,1,-9.81"), "base:tip",
     "--gravity (0 1 -9.81) is not perpendicular to the joint axes"),
    ("bad gravity", E3, ("--gravity", "0,0,nan"), "base:tip", "--gravity '0,0,nan'; allowed: three finite"),
    ("bad contact", E3, ("--contact", "toe:end"), "base:tip", "--contact 'toe:end'; allowed: LINK:end or LINK:com"),
    ("bad chain", E3, (), "base", "--chain 'base'; allowed: ROOT_LINK:TIP_LINK"),
]


@pytest.mark.parametrize("what, text, args, chain, message", BAD, ids=[b[0] for b in BAD])
def test_a_bad_urdf_is_one_line_exit_2_and_nothing_written(tmp_path, capsys, what, text, args, chain, message):
    status, out = run_import(tmp_path, text, *args, chain=chain)
    err = capsys.readouterr().err
    assert status == 2
    assert err.count("\n") == 1 and err.startswith("error: "), err
    assert message in err, err
    assert not out.exists() or not any(out.iterdir())


@pytest.mark.parametrize("name", ["Exo4", "exo", "leg_2", "2leg"])
def test_a_bad_model_name_is_rejected(tmp_path, capsys, name):
    status, out = run_import(tmp_path, E3, name=name)
    err = capsys.readouterr().err
    assert status == 2 and err.count("\n") == 1 and f"--name {name!r}; allowed" in err
    assert not out.exists()


def test_not_utf8_and_missing_file(tmp_path, capsys):
    src = tmp_path / "latin.urdf"
    src.write_bytes(E3.replace("thigh", "th\xefgh").encode("latin-1"))
    assert main([str(src), "--chain", "base:tip", "--name", "x", "--out", str(tmp_path / "out")]) == 2
    missing = tmp_path / "none.urdf"
    assert main([str(missing), "--chain", "base:tip", "--name", "x", "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.splitlines()
    assert "not UTF-8 text" in err[0] and "cannot read it" in err[1]
    assert not (tmp_path / "out").exists()


def test_an_existing_model_file_is_kept_unless_force(tmp_path, capsys):
    out = tmp_path / "out"
    out.mkdir()
    (out / "imported.toml").write_text("mine\n")
    status, _ = run_import(tmp_path, E3)
    assert status == 2 and "exists; pass --force to replace it" in capsys.readouterr().err
    assert (out / "imported.toml").read_text() == "mine\n"
    assert sorted(p.name for p in out.iterdir()) == ["imported.toml"]
    status, _ = run_import(tmp_path, E3, "--force")
    assert status == 0 and load_model(out / "imported.toml").n == 3
    assert sorted(p.name for p in out.iterdir()) == ["imported.toml"]          # no temporary left


def test_the_command_line(tmp_path):
    src = tmp_path / "exo3.urdf"
    src.write_text(E3)
    cmd = [sys.executable, "-m", "derive.urdf", str(src), "--chain", "base:tip", "--name", "leg", "--out",
           str(tmp_path / "models")]
    first = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    again = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    assert first.returncode == 0, first.stderr
    assert load_model(tmp_path / "models" / "leg.toml").chain.signs == (1, -1, 1)
    assert again.returncode == 2 and again.stderr.count("\n") == 1 and "exists" in again.stderr


# ---------------------------------------------------------------------------- a general rest angle derives

def test_a_general_rest_angle_derives_into_lane_kernels_equal_to_the_loop():
    """URDF rest angles are rarely multiples of 30 or 45 deg: sin and cos of such a rest are numbers in the
    kernels that read the angles' sin and cos (no call), and the lane kernel equals the loop's expressions
    (sin and cos of the link angles) at a random point."""
    import sympy as sp
    from derive.model import Chain
    from derive.systems import LoopKey, angle_input, closed_loop, lane_kernel
    chain = Chain(signs=(1, -1), rest=(sp.Integer(0), sp.Rational("68.75") * sp.pi / 180))
    def resolved(k):
        """k's outputs with its defs (M's entries, the solve, the sums' sin and cos) substituted."""
        out = [sp.sympify(e) for e in k.outputs]
        for sym, value in reversed(k.defs):
            out = [e.xreplace({sym: value}) for e in out]
        return out

    loop = closed_loop(LoopKey("nominal", "lagrangian", False), chain)       # the reference: the ref input
    lanes = lane_kernel(angle_input(loop, 2))
    loop.outputs, lanes.outputs = resolved(loop), resolved(lanes)
    assert not any(sp.sympify(e).atoms(sp.sin, sp.cos) for e in lanes.outputs)
    rng = np.random.default_rng(5)
    symbols = set().union(*[sp.sympify(e).free_symbols for e in loop.outputs + lanes.outputs])
    value = {s.name: rng.uniform(0.2, 2.0) for s in symbols}
    for name in value:                       # the lanes' inputs: sin and cos of the angles
        kind, _, angle = name.partition("_")
        if kind in ("sin", "cos"):
            value[name] = getattr(math, kind)(value[angle])
    value = {s: value[s.name] for s in symbols}
    for e_loop, e_lanes in zip(loop.outputs, lanes.outputs):
        a, b = float(sp.sympify(e_loop).evalf(subs=value)), float(sp.sympify(e_lanes).evalf(subs=value))
        assert b == pytest.approx(a, rel=1e-12, abs=1e-12)


def test_a_general_rest_angle_prints_as_plain_c99(tmp_path):
    """sin(q2 + 191 pi / 720) prints with pi as a number: C99 has no M_PI (the kernels compile with -std=c99)."""
    import shutil
    import sympy as sp
    from derive.emit import CGenerator
    from derive.kernels import model_fields, param_fields
    from derive.model import Chain
    from derive.systems import model_kernels
    chain = Chain(signs=(1, -1), rest=(sp.Integer(0), sp.Rational("68.75") * sp.pi / 180))
    c = CGenerator("leg_")
    (tmp_path / "leg_params.h").write_text(c.params_header(model_fields(2), param_fields(2)))
    h, src, _ = c.module("a leg with a foot at 68.75 deg", "leg_kernels", model_kernels("lagrangian", chain)[:3])
    (tmp_path / "leg_kernels.h").write_text(h)
    (tmp_path / "leg_kernels.c").write_text(src)
    assert "M_PI" not in src and repr(math.radians(68.75))[:15] in src
    if shutil.which("gcc") is None:
        pytest.skip("no gcc")
    done = subprocess.run(["gcc", "-std=c99", "-pedantic-errors", "-Wall", "-Werror", "-c", "leg_kernels.c"],
                          cwd=tmp_path, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr


def test_general_rest_angles_and_signs_matches_pinocchio_through_the_derived_model(tmp_path):
    """Rest angles that are no special angles (hip 17.3, knee -41.9, ankle 68.75 deg) and other signs: the
    imported model file's Lagrangian (derive/model.py, SymPy, evaluated here) equals Pinocchio on the URDF."""
    pytest.importorskip("pinocchio")
    import sympy as sp
    from derive.model import lagrangian_model
    leg = {"name": "leg", "links": EXO3["links"],
           "joints": [{"name": "hip", "sign": 1, "rest_deg": 17.3}, {"name": "knee", "sign": 1, "rest_deg": -41.9},
                      {"name": "ankle", "sign": -1, "rest_deg": 68.75}]}
    text = chain_urdf(leg)
    doc, path = imported(tmp_path, text, name="leg")
    assert [j["sign"] for j in doc["joints"]] == [1, 1, -1]
    assert [j["rest_deg"] for j in doc["joints"]] == pytest.approx([17.3, -41.9, 68.75], abs=1e-12)
    spec = load_model(path)
    lm = lagrangian_model(spec.chain)
    numbers = dict(zip(lm.params.all(), [*spec.m, *spec.l, *spec.d, *spec.d_perp, *spec.I, spec.g]))
    qs, vs = list(lm.q), list(lm.qdot)
    M, c, G = (sp.lambdify([qs, vs], e.xreplace(numbers), "numpy") for e in (lm.M, lm.C * lm.qdot, lm.G))
    worst = pinocchio_worst(text, lambda q, v: (M(q, v), c(q, v), G(q, v)), ["hip", "knee", "ankle"], spec.g, 7)
    print(f"general rest angles (derived model) vs Pinocchio, worst relative difference over {STATES} states: {worst}")
    assert max(worst.values()) < 1e-12, worst
