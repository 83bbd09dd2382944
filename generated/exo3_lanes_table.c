/* Model exo3 of exo3.toml: its lane kernels' table (src/exogen/native/table.h) for one SIMD target,
 * compiled with EXO_LANES runs per group (src/exogen/models/build.py).
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`). Do not edit by hand.
 */
#include "table.h"
#include "exo3_kernels.h"
#include "exo3_lanes.h"

static const exo_lanes_fn lanes[10] = {
    exo3_lanes_nominal_lagrangian,
    exo3_lanes_nominal_lagrangian_x,
    exo3_lanes_do_full_state_lagrangian,
    exo3_lanes_do_full_state_lagrangian_x,
    exo3_lanes_hgo_do_lagrangian,
    exo3_lanes_hgo_do_lagrangian_x,
    exo3_lanes_do_full_state_momentum_lagrangian,
    exo3_lanes_do_full_state_momentum_lagrangian_x,
    exo3_lanes_hgo_do_momentum_lagrangian,
    exo3_lanes_hgo_do_momentum_lagrangian_x,
};

static const exo_consts_fn consts[10] = {
    exo3_constants,
    exo3_constants,
    exo3_constants,
    exo3_constants,
    exo3_constants,
    exo3_constants,
    exo3_constants,
    exo3_constants,
    exo3_constants,
    exo3_constants,
};

static const exo_lanes_table table = {EXO_TABLE_ABI, "e2ec6d5e71819f29b68ce2f2b861e61eceb6b1ace759c1e61ddeab163b60419c", EXO_LANES, 10, lanes, consts};

const exo_lanes_table *exo_lanes_table_get(void)
{
    return &table;
}
