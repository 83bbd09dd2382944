/* State feedback in the loop (docs/state-feedback.md): tau = u_eq - K (x - x_eq) at every controller sample,
 * a sampled-data law (native/loop.h exo_sampler's step and log) over the driven plant.
 *
 * x is the measured state (the sensor's angles, the plant's velocities) or the HGO's estimate (qhat, what);
 * with tracking on, x_eq and u_eq move along the reference: x_eq = (q_d, qdot_d) interleaved, u_eq = M(q_d)
 * qddot_d + c(q_d, qdot_d) + G(q_d) of the controller's model (the record's blocks, its plant set to the
 * controller's model). With do_ff the DO's torque-unit estimate M tauhat (eq. 17) is subtracted, as the
 * flatness law does (eq. 18). The observers are the model's generated embedded controller (its shims,
 * native/table.h exo_ctrl_entry): this law runs its step for the observers over the last sample, reads
 * its log, and sets its held torque to the one applied, so that the HGO and the DO see the real input.
 *
 * Plain C99, header only, no globals, no allocation. */
#ifndef EXOGEN_FEEDBACK_H
#define EXOGEN_FEEDBACK_H

#include <math.h>

#include "reference.h"
#include "table.h"

enum { EXO_FB_STATE = 0, EXO_FB_HGO = 1 };
/* the embedded controller's statuses (generated NAME_controller.h) */
enum { EXO_FB_OK = 0, EXO_FB_SATURATED = 1, EXO_FB_BAD_MEASUREMENT = 2, EXO_FB_BAD_STATE = 3 };

typedef struct {
    int joints;
    int source;                  /* EXO_FB_STATE or EXO_FB_HGO */
    int track;                   /* 1: x_eq, u_eq along the reference */
    int do_ff;                   /* 1: subtract M tauhat (the DO's estimate, eq. 17) */
    double K[2 * EXO_MAX_JOINTS * EXO_MAX_JOINTS];   /* joints x 2 joints, row-major */
    double x_eq[2 * EXO_MAX_JOINTS], u_eq[EXO_MAX_JOINTS], tau_max[EXO_MAX_JOINTS];
    exo_block_fn M, c, G;        /* the model's blocks (track) on `record` */
    const void *record;
    void *inner;                 /* the embedded controller that runs the observers, and its parameters */
    const void *inner_p;
    exo_ctrl_step_fn inner_step;
    exo_ctrl_log_fn inner_log;
    exo_ctrl_set_fn inner_torque;
    double log[7 * EXO_MAX_JOINTS];   /* its log: observer state (4 joints), tauhat, tauhat_d, tau */
    double tau[EXO_MAX_JOINTS];  /* the torque held since the last good sample */
} exo_feedback;

/* x_eq = (q_d, qdot_d) interleaved and u_eq = M(q_d) qddot_d + c(q_d, qdot_d) + G(q_d) (eq. 1). */
static inline void exo_feedback_reference(const exo_feedback *f, const double *qd, const double *qdd,
                                          const double *qddd, double *x_eq, double *u_eq)
{
    const int J = f->joints;
    double M[EXO_MAX_JOINTS * EXO_MAX_JOINTS], c[EXO_MAX_JOINTS], G[EXO_MAX_JOINTS];
    for (int i = 0; i < J; ++i) {
        x_eq[2 * i] = qd[i];
        x_eq[2 * i + 1] = qdd[i];
    }
    f->M(qd, f->record, M);
    f->c(x_eq, f->record, c);
    f->G(qd, f->record, G);
    for (int i = 0; i < J; ++i) {
        double s = c[i] + G[i];
        for (int j = 0; j < J; ++j)
            s += M[i * J + j] * qddd[j];
        u_eq[i] = s;
    }
}

/* The law's torque from the state x it is fed, clipped to tau_max: 1 if a joint clipped, -1 if not finite. */
static inline int exo_feedback_law(exo_feedback *f, const double *x, const double *x_eq, const double *u_eq,
                                   double *tau)
{
    const int J = f->joints, n = 2 * J;
    int sat = 0, finite = 1;
    for (int i = 0; i < J; ++i) {
        double t = u_eq[i];
        for (int j = 0; j < n; ++j)
            t -= f->K[i * n + j] * (x[j] - x_eq[j]);
        if (f->do_ff)
            t -= f->log[5 * J + i];
        finite &= isfinite(t) != 0;
        const double lim = f->tau_max[i];
        sat |= (t > lim) | (t < -lim);
        tau[i] = t > lim ? lim : (t < -lim ? -lim : t);
    }
    return finite ? sat : -1;
}

/* One sample (exo_ctrl_step_fn): the observers over the last sample with the torque held, then the law;
 * a bad measurement or state holds the last torque. ctrl: an exo_feedback; p: unused. */
static inline int exo_feedback_step(void *ctrl, const void *p, const double *q, const double *w, const double *qd,
                                    const double *qdd, const double *qddd, double *tau)
{
    exo_feedback *f = (exo_feedback *)ctrl;
    const int J = f->joints;
    double x[2 * EXO_MAX_JOINTS], xe[2 * EXO_MAX_JOINTS], ue[EXO_MAX_JOINTS];
    (void)p;
    int status = f->inner_step(f->inner, f->inner_p, q, w, qd, qdd, qddd, tau);
    if (status == EXO_FB_OK || status == EXO_FB_SATURATED) {
        f->inner_log(f->inner, f->log);
        for (int i = 0; i < J; ++i) {
            x[2 * i] = f->source == EXO_FB_HGO ? f->log[2 * i] : q[i];
            x[2 * i + 1] = f->source == EXO_FB_HGO ? f->log[2 * i + 1] : w[i];
            xe[2 * i] = f->x_eq[2 * i];
            xe[2 * i + 1] = f->x_eq[2 * i + 1];
            ue[i] = f->u_eq[i];
        }
        if (f->track)
            exo_feedback_reference(f, qd, qdd, qddd, xe, ue);
        const int sat = exo_feedback_law(f, x, xe, ue, tau);
        status = sat < 0 ? EXO_FB_BAD_STATE : (sat ? EXO_FB_SATURATED : EXO_FB_OK);
    }
    if (status == EXO_FB_BAD_MEASUREMENT || status == EXO_FB_BAD_STATE)
        for (int i = 0; i < J; ++i)
            tau[i] = f->tau[i];
    for (int i = 0; i < J; ++i)
        f->tau[i] = tau[i];
    f->inner_torque(f->inner, f->tau);
    return status;
}

/* The run's log (exo_ctrl_log_fn): the embedded controller's, its held torque the one applied. */
static inline int exo_feedback_log(const void *ctrl, double *out)
{
    const exo_feedback *f = (const exo_feedback *)ctrl;
    return f->inner_log(f->inner, out);
}

#endif
