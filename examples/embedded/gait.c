/* The synthetic gait-like reference of gait.h (a few Fourier harmonics per joint; not recorded data). */
#include <math.h>

#include "gait.h"

/* offset [rad], then (amplitude [rad], phase [rad]) of harmonics 1, 2, 3 */
static const float GAIT[3][7] = {
    {0.10f, 0.30f, 0.0f, 0.06f, 1.2f, 0.02f, 2.1f},      /* hip */
    {0.45f, 0.35f, -1.4f, 0.12f, 0.7f, 0.04f, 2.8f},     /* knee */
    {0.05f, 0.15f, 0.9f, 0.05f, -0.5f, 0.02f, 1.7f},     /* ankle */
};

void gait_table(int n, float dt, int len, float *q_d, float *qdot_d, float *qddot_d)
{
    const float w0 = 2.0f * 3.14159265f / GAIT_PERIOD;
    int k, i, h;
    for (k = 0; k < len; ++k) {
        const float t = (float)k * dt;
        for (i = 0; i < n; ++i) {
            const float *c = GAIT[i < 3 ? i : 2];
            const float scale = i < 3 ? 1.0f : 0.5f;
            float q = i < 3 ? c[0] : 0.0f, qd = 0.0f, qdd = 0.0f;
            for (h = 1; h <= 3; ++h) {
                const float w = (float)h * w0;
                const float a = scale * c[2 * h - 1];
                q += a * sinf(w * t + c[2 * h]);
                qd += a * w * cosf(w * t + c[2 * h]);
                qdd -= a * w * w * sinf(w * t + c[2 * h]);
            }
            q_d[k * n + i] = q;
            qdot_d[k * n + i] = qd;
            qddot_d[k * n + i] = qdd;
        }
    }
}
