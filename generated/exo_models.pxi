# GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`). Do not edit by hand.
# Every model's kernels: by (model, index), the rows of generated/NAME_meta.py's tables.

ctypedef void (*block_fn)(const double *, const void *, double *) noexcept nogil
ctypedef void (*trig_fn)(double, const void *, double *) noexcept nogil
ctypedef void (*loop_fn)(double, const double *, const void *, int, const double *, const double *, double *, double *) noexcept nogil

cdef extern from "exo2_params.h" nogil:
    ctypedef struct exo2_params:
        pass

cdef extern from "exo2_kernels.h" nogil:
    void exo2_reference_trig(double t, const void *params, double *out)
    void exo2_lagrangian_M(const double *inp, const void *params, double *out)
    void exo2_lagrangian_c(const double *inp, const void *params, double *out)
    void exo2_lagrangian_G(const double *inp, const void *params, double *out)
    void exo2_lagrangian_J(const double *inp, const void *params, double *out)
    void exo2_lagrangian_foot(const double *inp, const void *params, double *out)
    void exo2_lagrangian_qddot(const double *inp, const void *params, double *out)
    void exo2_paper_M(const double *inp, const void *params, double *out)
    void exo2_paper_c(const double *inp, const void *params, double *out)
    void exo2_paper_G(const double *inp, const void *params, double *out)
    void exo2_paper_J(const double *inp, const void *params, double *out)
    void exo2_paper_foot(const double *inp, const void *params, double *out)
    void exo2_paper_qddot(const double *inp, const void *params, double *out)
    void exo2_passive_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_passive_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_passive_paper(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_passive_paper_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_driven_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_driven_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_driven_paper(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_driven_paper_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_nominal_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_nominal_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_nominal_paper(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_nominal_paper_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_do_full_state_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_do_full_state_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_do_full_state_paper(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_do_full_state_paper_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_hgo_do_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_hgo_do_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_hgo_do_paper(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_hgo_do_paper_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_do_full_state_momentum_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_do_full_state_momentum_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_do_full_state_momentum_paper(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_do_full_state_momentum_paper_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_hgo_do_momentum_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_hgo_do_momentum_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_hgo_do_momentum_paper(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo2_hgo_do_momentum_paper_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)


cdef extern from "exo3_params.h" nogil:
    ctypedef struct exo3_params:
        pass

cdef extern from "exo3_kernels.h" nogil:
    void exo3_reference_trig(double t, const void *params, double *out)
    void exo3_lagrangian_M(const double *inp, const void *params, double *out)
    void exo3_lagrangian_c(const double *inp, const void *params, double *out)
    void exo3_lagrangian_G(const double *inp, const void *params, double *out)
    void exo3_lagrangian_J(const double *inp, const void *params, double *out)
    void exo3_lagrangian_foot(const double *inp, const void *params, double *out)
    void exo3_lagrangian_qddot(const double *inp, const void *params, double *out)
    void exo3_passive_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo3_passive_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo3_driven_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo3_driven_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo3_nominal_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo3_nominal_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo3_do_full_state_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo3_do_full_state_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo3_hgo_do_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo3_hgo_do_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo3_do_full_state_momentum_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo3_do_full_state_momentum_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo3_hgo_do_momentum_lagrangian(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)
    void exo3_hgo_do_momentum_lagrangian_x(double t, const double *state, const void *params, int dist_on, const double *trig, const double *qdel, double *dx, double *out)


N_MODELS = 2

cdef size_t params_size(int model) noexcept nogil:
    if model == 0:
        return sizeof(exo2_params)
    if model == 1:
        return sizeof(exo3_params)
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
            return exo2_paper_M
        elif index == 7:
            return exo2_paper_c
        elif index == 8:
            return exo2_paper_G
        elif index == 9:
            return exo2_paper_J
        elif index == 10:
            return exo2_paper_foot
        elif index == 11:
            return exo2_paper_qddot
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

cdef trig_fn trig_pointer(int model, int index) noexcept nogil:
    if model == 0:
        if index == 0:
            return exo2_reference_trig
    elif model == 1:
        if index == 0:
            return exo3_reference_trig
    return NULL
