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
      const double M3_3 = pc[58*EXO_LANES + l], par11 = pc[33*EXO_LANES + l];
      const double plant_q_R2_3 = cos_q3*pc[35*EXO_LANES + l] + par11*sin_q3 + pc[36*EXO_LANES + l];
      const double plant_q_R2_2 = pc[37*EXO_LANES + l] + 2*plant_q_R2_3;
      const double x8 = -plant_q_R2_3;
      const double x15 = x8*x8;
      const double par10 = pc[32*EXO_LANES + l];
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double plant_q_R1_3 = cos_q2_m_q3*par10 + plant_q_R2_3 + sin_q2_m_q3*pc[25*EXO_LANES + l];
      const double par8 = pc[30*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*par8 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[28*EXO_LANES + l] + x8;
      const double M1_2 = -plant_q_R1_2;
      const double x18 = M1_2*x8 - plant_q_R1_3*plant_q_R2_2;
      const double par29 = pc[59*EXO_LANES + l];
      const double x31 = M1_2*par29 + plant_q_R1_3*x8;
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[62*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[64*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del2 = (state[4*EXO_LANES + l] - pc[66*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x20 = pc[8*EXO_LANES + l]*q1_del2 + pc[11*EXO_LANES + l]*q2_del2 + pc[14*EXO_LANES + l]*q3_del2;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[61*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[63*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del1 = (state[4*EXO_LANES + l] - pc[65*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x24 = pc[7*EXO_LANES + l]*q1_del1 + pc[10*EXO_LANES + l]*q2_del1 + pc[13*EXO_LANES + l]*q3_del1;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x32 = cos_q1_m_q2*plant_l2;
      const double plant_d3 = pc[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x22 = plant_d3*sin_q1_m_q2_p_q3;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x21 = cos_q1_m_q2_p_q3*pc[3*EXO_LANES + l];
      const double x19 = cos_q1_m_q2_p_q3*plant_d3 + pc[21*EXO_LANES + l]*sin_q1_m_q2_p_q3;
      const double x33 = plant_l2*sin_q1_m_q2 + x19;
      const double x37 = on*(pc[6*EXO_LANES + l] + x20*(plant_l1*sin_q1 + x33) + x24*(cos_q1*plant_l1 - x21 - x22 + x32));
      const double plant_q_A1_2 = cos_q2*pc[29*EXO_LANES + l] + par8*sin_q2;
      const double plant_q_A1_3 = cos_q2_m_q3*pc[31*EXO_LANES + l] + par10*sin_q2_m_q3;
      const double q2dot = state[3*EXO_LANES + l];
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double q3dot = state[5*EXO_LANES + l];
      const double plant_q_w3 = x1 + q3dot;
      const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
      const double x6 = q1dot*q1dot;
      const double plant_q_A2_3 = cos_q3*par11 + pc[34*EXO_LANES + l]*sin_q3;
      const double plant_q_csum3 = -plant_q_A1_3*x6 - plant_q_A2_3*plant_q_wsq2;
      const double plant_q_csum2 = -plant_q_A1_2*x6 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
      const double plant_g = pc[4*EXO_LANES + l];
      const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[24*EXO_LANES + l] + pc[39*EXO_LANES + l]*sin_q1_m_q2_p_q3);
      const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[27*EXO_LANES + l] + pc[23*EXO_LANES + l]*sin_q1_m_q2) + plant_q_Gsum3;
      const double plant_q_Gsum1 = plant_g*(cos_q1*pc[26*EXO_LANES + l] + pc[22*EXO_LANES + l]*sin_q1) + plant_q_Gsum2;
      const double x26 = pc[15*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q1dot) + pc[16*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[6*EXO_LANES + l];
      const double x27 = pc[17*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x0) + pc[18*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[7*EXO_LANES + l];
      const double x28 = pc[19*EXO_LANES + l]*(-ref[5*EXO_LANES + l] + q3dot) + pc[20*EXO_LANES + l]*(state[4*EXO_LANES + l] - ref[2*EXO_LANES + l]) + ref[8*EXO_LANES + l];
      const double par21 = pc[50*EXO_LANES + l], par22 = pc[51*EXO_LANES + l];
      const double ctrl_q_R2_3 = cos_q3*pc[53*EXO_LANES + l] + par22*sin_q3 + pc[54*EXO_LANES + l];
      const double ctrl_q_R1_3 = cos_q2_m_q3*par21 + ctrl_q_R2_3 + sin_q2_m_q3*pc[43*EXO_LANES + l];
      const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[55*EXO_LANES + l];
      const double par19 = pc[48*EXO_LANES + l];
      const double x14 = -ctrl_q_R2_3;
      const double ctrl_q_R1_2 = cos_q2*par19 + ctrl_q_R1_3 + ctrl_q_R2_2 + sin_q2*pc[46*EXO_LANES + l] + x14;
      const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[56*EXO_LANES + l];
      const double ctrl_q_A1_2 = cos_q2*pc[47*EXO_LANES + l] + par19*sin_q2;
      const double ctrl_q_A1_3 = cos_q2_m_q3*pc[49*EXO_LANES + l] + par21*sin_q2_m_q3;
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_w3 = x1 + q3dot;
      const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
      const double ctrl_q_A2_3 = cos_q3*par22 + pc[52*EXO_LANES + l]*sin_q3;
      const double ctrl_q_csum3 = -ctrl_q_A1_3*x6 - ctrl_q_A2_3*ctrl_q_wsq2;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x6 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
      const double ctrl_g = pc[5*EXO_LANES + l];
      const double ctrl_q_Gsum3 = ctrl_g*(cos_q1_m_q2_p_q3*pc[42*EXO_LANES + l] + pc[57*EXO_LANES + l]*sin_q1_m_q2_p_q3);
      const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[45*EXO_LANES + l] + pc[41*EXO_LANES + l]*sin_q1_m_q2) + ctrl_q_Gsum3;
      const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[44*EXO_LANES + l] + pc[40*EXO_LANES + l]*sin_q1) + ctrl_q_Gsum2;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x38 = ctrl_q_Gsum1 + ctrl_q_R1_1*x26 + Mc1_2*x27 + ctrl_q_R1_3*x28 + ctrl_q_csum1;
      const double x39 = -plant_q_Gsum1 - plant_q_csum1 + x37 + x38;
      const double x23 = x21 + x22;
      const double x34 = on*(pc[9*EXO_LANES + l] - x20*x33 + x24*(x23 - x32));
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double cc_2 = -ctrl_q_csum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double x35 = Gc_2 + Mc1_2*x26 + ctrl_q_R2_2*x27 + x14*x28 + cc_2;
      const double x36 = -G_2 - c_2 + x34 + x35;
      const double x25 = on*(pc[12*EXO_LANES + l] + x19*x20 - x23*x24);
      const double x29 = ctrl_q_Gsum3 + ctrl_q_R1_3*x26 + x14*x27 + pc[60*EXO_LANES + l]*x28 + ctrl_q_csum3;
      const double x30 = -plant_q_Gsum3 - plant_q_csum3 + x25 + x29;
      const double plant_q_R1_1 = pc[38*EXO_LANES + l] + 2*plant_q_R1_2 - plant_q_R2_2;
      const double x16 = M1_2*M1_2;
      const double x17 = plant_q_R1_3*plant_q_R1_3;
      const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x15 + 2*M1_2*plant_q_R1_3*x8 - plant_q_R2_2*x17 + par29*x16;
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(x18*x30 + x31*x36 + x39*(plant_q_R2_2*M3_3 - x15));
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double x40 = -plant_q_R1_1*x8 + M1_2*plant_q_R1_3;
      const double M_x0_2 = M_idet*(x30*x40 + x31*x39 + x36*(plant_q_R1_1*M3_3 - x17));
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      const double M_x0_3 = M_idet*(x18*x39 + x30*(plant_q_R1_1*plant_q_R2_2 - x16) + x36*x40);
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
      const double M3_3 = pc[65*EXO_LANES + l], par11 = pc[40*EXO_LANES + l];
      const double plant_q_R2_3 = cos_q3*pc[42*EXO_LANES + l] + par11*sin_q3 + pc[43*EXO_LANES + l];
      const double plant_q_R2_2 = pc[44*EXO_LANES + l] + 2*plant_q_R2_3;
      const double x8 = -plant_q_R2_3;
      const double x15 = x8*x8;
      const double par10 = pc[39*EXO_LANES + l];
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double plant_q_R1_3 = cos_q2_m_q3*par10 + plant_q_R2_3 + sin_q2_m_q3*pc[32*EXO_LANES + l];
      const double par8 = pc[37*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*par8 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[35*EXO_LANES + l] + x8;
      const double M1_2 = -plant_q_R1_2;
      const double x18 = M1_2*x8 - plant_q_R1_3*plant_q_R2_2;
      const double par29 = pc[66*EXO_LANES + l];
      const double x32 = M1_2*par29 + plant_q_R1_3*x8;
      const double friction_fc1 = pc[7*EXO_LANES + l], x19 = pc[21*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[75*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[77*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del2 = (state[4*EXO_LANES + l] - pc[79*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x21 = pc[10*EXO_LANES + l]*q1_del2 + pc[15*EXO_LANES + l]*q2_del2 + pc[20*EXO_LANES + l]*q3_del2;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[74*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[76*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del1 = (state[4*EXO_LANES + l] - pc[78*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x25 = pc[9*EXO_LANES + l]*q1_del1 + pc[14*EXO_LANES + l]*q2_del1 + pc[19*EXO_LANES + l]*q3_del1;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x33 = cos_q1_m_q2*plant_l2;
      const double plant_d3 = pc[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x23 = plant_d3*sin_q1_m_q2_p_q3;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x22 = cos_q1_m_q2_p_q3*pc[3*EXO_LANES + l];
      const double x20 = cos_q1_m_q2_p_q3*plant_d3 + pc[28*EXO_LANES + l]*sin_q1_m_q2_p_q3;
      const double x34 = plant_l2*sin_q1_m_q2 + x20;
      const double x38 = pc[6*EXO_LANES + l] + x21*(plant_l1*sin_q1 + x34) + x25*(cos_q1*plant_l1 - x22 - x23 + x33);
      const double plant_q_A1_2 = cos_q2*pc[36*EXO_LANES + l] + par8*sin_q2;
      const double plant_q_A1_3 = cos_q2_m_q3*pc[38*EXO_LANES + l] + par10*sin_q2_m_q3;
      const double q2dot = state[3*EXO_LANES + l];
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double q3dot = state[5*EXO_LANES + l];
      const double plant_q_w3 = x1 + q3dot;
      const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
      const double x6 = q1dot*q1dot;
      const double plant_q_A2_3 = cos_q3*par11 + pc[41*EXO_LANES + l]*sin_q3;
      const double plant_q_csum3 = -plant_q_A1_3*x6 - plant_q_A2_3*plant_q_wsq2;
      const double plant_q_csum2 = -plant_q_A1_2*x6 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
      const double plant_g = pc[4*EXO_LANES + l];
      const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[31*EXO_LANES + l] + pc[46*EXO_LANES + l]*sin_q1_m_q2_p_q3);
      const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[34*EXO_LANES + l] + pc[30*EXO_LANES + l]*sin_q1_m_q2) + plant_q_Gsum3;
      const double plant_q_Gsum1 = plant_g*(cos_q1*pc[33*EXO_LANES + l] + pc[29*EXO_LANES + l]*sin_q1) + plant_q_Gsum2;
      const double x27 = pc[22*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q1dot) + pc[23*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[6*EXO_LANES + l];
      const double x28 = pc[24*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x0) + pc[25*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[7*EXO_LANES + l];
      const double x29 = pc[26*EXO_LANES + l]*(-ref[5*EXO_LANES + l] + q3dot) + pc[27*EXO_LANES + l]*(state[4*EXO_LANES + l] - ref[2*EXO_LANES + l]) + ref[8*EXO_LANES + l];
      const double par21 = pc[57*EXO_LANES + l], par22 = pc[58*EXO_LANES + l];
      const double ctrl_q_R2_3 = cos_q3*pc[60*EXO_LANES + l] + par22*sin_q3 + pc[61*EXO_LANES + l];
      const double ctrl_q_R1_3 = cos_q2_m_q3*par21 + ctrl_q_R2_3 + sin_q2_m_q3*pc[50*EXO_LANES + l];
      const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[62*EXO_LANES + l];
      const double par19 = pc[55*EXO_LANES + l];
      const double x14 = -ctrl_q_R2_3;
      const double ctrl_q_R1_2 = cos_q2*par19 + ctrl_q_R1_3 + ctrl_q_R2_2 + sin_q2*pc[53*EXO_LANES + l] + x14;
      const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[63*EXO_LANES + l];
      const double ctrl_q_A1_2 = cos_q2*pc[54*EXO_LANES + l] + par19*sin_q2;
      const double ctrl_q_A1_3 = cos_q2_m_q3*pc[56*EXO_LANES + l] + par21*sin_q2_m_q3;
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_w3 = x1 + q3dot;
      const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
      const double ctrl_q_A2_3 = cos_q3*par22 + pc[59*EXO_LANES + l]*sin_q3;
      const double ctrl_q_csum3 = -ctrl_q_A1_3*x6 - ctrl_q_A2_3*ctrl_q_wsq2;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x6 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
      const double ctrl_g = pc[5*EXO_LANES + l];
      const double ctrl_q_Gsum3 = ctrl_g*(cos_q1_m_q2_p_q3*pc[49*EXO_LANES + l] + pc[64*EXO_LANES + l]*sin_q1_m_q2_p_q3);
      const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[52*EXO_LANES + l] + pc[48*EXO_LANES + l]*sin_q1_m_q2) + ctrl_q_Gsum3;
      const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[51*EXO_LANES + l] + pc[47*EXO_LANES + l]*sin_q1) + ctrl_q_Gsum2;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x39 = fmin(fmax(ctrl_q_Gsum1 + ctrl_q_R1_1*x27 + Mc1_2*x28 + ctrl_q_R1_3*x29 + ctrl_q_csum1, pc[68*EXO_LANES + l]), pc[8*EXO_LANES + l]);
      const double x40 = -plant_q_Gsum1 - plant_q_csum1 + on*x38 + pc[69*EXO_LANES + l]*q1dot + x39 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x19)
      ));
      const double friction_fc2 = pc[12*EXO_LANES + l];
      const double x24 = x22 + x23;
      const double x35 = pc[11*EXO_LANES + l] - x21*x34 + x25*(x24 - x33);
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double cc_2 = -ctrl_q_csum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double x36 = fmin(fmax(Gc_2 + Mc1_2*x27 + ctrl_q_R2_2*x28 + x14*x29 + cc_2, pc[70*EXO_LANES + l]), pc[13*EXO_LANES + l]);
      const double x37 = -G_2 - c_2 + on*x35 + pc[71*EXO_LANES + l]*q2dot + x36 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x19)
      ));
      const double friction_fc3 = pc[17*EXO_LANES + l];
      const double x26 = pc[16*EXO_LANES + l] + x20*x21 - x24*x25;
      const double x30 = fmin(fmax(ctrl_q_Gsum3 + ctrl_q_R1_3*x27 + x14*x28 + pc[67*EXO_LANES + l]*x29 + ctrl_q_csum3, pc[72*EXO_LANES + l]), pc[18*EXO_LANES + l]);
      const double x31 = -plant_q_Gsum3 - plant_q_csum3 + on*x26 + pc[73*EXO_LANES + l]*q3dot + x30 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x19)
      ));
      const double plant_q_R1_1 = pc[45*EXO_LANES + l] + 2*plant_q_R1_2 - plant_q_R2_2;
      const double x16 = M1_2*M1_2;
      const double x17 = plant_q_R1_3*plant_q_R1_3;
      const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x15 + 2*M1_2*plant_q_R1_3*x8 - plant_q_R2_2*x17 + par29*x16;
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(x18*x31 + x32*x37 + x40*(plant_q_R2_2*M3_3 - x15));
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double x41 = -plant_q_R1_1*x8 + M1_2*plant_q_R1_3;
      const double M_x0_2 = M_idet*(x31*x41 + x32*x40 + x37*(plant_q_R1_1*M3_3 - x17));
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      const double M_x0_3 = M_idet*(x18*x40 + x31*(plant_q_R1_1*plant_q_R2_2 - x16) + x37*x41);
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
      const double M3_3 = pc[61*EXO_LANES + l], par11 = pc[36*EXO_LANES + l];
      const double plant_q_R2_3 = cos_q3*pc[38*EXO_LANES + l] + par11*sin_q3 + pc[39*EXO_LANES + l];
      const double plant_q_R2_2 = pc[40*EXO_LANES + l] + 2*plant_q_R2_3;
      const double x8 = -plant_q_R2_3;
      const double x15 = x8*x8;
      const double par10 = pc[35*EXO_LANES + l];
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double plant_q_R1_3 = cos_q2_m_q3*par10 + plant_q_R2_3 + sin_q2_m_q3*pc[28*EXO_LANES + l];
      const double par8 = pc[33*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*par8 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[31*EXO_LANES + l] + x8;
      const double M1_2 = -plant_q_R1_2;
      const double x18 = M1_2*x8 - plant_q_R1_3*plant_q_R2_2;
      const double par29 = pc[62*EXO_LANES + l];
      const double x34 = M1_2*par29 + plant_q_R1_3*x8;
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[68*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[70*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del2 = (state[4*EXO_LANES + l] - pc[72*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x20 = pc[9*EXO_LANES + l]*q1_del2 + pc[13*EXO_LANES + l]*q2_del2 + pc[17*EXO_LANES + l]*q3_del2;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[67*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[69*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del1 = (state[4*EXO_LANES + l] - pc[71*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x24 = pc[8*EXO_LANES + l]*q1_del1 + pc[12*EXO_LANES + l]*q2_del1 + pc[16*EXO_LANES + l]*q3_del1;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x35 = cos_q1_m_q2*plant_l2;
      const double plant_d3 = pc[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x22 = plant_d3*sin_q1_m_q2_p_q3;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x21 = cos_q1_m_q2_p_q3*pc[3*EXO_LANES + l];
      const double x19 = cos_q1_m_q2_p_q3*plant_d3 + pc[24*EXO_LANES + l]*sin_q1_m_q2_p_q3;
      const double x36 = plant_l2*sin_q1_m_q2 + x19;
      const double x40 = on*(pc[7*EXO_LANES + l] + x20*(plant_l1*sin_q1 + x36) + x24*(cos_q1*plant_l1 - x21 - x22 + x35));
      const double plant_q_A1_2 = cos_q2*pc[32*EXO_LANES + l] + par8*sin_q2;
      const double plant_q_A1_3 = cos_q2_m_q3*pc[34*EXO_LANES + l] + par10*sin_q2_m_q3;
      const double q2dot = state[3*EXO_LANES + l];
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double q3dot = state[5*EXO_LANES + l];
      const double plant_q_w3 = x1 + q3dot;
      const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
      const double x6 = q1dot*q1dot;
      const double plant_q_A2_3 = cos_q3*par11 + pc[37*EXO_LANES + l]*sin_q3;
      const double plant_q_csum3 = -plant_q_A1_3*x6 - plant_q_A2_3*plant_q_wsq2;
      const double plant_q_csum2 = -plant_q_A1_2*x6 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
      const double plant_g = pc[4*EXO_LANES + l];
      const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[27*EXO_LANES + l] + pc[42*EXO_LANES + l]*sin_q1_m_q2_p_q3);
      const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[30*EXO_LANES + l] + pc[26*EXO_LANES + l]*sin_q1_m_q2) + plant_q_Gsum3;
      const double plant_q_Gsum1 = plant_g*(cos_q1*pc[29*EXO_LANES + l] + pc[25*EXO_LANES + l]*sin_q1) + plant_q_Gsum2;
      const double x26 = pc[6*EXO_LANES + l]*q1dot + state[6*EXO_LANES + l];
      const double x27 = pc[18*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q1dot) + pc[19*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[6*EXO_LANES + l] - x26;
      const double x28 = pc[10*EXO_LANES + l]*q2dot + state[7*EXO_LANES + l];
      const double x29 = pc[20*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x0) + pc[21*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[7*EXO_LANES + l] - x28;
      const double x30 = pc[14*EXO_LANES + l]*q3dot + state[8*EXO_LANES + l];
      const double x31 = pc[22*EXO_LANES + l]*(-ref[5*EXO_LANES + l] + q3dot) + pc[23*EXO_LANES + l]*(state[4*EXO_LANES + l] - ref[2*EXO_LANES + l]) + ref[8*EXO_LANES + l] - x30;
      const double par21 = pc[53*EXO_LANES + l], par22 = pc[54*EXO_LANES + l];
      const double ctrl_q_R2_3 = cos_q3*pc[56*EXO_LANES + l] + par22*sin_q3 + pc[57*EXO_LANES + l];
      const double ctrl_q_R1_3 = cos_q2_m_q3*par21 + ctrl_q_R2_3 + sin_q2_m_q3*pc[46*EXO_LANES + l];
      const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[58*EXO_LANES + l];
      const double par19 = pc[51*EXO_LANES + l];
      const double x14 = -ctrl_q_R2_3;
      const double ctrl_q_R1_2 = cos_q2*par19 + ctrl_q_R1_3 + ctrl_q_R2_2 + sin_q2*pc[49*EXO_LANES + l] + x14;
      const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[59*EXO_LANES + l];
      const double ctrl_q_A1_2 = cos_q2*pc[50*EXO_LANES + l] + par19*sin_q2;
      const double ctrl_q_A1_3 = cos_q2_m_q3*pc[52*EXO_LANES + l] + par21*sin_q2_m_q3;
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_w3 = x1 + q3dot;
      const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
      const double ctrl_q_A2_3 = cos_q3*par22 + pc[55*EXO_LANES + l]*sin_q3;
      const double ctrl_q_csum3 = -ctrl_q_A1_3*x6 - ctrl_q_A2_3*ctrl_q_wsq2;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x6 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
      const double ctrl_g = pc[5*EXO_LANES + l];
      const double ctrl_q_Gsum3 = ctrl_g*(cos_q1_m_q2_p_q3*pc[45*EXO_LANES + l] + pc[60*EXO_LANES + l]*sin_q1_m_q2_p_q3);
      const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[48*EXO_LANES + l] + pc[44*EXO_LANES + l]*sin_q1_m_q2) + ctrl_q_Gsum3;
      const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[47*EXO_LANES + l] + pc[43*EXO_LANES + l]*sin_q1) + ctrl_q_Gsum2;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x41 = ctrl_q_Gsum1 + ctrl_q_R1_1*x27 + Mc1_2*x29 + ctrl_q_R1_3*x31 + ctrl_q_csum1;
      const double x42 = -plant_q_Gsum1 - plant_q_csum1 + x40 + x41;
      const double x23 = x21 + x22;
      const double x37 = on*(pc[11*EXO_LANES + l] - x20*x36 + x24*(x23 - x35));
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double cc_2 = -ctrl_q_csum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double x38 = Gc_2 + Mc1_2*x27 + ctrl_q_R2_2*x29 + x14*x31 + cc_2;
      const double x39 = -G_2 - c_2 + x37 + x38;
      const double x25 = on*(pc[15*EXO_LANES + l] + x19*x20 - x23*x24);
      const double x32 = ctrl_q_Gsum3 + ctrl_q_R1_3*x27 + x14*x29 + pc[63*EXO_LANES + l]*x31 + ctrl_q_csum3;
      const double x33 = -plant_q_Gsum3 - plant_q_csum3 + x25 + x32;
      const double plant_q_R1_1 = pc[41*EXO_LANES + l] + 2*plant_q_R1_2 - plant_q_R2_2;
      const double x16 = M1_2*M1_2;
      const double x17 = plant_q_R1_3*plant_q_R1_3;
      const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x15 + 2*M1_2*plant_q_R1_3*x8 - plant_q_R2_2*x17 + par29*x16;
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(x18*x33 + x34*x39 + x42*(plant_q_R2_2*M3_3 - x15));
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double x43 = -plant_q_R1_1*x8 + M1_2*plant_q_R1_3;
      const double M_x0_2 = M_idet*(x33*x43 + x34*x42 + x39*(plant_q_R1_1*M3_3 - x17));
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      const double M_x0_3 = M_idet*(x18*x42 + x33*(plant_q_R1_1*plant_q_R2_2 - x16) + x39*x43);
      dx[5*EXO_LANES + l] = M_x0_3;
      const double par30 = pc[64*EXO_LANES + l];
      dx[6*EXO_LANES + l] = par30*x26 + par30*x27;
      const double par31 = pc[65*EXO_LANES + l];
      dx[7*EXO_LANES + l] = par31*x28 + par31*x29;
      const double par32 = pc[66*EXO_LANES + l];
      dx[8*EXO_LANES + l] = par32*x30 + par32*x31;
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
      const double M3_3 = pc[68*EXO_LANES + l], par5 = pc[43*EXO_LANES + l];
      const double plant_q_R2_3 = cos_q3*pc[45*EXO_LANES + l] + par5*sin_q3 + pc[46*EXO_LANES + l];
      const double plant_q_R2_2 = pc[47*EXO_LANES + l] + 2*plant_q_R2_3;
      const double x8 = -plant_q_R2_3;
      const double x33 = x8*x8;
      const double par4 = pc[42*EXO_LANES + l];
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double plant_q_R1_3 = cos_q2_m_q3*par4 + plant_q_R2_3 + sin_q2_m_q3*pc[35*EXO_LANES + l];
      const double par2 = pc[40*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*par2 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[38*EXO_LANES + l] + x8;
      const double M1_2 = -plant_q_R1_2;
      const double x36 = M1_2*x8 - plant_q_R1_3*plant_q_R2_2;
      const double par23 = pc[69*EXO_LANES + l];
      const double x46 = M1_2*par23 + plant_q_R1_3*x8;
      const double friction_fc1 = pc[10*EXO_LANES + l], x37 = pc[30*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[82*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[84*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del2 = (state[4*EXO_LANES + l] - pc[86*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x39 = pc[13*EXO_LANES + l]*q1_del2 + pc[21*EXO_LANES + l]*q2_del2 + pc[29*EXO_LANES + l]*q3_del2;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[81*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[83*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del1 = (state[4*EXO_LANES + l] - pc[85*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x43 = pc[12*EXO_LANES + l]*q1_del1 + pc[20*EXO_LANES + l]*q2_del1 + pc[28*EXO_LANES + l]*q3_del1;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x47 = cos_q1_m_q2*plant_l2;
      const double plant_d3 = pc[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x41 = plant_d3*sin_q1_m_q2_p_q3;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x40 = cos_q1_m_q2_p_q3*pc[3*EXO_LANES + l];
      const double x38 = cos_q1_m_q2_p_q3*plant_d3 + pc[31*EXO_LANES + l]*sin_q1_m_q2_p_q3;
      const double x48 = plant_l2*sin_q1_m_q2 + x38;
      const double x51 = pc[9*EXO_LANES + l] + x39*(plant_l1*sin_q1 + x48) + x43*(cos_q1*plant_l1 - x40 - x41 + x47);
      const double plant_q_A1_2 = cos_q2*pc[39*EXO_LANES + l] + par2*sin_q2;
      const double plant_q_A1_3 = cos_q2_m_q3*pc[41*EXO_LANES + l] + par4*sin_q2_m_q3;
      const double q2dot = state[3*EXO_LANES + l];
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double q3dot = state[5*EXO_LANES + l];
      const double plant_q_w3 = x1 + q3dot;
      const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
      const double x6 = q1dot*q1dot;
      const double plant_q_A2_3 = cos_q3*par5 + pc[44*EXO_LANES + l]*sin_q3;
      const double plant_q_csum3 = -plant_q_A1_3*x6 - plant_q_A2_3*plant_q_wsq2;
      const double plant_q_csum2 = -plant_q_A1_2*x6 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
      const double plant_g = pc[4*EXO_LANES + l];
      const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[34*EXO_LANES + l] + pc[49*EXO_LANES + l]*sin_q1_m_q2_p_q3);
      const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[37*EXO_LANES + l] + pc[33*EXO_LANES + l]*sin_q1_m_q2) + plant_q_Gsum3;
      const double plant_q_Gsum1 = plant_g*(cos_q1*pc[36*EXO_LANES + l] + pc[32*EXO_LANES + l]*sin_q1) + plant_q_Gsum2;
      const double x15 = pc[8*EXO_LANES + l]*q1dot + state[6*EXO_LANES + l];
      const double x16 = pc[7*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q1dot) + pc[6*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) - ref[6*EXO_LANES + l] + x15;
      const double x17 = -x16;
      const double x18 = pc[16*EXO_LANES + l]*q2dot + state[7*EXO_LANES + l];
      const double x19 = pc[15*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x0) + pc[14*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) - ref[7*EXO_LANES + l] + x18;
      const double x20 = -x19;
      const double x21 = pc[24*EXO_LANES + l]*q3dot + state[8*EXO_LANES + l];
      const double x22 = pc[23*EXO_LANES + l]*(-ref[5*EXO_LANES + l] + q3dot) + pc[22*EXO_LANES + l]*(state[4*EXO_LANES + l] - ref[2*EXO_LANES + l]) - ref[8*EXO_LANES + l] + x21;
      const double x23 = -x22;
      const double par15 = pc[60*EXO_LANES + l], par16 = pc[61*EXO_LANES + l];
      const double ctrl_q_R2_3 = cos_q3*pc[63*EXO_LANES + l] + par16*sin_q3 + pc[64*EXO_LANES + l];
      const double ctrl_q_R1_3 = cos_q2_m_q3*par15 + ctrl_q_R2_3 + sin_q2_m_q3*pc[53*EXO_LANES + l];
      const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[65*EXO_LANES + l];
      const double par13 = pc[58*EXO_LANES + l];
      const double x14 = -ctrl_q_R2_3;
      const double ctrl_q_R1_2 = cos_q2*par13 + ctrl_q_R1_3 + ctrl_q_R2_2 + sin_q2*pc[56*EXO_LANES + l] + x14;
      const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[66*EXO_LANES + l];
      const double ctrl_q_A1_2 = cos_q2*pc[57*EXO_LANES + l] + par13*sin_q2;
      const double ctrl_q_A1_3 = cos_q2_m_q3*pc[59*EXO_LANES + l] + par15*sin_q2_m_q3;
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_w3 = x1 + q3dot;
      const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
      const double ctrl_q_A2_3 = cos_q3*par16 + pc[62*EXO_LANES + l]*sin_q3;
      const double ctrl_q_csum3 = -ctrl_q_A1_3*x6 - ctrl_q_A2_3*ctrl_q_wsq2;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x6 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
      const double ctrl_g = pc[5*EXO_LANES + l];
      const double ctrl_q_Gsum3 = ctrl_g*(cos_q1_m_q2_p_q3*pc[52*EXO_LANES + l] + pc[67*EXO_LANES + l]*sin_q1_m_q2_p_q3);
      const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[55*EXO_LANES + l] + pc[51*EXO_LANES + l]*sin_q1_m_q2) + ctrl_q_Gsum3;
      const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[54*EXO_LANES + l] + pc[50*EXO_LANES + l]*sin_q1) + ctrl_q_Gsum2;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x24 = ctrl_q_Gsum1 + ctrl_q_R1_1*x17 + Mc1_2*x20 + ctrl_q_R1_3*x23 + ctrl_q_csum1;
      const double x25 = fmin(fmax(x24, pc[72*EXO_LANES + l]), pc[11*EXO_LANES + l]);
      const double x26 = -x25;
      const double x52 = -plant_q_Gsum1 - plant_q_csum1 + on*x51 + pc[73*EXO_LANES + l]*q1dot - x26 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x37)
      ));
      const double friction_fc2 = pc[18*EXO_LANES + l];
      const double x42 = x40 + x41;
      const double x49 = pc[17*EXO_LANES + l] - x39*x48 + x43*(x42 - x47);
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double cc_2 = -ctrl_q_csum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double x27 = Gc_2 + Mc1_2*x17 + ctrl_q_R2_2*x20 + x14*x23 + cc_2;
      const double x28 = fmin(fmax(x27, pc[74*EXO_LANES + l]), pc[19*EXO_LANES + l]);
      const double x29 = -x28;
      const double x50 = -G_2 - c_2 + on*x49 + pc[75*EXO_LANES + l]*q2dot - x29 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x37)
      ));
      const double friction_fc3 = pc[26*EXO_LANES + l];
      const double x44 = pc[25*EXO_LANES + l] + x38*x39 - x42*x43;
      const double Mc3_3 = pc[70*EXO_LANES + l];
      const double x30 = ctrl_q_Gsum3 + ctrl_q_R1_3*x17 + x14*x20 + Mc3_3*x23 + ctrl_q_csum3;
      const double x31 = fmin(fmax(x30, pc[76*EXO_LANES + l]), pc[27*EXO_LANES + l]);
      const double x32 = -x31;
      const double x45 = -plant_q_Gsum3 - plant_q_csum3 + on*x44 + pc[77*EXO_LANES + l]*q3dot - x32 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x37)
      ));
      const double plant_q_R1_1 = pc[48*EXO_LANES + l] + 2*plant_q_R1_2 - plant_q_R2_2;
      const double x34 = M1_2*M1_2;
      const double x35 = plant_q_R1_3*plant_q_R1_3;
      const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x33 + 2*M1_2*plant_q_R1_3*x8 - plant_q_R2_2*x35 + par23*x34;
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(x36*x45 + x46*x50 + x52*(plant_q_R2_2*M3_3 - x33));
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double x53 = -plant_q_R1_1*x8 + M1_2*plant_q_R1_3;
      const double M_x0_2 = M_idet*(x45*x53 + x46*x52 + x50*(plant_q_R1_1*M3_3 - x35));
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      const double M_x0_3 = M_idet*(x36*x52 + x45*(plant_q_R1_1*plant_q_R2_2 - x34) + x50*x53);
      dx[5*EXO_LANES + l] = M_x0_3;
      const double par31 = pc[78*EXO_LANES + l];
      const double x54 = x14*x14;
      const double x58 = Mc1_2*x14 - ctrl_q_R1_3*ctrl_q_R2_2;
      const double par24 = pc[71*EXO_LANES + l];
      const double x57 = Mc1_2*par24 + ctrl_q_R1_3*x14;
      const double excess1 = x24 + x26;
      const double excess2 = x27 + x29;
      const double excess3 = x30 + x32;
      const double x55 = Mc1_2*Mc1_2;
      const double x56 = ctrl_q_R1_3*ctrl_q_R1_3;
      const double Mc_det = ctrl_q_R1_1*ctrl_q_R2_2*Mc3_3 - ctrl_q_R1_1*x54 + 2*Mc1_2*ctrl_q_R1_3*x14 - ctrl_q_R2_2*x56 + par24*x55;
      const double Mc_idet = 1.0/Mc_det;
      const double Mc_x0_1 = Mc_idet*(-excess1*(ctrl_q_R2_2*Mc3_3 - x54) - excess2*x57 - excess3*x58);
      dx[6*EXO_LANES + l] = par31*x15 + par31*(Mc_x0_1 - x16);
      const double par32 = pc[79*EXO_LANES + l];
      const double x59 = -ctrl_q_R1_1*x14 + Mc1_2*ctrl_q_R1_3;
      const double Mc_x0_2 = Mc_idet*(-excess1*x57 - excess2*(ctrl_q_R1_1*Mc3_3 - x56) - excess3*x59);
      dx[7*EXO_LANES + l] = par32*x18 + par32*(Mc_x0_2 - x19);
      const double par33 = pc[80*EXO_LANES + l];
      const double Mc_x0_3 = Mc_idet*(-excess1*x58 - excess2*x59 - excess3*(ctrl_q_R1_1*ctrl_q_R2_2 - x55));
      dx[8*EXO_LANES + l] = par33*x21 + par33*(Mc_x0_3 - x22);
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
      const double M3_3 = pc[62*EXO_LANES + l], par5 = pc[37*EXO_LANES + l];
      const double plant_q_R2_3 = cos_q3*pc[39*EXO_LANES + l] + par5*sin_q3 + pc[40*EXO_LANES + l];
      const double plant_q_R2_2 = pc[41*EXO_LANES + l] + 2*plant_q_R2_3;
      const double x5 = -plant_q_R2_3;
      const double x13 = x5*x5;
      const double par4 = pc[36*EXO_LANES + l];
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double plant_q_R1_3 = cos_q2_m_q3*par4 + plant_q_R2_3 + sin_q2_m_q3*pc[29*EXO_LANES + l];
      const double par2 = pc[34*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*par2 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[32*EXO_LANES + l] + x5;
      const double M1_2 = -plant_q_R1_2;
      const double x16 = M1_2*x5 - plant_q_R1_3*plant_q_R2_2;
      const double par23 = pc[63*EXO_LANES + l];
      const double x40 = M1_2*par23 + plant_q_R1_3*x5;
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[75*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[77*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del2 = (state[4*EXO_LANES + l] - pc[79*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x18 = pc[12*EXO_LANES + l]*q1_del2 + pc[18*EXO_LANES + l]*q2_del2 + pc[24*EXO_LANES + l]*q3_del2;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[74*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[76*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del1 = (state[4*EXO_LANES + l] - pc[78*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x22 = pc[11*EXO_LANES + l]*q1_del1 + pc[17*EXO_LANES + l]*q2_del1 + pc[23*EXO_LANES + l]*q3_del1;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x41 = cos_q1_m_q2*plant_l2;
      const double plant_d3 = pc[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x20 = plant_d3*sin_q1_m_q2_p_q3;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x19 = cos_q1_m_q2_p_q3*pc[3*EXO_LANES + l];
      const double x17 = cos_q1_m_q2_p_q3*plant_d3 + pc[25*EXO_LANES + l]*sin_q1_m_q2_p_q3;
      const double x42 = plant_l2*sin_q1_m_q2 + x17;
      const double x46 = on*(pc[10*EXO_LANES + l] + x18*(plant_l1*sin_q1 + x42) + x22*(cos_q1*plant_l1 - x19 - x20 + x41));
      const double plant_q_A1_2 = cos_q2*pc[33*EXO_LANES + l] + par2*sin_q2;
      const double plant_q_A1_3 = cos_q2_m_q3*pc[35*EXO_LANES + l] + par4*sin_q2_m_q3;
      const double q2dot = state[3*EXO_LANES + l];
      const double plant_q_w2 = q1dot - q2dot;
      const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
      const double q3dot = state[5*EXO_LANES + l];
      const double plant_q_w3 = plant_q_w2 + q3dot;
      const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
      const double plant_q_A2_3 = cos_q3*par5 + pc[38*EXO_LANES + l]*sin_q3;
      const double plant_q_wsq1 = q1dot*q1dot;
      const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
      const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
      const double plant_g = pc[4*EXO_LANES + l];
      const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[28*EXO_LANES + l] + pc[43*EXO_LANES + l]*sin_q1_m_q2_p_q3);
      const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[31*EXO_LANES + l] + pc[27*EXO_LANES + l]*sin_q1_m_q2) + plant_q_Gsum3;
      const double plant_q_Gsum1 = plant_g*(cos_q1*pc[30*EXO_LANES + l] + pc[26*EXO_LANES + l]*sin_q1) + plant_q_Gsum2;
      const double what1 = state[7*EXO_LANES + l];
      const double x24 = -what1;
      const double x25 = -state[6*EXO_LANES + l];
      const double x26 = pc[9*EXO_LANES + l]*what1 + state[12*EXO_LANES + l];
      const double x27 = pc[8*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x24) + pc[7*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x25) - ref[6*EXO_LANES + l] + x26;
      const double x28 = -x27;
      const double what2 = state[9*EXO_LANES + l];
      const double x6 = -what2;
      const double x29 = -state[8*EXO_LANES + l];
      const double x30 = pc[15*EXO_LANES + l]*what2 + state[13*EXO_LANES + l];
      const double x31 = pc[14*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x6) + pc[13*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x29) - ref[7*EXO_LANES + l] + x30;
      const double x32 = -x31;
      const double what3 = state[11*EXO_LANES + l];
      const double x33 = -what3;
      const double x34 = -state[10*EXO_LANES + l];
      const double x35 = pc[21*EXO_LANES + l]*what3 + state[14*EXO_LANES + l];
      const double x36 = pc[20*EXO_LANES + l]*(-ref[5*EXO_LANES + l] - x33) + pc[19*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x34) - ref[8*EXO_LANES + l] + x35;
      const double x37 = -x36;
      const double par15 = pc[54*EXO_LANES + l];
      const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
      const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
      const double par16 = pc[55*EXO_LANES + l];
      const double ctrl_qhat_R2_3 = cos_qhat3*pc[57*EXO_LANES + l] + par16*sin_qhat3 + pc[58*EXO_LANES + l];
      const double ctrl_qhat_R1_3 = cos_qhat2_m_qhat3*par15 + ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*pc[47*EXO_LANES + l];
      const double ctrl_qhat_R2_2 = 2*ctrl_qhat_R2_3 + pc[59*EXO_LANES + l];
      const double par13 = pc[52*EXO_LANES + l];
      const double x12 = -ctrl_qhat_R2_3;
      const double ctrl_qhat_R1_2 = cos_qhat2*par13 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + sin_qhat2*pc[50*EXO_LANES + l] + x12;
      const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + pc[60*EXO_LANES + l];
      const double ctrl_qhat_A1_2 = cos_qhat2*pc[51*EXO_LANES + l] + par13*sin_qhat2;
      const double ctrl_qhat_A1_3 = cos_qhat2_m_qhat3*pc[53*EXO_LANES + l] + par15*sin_qhat2_m_qhat3;
      const double ctrl_qhat_w2 = what1 + x6;
      const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
      const double ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
      const double ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
      const double ctrl_qhat_A2_3 = cos_qhat3*par16 + pc[56*EXO_LANES + l]*sin_qhat3;
      const double ctrl_qhat_wsq1 = what1*what1;
      const double ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
      const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
      const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
      const double ctrl_g = pc[5*EXO_LANES + l];
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
      const double sin_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*sin_qhat3 + cos_qhat3*sin_qhat1_m_qhat2;
      const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
      const double ctrl_qhat_Gsum3 = ctrl_g*(cos_qhat1_m_qhat2_p_qhat3*pc[46*EXO_LANES + l] + pc[61*EXO_LANES + l]*sin_qhat1_m_qhat2_p_qhat3);
      const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*pc[49*EXO_LANES + l] + pc[45*EXO_LANES + l]*sin_qhat1_m_qhat2) + ctrl_qhat_Gsum3;
      const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*pc[48*EXO_LANES + l] + pc[44*EXO_LANES + l]*sin_qhat1) + ctrl_qhat_Gsum2;
      const double Mc1_2 = -ctrl_qhat_R1_2;
      const double x47 = ctrl_qhat_Gsum1 + ctrl_qhat_R1_1*x28 + Mc1_2*x32 + ctrl_qhat_R1_3*x37 + ctrl_qhat_csum1;
      const double x48 = -plant_q_Gsum1 - plant_q_csum1 + x46 + x47;
      const double x21 = x19 + x20;
      const double x43 = on*(pc[16*EXO_LANES + l] - x18*x42 + x22*(x21 - x41));
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double cc_2 = -ctrl_qhat_csum2;
      const double Gc_2 = -ctrl_qhat_Gsum2;
      const double x44 = Gc_2 + Mc1_2*x28 + ctrl_qhat_R2_2*x32 + x12*x37 + cc_2;
      const double x45 = -G_2 - c_2 + x43 + x44;
      const double x23 = on*(pc[22*EXO_LANES + l] + x17*x18 - x21*x22);
      const double x38 = ctrl_qhat_Gsum3 + ctrl_qhat_R1_3*x28 + x12*x32 + pc[64*EXO_LANES + l]*x37 + ctrl_qhat_csum3;
      const double x39 = -plant_q_Gsum3 - plant_q_csum3 + x23 + x38;
      const double plant_q_R1_1 = pc[42*EXO_LANES + l] + 2*plant_q_R1_2 - plant_q_R2_2;
      const double x14 = M1_2*M1_2;
      const double x15 = plant_q_R1_3*plant_q_R1_3;
      const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x13 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x15 + par23*x14;
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(x16*x39 + x40*x45 + x48*(plant_q_R2_2*M3_3 - x13));
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double x49 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
      const double M_x0_2 = M_idet*(x39*x49 + x40*x48 + x45*(plant_q_R1_1*M3_3 - x15));
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      const double M_x0_3 = M_idet*(x16*x48 + x39*(plant_q_R1_1*plant_q_R2_2 - x14) + x45*x49);
      dx[5*EXO_LANES + l] = M_x0_3;
      const double x50 = -state[0*EXO_LANES + l] - x25;
      dx[6*EXO_LANES + l] = pc[65*EXO_LANES + l]*x50 - x24;
      const double hgo_uses_tauhat = pc[6*EXO_LANES + l];
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x26 + pc[66*EXO_LANES + l]*x50 - x27;
      const double x51 = -state[2*EXO_LANES + l] - x29;
      dx[8*EXO_LANES + l] = pc[67*EXO_LANES + l]*x51 - x6;
      dx[9*EXO_LANES + l] = hgo_uses_tauhat*x30 + pc[68*EXO_LANES + l]*x51 - x31;
      const double x52 = -state[4*EXO_LANES + l] - x34;
      dx[10*EXO_LANES + l] = pc[69*EXO_LANES + l]*x52 - x33;
      dx[11*EXO_LANES + l] = hgo_uses_tauhat*x35 + pc[70*EXO_LANES + l]*x52 - x36;
      const double par30 = pc[71*EXO_LANES + l];
      dx[12*EXO_LANES + l] = par30*x26 + par30*x28;
      const double par31 = pc[72*EXO_LANES + l];
      dx[13*EXO_LANES + l] = par31*x30 + par31*x32;
      const double par32 = pc[73*EXO_LANES + l];
      dx[14*EXO_LANES + l] = par32*x35 + par32*x37;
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
      const double M3_3 = pc[69*EXO_LANES + l], par5 = pc[44*EXO_LANES + l];
      const double plant_q_R2_3 = cos_q3*pc[46*EXO_LANES + l] + par5*sin_q3 + pc[47*EXO_LANES + l];
      const double plant_q_R2_2 = pc[48*EXO_LANES + l] + 2*plant_q_R2_3;
      const double x5 = -plant_q_R2_3;
      const double x36 = x5*x5;
      const double par4 = pc[43*EXO_LANES + l];
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double plant_q_R1_3 = cos_q2_m_q3*par4 + plant_q_R2_3 + sin_q2_m_q3*pc[36*EXO_LANES + l];
      const double par2 = pc[41*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*par2 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[39*EXO_LANES + l] + x5;
      const double M1_2 = -plant_q_R1_2;
      const double x39 = M1_2*x5 - plant_q_R1_3*plant_q_R2_2;
      const double par23 = pc[70*EXO_LANES + l];
      const double x49 = M1_2*par23 + plant_q_R1_3*x5;
      const double friction_fc1 = pc[11*EXO_LANES + l], x40 = pc[31*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[89*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[91*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del2 = (state[4*EXO_LANES + l] - pc[93*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x42 = pc[14*EXO_LANES + l]*q1_del2 + pc[22*EXO_LANES + l]*q2_del2 + pc[30*EXO_LANES + l]*q3_del2;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[88*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[90*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del1 = (state[4*EXO_LANES + l] - pc[92*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x46 = pc[13*EXO_LANES + l]*q1_del1 + pc[21*EXO_LANES + l]*q2_del1 + pc[29*EXO_LANES + l]*q3_del1;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x50 = cos_q1_m_q2*plant_l2;
      const double plant_d3 = pc[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x44 = plant_d3*sin_q1_m_q2_p_q3;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x43 = cos_q1_m_q2_p_q3*pc[3*EXO_LANES + l];
      const double x41 = cos_q1_m_q2_p_q3*plant_d3 + pc[32*EXO_LANES + l]*sin_q1_m_q2_p_q3;
      const double x51 = plant_l2*sin_q1_m_q2 + x41;
      const double x54 = pc[10*EXO_LANES + l] + x42*(plant_l1*sin_q1 + x51) + x46*(cos_q1*plant_l1 - x43 - x44 + x50);
      const double plant_q_A1_2 = cos_q2*pc[40*EXO_LANES + l] + par2*sin_q2;
      const double plant_q_A1_3 = cos_q2_m_q3*pc[42*EXO_LANES + l] + par4*sin_q2_m_q3;
      const double q2dot = state[3*EXO_LANES + l];
      const double plant_q_w2 = q1dot - q2dot;
      const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
      const double q3dot = state[5*EXO_LANES + l];
      const double plant_q_w3 = plant_q_w2 + q3dot;
      const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
      const double plant_q_A2_3 = cos_q3*par5 + pc[45*EXO_LANES + l]*sin_q3;
      const double plant_q_wsq1 = q1dot*q1dot;
      const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
      const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
      const double plant_g = pc[4*EXO_LANES + l];
      const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[35*EXO_LANES + l] + pc[50*EXO_LANES + l]*sin_q1_m_q2_p_q3);
      const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[38*EXO_LANES + l] + pc[34*EXO_LANES + l]*sin_q1_m_q2) + plant_q_Gsum3;
      const double plant_q_Gsum1 = plant_g*(cos_q1*pc[37*EXO_LANES + l] + pc[33*EXO_LANES + l]*sin_q1) + plant_q_Gsum2;
      const double what1 = state[7*EXO_LANES + l];
      const double x13 = -what1;
      const double x14 = -state[6*EXO_LANES + l];
      const double x15 = pc[9*EXO_LANES + l]*what1 + state[12*EXO_LANES + l];
      const double x16 = pc[8*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x13) + pc[7*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x14) - ref[6*EXO_LANES + l] + x15;
      const double x17 = -x16;
      const double what2 = state[9*EXO_LANES + l];
      const double x6 = -what2;
      const double x18 = -state[8*EXO_LANES + l];
      const double x19 = pc[17*EXO_LANES + l]*what2 + state[13*EXO_LANES + l];
      const double x20 = pc[16*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x6) + pc[15*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x18) - ref[7*EXO_LANES + l] + x19;
      const double x21 = -x20;
      const double what3 = state[11*EXO_LANES + l];
      const double x22 = -what3;
      const double x23 = -state[10*EXO_LANES + l];
      const double x24 = pc[25*EXO_LANES + l]*what3 + state[14*EXO_LANES + l];
      const double x25 = pc[24*EXO_LANES + l]*(-ref[5*EXO_LANES + l] - x22) + pc[23*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x23) - ref[8*EXO_LANES + l] + x24;
      const double x26 = -x25;
      const double par15 = pc[61*EXO_LANES + l];
      const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
      const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
      const double par16 = pc[62*EXO_LANES + l];
      const double ctrl_qhat_R2_3 = cos_qhat3*pc[64*EXO_LANES + l] + par16*sin_qhat3 + pc[65*EXO_LANES + l];
      const double ctrl_qhat_R1_3 = cos_qhat2_m_qhat3*par15 + ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*pc[54*EXO_LANES + l];
      const double ctrl_qhat_R2_2 = 2*ctrl_qhat_R2_3 + pc[66*EXO_LANES + l];
      const double par13 = pc[59*EXO_LANES + l];
      const double x12 = -ctrl_qhat_R2_3;
      const double ctrl_qhat_R1_2 = cos_qhat2*par13 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + sin_qhat2*pc[57*EXO_LANES + l] + x12;
      const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + pc[67*EXO_LANES + l];
      const double ctrl_qhat_A1_2 = cos_qhat2*pc[58*EXO_LANES + l] + par13*sin_qhat2;
      const double ctrl_qhat_A1_3 = cos_qhat2_m_qhat3*pc[60*EXO_LANES + l] + par15*sin_qhat2_m_qhat3;
      const double ctrl_qhat_w2 = what1 + x6;
      const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
      const double ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
      const double ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
      const double ctrl_qhat_A2_3 = cos_qhat3*par16 + pc[63*EXO_LANES + l]*sin_qhat3;
      const double ctrl_qhat_wsq1 = what1*what1;
      const double ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
      const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
      const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
      const double ctrl_g = pc[5*EXO_LANES + l];
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
      const double sin_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*sin_qhat3 + cos_qhat3*sin_qhat1_m_qhat2;
      const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
      const double ctrl_qhat_Gsum3 = ctrl_g*(cos_qhat1_m_qhat2_p_qhat3*pc[53*EXO_LANES + l] + pc[68*EXO_LANES + l]*sin_qhat1_m_qhat2_p_qhat3);
      const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*pc[56*EXO_LANES + l] + pc[52*EXO_LANES + l]*sin_qhat1_m_qhat2) + ctrl_qhat_Gsum3;
      const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*pc[55*EXO_LANES + l] + pc[51*EXO_LANES + l]*sin_qhat1) + ctrl_qhat_Gsum2;
      const double Mc1_2 = -ctrl_qhat_R1_2;
      const double x27 = ctrl_qhat_Gsum1 + ctrl_qhat_R1_1*x17 + Mc1_2*x21 + ctrl_qhat_R1_3*x26 + ctrl_qhat_csum1;
      const double x28 = fmin(fmax(x27, pc[73*EXO_LANES + l]), pc[12*EXO_LANES + l]);
      const double x29 = -x28;
      const double x55 = -plant_q_Gsum1 - plant_q_csum1 + on*x54 + pc[74*EXO_LANES + l]*q1dot - x29 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x40)
      ));
      const double friction_fc2 = pc[19*EXO_LANES + l];
      const double x45 = x43 + x44;
      const double x52 = pc[18*EXO_LANES + l] - x42*x51 + x46*(x45 - x50);
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double cc_2 = -ctrl_qhat_csum2;
      const double Gc_2 = -ctrl_qhat_Gsum2;
      const double x30 = Gc_2 + Mc1_2*x17 + ctrl_qhat_R2_2*x21 + x12*x26 + cc_2;
      const double x31 = fmin(fmax(x30, pc[75*EXO_LANES + l]), pc[20*EXO_LANES + l]);
      const double x32 = -x31;
      const double x53 = -G_2 - c_2 + on*x52 + pc[76*EXO_LANES + l]*q2dot - x32 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x40)
      ));
      const double friction_fc3 = pc[27*EXO_LANES + l];
      const double x47 = pc[26*EXO_LANES + l] + x41*x42 - x45*x46;
      const double Mc3_3 = pc[71*EXO_LANES + l];
      const double x33 = ctrl_qhat_Gsum3 + ctrl_qhat_R1_3*x17 + x12*x21 + Mc3_3*x26 + ctrl_qhat_csum3;
      const double x34 = fmin(fmax(x33, pc[77*EXO_LANES + l]), pc[28*EXO_LANES + l]);
      const double x35 = -x34;
      const double x48 = -plant_q_Gsum3 - plant_q_csum3 + on*x47 + pc[78*EXO_LANES + l]*q3dot - x35 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x40)
      ));
      const double plant_q_R1_1 = pc[49*EXO_LANES + l] + 2*plant_q_R1_2 - plant_q_R2_2;
      const double x37 = M1_2*M1_2;
      const double x38 = plant_q_R1_3*plant_q_R1_3;
      const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x36 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x38 + par23*x37;
      const double M_idet = 1.0/M_det;
      const double M_x0_1 = M_idet*(x39*x48 + x49*x53 + x55*(plant_q_R2_2*M3_3 - x36));
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double x56 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
      const double M_x0_2 = M_idet*(x48*x56 + x49*x55 + x53*(plant_q_R1_1*M3_3 - x38));
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      const double M_x0_3 = M_idet*(x39*x55 + x48*(plant_q_R1_1*plant_q_R2_2 - x37) + x53*x56);
      dx[5*EXO_LANES + l] = M_x0_3;
      const double x66 = -state[0*EXO_LANES + l] - x14;
      dx[6*EXO_LANES + l] = pc[79*EXO_LANES + l]*x66 - x13;
      const double hgo_uses_tauhat = pc[6*EXO_LANES + l];
      const double x57 = x12*x12;
      const double x61 = Mc1_2*x12 - ctrl_qhat_R1_3*ctrl_qhat_R2_2;
      const double par24 = pc[72*EXO_LANES + l];
      const double x60 = Mc1_2*par24 + ctrl_qhat_R1_3*x12;
      const double excess1 = x27 + x29;
      const double excess2 = x30 + x32;
      const double excess3 = x33 + x35;
      const double x58 = Mc1_2*Mc1_2;
      const double x59 = ctrl_qhat_R1_3*ctrl_qhat_R1_3;
      const double Mc_det = ctrl_qhat_R1_1*ctrl_qhat_R2_2*Mc3_3 - ctrl_qhat_R1_1*x57 + 2*Mc1_2*ctrl_qhat_R1_3*x12 - ctrl_qhat_R2_2*x59 + par24*x58;
      const double Mc_idet = 1.0/Mc_det;
      const double x62 = Mc_idet*(-excess1*(ctrl_qhat_R2_2*Mc3_3 - x57) - excess2*x60 - excess3*x61);
      dx[7*EXO_LANES + l] = x62 + hgo_uses_tauhat*x15 + pc[80*EXO_LANES + l]*x66 - x16;
      const double x67 = -state[2*EXO_LANES + l] - x18;
      dx[8*EXO_LANES + l] = pc[81*EXO_LANES + l]*x67 - x6;
      const double x63 = -ctrl_qhat_R1_1*x12 + Mc1_2*ctrl_qhat_R1_3;
      const double x64 = Mc_idet*(-excess1*x60 - excess2*(ctrl_qhat_R1_1*Mc3_3 - x59) - excess3*x63);
      dx[9*EXO_LANES + l] = x64 + hgo_uses_tauhat*x19 + pc[82*EXO_LANES + l]*x67 - x20;
      const double x68 = -state[4*EXO_LANES + l] - x23;
      dx[10*EXO_LANES + l] = pc[83*EXO_LANES + l]*x68 - x22;
      const double x65 = Mc_idet*(-excess1*x61 - excess2*x63 - excess3*(ctrl_qhat_R1_1*ctrl_qhat_R2_2 - x58));
      dx[11*EXO_LANES + l] = x65 + hgo_uses_tauhat*x24 + pc[84*EXO_LANES + l]*x68 - x25;
      const double par37 = pc[85*EXO_LANES + l];
      dx[12*EXO_LANES + l] = par37*x15 + par37*(x62 - x16);
      const double par38 = pc[86*EXO_LANES + l];
      dx[13*EXO_LANES + l] = par38*x19 + par38*(x64 - x20);
      const double par39 = pc[87*EXO_LANES + l];
      dx[14*EXO_LANES + l] = par39*x24 + par39*(x65 - x25);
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
      const double M3_3 = pc[61*EXO_LANES + l], par11 = pc[36*EXO_LANES + l];
      const double plant_q_R2_3 = cos_q3*pc[38*EXO_LANES + l] + par11*sin_q3 + pc[39*EXO_LANES + l];
      const double plant_q_R2_2 = pc[40*EXO_LANES + l] + 2*plant_q_R2_3;
      const double x8 = -plant_q_R2_3;
      const double x18 = x8*x8;
      const double par10 = pc[35*EXO_LANES + l];
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double plant_q_R1_3 = cos_q2_m_q3*par10 + plant_q_R2_3 + sin_q2_m_q3*pc[28*EXO_LANES + l];
      const double par8 = pc[33*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*par8 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[31*EXO_LANES + l] + x8;
      const double M1_2 = -plant_q_R1_2;
      const double x27 = M1_2*x8 - plant_q_R1_3*plant_q_R2_2;
      const double par29 = pc[62*EXO_LANES + l];
      const double x41 = M1_2*par29 + plant_q_R1_3*x8;
      const double plant_q_R1_1 = pc[41*EXO_LANES + l] + 2*plant_q_R1_2 - plant_q_R2_2;
      const double x19 = M1_2*M1_2;
      const double x20 = plant_q_R1_3*plant_q_R1_3;
      const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x18 + 2*M1_2*plant_q_R1_3*x8 - plant_q_R2_2*x20 + par29*x19;
      const double M_idet = 1.0/M_det;
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[66*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[68*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del2 = (state[4*EXO_LANES + l] - pc[70*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x29 = pc[9*EXO_LANES + l]*q1_del2 + pc[13*EXO_LANES + l]*q2_del2 + pc[17*EXO_LANES + l]*q3_del2;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[65*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[67*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del1 = (state[4*EXO_LANES + l] - pc[69*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x33 = pc[8*EXO_LANES + l]*q1_del1 + pc[12*EXO_LANES + l]*q2_del1 + pc[16*EXO_LANES + l]*q3_del1;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x42 = cos_q1_m_q2*plant_l2;
      const double plant_d3 = pc[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x31 = plant_d3*sin_q1_m_q2_p_q3;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x30 = cos_q1_m_q2_p_q3*pc[3*EXO_LANES + l];
      const double x28 = cos_q1_m_q2_p_q3*plant_d3 + pc[24*EXO_LANES + l]*sin_q1_m_q2_p_q3;
      const double x43 = plant_l2*sin_q1_m_q2 + x28;
      const double x48 = on*(pc[7*EXO_LANES + l] + x29*(plant_l1*sin_q1 + x43) + x33*(cos_q1*plant_l1 - x30 - x31 + x42));
      const double plant_q_A1_2 = cos_q2*pc[32*EXO_LANES + l] + par8*sin_q2;
      const double plant_q_A1_3 = cos_q2_m_q3*pc[34*EXO_LANES + l] + par10*sin_q2_m_q3;
      const double q2dot = state[3*EXO_LANES + l];
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double q3dot = state[5*EXO_LANES + l];
      const double plant_q_w3 = x1 + q3dot;
      const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
      const double x6 = q1dot*q1dot;
      const double plant_q_A2_3 = cos_q3*par11 + pc[37*EXO_LANES + l]*sin_q3;
      const double plant_q_csum3 = -plant_q_A1_3*x6 - plant_q_A2_3*plant_q_wsq2;
      const double plant_q_csum2 = -plant_q_A1_2*x6 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
      const double plant_g = pc[4*EXO_LANES + l];
      const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[27*EXO_LANES + l] + pc[42*EXO_LANES + l]*sin_q1_m_q2_p_q3);
      const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[30*EXO_LANES + l] + pc[26*EXO_LANES + l]*sin_q1_m_q2) + plant_q_Gsum3;
      const double plant_q_Gsum1 = plant_g*(cos_q1*pc[29*EXO_LANES + l] + pc[25*EXO_LANES + l]*sin_q1) + plant_q_Gsum2;
      const double ctrl_g = pc[5*EXO_LANES + l];
      const double ctrl_q_Gsum3 = ctrl_g*(cos_q1_m_q2_p_q3*pc[45*EXO_LANES + l] + pc[60*EXO_LANES + l]*sin_q1_m_q2_p_q3);
      const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[48*EXO_LANES + l] + pc[44*EXO_LANES + l]*sin_q1_m_q2) + ctrl_q_Gsum3;
      const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[47*EXO_LANES + l] + pc[43*EXO_LANES + l]*sin_q1) + ctrl_q_Gsum2;
      const double x35 = pc[18*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q1dot) + pc[19*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[6*EXO_LANES + l];
      const double x36 = pc[20*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x0) + pc[21*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[7*EXO_LANES + l];
      const double x37 = pc[22*EXO_LANES + l]*(-ref[5*EXO_LANES + l] + q3dot) + pc[23*EXO_LANES + l]*(state[4*EXO_LANES + l] - ref[2*EXO_LANES + l]) + ref[8*EXO_LANES + l];
      const double par21 = pc[53*EXO_LANES + l], par22 = pc[54*EXO_LANES + l];
      const double ctrl_q_R2_3 = cos_q3*pc[56*EXO_LANES + l] + par22*sin_q3 + pc[57*EXO_LANES + l];
      const double ctrl_q_R1_3 = cos_q2_m_q3*par21 + ctrl_q_R2_3 + sin_q2_m_q3*pc[46*EXO_LANES + l];
      const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[58*EXO_LANES + l];
      const double par19 = pc[51*EXO_LANES + l];
      const double x14 = -ctrl_q_R2_3;
      const double ctrl_q_R1_2 = cos_q2*par19 + ctrl_q_R1_3 + ctrl_q_R2_2 + sin_q2*pc[49*EXO_LANES + l] + x14;
      const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[59*EXO_LANES + l];
      const double ctrl_q_A1_2 = cos_q2*pc[50*EXO_LANES + l] + par19*sin_q2;
      const double ctrl_q_A1_3 = cos_q2_m_q3*pc[52*EXO_LANES + l] + par21*sin_q2_m_q3;
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_w3 = x1 + q3dot;
      const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
      const double ctrl_q_A2_3 = cos_q3*par22 + pc[55*EXO_LANES + l]*sin_q3;
      const double ctrl_q_csum3 = -ctrl_q_A1_3*x6 - ctrl_q_A2_3*ctrl_q_wsq2;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x6 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x21 = pc[6*EXO_LANES + l]*(ctrl_q_R1_1*q1dot + Mc1_2*q2dot + ctrl_q_R1_3*q3dot - state[6*EXO_LANES + l]);
      const double x49 = ctrl_q_R1_1*x35 + Mc1_2*x36 + ctrl_q_R1_3*x37 + ctrl_q_csum1 - x21;
      const double x50 = ctrl_q_Gsum1 + x49;
      const double x51 = -plant_q_Gsum1 - plant_q_csum1 + x48 + x50;
      const double x32 = x30 + x31;
      const double x44 = on*(pc[11*EXO_LANES + l] - x29*x43 + x33*(x32 - x42));
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double x22 = pc[10*EXO_LANES + l]*(Mc1_2*q1dot + ctrl_q_R2_2*q2dot + x14*q3dot - state[7*EXO_LANES + l]);
      const double cc_2 = -ctrl_q_csum2;
      const double x45 = Mc1_2*x35 + ctrl_q_R2_2*x36 + x14*x37 + cc_2 - x22;
      const double x46 = Gc_2 + x45;
      const double x47 = -G_2 - c_2 + x44 + x46;
      const double x34 = on*(pc[15*EXO_LANES + l] + x28*x29 - x32*x33);
      const double Mc3_3 = pc[63*EXO_LANES + l];
      const double x23 = pc[14*EXO_LANES + l]*(ctrl_q_R1_3*q1dot + x14*q2dot + Mc3_3*q3dot - state[8*EXO_LANES + l]);
      const double x38 = ctrl_q_R1_3*x35 + x14*x36 + Mc3_3*x37 + ctrl_q_csum3 - x23;
      const double x39 = ctrl_q_Gsum3 + x38;
      const double x40 = -plant_q_Gsum3 - plant_q_csum3 + x34 + x39;
      const double M_x0_1 = M_idet*(x27*x40 + x41*x47 + x51*(plant_q_R2_2*M3_3 - x18));
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double x52 = -plant_q_R1_1*x8 + M1_2*plant_q_R1_3;
      const double M_x0_2 = M_idet*(x40*x52 + x41*x51 + x47*(plant_q_R1_1*M3_3 - x20));
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      const double M_x0_3 = M_idet*(x27*x51 + x40*(plant_q_R1_1*plant_q_R2_2 - x19) + x47*x52);
      dx[5*EXO_LANES + l] = M_x0_3;
      const double ctrl_q_tsum3 = -ctrl_q_w3*(-ctrl_q_A1_3*q1dot - ctrl_q_A2_3*x1);
      const double ctrl_q_tsum2 = ctrl_q_tsum3 - x1*(-ctrl_q_A1_2*q1dot + ctrl_q_A2_3*ctrl_q_w3);
      const double ctrl_q_tsum1 = ctrl_q_tsum2 - q1dot*(ctrl_q_A1_2*x1 + ctrl_q_A1_3*ctrl_q_w3);
      dx[6*EXO_LANES + l] = ctrl_q_tsum1 + x21 + x49;
      dx[7*EXO_LANES + l] = -ctrl_q_tsum2 + x22 + x45;
      dx[8*EXO_LANES + l] = ctrl_q_tsum3 + x23 + x38;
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
      const double M3_3 = pc[68*EXO_LANES + l], par11 = pc[43*EXO_LANES + l];
      const double plant_q_R2_3 = cos_q3*pc[45*EXO_LANES + l] + par11*sin_q3 + pc[46*EXO_LANES + l];
      const double plant_q_R2_2 = pc[47*EXO_LANES + l] + 2*plant_q_R2_3;
      const double x8 = -plant_q_R2_3;
      const double x18 = x8*x8;
      const double par10 = pc[42*EXO_LANES + l];
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double plant_q_R1_3 = cos_q2_m_q3*par10 + plant_q_R2_3 + sin_q2_m_q3*pc[35*EXO_LANES + l];
      const double par8 = pc[40*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*par8 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[38*EXO_LANES + l] + x8;
      const double M1_2 = -plant_q_R1_2;
      const double x42 = M1_2*x8 - plant_q_R1_3*plant_q_R2_2;
      const double par29 = pc[69*EXO_LANES + l];
      const double x52 = M1_2*par29 + plant_q_R1_3*x8;
      const double plant_q_R1_1 = pc[48*EXO_LANES + l] + 2*plant_q_R1_2 - plant_q_R2_2;
      const double x19 = M1_2*M1_2;
      const double x20 = plant_q_R1_3*plant_q_R1_3;
      const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x18 + 2*M1_2*plant_q_R1_3*x8 - plant_q_R2_2*x20 + par29*x19;
      const double M_idet = 1.0/M_det;
      const double friction_fc1 = pc[8*EXO_LANES + l], x43 = pc[30*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[79*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[81*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del2 = (state[4*EXO_LANES + l] - pc[83*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x45 = pc[11*EXO_LANES + l]*q1_del2 + pc[17*EXO_LANES + l]*q2_del2 + pc[23*EXO_LANES + l]*q3_del2;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[78*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[80*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del1 = (state[4*EXO_LANES + l] - pc[82*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x49 = pc[10*EXO_LANES + l]*q1_del1 + pc[16*EXO_LANES + l]*q2_del1 + pc[22*EXO_LANES + l]*q3_del1;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x53 = cos_q1_m_q2*plant_l2;
      const double plant_d3 = pc[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x47 = plant_d3*sin_q1_m_q2_p_q3;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x46 = cos_q1_m_q2_p_q3*pc[3*EXO_LANES + l];
      const double x44 = cos_q1_m_q2_p_q3*plant_d3 + pc[31*EXO_LANES + l]*sin_q1_m_q2_p_q3;
      const double x54 = plant_l2*sin_q1_m_q2 + x44;
      const double x57 = pc[7*EXO_LANES + l] + x45*(plant_l1*sin_q1 + x54) + x49*(cos_q1*plant_l1 - x46 - x47 + x53);
      const double plant_q_A1_2 = cos_q2*pc[39*EXO_LANES + l] + par8*sin_q2;
      const double plant_q_A1_3 = cos_q2_m_q3*pc[41*EXO_LANES + l] + par10*sin_q2_m_q3;
      const double q2dot = state[3*EXO_LANES + l];
      const double x0 = -q2dot;
      const double x1 = q1dot + x0;
      const double plant_q_wsq2 = x1*x1;
      const double q3dot = state[5*EXO_LANES + l];
      const double plant_q_w3 = x1 + q3dot;
      const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
      const double x6 = q1dot*q1dot;
      const double plant_q_A2_3 = cos_q3*par11 + pc[44*EXO_LANES + l]*sin_q3;
      const double plant_q_csum3 = -plant_q_A1_3*x6 - plant_q_A2_3*plant_q_wsq2;
      const double plant_q_csum2 = -plant_q_A1_2*x6 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
      const double plant_g = pc[4*EXO_LANES + l];
      const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[34*EXO_LANES + l] + pc[49*EXO_LANES + l]*sin_q1_m_q2_p_q3);
      const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[37*EXO_LANES + l] + pc[33*EXO_LANES + l]*sin_q1_m_q2) + plant_q_Gsum3;
      const double plant_q_Gsum1 = plant_g*(cos_q1*pc[36*EXO_LANES + l] + pc[32*EXO_LANES + l]*sin_q1) + plant_q_Gsum2;
      const double ctrl_g = pc[5*EXO_LANES + l];
      const double ctrl_q_Gsum3 = ctrl_g*(cos_q1_m_q2_p_q3*pc[52*EXO_LANES + l] + pc[67*EXO_LANES + l]*sin_q1_m_q2_p_q3);
      const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[55*EXO_LANES + l] + pc[51*EXO_LANES + l]*sin_q1_m_q2) + ctrl_q_Gsum3;
      const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[54*EXO_LANES + l] + pc[50*EXO_LANES + l]*sin_q1) + ctrl_q_Gsum2;
      const double x22 = pc[24*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q1dot) + pc[25*EXO_LANES + l]*(state[0*EXO_LANES + l] - ref[0*EXO_LANES + l]) + ref[6*EXO_LANES + l];
      const double x23 = pc[26*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x0) + pc[27*EXO_LANES + l]*(state[2*EXO_LANES + l] - ref[1*EXO_LANES + l]) + ref[7*EXO_LANES + l];
      const double x24 = pc[28*EXO_LANES + l]*(-ref[5*EXO_LANES + l] + q3dot) + pc[29*EXO_LANES + l]*(state[4*EXO_LANES + l] - ref[2*EXO_LANES + l]) + ref[8*EXO_LANES + l];
      const double par21 = pc[60*EXO_LANES + l], par22 = pc[61*EXO_LANES + l];
      const double ctrl_q_R2_3 = cos_q3*pc[63*EXO_LANES + l] + par22*sin_q3 + pc[64*EXO_LANES + l];
      const double ctrl_q_R1_3 = cos_q2_m_q3*par21 + ctrl_q_R2_3 + sin_q2_m_q3*pc[53*EXO_LANES + l];
      const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[65*EXO_LANES + l];
      const double par19 = pc[58*EXO_LANES + l];
      const double x14 = -ctrl_q_R2_3;
      const double ctrl_q_R1_2 = cos_q2*par19 + ctrl_q_R1_3 + ctrl_q_R2_2 + sin_q2*pc[56*EXO_LANES + l] + x14;
      const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[66*EXO_LANES + l];
      const double ctrl_q_A1_2 = cos_q2*pc[57*EXO_LANES + l] + par19*sin_q2;
      const double ctrl_q_A1_3 = cos_q2_m_q3*pc[59*EXO_LANES + l] + par21*sin_q2_m_q3;
      const double ctrl_q_wsq2 = x1*x1;
      const double ctrl_q_w3 = x1 + q3dot;
      const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
      const double ctrl_q_A2_3 = cos_q3*par22 + pc[62*EXO_LANES + l]*sin_q3;
      const double ctrl_q_csum3 = -ctrl_q_A1_3*x6 - ctrl_q_A2_3*ctrl_q_wsq2;
      const double ctrl_q_csum2 = -ctrl_q_A1_2*x6 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
      const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
      const double Mc1_2 = -ctrl_q_R1_2;
      const double x21 = pc[6*EXO_LANES + l]*(ctrl_q_R1_1*q1dot + Mc1_2*q2dot + ctrl_q_R1_3*q3dot - state[6*EXO_LANES + l]);
      const double x25 = ctrl_q_R1_1*x22 + Mc1_2*x23 + ctrl_q_R1_3*x24 + ctrl_q_csum1 - x21;
      const double x26 = ctrl_q_Gsum1 + x25;
      const double x27 = fmin(fmax(x26, pc[72*EXO_LANES + l]), pc[9*EXO_LANES + l]);
      const double x28 = -x27;
      const double x58 = -plant_q_Gsum1 - plant_q_csum1 + on*x57 + pc[73*EXO_LANES + l]*q1dot - x28 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x43)
      ));
      const double friction_fc2 = pc[14*EXO_LANES + l];
      const double x48 = x46 + x47;
      const double x55 = pc[13*EXO_LANES + l] - x45*x54 + x49*(x48 - x53);
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double Gc_2 = -ctrl_q_Gsum2;
      const double x29 = pc[12*EXO_LANES + l]*(Mc1_2*q1dot + ctrl_q_R2_2*q2dot + x14*q3dot - state[7*EXO_LANES + l]);
      const double cc_2 = -ctrl_q_csum2;
      const double x30 = Mc1_2*x22 + ctrl_q_R2_2*x23 + x14*x24 + cc_2 - x29;
      const double x31 = Gc_2 + x30;
      const double x32 = fmin(fmax(x31, pc[74*EXO_LANES + l]), pc[15*EXO_LANES + l]);
      const double x33 = -x32;
      const double x56 = -G_2 - c_2 + on*x55 + pc[75*EXO_LANES + l]*q2dot - x33 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x43)
      ));
      const double friction_fc3 = pc[20*EXO_LANES + l];
      const double x50 = pc[19*EXO_LANES + l] + x44*x45 - x48*x49;
      const double Mc3_3 = pc[70*EXO_LANES + l];
      const double x34 = pc[18*EXO_LANES + l]*(ctrl_q_R1_3*q1dot + x14*q2dot + Mc3_3*q3dot - state[8*EXO_LANES + l]);
      const double x38 = ctrl_q_R1_3*x22 + x14*x23 + Mc3_3*x24 + ctrl_q_csum3 - x34;
      const double x39 = ctrl_q_Gsum3 + x38;
      const double x40 = fmin(fmax(x39, pc[76*EXO_LANES + l]), pc[21*EXO_LANES + l]);
      const double x41 = -x40;
      const double x51 = -plant_q_Gsum3 - plant_q_csum3 + on*x50 + pc[77*EXO_LANES + l]*q3dot - x41 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x43)
      ));
      const double M_x0_1 = M_idet*(x42*x51 + x52*x56 + x58*(plant_q_R2_2*M3_3 - x18));
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double x59 = -plant_q_R1_1*x8 + M1_2*plant_q_R1_3;
      const double M_x0_2 = M_idet*(x51*x59 + x52*x58 + x56*(plant_q_R1_1*M3_3 - x20));
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      const double M_x0_3 = M_idet*(x42*x58 + x51*(plant_q_R1_1*plant_q_R2_2 - x19) + x56*x59);
      dx[5*EXO_LANES + l] = M_x0_3;
      const double ctrl_q_tsum3 = -ctrl_q_w3*(-ctrl_q_A1_3*q1dot - ctrl_q_A2_3*x1);
      const double ctrl_q_tsum2 = ctrl_q_tsum3 - x1*(-ctrl_q_A1_2*q1dot + ctrl_q_A2_3*ctrl_q_w3);
      const double ctrl_q_tsum1 = ctrl_q_tsum2 - q1dot*(ctrl_q_A1_2*x1 + ctrl_q_A1_3*ctrl_q_w3);
      const double excess1 = x26 + x28;
      dx[6*EXO_LANES + l] = ctrl_q_tsum1 - excess1 + x21 + x25;
      const double excess2 = x31 + x33;
      dx[7*EXO_LANES + l] = -ctrl_q_tsum2 - excess2 + x29 + x30;
      const double excess3 = x39 + x41;
      dx[8*EXO_LANES + l] = ctrl_q_tsum3 - excess3 + x34 + x38;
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
      const double M3_3 = pc[62*EXO_LANES + l], par5 = pc[37*EXO_LANES + l];
      const double plant_q_R2_3 = cos_q3*pc[39*EXO_LANES + l] + par5*sin_q3 + pc[40*EXO_LANES + l];
      const double plant_q_R2_2 = pc[41*EXO_LANES + l] + 2*plant_q_R2_3;
      const double x5 = -plant_q_R2_3;
      const double x16 = x5*x5;
      const double par4 = pc[36*EXO_LANES + l];
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double plant_q_R1_3 = cos_q2_m_q3*par4 + plant_q_R2_3 + sin_q2_m_q3*pc[29*EXO_LANES + l];
      const double par2 = pc[34*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*par2 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[32*EXO_LANES + l] + x5;
      const double M1_2 = -plant_q_R1_2;
      const double x28 = M1_2*x5 - plant_q_R1_3*plant_q_R2_2;
      const double par23 = pc[63*EXO_LANES + l];
      const double x53 = M1_2*par23 + plant_q_R1_3*x5;
      const double plant_q_R1_1 = pc[42*EXO_LANES + l] + 2*plant_q_R1_2 - plant_q_R2_2;
      const double x17 = M1_2*M1_2;
      const double x18 = plant_q_R1_3*plant_q_R1_3;
      const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x16 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x18 + par23*x17;
      const double M_idet = 1.0/M_det;
      const double on = dist_on[l], plant_l1 = pc[0*EXO_LANES + l];
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[73*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[75*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del2 = (state[4*EXO_LANES + l] - pc[77*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x30 = pc[12*EXO_LANES + l]*q1_del2 + pc[18*EXO_LANES + l]*q2_del2 + pc[24*EXO_LANES + l]*q3_del2;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[72*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[74*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del1 = (state[4*EXO_LANES + l] - pc[76*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x34 = pc[11*EXO_LANES + l]*q1_del1 + pc[17*EXO_LANES + l]*q2_del1 + pc[23*EXO_LANES + l]*q3_del1;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x54 = cos_q1_m_q2*plant_l2;
      const double plant_d3 = pc[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x32 = plant_d3*sin_q1_m_q2_p_q3;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x31 = cos_q1_m_q2_p_q3*pc[3*EXO_LANES + l];
      const double x29 = cos_q1_m_q2_p_q3*plant_d3 + pc[25*EXO_LANES + l]*sin_q1_m_q2_p_q3;
      const double x55 = plant_l2*sin_q1_m_q2 + x29;
      const double x60 = on*(pc[10*EXO_LANES + l] + x30*(plant_l1*sin_q1 + x55) + x34*(cos_q1*plant_l1 - x31 - x32 + x54));
      const double plant_q_A1_2 = cos_q2*pc[33*EXO_LANES + l] + par2*sin_q2;
      const double plant_q_A1_3 = cos_q2_m_q3*pc[35*EXO_LANES + l] + par4*sin_q2_m_q3;
      const double q2dot = state[3*EXO_LANES + l];
      const double plant_q_w2 = q1dot - q2dot;
      const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
      const double q3dot = state[5*EXO_LANES + l];
      const double plant_q_w3 = plant_q_w2 + q3dot;
      const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
      const double plant_q_A2_3 = cos_q3*par5 + pc[38*EXO_LANES + l]*sin_q3;
      const double plant_q_wsq1 = q1dot*q1dot;
      const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
      const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
      const double plant_g = pc[4*EXO_LANES + l];
      const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[28*EXO_LANES + l] + pc[43*EXO_LANES + l]*sin_q1_m_q2_p_q3);
      const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[31*EXO_LANES + l] + pc[27*EXO_LANES + l]*sin_q1_m_q2) + plant_q_Gsum3;
      const double plant_q_Gsum1 = plant_g*(cos_q1*pc[30*EXO_LANES + l] + pc[26*EXO_LANES + l]*sin_q1) + plant_q_Gsum2;
      const double ctrl_g = pc[5*EXO_LANES + l];
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
      const double sin_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*sin_qhat3 + cos_qhat3*sin_qhat1_m_qhat2;
      const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
      const double ctrl_qhat_Gsum3 = ctrl_g*(cos_qhat1_m_qhat2_p_qhat3*pc[46*EXO_LANES + l] + pc[61*EXO_LANES + l]*sin_qhat1_m_qhat2_p_qhat3);
      const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*pc[49*EXO_LANES + l] + pc[45*EXO_LANES + l]*sin_qhat1_m_qhat2) + ctrl_qhat_Gsum3;
      const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*pc[48*EXO_LANES + l] + pc[44*EXO_LANES + l]*sin_qhat1) + ctrl_qhat_Gsum2;
      const double q1d_ddot = ref[6*EXO_LANES + l], what1 = state[7*EXO_LANES + l];
      const double x36 = -what1;
      const double x37 = pc[8*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x36);
      const double x38 = -state[6*EXO_LANES + l];
      const double x39 = pc[7*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x38);
      const double x40 = q1d_ddot - x37 - x39;
      const double q2d_ddot = ref[7*EXO_LANES + l], what2 = state[9*EXO_LANES + l];
      const double x6 = -what2;
      const double x41 = pc[14*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x6);
      const double x42 = -state[8*EXO_LANES + l];
      const double x43 = pc[13*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x42);
      const double x44 = q2d_ddot - x41 - x43;
      const double q3d_ddot = ref[8*EXO_LANES + l], what3 = state[11*EXO_LANES + l];
      const double x45 = -what3;
      const double x46 = pc[20*EXO_LANES + l]*(-ref[5*EXO_LANES + l] - x45);
      const double x47 = -state[10*EXO_LANES + l];
      const double x48 = pc[19*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x47);
      const double x49 = q3d_ddot - x46 - x48;
      const double par15 = pc[54*EXO_LANES + l];
      const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
      const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
      const double par16 = pc[55*EXO_LANES + l];
      const double ctrl_qhat_R2_3 = cos_qhat3*pc[57*EXO_LANES + l] + par16*sin_qhat3 + pc[58*EXO_LANES + l];
      const double ctrl_qhat_R1_3 = cos_qhat2_m_qhat3*par15 + ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*pc[47*EXO_LANES + l];
      const double ctrl_qhat_R2_2 = 2*ctrl_qhat_R2_3 + pc[59*EXO_LANES + l];
      const double par13 = pc[52*EXO_LANES + l];
      const double x12 = -ctrl_qhat_R2_3;
      const double ctrl_qhat_R1_2 = cos_qhat2*par13 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + sin_qhat2*pc[50*EXO_LANES + l] + x12;
      const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + pc[60*EXO_LANES + l];
      const double ctrl_qhat_A1_2 = cos_qhat2*pc[51*EXO_LANES + l] + par13*sin_qhat2;
      const double ctrl_qhat_A1_3 = cos_qhat2_m_qhat3*pc[53*EXO_LANES + l] + par15*sin_qhat2_m_qhat3;
      const double ctrl_qhat_w2 = what1 + x6;
      const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
      const double ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
      const double ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
      const double ctrl_qhat_A2_3 = cos_qhat3*par16 + pc[56*EXO_LANES + l]*sin_qhat3;
      const double ctrl_qhat_wsq1 = what1*what1;
      const double ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
      const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
      const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
      const double Mc1_2 = -ctrl_qhat_R1_2;
      const double x19 = pc[9*EXO_LANES + l]*(ctrl_qhat_R1_1*what1 + Mc1_2*what2 + ctrl_qhat_R1_3*what3 - state[12*EXO_LANES + l]);
      const double x61 = ctrl_qhat_R1_1*x40 + Mc1_2*x44 + ctrl_qhat_R1_3*x49 + ctrl_qhat_csum1 - x19;
      const double x62 = ctrl_qhat_Gsum1 + x61;
      const double x63 = -plant_q_Gsum1 - plant_q_csum1 + x60 + x62;
      const double x33 = x31 + x32;
      const double x56 = on*(pc[16*EXO_LANES + l] - x30*x55 + x34*(x33 - x54));
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double Gc_2 = -ctrl_qhat_Gsum2;
      const double x20 = pc[15*EXO_LANES + l]*(Mc1_2*what1 + ctrl_qhat_R2_2*what2 + x12*what3 - state[13*EXO_LANES + l]);
      const double cc_2 = -ctrl_qhat_csum2;
      const double x57 = Mc1_2*x40 + ctrl_qhat_R2_2*x44 + x12*x49 + cc_2 - x20;
      const double x58 = Gc_2 + x57;
      const double x59 = -G_2 - c_2 + x56 + x58;
      const double x35 = on*(pc[22*EXO_LANES + l] + x29*x30 - x33*x34);
      const double Mc3_3 = pc[64*EXO_LANES + l];
      const double x21 = pc[21*EXO_LANES + l]*(ctrl_qhat_R1_3*what1 + x12*what2 + Mc3_3*what3 - state[14*EXO_LANES + l]);
      const double x50 = ctrl_qhat_R1_3*x40 + x12*x44 + Mc3_3*x49 + ctrl_qhat_csum3 - x21;
      const double x51 = ctrl_qhat_Gsum3 + x50;
      const double x52 = -plant_q_Gsum3 - plant_q_csum3 + x35 + x51;
      const double M_x0_1 = M_idet*(x28*x52 + x53*x59 + x63*(plant_q_R2_2*M3_3 - x16));
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double x64 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
      const double M_x0_2 = M_idet*(x52*x64 + x53*x63 + x59*(plant_q_R1_1*M3_3 - x18));
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      const double M_x0_3 = M_idet*(x28*x63 + x52*(plant_q_R1_1*plant_q_R2_2 - x17) + x59*x64);
      dx[5*EXO_LANES + l] = M_x0_3;
      const double x65 = -state[0*EXO_LANES + l] - x38;
      dx[6*EXO_LANES + l] = pc[66*EXO_LANES + l]*x65 - x36;
      const double hgo_uses_tauhat = pc[6*EXO_LANES + l], par24 = pc[65*EXO_LANES + l];
      const double x14 = Mc1_2*Mc1_2;
      const double x15 = ctrl_qhat_R1_3*ctrl_qhat_R1_3;
      const double x13 = x12*x12;
      const double Mc_det = ctrl_qhat_R1_1*ctrl_qhat_R2_2*Mc3_3 - ctrl_qhat_R1_1*x13 + 2*Mc1_2*ctrl_qhat_R1_3*x12 - ctrl_qhat_R2_2*x15 + par24*x14;
      const double Mc_idet = 1.0/Mc_det;
      const double x23 = Mc1_2*x12 - ctrl_qhat_R1_3*ctrl_qhat_R2_2;
      const double x22 = Mc1_2*par24 + ctrl_qhat_R1_3*x12;
      const double x24 = x19*(ctrl_qhat_R2_2*Mc3_3 - x13) + x20*x22 + x21*x23;
      const double Mc_x0_1 = Mc_idet*x24;
      const double Mc_x1_1 = -Mc_idet*x24;
      dx[7*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + pc[67*EXO_LANES + l]*x65 + q1d_ddot - x37 - x39;
      const double x66 = -state[2*EXO_LANES + l] - x42;
      dx[8*EXO_LANES + l] = pc[68*EXO_LANES + l]*x66 - x6;
      const double x25 = -ctrl_qhat_R1_1*x12 + Mc1_2*ctrl_qhat_R1_3;
      const double x26 = x19*x22 + x20*(ctrl_qhat_R1_1*Mc3_3 - x15) + x21*x25;
      const double Mc_x0_2 = Mc_idet*x26;
      const double Mc_x1_2 = -Mc_idet*x26;
      dx[9*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + pc[69*EXO_LANES + l]*x66 + q2d_ddot - x41 - x43;
      const double x67 = -state[4*EXO_LANES + l] - x47;
      dx[10*EXO_LANES + l] = pc[70*EXO_LANES + l]*x67 - x45;
      const double x27 = x19*x23 + x20*x25 + x21*(ctrl_qhat_R1_1*ctrl_qhat_R2_2 - x14);
      const double Mc_x0_3 = Mc_idet*x27;
      const double Mc_x1_3 = -Mc_idet*x27;
      dx[11*EXO_LANES + l] = Mc_x0_3*hgo_uses_tauhat + Mc_x1_3 + pc[71*EXO_LANES + l]*x67 + q3d_ddot - x46 - x48;
      const double ctrl_qhat_tsum3 = -ctrl_qhat_w3*(-ctrl_qhat_A1_3*what1 - ctrl_qhat_A2_3*ctrl_qhat_w2);
      const double ctrl_qhat_tsum2 = ctrl_qhat_tsum3 - ctrl_qhat_w2*(-ctrl_qhat_A1_2*what1 + ctrl_qhat_A2_3*ctrl_qhat_w3);
      const double ctrl_qhat_tsum1 = ctrl_qhat_tsum2 - what1*(ctrl_qhat_A1_2*ctrl_qhat_w2 + ctrl_qhat_A1_3*ctrl_qhat_w3);
      dx[12*EXO_LANES + l] = ctrl_qhat_tsum1 + x19 + x61;
      dx[13*EXO_LANES + l] = -ctrl_qhat_tsum2 + x20 + x57;
      dx[14*EXO_LANES + l] = ctrl_qhat_tsum3 + x21 + x50;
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
      const double M3_3 = pc[69*EXO_LANES + l], par5 = pc[44*EXO_LANES + l];
      const double plant_q_R2_3 = cos_q3*pc[46*EXO_LANES + l] + par5*sin_q3 + pc[47*EXO_LANES + l];
      const double plant_q_R2_2 = pc[48*EXO_LANES + l] + 2*plant_q_R2_3;
      const double x5 = -plant_q_R2_3;
      const double x16 = x5*x5;
      const double par4 = pc[43*EXO_LANES + l];
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double plant_q_R1_3 = cos_q2_m_q3*par4 + plant_q_R2_3 + sin_q2_m_q3*pc[36*EXO_LANES + l];
      const double par2 = pc[41*EXO_LANES + l];
      const double plant_q_R1_2 = cos_q2*par2 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[39*EXO_LANES + l] + x5;
      const double M1_2 = -plant_q_R1_2;
      const double x54 = M1_2*x5 - plant_q_R1_3*plant_q_R2_2;
      const double par23 = pc[70*EXO_LANES + l];
      const double x64 = M1_2*par23 + plant_q_R1_3*x5;
      const double plant_q_R1_1 = pc[49*EXO_LANES + l] + 2*plant_q_R1_2 - plant_q_R2_2;
      const double x17 = M1_2*M1_2;
      const double x18 = plant_q_R1_3*plant_q_R1_3;
      const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x16 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x18 + par23*x17;
      const double M_idet = 1.0/M_det;
      const double friction_fc1 = pc[11*EXO_LANES + l], x55 = pc[31*EXO_LANES + l], plant_l1 = pc[0*EXO_LANES + l];
      const double on = dist_on[l];
      const double q1_del2 = (state[0*EXO_LANES + l] - pc[86*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del2 = (state[2*EXO_LANES + l] - pc[88*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del2 = (state[4*EXO_LANES + l] - pc[90*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x57 = pc[14*EXO_LANES + l]*q1_del2 + pc[22*EXO_LANES + l]*q2_del2 + pc[30*EXO_LANES + l]*q3_del2;
      const double q1_del1 = (state[0*EXO_LANES + l] - pc[85*EXO_LANES + l] * state[1*EXO_LANES + l]);
      const double q2_del1 = (state[2*EXO_LANES + l] - pc[87*EXO_LANES + l] * state[3*EXO_LANES + l]);
      const double q3_del1 = (state[4*EXO_LANES + l] - pc[89*EXO_LANES + l] * state[5*EXO_LANES + l]);
      const double x61 = pc[13*EXO_LANES + l]*q1_del1 + pc[21*EXO_LANES + l]*q2_del1 + pc[29*EXO_LANES + l]*q3_del1;
      const double plant_l2 = pc[1*EXO_LANES + l];
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double x65 = cos_q1_m_q2*plant_l2;
      const double plant_d3 = pc[2*EXO_LANES + l];
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x59 = plant_d3*sin_q1_m_q2_p_q3;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x58 = cos_q1_m_q2_p_q3*pc[3*EXO_LANES + l];
      const double x56 = cos_q1_m_q2_p_q3*plant_d3 + pc[32*EXO_LANES + l]*sin_q1_m_q2_p_q3;
      const double x66 = plant_l2*sin_q1_m_q2 + x56;
      const double x69 = pc[10*EXO_LANES + l] + x57*(plant_l1*sin_q1 + x66) + x61*(cos_q1*plant_l1 - x58 - x59 + x65);
      const double plant_q_A1_2 = cos_q2*pc[40*EXO_LANES + l] + par2*sin_q2;
      const double plant_q_A1_3 = cos_q2_m_q3*pc[42*EXO_LANES + l] + par4*sin_q2_m_q3;
      const double q2dot = state[3*EXO_LANES + l];
      const double plant_q_w2 = q1dot - q2dot;
      const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
      const double q3dot = state[5*EXO_LANES + l];
      const double plant_q_w3 = plant_q_w2 + q3dot;
      const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
      const double plant_q_A2_3 = cos_q3*par5 + pc[45*EXO_LANES + l]*sin_q3;
      const double plant_q_wsq1 = q1dot*q1dot;
      const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
      const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
      const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
      const double plant_g = pc[4*EXO_LANES + l];
      const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[35*EXO_LANES + l] + pc[50*EXO_LANES + l]*sin_q1_m_q2_p_q3);
      const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[38*EXO_LANES + l] + pc[34*EXO_LANES + l]*sin_q1_m_q2) + plant_q_Gsum3;
      const double plant_q_Gsum1 = plant_g*(cos_q1*pc[37*EXO_LANES + l] + pc[33*EXO_LANES + l]*sin_q1) + plant_q_Gsum2;
      const double ctrl_g = pc[5*EXO_LANES + l];
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
      const double sin_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*sin_qhat3 + cos_qhat3*sin_qhat1_m_qhat2;
      const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
      const double ctrl_qhat_Gsum3 = ctrl_g*(cos_qhat1_m_qhat2_p_qhat3*pc[53*EXO_LANES + l] + pc[68*EXO_LANES + l]*sin_qhat1_m_qhat2_p_qhat3);
      const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*pc[56*EXO_LANES + l] + pc[52*EXO_LANES + l]*sin_qhat1_m_qhat2) + ctrl_qhat_Gsum3;
      const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*pc[55*EXO_LANES + l] + pc[51*EXO_LANES + l]*sin_qhat1) + ctrl_qhat_Gsum2;
      const double q1d_ddot = ref[6*EXO_LANES + l], what1 = state[7*EXO_LANES + l];
      const double x20 = -what1;
      const double x21 = pc[8*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x20);
      const double x22 = -state[6*EXO_LANES + l];
      const double x23 = pc[7*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x22);
      const double x24 = q1d_ddot - x21 - x23;
      const double q2d_ddot = ref[7*EXO_LANES + l], what2 = state[9*EXO_LANES + l];
      const double x6 = -what2;
      const double x25 = pc[16*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x6);
      const double x26 = -state[8*EXO_LANES + l];
      const double x27 = pc[15*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x26);
      const double x28 = q2d_ddot - x25 - x27;
      const double q3d_ddot = ref[8*EXO_LANES + l], what3 = state[11*EXO_LANES + l];
      const double x29 = -what3;
      const double x30 = pc[24*EXO_LANES + l]*(-ref[5*EXO_LANES + l] - x29);
      const double x31 = -state[10*EXO_LANES + l];
      const double x32 = pc[23*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x31);
      const double x33 = q3d_ddot - x30 - x32;
      const double par15 = pc[61*EXO_LANES + l];
      const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
      const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
      const double par16 = pc[62*EXO_LANES + l];
      const double ctrl_qhat_R2_3 = cos_qhat3*pc[64*EXO_LANES + l] + par16*sin_qhat3 + pc[65*EXO_LANES + l];
      const double ctrl_qhat_R1_3 = cos_qhat2_m_qhat3*par15 + ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*pc[54*EXO_LANES + l];
      const double ctrl_qhat_R2_2 = 2*ctrl_qhat_R2_3 + pc[66*EXO_LANES + l];
      const double par13 = pc[59*EXO_LANES + l];
      const double x12 = -ctrl_qhat_R2_3;
      const double ctrl_qhat_R1_2 = cos_qhat2*par13 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + sin_qhat2*pc[57*EXO_LANES + l] + x12;
      const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + pc[67*EXO_LANES + l];
      const double ctrl_qhat_A1_2 = cos_qhat2*pc[58*EXO_LANES + l] + par13*sin_qhat2;
      const double ctrl_qhat_A1_3 = cos_qhat2_m_qhat3*pc[60*EXO_LANES + l] + par15*sin_qhat2_m_qhat3;
      const double ctrl_qhat_w2 = what1 + x6;
      const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
      const double ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
      const double ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
      const double ctrl_qhat_A2_3 = cos_qhat3*par16 + pc[63*EXO_LANES + l]*sin_qhat3;
      const double ctrl_qhat_wsq1 = what1*what1;
      const double ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
      const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
      const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
      const double Mc1_2 = -ctrl_qhat_R1_2;
      const double x19 = pc[9*EXO_LANES + l]*(ctrl_qhat_R1_1*what1 + Mc1_2*what2 + ctrl_qhat_R1_3*what3 - state[12*EXO_LANES + l]);
      const double x34 = ctrl_qhat_R1_1*x24 + Mc1_2*x28 + ctrl_qhat_R1_3*x33 + ctrl_qhat_csum1 - x19;
      const double x35 = ctrl_qhat_Gsum1 + x34;
      const double x36 = fmin(fmax(x35, pc[73*EXO_LANES + l]), pc[12*EXO_LANES + l]);
      const double x37 = -x36;
      const double x70 = -plant_q_Gsum1 - plant_q_csum1 + on*x69 + pc[74*EXO_LANES + l]*q1dot - x37 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x55)
      ));
      const double friction_fc2 = pc[19*EXO_LANES + l];
      const double x60 = x58 + x59;
      const double x67 = pc[18*EXO_LANES + l] - x57*x66 + x61*(x60 - x65);
      const double c_2 = -plant_q_csum2;
      const double G_2 = -plant_q_Gsum2;
      const double Gc_2 = -ctrl_qhat_Gsum2;
      const double x38 = pc[17*EXO_LANES + l]*(Mc1_2*what1 + ctrl_qhat_R2_2*what2 + x12*what3 - state[13*EXO_LANES + l]);
      const double cc_2 = -ctrl_qhat_csum2;
      const double x39 = Mc1_2*x24 + ctrl_qhat_R2_2*x28 + x12*x33 + cc_2 - x38;
      const double x40 = Gc_2 + x39;
      const double x41 = fmin(fmax(x40, pc[75*EXO_LANES + l]), pc[20*EXO_LANES + l]);
      const double x42 = -x41;
      const double x68 = -G_2 - c_2 + on*x67 + pc[76*EXO_LANES + l]*q2dot - x42 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x55)
      ));
      const double friction_fc3 = pc[27*EXO_LANES + l];
      const double x62 = pc[26*EXO_LANES + l] + x56*x57 - x60*x61;
      const double Mc3_3 = pc[71*EXO_LANES + l];
      const double x43 = pc[25*EXO_LANES + l]*(ctrl_qhat_R1_3*what1 + x12*what2 + Mc3_3*what3 - state[14*EXO_LANES + l]);
      const double x50 = ctrl_qhat_R1_3*x24 + x12*x28 + Mc3_3*x33 + ctrl_qhat_csum3 - x43;
      const double x51 = ctrl_qhat_Gsum3 + x50;
      const double x52 = fmin(fmax(x51, pc[77*EXO_LANES + l]), pc[28*EXO_LANES + l]);
      const double x53 = -x52;
      const double x63 = -plant_q_Gsum3 - plant_q_csum3 + on*x62 + pc[78*EXO_LANES + l]*q3dot - x53 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x55)
      ));
      const double M_x0_1 = M_idet*(x54*x63 + x64*x68 + x70*(plant_q_R2_2*M3_3 - x16));
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      const double x71 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
      const double M_x0_2 = M_idet*(x63*x71 + x64*x70 + x68*(plant_q_R1_1*M3_3 - x18));
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      const double M_x0_3 = M_idet*(x54*x70 + x63*(plant_q_R1_1*plant_q_R2_2 - x17) + x68*x71);
      dx[5*EXO_LANES + l] = M_x0_3;
      const double x75 = -state[0*EXO_LANES + l] - x22;
      dx[6*EXO_LANES + l] = pc[79*EXO_LANES + l]*x75 - x20;
      const double hgo_uses_tauhat = pc[6*EXO_LANES + l];
      const double x45 = Mc1_2*x12 - ctrl_qhat_R1_3*ctrl_qhat_R2_2;
      const double par24 = pc[72*EXO_LANES + l];
      const double x44 = Mc1_2*par24 + ctrl_qhat_R1_3*x12;
      const double x13 = x12*x12;
      const double x46 = ctrl_qhat_R2_2*Mc3_3 - x13;
      const double x14 = Mc1_2*Mc1_2;
      const double x15 = ctrl_qhat_R1_3*ctrl_qhat_R1_3;
      const double Mc_det = ctrl_qhat_R1_1*ctrl_qhat_R2_2*Mc3_3 - ctrl_qhat_R1_1*x13 + 2*Mc1_2*ctrl_qhat_R1_3*x12 - ctrl_qhat_R2_2*x15 + par24*x14;
      const double Mc_idet = 1.0/Mc_det;
      const double Mc_x0_1 = Mc_idet*(x19*x46 + x38*x44 + x43*x45);
      const double excess1 = x35 + x37;
      const double x74 = -excess1 - x19;
      const double excess2 = x40 + x42;
      const double x72 = -excess2 - x38;
      const double excess3 = x51 + x53;
      const double x73 = -excess3 - x43;
      const double Mc_x1_1 = Mc_idet*(x44*x72 + x45*x73 + x46*x74);
      dx[7*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + pc[80*EXO_LANES + l]*x75 + q1d_ddot - x21 - x23;
      const double x76 = -state[2*EXO_LANES + l] - x26;
      dx[8*EXO_LANES + l] = pc[81*EXO_LANES + l]*x76 - x6;
      const double x47 = -ctrl_qhat_R1_1*x12 + Mc1_2*ctrl_qhat_R1_3;
      const double x48 = ctrl_qhat_R1_1*Mc3_3 - x15;
      const double Mc_x0_2 = Mc_idet*(x19*x44 + x38*x48 + x43*x47);
      const double Mc_x1_2 = Mc_idet*(x44*x74 + x47*x73 + x48*x72);
      dx[9*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + pc[82*EXO_LANES + l]*x76 + q2d_ddot - x25 - x27;
      const double x77 = -state[4*EXO_LANES + l] - x31;
      dx[10*EXO_LANES + l] = pc[83*EXO_LANES + l]*x77 - x29;
      const double x49 = ctrl_qhat_R1_1*ctrl_qhat_R2_2 - x14;
      const double Mc_x0_3 = Mc_idet*(x19*x45 + x38*x47 + x43*x49);
      const double Mc_x1_3 = Mc_idet*(x45*x74 + x47*x72 + x49*x73);
      dx[11*EXO_LANES + l] = Mc_x0_3*hgo_uses_tauhat + Mc_x1_3 + pc[84*EXO_LANES + l]*x77 + q3d_ddot - x30 - x32;
      const double ctrl_qhat_tsum3 = -ctrl_qhat_w3*(-ctrl_qhat_A1_3*what1 - ctrl_qhat_A2_3*ctrl_qhat_w2);
      const double ctrl_qhat_tsum2 = ctrl_qhat_tsum3 - ctrl_qhat_w2*(-ctrl_qhat_A1_2*what1 + ctrl_qhat_A2_3*ctrl_qhat_w3);
      const double ctrl_qhat_tsum1 = ctrl_qhat_tsum2 - what1*(ctrl_qhat_A1_2*ctrl_qhat_w2 + ctrl_qhat_A1_3*ctrl_qhat_w3);
      dx[12*EXO_LANES + l] = ctrl_qhat_tsum1 - excess1 + x19 + x34;
      dx[13*EXO_LANES + l] = -ctrl_qhat_tsum2 - excess2 + x38 + x39;
      dx[14*EXO_LANES + l] = ctrl_qhat_tsum3 - excess3 + x43 + x50;
   }
}
