/* The carried sin and cos of an angle over a small increment: docs/design.md section 7.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`). Do not edit by hand:
 * change derive/ and run `make derive`.
 */
#ifndef EXO_SERIES_H
#define EXO_SERIES_H

/* Increments past this take libm: below it the series' truncation is under 1e-19. */
#define EXO_SERIES_MAX 0.03125

/* (sin(a + d), cos(a + d)) into *s, *c from s0 = sin a, c0 = cos a: sin d and cos d - 1 by their series
 * to d^7 and d^8, written as s0 + (small) so that each value is within about an ulp. */
static inline void exo_carry(double d, double s0, double c0, double *s, double *c)
{
    const double z = d * d;
    const double sd = d + d * z * (-1.0 / 6.0 + z * (1.0 / 120.0 + z * (-1.0 / 5040.0)));
    const double cm = z * (-1.0 / 2.0 + z * (1.0 / 24.0 + z * (-1.0 / 720.0 + z * (1.0 / 40320.0))));
    *s = s0 + (s0 * cm + c0 * sd);
    *c = c0 + (c0 * cm - s0 * sd);
}

#endif
