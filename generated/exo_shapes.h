/* Models exo2, exo3: the closed loops' shapes X(state entries, angle states, joints).
 * src/exogen/native/loop.h specialises exo_advance for each.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`). Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#ifndef EXO_SHAPES_H
#define EXO_SHAPES_H

#define EXO_SHAPES(X) X(4, 2, 2) X(6, 2, 2) X(6, 3, 3) X(9, 3, 3) X(10, 4, 2) X(15, 6, 3)

#endif
