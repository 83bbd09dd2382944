/* Model exo2 (hip and knee, the paper's leg (Table 1)) of exo2.toml: closed loops, structure of arrays (batches).
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#include <math.h>

#include "exo2_lanes.h"
#include "exo_series.h"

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
void exo2_lanes_nominal_lagrangian(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      double sin_q1, cos_q1;
      const double carry_0 = state[0*EXO_LANES + l] - x_from[0*EXO_LANES + l];
      exo_carry(carry_0, sc_from[0*EXO_LANES + l], sc_from[1*EXO_LANES + l], &sin_q1, &cos_q1);
      double sin_q2, cos_q2;
      const double carry_1 = state[2*EXO_LANES + l] - x_from[2*EXO_LANES + l];
      exo_carry(carry_1, sc_from[2*EXO_LANES + l], sc_from[3*EXO_LANES + l], &sin_q2, &cos_q2);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M2_2 = pc[32*EXO_LANES + l], par5 = pc[20*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*par5 + pc[21*EXO_LANES + l] + sin_q2*pc[18*EXO_LANES + l];
      const double M1_2 = -plant_q_R1_2;
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[34*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[36*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x5 = pc[5*EXO_LANES + l]*q1_del1 + pc[8*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[35*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[37*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x7 = pc[6*EXO_LANES + l]*q1_del2 + pc[9*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x8 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x6 = cos_q1_m_q2*plant_l2;
      const double x14 = on*(pc[4*EXO_LANES + l] + x5*(cos_q1*plant_l1 + x6) + x7*(plant_l1*sin_q1 + x8));
      const double plant_q_A1_2 = cos_q2*pc[19*EXO_LANES + l] + par5*sin_q2;
      const double q2dot = state[3*EXO_LANES + l];
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double x3 = q1dot*q1dot;
      const double plant_q_csum2 = -plant_q_A1_2*x3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
      const double plant_g = pc[2*EXO_LANES + l];
      const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[17*EXO_LANES + l] + pc[15*EXO_LANES + l]*sin_q1_m_q2);
      const double plant_q_Gsum1 = plant_g*(cos_q1*pc[16*EXO_LANES + l] + pc[14*EXO_LANES + l]*sin_q1) + plant_q_Gsum2;
      const double x10 = pc[10*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) + pc[11*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x11 = pc[12*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x0) + pc[13*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double par8 = pc[29*EXO_LANES + l];
      const double ctrl_q_R1_2 = cos_q2*par8 + pc[30*EXO_LANES + l] + sin_q2*pc[27*EXO_LANES + l];
      const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 + pc[31*EXO_LANES + l];
      const double ctrl_q_A1_2 = cos_q2*pc[28*EXO_LANES + l] + par8*sin_q2;
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
      const double ctrl_g = pc[3*EXO_LANES + l];
      const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[26*EXO_LANES + l] + pc[24*EXO_LANES + l]*sin_q1_m_q2);
      const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[25*EXO_LANES + l] + pc[23*EXO_LANES + l]*sin_q1) + ctrl_q_Gsum2;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x15 = ctrl_q_Gsum1 + ctrl_q_R1_1*x10 + Mc1_2*x11 + ctrl_q_csum1;
      const double x16 = -plant_q_Gsum1 - plant_q_csum1 + x14 + x15;
      const double x9 = on*(pc[7*EXO_LANES + l] - x5*x6 - x7*x8);
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double cc_2 = -ctrl_q_csum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double x12 = Gc_2 + Mc1_2*x10 + pc[33*EXO_LANES + l]*x11 + cc_2;
      const double x13 = -G_2 - c_2 + x12 + x9;
      const double plant_q_R1_1 = pc[22*EXO_LANES + l] + 2*plant_q_R1_2;
      const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x13 + M2_2*x16);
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
void exo2_lanes_nominal_lagrangian_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      double sin_q1, cos_q1;
      const double carry_0 = state[0*EXO_LANES + l] - x_from[0*EXO_LANES + l];
      exo_carry(carry_0, sc_from[0*EXO_LANES + l], sc_from[1*EXO_LANES + l], &sin_q1, &cos_q1);
      double sin_q2, cos_q2;
      const double carry_1 = state[2*EXO_LANES + l] - x_from[2*EXO_LANES + l];
      exo_carry(carry_1, sc_from[2*EXO_LANES + l], sc_from[3*EXO_LANES + l], &sin_q2, &cos_q2);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M2_2 = pc[37*EXO_LANES + l], par5 = pc[25*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*par5 + pc[26*EXO_LANES + l] + sin_q2*pc[23*EXO_LANES + l];
      const double M1_2 = -plant_q_R1_2;
      const double friction_fc1 = pc[5*EXO_LANES + l], x5 = pc[14*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[43*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[45*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x6 = pc[7*EXO_LANES + l]*q1_del1 + pc[12*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[44*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[46*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x8 = pc[8*EXO_LANES + l]*q1_del2 + pc[13*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x9 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x7 = cos_q1_m_q2*plant_l2;
      const double x15 = pc[4*EXO_LANES + l] + x6*(cos_q1*plant_l1 + x7) + x8*(plant_l1*sin_q1 + x9);
      const double plant_q_A1_2 = cos_q2*pc[24*EXO_LANES + l] + par5*sin_q2;
      const double q2dot = state[3*EXO_LANES + l];
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double x3 = q1dot*q1dot;
      const double plant_q_csum2 = -plant_q_A1_2*x3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
      const double plant_g = pc[2*EXO_LANES + l];
      const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[22*EXO_LANES + l] + pc[20*EXO_LANES + l]*sin_q1_m_q2);
      const double plant_q_Gsum1 = plant_g*(cos_q1*pc[21*EXO_LANES + l] + pc[19*EXO_LANES + l]*sin_q1) + plant_q_Gsum2;
      const double x11 = pc[15*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) + pc[16*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x12 = pc[17*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x0) + pc[18*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double par8 = pc[34*EXO_LANES + l];
      const double ctrl_q_R1_2 = cos_q2*par8 + pc[35*EXO_LANES + l] + sin_q2*pc[32*EXO_LANES + l];
      const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 + pc[36*EXO_LANES + l];
      const double ctrl_q_A1_2 = cos_q2*pc[33*EXO_LANES + l] + par8*sin_q2;
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
      const double ctrl_g = pc[3*EXO_LANES + l];
      const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[31*EXO_LANES + l] + pc[29*EXO_LANES + l]*sin_q1_m_q2);
      const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[30*EXO_LANES + l] + pc[28*EXO_LANES + l]*sin_q1) + ctrl_q_Gsum2;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x16 = fmin(fmax(ctrl_q_Gsum1 + ctrl_q_R1_1*x11 + Mc1_2*x12 + ctrl_q_csum1, pc[39*EXO_LANES + l]), pc[6*EXO_LANES + l]);
      const double x17 = -plant_q_Gsum1 - plant_q_csum1 + on*x15 + pc[40*EXO_LANES + l]*q1dot + x16 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x5)
      ));
      const double friction_fc2 = pc[10*EXO_LANES + l];
      const double x10 = pc[9*EXO_LANES + l] - x6*x7 - x8*x9;
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double cc_2 = -ctrl_q_csum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double x13 = fmin(fmax(Gc_2 + Mc1_2*x11 + pc[38*EXO_LANES + l]*x12 + cc_2, pc[41*EXO_LANES + l]), pc[11*EXO_LANES + l]);
      const double x14 = -G_2 - c_2 + on*x10 + pc[42*EXO_LANES + l]*q2dot + x13 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x5)
      ));
      const double plant_q_R1_1 = pc[27*EXO_LANES + l] + 2*plant_q_R1_2;
      const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x14 + M2_2*x17);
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
void exo2_lanes_nominal_paper(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      double sin_q1, cos_q1;
      const double carry_0 = state[0*EXO_LANES + l] - x_from[0*EXO_LANES + l];
      exo_carry(carry_0, sc_from[0*EXO_LANES + l], sc_from[1*EXO_LANES + l], &sin_q1, &cos_q1);
      double sin_q2, cos_q2;
      const double carry_1 = state[2*EXO_LANES + l] - x_from[2*EXO_LANES + l];
      exo_carry(carry_1, sc_from[2*EXO_LANES + l], sc_from[3*EXO_LANES + l], &sin_q2, &cos_q2);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M2_2 = pc[23*EXO_LANES + l], x1 = pc[9*EXO_LANES + l];
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + pc[10*EXO_LANES + l];
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double x17 = plant_l1*sin_q1;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[33*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[35*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x23 = pc[4*EXO_LANES + l]*q1_del1 + pc[7*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[34*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[36*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x25 = pc[5*EXO_LANES + l]*q1_del2 + pc[8*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x26 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x24 = cos_q1_m_q2*plant_l2;
      const double x32 = on*(pc[3*EXO_LANES + l] + x23*(cos_q1*plant_l1 + x24) + x25*(x17 + x26));
      const double par8 = pc[26*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x8 = q2dot*q2dot;
      const double x9 = sin_q2*x1;
      const double x11 = 2*q1dot*q2dot;
      const double x12 = cos_q2*x11;
      const double x13 = cos_q2*x8;
      const double c_1 = par8*x13 + pc[13*EXO_LANES + l]*x12 - x11*x9 + x8*x9;
      const double x16 = pc[20*EXO_LANES + l]*sin_q1_m_q2;
      const double G_1 = pc[28*EXO_LANES + l]*x17 + pc[29*EXO_LANES + l]*sin_q1 + x16;
      const double x28 = pc[16*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) + pc[17*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x29 = pc[18*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) + pc[19*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double x5 = pc[11*EXO_LANES + l];
      const double x6 = cos_q2*x5;
      const double Mc1_1 = pc[24*EXO_LANES + l] + 2*x6;
      const double Mc1_2 = x6 + pc[12*EXO_LANES + l];
      const double par12 = pc[30*EXO_LANES + l];
      const double x18 = sin_q2*x5;
      const double cc_1 = par12*x13 - x11*x18 + x12*pc[15*EXO_LANES + l] + x18*x8;
      const double x21 = pc[2*EXO_LANES + l]*sin_q1;
      const double x22 = pc[21*EXO_LANES + l]*sin_q1_m_q2;
      const double Gc_1 = pc[32*EXO_LANES + l]*x21 + pc[14*EXO_LANES + l]*x21 + x22;
      const double x33 = Gc_1 + Mc1_1*x28 + Mc1_2*x29 + cc_1;
      const double x34 = -G_1 - c_1 + x32 + x33;
      const double x27 = on*(pc[6*EXO_LANES + l] - x23*x24 - x25*x26);
      const double x14 = q1dot*q1dot;
      const double x15 = cos_q2*x14;
      const double c_2 = par8*x15 + pc[27*EXO_LANES + l]*sin_q2*x14;
      const double cc_2 = par12*x15 + pc[31*EXO_LANES + l]*sin_q2*x14;
      const double x30 = x22 + Mc1_2*x28 + pc[25*EXO_LANES + l]*x29 + cc_2;
      const double x31 = -x16 - c_2 + x27 + x30;
      const double M1_1 = pc[22*EXO_LANES + l] + 2*x2;
      const double M_det = M1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x31 + M2_2*x34);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x31 - M1_2*x34);
      dx[3*EXO_LANES + l] = M_x0_2;
   }
}


/* closed loop, with plant friction and actuator limit, section 6.1: flatness law (18-19) without DO
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 */
void exo2_lanes_nominal_paper_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      double sin_q1, cos_q1;
      const double carry_0 = state[0*EXO_LANES + l] - x_from[0*EXO_LANES + l];
      exo_carry(carry_0, sc_from[0*EXO_LANES + l], sc_from[1*EXO_LANES + l], &sin_q1, &cos_q1);
      double sin_q2, cos_q2;
      const double carry_1 = state[2*EXO_LANES + l] - x_from[2*EXO_LANES + l];
      exo_carry(carry_1, sc_from[2*EXO_LANES + l], sc_from[3*EXO_LANES + l], &sin_q2, &cos_q2);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M2_2 = pc[28*EXO_LANES + l], x1 = pc[13*EXO_LANES + l];
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + pc[14*EXO_LANES + l];
      const double friction_fc1 = pc[4*EXO_LANES + l], x23 = pc[20*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double x17 = plant_l1*sin_q1;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[42*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[44*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x24 = pc[6*EXO_LANES + l]*q1_del1 + pc[11*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[43*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[45*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x26 = pc[7*EXO_LANES + l]*q1_del2 + pc[12*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x27 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x25 = cos_q1_m_q2*plant_l2;
      const double x33 = pc[3*EXO_LANES + l] + x24*(cos_q1*plant_l1 + x25) + x26*(x17 + x27);
      const double par8 = pc[31*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x8 = q2dot*q2dot;
      const double x9 = sin_q2*x1;
      const double x11 = 2*q1dot*q2dot;
      const double x12 = cos_q2*x11;
      const double x13 = cos_q2*x8;
      const double c_1 = par8*x13 + pc[17*EXO_LANES + l]*x12 - x11*x9 + x8*x9;
      const double x16 = pc[25*EXO_LANES + l]*sin_q1_m_q2;
      const double G_1 = pc[33*EXO_LANES + l]*x17 + pc[34*EXO_LANES + l]*sin_q1 + x16;
      const double x29 = pc[21*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) + pc[22*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x30 = pc[23*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) + pc[24*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double x5 = pc[15*EXO_LANES + l];
      const double x6 = cos_q2*x5;
      const double Mc1_1 = pc[29*EXO_LANES + l] + 2*x6;
      const double Mc1_2 = x6 + pc[16*EXO_LANES + l];
      const double par12 = pc[35*EXO_LANES + l];
      const double x18 = sin_q2*x5;
      const double cc_1 = par12*x13 - x11*x18 + x12*pc[19*EXO_LANES + l] + x18*x8;
      const double x21 = pc[2*EXO_LANES + l]*sin_q1;
      const double x22 = pc[26*EXO_LANES + l]*sin_q1_m_q2;
      const double Gc_1 = pc[37*EXO_LANES + l]*x21 + pc[18*EXO_LANES + l]*x21 + x22;
      const double x34 = fmin(fmax(Gc_1 + Mc1_1*x29 + Mc1_2*x30 + cc_1, pc[38*EXO_LANES + l]), pc[5*EXO_LANES + l]);
      const double x35 = -G_1 - c_1 + on*x33 + pc[39*EXO_LANES + l]*q1dot + x34 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x23)
      ));
      const double friction_fc2 = pc[9*EXO_LANES + l];
      const double x28 = pc[8*EXO_LANES + l] - x24*x25 - x26*x27;
      const double x14 = q1dot*q1dot;
      const double x15 = cos_q2*x14;
      const double c_2 = par8*x15 + pc[32*EXO_LANES + l]*sin_q2*x14;
      const double cc_2 = par12*x15 + pc[36*EXO_LANES + l]*sin_q2*x14;
      const double x31 = fmin(fmax(x22 + Mc1_2*x29 + pc[30*EXO_LANES + l]*x30 + cc_2, pc[40*EXO_LANES + l]), pc[10*EXO_LANES + l]);
      const double x32 = -x16 - c_2 + on*x28 + pc[41*EXO_LANES + l]*q2dot + x31 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x23)
      ));
      const double M1_1 = pc[27*EXO_LANES + l] + 2*x2;
      const double M_det = M1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x32 + M2_2*x35);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x32 - M1_2*x35);
      dx[3*EXO_LANES + l] = M_x0_2;
   }
}


/* closed loop, section 6.2: flatness law with DO (12), full state
 *   in[6]: q1, q1dot, q2, q2dot, z1, z2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 */
void exo2_lanes_do_full_state_lagrangian(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      double sin_q1, cos_q1;
      const double carry_0 = state[0*EXO_LANES + l] - x_from[0*EXO_LANES + l];
      exo_carry(carry_0, sc_from[0*EXO_LANES + l], sc_from[1*EXO_LANES + l], &sin_q1, &cos_q1);
      double sin_q2, cos_q2;
      const double carry_1 = state[2*EXO_LANES + l] - x_from[2*EXO_LANES + l];
      exo_carry(carry_1, sc_from[2*EXO_LANES + l], sc_from[3*EXO_LANES + l], &sin_q2, &cos_q2);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M2_2 = pc[34*EXO_LANES + l], par5 = pc[22*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*par5 + pc[23*EXO_LANES + l] + sin_q2*pc[20*EXO_LANES + l];
      const double M1_2 = -plant_q_R1_2;
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[38*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[40*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x5 = pc[6*EXO_LANES + l]*q1_del1 + pc[10*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[39*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[41*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x7 = pc[7*EXO_LANES + l]*q1_del2 + pc[11*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x8 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x6 = cos_q1_m_q2*plant_l2;
      const double x16 = on*(pc[5*EXO_LANES + l] + x5*(cos_q1*plant_l1 + x6) + x7*(plant_l1*sin_q1 + x8));
      const double plant_q_A1_2 = cos_q2*pc[21*EXO_LANES + l] + par5*sin_q2;
      const double q2dot = state[3*EXO_LANES + l];
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double x3 = q1dot*q1dot;
      const double plant_q_csum2 = -plant_q_A1_2*x3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
      const double plant_g = pc[2*EXO_LANES + l];
      const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[19*EXO_LANES + l] + pc[17*EXO_LANES + l]*sin_q1_m_q2);
      const double plant_q_Gsum1 = plant_g*(cos_q1*pc[18*EXO_LANES + l] + pc[16*EXO_LANES + l]*sin_q1) + plant_q_Gsum2;
      const double x10 = pc[4*EXO_LANES + l]*q1dot + state[4*EXO_LANES + l];
      const double x11 = pc[12*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) + pc[13*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l] - x10;
      const double x12 = pc[8*EXO_LANES + l]*q2dot + state[5*EXO_LANES + l];
      const double x13 = pc[14*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x0) + pc[15*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l] - x12;
      const double par8 = pc[31*EXO_LANES + l];
      const double ctrl_q_R1_2 = cos_q2*par8 + pc[32*EXO_LANES + l] + sin_q2*pc[29*EXO_LANES + l];
      const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 + pc[33*EXO_LANES + l];
      const double ctrl_q_A1_2 = cos_q2*pc[30*EXO_LANES + l] + par8*sin_q2;
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
      const double ctrl_g = pc[3*EXO_LANES + l];
      const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[28*EXO_LANES + l] + pc[26*EXO_LANES + l]*sin_q1_m_q2);
      const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[27*EXO_LANES + l] + pc[25*EXO_LANES + l]*sin_q1) + ctrl_q_Gsum2;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x17 = ctrl_q_Gsum1 + ctrl_q_R1_1*x11 + Mc1_2*x13 + ctrl_q_csum1;
      const double x18 = -plant_q_Gsum1 - plant_q_csum1 + x16 + x17;
      const double x9 = on*(pc[9*EXO_LANES + l] - x5*x6 - x7*x8);
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double cc_2 = -ctrl_q_csum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double x14 = Gc_2 + Mc1_2*x11 + pc[35*EXO_LANES + l]*x13 + cc_2;
      const double x15 = -G_2 - c_2 + x14 + x9;
      const double plant_q_R1_1 = pc[24*EXO_LANES + l] + 2*plant_q_R1_2;
      const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x15 + M2_2*x18);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(plant_q_R1_1*x15 - M1_2*x18);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double par10 = pc[36*EXO_LANES + l];
      dx[4*EXO_LANES + l] = par10*x10 + par10*x11;
      const double par11 = pc[37*EXO_LANES + l];
      dx[5*EXO_LANES + l] = par11*x12 + par11*x13;
   }
}


/* closed loop, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   in[6]: q1, q1dot, q2, q2dot, z1, z2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 */
void exo2_lanes_do_full_state_lagrangian_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      double sin_q1, cos_q1;
      const double carry_0 = state[0*EXO_LANES + l] - x_from[0*EXO_LANES + l];
      exo_carry(carry_0, sc_from[0*EXO_LANES + l], sc_from[1*EXO_LANES + l], &sin_q1, &cos_q1);
      double sin_q2, cos_q2;
      const double carry_1 = state[2*EXO_LANES + l] - x_from[2*EXO_LANES + l];
      exo_carry(carry_1, sc_from[2*EXO_LANES + l], sc_from[3*EXO_LANES + l], &sin_q2, &cos_q2);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M2_2 = pc[39*EXO_LANES + l], par1 = pc[27*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*par1 + pc[28*EXO_LANES + l] + sin_q2*pc[25*EXO_LANES + l];
      const double M1_2 = -plant_q_R1_2;
      const double friction_fc1 = pc[8*EXO_LANES + l], x17 = pc[20*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[48*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[50*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x18 = pc[10*EXO_LANES + l]*q1_del1 + pc[18*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[49*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[51*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x20 = pc[11*EXO_LANES + l]*q1_del2 + pc[19*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x21 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x19 = cos_q1_m_q2*plant_l2;
      const double x24 = pc[7*EXO_LANES + l] + x18*(cos_q1*plant_l1 + x19) + x20*(plant_l1*sin_q1 + x21);
      const double plant_q_A1_2 = cos_q2*pc[26*EXO_LANES + l] + par1*sin_q2;
      const double q2dot = state[3*EXO_LANES + l];
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double x3 = q1dot*q1dot;
      const double plant_q_csum2 = -plant_q_A1_2*x3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
      const double plant_g = pc[2*EXO_LANES + l];
      const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[24*EXO_LANES + l] + pc[22*EXO_LANES + l]*sin_q1_m_q2);
      const double plant_q_Gsum1 = plant_g*(cos_q1*pc[23*EXO_LANES + l] + pc[21*EXO_LANES + l]*sin_q1) + plant_q_Gsum2;
      const double x5 = pc[6*EXO_LANES + l]*q1dot + state[4*EXO_LANES + l];
      const double x6 = pc[5*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) + pc[4*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) - ref[4*EXO_LANES + l] + x5;
      const double x7 = -x6;
      const double x8 = pc[14*EXO_LANES + l]*q2dot + state[5*EXO_LANES + l];
      const double x9 = pc[13*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x0) + pc[12*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) - ref[5*EXO_LANES + l] + x8;
      const double x10 = -x9;
      const double par4 = pc[36*EXO_LANES + l];
      const double ctrl_q_R1_2 = cos_q2*par4 + pc[37*EXO_LANES + l] + sin_q2*pc[34*EXO_LANES + l];
      const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 + pc[38*EXO_LANES + l];
      const double ctrl_q_A1_2 = cos_q2*pc[35*EXO_LANES + l] + par4*sin_q2;
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
      const double ctrl_g = pc[3*EXO_LANES + l];
      const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[33*EXO_LANES + l] + pc[31*EXO_LANES + l]*sin_q1_m_q2);
      const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[32*EXO_LANES + l] + pc[30*EXO_LANES + l]*sin_q1) + ctrl_q_Gsum2;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x11 = ctrl_q_Gsum1 + ctrl_q_R1_1*x7 + Mc1_2*x10 + ctrl_q_csum1;
      const double x12 = fmin(fmax(x11, pc[41*EXO_LANES + l]), pc[9*EXO_LANES + l]);
      const double x13 = -x12;
      const double x25 = -plant_q_Gsum1 - plant_q_csum1 + on*x24 + pc[42*EXO_LANES + l]*q1dot - x13 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x17)
      ));
      const double friction_fc2 = pc[16*EXO_LANES + l];
      const double x22 = pc[15*EXO_LANES + l] - x18*x19 - x20*x21;
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double Mc2_2 = pc[40*EXO_LANES + l];
      const double cc_2 = -ctrl_q_csum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double x14 = Gc_2 + Mc1_2*x7 + Mc2_2*x10 + cc_2;
      const double x15 = fmin(fmax(x14, pc[43*EXO_LANES + l]), pc[17*EXO_LANES + l]);
      const double x16 = -x15;
      const double x23 = -G_2 - c_2 + on*x22 + pc[44*EXO_LANES + l]*q2dot - x16 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x17)
      ));
      const double plant_q_R1_1 = pc[29*EXO_LANES + l] + 2*plant_q_R1_2;
      const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x23 + M2_2*x25);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(plant_q_R1_1*x23 - M1_2*x25);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double par11 = pc[46*EXO_LANES + l];
      const double excess1 = x11 + x13;
      const double excess2 = x14 + x16;
      const double Mc_det = ctrl_q_R1_1*Mc2_2 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double Mc_x0_1 = Mc_idet*(Mc1_2*excess2 + excess1*pc[45*EXO_LANES + l]);
      dx[4*EXO_LANES + l] = par11*x5 + par11*(Mc_x0_1 - x6);
      const double par12 = pc[47*EXO_LANES + l];
      const double Mc_x0_2 = Mc_idet*(-ctrl_q_R1_1*excess2 + Mc1_2*excess1);
      dx[5*EXO_LANES + l] = par12*x8 + par12*(Mc_x0_2 - x9);
   }
}


/* closed loop, section 6.2: flatness law with DO (12), full state
 *   in[6]: q1, q1dot, q2, q2dot, z1, z2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 */
void exo2_lanes_do_full_state_paper(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      double sin_q1, cos_q1;
      const double carry_0 = state[0*EXO_LANES + l] - x_from[0*EXO_LANES + l];
      exo_carry(carry_0, sc_from[0*EXO_LANES + l], sc_from[1*EXO_LANES + l], &sin_q1, &cos_q1);
      double sin_q2, cos_q2;
      const double carry_1 = state[2*EXO_LANES + l] - x_from[2*EXO_LANES + l];
      exo_carry(carry_1, sc_from[2*EXO_LANES + l], sc_from[3*EXO_LANES + l], &sin_q2, &cos_q2);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M2_2 = pc[25*EXO_LANES + l], x1 = pc[11*EXO_LANES + l];
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + pc[12*EXO_LANES + l];
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double x17 = plant_l1*sin_q1;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[37*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[39*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x23 = pc[5*EXO_LANES + l]*q1_del1 + pc[9*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[38*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[40*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x25 = pc[6*EXO_LANES + l]*q1_del2 + pc[10*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x26 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x24 = cos_q1_m_q2*plant_l2;
      const double x34 = on*(pc[4*EXO_LANES + l] + x23*(cos_q1*plant_l1 + x24) + x25*(x17 + x26));
      const double par8 = pc[28*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x8 = q2dot*q2dot;
      const double x9 = sin_q2*x1;
      const double x11 = 2*q1dot*q2dot;
      const double x12 = cos_q2*x11;
      const double x13 = cos_q2*x8;
      const double c_1 = par8*x13 + pc[15*EXO_LANES + l]*x12 - x11*x9 + x8*x9;
      const double x16 = pc[22*EXO_LANES + l]*sin_q1_m_q2;
      const double G_1 = pc[30*EXO_LANES + l]*x17 + pc[31*EXO_LANES + l]*sin_q1 + x16;
      const double x28 = pc[3*EXO_LANES + l]*q1dot + state[4*EXO_LANES + l];
      const double x29 = pc[18*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) + pc[19*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l] - x28;
      const double x30 = pc[7*EXO_LANES + l]*q2dot + state[5*EXO_LANES + l];
      const double x31 = pc[20*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) + pc[21*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l] - x30;
      const double x5 = pc[13*EXO_LANES + l];
      const double x6 = cos_q2*x5;
      const double Mc1_1 = pc[26*EXO_LANES + l] + 2*x6;
      const double Mc1_2 = x6 + pc[14*EXO_LANES + l];
      const double par12 = pc[32*EXO_LANES + l];
      const double x18 = sin_q2*x5;
      const double cc_1 = par12*x13 - x11*x18 + x12*pc[17*EXO_LANES + l] + x18*x8;
      const double x21 = pc[2*EXO_LANES + l]*sin_q1;
      const double x22 = pc[23*EXO_LANES + l]*sin_q1_m_q2;
      const double Gc_1 = pc[34*EXO_LANES + l]*x21 + pc[16*EXO_LANES + l]*x21 + x22;
      const double x35 = Gc_1 + Mc1_1*x29 + Mc1_2*x31 + cc_1;
      const double x36 = -G_1 - c_1 + x34 + x35;
      const double x27 = on*(pc[8*EXO_LANES + l] - x23*x24 - x25*x26);
      const double x14 = q1dot*q1dot;
      const double x15 = cos_q2*x14;
      const double c_2 = par8*x15 + pc[29*EXO_LANES + l]*sin_q2*x14;
      const double cc_2 = par12*x15 + pc[33*EXO_LANES + l]*sin_q2*x14;
      const double x32 = x22 + Mc1_2*x29 + pc[27*EXO_LANES + l]*x31 + cc_2;
      const double x33 = -x16 - c_2 + x27 + x32;
      const double M1_1 = pc[24*EXO_LANES + l] + 2*x2;
      const double M_det = M1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x33 + M2_2*x36);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x33 - M1_2*x36);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double par15 = pc[35*EXO_LANES + l];
      dx[4*EXO_LANES + l] = par15*x28 + par15*x29;
      const double par16 = pc[36*EXO_LANES + l];
      dx[5*EXO_LANES + l] = par16*x30 + par16*x31;
   }
}


/* closed loop, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   in[6]: q1, q1dot, q2, q2dot, z1, z2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 */
void exo2_lanes_do_full_state_paper_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      double sin_q1, cos_q1;
      const double carry_0 = state[0*EXO_LANES + l] - x_from[0*EXO_LANES + l];
      exo_carry(carry_0, sc_from[0*EXO_LANES + l], sc_from[1*EXO_LANES + l], &sin_q1, &cos_q1);
      double sin_q2, cos_q2;
      const double carry_1 = state[2*EXO_LANES + l] - x_from[2*EXO_LANES + l];
      exo_carry(carry_1, sc_from[2*EXO_LANES + l], sc_from[3*EXO_LANES + l], &sin_q2, &cos_q2);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M2_2 = pc[30*EXO_LANES + l], x1 = pc[19*EXO_LANES + l];
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + pc[20*EXO_LANES + l];
      const double friction_fc1 = pc[7*EXO_LANES + l], x35 = pc[26*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double x17 = plant_l1*sin_q1;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[47*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[49*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x36 = pc[9*EXO_LANES + l]*q1_del1 + pc[17*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[48*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[50*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x38 = pc[10*EXO_LANES + l]*q1_del2 + pc[18*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x39 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x37 = cos_q1_m_q2*plant_l2;
      const double x42 = pc[6*EXO_LANES + l] + x36*(cos_q1*plant_l1 + x37) + x38*(x17 + x39);
      const double par4 = pc[33*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x8 = q2dot*q2dot;
      const double x9 = sin_q2*x1;
      const double x11 = 2*q1dot*q2dot;
      const double x12 = cos_q2*x11;
      const double x13 = cos_q2*x8;
      const double c_1 = par4*x13 + pc[23*EXO_LANES + l]*x12 - x11*x9 + x8*x9;
      const double x16 = pc[27*EXO_LANES + l]*sin_q1_m_q2;
      const double G_1 = pc[35*EXO_LANES + l]*x17 + pc[36*EXO_LANES + l]*sin_q1 + x16;
      const double x23 = pc[5*EXO_LANES + l]*q1dot + state[4*EXO_LANES + l];
      const double x24 = pc[4*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) + pc[3*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) - ref[4*EXO_LANES + l] + x23;
      const double x25 = -x24;
      const double x26 = pc[13*EXO_LANES + l]*q2dot + state[5*EXO_LANES + l];
      const double x27 = pc[12*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) + pc[11*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) - ref[5*EXO_LANES + l] + x26;
      const double x28 = -x27;
      const double x5 = pc[21*EXO_LANES + l];
      const double x6 = cos_q2*x5;
      const double Mc1_1 = pc[31*EXO_LANES + l] + 2*x6;
      const double Mc1_2 = x6 + pc[22*EXO_LANES + l];
      const double par8 = pc[37*EXO_LANES + l];
      const double x18 = sin_q2*x5;
      const double cc_1 = par8*x13 - x11*x18 + x12*pc[25*EXO_LANES + l] + x18*x8;
      const double x21 = pc[2*EXO_LANES + l]*sin_q1;
      const double x22 = pc[28*EXO_LANES + l]*sin_q1_m_q2;
      const double Gc_1 = pc[39*EXO_LANES + l]*x21 + pc[24*EXO_LANES + l]*x21 + x22;
      const double x29 = Gc_1 + Mc1_1*x25 + Mc1_2*x28 + cc_1;
      const double x30 = fmin(fmax(x29, pc[40*EXO_LANES + l]), pc[8*EXO_LANES + l]);
      const double x31 = -x30;
      const double x43 = -G_1 - c_1 + on*x42 + pc[41*EXO_LANES + l]*q1dot - x31 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x35)
      ));
      const double friction_fc2 = pc[15*EXO_LANES + l];
      const double x40 = pc[14*EXO_LANES + l] - x36*x37 - x38*x39;
      const double x14 = q1dot*q1dot;
      const double x15 = cos_q2*x14;
      const double c_2 = par4*x15 + pc[34*EXO_LANES + l]*sin_q2*x14;
      const double Mc2_2 = pc[32*EXO_LANES + l];
      const double cc_2 = par8*x15 + pc[38*EXO_LANES + l]*sin_q2*x14;
      const double x32 = x22 + Mc1_2*x25 + Mc2_2*x28 + cc_2;
      const double x33 = fmin(fmax(x32, pc[42*EXO_LANES + l]), pc[16*EXO_LANES + l]);
      const double x34 = -x33;
      const double x41 = -x16 - c_2 + on*x40 + pc[43*EXO_LANES + l]*q2dot - x34 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x35)
      ));
      const double M1_1 = pc[29*EXO_LANES + l] + 2*x2;
      const double M_det = M1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x41 + M2_2*x43);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x41 - M1_2*x43);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double par16 = pc[45*EXO_LANES + l];
      const double excess1 = x29 + x31;
      const double excess2 = x32 + x34;
      const double Mc_det = Mc1_1*Mc2_2 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double Mc_x0_1 = Mc_idet*(Mc1_2*excess2 + excess1*pc[44*EXO_LANES + l]);
      dx[4*EXO_LANES + l] = par16*x23 + par16*(Mc_x0_1 - x24);
      const double par17 = pc[46*EXO_LANES + l];
      const double Mc_x0_2 = Mc_idet*(-Mc1_1*excess2 + Mc1_2*excess1);
      dx[5*EXO_LANES + l] = par17*x26 + par17*(Mc_x0_2 - x27);
   }
}


/* closed loop, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 */
void exo2_lanes_hgo_do_lagrangian(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      double sin_q1, cos_q1;
      const double carry_0 = state[0*EXO_LANES + l] - x_from[0*EXO_LANES + l];
      exo_carry(carry_0, sc_from[0*EXO_LANES + l], sc_from[1*EXO_LANES + l], &sin_q1, &cos_q1);
      double sin_q2, cos_q2;
      const double carry_1 = state[2*EXO_LANES + l] - x_from[2*EXO_LANES + l];
      exo_carry(carry_1, sc_from[2*EXO_LANES + l], sc_from[3*EXO_LANES + l], &sin_q2, &cos_q2);
      double sin_qhat1, cos_qhat1;
      const double carry_2 = state[4*EXO_LANES + l] - x_from[4*EXO_LANES + l];
      exo_carry(carry_2, sc_from[4*EXO_LANES + l], sc_from[5*EXO_LANES + l], &sin_qhat1, &cos_qhat1);
      double sin_qhat2, cos_qhat2;
      const double carry_3 = state[6*EXO_LANES + l] - x_from[6*EXO_LANES + l];
      exo_carry(carry_3, sc_from[6*EXO_LANES + l], sc_from[7*EXO_LANES + l], &sin_qhat2, &cos_qhat2);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      sc[4*EXO_LANES + l] = sin_qhat1;
      sc[5*EXO_LANES + l] = cos_qhat1;
      sc[6*EXO_LANES + l] = sin_qhat2;
      sc[7*EXO_LANES + l] = cos_qhat2;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX && fabs(carry_2) <= EXO_SERIES_MAX && fabs(carry_3) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M2_2 = pc[35*EXO_LANES + l], par1 = pc[23*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*par1 + pc[24*EXO_LANES + l] + sin_q2*pc[21*EXO_LANES + l];
      const double M1_2 = -plant_q_R1_2;
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[43*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[45*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x3 = pc[9*EXO_LANES + l]*q1_del1 + pc[15*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[44*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[46*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x5 = pc[10*EXO_LANES + l]*q1_del2 + pc[16*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x6 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x4 = cos_q1_m_q2*plant_l2;
      const double x19 = on*(pc[8*EXO_LANES + l] + x3*(cos_q1*plant_l1 + x4) + x5*(plant_l1*sin_q1 + x6));
      const double plant_q_A1_2 = cos_q2*pc[22*EXO_LANES + l] + par1*sin_q2;
      const double q2dot = state[3*EXO_LANES + l];
      const double plant_q_w2 = q1dot - q2dot;
      const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
      const double plant_q_wsq1 = q1dot*q1dot;
      const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
      const double plant_g = pc[2*EXO_LANES + l];
      const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[20*EXO_LANES + l] + pc[18*EXO_LANES + l]*sin_q1_m_q2);
      const double plant_q_Gsum1 = plant_g*(cos_q1*pc[19*EXO_LANES + l] + pc[17*EXO_LANES + l]*sin_q1) + plant_q_Gsum2;
      const double what1 = state[5*EXO_LANES + l];
      const double x8 = -what1;
      const double x9 = -state[4*EXO_LANES + l];
      const double x10 = pc[7*EXO_LANES + l]*what1 + state[8*EXO_LANES + l];
      const double x11 = pc[6*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x8) + pc[5*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x9) - ref[4*EXO_LANES + l] + x10;
      const double x12 = -x11;
      const double what2 = state[7*EXO_LANES + l];
      const double x1 = -what2;
      const double x13 = -state[6*EXO_LANES + l];
      const double x14 = pc[13*EXO_LANES + l]*what2 + state[9*EXO_LANES + l];
      const double x15 = pc[12*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x1) + pc[11*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x13) - ref[5*EXO_LANES + l] + x14;
      const double x16 = -x15;
      const double par4 = pc[32*EXO_LANES + l];
      const double ctrl_qhat_R1_2 = cos_qhat2*par4 + pc[33*EXO_LANES + l] + sin_qhat2*pc[30*EXO_LANES + l];
      const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 + pc[34*EXO_LANES + l];
      const double ctrl_qhat_A1_2 = cos_qhat2*pc[31*EXO_LANES + l] + par4*sin_qhat2;
      const double ctrl_qhat_w2 = what1 + x1;
      const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
      const double ctrl_qhat_wsq1 = what1*what1;
      const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1;
      const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_csum2;
      const double ctrl_g = pc[3*EXO_LANES + l];
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
      const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*pc[29*EXO_LANES + l] + pc[27*EXO_LANES + l]*sin_qhat1_m_qhat2);
      const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*pc[28*EXO_LANES + l] + pc[26*EXO_LANES + l]*sin_qhat1) + ctrl_qhat_Gsum2;
      const double Mc1_2 = -ctrl_qhat_R1_2;
      const double x20 = ctrl_qhat_Gsum1 + ctrl_qhat_R1_1*x12 + Mc1_2*x16 + ctrl_qhat_csum1;
      const double x21 = -plant_q_Gsum1 - plant_q_csum1 + x19 + x20;
      const double x7 = on*(pc[14*EXO_LANES + l] - x3*x4 - x5*x6);
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double cc_2 = -ctrl_qhat_csum2;
      const double Gc_2 = -ctrl_qhat_Gsum2;
      const double x17 = Gc_2 + Mc1_2*x12 + pc[36*EXO_LANES + l]*x16 + cc_2;
      const double x18 = -G_2 - c_2 + x17 + x7;
      const double plant_q_R1_1 = pc[25*EXO_LANES + l] + 2*plant_q_R1_2;
      const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x18 + M2_2*x21);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(plant_q_R1_1*x18 - M1_2*x21);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double x22 = -state[0*EXO_LANES + l] - x9;
      dx[4*EXO_LANES + l] = pc[37*EXO_LANES + l]*x22 - x8;
      const double hgo_uses_tauhat = pc[4*EXO_LANES + l];
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*x10 + pc[38*EXO_LANES + l]*x22 - x11;
      const double x23 = -state[2*EXO_LANES + l] - x13;
      dx[6*EXO_LANES + l] = pc[39*EXO_LANES + l]*x23 - x1;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x14 + pc[40*EXO_LANES + l]*x23 - x15;
      const double par10 = pc[41*EXO_LANES + l];
      dx[8*EXO_LANES + l] = par10*x10 + par10*x12;
      const double par11 = pc[42*EXO_LANES + l];
      dx[9*EXO_LANES + l] = par11*x14 + par11*x16;
   }
}


/* closed loop, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 */
void exo2_lanes_hgo_do_lagrangian_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      double sin_q1, cos_q1;
      const double carry_0 = state[0*EXO_LANES + l] - x_from[0*EXO_LANES + l];
      exo_carry(carry_0, sc_from[0*EXO_LANES + l], sc_from[1*EXO_LANES + l], &sin_q1, &cos_q1);
      double sin_q2, cos_q2;
      const double carry_1 = state[2*EXO_LANES + l] - x_from[2*EXO_LANES + l];
      exo_carry(carry_1, sc_from[2*EXO_LANES + l], sc_from[3*EXO_LANES + l], &sin_q2, &cos_q2);
      double sin_qhat1, cos_qhat1;
      const double carry_2 = state[4*EXO_LANES + l] - x_from[4*EXO_LANES + l];
      exo_carry(carry_2, sc_from[4*EXO_LANES + l], sc_from[5*EXO_LANES + l], &sin_qhat1, &cos_qhat1);
      double sin_qhat2, cos_qhat2;
      const double carry_3 = state[6*EXO_LANES + l] - x_from[6*EXO_LANES + l];
      exo_carry(carry_3, sc_from[6*EXO_LANES + l], sc_from[7*EXO_LANES + l], &sin_qhat2, &cos_qhat2);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      sc[4*EXO_LANES + l] = sin_qhat1;
      sc[5*EXO_LANES + l] = cos_qhat1;
      sc[6*EXO_LANES + l] = sin_qhat2;
      sc[7*EXO_LANES + l] = cos_qhat2;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX && fabs(carry_2) <= EXO_SERIES_MAX && fabs(carry_3) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M2_2 = pc[40*EXO_LANES + l], par1 = pc[28*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*par1 + pc[29*EXO_LANES + l] + sin_q2*pc[26*EXO_LANES + l];
      const double M1_2 = -plant_q_R1_2;
      const double friction_fc1 = pc[9*EXO_LANES + l], x18 = pc[21*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[53*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[55*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x19 = pc[11*EXO_LANES + l]*q1_del1 + pc[19*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[54*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[56*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x21 = pc[12*EXO_LANES + l]*q1_del2 + pc[20*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x22 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x20 = cos_q1_m_q2*plant_l2;
      const double x25 = pc[8*EXO_LANES + l] + x19*(cos_q1*plant_l1 + x20) + x21*(plant_l1*sin_q1 + x22);
      const double plant_q_A1_2 = cos_q2*pc[27*EXO_LANES + l] + par1*sin_q2;
      const double q2dot = state[3*EXO_LANES + l];
      const double plant_q_w2 = q1dot - q2dot;
      const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
      const double plant_q_wsq1 = q1dot*q1dot;
      const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
      const double plant_g = pc[2*EXO_LANES + l];
      const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[25*EXO_LANES + l] + pc[23*EXO_LANES + l]*sin_q1_m_q2);
      const double plant_q_Gsum1 = plant_g*(cos_q1*pc[24*EXO_LANES + l] + pc[22*EXO_LANES + l]*sin_q1) + plant_q_Gsum2;
      const double what1 = state[5*EXO_LANES + l];
      const double x3 = -what1;
      const double x4 = -state[4*EXO_LANES + l];
      const double x5 = pc[7*EXO_LANES + l]*what1 + state[8*EXO_LANES + l];
      const double x6 = pc[6*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x3) + pc[5*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x4) - ref[4*EXO_LANES + l] + x5;
      const double x7 = -x6;
      const double what2 = state[7*EXO_LANES + l];
      const double x1 = -what2;
      const double x8 = -state[6*EXO_LANES + l];
      const double x9 = pc[15*EXO_LANES + l]*what2 + state[9*EXO_LANES + l];
      const double x10 = pc[14*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x1) + pc[13*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x8) - ref[5*EXO_LANES + l] + x9;
      const double x11 = -x10;
      const double par4 = pc[37*EXO_LANES + l];
      const double ctrl_qhat_R1_2 = cos_qhat2*par4 + pc[38*EXO_LANES + l] + sin_qhat2*pc[35*EXO_LANES + l];
      const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 + pc[39*EXO_LANES + l];
      const double ctrl_qhat_A1_2 = cos_qhat2*pc[36*EXO_LANES + l] + par4*sin_qhat2;
      const double ctrl_qhat_w2 = what1 + x1;
      const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
      const double ctrl_qhat_wsq1 = what1*what1;
      const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1;
      const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_csum2;
      const double ctrl_g = pc[3*EXO_LANES + l];
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
      const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*pc[34*EXO_LANES + l] + pc[32*EXO_LANES + l]*sin_qhat1_m_qhat2);
      const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*pc[33*EXO_LANES + l] + pc[31*EXO_LANES + l]*sin_qhat1) + ctrl_qhat_Gsum2;
      const double Mc1_2 = -ctrl_qhat_R1_2;
      const double x12 = ctrl_qhat_Gsum1 + ctrl_qhat_R1_1*x7 + Mc1_2*x11 + ctrl_qhat_csum1;
      const double x13 = fmin(fmax(x12, pc[42*EXO_LANES + l]), pc[10*EXO_LANES + l]);
      const double x14 = -x13;
      const double x26 = -plant_q_Gsum1 - plant_q_csum1 + on*x25 + pc[43*EXO_LANES + l]*q1dot - x14 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x18)
      ));
      const double friction_fc2 = pc[17*EXO_LANES + l];
      const double x23 = pc[16*EXO_LANES + l] - x19*x20 - x21*x22;
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double Mc2_2 = pc[41*EXO_LANES + l];
      const double cc_2 = -ctrl_qhat_csum2;
      const double Gc_2 = -ctrl_qhat_Gsum2;
      const double x15 = Gc_2 + Mc1_2*x7 + Mc2_2*x11 + cc_2;
      const double x16 = fmin(fmax(x15, pc[44*EXO_LANES + l]), pc[18*EXO_LANES + l]);
      const double x17 = -x16;
      const double x24 = -G_2 - c_2 + on*x23 + pc[45*EXO_LANES + l]*q2dot - x17 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x18)
      ));
      const double plant_q_R1_1 = pc[30*EXO_LANES + l] + 2*plant_q_R1_2;
      const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x24 + M2_2*x26);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(plant_q_R1_1*x24 - M1_2*x26);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double x29 = -state[0*EXO_LANES + l] - x4;
      dx[4*EXO_LANES + l] = pc[47*EXO_LANES + l]*x29 - x3;
      const double hgo_uses_tauhat = pc[4*EXO_LANES + l];
      const double excess1 = x12 + x14;
      const double excess2 = x15 + x17;
      const double Mc_det = ctrl_qhat_R1_1*Mc2_2 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double x27 = Mc_idet*(Mc1_2*excess2 + excess1*pc[46*EXO_LANES + l]);
      dx[5*EXO_LANES + l] = x27 + hgo_uses_tauhat*x5 + pc[48*EXO_LANES + l]*x29 - x6;
      const double x30 = -state[2*EXO_LANES + l] - x8;
      dx[6*EXO_LANES + l] = pc[49*EXO_LANES + l]*x30 - x1;
      const double x28 = Mc_idet*(-ctrl_qhat_R1_1*excess2 + Mc1_2*excess1);
      dx[7*EXO_LANES + l] = x28 + hgo_uses_tauhat*x9 + pc[50*EXO_LANES + l]*x30 - x10;
      const double par15 = pc[51*EXO_LANES + l];
      dx[8*EXO_LANES + l] = par15*x5 + par15*(x27 - x6);
      const double par16 = pc[52*EXO_LANES + l];
      dx[9*EXO_LANES + l] = par16*x9 + par16*(x28 - x10);
   }
}


/* closed loop, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 */
void exo2_lanes_hgo_do_paper(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      double sin_q1, cos_q1;
      const double carry_0 = state[0*EXO_LANES + l] - x_from[0*EXO_LANES + l];
      exo_carry(carry_0, sc_from[0*EXO_LANES + l], sc_from[1*EXO_LANES + l], &sin_q1, &cos_q1);
      double sin_q2, cos_q2;
      const double carry_1 = state[2*EXO_LANES + l] - x_from[2*EXO_LANES + l];
      exo_carry(carry_1, sc_from[2*EXO_LANES + l], sc_from[3*EXO_LANES + l], &sin_q2, &cos_q2);
      double sin_qhat1, cos_qhat1;
      const double carry_2 = state[4*EXO_LANES + l] - x_from[4*EXO_LANES + l];
      exo_carry(carry_2, sc_from[4*EXO_LANES + l], sc_from[5*EXO_LANES + l], &sin_qhat1, &cos_qhat1);
      double sin_qhat2, cos_qhat2;
      const double carry_3 = state[6*EXO_LANES + l] - x_from[6*EXO_LANES + l];
      exo_carry(carry_3, sc_from[6*EXO_LANES + l], sc_from[7*EXO_LANES + l], &sin_qhat2, &cos_qhat2);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      sc[4*EXO_LANES + l] = sin_qhat1;
      sc[5*EXO_LANES + l] = cos_qhat1;
      sc[6*EXO_LANES + l] = sin_qhat2;
      sc[7*EXO_LANES + l] = cos_qhat2;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX && fabs(carry_2) <= EXO_SERIES_MAX && fabs(carry_3) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M2_2 = pc[26*EXO_LANES + l], x1 = pc[16*EXO_LANES + l];
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + pc[17*EXO_LANES + l];
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double x14 = plant_l1*sin_q1;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[40*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[42*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x23 = pc[8*EXO_LANES + l]*q1_del1 + pc[14*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[41*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[43*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x25 = pc[9*EXO_LANES + l]*q1_del2 + pc[15*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x26 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x24 = cos_q1_m_q2*plant_l2;
      const double x40 = on*(pc[7*EXO_LANES + l] + x23*(cos_q1*plant_l1 + x24) + x25*(x14 + x26));
      const double q2dot = state[3*EXO_LANES + l];
      const double x8 = q2dot*q2dot;
      const double x9 = sin_q2*x1;
      const double x10 = cos_q2*pc[20*EXO_LANES + l];
      const double x11 = 2*q1dot*q2dot;
      const double c_1 = x10*x11 - x10*x8 - x11*x9 + x8*x9;
      const double x13 = pc[23*EXO_LANES + l]*sin_q1_m_q2;
      const double G_1 = pc[30*EXO_LANES + l]*x14 + pc[31*EXO_LANES + l]*sin_q1 + x13;
      const double what1 = state[5*EXO_LANES + l];
      const double x28 = -what1;
      const double x29 = -state[4*EXO_LANES + l];
      const double x30 = pc[6*EXO_LANES + l]*what1 + state[8*EXO_LANES + l];
      const double x31 = pc[5*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x28) + pc[4*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x29) - ref[4*EXO_LANES + l] + x30;
      const double x32 = -x31;
      const double what2 = state[7*EXO_LANES + l];
      const double x33 = -what2;
      const double x34 = -state[6*EXO_LANES + l];
      const double x35 = pc[12*EXO_LANES + l]*what2 + state[9*EXO_LANES + l];
      const double x36 = pc[11*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x33) + pc[10*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x34) - ref[5*EXO_LANES + l] + x35;
      const double x37 = -x36;
      const double x5 = pc[18*EXO_LANES + l];
      const double x6 = cos_qhat2*x5;
      const double Mc1_1 = pc[27*EXO_LANES + l] + 2*x6;
      const double Mc1_2 = x6 + pc[19*EXO_LANES + l];
      const double x15 = what2*what2;
      const double x16 = sin_qhat2*x5;
      const double x18 = cos_qhat2*pc[22*EXO_LANES + l];
      const double x19 = 2*what1*what2;
      const double cc_1 = x15*x16 - x15*x18 - x16*x19 + x18*x19;
      const double x21 = pc[2*EXO_LANES + l]*sin_qhat1;
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double x22 = pc[24*EXO_LANES + l]*sin_qhat1_m_qhat2;
      const double Gc_1 = pc[33*EXO_LANES + l]*x21 + pc[21*EXO_LANES + l]*x21 + x22;
      const double x41 = Gc_1 + Mc1_1*x32 + Mc1_2*x37 + cc_1;
      const double x42 = -G_1 - c_1 + x40 + x41;
      const double x27 = on*(pc[13*EXO_LANES + l] - x23*x24 - x25*x26);
      const double x12 = q1dot*q1dot;
      const double c_2 = pc[29*EXO_LANES + l]*sin_q2*x12 - x10*x12;
      const double x20 = what1*what1;
      const double cc_2 = pc[32*EXO_LANES + l]*sin_qhat2*x20 - x18*x20;
      const double x38 = x22 + Mc1_2*x32 + pc[28*EXO_LANES + l]*x37 + cc_2;
      const double x39 = -x13 - c_2 + x27 + x38;
      const double M1_1 = pc[25*EXO_LANES + l] + 2*x2;
      const double M_det = M1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x39 + M2_2*x42);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x39 - M1_2*x42);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double x43 = -state[0*EXO_LANES + l] - x29;
      dx[4*EXO_LANES + l] = pc[34*EXO_LANES + l]*x43 - x28;
      const double hgo_uses_tauhat = pc[3*EXO_LANES + l];
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*x30 + pc[35*EXO_LANES + l]*x43 - x31;
      const double x44 = -state[2*EXO_LANES + l] - x34;
      dx[6*EXO_LANES + l] = pc[36*EXO_LANES + l]*x44 - x33;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x35 + pc[37*EXO_LANES + l]*x44 - x36;
      const double par15 = pc[38*EXO_LANES + l];
      dx[8*EXO_LANES + l] = par15*x30 + par15*x32;
      const double par16 = pc[39*EXO_LANES + l];
      dx[9*EXO_LANES + l] = par16*x35 + par16*x37;
   }
}


/* closed loop, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 */
void exo2_lanes_hgo_do_paper_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      double sin_q1, cos_q1;
      const double carry_0 = state[0*EXO_LANES + l] - x_from[0*EXO_LANES + l];
      exo_carry(carry_0, sc_from[0*EXO_LANES + l], sc_from[1*EXO_LANES + l], &sin_q1, &cos_q1);
      double sin_q2, cos_q2;
      const double carry_1 = state[2*EXO_LANES + l] - x_from[2*EXO_LANES + l];
      exo_carry(carry_1, sc_from[2*EXO_LANES + l], sc_from[3*EXO_LANES + l], &sin_q2, &cos_q2);
      double sin_qhat1, cos_qhat1;
      const double carry_2 = state[4*EXO_LANES + l] - x_from[4*EXO_LANES + l];
      exo_carry(carry_2, sc_from[4*EXO_LANES + l], sc_from[5*EXO_LANES + l], &sin_qhat1, &cos_qhat1);
      double sin_qhat2, cos_qhat2;
      const double carry_3 = state[6*EXO_LANES + l] - x_from[6*EXO_LANES + l];
      exo_carry(carry_3, sc_from[6*EXO_LANES + l], sc_from[7*EXO_LANES + l], &sin_qhat2, &cos_qhat2);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      sc[4*EXO_LANES + l] = sin_qhat1;
      sc[5*EXO_LANES + l] = cos_qhat1;
      sc[6*EXO_LANES + l] = sin_qhat2;
      sc[7*EXO_LANES + l] = cos_qhat2;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX && fabs(carry_2) <= EXO_SERIES_MAX && fabs(carry_3) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M2_2 = pc[31*EXO_LANES + l], x1 = pc[20*EXO_LANES + l];
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + pc[21*EXO_LANES + l];
      const double friction_fc1 = pc[8*EXO_LANES + l], x39 = pc[27*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double x14 = plant_l1*sin_q1;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[50*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[52*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x40 = pc[10*EXO_LANES + l]*q1_del1 + pc[18*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[51*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[53*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x42 = pc[11*EXO_LANES + l]*q1_del2 + pc[19*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x43 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x41 = cos_q1_m_q2*plant_l2;
      const double x46 = pc[7*EXO_LANES + l] + x40*(cos_q1*plant_l1 + x41) + x42*(x14 + x43);
      const double q2dot = state[3*EXO_LANES + l];
      const double x8 = q2dot*q2dot;
      const double x9 = sin_q2*x1;
      const double x10 = cos_q2*pc[24*EXO_LANES + l];
      const double x11 = 2*q1dot*q2dot;
      const double c_1 = x10*x11 - x10*x8 - x11*x9 + x8*x9;
      const double x13 = pc[28*EXO_LANES + l]*sin_q1_m_q2;
      const double G_1 = pc[35*EXO_LANES + l]*x14 + pc[36*EXO_LANES + l]*sin_q1 + x13;
      const double what1 = state[5*EXO_LANES + l];
      const double x23 = -what1;
      const double x24 = -state[4*EXO_LANES + l];
      const double x25 = pc[6*EXO_LANES + l]*what1 + state[8*EXO_LANES + l];
      const double x26 = pc[5*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x23) + pc[4*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x24) - ref[4*EXO_LANES + l] + x25;
      const double x27 = -x26;
      const double what2 = state[7*EXO_LANES + l];
      const double x28 = -what2;
      const double x29 = -state[6*EXO_LANES + l];
      const double x30 = pc[14*EXO_LANES + l]*what2 + state[9*EXO_LANES + l];
      const double x31 = pc[13*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x28) + pc[12*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x29) - ref[5*EXO_LANES + l] + x30;
      const double x32 = -x31;
      const double x5 = pc[22*EXO_LANES + l];
      const double x6 = cos_qhat2*x5;
      const double Mc1_1 = pc[32*EXO_LANES + l] + 2*x6;
      const double Mc1_2 = x6 + pc[23*EXO_LANES + l];
      const double x15 = what2*what2;
      const double x16 = sin_qhat2*x5;
      const double x18 = cos_qhat2*pc[26*EXO_LANES + l];
      const double x19 = 2*what1*what2;
      const double cc_1 = x15*x16 - x15*x18 - x16*x19 + x18*x19;
      const double x21 = pc[2*EXO_LANES + l]*sin_qhat1;
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double x22 = pc[29*EXO_LANES + l]*sin_qhat1_m_qhat2;
      const double Gc_1 = pc[38*EXO_LANES + l]*x21 + pc[25*EXO_LANES + l]*x21 + x22;
      const double x33 = Gc_1 + Mc1_1*x27 + Mc1_2*x32 + cc_1;
      const double x34 = fmin(fmax(x33, pc[39*EXO_LANES + l]), pc[9*EXO_LANES + l]);
      const double x35 = -x34;
      const double x47 = -G_1 - c_1 + on*x46 + pc[40*EXO_LANES + l]*q1dot - x35 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x39)
      ));
      const double friction_fc2 = pc[16*EXO_LANES + l];
      const double x44 = pc[15*EXO_LANES + l] - x40*x41 - x42*x43;
      const double x12 = q1dot*q1dot;
      const double c_2 = pc[34*EXO_LANES + l]*sin_q2*x12 - x10*x12;
      const double Mc2_2 = pc[33*EXO_LANES + l];
      const double x20 = what1*what1;
      const double cc_2 = pc[37*EXO_LANES + l]*sin_qhat2*x20 - x18*x20;
      const double x36 = x22 + Mc1_2*x27 + Mc2_2*x32 + cc_2;
      const double x37 = fmin(fmax(x36, pc[41*EXO_LANES + l]), pc[17*EXO_LANES + l]);
      const double x38 = -x37;
      const double x45 = -x13 - c_2 + on*x44 + pc[42*EXO_LANES + l]*q2dot - x38 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x39)
      ));
      const double M1_1 = pc[30*EXO_LANES + l] + 2*x2;
      const double M_det = M1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x45 + M2_2*x47);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x45 - M1_2*x47);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double x50 = -state[0*EXO_LANES + l] - x24;
      dx[4*EXO_LANES + l] = pc[44*EXO_LANES + l]*x50 - x23;
      const double hgo_uses_tauhat = pc[3*EXO_LANES + l];
      const double excess1 = x33 + x35;
      const double excess2 = x36 + x38;
      const double Mc_det = Mc1_1*Mc2_2 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double x48 = Mc_idet*(Mc1_2*excess2 + excess1*pc[43*EXO_LANES + l]);
      dx[5*EXO_LANES + l] = x48 + hgo_uses_tauhat*x25 + pc[45*EXO_LANES + l]*x50 - x26;
      const double x51 = -state[2*EXO_LANES + l] - x29;
      dx[6*EXO_LANES + l] = pc[46*EXO_LANES + l]*x51 - x28;
      const double x49 = Mc_idet*(-Mc1_1*excess2 + Mc1_2*excess1);
      dx[7*EXO_LANES + l] = x49 + hgo_uses_tauhat*x30 + pc[47*EXO_LANES + l]*x51 - x31;
      const double par20 = pc[48*EXO_LANES + l];
      dx[8*EXO_LANES + l] = par20*x25 + par20*(x48 - x26);
      const double par21 = pc[49*EXO_LANES + l];
      dx[9*EXO_LANES + l] = par21*x30 + par21*(x49 - x31);
   }
}


/* closed loop, beyond the paper: momentum DO, full state
 *   in[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2
 */
void exo2_lanes_do_full_state_momentum_lagrangian(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      double sin_q1, cos_q1;
      const double carry_0 = state[0*EXO_LANES + l] - x_from[0*EXO_LANES + l];
      exo_carry(carry_0, sc_from[0*EXO_LANES + l], sc_from[1*EXO_LANES + l], &sin_q1, &cos_q1);
      double sin_q2, cos_q2;
      const double carry_1 = state[2*EXO_LANES + l] - x_from[2*EXO_LANES + l];
      exo_carry(carry_1, sc_from[2*EXO_LANES + l], sc_from[3*EXO_LANES + l], &sin_q2, &cos_q2);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M2_2 = pc[34*EXO_LANES + l], par5 = pc[22*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*par5 + pc[23*EXO_LANES + l] + sin_q2*pc[20*EXO_LANES + l];
      const double M1_2 = -plant_q_R1_2;
      const double plant_q_R1_1 = pc[24*EXO_LANES + l] + 2*plant_q_R1_2;
      const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[36*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[38*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x9 = pc[6*EXO_LANES + l]*q1_del1 + pc[10*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[37*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[39*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x11 = pc[7*EXO_LANES + l]*q1_del2 + pc[11*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x12 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x10 = cos_q1_m_q2*plant_l2;
      const double x19 = on*(pc[5*EXO_LANES + l] + x11*(plant_l1*sin_q1 + x12) + x9*(cos_q1*plant_l1 + x10));
      const double plant_q_A1_2 = cos_q2*pc[21*EXO_LANES + l] + par5*sin_q2;
      const double q2dot = state[3*EXO_LANES + l];
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double x3 = q1dot*q1dot;
      const double plant_q_csum2 = -plant_q_A1_2*x3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
      const double plant_g = pc[2*EXO_LANES + l];
      const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[19*EXO_LANES + l] + pc[17*EXO_LANES + l]*sin_q1_m_q2);
      const double plant_q_Gsum1 = plant_g*(cos_q1*pc[18*EXO_LANES + l] + pc[16*EXO_LANES + l]*sin_q1) + plant_q_Gsum2;
      const double ctrl_g = pc[3*EXO_LANES + l];
      const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[28*EXO_LANES + l] + pc[26*EXO_LANES + l]*sin_q1_m_q2);
      const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[27*EXO_LANES + l] + pc[25*EXO_LANES + l]*sin_q1) + ctrl_q_Gsum2;
      const double x14 = pc[12*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) + pc[13*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x15 = pc[14*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x0) + pc[15*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double par8 = pc[31*EXO_LANES + l];
      const double ctrl_q_R1_2 = cos_q2*par8 + pc[32*EXO_LANES + l] + sin_q2*pc[29*EXO_LANES + l];
      const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 + pc[33*EXO_LANES + l];
      const double ctrl_q_A1_2 = cos_q2*pc[30*EXO_LANES + l] + par8*sin_q2;
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x7 = pc[4*EXO_LANES + l]*(ctrl_q_R1_1*q1dot + Mc1_2*q2dot - state[4*EXO_LANES + l]);
      const double x20 = ctrl_q_R1_1*x14 + Mc1_2*x15 + ctrl_q_csum1 - x7;
      const double x21 = ctrl_q_Gsum1 + x20;
      const double x22 = -plant_q_Gsum1 - plant_q_csum1 + x19 + x21;
      const double x13 = on*(pc[9*EXO_LANES + l] - x10*x9 - x11*x12);
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double Mc2_2 = pc[35*EXO_LANES + l];
      const double x8 = pc[8*EXO_LANES + l]*(Mc1_2*q1dot + Mc2_2*q2dot - state[5*EXO_LANES + l]);
      const double cc_2 = -ctrl_q_csum2;
      const double x16 = Mc1_2*x14 + Mc2_2*x15 + cc_2 - x8;
      const double x17 = Gc_2 + x16;
      const double x18 = -G_2 - c_2 + x13 + x17;
      const double M_x0_1 = M_idet*(-M1_2*x18 + M2_2*x22);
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
void exo2_lanes_do_full_state_momentum_lagrangian_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      double sin_q1, cos_q1;
      const double carry_0 = state[0*EXO_LANES + l] - x_from[0*EXO_LANES + l];
      exo_carry(carry_0, sc_from[0*EXO_LANES + l], sc_from[1*EXO_LANES + l], &sin_q1, &cos_q1);
      double sin_q2, cos_q2;
      const double carry_1 = state[2*EXO_LANES + l] - x_from[2*EXO_LANES + l];
      exo_carry(carry_1, sc_from[2*EXO_LANES + l], sc_from[3*EXO_LANES + l], &sin_q2, &cos_q2);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M2_2 = pc[39*EXO_LANES + l], par5 = pc[27*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*par5 + pc[28*EXO_LANES + l] + sin_q2*pc[25*EXO_LANES + l];
      const double M1_2 = -plant_q_R1_2;
      const double plant_q_R1_1 = pc[29*EXO_LANES + l] + 2*plant_q_R1_2;
      const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double friction_fc1 = pc[6*EXO_LANES + l], x19 = pc[20*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[45*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[47*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x20 = pc[8*EXO_LANES + l]*q1_del1 + pc[14*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[46*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[48*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x22 = pc[9*EXO_LANES + l]*q1_del2 + pc[15*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x23 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x21 = cos_q1_m_q2*plant_l2;
      const double x26 = pc[5*EXO_LANES + l] + x20*(cos_q1*plant_l1 + x21) + x22*(plant_l1*sin_q1 + x23);
      const double plant_q_A1_2 = cos_q2*pc[26*EXO_LANES + l] + par5*sin_q2;
      const double q2dot = state[3*EXO_LANES + l];
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double x3 = q1dot*q1dot;
      const double plant_q_csum2 = -plant_q_A1_2*x3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
      const double plant_g = pc[2*EXO_LANES + l];
      const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[24*EXO_LANES + l] + pc[22*EXO_LANES + l]*sin_q1_m_q2);
      const double plant_q_Gsum1 = plant_g*(cos_q1*pc[23*EXO_LANES + l] + pc[21*EXO_LANES + l]*sin_q1) + plant_q_Gsum2;
      const double ctrl_g = pc[3*EXO_LANES + l];
      const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[33*EXO_LANES + l] + pc[31*EXO_LANES + l]*sin_q1_m_q2);
      const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[32*EXO_LANES + l] + pc[30*EXO_LANES + l]*sin_q1) + ctrl_q_Gsum2;
      const double x8 = pc[16*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) + pc[17*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x9 = pc[18*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x0) + pc[19*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double par8 = pc[36*EXO_LANES + l];
      const double ctrl_q_R1_2 = cos_q2*par8 + pc[37*EXO_LANES + l] + sin_q2*pc[34*EXO_LANES + l];
      const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 + pc[38*EXO_LANES + l];
      const double ctrl_q_A1_2 = cos_q2*pc[35*EXO_LANES + l] + par8*sin_q2;
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x7 = pc[4*EXO_LANES + l]*(ctrl_q_R1_1*q1dot + Mc1_2*q2dot - state[4*EXO_LANES + l]);
      const double x10 = ctrl_q_R1_1*x8 + Mc1_2*x9 + ctrl_q_csum1 - x7;
      const double x11 = ctrl_q_Gsum1 + x10;
      const double x12 = fmin(fmax(x11, pc[41*EXO_LANES + l]), pc[7*EXO_LANES + l]);
      const double x13 = -x12;
      const double x27 = -plant_q_Gsum1 - plant_q_csum1 + on*x26 + pc[42*EXO_LANES + l]*q1dot - x13 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x19)
      ));
      const double friction_fc2 = pc[12*EXO_LANES + l];
      const double x24 = pc[11*EXO_LANES + l] - x20*x21 - x22*x23;
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double Mc2_2 = pc[40*EXO_LANES + l];
      const double x14 = pc[10*EXO_LANES + l]*(Mc1_2*q1dot + Mc2_2*q2dot - state[5*EXO_LANES + l]);
      const double cc_2 = -ctrl_q_csum2;
      const double x15 = Mc1_2*x8 + Mc2_2*x9 + cc_2 - x14;
      const double x16 = Gc_2 + x15;
      const double x17 = fmin(fmax(x16, pc[43*EXO_LANES + l]), pc[13*EXO_LANES + l]);
      const double x18 = -x17;
      const double x25 = -G_2 - c_2 + on*x24 + pc[44*EXO_LANES + l]*q2dot - x18 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x19)
      ));
      const double M_x0_1 = M_idet*(-M1_2*x25 + M2_2*x27);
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
void exo2_lanes_do_full_state_momentum_paper(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      double sin_q1, cos_q1;
      const double carry_0 = state[0*EXO_LANES + l] - x_from[0*EXO_LANES + l];
      exo_carry(carry_0, sc_from[0*EXO_LANES + l], sc_from[1*EXO_LANES + l], &sin_q1, &cos_q1);
      double sin_q2, cos_q2;
      const double carry_1 = state[2*EXO_LANES + l] - x_from[2*EXO_LANES + l];
      exo_carry(carry_1, sc_from[2*EXO_LANES + l], sc_from[3*EXO_LANES + l], &sin_q2, &cos_q2);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M2_2 = pc[25*EXO_LANES + l], x1 = pc[11*EXO_LANES + l];
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + pc[12*EXO_LANES + l];
      const double M1_1 = pc[24*EXO_LANES + l] + 2*x2;
      const double M_det = M1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double x17 = plant_l1*sin_q1;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[35*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[37*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x28 = pc[5*EXO_LANES + l]*q1_del1 + pc[9*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[36*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[38*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x30 = pc[6*EXO_LANES + l]*q1_del2 + pc[10*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x31 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x29 = cos_q1_m_q2*plant_l2;
      const double x38 = on*(pc[4*EXO_LANES + l] + x28*(cos_q1*plant_l1 + x29) + x30*(x17 + x31));
      const double par8 = pc[28*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x8 = q2dot*q2dot;
      const double x9 = sin_q2*x1;
      const double x11 = 2*q1dot;
      const double x12 = q2dot*x11;
      const double x13 = cos_q2*x8;
      const double c_1 = cos_q2*pc[15*EXO_LANES + l]*x12 + par8*x13 - x12*x9 + x8*x9;
      const double x16 = pc[22*EXO_LANES + l]*sin_q1_m_q2;
      const double G_1 = pc[30*EXO_LANES + l]*x17 + pc[31*EXO_LANES + l]*sin_q1 + x16;
      const double x24 = pc[2*EXO_LANES + l]*sin_q1;
      const double x25 = pc[23*EXO_LANES + l]*sin_q1_m_q2;
      const double Gc_1 = pc[34*EXO_LANES + l]*x24 + pc[16*EXO_LANES + l]*x24 + x25;
      const double x33 = pc[18*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) + pc[19*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x34 = pc[20*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) + pc[21*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double x5 = pc[13*EXO_LANES + l];
      const double x6 = cos_q2*x5;
      const double Mc1_1 = pc[26*EXO_LANES + l] + 2*x6;
      const double Mc1_2 = x6 + pc[14*EXO_LANES + l];
      const double x26 = pc[3*EXO_LANES + l]*(Mc1_1*q1dot + Mc1_2*q2dot - state[4*EXO_LANES + l]);
      const double par12 = pc[32*EXO_LANES + l];
      const double x18 = sin_q2*x5;
      const double x21 = cos_q2*pc[17*EXO_LANES + l];
      const double x22 = q2dot*x21;
      const double x23 = q2dot*x18;
      const double cc_1 = par12*x13 + x11*x22 - x11*x23 + x18*x8;
      const double x39 = Mc1_1*x33 + Mc1_2*x34 + cc_1 - x26;
      const double x40 = Gc_1 + x39;
      const double x41 = -G_1 - c_1 + x38 + x40;
      const double x32 = on*(pc[8*EXO_LANES + l] - x28*x29 - x30*x31);
      const double x14 = q1dot*q1dot;
      const double x15 = cos_q2*x14;
      const double c_2 = par8*x15 + pc[29*EXO_LANES + l]*sin_q2*x14;
      const double Mc2_2 = pc[27*EXO_LANES + l];
      const double x27 = pc[7*EXO_LANES + l]*(Mc1_2*q1dot + Mc2_2*q2dot - state[5*EXO_LANES + l]);
      const double cc_2 = par12*x15 + pc[33*EXO_LANES + l]*sin_q2*x14;
      const double x35 = Mc1_2*x33 + Mc2_2*x34 + cc_2 - x27;
      const double x36 = x25 + x35;
      const double x37 = -x16 - c_2 + x32 + x36;
      const double M_x0_1 = M_idet*(-M1_2*x37 + M2_2*x41);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x37 - M1_2*x41);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double x42 = -q1dot*x18 + q1dot*x21;
      dx[4*EXO_LANES + l] = q1dot*(x22 - x23) - q2dot*x42 + x26 + x39;
      dx[5*EXO_LANES + l] = q1dot*(-x22 + x23 + x42) + x27 + x35;
   }
}


/* closed loop, with plant friction and actuator limit, beyond the paper: momentum DO, full state
 *   in[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2
 */
void exo2_lanes_do_full_state_momentum_paper_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      double sin_q1, cos_q1;
      const double carry_0 = state[0*EXO_LANES + l] - x_from[0*EXO_LANES + l];
      exo_carry(carry_0, sc_from[0*EXO_LANES + l], sc_from[1*EXO_LANES + l], &sin_q1, &cos_q1);
      double sin_q2, cos_q2;
      const double carry_1 = state[2*EXO_LANES + l] - x_from[2*EXO_LANES + l];
      exo_carry(carry_1, sc_from[2*EXO_LANES + l], sc_from[3*EXO_LANES + l], &sin_q2, &cos_q2);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M2_2 = pc[30*EXO_LANES + l], x1 = pc[15*EXO_LANES + l];
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + pc[16*EXO_LANES + l];
      const double M1_1 = pc[29*EXO_LANES + l] + 2*x2;
      const double M_det = M1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double friction_fc1 = pc[5*EXO_LANES + l], x38 = pc[26*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double x17 = plant_l1*sin_q1;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[44*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[46*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x39 = pc[7*EXO_LANES + l]*q1_del1 + pc[13*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[45*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[47*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x41 = pc[8*EXO_LANES + l]*q1_del2 + pc[14*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x42 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x40 = cos_q1_m_q2*plant_l2;
      const double x45 = pc[4*EXO_LANES + l] + x39*(cos_q1*plant_l1 + x40) + x41*(x17 + x42);
      const double par8 = pc[33*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double x8 = q2dot*q2dot;
      const double x9 = sin_q2*x1;
      const double x11 = 2*q1dot;
      const double x12 = q2dot*x11;
      const double x13 = cos_q2*x8;
      const double c_1 = cos_q2*pc[19*EXO_LANES + l]*x12 + par8*x13 - x12*x9 + x8*x9;
      const double x16 = pc[27*EXO_LANES + l]*sin_q1_m_q2;
      const double G_1 = pc[35*EXO_LANES + l]*x17 + pc[36*EXO_LANES + l]*sin_q1 + x16;
      const double x24 = pc[2*EXO_LANES + l]*sin_q1;
      const double x25 = pc[28*EXO_LANES + l]*sin_q1_m_q2;
      const double Gc_1 = pc[39*EXO_LANES + l]*x24 + pc[20*EXO_LANES + l]*x24 + x25;
      const double x27 = pc[22*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) + pc[23*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x28 = pc[24*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) + pc[25*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double x5 = pc[17*EXO_LANES + l];
      const double x6 = cos_q2*x5;
      const double Mc1_1 = pc[31*EXO_LANES + l] + 2*x6;
      const double Mc1_2 = x6 + pc[18*EXO_LANES + l];
      const double x26 = pc[3*EXO_LANES + l]*(Mc1_1*q1dot + Mc1_2*q2dot - state[4*EXO_LANES + l]);
      const double par12 = pc[37*EXO_LANES + l];
      const double x18 = sin_q2*x5;
      const double x21 = cos_q2*pc[21*EXO_LANES + l];
      const double x22 = q2dot*x21;
      const double x23 = q2dot*x18;
      const double cc_1 = par12*x13 + x11*x22 - x11*x23 + x18*x8;
      const double x29 = Mc1_1*x27 + Mc1_2*x28 + cc_1 - x26;
      const double x30 = Gc_1 + x29;
      const double x31 = fmin(fmax(x30, pc[40*EXO_LANES + l]), pc[6*EXO_LANES + l]);
      const double x32 = -x31;
      const double x46 = -G_1 - c_1 + on*x45 + pc[41*EXO_LANES + l]*q1dot - x32 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x38)
      ));
      const double friction_fc2 = pc[11*EXO_LANES + l];
      const double x43 = pc[10*EXO_LANES + l] - x39*x40 - x41*x42;
      const double x14 = q1dot*q1dot;
      const double x15 = cos_q2*x14;
      const double c_2 = par8*x15 + pc[34*EXO_LANES + l]*sin_q2*x14;
      const double Mc2_2 = pc[32*EXO_LANES + l];
      const double x33 = pc[9*EXO_LANES + l]*(Mc1_2*q1dot + Mc2_2*q2dot - state[5*EXO_LANES + l]);
      const double cc_2 = par12*x15 + pc[38*EXO_LANES + l]*sin_q2*x14;
      const double x34 = Mc1_2*x27 + Mc2_2*x28 + cc_2 - x33;
      const double x35 = x25 + x34;
      const double x36 = fmin(fmax(x35, pc[42*EXO_LANES + l]), pc[12*EXO_LANES + l]);
      const double x37 = -x36;
      const double x44 = -x16 - c_2 + on*x43 + pc[43*EXO_LANES + l]*q2dot - x37 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x38)
      ));
      const double M_x0_1 = M_idet*(-M1_2*x44 + M2_2*x46);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x44 - M1_2*x46);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double x47 = -q1dot*x18 + q1dot*x21;
      const double excess1 = x30 + x32;
      dx[4*EXO_LANES + l] = -excess1 + q1dot*(x22 - x23) - q2dot*x47 + x26 + x29;
      const double excess2 = x35 + x37;
      dx[5*EXO_LANES + l] = -excess2 + q1dot*(-x22 + x23 + x47) + x33 + x34;
   }
}


/* closed loop, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2
 */
void exo2_lanes_hgo_do_momentum_lagrangian(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      double sin_q1, cos_q1;
      const double carry_0 = state[0*EXO_LANES + l] - x_from[0*EXO_LANES + l];
      exo_carry(carry_0, sc_from[0*EXO_LANES + l], sc_from[1*EXO_LANES + l], &sin_q1, &cos_q1);
      double sin_q2, cos_q2;
      const double carry_1 = state[2*EXO_LANES + l] - x_from[2*EXO_LANES + l];
      exo_carry(carry_1, sc_from[2*EXO_LANES + l], sc_from[3*EXO_LANES + l], &sin_q2, &cos_q2);
      double sin_qhat1, cos_qhat1;
      const double carry_2 = state[4*EXO_LANES + l] - x_from[4*EXO_LANES + l];
      exo_carry(carry_2, sc_from[4*EXO_LANES + l], sc_from[5*EXO_LANES + l], &sin_qhat1, &cos_qhat1);
      double sin_qhat2, cos_qhat2;
      const double carry_3 = state[6*EXO_LANES + l] - x_from[6*EXO_LANES + l];
      exo_carry(carry_3, sc_from[6*EXO_LANES + l], sc_from[7*EXO_LANES + l], &sin_qhat2, &cos_qhat2);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      sc[4*EXO_LANES + l] = sin_qhat1;
      sc[5*EXO_LANES + l] = cos_qhat1;
      sc[6*EXO_LANES + l] = sin_qhat2;
      sc[7*EXO_LANES + l] = cos_qhat2;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX && fabs(carry_2) <= EXO_SERIES_MAX && fabs(carry_3) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M2_2 = pc[35*EXO_LANES + l], par1 = pc[23*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*par1 + pc[24*EXO_LANES + l] + sin_q2*pc[21*EXO_LANES + l];
      const double M1_2 = -plant_q_R1_2;
      const double plant_q_R1_1 = pc[25*EXO_LANES + l] + 2*plant_q_R1_2;
      const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[42*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[44*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x9 = pc[9*EXO_LANES + l]*q1_del1 + pc[15*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[43*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[45*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x11 = pc[10*EXO_LANES + l]*q1_del2 + pc[16*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x12 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x10 = cos_q1_m_q2*plant_l2;
      const double x26 = on*(pc[8*EXO_LANES + l] + x11*(plant_l1*sin_q1 + x12) + x9*(cos_q1*plant_l1 + x10));
      const double plant_q_A1_2 = cos_q2*pc[22*EXO_LANES + l] + par1*sin_q2;
      const double q2dot = state[3*EXO_LANES + l];
      const double plant_q_w2 = q1dot - q2dot;
      const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
      const double plant_q_wsq1 = q1dot*q1dot;
      const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
      const double plant_g = pc[2*EXO_LANES + l];
      const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[20*EXO_LANES + l] + pc[18*EXO_LANES + l]*sin_q1_m_q2);
      const double plant_q_Gsum1 = plant_g*(cos_q1*pc[19*EXO_LANES + l] + pc[17*EXO_LANES + l]*sin_q1) + plant_q_Gsum2;
      const double ctrl_g = pc[3*EXO_LANES + l];
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
      const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*pc[29*EXO_LANES + l] + pc[27*EXO_LANES + l]*sin_qhat1_m_qhat2);
      const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*pc[28*EXO_LANES + l] + pc[26*EXO_LANES + l]*sin_qhat1) + ctrl_qhat_Gsum2;
      const double q1d_ddot = ref[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double x14 = -what1;
      const double x15 = pc[6*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x14);
      const double x16 = -state[4*EXO_LANES + l];
      const double x17 = pc[5*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x16);
      const double x18 = q1d_ddot - x15 - x17;
      const double q2d_ddot = ref[5*EXO_LANES + l], what2 = state[7*EXO_LANES + l];
      const double x1 = -what2;
      const double x19 = pc[12*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x1);
      const double x20 = -state[6*EXO_LANES + l];
      const double x21 = pc[11*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x20);
      const double x22 = q2d_ddot - x19 - x21;
      const double par4 = pc[32*EXO_LANES + l];
      const double ctrl_qhat_R1_2 = cos_qhat2*par4 + pc[33*EXO_LANES + l] + sin_qhat2*pc[30*EXO_LANES + l];
      const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 + pc[34*EXO_LANES + l];
      const double ctrl_qhat_A1_2 = cos_qhat2*pc[31*EXO_LANES + l] + par4*sin_qhat2;
      const double ctrl_qhat_w2 = what1 + x1;
      const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
      const double ctrl_qhat_wsq1 = what1*what1;
      const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1;
      const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_csum2;
      const double Mc1_2 = -ctrl_qhat_R1_2;
      const double x5 = pc[7*EXO_LANES + l]*(ctrl_qhat_R1_1*what1 + Mc1_2*what2 - state[8*EXO_LANES + l]);
      const double x27 = ctrl_qhat_R1_1*x18 + Mc1_2*x22 + ctrl_qhat_csum1 - x5;
      const double x28 = ctrl_qhat_Gsum1 + x27;
      const double x29 = -plant_q_Gsum1 - plant_q_csum1 + x26 + x28;
      const double x13 = on*(pc[14*EXO_LANES + l] - x10*x9 - x11*x12);
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double Gc_2 = -ctrl_qhat_Gsum2;
      const double Mc2_2 = pc[36*EXO_LANES + l];
      const double x6 = pc[13*EXO_LANES + l]*(Mc1_2*what1 + Mc2_2*what2 - state[9*EXO_LANES + l]);
      const double cc_2 = -ctrl_qhat_csum2;
      const double x23 = Mc1_2*x18 + Mc2_2*x22 + cc_2 - x6;
      const double x24 = Gc_2 + x23;
      const double x25 = -G_2 - c_2 + x13 + x24;
      const double M_x0_1 = M_idet*(-M1_2*x25 + M2_2*x29);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(plant_q_R1_1*x25 - M1_2*x29);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double x30 = -state[0*EXO_LANES + l] - x16;
      dx[4*EXO_LANES + l] = pc[38*EXO_LANES + l]*x30 - x14;
      const double hgo_uses_tauhat = pc[4*EXO_LANES + l];
      const double Mc_det = ctrl_qhat_R1_1*Mc2_2 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double x7 = Mc1_2*x6 + pc[37*EXO_LANES + l]*x5;
      const double Mc_x0_1 = -Mc_idet*x7;
      const double Mc_x1_1 = Mc_idet*x7;
      dx[5*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + pc[39*EXO_LANES + l]*x30 + q1d_ddot - x15 - x17;
      const double x31 = -state[2*EXO_LANES + l] - x20;
      dx[6*EXO_LANES + l] = pc[40*EXO_LANES + l]*x31 - x1;
      const double x8 = ctrl_qhat_R1_1*x6 - Mc1_2*x5;
      const double Mc_x0_2 = Mc_idet*x8;
      const double Mc_x1_2 = -Mc_idet*x8;
      dx[7*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + pc[41*EXO_LANES + l]*x31 + q2d_ddot - x19 - x21;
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
void exo2_lanes_hgo_do_momentum_lagrangian_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      double sin_q1, cos_q1;
      const double carry_0 = state[0*EXO_LANES + l] - x_from[0*EXO_LANES + l];
      exo_carry(carry_0, sc_from[0*EXO_LANES + l], sc_from[1*EXO_LANES + l], &sin_q1, &cos_q1);
      double sin_q2, cos_q2;
      const double carry_1 = state[2*EXO_LANES + l] - x_from[2*EXO_LANES + l];
      exo_carry(carry_1, sc_from[2*EXO_LANES + l], sc_from[3*EXO_LANES + l], &sin_q2, &cos_q2);
      double sin_qhat1, cos_qhat1;
      const double carry_2 = state[4*EXO_LANES + l] - x_from[4*EXO_LANES + l];
      exo_carry(carry_2, sc_from[4*EXO_LANES + l], sc_from[5*EXO_LANES + l], &sin_qhat1, &cos_qhat1);
      double sin_qhat2, cos_qhat2;
      const double carry_3 = state[6*EXO_LANES + l] - x_from[6*EXO_LANES + l];
      exo_carry(carry_3, sc_from[6*EXO_LANES + l], sc_from[7*EXO_LANES + l], &sin_qhat2, &cos_qhat2);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      sc[4*EXO_LANES + l] = sin_qhat1;
      sc[5*EXO_LANES + l] = cos_qhat1;
      sc[6*EXO_LANES + l] = sin_qhat2;
      sc[7*EXO_LANES + l] = cos_qhat2;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX && fabs(carry_2) <= EXO_SERIES_MAX && fabs(carry_3) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M2_2 = pc[40*EXO_LANES + l], par1 = pc[28*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*par1 + pc[29*EXO_LANES + l] + sin_q2*pc[26*EXO_LANES + l];
      const double M1_2 = -plant_q_R1_2;
      const double plant_q_R1_1 = pc[30*EXO_LANES + l] + 2*plant_q_R1_2;
      const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double friction_fc1 = pc[9*EXO_LANES + l], x24 = pc[21*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[50*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[52*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x25 = pc[11*EXO_LANES + l]*q1_del1 + pc[19*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[51*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[53*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x27 = pc[12*EXO_LANES + l]*q1_del2 + pc[20*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x28 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x26 = cos_q1_m_q2*plant_l2;
      const double x31 = pc[8*EXO_LANES + l] + x25*(cos_q1*plant_l1 + x26) + x27*(plant_l1*sin_q1 + x28);
      const double plant_q_A1_2 = cos_q2*pc[27*EXO_LANES + l] + par1*sin_q2;
      const double q2dot = state[3*EXO_LANES + l];
      const double plant_q_w2 = q1dot - q2dot;
      const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
      const double plant_q_wsq1 = q1dot*q1dot;
      const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
      const double plant_g = pc[2*EXO_LANES + l];
      const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[25*EXO_LANES + l] + pc[23*EXO_LANES + l]*sin_q1_m_q2);
      const double plant_q_Gsum1 = plant_g*(cos_q1*pc[24*EXO_LANES + l] + pc[22*EXO_LANES + l]*sin_q1) + plant_q_Gsum2;
      const double ctrl_g = pc[3*EXO_LANES + l];
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
      const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*pc[34*EXO_LANES + l] + pc[32*EXO_LANES + l]*sin_qhat1_m_qhat2);
      const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*pc[33*EXO_LANES + l] + pc[31*EXO_LANES + l]*sin_qhat1) + ctrl_qhat_Gsum2;
      const double q1d_ddot = ref[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double x6 = -what1;
      const double x7 = pc[6*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x6);
      const double x8 = -state[4*EXO_LANES + l];
      const double x9 = pc[5*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x8);
      const double x10 = q1d_ddot - x7 - x9;
      const double q2d_ddot = ref[5*EXO_LANES + l], what2 = state[7*EXO_LANES + l];
      const double x1 = -what2;
      const double x11 = pc[14*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x1);
      const double x12 = -state[6*EXO_LANES + l];
      const double x13 = pc[13*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x12);
      const double x14 = q2d_ddot - x11 - x13;
      const double par4 = pc[37*EXO_LANES + l];
      const double ctrl_qhat_R1_2 = cos_qhat2*par4 + pc[38*EXO_LANES + l] + sin_qhat2*pc[35*EXO_LANES + l];
      const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 + pc[39*EXO_LANES + l];
      const double ctrl_qhat_A1_2 = cos_qhat2*pc[36*EXO_LANES + l] + par4*sin_qhat2;
      const double ctrl_qhat_w2 = what1 + x1;
      const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
      const double ctrl_qhat_wsq1 = what1*what1;
      const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1;
      const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_csum2;
      const double Mc1_2 = -ctrl_qhat_R1_2;
      const double x5 = pc[7*EXO_LANES + l]*(ctrl_qhat_R1_1*what1 + Mc1_2*what2 - state[8*EXO_LANES + l]);
      const double x15 = ctrl_qhat_R1_1*x10 + Mc1_2*x14 + ctrl_qhat_csum1 - x5;
      const double x16 = ctrl_qhat_Gsum1 + x15;
      const double x17 = fmin(fmax(x16, pc[42*EXO_LANES + l]), pc[10*EXO_LANES + l]);
      const double x18 = -x17;
      const double x32 = -plant_q_Gsum1 - plant_q_csum1 + on*x31 + pc[43*EXO_LANES + l]*q1dot - x18 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x24)
      ));
      const double friction_fc2 = pc[17*EXO_LANES + l];
      const double x29 = pc[16*EXO_LANES + l] - x25*x26 - x27*x28;
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double Gc_2 = -ctrl_qhat_Gsum2;
      const double Mc2_2 = pc[41*EXO_LANES + l];
      const double x19 = pc[15*EXO_LANES + l]*(Mc1_2*what1 + Mc2_2*what2 - state[9*EXO_LANES + l]);
      const double cc_2 = -ctrl_qhat_csum2;
      const double x20 = Mc1_2*x10 + Mc2_2*x14 + cc_2 - x19;
      const double x21 = Gc_2 + x20;
      const double x22 = fmin(fmax(x21, pc[44*EXO_LANES + l]), pc[18*EXO_LANES + l]);
      const double x23 = -x22;
      const double x30 = -G_2 - c_2 + on*x29 + pc[45*EXO_LANES + l]*q2dot - x23 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x24)
      ));
      const double M_x0_1 = M_idet*(-M1_2*x30 + M2_2*x32);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(plant_q_R1_1*x30 - M1_2*x32);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double x35 = -state[0*EXO_LANES + l] - x8;
      dx[4*EXO_LANES + l] = pc[46*EXO_LANES + l]*x35 - x6;
      const double hgo_uses_tauhat = pc[4*EXO_LANES + l];
      const double Mc_det = ctrl_qhat_R1_1*Mc2_2 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double Mc_x0_1 = Mc_idet*(-Mc1_2*x19 + Mc2_2*x5);
      const double excess1 = x16 + x18;
      const double x34 = -excess1 - x5;
      const double excess2 = x21 + x23;
      const double x33 = -excess2 - x19;
      const double Mc_x1_1 = Mc_idet*(-Mc1_2*x33 + Mc2_2*x34);
      dx[5*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + pc[47*EXO_LANES + l]*x35 + q1d_ddot - x7 - x9;
      const double x36 = -state[2*EXO_LANES + l] - x12;
      dx[6*EXO_LANES + l] = pc[48*EXO_LANES + l]*x36 - x1;
      const double Mc_x0_2 = Mc_idet*(ctrl_qhat_R1_1*x19 - Mc1_2*x5);
      const double Mc_x1_2 = Mc_idet*(ctrl_qhat_R1_1*x33 - Mc1_2*x34);
      dx[7*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + pc[49*EXO_LANES + l]*x36 + q2d_ddot - x11 - x13;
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
void exo2_lanes_hgo_do_momentum_paper(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      double sin_q1, cos_q1;
      const double carry_0 = state[0*EXO_LANES + l] - x_from[0*EXO_LANES + l];
      exo_carry(carry_0, sc_from[0*EXO_LANES + l], sc_from[1*EXO_LANES + l], &sin_q1, &cos_q1);
      double sin_q2, cos_q2;
      const double carry_1 = state[2*EXO_LANES + l] - x_from[2*EXO_LANES + l];
      exo_carry(carry_1, sc_from[2*EXO_LANES + l], sc_from[3*EXO_LANES + l], &sin_q2, &cos_q2);
      double sin_qhat1, cos_qhat1;
      const double carry_2 = state[4*EXO_LANES + l] - x_from[4*EXO_LANES + l];
      exo_carry(carry_2, sc_from[4*EXO_LANES + l], sc_from[5*EXO_LANES + l], &sin_qhat1, &cos_qhat1);
      double sin_qhat2, cos_qhat2;
      const double carry_3 = state[6*EXO_LANES + l] - x_from[6*EXO_LANES + l];
      exo_carry(carry_3, sc_from[6*EXO_LANES + l], sc_from[7*EXO_LANES + l], &sin_qhat2, &cos_qhat2);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      sc[4*EXO_LANES + l] = sin_qhat1;
      sc[5*EXO_LANES + l] = cos_qhat1;
      sc[6*EXO_LANES + l] = sin_qhat2;
      sc[7*EXO_LANES + l] = cos_qhat2;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX && fabs(carry_2) <= EXO_SERIES_MAX && fabs(carry_3) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M2_2 = pc[26*EXO_LANES + l], x1 = pc[16*EXO_LANES + l];
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + pc[17*EXO_LANES + l];
      const double M1_1 = pc[25*EXO_LANES + l] + 2*x2;
      const double M_det = M1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double x14 = plant_l1*sin_q1;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[39*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[41*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x29 = pc[8*EXO_LANES + l]*q1_del1 + pc[14*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[40*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[42*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x31 = pc[9*EXO_LANES + l]*q1_del2 + pc[15*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x32 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x30 = cos_q1_m_q2*plant_l2;
      const double x47 = on*(pc[7*EXO_LANES + l] + x29*(cos_q1*plant_l1 + x30) + x31*(x14 + x32));
      const double q2dot = state[3*EXO_LANES + l];
      const double x8 = q2dot*q2dot;
      const double x9 = sin_q2*x1;
      const double x10 = cos_q2*pc[20*EXO_LANES + l];
      const double x11 = 2*q1dot*q2dot;
      const double c_1 = x10*x11 - x10*x8 - x11*x9 + x8*x9;
      const double x13 = pc[23*EXO_LANES + l]*sin_q1_m_q2;
      const double G_1 = pc[30*EXO_LANES + l]*x14 + pc[31*EXO_LANES + l]*sin_q1 + x13;
      const double x23 = pc[2*EXO_LANES + l]*sin_qhat1;
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double x24 = pc[24*EXO_LANES + l]*sin_qhat1_m_qhat2;
      const double Gc_1 = pc[33*EXO_LANES + l]*x23 + pc[21*EXO_LANES + l]*x23 + x24;
      const double q1d_ddot = ref[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double x34 = -what1;
      const double x35 = pc[5*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x34);
      const double x36 = -state[4*EXO_LANES + l];
      const double x37 = pc[4*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x36);
      const double x38 = q1d_ddot - x35 - x37;
      const double q2d_ddot = ref[5*EXO_LANES + l], what2 = state[7*EXO_LANES + l];
      const double x39 = -what2;
      const double x40 = pc[11*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x39);
      const double x41 = -state[6*EXO_LANES + l];
      const double x42 = pc[10*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x41);
      const double x43 = q2d_ddot - x40 - x42;
      const double x5 = pc[18*EXO_LANES + l];
      const double x6 = cos_qhat2*x5;
      const double Mc1_1 = pc[27*EXO_LANES + l] + 2*x6;
      const double Mc1_2 = x6 + pc[19*EXO_LANES + l];
      const double x25 = pc[6*EXO_LANES + l]*(Mc1_1*what1 + Mc1_2*what2 - state[8*EXO_LANES + l]);
      const double x15 = what2*what2;
      const double x16 = sin_qhat2*x5;
      const double x18 = cos_qhat2*pc[22*EXO_LANES + l];
      const double x19 = what2*x18;
      const double x20 = 2*what1;
      const double x21 = what2*x16;
      const double cc_1 = x15*x16 - x15*x18 + x19*x20 - x20*x21;
      const double x48 = Mc1_1*x38 + Mc1_2*x43 + cc_1 - x25;
      const double x49 = Gc_1 + x48;
      const double x50 = -G_1 - c_1 + x47 + x49;
      const double x33 = on*(pc[13*EXO_LANES + l] - x29*x30 - x31*x32);
      const double x12 = q1dot*q1dot;
      const double c_2 = pc[29*EXO_LANES + l]*sin_q2*x12 - x10*x12;
      const double Mc2_2 = pc[28*EXO_LANES + l];
      const double x26 = pc[12*EXO_LANES + l]*(Mc1_2*what1 + Mc2_2*what2 - state[9*EXO_LANES + l]);
      const double x22 = what1*what1;
      const double cc_2 = pc[32*EXO_LANES + l]*sin_qhat2*x22 - x18*x22;
      const double x44 = Mc1_2*x38 + Mc2_2*x43 + cc_2 - x26;
      const double x45 = x24 + x44;
      const double x46 = -x13 - c_2 + x33 + x45;
      const double M_x0_1 = M_idet*(-M1_2*x46 + M2_2*x50);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x46 - M1_2*x50);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double x51 = -state[0*EXO_LANES + l] - x36;
      dx[4*EXO_LANES + l] = pc[35*EXO_LANES + l]*x51 - x34;
      const double hgo_uses_tauhat = pc[3*EXO_LANES + l];
      const double Mc_det = Mc1_1*Mc2_2 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double x27 = Mc1_2*x26 + pc[34*EXO_LANES + l]*x25;
      const double Mc_x0_1 = -Mc_idet*x27;
      const double Mc_x1_1 = Mc_idet*x27;
      dx[5*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + pc[36*EXO_LANES + l]*x51 + q1d_ddot - x35 - x37;
      const double x52 = -state[2*EXO_LANES + l] - x41;
      dx[6*EXO_LANES + l] = pc[37*EXO_LANES + l]*x52 - x39;
      const double x28 = Mc1_1*x26 - Mc1_2*x25;
      const double Mc_x0_2 = Mc_idet*x28;
      const double Mc_x1_2 = -Mc_idet*x28;
      dx[7*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + pc[38*EXO_LANES + l]*x52 + q2d_ddot - x40 - x42;
      const double x53 = -what1*x16 + what1*x18;
      dx[8*EXO_LANES + l] = what1*(x19 - x21) - what2*x53 + x25 + x48;
      dx[9*EXO_LANES + l] = what1*(-x19 + x21 + x53) + x26 + x44;
   }
}


/* closed loop, with plant friction and actuator limit, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2
 */
void exo2_lanes_hgo_do_momentum_paper_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      double sin_q1, cos_q1;
      const double carry_0 = state[0*EXO_LANES + l] - x_from[0*EXO_LANES + l];
      exo_carry(carry_0, sc_from[0*EXO_LANES + l], sc_from[1*EXO_LANES + l], &sin_q1, &cos_q1);
      double sin_q2, cos_q2;
      const double carry_1 = state[2*EXO_LANES + l] - x_from[2*EXO_LANES + l];
      exo_carry(carry_1, sc_from[2*EXO_LANES + l], sc_from[3*EXO_LANES + l], &sin_q2, &cos_q2);
      double sin_qhat1, cos_qhat1;
      const double carry_2 = state[4*EXO_LANES + l] - x_from[4*EXO_LANES + l];
      exo_carry(carry_2, sc_from[4*EXO_LANES + l], sc_from[5*EXO_LANES + l], &sin_qhat1, &cos_qhat1);
      double sin_qhat2, cos_qhat2;
      const double carry_3 = state[6*EXO_LANES + l] - x_from[6*EXO_LANES + l];
      exo_carry(carry_3, sc_from[6*EXO_LANES + l], sc_from[7*EXO_LANES + l], &sin_qhat2, &cos_qhat2);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      sc[4*EXO_LANES + l] = sin_qhat1;
      sc[5*EXO_LANES + l] = cos_qhat1;
      sc[6*EXO_LANES + l] = sin_qhat2;
      sc[7*EXO_LANES + l] = cos_qhat2;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX && fabs(carry_2) <= EXO_SERIES_MAX && fabs(carry_3) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M2_2 = pc[31*EXO_LANES + l], x1 = pc[20*EXO_LANES + l];
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + pc[21*EXO_LANES + l];
      const double M1_1 = pc[30*EXO_LANES + l] + 2*x2;
      const double M_det = M1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double friction_fc1 = pc[8*EXO_LANES + l], x45 = pc[27*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double x14 = plant_l1*sin_q1;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[47*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[49*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x46 = pc[10*EXO_LANES + l]*q1_del1 + pc[18*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[48*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[50*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x48 = pc[11*EXO_LANES + l]*q1_del2 + pc[19*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x49 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x47 = cos_q1_m_q2*plant_l2;
      const double x52 = pc[7*EXO_LANES + l] + x46*(cos_q1*plant_l1 + x47) + x48*(x14 + x49);
      const double q2dot = state[3*EXO_LANES + l];
      const double x8 = q2dot*q2dot;
      const double x9 = sin_q2*x1;
      const double x10 = cos_q2*pc[24*EXO_LANES + l];
      const double x11 = 2*q1dot*q2dot;
      const double c_1 = x10*x11 - x10*x8 - x11*x9 + x8*x9;
      const double x13 = pc[28*EXO_LANES + l]*sin_q1_m_q2;
      const double G_1 = pc[35*EXO_LANES + l]*x14 + pc[36*EXO_LANES + l]*sin_q1 + x13;
      const double x23 = pc[2*EXO_LANES + l]*sin_qhat1;
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double x24 = pc[29*EXO_LANES + l]*sin_qhat1_m_qhat2;
      const double Gc_1 = pc[38*EXO_LANES + l]*x23 + pc[25*EXO_LANES + l]*x23 + x24;
      const double q1d_ddot = ref[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double x26 = -what1;
      const double x27 = pc[5*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x26);
      const double x28 = -state[4*EXO_LANES + l];
      const double x29 = pc[4*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x28);
      const double x30 = q1d_ddot - x27 - x29;
      const double q2d_ddot = ref[5*EXO_LANES + l], what2 = state[7*EXO_LANES + l];
      const double x31 = -what2;
      const double x32 = pc[13*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x31);
      const double x33 = -state[6*EXO_LANES + l];
      const double x34 = pc[12*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x33);
      const double x35 = q2d_ddot - x32 - x34;
      const double x5 = pc[22*EXO_LANES + l];
      const double x6 = cos_qhat2*x5;
      const double Mc1_1 = pc[32*EXO_LANES + l] + 2*x6;
      const double Mc1_2 = x6 + pc[23*EXO_LANES + l];
      const double x25 = pc[6*EXO_LANES + l]*(Mc1_1*what1 + Mc1_2*what2 - state[8*EXO_LANES + l]);
      const double x15 = what2*what2;
      const double x16 = sin_qhat2*x5;
      const double x18 = cos_qhat2*pc[26*EXO_LANES + l];
      const double x19 = what2*x18;
      const double x20 = 2*what1;
      const double x21 = what2*x16;
      const double cc_1 = x15*x16 - x15*x18 + x19*x20 - x20*x21;
      const double x36 = Mc1_1*x30 + Mc1_2*x35 + cc_1 - x25;
      const double x37 = Gc_1 + x36;
      const double x38 = fmin(fmax(x37, pc[39*EXO_LANES + l]), pc[9*EXO_LANES + l]);
      const double x39 = -x38;
      const double x53 = -G_1 - c_1 + on*x52 + pc[40*EXO_LANES + l]*q1dot - x39 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x45)
      ));
      const double friction_fc2 = pc[16*EXO_LANES + l];
      const double x50 = pc[15*EXO_LANES + l] - x46*x47 - x48*x49;
      const double x12 = q1dot*q1dot;
      const double c_2 = pc[34*EXO_LANES + l]*sin_q2*x12 - x10*x12;
      const double Mc2_2 = pc[33*EXO_LANES + l];
      const double x40 = pc[14*EXO_LANES + l]*(Mc1_2*what1 + Mc2_2*what2 - state[9*EXO_LANES + l]);
      const double x22 = what1*what1;
      const double cc_2 = pc[37*EXO_LANES + l]*sin_qhat2*x22 - x18*x22;
      const double x41 = Mc1_2*x30 + Mc2_2*x35 + cc_2 - x40;
      const double x42 = x24 + x41;
      const double x43 = fmin(fmax(x42, pc[41*EXO_LANES + l]), pc[17*EXO_LANES + l]);
      const double x44 = -x43;
      const double x51 = -x13 - c_2 + on*x50 + pc[42*EXO_LANES + l]*q2dot - x44 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x45)
      ));
      const double M_x0_1 = M_idet*(-M1_2*x51 + M2_2*x53);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x51 - M1_2*x53);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double x56 = -state[0*EXO_LANES + l] - x28;
      dx[4*EXO_LANES + l] = pc[43*EXO_LANES + l]*x56 - x26;
      const double hgo_uses_tauhat = pc[3*EXO_LANES + l];
      const double Mc_det = Mc1_1*Mc2_2 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double Mc_x0_1 = Mc_idet*(-Mc1_2*x40 + Mc2_2*x25);
      const double excess1 = x37 + x39;
      const double x55 = -excess1 - x25;
      const double excess2 = x42 + x44;
      const double x54 = -excess2 - x40;
      const double Mc_x1_1 = Mc_idet*(-Mc1_2*x54 + Mc2_2*x55);
      dx[5*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + pc[44*EXO_LANES + l]*x56 + q1d_ddot - x27 - x29;
      const double x57 = -state[2*EXO_LANES + l] - x33;
      dx[6*EXO_LANES + l] = pc[45*EXO_LANES + l]*x57 - x31;
      const double Mc_x0_2 = Mc_idet*(Mc1_1*x40 - Mc1_2*x25);
      const double Mc_x1_2 = Mc_idet*(Mc1_1*x54 - Mc1_2*x55);
      dx[7*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + pc[46*EXO_LANES + l]*x57 + q2d_ddot - x32 - x34;
      const double x58 = -what1*x16 + what1*x18;
      dx[8*EXO_LANES + l] = -excess1 + what1*(x19 - x21) - what2*x58 + x25 + x36;
      dx[9*EXO_LANES + l] = -excess2 + what1*(-x19 + x21 + x58) + x40 + x41;
   }
}
