"""Disturbance observer (eq. 10-17) and high-gain observer (eq. 24-27), docs/design.md sections 4 and 6."""
import sympy as sp

from .linalg import split_M_v


def phi(F, c, G, u):
    """Phi(x, u) = Minv (u - c - G)  (eq. 10), with F the linalg.Factor of the same model's M.

    u - c - G is formed first, so that where u is the flatness torque
    Ms v + c + G of the same model at the same state (Ms: M's opaque
    entries), c and G cancel term by term and what is left is Ms v plus a
    remainder; Minv Ms v is then v exactly (eq. 20), not a solve in floating
    point, and only the remainder is solved. Otherwise Phi is one solve.
    """
    r = u - c - G
    split = split_M_v(F.Ms, r)
    if split is None:
        return F.solve(r)
    v, rest = split
    return v + F.solve(rest)


def do_estimate(z, w, alpha):
    """tauhat_i = z_i + alpha_i w_i  (eq. 12, erratum 5: no dot)."""
    return sp.Matrix([z[i] + alpha[i] * w[i] for i in range(len(z))])


def do_rhs(z, w, Phi, alpha):
    """zdot_i = -alpha_i (z_i + alpha_i w_i) - alpha_i Phi_i(x, u)  (eq. 12)."""
    return sp.Matrix([-alpha[i] * (z[i] + alpha[i] * w[i]) - alpha[i] * Phi[i] for i in range(len(z))])


def hgo_rhs(qhat, what, q, Phi_hat, theta, tauhat, uses_tauhat):
    """HGO (eq. 27), optionally fed by the DO estimate (docs/design.md section 6).

    qhat_dot = what - 2 theta (qhat - q)
    what_dot = Phi(xhat, u) + uses_tauhat * tauhat - theta^2 (qhat - q)
    """
    n = len(qhat)
    qhat_dot = [what[i] - 2 * theta[i] * (qhat[i] - q[i]) for i in range(n)]
    what_dot = [Phi_hat[i] + uses_tauhat * tauhat[i] - theta[i] ** 2 * (qhat[i] - q[i]) for i in range(n)]
    return sp.Matrix(qhat_dot), sp.Matrix(what_dot)


def momentum_rhs(xi, M, CTw, G, w, u, K):
    """Generalized-momentum disturbance observer (De Luca and Mattone), in torque units.

    r = K (M(q) w - xi),   xi_dot = u + C(q, w)^T w - G(q) + r   (CTw: C(q, w)^T w),

    so that with Mdot = C + C^T, r_dot = K (tau_d - r): first-order tracking of
    tau_d itself, not of Minv tau_d (docs/design.md section 7: that one moves with
    q). Returns (xi_dot, r).
    """
    r = sp.Matrix([K[i] * e for i, e in enumerate(M * w - xi)])
    return u + CTw - G + r, r


def filtered_hgo_rhs(qhat, what, eta, q, Phi_hat, theta, tauhat, uses_tauhat):
    """Filtered HGO: the HGO (27) driven by a low-pass filtered innovation eta instead of qhat - q.

    eta_dot  = 3 theta (qhat - q - eta)
    qhat_dot = what - theta eta
    what_dot = Phi(xhat, u) + uses_tauhat * tauhat - theta^2 / 3 eta

    The linear error dynamics s^3 + 3 theta s^2 + 3 theta^2 s + theta^3 have a
    triple pole at -theta (the plain HGO: a double pole at -theta), and the
    measurement noise reaches what through one more pole.
    """
    n = len(qhat)
    e = [qhat[i] - q[i] - eta[i] for i in range(n)]
    eta_dot = [3 * theta[i] * e[i] for i in range(n)]
    qhat_dot = [what[i] - theta[i] * eta[i] for i in range(n)]
    what_dot = [Phi_hat[i] + uses_tauhat * tauhat[i] - theta[i] ** 2 / 3 * eta[i] for i in range(n)]
    return sp.Matrix(qhat_dot), sp.Matrix(what_dot), sp.Matrix(eta_dot)
