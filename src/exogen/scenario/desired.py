"""The reference trajectory q_d(t) a scenario tracks: [reference] kind = sine, fourier or table (docs/references.md).

sine is section 6.1's q_d = amp sin(freq t) + offset, read from each run's
parameter record (so batches and sweeps vary it per run); fourier is
a0 + sum_k a_k cos(k w t) + b_k sin(k w t) over a base frequency w; table is
a recorded CSV (columns t, then q_d per joint) or an OpenSim motion file (.mot / .sto: a header to
`endheader`, then a `time` column and named columns, chosen by `columns`, degrees converted when
inDegrees=yes; docs/references.md), each column times its `signs`, smoothed by a quintic spline
(scipy, periodic or not), converted to piecewise polynomials that the
compiled loop evaluates (src/exogen/native/reference.h), so q_d, qdot_d and
qddot_d are exact derivatives of one curve. Everything here is checked when
the scenario loads; a problem is a one-line ScenarioError naming the key.
"""
import io
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import ScenarioError
from ..models.registry import REFERENCE_FIELDS, check_record, meta, native, record_sine
from ..safety import read_text

KINDS = ("sine", "fourier", "table")
#: the scenario's kinds: the evaluator's, and gait (the recorded walking cycle, exogen.scenario.gait, run as fourier)
SCENARIO_KINDS = KINDS + ("gait",)
#: the spline's degree: quintic, so qddot_d is twice continuously differentiable
ORDER = 5
#: which [reference] keys each kind takes (kind itself aside)
KEYS = {"sine": ("amp", "freq", "offset"), "fourier": ("freq", "a0", "a", "b"), "table": ("file", "periodic", "columns", "signs"),
        "gait": ("cycle_s", "blend_s")}
#: the keys a kind needs (the others are optional)
REQUIRED = ("amp", "freq", "offset", "a0", "a", "b", "file")
#: a table file's suffixes: CSV, and OpenSim's motion (.mot) and storage (.sto) files
TABLE_SUFFIXES = (".csv", ".mot", ".sto")
#: the gait kind's defaults: a normal cadence's cycle, a blend of one second from the initial posture
GAIT_DEFAULTS = {"cycle_s": 1.1, "blend_s": 1.0}
#: a periodic table's last row repeats its first to this relative tolerance
PERIODIC_TOL = 1e-9
#: the most a table's reference may move in one step h, by its velocity or its acceleration [rad]
MAX_STEP_RAD = 0.1


@dataclass(frozen=True)
class Desired:
    """A scenario's reference: its kind and, for fourier and table, the numbers the C evaluator reads."""

    kind: str
    joints: int
    w: float = 0.0                  # fourier: base frequency [rad/s]
    a0: np.ndarray = None           # fourier: (J,)
    a: np.ndarray = None            # fourier: (J, K) cosine coefficients of harmonics 1..K
    b: np.ndarray = None            # fourier: (J, K) sine coefficients
    table: np.ndarray = None        # table: (rows, 1 + J) the file's t, q_d per joint
    periodic: bool = False
    breaks: np.ndarray = None       # table: (m + 1,) the piecewise polynomials' breaks
    coef: np.ndarray = None         # table: (m, J, ORDER + 1), highest power first
    spline: object = None           # table: scipy's BSpline of the table, (J,) valued
    blend: float = 0.0              # gait: q_d blends from q0 into the curve over [0, blend) [s]
    q0: np.ndarray = None           # gait: (J,) the initial posture

    def native(self, dtype: np.dtype, module=None):
        """The compiled evaluator's _Reference for records of dtype, from module (exogen._native by default,
        or the lane module exogen.models.lanes.module() picked)."""
        if self.kind == "sine":
            return record_sine(dtype, self.joints, module)
        make = (native() if module is None else module)._Reference
        fields = [dtype.fields[k][1] for k in REFERENCE_FIELDS]
        kind = KINDS.index(self.kind)
        if self.kind == "fourier":
            return make(kind, self.joints, fields, self.w, self.a0, self.a, self.b, blend=self.blend, q0=self.q0)
        return make(kind, self.joints, fields, breaks=self.breaks, coef=self.coef, periodic=self.periodic)


def from_scenario(scenario) -> Desired:
    """The scenario's Desired, checked (ScenarioError: one line naming the key); built once per scenario."""
    if "desired" not in scenario.cache:
        scenario.cache["desired"] = _build(scenario)
    return scenario.cache["desired"]


def _build(sc):
    r, n = sc.data["reference"], sc.n_joints
    kind = r.get("kind", "sine")

    def fail(key, message):
        raise ScenarioError(f"{sc.source}: reference.{key}: {message}")

    for key in r:
        if key != "kind" and key not in KEYS[kind]:
            fail(key, f"not used with kind = {kind!r}; it takes {', '.join(KEYS[kind])}")
    for key in KEYS[kind]:
        if key not in r and key not in ("periodic", "columns", "signs", *GAIT_DEFAULTS):
            fail(key, f"missing: kind = {kind!r} needs {', '.join(k for k in KEYS[kind] if k in REQUIRED)}")
    if kind == "sine":
        return Desired("sine", n)
    if kind == "fourier":
        return _fourier(r, n, fail)
    if kind == "gait":
        return _gait(sc, {**GAIT_DEFAULTS, **r}, fail)
    return _table(sc, r, n, fail)


def _gait(sc, r, fail):
    """The recorded walking cycle (exogen.scenario.gait) fitted per joint, run as a fourier series with w = 2 pi /
    cycle_s, blended from the initial posture over blend_s (docs/references.md, "gait")."""
    from . import gait
    joints = meta(sc.model_file)["joints"]
    missing = [j for j in joints if j not in gait.COLUMNS]
    if missing:
        fail("kind", f"'gait' maps the model's joints by name onto {', '.join(gait.COLUMNS)}; model_file "
                     f"{sc.model_file!r} has joints {', '.join(joints)} ({', '.join(missing)} not in the data)")
    if not r["cycle_s"] > 0:
        fail("cycle_s", f"the cycle's duration must be > 0 [s], got {r['cycle_s']!r}")
    if not 0 <= r["blend_s"] <= sc.duration:
        fail("blend_s", f"{r['blend_s']:g} s: allowed 0 <= blend_s <= the run (simulation.duration = "
                        f"{sc.duration:g} s)")
    a0, a, b = gait.fit(joints)
    q0 = np.array(sc.data["initial"]["x"][0::2], dtype=float)
    return Desired("fourier", len(joints), w=2 * np.pi / r["cycle_s"], a0=a0, a=a, b=b, blend=float(r["blend_s"]),
                   q0=q0)


def _fourier(r, n, fail):
    w = r["freq"]
    if any(v != w[0] for v in w) or not w[0] > 0:
        fail("freq", f"kind = 'fourier' takes one base frequency > 0 [rad/s] (one number), got {w!r}")
    a, b = (np.array(r[k], dtype=float) for k in ("a", "b"))
    if a.shape != b.shape:
        fail("b", f"a and b need the same number of harmonics per joint; got {a.shape[1]} and {b.shape[1]}")
    return Desired("fourier", n, w=float(w[0]), a0=np.array(r["a0"], dtype=float), a=a, b=b)


def _table_path(sc, name, fail):
    """The table file's path: relative to the scenario's folder, inside it, a .csv, .mot or .sto."""
    p = Path(name)
    if p.is_absolute() or ".." in p.parts or p.suffix.lower() not in TABLE_SUFFIXES:
        fail("file", f"{name!r}: allowed: a .csv, .mot or .sto path relative to the scenario's folder, inside it "
                     f"(no '..')")
    base = Path(sc.folder)
    full = (base / p).resolve()
    if os.path.commonpath([full, base.resolve()]) != str(base.resolve()):
        fail("file", f"{name!r} leads outside the scenario's folder (a link?); allowed: a file inside it")
    return full


def read_table(text: str, n: int, fail) -> np.ndarray:
    """(rows, 1 + n) numbers of a table's CSV text: '#' comments, one header row (t, then a name per
    joint), then rows of finite numbers with increasing t."""
    lines = [ln for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    if not lines or len(lines[0].split(",")) != 1 + n:
        fail("file", f"the header must name {1 + n} columns (t, then q_d of each of the model's {n} joints), "
                     f"got {lines[0] if lines else 'nothing'!r}")
    try:
        data = np.loadtxt(io.StringIO("\n".join(lines[1:])), delimiter=",", ndmin=2)
    except ValueError as e:
        fail("file", f"every row needs {1 + n} numbers ({str(e).splitlines()[0]})")
    if data.shape[1] != 1 + n:
        fail("file", f"every row needs {1 + n} numbers (t, then q_d per joint), got {data.shape[1]}")
    return _checked_rows(data, fail)


def _checked_rows(data, fail):
    """data (rows, 1 + n): finite, at least ORDER + 1 rows, t strictly increasing; or fail('file', ...)."""
    if not np.all(np.isfinite(data)):
        row = int(np.flatnonzero(~np.isfinite(data).all(axis=1))[0])
        fail("file", f"data row {row + 1}: every value must be finite")
    if len(data) < ORDER + 1:
        fail("file", f"{len(data)} rows; the quintic spline needs at least {ORDER + 1}")
    bad = np.flatnonzero(np.diff(data[:, 0]) <= 0)
    if len(bad):
        fail("file", f"data row {bad[0] + 2}: t = {data[bad[0] + 1, 0]:g} s does not increase; allowed: "
                     f"strictly increasing times")
    return data


def _motion_header(lines, fail):
    """({key: value} of an OpenSim motion file's header, the index of the line after `endheader`)."""
    end = next((i for i, ln in enumerate(lines) if ln.strip().lower() == "endheader"), None)
    if end is None:
        fail("file", "no 'endheader' line; an OpenSim .mot / .sto file has a header (name, version=, nRows=, "
                     "nColumns=, inDegrees=) ending in endheader")
    head = {}
    for ln in lines[:end]:
        key, eq, value = ln.partition("=")
        if eq:
            head[key.strip().lower()] = value.strip()
        elif ln.split() and ln.split()[0].lower() in ("datarows", "datacolumns"):   # the old .mot header
            head[{"datarows": "nrows", "datacolumns": "ncolumns"}[ln.split()[0].lower()]] = ln.split()[-1]
    degrees = head.get("indegrees", "no").lower()
    if degrees not in ("yes", "no"):
        fail("file", f"inDegrees={head['indegrees']!r}; allowed: yes or no (absent: no, radians, as OpenSim)")
    head["indegrees"] = degrees
    return head, end + 1


def read_motion(text: str, columns, n: int, fail) -> np.ndarray:
    """(rows, 1 + n): time and the named columns [rad] of an OpenSim .mot / .sto file's text (a header to
    endheader, a row of labels from `time`, rows of numbers separated by tabs or spaces), degrees
    converted when inDegrees=yes; nRows and nColumns, when given, checked."""
    if not (isinstance(columns, list) and len(columns) == n):
        fail("columns", f"a .mot / .sto file needs columns: the file's column of each of the model's {n} "
                        f"joints, got {columns!r}")
    lines = [ln for ln in text.splitlines() if ln.strip()]
    head, at = _motion_header(lines, fail)
    labels = lines[at].split() if at < len(lines) else []
    if not labels or labels[0].lower() != "time":
        fail("file", f"the row after endheader must label the columns from 'time', got {' '.join(labels[:4])!r}")
    missing = [c for c in columns if c not in labels]
    if missing:
        fail("columns", f"{', '.join(map(repr, missing))} not in the file; it has {', '.join(labels)}")
    try:
        data = np.loadtxt(io.StringIO("\n".join(lines[at + 1:])), ndmin=2)
    except ValueError as e:
        fail("file", f"every row needs {len(labels)} numbers ({str(e).splitlines()[0]})")
    for key, label, got in (("nrows", "nRows", len(data)), ("ncolumns", "nColumns", data.shape[1])):
        if key in head and head[key] != str(got):
            fail("file", f"the header says {label}={head[key]}, the table has {got}")
    if data.shape[1] != len(labels):
        fail("file", f"{len(labels)} labels, {data.shape[1]} numbers a row")
    q = data[:, [labels.index(c) for c in columns]]
    return _checked_rows(np.column_stack([data[:, 0], np.radians(q) if head["indegrees"] == "yes" else q]),
                         fail)


def _spline(t, q, periodic):
    try:
        from scipy.interpolate import PPoly, BSpline, make_interp_spline
    except ImportError:
        raise ScenarioError("reference.kind = 'table' needs scipy: pip install 'exogen[reference]'") from None
    spl = make_interp_spline(t, q, k=ORDER, bc_type="periodic" if periodic else None)
    # per joint, scipy's own conversion to piecewise polynomials, kept on [t_first, t_last]
    pps = [PPoly.from_spline(BSpline(spl.t, spl.c[:, j], ORDER)) for j in range(q.shape[1])]
    x = pps[0].x
    keep = np.flatnonzero((x[:-1] >= t[0]) & (x[1:] <= t[-1]) & (x[1:] > x[:-1]))
    breaks = np.append(x[keep], x[keep[-1] + 1])
    coef = np.ascontiguousarray(np.stack([pp.c[:, keep].T for pp in pps], axis=1))
    return spl, breaks, coef


def _table(sc, r, n, fail):
    if not isinstance(r["file"], str):
        fail("file", f"expected a file name (a string), got {r['file']!r}")
    periodic = r.get("periodic", False)
    path = _table_path(sc, r["file"], fail)
    try:
        text = read_text(path, "reference table")
    except ScenarioError as e:
        fail("file", str(e))
    data = _read_file(path, text, r, n, fail)
    t, q = data[:, 0], data[:, 1:]
    if periodic and not np.allclose(q[-1], q[0], rtol=PERIODIC_TOL, atol=PERIODIC_TOL):
        fail("periodic", f"a periodic table's last row must repeat its first (q_d at t = {t[-1]:g} s equals "
                         f"q_d at t = {t[0]:g} s; the period is t_last - t_first)")
    if not periodic and (t[0] > 0 or t[-1] < sc.duration * (1 - 1e-12)):
        fail("file", f"the table covers t = {t[0]:g} .. {t[-1]:g} s, the run 0 .. {sc.duration:g} s; allowed: "
                     f"a table covering the run, or periodic = true")
    spl, breaks, coef = _spline(t, q, periodic)
    _check_resolved(spl, breaks, t, sc.h, fail)
    return Desired("table", n, table=data, periodic=bool(periodic), breaks=breaks, coef=coef, spline=spl)


def _read_file(path, text, r, n, fail):
    """The table's (rows, 1 + n) t and q_d [rad]: a CSV's, or the named columns of a .mot / .sto, times signs."""
    if path.suffix.lower() == ".csv":
        if "columns" in r:
            fail("columns", "names the columns of a .mot or .sto file; a CSV's are t, then q_d per joint")
        data = read_table(text, n, fail)
    else:
        data = read_motion(text, r.get("columns"), n, fail)
    signs = np.array(r.get("signs", [1.0] * n), dtype=float)
    if not np.all(np.abs(signs) == 1):
        fail("signs", f"each +1 or -1 (the file's convention against the model's joint), got {signs.tolist()}")
    data[:, 1:] *= signs
    return data


def _check_resolved(spl, breaks, t, h, fail):
    """The spline through the table against the step h: one step may move q_d at most MAX_STEP_RAD by its
    velocity (h max|qdot_d|) and by its acceleration (h^2 max|qddot_d|), the maxima over 9 points a piece;
    rows closer than h are named, as the usual cause (RK4 at h cannot follow what changes between them)."""
    x = (breaks[:-1, None] + np.diff(breaks)[:, None] * np.linspace(0.0, 1.0, 9)).ravel()
    with np.errstate(all="ignore"):
        moves = {"h max|qdot_d|": h * np.abs(spl(x, 1)).max(), "h^2 max|qddot_d|": h * h * np.abs(spl(x, 2)).max()}
    worst = max(moves, key=lambda k: moves[k])
    if not moves[worst] <= MAX_STEP_RAD:
        gaps = np.diff(t)
        close = f"data rows {int(np.argmin(gaps)) + 1} and {int(np.argmin(gaps)) + 2} are {gaps.min():.3g} s " \
                f"apart, closer than the step h = {h:g} s; " if gaps.min() < h else ""
        fail("file", f"{close}the spline through the table moves q_d by {worst} = {moves[worst]:.3g} rad in one "
                     f"step h = {h:g} s; allowed at most {MAX_STEP_RAD:g} rad (a table RK4 at h resolves: smooth "
                     f"it, or a smaller simulation.h)")


def evaluate(desired: Desired, t, params, model_file: str) -> np.ndarray:
    """(len(t), 3 J): q_d per joint, then qdot_d, then qddot_d by the compiled evaluator (reference.h);
    params: the record a sine reads its amp, freq and offset from."""
    p = np.asarray(params)
    return desired.native(p.dtype).eval(np.ascontiguousarray(np.atleast_1d(t), dtype=float),
                                        check_record(model_file, p))
