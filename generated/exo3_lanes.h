/* Model exo3 (hip, knee and ankle: the paper's leg with a Winter-scaled foot) of models/exo3.toml: closed loops, structure of arrays (batches).
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#ifndef EXO3_LANES_H
#define EXO3_LANES_H

#include "exo3_params.h"

/* Runs side by side per call; arrays are [entry][lane]. */
#ifndef EXO_LANES
#define EXO_LANES 8
#endif

/* Operations after CSE per kernel:
 *   exo3_lanes_reference_trig: 0 ops, 6 sin/cos
 *   exo3_lanes_reference: 12 ops, 0 sin/cos
 *   exo3_lanes_nominal_lagrangian: 390 ops, 0 sin/cos
 *   exo3_lanes_nominal_lagrangian_x: 447 ops, 0 sin/cos
 *   exo3_lanes_do_full_state_lagrangian: 449 ops, 0 sin/cos
 *   exo3_lanes_do_full_state_lagrangian_x: 526 ops, 0 sin/cos
 *   exo3_lanes_hgo_do_lagrangian: 510 ops, 0 sin/cos
 *   exo3_lanes_hgo_do_lagrangian_x: 590 ops, 0 sin/cos
 *   exo3_lanes_do_full_state_momentum_lagrangian: 459 ops, 0 sin/cos
 *   exo3_lanes_do_full_state_momentum_lagrangian_x: 521 ops, 0 sin/cos
 *   exo3_lanes_hgo_do_momentum_lagrangian: 818 ops, 0 sin/cos
 *   exo3_lanes_hgo_do_momentum_lagrangian_x: 896 ops, 0 sin/cos
 */
void exo3_lanes_reference_trig(double t, const double * restrict p, const double * restrict trig, double * restrict out);
void exo3_lanes_reference(double t, const double * restrict p, const double * restrict trig, double * restrict out);
void exo3_lanes_nominal_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo3_lanes_nominal_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo3_lanes_do_full_state_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo3_lanes_do_full_state_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo3_lanes_hgo_do_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo3_lanes_hgo_do_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo3_lanes_do_full_state_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo3_lanes_do_full_state_momentum_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo3_lanes_hgo_do_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);
void exo3_lanes_hgo_do_momentum_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx);

#endif
