/* Model exo2 (hip and knee, the paper's leg (Table 1)) of models/exo2.toml: model kernels and closed loops.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#ifndef EXO2_KERNELS_H
#define EXO2_KERNELS_H

#include "exo2_params.h"

/* EXO_HOT marks the closed loops. Empty by default (plain C99); exogen._native's build defines it
 * as GCC's target_clones, one copy per x86-64 level, the CPU's picked at load. */
#ifndef EXO_HOT
#define EXO_HOT
#endif

/* Operations after CSE per kernel:
 *   exo2_lagrangian_M: 17 ops, 1 sin/cos
 *   exo2_lagrangian_c: 14 ops, 1 sin/cos
 *   exo2_lagrangian_G: 11 ops, 2 sin/cos
 *   exo2_lagrangian_J: 8 ops, 4 sin/cos
 *   exo2_lagrangian_foot: 8 ops, 4 sin/cos
 *   exo2_lagrangian_qddot: 69 ops, 4 sin/cos
 *   exo2_lagrangian_linearize: 157 ops, 4 sin/cos
 *   exo2_lagrangian_tau_d_jacobian: 58 ops, 4 sin/cos
 *   exo2_lagrangian_momentum_jacobian: 39 ops, 4 sin/cos
 *   exo2_paper_M: 16 ops, 1 sin/cos
 *   exo2_paper_c: 14 ops, 1 sin/cos
 *   exo2_paper_G: 10 ops, 2 sin/cos
 *   exo2_paper_J: 8 ops, 4 sin/cos
 *   exo2_paper_foot: 8 ops, 4 sin/cos
 *   exo2_paper_qddot: 70 ops, 4 sin/cos
 *   exo2_paper_linearize: 159 ops, 4 sin/cos
 *   exo2_paper_tau_d_jacobian: 58 ops, 4 sin/cos
 *   exo2_paper_momentum_jacobian: 39 ops, 4 sin/cos
 *   exo2_passive_lagrangian: 62 ops (+1 with out), 0 sin/cos; 21 constants (35 ops per parameter set)
 *   exo2_passive_lagrangian_x: 76 ops (+2 with out), 0 sin/cos; 26 constants (38 ops per parameter set)
 *   exo2_passive_paper: 62 ops (+2 with out), 0 sin/cos; 22 constants (36 ops per parameter set)
 *   exo2_passive_paper_x: 76 ops (+2 with out), 0 sin/cos; 27 constants (39 ops per parameter set)
 *   exo2_driven_lagrangian: 64 ops (+1 with out), 0 sin/cos; 21 constants (35 ops per parameter set)
 *   exo2_driven_lagrangian_x: 82 ops (+1 with out), 0 sin/cos; 30 constants (40 ops per parameter set)
 *   exo2_driven_paper: 64 ops (+1 with out), 0 sin/cos; 22 constants (36 ops per parameter set)
 *   exo2_driven_paper_x: 82 ops (+2 with out), 0 sin/cos; 31 constants (41 ops per parameter set)
 *   exo2_nominal_lagrangian: 102 ops, 0 sin/cos; 34 constants (54 ops per parameter set)
 *   exo2_nominal_lagrangian_x: 121 ops (+1 with out), 0 sin/cos; 44 constants (63 ops per parameter set)
 *   exo2_nominal_paper: 102 ops, 0 sin/cos; 34 constants (55 ops per parameter set)
 *   exo2_nominal_paper_x: 121 ops (+2 with out), 0 sin/cos; 44 constants (63 ops per parameter set)
 *   exo2_do_full_state_lagrangian: 130 ops (+6 with out), 0 sin/cos; 42 constants (56 ops per parameter set)
 *   exo2_do_full_state_lagrangian_x: 150 ops (+7 with out), 0 sin/cos; 48 constants (65 ops per parameter set)
 *   exo2_do_full_state_paper: 130 ops (+6 with out), 0 sin/cos; 42 constants (57 ops per parameter set)
 *   exo2_do_full_state_paper_x: 151 ops (+8 with out), 0 sin/cos; 48 constants (65 ops per parameter set)
 *   exo2_hgo_do_lagrangian: 160 ops (+6 with out), 0 sin/cos; 45 constants (62 ops per parameter set)
 *   exo2_hgo_do_lagrangian_x: 179 ops (+7 with out), 0 sin/cos; 51 constants (70 ops per parameter set)
 *   exo2_hgo_do_paper: 160 ops (+6 with out), 0 sin/cos; 45 constants (63 ops per parameter set)
 *   exo2_hgo_do_paper_x: 180 ops (+8 with out), 0 sin/cos; 51 constants (70 ops per parameter set)
 *   exo2_do_full_state_momentum_lagrangian: 123 ops (+11 with out), 0 sin/cos; 37 constants (68 ops per parameter set)
 *   exo2_do_full_state_momentum_lagrangian_x: 146 ops (+12 with out), 0 sin/cos; 47 constants (76 ops per parameter set)
 *   exo2_do_full_state_momentum_paper: 122 ops (+12 with out), 0 sin/cos; 38 constants (70 ops per parameter set)
 *   exo2_do_full_state_momentum_paper_x: 145 ops (+14 with out), 0 sin/cos; 48 constants (77 ops per parameter set)
 *   exo2_hgo_do_momentum_lagrangian: 177 ops, 0 sin/cos; 41 constants (75 ops per parameter set)
 *   exo2_hgo_do_momentum_lagrangian_x: 205 ops (+1 with out), 0 sin/cos; 51 constants (83 ops per parameter set)
 *   exo2_hgo_do_momentum_paper: 177 ops, 0 sin/cos; 42 constants (77 ops per parameter set)
 *   exo2_hgo_do_momentum_paper_x: 207 ops (+2 with out), 0 sin/cos; 52 constants (84 ops per parameter set)
 */
void exo2_lagrangian_M(const double * in, const void * params, double * out);
void exo2_lagrangian_c(const double * in, const void * params, double * out);
void exo2_lagrangian_G(const double * in, const void * params, double * out);
void exo2_lagrangian_J(const double * in, const void * params, double * out);
void exo2_lagrangian_foot(const double * in, const void * params, double * out);
void exo2_lagrangian_qddot(const double * in, const void * params, double * out);
void exo2_lagrangian_linearize(const double * in, const void * params, double * out);
void exo2_lagrangian_tau_d_jacobian(const double * in, const void * params, double * out);
void exo2_lagrangian_momentum_jacobian(const double * in, const void * params, double * out);
void exo2_paper_M(const double * in, const void * params, double * out);
void exo2_paper_c(const double * in, const void * params, double * out);
void exo2_paper_G(const double * in, const void * params, double * out);
void exo2_paper_J(const double * in, const void * params, double * out);
void exo2_paper_foot(const double * in, const void * params, double * out);
void exo2_paper_qddot(const double * in, const void * params, double * out);
void exo2_paper_linearize(const double * in, const void * params, double * out);
void exo2_paper_tau_d_jacobian(const double * in, const void * params, double * out);
void exo2_paper_momentum_jacobian(const double * in, const void * params, double * out);
EXO_HOT void exo2_passive_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_passive_lagrangian_constants(const void * params, double * c);
EXO_HOT void exo2_passive_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_passive_lagrangian_x_constants(const void * params, double * c);
EXO_HOT void exo2_passive_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_passive_paper_constants(const void * params, double * c);
EXO_HOT void exo2_passive_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_passive_paper_x_constants(const void * params, double * c);
EXO_HOT void exo2_driven_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_driven_lagrangian_constants(const void * params, double * c);
EXO_HOT void exo2_driven_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_driven_lagrangian_x_constants(const void * params, double * c);
EXO_HOT void exo2_driven_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_driven_paper_constants(const void * params, double * c);
EXO_HOT void exo2_driven_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_driven_paper_x_constants(const void * params, double * c);
EXO_HOT void exo2_nominal_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_nominal_lagrangian_constants(const void * params, double * c);
EXO_HOT void exo2_nominal_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_nominal_lagrangian_x_constants(const void * params, double * c);
EXO_HOT void exo2_nominal_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_nominal_paper_constants(const void * params, double * c);
EXO_HOT void exo2_nominal_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_nominal_paper_x_constants(const void * params, double * c);
EXO_HOT void exo2_do_full_state_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_do_full_state_lagrangian_constants(const void * params, double * c);
EXO_HOT void exo2_do_full_state_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_do_full_state_lagrangian_x_constants(const void * params, double * c);
EXO_HOT void exo2_do_full_state_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_do_full_state_paper_constants(const void * params, double * c);
EXO_HOT void exo2_do_full_state_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_do_full_state_paper_x_constants(const void * params, double * c);
EXO_HOT void exo2_hgo_do_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_hgo_do_lagrangian_constants(const void * params, double * c);
EXO_HOT void exo2_hgo_do_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_hgo_do_lagrangian_x_constants(const void * params, double * c);
EXO_HOT void exo2_hgo_do_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_hgo_do_paper_constants(const void * params, double * c);
EXO_HOT void exo2_hgo_do_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_hgo_do_paper_x_constants(const void * params, double * c);
EXO_HOT void exo2_do_full_state_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_do_full_state_momentum_lagrangian_constants(const void * params, double * c);
EXO_HOT void exo2_do_full_state_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_do_full_state_momentum_lagrangian_x_constants(const void * params, double * c);
EXO_HOT void exo2_do_full_state_momentum_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_do_full_state_momentum_paper_constants(const void * params, double * c);
EXO_HOT void exo2_do_full_state_momentum_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_do_full_state_momentum_paper_x_constants(const void * params, double * c);
EXO_HOT void exo2_hgo_do_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_hgo_do_momentum_lagrangian_constants(const void * params, double * c);
EXO_HOT void exo2_hgo_do_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_hgo_do_momentum_lagrangian_x_constants(const void * params, double * c);
EXO_HOT void exo2_hgo_do_momentum_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_hgo_do_momentum_paper_constants(const void * params, double * c);
EXO_HOT void exo2_hgo_do_momentum_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
int exo2_hgo_do_momentum_paper_x_constants(const void * params, double * c);

/* The closed loops' constants (NAME_LOOP_constants): doubles per parameter set. */
#define EXO2_PASSIVE_LAGRANGIAN_CONSTANTS 21
#define EXO2_PASSIVE_LAGRANGIAN_X_CONSTANTS 26
#define EXO2_PASSIVE_PAPER_CONSTANTS 22
#define EXO2_PASSIVE_PAPER_X_CONSTANTS 27
#define EXO2_DRIVEN_LAGRANGIAN_CONSTANTS 21
#define EXO2_DRIVEN_LAGRANGIAN_X_CONSTANTS 30
#define EXO2_DRIVEN_PAPER_CONSTANTS 22
#define EXO2_DRIVEN_PAPER_X_CONSTANTS 31
#define EXO2_NOMINAL_LAGRANGIAN_CONSTANTS 34
#define EXO2_NOMINAL_LAGRANGIAN_X_CONSTANTS 44
#define EXO2_NOMINAL_PAPER_CONSTANTS 34
#define EXO2_NOMINAL_PAPER_X_CONSTANTS 44
#define EXO2_DO_FULL_STATE_LAGRANGIAN_CONSTANTS 42
#define EXO2_DO_FULL_STATE_LAGRANGIAN_X_CONSTANTS 48
#define EXO2_DO_FULL_STATE_PAPER_CONSTANTS 42
#define EXO2_DO_FULL_STATE_PAPER_X_CONSTANTS 48
#define EXO2_HGO_DO_LAGRANGIAN_CONSTANTS 45
#define EXO2_HGO_DO_LAGRANGIAN_X_CONSTANTS 51
#define EXO2_HGO_DO_PAPER_CONSTANTS 45
#define EXO2_HGO_DO_PAPER_X_CONSTANTS 51
#define EXO2_DO_FULL_STATE_MOMENTUM_LAGRANGIAN_CONSTANTS 37
#define EXO2_DO_FULL_STATE_MOMENTUM_LAGRANGIAN_X_CONSTANTS 47
#define EXO2_DO_FULL_STATE_MOMENTUM_PAPER_CONSTANTS 38
#define EXO2_DO_FULL_STATE_MOMENTUM_PAPER_X_CONSTANTS 48
#define EXO2_HGO_DO_MOMENTUM_LAGRANGIAN_CONSTANTS 41
#define EXO2_HGO_DO_MOMENTUM_LAGRANGIAN_X_CONSTANTS 51
#define EXO2_HGO_DO_MOMENTUM_PAPER_CONSTANTS 42
#define EXO2_HGO_DO_MOMENTUM_PAPER_X_CONSTANTS 52

#endif
