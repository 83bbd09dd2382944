/* The RK4 loop and main of the compiled peers of `make bench` (bench/peers, issue 16).
 *
 * Classical RK4 at h with the load switched per step (docs/design.md section 7), as exogen's loop:
 * t = k h, on = (k >= k_on), x += h/6 (k1 + 2 k2 + 2 k3 + k4). Plain C99 that also compiles as C++.
 * The including file defines PEER_N (state size), PEER_NP (parameters), the type peer_params, and
 *   static void peer_init(peer_params *P, const double *v);   v: the PEER_NP numbers as given
 *   static void peer_rhs(const peer_params *P, double t, const double *x, double on, double *dx);
 *
 * usage: EXE REPS N_STEPS K_ON H V1 .. V_NP X1 .. X_N
 * prints: the final state (PEER_N numbers), then the median ns per RK4 step of REPS runs (CPU time of the
 * thread, as bench/peers/table.py times exogen.simulate: on a loaded machine wall time counts the waits).
 * peer_run is never inlined: callgrind counts it alone (--toggle-collect="peer_run*").
 * PEER_NO_MAIN: peer_run alone, for a harness with its own main (bench/passive_pydy.c).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#define PEER_MAX_REPS 101

#if defined(__GNUC__)
__attribute__((noinline))
#endif
static double peer_run(const peer_params *P, const double *x0, long n_steps, long k_on, double h, double *x)
{
    double k1[PEER_N], k2[PEER_N], k3[PEER_N], k4[PEER_N], xs[PEER_N];
    struct timespec a, b;
    for (int i = 0; i < PEER_N; ++i) x[i] = x0[i];
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &a);
    for (long k = 0; k < n_steps; ++k) {
        const double t = (double)k * h, on = k >= k_on ? 1.0 : 0.0, half = 0.5 * h;
        peer_rhs(P, t, x, on, k1);
        for (int i = 0; i < PEER_N; ++i) xs[i] = x[i] + half * k1[i];
        peer_rhs(P, t + half, xs, on, k2);
        for (int i = 0; i < PEER_N; ++i) xs[i] = x[i] + half * k2[i];
        peer_rhs(P, t + half, xs, on, k3);
        for (int i = 0; i < PEER_N; ++i) xs[i] = x[i] + h * k3[i];
        peer_rhs(P, t + h, xs, on, k4);
        for (int i = 0; i < PEER_N; ++i) x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &b);
    return ((double)(b.tv_sec - a.tv_sec) * 1e9 + (double)(b.tv_nsec - a.tv_nsec)) / (double)n_steps;
}

#ifndef PEER_NO_MAIN
static int peer_cmp(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    if (argc != 5 + PEER_NP + PEER_N) {
        fprintf(stderr, "%s: expected REPS N_STEPS K_ON H and %d numbers, got %d arguments\n", argv[0],
                PEER_NP + PEER_N, argc - 1);
        return 2;
    }
    const int reps = atoi(argv[1]);
    const long n_steps = atol(argv[2]), k_on = atol(argv[3]);
    const double h = strtod(argv[4], NULL);
    if (reps < 1 || reps > PEER_MAX_REPS || n_steps < 1) {
        fprintf(stderr, "%s: REPS must be 1..%d and N_STEPS >= 1\n", argv[0], PEER_MAX_REPS);
        return 2;
    }
    double v[PEER_NP], x0[PEER_N], x[PEER_N], ns[PEER_MAX_REPS];
    for (int i = 0; i < PEER_NP; ++i) v[i] = strtod(argv[5 + i], NULL);
    for (int i = 0; i < PEER_N; ++i) x0[i] = strtod(argv[5 + PEER_NP + i], NULL);
    peer_params P;
    peer_init(&P, v);
    for (int r = 0; r < reps; ++r) ns[r] = peer_run(&P, x0, n_steps, k_on, h, x);
    qsort(ns, (size_t)reps, sizeof ns[0], peer_cmp);
    for (int i = 0; i < PEER_N; ++i) printf("%.17g ", x[i]);
    printf("\n%.3f\n", ns[reps / 2]);
    return 0;
}
#endif
