/* Model exo3 (hip, knee and ankle: the paper's leg with a Winter-scaled foot) of exo3.toml: model kernels and closed loops.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#ifndef EXO3_KERNELS_H
#define EXO3_KERNELS_H

#include "exo3_params.h"

/* EXO_HOT marks the closed loops. Empty by default (plain C99); exogen._native's build defines it
 * as GCC's target_clones, a copy for x86-64-v3 and one for the baseline, the CPU's picked at load. */
#ifndef EXO_HOT
#define EXO_HOT
#endif

/* Operations after CSE per kernel (M x = b by adjugate: critical path of hgo_do (cycles) and ops of qddot + hgo_do after CSE adjugate 60 and 535, LDL^T 94 and 495):
 *   exo3_lagrangian_M: 64 ops, 4 sin/cos
 *   exo3_lagrangian_c: 46 ops, 4 sin/cos
 *   exo3_lagrangian_G: 26 ops, 6 sin/cos
 *   exo3_lagrangian_J: 18 ops, 6 sin/cos
 *   exo3_lagrangian_foot: 17 ops, 6 sin/cos
 *   exo3_lagrangian_qddot: 178 ops, 6 sin/cos
 *   exo3_lagrangian_linearize: 683 ops, 6 sin/cos
 *   exo3_lagrangian_tau_d_jacobian: 127 ops, 6 sin/cos
 *   exo3_lagrangian_momentum_jacobian: 283 ops, 6 sin/cos
 *   exo3_passive_lagrangian: 177 ops (+3 with out), 0 sin/cos; 27 constants (50 ops per parameter set)
 *   exo3_passive_lagrangian_x: 204 ops (+25 with out), 0 sin/cos; 32 constants (55 ops per parameter set)
 *   exo3_driven_lagrangian: 180 ops (+3 with out), 0 sin/cos; 27 constants (50 ops per parameter set)
 *   exo3_driven_lagrangian_x: 213 ops (+25 with out), 0 sin/cos; 35 constants (58 ops per parameter set)
 *   exo3_nominal_lagrangian: 282 ops, 0 sin/cos; 58 constants (104 ops per parameter set)
 *   exo3_nominal_lagrangian_x: 314 ops (+25 with out), 0 sin/cos; 66 constants (112 ops per parameter set)
 *   exo3_do_full_state_lagrangian: 300 ops (+15 with out), 0 sin/cos; 61 constants (107 ops per parameter set)
 *   exo3_do_full_state_lagrangian_x: 402 ops (+40 with out), 0 sin/cos; 64 constants (110 ops per parameter set)
 *   exo3_hgo_do_lagrangian: 357 ops (+15 with out), 0 sin/cos; 61 constants (113 ops per parameter set)
 *   exo3_hgo_do_lagrangian_x: 463 ops (+40 with out), 0 sin/cos; 70 constants (122 ops per parameter set)
 *   exo3_do_full_state_momentum_lagrangian: 328 ops (+49 with out), 0 sin/cos; 59 constants (105 ops per parameter set)
 *   exo3_do_full_state_momentum_lagrangian_x: 369 ops (+74 with out), 0 sin/cos; 67 constants (113 ops per parameter set)
 *   exo3_hgo_do_momentum_lagrangian: 446 ops, 0 sin/cos; 59 constants (111 ops per parameter set)
 *   exo3_hgo_do_momentum_lagrangian_x: 515 ops (+25 with out), 0 sin/cos; 67 constants (119 ops per parameter set)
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

/* The closed loops' parameter-only values, one vector for all (NAME_constants, a loop's table
 * entry): doubles per parameter set. */
int exo3_constants(const void * params, double * c);
#define EXO3_CONSTANTS 113


#endif
