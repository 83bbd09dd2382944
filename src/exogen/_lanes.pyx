# cython: language_level=3, boundscheck=False, wraparound=False, cdivision=True, initializedcheck=False
"""Batches in SIMD lanes: EXO_LANES runs side by side through the structure-of-arrays kernels.

The same RK4 and metrics as _core.run_batch_chunk, per lane. The kernels
call no sin or cos: they take them as an input (kernels.lane_kernels). The
loop computes the reference's once per distinct time, the angles' at each
step's start with glibc's vector variants (libmvec), and the angles' at the
later stages by the addition formula from the step's start, so results agree
with the scalar loop to rounding, not bit for bit.
"""
from libc.math cimport NAN
from libc.stdlib cimport free, malloc
from libc.string cimport memcpy

include "exo_lanes.pxi"

cdef extern from *:
    """
    #include <string.h>
    #if defined(EXO_LIBMVEC) && defined(__GNUC__)
    __attribute__((simd("notinbranch"), const)) double sin(double);
    __attribute__((simd("notinbranch"), const)) double cos(double);
    #endif
    /* Rows of (sin, cos) pairs advanced by an angle: sc = (sin(a + d), cos(a + d)) from sc0 = (sin a,
     * cos a) and dsc = (sin d, cos d), by the addition formula. */
    static inline void exo_lanes_rotate(int lanes, int pairs, const double *restrict sc0,
                                        const double *restrict dsc, double *restrict sc) {
        for (int p = 0; p < pairs; ++p) {
            const double *restrict s0 = sc0 + (size_t)(2 * p) * lanes, *restrict c0 = s0 + lanes;
            const double *restrict ds = dsc + (size_t)(2 * p) * lanes, *restrict dc = ds + lanes;
            double *restrict s = sc + (size_t)(2 * p) * lanes, *restrict c = s + lanes;
    #ifdef EXO_OMP_SIMD
    #pragma omp simd
    #endif
            for (int l = 0; l < lanes; ++l) {
                s[l] = s0[l] * dc[l] + c0[l] * ds[l];
                c[l] = c0[l] * dc[l] - s0[l] * ds[l];
            }
        }
    }
    /* sin and cos of the angle rows idx[j] of x into trig rows first + 2 j and first + 2 j + 1
     * (kernels.lane_kernels' layout), by libmvec across the lanes. */
    static inline void exo_lanes_angle_trig(int lanes, int n_angles, const int *idx, const double *restrict x,
                                            double *restrict trig, int first) {
        for (int j = 0; j < n_angles; ++j) {
            const double *restrict a = x + (size_t)idx[j] * lanes;
            double *restrict s = trig + (size_t)(first + 2 * j) * lanes;
            double *restrict c = s + lanes;
    #ifdef EXO_OMP_SIMD
    #pragma omp simd
    #endif
            for (int l = 0; l < lanes; ++l) {
                s[l] = sin(a[l]);
                c[l] = cos(a[l]);
            }
        }
    }
    /* The same at the stage state xs from their values trig0 at the step's start x: with
     * d = xs - x, sin(x + d) = sin x cos d + cos x sin d, sin d and cos d by their series to
     * d^9 and d^10 (truncation below 1e-21 for |d| <= 0.05). An angle whose increment
     * exceeds 0.05 in any lane (or is not finite) takes libmvec instead. */
    static inline void exo_lanes_angle_trig_from(int lanes, int n_angles, const int *idx,
                                                 const double *restrict x, const double *restrict xs,
                                                 const double *restrict trig0, double *restrict trig, int first) {
        for (int j = 0; j < n_angles; ++j) {
            const double *restrict a0 = x + (size_t)idx[j] * lanes, *restrict a = xs + (size_t)idx[j] * lanes;
            const double *restrict s0 = trig0 + (size_t)(first + 2 * j) * lanes, *restrict c0 = s0 + lanes;
            double *restrict s = trig + (size_t)(first + 2 * j) * lanes;
            double *restrict c = s + lanes;
            int big = 0;
    #ifdef EXO_OMP_SIMD
    #pragma omp simd reduction(|:big)
    #endif
            for (int l = 0; l < lanes; ++l) {
                const double d = a[l] - a0[l], z = d * d;
                big |= !(fabs(d) <= 0.05);
                const double sd = d + d * z * (-1.0 / 6.0 + z * (1.0 / 120.0 + z * (-1.0 / 5040.0 + z * (1.0 / 362880.0))));
                const double cd = 1.0 + z * (-0.5 + z * (1.0 / 24.0 + z * (-1.0 / 720.0 + z * (1.0 / 40320.0
                                  + z * (-1.0 / 3628800.0)))));
                s[l] = s0[l] * cd + c0[l] * sd;
                c[l] = c0[l] * cd - s0[l] * sd;
            }
            if (big) {
    #ifdef EXO_OMP_SIMD
    #pragma omp simd
    #endif
                for (int l = 0; l < lanes; ++l) {
                    s[l] = sin(a[l]);
                    c[l] = cos(a[l]);
                }
            }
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
    /* x += h/6 (k1 + 2 k2 + 2 k3 + k4); fin[l] = sum of (x - x) over lane l's entries: 0, or NaN
     * when one is not finite. */
    static inline void exo_lanes_rk4_update(int n, int lanes, double *restrict x, double h,
                                            const double *restrict k1, const double *restrict k2,
                                            const double *restrict k3, const double *restrict k4,
                                            double *restrict fin) {
        for (int l = 0; l < lanes; ++l) fin[l] = 0.0;
        for (int i = 0; i < n; ++i) {
            /* row pointers: with Python's -fwrapv an index i * lanes + l defeats the vectoriser */
            double *restrict xi = x + (size_t)i * lanes;
            const double *restrict a = k1 + (size_t)i * lanes, *restrict b = k2 + (size_t)i * lanes;
            const double *restrict c = k3 + (size_t)i * lanes, *restrict d = k4 + (size_t)i * lanes;
    #ifdef EXO_OMP_SIMD
    #pragma omp simd
    #endif
            for (int l = 0; l < lanes; ++l) {
                const double v = xi[l] + (h / 6.0) * (a[l] + 2.0 * b[l] + 2.0 * c[l] + d[l]);
                xi[l] = v;
                fin[l] += v - v;
            }
        }
    }
    /* The tracking-error metrics of _core._batch_run, in the same operations and order, for every
     * lane at once. e holds q1, q2 at the step's start (then e_prev in e + 2 lanes); out the record
     * kernel's outputs (q1d at row 8, q2d at row 10); on: k >= k_on; after: k > k_on;
     * met: IAE1, IAE2, ISE1, ISE2, SSE1, SSE2, then the same after t_on, 12 rows of lanes. */
    static inline void exo_lanes_metrics(int lanes, int trapezoid, double h, double *restrict e,
                                         const double *restrict out, const double *restrict on,
                                         const double *restrict after, double *restrict met) {
        for (int j = 0; j < 2; ++j) {
            const double *restrict now = e + (size_t)j * lanes, *restrict ref = out + (size_t)(8 + 2 * j) * lanes;
            double *restrict prev = e + (size_t)(2 + j) * lanes;
            double *restrict iae = met + (size_t)j * lanes, *restrict ise = met + (size_t)(2 + j) * lanes;
            double *restrict sse = met + (size_t)(4 + j) * lanes;
            double *restrict iae_on = met + (size_t)(6 + j) * lanes, *restrict ise_on = met + (size_t)(8 + j) * lanes;
            double *restrict sse_on = met + (size_t)(10 + j) * lanes;
    #ifdef EXO_OMP_SIMD
    #pragma omp simd
    #endif
            for (int l = 0; l < lanes; ++l) {
                const double ej = now[l] - ref[l], sq = ej * ej;
                sse[l] += sq;
                sse_on[l] += on[l] != 0.0 ? sq : 0.0;
                const double ep = prev[l];
                const double ia = 0.5 * h * (fabs(ep) + fabs(ej));
                const double isq = 0.5 * h * (ep * ep + ej * ej);
                /* the trapezoids start at the second sample (trapezoid: k > 0) */
                iae[l] += trapezoid ? ia : 0.0;
                ise[l] += trapezoid ? isq : 0.0;
                iae_on[l] += after[l] != 0.0 ? ia : 0.0;
                ise_on[l] += after[l] != 0.0 ? isq : 0.0;
                prev[l] = ej;
            }
        }
    }
    """
    void exo_lanes_rotate(int lanes, int pairs, const double *sc0, const double *dsc, double *sc) nogil
    void exo_lanes_angle_trig(int lanes, int n_angles, const int *idx, const double *x, double *trig,
                              int first) nogil
    void exo_lanes_angle_trig_from(int lanes, int n_angles, const int *idx, const double *x, const double *xs,
                                   const double *trig0, double *trig, int first) nogil
    void exo_lanes_axpy(int m, double *out, const double *x, double a, const double *k) nogil
    void exo_lanes_metrics(int lanes, int trapezoid, double h, double *e, const double *out, const double *on,
                           const double *after, double *met) nogil
    void exo_lanes_rk4_update(int n, int lanes, double *x, double h, const double *k1, const double *k2,
                              const double *k3, const double *k4, double *fin) nogil

LANES = EXO_LANES
cdef enum:
    N_OUT = 12
    MAX_ANGLES = 8
    # every REFRESH steps the step's sin and cos come from libmvec again; in between each step's
    # from the last by the addition formula, so that their rounding error never grows past a few ulp
    REFRESH = 8


def run_lanes_chunk(str mode, str variant, double[:, ::1] flat, double[:, ::1] x, double h, long n_steps,
                    long[::1] k_on, long decimate, traj, double[:, ::1] met, double[::1] t_bad,
                    Py_ssize_t start, Py_ssize_t stop, bint extended=False):
    """Runs start..stop in groups of EXO_LANES, in place on x (N, n), met (N, 12), t_bad (N,), traj or None.

    flat: (N, n_params) the parameter records as doubles (PARAMS_DTYPE viewed as float64);
    extended: use the kernels with plant friction and actuator limits (rhsx_, recordx_).
    """
    ext = "x" if extended else ""
    cdef lanes_fn f = lanes_pointer(f"rhs{ext}_{mode}_{variant}")
    cdef lanes_fn rec = lanes_pointer(f"record{ext}_{mode}_{variant}")
    cdef lanes_fn ref = lanes_pointer("reference_trig")
    if f == NULL or rec == NULL:
        raise KeyError(f"no lane kernels for {mode!r}, {variant!r}")
    cdef int n = x.shape[1], L = EXO_LANES, npar = flat.shape[1]
    # trig of a stage (kernels.lane_kernels): the reference's sin, cos, then the state angles'
    cdef int angles[MAX_ANGLES]
    cdef int n_angles = len(LANE_ANGLES[mode]), n_ref = N_REF_TRIG, rows = N_REF_TRIG + 2 * n_angles
    for ai, av in enumerate(LANE_ANGLES[mode]):
        angles[ai] = av
    cdef double[:, :, ::1] tv
    cdef Py_ssize_t samples = 0
    if traj is not None:
        tv = traj
        samples = tv.shape[1]
    cdef double *buf = <double *>malloc((npar + 7 * n + N_OUT + 8 + 2 + 12 + 4 * rows + 2 * N_REF_TRIG) * L
                                        * sizeof(double))
    if buf == NULL:
        raise MemoryError()
    cdef double *P = buf
    cdef double *X = P + npar * L
    cdef double *K1 = X + n * L           # k1 then the recorded outputs: (n + N_OUT) x L
    cdef double *K2 = K1 + (n + N_OUT) * L
    cdef double *K3 = K2 + n * L
    cdef double *K4 = K3 + n * L
    cdef double *XS = K4 + n * L
    cdef double *ON = XS + n * L
    cdef double *E = ON + L               # e1, e2 now; then e1, e2 before: 4 x L
    cdef double *ALIVE = E + 4 * L
    cdef double *AFTER = ALIVE + L        # 1 where k > k_on: the trapezoids after t_on
    cdef double *FIN = AFTER + L          # per lane, sum of x - x: 0 while the state is finite
    cdef double *MET = FIN + L            # the metrics of met, 12 x L, accumulated in the lanes
    # the four stages' trig: stage 1 at (t, x), 2 and 3 at t + h/2, 4 at t + h
    cdef double *T1 = MET + 12 * L
    cdef double *T2 = T1 + rows * L
    cdef double *T3 = T2 + rows * L
    cdef double *T4 = T3 + rows * L
    # sin, cos of the reference's advance over h/2 and h (kernel reference_trig at t = h/2, h)
    cdef double *DH = T4 + rows * L
    cdef double *DF = DH + n_ref * L
    cdef double *X0 = DF + n_ref * L      # the state at the step's start
    cdef double *OUT = K1 + n * L
    cdef Py_ssize_t g, i, j, l, run, last, s, k, width
    cdef double t, half = 0.5 * h
    with nogil:
        g = start
        while g < stop:
            width = min(L, stop - g)
            last = g + width - 1
            for l in range(L):
                run = g + l if l < width else last          # idle lanes repeat the last run
                for j in range(npar):
                    P[j * L + l] = flat[run, j]
                for i in range(n):
                    X[i * L + l] = x[run, i]
                ALIVE[l] = 1.0
                for j in range(12):
                    MET[j * L + l] = 0.0
                for j in range(4):
                    E[j * L + l] = 0.0
                if l < width:
                    t_bad[run] = NAN
            s = 0
            k = 0
            ref(0.0, X, P, ON, T2, T1)
            ref(half, X, P, ON, T2, DH)
            ref(h, X, P, ON, T2, DF)
            exo_lanes_angle_trig(L, n_angles, angles, X, T1, n_ref)
            while True:
                t = k * h
                for l in range(L):
                    run = g + l if l < width else last
                    ON[l] = 1.0 if k >= k_on[run] else 0.0
                    AFTER[l] = 1.0 if k > k_on[run] else 0.0
                if samples and k % decimate == 0:
                    for l in range(width):
                        for i in range(n):
                            tv[g + l, s, i] = X[i * L + l]
                    s += 1
                for l in range(L):
                    E[l] = X[l]
                    E[L + l] = X[2 * L + l]
                rec(t, X, P, ON, T1, K1)
                if k < n_steps:
                    exo_lanes_rotate(L, n_ref // 2, T1, DH, T2)
                    memcpy(T3, T2, n_ref * L * sizeof(double))
                    exo_lanes_rotate(L, n_ref // 2, T1, DF, T4)
                    exo_lanes_axpy(n * L, XS, X, half, K1)
                    exo_lanes_angle_trig_from(L, n_angles, angles, X, XS, T1, T2, n_ref)
                    f(t + half, XS, P, ON, T2, K2)
                    exo_lanes_axpy(n * L, XS, X, half, K2)
                    exo_lanes_angle_trig_from(L, n_angles, angles, X, XS, T1, T3, n_ref)
                    f(t + half, XS, P, ON, T3, K3)
                    exo_lanes_axpy(n * L, XS, X, h, K3)
                    exo_lanes_angle_trig_from(L, n_angles, angles, X, XS, T1, T4, n_ref)
                    f(t + h, XS, P, ON, T4, K4)
                    memcpy(X0, X, n * L * sizeof(double))
                    exo_lanes_rk4_update(n, L, X, h, K1, K2, K3, K4, FIN)
                    # the next step's stage-1 sin and cos
                    if (k + 1) % REFRESH == 0:
                        ref((k + 1) * h, X, P, ON, T2, T1)
                        exo_lanes_angle_trig(L, n_angles, angles, X, T1, n_ref)
                    else:
                        memcpy(T1, T4, n_ref * L * sizeof(double))     # the reference at this t + h
                        exo_lanes_angle_trig_from(L, n_angles, angles, X0, X, T1, T2, n_ref)
                        memcpy(T1 + n_ref * L, T2 + n_ref * L, 2 * n_angles * L * sizeof(double))
                exo_lanes_metrics(L, k > 0, h, E, OUT, ON, AFTER, MET)
                if k < n_steps:
                    for l in range(width):
                        if ALIVE[l] != 0.0 and FIN[l] != 0.0:      # NaN: this lane's state is not finite
                            run = g + l
                            t_bad[run] = (k + 1) * h
                            ALIVE[l] = 0.0
                            for i in range(n):
                                x[run, i] = X[i * L + l]
                            for j in range(12):
                                met[run, j] = MET[j * L + l]
                if k == n_steps:
                    break
                k += 1
            for l in range(width):
                if ALIVE[l] != 0.0:
                    for i in range(n):
                        x[g + l, i] = X[i * L + l]
                    for j in range(12):
                        met[g + l, j] = MET[j * L + l]
            g += width
    free(buf)
