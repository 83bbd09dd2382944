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
 *   exo2_passive_lagrangian: 94 ops (+1 with out), 0 sin/cos
 *   exo2_passive_lagrangian_x: 109 ops (+2 with out), 0 sin/cos
 *   exo2_passive_paper: 95 ops (+2 with out), 0 sin/cos
 *   exo2_passive_paper_x: 110 ops (+2 with out), 0 sin/cos
 *   exo2_driven_lagrangian: 96 ops (+1 with out), 0 sin/cos
 *   exo2_driven_lagrangian_x: 117 ops (+1 with out), 0 sin/cos
 *   exo2_driven_paper: 97 ops (+1 with out), 0 sin/cos
 *   exo2_driven_paper_x: 118 ops (+2 with out), 0 sin/cos
 *   exo2_nominal_lagrangian: 147 ops, 0 sin/cos
 *   exo2_nominal_lagrangian_x: 173 ops (+1 with out), 0 sin/cos
 *   exo2_nominal_paper: 148 ops, 0 sin/cos
 *   exo2_nominal_paper_x: 173 ops (+2 with out), 0 sin/cos
 *   exo2_do_full_state_lagrangian: 179 ops (+6 with out), 0 sin/cos
 *   exo2_do_full_state_lagrangian_x: 204 ops (+7 with out), 0 sin/cos
 *   exo2_do_full_state_paper: 180 ops (+6 with out), 0 sin/cos
 *   exo2_do_full_state_paper_x: 205 ops (+8 with out), 0 sin/cos
 *   exo2_hgo_do_lagrangian: 213 ops (+6 with out), 0 sin/cos
 *   exo2_hgo_do_lagrangian_x: 238 ops (+7 with out), 0 sin/cos
 *   exo2_hgo_do_paper: 214 ops (+6 with out), 0 sin/cos
 *   exo2_hgo_do_paper_x: 239 ops (+8 with out), 0 sin/cos
 *   exo2_do_full_state_momentum_lagrangian: 169 ops (+24 with out), 0 sin/cos
 *   exo2_do_full_state_momentum_lagrangian_x: 198 ops (+25 with out), 0 sin/cos
 *   exo2_do_full_state_momentum_paper: 170 ops (+25 with out), 0 sin/cos
 *   exo2_do_full_state_momentum_paper_x: 198 ops (+27 with out), 0 sin/cos
 *   exo2_hgo_do_momentum_lagrangian: 242 ops, 0 sin/cos
 *   exo2_hgo_do_momentum_lagrangian_x: 276 ops (+1 with out), 0 sin/cos
 *   exo2_hgo_do_momentum_paper: 244 ops, 0 sin/cos
 *   exo2_hgo_do_momentum_paper_x: 279 ops (+2 with out), 0 sin/cos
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

#endif
