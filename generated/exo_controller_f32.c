/* Embedded sampled-data controller, single precision: HGO (27), DO (12), flatness law (18-19, 28-29).
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of ../shared/DESIGN.md. Do not edit by hand:
 * change derive/ and run `make derive`.
 */
#include <math.h>

#include "exo_controller_f32.h"

/* HGO (27) and DO (12) on the estimate, torque u held; beta: HGO fed tauhat
 *   in[11]: qhat1, what1, qhat2, what2, z1, z2, qm1, qm2, u1, u2, beta
 *   out[6]: qhat_dot1, what_dot1, qhat_dot2, what_dot2, zdot1, zdot2
 */
static void exof_ctrl_obs_hgo(const exof_real * in, const exof_controller_params * p, exof_real * out)
{
   const exof_real ctrl_m1 = p->model.m[0];
   const exof_real ctrl_l1 = p->model.l[0];
   const exof_real ctrl_d1 = p->model.d[0];
   const exof_real ctrl_I1 = p->model.I[0];
   const exof_real alpha1 = p->alpha[0];
   const exof_real theta1 = p->theta[0];
   const exof_real ctrl_m2 = p->model.m[1];
   const exof_real ctrl_d2 = p->model.d[1];
   const exof_real ctrl_I2 = p->model.I[1];
   const exof_real alpha2 = p->alpha[1];
   const exof_real theta2 = p->theta[1];
   const exof_real ctrl_g = p->model.g;
   const exof_real qhat1 = in[0];
   const exof_real what1 = in[1];
   const exof_real qhat2 = in[2];
   const exof_real what2 = in[3];
   const exof_real z1 = in[4];
   const exof_real z2 = in[5];
   const exof_real qm1 = in[6];
   const exof_real qm2 = in[7];
   const exof_real u1 = in[8];
   const exof_real u2 = in[9];
   const exof_real beta = in[10];
   const exof_real sin_qhat1 = sinf(qhat1);
   const exof_real cos_qhat1 = cosf(qhat1);
   const exof_real sin_qhat2 = sinf(qhat2);
   const exof_real cos_qhat2 = cosf(qhat2);
   const exof_real sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const exof_real x0 = qhat1 - qm1;
   const exof_real x1 = alpha1*what1 + z1;
   const exof_real x2 = ctrl_l1*ctrl_m2;
   const exof_real x3 = ctrl_d2*x2;
   const exof_real x4 = cos_qhat2*x3;
   const exof_real x5 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const exof_real x6 = -x4 - x5;
   const exof_real x7 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x4 + x5;
   const exof_real x8 = 1.0F/(x5*x7 - (x6*x6));
   const exof_real x9 = ctrl_d2*ctrl_g*ctrl_m2*sin_qhat1_m_qhat2;
   const exof_real x10 = sin_qhat2*x3;
   const exof_real x11 = u2 - x10*what1*what1 + x9;
   const exof_real x12 = ctrl_g*sin_qhat1;
   const exof_real x13 = -ctrl_d1*ctrl_m1*x12 + 2*ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what1*what2 + u1 - x10*what2*what2 - x12*x2 - x9;
   const exof_real x14 = x8*(-x11*x6 + x13*x5);
   const exof_real x15 = qhat2 - qm2;
   const exof_real x16 = alpha2*what2 + z2;
   const exof_real x17 = x8*(x11*x7 - x13*x6);
   out[0] = -2*theta1*x0 + what1;
   out[1] = beta*x1 - x0*theta1*theta1 + x14;
   out[2] = -2*theta2*x15 + what2;
   out[3] = beta*x16 - x15*theta2*theta2 + x17;
   out[4] = -alpha1*x1 - alpha1*x14;
   out[5] = -alpha2*x16 - alpha2*x17;
}

/* filtered HGO (innovation low-pass, triple pole at -theta) and DO (12), torque u held
 *   in[13]: qhat1, what1, qhat2, what2, z1, z2, eta1, eta2, qm1, qm2, u1, u2, beta
 *   out[8]: qhat_dot1, what_dot1, qhat_dot2, what_dot2, zdot1, zdot2, eta_dot1, eta_dot2
 */
static void exof_ctrl_obs_fhgo(const exof_real * in, const exof_controller_params * p, exof_real * out)
{
   const exof_real ctrl_m1 = p->model.m[0];
   const exof_real ctrl_l1 = p->model.l[0];
   const exof_real ctrl_d1 = p->model.d[0];
   const exof_real ctrl_I1 = p->model.I[0];
   const exof_real alpha1 = p->alpha[0];
   const exof_real theta1 = p->theta[0];
   const exof_real ctrl_m2 = p->model.m[1];
   const exof_real ctrl_d2 = p->model.d[1];
   const exof_real ctrl_I2 = p->model.I[1];
   const exof_real alpha2 = p->alpha[1];
   const exof_real theta2 = p->theta[1];
   const exof_real ctrl_g = p->model.g;
   const exof_real qhat1 = in[0];
   const exof_real what1 = in[1];
   const exof_real qhat2 = in[2];
   const exof_real what2 = in[3];
   const exof_real z1 = in[4];
   const exof_real z2 = in[5];
   const exof_real eta1 = in[6];
   const exof_real eta2 = in[7];
   const exof_real qm1 = in[8];
   const exof_real qm2 = in[9];
   const exof_real u1 = in[10];
   const exof_real u2 = in[11];
   const exof_real beta = in[12];
   const exof_real sin_qhat1 = sinf(qhat1);
   const exof_real cos_qhat1 = cosf(qhat1);
   const exof_real sin_qhat2 = sinf(qhat2);
   const exof_real cos_qhat2 = cosf(qhat2);
   const exof_real sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const exof_real x0 = alpha1*what1 + z1;
   const exof_real x1 = ctrl_l1*ctrl_m2;
   const exof_real x2 = ctrl_d2*x1;
   const exof_real x3 = cos_qhat2*x2;
   const exof_real x4 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const exof_real x5 = -x3 - x4;
   const exof_real x6 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x3 + x4;
   const exof_real x7 = 1.0F/(x4*x6 - (x5*x5));
   const exof_real x8 = ctrl_d2*ctrl_g*ctrl_m2*sin_qhat1_m_qhat2;
   const exof_real x9 = sin_qhat2*x2;
   const exof_real x10 = u2 + x8 - x9*what1*what1;
   const exof_real x11 = ctrl_g*sin_qhat1;
   const exof_real x12 = -ctrl_d1*ctrl_m1*x11 + 2*ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what1*what2 + u1 - x1*x11 - x8 - x9*what2*what2;
   const exof_real x13 = x7*(-x10*x5 + x12*x4);
   const exof_real x14 = alpha2*what2 + z2;
   const exof_real x15 = x7*(x10*x6 - x12*x5);
   out[0] = -eta1*theta1 + what1;
   out[1] = beta*x0 - 1.0F/3.0F*eta1*theta1*theta1 + x13;
   out[2] = -eta2*theta2 + what2;
   out[3] = beta*x14 - 1.0F/3.0F*eta2*theta2*theta2 + x15;
   out[4] = -alpha1*x0 - alpha1*x13;
   out[5] = -alpha2*x14 - alpha2*x15;
   out[6] = 3*theta1*(-eta1 + qhat1 - qm1);
   out[7] = 3*theta2*(-eta2 + qhat2 - qm2);
}

/* DO (12) on measured q, qdot, torque u held
 *   in[8]: z1, z2, q1, w1, q2, w2, u1, u2
 *   out[2]: zdot1, zdot2
 */
static void exof_ctrl_obs_do(const exof_real * in, const exof_controller_params * p, exof_real * out)
{
   const exof_real ctrl_m1 = p->model.m[0];
   const exof_real ctrl_l1 = p->model.l[0];
   const exof_real ctrl_d1 = p->model.d[0];
   const exof_real ctrl_I1 = p->model.I[0];
   const exof_real alpha1 = p->alpha[0];
   const exof_real ctrl_m2 = p->model.m[1];
   const exof_real ctrl_d2 = p->model.d[1];
   const exof_real ctrl_I2 = p->model.I[1];
   const exof_real alpha2 = p->alpha[1];
   const exof_real ctrl_g = p->model.g;
   const exof_real z1 = in[0];
   const exof_real z2 = in[1];
   const exof_real q1 = in[2];
   const exof_real w1 = in[3];
   const exof_real q2 = in[4];
   const exof_real w2 = in[5];
   const exof_real u1 = in[6];
   const exof_real u2 = in[7];
   const exof_real sin_q1 = sinf(q1);
   const exof_real cos_q1 = cosf(q1);
   const exof_real sin_q2 = sinf(q2);
   const exof_real cos_q2 = cosf(q2);
   const exof_real sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const exof_real x0 = ctrl_l1*ctrl_m2;
   const exof_real x1 = ctrl_d2*x0;
   const exof_real x2 = cos_q2*x1;
   const exof_real x3 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const exof_real x4 = -x2 - x3;
   const exof_real x5 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x2 + x3;
   const exof_real x6 = 1.0F/(x3*x5 - (x4*x4));
   const exof_real x7 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
   const exof_real x8 = sin_q2*x1;
   const exof_real x9 = u2 + x7 - x8*w1*w1;
   const exof_real x10 = ctrl_g*sin_q1;
   const exof_real x11 = -ctrl_d1*ctrl_m1*x10 + 2*ctrl_d2*ctrl_l1*ctrl_m2*sin_q2*w1*w2 + u1 - x0*x10 - x7 - x8*w2*w2;
   out[0] = -alpha1*x6*(x11*x3 - x4*x9) - alpha1*(alpha1*w1 + z1);
   out[1] = -alpha2*x6*(-x11*x4 + x5*x9) - alpha2*(alpha2*w2 + z2);
}

/* tauhat = z + alpha w (12) and its torque form M(q) tauhat (17)
 *   in[6]: z1, z2, q1, w1, q2, w2
 *   out[4]: tauhat1, tauhat2, tauhat_d1, tauhat_d2
 */
static void exof_ctrl_estimates(const exof_real * in, const exof_controller_params * p, exof_real * out)
{
   const exof_real ctrl_m1 = p->model.m[0];
   const exof_real ctrl_l1 = p->model.l[0];
   const exof_real ctrl_d1 = p->model.d[0];
   const exof_real ctrl_I1 = p->model.I[0];
   const exof_real alpha1 = p->alpha[0];
   const exof_real ctrl_m2 = p->model.m[1];
   const exof_real ctrl_d2 = p->model.d[1];
   const exof_real ctrl_I2 = p->model.I[1];
   const exof_real alpha2 = p->alpha[1];
   const exof_real z1 = in[0];
   const exof_real z2 = in[1];
   const exof_real w1 = in[3];
   const exof_real q2 = in[4];
   const exof_real w2 = in[5];
   const exof_real cos_q2 = cosf(q2);
   const exof_real x0 = alpha1*w1 + z1;
   const exof_real x1 = alpha2*w2 + z2;
   const exof_real x2 = cos_q2*ctrl_d2*ctrl_l1*ctrl_m2;
   const exof_real x3 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const exof_real x4 = -x2 - x3;
   out[0] = x0;
   out[1] = x1;
   out[2] = x0*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x2 + x3) + x1*x4;
   out[3] = x0*x4 + x1*x3;
}

/* flatness torque (18-19, 28-29) at time t from (q, w) and tauhat
 *   in[7]: t, q1, w1, q2, w2, tauhat1, tauhat2
 *   out[2]: tau1, tau2
 */
static void exof_ctrl_flatness(const exof_real * in, const exof_controller_params * p, exof_real * out)
{
   const exof_real ctrl_m1 = p->model.m[0];
   const exof_real ctrl_l1 = p->model.l[0];
   const exof_real ctrl_d1 = p->model.d[0];
   const exof_real ctrl_I1 = p->model.I[0];
   const exof_real kp1 = p->kp[0];
   const exof_real kd1 = p->kd[0];
   const exof_real ref_amp1 = p->ref_amp[0];
   const exof_real ref_freq1 = p->ref_freq[0];
   const exof_real ref_offset1 = p->ref_offset[0];
   const exof_real ctrl_m2 = p->model.m[1];
   const exof_real ctrl_d2 = p->model.d[1];
   const exof_real ctrl_I2 = p->model.I[1];
   const exof_real kp2 = p->kp[1];
   const exof_real kd2 = p->kd[1];
   const exof_real ref_amp2 = p->ref_amp[1];
   const exof_real ref_freq2 = p->ref_freq[1];
   const exof_real ref_offset2 = p->ref_offset[1];
   const exof_real ctrl_g = p->model.g;
   const exof_real t = in[0];
   const exof_real q1 = in[1];
   const exof_real w1 = in[2];
   const exof_real q2 = in[3];
   const exof_real w2 = in[4];
   const exof_real tauhat1 = in[5];
   const exof_real tauhat2 = in[6];
   const exof_real sin_q1 = sinf(q1);
   const exof_real cos_q1 = cosf(q1);
   const exof_real sin_q2 = sinf(q2);
   const exof_real cos_q2 = cosf(q2);
   const exof_real sin_ref_freq1t = sinf(ref_freq1*t);
   const exof_real cos_ref_freq1t = cosf(ref_freq1*t);
   const exof_real sin_ref_freq2t = sinf(ref_freq2*t);
   const exof_real cos_ref_freq2t = cosf(ref_freq2*t);
   const exof_real sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const exof_real x0 = ctrl_g*sin_q1;
   const exof_real x1 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
   const exof_real x2 = ctrl_l1*ctrl_m2;
   const exof_real x3 = ctrl_d2*x2;
   const exof_real x4 = sin_q2*x3;
   const exof_real x5 = cos_q2*x3;
   const exof_real x6 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const exof_real x7 = -x5 - x6;
   const exof_real x8 = ref_amp2*sin_ref_freq2t;
   const exof_real x9 = -kd2*(-cos_ref_freq2t*ref_amp2*ref_freq2 + w2) - kp2*(q2 - ref_offset2 - x8) - tauhat2 - x8*ref_freq2*ref_freq2;
   const exof_real x10 = ref_amp1*sin_ref_freq1t;
   const exof_real x11 = -kd1*(-cos_ref_freq1t*ref_amp1*ref_freq1 + w1) - kp1*(q1 - ref_offset1 - x10) - tauhat1 - x10*ref_freq1*ref_freq1;
   out[0] = ctrl_d1*ctrl_m1*x0 - 2*w1*w2*x4 + x0*x2 + x1 + x11*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x5 + x6) + x4*(w2*w2) + x7*x9;
   out[1] = -x1 + x11*x7 + x4*(w1*w1) + x6*x9;
}

/* Observer state derivative with the torque held at c->tau and the latest measurement. */
static void exof_ctrl_observe(const exof_controller *c, const exof_controller_params *p, const exof_real *s,
                            const exof_real *qm, const exof_real *wm, exof_real *ds)
{
    exof_real in[13];
    int i;
    for (i = 0; i < 8; ++i) {
        ds[i] = 0;
    }
    if (p->config == EXOF_CTRL_HGO_DO || p->config == EXOF_CTRL_HGO_DO_FB) {
        for (i = 0; i < 8; ++i) {
            in[i] = s[i];
        }
        const int m = p->observer == EXOF_FILTERED_HGO ? 8 : 3 * 2;   /* states the observer uses */
        for (i = 0; i < 2; ++i) {
            in[m + i] = qm[i];
            in[m + 2 + i] = c->tau[i];
        }
        in[m + 2 * 2] = p->config == EXOF_CTRL_HGO_DO_FB ? 1 : 0;
        if (p->observer == EXOF_FILTERED_HGO) {
            exof_ctrl_obs_fhgo(in, p, ds);
        } else {
            exof_ctrl_obs_hgo(in, p, ds);
        }
    } else if (p->config == EXOF_CTRL_DO) {
        for (i = 0; i < 2; ++i) {
            in[i] = s[2 * 2 + i];
            in[2 + 2 * i] = qm[i];
            in[2 + 2 * i + 1] = wm[i];
            in[3 * 2 + i] = c->tau[i];
        }
        exof_ctrl_obs_do(in, p, ds + 2 * 2);
    }
}

void exof_controller_init(exof_controller *c, const exof_controller_params *p, const exof_real q0[2])
{
    int i;
    (void)p;
    for (i = 0; i < 2; ++i) {
        c->s[2 * i] = q0[i];
        c->s[2 * i + 1] = 0;
        c->s[2 * 2 + i] = 0;   /* z = -alpha what: tauhat(0) = 0 */
        c->s[3 * 2 + i] = 0;   /* filtered innovation */
        c->tau[i] = 0;
        c->tauhat[i] = 0;
        c->tauhat_d[i] = 0;
    }
    c->k = 0;
}

void exof_controller_step(exof_controller *c, const exof_controller_params *p, exof_real t,
                        const exof_real q_meas[2], const exof_real qdot_meas[2], exof_real tau_out[2])
{
    exof_real k1[8], k2[8], k3[8], k4[8], xs[8], in[13], out[2 * 2];
    const exof_real h = p->Ts;
    const exof_real half = h / 2;
    const int hgo = p->config == EXOF_CTRL_HGO_DO || p->config == EXOF_CTRL_HGO_DO_FB;
    int i;
    if (c->k == 0 && p->config == EXOF_CTRL_DO) {
        for (i = 0; i < 2; ++i) {
            c->s[2 * 2 + i] = -p->alpha[i] * qdot_meas[i];
        }
    }
    if (c->k > 0 && p->config != EXOF_CTRL_NOMINAL) {
        exof_ctrl_observe(c, p, c->s, q_meas, qdot_meas, k1);
        if (p->method == EXOF_EULER) {
            for (i = 0; i < 8; ++i) {
                c->s[i] += h * k1[i];
            }
        } else {
            for (i = 0; i < 8; ++i) {
                xs[i] = c->s[i] + half * k1[i];
            }
            exof_ctrl_observe(c, p, xs, q_meas, qdot_meas, k2);
            for (i = 0; i < 8; ++i) {
                xs[i] = c->s[i] + half * k2[i];
            }
            exof_ctrl_observe(c, p, xs, q_meas, qdot_meas, k3);
            for (i = 0; i < 8; ++i) {
                xs[i] = c->s[i] + h * k3[i];
            }
            exof_ctrl_observe(c, p, xs, q_meas, qdot_meas, k4);
            for (i = 0; i < 8; ++i) {
                c->s[i] += (h / 6) * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
            }
        }
    }
    /* the controller's view of the state: estimates with an HGO, measurements otherwise */
    for (i = 0; i < 2; ++i) {
        in[i] = c->s[2 * 2 + i];
        in[2 + 2 * i] = hgo ? c->s[2 * i] : q_meas[i];
        in[2 + 2 * i + 1] = hgo ? c->s[2 * i + 1] : qdot_meas[i];
    }
    exof_ctrl_estimates(in, p, out);
    for (i = 0; i < 2; ++i) {
        c->tauhat[i] = p->config == EXOF_CTRL_NOMINAL ? 0 : out[i];
        c->tauhat_d[i] = p->config == EXOF_CTRL_NOMINAL ? 0 : out[2 + i];
    }
    in[0] = t;
    for (i = 0; i < 2 * 2; ++i) {
        in[1 + i] = in[2 + i];
    }
    for (i = 0; i < 2; ++i) {
        in[1 + 2 * 2 + i] = c->tauhat[i];
    }
    exof_ctrl_flatness(in, p, out);
    for (i = 0; i < 2; ++i) {
        c->tau[i] = out[i];
        tau_out[i] = out[i];
    }
    c->k += 1;
}
