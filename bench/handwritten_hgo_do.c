/* The hgo-do closed loop written by hand from docs/design.md, for `make bench` (issue 5).
 *
 * What a careful engineer writes without a generator: M, c, G, J by their
 * formulas (docs/design.md sections 1-3), sincos once per angle per stage, q1 - q2
 * by the addition formula, the controller's Phi = v (eq. 20), and classical
 * RK4 at h with the load switched per step. bench/bench.py compiles it with
 * the flags of exogen._native and compares its time and its final state with
 * exogen.simulate on the same scenario.
 *
 * usage: handwritten_hgo_do P1 ... P46 (bench.py passes the scenario's numbers, in the order of ARGS below)
 * prints: the final state (10 numbers), then the median ns per RK4 step of 5 runs
 */
#define _GNU_SOURCE
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

typedef struct {
    double m[2], l[2], d[2], I[2], g;
    double kp[2], kd[2], alpha[2], theta[2], amp[2], freq[2], offset[2];
    double k[2][2], r[2][2], tau_load[2], t_on, h, duration;
    double x0[10];
} Params;

#define N_ARGS 46

/* M, c, G of docs/design.md section 2 at (q, w), with s1 c1 = sin/cos q1, s2 c2 = sin/cos q2 */
static void model(const Params *P, double s1, double co1, double s2, double co2, double w1, double w2,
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
static void rhs(const Params *P, double t, const double *x, int on, double *dx) {
    double s1, c1, s2, c2, sh1, ch1, sh2, ch2, sr[2], cr[2];
    sincos(x[0], &s1, &c1);
    sincos(x[2], &s2, &c2);
    sincos(x[4], &sh1, &ch1);
    sincos(x[6], &sh2, &ch2);
    for (int i = 0; i < 2; ++i) sincos(P->freq[i] * t, &sr[i], &cr[i]);
    /* controller on the estimate (qhat, what) */
    double Mh[3], ch[2], Gh[2], s12h, c12h, v[2], tau[2];
    model(P, sh1, ch1, sh2, ch2, x[5], x[7], Mh, ch, Gh, &s12h, &c12h);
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
    model(P, s1, c1, s2, c2, x[1], x[3], M, c, G, &s12, &c12);
    const double l1 = P->l[0], l2 = P->l[1];
    const double J[2][2] = {{l1 * c1 + l2 * c12, -l2 * c12}, {l1 * s1 + l2 * s12, -l2 * s12}};   /* erratum 4 */
    const double q[2] = {x[0], x[2]}, w[2] = {x[1], x[3]};
    double F[2] = {0.0, 0.0};
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) F[j] += P->k[i][j] * (q[i] - P->r[i][j] * w[i]);   /* eq. 7-8 */
    double rhs_q[2];
    for (int i = 0; i < 2; ++i) {
        const double tau_d = on ? J[0][i] * F[0] + J[1][i] * F[1] + P->tau_load[i] : 0.0;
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

static double run(const Params *P, double *x) {
    const long n_steps = lround(P->duration / P->h), k_on = lround(P->t_on / P->h);
    const double h = P->h;
    double k1[10], k2[10], k3[10], k4[10], xs[10];
    for (int i = 0; i < 10; ++i) x[i] = P->x0[i];
    struct timespec a, b;
    clock_gettime(CLOCK_MONOTONIC, &a);
    for (long k = 0; k < n_steps; ++k) {
        const double t = k * h;
        const int on = k >= k_on;
        rhs(P, t, x, on, k1);
        for (int i = 0; i < 10; ++i) xs[i] = x[i] + 0.5 * h * k1[i];
        rhs(P, t + 0.5 * h, xs, on, k2);
        for (int i = 0; i < 10; ++i) xs[i] = x[i] + 0.5 * h * k2[i];
        rhs(P, t + 0.5 * h, xs, on, k3);
        for (int i = 0; i < 10; ++i) xs[i] = x[i] + h * k3[i];
        rhs(P, t + h, xs, on, k4);
        for (int i = 0; i < 10; ++i) x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    clock_gettime(CLOCK_MONOTONIC, &b);
    return ((b.tv_sec - a.tv_sec) * 1e9 + (b.tv_nsec - a.tv_nsec)) / n_steps;
}

static int cmp(const void *a, const void *b) {
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv) {
    if (argc != 1 + N_ARGS) {
        fprintf(stderr, "handwritten_hgo_do: expected %d numbers, got %d\n", N_ARGS, argc - 1);
        return 2;
    }
    double v[N_ARGS];
    for (int i = 0; i < N_ARGS; ++i) v[i] = strtod(argv[1 + i], NULL);
    Params P;
    const double *a = v;
    for (int i = 0; i < 2; ++i) { P.m[i] = a[i]; P.l[i] = a[2 + i]; P.d[i] = a[4 + i]; P.I[i] = a[6 + i]; }
    P.g = a[8];
    a += 9;
    for (int i = 0; i < 2; ++i) {
        P.kp[i] = a[i]; P.kd[i] = a[2 + i]; P.alpha[i] = a[4 + i]; P.theta[i] = a[6 + i];
        P.amp[i] = a[8 + i]; P.freq[i] = a[10 + i]; P.offset[i] = a[12 + i];
    }
    a += 14;
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) { P.k[i][j] = a[2 * i + j]; P.r[i][j] = a[4 + 2 * i + j]; }
    a += 8;
    P.tau_load[0] = a[0]; P.tau_load[1] = a[1]; P.t_on = a[2]; P.h = a[3]; P.duration = a[4];
    a += 5;
    for (int i = 0; i < 10; ++i) P.x0[i] = a[i];
    double x[10], ns[5];
    for (int r = 0; r < 5; ++r) ns[r] = run(&P, x);
    qsort(ns, 5, sizeof ns[0], cmp);
    for (int i = 0; i < 10; ++i) printf("%.17g ", x[i]);
    printf("\n%.3f\n", ns[2]);
    return 0;
}
