/* Model exo3 (hip, knee and ankle: the paper's leg with a Winter-scaled foot) of exo3.toml: closed loops, structure of arrays (batches).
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

/* Operations after CSE per kernel (M x = b by adjugate: critical path of hgo_do (cycles) and ops of qddot + hgo_do after CSE adjugate 60 and 535, LDL^T 94 and 495):
 *   exo3_lanes_nominal_lagrangian: 282 ops, 0 sin/cos; 58 constants (104 ops per parameter set)
 *   exo3_lanes_nominal_lagrangian_x: 314 ops, 0 sin/cos; 66 constants (112 ops per parameter set)
 *   exo3_lanes_do_full_state_lagrangian: 300 ops, 0 sin/cos; 61 constants (107 ops per parameter set)
 *   exo3_lanes_do_full_state_lagrangian_x: 402 ops, 0 sin/cos; 64 constants (110 ops per parameter set)
 *   exo3_lanes_hgo_do_lagrangian: 357 ops, 0 sin/cos; 61 constants (113 ops per parameter set)
 *   exo3_lanes_hgo_do_lagrangian_x: 463 ops, 0 sin/cos; 70 constants (122 ops per parameter set)
 *   exo3_lanes_do_full_state_momentum_lagrangian: 328 ops, 0 sin/cos; 59 constants (105 ops per parameter set)
 *   exo3_lanes_do_full_state_momentum_lagrangian_x: 369 ops, 0 sin/cos; 67 constants (113 ops per parameter set)
 *   exo3_lanes_hgo_do_momentum_lagrangian: 446 ops, 0 sin/cos; 59 constants (111 ops per parameter set)
 *   exo3_lanes_hgo_do_momentum_lagrangian_x: 515 ops, 0 sin/cos; 67 constants (119 ops per parameter set)
 */
void exo3_lanes_nominal_lagrangian(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo3_lanes_nominal_lagrangian_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo3_lanes_do_full_state_lagrangian(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo3_lanes_do_full_state_lagrangian_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo3_lanes_hgo_do_lagrangian(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo3_lanes_hgo_do_lagrangian_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo3_lanes_do_full_state_momentum_lagrangian(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo3_lanes_do_full_state_momentum_lagrangian_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo3_lanes_hgo_do_momentum_lagrangian(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo3_lanes_hgo_do_momentum_lagrangian_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);

#endif
