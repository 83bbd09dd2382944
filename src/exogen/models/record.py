"""Parameter records: what the compiled kernels take (models.params_dtype), checked before compiled code runs
(docs/design.md 2-7): the rules that need no scenario."""
import functools

import numpy as np

from ..bounds import LINK_BOUNDS, allowed
from ..errors import ScenarioError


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
