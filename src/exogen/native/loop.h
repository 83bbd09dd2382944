/* The one RK4 step and the one run loop (docs/design.md section 7) over any model's closed-loop kernel.
 *
 * Plain C99, header only: exogen._native (src/exogen/native/loop.pxi) and the FMUs (exogen.fmu) compile
 * it. The reference q_d, qdot_d, qddot_d comes from one evaluator (reference.h) into the kernels'
 * `ref` input at t, t + h/2 and t + h. Hooks: the exact-delay history (exo_delay), the sampled-data
 * controller (exo_sampler), stored samples (exo_store) and the tracking metrics (exo_track); each NULL
 * when unused. No allocation, no globals: all state is in the arguments. */
#ifndef EXOGEN_LOOP_H
#define EXOGEN_LOOP_H

#include <math.h>

#include "metrics.h"
#include "reference.h"
#include "table.h"
#include "trig.h"

/* EXO_HOT (reference.h) marks the runtime's entry points (exo_trig_start, exo_advance and its function per
 * shape, exo_record_outputs), like the closed loops: exogen._native's build makes them GCC's target_clones,
 * a copy for x86-64-v3 and one for the baseline, the CPU's picked at load (so every path of a process runs
 * the same arithmetic). */

#define EXO_MAX_ANGLES (2 * EXO_MAX_JOINTS)

/* Exact delays: a ring of the plant's q_i, qdot_i at the step starts, for q_i(t - r_ij). */
typedef struct {
    int joints;
    long size;                   /* rows of the ring: max r / h + 3 */
    double *q, *w;               /* (size, joints) */
    const double *r;             /* r[i][j], (joints, 2): the record's delays */
    double q0[EXO_MAX_JOINTS];   /* q(0), held before t = 0 */
} exo_delay;

/* The sampled-data hook: the embedded controller every n_sub steps on measured angles, its torque held. */
typedef struct {
    long n_sub;                  /* plant steps per controller sample */
    int joints, u_index;         /* u_index: first entry of the held torque in the driven plant's state */
    void *ctrl;                  /* the controller's state and parameters (NAME_controller, _params) */
    const void *cparams;
    exo_ctrl_step_fn step;
    exo_ctrl_log_fn log;
    const double *noise;         /* (samples, joints) angle noise */
    double quantum;              /* encoder resolution (0: none) */
    const exo_reference *ref;    /* the reference the controller tracks (reference.h) */
    int status;                  /* the last sample's status (NAME_OK, ...) */
    long faults;                 /* samples whose status was not OK */
} exo_sampler;

/* One closed loop of one model: its kernel, its reference, its parameters. The kernel's trig input: sin
 * and cos of each angle state angles[j]; its ref input: the reference (reference.h); its params: the
 * constants of the record p (consts, into the work buffer by exo_trig_start: exo_consts_at). */
typedef struct {
    exo_loop_fn f;
    exo_consts_fn consts;
    const exo_reference *ref;    /* q_d, qdot_d, qddot_d of the kernels' ref input */
    const void *p;               /* the parameter record */
    int n_consts;                /* consts(NULL, NULL) */
    int n, n_out;                /* state entries, recorded outputs */
    int n_angles, angles[EXO_MAX_ANGLES];
    double h;
    long k_on;                   /* first step with the disturbance on */
    exo_delay *delay;            /* NULL: the Taylor (or no) delay, in the kernel */
} exo_system;

/* Stored samples: every decimate-th step's time, state, outputs (and the sampler's log). */
typedef struct {
    long decimate, count;
    double *t, *x, *y, *log;     /* (samples,), (samples, n), (samples, n_out) or NULL, (samples, n_log) or NULL */
    int n_log;
} exo_store;

/* Tracking-error metrics of one run: e = q_i - q_d,i at every step (metrics.h). */
typedef struct {
    int joints;
    int q_index[EXO_MAX_JOINTS], qd_index[EXO_MAX_JOINTS];   /* state entry of q_i, output entry of q_d,i */
    double e[EXO_MAX_JOINTS], prev[EXO_MAX_JOINTS];
    double *met;                 /* 6 joints: IAE, ISE, SSE, then the same over t >= t_on */
} exo_track;

/* The work buffer of exo_advance: k1, outputs, k2, k3, k4, stage state, qdel, then the reference
 * [at t | at t + h/2 | at t + h], 3 joints each (exo_ref_at), then the kernel's constants (exo_consts_at). */
static inline long exo_work_size(int n, int n_out, int joints, int n_consts)
{
    return 5L * n + n_out + 11L * joints + n_consts;
}

/* The reference slots of the work buffer: at t, then t + h/2, then t + h. */
static inline double *exo_ref_at(const exo_system *s, double *work)
{
    return work + 5 * s->n + s->n_out + 2 * s->ref->joints;
}

/* The kernel's constants in the work buffer, after the reference's 3 x 3 joints (exo_trig_start computes
 * them from the record). */
static inline double *exo_consts_at(const exo_system *s, double *work)
{
    return exo_ref_at(s, work) + 9 * s->ref->joints;
}

/* The trig buffer a run carries from step to step: the kernel's trig at t, t + h/2 and t + h; then, for a
 * sine reference, sin and cos of freq_i t and their rotations by h/2 and h (trig.h exo_rotation). */
static inline long exo_trig_size(int n_angles, int joints)
{
    return 3L * 2L * n_angles + 6L * joints;
}

/* dst[0 .. n - 1] = src[...], value by value: the values were just stored one by one, and a wider load of
 * them (memcpy's) would wait for those stores to retire. */
static inline void exo_copy(int n, const double *restrict src, double *restrict dst)
{
    for (int i = 0; i < n; ++i)
        dst[i] = src[i];
}

/* The sine reference's carried sin and cos, at t, by libm, and its ref slot from them. */
static inline void exo_sine_at(const exo_system *s, double t, double *trig, double *ref)
{
    double *sc = trig + 6 * s->n_angles;
    exo_reference_sincos(s->ref, t, sc);
    exo_reference_sine_sc(s->ref, sc, ref);
}

/* The reference at t + h/2 and t + h from the slot at t: a sine's by rotating its carried sin and cos
 * (exactly as the SIMD lanes do), any other kind by its evaluator. */
static inline void exo_reference_stages(const exo_system *s, const int J, double t, double *trig, double *ref_half,
                                        double *ref_end)
{
    if (s->ref->kind != EXO_REF_SINE) {
        exo_reference_eval(s->ref, t + 0.5 * s->h, ref_half);
        exo_reference_eval(s->ref, t + s->h, ref_end);
        return;
    }
    double *sc = trig + 6 * s->n_angles, *rot = sc + 2 * J, sc_half[2 * EXO_MAX_JOINTS], sc_end[2 * EXO_MAX_JOINTS];
    exo_rotate(1, J, sc, rot, sc_half);
    exo_rotate(1, J, sc, rot + 2 * J, sc_end);
    const exo_reference *r = s->ref;
    exo_reference_sine_rows(1, J, r->amp, r->freq, r->offset, sc_half, ref_half);
    exo_reference_sine_rows(1, J, r->amp, r->freq, r->offset, sc_end, ref_end);
    exo_copy(2 * J, sc_end, sc);
}

/* The kernel's trig at (t, x) by libm. */
static inline void exo_trig_at(const exo_system *s, const double *x, double *trig)
{
    exo_sincos_rows(1, s->n_angles, s->angles, x, trig);
}

/* The carried values at (t, x) by libm: the angles' sin and cos, and a sine reference's sin and cos of
 * freq_i t with its ref slot (every EXO_REFRESH steps; the addition formula in between). */
static inline void exo_refresh(const exo_system *s, double t, const double *x, double *trig, double *ref)
{
    exo_trig_at(s, x, trig);
    if (s->ref->kind == EXO_REF_SINE)
        exo_sine_at(s, t, trig, ref);
}

/* A run's constants, trig buffer and reference at step k and state x (before its first step, and after x
 * or the record is changed from outside): the kernel's constants, exo_refresh, a sine's rotations by h/2
 * and h, any other kind by its evaluator. */
EXO_HOT static inline void exo_trig_start(const exo_system *s, long k, const double *x, double *trig, double *work)
{
    const double t = (double)k * s->h;
    s->consts(s->p, exo_consts_at(s, work));
    exo_refresh(s, t, x, trig, exo_ref_at(s, work));
    if (s->ref->kind != EXO_REF_SINE) {
        exo_reference_eval(s->ref, t, exo_ref_at(s, work));
        return;
    }
    double quarter[2 * EXO_MAX_JOINTS], half[2 * EXO_MAX_JOINTS], full[2 * EXO_MAX_JOINTS];
    double *rot = trig + 6 * s->n_angles + 2 * s->ref->joints;
    exo_reference_sincos(s->ref, 0.25 * s->h, quarter);
    exo_reference_sincos(s->ref, 0.5 * s->h, half);
    exo_reference_sincos(s->ref, s->h, full);
    exo_rotation(1, s->ref->joints, quarter, half, rot);
    exo_rotation(1, s->ref->joints, half, full, rot + 2 * s->ref->joints);
}

/* q_i(s) from the ring (steps up to k): cubic Hermite on q and qdot; q_i(0) before t = 0.
 * A time past step k (a delay shorter than the stage offset) reads step k. */
static inline double exo_hermite(const exo_delay *d, int i, long k, double h, double s)
{
    if (s <= 0.0)
        return d->q0[i];
    const long m = (long)floor(s / h);
    const int J = d->joints;
    if (m >= k)
        return d->q[(k % d->size) * J + i];
    const long a = (m % d->size) * J + i, b = ((m + 1) % d->size) * J + i;
    const double th = s / h - (double)m, th2 = th * th, th3 = th2 * th;
    return (2 * th3 - 3 * th2 + 1) * d->q[a] + (th3 - 2 * th2 + th) * h * d->w[a]
           + (-2 * th3 + 3 * th2) * d->q[b] + (th3 - th2) * h * d->w[b];
}

/* qdel[2 i + j] = q_i(t - r_ij) from the history, or NULL without exact delays. */
static inline const double *exo_qdel(const exo_system *s, long k, double t, double *qdel)
{
    const exo_delay *d = s->delay;
    if (d == NULL)
        return NULL;
    for (int i = 0; i < d->joints; ++i)
        for (int j = 0; j < 2; ++j)
            qdel[2 * i + j] = exo_hermite(d, i, k, s->h, t - d->r[2 * i + j]);
    return qdel;
}

/* A stage's state: xs = x + a k (restrict: the loop vectorises). */
static inline void exo_stage(int n, const double *restrict x, double a, const double *restrict k, double *restrict xs)
{
    for (int i = 0; i < n; ++i)
        xs[i] = x[i] + a * k[i];
}

/* RK4's update x <- x + h/6 (k1 + 2 k2 + 2 k3 + k4), the old x kept in x0; 1 if every new entry is finite
 * (the sum of x - x over the entries: 0, or NaN when one is not; the SIMD lanes' check). */
static inline int exo_combine(int n, double h, const double *restrict k1, const double *restrict k2,
                              const double *restrict k3, const double *restrict k4, double *restrict x,
                              double *restrict x0)
{
    double bad = 0.0;
    for (int i = 0; i < n; ++i) {
        x0[i] = x[i];
        x[i] = x[i] + (h / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        bad += x[i] - x[i];
    }
    return bad == 0.0;
}

/* Classical RK4 from step k: x <- x + h/6 (k1 + 2 k2 + 2 k3 + k4). 0 if the new state is not finite.
 * Stage 1 also records the outputs at the step's start into out (NULL: none; the store's row itself, so
 * that they are written once). trig (exo_trig_size): the
 * kernel's trig at step k's (t, x) on entry, at step k + 1's on return. Every EXO_REFRESH steps it comes
 * from libm; otherwise, and at the stages, by the addition formula from the step's start. The reference
 * slots (exo_ref_at): at t on entry, at t + h on return. Stages 2 and 3 share t + h/2. */
static inline int exo_rk4_shaped(const exo_system *s, const int n, const int A, const int J, long k, double *x,
                                  double *work, double *trig, double *out)
{
    const int m = 2 * A, R = 3 * J;
    double *k1 = work, *k2 = work + n + s->n_out, *k3 = k2 + n, *k4 = k3 + n, *xs = k4 + n, *qdel = xs + n;
    double *trig_half = trig + m, *trig_end = trig_half + m;
    double *ref = exo_ref_at(s, work), *ref_half = ref + R, *ref_end = ref_half + R;
    const double *angles0 = trig, *c = exo_consts_at(s, work);
    const double h = s->h, half = 0.5 * s->h, t = (double)k * s->h;
    const int on = k >= s->k_on;
    if (k % EXO_REFRESH == 0)
        exo_refresh(s, t, x, trig, ref);
    s->f(t, x, c, on, trig, ref, exo_qdel(s, k, t, qdel), k1, out);
    exo_reference_stages(s, J, t, trig, ref_half, ref_end);
    exo_stage(n, x, half, k1, xs);
    exo_sincos_from(1, A, s->angles, x, xs, angles0, trig_half);
    s->f(t + half, xs, c, on, trig_half, ref_half, exo_qdel(s, k, t + half, qdel), k2, NULL);
    exo_stage(n, x, half, k2, xs);
    exo_sincos_from(1, A, s->angles, x, xs, angles0, trig_half);
    s->f(t + half, xs, c, on, trig_half, ref_half, exo_qdel(s, k, t + half, qdel), k3, NULL);
    exo_stage(n, x, h, k3, xs);
    exo_sincos_from(1, A, s->angles, x, xs, angles0, trig_end);
    s->f(t + h, xs, c, on, trig_end, ref_end, exo_qdel(s, k, t + h, qdel), k4, NULL);
    const int finite = exo_combine(n, h, k1, k2, k3, k4, x, xs);
    if ((k + 1) % EXO_REFRESH != 0)
        exo_sincos_from(1, A, s->angles, xs, x, angles0, trig_end);
    exo_copy(m, trig_end, trig);
    exo_copy(R, ref_end, ref);
    return finite;
}

/* The shapes (state entries, angle states, joints) the build specialises the step for, EXO_SHAPES(X) = X(n, A,
 * J) ...: generated/exo_shapes.h lists every closed loop's (exogen._native), an FMU its one. A system of another
 * shape runs the same steps with its sizes read at run time. */
#ifndef EXO_SHAPES
#define EXO_SHAPES(X)
#endif
#define EXO_IS_SHAPE(N, A, J) (s->n == (N) && s->n_angles == (A) && s->ref->joints == (J))

/* One RK4 step (exo_rk4_shaped) with constant sizes when EXO_SHAPES lists the system's shape. */
#define EXO_SHAPE_STEP(N, A, J) \
    if (EXO_IS_SHAPE(N, A, J))  \
        return exo_rk4_shaped(s, (N), (A), (J), k, x, work, trig, out);
static inline int exo_rk4_step(const exo_system *s, long k, double *x, double *work, double *trig, double *out)
{
    EXO_SHAPES(EXO_SHAPE_STEP)
    return exo_rk4_shaped(s, s->n, s->n_angles, s->ref->joints, k, x, work, trig, out);
}

/* The outputs at step k's state without stepping (the last sample; the Stepper's outputs()), at work + n.
 * At a refresh step the trig comes from libm first, as exo_rk4_step's would. */
EXO_HOT static inline void exo_record_outputs(const exo_system *s, long k, const double *x, double *work, double *trig)
{
    const double t = (double)k * s->h;
    if (k % EXO_REFRESH == 0)
        exo_refresh(s, t, x, trig, exo_ref_at(s, work));
    s->f(t, x, exo_consts_at(s, work), k >= s->k_on, trig, exo_ref_at(s, work), exo_qdel(s, k, t, work + 5 * s->n + s->n_out), work,
         work + s->n);
}

/* One controller sample at step k: measure, the reference at t = k h, step, hold the torque. */
static inline void exo_sample(exo_sampler *smp, long k, double h, double *x)
{
    double q[EXO_MAX_JOINTS] = {0}, w[EXO_MAX_JOINTS] = {0}, qd[3 * EXO_MAX_JOINTS] = {0};
    double tau[EXO_MAX_JOINTS];
    const int J = smp->joints;
    const long j = k / smp->n_sub;       /* the noise has a row per sample (the caller checks the count) */
    const double t = (double)k * h;
    for (int i = 0; i < J; ++i) {
        q[i] = x[2 * i] + smp->noise[j * J + i];
        if (smp->quantum > 0)
            q[i] = smp->quantum * floor(q[i] / smp->quantum + 0.5);
        w[i] = x[2 * i + 1];
    }
    exo_reference_eval(smp->ref, t, qd);
    smp->status = smp->step(smp->ctrl, smp->cparams, q, w, qd, qd + J, qd + 2 * J, tau);
    if (smp->status != 0)
        smp->faults += 1;
    for (int i = 0; i < J; ++i)
        x[smp->u_index + i] = tau[i];
}

/* Add step k to a run's metrics: e = q - q_d from the state at the step's start and its outputs. */
static inline void exo_track_step(exo_track *tr, const double *out, long k, long k_on, double h)
{
    const double on = k >= k_on ? 1.0 : 0.0, after = k > k_on ? 1.0 : 0.0;
    for (int i = 0; i < tr->joints; ++i)
        tr->e[i] -= out[tr->qd_index[i]];
    exo_metrics_step(1, tr->joints, k > 0, h, tr->e, tr->prev, &on, &after, tr->met);
}

static inline void exo_remember(exo_delay *d, long k, const double *x)
{
    for (int i = 0; i < d->joints; ++i) {
        d->q[(k % d->size) * d->joints + i] = x[2 * i];
        d->w[(k % d->size) * d->joints + i] = x[2 * i + 1];
    }
}

/* Steps k .. k_end - 1 of a run of n_steps (k_end = n_steps + 1 also records the last sample), of a system
 * of n state entries, A angle states and J joints. Per step: the sampler's hook, the history, the stored
 * sample and the metrics' error at the step's start, then one exo_rk4_shaped. Returns the step after the
 * last one taken, or -(k + 1) when step k produced a non-finite state (nothing is stored after it). */
static inline long exo_advance_shaped(const exo_system *s, const int n, const int A, const int J, double *x, long k,
                                      long k_end, long n_steps, exo_store *st, exo_track *tr, exo_sampler *smp,
                                      double *work, double *trig)
{
    while (k < k_end) {
        if (smp != NULL && k % smp->n_sub == 0)
            exo_sample(smp, k, s->h, x);
        if (s->delay != NULL)
            exo_remember(s->delay, k, x);
        const int store = st != NULL && k % st->decimate == 0;
        if (store) {
            exo_copy(n, x, st->x + st->count * n);
            st->t[st->count] = (double)k * s->h;
        }
        if (tr != NULL)
            for (int i = 0; i < tr->joints; ++i)
                tr->e[i] = x[tr->q_index[i]];
        /* the outputs straight into the stored row (a copy of them would wait for their stores), else the work
         * buffer's slot when the metrics need them */
        double *out = store && st->y != NULL ? st->y + st->count * s->n_out : tr != NULL ? work + n : NULL;
        int finite = 1;
        if (k == n_steps) {
            exo_record_outputs(s, k, x, work, trig);
            if (out != NULL && out != work + n)
                exo_copy(s->n_out, work + n, out);
        } else {
            finite = exo_rk4_shaped(s, n, A, J, k, x, work, trig, out);
        }
        if (store) {
            if (st->log != NULL)
                smp->log(smp->ctrl, st->log + st->count * st->n_log);
            st->count += 1;
        }
        if (tr != NULL)
            exo_track_step(tr, out, k, s->k_on, s->h);
        if (!finite)
            return -(k + 1);
        k += 1;
    }
    return k;
}

/* exo_advance_shaped with constant sizes, a function per shape that EXO_SHAPES lists (its loops unrolled). */
#if defined(__GNUC__)
#define EXO_NOINLINE __attribute__((noinline))
#else
#define EXO_NOINLINE
#endif
#define EXO_SHAPE_FN(N, A, J)                                                                                    \
    EXO_HOT EXO_NOINLINE static long exo_advance_##N##_##A##_##J(const exo_system *s, double *x, long k,         \
                                                                  long k_end, long n_steps, exo_store *st,         \
                                                                  exo_track *tr, exo_sampler *smp, double *work,   \
                                                                  double *trig)                                    \
    {                                                                                                            \
        return exo_advance_shaped(s, (N), (A), (J), x, k, k_end, n_steps, st, tr, smp, work, trig);              \
    }
EXO_SHAPES(EXO_SHAPE_FN)

/* The steps of exo_advance_shaped: by the function of the system's shape when EXO_SHAPES lists it, with the
 * sizes read at run time otherwise. */
#define EXO_SHAPE_CASE(N, A, J) \
    if (EXO_IS_SHAPE(N, A, J))  \
        return exo_advance_##N##_##A##_##J(s, x, k, k_end, n_steps, st, tr, smp, work, trig);
EXO_HOT static inline long exo_advance(const exo_system *s, double *x, long k, long k_end, long n_steps, exo_store *st,
                                       exo_track *tr, exo_sampler *smp, double *work, double *trig)
{
    EXO_SHAPES(EXO_SHAPE_CASE)
    return exo_advance_shaped(s, s->n, s->n_angles, s->ref->joints, x, k, k_end, n_steps, st, tr, smp, work, trig);
}

#endif
