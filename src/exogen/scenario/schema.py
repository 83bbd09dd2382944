"""The scenario schema: every key of a scenario document, its kind, range and meaning (docs/design.md 7).

Checked by exogen.scenario; the key reference in docs/ is written from it.
"""
import difflib
import math
from dataclasses import dataclass
from typing import Any

from .. import models
from ..bounds import LINK_BOUNDS, allowed
from ..errors import ScenarioError
from ..names import entry

#: the model file a scenario runs unless it names one (the paper's leg)
DEFAULT_MODEL = "exo2"
#: RK4's stability bound on the negative real axis: |h lambda| <= 2.785...
RK4_REAL_BOUND = 2.785293563405282
MODES = {"nominal": "nominal", "do-full-state": "do_full_state", "hgo-do": "hgo_do"}
GAIN_SETS = ("chen", "paper-literal", "custom")
MAX_STEPS = 10**9


@dataclass(frozen=True)
class Field:
    """One scenario key: its kind, its allowed range and its meaning."""

    kind: str            # "str", "choice", "bool", "number", "joints", "vector", "matrix", "gain", "harmonics", "names"
    doc: str
    low: float = None    # numbers: inclusive lower bound unless strict
    strict: bool = False
    choices: tuple = ()
    size: int = 1        # joints, vector, matrix rows: this many per joint of the scenario's model
    optional: bool = False
    high: float = None   # numbers: inclusive upper bound


def _pos(doc, kind="joints"):
    return Field(kind, doc, 0.0, True)


def _link(key, doc, kind="joints", optional=False):
    """A link key within its physical bounds (exogen.bounds)."""
    lo, hi, _, _ = LINK_BOUNDS[key]
    return Field(kind, f"{doc}, within {allowed(key)}", lo, high=hi, optional=optional)


LINK = {"m": _link("m", "link masses [kg]"), "l": _link("l", "link lengths [m]"),
        "d": _link("d", "centre of mass along the link from the proximal joint [m], either side"),
        "d_perp": _link("d_perp", "centre of mass across the link [m], positive on the side the link turns to "
                                  "as its angle grows (docs/design.md section 1); default: the model file's",
                        optional=True),
        "I": _link("I", "link inertias about the centre of mass [kg m^2]"), "g": _link("g", "gravity [m/s^2]", "number")}

SCHEMA: dict[str, Any] = {
    "name": Field("str", "scenario name"),
    "description": Field("str", "what the scenario shows"),
    "mode": Field("choice", "closed loop", choices=tuple(MODES)),
    "model": Field("choice", "model variant (docs/design.md section 2)", choices=("lagrangian", "paper")),
    "model_file": Field("model", "the chain: a shipped model's name, or a model file's path (relative to the "
                                 "scenario file): its joints and the defaults of [parameters] and interaction.k",
                        choices=models.names()),
    "gains": Field("choice", "gain set (docs/design.md section 5)", choices=GAIN_SETS),
    "parameters": LINK,
    "plant": {**LINK, "friction_b": Field("joints", "unmodelled viscous friction b [N m s/rad]", 0.0),
              "friction_fc": Field("joints", "unmodelled Coulomb friction Fc [N m], as Fc tanh(qdot/eps)", 0.0),
              "friction_eps": _pos("velocity scale eps of the smooth Coulomb term [rad/s]", "number")},
    "actuator": {"tau_max": _pos("actuator limit |tau| <= tau_max [N m]; absent: none")},
    "reference": {"kind": Field("choice", "the reference q_d (docs/references.md): amp sin(freq t) + offset, a "
                                          "Fourier series, a recorded table, or the recorded walking cycle (gait)",
                                  choices=("sine", "fourier", "table", "gait"),
                                  optional=True),
                  "amp": Field("joints", "sine: reference amplitude [rad]", optional=True),
                  "freq": Field("joints", "sine: reference frequency; fourier: the base frequency (one number) "
                                          "[rad/s]", optional=True),
                  "offset": Field("joints", "sine: reference offset [rad]", optional=True),
                  "a0": Field("joints", "fourier: mean angle a0 per joint [rad]", optional=True),
                  "a": Field("harmonics", "fourier: a[i][k], cosine coefficient of harmonic k + 1 of joint i [rad]",
                             optional=True),
                  "b": Field("harmonics", "fourier: b[i][k], sine coefficient of harmonic k + 1 of joint i [rad]",
                             optional=True),
                  "file": Field("str", "table: CSV of t [s], then q_d [rad] per joint, or an OpenSim .mot / .sto "
                                       "motion file, relative to the scenario's folder", optional=True),
                  "periodic": Field("bool", "table: repeat it with period t_last - t_first", optional=True),
                  "columns": Field("names", "table, a .mot / .sto file: its column of each joint (e.g. "
                                            "hip_flexion_r, knee_angle_r)", optional=True),
                  "signs": Field("joints", "table: +1 or -1 per joint, the file's sign convention against the "
                                           "model's joint (default 1)", optional=True),
                  "cycle_s": Field("number", "gait: the walking cycle's duration, repeated (default 1.1) [s]", 0.0,
                                   True, optional=True),
                  "blend_s": Field("number", "gait: blend from the initial posture into the cycle over "
                                             "[0, blend_s] (default 1.0) [s]", 0.0, optional=True)},
    "controller": {"Tp": _pos("prediction horizon of the gain sets [s]", "number"),
                   "kp": _pos("position gains, gains = 'custom' only [1/s^2]"),
                   "kd": _pos("velocity gains, gains = 'custom' only [1/s]"),
                   "alpha": _pos("disturbance observer gains [1/s]"),
                   "theta": _pos("high-gain observer gains [1/s]"),
                   "hgo_uses_tauhat": Field("bool", "feed the DO estimate into the HGO (docs/design.md section 6)"),
                   "rate_hz": Field("number", "sample rate of the embedded controller [Hz]; absent: continuous",
                                    0.0, True, optional=True),
                   "discretization": Field("choice", "the embedded observers' integration over one sample",
                                           choices=("rk4", "euler")),
                   "precision": Field("choice", "the embedded controller's floating type", choices=("double", "float")),
                   "observer": Field("choice", "state observer: the HGO of eq. (27), or the filtered HGO "
                                               "(embedded controller, controller.rate_hz)", choices=("hgo", "filtered-hgo")),
                   "do": Field("choice", "disturbance observer: eq. (12) in acceleration units, or the "
                                         "generalized-momentum observer in torque units", choices=("acceleration", "momentum")),
                   "assist": Field("choice", "full: the flatness law as derived; as-needed: its feedback and DO "
                                             "bandwidth scaled per gait cycle by Emken et al. (2007)'s error-based "
                                             "law with forgetting (docs/wearer.md; default full)",
                                   choices=("full", "as-needed"), optional=True),
                   "assist_forgetting": Field("number", "as-needed: forgetting factor f of the assistance level, "
                                                        "0 <= f < 1 (default 0.7)", 0.0, optional=True, high=0.999),
                   "assist_gain": Field("number", "as-needed: error gain g of the assistance level per degree of "
                                                  "RMS tracking error over a cycle (default 0.3) [1/deg]", 0.0,
                                        optional=True),
                   "assist_min": Field("number", "as-needed: the lowest assistance level lambda_min, 0 < lambda_min "
                                                 "<= 1 (default 0.1)", 0.0, True, optional=True, high=1.0),
                   "mode": Field("choice", "the control law: the paper's flatness law (eq. 18-19), or state feedback "
                                           "tau = u_eq - K (x - x_eq) sampled every 1/rate_hz, else every h "
                                           "(docs/state-feedback.md); default flatness",
                                 choices=("flatness", "state-feedback"), optional=True),
                   "K": Field("gain", "state-feedback gain: n rows of 2 n numbers on the state [q1, q1dot, q2, "
                                      "q2dot, ...] [N m/rad, N m s/rad]", optional=True),
                   "x_eq": Field("vector", "state feedback's operating point [q1, q1dot, ...] (default 0)", size=2,
                                 optional=True),
                   "u_eq": Field("joints", "state feedback's torque at x_eq [N m] (default 0)", optional=True),
                   "feedback": Field("choice", "what the state feedback is fed: the measured state (the sensor's "
                                               "angles, the plant's velocities) or the HGO's estimate (mode = "
                                               "'hgo-do'); default state", choices=("state", "hgo"), optional=True),
                   "feedforward": Field("choice", "reference: x_eq and u_eq follow the reference, (q_d, qdot_d) and "
                                                  "M qddot_d + c + G of the controller's model at it (computed "
                                                  "torque); default none", choices=("none", "reference"),
                                        optional=True),
                   "do_feedforward": Field("bool", "state feedback minus the DO's estimate M tauhat (eq. 17), as "
                                                   "the flatness law; needs a DO (default false)", optional=True)},
    "initial": {"x": Field("vector", "plant state [q1, q1dot, q2, q2dot, ...]", size=2),
                "xhat": Field("vector", "HGO estimate [q1hat, q1dothat, q2hat, q2dothat, ...]", size=2, optional=True)},
    "interaction": {"delay": Field("choice", "delay model of the foot force: first-order Taylor (eq. 7-8), "
                                             "the exact delayed angles from the history, or none (r = 0)",
                                   choices=("taylor", "exact", "none")),
                    "k": Field("matrix", "k[i][j]: stiffness of joint i's angle in force j (x, y) [N/rad]"),
                    "r": Field("matrix", "r[i][j]: delay of joint i's angle in force j [s]", 0.0)},
    "disturbance": {"tau_load": Field("joints", "load torque step [N m]"),
                    "t_on": Field("number", "onset of interaction and load [s]", 0.0)},
    "wearer": {"mass": Field("number", "the wearer's body mass (exogen.wearer_segments, Winter's Table 4.1; "
                                       "20 to 250) [kg]", 20.0),
               "height": Field("number", "the wearer's height (0.9 to 2.3) [m]", 0.9),
               "capability": Field("joints", "share c_i of the inverse dynamics of the wearer's segments on link i "
                                             "(turning at joint i) their muscles supply, 0 passive to 1 walks alone; "
                                             "one number or one per joint (docs/wearer.md; default 0)", 0.0,
                                   optional=True, high=1.0),
               "capability_end": Field("joints", "the capability at the end of the run: a linear ramp from "
                                                 "wearer.capability (recovery or fatigue), in stairs of 10 ms "
                                                 "(docs/wearer.md); absent: constant", 0.0, optional=True, high=1.0),
               "spasticity": Field("joints", "spastic resistance B (qdot - v tanh(qdot / v)) per joint: its gain B, "
                                             "velocity-dependent above the threshold speed v (docs/wearer.md) "
                                             "[N m s/rad]", 0.0, optional=True),
               "spasticity_speed": Field("number", "the spastic resistance's threshold speed v, one for all joints "
                                                   "[rad/s]", 0.0, True, optional=True),
               "in_model": Field("bool", "the controller's model includes the wearer's segments (default false: "
                                         "model mismatch for the DO)", optional=True),
               "segments": Field("links", "the model's links the wearer's thigh, shank, foot attach to, in that "
                                          "order (default: the links named thigh, shank, foot)", optional=True)},
    "simulation": {"h": _pos("RK4 step [s]", "number"), "duration": _pos("simulated time [s]", "number")},
    "sensor": {"quantization_rad": Field("number", "encoder resolution [rad] (0: ideal)", 0.0),
               "noise_std_rad": Field("number", "standard deviation of the angle noise [rad]", 0.0),
               "seed": Field("number", "seed of the angle noise", 0.0)},
}

OPTIONAL_SECTIONS = ("plant", "sensor", "actuator", "wearer")


class Where:
    """Where a value came from, for messages: a file, or an override."""

    def __init__(self, source, folder=None):
        self.source, self.folder = source, folder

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
    if f.high is not None and v > f.high:
        where.fail(key, f"must be <= {f.high:g} ({f.doc}), got {v!r}")
    return float(v)


def _check(where, key, f, v, n=None):
    """The validated, normalised value of one key; n: the joints of the scenario's model."""
    if f.kind == "str":
        if not isinstance(v, str):
            where.fail(key, f"expected a string, got {type(v).__name__} {v!r}")
        return v
    if f.kind == "choice":
        if v not in f.choices:
            where.fail(key, f"{v!r} is not allowed; allowed: {', '.join(map(repr, f.choices))}")
        return v
    if f.kind == "model":
        if not isinstance(v, str):
            where.fail(key, f"expected a string (a shipped model: {', '.join(f.choices)}, or a model file's "
                            f"path), got {type(v).__name__} {v!r}")
        try:
            return models.resolve(v, where.folder)
        except models.ModelError as e:
            where.fail(key, str(e))
    if f.kind == "links":
        if not (isinstance(v, list) and 1 <= len(v) <= 3 and all(isinstance(e, str) for e in v)):
            where.fail(key, f"expected a list of 1 to 3 link names ({f.doc}), got {v!r}")
        return v
    if f.kind == "names":
        if not (isinstance(v, list) and len(v) == n and all(isinstance(e, str) and e for e in v)):
            where.fail(key, f"expected a list of {n} names, one per joint ({f.doc}), got {v!r}")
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
        return [_check_number(where, entry(key, (i,)), f, e) for i, e in enumerate(v)]
    if f.kind == "harmonics":
        if not (isinstance(v, list) and len(v) == n and all(isinstance(r, list) and r for r in v)
                and len({len(r) for r in v}) == 1):
            where.fail(key, f"expected {n} rows (one per joint) of K >= 1 numbers each ({f.doc}), got {v!r}")
        return [[_check_number(where, f"{key}[{i}][{j}]", f, e) for j, e in enumerate(r)] for i, r in enumerate(v)]
    if f.kind == "gain":
        v = v.tolist() if hasattr(v, "tolist") else v
        if not (isinstance(v, list) and len(v) == n and all(isinstance(r, list) and len(r) == 2 * n for r in v)):
            where.fail(key, f"expected {n} rows of {2 * n} numbers ({f.doc}), got {v!r}")
        return [[_check_number(where, f"{key}[{i}][{j}]", f, e) for j, e in enumerate(r)] for i, r in enumerate(v)]
    if f.kind == "matrix":
        if not (isinstance(v, list) and len(v) == n and all(isinstance(r, list) and len(r) == 2 for r in v)):
            where.fail(key, f"expected {n} rows of 2 numbers ({f.doc}), got {v!r}")
        return [[_check_number(where, entry(key, (i, j)), f, e) for j, e in enumerate(r)] for i, r in enumerate(v)]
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
