"""An LQR designed in python-control on exogen's linearisation, run in exogen's loop beside the paper's cascade.

    .venv/bin/python examples/state_feedback/lqr_vs_cascade.py      # prints the table of docs/state-feedback.md

The gain: control.lqr on the plant's (A, B) at the reference's mean posture
(q = reference.offset, qdot = 0, tau = G(q): the controller's model,
Model.to_control), Bryson's weights (0.01 rad, 0.1 rad/s, 5 N m). Each loop
runs the scenario hgo-do-fb's plant, interaction, delay, load and duration:

- hgo-do-fb: the paper's flatness law on the HGO + DO cascade (the HGO fed tauhat);
- lqr-state: tau = M qddot_d + c + G at the reference - K (x - x_d), fed the measured state;
- lqr-hgo-do: the same law fed the HGO's estimate, minus the DO's M tauhat (only q measured).
"""
import numpy as np

import exogen
from exogen.sim import feedback
from exogen.results.metrics import indices

#: Bryson's rule: the largest acceptable angle error, velocity error and torque
BRYSON = (0.01, 0.1, 5.0)


def lqr_gain(scenario):
    """K (n, 2n) of control.lqr on the plant linearised at the reference's offset, gravity held."""
    import control
    m = exogen.model(scenario.model_file)
    p = feedback.controller_record(scenario)
    q = np.asarray(scenario.data["reference"]["offset"], dtype=float)
    P = m.to_control(q, np.zeros(m.n), m.G(q, params=p), params=p)
    Q = np.diag(np.tile([BRYSON[0] ** -2, BRYSON[1] ** -2], m.n))
    K, _, _ = control.lqr(P.A, P.B, Q, np.eye(m.n) * BRYSON[2] ** -2)
    return np.asarray(K)


def loops(base="hgo-do-fb"):
    """{name: Scenario} of the three loops compared."""
    sc = exogen.load_scenario(base)
    K = lqr_gain(sc).tolist()
    sf = {"mode": "state-feedback", "K": K, "feedforward": "reference"}
    return {"hgo-do-fb": sc,
            "lqr-state": sc.replace({"controller": sf}),
            "lqr-hgo-do": sc.replace({"controller": {**sf, "feedback": "hgo", "do_feedforward": True}})}


def compare(base="hgo-do-fb"):
    """[(name, rmse1, rmse2 after t_on [rad], iae1, iae2 after t_on [rad s], peak |tau| [N m])] per loop."""
    rows = []
    for name, sc in loops(base).items():
        r = exogen.simulate(sc)
        after = r.t >= sc.t_on
        met = indices(r.t[after], r.error[after])
        rows.append((name, *met["rmse"], *met["iae"], float(np.max(np.abs(r.tau)))))
    return rows


def table(rows):
    """The rows as the Markdown table of docs/state-feedback.md."""
    out = ["| loop | RMSE q1 (t >= t_on) [rad] | RMSE q2 [rad] | IAE q1 [rad s] | IAE q2 [rad s] | peak abs(tau) [N m] |",
           "|---|---|---|---|---|---|"]
    out += [f"| {r[0]} | {r[1]:.3e} | {r[2]:.3e} | {r[3]:.3e} | {r[4]:.3e} | {r[5]:.2f} |" for r in rows]
    return "\n".join(out)


if __name__ == "__main__":
    print("K =", np.array2string(lqr_gain(exogen.load_scenario("hgo-do-fb")), precision=3))
    print(table(compare()))
