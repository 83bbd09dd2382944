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
      const double M2_2 = pc[20*EXO_LANES + l], x1 = pc[9*EXO_LANES + l];
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + pc[10*EXO_LANES + l];
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double x13 = plant_l1*sin_q1;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[29*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[31*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x17 = pc[4*EXO_LANES + l]*q1_del1 + pc[7*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[30*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[32*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x19 = pc[5*EXO_LANES + l]*q1_del2 + pc[8*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x20 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x18 = cos_q1_m_q2*plant_l2;
      const double x26 = on*(pc[3*EXO_LANES + l] + x17*(cos_q1*plant_l1 + x18) + x19*(x13 + x20));
      const double x8 = sin_q2*x1;
      const double q2dot = state[3*EXO_LANES + l];
      const double x9 = 2*q1dot*q2dot;
      const double x10 = q2dot*q2dot;
      const double c_1 = pc[23*EXO_LANES + l]*sin_q2*x10 - x8*x9;
      const double x12 = pc[17*EXO_LANES + l]*sin_q1_m_q2;
      const double G_1 = pc[25*EXO_LANES + l]*sin_q1 + pc[24*EXO_LANES + l]*x13 + x12;
      const double x22 = pc[13*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) + pc[14*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x23 = pc[15*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) + pc[16*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double x5 = pc[11*EXO_LANES + l];
      const double x6 = cos_q2*x5;
      const double Mc1_1 = pc[21*EXO_LANES + l] + 2*x6;
      const double Mc1_2 = x6 + pc[12*EXO_LANES + l];
      const double x14 = sin_q2*x5;
      const double cc_1 = pc[26*EXO_LANES + l]*sin_q2*x10 - x14*x9;
      const double x15 = pc[2*EXO_LANES + l]*sin_q1;
      const double x16 = pc[18*EXO_LANES + l]*sin_q1_m_q2;
      const double Gc_1 = pc[27*EXO_LANES + l]*x15 + pc[28*EXO_LANES + l]*x15 + x16;
      const double x27 = Gc_1 + Mc1_1*x22 + Mc1_2*x23 + cc_1;
      const double x28 = -G_1 - c_1 + x26 + x27;
      const double x21 = on*(pc[6*EXO_LANES + l] - x17*x18 - x19*x20);
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double cc_2 = x11*x14;
      const double x24 = x16 + Mc1_2*x22 + pc[22*EXO_LANES + l]*x23 + cc_2;
      const double x25 = -x12 - c_2 + x21 + x24;
      const double M1_1 = pc[19*EXO_LANES + l] + 2*x2;
      const double M_det = M1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x25 + M2_2*x28);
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
      const double M2_2 = pc[25*EXO_LANES + l], x1 = pc[13*EXO_LANES + l];
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + pc[14*EXO_LANES + l];
      const double friction_fc1 = pc[4*EXO_LANES + l], x17 = pc[17*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double x13 = plant_l1*sin_q1;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[38*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[40*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x18 = pc[6*EXO_LANES + l]*q1_del1 + pc[11*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[39*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[41*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x20 = pc[7*EXO_LANES + l]*q1_del2 + pc[12*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x21 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x19 = cos_q1_m_q2*plant_l2;
      const double x27 = pc[3*EXO_LANES + l] + x18*(cos_q1*plant_l1 + x19) + x20*(x13 + x21);
      const double x8 = sin_q2*x1;
      const double q2dot = state[3*EXO_LANES + l];
      const double x9 = 2*q1dot*q2dot;
      const double x10 = q2dot*q2dot;
      const double c_1 = pc[28*EXO_LANES + l]*sin_q2*x10 - x8*x9;
      const double x12 = pc[22*EXO_LANES + l]*sin_q1_m_q2;
      const double G_1 = pc[30*EXO_LANES + l]*sin_q1 + pc[29*EXO_LANES + l]*x13 + x12;
      const double x23 = pc[18*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) + pc[19*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x24 = pc[20*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) + pc[21*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double x5 = pc[15*EXO_LANES + l];
      const double x6 = cos_q2*x5;
      const double Mc1_1 = pc[26*EXO_LANES + l] + 2*x6;
      const double Mc1_2 = x6 + pc[16*EXO_LANES + l];
      const double x14 = sin_q2*x5;
      const double cc_1 = pc[31*EXO_LANES + l]*sin_q2*x10 - x14*x9;
      const double x15 = pc[2*EXO_LANES + l]*sin_q1;
      const double x16 = pc[23*EXO_LANES + l]*sin_q1_m_q2;
      const double Gc_1 = pc[32*EXO_LANES + l]*x15 + pc[33*EXO_LANES + l]*x15 + x16;
      const double x28 = fmin(fmax(Gc_1 + Mc1_1*x23 + Mc1_2*x24 + cc_1, pc[34*EXO_LANES + l]), pc[5*EXO_LANES + l]);
      const double x29 = -G_1 - c_1 + on*x27 + pc[35*EXO_LANES + l]*q1dot + x28 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x17)
      ));
      const double friction_fc2 = pc[9*EXO_LANES + l];
      const double x22 = pc[8*EXO_LANES + l] - x18*x19 - x20*x21;
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double cc_2 = x11*x14;
      const double x25 = fmin(fmax(x16 + Mc1_2*x23 + pc[27*EXO_LANES + l]*x24 + cc_2, pc[36*EXO_LANES + l]), pc[10*EXO_LANES + l]);
      const double x26 = -x12 - c_2 + on*x22 + pc[37*EXO_LANES + l]*q2dot + x25 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x17)
      ));
      const double M1_1 = pc[24*EXO_LANES + l] + 2*x2;
      const double M_det = M1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x26 + M2_2*x29);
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
      const double M2_2 = pc[22*EXO_LANES + l], x1 = pc[11*EXO_LANES + l];
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + pc[12*EXO_LANES + l];
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double x13 = plant_l1*sin_q1;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[33*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[35*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x17 = pc[5*EXO_LANES + l]*q1_del1 + pc[9*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[34*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[36*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x19 = pc[6*EXO_LANES + l]*q1_del2 + pc[10*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x20 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x18 = cos_q1_m_q2*plant_l2;
      const double x28 = on*(pc[4*EXO_LANES + l] + x17*(cos_q1*plant_l1 + x18) + x19*(x13 + x20));
      const double x8 = sin_q2*x1;
      const double q2dot = state[3*EXO_LANES + l];
      const double x9 = 2*q1dot*q2dot;
      const double x10 = q2dot*q2dot;
      const double c_1 = pc[25*EXO_LANES + l]*sin_q2*x10 - x8*x9;
      const double x12 = pc[19*EXO_LANES + l]*sin_q1_m_q2;
      const double G_1 = pc[27*EXO_LANES + l]*sin_q1 + pc[26*EXO_LANES + l]*x13 + x12;
      const double x22 = pc[3*EXO_LANES + l]*q1dot + state[4*EXO_LANES + l];
      const double x23 = pc[15*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) + pc[16*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l] - x22;
      const double x24 = pc[7*EXO_LANES + l]*q2dot + state[5*EXO_LANES + l];
      const double x25 = pc[17*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) + pc[18*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l] - x24;
      const double x5 = pc[13*EXO_LANES + l];
      const double x6 = cos_q2*x5;
      const double Mc1_1 = pc[23*EXO_LANES + l] + 2*x6;
      const double Mc1_2 = x6 + pc[14*EXO_LANES + l];
      const double x14 = sin_q2*x5;
      const double cc_1 = pc[28*EXO_LANES + l]*sin_q2*x10 - x14*x9;
      const double x15 = pc[2*EXO_LANES + l]*sin_q1;
      const double x16 = pc[20*EXO_LANES + l]*sin_q1_m_q2;
      const double Gc_1 = pc[29*EXO_LANES + l]*x15 + pc[30*EXO_LANES + l]*x15 + x16;
      const double x29 = Gc_1 + Mc1_1*x23 + Mc1_2*x25 + cc_1;
      const double x30 = -G_1 - c_1 + x28 + x29;
      const double x21 = on*(pc[8*EXO_LANES + l] - x17*x18 - x19*x20);
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double cc_2 = x11*x14;
      const double x26 = x16 + Mc1_2*x23 + pc[24*EXO_LANES + l]*x25 + cc_2;
      const double x27 = -x12 - c_2 + x21 + x26;
      const double M1_1 = pc[21*EXO_LANES + l] + 2*x2;
      const double M_det = M1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x27 + M2_2*x30);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x27 - M1_2*x30);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double par14 = pc[31*EXO_LANES + l];
      dx[4*EXO_LANES + l] = par14*x22 + par14*x23;
      const double par15 = pc[32*EXO_LANES + l];
      dx[5*EXO_LANES + l] = par15*x24 + par15*x25;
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
      const double M2_2 = pc[27*EXO_LANES + l], x1 = pc[19*EXO_LANES + l];
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + pc[20*EXO_LANES + l];
      const double friction_fc1 = pc[7*EXO_LANES + l], x29 = pc[23*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double x13 = plant_l1*sin_q1;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[43*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[45*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x30 = pc[9*EXO_LANES + l]*q1_del1 + pc[17*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[44*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[46*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x32 = pc[10*EXO_LANES + l]*q1_del2 + pc[18*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x33 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x31 = cos_q1_m_q2*plant_l2;
      const double x36 = pc[6*EXO_LANES + l] + x30*(cos_q1*plant_l1 + x31) + x32*(x13 + x33);
      const double x8 = sin_q2*x1;
      const double q2dot = state[3*EXO_LANES + l];
      const double x9 = 2*q1dot*q2dot;
      const double x10 = q2dot*q2dot;
      const double c_1 = pc[30*EXO_LANES + l]*sin_q2*x10 - x8*x9;
      const double x12 = pc[24*EXO_LANES + l]*sin_q1_m_q2;
      const double G_1 = pc[31*EXO_LANES + l]*x13 + pc[32*EXO_LANES + l]*sin_q1 + x12;
      const double x17 = pc[5*EXO_LANES + l]*q1dot + state[4*EXO_LANES + l];
      const double x18 = pc[4*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) + pc[3*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) - ref[4*EXO_LANES + l] + x17;
      const double x19 = -x18;
      const double x20 = pc[13*EXO_LANES + l]*q2dot + state[5*EXO_LANES + l];
      const double x21 = pc[12*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) + pc[11*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) - ref[5*EXO_LANES + l] + x20;
      const double x22 = -x21;
      const double x5 = pc[21*EXO_LANES + l];
      const double x6 = cos_q2*x5;
      const double Mc1_1 = pc[28*EXO_LANES + l] + 2*x6;
      const double Mc1_2 = x6 + pc[22*EXO_LANES + l];
      const double x14 = sin_q2*x5;
      const double cc_1 = pc[33*EXO_LANES + l]*sin_q2*x10 - x14*x9;
      const double x15 = pc[2*EXO_LANES + l]*sin_q1;
      const double x16 = pc[25*EXO_LANES + l]*sin_q1_m_q2;
      const double Gc_1 = pc[34*EXO_LANES + l]*x15 + pc[35*EXO_LANES + l]*x15 + x16;
      const double x23 = Gc_1 + Mc1_1*x19 + Mc1_2*x22 + cc_1;
      const double x24 = fmin(fmax(x23, pc[36*EXO_LANES + l]), pc[8*EXO_LANES + l]);
      const double x25 = -x24;
      const double x37 = -G_1 - c_1 + on*x36 + pc[37*EXO_LANES + l]*q1dot - x25 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x29)
      ));
      const double friction_fc2 = pc[15*EXO_LANES + l];
      const double x34 = pc[14*EXO_LANES + l] - x30*x31 - x32*x33;
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double Mc2_2 = pc[29*EXO_LANES + l];
      const double cc_2 = x11*x14;
      const double x26 = x16 + Mc1_2*x19 + Mc2_2*x22 + cc_2;
      const double x27 = fmin(fmax(x26, pc[38*EXO_LANES + l]), pc[16*EXO_LANES + l]);
      const double x28 = -x27;
      const double x35 = -x12 - c_2 + on*x34 + pc[39*EXO_LANES + l]*q2dot - x28 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x29)
      ));
      const double M1_1 = pc[26*EXO_LANES + l] + 2*x2;
      const double M_det = M1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x35 + M2_2*x37);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x35 - M1_2*x37);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double par15 = pc[41*EXO_LANES + l];
      const double excess1 = x23 + x25;
      const double excess2 = x26 + x28;
      const double Mc_det = Mc1_1*Mc2_2 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double Mc_x0_1 = Mc_idet*(Mc1_2*excess2 + excess1*pc[40*EXO_LANES + l]);
      dx[4*EXO_LANES + l] = par15*x17 + par15*(Mc_x0_1 - x18);
      const double par16 = pc[42*EXO_LANES + l];
      const double Mc_x0_2 = Mc_idet*(-Mc1_1*excess2 + Mc1_2*excess1);
      dx[5*EXO_LANES + l] = par16*x20 + par16*(Mc_x0_2 - x21);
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
      const double M2_2 = pc[23*EXO_LANES + l], x1 = pc[16*EXO_LANES + l];
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + pc[17*EXO_LANES + l];
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double x10 = plant_l1*sin_q1;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[38*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[40*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x14 = pc[8*EXO_LANES + l]*q1_del1 + pc[14*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[39*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[41*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x16 = pc[9*EXO_LANES + l]*q1_del2 + pc[15*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x17 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x15 = cos_q1_m_q2*plant_l2;
      const double x31 = on*(pc[7*EXO_LANES + l] + x14*(cos_q1*plant_l1 + x15) + x16*(x10 + x17));
      const double q2dot = state[3*EXO_LANES + l];
      const double x8 = sin_q2*x1;
      const double c_1 = pc[26*EXO_LANES + l]*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
      const double x9 = pc[20*EXO_LANES + l]*sin_q1_m_q2;
      const double G_1 = pc[27*EXO_LANES + l]*x10 + pc[28*EXO_LANES + l]*sin_q1 + x9;
      const double what1 = state[5*EXO_LANES + l];
      const double x19 = -what1;
      const double x20 = -state[4*EXO_LANES + l];
      const double x21 = pc[6*EXO_LANES + l]*what1 + state[8*EXO_LANES + l];
      const double x22 = pc[5*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x19) + pc[4*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x20) - ref[4*EXO_LANES + l] + x21;
      const double x23 = -x22;
      const double what2 = state[7*EXO_LANES + l];
      const double x24 = -what2;
      const double x25 = -state[6*EXO_LANES + l];
      const double x26 = pc[12*EXO_LANES + l]*what2 + state[9*EXO_LANES + l];
      const double x27 = pc[11*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x24) + pc[10*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x25) - ref[5*EXO_LANES + l] + x26;
      const double x28 = -x27;
      const double x5 = pc[18*EXO_LANES + l];
      const double x6 = cos_qhat2*x5;
      const double Mc1_1 = pc[24*EXO_LANES + l] + 2*x6;
      const double Mc1_2 = x6 + pc[19*EXO_LANES + l];
      const double x11 = sin_qhat2*x5;
      const double cc_1 = pc[29*EXO_LANES + l]*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
      const double x12 = pc[2*EXO_LANES + l]*sin_qhat1;
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double x13 = pc[21*EXO_LANES + l]*sin_qhat1_m_qhat2;
      const double Gc_1 = pc[30*EXO_LANES + l]*x12 + pc[31*EXO_LANES + l]*x12 + x13;
      const double x32 = Gc_1 + Mc1_1*x23 + Mc1_2*x28 + cc_1;
      const double x33 = -G_1 - c_1 + x31 + x32;
      const double x18 = on*(pc[13*EXO_LANES + l] - x14*x15 - x16*x17);
      const double c_2 = x8*(q1dot*q1dot);
      const double cc_2 = x11*(what1*what1);
      const double x29 = x13 + Mc1_2*x23 + pc[25*EXO_LANES + l]*x28 + cc_2;
      const double x30 = -x9 - c_2 + x18 + x29;
      const double M1_1 = pc[22*EXO_LANES + l] + 2*x2;
      const double M_det = M1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x30 + M2_2*x33);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x30 - M1_2*x33);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double x34 = -state[0*EXO_LANES + l] - x20;
      dx[4*EXO_LANES + l] = pc[32*EXO_LANES + l]*x34 - x19;
      const double hgo_uses_tauhat = pc[3*EXO_LANES + l];
      dx[5*EXO_LANES + l] = hgo_uses_tauhat*x21 + pc[33*EXO_LANES + l]*x34 - x22;
      const double x35 = -state[2*EXO_LANES + l] - x25;
      dx[6*EXO_LANES + l] = pc[34*EXO_LANES + l]*x35 - x24;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x26 + pc[35*EXO_LANES + l]*x35 - x27;
      const double par14 = pc[36*EXO_LANES + l];
      dx[8*EXO_LANES + l] = par14*x21 + par14*x23;
      const double par15 = pc[37*EXO_LANES + l];
      dx[9*EXO_LANES + l] = par15*x26 + par15*x28;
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
      const double M2_2 = pc[28*EXO_LANES + l], x1 = pc[20*EXO_LANES + l];
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + pc[21*EXO_LANES + l];
      const double friction_fc1 = pc[8*EXO_LANES + l], x30 = pc[24*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double x10 = plant_l1*sin_q1;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[48*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[50*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x31 = pc[10*EXO_LANES + l]*q1_del1 + pc[18*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[49*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[51*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x33 = pc[11*EXO_LANES + l]*q1_del2 + pc[19*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x34 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x32 = cos_q1_m_q2*plant_l2;
      const double x37 = pc[7*EXO_LANES + l] + x31*(cos_q1*plant_l1 + x32) + x33*(x10 + x34);
      const double q2dot = state[3*EXO_LANES + l];
      const double x8 = sin_q2*x1;
      const double c_1 = pc[31*EXO_LANES + l]*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
      const double x9 = pc[25*EXO_LANES + l]*sin_q1_m_q2;
      const double G_1 = pc[32*EXO_LANES + l]*x10 + pc[33*EXO_LANES + l]*sin_q1 + x9;
      const double what1 = state[5*EXO_LANES + l];
      const double x14 = -what1;
      const double x15 = -state[4*EXO_LANES + l];
      const double x16 = pc[6*EXO_LANES + l]*what1 + state[8*EXO_LANES + l];
      const double x17 = pc[5*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x14) + pc[4*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x15) - ref[4*EXO_LANES + l] + x16;
      const double x18 = -x17;
      const double what2 = state[7*EXO_LANES + l];
      const double x19 = -what2;
      const double x20 = -state[6*EXO_LANES + l];
      const double x21 = pc[14*EXO_LANES + l]*what2 + state[9*EXO_LANES + l];
      const double x22 = pc[13*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x19) + pc[12*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x20) - ref[5*EXO_LANES + l] + x21;
      const double x23 = -x22;
      const double x5 = pc[22*EXO_LANES + l];
      const double x6 = cos_qhat2*x5;
      const double Mc1_1 = pc[29*EXO_LANES + l] + 2*x6;
      const double Mc1_2 = x6 + pc[23*EXO_LANES + l];
      const double x11 = sin_qhat2*x5;
      const double cc_1 = pc[34*EXO_LANES + l]*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
      const double x12 = pc[2*EXO_LANES + l]*sin_qhat1;
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double x13 = pc[26*EXO_LANES + l]*sin_qhat1_m_qhat2;
      const double Gc_1 = pc[35*EXO_LANES + l]*x12 + pc[36*EXO_LANES + l]*x12 + x13;
      const double x24 = Gc_1 + Mc1_1*x18 + Mc1_2*x23 + cc_1;
      const double x25 = fmin(fmax(x24, pc[37*EXO_LANES + l]), pc[9*EXO_LANES + l]);
      const double x26 = -x25;
      const double x38 = -G_1 - c_1 + on*x37 + pc[38*EXO_LANES + l]*q1dot - x26 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x30)
      ));
      const double friction_fc2 = pc[16*EXO_LANES + l];
      const double x35 = pc[15*EXO_LANES + l] - x31*x32 - x33*x34;
      const double c_2 = x8*(q1dot*q1dot);
      const double Mc2_2 = pc[30*EXO_LANES + l];
      const double cc_2 = x11*(what1*what1);
      const double x27 = x13 + Mc1_2*x18 + Mc2_2*x23 + cc_2;
      const double x28 = fmin(fmax(x27, pc[39*EXO_LANES + l]), pc[17*EXO_LANES + l]);
      const double x29 = -x28;
      const double x36 = -x9 - c_2 + on*x35 + pc[40*EXO_LANES + l]*q2dot - x29 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x30)
      ));
      const double M1_1 = pc[27*EXO_LANES + l] + 2*x2;
      const double M_det = M1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(-M1_2*x36 + M2_2*x38);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x36 - M1_2*x38);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double x41 = -state[0*EXO_LANES + l] - x15;
      dx[4*EXO_LANES + l] = pc[42*EXO_LANES + l]*x41 - x14;
      const double hgo_uses_tauhat = pc[3*EXO_LANES + l];
      const double excess1 = x24 + x26;
      const double excess2 = x27 + x29;
      const double Mc_det = Mc1_1*Mc2_2 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double x39 = Mc_idet*(Mc1_2*excess2 + excess1*pc[41*EXO_LANES + l]);
      dx[5*EXO_LANES + l] = x39 + hgo_uses_tauhat*x16 + pc[43*EXO_LANES + l]*x41 - x17;
      const double x42 = -state[2*EXO_LANES + l] - x20;
      dx[6*EXO_LANES + l] = pc[44*EXO_LANES + l]*x42 - x19;
      const double x40 = Mc_idet*(-Mc1_1*excess2 + Mc1_2*excess1);
      dx[7*EXO_LANES + l] = x40 + hgo_uses_tauhat*x21 + pc[45*EXO_LANES + l]*x42 - x22;
      const double par19 = pc[46*EXO_LANES + l];
      dx[8*EXO_LANES + l] = par19*x16 + par19*(x39 - x17);
      const double par20 = pc[47*EXO_LANES + l];
      dx[9*EXO_LANES + l] = par20*x21 + par20*(x40 - x22);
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
      const double M2_2 = pc[22*EXO_LANES + l], x1 = pc[11*EXO_LANES + l];
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + pc[12*EXO_LANES + l];
      const double M1_1 = pc[21*EXO_LANES + l] + 2*x2;
      const double M_det = M1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double x13 = plant_l1*sin_q1;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[31*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[33*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x19 = pc[5*EXO_LANES + l]*q1_del1 + pc[9*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[32*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[34*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x21 = pc[6*EXO_LANES + l]*q1_del2 + pc[10*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x22 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x20 = cos_q1_m_q2*plant_l2;
      const double x29 = on*(pc[4*EXO_LANES + l] + x19*(cos_q1*plant_l1 + x20) + x21*(x13 + x22));
      const double q2dot = state[3*EXO_LANES + l];
      const double x8 = sin_q2*x1;
      const double x9 = 2*q1dot;
      const double x10 = q2dot*q2dot;
      const double c_1 = pc[25*EXO_LANES + l]*sin_q2*x10 - q2dot*x8*x9;
      const double x12 = pc[19*EXO_LANES + l]*sin_q1_m_q2;
      const double G_1 = pc[27*EXO_LANES + l]*sin_q1 + pc[26*EXO_LANES + l]*x13 + x12;
      const double x15 = pc[2*EXO_LANES + l]*sin_q1;
      const double x16 = pc[20*EXO_LANES + l]*sin_q1_m_q2;
      const double Gc_1 = pc[29*EXO_LANES + l]*x15 + pc[30*EXO_LANES + l]*x15 + x16;
      const double x24 = pc[15*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) + pc[16*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x25 = pc[17*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) + pc[18*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double x5 = pc[13*EXO_LANES + l];
      const double x6 = cos_q2*x5;
      const double Mc1_1 = pc[23*EXO_LANES + l] + 2*x6;
      const double Mc1_2 = x6 + pc[14*EXO_LANES + l];
      const double x17 = pc[3*EXO_LANES + l]*(Mc1_1*q1dot + Mc1_2*q2dot - state[4*EXO_LANES + l]);
      const double par11 = pc[28*EXO_LANES + l];
      const double x14 = sin_q2*x5;
      const double cc_1 = par11*sin_q2*x10 - q2dot*x14*x9;
      const double x30 = Mc1_1*x24 + Mc1_2*x25 + cc_1 - x17;
      const double x31 = Gc_1 + x30;
      const double x32 = -G_1 - c_1 + x29 + x31;
      const double x23 = on*(pc[8*EXO_LANES + l] - x19*x20 - x21*x22);
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double Mc2_2 = pc[24*EXO_LANES + l];
      const double x18 = pc[7*EXO_LANES + l]*(Mc1_2*q1dot + Mc2_2*q2dot - state[5*EXO_LANES + l]);
      const double cc_2 = x11*x14;
      const double x26 = Mc1_2*x24 + Mc2_2*x25 + cc_2 - x18;
      const double x27 = x16 + x26;
      const double x28 = -x12 - c_2 + x23 + x27;
      const double M_x0_1 = M_idet*(-M1_2*x28 + M2_2*x32);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x28 - M1_2*x32);
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = x17 + x30;
      dx[5*EXO_LANES + l] = q1dot*(par11*q2dot*sin_q2 - q1dot*x14) + x18 + x26;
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
      const double M2_2 = pc[27*EXO_LANES + l], x1 = pc[15*EXO_LANES + l];
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + pc[16*EXO_LANES + l];
      const double M1_1 = pc[26*EXO_LANES + l] + 2*x2;
      const double M_det = M1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double friction_fc1 = pc[5*EXO_LANES + l], x29 = pc[23*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double x13 = plant_l1*sin_q1;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[40*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[42*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x30 = pc[7*EXO_LANES + l]*q1_del1 + pc[13*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[41*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[43*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x32 = pc[8*EXO_LANES + l]*q1_del2 + pc[14*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x33 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x31 = cos_q1_m_q2*plant_l2;
      const double x36 = pc[4*EXO_LANES + l] + x30*(cos_q1*plant_l1 + x31) + x32*(x13 + x33);
      const double q2dot = state[3*EXO_LANES + l];
      const double x8 = sin_q2*x1;
      const double x9 = 2*q1dot;
      const double x10 = q2dot*q2dot;
      const double c_1 = pc[30*EXO_LANES + l]*sin_q2*x10 - q2dot*x8*x9;
      const double x12 = pc[24*EXO_LANES + l]*sin_q1_m_q2;
      const double G_1 = pc[32*EXO_LANES + l]*sin_q1 + pc[31*EXO_LANES + l]*x13 + x12;
      const double x15 = pc[2*EXO_LANES + l]*sin_q1;
      const double x16 = pc[25*EXO_LANES + l]*sin_q1_m_q2;
      const double Gc_1 = pc[34*EXO_LANES + l]*x15 + pc[35*EXO_LANES + l]*x15 + x16;
      const double x18 = pc[19*EXO_LANES + l]*(-ref[2*EXO_LANES + l] + q1dot) + pc[20*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[4*EXO_LANES + l];
      const double x19 = pc[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q2dot) + pc[22*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[5*EXO_LANES + l];
      const double x5 = pc[17*EXO_LANES + l];
      const double x6 = cos_q2*x5;
      const double Mc1_1 = pc[28*EXO_LANES + l] + 2*x6;
      const double Mc1_2 = x6 + pc[18*EXO_LANES + l];
      const double x17 = pc[3*EXO_LANES + l]*(Mc1_1*q1dot + Mc1_2*q2dot - state[4*EXO_LANES + l]);
      const double par11 = pc[33*EXO_LANES + l];
      const double x14 = sin_q2*x5;
      const double cc_1 = par11*sin_q2*x10 - q2dot*x14*x9;
      const double x20 = Mc1_1*x18 + Mc1_2*x19 + cc_1 - x17;
      const double x21 = Gc_1 + x20;
      const double x22 = fmin(fmax(x21, pc[36*EXO_LANES + l]), pc[6*EXO_LANES + l]);
      const double x23 = -x22;
      const double x37 = -G_1 - c_1 + on*x36 + pc[37*EXO_LANES + l]*q1dot - x23 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x29)
      ));
      const double friction_fc2 = pc[11*EXO_LANES + l];
      const double x34 = pc[10*EXO_LANES + l] - x30*x31 - x32*x33;
      const double x11 = q1dot*q1dot;
      const double c_2 = x11*x8;
      const double Mc2_2 = pc[29*EXO_LANES + l];
      const double x24 = pc[9*EXO_LANES + l]*(Mc1_2*q1dot + Mc2_2*q2dot - state[5*EXO_LANES + l]);
      const double cc_2 = x11*x14;
      const double x25 = Mc1_2*x18 + Mc2_2*x19 + cc_2 - x24;
      const double x26 = x16 + x25;
      const double x27 = fmin(fmax(x26, pc[38*EXO_LANES + l]), pc[12*EXO_LANES + l]);
      const double x28 = -x27;
      const double x35 = -x12 - c_2 + on*x34 + pc[39*EXO_LANES + l]*q2dot - x28 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x29)
      ));
      const double M_x0_1 = M_idet*(-M1_2*x35 + M2_2*x37);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x35 - M1_2*x37);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double excess1 = x21 + x23;
      dx[4*EXO_LANES + l] = -excess1 + x17 + x20;
      const double excess2 = x26 + x28;
      dx[5*EXO_LANES + l] = -excess2 + q1dot*(par11*q2dot*sin_q2 - q1dot*x14) + x24 + x25;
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
      const double M2_2 = pc[23*EXO_LANES + l], x1 = pc[16*EXO_LANES + l];
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + pc[17*EXO_LANES + l];
      const double M1_1 = pc[22*EXO_LANES + l] + 2*x2;
      const double M_det = M1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double x10 = plant_l1*sin_q1;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[37*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[39*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x18 = pc[8*EXO_LANES + l]*q1_del1 + pc[14*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[38*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[40*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x20 = pc[9*EXO_LANES + l]*q1_del2 + pc[15*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x21 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x19 = cos_q1_m_q2*plant_l2;
      const double x36 = on*(pc[7*EXO_LANES + l] + x18*(cos_q1*plant_l1 + x19) + x20*(x10 + x21));
      const double q2dot = state[3*EXO_LANES + l];
      const double x8 = sin_q2*x1;
      const double c_1 = pc[26*EXO_LANES + l]*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
      const double x9 = pc[20*EXO_LANES + l]*sin_q1_m_q2;
      const double G_1 = pc[27*EXO_LANES + l]*x10 + pc[28*EXO_LANES + l]*sin_q1 + x9;
      const double x12 = pc[2*EXO_LANES + l]*sin_qhat1;
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double x13 = pc[21*EXO_LANES + l]*sin_qhat1_m_qhat2;
      const double Gc_1 = pc[30*EXO_LANES + l]*x12 + pc[31*EXO_LANES + l]*x12 + x13;
      const double q1d_ddot = ref[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double x23 = -what1;
      const double x24 = pc[5*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x23);
      const double x25 = -state[4*EXO_LANES + l];
      const double x26 = pc[4*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x25);
      const double x27 = q1d_ddot - x24 - x26;
      const double q2d_ddot = ref[5*EXO_LANES + l], what2 = state[7*EXO_LANES + l];
      const double x28 = -what2;
      const double x29 = pc[11*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x28);
      const double x30 = -state[6*EXO_LANES + l];
      const double x31 = pc[10*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x30);
      const double x32 = q2d_ddot - x29 - x31;
      const double x5 = pc[18*EXO_LANES + l];
      const double x6 = cos_qhat2*x5;
      const double Mc1_1 = pc[24*EXO_LANES + l] + 2*x6;
      const double Mc1_2 = x6 + pc[19*EXO_LANES + l];
      const double x14 = pc[6*EXO_LANES + l]*(Mc1_1*what1 + Mc1_2*what2 - state[8*EXO_LANES + l]);
      const double par7 = pc[29*EXO_LANES + l];
      const double x11 = sin_qhat2*x5;
      const double cc_1 = par7*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
      const double x37 = Mc1_1*x27 + Mc1_2*x32 + cc_1 - x14;
      const double x38 = Gc_1 + x37;
      const double x39 = -G_1 - c_1 + x36 + x38;
      const double x22 = on*(pc[13*EXO_LANES + l] - x18*x19 - x20*x21);
      const double c_2 = x8*(q1dot*q1dot);
      const double Mc2_2 = pc[25*EXO_LANES + l];
      const double x15 = pc[12*EXO_LANES + l]*(Mc1_2*what1 + Mc2_2*what2 - state[9*EXO_LANES + l]);
      const double cc_2 = x11*(what1*what1);
      const double x33 = Mc1_2*x27 + Mc2_2*x32 + cc_2 - x15;
      const double x34 = x13 + x33;
      const double x35 = -x9 - c_2 + x22 + x34;
      const double M_x0_1 = M_idet*(-M1_2*x35 + M2_2*x39);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x35 - M1_2*x39);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double x40 = -state[0*EXO_LANES + l] - x25;
      dx[4*EXO_LANES + l] = pc[33*EXO_LANES + l]*x40 - x23;
      const double hgo_uses_tauhat = pc[3*EXO_LANES + l];
      const double Mc_det = Mc1_1*Mc2_2 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double x16 = Mc1_2*x15 + pc[32*EXO_LANES + l]*x14;
      const double Mc_x0_1 = -Mc_idet*x16;
      const double Mc_x1_1 = Mc_idet*x16;
      dx[5*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + pc[34*EXO_LANES + l]*x40 + q1d_ddot - x24 - x26;
      const double x41 = -state[2*EXO_LANES + l] - x30;
      dx[6*EXO_LANES + l] = pc[35*EXO_LANES + l]*x41 - x28;
      const double x17 = Mc1_1*x15 - Mc1_2*x14;
      const double Mc_x0_2 = Mc_idet*x17;
      const double Mc_x1_2 = -Mc_idet*x17;
      dx[7*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + pc[36*EXO_LANES + l]*x41 + q2d_ddot - x29 - x31;
      dx[8*EXO_LANES + l] = x14 + x37;
      dx[9*EXO_LANES + l] = what1*(par7*sin_qhat2*what2 - what1*x11) + x15 + x33;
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
      const double M2_2 = pc[28*EXO_LANES + l], x1 = pc[20*EXO_LANES + l];
      const double x2 = cos_q2*x1;
      const double M1_2 = x2 + pc[21*EXO_LANES + l];
      const double M1_1 = pc[27*EXO_LANES + l] + 2*x2;
      const double M_det = M1_1*M2_2 - (M1_2*M1_2);
      const double M_idet = 1.0/M_det;
      const double friction_fc1 = pc[8*EXO_LANES + l], x34 = pc[24*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double x10 = plant_l1*sin_q1;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[45*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[47*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x35 = pc[10*EXO_LANES + l]*q1_del1 + pc[18*EXO_LANES + l]*q2_del1;
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[46*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[48*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double x37 = pc[11*EXO_LANES + l]*q1_del2 + pc[19*EXO_LANES + l]*q2_del2;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x38 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x36 = cos_q1_m_q2*plant_l2;
      const double x41 = pc[7*EXO_LANES + l] + x35*(cos_q1*plant_l1 + x36) + x37*(x10 + x38);
      const double q2dot = state[3*EXO_LANES + l];
      const double x8 = sin_q2*x1;
      const double c_1 = pc[31*EXO_LANES + l]*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
      const double x9 = pc[25*EXO_LANES + l]*sin_q1_m_q2;
      const double G_1 = pc[32*EXO_LANES + l]*x10 + pc[33*EXO_LANES + l]*sin_q1 + x9;
      const double x12 = pc[2*EXO_LANES + l]*sin_qhat1;
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double x13 = pc[26*EXO_LANES + l]*sin_qhat1_m_qhat2;
      const double Gc_1 = pc[35*EXO_LANES + l]*x12 + pc[36*EXO_LANES + l]*x12 + x13;
      const double q1d_ddot = ref[4*EXO_LANES + l], what1 = state[5*EXO_LANES + l];
      const double x15 = -what1;
      const double x16 = pc[5*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x15);
      const double x17 = -state[4*EXO_LANES + l];
      const double x18 = pc[4*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x17);
      const double x19 = q1d_ddot - x16 - x18;
      const double q2d_ddot = ref[5*EXO_LANES + l], what2 = state[7*EXO_LANES + l];
      const double x20 = -what2;
      const double x21 = pc[13*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x20);
      const double x22 = -state[6*EXO_LANES + l];
      const double x23 = pc[12*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x22);
      const double x24 = q2d_ddot - x21 - x23;
      const double x5 = pc[22*EXO_LANES + l];
      const double x6 = cos_qhat2*x5;
      const double Mc1_1 = pc[29*EXO_LANES + l] + 2*x6;
      const double Mc1_2 = x6 + pc[23*EXO_LANES + l];
      const double x14 = pc[6*EXO_LANES + l]*(Mc1_1*what1 + Mc1_2*what2 - state[8*EXO_LANES + l]);
      const double par7 = pc[34*EXO_LANES + l];
      const double x11 = sin_qhat2*x5;
      const double cc_1 = par7*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
      const double x25 = Mc1_1*x19 + Mc1_2*x24 + cc_1 - x14;
      const double x26 = Gc_1 + x25;
      const double x27 = fmin(fmax(x26, pc[37*EXO_LANES + l]), pc[9*EXO_LANES + l]);
      const double x28 = -x27;
      const double x42 = -G_1 - c_1 + on*x41 + pc[38*EXO_LANES + l]*q1dot - x28 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x34)
      ));
      const double friction_fc2 = pc[16*EXO_LANES + l];
      const double x39 = pc[15*EXO_LANES + l] - x35*x36 - x37*x38;
      const double c_2 = x8*(q1dot*q1dot);
      const double Mc2_2 = pc[30*EXO_LANES + l];
      const double x29 = pc[14*EXO_LANES + l]*(Mc1_2*what1 + Mc2_2*what2 - state[9*EXO_LANES + l]);
      const double cc_2 = x11*(what1*what1);
      const double x30 = Mc1_2*x19 + Mc2_2*x24 + cc_2 - x29;
      const double x31 = x13 + x30;
      const double x32 = fmin(fmax(x31, pc[39*EXO_LANES + l]), pc[17*EXO_LANES + l]);
      const double x33 = -x32;
      const double x40 = -x9 - c_2 + on*x39 + pc[40*EXO_LANES + l]*q2dot - x33 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x34)
      ));
      const double M_x0_1 = M_idet*(-M1_2*x40 + M2_2*x42);
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double M_x0_2 = M_idet*(M1_1*x40 - M1_2*x42);
      dx[3*EXO_LANES + l] = M_x0_2;
      const double x45 = -state[0*EXO_LANES + l] - x17;
      dx[4*EXO_LANES + l] = pc[41*EXO_LANES + l]*x45 - x15;
      const double hgo_uses_tauhat = pc[3*EXO_LANES + l];
      const double Mc_det = Mc1_1*Mc2_2 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double Mc_x0_1 = Mc_idet*(-Mc1_2*x29 + Mc2_2*x14);
      const double excess1 = x26 + x28;
      const double x44 = -excess1 - x14;
      const double excess2 = x31 + x33;
      const double x43 = -excess2 - x29;
      const double Mc_x1_1 = Mc_idet*(-Mc1_2*x43 + Mc2_2*x44);
      dx[5*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + pc[42*EXO_LANES + l]*x45 + q1d_ddot - x16 - x18;
      const double x46 = -state[2*EXO_LANES + l] - x22;
      dx[6*EXO_LANES + l] = pc[43*EXO_LANES + l]*x46 - x20;
      const double Mc_x0_2 = Mc_idet*(Mc1_1*x29 - Mc1_2*x14);
      const double Mc_x1_2 = Mc_idet*(Mc1_1*x43 - Mc1_2*x44);
      dx[7*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + pc[44*EXO_LANES + l]*x46 + q2d_ddot - x21 - x23;
      dx[8*EXO_LANES + l] = -excess1 + x14 + x25;
      dx[9*EXO_LANES + l] = -excess2 + what1*(par7*sin_qhat2*what2 - what1*x11) + x29 + x30;
   }
}
