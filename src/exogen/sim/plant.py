"""A scenario's plant with the torque an outside controller gives: everything of the loop but the controller.

`Plant(scenario)` steps the driven closed loop (docs/design.md section 7; the
plant of a sampled-data run with its held torque u) by compiled RK4 at
simulation.h: the wearer's interaction and its delays, the load, friction, the
actuator limit and the model mismatch of the scenario, with the torque the
caller holds over each step. `measure()` is what the sensor reports
(quantisation and noise, [sensor]). `Plants(scenario, N)` holds N of them.
"""
import numpy as np
from numpy.typing import ArrayLike

from ..models.registry import as_array, as_vector, native, shown
from ..scenario.file import Scenario
from .simulate import Clock


class Plant(Clock):
    """The scenario's plant driven by a caller's torque, one RK4 step of h per step() call.

    plant.step(tau) holds tau (N m per joint, clipped by actuator.tau_max when
    set, as the actuator does) for one step, plant.step(tau, n) for n (never
    past the scenario's duration; returns the number taken, raises
    exogen.SimulationDiverged on a non-finite state). .state is [q1, q1dot,
    q2, q2dot, ...], set_state(x) overwrites it; .t, .k; measure() the
    sensor's angles; reset() restarts from initial.x at t = 0. seed: the
    sensor noise's (default sensor.seed).
    """

    def __init__(self, scenario: Scenario, seed: int | None = None) -> None:
        from .schedule import refuse
        from .simulate import Loop
        if isinstance(scenario, Scenario):
            refuse(scenario, "exogen.Plant")
        self._loop = loop = Loop(scenario, plant=True)
        self.scenario = sc = loop.scenario
        self.n = loop.model.n
        self._u = loop.model.states("driven").index("u1")
        sensor = sc.data.get("sensor", {})
        self._std, self._quantum = sensor.get("noise_std_rad", 0.0), sensor.get("quantization_rad", 0.0)
        self._seed = _seed(sensor.get("seed", 0) if seed is None else seed)
        self.reset()

    def reset(self, seed: int | None = None) -> None:
        """Back to initial.x at t = 0 with no torque held, a fresh delay history and noise sequence (from
        seed, default the plant's)."""
        if seed is not None:
            self._seed = _seed(seed)
        loop, sc = self._loop, self.scenario
        self._core = native().Stepper(loop.spec(), sc.n_steps, self._u)
        self._rng = np.random.default_rng(self._seed)
        self.step = self._core.drive  # type: ignore[method-assign]  # compiled: no Python frame per call

    def step(self, tau: ArrayLike, n: int = 1) -> int:
        """Hold tau (one finite number per joint) for n steps (default 1); returns the number taken."""
        return self._core.drive(tau, n)

    @property
    def done(self) -> bool:
        """True at the scenario's duration (step() takes no more steps)."""
        return self._core.k >= self.scenario.n_steps

    @property
    def state(self) -> np.ndarray:
        """A copy of the plant's state [q1, q1dot, q2, q2dot, ...]."""
        return self._core.state[:2 * self.n]

    @property
    def tau(self) -> np.ndarray:
        """The torque held now (before the actuator limit)."""
        return self._core.state[self._u:self._u + self.n]

    def set_state(self, x: ArrayLike) -> None:
        """Overwrite the plant's state with x = [q1, q1dot, ...] (2 n finite numbers) at the current t."""
        x = as_vector(x, 2 * self.n, "state")
        self._core.set_state(np.concatenate([x, self._core.state[2 * self.n:]]))

    def measure(self) -> np.ndarray:
        """The sensor's angles now: q + noise (sensor.noise_std_rad, one draw per call from sensor.seed),
        rounded to sensor.quantization_rad (as the sampled-data loop's encoder: native/loop.h exo_sample)."""
        q = self._core.state[0:2 * self.n:2]
        if self._std > 0:
            q = q + self._rng.normal(0.0, self._std, self.n)
        if self._quantum > 0:
            q = self._quantum * np.floor(q / self._quantum + 0.5)
        return q

    def outputs(self) -> np.ndarray:
        """The driven loop's recorded outputs now (exogen.model(...).outputs: the applied tau, tau_d, the
        reference)."""
        return self._core.outputs()


def _seed(value):
    """A noise seed: a whole number >= 0 (a float sensor.seed of the scenario counts when it is whole)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)) \
            or not float(value).is_integer() or value < 0:
        raise ValueError(f"seed must be a whole number >= 0, got {shown(value)}")
    return int(value)


class Plants:
    """N copies of a scenario's Plant for vectorised policies: step(tau) takes (N, n) torques.

    Each plant is its own compiled Stepper (a Python loop over N calls, not one compiled batch); all
    share the scenario's record, start at initial.x and draw their own sensor noise from sensor.seed + i.
    """

    def __init__(self, scenario: Scenario, N: int) -> None:
        if isinstance(N, bool) or not isinstance(N, (int, np.integer)) or N < 1:
            raise ValueError(f"N must be a whole number >= 1, got {shown(N)}")
        first = Plant(scenario)
        self.plants = [first] + [Plant(scenario, seed=first._seed + i) for i in range(1, int(N))]
        self.n = first.n

    def __len__(self) -> int:
        return len(self.plants)

    def step(self, tau: ArrayLike, n: int = 1) -> int:
        """Hold tau[i] on plant i for n steps; returns the number taken (the same for all). A plant that
        diverges raises exogen.SimulationDiverged, the plants before it having stepped."""
        rows = self._torques(tau)
        taken = [p.step(row, n) for p, row in zip(self.plants, rows)]
        return taken[0]

    def _torques(self, tau: ArrayLike) -> np.ndarray:
        """tau as an (N, n) finite float array, or a one-line error."""
        arr = as_array(tau, "tau")
        if arr.shape != (len(self), self.n):
            raise ValueError(f"tau: expected shape ({len(self)}, {self.n}) (plants, joints), got {arr.shape}")
        if not np.all(np.isfinite(arr)):
            raise ValueError("tau: must be finite")
        return arr

    @property
    def state(self) -> np.ndarray:
        """(N, 2 n) plant states."""
        return np.stack([p.state for p in self.plants])

    def set_state(self, x: ArrayLike) -> None:
        """Overwrite every plant's state from x, (N, 2 n)."""
        arr = as_array(x, "state")
        if arr.shape != (len(self), 2 * self.n) or not np.all(np.isfinite(arr)):
            raise ValueError(f"state: expected ({len(self)}, {2 * self.n}) finite numbers, got shape {arr.shape}")
        for p, row in zip(self.plants, arr):
            p.set_state(row)

    def measure(self) -> np.ndarray:
        """(N, n) measured angles (Plant.measure per plant)."""
        return np.stack([p.measure() for p in self.plants])

    @property
    def t(self) -> float:
        """Time of the current states: k h."""
        return self.plants[0].t

    def reset(self) -> None:
        """Every plant back to t = 0 (Plant.reset)."""
        for p in self.plants:
            p.reset()
