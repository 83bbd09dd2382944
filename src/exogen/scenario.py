"""Scenarios: TOML files of DESIGN.md section 7, validated into a `Scenario`.

A scenario document has top-level keys (name, description, mode, model,
gains) and sections ([parameters], [plant], [reference], [controller],
[initial], [interaction], [disturbance], [simulation]). Every key is checked
against SCHEMA: unknown keys, wrong types and out-of-range values raise
ScenarioError with a one-line message naming the key and what is allowed.
"""
import copy
import difflib
import math
import os
import tomllib
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np

from . import _chain
from ._core import PARAMS_DTYPE, extended, kernel
from .errors import ScenarioError
from .safety import huge_int, name_problem

#: joints of the full 2-DoF build (model_file = "exo2", prefix exo_): every mode, variant and extension
N_JOINTS = 2
FULL_BUILD = "exo2"
#: generated models (models/*.toml): name -> joints, defaults and layouts
MODEL_FILES = _chain.CHAIN_MODELS
#: RK4's stability bound on the negative real axis: |h lambda| <= 2.785...
RK4_REAL_BOUND = 2.785293563405282
MODES = {"nominal": "nominal", "do-full-state": "do_full_state", "hgo-do": "hgo_do"}
GAIN_SETS = ("chen", "paper-literal", "custom")
MAX_STEPS = 10**9


@dataclass(frozen=True)
class Field:
    """One scenario key: its kind, its allowed range and its meaning."""

    kind: str            # "str", "choice", "bool", "number", "joints", "vector", "matrix"
    doc: str
    low: float = None    # numbers: inclusive lower bound unless strict
    strict: bool = False
    choices: tuple = ()
    size: int = 1        # joints, vector, matrix rows: this many per joint of the scenario's model
    optional: bool = False


def _pos(doc, kind="joints"):
    return Field(kind, doc, 0.0, True)


LINK = {"m": _pos("link masses [kg]"), "l": _pos("link lengths [m]"),
        "d": _pos("centre-of-mass distance from the proximal joint [m]"),
        "I": _pos("link inertias about the centre of mass [kg m^2]"), "g": _pos("gravity [m/s^2]", "number")}

SCHEMA = {
    "name": Field("str", "scenario name"),
    "description": Field("str", "what the scenario shows"),
    "mode": Field("choice", "closed loop", choices=tuple(MODES)),
    "model": Field("choice", "model variant (DESIGN.md section 2)", choices=("lagrangian", "paper")),
    "model_file": Field("choice", "the chain (models/NAME.toml): its joints and the defaults of [parameters] "
                                  "and interaction.k", choices=tuple(MODEL_FILES)),
    "gains": Field("choice", "gain set (DESIGN.md section 5)", choices=GAIN_SETS),
    "parameters": LINK,
    "plant": {**LINK, "friction_b": Field("joints", "unmodelled viscous friction b [N m s/rad]", 0.0),
              "friction_fc": Field("joints", "unmodelled Coulomb friction Fc [N m], as Fc tanh(qdot/eps)", 0.0),
              "friction_eps": _pos("velocity scale eps of the smooth Coulomb term [rad/s]", "number")},
    "actuator": {"tau_max": _pos("actuator limit |tau| <= tau_max [N m]; absent: none")},
    "reference": {"amp": Field("joints", "reference amplitude [rad]"),
                  "freq": Field("joints", "reference frequency [rad/s]"),
                  "offset": Field("joints", "reference offset [rad]")},
    "controller": {"Tp": _pos("prediction horizon of the gain sets [s]", "number"),
                   "kp": _pos("position gains, gains = 'custom' only [1/s^2]"),
                   "kd": _pos("velocity gains, gains = 'custom' only [1/s]"),
                   "alpha": _pos("disturbance observer gains [1/s]"),
                   "theta": _pos("high-gain observer gains [1/s]"),
                   "hgo_uses_tauhat": Field("bool", "feed the DO estimate into the HGO (DESIGN.md section 6)"),
                   "rate_hz": Field("number", "sample rate of the embedded controller [Hz]; absent: continuous",
                                    0.0, True, optional=True),
                   "discretization": Field("choice", "the embedded observers' integration over one sample",
                                           choices=("rk4", "euler")),
                   "precision": Field("choice", "the embedded controller's floating type", choices=("double", "float")),
                   "observer": Field("choice", "state observer: the HGO of eq. (27), or the filtered HGO "
                                               "(embedded controller, controller.rate_hz)", choices=("hgo", "filtered-hgo")),
                   "do": Field("choice", "disturbance observer: eq. (12) in acceleration units, or the "
                                         "generalized-momentum observer in torque units", choices=("acceleration", "momentum"))},
    "initial": {"x": Field("vector", "plant state [q1, q1dot, q2, q2dot, ...]", size=2),
                "xhat": Field("vector", "HGO estimate [qhat1, what1, qhat2, what2, ...]", size=2, optional=True)},
    "interaction": {"delay": Field("choice", "delay model of the foot force: first-order Taylor (eq. 7-8), "
                                             "the exact delayed angles from the history, or none (r = 0)",
                                   choices=("taylor", "exact", "none")),
                    "k": Field("matrix", "k[i][j]: stiffness of joint i's angle in force j (x, y) [N/rad]"),
                    "r": Field("matrix", "r[i][j]: delay of joint i's angle in force j [s]", 0.0)},
    "disturbance": {"tau_load": Field("joints", "load torque step [N m]"),
                    "t_on": Field("number", "onset of interaction and load [s]", 0.0)},
    "simulation": {"h": _pos("RK4 step [s]", "number"), "duration": _pos("simulated time [s]", "number")},
    "sensor": {"quantization_rad": Field("number", "encoder resolution [rad] (0: ideal)", 0.0),
               "noise_std_rad": Field("number", "standard deviation of the angle noise [rad]", 0.0),
               "seed": Field("number", "seed of the angle noise", 0.0)},
}

OPTIONAL_SECTIONS = ("plant", "sensor", "actuator")
FRICTION_DEFAULTS = {"friction_b": [0.0] * N_JOINTS, "friction_fc": [0.0] * N_JOINTS, "friction_eps": 0.01}
#: what only the full 2-DoF build has; other models run the ideal plant and the continuous controller
FULL_BUILD_ONLY = ("model = 'paper'", "[plant] friction", "[actuator]", "[sensor]", "controller.rate_hz",
                   "controller.do = 'momentum'", "controller.observer = 'filtered-hgo'", "interaction.delay = 'exact'")


class Where:
    """Where a value came from, for messages: a file, or an override."""

    def __init__(self, source):
        self.source = source

    def fail(self, key, message):
        raise ScenarioError(f"{self.source}: {key}: {message}")


def _is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _check_number(where, key, f, v):
    if not _is_number(v):
        where.fail(key, f"expected a number ({f.doc}), got {type(v).__name__} {v!r}")
    if not math.isfinite(v):
        where.fail(key, f"must be finite, got {v!r}")
    if f.low is not None and (v <= f.low if f.strict else v < f.low):
        where.fail(key, f"must be {'>' if f.strict else '>='} {f.low:g} ({f.doc}), got {v!r}")
    return float(v)


def _check(where, key, f, v, n=N_JOINTS):
    """The validated, normalised value of one key; n: the joints of the scenario's model."""
    if f.kind == "str":
        if not isinstance(v, str):
            where.fail(key, f"expected a string, got {type(v).__name__} {v!r}")
        return v
    if f.kind == "choice":
        if v not in f.choices:
            where.fail(key, f"{v!r} is not allowed; allowed: {', '.join(map(repr, f.choices))}")
        return v
    if f.kind == "bool":
        if not isinstance(v, bool):
            where.fail(key, f"expected true or false, got {v!r}")
        return v
    if f.kind == "number":
        return _check_number(where, key, f, v)
    size = f.size * n
    if f.kind == "joints" and _is_number(v):
        v = [v] * size
    if f.kind in ("joints", "vector"):
        if not isinstance(v, list) or len(v) != size:
            extra = " (or one number for all joints)" if f.kind == "joints" else ""
            where.fail(key, f"expected a list of {size} numbers{extra} ({f.doc}), got {v!r}")
        return [_check_number(where, f"{key}[{i}]", f, e) for i, e in enumerate(v)]
    if f.kind == "matrix":
        if not (isinstance(v, list) and len(v) == n and all(isinstance(r, list) and len(r) == 2 for r in v)):
            where.fail(key, f"expected {n} rows of 2 numbers ({f.doc}), got {v!r}")
        return [[_check_number(where, f"{key}[{i}][{j}]", f, e) for j, e in enumerate(r)] for i, r in enumerate(v)]
    raise AssertionError(f.kind)


def _unknown(where, key, valid):
    near = difflib.get_close_matches(key.rsplit(".", 1)[-1], [k.rsplit(".", 1)[-1] for k in valid], n=3, cutoff=0.5)
    near = [k for k in valid if k.rsplit(".", 1)[-1] in near] or sorted(valid)[:6]
    where.fail(key, f"unknown key; nearest valid: {', '.join(near)}")


def _all_keys():
    keys = []
    for k, f in SCHEMA.items():
        keys += [f"{k}.{s}" for s in f] if isinstance(f, dict) else [k]
    return keys


def _merge(where, base, doc):
    """Validate doc against SCHEMA and lay it over base (a full document)."""
    if not isinstance(doc, dict):
        where.fail("(document)", "expected a table of keys")
    model_file = _check(where, "model_file", SCHEMA["model_file"], doc.get("model_file", base["model_file"]))
    n = MODEL_FILES[model_file]["n"]
    out = copy.deepcopy(base)
    if model_file != base["model_file"]:
        # the values the document keeps must fit the new model's joints
        for key, section in base.items():
            for sub, v in (section.items() if isinstance(section, dict) else ()):
                if SCHEMA[key][sub].kind in ("joints", "vector", "matrix") and sub not in doc.get(key, {}):
                    _check(where, f"{key}.{sub}", SCHEMA[key][sub], v, n)
    for key, value in doc.items():
        spec = SCHEMA.get(key)
        if spec is None:
            _unknown(where, key, _all_keys() + list(SCHEMA))
        if isinstance(spec, dict):
            if not isinstance(value, dict):
                where.fail(key, f"expected a [{key}] section (a table), got {value!r}")
            section = out.setdefault(key, {})
            for sub, v in value.items():
                if sub not in spec:
                    _unknown(where, f"{key}.{sub}", [f"{key}.{s}" for s in spec])
                section[sub] = _check(where, f"{key}.{sub}", spec[sub], v, n)
        else:
            out[key] = _check(where, key, spec, value, n)
    return out


def parse_override(text):
    """'section.key=value' -> (key path, value); value is TOML, or a bare string."""
    key, sep, raw = text.partition("=")
    key, raw = key.strip(), raw.strip()
    if not sep or not key or not raw:
        raise ScenarioError(f"--set {text!r}: expected KEY=VALUE, e.g. controller.alpha=20")
    try:
        value = tomllib.loads(f"v = {raw}")["v"]
    except tomllib.TOMLDecodeError:
        if raw[0] in "[{\"'" or not raw.replace("-", "").replace("_", "").isalnum():
            raise ScenarioError(f"--set {text!r}: cannot parse value {raw!r} (TOML: 20, [8, 8], true, "
                                f"\"paper\")") from None
        value = raw
    parts = key.split(".")
    if len(parts) > 2 or not all(parts):
        raise ScenarioError(f"--set {text!r}: key must be NAME or SECTION.NAME")
    _check_safe("--set", {parts[-1]: value} if parts == ["name"] else {"v": value}, key)
    return parts, value


def _overrides_doc(overrides):
    doc = {}
    for item in overrides or ():
        parts, value = parse_override(item) if isinstance(item, str) else item
        if len(parts) == 1:
            doc[parts[0]] = value
        else:
            section = doc.setdefault(parts[0], {})
            if not isinstance(section, dict):
                raise ScenarioError(f"--set {'.'.join(parts)}: {parts[0]} is not a section")
            section[parts[1]] = value
    return doc


def scenario_dir():
    """The folder of the bundled scenarios (scenarios/ in the repository)."""
    return resources.files("exogen.scenarios")


def available():
    """Names of the bundled scenarios."""
    return sorted(p.name[:-5] for p in scenario_dir().iterdir() if p.name.endswith(".toml"))


def _read(name_or_path):
    """(source, text) of a scenario: a path (a .toml suffix or a path separator) or a bundled name."""
    s = str(name_or_path)
    if isinstance(name_or_path, os.PathLike) or s.endswith(".toml") or "/" in s or os.sep in s:
        p = Path(s)
        try:
            return str(p), p.read_text(encoding="utf-8")
        except (FileNotFoundError, NotADirectoryError):
            raise ScenarioError(f"{p}: no such scenario file") from None
        except IsADirectoryError:
            raise ScenarioError(f"{p}: is a folder, not a scenario file") from None
        except UnicodeDecodeError as e:
            raise ScenarioError(f"{p}: not UTF-8 text ({e.reason} at byte {e.start})") from None
        except (OSError, ValueError) as e:
            raise ScenarioError(f"{p}: cannot read it ({getattr(e, 'strerror', None) or e})") from None
    res = scenario_dir() / f"{s}.toml"
    if not res.is_file():
        raise ScenarioError(f"unknown scenario {s!r}; available: {', '.join(available())} "
                            f"(a file needs a .toml suffix or a path separator)")
    return f"scenarios/{s}.toml", res.read_text(encoding="utf-8")


def _defaults():
    return {"name": "custom", "description": "", "mode": "nominal", "model": "lagrangian", "gains": "chen",
            "model_file": FULL_BUILD, "parameters": {}, "reference": {},
            "controller": {"hgo_uses_tauhat": False, "discretization": "rk4", "precision": "double",
                           "do": "acceleration", "observer": "hgo"},
            "initial": {}, "interaction": {"delay": "taylor"}, "disturbance": {}, "simulation": {}}


def load_scenario(name_or_path, overrides=None):
    """Read a scenario by name (scenarios/NAME.toml) or path, apply `--set` overrides, validate.

    overrides: strings 'section.key=value', or a dict {section: {key: value}}.
    """
    source, text = _read(name_or_path)
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise ScenarioError(f"{source}: not valid TOML: {e}") from None
    _check_safe(source, doc)
    if not overrides:
        return from_document(doc, source)
    try:
        from_document(doc, source)
    except ScenarioError:
        return from_document(doc, source, overrides)     # the overrides may complete the file
    try:
        return from_document(doc, source, overrides)
    except ScenarioError as e:
        # the file alone is valid: what fails is the overrides', so blame them
        msg = str(e)
        raise ScenarioError("--set: " + msg[len(source) + 2:] if msg.startswith(f"{source}: ") else msg) from None


def _check_safe(source, doc, key=None):
    """Integers too large for a float, and an unsafe scenario name (it becomes a folder name)."""
    huge = huge_int(doc)
    if huge:
        raise ScenarioError(f"{source}: {key or huge}: integer too large for a float; allowed: finite numbers")
    name = doc.get("name") if isinstance(doc, dict) else None
    if isinstance(name, str) and name_problem(name):
        raise ScenarioError(f"{source}: name: {name_problem(name)}")


def _touches(overrides, sections):
    """Do the overrides set a key of one of these sections?"""
    if isinstance(overrides, dict):
        return any(k in sections for k in overrides)
    return any(isinstance(o, str) and o.strip().split(".")[0] in sections for o in overrides or ())


def check_t_on(sc, overrides=None):
    """ScenarioError if disturbance.t_on is after the end of the run (the CLIs' check: a shorter run
    through the API is fine); it blames --set when the overrides set either key's section."""
    if sc.t_on > sc.duration:
        source = "--set" if _touches(overrides, ("disturbance", "simulation")) else sc.source
        raise ScenarioError(f"{source}: disturbance.t_on: {sc.t_on:g} s is after the end of the run "
                            f"(simulation.duration = {sc.duration:g} s); allowed 0 <= t_on <= duration")


def from_document(doc, source="<document>", overrides=None):
    """Validate a scenario document (a dict as tomllib gives) and overrides into a Scenario."""
    data = _merge(Where(source), _defaults(), doc)
    return Scenario(data=_apply_overrides(data, overrides), source=source)


def _apply_overrides(data, overrides):
    ov = overrides if isinstance(overrides, dict) else _overrides_doc(overrides)
    return _merge(Where("--set"), data, ov)


def gains(kind, Tp):
    """(kp, kd) of a gain set: Chen's kp = 10/(3 Tp^2), kd = 5/(2 Tp), or the paper's print."""
    if kind == "chen":
        return 10.0 / (3.0 * Tp**2), 5.0 / (2.0 * Tp)
    return 2.5 / Tp, 3.3 / Tp**2


@dataclass(frozen=True)
class Scenario:
    """A validated scenario: `data` is the fully resolved document."""

    data: dict
    source: str = "<document>"
    _params: np.ndarray = field(default=None, repr=False, compare=False)

    def __post_init__(self):
        self._require()
        object.__setattr__(self, "_params", self._build_params())
        self._validate()

    # names -----------------------------------------------------------------
    @property
    def name(self):
        return self.data["name"]

    @property
    def mode(self):
        """Closed loop: 'nominal', 'do-full-state' or 'hgo-do'."""
        return self.data["mode"]

    @property
    def momentum(self):
        """Does the DO run as the generalized-momentum observer (controller.do = "momentum")?"""
        return self.has_do and self.data["controller"]["do"] == "momentum"

    @property
    def kernel_mode(self):
        return MODES[self.mode] + ("_momentum" if self.momentum else "")

    @property
    def model(self):
        return self.data["model"]

    @property
    def model_file(self):
        """The chain: a name from models/ (exogen.scenario.MODEL_FILES)."""
        return self.data["model_file"]

    @property
    def full(self):
        """Does the scenario run on the full 2-DoF build (exogen._core) rather than its model's namespace?"""
        return self.model_file == FULL_BUILD

    @property
    def n_joints(self):
        return MODEL_FILES[self.model_file]["n"]

    @property
    def parameters(self):
        """[parameters]: the controller's model (and the plant's, unless [plant] says otherwise), the
        model file's numbers where the scenario gives none."""
        dflt = MODEL_FILES[self.model_file]["defaults"]
        return {**{k: dflt[k] for k in LINK}, **self.data["parameters"]}

    @property
    def has_do(self):
        return self.mode != "nominal"

    @property
    def has_hgo(self):
        return self.mode == "hgo-do"

    @property
    def h(self):
        return self.data["simulation"]["h"]

    @property
    def duration(self):
        return self.data["simulation"]["duration"]

    @property
    def t_on(self):
        return self.data["disturbance"]["t_on"]

    @property
    def rate_hz(self):
        """Sample rate of the embedded controller, or None for the continuous-time controller."""
        return self.data["controller"].get("rate_hz")

    @property
    def n_steps(self):
        return int(round(self.duration / self.h))

    @property
    def k_on(self):
        return int(round(self.t_on / self.h))

    # checks ----------------------------------------------------------------
    def _require(self):
        for key, spec in SCHEMA.items():
            if isinstance(spec, dict):
                if key in OPTIONAL_SECTIONS:
                    continue
                for sub in spec:
                    if sub in ("kp", "kd") or spec[sub].optional or (sub == "Tp" and self.data["gains"] == "custom"):
                        continue
                    if key == "parameters" or (key, sub) == ("interaction", "k"):
                        continue                 # the model file's numbers (models/NAME.toml)
                    if sub not in self.data.get(key, {}):
                        raise ScenarioError(f"{self.source}: {key}.{sub}: missing ({spec[sub].doc})")
        fail = Where(self.source).fail
        c = self.data["controller"]
        for k in ("kp", "kd"):
            if self.data["gains"] == "custom" and k not in c:
                fail(f"controller.{k}", "missing: gains = 'custom' needs controller.kp and controller.kd")
            if self.data["gains"] != "custom" and k in c:
                fail(f"controller.{k}", f"only used with gains = 'custom' (gains is {self.data['gains']!r})")

    def _validate(self):
        fail = Where(self.source).fail
        c = self.data["controller"]
        if not self.full:
            self._validate_namespace()
        for section in ("parameters", "plant"):
            link = {**self.parameters, **{k: v for k, v in self.data.get(section, {}).items() if k in LINK}}
            for i in range(self.n_joints):
                if link["d"][i] > link["l"][i]:
                    fail(f"{section}.d[{i}]", f"centre of mass beyond the link: d = {link['d'][i]:g} > "
                                              f"l = {link['l'][i]:g}; allowed 0 < d <= l")
        h, T = self.h, self.duration
        if h > T:
            fail("simulation.h", f"step {h:g} s is longer than the duration {T:g} s; allowed 0 < h <= duration")
        if T / h > MAX_STEPS:
            fail("simulation.h", f"duration / h = {T / h:.3g} steps; allowed at most {MAX_STEPS:.0e}")
        if abs(T / h - round(T / h)) > 1e-9 * max(1.0, T / h):
            fail("simulation.duration", f"{T:g} s is not a whole number of steps h = {h:g} s")
        if abs(self.t_on / h - round(self.t_on / h)) > 1e-9 * max(1.0, self.t_on / h):
            fail("disturbance.t_on", f"{self.t_on:g} s is not on the step grid (a multiple of h = {h:g} s)")
        rate = c.get("rate_hz")
        if rate is not None:
            n_sub = 1.0 / (rate * h)
            if abs(n_sub - round(n_sub)) > 1e-9 * max(1.0, n_sub) or round(n_sub) < 1:
                fail("controller.rate_hz", f"sample period 1/{rate:g} s is not a whole number of steps h = {h:g} s")
            if self.model != "lagrangian":
                fail("controller.rate_hz", "the embedded controller uses the derived model: needs model = 'lagrangian'")
            if c["do"] != "acceleration":
                fail("controller.do", "the embedded controller has the acceleration-unit DO: needs do = 'acceleration'")
        elif c["observer"] != "hgo":
            fail("controller.observer", "the filtered HGO runs in the embedded controller: set controller.rate_hz")
        elif self.data.get("sensor"):
            fail("sensor", "the sensor model applies to the sampled-data controller: set controller.rate_hz")
        if self.data["interaction"]["delay"] == "exact":
            if rate is not None or c["do"] != "acceleration" or extended(self._params):
                fail("interaction.delay", "'exact' runs the ideal plant and actuator with the acceleration DO and "
                                          "the continuous controller: no [plant] friction, [actuator], "
                                          "controller.do = 'momentum' or controller.rate_hz with it")
        sensor = self.data.get("sensor", {})
        if "seed" in sensor and sensor["seed"] != int(sensor["seed"]):
            fail("sensor.seed", f"expected a whole number, got {sensor['seed']!r}")
        for key, used in (("alpha", self.has_do), ("theta", self.has_hgo)):
            for i, g in enumerate(c[key]):
                if used and h * g > RK4_REAL_BOUND:
                    fail(f"controller.{key}[{i}]", f"h*{key} = {h * g:.4g} is past RK4's stability bound "
                                                   f"{RK4_REAL_BOUND:.4f}; allowed {key} <= {RK4_REAL_BOUND / h:.4g} "
                                                   f"at h = {h:g} s")

    def _validate_namespace(self):
        """A model other than the full build runs the ideal plant with the continuous controller."""
        fail = Where(self.source).fail
        c, d = self.data["controller"], self.data
        used = [("model", d["model"] != "lagrangian"),
                ("plant", any(k not in LINK for k in d.get("plant", {}))), ("actuator", bool(d.get("actuator"))),
                ("sensor", bool(d.get("sensor"))), ("controller.rate_hz", c.get("rate_hz") is not None),
                ("controller.do", c["do"] != "acceleration"), ("controller.observer", c["observer"] != "hgo"),
                ("interaction.delay", d["interaction"]["delay"] == "exact")]
        for key, on in used:
            if on:
                fail(key, f"model_file {self.model_file!r} has the ideal plant, the derived model and the "
                          f"continuous controller; {', '.join(FULL_BUILD_ONLY)} need model_file = {FULL_BUILD!r}")

    # what the kernels take -------------------------------------------------
    @property
    def kp_kd(self):
        c = self.data["controller"]
        if self.data["gains"] == "custom":
            return np.array(c["kp"]), np.array(c["kd"])
        kp, kd = gains(self.data["gains"], c["Tp"])
        return np.full(self.n_joints, kp), np.full(self.n_joints, kd)

    def _build_params(self):
        n = self.n_joints
        p = np.zeros((), dtype=PARAMS_DTYPE if self.full else _chain.params_dtype(self.model_file))
        base = self.parameters
        plant = {**base, **self.data.get("plant", {})}
        for where, link in (("plant", plant), ("ctrl", base)):
            for k in ("m", "l", "d", "I", "g"):
                p[where][k] = link[k]
        c = self.data["controller"]
        p["kp"], p["kd"] = self.kp_kd
        p["alpha"], p["theta"] = c["alpha"], c["theta"]
        r = self.data["reference"]
        p["ref_amp"], p["ref_freq"], p["ref_offset"] = r["amp"], r["freq"], r["offset"]
        ia = self.data["interaction"]
        p["k"] = ia.get("k", MODEL_FILES[self.model_file]["defaults"]["k"])
        p["r"] = np.zeros((n, 2)) if ia["delay"] == "none" else ia["r"]
        p["tau_load"] = self.data["disturbance"]["tau_load"]
        p["t_on"] = self.t_on
        p["hgo_uses_tauhat"] = 1.0 if c["hgo_uses_tauhat"] else 0.0
        if not self.full:
            return p
        for k, default in FRICTION_DEFAULTS.items():
            p[k] = plant.get(k, default)
        p["tau_max"] = self.data.get("actuator", {}).get("tau_max", [np.inf] * N_JOINTS)
        return p

    def params(self):
        """The kernels' parameter record, a fresh copy: exogen.PARAMS_DTYPE on the full build, else
        exogen._chain.params_dtype(model_file)."""
        return self._params.copy()

    def initial_state(self, params=None):
        """Closed-loop initial state: x, then xhat (hgo-do), then the DO's state with a zero estimate.

        That is z = -alpha w for the DO of eq. (12), xi = M(q) w for the
        momentum observer, at the controller's (q, w) and model. params: a
        record to take alpha and the model from (default: the scenario's), or
        a record array (N,) for one state per record, (N, states).
        """
        p = self._params if params is None else np.asarray(params)
        if p.ndim == 1:
            if self.momentum:
                return np.stack([self.initial_state(r) for r in p])
            x = self.initial_state()
            out = np.repeat(x[None], len(p), axis=0)
            if self.has_do:
                out[:, -self.n_joints:] = self._do_state(p, x)
            return out
        x = np.array(self.data["initial"]["x"])
        xhat = np.array(self.data["initial"].get("xhat", [0.0] * 2 * self.n_joints))
        if self.mode == "nominal":
            return x
        obs = self._do_state(p, np.concatenate([x, xhat]))
        return np.concatenate([x, obs] if self.mode == "do-full-state" else [x, xhat, obs])

    def _do_state(self, p, x):
        """The DO's initial state with a zero estimate, from record(s) p and x = [x, xhat, ...]."""
        n = self.n_joints
        xc = x[:2 * n] if self.mode == "do-full-state" else x[2 * n:4 * n]
        if self.momentum:
            own = p.copy()
            own["plant"] = p["ctrl"]
            return kernel(f"{self.model}_M", xc[0::2], own).reshape(N_JOINTS, N_JOINTS) @ xc[1::2]
        return -p["alpha"] * xc[1::2]

    def replace(self, overrides):
        """A new Scenario with overrides ('section.key=value' strings or a dict) applied."""
        return Scenario(data=_apply_overrides(self.data, overrides), source=self.source)

    def to_toml(self):
        """The fully resolved document as TOML text, the model file's defaults written out."""
        data = copy.deepcopy(self.data)
        data["parameters"] = self.parameters
        data["interaction"].setdefault("k", MODEL_FILES[self.model_file]["defaults"]["k"])
        data["initial"].setdefault("xhat", [0.0] * 2 * self.n_joints)
        lines = []
        for key, value in data.items():
            if not isinstance(value, dict):
                lines.append(f"{key} = {_toml_value(value)}")
        for key, value in data.items():
            if isinstance(value, dict) and value:
                lines.append(f"\n[{key}]")
                lines += [f"{k} = {_toml_value(v)}" for k, v in value.items()]
        return "\n".join(lines) + "\n"


def _toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, list):
        return "[" + ", ".join(_toml_value(e) for e in v) + "]"
    return repr(float(v))
