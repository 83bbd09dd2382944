"""Parameter records and initial states of a scenario: what the compiled kernels take (docs/design.md 2-7)."""
import numpy as np

from . import models
from .errors import ScenarioError
from .schema import MODEL_FILES, RK4_REAL_BOUND


def friction_defaults(n):
    """[plant] friction when a scenario gives none: no viscous, no Coulomb friction."""
    return {"friction_b": [0.0] * n, "friction_fc": [0.0] * n, "friction_eps": 0.01}


def extended(params):
    """Does a record need the extended closed loops (plant friction or a finite actuator limit)?"""
    p = np.asarray(params)
    return bool(np.any(p["friction_b"] != 0) or np.any(p["friction_fc"] != 0) or np.any(np.isfinite(p["tau_max"])))


def gains(kind, Tp):
    """(kp, kd) of a gain set: Chen's kp = 10/(3 Tp^2), kd = 5/(2 Tp), or the paper's print."""
    if kind == "chen":
        return 10.0 / (3.0 * Tp**2), 5.0 / (2.0 * Tp)
    return 2.5 / Tp, 3.3 / Tp**2


def kp_kd(scenario):
    """(kp, kd) per joint: the gain set's (eq. 18, docs/design.md section 5) or controller.kp, kd."""
    c = scenario.data["controller"]
    if scenario.data["gains"] == "custom":
        return np.array(c["kp"]), np.array(c["kd"])
    kp, kd = gains(scenario.data["gains"], c["Tp"])
    return np.full(scenario.n_joints, kp), np.full(scenario.n_joints, kd)


def build_params(scenario):
    """The kernels' parameter record of a scenario: scenario -> record, the one place a key becomes a field."""
    n = scenario.n_joints
    p = np.zeros((), dtype=models.params_dtype(scenario.model_file))
    base = scenario.parameters
    plant = {**base, **scenario.data.get("plant", {})}
    for where, link in (("plant", plant), ("ctrl", base)):
        for k in ("m", "l", "d", "I", "g"):
            p[where][k] = link[k]
    c = scenario.data["controller"]
    p["kp"], p["kd"] = kp_kd(scenario)
    p["alpha"], p["theta"] = c["alpha"], c["theta"]
    r = scenario.data["reference"]
    p["ref_amp"], p["ref_freq"], p["ref_offset"] = r["amp"], r["freq"], r["offset"]
    ia = scenario.data["interaction"]
    p["k"] = ia.get("k", MODEL_FILES[scenario.model_file]["defaults"]["k"])
    p["r"] = np.zeros((n, 2)) if ia["delay"] == "none" else ia["r"]
    p["tau_load"] = scenario.data["disturbance"]["tau_load"]
    p["t_on"] = scenario.t_on
    p["hgo_uses_tauhat"] = 1.0 if c["hgo_uses_tauhat"] else 0.0
    for k, default in friction_defaults(n).items():
        p[k] = plant.get(k, default)
    p["tau_max"] = scenario.data.get("actuator", {}).get("tau_max", [np.inf] * n)
    return p


def initial_state(scenario, p):
    """Closed-loop initial state: x, then xhat (hgo-do), then the DO's state with a zero estimate.

    That is z = -alpha w for the DO of eq. (12), xi = M(q) w for the
    momentum observer, at the controller's (q, w) and model. p: a record to
    take alpha and the model from, or a record array (N,) for one state per
    record, (N, states).
    """
    if p.ndim == 1:
        if scenario.momentum:
            return np.stack([initial_state(scenario, r) for r in p])
        x = initial_state(scenario, scenario.params())
        out = np.repeat(x[None], len(p), axis=0)
        if scenario.has_do:
            out[:, -scenario.n_joints:] = _do_state(scenario, p, x)
        return out
    x = np.array(scenario.data["initial"]["x"])
    xhat = np.array(scenario.data["initial"].get("xhat", [0.0] * 2 * scenario.n_joints))
    if scenario.mode == "nominal":
        return x
    obs = _do_state(scenario, p, np.concatenate([x, xhat]))
    return np.concatenate([x, obs] if scenario.mode == "do-full-state" else [x, xhat, obs])


def _do_state(scenario, p, x):
    """The DO's initial state with a zero estimate, from record(s) p and x = [x, xhat, ...]."""
    n = scenario.n_joints
    xc = x[:2 * n] if scenario.mode == "do-full-state" else x[2 * n:4 * n]
    if scenario.momentum:
        own = p.copy()
        own["plant"] = p["ctrl"]
        return models.model(scenario.model_file).M(xc[0::2], scenario.model, own) @ xc[1::2]
    return -p["alpha"] * xc[1::2]


def validate_records(scenario, params):
    """Check batch records as a scenario's own record is checked: finite, positive links, d <= l, the
    gains inside RK4's stability bound, t_on >= 0; ScenarioError naming the run and field."""
    p = np.atleast_1d(params)
    h = scenario.h
    for i, rec in enumerate(p):
        where = f"params[{i}]"
        for name in rec.dtype.names:
            for sub in (rec.dtype[name].names or (None,)):
                v = np.asarray(rec[name] if sub is None else rec[name][sub])
                bad = ~np.isfinite(v) if name != "tau_max" else np.isnan(v) | (v <= 0)
                if np.any(bad):
                    raise ScenarioError(f"{where}: {name}{'.' + sub if sub else ''}: must be finite"
                                        f"{' and > 0' if name == 'tau_max' else ''}, got {v.tolist()}")
        for where_m in ("plant", "ctrl"):
            m = rec[where_m]
            if np.any(np.concatenate([m[k] for k in ("m", "l", "d", "I")]) <= 0) or m["g"] <= 0:
                raise ScenarioError(f"{where}: {where_m}: link parameters and g must be > 0")
            if np.any(m["d"] > m["l"]):
                raise ScenarioError(f"{where}: {where_m}.d: centre of mass beyond the link (d > l)")
        for key in ("alpha", "theta"):
            if np.any(h * rec[key] > RK4_REAL_BOUND) or np.any(rec[key] <= 0):
                raise ScenarioError(f"{where}: {key}: must be in (0, {RK4_REAL_BOUND / h:.4g}] at h = {h:g} s "
                                    f"(RK4's stability bound), got {rec[key].tolist()}")
        if not rec["t_on"] >= 0:
            raise ScenarioError(f"{where}: t_on: must be >= 0 s, got {float(rec['t_on'])!r}")
