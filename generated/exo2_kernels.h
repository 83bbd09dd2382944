/* Model exo2 (hip and knee, the paper's leg (Table 1)) of models/exo2.toml: model kernels and closed loops.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#ifndef EXO2_KERNELS_H
#define EXO2_KERNELS_H

#include "exo2_params.h"

/* Operations after CSE per kernel (M x = b by LDL^T: ops of qddot + hgo_do after CSE adjugate 252, LDL^T 250):
 *   exo2_lagrangian_M: 17 ops, 1 sin/cos
 *   exo2_lagrangian_c: 14 ops, 1 sin/cos
 *   exo2_lagrangian_G: 11 ops, 2 sin/cos
 *   exo2_lagrangian_J: 8 ops, 4 sin/cos
 *   exo2_lagrangian_foot: 8 ops, 4 sin/cos
 *   exo2_lagrangian_qddot: 56 ops, 4 sin/cos
 *   exo2_lagrangian_linearize: 151 ops, 4 sin/cos
 *   exo2_lagrangian_tau_d_jacobian: 58 ops, 4 sin/cos
 *   exo2_lagrangian_momentum_jacobian: 39 ops, 4 sin/cos
 *   exo2_paper_M: 16 ops, 1 sin/cos
 *   exo2_paper_c: 14 ops, 1 sin/cos
 *   exo2_paper_G: 10 ops, 2 sin/cos
 *   exo2_paper_J: 8 ops, 4 sin/cos
 *   exo2_paper_foot: 8 ops, 4 sin/cos
 *   exo2_paper_qddot: 55 ops, 4 sin/cos
 *   exo2_paper_linearize: 154 ops, 4 sin/cos
 *   exo2_paper_tau_d_jacobian: 58 ops, 4 sin/cos
 *   exo2_paper_momentum_jacobian: 39 ops, 4 sin/cos
 *   exo2_passive_lagrangian: 82 ops (+2 with out), 0 sin/cos
 *   exo2_passive_lagrangian_x: 97 ops (+2 with out), 0 sin/cos
 *   exo2_passive_paper: 80 ops (+2 with out), 0 sin/cos
 *   exo2_passive_paper_x: 95 ops (+2 with out), 0 sin/cos
 *   exo2_driven_lagrangian: 84 ops (+2 with out), 0 sin/cos
 *   exo2_driven_lagrangian_x: 105 ops (+2 with out), 0 sin/cos
 *   exo2_driven_paper: 82 ops (+2 with out), 0 sin/cos
 *   exo2_driven_paper_x: 103 ops (+2 with out), 0 sin/cos
 *   exo2_nominal_lagrangian: 141 ops, 0 sin/cos
 *   exo2_nominal_lagrangian_x: 162 ops (+2 with out), 0 sin/cos
 *   exo2_nominal_paper: 137 ops, 0 sin/cos
 *   exo2_nominal_paper_x: 158 ops (+2 with out), 0 sin/cos
 *   exo2_do_full_state_lagrangian: 155 ops (+6 with out), 0 sin/cos
 *   exo2_do_full_state_lagrangian_x: 197 ops (+8 with out), 0 sin/cos
 *   exo2_do_full_state_paper: 151 ops (+6 with out), 0 sin/cos
 *   exo2_do_full_state_paper_x: 193 ops (+8 with out), 0 sin/cos
 *   exo2_hgo_do_lagrangian: 194 ops (+6 with out), 0 sin/cos
 *   exo2_hgo_do_lagrangian_x: 243 ops (+8 with out), 0 sin/cos
 *   exo2_hgo_do_paper: 190 ops (+6 with out), 0 sin/cos
 *   exo2_hgo_do_paper_x: 239 ops (+8 with out), 0 sin/cos
 *   exo2_do_full_state_momentum_lagrangian: 165 ops (+12 with out), 0 sin/cos
 *   exo2_do_full_state_momentum_lagrangian_x: 192 ops (+14 with out), 0 sin/cos
 *   exo2_do_full_state_momentum_paper: 161 ops (+12 with out), 0 sin/cos
 *   exo2_do_full_state_momentum_paper_x: 188 ops (+14 with out), 0 sin/cos
 *   exo2_hgo_do_momentum_lagrangian: 227 ops, 0 sin/cos
 *   exo2_hgo_do_momentum_lagrangian_x: 256 ops (+2 with out), 0 sin/cos
 *   exo2_hgo_do_momentum_paper: 223 ops, 0 sin/cos
 *   exo2_hgo_do_momentum_paper_x: 252 ops (+2 with out), 0 sin/cos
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
void exo2_passive_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_passive_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_passive_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_passive_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_driven_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_driven_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_driven_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_driven_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_nominal_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_nominal_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_nominal_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_nominal_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_do_full_state_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_do_full_state_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_do_full_state_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_do_full_state_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_hgo_do_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_hgo_do_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_hgo_do_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_hgo_do_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_do_full_state_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_do_full_state_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_do_full_state_momentum_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_do_full_state_momentum_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_hgo_do_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_hgo_do_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_hgo_do_momentum_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);
void exo2_hgo_do_momentum_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out);

#endif
