"""The variables of an exogen FMU and the C configuration of its FMI layer (exogen_fmu_config.h).

Real value references: the scenario's parameter record (NAME_params, every
double in C order) first, then the FMU's own numbers and its inputs and
outputs, one array in the C layer (exogen_fmi2.c). Each kind exposes the
part of the record it uses; the rest keeps the scenario's numbers.
"""
from dataclasses import dataclass

import numpy as np

from .. import models
from ..names import entry
from ..sim import sampled

KINDS = ("closed-loop", "controller", "plant")

#: unit and description of each record field (the generated meta gives the rest of the text)
UNITS = {"m": "kg", "l": "m", "d": "m", "d_perp": "m", "I": "kg.m2", "g": "m/s2", "kp": "1/s2", "kd": "1/s",
         "alpha": "1/s", "theta": "1/s", "ref_amp": "rad", "ref_freq": "rad/s", "ref_offset": "rad", "k": "N/rad",
         "r": "s", "tau_load": "N.m", "t_on": "s", "friction_b": "N.m.s/rad", "friction_fc": "N.m", "friction_eps": "rad/s",
         "tau_max": "N.m"}

#: record fields each kind exposes as parameters; FIXED: set before initialization only
FIELDS = {
    "closed-loop": ("plant", "ctrl", "kp", "kd", "alpha", "theta", "ref_amp", "ref_freq", "ref_offset", "k", "r",
                    "tau_load", "t_on", "friction_b", "friction_fc", "friction_eps", "tau_max"),
    "controller": ("ctrl", "kp", "kd", "alpha", "theta", "ref_amp", "ref_freq", "ref_offset", "tau_max"),
    "plant": ("plant", "k", "r", "tau_load", "t_on", "friction_b", "friction_fc", "friction_eps", "tau_max"),
}
FIXED = ("r", "t_on")

#: the FMU's own Reals after the record: (name, entries per joint or 1 for one)
OWN = (("h", 1), ("Ts", 1), ("quantization", 1), ("x0", 2), ("xhat0", 2), ("q", 1), ("qdot", 1), ("tau", 1),
       ("tau_d", 1), ("q_d", 1), ("qdot_d", 1), ("qddot_d", 1))


@dataclass
class Var:
    """One model variable of modelDescription.xml."""

    name: str
    vr: int
    causality: str
    variability: str
    unit: str
    description: str
    start: float = None
    type: str = "Real"


def offsets(n_params, J):
    """{own name: first value reference} and the number of Reals."""
    out, at = {}, n_params
    for name, per in OWN:
        out[name] = at
        at += per * J if name not in ("h", "Ts", "quantization") else 1
    return out, at


def _entries(dtype, prefix=""):
    """(C name parts, field, index) of every double of a record dtype, in memory order."""
    for name in dtype.names:
        sub, _ = dtype.fields[name]
        if sub.names:
            yield from ((f"{name}.{n}", f, i) for n, f, i in _entries(sub))
            continue
        shape = sub.shape
        for i in np.ndindex(shape) if shape else [()]:
            yield name, name.split(".")[-1], i


def _docs(meta):
    """{field: description} of the generated record and link fields."""
    docs = {f: d for f, _, d in meta["param_fields"]}
    docs.update({f: d for f, _, d in meta["model_fields"]})
    return docs


def record_vars(sc, kind):
    """The record's exposed entries as parameters (start: the scenario's numbers)."""
    m = models.model(sc.model_file)
    flat = np.ascontiguousarray(sc.params()).reshape(-1).view(np.float64)
    docs, joints, out = _docs(m.meta), m.joints, []
    for vr, (name, field, index) in enumerate(_entries(m.dtype)):
        top = name.split(".")[0]
        if top not in FIELDS[kind] or name == "hgo_uses_tauhat":
            continue
        where = {"plant": "plant: ", "ctrl": "controller's model: "}.get(top, "")
        joint = f", joint {index[0] + 1} ({joints[index[0]]})" if index and index[0] < len(joints) else ""
        comp = f", force {'xy'[index[1]]}" if len(index) == 2 else ""
        out.append(Var(entry(name, index), vr, "parameter", "fixed" if top in FIXED else "tunable",
                       UNITS[field], f"{where}{docs[field]}{joint}{comp}", float(flat[vr])))
    return out


def _per_joint(name, vr, joints, causality, variability, unit, text, starts=None):
    """name.format(i=1..n) (exogen.names: q{i}dot -> q1dot, ...) at value references vr.., one per joint."""
    return [Var(name.format(i=i + 1), vr + i, causality, variability, unit, f"{text}, joint {i + 1} ({j})",
                None if starts is None else float(starts[i])) for i, j in enumerate(joints)]


def _initial_vars(sc, at, kind, joints):
    """The fixed initial states: the plant's x(0) and the observers' xhat(0), as exogen.simulate starts them."""
    x0 = np.array(sc.data["initial"]["x"], dtype=float)
    xhat0 = np.array(sc.data["initial"].get("xhat", [0.0] * 2 * len(joints)), dtype=float)
    out = []
    if kind != "controller":
        for i, j in enumerate(joints):
            out += [Var(f"q{i + 1}_0", at["x0"] + 2 * i, "parameter", "fixed", "rad",
                        f"initial angle, joint {i + 1} ({j})", float(x0[2 * i])),
                    Var(f"q{i + 1}dot_0", at["x0"] + 2 * i + 1, "parameter", "fixed", "rad/s",
                        f"initial angular velocity, joint {i + 1} ({j})", float(x0[2 * i + 1]))]
    if kind != "plant" and sc.has_hgo:
        for i, j in enumerate(joints):
            out += [Var(f"q{i + 1}hat_0", at["xhat0"] + 2 * i, "parameter", "fixed", "rad",
                        f"initial HGO angle estimate, joint {i + 1} ({j})", float(xhat0[2 * i])),
                    Var(f"q{i + 1}dothat_0", at["xhat0"] + 2 * i + 1, "parameter", "fixed", "rad/s",
                        f"initial HGO velocity estimate, joint {i + 1} ({j})", float(xhat0[2 * i + 1]))]
    return out


def own_vars(sc, kind, at):
    """The FMU's own parameters, inputs and outputs by kind."""
    joints = models.model(sc.model_file).joints
    x0 = np.array(sc.data["initial"]["x"], dtype=float)
    out = []
    if kind != "controller":
        out.append(Var("h", at["h"], "parameter", "fixed", "s", "RK4 step of the plant (simulation.h)", sc.h))
    if kind != "plant":
        out.append(Var("Ts", at["Ts"], "parameter", "fixed", "s", "sample period of the embedded controller "
                       "(1 / controller.rate_hz; a state-feedback law without a rate: h)", sc.sample_period))
        out.append(Var("quantization", at["quantization"], "parameter", "tunable", "rad",
                       "encoder resolution of the measured angles (sensor.quantization_rad; 0: none)",
                       float(sc.data.get("sensor", {}).get("quantization_rad", 0.0))))
    out += _initial_vars(sc, at, kind, joints)
    io = _per_joint
    if kind == "plant":
        out += io("tau{i}", at["tau"], joints, "input", "continuous", "N.m", "applied joint torque, held over a "
                  "communication step", np.zeros(len(joints)))
    if kind == "controller":
        out += io("q{i}", at["q"], joints, "input", "continuous", "rad", "measured joint angle", x0[0::2])
        if sampled.config(sc) in ("NOMINAL", "DO"):
            out += io("q{i}dot", at["qdot"], joints, "input", "continuous", "rad/s", "measured joint velocity",
                      x0[1::2])
        for own, name, unit, text in (("q_d", "q{i}_d", "rad", "reference angle"),
                                      ("qdot_d", "q{i}dot_d", "rad/s", "reference velocity"),
                                      ("qddot_d", "q{i}ddot_d", "rad/s2", "reference acceleration")):
            out += io(name, at[own], joints, "input", "continuous", unit, f"{text} (read when reference_inputs "
                      f"is true; else the scenario's sine at the FMU's time)", np.zeros(len(joints)))
        out += io("tau{i}", at["tau"], joints, "output", "continuous", "N.m", "torque to hold until the next sample")
    else:
        out += io("q{i}", at["q"], joints, "output", "continuous", "rad", "joint angle")
        out += io("q{i}dot", at["qdot"], joints, "output", "continuous", "rad/s", "joint angular velocity")
    if kind == "closed-loop":
        out += io("tau{i}", at["tau"], joints, "output", "continuous", "N.m", "applied torque (the sample's, held)")
        out += io("tau{i}_d", at["tau_d"], joints, "output", "continuous", "N.m",
                  "disturbance torque on the plant (interaction and load)")
    return out


@dataclass
class Layout:
    """Every variable of one FMU and what the C layer needs to know of them."""

    variables: list
    booleans: list
    offsets: dict
    n_reals: int
    n_params: int
    start: np.ndarray
    causality: str


def layout(sc, kind):
    """The FMU's variables (record parameters, own numbers, inputs, outputs) and its Real array."""
    if kind not in KINDS:
        raise ValueError(f"kind: {kind!r}; allowed: {', '.join(KINDS)}")
    m = models.model(sc.model_file)
    n_params = m.meta["n_params"]
    at, n_reals = offsets(n_params, m.n)
    variables = record_vars(sc, kind) + own_vars(sc, kind, at)
    start = np.zeros(n_reals)
    start[:n_params] = np.ascontiguousarray(sc.params()).reshape(-1).view(np.float64)
    x0 = np.array(sc.data["initial"]["x"], dtype=float)
    start[at["x0"]:at["x0"] + 2 * m.n] = x0
    start[at["xhat0"]:at["xhat0"] + 2 * m.n] = sc.data["initial"].get("xhat", [0.0] * 2 * m.n)
    code = ["x"] * n_reals
    for v in variables:
        start[v.vr] = v.start if v.start is not None else start[v.vr]
        code[v.vr] = {"input": "i", "output": "o"}.get(v.causality) or v.variability[0]
    booleans = []
    if kind == "controller":
        booleans.append(Var("reference_inputs", 0, "parameter", "fixed", None, "true: the reference from the "
                            "inputs q1_d, q1dot_d, q1ddot_d, ...; false: the scenario's sine reference", False, "Boolean"))
    return Layout(variables, booleans, at, n_reals, n_params, start, "".join(code))
