# Batches in SIMD lanes: EXO_LANES runs side by side through a model's structure-of-arrays kernels.
# Included by _native.pyx. The same RK4 and metrics as the scalar loop, per lane. The kernels call
# no sin or cos: the loop computes the reference's once per distinct time, the angles' at each step's
# start with glibc's vector variants (libmvec), and at the later stages by the addition formula from
# the step's start, so results agree with the scalar loop to rounding, not bit for bit.

cdef extern from *:
    """
    #include <string.h>
    #include <math.h>
    #if defined(EXO_LIBMVEC) && defined(__GNUC__)
    __attribute__((simd("notinbranch"), const)) double sin(double);
    __attribute__((simd("notinbranch"), const)) double cos(double);
    #endif
    #include "native/trig.h"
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
    """
    void exo_rotate(int lanes, int pairs, const double *sc0, const double *rot, double *sc) nogil
    void exo_rotation(int lanes, int pairs, const double *half, const double *full, double *rot) nogil
    void exo_sincos_rows(int lanes, int n_angles, const int *idx, const double *x, double *sc) nogil
    void exo_sincos_from(int lanes, int n_angles, const int *idx, const double *x, const double *xs,
                         const double *sc0, double *sc) nogil
    void exo_lanes_axpy(int m, double *out, const double *x, double a, const double *k) nogil
    void exo_lanes_rk4_update(int n, int lanes, double *x, double h, const double *k1, const double *k2,
                              const double *k3, const double *k4, double *fin) nogil

cdef extern from *:
    """
    #ifndef EXO_LANES
    #define EXO_LANES 8
    #endif
    """
    int EXO_LANES

LANES = EXO_LANES
cdef enum:
    MAX_JOINTS = 16
    MAX_ANGLES = 2 * MAX_JOINTS
    # every REFRESH steps the step's sin and cos come from libmvec again; in between each step's
    # from the last by the addition formula, so that their rounding error never grows past a few ulp
    REFRESH = 8


cdef struct Lanes:
    # The buffers of one group of EXO_LANES runs (rows of EXO_LANES doubles).
    double *P
    double *X
    double *K1
    double *K2
    double *K3
    double *K4
    double *XS
    double *X0
    double *ON
    double *AFTER
    double *ALIVE
    double *FIN
    double *E
    double *PREV
    double *MET
    double *T1
    double *T2
    double *T3
    double *T4
    double *DH
    double *DF
    double *REF


cdef double *_lanes_alloc(Lanes *b, int npar, int n, int joints, int rows, int n_ref) noexcept nogil:
    cdef int L = EXO_LANES
    cdef double *buf = <double *>malloc((npar + 8 * n + 4 + 2 * joints + 6 * joints + 4 * rows + 2 * n_ref
                                         + 2 * joints) * L * sizeof(double))
    if buf == NULL:
        return NULL
    b.P = buf
    b.X = b.P + npar * L
    b.K1, b.K2, b.K3, b.K4 = b.X + n * L, b.X + 2 * n * L, b.X + 3 * n * L, b.X + 4 * n * L
    b.XS, b.X0 = b.X + 5 * n * L, b.X + 6 * n * L
    b.ON = b.X + 8 * n * L
    b.AFTER, b.ALIVE, b.FIN = b.ON + L, b.ON + 2 * L, b.ON + 3 * L
    b.E = b.ON + 4 * L
    b.PREV = b.E + joints * L
    b.MET = b.PREV + joints * L
    b.T1 = b.MET + 6 * joints * L
    b.T2, b.T3, b.T4 = b.T1 + rows * L, b.T1 + 2 * rows * L, b.T1 + 3 * rows * L
    b.DH = b.T1 + 4 * rows * L
    b.DF = b.DH + n_ref * L
    b.REF = b.DF + n_ref * L
    return buf


cdef void _lanes_step(Lanes *b, lanes_fn f, int n, int n_ref, int n_angles, const int *angles, double t,
                      double h, long k) noexcept nogil:
    """One RK4 step of every lane from (t, X) with stage 1 already in K1 (rk4_step's stages, per lane)."""
    cdef int L = EXO_LANES
    cdef double half = 0.5 * h
    exo_rotate(L, n_ref // 2, b.T1, b.DH, b.T2)
    memcpy(b.T3, b.T2, n_ref * L * sizeof(double))
    exo_rotate(L, n_ref // 2, b.T1, b.DF, b.T4)
    exo_lanes_axpy(n * L, b.XS, b.X, half, b.K1)
    exo_sincos_from(L, n_angles, angles, b.X, b.XS, b.T1 + n_ref * L, b.T2 + n_ref * L)
    f(t + half, b.XS, b.P, b.ON, b.T2, b.K2)
    exo_lanes_axpy(n * L, b.XS, b.X, half, b.K2)
    exo_sincos_from(L, n_angles, angles, b.X, b.XS, b.T1 + n_ref * L, b.T3 + n_ref * L)
    f(t + half, b.XS, b.P, b.ON, b.T3, b.K3)
    exo_lanes_axpy(n * L, b.XS, b.X, h, b.K3)
    exo_sincos_from(L, n_angles, angles, b.X, b.XS, b.T1 + n_ref * L, b.T4 + n_ref * L)
    f(t + h, b.XS, b.P, b.ON, b.T4, b.K4)
    memcpy(b.X0, b.X, n * L * sizeof(double))
    exo_lanes_rk4_update(n, L, b.X, h, b.K1, b.K2, b.K3, b.K4, b.FIN)


cdef void _lanes_next_trig(Lanes *b, lanes_block_fn ref, int n_ref, int n_angles, const int *angles, long k,
                           double h) noexcept nogil:
    """The next step's stage-1 sin and cos: libmvec every REFRESH steps, else by the addition formula."""
    cdef int L = EXO_LANES
    if (k + 1) % REFRESH == 0:
        ref((k + 1) * h, b.P, b.T2, b.T1)
        exo_sincos_rows(L, n_angles, angles, b.X, b.T1 + n_ref * L)
    else:
        memcpy(b.T1, b.T4, n_ref * L * sizeof(double))     # the reference at this t + h
        exo_sincos_from(L, n_angles, angles, b.X0, b.X, b.T1 + n_ref * L, b.T2 + n_ref * L)
        memcpy(b.T1 + n_ref * L, b.T2 + n_ref * L, 2 * n_angles * L * sizeof(double))


def run_lanes_chunk(int model, int index, double[:, ::1] flat, double[:, ::1] x, double h, long n_steps,
                    long[::1] k_on, long decimate, traj, double[:, ::1] met, double[::1] t_bad, int[::1] angles,
                    int[::1] q_index, int[::1] qd_rows, Py_ssize_t start, Py_ssize_t stop):
    """Runs start..stop in groups of EXO_LANES, in place on x (N, n), met (N, 6 joints), t_bad (N,), traj or None.

    flat: (N, n_params) the parameter records as doubles; angles: the state entries that are angles;
    q_index: the state entry of each q_i; qd_rows: the row of q_d,i in the reference kernel's output.
    """
    cdef lanes_fn f = lanes_pointer(model, index)
    cdef lanes_block_fn ref_trig = lanes_block_pointer(model, 0)
    cdef lanes_block_fn ref = lanes_block_pointer(model, 1)
    if f == NULL or ref_trig == NULL or ref == NULL:
        raise IndexError(f"model {model} has no lane kernel {index}")
    cdef Py_ssize_t N = x.shape[0]
    cdef int n = x.shape[1], L = EXO_LANES, npar = flat.shape[1], joints = q_index.shape[0]
    cdef int n_angles = angles.shape[0], n_ref = 2 * joints, rows = n_ref + 2 * angles.shape[0]
    if not (flat.shape[0] == N and met.shape[0] == N and met.shape[1] == 6 * joints and t_bad.shape[0] == N
            and k_on.shape[0] == N and qd_rows.shape[0] == joints and n_angles <= MAX_ANGLES
            and joints <= MAX_JOINTS and 0 <= start <= stop <= N):
        raise ValueError("lane buffers disagree with the number of runs")
    cdef double[:, :, ::1] tv
    cdef double *tp = NULL
    cdef Py_ssize_t samples = 0
    if traj is not None:
        tv = traj
        samples = tv.shape[1]
        if tv.shape[0] != N or samples != n_steps // decimate + 1 or tv.shape[2] != n:
            raise ValueError("trajectory buffer has the wrong shape")
        tp = &tv[0, 0, 0]
    cdef Lanes b
    cdef double *buf = _lanes_alloc(&b, npar, n, joints, rows, n_ref)
    if buf == NULL:
        raise MemoryError()
    cdef Group grp
    grp.f, grp.ref_trig, grp.ref, grp.flat, grp.npar, grp.x, grp.n = f, ref_trig, ref, &flat[0, 0], npar, &x[0, 0], n
    grp.h, grp.n_steps, grp.k_on, grp.decimate, grp.traj, grp.samples = h, n_steps, &k_on[0], decimate, tp, samples
    grp.met, grp.t_bad, grp.angles, grp.n_angles = &met[0, 0], &t_bad[0], &angles[0] if n_angles else NULL, n_angles
    grp.q_index, grp.qd_rows, grp.joints = &q_index[0], &qd_rows[0], joints
    cdef Py_ssize_t g = start
    with nogil:
        while g < stop:
            _lanes_group(&b, &grp, g, min(L, stop - g))
            g += L
    free(buf)


cdef struct Group:
    # What every group of a lane chunk shares: the kernels, the runs' inputs and outputs.
    lanes_fn f
    lanes_block_fn ref_trig
    lanes_block_fn ref
    const double *flat
    int npar
    double *x
    int n
    double h
    long n_steps
    const long *k_on
    long decimate
    double *traj
    Py_ssize_t samples
    double *met
    double *t_bad
    const int *angles
    int n_angles
    const int *q_index
    const int *qd_rows
    int joints


cdef void _lanes_load(Lanes *b, const Group *c, Py_ssize_t g, Py_ssize_t width) noexcept nogil:
    """Lanes 0..width-1 take runs g.., idle lanes repeat the last run; metrics and t_bad reset."""
    cdef int L = EXO_LANES, i, j, l
    cdef Py_ssize_t run
    for l in range(L):
        run = g + l if l < width else g + width - 1
        for j in range(c.npar):
            b.P[j * L + l] = c.flat[run * c.npar + j]
        for i in range(c.n):
            b.X[i * L + l] = c.x[run * c.n + i]
        b.ALIVE[l] = 1.0
        if l < width:
            c.t_bad[run] = NAN
    memset(b.MET, 0, 6 * c.joints * L * sizeof(double))
    memset(b.PREV, 0, c.joints * L * sizeof(double))


cdef void _lanes_save(Lanes *b, const Group *c, Py_ssize_t run, int l) noexcept nogil:
    cdef int L = EXO_LANES, i, j
    for i in range(c.n):
        c.x[run * c.n + i] = b.X[i * L + l]
    for j in range(6 * c.joints):
        c.met[run * 6 * c.joints + j] = b.MET[j * L + l]
    b.ALIVE[l] = 0.0


cdef void _lanes_error(Lanes *b, const Group *c, double t) noexcept nogil:
    """Stage 1 of every lane at (t, X), and the tracking error e = q - q_d in E."""
    cdef int L = EXO_LANES, j, l
    for j in range(c.joints):
        for l in range(L):
            b.E[j * L + l] = b.X[c.q_index[j] * L + l]
    c.f(t, b.X, b.P, b.ON, b.T1, b.K1)
    c.ref(t, b.P, b.T1, b.REF)
    for j in range(c.joints):
        for l in range(L):
            b.E[j * L + l] -= b.REF[c.qd_rows[j] * L + l]


cdef void _lanes_group(Lanes *b, const Group *c, Py_ssize_t g, Py_ssize_t width) noexcept nogil:
    """One group of runs from their initial states to n_steps: the lane form of the scalar run loop."""
    cdef int L = EXO_LANES, i, l, n_ref = 2 * c.joints
    cdef Py_ssize_t run, s = 0
    cdef long k = 0
    cdef double h = c.h, t
    _lanes_load(b, c, g, width)
    c.ref_trig(0.25 * h, b.P, b.T1, b.T2)          # the reference's rotations by h/2 and h (trig.h)
    c.ref_trig(0.5 * h, b.P, b.T1, b.T3)
    c.ref_trig(h, b.P, b.T1, b.T4)
    exo_rotation(L, n_ref // 2, b.T2, b.T3, b.DH)
    exo_rotation(L, n_ref // 2, b.T3, b.T4, b.DF)
    c.ref_trig(0.0, b.P, b.T2, b.T1)
    exo_sincos_rows(L, c.n_angles, c.angles, b.X, b.T1 + n_ref * L)
    while True:
        t = k * h
        for l in range(L):
            run = g + l if l < width else g + width - 1
            b.ON[l] = 1.0 if k >= c.k_on[run] else 0.0
            b.AFTER[l] = 1.0 if k > c.k_on[run] else 0.0
        if c.samples and k % c.decimate == 0:
            for l in range(width):
                for i in range(c.n):
                    c.traj[((g + l) * c.samples + s) * c.n + i] = b.X[i * L + l]
            s += 1
        _lanes_error(b, c, t)
        if k < c.n_steps:
            _lanes_step(b, c.f, c.n, n_ref, c.n_angles, c.angles, t, h, k)
            _lanes_next_trig(b, c.ref_trig, n_ref, c.n_angles, c.angles, k, h)
        exo_metrics_step(L, c.joints, k > 0, h, b.E, b.PREV, b.ON, b.AFTER, b.MET)
        if k < c.n_steps:
            for l in range(width):
                if b.ALIVE[l] != 0.0 and b.FIN[l] != 0.0:      # NaN: this lane's state is not finite
                    c.t_bad[g + l] = (k + 1) * h
                    _lanes_save(b, c, g + l, l)
        if k == c.n_steps:
            break
        k += 1
    for l in range(width):
        if b.ALIVE[l] != 0.0:
            _lanes_save(b, c, g + l, l)
