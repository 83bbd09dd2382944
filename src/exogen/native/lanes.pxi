# Batches in SIMD lanes: EXO_LANES runs side by side through a model's structure-of-arrays kernels.
# Included by _lanes.pyx. The same RK4 step, carried sin and cos and metrics as the scalar loop
# (native/loop.h), per lane (docs/design.md section 9, the SIMD lanes). The kernels call no sin or cos:
# each carries its angles' from the state the loop names by the addition formula (exo_carry,
# generated/exo_series.h), to the stages and from step to step, and the loop takes them from glibc's vector
# variants (libmvec) every REFRESH steps, or from trig.h's exo_sincos_from where an increment is past the
# series (_lanes_stage); a sine reference's sin and
# cos of freq_i t likewise, rotated by h/2 and h (once for the group when its runs share the sine, by libm
# and in one lane, its ref rows copied into every lane; else per lane, by libmvec); any other reference
# once per distinct time for the group (reference.h).
# As in the scalar loop, what depends on a run's parameters alone is computed once per run, by the closed
# loop's constants function (NAME_LOOP_constants, derive/constants.py), into a row per constant.
# Results agree with the scalar loop to rounding, not bit for bit.

cdef extern from "native/lanes.h" nogil:
    void exo_lanes_broadcast(int lanes, int rows, const double *v, double *out) nogil
    void exo_lanes_scale(int n, const double *f, double t, double *out) nogil
    void exo_lanes_onset(int lanes, long k, const double *kon, double *on, double *after) nogil
    void exo_lanes_error(int lanes, int joints, const int *q_index, const double *x, const double *ref,
                         double *e) nogil
    void exo_sincos_rows(int lanes, int n_angles, const int *idx, const double *x, double *sc) nogil
    void exo_sincos_from(int lanes, int n_angles, const int *idx, const double *x, const double *xs,
                         const double *sc0, double *sc) nogil
    void exo_rotation(int lanes, int pairs, const double *half, const double *full, double *rot) nogil
    void exo_rotate(int lanes, int pairs, const double *sc0, const double *rot, double *sc) nogil
    void exo_reference_sincos(const Reference *r, double t, double *sc) nogil
    void exo_reference_sine_sc(const Reference *r, const double *sc, double *ref) nogil
    void exo_reference_sine_rows(int lanes, int joints, const double *amp, const double *freq, const double *off,
                                 const double *sc, double *ref) nogil
    void exo_lanes_axpy(int m, double *out, const double *x, double a, const double *k) nogil
    int exo_lanes_any(int lanes, const double *v) nogil
    int exo_lanes_rk4_update(int n, int lanes, const double *x, double h, const double *k1, const double *k2,
                             const double *k3, const double *k4, double *xn, double *fin) nogil
    enum:
        EXO_REFRESH
    int EXO_LANES


LANES = EXO_LANES
cdef enum:
    MAX_JOINTS = EXO_MAX_JOINTS          # reference.h's, as the scalar loop's
    MAX_ANGLES = 2 * MAX_JOINTS
    # every REFRESH steps the step's sin and cos (of the angles and of a sine reference) come from libm or
    # libmvec again; in between from the last step's by the addition formula (trig.h EXO_REFRESH, the
    # scalar loop's), so that their rounding error never grows past a few ulp
    REFRESH = EXO_REFRESH


cdef struct Lanes:
    # The buffers of one group of EXO_LANES runs (rows of EXO_LANES doubles), and its reference: P the runs'
    # parameter records (a sine reference's rows), C the kernel's constants of them, CT one run's. X and X0,
    # T1 and T2, R1 and R4, SC and SCE trade places instead of being copied. T1: the step's carried sin and
    # cos, T2 a kernel's, T3 exo_sincos_from's; BIG the kernel's lanes past the series.
    double *P
    double *C
    double *CT
    double *X
    double *K1
    double *K2
    double *K3
    double *K4
    double *XS
    double *X0
    double *KON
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
    double *BIG
    double *R1
    double *R2
    double *R4
    double *RV
    double *SC
    double *SCH
    double *SCE
    double *ROT
    double *FT
    int ID[MAX_JOINTS]
    Reference rr
    int shared
    int sine


cdef inline int _sine_lanes(const Lanes *b) noexcept nogil:
    """The lanes of a sine's SC, SCH, SCE and ROT: one when the group shares the sine, else EXO_LANES."""
    return 1 if b.shared else EXO_LANES


cdef inline double *_take(double **at, Py_ssize_t count) noexcept nogil:
    cdef double *p = at[0]
    at[0] = p + count
    return p


cdef double *_lanes_alloc(Lanes *b, int npar, int nc, int n, int joints, int rows) noexcept nogil:
    """The group's buffers in one allocation (freed by the caller), each row of EXO_LANES doubles on a
    64-byte boundary: the buffer's start aligned, the buffers of whole rows first (a vector read or write
    that straddles two cache lines costs two)."""
    cdef Py_ssize_t L = EXO_LANES
    cdef double *buf = <double *>malloc(((npar + nc + 7 * n + 6 + 8 * joints + 3 * rows + 9 * joints
                                          + 11 * joints) * L + 3 * joints + nc + 8) * sizeof(double))
    if buf == NULL:
        return NULL
    cdef double *at = <double *>((<uintptr_t>buf + 63) & ~(<uintptr_t>63))
    b.P, b.C = _take(&at, npar * L), _take(&at, nc * L)
    b.X, b.K1, b.K2, b.K3 = _take(&at, n * L), _take(&at, n * L), _take(&at, n * L), _take(&at, n * L)
    b.K4, b.XS, b.X0 = _take(&at, n * L), _take(&at, n * L), _take(&at, n * L)
    b.KON, b.ON, b.AFTER, b.ALIVE, b.FIN = _take(&at, L), _take(&at, L), _take(&at, L), _take(&at, L), _take(&at, L)
    b.BIG = _take(&at, L)
    b.E, b.PREV, b.MET = _take(&at, joints * L), _take(&at, joints * L), _take(&at, 6 * joints * L)
    b.T1, b.T2, b.T3 = _take(&at, rows * L), _take(&at, rows * L), _take(&at, rows * L)
    b.R1, b.R2, b.R4 = _take(&at, 3 * joints * L), _take(&at, 3 * joints * L), _take(&at, 3 * joints * L)
    b.SC, b.SCH, b.SCE = _take(&at, 2 * joints * L), _take(&at, 2 * joints * L), _take(&at, 2 * joints * L)
    b.ROT, b.FT, b.RV = _take(&at, 4 * joints * L), _take(&at, joints * L), _take(&at, 3 * joints)
    b.CT = _take(&at, nc)
    for j in range(joints):
        b.ID[j] = j
    return buf


cdef inline void _swap(double **a, double **b) noexcept nogil:
    cdef double *t = a[0]
    a[0] = b[0]
    b[0] = t


cdef void _lanes_ref(Lanes *b, const Group *c, double t, double *out) noexcept nogil:
    """A reference other than a sine at t into the ref rows `out`: once for the group (native/reference.h)."""
    reference_eval(&b.rr, t, b.RV)
    exo_lanes_broadcast(EXO_LANES, 3 * c.joints, b.RV, out)


cdef void _lanes_sine_sincos(Lanes *b, const Group *c, double t, double *sc) noexcept nogil:
    """sin and cos of freq_i t into sc: by libm once for the group when its runs share the sine (reference.h;
    sc then holds one lane, _sine_lanes), else in rows per lane (libmvec)."""
    cdef int L = EXO_LANES
    if b.shared:
        exo_reference_sincos(&b.rr, t, sc)
    else:
        exo_lanes_scale(c.joints * L, b.P + c.ref_rows[1] * L, t, b.FT)
        exo_sincos_rows(L, c.joints, b.ID, b.FT, sc)


cdef void _lanes_sine_ref(Lanes *b, const Group *c, const double *sc, double *out) noexcept nogil:
    """A sine reference's ref rows `out` from its sin and cos sc of freq_i t: once for the group, copied into
    every lane, when its runs share the sine; else per lane."""
    cdef int L = EXO_LANES
    if b.shared:
        exo_reference_sine_sc(&b.rr, sc, b.RV)
        exo_lanes_broadcast(L, 3 * c.joints, b.RV, out)
    else:
        exo_reference_sine_rows(L, c.joints, b.P + c.ref_rows[0] * L, b.P + c.ref_rows[1] * L,
                                b.P + c.ref_rows[2] * L, sc, out)


cdef void _lanes_sine_start(Lanes *b, const Group *c) noexcept nogil:
    """A sine reference's rotations by h/2 and h (trig.h exo_rotation), as loop.h's exo_trig_start."""
    cdef int L = _sine_lanes(b), J = c.joints
    _lanes_sine_sincos(b, c, 0.25 * c.h, b.SCH)
    _lanes_sine_sincos(b, c, 0.5 * c.h, b.SCE)
    exo_rotation(L, J, b.SCH, b.SCE, b.ROT)
    _lanes_sine_sincos(b, c, c.h, b.SCH)
    exo_rotation(L, J, b.SCE, b.SCH, b.ROT + 2 * J * L)


cdef void _lanes_refresh(Lanes *b, const Group *c, double t) noexcept nogil:
    """The carried values at (t, X) from libm or libmvec (loop.h exo_refresh): the angles' sin and cos in T1,
    a sine reference's sin and cos of freq_i t in SC and its ref rows R1."""
    exo_sincos_rows(EXO_LANES, c.n_angles, c.angles, b.X, b.T1)
    if b.sine:
        _lanes_sine_sincos(b, c, t, b.SC)
        _lanes_sine_ref(b, c, b.SC, b.R1)


cdef void _lanes_ref_stages(Lanes *b, const Group *c, double t) noexcept nogil:
    """The reference at t + h/2 (R2) and t + h (R4): a sine's by rotating its carried sin and cos (loop.h
    exo_reference_stages), any other kind by its evaluator."""
    cdef int L = _sine_lanes(b), J = c.joints
    if not b.sine:
        _lanes_ref(b, c, t + 0.5 * c.h, b.R2)
        _lanes_ref(b, c, t + c.h, b.R4)
        return
    exo_rotate(L, J, b.SC, b.ROT, b.SCH)
    exo_rotate(L, J, b.SC, b.ROT + 2 * J * L, b.SCE)
    _lanes_sine_ref(b, c, b.SCH, b.R2)
    _lanes_sine_ref(b, c, b.SCE, b.R4)
    _swap(&b.SC, &b.SCE)


cdef inline void _lanes_stage(Lanes *b, const Group *c, double t, const double *xs, const double *x_from,
                              const double *sc_from, const double *ref, double *k) noexcept nogil:
    """k = f(t, xs), the kernel carrying xs's sin and cos from (x_from, sc_from) into T2; if an increment is past
    the series in some lane, again with them from exo_sincos_from (libm for that angle in every lane, trig.h),
    carried over no increment (exact), as the scalar loop's stages take them (loop.h)."""
    c.f(t, xs, x_from, sc_from, b.C, b.ON, ref, k, b.T2, b.BIG)
    if exo_lanes_any(EXO_LANES, b.BIG):
        exo_sincos_from(EXO_LANES, c.n_angles, c.angles, x_from, xs, sc_from, b.T3)
        c.f(t, xs, xs, b.T3, b.C, b.ON, ref, k, b.T2, b.BIG)


cdef int _lanes_step(Lanes *b, const Group *c, double t) noexcept nogil:
    """One RK4 step of every lane from (t, X) with stage 1 already in K1 (loop.h exo_rk4_step's stages, per
    lane); on return X and R1 are step k + 1's, X0 step k's. 1 if some lane's new state is not finite."""
    cdef int L = EXO_LANES, n = c.n, bad
    cdef double h = c.h, half = 0.5 * c.h
    _lanes_ref_stages(b, c, t)
    exo_lanes_axpy(n * L, b.XS, b.X, half, b.K1)
    _lanes_stage(b, c, t + half, b.XS, b.X, b.T1, b.R2, b.K2)
    exo_lanes_axpy(n * L, b.XS, b.X, half, b.K2)
    _lanes_stage(b, c, t + half, b.XS, b.X, b.T1, b.R2, b.K3)
    exo_lanes_axpy(n * L, b.XS, b.X, h, b.K3)
    _lanes_stage(b, c, t + h, b.XS, b.X, b.T1, b.R4, b.K4)
    bad = exo_lanes_rk4_update(n, L, b.X, h, b.K1, b.K2, b.K3, b.K4, b.X0, b.FIN)
    _swap(&b.X, &b.X0)                   # X: the new state, X0: the step's start
    _swap(&b.R1, &b.R4)                  # the reference at the next step's start
    return bad


cdef class LaneKernels:
    """One model's compiled lane kernels for this module's target (native/table.h exo_lanes_table), kept with
    the library that holds them (exogen.models.build). address: what exo_lanes_table_get() returned."""
    cdef const LanesTable *t
    cdef object lib

    def __cinit__(self, size_t address, lib):
        self.t = <const LanesTable *>_table_at(address, 0)
        if self.t.width != EXO_LANES:
            raise ImportError(f"lane kernels of {self.t.width} runs per group, this module runs {EXO_LANES}")
        self.lib = lib

    @property
    def hash(self):
        """The derivation hash the table was compiled with."""
        return self.t.hash.decode()


def run_lanes_chunk(LaneKernels model, int index, double[:, ::1] flat, double[:, ::1] x, double h, long n_steps,
                    long[::1] k_on, long decimate, traj, double[:, ::1] met, double[::1] t_bad, int[::1] angles,
                    int[::1] q_index, _Reference reference not None, Py_ssize_t start, Py_ssize_t stop):
    """Runs start..stop in groups of EXO_LANES, in place on x (N, n), met (N, 6 joints), t_bad (N,), traj or None.

    flat: (N, n_params) the parameter records as doubles; angles: the state entries that are angles;
    q_index: the state entry of each q_i; reference: the _Reference every run tracks (a sine's from its
    own record).
    """
    if not 0 <= index < model.t.n_lanes:
        raise IndexError(f"the model has no lane kernel {index}")
    cdef lanes_fn f = model.t.f[index]
    cdef consts_fn cf = model.t.consts[index]
    cdef Py_ssize_t N = x.shape[0]
    cdef int n = x.shape[1], L = EXO_LANES, npar = flat.shape[1], joints = q_index.shape[0]
    cdef int n_angles = angles.shape[0], rows = 2 * angles.shape[0]
    if not (flat.shape[0] == N and met.shape[0] == N and met.shape[1] == 6 * joints and t_bad.shape[0] == N
            and k_on.shape[0] == N and reference.joints == joints and n_angles <= MAX_ANGLES
            and joints <= MAX_JOINTS and 0 <= start <= stop <= N):
        raise ValueError("lane buffers disagree with the number of runs")
    for i in range(3):
        if reference.fields[i] < 0 or reference.fields[i] % 8 or reference.fields[i] // 8 + joints > npar:
            raise ValueError("the reference's fields are not in the records")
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
    cdef int nc = cf(NULL, NULL)
    cdef double *buf = _lanes_alloc(&b, npar, nc, n, joints, rows)
    if buf == NULL:
        raise MemoryError()
    cdef Group grp
    grp.f, grp.cf, grp.nc, grp.flat, grp.npar, grp.x, grp.n = f, cf, nc, &flat[0, 0], npar, &x[0, 0], n
    grp.h, grp.n_steps, grp.k_on, grp.decimate, grp.traj, grp.samples = h, n_steps, &k_on[0], decimate, tp, samples
    grp.met, grp.t_bad, grp.angles, grp.n_angles = &met[0, 0], &t_bad[0], &angles[0] if n_angles else NULL, n_angles
    grp.q_index, grp.joints, grp.reference = &q_index[0], joints, reference.r
    for i in range(3):
        grp.fields[i], grp.ref_rows[i] = reference.fields[i], reference.fields[i] // 8
    cdef Py_ssize_t g = start
    with nogil:
        while g < stop:
            _lanes_group(&b, &grp, g, min(L, stop - g))
            g += L
    free(buf)


cdef struct Group:
    # What every group of a lane chunk shares: the kernel and its constants (nc of them per run), the runs'
    # inputs and outputs, the reference.
    lanes_fn f
    consts_fn cf
    int nc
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
    int joints
    Reference reference
    Py_ssize_t fields[3]
    int ref_rows[3]


cdef void _lanes_load(Lanes *b, const Group *c, Py_ssize_t g, Py_ssize_t width) noexcept nogil:
    """Lanes 0..width-1 take runs g.., idle lanes repeat the last run; metrics and t_bad reset; the group's
    reference shared unless a sine's amp, freq or offset differ between its lanes."""
    cdef int L = EXO_LANES, i, j, l
    cdef Py_ssize_t run
    for l in range(L):
        run = g + l if l < width else g + width - 1
        for j in range(c.npar):
            b.P[j * L + l] = c.flat[run * c.npar + j]
        c.cf(<const void *>(c.flat + run * c.npar), b.CT)
        for j in range(c.nc):
            b.C[j * L + l] = b.CT[j]
        for i in range(c.n):
            b.X[i * L + l] = c.x[run * c.n + i]
        b.KON[l] = <double>c.k_on[run]
        b.ALIVE[l] = 1.0
        if l < width:
            c.t_bad[run] = NAN
    memset(b.MET, 0, 6 * c.joints * L * sizeof(double))
    memset(b.PREV, 0, c.joints * L * sizeof(double))
    b.rr = ref_bound(c.reference, c.fields, <const unsigned char *>(c.flat + g * c.npar))
    b.shared = 1
    b.sine = b.rr.kind == EXO_REF_SINE
    if b.sine:
        for i in range(3):
            for j in range(c.joints):
                for l in range(1, L):
                    if b.P[(c.ref_rows[i] + j) * L + l] != b.P[(c.ref_rows[i] + j) * L]:
                        b.shared = 0


cdef void _lanes_save(Lanes *b, const Group *c, Py_ssize_t run, int l) noexcept nogil:
    cdef int L = EXO_LANES, i, j
    for i in range(c.n):
        c.x[run * c.n + i] = b.X[i * L + l]
    for j in range(6 * c.joints):
        c.met[run * 6 * c.joints + j] = b.MET[j * L + l]
    b.ALIVE[l] = 0.0


cdef void _lanes_group(Lanes *b, const Group *c, Py_ssize_t g, Py_ssize_t width) noexcept nogil:
    """One group of runs from their initial states to n_steps: the lane form of loop.h's exo_advance."""
    cdef int L = EXO_LANES, i, l, bad = 0
    cdef Py_ssize_t s = 0
    cdef long k = 0
    cdef double h = c.h, t
    _lanes_load(b, c, g, width)
    if b.sine:
        _lanes_sine_start(b, c)
    else:
        _lanes_ref(b, c, 0.0, b.R1)
    while True:
        t = k * h
        if k % REFRESH == 0:
            _lanes_refresh(b, c, t)
        exo_lanes_onset(L, k, b.KON, b.ON, b.AFTER)
        if c.samples and k % c.decimate == 0:
            for l in range(width):
                for i in range(c.n):
                    c.traj[((g + l) * c.samples + s) * c.n + i] = b.X[i * L + l]
            s += 1
        exo_lanes_error(L, c.joints, c.q_index, b.X, b.R1, b.E)
        # stage 1 carries the last step's T1 from X0 to X (or, after a refresh, T1 over no increment)
        _lanes_stage(b, c, t, b.X, b.X if k % REFRESH == 0 else b.X0, b.T1, b.R1, b.K1)
        _swap(&b.T1, &b.T2)
        bad = 0
        if k < c.n_steps:
            bad = _lanes_step(b, c, t)
        exo_metrics_step(L, c.joints, k > 0, h, b.E, b.PREV, b.ON, b.AFTER, b.MET)
        if bad:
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
