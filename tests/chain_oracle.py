"""An independent numpy oracle of a planar serial chain's M, c and G, from its kinematics only (no SymPy, no
exogen): for tests/test_cache.py, the installed-wheel check (tests/wheel_check.py), the closed-loop oracle
(tests/loop_oracle.py) and the paper variant's check (tests/test_derive.py).

Conventions of docs/design.md sections 1 and 9: link i's absolute angle phi_i = sum_{j<=i} (sign_j q_j + rest_j);
it hangs along u(phi) = (sin phi, -cos phi) at phi = 0; its centre of mass lies d_i along it from its
joint and d_perp_i (optional, default 0) across it along u'(phi) = (cos phi, sin phi) (docs/design.md
section 1). With J_i = d p_i / dq (p_i: the centre of mass) and w_i = d phi_i / dq:

    M = sum_i m_i J_i^T J_i + I_i w_i^T w_i
    c = sum_i m_i J_i^T a_i,  a_i = -sum_{k<i} l_k phidot_k^2 u(phi_k) - phidot_i^2 (d_i u(phi_i) + d_perp_i u'(phi_i))
        (the centre's acceleration at qddot = 0: u'' = -u)
    G = sum_i m_i g J_i^T (0, 1)   (the gradient of sum_i m_i g y_i)
"""
import numpy as np

THREE_LINK = '''\
# a three-link leg that exogen does not ship: thigh, shank and a foot at right angles (made-up numbers)
name = "leg3"
description = "thigh, shank and foot for the installed-wheel check"
g = 9.81

[[links]]
name = "thigh"
mass = 6.5
length = 0.44
com = 0.19
inertia = 0.11

[[links]]
name = "shank"
mass = 2.9
length = 0.41
com = 0.18
inertia = 0.04

[[links]]
name = "foot"
mass = 0.9
length = 0.16
com = 0.07
inertia = 0.004

[[joints]]
name = "hip"
sign = 1

[[joints]]
name = "knee"
sign = -1

[[joints]]
name = "ankle"
sign = 1
rest_deg = 90

[interaction]
link = "foot"
point = "com"
k = [[0.1, 0.1], [0.2, 0.2], [0.1, 0.1]]
'''
LEG3 = {"signs": [1, -1, 1], "rest": [0.0, 0.0, np.pi / 2], "m": [6.5, 2.9, 0.9], "l": [0.44, 0.41, 0.16],
        "d": [0.19, 0.18, 0.07], "I": [0.11, 0.04, 0.004], "g": 9.81}


def angles(chain, q):
    """phi (n,) and W (n, n), W[i, j] = d phi_i / d q_j (docs/design.md section 1)."""
    s, rest = np.asarray(chain["signs"], float), np.asarray(chain["rest"], float)
    return np.cumsum(s * np.asarray(q, float) + rest), np.tril(np.ones((len(s), len(s)))) * s


def point_jacobian(chain, q, i, along, across):
    """(J, dJ) of the point `along` link i's direction u and `across` it (along u') from link i's joint:
    J (2, n) = dp/dq, dJ (n, 2, n), dJ[k] = dJ/dq_k (u' = du/dphi, u'' = -u)."""
    n = len(q)
    phi, W = angles(chain, q)
    u = np.stack([np.sin(phi), -np.cos(phi)], axis=1)
    du = np.stack([np.cos(phi), np.sin(phi)], axis=1)
    J, dJ = np.zeros((2, n)), np.zeros((n, 2, n))
    for a in range(i + 1):
        lever, side = (chain["l"][a], 0.0) if a < i else (along, across)
        J += np.outer(lever * du[a] - side * u[a], W[a])
        dJ -= W[a][:, None, None] * np.outer(lever * u[a] + side * du[a], W[a])[None]
    return J, dJ


def terms(chain, q, qdot):
    """(M, c, G) of the chain {signs, rest, m, l, d, I, g, optional d_perp} at (q, qdot), from its kinematics."""
    n = len(q)
    _, W = angles(chain, q)
    qdot = np.asarray(qdot, float)
    M, c, G = np.zeros((n, n)), np.zeros(n), np.zeros(n)
    across = chain.get("d_perp", [0.0] * n)
    for i in range(n):
        J, dJ = point_jacobian(chain, q, i, chain["d"][i], across[i])
        a = np.einsum("k,kij,j->i", qdot, dJ, qdot)          # the centre's acceleration at qddot = 0
        M += chain["m"][i] * J.T @ J + chain["I"][i] * np.outer(W[i], W[i])
        c += chain["m"][i] * J.T @ a
        G += chain["m"][i] * chain["g"] * J.T @ np.array([0.0, 1.0])
    return M, c, G
