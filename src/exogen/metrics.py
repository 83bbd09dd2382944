"""Performance indices of eq. (30)-(32): IAE, ISE, RMSE per channel, over a run and after t_on."""
import numpy as np

from .models import native

#: The paper's Table 2 (disturbance estimation, section 6.3), for magnitudes it does not state.
PAPER_TABLE_2 = {"IAE": 1.49, "ISE": 0.84, "RMSE": 0.20}


def indices(t, e):
    """IAE = int |e| dt (30), ISE = int e^2 dt (31), RMSE = sqrt(mean e^2) (32), per column of e.

    The compiled metrics of the batch (exogen._native.indices), on stored samples.
    """
    t = np.ascontiguousarray(t, dtype=float)
    e = np.ascontiguousarray(np.asarray(e, dtype=float).reshape(len(t), -1))
    iae, ise, rmse = native().indices(t, e)
    return {"IAE": iae.tolist(), "ISE": ise.tolist(), "RMSE": rmse.tolist()}


def channels(result):
    """The error signals a run has: tracking always, velocity estimate with an HGO, disturbance with a DO."""
    out = {"tracking error q - q_d [rad]": result.error}
    if result.xhat is not None:
        out["velocity estimate error what - qdot [rad/s]"] = result.xhat[:, 1::2] - result.x[:, 1::2]
    if result.tauhat_d is not None:
        out["disturbance estimate error tau_d - tauhat_d [N m]"] = result.tau_d - result.tauhat_d
    return out


SATURATION = "actuator saturation"


def saturation(result):
    """Per joint, the fraction of samples with the torque at its limit (None without actuator.tau_max)."""
    params = result.scenario.params()
    if "tau_max" not in params.dtype.names:
        return None
    tau_max = params["tau_max"]
    if not np.isfinite(tau_max).any():
        return None
    return (np.abs(result.tau) >= tau_max * (1 - 1e-12)).mean(axis=0).tolist()


def metrics(result):
    """{channel: {"whole run": indices, "t >= t_on": indices}} for the result's channels.

    With actuator.tau_max, also {"actuator saturation": {"fraction of samples at the limit": [j1, j2]}}.
    """
    t, t_on = result.t, result.scenario.t_on
    after = t >= t_on
    out = {}
    for name, e in channels(result).items():
        out[name] = {"whole run": indices(t, e)}
        if after.any():
            out[name]["t >= t_on"] = indices(t[after], e[after])
    sat = saturation(result)
    if sat is not None:
        out[SATURATION] = {"fraction of samples at the limit": sat}
    return out


WIDTH = 100


def table(m):
    """The metrics as a text table of at most WIDTH columns: a heading per channel (the paper's Table 2 beside
    the disturbance's), a row per window and joint."""
    rows = [f"{'signal, window':24s} {'joint':>5s} {'IAE':>12s} {'ISE':>12s} {'RMSE':>12s}"]
    for name, windows in m.items():
        if name == SATURATION:
            continue
        paper = "  (paper Table 2: IAE {IAE}, ISE {ISE}, RMSE {RMSE})".format(**PAPER_TABLE_2)
        rows.append(name + (paper if name.startswith("disturbance") else ""))
        for window, ix in windows.items():
            rows += [f"  {window:22s} {j + 1:5d} {ix['IAE'][j]:12.4g} {ix['ISE'][j]:12.4g} {ix['RMSE'][j]:12.4g}"
                     for j in range(len(ix["IAE"]))]
    if SATURATION in m:
        frac = m[SATURATION]["fraction of samples at the limit"]
        rows.append(f"{SATURATION}: share of the samples with the torque at its limit")
        rows += [f"  {'':22s} {j + 1:5d} {100 * f:10.1f} %" for j, f in enumerate(frac)]
    return "\n".join(rows)
