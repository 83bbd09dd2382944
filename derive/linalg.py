"""Solving M x = b in the generated C (eq. 4): the adjugate for small M, an unrolled LDL^T for larger.

For n <= 2 the symbolic inverse adj(M) / det(M) is small and CSE shares it
between the plant and the observers. For n > 2 it swells (det of a 3 x 3 M
of cosines), so the generator emits M and the right-hand side and solves
with an LDL^T factorisation unrolled over M's entries: n^3/6 multiplications,
one division per pivot, and no determinant.
"""
import sympy as sp

#: the largest M that is inverted symbolically; larger ones are factorised
ADJUGATE_MAX_N = 2


def inverse(M):
    """Minv = adj(M) / det(M)  (eq. 4: g = Minv, symmetric)."""
    det = sp.expand(M.det(method="berkowitz"))
    return M.adjugate() / det, det


def ldl_solve(M, b):
    """x with M x = b, by M = L D L^T (L unit lower triangular), unrolled over opaque entries of M.

    D_j = M_jj - sum_k<j L_jk^2 D_k,  L_ij = (M_ij - sum_k<j L_ik L_jk D_k) / D_j,
    then L y = b, D w = y, L^T x = w. M symmetric positive definite: every D_j > 0.
    """
    n = M.shape[0]
    A = sp.Matrix(n, n, lambda i, j: sp.Dummy(f"M{min(i, j)}{max(i, j)}"))
    A = sp.Matrix(n, n, lambda i, j: A[min(i, j), max(i, j)])
    L, D = sp.eye(n), [None] * n
    for j in range(n):
        D[j] = A[j, j] - sum((L[j, k] ** 2 * D[k] for k in range(j)), sp.Integer(0))
        for i in range(j + 1, n):
            L[i, j] = (A[i, j] - sum((L[i, k] * L[j, k] * D[k] for k in range(j)), sp.Integer(0))) / D[j]
    y = [None] * n
    for i in range(n):
        y[i] = b[i] - sum((L[i, k] * y[k] for k in range(i)), sp.Integer(0))
    x = [None] * n
    for i in reversed(range(n)):
        x[i] = y[i] / D[i] - sum((L[k, i] * x[k] for k in range(i + 1, n)), sp.Integer(0))
    back = {A[i, j]: M[i, j] for i in range(n) for j in range(i, n)}
    return sp.Matrix(x).xreplace(back)


def solve(M, b):
    """M^-1 b, the form chosen by size: adj(M) / det(M) b for n <= ADJUGATE_MAX_N, else ldl_solve."""
    if M.shape[0] <= ADJUGATE_MAX_N:
        return inverse(M)[0] * b
    return ldl_solve(M, b)
