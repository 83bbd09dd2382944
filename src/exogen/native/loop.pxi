# The one RK4 step and the one run loop (docs/design.md section 7), over any model's closed-loop kernel.
# Included by _native.pyx. Hooks: the exact-delay history (Delay), the sampled-data controller
# (Sampler), stored samples (Store) and the tracking metrics (Track); each NULL when unused.


cdef struct Delay:
    # Exact delays: a ring of the plant's q_i, qdot_i at the step starts, for q_i(t - r_ij).
    int joints
    long size                # rows of the ring: ceil(max r / h) + 3
    double *q                # (size, joints)
    double *w
    const double *r          # r[i][j], (joints, 2): the record's delays
    double q0[MAX_JOINTS]    # q(0), held before t = 0


cdef struct System:
    # One closed loop of one model: its kernel, its reference's sin and cos, its parameters.
    loop_fn f
    trig_fn ref
    const void *p
    int n                    # state entries
    int n_out                # recorded outputs
    int n_trig               # the reference's sin and cos
    double h
    long k_on                # first step with the disturbance on
    Delay *delay             # NULL: the Taylor (or no) delay, in the kernel


cdef struct Store:
    # Stored samples: every decimate-th step's time, state, outputs (and the sampler's log).
    long decimate
    long count
    double *t
    double *x                # (samples, n)
    double *y                # (samples, n_out)
    double *log              # (samples, n_log) or NULL
    int n_log


cdef struct Track:
    # Tracking-error metrics of one run (metrics.pxi): e = q_i - q_d,i at every step.
    int joints
    int q_index[MAX_JOINTS]  # state entry of q_i
    int qd_index[MAX_JOINTS] # output entry of q_d,i
    double e[MAX_JOINTS]
    double prev[MAX_JOINTS]
    double *met              # 6 joints: IAE, ISE, SSE, then the same over t >= t_on


cdef inline double _hermite(const Delay *d, int i, long k, double h, double s) noexcept nogil:
    """q_i(s) from the ring (steps up to k): cubic Hermite on q and qdot; q_i(0) before t = 0.

    A time past step k (a delay shorter than the stage offset) reads step k.
    """
    if s <= 0.0:
        return d.q0[i]
    cdef long m = <long>floor(s / h)
    cdef int J = d.joints
    if m >= k:
        return d.q[(k % d.size) * J + i]
    cdef long a = (m % d.size) * J + i, b = ((m + 1) % d.size) * J + i
    cdef double th = s / h - m
    cdef double th2 = th * th, th3 = th2 * th
    return ((2 * th3 - 3 * th2 + 1) * d.q[a] + (th3 - 2 * th2 + th) * h * d.w[a]
            + (-2 * th3 + 3 * th2) * d.q[b] + (th3 - th2) * h * d.w[b])


cdef inline const double *_qdel(const System *s, long k, double t, double *qdel) noexcept nogil:
    """qdel[2 i + j] = q_i(t - r_ij) from the history, or NULL without exact delays."""
    cdef const Delay *d = s.delay
    if d == NULL:
        return NULL
    cdef int i, j
    for i in range(d.joints):
        for j in range(2):
            qdel[2 * i + j] = _hermite(d, i, k, s.h, t - d.r[2 * i + j])
    return qdel


cdef inline int rk4_step(const System *s, long k, double *x, double *work, double *trig, int outputs) noexcept nogil:
    """Classical RK4 from step k: x <- x + h/6 (k1 + 2 k2 + 2 k3 + k4). 0 if the new state is not finite.

    Stage 1 also records the outputs at the step's start when asked (work + n).
    work: [k1 (n) | outputs (n_out) | k2 | k3 | k4 | stage state | qdel (2 joints)].
    trig: [at t | at t + h/2 | at t + h], n_trig each: on entry the first holds the reference's
    sin and cos at t, on return at t + h. Stages 2 and 3 share t + h/2.
    """
    cdef int n = s.n, i, finite = 1
    cdef double *k1 = work
    cdef double *k2 = work + n + s.n_out
    cdef double *k3 = k2 + n
    cdef double *k4 = k3 + n
    cdef double *xs = k4 + n
    cdef double *qdel = xs + n
    cdef double *trig_half = trig + s.n_trig
    cdef double *trig_end = trig_half + s.n_trig
    cdef double h = s.h, half = 0.5 * s.h, t = k * s.h
    cdef int on = k >= s.k_on
    s.f(t, x, s.p, on, trig, _qdel(s, k, t, qdel), k1, work + n if outputs else NULL)
    s.ref(t + half, s.p, trig_half)
    s.ref(t + h, s.p, trig_end)
    for i in range(n):
        xs[i] = x[i] + half * k1[i]
    s.f(t + half, xs, s.p, on, trig_half, _qdel(s, k, t + half, qdel), k2, NULL)
    for i in range(n):
        xs[i] = x[i] + half * k2[i]
    s.f(t + half, xs, s.p, on, trig_half, _qdel(s, k, t + half, qdel), k3, NULL)
    for i in range(n):
        xs[i] = x[i] + h * k3[i]
    s.f(t + h, xs, s.p, on, trig_end, _qdel(s, k, t + h, qdel), k4, NULL)
    for i in range(n):
        x[i] = x[i] + (h / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
        if not isfinite(x[i]):
            finite = 0
    memcpy(trig, trig_end, s.n_trig * sizeof(double))
    return finite


cdef inline void record_outputs(const System *s, long k, const double *x, double *work, const double *trig) noexcept nogil:
    """The outputs at step k's state without stepping (the last sample; the Stepper's outputs())."""
    cdef double t = k * s.h
    s.f(t, x, s.p, k >= s.k_on, trig, _qdel(s, k, t, work + 5 * s.n + s.n_out), work, work + s.n)


cdef inline void _remember(Delay *d, long k, const double *x) noexcept nogil:
    cdef int i
    for i in range(d.joints):
        d.q[(k % d.size) * d.joints + i] = x[2 * i]
        d.w[(k % d.size) * d.joints + i] = x[2 * i + 1]


cdef inline void _store(Store *st, const System *s, long k, const double *x) noexcept nogil:
    memcpy(st.x + st.count * s.n, x, s.n * sizeof(double))
    st.t[st.count] = k * s.h


cdef long advance(const System *s, double *x, long k, long k_end, long n_steps, Store *st, Track *tr,
                  Sampler *smp, double *work, double *trig) noexcept nogil:
    """Steps k .. k_end - 1 of a run of n_steps (k_end = n_steps + 1 also records the last sample).

    Per step: the sampler's hook, the history, the stored sample and the metrics' error at the
    step's start, then one rk4_step. Returns the step after the last one taken, or -(k + 1)
    when step k produced a non-finite state (nothing is stored after it).
    """
    cdef int store, i, finite
    cdef int outputs = st != NULL or tr != NULL
    while k < k_end:
        if smp != NULL and k % smp.n_sub == 0:
            sample(smp, k, s.h, x)
        if s.delay != NULL:
            _remember(s.delay, k, x)
        store = st != NULL and k % st.decimate == 0
        if store:
            _store(st, s, k, x)
        if tr != NULL:
            for i in range(tr.joints):
                tr.e[i] = x[tr.q_index[i]]
        if k == n_steps:
            record_outputs(s, k, x, work, trig)
            finite = 1
        elif not rk4_step(s, k, x, work, trig, outputs):
            finite = 0
        else:
            finite = 1
        if store:
            if st.y != NULL:
                memcpy(st.y + st.count * s.n_out, work + s.n, s.n_out * sizeof(double))
            if st.log != NULL:
                sampler_log(smp, st.log + st.count * st.n_log)
            st.count += 1
        if tr != NULL:
            track(tr, work + s.n, k, s.k_on, s.h)
        if not finite:
            return -(k + 1)
        k += 1
    return k


cdef inline void track(Track *tr, const double *out, long k, long k_on, double h) noexcept nogil:
    """Add step k to a run's metrics: e = q - q_d from the state at the step's start and its outputs."""
    cdef double on = 1.0 if k >= k_on else 0.0
    cdef double after = 1.0 if k > k_on else 0.0
    cdef int i
    for i in range(tr.joints):
        tr.e[i] -= out[tr.qd_index[i]]
    exo_metrics_step(1, tr.joints, k > 0, h, tr.e, tr.prev, &on, &after, tr.met)
