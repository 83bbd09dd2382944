# GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`). Do not edit by hand.
# Every model's lane kernels: by (model, index), the rows of generated/NAME_meta.py's tables.

ctypedef void (*lanes_fn)(double, const double *, const double *, const double *, const double *, const double *, double *) noexcept nogil

cdef extern from "exo2_lanes.h" nogil:
    void exo2_lanes_nominal_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo2_lanes_nominal_lagrangian_x(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo2_lanes_nominal_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo2_lanes_nominal_paper_x(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo2_lanes_do_full_state_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo2_lanes_do_full_state_lagrangian_x(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo2_lanes_do_full_state_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo2_lanes_do_full_state_paper_x(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo2_lanes_hgo_do_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo2_lanes_hgo_do_lagrangian_x(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo2_lanes_hgo_do_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo2_lanes_hgo_do_paper_x(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo2_lanes_do_full_state_momentum_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo2_lanes_do_full_state_momentum_lagrangian_x(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo2_lanes_do_full_state_momentum_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo2_lanes_do_full_state_momentum_paper_x(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo2_lanes_hgo_do_momentum_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo2_lanes_hgo_do_momentum_lagrangian_x(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo2_lanes_hgo_do_momentum_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo2_lanes_hgo_do_momentum_paper_x(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)

cdef extern from "exo3_lanes.h" nogil:
    void exo3_lanes_nominal_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo3_lanes_nominal_lagrangian_x(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo3_lanes_do_full_state_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo3_lanes_do_full_state_lagrangian_x(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo3_lanes_hgo_do_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo3_lanes_hgo_do_lagrangian_x(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo3_lanes_do_full_state_momentum_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo3_lanes_do_full_state_momentum_lagrangian_x(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo3_lanes_hgo_do_momentum_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)
    void exo3_lanes_hgo_do_momentum_lagrangian_x(double t, const double *state, const double *p, const double *dist_on, const double *trig, const double *ref, double *dx)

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
