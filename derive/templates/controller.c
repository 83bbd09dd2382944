${BANNER}#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>

/* One source for both precisions: double, or float where EXO_SINGLE is defined (${ns}_controller_f32.c
 * defines it). CTRL_(x) is the name x of this precision's API (${ns}_x or ${ns}_f32_x), CTRL_C(X) its
 * constant X (${NS}_X or ${NS}_F32_X). */
#ifdef EXO_SINGLE
#include "${ns}_controller_f32.h"
#define CTRL_(name) ${ns}_f32_##name
#define CTRL_C(name) ${NS}_F32_##name
#else
#include "${ns}_controller.h"
#define CTRL_(name) ${ns}_##name
#define CTRL_C(name) ${NS}_##name
#endif

/* The rest of this file is derive/templates/controller.c as written, but for the model's kernels, copies and reset. */
#ifdef EXO_SINGLE
#define CTRL_R(x) x##F                  /* a literal of the precision: 1.0F */
#define CTRL_SIN sinf
#define CTRL_COS cosf
#define CTRL_EXP_MASK 0x7F800000u       /* the IEEE 754 exponent bits */
typedef uint32_t ctrl_bits;
#else
#define CTRL_R(x) x
#define CTRL_SIN sin
#define CTRL_COS cos
#define CTRL_EXP_MASK 0x7FF0000000000000u
typedef uint64_t ctrl_bits;
#endif
#define CTRL_N CTRL_C(JOINTS)
#define CTRL_N_OBS CTRL_C(N_OBS)

typedef CTRL_(real) ctrl_real;
typedef CTRL_(controller_params) ctrl_params;
typedef CTRL_(controller) ctrl_state;
typedef CTRL_(status) ctrl_status;

${KERNELS}
${COPIES}
/* Observer state derivative ds[CTRL_N_OBS] at s: HGO (27) or filtered HGO with the DO (12), or the DO alone
 * on the measurements (qm, wm); the torque held at u. */
static void ctrl_observe(const ctrl_params *p, const ctrl_real *s, const ctrl_real *qm, const ctrl_real *wm,
                         const ctrl_real *u, ctrl_real *ds)
{
    if (p->config == CTRL_C(CTRL_DO)) {
        ctrl_obs_do(s, qm, wm, u, p, ds);
    } else if (p->observer == CTRL_C(FILTERED_HGO)) {
        ctrl_obs_fhgo(s, qm, wm, u, p, ds);
    } else {
        ctrl_obs_hgo(s, qm, wm, u, p, ds);
    }
}

/* The observers over one sample period Ts from src into dst, torque u held: RK4 or forward Euler. */
static void ctrl_advance(const ctrl_params *p, const ctrl_real *qm, const ctrl_real *wm, const ctrl_real *u,
                         const ctrl_real *src, ctrl_real *dst)
{
    ctrl_real k1[CTRL_N_OBS], k2[CTRL_N_OBS], k3[CTRL_N_OBS], k4[CTRL_N_OBS], xs[CTRL_N_OBS];
    const ctrl_real h = p->Ts;
    const ctrl_real half = h / 2;
    int i;
    ctrl_observe(p, src, qm, wm, u, k1);
    if (p->method == CTRL_C(EULER)) {
        for (i = 0; i < CTRL_N_OBS; ++i) {
            dst[i] = src[i] + h * k1[i];
        }
        return;
    }
    for (i = 0; i < CTRL_N_OBS; ++i) {
        xs[i] = src[i] + half * k1[i];
    }
    ctrl_observe(p, xs, qm, wm, u, k2);
    for (i = 0; i < CTRL_N_OBS; ++i) {
        xs[i] = src[i] + half * k2[i];
    }
    ctrl_observe(p, xs, qm, wm, u, k3);
    for (i = 0; i < CTRL_N_OBS; ++i) {
        xs[i] = src[i] + h * k3[i];
    }
    ctrl_observe(p, xs, qm, wm, u, k4);
    for (i = 0; i < CTRL_N_OBS; ++i) {
        dst[i] = src[i] + (h / 6) * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
}

/* The state feedback's torque (docs/state-feedback.md): tau = u_eq - K (x - x_eq), minus M tauhat (17)
 * with do_ff; with FEEDFORWARD_REFERENCE x_eq = (q_d, qdot_d) and u_eq = M(q_d) qddot_d + c(q_d, qdot_d) +
 * G(q_d) (eq. 1): the flatness kernel (19) at the reference with tauhat = 0, where v = qddot_d. */
static void ctrl_state_feedback(const ctrl_params *p, const ctrl_real *x, const ctrl_real *const ref[3],
                                const ctrl_real *tauhat_d, ctrl_real *out)
{
    ctrl_real xe[2 * CTRL_N], ue[CTRL_N], zero[CTRL_N];
    const int track = p->feedforward == CTRL_C(FEEDFORWARD_REFERENCE);
    int i, j;
    for (i = 0; i < CTRL_N; ++i) {
        xe[2 * i] = track ? ref[0][i] : p->x_eq[2 * i];
        xe[2 * i + 1] = track ? ref[1][i] : p->x_eq[2 * i + 1];
        ue[i] = p->u_eq[i];
        zero[i] = 0;
    }
    if (track) {
        ctrl_flatness(xe, zero, ref[0], ref[1], ref[2], p, ue);
    }
    for (i = 0; i < CTRL_N; ++i) {
        ctrl_real t = ue[i];
        for (j = 0; j < 2 * CTRL_N; ++j) {
            t -= p->K[i * 2 * CTRL_N + j] * (x[j] - xe[j]);
        }
        out[i] = p->do_ff ? t - tauhat_d[i] : t;
    }
}

/* Estimates (12, 17) at the controller's view of the state (the estimates with an HGO, the measurements
 * otherwise), then the law: the flatness torque (18-19, 28-29) at that view, or the state feedback at its
 * x (the measurements or the estimates, p->feedback); clipped to the limit: 1 if any joint clipped. */
static int ctrl_law(const ctrl_params *p, const ctrl_real *s, const ctrl_real *qm, const ctrl_real *wm,
                    const ctrl_real *const ref[3], ctrl_real *tauhat, ctrl_real *tauhat_d, ctrl_real *tau)
{
    ctrl_real xm[2 * CTRL_N], out[2 * CTRL_N];
    const int nominal = p->config == CTRL_C(CTRL_NOMINAL);
    const int measured = nominal || p->config == CTRL_C(CTRL_DO);
    const int sf = p->law == CTRL_C(STATE_FEEDBACK);
    int i, sat = 0;
    for (i = 0; i < CTRL_N; ++i) {   /* the measured state (qdot_meas is NULL where no law reads it) */
        xm[2 * i] = qm[i];
        xm[2 * i + 1] = wm != NULL ? wm[i] : 0;
    }
    ctrl_estimates(measured ? xm : s, s + 2 * CTRL_N, p, out);
    for (i = 0; i < CTRL_N; ++i) {
        tauhat[i] = nominal ? 0 : out[i];
        tauhat_d[i] = nominal ? 0 : out[CTRL_N + i];
    }
    if (sf) {
        ctrl_state_feedback(p, p->feedback == CTRL_C(FEEDBACK_STATE) ? xm : s, ref, tauhat_d, out);
    } else {
        ctrl_flatness(measured ? xm : s, tauhat, ref[0], ref[1], ref[2], p, out);
    }
    for (i = 0; i < CTRL_N; ++i) {
        const ctrl_real lim = p->tau_max[i];
        const ctrl_real t = out[i];
        sat |= (t > lim) | (t < -lim);
        tau[i] = t > lim ? lim : (t < -lim ? -lim : t);
    }
    return sat;
}

/* 1 if x[0..m-1] are all finite: no entry has the IEEE 754 exponent of all ones (inf, NaN). A test of the
 * bits through a union (C99 6.5.2.3), not isfinite(): -ffast-math and -ffinite-math-only let a compiler
 * fold isfinite() to 1, never an integer mask. */
static int ctrl_finite(const ctrl_real *x, int m)
{
    union {
        ctrl_real f;
        ctrl_bits u;
    } b;
    int i, ok = 1;
    for (i = 0; i < m; ++i) {
        b.f = x[i];
        ok &= (b.u & CTRL_EXP_MASK) != CTRL_EXP_MASK;
    }
    return ok;
}

void CTRL_(controller_reset)(ctrl_state *c, const ctrl_params *p, const ctrl_real q[CTRL_N])
{
    /* qhat = q, what = 0, z = -alpha what = 0 (tauhat(0) = 0), eta = 0; no torque applied yet */
    (void)p;
${RESET}    c->k = 0;
}

void CTRL_(controller_init)(ctrl_state *c, const ctrl_params *p, const ctrl_real q0[CTRL_N])
{
    CTRL_(controller_reset)(c, p, q0);
}

ctrl_status CTRL_(controller_step)(ctrl_state *c, const ctrl_params *p, const ctrl_real q_meas[CTRL_N],
    const ctrl_real qdot_meas[CTRL_N], const ctrl_real q_d[CTRL_N], const ctrl_real qdot_d[CTRL_N],
    const ctrl_real qddot_d[CTRL_N], ctrl_real tau_out[CTRL_N])
{
    ctrl_real s[CTRL_N_OBS], tau[CTRL_N], tauhat[CTRL_N], tauhat_d[CTRL_N];
    const ctrl_real *const ref[3] = {q_d, qdot_d, qddot_d};
    const int full = p->config == CTRL_C(CTRL_NOMINAL) || p->config == CTRL_C(CTRL_DO) ||   /* reads qdot_meas */
                     (p->law == CTRL_C(STATE_FEEDBACK) && p->feedback == CTRL_C(FEEDBACK_STATE));
    int i, sat, ok;
    ok = ctrl_finite(q_meas, CTRL_N) &&
         (!full || (qdot_meas != NULL && ctrl_finite(qdot_meas, CTRL_N)));   /* NULL where read: bad */
    if (!ok) {
        ctrl_copy_joints(tau_out, c->tau);   /* hold the last good torque */
        return CTRL_C(BAD_MEASUREMENT);
    }
    if (c->k > 0 && p->config != CTRL_C(CTRL_NOMINAL)) {
        ctrl_advance(p, q_meas, qdot_meas, c->tau, c->s, s);
    } else {
        ctrl_copy_obs(s, c->s);
        if (p->config == CTRL_C(CTRL_DO)) {
            for (i = 0; i < CTRL_N; ++i) {
                s[2 * CTRL_N + i] = -p->alpha[i] * qdot_meas[i];   /* tauhat(0) = 0 at the measured qdot */
            }
        }
    }
    sat = ctrl_law(p, s, q_meas, qdot_meas, ref, tauhat, tauhat_d, tau);
    ok = ctrl_finite(s, CTRL_N_OBS) & ctrl_finite(tau, CTRL_N) & ctrl_finite(tauhat, CTRL_N) &
         ctrl_finite(tauhat_d, CTRL_N);
    if (!ok) {
        ctrl_copy_joints(tau_out, c->tau);   /* c untouched: the state as before this step */
        return CTRL_C(BAD_STATE);
    }
    ctrl_copy_obs(c->s, s);
    ctrl_copy_joints(c->tau, tau);
    ctrl_copy_joints(c->tauhat, tauhat);
    ctrl_copy_joints(c->tauhat_d, tauhat_d);
    ctrl_copy_joints(tau_out, tau);
    c->k += c->k < LONG_MAX;   /* stops at LONG_MAX (24 days at 1 kHz with a 32-bit long): no overflow */
    return sat ? CTRL_C(SATURATED) : CTRL_C(OK);
}

void CTRL_(controller_sine_reference)(ctrl_real t, const ctrl_real amp[CTRL_N], const ctrl_real freq[CTRL_N],
    const ctrl_real offset[CTRL_N], ctrl_real q_d[CTRL_N], ctrl_real qdot_d[CTRL_N], ctrl_real qddot_d[CTRL_N])
{
    int i;
    for (i = 0; i < CTRL_N; ++i) {
        const ctrl_real sn = CTRL_SIN(freq[i] * t);
        const ctrl_real cs = CTRL_COS(freq[i] * t);
        q_d[i] = amp[i] * sn + offset[i];
        qdot_d[i] = amp[i] * freq[i] * cs;
        qddot_d[i] = -amp[i] * freq[i] * freq[i] * sn;
    }
}
