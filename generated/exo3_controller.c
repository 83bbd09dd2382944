/* Embedded sampled-data controller of model exo3 (hip, knee and ankle: the paper's leg with a Winter-scaled foot), double precision, or single with EXO_SINGLE: HGO (27), DO (12), flatness law (18-19, 28-29) or state feedback; models/exo3.toml.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>

/* One source for both precisions: double, or float where EXO_SINGLE is defined (exo3_controller_f32.c
 * defines it). CTRL_(x) is the name x of this precision's API (exo3_x or exo3_f32_x), CTRL_C(X) its
 * constant X (EXO3_X or EXO3_F32_X). */
#ifdef EXO_SINGLE
#include "exo3_controller_f32.h"
#define CTRL_(name) exo3_f32_##name
#define CTRL_C(name) EXO3_F32_##name
#else
#include "exo3_controller.h"
#define CTRL_(name) exo3_##name
#define CTRL_C(name) EXO3_##name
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
 *   reads: qhat1=s[0], qhat2=s[2], qhat3=s[4], what1=s[1], what2=s[3], what3=s[5], z1=s[6], z2=s[7], z3=s[8],
 *          eta1=s[9], eta2=s[10], eta3=s[11], qm1=qm[0], qm2=qm[1], qm3=qm[2], u1=u[0], u2=u[1], u3=u[2],
 *          beta=(p->config == 3)
 *   out[12]: qhat_dot1, what_dot1, qhat_dot2, what_dot2, qhat_dot3, what_dot3, zdot1, zdot2, zdot3, eta_dot1,
 *          eta_dot2, eta_dot3
 */
static void ctrl_obs_hgo(const ctrl_real * s, const ctrl_real * qm, const ctrl_real * wm, const ctrl_real * u, const ctrl_params * p, ctrl_real * out)
{
   (void)wm;
   const ctrl_real theta1 = p->theta[0], what1 = s[1], qhat1 = s[0];
   const ctrl_real x16 = qhat1 - qm[0];
   out[0] = -2*theta1*x16 + what1;
   const ctrl_real beta = (p->config == 3), alpha1 = p->alpha[0];
   const ctrl_real x17 = alpha1*what1 + s[6];
   const ctrl_real ctrl_d3 = p->model.d[2], ctrl_d_perp3 = p->model.d_perp[2], ctrl_m3 = p->model.m[2];
   const ctrl_real ctrl_qhat_R3_3 = p->model.I[2] + ctrl_m3*(ctrl_d3*ctrl_d3 + ctrl_d_perp3*ctrl_d_perp3);
   const ctrl_real ctrl_d2 = p->model.d[1], ctrl_d_perp2 = p->model.d_perp[1], ctrl_l2 = p->model.l[1];
   const ctrl_real ctrl_m2 = p->model.m[1];
   const ctrl_real x5 = -ctrl_qhat_R3_3;
   const ctrl_real qhat3 = s[4];
   const ctrl_real sin_qhat3 = CTRL_SIN(qhat3);
   const ctrl_real cos_qhat3 = CTRL_COS(qhat3);
   const ctrl_real ctrl_qhat_s3 = ctrl_d3*ctrl_m3;
   const ctrl_real x4 = ctrl_l2*ctrl_qhat_s3;
   const ctrl_real ctrl_qhat_h3 = ctrl_d_perp3*ctrl_m3;
   const ctrl_real ctrl_qhat_R2_3 = -cos_qhat3*ctrl_l2*ctrl_qhat_h3 - sin_qhat3*x4 - x5;
   const ctrl_real ctrl_qhat_R2_2 = p->model.I[1] + ctrl_m2*(ctrl_d2*ctrl_d2 + ctrl_d_perp2*ctrl_d_perp2) + ctrl_m3*(ctrl_l2*ctrl_l2) + 2*ctrl_qhat_R2_3 + x5;
   const ctrl_real qhat2 = s[2];
   const ctrl_real sin_qhat2 = CTRL_SIN(qhat2);
   const ctrl_real cos_qhat2 = CTRL_COS(qhat2);
   const ctrl_real sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const ctrl_real cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const ctrl_real ctrl_l1 = p->model.l[0];
   const ctrl_real x2 = ctrl_l1*ctrl_qhat_s3;
   const ctrl_real x3 = ctrl_l1*ctrl_qhat_h3;
   const ctrl_real ctrl_qhat_A1_3 = -cos_qhat2_m_qhat3*x2 - sin_qhat2_m_qhat3*x3;
   const ctrl_real ctrl_qhat_A2_3 = -cos_qhat3*x4 + ctrl_l2*ctrl_qhat_h3*sin_qhat3;
   const ctrl_real ctrl_qhat_wsq1 = what1*what1;
   const ctrl_real what2 = s[3];
   const ctrl_real x0 = -what2;
   const ctrl_real ctrl_qhat_w2 = what1 + x0;
   const ctrl_real ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const ctrl_real ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
   const ctrl_real ctrl_g = p->model.g;
   const ctrl_real sin_qhat1 = CTRL_SIN(qhat1);
   const ctrl_real cos_qhat1 = CTRL_COS(qhat1);
   const ctrl_real sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const ctrl_real cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const ctrl_real sin_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*sin_qhat3 + cos_qhat3*sin_qhat1_m_qhat2;
   const ctrl_real cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const ctrl_real ctrl_qhat_Gsum3 = ctrl_g*(cos_qhat1_m_qhat2_p_qhat3*ctrl_qhat_s3 - ctrl_qhat_h3*sin_qhat1_m_qhat2_p_qhat3);
   const ctrl_real x13 = -ctrl_qhat_Gsum3 - ctrl_qhat_csum3 + u[2];
   const ctrl_real ctrl_qhat_s2 = ctrl_d2*ctrl_m2 + ctrl_l2*ctrl_m3;
   const ctrl_real ctrl_qhat_h2 = ctrl_d_perp2*ctrl_m2;
   const ctrl_real x1 = ctrl_l1*ctrl_qhat_h2;
   const ctrl_real ctrl_qhat_A1_2 = -cos_qhat2*x1 + ctrl_l1*ctrl_qhat_s2*sin_qhat2;
   const ctrl_real what3 = s[5];
   const ctrl_real ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
   const ctrl_real ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
   const ctrl_real ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
   const ctrl_real ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*ctrl_qhat_h2 + ctrl_qhat_s2*sin_qhat1_m_qhat2) + ctrl_qhat_Gsum3;
   const ctrl_real x10 = ctrl_qhat_Gsum2 + ctrl_qhat_csum2 + u[1];
   const ctrl_real ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
   const ctrl_real ctrl_d1 = p->model.d[0], ctrl_m1 = p->model.m[0];
   const ctrl_real ctrl_qhat_mu1 = ctrl_m2 + ctrl_m3;
   const ctrl_real ctrl_qhat_s1 = ctrl_d1*ctrl_m1 + ctrl_l1*ctrl_qhat_mu1;
   const ctrl_real ctrl_d_perp1 = p->model.d_perp[0];
   const ctrl_real ctrl_qhat_h1 = ctrl_d_perp1*ctrl_m1;
   const ctrl_real ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*ctrl_qhat_h1 + ctrl_qhat_s1*sin_qhat1) + ctrl_qhat_Gsum2;
   const ctrl_real x14 = -ctrl_qhat_Gsum1 - ctrl_qhat_csum1 + u[0];
   const ctrl_real x6 = -ctrl_qhat_R2_3;
   const ctrl_real x7 = x6*x6;
   const ctrl_real ctrl_qhat_R1_3 = -cos_qhat2_m_qhat3*x3 + ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*x2;
   const ctrl_real ctrl_qhat_R1_2 = cos_qhat2*ctrl_l1*ctrl_qhat_s2 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + sin_qhat2*x1 + x6;
   const ctrl_real M1_2 = -ctrl_qhat_R1_2;
   const ctrl_real x12 = M1_2*x6 - ctrl_qhat_R1_3*ctrl_qhat_R2_2;
   const ctrl_real x11 = -M1_2*ctrl_qhat_R3_3 + ctrl_qhat_R1_3*x6;
   const ctrl_real ctrl_qhat_R1_1 = p->model.I[0] + ctrl_m1*(ctrl_d1*ctrl_d1 + ctrl_d_perp1*ctrl_d_perp1) + 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + ctrl_qhat_mu1*(ctrl_l1*ctrl_l1);
   const ctrl_real x8 = M1_2*M1_2;
   const ctrl_real x9 = ctrl_qhat_R1_3*ctrl_qhat_R1_3;
   const ctrl_real M_det = ctrl_qhat_R1_1*ctrl_qhat_R2_2*ctrl_qhat_R3_3 - ctrl_qhat_R1_1*x7 + 2*M1_2*ctrl_qhat_R1_3*x6 - ctrl_qhat_R2_2*x9 - ctrl_qhat_R3_3*x8;
   const ctrl_real M_idet = CTRL_R(1.0)/M_det;
   const ctrl_real M_x0_1 = M_idet*(x10*x11 + x12*x13 + x14*(ctrl_qhat_R2_2*ctrl_qhat_R3_3 - x7));
   out[1] = M_x0_1 + beta*x17 - x16*theta1*theta1;
   const ctrl_real theta2 = p->theta[1];
   const ctrl_real x18 = qhat2 - qm[1];
   out[2] = -2*theta2*x18 - x0;
   const ctrl_real alpha2 = p->alpha[1];
   const ctrl_real x19 = alpha2*what2 + s[7];
   const ctrl_real x15 = -ctrl_qhat_R1_1*x6 + M1_2*ctrl_qhat_R1_3;
   const ctrl_real M_x0_2 = M_idet*(x10*(ctrl_qhat_R1_1*ctrl_qhat_R3_3 - x9) + x11*x14 + x13*x15);
   out[3] = M_x0_2 + beta*x19 - x18*theta2*theta2;
   const ctrl_real theta3 = p->theta[2];
   const ctrl_real x20 = qhat3 - qm[2];
   out[4] = -2*theta3*x20 + what3;
   const ctrl_real alpha3 = p->alpha[2];
   const ctrl_real x21 = alpha3*what3 + s[8];
   const ctrl_real M_x0_3 = M_idet*(x10*x15 + x12*x14 + x13*(ctrl_qhat_R1_1*ctrl_qhat_R2_2 - x8));
   out[5] = M_x0_3 + beta*x21 - x20*theta3*theta3;
   out[6] = -M_x0_1*alpha1 - alpha1*x17;
   out[7] = -M_x0_2*alpha2 - alpha2*x19;
   out[8] = -M_x0_3*alpha3 - alpha3*x21;
   out[9] = 0;
   out[10] = 0;
   out[11] = 0;
}

/* filtered HGO (innovation low-pass, triple pole at -theta) and DO (12), torque u held
 *   reads: qhat1=s[0], qhat2=s[2], qhat3=s[4], what1=s[1], what2=s[3], what3=s[5], z1=s[6], z2=s[7], z3=s[8],
 *          eta1=s[9], eta2=s[10], eta3=s[11], qm1=qm[0], qm2=qm[1], qm3=qm[2], u1=u[0], u2=u[1], u3=u[2],
 *          beta=(p->config == 3)
 *   out[12]: qhat_dot1, what_dot1, qhat_dot2, what_dot2, qhat_dot3, what_dot3, zdot1, zdot2, zdot3, eta_dot1,
 *          eta_dot2, eta_dot3
 */
static void ctrl_obs_fhgo(const ctrl_real * s, const ctrl_real * qm, const ctrl_real * wm, const ctrl_real * u, const ctrl_params * p, ctrl_real * out)
{
   (void)wm;
   const ctrl_real eta1 = s[9], what1 = s[1], theta1 = p->theta[0];
   out[0] = -eta1*theta1 + what1;
   const ctrl_real beta = (p->config == 3), alpha1 = p->alpha[0];
   const ctrl_real x16 = alpha1*what1 + s[6];
   const ctrl_real ctrl_d3 = p->model.d[2], ctrl_d_perp3 = p->model.d_perp[2], ctrl_m3 = p->model.m[2];
   const ctrl_real ctrl_qhat_R3_3 = p->model.I[2] + ctrl_m3*(ctrl_d3*ctrl_d3 + ctrl_d_perp3*ctrl_d_perp3);
   const ctrl_real ctrl_d2 = p->model.d[1], ctrl_d_perp2 = p->model.d_perp[1], ctrl_l2 = p->model.l[1];
   const ctrl_real ctrl_m2 = p->model.m[1];
   const ctrl_real x5 = -ctrl_qhat_R3_3;
   const ctrl_real qhat3 = s[4];
   const ctrl_real sin_qhat3 = CTRL_SIN(qhat3);
   const ctrl_real cos_qhat3 = CTRL_COS(qhat3);
   const ctrl_real ctrl_qhat_s3 = ctrl_d3*ctrl_m3;
   const ctrl_real x4 = ctrl_l2*ctrl_qhat_s3;
   const ctrl_real ctrl_qhat_h3 = ctrl_d_perp3*ctrl_m3;
   const ctrl_real ctrl_qhat_R2_3 = -cos_qhat3*ctrl_l2*ctrl_qhat_h3 - sin_qhat3*x4 - x5;
   const ctrl_real ctrl_qhat_R2_2 = p->model.I[1] + ctrl_m2*(ctrl_d2*ctrl_d2 + ctrl_d_perp2*ctrl_d_perp2) + ctrl_m3*(ctrl_l2*ctrl_l2) + 2*ctrl_qhat_R2_3 + x5;
   const ctrl_real qhat2 = s[2];
   const ctrl_real sin_qhat2 = CTRL_SIN(qhat2);
   const ctrl_real cos_qhat2 = CTRL_COS(qhat2);
   const ctrl_real sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const ctrl_real cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const ctrl_real ctrl_l1 = p->model.l[0];
   const ctrl_real x2 = ctrl_l1*ctrl_qhat_s3;
   const ctrl_real x3 = ctrl_l1*ctrl_qhat_h3;
   const ctrl_real ctrl_qhat_A1_3 = -cos_qhat2_m_qhat3*x2 - sin_qhat2_m_qhat3*x3;
   const ctrl_real ctrl_qhat_A2_3 = -cos_qhat3*x4 + ctrl_l2*ctrl_qhat_h3*sin_qhat3;
   const ctrl_real ctrl_qhat_wsq1 = what1*what1;
   const ctrl_real what2 = s[3];
   const ctrl_real x0 = -what2;
   const ctrl_real ctrl_qhat_w2 = what1 + x0;
   const ctrl_real ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const ctrl_real ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
   const ctrl_real ctrl_g = p->model.g, qhat1 = s[0];
   const ctrl_real sin_qhat1 = CTRL_SIN(qhat1);
   const ctrl_real cos_qhat1 = CTRL_COS(qhat1);
   const ctrl_real sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const ctrl_real cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const ctrl_real sin_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*sin_qhat3 + cos_qhat3*sin_qhat1_m_qhat2;
   const ctrl_real cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const ctrl_real ctrl_qhat_Gsum3 = ctrl_g*(cos_qhat1_m_qhat2_p_qhat3*ctrl_qhat_s3 - ctrl_qhat_h3*sin_qhat1_m_qhat2_p_qhat3);
   const ctrl_real x13 = -ctrl_qhat_Gsum3 - ctrl_qhat_csum3 + u[2];
   const ctrl_real ctrl_qhat_s2 = ctrl_d2*ctrl_m2 + ctrl_l2*ctrl_m3;
   const ctrl_real ctrl_qhat_h2 = ctrl_d_perp2*ctrl_m2;
   const ctrl_real x1 = ctrl_l1*ctrl_qhat_h2;
   const ctrl_real ctrl_qhat_A1_2 = -cos_qhat2*x1 + ctrl_l1*ctrl_qhat_s2*sin_qhat2;
   const ctrl_real what3 = s[5];
   const ctrl_real ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
   const ctrl_real ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
   const ctrl_real ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
   const ctrl_real ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*ctrl_qhat_h2 + ctrl_qhat_s2*sin_qhat1_m_qhat2) + ctrl_qhat_Gsum3;
   const ctrl_real x10 = ctrl_qhat_Gsum2 + ctrl_qhat_csum2 + u[1];
   const ctrl_real ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
   const ctrl_real ctrl_d1 = p->model.d[0], ctrl_m1 = p->model.m[0];
   const ctrl_real ctrl_qhat_mu1 = ctrl_m2 + ctrl_m3;
   const ctrl_real ctrl_qhat_s1 = ctrl_d1*ctrl_m1 + ctrl_l1*ctrl_qhat_mu1;
   const ctrl_real ctrl_d_perp1 = p->model.d_perp[0];
   const ctrl_real ctrl_qhat_h1 = ctrl_d_perp1*ctrl_m1;
   const ctrl_real ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*ctrl_qhat_h1 + ctrl_qhat_s1*sin_qhat1) + ctrl_qhat_Gsum2;
   const ctrl_real x14 = -ctrl_qhat_Gsum1 - ctrl_qhat_csum1 + u[0];
   const ctrl_real x6 = -ctrl_qhat_R2_3;
   const ctrl_real x7 = x6*x6;
   const ctrl_real ctrl_qhat_R1_3 = -cos_qhat2_m_qhat3*x3 + ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*x2;
   const ctrl_real ctrl_qhat_R1_2 = cos_qhat2*ctrl_l1*ctrl_qhat_s2 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + sin_qhat2*x1 + x6;
   const ctrl_real M1_2 = -ctrl_qhat_R1_2;
   const ctrl_real x12 = M1_2*x6 - ctrl_qhat_R1_3*ctrl_qhat_R2_2;
   const ctrl_real x11 = -M1_2*ctrl_qhat_R3_3 + ctrl_qhat_R1_3*x6;
   const ctrl_real ctrl_qhat_R1_1 = p->model.I[0] + ctrl_m1*(ctrl_d1*ctrl_d1 + ctrl_d_perp1*ctrl_d_perp1) + 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + ctrl_qhat_mu1*(ctrl_l1*ctrl_l1);
   const ctrl_real x8 = M1_2*M1_2;
   const ctrl_real x9 = ctrl_qhat_R1_3*ctrl_qhat_R1_3;
   const ctrl_real M_det = ctrl_qhat_R1_1*ctrl_qhat_R2_2*ctrl_qhat_R3_3 - ctrl_qhat_R1_1*x7 + 2*M1_2*ctrl_qhat_R1_3*x6 - ctrl_qhat_R2_2*x9 - ctrl_qhat_R3_3*x8;
   const ctrl_real M_idet = CTRL_R(1.0)/M_det;
   const ctrl_real M_x0_1 = M_idet*(x10*x11 + x12*x13 + x14*(ctrl_qhat_R2_2*ctrl_qhat_R3_3 - x7));
   out[1] = M_x0_1 + beta*x16 - CTRL_R(1.0)/CTRL_R(3.0)*eta1*theta1*theta1;
   const ctrl_real eta2 = s[10], theta2 = p->theta[1];
   out[2] = -eta2*theta2 - x0;
   const ctrl_real alpha2 = p->alpha[1];
   const ctrl_real x17 = alpha2*what2 + s[7];
   const ctrl_real x15 = -ctrl_qhat_R1_1*x6 + M1_2*ctrl_qhat_R1_3;
   const ctrl_real M_x0_2 = M_idet*(x10*(ctrl_qhat_R1_1*ctrl_qhat_R3_3 - x9) + x11*x14 + x13*x15);
   out[3] = M_x0_2 + beta*x17 - CTRL_R(1.0)/CTRL_R(3.0)*eta2*theta2*theta2;
   const ctrl_real eta3 = s[11], theta3 = p->theta[2];
   out[4] = -eta3*theta3 + what3;
   const ctrl_real alpha3 = p->alpha[2];
   const ctrl_real x18 = alpha3*what3 + s[8];
   const ctrl_real M_x0_3 = M_idet*(x10*x15 + x12*x14 + x13*(ctrl_qhat_R1_1*ctrl_qhat_R2_2 - x8));
   out[5] = M_x0_3 + beta*x18 - CTRL_R(1.0)/CTRL_R(3.0)*eta3*theta3*theta3;
   out[6] = -M_x0_1*alpha1 - alpha1*x16;
   out[7] = -M_x0_2*alpha2 - alpha2*x17;
   out[8] = -M_x0_3*alpha3 - alpha3*x18;
   out[9] = 3*theta1*(-eta1 + qhat1 - qm[0]);
   out[10] = 3*theta2*(-eta2 + qhat2 - qm[1]);
   out[11] = 3*theta3*(-eta3 + qhat3 - qm[2]);
}

/* DO (12) on the measured q, qdot, torque u held
 *   reads: z1=s[6], z2=s[7], z3=s[8], qm1=qm[0], qm2=qm[1], qm3=qm[2], w1=wm[0], w2=wm[1], w3=wm[2], u1=u[0],
 *          u2=u[1], u3=u[2]
 *   out[12]: qhat_dot1, what_dot1, qhat_dot2, what_dot2, qhat_dot3, what_dot3, zdot1, zdot2, zdot3, eta_dot1,
 *          eta_dot2, eta_dot3
 */
static void ctrl_obs_do(const ctrl_real * s, const ctrl_real * qm, const ctrl_real * wm, const ctrl_real * u, const ctrl_params * p, ctrl_real * out)
{
   out[0] = 0;
   out[1] = 0;
   out[2] = 0;
   out[3] = 0;
   out[4] = 0;
   out[5] = 0;
   const ctrl_real alpha1 = p->alpha[0], w1 = wm[0], ctrl_d3 = p->model.d[2], ctrl_d_perp3 = p->model.d_perp[2];
   const ctrl_real ctrl_m3 = p->model.m[2];
   const ctrl_real ctrl_qm_R3_3 = p->model.I[2] + ctrl_m3*(ctrl_d3*ctrl_d3 + ctrl_d_perp3*ctrl_d_perp3);
   const ctrl_real ctrl_d2 = p->model.d[1], ctrl_d_perp2 = p->model.d_perp[1], ctrl_l2 = p->model.l[1];
   const ctrl_real ctrl_m2 = p->model.m[1];
   const ctrl_real x4 = -ctrl_qm_R3_3;
   const ctrl_real qm3 = qm[2];
   const ctrl_real sin_qm3 = CTRL_SIN(qm3);
   const ctrl_real cos_qm3 = CTRL_COS(qm3);
   const ctrl_real ctrl_qm_s3 = ctrl_d3*ctrl_m3;
   const ctrl_real x3 = ctrl_l2*ctrl_qm_s3;
   const ctrl_real ctrl_qm_h3 = ctrl_d_perp3*ctrl_m3;
   const ctrl_real ctrl_qm_R2_3 = -cos_qm3*ctrl_l2*ctrl_qm_h3 - sin_qm3*x3 - x4;
   const ctrl_real ctrl_qm_R2_2 = p->model.I[1] + ctrl_m2*(ctrl_d2*ctrl_d2 + ctrl_d_perp2*ctrl_d_perp2) + ctrl_m3*(ctrl_l2*ctrl_l2) + 2*ctrl_qm_R2_3 + x4;
   const ctrl_real qm2 = qm[1];
   const ctrl_real sin_qm2 = CTRL_SIN(qm2);
   const ctrl_real cos_qm2 = CTRL_COS(qm2);
   const ctrl_real sin_qm2_m_qm3 = -cos_qm2*sin_qm3 + cos_qm3*sin_qm2;
   const ctrl_real cos_qm2_m_qm3 = cos_qm2*cos_qm3 + sin_qm2*sin_qm3;
   const ctrl_real ctrl_l1 = p->model.l[0];
   const ctrl_real x1 = ctrl_l1*ctrl_qm_s3;
   const ctrl_real x2 = ctrl_l1*ctrl_qm_h3;
   const ctrl_real ctrl_qm_A1_3 = -cos_qm2_m_qm3*x1 - sin_qm2_m_qm3*x2;
   const ctrl_real ctrl_qm_A2_3 = -cos_qm3*x3 + ctrl_l2*ctrl_qm_h3*sin_qm3;
   const ctrl_real ctrl_qm_wsq1 = w1*w1;
   const ctrl_real w2 = wm[1];
   const ctrl_real ctrl_qm_w2 = w1 - w2;
   const ctrl_real ctrl_qm_wsq2 = ctrl_qm_w2*ctrl_qm_w2;
   const ctrl_real ctrl_qm_csum3 = -ctrl_qm_A1_3*ctrl_qm_wsq1 - ctrl_qm_A2_3*ctrl_qm_wsq2;
   const ctrl_real ctrl_g = p->model.g, qm1 = qm[0];
   const ctrl_real sin_qm1 = CTRL_SIN(qm1);
   const ctrl_real cos_qm1 = CTRL_COS(qm1);
   const ctrl_real sin_qm1_m_qm2 = -cos_qm1*sin_qm2 + cos_qm2*sin_qm1;
   const ctrl_real cos_qm1_m_qm2 = cos_qm1*cos_qm2 + sin_qm1*sin_qm2;
   const ctrl_real sin_qm1_m_qm2_p_qm3 = cos_qm1_m_qm2*sin_qm3 + cos_qm3*sin_qm1_m_qm2;
   const ctrl_real cos_qm1_m_qm2_p_qm3 = cos_qm1_m_qm2*cos_qm3 - sin_qm1_m_qm2*sin_qm3;
   const ctrl_real ctrl_qm_Gsum3 = ctrl_g*(cos_qm1_m_qm2_p_qm3*ctrl_qm_s3 - ctrl_qm_h3*sin_qm1_m_qm2_p_qm3);
   const ctrl_real x12 = -ctrl_qm_Gsum3 - ctrl_qm_csum3 + u[2];
   const ctrl_real ctrl_qm_s2 = ctrl_d2*ctrl_m2 + ctrl_l2*ctrl_m3;
   const ctrl_real ctrl_qm_h2 = ctrl_d_perp2*ctrl_m2;
   const ctrl_real x0 = ctrl_l1*ctrl_qm_h2;
   const ctrl_real ctrl_qm_A1_2 = -cos_qm2*x0 + ctrl_l1*ctrl_qm_s2*sin_qm2;
   const ctrl_real w3 = wm[2];
   const ctrl_real ctrl_qm_w3 = ctrl_qm_w2 + w3;
   const ctrl_real ctrl_qm_wsq3 = ctrl_qm_w3*ctrl_qm_w3;
   const ctrl_real ctrl_qm_csum2 = -ctrl_qm_A1_2*ctrl_qm_wsq1 + ctrl_qm_A2_3*ctrl_qm_wsq3 + ctrl_qm_csum3;
   const ctrl_real ctrl_qm_Gsum2 = ctrl_g*(cos_qm1_m_qm2*ctrl_qm_h2 + ctrl_qm_s2*sin_qm1_m_qm2) + ctrl_qm_Gsum3;
   const ctrl_real x9 = ctrl_qm_Gsum2 + ctrl_qm_csum2 + u[1];
   const ctrl_real ctrl_qm_csum1 = ctrl_qm_A1_2*ctrl_qm_wsq2 + ctrl_qm_A1_3*ctrl_qm_wsq3 + ctrl_qm_csum2;
   const ctrl_real ctrl_d1 = p->model.d[0], ctrl_m1 = p->model.m[0];
   const ctrl_real ctrl_qm_mu1 = ctrl_m2 + ctrl_m3;
   const ctrl_real ctrl_qm_s1 = ctrl_d1*ctrl_m1 + ctrl_l1*ctrl_qm_mu1;
   const ctrl_real ctrl_d_perp1 = p->model.d_perp[0];
   const ctrl_real ctrl_qm_h1 = ctrl_d_perp1*ctrl_m1;
   const ctrl_real ctrl_qm_Gsum1 = ctrl_g*(cos_qm1*ctrl_qm_h1 + ctrl_qm_s1*sin_qm1) + ctrl_qm_Gsum2;
   const ctrl_real x13 = -ctrl_qm_Gsum1 - ctrl_qm_csum1 + u[0];
   const ctrl_real x5 = -ctrl_qm_R2_3;
   const ctrl_real x6 = x5*x5;
   const ctrl_real ctrl_qm_R1_3 = -cos_qm2_m_qm3*x2 + ctrl_qm_R2_3 + sin_qm2_m_qm3*x1;
   const ctrl_real ctrl_qm_R1_2 = cos_qm2*ctrl_l1*ctrl_qm_s2 + ctrl_qm_R1_3 + ctrl_qm_R2_2 + sin_qm2*x0 + x5;
   const ctrl_real M1_2 = -ctrl_qm_R1_2;
   const ctrl_real x11 = M1_2*x5 - ctrl_qm_R1_3*ctrl_qm_R2_2;
   const ctrl_real x10 = -M1_2*ctrl_qm_R3_3 + ctrl_qm_R1_3*x5;
   const ctrl_real ctrl_qm_R1_1 = p->model.I[0] + ctrl_m1*(ctrl_d1*ctrl_d1 + ctrl_d_perp1*ctrl_d_perp1) + 2*ctrl_qm_R1_2 - ctrl_qm_R2_2 + ctrl_qm_mu1*(ctrl_l1*ctrl_l1);
   const ctrl_real x7 = M1_2*M1_2;
   const ctrl_real x8 = ctrl_qm_R1_3*ctrl_qm_R1_3;
   const ctrl_real M_det = ctrl_qm_R1_1*ctrl_qm_R2_2*ctrl_qm_R3_3 - ctrl_qm_R1_1*x6 + 2*M1_2*ctrl_qm_R1_3*x5 - ctrl_qm_R2_2*x8 - ctrl_qm_R3_3*x7;
   const ctrl_real M_idet = CTRL_R(1.0)/M_det;
   const ctrl_real M_x0_1 = M_idet*(x10*x9 + x11*x12 + x13*(ctrl_qm_R2_2*ctrl_qm_R3_3 - x6));
   out[6] = -M_x0_1*alpha1 - alpha1*(alpha1*w1 + s[6]);
   const ctrl_real alpha2 = p->alpha[1];
   const ctrl_real x14 = -ctrl_qm_R1_1*x5 + M1_2*ctrl_qm_R1_3;
   const ctrl_real M_x0_2 = M_idet*(x10*x13 + x12*x14 + x9*(ctrl_qm_R1_1*ctrl_qm_R3_3 - x8));
   out[7] = -M_x0_2*alpha2 - alpha2*(alpha2*w2 + s[7]);
   const ctrl_real alpha3 = p->alpha[2];
   const ctrl_real M_x0_3 = M_idet*(x11*x13 + x12*(ctrl_qm_R1_1*ctrl_qm_R2_2 - x7) + x14*x9);
   out[8] = -M_x0_3*alpha3 - alpha3*(alpha3*w3 + s[8]);
   out[9] = 0;
   out[10] = 0;
   out[11] = 0;
}

/* tauhat = z + alpha w (12) and its torque form M(q) tauhat (17)
 *   reads: q1=x[0], q2=x[2], q3=x[4], w1=x[1], w2=x[3], w3=x[5], z1=z[0], z2=z[1], z3=z[2]
 *   out[6]: tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3
 */
static void ctrl_estimates(const ctrl_real * x, const ctrl_real * z, const ctrl_params * p, ctrl_real * out)
{
   const ctrl_real x1 = p->alpha[0]*x[1] + z[0];
   out[0] = x1;
   const ctrl_real x2 = p->alpha[1]*x[3] + z[1];
   out[1] = x2;
   const ctrl_real x3 = p->alpha[2]*x[5] + z[2];
   out[2] = x3;
   const ctrl_real ctrl_l1 = p->model.l[0], q2 = x[2];
   const ctrl_real sin_q2 = CTRL_SIN(q2);
   const ctrl_real cos_q2 = CTRL_COS(q2);
   const ctrl_real q3 = x[4];
   const ctrl_real sin_q3 = CTRL_SIN(q3);
   const ctrl_real cos_q3 = CTRL_COS(q3);
   const ctrl_real sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const ctrl_real cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const ctrl_real ctrl_d3 = p->model.d[2], ctrl_m3 = p->model.m[2];
   const ctrl_real ctrl_q_s3 = ctrl_d3*ctrl_m3;
   const ctrl_real ctrl_d_perp3 = p->model.d_perp[2];
   const ctrl_real ctrl_q_h3 = ctrl_d_perp3*ctrl_m3;
   const ctrl_real ctrl_l2 = p->model.l[1];
   const ctrl_real ctrl_q_R3_3 = p->model.I[2] + ctrl_m3*(ctrl_d3*ctrl_d3 + ctrl_d_perp3*ctrl_d_perp3);
   const ctrl_real x0 = -ctrl_q_R3_3;
   const ctrl_real ctrl_q_R2_3 = -cos_q3*ctrl_l2*ctrl_q_h3 - ctrl_l2*ctrl_q_s3*sin_q3 - x0;
   const ctrl_real ctrl_q_R1_3 = -cos_q2_m_q3*ctrl_l1*ctrl_q_h3 + ctrl_l1*ctrl_q_s3*sin_q2_m_q3 + ctrl_q_R2_3;
   const ctrl_real ctrl_d2 = p->model.d[1], ctrl_m2 = p->model.m[1];
   const ctrl_real ctrl_q_s2 = ctrl_d2*ctrl_m2 + ctrl_l2*ctrl_m3;
   const ctrl_real ctrl_d_perp2 = p->model.d_perp[1];
   const ctrl_real ctrl_q_h2 = ctrl_d_perp2*ctrl_m2;
   const ctrl_real ctrl_q_R2_2 = p->model.I[1] + ctrl_m2*(ctrl_d2*ctrl_d2 + ctrl_d_perp2*ctrl_d_perp2) + ctrl_m3*(ctrl_l2*ctrl_l2) + 2*ctrl_q_R2_3 + x0;
   const ctrl_real ctrl_q_R1_2 = cos_q2*ctrl_l1*ctrl_q_s2 + ctrl_l1*ctrl_q_h2*sin_q2 + ctrl_q_R1_3 + ctrl_q_R2_2 - ctrl_q_R2_3;
   const ctrl_real ctrl_d1 = p->model.d[0], ctrl_d_perp1 = p->model.d_perp[0];
   const ctrl_real ctrl_q_mu1 = ctrl_m2 + ctrl_m3;
   const ctrl_real ctrl_q_R1_1 = p->model.I[0] + p->model.m[0]*(ctrl_d1*ctrl_d1 + ctrl_d_perp1*ctrl_d_perp1) + 2*ctrl_q_R1_2 - ctrl_q_R2_2 + ctrl_q_mu1*(ctrl_l1*ctrl_l1);
   out[3] = ctrl_q_R1_1*x1 - ctrl_q_R1_2*x2 + ctrl_q_R1_3*x3;
   out[4] = -ctrl_q_R1_2*x1 + ctrl_q_R2_2*x2 - ctrl_q_R2_3*x3;
   out[5] = ctrl_q_R1_3*x1 - ctrl_q_R2_3*x2 + ctrl_q_R3_3*x3;
}

/* flatness torque (18-19, 28-29) from (q, w), tauhat and the reference q_d, qdot_d, qddot_d
 *   reads: q1=x[0], q2=x[2], q3=x[4], w1=x[1], w2=x[3], w3=x[5], tauhat1=tauhat[0], tauhat2=tauhat[1],
 *          tauhat3=tauhat[2], qd1=qd[0], qd2=qd[1], qd3=qd[2], qd_dot1=qd_dot[0], qd_dot2=qd_dot[1],
 *          qd_dot3=qd_dot[2], qd_ddot1=qd_ddot[0], qd_ddot2=qd_ddot[1], qd_ddot3=qd_ddot[2]
 *   out[3]: tau1, tau2, tau3
 */
static void ctrl_flatness(const ctrl_real * x, const ctrl_real * tauhat, const ctrl_real * qd, const ctrl_real * qd_dot, const ctrl_real * qd_ddot, const ctrl_params * p, ctrl_real * out)
{
   const ctrl_real q1 = x[0], w1 = x[1];
   const ctrl_real x6 = -p->kd[0]*(-qd_dot[0] + w1) - p->kp[0]*(q1 - qd[0]) + qd_ddot[0] - tauhat[0];
   const ctrl_real q3 = x[4], w3 = x[5];
   const ctrl_real x7 = -p->kd[2]*(-qd_dot[2] + w3) - p->kp[2]*(q3 - qd[2]) + qd_ddot[2] - tauhat[2];
   const ctrl_real q2 = x[2];
   const ctrl_real x0 = -x[3];
   const ctrl_real x8 = -p->kd[1]*(-qd_dot[1] - x0) - p->kp[1]*(q2 - qd[1]) + qd_ddot[1] - tauhat[1];
   const ctrl_real sin_q2 = CTRL_SIN(q2);
   const ctrl_real cos_q2 = CTRL_COS(q2);
   const ctrl_real sin_q3 = CTRL_SIN(q3);
   const ctrl_real cos_q3 = CTRL_COS(q3);
   const ctrl_real sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const ctrl_real cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const ctrl_real ctrl_l1 = p->model.l[0], ctrl_d3 = p->model.d[2], ctrl_m3 = p->model.m[2];
   const ctrl_real ctrl_q_s3 = ctrl_d3*ctrl_m3;
   const ctrl_real x2 = ctrl_l1*ctrl_q_s3;
   const ctrl_real ctrl_d_perp3 = p->model.d_perp[2];
   const ctrl_real ctrl_q_h3 = ctrl_d_perp3*ctrl_m3;
   const ctrl_real x3 = ctrl_l1*ctrl_q_h3;
   const ctrl_real ctrl_l2 = p->model.l[1];
   const ctrl_real x4 = ctrl_l2*ctrl_q_s3;
   const ctrl_real ctrl_q_R3_3 = p->model.I[2] + ctrl_m3*(ctrl_d3*ctrl_d3 + ctrl_d_perp3*ctrl_d_perp3);
   const ctrl_real x5 = -ctrl_q_R3_3;
   const ctrl_real ctrl_q_R2_3 = -cos_q3*ctrl_l2*ctrl_q_h3 - sin_q3*x4 - x5;
   const ctrl_real ctrl_q_R1_3 = -cos_q2_m_q3*x3 + ctrl_q_R2_3 + sin_q2_m_q3*x2;
   const ctrl_real ctrl_d2 = p->model.d[1], ctrl_m2 = p->model.m[1];
   const ctrl_real ctrl_q_s2 = ctrl_d2*ctrl_m2 + ctrl_l2*ctrl_m3;
   const ctrl_real ctrl_d_perp2 = p->model.d_perp[1];
   const ctrl_real ctrl_q_h2 = ctrl_d_perp2*ctrl_m2;
   const ctrl_real x1 = ctrl_l1*ctrl_q_h2;
   const ctrl_real ctrl_q_R2_2 = p->model.I[1] + ctrl_m2*(ctrl_d2*ctrl_d2 + ctrl_d_perp2*ctrl_d_perp2) + ctrl_m3*(ctrl_l2*ctrl_l2) + 2*ctrl_q_R2_3 + x5;
   const ctrl_real ctrl_q_R1_2 = cos_q2*ctrl_l1*ctrl_q_s2 + ctrl_q_R1_3 + ctrl_q_R2_2 - ctrl_q_R2_3 + sin_q2*x1;
   const ctrl_real ctrl_d1 = p->model.d[0], ctrl_d_perp1 = p->model.d_perp[0], ctrl_m1 = p->model.m[0];
   const ctrl_real ctrl_q_mu1 = ctrl_m2 + ctrl_m3;
   const ctrl_real ctrl_q_R1_1 = p->model.I[0] + ctrl_m1*(ctrl_d1*ctrl_d1 + ctrl_d_perp1*ctrl_d_perp1) + 2*ctrl_q_R1_2 - ctrl_q_R2_2 + ctrl_q_mu1*(ctrl_l1*ctrl_l1);
   const ctrl_real ctrl_q_A1_2 = -cos_q2*x1 + ctrl_l1*ctrl_q_s2*sin_q2;
   const ctrl_real ctrl_q_A1_3 = -cos_q2_m_q3*x2 - sin_q2_m_q3*x3;
   const ctrl_real ctrl_q_w2 = w1 + x0;
   const ctrl_real ctrl_q_wsq2 = ctrl_q_w2*ctrl_q_w2;
   const ctrl_real ctrl_q_w3 = ctrl_q_w2 + w3;
   const ctrl_real ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
   const ctrl_real ctrl_q_A2_3 = -cos_q3*x4 + ctrl_l2*ctrl_q_h3*sin_q3;
   const ctrl_real ctrl_q_wsq1 = w1*w1;
   const ctrl_real ctrl_q_csum3 = -ctrl_q_A1_3*ctrl_q_wsq1 - ctrl_q_A2_3*ctrl_q_wsq2;
   const ctrl_real ctrl_q_csum2 = -ctrl_q_A1_2*ctrl_q_wsq1 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
   const ctrl_real ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
   const ctrl_real ctrl_g = p->model.g;
   const ctrl_real sin_q1 = CTRL_SIN(q1);
   const ctrl_real cos_q1 = CTRL_COS(q1);
   const ctrl_real ctrl_q_s1 = ctrl_d1*ctrl_m1 + ctrl_l1*ctrl_q_mu1;
   const ctrl_real ctrl_q_h1 = ctrl_d_perp1*ctrl_m1;
   const ctrl_real sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const ctrl_real cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const ctrl_real sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const ctrl_real cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const ctrl_real ctrl_q_Gsum3 = ctrl_g*(cos_q1_m_q2_p_q3*ctrl_q_s3 - ctrl_q_h3*sin_q1_m_q2_p_q3);
   const ctrl_real ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*ctrl_q_h2 + ctrl_q_s2*sin_q1_m_q2) + ctrl_q_Gsum3;
   const ctrl_real ctrl_q_Gsum1 = ctrl_g*(cos_q1*ctrl_q_h1 + ctrl_q_s1*sin_q1) + ctrl_q_Gsum2;
   out[0] = ctrl_q_Gsum1 + ctrl_q_R1_1*x6 - ctrl_q_R1_2*x8 + ctrl_q_R1_3*x7 + ctrl_q_csum1;
   out[1] = -ctrl_q_Gsum2 - ctrl_q_R1_2*x6 + ctrl_q_R2_2*x8 - ctrl_q_R2_3*x7 - ctrl_q_csum2;
   out[2] = ctrl_q_Gsum3 + ctrl_q_R1_3*x6 - ctrl_q_R2_3*x8 + ctrl_q_R3_3*x7 + ctrl_q_csum3;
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
    dst[8] = src[8];
    dst[9] = src[9];
    dst[10] = src[10];
    dst[11] = src[11];
}

/* dst = src, one value per joint (straight-line: no library copy) */
static void ctrl_copy_joints(ctrl_real *dst, const ctrl_real *src)
{
    dst[0] = src[0];
    dst[1] = src[1];
    dst[2] = src[2];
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
    c->s[4] = q[2];
    c->s[5] = 0;
    c->s[6] = 0;
    c->s[7] = 0;
    c->s[8] = 0;
    c->s[9] = 0;
    c->s[10] = 0;
    c->s[11] = 0;
    c->tau[0] = 0;
    c->tau[1] = 0;
    c->tau[2] = 0;
    c->tauhat[0] = 0;
    c->tauhat[1] = 0;
    c->tauhat[2] = 0;
    c->tauhat_d[0] = 0;
    c->tauhat_d[1] = 0;
    c->tauhat_d[2] = 0;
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
