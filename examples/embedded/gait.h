/* A synthetic gait-like reference for the examples: NOT recorded data.
 *
 * Per joint, an offset and three Fourier harmonics of a 1.1 s cycle (hip, knee, ankle; further
 * joints get a small two-harmonic swing), with exact first and second derivatives. A board would
 * store the table in flash, generated at build time; the examples compute it at start-up.
 */
#ifndef EXO_EXAMPLE_GAIT_H
#define EXO_EXAMPLE_GAIT_H

#define GAIT_PERIOD 1.1f      /* gait cycle [s] */

/* q_d, qdot_d, qddot_d of n joints at t = k dt, k = 0 .. len - 1, row k at [k * n]. */
void gait_table(int n, float dt, int len, float *q_d, float *qdot_d, float *qddot_d);

#endif
