# GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`). Do not edit by hand.
# Every model's kernels: by (model, index), the rows of generated/NAME_meta.py's tables.

ctypedef void (*block_fn)(const double *, const void *, double *) noexcept nogil
ctypedef void (*loop_fn)(double, const double *, const void *, int, const double *, const double *, const double *, double *, double *) noexcept nogil
ctypedef int (*consts_fn)(const void *, double *) noexcept nogil
ctypedef int (*ctrl_params_fn)(void *, const double *, int, int, int) noexcept nogil
ctypedef int (*ctrl_init_fn)(void *, const void *, const double *) noexcept nogil
ctypedef int (*ctrl_step_fn)(void *, const void *, const double *, const double *, const double *, const double *, const double *, double *) noexcept nogil
ctypedef int (*ctrl_log_fn)(const void *, double *) noexcept nogil
ctypedef int (*ctrl_set_fn)(void *, const double *) noexcept nogil

cdef extern from "exo2_params.h" nogil:
    ctypedef struct exo2_params:
        pass

cdef extern from "exo2_kernels.h" nogil:
    void exo2_lagrangian_M(const double *inp, const void *params, double *out)
    void exo2_lagrangian_c(const double *inp, const void *params, double *out)
    void exo2_lagrangian_G(const double *inp, const void *params, double *out)
    void exo2_lagrangian_J(const double *inp, const void *params, double *out)
    void exo2_lagrangian_foot(const double *inp, const void *params, double *out)
    void exo2_lagrangian_qddot(const double *inp, const void *params, double *out)
    void exo2_lagrangian_linearize(const double *inp, const void *params, double *out)
    void exo2_lagrangian_tau_d_jacobian(const double *inp, const void *params, double *out)
    void exo2_lagrangian_momentum_jacobian(const double *inp, const void *params, double *out)
    void exo2_paper_M(const double *inp, const void *params, double *out)
    void exo2_paper_c(const double *inp, const void *params, double *out)
    void exo2_paper_G(const double *inp, const void *params, double *out)
    void exo2_paper_J(const double *inp, const void *params, double *out)
    void exo2_paper_foot(const double *inp, const void *params, double *out)
    void exo2_paper_qddot(const double *inp, const void *params, double *out)
    void exo2_paper_linearize(const double *inp, const void *params, double *out)
    void exo2_paper_tau_d_jacobian(const double *inp, const void *params, double *out)
    void exo2_paper_momentum_jacobian(const double *inp, const void *params, double *out)
    void exo2_passive_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_passive_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_passive_paper(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_passive_paper_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_driven_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_driven_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_driven_paper(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_driven_paper_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_nominal_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_nominal_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_nominal_paper(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_nominal_paper_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_do_full_state_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_do_full_state_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_do_full_state_paper(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_do_full_state_paper_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_hgo_do_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_hgo_do_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_hgo_do_paper(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_hgo_do_paper_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_do_full_state_momentum_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_do_full_state_momentum_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_do_full_state_momentum_paper(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_do_full_state_momentum_paper_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_hgo_do_momentum_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_hgo_do_momentum_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_hgo_do_momentum_paper(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo2_hgo_do_momentum_paper_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    int exo2_passive_lagrangian_constants(const void *params, double *c)
    int exo2_passive_lagrangian_x_constants(const void *params, double *c)
    int exo2_passive_paper_constants(const void *params, double *c)
    int exo2_passive_paper_x_constants(const void *params, double *c)
    int exo2_driven_lagrangian_constants(const void *params, double *c)
    int exo2_driven_lagrangian_x_constants(const void *params, double *c)
    int exo2_driven_paper_constants(const void *params, double *c)
    int exo2_driven_paper_x_constants(const void *params, double *c)
    int exo2_nominal_lagrangian_constants(const void *params, double *c)
    int exo2_nominal_lagrangian_x_constants(const void *params, double *c)
    int exo2_nominal_paper_constants(const void *params, double *c)
    int exo2_nominal_paper_x_constants(const void *params, double *c)
    int exo2_do_full_state_lagrangian_constants(const void *params, double *c)
    int exo2_do_full_state_lagrangian_x_constants(const void *params, double *c)
    int exo2_do_full_state_paper_constants(const void *params, double *c)
    int exo2_do_full_state_paper_x_constants(const void *params, double *c)
    int exo2_hgo_do_lagrangian_constants(const void *params, double *c)
    int exo2_hgo_do_lagrangian_x_constants(const void *params, double *c)
    int exo2_hgo_do_paper_constants(const void *params, double *c)
    int exo2_hgo_do_paper_x_constants(const void *params, double *c)
    int exo2_do_full_state_momentum_lagrangian_constants(const void *params, double *c)
    int exo2_do_full_state_momentum_lagrangian_x_constants(const void *params, double *c)
    int exo2_do_full_state_momentum_paper_constants(const void *params, double *c)
    int exo2_do_full_state_momentum_paper_x_constants(const void *params, double *c)
    int exo2_hgo_do_momentum_lagrangian_constants(const void *params, double *c)
    int exo2_hgo_do_momentum_lagrangian_x_constants(const void *params, double *c)
    int exo2_hgo_do_momentum_paper_constants(const void *params, double *c)
    int exo2_hgo_do_momentum_paper_x_constants(const void *params, double *c)

# GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`). Do not edit by hand.
# Model exo2: its embedded controller (double: exo2_, float: exo2_f32_).
# Shim values: m[2], l[2], d[2], I[2], g[1], kp[2], kd[2], alpha[2], theta[2], tau_max[2], Ts[1].
# Shim log: s[8], tauhat[2], tauhat_d[2], tau[2].

cdef extern from "exo2_controller.h" nogil:
    ctypedef struct exo2_controller_params:
        pass
    ctypedef struct exo2_controller:
        pass
    void exo2_controller_init(exo2_controller *c, const exo2_controller_params *p, const double *q0)
    void exo2_controller_reset(exo2_controller *c, const exo2_controller_params *p, const double *q)
    int exo2_controller_step(exo2_controller *c, const exo2_controller_params *p, const double *q_meas, const double *qdot_meas, const double *q_d, const double *qdot_d, const double *qddot_d, double *tau_out)

# field views of the same C structs, for the shims below only
cdef extern from "exo2_controller.h" nogil:
    ctypedef struct _exo2_model_view "exo2_controller_model":
        double m[2]
        double l[2]
        double d[2]
        double I[2]
        double g
    ctypedef struct _exo2_params_view "exo2_controller_params":
        _exo2_model_view model
        double kp[2]
        double kd[2]
        double alpha[2]
        double theta[2]
        double tau_max[2]
        double Ts
        int config
        int method
        int observer
    ctypedef struct _exo2_state_view "exo2_controller":
        double s[8]
        double tau[2]
        double tauhat[2]
        double tauhat_d[2]
        long k

cdef int exo2_ctrl_params_d(void *p, const double *values, int config, int method, int observer) noexcept nogil:
    cdef _exo2_params_view *q = <_exo2_params_view *> p
    cdef int i
    if config < 0 or config > 3 or method < 0 or method > 1 or observer < 0 or observer > 1:
        return -1
    if not values[19] > 0:
        return -1   # Ts
    for i in range(2):
        q.model.m[i] = values[0 + i]
        q.model.l[i] = values[2 + i]
        q.model.d[i] = values[4 + i]
        q.model.I[i] = values[6 + i]
        q.kp[i] = values[9 + i]
        q.kd[i] = values[11 + i]
        q.alpha[i] = values[13 + i]
        q.theta[i] = values[15 + i]
        q.tau_max[i] = values[17 + i]
    q.model.g = values[8]
    q.Ts = values[19]
    q.config = config
    q.method = method
    q.observer = observer
    return 0

cdef int exo2_ctrl_init_d(void *c, const void *p, const double *q0) noexcept nogil:
    exo2_controller_init(<exo2_controller *> c, <const exo2_controller_params *> p, q0)
    return 0

cdef int exo2_ctrl_reset_d(void *c, const void *p, const double *q) noexcept nogil:
    exo2_controller_reset(<exo2_controller *> c, <const exo2_controller_params *> p, q)
    return 0

cdef int exo2_ctrl_step_d(void *c, const void *p, const double *q, const double *w, const double *qd, const double *qdd, const double *qddd, double *tau) noexcept nogil:
    return exo2_controller_step(<exo2_controller *> c, <const exo2_controller_params *> p, q, w, qd, qdd, qddd, tau)

cdef int exo2_ctrl_log_d(const void *c, double *out) noexcept nogil:
    cdef const _exo2_state_view *x = <const _exo2_state_view *> c
    cdef int i
    for i in range(8):
        out[i] = x.s[i]
    for i in range(2):
        out[8 + i] = x.tauhat[i]
        out[10 + i] = x.tauhat_d[i]
        out[12 + i] = x.tau[i]
    return 0

cdef int exo2_ctrl_set_observer_d(void *c, const double *s) noexcept nogil:
    cdef _exo2_state_view *x = <_exo2_state_view *> c
    cdef int i
    for i in range(8):
        x.s[i] = s[i]
    return 0

cdef extern from "exo2_controller_f32.h" nogil:
    ctypedef struct exo2_f32_controller_params:
        pass
    ctypedef struct exo2_f32_controller:
        pass
    void exo2_f32_controller_init(exo2_f32_controller *c, const exo2_f32_controller_params *p, const float *q0)
    void exo2_f32_controller_reset(exo2_f32_controller *c, const exo2_f32_controller_params *p, const float *q)
    int exo2_f32_controller_step(exo2_f32_controller *c, const exo2_f32_controller_params *p, const float *q_meas, const float *qdot_meas, const float *q_d, const float *qdot_d, const float *qddot_d, float *tau_out)

# field views of the same C structs, for the shims below only
cdef extern from "exo2_controller_f32.h" nogil:
    ctypedef struct _exo2_f32_model_view "exo2_f32_controller_model":
        float m[2]
        float l[2]
        float d[2]
        float I[2]
        float g
    ctypedef struct _exo2_f32_params_view "exo2_f32_controller_params":
        _exo2_f32_model_view model
        float kp[2]
        float kd[2]
        float alpha[2]
        float theta[2]
        float tau_max[2]
        float Ts
        int config
        int method
        int observer
    ctypedef struct _exo2_f32_state_view "exo2_f32_controller":
        float s[8]
        float tau[2]
        float tauhat[2]
        float tauhat_d[2]
        long k

cdef int exo2_ctrl_params_f(void *p, const double *values, int config, int method, int observer) noexcept nogil:
    cdef _exo2_f32_params_view *q = <_exo2_f32_params_view *> p
    cdef int i
    if config < 0 or config > 3 or method < 0 or method > 1 or observer < 0 or observer > 1:
        return -1
    if not values[19] > 0:
        return -1   # Ts
    for i in range(2):
        q.model.m[i] = <float> values[0 + i]
        q.model.l[i] = <float> values[2 + i]
        q.model.d[i] = <float> values[4 + i]
        q.model.I[i] = <float> values[6 + i]
        q.kp[i] = <float> values[9 + i]
        q.kd[i] = <float> values[11 + i]
        q.alpha[i] = <float> values[13 + i]
        q.theta[i] = <float> values[15 + i]
        q.tau_max[i] = <float> values[17 + i]
    q.model.g = <float> values[8]
    q.Ts = <float> values[19]
    q.config = config
    q.method = method
    q.observer = observer
    return 0

cdef int exo2_ctrl_init_f(void *c, const void *p, const double *q0) noexcept nogil:
    cdef float qf[2]
    cdef int i
    for i in range(2):
        qf[i] = <float> q0[i]
    exo2_f32_controller_init(<exo2_f32_controller *> c, <const exo2_f32_controller_params *> p, qf)
    return 0

cdef int exo2_ctrl_reset_f(void *c, const void *p, const double *q) noexcept nogil:
    cdef float qf[2]
    cdef int i
    for i in range(2):
        qf[i] = <float> q[i]
    exo2_f32_controller_reset(<exo2_f32_controller *> c, <const exo2_f32_controller_params *> p, qf)
    return 0

cdef int exo2_ctrl_step_f(void *c, const void *p, const double *q, const double *w, const double *qd, const double *qdd, const double *qddd, double *tau) noexcept nogil:
    cdef float qf[2]
    cdef float wf[2]
    cdef float r0[2]
    cdef float r1[2]
    cdef float r2[2]
    cdef float tf[2]
    cdef int i, status
    for i in range(2):
        qf[i] = <float> q[i]
        wf[i] = <float> w[i] if w != NULL else 0
        r0[i] = <float> qd[i]
        r1[i] = <float> qdd[i]
        r2[i] = <float> qddd[i]
    status = exo2_f32_controller_step(<exo2_f32_controller *> c, <const exo2_f32_controller_params *> p, qf, wf if w != NULL else NULL, r0, r1, r2, tf)
    for i in range(2):
        tau[i] = tf[i]
    return status

cdef int exo2_ctrl_log_f(const void *c, double *out) noexcept nogil:
    cdef const _exo2_f32_state_view *x = <const _exo2_f32_state_view *> c
    cdef int i
    for i in range(8):
        out[i] = x.s[i]
    for i in range(2):
        out[8 + i] = x.tauhat[i]
        out[10 + i] = x.tauhat_d[i]
        out[12 + i] = x.tau[i]
    return 0

cdef int exo2_ctrl_set_observer_f(void *c, const double *s) noexcept nogil:
    cdef _exo2_f32_state_view *x = <_exo2_f32_state_view *> c
    cdef int i
    for i in range(8):
        x.s[i] = <float> s[i]
    return 0

cdef extern from "exo3_params.h" nogil:
    ctypedef struct exo3_params:
        pass

cdef extern from "exo3_kernels.h" nogil:
    void exo3_lagrangian_M(const double *inp, const void *params, double *out)
    void exo3_lagrangian_c(const double *inp, const void *params, double *out)
    void exo3_lagrangian_G(const double *inp, const void *params, double *out)
    void exo3_lagrangian_J(const double *inp, const void *params, double *out)
    void exo3_lagrangian_foot(const double *inp, const void *params, double *out)
    void exo3_lagrangian_qddot(const double *inp, const void *params, double *out)
    void exo3_lagrangian_linearize(const double *inp, const void *params, double *out)
    void exo3_lagrangian_tau_d_jacobian(const double *inp, const void *params, double *out)
    void exo3_lagrangian_momentum_jacobian(const double *inp, const void *params, double *out)
    void exo3_passive_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo3_passive_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo3_driven_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo3_driven_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo3_nominal_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo3_nominal_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo3_do_full_state_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo3_do_full_state_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo3_hgo_do_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo3_hgo_do_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo3_do_full_state_momentum_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo3_do_full_state_momentum_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo3_hgo_do_momentum_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    void exo3_hgo_do_momentum_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *ref, const double *qdel, double *dx, double *out)
    int exo3_passive_lagrangian_constants(const void *params, double *c)
    int exo3_passive_lagrangian_x_constants(const void *params, double *c)
    int exo3_driven_lagrangian_constants(const void *params, double *c)
    int exo3_driven_lagrangian_x_constants(const void *params, double *c)
    int exo3_nominal_lagrangian_constants(const void *params, double *c)
    int exo3_nominal_lagrangian_x_constants(const void *params, double *c)
    int exo3_do_full_state_lagrangian_constants(const void *params, double *c)
    int exo3_do_full_state_lagrangian_x_constants(const void *params, double *c)
    int exo3_hgo_do_lagrangian_constants(const void *params, double *c)
    int exo3_hgo_do_lagrangian_x_constants(const void *params, double *c)
    int exo3_do_full_state_momentum_lagrangian_constants(const void *params, double *c)
    int exo3_do_full_state_momentum_lagrangian_x_constants(const void *params, double *c)
    int exo3_hgo_do_momentum_lagrangian_constants(const void *params, double *c)
    int exo3_hgo_do_momentum_lagrangian_x_constants(const void *params, double *c)

# GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`). Do not edit by hand.
# Model exo3: its embedded controller (double: exo3_, float: exo3_f32_).
# Shim values: m[3], l[3], d[3], I[3], g[1], kp[3], kd[3], alpha[3], theta[3], tau_max[3], Ts[1].
# Shim log: s[12], tauhat[3], tauhat_d[3], tau[3].

cdef extern from "exo3_controller.h" nogil:
    ctypedef struct exo3_controller_params:
        pass
    ctypedef struct exo3_controller:
        pass
    void exo3_controller_init(exo3_controller *c, const exo3_controller_params *p, const double *q0)
    void exo3_controller_reset(exo3_controller *c, const exo3_controller_params *p, const double *q)
    int exo3_controller_step(exo3_controller *c, const exo3_controller_params *p, const double *q_meas, const double *qdot_meas, const double *q_d, const double *qdot_d, const double *qddot_d, double *tau_out)

# field views of the same C structs, for the shims below only
cdef extern from "exo3_controller.h" nogil:
    ctypedef struct _exo3_model_view "exo3_controller_model":
        double m[3]
        double l[3]
        double d[3]
        double I[3]
        double g
    ctypedef struct _exo3_params_view "exo3_controller_params":
        _exo3_model_view model
        double kp[3]
        double kd[3]
        double alpha[3]
        double theta[3]
        double tau_max[3]
        double Ts
        int config
        int method
        int observer
    ctypedef struct _exo3_state_view "exo3_controller":
        double s[12]
        double tau[3]
        double tauhat[3]
        double tauhat_d[3]
        long k

cdef int exo3_ctrl_params_d(void *p, const double *values, int config, int method, int observer) noexcept nogil:
    cdef _exo3_params_view *q = <_exo3_params_view *> p
    cdef int i
    if config < 0 or config > 3 or method < 0 or method > 1 or observer < 0 or observer > 1:
        return -1
    if not values[28] > 0:
        return -1   # Ts
    for i in range(3):
        q.model.m[i] = values[0 + i]
        q.model.l[i] = values[3 + i]
        q.model.d[i] = values[6 + i]
        q.model.I[i] = values[9 + i]
        q.kp[i] = values[13 + i]
        q.kd[i] = values[16 + i]
        q.alpha[i] = values[19 + i]
        q.theta[i] = values[22 + i]
        q.tau_max[i] = values[25 + i]
    q.model.g = values[12]
    q.Ts = values[28]
    q.config = config
    q.method = method
    q.observer = observer
    return 0

cdef int exo3_ctrl_init_d(void *c, const void *p, const double *q0) noexcept nogil:
    exo3_controller_init(<exo3_controller *> c, <const exo3_controller_params *> p, q0)
    return 0

cdef int exo3_ctrl_reset_d(void *c, const void *p, const double *q) noexcept nogil:
    exo3_controller_reset(<exo3_controller *> c, <const exo3_controller_params *> p, q)
    return 0

cdef int exo3_ctrl_step_d(void *c, const void *p, const double *q, const double *w, const double *qd, const double *qdd, const double *qddd, double *tau) noexcept nogil:
    return exo3_controller_step(<exo3_controller *> c, <const exo3_controller_params *> p, q, w, qd, qdd, qddd, tau)

cdef int exo3_ctrl_log_d(const void *c, double *out) noexcept nogil:
    cdef const _exo3_state_view *x = <const _exo3_state_view *> c
    cdef int i
    for i in range(12):
        out[i] = x.s[i]
    for i in range(3):
        out[12 + i] = x.tauhat[i]
        out[15 + i] = x.tauhat_d[i]
        out[18 + i] = x.tau[i]
    return 0

cdef int exo3_ctrl_set_observer_d(void *c, const double *s) noexcept nogil:
    cdef _exo3_state_view *x = <_exo3_state_view *> c
    cdef int i
    for i in range(12):
        x.s[i] = s[i]
    return 0

cdef extern from "exo3_controller_f32.h" nogil:
    ctypedef struct exo3_f32_controller_params:
        pass
    ctypedef struct exo3_f32_controller:
        pass
    void exo3_f32_controller_init(exo3_f32_controller *c, const exo3_f32_controller_params *p, const float *q0)
    void exo3_f32_controller_reset(exo3_f32_controller *c, const exo3_f32_controller_params *p, const float *q)
    int exo3_f32_controller_step(exo3_f32_controller *c, const exo3_f32_controller_params *p, const float *q_meas, const float *qdot_meas, const float *q_d, const float *qdot_d, const float *qddot_d, float *tau_out)

# field views of the same C structs, for the shims below only
cdef extern from "exo3_controller_f32.h" nogil:
    ctypedef struct _exo3_f32_model_view "exo3_f32_controller_model":
        float m[3]
        float l[3]
        float d[3]
        float I[3]
        float g
    ctypedef struct _exo3_f32_params_view "exo3_f32_controller_params":
        _exo3_f32_model_view model
        float kp[3]
        float kd[3]
        float alpha[3]
        float theta[3]
        float tau_max[3]
        float Ts
        int config
        int method
        int observer
    ctypedef struct _exo3_f32_state_view "exo3_f32_controller":
        float s[12]
        float tau[3]
        float tauhat[3]
        float tauhat_d[3]
        long k

cdef int exo3_ctrl_params_f(void *p, const double *values, int config, int method, int observer) noexcept nogil:
    cdef _exo3_f32_params_view *q = <_exo3_f32_params_view *> p
    cdef int i
    if config < 0 or config > 3 or method < 0 or method > 1 or observer < 0 or observer > 1:
        return -1
    if not values[28] > 0:
        return -1   # Ts
    for i in range(3):
        q.model.m[i] = <float> values[0 + i]
        q.model.l[i] = <float> values[3 + i]
        q.model.d[i] = <float> values[6 + i]
        q.model.I[i] = <float> values[9 + i]
        q.kp[i] = <float> values[13 + i]
        q.kd[i] = <float> values[16 + i]
        q.alpha[i] = <float> values[19 + i]
        q.theta[i] = <float> values[22 + i]
        q.tau_max[i] = <float> values[25 + i]
    q.model.g = <float> values[12]
    q.Ts = <float> values[28]
    q.config = config
    q.method = method
    q.observer = observer
    return 0

cdef int exo3_ctrl_init_f(void *c, const void *p, const double *q0) noexcept nogil:
    cdef float qf[3]
    cdef int i
    for i in range(3):
        qf[i] = <float> q0[i]
    exo3_f32_controller_init(<exo3_f32_controller *> c, <const exo3_f32_controller_params *> p, qf)
    return 0

cdef int exo3_ctrl_reset_f(void *c, const void *p, const double *q) noexcept nogil:
    cdef float qf[3]
    cdef int i
    for i in range(3):
        qf[i] = <float> q[i]
    exo3_f32_controller_reset(<exo3_f32_controller *> c, <const exo3_f32_controller_params *> p, qf)
    return 0

cdef int exo3_ctrl_step_f(void *c, const void *p, const double *q, const double *w, const double *qd, const double *qdd, const double *qddd, double *tau) noexcept nogil:
    cdef float qf[3]
    cdef float wf[3]
    cdef float r0[3]
    cdef float r1[3]
    cdef float r2[3]
    cdef float tf[3]
    cdef int i, status
    for i in range(3):
        qf[i] = <float> q[i]
        wf[i] = <float> w[i] if w != NULL else 0
        r0[i] = <float> qd[i]
        r1[i] = <float> qdd[i]
        r2[i] = <float> qddd[i]
    status = exo3_f32_controller_step(<exo3_f32_controller *> c, <const exo3_f32_controller_params *> p, qf, wf if w != NULL else NULL, r0, r1, r2, tf)
    for i in range(3):
        tau[i] = tf[i]
    return status

cdef int exo3_ctrl_log_f(const void *c, double *out) noexcept nogil:
    cdef const _exo3_f32_state_view *x = <const _exo3_f32_state_view *> c
    cdef int i
    for i in range(12):
        out[i] = x.s[i]
    for i in range(3):
        out[12 + i] = x.tauhat[i]
        out[15 + i] = x.tauhat_d[i]
        out[18 + i] = x.tau[i]
    return 0

cdef int exo3_ctrl_set_observer_f(void *c, const double *s) noexcept nogil:
    cdef _exo3_f32_state_view *x = <_exo3_f32_state_view *> c
    cdef int i
    for i in range(12):
        x.s[i] = <float> s[i]
    return 0

N_MODELS = 2

cdef size_t params_size(int model) noexcept nogil:
    if model == 0:
        return sizeof(exo2_params)
    if model == 1:
        return sizeof(exo3_params)
    return 0

cdef int model_joints(int model) noexcept nogil:
    if model == 0:
        return 2
    if model == 1:
        return 3
    return 0

cdef block_fn block_pointer(int model, int index) noexcept nogil:
    if model == 0:
        if index == 0:
            return exo2_lagrangian_M
        elif index == 1:
            return exo2_lagrangian_c
        elif index == 2:
            return exo2_lagrangian_G
        elif index == 3:
            return exo2_lagrangian_J
        elif index == 4:
            return exo2_lagrangian_foot
        elif index == 5:
            return exo2_lagrangian_qddot
        elif index == 6:
            return exo2_lagrangian_linearize
        elif index == 7:
            return exo2_lagrangian_tau_d_jacobian
        elif index == 8:
            return exo2_lagrangian_momentum_jacobian
        elif index == 9:
            return exo2_paper_M
        elif index == 10:
            return exo2_paper_c
        elif index == 11:
            return exo2_paper_G
        elif index == 12:
            return exo2_paper_J
        elif index == 13:
            return exo2_paper_foot
        elif index == 14:
            return exo2_paper_qddot
        elif index == 15:
            return exo2_paper_linearize
        elif index == 16:
            return exo2_paper_tau_d_jacobian
        elif index == 17:
            return exo2_paper_momentum_jacobian
    elif model == 1:
        if index == 0:
            return exo3_lagrangian_M
        elif index == 1:
            return exo3_lagrangian_c
        elif index == 2:
            return exo3_lagrangian_G
        elif index == 3:
            return exo3_lagrangian_J
        elif index == 4:
            return exo3_lagrangian_foot
        elif index == 5:
            return exo3_lagrangian_qddot
        elif index == 6:
            return exo3_lagrangian_linearize
        elif index == 7:
            return exo3_lagrangian_tau_d_jacobian
        elif index == 8:
            return exo3_lagrangian_momentum_jacobian
    return NULL

cdef loop_fn loop_pointer(int model, int index) noexcept nogil:
    if model == 0:
        if index == 0:
            return exo2_passive_lagrangian
        elif index == 1:
            return exo2_passive_lagrangian_x
        elif index == 2:
            return exo2_passive_paper
        elif index == 3:
            return exo2_passive_paper_x
        elif index == 4:
            return exo2_driven_lagrangian
        elif index == 5:
            return exo2_driven_lagrangian_x
        elif index == 6:
            return exo2_driven_paper
        elif index == 7:
            return exo2_driven_paper_x
        elif index == 8:
            return exo2_nominal_lagrangian
        elif index == 9:
            return exo2_nominal_lagrangian_x
        elif index == 10:
            return exo2_nominal_paper
        elif index == 11:
            return exo2_nominal_paper_x
        elif index == 12:
            return exo2_do_full_state_lagrangian
        elif index == 13:
            return exo2_do_full_state_lagrangian_x
        elif index == 14:
            return exo2_do_full_state_paper
        elif index == 15:
            return exo2_do_full_state_paper_x
        elif index == 16:
            return exo2_hgo_do_lagrangian
        elif index == 17:
            return exo2_hgo_do_lagrangian_x
        elif index == 18:
            return exo2_hgo_do_paper
        elif index == 19:
            return exo2_hgo_do_paper_x
        elif index == 20:
            return exo2_do_full_state_momentum_lagrangian
        elif index == 21:
            return exo2_do_full_state_momentum_lagrangian_x
        elif index == 22:
            return exo2_do_full_state_momentum_paper
        elif index == 23:
            return exo2_do_full_state_momentum_paper_x
        elif index == 24:
            return exo2_hgo_do_momentum_lagrangian
        elif index == 25:
            return exo2_hgo_do_momentum_lagrangian_x
        elif index == 26:
            return exo2_hgo_do_momentum_paper
        elif index == 27:
            return exo2_hgo_do_momentum_paper_x
    elif model == 1:
        if index == 0:
            return exo3_passive_lagrangian
        elif index == 1:
            return exo3_passive_lagrangian_x
        elif index == 2:
            return exo3_driven_lagrangian
        elif index == 3:
            return exo3_driven_lagrangian_x
        elif index == 4:
            return exo3_nominal_lagrangian
        elif index == 5:
            return exo3_nominal_lagrangian_x
        elif index == 6:
            return exo3_do_full_state_lagrangian
        elif index == 7:
            return exo3_do_full_state_lagrangian_x
        elif index == 8:
            return exo3_hgo_do_lagrangian
        elif index == 9:
            return exo3_hgo_do_lagrangian_x
        elif index == 10:
            return exo3_do_full_state_momentum_lagrangian
        elif index == 11:
            return exo3_do_full_state_momentum_lagrangian_x
        elif index == 12:
            return exo3_hgo_do_momentum_lagrangian
        elif index == 13:
            return exo3_hgo_do_momentum_lagrangian_x
    return NULL

cdef consts_fn consts_pointer(int model, int index) noexcept nogil:
    if model == 0:
        if index == 0:
            return exo2_passive_lagrangian_constants
        elif index == 1:
            return exo2_passive_lagrangian_x_constants
        elif index == 2:
            return exo2_passive_paper_constants
        elif index == 3:
            return exo2_passive_paper_x_constants
        elif index == 4:
            return exo2_driven_lagrangian_constants
        elif index == 5:
            return exo2_driven_lagrangian_x_constants
        elif index == 6:
            return exo2_driven_paper_constants
        elif index == 7:
            return exo2_driven_paper_x_constants
        elif index == 8:
            return exo2_nominal_lagrangian_constants
        elif index == 9:
            return exo2_nominal_lagrangian_x_constants
        elif index == 10:
            return exo2_nominal_paper_constants
        elif index == 11:
            return exo2_nominal_paper_x_constants
        elif index == 12:
            return exo2_do_full_state_lagrangian_constants
        elif index == 13:
            return exo2_do_full_state_lagrangian_x_constants
        elif index == 14:
            return exo2_do_full_state_paper_constants
        elif index == 15:
            return exo2_do_full_state_paper_x_constants
        elif index == 16:
            return exo2_hgo_do_lagrangian_constants
        elif index == 17:
            return exo2_hgo_do_lagrangian_x_constants
        elif index == 18:
            return exo2_hgo_do_paper_constants
        elif index == 19:
            return exo2_hgo_do_paper_x_constants
        elif index == 20:
            return exo2_do_full_state_momentum_lagrangian_constants
        elif index == 21:
            return exo2_do_full_state_momentum_lagrangian_x_constants
        elif index == 22:
            return exo2_do_full_state_momentum_paper_constants
        elif index == 23:
            return exo2_do_full_state_momentum_paper_x_constants
        elif index == 24:
            return exo2_hgo_do_momentum_lagrangian_constants
        elif index == 25:
            return exo2_hgo_do_momentum_lagrangian_x_constants
        elif index == 26:
            return exo2_hgo_do_momentum_paper_constants
        elif index == 27:
            return exo2_hgo_do_momentum_paper_x_constants
    elif model == 1:
        if index == 0:
            return exo3_passive_lagrangian_constants
        elif index == 1:
            return exo3_passive_lagrangian_x_constants
        elif index == 2:
            return exo3_driven_lagrangian_constants
        elif index == 3:
            return exo3_driven_lagrangian_x_constants
        elif index == 4:
            return exo3_nominal_lagrangian_constants
        elif index == 5:
            return exo3_nominal_lagrangian_x_constants
        elif index == 6:
            return exo3_do_full_state_lagrangian_constants
        elif index == 7:
            return exo3_do_full_state_lagrangian_x_constants
        elif index == 8:
            return exo3_hgo_do_lagrangian_constants
        elif index == 9:
            return exo3_hgo_do_lagrangian_x_constants
        elif index == 10:
            return exo3_do_full_state_momentum_lagrangian_constants
        elif index == 11:
            return exo3_do_full_state_momentum_lagrangian_x_constants
        elif index == 12:
            return exo3_hgo_do_momentum_lagrangian_constants
        elif index == 13:
            return exo3_hgo_do_momentum_lagrangian_x_constants
    return NULL

cdef int loop_angles(int model, int index, int *out) noexcept nogil:
    """The closed loop's angle state entries into out (at most EXO_MAX_ANGLES); their count, or -1."""
    if model == 0:
        if index == 0:
            out[0] = 0
            out[1] = 2
            return 2
        elif index == 1:
            out[0] = 0
            out[1] = 2
            return 2
        elif index == 2:
            out[0] = 0
            out[1] = 2
            return 2
        elif index == 3:
            out[0] = 0
            out[1] = 2
            return 2
        elif index == 4:
            out[0] = 0
            out[1] = 2
            return 2
        elif index == 5:
            out[0] = 0
            out[1] = 2
            return 2
        elif index == 6:
            out[0] = 0
            out[1] = 2
            return 2
        elif index == 7:
            out[0] = 0
            out[1] = 2
            return 2
        elif index == 8:
            out[0] = 0
            out[1] = 2
            return 2
        elif index == 9:
            out[0] = 0
            out[1] = 2
            return 2
        elif index == 10:
            out[0] = 0
            out[1] = 2
            return 2
        elif index == 11:
            out[0] = 0
            out[1] = 2
            return 2
        elif index == 12:
            out[0] = 0
            out[1] = 2
            return 2
        elif index == 13:
            out[0] = 0
            out[1] = 2
            return 2
        elif index == 14:
            out[0] = 0
            out[1] = 2
            return 2
        elif index == 15:
            out[0] = 0
            out[1] = 2
            return 2
        elif index == 16:
            out[0] = 0
            out[1] = 2
            out[2] = 4
            out[3] = 6
            return 4
        elif index == 17:
            out[0] = 0
            out[1] = 2
            out[2] = 4
            out[3] = 6
            return 4
        elif index == 18:
            out[0] = 0
            out[1] = 2
            out[2] = 4
            out[3] = 6
            return 4
        elif index == 19:
            out[0] = 0
            out[1] = 2
            out[2] = 4
            out[3] = 6
            return 4
        elif index == 20:
            out[0] = 0
            out[1] = 2
            return 2
        elif index == 21:
            out[0] = 0
            out[1] = 2
            return 2
        elif index == 22:
            out[0] = 0
            out[1] = 2
            return 2
        elif index == 23:
            out[0] = 0
            out[1] = 2
            return 2
        elif index == 24:
            out[0] = 0
            out[1] = 2
            out[2] = 4
            out[3] = 6
            return 4
        elif index == 25:
            out[0] = 0
            out[1] = 2
            out[2] = 4
            out[3] = 6
            return 4
        elif index == 26:
            out[0] = 0
            out[1] = 2
            out[2] = 4
            out[3] = 6
            return 4
        elif index == 27:
            out[0] = 0
            out[1] = 2
            out[2] = 4
            out[3] = 6
            return 4
    elif model == 1:
        if index == 0:
            out[0] = 0
            out[1] = 2
            out[2] = 4
            return 3
        elif index == 1:
            out[0] = 0
            out[1] = 2
            out[2] = 4
            return 3
        elif index == 2:
            out[0] = 0
            out[1] = 2
            out[2] = 4
            return 3
        elif index == 3:
            out[0] = 0
            out[1] = 2
            out[2] = 4
            return 3
        elif index == 4:
            out[0] = 0
            out[1] = 2
            out[2] = 4
            return 3
        elif index == 5:
            out[0] = 0
            out[1] = 2
            out[2] = 4
            return 3
        elif index == 6:
            out[0] = 0
            out[1] = 2
            out[2] = 4
            return 3
        elif index == 7:
            out[0] = 0
            out[1] = 2
            out[2] = 4
            return 3
        elif index == 8:
            out[0] = 0
            out[1] = 2
            out[2] = 4
            out[3] = 6
            out[4] = 8
            out[5] = 10
            return 6
        elif index == 9:
            out[0] = 0
            out[1] = 2
            out[2] = 4
            out[3] = 6
            out[4] = 8
            out[5] = 10
            return 6
        elif index == 10:
            out[0] = 0
            out[1] = 2
            out[2] = 4
            return 3
        elif index == 11:
            out[0] = 0
            out[1] = 2
            out[2] = 4
            return 3
        elif index == 12:
            out[0] = 0
            out[1] = 2
            out[2] = 4
            out[3] = 6
            out[4] = 8
            out[5] = 10
            return 6
        elif index == 13:
            out[0] = 0
            out[1] = 2
            out[2] = 4
            out[3] = 6
            out[4] = 8
            out[5] = 10
            return 6
    return -1

cdef size_t ctrl_size(int model, int index) noexcept nogil:
    """index 0, 1: the double build's params and state structs; 2, 3: the float build's."""
    if model == 0:
        if index == 0:
            return sizeof(exo2_controller_params)
        elif index == 1:
            return sizeof(exo2_controller)
        elif index == 2:
            return sizeof(exo2_f32_controller_params)
        elif index == 3:
            return sizeof(exo2_f32_controller)
    elif model == 1:
        if index == 0:
            return sizeof(exo3_controller_params)
        elif index == 1:
            return sizeof(exo3_controller)
        elif index == 2:
            return sizeof(exo3_f32_controller_params)
        elif index == 3:
            return sizeof(exo3_f32_controller)
    return 0

cdef ctrl_params_fn ctrl_params_pointer(int model, int index) noexcept nogil:
    if model == 0:
        if index == 0:
            return exo2_ctrl_params_d
        elif index == 1:
            return exo2_ctrl_params_f
    elif model == 1:
        if index == 0:
            return exo3_ctrl_params_d
        elif index == 1:
            return exo3_ctrl_params_f
    return NULL

cdef ctrl_init_fn ctrl_init_pointer(int model, int index) noexcept nogil:
    if model == 0:
        if index == 0:
            return exo2_ctrl_init_d
        elif index == 1:
            return exo2_ctrl_init_f
    elif model == 1:
        if index == 0:
            return exo3_ctrl_init_d
        elif index == 1:
            return exo3_ctrl_init_f
    return NULL

cdef ctrl_init_fn ctrl_reset_pointer(int model, int index) noexcept nogil:
    if model == 0:
        if index == 0:
            return exo2_ctrl_reset_d
        elif index == 1:
            return exo2_ctrl_reset_f
    elif model == 1:
        if index == 0:
            return exo3_ctrl_reset_d
        elif index == 1:
            return exo3_ctrl_reset_f
    return NULL

cdef ctrl_step_fn ctrl_step_pointer(int model, int index) noexcept nogil:
    if model == 0:
        if index == 0:
            return exo2_ctrl_step_d
        elif index == 1:
            return exo2_ctrl_step_f
    elif model == 1:
        if index == 0:
            return exo3_ctrl_step_d
        elif index == 1:
            return exo3_ctrl_step_f
    return NULL

cdef ctrl_log_fn ctrl_log_pointer(int model, int index) noexcept nogil:
    if model == 0:
        if index == 0:
            return exo2_ctrl_log_d
        elif index == 1:
            return exo2_ctrl_log_f
    elif model == 1:
        if index == 0:
            return exo3_ctrl_log_d
        elif index == 1:
            return exo3_ctrl_log_f
    return NULL

cdef ctrl_set_fn ctrl_set_observer_pointer(int model, int index) noexcept nogil:
    if model == 0:
        if index == 0:
            return exo2_ctrl_set_observer_d
        elif index == 1:
            return exo2_ctrl_set_observer_f
    elif model == 1:
        if index == 0:
            return exo3_ctrl_set_observer_d
        elif index == 1:
            return exo3_ctrl_set_observer_f
    return NULL
