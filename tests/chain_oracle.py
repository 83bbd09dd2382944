"""An independent numpy oracle of a planar serial chain's M, c and G, from its kinematics only (no SymPy, no
exogen): for tests/test_cache.py and the installed-wheel check (tests/wheel_check.py).

Conventions of docs/design.md section 9: link i's absolute angle phi_i = sum_{j<=i} (sign_j q_j + rest_j);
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


def terms(chain, q, qdot):
    """(M, c, G) of the chain {signs, rest, m, l, d, I, g, optional d_perp} at (q, qdot), from its kinematics."""
    n = len(q)
    s, rest = np.asarray(chain["signs"], float), np.asarray(chain["rest"], float)
    phi = np.cumsum(s * np.asarray(q) + rest)
    phidot = np.cumsum(s * np.asarray(qdot))
    u = np.stack([np.sin(phi), -np.cos(phi)], axis=1)
    du = np.stack([np.cos(phi), np.sin(phi)], axis=1)
    W = np.tril(np.ones((n, n))) * s                  # W[i, j] = d phi_i / d q_j
    M, c, G = np.zeros((n, n)), np.zeros(n), np.zeros(n)
    across = chain.get("d_perp", [0.0] * n)
    for i in range(n):
        J = np.zeros((2, n))
        a = np.zeros(2)
        for k in range(i):
            J += chain["l"][k] * np.outer(du[k], W[k])
            a -= chain["l"][k] * phidot[k] ** 2 * u[k]
        J += np.outer(chain["d"][i] * du[i] - across[i] * u[i], W[i])       # d/dphi of d u + d_perp u'
        a -= phidot[i] ** 2 * (chain["d"][i] * u[i] + across[i] * du[i])
        M += chain["m"][i] * J.T @ J + chain["I"][i] * np.outer(W[i], W[i])
        c += chain["m"][i] * J.T @ a
        G += chain["m"][i] * chain["g"] * J.T @ np.array([0.0, 1.0])
    return M, c, G
