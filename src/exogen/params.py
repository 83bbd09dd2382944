"""Parameter records and initial states of a scenario: what the compiled kernels take (docs/design.md 2-7)."""
import functools
import math

import numpy as np

from . import models, wearer
from .bounds import LINK_BOUNDS, allowed
from .errors import ScenarioError
from .schema import RK4_REAL_BOUND


def friction_defaults(n):
    """[plant] friction when a scenario gives none: no viscous, no Coulomb friction."""
    return {"friction_b": [0.0] * n, "friction_fc": [0.0] * n, "friction_eps": 0.01}


def extended(params):
    """Does a record need the extended closed loops (plant friction or a finite actuator limit)? For a
    record array (N,), a bool per record."""
    p = np.asarray(params)
    axes = tuple(range(p.ndim, p["tau_max"].ndim))
    need = (np.any(p["friction_b"] != 0, axis=axes) | np.any(p["friction_fc"] != 0, axis=axes)
            | np.any(np.isfinite(p["tau_max"]), axis=axes))
    return bool(need) if p.ndim == 0 else need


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


def links(scenario):
    """{plant, ctrl: {m, l, d, d_perp, I, g}}: the exoskeleton's links of the plant ([parameters] under
    [plant]) and of the controller's model ([parameters]), the wearer's segments not attached."""
    base = scenario.parameters
    return {"plant": {**base, **scenario.data.get("plant", {})}, "ctrl": base}


def build_params(scenario):
    """The kernels' parameter record of a scenario: scenario -> record, the one place a key becomes a field."""
    n = scenario.n_joints
    p = np.zeros((), dtype=models.params_dtype(scenario.model_file))
    for where, link in links(scenario).items():
        for k in models.LINK_KEYS:
            p[where][k] = link[k]
    plant = links(scenario)["plant"]
    c = scenario.data["controller"]
    p["kp"], p["kd"] = kp_kd(scenario)
    p["alpha"], p["theta"] = c["alpha"], c["theta"]
    r = scenario.data["reference"]
    if r.get("kind", "sine") == "sine":          # the other kinds are not in the record (exogen.desired)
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


def _first_bad(where, name, bad):
    """ScenarioError naming the first record whose row of `bad` (N, ...) holds a True."""
    if bad.any():
        rows = np.flatnonzero(bad.reshape(len(bad), -1).any(axis=1))
        raise ScenarioError(f"{where}[{rows[0]}]: {name}")


@functools.lru_cache(maxsize=None)
def _fields(dtype):
    """(label, first column, end column) of each entry of a record of doubles (models.params_dtype), in
    record order: its columns in the records' flat view."""
    out = []
    for name in dtype.names:
        base, kind = dtype.fields[name][1] // 8, dtype[name]
        for sub in kind.names or (None,):
            start = base + (0 if sub is None else kind.fields[sub][1] // 8)
            size = (kind if sub is None else kind[sub]).itemsize // 8
            out.append((name if sub is None else f"{name}.{sub}", start, start + size))
    return tuple(out)


def _first_bad_entry(fields, bad, says):
    """ScenarioError naming the first of `fields` (record order) with a True in its columns of bad (columns,
    N), and its first record: params[run]: label: says(label)."""
    hit = bad.any(axis=1)
    first = next((f for f in fields if hit[f[1]:f[2]].any()), None) if hit.any() else None
    if first is not None:
        label, a, b = first
        raise ScenarioError(f"params[{np.flatnonzero(bad[a:b].any(axis=0))[0]}]: {label}: {says(label)}")


def _link_bounds(fields, c, col):
    """The link parameters and g of both models within exogen.bounds.LINK_BOUNDS."""
    for where in ("plant", "ctrl"):
        for key, (lo, hi, _, what) in LINK_BOUNDS.items():
            label = f"{where}.{key}"
            _first_bad_entry(tuple(f for f in fields if f[0] == label), (c < lo) | (c > hi),
                             lambda _: f"{what} must be within {allowed(key)} (physical bounds)")


def check_values(params):
    """The rules of a parameter record (or record array) that need no scenario: finite (tau_max may be
    +inf, no limit; t_on +inf, never), the links and g within their physical bounds (exogen.bounds),
    t_on >= 0; ScenarioError naming the first bad run and field. Every public call that
    takes a record runs it (models.check_record). The rules test the records' columns (c, one row of N per
    column); the naming runs only where one fails."""
    p = np.ascontiguousarray(np.atleast_1d(params))
    fields = _fields(p.dtype)
    c = np.ascontiguousarray(p.view(np.float64).reshape(len(p), -1).T)
    col = {label: slice(a, b) for label, a, b in fields}
    bad = ~np.isfinite(c)
    bad[col["tau_max"]] = np.isnan(c[col["tau_max"]]) | (c[col["tau_max"]] <= 0)     # +inf: no limit
    bad[col["t_on"]] = np.isnan(c[col["t_on"]]) | (c[col["t_on"]] == -np.inf)          # +inf: never
    _first_bad_entry(fields, bad, lambda label: "must be finite" + {"tau_max": " and > 0 (or +inf: no limit)",
                                                                    "t_on": " (or +inf: never)"}.get(label, ""))
    _first_bad("params", "t_on: must be >= 0 s", (c[col["t_on"]] < 0).T)
    _link_bounds(fields, c, col)
    return p, c, col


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
