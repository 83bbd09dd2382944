/* The board loop of model exo2 (hip, knee): one exo2_f32_controller_step per 1 kHz sample.
 *
 * Build and run: `make embedded` (strict C99 against generated/). On a board, replace
 * read_encoders() and write_motor_torques() with the drivers and run the loop body from the
 * timer interrupt; the single-precision build (exo2_controller_f32.{h,c}) suits an FPU such as
 * the Cortex-M4F's. The reference comes from a table: a synthetic gait-like cycle (gait.h).
 */
#include <math.h>
#include <stdio.h>

#include "exo2_controller_f32.h"
#include "gait.h"

#define N 2
#define CYCLE 1100                 /* samples per gait cycle at 1 kHz */

/* Stand-in for the encoders: a leg two samples behind the reference; the hip encoder drops out
 * (NaN) for three samples at sample 600, as a loose connector would. */
static void read_encoders(long k, const float *table, float q[N])
{
    const long row = ((k > 2 ? k - 2 : 0) % CYCLE) * N;
    int i;
    for (i = 0; i < N; ++i) {
        q[i] = table[row + i];
    }
    if (k >= 600 && k < 603) {
        q[0] = NAN;
    }
}

static void write_motor_torques(const float tau[N], long k, exo2_f32_status st)
{
    if (k % 250 == 0 || st != EXO2_F32_OK) {
        printf("sample %4ld: status %d, tau = [%9.4f, %9.4f] N m\n", k, (int)st, (double)tau[0], (double)tau[1]);
    }
}

int main(void)
{
    /* Table 1 of the paper; Chen's gains for Tp = 0.5 s, DO alpha = 8, HGO theta = 30 fed by the DO. */
    const exo2_f32_controller_params p = {
        {{3.0f, 2.0f}, {0.5f, 0.4f}, {0.25f, 0.2f}, {0.0f, 0.0f}, {0.05f, 0.02f}, 9.81f},   /* m, l, d, d_perp, I, g */
        {13.333333f, 13.333333f}, {5.0f, 5.0f}, {8.0f, 8.0f}, {30.0f, 30.0f},
        {40.0f, 30.0f},            /* tau_max [N m]: the motors' limits */
        1e-3f,                     /* Ts: 1 kHz */
        EXO2_F32_CTRL_HGO_DO_FB, EXO2_F32_RK4, EXO2_F32_HGO,
    };
    exo2_f32_controller c;         /* all the controller's state: no globals, no allocation */
    float q_d[CYCLE * N], qdot_d[CYCLE * N], qddot_d[CYCLE * N], q[N], tau[N];
    long k, bad = 0;
    gait_table(N, p.Ts, CYCLE, q_d, qdot_d, qddot_d);
    read_encoders(0, q_d, q);
    exo2_f32_controller_init(&c, &p, q);
    for (k = 0; k <= 2000; ++k) {  /* the timer interrupt, 2 s of it */
        const long row = (k % CYCLE) * N;
        exo2_f32_status st;
        read_encoders(k, q_d, q);
        st = exo2_f32_controller_step(&c, &p, q, NULL, q_d + row, qdot_d + row, qddot_d + row, tau);
        if (st == EXO2_F32_BAD_MEASUREMENT || st == EXO2_F32_BAD_STATE) {
            bad += 1;              /* the torque is held; restart the observers once the encoders are back */
        } else if (bad > 0) {
            printf("sample %4ld: encoders back after %ld bad samples: reset\n", k, bad);
            exo2_f32_controller_reset(&c, &p, q);
            bad = 0;
        }
        write_motor_torques(tau, k, st);
    }
    return 0;
}
