"""A Gymnasium environment whose step is a scenario's exogen.Plant (needs exogen[gymnasium]).

TrackingEnv(scenario): the action is the joint torque, held for one control
period; the observation the sensor's angles and the reference; the reward
minus the squared tracking error over the period (so an episode's return is
minus the ISE of eq. 31, summed over the joints, by the rectangle rule).
"""
from typing import Any

import numpy as np

try:
    import gymnasium
    from gymnasium import spaces
except ImportError:                 # the optional extra
    raise ImportError("exogen.sim.env needs the gymnasium extra: pip install 'exogen[gymnasium]'") from None

from ..errors import SimulationDiverged
from ..models.registry import as_vector, shown
from .plant import Plant

#: the action bound [N m] per joint of a scenario without actuator.tau_max
DEFAULT_TAU_LIMIT = 100.0
#: the reward of the step on which the plant diverges (then terminated)
DIVERGED_REWARD = -1e3


class TrackingEnv(gymnasium.Env):
    """Track the scenario's reference with a learned torque: reset(), step(action) on an exogen.Plant.

    action: tau, n numbers in [-tau_max, tau_max] (actuator.tau_max, else
    tau_limit, default DEFAULT_TAU_LIMIT), held for hold steps of h (default:
    one sample of controller.rate_hz, else one step). observation: the
    measured angles (Plant.measure), then q_d and qdot_d at t (3 n numbers).
    reward: -sum_i (q_i - q_d,i)^2 dt at the period's end (true angles, dt =
    hold h), DIVERGED_REWARD when the state stops being finite (terminated);
    truncated at simulation.duration. info: t and the true plant state x.
    """

    metadata: dict[str, Any] = {"render_modes": []}

    def __init__(self, scenario, hold: int | None = None, tau_limit: float | None = None) -> None:
        self.plant = Plant(scenario)
        sc, n = self.plant.scenario, self.plant.n
        self.hold = self._hold(sc, hold)
        limit = np.asarray(sc.params()["tau_max"], dtype=float).reshape(-1)
        if tau_limit is not None:
            limit = np.full(n, float(as_vector(tau_limit, 1, "tau_limit")[0]))
            if limit[0] <= 0:
                raise ValueError(f"tau_limit: must be > 0, got {shown(tau_limit)}")
        limit = np.where(np.isfinite(limit), limit, DEFAULT_TAU_LIMIT)
        self.action_space = spaces.Box(-limit, limit, dtype=np.float64)
        self.observation_space = spaces.Box(-np.inf, np.inf, (3 * n,), dtype=np.float64)
        m = self.plant._loop.model
        self._ref = m.view(m.outputs, "q{i}d"), m.view(m.outputs, "q{i}d_dot")
        self._last = None

    @staticmethod
    def _hold(sc, hold):
        """Steps per action: hold, or one controller sample (rate_hz), or one step."""
        if hold is None:
            return 1 if sc.rate_hz is None else int(round(1.0 / (sc.rate_hz * sc.h)))
        if isinstance(hold, bool) or not isinstance(hold, (int, np.integer)) or hold < 1:
            raise ValueError(f"hold must be a whole number of steps >= 1, got {shown(hold)}")
        return int(hold)

    def _observe(self):
        out = self.plant.outputs()
        return np.concatenate([self.plant.measure(), out[self._ref[0]], out[self._ref[1]]])

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Back to t = 0 at initial.x (or options["state"]); seed: the sensor noise's (default sensor.seed)."""
        super().reset(seed=seed)
        self.plant.reset(seed=seed)
        if options and "state" in options:
            self.plant.set_state(options["state"])
        self._last = self._observe()
        return self._last.copy(), {"t": self.plant.t, "x": self.plant.state}

    def step(self, action):
        """Hold the action (clipped to the action space) for `hold` steps: (obs, reward, terminated,
        truncated, info)."""
        if self._last is None:
            raise RuntimeError("call reset() before step()")
        tau = np.clip(as_vector(action, self.plant.n, "action"), self.action_space.low, self.action_space.high)
        try:
            taken = self.plant.step(tau, self.hold)
        except SimulationDiverged:
            return self._last.copy(), DIVERGED_REWARD, True, False, {"t": self.plant.t, "diverged": True}
        x = self.plant.state
        out = self.plant.outputs()
        e = x[0::2] - out[self._ref[0]]
        reward = -float(np.sum(e * e)) * taken * self.plant.scenario.h
        self._last = self._observe()
        return self._last.copy(), reward, False, self.plant.done, {"t": self.plant.t, "x": x}
