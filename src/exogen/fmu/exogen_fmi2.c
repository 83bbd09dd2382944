/* exogen's FMI 2.0 Co-Simulation layer over the generated C (exogen.fmu writes exogen_fmu_config.h).
 *
 * One file for the three kinds of FMU: the closed loop (the driven plant, its interaction and load, and
 * the embedded controller sampled every n_sub steps: exo_advance with the exo_sampler hook, as
 * exogen.simulate runs controller.rate_hz), the controller alone (one NAME_controller_step per
 * communication step of 1/rate_hz) and the plant alone (RK4 steps of h per communication step, the
 * torque held). No globals, no printf: all state is in the instance (allocated with the callbacks'
 * allocateMemory) and every message goes through the callbacks' logger.
 *
 * Real value references: the parameter record (NAME_params, all doubles) first, then the FMU's own
 * numbers (h, Ts, the encoder resolution, initial states) and its inputs and outputs, one array.
 */
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "fmi2Functions.h"

#define EXO_KIND_CLOSED_LOOP 0
#define EXO_KIND_CONTROLLER 1
#define EXO_KIND_PLANT 2

#include "exogen_fmu_config.h"
/* the one shape this FMU's loop has: loop.h's steps with constant sizes */
#define EXO_SHAPES(X) X(EXO_N_STATE, EXO_N_ANGLES, EXO_J)
#include "loop.h"
#ifdef EXO_FEEDBACK
#include "feedback.h"                    /* a state-feedback closed loop (docs/state-feedback.md) */
#endif

#define EXO_HAS_PLANT (EXO_KIND != EXO_KIND_CONTROLLER)
#define EXO_HAS_CTRL (EXO_KIND != EXO_KIND_PLANT)
#if EXO_HAS_PLANT
/* the closed loops' constants (generated NAME_LOOP_CONSTANTS), the larger of the two kernels' */
#define EXO_N_CONSTS (EXO_LOOP_CONSTANTS > EXO_LOOP_X_CONSTANTS ? EXO_LOOP_CONSTANTS : EXO_LOOP_X_CONSTANTS)
#else
#define EXO_N_CONSTS 0
#endif
#define EXO_WORK (5 * EXO_N_STATE + EXO_N_OUT + 11 * EXO_J + EXO_N_CONSTS)

enum { ST_INSTANTIATED, ST_INIT, ST_STEP, ST_TERMINATED, ST_ERROR };

/* The most RK4 steps of h one fmi2DoStep may take (docs/guide.md): about a second of work; a longer
 * communication step is refused with fmi2Discard instead of blocking the master. */
#define EXO_MAX_DOSTEP_STEPS 1000000L

typedef struct {
    fmi2CallbackFunctions cb;
    char name[128];
    int state, logging, dirty;
    union {
        exo_params rec;                  /* the parameter record, as the kernels read it */
        double v[EXO_N_REALS];           /* every Real by value reference */
    } r;
    fmi2Boolean ref_inputs;              /* controller: the reference from the inputs q_d, qdot_d, qddot_d */
    double t_start, t_stop;
    int stop_defined;
    long k;                              /* plant steps (closed loop, plant) or samples (controller) */
    long n_sub;
    double x[EXO_N_STATE];
    double work[EXO_WORK];
    double trig[3 * 2 * EXO_N_ANGLES + 6 * EXO_J];
    exo_reference ref;                   /* the sine reference of the record (reference.h): amp, freq, offset */
#if EXO_HAS_PLANT
    exo_system sys;
    exo_delay delay;
#endif
#if EXO_HAS_CTRL
    exo_ctrl ctrl;
    exo_cparams cp;
    exo_sampler smp;
    double *noise;                       /* (rows, J) angle noise per sample (closed loop) */
    long noise_rows;
    int noise_fixed;                     /* 1: the [sensor] table of the resources; 0: zeros, grown on demand */
#endif
#ifdef EXO_FEEDBACK
    exo_feedback fb;                     /* the state-feedback law around ctrl, the sampler's step */
    exo_params fb_rec;                   /* the record with its plant set to the controller's model (M, c, G) */
#endif
} exo_fmu;

/* ---- messages ---- */

static void fmu_log(exo_fmu *m, fmi2Status status, const char *category, const char *fmt, ...)
{
    char buf[512], msg[1024];
    va_list ap;
    size_t n = 0;
    if (m == NULL || m->cb.logger == NULL || (status == fmi2OK && !m->logging))
        return;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    /* the text itself as the message (loggers that do not format see it whole), any % doubled */
    for (const char *s = buf; *s != '\0' && n + 2 < sizeof msg; ++s) {
        msg[n++] = *s;
        if (*s == '%')
            msg[n++] = '%';
    }
    msg[n] = '\0';
    m->cb.logger(m->cb.componentEnvironment, m->name, status, category, msg);
}

#define LOG_ERROR(m, ...) fmu_log((m), fmi2Error, "logStatusError", __VA_ARGS__)
#define FAIL(m, ...) (LOG_ERROR(m, __VA_ARGS__), fmi2Error)

static void fmu_free(exo_fmu *m, void *p)
{
    if (p != NULL)
        m->cb.freeMemory(p);
}

/* ---- the embedded controller (any precision) behind the loop's ctrl_step ABI ---- */

#if EXO_HAS_CTRL
static int fmu_ctrl_step(void *c, const void *p, const double *q, const double *w, const double *qd,
                         const double *qdd, const double *qddd, double *tau)
{
    exo_creal a[5][EXO_J], out[EXO_J];
    for (int i = 0; i < EXO_J; ++i) {
        a[0][i] = (exo_creal)q[i];
        a[1][i] = (exo_creal)(w != NULL ? w[i] : 0.0);
        a[2][i] = (exo_creal)qd[i];
        a[3][i] = (exo_creal)qdd[i];
        a[4][i] = (exo_creal)qddd[i];
    }
    const int status = (int)EXO_CTRL_STEP((exo_ctrl *)c, (const exo_cparams *)p, a[0], w != NULL ? a[1] : NULL,
                                          a[2], a[3], a[4], out);
    for (int i = 0; i < EXO_J; ++i)
        tau[i] = (double)out[i];
    return status;
}

/* The controller's parameters from the record (the controller's model, gains, limit) and Ts. */
static void fmu_fill_cparams(exo_cparams *c, const exo_params *p, double Ts)
{
    for (int i = 0; i < EXO_J; ++i) {
        c->model.m[i] = (exo_creal)p->ctrl.m[i];
        c->model.l[i] = (exo_creal)p->ctrl.l[i];
        c->model.d[i] = (exo_creal)p->ctrl.d[i];
        c->model.d_perp[i] = (exo_creal)p->ctrl.d_perp[i];
        c->model.I[i] = (exo_creal)p->ctrl.I[i];
        c->kp[i] = (exo_creal)p->kp[i];
        c->kd[i] = (exo_creal)p->kd[i];
        c->alpha[i] = (exo_creal)p->alpha[i];
        c->theta[i] = (exo_creal)p->theta[i];
        c->tau_max[i] = (exo_creal)p->tau_max[i];
    }
    c->model.g = (exo_creal)p->ctrl.g;
    c->Ts = (exo_creal)Ts;
    c->config = EXO_CONFIG;
    c->method = EXO_METHOD;
    c->observer = EXO_OBSERVER;
}

/* Start the observers as exogen.sim.sampled.Sampling: xhat(0), z = -alpha what(0) (tauhat(0) = 0), eta = 0. */
static void fmu_ctrl_start(exo_fmu *m)
{
    const double *xhat = m->r.v + EXO_VR_XHAT0;
    exo_creal q0[EXO_J];
    for (int i = 0; i < EXO_J; ++i)
        q0[i] = (exo_creal)xhat[2 * i];
    fmu_fill_cparams(&m->cp, &m->r.rec, m->r.v[EXO_VR_TS]);
    EXO_CTRL_INIT(&m->ctrl, &m->cp, q0);
    for (int i = 0; i < 2 * EXO_J; ++i)
        m->ctrl.s[i] = (exo_creal)xhat[i];
    for (int i = 0; i < EXO_J; ++i) {
        m->ctrl.s[2 * EXO_J + i] = (exo_creal)(-m->r.rec.alpha[i] * xhat[2 * i + 1]);
        m->ctrl.s[3 * EXO_J + i] = 0;
    }
}
#endif

#ifdef EXO_FEEDBACK
/* The controller's log for the state-feedback law (native/feedback.h), in the shims' order: s, tauhat,
 * tauhat_d, tau. */
static int fmu_ctrl_log(const void *c, double *out)
{
    const exo_ctrl *x = (const exo_ctrl *)c;
    for (int i = 0; i < 4 * EXO_J; ++i)
        out[i] = (double)x->s[i];
    for (int i = 0; i < EXO_J; ++i) {
        out[4 * EXO_J + i] = (double)x->tauhat[i];
        out[5 * EXO_J + i] = (double)x->tauhat_d[i];
        out[6 * EXO_J + i] = (double)x->tau[i];
    }
    return 0;
}

/* The torque the observers integrate over the next sample: the one the law applied. */
static int fmu_ctrl_torque(void *c, const double *tau)
{
    exo_ctrl *x = (exo_ctrl *)c;
    for (int i = 0; i < EXO_J; ++i)
        x->tau[i] = (exo_creal)tau[i];
    return 0;
}

/* The law: K, x_eq, u_eq compiled in (exogen.fmu), tau_max and the controller's model from the record. */
static void fmu_feedback_fill(exo_fmu *m)
{
    exo_feedback *f = &m->fb;
    const double K[2 * EXO_J * EXO_J] = EXO_FB_K, x_eq[2 * EXO_J] = EXO_FB_X_EQ, u_eq[EXO_J] = EXO_FB_U_EQ;
    f->joints = EXO_J;
    f->source = EXO_FB_SOURCE;
    f->track = EXO_FB_TRACK;
    f->do_ff = EXO_FB_DO_FF;
    for (int i = 0; i < 2 * EXO_J * EXO_J; ++i)
        f->K[i] = K[i];
    for (int i = 0; i < EXO_J; ++i) {
        f->x_eq[2 * i] = x_eq[2 * i];
        f->x_eq[2 * i + 1] = x_eq[2 * i + 1];
        f->u_eq[i] = u_eq[i];
        f->tau_max[i] = m->r.rec.tau_max[i];
    }
    m->fb_rec = m->r.rec;
    m->fb_rec.plant = m->r.rec.ctrl;
    f->M = EXO_FB_M;
    f->c = EXO_FB_C;
    f->G = EXO_FB_G;
    f->record = &m->fb_rec;
    f->inner = &m->ctrl;
    f->inner_p = &m->cp;
    f->inner_step = fmu_ctrl_step;
    f->inner_log = fmu_ctrl_log;
    f->inner_torque = fmu_ctrl_torque;
}
#endif

/* ---- parameters ---- */

static int fmu_bad_links(const double *m, const double *l, const double *d, const double *d_perp, const double *I,
                         double g)
{
    for (int i = 0; i < EXO_J; ++i)
        if (!(m[i] > 0 && l[i] > 0 && I[i] > 0 && isfinite(m[i] + l[i] + I[i]) && isfinite(d[i])
              && isfinite(d_perp[i])))
            return 1;
    return !(g > 0 && isfinite(g));
}

/* The parameters' checks (m, l, I, g positive, d and d_perp finite, gains positive, tau_max > 0); 0 if fine. */
static int fmu_check_params(exo_fmu *m)
{
    const exo_params *p = &m->r.rec;
#if EXO_HAS_PLANT
    if (fmu_bad_links(p->plant.m, p->plant.l, p->plant.d, p->plant.d_perp, p->plant.I, p->plant.g))
        return LOG_ERROR(m, "plant link parameters: m, l, I and g must be finite and > 0, d and d_perp finite"), 1;
#endif
#if EXO_HAS_CTRL
    if (fmu_bad_links(p->ctrl.m, p->ctrl.l, p->ctrl.d, p->ctrl.d_perp, p->ctrl.I, p->ctrl.g))
        return LOG_ERROR(m, "controller link parameters: m, l, I and g must be finite and > 0, d and d_perp "
                            "finite"), 1;
    for (int i = 0; i < EXO_J; ++i)
        if (!(p->kp[i] > 0 && p->kd[i] > 0 && p->alpha[i] > 0 && p->theta[i] > 0 && p->tau_max[i] > 0)
            || !isfinite(p->kp[i] + p->kd[i] + p->alpha[i] + p->theta[i]))
            return LOG_ERROR(m, "joint %d: kp, kd, alpha, theta must be finite and > 0, tau_max > 0", i + 1), 1;
    if (!(m->r.v[EXO_VR_QUANTIZATION] >= 0))
        return LOG_ERROR(m, "quantization must be >= 0 rad"), 1;
#endif
    (void)p;
    return 0;
}

#if EXO_HAS_PLANT
/* The extended closed loop when the record has friction or a finite actuator limit (exogen.scenario.params.extended),
 * and its constants. */
static void fmu_kernel(exo_system *s, const exo_params *p)
{
    int ext = 0;
    for (int i = 0; i < EXO_J; ++i)
        ext |= p->friction_b[i] != 0 || p->friction_fc[i] != 0 || isfinite(p->tau_max[i]);
    s->f = ext ? EXO_LOOP_X : EXO_LOOP;
    s->consts = ext ? EXO_LOOP_X_CONSTS_FN : EXO_LOOP_CONSTS_FN;
    s->n_consts = s->consts(NULL, NULL);
}
#endif

/* Tunable parameters set while stepping take effect here, before the next step. */
static int fmu_apply(exo_fmu *m)
{
    if (!m->dirty)
        return 0;
    if (fmu_check_params(m))
        return 1;
#if EXO_HAS_PLANT
    fmu_kernel(&m->sys, &m->r.rec);
    exo_trig_start(&m->sys, m->k, m->x, m->trig, m->work);
#endif
#if EXO_HAS_CTRL
    fmu_fill_cparams(&m->cp, &m->r.rec, m->r.v[EXO_VR_TS]);
    m->smp.quantum = m->r.v[EXO_VR_QUANTIZATION];
#endif
#ifdef EXO_FEEDBACK
    fmu_feedback_fill(m);
#endif
    m->dirty = 0;
    return 0;
}

/* A whole number of `unit` in `span` (relative tolerance 1e-6 of a unit), or -1. */
static long fmu_count(double span, double unit)
{
    const double n = floor(span / unit + 0.5);
    if (!(unit > 0) || !(fabs(n) <= 4e15) || fabs(span - n * unit) > 1e-6 * unit)
        return -1;                       /* also what no long holds: the cast below is defined */
    return (long)n;
}

/* ---- the plant: the driven closed loop (torque held in the state), as exogen.simulate sets it up ---- */

#if EXO_HAS_PLANT
/* The exact-delay ring (interaction.delay = "exact"), every row x(start): the history before the start. */
static int fmu_delay_start(exo_fmu *m)
{
    exo_delay *d = &m->delay;
    const double *r = &m->r.rec.r[0][0];
    double rmax = 0.0;
    for (int i = 0; i < 2 * EXO_J; ++i)
        rmax = r[i] > rmax ? r[i] : rmax;
    if (!(rmax < 1e6 * m->sys.h))
        return LOG_ERROR(m, "exact delays: r must be finite and at most 1e6 h"), 1;
    fmu_free(m, d->q);
    fmu_free(m, d->w);
    d->joints = EXO_J;
    d->size = (long)(rmax / m->sys.h) + 3;
    d->q = m->cb.allocateMemory((size_t)(d->size * EXO_J), sizeof(double));
    d->w = m->cb.allocateMemory((size_t)(d->size * EXO_J), sizeof(double));
    if (d->q == NULL || d->w == NULL)
        return LOG_ERROR(m, "out of memory for the delay history (%ld rows)", d->size), 1;
    d->r = r;
    for (long row = 0; row < d->size; ++row)
        for (int i = 0; i < EXO_J; ++i) {
            d->q[row * EXO_J + i] = m->x[2 * i];
            d->w[row * EXO_J + i] = m->x[2 * i + 1];
        }
    for (int i = 0; i < EXO_J; ++i)
        d->q0[i] = m->x[2 * i];
    m->sys.delay = d;
    return 0;
}

/* The system of the run loop, the state x(start) with no torque held, the reference at the start. */
static int fmu_plant_start(exo_fmu *m)
{
    exo_system *s = &m->sys;
    const double h = m->r.v[EXO_VR_H];
    fmu_kernel(s, &m->r.rec);
    s->ref = &m->ref;
    s->p = &m->r.rec;
    s->n = EXO_N_STATE;
    s->n_out = EXO_N_OUT;
    s->n_angles = EXO_N_ANGLES;
    const int angles[EXO_N_ANGLES] = EXO_ANGLES;
    memcpy(s->angles, angles, sizeof angles);
    s->h = h;
    s->delay = NULL;
    if (!(h > 0) || !isfinite(h))
        return LOG_ERROR(m, "h must be > 0, got %g", h), 1;
    s->k_on = (long)floor(m->r.rec.t_on / h + 0.5);
    m->k = fmu_count(m->t_start, h);
    if (m->k < 0)
        return LOG_ERROR(m, "start time %g s: must be >= 0 and a whole number of steps h = %g s", m->t_start, h), 1;
    memset(m->x, 0, sizeof m->x);
    memcpy(m->x, m->r.v + EXO_VR_X0, 2 * EXO_J * sizeof(double));
    if (EXO_EXACT_DELAY && fmu_delay_start(m))
        return 1;
    exo_trig_start(s, m->k, m->x, m->trig, m->work);
    return 0;
}

/* The outputs q, qdot of the state; tau, tau_d of the recorded outputs (closed loop). */
static void fmu_plant_outputs(exo_fmu *m, int recorded)
{
    const int tau[EXO_J] = EXO_OUT_TAU, tau_d[EXO_J] = EXO_OUT_TAUD;
    for (int i = 0; i < EXO_J; ++i) {
        m->r.v[EXO_VR_Q + i] = m->x[2 * i];
        m->r.v[EXO_VR_QDOT + i] = m->x[2 * i + 1];
        if (recorded) {
            m->r.v[EXO_VR_TAU + i] = m->work[EXO_N_STATE + tau[i]];
            m->r.v[EXO_VR_TAU_D + i] = m->work[EXO_N_STATE + tau_d[i]];
        }
    }
}

static fmi2Status fmu_diverged(exo_fmu *m, long k)
{
    m->state = ST_ERROR;
    return FAIL(m, "the state is not finite after the step from t = %.17g s", (double)(-k - 1) * m->sys.h);
}
#endif

#if EXO_KIND == EXO_KIND_PLANT
/* One communication step of the plant: the input torque held over `steps` RK4 steps of h. */
static fmi2Status fmu_plant_step(exo_fmu *m, long steps)
{
    for (int i = 0; i < EXO_J; ++i)
        m->x[EXO_U_INDEX + i] = m->r.v[EXO_VR_TAU + i];
    const long k = exo_advance(&m->sys, m->x, m->k, m->k + steps, LONG_MAX, NULL, NULL, NULL, m->work, m->trig);
    if (k < 0)
        return fmu_diverged(m, k);
    m->k = k;
    fmu_plant_outputs(m, 0);
    return fmi2OK;
}
#endif

/* ---- the closed loop: exo_advance with the sampler, as exogen.simulate for controller.rate_hz ---- */

#if EXO_KIND == EXO_KIND_CLOSED_LOOP
/* Noise rows for every sample up to step k_end: the [sensor] table, or zeros grown on demand. */
static int fmu_noise_rows(exo_fmu *m, long k_end)
{
    const long need = k_end / m->n_sub + 1;
    if (need <= m->noise_rows)
        return 0;
    if (m->noise_fixed)
        return LOG_ERROR(m, "the [sensor] noise table ends at sample %ld (t = %g s, the scenario's duration)",
                    m->noise_rows - 1, (double)((m->noise_rows - 1) * m->n_sub) * m->sys.h), 1;
    long rows = 2 * m->noise_rows > need ? 2 * m->noise_rows : need;
    rows = rows < 1024 ? 1024 : rows;
    double *table = m->cb.allocateMemory((size_t)rows * EXO_J, sizeof(double));
    if (table == NULL)
        return LOG_ERROR(m, "out of memory for %ld samples", rows), 1;
    fmu_free(m, m->noise);
    m->noise = table;
    m->noise_rows = rows;
    m->smp.noise = table;
    return 0;
}

/* At step k: the controller's sample when one is due, the history, the outputs of the state. */
static void fmu_closed_at(exo_fmu *m)
{
    if (m->k % m->n_sub == 0)
        exo_sample(&m->smp, m->k, m->sys.h, m->x);
    if (m->sys.delay != NULL)
        exo_remember(m->sys.delay, m->k, m->x);
    exo_record_outputs(&m->sys, m->k, m->x, m->work, m->trig);
    fmu_plant_outputs(m, 1);
}

static int fmu_closed_start(exo_fmu *m)
{
    exo_sampler *smp = &m->smp;
    m->n_sub = fmu_count(m->r.v[EXO_VR_TS], m->sys.h);
    if (m->n_sub < 1)
        return LOG_ERROR(m, "Ts = %g s is not a whole number of steps h = %g s", m->r.v[EXO_VR_TS], m->sys.h), 1;
    fmu_ctrl_start(m);
    smp->n_sub = m->n_sub;
    smp->joints = EXO_J;
    smp->u_index = EXO_U_INDEX;
    smp->ctrl = &m->ctrl;
    smp->cparams = &m->cp;
    smp->step = fmu_ctrl_step;
#ifdef EXO_FEEDBACK
    fmu_feedback_fill(m);
    for (int i = 0; i < EXO_J; ++i)
        m->fb.tau[i] = 0.0;
    smp->ctrl = &m->fb;
    smp->cparams = NULL;
    smp->step = exo_feedback_step;
#endif
    smp->log = NULL;
    smp->noise = m->noise;
    smp->quantum = m->r.v[EXO_VR_QUANTIZATION];
    smp->ref = &m->ref;
    smp->status = 0;
    smp->faults = 0;
    if (fmu_noise_rows(m, m->k))
        return 1;
    fmu_closed_at(m);
    return 0;
}

/* One communication step: step k (its sample taken), exo_advance over the rest, then the next point. */
static fmi2Status fmu_closed_step(exo_fmu *m, long steps)
{
    const long k_end = m->k + steps;
    if (fmu_noise_rows(m, k_end))
        return fmi2Error;
    long k = -(m->k + 1);
    if (exo_rk4_step(&m->sys, m->k, m->x, m->work, m->trig, NULL))
        k = exo_advance(&m->sys, m->x, m->k + 1, k_end, LONG_MAX, NULL, NULL, &m->smp, m->work, m->trig);
    if (k < 0)
        return fmu_diverged(m, k);
    m->k = k_end;
    fmu_closed_at(m);
    return fmi2OK;
}
#endif

/* ---- the controller alone: one sample per communication step of Ts ---- */

#if EXO_KIND == EXO_KIND_CONTROLLER
/* The sample at t = k Ts: the measured q (quantized as exo_sample), the reference, the torque out. */
static fmi2Status fmu_ctrl_sample(exo_fmu *m)
{
    double q[EXO_J], qd[3 * EXO_J], tau[EXO_J];
    const double t = (double)m->k * m->r.v[EXO_VR_TS], quantum = m->r.v[EXO_VR_QUANTIZATION];
    for (int i = 0; i < EXO_J; ++i) {
        q[i] = m->r.v[EXO_VR_Q + i];
        if (quantum > 0)
            q[i] = quantum * floor(q[i] / quantum + 0.5);
        if (m->ref_inputs) {
            qd[i] = m->r.v[EXO_VR_Q_D + i];
            qd[EXO_J + i] = m->r.v[EXO_VR_QDOT_D + i];
            qd[2 * EXO_J + i] = m->r.v[EXO_VR_QDDOT_D + i];
        }
    }
    if (!m->ref_inputs)
        exo_reference_eval(&m->ref, t, qd);
    const int status = fmu_ctrl_step(&m->ctrl, &m->cp, q, m->r.v + EXO_VR_QDOT, qd, qd + EXO_J, qd + 2 * EXO_J, tau);
    for (int i = 0; i < EXO_J; ++i)
        m->r.v[EXO_VR_TAU + i] = tau[i];
    m->k += 1;
    if (status >= 2) {
        fmu_log(m, fmi2Warning, "logStatusWarning", "sample at t = %g s: %s, the last torque held", t,
                status == 2 ? "a measurement is not finite" : "the observer update is not finite");
        return fmi2Warning;
    }
    return fmi2OK;
}

static int fmu_controller_start(exo_fmu *m)
{
    const double Ts = m->r.v[EXO_VR_TS];
    m->k = fmu_count(m->t_start, Ts);
    if (!(Ts > 0) || m->k < 0)
        return LOG_ERROR(m, "start time %g s: must be >= 0 and a whole number of samples Ts = %g s", m->t_start, Ts), 1;
    fmu_ctrl_start(m);
    for (int i = 0; i < EXO_J; ++i)
        m->r.v[EXO_VR_TAU + i] = 0.0;
    return 0;
}
#endif

/* ---- the [sensor] noise table of the resources (resources/noise.bin: (rows, J) doubles, this byte order) ---- */

#if EXO_KIND == EXO_KIND_CLOSED_LOOP && EXO_NOISE_ROWS > 0
static int fmu_hex(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    return c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
}

/* The file path of a file: URI (file:///dir, file:/dir, file://localhost/dir; %XX decoded) + "/noise.bin". */
static int fmu_resource_path(const char *uri, char *path, size_t size)
{
    size_t n = 0;
    if (uri == NULL || strncmp(uri, "file:", 5) != 0)
        return -1;
    const char *s = uri + 5;
    if (strncmp(s, "//localhost/", 12) == 0)
        s += 11;
    else if (strncmp(s, "///", 3) == 0)
        s += 2;
    for (; *s != '\0' && n + 16 < size; ++s) {
        if (*s == '%' && fmu_hex(s[1]) >= 0 && fmu_hex(s[2]) >= 0) {
            path[n++] = (char)(16 * fmu_hex(s[1]) + fmu_hex(s[2]));
            s += 2;
        } else {
            path[n++] = *s;
        }
    }
    if (*s != '\0')
        return -1;
    while (n > 0 && path[n - 1] == '/')
        n -= 1;
    memcpy(path + n, "/noise.bin", 11);
    return 0;
}

static int fmu_load_noise(exo_fmu *m, const char *uri)
{
    char path[4096];
    if (fmu_resource_path(uri, path, sizeof path) != 0)
        return LOG_ERROR(m, "fmuResourceLocation %s: expected a file: URI", uri ? uri : "(null)"), 1;
    FILE *f = fopen(path, "rb");
    if (f == NULL)
        return LOG_ERROR(m, "cannot open the [sensor] noise table %s", path), 1;
    m->noise = m->cb.allocateMemory((size_t)EXO_NOISE_ROWS * EXO_J, sizeof(double));
    const size_t got = m->noise == NULL ? 0 : fread(m->noise, sizeof(double), (size_t)EXO_NOISE_ROWS * EXO_J, f);
    fclose(f);
    if (got != (size_t)EXO_NOISE_ROWS * EXO_J)
        return LOG_ERROR(m, "%s: expected %ld rows of %d noise values", path, (long)EXO_NOISE_ROWS, EXO_J), 1;
    m->noise_rows = EXO_NOISE_ROWS;
    m->noise_fixed = 1;
    return 0;
}
#endif

/* ---- the FMI 2.0 interface ---- */

static void fmu_defaults(exo_fmu *m)
{
    const double start[EXO_N_REALS] = EXO_START;
    memcpy(m->r.v, start, sizeof start);
    m->ref_inputs = fmi2False;
    m->t_start = 0.0;
    m->t_stop = 0.0;
    m->stop_defined = 0;
    m->k = 0;
    m->n_sub = 1;
    m->dirty = 0;
    m->state = ST_INSTANTIATED;
}

const char *fmi2GetTypesPlatform(void)
{
    return fmi2TypesPlatform;
}

const char *fmi2GetVersion(void)
{
    return fmi2Version;
}

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[])
{
    exo_fmu *m = c;
    (void)nCategories;
    (void)categories;
    if (m == NULL)
        return fmi2Error;
    m->logging = loggingOn != fmi2False;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String resources,
                              const fmi2CallbackFunctions *cb, fmi2Boolean visible, fmi2Boolean loggingOn)
{
    (void)visible;
    (void)resources;
    if (cb == NULL || cb->allocateMemory == NULL || cb->freeMemory == NULL)
        return NULL;
    const char *problem = type != fmi2CoSimulation ? "this FMU is for Co-Simulation only"
                          : guid == NULL || strcmp(guid, EXO_GUID) != 0 ? "the GUID is not this FMU's" : NULL;
    if (problem != NULL) {
        if (cb->logger != NULL)
            cb->logger(cb->componentEnvironment, name, fmi2Error, "logStatusError", problem);
        return NULL;
    }
    exo_fmu *m = cb->allocateMemory(1, sizeof(exo_fmu));
    if (m == NULL)
        return NULL;
    memset(m, 0, sizeof *m);             /* allocateMemory is calloc's, but a host's may not clear */
    m->ref.kind = EXO_REF_SINE;          /* the FMUs take the sine reference only (exogen.fmu.check) */
    m->ref.joints = EXO_J;
    m->ref.amp = m->r.rec.ref_amp;
    m->ref.freq = m->r.rec.ref_freq;
    m->ref.offset = m->r.rec.ref_offset;
    memcpy((void *)&m->cb, cb, sizeof m->cb);
    snprintf(m->name, sizeof m->name, "%s", name != NULL ? name : EXO_MODEL_IDENTIFIER);
    m->logging = loggingOn != fmi2False;
    fmu_defaults(m);
#if EXO_KIND == EXO_KIND_CLOSED_LOOP && EXO_NOISE_ROWS > 0
    if (fmu_load_noise(m, resources)) {
        fmi2FreeInstance(m);
        return NULL;
    }
#endif
    return m;
}

void fmi2FreeInstance(fmi2Component c)
{
    exo_fmu *m = c;
    if (m == NULL)
        return;
#if EXO_HAS_PLANT
    fmu_free(m, m->delay.q);
    fmu_free(m, m->delay.w);
#endif
#if EXO_HAS_CTRL
    fmu_free(m, m->noise);
#endif
    m->cb.freeMemory(m);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    exo_fmu *m = c;
    (void)toleranceDefined;
    (void)tolerance;
    if (m == NULL)
        return fmi2Error;
    if (m->state != ST_INSTANTIATED)
        return FAIL(m, "fmi2SetupExperiment: only after fmi2Instantiate or fmi2Reset");
    if (!isfinite(startTime) || startTime < 0)
        return FAIL(m, "start time %g s: must be finite and >= 0", startTime);
    m->t_start = startTime;
    m->stop_defined = stopTimeDefined != fmi2False;
    m->t_stop = stopTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    exo_fmu *m = c;
    if (m == NULL)
        return fmi2Error;
    if (m->state != ST_INSTANTIATED)
        return FAIL(m, "fmi2EnterInitializationMode: only once, after fmi2SetupExperiment");
    m->state = ST_INIT;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    exo_fmu *m = c;
    int bad;
    if (m == NULL)
        return fmi2Error;
    if (m->state != ST_INIT)
        return FAIL(m, "fmi2ExitInitializationMode: only in initialization mode");
    if (fmu_check_params(m))
        return fmi2Error;
#if EXO_KIND == EXO_KIND_CLOSED_LOOP
    bad = fmu_plant_start(m) || fmu_closed_start(m);
#elif EXO_KIND == EXO_KIND_CONTROLLER
    bad = fmu_controller_start(m);
#else
    bad = fmu_plant_start(m);
    fmu_plant_outputs(m, 0);
#endif
    if (bad)
        return fmi2Error;
    m->dirty = 0;
    m->state = ST_STEP;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c)
{
    exo_fmu *m = c;
    if (m == NULL)
        return fmi2Error;
    m->state = ST_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c)
{
    exo_fmu *m = c;
    if (m == NULL)
        return fmi2Error;
    fmu_defaults(m);
    return fmi2OK;
}

/* Can value reference vr be read (get: 1) or written (get: 0) now? Logs why not. */
static int fmu_access(exo_fmu *m, fmi2ValueReference vr, int get)
{
    const char *causality = EXO_CAUSALITY;
    const char kind = vr < EXO_N_REALS ? causality[vr] : 'x';
    if (kind == 'x')
        return LOG_ERROR(m, "no Real variable has value reference %u", (unsigned)vr), 0;
    if (get)
        return 1;
    if (m->state == ST_ERROR || m->state == ST_TERMINATED)
        return LOG_ERROR(m, "fmi2SetReal: the instance is terminated or in error"), 0;
    if (kind == 'o')
        return LOG_ERROR(m, "value reference %u is an output: it cannot be set", (unsigned)vr), 0;
    if (kind == 'f' && m->state == ST_STEP)
        return LOG_ERROR(m, "value reference %u is a fixed parameter: set it before fmi2ExitInitializationMode",
                    (unsigned)vr), 0;
    return 1;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    exo_fmu *m = c;
    if (m == NULL || (nvr > 0 && (vr == NULL || value == NULL)))
        return FAIL(m, "fmi2GetReal: NULL arguments");
    for (size_t i = 0; i < nvr; ++i) {
        if (!fmu_access(m, vr[i], 1))
            return fmi2Error;
        value[i] = m->r.v[vr[i]];
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[])
{
    exo_fmu *m = c;
    const char *causality = EXO_CAUSALITY;
    if (m == NULL || (nvr > 0 && (vr == NULL || value == NULL)))
        return FAIL(m, "fmi2SetReal: NULL arguments");
    for (size_t i = 0; i < nvr; ++i) {
        if (!fmu_access(m, vr[i], 0))
            return fmi2Error;
        m->r.v[vr[i]] = value[i];
        if (causality[vr[i]] == 't')
            m->dirty = 1;
    }
    return fmi2OK;
}

/* The one Boolean: the controller's reference_inputs (value reference 0), a fixed parameter. */
static fmi2Status fmu_boolean(exo_fmu *m, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean *value, int get)
{
    if (m == NULL || (nvr > 0 && (vr == NULL || value == NULL)))
        return FAIL(m, "fmi2Get/SetBoolean: NULL arguments");
    for (size_t i = 0; i < nvr; ++i) {
        if (EXO_KIND != EXO_KIND_CONTROLLER || vr[i] != 0)
            return FAIL(m, "no Boolean variable has value reference %u", (unsigned)vr[i]);
        if (get) {
            value[i] = m->ref_inputs;
        } else if (m->state != ST_INSTANTIATED && m->state != ST_INIT) {
            return FAIL(m, "reference_inputs is a fixed parameter: set it before fmi2ExitInitializationMode");
        } else {
            m->ref_inputs = value[i] != fmi2False;
        }
    }
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[])
{
    return fmu_boolean(c, vr, nvr, value, 1);
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[])
{
    return fmu_boolean(c, vr, nvr, (fmi2Boolean *)value, 0);
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[])
{
    (void)vr;
    (void)value;
    return nvr == 0 ? fmi2OK : FAIL((exo_fmu *)c, "this FMU has no Integer variables");
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[])
{
    (void)vr;
    (void)value;
    return nvr == 0 ? fmi2OK : FAIL((exo_fmu *)c, "this FMU has no Integer variables");
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[])
{
    (void)vr;
    (void)value;
    return nvr == 0 ? fmi2OK : FAIL((exo_fmu *)c, "this FMU has no String variables");
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[])
{
    (void)vr;
    (void)value;
    return nvr == 0 ? fmi2OK : FAIL((exo_fmu *)c, "this FMU has no String variables");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real H, fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    exo_fmu *m = c;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (m == NULL)
        return fmi2Error;
    if (m->state != ST_STEP)
        return FAIL(m, "fmi2DoStep: only after fmi2ExitInitializationMode (and not after an error)");
    if (fmu_apply(m))
        return fmi2Error;
#if EXO_KIND == EXO_KIND_CONTROLLER
    const double unit = m->r.v[EXO_VR_TS];
    const char *what = "the sample period Ts";
    const long steps = fmu_count(H, unit) == 1 ? 1 : -1;
#else
    const double unit = m->sys.h;
    const char *what = "a whole number of steps h";
    const long steps = fmu_count(H, unit);
#endif
    if (H > (double)EXO_MAX_DOSTEP_STEPS * unit) {
        /* refused before any work, the state as it was: the master may retry with shorter steps */
        fmu_log(m, fmi2Discard, "logStatusDiscard", "fmi2DoStep: communication step %.17g s is above the bound "
                "of %ld steps of %.17g s (%.17g s) per call; take shorter communication steps", H,
                (long)EXO_MAX_DOSTEP_STEPS, unit, (double)EXO_MAX_DOSTEP_STEPS * unit);
        return fmi2Discard;
    }
    if (steps < 1)
        return FAIL(m, "fmi2DoStep: communication step %.17g s: must be %s = %.17g s", H, what, unit);
    if (!(fabs(t - (double)m->k * unit) <= 1e-6 * unit))
        return FAIL(m, "fmi2DoStep: current time %.17g s: the FMU is at t = %.17g s", t, (double)m->k * unit);
    if (m->stop_defined && t + H > m->t_stop + 1e-6 * unit)
        return FAIL(m, "fmi2DoStep: t + step = %.17g s is past the stop time %.17g s", t + H, m->t_stop);
#if EXO_KIND == EXO_KIND_CONTROLLER
    return fmu_ctrl_sample(m);
#elif EXO_KIND == EXO_KIND_CLOSED_LOOP
    return fmu_closed_step(m, steps);
#else
    return fmu_plant_step(m, steps);
#endif
}

/* ---- not supported (the capability flags of modelDescription.xml say so) ---- */

#define EXO_UNSUPPORTED(c, what) FAIL((exo_fmu *)(c), "%s is not supported by this FMU", what)

fmi2Status fmi2CancelStep(fmi2Component c)
{
    return EXO_UNSUPPORTED(c, "fmi2CancelStep (doStep never runs asynchronously)");
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s)
{
    (void)s;
    return EXO_UNSUPPORTED(c, "fmi2GetFMUstate");
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s)
{
    (void)s;
    return EXO_UNSUPPORTED(c, "fmi2SetFMUstate");
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s)
{
    (void)s;
    return EXO_UNSUPPORTED(c, "fmi2FreeFMUstate");
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *size)
{
    (void)s;
    (void)size;
    return EXO_UNSUPPORTED(c, "fmi2SerializedFMUstateSize");
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte bytes[], size_t size)
{
    (void)s;
    (void)bytes;
    (void)size;
    return EXO_UNSUPPORTED(c, "fmi2SerializeFMUstate");
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate *s)
{
    (void)s;
    (void)bytes;
    (void)size;
    return EXO_UNSUPPORTED(c, "fmi2DeSerializeFMUstate");
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vu[], size_t nu,
                                        const fmi2ValueReference vk[], size_t nk, const fmi2Real dvk[],
                                        fmi2Real dvu[])
{
    (void)vu, (void)nu, (void)vk, (void)nk, (void)dvk, (void)dvu;
    return EXO_UNSUPPORTED(c, "fmi2GetDirectionalDerivative");
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    (void)vr, (void)nvr, (void)order, (void)value;
    return EXO_UNSUPPORTED(c, "fmi2SetRealInputDerivatives (inputs are held over a step)");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[])
{
    (void)vr, (void)nvr, (void)order, (void)value;
    return EXO_UNSUPPORTED(c, "fmi2GetRealOutputDerivatives");
}

static fmi2Status fmu_no_status(fmi2Component c)
{
    return FAIL((exo_fmu *)c, "fmi2Get*Status: no asynchronous steps; only fmi2LastSuccessfulTime and "
                              "fmi2Terminated, while stepping");
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value)
{
    (void)s, (void)value;
    return fmu_no_status(c);
}

/* After fmi2Discard (a step above EXO_MAX_DOSTEP_STEPS): the last time reached, which the refused step left. */
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value)
{
    exo_fmu *m = c;
    if (m == NULL || s != fmi2LastSuccessfulTime || value == NULL || m->state != ST_STEP)
        return fmu_no_status(c);
#if EXO_KIND == EXO_KIND_CONTROLLER
    *value = (double)m->k * m->r.v[EXO_VR_TS];
#else
    *value = (double)m->k * m->sys.h;
#endif
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value)
{
    (void)s, (void)value;
    return fmu_no_status(c);
}

/* After fmi2Discard: the FMU does not ask to terminate (fmi2Terminated is false); it can take shorter steps. */
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value)
{
    exo_fmu *m = c;
    if (m == NULL || s != fmi2Terminated || value == NULL || m->state != ST_STEP)
        return fmu_no_status(c);
    *value = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value)
{
    (void)s, (void)value;
    return fmu_no_status(c);
}

/* Model Exchange is not provided: the ME functions of fmi2Functions.h are not defined. */
