/* The carried sin and cos of an angle over a small increment: docs/design.md section 9.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`). Do not edit by hand:
 * change derive/ and run `make derive`.
 */
#ifndef EXO_SERIES_H
#define EXO_SERIES_H

/* Increments past this (2^-6 rad) take libm: below it each series is within 5.6e-18 of sin d,
 * cos d - 1. */
#define EXO_SERIES_MAX 0.015625

/* The addition formula: (sin(a + d), cos(a + d)) into *s, *c from s0 = sin a, c0 = cos a, sd = sin d and
 * cm = cos d - 1, written as s0 + (small) so that each value is within about an ulp. */
static inline void exo_turn(double s0, double c0, double sd, double cm, double *s, double *c)
{
    *s = s0 + (s0 * cm + c0 * sd);
    *c = c0 + (c0 * cm - s0 * sd);
}

/* (sin(a + d), cos(a + d)) into *s, *c from s0 = sin a, c0 = cos a: sin d to d^5 and
 * cos d - 1 to d^6 (their Taylor series, sin's economized), turned by exo_turn. */
static inline void exo_carry(double d, double s0, double c0, double *s, double *c)
{
    const double z = d * d;
    const double sd = d + d * z * (-112742891519.0 / 676457349120.0 + z * (172031.0 / 20643840.0));
    const double cm = z * (-1.0 / 2.0 + z * (1.0 / 24.0 + z * (-1.0 / 720.0)));
    exo_turn(s0, c0, sd, cm, s, c);
}

#endif
