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
 *   exo3_passive_lagrangian: 184 ops (+2 with out), 0 sin/cos; 39 constants (47 ops per parameter set)
 *   exo3_passive_lagrangian_x: 210 ops (+3 with out), 0 sin/cos; 46 constants (51 ops per parameter set)
 *   exo3_driven_lagrangian: 187 ops (+2 with out), 0 sin/cos; 39 constants (47 ops per parameter set)
 *   exo3_driven_lagrangian_x: 219 ops (+3 with out), 0 sin/cos; 52 constants (54 ops per parameter set)
 *   exo3_nominal_lagrangian: 305 ops, 0 sin/cos; 54 constants (67 ops per parameter set)
 *   exo3_nominal_lagrangian_x: 340 ops (+3 with out), 0 sin/cos; 72 constants (88 ops per parameter set)
 *   exo3_do_full_state_lagrangian: 348 ops (+15 with out), 0 sin/cos; 66 constants (68 ops per parameter set)
 *   exo3_do_full_state_lagrangian_x: 418 ops (+18 with out), 0 sin/cos; 79 constants (90 ops per parameter set)
 *   exo3_hgo_do_lagrangian: 401 ops (+15 with out), 0 sin/cos; 75 constants (82 ops per parameter set)
 *   exo3_hgo_do_lagrangian_x: 471 ops (+18 with out), 0 sin/cos; 88 constants (104 ops per parameter set)
 *   exo3_do_full_state_momentum_lagrangian: 373 ops (+127 with out), 0 sin/cos; 91 constants (204 ops per parameter set)
 *   exo3_do_full_state_momentum_lagrangian_x: 415 ops (+130 with out), 0 sin/cos; 107 constants (224 ops per parameter set)
 *   exo3_hgo_do_momentum_lagrangian: 604 ops, 0 sin/cos; 98 constants (217 ops per parameter set)
 *   exo3_hgo_do_momentum_lagrangian_x: 660 ops (+3 with out), 0 sin/cos; 116 constants (238 ops per parameter set)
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
#define EXO3_PASSIVE_LAGRANGIAN_CONSTANTS 39
#define EXO3_PASSIVE_LAGRANGIAN_X_CONSTANTS 46
#define EXO3_DRIVEN_LAGRANGIAN_CONSTANTS 39
#define EXO3_DRIVEN_LAGRANGIAN_X_CONSTANTS 52
#define EXO3_NOMINAL_LAGRANGIAN_CONSTANTS 54
#define EXO3_NOMINAL_LAGRANGIAN_X_CONSTANTS 72
#define EXO3_DO_FULL_STATE_LAGRANGIAN_CONSTANTS 66
#define EXO3_DO_FULL_STATE_LAGRANGIAN_X_CONSTANTS 79
#define EXO3_HGO_DO_LAGRANGIAN_CONSTANTS 75
#define EXO3_HGO_DO_LAGRANGIAN_X_CONSTANTS 88
#define EXO3_DO_FULL_STATE_MOMENTUM_LAGRANGIAN_CONSTANTS 91
#define EXO3_DO_FULL_STATE_MOMENTUM_LAGRANGIAN_X_CONSTANTS 107
#define EXO3_HGO_DO_MOMENTUM_LAGRANGIAN_CONSTANTS 98
#define EXO3_HGO_DO_MOMENTUM_LAGRANGIAN_X_CONSTANTS 116

#endif
