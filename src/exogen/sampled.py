"""Sampled-data simulation: the plant by RK4 at h, the generated embedded controller at controller.rate_hz.

The controller (generated/exo_controller.c, or exo_controller_f32.c with
controller.precision = "float") sees the angles once per sample period,
optionally with encoder quantization and Gaussian noise ([sensor]), and holds
its torque until the next sample.
"""
import numpy as np

from . import _core


def config(scenario):
    """The embedded configuration of a scenario: NOMINAL, DO, HGO_DO or HGO_DO_FB."""
    if scenario.mode == "nominal":
        return "NOMINAL"
    if scenario.mode == "do-full-state":
        return "DO"
    return "HGO_DO_FB" if scenario.data["controller"]["hgo_uses_tauhat"] else "HGO_DO"


def controller_params(scenario):
    """The embedded controller's parameters (a dict for exogen._core.Controller) from a scenario."""
    p = scenario.params()
    c = scenario.data["controller"]
    out = {k: list(p["ctrl"][k]) for k in ("m", "l", "d", "I")}
    out.update(g=float(p["ctrl"]["g"]), Ts=1.0 / scenario.rate_hz, config=config(scenario),
               method=c["discretization"], observer=c["observer"])
    for k in ("kp", "kd", "alpha", "theta", "ref_amp", "ref_freq", "ref_offset"):
        out[k] = list(p[k])
    return out


def measurement_noise(scenario, n_samples):
    """Angle noise per sample, reproducible from sensor.seed."""
    sensor = scenario.data.get("sensor", {})
    std = sensor.get("noise_std_rad", 0.0)
    if std == 0.0:
        return np.zeros((n_samples, 2))
    return np.random.default_rng(int(sensor.get("seed", 0))).normal(0.0, std, (n_samples, 2))


def run(scenario):
    """(t, x, outputs, log, bad) of the sampled-data closed loop; log: xhat (4), tauhat (2), tauhat_d (2)."""
    n_sub = int(round(1.0 / (scenario.rate_hz * scenario.h)))
    n_samples = scenario.n_steps // n_sub + 1
    x0 = np.array(scenario.data["initial"]["x"])
    xhat0 = np.array(scenario.data["initial"]["xhat"])
    alpha = np.array(scenario.data["controller"]["alpha"])
    # observer state: the scenario's initial estimate, z = -alpha what (tauhat(0) = 0)
    s0 = np.concatenate([xhat0, -alpha * xhat0[1::2]])
    sensor = scenario.data.get("sensor", {})
    t, x, outputs, log, _, bad = _core.run_sampled(
        scenario.model, scenario.params(), controller_params(scenario),
        scenario.data["controller"]["precision"] == "float", x0, s0, scenario.h, scenario.n_steps, n_sub,
        scenario.k_on, measurement_noise(scenario, n_samples), sensor.get("quantization_rad", 0.0))
    return t, x, outputs, log, bad
