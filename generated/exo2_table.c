/* Model exo2 of exo2.toml: its kernel table (src/exogen/native/table.h), what the runtime reads of
 * the compiled model, and the embedded controller's shims on double arrays in both precisions.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`). Do not edit by hand.
 */
#include "table.h"
#include "exo2_kernels.h"
#include "exo2_controller.h"
#include "exo2_controller_f32.h"

/* exo2: the controller's parameters from the values in controller_meta's order ("param_values"). */
static int exo2_ctrl_params_d(void *p, const double *values, int config, int method, int observer)
{
    exo2_controller_params *q = (exo2_controller_params *)p;
    int i;
    if (config < 0 || config > 3 || method < 0 || method > 1 || observer < 0 || observer > 1)
        return -1;
    if (!(values[21] > 0))
        return -1;
    for (i = 0; i < 2; i++) {
        q->model.m[i] = values[0 + i];
        q->model.l[i] = values[2 + i];
        q->model.d[i] = values[4 + i];
        q->model.d_perp[i] = values[6 + i];
        q->model.I[i] = values[8 + i];
        q->kp[i] = values[11 + i];
        q->kd[i] = values[13 + i];
        q->alpha[i] = values[15 + i];
        q->theta[i] = values[17 + i];
        q->tau_max[i] = values[19 + i];
    }
    q->model.g = values[10];
    q->Ts = values[21];
    q->config = config;
    q->method = method;
    q->observer = observer;
    return 0;
}

static int exo2_ctrl_init_d(void *c, const void *p, const double *q0)
{
    double qf[2];
    int i;
    for (i = 0; i < 2; i++)
        qf[i] = (double)q0[i];
    exo2_controller_init((exo2_controller *)c, (const exo2_controller_params *)p, qf);
    return 0;
}

static int exo2_ctrl_reset_d(void *c, const void *p, const double *q)
{
    double qf[2];
    int i;
    for (i = 0; i < 2; i++)
        qf[i] = (double)q[i];
    exo2_controller_reset((exo2_controller *)c, (const exo2_controller_params *)p, qf);
    return 0;
}

static int exo2_ctrl_step_d(void *c, const void *p, const double *q, const double *w, const double *qd,
                                 const double *qdd, const double *qddd, double *tau)
{
    double qf[2], wf[2], r0[2], r1[2], r2[2], tf[2];
    int i, status;
    for (i = 0; i < 2; i++) {
        qf[i] = (double)q[i];
        wf[i] = w != NULL ? (double)w[i] : 0;
        r0[i] = (double)qd[i];
        r1[i] = (double)qdd[i];
        r2[i] = (double)qddd[i];
    }
    status = (int)exo2_controller_step((exo2_controller *)c, (const exo2_controller_params *)p, qf,
                                        w != NULL ? wf : NULL, r0, r1, r2, tf);
    for (i = 0; i < 2; i++)
        tau[i] = tf[i];
    return status;
}

/* The log: s (8), then tauhat, tauhat_d and tau per joint. */
static int exo2_ctrl_log_d(const void *c, double *out)
{
    const exo2_controller *x = (const exo2_controller *)c;
    int i;
    for (i = 0; i < 8; i++)
        out[i] = x->s[i];
    for (i = 0; i < 2; i++) {
        out[8 + i] = x->tauhat[i];
        out[8 + 2 + i] = x->tauhat_d[i];
        out[8 + 2 * 2 + i] = x->tau[i];
    }
    return 0;
}

static int exo2_ctrl_set_observer_d(void *c, const double *s)
{
    exo2_controller *x = (exo2_controller *)c;
    int i;
    for (i = 0; i < 8; i++)
        x->s[i] = (double)s[i];
    return 0;
}

/* The torque held since the last sample (the observers' u over the next one): a caller's law that applies
 * its own torque (exogen's state feedback, native/feedback.h) sets it after each step. */
static int exo2_ctrl_set_torque_d(void *c, const double *tau)
{
    exo2_controller *x = (exo2_controller *)c;
    int i;
    for (i = 0; i < 2; i++)
        x->tau[i] = (double)tau[i];
    return 0;
}

/* exo2_f32: the controller's parameters from the values in controller_meta's order ("param_values"). */
static int exo2_ctrl_params_f(void *p, const double *values, int config, int method, int observer)
{
    exo2_f32_controller_params *q = (exo2_f32_controller_params *)p;
    int i;
    if (config < 0 || config > 3 || method < 0 || method > 1 || observer < 0 || observer > 1)
        return -1;
    if (!(values[21] > 0))
        return -1;
    for (i = 0; i < 2; i++) {
        q->model.m[i] = (float)values[0 + i];
        q->model.l[i] = (float)values[2 + i];
        q->model.d[i] = (float)values[4 + i];
        q->model.d_perp[i] = (float)values[6 + i];
        q->model.I[i] = (float)values[8 + i];
        q->kp[i] = (float)values[11 + i];
        q->kd[i] = (float)values[13 + i];
        q->alpha[i] = (float)values[15 + i];
        q->theta[i] = (float)values[17 + i];
        q->tau_max[i] = (float)values[19 + i];
    }
    q->model.g = (float)values[10];
    q->Ts = (float)values[21];
    q->config = config;
    q->method = method;
    q->observer = observer;
    return 0;
}

static int exo2_ctrl_init_f(void *c, const void *p, const double *q0)
{
    float qf[2];
    int i;
    for (i = 0; i < 2; i++)
        qf[i] = (float)q0[i];
    exo2_f32_controller_init((exo2_f32_controller *)c, (const exo2_f32_controller_params *)p, qf);
    return 0;
}

static int exo2_ctrl_reset_f(void *c, const void *p, const double *q)
{
    float qf[2];
    int i;
    for (i = 0; i < 2; i++)
        qf[i] = (float)q[i];
    exo2_f32_controller_reset((exo2_f32_controller *)c, (const exo2_f32_controller_params *)p, qf);
    return 0;
}

static int exo2_ctrl_step_f(void *c, const void *p, const double *q, const double *w, const double *qd,
                                 const double *qdd, const double *qddd, double *tau)
{
    float qf[2], wf[2], r0[2], r1[2], r2[2], tf[2];
    int i, status;
    for (i = 0; i < 2; i++) {
        qf[i] = (float)q[i];
        wf[i] = w != NULL ? (float)w[i] : 0;
        r0[i] = (float)qd[i];
        r1[i] = (float)qdd[i];
        r2[i] = (float)qddd[i];
    }
    status = (int)exo2_f32_controller_step((exo2_f32_controller *)c, (const exo2_f32_controller_params *)p, qf,
                                        w != NULL ? wf : NULL, r0, r1, r2, tf);
    for (i = 0; i < 2; i++)
        tau[i] = tf[i];
    return status;
}

/* The log: s (8), then tauhat, tauhat_d and tau per joint. */
static int exo2_ctrl_log_f(const void *c, double *out)
{
    const exo2_f32_controller *x = (const exo2_f32_controller *)c;
    int i;
    for (i = 0; i < 8; i++)
        out[i] = x->s[i];
    for (i = 0; i < 2; i++) {
        out[8 + i] = x->tauhat[i];
        out[8 + 2 + i] = x->tauhat_d[i];
        out[8 + 2 * 2 + i] = x->tau[i];
    }
    return 0;
}

static int exo2_ctrl_set_observer_f(void *c, const double *s)
{
    exo2_f32_controller *x = (exo2_f32_controller *)c;
    int i;
    for (i = 0; i < 8; i++)
        x->s[i] = (float)s[i];
    return 0;
}

/* The torque held since the last sample (the observers' u over the next one): a caller's law that applies
 * its own torque (exogen's state feedback, native/feedback.h) sets it after each step. */
static int exo2_ctrl_set_torque_f(void *c, const double *tau)
{
    exo2_f32_controller *x = (exo2_f32_controller *)c;
    int i;
    for (i = 0; i < 2; i++)
        x->tau[i] = (float)tau[i];
    return 0;
}

static const exo_block_fn blocks[18] = {
    exo2_lagrangian_M,
    exo2_lagrangian_c,
    exo2_lagrangian_G,
    exo2_lagrangian_J,
    exo2_lagrangian_foot,
    exo2_lagrangian_qddot,
    exo2_lagrangian_linearize,
    exo2_lagrangian_tau_d_jacobian,
    exo2_lagrangian_momentum_jacobian,
    exo2_paper_M,
    exo2_paper_c,
    exo2_paper_G,
    exo2_paper_J,
    exo2_paper_foot,
    exo2_paper_qddot,
    exo2_paper_linearize,
    exo2_paper_tau_d_jacobian,
    exo2_paper_momentum_jacobian,
};

static const int angles_0[2] = {0, 2};
static const int angles_1[4] = {0, 2, 4, 6};
static const exo_loop_entry loops[28] = {
    {exo2_passive_lagrangian, exo2_constants, 2, angles_0},
    {exo2_passive_lagrangian_x, exo2_constants, 2, angles_0},
    {exo2_passive_paper, exo2_constants, 2, angles_0},
    {exo2_passive_paper_x, exo2_constants, 2, angles_0},
    {exo2_driven_lagrangian, exo2_constants, 2, angles_0},
    {exo2_driven_lagrangian_x, exo2_constants, 2, angles_0},
    {exo2_driven_paper, exo2_constants, 2, angles_0},
    {exo2_driven_paper_x, exo2_constants, 2, angles_0},
    {exo2_nominal_lagrangian, exo2_constants, 2, angles_0},
    {exo2_nominal_lagrangian_x, exo2_constants, 2, angles_0},
    {exo2_nominal_paper, exo2_constants, 2, angles_0},
    {exo2_nominal_paper_x, exo2_constants, 2, angles_0},
    {exo2_do_full_state_lagrangian, exo2_constants, 2, angles_0},
    {exo2_do_full_state_lagrangian_x, exo2_constants, 2, angles_0},
    {exo2_do_full_state_paper, exo2_constants, 2, angles_0},
    {exo2_do_full_state_paper_x, exo2_constants, 2, angles_0},
    {exo2_hgo_do_lagrangian, exo2_constants, 4, angles_1},
    {exo2_hgo_do_lagrangian_x, exo2_constants, 4, angles_1},
    {exo2_hgo_do_paper, exo2_constants, 4, angles_1},
    {exo2_hgo_do_paper_x, exo2_constants, 4, angles_1},
    {exo2_do_full_state_momentum_lagrangian, exo2_constants, 2, angles_0},
    {exo2_do_full_state_momentum_lagrangian_x, exo2_constants, 2, angles_0},
    {exo2_do_full_state_momentum_paper, exo2_constants, 2, angles_0},
    {exo2_do_full_state_momentum_paper_x, exo2_constants, 2, angles_0},
    {exo2_hgo_do_momentum_lagrangian, exo2_constants, 4, angles_1},
    {exo2_hgo_do_momentum_lagrangian_x, exo2_constants, 4, angles_1},
    {exo2_hgo_do_momentum_paper, exo2_constants, 4, angles_1},
    {exo2_hgo_do_momentum_paper_x, exo2_constants, 4, angles_1},
};

static const exo_model_table table = {
    EXO_TABLE_ABI, "f7747f6bbeda918aca1e5e89ed6e43e09b183c5a69b6ad14f39465bc174edc5d", "exo2", 2, sizeof(exo2_params),
    18, blocks,
    28, loops,
    {{sizeof(exo2_controller_params), sizeof(exo2_controller), exo2_ctrl_params_d, exo2_ctrl_init_d,
      exo2_ctrl_reset_d, exo2_ctrl_step_d, exo2_ctrl_log_d, exo2_ctrl_set_observer_d,
      exo2_ctrl_set_torque_d},
     {sizeof(exo2_f32_controller_params), sizeof(exo2_f32_controller), exo2_ctrl_params_f,
      exo2_ctrl_init_f, exo2_ctrl_reset_f, exo2_ctrl_step_f, exo2_ctrl_log_f,
      exo2_ctrl_set_observer_f, exo2_ctrl_set_torque_f}},
};

const exo_model_table *exo_model_table_get(void)
{
    return &table;
}
