# The one RK4 step and the one run loop (native/loop.h, plain C shared with the FMUs), declared for
# _native.pyx. Hooks: the exact-delay history (Delay), the sampled-data controller (Sampler), stored
# samples (Store) and the tracking metrics (Track); each NULL when unused.

cdef extern from "exo_shapes.h":
    pass

cdef extern from "native/loop.h" nogil:
    enum:
        EXO_MAX_ANGLES
    ctypedef struct Delay "exo_delay":
        int joints
        long size
        double *q
        double *w
        const double *r
        double q0[EXO_MAX_JOINTS]
    ctypedef struct Sampler "exo_sampler":
        long n_sub
        int joints
        int u_index
        void *ctrl
        const void *cparams
        ctrl_step_fn step
        ctrl_log_fn log
        const double *noise
        double quantum
        const Reference *ref
        int status
        long faults
    ctypedef struct System "exo_system":
        loop_fn f
        consts_fn consts
        const Reference *ref
        const void *p
        int n_consts
        int n
        int n_out
        int n_angles
        int angles[EXO_MAX_ANGLES]
        double h
        long k_on
        Delay *delay
    ctypedef struct Store "exo_store":
        long decimate
        long count
        double *t
        double *x
        double *y
        double *log
        int n_log
    ctypedef struct Track "exo_track":
        int joints
        int q_index[EXO_MAX_JOINTS]
        int qd_index[EXO_MAX_JOINTS]
        double e[EXO_MAX_JOINTS]
        double prev[EXO_MAX_JOINTS]
        double *met
    long work_size "exo_work_size"(int n, int n_out, int joints, int n_consts)
    long trig_size "exo_trig_size"(int n_angles, int joints)
    void trig_at "exo_trig_at"(const System *s, const double *x, double *trig)
    void trig_start "exo_trig_start"(const System *s, long k, const double *x, double *trig, double *work)
    int rk4_step "exo_rk4_step"(const System *s, long k, double *x, double *work, double *trig, double *out)
    void record_outputs "exo_record_outputs"(const System *s, long k, const double *x, double *work,
                                             double *trig)
    long advance "exo_advance"(const System *s, double *x, long k, long k_end, long n_steps, Store *st, Track *tr,
                               Sampler *smp, double *work, double *trig)
