/* ${NS}: the controller's parameters from the values in controller_meta's order ("param_values"). */
static int ${NAME}_ctrl_params_${SUFFIX}(void *p, const double *values, int config, int method, int observer)
{
    ${NS}_controller_params *q = (${NS}_controller_params *)p;
    int i;
    if (config < 0 || config > 3 || method < 0 || method > 1 || observer < 0 || observer > 1)
        return -1;
    if (!(values[${TS}] > 0))
        return -1;
    for (i = 0; i < ${JOINTS}; i++) {
${ARRAYS}
    }
${SCALARS}
    q->config = config;
    q->method = method;
    q->observer = observer;
    return 0;
}

static int ${NAME}_ctrl_init_${SUFFIX}(void *c, const void *p, const double *q0)
{
    ${REAL} qf[${JOINTS}];
    int i;
    for (i = 0; i < ${JOINTS}; i++)
        qf[i] = (${REAL})q0[i];
    ${NS}_controller_init((${NS}_controller *)c, (const ${NS}_controller_params *)p, qf);
    return 0;
}

static int ${NAME}_ctrl_reset_${SUFFIX}(void *c, const void *p, const double *q)
{
    ${REAL} qf[${JOINTS}];
    int i;
    for (i = 0; i < ${JOINTS}; i++)
        qf[i] = (${REAL})q[i];
    ${NS}_controller_reset((${NS}_controller *)c, (const ${NS}_controller_params *)p, qf);
    return 0;
}

static int ${NAME}_ctrl_step_${SUFFIX}(void *c, const void *p, const double *q, const double *w, const double *qd,
                                 const double *qdd, const double *qddd, double *tau)
{
    ${REAL} qf[${JOINTS}], wf[${JOINTS}], r0[${JOINTS}], r1[${JOINTS}], r2[${JOINTS}], tf[${JOINTS}];
    int i, status;
    for (i = 0; i < ${JOINTS}; i++) {
        qf[i] = (${REAL})q[i];
        wf[i] = w != NULL ? (${REAL})w[i] : 0;
        r0[i] = (${REAL})qd[i];
        r1[i] = (${REAL})qdd[i];
        r2[i] = (${REAL})qddd[i];
    }
    status = (int)${NS}_controller_step((${NS}_controller *)c, (const ${NS}_controller_params *)p, qf,
                                        w != NULL ? wf : NULL, r0, r1, r2, tf);
    for (i = 0; i < ${JOINTS}; i++)
        tau[i] = tf[i];
    return status;
}

/* The log: s (${N_OBS}), then tauhat, tauhat_d and tau per joint. */
static int ${NAME}_ctrl_log_${SUFFIX}(const void *c, double *out)
{
    const ${NS}_controller *x = (const ${NS}_controller *)c;
    int i;
    for (i = 0; i < ${N_OBS}; i++)
        out[i] = x->s[i];
    for (i = 0; i < ${JOINTS}; i++) {
        out[${N_OBS} + i] = x->tauhat[i];
        out[${N_OBS} + ${JOINTS} + i] = x->tauhat_d[i];
        out[${N_OBS} + 2 * ${JOINTS} + i] = x->tau[i];
    }
    return 0;
}

static int ${NAME}_ctrl_set_observer_${SUFFIX}(void *c, const double *s)
{
    ${NS}_controller *x = (${NS}_controller *)c;
    int i;
    for (i = 0; i < ${N_OBS}; i++)
        x->s[i] = (${REAL})s[i];
    return 0;
}

/* The torque held since the last sample (the observers' u over the next one): a caller's law that applies
 * its own torque (exogen's state feedback, native/feedback.h) sets it after each step. */
static int ${NAME}_ctrl_set_torque_${SUFFIX}(void *c, const double *tau)
{
    ${NS}_controller *x = (${NS}_controller *)c;
    int i;
    for (i = 0; i < ${JOINTS}; i++)
        x->tau[i] = (${REAL})tau[i];
    return 0;
}
