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
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double q2d_dot = ref[3*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = plant_I2 + plant_m2*(plant_d2*plant_d2);
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x8 = ctrl_g*sin_q1;
      const double x9 = plant_l1*sin_q1;
      const double x10 = sin_q2*(q2dot*q2dot);
      const double x11 = 2*q1dot*q2dot*sin_q2;
      const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x13 = ctrl_d2*ctrl_g*ctrl_m2*x12;
      const double x14 = plant_g*x0*x12;
      const double x15 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
      const double x16 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
      const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x18 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double x19 = plant_l2*x12;
      const double x20 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x21 = sin_q2*(q1dot*q1dot);
      const double M1_1 = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M1_2 = -x2 - x3;
      const double M2_2 = x3;
      const double Mc1_1 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = -x6 - x7;
      const double Mc2_2 = x7;
      const double M_D1 = M1_1;
      const double M_iD1 = 1.0/M_D1;
      const double M_U2_1 = M1_2;
      const double M_L2_1 = M_U2_1*M_iD1;
      const double M_D2 = M2_2 - M_L2_1*M_U2_1;
      const double M_iD2 = 1.0/M_D2;
      const double M_y0_1 = Mc1_1*x15 + Mc1_2*x16 + ctrl_d1*ctrl_m1*x8 + on*(tau_load1 + x18*(cos_q1*plant_l1 + x17) + x20*(x19 + x9)) - plant_d1*plant_g*plant_m1*sin_q1 - plant_g*plant_m2*x9 - x1*x10 + x1*x11 + x10*x5 - x11*x5 + x13 - x14 + x4*x8;
      const double M_y0_2 = -M_L2_1*M_y0_1 + Mc1_2*x15 + Mc2_2*x16 + on*(tau_load2 - x17*x18 - x19*x20) - x1*x21 - x13 + x14 + x21*x5;
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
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
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double q2d_dot = ref[3*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = plant_I2 + plant_m2*(plant_d2*plant_d2);
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x8 = ctrl_g*sin_q1;
      const double x9 = q2dot*q2dot;
      const double x10 = sin_q2*x5;
      const double x11 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x12 = ctrl_d2*ctrl_g*ctrl_m2*x11;
      const double x13 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
      const double x14 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
      const double x17 = q1dot*q1dot;
      const double x20 = plant_l1*sin_q1;
      const double x21 = sin_q2*x1;
      const double x22 = plant_g*x0*x11;
      const double x23 = 1.0/friction_eps;
      const double x24 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x25 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double x26 = plant_l2*x11;
      const double x27 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double M1_1 = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M1_2 = -x2 - x3;
      const double M2_2 = x3;
      const double Mc1_1 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = -x6 - x7;
      const double x15 = Mc1_1*x13 + Mc1_2*x14 + ctrl_d1*ctrl_m1*x8 - 2*q1dot*q2dot*x10 + x10*x9 + x12 + x4*x8;
      const double x16 = -fmin(fmax(x15, -tau_max1), tau_max1);
      const double Mc2_2 = x7;
      const double x18 = Mc1_2*x13 + Mc2_2*x14 + x10*x17 - x12;
      const double x19 = -fmin(fmax(x18, -tau_max2), tau_max2);
      const double M_D1 = M1_1;
      const double M_iD1 = 1.0/M_D1;
      const double M_U2_1 = M1_2;
      const double M_L2_1 = M_U2_1*M_iD1;
      const double M_D2 = M2_2 - M_L2_1*M_U2_1;
      const double M_iD2 = 1.0/M_D2;
      const double M_y0_1 = -friction_b1*q1dot + on*(tau_load1 + x25*(cos_q1*plant_l1 + x24) + x27*(x20 + x26)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - plant_g*plant_m2*x20 - x16 - x21*x9 - x22 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x23)
      ));
      const double M_y0_2 = -M_L2_1*M_y0_1 - friction_b2*q2dot + on*(tau_load2 - x24*x25 - x26*x27) - x17*x21 - x19 + x22 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x23)
      ));
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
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
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double q2d_dot = ref[3*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = plant_I2 + plant_m2*(plant_d2*plant_d2);
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x8 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
      const double x9 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
      const double x10 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x11 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double x12 = plant_l1*sin_q1;
      const double x13 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x14 = plant_l2*x13;
      const double x15 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x16 = ctrl_g*sin_q1;
      const double x17 = sin_q2*(q2dot*q2dot);
      const double x18 = 2*q1dot*q2dot*sin_q2;
      const double x19 = ctrl_d2*ctrl_g*ctrl_m2*x13 - plant_g*x0*x13;
      const double x20 = sin_q2*(q1dot*q1dot);
      const double M1_1 = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M1_2 = x2 + x3;
      const double M2_2 = x3;
      const double Mc1_1 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = x6 + x7;
      const double Mc2_2 = x7;
      const double M_D1 = M1_1;
      const double M_iD1 = 1.0/M_D1;
      const double M_U2_1 = M1_2;
      const double M_L2_1 = M_U2_1*M_iD1;
      const double M_D2 = M2_2 - M_L2_1*M_U2_1;
      const double M_iD2 = 1.0/M_D2;
      const double M_y0_1 = Mc1_1*x8 + Mc1_2*x9 + ctrl_d1*ctrl_m1*x16 + on*(tau_load1 + x11*(cos_q1*plant_l1 + x10) + x15*(x12 + x14)) - plant_d1*plant_g*plant_m1*sin_q1 - plant_g*plant_m2*x12 - x1*x17 + x1*x18 + x16*x4 + x17*x5 - x18*x5 + x19;
      const double M_y0_2 = -M_L2_1*M_y0_1 + Mc1_2*x8 + Mc2_2*x9 + on*(tau_load2 - x10*x11 - x14*x15) - x1*x20 + x19 + x20*x5;
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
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
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double q2d_dot = ref[3*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = plant_I2 + plant_m2*(plant_d2*plant_d2);
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x8 = ctrl_g*sin_q1;
      const double x9 = q2dot*q2dot;
      const double x10 = sin_q2*x5;
      const double x11 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x12 = ctrl_d2*ctrl_g*ctrl_m2*x11;
      const double x13 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
      const double x14 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
      const double x17 = q1dot*q1dot;
      const double x20 = plant_l1*sin_q1;
      const double x21 = sin_q2*x1;
      const double x22 = plant_g*x0*x11;
      const double x23 = 1.0/friction_eps;
      const double x24 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x25 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double x26 = plant_l2*x11;
      const double x27 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double M1_1 = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M1_2 = x2 + x3;
      const double M2_2 = x3;
      const double Mc1_1 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = x6 + x7;
      const double x15 = Mc1_1*x13 + Mc1_2*x14 + ctrl_d1*ctrl_m1*x8 - 2*q1dot*q2dot*x10 + x10*x9 + x12 + x4*x8;
      const double x16 = -fmin(fmax(x15, -tau_max1), tau_max1);
      const double Mc2_2 = x7;
      const double x18 = Mc1_2*x13 + Mc2_2*x14 + x10*x17 + x12;
      const double x19 = -fmin(fmax(x18, -tau_max2), tau_max2);
      const double M_D1 = M1_1;
      const double M_iD1 = 1.0/M_D1;
      const double M_U2_1 = M1_2;
      const double M_L2_1 = M_U2_1*M_iD1;
      const double M_D2 = M2_2 - M_L2_1*M_U2_1;
      const double M_iD2 = 1.0/M_D2;
      const double M_y0_1 = -friction_b1*q1dot + on*(tau_load1 + x25*(cos_q1*plant_l1 + x24) + x27*(x20 + x26)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - plant_g*plant_m2*x20 - x16 - x21*x9 - x22 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x23)
      ));
      const double M_y0_2 = -M_L2_1*M_y0_1 - friction_b2*q2dot + on*(tau_load2 - x24*x25 - x26*x27) - x17*x21 - x19 - x22 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x23)
      ));
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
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
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], z1 = state[4*EXO_LANES + l], z2 = state[5*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double q2d_dot = ref[3*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = plant_I2 + plant_m2*(plant_d2*plant_d2);
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x8 = ctrl_g*sin_q1;
      const double x9 = plant_l1*sin_q1;
      const double x10 = sin_q2*(q2dot*q2dot);
      const double x11 = 2*q1dot*q2dot*sin_q2;
      const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x13 = ctrl_d2*ctrl_g*ctrl_m2*x12;
      const double x14 = plant_g*x0*x12;
      const double x15 = alpha1*q1dot + z1;
      const double x16 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot - x15;
      const double x17 = alpha2*q2dot + z2;
      const double x18 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot - x17;
      const double x19 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x20 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double x21 = plant_l2*x12;
      const double x22 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x23 = sin_q2*(q1dot*q1dot);
      const double M1_1 = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M1_2 = -x2 - x3;
      const double M2_2 = x3;
      const double Mc1_1 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = -x6 - x7;
      const double Mc2_2 = x7;
      const double M_D1 = M1_1;
      const double M_iD1 = 1.0/M_D1;
      const double M_U2_1 = M1_2;
      const double M_L2_1 = M_U2_1*M_iD1;
      const double M_D2 = M2_2 - M_L2_1*M_U2_1;
      const double M_iD2 = 1.0/M_D2;
      const double M_y0_1 = Mc1_1*x16 + Mc1_2*x18 + ctrl_d1*ctrl_m1*x8 + on*(tau_load1 + x20*(cos_q1*plant_l1 + x19) + x22*(x21 + x9)) - plant_d1*plant_g*plant_m1*sin_q1 - plant_g*plant_m2*x9 - x1*x10 + x1*x11 + x10*x5 - x11*x5 + x13 - x14 + x4*x8;
      const double M_y0_2 = -M_L2_1*M_y0_1 + Mc1_2*x16 + Mc2_2*x18 + on*(tau_load2 - x19*x20 - x21*x22) - x1*x23 - x13 + x14 + x23*x5;
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = -alpha1*x15 - alpha1*x16;
      dx[5*EXO_LANES + l] = -alpha2*x17 - alpha2*x18;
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
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double q2d_dot = ref[3*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = plant_I2 + plant_m2*(plant_d2*plant_d2);
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x8 = ctrl_g*sin_q1;
      const double x9 = q2dot*q2dot;
      const double x10 = sin_q2*x5;
      const double x11 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x12 = ctrl_d2*ctrl_g*ctrl_m2*x11;
      const double x13 = alpha1*q1dot + z1;
      const double x14 = kd1*(-q1d_dot + q1dot) + kp1*(q1 - q1d) - q1d_ddot + x13;
      const double x15 = -x14;
      const double x16 = alpha2*q2dot + z2;
      const double x17 = kd2*(-q2d_dot + q2dot) + kp2*(q2 - q2d) - q2d_ddot + x16;
      const double x18 = -x17;
      const double x21 = q1dot*q1dot;
      const double x24 = plant_l1*sin_q1;
      const double x25 = sin_q2*x1;
      const double x26 = plant_g*x0*x11;
      const double x27 = 1.0/friction_eps;
      const double x28 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x29 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double x30 = plant_l2*x11;
      const double x31 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double M1_1 = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M1_2 = -x2 - x3;
      const double M2_2 = x3;
      const double Mc1_1 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = -x6 - x7;
      const double x19 = Mc1_1*x15 + Mc1_2*x18 + ctrl_d1*ctrl_m1*x8 - 2*q1dot*q2dot*x10 + x10*x9 + x12 + x4*x8;
      const double x20 = -fmin(fmax(x19, -tau_max1), tau_max1);
      const double Mc2_2 = x7;
      const double x22 = Mc1_2*x15 + Mc2_2*x18 + x10*x21 - x12;
      const double x23 = -fmin(fmax(x22, -tau_max2), tau_max2);
      const double excess1 = x19 + x20;
      const double excess2 = x22 + x23;
      const double M_D1 = M1_1;
      const double M_iD1 = 1.0/M_D1;
      const double M_U2_1 = M1_2;
      const double M_L2_1 = M_U2_1*M_iD1;
      const double M_D2 = M2_2 - M_L2_1*M_U2_1;
      const double M_iD2 = 1.0/M_D2;
      const double M_y0_1 = -friction_b1*q1dot + on*(tau_load1 + x29*(cos_q1*plant_l1 + x28) + x31*(x24 + x30)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - plant_g*plant_m2*x24 - x20 - x25*x9 - x26 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x27)
      ));
      const double M_y0_2 = -M_L2_1*M_y0_1 - friction_b2*q2dot + on*(tau_load2 - x28*x29 - x30*x31) - x21*x25 - x23 + x26 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x27)
      ));
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      const double Mc_D1 = Mc1_1;
      const double Mc_iD1 = 1.0/Mc_D1;
      const double Mc_U2_1 = Mc1_2;
      const double Mc_L2_1 = Mc_U2_1*Mc_iD1;
      const double Mc_D2 = Mc2_2 - Mc_L2_1*Mc_U2_1;
      const double Mc_iD2 = 1.0/Mc_D2;
      const double Mc_y0_1 = -excess1;
      const double Mc_y0_2 = -Mc_L2_1*Mc_y0_1 - excess2;
      const double Mc_x0_2 = Mc_iD2*Mc_y0_2;
      const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 + Mc_iD1*Mc_y0_1;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = -alpha1*x13 - alpha1*(Mc_x0_1 - x14);
      dx[5*EXO_LANES + l] = -alpha2*x16 - alpha2*(Mc_x0_2 - x17);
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
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], z1 = state[4*EXO_LANES + l], z2 = state[5*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double q2d_dot = ref[3*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = plant_I2 + plant_m2*(plant_d2*plant_d2);
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x8 = alpha1*q1dot + z1;
      const double x9 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot - x8;
      const double x10 = alpha2*q2dot + z2;
      const double x11 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot - x10;
      const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x13 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double x14 = plant_l1*sin_q1;
      const double x15 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x16 = plant_l2*x15;
      const double x17 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x18 = ctrl_g*sin_q1;
      const double x19 = sin_q2*(q2dot*q2dot);
      const double x20 = 2*q1dot*q2dot*sin_q2;
      const double x21 = ctrl_d2*ctrl_g*ctrl_m2*x15 - plant_g*x0*x15;
      const double x22 = sin_q2*(q1dot*q1dot);
      const double M1_1 = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M1_2 = x2 + x3;
      const double M2_2 = x3;
      const double Mc1_1 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = x6 + x7;
      const double Mc2_2 = x7;
      const double M_D1 = M1_1;
      const double M_iD1 = 1.0/M_D1;
      const double M_U2_1 = M1_2;
      const double M_L2_1 = M_U2_1*M_iD1;
      const double M_D2 = M2_2 - M_L2_1*M_U2_1;
      const double M_iD2 = 1.0/M_D2;
      const double M_y0_1 = Mc1_1*x9 + Mc1_2*x11 + ctrl_d1*ctrl_m1*x18 + on*(tau_load1 + x13*(cos_q1*plant_l1 + x12) + x17*(x14 + x16)) - plant_d1*plant_g*plant_m1*sin_q1 - plant_g*plant_m2*x14 - x1*x19 + x1*x20 + x18*x4 + x19*x5 - x20*x5 + x21;
      const double M_y0_2 = -M_L2_1*M_y0_1 + Mc1_2*x9 + Mc2_2*x11 + on*(tau_load2 - x12*x13 - x16*x17) - x1*x22 + x21 + x22*x5;
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = -alpha1*x8 - alpha1*x9;
      dx[5*EXO_LANES + l] = -alpha2*x10 - alpha2*x11;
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
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double q2d_dot = ref[3*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = plant_I2 + plant_m2*(plant_d2*plant_d2);
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x8 = ctrl_g*sin_q1;
      const double x9 = q2dot*q2dot;
      const double x10 = sin_q2*x5;
      const double x11 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x12 = ctrl_d2*ctrl_g*ctrl_m2*x11;
      const double x13 = alpha1*q1dot + z1;
      const double x14 = kd1*(-q1d_dot + q1dot) + kp1*(q1 - q1d) - q1d_ddot + x13;
      const double x15 = -x14;
      const double x16 = alpha2*q2dot + z2;
      const double x17 = kd2*(-q2d_dot + q2dot) + kp2*(q2 - q2d) - q2d_ddot + x16;
      const double x18 = -x17;
      const double x21 = q1dot*q1dot;
      const double x24 = plant_l1*sin_q1;
      const double x25 = sin_q2*x1;
      const double x26 = plant_g*x0*x11;
      const double x27 = 1.0/friction_eps;
      const double x28 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x29 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double x30 = plant_l2*x11;
      const double x31 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double M1_1 = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M1_2 = x2 + x3;
      const double M2_2 = x3;
      const double Mc1_1 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = x6 + x7;
      const double x19 = Mc1_1*x15 + Mc1_2*x18 + ctrl_d1*ctrl_m1*x8 - 2*q1dot*q2dot*x10 + x10*x9 + x12 + x4*x8;
      const double x20 = -fmin(fmax(x19, -tau_max1), tau_max1);
      const double Mc2_2 = x7;
      const double x22 = Mc1_2*x15 + Mc2_2*x18 + x10*x21 + x12;
      const double x23 = -fmin(fmax(x22, -tau_max2), tau_max2);
      const double excess1 = x19 + x20;
      const double excess2 = x22 + x23;
      const double M_D1 = M1_1;
      const double M_iD1 = 1.0/M_D1;
      const double M_U2_1 = M1_2;
      const double M_L2_1 = M_U2_1*M_iD1;
      const double M_D2 = M2_2 - M_L2_1*M_U2_1;
      const double M_iD2 = 1.0/M_D2;
      const double M_y0_1 = -friction_b1*q1dot + on*(tau_load1 + x29*(cos_q1*plant_l1 + x28) + x31*(x24 + x30)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - plant_g*plant_m2*x24 - x20 - x25*x9 - x26 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x27)
      ));
      const double M_y0_2 = -M_L2_1*M_y0_1 - friction_b2*q2dot + on*(tau_load2 - x28*x29 - x30*x31) - x21*x25 - x23 - x26 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x27)
      ));
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      const double Mc_D1 = Mc1_1;
      const double Mc_iD1 = 1.0/Mc_D1;
      const double Mc_U2_1 = Mc1_2;
      const double Mc_L2_1 = Mc_U2_1*Mc_iD1;
      const double Mc_D2 = Mc2_2 - Mc_L2_1*Mc_U2_1;
      const double Mc_iD2 = 1.0/Mc_D2;
      const double Mc_y0_1 = -excess1;
      const double Mc_y0_2 = -Mc_L2_1*Mc_y0_1 - excess2;
      const double Mc_x0_2 = Mc_iD2*Mc_y0_2;
      const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 + Mc_iD1*Mc_y0_1;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = -alpha1*x13 - alpha1*(Mc_x0_1 - x14);
      dx[5*EXO_LANES + l] = -alpha2*x16 - alpha2*(Mc_x0_2 - x17);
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
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], qhat1 = state[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double qhat2 = state[6*EXO_LANES + l], what2 = state[7*EXO_LANES + l], z1 = state[8*EXO_LANES + l];
      const double z2 = state[9*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double q2d_dot = ref[3*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double cos_qhat1 = trig[5*EXO_LANES + l], sin_qhat2 = trig[6*EXO_LANES + l];
      const double cos_qhat2 = trig[7*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = plant_I2 + plant_m2*(plant_d2*plant_d2);
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_qhat2*x5;
      const double x7 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x8 = ctrl_g*sin_qhat1;
      const double x9 = plant_l1*sin_q1;
      const double x10 = sin_qhat2*x5;
      const double x11 = sin_q2*x1;
      const double x12 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
      const double x13 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x14 = plant_g*x0*x13;
      const double x15 = -what1;
      const double x16 = -qhat1;
      const double x17 = alpha1*what1 + z1;
      const double x18 = kd1*(-q1d_dot - x15) + kp1*(-q1d - x16) - q1d_ddot + x17;
      const double x19 = -x18;
      const double x20 = -what2;
      const double x21 = -qhat2;
      const double x22 = alpha2*what2 + z2;
      const double x23 = kd2*(-q2d_dot - x20) + kp2*(-q2d - x21) - q2d_ddot + x22;
      const double x24 = -x23;
      const double x25 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x26 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double x27 = plant_l2*x13;
      const double x28 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x29 = -q1 - x16;
      const double x30 = -q2 - x21;
      const double M1_1 = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M1_2 = -x2 - x3;
      const double M2_2 = x3;
      const double Mc1_1 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = -x6 - x7;
      const double Mc2_2 = x7;
      const double M_D1 = M1_1;
      const double M_iD1 = 1.0/M_D1;
      const double M_U2_1 = M1_2;
      const double M_L2_1 = M_U2_1*M_iD1;
      const double M_D2 = M2_2 - M_L2_1*M_U2_1;
      const double M_iD2 = 1.0/M_D2;
      const double M_y0_1 = Mc1_1*x19 + Mc1_2*x24 + ctrl_d1*ctrl_m1*x8 + on*(tau_load1 + x26*(cos_q1*plant_l1 + x25) + x28*(x27 + x9)) - plant_d1*plant_g*plant_m1*sin_q1 - plant_g*plant_m2*x9 + 2*q1dot*q2dot*x11 - 2*what1*what2*x10 + x10*(what2*what2) - x11*q2dot*q2dot + x12 - x14 + x4*x8;
      const double M_y0_2 = -M_L2_1*M_y0_1 + Mc1_2*x19 + Mc2_2*x24 + on*(tau_load2 - x25*x26 - x27*x28) + x10*(what1*what1) - x11*q1dot*q1dot - x12 + x14;
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = -2*theta1*x29 - x15;
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*x17 - x18 - x29*theta1*theta1;
      dx[6*EXO_LANES + l] = -2*theta2*x30 - x20;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x22 - x23 - x30*theta2*theta2;
      dx[8*EXO_LANES + l] = -alpha1*x17 - alpha1*x19;
      dx[9*EXO_LANES + l] = -alpha2*x22 - alpha2*x24;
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
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double q2d_dot = ref[3*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double cos_qhat1 = trig[5*EXO_LANES + l], sin_qhat2 = trig[6*EXO_LANES + l];
      const double cos_qhat2 = trig[7*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = plant_I2 + plant_m2*(plant_d2*plant_d2);
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_qhat2*x5;
      const double x7 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x8 = ctrl_g*sin_qhat1;
      const double x9 = sin_qhat2*x5;
      const double x10 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
      const double x11 = -what1;
      const double x12 = -qhat1;
      const double x13 = alpha1*what1 + z1;
      const double x14 = kd1*(-q1d_dot - x11) + kp1*(-q1d - x12) - q1d_ddot + x13;
      const double x15 = -x14;
      const double x16 = -what2;
      const double x17 = -qhat2;
      const double x18 = alpha2*what2 + z2;
      const double x19 = kd2*(-q2d_dot - x16) + kp2*(-q2d - x17) - q2d_ddot + x18;
      const double x20 = -x19;
      const double x25 = plant_l1*sin_q1;
      const double x26 = sin_q2*x1;
      const double x27 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x28 = plant_g*x0*x27;
      const double x29 = 1.0/friction_eps;
      const double x30 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x31 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double x32 = plant_l2*x27;
      const double x33 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x35 = -q1 - x12;
      const double x36 = -q2 - x17;
      const double M1_1 = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M1_2 = -x2 - x3;
      const double M2_2 = x3;
      const double Mc1_1 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = -x6 - x7;
      const double x21 = Mc1_1*x15 + Mc1_2*x20 + ctrl_d1*ctrl_m1*x8 - 2*what1*what2*x9 + x10 + x4*x8 + x9*(what2*what2);
      const double x22 = -fmin(fmax(x21, -tau_max1), tau_max1);
      const double Mc2_2 = x7;
      const double x23 = Mc1_2*x15 + Mc2_2*x20 - x10 + x9*(what1*what1);
      const double x24 = -fmin(fmax(x23, -tau_max2), tau_max2);
      const double excess1 = x21 + x22;
      const double x34 = -excess1;
      const double excess2 = x23 + x24;
      const double M_D1 = M1_1;
      const double M_iD1 = 1.0/M_D1;
      const double M_U2_1 = M1_2;
      const double M_L2_1 = M_U2_1*M_iD1;
      const double M_D2 = M2_2 - M_L2_1*M_U2_1;
      const double M_iD2 = 1.0/M_D2;
      const double M_y0_1 = -friction_b1*q1dot + on*(tau_load1 + x31*(cos_q1*plant_l1 + x30) + x33*(x25 + x32)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - plant_g*plant_m2*x25 - x22 - x26*q2dot*q2dot - x28 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x29)
      ));
      const double M_y0_2 = -M_L2_1*M_y0_1 - friction_b2*q2dot + on*(tau_load2 - x30*x31 - x32*x33) - x24 - x26*q1dot*q1dot + x28 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x29)
      ));
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      const double Mc_D1 = Mc1_1;
      const double Mc_iD1 = 1.0/Mc_D1;
      const double Mc_U2_1 = Mc1_2;
      const double Mc_L2_1 = Mc_U2_1*Mc_iD1;
      const double Mc_D2 = Mc2_2 - Mc_L2_1*Mc_U2_1;
      const double Mc_iD2 = 1.0/Mc_D2;
      const double Mc_y0_1 = x34;
      const double Mc_y0_2 = -Mc_L2_1*Mc_y0_1 - excess2;
      const double Mc_x0_2 = Mc_iD2*Mc_y0_2;
      const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 + Mc_iD1*Mc_y0_1;
      const double Mc_y1_1 = x34;
      const double Mc_y1_2 = -Mc_L2_1*Mc_y1_1 - excess2;
      const double Mc_x1_2 = Mc_iD2*Mc_y1_2;
      const double Mc_x1_1 = -Mc_L2_1*Mc_x1_2 + Mc_iD1*Mc_y1_1;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = -2*theta1*x35 - x11;
      dx[5*EXO_LANES + l] = Mc_x0_1 + hgo_uses_tauhat*x13 - x14 - x35*theta1*theta1;
      dx[6*EXO_LANES + l] = -2*theta2*x36 - x16;
      dx[7*EXO_LANES + l] = Mc_x0_2 + hgo_uses_tauhat*x18 - x19 - x36*theta2*theta2;
      dx[8*EXO_LANES + l] = -alpha1*x13 - alpha1*(Mc_x1_1 - x14);
      dx[9*EXO_LANES + l] = -alpha2*x18 - alpha2*(Mc_x1_2 - x19);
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
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], qhat1 = state[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double qhat2 = state[6*EXO_LANES + l], what2 = state[7*EXO_LANES + l], z1 = state[8*EXO_LANES + l];
      const double z2 = state[9*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double q2d_dot = ref[3*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double cos_qhat1 = trig[5*EXO_LANES + l], sin_qhat2 = trig[6*EXO_LANES + l];
      const double cos_qhat2 = trig[7*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = plant_I2 + plant_m2*(plant_d2*plant_d2);
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_qhat2*x5;
      const double x7 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x8 = -what1;
      const double x9 = -qhat1;
      const double x10 = alpha1*what1 + z1;
      const double x11 = kd1*(-q1d_dot - x8) + kp1*(-q1d - x9) - q1d_ddot + x10;
      const double x12 = -x11;
      const double x13 = -what2;
      const double x14 = -qhat2;
      const double x15 = alpha2*what2 + z2;
      const double x16 = kd2*(-q2d_dot - x13) + kp2*(-q2d - x14) - q2d_ddot + x15;
      const double x17 = -x16;
      const double x18 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x19 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double x20 = plant_l1*sin_q1;
      const double x21 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x22 = plant_l2*x21;
      const double x23 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x24 = ctrl_g*sin_qhat1;
      const double x25 = sin_qhat2*x5;
      const double x26 = sin_q2*x1;
      const double x27 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1) - plant_g*x0*x21;
      const double x28 = -q1 - x9;
      const double x29 = -q2 - x14;
      const double M1_1 = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M1_2 = x2 + x3;
      const double M2_2 = x3;
      const double Mc1_1 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = x6 + x7;
      const double Mc2_2 = x7;
      const double M_D1 = M1_1;
      const double M_iD1 = 1.0/M_D1;
      const double M_U2_1 = M1_2;
      const double M_L2_1 = M_U2_1*M_iD1;
      const double M_D2 = M2_2 - M_L2_1*M_U2_1;
      const double M_iD2 = 1.0/M_D2;
      const double M_y0_1 = Mc1_1*x12 + Mc1_2*x17 + ctrl_d1*ctrl_m1*x24 + on*(tau_load1 + x19*(cos_q1*plant_l1 + x18) + x23*(x20 + x22)) - plant_d1*plant_g*plant_m1*sin_q1 - plant_g*plant_m2*x20 + 2*q1dot*q2dot*x26 - 2*what1*what2*x25 + x24*x4 + x25*(what2*what2) - x26*q2dot*q2dot + x27;
      const double M_y0_2 = -M_L2_1*M_y0_1 + Mc1_2*x12 + Mc2_2*x17 + on*(tau_load2 - x18*x19 - x22*x23) + x25*(what1*what1) - x26*q1dot*q1dot + x27;
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = -2*theta1*x28 - x8;
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*x10 - x11 - x28*theta1*theta1;
      dx[6*EXO_LANES + l] = -2*theta2*x29 - x13;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x15 - x16 - x29*theta2*theta2;
      dx[8*EXO_LANES + l] = -alpha1*x10 - alpha1*x12;
      dx[9*EXO_LANES + l] = -alpha2*x15 - alpha2*x17;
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
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double q2d_dot = ref[3*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double cos_qhat1 = trig[5*EXO_LANES + l], sin_qhat2 = trig[6*EXO_LANES + l];
      const double cos_qhat2 = trig[7*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = plant_I2 + plant_m2*(plant_d2*plant_d2);
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_qhat2*x5;
      const double x7 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x8 = ctrl_g*sin_qhat1;
      const double x9 = sin_qhat2*x5;
      const double x10 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
      const double x11 = -what1;
      const double x12 = -qhat1;
      const double x13 = alpha1*what1 + z1;
      const double x14 = kd1*(-q1d_dot - x11) + kp1*(-q1d - x12) - q1d_ddot + x13;
      const double x15 = -x14;
      const double x16 = -what2;
      const double x17 = -qhat2;
      const double x18 = alpha2*what2 + z2;
      const double x19 = kd2*(-q2d_dot - x16) + kp2*(-q2d - x17) - q2d_ddot + x18;
      const double x20 = -x19;
      const double x25 = plant_l1*sin_q1;
      const double x26 = sin_q2*x1;
      const double x27 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x28 = plant_g*x0*x27;
      const double x29 = 1.0/friction_eps;
      const double x30 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x31 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double x32 = plant_l2*x27;
      const double x33 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x35 = -q1 - x12;
      const double x36 = -q2 - x17;
      const double M1_1 = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M1_2 = x2 + x3;
      const double M2_2 = x3;
      const double Mc1_1 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = x6 + x7;
      const double x21 = Mc1_1*x15 + Mc1_2*x20 + ctrl_d1*ctrl_m1*x8 - 2*what1*what2*x9 + x10 + x4*x8 + x9*(what2*what2);
      const double x22 = -fmin(fmax(x21, -tau_max1), tau_max1);
      const double Mc2_2 = x7;
      const double x23 = Mc1_2*x15 + Mc2_2*x20 + x10 + x9*(what1*what1);
      const double x24 = -fmin(fmax(x23, -tau_max2), tau_max2);
      const double excess1 = x21 + x22;
      const double x34 = -excess1;
      const double excess2 = x23 + x24;
      const double M_D1 = M1_1;
      const double M_iD1 = 1.0/M_D1;
      const double M_U2_1 = M1_2;
      const double M_L2_1 = M_U2_1*M_iD1;
      const double M_D2 = M2_2 - M_L2_1*M_U2_1;
      const double M_iD2 = 1.0/M_D2;
      const double M_y0_1 = -friction_b1*q1dot + on*(tau_load1 + x31*(cos_q1*plant_l1 + x30) + x33*(x25 + x32)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - plant_g*plant_m2*x25 - x22 - x26*q2dot*q2dot - x28 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x29)
      ));
      const double M_y0_2 = -M_L2_1*M_y0_1 - friction_b2*q2dot + on*(tau_load2 - x30*x31 - x32*x33) - x24 - x26*q1dot*q1dot - x28 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x29)
      ));
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      const double Mc_D1 = Mc1_1;
      const double Mc_iD1 = 1.0/Mc_D1;
      const double Mc_U2_1 = Mc1_2;
      const double Mc_L2_1 = Mc_U2_1*Mc_iD1;
      const double Mc_D2 = Mc2_2 - Mc_L2_1*Mc_U2_1;
      const double Mc_iD2 = 1.0/Mc_D2;
      const double Mc_y0_1 = x34;
      const double Mc_y0_2 = -Mc_L2_1*Mc_y0_1 - excess2;
      const double Mc_x0_2 = Mc_iD2*Mc_y0_2;
      const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 + Mc_iD1*Mc_y0_1;
      const double Mc_y1_1 = x34;
      const double Mc_y1_2 = -Mc_L2_1*Mc_y1_1 - excess2;
      const double Mc_x1_2 = Mc_iD2*Mc_y1_2;
      const double Mc_x1_1 = -Mc_L2_1*Mc_x1_2 + Mc_iD1*Mc_y1_1;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = -2*theta1*x35 - x11;
      dx[5*EXO_LANES + l] = Mc_x0_1 + hgo_uses_tauhat*x13 - x14 - x35*theta1*theta1;
      dx[6*EXO_LANES + l] = -2*theta2*x36 - x16;
      dx[7*EXO_LANES + l] = Mc_x0_2 + hgo_uses_tauhat*x18 - x19 - x36*theta2*theta2;
      dx[8*EXO_LANES + l] = -alpha1*x13 - alpha1*(Mc_x1_1 - x14);
      dx[9*EXO_LANES + l] = -alpha2*x18 - alpha2*(Mc_x1_2 - x19);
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
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], xi1 = state[4*EXO_LANES + l], xi2 = state[5*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double q2d_dot = ref[3*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = plant_I2 + plant_m2*(plant_d2*plant_d2);
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x9 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x10 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double x11 = plant_l1*sin_q1;
      const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x13 = plant_l2*x12;
      const double x14 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x15 = ctrl_g*sin_q1;
      const double x16 = ctrl_d2*ctrl_g*ctrl_m2*x12;
      const double x17 = plant_g*x0*x12;
      const double x18 = sin_q2*(q2dot*q2dot);
      const double x19 = 2*q1dot;
      const double x20 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
      const double x21 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
      const double x22 = sin_q2*x5;
      const double x26 = sin_q2*(q1dot*q1dot);
      const double M1_1 = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M1_2 = -x2 - x3;
      const double M2_2 = x3;
      const double Mc1_1 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = -x6 - x7;
      const double x8 = alpha1*(Mc1_1*q1dot + Mc1_2*q2dot - xi1);
      const double Mc2_2 = x7;
      const double x24 = alpha2*(Mc1_2*q1dot + Mc2_2*q2dot - xi2);
      const double M_D1 = M1_1;
      const double M_iD1 = 1.0/M_D1;
      const double M_U2_1 = M1_2;
      const double M_L2_1 = M_U2_1*M_iD1;
      const double M_D2 = M2_2 - M_L2_1*M_U2_1;
      const double M_iD2 = 1.0/M_D2;
      const double r_do1 = x8;
      const double x23 = Mc1_1*x20 + Mc1_2*x21 - q2dot*x19*x22 - r_do1 + x18*x5;
      const double M_y0_1 = ctrl_d1*ctrl_m1*x15 + on*(tau_load1 + x10*(cos_q1*plant_l1 + x9) + x14*(x11 + x13)) - plant_d1*plant_g*plant_m1*sin_q1 - plant_g*plant_m2*x11 + q2dot*sin_q2*x1*x19 - x1*x18 + x15*x4 + x16 - x17 + x23;
      const double r_do2 = x24;
      const double x25 = -r_do2;
      const double x27 = Mc1_2*x20 + Mc2_2*x21 + x25 + x26*x5;
      const double M_y0_2 = -M_L2_1*M_y0_1 + on*(tau_load2 - x10*x9 - x13*x14) - x1*x26 - x16 + x17 + x27;
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = x23 + x8;
      dx[5*EXO_LANES + l] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x22) + x24 + x27;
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
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double q2d_dot = ref[3*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = plant_I2 + plant_m2*(plant_d2*plant_d2);
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x9 = ctrl_g*sin_q1;
      const double x10 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x11 = ctrl_d2*ctrl_g*ctrl_m2*x10;
      const double x12 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
      const double x13 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
      const double x14 = sin_q2*(q2dot*q2dot);
      const double x15 = sin_q2*x5;
      const double x19 = plant_l1*sin_q1;
      const double x20 = plant_g*x0*x10;
      const double x21 = 1.0/friction_eps;
      const double x22 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x23 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double x24 = plant_l2*x10;
      const double x25 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x28 = sin_q2*(q1dot*q1dot);
      const double M1_1 = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M1_2 = -x2 - x3;
      const double M2_2 = x3;
      const double Mc1_1 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = -x6 - x7;
      const double x8 = alpha1*(Mc1_1*q1dot + Mc1_2*q2dot - xi1);
      const double Mc2_2 = x7;
      const double x26 = alpha2*(Mc1_2*q1dot + Mc2_2*q2dot - xi2);
      const double M_D1 = M1_1;
      const double M_iD1 = 1.0/M_D1;
      const double M_U2_1 = M1_2;
      const double M_L2_1 = M_U2_1*M_iD1;
      const double M_D2 = M2_2 - M_L2_1*M_U2_1;
      const double M_iD2 = 1.0/M_D2;
      const double r_do1 = x8;
      const double x16 = Mc1_1*x12 + Mc1_2*x13 - 2*q1dot*q2dot*x15 - r_do1 + x14*x5;
      const double x17 = ctrl_d1*ctrl_m1*x9 + x11 + x16 + x4*x9;
      const double x18 = -fmin(fmax(x17, -tau_max1), tau_max1);
      const double excess1 = x17 + x18;
      const double M_y0_1 = -friction_b1*q1dot + on*(tau_load1 + x23*(cos_q1*plant_l1 + x22) + x25*(x19 + x24)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - plant_g*plant_m2*x19 - x1*x14 - x18 - x20 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x21)
      ));
      const double r_do2 = x26;
      const double x27 = -r_do2;
      const double x29 = Mc1_2*x12 + Mc2_2*x13 + x27 + x28*x5;
      const double x30 = -x11 + x29;
      const double x31 = -fmin(fmax(x30, -tau_max2), tau_max2);
      const double excess2 = x30 + x31;
      const double M_y0_2 = -M_L2_1*M_y0_1 - friction_b2*q2dot + on*(tau_load2 - x22*x23 - x24*x25) - x1*x28 + x20 - x31 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x21)
      ));
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = -excess1 + x16 + x8;
      dx[5*EXO_LANES + l] = -excess2 + q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x15) + x26 + x29;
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
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], xi1 = state[4*EXO_LANES + l], xi2 = state[5*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double q2d_dot = ref[3*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = plant_I2 + plant_m2*(plant_d2*plant_d2);
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x9 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x10 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double x11 = plant_l1*sin_q1;
      const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x13 = plant_l2*x12;
      const double x14 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x15 = ctrl_g*sin_q1;
      const double x16 = sin_q2*(q2dot*q2dot);
      const double x17 = 2*q1dot;
      const double x18 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
      const double x19 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
      const double x20 = sin_q2*x5;
      const double x22 = ctrl_d2*ctrl_g*ctrl_m2*x12 - plant_g*x0*x12;
      const double x25 = sin_q2*(q1dot*q1dot);
      const double M1_1 = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M1_2 = x2 + x3;
      const double M2_2 = x3;
      const double Mc1_1 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = x6 + x7;
      const double x8 = alpha1*(Mc1_1*q1dot + Mc1_2*q2dot - xi1);
      const double Mc2_2 = x7;
      const double x23 = alpha2*(Mc1_2*q1dot + Mc2_2*q2dot - xi2);
      const double M_D1 = M1_1;
      const double M_iD1 = 1.0/M_D1;
      const double M_U2_1 = M1_2;
      const double M_L2_1 = M_U2_1*M_iD1;
      const double M_D2 = M2_2 - M_L2_1*M_U2_1;
      const double M_iD2 = 1.0/M_D2;
      const double r_do1 = x8;
      const double x21 = Mc1_1*x18 + Mc1_2*x19 - q2dot*x17*x20 - r_do1 + x16*x5;
      const double M_y0_1 = ctrl_d1*ctrl_m1*x15 + on*(tau_load1 + x10*(cos_q1*plant_l1 + x9) + x14*(x11 + x13)) - plant_d1*plant_g*plant_m1*sin_q1 - plant_g*plant_m2*x11 + q2dot*sin_q2*x1*x17 - x1*x16 + x15*x4 + x21 + x22;
      const double r_do2 = x23;
      const double x24 = -r_do2;
      const double x26 = Mc1_2*x18 + Mc2_2*x19 + x24 + x25*x5;
      const double M_y0_2 = -M_L2_1*M_y0_1 + on*(tau_load2 - x10*x9 - x13*x14) - x1*x25 + x22 + x26;
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = x21 + x8;
      dx[5*EXO_LANES + l] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x20) + x23 + x26;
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
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double q2d_dot = ref[3*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = plant_I2 + plant_m2*(plant_d2*plant_d2);
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x9 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x10 = ctrl_d2*ctrl_g*ctrl_m2*x9;
      const double x11 = ctrl_g*sin_q1;
      const double x12 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
      const double x13 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
      const double x14 = sin_q2*(q2dot*q2dot);
      const double x15 = sin_q2*x5;
      const double x19 = plant_l1*sin_q1;
      const double x20 = plant_g*x0*x9;
      const double x21 = 1.0/friction_eps;
      const double x22 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x23 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double x24 = plant_l2*x9;
      const double x25 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x28 = sin_q2*(q1dot*q1dot);
      const double M1_1 = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M1_2 = x2 + x3;
      const double M2_2 = x3;
      const double Mc1_1 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = x6 + x7;
      const double x8 = alpha1*(Mc1_1*q1dot + Mc1_2*q2dot - xi1);
      const double Mc2_2 = x7;
      const double x26 = alpha2*(Mc1_2*q1dot + Mc2_2*q2dot - xi2);
      const double M_D1 = M1_1;
      const double M_iD1 = 1.0/M_D1;
      const double M_U2_1 = M1_2;
      const double M_L2_1 = M_U2_1*M_iD1;
      const double M_D2 = M2_2 - M_L2_1*M_U2_1;
      const double M_iD2 = 1.0/M_D2;
      const double r_do1 = x8;
      const double x16 = Mc1_1*x12 + Mc1_2*x13 - 2*q1dot*q2dot*x15 - r_do1 + x14*x5;
      const double x17 = ctrl_d1*ctrl_m1*x11 + x10 + x11*x4 + x16;
      const double x18 = -fmin(fmax(x17, -tau_max1), tau_max1);
      const double excess1 = x17 + x18;
      const double M_y0_1 = -friction_b1*q1dot + on*(tau_load1 + x23*(cos_q1*plant_l1 + x22) + x25*(x19 + x24)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - plant_g*plant_m2*x19 - x1*x14 - x18 - x20 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x21)
      ));
      const double r_do2 = x26;
      const double x27 = -r_do2;
      const double x29 = Mc1_2*x12 + Mc2_2*x13 + x27 + x28*x5;
      const double x30 = x10 + x29;
      const double x31 = -fmin(fmax(x30, -tau_max2), tau_max2);
      const double excess2 = x30 + x31;
      const double M_y0_2 = -M_L2_1*M_y0_1 - friction_b2*q2dot + on*(tau_load2 - x22*x23 - x24*x25) - x1*x28 - x20 - x31 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x21)
      ));
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = -excess1 + x16 + x8;
      dx[5*EXO_LANES + l] = -excess2 + q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x15) + x26 + x29;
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
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], qhat1 = state[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double qhat2 = state[6*EXO_LANES + l], what2 = state[7*EXO_LANES + l], xi1 = state[8*EXO_LANES + l];
      const double xi2 = state[9*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double q2d_dot = ref[3*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double cos_qhat1 = trig[5*EXO_LANES + l], sin_qhat2 = trig[6*EXO_LANES + l];
      const double cos_qhat2 = trig[7*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = plant_I2 + plant_m2*(plant_d2*plant_d2);
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_qhat2*x5;
      const double x7 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x9 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x10 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double x11 = plant_l1*sin_q1;
      const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x13 = plant_l2*x12;
      const double x14 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x15 = ctrl_g*sin_qhat1;
      const double x16 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
      const double x17 = plant_g*x0*x12;
      const double x18 = sin_q2*x1;
      const double x20 = -what1;
      const double x21 = kd1*(-q1d_dot - x20);
      const double x22 = -qhat1;
      const double x23 = kp1*(-q1d - x22);
      const double x24 = q1d_ddot - x21 - x23;
      const double x25 = -what2;
      const double x26 = kd2*(-q2d_dot - x25);
      const double x27 = -qhat2;
      const double x28 = kp2*(-q2d - x27);
      const double x29 = q2d_ddot - x26 - x28;
      const double x30 = sin_qhat2*x5;
      const double x35 = -q1 - x22;
      const double x36 = -q2 - x27;
      const double M1_1 = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M1_2 = -x2 - x3;
      const double M2_2 = x3;
      const double Mc1_1 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = -x6 - x7;
      const double x8 = alpha1*(Mc1_1*what1 + Mc1_2*what2 - xi1);
      const double Mc2_2 = x7;
      const double x32 = alpha2*(Mc1_2*what1 + Mc2_2*what2 - xi2);
      const double Mc_D1 = Mc1_1;
      const double Mc_iD1 = 1.0/Mc_D1;
      const double Mc_U2_1 = Mc1_2;
      const double Mc_L2_1 = Mc_U2_1*Mc_iD1;
      const double Mc_D2 = Mc2_2 - Mc_L2_1*Mc_U2_1;
      const double Mc_iD2 = 1.0/Mc_D2;
      const double M_D1 = M1_1;
      const double M_iD1 = 1.0/M_D1;
      const double M_U2_1 = M1_2;
      const double M_L2_1 = M_U2_1*M_iD1;
      const double M_D2 = M2_2 - M_L2_1*M_U2_1;
      const double M_iD2 = 1.0/M_D2;
      const double r_do1 = x8;
      const double x19 = -r_do1;
      const double x31 = Mc1_1*x24 + Mc1_2*x29 - 2*what1*what2*x30 + x19 + x30*(what2*what2);
      const double M_y0_1 = ctrl_d1*ctrl_m1*x15 + on*(tau_load1 + x10*(cos_q1*plant_l1 + x9) + x14*(x11 + x13)) - plant_d1*plant_g*plant_m1*sin_q1 - plant_g*plant_m2*x11 + 2*q1dot*q2dot*x18 + x15*x4 + x16 - x17 - x18*q2dot*q2dot + x31;
      const double Mc_y1_1 = x19;
      const double r_do2 = x32;
      const double x33 = -r_do2;
      const double x34 = Mc1_2*x24 + Mc2_2*x29 + x30*(what1*what1) + x33;
      const double Mc_y0_2 = -Mc_L2_1*r_do1 - x33;
      const double Mc_x0_2 = Mc_iD2*Mc_y0_2;
      const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 + Mc_iD1*r_do1;
      const double M_y0_2 = -M_L2_1*M_y0_1 + on*(tau_load2 - x10*x9 - x13*x14) - x16 + x17 - x18*q1dot*q1dot + x34;
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      const double Mc_y1_2 = -Mc_L2_1*Mc_y1_1 - r_do2;
      const double Mc_x1_2 = Mc_iD2*Mc_y1_2;
      const double Mc_x1_1 = -Mc_L2_1*Mc_x1_2 + Mc_iD1*Mc_y1_1;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = -2*theta1*x35 - x20;
      dx[5*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + q1d_ddot - x21 - x23 - x35*theta1*theta1;
      dx[6*EXO_LANES + l] = -2*theta2*x36 - x25;
      dx[7*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + q2d_ddot - x26 - x28 - x36*theta2*theta2;
      dx[8*EXO_LANES + l] = x31 + x8;
      dx[9*EXO_LANES + l] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x30) + x32 + x34;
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
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double q2d_dot = ref[3*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double cos_qhat1 = trig[5*EXO_LANES + l], sin_qhat2 = trig[6*EXO_LANES + l];
      const double cos_qhat2 = trig[7*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = plant_I2 + plant_m2*(plant_d2*plant_d2);
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_qhat2*x5;
      const double x7 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x9 = ctrl_g*sin_qhat1;
      const double x10 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
      const double x11 = -what1;
      const double x12 = kd1*(-q1d_dot - x11);
      const double x13 = -qhat1;
      const double x14 = kp1*(-q1d - x13);
      const double x15 = q1d_ddot - x12 - x14;
      const double x16 = -what2;
      const double x17 = kd2*(-q2d_dot - x16);
      const double x18 = -qhat2;
      const double x19 = kp2*(-q2d - x18);
      const double x20 = q2d_ddot - x17 - x19;
      const double x21 = sin_qhat2*x5;
      const double x25 = plant_l1*sin_q1;
      const double x26 = sin_q2*x1;
      const double x27 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x28 = plant_g*x0*x27;
      const double x29 = 1.0/friction_eps;
      const double x30 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x31 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double x32 = plant_l2*x27;
      const double x33 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x39 = -q1 - x13;
      const double x40 = -q2 - x18;
      const double M1_1 = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M1_2 = -x2 - x3;
      const double M2_2 = x3;
      const double Mc1_1 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = -x6 - x7;
      const double x8 = alpha1*(Mc1_1*what1 + Mc1_2*what2 - xi1);
      const double Mc2_2 = x7;
      const double x34 = alpha2*(Mc1_2*what1 + Mc2_2*what2 - xi2);
      const double Mc_D1 = Mc1_1;
      const double Mc_iD1 = 1.0/Mc_D1;
      const double Mc_U2_1 = Mc1_2;
      const double Mc_L2_1 = Mc_U2_1*Mc_iD1;
      const double Mc_D2 = Mc2_2 - Mc_L2_1*Mc_U2_1;
      const double Mc_iD2 = 1.0/Mc_D2;
      const double M_D1 = M1_1;
      const double M_iD1 = 1.0/M_D1;
      const double M_U2_1 = M1_2;
      const double M_L2_1 = M_U2_1*M_iD1;
      const double M_D2 = M2_2 - M_L2_1*M_U2_1;
      const double M_iD2 = 1.0/M_D2;
      const double r_do1 = x8;
      const double x22 = Mc1_1*x15 + Mc1_2*x20 - r_do1 - 2*what1*what2*x21 + x21*(what2*what2);
      const double x23 = ctrl_d1*ctrl_m1*x9 + x10 + x22 + x4*x9;
      const double x24 = -fmin(fmax(x23, -tau_max1), tau_max1);
      const double excess1 = x23 + x24;
      const double M_y0_1 = -friction_b1*q1dot + on*(tau_load1 + x31*(cos_q1*plant_l1 + x30) + x33*(x25 + x32)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - plant_g*plant_m2*x25 - x24 - x26*q2dot*q2dot - x28 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x29)
      ));
      const double Mc_y1_1 = -excess1 - r_do1;
      const double r_do2 = x34;
      const double x35 = -r_do2;
      const double x36 = Mc1_2*x15 + Mc2_2*x20 + x21*(what1*what1) + x35;
      const double x37 = -x10 + x36;
      const double x38 = -fmin(fmax(x37, -tau_max2), tau_max2);
      const double Mc_y0_2 = -Mc_L2_1*r_do1 - x35;
      const double Mc_x0_2 = Mc_iD2*Mc_y0_2;
      const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 + Mc_iD1*r_do1;
      const double excess2 = x37 + x38;
      const double M_y0_2 = -M_L2_1*M_y0_1 - friction_b2*q2dot + on*(tau_load2 - x30*x31 - x32*x33) - x26*q1dot*q1dot + x28 - x38 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x29)
      ));
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      const double Mc_y1_2 = -Mc_L2_1*Mc_y1_1 - excess2 - r_do2;
      const double Mc_x1_2 = Mc_iD2*Mc_y1_2;
      const double Mc_x1_1 = -Mc_L2_1*Mc_x1_2 + Mc_iD1*Mc_y1_1;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = -2*theta1*x39 - x11;
      dx[5*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + q1d_ddot - x12 - x14 - x39*theta1*theta1;
      dx[6*EXO_LANES + l] = -2*theta2*x40 - x16;
      dx[7*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + q2d_ddot - x17 - x19 - x40*theta2*theta2;
      dx[8*EXO_LANES + l] = -excess1 + x22 + x8;
      dx[9*EXO_LANES + l] = -excess2 + what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x21) + x34 + x36;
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
      const double tau_load1 = p[40*EXO_LANES + l], tau_load2 = p[41*EXO_LANES + l];
      const double k11 = p[32*EXO_LANES + l], k12 = p[33*EXO_LANES + l], k21 = p[34*EXO_LANES + l];
      const double k22 = p[35*EXO_LANES + l];
      const double r11 = p[36*EXO_LANES + l], r12 = p[37*EXO_LANES + l], r21 = p[38*EXO_LANES + l];
      const double r22 = p[39*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], qhat1 = state[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double qhat2 = state[6*EXO_LANES + l], what2 = state[7*EXO_LANES + l], xi1 = state[8*EXO_LANES + l];
      const double xi2 = state[9*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double q2d_dot = ref[3*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double cos_qhat1 = trig[5*EXO_LANES + l], sin_qhat2 = trig[6*EXO_LANES + l];
      const double cos_qhat2 = trig[7*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = plant_I2 + plant_m2*(plant_d2*plant_d2);
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_qhat2*x5;
      const double x7 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x9 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x10 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double x11 = plant_l1*sin_q1;
      const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x13 = plant_l2*x12;
      const double x14 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x15 = ctrl_g*sin_qhat1;
      const double x16 = sin_q2*x1;
      const double x18 = -what1;
      const double x19 = kd1*(-q1d_dot - x18);
      const double x20 = -qhat1;
      const double x21 = kp1*(-q1d - x20);
      const double x22 = q1d_ddot - x19 - x21;
      const double x23 = -what2;
      const double x24 = kd2*(-q2d_dot - x23);
      const double x25 = -qhat2;
      const double x26 = kp2*(-q2d - x25);
      const double x27 = q2d_ddot - x24 - x26;
      const double x28 = sin_qhat2*x5;
      const double x30 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1) - plant_g*x0*x12;
      const double x34 = -q1 - x20;
      const double x35 = -q2 - x25;
      const double M1_1 = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M1_2 = x2 + x3;
      const double M2_2 = x3;
      const double Mc1_1 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = x6 + x7;
      const double x8 = alpha1*(Mc1_1*what1 + Mc1_2*what2 - xi1);
      const double Mc2_2 = x7;
      const double x31 = alpha2*(Mc1_2*what1 + Mc2_2*what2 - xi2);
      const double Mc_D1 = Mc1_1;
      const double Mc_iD1 = 1.0/Mc_D1;
      const double Mc_U2_1 = Mc1_2;
      const double Mc_L2_1 = Mc_U2_1*Mc_iD1;
      const double Mc_D2 = Mc2_2 - Mc_L2_1*Mc_U2_1;
      const double Mc_iD2 = 1.0/Mc_D2;
      const double M_D1 = M1_1;
      const double M_iD1 = 1.0/M_D1;
      const double M_U2_1 = M1_2;
      const double M_L2_1 = M_U2_1*M_iD1;
      const double M_D2 = M2_2 - M_L2_1*M_U2_1;
      const double M_iD2 = 1.0/M_D2;
      const double r_do1 = x8;
      const double x17 = -r_do1;
      const double x29 = Mc1_1*x22 + Mc1_2*x27 - 2*what1*what2*x28 + x17 + x28*(what2*what2);
      const double M_y0_1 = ctrl_d1*ctrl_m1*x15 + on*(tau_load1 + x10*(cos_q1*plant_l1 + x9) + x14*(x11 + x13)) - plant_d1*plant_g*plant_m1*sin_q1 - plant_g*plant_m2*x11 + 2*q1dot*q2dot*x16 + x15*x4 - x16*q2dot*q2dot + x29 + x30;
      const double Mc_y1_1 = x17;
      const double r_do2 = x31;
      const double x32 = -r_do2;
      const double x33 = Mc1_2*x22 + Mc2_2*x27 + x28*(what1*what1) + x32;
      const double Mc_y0_2 = -Mc_L2_1*r_do1 - x32;
      const double Mc_x0_2 = Mc_iD2*Mc_y0_2;
      const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 + Mc_iD1*r_do1;
      const double M_y0_2 = -M_L2_1*M_y0_1 + on*(tau_load2 - x10*x9 - x13*x14) - x16*q1dot*q1dot + x30 + x33;
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      const double Mc_y1_2 = -Mc_L2_1*Mc_y1_1 - r_do2;
      const double Mc_x1_2 = Mc_iD2*Mc_y1_2;
      const double Mc_x1_1 = -Mc_L2_1*Mc_x1_2 + Mc_iD1*Mc_y1_1;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = -2*theta1*x34 - x18;
      dx[5*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + q1d_ddot - x19 - x21 - x34*theta1*theta1;
      dx[6*EXO_LANES + l] = -2*theta2*x35 - x23;
      dx[7*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + q2d_ddot - x24 - x26 - x35*theta2*theta2;
      dx[8*EXO_LANES + l] = x29 + x8;
      dx[9*EXO_LANES + l] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x28) + x31 + x33;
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
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q1d_dot = ref[2*EXO_LANES + l];
      const double q2d_dot = ref[3*EXO_LANES + l], q1d_ddot = ref[4*EXO_LANES + l], q2d_ddot = ref[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double cos_qhat1 = trig[5*EXO_LANES + l], sin_qhat2 = trig[6*EXO_LANES + l];
      const double cos_qhat2 = trig[7*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = plant_I2 + plant_m2*(plant_d2*plant_d2);
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_qhat2*x5;
      const double x7 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x9 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
      const double x10 = ctrl_g*sin_qhat1;
      const double x11 = -what1;
      const double x12 = kd1*(-q1d_dot - x11);
      const double x13 = -qhat1;
      const double x14 = kp1*(-q1d - x13);
      const double x15 = q1d_ddot - x12 - x14;
      const double x16 = -what2;
      const double x17 = kd2*(-q2d_dot - x16);
      const double x18 = -qhat2;
      const double x19 = kp2*(-q2d - x18);
      const double x20 = q2d_ddot - x17 - x19;
      const double x21 = sin_qhat2*x5;
      const double x25 = plant_l1*sin_q1;
      const double x26 = sin_q2*x1;
      const double x27 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x28 = plant_g*x0*x27;
      const double x29 = 1.0/friction_eps;
      const double x30 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x31 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21);
      const double x32 = plant_l2*x27;
      const double x33 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22);
      const double x39 = -q1 - x13;
      const double x40 = -q2 - x18;
      const double M1_1 = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M1_2 = x2 + x3;
      const double M2_2 = x3;
      const double Mc1_1 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = x6 + x7;
      const double x8 = alpha1*(Mc1_1*what1 + Mc1_2*what2 - xi1);
      const double Mc2_2 = x7;
      const double x34 = alpha2*(Mc1_2*what1 + Mc2_2*what2 - xi2);
      const double Mc_D1 = Mc1_1;
      const double Mc_iD1 = 1.0/Mc_D1;
      const double Mc_U2_1 = Mc1_2;
      const double Mc_L2_1 = Mc_U2_1*Mc_iD1;
      const double Mc_D2 = Mc2_2 - Mc_L2_1*Mc_U2_1;
      const double Mc_iD2 = 1.0/Mc_D2;
      const double M_D1 = M1_1;
      const double M_iD1 = 1.0/M_D1;
      const double M_U2_1 = M1_2;
      const double M_L2_1 = M_U2_1*M_iD1;
      const double M_D2 = M2_2 - M_L2_1*M_U2_1;
      const double M_iD2 = 1.0/M_D2;
      const double r_do1 = x8;
      const double x22 = Mc1_1*x15 + Mc1_2*x20 - r_do1 - 2*what1*what2*x21 + x21*(what2*what2);
      const double x23 = ctrl_d1*ctrl_m1*x10 + x10*x4 + x22 + x9;
      const double x24 = -fmin(fmax(x23, -tau_max1), tau_max1);
      const double excess1 = x23 + x24;
      const double M_y0_1 = -friction_b1*q1dot + on*(tau_load1 + x31*(cos_q1*plant_l1 + x30) + x33*(x25 + x32)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - plant_g*plant_m2*x25 - x24 - x26*q2dot*q2dot - x28 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x29)
      ));
      const double Mc_y1_1 = -excess1 - r_do1;
      const double r_do2 = x34;
      const double x35 = -r_do2;
      const double x36 = Mc1_2*x15 + Mc2_2*x20 + x21*(what1*what1) + x35;
      const double x37 = x36 + x9;
      const double x38 = -fmin(fmax(x37, -tau_max2), tau_max2);
      const double Mc_y0_2 = -Mc_L2_1*r_do1 - x35;
      const double Mc_x0_2 = Mc_iD2*Mc_y0_2;
      const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 + Mc_iD1*r_do1;
      const double excess2 = x37 + x38;
      const double M_y0_2 = -M_L2_1*M_y0_1 - friction_b2*q2dot + on*(tau_load2 - x30*x31 - x32*x33) - x26*q1dot*q1dot - x28 - x38 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x29)
      ));
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      const double Mc_y1_2 = -Mc_L2_1*Mc_y1_1 - excess2 - r_do2;
      const double Mc_x1_2 = Mc_iD2*Mc_y1_2;
      const double Mc_x1_1 = -Mc_L2_1*Mc_x1_2 + Mc_iD1*Mc_y1_1;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = -2*theta1*x39 - x11;
      dx[5*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + q1d_ddot - x12 - x14 - x39*theta1*theta1;
      dx[6*EXO_LANES + l] = -2*theta2*x40 - x16;
      dx[7*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + q2d_ddot - x17 - x19 - x40*theta2*theta2;
      dx[8*EXO_LANES + l] = -excess1 + x22 + x8;
      dx[9*EXO_LANES + l] = -excess2 + what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x21) + x34 + x36;
   }
}
