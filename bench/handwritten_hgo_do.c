/* The hgo-do closed loop written by hand from docs/design.md, for `make bench` (issue 5).
 *
 * What a careful engineer writes without a generator: M, c, G, J by their
 * formulas (docs/design.md sections 1-3), sincos once per angle per stage, q1 - q2
 * by the addition formula, the controller's Phi = v (eq. 20), and classical
 * RK4 at h with the load switched per step (bench/peers/rk4_loop.h, the loop of
 * every compiled peer). bench/bench.py compiles it with the flags of
 * exogen._native and compares its time and its final state with
 * exogen.simulate on the same scenario.
 *
 * usage and output: bench/peers/rk4_loop.h, the parameters in bench/peers/equations.py's PARAMS order
 */
#define _GNU_SOURCE
#include <math.h>

typedef struct {
    double m[2], l[2], d[2], I[2], g;
} Model;

typedef struct {
    Model plant, ctrl;
    double kp[2], kd[2], alpha[2], theta[2], amp[2], freq[2], offset[2];
    double k[2][2], r[2][2], tau_load[2];
} Params;

/* M, c, G of docs/design.md section 2 at (q, w), with s1 c1 = sin/cos q1, s2 c2 = sin/cos q2 */
static void model(const Model *P, double s1, double co1, double s2, double co2, double w1, double w2,
                  double M[3], double c[2], double G[2], double *s12_out, double *c12_out) {
    const double m1 = P->m[0], m2 = P->m[1], l1 = P->l[0], d1 = P->d[0], d2 = P->d[1], g = P->g;
    const double b = m2 * l1 * d2;
    const double s12 = s1 * co2 - co1 * s2, c12 = co1 * co2 + s1 * s2;   /* q1 - q2 */
    M[0] = m1 * d1 * d1 + P->I[0] + m2 * (l1 * l1 + d2 * d2 + 2.0 * l1 * d2 * co2) + P->I[1];
    M[1] = -(m2 * (d2 * d2 + l1 * d2 * co2) + P->I[1]);
    M[2] = m2 * d2 * d2 + P->I[1];
    c[0] = -b * s2 * w2 * (2.0 * w1 - w2);
    c[1] = b * s2 * w1 * w1;
    G[0] = (m1 * g * d1 + m2 * g * l1) * s1 + m2 * g * d2 * s12;
    G[1] = -m2 * g * d2 * s12;
    *s12_out = s12;
    *c12_out = c12;
}

/* the closed-loop derivative: x = [q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2] */
static void rhs(const Params *P, double t, const double *x, double on, double *dx) {
    double s1, c1, s2, c2, sh1, ch1, sh2, ch2, sr[2], cr[2];
    sincos(x[0], &s1, &c1);
    sincos(x[2], &s2, &c2);
    sincos(x[4], &sh1, &ch1);
    sincos(x[6], &sh2, &ch2);
    for (int i = 0; i < 2; ++i) sincos(P->freq[i] * t, &sr[i], &cr[i]);
    /* controller on the estimate (qhat, what) */
    double Mh[3], ch[2], Gh[2], s12h, c12h, v[2], tau[2];
    model(&P->ctrl, sh1, ch1, sh2, ch2, x[5], x[7], Mh, ch, Gh, &s12h, &c12h);
    const double qh[2] = {x[4], x[6]}, wh[2] = {x[5], x[7]};
    double tauhat[2];
    for (int i = 0; i < 2; ++i) {
        const double A = P->amp[i], w = P->freq[i];
        const double qd = A * sr[i] + P->offset[i], qd_dot = A * w * cr[i], qd_ddot = -A * w * w * sr[i];
        tauhat[i] = x[8 + i] + P->alpha[i] * wh[i];                    /* eq. 12 */
        v[i] = qd_ddot - P->kd[i] * (wh[i] - qd_dot) - P->kp[i] * (qh[i] - qd) - tauhat[i];
    }
    tau[0] = Mh[0] * v[0] + Mh[1] * v[1] + ch[0] + Gh[0];              /* eq. 28 */
    tau[1] = Mh[1] * v[0] + Mh[2] * v[1] + ch[1] + Gh[1];
    /* plant */
    double M[3], c[2], G[2], s12, c12;
    model(&P->plant, s1, c1, s2, c2, x[1], x[3], M, c, G, &s12, &c12);
    const double l1 = P->plant.l[0], l2 = P->plant.l[1];
    const double J[2][2] = {{l1 * c1 + l2 * c12, -l2 * c12}, {l1 * s1 + l2 * s12, -l2 * s12}};   /* erratum 4 */
    const double q[2] = {x[0], x[2]}, w[2] = {x[1], x[3]};
    double F[2] = {0.0, 0.0};
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) F[j] += P->k[i][j] * (q[i] - P->r[i][j] * w[i]);   /* eq. 7-8 */
    double rhs_q[2];
    for (int i = 0; i < 2; ++i) {
        const double tau_d = on * (J[0][i] * F[0] + J[1][i] * F[1] + P->tau_load[i]);
        rhs_q[i] = tau[i] + tau_d - c[i] - G[i];
    }
    const double det = M[0] * M[2] - M[1] * M[1];
    dx[0] = x[1];
    dx[1] = (M[2] * rhs_q[0] - M[1] * rhs_q[1]) / det;
    dx[2] = x[3];
    dx[3] = (M[0] * rhs_q[1] - M[1] * rhs_q[0]) / det;
    /* HGO (eq. 27), as printed: Phi(xhat, tau) = v (eq. 20); DO (eq. 12) on the estimate */
    for (int i = 0; i < 2; ++i) {
        const double e = qh[i] - q[i];
        dx[4 + 2 * i] = wh[i] - 2.0 * P->theta[i] * e;
        dx[5 + 2 * i] = v[i] - P->theta[i] * P->theta[i] * e;
        dx[8 + i] = -P->alpha[i] * tauhat[i] - P->alpha[i] * v[i];
    }
}

/* the parameters in bench/peers/equations.py's PARAMS order */
static void init(Params *P, const double *v)
{
    Model *models[2] = {&P->plant, &P->ctrl};
    for (int w = 0; w < 2; ++w, v += 9) {
        for (int i = 0; i < 2; ++i) {
            models[w]->m[i] = v[i]; models[w]->l[i] = v[2 + i]; models[w]->d[i] = v[4 + i]; models[w]->I[i] = v[6 + i];
        }
        models[w]->g = v[8];
    }
    for (int i = 0; i < 2; ++i) {
        P->kp[i] = v[i]; P->kd[i] = v[2 + i]; P->alpha[i] = v[4 + i]; P->theta[i] = v[6 + i];
        P->amp[i] = v[8 + i]; P->freq[i] = v[10 + i]; P->offset[i] = v[12 + i];
    }
    v += 14;
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) { P->k[i][j] = v[2 * i + j]; P->r[i][j] = v[4 + 2 * i + j]; }
    P->tau_load[0] = v[8]; P->tau_load[1] = v[9];
}

#define PEER_N 10
#define PEER_NP 42
typedef Params peer_params;
#define peer_init init
#define peer_rhs rhs
#include "peers/rk4_loop.h"
