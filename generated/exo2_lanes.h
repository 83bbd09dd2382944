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
 *   exo2_lanes_reference_trig: 0 ops, 4 sin/cos
 *   exo2_lanes_reference: 8 ops, 0 sin/cos
 *   exo2_lanes_nominal_lagrangian: 169 ops, 0 sin/cos
 *   exo2_lanes_nominal_lagrangian_x: 195 ops, 0 sin/cos
 *   exo2_lanes_nominal_paper: 168 ops, 0 sin/cos
 *   exo2_lanes_nominal_paper_x: 195 ops, 0 sin/cos
 *   exo2_lanes_do_full_state_lagrangian: 209 ops, 0 sin/cos
 *   exo2_lanes_do_full_state_lagrangian_x: 324 ops, 0 sin/cos
 *   exo2_lanes_do_full_state_paper: 208 ops, 0 sin/cos
 *   exo2_lanes_do_full_state_paper_x: 325 ops, 0 sin/cos
 *   exo2_lanes_hgo_do_lagrangian: 243 ops, 0 sin/cos
 *   exo2_lanes_hgo_do_lagrangian_x: 358 ops, 0 sin/cos
 *   exo2_lanes_hgo_do_paper: 242 ops, 0 sin/cos
 *   exo2_lanes_hgo_do_paper_x: 359 ops, 0 sin/cos
 *   exo2_lanes_do_full_state_momentum_lagrangian: 191 ops, 0 sin/cos
 *   exo2_lanes_do_full_state_momentum_lagrangian_x: 220 ops, 0 sin/cos
 *   exo2_lanes_do_full_state_momentum_paper: 190 ops, 0 sin/cos
 *   exo2_lanes_do_full_state_momentum_paper_x: 220 ops, 0 sin/cos
 *   exo2_lanes_hgo_do_momentum_lagrangian: 332 ops, 0 sin/cos
 *   exo2_lanes_hgo_do_momentum_lagrangian_x: 379 ops, 0 sin/cos
 *   exo2_lanes_hgo_do_momentum_paper: 332 ops, 0 sin/cos
 *   exo2_lanes_hgo_do_momentum_paper_x: 373 ops, 0 sin/cos
 */
void exo2_lanes_reference_trig(double t, const double * restrict p, const double * restrict trig, double * restrict out);
void exo2_lanes_reference(double t, const double * restrict p, const double * restrict trig, double * restrict out);
void exo2_lanes_nominal_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo2_lanes_nominal_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo2_lanes_nominal_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo2_lanes_nominal_paper_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo2_lanes_do_full_state_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo2_lanes_do_full_state_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo2_lanes_do_full_state_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo2_lanes_do_full_state_paper_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo2_lanes_hgo_do_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo2_lanes_hgo_do_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo2_lanes_hgo_do_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo2_lanes_hgo_do_paper_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo2_lanes_do_full_state_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo2_lanes_do_full_state_momentum_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo2_lanes_do_full_state_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo2_lanes_do_full_state_momentum_paper_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo2_lanes_hgo_do_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo2_lanes_hgo_do_momentum_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo2_lanes_hgo_do_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo2_lanes_hgo_do_momentum_paper_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);

#endif
