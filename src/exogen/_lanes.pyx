# cython: language_level=3, boundscheck=False, wraparound=False, cdivision=True, initializedcheck=False
"""Batches in SIMD lanes: EXO_LANES runs side by side through the structure-of-arrays kernels.

The same RK4 and metrics as _core.run_batch_chunk, per lane; sin and cos are
glibc's vector variants (libmvec), so results agree with the scalar loop to
rounding, not bit for bit.
"""
from libc.math cimport NAN, fabs
from libc.stdlib cimport free, malloc

include "exo_lanes.pxi"

LANES = EXO_LANES
cdef enum:
    N_OUT = 12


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
    if f == NULL or rec == NULL:
        raise KeyError(f"no lane kernels for {mode!r}, {variant!r}")
    cdef int n = x.shape[1], L = EXO_LANES, npar = flat.shape[1]
    cdef double[:, :, ::1] tv
    cdef Py_ssize_t samples = 0
    if traj is not None:
        tv = traj
        samples = tv.shape[1]
    cdef double *buf = <double *>malloc((npar + 6 * n + N_OUT + 8 + 2 + 12) * L * sizeof(double))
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
    cdef double *OUT = K1 + n * L
    cdef Py_ssize_t g, i, j, l, run, last, s, k, width
    cdef double t, half = 0.5 * h, e, ep, sq, ia, isq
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
                if l < width:
                    t_bad[run] = NAN
            s = 0
            k = 0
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
                rec(t, X, P, ON, K1)
                if k < n_steps:
                    for i in range(n * L):
                        XS[i] = X[i] + half * K1[i]
                    f(t + half, XS, P, ON, K2)
                    for i in range(n * L):
                        XS[i] = X[i] + half * K2[i]
                    f(t + half, XS, P, ON, K3)
                    for i in range(n * L):
                        XS[i] = X[i] + h * K3[i]
                    f(t + h, XS, P, ON, K4)
                    for i in range(n * L):
                        X[i] = X[i] + (h / 6.0) * (K1[i] + 2.0 * K2[i] + 2.0 * K3[i] + K4[i])
                # the metrics of _core._batch_run, in the same order, across the lanes at once
                for j in range(2):
                    for l in range(L):
                        e = E[j * L + l] - OUT[(8 + 2 * j) * L + l]
                        sq = e * e
                        MET[(4 + j) * L + l] += sq
                        MET[(10 + j) * L + l] += sq if ON[l] != 0.0 else 0.0
                        E[j * L + l] = e
                    if k > 0:
                        for l in range(L):
                            e, ep = E[j * L + l], E[(2 + j) * L + l]
                            ia = 0.5 * h * (fabs(ep) + fabs(e))
                            isq = 0.5 * h * (ep * ep + e * e)
                            MET[j * L + l] += ia
                            MET[(2 + j) * L + l] += isq
                            MET[(6 + j) * L + l] += ia if AFTER[l] != 0.0 else 0.0
                            MET[(8 + j) * L + l] += isq if AFTER[l] != 0.0 else 0.0
                    for l in range(L):
                        E[(2 + j) * L + l] = E[j * L + l]
                if k < n_steps:
                    for l in range(L):
                        FIN[l] = 0.0
                    for i in range(n):
                        for l in range(L):
                            FIN[l] += X[i * L + l] - X[i * L + l]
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
