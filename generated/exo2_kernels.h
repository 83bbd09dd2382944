/* Model exo2 (hip and knee, the paper's leg (Table 1)) of exo2.toml: model kernels and closed loops.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#ifndef EXO2_KERNELS_H
#define EXO2_KERNELS_H

#include "exo2_params.h"

/* EXO_HOT marks the closed loops. Empty by default (plain C99); exogen._native's build defines it
 * as GCC's target_clones, a copy for x86-64-v3 and one for the baseline, the CPU's picked at load. */
#ifndef EXO_HOT
#define EXO_HOT
#endif

/* Operations after CSE per kernel (M x = b by adjugate: critical path of hgo_do (cycles) and ops of qddot + hgo_do after CSE adjugate 48 and 239, LDL^T 56 and 237):
 *   exo2_lagrangian_M: 25 ops, 2 sin/cos
 *   exo2_lagrangian_c: 15 ops, 2 sin/cos
 *   exo2_lagrangian_G: 16 ops, 4 sin/cos
 *   exo2_lagrangian_J: 8 ops, 4 sin/cos
 *   exo2_lagrangian_foot: 8 ops, 4 sin/cos
 *   exo2_lagrangian_qddot: 71 ops, 4 sin/cos
 *   exo2_lagrangian_linearize: 211 ops, 4 sin/cos
 *   exo2_lagrangian_tau_d_jacobian: 58 ops, 4 sin/cos
 *   exo2_lagrangian_momentum_jacobian: 73 ops, 4 sin/cos
 *   exo2_paper_M: 16 ops, 1 sin/cos
 *   exo2_paper_c: 14 ops, 1 sin/cos
 *   exo2_paper_G: 10 ops, 2 sin/cos
 *   exo2_paper_J: 8 ops, 4 sin/cos
 *   exo2_paper_foot: 8 ops, 4 sin/cos
 *   exo2_paper_qddot: 56 ops, 4 sin/cos
 *   exo2_paper_linearize: 154 ops, 4 sin/cos
 *   exo2_paper_tau_d_jacobian: 58 ops, 4 sin/cos
 *   exo2_paper_momentum_jacobian: 39 ops, 4 sin/cos
 *   exo2_passive_lagrangian: 72 ops (+2 with out), 0 sin/cos; 10 constants (23 ops per parameter set)
 *   exo2_passive_lagrangian_x: 88 ops (+6 with out), 0 sin/cos; 14 constants (27 ops per parameter set)
 *   exo2_passive_paper: 63 ops (+2 with out), 0 sin/cos; 9 constants (18 ops per parameter set)
 *   exo2_passive_paper_x: 79 ops (+6 with out), 0 sin/cos; 13 constants (22 ops per parameter set)
 *   exo2_driven_lagrangian: 74 ops (+2 with out), 0 sin/cos; 10 constants (23 ops per parameter set)
 *   exo2_driven_lagrangian_x: 94 ops (+6 with out), 0 sin/cos; 16 constants (29 ops per parameter set)
 *   exo2_driven_paper: 65 ops (+2 with out), 0 sin/cos; 9 constants (18 ops per parameter set)
 *   exo2_driven_paper_x: 85 ops (+6 with out), 0 sin/cos; 15 constants (24 ops per parameter set)
 *   exo2_nominal_lagrangian: 124 ops, 0 sin/cos; 24 constants (50 ops per parameter set)
 *   exo2_nominal_lagrangian_x: 143 ops (+5 with out), 0 sin/cos; 30 constants (56 ops per parameter set)
 *   exo2_nominal_paper: 103 ops, 0 sin/cos; 22 constants (39 ops per parameter set)
 *   exo2_nominal_paper_x: 123 ops (+5 with out), 0 sin/cos; 28 constants (45 ops per parameter set)
 *   exo2_do_full_state_lagrangian: 136 ops (+6 with out), 0 sin/cos; 26 constants (52 ops per parameter set)
 *   exo2_do_full_state_lagrangian_x: 179 ops (+11 with out), 0 sin/cos; 29 constants (55 ops per parameter set)
 *   exo2_do_full_state_paper: 115 ops (+6 with out), 0 sin/cos; 24 constants (41 ops per parameter set)
 *   exo2_do_full_state_paper_x: 159 ops (+11 with out), 0 sin/cos; 27 constants (44 ops per parameter set)
 *   exo2_hgo_do_lagrangian: 168 ops (+6 with out), 0 sin/cos; 26 constants (56 ops per parameter set)
 *   exo2_hgo_do_lagrangian_x: 214 ops (+11 with out), 0 sin/cos; 33 constants (63 ops per parameter set)
 *   exo2_hgo_do_paper: 148 ops (+6 with out), 0 sin/cos; 24 constants (45 ops per parameter set)
 *   exo2_hgo_do_paper_x: 194 ops (+11 with out), 0 sin/cos; 31 constants (52 ops per parameter set)
 *   exo2_do_full_state_momentum_lagrangian: 145 ops (+12 with out), 0 sin/cos; 24 constants (50 ops per parameter set)
 *   exo2_do_full_state_momentum_lagrangian_x: 170 ops (+17 with out), 0 sin/cos; 30 constants (56 ops per parameter set)
 *   exo2_do_full_state_momentum_paper: 124 ops (+12 with out), 0 sin/cos; 22 constants (39 ops per parameter set)
 *   exo2_do_full_state_momentum_paper_x: 151 ops (+17 with out), 0 sin/cos; 29 constants (48 ops per parameter set)
 *   exo2_hgo_do_momentum_lagrangian: 197 ops, 0 sin/cos; 25 constants (55 ops per parameter set)
 *   exo2_hgo_do_momentum_lagrangian_x: 234 ops (+5 with out), 0 sin/cos; 31 constants (61 ops per parameter set)
 *   exo2_hgo_do_momentum_paper: 176 ops, 0 sin/cos; 23 constants (44 ops per parameter set)
 *   exo2_hgo_do_momentum_paper_x: 214 ops (+5 with out), 0 sin/cos; 30 constants (53 ops per parameter set)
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
EXO_HOT void exo2_passive_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_passive_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_passive_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_driven_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_driven_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_driven_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_driven_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_nominal_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_nominal_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_nominal_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_nominal_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_do_full_state_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_do_full_state_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_do_full_state_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_do_full_state_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_hgo_do_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_hgo_do_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_hgo_do_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_hgo_do_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_do_full_state_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_do_full_state_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_do_full_state_momentum_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_do_full_state_momentum_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_hgo_do_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_hgo_do_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_hgo_do_momentum_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
EXO_HOT void exo2_hgo_do_momentum_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);

/* The closed loops' parameter-only values, one vector for all (NAME_constants, a loop's table
 * entry): doubles per parameter set. */
int exo2_constants(const void * params, double * c);
#define EXO2_CONSTANTS 78


#endif
