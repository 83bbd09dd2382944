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

/* closed loop, section 6.1: flatness law (18-19) without DO
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 */
void exo2_lanes_nominal_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_I2 = p[7*EXO_LANES + l];
      const double plant_m2 = p[1*EXO_LANES + l];
      const double plant_d2 = p[5*EXO_LANES + l];
      const double x2 = plant_d2*plant_d2;
      const double x3 = plant_m2*x2;
      const double x4 = plant_I2 + x3;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_l1*plant_m2;
      const double x1 = cos_q2*x0;
      const double x5 = x1 + x4;
      const double on = dist_on[l];
      const double tau_load2 = p[41*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l];
      const double x6 = plant_m1*(plant_d1*plant_d1);
      const double x7 = plant_l1*plant_l1;
      const double x8 = plant_m2*x7;
      const double x9 = x2*x7*(plant_m2*plant_m2);
      const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l];
      const double x11 = ctrl_l1*ctrl_m2;
      const double x12 = ctrl_d2*x11;
      const double sin_q2 = trig[2*EXO_LANES + l];
      const double x13 = sin_q2*(q1dot*q1dot);
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double plant_g = p[8*EXO_LANES + l];
      const double x15 = plant_g*plant_m2;
      const double x16 = plant_d2*x14*x15;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x17 = ctrl_d2*ctrl_g*ctrl_m2*x14;
      const double ctrl_I2 = p[16*EXO_LANES + l];
      const double x18 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double kd2 = p[21*EXO_LANES + l];
      const double kp2 = p[19*EXO_LANES + l];
      const double q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double q2d = ref[1*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l], q2d_dot = ref[3*EXO_LANES + l];
      const double x19 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
      const double x20 = cos_q2*x12;
      const double x21 = -x18 - x20;
      const double kd1 = p[20*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double x22 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
      const double k11 = p[32*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double x23 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double plant_l2 = p[3*EXO_LANES + l];
      const double x24 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double k12 = p[33*EXO_LANES + l], k22 = p[35*EXO_LANES + l];
      const double r12 = p[37*EXO_LANES + l], r22 = p[39*EXO_LANES + l];
      const double x25 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x26 = plant_l2*x14;
      const double x27 = x10*(on*(tau_load2 - x23*x24 - x25*x26) - x0*x13 + x12*x13 + x16 - x17 + x18*x19 + x21*x22);
      const double ctrl_I1 = p[15*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l];
      const double x28 = ctrl_g*sin_q1;
      const double x29 = plant_l1*sin_q1;
      const double x30 = sin_q2*(q2dot*q2dot);
      const double x31 = 2*q1dot*q2dot*sin_q2;
      const double x32 = x10*(ctrl_d1*ctrl_m1*x28 + on*(tau_load1 + x23*(cos_q1*plant_l1 + x24) + x25*(x26 + x29)) - plant_d1*plant_g*plant_m1*sin_q1 - x0*x30 + x0*x31 + x11*x28 + x12*x30 - x12*x31 - x15*x29 - x16 + x17 + x19*x21 + x22*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x18 + 2*x20));
      dx[EXO_LANES + l] = x27*x5 + x32*x4;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x27*(plant_I1 + 2*x1 + x4 + x6 + x8) + x32*x5;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.1: flatness law (18-19) without DO
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 */
void exo2_lanes_nominal_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_I2 = p[7*EXO_LANES + l];
      const double plant_m2 = p[1*EXO_LANES + l];
      const double plant_d2 = p[5*EXO_LANES + l];
      const double x2 = plant_d2*plant_d2;
      const double x3 = plant_m2*x2;
      const double x4 = plant_I2 + x3;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_l1*plant_m2;
      const double x1 = cos_q2*x0;
      const double x5 = x1 + x4;
      const double friction_b2 = p[44*EXO_LANES + l];
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double on = dist_on[l];
      const double q2dot = state[3*EXO_LANES + l];
      const double tau_load2 = p[41*EXO_LANES + l];
      const double tau_max2 = p[49*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l];
      const double x6 = plant_m1*(plant_d1*plant_d1);
      const double x7 = plant_l1*plant_l1;
      const double x8 = plant_m2*x7;
      const double x9 = x2*x7*(plant_m2*plant_m2);
      const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
      const double sin_q2 = trig[2*EXO_LANES + l];
      const double x11 = sin_q2*(q1dot*q1dot);
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double plant_g = p[8*EXO_LANES + l];
      const double x13 = plant_g*plant_m2;
      const double x14 = plant_d2*x12*x13;
      const double friction_eps = p[47*EXO_LANES + l];
      const double x15 = 1.0/friction_eps;
      const double k11 = p[32*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double plant_l2 = p[3*EXO_LANES + l];
      const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double k12 = p[33*EXO_LANES + l], k22 = p[35*EXO_LANES + l];
      const double r12 = p[37*EXO_LANES + l], r22 = p[39*EXO_LANES + l];
      const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x19 = plant_l2*x12;
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l];
      const double x20 = ctrl_l1*ctrl_m2;
      const double x21 = ctrl_d2*x20;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x22 = ctrl_d2*ctrl_g*ctrl_m2*x12;
      const double ctrl_I2 = p[16*EXO_LANES + l];
      const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double kd2 = p[21*EXO_LANES + l];
      const double kp2 = p[19*EXO_LANES + l];
      const double q2d = ref[1*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l], q2d_dot = ref[3*EXO_LANES + l];
      const double x24 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
      const double x25 = cos_q2*x21;
      const double x26 = -x23 - x25;
      const double kd1 = p[20*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double x27 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
      const double x28 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x0*x11 + x14 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x15)
      )) + fmin(fmax(x11*x21 - x22 + x23*x24 + x26*x27, -tau_max2), tau_max2));
      const double ctrl_I1 = p[15*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l];
      const double friction_b1 = p[43*EXO_LANES + l];
      const double friction_fc1 = p[45*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l];
      const double tau_max1 = p[48*EXO_LANES + l];
      const double x29 = plant_l1*sin_q1;
      const double x30 = sin_q2*(q2dot*q2dot);
      const double x31 = ctrl_g*sin_q1;
      const double x32 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x29)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x30 - x13*x29 - x14 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x15)
      )) + fmin(fmax(ctrl_d1*ctrl_m1*x31 - 2*q1dot*q2dot*sin_q2*x21 + x20*x31 + x21*x30 + x22 + x24*x26 + x27*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23 + 2*x25), -tau_max1), tau_max1));
      dx[EXO_LANES + l] = x28*x5 + x32*x4;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x28*(plant_I1 + 2*x1 + x4 + x6 + x8) + x32*x5;
   }
}

/* closed loop, section 6.1: flatness law (18-19) without DO
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 */
void exo2_lanes_nominal_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_I2 = p[7*EXO_LANES + l];
      const double plant_m2 = p[1*EXO_LANES + l];
      const double plant_d2 = p[5*EXO_LANES + l];
      const double x2 = plant_d2*plant_d2;
      const double x3 = plant_m2*x2;
      const double x4 = plant_I2 + x3;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_l1*plant_m2;
      const double x1 = cos_q2*x0;
      const double x5 = -x1 - x4;
      const double on = dist_on[l];
      const double tau_load2 = p[41*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l];
      const double x6 = plant_m1*(plant_d1*plant_d1);
      const double x7 = plant_l1*plant_l1;
      const double x8 = plant_m2*x7;
      const double x9 = x2*x7*(plant_m2*plant_m2);
      const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
      const double k11 = p[32*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double x11 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double plant_l2 = p[3*EXO_LANES + l];
      const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double k12 = p[33*EXO_LANES + l], k22 = p[35*EXO_LANES + l];
      const double r12 = p[37*EXO_LANES + l], r22 = p[39*EXO_LANES + l];
      const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x15 = plant_l2*x14;
      const double ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l];
      const double x16 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double kd2 = p[21*EXO_LANES + l];
      const double kp2 = p[19*EXO_LANES + l];
      const double q2d = ref[1*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l], q2d_dot = ref[3*EXO_LANES + l];
      const double x17 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double x18 = ctrl_l1*ctrl_m2;
      const double x19 = ctrl_d2*x18;
      const double x20 = cos_q2*x19;
      const double x21 = x16 + x20;
      const double kd1 = p[20*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double x22 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
      const double x23 = sin_q2*(q1dot*q1dot);
      const double ctrl_g = p[17*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double x24 = plant_g*plant_m2;
      const double x25 = ctrl_d2*ctrl_g*ctrl_m2*x14 - plant_d2*x14*x24;
      const double x26 = x10*(on*(tau_load2 - x11*x12 - x13*x15) - x0*x23 + x16*x17 + x19*x23 + x21*x22 + x25);
      const double ctrl_I1 = p[15*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l];
      const double x27 = plant_l1*sin_q1;
      const double x28 = ctrl_g*sin_q1;
      const double x29 = sin_q2*(q2dot*q2dot);
      const double x30 = 2*q1dot*q2dot*sin_q2;
      const double x31 = x10*(ctrl_d1*ctrl_m1*x28 + on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x27)) - plant_d1*plant_g*plant_m1*sin_q1 - x0*x29 + x0*x30 + x17*x21 + x18*x28 + x19*x29 - x19*x30 + x22*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x16 + 2*x20) - x24*x27 + x25);
      dx[EXO_LANES + l] = x26*x5 + x31*x4;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x26*(plant_I1 + 2*x1 + x4 + x6 + x8) + x31*x5;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.1: flatness law (18-19) without DO
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 */
void exo2_lanes_nominal_paper_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_I2 = p[7*EXO_LANES + l];
      const double plant_m2 = p[1*EXO_LANES + l];
      const double plant_d2 = p[5*EXO_LANES + l];
      const double x2 = plant_d2*plant_d2;
      const double x3 = plant_m2*x2;
      const double x4 = plant_I2 + x3;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_l1*plant_m2;
      const double x1 = cos_q2*x0;
      const double x5 = -x1 - x4;
      const double friction_b2 = p[44*EXO_LANES + l];
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double on = dist_on[l];
      const double q2dot = state[3*EXO_LANES + l];
      const double tau_load2 = p[41*EXO_LANES + l];
      const double tau_max2 = p[49*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l];
      const double x6 = plant_m1*(plant_d1*plant_d1);
      const double x7 = plant_l1*plant_l1;
      const double x8 = plant_m2*x7;
      const double x9 = x2*x7*(plant_m2*plant_m2);
      const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
      const double sin_q2 = trig[2*EXO_LANES + l];
      const double x11 = sin_q2*(q1dot*q1dot);
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double plant_g = p[8*EXO_LANES + l];
      const double x13 = plant_g*plant_m2;
      const double x14 = plant_d2*x12*x13;
      const double friction_eps = p[47*EXO_LANES + l];
      const double x15 = 1.0/friction_eps;
      const double k11 = p[32*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double plant_l2 = p[3*EXO_LANES + l];
      const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double k12 = p[33*EXO_LANES + l], k22 = p[35*EXO_LANES + l];
      const double r12 = p[37*EXO_LANES + l], r22 = p[39*EXO_LANES + l];
      const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x19 = plant_l2*x12;
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l];
      const double x20 = ctrl_l1*ctrl_m2;
      const double x21 = ctrl_d2*x20;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x22 = ctrl_d2*ctrl_g*ctrl_m2*x12;
      const double ctrl_I2 = p[16*EXO_LANES + l];
      const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double kd2 = p[21*EXO_LANES + l];
      const double kp2 = p[19*EXO_LANES + l];
      const double q2d = ref[1*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l], q2d_dot = ref[3*EXO_LANES + l];
      const double x24 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
      const double x25 = cos_q2*x21;
      const double x26 = x23 + x25;
      const double kd1 = p[20*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double x27 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
      const double x28 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x0*x11 - x14 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x15)
      )) + fmin(fmax(x11*x21 + x22 + x23*x24 + x26*x27, -tau_max2), tau_max2));
      const double ctrl_I1 = p[15*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l];
      const double friction_b1 = p[43*EXO_LANES + l];
      const double friction_fc1 = p[45*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l];
      const double tau_max1 = p[48*EXO_LANES + l];
      const double x29 = plant_l1*sin_q1;
      const double x30 = sin_q2*(q2dot*q2dot);
      const double x31 = ctrl_g*sin_q1;
      const double x32 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x29)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x30 - x13*x29 - x14 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x15)
      )) + fmin(fmax(ctrl_d1*ctrl_m1*x31 - 2*q1dot*q2dot*sin_q2*x21 + x20*x31 + x21*x30 + x22 + x24*x26 + x27*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23 + 2*x25), -tau_max1), tau_max1));
      dx[EXO_LANES + l] = x28*x5 + x32*x4;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x28*(plant_I1 + 2*x1 + x4 + x6 + x8) + x32*x5;
   }
}

/* closed loop, section 6.2: flatness law with DO (12), full state
 *   in[6]: q1, q1dot, q2, q2dot, z1, z2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 */
void exo2_lanes_do_full_state_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_I2 = p[7*EXO_LANES + l];
      const double plant_m2 = p[1*EXO_LANES + l];
      const double plant_d2 = p[5*EXO_LANES + l];
      const double x2 = plant_d2*plant_d2;
      const double x3 = plant_m2*x2;
      const double x4 = plant_I2 + x3;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_l1*plant_m2;
      const double x1 = cos_q2*x0;
      const double x5 = x1 + x4;
      const double on = dist_on[l];
      const double tau_load2 = p[41*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l];
      const double x6 = plant_m1*(plant_d1*plant_d1);
      const double x7 = plant_l1*plant_l1;
      const double x8 = plant_m2*x7;
      const double x9 = x2*x7*(plant_m2*plant_m2);
      const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l];
      const double x11 = ctrl_l1*ctrl_m2;
      const double x12 = ctrl_d2*x11;
      const double sin_q2 = trig[2*EXO_LANES + l];
      const double x13 = sin_q2*(q1dot*q1dot);
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double plant_g = p[8*EXO_LANES + l];
      const double x15 = plant_g*plant_m2;
      const double x16 = plant_d2*x14*x15;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x17 = ctrl_d2*ctrl_g*ctrl_m2*x14;
      const double ctrl_I2 = p[16*EXO_LANES + l];
      const double x18 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double kd2 = p[21*EXO_LANES + l];
      const double kp2 = p[19*EXO_LANES + l];
      const double q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l], z2 = state[5*EXO_LANES + l];
      const double q2d = ref[1*EXO_LANES + l], q2d_dot = ref[3*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l];
      const double alpha2 = p[23*EXO_LANES + l];
      const double x19 = alpha2*q2dot + z2;
      const double x20 = -q2d_ddot + x19;
      const double x21 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) - x20;
      const double x22 = cos_q2*x12;
      const double x23 = -x18 - x22;
      const double kd1 = p[20*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], z1 = state[4*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l];
      const double x24 = alpha1*q1dot + z1;
      const double x25 = -q1d_ddot + x24;
      const double x26 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) - x25;
      const double k11 = p[32*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double x27 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double plant_l2 = p[3*EXO_LANES + l];
      const double x28 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double k12 = p[33*EXO_LANES + l], k22 = p[35*EXO_LANES + l];
      const double r12 = p[37*EXO_LANES + l], r22 = p[39*EXO_LANES + l];
      const double x29 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x30 = plant_l2*x14;
      const double x31 = x10*(on*(tau_load2 - x27*x28 - x29*x30) - x0*x13 + x12*x13 + x16 - x17 + x18*x21 + x23*x26);
      const double ctrl_I1 = p[15*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l];
      const double x32 = ctrl_g*sin_q1;
      const double x33 = plant_l1*sin_q1;
      const double x34 = sin_q2*(q2dot*q2dot);
      const double x35 = 2*q1dot*q2dot*sin_q2;
      const double x36 = x10*(ctrl_d1*ctrl_m1*x32 + on*(tau_load1 + x27*(cos_q1*plant_l1 + x28) + x29*(x30 + x33)) - plant_d1*plant_g*plant_m1*sin_q1 - x0*x34 + x0*x35 + x11*x32 + x12*x34 - x12*x35 - x15*x33 - x16 + x17 + x21*x23 + x26*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x18 + 2*x22));
      dx[EXO_LANES + l] = x31*x5 + x36*x4;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x31*(plant_I1 + 2*x1 + x4 + x6 + x8) + x36*x5;
      dx[4*EXO_LANES + l] = -alpha1*x24 - alpha1*(kd1*q1d_dot - kd1*q1dot - kp1*q1 + kp1*q1d - x25);
      dx[5*EXO_LANES + l] = -alpha2*x19 - alpha2*(kd2*q2d_dot - kd2*q2dot - kp2*q2 + kp2*q2d - x20);
   }
}

/* closed loop, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   in[6]: q1, q1dot, q2, q2dot, z1, z2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 */
void exo2_lanes_do_full_state_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_I2 = p[7*EXO_LANES + l];
      const double plant_m2 = p[1*EXO_LANES + l];
      const double plant_d2 = p[5*EXO_LANES + l];
      const double x2 = plant_d2*plant_d2;
      const double x3 = plant_m2*x2;
      const double x4 = plant_I2 + x3;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_l1*plant_m2;
      const double x1 = cos_q2*x0;
      const double x5 = x1 + x4;
      const double friction_b2 = p[44*EXO_LANES + l];
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double on = dist_on[l];
      const double q2dot = state[3*EXO_LANES + l];
      const double tau_load2 = p[41*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l];
      const double x6 = plant_m1*(plant_d1*plant_d1);
      const double x7 = plant_l1*plant_l1;
      const double x8 = plant_m2*x7;
      const double x9 = x2*x7*(plant_m2*plant_m2);
      const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
      const double sin_q2 = trig[2*EXO_LANES + l];
      const double x11 = sin_q2*(q1dot*q1dot);
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double plant_g = p[8*EXO_LANES + l];
      const double x13 = plant_g*plant_m2;
      const double x14 = plant_d2*x12*x13;
      const double friction_eps = p[47*EXO_LANES + l];
      const double x15 = 1.0/friction_eps;
      const double k11 = p[32*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double plant_l2 = p[3*EXO_LANES + l];
      const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double k12 = p[33*EXO_LANES + l], k22 = p[35*EXO_LANES + l];
      const double r12 = p[37*EXO_LANES + l], r22 = p[39*EXO_LANES + l];
      const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x19 = plant_l2*x12;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l];
      const double x20 = ctrl_l1*ctrl_m2;
      const double x21 = ctrl_d2*x20;
      const double x22 = x11*x21;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x23 = ctrl_d2*ctrl_g*ctrl_m2*x12;
      const double ctrl_I2 = p[16*EXO_LANES + l];
      const double x24 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double kd2 = p[21*EXO_LANES + l];
      const double kp2 = p[19*EXO_LANES + l];
      const double q2d = ref[1*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l], q2d_dot = ref[3*EXO_LANES + l];
      const double alpha2 = p[23*EXO_LANES + l];
      const double z2 = state[5*EXO_LANES + l];
      const double x25 = alpha2*q2dot + z2;
      const double x26 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot - x25;
      const double x27 = cos_q2*x21;
      const double x28 = -x24 - x27;
      const double kd1 = p[20*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l];
      const double z1 = state[4*EXO_LANES + l];
      const double x29 = alpha1*q1dot + z1;
      const double x30 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot - x29;
      const double x31 = fmin(fmax(x22 - x23 + x24*x26 + x28*x30, -tau_max2), tau_max2);
      const double x32 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x0*x11 + x14 + x31 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x15)
      )));
      const double friction_b1 = p[43*EXO_LANES + l];
      const double friction_fc1 = p[45*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l];
      const double x33 = plant_l1*sin_q1;
      const double x34 = sin_q2*(q2dot*q2dot);
      const double tau_max1 = p[48*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l];
      const double x35 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x24 + 2*x27;
      const double x36 = ctrl_g*sin_q1;
      const double x37 = ctrl_d1*ctrl_m1*x36 - 2*q1dot*q2dot*sin_q2*x21 + x20*x36 + x21*x34 + x23;
      const double x38 = -fmin(fmax(x26*x28 + x30*x35 + x37, -tau_max1), tau_max1);
      const double x39 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x33)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x34 - x13*x33 - x14 - x38 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x15)
      )));
      dx[EXO_LANES + l] = x32*x5 + x39*x4;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x32*(plant_I1 + 2*x1 + x4 + x6 + x8) + x39*x5;
      const double x40 = 1.0/(x24*x35 - (x28*x28));
      const double x41 = -x22 + x23 + x31;
      const double x42 = -x37 - x38;
      dx[4*EXO_LANES + l] = -alpha1*x29 - alpha1*x40*(x24*x42 - x28*x41);
      dx[5*EXO_LANES + l] = -alpha2*x25 - alpha2*x40*(-x28*x42 + x35*x41);
   }
}

/* closed loop, section 6.2: flatness law with DO (12), full state
 *   in[6]: q1, q1dot, q2, q2dot, z1, z2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 */
void exo2_lanes_do_full_state_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_I2 = p[7*EXO_LANES + l];
      const double plant_m2 = p[1*EXO_LANES + l];
      const double plant_d2 = p[5*EXO_LANES + l];
      const double x2 = plant_d2*plant_d2;
      const double x3 = plant_m2*x2;
      const double x4 = plant_I2 + x3;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_l1*plant_m2;
      const double x1 = cos_q2*x0;
      const double x5 = -x1 - x4;
      const double on = dist_on[l];
      const double tau_load2 = p[41*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l];
      const double x6 = plant_m1*(plant_d1*plant_d1);
      const double x7 = plant_l1*plant_l1;
      const double x8 = plant_m2*x7;
      const double x9 = x2*x7*(plant_m2*plant_m2);
      const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
      const double k11 = p[32*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double x11 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double plant_l2 = p[3*EXO_LANES + l];
      const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double k12 = p[33*EXO_LANES + l], k22 = p[35*EXO_LANES + l];
      const double r12 = p[37*EXO_LANES + l], r22 = p[39*EXO_LANES + l];
      const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x15 = plant_l2*x14;
      const double ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l];
      const double x16 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double kd2 = p[21*EXO_LANES + l];
      const double kp2 = p[19*EXO_LANES + l];
      const double q2d = ref[1*EXO_LANES + l], q2d_dot = ref[3*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l];
      const double alpha2 = p[23*EXO_LANES + l];
      const double z2 = state[5*EXO_LANES + l];
      const double x17 = alpha2*q2dot + z2;
      const double x18 = -q2d_ddot + x17;
      const double x19 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) - x18;
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double x20 = ctrl_l1*ctrl_m2;
      const double x21 = ctrl_d2*x20;
      const double x22 = cos_q2*x21;
      const double x23 = x16 + x22;
      const double kd1 = p[20*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l];
      const double z1 = state[4*EXO_LANES + l];
      const double x24 = alpha1*q1dot + z1;
      const double x25 = -q1d_ddot + x24;
      const double x26 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) - x25;
      const double x27 = sin_q2*(q1dot*q1dot);
      const double ctrl_g = p[17*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double x28 = plant_g*plant_m2;
      const double x29 = ctrl_d2*ctrl_g*ctrl_m2*x14 - plant_d2*x14*x28;
      const double x30 = x10*(on*(tau_load2 - x11*x12 - x13*x15) - x0*x27 + x16*x19 + x21*x27 + x23*x26 + x29);
      const double ctrl_I1 = p[15*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l];
      const double x31 = plant_l1*sin_q1;
      const double x32 = ctrl_g*sin_q1;
      const double x33 = sin_q2*(q2dot*q2dot);
      const double x34 = 2*q1dot*q2dot*sin_q2;
      const double x35 = x10*(ctrl_d1*ctrl_m1*x32 + on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x31)) - plant_d1*plant_g*plant_m1*sin_q1 - x0*x33 + x0*x34 + x19*x23 + x20*x32 + x21*x33 - x21*x34 + x26*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x16 + 2*x22) - x28*x31 + x29);
      dx[EXO_LANES + l] = x30*x5 + x35*x4;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x30*(plant_I1 + 2*x1 + x4 + x6 + x8) + x35*x5;
      dx[4*EXO_LANES + l] = -alpha1*x24 - alpha1*(kd1*q1d_dot - kd1*q1dot - kp1*q1 + kp1*q1d - x25);
      dx[5*EXO_LANES + l] = -alpha2*x17 - alpha2*(kd2*q2d_dot - kd2*q2dot - kp2*q2 + kp2*q2d - x18);
   }
}

/* closed loop, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   in[6]: q1, q1dot, q2, q2dot, z1, z2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 */
void exo2_lanes_do_full_state_paper_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_I2 = p[7*EXO_LANES + l];
      const double plant_m2 = p[1*EXO_LANES + l];
      const double plant_d2 = p[5*EXO_LANES + l];
      const double x2 = plant_d2*plant_d2;
      const double x3 = plant_m2*x2;
      const double x4 = plant_I2 + x3;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_l1*plant_m2;
      const double x1 = cos_q2*x0;
      const double x5 = -x1 - x4;
      const double friction_b2 = p[44*EXO_LANES + l];
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double on = dist_on[l];
      const double q2dot = state[3*EXO_LANES + l];
      const double tau_load2 = p[41*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l];
      const double x6 = plant_m1*(plant_d1*plant_d1);
      const double x7 = plant_l1*plant_l1;
      const double x8 = plant_m2*x7;
      const double x9 = x2*x7*(plant_m2*plant_m2);
      const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
      const double sin_q2 = trig[2*EXO_LANES + l];
      const double x11 = sin_q2*(q1dot*q1dot);
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double plant_g = p[8*EXO_LANES + l];
      const double x13 = plant_g*plant_m2;
      const double x14 = plant_d2*x12*x13;
      const double friction_eps = p[47*EXO_LANES + l];
      const double x15 = 1.0/friction_eps;
      const double k11 = p[32*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double plant_l2 = p[3*EXO_LANES + l];
      const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double k12 = p[33*EXO_LANES + l], k22 = p[35*EXO_LANES + l];
      const double r12 = p[37*EXO_LANES + l], r22 = p[39*EXO_LANES + l];
      const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x19 = plant_l2*x12;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l];
      const double x20 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double kd2 = p[21*EXO_LANES + l];
      const double kp2 = p[19*EXO_LANES + l];
      const double q2d = ref[1*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l], q2d_dot = ref[3*EXO_LANES + l];
      const double alpha2 = p[23*EXO_LANES + l];
      const double z2 = state[5*EXO_LANES + l];
      const double x21 = alpha2*q2dot + z2;
      const double x22 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot - x21;
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double x23 = ctrl_l1*ctrl_m2;
      const double x24 = ctrl_d2*x23;
      const double x25 = cos_q2*x24;
      const double x26 = x20 + x25;
      const double kd1 = p[20*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l];
      const double z1 = state[4*EXO_LANES + l];
      const double x27 = alpha1*q1dot + z1;
      const double x28 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot - x27;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x29 = ctrl_d2*ctrl_g*ctrl_m2*x12;
      const double x30 = x11*x24 + x29;
      const double x31 = -fmin(fmax(x20*x22 + x26*x28 + x30, -tau_max2), tau_max2);
      const double x32 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x0*x11 - x14 - x31 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x15)
      )));
      const double friction_b1 = p[43*EXO_LANES + l];
      const double friction_fc1 = p[45*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l];
      const double x33 = plant_l1*sin_q1;
      const double x34 = sin_q2*(q2dot*q2dot);
      const double tau_max1 = p[48*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l];
      const double x35 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x20 + 2*x25;
      const double x36 = ctrl_g*sin_q1;
      const double x37 = ctrl_d1*ctrl_m1*x36 - 2*q1dot*q2dot*sin_q2*x24 + x23*x36 + x24*x34 + x29;
      const double x38 = -fmin(fmax(x22*x26 + x28*x35 + x37, -tau_max1), tau_max1);
      const double x39 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x33)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x34 - x13*x33 - x14 - x38 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x15)
      )));
      dx[EXO_LANES + l] = x32*x5 + x39*x4;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x32*(plant_I1 + 2*x1 + x4 + x6 + x8) + x39*x5;
      const double x40 = 1.0/(x20*x35 - (x26*x26));
      const double x41 = -x30 - x31;
      const double x42 = -x37 - x38;
      dx[4*EXO_LANES + l] = -alpha1*x27 - alpha1*x40*(x20*x42 - x26*x41);
      dx[5*EXO_LANES + l] = -alpha2*x21 - alpha2*x40*(-x26*x42 + x35*x41);
   }
}

/* closed loop, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 */
void exo2_lanes_hgo_do_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_I2 = p[7*EXO_LANES + l];
      const double plant_m2 = p[1*EXO_LANES + l];
      const double plant_d2 = p[5*EXO_LANES + l];
      const double x2 = plant_d2*plant_d2;
      const double x3 = plant_m2*x2;
      const double x4 = plant_I2 + x3;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_l1*plant_m2;
      const double x1 = cos_q2*x0;
      const double x5 = x1 + x4;
      const double on = dist_on[l];
      const double tau_load2 = p[41*EXO_LANES + l];
      const double what1 = state[5*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l];
      const double x6 = plant_m1*(plant_d1*plant_d1);
      const double x7 = plant_l1*plant_l1;
      const double x8 = plant_m2*x7;
      const double x9 = x2*x7*(plant_m2*plant_m2);
      const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
      const double sin_qhat2 = trig[6*EXO_LANES + l];
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l];
      const double x11 = ctrl_l1*ctrl_m2;
      const double x12 = ctrl_d2*x11;
      const double x13 = sin_qhat2*x12;
      const double sin_q2 = trig[2*EXO_LANES + l];
      const double x14 = sin_q2*x0;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x15 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double plant_g = p[8*EXO_LANES + l];
      const double x16 = plant_g*plant_m2;
      const double x17 = plant_d2*x15*x16;
      const double cos_qhat1 = trig[5*EXO_LANES + l], cos_qhat2 = trig[7*EXO_LANES + l];
      const double sin_qhat1 = trig[4*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x18 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
      const double ctrl_I2 = p[16*EXO_LANES + l];
      const double x19 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double kd2 = p[21*EXO_LANES + l];
      const double kp2 = p[19*EXO_LANES + l];
      const double q2d = ref[1*EXO_LANES + l], q2d_dot = ref[3*EXO_LANES + l];
      const double what2 = state[7*EXO_LANES + l];
      const double x20 = -what2;
      const double qhat2 = state[6*EXO_LANES + l];
      const double x21 = -qhat2;
      const double q2d_ddot = ref[5*EXO_LANES + l];
      const double alpha2 = p[23*EXO_LANES + l];
      const double z2 = state[9*EXO_LANES + l];
      const double x22 = alpha2*what2 + z2;
      const double x23 = -q2d_ddot + x22;
      const double x24 = -kd2*(-q2d_dot - x20) - kp2*(-q2d - x21) - x23;
      const double x25 = cos_qhat2*x12;
      const double x26 = -x19 - x25;
      const double kd1 = p[20*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double x27 = -what1;
      const double qhat1 = state[4*EXO_LANES + l];
      const double x28 = -qhat1;
      const double q1d_ddot = ref[4*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l];
      const double z1 = state[8*EXO_LANES + l];
      const double x29 = alpha1*what1 + z1;
      const double x30 = -q1d_ddot + x29;
      const double x31 = -kd1*(-q1d_dot - x27) - kp1*(-q1d - x28) - x30;
      const double k11 = p[32*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double x32 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double plant_l2 = p[3*EXO_LANES + l];
      const double x33 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double k12 = p[33*EXO_LANES + l], k22 = p[35*EXO_LANES + l];
      const double r12 = p[37*EXO_LANES + l], r22 = p[39*EXO_LANES + l];
      const double x34 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x35 = plant_l2*x15;
      const double x36 = x10*(on*(tau_load2 - x32*x33 - x34*x35) + x13*(what1*what1) - x14*q1dot*q1dot + x17 - x18 + x19*x24 + x26*x31);
      const double ctrl_I1 = p[15*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l];
      const double x37 = ctrl_g*sin_qhat1;
      const double x38 = plant_l1*sin_q1;
      const double x39 = x10*(ctrl_d1*ctrl_m1*x37 + on*(tau_load1 + x32*(cos_q1*plant_l1 + x33) + x34*(x35 + x38)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*q1dot*q2dot*x14 - 2*what1*what2*x13 + x11*x37 + x13*(what2*what2) - x14*q2dot*q2dot - x16*x38 - x17 + x18 + x24*x26 + x31*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x19 + 2*x25));
      dx[EXO_LANES + l] = x36*x5 + x39*x4;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x36*(plant_I1 + 2*x1 + x4 + x6 + x8) + x39*x5;
      const double theta1 = p[24*EXO_LANES + l];
      const double x40 = -q1 - x28;
      dx[4*EXO_LANES + l] = -2*theta1*x40 - x27;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double x41 = -kd1*q1d_dot + kd1*what1 - kp1*q1d + kp1*qhat1 + x30;
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*x29 - x40*theta1*theta1 - x41;
      const double theta2 = p[25*EXO_LANES + l];
      const double x42 = -q2 - x21;
      dx[6*EXO_LANES + l] = -2*theta2*x42 - x20;
      const double x43 = -kd2*q2d_dot + kd2*what2 - kp2*q2d + kp2*qhat2 + x23;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x22 - x42*theta2*theta2 - x43;
      dx[8*EXO_LANES + l] = -alpha1*x29 + alpha1*x41;
      dx[9*EXO_LANES + l] = -alpha2*x22 + alpha2*x43;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 */
void exo2_lanes_hgo_do_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_I2 = p[7*EXO_LANES + l];
      const double plant_m2 = p[1*EXO_LANES + l];
      const double plant_d2 = p[5*EXO_LANES + l];
      const double x2 = plant_d2*plant_d2;
      const double x3 = plant_m2*x2;
      const double x4 = plant_I2 + x3;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_l1*plant_m2;
      const double x1 = cos_q2*x0;
      const double x5 = x1 + x4;
      const double friction_b2 = p[44*EXO_LANES + l];
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double on = dist_on[l];
      const double q2dot = state[3*EXO_LANES + l];
      const double tau_load2 = p[41*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l];
      const double x6 = plant_m1*(plant_d1*plant_d1);
      const double x7 = plant_l1*plant_l1;
      const double x8 = plant_m2*x7;
      const double x9 = x2*x7*(plant_m2*plant_m2);
      const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
      const double sin_q2 = trig[2*EXO_LANES + l];
      const double x11 = sin_q2*x0;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double plant_g = p[8*EXO_LANES + l];
      const double x13 = plant_g*plant_m2;
      const double x14 = plant_d2*x12*x13;
      const double friction_eps = p[47*EXO_LANES + l];
      const double x15 = 1.0/friction_eps;
      const double k11 = p[32*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double plant_l2 = p[3*EXO_LANES + l];
      const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double k12 = p[33*EXO_LANES + l], k22 = p[35*EXO_LANES + l];
      const double r12 = p[37*EXO_LANES + l], r22 = p[39*EXO_LANES + l];
      const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x19 = plant_l2*x12;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double what1 = state[5*EXO_LANES + l];
      const double sin_qhat2 = trig[6*EXO_LANES + l];
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l];
      const double x20 = ctrl_l1*ctrl_m2;
      const double x21 = ctrl_d2*x20;
      const double x22 = sin_qhat2*x21;
      const double x23 = x22*(what1*what1);
      const double cos_qhat1 = trig[5*EXO_LANES + l], cos_qhat2 = trig[7*EXO_LANES + l];
      const double sin_qhat1 = trig[4*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x24 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
      const double ctrl_I2 = p[16*EXO_LANES + l];
      const double x25 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double kd2 = p[21*EXO_LANES + l];
      const double kp2 = p[19*EXO_LANES + l];
      const double q2d = ref[1*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l], q2d_dot = ref[3*EXO_LANES + l];
      const double what2 = state[7*EXO_LANES + l];
      const double x26 = -what2;
      const double qhat2 = state[6*EXO_LANES + l];
      const double x27 = -qhat2;
      const double alpha2 = p[23*EXO_LANES + l];
      const double z2 = state[9*EXO_LANES + l];
      const double x28 = alpha2*what2 + z2;
      const double x29 = -kd2*(-q2d_dot - x26) - kp2*(-q2d - x27) + q2d_ddot - x28;
      const double x30 = cos_qhat2*x21;
      const double x31 = -x25 - x30;
      const double kd1 = p[20*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double x32 = -what1;
      const double qhat1 = state[4*EXO_LANES + l];
      const double x33 = -qhat1;
      const double alpha1 = p[22*EXO_LANES + l];
      const double z1 = state[8*EXO_LANES + l];
      const double x34 = alpha1*what1 + z1;
      const double x35 = -kd1*(-q1d_dot - x32) - kp1*(-q1d - x33) + q1d_ddot - x34;
      const double x36 = fmin(fmax(x23 - x24 + x25*x29 + x31*x35, -tau_max2), tau_max2);
      const double x37 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x11*q1dot*q1dot + x14 + x36 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x15)
      )));
      const double friction_b1 = p[43*EXO_LANES + l];
      const double friction_fc1 = p[45*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l];
      const double x38 = plant_l1*sin_q1;
      const double tau_max1 = p[48*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l];
      const double x39 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x25 + 2*x30;
      const double x40 = ctrl_g*sin_qhat1;
      const double x41 = ctrl_d1*ctrl_m1*x40 - 2*what1*what2*x22 + x20*x40 + x22*(what2*what2) + x24;
      const double x42 = -fmin(fmax(x29*x31 + x35*x39 + x41, -tau_max1), tau_max1);
      const double x43 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x38)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x38 - x14 - x42 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x15)
      )));
      dx[EXO_LANES + l] = x37*x5 + x4*x43;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x37*(plant_I1 + 2*x1 + x4 + x6 + x8) + x43*x5;
      const double theta1 = p[24*EXO_LANES + l];
      const double x44 = -q1 - x33;
      dx[4*EXO_LANES + l] = -2*theta1*x44 - x32;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double x45 = 1.0/(x25*x39 - (x31*x31));
      const double x46 = -x23 + x24 + x36;
      const double x47 = -x41 - x42;
      const double x48 = x45*(x25*x47 - x31*x46);
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*x34 - x44*theta1*theta1 + x48;
      const double theta2 = p[25*EXO_LANES + l];
      const double x49 = -q2 - x27;
      dx[6*EXO_LANES + l] = -2*theta2*x49 - x26;
      const double x50 = x45*(-x31*x47 + x39*x46);
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x28 - x49*theta2*theta2 + x50;
      dx[8*EXO_LANES + l] = -alpha1*x34 - alpha1*x48;
      dx[9*EXO_LANES + l] = -alpha2*x28 - alpha2*x50;
   }
}

/* closed loop, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 */
void exo2_lanes_hgo_do_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_I2 = p[7*EXO_LANES + l];
      const double plant_m2 = p[1*EXO_LANES + l];
      const double plant_d2 = p[5*EXO_LANES + l];
      const double x2 = plant_d2*plant_d2;
      const double x3 = plant_m2*x2;
      const double x4 = plant_I2 + x3;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_l1*plant_m2;
      const double x1 = cos_q2*x0;
      const double x5 = -x1 - x4;
      const double on = dist_on[l];
      const double tau_load2 = p[41*EXO_LANES + l];
      const double what1 = state[5*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l];
      const double x6 = plant_m1*(plant_d1*plant_d1);
      const double x7 = plant_l1*plant_l1;
      const double x8 = plant_m2*x7;
      const double x9 = x2*x7*(plant_m2*plant_m2);
      const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
      const double k11 = p[32*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double x11 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double plant_l2 = p[3*EXO_LANES + l];
      const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double k12 = p[33*EXO_LANES + l], k22 = p[35*EXO_LANES + l];
      const double r12 = p[37*EXO_LANES + l], r22 = p[39*EXO_LANES + l];
      const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x15 = plant_l2*x14;
      const double ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l];
      const double x16 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double kd2 = p[21*EXO_LANES + l];
      const double kp2 = p[19*EXO_LANES + l];
      const double q2d = ref[1*EXO_LANES + l], q2d_dot = ref[3*EXO_LANES + l];
      const double what2 = state[7*EXO_LANES + l];
      const double x17 = -what2;
      const double qhat2 = state[6*EXO_LANES + l];
      const double x18 = -qhat2;
      const double q2d_ddot = ref[5*EXO_LANES + l];
      const double alpha2 = p[23*EXO_LANES + l];
      const double z2 = state[9*EXO_LANES + l];
      const double x19 = alpha2*what2 + z2;
      const double x20 = -q2d_ddot + x19;
      const double x21 = -kd2*(-q2d_dot - x17) - kp2*(-q2d - x18) - x20;
      const double cos_qhat2 = trig[7*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double x22 = ctrl_l1*ctrl_m2;
      const double x23 = ctrl_d2*x22;
      const double x24 = cos_qhat2*x23;
      const double x25 = x16 + x24;
      const double kd1 = p[20*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double x26 = -what1;
      const double qhat1 = state[4*EXO_LANES + l];
      const double x27 = -qhat1;
      const double q1d_ddot = ref[4*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l];
      const double z1 = state[8*EXO_LANES + l];
      const double x28 = alpha1*what1 + z1;
      const double x29 = -q1d_ddot + x28;
      const double x30 = -kd1*(-q1d_dot - x26) - kp1*(-q1d - x27) - x29;
      const double sin_qhat2 = trig[6*EXO_LANES + l];
      const double x31 = sin_qhat2*x23;
      const double x32 = sin_q2*x0;
      const double cos_qhat1 = trig[5*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double x33 = plant_g*plant_m2;
      const double x34 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1) - plant_d2*x14*x33;
      const double x35 = x10*(on*(tau_load2 - x11*x12 - x13*x15) + x16*x21 + x25*x30 + x31*(what1*what1) - x32*q1dot*q1dot + x34);
      const double ctrl_I1 = p[15*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l];
      const double x36 = plant_l1*sin_q1;
      const double x37 = ctrl_g*sin_qhat1;
      const double x38 = x10*(ctrl_d1*ctrl_m1*x37 + on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x36)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*q1dot*q2dot*x32 - 2*what1*what2*x31 + x21*x25 + x22*x37 + x30*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x16 + 2*x24) + x31*(what2*what2) - x32*q2dot*q2dot - x33*x36 + x34);
      dx[EXO_LANES + l] = x35*x5 + x38*x4;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x35*(plant_I1 + 2*x1 + x4 + x6 + x8) + x38*x5;
      const double theta1 = p[24*EXO_LANES + l];
      const double x39 = -q1 - x27;
      dx[4*EXO_LANES + l] = -2*theta1*x39 - x26;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double x40 = -kd1*q1d_dot + kd1*what1 - kp1*q1d + kp1*qhat1 + x29;
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*x28 - x39*theta1*theta1 - x40;
      const double theta2 = p[25*EXO_LANES + l];
      const double x41 = -q2 - x18;
      dx[6*EXO_LANES + l] = -2*theta2*x41 - x17;
      const double x42 = -kd2*q2d_dot + kd2*what2 - kp2*q2d + kp2*qhat2 + x20;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x19 - x41*theta2*theta2 - x42;
      dx[8*EXO_LANES + l] = -alpha1*x28 + alpha1*x40;
      dx[9*EXO_LANES + l] = -alpha2*x19 + alpha2*x42;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 */
void exo2_lanes_hgo_do_paper_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_I2 = p[7*EXO_LANES + l];
      const double plant_m2 = p[1*EXO_LANES + l];
      const double plant_d2 = p[5*EXO_LANES + l];
      const double x2 = plant_d2*plant_d2;
      const double x3 = plant_m2*x2;
      const double x4 = plant_I2 + x3;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_l1*plant_m2;
      const double x1 = cos_q2*x0;
      const double x5 = -x1 - x4;
      const double friction_b2 = p[44*EXO_LANES + l];
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double on = dist_on[l];
      const double q2dot = state[3*EXO_LANES + l];
      const double tau_load2 = p[41*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l];
      const double x6 = plant_m1*(plant_d1*plant_d1);
      const double x7 = plant_l1*plant_l1;
      const double x8 = plant_m2*x7;
      const double x9 = x2*x7*(plant_m2*plant_m2);
      const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
      const double sin_q2 = trig[2*EXO_LANES + l];
      const double x11 = sin_q2*x0;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double plant_g = p[8*EXO_LANES + l];
      const double x13 = plant_g*plant_m2;
      const double x14 = plant_d2*x12*x13;
      const double friction_eps = p[47*EXO_LANES + l];
      const double x15 = 1.0/friction_eps;
      const double k11 = p[32*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double plant_l2 = p[3*EXO_LANES + l];
      const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double k12 = p[33*EXO_LANES + l], k22 = p[35*EXO_LANES + l];
      const double r12 = p[37*EXO_LANES + l], r22 = p[39*EXO_LANES + l];
      const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x19 = plant_l2*x12;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l];
      const double x20 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double kd2 = p[21*EXO_LANES + l];
      const double kp2 = p[19*EXO_LANES + l];
      const double q2d = ref[1*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l], q2d_dot = ref[3*EXO_LANES + l];
      const double what2 = state[7*EXO_LANES + l];
      const double x21 = -what2;
      const double qhat2 = state[6*EXO_LANES + l];
      const double x22 = -qhat2;
      const double alpha2 = p[23*EXO_LANES + l];
      const double z2 = state[9*EXO_LANES + l];
      const double x23 = alpha2*what2 + z2;
      const double x24 = -kd2*(-q2d_dot - x21) - kp2*(-q2d - x22) + q2d_ddot - x23;
      const double cos_qhat2 = trig[7*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double x25 = ctrl_l1*ctrl_m2;
      const double x26 = ctrl_d2*x25;
      const double x27 = cos_qhat2*x26;
      const double x28 = x20 + x27;
      const double kd1 = p[20*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double what1 = state[5*EXO_LANES + l];
      const double x29 = -what1;
      const double qhat1 = state[4*EXO_LANES + l];
      const double x30 = -qhat1;
      const double alpha1 = p[22*EXO_LANES + l];
      const double z1 = state[8*EXO_LANES + l];
      const double x31 = alpha1*what1 + z1;
      const double x32 = -kd1*(-q1d_dot - x29) - kp1*(-q1d - x30) + q1d_ddot - x31;
      const double cos_qhat1 = trig[5*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double sin_qhat2 = trig[6*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x33 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
      const double x34 = sin_qhat2*x26;
      const double x35 = x33 + x34*(what1*what1);
      const double x36 = -fmin(fmax(x20*x24 + x28*x32 + x35, -tau_max2), tau_max2);
      const double x37 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x11*q1dot*q1dot - x14 - x36 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x15)
      )));
      const double friction_b1 = p[43*EXO_LANES + l];
      const double friction_fc1 = p[45*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l];
      const double x38 = plant_l1*sin_q1;
      const double tau_max1 = p[48*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l];
      const double x39 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x20 + 2*x27;
      const double x40 = ctrl_g*sin_qhat1;
      const double x41 = ctrl_d1*ctrl_m1*x40 - 2*what1*what2*x34 + x25*x40 + x33 + x34*(what2*what2);
      const double x42 = -fmin(fmax(x24*x28 + x32*x39 + x41, -tau_max1), tau_max1);
      const double x43 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x38)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x38 - x14 - x42 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x15)
      )));
      dx[EXO_LANES + l] = x37*x5 + x4*x43;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x37*(plant_I1 + 2*x1 + x4 + x6 + x8) + x43*x5;
      const double theta1 = p[24*EXO_LANES + l];
      const double x44 = -q1 - x30;
      dx[4*EXO_LANES + l] = -2*theta1*x44 - x29;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double x45 = 1.0/(x20*x39 - (x28*x28));
      const double x46 = -x35 - x36;
      const double x47 = -x41 - x42;
      const double x48 = x45*(x20*x47 - x28*x46);
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*x31 - x44*theta1*theta1 + x48;
      const double theta2 = p[25*EXO_LANES + l];
      const double x49 = -q2 - x22;
      dx[6*EXO_LANES + l] = -2*theta2*x49 - x21;
      const double x50 = x45*(-x28*x47 + x39*x46);
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x23 - x49*theta2*theta2 + x50;
      dx[8*EXO_LANES + l] = -alpha1*x31 - alpha1*x48;
      dx[9*EXO_LANES + l] = -alpha2*x23 - alpha2*x50;
   }
}

/* closed loop, beyond the paper: momentum DO, full state
 *   in[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2
 */
void exo2_lanes_do_full_state_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_I2 = p[7*EXO_LANES + l];
      const double plant_m2 = p[1*EXO_LANES + l];
      const double plant_d2 = p[5*EXO_LANES + l];
      const double x2 = plant_d2*plant_d2;
      const double x3 = plant_m2*x2;
      const double x4 = plant_I2 + x3;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_l1*plant_m2;
      const double x1 = cos_q2*x0;
      const double x5 = x1 + x4;
      const double alpha2 = p[23*EXO_LANES + l];
      const double on = dist_on[l];
      const double q2dot = state[3*EXO_LANES + l], xi2 = state[5*EXO_LANES + l];
      const double tau_load2 = p[41*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l];
      const double x6 = plant_m1*(plant_d1*plant_d1);
      const double x7 = plant_l1*plant_l1;
      const double x8 = plant_m2*x7;
      const double x9 = x2*x7*(plant_m2*plant_m2);
      const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
      const double k11 = p[32*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double x11 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double plant_l2 = p[3*EXO_LANES + l];
      const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double k12 = p[33*EXO_LANES + l], k22 = p[35*EXO_LANES + l];
      const double r12 = p[37*EXO_LANES + l], r22 = p[39*EXO_LANES + l];
      const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x15 = plant_l2*x14;
      const double ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l];
      const double x16 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double x17 = ctrl_l1*ctrl_m2;
      const double x18 = ctrl_d2*x17;
      const double x19 = cos_q2*x18;
      const double x20 = -x16 - x19;
      const double plant_g = p[8*EXO_LANES + l];
      const double x21 = plant_g*plant_m2;
      const double x22 = plant_d2*x14*x21;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x23 = ctrl_d2*ctrl_g*ctrl_m2*x14;
      const double x24 = sin_q2*(q1dot*q1dot);
      const double kd2 = p[21*EXO_LANES + l];
      const double kp2 = p[19*EXO_LANES + l];
      const double q2d = ref[1*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l], q2d_dot = ref[3*EXO_LANES + l];
      const double x25 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
      const double kd1 = p[20*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double x26 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
      const double x27 = x16*x25 + x18*x24 + x20*x26;
      const double x28 = x10*(-alpha2*(q1dot*x20 + q2dot*x16 - xi2) + on*(tau_load2 - x11*x12 - x13*x15) - x0*x24 + x22 - x23 + x27);
      const double alpha1 = p[22*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l];
      const double xi1 = state[4*EXO_LANES + l];
      const double x29 = plant_l1*sin_q1;
      const double ctrl_I1 = p[15*EXO_LANES + l];
      const double x30 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x16 + 2*x19;
      const double x31 = ctrl_g*sin_q1;
      const double x32 = sin_q2*(q2dot*q2dot);
      const double x33 = 2*q1dot;
      const double x34 = sin_q2*x18;
      const double x35 = -q2dot*x33*x34 + x18*x32 + x20*x25 + x26*x30;
      const double x36 = x10*(-alpha1*(q1dot*x30 + q2dot*x20 - xi1) + ctrl_d1*ctrl_m1*x31 + on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x29)) - plant_d1*plant_g*plant_m1*sin_q1 + q2dot*sin_q2*x0*x33 - x0*x32 + x17*x31 - x21*x29 - x22 + x23 + x35);
      dx[EXO_LANES + l] = x28*x5 + x36*x4;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x28*(plant_I1 + 2*x1 + x4 + x6 + x8) + x36*x5;
      dx[4*EXO_LANES + l] = x35;
      dx[5*EXO_LANES + l] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x34) + x27;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: momentum DO, full state
 *   in[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2
 */
void exo2_lanes_do_full_state_momentum_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_I2 = p[7*EXO_LANES + l];
      const double plant_m2 = p[1*EXO_LANES + l];
      const double plant_d2 = p[5*EXO_LANES + l];
      const double x2 = plant_d2*plant_d2;
      const double x3 = plant_m2*x2;
      const double x4 = plant_I2 + x3;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_l1*plant_m2;
      const double x1 = cos_q2*x0;
      const double x5 = x1 + x4;
      const double friction_b2 = p[44*EXO_LANES + l];
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double on = dist_on[l];
      const double q2dot = state[3*EXO_LANES + l];
      const double tau_load2 = p[41*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l];
      const double x6 = plant_m1*(plant_d1*plant_d1);
      const double x7 = plant_l1*plant_l1;
      const double x8 = plant_m2*x7;
      const double x9 = x2*x7*(plant_m2*plant_m2);
      const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
      const double sin_q2 = trig[2*EXO_LANES + l];
      const double x11 = sin_q2*(q1dot*q1dot);
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double plant_g = p[8*EXO_LANES + l];
      const double x13 = plant_g*plant_m2;
      const double x14 = plant_d2*x12*x13;
      const double friction_eps = p[47*EXO_LANES + l];
      const double x15 = 1.0/friction_eps;
      const double k11 = p[32*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double plant_l2 = p[3*EXO_LANES + l];
      const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double k12 = p[33*EXO_LANES + l], k22 = p[35*EXO_LANES + l];
      const double r12 = p[37*EXO_LANES + l], r22 = p[39*EXO_LANES + l];
      const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x19 = plant_l2*x12;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l];
      const double x20 = ctrl_l1*ctrl_m2;
      const double x21 = ctrl_d2*x20;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x22 = ctrl_d2*ctrl_g*ctrl_m2*x12;
      const double ctrl_I2 = p[16*EXO_LANES + l];
      const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double kd2 = p[21*EXO_LANES + l];
      const double kp2 = p[19*EXO_LANES + l];
      const double q2d = ref[1*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l], q2d_dot = ref[3*EXO_LANES + l];
      const double x24 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
      const double x25 = cos_q2*x21;
      const double x26 = -x23 - x25;
      const double alpha2 = p[23*EXO_LANES + l];
      const double xi2 = state[5*EXO_LANES + l];
      const double x27 = alpha2*(q1dot*x26 + q2dot*x23 - xi2);
      const double kd1 = p[20*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double x28 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
      const double x29 = fmin(fmax(x11*x21 - x22 + x23*x24 + x26*x28 - x27, -tau_max2), tau_max2);
      const double x30 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x0*x11 + x14 + x29 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x15)
      )));
      const double friction_b1 = p[43*EXO_LANES + l];
      const double friction_fc1 = p[45*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l];
      const double x31 = plant_l1*sin_q1;
      const double x32 = sin_q2*(q2dot*q2dot);
      const double tau_max1 = p[48*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l];
      const double x33 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23 + 2*x25;
      const double x34 = sin_q2*x21;
      const double alpha1 = p[22*EXO_LANES + l];
      const double xi1 = state[4*EXO_LANES + l];
      const double x35 = ctrl_g*sin_q1;
      const double x36 = -alpha1*(q1dot*x33 + q2dot*x26 - xi1) + ctrl_d1*ctrl_m1*x35 + x20*x35 + x22;
      const double x37 = -fmin(fmax(-2*q1dot*q2dot*x34 + x21*x32 + x24*x26 + x28*x33 + x36, -tau_max1), tau_max1);
      const double x38 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x31)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x32 - x13*x31 - x14 - x37 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x15)
      )));
      dx[EXO_LANES + l] = x30*x5 + x38*x4;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x30*(plant_I1 + 2*x1 + x4 + x6 + x8) + x38*x5;
      dx[4*EXO_LANES + l] = -x36 - x37;
      dx[5*EXO_LANES + l] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x34) + x22 + x27 + x29;
   }
}

/* closed loop, beyond the paper: momentum DO, full state
 *   in[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2
 */
void exo2_lanes_do_full_state_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_I2 = p[7*EXO_LANES + l];
      const double plant_m2 = p[1*EXO_LANES + l];
      const double plant_d2 = p[5*EXO_LANES + l];
      const double x2 = plant_d2*plant_d2;
      const double x3 = plant_m2*x2;
      const double x4 = plant_I2 + x3;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_l1*plant_m2;
      const double x1 = cos_q2*x0;
      const double x5 = -x1 - x4;
      const double alpha2 = p[23*EXO_LANES + l];
      const double on = dist_on[l];
      const double q2dot = state[3*EXO_LANES + l], xi2 = state[5*EXO_LANES + l];
      const double tau_load2 = p[41*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l];
      const double x6 = plant_m1*(plant_d1*plant_d1);
      const double x7 = plant_l1*plant_l1;
      const double x8 = plant_m2*x7;
      const double x9 = x2*x7*(plant_m2*plant_m2);
      const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
      const double k11 = p[32*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double x11 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double plant_l2 = p[3*EXO_LANES + l];
      const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double k12 = p[33*EXO_LANES + l], k22 = p[35*EXO_LANES + l];
      const double r12 = p[37*EXO_LANES + l], r22 = p[39*EXO_LANES + l];
      const double x13 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x15 = plant_l2*x14;
      const double ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l];
      const double x16 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double x17 = ctrl_l1*ctrl_m2;
      const double x18 = ctrl_d2*x17;
      const double x19 = cos_q2*x18;
      const double x20 = x16 + x19;
      const double x21 = sin_q2*(q1dot*q1dot);
      const double kd2 = p[21*EXO_LANES + l];
      const double kp2 = p[19*EXO_LANES + l];
      const double q2d = ref[1*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l], q2d_dot = ref[3*EXO_LANES + l];
      const double x22 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
      const double kd1 = p[20*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double x23 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
      const double x24 = x16*x22 + x18*x21 + x20*x23;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double x25 = plant_g*plant_m2;
      const double x26 = ctrl_d2*ctrl_g*ctrl_m2*x14 - plant_d2*x14*x25;
      const double x27 = x10*(-alpha2*(q1dot*x20 + q2dot*x16 - xi2) + on*(tau_load2 - x11*x12 - x13*x15) - x0*x21 + x24 + x26);
      const double alpha1 = p[22*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l];
      const double xi1 = state[4*EXO_LANES + l];
      const double x28 = plant_l1*sin_q1;
      const double ctrl_I1 = p[15*EXO_LANES + l];
      const double x29 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x16 + 2*x19;
      const double x30 = ctrl_g*sin_q1;
      const double x31 = sin_q2*(q2dot*q2dot);
      const double x32 = 2*q1dot;
      const double x33 = sin_q2*x18;
      const double x34 = -q2dot*x32*x33 + x18*x31 + x20*x22 + x23*x29;
      const double x35 = x10*(-alpha1*(q1dot*x29 + q2dot*x20 - xi1) + ctrl_d1*ctrl_m1*x30 + on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x28)) - plant_d1*plant_g*plant_m1*sin_q1 + q2dot*sin_q2*x0*x32 - x0*x31 + x17*x30 - x25*x28 + x26 + x34);
      dx[EXO_LANES + l] = x27*x5 + x35*x4;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x27*(plant_I1 + 2*x1 + x4 + x6 + x8) + x35*x5;
      dx[4*EXO_LANES + l] = x34;
      dx[5*EXO_LANES + l] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x33) + x24;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: momentum DO, full state
 *   in[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2
 */
void exo2_lanes_do_full_state_momentum_paper_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_I2 = p[7*EXO_LANES + l];
      const double plant_m2 = p[1*EXO_LANES + l];
      const double plant_d2 = p[5*EXO_LANES + l];
      const double x2 = plant_d2*plant_d2;
      const double x3 = plant_m2*x2;
      const double x4 = plant_I2 + x3;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_l1*plant_m2;
      const double x1 = cos_q2*x0;
      const double x5 = -x1 - x4;
      const double friction_b2 = p[44*EXO_LANES + l];
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double on = dist_on[l];
      const double q2dot = state[3*EXO_LANES + l];
      const double tau_load2 = p[41*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l];
      const double x6 = plant_m1*(plant_d1*plant_d1);
      const double x7 = plant_l1*plant_l1;
      const double x8 = plant_m2*x7;
      const double x9 = x2*x7*(plant_m2*plant_m2);
      const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
      const double sin_q2 = trig[2*EXO_LANES + l];
      const double x11 = sin_q2*(q1dot*q1dot);
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double plant_g = p[8*EXO_LANES + l];
      const double x13 = plant_g*plant_m2;
      const double x14 = plant_d2*x12*x13;
      const double friction_eps = p[47*EXO_LANES + l];
      const double x15 = 1.0/friction_eps;
      const double k11 = p[32*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double plant_l2 = p[3*EXO_LANES + l];
      const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double k12 = p[33*EXO_LANES + l], k22 = p[35*EXO_LANES + l];
      const double r12 = p[37*EXO_LANES + l], r22 = p[39*EXO_LANES + l];
      const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x19 = plant_l2*x12;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l];
      const double x20 = ctrl_l1*ctrl_m2;
      const double x21 = ctrl_d2*x20;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x22 = ctrl_d2*ctrl_g*ctrl_m2*x12;
      const double ctrl_I2 = p[16*EXO_LANES + l];
      const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double kd2 = p[21*EXO_LANES + l];
      const double kp2 = p[19*EXO_LANES + l];
      const double q2d = ref[1*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l], q2d_dot = ref[3*EXO_LANES + l];
      const double x24 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
      const double x25 = cos_q2*x21;
      const double x26 = x23 + x25;
      const double alpha2 = p[23*EXO_LANES + l];
      const double xi2 = state[5*EXO_LANES + l];
      const double x27 = alpha2*(q1dot*x26 + q2dot*x23 - xi2);
      const double kd1 = p[20*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double x28 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
      const double x29 = fmin(fmax(x11*x21 + x22 + x23*x24 + x26*x28 - x27, -tau_max2), tau_max2);
      const double x30 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x0*x11 - x14 + x29 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x15)
      )));
      const double friction_b1 = p[43*EXO_LANES + l];
      const double friction_fc1 = p[45*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l];
      const double x31 = plant_l1*sin_q1;
      const double x32 = sin_q2*(q2dot*q2dot);
      const double tau_max1 = p[48*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l];
      const double x33 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23 + 2*x25;
      const double x34 = sin_q2*x21;
      const double alpha1 = p[22*EXO_LANES + l];
      const double xi1 = state[4*EXO_LANES + l];
      const double x35 = ctrl_g*sin_q1;
      const double x36 = -alpha1*(q1dot*x33 + q2dot*x26 - xi1) + ctrl_d1*ctrl_m1*x35 + x20*x35 + x22;
      const double x37 = -fmin(fmax(-2*q1dot*q2dot*x34 + x21*x32 + x24*x26 + x28*x33 + x36, -tau_max1), tau_max1);
      const double x38 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x31)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x32 - x13*x31 - x14 - x37 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x15)
      )));
      dx[EXO_LANES + l] = x30*x5 + x38*x4;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x30*(plant_I1 + 2*x1 + x4 + x6 + x8) + x38*x5;
      dx[4*EXO_LANES + l] = -x36 - x37;
      dx[5*EXO_LANES + l] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x34) - x22 + x27 + x29;
   }
}

/* closed loop, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2
 */
void exo2_lanes_hgo_do_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_I2 = p[7*EXO_LANES + l];
      const double plant_m2 = p[1*EXO_LANES + l];
      const double plant_d2 = p[5*EXO_LANES + l];
      const double x2 = plant_d2*plant_d2;
      const double x3 = plant_m2*x2;
      const double x4 = plant_I2 + x3;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_l1*plant_m2;
      const double x1 = cos_q2*x0;
      const double x5 = x1 + x4;
      const double on = dist_on[l];
      const double tau_load2 = p[41*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l];
      const double x6 = plant_m1*(plant_d1*plant_d1);
      const double x7 = plant_l1*plant_l1;
      const double x8 = plant_m2*x7;
      const double x9 = x2*x7*(plant_m2*plant_m2);
      const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
      const double what1 = state[5*EXO_LANES + l];
      const double sin_qhat2 = trig[6*EXO_LANES + l];
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l];
      const double x11 = ctrl_l1*ctrl_m2;
      const double x12 = ctrl_d2*x11;
      const double x13 = sin_qhat2*x12;
      const double x14 = x13*(what1*what1);
      const double k11 = p[32*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double x15 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double plant_l2 = p[3*EXO_LANES + l];
      const double x16 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double k12 = p[33*EXO_LANES + l], k22 = p[35*EXO_LANES + l];
      const double r12 = p[37*EXO_LANES + l], r22 = p[39*EXO_LANES + l];
      const double x17 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x18 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x19 = plant_l2*x18;
      const double plant_g = p[8*EXO_LANES + l];
      const double x20 = plant_g*plant_m2;
      const double x21 = plant_d2*x18*x20;
      const double cos_qhat1 = trig[5*EXO_LANES + l], cos_qhat2 = trig[7*EXO_LANES + l];
      const double sin_qhat1 = trig[4*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x22 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
      const double x23 = sin_q2*x0;
      const double alpha2 = p[23*EXO_LANES + l];
      const double what2 = state[7*EXO_LANES + l], xi2 = state[9*EXO_LANES + l];
      const double ctrl_I2 = p[16*EXO_LANES + l];
      const double x24 = ctrl_d2*ctrl_d2;
      const double x25 = ctrl_m2*x24;
      const double x26 = ctrl_I2 + x25;
      const double x27 = cos_qhat2*x12;
      const double x28 = x26 + x27;
      const double x29 = -x28;
      const double x30 = alpha2*(what1*x29 + what2*x26 - xi2);
      const double kd2 = p[21*EXO_LANES + l];
      const double kp2 = p[19*EXO_LANES + l];
      const double q2d = ref[1*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l], q2d_dot = ref[3*EXO_LANES + l];
      const double x31 = -what2;
      const double qhat2 = state[6*EXO_LANES + l];
      const double x32 = -qhat2;
      const double x33 = -kd2*(-q2d_dot - x31) - kp2*(-q2d - x32) + q2d_ddot;
      const double kd1 = p[20*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double x34 = -what1;
      const double qhat1 = state[4*EXO_LANES + l];
      const double x35 = -qhat1;
      const double x36 = -kd1*(-q1d_dot - x34) - kp1*(-q1d - x35) + q1d_ddot;
      const double x37 = x26*x33 + x29*x36;
      const double x38 = -x30 + x37;
      const double x39 = x10*(on*(tau_load2 - x15*x16 - x17*x19) + x14 + x21 - x22 - x23*q1dot*q1dot + x38);
      const double ctrl_d1 = p[13*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l];
      const double x40 = plant_l1*sin_q1;
      const double x41 = ctrl_g*sin_qhat1;
      const double alpha1 = p[22*EXO_LANES + l];
      const double xi1 = state[8*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l];
      const double x42 = ctrl_m1*(ctrl_d1*ctrl_d1);
      const double x43 = ctrl_l1*ctrl_l1;
      const double x44 = ctrl_m2*x43;
      const double x45 = ctrl_I1 + x26 + 2*x27 + x42 + x44;
      const double x46 = alpha1*(what1*x45 + what2*x29 - xi1);
      const double x47 = x29*x33 + x36*x45;
      const double x48 = -x46 + x47;
      const double x49 = -2*what1*what2*x13 + x13*(what2*what2);
      const double x50 = x10*(ctrl_d1*ctrl_m1*x41 + on*(tau_load1 + x15*(cos_q1*plant_l1 + x16) + x17*(x19 + x40)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*q1dot*q2dot*x23 + x11*x41 - x20*x40 - x21 + x22 - x23*q2dot*q2dot + x48 + x49);
      dx[EXO_LANES + l] = x39*x5 + x4*x50;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x39*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x50;
      const double theta1 = p[24*EXO_LANES + l];
      const double x51 = -q1 - x35;
      dx[4*EXO_LANES + l] = -2*theta1*x51 - x34;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double x52 = x24*x43*(ctrl_m2*ctrl_m2);
      const double x53 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x25 + ctrl_I2*x42 + ctrl_I2*x44 + x25*x42 + x52 - x52*cos_qhat2*cos_qhat2);
      const double x54 = x30*x53;
      const double x55 = x46*x53;
      const double x56 = 1.0/(x26*x45 - (x29*x29));
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*(x26*x55 + x28*x54) - x51*theta1*theta1 + x56*(x26*x48 - x29*x38);
      const double theta2 = p[25*EXO_LANES + l];
      const double x57 = -q2 - x32;
      dx[6*EXO_LANES + l] = -2*theta2*x57 - x31;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*(x28*x55 + x45*x54) + x56*(-x29*x48 + x38*x45) - x57*theta2*theta2;
      dx[8*EXO_LANES + l] = x47 + x49;
      dx[9*EXO_LANES + l] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x13) + x14 + x37;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2
 */
void exo2_lanes_hgo_do_momentum_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_I2 = p[7*EXO_LANES + l];
      const double plant_m2 = p[1*EXO_LANES + l];
      const double plant_d2 = p[5*EXO_LANES + l];
      const double x2 = plant_d2*plant_d2;
      const double x3 = plant_m2*x2;
      const double x4 = plant_I2 + x3;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_l1*plant_m2;
      const double x1 = cos_q2*x0;
      const double x5 = x1 + x4;
      const double friction_b2 = p[44*EXO_LANES + l];
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double on = dist_on[l];
      const double q2dot = state[3*EXO_LANES + l];
      const double tau_load2 = p[41*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l];
      const double x6 = plant_m1*(plant_d1*plant_d1);
      const double x7 = plant_l1*plant_l1;
      const double x8 = plant_m2*x7;
      const double x9 = x2*x7*(plant_m2*plant_m2);
      const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
      const double sin_q2 = trig[2*EXO_LANES + l];
      const double x11 = sin_q2*x0;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double plant_g = p[8*EXO_LANES + l];
      const double x13 = plant_g*plant_m2;
      const double x14 = plant_d2*x12*x13;
      const double friction_eps = p[47*EXO_LANES + l];
      const double x15 = 1.0/friction_eps;
      const double k11 = p[32*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double plant_l2 = p[3*EXO_LANES + l];
      const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double k12 = p[33*EXO_LANES + l], k22 = p[35*EXO_LANES + l];
      const double r12 = p[37*EXO_LANES + l], r22 = p[39*EXO_LANES + l];
      const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x19 = plant_l2*x12;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double what1 = state[5*EXO_LANES + l];
      const double sin_qhat2 = trig[6*EXO_LANES + l];
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l];
      const double x20 = ctrl_l1*ctrl_m2;
      const double x21 = ctrl_d2*x20;
      const double x22 = sin_qhat2*x21;
      const double x23 = x22*(what1*what1);
      const double cos_qhat1 = trig[5*EXO_LANES + l], cos_qhat2 = trig[7*EXO_LANES + l];
      const double sin_qhat1 = trig[4*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x24 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
      const double ctrl_I2 = p[16*EXO_LANES + l];
      const double x25 = ctrl_d2*ctrl_d2;
      const double x26 = ctrl_m2*x25;
      const double x27 = ctrl_I2 + x26;
      const double kd2 = p[21*EXO_LANES + l];
      const double kp2 = p[19*EXO_LANES + l];
      const double q2d = ref[1*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l], q2d_dot = ref[3*EXO_LANES + l];
      const double what2 = state[7*EXO_LANES + l];
      const double x28 = -what2;
      const double qhat2 = state[6*EXO_LANES + l];
      const double x29 = -qhat2;
      const double x30 = -kd2*(-q2d_dot - x28) - kp2*(-q2d - x29) + q2d_ddot;
      const double x31 = cos_qhat2*x21;
      const double x32 = x27 + x31;
      const double x33 = -x32;
      const double alpha2 = p[23*EXO_LANES + l];
      const double xi2 = state[9*EXO_LANES + l];
      const double x34 = alpha2*(what1*x33 + what2*x27 - xi2);
      const double kd1 = p[20*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double x35 = -what1;
      const double qhat1 = state[4*EXO_LANES + l];
      const double x36 = -qhat1;
      const double x37 = -kd1*(-q1d_dot - x35) - kp1*(-q1d - x36) + q1d_ddot;
      const double x38 = fmin(fmax(x23 - x24 + x27*x30 + x33*x37 - x34, -tau_max2), tau_max2);
      const double x39 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x11*q1dot*q1dot + x14 + x38 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x15)
      )));
      const double friction_b1 = p[43*EXO_LANES + l];
      const double friction_fc1 = p[45*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l];
      const double x40 = plant_l1*sin_q1;
      const double tau_max1 = p[48*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l];
      const double x41 = ctrl_m1*(ctrl_d1*ctrl_d1);
      const double x42 = ctrl_l1*ctrl_l1;
      const double x43 = ctrl_m2*x42;
      const double x44 = ctrl_I1 + x27 + 2*x31 + x41 + x43;
      const double alpha1 = p[22*EXO_LANES + l];
      const double xi1 = state[8*EXO_LANES + l];
      const double x45 = alpha1*(what1*x44 + what2*x33 - xi1);
      const double x46 = -x45;
      const double x47 = ctrl_g*sin_qhat1;
      const double x48 = ctrl_d1*ctrl_m1*x47;
      const double x49 = x20*x47;
      const double x50 = -2*what1*what2*x22 + x22*(what2*what2);
      const double x51 = -fmin(fmax(x24 + x30*x33 + x37*x44 + x46 + x48 + x49 + x50, -tau_max1), tau_max1);
      const double x52 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x40)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x40 - x14 - x51 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x15)
      )));
      dx[EXO_LANES + l] = x39*x5 + x4*x52;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x39*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x52;
      const double theta1 = p[24*EXO_LANES + l];
      const double x53 = -q1 - x36;
      dx[4*EXO_LANES + l] = -2*theta1*x53 - x35;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double x54 = x25*x42*(ctrl_m2*ctrl_m2);
      const double x55 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x26 + ctrl_I2*x41 + ctrl_I2*x43 + x26*x41 + x54 - x54*cos_qhat2*cos_qhat2);
      const double x56 = x34*x55;
      const double x57 = x45*x55;
      const double x58 = 1.0/(x27*x44 - (x33*x33));
      const double x59 = x24 + x38;
      const double x60 = -x23 + x59;
      const double x61 = x24 + x48 + x49 + x51;
      const double x62 = -x50 - x61;
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*(x27*x57 + x32*x56) - x53*theta1*theta1 + x58*(x27*x62 - x33*x60);
      const double theta2 = p[25*EXO_LANES + l];
      const double x63 = -q2 - x29;
      dx[6*EXO_LANES + l] = -2*theta2*x63 - x28;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*(x32*x57 + x44*x56) + x58*(-x33*x62 + x44*x60) - x63*theta2*theta2;
      dx[8*EXO_LANES + l] = -x46 - x61;
      dx[9*EXO_LANES + l] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x22) + x34 + x59;
   }
}

/* closed loop, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2
 */
void exo2_lanes_hgo_do_momentum_paper(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_I2 = p[7*EXO_LANES + l];
      const double plant_m2 = p[1*EXO_LANES + l];
      const double plant_d2 = p[5*EXO_LANES + l];
      const double x2 = plant_d2*plant_d2;
      const double x3 = plant_m2*x2;
      const double x4 = plant_I2 + x3;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_l1*plant_m2;
      const double x1 = cos_q2*x0;
      const double x5 = -x1 - x4;
      const double on = dist_on[l];
      const double tau_load2 = p[41*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l];
      const double x6 = plant_m1*(plant_d1*plant_d1);
      const double x7 = plant_l1*plant_l1;
      const double x8 = plant_m2*x7;
      const double x9 = x2*x7*(plant_m2*plant_m2);
      const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
      const double what1 = state[5*EXO_LANES + l];
      const double sin_qhat2 = trig[6*EXO_LANES + l];
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l];
      const double x11 = ctrl_l1*ctrl_m2;
      const double x12 = ctrl_d2*x11;
      const double x13 = sin_qhat2*x12;
      const double x14 = x13*(what1*what1);
      const double k11 = p[32*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double x15 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double plant_l2 = p[3*EXO_LANES + l];
      const double x16 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double k12 = p[33*EXO_LANES + l], k22 = p[35*EXO_LANES + l];
      const double r12 = p[37*EXO_LANES + l], r22 = p[39*EXO_LANES + l];
      const double x17 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x18 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x19 = plant_l2*x18;
      const double x20 = sin_q2*x0;
      const double alpha2 = p[23*EXO_LANES + l];
      const double what2 = state[7*EXO_LANES + l], xi2 = state[9*EXO_LANES + l];
      const double ctrl_I2 = p[16*EXO_LANES + l];
      const double x21 = ctrl_d2*ctrl_d2;
      const double x22 = ctrl_m2*x21;
      const double x23 = ctrl_I2 + x22;
      const double cos_qhat2 = trig[7*EXO_LANES + l];
      const double x24 = cos_qhat2*x12;
      const double x25 = x23 + x24;
      const double x26 = alpha2*(what1*x25 + what2*x23 - xi2);
      const double kd2 = p[21*EXO_LANES + l];
      const double kp2 = p[19*EXO_LANES + l];
      const double q2d = ref[1*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l], q2d_dot = ref[3*EXO_LANES + l];
      const double x27 = -what2;
      const double qhat2 = state[6*EXO_LANES + l];
      const double x28 = -qhat2;
      const double x29 = -kd2*(-q2d_dot - x27) - kp2*(-q2d - x28) + q2d_ddot;
      const double kd1 = p[20*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double x30 = -what1;
      const double qhat1 = state[4*EXO_LANES + l];
      const double x31 = -qhat1;
      const double x32 = -kd1*(-q1d_dot - x30) - kp1*(-q1d - x31) + q1d_ddot;
      const double x33 = x23*x29 + x25*x32;
      const double x34 = -x26 + x33;
      const double cos_qhat1 = trig[5*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double plant_g = p[8*EXO_LANES + l];
      const double x35 = plant_g*plant_m2;
      const double x36 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1) - plant_d2*x18*x35;
      const double x37 = x10*(on*(tau_load2 - x15*x16 - x17*x19) + x14 - x20*q1dot*q1dot + x34 + x36);
      const double ctrl_d1 = p[13*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l];
      const double x38 = plant_l1*sin_q1;
      const double x39 = ctrl_g*sin_qhat1;
      const double alpha1 = p[22*EXO_LANES + l];
      const double xi1 = state[8*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l];
      const double x40 = ctrl_m1*(ctrl_d1*ctrl_d1);
      const double x41 = ctrl_l1*ctrl_l1;
      const double x42 = ctrl_m2*x41;
      const double x43 = ctrl_I1 + x23 + 2*x24 + x40 + x42;
      const double x44 = alpha1*(what1*x43 + what2*x25 - xi1);
      const double x45 = x25*x29 + x32*x43;
      const double x46 = -x44 + x45;
      const double x47 = -2*what1*what2*x13 + x13*(what2*what2);
      const double x48 = x10*(ctrl_d1*ctrl_m1*x39 + on*(tau_load1 + x15*(cos_q1*plant_l1 + x16) + x17*(x19 + x38)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*q1dot*q2dot*x20 + x11*x39 - x20*q2dot*q2dot - x35*x38 + x36 + x46 + x47);
      dx[EXO_LANES + l] = x37*x5 + x4*x48;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x37*(plant_I1 + 2*x1 + x4 + x6 + x8) + x48*x5;
      const double theta1 = p[24*EXO_LANES + l];
      const double x49 = -q1 - x31;
      dx[4*EXO_LANES + l] = -2*theta1*x49 - x30;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double x50 = -x25;
      const double x51 = x21*x41*(ctrl_m2*ctrl_m2);
      const double x52 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x22 + ctrl_I2*x40 + ctrl_I2*x42 + x22*x40 + x51 - x51*cos_qhat2*cos_qhat2);
      const double x53 = x26*x52;
      const double x54 = x44*x52;
      const double x55 = 1.0/(x23*x43 - (x25*x25));
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*(x23*x54 + x50*x53) - x49*theta1*theta1 + x55*(x23*x46 - x25*x34);
      const double theta2 = p[25*EXO_LANES + l];
      const double x56 = -q2 - x28;
      dx[6*EXO_LANES + l] = -2*theta2*x56 - x27;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*(x43*x53 + x50*x54) + x55*(-x25*x46 + x34*x43) - x56*theta2*theta2;
      dx[8*EXO_LANES + l] = x45 + x47;
      dx[9*EXO_LANES + l] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x13) + x14 + x33;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2
 */
void exo2_lanes_hgo_do_momentum_paper_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_I2 = p[7*EXO_LANES + l];
      const double plant_m2 = p[1*EXO_LANES + l];
      const double plant_d2 = p[5*EXO_LANES + l];
      const double x2 = plant_d2*plant_d2;
      const double x3 = plant_m2*x2;
      const double x4 = plant_I2 + x3;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_l1*plant_m2;
      const double x1 = cos_q2*x0;
      const double x5 = -x1 - x4;
      const double friction_b2 = p[44*EXO_LANES + l];
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double on = dist_on[l];
      const double q2dot = state[3*EXO_LANES + l];
      const double tau_load2 = p[41*EXO_LANES + l];
      const double plant_I1 = p[6*EXO_LANES + l];
      const double plant_d1 = p[4*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l];
      const double x6 = plant_m1*(plant_d1*plant_d1);
      const double x7 = plant_l1*plant_l1;
      const double x8 = plant_m2*x7;
      const double x9 = x2*x7*(plant_m2*plant_m2);
      const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
      const double sin_q2 = trig[2*EXO_LANES + l];
      const double x11 = sin_q2*x0;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double plant_g = p[8*EXO_LANES + l];
      const double x13 = plant_g*plant_m2;
      const double x14 = plant_d2*x12*x13;
      const double friction_eps = p[47*EXO_LANES + l];
      const double x15 = 1.0/friction_eps;
      const double k11 = p[32*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double x16 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double plant_l2 = p[3*EXO_LANES + l];
      const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double k12 = p[33*EXO_LANES + l], k22 = p[35*EXO_LANES + l];
      const double r12 = p[37*EXO_LANES + l], r22 = p[39*EXO_LANES + l];
      const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x19 = plant_l2*x12;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double ctrl_I2 = p[16*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double x20 = ctrl_d2*ctrl_d2;
      const double x21 = ctrl_m2*x20;
      const double x22 = ctrl_I2 + x21;
      const double kd2 = p[21*EXO_LANES + l];
      const double kp2 = p[19*EXO_LANES + l];
      const double q2d = ref[1*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l], q2d_dot = ref[3*EXO_LANES + l];
      const double what2 = state[7*EXO_LANES + l];
      const double x23 = -what2;
      const double qhat2 = state[6*EXO_LANES + l];
      const double x24 = -qhat2;
      const double x25 = -kd2*(-q2d_dot - x23) - kp2*(-q2d - x24) + q2d_ddot;
      const double cos_qhat2 = trig[7*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double x26 = ctrl_l1*ctrl_m2;
      const double x27 = ctrl_d2*x26;
      const double x28 = cos_qhat2*x27;
      const double x29 = x22 + x28;
      const double kd1 = p[20*EXO_LANES + l];
      const double kp1 = p[18*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double what1 = state[5*EXO_LANES + l];
      const double x30 = -what1;
      const double qhat1 = state[4*EXO_LANES + l];
      const double x31 = -qhat1;
      const double x32 = -kd1*(-q1d_dot - x30) - kp1*(-q1d - x31) + q1d_ddot;
      const double alpha2 = p[23*EXO_LANES + l];
      const double xi2 = state[9*EXO_LANES + l];
      const double x33 = alpha2*(what1*x29 + what2*x22 - xi2);
      const double cos_qhat1 = trig[5*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double sin_qhat2 = trig[6*EXO_LANES + l];
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x34 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
      const double x35 = sin_qhat2*x27;
      const double x36 = x34 + x35*(what1*what1);
      const double x37 = fmin(fmax(x22*x25 + x29*x32 - x33 + x36, -tau_max2), tau_max2);
      const double x38 = -x37;
      const double x39 = x10*(-friction_b2*q2dot + on*(tau_load2 - x16*x17 - x18*x19) - x11*q1dot*q1dot - x14 - x38 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x15)
      )));
      const double friction_b1 = p[43*EXO_LANES + l];
      const double friction_fc1 = p[45*EXO_LANES + l];
      const double tau_load1 = p[40*EXO_LANES + l];
      const double x40 = plant_l1*sin_q1;
      const double tau_max1 = p[48*EXO_LANES + l];
      const double ctrl_I1 = p[15*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l];
      const double x41 = ctrl_m1*(ctrl_d1*ctrl_d1);
      const double x42 = ctrl_l1*ctrl_l1;
      const double x43 = ctrl_m2*x42;
      const double x44 = ctrl_I1 + x22 + 2*x28 + x41 + x43;
      const double alpha1 = p[22*EXO_LANES + l];
      const double xi1 = state[8*EXO_LANES + l];
      const double x45 = alpha1*(what1*x44 + what2*x29 - xi1);
      const double x46 = -x45;
      const double x47 = ctrl_g*sin_qhat1;
      const double x48 = ctrl_d1*ctrl_m1*x47;
      const double x49 = x26*x47;
      const double x50 = -2*what1*what2*x35 + x35*(what2*what2);
      const double x51 = -fmin(fmax(x25*x29 + x32*x44 + x34 + x46 + x48 + x49 + x50, -tau_max1), tau_max1);
      const double x52 = x10*(-friction_b1*q1dot + on*(tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x40)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x40 - x14 - x51 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x15)
      )));
      dx[EXO_LANES + l] = x39*x5 + x4*x52;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x39*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x52;
      const double theta1 = p[24*EXO_LANES + l];
      const double x53 = -q1 - x31;
      dx[4*EXO_LANES + l] = -2*theta1*x53 - x30;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double x54 = -x29;
      const double x55 = x20*x42*(ctrl_m2*ctrl_m2);
      const double x56 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x21 + ctrl_I2*x41 + ctrl_I2*x43 + x21*x41 + x55 - x55*cos_qhat2*cos_qhat2);
      const double x57 = x33*x56;
      const double x58 = x45*x56;
      const double x59 = 1.0/(x22*x44 - (x29*x29));
      const double x60 = -x36 - x38;
      const double x61 = x34 + x48 + x49 + x51;
      const double x62 = -x50 - x61;
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*(x22*x58 + x54*x57) - x53*theta1*theta1 + x59*(x22*x62 - x29*x60);
      const double theta2 = p[25*EXO_LANES + l];
      const double x63 = -q2 - x24;
      dx[6*EXO_LANES + l] = -2*theta2*x63 - x23;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*(x44*x57 + x54*x58) + x59*(-x29*x62 + x44*x60) - x63*theta2*theta2;
      dx[8*EXO_LANES + l] = -x46 - x61;
      dx[9*EXO_LANES + l] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x35) + x33 - x34 + x37;
   }
}
