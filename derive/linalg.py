"""Solving M x = b in the generated C (eq. 4) over opaque symbols: the adjugate or an unrolled LDL^T.

A `Factor` names M's entries, the pieces of its factorisation and every
solution by symbols of their own, each defined once in an ordered list of
assignments (`defs`, emitted by derive/emit.py before the kernel's outputs).
Nothing is substituted back, so the expressions stay linear in n^2 small
definitions, and a derivative reuses the factorisation: d(M^-1 b)/dx =
M^-1 (db/dx - dM/dx M^-1 b) (docs/design.md section 10.6).

Two forms, both with one reciprocal per pivot multiplied instead of divided:
the adjugate adj(M) * (1/det M) over the opaque entries (small for n <= 3),
and LDL^T, n^3/6 multiplications and n reciprocals. `choose` measures the
operations after CSE of both on a model's kernels and keeps the fewer.
"""
import heapq

import sympy as sp

#: the largest M for which the adjugate is a candidate (its size grows as n!)
ADJUGATE_MAX_N = 3
FORMS = ("adjugate", "LDL^T")


def inverse(M):
    """Minv = adj(M) / det(M)  (eq. 4: g = Minv, symmetric), as closed expressions (small n only)."""
    det = sp.expand(M.det(method="berkowitz"))
    return M.adjugate() / det, det


class Factor:
    """M x = b over opaque symbols named TAG_...: define M's entries and the factorisation in `defs`.

    defs: the kernel's list of (symbol, expression) assignments, appended to in order;
    Ms: M with its entries replaced by their symbols (symmetric). form: "adjugate" or "LDL^T".
    The factorisation is defined on the first solve and shared by every later one.
    """

    def __init__(self, M, defs, tag, form):
        if form not in FORMS:
            raise ValueError(f"solve form {form!r}: allowed {', '.join(FORMS)}")
        self.n, self.defs, self.tag, self.form, self.solves = M.shape[0], defs, tag, form, 0
        n = self.n
        sym = {}
        for i in range(n):
            for j in range(i, n):
                sym[i, j] = self._define(f"{i + 1}_{j + 1}", M[i, j])
        self.Ms = sp.Matrix(n, n, lambda i, j: sym[min(i, j), max(i, j)])
        self.factored = False

    def _define(self, name, expr):
        s = sp.Symbol(f"{self.tag}{name}" if name[0].isdigit() else f"{self.tag}_{name}", real=True)
        self.defs.append((s, sp.sympify(expr)))
        return s

    def _adjugate(self):
        """adj(M) over the opaque entries and idet = 1 / det(M): Minv = adj(M) idet (eq. 4)."""
        det = sp.expand(self.Ms.det(method="berkowitz"))
        self.idet = self._define("idet", 1 / self._define("det", det))
        self.adj = self.Ms.adjugate().applyfunc(sp.expand)

    def _ldl(self):
        """M = L D L^T, L unit lower triangular, iD_j = 1 / D_j; U_ij = L_ij D_j (i > j):

        U_ij = M_ij - sum_k<j L_ik U_jk,  L_ij = U_ij iD_j,  D_j = M_jj - sum_k<j L_jk U_jk.
        M symmetric positive definite: every D_j > 0.
        """
        n, Ms = self.n, self.Ms
        self.L, self.iD = sp.eye(n), [None] * n
        U = {}
        for j in range(n):
            D = Ms[j, j] - sum((self.L[j, k] * U[j, k] for k in range(j)), sp.Integer(0))
            self.iD[j] = self._define(f"iD{j + 1}", 1 / self._define(f"D{j + 1}", D))
            for i in range(j + 1, n):
                u = Ms[i, j] - sum((self.L[i, k] * U[j, k] for k in range(j)), sp.Integer(0))
                U[i, j] = self._define(f"U{i + 1}_{j + 1}", u)
                self.L[i, j] = self._define(f"L{i + 1}_{j + 1}", U[i, j] * self.iD[j])

    def solve(self, b):
        """x = M^-1 b as a column of symbols, each defined in defs (eq. 4)."""
        n, s = self.n, self.solves
        b = sp.Matrix(b)
        if all(e == 0 for e in b):
            return sp.zeros(n, 1)
        if not self.factored:                       # factorised on the first solve, once
            self._adjugate() if self.form == "adjugate" else self._ldl()
            self.factored = True
        self.solves += 1
        if self.form == "adjugate":
            return sp.Matrix([self._define(f"x{s}_{i + 1}", self.idet * sum(
                (self.adj[i, j] * b[j] for j in range(n)), sp.Integer(0))) for i in range(n)])
        y = [None] * n
        for i in range(n):
            y[i] = b[i] - sum((self.L[i, k] * y[k] for k in range(i)), sp.Integer(0))
            if y[i] != 0 and not y[i].is_Symbol:
                y[i] = self._define(f"y{s}_{i + 1}", y[i])
        x = [None] * n
        for i in reversed(range(n)):
            x[i] = self._define(f"x{s}_{i + 1}", y[i] * self.iD[i] - sum(
                (self.L[k, i] * x[k] for k in range(i + 1, n)), sp.Integer(0)))
        return sp.Matrix(x)


def opaque(defs, name, exprs):
    """A column of symbols name1, name2, ... each defined in defs as the entry of exprs (c, G of a loop):
    shared by every expression that reads it, rewritten and printed once."""
    out = []
    for i, e in enumerate(exprs):
        sym = sp.Symbol(f"{name}{i + 1}", real=True)
        defs.append((sym, sp.sympify(e)))
        out.append(sym)
    return sp.Matrix(out)


def split_M_v(Ms, r):
    """(v, rest) with r = Ms v + rest, v read off the terms linear in Ms's symbols; None if r is not of that form.

    Where u = M v + c + G (the flatness torque, eq. 19) of the same model and state, r = u - c - G is M v
    term by term, and Minv r = v exactly (eq. 20) without a solve.
    """
    n = Ms.shape[0]
    where = {Ms[i, j]: (i, j) for i in range(n) for j in range(n)}
    v, rest = [None] * n, []
    for i in range(n):
        terms, seen = [], set()
        for term in sp.Add.make_args(r[i]):
            found = [f for f in sp.Mul.make_args(term) if f in where]
            if len(found) != 1:
                terms.append(term)
                continue
            a, b = where[found[0]]
            j = b if a == i else a
            coeff = sp.Mul(*[f for f in sp.Mul.make_args(term) if f != found[0]])
            if coeff.free_symbols & set(where):
                terms.append(term)
                continue
            if j in seen:
                return None
            seen.add(j)
            if v[j] is None:
                v[j] = coeff
            elif v[j] != coeff:
                return None
        if len(seen) != n:                  # every M_ij v_j once in row i: r_i = sum_j M_ij v_j + rest_i
            return None
        rest.append(sp.Add(*terms))
    return sp.Matrix(v), sp.Matrix(rest)


def ordered(decls):
    """decls [(sym, expr)] sorted so that each comes after the symbols it reads, otherwise in given order
    (a kernel's defs, and derive/emit.py's CSE temporaries with them)."""
    index = {sym: i for i, (sym, _) in enumerate(decls)}
    needs = [{index[s] for s in e.free_symbols if s in index} for _, e in decls]
    users = [[] for _ in decls]
    for i, deps in enumerate(needs):
        for j in deps:
            users[j].append(i)
    ready = [i for i, deps in enumerate(needs) if not deps]
    heapq.heapify(ready)
    out = []
    while ready:
        i = heapq.heappop(ready)
        out.append(decls[i])
        for u in users[i]:
            needs[u].discard(i)
            if not needs[u]:
                heapq.heappush(ready, u)
    assert len(out) == len(decls), "cyclic definitions"
    return out


def needed(decls, roots):
    """The symbols of decls [(sym, expr)] that roots (a set of symbols) need, transitively."""
    needed = set(roots)
    for sym, e in reversed(decls):
        if sym in needed:
            needed |= e.free_symbols
    return needed


def used(defs, exprs):
    """The defs [(sym, expr)] that exprs need, transitively, in dependency order (ordered)."""
    defs = ordered(defs)
    keep = needed(defs, set().union(*(sp.sympify(e).free_symbols for e in exprs)))
    return [(s, e) for s, e in defs if s in keep]
