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
 * as GCC's target_clones, a copy for x86-64-v3 and one for the baseline, the CPU's picked at load. */
#ifndef EXO_HOT
#define EXO_HOT
#endif

/* Operations after CSE per kernel (M x = b by LDL^T: ops of qddot + hgo_do after CSE adjugate 450, LDL^T 410):
 *   exo3_lagrangian_M: 44 ops, 4 sin/cos
 *   exo3_lagrangian_c: 33 ops, 4 sin/cos
 *   exo3_lagrangian_G: 17 ops, 3 sin/cos
 *   exo3_lagrangian_J: 13 ops, 6 sin/cos
 *   exo3_lagrangian_foot: 13 ops, 6 sin/cos
 *   exo3_lagrangian_qddot: 124 ops, 6 sin/cos
 *   exo3_lagrangian_linearize: 513 ops, 6 sin/cos
 *   exo3_lagrangian_tau_d_jacobian: 127 ops, 6 sin/cos
 *   exo3_lagrangian_momentum_jacobian: 184 ops, 6 sin/cos
 *   exo3_passive_lagrangian: 130 ops (+3 with out), 0 sin/cos; 29 constants (34 ops per parameter set)
 *   exo3_passive_lagrangian_x: 151 ops (+3 with out), 0 sin/cos; 36 constants (38 ops per parameter set)
 *   exo3_driven_lagrangian: 133 ops (+3 with out), 0 sin/cos; 29 constants (34 ops per parameter set)
 *   exo3_driven_lagrangian_x: 160 ops (+3 with out), 0 sin/cos; 42 constants (41 ops per parameter set)
 *   exo3_nominal_lagrangian: 214 ops, 0 sin/cos; 46 constants (74 ops per parameter set)
 *   exo3_nominal_lagrangian_x: 241 ops (+3 with out), 0 sin/cos; 59 constants (81 ops per parameter set)
 *   exo3_do_full_state_lagrangian: 232 ops (+15 with out), 0 sin/cos; 52 constants (77 ops per parameter set)
 *   exo3_do_full_state_lagrangian_x: 303 ops (+18 with out), 0 sin/cos; 65 constants (78 ops per parameter set)
 *   exo3_hgo_do_lagrangian: 286 ops (+15 with out), 0 sin/cos; 59 constants (83 ops per parameter set)
 *   exo3_hgo_do_lagrangian_x: 374 ops (+18 with out), 0 sin/cos; 72 constants (90 ops per parameter set)
 *   exo3_do_full_state_momentum_lagrangian: 262 ops (+31 with out), 0 sin/cos; 49 constants (74 ops per parameter set)
 *   exo3_do_full_state_momentum_lagrangian_x: 298 ops (+34 with out), 0 sin/cos; 62 constants (81 ops per parameter set)
 *   exo3_hgo_do_momentum_lagrangian: 371 ops, 0 sin/cos; 56 constants (80 ops per parameter set)
 *   exo3_hgo_do_momentum_lagrangian_x: 410 ops (+3 with out), 0 sin/cos; 69 constants (87 ops per parameter set)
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
#define EXO3_PASSIVE_LAGRANGIAN_CONSTANTS 29
#define EXO3_PASSIVE_LAGRANGIAN_X_CONSTANTS 36
#define EXO3_DRIVEN_LAGRANGIAN_CONSTANTS 29
#define EXO3_DRIVEN_LAGRANGIAN_X_CONSTANTS 42
#define EXO3_NOMINAL_LAGRANGIAN_CONSTANTS 46
#define EXO3_NOMINAL_LAGRANGIAN_X_CONSTANTS 59
#define EXO3_DO_FULL_STATE_LAGRANGIAN_CONSTANTS 52
#define EXO3_DO_FULL_STATE_LAGRANGIAN_X_CONSTANTS 65
#define EXO3_HGO_DO_LAGRANGIAN_CONSTANTS 59
#define EXO3_HGO_DO_LAGRANGIAN_X_CONSTANTS 72
#define EXO3_DO_FULL_STATE_MOMENTUM_LAGRANGIAN_CONSTANTS 49
#define EXO3_DO_FULL_STATE_MOMENTUM_LAGRANGIAN_X_CONSTANTS 62
#define EXO3_HGO_DO_MOMENTUM_LAGRANGIAN_CONSTANTS 56
#define EXO3_HGO_DO_MOMENTUM_LAGRANGIAN_X_CONSTANTS 69

#endif
