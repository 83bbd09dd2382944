/* Model exo2 (hip and knee, the paper's leg (Table 1)): closed loops of models/exo2.toml.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of ../shared/DESIGN.md. Do not edit by hand:
 * change derive/ and run `make derive`.
 */
#ifndef EXO2_CLOSED_LOOP_H
#define EXO2_CLOSED_LOOP_H

#include "exo2_params.h"

void exo2_reference_trig(double t, const exo2_params * p, double * out);
void exo2_rhs_passive_lagrangian_ref(double t, const double * state, const exo2_params * p, int dist_on, const double * trig, double * out);
void exo2_rhs_passive_lagrangian(double t, const double * state, const exo2_params * p, int dist_on, double * out);
void exo2_record_passive_lagrangian_ref(double t, const double * state, const exo2_params * p, int dist_on, const double * trig, double * out);
void exo2_record_passive_lagrangian(double t, const double * state, const exo2_params * p, int dist_on, double * out);
void exo2_rhs_nominal_lagrangian_ref(double t, const double * state, const exo2_params * p, int dist_on, const double * trig, double * out);
void exo2_rhs_nominal_lagrangian(double t, const double * state, const exo2_params * p, int dist_on, double * out);
void exo2_record_nominal_lagrangian_ref(double t, const double * state, const exo2_params * p, int dist_on, const double * trig, double * out);
void exo2_record_nominal_lagrangian(double t, const double * state, const exo2_params * p, int dist_on, double * out);
void exo2_rhs_do_full_state_lagrangian_ref(double t, const double * state, const exo2_params * p, int dist_on, const double * trig, double * out);
void exo2_rhs_do_full_state_lagrangian(double t, const double * state, const exo2_params * p, int dist_on, double * out);
void exo2_record_do_full_state_lagrangian_ref(double t, const double * state, const exo2_params * p, int dist_on, const double * trig, double * out);
void exo2_record_do_full_state_lagrangian(double t, const double * state, const exo2_params * p, int dist_on, double * out);
void exo2_rhs_hgo_do_lagrangian_ref(double t, const double * state, const exo2_params * p, int dist_on, const double * trig, double * out);
void exo2_rhs_hgo_do_lagrangian(double t, const double * state, const exo2_params * p, int dist_on, double * out);
void exo2_record_hgo_do_lagrangian_ref(double t, const double * state, const exo2_params * p, int dist_on, const double * trig, double * out);
void exo2_record_hgo_do_lagrangian(double t, const double * state, const exo2_params * p, int dist_on, double * out);

#endif
