/* Model exo3 (hip, knee and ankle: the paper's leg with a Winter-scaled foot) of models/exo3.toml: model kernels and closed loops.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#ifndef EXO3_KERNELS_H
#define EXO3_KERNELS_H

#include "exo3_params.h"

/* Operations after CSE per kernel (M x = b by LDL^T: ops of qddot + hgo_do after CSE adjugate 686, LDL^T 646):
 *   exo3_lagrangian_M: 47 ops, 4 sin/cos
 *   exo3_lagrangian_c: 73 ops, 4 sin/cos
 *   exo3_lagrangian_G: 21 ops, 3 sin/cos
 *   exo3_lagrangian_J: 13 ops, 6 sin/cos
 *   exo3_lagrangian_foot: 13 ops, 6 sin/cos
 *   exo3_lagrangian_qddot: 182 ops, 6 sin/cos
 *   exo3_lagrangian_linearize: 513 ops, 6 sin/cos
 *   exo3_lagrangian_tau_d_jacobian: 127 ops, 6 sin/cos
 *   exo3_lagrangian_momentum_jacobian: 184 ops, 6 sin/cos
 *   exo3_passive_lagrangian: 213 ops (+3 with out), 0 sin/cos
 *   exo3_passive_lagrangian_x: 235 ops (+3 with out), 0 sin/cos
 *   exo3_driven_lagrangian: 216 ops (+3 with out), 0 sin/cos
 *   exo3_driven_lagrangian_x: 247 ops (+3 with out), 0 sin/cos
 *   exo3_nominal_lagrangian: 372 ops, 0 sin/cos
 *   exo3_nominal_lagrangian_x: 403 ops (+3 with out), 0 sin/cos
 *   exo3_do_full_state_lagrangian: 393 ops (+15 with out), 0 sin/cos
 *   exo3_do_full_state_lagrangian_x: 468 ops (+18 with out), 0 sin/cos
 *   exo3_hgo_do_lagrangian: 464 ops (+15 with out), 0 sin/cos
 *   exo3_hgo_do_lagrangian_x: 556 ops (+18 with out), 0 sin/cos
 *   exo3_do_full_state_momentum_lagrangian: 444 ops (+31 with out), 0 sin/cos
 *   exo3_do_full_state_momentum_lagrangian_x: 484 ops (+34 with out), 0 sin/cos
 *   exo3_hgo_do_momentum_lagrangian: 566 ops, 0 sin/cos
 *   exo3_hgo_do_momentum_lagrangian_x: 609 ops (+3 with out), 0 sin/cos
 */
void exo3_lagrangian_M(const double * in, const void * params, double * out);
void exo3_lagrangian_c(const double * in, const void * params, double * out);
void exo3_lagrangian_G(const double * in, const void * params, double * out);
void exo3_lagrangian_J(const double * in, const void * params, double * out);
void exo3_lagrangian_foot(const double * in, const void * params, double * out);
void exo3_lagrangian_qddot(const double * in, const void * params, double * out);
void exo3_lagrangian_linearize(const double * in, const void * params, double * out);
void exo3_lagrangian_tau_d_jacobian(const double * in, const void * params, double * out);
void exo3_lagrangian_momentum_jacobian(const double * in, const void * params, double * out);
void exo3_passive_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo3_passive_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo3_driven_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo3_driven_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo3_nominal_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo3_nominal_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo3_do_full_state_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo3_do_full_state_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo3_hgo_do_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo3_hgo_do_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo3_do_full_state_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo3_do_full_state_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo3_hgo_do_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo3_hgo_do_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);

#endif
