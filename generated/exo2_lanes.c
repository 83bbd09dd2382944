/* Model exo2 (hip and knee, the paper's leg (Table 1)) of models/exo2.toml: closed loops, structure of arrays (batches).
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#include <math.h>

#include "exo2_lanes.h"

/* Built with -DEXO_OMP_SIMD -fopenmp-simd the lane loops are vectorised; with
 * -DEXO_LIBMVEC (GCC on x86-64 glibc >= 2.35, with -fno-builtin-tanh and -lmvec)
 * tanh is glibc's vector variant. errno is not read. */
#if defined(EXO_LIBMVEC) && defined(__GNUC__)
__attribute__((simd("notinbranch"), const)) double tanh(double);
#endif
#ifdef EXO_OMP_SIMD
#define EXO_SIMD _Pragma("omp simd")
#else
#define EXO_SIMD
#endif

/* sin, cos of ref_freq_i t per joint: the trig input of the closed loops
 *   in[0]: 
 *   out[4]: sin(ref_freq1*t), cos(ref_freq1*t), sin(ref_freq2*t), cos(ref_freq2*t)
 */
void exo2_lanes_reference_trig(double t, const double * restrict p, const double * restrict trig, double * restrict out)
{
   (void)trig;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double ref_freq1 = p[28*EXO_LANES + l], ref_freq2 = p[29*EXO_LANES + l];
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

/* q_d, qdot_d per joint (interleaved) from trig (section 6.1)
 *   in[0]: 
 *   out[4]: q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_lanes_reference(double t, const double * restrict p, const double * restrict trig, double * restrict out)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double ref_amp1 = p[26*EXO_LANES + l], ref_amp2 = p[27*EXO_LANES + l];
      const double ref_freq1 = p[28*EXO_LANES + l], ref_freq2 = p[29*EXO_LANES + l];
      const double ref_offset1 = p[30*EXO_LANES + l], ref_offset2 = p[31*EXO_LANES + l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l];
      out[l] = ref_amp1*trig0 + ref_offset1;
      out[EXO_LANES + l] = ref_amp1*ref_freq1*trig1;
      out[2*EXO_LANES + l] = ref_amp2*trig2 + ref_offset2;
      out[3*EXO_LANES + l] = ref_amp2*ref_freq2*trig3;
   }
}

/* closed loop, section 6.1: flatness law (18-19) without DO
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 */
void exo2_lanes_nominal_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l], plant_l2 = p[3*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l], plant_I2 = p[7*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l], ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l], kp2 = p[19*EXO_LANES + l];
      const double kd1 = p[20*EXO_LANES + l], kd2 = p[21*EXO_LANES + l];
      const double ref_amp1 = p[26*EXO_LANES + l], ref_amp2 = p[27*EXO_LANES + l];
      const double ref_freq1 = p[28*EXO_LANES + l], ref_freq2 = p[29*EXO_LANES + l];
      const double ref_offset1 = p[30*EXO_LANES + l], ref_offset2 = p[31*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], sin_q1 = trig[4*EXO_LANES + l], cos_q1 = trig[5*EXO_LANES + l];
      const double sin_q2 = trig[6*EXO_LANES + l], cos_q2 = trig[7*EXO_LANES + l];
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
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x29*x5 + x34*x4;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x29*(plant_I1 + 2*x1 + x4 + x6 + x8) + x34*x5;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.1: flatness law (18-19) without DO
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 */
void exo2_lanes_nominal_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l], plant_l2 = p[3*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l], plant_I2 = p[7*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l], ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double friction_eps = p[47*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l], kp2 = p[19*EXO_LANES + l];
      const double kd1 = p[20*EXO_LANES + l], kd2 = p[21*EXO_LANES + l];
      const double ref_amp1 = p[26*EXO_LANES + l], ref_amp2 = p[27*EXO_LANES + l];
      const double ref_freq1 = p[28*EXO_LANES + l], ref_freq2 = p[29*EXO_LANES + l];
      const double ref_offset1 = p[30*EXO_LANES + l], ref_offset2 = p[31*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double friction_b1 = p[43*EXO_LANES + l], friction_b2 = p[44*EXO_LANES + l];
      const double friction_fc1 = p[45*EXO_LANES + l], friction_fc2 = p[46*EXO_LANES + l];
      const double tau_max1 = p[48*EXO_LANES + l], tau_max2 = p[49*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], sin_q1 = trig[4*EXO_LANES + l], cos_q1 = trig[5*EXO_LANES + l];
      const double sin_q2 = trig[6*EXO_LANES + l], cos_q2 = trig[7*EXO_LANES + l];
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
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x30*x5 + x34*x4;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x30*(plant_I1 + 2*x1 + x4 + x6 + x8) + x34*x5;
   }
}

/* closed loop, section 6.1: flatness law (18-19) without DO
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 */
void exo2_lanes_nominal_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l], plant_l2 = p[3*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l], plant_I2 = p[7*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l], ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l], kp2 = p[19*EXO_LANES + l];
      const double kd1 = p[20*EXO_LANES + l], kd2 = p[21*EXO_LANES + l];
      const double ref_amp1 = p[26*EXO_LANES + l], ref_amp2 = p[27*EXO_LANES + l];
      const double ref_freq1 = p[28*EXO_LANES + l], ref_freq2 = p[29*EXO_LANES + l];
      const double ref_offset1 = p[30*EXO_LANES + l], ref_offset2 = p[31*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], sin_q1 = trig[4*EXO_LANES + l], cos_q1 = trig[5*EXO_LANES + l];
      const double sin_q2 = trig[6*EXO_LANES + l], cos_q2 = trig[7*EXO_LANES + l];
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
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x28*x5 + x33*x4;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x28*(plant_I1 + 2*x1 + x4 + x6 + x8) + x33*x5;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.1: flatness law (18-19) without DO
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 */
void exo2_lanes_nominal_paper_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l], plant_l2 = p[3*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l], plant_I2 = p[7*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l], ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double friction_eps = p[47*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l], kp2 = p[19*EXO_LANES + l];
      const double kd1 = p[20*EXO_LANES + l], kd2 = p[21*EXO_LANES + l];
      const double ref_amp1 = p[26*EXO_LANES + l], ref_amp2 = p[27*EXO_LANES + l];
      const double ref_freq1 = p[28*EXO_LANES + l], ref_freq2 = p[29*EXO_LANES + l];
      const double ref_offset1 = p[30*EXO_LANES + l], ref_offset2 = p[31*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double friction_b1 = p[43*EXO_LANES + l], friction_b2 = p[44*EXO_LANES + l];
      const double friction_fc1 = p[45*EXO_LANES + l], friction_fc2 = p[46*EXO_LANES + l];
      const double tau_max1 = p[48*EXO_LANES + l], tau_max2 = p[49*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], sin_q1 = trig[4*EXO_LANES + l], cos_q1 = trig[5*EXO_LANES + l];
      const double sin_q2 = trig[6*EXO_LANES + l], cos_q2 = trig[7*EXO_LANES + l];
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
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x30*x5 + x34*x4;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x30*(plant_I1 + 2*x1 + x4 + x6 + x8) + x34*x5;
   }
}

/* closed loop, section 6.2: flatness law with DO (12), full state
 *   in[6]: q1, q1dot, q2, q2dot, z1, z2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 */
void exo2_lanes_do_full_state_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l], plant_l2 = p[3*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l], plant_I2 = p[7*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l], ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l], kp2 = p[19*EXO_LANES + l];
      const double kd1 = p[20*EXO_LANES + l], kd2 = p[21*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l], alpha2 = p[23*EXO_LANES + l];
      const double ref_amp1 = p[26*EXO_LANES + l], ref_amp2 = p[27*EXO_LANES + l];
      const double ref_freq1 = p[28*EXO_LANES + l], ref_freq2 = p[29*EXO_LANES + l];
      const double ref_offset1 = p[30*EXO_LANES + l], ref_offset2 = p[31*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], z1 = state[4*EXO_LANES + l], z2 = state[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], sin_q1 = trig[4*EXO_LANES + l], cos_q1 = trig[5*EXO_LANES + l];
      const double sin_q2 = trig[6*EXO_LANES + l], cos_q2 = trig[7*EXO_LANES + l];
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
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x33*x5 + x38*x4;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x33*(plant_I1 + 2*x1 + x4 + x6 + x8) + x38*x5;
      dx[4*EXO_LANES + l] = -alpha1*x26 - alpha1*(-kd1*q1dot + kd1*ref_amp1*ref_freq1*trig1 - kp1*q1 + kp1*ref_amp1*trig0 + kp1*ref_offset1 - x27);
      dx[5*EXO_LANES + l] = -alpha2*x20 - alpha2*(-kd2*q2dot + kd2*ref_amp2*ref_freq2*trig3 - kp2*q2 + kp2*ref_amp2*trig2 + kp2*ref_offset2 - x21);
   }
}

/* closed loop, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   in[6]: q1, q1dot, q2, q2dot, z1, z2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 */
void exo2_lanes_do_full_state_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l], plant_l2 = p[3*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l], plant_I2 = p[7*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l], ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double friction_eps = p[47*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l], kp2 = p[19*EXO_LANES + l];
      const double kd1 = p[20*EXO_LANES + l], kd2 = p[21*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l], alpha2 = p[23*EXO_LANES + l];
      const double ref_amp1 = p[26*EXO_LANES + l], ref_amp2 = p[27*EXO_LANES + l];
      const double ref_freq1 = p[28*EXO_LANES + l], ref_freq2 = p[29*EXO_LANES + l];
      const double ref_offset1 = p[30*EXO_LANES + l], ref_offset2 = p[31*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double friction_b1 = p[43*EXO_LANES + l], friction_b2 = p[44*EXO_LANES + l];
      const double friction_fc1 = p[45*EXO_LANES + l], friction_fc2 = p[46*EXO_LANES + l];
      const double tau_max1 = p[48*EXO_LANES + l], tau_max2 = p[49*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], z1 = state[4*EXO_LANES + l], z2 = state[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], sin_q1 = trig[4*EXO_LANES + l], cos_q1 = trig[5*EXO_LANES + l];
      const double sin_q2 = trig[6*EXO_LANES + l], cos_q2 = trig[7*EXO_LANES + l];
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
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x4*x49 + x42*x5;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x42*(plant_I1 + 2*x1 + x4 + x6 + x8) + x49*x5;
      dx[4*EXO_LANES + l] = -alpha1*x38 - alpha1*x52*(alpha1*q1dot*x50 + kd1*q1dot*x50 - kd1*q1dot*x51 + kd1*ref_amp1*ref_freq1*trig1*x23*x46 - kd1*x33*x50 + kp1*q1*x50 - kp1*q1*x51 + kp1*ref_amp1*trig0*x23*x46 + kp1*ref_offset1*x23*x46 + ref_amp1*trig0*x35*x50 - ref_offset1*x53 - x23*x55 + x32*x54 - x34*x53 - x36*x51 - x37*x51 + x50*z1 - x51*z1);
      dx[5*EXO_LANES + l] = -alpha2*x29 - alpha2*x52*(alpha2*q2dot*x50 + kd2*q2dot*x50 - kd2*q2dot*x51 + kd2*ref_amp2*ref_freq2*trig3*x23*x46 - kd2*x24*x50 + kp2*q2*x50 - kp2*q2*x51 + kp2*ref_amp2*trig2*x23*x46 + kp2*ref_offset2*x23*x46 + ref_amp2*trig2*x26*x50 - ref_offset2*x56 - x25*x56 - x27*x51 - x28*x51 + x32*x55 - x46*x54 + x50*z2 - x51*z2);
   }
}

/* closed loop, section 6.2: flatness law with DO (12), full state
 *   in[6]: q1, q1dot, q2, q2dot, z1, z2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 */
void exo2_lanes_do_full_state_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l], plant_l2 = p[3*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l], plant_I2 = p[7*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l], ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l], kp2 = p[19*EXO_LANES + l];
      const double kd1 = p[20*EXO_LANES + l], kd2 = p[21*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l], alpha2 = p[23*EXO_LANES + l];
      const double ref_amp1 = p[26*EXO_LANES + l], ref_amp2 = p[27*EXO_LANES + l];
      const double ref_freq1 = p[28*EXO_LANES + l], ref_freq2 = p[29*EXO_LANES + l];
      const double ref_offset1 = p[30*EXO_LANES + l], ref_offset2 = p[31*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], z1 = state[4*EXO_LANES + l], z2 = state[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], sin_q1 = trig[4*EXO_LANES + l], cos_q1 = trig[5*EXO_LANES + l];
      const double sin_q2 = trig[6*EXO_LANES + l], cos_q2 = trig[7*EXO_LANES + l];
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
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x32*x5 + x37*x4;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x32*(plant_I1 + 2*x1 + x4 + x6 + x8) + x37*x5;
      dx[4*EXO_LANES + l] = -alpha1*x26 - alpha1*(-kd1*q1dot + kd1*ref_amp1*ref_freq1*trig1 - kp1*q1 + kp1*ref_amp1*trig0 + kp1*ref_offset1 - x27);
      dx[5*EXO_LANES + l] = -alpha2*x18 - alpha2*(-kd2*q2dot + kd2*ref_amp2*ref_freq2*trig3 - kp2*q2 + kp2*ref_amp2*trig2 + kp2*ref_offset2 - x19);
   }
}

/* closed loop, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   in[6]: q1, q1dot, q2, q2dot, z1, z2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 */
void exo2_lanes_do_full_state_paper_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l], plant_l2 = p[3*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l], plant_I2 = p[7*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l], ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double friction_eps = p[47*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l], kp2 = p[19*EXO_LANES + l];
      const double kd1 = p[20*EXO_LANES + l], kd2 = p[21*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l], alpha2 = p[23*EXO_LANES + l];
      const double ref_amp1 = p[26*EXO_LANES + l], ref_amp2 = p[27*EXO_LANES + l];
      const double ref_freq1 = p[28*EXO_LANES + l], ref_freq2 = p[29*EXO_LANES + l];
      const double ref_offset1 = p[30*EXO_LANES + l], ref_offset2 = p[31*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double friction_b1 = p[43*EXO_LANES + l], friction_b2 = p[44*EXO_LANES + l];
      const double friction_fc1 = p[45*EXO_LANES + l], friction_fc2 = p[46*EXO_LANES + l];
      const double tau_max1 = p[48*EXO_LANES + l], tau_max2 = p[49*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], z1 = state[4*EXO_LANES + l], z2 = state[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], sin_q1 = trig[4*EXO_LANES + l], cos_q1 = trig[5*EXO_LANES + l];
      const double sin_q2 = trig[6*EXO_LANES + l], cos_q2 = trig[7*EXO_LANES + l];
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
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x4*x49 + x42*x5;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x42*(plant_I1 + 2*x1 + x4 + x6 + x8) + x49*x5;
      dx[4*EXO_LANES + l] = -alpha1*x38 - alpha1*x52*(alpha1*q1dot*x50 + kd1*q1dot*x50 - kd1*q1dot*x51 + kd1*ref_amp1*ref_freq1*trig1*x23*x46 - kd1*x33*x50 + kp1*q1*x50 - kp1*q1*x51 + kp1*ref_amp1*trig0*x23*x46 + kp1*ref_offset1*x23*x46 + ref_amp1*trig0*x35*x50 - ref_offset1*x53 - x23*x55 + x32*x54 - x34*x53 - x36*x51 - x37*x51 + x50*z1 - x51*z1);
      dx[5*EXO_LANES + l] = -alpha2*x29 - alpha2*x52*(alpha2*q2dot*x50 + kd2*q2dot*x50 - kd2*q2dot*x51 + kd2*ref_amp2*ref_freq2*trig3*x23*x46 - kd2*x24*x50 + kp2*q2*x50 - kp2*q2*x51 + kp2*ref_amp2*trig2*x23*x46 + kp2*ref_offset2*x23*x46 + ref_amp2*trig2*x26*x50 - ref_offset2*x56 - x25*x56 - x27*x51 - x28*x51 + x32*x55 - x46*x54 + x50*z2 - x51*z2);
   }
}

/* closed loop, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 */
void exo2_lanes_hgo_do_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l], plant_l2 = p[3*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l], plant_I2 = p[7*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l], ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l], kp2 = p[19*EXO_LANES + l];
      const double kd1 = p[20*EXO_LANES + l], kd2 = p[21*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l], alpha2 = p[23*EXO_LANES + l];
      const double theta1 = p[24*EXO_LANES + l], theta2 = p[25*EXO_LANES + l];
      const double ref_amp1 = p[26*EXO_LANES + l], ref_amp2 = p[27*EXO_LANES + l];
      const double ref_freq1 = p[28*EXO_LANES + l], ref_freq2 = p[29*EXO_LANES + l];
      const double ref_offset1 = p[30*EXO_LANES + l], ref_offset2 = p[31*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], qhat1 = state[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double qhat2 = state[6*EXO_LANES + l], what2 = state[7*EXO_LANES + l], z1 = state[8*EXO_LANES + l];
      const double z2 = state[9*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], sin_q1 = trig[4*EXO_LANES + l], cos_q1 = trig[5*EXO_LANES + l];
      const double sin_q2 = trig[6*EXO_LANES + l], cos_q2 = trig[7*EXO_LANES + l], sin_qhat1 = trig[8*EXO_LANES + l];
      const double cos_qhat1 = trig[9*EXO_LANES + l], sin_qhat2 = trig[10*EXO_LANES + l];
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
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x38*x5 + x4*x41;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x38*(plant_I1 + 2*x1 + x4 + x6 + x8) + x41*x5;
      dx[4*EXO_LANES + l] = -2*theta1*x42 - x28;
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*x31 - x42*theta1*theta1 - x43;
      dx[6*EXO_LANES + l] = -2*theta2*x44 - x20;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x23 - x44*theta2*theta2 - x45;
      dx[8*EXO_LANES + l] = -alpha1*x31 + alpha1*x43;
      dx[9*EXO_LANES + l] = -alpha2*x23 + alpha2*x45;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 */
void exo2_lanes_hgo_do_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l], plant_l2 = p[3*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l], plant_I2 = p[7*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l], ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double friction_eps = p[47*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l], kp2 = p[19*EXO_LANES + l];
      const double kd1 = p[20*EXO_LANES + l], kd2 = p[21*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l], alpha2 = p[23*EXO_LANES + l];
      const double theta1 = p[24*EXO_LANES + l], theta2 = p[25*EXO_LANES + l];
      const double ref_amp1 = p[26*EXO_LANES + l], ref_amp2 = p[27*EXO_LANES + l];
      const double ref_freq1 = p[28*EXO_LANES + l], ref_freq2 = p[29*EXO_LANES + l];
      const double ref_offset1 = p[30*EXO_LANES + l], ref_offset2 = p[31*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double friction_b1 = p[43*EXO_LANES + l], friction_b2 = p[44*EXO_LANES + l];
      const double friction_fc1 = p[45*EXO_LANES + l], friction_fc2 = p[46*EXO_LANES + l];
      const double tau_max1 = p[48*EXO_LANES + l], tau_max2 = p[49*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], qhat1 = state[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double qhat2 = state[6*EXO_LANES + l], what2 = state[7*EXO_LANES + l], z1 = state[8*EXO_LANES + l];
      const double z2 = state[9*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], sin_q1 = trig[4*EXO_LANES + l], cos_q1 = trig[5*EXO_LANES + l];
      const double sin_q2 = trig[6*EXO_LANES + l], cos_q2 = trig[7*EXO_LANES + l], sin_qhat1 = trig[8*EXO_LANES + l];
      const double cos_qhat1 = trig[9*EXO_LANES + l], sin_qhat2 = trig[10*EXO_LANES + l];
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
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x4*x53 + x47*x5;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x47*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x53;
      dx[4*EXO_LANES + l] = -2*theta1*x54 - x36;
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*x43 - x54*theta1*theta1 + x61;
      dx[6*EXO_LANES + l] = -2*theta2*x62 - x25;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x32 - x62*theta2*theta2 + x64;
      dx[8*EXO_LANES + l] = -alpha1*x43 - alpha1*x61;
      dx[9*EXO_LANES + l] = -alpha2*x32 - alpha2*x64;
   }
}

/* closed loop, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 */
void exo2_lanes_hgo_do_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l], plant_l2 = p[3*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l], plant_I2 = p[7*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l], ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l], kp2 = p[19*EXO_LANES + l];
      const double kd1 = p[20*EXO_LANES + l], kd2 = p[21*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l], alpha2 = p[23*EXO_LANES + l];
      const double theta1 = p[24*EXO_LANES + l], theta2 = p[25*EXO_LANES + l];
      const double ref_amp1 = p[26*EXO_LANES + l], ref_amp2 = p[27*EXO_LANES + l];
      const double ref_freq1 = p[28*EXO_LANES + l], ref_freq2 = p[29*EXO_LANES + l];
      const double ref_offset1 = p[30*EXO_LANES + l], ref_offset2 = p[31*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], qhat1 = state[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double qhat2 = state[6*EXO_LANES + l], what2 = state[7*EXO_LANES + l], z1 = state[8*EXO_LANES + l];
      const double z2 = state[9*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], sin_q1 = trig[4*EXO_LANES + l], cos_q1 = trig[5*EXO_LANES + l];
      const double sin_q2 = trig[6*EXO_LANES + l], cos_q2 = trig[7*EXO_LANES + l], sin_qhat1 = trig[8*EXO_LANES + l];
      const double cos_qhat1 = trig[9*EXO_LANES + l], sin_qhat2 = trig[10*EXO_LANES + l];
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
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x37*x5 + x4*x40;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x37*(plant_I1 + 2*x1 + x4 + x6 + x8) + x40*x5;
      dx[4*EXO_LANES + l] = -2*theta1*x41 - x27;
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*x30 - x41*theta1*theta1 - x42;
      dx[6*EXO_LANES + l] = -2*theta2*x43 - x17;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x20 - x43*theta2*theta2 - x44;
      dx[8*EXO_LANES + l] = -alpha1*x30 + alpha1*x42;
      dx[9*EXO_LANES + l] = -alpha2*x20 + alpha2*x44;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 */
void exo2_lanes_hgo_do_paper_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l], plant_l2 = p[3*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l], plant_I2 = p[7*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l], ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double friction_eps = p[47*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l], kp2 = p[19*EXO_LANES + l];
      const double kd1 = p[20*EXO_LANES + l], kd2 = p[21*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l], alpha2 = p[23*EXO_LANES + l];
      const double theta1 = p[24*EXO_LANES + l], theta2 = p[25*EXO_LANES + l];
      const double ref_amp1 = p[26*EXO_LANES + l], ref_amp2 = p[27*EXO_LANES + l];
      const double ref_freq1 = p[28*EXO_LANES + l], ref_freq2 = p[29*EXO_LANES + l];
      const double ref_offset1 = p[30*EXO_LANES + l], ref_offset2 = p[31*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double friction_b1 = p[43*EXO_LANES + l], friction_b2 = p[44*EXO_LANES + l];
      const double friction_fc1 = p[45*EXO_LANES + l], friction_fc2 = p[46*EXO_LANES + l];
      const double tau_max1 = p[48*EXO_LANES + l], tau_max2 = p[49*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], qhat1 = state[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double qhat2 = state[6*EXO_LANES + l], what2 = state[7*EXO_LANES + l], z1 = state[8*EXO_LANES + l];
      const double z2 = state[9*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], sin_q1 = trig[4*EXO_LANES + l], cos_q1 = trig[5*EXO_LANES + l];
      const double sin_q2 = trig[6*EXO_LANES + l], cos_q2 = trig[7*EXO_LANES + l], sin_qhat1 = trig[8*EXO_LANES + l];
      const double cos_qhat1 = trig[9*EXO_LANES + l], sin_qhat2 = trig[10*EXO_LANES + l];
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
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x4*x53 + x47*x5;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x47*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x53;
      dx[4*EXO_LANES + l] = -2*theta1*x54 - x36;
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*x43 - x54*theta1*theta1 + x61;
      dx[6*EXO_LANES + l] = -2*theta2*x62 - x25;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x32 - x62*theta2*theta2 + x64;
      dx[8*EXO_LANES + l] = -alpha1*x43 - alpha1*x61;
      dx[9*EXO_LANES + l] = -alpha2*x32 - alpha2*x64;
   }
}

/* closed loop, beyond the paper: momentum DO, full state
 *   in[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2
 */
void exo2_lanes_do_full_state_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l], plant_l2 = p[3*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l], plant_I2 = p[7*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l], ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l], kp2 = p[19*EXO_LANES + l];
      const double kd1 = p[20*EXO_LANES + l], kd2 = p[21*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l], alpha2 = p[23*EXO_LANES + l];
      const double ref_amp1 = p[26*EXO_LANES + l], ref_amp2 = p[27*EXO_LANES + l];
      const double ref_freq1 = p[28*EXO_LANES + l], ref_freq2 = p[29*EXO_LANES + l];
      const double ref_offset1 = p[30*EXO_LANES + l], ref_offset2 = p[31*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], xi1 = state[4*EXO_LANES + l], xi2 = state[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], sin_q1 = trig[4*EXO_LANES + l], cos_q1 = trig[5*EXO_LANES + l];
      const double sin_q2 = trig[6*EXO_LANES + l], cos_q2 = trig[7*EXO_LANES + l];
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
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x30*x5 + x38*x4;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x30*(plant_I1 + 2*x1 + x4 + x6 + x8) + x38*x5;
      dx[4*EXO_LANES + l] = x37;
      dx[5*EXO_LANES + l] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x36) + x29;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: momentum DO, full state
 *   in[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2
 */
void exo2_lanes_do_full_state_momentum_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l], plant_l2 = p[3*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l], plant_I2 = p[7*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l], ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double friction_eps = p[47*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l], kp2 = p[19*EXO_LANES + l];
      const double kd1 = p[20*EXO_LANES + l], kd2 = p[21*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l], alpha2 = p[23*EXO_LANES + l];
      const double ref_amp1 = p[26*EXO_LANES + l], ref_amp2 = p[27*EXO_LANES + l];
      const double ref_freq1 = p[28*EXO_LANES + l], ref_freq2 = p[29*EXO_LANES + l];
      const double ref_offset1 = p[30*EXO_LANES + l], ref_offset2 = p[31*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double friction_b1 = p[43*EXO_LANES + l], friction_b2 = p[44*EXO_LANES + l];
      const double friction_fc1 = p[45*EXO_LANES + l], friction_fc2 = p[46*EXO_LANES + l];
      const double tau_max1 = p[48*EXO_LANES + l], tau_max2 = p[49*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], xi1 = state[4*EXO_LANES + l], xi2 = state[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], sin_q1 = trig[4*EXO_LANES + l], cos_q1 = trig[5*EXO_LANES + l];
      const double sin_q2 = trig[6*EXO_LANES + l], cos_q2 = trig[7*EXO_LANES + l];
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
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x32*x5 + x4*x40;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x32*(plant_I1 + 2*x1 + x4 + x6 + x8) + x40*x5;
      dx[4*EXO_LANES + l] = -x38 - x39;
      dx[5*EXO_LANES + l] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x36) + x22 + x26 + x31;
   }
}

/* closed loop, beyond the paper: momentum DO, full state
 *   in[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2
 */
void exo2_lanes_do_full_state_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l], plant_l2 = p[3*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l], plant_I2 = p[7*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l], ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l], kp2 = p[19*EXO_LANES + l];
      const double kd1 = p[20*EXO_LANES + l], kd2 = p[21*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l], alpha2 = p[23*EXO_LANES + l];
      const double ref_amp1 = p[26*EXO_LANES + l], ref_amp2 = p[27*EXO_LANES + l];
      const double ref_freq1 = p[28*EXO_LANES + l], ref_freq2 = p[29*EXO_LANES + l];
      const double ref_offset1 = p[30*EXO_LANES + l], ref_offset2 = p[31*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], xi1 = state[4*EXO_LANES + l], xi2 = state[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], sin_q1 = trig[4*EXO_LANES + l], cos_q1 = trig[5*EXO_LANES + l];
      const double sin_q2 = trig[6*EXO_LANES + l], cos_q2 = trig[7*EXO_LANES + l];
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
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x29*x5 + x37*x4;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x29*(plant_I1 + 2*x1 + x4 + x6 + x8) + x37*x5;
      dx[4*EXO_LANES + l] = x36;
      dx[5*EXO_LANES + l] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x35) + x26;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: momentum DO, full state
 *   in[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2
 */
void exo2_lanes_do_full_state_momentum_paper_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l], plant_l2 = p[3*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l], plant_I2 = p[7*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l], ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double friction_eps = p[47*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l], kp2 = p[19*EXO_LANES + l];
      const double kd1 = p[20*EXO_LANES + l], kd2 = p[21*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l], alpha2 = p[23*EXO_LANES + l];
      const double ref_amp1 = p[26*EXO_LANES + l], ref_amp2 = p[27*EXO_LANES + l];
      const double ref_freq1 = p[28*EXO_LANES + l], ref_freq2 = p[29*EXO_LANES + l];
      const double ref_offset1 = p[30*EXO_LANES + l], ref_offset2 = p[31*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double friction_b1 = p[43*EXO_LANES + l], friction_b2 = p[44*EXO_LANES + l];
      const double friction_fc1 = p[45*EXO_LANES + l], friction_fc2 = p[46*EXO_LANES + l];
      const double tau_max1 = p[48*EXO_LANES + l], tau_max2 = p[49*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], xi1 = state[4*EXO_LANES + l], xi2 = state[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], sin_q1 = trig[4*EXO_LANES + l], cos_q1 = trig[5*EXO_LANES + l];
      const double sin_q2 = trig[6*EXO_LANES + l], cos_q2 = trig[7*EXO_LANES + l];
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
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x32*x5 + x4*x40;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x32*(plant_I1 + 2*x1 + x4 + x6 + x8) + x40*x5;
      dx[4*EXO_LANES + l] = -x38 - x39;
      dx[5*EXO_LANES + l] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x36) - x22 + x26 + x31;
   }
}

/* closed loop, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2
 */
void exo2_lanes_hgo_do_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l], plant_l2 = p[3*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l], plant_I2 = p[7*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l], ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l], kp2 = p[19*EXO_LANES + l];
      const double kd1 = p[20*EXO_LANES + l], kd2 = p[21*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l], alpha2 = p[23*EXO_LANES + l];
      const double theta1 = p[24*EXO_LANES + l], theta2 = p[25*EXO_LANES + l];
      const double ref_amp1 = p[26*EXO_LANES + l], ref_amp2 = p[27*EXO_LANES + l];
      const double ref_freq1 = p[28*EXO_LANES + l], ref_freq2 = p[29*EXO_LANES + l];
      const double ref_offset1 = p[30*EXO_LANES + l], ref_offset2 = p[31*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], qhat1 = state[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double qhat2 = state[6*EXO_LANES + l], what2 = state[7*EXO_LANES + l], xi1 = state[8*EXO_LANES + l];
      const double xi2 = state[9*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], sin_q1 = trig[4*EXO_LANES + l], cos_q1 = trig[5*EXO_LANES + l];
      const double sin_q2 = trig[6*EXO_LANES + l], cos_q2 = trig[7*EXO_LANES + l], sin_qhat1 = trig[8*EXO_LANES + l];
      const double cos_qhat1 = trig[9*EXO_LANES + l], sin_qhat2 = trig[10*EXO_LANES + l];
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
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x4*x56 + x46*x5;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x46*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x56;
      dx[4*EXO_LANES + l] = -2*theta1*x57 - x40;
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*(x26*x60 + x59*x61) - x57*theta1*theta1 + x64*(alpha2*x24*x25 + kd1*ref_amp1*ref_freq1*trig1*x18*x51 + kd1*what1*x62 - kd1*x18*x52 - kd1*x41*x62 + kp1*qhat1*x62 - kp1*qhat1*x63 + kp1*ref_amp1*trig0*x18*x51 + kp1*ref_offset1*x18*x51 + ref_amp1*trig0*x37*x62 - ref_offset1*x65 - x38*x65 - x39*x63 - x61);
      dx[6*EXO_LANES + l] = -2*theta2*x66 - x33;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*(x53*x60 + x59*x67) + x64*(-kd2*x19*x51 + kd2*x34*x63 + qhat2*x69 - qhat2*x70 - ref_offset2*x69 + ref_offset2*x70 + what2*x68 + x24*x53 - x31*x69 + x31*x70 + x32*x62 - x32*x63 - x34*x68 - x67) - x66*theta2*theta2;
      dx[8*EXO_LANES + l] = x55;
      dx[9*EXO_LANES + l] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x44) + x45;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2
 */
void exo2_lanes_hgo_do_momentum_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l], plant_l2 = p[3*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l], plant_I2 = p[7*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l], ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double friction_eps = p[47*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l], kp2 = p[19*EXO_LANES + l];
      const double kd1 = p[20*EXO_LANES + l], kd2 = p[21*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l], alpha2 = p[23*EXO_LANES + l];
      const double theta1 = p[24*EXO_LANES + l], theta2 = p[25*EXO_LANES + l];
      const double ref_amp1 = p[26*EXO_LANES + l], ref_amp2 = p[27*EXO_LANES + l];
      const double ref_freq1 = p[28*EXO_LANES + l], ref_freq2 = p[29*EXO_LANES + l];
      const double ref_offset1 = p[30*EXO_LANES + l], ref_offset2 = p[31*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double friction_b1 = p[43*EXO_LANES + l], friction_b2 = p[44*EXO_LANES + l];
      const double friction_fc1 = p[45*EXO_LANES + l], friction_fc2 = p[46*EXO_LANES + l];
      const double tau_max1 = p[48*EXO_LANES + l], tau_max2 = p[49*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], qhat1 = state[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double qhat2 = state[6*EXO_LANES + l], what2 = state[7*EXO_LANES + l], xi1 = state[8*EXO_LANES + l];
      const double xi2 = state[9*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], sin_q1 = trig[4*EXO_LANES + l], cos_q1 = trig[5*EXO_LANES + l];
      const double sin_q2 = trig[6*EXO_LANES + l], cos_q2 = trig[7*EXO_LANES + l], sin_qhat1 = trig[8*EXO_LANES + l];
      const double cos_qhat1 = trig[9*EXO_LANES + l], sin_qhat2 = trig[10*EXO_LANES + l];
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
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x4*x60 + x48*x5;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x48*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x60;
      dx[4*EXO_LANES + l] = -2*theta1*x61 - x43;
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*(x33*x64 + x63*x65) - x61*theta1*theta1 + x68*(alpha2*x31*x32 + kd1*ref_amp1*ref_freq1*trig1*x27*x53 + kd1*what1*x66 - kd1*x27*x54 - kd1*x44*x66 + kp1*qhat1*x66 - kp1*qhat1*x67 + kp1*ref_amp1*trig0*x27*x53 + kp1*ref_offset1*x27*x53 + ref_amp1*trig0*x40*x66 - ref_offset1*x69 - x27*x73 + x31*x71 - x41*x69 - x42*x67 - x65);
      dx[6*EXO_LANES + l] = -2*theta2*x74 - x36;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*(x55*x64 + x63*x75) + x68*(-kd2*x28*x53 + kd2*x37*x67 + qhat2*x77 - qhat2*x78 - ref_offset2*x77 + ref_offset2*x78 + what2*x76 + x31*x55 + x31*x73 - x34*x77 + x34*x78 + x35*x66 - x35*x67 - x37*x76 - x53*x71 - x75) - x74*theta2*theta2;
      dx[8*EXO_LANES + l] = -x72;
      dx[9*EXO_LANES + l] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x23) + x70;
   }
}

/* closed loop, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2
 */
void exo2_lanes_hgo_do_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l], plant_l2 = p[3*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l], plant_I2 = p[7*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l], ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l], kp2 = p[19*EXO_LANES + l];
      const double kd1 = p[20*EXO_LANES + l], kd2 = p[21*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l], alpha2 = p[23*EXO_LANES + l];
      const double theta1 = p[24*EXO_LANES + l], theta2 = p[25*EXO_LANES + l];
      const double ref_amp1 = p[26*EXO_LANES + l], ref_amp2 = p[27*EXO_LANES + l];
      const double ref_freq1 = p[28*EXO_LANES + l], ref_freq2 = p[29*EXO_LANES + l];
      const double ref_offset1 = p[30*EXO_LANES + l], ref_offset2 = p[31*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], qhat1 = state[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double qhat2 = state[6*EXO_LANES + l], what2 = state[7*EXO_LANES + l], xi1 = state[8*EXO_LANES + l];
      const double xi2 = state[9*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], sin_q1 = trig[4*EXO_LANES + l], cos_q1 = trig[5*EXO_LANES + l];
      const double sin_q2 = trig[6*EXO_LANES + l], cos_q2 = trig[7*EXO_LANES + l], sin_qhat1 = trig[8*EXO_LANES + l];
      const double cos_qhat1 = trig[9*EXO_LANES + l], sin_qhat2 = trig[10*EXO_LANES + l];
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
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x4*x54 + x44*x5;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x44*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x54;
      dx[4*EXO_LANES + l] = -2*theta1*x55 - x36;
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*(x25*x58 + x57*x59) - x55*theta1*theta1 + x62*(alpha2*x23*x24 + kd1*ref_amp1*ref_freq1*trig1*x18*x49 + kd1*what1*x60 - kd1*x18*x50 - kd1*x37*x60 + kp1*qhat1*x60 - kp1*qhat1*x61 + kp1*ref_amp1*trig0*x18*x49 + kp1*ref_offset1*x18*x49 + ref_amp1*trig0*x33*x60 - ref_offset1*x63 - x34*x63 - x35*x61 - x59);
      dx[6*EXO_LANES + l] = -2*theta2*x64 - x29;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*(x51*x58 + x57*x65) + x62*(-kd2*x19*x49 + kd2*x30*x61 + qhat2*x67 - qhat2*x68 - ref_offset2*x67 + ref_offset2*x68 + what2*x66 + x23*x51 - x27*x67 + x27*x68 + x28*x60 - x28*x61 - x30*x66 - x65) - x64*theta2*theta2;
      dx[8*EXO_LANES + l] = x53;
      dx[9*EXO_LANES + l] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x40) + x41;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2
 */
void exo2_lanes_hgo_do_momentum_paper_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l], plant_l2 = p[3*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l], plant_I2 = p[7*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l], ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double friction_eps = p[47*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l], kp2 = p[19*EXO_LANES + l];
      const double kd1 = p[20*EXO_LANES + l], kd2 = p[21*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l], alpha2 = p[23*EXO_LANES + l];
      const double theta1 = p[24*EXO_LANES + l], theta2 = p[25*EXO_LANES + l];
      const double ref_amp1 = p[26*EXO_LANES + l], ref_amp2 = p[27*EXO_LANES + l];
      const double ref_freq1 = p[28*EXO_LANES + l], ref_freq2 = p[29*EXO_LANES + l];
      const double ref_offset1 = p[30*EXO_LANES + l], ref_offset2 = p[31*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double friction_b1 = p[43*EXO_LANES + l], friction_b2 = p[44*EXO_LANES + l];
      const double friction_fc1 = p[45*EXO_LANES + l], friction_fc2 = p[46*EXO_LANES + l];
      const double tau_max1 = p[48*EXO_LANES + l], tau_max2 = p[49*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], qhat1 = state[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double qhat2 = state[6*EXO_LANES + l], what2 = state[7*EXO_LANES + l], xi1 = state[8*EXO_LANES + l];
      const double xi2 = state[9*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], sin_q1 = trig[4*EXO_LANES + l], cos_q1 = trig[5*EXO_LANES + l];
      const double sin_q2 = trig[6*EXO_LANES + l], cos_q2 = trig[7*EXO_LANES + l], sin_qhat1 = trig[8*EXO_LANES + l];
      const double cos_qhat1 = trig[9*EXO_LANES + l], sin_qhat2 = trig[10*EXO_LANES + l];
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
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x4*x60 + x48*x5;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x48*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x60;
      dx[4*EXO_LANES + l] = -2*theta1*x61 - x41;
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*(x31*x64 + x63*x65) - x61*theta1*theta1 + x68*(alpha2*x29*x30 + kd1*ref_amp1*ref_freq1*trig1*x26*x53 + kd1*what1*x66 - kd1*x26*x54 - kd1*x42*x66 + kp1*qhat1*x66 - kp1*qhat1*x67 + kp1*ref_amp1*trig0*x26*x53 + kp1*ref_offset1*x26*x53 + ref_amp1*trig0*x38*x66 - ref_offset1*x69 - x26*x72 + x29*x70 - x39*x69 - x40*x67 - x65);
      dx[6*EXO_LANES + l] = -2*theta2*x73 - x34;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*(x55*x64 + x63*x74) + x68*(-kd2*x27*x53 + kd2*x35*x67 + qhat2*x76 - qhat2*x77 - ref_offset2*x76 + ref_offset2*x77 + what2*x75 + x29*x55 + x29*x72 - x32*x76 + x32*x77 + x33*x66 - x33*x67 - x35*x75 - x53*x70 - x74) - x73*theta2*theta2;
      dx[8*EXO_LANES + l] = -x71;
      dx[9*EXO_LANES + l] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x22) - x23 + x31 + x46;
   }
}
