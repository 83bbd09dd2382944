"""Fixed-step RK4 simulation of a scenario's closed loop (compiled), and its Result."""
from dataclasses import dataclass

import numpy as np

from . import _chain, _core, sampled
from .errors import SimulationDiverged
from .scenario import Scenario


def _columns(n):
    """Columns of the kernels' recorded outputs (generated OUTPUT_NAMES): tau, tau_d, tauhat, tauhat_d, x_ref."""
    return slice(0, n), slice(n, 2 * n), slice(2 * n, 3 * n), slice(3 * n, 4 * n), slice(4 * n, 6 * n)


@dataclass
class Result:
    """A simulated run: numpy arrays over n stored samples, and the scenario it ran.

    With J joints (2 on the paper's leg): t (n,); x (n, 2J) plant state
    [q1, q1dot, q2, q2dot, ...]; x_ref (n, 2J) [q1d, q1d_dot, ...]; xhat
    (n, 2J) HGO estimate or None; tauhat (n, J) DO estimate in acceleration
    units (Minv tau_d) or None; tauhat_d (n, J) its torque-unit form M tauhat
    (eq. 17) or None; tau (n, J) actuator torque; tau_d (n, J) disturbance
    torque the plant received; state (n, k) the whole closed-loop state.
    """

    t: np.ndarray
    x: np.ndarray
    x_ref: np.ndarray
    xhat: np.ndarray
    tauhat: np.ndarray
    tauhat_d: np.ndarray
    tau: np.ndarray
    tau_d: np.ndarray
    state: np.ndarray
    scenario: Scenario

    @property
    def error(self):
        """Tracking error q - q_d, (n, J)."""
        return self.x[:, 0::2] - self.x_ref[:, 0::2]


def _result(scenario, t, states, outputs):
    hgo, do, n = scenario.has_hgo, scenario.has_do, scenario.n_joints
    tau, tau_d, tauhat, tauhat_d, x_ref = _columns(n)
    return Result(t=t, x=states[:, :2 * n], x_ref=outputs[:, x_ref],
                  xhat=states[:, 2 * n:4 * n] if hgo else None,
                  tauhat=outputs[:, tauhat] if do else None, tauhat_d=outputs[:, tauhat_d] if do else None,
                  tau=outputs[:, tau], tau_d=outputs[:, tau_d], state=states, scenario=scenario)


def simulate(scenario, decimate=1):
    """Integrate the scenario's closed loop with classical RK4 at step scenario.h.

    The loop runs in compiled code with the GIL released. decimate=k stores
    every k-th step (the first and, when k divides the steps, the last).
    Raises SimulationDiverged, carrying the partial Result, if the state
    stops being finite.
    """
    if not isinstance(scenario, Scenario):
        raise TypeError(f"simulate() takes a Scenario (exogen.load_scenario), got {type(scenario).__name__}")
    if isinstance(decimate, bool) or not isinstance(decimate, (int, np.integer)) or decimate < 1:
        raise ValueError(f"decimate must be a whole number >= 1, got {decimate!r}")
    if scenario.rate_hz is not None:
        return _sampled_result(scenario, decimate)
    if not scenario.full:
        t, states, outputs, _, bad = _chain.run(scenario.model_file, scenario.kernel_mode, scenario.params(),
                                                scenario.initial_state(), scenario.h, scenario.n_steps,
                                                int(decimate), scenario.k_on)
    else:
        run = _core.run_delayed if scenario.data["interaction"]["delay"] == "exact" else _core.run
        t, states, outputs, _, bad = run(scenario.kernel_mode, scenario.model, scenario.params(),
                                         scenario.initial_state(), scenario.h, scenario.n_steps,
                                         int(decimate), scenario.k_on)
    result = _result(scenario, t, states, outputs)
    if bad is not None:
        raise SimulationDiverged(bad[0], bad[1], result)
    return result


def _sampled_result(scenario, decimate):
    """simulate() with the embedded controller at controller.rate_hz: estimates are the board's, held."""
    t, x, outputs, log, bad = sampled.run(scenario)
    k = slice(None, None, decimate)
    hgo, do = scenario.has_hgo, scenario.has_do
    tau, tau_d, _, _, x_ref = _columns(scenario.n_joints)
    result = Result(t=t[k], x=x[k], x_ref=outputs[k, x_ref], xhat=log[k, :4] if hgo else None,
                    tauhat=log[k, 4:6] if do else None, tauhat_d=log[k, 6:8] if do else None,
                    tau=outputs[k, tau], tau_d=outputs[k, tau_d], state=np.hstack([x, log])[k], scenario=scenario)
    if bad is not None:
        raise SimulationDiverged(bad[0], bad[1], result)
    return result


class Stepper(_core.CoreStepper):
    """The integrator of simulate(), one RK4 step per call; its numbers equal simulate()'s bit for bit.

    stepper.step() advances by h (raising SimulationDiverged on a non-finite
    state); .t, .state (a copy) and .outputs() read the current sample.
    """

    def __init__(self, scenario):
        if not isinstance(scenario, Scenario):
            raise TypeError(f"Stepper() takes a Scenario, got {type(scenario).__name__}")
        if scenario.rate_hz is not None:
            raise ValueError("Stepper runs the continuous-time controller; for controller.rate_hz use "
                             "exogen.Controller (one board sample per call)")
        if scenario.data["interaction"]["delay"] == "exact":
            raise ValueError("Stepper has no history: interaction.delay = 'exact' runs in simulate()")
        if not scenario.full:
            raise ValueError(f"Stepper runs the full 2-DoF build; model_file {scenario.model_file!r} runs in "
                             f"simulate()")
        super().__init__(scenario.kernel_mode, scenario.model, scenario.params(), scenario.initial_state(),
                         scenario.h, scenario.k_on)
        self.scenario = scenario

    def step(self):
        if not _core.CoreStepper.step(self):
            raise SimulationDiverged(self.t, self.state, None)
