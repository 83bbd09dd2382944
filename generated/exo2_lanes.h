/* Model exo2 (hip and knee, the paper's leg (Table 1)) of models/exo2.toml: closed loops, structure of arrays (batches).
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#ifndef EXO2_LANES_H
#define EXO2_LANES_H

#include "exo2_params.h"

/* Runs side by side per call; arrays are [entry][lane]. */
#ifndef EXO_LANES
#define EXO_LANES 8
#endif

/* Operations after CSE per kernel:
 *   exo2_lanes_nominal_lagrangian: 155 ops, 0 sin/cos
 *   exo2_lanes_nominal_lagrangian_x: 181 ops, 0 sin/cos
 *   exo2_lanes_nominal_paper: 154 ops, 0 sin/cos
 *   exo2_lanes_nominal_paper_x: 181 ops, 0 sin/cos
 *   exo2_lanes_do_full_state_lagrangian: 187 ops, 0 sin/cos
 *   exo2_lanes_do_full_state_lagrangian_x: 212 ops, 0 sin/cos
 *   exo2_lanes_do_full_state_paper: 186 ops, 0 sin/cos
 *   exo2_lanes_do_full_state_paper_x: 213 ops, 0 sin/cos
 *   exo2_lanes_hgo_do_lagrangian: 221 ops, 0 sin/cos
 *   exo2_lanes_hgo_do_lagrangian_x: 246 ops, 0 sin/cos
 *   exo2_lanes_hgo_do_paper: 220 ops, 0 sin/cos
 *   exo2_lanes_hgo_do_paper_x: 247 ops, 0 sin/cos
 *   exo2_lanes_do_full_state_momentum_lagrangian: 177 ops, 0 sin/cos
 *   exo2_lanes_do_full_state_momentum_lagrangian_x: 206 ops, 0 sin/cos
 *   exo2_lanes_do_full_state_momentum_paper: 176 ops, 0 sin/cos
 *   exo2_lanes_do_full_state_momentum_paper_x: 206 ops, 0 sin/cos
 *   exo2_lanes_hgo_do_momentum_lagrangian: 250 ops, 0 sin/cos
 *   exo2_lanes_hgo_do_momentum_lagrangian_x: 284 ops, 0 sin/cos
 *   exo2_lanes_hgo_do_momentum_paper: 250 ops, 0 sin/cos
 *   exo2_lanes_hgo_do_momentum_paper_x: 287 ops, 0 sin/cos
 */
void exo2_lanes_nominal_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx);
void exo2_lanes_nominal_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx);
void exo2_lanes_nominal_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx);
void exo2_lanes_nominal_paper_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx);
void exo2_lanes_do_full_state_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx);
void exo2_lanes_do_full_state_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx);
void exo2_lanes_do_full_state_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx);
void exo2_lanes_do_full_state_paper_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx);
void exo2_lanes_hgo_do_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx);
void exo2_lanes_hgo_do_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx);
void exo2_lanes_hgo_do_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx);
void exo2_lanes_hgo_do_paper_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx);
void exo2_lanes_do_full_state_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx);
void exo2_lanes_do_full_state_momentum_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx);
void exo2_lanes_do_full_state_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx);
void exo2_lanes_do_full_state_momentum_paper_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx);
void exo2_lanes_hgo_do_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx);
void exo2_lanes_hgo_do_momentum_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx);
void exo2_lanes_hgo_do_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx);
void exo2_lanes_hgo_do_momentum_paper_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx);

#endif
