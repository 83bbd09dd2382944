/* The SIMD lanes' vector arithmetic (lanes.pxi, _lanes.pyx): EXO_LANES runs side by side, rows of EXO_LANES
 * doubles (structure of arrays); restrict and omp simd let the compiler vectorise each loop. Plain C99, header
 * only, static inline. EXO_LIBMVEC: sin and cos declared with glibc's vector variants (libmvec). */
#ifndef EXOGEN_LANES_H
#define EXOGEN_LANES_H

#ifndef EXO_LANES
#define EXO_LANES 8
#endif

#include <math.h>
#if defined(EXO_LIBMVEC) && defined(__GNUC__)
__attribute__((simd("notinbranch"), const)) double sin(double);
__attribute__((simd("notinbranch"), const)) double cos(double);
#endif
#include "trig.h"
/* Rows v[0 .. rows - 1] copied into every lane: one reference for the whole group. Each value is read
 * alone (v was just stored by scalar code: a vector read of it would wait for the stores to retire). */
static inline void exo_lanes_broadcast(int lanes, int rows, const double *restrict v, double *restrict out) {
    for (int r = 0; r < rows; ++r) {
        const double x = v[r];
        double *restrict o = out + (size_t)r * (size_t)lanes;
#ifdef EXO_OMP_SIMD
#pragma omp simd
#endif
        for (int l = 0; l < lanes; ++l) o[l] = x;
    }
}
/* out = f t, row by row: the sine's arguments freq_i t per lane. */
static inline void exo_lanes_scale(int n, const double *restrict f, double t, double *restrict out) {
#ifdef EXO_OMP_SIMD
#pragma omp simd
#endif
    for (int i = 0; i < n; ++i) out[i] = f[i] * t;
}
/* Step k's disturbance switch per lane from its onset step kon: on (k >= kon), after (k > kon). */
static inline void exo_lanes_onset(int lanes, long k, const double *restrict kon, double *restrict on,
                                   double *restrict after) {
    const double kk = (double)k;
#ifdef EXO_OMP_SIMD
#pragma omp simd
#endif
    for (int l = 0; l < lanes; ++l) {
        on[l] = kk >= kon[l] ? 1.0 : 0.0;
        after[l] = kk > kon[l] ? 1.0 : 0.0;
    }
}
/* The tracking error e = q - q_d per joint and lane: x's rows q_index[j] less the ref rows j. */
static inline void exo_lanes_error(int lanes, int joints, const int *q_index, const double *restrict x,
                                   const double *restrict ref, double *restrict e) {
    for (int j = 0; j < joints; ++j) {
        const double *restrict q = x + (size_t)q_index[j] * (size_t)lanes;
        const double *restrict qd = ref + (size_t)j * (size_t)lanes;
        double *restrict ej = e + (size_t)j * (size_t)lanes;
#ifdef EXO_OMP_SIMD
#pragma omp simd
#endif
        for (int l = 0; l < lanes; ++l) ej[l] = q[l] - qd[l];
    }
}
/* The lane loop's RK4 arithmetic, vectorised (restrict, omp simd): the same operations in the
 * same order as _core's rk4_step, per entry, so each lane's x equals the scalar loop's to rounding
 * of the kernels alone. */
static inline void exo_lanes_axpy(int m, double *restrict out, const double *restrict x, double a,
                                  const double *restrict k) {
#ifdef EXO_OMP_SIMD
#pragma omp simd
#endif
    for (int i = 0; i < m; ++i) out[i] = x[i] + a * k[i];
}
/* 1 if some lane's v (0, 1 or NaN) is not 0: by their sum, which reduces in fewer instructions than an
 * OR of comparisons. */
static inline int exo_lanes_any(int lanes, const double *restrict v) {
    double sum = 0.0;
#ifdef EXO_OMP_SIMD
#pragma omp simd reduction(+:sum)
#endif
    for (int l = 0; l < lanes; ++l) sum += v[l];
    return sum != 0.0;
}
/* xn = x + h/6 (k1 + 2 k2 + 2 k3 + k4); fin[l] = sum of (xn - xn) over lane l's entries: 0, or NaN
 * when one is not finite. Returns 1 if some lane's fin is not 0. */
static inline int exo_lanes_rk4_update(int n, int lanes, const double *restrict x, double h,
                                       const double *restrict k1, const double *restrict k2,
                                       const double *restrict k3, const double *restrict k4,
                                       double *restrict xn, double *restrict fin) {
    for (int l = 0; l < lanes; ++l) fin[l] = 0.0;
    for (int i = 0; i < n; ++i) {
        /* row pointers: with Python's -fwrapv an index i * lanes + l defeats the vectoriser */
        const double *restrict xi = x + (size_t)i * (size_t)lanes;
        const double *restrict a = k1 + (size_t)i * (size_t)lanes;
        const double *restrict b = k2 + (size_t)i * (size_t)lanes;
        const double *restrict c = k3 + (size_t)i * (size_t)lanes;
        const double *restrict d = k4 + (size_t)i * (size_t)lanes;
        double *restrict o = xn + (size_t)i * (size_t)lanes;
#ifdef EXO_OMP_SIMD
#pragma omp simd
#endif
        for (int l = 0; l < lanes; ++l) {
            const double v = xi[l] + (h / 6.0) * (a[l] + 2.0 * b[l] + 2.0 * c[l] + d[l]);
            o[l] = v;
            fin[l] += v - v;
        }
    }
    return exo_lanes_any(lanes, fin);
}

#endif
