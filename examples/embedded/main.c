/* How a controller board calls the generated controller: one exo_controller_step per sample.
 *
 * Build and run: `make embedded` (or: cc -std=c99 -I generated examples/embedded/main.c
 * generated/exo_controller.c -lm). On a board, replace read_encoders() and
 * write_motor_torques() with the drivers and run the loop body from the 1 kHz timer
 * interrupt. For a single-precision FPU, use exo_controller_f32.{h,c} (types exof_*);
 * EXO_FILTERED_HGO in place of EXO_HGO filters the innovation against encoder noise.
 */
#include <stdio.h>

#include "exo_controller.h"

/* Stand-ins for the board's drivers: a leg that follows the reference with a small lag. */
static void read_encoders(double t, exo_real q[2])
{
    q[0] = 0.4 + 0.5 * (t < 0.05 ? 0.0 : 0.4 * (t - 0.05));
    q[1] = 0.8;
}

static void write_motor_torques(const exo_real tau[2], long k)
{
    if (k % 250 == 0) {
        printf("sample %4ld: tau = [%9.5f, %9.5f] N m\n", k, tau[0], tau[1]);
    }
}

int main(void)
{
    /* Table 1 of the paper, Chen's gains for Tp = 0.5 s, DO alpha = 8, HGO theta = 30 fed by the DO. */
    const exo_controller_params p = {
        {{3.0, 2.0}, {0.5, 0.4}, {0.25, 0.2}, {0.05, 0.02}, 9.81},
        {13.333333333333334, 13.333333333333334}, {5.0, 5.0}, {8.0, 8.0}, {30.0, 30.0},
        {0.5, 0.6}, {0.4, 0.7}, {0.4, 0.8},
        1e-3,                       /* Ts: 1 kHz */
        EXO_CTRL_HGO_DO_FB, EXO_RK4, EXO_HGO,
    };
    exo_controller c;             /* all the controller's state: no globals, no allocation */
    exo_real q[2], tau[2];
    long k;
    read_encoders(0.0, q);
    exo_controller_init(&c, &p, q);
    for (k = 0; k <= 1000; ++k) {  /* the timer interrupt, 1 s of it */
        const double t = k * p.Ts;
        read_encoders(t, q);
        exo_controller_step(&c, &p, t, q, NULL, tau);
        write_motor_torques(tau, k);
    }
    return 0;
}
