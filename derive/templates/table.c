/* Model ${NAME} of ${SOURCE}: its kernel table (src/exogen/native/table.h), what the runtime reads of
 * the compiled model, and the embedded controller's shims on double arrays in both precisions.
 *
 * GENERATED FILE: written by exogen's ${GENERATED_BY}. Do not edit by hand.
 */
#include "table.h"
#include "${NAME}_kernels.h"
#include "${NAME}_controller.h"
#include "${NAME}_controller_f32.h"

${SHIMS}
static const exo_block_fn blocks[${N_BLOCKS}] = {
${BLOCKS}
};

${ANGLES}
static const exo_loop_entry loops[${N_LOOPS}] = {
${LOOPS}
};

static const exo_model_table table = {
    EXO_TABLE_ABI, "${HASH}", "${NAME}", ${JOINTS}, sizeof(${NAME}_params),
    ${N_BLOCKS}, blocks,
    ${N_LOOPS}, loops,
    {{sizeof(${NAME}_controller_params), sizeof(${NAME}_controller), ${NAME}_ctrl_params_d, ${NAME}_ctrl_init_d,
      ${NAME}_ctrl_reset_d, ${NAME}_ctrl_step_d, ${NAME}_ctrl_log_d, ${NAME}_ctrl_set_observer_d,
      ${NAME}_ctrl_set_torque_d},
     {sizeof(${NAME}_f32_controller_params), sizeof(${NAME}_f32_controller), ${NAME}_ctrl_params_f,
      ${NAME}_ctrl_init_f, ${NAME}_ctrl_reset_f, ${NAME}_ctrl_step_f, ${NAME}_ctrl_log_f,
      ${NAME}_ctrl_set_observer_f, ${NAME}_ctrl_set_torque_f}},
};

const exo_model_table *exo_model_table_get(void)
{
    return &table;
}
