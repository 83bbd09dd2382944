/* Model exo2 (hip and knee, the paper's leg (Table 1)): closed loops of models/exo2.toml.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of ../shared/DESIGN.md. Do not edit by hand:
 * change derive/ and run `make derive`.
 */
#include <math.h>

#include "exo2_closed_loop.h"

/* sin, cos of ref_freq_i t per joint: the trig input of the _ref and lane kernels
 *   in[0]: 
 *   out[4]: sin(ref_freq1*t), cos(ref_freq1*t), sin(ref_freq2*t), cos(ref_freq2*t)
 */
void exo2_reference_trig(double t, const exo2_params * p, double * out)
{
   const double ref_freq1 = p->ref_freq[0];
   const double ref_freq2 = p->ref_freq[1];
   const double sin_ref_freq1t = sin(ref_freq1*t);
   const double cos_ref_freq1t = cos(ref_freq1*t);
   const double sin_ref_freq2t = sin(ref_freq2*t);
   const double cos_ref_freq2t = cos(ref_freq2*t);
   out[0] = sin_ref_freq1t;
   out[1] = cos_ref_freq1t;
   out[2] = sin_ref_freq2t;
   out[3] = cos_ref_freq2t;
}

/* closed-loop state derivative, the plant alone, tau = 0 (eq. 1)
 *   in[4]: q1, q1dot, q2, q2dot
 *   out[4]: dq1, dq1dot, dq2, dq2dot
 */
void exo2_rhs_passive_lagrangian_ref(double t, const double * state, const exo2_params * p, int dist_on, const double * trig, double * out)
{
   (void)t;
   (void)trig;
   const double plant_m1 = p->plant.m[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_I1 = p->plant.I[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_l2 = p->plant.l[1];
   const double plant_d2 = p->plant.d[1];
   const double plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0];
   const double r11 = p->r[0][0];
   const double k12 = p->k[0][1];
   const double r12 = p->r[0][1];
   const double tau_load2 = p->tau_load[1];
   const double k21 = p->k[1][0];
   const double r21 = p->r[1][0];
   const double k22 = p->k[1][1];
   const double r22 = p->r[1][1];
   const double q1 = state[0];
   const double q1dot = state[1];
   const double q2 = state[2];
   const double q2dot = state[3];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = x1 + x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = plant_g*plant_m2;
   const double x12 = plant_d2*sin_q1_m_q2*x11;
   const double x13 = sin_q2*x0;
   const double x14 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x15 = cos_q1_m_q2*plant_l2;
   const double x16 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x17 = plant_l2*sin_q1_m_q2;
   const double x18 = x10*(dist_on*(tau_load2 - x14*x15 - x16*x17) + x12 - x13*q1dot*q1dot);
   const double x19 = plant_l1*sin_q1;
   const double x20 = x10*(dist_on*(tau_load1 + x14*(cos_q1*plant_l1 + x15) + x16*(x17 + x19)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*x19 - x12 - x13*q2dot*q2dot);
   out[0] = q1dot;
   out[1] = x18*x5 + x20*x4;
   out[2] = q2dot;
   out[3] = x18*(plant_I1 + 2*x1 + x4 + x6 + x8) + x20*x5;
}

/* closed-loop state derivative, the plant alone, tau = 0 (eq. 1)
 *   state[4]: q1, q1dot, q2, q2dot
 *   out[4]: dq1, dq1dot, dq2, dq2dot
 */
void exo2_rhs_passive_lagrangian(double t, const double * state, const exo2_params * p, int dist_on, double * out)
{
   double trig[4];
   exo2_reference_trig(t, p, trig);
   exo2_rhs_passive_lagrangian_ref(t, state, p, dist_on, trig, out);
}

/* state derivative, then the recorded outputs, the plant alone, tau = 0 (eq. 1)
 *   in[4]: q1, q1dot, q2, q2dot
 *   out[16]: dq1, dq1dot, dq2, dq2dot, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_record_passive_lagrangian_ref(double t, const double * state, const exo2_params * p, int dist_on, const double * trig, double * out)
{
   (void)t;
   const double plant_m1 = p->plant.m[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_I1 = p->plant.I[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_l2 = p->plant.l[1];
   const double plant_d2 = p->plant.d[1];
   const double plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ref_amp1 = p->ref_amp[0];
   const double ref_freq1 = p->ref_freq[0];
   const double ref_offset1 = p->ref_offset[0];
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0];
   const double r11 = p->r[0][0];
   const double k12 = p->k[0][1];
   const double r12 = p->r[0][1];
   const double ref_amp2 = p->ref_amp[1];
   const double ref_freq2 = p->ref_freq[1];
   const double ref_offset2 = p->ref_offset[1];
   const double tau_load2 = p->tau_load[1];
   const double k21 = p->k[1][0];
   const double r21 = p->r[1][0];
   const double k22 = p->k[1][1];
   const double r22 = p->r[1][1];
   const double q1 = state[0];
   const double q1dot = state[1];
   const double q2 = state[2];
   const double q2dot = state[3];
   const double trig0 = trig[0];
   const double trig1 = trig[1];
   const double trig2 = trig[2];
   const double trig3 = trig[3];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = x1 + x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = plant_g*plant_m2;
   const double x12 = plant_d2*sin_q1_m_q2*x11;
   const double x13 = sin_q2*x0;
   const double x14 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x15 = cos_q1_m_q2*plant_l2;
   const double x16 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x17 = plant_l2*sin_q1_m_q2;
   const double x18 = dist_on*(tau_load2 - x14*x15 - x16*x17);
   const double x19 = x10*(x12 - x13*q1dot*q1dot + x18);
   const double x20 = plant_l1*sin_q1;
   const double x21 = tau_load1 + x14*(cos_q1*plant_l1 + x15) + x16*(x17 + x20);
   const double x22 = x10*(dist_on*x21 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*x20 - x12 - x13*q2dot*q2dot);
   out[0] = q1dot;
   out[1] = x19*x5 + x22*x4;
   out[2] = q2dot;
   out[3] = x19*(plant_I1 + 2*x1 + x4 + x6 + x8) + x22*x5;
   out[4] = 0;
   out[5] = 0;
   out[6] = dist_on*x21;
   out[7] = x18;
   out[8] = 0;
   out[9] = 0;
   out[10] = 0;
   out[11] = 0;
   out[12] = ref_amp1*trig0 + ref_offset1;
   out[13] = ref_amp1*ref_freq1*trig1;
   out[14] = ref_amp2*trig2 + ref_offset2;
   out[15] = ref_amp2*ref_freq2*trig3;
}

/* state derivative, then the recorded outputs, the plant alone, tau = 0 (eq. 1)
 *   state[4]: q1, q1dot, q2, q2dot
 *   out[16]: dq1, dq1dot, dq2, dq2dot, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_record_passive_lagrangian(double t, const double * state, const exo2_params * p, int dist_on, double * out)
{
   double trig[4];
   exo2_reference_trig(t, p, trig);
   exo2_record_passive_lagrangian_ref(t, state, p, dist_on, trig, out);
}

/* closed-loop state derivative, section 6.1: flatness law (18-19) without DO
 *   in[4]: q1, q1dot, q2, q2dot
 *   out[4]: dq1, dq1dot, dq2, dq2dot
 */
void exo2_rhs_nominal_lagrangian_ref(double t, const double * state, const exo2_params * p, int dist_on, const double * trig, double * out)
{
   (void)t;
   const double plant_m1 = p->plant.m[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_I1 = p->plant.I[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_l2 = p->plant.l[1];
   const double plant_d2 = p->plant.d[1];
   const double plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double kp1 = p->kp[0];
   const double kd1 = p->kd[0];
   const double ref_amp1 = p->ref_amp[0];
   const double ref_freq1 = p->ref_freq[0];
   const double ref_offset1 = p->ref_offset[0];
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0];
   const double r11 = p->r[0][0];
   const double k12 = p->k[0][1];
   const double r12 = p->r[0][1];
   const double kp2 = p->kp[1];
   const double kd2 = p->kd[1];
   const double ref_amp2 = p->ref_amp[1];
   const double ref_freq2 = p->ref_freq[1];
   const double ref_offset2 = p->ref_offset[1];
   const double tau_load2 = p->tau_load[1];
   const double k21 = p->k[1][0];
   const double r21 = p->r[1][0];
   const double k22 = p->k[1][1];
   const double r22 = p->r[1][1];
   const double q1 = state[0];
   const double q1dot = state[1];
   const double q2 = state[2];
   const double q2dot = state[3];
   const double trig0 = trig[0];
   const double trig1 = trig[1];
   const double trig2 = trig[2];
   const double trig3 = trig[3];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = x1 + x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = plant_g*plant_m2;
   const double x12 = plant_d2*sin_q1_m_q2*x11;
   const double x13 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
   const double x14 = ctrl_l1*ctrl_m2;
   const double x15 = ctrl_d2*x14;
   const double x16 = sin_q2*(q1dot*q1dot);
   const double x17 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x18 = ref_amp2*trig2;
   const double x19 = -kd2*(q2dot - ref_amp2*ref_freq2*trig3) - kp2*(q2 - ref_offset2 - x18) - x18*ref_freq2*ref_freq2;
   const double x20 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x21 = cos_q1_m_q2*plant_l2;
   const double x22 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x23 = plant_l2*sin_q1_m_q2;
   const double x24 = cos_q2*x15;
   const double x25 = -x17 - x24;
   const double x26 = ref_amp1*trig0;
   const double x27 = -kd1*(q1dot - ref_amp1*ref_freq1*trig1) - kp1*(q1 - ref_offset1 - x26) - x26*ref_freq1*ref_freq1;
   const double x28 = x10*(dist_on*(tau_load2 - x20*x21 - x22*x23) - x0*x16 + x12 - x13 + x15*x16 + x17*x19 + x25*x27);
   const double x29 = ctrl_g*sin_q1;
   const double x30 = plant_l1*sin_q1;
   const double x31 = sin_q2*(q2dot*q2dot);
   const double x32 = 2*q1dot*q2dot*sin_q2;
   const double x33 = x10*(ctrl_d1*ctrl_m1*x29 + dist_on*(tau_load1 + x20*(cos_q1*plant_l1 + x21) + x22*(x23 + x30)) - plant_d1*plant_g*plant_m1*sin_q1 - x0*x31 + x0*x32 - x11*x30 - x12 + x13 + x14*x29 + x15*x31 - x15*x32 + x19*x25 + x27*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x17 + 2*x24));
   out[0] = q1dot;
   out[1] = x28*x5 + x33*x4;
   out[2] = q2dot;
   out[3] = x28*(plant_I1 + 2*x1 + x4 + x6 + x8) + x33*x5;
}

/* closed-loop state derivative, section 6.1: flatness law (18-19) without DO
 *   state[4]: q1, q1dot, q2, q2dot
 *   out[4]: dq1, dq1dot, dq2, dq2dot
 */
void exo2_rhs_nominal_lagrangian(double t, const double * state, const exo2_params * p, int dist_on, double * out)
{
   double trig[4];
   exo2_reference_trig(t, p, trig);
   exo2_rhs_nominal_lagrangian_ref(t, state, p, dist_on, trig, out);
}

/* state derivative, then the recorded outputs, section 6.1: flatness law (18-19) without DO
 *   in[4]: q1, q1dot, q2, q2dot
 *   out[16]: dq1, dq1dot, dq2, dq2dot, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_record_nominal_lagrangian_ref(double t, const double * state, const exo2_params * p, int dist_on, const double * trig, double * out)
{
   (void)t;
   const double plant_m1 = p->plant.m[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_I1 = p->plant.I[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_l2 = p->plant.l[1];
   const double plant_d2 = p->plant.d[1];
   const double plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double kp1 = p->kp[0];
   const double kd1 = p->kd[0];
   const double ref_amp1 = p->ref_amp[0];
   const double ref_freq1 = p->ref_freq[0];
   const double ref_offset1 = p->ref_offset[0];
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0];
   const double r11 = p->r[0][0];
   const double k12 = p->k[0][1];
   const double r12 = p->r[0][1];
   const double kp2 = p->kp[1];
   const double kd2 = p->kd[1];
   const double ref_amp2 = p->ref_amp[1];
   const double ref_freq2 = p->ref_freq[1];
   const double ref_offset2 = p->ref_offset[1];
   const double tau_load2 = p->tau_load[1];
   const double k21 = p->k[1][0];
   const double r21 = p->r[1][0];
   const double k22 = p->k[1][1];
   const double r22 = p->r[1][1];
   const double q1 = state[0];
   const double q1dot = state[1];
   const double q2 = state[2];
   const double q2dot = state[3];
   const double trig0 = trig[0];
   const double trig1 = trig[1];
   const double trig2 = trig[2];
   const double trig3 = trig[3];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = x1 + x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x12 = cos_q1_m_q2*plant_l2;
   const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x14 = plant_l2*sin_q1_m_q2;
   const double x15 = dist_on*(tau_load2 - x11*x12 - x13*x14);
   const double x16 = plant_g*plant_m2;
   const double x17 = plant_d2*sin_q1_m_q2*x16;
   const double x18 = sin_q2*(q1dot*q1dot);
   const double x19 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x23 = ref_amp2*trig2;
   const double x24 = ref_amp2*ref_freq2*trig3;
   const double x25 = ref_offset2 + x23;
   const double x26 = -kd2*(q2dot - x24) - kp2*(q2 - x25) - x23*ref_freq2*ref_freq2;
   const double x27 = cos_q2*x21;
   const double x28 = -x22 - x27;
   const double x29 = ref_amp1*trig0;
   const double x30 = ref_amp1*ref_freq1*trig1;
   const double x31 = ref_offset1 + x29;
   const double x32 = -kd1*(q1dot - x30) - kp1*(q1 - x31) - x29*ref_freq1*ref_freq1;
   const double x33 = x18*x21 - x19 + x22*x26 + x28*x32;
   const double x34 = x10*(-x0*x18 + x15 + x17 + x33);
   const double x35 = plant_l1*sin_q1;
   const double x36 = dist_on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x14 + x35));
   const double x37 = sin_q2*(q2dot*q2dot);
   const double x38 = 2*q1dot*q2dot*sin_q2;
   const double x39 = ctrl_g*sin_q1;
   const double x40 = ctrl_d1*ctrl_m1*x39 + x19 + x20*x39 + x21*x37 - x21*x38 + x26*x28 + x32*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x22 + 2*x27);
   const double x41 = x10*(-plant_d1*plant_g*plant_m1*sin_q1 - x0*x37 + x0*x38 - x16*x35 - x17 + x36 + x40);
   out[0] = q1dot;
   out[1] = x34*x5 + x4*x41;
   out[2] = q2dot;
   out[3] = x34*(plant_I1 + 2*x1 + x4 + x6 + x8) + x41*x5;
   out[4] = x40;
   out[5] = x33;
   out[6] = x36;
   out[7] = x15;
   out[8] = 0;
   out[9] = 0;
   out[10] = 0;
   out[11] = 0;
   out[12] = x31;
   out[13] = x30;
   out[14] = x25;
   out[15] = x24;
}

/* state derivative, then the recorded outputs, section 6.1: flatness law (18-19) without DO
 *   state[4]: q1, q1dot, q2, q2dot
 *   out[16]: dq1, dq1dot, dq2, dq2dot, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_record_nominal_lagrangian(double t, const double * state, const exo2_params * p, int dist_on, double * out)
{
   double trig[4];
   exo2_reference_trig(t, p, trig);
   exo2_record_nominal_lagrangian_ref(t, state, p, dist_on, trig, out);
}

/* closed-loop state derivative, section 6.2: flatness law with DO (12), full state
 *   in[6]: q1, q1dot, q2, q2dot, z1, z2
 *   out[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 */
void exo2_rhs_do_full_state_lagrangian_ref(double t, const double * state, const exo2_params * p, int dist_on, const double * trig, double * out)
{
   (void)t;
   const double plant_m1 = p->plant.m[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_I1 = p->plant.I[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_l2 = p->plant.l[1];
   const double plant_d2 = p->plant.d[1];
   const double plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double kp1 = p->kp[0];
   const double kd1 = p->kd[0];
   const double alpha1 = p->alpha[0];
   const double ref_amp1 = p->ref_amp[0];
   const double ref_freq1 = p->ref_freq[0];
   const double ref_offset1 = p->ref_offset[0];
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0];
   const double r11 = p->r[0][0];
   const double k12 = p->k[0][1];
   const double r12 = p->r[0][1];
   const double kp2 = p->kp[1];
   const double kd2 = p->kd[1];
   const double alpha2 = p->alpha[1];
   const double ref_amp2 = p->ref_amp[1];
   const double ref_freq2 = p->ref_freq[1];
   const double ref_offset2 = p->ref_offset[1];
   const double tau_load2 = p->tau_load[1];
   const double k21 = p->k[1][0];
   const double r21 = p->r[1][0];
   const double k22 = p->k[1][1];
   const double r22 = p->r[1][1];
   const double q1 = state[0];
   const double q1dot = state[1];
   const double q2 = state[2];
   const double q2dot = state[3];
   const double z1 = state[4];
   const double z2 = state[5];
   const double trig0 = trig[0];
   const double trig1 = trig[1];
   const double trig2 = trig[2];
   const double trig3 = trig[3];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = x1 + x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = plant_g*plant_m2;
   const double x12 = plant_d2*sin_q1_m_q2*x11;
   const double x13 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
   const double x14 = ctrl_l1*ctrl_m2;
   const double x15 = ctrl_d2*x14;
   const double x16 = sin_q2*(q1dot*q1dot);
   const double x17 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x18 = ref_amp2*trig2;
   const double x19 = alpha2*q2dot + z2;
   const double x20 = x18*(ref_freq2*ref_freq2) + x19;
   const double x21 = -kd2*(q2dot - ref_amp2*ref_freq2*trig3) - kp2*(q2 - ref_offset2 - x18) - x20;
   const double x22 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x23 = cos_q1_m_q2*plant_l2;
   const double x24 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x25 = plant_l2*sin_q1_m_q2;
   const double x26 = cos_q2*x15;
   const double x27 = -x17 - x26;
   const double x28 = ref_amp1*trig0;
   const double x29 = alpha1*q1dot + z1;
   const double x30 = x28*(ref_freq1*ref_freq1) + x29;
   const double x31 = -kd1*(q1dot - ref_amp1*ref_freq1*trig1) - kp1*(q1 - ref_offset1 - x28) - x30;
   const double x32 = x10*(dist_on*(tau_load2 - x22*x23 - x24*x25) - x0*x16 + x12 - x13 + x15*x16 + x17*x21 + x27*x31);
   const double x33 = ctrl_g*sin_q1;
   const double x34 = plant_l1*sin_q1;
   const double x35 = sin_q2*(q2dot*q2dot);
   const double x36 = 2*q1dot*q2dot*sin_q2;
   const double x37 = x10*(ctrl_d1*ctrl_m1*x33 + dist_on*(tau_load1 + x22*(cos_q1*plant_l1 + x23) + x24*(x25 + x34)) - plant_d1*plant_g*plant_m1*sin_q1 - x0*x35 + x0*x36 - x11*x34 - x12 + x13 + x14*x33 + x15*x35 - x15*x36 + x21*x27 + x31*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x17 + 2*x26));
   out[0] = q1dot;
   out[1] = x32*x5 + x37*x4;
   out[2] = q2dot;
   out[3] = x32*(plant_I1 + 2*x1 + x4 + x6 + x8) + x37*x5;
   out[4] = -alpha1*x29 - alpha1*(-kd1*q1dot + kd1*ref_amp1*ref_freq1*trig1 - kp1*q1 + kp1*ref_amp1*trig0 + kp1*ref_offset1 - x30);
   out[5] = -alpha2*x19 - alpha2*(-kd2*q2dot + kd2*ref_amp2*ref_freq2*trig3 - kp2*q2 + kp2*ref_amp2*trig2 + kp2*ref_offset2 - x20);
}

/* closed-loop state derivative, section 6.2: flatness law with DO (12), full state
 *   state[6]: q1, q1dot, q2, q2dot, z1, z2
 *   out[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 */
void exo2_rhs_do_full_state_lagrangian(double t, const double * state, const exo2_params * p, int dist_on, double * out)
{
   double trig[4];
   exo2_reference_trig(t, p, trig);
   exo2_rhs_do_full_state_lagrangian_ref(t, state, p, dist_on, trig, out);
}

/* state derivative, then the recorded outputs, section 6.2: flatness law with DO (12), full state
 *   in[6]: q1, q1dot, q2, q2dot, z1, z2
 *   out[18]: dq1, dq1dot, dq2, dq2dot, dz1, dz2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_record_do_full_state_lagrangian_ref(double t, const double * state, const exo2_params * p, int dist_on, const double * trig, double * out)
{
   (void)t;
   const double plant_m1 = p->plant.m[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_I1 = p->plant.I[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_l2 = p->plant.l[1];
   const double plant_d2 = p->plant.d[1];
   const double plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double kp1 = p->kp[0];
   const double kd1 = p->kd[0];
   const double alpha1 = p->alpha[0];
   const double ref_amp1 = p->ref_amp[0];
   const double ref_freq1 = p->ref_freq[0];
   const double ref_offset1 = p->ref_offset[0];
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0];
   const double r11 = p->r[0][0];
   const double k12 = p->k[0][1];
   const double r12 = p->r[0][1];
   const double kp2 = p->kp[1];
   const double kd2 = p->kd[1];
   const double alpha2 = p->alpha[1];
   const double ref_amp2 = p->ref_amp[1];
   const double ref_freq2 = p->ref_freq[1];
   const double ref_offset2 = p->ref_offset[1];
   const double tau_load2 = p->tau_load[1];
   const double k21 = p->k[1][0];
   const double r21 = p->r[1][0];
   const double k22 = p->k[1][1];
   const double r22 = p->r[1][1];
   const double q1 = state[0];
   const double q1dot = state[1];
   const double q2 = state[2];
   const double q2dot = state[3];
   const double z1 = state[4];
   const double z2 = state[5];
   const double trig0 = trig[0];
   const double trig1 = trig[1];
   const double trig2 = trig[2];
   const double trig3 = trig[3];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = x1 + x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x12 = cos_q1_m_q2*plant_l2;
   const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x14 = plant_l2*sin_q1_m_q2;
   const double x15 = dist_on*(tau_load2 - x11*x12 - x13*x14);
   const double x16 = plant_g*plant_m2;
   const double x17 = plant_d2*sin_q1_m_q2*x16;
   const double x18 = sin_q2*(q1dot*q1dot);
   const double x19 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x23 = ref_amp2*ref_freq2*trig3;
   const double x24 = ref_amp2*trig2;
   const double x25 = ref_offset2 + x24;
   const double x26 = alpha2*q2dot + z2;
   const double x27 = x24*(ref_freq2*ref_freq2) + x26;
   const double x28 = -kd2*(q2dot - x23) - kp2*(q2 - x25) - x27;
   const double x29 = cos_q2*x21;
   const double x30 = -x22 - x29;
   const double x31 = ref_amp1*ref_freq1*trig1;
   const double x32 = ref_amp1*trig0;
   const double x33 = ref_offset1 + x32;
   const double x34 = alpha1*q1dot + z1;
   const double x35 = x32*(ref_freq1*ref_freq1) + x34;
   const double x36 = -kd1*(q1dot - x31) - kp1*(q1 - x33) - x35;
   const double x37 = x18*x21 - x19 + x22*x28 + x30*x36;
   const double x38 = x10*(-x0*x18 + x15 + x17 + x37);
   const double x39 = plant_l1*sin_q1;
   const double x40 = dist_on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x14 + x39));
   const double x41 = sin_q2*(q2dot*q2dot);
   const double x42 = 2*q1dot*q2dot*sin_q2;
   const double x43 = ctrl_g*sin_q1;
   const double x44 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x22 + 2*x29;
   const double x45 = ctrl_d1*ctrl_m1*x43 + x19 + x20*x43 + x21*x41 - x21*x42 + x28*x30 + x36*x44;
   const double x46 = x10*(-plant_d1*plant_g*plant_m1*sin_q1 - x0*x41 + x0*x42 - x16*x39 - x17 + x40 + x45);
   out[0] = q1dot;
   out[1] = x38*x5 + x4*x46;
   out[2] = q2dot;
   out[3] = x38*(plant_I1 + 2*x1 + x4 + x6 + x8) + x46*x5;
   out[4] = -alpha1*x34 - alpha1*(-kd1*q1dot + kd1*ref_amp1*ref_freq1*trig1 - kp1*q1 + kp1*ref_amp1*trig0 + kp1*ref_offset1 - x35);
   out[5] = -alpha2*x26 - alpha2*(-kd2*q2dot + kd2*ref_amp2*ref_freq2*trig3 - kp2*q2 + kp2*ref_amp2*trig2 + kp2*ref_offset2 - x27);
   out[6] = x45;
   out[7] = x37;
   out[8] = x40;
   out[9] = x15;
   out[10] = x34;
   out[11] = x26;
   out[12] = x26*x30 + x34*x44;
   out[13] = x22*x26 + x30*x34;
   out[14] = x33;
   out[15] = x31;
   out[16] = x25;
   out[17] = x23;
}

/* state derivative, then the recorded outputs, section 6.2: flatness law with DO (12), full state
 *   state[6]: q1, q1dot, q2, q2dot, z1, z2
 *   out[18]: dq1, dq1dot, dq2, dq2dot, dz1, dz2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_record_do_full_state_lagrangian(double t, const double * state, const exo2_params * p, int dist_on, double * out)
{
   double trig[4];
   exo2_reference_trig(t, p, trig);
   exo2_record_do_full_state_lagrangian_ref(t, state, p, dist_on, trig, out);
}

/* closed-loop state derivative, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   out[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 */
void exo2_rhs_hgo_do_lagrangian_ref(double t, const double * state, const exo2_params * p, int dist_on, const double * trig, double * out)
{
   (void)t;
   const double plant_m1 = p->plant.m[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_I1 = p->plant.I[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_l2 = p->plant.l[1];
   const double plant_d2 = p->plant.d[1];
   const double plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   const double kp1 = p->kp[0];
   const double kd1 = p->kd[0];
   const double alpha1 = p->alpha[0];
   const double theta1 = p->theta[0];
   const double ref_amp1 = p->ref_amp[0];
   const double ref_freq1 = p->ref_freq[0];
   const double ref_offset1 = p->ref_offset[0];
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0];
   const double r11 = p->r[0][0];
   const double k12 = p->k[0][1];
   const double r12 = p->r[0][1];
   const double kp2 = p->kp[1];
   const double kd2 = p->kd[1];
   const double alpha2 = p->alpha[1];
   const double theta2 = p->theta[1];
   const double ref_amp2 = p->ref_amp[1];
   const double ref_freq2 = p->ref_freq[1];
   const double ref_offset2 = p->ref_offset[1];
   const double tau_load2 = p->tau_load[1];
   const double k21 = p->k[1][0];
   const double r21 = p->r[1][0];
   const double k22 = p->k[1][1];
   const double r22 = p->r[1][1];
   const double q1 = state[0];
   const double q1dot = state[1];
   const double q2 = state[2];
   const double q2dot = state[3];
   const double qhat1 = state[4];
   const double what1 = state[5];
   const double qhat2 = state[6];
   const double what2 = state[7];
   const double z1 = state[8];
   const double z2 = state[9];
   const double trig0 = trig[0];
   const double trig1 = trig[1];
   const double trig2 = trig[2];
   const double trig3 = trig[3];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_qhat1 = sin(qhat1);
   const double cos_qhat1 = cos(qhat1);
   const double sin_qhat2 = sin(qhat2);
   const double cos_qhat2 = cos(qhat2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = x1 + x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = plant_g*plant_m2;
   const double x12 = plant_d2*sin_q1_m_q2*x11;
   const double x13 = ctrl_d2*ctrl_g*ctrl_m2*sin_qhat1_m_qhat2;
   const double x14 = ctrl_l1*ctrl_m2;
   const double x15 = ctrl_d2*x14;
   const double x16 = sin_qhat2*x15;
   const double x17 = sin_q2*x0;
   const double x18 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x19 = -what2;
   const double x20 = -qhat2;
   const double x21 = ref_amp2*trig2;
   const double x22 = alpha2*what2 + z2;
   const double x23 = x21*(ref_freq2*ref_freq2) + x22;
   const double x24 = -kd2*(-ref_amp2*ref_freq2*trig3 - x19) - kp2*(-ref_offset2 - x20 - x21) - x23;
   const double x25 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x26 = cos_q1_m_q2*plant_l2;
   const double x27 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x28 = plant_l2*sin_q1_m_q2;
   const double x29 = cos_qhat2*x15;
   const double x30 = -x18 - x29;
   const double x31 = -what1;
   const double x32 = -qhat1;
   const double x33 = ref_amp1*trig0;
   const double x34 = alpha1*what1 + z1;
   const double x35 = x33*(ref_freq1*ref_freq1) + x34;
   const double x36 = -kd1*(-ref_amp1*ref_freq1*trig1 - x31) - kp1*(-ref_offset1 - x32 - x33) - x35;
   const double x37 = x10*(dist_on*(tau_load2 - x25*x26 - x27*x28) + x12 - x13 + x16*(what1*what1) - x17*q1dot*q1dot + x18*x24 + x30*x36);
   const double x38 = ctrl_g*sin_qhat1;
   const double x39 = plant_l1*sin_q1;
   const double x40 = x10*(ctrl_d1*ctrl_m1*x38 + dist_on*(tau_load1 + x25*(cos_q1*plant_l1 + x26) + x27*(x28 + x39)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*q1dot*q2dot*x17 - 2*what1*what2*x16 - x11*x39 - x12 + x13 + x14*x38 + x16*(what2*what2) - x17*q2dot*q2dot + x24*x30 + x36*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x18 + 2*x29));
   const double x41 = -q1 - x32;
   const double x42 = -kd1*ref_amp1*ref_freq1*trig1 + kd1*what1 + kp1*qhat1 - kp1*ref_amp1*trig0 - kp1*ref_offset1 + x35;
   const double x43 = -q2 - x20;
   const double x44 = -kd2*ref_amp2*ref_freq2*trig3 + kd2*what2 + kp2*qhat2 - kp2*ref_amp2*trig2 - kp2*ref_offset2 + x23;
   out[0] = q1dot;
   out[1] = x37*x5 + x4*x40;
   out[2] = q2dot;
   out[3] = x37*(plant_I1 + 2*x1 + x4 + x6 + x8) + x40*x5;
   out[4] = -2*theta1*x41 - x31;
   out[5] = hgo_uses_tauhat*x34 - x41*theta1*theta1 - x42;
   out[6] = -2*theta2*x43 - x19;
   out[7] = hgo_uses_tauhat*x22 - x43*theta2*theta2 - x44;
   out[8] = -alpha1*x34 + alpha1*x42;
   out[9] = -alpha2*x22 + alpha2*x44;
}

/* closed-loop state derivative, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   state[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   out[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 */
void exo2_rhs_hgo_do_lagrangian(double t, const double * state, const exo2_params * p, int dist_on, double * out)
{
   double trig[4];
   exo2_reference_trig(t, p, trig);
   exo2_rhs_hgo_do_lagrangian_ref(t, state, p, dist_on, trig, out);
}

/* state derivative, then the recorded outputs, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   out[22]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_record_hgo_do_lagrangian_ref(double t, const double * state, const exo2_params * p, int dist_on, const double * trig, double * out)
{
   (void)t;
   const double plant_m1 = p->plant.m[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_I1 = p->plant.I[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_l2 = p->plant.l[1];
   const double plant_d2 = p->plant.d[1];
   const double plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   const double kp1 = p->kp[0];
   const double kd1 = p->kd[0];
   const double alpha1 = p->alpha[0];
   const double theta1 = p->theta[0];
   const double ref_amp1 = p->ref_amp[0];
   const double ref_freq1 = p->ref_freq[0];
   const double ref_offset1 = p->ref_offset[0];
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0];
   const double r11 = p->r[0][0];
   const double k12 = p->k[0][1];
   const double r12 = p->r[0][1];
   const double kp2 = p->kp[1];
   const double kd2 = p->kd[1];
   const double alpha2 = p->alpha[1];
   const double theta2 = p->theta[1];
   const double ref_amp2 = p->ref_amp[1];
   const double ref_freq2 = p->ref_freq[1];
   const double ref_offset2 = p->ref_offset[1];
   const double tau_load2 = p->tau_load[1];
   const double k21 = p->k[1][0];
   const double r21 = p->r[1][0];
   const double k22 = p->k[1][1];
   const double r22 = p->r[1][1];
   const double q1 = state[0];
   const double q1dot = state[1];
   const double q2 = state[2];
   const double q2dot = state[3];
   const double qhat1 = state[4];
   const double what1 = state[5];
   const double qhat2 = state[6];
   const double what2 = state[7];
   const double z1 = state[8];
   const double z2 = state[9];
   const double trig0 = trig[0];
   const double trig1 = trig[1];
   const double trig2 = trig[2];
   const double trig3 = trig[3];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_qhat1 = sin(qhat1);
   const double cos_qhat1 = cos(qhat1);
   const double sin_qhat2 = sin(qhat2);
   const double cos_qhat2 = cos(qhat2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = x1 + x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x12 = cos_q1_m_q2*plant_l2;
   const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x14 = plant_l2*sin_q1_m_q2;
   const double x15 = dist_on*(tau_load2 - x11*x12 - x13*x14);
   const double x16 = plant_g*plant_m2;
   const double x17 = plant_d2*sin_q1_m_q2*x16;
   const double x18 = sin_q2*x0;
   const double x19 = ctrl_d2*ctrl_g*ctrl_m2*sin_qhat1_m_qhat2;
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = sin_qhat2*x21;
   const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x24 = -what2;
   const double x25 = ref_amp2*ref_freq2*trig3;
   const double x26 = -qhat2;
   const double x27 = ref_amp2*trig2;
   const double x28 = ref_offset2 + x27;
   const double x29 = alpha2*what2 + z2;
   const double x30 = x27*(ref_freq2*ref_freq2) + x29;
   const double x31 = -kd2*(-x24 - x25) - kp2*(-x26 - x28) - x30;
   const double x32 = cos_qhat2*x21;
   const double x33 = -x23 - x32;
   const double x34 = -what1;
   const double x35 = ref_amp1*ref_freq1*trig1;
   const double x36 = -qhat1;
   const double x37 = ref_amp1*trig0;
   const double x38 = ref_offset1 + x37;
   const double x39 = alpha1*what1 + z1;
   const double x40 = x37*(ref_freq1*ref_freq1) + x39;
   const double x41 = -kd1*(-x34 - x35) - kp1*(-x36 - x38) - x40;
   const double x42 = -x19 + x22*(what1*what1) + x23*x31 + x33*x41;
   const double x43 = x10*(x15 + x17 - x18*q1dot*q1dot + x42);
   const double x44 = plant_l1*sin_q1;
   const double x45 = dist_on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x14 + x44));
   const double x46 = ctrl_g*sin_qhat1;
   const double x47 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23 + 2*x32;
   const double x48 = ctrl_d1*ctrl_m1*x46 - 2*what1*what2*x22 + x19 + x20*x46 + x22*(what2*what2) + x31*x33 + x41*x47;
   const double x49 = x10*(-plant_d1*plant_g*plant_m1*sin_q1 + 2*q1dot*q2dot*x18 - x16*x44 - x17 - x18*q2dot*q2dot + x45 + x48);
   const double x50 = -q1 - x36;
   const double x51 = -kd1*ref_amp1*ref_freq1*trig1 + kd1*what1 + kp1*qhat1 - kp1*ref_amp1*trig0 - kp1*ref_offset1 + x40;
   const double x52 = -q2 - x26;
   const double x53 = -kd2*ref_amp2*ref_freq2*trig3 + kd2*what2 + kp2*qhat2 - kp2*ref_amp2*trig2 - kp2*ref_offset2 + x30;
   out[0] = q1dot;
   out[1] = x4*x49 + x43*x5;
   out[2] = q2dot;
   out[3] = x43*(plant_I1 + 2*x1 + x4 + x6 + x8) + x49*x5;
   out[4] = -2*theta1*x50 - x34;
   out[5] = hgo_uses_tauhat*x39 - x50*theta1*theta1 - x51;
   out[6] = -2*theta2*x52 - x24;
   out[7] = hgo_uses_tauhat*x29 - x52*theta2*theta2 - x53;
   out[8] = -alpha1*x39 + alpha1*x51;
   out[9] = -alpha2*x29 + alpha2*x53;
   out[10] = x48;
   out[11] = x42;
   out[12] = x45;
   out[13] = x15;
   out[14] = x39;
   out[15] = x29;
   out[16] = x29*x33 + x39*x47;
   out[17] = x23*x29 + x33*x39;
   out[18] = x38;
   out[19] = x35;
   out[20] = x28;
   out[21] = x25;
}

/* state derivative, then the recorded outputs, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   state[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   out[22]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_record_hgo_do_lagrangian(double t, const double * state, const exo2_params * p, int dist_on, double * out)
{
   double trig[4];
   exo2_reference_trig(t, p, trig);
   exo2_record_hgo_do_lagrangian_ref(t, state, p, dist_on, trig, out);
}
