"""OpenSim motion files as references (issue 30 item 7, docs/references.md): [reference] kind = "table" with
file = "walk.mot" (or .sto), columns chosen by name, degrees converted, signs per joint.

tests/data/walk.mot (tests/data/NOTICE-myosuite.md) holds the MyoSuite cycle in degrees under OpenSim's
header; the same rows in radians, straight from the shipped CSV (scenarios/myosuite_sample_gait_cycle.csv),
are the independent formulation: written here as kind = "table"'s CSV, which must give the same reference.
"""
import io
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import exogen
from exogen.scenario import desired
from test_references import scenario_file

ROOT = Path(__file__).resolve().parents[1]
MOT = ROOT / "tests" / "data" / "walk.mot"
COLUMNS = ["hip_flexion_l", "knee_angle_l"]
BASE = ("hgo-do", ["simulation.duration=1.0"])


def myosuite_csv(folder, signs=(1, 1)):
    """The MyoSuite rows of COLUMNS in radians as a table CSV, t = i * 1.1 s / 247 (walk.mot's times)."""
    data = np.genfromtxt(io.StringIO((ROOT / "scenarios" / "myosuite_sample_gait_cycle.csv").read_text()),
                         delimiter=",", names=True)
    t = np.arange(len(data)) * 1.1 / len(data)
    rows = np.column_stack([t] + [s * data[c] for s, c in zip(signs, COLUMNS)])
    (folder / "walk.csv").write_text("t,q1,q2\n" + "\n".join(",".join(repr(float(v)) for v in r) for r in rows))
    return "walk.csv"


def reference(folder, ref):
    sc = exogen.load_scenario(scenario_file(folder, BASE[0], ref, BASE[1]))
    d = desired.from_scenario(sc)
    t = np.linspace(0.0, 1.0, 1001)
    return d, desired.evaluate(d, t, sc.params(), sc.model_file)


@pytest.mark.parametrize("suffix", [".mot", ".sto"])
def test_a_motion_file_gives_the_csvs_reference(tmp_path, suffix):
    """walk.mot's columns in degrees, converted, equal the CSV's radians to the file's rounding (8 decimals
    of a degree); their splines' q_d agree to the rounding's reach."""
    shutil.copy(MOT, tmp_path / f"walk{suffix}")
    mot, got = reference(tmp_path, {"kind": "table", "file": f"walk{suffix}", "columns": COLUMNS})
    csv, want = reference(tmp_path, {"kind": "table", "file": myosuite_csv(tmp_path)})
    assert np.abs(mot.table[:, 0] - csv.table[:, 0]).max() <= 5e-9     # time printed to 8 decimals [s]
    assert np.abs(mot.table[:, 1:] - csv.table[:, 1:]).max() < 1e-10   # 5e-9 deg = 8.7e-11 rad
    # the rounding's reach: 5e-9 s of time times the slope, plus 8.7e-11 rad, twice (the spline's gain)
    q_tol = 2 * (5e-9 * np.abs(want[:, 2:4]).max() + 8.7e-11)
    print(f"{suffix} vs CSV: q_d {np.abs(got[:, :2] - want[:, :2]).max():.2e} rad (bound {q_tol:.1e}), "
          f"qdot_d {np.abs(got[:, 2:4] - want[:, 2:4]).max():.2e} rad/s")
    assert np.abs(got[:, :2] - want[:, :2]).max() < q_tol
    assert np.abs(got[:, :2]).max() > 0.3                             # radians of a walking hip, not degrees


def test_in_degrees_no_or_absent_reads_radians_and_signs_flip_a_joint(tmp_path):
    """inDegrees=no (and an old header without it: OpenSim's radians) takes the numbers as they are; signs =
    [1, -1] negates the knee's column, as a CSV with the knee negated."""
    head, rows = MOT.read_text().split("endheader\n", 1)
    labels, numbers = rows.split("\n", 1)[0], np.loadtxt(io.StringIO(rows), skiprows=1)
    numbers[:, 1:] = np.radians(numbers[:, 1:])                     # the same file, written in radians
    body = "endheader\n" + labels + "\n" + "\n".join("\t".join(repr(float(v)) for v in r) for r in numbers)
    for name, top in (("no.mot", head.replace("inDegrees=yes", "inDegrees=no")),
                      ("absent.mot", head.replace("inDegrees=yes\n", ""))):
        (tmp_path / name).write_text(top + body + "\n")
        d, _ = reference(tmp_path, {"kind": "table", "file": name, "columns": COLUMNS})
        assert np.array_equal(d.table, numbers[:, [0, 1, 4]])
    shutil.copy(MOT, tmp_path / "walk.mot")
    mot, got = reference(tmp_path, {"kind": "table", "file": "walk.mot", "columns": COLUMNS, "signs": [1, -1]})
    _, want = reference(tmp_path, {"kind": "table", "file": myosuite_csv(tmp_path, (1, -1))})
    assert np.abs(got[:, :2] - want[:, :2]).max() < 2 * (5e-9 * np.abs(want[:, 2:4]).max() + 8.7e-11)
    assert mot.table[:, 2].max() < 0.1 and mot.table[:, 2].min() < -1.0      # the knee's flexion, negated


BAD = {
    "missing-column": ({"columns": ["hip_flexion_l", "knee_angle_r"]}, None,
                       "reference.columns: 'knee_angle_r' not in the file; it has time, hip_flexion_l, "
                       "hip_adduction_l, hip_rotation_l, knee_angle_l, ankle_angle_l"),
    "no-columns": ({}, None, "reference.columns: a .mot / .sto file needs columns"),
    "columns-count": ({"columns": ["hip_flexion_l"]}, None, "reference.columns: expected a list of 2 names"),
    "no-endheader": ({"columns": COLUMNS}, ("endheader\n", ""), "reference.file: no 'endheader' line"),
    "bad-degrees": ({"columns": COLUMNS}, ("inDegrees=yes", "inDegrees=maybe"), "inDegrees='maybe'"),
    "rows": ({"columns": COLUMNS}, ("nRows=247", "nRows=250"), "the header says nRows=250, the table has 247"),
    "no-time": ({"columns": COLUMNS}, ("time\t", "frame\t"), "label the columns from 'time'"),
    "signs": ({"columns": COLUMNS, "signs": [1, 2]}, None, "reference.signs: each +1 or -1"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_a_bad_motion_file_is_one_line_exit_2_and_nothing_written(tmp_path, case):
    extra, swap, expect = BAD[case]
    text = MOT.read_text()
    if swap is not None:
        assert swap[0] in text
        text = text.replace(swap[0], swap[1], 1)
    folder = tmp_path / "sc"
    folder.mkdir()
    shutil.copy(MOT, folder / "walk.mot")
    good = scenario_file(folder, BASE[0], {"kind": "table", "file": "walk.mot", "columns": COLUMNS}, BASE[1])
    (folder / "walk.mot").write_text(text)
    path = folder / "ref-test.toml"
    doc = good.read_text()
    start = doc.index("[reference]")
    end = doc.index("\n[", start + 1)
    keys = {"kind": '"table"', "file": '"walk.mot"', **{k: repr(v).replace("'", '"') for k, v in extra.items()}}
    path.write_text(doc[:start] + "[reference]\n" + "".join(f"{k} = {v}\n" for k, v in keys.items()) + doc[end:])
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, "-m", "exogen.run", str(path), "--out", str(out), "--quiet"],
                       capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    assert r.stderr.count("\n") == 1 and expect in r.stderr, r.stderr
    assert not out.exists()


def test_columns_on_a_csv_is_refused(tmp_path):
    name = myosuite_csv(tmp_path)
    with pytest.raises(exogen.ScenarioError, match="reference.columns: names the columns of a .mot or .sto"):
        reference(tmp_path, {"kind": "table", "file": name, "columns": COLUMNS})
