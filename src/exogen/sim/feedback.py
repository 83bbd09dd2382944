"""State feedback in the loop: controller.mode = "state-feedback" (docs/state-feedback.md).

tau = u_eq - K (x - x_eq) at every sample (1/controller.rate_hz, else every
step h), held in between, on the driven plant (the loop of exogen.Plant), in
compiled code (native/feedback.h). x: the measured state (controller.feedback
= "state": the sensor's angles and the plant's velocities) or the HGO's
estimate ("hgo"); feedforward = "reference": x_eq = (q_d, qdot_d) and u_eq =
M(q_d) qddot_d + c(q_d, qdot_d) + G(q_d) of the controller's model at each
sample (computed torque); do_feedforward: minus the DO's M tauhat (eq. 17).
The observers are the model's embedded controller, fed the applied torque.

check(): the sampled loop linearised at the operating point, x_{k+1} = (Phi -
Gamma K) x_k with Phi, Gamma RK4's own (n_sub steps of h of the driven plant,
the torque held), must have every |eigenvalue| < 1.
"""
import numpy as np

from .. import models
from ..errors import ScenarioError
from ..models.registry import native
from ..scenario import desired
from .jacobian import closed_loop_jacobian

SOURCES = ("state", "hgo")


def gains(scenario):
    """(K (n, 2n), x_eq (2n,), u_eq (n,)) of a state-feedback scenario: x_eq and u_eq the keys' (default 0),
    or with feedforward = "reference" the reference's point at t = 0 (operating_point)."""
    c, n = scenario.data["controller"], scenario.n_joints
    K = np.array(c["K"], dtype=float)
    if c.get("feedforward", "none") == "reference":
        return (K, *operating_point(scenario, 0.0))
    return K, np.array(c.get("x_eq", [0.0] * 2 * n), dtype=float), np.array(c.get("u_eq", [0.0] * n), dtype=float)


def operating_point(scenario, t):
    """(x_d, u_d) at t: (q_d, qdot_d) interleaved and M(q_d) qddot_d + c(q_d, qdot_d) + G(q_d) of the
    controller's model (the torque that holds the reference without interaction)."""
    m, p = models.model(scenario.model_file), controller_record(scenario)
    ref = desired.evaluate(desired.from_scenario(scenario), t, scenario.params(), scenario.model_file)[0]
    n = m.n
    q, w, a = ref[:n], ref[n:2 * n], ref[2 * n:]
    x = np.empty(2 * n)
    x[0::2], x[1::2] = q, w
    return x, m.inverse_dynamics(q, w, a, params=p)


def controller_record(scenario, params=None):
    """The scenario's record (or params, a copy) with its plant set to the controller's model (the blocks M, c,
    G read the plant)."""
    p = scenario.params() if params is None else params.copy()
    p["plant"] = p["ctrl"]
    return p


def compiled(scenario, ctrl, params=None):
    """The compiled law (native Feedback) of a state-feedback scenario around its embedded controller; params:
    the run's record (default the scenario's)."""
    c, m = scenario.data["controller"], models.model(scenario.model_file)
    K, x_eq, u_eq = gains(scenario)
    p = scenario.params() if params is None else params
    tau_max = np.ascontiguousarray(np.asarray(p["tau_max"], dtype=float).reshape(-1))
    blocks = np.array([m._blocks[("lagrangian", b)][0] for b in ("M", "c", "G")], dtype=np.intc)
    return native().Feedback(m.kernels, ctrl._c, np.ascontiguousarray(K), x_eq, u_eq, tau_max,
                             SOURCES.index(c.get("feedback", "state")), int(c.get("feedforward") == "reference"),
                             int(bool(c.get("do_feedforward", False))),
                             models.check_record(scenario.model_file, controller_record(scenario, p)), blocks)


def plant_ab(scenario, x_eq, u_eq):
    """(A, B) of the driven plant at (x_eq, u_eq), exact (the closed loop's Jacobian, docs/linearize.md):
    the interaction and its delay, friction and the load as the scenario has them, at t = 0."""
    m, p, n = models.model(scenario.model_file), scenario.params(), scenario.n_joints
    J = closed_loop_jacobian(m, "driven", scenario.model, 0.0, np.concatenate([x_eq, u_eq]), np.asarray(p).reshape(()),
                             int(0.0 >= scenario.t_on), desired.from_scenario(scenario).native(p.dtype))
    return J[:2 * n, :2 * n], J[:2 * n, 2 * n:]


def sampled_loop(A, B, K, h, n_sub):
    """Phi - Gamma K: the linear loop over one sample of n_sub RK4 steps of h, the torque held (the driven
    plant [x; u] with u' = 0 stepped by RK4's R(h A_u) = sum_k (h A_u)^k / k!, k <= 4)."""
    k = A.shape[0]
    Au = np.zeros((k + B.shape[1],) * 2)
    Au[:k, :k], Au[:k, k:] = A, B
    Z, R, term = h * Au, np.eye(len(Au)), np.eye(len(Au))
    for j in range(1, 5):
        term = term @ Z / j
        R = R + term
    P = np.linalg.matrix_power(R, n_sub)
    return P[:k, :k] - P[:k, k:] @ K


def radius(A, B, K, h, n_sub):
    """The spectral radius of the sampled loop (sampled_loop)."""
    return float(np.max(np.abs(np.linalg.eigvals(sampled_loop(A, B, K, h, n_sub)))))


def largest_stable_h(A, B, K, h, n_sub):
    """The largest step <= h at which the sampled loop is stable (bisection; 0 when K does not stabilise
    the continuous loop A - B K)."""
    lo, hi = 0.0, h
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if radius(A, B, K, mid, n_sub) < 1 else (lo, mid)
    return lo


def check(scenario, overrides=None):
    """ScenarioError naming the spectral radius and the largest stable step when the sampled state-feedback
    loop at simulation.h is unstable at its operating point (docs/state-feedback.md)."""
    K, x_eq, u_eq = gains(scenario)
    A, B = plant_ab(scenario, x_eq, u_eq)
    n_sub = int(round(scenario.sample_period / scenario.h))
    rho = radius(A, B, K, scenario.h, n_sub) if np.all(np.isfinite(A)) and np.all(np.isfinite(B)) else np.inf
    if rho < 1:
        return
    from ..scenario.file import _touches
    source = "--set" if _touches(overrides, ("controller", "simulation", "mode", "parameters", "plant")) \
        else scenario.source
    lam = np.linalg.eigvals(A - B @ K) if np.isfinite(rho) else np.array([np.nan])
    if not np.all(lam.real < 0):
        raise ScenarioError(f"{source}: controller.K: does not stabilise the plant at x_eq: A - B K has the "
                            f"eigenvalue {lam[np.argmax(lam.real)]:.4g} 1/s (Re >= 0); allowed: a K with A - B K "
                            f"stable (e.g. control.lqr on exogen.to_control's or the model's A, B)")
    safe = largest_stable_h(A, B, K, scenario.h, n_sub)
    per = f" ({n_sub} steps a sample: a sample period <= {n_sub * safe:.3g} s)" if n_sub > 1 else ""
    raise ScenarioError(f"{source}: controller.K: the sampled loop at h = {scenario.h:g} s (sample period "
                        f"{scenario.sample_period:g} s) is unstable: spectral radius {rho:.4g} > 1; allowed h <= "
                        f"{safe:.3g} s{per}, or smaller gains")

