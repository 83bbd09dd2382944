# GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`). Do not edit by hand.
# Cython declarations of the structure-of-arrays kernels, included by src/exogen/_lanes.pyx.

cdef extern from "exo_lanes.h" nogil:
    int EXO_LANES
    void exo_lanes_reference_trig(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhs_passive_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_record_passive_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhs_passive_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_record_passive_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhs_driven_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_record_driven_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhs_driven_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_record_driven_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhs_nominal_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_record_nominal_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhs_nominal_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_record_nominal_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhs_do_full_state_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_record_do_full_state_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhs_do_full_state_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_record_do_full_state_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhs_hgo_do_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_record_hgo_do_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhs_hgo_do_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_record_hgo_do_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhs_do_full_state_momentum_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_record_do_full_state_momentum_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhs_do_full_state_momentum_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_record_do_full_state_momentum_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhs_hgo_do_momentum_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_record_hgo_do_momentum_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhs_hgo_do_momentum_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_record_hgo_do_momentum_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhsx_passive_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_recordx_passive_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhsx_passive_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_recordx_passive_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhsx_driven_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_recordx_driven_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhsx_driven_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_recordx_driven_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhsx_nominal_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_recordx_nominal_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhsx_nominal_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_recordx_nominal_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhsx_do_full_state_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_recordx_do_full_state_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhsx_do_full_state_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_recordx_do_full_state_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhsx_hgo_do_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_recordx_hgo_do_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhsx_hgo_do_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_recordx_hgo_do_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhsx_do_full_state_momentum_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_recordx_do_full_state_momentum_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhsx_do_full_state_momentum_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_recordx_do_full_state_momentum_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhsx_hgo_do_momentum_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_recordx_hgo_do_momentum_lagrangian(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_rhsx_hgo_do_momentum_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)
    void exo_lanes_recordx_hgo_do_momentum_paper(double t, const double *state, const double *p, const double *dist_on, const double *trig, double *out)

ctypedef void (*lanes_fn)(double, const double *, const double *, const double *, const double *, double *) noexcept nogil

cdef lanes_fn lanes_pointer(str name):
    if name == 'reference_trig':
        return exo_lanes_reference_trig
    if name == 'rhs_passive_lagrangian':
        return exo_lanes_rhs_passive_lagrangian
    if name == 'record_passive_lagrangian':
        return exo_lanes_record_passive_lagrangian
    if name == 'rhs_passive_paper':
        return exo_lanes_rhs_passive_paper
    if name == 'record_passive_paper':
        return exo_lanes_record_passive_paper
    if name == 'rhs_driven_lagrangian':
        return exo_lanes_rhs_driven_lagrangian
    if name == 'record_driven_lagrangian':
        return exo_lanes_record_driven_lagrangian
    if name == 'rhs_driven_paper':
        return exo_lanes_rhs_driven_paper
    if name == 'record_driven_paper':
        return exo_lanes_record_driven_paper
    if name == 'rhs_nominal_lagrangian':
        return exo_lanes_rhs_nominal_lagrangian
    if name == 'record_nominal_lagrangian':
        return exo_lanes_record_nominal_lagrangian
    if name == 'rhs_nominal_paper':
        return exo_lanes_rhs_nominal_paper
    if name == 'record_nominal_paper':
        return exo_lanes_record_nominal_paper
    if name == 'rhs_do_full_state_lagrangian':
        return exo_lanes_rhs_do_full_state_lagrangian
    if name == 'record_do_full_state_lagrangian':
        return exo_lanes_record_do_full_state_lagrangian
    if name == 'rhs_do_full_state_paper':
        return exo_lanes_rhs_do_full_state_paper
    if name == 'record_do_full_state_paper':
        return exo_lanes_record_do_full_state_paper
    if name == 'rhs_hgo_do_lagrangian':
        return exo_lanes_rhs_hgo_do_lagrangian
    if name == 'record_hgo_do_lagrangian':
        return exo_lanes_record_hgo_do_lagrangian
    if name == 'rhs_hgo_do_paper':
        return exo_lanes_rhs_hgo_do_paper
    if name == 'record_hgo_do_paper':
        return exo_lanes_record_hgo_do_paper
    if name == 'rhs_do_full_state_momentum_lagrangian':
        return exo_lanes_rhs_do_full_state_momentum_lagrangian
    if name == 'record_do_full_state_momentum_lagrangian':
        return exo_lanes_record_do_full_state_momentum_lagrangian
    if name == 'rhs_do_full_state_momentum_paper':
        return exo_lanes_rhs_do_full_state_momentum_paper
    if name == 'record_do_full_state_momentum_paper':
        return exo_lanes_record_do_full_state_momentum_paper
    if name == 'rhs_hgo_do_momentum_lagrangian':
        return exo_lanes_rhs_hgo_do_momentum_lagrangian
    if name == 'record_hgo_do_momentum_lagrangian':
        return exo_lanes_record_hgo_do_momentum_lagrangian
    if name == 'rhs_hgo_do_momentum_paper':
        return exo_lanes_rhs_hgo_do_momentum_paper
    if name == 'record_hgo_do_momentum_paper':
        return exo_lanes_record_hgo_do_momentum_paper
    if name == 'rhsx_passive_lagrangian':
        return exo_lanes_rhsx_passive_lagrangian
    if name == 'recordx_passive_lagrangian':
        return exo_lanes_recordx_passive_lagrangian
    if name == 'rhsx_passive_paper':
        return exo_lanes_rhsx_passive_paper
    if name == 'recordx_passive_paper':
        return exo_lanes_recordx_passive_paper
    if name == 'rhsx_driven_lagrangian':
        return exo_lanes_rhsx_driven_lagrangian
    if name == 'recordx_driven_lagrangian':
        return exo_lanes_recordx_driven_lagrangian
    if name == 'rhsx_driven_paper':
        return exo_lanes_rhsx_driven_paper
    if name == 'recordx_driven_paper':
        return exo_lanes_recordx_driven_paper
    if name == 'rhsx_nominal_lagrangian':
        return exo_lanes_rhsx_nominal_lagrangian
    if name == 'recordx_nominal_lagrangian':
        return exo_lanes_recordx_nominal_lagrangian
    if name == 'rhsx_nominal_paper':
        return exo_lanes_rhsx_nominal_paper
    if name == 'recordx_nominal_paper':
        return exo_lanes_recordx_nominal_paper
    if name == 'rhsx_do_full_state_lagrangian':
        return exo_lanes_rhsx_do_full_state_lagrangian
    if name == 'recordx_do_full_state_lagrangian':
        return exo_lanes_recordx_do_full_state_lagrangian
    if name == 'rhsx_do_full_state_paper':
        return exo_lanes_rhsx_do_full_state_paper
    if name == 'recordx_do_full_state_paper':
        return exo_lanes_recordx_do_full_state_paper
    if name == 'rhsx_hgo_do_lagrangian':
        return exo_lanes_rhsx_hgo_do_lagrangian
    if name == 'recordx_hgo_do_lagrangian':
        return exo_lanes_recordx_hgo_do_lagrangian
    if name == 'rhsx_hgo_do_paper':
        return exo_lanes_rhsx_hgo_do_paper
    if name == 'recordx_hgo_do_paper':
        return exo_lanes_recordx_hgo_do_paper
    if name == 'rhsx_do_full_state_momentum_lagrangian':
        return exo_lanes_rhsx_do_full_state_momentum_lagrangian
    if name == 'recordx_do_full_state_momentum_lagrangian':
        return exo_lanes_recordx_do_full_state_momentum_lagrangian
    if name == 'rhsx_do_full_state_momentum_paper':
        return exo_lanes_rhsx_do_full_state_momentum_paper
    if name == 'recordx_do_full_state_momentum_paper':
        return exo_lanes_recordx_do_full_state_momentum_paper
    if name == 'rhsx_hgo_do_momentum_lagrangian':
        return exo_lanes_rhsx_hgo_do_momentum_lagrangian
    if name == 'recordx_hgo_do_momentum_lagrangian':
        return exo_lanes_recordx_hgo_do_momentum_lagrangian
    if name == 'rhsx_hgo_do_momentum_paper':
        return exo_lanes_rhsx_hgo_do_momentum_paper
    if name == 'recordx_hgo_do_momentum_paper':
        return exo_lanes_recordx_hgo_do_momentum_paper
    return NULL

#: the reference's sin and cos at the head of a lane kernel's trig input
N_REF_TRIG = 4
#: mode -> the state entries that are angles: their sin and cos follow in trig
LANE_ANGLES = {
    'passive': (0, 2),
    'driven': (0, 2),
    'nominal': (0, 2),
    'do_full_state': (0, 2),
    'hgo_do': (0, 2, 4, 6),
    'do_full_state_momentum': (0, 2),
    'hgo_do_momentum': (0, 2, 4, 6),
}
