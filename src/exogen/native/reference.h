/* The reference trajectory q_d(t) and its first two derivatives, per joint (docs/references.md).
 *
 * One evaluator for every path (the scalar loop, the Stepper, the batches, the SIMD lanes, the sampled-data
 * hook, the FMUs): kind sine (section 6.1: q_d = amp sin(freq t) + offset), fourier (a0 + sum_k a_k cos(k w t)
 * + b_k sin(k w t)) or table (a piecewise polynomial, the quintic spline of a recorded table, optionally
 * periodic); fourier and table optionally blended from an initial posture q0 over [0, blend) (the gait kind,
 * exo_reference_blend). Plain C99, header only, no allocation, no globals: the arrays belong to the caller.
 * The output ref[3 J] is the closed loops' `ref` input (generated NAME_meta.py "reference_layout"):
 * q_d per joint, then qdot_d, then qddot_d. */
#ifndef EXOGEN_REFERENCE_H
#define EXOGEN_REFERENCE_H

#include <math.h>
#include <stddef.h>

/* EXO_HOT marks the functions exogen._native's build compiles twice, for x86-64-v3 and the baseline (GCC's
 * target_clones, setup.py hot()); empty, plain C99. */
#ifndef EXO_HOT
#define EXO_HOT
#endif

/* Joints a reference (and a run loop, loop.h) has at most: exogen._native's references are checked against it. */
#define EXO_MAX_JOINTS 16

enum { EXO_REF_SINE = 0, EXO_REF_FOURIER = 1, EXO_REF_TABLE = 2 };

typedef struct {
    int kind, joints;
    const double *amp, *freq, *offset;  /* sine: (J,) each */
    double w;                           /* fourier: base frequency [rad/s] */
    int harmonics;                      /* fourier: K */
    const double *a0, *a, *b;           /* fourier: a0 (J,), a and b (J, K): harmonic k + 1 of joint i at i K + k */
    long pieces;                        /* table: intervals of the piecewise polynomial */
    int order;                          /* table: polynomial degree (5: quintic) */
    const double *breaks;               /* table: (pieces + 1,) increasing */
    const double *coef;                 /* table: (pieces, J, order + 1), highest power first in (t - breaks[m]) */
    int periodic;                       /* table: t wraps into [breaks[0], breaks[pieces]) */
    double blend;                       /* fourier, table: blend from q0 over [0, blend) [s]; 0: none */
    const double *q0;                   /* (J,) the posture the blend starts from */
} exo_reference;

/* sc[2 i], sc[2 i + 1] = sin, cos of freq_i t: what a sine reference needs (libm). */
static inline void exo_reference_sincos(const exo_reference *r, double t, double *sc)
{
    for (int i = 0; i < r->joints; ++i) {
        sc[2 * i] = sin(r->freq[i] * t);
        sc[2 * i + 1] = cos(r->freq[i] * t);
    }
}

/* q_d = amp sin(freq t) + offset and its derivatives (section 6.1) in rows of `lanes` values (the SIMD lanes'
 * structure of arrays; lanes = 1: one run) from sc = sin, cos of freq t (rows, trig.h's pairs), with amp,
 * freq, offset rows (joints, lanes), into the ref rows (q_d per joint, then qdot_d, then qddot_d). */
static inline void exo_reference_sine_rows(int lanes, int joints, const double *restrict amp,
                                           const double *restrict freq, const double *restrict off,
                                           const double *restrict sc, double *restrict ref)
{
    for (int j = 0; j < joints; ++j) {
        const double *restrict A = amp + (size_t)j * lanes, *restrict F = freq + (size_t)j * lanes;
        const double *restrict O = off + (size_t)j * lanes;
        const double *restrict s = sc + (size_t)(2 * j) * lanes, *restrict c = s + lanes;
        double *restrict q = ref + (size_t)j * lanes, *restrict qd = ref + (size_t)(joints + j) * lanes;
        double *restrict qdd = ref + (size_t)(2 * joints + j) * lanes;
#ifdef EXO_OMP_SIMD
#pragma omp simd
#endif
        for (int l = 0; l < lanes; ++l) {
            q[l] = A[l] * s[l] + O[l];
            qd[l] = A[l] * F[l] * c[l];
            qdd[l] = -A[l] * F[l] * F[l] * s[l];
        }
    }
}

/* The sine reference from sc = sin, cos of freq_i t per joint (exo_reference_sincos's order). */
static inline void exo_reference_sine_sc(const exo_reference *r, const double *sc, double *ref)
{
    exo_reference_sine_rows(1, r->joints, r->amp, r->freq, r->offset, sc, ref);
}

/* q_d = amp sin(freq t) + offset and its derivatives (section 6.1) at t, sin and cos by libm. */
static inline void exo_reference_sine(const exo_reference *r, double t, double *ref)
{
    double sc[2 * EXO_MAX_JOINTS];
    exo_reference_sincos(r, t, sc);
    exo_reference_sine_sc(r, sc, ref);
}

/* a0 + sum_k (a_k cos(k w t) + b_k sin(k w t)), k = 1..K; sin and cos of k w t by the addition formula. */
static inline void exo_reference_fourier(const exo_reference *r, double t, double *ref)
{
    const int J = r->joints, K = r->harmonics;
    const double s1 = sin(r->w * t), c1 = cos(r->w * t);
    for (int i = 0; i < J; ++i) {
        ref[i] = r->a0[i];
        ref[J + i] = 0.0;
        ref[2 * J + i] = 0.0;
    }
    double s = s1, c = c1;
    for (int k = 1; k <= K; ++k) {
        const double kw = k * r->w;
        for (int i = 0; i < J; ++i) {
            const double a = r->a[i * K + k - 1], b = r->b[i * K + k - 1];
            ref[i] += a * c + b * s;
            ref[J + i] += kw * (b * c - a * s);
            ref[2 * J + i] -= kw * kw * (a * c + b * s);
        }
        const double sn = s * c1 + c * s1;
        c = c * c1 - s * s1;
        s = sn;
    }
}

/* The interval m of t: breaks[m] <= t < breaks[m + 1] by bisection, the first or last outside. */
static inline long exo_reference_interval(const exo_reference *r, double t)
{
    long lo = 0, hi = r->pieces;
    while (hi - lo > 1) {
        const long mid = lo + (hi - lo) / 2;
        if (t >= r->breaks[mid])
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

/* The piecewise polynomial and its two derivatives by Horner's rule; periodic tables wrap t. */
static inline void exo_reference_table(const exo_reference *r, double t, double *ref)
{
    const int J = r->joints, n = r->order;
    const double t0 = r->breaks[0], period = r->breaks[r->pieces] - t0;
    if (r->periodic) {
        t = t0 + (t - t0 - period * floor((t - t0) / period));
    }
    const long m = exo_reference_interval(r, t);
    const double x = t - r->breaks[m];
    for (int i = 0; i < J; ++i) {
        const double *c = r->coef + ((size_t)m * J + i) * (n + 1);
        double p = c[0], dp = 0.0, ddp = 0.0;
        for (int j = 1; j <= n; ++j) {
            ddp = ddp * x + 2.0 * dp;
            dp = dp * x + p;
            p = p * x + c[j];
        }
        ref[i] = p;
        ref[J + i] = dp;
        ref[2 * J + i] = ddp;
    }
}

/* q_d = q0 + s (q - q0) for t < blend, s(u) = 10 u^3 - 15 u^4 + 6 u^5 at u = t / blend, with its derivatives
 * by the product rule (docs/references.md, "gait"): q_d, its velocity and acceleration start at q0, 0, 0 and
 * join the curve with both derivatives continuous at t = blend. */
static inline void exo_reference_blend(const exo_reference *r, double t, double *ref)
{
    if (!(r->blend > 0.0) || t >= r->blend)
        return;
    const int J = r->joints;
    const double T = r->blend, u = t > 0.0 ? t / T : 0.0, v = 1.0 - u;
    const double s = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
    const double ds = 30.0 * u * u * v * v / T, dds = 60.0 * u * v * (1.0 - 2.0 * u) / (T * T);
    for (int i = 0; i < J; ++i) {
        const double e = ref[i] - r->q0[i], w = ref[J + i], a = ref[2 * J + i];
        ref[i] = r->q0[i] + s * e;
        ref[J + i] = ds * e + s * w;
        ref[2 * J + i] = dds * e + 2.0 * ds * w + s * a;
    }
}

/* ref[3 J] = (q_d, qdot_d, qddot_d) at t. */
static inline void exo_reference_eval(const exo_reference *r, double t, double *ref)
{
    if (r->kind == EXO_REF_FOURIER)
        exo_reference_fourier(r, t, ref);
    else if (r->kind == EXO_REF_TABLE)
        exo_reference_table(r, t, ref);
    else {
        exo_reference_sine(r, t, ref);
        return;
    }
    exo_reference_blend(r, t, ref);
}

/* ref[3 J i ..] at t[i], i < n: the evaluator in the copy of the run loop (EXO_HOT), so that its values
 * equal the loop's bit for bit. */
EXO_HOT static inline void exo_reference_eval_at(const exo_reference *r, long n, const double *t, double *ref)
{
    for (long i = 0; i < n; ++i)
        exo_reference_eval(r, t[i], ref + 3 * r->joints * i);
}

#endif
