"""Interaction torque from the wearer's delayed foot force (docs/design.md section 3, eq. 5-9)."""
from dataclasses import dataclass

import sympy as sp


@dataclass(frozen=True)
class InteractionParams:
    """k[i][j], r[i][j]: stiffness and delay of joint i's angle in force component j (x, y)."""

    k: sp.Matrix
    r: sp.Matrix
    tau_load: sp.Matrix

    @classmethod
    def symbols(cls, n):
        k = sp.Matrix(n, 2, lambda i, j: sp.Symbol(f"k{i + 1}{j + 1}", real=True))
        r = sp.Matrix(n, 2, lambda i, j: sp.Symbol(f"r{i + 1}{j + 1}", real=True))
        tau_load = sp.Matrix([sp.Symbol(f"tau_load{i + 1}", real=True) for i in range(n)])
        return cls(k, r, tau_load)


def jacobian(model):
    """J = d(x_foot, y_foot) / dq, differentiated (eq. 6; erratum 4 in docs/design.md section 8)."""
    return model.foot.jacobian(model.q).applyfunc(sp.expand)


def force_delayed(ip, q_delayed):
    """F_j = sum_i k_ij q_i(t - r_ij), with q_delayed[i, j] = q_i(t - r_ij)  (eq. 5-6)."""
    n = ip.k.shape[0]
    return sp.Matrix([sum(ip.k[i, j] * q_delayed[i, j] for i in range(n)) for j in range(2)])


def force_taylor(ip, q, qdot):
    """First-order Taylor delay q_i(t - r) ~ q_i - r qdot_i  (eq. 7-8)."""
    n = ip.k.shape[0]
    q_delayed = sp.Matrix(n, 2, lambda i, j: q[i] - ip.r[i, j] * qdot[i])
    return force_delayed(ip, q_delayed)


def tau_d(J, F, ip, on):
    """tau_d = on * (J^T F + tau_load)  (eq. 6, 9 and the load step of docs/design.md section 3)."""
    return on * (J.T * F + ip.tau_load)


def delayed_symbols(n):
    """Symbols for q_i(t - r_ij), the inputs of the exact-delay interaction kernel."""
    return sp.Matrix(n, 2, lambda i, j: sp.Symbol(f"q{i + 1}_del{j + 1}", real=True))
