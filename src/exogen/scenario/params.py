"""A scenario's parameter record and initial state: what the compiled kernels take (docs/design.md 2-7); the
rules a record array must meet at the scenario's step (models.record holds those that need no scenario)."""
import math

import numpy as np

from . import wearer
from .. import models
from ..models.record import _first_bad, check_values, friction_defaults
from .schema import RK4_REAL_BOUND


def gains(kind, Tp):
    """(kp, kd) of a gain set: Chen's kp = 10/(3 Tp^2), kd = 5/(2 Tp), or the paper's print; (nan, nan) where
    Tp^2 leaves the doubles (it overflows or underflows to 0), which the scenario then refuses."""
    try:
        if kind == "chen":
            return 10.0 / (3.0 * Tp**2), 5.0 / (2.0 * Tp)
        return 2.5 / Tp, 3.3 / Tp**2
    except ArithmeticError:
        return math.nan, math.nan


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
    for where, link in wearer.links(scenario).items():
        for k in models.LINK_KEYS:
            p[where][k] = link[k]
    plant = wearer.links(scenario)["plant"]
    c = scenario.data["controller"]
    p["kp"], p["kd"] = kp_kd(scenario)
    p["alpha"], p["theta"] = c["alpha"], c["theta"]
    r = scenario.data["reference"]
    if r.get("kind", "sine") == "sine":          # the other kinds are not in the record (exogen.scenario.desired)
        p["ref_amp"], p["ref_freq"], p["ref_offset"] = r["amp"], r["freq"], r["offset"]
    ia = scenario.data["interaction"]
    p["k"] = ia.get("k", models.meta(scenario.model_file)["defaults"]["k"])
    p["r"] = np.zeros((n, 2)) if ia["delay"] == "none" else ia["r"]
    p["tau_load"] = scenario.data["disturbance"]["tau_load"]
    p["t_on"] = scenario.t_on
    p["hgo_uses_tauhat"] = 1.0 if c["hgo_uses_tauhat"] else 0.0
    for k, default in friction_defaults(n).items():
        p[k] = plant.get(k, default)
    p["tau_max"] = scenario.data.get("actuator", {}).get("tau_max", [np.inf] * n)
    wearer.apply(scenario, p)                    # the wearer's segments strapped to the links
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
    """Check batch records as a scenario's own record is checked: check_values, then the gains inside RK4's
    stability bound at the scenario's h and t_on within [0, duration] or +inf (never); the scenario's own
    t_on too, which simulate() runs even after the end (the API's rule; the CLIs refuse it)."""
    _, c, col = check_values(params)
    h, T = scenario.h, scenario.duration
    for key in ("alpha", "theta"):
        _first_bad("params", f"{key}: must be in (0, {RK4_REAL_BOUND / h:.4g}] at h = {h:g} s (RK4's "
                             f"stability bound)", ((h * c[col[key]] > RK4_REAL_BOUND) | (c[col[key]] <= 0)).T)
    t_on = c[col["t_on"]]
    _first_bad("params", f"t_on: must be within [0, {T:g}] s (simulation.duration) or +inf (never), or the "
                         f"scenario's own {scenario.t_on:g} s", ((t_on > T) & (t_on != np.inf) & (t_on != scenario.t_on)).T)
