/* Model exo3 (hip, knee and ankle: the paper's leg with a Winter-scaled foot) of models/exo3.toml: model kernels and closed loops.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#ifndef EXO3_KERNELS_H
#define EXO3_KERNELS_H

#include "exo3_params.h"

/* EXO_HOT marks the closed loops. Empty by default (plain C99); exogen._native's build defines it
 * as GCC's target_clones, one copy per x86-64 level, the CPU's picked at load. */
#ifndef EXO_HOT
#define EXO_HOT
#endif

/* Operations after CSE per kernel:
 *   exo3_lagrangian_M: 47 ops, 4 sin/cos
 *   exo3_lagrangian_c: 73 ops, 4 sin/cos
 *   exo3_lagrangian_G: 21 ops, 3 sin/cos
 *   exo3_lagrangian_J: 13 ops, 6 sin/cos
 *   exo3_lagrangian_foot: 13 ops, 6 sin/cos
 *   exo3_lagrangian_qddot: 190 ops, 6 sin/cos
 *   exo3_lagrangian_linearize: 525 ops, 6 sin/cos
 *   exo3_lagrangian_tau_d_jacobian: 127 ops, 6 sin/cos
 *   exo3_lagrangian_momentum_jacobian: 184 ops, 6 sin/cos
 *   exo3_passive_lagrangian: 228 ops (+2 with out), 0 sin/cos
 *   exo3_passive_lagrangian_x: 255 ops (+3 with out), 0 sin/cos
 *   exo3_driven_lagrangian: 231 ops (+2 with out), 0 sin/cos
 *   exo3_driven_lagrangian_x: 267 ops (+3 with out), 0 sin/cos
 *   exo3_nominal_lagrangian: 359 ops, 0 sin/cos
 *   exo3_nominal_lagrangian_x: 414 ops (+3 with out), 0 sin/cos
 *   exo3_do_full_state_lagrangian: 406 ops (+15 with out), 0 sin/cos
 *   exo3_do_full_state_lagrangian_x: 493 ops (+18 with out), 0 sin/cos
 *   exo3_hgo_do_lagrangian: 467 ops (+15 with out), 0 sin/cos
 *   exo3_hgo_do_lagrangian_x: 557 ops (+18 with out), 0 sin/cos
 *   exo3_do_full_state_momentum_lagrangian: 429 ops (+245 with out), 0 sin/cos
 *   exo3_do_full_state_momentum_lagrangian_x: 489 ops (+249 with out), 0 sin/cos
 *   exo3_hgo_do_momentum_lagrangian: 787 ops, 0 sin/cos
 *   exo3_hgo_do_momentum_lagrangian_x: 863 ops (+3 with out), 0 sin/cos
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
EXO_HOT void exo3_passive_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo3_passive_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo3_driven_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo3_driven_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo3_nominal_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo3_nominal_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo3_do_full_state_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo3_do_full_state_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo3_hgo_do_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo3_hgo_do_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo3_do_full_state_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo3_do_full_state_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo3_hgo_do_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo3_hgo_do_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);

#endif
