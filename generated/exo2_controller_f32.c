/* Embedded sampled-data controller of model exo2 (hip and knee, the paper's leg (Table 1)), single precision: HGO (27), DO (12), flatness law (18-19, 28-29) or state feedback; models/exo2.toml.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
/* The single-precision build of exo2_controller.c (float, names exo2_f32_*): that source with EXO_SINGLE,
 * for a build that compiles both precisions' files with one set of flags (exogen's runtime, an FMU). */
#ifndef EXO_SINGLE
#define EXO_SINGLE 1
#endif
#include "exo2_controller.c"
