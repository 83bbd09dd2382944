"""m.energy(q, qdot) -> (T, V) and m.positions(q) -> (joints, coms) (issue 30 item 7, docs/api.md).

Against Pinocchio (`pin`, the test extra) on a URDF written here from the model file's numbers with the
geometry of docs/design.md section 1 (x forward, z up, links hanging along -z; the centre of mass d along
and d_perp across each link, off the line): its joint and centre-of-mass placements, kinetic and potential
energy. Without Pinocchio: T against the numpy oracle's M (tests/chain_oracle.py), dV/dq against the derived
G by central differences, the interaction point against the derived foot kernel, exo2's eq. (5).
"""
import math
import tomllib
from pathlib import Path

import numpy as np
import pytest

import exogen
from chain_oracle import LEG3, THREE_LINK, terms
from test_urdf import chain_urdf

ROOT = Path(__file__).resolve().parents[1]
STATES = 40
#: centres of mass off the links' lines [m], within the bounds (docs/design.md section 1)
D_PERP = {"exo2": [0.03, -0.02], "exo3": [0.03, -0.02, 0.015]}


@pytest.mark.parametrize("name", ["exo2", "exo3"])
def test_energy_and_positions_match_pinocchio(name):
    pin = pytest.importorskip("pinocchio", reason="Pinocchio (pin, the test extra) is the oracle")
    doc = tomllib.loads((ROOT / "models" / f"{name}.toml").read_text())
    m = exogen.model(name)
    pm = pin.buildModelFromXML(chain_urdf(doc, D_PERP[name]))
    pm.gravity.linear = np.array([0.0, 0.0, -doc["g"]])
    data, n = pm.createData(), m.n
    ids = [pm.getJointId(j["name"]) for j in doc["joints"]]
    order = [pm.idx_qs[i] for i in ids]
    tip = pm.getFrameId("tip")
    H, mass = sum(link["length"] for link in doc["links"]), sum(link["mass"] for link in doc["links"])
    record = m.params(d_perp=D_PERP[name])
    rng = np.random.default_rng(7)
    worst = {"joints": 0.0, "coms": 0.0, "T": 0.0, "V": 0.0}
    for _ in range(STATES):
        q, v = rng.uniform(-math.pi, math.pi, n), rng.uniform(-5, 5, n)
        qp, vp = np.empty(n), np.empty(n)
        qp[order], vp[order] = q, v
        pin.forwardKinematics(pm, data, qp, vp)
        pin.updateFramePlacements(pm, data)
        # Pinocchio's world (x, y, z) is exogen's (x, 0, y - H): the hip at the origin, z up
        def plane(p):
            return np.array([p[0], p[2] + H])
        assert all(abs(data.oMi[i].translation[1]) < 1e-15 for i in ids)
        theirs_j = np.array([plane(data.oMi[i].translation) for i in ids] + [plane(data.oMf[tip].translation)])
        theirs_c = np.array([plane(data.oMi[i].act(pm.inertias[i].lever)) for i in ids])
        T_pin = pin.computeKineticEnergy(pm, data, qp, vp)
        V_pin = pin.computePotentialEnergy(pm, data, qp) + mass * doc["g"] * H      # ground at y = 0
        joints, coms = m.positions(q, record)
        T, V = m.energy(q, v, record)
        assert joints.shape == (n + 1, 2) and coms.shape == (n, 2)
        worst["joints"] = max(worst["joints"], float(np.abs(joints - theirs_j).max()))
        worst["coms"] = max(worst["coms"], float(np.abs(coms - theirs_c).max()))
        worst["T"] = max(worst["T"], abs(T - T_pin) / max(T_pin, 1.0))
        worst["V"] = max(worst["V"], abs(V - V_pin) / (mass * doc["g"] * H))
    print(f"{name} (d_perp {D_PERP[name]}) vs Pinocchio over {STATES} states: {worst}")
    assert max(worst.values()) < 1e-12, worst


def test_the_pinocchio_check_can_fail():
    """A 1 mm change of one centre of mass across its link shows in Pinocchio's placements and energy."""
    pin = pytest.importorskip("pinocchio", reason="Pinocchio (pin, the test extra) is the oracle")
    doc = tomllib.loads((ROOT / "models" / "exo2.toml").read_text())
    pm = pin.buildModelFromXML(chain_urdf(doc, [0.03, -0.019]))
    data = pm.createData()
    q = np.array([0.4, 0.9])
    pin.forwardKinematics(pm, data, q)
    _, coms = exogen.model("exo2").positions(q, d_perp=D_PERP["exo2"])
    lever = data.oMi[2].act(pm.inertias[2].lever)
    assert abs(coms[1][0] - lever[0]) + abs(coms[1][1] - lever[2] - 0.9) > 5e-4


def central_gradient(f, q, step=1e-6):
    return np.array([(f(q + step * e) - f(q - step * e)) / (2 * step) for e in np.eye(len(q))])


@pytest.mark.parametrize("name", ["exo2", "exo3"])
def test_T_is_half_qdot_M_qdot_and_G_is_dV_dq(name):
    """T against the numpy oracle's M (from the kinematics alone), dV/dq against the derived G (central
    differences), the interaction point against the derived foot kernel, at random states with d_perp."""
    m = exogen.model(name)
    doc = tomllib.loads((ROOT / "models" / f"{name}.toml").read_text())
    chain = {"signs": [j["sign"] for j in doc["joints"]], "rest": [math.radians(j.get("rest_deg", 0))
                                                                     for j in doc["joints"]],
             "m": [k["mass"] for k in doc["links"]], "l": [k["length"] for k in doc["links"]],
             "d": [k["com"] for k in doc["links"]], "I": [k["inertia"] for k in doc["links"]], "g": doc["g"],
             "d_perp": D_PERP[name]}
    record = m.params(d_perp=D_PERP[name])
    rng = np.random.default_rng(11)
    for _ in range(STATES):
        q, v = rng.uniform(-math.pi, math.pi, m.n), rng.uniform(-5, 5, m.n)
        M, _, _ = terms(chain, q, v)
        T, _ = m.energy(q, v, record)
        assert T == pytest.approx(0.5 * v @ M @ v, rel=1e-12, abs=1e-12)
        dV = central_gradient(lambda x: m.energy(x, v, record)[1], q)
        G = m.G(q, params=record)
        assert np.abs(dV - G).max() < 1e-7 * max(1.0, np.abs(G).max()), (dV, G)
        joints, coms = m.positions(q, record)
        point = coms[-1] if doc["interaction"]["point"] == "com" else joints[-1]
        assert np.allclose(point, m.foot(q, params=record), rtol=0, atol=1e-13)


def test_exo2_positions_are_eq_5():
    """exo2's knee and foot as docs/design.md section 1 prints them (eq. 5, corrected), hip at (0, l1 + l2)."""
    m = exogen.model("exo2")
    l1, l2 = m.meta["defaults"]["l"]
    q1, q2 = 0.7, 1.1
    joints, _ = m.positions([q1, q2])
    H = l1 + l2
    assert np.allclose(joints, [[0, H], [l1 * math.sin(q1), H - l1 * math.cos(q1)],
                                [l1 * math.sin(q1) + l2 * math.sin(q1 - q2),
                                 H - l1 * math.cos(q1) - l2 * math.cos(q1 - q2)]], rtol=0, atol=1e-15)
    assert m.energy([0, 0], [0, 0]) == (0.0, pytest.approx(9.81 * sum(
        mi * (H - yi) for mi, yi in zip(m.meta["defaults"]["m"], (m.meta["defaults"]["d"][0],
                                                                    l1 + m.meta["defaults"]["d"][1]))), rel=1e-14))


def test_a_model_by_path_reads_its_own_chain(tmp_path, monkeypatch):
    """A model file by path (LEG3, rest 90 deg at the ankle): positions against the numpy oracle's geometry
    (its G is the gradient of V), energy against its M."""
    monkeypatch.setenv("EXOGEN_CACHE", str(tmp_path / "cache"))
    path = tmp_path / "leg3.toml"
    path.write_text(THREE_LINK)
    m = exogen.model(path)
    rng = np.random.default_rng(5)
    for _ in range(10):
        q, v = rng.uniform(-2, 2, 3), rng.uniform(-3, 3, 3)
        M, _, G = terms(LEG3, q, v)
        T, V = m.energy(q, v)
        assert T == pytest.approx(0.5 * v @ M @ v, rel=1e-12)
        assert np.abs(central_gradient(lambda x: m.energy(x, v)[1], q) - G).max() < 1e-7 * np.abs(G).max()
        joints, coms = m.positions(q)
        assert np.allclose(coms[2], m.foot(q), atol=1e-13)
        assert np.allclose(np.linalg.norm(np.diff(joints, axis=0), axis=1), LEG3["l"], rtol=1e-14)


@pytest.mark.parametrize("call, error, text", [
    (lambda m: m.positions([0.1]), ValueError, "q: expected shape (2,)"),
    (lambda m: m.positions([0.1, float("nan")]), ValueError, "q: must be finite"),
    (lambda m: m.energy([0.1, 0.2], "fast"), TypeError, "qdot: expected 2 numbers"),
    (lambda m: m.energy([0, 0], [0, 0], m.params(), m=2.0), TypeError, "give params or"),
    (lambda m: m.positions([0, 0], np.zeros(3)), TypeError, "params must be records"),
    (lambda m: m.positions([0, 0], l=-1.0), ValueError, "l: must be within"),
])
def test_bad_input_is_one_line(call, error, text):
    with pytest.raises(error) as e:
        call(exogen.model("exo2"))
    assert text in str(e.value) and "\n" not in str(e.value)
