/* Model exo2 of exo2.toml: its lane kernels' table (src/exogen/native/table.h) for one SIMD target,
 * compiled with EXO_LANES runs per group (src/exogen/models/build.py).
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`). Do not edit by hand.
 */
#include "table.h"
#include "exo2_kernels.h"
#include "exo2_lanes.h"

static const exo_lanes_fn lanes[20] = {
    exo2_lanes_nominal_lagrangian,
    exo2_lanes_nominal_lagrangian_x,
    exo2_lanes_nominal_paper,
    exo2_lanes_nominal_paper_x,
    exo2_lanes_do_full_state_lagrangian,
    exo2_lanes_do_full_state_lagrangian_x,
    exo2_lanes_do_full_state_paper,
    exo2_lanes_do_full_state_paper_x,
    exo2_lanes_hgo_do_lagrangian,
    exo2_lanes_hgo_do_lagrangian_x,
    exo2_lanes_hgo_do_paper,
    exo2_lanes_hgo_do_paper_x,
    exo2_lanes_do_full_state_momentum_lagrangian,
    exo2_lanes_do_full_state_momentum_lagrangian_x,
    exo2_lanes_do_full_state_momentum_paper,
    exo2_lanes_do_full_state_momentum_paper_x,
    exo2_lanes_hgo_do_momentum_lagrangian,
    exo2_lanes_hgo_do_momentum_lagrangian_x,
    exo2_lanes_hgo_do_momentum_paper,
    exo2_lanes_hgo_do_momentum_paper_x,
};

static const exo_consts_fn consts[20] = {
    exo2_constants,
    exo2_constants,
    exo2_constants,
    exo2_constants,
    exo2_constants,
    exo2_constants,
    exo2_constants,
    exo2_constants,
    exo2_constants,
    exo2_constants,
    exo2_constants,
    exo2_constants,
    exo2_constants,
    exo2_constants,
    exo2_constants,
    exo2_constants,
    exo2_constants,
    exo2_constants,
    exo2_constants,
    exo2_constants,
};

static const exo_lanes_table table = {EXO_TABLE_ABI, "f7747f6bbeda918aca1e5e89ed6e43e09b183c5a69b6ad14f39465bc174edc5d", EXO_LANES, 20, lanes, consts};

const exo_lanes_table *exo_lanes_table_get(void)
{
    return &table;
}
