"""generated/exo_series.h: the carried sin and cos of an angle over a small increment (docs/design.md section 7).

sin(a + d) and cos(a + d) from sin a and cos a by the addition formula, with
sin d and cos d - 1 by their Taylor series to d^7 and d^8, the coefficients
from SymPy. One C function, exo_carry, read by the run loop's trig
(src/exogen/native/trig.h) and by every lane kernel, which carries its
angles' sin and cos itself (NAME_lanes.c), so that the series is written once.
"""
import sympy as sp

from .emit import GENERATED_BY

#: the largest increment the series takes (below it the truncation is under 1e-19); past it, libm
SERIES_MAX = "0.03125"
#: the series' orders: sin d to d^7, cos d - 1 to d^8
ORDER = 9


def horner(coeffs, z):
    """c0 + z (c1 + z (c2 + ...)) of rational coefficients, each printed as p.0 / q.0."""
    def num(c):
        return f"{sp.numer(c)}.0 / {sp.denom(c)}.0"
    text = num(coeffs[-1])
    for c in reversed(coeffs[:-1]):
        text = f"{num(c)} + {z} * ({text})"
    return text


def series_h():
    """The header's text: EXO_SERIES_MAX and exo_carry (sin d = d + d z P(z), cos d - 1 = z Q(z), z = d^2)."""
    d = sp.Symbol("d")
    sin_c = [sp.sin(d).series(d, 0, ORDER).removeO().coeff(d, k) for k in range(3, ORDER, 2)]
    cos_c = [sp.cos(d).series(d, 0, ORDER + 1).removeO().coeff(d, k) for k in range(2, ORDER + 1, 2)]
    head = (f"/* The carried sin and cos of an angle over a small increment: docs/design.md section 7.\n *\n"
            f" * GENERATED FILE: written by exogen's {GENERATED_BY}. Do not edit by hand:\n"
            f" * change derive/ and run `make derive`.\n */")
    return f"""{head}
#ifndef EXO_SERIES_H
#define EXO_SERIES_H

/* Increments past this take libm: below it the series' truncation is under 1e-19. */
#define EXO_SERIES_MAX {SERIES_MAX}

/* (sin(a + d), cos(a + d)) into *s, *c from s0 = sin a, c0 = cos a: sin d and cos d - 1 by their series
 * to d^{ORDER - 2} and d^{ORDER - 1}, written as s0 + (small) so that each value is within about an ulp. */
static inline void exo_carry(double d, double s0, double c0, double *s, double *c)
{{
    const double z = d * d;
    const double sd = d + d * z * ({horner(sin_c, "z")});
    const double cm = z * ({horner(cos_c, "z")});
    *s = s0 + (s0 * cm + c0 * sd);
    *c = c0 + (c0 * cm - s0 * sd);
}}

#endif
"""
