/* Chains of 2, 3, 4 joints: the closed loops' shapes X(state entries, angle states, joints).
 * src/exogen/native/loop.h specialises exo_advance for each.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`). Do not edit by hand:
 * change derive/ and run `make derive`.
 */
#ifndef EXO_SHAPES_H
#define EXO_SHAPES_H

#define EXO_SHAPES(X) X(4, 2, 2) X(6, 2, 2) X(6, 3, 3) X(8, 4, 4) X(9, 3, 3) X(10, 4, 2) X(12, 4, 4) X(15, 6, 3) X(20, 8, 4)

#endif
