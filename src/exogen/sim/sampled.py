"""The embedded controller (generated NAME_controller.c, _f32.c) from Python, and sampled-data runs.

`Controller` is one board: one sample per step() call, the reference an
input, the torque clipped to tau_max with the observers driven by the
applied torque, a status per sample. A scenario with controller.rate_hz
runs the plant by RK4 at h and the controller every 1/rate_hz on measured
angles (encoder quantization and Gaussian noise, [sensor]), its torque held.
"""
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from .. import models
from ..models.registry import as_vector, native, shown

if TYPE_CHECKING:
    from ..scenario.file import Scenario

CONFIGS = ("NOMINAL", "DO", "HGO_DO", "HGO_DO_FB")
METHODS = ("rk4", "euler")
OBSERVERS = ("hgo", "filtered-hgo")
STATUS = ("OK", "SATURATED", "BAD_MEASUREMENT", "BAD_STATE")


def _choice(what, value, allowed):
    if value not in allowed:
        raise ValueError(f"{what}: {shown(value)} is not allowed; allowed: {', '.join(map(repr, allowed))}")
    return allowed.index(value)


class Controller:
    """A model's generated embedded controller (NAME_controller_step), one sample per step() call.

    model: a model name; q0: the first measured angles; kp, kd, alpha, theta:
    gains per joint (eq. 12, 18, 27); Ts: the sample period [s]; tau_max: the
    actuator limit per joint (default none); config: NOMINAL, DO (measured
    qdot), HGO_DO (as printed) or HGO_DO_FB (the HGO fed the DO estimate);
    method: rk4 or euler over one sample; observer: hgo or filtered-hgo;
    single=True runs the float build. m, l, d, I, g: the controller's model
    (default: the model file's numbers).
    """

    def __init__(self, model: str, q0: ArrayLike, *, kp: ArrayLike, kd: ArrayLike, alpha: ArrayLike,
                 theta: ArrayLike, Ts: float, tau_max: ArrayLike = np.inf, config: str = "HGO_DO_FB",
                 method: str = "rk4", observer: str = "hgo", single: bool = False, **links: ArrayLike) -> None:
        m = models.model(model)
        self.model, self.n = m, m.n
        p = m.params(**links)["ctrl"]
        gains = [as_vector(v, m.n, k) for k, v in (("kp", kp), ("kd", kd), ("alpha", alpha), ("theta", theta))]
        limit = as_vector(tau_max, m.n, "tau_max", finite=False)
        if np.isnan(limit).any() or np.any(limit <= 0):
            raise ValueError(f"tau_max: must be > 0 per joint (inf: none), got {limit.tolist()}")
        Ts = float(as_vector(Ts, 1, "Ts")[0])
        if Ts <= 0:
            raise ValueError(f"Ts: must be > 0, got {shown(Ts)}")
        values = np.concatenate([*(np.atleast_1d(p[k]) for k in models.LINK_KEYS), *gains, limit, [Ts]])
        self.config = _choice("config", config, CONFIGS)
        self._law, self._status = None, 0     # the state-feedback law around it (from_scenario), the last status
        n_log = sum(size for _, size in m.meta["controller"]["log"])
        self._c = native().Controller(m.kernels, int(bool(single)), m.n, n_log, values, self.config,
                                     _choice("method", method, METHODS), _choice("observer", observer, OBSERVERS),
                                     as_vector(q0, m.n, "q0"))

    @classmethod
    def from_scenario(cls, scenario: "Scenario", q0: ArrayLike | None = None,
                      single: bool | None = None, params: "np.ndarray | None" = None) -> "Controller":
        """The controller a scenario with controller.rate_hz runs (its gains, model and actuator limit); with
        state feedback, the law (exogen.sim.feedback, native/feedback.h) around the observers it feeds
        (sampled every sample_period); params: a record of the scenario's model file in place of its own."""
        p, c = scenario.params() if params is None else params, scenario.data["controller"]
        if not scenario.sampled:
            raise ValueError("the scenario has no controller.rate_hz (the continuous-time controller)")
        if single is None:
            single = c["precision"] == "float"
        q0 = np.array(scenario.data["initial"]["x"])[0::2] if q0 is None else q0
        out = cls(scenario.model_file, q0, kp=p["kp"], kd=p["kd"], alpha=p["alpha"], theta=p["theta"],
                  Ts=scenario.sample_period, tau_max=p["tau_max"], config=config(scenario), method=c["discretization"],
                  observer=c["observer"], single=single, **{k: p["ctrl"][k] for k in models.LINK_KEYS})
        if scenario.state_feedback:
            from .feedback import compiled
            out._law = compiled(scenario, out, params)
        return out

    def step(self, q: ArrayLike, qdot: ArrayLike | None = None, q_d: ArrayLike | None = None,
             qdot_d: ArrayLike | None = None, qddot_d: ArrayLike | None = None) -> np.ndarray:
        """One sample: the torque to hold until the next; .status says what the step did (STATUS)."""
        n = self.n
        ref = [as_vector(0.0 if v is None else v, n, k) for k, v in (("q_d", q_d), ("qdot_d", qdot_d),
                                                                    ("qddot_d", qddot_d))]
        # measurements may be non-finite: the controller reports it (BAD_MEASUREMENT) and holds its torque
        q = as_vector(q, n, "q", finite=False)
        if qdot is None and CONFIGS[self.config] in ("NOMINAL", "DO"):
            raise ValueError(f"qdot: the {CONFIGS[self.config]} configuration reads the measured qdot "
                             f"({n} numbers); only the HGO configurations run without it")
        w = None if qdot is None else as_vector(qdot, n, "qdot", finite=False)
        tau, self._status = (self._c if self._law is None else self._law).step(q, w, *ref)
        return tau

    @property
    def status(self) -> str:
        """The last step's status: 'OK', 'SATURATED', 'BAD_MEASUREMENT' or 'BAD_STATE'."""
        return STATUS[self._status]

    def reset(self, q: ArrayLike) -> None:
        """Restart the observers from the measured angles q."""
        self._c.reset(as_vector(q, self.n, "q"))

    def set_observer(self, s: ArrayLike) -> None:
        """Overwrite the observer state [qhat1, what1, ..., z1.., eta1..] (4 n entries)."""
        self._c.set_observer(as_vector(s, 4 * self.n, "s"))

    @property
    def observer(self) -> np.ndarray:
        """The observer state, 4 n entries: qhat, what per joint, then z, then eta (filtered HGO)."""
        return self._c.log()[self.model.log_slices()["s"]]

    @property
    def tauhat(self) -> np.ndarray:
        """The DO estimate (acceleration units) and its torque form M tauhat, (2, n)."""
        log, part = self._c.log(), self.model.log_slices()
        return np.stack([log[part["tauhat"]], log[part["tauhat_d"]]])


def config(scenario):
    """The embedded configuration of a scenario: NOMINAL, DO, HGO_DO or HGO_DO_FB."""
    if scenario.mode == "nominal":
        return "NOMINAL"
    if scenario.mode == "do-full-state":
        return "DO"
    return "HGO_DO_FB" if scenario.data["controller"]["hgo_uses_tauhat"] else "HGO_DO"


def measurement_noise(scenario, n_samples):
    """Angle noise per sample, reproducible from sensor.seed."""
    sensor = scenario.data.get("sensor", {})
    std = sensor.get("noise_std_rad", 0.0)
    n = scenario.n_joints
    if std == 0.0:
        return np.zeros((n_samples, n))
    return np.random.default_rng(int(sensor.get("seed", 0))).normal(0.0, std, (n_samples, n))


class Sampling:
    """A scenario's sampled-data hook: fresh() gives a new controller and its sampler for one run."""

    def __init__(self, scenario, params=None):
        self.scenario = sc = scenario
        self.params = p = sc.params() if params is None else params
        self.n_sub = int(round(sc.sample_period / sc.h))
        self.noise = measurement_noise(sc, sc.n_steps // self.n_sub + 1)
        xhat0 = np.array(sc.data["initial"].get("xhat", [0.0] * 2 * sc.n_joints))
        # the observer state: the scenario's initial estimate, z = -alpha what (tauhat(0) = 0), eta = 0
        self.s0 = np.concatenate([xhat0, -p["alpha"] * xhat0[1::2], np.zeros(sc.n_joints)])

    def fresh(self):
        """A new controller (the state-feedback law around it: exogen.sim.feedback) and its sampler for one run."""
        ctrl = Controller.from_scenario(self.scenario, params=self.params)
        ctrl.set_observer(self.s0)
        u = models.model(self.scenario.model_file).states("driven").index("u1")
        law = ctrl._c if ctrl._law is None else ctrl._law
        return law.sampler(self.n_sub, self.noise, self.scenario.data.get("sensor", {}).get(
            "quantization_rad", 0.0), u)


def driven_state(scenario):
    """The driven plant's initial state: x(0), then the held torque (zero before the first sample)."""
    return np.concatenate([np.array(scenario.data["initial"]["x"], dtype=float), np.zeros(scenario.n_joints)])
