"""generated/exo_series.h: the carried sin and cos of an angle over a small increment (docs/design.md section 9).

sin(a + d) and cos(a + d) from sin a and cos a by the addition formula, with
sin d and cos d - 1 by short polynomials in z = d^2 whose coefficients come
from SymPy: each series is the Taylor series, taken as far as its first
omitted term is under TOLERANCE at |d| = SERIES_MAX, then shortened by one
term where a Chebyshev economization over |d| <= SERIES_MAX keeps it under
TOLERANCE. One C function, exo_carry, read by the run loop's trig
(src/exogen/native/trig.h) and by every lane kernel, which carries its
angles' sin and cos itself (NAME_lanes.c), so that the series is written once;
it turns by exo_turn, the addition formula that trig.h's fixed rotation of a
sine reference (exo_rotate) uses too.
"""
import sympy as sp

from .emit import GENERATED_BY

#: the largest increment the series takes, 2^-6 rad (15.6 rad/s at 1 ms); past it, libm
SERIES_MAX = sp.Rational(1, 64)
#: the bound on each series' error over |d| <= SERIES_MAX: 1/32 of an ulp of 1 (2^-52)
TOLERANCE = sp.Rational(1, 2**57)


def horner(coeffs, z):
    """c0 + z (c1 + z (c2 + ...)) of rational coefficients, each printed as p.0 / q.0 (both exact in double)."""
    def num(c):
        assert abs(sp.numer(c)) < 2**53 and sp.denom(c) < 2**53, c
        return f"{sp.numer(c)}.0 / {sp.denom(c)}.0"
    text = num(coeffs[-1])
    for c in reversed(coeffs[:-1]):
        text = f"{num(c)} + {z} * ({text})"
    return text


def economized(coeffs, zmax):
    """(coefficients, error bound) of c0 + c1 z + ... + cn z^n with its top term traded for the shifted
    Chebyshev polynomial's lower ones on 0 <= z <= zmax: degree n - 1, within |cn| zmax^n / 2^(2n-1)."""
    z, n = sp.Symbol("z"), len(coeffs) - 1
    p = sum(c * z**k for k, c in enumerate(coeffs))
    p -= coeffs[-1] * zmax**n * sp.chebyshevt(n, 2 * z / zmax - 1) / 2 ** (2 * n - 1)
    return sp.Poly(sp.expand(p), z).all_coeffs()[::-1], abs(coeffs[-1]) * zmax**n / 2 ** (2 * n - 1)


def series(f, lead):
    """(coefficients c_k, error bound over |d| <= SERIES_MAX, economized?) of f's series from d^lead on, divided
    by d^lead, as a polynomial in z = d^2: f's Taylor terms d^lead, d^(lead+2), ... while the first omitted is
    above TOLERANCE, then one fewer where the economization's error, times |d|^lead, stays under it."""
    d, top = sp.Symbol("d"), SERIES_MAX
    taylor = sp.series(f(d), d, 0, lead + 40).removeO()
    coeffs, k = [], lead
    while not coeffs or abs(taylor.coeff(d, k)) * top**k >= TOLERANCE:
        coeffs.append(taylor.coeff(d, k))
        k += 2
    dropped = abs(taylor.coeff(d, k)) * top**k
    short, err = economized(coeffs, top**2)
    if err * top**lead + dropped < TOLERANCE:
        return short, err * top**lead + dropped, True
    return coeffs, dropped, False


def series_h():
    """The header's text: EXO_SERIES_MAX and exo_carry (sin d = d + d z P(z), cos d - 1 = z Q(z), z = d^2)."""
    sin_c, sin_err, sin_e = series(sp.sin, 3)
    cos_c, cos_err, cos_e = series(sp.cos, 2)
    bound = float(max(sin_err, cos_err))
    shorter = " and ".join(f"{name}'s" for name, e in (("sin", sin_e), ("cos", cos_e)) if e)
    how = "Taylor series" + (f", {shorter} economized" if shorter else "")
    head = (f"/* The carried sin and cos of an angle over a small increment: docs/design.md section 9.\n *\n"
            f" * GENERATED FILE: written by exogen's {GENERATED_BY}. Do not edit by hand:\n"
            f" * change derive/ and run `make derive`.\n */")
    return f"""{head}
#ifndef EXO_SERIES_H
#define EXO_SERIES_H

/* Increments past this (2^{sp.log(SERIES_MAX, 2)} rad) take libm: below it each series is within {bound:.1e} of sin d,
 * cos d - 1. */
#define EXO_SERIES_MAX {float(SERIES_MAX)!r}

/* The addition formula: (sin(a + d), cos(a + d)) into *s, *c from s0 = sin a, c0 = cos a, sd = sin d and
 * cm = cos d - 1, written as s0 + (small) so that each value is within about an ulp. */
static inline void exo_turn(double s0, double c0, double sd, double cm, double *s, double *c)
{{
    *s = s0 + (s0 * cm + c0 * sd);
    *c = c0 + (c0 * cm - s0 * sd);
}}

/* (sin(a + d), cos(a + d)) into *s, *c from s0 = sin a, c0 = cos a: sin d to d^{3 + 2 * len(sin_c) - 2} and
 * cos d - 1 to d^{2 + 2 * len(cos_c) - 2} (their {how}), turned by exo_turn. */
static inline void exo_carry(double d, double s0, double c0, double *s, double *c)
{{
    const double z = d * d;
    const double sd = d + d * z * ({horner(sin_c, "z")});
    const double cm = z * ({horner(cos_c, "z")});
    exo_turn(s0, c0, sd, cm, s, c);
}}

#endif
"""
