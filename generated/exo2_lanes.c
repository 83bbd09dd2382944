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
      const double plant_d2 = p[5*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_q_R2_2 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double cos_q2 = trig[3*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_q_s2 = plant_d2*plant_m2;
      const double x2 = plant_l1*plant_q_s2;
      const double plant_q_R1_2 = cos_q2*x2 + plant_q_R2_2;
      const double M1_2 = -plant_q_R1_2;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x5 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x7 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x8 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x6 = cos_q1_m_q2*plant_l2;
      const double x14 = on*(p[40*EXO_LANES + l] + x5*(cos_q1*plant_l1 + x6) + x7*(plant_l1*sin_q1 + x8));
      const double plant_q_A1_2 = sin_q2*x2;
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double x3 = q1dot*q1dot;
      const double plant_q_csum2 = -plant_q_A1_2*x3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
      const double plant_g = p[8*EXO_LANES + l], plant_d1 = p[4*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l];
      const double plant_q_s1 = plant_d1*plant_m1 + plant_l1*plant_m2;
      const double plant_q_Gsum2 = plant_g*plant_q_s2*sin_q1_m_q2;
      const double plant_q_Gsum1 = plant_g*plant_q_s1*sin_q1 + plant_q_Gsum2;
      const double x10 = -p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) - p[18*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x11 = -p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x0) - p[19*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_q_R2_2 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double ctrl_q_s2 = ctrl_d2*ctrl_m2;
      const double x4 = ctrl_l1*ctrl_q_s2;
      const double ctrl_q_R1_2 = cos_q2*x4 + ctrl_q_R2_2;
      const double ctrl_q_R1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*ctrl_q_R1_2 - ctrl_q_R2_2;
      const double ctrl_q_A1_2 = sin_q2*x4;
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double ctrl_q_s1 = ctrl_d1*ctrl_m1 + ctrl_l1*ctrl_m2;
      const double ctrl_q_Gsum2 = ctrl_g*ctrl_q_s2*sin_q1_m_q2;
      const double ctrl_q_Gsum1 = ctrl_g*ctrl_q_s1*sin_q1 + ctrl_q_Gsum2;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x15 = ctrl_q_Gsum1 + ctrl_q_R1_1*x10 + Mc1_2*x11 + ctrl_q_csum1;
      const double x16 = -plant_q_Gsum1 - plant_q_csum1 + x14 + x15;
      const double x9 = on*(p[41*EXO_LANES + l] - x5*x6 - x7*x8);
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double cc_2 = -ctrl_q_csum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double x12 = Gc_2 + Mc1_2*x10 + ctrl_q_R2_2*x11 + cc_2;
      const double x13 = -G_2 - c_2 + x12 + x9;
      const double plant_q_R1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*plant_q_R1_2 - plant_q_R2_2;
      const double M_det = plant_q_R1_1*plant_q_R2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x13 + plant_q_R2_2*x16);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(plant_q_R1_1*x13 - M1_2*x16);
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
      const double plant_d2 = p[5*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_q_R2_2 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double cos_q2 = trig[3*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_q_s2 = plant_d2*plant_m2;
      const double x2 = plant_l1*plant_q_s2;
      const double plant_q_R1_2 = cos_q2*x2 + plant_q_R2_2;
      const double M1_2 = -plant_q_R1_2;
      const double friction_fc1 = p[45*EXO_LANES + l], on = dist_on[l];
      const double x5 = 1.0/p[47*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], q1 = state[0*EXO_LANES + l];
      const double q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x6 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x8 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x9 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x7 = cos_q1_m_q2*plant_l2;
      const double x15 = p[40*EXO_LANES + l] + x6*(cos_q1*plant_l1 + x7) + x8*(plant_l1*sin_q1 + x9);
      const double plant_q_A1_2 = sin_q2*x2;
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double x3 = q1dot*q1dot;
      const double plant_q_csum2 = -plant_q_A1_2*x3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
      const double plant_g = p[8*EXO_LANES + l], plant_d1 = p[4*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l];
      const double plant_q_s1 = plant_d1*plant_m1 + plant_l1*plant_m2;
      const double plant_q_Gsum2 = plant_g*plant_q_s2*sin_q1_m_q2;
      const double plant_q_Gsum1 = plant_g*plant_q_s1*sin_q1 + plant_q_Gsum2;
      const double tau_max1 = p[48*EXO_LANES + l];
      const double x11 = -p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) - p[18*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x12 = -p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x0) - p[19*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_q_R2_2 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double ctrl_q_s2 = ctrl_d2*ctrl_m2;
      const double x4 = ctrl_l1*ctrl_q_s2;
      const double ctrl_q_R1_2 = cos_q2*x4 + ctrl_q_R2_2;
      const double ctrl_q_R1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*ctrl_q_R1_2 - ctrl_q_R2_2;
      const double ctrl_q_A1_2 = sin_q2*x4;
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double ctrl_q_s1 = ctrl_d1*ctrl_m1 + ctrl_l1*ctrl_m2;
      const double ctrl_q_Gsum2 = ctrl_g*ctrl_q_s2*sin_q1_m_q2;
      const double ctrl_q_Gsum1 = ctrl_g*ctrl_q_s1*sin_q1 + ctrl_q_Gsum2;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x16 = fmin(fmax(ctrl_q_Gsum1 + ctrl_q_R1_1*x11 + Mc1_2*x12 + ctrl_q_csum1, -tau_max1), tau_max1);
      const double x17 = -plant_q_Gsum1 - plant_q_csum1 - p[43*EXO_LANES + l]*q1dot + on*x15 + x16 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x5)
      ));
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double x10 = p[41*EXO_LANES + l] - x6*x7 - x8*x9;
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double cc_2 = -ctrl_q_csum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double x13 = fmin(fmax(Gc_2 + Mc1_2*x11 + ctrl_q_R2_2*x12 + cc_2, -tau_max2), tau_max2);
      const double x14 = -G_2 - c_2 - p[44*EXO_LANES + l]*q2dot + on*x10 + x13 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x5)
      ));
      const double plant_q_R1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*plant_q_R1_2 - plant_q_R2_2;
      const double M_det = plant_q_R1_1*plant_q_R2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x14 + plant_q_R2_2*x17);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(plant_q_R1_1*x14 - M1_2*x17);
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
      const double plant_d2 = p[5*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double cos_q2 = trig[3*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + x3;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double x13 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x17 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x19 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x20 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x18 = cos_q1_m_q2*plant_l2;
      const double x26 = on*(p[40*EXO_LANES + l] + x17*(cos_q1*plant_l1 + x18) + x19*(x13 + x20));
      const double x8 = sin_q2*x1;
      const double x9 = 2*q1dot*q2dot;
      const double x10 = q2dot*q2dot;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*x10 - x8*x9;
      const double plant_d1 = p[4*EXO_LANES + l], plant_g = p[8*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l];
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
      const double x27 = Gc_1 + Mc1_1*x22 + Mc1_2*x23 + cc_1;
      const double x28 = -G_1 - c_1 + x26 + x27;
      const double x21 = on*(p[41*EXO_LANES + l] - x17*x18 - x19*x20);
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double cc_2 = x11*x14;
      const double x24 = x16 + Mc1_2*x22 + x7*x23 + cc_2;
      const double x25 = -x12 - c_2 + x21 + x24;
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_det = M1_1*x3 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x25 + x3*x28);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x25 - M1_2*x28);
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
      const double plant_d2 = p[5*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double cos_q2 = trig[3*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + x3;
      const double friction_fc1 = p[45*EXO_LANES + l], on = dist_on[l];
      const double x17 = 1.0/p[47*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x13 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x18 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x20 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x21 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x19 = cos_q1_m_q2*plant_l2;
      const double x27 = p[40*EXO_LANES + l] + x18*(cos_q1*plant_l1 + x19) + x20*(x13 + x21);
      const double x8 = sin_q2*x1;
      const double x9 = 2*q1dot*q2dot;
      const double x10 = q2dot*q2dot;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*x10 - x8*x9;
      const double plant_d1 = p[4*EXO_LANES + l], plant_g = p[8*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l];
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
      const double x28 = fmin(fmax(Gc_1 + Mc1_1*x23 + Mc1_2*x24 + cc_1, -tau_max1), tau_max1);
      const double x29 = -G_1 - c_1 - p[43*EXO_LANES + l]*q1dot + on*x27 + x28 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x17)
      ));
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double x22 = p[41*EXO_LANES + l] - x18*x19 - x20*x21;
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double cc_2 = x11*x14;
      const double x25 = fmin(fmax(x16 + Mc1_2*x23 + x7*x24 + cc_2, -tau_max2), tau_max2);
      const double x26 = -x12 - c_2 - p[44*EXO_LANES + l]*q2dot + on*x22 + x25 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x17)
      ));
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_det = M1_1*x3 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x26 + x3*x29);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x26 - M1_2*x29);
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
      const double plant_d2 = p[5*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_q_R2_2 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double cos_q2 = trig[3*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_q_s2 = plant_d2*plant_m2;
      const double x2 = plant_l1*plant_q_s2;
      const double plant_q_R1_2 = cos_q2*x2 + plant_q_R2_2;
      const double M1_2 = -plant_q_R1_2;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x5 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x7 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x8 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x6 = cos_q1_m_q2*plant_l2;
      const double x16 = on*(p[40*EXO_LANES + l] + x5*(cos_q1*plant_l1 + x6) + x7*(plant_l1*sin_q1 + x8));
      const double plant_q_A1_2 = sin_q2*x2;
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double x3 = q1dot*q1dot;
      const double plant_q_csum2 = -plant_q_A1_2*x3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
      const double plant_g = p[8*EXO_LANES + l], plant_d1 = p[4*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l];
      const double plant_q_s1 = plant_d1*plant_m1 + plant_l1*plant_m2;
      const double plant_q_Gsum2 = plant_g*plant_q_s2*sin_q1_m_q2;
      const double plant_q_Gsum1 = plant_g*plant_q_s1*sin_q1 + plant_q_Gsum2;
      const double alpha1 = p[22*EXO_LANES + l];
      const double x10 = alpha1*q1dot + state[4*EXO_LANES + l];
      const double x11 = -p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) - p[18*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l] - x10;
      const double alpha2 = p[23*EXO_LANES + l];
      const double x12 = alpha2*q2dot + state[5*EXO_LANES + l];
      const double x13 = -p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x0) - p[19*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l] - x12;
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_q_R2_2 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double ctrl_q_s2 = ctrl_d2*ctrl_m2;
      const double x4 = ctrl_l1*ctrl_q_s2;
      const double ctrl_q_R1_2 = cos_q2*x4 + ctrl_q_R2_2;
      const double ctrl_q_R1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*ctrl_q_R1_2 - ctrl_q_R2_2;
      const double ctrl_q_A1_2 = sin_q2*x4;
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double ctrl_q_s1 = ctrl_d1*ctrl_m1 + ctrl_l1*ctrl_m2;
      const double ctrl_q_Gsum2 = ctrl_g*ctrl_q_s2*sin_q1_m_q2;
      const double ctrl_q_Gsum1 = ctrl_g*ctrl_q_s1*sin_q1 + ctrl_q_Gsum2;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x17 = ctrl_q_Gsum1 + ctrl_q_R1_1*x11 + Mc1_2*x13 + ctrl_q_csum1;
      const double x18 = -plant_q_Gsum1 - plant_q_csum1 + x16 + x17;
      const double x9 = on*(p[41*EXO_LANES + l] - x5*x6 - x7*x8);
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double cc_2 = -ctrl_q_csum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double x14 = Gc_2 + Mc1_2*x11 + ctrl_q_R2_2*x13 + cc_2;
      const double x15 = -G_2 - c_2 + x14 + x9;
      const double plant_q_R1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*plant_q_R1_2 - plant_q_R2_2;
      const double M_det = plant_q_R1_1*plant_q_R2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x15 + plant_q_R2_2*x18);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(plant_q_R1_1*x15 - M1_2*x18);
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = -alpha1*x10 - alpha1*x11;
      dx[5*EXO_LANES + l] = -alpha2*x12 - alpha2*x13;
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
      const double plant_d2 = p[5*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_q_R2_2 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double cos_q2 = trig[3*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_q_s2 = plant_d2*plant_m2;
      const double x2 = plant_l1*plant_q_s2;
      const double plant_q_R1_2 = cos_q2*x2 + plant_q_R2_2;
      const double M1_2 = -plant_q_R1_2;
      const double friction_fc1 = p[45*EXO_LANES + l], on = dist_on[l];
      const double x17 = 1.0/p[47*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], q1 = state[0*EXO_LANES + l];
      const double q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x18 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x20 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x21 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x19 = cos_q1_m_q2*plant_l2;
      const double x24 = p[40*EXO_LANES + l] + x18*(cos_q1*plant_l1 + x19) + x20*(plant_l1*sin_q1 + x21);
      const double plant_q_A1_2 = sin_q2*x2;
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double x3 = q1dot*q1dot;
      const double plant_q_csum2 = -plant_q_A1_2*x3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
      const double plant_g = p[8*EXO_LANES + l], plant_d1 = p[4*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l];
      const double plant_q_s1 = plant_d1*plant_m1 + plant_l1*plant_m2;
      const double plant_q_Gsum2 = plant_g*plant_q_s2*sin_q1_m_q2;
      const double plant_q_Gsum1 = plant_g*plant_q_s1*sin_q1 + plant_q_Gsum2;
      const double tau_max1 = p[48*EXO_LANES + l], alpha1 = p[22*EXO_LANES + l];
      const double x5 = alpha1*q1dot + state[4*EXO_LANES + l];
      const double x6 = p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) + p[18*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) - ref[4*EXO_LANES + l] + x5;
      const double x7 = -x6;
      const double alpha2 = p[23*EXO_LANES + l];
      const double x8 = alpha2*q2dot + state[5*EXO_LANES + l];
      const double x9 = p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x0) + p[19*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) - ref[5*EXO_LANES + l] + x8;
      const double x10 = -x9;
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_q_R2_2 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double ctrl_q_s2 = ctrl_d2*ctrl_m2;
      const double x4 = ctrl_l1*ctrl_q_s2;
      const double ctrl_q_R1_2 = cos_q2*x4 + ctrl_q_R2_2;
      const double ctrl_q_R1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*ctrl_q_R1_2 - ctrl_q_R2_2;
      const double ctrl_q_A1_2 = sin_q2*x4;
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
      const double ctrl_g = p[17*EXO_LANES + l];
      const double ctrl_q_s1 = ctrl_d1*ctrl_m1 + ctrl_l1*ctrl_m2;
      const double ctrl_q_Gsum2 = ctrl_g*ctrl_q_s2*sin_q1_m_q2;
      const double ctrl_q_Gsum1 = ctrl_g*ctrl_q_s1*sin_q1 + ctrl_q_Gsum2;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x11 = ctrl_q_Gsum1 + ctrl_q_R1_1*x7 + Mc1_2*x10 + ctrl_q_csum1;
      const double x12 = fmin(fmax(x11, -tau_max1), tau_max1);
      const double x13 = -x12;
      const double x25 = -plant_q_Gsum1 - plant_q_csum1 - p[43*EXO_LANES + l]*q1dot + on*x24 - x13 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x17)
      ));
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double x22 = p[41*EXO_LANES + l] - x18*x19 - x20*x21;
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double cc_2 = -ctrl_q_csum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double x14 = Gc_2 + Mc1_2*x7 + ctrl_q_R2_2*x10 + cc_2;
      const double x15 = fmin(fmax(x14, -tau_max2), tau_max2);
      const double x16 = -x15;
      const double x23 = -G_2 - c_2 - p[44*EXO_LANES + l]*q2dot + on*x22 - x16 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x17)
      ));
      const double plant_q_R1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*plant_q_R1_2 - plant_q_R2_2;
      const double M_det = plant_q_R1_1*plant_q_R2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x23 + plant_q_R2_2*x25);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(plant_q_R1_1*x23 - M1_2*x25);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double excess1 = x11 + x13;
      const double excess2 = x14 + x16;
      const double Mc_det = ctrl_q_R1_1*ctrl_q_R2_2 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double Mc_x0_1 = Mc_idet*(Mc1_2*excess2 - ctrl_q_R2_2*excess1);
      dx[4*EXO_LANES + l] = -alpha1*x5 - alpha1*(Mc_x0_1 - x6);
      const double Mc_x0_2 = Mc_idet*(-ctrl_q_R1_1*excess2 + Mc1_2*excess1);
      dx[5*EXO_LANES + l] = -alpha2*x8 - alpha2*(Mc_x0_2 - x9);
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
      const double plant_d2 = p[5*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double cos_q2 = trig[3*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + x3;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double x13 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x17 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x19 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x20 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x18 = cos_q1_m_q2*plant_l2;
      const double x28 = on*(p[40*EXO_LANES + l] + x17*(cos_q1*plant_l1 + x18) + x19*(x13 + x20));
      const double x8 = sin_q2*x1;
      const double x9 = 2*q1dot*q2dot;
      const double x10 = q2dot*q2dot;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*x10 - x8*x9;
      const double plant_d1 = p[4*EXO_LANES + l], plant_g = p[8*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l];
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
      const double x29 = Gc_1 + Mc1_1*x23 + Mc1_2*x25 + cc_1;
      const double x30 = -G_1 - c_1 + x28 + x29;
      const double x21 = on*(p[41*EXO_LANES + l] - x17*x18 - x19*x20);
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double cc_2 = x11*x14;
      const double x26 = x16 + Mc1_2*x23 + x7*x25 + cc_2;
      const double x27 = -x12 - c_2 + x21 + x26;
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_det = M1_1*x3 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x27 + x3*x30);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x27 - M1_2*x30);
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
      const double plant_d2 = p[5*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double cos_q2 = trig[3*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + x3;
      const double friction_fc1 = p[45*EXO_LANES + l], on = dist_on[l];
      const double x29 = 1.0/p[47*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x13 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x30 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x32 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x33 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x31 = cos_q1_m_q2*plant_l2;
      const double x36 = p[40*EXO_LANES + l] + x30*(cos_q1*plant_l1 + x31) + x32*(x13 + x33);
      const double x8 = sin_q2*x1;
      const double x9 = 2*q1dot*q2dot;
      const double x10 = q2dot*q2dot;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*x10 - x8*x9;
      const double plant_d1 = p[4*EXO_LANES + l], plant_g = p[8*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l];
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
      const double x37 = -G_1 - c_1 - p[43*EXO_LANES + l]*q1dot + on*x36 - x25 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x29)
      ));
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double x34 = p[41*EXO_LANES + l] - x30*x31 - x32*x33;
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double cc_2 = x11*x14;
      const double x26 = x16 + Mc1_2*x19 + x7*x22 + cc_2;
      const double x27 = fmin(fmax(x26, -tau_max2), tau_max2);
      const double x28 = -x27;
      const double x35 = -x12 - c_2 - p[44*EXO_LANES + l]*q2dot + on*x34 - x28 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x29)
      ));
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_det = M1_1*x3 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x35 + x3*x37);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x35 - M1_2*x37);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double excess1 = x23 + x25;
      const double excess2 = x26 + x28;
      const double Mc_det = Mc1_1*x7 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double Mc_x0_1 = Mc_idet*(Mc1_2*excess2 - x7*excess1);
      dx[4*EXO_LANES + l] = -alpha1*x17 - alpha1*(Mc_x0_1 - x18);
      const double Mc_x0_2 = Mc_idet*(-Mc1_1*excess2 + Mc1_2*excess1);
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
      const double plant_d2 = p[5*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_q_R2_2 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double cos_q2 = trig[3*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_q_s2 = plant_d2*plant_m2;
      const double x0 = plant_l1*plant_q_s2;
      const double plant_q_R1_2 = cos_q2*x0 + plant_q_R2_2;
      const double M1_2 = -plant_q_R1_2;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x3 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x5 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x6 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x4 = cos_q1_m_q2*plant_l2;
      const double x19 = on*(p[40*EXO_LANES + l] + x3*(cos_q1*plant_l1 + x4) + x5*(plant_l1*sin_q1 + x6));
      const double plant_q_A1_2 = sin_q2*x0;
      const double plant_q_w2 = q1dot - q2dot;
      const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
      const double plant_q_wsq1 = q1dot*q1dot;
      const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
      const double plant_g = p[8*EXO_LANES + l], plant_d1 = p[4*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l];
      const double plant_q_s1 = plant_d1*plant_m1 + plant_l1*plant_m2;
      const double plant_q_Gsum2 = plant_g*plant_q_s2*sin_q1_m_q2;
      const double plant_q_Gsum1 = plant_g*plant_q_s1*sin_q1 + plant_q_Gsum2;
      const double what1 = state[5*EXO_LANES + l];
      const double x8 = -what1;
      const double x9 = -state[4*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l];
      const double x10 = alpha1*what1 + state[8*EXO_LANES + l];
      const double x11 = p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x8) + p[18*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x9) - ref[4*EXO_LANES + l] + x10;
      const double x12 = -x11;
      const double what2 = state[7*EXO_LANES + l];
      const double x1 = -what2;
      const double x13 = -state[6*EXO_LANES + l];
      const double alpha2 = p[23*EXO_LANES + l];
      const double x14 = alpha2*what2 + state[9*EXO_LANES + l];
      const double x15 = p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x1) + p[19*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x13) - ref[5*EXO_LANES + l] + x14;
      const double x16 = -x15;
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_qhat_R2_2 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double cos_qhat2 = trig[7*EXO_LANES + l];
      const double ctrl_qhat_s2 = ctrl_d2*ctrl_m2;
      const double x2 = ctrl_l1*ctrl_qhat_s2;
      const double ctrl_qhat_R1_2 = cos_qhat2*x2 + ctrl_qhat_R2_2;
      const double ctrl_qhat_R1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2;
      const double sin_qhat2 = trig[6*EXO_LANES + l];
      const double ctrl_qhat_A1_2 = sin_qhat2*x2;
      const double ctrl_qhat_w2 = what1 + x1;
      const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
      const double ctrl_qhat_wsq1 = what1*what1;
      const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1;
      const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_csum2;
      const double ctrl_g = p[17*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double ctrl_qhat_s1 = ctrl_d1*ctrl_m1 + ctrl_l1*ctrl_m2;
      const double sin_qhat1_m_qhat2 = -trig[5*EXO_LANES + l]*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double ctrl_qhat_Gsum2 = ctrl_g*ctrl_qhat_s2*sin_qhat1_m_qhat2;
      const double ctrl_qhat_Gsum1 = ctrl_g*ctrl_qhat_s1*sin_qhat1 + ctrl_qhat_Gsum2;
      const double Mc1_2 = -ctrl_qhat_R1_2;
      const double x20 = ctrl_qhat_Gsum1 + ctrl_qhat_R1_1*x12 + Mc1_2*x16 + ctrl_qhat_csum1;
      const double x21 = -plant_q_Gsum1 - plant_q_csum1 + x19 + x20;
      const double x7 = on*(p[41*EXO_LANES + l] - x3*x4 - x5*x6);
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double cc_2 = -ctrl_qhat_csum2;
      const double Gc_2 = -ctrl_qhat_Gsum2;
      const double x17 = Gc_2 + Mc1_2*x12 + ctrl_qhat_R2_2*x16 + cc_2;
      const double x18 = -G_2 - c_2 + x17 + x7;
      const double plant_q_R1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*plant_q_R1_2 - plant_q_R2_2;
      const double M_det = plant_q_R1_1*plant_q_R2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x18 + plant_q_R2_2*x21);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(plant_q_R1_1*x18 - M1_2*x21);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double theta1 = p[24*EXO_LANES + l];
      const double x22 = -q1 - x9;
      dx[4*EXO_LANES + l] = -2*theta1*x22 - x8;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*x10 - x11 - x22*theta1*theta1;
      const double theta2 = p[25*EXO_LANES + l];
      const double x23 = -q2 - x13;
      dx[6*EXO_LANES + l] = -2*theta2*x23 - x1;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x14 - x15 - x23*theta2*theta2;
      dx[8*EXO_LANES + l] = -alpha1*x10 - alpha1*x12;
      dx[9*EXO_LANES + l] = -alpha2*x14 - alpha2*x16;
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
      const double plant_d2 = p[5*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_q_R2_2 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double cos_q2 = trig[3*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_q_s2 = plant_d2*plant_m2;
      const double x0 = plant_l1*plant_q_s2;
      const double plant_q_R1_2 = cos_q2*x0 + plant_q_R2_2;
      const double M1_2 = -plant_q_R1_2;
      const double friction_fc1 = p[45*EXO_LANES + l], on = dist_on[l];
      const double x18 = 1.0/p[47*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], q1 = state[0*EXO_LANES + l];
      const double q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x19 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x21 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x22 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x20 = cos_q1_m_q2*plant_l2;
      const double x25 = p[40*EXO_LANES + l] + x19*(cos_q1*plant_l1 + x20) + x21*(plant_l1*sin_q1 + x22);
      const double plant_q_A1_2 = sin_q2*x0;
      const double plant_q_w2 = q1dot - q2dot;
      const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
      const double plant_q_wsq1 = q1dot*q1dot;
      const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
      const double plant_g = p[8*EXO_LANES + l], plant_d1 = p[4*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l];
      const double plant_q_s1 = plant_d1*plant_m1 + plant_l1*plant_m2;
      const double plant_q_Gsum2 = plant_g*plant_q_s2*sin_q1_m_q2;
      const double plant_q_Gsum1 = plant_g*plant_q_s1*sin_q1 + plant_q_Gsum2;
      const double tau_max1 = p[48*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double x3 = -what1;
      const double x4 = -state[4*EXO_LANES + l];
      const double alpha1 = p[22*EXO_LANES + l];
      const double x5 = alpha1*what1 + state[8*EXO_LANES + l];
      const double x6 = p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x3) + p[18*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x4) - ref[4*EXO_LANES + l] + x5;
      const double x7 = -x6;
      const double what2 = state[7*EXO_LANES + l];
      const double x1 = -what2;
      const double x8 = -state[6*EXO_LANES + l];
      const double alpha2 = p[23*EXO_LANES + l];
      const double x9 = alpha2*what2 + state[9*EXO_LANES + l];
      const double x10 = p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x1) + p[19*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x8) - ref[5*EXO_LANES + l] + x9;
      const double x11 = -x10;
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_d2 = p[14*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_qhat_R2_2 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double cos_qhat2 = trig[7*EXO_LANES + l];
      const double ctrl_qhat_s2 = ctrl_d2*ctrl_m2;
      const double x2 = ctrl_l1*ctrl_qhat_s2;
      const double ctrl_qhat_R1_2 = cos_qhat2*x2 + ctrl_qhat_R2_2;
      const double ctrl_qhat_R1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2;
      const double sin_qhat2 = trig[6*EXO_LANES + l];
      const double ctrl_qhat_A1_2 = sin_qhat2*x2;
      const double ctrl_qhat_w2 = what1 + x1;
      const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
      const double ctrl_qhat_wsq1 = what1*what1;
      const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1;
      const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_csum2;
      const double ctrl_g = p[17*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double ctrl_qhat_s1 = ctrl_d1*ctrl_m1 + ctrl_l1*ctrl_m2;
      const double sin_qhat1_m_qhat2 = -trig[5*EXO_LANES + l]*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double ctrl_qhat_Gsum2 = ctrl_g*ctrl_qhat_s2*sin_qhat1_m_qhat2;
      const double ctrl_qhat_Gsum1 = ctrl_g*ctrl_qhat_s1*sin_qhat1 + ctrl_qhat_Gsum2;
      const double Mc1_2 = -ctrl_qhat_R1_2;
      const double x12 = ctrl_qhat_Gsum1 + ctrl_qhat_R1_1*x7 + Mc1_2*x11 + ctrl_qhat_csum1;
      const double x13 = fmin(fmax(x12, -tau_max1), tau_max1);
      const double x14 = -x13;
      const double x26 = -plant_q_Gsum1 - plant_q_csum1 - p[43*EXO_LANES + l]*q1dot + on*x25 - x14 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x18)
      ));
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double x23 = p[41*EXO_LANES + l] - x19*x20 - x21*x22;
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double cc_2 = -ctrl_qhat_csum2;
      const double Gc_2 = -ctrl_qhat_Gsum2;
      const double x15 = Gc_2 + Mc1_2*x7 + ctrl_qhat_R2_2*x11 + cc_2;
      const double x16 = fmin(fmax(x15, -tau_max2), tau_max2);
      const double x17 = -x16;
      const double x24 = -G_2 - c_2 - p[44*EXO_LANES + l]*q2dot + on*x23 - x17 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x18)
      ));
      const double plant_q_R1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*plant_q_R1_2 - plant_q_R2_2;
      const double M_det = plant_q_R1_1*plant_q_R2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x24 + plant_q_R2_2*x26);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(plant_q_R1_1*x24 - M1_2*x26);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double theta1 = p[24*EXO_LANES + l];
      const double x29 = -q1 - x4;
      dx[4*EXO_LANES + l] = -2*theta1*x29 - x3;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double excess1 = x12 + x14;
      const double excess2 = x15 + x17;
      const double Mc_det = ctrl_qhat_R1_1*ctrl_qhat_R2_2 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double x27 = Mc_idet*(Mc1_2*excess2 - ctrl_qhat_R2_2*excess1);
      dx[5*EXO_LANES + l] = x27 + hgo_uses_tauhat*x5 - x29*theta1*theta1 - x6;
      const double theta2 = p[25*EXO_LANES + l];
      const double x30 = -q2 - x8;
      dx[6*EXO_LANES + l] = -2*theta2*x30 - x1;
      const double x28 = Mc_idet*(-ctrl_qhat_R1_1*excess2 + Mc1_2*excess1);
      dx[7*EXO_LANES + l] = x28 + hgo_uses_tauhat*x9 - x10 - x30*theta2*theta2;
      dx[8*EXO_LANES + l] = -alpha1*x5 - alpha1*(x27 - x6);
      dx[9*EXO_LANES + l] = -alpha2*x9 - alpha2*(x28 - x10);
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
      const double plant_d2 = p[5*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double cos_q2 = trig[3*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + x3;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double x10 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x14 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x16 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x17 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x15 = cos_q1_m_q2*plant_l2;
      const double x31 = on*(p[40*EXO_LANES + l] + x14*(cos_q1*plant_l1 + x15) + x16*(x10 + x17));
      const double x8 = sin_q2*x1;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
      const double plant_d1 = p[4*EXO_LANES + l], plant_g = p[8*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l];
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
      const double x32 = Gc_1 + Mc1_1*x23 + Mc1_2*x28 + cc_1;
      const double x33 = -G_1 - c_1 + x31 + x32;
      const double x18 = on*(p[41*EXO_LANES + l] - x14*x15 - x16*x17);
      const double c_2 = x8*(q1dot*q1dot);
      const double cc_2 = x11*(what1*what1);
      const double x29 = x13 + Mc1_2*x23 + x7*x28 + cc_2;
      const double x30 = -x9 - c_2 + x18 + x29;
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_det = M1_1*x3 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x30 + x3*x33);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x30 - M1_2*x33);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double theta1 = p[24*EXO_LANES + l];
      const double x34 = -q1 - x20;
      dx[4*EXO_LANES + l] = -2*theta1*x34 - x19;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*x21 - x22 - x34*theta1*theta1;
      const double theta2 = p[25*EXO_LANES + l];
      const double x35 = -q2 - x25;
      dx[6*EXO_LANES + l] = -2*theta2*x35 - x24;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x26 - x27 - x35*theta2*theta2;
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
      const double plant_d2 = p[5*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double cos_q2 = trig[3*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + x3;
      const double friction_fc1 = p[45*EXO_LANES + l], on = dist_on[l];
      const double x30 = 1.0/p[47*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x10 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x31 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x33 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x34 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x32 = cos_q1_m_q2*plant_l2;
      const double x37 = p[40*EXO_LANES + l] + x31*(cos_q1*plant_l1 + x32) + x33*(x10 + x34);
      const double x8 = sin_q2*x1;
      const double c_1 = plant_d2*plant_l1*plant_m2*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
      const double plant_d1 = p[4*EXO_LANES + l], plant_g = p[8*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l];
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
      const double x38 = -G_1 - c_1 - p[43*EXO_LANES + l]*q1dot + on*x37 - x26 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x30)
      ));
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double x35 = p[41*EXO_LANES + l] - x31*x32 - x33*x34;
      const double c_2 = x8*(q1dot*q1dot);
      const double tau_max2 = p[49*EXO_LANES + l];
      const double cc_2 = x11*(what1*what1);
      const double x27 = x13 + Mc1_2*x18 + x7*x23 + cc_2;
      const double x28 = fmin(fmax(x27, -tau_max2), tau_max2);
      const double x29 = -x28;
      const double x36 = -x9 - c_2 - p[44*EXO_LANES + l]*q2dot + on*x35 - x29 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x30)
      ));
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_det = M1_1*x3 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x36 + x3*x38);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x36 - M1_2*x38);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double theta1 = p[24*EXO_LANES + l];
      const double x41 = -q1 - x15;
      dx[4*EXO_LANES + l] = -2*theta1*x41 - x14;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double excess1 = x24 + x26;
      const double excess2 = x27 + x29;
      const double Mc_det = Mc1_1*x7 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double x39 = Mc_idet*(Mc1_2*excess2 - x7*excess1);
      dx[5*EXO_LANES + l] = x39 + hgo_uses_tauhat*x16 - x17 - x41*theta1*theta1;
      const double theta2 = p[25*EXO_LANES + l];
      const double x42 = -q2 - x20;
      dx[6*EXO_LANES + l] = -2*theta2*x42 - x19;
      const double x40 = Mc_idet*(-Mc1_1*excess2 + Mc1_2*excess1);
      dx[7*EXO_LANES + l] = x40 + hgo_uses_tauhat*x21 - x22 - x42*theta2*theta2;
      dx[8*EXO_LANES + l] = -alpha1*x16 - alpha1*(x39 - x17);
      dx[9*EXO_LANES + l] = -alpha2*x21 - alpha2*(x40 - x22);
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
      const double plant_d2 = p[5*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_q_R2_2 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double cos_q2 = trig[3*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_q_s2 = plant_d2*plant_m2;
      const double x2 = plant_l1*plant_q_s2;
      const double plant_q_R1_2 = cos_q2*x2 + plant_q_R2_2;
      const double M1_2 = -plant_q_R1_2;
      const double plant_d1 = p[4*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l];
      const double plant_q_R1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*plant_q_R1_2 - plant_q_R2_2;
      const double M_det = plant_q_R1_1*plant_q_R2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x9 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x11 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x12 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x10 = cos_q1_m_q2*plant_l2;
      const double x19 = on*(p[40*EXO_LANES + l] + x11*(plant_l1*sin_q1 + x12) + x9*(cos_q1*plant_l1 + x10));
      const double plant_q_A1_2 = sin_q2*x2;
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double x3 = q1dot*q1dot;
      const double plant_q_csum2 = -plant_q_A1_2*x3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
      const double plant_g = p[8*EXO_LANES + l];
      const double plant_q_s1 = plant_d1*plant_m1 + plant_l1*plant_m2;
      const double plant_q_Gsum2 = plant_g*plant_q_s2*sin_q1_m_q2;
      const double plant_q_Gsum1 = plant_g*plant_q_s1*sin_q1 + plant_q_Gsum2;
      const double ctrl_g = p[17*EXO_LANES + l], ctrl_d1 = p[13*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l];
      const double ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_q_s1 = ctrl_d1*ctrl_m1 + ctrl_l1*ctrl_m2;
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_q_s2 = ctrl_d2*ctrl_m2;
      const double ctrl_q_Gsum2 = ctrl_g*ctrl_q_s2*sin_q1_m_q2;
      const double ctrl_q_Gsum1 = ctrl_g*ctrl_q_s1*sin_q1 + ctrl_q_Gsum2;
      const double x14 = -p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) - p[18*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x15 = -p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x0) - p[19*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double ctrl_q_R2_2 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x4 = ctrl_l1*ctrl_q_s2;
      const double ctrl_q_R1_2 = cos_q2*x4 + ctrl_q_R2_2;
      const double ctrl_q_R1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*ctrl_q_R1_2 - ctrl_q_R2_2;
      const double ctrl_q_A1_2 = sin_q2*x4;
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x7 = p[22*EXO_LANES + l]*(ctrl_q_R1_1*q1dot + Mc1_2*q2dot - state[4*EXO_LANES + l]);
      const double x20 = ctrl_q_R1_1*x14 + Mc1_2*x15 + ctrl_q_csum1 - x7;
      const double x21 = ctrl_q_Gsum1 + x20;
      const double x22 = -plant_q_Gsum1 - plant_q_csum1 + x19 + x21;
      const double x13 = on*(p[41*EXO_LANES + l] - x10*x9 - x11*x12);
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double x8 = p[23*EXO_LANES + l]*(Mc1_2*q1dot + ctrl_q_R2_2*q2dot - state[5*EXO_LANES + l]);
      const double cc_2 = -ctrl_q_csum2;
      const double x16 = Mc1_2*x14 + ctrl_q_R2_2*x15 + cc_2 - x8;
      const double x17 = Gc_2 + x16;
      const double x18 = -G_2 - c_2 + x13 + x17;
      const double M_x0_1 = M_idet*(-M1_2*x18 + plant_q_R2_2*x22);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(plant_q_R1_1*x18 - M1_2*x22);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double x5 = ctrl_q_A1_2*x1*q1dot;
      const double x6 = -x5;
      const double ctrl_q_tsum1 = -x5 - x6;
      dx[4*EXO_LANES + l] = ctrl_q_tsum1 + x20 + x7;
      dx[5*EXO_LANES + l] = x16 + x6 + x8;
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
      const double plant_d2 = p[5*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_q_R2_2 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double cos_q2 = trig[3*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_q_s2 = plant_d2*plant_m2;
      const double x2 = plant_l1*plant_q_s2;
      const double plant_q_R1_2 = cos_q2*x2 + plant_q_R2_2;
      const double M1_2 = -plant_q_R1_2;
      const double plant_d1 = p[4*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l];
      const double plant_q_R1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*plant_q_R1_2 - plant_q_R2_2;
      const double M_det = plant_q_R1_1*plant_q_R2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double friction_fc1 = p[45*EXO_LANES + l], on = dist_on[l];
      const double x19 = 1.0/p[47*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], q1 = state[0*EXO_LANES + l];
      const double q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x20 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x22 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x23 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x21 = cos_q1_m_q2*plant_l2;
      const double x26 = p[40*EXO_LANES + l] + x20*(cos_q1*plant_l1 + x21) + x22*(plant_l1*sin_q1 + x23);
      const double plant_q_A1_2 = sin_q2*x2;
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double x3 = q1dot*q1dot;
      const double plant_q_csum2 = -plant_q_A1_2*x3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
      const double plant_g = p[8*EXO_LANES + l];
      const double plant_q_s1 = plant_d1*plant_m1 + plant_l1*plant_m2;
      const double plant_q_Gsum2 = plant_g*plant_q_s2*sin_q1_m_q2;
      const double plant_q_Gsum1 = plant_g*plant_q_s1*sin_q1 + plant_q_Gsum2;
      const double tau_max1 = p[48*EXO_LANES + l], ctrl_g = p[17*EXO_LANES + l], ctrl_d1 = p[13*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l], ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_q_s1 = ctrl_d1*ctrl_m1 + ctrl_l1*ctrl_m2;
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_q_s2 = ctrl_d2*ctrl_m2;
      const double ctrl_q_Gsum2 = ctrl_g*ctrl_q_s2*sin_q1_m_q2;
      const double ctrl_q_Gsum1 = ctrl_g*ctrl_q_s1*sin_q1 + ctrl_q_Gsum2;
      const double x8 = -p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) - p[18*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x9 = -p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x0) - p[19*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double ctrl_q_R2_2 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x4 = ctrl_l1*ctrl_q_s2;
      const double ctrl_q_R1_2 = cos_q2*x4 + ctrl_q_R2_2;
      const double ctrl_q_R1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*ctrl_q_R1_2 - ctrl_q_R2_2;
      const double ctrl_q_A1_2 = sin_q2*x4;
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x7 = p[22*EXO_LANES + l]*(ctrl_q_R1_1*q1dot + Mc1_2*q2dot - state[4*EXO_LANES + l]);
      const double x10 = ctrl_q_R1_1*x8 + Mc1_2*x9 + ctrl_q_csum1 - x7;
      const double x11 = ctrl_q_Gsum1 + x10;
      const double x12 = fmin(fmax(x11, -tau_max1), tau_max1);
      const double x13 = -x12;
      const double x27 = -plant_q_Gsum1 - plant_q_csum1 - p[43*EXO_LANES + l]*q1dot + on*x26 - x13 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x19)
      ));
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double x24 = p[41*EXO_LANES + l] - x20*x21 - x22*x23;
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double Gc_2 = -ctrl_q_Gsum2;
      const double x14 = p[23*EXO_LANES + l]*(Mc1_2*q1dot + ctrl_q_R2_2*q2dot - state[5*EXO_LANES + l]);
      const double cc_2 = -ctrl_q_csum2;
      const double x15 = Mc1_2*x8 + ctrl_q_R2_2*x9 + cc_2 - x14;
      const double x16 = Gc_2 + x15;
      const double x17 = fmin(fmax(x16, -tau_max2), tau_max2);
      const double x18 = -x17;
      const double x25 = -G_2 - c_2 - p[44*EXO_LANES + l]*q2dot + on*x24 - x18 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x19)
      ));
      const double M_x0_1 = M_idet*(-M1_2*x25 + plant_q_R2_2*x27);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(plant_q_R1_1*x25 - M1_2*x27);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double x5 = ctrl_q_A1_2*x1*q1dot;
      const double x6 = -x5;
      const double ctrl_q_tsum1 = -x5 - x6;
      const double excess1 = x11 + x13;
      dx[4*EXO_LANES + l] = ctrl_q_tsum1 - excess1 + x10 + x7;
      const double excess2 = x16 + x18;
      dx[5*EXO_LANES + l] = -excess2 + x14 + x15 + x6;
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
      const double plant_d2 = p[5*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double cos_q2 = trig[3*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + x3;
      const double plant_d1 = p[4*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l];
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_det = M1_1*x3 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double x13 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x19 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x21 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x22 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x20 = cos_q1_m_q2*plant_l2;
      const double x29 = on*(p[40*EXO_LANES + l] + x19*(cos_q1*plant_l1 + x20) + x21*(x13 + x22));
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
      const double x24 = -p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) - p[18*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x25 = -p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) - p[19*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_q2*x5;
      const double x7 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double Mc1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = x6 + x7;
      const double x17 = p[22*EXO_LANES + l]*(Mc1_1*q1dot + Mc1_2*q2dot - state[4*EXO_LANES + l]);
      const double x14 = sin_q2*x5;
      const double cc_1 = ctrl_d2*ctrl_l1*ctrl_m2*sin_q2*x10 - q2dot*x14*x9;
      const double x30 = Mc1_1*x24 + Mc1_2*x25 + cc_1 - x17;
      const double x31 = Gc_1 + x30;
      const double x32 = -G_1 - c_1 + x29 + x31;
      const double x23 = on*(p[41*EXO_LANES + l] - x19*x20 - x21*x22);
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double x18 = p[23*EXO_LANES + l]*(Mc1_2*q1dot + x7*q2dot - state[5*EXO_LANES + l]);
      const double cc_2 = x11*x14;
      const double x26 = Mc1_2*x24 + x7*x25 + cc_2 - x18;
      const double x27 = x16 + x26;
      const double x28 = -x12 - c_2 + x23 + x27;
      const double M_x0_1 = M_idet*(-M1_2*x28 + x3*x32);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x28 - M1_2*x32);
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = x17 + x30;
      dx[5*EXO_LANES + l] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x14) + x18 + x26;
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
      const double plant_d2 = p[5*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double cos_q2 = trig[3*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + x3;
      const double plant_d1 = p[4*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l];
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_det = M1_1*x3 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double friction_fc1 = p[45*EXO_LANES + l], on = dist_on[l];
      const double x29 = 1.0/p[47*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x13 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x30 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x32 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x33 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x31 = cos_q1_m_q2*plant_l2;
      const double x36 = p[40*EXO_LANES + l] + x30*(cos_q1*plant_l1 + x31) + x32*(x13 + x33);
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
      const double x37 = -G_1 - c_1 - p[43*EXO_LANES + l]*q1dot + on*x36 - x23 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x29)
      ));
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double x34 = p[41*EXO_LANES + l] - x30*x31 - x32*x33;
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double x24 = p[23*EXO_LANES + l]*(Mc1_2*q1dot + x7*q2dot - state[5*EXO_LANES + l]);
      const double cc_2 = x11*x14;
      const double x25 = Mc1_2*x18 + x7*x19 + cc_2 - x24;
      const double x26 = x16 + x25;
      const double x27 = fmin(fmax(x26, -tau_max2), tau_max2);
      const double x28 = -x27;
      const double x35 = -x12 - c_2 - p[44*EXO_LANES + l]*q2dot + on*x34 - x28 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x29)
      ));
      const double M_x0_1 = M_idet*(-M1_2*x35 + x3*x37);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x35 - M1_2*x37);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double excess1 = x21 + x23;
      dx[4*EXO_LANES + l] = -excess1 + x17 + x20;
      const double excess2 = x26 + x28;
      dx[5*EXO_LANES + l] = -excess2 + q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x14) + x24 + x25;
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
      const double plant_d2 = p[5*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_q_R2_2 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double cos_q2 = trig[3*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_q_s2 = plant_d2*plant_m2;
      const double x0 = plant_l1*plant_q_s2;
      const double plant_q_R1_2 = cos_q2*x0 + plant_q_R2_2;
      const double M1_2 = -plant_q_R1_2;
      const double plant_d1 = p[4*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l];
      const double plant_q_R1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*plant_q_R1_2 - plant_q_R2_2;
      const double M_det = plant_q_R1_1*plant_q_R2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x9 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x11 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x12 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x10 = cos_q1_m_q2*plant_l2;
      const double x26 = on*(p[40*EXO_LANES + l] + x11*(plant_l1*sin_q1 + x12) + x9*(cos_q1*plant_l1 + x10));
      const double plant_q_A1_2 = sin_q2*x0;
      const double plant_q_w2 = q1dot - q2dot;
      const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
      const double plant_q_wsq1 = q1dot*q1dot;
      const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
      const double plant_g = p[8*EXO_LANES + l];
      const double plant_q_s1 = plant_d1*plant_m1 + plant_l1*plant_m2;
      const double plant_q_Gsum2 = plant_g*plant_q_s2*sin_q1_m_q2;
      const double plant_q_Gsum1 = plant_g*plant_q_s1*sin_q1 + plant_q_Gsum2;
      const double ctrl_g = p[17*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l], ctrl_d1 = p[13*EXO_LANES + l];
      const double ctrl_l1 = p[11*EXO_LANES + l], ctrl_m1 = p[9*EXO_LANES + l], ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_qhat_s1 = ctrl_d1*ctrl_m1 + ctrl_l1*ctrl_m2;
      const double cos_qhat2 = trig[7*EXO_LANES + l], sin_qhat2 = trig[6*EXO_LANES + l];
      const double sin_qhat1_m_qhat2 = -trig[5*EXO_LANES + l]*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_qhat_s2 = ctrl_d2*ctrl_m2;
      const double ctrl_qhat_Gsum2 = ctrl_g*ctrl_qhat_s2*sin_qhat1_m_qhat2;
      const double ctrl_qhat_Gsum1 = ctrl_g*ctrl_qhat_s1*sin_qhat1 + ctrl_qhat_Gsum2;
      const double q1d_ddot = ref[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double x14 = -what1;
      const double x15 = p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x14);
      const double x16 = -state[4*EXO_LANES + l];
      const double x17 = p[18*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x16);
      const double x18 = q1d_ddot - x15 - x17;
      const double q2d_ddot = ref[5*EXO_LANES + l], what2 = state[7*EXO_LANES + l];
      const double x1 = -what2;
      const double x19 = p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x1);
      const double x20 = -state[6*EXO_LANES + l];
      const double x21 = p[19*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x20);
      const double x22 = q2d_ddot - x19 - x21;
      const double ctrl_qhat_R2_2 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x2 = ctrl_l1*ctrl_qhat_s2;
      const double ctrl_qhat_R1_2 = cos_qhat2*x2 + ctrl_qhat_R2_2;
      const double ctrl_qhat_R1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2;
      const double ctrl_qhat_A1_2 = sin_qhat2*x2;
      const double ctrl_qhat_w2 = what1 + x1;
      const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
      const double ctrl_qhat_wsq1 = what1*what1;
      const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1;
      const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_csum2;
      const double Mc1_2 = -ctrl_qhat_R1_2;
      const double x5 = p[22*EXO_LANES + l]*(ctrl_qhat_R1_1*what1 + Mc1_2*what2 - state[8*EXO_LANES + l]);
      const double x27 = ctrl_qhat_R1_1*x18 + Mc1_2*x22 + ctrl_qhat_csum1 - x5;
      const double x28 = ctrl_qhat_Gsum1 + x27;
      const double x29 = -plant_q_Gsum1 - plant_q_csum1 + x26 + x28;
      const double x13 = on*(p[41*EXO_LANES + l] - x10*x9 - x11*x12);
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double Gc_2 = -ctrl_qhat_Gsum2;
      const double x6 = p[23*EXO_LANES + l]*(Mc1_2*what1 + ctrl_qhat_R2_2*what2 - state[9*EXO_LANES + l]);
      const double cc_2 = -ctrl_qhat_csum2;
      const double x23 = Mc1_2*x18 + ctrl_qhat_R2_2*x22 + cc_2 - x6;
      const double x24 = Gc_2 + x23;
      const double x25 = -G_2 - c_2 + x13 + x24;
      const double M_x0_1 = M_idet*(-M1_2*x25 + plant_q_R2_2*x29);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(plant_q_R1_1*x25 - M1_2*x29);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double theta1 = p[24*EXO_LANES + l];
      const double x30 = -q1 - x16;
      dx[4*EXO_LANES + l] = -2*theta1*x30 - x14;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double Mc_det = ctrl_qhat_R1_1*ctrl_qhat_R2_2 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double x7 = Mc1_2*x6 - ctrl_qhat_R2_2*x5;
      const double Mc_x0_1 = -Mc_idet*x7;
      const double Mc_x1_1 = Mc_idet*x7;
      dx[5*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + q1d_ddot - x15 - x17 - x30*theta1*theta1;
      const double theta2 = p[25*EXO_LANES + l];
      const double x31 = -q2 - x20;
      dx[6*EXO_LANES + l] = -2*theta2*x31 - x1;
      const double x8 = ctrl_qhat_R1_1*x6 - Mc1_2*x5;
      const double Mc_x0_2 = Mc_idet*x8;
      const double Mc_x1_2 = -Mc_idet*x8;
      dx[7*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + q2d_ddot - x19 - x21 - x31*theta2*theta2;
      const double x3 = ctrl_qhat_A1_2*ctrl_qhat_w2*what1;
      const double x4 = -x3;
      const double ctrl_qhat_tsum1 = -x3 - x4;
      dx[8*EXO_LANES + l] = ctrl_qhat_tsum1 + x27 + x5;
      dx[9*EXO_LANES + l] = x23 + x4 + x6;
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
      const double plant_d2 = p[5*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_q_R2_2 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double cos_q2 = trig[3*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double plant_q_s2 = plant_d2*plant_m2;
      const double x0 = plant_l1*plant_q_s2;
      const double plant_q_R1_2 = cos_q2*x0 + plant_q_R2_2;
      const double M1_2 = -plant_q_R1_2;
      const double plant_d1 = p[4*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l];
      const double plant_q_R1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*plant_q_R1_2 - plant_q_R2_2;
      const double M_det = plant_q_R1_1*plant_q_R2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double friction_fc1 = p[45*EXO_LANES + l], on = dist_on[l];
      const double x24 = 1.0/p[47*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], q1 = state[0*EXO_LANES + l];
      const double q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x25 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x27 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x28 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x26 = cos_q1_m_q2*plant_l2;
      const double x31 = p[40*EXO_LANES + l] + x25*(cos_q1*plant_l1 + x26) + x27*(plant_l1*sin_q1 + x28);
      const double plant_q_A1_2 = sin_q2*x0;
      const double plant_q_w2 = q1dot - q2dot;
      const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
      const double plant_q_wsq1 = q1dot*q1dot;
      const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
      const double plant_g = p[8*EXO_LANES + l];
      const double plant_q_s1 = plant_d1*plant_m1 + plant_l1*plant_m2;
      const double plant_q_Gsum2 = plant_g*plant_q_s2*sin_q1_m_q2;
      const double plant_q_Gsum1 = plant_g*plant_q_s1*sin_q1 + plant_q_Gsum2;
      const double tau_max1 = p[48*EXO_LANES + l], ctrl_g = p[17*EXO_LANES + l], sin_qhat1 = trig[4*EXO_LANES + l];
      const double ctrl_d1 = p[13*EXO_LANES + l], ctrl_l1 = p[11*EXO_LANES + l], ctrl_m1 = p[9*EXO_LANES + l];
      const double ctrl_m2 = p[10*EXO_LANES + l];
      const double ctrl_qhat_s1 = ctrl_d1*ctrl_m1 + ctrl_l1*ctrl_m2;
      const double cos_qhat2 = trig[7*EXO_LANES + l], sin_qhat2 = trig[6*EXO_LANES + l];
      const double sin_qhat1_m_qhat2 = -trig[5*EXO_LANES + l]*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double ctrl_d2 = p[14*EXO_LANES + l];
      const double ctrl_qhat_s2 = ctrl_d2*ctrl_m2;
      const double ctrl_qhat_Gsum2 = ctrl_g*ctrl_qhat_s2*sin_qhat1_m_qhat2;
      const double ctrl_qhat_Gsum1 = ctrl_g*ctrl_qhat_s1*sin_qhat1 + ctrl_qhat_Gsum2;
      const double q1d_ddot = ref[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double x6 = -what1;
      const double x7 = p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x6);
      const double x8 = -state[4*EXO_LANES + l];
      const double x9 = p[18*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x8);
      const double x10 = q1d_ddot - x7 - x9;
      const double q2d_ddot = ref[5*EXO_LANES + l], what2 = state[7*EXO_LANES + l];
      const double x1 = -what2;
      const double x11 = p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x1);
      const double x12 = -state[6*EXO_LANES + l];
      const double x13 = p[19*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x12);
      const double x14 = q2d_ddot - x11 - x13;
      const double ctrl_qhat_R2_2 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double x2 = ctrl_l1*ctrl_qhat_s2;
      const double ctrl_qhat_R1_2 = cos_qhat2*x2 + ctrl_qhat_R2_2;
      const double ctrl_qhat_R1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2;
      const double ctrl_qhat_A1_2 = sin_qhat2*x2;
      const double ctrl_qhat_w2 = what1 + x1;
      const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
      const double ctrl_qhat_wsq1 = what1*what1;
      const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1;
      const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_csum2;
      const double Mc1_2 = -ctrl_qhat_R1_2;
      const double x5 = p[22*EXO_LANES + l]*(ctrl_qhat_R1_1*what1 + Mc1_2*what2 - state[8*EXO_LANES + l]);
      const double x15 = ctrl_qhat_R1_1*x10 + Mc1_2*x14 + ctrl_qhat_csum1 - x5;
      const double x16 = ctrl_qhat_Gsum1 + x15;
      const double x17 = fmin(fmax(x16, -tau_max1), tau_max1);
      const double x18 = -x17;
      const double x32 = -plant_q_Gsum1 - plant_q_csum1 - p[43*EXO_LANES + l]*q1dot + on*x31 - x18 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x24)
      ));
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double x29 = p[41*EXO_LANES + l] - x25*x26 - x27*x28;
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double tau_max2 = p[49*EXO_LANES + l];
      const double Gc_2 = -ctrl_qhat_Gsum2;
      const double x19 = p[23*EXO_LANES + l]*(Mc1_2*what1 + ctrl_qhat_R2_2*what2 - state[9*EXO_LANES + l]);
      const double cc_2 = -ctrl_qhat_csum2;
      const double x20 = Mc1_2*x10 + ctrl_qhat_R2_2*x14 + cc_2 - x19;
      const double x21 = Gc_2 + x20;
      const double x22 = fmin(fmax(x21, -tau_max2), tau_max2);
      const double x23 = -x22;
      const double x30 = -G_2 - c_2 - p[44*EXO_LANES + l]*q2dot + on*x29 - x23 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x24)
      ));
      const double M_x0_1 = M_idet*(-M1_2*x30 + plant_q_R2_2*x32);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(plant_q_R1_1*x30 - M1_2*x32);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double theta1 = p[24*EXO_LANES + l];
      const double x35 = -q1 - x8;
      dx[4*EXO_LANES + l] = -2*theta1*x35 - x6;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double Mc_det = ctrl_qhat_R1_1*ctrl_qhat_R2_2 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double Mc_x0_1 = Mc_idet*(-Mc1_2*x19 + ctrl_qhat_R2_2*x5);
      const double excess1 = x16 + x18;
      const double x34 = -excess1 - x5;
      const double excess2 = x21 + x23;
      const double x33 = -excess2 - x19;
      const double Mc_x1_1 = Mc_idet*(-Mc1_2*x33 + ctrl_qhat_R2_2*x34);
      dx[5*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + q1d_ddot - x35*theta1*theta1 - x7 - x9;
      const double theta2 = p[25*EXO_LANES + l];
      const double x36 = -q2 - x12;
      dx[6*EXO_LANES + l] = -2*theta2*x36 - x1;
      const double Mc_x0_2 = Mc_idet*(ctrl_qhat_R1_1*x19 - Mc1_2*x5);
      const double Mc_x1_2 = Mc_idet*(ctrl_qhat_R1_1*x33 - Mc1_2*x34);
      dx[7*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + q2d_ddot - x11 - x13 - x36*theta2*theta2;
      const double x3 = ctrl_qhat_A1_2*ctrl_qhat_w2*what1;
      const double x4 = -x3;
      const double ctrl_qhat_tsum1 = -x3 - x4;
      dx[8*EXO_LANES + l] = ctrl_qhat_tsum1 - excess1 + x15 + x5;
      dx[9*EXO_LANES + l] = -excess2 + x19 + x20 + x4;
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
      const double plant_d2 = p[5*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double cos_q2 = trig[3*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + x3;
      const double plant_d1 = p[4*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l];
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_det = M1_1*x3 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double x10 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x18 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x20 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x21 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x19 = cos_q1_m_q2*plant_l2;
      const double x36 = on*(p[40*EXO_LANES + l] + x18*(cos_q1*plant_l1 + x19) + x20*(x10 + x21));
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
      const double x23 = -what1;
      const double x24 = p[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x23);
      const double x25 = -state[4*EXO_LANES + l];
      const double x26 = p[18*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x25);
      const double x27 = q1d_ddot - x24 - x26;
      const double q2d_ddot = ref[5*EXO_LANES + l], what2 = state[7*EXO_LANES + l];
      const double x28 = -what2;
      const double x29 = p[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x28);
      const double x30 = -state[6*EXO_LANES + l];
      const double x31 = p[19*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x30);
      const double x32 = q2d_ddot - x29 - x31;
      const double x5 = ctrl_d2*x4;
      const double x6 = cos_qhat2*x5;
      const double x7 = p[16*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2);
      const double Mc1_1 = p[15*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x6 + x7;
      const double Mc1_2 = x6 + x7;
      const double x14 = p[22*EXO_LANES + l]*(Mc1_1*what1 + Mc1_2*what2 - state[8*EXO_LANES + l]);
      const double x11 = sin_qhat2*x5;
      const double cc_1 = ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
      const double x37 = Mc1_1*x27 + Mc1_2*x32 + cc_1 - x14;
      const double x38 = Gc_1 + x37;
      const double x39 = -G_1 - c_1 + x36 + x38;
      const double x22 = on*(p[41*EXO_LANES + l] - x18*x19 - x20*x21);
      const double c_2 = x8*(q1dot*q1dot);
      const double x15 = p[23*EXO_LANES + l]*(Mc1_2*what1 + x7*what2 - state[9*EXO_LANES + l]);
      const double cc_2 = x11*(what1*what1);
      const double x33 = Mc1_2*x27 + x7*x32 + cc_2 - x15;
      const double x34 = x13 + x33;
      const double x35 = -x9 - c_2 + x22 + x34;
      const double M_x0_1 = M_idet*(-M1_2*x35 + x3*x39);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x35 - M1_2*x39);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double theta1 = p[24*EXO_LANES + l];
      const double x40 = -q1 - x25;
      dx[4*EXO_LANES + l] = -2*theta1*x40 - x23;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double Mc_det = Mc1_1*x7 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double x16 = Mc1_2*x15 - x7*x14;
      const double Mc_x0_1 = -Mc_idet*x16;
      const double Mc_x1_1 = Mc_idet*x16;
      dx[5*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + q1d_ddot - x24 - x26 - x40*theta1*theta1;
      const double theta2 = p[25*EXO_LANES + l];
      const double x41 = -q2 - x30;
      dx[6*EXO_LANES + l] = -2*theta2*x41 - x28;
      const double x17 = Mc1_1*x15 - Mc1_2*x14;
      const double Mc_x0_2 = Mc_idet*x17;
      const double Mc_x1_2 = -Mc_idet*x17;
      dx[7*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + q2d_ddot - x29 - x31 - x41*theta2*theta2;
      dx[8*EXO_LANES + l] = x14 + x37;
      dx[9*EXO_LANES + l] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x11) + x15 + x33;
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
      const double plant_d2 = p[5*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double x3 = p[7*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2);
      const double cos_q2 = trig[3*EXO_LANES + l], plant_l1 = p[2*EXO_LANES + l];
      const double x0 = plant_d2*plant_m2;
      const double x1 = plant_l1*x0;
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + x3;
      const double plant_d1 = p[4*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l];
      const double M1_1 = p[6*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
      const double M_det = M1_1*x3 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double friction_fc1 = p[45*EXO_LANES + l], on = dist_on[l];
      const double x34 = 1.0/p[47*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x10 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x35 = p[32*EXO_LANES + l]*(q1 - q1dot*p[36*EXO_LANES + l]) + p[34*EXO_LANES + l]*(q2 - q2dot*p[38*EXO_LANES + l]);
      const double x37 = p[33*EXO_LANES + l]*(q1 - q1dot*p[37*EXO_LANES + l]) + p[35*EXO_LANES + l]*(q2 - q2dot*p[39*EXO_LANES + l]);
      const double plant_l2 = p[3*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x38 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x36 = cos_q1_m_q2*plant_l2;
      const double x41 = p[40*EXO_LANES + l] + x35*(cos_q1*plant_l1 + x36) + x37*(x10 + x38);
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
      const double x42 = -G_1 - c_1 - p[43*EXO_LANES + l]*q1dot + on*x41 - x28 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x34)
      ));
      const double friction_fc2 = p[46*EXO_LANES + l];
      const double x39 = p[41*EXO_LANES + l] - x35*x36 - x37*x38;
      const double c_2 = x8*(q1dot*q1dot);
      const double tau_max2 = p[49*EXO_LANES + l];
      const double x29 = p[23*EXO_LANES + l]*(Mc1_2*what1 + x7*what2 - state[9*EXO_LANES + l]);
      const double cc_2 = x11*(what1*what1);
      const double x30 = Mc1_2*x19 + x7*x24 + cc_2 - x29;
      const double x31 = x13 + x30;
      const double x32 = fmin(fmax(x31, -tau_max2), tau_max2);
      const double x33 = -x32;
      const double x40 = -x9 - c_2 - p[44*EXO_LANES + l]*q2dot + on*x39 - x33 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x34)
      ));
      const double M_x0_1 = M_idet*(-M1_2*x40 + x3*x42);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x40 - M1_2*x42);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double theta1 = p[24*EXO_LANES + l];
      const double x45 = -q1 - x17;
      dx[4*EXO_LANES + l] = -2*theta1*x45 - x15;
      const double hgo_uses_tauhat = p[50*EXO_LANES + l];
      const double Mc_det = Mc1_1*x7 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double Mc_x0_1 = Mc_idet*(-Mc1_2*x29 + x7*x14);
      const double excess1 = x26 + x28;
      const double x44 = -excess1 - x14;
      const double excess2 = x31 + x33;
      const double x43 = -excess2 - x29;
      const double Mc_x1_1 = Mc_idet*(-Mc1_2*x43 + x7*x44);
      dx[5*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + q1d_ddot - x16 - x18 - x45*theta1*theta1;
      const double theta2 = p[25*EXO_LANES + l];
      const double x46 = -q2 - x22;
      dx[6*EXO_LANES + l] = -2*theta2*x46 - x20;
      const double Mc_x0_2 = Mc_idet*(Mc1_1*x29 - Mc1_2*x14);
      const double Mc_x1_2 = Mc_idet*(Mc1_1*x43 - Mc1_2*x44);
      dx[7*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + q2d_ddot - x21 - x23 - x46*theta2*theta2;
      dx[8*EXO_LANES + l] = -excess1 + x14 + x25;
      dx[9*EXO_LANES + l] = -excess2 + what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x11) + x29 + x30;
   }
}
