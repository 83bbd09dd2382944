# GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`). Do not edit by hand.
# Every model's lane kernels and their constants: by (model, index), the rows of generated/NAME_meta.py's tables.

ctypedef void (*lanes_fn)(double, const double *, const double *, const double *, const double *, const double *, const double *, double *, double *, double *) noexcept nogil
ctypedef int (*consts_fn)(const void *, double *) noexcept nogil

cdef extern from "exo2_lanes.h" nogil:
    void exo2_lanes_nominal_lagrangian(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo2_lanes_nominal_lagrangian_x(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo2_lanes_nominal_paper(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo2_lanes_nominal_paper_x(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo2_lanes_do_full_state_lagrangian(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo2_lanes_do_full_state_lagrangian_x(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo2_lanes_do_full_state_paper(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo2_lanes_do_full_state_paper_x(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo2_lanes_hgo_do_lagrangian(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo2_lanes_hgo_do_lagrangian_x(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo2_lanes_hgo_do_paper(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo2_lanes_hgo_do_paper_x(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo2_lanes_do_full_state_momentum_lagrangian(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo2_lanes_do_full_state_momentum_lagrangian_x(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo2_lanes_do_full_state_momentum_paper(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo2_lanes_do_full_state_momentum_paper_x(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo2_lanes_hgo_do_momentum_lagrangian(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo2_lanes_hgo_do_momentum_lagrangian_x(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo2_lanes_hgo_do_momentum_paper(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo2_lanes_hgo_do_momentum_paper_x(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)

cdef extern from "exo2_kernels.h" nogil:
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

cdef extern from "exo3_lanes.h" nogil:
    void exo3_lanes_nominal_lagrangian(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo3_lanes_nominal_lagrangian_x(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo3_lanes_do_full_state_lagrangian(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo3_lanes_do_full_state_lagrangian_x(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo3_lanes_hgo_do_lagrangian(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo3_lanes_hgo_do_lagrangian_x(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo3_lanes_do_full_state_momentum_lagrangian(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo3_lanes_do_full_state_momentum_lagrangian_x(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo3_lanes_hgo_do_momentum_lagrangian(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)
    void exo3_lanes_hgo_do_momentum_lagrangian_x(double t, const double * state, const double * x_from, const double * sc_from, const double * pc, const double * dist_on, const double * ref, double * dx, double * sc, double * big)

cdef extern from "exo3_kernels.h" nogil:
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

cdef lanes_fn lanes_pointer(int model, int index) noexcept nogil:
    if model == 0:
        if index == 0:
            return exo2_lanes_nominal_lagrangian
        elif index == 1:
            return exo2_lanes_nominal_lagrangian_x
        elif index == 2:
            return exo2_lanes_nominal_paper
        elif index == 3:
            return exo2_lanes_nominal_paper_x
        elif index == 4:
            return exo2_lanes_do_full_state_lagrangian
        elif index == 5:
            return exo2_lanes_do_full_state_lagrangian_x
        elif index == 6:
            return exo2_lanes_do_full_state_paper
        elif index == 7:
            return exo2_lanes_do_full_state_paper_x
        elif index == 8:
            return exo2_lanes_hgo_do_lagrangian
        elif index == 9:
            return exo2_lanes_hgo_do_lagrangian_x
        elif index == 10:
            return exo2_lanes_hgo_do_paper
        elif index == 11:
            return exo2_lanes_hgo_do_paper_x
        elif index == 12:
            return exo2_lanes_do_full_state_momentum_lagrangian
        elif index == 13:
            return exo2_lanes_do_full_state_momentum_lagrangian_x
        elif index == 14:
            return exo2_lanes_do_full_state_momentum_paper
        elif index == 15:
            return exo2_lanes_do_full_state_momentum_paper_x
        elif index == 16:
            return exo2_lanes_hgo_do_momentum_lagrangian
        elif index == 17:
            return exo2_lanes_hgo_do_momentum_lagrangian_x
        elif index == 18:
            return exo2_lanes_hgo_do_momentum_paper
        elif index == 19:
            return exo2_lanes_hgo_do_momentum_paper_x
    elif model == 1:
        if index == 0:
            return exo3_lanes_nominal_lagrangian
        elif index == 1:
            return exo3_lanes_nominal_lagrangian_x
        elif index == 2:
            return exo3_lanes_do_full_state_lagrangian
        elif index == 3:
            return exo3_lanes_do_full_state_lagrangian_x
        elif index == 4:
            return exo3_lanes_hgo_do_lagrangian
        elif index == 5:
            return exo3_lanes_hgo_do_lagrangian_x
        elif index == 6:
            return exo3_lanes_do_full_state_momentum_lagrangian
        elif index == 7:
            return exo3_lanes_do_full_state_momentum_lagrangian_x
        elif index == 8:
            return exo3_lanes_hgo_do_momentum_lagrangian
        elif index == 9:
            return exo3_lanes_hgo_do_momentum_lagrangian_x
    return NULL

cdef consts_fn lanes_consts_pointer(int model, int index) noexcept nogil:
    if model == 0:
        if index == 0:
            return exo2_nominal_lagrangian_constants
        elif index == 1:
            return exo2_nominal_lagrangian_x_constants
        elif index == 2:
            return exo2_nominal_paper_constants
        elif index == 3:
            return exo2_nominal_paper_x_constants
        elif index == 4:
            return exo2_do_full_state_lagrangian_constants
        elif index == 5:
            return exo2_do_full_state_lagrangian_x_constants
        elif index == 6:
            return exo2_do_full_state_paper_constants
        elif index == 7:
            return exo2_do_full_state_paper_x_constants
        elif index == 8:
            return exo2_hgo_do_lagrangian_constants
        elif index == 9:
            return exo2_hgo_do_lagrangian_x_constants
        elif index == 10:
            return exo2_hgo_do_paper_constants
        elif index == 11:
            return exo2_hgo_do_paper_x_constants
        elif index == 12:
            return exo2_do_full_state_momentum_lagrangian_constants
        elif index == 13:
            return exo2_do_full_state_momentum_lagrangian_x_constants
        elif index == 14:
            return exo2_do_full_state_momentum_paper_constants
        elif index == 15:
            return exo2_do_full_state_momentum_paper_x_constants
        elif index == 16:
            return exo2_hgo_do_momentum_lagrangian_constants
        elif index == 17:
            return exo2_hgo_do_momentum_lagrangian_x_constants
        elif index == 18:
            return exo2_hgo_do_momentum_paper_constants
        elif index == 19:
            return exo2_hgo_do_momentum_paper_x_constants
    elif model == 1:
        if index == 0:
            return exo3_nominal_lagrangian_constants
        elif index == 1:
            return exo3_nominal_lagrangian_x_constants
        elif index == 2:
            return exo3_do_full_state_lagrangian_constants
        elif index == 3:
            return exo3_do_full_state_lagrangian_x_constants
        elif index == 4:
            return exo3_hgo_do_lagrangian_constants
        elif index == 5:
            return exo3_hgo_do_lagrangian_x_constants
        elif index == 6:
            return exo3_do_full_state_momentum_lagrangian_constants
        elif index == 7:
            return exo3_do_full_state_momentum_lagrangian_x_constants
        elif index == 8:
            return exo3_hgo_do_momentum_lagrangian_constants
        elif index == 9:
            return exo3_hgo_do_momentum_lagrangian_x_constants
    return NULL
