/* Embedded sampled-data controller of model exo2 (hip and knee, the paper's leg (Table 1)), double precision, or single with EXO_SINGLE: HGO (27), DO (12), flatness law (18-19, 28-29) or state feedback; models/exo2.toml.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>

/* One source for both precisions: double, or float where EXO_SINGLE is defined (exo2_controller_f32.c
 * defines it). CTRL_(x) is the name x of this precision's API (exo2_x or exo2_f32_x), CTRL_C(X) its
 * constant X (EXO2_X or EXO2_F32_X). */
#ifdef EXO_SINGLE
#include "exo2_controller_f32.h"
#define CTRL_(name) exo2_f32_##name
#define CTRL_C(name) EXO2_F32_##name
#else
#include "exo2_controller.h"
#define CTRL_(name) exo2_##name
#define CTRL_C(name) EXO2_##name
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

/* HGO (27) and DO (12) on the estimate, torque u held; beta: HGO fed tauhat
 *   reads: qhat1=s[0], qhat2=s[2], what1=s[1], what2=s[3], z1=s[4], z2=s[5], eta1=s[6], eta2=s[7], qm1=qm[0],
 *          qm2=qm[1], u1=u[0], u2=u[1], beta=(p->config == 3)
 *   out[8]: qhat_dot1, what_dot1, qhat_dot2, what_dot2, zdot1, zdot2, eta_dot1, eta_dot2
 */
static void ctrl_obs_hgo(const ctrl_real * s, const ctrl_real * qm, const ctrl_real * wm, const ctrl_real * u, const ctrl_params * p, ctrl_real * out)
{
   (void)wm;
   const ctrl_real theta1 = p->theta[0], what1 = s[1], qhat1 = s[0];
   const ctrl_real x5 = qhat1 - qm[0];
   out[0] = -2*theta1*x5 + what1;
   const ctrl_real beta = (p->config == 3), alpha1 = p->alpha[0];
   const ctrl_real x6 = alpha1*what1 + s[4];
   const ctrl_real ctrl_d2 = p->model.d[1], ctrl_d_perp2 = p->model.d_perp[1], ctrl_m2 = p->model.m[1];
   const ctrl_real ctrl_qhat_R2_2 = p->model.I[1] + ctrl_m2*(ctrl_d2*ctrl_d2 + ctrl_d_perp2*ctrl_d_perp2);
   const ctrl_real ctrl_l1 = p->model.l[0], qhat2 = s[2];
   const ctrl_real sin_qhat2 = CTRL_SIN(qhat2);
   const ctrl_real cos_qhat2 = CTRL_COS(qhat2);
   const ctrl_real ctrl_qhat_s2 = ctrl_d2*ctrl_m2;
   const ctrl_real ctrl_qhat_h2 = ctrl_d_perp2*ctrl_m2;
   const ctrl_real x1 = ctrl_l1*ctrl_qhat_h2;
   const ctrl_real ctrl_qhat_A1_2 = -cos_qhat2*x1 + ctrl_l1*ctrl_qhat_s2*sin_qhat2;
   const ctrl_real ctrl_qhat_wsq1 = what1*what1;
   const ctrl_real ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1;
   const ctrl_real ctrl_g = p->model.g;
   const ctrl_real sin_qhat1 = CTRL_SIN(qhat1);
   const ctrl_real cos_qhat1 = CTRL_COS(qhat1);
   const ctrl_real sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const ctrl_real cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const ctrl_real ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*ctrl_qhat_h2 + ctrl_qhat_s2*sin_qhat1_m_qhat2);
   const ctrl_real x3 = ctrl_qhat_Gsum2 + ctrl_qhat_csum2 + u[1];
   const ctrl_real what2 = s[3];
   const ctrl_real x0 = -what2;
   const ctrl_real ctrl_qhat_w2 = what1 + x0;
   const ctrl_real ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const ctrl_real ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_csum2;
   const ctrl_real ctrl_d1 = p->model.d[0], ctrl_m1 = p->model.m[0];
   const ctrl_real ctrl_qhat_s1 = ctrl_d1*ctrl_m1 + ctrl_l1*ctrl_m2;
   const ctrl_real ctrl_d_perp1 = p->model.d_perp[0];
   const ctrl_real ctrl_qhat_h1 = ctrl_d_perp1*ctrl_m1;
   const ctrl_real ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*ctrl_qhat_h1 + ctrl_qhat_s1*sin_qhat1) + ctrl_qhat_Gsum2;
   const ctrl_real x4 = -ctrl_qhat_Gsum1 - ctrl_qhat_csum1 + u[0];
   const ctrl_real ctrl_qhat_R1_2 = cos_qhat2*ctrl_l1*ctrl_qhat_s2 + ctrl_qhat_R2_2 + sin_qhat2*x1;
   const ctrl_real M1_2 = -ctrl_qhat_R1_2;
   const ctrl_real ctrl_qhat_R1_1 = p->model.I[0] + ctrl_m1*(ctrl_d1*ctrl_d1 + ctrl_d_perp1*ctrl_d_perp1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2;
   const ctrl_real M_det = ctrl_qhat_R1_1*ctrl_qhat_R2_2 - (M1_2*M1_2);
   const ctrl_real M_idet = CTRL_R(1.0)/M_det;
   const ctrl_real M_x0_1 = M_idet*(-M1_2*x3 + ctrl_qhat_R2_2*x4);
   out[1] = M_x0_1 + beta*x6 - x5*theta1*theta1;
   const ctrl_real theta2 = p->theta[1];
   const ctrl_real x7 = qhat2 - qm[1];
   out[2] = -2*theta2*x7 - x0;
   const ctrl_real alpha2 = p->alpha[1];
   const ctrl_real x8 = alpha2*what2 + s[5];
   const ctrl_real M_x0_2 = M_idet*(ctrl_qhat_R1_1*x3 - M1_2*x4);
   out[3] = M_x0_2 + beta*x8 - x7*theta2*theta2;
   out[4] = -M_x0_1*alpha1 - alpha1*x6;
   out[5] = -M_x0_2*alpha2 - alpha2*x8;
   out[6] = 0;
   out[7] = 0;
}

/* filtered HGO (innovation low-pass, triple pole at -theta) and DO (12), torque u held
 *   reads: qhat1=s[0], qhat2=s[2], what1=s[1], what2=s[3], z1=s[4], z2=s[5], eta1=s[6], eta2=s[7], qm1=qm[0],
 *          qm2=qm[1], u1=u[0], u2=u[1], beta=(p->config == 3)
 *   out[8]: qhat_dot1, what_dot1, qhat_dot2, what_dot2, zdot1, zdot2, eta_dot1, eta_dot2
 */
static void ctrl_obs_fhgo(const ctrl_real * s, const ctrl_real * qm, const ctrl_real * wm, const ctrl_real * u, const ctrl_params * p, ctrl_real * out)
{
   (void)wm;
   const ctrl_real eta1 = s[6], what1 = s[1], theta1 = p->theta[0];
   out[0] = -eta1*theta1 + what1;
   const ctrl_real beta = (p->config == 3), alpha1 = p->alpha[0];
   const ctrl_real x5 = alpha1*what1 + s[4];
   const ctrl_real ctrl_d2 = p->model.d[1], ctrl_d_perp2 = p->model.d_perp[1], ctrl_m2 = p->model.m[1];
   const ctrl_real ctrl_qhat_R2_2 = p->model.I[1] + ctrl_m2*(ctrl_d2*ctrl_d2 + ctrl_d_perp2*ctrl_d_perp2);
   const ctrl_real ctrl_l1 = p->model.l[0], qhat2 = s[2];
   const ctrl_real sin_qhat2 = CTRL_SIN(qhat2);
   const ctrl_real cos_qhat2 = CTRL_COS(qhat2);
   const ctrl_real ctrl_qhat_s2 = ctrl_d2*ctrl_m2;
   const ctrl_real ctrl_qhat_h2 = ctrl_d_perp2*ctrl_m2;
   const ctrl_real x1 = ctrl_l1*ctrl_qhat_h2;
   const ctrl_real ctrl_qhat_A1_2 = -cos_qhat2*x1 + ctrl_l1*ctrl_qhat_s2*sin_qhat2;
   const ctrl_real ctrl_qhat_wsq1 = what1*what1;
   const ctrl_real ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1;
   const ctrl_real ctrl_g = p->model.g, qhat1 = s[0];
   const ctrl_real sin_qhat1 = CTRL_SIN(qhat1);
   const ctrl_real cos_qhat1 = CTRL_COS(qhat1);
   const ctrl_real sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const ctrl_real cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const ctrl_real ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*ctrl_qhat_h2 + ctrl_qhat_s2*sin_qhat1_m_qhat2);
   const ctrl_real x3 = ctrl_qhat_Gsum2 + ctrl_qhat_csum2 + u[1];
   const ctrl_real what2 = s[3];
   const ctrl_real x0 = -what2;
   const ctrl_real ctrl_qhat_w2 = what1 + x0;
   const ctrl_real ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const ctrl_real ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_csum2;
   const ctrl_real ctrl_d1 = p->model.d[0], ctrl_m1 = p->model.m[0];
   const ctrl_real ctrl_qhat_s1 = ctrl_d1*ctrl_m1 + ctrl_l1*ctrl_m2;
   const ctrl_real ctrl_d_perp1 = p->model.d_perp[0];
   const ctrl_real ctrl_qhat_h1 = ctrl_d_perp1*ctrl_m1;
   const ctrl_real ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*ctrl_qhat_h1 + ctrl_qhat_s1*sin_qhat1) + ctrl_qhat_Gsum2;
   const ctrl_real x4 = -ctrl_qhat_Gsum1 - ctrl_qhat_csum1 + u[0];
   const ctrl_real ctrl_qhat_R1_2 = cos_qhat2*ctrl_l1*ctrl_qhat_s2 + ctrl_qhat_R2_2 + sin_qhat2*x1;
   const ctrl_real M1_2 = -ctrl_qhat_R1_2;
   const ctrl_real ctrl_qhat_R1_1 = p->model.I[0] + ctrl_m1*(ctrl_d1*ctrl_d1 + ctrl_d_perp1*ctrl_d_perp1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2;
   const ctrl_real M_det = ctrl_qhat_R1_1*ctrl_qhat_R2_2 - (M1_2*M1_2);
   const ctrl_real M_idet = CTRL_R(1.0)/M_det;
   const ctrl_real M_x0_1 = M_idet*(-M1_2*x3 + ctrl_qhat_R2_2*x4);
   out[1] = M_x0_1 + beta*x5 - CTRL_R(1.0)/CTRL_R(3.0)*eta1*theta1*theta1;
   const ctrl_real eta2 = s[7], theta2 = p->theta[1];
   out[2] = -eta2*theta2 - x0;
   const ctrl_real alpha2 = p->alpha[1];
   const ctrl_real x6 = alpha2*what2 + s[5];
   const ctrl_real M_x0_2 = M_idet*(ctrl_qhat_R1_1*x3 - M1_2*x4);
   out[3] = M_x0_2 + beta*x6 - CTRL_R(1.0)/CTRL_R(3.0)*eta2*theta2*theta2;
   out[4] = -M_x0_1*alpha1 - alpha1*x5;
   out[5] = -M_x0_2*alpha2 - alpha2*x6;
   out[6] = 3*theta1*(-eta1 + qhat1 - qm[0]);
   out[7] = 3*theta2*(-eta2 + qhat2 - qm[1]);
}

/* DO (12) on the measured q, qdot, torque u held
 *   reads: z1=s[4], z2=s[5], qm1=qm[0], qm2=qm[1], w1=wm[0], w2=wm[1], u1=u[0], u2=u[1]
 *   out[8]: qhat_dot1, what_dot1, qhat_dot2, what_dot2, zdot1, zdot2, eta_dot1, eta_dot2
 */
static void ctrl_obs_do(const ctrl_real * s, const ctrl_real * qm, const ctrl_real * wm, const ctrl_real * u, const ctrl_params * p, ctrl_real * out)
{
   out[0] = 0;
   out[1] = 0;
   out[2] = 0;
   out[3] = 0;
   const ctrl_real alpha1 = p->alpha[0], w1 = wm[0], ctrl_d2 = p->model.d[1], ctrl_d_perp2 = p->model.d_perp[1];
   const ctrl_real ctrl_m2 = p->model.m[1];
   const ctrl_real ctrl_qm_R2_2 = p->model.I[1] + ctrl_m2*(ctrl_d2*ctrl_d2 + ctrl_d_perp2*ctrl_d_perp2);
   const ctrl_real ctrl_l1 = p->model.l[0], qm2 = qm[1];
   const ctrl_real sin_qm2 = CTRL_SIN(qm2);
   const ctrl_real cos_qm2 = CTRL_COS(qm2);
   const ctrl_real ctrl_qm_s2 = ctrl_d2*ctrl_m2;
   const ctrl_real ctrl_qm_h2 = ctrl_d_perp2*ctrl_m2;
   const ctrl_real x0 = ctrl_l1*ctrl_qm_h2;
   const ctrl_real ctrl_qm_A1_2 = -cos_qm2*x0 + ctrl_l1*ctrl_qm_s2*sin_qm2;
   const ctrl_real ctrl_qm_wsq1 = w1*w1;
   const ctrl_real ctrl_qm_csum2 = -ctrl_qm_A1_2*ctrl_qm_wsq1;
   const ctrl_real ctrl_g = p->model.g, qm1 = qm[0];
   const ctrl_real sin_qm1 = CTRL_SIN(qm1);
   const ctrl_real cos_qm1 = CTRL_COS(qm1);
   const ctrl_real sin_qm1_m_qm2 = -cos_qm1*sin_qm2 + cos_qm2*sin_qm1;
   const ctrl_real cos_qm1_m_qm2 = cos_qm1*cos_qm2 + sin_qm1*sin_qm2;
   const ctrl_real ctrl_qm_Gsum2 = ctrl_g*(cos_qm1_m_qm2*ctrl_qm_h2 + ctrl_qm_s2*sin_qm1_m_qm2);
   const ctrl_real x2 = ctrl_qm_Gsum2 + ctrl_qm_csum2 + u[1];
   const ctrl_real w2 = wm[1];
   const ctrl_real ctrl_qm_w2 = w1 - w2;
   const ctrl_real ctrl_qm_wsq2 = ctrl_qm_w2*ctrl_qm_w2;
   const ctrl_real ctrl_qm_csum1 = ctrl_qm_A1_2*ctrl_qm_wsq2 + ctrl_qm_csum2;
   const ctrl_real ctrl_d1 = p->model.d[0], ctrl_m1 = p->model.m[0];
   const ctrl_real ctrl_qm_s1 = ctrl_d1*ctrl_m1 + ctrl_l1*ctrl_m2;
   const ctrl_real ctrl_d_perp1 = p->model.d_perp[0];
   const ctrl_real ctrl_qm_h1 = ctrl_d_perp1*ctrl_m1;
   const ctrl_real ctrl_qm_Gsum1 = ctrl_g*(cos_qm1*ctrl_qm_h1 + ctrl_qm_s1*sin_qm1) + ctrl_qm_Gsum2;
   const ctrl_real x3 = -ctrl_qm_Gsum1 - ctrl_qm_csum1 + u[0];
   const ctrl_real ctrl_qm_R1_2 = cos_qm2*ctrl_l1*ctrl_qm_s2 + ctrl_qm_R2_2 + sin_qm2*x0;
   const ctrl_real M1_2 = -ctrl_qm_R1_2;
   const ctrl_real ctrl_qm_R1_1 = p->model.I[0] + ctrl_m1*(ctrl_d1*ctrl_d1 + ctrl_d_perp1*ctrl_d_perp1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*ctrl_qm_R1_2 - ctrl_qm_R2_2;
   const ctrl_real M_det = ctrl_qm_R1_1*ctrl_qm_R2_2 - (M1_2*M1_2);
   const ctrl_real M_idet = CTRL_R(1.0)/M_det;
   const ctrl_real M_x0_1 = M_idet*(-M1_2*x2 + ctrl_qm_R2_2*x3);
   out[4] = -M_x0_1*alpha1 - alpha1*(alpha1*w1 + s[4]);
   const ctrl_real alpha2 = p->alpha[1];
   const ctrl_real M_x0_2 = M_idet*(ctrl_qm_R1_1*x2 - M1_2*x3);
   out[5] = -M_x0_2*alpha2 - alpha2*(alpha2*w2 + s[5]);
   out[6] = 0;
   out[7] = 0;
}

/* tauhat = z + alpha w (12) and its torque form M(q) tauhat (17)
 *   reads: q1=x[0], q2=x[2], w1=x[1], w2=x[3], z1=z[0], z2=z[1]
 *   out[4]: tauhat1, tauhat2, tauhat_d1, tauhat_d2
 */
static void ctrl_estimates(const ctrl_real * x, const ctrl_real * z, const ctrl_params * p, ctrl_real * out)
{
   const ctrl_real x0 = p->alpha[0]*x[1] + z[0];
   out[0] = x0;
   const ctrl_real x1 = p->alpha[1]*x[3] + z[1];
   out[1] = x1;
   const ctrl_real ctrl_l1 = p->model.l[0], q2 = x[2];
   const ctrl_real sin_q2 = CTRL_SIN(q2);
   const ctrl_real cos_q2 = CTRL_COS(q2);
   const ctrl_real ctrl_d2 = p->model.d[1], ctrl_m2 = p->model.m[1];
   const ctrl_real ctrl_q_s2 = ctrl_d2*ctrl_m2;
   const ctrl_real ctrl_d_perp2 = p->model.d_perp[1];
   const ctrl_real ctrl_q_h2 = ctrl_d_perp2*ctrl_m2;
   const ctrl_real ctrl_q_R2_2 = p->model.I[1] + ctrl_m2*(ctrl_d2*ctrl_d2 + ctrl_d_perp2*ctrl_d_perp2);
   const ctrl_real ctrl_q_R1_2 = cos_q2*ctrl_l1*ctrl_q_s2 + ctrl_l1*ctrl_q_h2*sin_q2 + ctrl_q_R2_2;
   const ctrl_real ctrl_d1 = p->model.d[0], ctrl_d_perp1 = p->model.d_perp[0];
   const ctrl_real ctrl_q_R1_1 = p->model.I[0] + p->model.m[0]*(ctrl_d1*ctrl_d1 + ctrl_d_perp1*ctrl_d_perp1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*ctrl_q_R1_2 - ctrl_q_R2_2;
   out[2] = ctrl_q_R1_1*x0 - ctrl_q_R1_2*x1;
   out[3] = -ctrl_q_R1_2*x0 + ctrl_q_R2_2*x1;
}

/* flatness torque (18-19, 28-29) from (q, w), tauhat and the reference q_d, qdot_d, qddot_d
 *   reads: q1=x[0], q2=x[2], w1=x[1], w2=x[3], tauhat1=tauhat[0], tauhat2=tauhat[1], qd1=qd[0], qd2=qd[1],
 *          qd_dot1=qd_dot[0], qd_dot2=qd_dot[1], qd_ddot1=qd_ddot[0], qd_ddot2=qd_ddot[1]
 *   out[2]: tau1, tau2
 */
static void ctrl_flatness(const ctrl_real * x, const ctrl_real * tauhat, const ctrl_real * qd, const ctrl_real * qd_dot, const ctrl_real * qd_ddot, const ctrl_params * p, ctrl_real * out)
{
   const ctrl_real q1 = x[0], w1 = x[1];
   const ctrl_real x2 = -p->kd[0]*(-qd_dot[0] + w1) - p->kp[0]*(q1 - qd[0]) + qd_ddot[0] - tauhat[0];
   const ctrl_real q2 = x[2];
   const ctrl_real x0 = -x[3];
   const ctrl_real x3 = -p->kd[1]*(-qd_dot[1] - x0) - p->kp[1]*(q2 - qd[1]) + qd_ddot[1] - tauhat[1];
   const ctrl_real ctrl_l1 = p->model.l[0];
   const ctrl_real sin_q2 = CTRL_SIN(q2);
   const ctrl_real cos_q2 = CTRL_COS(q2);
   const ctrl_real ctrl_d2 = p->model.d[1], ctrl_m2 = p->model.m[1];
   const ctrl_real ctrl_q_s2 = ctrl_d2*ctrl_m2;
   const ctrl_real ctrl_d_perp2 = p->model.d_perp[1];
   const ctrl_real ctrl_q_h2 = ctrl_d_perp2*ctrl_m2;
   const ctrl_real x1 = ctrl_l1*ctrl_q_h2;
   const ctrl_real ctrl_q_R2_2 = p->model.I[1] + ctrl_m2*(ctrl_d2*ctrl_d2 + ctrl_d_perp2*ctrl_d_perp2);
   const ctrl_real ctrl_q_R1_2 = cos_q2*ctrl_l1*ctrl_q_s2 + ctrl_q_R2_2 + sin_q2*x1;
   const ctrl_real ctrl_d1 = p->model.d[0], ctrl_d_perp1 = p->model.d_perp[0], ctrl_m1 = p->model.m[0];
   const ctrl_real ctrl_q_R1_1 = p->model.I[0] + ctrl_m1*(ctrl_d1*ctrl_d1 + ctrl_d_perp1*ctrl_d_perp1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*ctrl_q_R1_2 - ctrl_q_R2_2;
   const ctrl_real ctrl_q_A1_2 = -cos_q2*x1 + ctrl_l1*ctrl_q_s2*sin_q2;
   const ctrl_real ctrl_q_w2 = w1 + x0;
   const ctrl_real ctrl_q_wsq2 = ctrl_q_w2*ctrl_q_w2;
   const ctrl_real ctrl_q_wsq1 = w1*w1;
   const ctrl_real ctrl_q_csum2 = -ctrl_q_A1_2*ctrl_q_wsq1;
   const ctrl_real ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
   const ctrl_real ctrl_g = p->model.g;
   const ctrl_real sin_q1 = CTRL_SIN(q1);
   const ctrl_real cos_q1 = CTRL_COS(q1);
   const ctrl_real ctrl_q_s1 = ctrl_d1*ctrl_m1 + ctrl_l1*ctrl_m2;
   const ctrl_real ctrl_q_h1 = ctrl_d_perp1*ctrl_m1;
   const ctrl_real sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const ctrl_real cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const ctrl_real ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*ctrl_q_h2 + ctrl_q_s2*sin_q1_m_q2);
   const ctrl_real ctrl_q_Gsum1 = ctrl_g*(cos_q1*ctrl_q_h1 + ctrl_q_s1*sin_q1) + ctrl_q_Gsum2;
   out[0] = ctrl_q_Gsum1 + ctrl_q_R1_1*x2 - ctrl_q_R1_2*x3 + ctrl_q_csum1;
   out[1] = -ctrl_q_Gsum2 - ctrl_q_R1_2*x2 + ctrl_q_R2_2*x3 - ctrl_q_csum2;
}

/* dst = src, the observer state (straight-line: no library copy) */
static void ctrl_copy_obs(ctrl_real *dst, const ctrl_real *src)
{
    dst[0] = src[0];
    dst[1] = src[1];
    dst[2] = src[2];
    dst[3] = src[3];
    dst[4] = src[4];
    dst[5] = src[5];
    dst[6] = src[6];
    dst[7] = src[7];
}

/* dst = src, one value per joint (straight-line: no library copy) */
static void ctrl_copy_joints(ctrl_real *dst, const ctrl_real *src)
{
    dst[0] = src[0];
    dst[1] = src[1];
}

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
    c->s[0] = q[0];
    c->s[1] = 0;
    c->s[2] = q[1];
    c->s[3] = 0;
    c->s[4] = 0;
    c->s[5] = 0;
    c->s[6] = 0;
    c->s[7] = 0;
    c->tau[0] = 0;
    c->tau[1] = 0;
    c->tauhat[0] = 0;
    c->tauhat[1] = 0;
    c->tauhat_d[0] = 0;
    c->tauhat_d[1] = 0;
    c->k = 0;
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
