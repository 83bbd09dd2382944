"""Scenarios: TOML files of docs/design.md section 7, validated into a `Scenario`.

A scenario document has top-level keys (name, description, mode, model,
gains) and sections ([parameters], [plant], [reference], [controller],
[initial], [interaction], [disturbance], [simulation]). Every key is checked
against SCHEMA: unknown keys, wrong types and out-of-range values raise
ScenarioError with a one-line message naming the key and what is allowed.
"""
import copy
import math
import os
import tomllib
from dataclasses import dataclass, field
from importlib import resources
from typing import Any, Sequence

import numpy as np
import tomli_w

from . import assist, desired
from .. import models
from ..errors import ScenarioError
from ..safety import huge_int, is_path, name_problem, read_named
from .params import build_params, initial_state
from .schema import (DEFAULT_MODEL, LINK, MAX_STEPS, MODES, OPTIONAL_SECTIONS, RK4_REAL_BOUND, SCHEMA, Where, _all_keys,
                     _check, _unknown)

#: --set strings 'section.key=value', or a {section: {key: value}} document
Overrides = Sequence[str] | dict[str, Any] | None


def _merge(where, base, doc):
    """Validate doc against SCHEMA and lay it over base (a full document)."""
    if not isinstance(doc, dict):
        where.fail("(document)", "expected a table of keys")
    model_file = _check(where, "model_file", SCHEMA["model_file"], doc.get("model_file", base["model_file"]))
    try:
        n = models.meta(model_file)["n"]
    except models.ModelError as e:
        where.fail("model_file", str(e))
    out = copy.deepcopy(base)
    if model_file != base["model_file"]:
        # the values the document keeps must fit the new model's joints
        for key, section in base.items():
            for sub, v in (section.items() if isinstance(section, dict) else ()):
                if SCHEMA[key][sub].kind in ("joints", "vector", "matrix", "gain", "harmonics", "names") and sub not in doc.get(key, {}):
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


def available() -> list[str]:
    """Names of the bundled scenarios."""
    return sorted(p.name[:-5] for p in scenario_dir().iterdir() if p.name.endswith(".toml"))


def _read(name_or_path):
    """(source, text, folder) of a scenario: a path (a .toml suffix or a path separator) or a bundled name;
    folder: where the files it names (reference.file) are."""
    return read_named(name_or_path, scenario_dir(), "scenario", "scenarios", available())


def _defaults():
    return {"name": "custom", "description": "", "mode": "nominal", "model": "lagrangian", "gains": "chen",
            "model_file": DEFAULT_MODEL, "parameters": {}, "reference": {},
            "controller": {"hgo_uses_tauhat": False, "discretization": "rk4", "precision": "double",
                           "do": "acceleration", "observer": "hgo"},
            "initial": {}, "interaction": {"delay": "taylor"}, "disturbance": {}, "simulation": {}}


def load_scenario(name_or_path: str | os.PathLike[str], overrides: Overrides = None) -> "Scenario":
    """Read a scenario by name (scenarios/NAME.toml) or path, apply `--set` overrides, validate.

    overrides: strings 'section.key=value', or a dict {section: {key: value}}.
    """
    source, text, folder = _read(name_or_path)
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise ScenarioError(f"{source}: not valid TOML: {e}") from None
    _check_safe(source, doc)
    if not overrides:
        return from_document(doc, source, folder=folder)
    try:
        from_document(doc, source, folder=folder)
    except ScenarioError:
        return from_document(doc, source, overrides, folder)     # the overrides may complete the file
    try:
        return from_document(doc, source, overrides, folder)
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


def _off_grid(x, h):
    """Is x >= 0 not a whole number of steps h > 0 (to 1e-9)? Never an ArithmeticError: an x / h beyond
    the doubles (inf) or an h * rate that underflows to 0 is off the grid."""
    n = x / h if h > 0 else math.inf
    return not math.isfinite(n) or abs(n - round(n)) > 1e-9 * max(1.0, n)


def check_t_on(sc, overrides=None):
    """ScenarioError if disturbance.t_on is after the end of the run (the CLIs' check: a shorter run
    through the API is fine); it blames --set when the overrides set either key's section."""
    if sc.t_on > sc.duration:
        source = "--set" if _touches(overrides, ("disturbance", "simulation")) else sc.source
        raise ScenarioError(f"{source}: disturbance.t_on: {sc.t_on:g} s is after the end of the run "
                            f"(simulation.duration = {sc.duration:g} s); allowed 0 <= t_on <= duration")


def from_document(doc: dict[str, Any], source: str = "<document>", overrides: Overrides = None,
                  folder: str | None = None) -> "Scenario":
    """Validate a scenario document (a dict as tomllib gives) and overrides into a Scenario; folder: where
    the files it names are (reference.file; default the current folder)."""
    _check_safe(source, doc)
    folder = folder or os.getcwd()
    data = _merge(Where(source, folder), _defaults(), doc)
    return Scenario(data=_apply_overrides(data, overrides), source=source, folder=folder)


def _unpickled(data, source, folder, params, text):
    """A pickled Scenario (Scenario.__reduce__): its model file where this machine has the same bytes."""
    if text is not None:
        from ..models.cache import local_copy
        data = {**data, "model_file": local_copy(data["model_file"], text)}
    sc = object.__new__(Scenario)
    for name, value in (("data", data), ("source", source), ("folder", folder), ("_params", params),
                        ("cache", {})):
        object.__setattr__(sc, name, value)
    return sc


def _apply_overrides(data, overrides):
    ov = overrides if isinstance(overrides, dict) else _overrides_doc(overrides)
    _check_safe("--set", ov)
    return _merge(Where("--set", os.getcwd()), data, ov)


@dataclass(frozen=True)
class Scenario:
    """A validated scenario: `data` is the fully resolved document."""

    data: dict
    source: str = "<document>"
    #: the folder the files it names are read from (reference.file)
    folder: str = "."
    _params: np.ndarray = field(default=None, repr=False, compare=False)  # type: ignore[arg-type]  # __post_init__
    #: what checks of this (immutable) scenario found, so that they run once (stability.check)
    cache: dict = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self):
        self._require()
        desired.from_scenario(self)
        object.__setattr__(self, "_params", build_params(self))
        self._validate()

    def __reduce__(self):
        """Pickled with the bytes of the model file it names by path, so that a process on another machine
        (a Dask worker) that lacks the file builds the same model into its own cache (cache.local_copy)."""
        text = open(self.model_file, "rb").read() if is_path(self.model_file) else None
        return (_unpickled, (self.data, self.source, self.folder, self._params, text))

    # names -----------------------------------------------------------------
    @property
    def name(self) -> str:
        return self.data["name"]

    @property
    def mode(self) -> str:
        """Closed loop: 'nominal', 'do-full-state' or 'hgo-do'."""
        return self.data["mode"]

    @property
    def momentum(self) -> bool:
        """Does the DO run as the generalized-momentum observer (controller.do = "momentum")?"""
        return self.has_do and self.data["controller"]["do"] == "momentum"

    @property
    def kernel_mode(self) -> str:
        return MODES[self.mode] + ("_momentum" if self.momentum else "")

    @property
    def loop_mode(self) -> str:
        """The closed loop the run integrates: the plant with the held torque (driven) for sampled-data runs."""
        return "driven" if self.sampled else self.kernel_mode

    @property
    def state_feedback(self) -> bool:
        """Is the law state feedback (controller.mode = "state-feedback", docs/state-feedback.md)?"""
        return self.data["controller"].get("mode", "flatness") == "state-feedback"

    @property
    def sampled(self) -> bool:
        """Does a sampled-data law run (controller.rate_hz, or state feedback, every h without a rate)?"""
        return self.rate_hz is not None or self.state_feedback

    @property
    def sample_period(self) -> float:
        """The sampled law's period: 1 / controller.rate_hz, else h."""
        return self.h if self.rate_hz is None else 1.0 / self.rate_hz

    @property
    def model(self) -> str:
        return self.data["model"]

    @property
    def model_file(self) -> str:
        """The chain: a shipped model's name, or a model file's absolute path (exogen.model takes either)."""
        return self.data["model_file"]

    @property
    def n_joints(self) -> int:
        return models.meta(self.model_file)["n"]

    @property
    def parameters(self) -> dict[str, Any]:
        """[parameters]: the controller's model (and the plant's, unless [plant] says otherwise), the
        model file's numbers where the scenario gives none."""
        dflt = models.meta(self.model_file)["defaults"]
        return {**{k: dflt[k] for k in LINK}, **self.data["parameters"]}

    @property
    def has_do(self) -> bool:
        return self.mode != "nominal"

    @property
    def has_hgo(self) -> bool:
        return self.mode == "hgo-do"

    @property
    def h(self) -> float:
        return self.data["simulation"]["h"]

    @property
    def duration(self) -> float:
        return self.data["simulation"]["duration"]

    @property
    def t_on(self) -> float:
        return self.data["disturbance"]["t_on"]

    @property
    def rate_hz(self) -> float | None:
        """Sample rate of the embedded controller, or None for the continuous-time controller."""
        return self.data["controller"].get("rate_hz")

    @property
    def n_steps(self) -> int:
        return int(round(self.duration / self.h))

    @property
    def k_on(self) -> int:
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
        if self.model not in models.meta(self.model_file)["variants"]:
            fail("model", f"{self.model!r}: model_file {self.model_file!r} has the variants "
                          f"{', '.join(map(repr, models.meta(self.model_file)['variants']))} (the printed "
                          f"eq. (2)-(3) exists for the paper's leg only)")
        h, T = self.h, self.duration
        if h > T:
            fail("simulation.h", f"step {h:g} s is longer than the duration {T:g} s; allowed 0 < h <= duration")
        if T / h > MAX_STEPS:
            fail("simulation.h", f"duration / h = {T / h:.3g} steps; allowed at most {MAX_STEPS:.0e}")
        if _off_grid(T, h):
            fail("simulation.duration", f"{T:g} s is not a whole number of steps h = {h:g} s")
        if _off_grid(self.t_on, h):
            fail("disturbance.t_on", f"{self.t_on:g} s is not on the step grid (a multiple of h = {h:g} s)")
        kp, kd = self._params["kp"], self._params["kd"]
        if not (np.all(np.isfinite(kp) & (kp > 0)) and np.all(np.isfinite(kd) & (kd > 0))):
            fail("controller.Tp" if self.data["gains"] != "custom" else "controller.kp",
                 f"gives the gains kp = {kp.tolist()}, kd = {kd.tolist()}; allowed: finite gains > 0")
        rate = c.get("rate_hz")
        if rate is not None and (_off_grid(1.0, rate * h) or 1.0 / (rate * h) < 0.5):
            fail("controller.rate_hz", f"sample period 1/{rate:g} s is not a whole number of steps h = {h:g} s")
        self._validate_feedback()
        if self.sampled:
            why = "controller.rate_hz" if rate is not None else "controller.mode"
            if self.model != "lagrangian":
                fail(why, "the embedded controller uses the derived model: needs model = 'lagrangian'")
            if c["do"] != "acceleration":
                fail("controller.do", "the embedded controller has the acceleration-unit DO: needs do = 'acceleration'")
        elif c["observer"] != "hgo":
            fail("controller.observer", "the filtered HGO runs in the embedded controller: set controller.rate_hz")
        elif self.data.get("sensor"):
            fail("sensor", "the sensor model applies to the sampled-data controller: set controller.rate_hz")
        sensor = self.data.get("sensor", {})
        if "seed" in sensor and sensor["seed"] != int(sensor["seed"]):
            fail("sensor.seed", f"expected a whole number, got {sensor['seed']!r}")
        assist.check(self, fail)
        for key, used in (("alpha", self.has_do), ("theta", self.has_hgo)):
            for i, g in enumerate(c[key]):
                if used and h * g > RK4_REAL_BOUND:
                    fail(f"controller.{key}{i + 1}", f"h*{key} = {h * g:.4g} is past RK4's stability bound "
                                                     f"{RK4_REAL_BOUND:.4f}; allowed {key} <= {RK4_REAL_BOUND / h:.4g} "
                                                     f"at h = {h:g} s")

    # what the kernels take -------------------------------------------------
    def _validate_feedback(self):
        """controller.mode = "state-feedback"'s keys: K given, each key only where it is used."""
        fail, c = Where(self.source).fail, self.data["controller"]
        keys = ("K", "x_eq", "u_eq", "feedback", "feedforward", "do_feedforward")
        if not self.state_feedback:
            for k in keys:
                if k in c:
                    fail(f"controller.{k}", "only used with controller.mode = 'state-feedback'")
            return
        if "K" not in c:
            fail("controller.K", f"missing: controller.mode = 'state-feedback' needs K ({self.n_joints} rows of "
                                 f"{2 * self.n_joints} numbers)")
        for k in ("x_eq", "u_eq"):
            if k in c and c.get("feedforward") == "reference":
                fail(f"controller.{k}", "only used with feedforward = 'none' (feedforward = 'reference' moves "
                                        "the operating point along the reference)")
        if c.get("feedback") == "hgo" and not self.has_hgo:
            fail("controller.feedback", f"'hgo' needs the HGO: mode = 'hgo-do' (mode is {self.mode!r})")
        if c.get("do_feedforward") and not self.has_do:
            fail("controller.do_feedforward", "needs the DO: mode = 'do-full-state' or 'hgo-do' (mode is 'nominal')")

    def params(self) -> np.ndarray:
        """The kernels' parameter record, a fresh copy (dtype exogen.model(model_file).dtype)."""
        return self._params.copy()

    def initial_state(self, params: np.ndarray | None = None) -> np.ndarray:
        """Closed-loop initial state: x, then xhat (hgo-do), then the DO's state with a zero estimate
        (params.initial_state); params: a record, or a record array (N,) for one state per record."""
        return initial_state(self, self._params if params is None else np.asarray(params))

    def replace(self, overrides: Overrides) -> "Scenario":
        """A new Scenario with overrides ('section.key=value' strings or a dict) applied."""
        return Scenario(data=_apply_overrides(self.data, overrides), source=self.source, folder=self.folder)

    def to_toml(self) -> str:
        """The fully resolved document as TOML text (tomli-w), the model file's defaults written out."""
        data = copy.deepcopy(self.data)
        data["parameters"] = self.parameters
        data["interaction"].setdefault("k", models.meta(self.model_file)["defaults"]["k"])
        data["initial"].setdefault("xhat", [0.0] * 2 * self.n_joints)
        return tomli_w.dumps({k: v for k, v in data.items() if v != {}})
