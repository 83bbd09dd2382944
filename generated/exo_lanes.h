/* Closed loops, structure of arrays: EXO_LANES runs side by side (batches).
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of ../shared/DESIGN.md. Do not edit by hand:
 * change derive/ and run `make derive`.
 */
#ifndef EXO_LANES_H
#define EXO_LANES_H

#include "exo_params.h"

/* Runs side by side per call; arrays are [entry][lane]. */
#define EXO_LANES 8

void exo_lanes_reference_trig(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhs_passive_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_record_passive_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhs_passive_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_record_passive_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhs_driven_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_record_driven_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhs_driven_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_record_driven_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhs_nominal_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_record_nominal_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhs_nominal_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_record_nominal_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhs_do_full_state_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_record_do_full_state_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhs_do_full_state_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_record_do_full_state_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhs_hgo_do_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_record_hgo_do_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhs_hgo_do_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_record_hgo_do_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhs_do_full_state_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_record_do_full_state_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhs_do_full_state_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_record_do_full_state_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhs_hgo_do_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_record_hgo_do_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhs_hgo_do_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_record_hgo_do_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhsx_passive_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_recordx_passive_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhsx_passive_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_recordx_passive_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhsx_driven_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_recordx_driven_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhsx_driven_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_recordx_driven_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhsx_nominal_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_recordx_nominal_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhsx_nominal_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_recordx_nominal_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhsx_do_full_state_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_recordx_do_full_state_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhsx_do_full_state_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_recordx_do_full_state_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhsx_hgo_do_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_recordx_hgo_do_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhsx_hgo_do_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_recordx_hgo_do_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhsx_do_full_state_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_recordx_do_full_state_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhsx_do_full_state_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_recordx_do_full_state_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhsx_hgo_do_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_recordx_hgo_do_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_rhsx_hgo_do_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);
void exo_lanes_recordx_hgo_do_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out);

#endif
