/* The sin and cos a run loop carries (docs/design.md section 9): rows of (sin, cos) pairs advanced by the
 * addition formula, for the state's angles (a series in the increment) and a sine reference (a fixed
 * rotation per step). Plain C99, header only; shared by the scalar loop (loop.h, lanes = 1) and the SIMD
 * lanes (lanes.pxi), whose rows hold `lanes` values each (structure of arrays). Written as s0 + (small),
 * with cos d - 1 rather than cos d, so each value is within about an ulp of libm's. */
#ifndef EXOGEN_TRIG_H
#define EXOGEN_TRIG_H

#include <math.h>
#include <stddef.h>

#include "exo_series.h"

#if defined(EXO_OMP_SIMD)
#define EXO_SIMD _Pragma("omp simd")
#define EXO_SIMD_OR _Pragma("omp simd reduction(|:big)")
#else
#define EXO_SIMD
#define EXO_SIMD_OR
#endif

/* sin and cos of the pairs' angles by libm: sc[2 p] = sin(a_p), sc[2 p + 1] = cos(a_p). */
static inline void exo_sincos_rows(int lanes, int n_angles, const int *idx, const double *restrict x,
                                   double *restrict sc)
{
    for (int j = 0; j < n_angles; ++j) {
        const double *restrict a = x + (size_t)idx[j] * (size_t)lanes;
        double *restrict s = sc + (size_t)(2 * j) * (size_t)lanes, *restrict c = s + lanes;
        EXO_SIMD
        for (int l = 0; l < lanes; ++l) {
            s[l] = sin(a[l]);
            c[l] = cos(a[l]);
        }
    }
}

/* The rotation by angles d_p from (sin, cos) of d_p (full) and of d_p / 2 (half): (sin d, cos d - 1),
 * with cos d - 1 = -2 sin^2(d / 2) to full precision. */
static inline void exo_rotation(int lanes, int pairs, const double *restrict half, const double *restrict full,
                                double *restrict rot)
{
    for (size_t i = 0; i < (size_t)(2 * pairs) * (size_t)lanes; ++i)
        rot[i] = full[i];
    for (int p = 0; p < pairs; ++p) {
        const double *restrict s = half + (size_t)(2 * p) * (size_t)lanes;
        double *restrict cm = rot + (size_t)(2 * p + 1) * (size_t)lanes;
        for (int l = 0; l < lanes; ++l)
            cm[l] = -2.0 * s[l] * s[l];
    }
}

/* Pairs advanced by their rotation rot (exo_rotation): sc = (sin(a + d), cos(a + d)) from sc0. */
static inline void exo_rotate(int lanes, int pairs, const double *restrict sc0, const double *restrict rot,
                              double *restrict sc)
{
    for (int p = 0; p < pairs; ++p) {
        const size_t r = (size_t)(2 * p) * (size_t)lanes;
        const double *restrict s0 = sc0 + r, *restrict c0 = s0 + lanes, *restrict ds = rot + r;
        const double *restrict dc = ds + lanes;
        double *restrict s = sc + r, *restrict c = s + lanes;
        EXO_SIMD
        for (int l = 0; l < lanes; ++l)
            exo_turn(s0[l], c0[l], ds[l], dc[l], &s[l], &c[l]);
    }
}

/* Steps between libm refreshes of the carried sin and cos (the addition formula in between): the scalar
 * loop (loop.h) and the SIMD lanes (lanes.pxi). */
#ifndef EXO_REFRESH
#define EXO_REFRESH 16
#endif

/* The angles' sin and cos at state xs from their values sc0 at state x: carried over d = xs - x by
 * the series (exo_carry, generated/exo_series.h) while |d| <= EXO_SERIES_MAX. An angle
 * whose increment exceeds EXO_SERIES_MAX in any lane (or is not finite) takes libm instead; that check
 * runs in a loop of its own, so that the compiler cannot speculate libm's call into the series. */
static inline void exo_sincos_from(int lanes, int n_angles, const int *idx, const double *restrict x,
                                   const double *restrict xs, const double *restrict sc0, double *restrict sc)
{
    for (int j = 0; j < n_angles; ++j) {
        const double *restrict a0 = x + (size_t)idx[j] * (size_t)lanes, *restrict a = xs + (size_t)idx[j] * (size_t)lanes;
        const double *restrict s0 = sc0 + (size_t)(2 * j) * (size_t)lanes, *restrict c0 = s0 + lanes;
        double *restrict s = sc + (size_t)(2 * j) * (size_t)lanes, *restrict c = s + lanes;
        int big = 0;
        EXO_SIMD_OR
        for (int l = 0; l < lanes; ++l)
            big |= !(fabs(a[l] - a0[l]) <= EXO_SERIES_MAX);
        if (big) {
            EXO_SIMD
            for (int l = 0; l < lanes; ++l) {
                s[l] = sin(a[l]);
                c[l] = cos(a[l]);
            }
            continue;
        }
        EXO_SIMD
        for (int l = 0; l < lanes; ++l)
            exo_carry(a[l] - a0[l], s0[l], c0[l], &s[l], &c[l]);
    }
}

#endif
