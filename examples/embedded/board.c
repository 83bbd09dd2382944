/* The board loop of any model's controller: one NAME_controller_step per 1 kHz sample, in either precision.
 *
 * One file for every model: three macros name the model's controller (`make embedded` builds it for every
 * model of models/, double and float, strict C99 against generated/; docs/embedded.md):
 *   EXO_BOARD_HEADER  its header, "exo3_controller.h" (double) or "exo3_controller_f32.h" (float)
 *   EXO_BOARD_NS      its names' prefix, exo3 or exo3_f32
 *   EXO_BOARD_NSU     its constants' prefix, EXO3 or EXO3_F32
 * and EXO_SINGLE, for the float build, compiles NAME_controller.c in single precision; EXO_BOARD_STATE_FEEDBACK
 * runs the state-feedback law (docs/state-feedback.md) in place of the flatness law. On a board, replace
 * read_encoders() and write_motor_torques() with the drivers and run the loop body from the timer interrupt;
 * the single-precision build suits an FPU such as the Cortex-M4F's. The reference comes from a table: a
 * synthetic gait-like cycle (gait.h), stored in float as a board would keep it in flash.
 */
#include <math.h>
#include <stdio.h>

#include EXO_BOARD_HEADER
#include "gait.h"

#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)
#define NS(name) CAT(CAT(EXO_BOARD_NS, _), name)       /* NS(controller_step): exo3_controller_step */
#define NSU(name) CAT(CAT(EXO_BOARD_NSU, _), name)     /* NSU(OK): EXO3_OK */

#define N NSU(JOINTS)              /* the model's joints */
#define CYCLE 1100                 /* samples per gait cycle at 1 kHz */

typedef NS(real) real;

/* Stand-in for the encoders: a leg two samples behind the reference; the first encoder drops out (NaN)
 * for three samples at sample 600, as a loose connector would. */
static void read_encoders(long k, const float *table, real q[N])
{
    const long row = ((k > 2 ? k - 2 : 0) % CYCLE) * N;
    int i;
    for (i = 0; i < N; ++i) {
        q[i] = (real)table[row + i];
    }
    if (k >= 600 && k < 603) {
        q[0] = (real)NAN;
    }
}

static void write_motor_torques(const real tau[N], long k, NS(status) st)
{
    int i;
    if (k % 500 == 0 || st != NSU(OK)) {
        printf("sample %4ld: status %d, tau = [", k, (int)st);
        for (i = 0; i < N; ++i) {
            printf(i ? ", %9.4f" : "%9.4f", (double)tau[i]);
        }
        printf("] N m\n");
    }
}

/* The model file's chain (NSU(MODEL_FILE_VALUES)); Chen's gains for Tp = 0.5 s, DO alpha = 8, HGO theta = 30
 * fed by the DO; the motors' limits: 40, 30 and 15 N m at the first three joints, 15 N m further out. The
 * state feedback (EXO_BOARD_STATE_FEEDBACK): a diagonal K on the HGO's estimate, (100 1/s^2, 20 1/s) times
 * each link's inertia about its joint, I + m (d^2 + d_perp^2) (a lower bound of M's diagonal: a design
 * offline, control.lqr say, would give the full K), the computed torque at the reference
 * (FEEDFORWARD_REFERENCE) and minus the DO's M tauhat. */
static void board_params(NS(controller_params) *p)
{
    const NS(controller_model) model = NSU(MODEL_FILE_VALUES);
    int i;
    p->model = model;
    for (i = 0; i < N; ++i) {
        p->kp[i] = (real)13.333333;
        p->kd[i] = 5;
        p->alpha[i] = 8;
        p->theta[i] = 30;
        p->tau_max[i] = (real)(i == 0 ? 40 : (i == 1 ? 30 : 15));
    }
    p->Ts = (real)1e-3;            /* 1 kHz */
    p->config = NSU(CTRL_HGO_DO_FB);
    p->method = NSU(RK4);
    p->observer = NSU(HGO);
    p->law = NSU(FLATNESS);
#ifdef EXO_BOARD_STATE_FEEDBACK
    p->law = NSU(STATE_FEEDBACK);
#endif
    p->feedback = NSU(FEEDBACK_HGO);
    p->feedforward = NSU(FEEDFORWARD_REFERENCE);
    p->do_ff = 1;
    for (i = 0; i < 2 * N * N; ++i) {
        p->K[i] = 0;
    }
    for (i = 0; i < N; ++i) {
        const real inertia = model.I[i] + model.m[i] * (model.d[i] * model.d[i] + model.d_perp[i] * model.d_perp[i]);
        p->K[i * 2 * N + 2 * i] = 100 * inertia;
        p->K[i * 2 * N + 2 * i + 1] = 20 * inertia;
        p->x_eq[2 * i] = p->x_eq[2 * i + 1] = p->u_eq[i] = 0;
    }
}

int main(void)
{
    NS(controller_params) p;
    NS(controller) c;              /* all the controller's state: no globals, no allocation */
    float q_d[CYCLE * N], qdot_d[CYCLE * N], qddot_d[CYCLE * N];
    real q[N], r0[N], r1[N], r2[N], tau[N];
    long k, bad = 0, failed = 0;
    int i;
    board_params(&p);
    gait_table(N, (float)p.Ts, CYCLE, q_d, qdot_d, qddot_d);
    read_encoders(0, q_d, q);
    NS(controller_init)(&c, &p, q);
    for (k = 0; k <= 2000; ++k) {  /* the timer interrupt, 2 s of it */
        const long row = (k % CYCLE) * N;
        NS(status) st;
        read_encoders(k, q_d, q);
        for (i = 0; i < N; ++i) {  /* this sample's row of the table, in the controller's precision */
            r0[i] = (real)q_d[row + i];
            r1[i] = (real)qdot_d[row + i];
            r2[i] = (real)qddot_d[row + i];
        }
        st = NS(controller_step)(&c, &p, q, NULL, r0, r1, r2, tau);
        if (st == NSU(BAD_MEASUREMENT) || st == NSU(BAD_STATE)) {
            bad += 1;              /* the torque is held; restart the observers once the encoders are back */
            failed += st == NSU(BAD_STATE);
        } else if (bad > 0) {
            printf("sample %4ld: encoders back after %ld bad samples: reset\n", k, bad);
            NS(controller_reset)(&c, &p, q);
            bad = 0;
        }
        write_motor_torques(tau, k, st);
    }
    return failed == 0 && bad == 0 ? 0 : 1;   /* a state the controller could not advance: fail the build */
}
