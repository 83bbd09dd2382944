/* Model exo3 of exo3.toml: its kernel table (src/exogen/native/table.h), what the runtime reads of
 * the compiled model, and the embedded controller's shims on double arrays in both precisions.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`). Do not edit by hand.
 */
#include "table.h"
#include "exo3_kernels.h"
#include "exo3_controller.h"
#include "exo3_controller_f32.h"

/* exo3: the controller's parameters from the values in controller_meta's order ("param_values"). */
static int exo3_ctrl_params_d(void *p, const double *values, int config, int method, int observer)
{
    exo3_controller_params *q = (exo3_controller_params *)p;
    int i;
    if (config < 0 || config > 3 || method < 0 || method > 1 || observer < 0 || observer > 1)
        return -1;
    if (!(values[31] > 0))
        return -1;
    for (i = 0; i < 3; i++) {
        q->model.m[i] = values[0 + i];
        q->model.l[i] = values[3 + i];
        q->model.d[i] = values[6 + i];
        q->model.d_perp[i] = values[9 + i];
        q->model.I[i] = values[12 + i];
        q->kp[i] = values[16 + i];
        q->kd[i] = values[19 + i];
        q->alpha[i] = values[22 + i];
        q->theta[i] = values[25 + i];
        q->tau_max[i] = values[28 + i];
    }
    q->model.g = values[15];
    q->Ts = values[31];
    q->config = config;
    q->method = method;
    q->observer = observer;
    return 0;
}

static int exo3_ctrl_init_d(void *c, const void *p, const double *q0)
{
    double qf[3];
    int i;
    for (i = 0; i < 3; i++)
        qf[i] = (double)q0[i];
    exo3_controller_init((exo3_controller *)c, (const exo3_controller_params *)p, qf);
    return 0;
}

static int exo3_ctrl_reset_d(void *c, const void *p, const double *q)
{
    double qf[3];
    int i;
    for (i = 0; i < 3; i++)
        qf[i] = (double)q[i];
    exo3_controller_reset((exo3_controller *)c, (const exo3_controller_params *)p, qf);
    return 0;
}

static int exo3_ctrl_step_d(void *c, const void *p, const double *q, const double *w, const double *qd,
                                 const double *qdd, const double *qddd, double *tau)
{
    double qf[3], wf[3], r0[3], r1[3], r2[3], tf[3];
    int i, status;
    for (i = 0; i < 3; i++) {
        qf[i] = (double)q[i];
        wf[i] = w != NULL ? (double)w[i] : 0;
        r0[i] = (double)qd[i];
        r1[i] = (double)qdd[i];
        r2[i] = (double)qddd[i];
    }
    status = (int)exo3_controller_step((exo3_controller *)c, (const exo3_controller_params *)p, qf,
                                        w != NULL ? wf : NULL, r0, r1, r2, tf);
    for (i = 0; i < 3; i++)
        tau[i] = tf[i];
    return status;
}

/* The log: s (12), then tauhat, tauhat_d and tau per joint. */
static int exo3_ctrl_log_d(const void *c, double *out)
{
    const exo3_controller *x = (const exo3_controller *)c;
    int i;
    for (i = 0; i < 12; i++)
        out[i] = x->s[i];
    for (i = 0; i < 3; i++) {
        out[12 + i] = x->tauhat[i];
        out[12 + 3 + i] = x->tauhat_d[i];
        out[12 + 2 * 3 + i] = x->tau[i];
    }
    return 0;
}

static int exo3_ctrl_set_observer_d(void *c, const double *s)
{
    exo3_controller *x = (exo3_controller *)c;
    int i;
    for (i = 0; i < 12; i++)
        x->s[i] = (double)s[i];
    return 0;
}

/* The torque held since the last sample (the observers' u over the next one): a caller's law that applies
 * its own torque (exogen's state feedback, native/feedback.h) sets it after each step. */
static int exo3_ctrl_set_torque_d(void *c, const double *tau)
{
    exo3_controller *x = (exo3_controller *)c;
    int i;
    for (i = 0; i < 3; i++)
        x->tau[i] = (double)tau[i];
    return 0;
}

/* exo3_f32: the controller's parameters from the values in controller_meta's order ("param_values"). */
static int exo3_ctrl_params_f(void *p, const double *values, int config, int method, int observer)
{
    exo3_f32_controller_params *q = (exo3_f32_controller_params *)p;
    int i;
    if (config < 0 || config > 3 || method < 0 || method > 1 || observer < 0 || observer > 1)
        return -1;
    if (!(values[31] > 0))
        return -1;
    for (i = 0; i < 3; i++) {
        q->model.m[i] = (float)values[0 + i];
        q->model.l[i] = (float)values[3 + i];
        q->model.d[i] = (float)values[6 + i];
        q->model.d_perp[i] = (float)values[9 + i];
        q->model.I[i] = (float)values[12 + i];
        q->kp[i] = (float)values[16 + i];
        q->kd[i] = (float)values[19 + i];
        q->alpha[i] = (float)values[22 + i];
        q->theta[i] = (float)values[25 + i];
        q->tau_max[i] = (float)values[28 + i];
    }
    q->model.g = (float)values[15];
    q->Ts = (float)values[31];
    q->config = config;
    q->method = method;
    q->observer = observer;
    return 0;
}

static int exo3_ctrl_init_f(void *c, const void *p, const double *q0)
{
    float qf[3];
    int i;
    for (i = 0; i < 3; i++)
        qf[i] = (float)q0[i];
    exo3_f32_controller_init((exo3_f32_controller *)c, (const exo3_f32_controller_params *)p, qf);
    return 0;
}

static int exo3_ctrl_reset_f(void *c, const void *p, const double *q)
{
    float qf[3];
    int i;
    for (i = 0; i < 3; i++)
        qf[i] = (float)q[i];
    exo3_f32_controller_reset((exo3_f32_controller *)c, (const exo3_f32_controller_params *)p, qf);
    return 0;
}

static int exo3_ctrl_step_f(void *c, const void *p, const double *q, const double *w, const double *qd,
                                 const double *qdd, const double *qddd, double *tau)
{
    float qf[3], wf[3], r0[3], r1[3], r2[3], tf[3];
    int i, status;
    for (i = 0; i < 3; i++) {
        qf[i] = (float)q[i];
        wf[i] = w != NULL ? (float)w[i] : 0;
        r0[i] = (float)qd[i];
        r1[i] = (float)qdd[i];
        r2[i] = (float)qddd[i];
    }
    status = (int)exo3_f32_controller_step((exo3_f32_controller *)c, (const exo3_f32_controller_params *)p, qf,
                                        w != NULL ? wf : NULL, r0, r1, r2, tf);
    for (i = 0; i < 3; i++)
        tau[i] = tf[i];
    return status;
}

/* The log: s (12), then tauhat, tauhat_d and tau per joint. */
static int exo3_ctrl_log_f(const void *c, double *out)
{
    const exo3_f32_controller *x = (const exo3_f32_controller *)c;
    int i;
    for (i = 0; i < 12; i++)
        out[i] = x->s[i];
    for (i = 0; i < 3; i++) {
        out[12 + i] = x->tauhat[i];
        out[12 + 3 + i] = x->tauhat_d[i];
        out[12 + 2 * 3 + i] = x->tau[i];
    }
    return 0;
}

static int exo3_ctrl_set_observer_f(void *c, const double *s)
{
    exo3_f32_controller *x = (exo3_f32_controller *)c;
    int i;
    for (i = 0; i < 12; i++)
        x->s[i] = (float)s[i];
    return 0;
}

/* The torque held since the last sample (the observers' u over the next one): a caller's law that applies
 * its own torque (exogen's state feedback, native/feedback.h) sets it after each step. */
static int exo3_ctrl_set_torque_f(void *c, const double *tau)
{
    exo3_f32_controller *x = (exo3_f32_controller *)c;
    int i;
    for (i = 0; i < 3; i++)
        x->tau[i] = (float)tau[i];
    return 0;
}

static const exo_block_fn blocks[9] = {
    exo3_lagrangian_M,
    exo3_lagrangian_c,
    exo3_lagrangian_G,
    exo3_lagrangian_J,
    exo3_lagrangian_foot,
    exo3_lagrangian_qddot,
    exo3_lagrangian_linearize,
    exo3_lagrangian_tau_d_jacobian,
    exo3_lagrangian_momentum_jacobian,
};

static const int angles_0[3] = {0, 2, 4};
static const int angles_1[6] = {0, 2, 4, 6, 8, 10};
static const exo_loop_entry loops[14] = {
    {exo3_passive_lagrangian, exo3_constants, 3, angles_0},
    {exo3_passive_lagrangian_x, exo3_constants, 3, angles_0},
    {exo3_driven_lagrangian, exo3_constants, 3, angles_0},
    {exo3_driven_lagrangian_x, exo3_constants, 3, angles_0},
    {exo3_nominal_lagrangian, exo3_constants, 3, angles_0},
    {exo3_nominal_lagrangian_x, exo3_constants, 3, angles_0},
    {exo3_do_full_state_lagrangian, exo3_constants, 3, angles_0},
    {exo3_do_full_state_lagrangian_x, exo3_constants, 3, angles_0},
    {exo3_hgo_do_lagrangian, exo3_constants, 6, angles_1},
    {exo3_hgo_do_lagrangian_x, exo3_constants, 6, angles_1},
    {exo3_do_full_state_momentum_lagrangian, exo3_constants, 3, angles_0},
    {exo3_do_full_state_momentum_lagrangian_x, exo3_constants, 3, angles_0},
    {exo3_hgo_do_momentum_lagrangian, exo3_constants, 6, angles_1},
    {exo3_hgo_do_momentum_lagrangian_x, exo3_constants, 6, angles_1},
};

static const exo_model_table table = {
    EXO_TABLE_ABI, "e2ec6d5e71819f29b68ce2f2b861e61eceb6b1ace759c1e61ddeab163b60419c", "exo3", 3, sizeof(exo3_params),
    9, blocks,
    14, loops,
    {{sizeof(exo3_controller_params), sizeof(exo3_controller), exo3_ctrl_params_d, exo3_ctrl_init_d,
      exo3_ctrl_reset_d, exo3_ctrl_step_d, exo3_ctrl_log_d, exo3_ctrl_set_observer_d,
      exo3_ctrl_set_torque_d},
     {sizeof(exo3_f32_controller_params), sizeof(exo3_f32_controller), exo3_ctrl_params_f,
      exo3_ctrl_init_f, exo3_ctrl_reset_f, exo3_ctrl_step_f, exo3_ctrl_log_f,
      exo3_ctrl_set_observer_f, exo3_ctrl_set_torque_f}},
};

const exo_model_table *exo_model_table_get(void)
{
    return &table;
}
