/* Tracking metrics IAE, ISE, RMSE (eq. 30-32): one implementation for the batch, the lanes, the sweep
 * and exogen.run's metrics (src/exogen/native/metrics.pxi declares it for both extensions). */
#ifndef EXOGEN_METRICS_H
#define EXOGEN_METRICS_H

#include <math.h>
#include <stddef.h>

/* One sample of the trapezoidal metrics, for `lanes` runs side by side (a scalar run: lanes = 1).
 * e, prev: (joints, lanes) the error now and at the last sample (prev is updated); on, after: per
 * lane 1 where the sample (on) or the interval ending at it (after) is in the window t >= t_on;
 * trapezoid: 0 at the first sample. met: (6 joints, lanes) rows IAE, ISE, SSE (the sum of e^2 over
 * samples), then the same over the window. */
static inline void exo_metrics_step(int lanes, int joints, int trapezoid, double dt, const double *restrict e,
                                    double *restrict prev, const double *restrict on,
                                    const double *restrict after, double *restrict met)
{
    const ptrdiff_t L = lanes, J = joints;
    for (ptrdiff_t j = 0; j < J; ++j) {
        const double *restrict now = e + j * L;
        double *restrict pv = prev + j * L;
        double *restrict iae = met + j * L, *restrict ise = met + (J + j) * L;
        double *restrict sse = met + (2 * J + j) * L;
        double *restrict iae_on = met + (3 * J + j) * L;
        double *restrict ise_on = met + (4 * J + j) * L;
        double *restrict sse_on = met + (5 * J + j) * L;
#ifdef EXO_OMP_SIMD
#pragma omp simd
#endif
        for (int l = 0; l < lanes; ++l) {
            const double ej = now[l], sq = ej * ej, ep = pv[l];
            const double ia = 0.5 * dt * (fabs(ep) + fabs(ej));
            const double isq = 0.5 * dt * (ep * ep + ej * ej);
            sse[l] += sq;
            sse_on[l] += on[l] != 0.0 ? sq : 0.0;
            iae[l] += trapezoid ? ia : 0.0;
            ise[l] += trapezoid ? isq : 0.0;
            iae_on[l] += after[l] != 0.0 ? ia : 0.0;
            ise_on[l] += after[l] != 0.0 ? isq : 0.0;
            pv[l] = ej;
        }
    }
}

#endif
