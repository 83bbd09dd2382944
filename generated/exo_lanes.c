/* Closed loops, structure of arrays: EXO_LANES runs side by side (batches).
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of ../shared/DESIGN.md. Do not edit by hand:
 * change derive/ and run `make derive`.
 */
#include <math.h>

#include "exo_lanes.h"

/* Built with -DEXO_OMP_SIMD -fopenmp-simd the lane loops are vectorised; with
 * -DEXO_LIBMVEC (GCC on x86-64 glibc >= 2.35, with -fno-builtin-sin, -cos, -tanh and
 * -lmvec) sin, cos and tanh are glibc's vector variants. errno is not read. */
#if defined(EXO_LIBMVEC) && defined(__GNUC__)
__attribute__((simd("notinbranch"), const)) double sin(double);
__attribute__((simd("notinbranch"), const)) double cos(double);
__attribute__((simd("notinbranch"), const)) double tanh(double);
#endif
#ifdef EXO_OMP_SIMD
#define EXO_SIMD _Pragma("omp simd")
#else
#define EXO_SIMD
#endif

/* sin, cos of ref_freq_i t per joint: the trig input of the _ref and lane kernels
 *   state[0]: 
 *   out[4]: sin(ref_freq1*t), cos(ref_freq1*t), sin(ref_freq2*t), cos(ref_freq2*t)
 */
void exo_lanes_reference_trig(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)state;
   (void)dist_on;
   (void)trig;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double sin_ref_freq1t = sin(ref_freq1*t);
   const double cos_ref_freq1t = cos(ref_freq1*t);
   const double sin_ref_freq2t = sin(ref_freq2*t);
   const double cos_ref_freq2t = cos(ref_freq2*t);
   out[l] = sin_ref_freq1t;
   out[EXO_LANES + l] = cos_ref_freq1t;
   out[2*EXO_LANES + l] = sin_ref_freq2t;
   out[3*EXO_LANES + l] = cos_ref_freq2t;
   }
}

/* closed-loop state derivative, the plant alone, tau = 0 (eq. 1)
 *   state[4]: q1, q1dot, q2, q2dot
 *   out[4]: dq1, dq1dot, dq2, dq2dot
 */
void exo_lanes_rhs_passive_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double on = dist_on[l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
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
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x16 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x17 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x18 = plant_l2*x12;
   const double x19 = x10*(on*(tau_load2 - x15*x16 - x17*x18) - x11*q1dot*q1dot + x14);
   const double x20 = plant_l1*sin_q1;
   const double x21 = x10*(on*(tau_load1 + x15*(cos_q1*plant_l1 + x16) + x17*(x18 + x20)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x20 - x14);
   out[l] = q1dot;
   out[EXO_LANES + l] = x19*x5 + x21*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x19*(plant_I1 + 2*x1 + x4 + x6 + x8) + x21*x5;
   }
}

/* state derivative, then the recorded outputs, the plant alone, tau = 0 (eq. 1)
 *   state[4]: q1, q1dot, q2, q2dot
 *   out[16]: dq1, dq1dot, dq2, dq2dot, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_record_passive_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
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
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x16 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x17 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x18 = plant_l2*x12;
   const double x19 = on*(tau_load2 - x15*x16 - x17*x18);
   const double x20 = x10*(-x11*q1dot*q1dot + x14 + x19);
   const double x21 = plant_l1*sin_q1;
   const double x22 = tau_load1 + x15*(cos_q1*plant_l1 + x16) + x17*(x18 + x21);
   const double x23 = x10*(on*x22 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x21 - x14);
   out[l] = q1dot;
   out[EXO_LANES + l] = x20*x5 + x23*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x20*(plant_I1 + 2*x1 + x4 + x6 + x8) + x23*x5;
   out[4*EXO_LANES + l] = 0;
   out[5*EXO_LANES + l] = 0;
   out[6*EXO_LANES + l] = on*x22;
   out[7*EXO_LANES + l] = x19;
   out[8*EXO_LANES + l] = 0;
   out[9*EXO_LANES + l] = 0;
   out[10*EXO_LANES + l] = 0;
   out[11*EXO_LANES + l] = 0;
   out[12*EXO_LANES + l] = ref_amp1*trig0 + ref_offset1;
   out[13*EXO_LANES + l] = ref_amp1*ref_freq1*trig1;
   out[14*EXO_LANES + l] = ref_amp2*trig2 + ref_offset2;
   out[15*EXO_LANES + l] = ref_amp2*ref_freq2*trig3;
   }
}

/* closed-loop state derivative, the plant alone, tau = 0 (eq. 1)
 *   state[4]: q1, q1dot, q2, q2dot
 *   out[4]: dq1, dq1dot, dq2, dq2dot
 */
void exo_lanes_rhs_passive_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double on = dist_on[l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x16 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x17 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x18 = plant_l2*x12;
   const double x19 = x10*(on*(tau_load2 - x15*x16 - x17*x18) - x11*q1dot*q1dot - x14);
   const double x20 = plant_l1*sin_q1;
   const double x21 = x10*(on*(tau_load1 + x15*(cos_q1*plant_l1 + x16) + x17*(x18 + x20)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x20 - x14);
   out[l] = q1dot;
   out[EXO_LANES + l] = x19*x5 + x21*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x19*(plant_I1 + 2*x1 + x4 + x6 + x8) + x21*x5;
   }
}

/* state derivative, then the recorded outputs, the plant alone, tau = 0 (eq. 1)
 *   state[4]: q1, q1dot, q2, q2dot
 *   out[16]: dq1, dq1dot, dq2, dq2dot, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_record_passive_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x16 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x17 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x18 = plant_l2*x12;
   const double x19 = tau_load2 - x15*x16 - x17*x18;
   const double x20 = x10*(on*x19 - x11*q1dot*q1dot - x14);
   const double x21 = plant_l1*sin_q1;
   const double x22 = tau_load1 + x15*(cos_q1*plant_l1 + x16) + x17*(x18 + x21);
   const double x23 = x10*(on*x22 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x21 - x14);
   out[l] = q1dot;
   out[EXO_LANES + l] = x20*x5 + x23*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x20*(plant_I1 + 2*x1 + x4 + x6 + x8) + x23*x5;
   out[4*EXO_LANES + l] = 0;
   out[5*EXO_LANES + l] = 0;
   out[6*EXO_LANES + l] = on*x22;
   out[7*EXO_LANES + l] = on*x19;
   out[8*EXO_LANES + l] = 0;
   out[9*EXO_LANES + l] = 0;
   out[10*EXO_LANES + l] = 0;
   out[11*EXO_LANES + l] = 0;
   out[12*EXO_LANES + l] = ref_amp1*trig0 + ref_offset1;
   out[13*EXO_LANES + l] = ref_amp1*ref_freq1*trig1;
   out[14*EXO_LANES + l] = ref_amp2*trig2 + ref_offset2;
   out[15*EXO_LANES + l] = ref_amp2*ref_freq2*trig3;
   }
}

/* closed-loop state derivative, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   state[6]: q1, q1dot, q2, q2dot, u1, u2
 *   out[6]: dq1, dq1dot, dq2, dq2dot, du1, du2
 */
void exo_lanes_rhs_driven_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double u1 = state[4*EXO_LANES + l];
   const double u2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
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
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x16 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x17 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x18 = plant_l2*x12;
   const double x19 = x10*(on*(tau_load2 - x15*x16 - x17*x18) + u2 - x11*q1dot*q1dot + x14);
   const double x20 = plant_l1*sin_q1;
   const double x21 = x10*(on*(tau_load1 + x15*(cos_q1*plant_l1 + x16) + x17*(x18 + x20)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + u1 - x11*q2dot*q2dot - x13*x20 - x14);
   out[l] = q1dot;
   out[EXO_LANES + l] = x19*x5 + x21*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x19*(plant_I1 + 2*x1 + x4 + x6 + x8) + x21*x5;
   out[4*EXO_LANES + l] = 0;
   out[5*EXO_LANES + l] = 0;
   }
}

/* state derivative, then the recorded outputs, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   state[6]: q1, q1dot, q2, q2dot, u1, u2
 *   out[18]: dq1, dq1dot, dq2, dq2dot, du1, du2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_record_driven_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double u1 = state[4*EXO_LANES + l];
   const double u2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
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
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x16 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x17 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x18 = plant_l2*x12;
   const double x19 = on*(tau_load2 - x15*x16 - x17*x18);
   const double x20 = x10*(u2 - x11*q1dot*q1dot + x14 + x19);
   const double x21 = plant_l1*sin_q1;
   const double x22 = tau_load1 + x15*(cos_q1*plant_l1 + x16) + x17*(x18 + x21);
   const double x23 = x10*(on*x22 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + u1 - x11*q2dot*q2dot - x13*x21 - x14);
   out[l] = q1dot;
   out[EXO_LANES + l] = x20*x5 + x23*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x20*(plant_I1 + 2*x1 + x4 + x6 + x8) + x23*x5;
   out[4*EXO_LANES + l] = 0;
   out[5*EXO_LANES + l] = 0;
   out[6*EXO_LANES + l] = u1;
   out[7*EXO_LANES + l] = u2;
   out[8*EXO_LANES + l] = on*x22;
   out[9*EXO_LANES + l] = x19;
   out[10*EXO_LANES + l] = 0;
   out[11*EXO_LANES + l] = 0;
   out[12*EXO_LANES + l] = 0;
   out[13*EXO_LANES + l] = 0;
   out[14*EXO_LANES + l] = ref_amp1*trig0 + ref_offset1;
   out[15*EXO_LANES + l] = ref_amp1*ref_freq1*trig1;
   out[16*EXO_LANES + l] = ref_amp2*trig2 + ref_offset2;
   out[17*EXO_LANES + l] = ref_amp2*ref_freq2*trig3;
   }
}

/* closed-loop state derivative, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   state[6]: q1, q1dot, q2, q2dot, u1, u2
 *   out[6]: dq1, dq1dot, dq2, dq2dot, du1, du2
 */
void exo_lanes_rhs_driven_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double u1 = state[4*EXO_LANES + l];
   const double u2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x16 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x17 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x18 = plant_l2*x12;
   const double x19 = x10*(on*(tau_load2 - x15*x16 - x17*x18) + u2 - x11*q1dot*q1dot - x14);
   const double x20 = plant_l1*sin_q1;
   const double x21 = x10*(on*(tau_load1 + x15*(cos_q1*plant_l1 + x16) + x17*(x18 + x20)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + u1 - x11*q2dot*q2dot - x13*x20 - x14);
   out[l] = q1dot;
   out[EXO_LANES + l] = x19*x5 + x21*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x19*(plant_I1 + 2*x1 + x4 + x6 + x8) + x21*x5;
   out[4*EXO_LANES + l] = 0;
   out[5*EXO_LANES + l] = 0;
   }
}

/* state derivative, then the recorded outputs, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   state[6]: q1, q1dot, q2, q2dot, u1, u2
 *   out[18]: dq1, dq1dot, dq2, dq2dot, du1, du2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_record_driven_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double u1 = state[4*EXO_LANES + l];
   const double u2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x16 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x17 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x18 = plant_l2*x12;
   const double x19 = on*(tau_load2 - x15*x16 - x17*x18);
   const double x20 = x10*(u2 - x11*q1dot*q1dot - x14 + x19);
   const double x21 = plant_l1*sin_q1;
   const double x22 = tau_load1 + x15*(cos_q1*plant_l1 + x16) + x17*(x18 + x21);
   const double x23 = x10*(on*x22 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + u1 - x11*q2dot*q2dot - x13*x21 - x14);
   out[l] = q1dot;
   out[EXO_LANES + l] = x20*x5 + x23*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x20*(plant_I1 + 2*x1 + x4 + x6 + x8) + x23*x5;
   out[4*EXO_LANES + l] = 0;
   out[5*EXO_LANES + l] = 0;
   out[6*EXO_LANES + l] = u1;
   out[7*EXO_LANES + l] = u2;
   out[8*EXO_LANES + l] = on*x22;
   out[9*EXO_LANES + l] = x19;
   out[10*EXO_LANES + l] = 0;
   out[11*EXO_LANES + l] = 0;
   out[12*EXO_LANES + l] = 0;
   out[13*EXO_LANES + l] = 0;
   out[14*EXO_LANES + l] = ref_amp1*trig0 + ref_offset1;
   out[15*EXO_LANES + l] = ref_amp1*ref_freq1*trig1;
   out[16*EXO_LANES + l] = ref_amp2*trig2 + ref_offset2;
   out[17*EXO_LANES + l] = ref_amp2*ref_freq2*trig3;
   }
}

/* closed-loop state derivative, section 6.1: flatness law (18-19) without DO
 *   state[4]: q1, q1dot, q2, q2dot
 *   out[4]: dq1, dq1dot, dq2, dq2dot
 */
void exo_lanes_rhs_nominal_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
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
   const double x11 = ctrl_l1*ctrl_m2;
   const double x12 = ctrl_d2*x11;
   const double x13 = sin_q2*(q1dot*q1dot);
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_g*plant_m2;
   const double x16 = plant_d2*x14*x15;
   const double x17 = ctrl_d2*ctrl_g*ctrl_m2*x14;
   const double x18 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x19 = ref_amp2*trig2;
   const double x20 = -kd2*(q2dot - ref_amp2*ref_freq2*trig3) - kp2*(q2 - ref_offset2 - x19) - x19*ref_freq2*ref_freq2;
   const double x21 = cos_q2*x12;
   const double x22 = -x18 - x21;
   const double x23 = ref_amp1*trig0;
   const double x24 = -kd1*(q1dot - ref_amp1*ref_freq1*trig1) - kp1*(q1 - ref_offset1 - x23) - x23*ref_freq1*ref_freq1;
   const double x25 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x26 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x27 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x28 = plant_l2*x14;
   const double x29 = x10*(on*(tau_load2 - x25*x26 - x27*x28) - x0*x13 + x12*x13 + x16 - x17 + x18*x20 + x22*x24);
   const double x30 = ctrl_g*sin_q1;
   const double x31 = plant_l1*sin_q1;
   const double x32 = sin_q2*(q2dot*q2dot);
   const double x33 = 2*q1dot*q2dot*sin_q2;
   const double x34 = x10*(ctrl_d1*ctrl_m1*x30 + on*(tau_load1 + x25*(cos_q1*plant_l1 + x26) + x27*(x28 + x31)) - plant_d1*plant_g*plant_m1*sin_q1 - x0*x32 + x0*x33 + x11*x30 + x12*x32 - x12*x33 - x15*x31 - x16 + x17 + x20*x22 + x24*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x18 + 2*x21));
   out[l] = q1dot;
   out[EXO_LANES + l] = x29*x5 + x34*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x29*(plant_I1 + 2*x1 + x4 + x6 + x8) + x34*x5;
   }
}

/* state derivative, then the recorded outputs, section 6.1: flatness law (18-19) without DO
 *   state[4]: q1, q1dot, q2, q2dot
 *   out[16]: dq1, dq1dot, dq2, dq2dot, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_record_nominal_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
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
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = on*(tau_load2 - x11*x12 - x13*x15);
   const double x17 = plant_g*plant_m2;
   const double x18 = plant_d2*x14*x17;
   const double x19 = sin_q2*(q1dot*q1dot);
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = ctrl_d2*ctrl_g*ctrl_m2*x14;
   const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x24 = ref_amp2*trig2;
   const double x25 = ref_amp2*ref_freq2*trig3;
   const double x26 = ref_offset2 + x24;
   const double x27 = -kd2*(q2dot - x25) - kp2*(q2 - x26) - x24*ref_freq2*ref_freq2;
   const double x28 = cos_q2*x21;
   const double x29 = -x23 - x28;
   const double x30 = ref_amp1*trig0;
   const double x31 = ref_amp1*ref_freq1*trig1;
   const double x32 = ref_offset1 + x30;
   const double x33 = -kd1*(q1dot - x31) - kp1*(q1 - x32) - x30*ref_freq1*ref_freq1;
   const double x34 = x19*x21 - x22 + x23*x27 + x29*x33;
   const double x35 = x10*(-x0*x19 + x16 + x18 + x34);
   const double x36 = plant_l1*sin_q1;
   const double x37 = on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x36));
   const double x38 = sin_q2*(q2dot*q2dot);
   const double x39 = 2*q1dot*q2dot*sin_q2;
   const double x40 = ctrl_g*sin_q1;
   const double x41 = ctrl_d1*ctrl_m1*x40 + x20*x40 + x21*x38 - x21*x39 + x22 + x27*x29 + x33*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23 + 2*x28);
   const double x42 = x10*(-plant_d1*plant_g*plant_m1*sin_q1 - x0*x38 + x0*x39 - x17*x36 - x18 + x37 + x41);
   out[l] = q1dot;
   out[EXO_LANES + l] = x35*x5 + x4*x42;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x35*(plant_I1 + 2*x1 + x4 + x6 + x8) + x42*x5;
   out[4*EXO_LANES + l] = x41;
   out[5*EXO_LANES + l] = x34;
   out[6*EXO_LANES + l] = x37;
   out[7*EXO_LANES + l] = x16;
   out[8*EXO_LANES + l] = 0;
   out[9*EXO_LANES + l] = 0;
   out[10*EXO_LANES + l] = 0;
   out[11*EXO_LANES + l] = 0;
   out[12*EXO_LANES + l] = x32;
   out[13*EXO_LANES + l] = x31;
   out[14*EXO_LANES + l] = x26;
   out[15*EXO_LANES + l] = x25;
   }
}

/* closed-loop state derivative, section 6.1: flatness law (18-19) without DO
 *   state[4]: q1, q1dot, q2, q2dot
 *   out[4]: dq1, dq1dot, dq2, dq2dot
 */
void exo_lanes_rhs_nominal_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x17 = ref_amp2*trig2;
   const double x18 = -kd2*(q2dot - ref_amp2*ref_freq2*trig3) - kp2*(q2 - ref_offset2 - x17) - x17*ref_freq2*ref_freq2;
   const double x19 = ctrl_l1*ctrl_m2;
   const double x20 = ctrl_d2*x19;
   const double x21 = cos_q2*x20;
   const double x22 = x16 + x21;
   const double x23 = ref_amp1*trig0;
   const double x24 = -kd1*(q1dot - ref_amp1*ref_freq1*trig1) - kp1*(q1 - ref_offset1 - x23) - x23*ref_freq1*ref_freq1;
   const double x25 = sin_q2*(q1dot*q1dot);
   const double x26 = plant_g*plant_m2;
   const double x27 = ctrl_d2*ctrl_g*ctrl_m2*x14 - plant_d2*x14*x26;
   const double x28 = x10*(on*(tau_load2 - x11*x12 - x13*x15) - x0*x25 + x16*x18 + x20*x25 + x22*x24 + x27);
   const double x29 = plant_l1*sin_q1;
   const double x30 = ctrl_g*sin_q1;
   const double x31 = sin_q2*(q2dot*q2dot);
   const double x32 = 2*q1dot*q2dot*sin_q2;
   const double x33 = x10*(ctrl_d1*ctrl_m1*x30 + on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x29)) - plant_d1*plant_g*plant_m1*sin_q1 - x0*x31 + x0*x32 + x18*x22 + x19*x30 + x20*x31 - x20*x32 + x24*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x16 + 2*x21) - x26*x29 + x27);
   out[l] = q1dot;
   out[EXO_LANES + l] = x28*x5 + x33*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x28*(plant_I1 + 2*x1 + x4 + x6 + x8) + x33*x5;
   }
}

/* state derivative, then the recorded outputs, section 6.1: flatness law (18-19) without DO
 *   state[4]: q1, q1dot, q2, q2dot
 *   out[16]: dq1, dq1dot, dq2, dq2dot, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_record_nominal_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = on*(tau_load2 - x11*x12 - x13*x15);
   const double x17 = plant_g*plant_m2;
   const double x18 = -plant_d2*x14*x17;
   const double x19 = sin_q2*(q1dot*q1dot);
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = ctrl_d2*ctrl_g*ctrl_m2*x14;
   const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x24 = ref_amp2*trig2;
   const double x25 = ref_amp2*ref_freq2*trig3;
   const double x26 = ref_offset2 + x24;
   const double x27 = -kd2*(q2dot - x25) - kp2*(q2 - x26) - x24*ref_freq2*ref_freq2;
   const double x28 = cos_q2*x21;
   const double x29 = x23 + x28;
   const double x30 = ref_amp1*trig0;
   const double x31 = ref_amp1*ref_freq1*trig1;
   const double x32 = ref_offset1 + x30;
   const double x33 = -kd1*(q1dot - x31) - kp1*(q1 - x32) - x30*ref_freq1*ref_freq1;
   const double x34 = x19*x21 + x22 + x23*x27 + x29*x33;
   const double x35 = x10*(-x0*x19 + x16 + x18 + x34);
   const double x36 = plant_l1*sin_q1;
   const double x37 = on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x36));
   const double x38 = sin_q2*(q2dot*q2dot);
   const double x39 = 2*q1dot*q2dot*sin_q2;
   const double x40 = ctrl_g*sin_q1;
   const double x41 = ctrl_d1*ctrl_m1*x40 + x20*x40 + x21*x38 - x21*x39 + x22 + x27*x29 + x33*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23 + 2*x28);
   const double x42 = x10*(-plant_d1*plant_g*plant_m1*sin_q1 - x0*x38 + x0*x39 - x17*x36 + x18 + x37 + x41);
   out[l] = q1dot;
   out[EXO_LANES + l] = x35*x5 + x4*x42;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x35*(plant_I1 + 2*x1 + x4 + x6 + x8) + x42*x5;
   out[4*EXO_LANES + l] = x41;
   out[5*EXO_LANES + l] = x34;
   out[6*EXO_LANES + l] = x37;
   out[7*EXO_LANES + l] = x16;
   out[8*EXO_LANES + l] = 0;
   out[9*EXO_LANES + l] = 0;
   out[10*EXO_LANES + l] = 0;
   out[11*EXO_LANES + l] = 0;
   out[12*EXO_LANES + l] = x32;
   out[13*EXO_LANES + l] = x31;
   out[14*EXO_LANES + l] = x26;
   out[15*EXO_LANES + l] = x25;
   }
}

/* closed-loop state derivative, section 6.2: flatness law with DO (12), full state
 *   state[6]: q1, q1dot, q2, q2dot, z1, z2
 *   out[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 */
void exo_lanes_rhs_do_full_state_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double z1 = state[4*EXO_LANES + l];
   const double z2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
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
   const double x11 = ctrl_l1*ctrl_m2;
   const double x12 = ctrl_d2*x11;
   const double x13 = sin_q2*(q1dot*q1dot);
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_g*plant_m2;
   const double x16 = plant_d2*x14*x15;
   const double x17 = ctrl_d2*ctrl_g*ctrl_m2*x14;
   const double x18 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x19 = ref_amp2*trig2;
   const double x20 = alpha2*q2dot + z2;
   const double x21 = x19*(ref_freq2*ref_freq2) + x20;
   const double x22 = -kd2*(q2dot - ref_amp2*ref_freq2*trig3) - kp2*(q2 - ref_offset2 - x19) - x21;
   const double x23 = cos_q2*x12;
   const double x24 = -x18 - x23;
   const double x25 = ref_amp1*trig0;
   const double x26 = alpha1*q1dot + z1;
   const double x27 = x25*(ref_freq1*ref_freq1) + x26;
   const double x28 = -kd1*(q1dot - ref_amp1*ref_freq1*trig1) - kp1*(q1 - ref_offset1 - x25) - x27;
   const double x29 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x30 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x31 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x32 = plant_l2*x14;
   const double x33 = x10*(on*(tau_load2 - x29*x30 - x31*x32) - x0*x13 + x12*x13 + x16 - x17 + x18*x22 + x24*x28);
   const double x34 = ctrl_g*sin_q1;
   const double x35 = plant_l1*sin_q1;
   const double x36 = sin_q2*(q2dot*q2dot);
   const double x37 = 2*q1dot*q2dot*sin_q2;
   const double x38 = x10*(ctrl_d1*ctrl_m1*x34 + on*(tau_load1 + x29*(cos_q1*plant_l1 + x30) + x31*(x32 + x35)) - plant_d1*plant_g*plant_m1*sin_q1 - x0*x36 + x0*x37 + x11*x34 + x12*x36 - x12*x37 - x15*x35 - x16 + x17 + x22*x24 + x28*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x18 + 2*x23));
   out[l] = q1dot;
   out[EXO_LANES + l] = x33*x5 + x38*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x33*(plant_I1 + 2*x1 + x4 + x6 + x8) + x38*x5;
   out[4*EXO_LANES + l] = -alpha1*x26 - alpha1*(-kd1*q1dot + kd1*ref_amp1*ref_freq1*trig1 - kp1*q1 + kp1*ref_amp1*trig0 + kp1*ref_offset1 - x27);
   out[5*EXO_LANES + l] = -alpha2*x20 - alpha2*(-kd2*q2dot + kd2*ref_amp2*ref_freq2*trig3 - kp2*q2 + kp2*ref_amp2*trig2 + kp2*ref_offset2 - x21);
   }
}

/* state derivative, then the recorded outputs, section 6.2: flatness law with DO (12), full state
 *   state[6]: q1, q1dot, q2, q2dot, z1, z2
 *   out[18]: dq1, dq1dot, dq2, dq2dot, dz1, dz2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_record_do_full_state_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double z1 = state[4*EXO_LANES + l];
   const double z2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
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
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = on*(tau_load2 - x11*x12 - x13*x15);
   const double x17 = plant_g*plant_m2;
   const double x18 = plant_d2*x14*x17;
   const double x19 = sin_q2*(q1dot*q1dot);
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = ctrl_d2*ctrl_g*ctrl_m2*x14;
   const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x24 = ref_amp2*ref_freq2*trig3;
   const double x25 = ref_amp2*trig2;
   const double x26 = ref_offset2 + x25;
   const double x27 = alpha2*q2dot + z2;
   const double x28 = x25*(ref_freq2*ref_freq2) + x27;
   const double x29 = -kd2*(q2dot - x24) - kp2*(q2 - x26) - x28;
   const double x30 = cos_q2*x21;
   const double x31 = -x23 - x30;
   const double x32 = ref_amp1*ref_freq1*trig1;
   const double x33 = ref_amp1*trig0;
   const double x34 = ref_offset1 + x33;
   const double x35 = alpha1*q1dot + z1;
   const double x36 = x33*(ref_freq1*ref_freq1) + x35;
   const double x37 = -kd1*(q1dot - x32) - kp1*(q1 - x34) - x36;
   const double x38 = x19*x21 - x22 + x23*x29 + x31*x37;
   const double x39 = x10*(-x0*x19 + x16 + x18 + x38);
   const double x40 = plant_l1*sin_q1;
   const double x41 = on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x40));
   const double x42 = sin_q2*(q2dot*q2dot);
   const double x43 = 2*q1dot*q2dot*sin_q2;
   const double x44 = ctrl_g*sin_q1;
   const double x45 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23 + 2*x30;
   const double x46 = ctrl_d1*ctrl_m1*x44 + x20*x44 + x21*x42 - x21*x43 + x22 + x29*x31 + x37*x45;
   const double x47 = x10*(-plant_d1*plant_g*plant_m1*sin_q1 - x0*x42 + x0*x43 - x17*x40 - x18 + x41 + x46);
   out[l] = q1dot;
   out[EXO_LANES + l] = x39*x5 + x4*x47;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x39*(plant_I1 + 2*x1 + x4 + x6 + x8) + x47*x5;
   out[4*EXO_LANES + l] = -alpha1*x35 - alpha1*(-kd1*q1dot + kd1*ref_amp1*ref_freq1*trig1 - kp1*q1 + kp1*ref_amp1*trig0 + kp1*ref_offset1 - x36);
   out[5*EXO_LANES + l] = -alpha2*x27 - alpha2*(-kd2*q2dot + kd2*ref_amp2*ref_freq2*trig3 - kp2*q2 + kp2*ref_amp2*trig2 + kp2*ref_offset2 - x28);
   out[6*EXO_LANES + l] = x46;
   out[7*EXO_LANES + l] = x38;
   out[8*EXO_LANES + l] = x41;
   out[9*EXO_LANES + l] = x16;
   out[10*EXO_LANES + l] = x35;
   out[11*EXO_LANES + l] = x27;
   out[12*EXO_LANES + l] = x27*x31 + x35*x45;
   out[13*EXO_LANES + l] = x23*x27 + x31*x35;
   out[14*EXO_LANES + l] = x34;
   out[15*EXO_LANES + l] = x32;
   out[16*EXO_LANES + l] = x26;
   out[17*EXO_LANES + l] = x24;
   }
}

/* closed-loop state derivative, section 6.2: flatness law with DO (12), full state
 *   state[6]: q1, q1dot, q2, q2dot, z1, z2
 *   out[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 */
void exo_lanes_rhs_do_full_state_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double z1 = state[4*EXO_LANES + l];
   const double z2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x17 = ref_amp2*trig2;
   const double x18 = alpha2*q2dot + z2;
   const double x19 = x17*(ref_freq2*ref_freq2) + x18;
   const double x20 = -kd2*(q2dot - ref_amp2*ref_freq2*trig3) - kp2*(q2 - ref_offset2 - x17) - x19;
   const double x21 = ctrl_l1*ctrl_m2;
   const double x22 = ctrl_d2*x21;
   const double x23 = cos_q2*x22;
   const double x24 = x16 + x23;
   const double x25 = ref_amp1*trig0;
   const double x26 = alpha1*q1dot + z1;
   const double x27 = x25*(ref_freq1*ref_freq1) + x26;
   const double x28 = -kd1*(q1dot - ref_amp1*ref_freq1*trig1) - kp1*(q1 - ref_offset1 - x25) - x27;
   const double x29 = sin_q2*(q1dot*q1dot);
   const double x30 = plant_g*plant_m2;
   const double x31 = ctrl_d2*ctrl_g*ctrl_m2*x14 - plant_d2*x14*x30;
   const double x32 = x10*(on*(tau_load2 - x11*x12 - x13*x15) - x0*x29 + x16*x20 + x22*x29 + x24*x28 + x31);
   const double x33 = plant_l1*sin_q1;
   const double x34 = ctrl_g*sin_q1;
   const double x35 = sin_q2*(q2dot*q2dot);
   const double x36 = 2*q1dot*q2dot*sin_q2;
   const double x37 = x10*(ctrl_d1*ctrl_m1*x34 + on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x33)) - plant_d1*plant_g*plant_m1*sin_q1 - x0*x35 + x0*x36 + x20*x24 + x21*x34 + x22*x35 - x22*x36 + x28*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x16 + 2*x23) - x30*x33 + x31);
   out[l] = q1dot;
   out[EXO_LANES + l] = x32*x5 + x37*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x32*(plant_I1 + 2*x1 + x4 + x6 + x8) + x37*x5;
   out[4*EXO_LANES + l] = -alpha1*x26 - alpha1*(-kd1*q1dot + kd1*ref_amp1*ref_freq1*trig1 - kp1*q1 + kp1*ref_amp1*trig0 + kp1*ref_offset1 - x27);
   out[5*EXO_LANES + l] = -alpha2*x18 - alpha2*(-kd2*q2dot + kd2*ref_amp2*ref_freq2*trig3 - kp2*q2 + kp2*ref_amp2*trig2 + kp2*ref_offset2 - x19);
   }
}

/* state derivative, then the recorded outputs, section 6.2: flatness law with DO (12), full state
 *   state[6]: q1, q1dot, q2, q2dot, z1, z2
 *   out[18]: dq1, dq1dot, dq2, dq2dot, dz1, dz2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_record_do_full_state_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double z1 = state[4*EXO_LANES + l];
   const double z2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = on*(tau_load2 - x11*x12 - x13*x15);
   const double x17 = plant_g*plant_m2;
   const double x18 = -plant_d2*x14*x17;
   const double x19 = sin_q2*(q1dot*q1dot);
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = ctrl_d2*ctrl_g*ctrl_m2*x14;
   const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x24 = ref_amp2*ref_freq2*trig3;
   const double x25 = ref_amp2*trig2;
   const double x26 = ref_offset2 + x25;
   const double x27 = alpha2*q2dot + z2;
   const double x28 = x25*(ref_freq2*ref_freq2) + x27;
   const double x29 = -kd2*(q2dot - x24) - kp2*(q2 - x26) - x28;
   const double x30 = cos_q2*x21;
   const double x31 = x23 + x30;
   const double x32 = ref_amp1*ref_freq1*trig1;
   const double x33 = ref_amp1*trig0;
   const double x34 = ref_offset1 + x33;
   const double x35 = alpha1*q1dot + z1;
   const double x36 = x33*(ref_freq1*ref_freq1) + x35;
   const double x37 = -kd1*(q1dot - x32) - kp1*(q1 - x34) - x36;
   const double x38 = x19*x21 + x22 + x23*x29 + x31*x37;
   const double x39 = x10*(-x0*x19 + x16 + x18 + x38);
   const double x40 = plant_l1*sin_q1;
   const double x41 = on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x40));
   const double x42 = sin_q2*(q2dot*q2dot);
   const double x43 = 2*q1dot*q2dot*sin_q2;
   const double x44 = ctrl_g*sin_q1;
   const double x45 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23 + 2*x30;
   const double x46 = ctrl_d1*ctrl_m1*x44 + x20*x44 + x21*x42 - x21*x43 + x22 + x29*x31 + x37*x45;
   const double x47 = x10*(-plant_d1*plant_g*plant_m1*sin_q1 - x0*x42 + x0*x43 - x17*x40 + x18 + x41 + x46);
   out[l] = q1dot;
   out[EXO_LANES + l] = x39*x5 + x4*x47;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x39*(plant_I1 + 2*x1 + x4 + x6 + x8) + x47*x5;
   out[4*EXO_LANES + l] = -alpha1*x35 - alpha1*(-kd1*q1dot + kd1*ref_amp1*ref_freq1*trig1 - kp1*q1 + kp1*ref_amp1*trig0 + kp1*ref_offset1 - x36);
   out[5*EXO_LANES + l] = -alpha2*x27 - alpha2*(-kd2*q2dot + kd2*ref_amp2*ref_freq2*trig3 - kp2*q2 + kp2*ref_amp2*trig2 + kp2*ref_offset2 - x28);
   out[6*EXO_LANES + l] = x46;
   out[7*EXO_LANES + l] = x38;
   out[8*EXO_LANES + l] = x41;
   out[9*EXO_LANES + l] = x16;
   out[10*EXO_LANES + l] = x35;
   out[11*EXO_LANES + l] = x27;
   out[12*EXO_LANES + l] = x27*x31 + x35*x45;
   out[13*EXO_LANES + l] = x23*x27 + x31*x35;
   out[14*EXO_LANES + l] = x34;
   out[15*EXO_LANES + l] = x32;
   out[16*EXO_LANES + l] = x26;
   out[17*EXO_LANES + l] = x24;
   }
}

/* closed-loop state derivative, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   state[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   out[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 */
void exo_lanes_rhs_hgo_do_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double hgo_uses_tauhat = p[50*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double theta1 = p[24*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double theta2 = p[25*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double qhat1 = state[4*EXO_LANES + l];
   const double what1 = state[5*EXO_LANES + l];
   const double qhat2 = state[6*EXO_LANES + l];
   const double what2 = state[7*EXO_LANES + l];
   const double z1 = state[8*EXO_LANES + l];
   const double z2 = state[9*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double sin_qhat1 = trig[8*EXO_LANES + l];
   const double cos_qhat1 = trig[9*EXO_LANES + l];
   const double sin_qhat2 = trig[10*EXO_LANES + l];
   const double cos_qhat2 = trig[11*EXO_LANES + l];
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
   const double x11 = ctrl_l1*ctrl_m2;
   const double x12 = ctrl_d2*x11;
   const double x13 = sin_qhat2*x12;
   const double x14 = sin_q2*x0;
   const double x15 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x16 = plant_g*plant_m2;
   const double x17 = plant_d2*x15*x16;
   const double x18 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x19 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x20 = -what2;
   const double x21 = -qhat2;
   const double x22 = ref_amp2*trig2;
   const double x23 = alpha2*what2 + z2;
   const double x24 = x22*(ref_freq2*ref_freq2) + x23;
   const double x25 = -kd2*(-ref_amp2*ref_freq2*trig3 - x20) - kp2*(-ref_offset2 - x21 - x22) - x24;
   const double x26 = cos_qhat2*x12;
   const double x27 = -x19 - x26;
   const double x28 = -what1;
   const double x29 = -qhat1;
   const double x30 = ref_amp1*trig0;
   const double x31 = alpha1*what1 + z1;
   const double x32 = x30*(ref_freq1*ref_freq1) + x31;
   const double x33 = -kd1*(-ref_amp1*ref_freq1*trig1 - x28) - kp1*(-ref_offset1 - x29 - x30) - x32;
   const double x34 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x35 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x36 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x37 = plant_l2*x15;
   const double x38 = x10*(on*(tau_load2 - x34*x35 - x36*x37) + x13*(what1*what1) - x14*q1dot*q1dot + x17 - x18 + x19*x25 + x27*x33);
   const double x39 = ctrl_g*sin_qhat1;
   const double x40 = plant_l1*sin_q1;
   const double x41 = x10*(ctrl_d1*ctrl_m1*x39 + on*(tau_load1 + x34*(cos_q1*plant_l1 + x35) + x36*(x37 + x40)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*q1dot*q2dot*x14 - 2*what1*what2*x13 + x11*x39 + x13*(what2*what2) - x14*q2dot*q2dot - x16*x40 - x17 + x18 + x25*x27 + x33*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x19 + 2*x26));
   const double x42 = -q1 - x29;
   const double x43 = -kd1*ref_amp1*ref_freq1*trig1 + kd1*what1 + kp1*qhat1 - kp1*ref_amp1*trig0 - kp1*ref_offset1 + x32;
   const double x44 = -q2 - x21;
   const double x45 = -kd2*ref_amp2*ref_freq2*trig3 + kd2*what2 + kp2*qhat2 - kp2*ref_amp2*trig2 - kp2*ref_offset2 + x24;
   out[l] = q1dot;
   out[EXO_LANES + l] = x38*x5 + x4*x41;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x38*(plant_I1 + 2*x1 + x4 + x6 + x8) + x41*x5;
   out[4*EXO_LANES + l] = -2*theta1*x42 - x28;
   out[5*EXO_LANES + l] = hgo_uses_tauhat*x31 - x42*theta1*theta1 - x43;
   out[6*EXO_LANES + l] = -2*theta2*x44 - x20;
   out[7*EXO_LANES + l] = hgo_uses_tauhat*x23 - x44*theta2*theta2 - x45;
   out[8*EXO_LANES + l] = -alpha1*x31 + alpha1*x43;
   out[9*EXO_LANES + l] = -alpha2*x23 + alpha2*x45;
   }
}

/* state derivative, then the recorded outputs, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   state[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   out[22]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_record_hgo_do_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double hgo_uses_tauhat = p[50*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double theta1 = p[24*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double theta2 = p[25*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double qhat1 = state[4*EXO_LANES + l];
   const double what1 = state[5*EXO_LANES + l];
   const double qhat2 = state[6*EXO_LANES + l];
   const double what2 = state[7*EXO_LANES + l];
   const double z1 = state[8*EXO_LANES + l];
   const double z2 = state[9*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double sin_qhat1 = trig[8*EXO_LANES + l];
   const double cos_qhat1 = trig[9*EXO_LANES + l];
   const double sin_qhat2 = trig[10*EXO_LANES + l];
   const double cos_qhat2 = trig[11*EXO_LANES + l];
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
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = on*(tau_load2 - x11*x12 - x13*x15);
   const double x17 = plant_g*plant_m2;
   const double x18 = plant_d2*x14*x17;
   const double x19 = sin_q2*x0;
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = sin_qhat2*x21;
   const double x23 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x24 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x25 = -what2;
   const double x26 = ref_amp2*ref_freq2*trig3;
   const double x27 = -qhat2;
   const double x28 = ref_amp2*trig2;
   const double x29 = ref_offset2 + x28;
   const double x30 = alpha2*what2 + z2;
   const double x31 = x28*(ref_freq2*ref_freq2) + x30;
   const double x32 = -kd2*(-x25 - x26) - kp2*(-x27 - x29) - x31;
   const double x33 = cos_qhat2*x21;
   const double x34 = -x24 - x33;
   const double x35 = -what1;
   const double x36 = ref_amp1*ref_freq1*trig1;
   const double x37 = -qhat1;
   const double x38 = ref_amp1*trig0;
   const double x39 = ref_offset1 + x38;
   const double x40 = alpha1*what1 + z1;
   const double x41 = x38*(ref_freq1*ref_freq1) + x40;
   const double x42 = -kd1*(-x35 - x36) - kp1*(-x37 - x39) - x41;
   const double x43 = x22*(what1*what1) - x23 + x24*x32 + x34*x42;
   const double x44 = x10*(x16 + x18 - x19*q1dot*q1dot + x43);
   const double x45 = plant_l1*sin_q1;
   const double x46 = on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x45));
   const double x47 = ctrl_g*sin_qhat1;
   const double x48 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x24 + 2*x33;
   const double x49 = ctrl_d1*ctrl_m1*x47 - 2*what1*what2*x22 + x20*x47 + x22*(what2*what2) + x23 + x32*x34 + x42*x48;
   const double x50 = x10*(-plant_d1*plant_g*plant_m1*sin_q1 + 2*q1dot*q2dot*x19 - x17*x45 - x18 - x19*q2dot*q2dot + x46 + x49);
   const double x51 = -q1 - x37;
   const double x52 = -kd1*ref_amp1*ref_freq1*trig1 + kd1*what1 + kp1*qhat1 - kp1*ref_amp1*trig0 - kp1*ref_offset1 + x41;
   const double x53 = -q2 - x27;
   const double x54 = -kd2*ref_amp2*ref_freq2*trig3 + kd2*what2 + kp2*qhat2 - kp2*ref_amp2*trig2 - kp2*ref_offset2 + x31;
   out[l] = q1dot;
   out[EXO_LANES + l] = x4*x50 + x44*x5;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x44*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x50;
   out[4*EXO_LANES + l] = -2*theta1*x51 - x35;
   out[5*EXO_LANES + l] = hgo_uses_tauhat*x40 - x51*theta1*theta1 - x52;
   out[6*EXO_LANES + l] = -2*theta2*x53 - x25;
   out[7*EXO_LANES + l] = hgo_uses_tauhat*x30 - x53*theta2*theta2 - x54;
   out[8*EXO_LANES + l] = -alpha1*x40 + alpha1*x52;
   out[9*EXO_LANES + l] = -alpha2*x30 + alpha2*x54;
   out[10*EXO_LANES + l] = x49;
   out[11*EXO_LANES + l] = x43;
   out[12*EXO_LANES + l] = x46;
   out[13*EXO_LANES + l] = x16;
   out[14*EXO_LANES + l] = x40;
   out[15*EXO_LANES + l] = x30;
   out[16*EXO_LANES + l] = x30*x34 + x40*x48;
   out[17*EXO_LANES + l] = x24*x30 + x34*x40;
   out[18*EXO_LANES + l] = x39;
   out[19*EXO_LANES + l] = x36;
   out[20*EXO_LANES + l] = x29;
   out[21*EXO_LANES + l] = x26;
   }
}

/* closed-loop state derivative, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   state[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   out[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 */
void exo_lanes_rhs_hgo_do_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double hgo_uses_tauhat = p[50*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double theta1 = p[24*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double theta2 = p[25*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double qhat1 = state[4*EXO_LANES + l];
   const double what1 = state[5*EXO_LANES + l];
   const double qhat2 = state[6*EXO_LANES + l];
   const double what2 = state[7*EXO_LANES + l];
   const double z1 = state[8*EXO_LANES + l];
   const double z2 = state[9*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double sin_qhat1 = trig[8*EXO_LANES + l];
   const double cos_qhat1 = trig[9*EXO_LANES + l];
   const double sin_qhat2 = trig[10*EXO_LANES + l];
   const double cos_qhat2 = trig[11*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x17 = -what2;
   const double x18 = -qhat2;
   const double x19 = ref_amp2*trig2;
   const double x20 = alpha2*what2 + z2;
   const double x21 = x19*(ref_freq2*ref_freq2) + x20;
   const double x22 = -kd2*(-ref_amp2*ref_freq2*trig3 - x17) - kp2*(-ref_offset2 - x18 - x19) - x21;
   const double x23 = ctrl_l1*ctrl_m2;
   const double x24 = ctrl_d2*x23;
   const double x25 = cos_qhat2*x24;
   const double x26 = x16 + x25;
   const double x27 = -what1;
   const double x28 = -qhat1;
   const double x29 = ref_amp1*trig0;
   const double x30 = alpha1*what1 + z1;
   const double x31 = x29*(ref_freq1*ref_freq1) + x30;
   const double x32 = -kd1*(-ref_amp1*ref_freq1*trig1 - x27) - kp1*(-ref_offset1 - x28 - x29) - x31;
   const double x33 = sin_qhat2*x24;
   const double x34 = sin_q2*x0;
   const double x35 = plant_g*plant_m2;
   const double x36 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1) - plant_d2*x14*x35;
   const double x37 = x10*(on*(tau_load2 - x11*x12 - x13*x15) + x16*x22 + x26*x32 + x33*(what1*what1) - x34*q1dot*q1dot + x36);
   const double x38 = plant_l1*sin_q1;
   const double x39 = ctrl_g*sin_qhat1;
   const double x40 = x10*(ctrl_d1*ctrl_m1*x39 + on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x38)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*q1dot*q2dot*x34 - 2*what1*what2*x33 + x22*x26 + x23*x39 + x32*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x16 + 2*x25) + x33*(what2*what2) - x34*q2dot*q2dot - x35*x38 + x36);
   const double x41 = -q1 - x28;
   const double x42 = -kd1*ref_amp1*ref_freq1*trig1 + kd1*what1 + kp1*qhat1 - kp1*ref_amp1*trig0 - kp1*ref_offset1 + x31;
   const double x43 = -q2 - x18;
   const double x44 = -kd2*ref_amp2*ref_freq2*trig3 + kd2*what2 + kp2*qhat2 - kp2*ref_amp2*trig2 - kp2*ref_offset2 + x21;
   out[l] = q1dot;
   out[EXO_LANES + l] = x37*x5 + x4*x40;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x37*(plant_I1 + 2*x1 + x4 + x6 + x8) + x40*x5;
   out[4*EXO_LANES + l] = -2*theta1*x41 - x27;
   out[5*EXO_LANES + l] = hgo_uses_tauhat*x30 - x41*theta1*theta1 - x42;
   out[6*EXO_LANES + l] = -2*theta2*x43 - x17;
   out[7*EXO_LANES + l] = hgo_uses_tauhat*x20 - x43*theta2*theta2 - x44;
   out[8*EXO_LANES + l] = -alpha1*x30 + alpha1*x42;
   out[9*EXO_LANES + l] = -alpha2*x20 + alpha2*x44;
   }
}

/* state derivative, then the recorded outputs, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   state[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   out[22]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_record_hgo_do_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double hgo_uses_tauhat = p[50*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double theta1 = p[24*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double theta2 = p[25*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double qhat1 = state[4*EXO_LANES + l];
   const double what1 = state[5*EXO_LANES + l];
   const double qhat2 = state[6*EXO_LANES + l];
   const double what2 = state[7*EXO_LANES + l];
   const double z1 = state[8*EXO_LANES + l];
   const double z2 = state[9*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double sin_qhat1 = trig[8*EXO_LANES + l];
   const double cos_qhat1 = trig[9*EXO_LANES + l];
   const double sin_qhat2 = trig[10*EXO_LANES + l];
   const double cos_qhat2 = trig[11*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = on*(tau_load2 - x11*x12 - x13*x15);
   const double x17 = plant_g*plant_m2;
   const double x18 = -plant_d2*x14*x17;
   const double x19 = sin_q2*x0;
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = sin_qhat2*x21;
   const double x23 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x24 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x25 = -what2;
   const double x26 = ref_amp2*ref_freq2*trig3;
   const double x27 = -qhat2;
   const double x28 = ref_amp2*trig2;
   const double x29 = ref_offset2 + x28;
   const double x30 = alpha2*what2 + z2;
   const double x31 = x28*(ref_freq2*ref_freq2) + x30;
   const double x32 = -kd2*(-x25 - x26) - kp2*(-x27 - x29) - x31;
   const double x33 = cos_qhat2*x21;
   const double x34 = x24 + x33;
   const double x35 = -what1;
   const double x36 = ref_amp1*ref_freq1*trig1;
   const double x37 = -qhat1;
   const double x38 = ref_amp1*trig0;
   const double x39 = ref_offset1 + x38;
   const double x40 = alpha1*what1 + z1;
   const double x41 = x38*(ref_freq1*ref_freq1) + x40;
   const double x42 = -kd1*(-x35 - x36) - kp1*(-x37 - x39) - x41;
   const double x43 = x22*(what1*what1) + x23 + x24*x32 + x34*x42;
   const double x44 = x10*(x16 + x18 - x19*q1dot*q1dot + x43);
   const double x45 = plant_l1*sin_q1;
   const double x46 = on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x45));
   const double x47 = ctrl_g*sin_qhat1;
   const double x48 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x24 + 2*x33;
   const double x49 = ctrl_d1*ctrl_m1*x47 - 2*what1*what2*x22 + x20*x47 + x22*(what2*what2) + x23 + x32*x34 + x42*x48;
   const double x50 = x10*(-plant_d1*plant_g*plant_m1*sin_q1 + 2*q1dot*q2dot*x19 - x17*x45 + x18 - x19*q2dot*q2dot + x46 + x49);
   const double x51 = -q1 - x37;
   const double x52 = -kd1*ref_amp1*ref_freq1*trig1 + kd1*what1 + kp1*qhat1 - kp1*ref_amp1*trig0 - kp1*ref_offset1 + x41;
   const double x53 = -q2 - x27;
   const double x54 = -kd2*ref_amp2*ref_freq2*trig3 + kd2*what2 + kp2*qhat2 - kp2*ref_amp2*trig2 - kp2*ref_offset2 + x31;
   out[l] = q1dot;
   out[EXO_LANES + l] = x4*x50 + x44*x5;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x44*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x50;
   out[4*EXO_LANES + l] = -2*theta1*x51 - x35;
   out[5*EXO_LANES + l] = hgo_uses_tauhat*x40 - x51*theta1*theta1 - x52;
   out[6*EXO_LANES + l] = -2*theta2*x53 - x25;
   out[7*EXO_LANES + l] = hgo_uses_tauhat*x30 - x53*theta2*theta2 - x54;
   out[8*EXO_LANES + l] = -alpha1*x40 + alpha1*x52;
   out[9*EXO_LANES + l] = -alpha2*x30 + alpha2*x54;
   out[10*EXO_LANES + l] = x49;
   out[11*EXO_LANES + l] = x43;
   out[12*EXO_LANES + l] = x46;
   out[13*EXO_LANES + l] = x16;
   out[14*EXO_LANES + l] = x40;
   out[15*EXO_LANES + l] = x30;
   out[16*EXO_LANES + l] = x30*x34 + x40*x48;
   out[17*EXO_LANES + l] = x24*x30 + x34*x40;
   out[18*EXO_LANES + l] = x39;
   out[19*EXO_LANES + l] = x36;
   out[20*EXO_LANES + l] = x29;
   out[21*EXO_LANES + l] = x26;
   }
}

/* closed-loop state derivative, beyond the paper: momentum DO, full state
 *   state[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   out[6]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2
 */
void exo_lanes_rhs_do_full_state_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double xi1 = state[4*EXO_LANES + l];
   const double xi2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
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
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x17 = ctrl_l1*ctrl_m2;
   const double x18 = ctrl_d2*x17;
   const double x19 = cos_q2*x18;
   const double x20 = -x16 - x19;
   const double x21 = plant_g*plant_m2;
   const double x22 = plant_d2*x14*x21;
   const double x23 = ctrl_d2*ctrl_g*ctrl_m2*x14;
   const double x24 = sin_q2*(q1dot*q1dot);
   const double x25 = ref_amp2*trig2;
   const double x26 = -kd2*(q2dot - ref_amp2*ref_freq2*trig3) - kp2*(q2 - ref_offset2 - x25) - x25*ref_freq2*ref_freq2;
   const double x27 = ref_amp1*trig0;
   const double x28 = -kd1*(q1dot - ref_amp1*ref_freq1*trig1) - kp1*(q1 - ref_offset1 - x27) - x27*ref_freq1*ref_freq1;
   const double x29 = x16*x26 + x18*x24 + x20*x28;
   const double x30 = x10*(-alpha2*(q1dot*x20 + q2dot*x16 - xi2) + on*(tau_load2 - x11*x12 - x13*x15) - x0*x24 + x22 - x23 + x29);
   const double x31 = plant_l1*sin_q1;
   const double x32 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x16 + 2*x19;
   const double x33 = ctrl_g*sin_q1;
   const double x34 = sin_q2*(q2dot*q2dot);
   const double x35 = 2*q1dot;
   const double x36 = sin_q2*x18;
   const double x37 = -q2dot*x35*x36 + x18*x34 + x20*x26 + x28*x32;
   const double x38 = x10*(-alpha1*(q1dot*x32 + q2dot*x20 - xi1) + ctrl_d1*ctrl_m1*x33 + on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x31)) - plant_d1*plant_g*plant_m1*sin_q1 + q2dot*sin_q2*x0*x35 - x0*x34 + x17*x33 - x21*x31 - x22 + x23 + x37);
   out[l] = q1dot;
   out[EXO_LANES + l] = x30*x5 + x38*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x30*(plant_I1 + 2*x1 + x4 + x6 + x8) + x38*x5;
   out[4*EXO_LANES + l] = x37;
   out[5*EXO_LANES + l] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x36) + x29;
   }
}

/* state derivative, then the recorded outputs, beyond the paper: momentum DO, full state
 *   state[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   out[18]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_record_do_full_state_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double xi1 = state[4*EXO_LANES + l];
   const double xi2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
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
   const double x10 = cos_q2*cos_q2;
   const double x11 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 - x10*x9 + x3*x6 + x9);
   const double x12 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x13 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x14 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x15 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x16 = plant_l2*x15;
   const double x17 = on*(tau_load2 - x12*x13 - x14*x16);
   const double x18 = plant_g*plant_m2;
   const double x19 = plant_d2*x15*x18;
   const double x20 = sin_q2*(q1dot*q1dot);
   const double x21 = ctrl_d2*ctrl_d2;
   const double x22 = ctrl_m2*x21;
   const double x23 = ctrl_I2 + x22;
   const double x24 = ctrl_l1*ctrl_m2;
   const double x25 = ctrl_d2*x24;
   const double x26 = cos_q2*x25;
   const double x27 = x23 + x26;
   const double x28 = -x27;
   const double x29 = alpha2*(q1dot*x28 + q2dot*x23 - xi2);
   const double x30 = ctrl_d2*ctrl_g*ctrl_m2*x15;
   const double x31 = ref_amp2*trig2;
   const double x32 = ref_amp2*ref_freq2*trig3;
   const double x33 = ref_offset2 + x31;
   const double x34 = -kd2*(q2dot - x32) - kp2*(q2 - x33) - x31*ref_freq2*ref_freq2;
   const double x35 = ref_amp1*trig0;
   const double x36 = ref_amp1*ref_freq1*trig1;
   const double x37 = ref_offset1 + x35;
   const double x38 = -kd1*(q1dot - x36) - kp1*(q1 - x37) - x35*ref_freq1*ref_freq1;
   const double x39 = x20*x25 + x23*x34 + x28*x38;
   const double x40 = -x29 - x30 + x39;
   const double x41 = x11*(-x0*x20 + x17 + x19 + x40);
   const double x42 = plant_l1*sin_q1;
   const double x43 = on*(tau_load1 + x12*(cos_q1*plant_l1 + x13) + x14*(x16 + x42));
   const double x44 = sin_q2*(q2dot*q2dot);
   const double x45 = 2*q1dot;
   const double x46 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x47 = ctrl_l1*ctrl_l1;
   const double x48 = ctrl_m2*x47;
   const double x49 = ctrl_I1 + x23 + 2*x26 + x46 + x48;
   const double x50 = alpha1*(q1dot*x49 + q2dot*x28 - xi1);
   const double x51 = ctrl_g*sin_q1;
   const double x52 = sin_q2*x25;
   const double x53 = -q2dot*x45*x52 + x25*x44 + x28*x34 + x38*x49;
   const double x54 = ctrl_d1*ctrl_m1*x51 + x24*x51 + x30 - x50 + x53;
   const double x55 = x11*(-plant_d1*plant_g*plant_m1*sin_q1 + q2dot*sin_q2*x0*x45 - x0*x44 - x18*x42 - x19 + x43 + x54);
   const double x56 = x21*x47*(ctrl_m2*ctrl_m2);
   const double x57 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x22 + ctrl_I2*x46 + ctrl_I2*x48 - x10*x56 + x22*x46 + x56);
   const double x58 = x29*x57;
   const double x59 = x50*x57;
   out[l] = q1dot;
   out[EXO_LANES + l] = x4*x55 + x41*x5;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x41*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x55;
   out[4*EXO_LANES + l] = x53;
   out[5*EXO_LANES + l] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x52) + x39;
   out[6*EXO_LANES + l] = x54;
   out[7*EXO_LANES + l] = x40;
   out[8*EXO_LANES + l] = x43;
   out[9*EXO_LANES + l] = x17;
   out[10*EXO_LANES + l] = x23*x59 + x27*x58;
   out[11*EXO_LANES + l] = x27*x59 + x49*x58;
   out[12*EXO_LANES + l] = x50;
   out[13*EXO_LANES + l] = x29;
   out[14*EXO_LANES + l] = x37;
   out[15*EXO_LANES + l] = x36;
   out[16*EXO_LANES + l] = x33;
   out[17*EXO_LANES + l] = x32;
   }
}

/* closed-loop state derivative, beyond the paper: momentum DO, full state
 *   state[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   out[6]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2
 */
void exo_lanes_rhs_do_full_state_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double xi1 = state[4*EXO_LANES + l];
   const double xi2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x17 = ctrl_l1*ctrl_m2;
   const double x18 = ctrl_d2*x17;
   const double x19 = cos_q2*x18;
   const double x20 = x16 + x19;
   const double x21 = sin_q2*(q1dot*q1dot);
   const double x22 = ref_amp2*trig2;
   const double x23 = -kd2*(q2dot - ref_amp2*ref_freq2*trig3) - kp2*(q2 - ref_offset2 - x22) - x22*ref_freq2*ref_freq2;
   const double x24 = ref_amp1*trig0;
   const double x25 = -kd1*(q1dot - ref_amp1*ref_freq1*trig1) - kp1*(q1 - ref_offset1 - x24) - x24*ref_freq1*ref_freq1;
   const double x26 = x16*x23 + x18*x21 + x20*x25;
   const double x27 = plant_g*plant_m2;
   const double x28 = ctrl_d2*ctrl_g*ctrl_m2*x14 - plant_d2*x14*x27;
   const double x29 = x10*(-alpha2*(q1dot*x20 + q2dot*x16 - xi2) + on*(tau_load2 - x11*x12 - x13*x15) - x0*x21 + x26 + x28);
   const double x30 = plant_l1*sin_q1;
   const double x31 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x16 + 2*x19;
   const double x32 = ctrl_g*sin_q1;
   const double x33 = sin_q2*(q2dot*q2dot);
   const double x34 = 2*q1dot;
   const double x35 = sin_q2*x18;
   const double x36 = -q2dot*x34*x35 + x18*x33 + x20*x23 + x25*x31;
   const double x37 = x10*(-alpha1*(q1dot*x31 + q2dot*x20 - xi1) + ctrl_d1*ctrl_m1*x32 + on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x30)) - plant_d1*plant_g*plant_m1*sin_q1 + q2dot*sin_q2*x0*x34 - x0*x33 + x17*x32 - x27*x30 + x28 + x36);
   out[l] = q1dot;
   out[EXO_LANES + l] = x29*x5 + x37*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x29*(plant_I1 + 2*x1 + x4 + x6 + x8) + x37*x5;
   out[4*EXO_LANES + l] = x36;
   out[5*EXO_LANES + l] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x35) + x26;
   }
}

/* state derivative, then the recorded outputs, beyond the paper: momentum DO, full state
 *   state[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   out[18]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_record_do_full_state_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double xi1 = state[4*EXO_LANES + l];
   const double xi2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = cos_q2*cos_q2;
   const double x11 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 - x10*x9 + x3*x6 + x9);
   const double x12 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x13 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x14 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x15 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x16 = plant_l2*x15;
   const double x17 = on*(tau_load2 - x12*x13 - x14*x16);
   const double x18 = plant_g*plant_m2;
   const double x19 = -plant_d2*x15*x18;
   const double x20 = sin_q2*(q1dot*q1dot);
   const double x21 = ctrl_d2*ctrl_d2;
   const double x22 = ctrl_m2*x21;
   const double x23 = ctrl_I2 + x22;
   const double x24 = ctrl_l1*ctrl_m2;
   const double x25 = ctrl_d2*x24;
   const double x26 = cos_q2*x25;
   const double x27 = x23 + x26;
   const double x28 = alpha2*(q1dot*x27 + q2dot*x23 - xi2);
   const double x29 = ctrl_d2*ctrl_g*ctrl_m2*x15;
   const double x30 = ref_amp2*trig2;
   const double x31 = ref_amp2*ref_freq2*trig3;
   const double x32 = ref_offset2 + x30;
   const double x33 = -kd2*(q2dot - x31) - kp2*(q2 - x32) - x30*ref_freq2*ref_freq2;
   const double x34 = ref_amp1*trig0;
   const double x35 = ref_amp1*ref_freq1*trig1;
   const double x36 = ref_offset1 + x34;
   const double x37 = -kd1*(q1dot - x35) - kp1*(q1 - x36) - x34*ref_freq1*ref_freq1;
   const double x38 = x20*x25 + x23*x33 + x27*x37;
   const double x39 = -x28 + x29 + x38;
   const double x40 = x11*(-x0*x20 + x17 + x19 + x39);
   const double x41 = plant_l1*sin_q1;
   const double x42 = on*(tau_load1 + x12*(cos_q1*plant_l1 + x13) + x14*(x16 + x41));
   const double x43 = sin_q2*(q2dot*q2dot);
   const double x44 = 2*q1dot;
   const double x45 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x46 = ctrl_l1*ctrl_l1;
   const double x47 = ctrl_m2*x46;
   const double x48 = ctrl_I1 + x23 + 2*x26 + x45 + x47;
   const double x49 = alpha1*(q1dot*x48 + q2dot*x27 - xi1);
   const double x50 = ctrl_g*sin_q1;
   const double x51 = sin_q2*x25;
   const double x52 = -q2dot*x44*x51 + x25*x43 + x27*x33 + x37*x48;
   const double x53 = ctrl_d1*ctrl_m1*x50 + x24*x50 + x29 - x49 + x52;
   const double x54 = x11*(-plant_d1*plant_g*plant_m1*sin_q1 + q2dot*sin_q2*x0*x44 - x0*x43 - x18*x41 + x19 + x42 + x53);
   const double x55 = -x27;
   const double x56 = x21*x46*(ctrl_m2*ctrl_m2);
   const double x57 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x22 + ctrl_I2*x45 + ctrl_I2*x47 - x10*x56 + x22*x45 + x56);
   const double x58 = x28*x57;
   const double x59 = x49*x57;
   out[l] = q1dot;
   out[EXO_LANES + l] = x4*x54 + x40*x5;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x40*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x54;
   out[4*EXO_LANES + l] = x52;
   out[5*EXO_LANES + l] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x51) + x38;
   out[6*EXO_LANES + l] = x53;
   out[7*EXO_LANES + l] = x39;
   out[8*EXO_LANES + l] = x42;
   out[9*EXO_LANES + l] = x17;
   out[10*EXO_LANES + l] = x23*x59 + x55*x58;
   out[11*EXO_LANES + l] = x48*x58 + x55*x59;
   out[12*EXO_LANES + l] = x49;
   out[13*EXO_LANES + l] = x28;
   out[14*EXO_LANES + l] = x36;
   out[15*EXO_LANES + l] = x35;
   out[16*EXO_LANES + l] = x32;
   out[17*EXO_LANES + l] = x31;
   }
}

/* closed-loop state derivative, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   state[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   out[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2
 */
void exo_lanes_rhs_hgo_do_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double hgo_uses_tauhat = p[50*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double theta1 = p[24*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double theta2 = p[25*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double qhat1 = state[4*EXO_LANES + l];
   const double what1 = state[5*EXO_LANES + l];
   const double qhat2 = state[6*EXO_LANES + l];
   const double what2 = state[7*EXO_LANES + l];
   const double xi1 = state[8*EXO_LANES + l];
   const double xi2 = state[9*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double sin_qhat1 = trig[8*EXO_LANES + l];
   const double cos_qhat1 = trig[9*EXO_LANES + l];
   const double sin_qhat2 = trig[10*EXO_LANES + l];
   const double cos_qhat2 = trig[11*EXO_LANES + l];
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
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = ctrl_d2*ctrl_d2;
   const double x17 = ctrl_m2*x16;
   const double x18 = ctrl_I2 + x17;
   const double x19 = what2*x18;
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = cos_qhat2*x21;
   const double x23 = x18 + x22;
   const double x24 = -x23;
   const double x25 = what1*x24 + x19 - xi2;
   const double x26 = alpha2*x25;
   const double x27 = plant_g*plant_m2;
   const double x28 = plant_d2*x14*x27;
   const double x29 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x30 = sin_q2*x0;
   const double x31 = ref_amp2*trig2;
   const double x32 = x31*(ref_freq2*ref_freq2);
   const double x33 = -what2;
   const double x34 = ref_amp2*ref_freq2*trig3;
   const double x35 = -qhat2;
   const double x36 = -kd2*(-x33 - x34) - kp2*(-ref_offset2 - x31 - x35) - x32;
   const double x37 = ref_freq1*ref_freq1;
   const double x38 = ref_amp1*trig0;
   const double x39 = x37*x38;
   const double x40 = -what1;
   const double x41 = ref_amp1*ref_freq1*trig1;
   const double x42 = -qhat1;
   const double x43 = -kd1*(-x40 - x41) - kp1*(-ref_offset1 - x38 - x42) - x39;
   const double x44 = sin_qhat2*x21;
   const double x45 = x18*x36 + x24*x43 + x44*(what1*what1);
   const double x46 = x10*(on*(tau_load2 - x11*x12 - x13*x15) - x26 + x28 - x29 - x30*q1dot*q1dot + x45);
   const double x47 = plant_l1*sin_q1;
   const double x48 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x49 = ctrl_l1*ctrl_l1;
   const double x50 = ctrl_m2*x49;
   const double x51 = ctrl_I1 + x18 + 2*x22 + x48 + x50;
   const double x52 = what1*x51;
   const double x53 = alpha1*(what2*x24 + x52 - xi1);
   const double x54 = ctrl_g*sin_qhat1;
   const double x55 = -2*what1*what2*x44 + x24*x36 + x43*x51 + x44*(what2*what2);
   const double x56 = x10*(ctrl_d1*ctrl_m1*x54 + on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x47)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*q1dot*q2dot*x30 + x20*x54 - x27*x47 - x28 + x29 - x30*q2dot*q2dot - x53 + x55);
   const double x57 = -q1 - x42;
   const double x58 = x16*x49*(ctrl_m2*ctrl_m2);
   const double x59 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x17 + ctrl_I2*x48 + ctrl_I2*x50 + x17*x48 + x58 - x58*cos_qhat2*cos_qhat2);
   const double x60 = x23*x59;
   const double x61 = x18*x53;
   const double x62 = x24*x24;
   const double x63 = x18*x51;
   const double x64 = 1.0/(-x62 + x63);
   const double x65 = kp1*x62;
   const double x66 = -q2 - x35;
   const double x67 = x26*x51;
   const double x68 = kd2*x62;
   const double x69 = kp2*x62;
   const double x70 = kp2*x63;
   out[l] = q1dot;
   out[EXO_LANES + l] = x4*x56 + x46*x5;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x46*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x56;
   out[4*EXO_LANES + l] = -2*theta1*x57 - x40;
   out[5*EXO_LANES + l] = hgo_uses_tauhat*(x26*x60 + x59*x61) - x57*theta1*theta1 + x64*(alpha2*x24*x25 + kd1*ref_amp1*ref_freq1*trig1*x18*x51 + kd1*what1*x62 - kd1*x18*x52 - kd1*x41*x62 + kp1*qhat1*x62 - kp1*qhat1*x63 + kp1*ref_amp1*trig0*x18*x51 + kp1*ref_offset1*x18*x51 + ref_amp1*trig0*x37*x62 - ref_offset1*x65 - x38*x65 - x39*x63 - x61);
   out[6*EXO_LANES + l] = -2*theta2*x66 - x33;
   out[7*EXO_LANES + l] = hgo_uses_tauhat*(x53*x60 + x59*x67) + x64*(-kd2*x19*x51 + kd2*x34*x63 + qhat2*x69 - qhat2*x70 - ref_offset2*x69 + ref_offset2*x70 + what2*x68 + x24*x53 - x31*x69 + x31*x70 + x32*x62 - x32*x63 - x34*x68 - x67) - x66*theta2*theta2;
   out[8*EXO_LANES + l] = x55;
   out[9*EXO_LANES + l] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x44) + x45;
   }
}

/* state derivative, then the recorded outputs, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   state[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   out[22]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_record_hgo_do_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double hgo_uses_tauhat = p[50*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double theta1 = p[24*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double theta2 = p[25*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double qhat1 = state[4*EXO_LANES + l];
   const double what1 = state[5*EXO_LANES + l];
   const double qhat2 = state[6*EXO_LANES + l];
   const double what2 = state[7*EXO_LANES + l];
   const double xi1 = state[8*EXO_LANES + l];
   const double xi2 = state[9*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double sin_qhat1 = trig[8*EXO_LANES + l];
   const double cos_qhat1 = trig[9*EXO_LANES + l];
   const double sin_qhat2 = trig[10*EXO_LANES + l];
   const double cos_qhat2 = trig[11*EXO_LANES + l];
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
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = on*(tau_load2 - x11*x12 - x13*x15);
   const double x17 = plant_g*plant_m2;
   const double x18 = plant_d2*x14*x17;
   const double x19 = sin_q2*x0;
   const double x20 = ctrl_d2*ctrl_d2;
   const double x21 = ctrl_m2*x20;
   const double x22 = ctrl_I2 + x21;
   const double x23 = what2*x22;
   const double x24 = ctrl_l1*ctrl_m2;
   const double x25 = ctrl_d2*x24;
   const double x26 = cos_qhat2*x25;
   const double x27 = x22 + x26;
   const double x28 = -x27;
   const double x29 = what1*x28 + x23 - xi2;
   const double x30 = alpha2*x29;
   const double x31 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x32 = ref_amp2*trig2;
   const double x33 = x32*(ref_freq2*ref_freq2);
   const double x34 = -what2;
   const double x35 = ref_amp2*ref_freq2*trig3;
   const double x36 = -qhat2;
   const double x37 = ref_offset2 + x32;
   const double x38 = -kd2*(-x34 - x35) - kp2*(-x36 - x37) - x33;
   const double x39 = ref_freq1*ref_freq1;
   const double x40 = ref_amp1*trig0;
   const double x41 = x39*x40;
   const double x42 = -what1;
   const double x43 = ref_amp1*ref_freq1*trig1;
   const double x44 = -qhat1;
   const double x45 = ref_offset1 + x40;
   const double x46 = -kd1*(-x42 - x43) - kp1*(-x44 - x45) - x41;
   const double x47 = sin_qhat2*x25;
   const double x48 = x22*x38 + x28*x46 + x47*(what1*what1);
   const double x49 = -x30 - x31 + x48;
   const double x50 = x10*(x16 + x18 - x19*q1dot*q1dot + x49);
   const double x51 = plant_l1*sin_q1;
   const double x52 = on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x51));
   const double x53 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x54 = ctrl_l1*ctrl_l1;
   const double x55 = ctrl_m2*x54;
   const double x56 = ctrl_I1 + x22 + 2*x26 + x53 + x55;
   const double x57 = what1*x56;
   const double x58 = alpha1*(what2*x28 + x57 - xi1);
   const double x59 = ctrl_g*sin_qhat1;
   const double x60 = -2*what1*what2*x47 + x28*x38 + x46*x56 + x47*(what2*what2);
   const double x61 = ctrl_d1*ctrl_m1*x59 + x24*x59 + x31 - x58 + x60;
   const double x62 = x10*(-plant_d1*plant_g*plant_m1*sin_q1 + 2*q1dot*q2dot*x19 - x17*x51 - x18 - x19*q2dot*q2dot + x52 + x61);
   const double x63 = -q1 - x44;
   const double x64 = x20*x54*(ctrl_m2*ctrl_m2);
   const double x65 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x21 + ctrl_I2*x53 + ctrl_I2*x55 + x21*x53 + x64 - x64*cos_qhat2*cos_qhat2);
   const double x66 = x27*x65;
   const double x67 = x22*x58;
   const double x68 = x30*x66 + x65*x67;
   const double x69 = x28*x28;
   const double x70 = x22*x56;
   const double x71 = 1.0/(-x69 + x70);
   const double x72 = kp1*x69;
   const double x73 = -q2 - x36;
   const double x74 = x30*x56;
   const double x75 = x58*x66 + x65*x74;
   const double x76 = kd2*x69;
   const double x77 = kp2*x69;
   const double x78 = kp2*x70;
   out[l] = q1dot;
   out[EXO_LANES + l] = x4*x62 + x5*x50;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x5*x62 + x50*(plant_I1 + 2*x1 + x4 + x6 + x8);
   out[4*EXO_LANES + l] = -2*theta1*x63 - x42;
   out[5*EXO_LANES + l] = hgo_uses_tauhat*x68 - x63*theta1*theta1 + x71*(alpha2*x28*x29 + kd1*ref_amp1*ref_freq1*trig1*x22*x56 + kd1*what1*x69 - kd1*x22*x57 - kd1*x43*x69 + kp1*qhat1*x69 - kp1*qhat1*x70 + kp1*ref_amp1*trig0*x22*x56 + kp1*ref_offset1*x22*x56 + ref_amp1*trig0*x39*x69 - ref_offset1*x72 - x40*x72 - x41*x70 - x67);
   out[6*EXO_LANES + l] = -2*theta2*x73 - x34;
   out[7*EXO_LANES + l] = hgo_uses_tauhat*x75 + x71*(-kd2*x23*x56 + kd2*x35*x70 + qhat2*x77 - qhat2*x78 - ref_offset2*x77 + ref_offset2*x78 + what2*x76 + x28*x58 - x32*x77 + x32*x78 + x33*x69 - x33*x70 - x35*x76 - x74) - x73*theta2*theta2;
   out[8*EXO_LANES + l] = x60;
   out[9*EXO_LANES + l] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x47) + x48;
   out[10*EXO_LANES + l] = x61;
   out[11*EXO_LANES + l] = x49;
   out[12*EXO_LANES + l] = x52;
   out[13*EXO_LANES + l] = x16;
   out[14*EXO_LANES + l] = x68;
   out[15*EXO_LANES + l] = x75;
   out[16*EXO_LANES + l] = x58;
   out[17*EXO_LANES + l] = x30;
   out[18*EXO_LANES + l] = x45;
   out[19*EXO_LANES + l] = x43;
   out[20*EXO_LANES + l] = x37;
   out[21*EXO_LANES + l] = x35;
   }
}

/* closed-loop state derivative, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   state[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   out[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2
 */
void exo_lanes_rhs_hgo_do_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double hgo_uses_tauhat = p[50*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double theta1 = p[24*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double theta2 = p[25*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double qhat1 = state[4*EXO_LANES + l];
   const double what1 = state[5*EXO_LANES + l];
   const double qhat2 = state[6*EXO_LANES + l];
   const double what2 = state[7*EXO_LANES + l];
   const double xi1 = state[8*EXO_LANES + l];
   const double xi2 = state[9*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double sin_qhat1 = trig[8*EXO_LANES + l];
   const double cos_qhat1 = trig[9*EXO_LANES + l];
   const double sin_qhat2 = trig[10*EXO_LANES + l];
   const double cos_qhat2 = trig[11*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = ctrl_d2*ctrl_d2;
   const double x17 = ctrl_m2*x16;
   const double x18 = ctrl_I2 + x17;
   const double x19 = what2*x18;
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = cos_qhat2*x21;
   const double x23 = x18 + x22;
   const double x24 = what1*x23 + x19 - xi2;
   const double x25 = alpha2*x24;
   const double x26 = sin_q2*x0;
   const double x27 = ref_amp2*trig2;
   const double x28 = x27*(ref_freq2*ref_freq2);
   const double x29 = -what2;
   const double x30 = ref_amp2*ref_freq2*trig3;
   const double x31 = -qhat2;
   const double x32 = -kd2*(-x29 - x30) - kp2*(-ref_offset2 - x27 - x31) - x28;
   const double x33 = ref_freq1*ref_freq1;
   const double x34 = ref_amp1*trig0;
   const double x35 = x33*x34;
   const double x36 = -what1;
   const double x37 = ref_amp1*ref_freq1*trig1;
   const double x38 = -qhat1;
   const double x39 = -kd1*(-x36 - x37) - kp1*(-ref_offset1 - x34 - x38) - x35;
   const double x40 = sin_qhat2*x21;
   const double x41 = x18*x32 + x23*x39 + x40*(what1*what1);
   const double x42 = plant_g*plant_m2;
   const double x43 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1) - plant_d2*x14*x42;
   const double x44 = x10*(on*(tau_load2 - x11*x12 - x13*x15) - x25 - x26*q1dot*q1dot + x41 + x43);
   const double x45 = plant_l1*sin_q1;
   const double x46 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x47 = ctrl_l1*ctrl_l1;
   const double x48 = ctrl_m2*x47;
   const double x49 = ctrl_I1 + x18 + 2*x22 + x46 + x48;
   const double x50 = what1*x49;
   const double x51 = alpha1*(what2*x23 + x50 - xi1);
   const double x52 = ctrl_g*sin_qhat1;
   const double x53 = -2*what1*what2*x40 + x23*x32 + x39*x49 + x40*(what2*what2);
   const double x54 = x10*(ctrl_d1*ctrl_m1*x52 + on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x45)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*q1dot*q2dot*x26 + x20*x52 - x26*q2dot*q2dot - x42*x45 + x43 - x51 + x53);
   const double x55 = -q1 - x38;
   const double x56 = x16*x47*(ctrl_m2*ctrl_m2);
   const double x57 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x17 + ctrl_I2*x46 + ctrl_I2*x48 + x17*x46 + x56 - x56*cos_qhat2*cos_qhat2);
   const double x58 = -x23*x57;
   const double x59 = x18*x51;
   const double x60 = x23*x23;
   const double x61 = x18*x49;
   const double x62 = 1.0/(-x60 + x61);
   const double x63 = kp1*x60;
   const double x64 = -q2 - x31;
   const double x65 = x25*x49;
   const double x66 = kd2*x60;
   const double x67 = kp2*x60;
   const double x68 = kp2*x61;
   out[l] = q1dot;
   out[EXO_LANES + l] = x4*x54 + x44*x5;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x44*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x54;
   out[4*EXO_LANES + l] = -2*theta1*x55 - x36;
   out[5*EXO_LANES + l] = hgo_uses_tauhat*(x25*x58 + x57*x59) - x55*theta1*theta1 + x62*(alpha2*x23*x24 + kd1*ref_amp1*ref_freq1*trig1*x18*x49 + kd1*what1*x60 - kd1*x18*x50 - kd1*x37*x60 + kp1*qhat1*x60 - kp1*qhat1*x61 + kp1*ref_amp1*trig0*x18*x49 + kp1*ref_offset1*x18*x49 + ref_amp1*trig0*x33*x60 - ref_offset1*x63 - x34*x63 - x35*x61 - x59);
   out[6*EXO_LANES + l] = -2*theta2*x64 - x29;
   out[7*EXO_LANES + l] = hgo_uses_tauhat*(x51*x58 + x57*x65) + x62*(-kd2*x19*x49 + kd2*x30*x61 + qhat2*x67 - qhat2*x68 - ref_offset2*x67 + ref_offset2*x68 + what2*x66 + x23*x51 - x27*x67 + x27*x68 + x28*x60 - x28*x61 - x30*x66 - x65) - x64*theta2*theta2;
   out[8*EXO_LANES + l] = x53;
   out[9*EXO_LANES + l] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x40) + x41;
   }
}

/* state derivative, then the recorded outputs, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   state[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   out[22]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_record_hgo_do_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double hgo_uses_tauhat = p[50*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double theta1 = p[24*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double theta2 = p[25*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double qhat1 = state[4*EXO_LANES + l];
   const double what1 = state[5*EXO_LANES + l];
   const double qhat2 = state[6*EXO_LANES + l];
   const double what2 = state[7*EXO_LANES + l];
   const double xi1 = state[8*EXO_LANES + l];
   const double xi2 = state[9*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double sin_qhat1 = trig[8*EXO_LANES + l];
   const double cos_qhat1 = trig[9*EXO_LANES + l];
   const double sin_qhat2 = trig[10*EXO_LANES + l];
   const double cos_qhat2 = trig[11*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = on*(tau_load2 - x11*x12 - x13*x15);
   const double x17 = plant_g*plant_m2;
   const double x18 = -plant_d2*x14*x17;
   const double x19 = sin_q2*x0;
   const double x20 = ctrl_d2*ctrl_d2;
   const double x21 = ctrl_m2*x20;
   const double x22 = ctrl_I2 + x21;
   const double x23 = what2*x22;
   const double x24 = ctrl_l1*ctrl_m2;
   const double x25 = ctrl_d2*x24;
   const double x26 = cos_qhat2*x25;
   const double x27 = x22 + x26;
   const double x28 = what1*x27 + x23 - xi2;
   const double x29 = alpha2*x28;
   const double x30 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x31 = ref_amp2*trig2;
   const double x32 = x31*(ref_freq2*ref_freq2);
   const double x33 = -what2;
   const double x34 = ref_amp2*ref_freq2*trig3;
   const double x35 = -qhat2;
   const double x36 = ref_offset2 + x31;
   const double x37 = -kd2*(-x33 - x34) - kp2*(-x35 - x36) - x32;
   const double x38 = ref_freq1*ref_freq1;
   const double x39 = ref_amp1*trig0;
   const double x40 = x38*x39;
   const double x41 = -what1;
   const double x42 = ref_amp1*ref_freq1*trig1;
   const double x43 = -qhat1;
   const double x44 = ref_offset1 + x39;
   const double x45 = -kd1*(-x41 - x42) - kp1*(-x43 - x44) - x40;
   const double x46 = sin_qhat2*x25;
   const double x47 = x22*x37 + x27*x45 + x46*(what1*what1);
   const double x48 = -x29 + x30 + x47;
   const double x49 = x10*(x16 + x18 - x19*q1dot*q1dot + x48);
   const double x50 = plant_l1*sin_q1;
   const double x51 = on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x50));
   const double x52 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x53 = ctrl_l1*ctrl_l1;
   const double x54 = ctrl_m2*x53;
   const double x55 = ctrl_I1 + x22 + 2*x26 + x52 + x54;
   const double x56 = what1*x55;
   const double x57 = alpha1*(what2*x27 + x56 - xi1);
   const double x58 = ctrl_g*sin_qhat1;
   const double x59 = -2*what1*what2*x46 + x27*x37 + x45*x55 + x46*(what2*what2);
   const double x60 = ctrl_d1*ctrl_m1*x58 + x24*x58 + x30 - x57 + x59;
   const double x61 = x10*(-plant_d1*plant_g*plant_m1*sin_q1 + 2*q1dot*q2dot*x19 - x17*x50 + x18 - x19*q2dot*q2dot + x51 + x60);
   const double x62 = -q1 - x43;
   const double x63 = x20*x53*(ctrl_m2*ctrl_m2);
   const double x64 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x21 + ctrl_I2*x52 + ctrl_I2*x54 + x21*x52 + x63 - x63*cos_qhat2*cos_qhat2);
   const double x65 = -x27*x64;
   const double x66 = x22*x57;
   const double x67 = x29*x65 + x64*x66;
   const double x68 = x27*x27;
   const double x69 = x22*x55;
   const double x70 = 1.0/(-x68 + x69);
   const double x71 = kp1*x68;
   const double x72 = -q2 - x35;
   const double x73 = x29*x55;
   const double x74 = x57*x65 + x64*x73;
   const double x75 = kd2*x68;
   const double x76 = kp2*x68;
   const double x77 = kp2*x69;
   out[l] = q1dot;
   out[EXO_LANES + l] = x4*x61 + x49*x5;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x49*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x61;
   out[4*EXO_LANES + l] = -2*theta1*x62 - x41;
   out[5*EXO_LANES + l] = hgo_uses_tauhat*x67 - x62*theta1*theta1 + x70*(alpha2*x27*x28 + kd1*ref_amp1*ref_freq1*trig1*x22*x55 + kd1*what1*x68 - kd1*x22*x56 - kd1*x42*x68 + kp1*qhat1*x68 - kp1*qhat1*x69 + kp1*ref_amp1*trig0*x22*x55 + kp1*ref_offset1*x22*x55 + ref_amp1*trig0*x38*x68 - ref_offset1*x71 - x39*x71 - x40*x69 - x66);
   out[6*EXO_LANES + l] = -2*theta2*x72 - x33;
   out[7*EXO_LANES + l] = hgo_uses_tauhat*x74 + x70*(-kd2*x23*x55 + kd2*x34*x69 + qhat2*x76 - qhat2*x77 - ref_offset2*x76 + ref_offset2*x77 + what2*x75 + x27*x57 - x31*x76 + x31*x77 + x32*x68 - x32*x69 - x34*x75 - x73) - x72*theta2*theta2;
   out[8*EXO_LANES + l] = x59;
   out[9*EXO_LANES + l] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x46) + x47;
   out[10*EXO_LANES + l] = x60;
   out[11*EXO_LANES + l] = x48;
   out[12*EXO_LANES + l] = x51;
   out[13*EXO_LANES + l] = x16;
   out[14*EXO_LANES + l] = x67;
   out[15*EXO_LANES + l] = x74;
   out[16*EXO_LANES + l] = x57;
   out[17*EXO_LANES + l] = x29;
   out[18*EXO_LANES + l] = x44;
   out[19*EXO_LANES + l] = x42;
   out[20*EXO_LANES + l] = x36;
   out[21*EXO_LANES + l] = x34;
   }
}

/* closed-loop state derivative, with plant friction and actuator limit, the plant alone, tau = 0 (eq. 1)
 *   state[4]: q1, q1dot, q2, q2dot
 *   out[4]: dq1, dq1dot, dq2, dq2dot
 */
void exo_lanes_rhsx_passive_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double on = dist_on[l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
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
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x11*q1dot*q1dot + x14 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x21 = plant_l1*sin_q1;
   const double x22 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x21)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x21 - x14 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   out[l] = q1dot;
   out[EXO_LANES + l] = x20*x5 + x22*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x20*(plant_I1 + 2*x1 + x4 + x6 + x8) + x22*x5;
   }
}

/* state derivative, then the recorded outputs, with plant friction and actuator limit, the plant alone, tau = 0 (eq. 1)
 *   state[4]: q1, q1dot, q2, q2dot
 *   out[16]: dq1, dq1dot, dq2, dq2dot, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_recordx_passive_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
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
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = tau_load2 - x16*x17 - x18*x19;
   const double x21 = x10*(-friction_b2*q2dot + on*x20 - x11*q1dot*q1dot + x14 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x22 = plant_l1*sin_q1;
   const double x23 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x22);
   const double x24 = x10*(-friction_b1*q1dot + on*x23 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x22 - x14 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   out[l] = q1dot;
   out[EXO_LANES + l] = x21*x5 + x24*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x21*(plant_I1 + 2*x1 + x4 + x6 + x8) + x24*x5;
   out[4*EXO_LANES + l] = 0;
   out[5*EXO_LANES + l] = 0;
   out[6*EXO_LANES + l] = on*x23;
   out[7*EXO_LANES + l] = on*x20;
   out[8*EXO_LANES + l] = 0;
   out[9*EXO_LANES + l] = 0;
   out[10*EXO_LANES + l] = 0;
   out[11*EXO_LANES + l] = 0;
   out[12*EXO_LANES + l] = ref_amp1*trig0 + ref_offset1;
   out[13*EXO_LANES + l] = ref_amp1*ref_freq1*trig1;
   out[14*EXO_LANES + l] = ref_amp2*trig2 + ref_offset2;
   out[15*EXO_LANES + l] = ref_amp2*ref_freq2*trig3;
   }
}

/* closed-loop state derivative, with plant friction and actuator limit, the plant alone, tau = 0 (eq. 1)
 *   state[4]: q1, q1dot, q2, q2dot
 *   out[4]: dq1, dq1dot, dq2, dq2dot
 */
void exo_lanes_rhsx_passive_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double on = dist_on[l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x11*q1dot*q1dot - x14 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x21 = plant_l1*sin_q1;
   const double x22 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x21)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x21 - x14 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   out[l] = q1dot;
   out[EXO_LANES + l] = x20*x5 + x22*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x20*(plant_I1 + 2*x1 + x4 + x6 + x8) + x22*x5;
   }
}

/* state derivative, then the recorded outputs, with plant friction and actuator limit, the plant alone, tau = 0 (eq. 1)
 *   state[4]: q1, q1dot, q2, q2dot
 *   out[16]: dq1, dq1dot, dq2, dq2dot, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_recordx_passive_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = tau_load2 - x16*x17 - x18*x19;
   const double x21 = x10*(-friction_b2*q2dot + on*x20 - x11*q1dot*q1dot - x14 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x22 = plant_l1*sin_q1;
   const double x23 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x22);
   const double x24 = x10*(-friction_b1*q1dot + on*x23 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x22 - x14 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   out[l] = q1dot;
   out[EXO_LANES + l] = x21*x5 + x24*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x21*(plant_I1 + 2*x1 + x4 + x6 + x8) + x24*x5;
   out[4*EXO_LANES + l] = 0;
   out[5*EXO_LANES + l] = 0;
   out[6*EXO_LANES + l] = on*x23;
   out[7*EXO_LANES + l] = on*x20;
   out[8*EXO_LANES + l] = 0;
   out[9*EXO_LANES + l] = 0;
   out[10*EXO_LANES + l] = 0;
   out[11*EXO_LANES + l] = 0;
   out[12*EXO_LANES + l] = ref_amp1*trig0 + ref_offset1;
   out[13*EXO_LANES + l] = ref_amp1*ref_freq1*trig1;
   out[14*EXO_LANES + l] = ref_amp2*trig2 + ref_offset2;
   out[15*EXO_LANES + l] = ref_amp2*ref_freq2*trig3;
   }
}

/* closed-loop state derivative, with plant friction and actuator limit, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   state[6]: q1, q1dot, q2, q2dot, u1, u2
 *   out[6]: dq1, dq1dot, dq2, dq2dot, du1, du2
 */
void exo_lanes_rhsx_driven_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double u1 = state[4*EXO_LANES + l];
   const double u2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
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
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x11*q1dot*q1dot + x14 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )) + fmin(fmax(u2, -tau_max2), tau_max2));
   const double x21 = plant_l1*sin_q1;
   const double x22 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x21)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x21 - x14 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )) + fmin(fmax(u1, -tau_max1), tau_max1));
   out[l] = q1dot;
   out[EXO_LANES + l] = x20*x5 + x22*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x20*(plant_I1 + 2*x1 + x4 + x6 + x8) + x22*x5;
   out[4*EXO_LANES + l] = 0;
   out[5*EXO_LANES + l] = 0;
   }
}

/* state derivative, then the recorded outputs, with plant friction and actuator limit, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   state[6]: q1, q1dot, q2, q2dot, u1, u2
 *   out[18]: dq1, dq1dot, dq2, dq2dot, du1, du2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_recordx_driven_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double u1 = state[4*EXO_LANES + l];
   const double u2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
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
   const double x11 = fmin(fmax(u2, -tau_max2), tau_max2);
   const double x12 = sin_q2*x0;
   const double x13 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x14 = plant_g*plant_m2;
   const double x15 = plant_d2*x13*x14;
   const double x16 = 1.0/friction_eps;
   const double x17 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x18 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x19 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x20 = plant_l2*x13;
   const double x21 = on*(tau_load2 - x17*x18 - x19*x20);
   const double x22 = x10*(-friction_b2*q2dot + x11 - x12*q1dot*q1dot + x15 + x21 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x16)
   )));
   const double x23 = plant_l1*sin_q1;
   const double x24 = fmin(fmax(u1, -tau_max1), tau_max1);
   const double x25 = tau_load1 + x17*(cos_q1*plant_l1 + x18) + x19*(x20 + x23);
   const double x26 = x10*(-friction_b1*q1dot + on*x25 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x12*q2dot*q2dot - x14*x23 - x15 + x24 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x16)
   )));
   out[l] = q1dot;
   out[EXO_LANES + l] = x22*x5 + x26*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x22*(plant_I1 + 2*x1 + x4 + x6 + x8) + x26*x5;
   out[4*EXO_LANES + l] = 0;
   out[5*EXO_LANES + l] = 0;
   out[6*EXO_LANES + l] = x24;
   out[7*EXO_LANES + l] = x11;
   out[8*EXO_LANES + l] = on*x25;
   out[9*EXO_LANES + l] = x21;
   out[10*EXO_LANES + l] = 0;
   out[11*EXO_LANES + l] = 0;
   out[12*EXO_LANES + l] = 0;
   out[13*EXO_LANES + l] = 0;
   out[14*EXO_LANES + l] = ref_amp1*trig0 + ref_offset1;
   out[15*EXO_LANES + l] = ref_amp1*ref_freq1*trig1;
   out[16*EXO_LANES + l] = ref_amp2*trig2 + ref_offset2;
   out[17*EXO_LANES + l] = ref_amp2*ref_freq2*trig3;
   }
}

/* closed-loop state derivative, with plant friction and actuator limit, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   state[6]: q1, q1dot, q2, q2dot, u1, u2
 *   out[6]: dq1, dq1dot, dq2, dq2dot, du1, du2
 */
void exo_lanes_rhsx_driven_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double u1 = state[4*EXO_LANES + l];
   const double u2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x11*q1dot*q1dot - x14 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )) + fmin(fmax(u2, -tau_max2), tau_max2));
   const double x21 = plant_l1*sin_q1;
   const double x22 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x21)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x21 - x14 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )) + fmin(fmax(u1, -tau_max1), tau_max1));
   out[l] = q1dot;
   out[EXO_LANES + l] = x20*x5 + x22*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x20*(plant_I1 + 2*x1 + x4 + x6 + x8) + x22*x5;
   out[4*EXO_LANES + l] = 0;
   out[5*EXO_LANES + l] = 0;
   }
}

/* state derivative, then the recorded outputs, with plant friction and actuator limit, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   state[6]: q1, q1dot, q2, q2dot, u1, u2
 *   out[18]: dq1, dq1dot, dq2, dq2dot, du1, du2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_recordx_driven_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double u1 = state[4*EXO_LANES + l];
   const double u2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = fmin(fmax(u2, -tau_max2), tau_max2);
   const double x13 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x14 = plant_g*plant_m2;
   const double x15 = plant_d2*x13*x14;
   const double x16 = 1.0/friction_eps;
   const double x17 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x18 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x19 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x20 = plant_l2*x13;
   const double x21 = tau_load2 - x17*x18 - x19*x20;
   const double x22 = x10*(-friction_b2*q2dot + on*x21 - x11*q1dot*q1dot + x12 - x15 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x16)
   )));
   const double x23 = plant_l1*sin_q1;
   const double x24 = fmin(fmax(u1, -tau_max1), tau_max1);
   const double x25 = tau_load1 + x17*(cos_q1*plant_l1 + x18) + x19*(x20 + x23);
   const double x26 = x10*(-friction_b1*q1dot + on*x25 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x14*x23 - x15 + x24 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x16)
   )));
   out[l] = q1dot;
   out[EXO_LANES + l] = x22*x5 + x26*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x22*(plant_I1 + 2*x1 + x4 + x6 + x8) + x26*x5;
   out[4*EXO_LANES + l] = 0;
   out[5*EXO_LANES + l] = 0;
   out[6*EXO_LANES + l] = x24;
   out[7*EXO_LANES + l] = x12;
   out[8*EXO_LANES + l] = on*x25;
   out[9*EXO_LANES + l] = on*x21;
   out[10*EXO_LANES + l] = 0;
   out[11*EXO_LANES + l] = 0;
   out[12*EXO_LANES + l] = 0;
   out[13*EXO_LANES + l] = 0;
   out[14*EXO_LANES + l] = ref_amp1*trig0 + ref_offset1;
   out[15*EXO_LANES + l] = ref_amp1*ref_freq1*trig1;
   out[16*EXO_LANES + l] = ref_amp2*trig2 + ref_offset2;
   out[17*EXO_LANES + l] = ref_amp2*ref_freq2*trig3;
   }
}

/* closed-loop state derivative, with plant friction and actuator limit, section 6.1: flatness law (18-19) without DO
 *   state[4]: q1, q1dot, q2, q2dot
 *   out[4]: dq1, dq1dot, dq2, dq2dot
 */
void exo_lanes_rhsx_nominal_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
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
   const double x11 = sin_q2*(q1dot*q1dot);
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = ctrl_d2*ctrl_g*ctrl_m2*x12;
   const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x24 = ref_amp2*trig2;
   const double x25 = -kd2*(q2dot - ref_amp2*ref_freq2*trig3) - kp2*(q2 - ref_offset2 - x24) - x24*ref_freq2*ref_freq2;
   const double x26 = cos_q2*x21;
   const double x27 = -x23 - x26;
   const double x28 = ref_amp1*trig0;
   const double x29 = -kd1*(q1dot - ref_amp1*ref_freq1*trig1) - kp1*(q1 - ref_offset1 - x28) - x28*ref_freq1*ref_freq1;
   const double x30 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x0*x11 + x14 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )) + fmin(fmax(x11*x21 - x22 + x23*x25 + x27*x29, -tau_max2), tau_max2));
   const double x31 = plant_l1*sin_q1;
   const double x32 = sin_q2*(q2dot*q2dot);
   const double x33 = ctrl_g*sin_q1;
   const double x34 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x31)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x32 - x13*x31 - x14 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )) + fmin(fmax(ctrl_d1*ctrl_m1*x33 - 2*q1dot*q2dot*sin_q2*x21 + x20*x33 + x21*x32 + x22 + x25*x27 + x29*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23 + 2*x26), -tau_max1), tau_max1));
   out[l] = q1dot;
   out[EXO_LANES + l] = x30*x5 + x34*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x30*(plant_I1 + 2*x1 + x4 + x6 + x8) + x34*x5;
   }
}

/* state derivative, then the recorded outputs, with plant friction and actuator limit, section 6.1: flatness law (18-19) without DO
 *   state[4]: q1, q1dot, q2, q2dot
 *   out[16]: dq1, dq1dot, dq2, dq2dot, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_recordx_nominal_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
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
   const double x11 = sin_q2*(q1dot*q1dot);
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = on*(tau_load2 - x16*x17 - x18*x19);
   const double x21 = ctrl_l1*ctrl_m2;
   const double x22 = ctrl_d2*x21;
   const double x23 = ctrl_d2*ctrl_g*ctrl_m2*x12;
   const double x24 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x25 = ref_amp2*trig2;
   const double x26 = ref_amp2*ref_freq2*trig3;
   const double x27 = ref_offset2 + x25;
   const double x28 = -kd2*(q2dot - x26) - kp2*(q2 - x27) - x25*ref_freq2*ref_freq2;
   const double x29 = cos_q2*x22;
   const double x30 = -x24 - x29;
   const double x31 = ref_amp1*trig0;
   const double x32 = ref_amp1*ref_freq1*trig1;
   const double x33 = ref_offset1 + x31;
   const double x34 = -kd1*(q1dot - x32) - kp1*(q1 - x33) - x31*ref_freq1*ref_freq1;
   const double x35 = fmin(fmax(x11*x22 - x23 + x24*x28 + x30*x34, -tau_max2), tau_max2);
   const double x36 = x10*(-friction_b2*q2dot - x0*x11 + x14 + x20 + x35 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x37 = plant_l1*sin_q1;
   const double x38 = sin_q2*(q2dot*q2dot);
   const double x39 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x37);
   const double x40 = ctrl_g*sin_q1;
   const double x41 = fmin(fmax(ctrl_d1*ctrl_m1*x40 - 2*q1dot*q2dot*sin_q2*x22 + x21*x40 + x22*x38 + x23 + x28*x30 + x34*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x24 + 2*x29), -tau_max1), tau_max1);
   const double x42 = x10*(-friction_b1*q1dot + on*x39 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x38 - x13*x37 - x14 + x41 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   out[l] = q1dot;
   out[EXO_LANES + l] = x36*x5 + x4*x42;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x36*(plant_I1 + 2*x1 + x4 + x6 + x8) + x42*x5;
   out[4*EXO_LANES + l] = x41;
   out[5*EXO_LANES + l] = x35;
   out[6*EXO_LANES + l] = on*x39;
   out[7*EXO_LANES + l] = x20;
   out[8*EXO_LANES + l] = 0;
   out[9*EXO_LANES + l] = 0;
   out[10*EXO_LANES + l] = 0;
   out[11*EXO_LANES + l] = 0;
   out[12*EXO_LANES + l] = x33;
   out[13*EXO_LANES + l] = x32;
   out[14*EXO_LANES + l] = x27;
   out[15*EXO_LANES + l] = x26;
   }
}

/* closed-loop state derivative, with plant friction and actuator limit, section 6.1: flatness law (18-19) without DO
 *   state[4]: q1, q1dot, q2, q2dot
 *   out[4]: dq1, dq1dot, dq2, dq2dot
 */
void exo_lanes_rhsx_nominal_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*(q1dot*q1dot);
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = ctrl_d2*ctrl_g*ctrl_m2*x12;
   const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x24 = ref_amp2*trig2;
   const double x25 = -kd2*(q2dot - ref_amp2*ref_freq2*trig3) - kp2*(q2 - ref_offset2 - x24) - x24*ref_freq2*ref_freq2;
   const double x26 = cos_q2*x21;
   const double x27 = x23 + x26;
   const double x28 = ref_amp1*trig0;
   const double x29 = -kd1*(q1dot - ref_amp1*ref_freq1*trig1) - kp1*(q1 - ref_offset1 - x28) - x28*ref_freq1*ref_freq1;
   const double x30 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x0*x11 - x14 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )) + fmin(fmax(x11*x21 + x22 + x23*x25 + x27*x29, -tau_max2), tau_max2));
   const double x31 = plant_l1*sin_q1;
   const double x32 = sin_q2*(q2dot*q2dot);
   const double x33 = ctrl_g*sin_q1;
   const double x34 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x31)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x32 - x13*x31 - x14 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )) + fmin(fmax(ctrl_d1*ctrl_m1*x33 - 2*q1dot*q2dot*sin_q2*x21 + x20*x33 + x21*x32 + x22 + x25*x27 + x29*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23 + 2*x26), -tau_max1), tau_max1));
   out[l] = q1dot;
   out[EXO_LANES + l] = x30*x5 + x34*x4;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x30*(plant_I1 + 2*x1 + x4 + x6 + x8) + x34*x5;
   }
}

/* state derivative, then the recorded outputs, with plant friction and actuator limit, section 6.1: flatness law (18-19) without DO
 *   state[4]: q1, q1dot, q2, q2dot
 *   out[16]: dq1, dq1dot, dq2, dq2dot, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_recordx_nominal_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*(q1dot*q1dot);
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = tau_load2 - x16*x17 - x18*x19;
   const double x21 = ctrl_l1*ctrl_m2;
   const double x22 = ctrl_d2*x21;
   const double x23 = ctrl_d2*ctrl_g*ctrl_m2*x12;
   const double x24 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x25 = ref_amp2*trig2;
   const double x26 = ref_amp2*ref_freq2*trig3;
   const double x27 = ref_offset2 + x25;
   const double x28 = -kd2*(q2dot - x26) - kp2*(q2 - x27) - x25*ref_freq2*ref_freq2;
   const double x29 = cos_q2*x22;
   const double x30 = x24 + x29;
   const double x31 = ref_amp1*trig0;
   const double x32 = ref_amp1*ref_freq1*trig1;
   const double x33 = ref_offset1 + x31;
   const double x34 = -kd1*(q1dot - x32) - kp1*(q1 - x33) - x31*ref_freq1*ref_freq1;
   const double x35 = fmin(fmax(x11*x22 + x23 + x24*x28 + x30*x34, -tau_max2), tau_max2);
   const double x36 = x10*(-friction_b2*q2dot + on*x20 - x0*x11 - x14 + x35 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x37 = plant_l1*sin_q1;
   const double x38 = sin_q2*(q2dot*q2dot);
   const double x39 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x37);
   const double x40 = ctrl_g*sin_q1;
   const double x41 = fmin(fmax(ctrl_d1*ctrl_m1*x40 - 2*q1dot*q2dot*sin_q2*x22 + x21*x40 + x22*x38 + x23 + x28*x30 + x34*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x24 + 2*x29), -tau_max1), tau_max1);
   const double x42 = x10*(-friction_b1*q1dot + on*x39 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x38 - x13*x37 - x14 + x41 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   out[l] = q1dot;
   out[EXO_LANES + l] = x36*x5 + x4*x42;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x36*(plant_I1 + 2*x1 + x4 + x6 + x8) + x42*x5;
   out[4*EXO_LANES + l] = x41;
   out[5*EXO_LANES + l] = x35;
   out[6*EXO_LANES + l] = on*x39;
   out[7*EXO_LANES + l] = on*x20;
   out[8*EXO_LANES + l] = 0;
   out[9*EXO_LANES + l] = 0;
   out[10*EXO_LANES + l] = 0;
   out[11*EXO_LANES + l] = 0;
   out[12*EXO_LANES + l] = x33;
   out[13*EXO_LANES + l] = x32;
   out[14*EXO_LANES + l] = x27;
   out[15*EXO_LANES + l] = x26;
   }
}

/* closed-loop state derivative, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   state[6]: q1, q1dot, q2, q2dot, z1, z2
 *   out[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 */
void exo_lanes_rhsx_do_full_state_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double z1 = state[4*EXO_LANES + l];
   const double z2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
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
   const double x11 = sin_q2*(q1dot*q1dot);
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = ctrl_d2*ctrl_g*ctrl_m2*x12;
   const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x24 = ref_amp2*ref_freq2*trig3;
   const double x25 = ref_amp2*trig2;
   const double x26 = ref_freq2*ref_freq2;
   const double x27 = x25*x26;
   const double x28 = alpha2*q2dot;
   const double x29 = x28 + z2;
   const double x30 = -kd2*(q2dot - x24) - kp2*(q2 - ref_offset2 - x25) - x27 - x29;
   const double x31 = cos_q2*x21;
   const double x32 = -x23 - x31;
   const double x33 = ref_amp1*ref_freq1*trig1;
   const double x34 = ref_amp1*trig0;
   const double x35 = ref_freq1*ref_freq1;
   const double x36 = x34*x35;
   const double x37 = alpha1*q1dot;
   const double x38 = x37 + z1;
   const double x39 = -kd1*(q1dot - x33) - kp1*(q1 - ref_offset1 - x34) - x36 - x38;
   const double x40 = x11*x21 - x22 + x23*x30 + x32*x39;
   const double x41 = fmin(fmax(x40, -tau_max2), tau_max2);
   const double x42 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x0*x11 + x14 + x41 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x43 = plant_l1*sin_q1;
   const double x44 = sin_q2*(q2dot*q2dot);
   const double x45 = ctrl_g*sin_q1;
   const double x46 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23 + 2*x31;
   const double x47 = ctrl_d1*ctrl_m1*x45 - 2*q1dot*q2dot*sin_q2*x21 + x20*x45 + x21*x44 + x22 + x30*x32 + x39*x46;
   const double x48 = -fmin(fmax(x47, -tau_max1), tau_max1);
   const double x49 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x43)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x44 - x13*x43 - x14 - x48 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   const double x50 = x32*x32;
   const double x51 = x23*x46;
   const double x52 = 1.0/(-x50 + x51);
   const double x53 = kp1*x50;
   const double x54 = x40 - x41;
   const double x55 = x47 + x48;
   const double x56 = kp2*x50;
   out[l] = q1dot;
   out[EXO_LANES + l] = x4*x49 + x42*x5;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x42*(plant_I1 + 2*x1 + x4 + x6 + x8) + x49*x5;
   out[4*EXO_LANES + l] = -alpha1*x38 - alpha1*x52*(alpha1*q1dot*x50 + kd1*q1dot*x50 - kd1*q1dot*x51 + kd1*ref_amp1*ref_freq1*trig1*x23*x46 - kd1*x33*x50 + kp1*q1*x50 - kp1*q1*x51 + kp1*ref_amp1*trig0*x23*x46 + kp1*ref_offset1*x23*x46 + ref_amp1*trig0*x35*x50 - ref_offset1*x53 - x23*x55 + x32*x54 - x34*x53 - x36*x51 - x37*x51 + x50*z1 - x51*z1);
   out[5*EXO_LANES + l] = -alpha2*x29 - alpha2*x52*(alpha2*q2dot*x50 + kd2*q2dot*x50 - kd2*q2dot*x51 + kd2*ref_amp2*ref_freq2*trig3*x23*x46 - kd2*x24*x50 + kp2*q2*x50 - kp2*q2*x51 + kp2*ref_amp2*trig2*x23*x46 + kp2*ref_offset2*x23*x46 + ref_amp2*trig2*x26*x50 - ref_offset2*x56 - x25*x56 - x27*x51 - x28*x51 + x32*x55 - x46*x54 + x50*z2 - x51*z2);
   }
}

/* state derivative, then the recorded outputs, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   state[6]: q1, q1dot, q2, q2dot, z1, z2
 *   out[18]: dq1, dq1dot, dq2, dq2dot, dz1, dz2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_recordx_do_full_state_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double z1 = state[4*EXO_LANES + l];
   const double z2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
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
   const double x11 = sin_q2*(q1dot*q1dot);
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = on*(tau_load2 - x16*x17 - x18*x19);
   const double x21 = ctrl_l1*ctrl_m2;
   const double x22 = ctrl_d2*x21;
   const double x23 = ctrl_d2*ctrl_g*ctrl_m2*x12;
   const double x24 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x25 = ref_amp2*ref_freq2*trig3;
   const double x26 = ref_amp2*trig2;
   const double x27 = ref_offset2 + x26;
   const double x28 = ref_freq2*ref_freq2;
   const double x29 = x26*x28;
   const double x30 = alpha2*q2dot;
   const double x31 = x30 + z2;
   const double x32 = -kd2*(q2dot - x25) - kp2*(q2 - x27) - x29 - x31;
   const double x33 = cos_q2*x22;
   const double x34 = -x24 - x33;
   const double x35 = ref_amp1*ref_freq1*trig1;
   const double x36 = ref_amp1*trig0;
   const double x37 = ref_offset1 + x36;
   const double x38 = ref_freq1*ref_freq1;
   const double x39 = x36*x38;
   const double x40 = alpha1*q1dot;
   const double x41 = x40 + z1;
   const double x42 = -kd1*(q1dot - x35) - kp1*(q1 - x37) - x39 - x41;
   const double x43 = x11*x22 - x23 + x24*x32 + x34*x42;
   const double x44 = fmin(fmax(x43, -tau_max2), tau_max2);
   const double x45 = x10*(-friction_b2*q2dot - x0*x11 + x14 + x20 + x44 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x46 = plant_l1*sin_q1;
   const double x47 = sin_q2*(q2dot*q2dot);
   const double x48 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x46);
   const double x49 = ctrl_g*sin_q1;
   const double x50 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x24 + 2*x33;
   const double x51 = ctrl_d1*ctrl_m1*x49 - 2*q1dot*q2dot*sin_q2*x22 + x21*x49 + x22*x47 + x23 + x32*x34 + x42*x50;
   const double x52 = fmin(fmax(x51, -tau_max1), tau_max1);
   const double x53 = -x52;
   const double x54 = x10*(-friction_b1*q1dot + on*x48 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x47 - x13*x46 - x14 - x53 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   const double x55 = x34*x34;
   const double x56 = x24*x50;
   const double x57 = 1.0/(-x55 + x56);
   const double x58 = kp1*x55;
   const double x59 = x43 - x44;
   const double x60 = x51 + x53;
   const double x61 = kp2*x55;
   out[l] = q1dot;
   out[EXO_LANES + l] = x4*x54 + x45*x5;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x45*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x54;
   out[4*EXO_LANES + l] = -alpha1*x41 - alpha1*x57*(alpha1*q1dot*x55 + kd1*q1dot*x55 - kd1*q1dot*x56 + kd1*ref_amp1*ref_freq1*trig1*x24*x50 - kd1*x35*x55 + kp1*q1*x55 - kp1*q1*x56 + kp1*ref_amp1*trig0*x24*x50 + kp1*ref_offset1*x24*x50 + ref_amp1*trig0*x38*x55 - ref_offset1*x58 - x24*x60 + x34*x59 - x36*x58 - x39*x56 - x40*x56 + x55*z1 - x56*z1);
   out[5*EXO_LANES + l] = -alpha2*x31 - alpha2*x57*(alpha2*q2dot*x55 + kd2*q2dot*x55 - kd2*q2dot*x56 + kd2*ref_amp2*ref_freq2*trig3*x24*x50 - kd2*x25*x55 + kp2*q2*x55 - kp2*q2*x56 + kp2*ref_amp2*trig2*x24*x50 + kp2*ref_offset2*x24*x50 + ref_amp2*trig2*x28*x55 - ref_offset2*x61 - x26*x61 - x29*x56 - x30*x56 + x34*x60 - x50*x59 + x55*z2 - x56*z2);
   out[6*EXO_LANES + l] = x52;
   out[7*EXO_LANES + l] = x44;
   out[8*EXO_LANES + l] = on*x48;
   out[9*EXO_LANES + l] = x20;
   out[10*EXO_LANES + l] = x41;
   out[11*EXO_LANES + l] = x31;
   out[12*EXO_LANES + l] = x31*x34 + x41*x50;
   out[13*EXO_LANES + l] = x24*x31 + x34*x41;
   out[14*EXO_LANES + l] = x37;
   out[15*EXO_LANES + l] = x35;
   out[16*EXO_LANES + l] = x27;
   out[17*EXO_LANES + l] = x25;
   }
}

/* closed-loop state derivative, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   state[6]: q1, q1dot, q2, q2dot, z1, z2
 *   out[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 */
void exo_lanes_rhsx_do_full_state_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double z1 = state[4*EXO_LANES + l];
   const double z2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*(q1dot*q1dot);
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = ctrl_d2*ctrl_g*ctrl_m2*x12;
   const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x24 = ref_amp2*ref_freq2*trig3;
   const double x25 = ref_amp2*trig2;
   const double x26 = ref_freq2*ref_freq2;
   const double x27 = x25*x26;
   const double x28 = alpha2*q2dot;
   const double x29 = x28 + z2;
   const double x30 = -kd2*(q2dot - x24) - kp2*(q2 - ref_offset2 - x25) - x27 - x29;
   const double x31 = cos_q2*x21;
   const double x32 = x23 + x31;
   const double x33 = ref_amp1*ref_freq1*trig1;
   const double x34 = ref_amp1*trig0;
   const double x35 = ref_freq1*ref_freq1;
   const double x36 = x34*x35;
   const double x37 = alpha1*q1dot;
   const double x38 = x37 + z1;
   const double x39 = -kd1*(q1dot - x33) - kp1*(q1 - ref_offset1 - x34) - x36 - x38;
   const double x40 = x11*x21 + x22 + x23*x30 + x32*x39;
   const double x41 = -fmin(fmax(x40, -tau_max2), tau_max2);
   const double x42 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x0*x11 - x14 - x41 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x43 = plant_l1*sin_q1;
   const double x44 = sin_q2*(q2dot*q2dot);
   const double x45 = ctrl_g*sin_q1;
   const double x46 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23 + 2*x31;
   const double x47 = ctrl_d1*ctrl_m1*x45 - 2*q1dot*q2dot*sin_q2*x21 + x20*x45 + x21*x44 + x22 + x30*x32 + x39*x46;
   const double x48 = -fmin(fmax(x47, -tau_max1), tau_max1);
   const double x49 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x43)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x44 - x13*x43 - x14 - x48 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   const double x50 = x32*x32;
   const double x51 = x23*x46;
   const double x52 = 1.0/(-x50 + x51);
   const double x53 = kp1*x50;
   const double x54 = x40 + x41;
   const double x55 = x47 + x48;
   const double x56 = kp2*x50;
   out[l] = q1dot;
   out[EXO_LANES + l] = x4*x49 + x42*x5;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x42*(plant_I1 + 2*x1 + x4 + x6 + x8) + x49*x5;
   out[4*EXO_LANES + l] = -alpha1*x38 - alpha1*x52*(alpha1*q1dot*x50 + kd1*q1dot*x50 - kd1*q1dot*x51 + kd1*ref_amp1*ref_freq1*trig1*x23*x46 - kd1*x33*x50 + kp1*q1*x50 - kp1*q1*x51 + kp1*ref_amp1*trig0*x23*x46 + kp1*ref_offset1*x23*x46 + ref_amp1*trig0*x35*x50 - ref_offset1*x53 - x23*x55 + x32*x54 - x34*x53 - x36*x51 - x37*x51 + x50*z1 - x51*z1);
   out[5*EXO_LANES + l] = -alpha2*x29 - alpha2*x52*(alpha2*q2dot*x50 + kd2*q2dot*x50 - kd2*q2dot*x51 + kd2*ref_amp2*ref_freq2*trig3*x23*x46 - kd2*x24*x50 + kp2*q2*x50 - kp2*q2*x51 + kp2*ref_amp2*trig2*x23*x46 + kp2*ref_offset2*x23*x46 + ref_amp2*trig2*x26*x50 - ref_offset2*x56 - x25*x56 - x27*x51 - x28*x51 + x32*x55 - x46*x54 + x50*z2 - x51*z2);
   }
}

/* state derivative, then the recorded outputs, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   state[6]: q1, q1dot, q2, q2dot, z1, z2
 *   out[18]: dq1, dq1dot, dq2, dq2dot, dz1, dz2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_recordx_do_full_state_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double z1 = state[4*EXO_LANES + l];
   const double z2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*(q1dot*q1dot);
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = tau_load2 - x16*x17 - x18*x19;
   const double x21 = ctrl_l1*ctrl_m2;
   const double x22 = ctrl_d2*x21;
   const double x23 = ctrl_d2*ctrl_g*ctrl_m2*x12;
   const double x24 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x25 = ref_amp2*ref_freq2*trig3;
   const double x26 = ref_amp2*trig2;
   const double x27 = ref_offset2 + x26;
   const double x28 = ref_freq2*ref_freq2;
   const double x29 = x26*x28;
   const double x30 = alpha2*q2dot;
   const double x31 = x30 + z2;
   const double x32 = -kd2*(q2dot - x25) - kp2*(q2 - x27) - x29 - x31;
   const double x33 = cos_q2*x22;
   const double x34 = x24 + x33;
   const double x35 = ref_amp1*ref_freq1*trig1;
   const double x36 = ref_amp1*trig0;
   const double x37 = ref_offset1 + x36;
   const double x38 = ref_freq1*ref_freq1;
   const double x39 = x36*x38;
   const double x40 = alpha1*q1dot;
   const double x41 = x40 + z1;
   const double x42 = -kd1*(q1dot - x35) - kp1*(q1 - x37) - x39 - x41;
   const double x43 = x11*x22 + x23 + x24*x32 + x34*x42;
   const double x44 = fmin(fmax(x43, -tau_max2), tau_max2);
   const double x45 = -x44;
   const double x46 = x10*(-friction_b2*q2dot + on*x20 - x0*x11 - x14 - x45 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x47 = plant_l1*sin_q1;
   const double x48 = sin_q2*(q2dot*q2dot);
   const double x49 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x47);
   const double x50 = ctrl_g*sin_q1;
   const double x51 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x24 + 2*x33;
   const double x52 = ctrl_d1*ctrl_m1*x50 - 2*q1dot*q2dot*sin_q2*x22 + x21*x50 + x22*x48 + x23 + x32*x34 + x42*x51;
   const double x53 = fmin(fmax(x52, -tau_max1), tau_max1);
   const double x54 = -x53;
   const double x55 = x10*(-friction_b1*q1dot + on*x49 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x48 - x13*x47 - x14 - x54 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   const double x56 = x34*x34;
   const double x57 = x24*x51;
   const double x58 = 1.0/(-x56 + x57);
   const double x59 = kp1*x56;
   const double x60 = x43 + x45;
   const double x61 = x52 + x54;
   const double x62 = kp2*x56;
   out[l] = q1dot;
   out[EXO_LANES + l] = x4*x55 + x46*x5;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x46*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x55;
   out[4*EXO_LANES + l] = -alpha1*x41 - alpha1*x58*(alpha1*q1dot*x56 + kd1*q1dot*x56 - kd1*q1dot*x57 + kd1*ref_amp1*ref_freq1*trig1*x24*x51 - kd1*x35*x56 + kp1*q1*x56 - kp1*q1*x57 + kp1*ref_amp1*trig0*x24*x51 + kp1*ref_offset1*x24*x51 + ref_amp1*trig0*x38*x56 - ref_offset1*x59 - x24*x61 + x34*x60 - x36*x59 - x39*x57 - x40*x57 + x56*z1 - x57*z1);
   out[5*EXO_LANES + l] = -alpha2*x31 - alpha2*x58*(alpha2*q2dot*x56 + kd2*q2dot*x56 - kd2*q2dot*x57 + kd2*ref_amp2*ref_freq2*trig3*x24*x51 - kd2*x25*x56 + kp2*q2*x56 - kp2*q2*x57 + kp2*ref_amp2*trig2*x24*x51 + kp2*ref_offset2*x24*x51 + ref_amp2*trig2*x28*x56 - ref_offset2*x62 - x26*x62 - x29*x57 - x30*x57 + x34*x61 - x51*x60 + x56*z2 - x57*z2);
   out[6*EXO_LANES + l] = x53;
   out[7*EXO_LANES + l] = x44;
   out[8*EXO_LANES + l] = on*x49;
   out[9*EXO_LANES + l] = on*x20;
   out[10*EXO_LANES + l] = x41;
   out[11*EXO_LANES + l] = x31;
   out[12*EXO_LANES + l] = x31*x34 + x41*x51;
   out[13*EXO_LANES + l] = x24*x31 + x34*x41;
   out[14*EXO_LANES + l] = x37;
   out[15*EXO_LANES + l] = x35;
   out[16*EXO_LANES + l] = x27;
   out[17*EXO_LANES + l] = x25;
   }
}

/* closed-loop state derivative, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   state[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   out[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 */
void exo_lanes_rhsx_hgo_do_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double hgo_uses_tauhat = p[50*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double theta1 = p[24*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double theta2 = p[25*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double qhat1 = state[4*EXO_LANES + l];
   const double what1 = state[5*EXO_LANES + l];
   const double qhat2 = state[6*EXO_LANES + l];
   const double what2 = state[7*EXO_LANES + l];
   const double z1 = state[8*EXO_LANES + l];
   const double z2 = state[9*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double sin_qhat1 = trig[8*EXO_LANES + l];
   const double cos_qhat1 = trig[9*EXO_LANES + l];
   const double sin_qhat2 = trig[10*EXO_LANES + l];
   const double cos_qhat2 = trig[11*EXO_LANES + l];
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
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = sin_qhat2*x21;
   const double x23 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x24 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x25 = -what2;
   const double x26 = ref_amp2*ref_freq2*trig3;
   const double x27 = -qhat2;
   const double x28 = ref_amp2*trig2;
   const double x29 = ref_freq2*ref_freq2;
   const double x30 = x28*x29;
   const double x31 = alpha2*what2;
   const double x32 = x31 + z2;
   const double x33 = -kd2*(-x25 - x26) - kp2*(-ref_offset2 - x27 - x28) - x30 - x32;
   const double x34 = cos_qhat2*x21;
   const double x35 = -x24 - x34;
   const double x36 = -what1;
   const double x37 = ref_amp1*ref_freq1*trig1;
   const double x38 = -qhat1;
   const double x39 = ref_amp1*trig0;
   const double x40 = ref_freq1*ref_freq1;
   const double x41 = x39*x40;
   const double x42 = alpha1*what1;
   const double x43 = x42 + z1;
   const double x44 = -kd1*(-x36 - x37) - kp1*(-ref_offset1 - x38 - x39) - x41 - x43;
   const double x45 = x22*(what1*what1) - x23 + x24*x33 + x35*x44;
   const double x46 = fmin(fmax(x45, -tau_max2), tau_max2);
   const double x47 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x11*q1dot*q1dot + x14 + x46 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x48 = plant_l1*sin_q1;
   const double x49 = ctrl_g*sin_qhat1;
   const double x50 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x24 + 2*x34;
   const double x51 = ctrl_d1*ctrl_m1*x49 - 2*what1*what2*x22 + x20*x49 + x22*(what2*what2) + x23 + x33*x35 + x44*x50;
   const double x52 = -fmin(fmax(x51, -tau_max1), tau_max1);
   const double x53 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x48)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x48 - x14 - x52 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   const double x54 = -q1 - x38;
   const double x55 = x35*x35;
   const double x56 = x24*x50;
   const double x57 = 1.0/(-x55 + x56);
   const double x58 = kp1*x55;
   const double x59 = x45 - x46;
   const double x60 = x51 + x52;
   const double x61 = x57*(alpha1*what1*x55 + kd1*ref_amp1*ref_freq1*trig1*x24*x50 + kd1*what1*x55 - kd1*what1*x56 - kd1*x37*x55 + kp1*qhat1*x55 - kp1*qhat1*x56 + kp1*ref_amp1*trig0*x24*x50 + kp1*ref_offset1*x24*x50 + ref_amp1*trig0*x40*x55 - ref_offset1*x58 - x24*x60 + x35*x59 - x39*x58 - x41*x56 - x42*x56 + x55*z1 - x56*z1);
   const double x62 = -q2 - x27;
   const double x63 = kp2*x55;
   const double x64 = x57*(alpha2*what2*x55 + kd2*ref_amp2*ref_freq2*trig3*x24*x50 + kd2*what2*x55 - kd2*what2*x56 - kd2*x26*x55 + kp2*qhat2*x55 - kp2*qhat2*x56 + kp2*ref_amp2*trig2*x24*x50 + kp2*ref_offset2*x24*x50 + ref_amp2*trig2*x29*x55 - ref_offset2*x63 - x28*x63 - x30*x56 - x31*x56 + x35*x60 - x50*x59 + x55*z2 - x56*z2);
   out[l] = q1dot;
   out[EXO_LANES + l] = x4*x53 + x47*x5;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x47*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x53;
   out[4*EXO_LANES + l] = -2*theta1*x54 - x36;
   out[5*EXO_LANES + l] = hgo_uses_tauhat*x43 - x54*theta1*theta1 + x61;
   out[6*EXO_LANES + l] = -2*theta2*x62 - x25;
   out[7*EXO_LANES + l] = hgo_uses_tauhat*x32 - x62*theta2*theta2 + x64;
   out[8*EXO_LANES + l] = -alpha1*x43 - alpha1*x61;
   out[9*EXO_LANES + l] = -alpha2*x32 - alpha2*x64;
   }
}

/* state derivative, then the recorded outputs, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   state[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   out[22]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_recordx_hgo_do_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double hgo_uses_tauhat = p[50*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double theta1 = p[24*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double theta2 = p[25*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double qhat1 = state[4*EXO_LANES + l];
   const double what1 = state[5*EXO_LANES + l];
   const double qhat2 = state[6*EXO_LANES + l];
   const double what2 = state[7*EXO_LANES + l];
   const double z1 = state[8*EXO_LANES + l];
   const double z2 = state[9*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double sin_qhat1 = trig[8*EXO_LANES + l];
   const double cos_qhat1 = trig[9*EXO_LANES + l];
   const double sin_qhat2 = trig[10*EXO_LANES + l];
   const double cos_qhat2 = trig[11*EXO_LANES + l];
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
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = on*(tau_load2 - x16*x17 - x18*x19);
   const double x21 = ctrl_l1*ctrl_m2;
   const double x22 = ctrl_d2*x21;
   const double x23 = sin_qhat2*x22;
   const double x24 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x25 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x26 = -what2;
   const double x27 = ref_amp2*ref_freq2*trig3;
   const double x28 = -qhat2;
   const double x29 = ref_amp2*trig2;
   const double x30 = ref_offset2 + x29;
   const double x31 = ref_freq2*ref_freq2;
   const double x32 = x29*x31;
   const double x33 = alpha2*what2;
   const double x34 = x33 + z2;
   const double x35 = -kd2*(-x26 - x27) - kp2*(-x28 - x30) - x32 - x34;
   const double x36 = cos_qhat2*x22;
   const double x37 = -x25 - x36;
   const double x38 = -what1;
   const double x39 = ref_amp1*ref_freq1*trig1;
   const double x40 = -qhat1;
   const double x41 = ref_amp1*trig0;
   const double x42 = ref_offset1 + x41;
   const double x43 = ref_freq1*ref_freq1;
   const double x44 = x41*x43;
   const double x45 = alpha1*what1;
   const double x46 = x45 + z1;
   const double x47 = -kd1*(-x38 - x39) - kp1*(-x40 - x42) - x44 - x46;
   const double x48 = x23*(what1*what1) - x24 + x25*x35 + x37*x47;
   const double x49 = fmin(fmax(x48, -tau_max2), tau_max2);
   const double x50 = x10*(-friction_b2*q2dot - x11*q1dot*q1dot + x14 + x20 + x49 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x51 = plant_l1*sin_q1;
   const double x52 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x51);
   const double x53 = ctrl_g*sin_qhat1;
   const double x54 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x25 + 2*x36;
   const double x55 = ctrl_d1*ctrl_m1*x53 - 2*what1*what2*x23 + x21*x53 + x23*(what2*what2) + x24 + x35*x37 + x47*x54;
   const double x56 = fmin(fmax(x55, -tau_max1), tau_max1);
   const double x57 = -x56;
   const double x58 = x10*(-friction_b1*q1dot + on*x52 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x51 - x14 - x57 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   const double x59 = -q1 - x40;
   const double x60 = x37*x37;
   const double x61 = x25*x54;
   const double x62 = 1.0/(-x60 + x61);
   const double x63 = kp1*x60;
   const double x64 = x48 - x49;
   const double x65 = x55 + x57;
   const double x66 = x62*(alpha1*what1*x60 + kd1*ref_amp1*ref_freq1*trig1*x25*x54 + kd1*what1*x60 - kd1*what1*x61 - kd1*x39*x60 + kp1*qhat1*x60 - kp1*qhat1*x61 + kp1*ref_amp1*trig0*x25*x54 + kp1*ref_offset1*x25*x54 + ref_amp1*trig0*x43*x60 - ref_offset1*x63 - x25*x65 + x37*x64 - x41*x63 - x44*x61 - x45*x61 + x60*z1 - x61*z1);
   const double x67 = -q2 - x28;
   const double x68 = kp2*x60;
   const double x69 = x62*(alpha2*what2*x60 + kd2*ref_amp2*ref_freq2*trig3*x25*x54 + kd2*what2*x60 - kd2*what2*x61 - kd2*x27*x60 + kp2*qhat2*x60 - kp2*qhat2*x61 + kp2*ref_amp2*trig2*x25*x54 + kp2*ref_offset2*x25*x54 + ref_amp2*trig2*x31*x60 - ref_offset2*x68 - x29*x68 - x32*x61 - x33*x61 + x37*x65 - x54*x64 + x60*z2 - x61*z2);
   out[l] = q1dot;
   out[EXO_LANES + l] = x4*x58 + x5*x50;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x5*x58 + x50*(plant_I1 + 2*x1 + x4 + x6 + x8);
   out[4*EXO_LANES + l] = -2*theta1*x59 - x38;
   out[5*EXO_LANES + l] = hgo_uses_tauhat*x46 - x59*theta1*theta1 + x66;
   out[6*EXO_LANES + l] = -2*theta2*x67 - x26;
   out[7*EXO_LANES + l] = hgo_uses_tauhat*x34 - x67*theta2*theta2 + x69;
   out[8*EXO_LANES + l] = -alpha1*x46 - alpha1*x66;
   out[9*EXO_LANES + l] = -alpha2*x34 - alpha2*x69;
   out[10*EXO_LANES + l] = x56;
   out[11*EXO_LANES + l] = x49;
   out[12*EXO_LANES + l] = on*x52;
   out[13*EXO_LANES + l] = x20;
   out[14*EXO_LANES + l] = x46;
   out[15*EXO_LANES + l] = x34;
   out[16*EXO_LANES + l] = x34*x37 + x46*x54;
   out[17*EXO_LANES + l] = x25*x34 + x37*x46;
   out[18*EXO_LANES + l] = x42;
   out[19*EXO_LANES + l] = x39;
   out[20*EXO_LANES + l] = x30;
   out[21*EXO_LANES + l] = x27;
   }
}

/* closed-loop state derivative, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   state[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   out[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 */
void exo_lanes_rhsx_hgo_do_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double hgo_uses_tauhat = p[50*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double theta1 = p[24*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double theta2 = p[25*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double qhat1 = state[4*EXO_LANES + l];
   const double what1 = state[5*EXO_LANES + l];
   const double qhat2 = state[6*EXO_LANES + l];
   const double what2 = state[7*EXO_LANES + l];
   const double z1 = state[8*EXO_LANES + l];
   const double z2 = state[9*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double sin_qhat1 = trig[8*EXO_LANES + l];
   const double cos_qhat1 = trig[9*EXO_LANES + l];
   const double sin_qhat2 = trig[10*EXO_LANES + l];
   const double cos_qhat2 = trig[11*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = sin_qhat2*x21;
   const double x23 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x24 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x25 = -what2;
   const double x26 = ref_amp2*ref_freq2*trig3;
   const double x27 = -qhat2;
   const double x28 = ref_amp2*trig2;
   const double x29 = ref_freq2*ref_freq2;
   const double x30 = x28*x29;
   const double x31 = alpha2*what2;
   const double x32 = x31 + z2;
   const double x33 = -kd2*(-x25 - x26) - kp2*(-ref_offset2 - x27 - x28) - x30 - x32;
   const double x34 = cos_qhat2*x21;
   const double x35 = x24 + x34;
   const double x36 = -what1;
   const double x37 = ref_amp1*ref_freq1*trig1;
   const double x38 = -qhat1;
   const double x39 = ref_amp1*trig0;
   const double x40 = ref_freq1*ref_freq1;
   const double x41 = x39*x40;
   const double x42 = alpha1*what1;
   const double x43 = x42 + z1;
   const double x44 = -kd1*(-x36 - x37) - kp1*(-ref_offset1 - x38 - x39) - x41 - x43;
   const double x45 = x22*(what1*what1) + x23 + x24*x33 + x35*x44;
   const double x46 = -fmin(fmax(x45, -tau_max2), tau_max2);
   const double x47 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x11*q1dot*q1dot - x14 - x46 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x48 = plant_l1*sin_q1;
   const double x49 = ctrl_g*sin_qhat1;
   const double x50 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x24 + 2*x34;
   const double x51 = ctrl_d1*ctrl_m1*x49 - 2*what1*what2*x22 + x20*x49 + x22*(what2*what2) + x23 + x33*x35 + x44*x50;
   const double x52 = -fmin(fmax(x51, -tau_max1), tau_max1);
   const double x53 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x48)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x48 - x14 - x52 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   const double x54 = -q1 - x38;
   const double x55 = x35*x35;
   const double x56 = x24*x50;
   const double x57 = 1.0/(-x55 + x56);
   const double x58 = kp1*x55;
   const double x59 = x45 + x46;
   const double x60 = x51 + x52;
   const double x61 = x57*(alpha1*what1*x55 + kd1*ref_amp1*ref_freq1*trig1*x24*x50 + kd1*what1*x55 - kd1*what1*x56 - kd1*x37*x55 + kp1*qhat1*x55 - kp1*qhat1*x56 + kp1*ref_amp1*trig0*x24*x50 + kp1*ref_offset1*x24*x50 + ref_amp1*trig0*x40*x55 - ref_offset1*x58 - x24*x60 + x35*x59 - x39*x58 - x41*x56 - x42*x56 + x55*z1 - x56*z1);
   const double x62 = -q2 - x27;
   const double x63 = kp2*x55;
   const double x64 = x57*(alpha2*what2*x55 + kd2*ref_amp2*ref_freq2*trig3*x24*x50 + kd2*what2*x55 - kd2*what2*x56 - kd2*x26*x55 + kp2*qhat2*x55 - kp2*qhat2*x56 + kp2*ref_amp2*trig2*x24*x50 + kp2*ref_offset2*x24*x50 + ref_amp2*trig2*x29*x55 - ref_offset2*x63 - x28*x63 - x30*x56 - x31*x56 + x35*x60 - x50*x59 + x55*z2 - x56*z2);
   out[l] = q1dot;
   out[EXO_LANES + l] = x4*x53 + x47*x5;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x47*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x53;
   out[4*EXO_LANES + l] = -2*theta1*x54 - x36;
   out[5*EXO_LANES + l] = hgo_uses_tauhat*x43 - x54*theta1*theta1 + x61;
   out[6*EXO_LANES + l] = -2*theta2*x62 - x25;
   out[7*EXO_LANES + l] = hgo_uses_tauhat*x32 - x62*theta2*theta2 + x64;
   out[8*EXO_LANES + l] = -alpha1*x43 - alpha1*x61;
   out[9*EXO_LANES + l] = -alpha2*x32 - alpha2*x64;
   }
}

/* state derivative, then the recorded outputs, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   state[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   out[22]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_recordx_hgo_do_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double hgo_uses_tauhat = p[50*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double theta1 = p[24*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double theta2 = p[25*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double qhat1 = state[4*EXO_LANES + l];
   const double what1 = state[5*EXO_LANES + l];
   const double qhat2 = state[6*EXO_LANES + l];
   const double what2 = state[7*EXO_LANES + l];
   const double z1 = state[8*EXO_LANES + l];
   const double z2 = state[9*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double sin_qhat1 = trig[8*EXO_LANES + l];
   const double cos_qhat1 = trig[9*EXO_LANES + l];
   const double sin_qhat2 = trig[10*EXO_LANES + l];
   const double cos_qhat2 = trig[11*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = tau_load2 - x16*x17 - x18*x19;
   const double x21 = ctrl_l1*ctrl_m2;
   const double x22 = ctrl_d2*x21;
   const double x23 = sin_qhat2*x22;
   const double x24 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x25 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x26 = -what2;
   const double x27 = ref_amp2*ref_freq2*trig3;
   const double x28 = -qhat2;
   const double x29 = ref_amp2*trig2;
   const double x30 = ref_offset2 + x29;
   const double x31 = ref_freq2*ref_freq2;
   const double x32 = x29*x31;
   const double x33 = alpha2*what2;
   const double x34 = x33 + z2;
   const double x35 = -kd2*(-x26 - x27) - kp2*(-x28 - x30) - x32 - x34;
   const double x36 = cos_qhat2*x22;
   const double x37 = x25 + x36;
   const double x38 = -what1;
   const double x39 = ref_amp1*ref_freq1*trig1;
   const double x40 = -qhat1;
   const double x41 = ref_amp1*trig0;
   const double x42 = ref_offset1 + x41;
   const double x43 = ref_freq1*ref_freq1;
   const double x44 = x41*x43;
   const double x45 = alpha1*what1;
   const double x46 = x45 + z1;
   const double x47 = -kd1*(-x38 - x39) - kp1*(-x40 - x42) - x44 - x46;
   const double x48 = x23*(what1*what1) + x24 + x25*x35 + x37*x47;
   const double x49 = fmin(fmax(x48, -tau_max2), tau_max2);
   const double x50 = -x49;
   const double x51 = x10*(-friction_b2*q2dot + on*x20 - x11*q1dot*q1dot - x14 - x50 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x52 = plant_l1*sin_q1;
   const double x53 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x52);
   const double x54 = ctrl_g*sin_qhat1;
   const double x55 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x25 + 2*x36;
   const double x56 = ctrl_d1*ctrl_m1*x54 - 2*what1*what2*x23 + x21*x54 + x23*(what2*what2) + x24 + x35*x37 + x47*x55;
   const double x57 = fmin(fmax(x56, -tau_max1), tau_max1);
   const double x58 = -x57;
   const double x59 = x10*(-friction_b1*q1dot + on*x53 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x52 - x14 - x58 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   const double x60 = -q1 - x40;
   const double x61 = x37*x37;
   const double x62 = x25*x55;
   const double x63 = 1.0/(-x61 + x62);
   const double x64 = kp1*x61;
   const double x65 = x48 + x50;
   const double x66 = x56 + x58;
   const double x67 = x63*(alpha1*what1*x61 + kd1*ref_amp1*ref_freq1*trig1*x25*x55 + kd1*what1*x61 - kd1*what1*x62 - kd1*x39*x61 + kp1*qhat1*x61 - kp1*qhat1*x62 + kp1*ref_amp1*trig0*x25*x55 + kp1*ref_offset1*x25*x55 + ref_amp1*trig0*x43*x61 - ref_offset1*x64 - x25*x66 + x37*x65 - x41*x64 - x44*x62 - x45*x62 + x61*z1 - x62*z1);
   const double x68 = -q2 - x28;
   const double x69 = kp2*x61;
   const double x70 = x63*(alpha2*what2*x61 + kd2*ref_amp2*ref_freq2*trig3*x25*x55 + kd2*what2*x61 - kd2*what2*x62 - kd2*x27*x61 + kp2*qhat2*x61 - kp2*qhat2*x62 + kp2*ref_amp2*trig2*x25*x55 + kp2*ref_offset2*x25*x55 + ref_amp2*trig2*x31*x61 - ref_offset2*x69 - x29*x69 - x32*x62 - x33*x62 + x37*x66 - x55*x65 + x61*z2 - x62*z2);
   out[l] = q1dot;
   out[EXO_LANES + l] = x4*x59 + x5*x51;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x5*x59 + x51*(plant_I1 + 2*x1 + x4 + x6 + x8);
   out[4*EXO_LANES + l] = -2*theta1*x60 - x38;
   out[5*EXO_LANES + l] = hgo_uses_tauhat*x46 - x60*theta1*theta1 + x67;
   out[6*EXO_LANES + l] = -2*theta2*x68 - x26;
   out[7*EXO_LANES + l] = hgo_uses_tauhat*x34 - x68*theta2*theta2 + x70;
   out[8*EXO_LANES + l] = -alpha1*x46 - alpha1*x67;
   out[9*EXO_LANES + l] = -alpha2*x34 - alpha2*x70;
   out[10*EXO_LANES + l] = x57;
   out[11*EXO_LANES + l] = x49;
   out[12*EXO_LANES + l] = on*x53;
   out[13*EXO_LANES + l] = on*x20;
   out[14*EXO_LANES + l] = x46;
   out[15*EXO_LANES + l] = x34;
   out[16*EXO_LANES + l] = x34*x37 + x46*x55;
   out[17*EXO_LANES + l] = x25*x34 + x37*x46;
   out[18*EXO_LANES + l] = x42;
   out[19*EXO_LANES + l] = x39;
   out[20*EXO_LANES + l] = x30;
   out[21*EXO_LANES + l] = x27;
   }
}

/* closed-loop state derivative, with plant friction and actuator limit, beyond the paper: momentum DO, full state
 *   state[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   out[6]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2
 */
void exo_lanes_rhsx_do_full_state_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double xi1 = state[4*EXO_LANES + l];
   const double xi2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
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
   const double x11 = sin_q2*(q1dot*q1dot);
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = ctrl_d2*ctrl_g*ctrl_m2*x12;
   const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x24 = cos_q2*x21;
   const double x25 = -x23 - x24;
   const double x26 = alpha2*(q1dot*x25 + q2dot*x23 - xi2);
   const double x27 = ref_amp2*trig2;
   const double x28 = -kd2*(q2dot - ref_amp2*ref_freq2*trig3) - kp2*(q2 - ref_offset2 - x27) - x27*ref_freq2*ref_freq2;
   const double x29 = ref_amp1*trig0;
   const double x30 = -kd1*(q1dot - ref_amp1*ref_freq1*trig1) - kp1*(q1 - ref_offset1 - x29) - x29*ref_freq1*ref_freq1;
   const double x31 = fmin(fmax(x11*x21 - x22 + x23*x28 + x25*x30 - x26, -tau_max2), tau_max2);
   const double x32 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x0*x11 + x14 + x31 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x33 = plant_l1*sin_q1;
   const double x34 = sin_q2*(q2dot*q2dot);
   const double x35 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23 + 2*x24;
   const double x36 = sin_q2*x21;
   const double x37 = ctrl_g*sin_q1;
   const double x38 = -alpha1*(q1dot*x35 + q2dot*x25 - xi1) + ctrl_d1*ctrl_m1*x37 + x20*x37 + x22;
   const double x39 = -fmin(fmax(-2*q1dot*q2dot*x36 + x21*x34 + x25*x28 + x30*x35 + x38, -tau_max1), tau_max1);
   const double x40 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x33)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x34 - x13*x33 - x14 - x39 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   out[l] = q1dot;
   out[EXO_LANES + l] = x32*x5 + x4*x40;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x32*(plant_I1 + 2*x1 + x4 + x6 + x8) + x40*x5;
   out[4*EXO_LANES + l] = -x38 - x39;
   out[5*EXO_LANES + l] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x36) + x22 + x26 + x31;
   }
}

/* state derivative, then the recorded outputs, with plant friction and actuator limit, beyond the paper: momentum DO, full state
 *   state[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   out[18]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_recordx_do_full_state_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double xi1 = state[4*EXO_LANES + l];
   const double xi2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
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
   const double x10 = cos_q2*cos_q2;
   const double x11 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 - x10*x9 + x3*x6 + x9);
   const double x12 = sin_q2*(q1dot*q1dot);
   const double x13 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x14 = plant_g*plant_m2;
   const double x15 = plant_d2*x13*x14;
   const double x16 = 1.0/friction_eps;
   const double x17 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x18 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x19 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x20 = plant_l2*x13;
   const double x21 = on*(tau_load2 - x17*x18 - x19*x20);
   const double x22 = ctrl_l1*ctrl_m2;
   const double x23 = ctrl_d2*x22;
   const double x24 = ctrl_d2*ctrl_g*ctrl_m2*x13;
   const double x25 = ctrl_d2*ctrl_d2;
   const double x26 = ctrl_m2*x25;
   const double x27 = ctrl_I2 + x26;
   const double x28 = cos_q2*x23;
   const double x29 = x27 + x28;
   const double x30 = -x29;
   const double x31 = alpha2*(q1dot*x30 + q2dot*x27 - xi2);
   const double x32 = ref_amp2*trig2;
   const double x33 = ref_amp2*ref_freq2*trig3;
   const double x34 = ref_offset2 + x32;
   const double x35 = -kd2*(q2dot - x33) - kp2*(q2 - x34) - x32*ref_freq2*ref_freq2;
   const double x36 = ref_amp1*trig0;
   const double x37 = ref_amp1*ref_freq1*trig1;
   const double x38 = ref_offset1 + x36;
   const double x39 = -kd1*(q1dot - x37) - kp1*(q1 - x38) - x36*ref_freq1*ref_freq1;
   const double x40 = fmin(fmax(x12*x23 - x24 + x27*x35 + x30*x39 - x31, -tau_max2), tau_max2);
   const double x41 = x11*(-friction_b2*q2dot - x0*x12 + x15 + x21 + x40 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x16)
   )));
   const double x42 = plant_l1*sin_q1;
   const double x43 = sin_q2*(q2dot*q2dot);
   const double x44 = tau_load1 + x17*(cos_q1*plant_l1 + x18) + x19*(x20 + x42);
   const double x45 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x46 = ctrl_l1*ctrl_l1;
   const double x47 = ctrl_m2*x46;
   const double x48 = ctrl_I1 + x27 + 2*x28 + x45 + x47;
   const double x49 = sin_q2*x23;
   const double x50 = alpha1*(q1dot*x48 + q2dot*x30 - xi1);
   const double x51 = ctrl_g*sin_q1;
   const double x52 = ctrl_d1*ctrl_m1*x51 + x22*x51 + x24 - x50;
   const double x53 = fmin(fmax(-2*q1dot*q2dot*x49 + x23*x43 + x30*x35 + x39*x48 + x52, -tau_max1), tau_max1);
   const double x54 = -x53;
   const double x55 = x11*(-friction_b1*q1dot + on*x44 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x43 - x14*x42 - x15 - x54 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x16)
   )));
   const double x56 = x25*x46*(ctrl_m2*ctrl_m2);
   const double x57 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x26 + ctrl_I2*x45 + ctrl_I2*x47 - x10*x56 + x26*x45 + x56);
   const double x58 = x31*x57;
   const double x59 = x50*x57;
   out[l] = q1dot;
   out[EXO_LANES + l] = x4*x55 + x41*x5;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x41*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x55;
   out[4*EXO_LANES + l] = -x52 - x54;
   out[5*EXO_LANES + l] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x49) + x24 + x31 + x40;
   out[6*EXO_LANES + l] = x53;
   out[7*EXO_LANES + l] = x40;
   out[8*EXO_LANES + l] = on*x44;
   out[9*EXO_LANES + l] = x21;
   out[10*EXO_LANES + l] = x27*x59 + x29*x58;
   out[11*EXO_LANES + l] = x29*x59 + x48*x58;
   out[12*EXO_LANES + l] = x50;
   out[13*EXO_LANES + l] = x31;
   out[14*EXO_LANES + l] = x38;
   out[15*EXO_LANES + l] = x37;
   out[16*EXO_LANES + l] = x34;
   out[17*EXO_LANES + l] = x33;
   }
}

/* closed-loop state derivative, with plant friction and actuator limit, beyond the paper: momentum DO, full state
 *   state[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   out[6]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2
 */
void exo_lanes_rhsx_do_full_state_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double xi1 = state[4*EXO_LANES + l];
   const double xi2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*(q1dot*q1dot);
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = ctrl_d2*ctrl_g*ctrl_m2*x12;
   const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x24 = cos_q2*x21;
   const double x25 = x23 + x24;
   const double x26 = alpha2*(q1dot*x25 + q2dot*x23 - xi2);
   const double x27 = ref_amp2*trig2;
   const double x28 = -kd2*(q2dot - ref_amp2*ref_freq2*trig3) - kp2*(q2 - ref_offset2 - x27) - x27*ref_freq2*ref_freq2;
   const double x29 = ref_amp1*trig0;
   const double x30 = -kd1*(q1dot - ref_amp1*ref_freq1*trig1) - kp1*(q1 - ref_offset1 - x29) - x29*ref_freq1*ref_freq1;
   const double x31 = fmin(fmax(x11*x21 + x22 + x23*x28 + x25*x30 - x26, -tau_max2), tau_max2);
   const double x32 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x0*x11 - x14 + x31 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x33 = plant_l1*sin_q1;
   const double x34 = sin_q2*(q2dot*q2dot);
   const double x35 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23 + 2*x24;
   const double x36 = sin_q2*x21;
   const double x37 = ctrl_g*sin_q1;
   const double x38 = -alpha1*(q1dot*x35 + q2dot*x25 - xi1) + ctrl_d1*ctrl_m1*x37 + x20*x37 + x22;
   const double x39 = -fmin(fmax(-2*q1dot*q2dot*x36 + x21*x34 + x25*x28 + x30*x35 + x38, -tau_max1), tau_max1);
   const double x40 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x33)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x34 - x13*x33 - x14 - x39 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   out[l] = q1dot;
   out[EXO_LANES + l] = x32*x5 + x4*x40;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x32*(plant_I1 + 2*x1 + x4 + x6 + x8) + x40*x5;
   out[4*EXO_LANES + l] = -x38 - x39;
   out[5*EXO_LANES + l] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x36) - x22 + x26 + x31;
   }
}

/* state derivative, then the recorded outputs, with plant friction and actuator limit, beyond the paper: momentum DO, full state
 *   state[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   out[18]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_recordx_do_full_state_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double xi1 = state[4*EXO_LANES + l];
   const double xi2 = state[5*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = cos_q2*cos_q2;
   const double x11 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 - x10*x9 + x3*x6 + x9);
   const double x12 = sin_q2*(q1dot*q1dot);
   const double x13 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x14 = plant_g*plant_m2;
   const double x15 = plant_d2*x13*x14;
   const double x16 = 1.0/friction_eps;
   const double x17 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x18 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x19 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x20 = plant_l2*x13;
   const double x21 = tau_load2 - x17*x18 - x19*x20;
   const double x22 = ctrl_l1*ctrl_m2;
   const double x23 = ctrl_d2*x22;
   const double x24 = ctrl_d2*ctrl_g*ctrl_m2*x13;
   const double x25 = ctrl_d2*ctrl_d2;
   const double x26 = ctrl_m2*x25;
   const double x27 = ctrl_I2 + x26;
   const double x28 = cos_q2*x23;
   const double x29 = x27 + x28;
   const double x30 = alpha2*(q1dot*x29 + q2dot*x27 - xi2);
   const double x31 = ref_amp2*trig2;
   const double x32 = ref_amp2*ref_freq2*trig3;
   const double x33 = ref_offset2 + x31;
   const double x34 = -kd2*(q2dot - x32) - kp2*(q2 - x33) - x31*ref_freq2*ref_freq2;
   const double x35 = ref_amp1*trig0;
   const double x36 = ref_amp1*ref_freq1*trig1;
   const double x37 = ref_offset1 + x35;
   const double x38 = -kd1*(q1dot - x36) - kp1*(q1 - x37) - x35*ref_freq1*ref_freq1;
   const double x39 = fmin(fmax(x12*x23 + x24 + x27*x34 + x29*x38 - x30, -tau_max2), tau_max2);
   const double x40 = x11*(-friction_b2*q2dot + on*x21 - x0*x12 - x15 + x39 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x16)
   )));
   const double x41 = plant_l1*sin_q1;
   const double x42 = sin_q2*(q2dot*q2dot);
   const double x43 = tau_load1 + x17*(cos_q1*plant_l1 + x18) + x19*(x20 + x41);
   const double x44 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x45 = ctrl_l1*ctrl_l1;
   const double x46 = ctrl_m2*x45;
   const double x47 = ctrl_I1 + x27 + 2*x28 + x44 + x46;
   const double x48 = sin_q2*x23;
   const double x49 = alpha1*(q1dot*x47 + q2dot*x29 - xi1);
   const double x50 = ctrl_g*sin_q1;
   const double x51 = ctrl_d1*ctrl_m1*x50 + x22*x50 + x24 - x49;
   const double x52 = fmin(fmax(-2*q1dot*q2dot*x48 + x23*x42 + x29*x34 + x38*x47 + x51, -tau_max1), tau_max1);
   const double x53 = -x52;
   const double x54 = x11*(-friction_b1*q1dot + on*x43 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x42 - x14*x41 - x15 - x53 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x16)
   )));
   const double x55 = -x29;
   const double x56 = x25*x45*(ctrl_m2*ctrl_m2);
   const double x57 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x26 + ctrl_I2*x44 + ctrl_I2*x46 - x10*x56 + x26*x44 + x56);
   const double x58 = x30*x57;
   const double x59 = x49*x57;
   out[l] = q1dot;
   out[EXO_LANES + l] = x4*x54 + x40*x5;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x40*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x54;
   out[4*EXO_LANES + l] = -x51 - x53;
   out[5*EXO_LANES + l] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x48) - x24 + x30 + x39;
   out[6*EXO_LANES + l] = x52;
   out[7*EXO_LANES + l] = x39;
   out[8*EXO_LANES + l] = on*x43;
   out[9*EXO_LANES + l] = on*x21;
   out[10*EXO_LANES + l] = x27*x59 + x55*x58;
   out[11*EXO_LANES + l] = x47*x58 + x55*x59;
   out[12*EXO_LANES + l] = x49;
   out[13*EXO_LANES + l] = x30;
   out[14*EXO_LANES + l] = x37;
   out[15*EXO_LANES + l] = x36;
   out[16*EXO_LANES + l] = x33;
   out[17*EXO_LANES + l] = x32;
   }
}

/* closed-loop state derivative, with plant friction and actuator limit, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   state[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   out[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2
 */
void exo_lanes_rhsx_hgo_do_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double hgo_uses_tauhat = p[50*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double theta1 = p[24*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double theta2 = p[25*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double qhat1 = state[4*EXO_LANES + l];
   const double what1 = state[5*EXO_LANES + l];
   const double qhat2 = state[6*EXO_LANES + l];
   const double what2 = state[7*EXO_LANES + l];
   const double xi1 = state[8*EXO_LANES + l];
   const double xi2 = state[9*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double sin_qhat1 = trig[8*EXO_LANES + l];
   const double cos_qhat1 = trig[9*EXO_LANES + l];
   const double sin_qhat2 = trig[10*EXO_LANES + l];
   const double cos_qhat2 = trig[11*EXO_LANES + l];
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
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = what1*what1;
   const double x21 = ctrl_l1*ctrl_m2;
   const double x22 = ctrl_d2*x21;
   const double x23 = sin_qhat2*x22;
   const double x24 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x25 = ctrl_d2*ctrl_d2;
   const double x26 = ctrl_m2*x25;
   const double x27 = ctrl_I2 + x26;
   const double x28 = what2*x27;
   const double x29 = cos_qhat2*x22;
   const double x30 = x27 + x29;
   const double x31 = -x30;
   const double x32 = what1*x31 + x28 - xi2;
   const double x33 = alpha2*x32;
   const double x34 = ref_amp2*trig2;
   const double x35 = x34*(ref_freq2*ref_freq2);
   const double x36 = -what2;
   const double x37 = ref_amp2*ref_freq2*trig3;
   const double x38 = -qhat2;
   const double x39 = -kd2*(-x36 - x37) - kp2*(-ref_offset2 - x34 - x38) - x35;
   const double x40 = ref_freq1*ref_freq1;
   const double x41 = ref_amp1*trig0;
   const double x42 = x40*x41;
   const double x43 = -what1;
   const double x44 = ref_amp1*ref_freq1*trig1;
   const double x45 = -qhat1;
   const double x46 = -kd1*(-x43 - x44) - kp1*(-ref_offset1 - x41 - x45) - x42;
   const double x47 = fmin(fmax(x20*x23 - x24 + x27*x39 + x31*x46 - x33, -tau_max2), tau_max2);
   const double x48 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x11*q1dot*q1dot + x14 + x47 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x49 = plant_l1*sin_q1;
   const double x50 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x51 = ctrl_l1*ctrl_l1;
   const double x52 = ctrl_m2*x51;
   const double x53 = ctrl_I1 + x27 + 2*x29 + x50 + x52;
   const double x54 = what1*x53;
   const double x55 = alpha1*(what2*x31 + x54 - xi1);
   const double x56 = ctrl_g*sin_qhat1;
   const double x57 = ctrl_d1*ctrl_m1*x56 + x21*x56 + x24 - x55;
   const double x58 = -2*what1*what2*x23 + x23*(what2*what2) + x31*x39 + x46*x53;
   const double x59 = -fmin(fmax(x57 + x58, -tau_max1), tau_max1);
   const double x60 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x49)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x49 - x14 - x59 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   const double x61 = -q1 - x45;
   const double x62 = x25*x51*(ctrl_m2*ctrl_m2);
   const double x63 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x26 + ctrl_I2*x50 + ctrl_I2*x52 + x26*x50 + x62 - x62*cos_qhat2*cos_qhat2);
   const double x64 = x30*x63;
   const double x65 = x27*x55;
   const double x66 = x31*x31;
   const double x67 = x27*x53;
   const double x68 = 1.0/(-x66 + x67);
   const double x69 = kp1*x66;
   const double x70 = x24 + x33 + x47;
   const double x71 = ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*x20 + x27*x39 + x31*x46 - x70;
   const double x72 = x57 + x59;
   const double x73 = x58 + x72;
   const double x74 = -q2 - x38;
   const double x75 = x33*x53;
   const double x76 = kd2*x66;
   const double x77 = kp2*x66;
   const double x78 = kp2*x67;
   out[l] = q1dot;
   out[EXO_LANES + l] = x4*x60 + x48*x5;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x48*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x60;
   out[4*EXO_LANES + l] = -2*theta1*x61 - x43;
   out[5*EXO_LANES + l] = hgo_uses_tauhat*(x33*x64 + x63*x65) - x61*theta1*theta1 + x68*(alpha2*x31*x32 + kd1*ref_amp1*ref_freq1*trig1*x27*x53 + kd1*what1*x66 - kd1*x27*x54 - kd1*x44*x66 + kp1*qhat1*x66 - kp1*qhat1*x67 + kp1*ref_amp1*trig0*x27*x53 + kp1*ref_offset1*x27*x53 + ref_amp1*trig0*x40*x66 - ref_offset1*x69 - x27*x73 + x31*x71 - x41*x69 - x42*x67 - x65);
   out[6*EXO_LANES + l] = -2*theta2*x74 - x36;
   out[7*EXO_LANES + l] = hgo_uses_tauhat*(x55*x64 + x63*x75) + x68*(-kd2*x28*x53 + kd2*x37*x67 + qhat2*x77 - qhat2*x78 - ref_offset2*x77 + ref_offset2*x78 + what2*x76 + x31*x55 + x31*x73 - x34*x77 + x34*x78 + x35*x66 - x35*x67 - x37*x76 - x53*x71 - x75) - x74*theta2*theta2;
   out[8*EXO_LANES + l] = -x72;
   out[9*EXO_LANES + l] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x23) + x70;
   }
}

/* state derivative, then the recorded outputs, with plant friction and actuator limit, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   state[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   out[22]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_recordx_hgo_do_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double hgo_uses_tauhat = p[50*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double theta1 = p[24*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double theta2 = p[25*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double qhat1 = state[4*EXO_LANES + l];
   const double what1 = state[5*EXO_LANES + l];
   const double qhat2 = state[6*EXO_LANES + l];
   const double what2 = state[7*EXO_LANES + l];
   const double xi1 = state[8*EXO_LANES + l];
   const double xi2 = state[9*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double sin_qhat1 = trig[8*EXO_LANES + l];
   const double cos_qhat1 = trig[9*EXO_LANES + l];
   const double sin_qhat2 = trig[10*EXO_LANES + l];
   const double cos_qhat2 = trig[11*EXO_LANES + l];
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
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = on*(tau_load2 - x16*x17 - x18*x19);
   const double x21 = what1*what1;
   const double x22 = ctrl_l1*ctrl_m2;
   const double x23 = ctrl_d2*x22;
   const double x24 = sin_qhat2*x23;
   const double x25 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x26 = ctrl_d2*ctrl_d2;
   const double x27 = ctrl_m2*x26;
   const double x28 = ctrl_I2 + x27;
   const double x29 = what2*x28;
   const double x30 = cos_qhat2*x23;
   const double x31 = x28 + x30;
   const double x32 = -x31;
   const double x33 = what1*x32 + x29 - xi2;
   const double x34 = alpha2*x33;
   const double x35 = ref_amp2*trig2;
   const double x36 = x35*(ref_freq2*ref_freq2);
   const double x37 = -what2;
   const double x38 = ref_amp2*ref_freq2*trig3;
   const double x39 = -qhat2;
   const double x40 = ref_offset2 + x35;
   const double x41 = -kd2*(-x37 - x38) - kp2*(-x39 - x40) - x36;
   const double x42 = ref_freq1*ref_freq1;
   const double x43 = ref_amp1*trig0;
   const double x44 = x42*x43;
   const double x45 = -what1;
   const double x46 = ref_amp1*ref_freq1*trig1;
   const double x47 = -qhat1;
   const double x48 = ref_offset1 + x43;
   const double x49 = -kd1*(-x45 - x46) - kp1*(-x47 - x48) - x44;
   const double x50 = fmin(fmax(x21*x24 - x25 + x28*x41 + x32*x49 - x34, -tau_max2), tau_max2);
   const double x51 = x10*(-friction_b2*q2dot - x11*q1dot*q1dot + x14 + x20 + x50 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x52 = plant_l1*sin_q1;
   const double x53 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x52);
   const double x54 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x55 = ctrl_l1*ctrl_l1;
   const double x56 = ctrl_m2*x55;
   const double x57 = ctrl_I1 + x28 + 2*x30 + x54 + x56;
   const double x58 = what1*x57;
   const double x59 = alpha1*(what2*x32 + x58 - xi1);
   const double x60 = ctrl_g*sin_qhat1;
   const double x61 = ctrl_d1*ctrl_m1*x60 + x22*x60 + x25 - x59;
   const double x62 = -2*what1*what2*x24 + x24*(what2*what2) + x32*x41 + x49*x57;
   const double x63 = fmin(fmax(x61 + x62, -tau_max1), tau_max1);
   const double x64 = -x63;
   const double x65 = x10*(-friction_b1*q1dot + on*x53 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x52 - x14 - x64 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   const double x66 = -q1 - x47;
   const double x67 = x26*x55*(ctrl_m2*ctrl_m2);
   const double x68 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x27 + ctrl_I2*x54 + ctrl_I2*x56 + x27*x54 + x67 - x67*cos_qhat2*cos_qhat2);
   const double x69 = x31*x68;
   const double x70 = x28*x59;
   const double x71 = x34*x69 + x68*x70;
   const double x72 = x32*x32;
   const double x73 = x28*x57;
   const double x74 = 1.0/(-x72 + x73);
   const double x75 = kp1*x72;
   const double x76 = x25 + x34 + x50;
   const double x77 = ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*x21 + x28*x41 + x32*x49 - x76;
   const double x78 = x61 + x64;
   const double x79 = x62 + x78;
   const double x80 = -q2 - x39;
   const double x81 = x34*x57;
   const double x82 = x59*x69 + x68*x81;
   const double x83 = kd2*x72;
   const double x84 = kp2*x72;
   const double x85 = kp2*x73;
   out[l] = q1dot;
   out[EXO_LANES + l] = x4*x65 + x5*x51;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x5*x65 + x51*(plant_I1 + 2*x1 + x4 + x6 + x8);
   out[4*EXO_LANES + l] = -2*theta1*x66 - x45;
   out[5*EXO_LANES + l] = hgo_uses_tauhat*x71 - x66*theta1*theta1 + x74*(alpha2*x32*x33 + kd1*ref_amp1*ref_freq1*trig1*x28*x57 + kd1*what1*x72 - kd1*x28*x58 - kd1*x46*x72 + kp1*qhat1*x72 - kp1*qhat1*x73 + kp1*ref_amp1*trig0*x28*x57 + kp1*ref_offset1*x28*x57 + ref_amp1*trig0*x42*x72 - ref_offset1*x75 - x28*x79 + x32*x77 - x43*x75 - x44*x73 - x70);
   out[6*EXO_LANES + l] = -2*theta2*x80 - x37;
   out[7*EXO_LANES + l] = hgo_uses_tauhat*x82 + x74*(-kd2*x29*x57 + kd2*x38*x73 + qhat2*x84 - qhat2*x85 - ref_offset2*x84 + ref_offset2*x85 + what2*x83 + x32*x59 + x32*x79 - x35*x84 + x35*x85 + x36*x72 - x36*x73 - x38*x83 - x57*x77 - x81) - x80*theta2*theta2;
   out[8*EXO_LANES + l] = -x78;
   out[9*EXO_LANES + l] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x24) + x76;
   out[10*EXO_LANES + l] = x63;
   out[11*EXO_LANES + l] = x50;
   out[12*EXO_LANES + l] = on*x53;
   out[13*EXO_LANES + l] = x20;
   out[14*EXO_LANES + l] = x71;
   out[15*EXO_LANES + l] = x82;
   out[16*EXO_LANES + l] = x59;
   out[17*EXO_LANES + l] = x34;
   out[18*EXO_LANES + l] = x48;
   out[19*EXO_LANES + l] = x46;
   out[20*EXO_LANES + l] = x40;
   out[21*EXO_LANES + l] = x38;
   }
}

/* closed-loop state derivative, with plant friction and actuator limit, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   state[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   out[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2
 */
void exo_lanes_rhsx_hgo_do_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double hgo_uses_tauhat = p[50*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double theta1 = p[24*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double theta2 = p[25*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double qhat1 = state[4*EXO_LANES + l];
   const double what1 = state[5*EXO_LANES + l];
   const double qhat2 = state[6*EXO_LANES + l];
   const double what2 = state[7*EXO_LANES + l];
   const double xi1 = state[8*EXO_LANES + l];
   const double xi2 = state[9*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double sin_qhat1 = trig[8*EXO_LANES + l];
   const double cos_qhat1 = trig[9*EXO_LANES + l];
   const double sin_qhat2 = trig[10*EXO_LANES + l];
   const double cos_qhat2 = trig[11*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = sin_qhat2*x21;
   const double x23 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x24 = ctrl_d2*ctrl_d2;
   const double x25 = ctrl_m2*x24;
   const double x26 = ctrl_I2 + x25;
   const double x27 = what2*x26;
   const double x28 = cos_qhat2*x21;
   const double x29 = x26 + x28;
   const double x30 = what1*x29 + x27 - xi2;
   const double x31 = alpha2*x30;
   const double x32 = ref_amp2*trig2;
   const double x33 = x32*(ref_freq2*ref_freq2);
   const double x34 = -what2;
   const double x35 = ref_amp2*ref_freq2*trig3;
   const double x36 = -qhat2;
   const double x37 = -kd2*(-x34 - x35) - kp2*(-ref_offset2 - x32 - x36) - x33;
   const double x38 = ref_freq1*ref_freq1;
   const double x39 = ref_amp1*trig0;
   const double x40 = x38*x39;
   const double x41 = -what1;
   const double x42 = ref_amp1*ref_freq1*trig1;
   const double x43 = -qhat1;
   const double x44 = -kd1*(-x41 - x42) - kp1*(-ref_offset1 - x39 - x43) - x40;
   const double x45 = x22*(what1*what1) + x23 + x26*x37 + x29*x44 - x31;
   const double x46 = fmin(fmax(x45, -tau_max2), tau_max2);
   const double x47 = -x46;
   const double x48 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x11*q1dot*q1dot - x14 - x47 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x49 = plant_l1*sin_q1;
   const double x50 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x51 = ctrl_l1*ctrl_l1;
   const double x52 = ctrl_m2*x51;
   const double x53 = ctrl_I1 + x26 + 2*x28 + x50 + x52;
   const double x54 = what1*x53;
   const double x55 = alpha1*(what2*x29 + x54 - xi1);
   const double x56 = ctrl_g*sin_qhat1;
   const double x57 = ctrl_d1*ctrl_m1*x56 + x20*x56 + x23 - x55;
   const double x58 = -2*what1*what2*x22 + x22*(what2*what2) + x29*x37 + x44*x53;
   const double x59 = -fmin(fmax(x57 + x58, -tau_max1), tau_max1);
   const double x60 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x49)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x49 - x14 - x59 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   const double x61 = -q1 - x43;
   const double x62 = x24*x51*(ctrl_m2*ctrl_m2);
   const double x63 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x25 + ctrl_I2*x50 + ctrl_I2*x52 + x25*x50 + x62 - x62*cos_qhat2*cos_qhat2);
   const double x64 = -x29*x63;
   const double x65 = x26*x55;
   const double x66 = x29*x29;
   const double x67 = x26*x53;
   const double x68 = 1.0/(-x66 + x67);
   const double x69 = kp1*x66;
   const double x70 = x45 + x47;
   const double x71 = x57 + x59;
   const double x72 = x58 + x71;
   const double x73 = -q2 - x36;
   const double x74 = x31*x53;
   const double x75 = kd2*x66;
   const double x76 = kp2*x66;
   const double x77 = kp2*x67;
   out[l] = q1dot;
   out[EXO_LANES + l] = x4*x60 + x48*x5;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x48*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x60;
   out[4*EXO_LANES + l] = -2*theta1*x61 - x41;
   out[5*EXO_LANES + l] = hgo_uses_tauhat*(x31*x64 + x63*x65) - x61*theta1*theta1 + x68*(alpha2*x29*x30 + kd1*ref_amp1*ref_freq1*trig1*x26*x53 + kd1*what1*x66 - kd1*x26*x54 - kd1*x42*x66 + kp1*qhat1*x66 - kp1*qhat1*x67 + kp1*ref_amp1*trig0*x26*x53 + kp1*ref_offset1*x26*x53 + ref_amp1*trig0*x38*x66 - ref_offset1*x69 - x26*x72 + x29*x70 - x39*x69 - x40*x67 - x65);
   out[6*EXO_LANES + l] = -2*theta2*x73 - x34;
   out[7*EXO_LANES + l] = hgo_uses_tauhat*(x55*x64 + x63*x74) + x68*(-kd2*x27*x53 + kd2*x35*x67 + qhat2*x76 - qhat2*x77 - ref_offset2*x76 + ref_offset2*x77 + what2*x75 + x29*x55 + x29*x72 - x32*x76 + x32*x77 + x33*x66 - x33*x67 - x35*x75 - x53*x70 - x74) - x73*theta2*theta2;
   out[8*EXO_LANES + l] = -x71;
   out[9*EXO_LANES + l] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x22) - x23 + x31 + x46;
   }
}

/* state derivative, then the recorded outputs, with plant friction and actuator limit, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   state[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   out[22]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2, tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo_lanes_recordx_hgo_do_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict out)
{
   (void)t;
EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
   const double plant_m1 = p[0*EXO_LANES + l];
   const double plant_l1 = p[2*EXO_LANES + l];
   const double plant_d1 = p[4*EXO_LANES + l];
   const double plant_I1 = p[6*EXO_LANES + l];
   const double plant_m2 = p[1*EXO_LANES + l];
   const double plant_l2 = p[3*EXO_LANES + l];
   const double plant_d2 = p[5*EXO_LANES + l];
   const double plant_I2 = p[7*EXO_LANES + l];
   const double plant_g = p[8*EXO_LANES + l];
   const double ctrl_m1 = p[9*EXO_LANES + l];
   const double ctrl_l1 = p[11*EXO_LANES + l];
   const double ctrl_d1 = p[13*EXO_LANES + l];
   const double ctrl_I1 = p[15*EXO_LANES + l];
   const double ctrl_m2 = p[10*EXO_LANES + l];
   const double ctrl_d2 = p[14*EXO_LANES + l];
   const double ctrl_I2 = p[16*EXO_LANES + l];
   const double ctrl_g = p[17*EXO_LANES + l];
   const double hgo_uses_tauhat = p[50*EXO_LANES + l];
   const double friction_eps = p[47*EXO_LANES + l];
   const double kp1 = p[18*EXO_LANES + l];
   const double kd1 = p[20*EXO_LANES + l];
   const double alpha1 = p[22*EXO_LANES + l];
   const double theta1 = p[24*EXO_LANES + l];
   const double ref_amp1 = p[26*EXO_LANES + l];
   const double ref_freq1 = p[28*EXO_LANES + l];
   const double ref_offset1 = p[30*EXO_LANES + l];
   const double tau_load1 = p[40*EXO_LANES + l];
   const double friction_b1 = p[43*EXO_LANES + l];
   const double friction_fc1 = p[45*EXO_LANES + l];
   const double tau_max1 = p[48*EXO_LANES + l];
   const double k11 = p[32*EXO_LANES + l];
   const double r11 = p[36*EXO_LANES + l];
   const double k12 = p[33*EXO_LANES + l];
   const double r12 = p[37*EXO_LANES + l];
   const double kp2 = p[19*EXO_LANES + l];
   const double kd2 = p[21*EXO_LANES + l];
   const double alpha2 = p[23*EXO_LANES + l];
   const double theta2 = p[25*EXO_LANES + l];
   const double ref_amp2 = p[27*EXO_LANES + l];
   const double ref_freq2 = p[29*EXO_LANES + l];
   const double ref_offset2 = p[31*EXO_LANES + l];
   const double tau_load2 = p[41*EXO_LANES + l];
   const double friction_b2 = p[44*EXO_LANES + l];
   const double friction_fc2 = p[46*EXO_LANES + l];
   const double tau_max2 = p[49*EXO_LANES + l];
   const double k21 = p[34*EXO_LANES + l];
   const double r21 = p[38*EXO_LANES + l];
   const double k22 = p[35*EXO_LANES + l];
   const double r22 = p[39*EXO_LANES + l];
   const double q1 = state[0*EXO_LANES + l];
   const double q1dot = state[1*EXO_LANES + l];
   const double q2 = state[2*EXO_LANES + l];
   const double q2dot = state[3*EXO_LANES + l];
   const double qhat1 = state[4*EXO_LANES + l];
   const double what1 = state[5*EXO_LANES + l];
   const double qhat2 = state[6*EXO_LANES + l];
   const double what2 = state[7*EXO_LANES + l];
   const double xi1 = state[8*EXO_LANES + l];
   const double xi2 = state[9*EXO_LANES + l];
   const double on = dist_on[l];
   const double trig0 = trig[0*EXO_LANES + l];
   const double trig1 = trig[1*EXO_LANES + l];
   const double trig2 = trig[2*EXO_LANES + l];
   const double trig3 = trig[3*EXO_LANES + l];
   const double sin_q1 = trig[4*EXO_LANES + l];
   const double cos_q1 = trig[5*EXO_LANES + l];
   const double sin_q2 = trig[6*EXO_LANES + l];
   const double cos_q2 = trig[7*EXO_LANES + l];
   const double sin_qhat1 = trig[8*EXO_LANES + l];
   const double cos_qhat1 = trig[9*EXO_LANES + l];
   const double sin_qhat2 = trig[10*EXO_LANES + l];
   const double cos_qhat2 = trig[11*EXO_LANES + l];
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
   const double x19 = plant_l2*x12;
   const double x20 = tau_load2 - x16*x17 - x18*x19;
   const double x21 = ctrl_l1*ctrl_m2;
   const double x22 = ctrl_d2*x21;
   const double x23 = sin_qhat2*x22;
   const double x24 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x25 = ctrl_d2*ctrl_d2;
   const double x26 = ctrl_m2*x25;
   const double x27 = ctrl_I2 + x26;
   const double x28 = what2*x27;
   const double x29 = cos_qhat2*x22;
   const double x30 = x27 + x29;
   const double x31 = what1*x30 + x28 - xi2;
   const double x32 = alpha2*x31;
   const double x33 = ref_amp2*trig2;
   const double x34 = x33*(ref_freq2*ref_freq2);
   const double x35 = -what2;
   const double x36 = ref_amp2*ref_freq2*trig3;
   const double x37 = -qhat2;
   const double x38 = ref_offset2 + x33;
   const double x39 = -kd2*(-x35 - x36) - kp2*(-x37 - x38) - x34;
   const double x40 = ref_freq1*ref_freq1;
   const double x41 = ref_amp1*trig0;
   const double x42 = x40*x41;
   const double x43 = -what1;
   const double x44 = ref_amp1*ref_freq1*trig1;
   const double x45 = -qhat1;
   const double x46 = ref_offset1 + x41;
   const double x47 = -kd1*(-x43 - x44) - kp1*(-x45 - x46) - x42;
   const double x48 = x23*(what1*what1) + x24 + x27*x39 + x30*x47 - x32;
   const double x49 = fmin(fmax(x48, -tau_max2), tau_max2);
   const double x50 = -x49;
   const double x51 = x10*(-friction_b2*q2dot + on*x20 - x11*q1dot*q1dot - x14 - x50 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x52 = plant_l1*sin_q1;
   const double x53 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x52);
   const double x54 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x55 = ctrl_l1*ctrl_l1;
   const double x56 = ctrl_m2*x55;
   const double x57 = ctrl_I1 + x27 + 2*x29 + x54 + x56;
   const double x58 = what1*x57;
   const double x59 = alpha1*(what2*x30 + x58 - xi1);
   const double x60 = ctrl_g*sin_qhat1;
   const double x61 = ctrl_d1*ctrl_m1*x60 + x21*x60 + x24 - x59;
   const double x62 = -2*what1*what2*x23 + x23*(what2*what2) + x30*x39 + x47*x57;
   const double x63 = fmin(fmax(x61 + x62, -tau_max1), tau_max1);
   const double x64 = -x63;
   const double x65 = x10*(-friction_b1*q1dot + on*x53 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x52 - x14 - x64 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   const double x66 = -q1 - x45;
   const double x67 = x25*x55*(ctrl_m2*ctrl_m2);
   const double x68 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x26 + ctrl_I2*x54 + ctrl_I2*x56 + x26*x54 + x67 - x67*cos_qhat2*cos_qhat2);
   const double x69 = -x30*x68;
   const double x70 = x27*x59;
   const double x71 = x32*x69 + x68*x70;
   const double x72 = x30*x30;
   const double x73 = x27*x57;
   const double x74 = 1.0/(-x72 + x73);
   const double x75 = kp1*x72;
   const double x76 = x48 + x50;
   const double x77 = x61 + x64;
   const double x78 = x62 + x77;
   const double x79 = -q2 - x37;
   const double x80 = x32*x57;
   const double x81 = x59*x69 + x68*x80;
   const double x82 = kd2*x72;
   const double x83 = kp2*x72;
   const double x84 = kp2*x73;
   out[l] = q1dot;
   out[EXO_LANES + l] = x4*x65 + x5*x51;
   out[2*EXO_LANES + l] = q2dot;
   out[3*EXO_LANES + l] = x5*x65 + x51*(plant_I1 + 2*x1 + x4 + x6 + x8);
   out[4*EXO_LANES + l] = -2*theta1*x66 - x43;
   out[5*EXO_LANES + l] = hgo_uses_tauhat*x71 - x66*theta1*theta1 + x74*(alpha2*x30*x31 + kd1*ref_amp1*ref_freq1*trig1*x27*x57 + kd1*what1*x72 - kd1*x27*x58 - kd1*x44*x72 + kp1*qhat1*x72 - kp1*qhat1*x73 + kp1*ref_amp1*trig0*x27*x57 + kp1*ref_offset1*x27*x57 + ref_amp1*trig0*x40*x72 - ref_offset1*x75 - x27*x78 + x30*x76 - x41*x75 - x42*x73 - x70);
   out[6*EXO_LANES + l] = -2*theta2*x79 - x35;
   out[7*EXO_LANES + l] = hgo_uses_tauhat*x81 + x74*(-kd2*x28*x57 + kd2*x36*x73 + qhat2*x83 - qhat2*x84 - ref_offset2*x83 + ref_offset2*x84 + what2*x82 + x30*x59 + x30*x78 - x33*x83 + x33*x84 + x34*x72 - x34*x73 - x36*x82 - x57*x76 - x80) - x79*theta2*theta2;
   out[8*EXO_LANES + l] = -x77;
   out[9*EXO_LANES + l] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x23) - x24 + x32 + x49;
   out[10*EXO_LANES + l] = x63;
   out[11*EXO_LANES + l] = x49;
   out[12*EXO_LANES + l] = on*x53;
   out[13*EXO_LANES + l] = on*x20;
   out[14*EXO_LANES + l] = x71;
   out[15*EXO_LANES + l] = x81;
   out[16*EXO_LANES + l] = x59;
   out[17*EXO_LANES + l] = x32;
   out[18*EXO_LANES + l] = x46;
   out[19*EXO_LANES + l] = x44;
   out[20*EXO_LANES + l] = x38;
   out[21*EXO_LANES + l] = x36;
   }
}
