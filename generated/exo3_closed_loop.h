/* Model exo3 (hip, knee and ankle: the paper's leg with a Winter-scaled foot): closed loops of models/exo3.toml.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of ../shared/DESIGN.md. Do not edit by hand:
 * change derive/ and run `make derive`.
 */
#ifndef EXO3_CLOSED_LOOP_H
#define EXO3_CLOSED_LOOP_H

#include "exo3_params.h"

void exo3_reference_trig(double t, const exo3_params * p, double * out);
void exo3_rhs_passive_lagrangian_ref(double t, const double * state, const exo3_params * p, int dist_on, const double * trig, double * out);
void exo3_rhs_passive_lagrangian(double t, const double * state, const exo3_params * p, int dist_on, double * out);
void exo3_record_passive_lagrangian_ref(double t, const double * state, const exo3_params * p, int dist_on, const double * trig, double * out);
void exo3_record_passive_lagrangian(double t, const double * state, const exo3_params * p, int dist_on, double * out);
void exo3_rhs_nominal_lagrangian_ref(double t, const double * state, const exo3_params * p, int dist_on, const double * trig, double * out);
void exo3_rhs_nominal_lagrangian(double t, const double * state, const exo3_params * p, int dist_on, double * out);
void exo3_record_nominal_lagrangian_ref(double t, const double * state, const exo3_params * p, int dist_on, const double * trig, double * out);
void exo3_record_nominal_lagrangian(double t, const double * state, const exo3_params * p, int dist_on, double * out);
void exo3_rhs_do_full_state_lagrangian_ref(double t, const double * state, const exo3_params * p, int dist_on, const double * trig, double * out);
void exo3_rhs_do_full_state_lagrangian(double t, const double * state, const exo3_params * p, int dist_on, double * out);
void exo3_record_do_full_state_lagrangian_ref(double t, const double * state, const exo3_params * p, int dist_on, const double * trig, double * out);
void exo3_record_do_full_state_lagrangian(double t, const double * state, const exo3_params * p, int dist_on, double * out);
void exo3_rhs_hgo_do_lagrangian_ref(double t, const double * state, const exo3_params * p, int dist_on, const double * trig, double * out);
void exo3_rhs_hgo_do_lagrangian(double t, const double * state, const exo3_params * p, int dist_on, double * out);
void exo3_record_hgo_do_lagrangian_ref(double t, const double * state, const exo3_params * p, int dist_on, const double * trig, double * out);
void exo3_record_hgo_do_lagrangian(double t, const double * state, const exo3_params * p, int dist_on, double * out);

#endif
