/* Model exo2 (hip and knee, the paper's leg (Table 1)) of exo2.toml: closed loops, structure of arrays (batches).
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

/* Operations after CSE per kernel (M x = b by adjugate: critical path of hgo_do (cycles) and ops of qddot + hgo_do after CSE adjugate 48 and 239, LDL^T 56 and 237):
 *   exo2_lanes_nominal_lagrangian: 124 ops, 0 sin/cos; 24 constants (50 ops per parameter set)
 *   exo2_lanes_nominal_lagrangian_x: 143 ops, 0 sin/cos; 30 constants (56 ops per parameter set)
 *   exo2_lanes_nominal_paper: 103 ops, 0 sin/cos; 22 constants (39 ops per parameter set)
 *   exo2_lanes_nominal_paper_x: 123 ops, 0 sin/cos; 28 constants (45 ops per parameter set)
 *   exo2_lanes_do_full_state_lagrangian: 136 ops, 0 sin/cos; 26 constants (52 ops per parameter set)
 *   exo2_lanes_do_full_state_lagrangian_x: 179 ops, 0 sin/cos; 29 constants (55 ops per parameter set)
 *   exo2_lanes_do_full_state_paper: 115 ops, 0 sin/cos; 24 constants (41 ops per parameter set)
 *   exo2_lanes_do_full_state_paper_x: 159 ops, 0 sin/cos; 27 constants (44 ops per parameter set)
 *   exo2_lanes_hgo_do_lagrangian: 168 ops, 0 sin/cos; 26 constants (56 ops per parameter set)
 *   exo2_lanes_hgo_do_lagrangian_x: 214 ops, 0 sin/cos; 33 constants (63 ops per parameter set)
 *   exo2_lanes_hgo_do_paper: 148 ops, 0 sin/cos; 24 constants (45 ops per parameter set)
 *   exo2_lanes_hgo_do_paper_x: 194 ops, 0 sin/cos; 31 constants (52 ops per parameter set)
 *   exo2_lanes_do_full_state_momentum_lagrangian: 145 ops, 0 sin/cos; 24 constants (50 ops per parameter set)
 *   exo2_lanes_do_full_state_momentum_lagrangian_x: 170 ops, 0 sin/cos; 30 constants (56 ops per parameter set)
 *   exo2_lanes_do_full_state_momentum_paper: 124 ops, 0 sin/cos; 22 constants (39 ops per parameter set)
 *   exo2_lanes_do_full_state_momentum_paper_x: 151 ops, 0 sin/cos; 29 constants (48 ops per parameter set)
 *   exo2_lanes_hgo_do_momentum_lagrangian: 197 ops, 0 sin/cos; 25 constants (55 ops per parameter set)
 *   exo2_lanes_hgo_do_momentum_lagrangian_x: 234 ops, 0 sin/cos; 31 constants (61 ops per parameter set)
 *   exo2_lanes_hgo_do_momentum_paper: 176 ops, 0 sin/cos; 23 constants (44 ops per parameter set)
 *   exo2_lanes_hgo_do_momentum_paper_x: 214 ops, 0 sin/cos; 30 constants (53 ops per parameter set)
 */
void exo2_lanes_nominal_lagrangian(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo2_lanes_nominal_lagrangian_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo2_lanes_nominal_paper(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo2_lanes_nominal_paper_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo2_lanes_do_full_state_lagrangian(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo2_lanes_do_full_state_lagrangian_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo2_lanes_do_full_state_paper(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo2_lanes_do_full_state_paper_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo2_lanes_hgo_do_lagrangian(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo2_lanes_hgo_do_lagrangian_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo2_lanes_hgo_do_paper(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo2_lanes_hgo_do_paper_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo2_lanes_do_full_state_momentum_lagrangian(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo2_lanes_do_full_state_momentum_lagrangian_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo2_lanes_do_full_state_momentum_paper(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo2_lanes_do_full_state_momentum_paper_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo2_lanes_hgo_do_momentum_lagrangian(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo2_lanes_hgo_do_momentum_lagrangian_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo2_lanes_hgo_do_momentum_paper(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);
void exo2_lanes_hgo_do_momentum_paper_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big);

#endif
