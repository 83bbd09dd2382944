"""Results as tables: a run's signals by name and unit, as pandas DataFrames and xarray Datasets.

The names are exogen.names' scheme (q1, q1dot, q1hat, q1dothat, q1_d, tau1_d,
...: joints from 1), mapped from the generated layouts (exogen.model(NAME)
.states(mode), .outputs, the embedded controller's log); the units are SI
(docs/design.md section 1) from UNITS, the one unit table, keyed by a name
without its joint number. pandas and xarray are optional extras, imported only
here, on use.
"""
import importlib
import re

import numpy as np

from .. import models
from ..names import entry, public

#: unit of each signal, by its name without the joint number (q1dot -> qdot); metrics of the tracking error
UNITS = {"t": "s", "q": "rad", "qdot": "rad/s", "q_d": "rad", "qdot_d": "rad/s", "qhat": "rad", "qdothat": "rad/s",
         "z": "rad/s^2", "xi": "N m s", "eta": "rad", "u": "N m", "tau": "N m", "tau_d": "N m",
         "tauhat": "rad/s^2", "tauhat_d": "N m", "tau_w": "N m", "iae": "rad s", "ise": "rad^2 s", "rmse": "rad",
         "iae_on": "rad s", "ise_on": "rad^2 s", "rmse_on": "rad", "t_diverged": "s", "diverged": ""}
EXTRAS = {"pandas": "pandas", "xarray": "xarray"}


def unit(name: str) -> str:
    """The unit of a signal name (q1dothat -> rad/s, final_q2 -> rad), from UNITS; KeyError if unknown."""
    return UNITS[re.sub(r"\d+", "", name.removeprefix("final_"))]


def doc_unit(doc: str) -> str:
    """The unit a generated or schema field's text states, as in 'link masses [kg]' ('' when none)."""
    found = re.findall(r" \[([^\[\]]+)\]", doc)
    return found[-1] if found else ""


def need(module: str, what: str):
    """Import an optional extra, or ImportError in one line naming it: pip install 'exogen[EXTRA]'."""
    try:
        return importlib.import_module(module)
    except ImportError:
        raise ImportError(f"{what} needs {module}: pip install 'exogen[{EXTRAS[module]}]'") from None


def named(result) -> list:
    """[(name, array)] of a Result's named signals, in trajectory.csv's order (t first)."""
    m = models.model(result.scenario.model_file)
    out = [("t", result.t)]
    for field, names in array_columns(m.n).items():
        arr = getattr(result, field)
        if arr is not None:
            out += [(name, arr[:, k]) for k, name in enumerate(names)]
    return out


def array_columns(n: int) -> dict:
    """{Result field: the public names of its columns} for n joints, in trajectory.csv's order."""
    per_joint = {"x": ("q{i}", "q{i}dot"), "x_ref": ("q{i}_d", "q{i}dot_d"), "xhat": ("q{i}hat", "q{i}dothat"),
                 "tauhat": ("tau{i}hat",), "tauhat_d": ("tau{i}hat_d",), "tau": ("tau{i}",), "tau_d": ("tau{i}_d",),
                 "tau_w": ("tau{i}_w",)}
    return {field: [p.format(i=i + 1) for i in range(n) for p in patterns] for field, patterns in per_joint.items()}


def state_names(result) -> list:
    """Names of the columns of result.state: the closed loop's (continuous), or x then the controller's log
    (controller.rate_hz, docs/design.md section 10.5)."""
    sc = result.scenario
    m = models.model(sc.model_file)
    if not sc.sampled:
        return [public(name) for name in m.states(sc.kernel_mode)]
    return array_columns(m.n)["x"] + [public(name) for name in m.log_names()]


def signals(result) -> list:
    """[(name, unit, array)]: the named signals, then the entries of result.state not already among them
    (the DO state z or xi, and a sampled run's eta)."""
    cols = named(result)
    have = {name for name, _ in cols}
    cols += [(name, result.state[:, k]) for k, name in enumerate(state_names(result)) if name not in have]
    return [(name, unit(name), arr) for name, arr in cols]


def _about(scenario) -> dict:
    return {"scenario": scenario.name, "model_file": scenario.model_file, "model": scenario.model,
            "mode": scenario.mode}


def result_frame(result):
    """Result.to_pandas(): a DataFrame indexed by t [s], one column per signal, units in attrs["units"]."""
    pd = need("pandas", "Result.to_pandas()")
    cols = signals(result)
    index = pd.Index(np.asarray(result.t), name="t")
    df = pd.DataFrame({name: arr for name, _, arr in cols[1:]}, index=index, copy=True)
    df.attrs.update(_about(result.scenario), units={name: u for name, u, _ in cols})
    return df


def result_dataset(result):
    """Result.to_xarray(): a Dataset over dimension t, one variable per signal, each with attrs["units"].

    Every attribute is a string, so the Dataset writes to netCDF with any engine; the mode is "scenario_mode"
    (scipy's netcdf_file, xarray's default writer, keeps "mode" for itself)."""
    xr = need("xarray", "Result.to_xarray()")
    cols = signals(result)
    data = {name: ("t", np.array(arr), {"units": u}) for name, u, arr in cols[1:]}
    about = _about(result.scenario)
    about["scenario_mode"] = about.pop("mode")
    return xr.Dataset(data, coords={"t": ("t", np.array(result.t), {"units": "s"})}, attrs=about)


def record_columns(params, model_file: str) -> list:
    """[(name, unit, array (N,))] of a batch's parameter records, flattened: plant.m1, kp2, k1_y, t_on."""
    info = models.meta(model_file)
    docs = {f: doc for f, _, doc in info["param_fields"]}
    docs.update({f"{where}.{f}": doc for where in ("plant", "ctrl") for f, _, doc in info["model_fields"]})
    out = []
    for name in params.dtype.names:
        sub = params[name]
        inner = [(f"{name}.{f}", sub[f]) for f in sub.dtype.names] if sub.dtype.names else [(name, sub)]
        for key, arr in inner:
            for idx in np.ndindex(arr.shape[1:]):
                out.append((entry(key, idx), doc_unit(docs[key]), arr[(slice(None), *idx)]))
    return out


def batch_frame(batch, params: str = "varied"):
    """BatchResult.to_pandas(): one row per run (index "run"): parameters, metrics, divergence, final state."""
    pd = need("pandas", "BatchResult.to_pandas()")
    if params not in ("varied", "all"):
        raise ValueError(f"params: {models.shown(params)} is not allowed; allowed: 'varied', 'all'")
    sc = batch.scenario
    if sc is None:
        raise ValueError("BatchResult.to_pandas() needs the batch's scenario: a BatchResult of simulate_batch()")
    cols = [c for c in record_columns(batch.params, sc.model_file)
            if params == "all" or not np.all(c[2] == c[2][:1])]
    cols += [(name, unit(name), arr) for name, arr in batch.metric_columns().items()]
    cols += [("diverged", "", batch.diverged), ("t_diverged", "s", batch.t_diverged)]
    names = [public(name) for name in models.model(sc.model_file).states(sc.kernel_mode)]
    cols += [(f"final_{name}", unit(name), batch.final_state[:, k]) for k, name in enumerate(names)]
    df = pd.DataFrame({name: np.array(arr) for name, _, arr in cols},
                      index=pd.RangeIndex(len(batch.params), name="run"))
    df.attrs.update(_about(sc), units={name: u for name, u, _ in cols})
    return df
