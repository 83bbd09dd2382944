/* Closed-loop right-hand sides and recorded outputs.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of ../shared/DESIGN.md. Do not edit by hand:
 * change derive/ and run `make derive`.
 */
#ifndef EXO_CLOSED_LOOP_H
#define EXO_CLOSED_LOOP_H

#include "exo_params.h"

void exo_reference_trig(double t, const exo_params * p, double * out);
void exo_rhs_passive_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhs_passive_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_record_passive_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_record_passive_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhs_passive_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhs_passive_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_record_passive_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_record_passive_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhs_driven_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhs_driven_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_record_driven_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_record_driven_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhs_driven_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhs_driven_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_record_driven_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_record_driven_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhs_nominal_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhs_nominal_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_record_nominal_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_record_nominal_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhs_nominal_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhs_nominal_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_record_nominal_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_record_nominal_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhs_do_full_state_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhs_do_full_state_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_record_do_full_state_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_record_do_full_state_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhs_do_full_state_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhs_do_full_state_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_record_do_full_state_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_record_do_full_state_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhs_hgo_do_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhs_hgo_do_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_record_hgo_do_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_record_hgo_do_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhs_hgo_do_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhs_hgo_do_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_record_hgo_do_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_record_hgo_do_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhs_do_full_state_momentum_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhs_do_full_state_momentum_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_record_do_full_state_momentum_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_record_do_full_state_momentum_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhs_do_full_state_momentum_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhs_do_full_state_momentum_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_record_do_full_state_momentum_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_record_do_full_state_momentum_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhs_hgo_do_momentum_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhs_hgo_do_momentum_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_record_hgo_do_momentum_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_record_hgo_do_momentum_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhs_hgo_do_momentum_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhs_hgo_do_momentum_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_record_hgo_do_momentum_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_record_hgo_do_momentum_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhsx_passive_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhsx_passive_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_recordx_passive_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_recordx_passive_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhsx_passive_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhsx_passive_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_recordx_passive_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_recordx_passive_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhsx_driven_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhsx_driven_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_recordx_driven_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_recordx_driven_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhsx_driven_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhsx_driven_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_recordx_driven_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_recordx_driven_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhsx_nominal_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhsx_nominal_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_recordx_nominal_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_recordx_nominal_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhsx_nominal_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhsx_nominal_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_recordx_nominal_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_recordx_nominal_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhsx_do_full_state_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhsx_do_full_state_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_recordx_do_full_state_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_recordx_do_full_state_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhsx_do_full_state_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhsx_do_full_state_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_recordx_do_full_state_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_recordx_do_full_state_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhsx_hgo_do_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhsx_hgo_do_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_recordx_hgo_do_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_recordx_hgo_do_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhsx_hgo_do_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhsx_hgo_do_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_recordx_hgo_do_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_recordx_hgo_do_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhsx_do_full_state_momentum_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhsx_do_full_state_momentum_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_recordx_do_full_state_momentum_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_recordx_do_full_state_momentum_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhsx_do_full_state_momentum_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhsx_do_full_state_momentum_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_recordx_do_full_state_momentum_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_recordx_do_full_state_momentum_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhsx_hgo_do_momentum_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhsx_hgo_do_momentum_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_recordx_hgo_do_momentum_lagrangian_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_recordx_hgo_do_momentum_lagrangian(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhsx_hgo_do_momentum_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_rhsx_hgo_do_momentum_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_recordx_hgo_do_momentum_paper_ref(double t, const double * state, const exo_params * p, int dist_on, const double * trig, double * out);
void exo_recordx_hgo_do_momentum_paper(double t, const double * state, const exo_params * p, int dist_on, double * out);
void exo_rhsd_nominal_lagrangian(double t, const double * state, const exo_params * p, int dist_on, const double * qdel, double * out);
void exo_recordd_nominal_lagrangian(double t, const double * state, const exo_params * p, int dist_on, const double * qdel, double * out);
void exo_rhsd_nominal_paper(double t, const double * state, const exo_params * p, int dist_on, const double * qdel, double * out);
void exo_recordd_nominal_paper(double t, const double * state, const exo_params * p, int dist_on, const double * qdel, double * out);
void exo_rhsd_do_full_state_lagrangian(double t, const double * state, const exo_params * p, int dist_on, const double * qdel, double * out);
void exo_recordd_do_full_state_lagrangian(double t, const double * state, const exo_params * p, int dist_on, const double * qdel, double * out);
void exo_rhsd_do_full_state_paper(double t, const double * state, const exo_params * p, int dist_on, const double * qdel, double * out);
void exo_recordd_do_full_state_paper(double t, const double * state, const exo_params * p, int dist_on, const double * qdel, double * out);
void exo_rhsd_hgo_do_lagrangian(double t, const double * state, const exo_params * p, int dist_on, const double * qdel, double * out);
void exo_recordd_hgo_do_lagrangian(double t, const double * state, const exo_params * p, int dist_on, const double * qdel, double * out);
void exo_rhsd_hgo_do_paper(double t, const double * state, const exo_params * p, int dist_on, const double * qdel, double * out);
void exo_recordd_hgo_do_paper(double t, const double * state, const exo_params * p, int dist_on, const double * qdel, double * out);

#endif
