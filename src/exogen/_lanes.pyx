# cython: language_level=3, boundscheck=False, wraparound=False, cdivision=True, initializedcheck=False
"""Batches in SIMD lanes: EXO_LANES runs side by side through the structure-of-arrays kernels.

The same RK4 and metrics as _core.run_batch_chunk, per lane; sin and cos are
glibc's vector variants (libmvec), so results agree with the scalar loop to
rounding, not bit for bit.
"""
from libc.math cimport NAN, fabs
from libc.stdlib cimport free, malloc

include "exo_lanes.pxi"

cdef extern from *:
    """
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
    void exo_lanes_axpy(int m, double *out, const double *x, double a, const double *k) nogil
    void exo_lanes_metrics(int lanes, int trapezoid, double h, double *e, const double *out, const double *on,
                           const double *after, double *met) nogil
    void exo_lanes_rk4_update(int n, int lanes, double *x, double h, const double *k1, const double *k2,
                              const double *k3, const double *k4, double *fin) nogil

LANES = EXO_LANES
cdef enum:
    N_OUT = 12
    N_TRIG = 4          # sin, cos of the reference per joint (kernel reference_trig)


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
    cdef double[:, :, ::1] tv
    cdef Py_ssize_t samples = 0
    if traj is not None:
        tv = traj
        samples = tv.shape[1]
    cdef double *buf = <double *>malloc((npar + 6 * n + N_OUT + 8 + 2 + 12 + 3 * N_TRIG) * L * sizeof(double))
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
    # sin, cos of the reference (kernel reference_trig) at the step's t, t + h/2 and t + h
    cdef double *TR0 = MET + 12 * L
    cdef double *TRH = TR0 + N_TRIG * L
    cdef double *TR1 = TRH + N_TRIG * L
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
            ref(0.0, X, P, ON, TRH, TR0)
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
                rec(t, X, P, ON, TR0, K1)
                if k < n_steps:
                    ref(t + half, X, P, ON, TR0, TRH)
                    ref(t + h, X, P, ON, TR0, TR1)
                    exo_lanes_axpy(n * L, XS, X, half, K1)
                    f(t + half, XS, P, ON, TRH, K2)
                    exo_lanes_axpy(n * L, XS, X, half, K2)
                    f(t + half, XS, P, ON, TRH, K3)
                    exo_lanes_axpy(n * L, XS, X, h, K3)
                    f(t + h, XS, P, ON, TR1, K4)
                    TR0, TR1 = TR1, TR0                   # the next step's stage 1 is at this t + h
                    exo_lanes_rk4_update(n, L, X, h, K1, K2, K3, K4, FIN)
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
