"""A closed loop's parameter-only arithmetic, done once per parameter set (docs/design.md section 7).

After CSE, a closed loop still recomputes at every evaluation what depends on
the parameters alone: whole temporaries (m2 d2^2 + I2), and the
parameter-only terms of a sum or factors of a product inside a temporary
that also reads the state (the constant part of det M). split() moves them
into constants: NAME_LOOP_constants(params, c) computes them, with the
parameters the kernel reads as they are, once into c; the kernel reads c.
The arithmetic of each value is unchanged but for the grouping of those terms.
"""
import sympy as sp

from .kernels import XSel


def _fixed(e, known):
    """e reads constants only, and is the same for both plants (no XSel: a selection is compiled per loop)."""
    return e.free_symbols <= known and not e.has(XSel)


class _Lift:
    """Constants found so far: [(sym, expr)] in dependency order, and the symbols known to be constant."""

    def __init__(self, params):
        self.known, self.consts, self.memo = set(params), [], {}
        self.names = sp.numbered_symbols("par", real=True)

    def const(self, e):
        if e not in self.memo:
            s = next(self.names)
            self.memo[e], self.known = s, self.known | {s}
            self.consts.append((s, e))
        return self.memo[e]

    def __call__(self, e):
        """e with its parameter-only parts replaced by constants."""
        if e.is_Atom:
            return e
        if not isinstance(e, sp.Expr):        # a Piecewise's (expr, cond) pairs, its relations
            return e.func(*[self(a) for a in e.args])
        if e.free_symbols and _fixed(e, self.known):
            return self.const(e)
        if isinstance(e, (sp.Add, sp.Mul)):
            fixed = [a for a in e.args if _fixed(a, self.known)]
            rest = [self(a) for a in e.args if not _fixed(a, self.known)]
            if len(fixed) > 1 or (fixed and not fixed[0].is_Atom):
                fixed = [self.const(e.func(*fixed))]
            return e.func(*fixed, *rest)
        return e.func(*[self(a) for a in e.args])


def split(decls, exprs, params):
    """(consts, decls, exprs): consts [(sym, expr)] that read params only (the temporaries among decls that
    do, and the parameter-only parts of the others), in dependency order; decls and exprs reading them."""
    lift, rest = _Lift(params), []
    for s, e in decls:
        if _fixed(e, lift.known):
            lift.consts.append((s, e))
            lift.known = lift.known | {s}
        else:
            rest.append((s, lift(e)))
    return lift.consts, rest, [lift(e) for e in exprs]
