"""The flatness control law (eq. 18-19, 28-29), docs/design.md section 5; the reference q_d is an input
(derive/systems.py reference_input)."""
import sympy as sp



def flatness_v(q, w, ref, kp, kd, tauhat):
    """v_i = qddot_d,i - kd_i (w_i - qdot_d,i) - kp_i (q_i - q_d,i) - tauhat_i  (eq. 18, 29)."""
    qd, qd_dot, qd_ddot = ref
    return sp.Matrix([qd_ddot[i] - kd[i] * (w[i] - qd_dot[i]) - kp[i] * (q[i] - qd[i]) - tauhat[i]
                      for i in range(len(q))])


def flatness_tau(M, c, G, v):
    """tau = M(q) v + c(q, w) + G(q)  (eq. 19, 28)."""
    return M * v + c + G
