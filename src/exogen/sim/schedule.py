"""Runs whose record changes between chunks of steps, on the compiled Stepper (no Python call per step):
the wearer's capability ramp (wearer.capability_end, a stair every wearer.RAMP_S) and assist-as-needed
(controller.assist = "as-needed", one update per gait cycle) (docs/wearer.md).

Assist-as-needed: the error-based adaptation with a forgetting factor of J. L. Emken, R. Benitez and
D. J. Reinkensmeyer, "Human-robot cooperative movement training: learning a novel sensory motor
transformation during walking with robotic assistance-as-needed", J. NeuroEng. Rehabil. 4:8 (2007), in the
iteration (cycle) domain, per joint i, on the assistance level lambda_i of cycle j:

    lambda_i[j + 1] = min(1, max(lambda_min, f lambda_i[j] + g e_i[j])),   lambda_i[0] = 1,

e_i[j] the RMS tracking error of joint i over cycle j [deg], f the forgetting factor (0 <= f < 1: without
error the help decays geometrically), g the error gain. lambda_i scales the exoskeleton's corrective action
at joint i: the feedback gains kp_i -> lambda_i^2 kp_i, kd_i -> lambda_i kd_i (the error dynamics
s^2 + kd s + kp keep their damping ratio, their natural frequency scaled by lambda_i) and the DO's
bandwidth alpha_i -> lambda_i alpha_i: the share of the lumped disturbance the DO detects (the leg and the
wearer's torque, intention detection) that the exoskeleton cancels within a cycle. Bounded: lambda_i stays
in [lambda_min, 1] (the update is a stable first-order filter of a bounded error, clipped), and each cycle
runs the flatness law with gains in that interval: positive, so its error dynamics are stable, and inside
the RK4 bound the scenario checked at lambda = 1. The DO's estimate stays continuous at an update (its
state z moves by (alpha_old - alpha_new) qdot, eq. 12's tauhat = z + alpha qdot unchanged).
"""
import numpy as np

from ..errors import SimulationDiverged
from ..models import check_record, native
from ..scenario import desired, wearer
from ..scenario.assist import ASSIST_DEFAULTS, as_needed, needed

def _settings(sc):
    c = {**ASSIST_DEFAULTS, **sc.data["controller"]}
    return c["assist_forgetting"], c["assist_gain"], c["assist_min"]


def _bounds(sc):
    """The steps where the record changes: every ramp stair, every gait cycle (as-needed), and the end."""
    marks = {0, sc.n_steps + 1}
    if wearer.ramps(sc):
        marks.update(range(0, sc.n_steps + 1, wearer.ramp_steps(sc)))
    if as_needed(sc):
        T = sc.data["reference"].get("cycle_s", desired.GAIT_DEFAULTS["cycle_s"])
        marks.update(int(round(j * T / sc.h)) for j in range(1, int(sc.duration / T + 1e-9) + 1))
    return sorted(k for k in marks if k <= sc.n_steps + 1)


class _Run:
    """One scheduled run: the Stepper, the record it runs and the assistance levels so far."""

    def __init__(self, loop):
        self.loop, self.sc = loop, loop.scenario
        sc, m = self.sc, loop.model
        self.record = loop.params.copy()
        self.gains = {k: np.array(self.record[k], dtype=float) for k in ("kp", "kd", "alpha")}
        self.level = [np.ones(m.n)]
        self.core = native().Stepper(loop.spec(), sc.n_steps)
        names = m.states(sc.kernel_mode)
        self.z = m.columns(names, "z{i}") if sc.has_do else []
        self.tauhat = m.columns(m.outputs, "tauhat{i}") if sc.has_do else []

    def apply(self, k):
        """The record for the chunk from step k: the capability at k, the current assistance level."""
        sc, p = self.sc, self.record
        if wearer.ramps(sc):
            wearer.set_capability(sc, p, wearer.capability_at(sc, k))
        lam = self.level[-1]
        p["kp"], p["kd"], p["alpha"] = lam**2 * self.gains["kp"], lam * self.gains["kd"], lam * self.gains["alpha"]
        before = self.core.outputs()[self.tauhat] if self.z else None
        self.core.set_record(check_record(sc.model_file, p))
        if self.z:                           # the DO's estimate continuous across the change of alpha
            x = self.core.state
            x[self.z] -= self.core.outputs()[self.tauhat] - before
            self.core.set_state(x)

    def adapt(self, t, x, y):
        """Emken et al. (2007)'s update of lambda from the cycle just run (its stored samples)."""
        f, g, low = _settings(self.sc)
        m = self.loop.model
        e = np.degrees(x[:, m.view(m.states(self.sc.kernel_mode), "q{i}")] - y[:, m.view(m.outputs, "q{i}d")])
        rmse = np.sqrt(np.mean(e**2, axis=0))
        self.level.append(np.clip(f * self.level[-1] + g * rmse, low, 1.0))


def refuse(scenario, what) -> None:
    """ValueError (one line) from the paths that run one record throughout (what: their name)."""
    if needed(scenario):
        key = "controller.assist" if as_needed(scenario) else "wearer.capability_end"
        raise ValueError(f"{key}: {what} runs one record throughout; a run whose record changes between chunks "
                         f"runs in exogen.simulate / exogen-run")


def simulate(loop, decimate=1):
    """simulate() of a scenario whose record changes between chunks (needed()): the Stepper runs each chunk
    in compiled code, the record set between chunks; returns the Result (its schedule: the levels per cycle)."""
    sc = loop.scenario
    run = _Run(loop)
    bounds = _bounds(sc)
    parts, bad = [], None
    T = sc.data["reference"].get("cycle_s", desired.GAIT_DEFAULTS["cycle_s"])
    cycle = []
    for k0, k1 in zip(bounds[:-1], bounds[1:]):
        if k0 > 0 and as_needed(sc) and abs(k0 * sc.h / T - round(k0 * sc.h / T)) < 1e-9 and cycle:
            run.adapt(*(np.concatenate(a) for a in zip(*cycle)))
            cycle = []
        run.apply(k0)
        t, x, y, _, bad = run.core.segment(k1, decimate)
        parts.append((t, x, y))
        cycle.append((t, x, y))
        if bad is not None:
            break
    t, x, y = (np.concatenate(a) for a in zip(*parts))
    result = loop.result(t, x, y, None)
    result.schedule = {"level": [lv.tolist() for lv in run.level]} if as_needed(sc) else {}
    if bad is not None:
        raise SimulationDiverged(bad[0], bad[1], result)
    return result
