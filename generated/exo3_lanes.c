/* Model exo3 (hip, knee and ankle: the paper's leg with a Winter-scaled foot) of exo3.toml: closed loops, structure of arrays (batches).
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#include <math.h>

#include "exo3_lanes.h"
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
 *   in[6]: q1, q1dot, q2, q2dot, q3, q3dot
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot
 */
void exo3_lanes_nominal_lagrangian(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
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
      double sin_q3, cos_q3;
      const double carry_2 = state[4*EXO_LANES + l] - x_from[4*EXO_LANES + l];
      exo_carry(carry_2, sc_from[4*EXO_LANES + l], sc_from[5*EXO_LANES + l], &sin_q3, &cos_q3);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      sc[4*EXO_LANES + l] = sin_q3;
      sc[5*EXO_LANES + l] = cos_q3;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX && fabs(carry_2) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M3_3 = pc[38*EXO_LANES + l], par7 = pc[21*EXO_LANES + l];
      const double plant_q_R2_3 = par7*sin_q3 + pc[22*EXO_LANES + l];
      const double plant_q_R2_2 = pc[23*EXO_LANES + l] + 2*plant_q_R2_3;
      const double x7 = -plant_q_R2_3;
      const double x13 = x7*x7;
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[19*EXO_LANES + l];
      const double x2 = pc[18*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*x2 + plant_q_R1_3 + plant_q_R2_2 + x7;
      const double M1_2 = -plant_q_R1_2;
      const double x16 = M1_2*x7 - plant_q_R1_3*plant_q_R2_2;
      const double par22 = pc[39*EXO_LANES + l];
      const double x27 = M1_2*par22 + plant_q_R1_3*x7;
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[42*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[44*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del2 = (state[4*EXO_LANES + l] - pc[46*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x17 = pc[5*EXO_LANES + l]*q1_del2 + pc[8*EXO_LANES + l]*q2_del2 + pc[11*EXO_LANES + l]*q3_del2;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[41*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[43*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del1 = (state[4*EXO_LANES + l] - pc[45*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x19 = pc[4*EXO_LANES + l]*q1_del1 + pc[7*EXO_LANES + l]*q2_del1 + pc[10*EXO_LANES + l]*q3_del1;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double plant_d3 = pc[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x20 = plant_d3*sin_q1_m_q2_p_q3;
      const double x28 = cos_q1_m_q2*plant_l2 - x20;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x18 = cos_q1_m_q2_p_q3*plant_d3;
      const double x29 = plant_l2*sin_q1_m_q2 + x18;
      const double x33 = on*(pc[3*EXO_LANES + l] + x17*(plant_l1*sin_q1 + x29) + x19*(cos_q1*plant_l1 + x28));
      const double plant_q_A1_2 = sin_q2*x2;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double plant_q_A1_3 = cos_q2_m_q3*pc[20*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l];
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double q3dot = state[5*EXO_LANES + l];
      const double plant_q_w3 = x1 + q3dot;
      const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
      const double x5 = q1dot*q1dot;
      const double plant_q_A2_3 = cos_q3*par7;
      const double plant_q_csum3 = -plant_q_A1_3*x5 - plant_q_A2_3*plant_q_wsq2;
      const double plant_q_csum2 = -plant_q_A1_2*x5 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
      const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[25*EXO_LANES + l];
      const double plant_q_Gsum2 = pc[26*EXO_LANES + l]*sin_q1_m_q2 + plant_q_Gsum3;
      const double plant_q_Gsum1 = pc[27*EXO_LANES + l]*sin_q1 + plant_q_Gsum2;
      const double x22 = pc[12*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q1dot) + pc[13*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[6*EXO_LANES + l];
      const double x23 = pc[14*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x0) + pc[15*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[7*EXO_LANES + l];
      const double x24 = pc[16*EXO_LANES + l]*(-ref[5*EXO_LANES + l] + q3dot) + pc[17*EXO_LANES + l]*(state[4*EXO_LANES + l] - ref[2*EXO_LANES + l]) + ref[8*EXO_LANES + l];
      const double par15 = pc[31*EXO_LANES + l];
      const double ctrl_q_R2_3 = par15*sin_q3 + pc[32*EXO_LANES + l];
      const double ctrl_q_R1_3 = ctrl_q_R2_3 + sin_q2_m_q3*pc[29*EXO_LANES + l];
      const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[33*EXO_LANES + l];
      const double x8 = pc[28*EXO_LANES + l];
      const double x12 = -ctrl_q_R2_3;
      const double ctrl_q_R1_2 = cos_q2*x8 + ctrl_q_R1_3 + ctrl_q_R2_2 + x12;
      const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[34*EXO_LANES + l];
      const double ctrl_q_A1_2 = sin_q2*x8;
      const double ctrl_q_A1_3 = cos_q2_m_q3*pc[30*EXO_LANES + l];
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_w3 = x1 + q3dot;
      const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
      const double ctrl_q_A2_3 = cos_q3*par15;
      const double ctrl_q_csum3 = -ctrl_q_A1_3*x5 - ctrl_q_A2_3*ctrl_q_wsq2;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x5 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
      const double ctrl_q_Gsum3 = cos_q1_m_q2_p_q3*pc[35*EXO_LANES + l];
      const double ctrl_q_Gsum2 = ctrl_q_Gsum3 + pc[36*EXO_LANES + l]*sin_q1_m_q2;
      const double ctrl_q_Gsum1 = ctrl_q_Gsum2 + pc[37*EXO_LANES + l]*sin_q1;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x34 = ctrl_q_Gsum1 + ctrl_q_R1_1*x22 + Mc1_2*x23 + ctrl_q_R1_3*x24 + ctrl_q_csum1;
      const double x35 = -plant_q_Gsum1 - plant_q_csum1 + x33 + x34;
      const double x30 = on*(pc[6*EXO_LANES + l] - x17*x29 - x19*x28);
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double cc_2 = -ctrl_q_csum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double x31 = Gc_2 + Mc1_2*x22 + ctrl_q_R2_2*x23 + x12*x24 + cc_2;
      const double x32 = -G_2 - c_2 + x30 + x31;
      const double x21 = on*(pc[9*EXO_LANES + l] + x17*x18 - x19*x20);
      const double x25 = ctrl_q_Gsum3 + ctrl_q_R1_3*x22 + x12*x23 + pc[40*EXO_LANES + l]*x24 + ctrl_q_csum3;
      const double x26 = -plant_q_Gsum3 - plant_q_csum3 + x21 + x25;
      const double plant_q_R1_1 = pc[24*EXO_LANES + l] + 2*plant_q_R1_2 - plant_q_R2_2;
      const double x14 = M1_2*M1_2;
      const double x15 = plant_q_R1_3*plant_q_R1_3;
      const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x13 + 2*M1_2*plant_q_R1_3*x7 - plant_q_R2_2*x15 + par22*x14;
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(x16*x26 + x27*x32 + x35*(plant_q_R2_2*M3_3 - x13));
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double x36 = -plant_q_R1_1*x7 + M1_2*plant_q_R1_3;
      const double M_x0_2 = M_idet*(x26*x36 + x27*x35 + x32*(plant_q_R1_1*M3_3 - x15));
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      const double M_x0_3 = M_idet*(x16*x35 + x26*(plant_q_R1_1*plant_q_R2_2 - x14) + x32*x36);
      dx[5*EXO_LANES + l] = M_x0_3;
   }
}


/* closed loop, with plant friction and actuator limit, section 6.1: flatness law (18-19) without DO
 *   in[6]: q1, q1dot, q2, q2dot, q3, q3dot
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot
 */
void exo3_lanes_nominal_lagrangian_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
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
      double sin_q3, cos_q3;
      const double carry_2 = state[4*EXO_LANES + l] - x_from[4*EXO_LANES + l];
      exo_carry(carry_2, sc_from[4*EXO_LANES + l], sc_from[5*EXO_LANES + l], &sin_q3, &cos_q3);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      sc[4*EXO_LANES + l] = sin_q3;
      sc[5*EXO_LANES + l] = cos_q3;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX && fabs(carry_2) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M3_3 = pc[45*EXO_LANES + l], par7 = pc[28*EXO_LANES + l];
      const double plant_q_R2_3 = par7*sin_q3 + pc[29*EXO_LANES + l];
      const double plant_q_R2_2 = pc[30*EXO_LANES + l] + 2*plant_q_R2_3;
      const double x7 = -plant_q_R2_3;
      const double x13 = x7*x7;
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[26*EXO_LANES + l];
      const double x2 = pc[25*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*x2 + plant_q_R1_3 + plant_q_R2_2 + x7;
      const double M1_2 = -plant_q_R1_2;
      const double x16 = M1_2*x7 - plant_q_R1_3*plant_q_R2_2;
      const double par22 = pc[46*EXO_LANES + l];
      const double x28 = M1_2*par22 + plant_q_R1_3*x7;
      const double friction_fc1 = pc[4*EXO_LANES + l], x17 = pc[18*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[55*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[57*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del2 = (state[4*EXO_LANES + l] - pc[59*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x18 = pc[7*EXO_LANES + l]*q1_del2 + pc[12*EXO_LANES + l]*q2_del2 + pc[17*EXO_LANES + l]*q3_del2;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[54*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[56*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del1 = (state[4*EXO_LANES + l] - pc[58*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x20 = pc[6*EXO_LANES + l]*q1_del1 + pc[11*EXO_LANES + l]*q2_del1 + pc[16*EXO_LANES + l]*q3_del1;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double plant_d3 = pc[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x21 = plant_d3*sin_q1_m_q2_p_q3;
      const double x29 = cos_q1_m_q2*plant_l2 - x21;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x19 = cos_q1_m_q2_p_q3*plant_d3;
      const double x30 = plant_l2*sin_q1_m_q2 + x19;
      const double x34 = pc[3*EXO_LANES + l] + x18*(plant_l1*sin_q1 + x30) + x20*(cos_q1*plant_l1 + x29);
      const double plant_q_A1_2 = sin_q2*x2;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double plant_q_A1_3 = cos_q2_m_q3*pc[27*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l];
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double q3dot = state[5*EXO_LANES + l];
      const double plant_q_w3 = x1 + q3dot;
      const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
      const double x5 = q1dot*q1dot;
      const double plant_q_A2_3 = cos_q3*par7;
      const double plant_q_csum3 = -plant_q_A1_3*x5 - plant_q_A2_3*plant_q_wsq2;
      const double plant_q_csum2 = -plant_q_A1_2*x5 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
      const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[32*EXO_LANES + l];
      const double plant_q_Gsum2 = pc[33*EXO_LANES + l]*sin_q1_m_q2 + plant_q_Gsum3;
      const double plant_q_Gsum1 = pc[34*EXO_LANES + l]*sin_q1 + plant_q_Gsum2;
      const double x23 = pc[19*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q1dot) + pc[20*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[6*EXO_LANES + l];
      const double x24 = pc[21*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x0) + pc[22*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[7*EXO_LANES + l];
      const double x25 = pc[23*EXO_LANES + l]*(-ref[5*EXO_LANES + l] + q3dot) + pc[24*EXO_LANES + l]*(state[4*EXO_LANES + l] - ref[2*EXO_LANES + l]) + ref[8*EXO_LANES + l];
      const double par15 = pc[38*EXO_LANES + l];
      const double ctrl_q_R2_3 = par15*sin_q3 + pc[39*EXO_LANES + l];
      const double ctrl_q_R1_3 = ctrl_q_R2_3 + sin_q2_m_q3*pc[36*EXO_LANES + l];
      const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[40*EXO_LANES + l];
      const double x8 = pc[35*EXO_LANES + l];
      const double x12 = -ctrl_q_R2_3;
      const double ctrl_q_R1_2 = cos_q2*x8 + ctrl_q_R1_3 + ctrl_q_R2_2 + x12;
      const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[41*EXO_LANES + l];
      const double ctrl_q_A1_2 = sin_q2*x8;
      const double ctrl_q_A1_3 = cos_q2_m_q3*pc[37*EXO_LANES + l];
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_w3 = x1 + q3dot;
      const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
      const double ctrl_q_A2_3 = cos_q3*par15;
      const double ctrl_q_csum3 = -ctrl_q_A1_3*x5 - ctrl_q_A2_3*ctrl_q_wsq2;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x5 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
      const double ctrl_q_Gsum3 = cos_q1_m_q2_p_q3*pc[42*EXO_LANES + l];
      const double ctrl_q_Gsum2 = ctrl_q_Gsum3 + pc[43*EXO_LANES + l]*sin_q1_m_q2;
      const double ctrl_q_Gsum1 = ctrl_q_Gsum2 + pc[44*EXO_LANES + l]*sin_q1;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x35 = fmin(fmax(ctrl_q_Gsum1 + ctrl_q_R1_1*x23 + Mc1_2*x24 + ctrl_q_R1_3*x25 + ctrl_q_csum1, pc[48*EXO_LANES + l]), pc[5*EXO_LANES + l]);
      const double x36 = -plant_q_Gsum1 - plant_q_csum1 + on*x34 + pc[49*EXO_LANES + l]*q1dot + x35 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x17)
      ));
      const double friction_fc2 = pc[9*EXO_LANES + l];
      const double x31 = pc[8*EXO_LANES + l] - x18*x30 - x20*x29;
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double cc_2 = -ctrl_q_csum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double x32 = fmin(fmax(Gc_2 + Mc1_2*x23 + ctrl_q_R2_2*x24 + x12*x25 + cc_2, pc[50*EXO_LANES + l]), pc[10*EXO_LANES + l]);
      const double x33 = -G_2 - c_2 + on*x31 + pc[51*EXO_LANES + l]*q2dot + x32 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x17)
      ));
      const double friction_fc3 = pc[14*EXO_LANES + l];
      const double x22 = pc[13*EXO_LANES + l] + x18*x19 - x20*x21;
      const double x26 = fmin(fmax(ctrl_q_Gsum3 + ctrl_q_R1_3*x23 + x12*x24 + pc[47*EXO_LANES + l]*x25 + ctrl_q_csum3, pc[52*EXO_LANES + l]), pc[15*EXO_LANES + l]);
      const double x27 = -plant_q_Gsum3 - plant_q_csum3 + on*x22 + pc[53*EXO_LANES + l]*q3dot + x26 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x17)
      ));
      const double plant_q_R1_1 = pc[31*EXO_LANES + l] + 2*plant_q_R1_2 - plant_q_R2_2;
      const double x14 = M1_2*M1_2;
      const double x15 = plant_q_R1_3*plant_q_R1_3;
      const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x13 + 2*M1_2*plant_q_R1_3*x7 - plant_q_R2_2*x15 + par22*x14;
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(x16*x27 + x28*x33 + x36*(plant_q_R2_2*M3_3 - x13));
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double x37 = -plant_q_R1_1*x7 + M1_2*plant_q_R1_3;
      const double M_x0_2 = M_idet*(x27*x37 + x28*x36 + x33*(plant_q_R1_1*M3_3 - x15));
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      const double M_x0_3 = M_idet*(x16*x36 + x27*(plant_q_R1_1*plant_q_R2_2 - x14) + x33*x37);
      dx[5*EXO_LANES + l] = M_x0_3;
   }
}


/* closed loop, section 6.2: flatness law with DO (12), full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, z1, z2, z3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dz1, dz2, dz3
 */
void exo3_lanes_do_full_state_lagrangian(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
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
      double sin_q3, cos_q3;
      const double carry_2 = state[4*EXO_LANES + l] - x_from[4*EXO_LANES + l];
      exo_carry(carry_2, sc_from[4*EXO_LANES + l], sc_from[5*EXO_LANES + l], &sin_q3, &cos_q3);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      sc[4*EXO_LANES + l] = sin_q3;
      sc[5*EXO_LANES + l] = cos_q3;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX && fabs(carry_2) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M3_3 = pc[41*EXO_LANES + l], par7 = pc[24*EXO_LANES + l];
      const double plant_q_R2_3 = par7*sin_q3 + pc[25*EXO_LANES + l];
      const double plant_q_R2_2 = pc[26*EXO_LANES + l] + 2*plant_q_R2_3;
      const double x7 = -plant_q_R2_3;
      const double x13 = x7*x7;
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[22*EXO_LANES + l];
      const double x2 = pc[21*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*x2 + plant_q_R1_3 + plant_q_R2_2 + x7;
      const double M1_2 = -plant_q_R1_2;
      const double x16 = M1_2*x7 - plant_q_R1_3*plant_q_R2_2;
      const double par22 = pc[42*EXO_LANES + l];
      const double x30 = M1_2*par22 + plant_q_R1_3*x7;
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[48*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[50*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del2 = (state[4*EXO_LANES + l] - pc[52*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x17 = pc[6*EXO_LANES + l]*q1_del2 + pc[10*EXO_LANES + l]*q2_del2 + pc[14*EXO_LANES + l]*q3_del2;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[47*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[49*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del1 = (state[4*EXO_LANES + l] - pc[51*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x19 = pc[5*EXO_LANES + l]*q1_del1 + pc[9*EXO_LANES + l]*q2_del1 + pc[13*EXO_LANES + l]*q3_del1;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double plant_d3 = pc[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x20 = plant_d3*sin_q1_m_q2_p_q3;
      const double x31 = cos_q1_m_q2*plant_l2 - x20;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x18 = cos_q1_m_q2_p_q3*plant_d3;
      const double x32 = plant_l2*sin_q1_m_q2 + x18;
      const double x36 = on*(pc[4*EXO_LANES + l] + x17*(plant_l1*sin_q1 + x32) + x19*(cos_q1*plant_l1 + x31));
      const double plant_q_A1_2 = sin_q2*x2;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double plant_q_A1_3 = cos_q2_m_q3*pc[23*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l];
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double q3dot = state[5*EXO_LANES + l];
      const double plant_q_w3 = x1 + q3dot;
      const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
      const double x5 = q1dot*q1dot;
      const double plant_q_A2_3 = cos_q3*par7;
      const double plant_q_csum3 = -plant_q_A1_3*x5 - plant_q_A2_3*plant_q_wsq2;
      const double plant_q_csum2 = -plant_q_A1_2*x5 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
      const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[28*EXO_LANES + l];
      const double plant_q_Gsum2 = pc[29*EXO_LANES + l]*sin_q1_m_q2 + plant_q_Gsum3;
      const double plant_q_Gsum1 = pc[30*EXO_LANES + l]*sin_q1 + plant_q_Gsum2;
      const double x22 = pc[3*EXO_LANES + l]*q1dot + state[6*EXO_LANES + l];
      const double x23 = pc[15*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q1dot) + pc[16*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[6*EXO_LANES + l] - x22;
      const double x24 = pc[7*EXO_LANES + l]*q2dot + state[7*EXO_LANES + l];
      const double x25 = pc[17*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x0) + pc[18*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[7*EXO_LANES + l] - x24;
      const double x26 = pc[11*EXO_LANES + l]*q3dot + state[8*EXO_LANES + l];
      const double x27 = pc[19*EXO_LANES + l]*(-ref[5*EXO_LANES + l] + q3dot) + pc[20*EXO_LANES + l]*(state[4*EXO_LANES + l] - ref[2*EXO_LANES + l]) + ref[8*EXO_LANES + l] - x26;
      const double par15 = pc[34*EXO_LANES + l];
      const double ctrl_q_R2_3 = par15*sin_q3 + pc[35*EXO_LANES + l];
      const double ctrl_q_R1_3 = ctrl_q_R2_3 + sin_q2_m_q3*pc[32*EXO_LANES + l];
      const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[36*EXO_LANES + l];
      const double x8 = pc[31*EXO_LANES + l];
      const double x12 = -ctrl_q_R2_3;
      const double ctrl_q_R1_2 = cos_q2*x8 + ctrl_q_R1_3 + ctrl_q_R2_2 + x12;
      const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[37*EXO_LANES + l];
      const double ctrl_q_A1_2 = sin_q2*x8;
      const double ctrl_q_A1_3 = cos_q2_m_q3*pc[33*EXO_LANES + l];
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_w3 = x1 + q3dot;
      const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
      const double ctrl_q_A2_3 = cos_q3*par15;
      const double ctrl_q_csum3 = -ctrl_q_A1_3*x5 - ctrl_q_A2_3*ctrl_q_wsq2;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x5 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
      const double ctrl_q_Gsum3 = cos_q1_m_q2_p_q3*pc[38*EXO_LANES + l];
      const double ctrl_q_Gsum2 = ctrl_q_Gsum3 + pc[39*EXO_LANES + l]*sin_q1_m_q2;
      const double ctrl_q_Gsum1 = ctrl_q_Gsum2 + pc[40*EXO_LANES + l]*sin_q1;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x37 = ctrl_q_Gsum1 + ctrl_q_R1_1*x23 + Mc1_2*x25 + ctrl_q_R1_3*x27 + ctrl_q_csum1;
      const double x38 = -plant_q_Gsum1 - plant_q_csum1 + x36 + x37;
      const double x33 = on*(pc[8*EXO_LANES + l] - x17*x32 - x19*x31);
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double cc_2 = -ctrl_q_csum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double x34 = Gc_2 + Mc1_2*x23 + ctrl_q_R2_2*x25 + x12*x27 + cc_2;
      const double x35 = -G_2 - c_2 + x33 + x34;
      const double x21 = on*(pc[12*EXO_LANES + l] + x17*x18 - x19*x20);
      const double x28 = ctrl_q_Gsum3 + ctrl_q_R1_3*x23 + x12*x25 + pc[43*EXO_LANES + l]*x27 + ctrl_q_csum3;
      const double x29 = -plant_q_Gsum3 - plant_q_csum3 + x21 + x28;
      const double plant_q_R1_1 = pc[27*EXO_LANES + l] + 2*plant_q_R1_2 - plant_q_R2_2;
      const double x14 = M1_2*M1_2;
      const double x15 = plant_q_R1_3*plant_q_R1_3;
      const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x13 + 2*M1_2*plant_q_R1_3*x7 - plant_q_R2_2*x15 + par22*x14;
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(x16*x29 + x30*x35 + x38*(plant_q_R2_2*M3_3 - x13));
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double x39 = -plant_q_R1_1*x7 + M1_2*plant_q_R1_3;
      const double M_x0_2 = M_idet*(x29*x39 + x30*x38 + x35*(plant_q_R1_1*M3_3 - x15));
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      const double M_x0_3 = M_idet*(x16*x38 + x29*(plant_q_R1_1*plant_q_R2_2 - x14) + x35*x39);
      dx[5*EXO_LANES + l] = M_x0_3;
      const double par23 = pc[44*EXO_LANES + l];
      dx[6*EXO_LANES + l] = par23*x22 + par23*x23;
      const double par24 = pc[45*EXO_LANES + l];
      dx[7*EXO_LANES + l] = par24*x24 + par24*x25;
      const double par25 = pc[46*EXO_LANES + l];
      dx[8*EXO_LANES + l] = par25*x26 + par25*x27;
   }
}


/* closed loop, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, z1, z2, z3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dz1, dz2, dz3
 */
void exo3_lanes_do_full_state_lagrangian_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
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
      double sin_q3, cos_q3;
      const double carry_2 = state[4*EXO_LANES + l] - x_from[4*EXO_LANES + l];
      exo_carry(carry_2, sc_from[4*EXO_LANES + l], sc_from[5*EXO_LANES + l], &sin_q3, &cos_q3);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      sc[4*EXO_LANES + l] = sin_q3;
      sc[5*EXO_LANES + l] = cos_q3;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX && fabs(carry_2) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M3_3 = pc[48*EXO_LANES + l], par1 = pc[31*EXO_LANES + l];
      const double plant_q_R2_3 = par1*sin_q3 + pc[32*EXO_LANES + l];
      const double plant_q_R2_2 = pc[33*EXO_LANES + l] + 2*plant_q_R2_3;
      const double x7 = -plant_q_R2_3;
      const double x31 = x7*x7;
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[29*EXO_LANES + l];
      const double x2 = pc[28*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*x2 + plant_q_R1_3 + plant_q_R2_2 + x7;
      const double M1_2 = -plant_q_R1_2;
      const double x34 = M1_2*x7 - plant_q_R1_3*plant_q_R2_2;
      const double par16 = pc[49*EXO_LANES + l];
      const double x42 = M1_2*par16 + plant_q_R1_3*x7;
      const double friction_fc1 = pc[7*EXO_LANES + l], x35 = pc[27*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[62*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[64*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del2 = (state[4*EXO_LANES + l] - pc[66*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x36 = pc[10*EXO_LANES + l]*q1_del2 + pc[18*EXO_LANES + l]*q2_del2 + pc[26*EXO_LANES + l]*q3_del2;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[61*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[63*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del1 = (state[4*EXO_LANES + l] - pc[65*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x38 = pc[9*EXO_LANES + l]*q1_del1 + pc[17*EXO_LANES + l]*q2_del1 + pc[25*EXO_LANES + l]*q3_del1;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double plant_d3 = pc[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x39 = plant_d3*sin_q1_m_q2_p_q3;
      const double x43 = cos_q1_m_q2*plant_l2 - x39;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x37 = cos_q1_m_q2_p_q3*plant_d3;
      const double x44 = plant_l2*sin_q1_m_q2 + x37;
      const double x47 = pc[6*EXO_LANES + l] + x36*(plant_l1*sin_q1 + x44) + x38*(cos_q1*plant_l1 + x43);
      const double plant_q_A1_2 = sin_q2*x2;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double plant_q_A1_3 = cos_q2_m_q3*pc[30*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l];
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double q3dot = state[5*EXO_LANES + l];
      const double plant_q_w3 = x1 + q3dot;
      const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
      const double x5 = q1dot*q1dot;
      const double plant_q_A2_3 = cos_q3*par1;
      const double plant_q_csum3 = -plant_q_A1_3*x5 - plant_q_A2_3*plant_q_wsq2;
      const double plant_q_csum2 = -plant_q_A1_2*x5 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
      const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[35*EXO_LANES + l];
      const double plant_q_Gsum2 = pc[36*EXO_LANES + l]*sin_q1_m_q2 + plant_q_Gsum3;
      const double plant_q_Gsum1 = pc[37*EXO_LANES + l]*sin_q1 + plant_q_Gsum2;
      const double x13 = pc[5*EXO_LANES + l]*q1dot + state[6*EXO_LANES + l];
      const double x14 = pc[4*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q1dot) + pc[3*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) - ref[6*EXO_LANES + l] + x13;
      const double x15 = -x14;
      const double x16 = pc[13*EXO_LANES + l]*q2dot + state[7*EXO_LANES + l];
      const double x17 = pc[12*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x0) + pc[11*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) - ref[7*EXO_LANES + l] + x16;
      const double x18 = -x17;
      const double x19 = pc[21*EXO_LANES + l]*q3dot + state[8*EXO_LANES + l];
      const double x20 = pc[20*EXO_LANES + l]*(-ref[5*EXO_LANES + l] + q3dot) + pc[19*EXO_LANES + l]*(state[4*EXO_LANES + l] - ref[2*EXO_LANES + l]) - ref[8*EXO_LANES + l] + x19;
      const double x21 = -x20;
      const double par9 = pc[41*EXO_LANES + l];
      const double ctrl_q_R2_3 = pc[42*EXO_LANES + l] + par9*sin_q3;
      const double ctrl_q_R1_3 = ctrl_q_R2_3 + sin_q2_m_q3*pc[39*EXO_LANES + l];
      const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[43*EXO_LANES + l];
      const double x8 = pc[38*EXO_LANES + l];
      const double x12 = -ctrl_q_R2_3;
      const double ctrl_q_R1_2 = cos_q2*x8 + ctrl_q_R1_3 + ctrl_q_R2_2 + x12;
      const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[44*EXO_LANES + l];
      const double ctrl_q_A1_2 = sin_q2*x8;
      const double ctrl_q_A1_3 = cos_q2_m_q3*pc[40*EXO_LANES + l];
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_w3 = x1 + q3dot;
      const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
      const double ctrl_q_A2_3 = cos_q3*par9;
      const double ctrl_q_csum3 = -ctrl_q_A1_3*x5 - ctrl_q_A2_3*ctrl_q_wsq2;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x5 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
      const double ctrl_q_Gsum3 = cos_q1_m_q2_p_q3*pc[45*EXO_LANES + l];
      const double ctrl_q_Gsum2 = ctrl_q_Gsum3 + pc[46*EXO_LANES + l]*sin_q1_m_q2;
      const double ctrl_q_Gsum1 = ctrl_q_Gsum2 + pc[47*EXO_LANES + l]*sin_q1;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x22 = ctrl_q_Gsum1 + ctrl_q_R1_1*x15 + Mc1_2*x18 + ctrl_q_R1_3*x21 + ctrl_q_csum1;
      const double x23 = fmin(fmax(x22, pc[52*EXO_LANES + l]), pc[8*EXO_LANES + l]);
      const double x24 = -x23;
      const double x48 = -plant_q_Gsum1 - plant_q_csum1 + on*x47 + pc[53*EXO_LANES + l]*q1dot - x24 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x35)
      ));
      const double friction_fc2 = pc[15*EXO_LANES + l];
      const double x45 = pc[14*EXO_LANES + l] - x36*x44 - x38*x43;
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double cc_2 = -ctrl_q_csum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double x25 = Gc_2 + Mc1_2*x15 + ctrl_q_R2_2*x18 + x12*x21 + cc_2;
      const double x26 = fmin(fmax(x25, pc[54*EXO_LANES + l]), pc[16*EXO_LANES + l]);
      const double x27 = -x26;
      const double x46 = -G_2 - c_2 + on*x45 + pc[55*EXO_LANES + l]*q2dot - x27 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x35)
      ));
      const double friction_fc3 = pc[23*EXO_LANES + l];
      const double x40 = pc[22*EXO_LANES + l] + x36*x37 - x38*x39;
      const double Mc3_3 = pc[50*EXO_LANES + l];
      const double x28 = ctrl_q_Gsum3 + ctrl_q_R1_3*x15 + x12*x18 + Mc3_3*x21 + ctrl_q_csum3;
      const double x29 = fmin(fmax(x28, pc[56*EXO_LANES + l]), pc[24*EXO_LANES + l]);
      const double x30 = -x29;
      const double x41 = -plant_q_Gsum3 - plant_q_csum3 + on*x40 + pc[57*EXO_LANES + l]*q3dot - x30 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x35)
      ));
      const double plant_q_R1_1 = pc[34*EXO_LANES + l] + 2*plant_q_R1_2 - plant_q_R2_2;
      const double x32 = M1_2*M1_2;
      const double x33 = plant_q_R1_3*plant_q_R1_3;
      const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x31 + 2*M1_2*plant_q_R1_3*x7 - plant_q_R2_2*x33 + par16*x32;
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(x34*x41 + x42*x46 + x48*(plant_q_R2_2*M3_3 - x31));
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double x49 = -plant_q_R1_1*x7 + M1_2*plant_q_R1_3;
      const double M_x0_2 = M_idet*(x41*x49 + x42*x48 + x46*(plant_q_R1_1*M3_3 - x33));
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      const double M_x0_3 = M_idet*(x34*x48 + x41*(plant_q_R1_1*plant_q_R2_2 - x32) + x46*x49);
      dx[5*EXO_LANES + l] = M_x0_3;
      const double par24 = pc[58*EXO_LANES + l];
      const double x50 = x12*x12;
      const double x54 = Mc1_2*x12 - ctrl_q_R1_3*ctrl_q_R2_2;
      const double par17 = pc[51*EXO_LANES + l];
      const double x53 = Mc1_2*par17 + ctrl_q_R1_3*x12;
      const double excess1 = x22 + x24;
      const double excess2 = x25 + x27;
      const double excess3 = x28 + x30;
      const double x51 = Mc1_2*Mc1_2;
      const double x52 = ctrl_q_R1_3*ctrl_q_R1_3;
      const double Mc_det = ctrl_q_R1_1*ctrl_q_R2_2*Mc3_3 - ctrl_q_R1_1*x50 + 2*Mc1_2*ctrl_q_R1_3*x12 - ctrl_q_R2_2*x52 + par17*x51;
      const double Mc_idet = 1.0/Mc_det;
      const double Mc_x0_1 = Mc_idet*(-excess1*(ctrl_q_R2_2*Mc3_3 - x50) - excess2*x53 - excess3*x54);
      dx[6*EXO_LANES + l] = par24*x13 + par24*(Mc_x0_1 - x14);
      const double par25 = pc[59*EXO_LANES + l];
      const double x55 = -ctrl_q_R1_1*x12 + Mc1_2*ctrl_q_R1_3;
      const double Mc_x0_2 = Mc_idet*(-excess1*x53 - excess2*(ctrl_q_R1_1*Mc3_3 - x52) - excess3*x55);
      dx[7*EXO_LANES + l] = par25*x16 + par25*(Mc_x0_2 - x17);
      const double par26 = pc[60*EXO_LANES + l];
      const double Mc_x0_3 = Mc_idet*(-excess1*x54 - excess2*x55 - excess3*(ctrl_q_R1_1*ctrl_q_R2_2 - x51));
      dx[8*EXO_LANES + l] = par26*x19 + par26*(Mc_x0_3 - x20);
   }
}


/* closed loop, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, z1, z2, z3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dz1, dz2, dz3
 */
void exo3_lanes_hgo_do_lagrangian(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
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
      double sin_q3, cos_q3;
      const double carry_2 = state[4*EXO_LANES + l] - x_from[4*EXO_LANES + l];
      exo_carry(carry_2, sc_from[4*EXO_LANES + l], sc_from[5*EXO_LANES + l], &sin_q3, &cos_q3);
      double sin_qhat1, cos_qhat1;
      const double carry_3 = state[6*EXO_LANES + l] - x_from[6*EXO_LANES + l];
      exo_carry(carry_3, sc_from[6*EXO_LANES + l], sc_from[7*EXO_LANES + l], &sin_qhat1, &cos_qhat1);
      double sin_qhat2, cos_qhat2;
      const double carry_4 = state[8*EXO_LANES + l] - x_from[8*EXO_LANES + l];
      exo_carry(carry_4, sc_from[8*EXO_LANES + l], sc_from[9*EXO_LANES + l], &sin_qhat2, &cos_qhat2);
      double sin_qhat3, cos_qhat3;
      const double carry_5 = state[10*EXO_LANES + l] - x_from[10*EXO_LANES + l];
      exo_carry(carry_5, sc_from[10*EXO_LANES + l], sc_from[11*EXO_LANES + l], &sin_qhat3, &cos_qhat3);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      sc[4*EXO_LANES + l] = sin_q3;
      sc[5*EXO_LANES + l] = cos_q3;
      sc[6*EXO_LANES + l] = sin_qhat1;
      sc[7*EXO_LANES + l] = cos_qhat1;
      sc[8*EXO_LANES + l] = sin_qhat2;
      sc[9*EXO_LANES + l] = cos_qhat2;
      sc[10*EXO_LANES + l] = sin_qhat3;
      sc[11*EXO_LANES + l] = cos_qhat3;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX && fabs(carry_2) <= EXO_SERIES_MAX && fabs(carry_3) <= EXO_SERIES_MAX && fabs(carry_4) <= EXO_SERIES_MAX && fabs(carry_5) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M3_3 = pc[42*EXO_LANES + l], par1 = pc[25*EXO_LANES + l];
      const double plant_q_R2_3 = par1*sin_q3 + pc[26*EXO_LANES + l];
      const double plant_q_R2_2 = pc[27*EXO_LANES + l] + 2*plant_q_R2_3;
      const double x4 = -plant_q_R2_3;
      const double x11 = x4*x4;
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[23*EXO_LANES + l];
      const double x0 = pc[22*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*x0 + plant_q_R1_3 + plant_q_R2_2 + x4;
      const double M1_2 = -plant_q_R1_2;
      const double x14 = M1_2*x4 - plant_q_R1_3*plant_q_R2_2;
      const double par16 = pc[43*EXO_LANES + l];
      const double x36 = M1_2*par16 + plant_q_R1_3*x4;
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[55*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[57*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del2 = (state[4*EXO_LANES + l] - pc[59*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x15 = pc[9*EXO_LANES + l]*q1_del2 + pc[15*EXO_LANES + l]*q2_del2 + pc[21*EXO_LANES + l]*q3_del2;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[54*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[56*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del1 = (state[4*EXO_LANES + l] - pc[58*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x17 = pc[8*EXO_LANES + l]*q1_del1 + pc[14*EXO_LANES + l]*q2_del1 + pc[20*EXO_LANES + l]*q3_del1;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double plant_d3 = pc[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x18 = plant_d3*sin_q1_m_q2_p_q3;
      const double x37 = cos_q1_m_q2*plant_l2 - x18;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x16 = cos_q1_m_q2_p_q3*plant_d3;
      const double x38 = plant_l2*sin_q1_m_q2 + x16;
      const double x42 = on*(pc[7*EXO_LANES + l] + x15*(plant_l1*sin_q1 + x38) + x17*(cos_q1*plant_l1 + x37));
      const double plant_q_A1_2 = sin_q2*x0;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double plant_q_A1_3 = cos_q2_m_q3*pc[24*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l];
      const double plant_q_w2 = q1dot - q2dot;
      const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
      const double q3dot = state[5*EXO_LANES + l];
      const double plant_q_w3 = plant_q_w2 + q3dot;
      const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
      const double plant_q_A2_3 = cos_q3*par1;
      const double plant_q_wsq1 = q1dot*q1dot;
      const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
      const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
      const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[29*EXO_LANES + l];
      const double plant_q_Gsum2 = pc[30*EXO_LANES + l]*sin_q1_m_q2 + plant_q_Gsum3;
      const double plant_q_Gsum1 = pc[31*EXO_LANES + l]*sin_q1 + plant_q_Gsum2;
      const double what1 = state[7*EXO_LANES + l];
      const double x20 = -what1;
      const double x21 = -state[6*EXO_LANES + l];
      const double x22 = pc[6*EXO_LANES + l]*what1 + state[12*EXO_LANES + l];
      const double x23 = pc[5*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x20) + pc[4*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x21) - ref[6*EXO_LANES + l] + x22;
      const double x24 = -x23;
      const double what2 = state[9*EXO_LANES + l];
      const double x5 = -what2;
      const double x25 = -state[8*EXO_LANES + l];
      const double x26 = pc[12*EXO_LANES + l]*what2 + state[13*EXO_LANES + l];
      const double x27 = pc[11*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x5) + pc[10*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x25) - ref[7*EXO_LANES + l] + x26;
      const double x28 = -x27;
      const double what3 = state[11*EXO_LANES + l];
      const double x29 = -what3;
      const double x30 = -state[10*EXO_LANES + l];
      const double x31 = pc[18*EXO_LANES + l]*what3 + state[14*EXO_LANES + l];
      const double x32 = pc[17*EXO_LANES + l]*(-ref[5*EXO_LANES + l] - x29) + pc[16*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x30) - ref[8*EXO_LANES + l] + x31;
      const double x33 = -x32;
      const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
      const double par9 = pc[35*EXO_LANES + l];
      const double ctrl_qhat_R2_3 = pc[36*EXO_LANES + l] + par9*sin_qhat3;
      const double ctrl_qhat_R1_3 = ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*pc[33*EXO_LANES + l];
      const double ctrl_qhat_R2_2 = 2*ctrl_qhat_R2_3 + pc[37*EXO_LANES + l];
      const double x6 = pc[32*EXO_LANES + l];
      const double x10 = -ctrl_qhat_R2_3;
      const double ctrl_qhat_R1_2 = cos_qhat2*x6 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + x10;
      const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + pc[38*EXO_LANES + l];
      const double ctrl_qhat_A1_2 = sin_qhat2*x6;
      const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
      const double ctrl_qhat_A1_3 = cos_qhat2_m_qhat3*pc[34*EXO_LANES + l];
      const double ctrl_qhat_w2 = what1 + x5;
      const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
      const double ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
      const double ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
      const double ctrl_qhat_A2_3 = cos_qhat3*par9;
      const double ctrl_qhat_wsq1 = what1*what1;
      const double ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
      const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
      const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
      const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
      const double ctrl_qhat_Gsum3 = cos_qhat1_m_qhat2_p_qhat3*pc[39*EXO_LANES + l];
      const double ctrl_qhat_Gsum2 = ctrl_qhat_Gsum3 + pc[40*EXO_LANES + l]*sin_qhat1_m_qhat2;
      const double ctrl_qhat_Gsum1 = ctrl_qhat_Gsum2 + pc[41*EXO_LANES + l]*sin_qhat1;
      const double Mc1_2 = -ctrl_qhat_R1_2;
      const double x43 = ctrl_qhat_Gsum1 + ctrl_qhat_R1_1*x24 + Mc1_2*x28 + ctrl_qhat_R1_3*x33 + ctrl_qhat_csum1;
      const double x44 = -plant_q_Gsum1 - plant_q_csum1 + x42 + x43;
      const double x39 = on*(pc[13*EXO_LANES + l] - x15*x38 - x17*x37);
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double cc_2 = -ctrl_qhat_csum2;
      const double Gc_2 = -ctrl_qhat_Gsum2;
      const double x40 = Gc_2 + Mc1_2*x24 + ctrl_qhat_R2_2*x28 + x10*x33 + cc_2;
      const double x41 = -G_2 - c_2 + x39 + x40;
      const double x19 = on*(pc[19*EXO_LANES + l] + x15*x16 - x17*x18);
      const double x34 = ctrl_qhat_Gsum3 + ctrl_qhat_R1_3*x24 + x10*x28 + pc[44*EXO_LANES + l]*x33 + ctrl_qhat_csum3;
      const double x35 = -plant_q_Gsum3 - plant_q_csum3 + x19 + x34;
      const double plant_q_R1_1 = pc[28*EXO_LANES + l] + 2*plant_q_R1_2 - plant_q_R2_2;
      const double x12 = M1_2*M1_2;
      const double x13 = plant_q_R1_3*plant_q_R1_3;
      const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x11 + 2*M1_2*plant_q_R1_3*x4 - plant_q_R2_2*x13 + par16*x12;
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(x14*x35 + x36*x41 + x44*(plant_q_R2_2*M3_3 - x11));
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double x45 = -plant_q_R1_1*x4 + M1_2*plant_q_R1_3;
      const double M_x0_2 = M_idet*(x35*x45 + x36*x44 + x41*(plant_q_R1_1*M3_3 - x13));
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      const double M_x0_3 = M_idet*(x14*x44 + x35*(plant_q_R1_1*plant_q_R2_2 - x12) + x41*x45);
      dx[5*EXO_LANES + l] = M_x0_3;
      const double x46 = -state[0*EXO_LANES + l] - x21;
      dx[6*EXO_LANES + l] = pc[45*EXO_LANES + l]*x46 - x20;
      const double hgo_uses_tauhat = pc[3*EXO_LANES + l];
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x22 + pc[46*EXO_LANES + l]*x46 - x23;
      const double x47 = -state[2*EXO_LANES + l] - x25;
      dx[8*EXO_LANES + l] = pc[47*EXO_LANES + l]*x47 - x5;
      dx[9*EXO_LANES + l] = hgo_uses_tauhat*x26 + pc[48*EXO_LANES + l]*x47 - x27;
      const double x48 = -state[4*EXO_LANES + l] - x30;
      dx[10*EXO_LANES + l] = pc[49*EXO_LANES + l]*x48 - x29;
      dx[11*EXO_LANES + l] = hgo_uses_tauhat*x31 + pc[50*EXO_LANES + l]*x48 - x32;
      const double par23 = pc[51*EXO_LANES + l];
      dx[12*EXO_LANES + l] = par23*x22 + par23*x24;
      const double par24 = pc[52*EXO_LANES + l];
      dx[13*EXO_LANES + l] = par24*x26 + par24*x28;
      const double par25 = pc[53*EXO_LANES + l];
      dx[14*EXO_LANES + l] = par25*x31 + par25*x33;
   }
}


/* closed loop, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, z1, z2, z3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dz1, dz2, dz3
 */
void exo3_lanes_hgo_do_lagrangian_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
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
      double sin_q3, cos_q3;
      const double carry_2 = state[4*EXO_LANES + l] - x_from[4*EXO_LANES + l];
      exo_carry(carry_2, sc_from[4*EXO_LANES + l], sc_from[5*EXO_LANES + l], &sin_q3, &cos_q3);
      double sin_qhat1, cos_qhat1;
      const double carry_3 = state[6*EXO_LANES + l] - x_from[6*EXO_LANES + l];
      exo_carry(carry_3, sc_from[6*EXO_LANES + l], sc_from[7*EXO_LANES + l], &sin_qhat1, &cos_qhat1);
      double sin_qhat2, cos_qhat2;
      const double carry_4 = state[8*EXO_LANES + l] - x_from[8*EXO_LANES + l];
      exo_carry(carry_4, sc_from[8*EXO_LANES + l], sc_from[9*EXO_LANES + l], &sin_qhat2, &cos_qhat2);
      double sin_qhat3, cos_qhat3;
      const double carry_5 = state[10*EXO_LANES + l] - x_from[10*EXO_LANES + l];
      exo_carry(carry_5, sc_from[10*EXO_LANES + l], sc_from[11*EXO_LANES + l], &sin_qhat3, &cos_qhat3);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      sc[4*EXO_LANES + l] = sin_q3;
      sc[5*EXO_LANES + l] = cos_q3;
      sc[6*EXO_LANES + l] = sin_qhat1;
      sc[7*EXO_LANES + l] = cos_qhat1;
      sc[8*EXO_LANES + l] = sin_qhat2;
      sc[9*EXO_LANES + l] = cos_qhat2;
      sc[10*EXO_LANES + l] = sin_qhat3;
      sc[11*EXO_LANES + l] = cos_qhat3;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX && fabs(carry_2) <= EXO_SERIES_MAX && fabs(carry_3) <= EXO_SERIES_MAX && fabs(carry_4) <= EXO_SERIES_MAX && fabs(carry_5) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M3_3 = pc[49*EXO_LANES + l], par1 = pc[32*EXO_LANES + l];
      const double plant_q_R2_3 = par1*sin_q3 + pc[33*EXO_LANES + l];
      const double plant_q_R2_2 = pc[34*EXO_LANES + l] + 2*plant_q_R2_3;
      const double x4 = -plant_q_R2_3;
      const double x34 = x4*x4;
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[30*EXO_LANES + l];
      const double x0 = pc[29*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*x0 + plant_q_R1_3 + plant_q_R2_2 + x4;
      const double M1_2 = -plant_q_R1_2;
      const double x37 = M1_2*x4 - plant_q_R1_3*plant_q_R2_2;
      const double par16 = pc[50*EXO_LANES + l];
      const double x45 = M1_2*par16 + plant_q_R1_3*x4;
      const double friction_fc1 = pc[8*EXO_LANES + l], x38 = pc[28*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[69*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[71*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del2 = (state[4*EXO_LANES + l] - pc[73*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x39 = pc[11*EXO_LANES + l]*q1_del2 + pc[19*EXO_LANES + l]*q2_del2 + pc[27*EXO_LANES + l]*q3_del2;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[68*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[70*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del1 = (state[4*EXO_LANES + l] - pc[72*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x41 = pc[10*EXO_LANES + l]*q1_del1 + pc[18*EXO_LANES + l]*q2_del1 + pc[26*EXO_LANES + l]*q3_del1;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double plant_d3 = pc[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x42 = plant_d3*sin_q1_m_q2_p_q3;
      const double x46 = cos_q1_m_q2*plant_l2 - x42;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x40 = cos_q1_m_q2_p_q3*plant_d3;
      const double x47 = plant_l2*sin_q1_m_q2 + x40;
      const double x50 = pc[7*EXO_LANES + l] + x39*(plant_l1*sin_q1 + x47) + x41*(cos_q1*plant_l1 + x46);
      const double plant_q_A1_2 = sin_q2*x0;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double plant_q_A1_3 = cos_q2_m_q3*pc[31*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l];
      const double plant_q_w2 = q1dot - q2dot;
      const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
      const double q3dot = state[5*EXO_LANES + l];
      const double plant_q_w3 = plant_q_w2 + q3dot;
      const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
      const double plant_q_A2_3 = cos_q3*par1;
      const double plant_q_wsq1 = q1dot*q1dot;
      const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
      const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
      const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[36*EXO_LANES + l];
      const double plant_q_Gsum2 = pc[37*EXO_LANES + l]*sin_q1_m_q2 + plant_q_Gsum3;
      const double plant_q_Gsum1 = pc[38*EXO_LANES + l]*sin_q1 + plant_q_Gsum2;
      const double what1 = state[7*EXO_LANES + l];
      const double x11 = -what1;
      const double x12 = -state[6*EXO_LANES + l];
      const double x13 = pc[6*EXO_LANES + l]*what1 + state[12*EXO_LANES + l];
      const double x14 = pc[5*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x11) + pc[4*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x12) - ref[6*EXO_LANES + l] + x13;
      const double x15 = -x14;
      const double what2 = state[9*EXO_LANES + l];
      const double x5 = -what2;
      const double x16 = -state[8*EXO_LANES + l];
      const double x17 = pc[14*EXO_LANES + l]*what2 + state[13*EXO_LANES + l];
      const double x18 = pc[13*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x5) + pc[12*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x16) - ref[7*EXO_LANES + l] + x17;
      const double x19 = -x18;
      const double what3 = state[11*EXO_LANES + l];
      const double x20 = -what3;
      const double x21 = -state[10*EXO_LANES + l];
      const double x22 = pc[22*EXO_LANES + l]*what3 + state[14*EXO_LANES + l];
      const double x23 = pc[21*EXO_LANES + l]*(-ref[5*EXO_LANES + l] - x20) + pc[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x21) - ref[8*EXO_LANES + l] + x22;
      const double x24 = -x23;
      const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
      const double par9 = pc[42*EXO_LANES + l];
      const double ctrl_qhat_R2_3 = pc[43*EXO_LANES + l] + par9*sin_qhat3;
      const double ctrl_qhat_R1_3 = ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*pc[40*EXO_LANES + l];
      const double ctrl_qhat_R2_2 = 2*ctrl_qhat_R2_3 + pc[44*EXO_LANES + l];
      const double x6 = pc[39*EXO_LANES + l];
      const double x10 = -ctrl_qhat_R2_3;
      const double ctrl_qhat_R1_2 = cos_qhat2*x6 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + x10;
      const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + pc[45*EXO_LANES + l];
      const double ctrl_qhat_A1_2 = sin_qhat2*x6;
      const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
      const double ctrl_qhat_A1_3 = cos_qhat2_m_qhat3*pc[41*EXO_LANES + l];
      const double ctrl_qhat_w2 = what1 + x5;
      const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
      const double ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
      const double ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
      const double ctrl_qhat_A2_3 = cos_qhat3*par9;
      const double ctrl_qhat_wsq1 = what1*what1;
      const double ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
      const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
      const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
      const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
      const double ctrl_qhat_Gsum3 = cos_qhat1_m_qhat2_p_qhat3*pc[46*EXO_LANES + l];
      const double ctrl_qhat_Gsum2 = ctrl_qhat_Gsum3 + pc[47*EXO_LANES + l]*sin_qhat1_m_qhat2;
      const double ctrl_qhat_Gsum1 = ctrl_qhat_Gsum2 + pc[48*EXO_LANES + l]*sin_qhat1;
      const double Mc1_2 = -ctrl_qhat_R1_2;
      const double x25 = ctrl_qhat_Gsum1 + ctrl_qhat_R1_1*x15 + Mc1_2*x19 + ctrl_qhat_R1_3*x24 + ctrl_qhat_csum1;
      const double x26 = fmin(fmax(x25, pc[53*EXO_LANES + l]), pc[9*EXO_LANES + l]);
      const double x27 = -x26;
      const double x51 = -plant_q_Gsum1 - plant_q_csum1 + on*x50 + pc[54*EXO_LANES + l]*q1dot - x27 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x38)
      ));
      const double friction_fc2 = pc[16*EXO_LANES + l];
      const double x48 = pc[15*EXO_LANES + l] - x39*x47 - x41*x46;
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double cc_2 = -ctrl_qhat_csum2;
      const double Gc_2 = -ctrl_qhat_Gsum2;
      const double x28 = Gc_2 + Mc1_2*x15 + ctrl_qhat_R2_2*x19 + x10*x24 + cc_2;
      const double x29 = fmin(fmax(x28, pc[55*EXO_LANES + l]), pc[17*EXO_LANES + l]);
      const double x30 = -x29;
      const double x49 = -G_2 - c_2 + on*x48 + pc[56*EXO_LANES + l]*q2dot - x30 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x38)
      ));
      const double friction_fc3 = pc[24*EXO_LANES + l];
      const double x43 = pc[23*EXO_LANES + l] + x39*x40 - x41*x42;
      const double Mc3_3 = pc[51*EXO_LANES + l];
      const double x31 = ctrl_qhat_Gsum3 + ctrl_qhat_R1_3*x15 + x10*x19 + Mc3_3*x24 + ctrl_qhat_csum3;
      const double x32 = fmin(fmax(x31, pc[57*EXO_LANES + l]), pc[25*EXO_LANES + l]);
      const double x33 = -x32;
      const double x44 = -plant_q_Gsum3 - plant_q_csum3 + on*x43 + pc[58*EXO_LANES + l]*q3dot - x33 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x38)
      ));
      const double plant_q_R1_1 = pc[35*EXO_LANES + l] + 2*plant_q_R1_2 - plant_q_R2_2;
      const double x35 = M1_2*M1_2;
      const double x36 = plant_q_R1_3*plant_q_R1_3;
      const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x34 + 2*M1_2*plant_q_R1_3*x4 - plant_q_R2_2*x36 + par16*x35;
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(x37*x44 + x45*x49 + x51*(plant_q_R2_2*M3_3 - x34));
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double x52 = -plant_q_R1_1*x4 + M1_2*plant_q_R1_3;
      const double M_x0_2 = M_idet*(x44*x52 + x45*x51 + x49*(plant_q_R1_1*M3_3 - x36));
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      const double M_x0_3 = M_idet*(x37*x51 + x44*(plant_q_R1_1*plant_q_R2_2 - x35) + x49*x52);
      dx[5*EXO_LANES + l] = M_x0_3;
      const double x62 = -state[0*EXO_LANES + l] - x12;
      dx[6*EXO_LANES + l] = pc[59*EXO_LANES + l]*x62 - x11;
      const double hgo_uses_tauhat = pc[3*EXO_LANES + l];
      const double x53 = x10*x10;
      const double x57 = Mc1_2*x10 - ctrl_qhat_R1_3*ctrl_qhat_R2_2;
      const double par17 = pc[52*EXO_LANES + l];
      const double x56 = Mc1_2*par17 + ctrl_qhat_R1_3*x10;
      const double excess1 = x25 + x27;
      const double excess2 = x28 + x30;
      const double excess3 = x31 + x33;
      const double x54 = Mc1_2*Mc1_2;
      const double x55 = ctrl_qhat_R1_3*ctrl_qhat_R1_3;
      const double Mc_det = ctrl_qhat_R1_1*ctrl_qhat_R2_2*Mc3_3 - ctrl_qhat_R1_1*x53 + 2*Mc1_2*ctrl_qhat_R1_3*x10 - ctrl_qhat_R2_2*x55 + par17*x54;
      const double Mc_idet = 1.0/Mc_det;
      const double x58 = Mc_idet*(-excess1*(ctrl_qhat_R2_2*Mc3_3 - x53) - excess2*x56 - excess3*x57);
      dx[7*EXO_LANES + l] = x58 + hgo_uses_tauhat*x13 + pc[60*EXO_LANES + l]*x62 - x14;
      const double x63 = -state[2*EXO_LANES + l] - x16;
      dx[8*EXO_LANES + l] = pc[61*EXO_LANES + l]*x63 - x5;
      const double x59 = -ctrl_qhat_R1_1*x10 + Mc1_2*ctrl_qhat_R1_3;
      const double x60 = Mc_idet*(-excess1*x56 - excess2*(ctrl_qhat_R1_1*Mc3_3 - x55) - excess3*x59);
      dx[9*EXO_LANES + l] = x60 + hgo_uses_tauhat*x17 + pc[62*EXO_LANES + l]*x63 - x18;
      const double x64 = -state[4*EXO_LANES + l] - x21;
      dx[10*EXO_LANES + l] = pc[63*EXO_LANES + l]*x64 - x20;
      const double x61 = Mc_idet*(-excess1*x57 - excess2*x59 - excess3*(ctrl_qhat_R1_1*ctrl_qhat_R2_2 - x54));
      dx[11*EXO_LANES + l] = x61 + hgo_uses_tauhat*x22 + pc[64*EXO_LANES + l]*x64 - x23;
      const double par30 = pc[65*EXO_LANES + l];
      dx[12*EXO_LANES + l] = par30*x13 + par30*(x58 - x14);
      const double par31 = pc[66*EXO_LANES + l];
      dx[13*EXO_LANES + l] = par31*x17 + par31*(x60 - x18);
      const double par32 = pc[67*EXO_LANES + l];
      dx[14*EXO_LANES + l] = par32*x22 + par32*(x61 - x23);
   }
}


/* closed loop, beyond the paper: momentum DO, full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, xi1, xi2, xi3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dxi1, dxi2, dxi3
 */
void exo3_lanes_do_full_state_momentum_lagrangian(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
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
      double sin_q3, cos_q3;
      const double carry_2 = state[4*EXO_LANES + l] - x_from[4*EXO_LANES + l];
      exo_carry(carry_2, sc_from[4*EXO_LANES + l], sc_from[5*EXO_LANES + l], &sin_q3, &cos_q3);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      sc[4*EXO_LANES + l] = sin_q3;
      sc[5*EXO_LANES + l] = cos_q3;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX && fabs(carry_2) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M3_3 = pc[41*EXO_LANES + l], par7 = pc[24*EXO_LANES + l];
      const double plant_q_R2_3 = par7*sin_q3 + pc[25*EXO_LANES + l];
      const double plant_q_R2_2 = pc[26*EXO_LANES + l] + 2*plant_q_R2_3;
      const double x7 = -plant_q_R2_3;
      const double x16 = x7*x7;
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[22*EXO_LANES + l];
      const double x2 = pc[21*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*x2 + plant_q_R1_3 + plant_q_R2_2 + x7;
      const double M1_2 = -plant_q_R1_2;
      const double x25 = M1_2*x7 - plant_q_R1_3*plant_q_R2_2;
      const double par22 = pc[42*EXO_LANES + l];
      const double x37 = M1_2*par22 + plant_q_R1_3*x7;
      const double plant_q_R1_1 = pc[27*EXO_LANES + l] + 2*plant_q_R1_2 - plant_q_R2_2;
      const double x17 = M1_2*M1_2;
      const double x18 = plant_q_R1_3*plant_q_R1_3;
      const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x16 + 2*M1_2*plant_q_R1_3*x7 - plant_q_R2_2*x18 + par22*x17;
      const double M_idet = 1.0/M_det;
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[46*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[48*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del2 = (state[4*EXO_LANES + l] - pc[50*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x26 = pc[6*EXO_LANES + l]*q1_del2 + pc[10*EXO_LANES + l]*q2_del2 + pc[14*EXO_LANES + l]*q3_del2;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[45*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[47*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del1 = (state[4*EXO_LANES + l] - pc[49*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x28 = pc[5*EXO_LANES + l]*q1_del1 + pc[9*EXO_LANES + l]*q2_del1 + pc[13*EXO_LANES + l]*q3_del1;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double plant_d3 = pc[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x29 = plant_d3*sin_q1_m_q2_p_q3;
      const double x38 = cos_q1_m_q2*plant_l2 - x29;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x27 = cos_q1_m_q2_p_q3*plant_d3;
      const double x39 = plant_l2*sin_q1_m_q2 + x27;
      const double x44 = on*(pc[4*EXO_LANES + l] + x26*(plant_l1*sin_q1 + x39) + x28*(cos_q1*plant_l1 + x38));
      const double plant_q_A1_2 = sin_q2*x2;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double plant_q_A1_3 = cos_q2_m_q3*pc[23*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l];
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double q3dot = state[5*EXO_LANES + l];
      const double plant_q_w3 = x1 + q3dot;
      const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
      const double x5 = q1dot*q1dot;
      const double plant_q_A2_3 = cos_q3*par7;
      const double plant_q_csum3 = -plant_q_A1_3*x5 - plant_q_A2_3*plant_q_wsq2;
      const double plant_q_csum2 = -plant_q_A1_2*x5 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
      const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[28*EXO_LANES + l];
      const double plant_q_Gsum2 = pc[29*EXO_LANES + l]*sin_q1_m_q2 + plant_q_Gsum3;
      const double plant_q_Gsum1 = pc[30*EXO_LANES + l]*sin_q1 + plant_q_Gsum2;
      const double ctrl_q_Gsum3 = cos_q1_m_q2_p_q3*pc[38*EXO_LANES + l];
      const double ctrl_q_Gsum2 = ctrl_q_Gsum3 + pc[39*EXO_LANES + l]*sin_q1_m_q2;
      const double ctrl_q_Gsum1 = ctrl_q_Gsum2 + pc[40*EXO_LANES + l]*sin_q1;
      const double x31 = pc[15*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q1dot) + pc[16*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[6*EXO_LANES + l];
      const double x32 = pc[17*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x0) + pc[18*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[7*EXO_LANES + l];
      const double x33 = pc[19*EXO_LANES + l]*(-ref[5*EXO_LANES + l] + q3dot) + pc[20*EXO_LANES + l]*(state[4*EXO_LANES + l] - ref[2*EXO_LANES + l]) + ref[8*EXO_LANES + l];
      const double par15 = pc[34*EXO_LANES + l];
      const double ctrl_q_R2_3 = par15*sin_q3 + pc[35*EXO_LANES + l];
      const double ctrl_q_R1_3 = ctrl_q_R2_3 + sin_q2_m_q3*pc[32*EXO_LANES + l];
      const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[36*EXO_LANES + l];
      const double x8 = pc[31*EXO_LANES + l];
      const double x12 = -ctrl_q_R2_3;
      const double ctrl_q_R1_2 = cos_q2*x8 + ctrl_q_R1_3 + ctrl_q_R2_2 + x12;
      const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[37*EXO_LANES + l];
      const double ctrl_q_A1_2 = sin_q2*x8;
      const double ctrl_q_A1_3 = cos_q2_m_q3*pc[33*EXO_LANES + l];
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_w3 = x1 + q3dot;
      const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
      const double ctrl_q_A2_3 = cos_q3*par15;
      const double ctrl_q_csum3 = -ctrl_q_A1_3*x5 - ctrl_q_A2_3*ctrl_q_wsq2;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x5 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x19 = pc[3*EXO_LANES + l]*(ctrl_q_R1_1*q1dot + Mc1_2*q2dot + ctrl_q_R1_3*q3dot - state[6*EXO_LANES + l]);
      const double x45 = ctrl_q_R1_1*x31 + Mc1_2*x32 + ctrl_q_R1_3*x33 + ctrl_q_csum1 - x19;
      const double x46 = ctrl_q_Gsum1 + x45;
      const double x47 = -plant_q_Gsum1 - plant_q_csum1 + x44 + x46;
      const double x40 = on*(pc[8*EXO_LANES + l] - x26*x39 - x28*x38);
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double x20 = pc[7*EXO_LANES + l]*(Mc1_2*q1dot + ctrl_q_R2_2*q2dot + x12*q3dot - state[7*EXO_LANES + l]);
      const double cc_2 = -ctrl_q_csum2;
      const double x41 = Mc1_2*x31 + ctrl_q_R2_2*x32 + x12*x33 + cc_2 - x20;
      const double x42 = Gc_2 + x41;
      const double x43 = -G_2 - c_2 + x40 + x42;
      const double x30 = on*(pc[12*EXO_LANES + l] + x26*x27 - x28*x29);
      const double Mc3_3 = pc[43*EXO_LANES + l];
      const double x21 = pc[11*EXO_LANES + l]*(ctrl_q_R1_3*q1dot + x12*q2dot + Mc3_3*q3dot - state[8*EXO_LANES + l]);
      const double x34 = ctrl_q_R1_3*x31 + x12*x32 + Mc3_3*x33 + ctrl_q_csum3 - x21;
      const double x35 = ctrl_q_Gsum3 + x34;
      const double x36 = -plant_q_Gsum3 - plant_q_csum3 + x30 + x35;
      const double M_x0_1 = M_idet*(x25*x36 + x37*x43 + x47*(plant_q_R2_2*M3_3 - x16));
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double x48 = -plant_q_R1_1*x7 + M1_2*plant_q_R1_3;
      const double M_x0_2 = M_idet*(x36*x48 + x37*x47 + x43*(plant_q_R1_1*M3_3 - x18));
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      const double M_x0_3 = M_idet*(x25*x47 + x36*(plant_q_R1_1*plant_q_R2_2 - x17) + x43*x48);
      dx[5*EXO_LANES + l] = M_x0_3;
      const double ctrl_q_tsum3 = -ctrl_q_w3*(-ctrl_q_A1_3*q1dot - ctrl_q_A2_3*x1);
      const double ctrl_q_tsum2 = ctrl_q_tsum3 - x1*(-ctrl_q_A1_2*q1dot + ctrl_q_A2_3*ctrl_q_w3);
      const double ctrl_q_tsum1 = ctrl_q_tsum2 - q1dot*(ctrl_q_A1_2*x1 + ctrl_q_A1_3*ctrl_q_w3);
      dx[6*EXO_LANES + l] = ctrl_q_tsum1 + x19 + x45;
      dx[7*EXO_LANES + l] = -ctrl_q_tsum2 + x20 + x41;
      dx[8*EXO_LANES + l] = ctrl_q_tsum3 + x21 + x34;
   }
}


/* closed loop, with plant friction and actuator limit, beyond the paper: momentum DO, full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, xi1, xi2, xi3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dxi1, dxi2, dxi3
 */
void exo3_lanes_do_full_state_momentum_lagrangian_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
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
      double sin_q3, cos_q3;
      const double carry_2 = state[4*EXO_LANES + l] - x_from[4*EXO_LANES + l];
      exo_carry(carry_2, sc_from[4*EXO_LANES + l], sc_from[5*EXO_LANES + l], &sin_q3, &cos_q3);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      sc[4*EXO_LANES + l] = sin_q3;
      sc[5*EXO_LANES + l] = cos_q3;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX && fabs(carry_2) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M3_3 = pc[48*EXO_LANES + l], par7 = pc[31*EXO_LANES + l];
      const double plant_q_R2_3 = par7*sin_q3 + pc[32*EXO_LANES + l];
      const double plant_q_R2_2 = pc[33*EXO_LANES + l] + 2*plant_q_R2_3;
      const double x7 = -plant_q_R2_3;
      const double x16 = x7*x7;
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[29*EXO_LANES + l];
      const double x2 = pc[28*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*x2 + plant_q_R1_3 + plant_q_R2_2 + x7;
      const double M1_2 = -plant_q_R1_2;
      const double x40 = M1_2*x7 - plant_q_R1_3*plant_q_R2_2;
      const double par22 = pc[49*EXO_LANES + l];
      const double x48 = M1_2*par22 + plant_q_R1_3*x7;
      const double plant_q_R1_1 = pc[34*EXO_LANES + l] + 2*plant_q_R1_2 - plant_q_R2_2;
      const double x17 = M1_2*M1_2;
      const double x18 = plant_q_R1_3*plant_q_R1_3;
      const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x16 + 2*M1_2*plant_q_R1_3*x7 - plant_q_R2_2*x18 + par22*x17;
      const double M_idet = 1.0/M_det;
      const double friction_fc1 = pc[5*EXO_LANES + l], x41 = pc[27*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[59*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[61*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del2 = (state[4*EXO_LANES + l] - pc[63*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x42 = pc[8*EXO_LANES + l]*q1_del2 + pc[14*EXO_LANES + l]*q2_del2 + pc[20*EXO_LANES + l]*q3_del2;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[58*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[60*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del1 = (state[4*EXO_LANES + l] - pc[62*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x44 = pc[7*EXO_LANES + l]*q1_del1 + pc[13*EXO_LANES + l]*q2_del1 + pc[19*EXO_LANES + l]*q3_del1;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double plant_d3 = pc[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x45 = plant_d3*sin_q1_m_q2_p_q3;
      const double x49 = cos_q1_m_q2*plant_l2 - x45;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x43 = cos_q1_m_q2_p_q3*plant_d3;
      const double x50 = plant_l2*sin_q1_m_q2 + x43;
      const double x53 = pc[4*EXO_LANES + l] + x42*(plant_l1*sin_q1 + x50) + x44*(cos_q1*plant_l1 + x49);
      const double plant_q_A1_2 = sin_q2*x2;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double plant_q_A1_3 = cos_q2_m_q3*pc[30*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l];
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double q3dot = state[5*EXO_LANES + l];
      const double plant_q_w3 = x1 + q3dot;
      const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
      const double x5 = q1dot*q1dot;
      const double plant_q_A2_3 = cos_q3*par7;
      const double plant_q_csum3 = -plant_q_A1_3*x5 - plant_q_A2_3*plant_q_wsq2;
      const double plant_q_csum2 = -plant_q_A1_2*x5 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
      const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[35*EXO_LANES + l];
      const double plant_q_Gsum2 = pc[36*EXO_LANES + l]*sin_q1_m_q2 + plant_q_Gsum3;
      const double plant_q_Gsum1 = pc[37*EXO_LANES + l]*sin_q1 + plant_q_Gsum2;
      const double ctrl_q_Gsum3 = cos_q1_m_q2_p_q3*pc[45*EXO_LANES + l];
      const double ctrl_q_Gsum2 = ctrl_q_Gsum3 + pc[46*EXO_LANES + l]*sin_q1_m_q2;
      const double ctrl_q_Gsum1 = ctrl_q_Gsum2 + pc[47*EXO_LANES + l]*sin_q1;
      const double x20 = pc[21*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q1dot) + pc[22*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[6*EXO_LANES + l];
      const double x21 = pc[23*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x0) + pc[24*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[7*EXO_LANES + l];
      const double x22 = pc[25*EXO_LANES + l]*(-ref[5*EXO_LANES + l] + q3dot) + pc[26*EXO_LANES + l]*(state[4*EXO_LANES + l] - ref[2*EXO_LANES + l]) + ref[8*EXO_LANES + l];
      const double par15 = pc[41*EXO_LANES + l];
      const double ctrl_q_R2_3 = par15*sin_q3 + pc[42*EXO_LANES + l];
      const double ctrl_q_R1_3 = ctrl_q_R2_3 + sin_q2_m_q3*pc[39*EXO_LANES + l];
      const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[43*EXO_LANES + l];
      const double x8 = pc[38*EXO_LANES + l];
      const double x12 = -ctrl_q_R2_3;
      const double ctrl_q_R1_2 = cos_q2*x8 + ctrl_q_R1_3 + ctrl_q_R2_2 + x12;
      const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[44*EXO_LANES + l];
      const double ctrl_q_A1_2 = sin_q2*x8;
      const double ctrl_q_A1_3 = cos_q2_m_q3*pc[40*EXO_LANES + l];
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_w3 = x1 + q3dot;
      const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
      const double ctrl_q_A2_3 = cos_q3*par15;
      const double ctrl_q_csum3 = -ctrl_q_A1_3*x5 - ctrl_q_A2_3*ctrl_q_wsq2;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x5 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x19 = pc[3*EXO_LANES + l]*(ctrl_q_R1_1*q1dot + Mc1_2*q2dot + ctrl_q_R1_3*q3dot - state[6*EXO_LANES + l]);
      const double x23 = ctrl_q_R1_1*x20 + Mc1_2*x21 + ctrl_q_R1_3*x22 + ctrl_q_csum1 - x19;
      const double x24 = ctrl_q_Gsum1 + x23;
      const double x25 = fmin(fmax(x24, pc[52*EXO_LANES + l]), pc[6*EXO_LANES + l]);
      const double x26 = -x25;
      const double x54 = -plant_q_Gsum1 - plant_q_csum1 + on*x53 + pc[53*EXO_LANES + l]*q1dot - x26 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x41)
      ));
      const double friction_fc2 = pc[11*EXO_LANES + l];
      const double x51 = pc[10*EXO_LANES + l] - x42*x50 - x44*x49;
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double x27 = pc[9*EXO_LANES + l]*(Mc1_2*q1dot + ctrl_q_R2_2*q2dot + x12*q3dot - state[7*EXO_LANES + l]);
      const double cc_2 = -ctrl_q_csum2;
      const double x28 = Mc1_2*x20 + ctrl_q_R2_2*x21 + x12*x22 + cc_2 - x27;
      const double x29 = Gc_2 + x28;
      const double x30 = fmin(fmax(x29, pc[54*EXO_LANES + l]), pc[12*EXO_LANES + l]);
      const double x31 = -x30;
      const double x52 = -G_2 - c_2 + on*x51 + pc[55*EXO_LANES + l]*q2dot - x31 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x41)
      ));
      const double friction_fc3 = pc[17*EXO_LANES + l];
      const double x46 = pc[16*EXO_LANES + l] + x42*x43 - x44*x45;
      const double Mc3_3 = pc[50*EXO_LANES + l];
      const double x32 = pc[15*EXO_LANES + l]*(ctrl_q_R1_3*q1dot + x12*q2dot + Mc3_3*q3dot - state[8*EXO_LANES + l]);
      const double x36 = ctrl_q_R1_3*x20 + x12*x21 + Mc3_3*x22 + ctrl_q_csum3 - x32;
      const double x37 = ctrl_q_Gsum3 + x36;
      const double x38 = fmin(fmax(x37, pc[56*EXO_LANES + l]), pc[18*EXO_LANES + l]);
      const double x39 = -x38;
      const double x47 = -plant_q_Gsum3 - plant_q_csum3 + on*x46 + pc[57*EXO_LANES + l]*q3dot - x39 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x41)
      ));
      const double M_x0_1 = M_idet*(x40*x47 + x48*x52 + x54*(plant_q_R2_2*M3_3 - x16));
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double x55 = -plant_q_R1_1*x7 + M1_2*plant_q_R1_3;
      const double M_x0_2 = M_idet*(x47*x55 + x48*x54 + x52*(plant_q_R1_1*M3_3 - x18));
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      const double M_x0_3 = M_idet*(x40*x54 + x47*(plant_q_R1_1*plant_q_R2_2 - x17) + x52*x55);
      dx[5*EXO_LANES + l] = M_x0_3;
      const double ctrl_q_tsum3 = -ctrl_q_w3*(-ctrl_q_A1_3*q1dot - ctrl_q_A2_3*x1);
      const double ctrl_q_tsum2 = ctrl_q_tsum3 - x1*(-ctrl_q_A1_2*q1dot + ctrl_q_A2_3*ctrl_q_w3);
      const double ctrl_q_tsum1 = ctrl_q_tsum2 - q1dot*(ctrl_q_A1_2*x1 + ctrl_q_A1_3*ctrl_q_w3);
      const double excess1 = x24 + x26;
      dx[6*EXO_LANES + l] = ctrl_q_tsum1 - excess1 + x19 + x23;
      const double excess2 = x29 + x31;
      dx[7*EXO_LANES + l] = -ctrl_q_tsum2 - excess2 + x27 + x28;
      const double excess3 = x37 + x39;
      dx[8*EXO_LANES + l] = ctrl_q_tsum3 - excess3 + x32 + x36;
   }
}


/* closed loop, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, xi1, xi2, xi3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dxi1, dxi2, dxi3
 */
void exo3_lanes_hgo_do_momentum_lagrangian(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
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
      double sin_q3, cos_q3;
      const double carry_2 = state[4*EXO_LANES + l] - x_from[4*EXO_LANES + l];
      exo_carry(carry_2, sc_from[4*EXO_LANES + l], sc_from[5*EXO_LANES + l], &sin_q3, &cos_q3);
      double sin_qhat1, cos_qhat1;
      const double carry_3 = state[6*EXO_LANES + l] - x_from[6*EXO_LANES + l];
      exo_carry(carry_3, sc_from[6*EXO_LANES + l], sc_from[7*EXO_LANES + l], &sin_qhat1, &cos_qhat1);
      double sin_qhat2, cos_qhat2;
      const double carry_4 = state[8*EXO_LANES + l] - x_from[8*EXO_LANES + l];
      exo_carry(carry_4, sc_from[8*EXO_LANES + l], sc_from[9*EXO_LANES + l], &sin_qhat2, &cos_qhat2);
      double sin_qhat3, cos_qhat3;
      const double carry_5 = state[10*EXO_LANES + l] - x_from[10*EXO_LANES + l];
      exo_carry(carry_5, sc_from[10*EXO_LANES + l], sc_from[11*EXO_LANES + l], &sin_qhat3, &cos_qhat3);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      sc[4*EXO_LANES + l] = sin_q3;
      sc[5*EXO_LANES + l] = cos_q3;
      sc[6*EXO_LANES + l] = sin_qhat1;
      sc[7*EXO_LANES + l] = cos_qhat1;
      sc[8*EXO_LANES + l] = sin_qhat2;
      sc[9*EXO_LANES + l] = cos_qhat2;
      sc[10*EXO_LANES + l] = sin_qhat3;
      sc[11*EXO_LANES + l] = cos_qhat3;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX && fabs(carry_2) <= EXO_SERIES_MAX && fabs(carry_3) <= EXO_SERIES_MAX && fabs(carry_4) <= EXO_SERIES_MAX && fabs(carry_5) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M3_3 = pc[42*EXO_LANES + l], par1 = pc[25*EXO_LANES + l];
      const double plant_q_R2_3 = par1*sin_q3 + pc[26*EXO_LANES + l];
      const double plant_q_R2_2 = pc[27*EXO_LANES + l] + 2*plant_q_R2_3;
      const double x4 = -plant_q_R2_3;
      const double x14 = x4*x4;
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[23*EXO_LANES + l];
      const double x0 = pc[22*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*x0 + plant_q_R1_3 + plant_q_R2_2 + x4;
      const double M1_2 = -plant_q_R1_2;
      const double x26 = M1_2*x4 - plant_q_R1_3*plant_q_R2_2;
      const double par16 = pc[43*EXO_LANES + l];
      const double x49 = M1_2*par16 + plant_q_R1_3*x4;
      const double plant_q_R1_1 = pc[28*EXO_LANES + l] + 2*plant_q_R1_2 - plant_q_R2_2;
      const double x15 = M1_2*M1_2;
      const double x16 = plant_q_R1_3*plant_q_R1_3;
      const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x14 + 2*M1_2*plant_q_R1_3*x4 - plant_q_R2_2*x16 + par16*x15;
      const double M_idet = 1.0/M_det;
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[53*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[55*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del2 = (state[4*EXO_LANES + l] - pc[57*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x27 = pc[9*EXO_LANES + l]*q1_del2 + pc[15*EXO_LANES + l]*q2_del2 + pc[21*EXO_LANES + l]*q3_del2;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[52*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[54*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del1 = (state[4*EXO_LANES + l] - pc[56*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x29 = pc[8*EXO_LANES + l]*q1_del1 + pc[14*EXO_LANES + l]*q2_del1 + pc[20*EXO_LANES + l]*q3_del1;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double plant_d3 = pc[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x30 = plant_d3*sin_q1_m_q2_p_q3;
      const double x50 = cos_q1_m_q2*plant_l2 - x30;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x28 = cos_q1_m_q2_p_q3*plant_d3;
      const double x51 = plant_l2*sin_q1_m_q2 + x28;
      const double x56 = on*(pc[7*EXO_LANES + l] + x27*(plant_l1*sin_q1 + x51) + x29*(cos_q1*plant_l1 + x50));
      const double plant_q_A1_2 = sin_q2*x0;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double plant_q_A1_3 = cos_q2_m_q3*pc[24*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l];
      const double plant_q_w2 = q1dot - q2dot;
      const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
      const double q3dot = state[5*EXO_LANES + l];
      const double plant_q_w3 = plant_q_w2 + q3dot;
      const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
      const double plant_q_A2_3 = cos_q3*par1;
      const double plant_q_wsq1 = q1dot*q1dot;
      const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
      const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
      const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[29*EXO_LANES + l];
      const double plant_q_Gsum2 = pc[30*EXO_LANES + l]*sin_q1_m_q2 + plant_q_Gsum3;
      const double plant_q_Gsum1 = pc[31*EXO_LANES + l]*sin_q1 + plant_q_Gsum2;
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
      const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
      const double ctrl_qhat_Gsum3 = cos_qhat1_m_qhat2_p_qhat3*pc[39*EXO_LANES + l];
      const double ctrl_qhat_Gsum2 = ctrl_qhat_Gsum3 + pc[40*EXO_LANES + l]*sin_qhat1_m_qhat2;
      const double ctrl_qhat_Gsum1 = ctrl_qhat_Gsum2 + pc[41*EXO_LANES + l]*sin_qhat1;
      const double q1d_ddot = ref[6*EXO_LANES + l], what1 = state[7*EXO_LANES + l];
      const double x32 = -what1;
      const double x33 = pc[5*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x32);
      const double x34 = -state[6*EXO_LANES + l];
      const double x35 = pc[4*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x34);
      const double x36 = q1d_ddot - x33 - x35;
      const double q2d_ddot = ref[7*EXO_LANES + l], what2 = state[9*EXO_LANES + l];
      const double x5 = -what2;
      const double x37 = pc[11*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x5);
      const double x38 = -state[8*EXO_LANES + l];
      const double x39 = pc[10*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x38);
      const double x40 = q2d_ddot - x37 - x39;
      const double q3d_ddot = ref[8*EXO_LANES + l], what3 = state[11*EXO_LANES + l];
      const double x41 = -what3;
      const double x42 = pc[17*EXO_LANES + l]*(-ref[5*EXO_LANES + l] - x41);
      const double x43 = -state[10*EXO_LANES + l];
      const double x44 = pc[16*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x43);
      const double x45 = q3d_ddot - x42 - x44;
      const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
      const double par9 = pc[35*EXO_LANES + l];
      const double ctrl_qhat_R2_3 = pc[36*EXO_LANES + l] + par9*sin_qhat3;
      const double ctrl_qhat_R1_3 = ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*pc[33*EXO_LANES + l];
      const double ctrl_qhat_R2_2 = 2*ctrl_qhat_R2_3 + pc[37*EXO_LANES + l];
      const double x6 = pc[32*EXO_LANES + l];
      const double x10 = -ctrl_qhat_R2_3;
      const double ctrl_qhat_R1_2 = cos_qhat2*x6 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + x10;
      const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + pc[38*EXO_LANES + l];
      const double ctrl_qhat_A1_2 = sin_qhat2*x6;
      const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
      const double ctrl_qhat_A1_3 = cos_qhat2_m_qhat3*pc[34*EXO_LANES + l];
      const double ctrl_qhat_w2 = what1 + x5;
      const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
      const double ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
      const double ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
      const double ctrl_qhat_A2_3 = cos_qhat3*par9;
      const double ctrl_qhat_wsq1 = what1*what1;
      const double ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
      const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
      const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
      const double Mc1_2 = -ctrl_qhat_R1_2;
      const double x17 = pc[6*EXO_LANES + l]*(ctrl_qhat_R1_1*what1 + Mc1_2*what2 + ctrl_qhat_R1_3*what3 - state[12*EXO_LANES + l]);
      const double x57 = ctrl_qhat_R1_1*x36 + Mc1_2*x40 + ctrl_qhat_R1_3*x45 + ctrl_qhat_csum1 - x17;
      const double x58 = ctrl_qhat_Gsum1 + x57;
      const double x59 = -plant_q_Gsum1 - plant_q_csum1 + x56 + x58;
      const double x52 = on*(pc[13*EXO_LANES + l] - x27*x51 - x29*x50);
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double Gc_2 = -ctrl_qhat_Gsum2;
      const double x18 = pc[12*EXO_LANES + l]*(Mc1_2*what1 + ctrl_qhat_R2_2*what2 + x10*what3 - state[13*EXO_LANES + l]);
      const double cc_2 = -ctrl_qhat_csum2;
      const double x53 = Mc1_2*x36 + ctrl_qhat_R2_2*x40 + x10*x45 + cc_2 - x18;
      const double x54 = Gc_2 + x53;
      const double x55 = -G_2 - c_2 + x52 + x54;
      const double x31 = on*(pc[19*EXO_LANES + l] + x27*x28 - x29*x30);
      const double Mc3_3 = pc[44*EXO_LANES + l];
      const double x19 = pc[18*EXO_LANES + l]*(ctrl_qhat_R1_3*what1 + x10*what2 + Mc3_3*what3 - state[14*EXO_LANES + l]);
      const double x46 = ctrl_qhat_R1_3*x36 + x10*x40 + Mc3_3*x45 + ctrl_qhat_csum3 - x19;
      const double x47 = ctrl_qhat_Gsum3 + x46;
      const double x48 = -plant_q_Gsum3 - plant_q_csum3 + x31 + x47;
      const double M_x0_1 = M_idet*(x26*x48 + x49*x55 + x59*(plant_q_R2_2*M3_3 - x14));
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double x60 = -plant_q_R1_1*x4 + M1_2*plant_q_R1_3;
      const double M_x0_2 = M_idet*(x48*x60 + x49*x59 + x55*(plant_q_R1_1*M3_3 - x16));
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      const double M_x0_3 = M_idet*(x26*x59 + x48*(plant_q_R1_1*plant_q_R2_2 - x15) + x55*x60);
      dx[5*EXO_LANES + l] = M_x0_3;
      const double x61 = -state[0*EXO_LANES + l] - x34;
      dx[6*EXO_LANES + l] = pc[46*EXO_LANES + l]*x61 - x32;
      const double hgo_uses_tauhat = pc[3*EXO_LANES + l], par17 = pc[45*EXO_LANES + l];
      const double x12 = Mc1_2*Mc1_2;
      const double x13 = ctrl_qhat_R1_3*ctrl_qhat_R1_3;
      const double x11 = x10*x10;
      const double Mc_det = ctrl_qhat_R1_1*ctrl_qhat_R2_2*Mc3_3 - ctrl_qhat_R1_1*x11 + 2*Mc1_2*ctrl_qhat_R1_3*x10 - ctrl_qhat_R2_2*x13 + par17*x12;
      const double Mc_idet = 1.0/Mc_det;
      const double x21 = Mc1_2*x10 - ctrl_qhat_R1_3*ctrl_qhat_R2_2;
      const double x20 = Mc1_2*par17 + ctrl_qhat_R1_3*x10;
      const double x22 = x17*(ctrl_qhat_R2_2*Mc3_3 - x11) + x18*x20 + x19*x21;
      const double Mc_x0_1 = Mc_idet*x22;
      const double Mc_x1_1 = -Mc_idet*x22;
      dx[7*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + pc[47*EXO_LANES + l]*x61 + q1d_ddot - x33 - x35;
      const double x62 = -state[2*EXO_LANES + l] - x38;
      dx[8*EXO_LANES + l] = pc[48*EXO_LANES + l]*x62 - x5;
      const double x23 = -ctrl_qhat_R1_1*x10 + Mc1_2*ctrl_qhat_R1_3;
      const double x24 = x17*x20 + x18*(ctrl_qhat_R1_1*Mc3_3 - x13) + x19*x23;
      const double Mc_x0_2 = Mc_idet*x24;
      const double Mc_x1_2 = -Mc_idet*x24;
      dx[9*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + pc[49*EXO_LANES + l]*x62 + q2d_ddot - x37 - x39;
      const double x63 = -state[4*EXO_LANES + l] - x43;
      dx[10*EXO_LANES + l] = pc[50*EXO_LANES + l]*x63 - x41;
      const double x25 = x17*x21 + x18*x23 + x19*(ctrl_qhat_R1_1*ctrl_qhat_R2_2 - x12);
      const double Mc_x0_3 = Mc_idet*x25;
      const double Mc_x1_3 = -Mc_idet*x25;
      dx[11*EXO_LANES + l] = Mc_x0_3*hgo_uses_tauhat + Mc_x1_3 + pc[51*EXO_LANES + l]*x63 + q3d_ddot - x42 - x44;
      const double ctrl_qhat_tsum3 = -ctrl_qhat_w3*(-ctrl_qhat_A1_3*what1 - ctrl_qhat_A2_3*ctrl_qhat_w2);
      const double ctrl_qhat_tsum2 = ctrl_qhat_tsum3 - ctrl_qhat_w2*(-ctrl_qhat_A1_2*what1 + ctrl_qhat_A2_3*ctrl_qhat_w3);
      const double ctrl_qhat_tsum1 = ctrl_qhat_tsum2 - what1*(ctrl_qhat_A1_2*ctrl_qhat_w2 + ctrl_qhat_A1_3*ctrl_qhat_w3);
      dx[12*EXO_LANES + l] = ctrl_qhat_tsum1 + x17 + x57;
      dx[13*EXO_LANES + l] = -ctrl_qhat_tsum2 + x18 + x53;
      dx[14*EXO_LANES + l] = ctrl_qhat_tsum3 + x19 + x46;
   }
}


/* closed loop, with plant friction and actuator limit, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, xi1, xi2, xi3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dxi1, dxi2, dxi3
 */
void exo3_lanes_hgo_do_momentum_lagrangian_x(double t, const double * restrict state, const double * restrict x_from, const double * restrict sc_from, const double * restrict pc, const double * restrict dist_on, const double * restrict ref, double * restrict dx, double * restrict sc, double * restrict big)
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
      double sin_q3, cos_q3;
      const double carry_2 = state[4*EXO_LANES + l] - x_from[4*EXO_LANES + l];
      exo_carry(carry_2, sc_from[4*EXO_LANES + l], sc_from[5*EXO_LANES + l], &sin_q3, &cos_q3);
      double sin_qhat1, cos_qhat1;
      const double carry_3 = state[6*EXO_LANES + l] - x_from[6*EXO_LANES + l];
      exo_carry(carry_3, sc_from[6*EXO_LANES + l], sc_from[7*EXO_LANES + l], &sin_qhat1, &cos_qhat1);
      double sin_qhat2, cos_qhat2;
      const double carry_4 = state[8*EXO_LANES + l] - x_from[8*EXO_LANES + l];
      exo_carry(carry_4, sc_from[8*EXO_LANES + l], sc_from[9*EXO_LANES + l], &sin_qhat2, &cos_qhat2);
      double sin_qhat3, cos_qhat3;
      const double carry_5 = state[10*EXO_LANES + l] - x_from[10*EXO_LANES + l];
      exo_carry(carry_5, sc_from[10*EXO_LANES + l], sc_from[11*EXO_LANES + l], &sin_qhat3, &cos_qhat3);
      sc[0*EXO_LANES + l] = sin_q1;
      sc[1*EXO_LANES + l] = cos_q1;
      sc[2*EXO_LANES + l] = sin_q2;
      sc[3*EXO_LANES + l] = cos_q2;
      sc[4*EXO_LANES + l] = sin_q3;
      sc[5*EXO_LANES + l] = cos_q3;
      sc[6*EXO_LANES + l] = sin_qhat1;
      sc[7*EXO_LANES + l] = cos_qhat1;
      sc[8*EXO_LANES + l] = sin_qhat2;
      sc[9*EXO_LANES + l] = cos_qhat2;
      sc[10*EXO_LANES + l] = sin_qhat3;
      sc[11*EXO_LANES + l] = cos_qhat3;
      big[l] = fabs(carry_0) <= EXO_SERIES_MAX && fabs(carry_1) <= EXO_SERIES_MAX && fabs(carry_2) <= EXO_SERIES_MAX && fabs(carry_3) <= EXO_SERIES_MAX && fabs(carry_4) <= EXO_SERIES_MAX && fabs(carry_5) <= EXO_SERIES_MAX ? 0.0 : 1.0;
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double M3_3 = pc[49*EXO_LANES + l], par1 = pc[32*EXO_LANES + l];
      const double plant_q_R2_3 = par1*sin_q3 + pc[33*EXO_LANES + l];
      const double plant_q_R2_2 = pc[34*EXO_LANES + l] + 2*plant_q_R2_3;
      const double x4 = -plant_q_R2_3;
      const double x14 = x4*x4;
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[30*EXO_LANES + l];
      const double x0 = pc[29*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*x0 + plant_q_R1_3 + plant_q_R2_2 + x4;
      const double M1_2 = -plant_q_R1_2;
      const double x52 = M1_2*x4 - plant_q_R1_3*plant_q_R2_2;
      const double par16 = pc[50*EXO_LANES + l];
      const double x60 = M1_2*par16 + plant_q_R1_3*x4;
      const double plant_q_R1_1 = pc[35*EXO_LANES + l] + 2*plant_q_R1_2 - plant_q_R2_2;
      const double x15 = M1_2*M1_2;
      const double x16 = plant_q_R1_3*plant_q_R1_3;
      const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x14 + 2*M1_2*plant_q_R1_3*x4 - plant_q_R2_2*x16 + par16*x15;
      const double M_idet = 1.0/M_det;
      const double friction_fc1 = pc[8*EXO_LANES + l], x53 = pc[28*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[66*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[68*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del2 = (state[4*EXO_LANES + l] - pc[70*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x54 = pc[11*EXO_LANES + l]*q1_del2 + pc[19*EXO_LANES + l]*q2_del2 + pc[27*EXO_LANES + l]*q3_del2;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[65*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[67*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del1 = (state[4*EXO_LANES + l] - pc[69*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x56 = pc[10*EXO_LANES + l]*q1_del1 + pc[18*EXO_LANES + l]*q2_del1 + pc[26*EXO_LANES + l]*q3_del1;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double plant_d3 = pc[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x57 = plant_d3*sin_q1_m_q2_p_q3;
      const double x61 = cos_q1_m_q2*plant_l2 - x57;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x55 = cos_q1_m_q2_p_q3*plant_d3;
      const double x62 = plant_l2*sin_q1_m_q2 + x55;
      const double x65 = pc[7*EXO_LANES + l] + x54*(plant_l1*sin_q1 + x62) + x56*(cos_q1*plant_l1 + x61);
      const double plant_q_A1_2 = sin_q2*x0;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double plant_q_A1_3 = cos_q2_m_q3*pc[31*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l];
      const double plant_q_w2 = q1dot - q2dot;
      const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
      const double q3dot = state[5*EXO_LANES + l];
      const double plant_q_w3 = plant_q_w2 + q3dot;
      const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
      const double plant_q_A2_3 = cos_q3*par1;
      const double plant_q_wsq1 = q1dot*q1dot;
      const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
      const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
      const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[36*EXO_LANES + l];
      const double plant_q_Gsum2 = pc[37*EXO_LANES + l]*sin_q1_m_q2 + plant_q_Gsum3;
      const double plant_q_Gsum1 = pc[38*EXO_LANES + l]*sin_q1 + plant_q_Gsum2;
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
      const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
      const double ctrl_qhat_Gsum3 = cos_qhat1_m_qhat2_p_qhat3*pc[46*EXO_LANES + l];
      const double ctrl_qhat_Gsum2 = ctrl_qhat_Gsum3 + pc[47*EXO_LANES + l]*sin_qhat1_m_qhat2;
      const double ctrl_qhat_Gsum1 = ctrl_qhat_Gsum2 + pc[48*EXO_LANES + l]*sin_qhat1;
      const double q1d_ddot = ref[6*EXO_LANES + l], what1 = state[7*EXO_LANES + l];
      const double x18 = -what1;
      const double x19 = pc[5*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x18);
      const double x20 = -state[6*EXO_LANES + l];
      const double x21 = pc[4*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x20);
      const double x22 = q1d_ddot - x19 - x21;
      const double q2d_ddot = ref[7*EXO_LANES + l], what2 = state[9*EXO_LANES + l];
      const double x5 = -what2;
      const double x23 = pc[13*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x5);
      const double x24 = -state[8*EXO_LANES + l];
      const double x25 = pc[12*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x24);
      const double x26 = q2d_ddot - x23 - x25;
      const double q3d_ddot = ref[8*EXO_LANES + l], what3 = state[11*EXO_LANES + l];
      const double x27 = -what3;
      const double x28 = pc[21*EXO_LANES + l]*(-ref[5*EXO_LANES + l] - x27);
      const double x29 = -state[10*EXO_LANES + l];
      const double x30 = pc[20*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x29);
      const double x31 = q3d_ddot - x28 - x30;
      const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
      const double par9 = pc[42*EXO_LANES + l];
      const double ctrl_qhat_R2_3 = pc[43*EXO_LANES + l] + par9*sin_qhat3;
      const double ctrl_qhat_R1_3 = ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*pc[40*EXO_LANES + l];
      const double ctrl_qhat_R2_2 = 2*ctrl_qhat_R2_3 + pc[44*EXO_LANES + l];
      const double x6 = pc[39*EXO_LANES + l];
      const double x10 = -ctrl_qhat_R2_3;
      const double ctrl_qhat_R1_2 = cos_qhat2*x6 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + x10;
      const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + pc[45*EXO_LANES + l];
      const double ctrl_qhat_A1_2 = sin_qhat2*x6;
      const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
      const double ctrl_qhat_A1_3 = cos_qhat2_m_qhat3*pc[41*EXO_LANES + l];
      const double ctrl_qhat_w2 = what1 + x5;
      const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
      const double ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
      const double ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
      const double ctrl_qhat_A2_3 = cos_qhat3*par9;
      const double ctrl_qhat_wsq1 = what1*what1;
      const double ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
      const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
      const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
      const double Mc1_2 = -ctrl_qhat_R1_2;
      const double x17 = pc[6*EXO_LANES + l]*(ctrl_qhat_R1_1*what1 + Mc1_2*what2 + ctrl_qhat_R1_3*what3 - state[12*EXO_LANES + l]);
      const double x32 = ctrl_qhat_R1_1*x22 + Mc1_2*x26 + ctrl_qhat_R1_3*x31 + ctrl_qhat_csum1 - x17;
      const double x33 = ctrl_qhat_Gsum1 + x32;
      const double x34 = fmin(fmax(x33, pc[53*EXO_LANES + l]), pc[9*EXO_LANES + l]);
      const double x35 = -x34;
      const double x66 = -plant_q_Gsum1 - plant_q_csum1 + on*x65 + pc[54*EXO_LANES + l]*q1dot - x35 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x53)
      ));
      const double friction_fc2 = pc[16*EXO_LANES + l];
      const double x63 = pc[15*EXO_LANES + l] - x54*x62 - x56*x61;
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double Gc_2 = -ctrl_qhat_Gsum2;
      const double x36 = pc[14*EXO_LANES + l]*(Mc1_2*what1 + ctrl_qhat_R2_2*what2 + x10*what3 - state[13*EXO_LANES + l]);
      const double cc_2 = -ctrl_qhat_csum2;
      const double x37 = Mc1_2*x22 + ctrl_qhat_R2_2*x26 + x10*x31 + cc_2 - x36;
      const double x38 = Gc_2 + x37;
      const double x39 = fmin(fmax(x38, pc[55*EXO_LANES + l]), pc[17*EXO_LANES + l]);
      const double x40 = -x39;
      const double x64 = -G_2 - c_2 + on*x63 + pc[56*EXO_LANES + l]*q2dot - x40 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x53)
      ));
      const double friction_fc3 = pc[24*EXO_LANES + l];
      const double x58 = pc[23*EXO_LANES + l] + x54*x55 - x56*x57;
      const double Mc3_3 = pc[51*EXO_LANES + l];
      const double x41 = pc[22*EXO_LANES + l]*(ctrl_qhat_R1_3*what1 + x10*what2 + Mc3_3*what3 - state[14*EXO_LANES + l]);
      const double x48 = ctrl_qhat_R1_3*x22 + x10*x26 + Mc3_3*x31 + ctrl_qhat_csum3 - x41;
      const double x49 = ctrl_qhat_Gsum3 + x48;
      const double x50 = fmin(fmax(x49, pc[57*EXO_LANES + l]), pc[25*EXO_LANES + l]);
      const double x51 = -x50;
      const double x59 = -plant_q_Gsum3 - plant_q_csum3 + on*x58 + pc[58*EXO_LANES + l]*q3dot - x51 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x53)
      ));
      const double M_x0_1 = M_idet*(x52*x59 + x60*x64 + x66*(plant_q_R2_2*M3_3 - x14));
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double x67 = -plant_q_R1_1*x4 + M1_2*plant_q_R1_3;
      const double M_x0_2 = M_idet*(x59*x67 + x60*x66 + x64*(plant_q_R1_1*M3_3 - x16));
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      const double M_x0_3 = M_idet*(x52*x66 + x59*(plant_q_R1_1*plant_q_R2_2 - x15) + x64*x67);
      dx[5*EXO_LANES + l] = M_x0_3;
      const double x71 = -state[0*EXO_LANES + l] - x20;
      dx[6*EXO_LANES + l] = pc[59*EXO_LANES + l]*x71 - x18;
      const double hgo_uses_tauhat = pc[3*EXO_LANES + l];
      const double x43 = Mc1_2*x10 - ctrl_qhat_R1_3*ctrl_qhat_R2_2;
      const double par17 = pc[52*EXO_LANES + l];
      const double x42 = Mc1_2*par17 + ctrl_qhat_R1_3*x10;
      const double x11 = x10*x10;
      const double x44 = ctrl_qhat_R2_2*Mc3_3 - x11;
      const double x12 = Mc1_2*Mc1_2;
      const double x13 = ctrl_qhat_R1_3*ctrl_qhat_R1_3;
      const double Mc_det = ctrl_qhat_R1_1*ctrl_qhat_R2_2*Mc3_3 - ctrl_qhat_R1_1*x11 + 2*Mc1_2*ctrl_qhat_R1_3*x10 - ctrl_qhat_R2_2*x13 + par17*x12;
      const double Mc_idet = 1.0/Mc_det;
      const double Mc_x0_1 = Mc_idet*(x17*x44 + x36*x42 + x41*x43);
      const double excess1 = x33 + x35;
      const double x70 = -excess1 - x17;
      const double excess2 = x38 + x40;
      const double x68 = -excess2 - x36;
      const double excess3 = x49 + x51;
      const double x69 = -excess3 - x41;
      const double Mc_x1_1 = Mc_idet*(x42*x68 + x43*x69 + x44*x70);
      dx[7*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + pc[60*EXO_LANES + l]*x71 + q1d_ddot - x19 - x21;
      const double x72 = -state[2*EXO_LANES + l] - x24;
      dx[8*EXO_LANES + l] = pc[61*EXO_LANES + l]*x72 - x5;
      const double x45 = -ctrl_qhat_R1_1*x10 + Mc1_2*ctrl_qhat_R1_3;
      const double x46 = ctrl_qhat_R1_1*Mc3_3 - x13;
      const double Mc_x0_2 = Mc_idet*(x17*x42 + x36*x46 + x41*x45);
      const double Mc_x1_2 = Mc_idet*(x42*x70 + x45*x69 + x46*x68);
      dx[9*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + pc[62*EXO_LANES + l]*x72 + q2d_ddot - x23 - x25;
      const double x73 = -state[4*EXO_LANES + l] - x29;
      dx[10*EXO_LANES + l] = pc[63*EXO_LANES + l]*x73 - x27;
      const double x47 = ctrl_qhat_R1_1*ctrl_qhat_R2_2 - x12;
      const double Mc_x0_3 = Mc_idet*(x17*x43 + x36*x45 + x41*x47);
      const double Mc_x1_3 = Mc_idet*(x43*x70 + x45*x68 + x47*x69);
      dx[11*EXO_LANES + l] = Mc_x0_3*hgo_uses_tauhat + Mc_x1_3 + pc[64*EXO_LANES + l]*x73 + q3d_ddot - x28 - x30;
      const double ctrl_qhat_tsum3 = -ctrl_qhat_w3*(-ctrl_qhat_A1_3*what1 - ctrl_qhat_A2_3*ctrl_qhat_w2);
      const double ctrl_qhat_tsum2 = ctrl_qhat_tsum3 - ctrl_qhat_w2*(-ctrl_qhat_A1_2*what1 + ctrl_qhat_A2_3*ctrl_qhat_w3);
      const double ctrl_qhat_tsum1 = ctrl_qhat_tsum2 - what1*(ctrl_qhat_A1_2*ctrl_qhat_w2 + ctrl_qhat_A1_3*ctrl_qhat_w3);
      dx[12*EXO_LANES + l] = ctrl_qhat_tsum1 - excess1 + x17 + x32;
      dx[13*EXO_LANES + l] = -ctrl_qhat_tsum2 - excess2 + x36 + x37;
      dx[14*EXO_LANES + l] = ctrl_qhat_tsum3 - excess3 + x41 + x48;
   }
}
