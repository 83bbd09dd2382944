/* The passive plant, tau = 0 (docs/design.md section 2, eq. 1): PyDy's generated C in the common RK4 loop
 * (bench/peers/rk4_loop.h) against exogen's passive closed loop in exogen's own loop (loop.h exo_advance),
 * in one executable built with one set of flags by bench/passive_pydy.py, which writes pydy_rhs.c (PyDy's
 * `evaluate`: the mass matrix and forcing of sympy.physics.mechanics' KanesMethod) and defines
 *   PEER_DOF       joints n
 *   MODEL_PARAMS   NAME_params, MODEL_PASSIVE NAME_passive_lagrangian (and its NAME_passive_lagrangian_constants),
 *                  MODEL_KERNELS "NAME_kernels.h"
 *   MODEL_NOUT     the closed loops' recorded outputs, MODEL_ANGLES {the passive loop's angle states}
 * PyDy's state is [theta_1..n, u_1..n] (relative link angles about z, their rates); exogen's is
 * [q1, q1dot, ..]; bench/passive_pydy.py maps one to the other (theta_j = s_j q_j + rest_j).
 *
 * usage: EXE MODE PARAMS H STEPS ROUNDS C_1..C_(4n+1) X_1..X_2n Y_1..Y_2n
 *   PARAMS: a file with exogen's parameter record (NAME_params, exactly its size); C: PyDy's constants
 *   m, l, d, I per link, g; X: exogen's initial state; Y: PyDy's.
 * MODE
 *   final             both loops STEPS steps: PyDy's final state, then exogen's (one line each)
 *   time              ROUNDS interleaved rounds of the four measures below: CPU ns per right-hand side,
 *                     medians, then the median of the rounds' exogen loop / PyDy loop ratios, then the
 *                     last round's final states (PyDy's, exogen's)
 *   count:WHAT        one run of WHAT (pydy_loop, exo_loop: STEPS RK4 steps; pydy_rhs, exo_kernel: 4 STEPS
 *                     calls) for callgrind, whose toggles are WHAT's run_* function
 *   pydy_rhs, exo_rhs read states (2n numbers a line) from stdin; print the right-hand side of each
 */
#define _POSIX_C_SOURCE 199309L
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define evaluate pydy_evaluate
#include "pydy_rhs.c"
#undef evaluate

#include "exo_shapes.h"          /* exogen's loop specialised for the models' shapes, as exogen._native builds it */
#include "loop.h"
#include MODEL_KERNELS

#define PEER_N (2 * PEER_DOF)
#define PEER_NC (4 * PEER_DOF + 1)
#define RING 64                 /* precomputed inputs of the kernels called alone (a power of two) */
#define MAX_ROUNDS 201
#define N_ANGLES PEER_DOF
#define MAX_CONSTS 512          /* the passive loop's constants (NAME_LOOP_constants), at most */
#define WORK (5 * PEER_N + MODEL_NOUT + 11 * PEER_DOF + MAX_CONSTS)
#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)
#define TRIG (6 * N_ANGLES + 6 * PEER_DOF)

typedef struct {
    double c[PEER_NC];
} peer_params;

/* udot = M^-1 F: the adjugate for n = 2, LDL^T (in place on M) otherwise, as exogen's kernels solve. */
static void peer_solve(double *M, const double *F, double *udot)
{
#if PEER_DOF == 2
    const double inv = 1.0 / (M[0] * M[3] - M[1] * M[2]);
    udot[0] = (M[3] * F[0] - M[1] * F[1]) * inv;
    udot[1] = (M[0] * F[1] - M[2] * F[0]) * inv;
#else
    const int n = PEER_DOF;
    for (int j = 0; j < n; ++j) {
        for (int k = 0; k < j; ++k)
            M[j * n + j] -= M[j * n + k] * M[j * n + k] * M[k * n + k];
        for (int i = j + 1; i < n; ++i) {
            double a = M[i * n + j];
            for (int k = 0; k < j; ++k)
                a -= M[i * n + k] * M[j * n + k] * M[k * n + k];
            M[i * n + j] = a / M[j * n + j];
        }
    }
    for (int i = 0; i < n; ++i) {
        udot[i] = F[i];
        for (int k = 0; k < i; ++k)
            udot[i] -= M[i * n + k] * udot[k];
    }
    for (int i = n - 1; i >= 0; --i) {
        udot[i] /= M[i * n + i];
        for (int k = i + 1; k < n; ++k)
            udot[i] -= M[k * n + i] * udot[k];
    }
#endif
}

/* PyDy's right-hand side: thetadot = u, udot = M^-1 F (PyDy's evaluate takes non-const arrays and
 * writes only its outputs). */
static void peer_rhs(const peer_params *P, double t, const double *x, double on, double *dx)
{
    double M[PEER_DOF * PEER_DOF], F[PEER_DOF];
    (void)t;
    (void)on;
    pydy_evaluate((double *)P->c, (double *)x, (double *)x + PEER_DOF, M, F);
    peer_solve(M, F, dx + PEER_DOF);
    for (int i = 0; i < PEER_DOF; ++i)
        dx[i] = x[PEER_DOF + i];
}

#define PEER_NO_MAIN
#include "peers/rk4_loop.h"

/* exogen's side: the passive closed loop, its reference, its work and trig buffers (loop.h); the loop's
 * constants (its parameter-only values) in the work buffer, as exo_trig_start computes them per run. */
typedef struct {
    exo_system s;
    exo_reference ref;
    double work[WORK], trig[TRIG];
} exo_side;

static double cpu_ns(void)
{
    struct timespec a;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &a);
    return (double)a.tv_sec * 1e9 + (double)a.tv_nsec;
}

static int exo_side_init(exo_side *e, const MODEL_PARAMS *p, double h)
{
    static const int angles[N_ANGLES] = MODEL_ANGLES;
    memset(e, 0, sizeof *e);
    e->ref.kind = EXO_REF_SINE;
    e->ref.joints = PEER_DOF;
    e->ref.amp = p->ref_amp;
    e->ref.freq = p->ref_freq;
    e->ref.offset = p->ref_offset;
    e->s.f = MODEL_PASSIVE;
    e->s.consts = CAT(MODEL_PASSIVE, _constants);
    e->s.n_consts = e->s.consts(NULL, NULL);
    e->s.ref = &e->ref;
    e->s.p = p;
    e->s.n = PEER_N;
    e->s.n_out = MODEL_NOUT;
    e->s.n_angles = N_ANGLES;
    for (int j = 0; j < N_ANGLES; ++j)
        e->s.angles[j] = angles[j];
    e->s.h = h;
    e->s.k_on = LONG_MAX;             /* no interaction, no load: the plant alone */
    e->s.delay = NULL;
    if (e->s.n_consts > MAX_CONSTS)
        return 0;
    e->s.consts(p, exo_consts_at(&e->s, e->work));
    return 1;
}

/* exogen's loop: n_steps RK4 steps of exo_advance (no stored samples, no metrics), as Stepper.step(n);
 * CPU ns per step, or -1 if the state stopped being finite. */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static double run_exo_loop(exo_side *e, const double *x0, long n_steps, double *x)
{
    memcpy(x, x0, sizeof(double) * PEER_N);
    exo_trig_start(&e->s, 0, x, e->trig, e->work);
    const double a = cpu_ns();
    const long k = exo_advance(&e->s, x, 0, n_steps, n_steps, NULL, NULL, NULL, e->work, e->trig);
    return k == n_steps ? (cpu_ns() - a) / (double)n_steps : -1.0;
}

/* exogen's passive kernel alone, `calls` times on RING precomputed states and their libm sin and cos (its
 * constants computed before). */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static double run_exo_kernel(exo_side *e, const double *X, const double *T, long calls, double *dx)
{
    const double *ref = exo_ref_at(&e->s, e->work), *c = exo_consts_at(&e->s, e->work), a = cpu_ns();
    for (long i = 0; i < calls; ++i) {
        const long r = i & (RING - 1);
        e->s.f(0.0, X + r * PEER_N, c, 0, T + r * 2 * N_ANGLES, ref, NULL, dx + r * PEER_N, NULL);
    }
    return (cpu_ns() - a) / (double)calls;
}

/* PyDy's right-hand side alone (its libm sin and cos inside), `calls` times on RING precomputed states. */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static double run_pydy_rhs(const peer_params *P, const double *Y, long calls, double *dy)
{
    const double a = cpu_ns();
    for (long i = 0; i < calls; ++i) {
        const long r = i & (RING - 1);
        peer_rhs(P, 0.0, Y + r * PEER_N, 0.0, dy + r * PEER_N);
    }
    return (cpu_ns() - a) / (double)calls;
}

/* The kernels' precomputed inputs: RING successive step starts of each loop from its initial state, the
 * exogen states' sin and cos by libm; D: their outputs. */
typedef struct {
    double X[RING * PEER_N], T[RING * 2 * N_ANGLES], Y[RING * PEER_N], D[RING * PEER_N];
} inputs;

static void fill_inputs(exo_side *e, const peer_params *P, const double *x0, const double *y0, double h,
                        inputs *in)
{
    double x[PEER_N], y[PEER_N];
    memcpy(x, x0, sizeof x);
    memcpy(y, y0, sizeof y);
    for (int r = 0; r < RING; ++r) {
        double *X = in->X + r * PEER_N, *Y = in->Y + r * PEER_N;
        memcpy(X, x, sizeof x);
        memcpy(Y, y, sizeof y);
        exo_trig_at(&e->s, X, in->T + r * 2 * N_ANGLES);
        run_exo_loop(e, X, 1, x);
        peer_run(P, Y, 1, LONG_MAX, h, y);
    }
}

static int cmp(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof v[0], cmp);
    return v[n / 2];
}

static void print_state(const double *x)
{
    for (int i = 0; i < PEER_N; ++i)
        printf("%.17g%s", x[i], i + 1 < PEER_N ? " " : "\n");
}

/* ROUNDS interleaved rounds; prints "NAME ns" per measure (per right-hand side) and "ratio R". */
static int time_rounds(exo_side *e, const peer_params *P, const double *x0, const double *y0, double h,
                       long steps, int rounds, inputs *in)
{
    double ns[4][MAX_ROUNDS], ratio[MAX_ROUNDS], x[PEER_N], y[PEER_N];
    fill_inputs(e, P, x0, y0, h, in);
    for (int r = 0; r < rounds; ++r) {
        ns[0][r] = peer_run(P, y0, steps, LONG_MAX, h, y) / 4.0;
        ns[1][r] = run_exo_loop(e, x0, steps, x) / 4.0;
        ns[2][r] = run_pydy_rhs(P, in->Y, 4 * steps, in->D);
        ns[3][r] = run_exo_kernel(e, in->X, in->T, 4 * steps, in->D);
        if (ns[1][r] < 0) {
            fprintf(stderr, "exogen's state stopped being finite\n");
            return 1;
        }
        ratio[r] = ns[1][r] / ns[0][r];
    }
    static const char *names[4] = {"pydy_loop", "exo_loop", "pydy_rhs", "exo_kernel"};
    for (int i = 0; i < 4; ++i)
        printf("%s %.3f\n", names[i], median(ns[i], rounds));
    printf("ratio %.4f\n", median(ratio, rounds));
    print_state(y);
    print_state(x);
    return 0;
}

/* count:WHAT: one run of WHAT alone (its run_* function is callgrind's toggle). */
static int count(const char *what, exo_side *e, const peer_params *P, const double *x0, const double *y0, double h,
                 long steps, inputs *in)
{
    double x[PEER_N];
    fill_inputs(e, P, x0, y0, h, in);
    if (strcmp(what, "pydy_loop") == 0)
        peer_run(P, y0, steps, LONG_MAX, h, x);
    else if (strcmp(what, "exo_loop") == 0)
        run_exo_loop(e, x0, steps, x);
    else if (strcmp(what, "pydy_rhs") == 0)
        run_pydy_rhs(P, in->Y, 4 * steps, in->D);
    else if (strcmp(what, "exo_kernel") == 0)
        run_exo_kernel(e, in->X, in->T, 4 * steps, in->D);
    else {
        fprintf(stderr, "count: WHAT is pydy_loop, exo_loop, pydy_rhs or exo_kernel, not %s\n", what);
        return 2;
    }
    return 0;
}

/* pydy_rhs / exo_rhs: the right-hand side of each state read from stdin (the kernel's trig by libm). */
static int rhs_lines(int exo, exo_side *e, const peer_params *P)
{
    double x[PEER_N], dx[PEER_N], trig[2 * N_ANGLES];
    for (;;) {
        for (int i = 0; i < PEER_N; ++i)
            if (scanf("%lf", &x[i]) != 1)
                return i == 0 ? 0 : 2;
        if (exo) {
            exo_trig_at(&e->s, x, trig);
            e->s.f(0.0, x, exo_consts_at(&e->s, e->work), 0, trig, exo_ref_at(&e->s, e->work), NULL, dx, NULL);
        } else {
            peer_rhs(P, 0.0, x, 0.0, dx);
        }
        print_state(dx);
    }
}

static int read_params(const char *path, MODEL_PARAMS *p)
{
    FILE *f = fopen(path, "rb");
    if (f == NULL)
        return 0;
    const size_t got = fread(p, 1, sizeof *p, f);
    const int extra = fgetc(f) != EOF;
    fclose(f);
    return got == sizeof *p && !extra;
}

int main(int argc, char **argv)
{
    if (argc != 6 + PEER_NC + 2 * PEER_N) {
        fprintf(stderr, "%s: expected MODE PARAMS H STEPS ROUNDS and %d numbers, got %d arguments\n", argv[0],
                PEER_NC + 2 * PEER_N, argc - 1);
        return 2;
    }
    MODEL_PARAMS p;
    if (!read_params(argv[2], &p)) {
        fprintf(stderr, "%s: %s is not a parameter record of %zu bytes\n", argv[0], argv[2], sizeof p);
        return 2;
    }
    const double h = strtod(argv[3], NULL);
    const long steps = atol(argv[4]);
    const int rounds = atoi(argv[5]);
    if (!(h > 0) || steps < 1 || rounds < 1 || rounds > MAX_ROUNDS) {
        fprintf(stderr, "%s: H > 0, STEPS >= 1 and ROUNDS 1..%d\n", argv[0], MAX_ROUNDS);
        return 2;
    }
    peer_params P;
    double x0[PEER_N], y0[PEER_N], x[PEER_N], y[PEER_N];
    for (int i = 0; i < PEER_NC; ++i)
        P.c[i] = strtod(argv[6 + i], NULL);
    for (int i = 0; i < PEER_N; ++i) {
        x0[i] = strtod(argv[6 + PEER_NC + i], NULL);
        y0[i] = strtod(argv[6 + PEER_NC + PEER_N + i], NULL);
    }
    exo_side e;
    inputs in;
    if (!exo_side_init(&e, &p, h)) {
        fprintf(stderr, "%s: the passive loop has more than %d constants\n", argv[0], MAX_CONSTS);
        return 2;
    }
    const char *mode = argv[1];
    if (strcmp(mode, "final") == 0) {
        peer_run(&P, y0, steps, LONG_MAX, h, y);
        if (run_exo_loop(&e, x0, steps, x) < 0)
            return 1;
        print_state(y);
        print_state(x);
        return 0;
    }
    if (strcmp(mode, "time") == 0)
        return time_rounds(&e, &P, x0, y0, h, steps, rounds, &in);
    if (strncmp(mode, "count:", 6) == 0)
        return count(mode + 6, &e, &P, x0, y0, h, steps, &in);
    if (strcmp(mode, "pydy_rhs") == 0 || strcmp(mode, "exo_rhs") == 0)
        return rhs_lines(mode[0] == 'e', &e, &P);
    fprintf(stderr, "%s: MODE is final, time, count:WHAT, pydy_rhs or exo_rhs, not %s\n", argv[0], mode);
    return 2;
}
