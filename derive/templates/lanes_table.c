/* Model ${NAME} of ${SOURCE}: its lane kernels' table (src/exogen/native/table.h) for one SIMD target,
 * compiled with EXO_LANES runs per group (src/exogen/models/build.py).
 *
 * GENERATED FILE: written by exogen's ${GENERATED_BY}. Do not edit by hand.
 */
#include "table.h"
#include "${NAME}_kernels.h"
#include "${NAME}_lanes.h"

static const exo_lanes_fn lanes[${N_LANES}] = {
${LANES}
};

static const exo_consts_fn consts[${N_LANES}] = {
${CONSTS}
};

static const exo_lanes_table table = {EXO_TABLE_ABI, "${HASH}", EXO_LANES, ${N_LANES}, lanes, consts};

const exo_lanes_table *exo_lanes_table_get(void)
{
    return &table;
}
