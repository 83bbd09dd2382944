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
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = -x2 - x3;
      const double M_L2_1 = M1_2*M_iD1;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double x13 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x18 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x19 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x20 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x17 = cos_q1_m_q2*plant_l2;
      const double x21 = on*(p[40*EXO_LANES + l] + x18*(cos_q1*plant_l1 + x17) + x19*(x13 + x20));
      const double x8 = sin_q2*x1;
      const double x9 = 2*q1dot*q2dot;
      const double x10 = q2dot*q2dot;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*x10 - x8*x9;
      const double plant_g = p[8*EXO_LANES + l];
      const double x12 = plant_g*sin_q1_m_q2*x0;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x13 + x12;
      const double x22 = -p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) - p[18*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x23 = -p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) - p[19*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double Mc1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = -x6 - x7;
      const double x14 = sin_q2*x5;
      const double cc_1 = ctrl_d2*ctrl_l1*ctrl_m2*sin_q2*x10 - x14*x9;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x15 = ctrl_g*sin_q1;
      const double x16 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
      const double Gc_1 = ctrl_d1*ctrl_m1*x15 + x15*x4 + x16;
      const double x24 = Gc_1 + Mc1_1*x22 + Mc1_2*x23 + cc_1;
      const double M_y0_1 = -G_1 - c_1 + x21 + x24;
      const double M_D2 = x3 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double x25 = on*(p[41*EXO_LANES + l] - x17*x18 - x19*x20);
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double G_2 = -x12;
      const double cc_2 = x11*x14;
      const double Gc_2 = -x16;
      const double x26 = Gc_2 + Mc1_2*x22 + x7*x23 + cc_2;
      const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 + x25 + x26;
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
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
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = -x2 - x3;
      const double M_L2_1 = M1_2*M_iD1;
      const double friction_fc1 = p[45*EXO_LANES + l], on = dist_on[l];
      const double x17 = 1.0/p[47*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x13 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x19 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x20 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x21 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x18 = cos_q1_m_q2*plant_l2;
      const double x22 = p[40*EXO_LANES + l] + x19*(cos_q1*plant_l1 + x18) + x20*(x13 + x21);
      const double x8 = sin_q2*x1;
      const double x9 = 2*q1dot*q2dot;
      const double x10 = q2dot*q2dot;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*x10 - x8*x9;
      const double plant_g = p[8*EXO_LANES + l];
      const double x12 = plant_g*sin_q1_m_q2*x0;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x13 + x12;
      const double tau_max1 = p[48*EXO_LANES + l];
      const double x23 = -p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) - p[18*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x24 = -p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) - p[19*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double Mc1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = -x6 - x7;
      const double x14 = sin_q2*x5;
      const double cc_1 = ctrl_d2*ctrl_l1*ctrl_m2*sin_q2*x10 - x14*x9;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x15 = ctrl_g*sin_q1;
      const double x16 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
      const double Gc_1 = ctrl_d1*ctrl_m1*x15 + x15*x4 + x16;
      const double x25 = fmin(fmax(Gc_1 + Mc1_1*x23 + Mc1_2*x24 + cc_1, -tau_max1), tau_max1);
      const double M_y0_1 = -G_1 - c_1 - p[43*EXO_LANES + l]*q1dot + on*x22 + x25 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x17)
      ));
      const double M_D2 = x3 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double x26 = p[41*EXO_LANES + l] - x18*x19 - x20*x21;
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double G_2 = -x12;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double cc_2 = x11*x14;
      const double Gc_2 = -x16;
      const double x27 = fmin(fmax(Gc_2 + Mc1_2*x23 + x7*x24 + cc_2, -tau_max2), tau_max2);
      const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 - p[44*EXO_LANES + l]*q2dot + on*x26 + x27 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x17)
      ));
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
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
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = x2 + x3;
      const double M_L2_1 = M1_2*M_iD1;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double x13 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x18 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x19 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x20 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x17 = cos_q1_m_q2*plant_l2;
      const double x21 = on*(p[40*EXO_LANES + l] + x18*(cos_q1*plant_l1 + x17) + x19*(x13 + x20));
      const double x8 = sin_q2*x1;
      const double x9 = 2*q1dot*q2dot;
      const double x10 = q2dot*q2dot;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*x10 - x8*x9;
      const double plant_g = p[8*EXO_LANES + l];
      const double x12 = plant_g*sin_q1_m_q2*x0;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x13 + x12;
      const double x22 = -p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) - p[18*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x23 = -p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) - p[19*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double Mc1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = x6 + x7;
      const double x14 = sin_q2*x5;
      const double cc_1 = ctrl_d2*ctrl_l1*ctrl_m2*sin_q2*x10 - x14*x9;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x15 = ctrl_g*sin_q1;
      const double x16 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
      const double Gc_1 = ctrl_d1*ctrl_m1*x15 + x15*x4 + x16;
      const double x24 = Gc_1 + Mc1_1*x22 + Mc1_2*x23 + cc_1;
      const double M_y0_1 = -G_1 - c_1 + x21 + x24;
      const double M_D2 = x3 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double x25 = on*(p[41*EXO_LANES + l] - x17*x18 - x19*x20);
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double cc_2 = x11*x14;
      const double x26 = x16 + Mc1_2*x22 + x7*x23 + cc_2;
      const double M_y0_2 = -x12 - M_L2_1*M_y0_1 - c_2 + x25 + x26;
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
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
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = x2 + x3;
      const double M_L2_1 = M1_2*M_iD1;
      const double friction_fc1 = p[45*EXO_LANES + l], on = dist_on[l];
      const double x17 = 1.0/p[47*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x13 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x19 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x20 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x21 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x18 = cos_q1_m_q2*plant_l2;
      const double x22 = p[40*EXO_LANES + l] + x19*(cos_q1*plant_l1 + x18) + x20*(x13 + x21);
      const double x8 = sin_q2*x1;
      const double x9 = 2*q1dot*q2dot;
      const double x10 = q2dot*q2dot;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*x10 - x8*x9;
      const double plant_g = p[8*EXO_LANES + l];
      const double x12 = plant_g*sin_q1_m_q2*x0;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x13 + x12;
      const double tau_max1 = p[48*EXO_LANES + l];
      const double x23 = -p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) - p[18*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x24 = -p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) - p[19*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double Mc1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = x6 + x7;
      const double x14 = sin_q2*x5;
      const double cc_1 = ctrl_d2*ctrl_l1*ctrl_m2*sin_q2*x10 - x14*x9;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x15 = ctrl_g*sin_q1;
      const double x16 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
      const double Gc_1 = ctrl_d1*ctrl_m1*x15 + x15*x4 + x16;
      const double x25 = fmin(fmax(Gc_1 + Mc1_1*x23 + Mc1_2*x24 + cc_1, -tau_max1), tau_max1);
      const double M_y0_1 = -G_1 - c_1 - p[43*EXO_LANES + l]*q1dot + on*x22 + x25 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x17)
      ));
      const double M_D2 = x3 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double x26 = p[41*EXO_LANES + l] - x18*x19 - x20*x21;
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double cc_2 = x11*x14;
      const double x27 = fmin(fmax(x16 + Mc1_2*x23 + x7*x24 + cc_2, -tau_max2), tau_max2);
      const double M_y0_2 = -x12 - M_L2_1*M_y0_1 - c_2 - p[44*EXO_LANES + l]*q2dot + on*x26 + x27 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x17)
      ));
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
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
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = -x2 - x3;
      const double M_L2_1 = M1_2*M_iD1;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double x13 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x18 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x19 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x20 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x17 = cos_q1_m_q2*plant_l2;
      const double x21 = on*(p[40*EXO_LANES + l] + x18*(cos_q1*plant_l1 + x17) + x19*(x13 + x20));
      const double x8 = sin_q2*x1;
      const double x9 = 2*q1dot*q2dot;
      const double x10 = q2dot*q2dot;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*x10 - x8*x9;
      const double plant_g = p[8*EXO_LANES + l];
      const double x12 = plant_g*sin_q1_m_q2*x0;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x13 + x12;
      const double alpha1 = p[22*EXO_LANES + l];
      const double x22 = alpha1*q1dot + state[4*EXO_LANES + l];
      const double x23 = -p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) - p[18*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l] - x22;
      const double alpha2 = p[23*EXO_LANES + l];
      const double x24 = alpha2*q2dot + state[5*EXO_LANES + l];
      const double x25 = -p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) - p[19*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l] - x24;
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double Mc1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = -x6 - x7;
      const double x14 = sin_q2*x5;
      const double cc_1 = ctrl_d2*ctrl_l1*ctrl_m2*sin_q2*x10 - x14*x9;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x15 = ctrl_g*sin_q1;
      const double x16 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
      const double Gc_1 = ctrl_d1*ctrl_m1*x15 + x15*x4 + x16;
      const double x26 = Gc_1 + Mc1_1*x23 + Mc1_2*x25 + cc_1;
      const double M_y0_1 = -G_1 - c_1 + x21 + x26;
      const double M_D2 = x3 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double x27 = on*(p[41*EXO_LANES + l] - x17*x18 - x19*x20);
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double G_2 = -x12;
      const double cc_2 = x11*x14;
      const double Gc_2 = -x16;
      const double x28 = Gc_2 + Mc1_2*x23 + x7*x25 + cc_2;
      const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 + x27 + x28;
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = -alpha1*x22 - alpha1*x23;
      dx[5*EXO_LANES + l] = -alpha2*x24 - alpha2*x25;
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
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = -x2 - x3;
      const double M_L2_1 = M1_2*M_iD1;
      const double friction_fc1 = p[45*EXO_LANES + l], on = dist_on[l];
      const double x29 = 1.0/p[47*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x13 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x31 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x32 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x33 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x30 = cos_q1_m_q2*plant_l2;
      const double x34 = p[40*EXO_LANES + l] + x31*(cos_q1*plant_l1 + x30) + x32*(x13 + x33);
      const double x8 = sin_q2*x1;
      const double x9 = 2*q1dot*q2dot;
      const double x10 = q2dot*q2dot;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*x10 - x8*x9;
      const double plant_g = p[8*EXO_LANES + l];
      const double x12 = plant_g*sin_q1_m_q2*x0;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x13 + x12;
      const double tau_max1 = p[48*EXO_LANES + l], alpha1 = p[22*EXO_LANES + l];
      const double x17 = alpha1*q1dot + state[4*EXO_LANES + l];
      const double x18 = p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) + p[18*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) - ref[4*EXO_LANES + l] + x17;
      const double x19 = -x18;
      const double alpha2 = p[23*EXO_LANES + l];
      const double x20 = alpha2*q2dot + state[5*EXO_LANES + l];
      const double x21 = p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) + p[19*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) - ref[5*EXO_LANES + l] + x20;
      const double x22 = -x21;
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double Mc1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = -x6 - x7;
      const double x14 = sin_q2*x5;
      const double cc_1 = ctrl_d2*ctrl_l1*ctrl_m2*sin_q2*x10 - x14*x9;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x15 = ctrl_g*sin_q1;
      const double x16 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
      const double Gc_1 = ctrl_d1*ctrl_m1*x15 + x15*x4 + x16;
      const double x23 = Gc_1 + Mc1_1*x19 + Mc1_2*x22 + cc_1;
      const double x24 = fmin(fmax(x23, -tau_max1), tau_max1);
      const double x25 = -x24;
      const double M_y0_1 = -G_1 - c_1 - p[43*EXO_LANES + l]*q1dot + on*x34 - x25 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x29)
      ));
      const double M_D2 = x3 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double x35 = p[41*EXO_LANES + l] - x30*x31 - x32*x33;
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double G_2 = -x12;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double cc_2 = x11*x14;
      const double Gc_2 = -x16;
      const double x26 = Gc_2 + Mc1_2*x19 + x7*x22 + cc_2;
      const double x27 = fmin(fmax(x26, -tau_max2), tau_max2);
      const double x28 = -x27;
      const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 - p[44*EXO_LANES + l]*q2dot + on*x35 - x28 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x29)
      ));
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      const double Mc_iD1 = 1.0/Mc1_1;
      const double Mc_L2_1 = Mc1_2*Mc_iD1;
      const double excess1 = x23 + x25;
      const double Mc_y0_1 = -excess1;
      const double Mc_D2 = x7 - Mc_L2_1*Mc1_2;
      const double Mc_iD2 = 1.0/Mc_D2;
      const double excess2 = x26 + x28;
      const double Mc_y0_2 = -Mc_L2_1*Mc_y0_1 - excess2;
      const double Mc_x0_2 = Mc_iD2*Mc_y0_2;
      const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 + Mc_iD1*Mc_y0_1;
      dx[4*EXO_LANES + l] = -alpha1*x17 - alpha1*(Mc_x0_1 - x18);
      dx[5*EXO_LANES + l] = -alpha2*x20 - alpha2*(Mc_x0_2 - x21);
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
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = x2 + x3;
      const double M_L2_1 = M1_2*M_iD1;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double x13 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x18 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x19 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x20 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x17 = cos_q1_m_q2*plant_l2;
      const double x21 = on*(p[40*EXO_LANES + l] + x18*(cos_q1*plant_l1 + x17) + x19*(x13 + x20));
      const double x8 = sin_q2*x1;
      const double x9 = 2*q1dot*q2dot;
      const double x10 = q2dot*q2dot;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*x10 - x8*x9;
      const double plant_g = p[8*EXO_LANES + l];
      const double x12 = plant_g*sin_q1_m_q2*x0;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x13 + x12;
      const double alpha1 = p[22*EXO_LANES + l];
      const double x22 = alpha1*q1dot + state[4*EXO_LANES + l];
      const double x23 = -p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) - p[18*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l] - x22;
      const double alpha2 = p[23*EXO_LANES + l];
      const double x24 = alpha2*q2dot + state[5*EXO_LANES + l];
      const double x25 = -p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) - p[19*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l] - x24;
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double Mc1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = x6 + x7;
      const double x14 = sin_q2*x5;
      const double cc_1 = ctrl_d2*ctrl_l1*ctrl_m2*sin_q2*x10 - x14*x9;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x15 = ctrl_g*sin_q1;
      const double x16 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
      const double Gc_1 = ctrl_d1*ctrl_m1*x15 + x15*x4 + x16;
      const double x26 = Gc_1 + Mc1_1*x23 + Mc1_2*x25 + cc_1;
      const double M_y0_1 = -G_1 - c_1 + x21 + x26;
      const double M_D2 = x3 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double x27 = on*(p[41*EXO_LANES + l] - x17*x18 - x19*x20);
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double cc_2 = x11*x14;
      const double x28 = x16 + Mc1_2*x23 + x7*x25 + cc_2;
      const double M_y0_2 = -x12 - M_L2_1*M_y0_1 - c_2 + x27 + x28;
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = -alpha1*x22 - alpha1*x23;
      dx[5*EXO_LANES + l] = -alpha2*x24 - alpha2*x25;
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
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = x2 + x3;
      const double M_L2_1 = M1_2*M_iD1;
      const double friction_fc1 = p[45*EXO_LANES + l], on = dist_on[l];
      const double x29 = 1.0/p[47*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x13 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x31 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x32 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x33 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x30 = cos_q1_m_q2*plant_l2;
      const double x34 = p[40*EXO_LANES + l] + x31*(cos_q1*plant_l1 + x30) + x32*(x13 + x33);
      const double x8 = sin_q2*x1;
      const double x9 = 2*q1dot*q2dot;
      const double x10 = q2dot*q2dot;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*x10 - x8*x9;
      const double plant_g = p[8*EXO_LANES + l];
      const double x12 = plant_g*sin_q1_m_q2*x0;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x13 + x12;
      const double tau_max1 = p[48*EXO_LANES + l], alpha1 = p[22*EXO_LANES + l];
      const double x17 = alpha1*q1dot + state[4*EXO_LANES + l];
      const double x18 = p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) + p[18*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) - ref[4*EXO_LANES + l] + x17;
      const double x19 = -x18;
      const double alpha2 = p[23*EXO_LANES + l];
      const double x20 = alpha2*q2dot + state[5*EXO_LANES + l];
      const double x21 = p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) + p[19*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) - ref[5*EXO_LANES + l] + x20;
      const double x22 = -x21;
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double Mc1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = x6 + x7;
      const double x14 = sin_q2*x5;
      const double cc_1 = ctrl_d2*ctrl_l1*ctrl_m2*sin_q2*x10 - x14*x9;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x15 = ctrl_g*sin_q1;
      const double x16 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
      const double Gc_1 = ctrl_d1*ctrl_m1*x15 + x15*x4 + x16;
      const double x23 = Gc_1 + Mc1_1*x19 + Mc1_2*x22 + cc_1;
      const double x24 = fmin(fmax(x23, -tau_max1), tau_max1);
      const double x25 = -x24;
      const double M_y0_1 = -G_1 - c_1 - p[43*EXO_LANES + l]*q1dot + on*x34 - x25 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x29)
      ));
      const double M_D2 = x3 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double x35 = p[41*EXO_LANES + l] - x30*x31 - x32*x33;
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double cc_2 = x11*x14;
      const double x26 = x16 + Mc1_2*x19 + x7*x22 + cc_2;
      const double x27 = fmin(fmax(x26, -tau_max2), tau_max2);
      const double x28 = -x27;
      const double M_y0_2 = -x12 - M_L2_1*M_y0_1 - c_2 - p[44*EXO_LANES + l]*q2dot + on*x35 - x28 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x29)
      ));
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      const double Mc_iD1 = 1.0/Mc1_1;
      const double Mc_L2_1 = Mc1_2*Mc_iD1;
      const double excess1 = x23 + x25;
      const double Mc_y0_1 = -excess1;
      const double Mc_D2 = x7 - Mc_L2_1*Mc1_2;
      const double Mc_iD2 = 1.0/Mc_D2;
      const double excess2 = x26 + x28;
      const double Mc_y0_2 = -Mc_L2_1*Mc_y0_1 - excess2;
      const double Mc_x0_2 = Mc_iD2*Mc_y0_2;
      const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 + Mc_iD1*Mc_y0_1;
      dx[4*EXO_LANES + l] = -alpha1*x17 - alpha1*(Mc_x0_1 - x18);
      dx[5*EXO_LANES + l] = -alpha2*x20 - alpha2*(Mc_x0_2 - x21);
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
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = -x2 - x3;
      const double M_L2_1 = M1_2*M_iD1;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double x10 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x15 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x16 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x17 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x14 = cos_q1_m_q2*plant_l2;
      const double x18 = on*(p[40*EXO_LANES + l] + x15*(cos_q1*plant_l1 + x14) + x16*(x10 + x17));
      const double x8 = sin_q2*x1;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
      const double plant_g = p[8*EXO_LANES + l];
      const double x9 = plant_g*sin_q1_m_q2*x0;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x10 + x9;
      const double what1 = state[5*EXO_LANES + l];
      const double x19 = -what1;
      const double x20 = -state[4*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l];
      const double x21 = alpha1*what1 + state[8*EXO_LANES + l];
      const double x22 = p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x19) + p[18*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x20) - ref[4*EXO_LANES + l] + x21;
      const double x23 = -x22;
      const double what2 = state[7*EXO_LANES + l];
      const double x24 = -what2;
      const double x25 = -state[6*EXO_LANES + l];
      const double alpha2 = p[23*EXO_LANES + l];
      const double x26 = alpha2*what2 + state[9*EXO_LANES + l];
      const double x27 = p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x24) + p[19*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x25) - ref[5*EXO_LANES + l] + x26;
      const double x28 = -x27;
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l], cos_qhat2 = trig[7*EXO_LANES + l];
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_qhat2*x5;
      const double x7 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double Mc1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = -x6 - x7;
      const double sin_qhat2 = trig[6*EXO_LANES + l];
      const double x11 = sin_qhat2*x5;
      const double cc_1 = ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
      const double ctrl_g = p[17*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double x12 = ctrl_g*sin_qhat1;
      const double sin_qhat1_m_qhat2 = -trig[5*EXO_LANES + l]*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double x13 = ctrl_d2*ctrl_g*ctrl_m2*sin_qhat1_m_qhat2;
      const double Gc_1 = ctrl_d1*ctrl_m1*x12 + x12*x4 + x13;
      const double x29 = Gc_1 + Mc1_1*x23 + Mc1_2*x28 + cc_1;
      const double M_y0_1 = -G_1 - c_1 + x18 + x29;
      const double M_D2 = x3 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double x30 = on*(p[41*EXO_LANES + l] - x14*x15 - x16*x17);
      const double c_2 = x8*(q1dot*q1dot);
      const double G_2 = -x9;
      const double cc_2 = x11*(what1*what1);
      const double Gc_2 = -x13;
      const double x31 = Gc_2 + Mc1_2*x23 + x7*x28 + cc_2;
      const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 + x30 + x31;
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      const double theta1 = p[24*EXO_LANES + l];
      const double x32 = -q1 - x20;
      dx[4*EXO_LANES + l] = -2*theta1*x32 - x19;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*x21 - x22 - x32*theta1*theta1;
      const double theta2 = p[25*EXO_LANES + l];
      const double x33 = -q2 - x25;
      dx[6*EXO_LANES + l] = -2*theta2*x33 - x24;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x26 - x27 - x33*theta2*theta2;
      dx[8*EXO_LANES + l] = -alpha1*x21 - alpha1*x23;
      dx[9*EXO_LANES + l] = -alpha2*x26 - alpha2*x28;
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
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = -x2 - x3;
      const double M_L2_1 = M1_2*M_iD1;
      const double friction_fc1 = p[45*EXO_LANES + l], on = dist_on[l];
      const double x30 = 1.0/p[47*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x10 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x32 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x33 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x34 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x31 = cos_q1_m_q2*plant_l2;
      const double x35 = p[40*EXO_LANES + l] + x32*(cos_q1*plant_l1 + x31) + x33*(x10 + x34);
      const double x8 = sin_q2*x1;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
      const double plant_g = p[8*EXO_LANES + l];
      const double x9 = plant_g*sin_q1_m_q2*x0;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x10 + x9;
      const double tau_max1 = p[48*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double x14 = -what1;
      const double x15 = -state[4*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l];
      const double x16 = alpha1*what1 + state[8*EXO_LANES + l];
      const double x17 = p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x14) + p[18*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x15) - ref[4*EXO_LANES + l] + x16;
      const double x18 = -x17;
      const double what2 = state[7*EXO_LANES + l];
      const double x19 = -what2;
      const double x20 = -state[6*EXO_LANES + l];
      const double alpha2 = p[23*EXO_LANES + l];
      const double x21 = alpha2*what2 + state[9*EXO_LANES + l];
      const double x22 = p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x19) + p[19*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x20) - ref[5*EXO_LANES + l] + x21;
      const double x23 = -x22;
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l], cos_qhat2 = trig[7*EXO_LANES + l];
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_qhat2*x5;
      const double x7 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double Mc1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = -x6 - x7;
      const double sin_qhat2 = trig[6*EXO_LANES + l];
      const double x11 = sin_qhat2*x5;
      const double cc_1 = ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
      const double ctrl_g = p[17*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double x12 = ctrl_g*sin_qhat1;
      const double sin_qhat1_m_qhat2 = -trig[5*EXO_LANES + l]*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double x13 = ctrl_d2*ctrl_g*ctrl_m2*sin_qhat1_m_qhat2;
      const double Gc_1 = ctrl_d1*ctrl_m1*x12 + x12*x4 + x13;
      const double x24 = Gc_1 + Mc1_1*x18 + Mc1_2*x23 + cc_1;
      const double x25 = fmin(fmax(x24, -tau_max1), tau_max1);
      const double x26 = -x25;
      const double M_y0_1 = -G_1 - c_1 - p[43*EXO_LANES + l]*q1dot + on*x35 - x26 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x30)
      ));
      const double M_D2 = x3 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double x36 = p[41*EXO_LANES + l] - x31*x32 - x33*x34;
      const double c_2 = x8*(q1dot*q1dot);
      const double G_2 = -x9;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double cc_2 = x11*(what1*what1);
      const double Gc_2 = -x13;
      const double x27 = Gc_2 + Mc1_2*x18 + x7*x23 + cc_2;
      const double x28 = fmin(fmax(x27, -tau_max2), tau_max2);
      const double x29 = -x28;
      const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 - p[44*EXO_LANES + l]*q2dot + on*x36 - x29 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x30)
      ));
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      const double theta1 = p[24*EXO_LANES + l];
      const double x38 = -q1 - x15;
      dx[4*EXO_LANES + l] = -2*theta1*x38 - x14;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double excess1 = x24 + x26;
      const double x37 = -excess1;
      const double Mc_iD1 = 1.0/Mc1_1;
      const double Mc_L2_1 = Mc1_2*Mc_iD1;
      const double Mc_D2 = x7 - Mc_L2_1*Mc1_2;
      const double Mc_iD2 = 1.0/Mc_D2;
      const double excess2 = x27 + x29;
      const double Mc_y0_2 = -Mc_L2_1*x37 - excess2;
      const double Mc_x0_2 = Mc_iD2*Mc_y0_2;
      const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 + Mc_iD1*x37;
      dx[5*EXO_LANES + l] = Mc_x0_1 + hgo_uses_tauhat*x16 - x17 - x38*theta1*theta1;
      const double theta2 = p[25*EXO_LANES + l];
      const double x39 = -q2 - x20;
      dx[6*EXO_LANES + l] = -2*theta2*x39 - x19;
      dx[7*EXO_LANES + l] = Mc_x0_2 + hgo_uses_tauhat*x21 - x22 - x39*theta2*theta2;
      const double Mc_y1_2 = -Mc_L2_1*x37 - excess2;
      const double Mc_x1_2 = Mc_iD2*Mc_y1_2;
      const double Mc_x1_1 = -Mc_L2_1*Mc_x1_2 + Mc_iD1*x37;
      dx[8*EXO_LANES + l] = -alpha1*x16 - alpha1*(Mc_x1_1 - x17);
      dx[9*EXO_LANES + l] = -alpha2*x21 - alpha2*(Mc_x1_2 - x22);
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
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = x2 + x3;
      const double M_L2_1 = M1_2*M_iD1;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double x10 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x15 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x16 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x17 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x14 = cos_q1_m_q2*plant_l2;
      const double x18 = on*(p[40*EXO_LANES + l] + x15*(cos_q1*plant_l1 + x14) + x16*(x10 + x17));
      const double x8 = sin_q2*x1;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
      const double plant_g = p[8*EXO_LANES + l];
      const double x9 = plant_g*sin_q1_m_q2*x0;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x10 + x9;
      const double what1 = state[5*EXO_LANES + l];
      const double x19 = -what1;
      const double x20 = -state[4*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l];
      const double x21 = alpha1*what1 + state[8*EXO_LANES + l];
      const double x22 = p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x19) + p[18*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x20) - ref[4*EXO_LANES + l] + x21;
      const double x23 = -x22;
      const double what2 = state[7*EXO_LANES + l];
      const double x24 = -what2;
      const double x25 = -state[6*EXO_LANES + l];
      const double alpha2 = p[23*EXO_LANES + l];
      const double x26 = alpha2*what2 + state[9*EXO_LANES + l];
      const double x27 = p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x24) + p[19*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x25) - ref[5*EXO_LANES + l] + x26;
      const double x28 = -x27;
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l], cos_qhat2 = trig[7*EXO_LANES + l];
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_qhat2*x5;
      const double x7 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double Mc1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = x6 + x7;
      const double sin_qhat2 = trig[6*EXO_LANES + l];
      const double x11 = sin_qhat2*x5;
      const double cc_1 = ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
      const double ctrl_g = p[17*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double x12 = ctrl_g*sin_qhat1;
      const double sin_qhat1_m_qhat2 = -trig[5*EXO_LANES + l]*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double x13 = ctrl_d2*ctrl_g*ctrl_m2*sin_qhat1_m_qhat2;
      const double Gc_1 = ctrl_d1*ctrl_m1*x12 + x12*x4 + x13;
      const double x29 = Gc_1 + Mc1_1*x23 + Mc1_2*x28 + cc_1;
      const double M_y0_1 = -G_1 - c_1 + x18 + x29;
      const double M_D2 = x3 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double x30 = on*(p[41*EXO_LANES + l] - x14*x15 - x16*x17);
      const double c_2 = x8*(q1dot*q1dot);
      const double cc_2 = x11*(what1*what1);
      const double x31 = x13 + Mc1_2*x23 + x7*x28 + cc_2;
      const double M_y0_2 = -x9 - M_L2_1*M_y0_1 - c_2 + x30 + x31;
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      const double theta1 = p[24*EXO_LANES + l];
      const double x32 = -q1 - x20;
      dx[4*EXO_LANES + l] = -2*theta1*x32 - x19;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*x21 - x22 - x32*theta1*theta1;
      const double theta2 = p[25*EXO_LANES + l];
      const double x33 = -q2 - x25;
      dx[6*EXO_LANES + l] = -2*theta2*x33 - x24;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x26 - x27 - x33*theta2*theta2;
      dx[8*EXO_LANES + l] = -alpha1*x21 - alpha1*x23;
      dx[9*EXO_LANES + l] = -alpha2*x26 - alpha2*x28;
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
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = x2 + x3;
      const double M_L2_1 = M1_2*M_iD1;
      const double friction_fc1 = p[45*EXO_LANES + l], on = dist_on[l];
      const double x30 = 1.0/p[47*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x10 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x32 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x33 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x34 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x31 = cos_q1_m_q2*plant_l2;
      const double x35 = p[40*EXO_LANES + l] + x32*(cos_q1*plant_l1 + x31) + x33*(x10 + x34);
      const double x8 = sin_q2*x1;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
      const double plant_g = p[8*EXO_LANES + l];
      const double x9 = plant_g*sin_q1_m_q2*x0;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x10 + x9;
      const double tau_max1 = p[48*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double x14 = -what1;
      const double x15 = -state[4*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l];
      const double x16 = alpha1*what1 + state[8*EXO_LANES + l];
      const double x17 = p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x14) + p[18*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x15) - ref[4*EXO_LANES + l] + x16;
      const double x18 = -x17;
      const double what2 = state[7*EXO_LANES + l];
      const double x19 = -what2;
      const double x20 = -state[6*EXO_LANES + l];
      const double alpha2 = p[23*EXO_LANES + l];
      const double x21 = alpha2*what2 + state[9*EXO_LANES + l];
      const double x22 = p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x19) + p[19*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x20) - ref[5*EXO_LANES + l] + x21;
      const double x23 = -x22;
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l], cos_qhat2 = trig[7*EXO_LANES + l];
      const double x4 = ctrl_l1*ctrl_m2;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_qhat2*x5;
      const double x7 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double Mc1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = x6 + x7;
      const double sin_qhat2 = trig[6*EXO_LANES + l];
      const double x11 = sin_qhat2*x5;
      const double cc_1 = ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
      const double ctrl_g = p[17*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double x12 = ctrl_g*sin_qhat1;
      const double sin_qhat1_m_qhat2 = -trig[5*EXO_LANES + l]*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double x13 = ctrl_d2*ctrl_g*ctrl_m2*sin_qhat1_m_qhat2;
      const double Gc_1 = ctrl_d1*ctrl_m1*x12 + x12*x4 + x13;
      const double x24 = Gc_1 + Mc1_1*x18 + Mc1_2*x23 + cc_1;
      const double x25 = fmin(fmax(x24, -tau_max1), tau_max1);
      const double x26 = -x25;
      const double M_y0_1 = -G_1 - c_1 - p[43*EXO_LANES + l]*q1dot + on*x35 - x26 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x30)
      ));
      const double M_D2 = x3 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double x36 = p[41*EXO_LANES + l] - x31*x32 - x33*x34;
      const double c_2 = x8*(q1dot*q1dot);
      const double tau_max2 = p[49*EXO_LANES + l];
      const double cc_2 = x11*(what1*what1);
      const double x27 = x13 + Mc1_2*x18 + x7*x23 + cc_2;
      const double x28 = fmin(fmax(x27, -tau_max2), tau_max2);
      const double x29 = -x28;
      const double M_y0_2 = -x9 - M_L2_1*M_y0_1 - c_2 - p[44*EXO_LANES + l]*q2dot + on*x36 - x29 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x30)
      ));
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      const double theta1 = p[24*EXO_LANES + l];
      const double x38 = -q1 - x15;
      dx[4*EXO_LANES + l] = -2*theta1*x38 - x14;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double excess1 = x24 + x26;
      const double x37 = -excess1;
      const double Mc_iD1 = 1.0/Mc1_1;
      const double Mc_L2_1 = Mc1_2*Mc_iD1;
      const double Mc_D2 = x7 - Mc_L2_1*Mc1_2;
      const double Mc_iD2 = 1.0/Mc_D2;
      const double excess2 = x27 + x29;
      const double Mc_y0_2 = -Mc_L2_1*x37 - excess2;
      const double Mc_x0_2 = Mc_iD2*Mc_y0_2;
      const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 + Mc_iD1*x37;
      dx[5*EXO_LANES + l] = Mc_x0_1 + hgo_uses_tauhat*x16 - x17 - x38*theta1*theta1;
      const double theta2 = p[25*EXO_LANES + l];
      const double x39 = -q2 - x20;
      dx[6*EXO_LANES + l] = -2*theta2*x39 - x19;
      dx[7*EXO_LANES + l] = Mc_x0_2 + hgo_uses_tauhat*x21 - x22 - x39*theta2*theta2;
      const double Mc_y1_2 = -Mc_L2_1*x37 - excess2;
      const double Mc_x1_2 = Mc_iD2*Mc_y1_2;
      const double Mc_x1_1 = -Mc_L2_1*Mc_x1_2 + Mc_iD1*x37;
      dx[8*EXO_LANES + l] = -alpha1*x16 - alpha1*(Mc_x1_1 - x17);
      dx[9*EXO_LANES + l] = -alpha2*x21 - alpha2*(Mc_x1_2 - x22);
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
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = -x2 - x3;
      const double M_L2_1 = M1_2*M_iD1;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double x13 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x19 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x20 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x21 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x18 = cos_q1_m_q2*plant_l2;
      const double x22 = on*(p[40*EXO_LANES + l] + x19*(cos_q1*plant_l1 + x18) + x20*(x13 + x21));
      const double x8 = sin_q2*x1;
      const double x9 = 2*q1dot;
      const double x10 = q2dot*q2dot;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*x10 - q2dot*x8*x9;
      const double plant_g = p[8*EXO_LANES + l];
      const double x12 = plant_g*sin_q1_m_q2*x0;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x13 + x12;
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double x4 = ctrl_l1*ctrl_m2;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x15 = ctrl_g*sin_q1;
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double x16 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
      const double Gc_1 = ctrl_d1*ctrl_m1*x15 + x15*x4 + x16;
      const double x23 = -p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) - p[18*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x24 = -p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) - p[19*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double Mc1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = -x6 - x7;
      const double x17 = p[22*EXO_LANES + l]*(Mc1_1*q1dot + Mc1_2*q2dot - state[4*EXO_LANES + l]);
      const double x14 = sin_q2*x5;
      const double cc_1 = ctrl_d2*ctrl_l1*ctrl_m2*sin_q2*x10 - q2dot*x14*x9;
      const double x25 = Mc1_1*x23 + Mc1_2*x24 + cc_1 - x17;
      const double x26 = Gc_1 + x25;
      const double M_y0_1 = -G_1 - c_1 + x22 + x26;
      const double M_D2 = x3 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double x29 = on*(p[41*EXO_LANES + l] - x18*x19 - x20*x21);
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double G_2 = -x12;
      const double Gc_2 = -x16;
      const double cc_2 = x11*x14;
      const double x27 = p[23*EXO_LANES + l]*(Mc1_2*q1dot + x7*q2dot - state[5*EXO_LANES + l]);
      const double x28 = -x27;
      const double x30 = Mc1_2*x23 + x7*x24 + cc_2 + x28;
      const double x31 = Gc_2 + x30;
      const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 + x29 + x31;
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = x17 + x25;
      dx[5*EXO_LANES + l] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x14) + x27 + x30;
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
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = -x2 - x3;
      const double M_L2_1 = M1_2*M_iD1;
      const double friction_fc1 = p[45*EXO_LANES + l], on = dist_on[l];
      const double x24 = 1.0/p[47*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x13 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x26 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x27 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x28 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x25 = cos_q1_m_q2*plant_l2;
      const double x29 = p[40*EXO_LANES + l] + x26*(cos_q1*plant_l1 + x25) + x27*(x13 + x28);
      const double x8 = sin_q2*x1;
      const double x9 = 2*q1dot;
      const double x10 = q2dot*q2dot;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*x10 - q2dot*x8*x9;
      const double plant_g = p[8*EXO_LANES + l];
      const double x12 = plant_g*sin_q1_m_q2*x0;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x13 + x12;
      const double tau_max1 = p[48*EXO_LANES + l], ctrl_d1 = p[13*EXO_LANES + l], ctrl_m1 = p[9*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double x4 = ctrl_l1*ctrl_m2;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x15 = ctrl_g*sin_q1;
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double x16 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
      const double Gc_1 = ctrl_d1*ctrl_m1*x15 + x15*x4 + x16;
      const double x18 = -p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) - p[18*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x19 = -p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) - p[19*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double Mc1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = -x6 - x7;
      const double x17 = p[22*EXO_LANES + l]*(Mc1_1*q1dot + Mc1_2*q2dot - state[4*EXO_LANES + l]);
      const double x14 = sin_q2*x5;
      const double cc_1 = ctrl_d2*ctrl_l1*ctrl_m2*sin_q2*x10 - q2dot*x14*x9;
      const double x20 = Mc1_1*x18 + Mc1_2*x19 + cc_1 - x17;
      const double x21 = Gc_1 + x20;
      const double x22 = fmin(fmax(x21, -tau_max1), tau_max1);
      const double x23 = -x22;
      const double M_y0_1 = -G_1 - c_1 - p[43*EXO_LANES + l]*q1dot + on*x29 - x23 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x24)
      ));
      const double M_D2 = x3 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double x36 = p[41*EXO_LANES + l] - x25*x26 - x27*x28;
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double G_2 = -x12;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double Gc_2 = -x16;
      const double cc_2 = x11*x14;
      const double x30 = p[23*EXO_LANES + l]*(Mc1_2*q1dot + x7*q2dot - state[5*EXO_LANES + l]);
      const double x31 = -x30;
      const double x32 = Mc1_2*x18 + x7*x19 + cc_2 + x31;
      const double x33 = Gc_2 + x32;
      const double x34 = fmin(fmax(x33, -tau_max2), tau_max2);
      const double x35 = -x34;
      const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 - p[44*EXO_LANES + l]*q2dot + on*x36 - x35 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x24)
      ));
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      const double excess1 = x21 + x23;
      dx[4*EXO_LANES + l] = -excess1 + x17 + x20;
      const double excess2 = x33 + x35;
      dx[5*EXO_LANES + l] = -excess2 + q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x14) + x30 + x32;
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
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = x2 + x3;
      const double M_L2_1 = M1_2*M_iD1;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double x13 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x19 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x20 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x21 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x18 = cos_q1_m_q2*plant_l2;
      const double x22 = on*(p[40*EXO_LANES + l] + x19*(cos_q1*plant_l1 + x18) + x20*(x13 + x21));
      const double x8 = sin_q2*x1;
      const double x9 = 2*q1dot;
      const double x10 = q2dot*q2dot;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*x10 - q2dot*x8*x9;
      const double plant_g = p[8*EXO_LANES + l];
      const double x12 = plant_g*sin_q1_m_q2*x0;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x13 + x12;
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double x4 = ctrl_l1*ctrl_m2;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x15 = ctrl_g*sin_q1;
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double x16 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
      const double Gc_1 = ctrl_d1*ctrl_m1*x15 + x15*x4 + x16;
      const double x23 = -p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) - p[18*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x24 = -p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) - p[19*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double Mc1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = x6 + x7;
      const double x17 = p[22*EXO_LANES + l]*(Mc1_1*q1dot + Mc1_2*q2dot - state[4*EXO_LANES + l]);
      const double x14 = sin_q2*x5;
      const double cc_1 = ctrl_d2*ctrl_l1*ctrl_m2*sin_q2*x10 - q2dot*x14*x9;
      const double x25 = Mc1_1*x23 + Mc1_2*x24 + cc_1 - x17;
      const double x26 = Gc_1 + x25;
      const double M_y0_1 = -G_1 - c_1 + x22 + x26;
      const double M_D2 = x3 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double x29 = on*(p[41*EXO_LANES + l] - x18*x19 - x20*x21);
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double cc_2 = x11*x14;
      const double x27 = p[23*EXO_LANES + l]*(Mc1_2*q1dot + x7*q2dot - state[5*EXO_LANES + l]);
      const double x28 = -x27;
      const double x30 = Mc1_2*x23 + x7*x24 + cc_2 + x28;
      const double x31 = x16 + x30;
      const double M_y0_2 = -x12 - M_L2_1*M_y0_1 - c_2 + x29 + x31;
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = x17 + x25;
      dx[5*EXO_LANES + l] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x14) + x27 + x30;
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
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = x2 + x3;
      const double M_L2_1 = M1_2*M_iD1;
      const double friction_fc1 = p[45*EXO_LANES + l], on = dist_on[l];
      const double x24 = 1.0/p[47*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x13 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x26 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x27 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x28 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x25 = cos_q1_m_q2*plant_l2;
      const double x29 = p[40*EXO_LANES + l] + x26*(cos_q1*plant_l1 + x25) + x27*(x13 + x28);
      const double x8 = sin_q2*x1;
      const double x9 = 2*q1dot;
      const double x10 = q2dot*q2dot;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*x10 - q2dot*x8*x9;
      const double plant_g = p[8*EXO_LANES + l];
      const double x12 = plant_g*sin_q1_m_q2*x0;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x13 + x12;
      const double tau_max1 = p[48*EXO_LANES + l], ctrl_d1 = p[13*EXO_LANES + l], ctrl_m1 = p[9*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double x4 = ctrl_l1*ctrl_m2;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double x15 = ctrl_g*sin_q1;
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double x16 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
      const double Gc_1 = ctrl_d1*ctrl_m1*x15 + x15*x4 + x16;
      const double x18 = -p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) - p[18*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x19 = -p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) - p[19*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double Mc1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = x6 + x7;
      const double x17 = p[22*EXO_LANES + l]*(Mc1_1*q1dot + Mc1_2*q2dot - state[4*EXO_LANES + l]);
      const double x14 = sin_q2*x5;
      const double cc_1 = ctrl_d2*ctrl_l1*ctrl_m2*sin_q2*x10 - q2dot*x14*x9;
      const double x20 = Mc1_1*x18 + Mc1_2*x19 + cc_1 - x17;
      const double x21 = Gc_1 + x20;
      const double x22 = fmin(fmax(x21, -tau_max1), tau_max1);
      const double x23 = -x22;
      const double M_y0_1 = -G_1 - c_1 - p[43*EXO_LANES + l]*q1dot + on*x29 - x23 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x24)
      ));
      const double M_D2 = x3 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double x36 = p[41*EXO_LANES + l] - x25*x26 - x27*x28;
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double cc_2 = x11*x14;
      const double x30 = p[23*EXO_LANES + l]*(Mc1_2*q1dot + x7*q2dot - state[5*EXO_LANES + l]);
      const double x31 = -x30;
      const double x32 = Mc1_2*x18 + x7*x19 + cc_2 + x31;
      const double x33 = x16 + x32;
      const double x34 = fmin(fmax(x33, -tau_max2), tau_max2);
      const double x35 = -x34;
      const double M_y0_2 = -x12 - M_L2_1*M_y0_1 - c_2 - p[44*EXO_LANES + l]*q2dot + on*x36 - x35 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x24)
      ));
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      const double excess1 = x21 + x23;
      dx[4*EXO_LANES + l] = -excess1 + x17 + x20;
      const double excess2 = x33 + x35;
      dx[5*EXO_LANES + l] = -excess2 + q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x14) + x30 + x32;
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
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = -x2 - x3;
      const double M_L2_1 = M1_2*M_iD1;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double x10 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x16 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x17 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x18 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x15 = cos_q1_m_q2*plant_l2;
      const double x19 = on*(p[40*EXO_LANES + l] + x16*(cos_q1*plant_l1 + x15) + x17*(x10 + x18));
      const double x8 = sin_q2*x1;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
      const double plant_g = p[8*EXO_LANES + l];
      const double x9 = plant_g*sin_q1_m_q2*x0;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x10 + x9;
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double x4 = ctrl_l1*ctrl_m2;
      const double ctrl_g = p[17*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double x12 = ctrl_g*sin_qhat1;
      const double ctrl_d2 = p[14*EXO_LANES + l], cos_qhat2 = trig[7*EXO_LANES + l];
      const double sin_qhat2 = trig[6*EXO_LANES + l];
      const double sin_qhat1_m_qhat2 = -trig[5*EXO_LANES + l]*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double x13 = ctrl_d2*ctrl_g*ctrl_m2*sin_qhat1_m_qhat2;
      const double Gc_1 = ctrl_d1*ctrl_m1*x12 + x12*x4 + x13;
      const double q1d_ddot = ref[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double x21 = -what1;
      const double x22 = p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x21);
      const double x23 = -state[4*EXO_LANES + l];
      const double x24 = p[18*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x23);
      const double x25 = q1d_ddot - x22 - x24;
      const double q2d_ddot = ref[5*EXO_LANES + l], what2 = state[7*EXO_LANES + l];
      const double x26 = -what2;
      const double x27 = p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x26);
      const double x28 = -state[6*EXO_LANES + l];
      const double x29 = p[19*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x28);
      const double x30 = q2d_ddot - x27 - x29;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_qhat2*x5;
      const double x7 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double Mc1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = -x6 - x7;
      const double x11 = sin_qhat2*x5;
      const double cc_1 = ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
      const double x14 = p[22*EXO_LANES + l]*(Mc1_1*what1 + Mc1_2*what2 - state[8*EXO_LANES + l]);
      const double x20 = -x14;
      const double x31 = Mc1_1*x25 + Mc1_2*x30 + cc_1 + x20;
      const double x32 = Gc_1 + x31;
      const double M_y0_1 = -G_1 - c_1 + x19 + x32;
      const double M_D2 = x3 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double x35 = on*(p[41*EXO_LANES + l] - x15*x16 - x17*x18);
      const double c_2 = x8*(q1dot*q1dot);
      const double G_2 = -x9;
      const double Gc_2 = -x13;
      const double cc_2 = x11*(what1*what1);
      const double x33 = p[23*EXO_LANES + l]*(Mc1_2*what1 + x7*what2 - state[9*EXO_LANES + l]);
      const double x34 = -x33;
      const double x36 = Mc1_2*x25 + x7*x30 + cc_2 + x34;
      const double x37 = Gc_2 + x36;
      const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 + x35 + x37;
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      const double theta1 = p[24*EXO_LANES + l];
      const double x38 = -q1 - x23;
      dx[4*EXO_LANES + l] = -2*theta1*x38 - x21;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double Mc_iD1 = 1.0/Mc1_1;
      const double Mc_L2_1 = Mc1_2*Mc_iD1;
      const double Mc_D2 = x7 - Mc_L2_1*Mc1_2;
      const double Mc_iD2 = 1.0/Mc_D2;
      const double Mc_y0_2 = -Mc_L2_1*x14 - x34;
      const double Mc_x0_2 = Mc_iD2*Mc_y0_2;
      const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 + Mc_iD1*x14;
      const double Mc_y1_2 = -Mc_L2_1*x20 - x33;
      const double Mc_x1_2 = Mc_iD2*Mc_y1_2;
      const double Mc_x1_1 = -Mc_L2_1*Mc_x1_2 + Mc_iD1*x20;
      dx[5*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + q1d_ddot - x22 - x24 - x38*theta1*theta1;
      const double theta2 = p[25*EXO_LANES + l];
      const double x39 = -q2 - x28;
      dx[6*EXO_LANES + l] = -2*theta2*x39 - x26;
      dx[7*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + q2d_ddot - x27 - x29 - x39*theta2*theta2;
      dx[8*EXO_LANES + l] = x14 + x31;
      dx[9*EXO_LANES + l] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x11) + x33 + x36;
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
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = -x2 - x3;
      const double M_L2_1 = M1_2*M_iD1;
      const double friction_fc1 = p[45*EXO_LANES + l], on = dist_on[l];
      const double x29 = 1.0/p[47*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x10 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x31 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x32 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x33 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x30 = cos_q1_m_q2*plant_l2;
      const double x34 = p[40*EXO_LANES + l] + x31*(cos_q1*plant_l1 + x30) + x32*(x10 + x33);
      const double x8 = sin_q2*x1;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
      const double plant_g = p[8*EXO_LANES + l];
      const double x9 = plant_g*sin_q1_m_q2*x0;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x10 + x9;
      const double tau_max1 = p[48*EXO_LANES + l], ctrl_d1 = p[13*EXO_LANES + l], ctrl_m1 = p[9*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double x4 = ctrl_l1*ctrl_m2;
      const double ctrl_g = p[17*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double x12 = ctrl_g*sin_qhat1;
      const double ctrl_d2 = p[14*EXO_LANES + l], cos_qhat2 = trig[7*EXO_LANES + l];
      const double sin_qhat2 = trig[6*EXO_LANES + l];
      const double sin_qhat1_m_qhat2 = -trig[5*EXO_LANES + l]*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double x13 = ctrl_d2*ctrl_g*ctrl_m2*sin_qhat1_m_qhat2;
      const double Gc_1 = ctrl_d1*ctrl_m1*x12 + x12*x4 + x13;
      const double q1d_ddot = ref[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double x15 = -what1;
      const double x16 = p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x15);
      const double x17 = -state[4*EXO_LANES + l];
      const double x18 = p[18*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x17);
      const double x19 = q1d_ddot - x16 - x18;
      const double q2d_ddot = ref[5*EXO_LANES + l], what2 = state[7*EXO_LANES + l];
      const double x20 = -what2;
      const double x21 = p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x20);
      const double x22 = -state[6*EXO_LANES + l];
      const double x23 = p[19*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x22);
      const double x24 = q2d_ddot - x21 - x23;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_qhat2*x5;
      const double x7 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double Mc1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = -x6 - x7;
      const double x14 = p[22*EXO_LANES + l]*(Mc1_1*what1 + Mc1_2*what2 - state[8*EXO_LANES + l]);
      const double x11 = sin_qhat2*x5;
      const double cc_1 = ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
      const double x25 = Mc1_1*x19 + Mc1_2*x24 + cc_1 - x14;
      const double x26 = Gc_1 + x25;
      const double x27 = fmin(fmax(x26, -tau_max1), tau_max1);
      const double x28 = -x27;
      const double M_y0_1 = -G_1 - c_1 - p[43*EXO_LANES + l]*q1dot + on*x34 - x28 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x29)
      ));
      const double M_D2 = x3 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double x41 = p[41*EXO_LANES + l] - x30*x31 - x32*x33;
      const double c_2 = x8*(q1dot*q1dot);
      const double G_2 = -x9;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double Gc_2 = -x13;
      const double cc_2 = x11*(what1*what1);
      const double x35 = p[23*EXO_LANES + l]*(Mc1_2*what1 + x7*what2 - state[9*EXO_LANES + l]);
      const double x36 = -x35;
      const double x37 = Mc1_2*x19 + x7*x24 + cc_2 + x36;
      const double x38 = Gc_2 + x37;
      const double x39 = fmin(fmax(x38, -tau_max2), tau_max2);
      const double x40 = -x39;
      const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 - p[44*EXO_LANES + l]*q2dot + on*x41 - x40 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x29)
      ));
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      const double theta1 = p[24*EXO_LANES + l];
      const double x42 = -q1 - x17;
      dx[4*EXO_LANES + l] = -2*theta1*x42 - x15;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double Mc_iD1 = 1.0/Mc1_1;
      const double Mc_L2_1 = Mc1_2*Mc_iD1;
      const double Mc_D2 = x7 - Mc_L2_1*Mc1_2;
      const double Mc_iD2 = 1.0/Mc_D2;
      const double Mc_y0_2 = -Mc_L2_1*x14 - x36;
      const double Mc_x0_2 = Mc_iD2*Mc_y0_2;
      const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 + Mc_iD1*x14;
      const double excess1 = x26 + x28;
      const double Mc_y1_1 = -excess1 - x14;
      const double excess2 = x38 + x40;
      const double Mc_y1_2 = -Mc_L2_1*Mc_y1_1 - excess2 - x35;
      const double Mc_x1_2 = Mc_iD2*Mc_y1_2;
      const double Mc_x1_1 = -Mc_L2_1*Mc_x1_2 + Mc_iD1*Mc_y1_1;
      dx[5*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + q1d_ddot - x16 - x18 - x42*theta1*theta1;
      const double theta2 = p[25*EXO_LANES + l];
      const double x43 = -q2 - x22;
      dx[6*EXO_LANES + l] = -2*theta2*x43 - x20;
      dx[7*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + q2d_ddot - x21 - x23 - x43*theta2*theta2;
      dx[8*EXO_LANES + l] = -excess1 + x14 + x25;
      dx[9*EXO_LANES + l] = -excess2 + what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x11) + x35 + x37;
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
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = x2 + x3;
      const double M_L2_1 = M1_2*M_iD1;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double x10 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x16 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x17 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x18 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x15 = cos_q1_m_q2*plant_l2;
      const double x19 = on*(p[40*EXO_LANES + l] + x16*(cos_q1*plant_l1 + x15) + x17*(x10 + x18));
      const double x8 = sin_q2*x1;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
      const double plant_g = p[8*EXO_LANES + l];
      const double x9 = plant_g*sin_q1_m_q2*x0;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x10 + x9;
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l];
      const double x4 = ctrl_l1*ctrl_m2;
      const double ctrl_g = p[17*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double x12 = ctrl_g*sin_qhat1;
      const double ctrl_d2 = p[14*EXO_LANES + l], cos_qhat2 = trig[7*EXO_LANES + l];
      const double sin_qhat2 = trig[6*EXO_LANES + l];
      const double sin_qhat1_m_qhat2 = -trig[5*EXO_LANES + l]*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double x13 = ctrl_d2*ctrl_g*ctrl_m2*sin_qhat1_m_qhat2;
      const double Gc_1 = ctrl_d1*ctrl_m1*x12 + x12*x4 + x13;
      const double q1d_ddot = ref[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double x21 = -what1;
      const double x22 = p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x21);
      const double x23 = -state[4*EXO_LANES + l];
      const double x24 = p[18*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x23);
      const double x25 = q1d_ddot - x22 - x24;
      const double q2d_ddot = ref[5*EXO_LANES + l], what2 = state[7*EXO_LANES + l];
      const double x26 = -what2;
      const double x27 = p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x26);
      const double x28 = -state[6*EXO_LANES + l];
      const double x29 = p[19*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x28);
      const double x30 = q2d_ddot - x27 - x29;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_qhat2*x5;
      const double x7 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double Mc1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = x6 + x7;
      const double x11 = sin_qhat2*x5;
      const double cc_1 = ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
      const double x14 = p[22*EXO_LANES + l]*(Mc1_1*what1 + Mc1_2*what2 - state[8*EXO_LANES + l]);
      const double x20 = -x14;
      const double x31 = Mc1_1*x25 + Mc1_2*x30 + cc_1 + x20;
      const double x32 = Gc_1 + x31;
      const double M_y0_1 = -G_1 - c_1 + x19 + x32;
      const double M_D2 = x3 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double x35 = on*(p[41*EXO_LANES + l] - x15*x16 - x17*x18);
      const double c_2 = x8*(q1dot*q1dot);
      const double cc_2 = x11*(what1*what1);
      const double x33 = p[23*EXO_LANES + l]*(Mc1_2*what1 + x7*what2 - state[9*EXO_LANES + l]);
      const double x34 = -x33;
      const double x36 = Mc1_2*x25 + x7*x30 + cc_2 + x34;
      const double x37 = x13 + x36;
      const double M_y0_2 = -x9 - M_L2_1*M_y0_1 - c_2 + x35 + x37;
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      const double theta1 = p[24*EXO_LANES + l];
      const double x38 = -q1 - x23;
      dx[4*EXO_LANES + l] = -2*theta1*x38 - x21;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double Mc_iD1 = 1.0/Mc1_1;
      const double Mc_L2_1 = Mc1_2*Mc_iD1;
      const double Mc_D2 = x7 - Mc_L2_1*Mc1_2;
      const double Mc_iD2 = 1.0/Mc_D2;
      const double Mc_y0_2 = -Mc_L2_1*x14 - x34;
      const double Mc_x0_2 = Mc_iD2*Mc_y0_2;
      const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 + Mc_iD1*x14;
      const double Mc_y1_2 = -Mc_L2_1*x20 - x33;
      const double Mc_x1_2 = Mc_iD2*Mc_y1_2;
      const double Mc_x1_1 = -Mc_L2_1*Mc_x1_2 + Mc_iD1*x20;
      dx[5*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + q1d_ddot - x22 - x24 - x38*theta1*theta1;
      const double theta2 = p[25*EXO_LANES + l];
      const double x39 = -q2 - x28;
      dx[6*EXO_LANES + l] = -2*theta2*x39 - x26;
      dx[7*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + q2d_ddot - x27 - x29 - x39*theta2*theta2;
      dx[8*EXO_LANES + l] = x14 + x31;
      dx[9*EXO_LANES + l] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x11) + x33 + x36;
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
      const double plant_d1 = p[4*EXO_LANES + l], plant_d2 = p[5*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], cos_q2 = trig[3*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = x2 + x3;
      const double M_L2_1 = M1_2*M_iD1;
      const double friction_fc1 = p[45*EXO_LANES + l], on = dist_on[l];
      const double x29 = 1.0/p[47*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x10 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x31 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x32 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x33 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x30 = cos_q1_m_q2*plant_l2;
      const double x34 = p[40*EXO_LANES + l] + x31*(cos_q1*plant_l1 + x30) + x32*(x10 + x33);
      const double x8 = sin_q2*x1;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
      const double plant_g = p[8*EXO_LANES + l];
      const double x9 = plant_g*sin_q1_m_q2*x0;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x10 + x9;
      const double tau_max1 = p[48*EXO_LANES + l], ctrl_d1 = p[13*EXO_LANES + l], ctrl_m1 = p[9*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double x4 = ctrl_l1*ctrl_m2;
      const double ctrl_g = p[17*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double x12 = ctrl_g*sin_qhat1;
      const double ctrl_d2 = p[14*EXO_LANES + l], cos_qhat2 = trig[7*EXO_LANES + l];
      const double sin_qhat2 = trig[6*EXO_LANES + l];
      const double sin_qhat1_m_qhat2 = -trig[5*EXO_LANES + l]*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double x13 = ctrl_d2*ctrl_g*ctrl_m2*sin_qhat1_m_qhat2;
      const double Gc_1 = ctrl_d1*ctrl_m1*x12 + x12*x4 + x13;
      const double q1d_ddot = ref[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double x15 = -what1;
      const double x16 = p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x15);
      const double x17 = -state[4*EXO_LANES + l];
      const double x18 = p[18*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x17);
      const double x19 = q1d_ddot - x16 - x18;
      const double q2d_ddot = ref[5*EXO_LANES + l], what2 = state[7*EXO_LANES + l];
      const double x20 = -what2;
      const double x21 = p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x20);
      const double x22 = -state[6*EXO_LANES + l];
      const double x23 = p[19*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x22);
      const double x24 = q2d_ddot - x21 - x23;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_qhat2*x5;
      const double x7 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double Mc1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = x6 + x7;
      const double x14 = p[22*EXO_LANES + l]*(Mc1_1*what1 + Mc1_2*what2 - state[8*EXO_LANES + l]);
      const double x11 = sin_qhat2*x5;
      const double cc_1 = ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
      const double x25 = Mc1_1*x19 + Mc1_2*x24 + cc_1 - x14;
      const double x26 = Gc_1 + x25;
      const double x27 = fmin(fmax(x26, -tau_max1), tau_max1);
      const double x28 = -x27;
      const double M_y0_1 = -G_1 - c_1 - p[43*EXO_LANES + l]*q1dot + on*x34 - x28 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x29)
      ));
      const double M_D2 = x3 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double x41 = p[41*EXO_LANES + l] - x30*x31 - x32*x33;
      const double c_2 = x8*(q1dot*q1dot);
      const double tau_max2 = p[49*EXO_LANES + l];
      const double cc_2 = x11*(what1*what1);
      const double x35 = p[23*EXO_LANES + l]*(Mc1_2*what1 + x7*what2 - state[9*EXO_LANES + l]);
      const double x36 = -x35;
      const double x37 = Mc1_2*x19 + x7*x24 + cc_2 + x36;
      const double x38 = x13 + x37;
      const double x39 = fmin(fmax(x38, -tau_max2), tau_max2);
      const double x40 = -x39;
      const double M_y0_2 = -x9 - M_L2_1*M_y0_1 - c_2 - p[44*EXO_LANES + l]*q2dot + on*x41 - x40 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x29)
      ));
      const double M_x0_2 = M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      const double theta1 = p[24*EXO_LANES + l];
      const double x42 = -q1 - x17;
      dx[4*EXO_LANES + l] = -2*theta1*x42 - x15;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double Mc_iD1 = 1.0/Mc1_1;
      const double Mc_L2_1 = Mc1_2*Mc_iD1;
      const double Mc_D2 = x7 - Mc_L2_1*Mc1_2;
      const double Mc_iD2 = 1.0/Mc_D2;
      const double Mc_y0_2 = -Mc_L2_1*x14 - x36;
      const double Mc_x0_2 = Mc_iD2*Mc_y0_2;
      const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 + Mc_iD1*x14;
      const double excess1 = x26 + x28;
      const double Mc_y1_1 = -excess1 - x14;
      const double excess2 = x38 + x40;
      const double Mc_y1_2 = -Mc_L2_1*Mc_y1_1 - excess2 - x35;
      const double Mc_x1_2 = Mc_iD2*Mc_y1_2;
      const double Mc_x1_1 = -Mc_L2_1*Mc_x1_2 + Mc_iD1*Mc_y1_1;
      dx[5*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + q1d_ddot - x16 - x18 - x42*theta1*theta1;
      const double theta2 = p[25*EXO_LANES + l];
      const double x43 = -q2 - x22;
      dx[6*EXO_LANES + l] = -2*theta2*x43 - x20;
      dx[7*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + q2d_ddot - x21 - x23 - x43*theta2*theta2;
      dx[8*EXO_LANES + l] = -excess1 + x14 + x25;
      dx[9*EXO_LANES + l] = -excess2 + what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x11) + x35 + x37;
   }
}
