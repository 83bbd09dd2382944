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

/* Operations after CSE per kernel (M x = b by adjugate: critical path of hgo_do (cycles) and ops of qddot + hgo_do after CSE adjugate 56 and 450, LDL^T 90 and 410):
 *   exo3_lagrangian_M: 44 ops, 4 sin/cos
 *   exo3_lagrangian_c: 33 ops, 4 sin/cos
 *   exo3_lagrangian_G: 17 ops, 3 sin/cos
 *   exo3_lagrangian_J: 13 ops, 6 sin/cos
 *   exo3_lagrangian_foot: 13 ops, 6 sin/cos
 *   exo3_lagrangian_qddot: 144 ops, 6 sin/cos
 *   exo3_lagrangian_linearize: 516 ops, 6 sin/cos
 *   exo3_lagrangian_tau_d_jacobian: 127 ops, 6 sin/cos
 *   exo3_lagrangian_momentum_jacobian: 184 ops, 6 sin/cos
 *   exo3_passive_lagrangian: 150 ops (+3 with out), 0 sin/cos; 30 constants (35 ops per parameter set)
 *   exo3_passive_lagrangian_x: 171 ops (+3 with out), 0 sin/cos; 37 constants (39 ops per parameter set)
 *   exo3_driven_lagrangian: 153 ops (+3 with out), 0 sin/cos; 30 constants (35 ops per parameter set)
 *   exo3_driven_lagrangian_x: 180 ops (+3 with out), 0 sin/cos; 43 constants (42 ops per parameter set)
 *   exo3_nominal_lagrangian: 234 ops, 0 sin/cos; 47 constants (75 ops per parameter set)
 *   exo3_nominal_lagrangian_x: 261 ops (+3 with out), 0 sin/cos; 60 constants (82 ops per parameter set)
 *   exo3_do_full_state_lagrangian: 252 ops (+15 with out), 0 sin/cos; 53 constants (78 ops per parameter set)
 *   exo3_do_full_state_lagrangian_x: 343 ops (+18 with out), 0 sin/cos; 67 constants (80 ops per parameter set)
 *   exo3_hgo_do_lagrangian: 306 ops (+15 with out), 0 sin/cos; 60 constants (84 ops per parameter set)
 *   exo3_hgo_do_lagrangian_x: 397 ops (+18 with out), 0 sin/cos; 74 constants (92 ops per parameter set)
 *   exo3_do_full_state_momentum_lagrangian: 280 ops (+49 with out), 0 sin/cos; 51 constants (76 ops per parameter set)
 *   exo3_do_full_state_momentum_lagrangian_x: 316 ops (+52 with out), 0 sin/cos; 64 constants (83 ops per parameter set)
 *   exo3_hgo_do_momentum_lagrangian: 395 ops, 0 sin/cos; 58 constants (82 ops per parameter set)
 *   exo3_hgo_do_momentum_lagrangian_x: 449 ops (+3 with out), 0 sin/cos; 71 constants (89 ops per parameter set)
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
int exo3_passive_lagrangian_constants(const void * params, double * c);
EXO_HOT void exo3_passive_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo3_passive_lagrangian_x_constants(const void * params, double * c);
EXO_HOT void exo3_driven_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo3_driven_lagrangian_constants(const void * params, double * c);
EXO_HOT void exo3_driven_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo3_driven_lagrangian_x_constants(const void * params, double * c);
EXO_HOT void exo3_nominal_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo3_nominal_lagrangian_constants(const void * params, double * c);
EXO_HOT void exo3_nominal_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo3_nominal_lagrangian_x_constants(const void * params, double * c);
EXO_HOT void exo3_do_full_state_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo3_do_full_state_lagrangian_constants(const void * params, double * c);
EXO_HOT void exo3_do_full_state_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo3_do_full_state_lagrangian_x_constants(const void * params, double * c);
EXO_HOT void exo3_hgo_do_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo3_hgo_do_lagrangian_constants(const void * params, double * c);
EXO_HOT void exo3_hgo_do_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo3_hgo_do_lagrangian_x_constants(const void * params, double * c);
EXO_HOT void exo3_do_full_state_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo3_do_full_state_momentum_lagrangian_constants(const void * params, double * c);
EXO_HOT void exo3_do_full_state_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo3_do_full_state_momentum_lagrangian_x_constants(const void * params, double * c);
EXO_HOT void exo3_hgo_do_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo3_hgo_do_momentum_lagrangian_constants(const void * params, double * c);
EXO_HOT void exo3_hgo_do_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo3_hgo_do_momentum_lagrangian_x_constants(const void * params, double * c);

/* The closed loops' constants (NAME_LOOP_constants): doubles per parameter set. */
#define EXO3_PASSIVE_LAGRANGIAN_CONSTANTS 30
#define EXO3_PASSIVE_LAGRANGIAN_X_CONSTANTS 37
#define EXO3_DRIVEN_LAGRANGIAN_CONSTANTS 30
#define EXO3_DRIVEN_LAGRANGIAN_X_CONSTANTS 43
#define EXO3_NOMINAL_LAGRANGIAN_CONSTANTS 47
#define EXO3_NOMINAL_LAGRANGIAN_X_CONSTANTS 60
#define EXO3_DO_FULL_STATE_LAGRANGIAN_CONSTANTS 53
#define EXO3_DO_FULL_STATE_LAGRANGIAN_X_CONSTANTS 67
#define EXO3_HGO_DO_LAGRANGIAN_CONSTANTS 60
#define EXO3_HGO_DO_LAGRANGIAN_X_CONSTANTS 74
#define EXO3_DO_FULL_STATE_MOMENTUM_LAGRANGIAN_CONSTANTS 51
#define EXO3_DO_FULL_STATE_MOMENTUM_LAGRANGIAN_X_CONSTANTS 64
#define EXO3_HGO_DO_MOMENTUM_LAGRANGIAN_CONSTANTS 58
#define EXO3_HGO_DO_MOMENTUM_LAGRANGIAN_X_CONSTANTS 71

#endif
