"""The critical path of a kernel's arithmetic in cycles: a latency model of one core (docs/design.md 10.6).

The C a kernel prints evaluates each statement as written: a sum or product
left to right (no reassociation without -ffast-math), a * b + c as one fused
multiply-add where the compiler contracts it. With every input ready at cycle
0 (a closed loop's state, trig, reference and constants), a statement is ready
when its operands are and its own operations are done, the latencies those of
a current x86-64 core: add, multiply and fused multiply-add 4 cycles, a
division 14, a square root 18, a library function 40. The longest chain to any
output is what one call of the kernel waits for when nothing else overlaps it:
derive/emit.py records it per closed loop (Stats.cycles), and solve_form (derive/systems.py) compares
the forms of M x = b by it.
"""
import sympy as sp

#: cycles of one operation (add, multiply and fused multiply-add alike), of a division, a square root and
#: a call of a library function (tanh and the like)
OP, DIV, SQRT, CALL = 4, 14, 18, 40


def _fold(ready, fused=None):
    """Cycles of a chain of two-operand operations over operands ready at `ready`, cheapest first; a fused
    operand (a product inside a sum) takes its last multiplication into the addition."""
    order = sorted(zip(ready, fused or [False] * len(ready)), key=lambda p: p[0])
    at = order[0][0]
    for r, f in order[1:]:
        at = max(at, r - OP if f else r) + OP
    return at


def _mul(e, at):
    """A product: its factors multiplied (a numeric -1 is a sign), a negative power divided."""
    num, den = [], []
    for f in e.args:
        if f.is_Pow and f.exp.is_Number and f.exp < 0:
            den.append(at(f.base) + OP * (abs(int(f.exp)) - 1 if f.exp.is_Integer else 0) +
                       (0 if f.exp.is_Integer else SQRT))
        elif not (f.is_Number and abs(f) == 1):
            num.append(at(f))
    top = _fold(num) if num else 0
    if not den:
        return top
    return max(top, _fold(den) if len(den) > 1 else den[0]) + DIV


def _pow(e, at):
    base, exp = e.base, e.exp
    if exp.is_Integer and exp > 0:
        return at(base) + OP * (int(exp).bit_length() - 1 + bin(int(exp)).count("1") - 1)
    if exp.is_Integer:
        return at(base) + OP * (abs(int(exp)).bit_length() - 1) + DIV
    return at(base) + (SQRT if exp == sp.Rational(1, 2) else CALL)


def latency(e, ready):
    """Cycles until expression e is ready, its free symbols ready at ready[sym] (0 when absent)."""
    def at(x):
        return latency(x, ready)
    if e.is_Symbol:
        return ready.get(e, 0)
    if isinstance(e, sp.UnevaluatedExpr):          # the printer's x*x for x**2 (derive/emit.py optimize)
        return at(e.args[0])
    if e.is_Number or not e.args:
        return 0
    if e.is_Add:
        terms = [t for t in e.args if not t.is_Number]
        fused = [t.is_Mul and not any(f.is_Pow and f.exp.is_Number and f.exp < 0 for f in t.args)
                 and sum(1 for f in t.args if not (f.is_Number and abs(f) == 1)) > 1 for t in terms]
        times = [at(t) for t in terms]
        return _fold(times, fused) + (OP if len(terms) < len(e.args) and len(terms) == 1 else 0)
    if e.is_Mul:
        return _mul(e, at)
    if e.is_Pow:
        return _pow(e, at)
    return max(at(a) for a in e.args) + (OP if len(e.args) > 1 else CALL)


def critical_path(decls, outputs):
    """Cycles of the longest chain from the inputs to any output through the ordered statements decls."""
    ready = {}
    for sym, e in decls:
        ready[sym] = latency(sp.sympify(e), ready)
    return max((latency(sp.sympify(e), ready) for e in outputs), default=0)

