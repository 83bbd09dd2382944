/* Model exo3 (hip, knee and ankle: the paper's leg with a Winter-scaled foot) of models/exo3.toml: closed loops, structure of arrays (batches).
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#include <math.h>

#include "exo3_lanes.h"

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
void exo3_lanes_nominal_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_d1 = p[6*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_m3 = p[2*EXO_LANES + l], plant_l1 = p[3*EXO_LANES + l];
      const double x0 = plant_l1*plant_l1;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double x1 = cos_q2*plant_l1;
      const double plant_d2 = p[7*EXO_LANES + l];
      const double x2 = plant_d2*plant_m2;
      const double x3 = x1*x2;
      const double plant_l2 = p[4*EXO_LANES + l];
      const double x4 = plant_l2*plant_m3;
      const double x5 = x1*x4;
      const double sin_q3 = trig[4*EXO_LANES + l], plant_d3 = p[8*EXO_LANES + l];
      const double x8 = plant_d3*x4;
      const double x9 = sin_q3*x8;
      const double x10 = p[11*EXO_LANES + l] + plant_m3*(plant_d3*plant_d3);
      const double x11 = p[10*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
      const double x6 = plant_d3*plant_l1*plant_m3;
      const double cos_q3 = trig[5*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double x7 = sin_q2_m_q3*x6;
      const double M1_1 = p[9*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = -x11 - x3 - x5 - x7;
      const double M_L2_1 = M1_2*M_iD1;
      const double x12 = x10 - x9;
      const double M1_3 = x12 + x7;
      const double M_L3_1 = M1_3*M_iD1;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double x41 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double x60 = p[48*EXO_LANES + l]*(q1 - q1dot*p[54*EXO_LANES + l]) + p[50*EXO_LANES + l]*(q2 - q2dot*p[56*EXO_LANES + l]) + p[52*EXO_LANES + l]*(q3 - q3dot*p[58*EXO_LANES + l]);
      const double x61 = p[47*EXO_LANES + l]*(q1 - q1dot*p[53*EXO_LANES + l]) + p[49*EXO_LANES + l]*(q2 - q2dot*p[55*EXO_LANES + l]) + p[51*EXO_LANES + l]*(q3 - q3dot*p[57*EXO_LANES + l]);
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x62 = plant_d3*sin_q1_m_q2_p_q3;
      const double x63 = cos_q1_m_q2*plant_l2 - x62;
      const double x45 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x43 = cos_q1_m_q2_p_q3*plant_d3;
      const double x59 = x43 + x45;
      const double x64 = on*(p[59*EXO_LANES + l] + x60*(x41 + x59) + x61*(cos_q1*plant_l1 + x63));
      const double x27 = q2dot*q2dot;
      const double x29 = q3dot*q3dot;
      const double x30 = 2*q1dot;
      const double x31 = q3dot*x30;
      const double x32 = plant_l1*sin_q2;
      const double x33 = q2dot*x30;
      const double x34 = x32*x33;
      const double x35 = cos_q3*x8;
      const double x36 = 2*q2dot*q3dot;
      const double x37 = x29*x35 + x31*x35 - x35*x36;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double x28 = cos_q2_m_q3*x6;
      const double c_1 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q2dot + 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q2dot*q3dot + plant_d2*plant_l1*plant_m2*sin_q2*x27 + plant_l1*plant_l2*plant_m3*sin_q2*x27 - x2*x34 - x27*x28 - x28*x29 - x28*x31 - x34*x4 - x37;
      const double plant_g = p[12*EXO_LANES + l];
      const double x42 = plant_g*plant_m3;
      const double x44 = x42*x43;
      const double x46 = plant_g*sin_q1_m_q2*x2 + x42*x45 + x44;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x41 + x41*x42 + x46;
      const double x65 = -p[29*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q1dot) - p[26*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) + ref[6*EXO_LANES + l];
      const double x66 = -p[30*EXO_LANES + l]*(-ref[4*EXO_LANES + l] + q2dot) - p[27*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) + ref[7*EXO_LANES + l];
      const double x67 = -p[31*EXO_LANES + l]*(-ref[5*EXO_LANES + l] + q3dot) - p[28*EXO_LANES + l]*(q3 - ref[2*EXO_LANES + l]) + ref[8*EXO_LANES + l];
      const double ctrl_d1 = p[19*EXO_LANES + l], ctrl_m1 = p[13*EXO_LANES + l], ctrl_m2 = p[14*EXO_LANES + l];
      const double ctrl_m3 = p[15*EXO_LANES + l], ctrl_l1 = p[16*EXO_LANES + l];
      const double x13 = ctrl_l1*ctrl_l1;
      const double x14 = cos_q2*ctrl_l1;
      const double ctrl_d2 = p[20*EXO_LANES + l];
      const double x15 = ctrl_d2*ctrl_m2;
      const double x16 = x14*x15;
      const double ctrl_l2 = p[17*EXO_LANES + l];
      const double x17 = ctrl_l2*ctrl_m3;
      const double x18 = x14*x17;
      const double ctrl_d3 = p[21*EXO_LANES + l];
      const double x22 = ctrl_d3*x17;
      const double x23 = sin_q3*x22;
      const double x24 = p[24*EXO_LANES + l] + ctrl_m3*(ctrl_d3*ctrl_d3);
      const double x25 = p[23*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x23 + x24;
      const double x19 = ctrl_d3*ctrl_m3;
      const double x20 = ctrl_l1*x19;
      const double x21 = sin_q2_m_q3*x20;
      const double Mc1_1 = p[22*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x13 + ctrl_m3*x13 + 2*x16 + 2*x18 + 2*x21 + x25;
      const double Mc1_2 = -x16 - x18 - x21 - x25;
      const double x26 = -x23 + x24;
      const double Mc1_3 = x21 + x26;
      const double x48 = ctrl_l1*sin_q2;
      const double x49 = x33*x48;
      const double x50 = cos_q3*x22;
      const double x51 = x29*x50 + x31*x50 - x36*x50;
      const double x47 = cos_q2_m_q3*x20;
      const double cc_1 = 2*cos_q2_m_q3*ctrl_d3*ctrl_l1*ctrl_m3*q1dot*q2dot + 2*cos_q2_m_q3*ctrl_d3*ctrl_l1*ctrl_m3*q2dot*q3dot + ctrl_d2*ctrl_l1*ctrl_m2*sin_q2*x27 + ctrl_l1*ctrl_l2*ctrl_m3*sin_q2*x27 - x15*x49 - x17*x49 - x27*x47 - x29*x47 - x31*x47 - x51;
      const double ctrl_g = p[25*EXO_LANES + l];
      const double x54 = ctrl_g*sin_q1;
      const double x55 = ctrl_l1*x54;
      const double x57 = ctrl_g*sin_q1_m_q2;
      const double x56 = cos_q1_m_q2_p_q3*ctrl_g*x19;
      const double x58 = x15*x57 + x17*x57 + x56;
      const double Gc_1 = ctrl_d1*ctrl_m1*x54 + ctrl_m2*x55 + ctrl_m3*x55 + x58;
      const double x68 = Gc_1 + Mc1_1*x65 + Mc1_2*x66 + Mc1_3*x67 + cc_1;
      const double M_y0_1 = -G_1 - c_1 + x64 + x68;
      const double M2_3 = -x12;
      const double M_U3_2 = M2_3 - M_L3_1*M1_2;
      const double M_D2 = x11 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double M_L3_2 = M_U3_2*M_iD2;
      const double M_D3 = x10 - M_L3_1*M1_3 - M_L3_2*M_U3_2;
      const double M_iD3 = 1.0/M_D3;
      const double x71 = on*(p[61*EXO_LANES + l] + x43*x60 - x61*x62);
      const double x38 = q1dot*q1dot;
      const double x40 = x28*x38;
      const double c_3 = x27*x35 - x33*x35 + x35*x38 + x40;
      const double Mc2_3 = -x26;
      const double x53 = x38*x47;
      const double cc_3 = x27*x50 - x33*x50 + x38*x50 + x53;
      const double x72 = x56 + Mc1_3*x65 + Mc2_3*x66 + x24*x67 + cc_3;
      const double x69 = on*(p[60*EXO_LANES + l] - x59*x60 - x61*x63);
      const double x39 = x32*x38;
      const double c_2 = x2*x39 + x37 + x39*x4 - x40;
      const double G_2 = -x46;
      const double x52 = x38*x48;
      const double cc_2 = x15*x52 + x17*x52 + x51 - x53;
      const double Gc_2 = -x58;
      const double x70 = Gc_2 + Mc1_2*x65 + x25*x66 + Mc2_3*x67 + cc_2;
      const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 + x69 + x70;
      const double M_y0_3 = -x44 - M_L3_1*M_y0_1 - M_L3_2*M_y0_2 - c_3 + x71 + x72;
      const double M_x0_3 = M_iD3*M_y0_3;
      const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = M_x0_3;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.1: flatness law (18-19) without DO
 *   in[6]: q1, q1dot, q2, q2dot, q3, q3dot
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot
 */
void exo3_lanes_nominal_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_d1 = p[6*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_m3 = p[2*EXO_LANES + l], plant_l1 = p[3*EXO_LANES + l];
      const double x0 = plant_l1*plant_l1;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double x1 = cos_q2*plant_l1;
      const double plant_d2 = p[7*EXO_LANES + l];
      const double x2 = plant_d2*plant_m2;
      const double x3 = x1*x2;
      const double plant_l2 = p[4*EXO_LANES + l];
      const double x4 = plant_l2*plant_m3;
      const double x5 = x1*x4;
      const double sin_q3 = trig[4*EXO_LANES + l], plant_d3 = p[8*EXO_LANES + l];
      const double x8 = plant_d3*x4;
      const double x9 = sin_q3*x8;
      const double x10 = p[11*EXO_LANES + l] + plant_m3*(plant_d3*plant_d3);
      const double x11 = p[10*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
      const double x6 = plant_d3*plant_l1*plant_m3;
      const double cos_q3 = trig[5*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double x7 = sin_q2_m_q3*x6;
      const double M1_1 = p[9*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = -x11 - x3 - x5 - x7;
      const double M_L2_1 = M1_2*M_iD1;
      const double x12 = x10 - x9;
      const double M1_3 = x12 + x7;
      const double M_L3_1 = M1_3*M_iD1;
      const double friction_fc1 = p[66*EXO_LANES + l], on = dist_on[l];
      const double x59 = 1.0/p[69*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x41 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double x61 = p[48*EXO_LANES + l]*(q1 - q1dot*p[54*EXO_LANES + l]) + p[50*EXO_LANES + l]*(q2 - q2dot*p[56*EXO_LANES + l]) + p[52*EXO_LANES + l]*(q3 - q3dot*p[58*EXO_LANES + l]);
      const double x62 = p[47*EXO_LANES + l]*(q1 - q1dot*p[53*EXO_LANES + l]) + p[49*EXO_LANES + l]*(q2 - q2dot*p[55*EXO_LANES + l]) + p[51*EXO_LANES + l]*(q3 - q3dot*p[57*EXO_LANES + l]);
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x63 = plant_d3*sin_q1_m_q2_p_q3;
      const double x64 = cos_q1_m_q2*plant_l2 - x63;
      const double x45 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x43 = cos_q1_m_q2_p_q3*plant_d3;
      const double x60 = x43 + x45;
      const double x65 = p[59*EXO_LANES + l] + x61*(x41 + x60) + x62*(cos_q1*plant_l1 + x64);
      const double x27 = q2dot*q2dot;
      const double x29 = q3dot*q3dot;
      const double x30 = 2*q1dot;
      const double x31 = q3dot*x30;
      const double x32 = plant_l1*sin_q2;
      const double x33 = q2dot*x30;
      const double x34 = x32*x33;
      const double x35 = cos_q3*x8;
      const double x36 = 2*q2dot*q3dot;
      const double x37 = x29*x35 + x31*x35 - x35*x36;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double x28 = cos_q2_m_q3*x6;
      const double c_1 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q2dot + 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q2dot*q3dot + plant_d2*plant_l1*plant_m2*sin_q2*x27 + plant_l1*plant_l2*plant_m3*sin_q2*x27 - x2*x34 - x27*x28 - x28*x29 - x28*x31 - x34*x4 - x37;
      const double plant_g = p[12*EXO_LANES + l];
      const double x42 = plant_g*plant_m3;
      const double x44 = x42*x43;
      const double x46 = plant_g*sin_q1_m_q2*x2 + x42*x45 + x44;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x41 + x41*x42 + x46;
      const double tau_max1 = p[70*EXO_LANES + l];
      const double x66 = -p[29*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q1dot) - p[26*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) + ref[6*EXO_LANES + l];
      const double x67 = -p[30*EXO_LANES + l]*(-ref[4*EXO_LANES + l] + q2dot) - p[27*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) + ref[7*EXO_LANES + l];
      const double x68 = -p[31*EXO_LANES + l]*(-ref[5*EXO_LANES + l] + q3dot) - p[28*EXO_LANES + l]*(q3 - ref[2*EXO_LANES + l]) + ref[8*EXO_LANES + l];
      const double ctrl_d1 = p[19*EXO_LANES + l], ctrl_m1 = p[13*EXO_LANES + l], ctrl_m2 = p[14*EXO_LANES + l];
      const double ctrl_m3 = p[15*EXO_LANES + l], ctrl_l1 = p[16*EXO_LANES + l];
      const double x13 = ctrl_l1*ctrl_l1;
      const double x14 = cos_q2*ctrl_l1;
      const double ctrl_d2 = p[20*EXO_LANES + l];
      const double x15 = ctrl_d2*ctrl_m2;
      const double x16 = x14*x15;
      const double ctrl_l2 = p[17*EXO_LANES + l];
      const double x17 = ctrl_l2*ctrl_m3;
      const double x18 = x14*x17;
      const double ctrl_d3 = p[21*EXO_LANES + l];
      const double x22 = ctrl_d3*x17;
      const double x23 = sin_q3*x22;
      const double x24 = p[24*EXO_LANES + l] + ctrl_m3*(ctrl_d3*ctrl_d3);
      const double x25 = p[23*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x23 + x24;
      const double x19 = ctrl_d3*ctrl_m3;
      const double x20 = ctrl_l1*x19;
      const double x21 = sin_q2_m_q3*x20;
      const double Mc1_1 = p[22*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x13 + ctrl_m3*x13 + 2*x16 + 2*x18 + 2*x21 + x25;
      const double Mc1_2 = -x16 - x18 - x21 - x25;
      const double x26 = -x23 + x24;
      const double Mc1_3 = x21 + x26;
      const double x48 = ctrl_l1*sin_q2;
      const double x49 = x33*x48;
      const double x50 = cos_q3*x22;
      const double x51 = x29*x50 + x31*x50 - x36*x50;
      const double x47 = cos_q2_m_q3*x20;
      const double cc_1 = 2*cos_q2_m_q3*ctrl_d3*ctrl_l1*ctrl_m3*q1dot*q2dot + 2*cos_q2_m_q3*ctrl_d3*ctrl_l1*ctrl_m3*q2dot*q3dot + ctrl_d2*ctrl_l1*ctrl_m2*sin_q2*x27 + ctrl_l1*ctrl_l2*ctrl_m3*sin_q2*x27 - x15*x49 - x17*x49 - x27*x47 - x29*x47 - x31*x47 - x51;
      const double ctrl_g = p[25*EXO_LANES + l];
      const double x54 = ctrl_g*sin_q1;
      const double x55 = ctrl_l1*x54;
      const double x57 = ctrl_g*sin_q1_m_q2;
      const double x56 = cos_q1_m_q2_p_q3*ctrl_g*x19;
      const double x58 = x15*x57 + x17*x57 + x56;
      const double Gc_1 = ctrl_d1*ctrl_m1*x54 + ctrl_m2*x55 + ctrl_m3*x55 + x58;
      const double x69 = fmin(fmax(Gc_1 + Mc1_1*x66 + Mc1_2*x67 + Mc1_3*x68 + cc_1, -tau_max1), tau_max1);
      const double M_y0_1 = -G_1 - c_1 - p[63*EXO_LANES + l]*q1dot + on*x65 + x69 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x59)
      ));
      const double M2_3 = -x12;
      const double M_U3_2 = M2_3 - M_L3_1*M1_2;
      const double M_D2 = x11 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double M_L3_2 = M_U3_2*M_iD2;
      const double M_D3 = x10 - M_L3_1*M1_3 - M_L3_2*M_U3_2;
      const double M_iD3 = 1.0/M_D3;
      const double friction_fc3 = p[68*EXO_LANES + l];
      const double x72 = p[61*EXO_LANES + l] + x43*x61 - x62*x63;
      const double x38 = q1dot*q1dot;
      const double x40 = x28*x38;
      const double c_3 = x27*x35 - x33*x35 + x35*x38 + x40;
      const double tau_max3 = p[72*EXO_LANES + l];
      const double Mc2_3 = -x26;
      const double x53 = x38*x47;
      const double cc_3 = x27*x50 - x33*x50 + x38*x50 + x53;
      const double x73 = fmin(fmax(x56 + Mc1_3*x66 + Mc2_3*x67 + x24*x68 + cc_3, -tau_max3), tau_max3);
      const double friction_fc2 = p[67*EXO_LANES + l];
      const double x70 = p[60*EXO_LANES + l] - x60*x61 - x62*x64;
      const double x39 = x32*x38;
      const double c_2 = x2*x39 + x37 + x39*x4 - x40;
      const double G_2 = -x46;
      const double tau_max2 = p[71*EXO_LANES + l];
      const double x52 = x38*x48;
      const double cc_2 = x15*x52 + x17*x52 + x51 - x53;
      const double Gc_2 = -x58;
      const double x71 = fmin(fmax(Gc_2 + Mc1_2*x66 + x25*x67 + Mc2_3*x68 + cc_2, -tau_max2), tau_max2);
      const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 - p[64*EXO_LANES + l]*q2dot + on*x70 + x71 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x59)
      ));
      const double M_y0_3 = -x44 - M_L3_1*M_y0_1 - M_L3_2*M_y0_2 - c_3 - p[65*EXO_LANES + l]*q3dot + on*x72 + x73 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x59)
      ));
      const double M_x0_3 = M_iD3*M_y0_3;
      const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = M_x0_3;
   }
}

/* closed loop, section 6.2: flatness law with DO (12), full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, z1, z2, z3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dz1, dz2, dz3
 */
void exo3_lanes_do_full_state_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_d1 = p[6*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_m3 = p[2*EXO_LANES + l], plant_l1 = p[3*EXO_LANES + l];
      const double x0 = plant_l1*plant_l1;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double x1 = cos_q2*plant_l1;
      const double plant_d2 = p[7*EXO_LANES + l];
      const double x2 = plant_d2*plant_m2;
      const double x3 = x1*x2;
      const double plant_l2 = p[4*EXO_LANES + l];
      const double x4 = plant_l2*plant_m3;
      const double x5 = x1*x4;
      const double sin_q3 = trig[4*EXO_LANES + l], plant_d3 = p[8*EXO_LANES + l];
      const double x8 = plant_d3*x4;
      const double x9 = sin_q3*x8;
      const double x10 = p[11*EXO_LANES + l] + plant_m3*(plant_d3*plant_d3);
      const double x11 = p[10*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
      const double x6 = plant_d3*plant_l1*plant_m3;
      const double cos_q3 = trig[5*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double x7 = sin_q2_m_q3*x6;
      const double M1_1 = p[9*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = -x11 - x3 - x5 - x7;
      const double M_L2_1 = M1_2*M_iD1;
      const double x12 = x10 - x9;
      const double M1_3 = x12 + x7;
      const double M_L3_1 = M1_3*M_iD1;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double x41 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double x60 = p[48*EXO_LANES + l]*(q1 - q1dot*p[54*EXO_LANES + l]) + p[50*EXO_LANES + l]*(q2 - q2dot*p[56*EXO_LANES + l]) + p[52*EXO_LANES + l]*(q3 - q3dot*p[58*EXO_LANES + l]);
      const double x61 = p[47*EXO_LANES + l]*(q1 - q1dot*p[53*EXO_LANES + l]) + p[49*EXO_LANES + l]*(q2 - q2dot*p[55*EXO_LANES + l]) + p[51*EXO_LANES + l]*(q3 - q3dot*p[57*EXO_LANES + l]);
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x62 = plant_d3*sin_q1_m_q2_p_q3;
      const double x63 = cos_q1_m_q2*plant_l2 - x62;
      const double x45 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x43 = cos_q1_m_q2_p_q3*plant_d3;
      const double x59 = x43 + x45;
      const double x64 = on*(p[59*EXO_LANES + l] + x60*(x41 + x59) + x61*(cos_q1*plant_l1 + x63));
      const double x27 = q2dot*q2dot;
      const double x29 = q3dot*q3dot;
      const double x30 = 2*q1dot;
      const double x31 = q3dot*x30;
      const double x32 = plant_l1*sin_q2;
      const double x33 = q2dot*x30;
      const double x34 = x32*x33;
      const double x35 = cos_q3*x8;
      const double x36 = 2*q2dot*q3dot;
      const double x37 = x29*x35 + x31*x35 - x35*x36;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double x28 = cos_q2_m_q3*x6;
      const double c_1 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q2dot + 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q2dot*q3dot + plant_d2*plant_l1*plant_m2*sin_q2*x27 + plant_l1*plant_l2*plant_m3*sin_q2*x27 - x2*x34 - x27*x28 - x28*x29 - x28*x31 - x34*x4 - x37;
      const double plant_g = p[12*EXO_LANES + l];
      const double x42 = plant_g*plant_m3;
      const double x44 = x42*x43;
      const double x46 = plant_g*sin_q1_m_q2*x2 + x42*x45 + x44;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x41 + x41*x42 + x46;
      const double alpha1 = p[32*EXO_LANES + l];
      const double x65 = alpha1*q1dot + state[6*EXO_LANES + l];
      const double x66 = -p[29*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q1dot) - p[26*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) + ref[6*EXO_LANES + l] - x65;
      const double alpha2 = p[33*EXO_LANES + l];
      const double x67 = alpha2*q2dot + state[7*EXO_LANES + l];
      const double x68 = -p[30*EXO_LANES + l]*(-ref[4*EXO_LANES + l] + q2dot) - p[27*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) + ref[7*EXO_LANES + l] - x67;
      const double alpha3 = p[34*EXO_LANES + l];
      const double x69 = alpha3*q3dot + state[8*EXO_LANES + l];
      const double x70 = -p[31*EXO_LANES + l]*(-ref[5*EXO_LANES + l] + q3dot) - p[28*EXO_LANES + l]*(q3 - ref[2*EXO_LANES + l]) + ref[8*EXO_LANES + l] - x69;
      const double ctrl_d1 = p[19*EXO_LANES + l], ctrl_m1 = p[13*EXO_LANES + l], ctrl_m2 = p[14*EXO_LANES + l];
      const double ctrl_m3 = p[15*EXO_LANES + l], ctrl_l1 = p[16*EXO_LANES + l];
      const double x13 = ctrl_l1*ctrl_l1;
      const double x14 = cos_q2*ctrl_l1;
      const double ctrl_d2 = p[20*EXO_LANES + l];
      const double x15 = ctrl_d2*ctrl_m2;
      const double x16 = x14*x15;
      const double ctrl_l2 = p[17*EXO_LANES + l];
      const double x17 = ctrl_l2*ctrl_m3;
      const double x18 = x14*x17;
      const double ctrl_d3 = p[21*EXO_LANES + l];
      const double x22 = ctrl_d3*x17;
      const double x23 = sin_q3*x22;
      const double x24 = p[24*EXO_LANES + l] + ctrl_m3*(ctrl_d3*ctrl_d3);
      const double x25 = p[23*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x23 + x24;
      const double x19 = ctrl_d3*ctrl_m3;
      const double x20 = ctrl_l1*x19;
      const double x21 = sin_q2_m_q3*x20;
      const double Mc1_1 = p[22*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x13 + ctrl_m3*x13 + 2*x16 + 2*x18 + 2*x21 + x25;
      const double Mc1_2 = -x16 - x18 - x21 - x25;
      const double x26 = -x23 + x24;
      const double Mc1_3 = x21 + x26;
      const double x48 = ctrl_l1*sin_q2;
      const double x49 = x33*x48;
      const double x50 = cos_q3*x22;
      const double x51 = x29*x50 + x31*x50 - x36*x50;
      const double x47 = cos_q2_m_q3*x20;
      const double cc_1 = 2*cos_q2_m_q3*ctrl_d3*ctrl_l1*ctrl_m3*q1dot*q2dot + 2*cos_q2_m_q3*ctrl_d3*ctrl_l1*ctrl_m3*q2dot*q3dot + ctrl_d2*ctrl_l1*ctrl_m2*sin_q2*x27 + ctrl_l1*ctrl_l2*ctrl_m3*sin_q2*x27 - x15*x49 - x17*x49 - x27*x47 - x29*x47 - x31*x47 - x51;
      const double ctrl_g = p[25*EXO_LANES + l];
      const double x54 = ctrl_g*sin_q1;
      const double x55 = ctrl_l1*x54;
      const double x57 = ctrl_g*sin_q1_m_q2;
      const double x56 = cos_q1_m_q2_p_q3*ctrl_g*x19;
      const double x58 = x15*x57 + x17*x57 + x56;
      const double Gc_1 = ctrl_d1*ctrl_m1*x54 + ctrl_m2*x55 + ctrl_m3*x55 + x58;
      const double x71 = Gc_1 + Mc1_1*x66 + Mc1_2*x68 + Mc1_3*x70 + cc_1;
      const double M_y0_1 = -G_1 - c_1 + x64 + x71;
      const double M2_3 = -x12;
      const double M_U3_2 = M2_3 - M_L3_1*M1_2;
      const double M_D2 = x11 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double M_L3_2 = M_U3_2*M_iD2;
      const double M_D3 = x10 - M_L3_1*M1_3 - M_L3_2*M_U3_2;
      const double M_iD3 = 1.0/M_D3;
      const double x74 = on*(p[61*EXO_LANES + l] + x43*x60 - x61*x62);
      const double x38 = q1dot*q1dot;
      const double x40 = x28*x38;
      const double c_3 = x27*x35 - x33*x35 + x35*x38 + x40;
      const double Mc2_3 = -x26;
      const double x53 = x38*x47;
      const double cc_3 = x27*x50 - x33*x50 + x38*x50 + x53;
      const double x75 = x56 + Mc1_3*x66 + Mc2_3*x68 + x24*x70 + cc_3;
      const double x72 = on*(p[60*EXO_LANES + l] - x59*x60 - x61*x63);
      const double x39 = x32*x38;
      const double c_2 = x2*x39 + x37 + x39*x4 - x40;
      const double G_2 = -x46;
      const double x52 = x38*x48;
      const double cc_2 = x15*x52 + x17*x52 + x51 - x53;
      const double Gc_2 = -x58;
      const double x73 = Gc_2 + Mc1_2*x66 + x25*x68 + Mc2_3*x70 + cc_2;
      const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 + x72 + x73;
      const double M_y0_3 = -x44 - M_L3_1*M_y0_1 - M_L3_2*M_y0_2 - c_3 + x74 + x75;
      const double M_x0_3 = M_iD3*M_y0_3;
      const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = M_x0_3;
      dx[6*EXO_LANES + l] = -alpha1*x65 - alpha1*x66;
      dx[7*EXO_LANES + l] = -alpha2*x67 - alpha2*x68;
      dx[8*EXO_LANES + l] = -alpha3*x69 - alpha3*x70;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, z1, z2, z3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dz1, dz2, dz3
 */
void exo3_lanes_do_full_state_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_d1 = p[6*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_m3 = p[2*EXO_LANES + l], plant_l1 = p[3*EXO_LANES + l];
      const double x0 = plant_l1*plant_l1;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double x1 = cos_q2*plant_l1;
      const double plant_d2 = p[7*EXO_LANES + l];
      const double x2 = plant_d2*plant_m2;
      const double x3 = x1*x2;
      const double plant_l2 = p[4*EXO_LANES + l];
      const double x4 = plant_l2*plant_m3;
      const double x5 = x1*x4;
      const double sin_q3 = trig[4*EXO_LANES + l], plant_d3 = p[8*EXO_LANES + l];
      const double x8 = plant_d3*x4;
      const double x9 = sin_q3*x8;
      const double x10 = p[11*EXO_LANES + l] + plant_m3*(plant_d3*plant_d3);
      const double x11 = p[10*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
      const double x6 = plant_d3*plant_l1*plant_m3;
      const double cos_q3 = trig[5*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double x7 = sin_q2_m_q3*x6;
      const double M1_1 = p[9*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = -x11 - x3 - x5 - x7;
      const double M_L2_1 = M1_2*M_iD1;
      const double x12 = x10 - x9;
      const double M1_3 = x12 + x7;
      const double M_L3_1 = M1_3*M_iD1;
      const double friction_fc1 = p[66*EXO_LANES + l], on = dist_on[l];
      const double x77 = 1.0/p[69*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x41 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double x79 = p[48*EXO_LANES + l]*(q1 - q1dot*p[54*EXO_LANES + l]) + p[50*EXO_LANES + l]*(q2 - q2dot*p[56*EXO_LANES + l]) + p[52*EXO_LANES + l]*(q3 - q3dot*p[58*EXO_LANES + l]);
      const double x80 = p[47*EXO_LANES + l]*(q1 - q1dot*p[53*EXO_LANES + l]) + p[49*EXO_LANES + l]*(q2 - q2dot*p[55*EXO_LANES + l]) + p[51*EXO_LANES + l]*(q3 - q3dot*p[57*EXO_LANES + l]);
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x81 = plant_d3*sin_q1_m_q2_p_q3;
      const double x82 = cos_q1_m_q2*plant_l2 - x81;
      const double x45 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x43 = cos_q1_m_q2_p_q3*plant_d3;
      const double x78 = x43 + x45;
      const double x83 = p[59*EXO_LANES + l] + x79*(x41 + x78) + x80*(cos_q1*plant_l1 + x82);
      const double x27 = q2dot*q2dot;
      const double x29 = q3dot*q3dot;
      const double x30 = 2*q1dot;
      const double x31 = q3dot*x30;
      const double x32 = plant_l1*sin_q2;
      const double x33 = q2dot*x30;
      const double x34 = x32*x33;
      const double x35 = cos_q3*x8;
      const double x36 = 2*q2dot*q3dot;
      const double x37 = x29*x35 + x31*x35 - x35*x36;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double x28 = cos_q2_m_q3*x6;
      const double c_1 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q2dot + 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q2dot*q3dot + plant_d2*plant_l1*plant_m2*sin_q2*x27 + plant_l1*plant_l2*plant_m3*sin_q2*x27 - x2*x34 - x27*x28 - x28*x29 - x28*x31 - x34*x4 - x37;
      const double plant_g = p[12*EXO_LANES + l];
      const double x42 = plant_g*plant_m3;
      const double x44 = x42*x43;
      const double x46 = plant_g*sin_q1_m_q2*x2 + x42*x45 + x44;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x41 + x41*x42 + x46;
      const double tau_max1 = p[70*EXO_LANES + l], alpha1 = p[32*EXO_LANES + l];
      const double x59 = alpha1*q1dot + state[6*EXO_LANES + l];
      const double x60 = p[29*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q1dot) + p[26*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) - ref[6*EXO_LANES + l] + x59;
      const double x61 = -x60;
      const double alpha2 = p[33*EXO_LANES + l];
      const double x62 = alpha2*q2dot + state[7*EXO_LANES + l];
      const double x63 = p[30*EXO_LANES + l]*(-ref[4*EXO_LANES + l] + q2dot) + p[27*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) - ref[7*EXO_LANES + l] + x62;
      const double x64 = -x63;
      const double alpha3 = p[34*EXO_LANES + l];
      const double x65 = alpha3*q3dot + state[8*EXO_LANES + l];
      const double x66 = p[31*EXO_LANES + l]*(-ref[5*EXO_LANES + l] + q3dot) + p[28*EXO_LANES + l]*(q3 - ref[2*EXO_LANES + l]) - ref[8*EXO_LANES + l] + x65;
      const double x67 = -x66;
      const double ctrl_d1 = p[19*EXO_LANES + l], ctrl_m1 = p[13*EXO_LANES + l], ctrl_m2 = p[14*EXO_LANES + l];
      const double ctrl_m3 = p[15*EXO_LANES + l], ctrl_l1 = p[16*EXO_LANES + l];
      const double x13 = ctrl_l1*ctrl_l1;
      const double x14 = cos_q2*ctrl_l1;
      const double ctrl_d2 = p[20*EXO_LANES + l];
      const double x15 = ctrl_d2*ctrl_m2;
      const double x16 = x14*x15;
      const double ctrl_l2 = p[17*EXO_LANES + l];
      const double x17 = ctrl_l2*ctrl_m3;
      const double x18 = x14*x17;
      const double ctrl_d3 = p[21*EXO_LANES + l];
      const double x22 = ctrl_d3*x17;
      const double x23 = sin_q3*x22;
      const double x24 = p[24*EXO_LANES + l] + ctrl_m3*(ctrl_d3*ctrl_d3);
      const double x25 = p[23*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x23 + x24;
      const double x19 = ctrl_d3*ctrl_m3;
      const double x20 = ctrl_l1*x19;
      const double x21 = sin_q2_m_q3*x20;
      const double Mc1_1 = p[22*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x13 + ctrl_m3*x13 + 2*x16 + 2*x18 + 2*x21 + x25;
      const double Mc1_2 = -x16 - x18 - x21 - x25;
      const double x26 = -x23 + x24;
      const double Mc1_3 = x21 + x26;
      const double x48 = ctrl_l1*sin_q2;
      const double x49 = x33*x48;
      const double x50 = cos_q3*x22;
      const double x51 = x29*x50 + x31*x50 - x36*x50;
      const double x47 = cos_q2_m_q3*x20;
      const double cc_1 = 2*cos_q2_m_q3*ctrl_d3*ctrl_l1*ctrl_m3*q1dot*q2dot + 2*cos_q2_m_q3*ctrl_d3*ctrl_l1*ctrl_m3*q2dot*q3dot + ctrl_d2*ctrl_l1*ctrl_m2*sin_q2*x27 + ctrl_l1*ctrl_l2*ctrl_m3*sin_q2*x27 - x15*x49 - x17*x49 - x27*x47 - x29*x47 - x31*x47 - x51;
      const double ctrl_g = p[25*EXO_LANES + l];
      const double x54 = ctrl_g*sin_q1;
      const double x55 = ctrl_l1*x54;
      const double x57 = ctrl_g*sin_q1_m_q2;
      const double x56 = cos_q1_m_q2_p_q3*ctrl_g*x19;
      const double x58 = x15*x57 + x17*x57 + x56;
      const double Gc_1 = ctrl_d1*ctrl_m1*x54 + ctrl_m2*x55 + ctrl_m3*x55 + x58;
      const double x68 = Gc_1 + Mc1_1*x61 + Mc1_2*x64 + Mc1_3*x67 + cc_1;
      const double x69 = fmin(fmax(x68, -tau_max1), tau_max1);
      const double x70 = -x69;
      const double M_y0_1 = -G_1 - c_1 - p[63*EXO_LANES + l]*q1dot + on*x83 - x70 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x77)
      ));
      const double M2_3 = -x12;
      const double M_U3_2 = M2_3 - M_L3_1*M1_2;
      const double M_D2 = x11 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double M_L3_2 = M_U3_2*M_iD2;
      const double M_D3 = x10 - M_L3_1*M1_3 - M_L3_2*M_U3_2;
      const double M_iD3 = 1.0/M_D3;
      const double friction_fc3 = p[68*EXO_LANES + l];
      const double x85 = p[61*EXO_LANES + l] + x43*x79 - x80*x81;
      const double x38 = q1dot*q1dot;
      const double x40 = x28*x38;
      const double c_3 = x27*x35 - x33*x35 + x35*x38 + x40;
      const double tau_max3 = p[72*EXO_LANES + l];
      const double Mc2_3 = -x26;
      const double x53 = x38*x47;
      const double cc_3 = x27*x50 - x33*x50 + x38*x50 + x53;
      const double x74 = x56 + Mc1_3*x61 + Mc2_3*x64 + x24*x67 + cc_3;
      const double x75 = fmin(fmax(x74, -tau_max3), tau_max3);
      const double x76 = -x75;
      const double friction_fc2 = p[67*EXO_LANES + l];
      const double x84 = p[60*EXO_LANES + l] - x78*x79 - x80*x82;
      const double x39 = x32*x38;
      const double c_2 = x2*x39 + x37 + x39*x4 - x40;
      const double G_2 = -x46;
      const double tau_max2 = p[71*EXO_LANES + l];
      const double x52 = x38*x48;
      const double cc_2 = x15*x52 + x17*x52 + x51 - x53;
      const double Gc_2 = -x58;
      const double x71 = Gc_2 + Mc1_2*x61 + x25*x64 + Mc2_3*x67 + cc_2;
      const double x72 = fmin(fmax(x71, -tau_max2), tau_max2);
      const double x73 = -x72;
      const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 - p[64*EXO_LANES + l]*q2dot + on*x84 - x73 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x77)
      ));
      const double M_y0_3 = -x44 - M_L3_1*M_y0_1 - M_L3_2*M_y0_2 - c_3 - p[65*EXO_LANES + l]*q3dot + on*x85 - x76 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x77)
      ));
      const double M_x0_3 = M_iD3*M_y0_3;
      const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = M_x0_3;
      const double Mc_iD1 = 1.0/Mc1_1;
      const double Mc_L2_1 = Mc1_2*Mc_iD1;
      const double Mc_L3_1 = Mc1_3*Mc_iD1;
      const double excess1 = x68 + x70;
      const double Mc_y0_1 = -excess1;
      const double Mc_U3_2 = Mc2_3 - Mc_L3_1*Mc1_2;
      const double Mc_D2 = x25 - Mc_L2_1*Mc1_2;
      const double Mc_iD2 = 1.0/Mc_D2;
      const double Mc_L3_2 = Mc_U3_2*Mc_iD2;
      const double Mc_D3 = x24 - Mc_L3_1*Mc1_3 - Mc_L3_2*Mc_U3_2;
      const double Mc_iD3 = 1.0/Mc_D3;
      const double excess3 = x74 + x76;
      const double excess2 = x71 + x73;
      const double Mc_y0_2 = -Mc_L2_1*Mc_y0_1 - excess2;
      const double Mc_y0_3 = -Mc_L3_1*Mc_y0_1 - Mc_L3_2*Mc_y0_2 - excess3;
      const double Mc_x0_3 = Mc_iD3*Mc_y0_3;
      const double Mc_x0_2 = -Mc_L3_2*Mc_x0_3 + Mc_iD2*Mc_y0_2;
      const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 - Mc_L3_1*Mc_x0_3 + Mc_iD1*Mc_y0_1;
      dx[6*EXO_LANES + l] = -alpha1*x59 - alpha1*(Mc_x0_1 - x60);
      dx[7*EXO_LANES + l] = -alpha2*x62 - alpha2*(Mc_x0_2 - x63);
      dx[8*EXO_LANES + l] = -alpha3*x65 - alpha3*(Mc_x0_3 - x66);
   }
}

/* closed loop, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, z1, z2, z3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dz1, dz2, dz3
 */
void exo3_lanes_hgo_do_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_d1 = p[6*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_m3 = p[2*EXO_LANES + l], plant_l1 = p[3*EXO_LANES + l];
      const double x0 = plant_l1*plant_l1;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double x1 = cos_q2*plant_l1;
      const double plant_d2 = p[7*EXO_LANES + l];
      const double x2 = plant_d2*plant_m2;
      const double x3 = x1*x2;
      const double plant_l2 = p[4*EXO_LANES + l];
      const double x4 = plant_l2*plant_m3;
      const double x5 = x1*x4;
      const double sin_q3 = trig[4*EXO_LANES + l], plant_d3 = p[8*EXO_LANES + l];
      const double x8 = plant_d3*x4;
      const double x9 = sin_q3*x8;
      const double x10 = p[11*EXO_LANES + l] + plant_m3*(plant_d3*plant_d3);
      const double x11 = p[10*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
      const double x6 = plant_d3*plant_l1*plant_m3;
      const double cos_q3 = trig[5*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double x7 = sin_q2_m_q3*x6;
      const double M1_1 = p[9*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = -x11 - x3 - x5 - x7;
      const double M_L2_1 = M1_2*M_iD1;
      const double x12 = x10 - x9;
      const double M1_3 = x12 + x7;
      const double M_L3_1 = M1_3*M_iD1;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double x40 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double x65 = p[48*EXO_LANES + l]*(q1 - q1dot*p[54*EXO_LANES + l]) + p[50*EXO_LANES + l]*(q2 - q2dot*p[56*EXO_LANES + l]) + p[52*EXO_LANES + l]*(q3 - q3dot*p[58*EXO_LANES + l]);
      const double x66 = p[47*EXO_LANES + l]*(q1 - q1dot*p[53*EXO_LANES + l]) + p[49*EXO_LANES + l]*(q2 - q2dot*p[55*EXO_LANES + l]) + p[51*EXO_LANES + l]*(q3 - q3dot*p[57*EXO_LANES + l]);
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x67 = plant_d3*sin_q1_m_q2_p_q3;
      const double x68 = cos_q1_m_q2*plant_l2 - x67;
      const double x44 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x42 = cos_q1_m_q2_p_q3*plant_d3;
      const double x64 = x42 + x44;
      const double x69 = on*(p[59*EXO_LANES + l] + x65*(x40 + x64) + x66*(cos_q1*plant_l1 + x68));
      const double x27 = q2dot*q2dot;
      const double x29 = q3dot*q3dot;
      const double x30 = 2*q1dot;
      const double x31 = q3dot*x30;
      const double x32 = plant_l1*sin_q2;
      const double x33 = q2dot*x30;
      const double x34 = x32*x33;
      const double x35 = cos_q3*x8;
      const double x36 = -2*q2dot*q3dot*x35 + x29*x35 + x31*x35;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double x28 = cos_q2_m_q3*x6;
      const double c_1 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q2dot + 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q2dot*q3dot + plant_d2*plant_l1*plant_m2*sin_q2*x27 + plant_l1*plant_l2*plant_m3*sin_q2*x27 - x2*x34 - x27*x28 - x28*x29 - x28*x31 - x34*x4 - x36;
      const double plant_g = p[12*EXO_LANES + l];
      const double x41 = plant_g*plant_m3;
      const double x43 = x41*x42;
      const double x45 = plant_g*sin_q1_m_q2*x2 + x41*x44 + x43;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x40 + x40*x41 + x45;
      const double what1 = state[7*EXO_LANES + l];
      const double x70 = -what1;
      const double x71 = -state[6*EXO_LANES + l];
      const double alpha1 = p[32*EXO_LANES + l];
      const double x72 = alpha1*what1 + state[12*EXO_LANES + l];
      const double x73 = p[29*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x70) + p[26*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x71) - ref[6*EXO_LANES + l] + x72;
      const double x74 = -x73;
      const double what2 = state[9*EXO_LANES + l];
      const double x75 = -what2;
      const double x76 = -state[8*EXO_LANES + l];
      const double alpha2 = p[33*EXO_LANES + l];
      const double x77 = alpha2*what2 + state[13*EXO_LANES + l];
      const double x78 = p[30*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x75) + p[27*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x76) - ref[7*EXO_LANES + l] + x77;
      const double x79 = -x78;
      const double what3 = state[11*EXO_LANES + l];
      const double x80 = -what3;
      const double x81 = -state[10*EXO_LANES + l];
      const double alpha3 = p[34*EXO_LANES + l];
      const double x82 = alpha3*what3 + state[14*EXO_LANES + l];
      const double x83 = p[31*EXO_LANES + l]*(-ref[5*EXO_LANES + l] - x80) + p[28*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x81) - ref[8*EXO_LANES + l] + x82;
      const double x84 = -x83;
      const double ctrl_d1 = p[19*EXO_LANES + l], ctrl_m1 = p[13*EXO_LANES + l], ctrl_m2 = p[14*EXO_LANES + l];
      const double ctrl_m3 = p[15*EXO_LANES + l], ctrl_l1 = p[16*EXO_LANES + l];
      const double x13 = ctrl_l1*ctrl_l1;
      const double cos_qhat2 = trig[9*EXO_LANES + l];
      const double x14 = cos_qhat2*ctrl_l1;
      const double ctrl_d2 = p[20*EXO_LANES + l];
      const double x15 = ctrl_d2*ctrl_m2;
      const double x16 = x14*x15;
      const double ctrl_l2 = p[17*EXO_LANES + l];
      const double x17 = ctrl_l2*ctrl_m3;
      const double x18 = x14*x17;
      const double sin_qhat3 = trig[10*EXO_LANES + l], ctrl_d3 = p[21*EXO_LANES + l];
      const double x22 = ctrl_d3*x17;
      const double x23 = sin_qhat3*x22;
      const double x24 = p[24*EXO_LANES + l] + ctrl_m3*(ctrl_d3*ctrl_d3);
      const double x25 = p[23*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x23 + x24;
      const double x19 = ctrl_d3*ctrl_m3;
      const double x20 = ctrl_l1*x19;
      const double cos_qhat3 = trig[11*EXO_LANES + l], sin_qhat2 = trig[8*EXO_LANES + l];
      const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
      const double x21 = sin_qhat2_m_qhat3*x20;
      const double Mc1_1 = p[22*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x13 + ctrl_m3*x13 + 2*x16 + 2*x18 + 2*x21 + x25;
      const double Mc1_2 = -x16 - x18 - x21 - x25;
      const double x26 = -x23 + x24;
      const double Mc1_3 = x21 + x26;
      const double x46 = what2*what2;
      const double x48 = what3*what3;
      const double x49 = 2*what1;
      const double x50 = what3*x49;
      const double x51 = ctrl_l1*sin_qhat2;
      const double x52 = what2*x49;
      const double x53 = x51*x52;
      const double x54 = cos_qhat3*x22;
      const double x55 = -2*what2*what3*x54 + x48*x54 + x50*x54;
      const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
      const double x47 = cos_qhat2_m_qhat3*x20;
      const double cc_1 = 2*cos_qhat2_m_qhat3*ctrl_d3*ctrl_l1*ctrl_m3*what1*what2 + 2*cos_qhat2_m_qhat3*ctrl_d3*ctrl_l1*ctrl_m3*what2*what3 + ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*x46 + ctrl_l1*ctrl_l2*ctrl_m3*sin_qhat2*x46 - x15*x53 - x17*x53 - x46*x47 - x47*x48 - x47*x50 - x55;
      const double ctrl_g = p[25*EXO_LANES + l], sin_qhat1 = trig[6*EXO_LANES + l];
      const double x59 = ctrl_g*sin_qhat1;
      const double x60 = ctrl_l1*x59;
      const double cos_qhat1 = trig[7*EXO_LANES + l];
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double x62 = ctrl_g*sin_qhat1_m_qhat2;
      const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
      const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
      const double x61 = cos_qhat1_m_qhat2_p_qhat3*ctrl_g*x19;
      const double x63 = x15*x62 + x17*x62 + x61;
      const double Gc_1 = ctrl_d1*ctrl_m1*x59 + ctrl_m2*x60 + ctrl_m3*x60 + x63;
      const double x85 = Gc_1 + Mc1_1*x74 + Mc1_2*x79 + Mc1_3*x84 + cc_1;
      const double M_y0_1 = -G_1 - c_1 + x69 + x85;
      const double M2_3 = -x12;
      const double M_U3_2 = M2_3 - M_L3_1*M1_2;
      const double M_D2 = x11 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double M_L3_2 = M_U3_2*M_iD2;
      const double M_D3 = x10 - M_L3_1*M1_3 - M_L3_2*M_U3_2;
      const double M_iD3 = 1.0/M_D3;
      const double x88 = on*(p[61*EXO_LANES + l] + x42*x65 - x66*x67);
      const double x37 = q1dot*q1dot;
      const double x39 = x28*x37;
      const double c_3 = x27*x35 - x33*x35 + x35*x37 + x39;
      const double Mc2_3 = -x26;
      const double x56 = what1*what1;
      const double x58 = x47*x56;
      const double cc_3 = x46*x54 - x52*x54 + x54*x56 + x58;
      const double x89 = x61 + Mc1_3*x74 + Mc2_3*x79 + x24*x84 + cc_3;
      const double x86 = on*(p[60*EXO_LANES + l] - x64*x65 - x66*x68);
      const double x38 = x32*x37;
      const double c_2 = x2*x38 + x36 + x38*x4 - x39;
      const double G_2 = -x45;
      const double x57 = x51*x56;
      const double cc_2 = x15*x57 + x17*x57 + x55 - x58;
      const double Gc_2 = -x63;
      const double x87 = Gc_2 + Mc1_2*x74 + x25*x79 + Mc2_3*x84 + cc_2;
      const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 + x86 + x87;
      const double M_y0_3 = -x43 - M_L3_1*M_y0_1 - M_L3_2*M_y0_2 - c_3 + x88 + x89;
      const double M_x0_3 = M_iD3*M_y0_3;
      const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = M_x0_3;
      const double theta1 = p[35*EXO_LANES + l];
      const double x90 = -q1 - x71;
      dx[6*EXO_LANES + l] = -2*theta1*x90 - x70;
      const double hgo_uses_tauhat = p[73*EXO_LANES + l];
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x72 - x73 - x90*theta1*theta1;
      const double theta2 = p[36*EXO_LANES + l];
      const double x91 = -q2 - x76;
      dx[8*EXO_LANES + l] = -2*theta2*x91 - x75;
      dx[9*EXO_LANES + l] = hgo_uses_tauhat*x77 - x78 - x91*theta2*theta2;
      const double theta3 = p[37*EXO_LANES + l];
      const double x92 = -q3 - x81;
      dx[10*EXO_LANES + l] = -2*theta3*x92 - x80;
      dx[11*EXO_LANES + l] = hgo_uses_tauhat*x82 - x83 - x92*theta3*theta3;
      dx[12*EXO_LANES + l] = -alpha1*x72 - alpha1*x74;
      dx[13*EXO_LANES + l] = -alpha2*x77 - alpha2*x79;
      dx[14*EXO_LANES + l] = -alpha3*x82 - alpha3*x84;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, z1, z2, z3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dz1, dz2, dz3
 */
void exo3_lanes_hgo_do_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_d1 = p[6*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_m3 = p[2*EXO_LANES + l], plant_l1 = p[3*EXO_LANES + l];
      const double x0 = plant_l1*plant_l1;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double x1 = cos_q2*plant_l1;
      const double plant_d2 = p[7*EXO_LANES + l];
      const double x2 = plant_d2*plant_m2;
      const double x3 = x1*x2;
      const double plant_l2 = p[4*EXO_LANES + l];
      const double x4 = plant_l2*plant_m3;
      const double x5 = x1*x4;
      const double sin_q3 = trig[4*EXO_LANES + l], plant_d3 = p[8*EXO_LANES + l];
      const double x8 = plant_d3*x4;
      const double x9 = sin_q3*x8;
      const double x10 = p[11*EXO_LANES + l] + plant_m3*(plant_d3*plant_d3);
      const double x11 = p[10*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
      const double x6 = plant_d3*plant_l1*plant_m3;
      const double cos_q3 = trig[5*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double x7 = sin_q2_m_q3*x6;
      const double M1_1 = p[9*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = -x11 - x3 - x5 - x7;
      const double M_L2_1 = M1_2*M_iD1;
      const double x12 = x10 - x9;
      const double M1_3 = x12 + x7;
      const double M_L3_1 = M1_3*M_iD1;
      const double friction_fc1 = p[66*EXO_LANES + l], on = dist_on[l];
      const double x88 = 1.0/p[69*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x40 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double x90 = p[48*EXO_LANES + l]*(q1 - q1dot*p[54*EXO_LANES + l]) + p[50*EXO_LANES + l]*(q2 - q2dot*p[56*EXO_LANES + l]) + p[52*EXO_LANES + l]*(q3 - q3dot*p[58*EXO_LANES + l]);
      const double x91 = p[47*EXO_LANES + l]*(q1 - q1dot*p[53*EXO_LANES + l]) + p[49*EXO_LANES + l]*(q2 - q2dot*p[55*EXO_LANES + l]) + p[51*EXO_LANES + l]*(q3 - q3dot*p[57*EXO_LANES + l]);
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x92 = plant_d3*sin_q1_m_q2_p_q3;
      const double x93 = cos_q1_m_q2*plant_l2 - x92;
      const double x44 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x42 = cos_q1_m_q2_p_q3*plant_d3;
      const double x89 = x42 + x44;
      const double x94 = p[59*EXO_LANES + l] + x90*(x40 + x89) + x91*(cos_q1*plant_l1 + x93);
      const double x27 = q2dot*q2dot;
      const double x29 = q3dot*q3dot;
      const double x30 = 2*q1dot;
      const double x31 = q3dot*x30;
      const double x32 = plant_l1*sin_q2;
      const double x33 = q2dot*x30;
      const double x34 = x32*x33;
      const double x35 = cos_q3*x8;
      const double x36 = -2*q2dot*q3dot*x35 + x29*x35 + x31*x35;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double x28 = cos_q2_m_q3*x6;
      const double c_1 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q2dot + 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q2dot*q3dot + plant_d2*plant_l1*plant_m2*sin_q2*x27 + plant_l1*plant_l2*plant_m3*sin_q2*x27 - x2*x34 - x27*x28 - x28*x29 - x28*x31 - x34*x4 - x36;
      const double plant_g = p[12*EXO_LANES + l];
      const double x41 = plant_g*plant_m3;
      const double x43 = x41*x42;
      const double x45 = plant_g*sin_q1_m_q2*x2 + x41*x44 + x43;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x40 + x40*x41 + x45;
      const double tau_max1 = p[70*EXO_LANES + l], what1 = state[7*EXO_LANES + l];
      const double x64 = -what1;
      const double x65 = -state[6*EXO_LANES + l];
      const double alpha1 = p[32*EXO_LANES + l];
      const double x66 = alpha1*what1 + state[12*EXO_LANES + l];
      const double x67 = p[29*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x64) + p[26*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x65) - ref[6*EXO_LANES + l] + x66;
      const double x68 = -x67;
      const double what2 = state[9*EXO_LANES + l];
      const double x69 = -what2;
      const double x70 = -state[8*EXO_LANES + l];
      const double alpha2 = p[33*EXO_LANES + l];
      const double x71 = alpha2*what2 + state[13*EXO_LANES + l];
      const double x72 = p[30*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x69) + p[27*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x70) - ref[7*EXO_LANES + l] + x71;
      const double x73 = -x72;
      const double what3 = state[11*EXO_LANES + l];
      const double x74 = -what3;
      const double x75 = -state[10*EXO_LANES + l];
      const double alpha3 = p[34*EXO_LANES + l];
      const double x76 = alpha3*what3 + state[14*EXO_LANES + l];
      const double x77 = p[31*EXO_LANES + l]*(-ref[5*EXO_LANES + l] - x74) + p[28*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x75) - ref[8*EXO_LANES + l] + x76;
      const double x78 = -x77;
      const double ctrl_d1 = p[19*EXO_LANES + l], ctrl_m1 = p[13*EXO_LANES + l], ctrl_m2 = p[14*EXO_LANES + l];
      const double ctrl_m3 = p[15*EXO_LANES + l], ctrl_l1 = p[16*EXO_LANES + l];
      const double x13 = ctrl_l1*ctrl_l1;
      const double cos_qhat2 = trig[9*EXO_LANES + l];
      const double x14 = cos_qhat2*ctrl_l1;
      const double ctrl_d2 = p[20*EXO_LANES + l];
      const double x15 = ctrl_d2*ctrl_m2;
      const double x16 = x14*x15;
      const double ctrl_l2 = p[17*EXO_LANES + l];
      const double x17 = ctrl_l2*ctrl_m3;
      const double x18 = x14*x17;
      const double sin_qhat3 = trig[10*EXO_LANES + l], ctrl_d3 = p[21*EXO_LANES + l];
      const double x22 = ctrl_d3*x17;
      const double x23 = sin_qhat3*x22;
      const double x24 = p[24*EXO_LANES + l] + ctrl_m3*(ctrl_d3*ctrl_d3);
      const double x25 = p[23*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x23 + x24;
      const double x19 = ctrl_d3*ctrl_m3;
      const double x20 = ctrl_l1*x19;
      const double cos_qhat3 = trig[11*EXO_LANES + l], sin_qhat2 = trig[8*EXO_LANES + l];
      const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
      const double x21 = sin_qhat2_m_qhat3*x20;
      const double Mc1_1 = p[22*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x13 + ctrl_m3*x13 + 2*x16 + 2*x18 + 2*x21 + x25;
      const double Mc1_2 = -x16 - x18 - x21 - x25;
      const double x26 = -x23 + x24;
      const double Mc1_3 = x21 + x26;
      const double x46 = what2*what2;
      const double x48 = what3*what3;
      const double x49 = 2*what1;
      const double x50 = what3*x49;
      const double x51 = ctrl_l1*sin_qhat2;
      const double x52 = what2*x49;
      const double x53 = x51*x52;
      const double x54 = cos_qhat3*x22;
      const double x55 = -2*what2*what3*x54 + x48*x54 + x50*x54;
      const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
      const double x47 = cos_qhat2_m_qhat3*x20;
      const double cc_1 = 2*cos_qhat2_m_qhat3*ctrl_d3*ctrl_l1*ctrl_m3*what1*what2 + 2*cos_qhat2_m_qhat3*ctrl_d3*ctrl_l1*ctrl_m3*what2*what3 + ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*x46 + ctrl_l1*ctrl_l2*ctrl_m3*sin_qhat2*x46 - x15*x53 - x17*x53 - x46*x47 - x47*x48 - x47*x50 - x55;
      const double ctrl_g = p[25*EXO_LANES + l], sin_qhat1 = trig[6*EXO_LANES + l];
      const double x59 = ctrl_g*sin_qhat1;
      const double x60 = ctrl_l1*x59;
      const double cos_qhat1 = trig[7*EXO_LANES + l];
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double x62 = ctrl_g*sin_qhat1_m_qhat2;
      const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
      const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
      const double x61 = cos_qhat1_m_qhat2_p_qhat3*ctrl_g*x19;
      const double x63 = x15*x62 + x17*x62 + x61;
      const double Gc_1 = ctrl_d1*ctrl_m1*x59 + ctrl_m2*x60 + ctrl_m3*x60 + x63;
      const double x79 = Gc_1 + Mc1_1*x68 + Mc1_2*x73 + Mc1_3*x78 + cc_1;
      const double x80 = fmin(fmax(x79, -tau_max1), tau_max1);
      const double x81 = -x80;
      const double M_y0_1 = -G_1 - c_1 - p[63*EXO_LANES + l]*q1dot + on*x94 - x81 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x88)
      ));
      const double M2_3 = -x12;
      const double M_U3_2 = M2_3 - M_L3_1*M1_2;
      const double M_D2 = x11 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double M_L3_2 = M_U3_2*M_iD2;
      const double M_D3 = x10 - M_L3_1*M1_3 - M_L3_2*M_U3_2;
      const double M_iD3 = 1.0/M_D3;
      const double friction_fc3 = p[68*EXO_LANES + l];
      const double x96 = p[61*EXO_LANES + l] + x42*x90 - x91*x92;
      const double x37 = q1dot*q1dot;
      const double x39 = x28*x37;
      const double c_3 = x27*x35 - x33*x35 + x35*x37 + x39;
      const double tau_max3 = p[72*EXO_LANES + l];
      const double Mc2_3 = -x26;
      const double x56 = what1*what1;
      const double x58 = x47*x56;
      const double cc_3 = x46*x54 - x52*x54 + x54*x56 + x58;
      const double x85 = x61 + Mc1_3*x68 + Mc2_3*x73 + x24*x78 + cc_3;
      const double x86 = fmin(fmax(x85, -tau_max3), tau_max3);
      const double x87 = -x86;
      const double friction_fc2 = p[67*EXO_LANES + l];
      const double x95 = p[60*EXO_LANES + l] - x89*x90 - x91*x93;
      const double x38 = x32*x37;
      const double c_2 = x2*x38 + x36 + x38*x4 - x39;
      const double G_2 = -x45;
      const double tau_max2 = p[71*EXO_LANES + l];
      const double x57 = x51*x56;
      const double cc_2 = x15*x57 + x17*x57 + x55 - x58;
      const double Gc_2 = -x63;
      const double x82 = Gc_2 + Mc1_2*x68 + x25*x73 + Mc2_3*x78 + cc_2;
      const double x83 = fmin(fmax(x82, -tau_max2), tau_max2);
      const double x84 = -x83;
      const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 - p[64*EXO_LANES + l]*q2dot + on*x95 - x84 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x88)
      ));
      const double M_y0_3 = -x43 - M_L3_1*M_y0_1 - M_L3_2*M_y0_2 - c_3 - p[65*EXO_LANES + l]*q3dot + on*x96 - x87 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x88)
      ));
      const double M_x0_3 = M_iD3*M_y0_3;
      const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = M_x0_3;
      const double theta1 = p[35*EXO_LANES + l];
      const double x98 = -q1 - x65;
      dx[6*EXO_LANES + l] = -2*theta1*x98 - x64;
      const double hgo_uses_tauhat = p[73*EXO_LANES + l];
      const double excess1 = x79 + x81;
      const double x97 = -excess1;
      const double Mc_iD1 = 1.0/Mc1_1;
      const double Mc_L2_1 = Mc1_2*Mc_iD1;
      const double Mc_L3_1 = Mc1_3*Mc_iD1;
      const double Mc_U3_2 = Mc2_3 - Mc_L3_1*Mc1_2;
      const double Mc_D2 = x25 - Mc_L2_1*Mc1_2;
      const double Mc_iD2 = 1.0/Mc_D2;
      const double Mc_L3_2 = Mc_U3_2*Mc_iD2;
      const double Mc_D3 = x24 - Mc_L3_1*Mc1_3 - Mc_L3_2*Mc_U3_2;
      const double Mc_iD3 = 1.0/Mc_D3;
      const double excess3 = x85 + x87;
      const double excess2 = x82 + x84;
      const double Mc_y0_2 = -Mc_L2_1*x97 - excess2;
      const double Mc_y0_3 = -Mc_L3_1*x97 - Mc_L3_2*Mc_y0_2 - excess3;
      const double Mc_x0_3 = Mc_iD3*Mc_y0_3;
      const double Mc_x0_2 = -Mc_L3_2*Mc_x0_3 + Mc_iD2*Mc_y0_2;
      const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 - Mc_L3_1*Mc_x0_3 + Mc_iD1*x97;
      dx[7*EXO_LANES + l] = Mc_x0_1 + hgo_uses_tauhat*x66 - x67 - x98*theta1*theta1;
      const double theta2 = p[36*EXO_LANES + l];
      const double x99 = -q2 - x70;
      dx[8*EXO_LANES + l] = -2*theta2*x99 - x69;
      dx[9*EXO_LANES + l] = Mc_x0_2 + hgo_uses_tauhat*x71 - x72 - x99*theta2*theta2;
      const double theta3 = p[37*EXO_LANES + l];
      const double x100 = -q3 - x75;
      dx[10*EXO_LANES + l] = -2*theta3*x100 - x74;
      dx[11*EXO_LANES + l] = Mc_x0_3 + hgo_uses_tauhat*x76 - x100*theta3*theta3 - x77;
      const double Mc_y1_2 = -Mc_L2_1*x97 - excess2;
      const double Mc_y1_3 = -Mc_L3_1*x97 - Mc_L3_2*Mc_y1_2 - excess3;
      const double Mc_x1_3 = Mc_iD3*Mc_y1_3;
      const double Mc_x1_2 = -Mc_L3_2*Mc_x1_3 + Mc_iD2*Mc_y1_2;
      const double Mc_x1_1 = -Mc_L2_1*Mc_x1_2 - Mc_L3_1*Mc_x1_3 + Mc_iD1*x97;
      dx[12*EXO_LANES + l] = -alpha1*x66 - alpha1*(Mc_x1_1 - x67);
      dx[13*EXO_LANES + l] = -alpha2*x71 - alpha2*(Mc_x1_2 - x72);
      dx[14*EXO_LANES + l] = -alpha3*x76 - alpha3*(Mc_x1_3 - x77);
   }
}

/* closed loop, beyond the paper: momentum DO, full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, xi1, xi2, xi3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dxi1, dxi2, dxi3
 */
void exo3_lanes_do_full_state_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_d1 = p[6*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_m3 = p[2*EXO_LANES + l], plant_l1 = p[3*EXO_LANES + l];
      const double x0 = plant_l1*plant_l1;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double x1 = cos_q2*plant_l1;
      const double plant_d2 = p[7*EXO_LANES + l];
      const double x2 = plant_d2*plant_m2;
      const double x3 = x1*x2;
      const double plant_l2 = p[4*EXO_LANES + l];
      const double x4 = plant_l2*plant_m3;
      const double x5 = x1*x4;
      const double sin_q3 = trig[4*EXO_LANES + l], plant_d3 = p[8*EXO_LANES + l];
      const double x8 = plant_d3*x4;
      const double x9 = sin_q3*x8;
      const double x10 = p[11*EXO_LANES + l] + plant_m3*(plant_d3*plant_d3);
      const double x11 = p[10*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
      const double x6 = plant_d3*plant_l1*plant_m3;
      const double cos_q3 = trig[5*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double x7 = sin_q2_m_q3*x6;
      const double M1_1 = p[9*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = -x11 - x3 - x5 - x7;
      const double M_L2_1 = M1_2*M_iD1;
      const double x12 = x10 - x9;
      const double M1_3 = x12 + x7;
      const double M_L3_1 = M1_3*M_iD1;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double x40 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double x66 = p[48*EXO_LANES + l]*(q1 - q1dot*p[54*EXO_LANES + l]) + p[50*EXO_LANES + l]*(q2 - q2dot*p[56*EXO_LANES + l]) + p[52*EXO_LANES + l]*(q3 - q3dot*p[58*EXO_LANES + l]);
      const double x67 = p[47*EXO_LANES + l]*(q1 - q1dot*p[53*EXO_LANES + l]) + p[49*EXO_LANES + l]*(q2 - q2dot*p[55*EXO_LANES + l]) + p[51*EXO_LANES + l]*(q3 - q3dot*p[57*EXO_LANES + l]);
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x68 = plant_d3*sin_q1_m_q2_p_q3;
      const double x69 = cos_q1_m_q2*plant_l2 - x68;
      const double x44 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x42 = cos_q1_m_q2_p_q3*plant_d3;
      const double x65 = x42 + x44;
      const double x70 = on*(p[59*EXO_LANES + l] + x66*(x40 + x65) + x67*(cos_q1*plant_l1 + x69));
      const double x27 = q2dot*q2dot;
      const double x29 = q3dot*q3dot;
      const double x30 = 2*q1dot;
      const double x31 = q3dot*x30;
      const double x32 = plant_l1*sin_q2;
      const double x33 = q2dot*x30;
      const double x34 = x32*x33;
      const double x35 = cos_q3*x8;
      const double x36 = -2*q2dot*q3dot*x35 + x29*x35 + x31*x35;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double x28 = cos_q2_m_q3*x6;
      const double c_1 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q2dot + 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q2dot*q3dot + plant_d2*plant_l1*plant_m2*sin_q2*x27 + plant_l1*plant_l2*plant_m3*sin_q2*x27 - x2*x34 - x27*x28 - x28*x29 - x28*x31 - x34*x4 - x36;
      const double plant_g = p[12*EXO_LANES + l];
      const double x41 = plant_g*plant_m3;
      const double x43 = x41*x42;
      const double x45 = plant_g*sin_q1_m_q2*x2 + x41*x44 + x43;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x40 + x40*x41 + x45;
      const double ctrl_d1 = p[19*EXO_LANES + l], ctrl_m1 = p[13*EXO_LANES + l], ctrl_m2 = p[14*EXO_LANES + l];
      const double ctrl_m3 = p[15*EXO_LANES + l], ctrl_g = p[25*EXO_LANES + l];
      const double x59 = ctrl_g*sin_q1;
      const double ctrl_l1 = p[16*EXO_LANES + l];
      const double x60 = ctrl_l1*x59;
      const double ctrl_d2 = p[20*EXO_LANES + l];
      const double x15 = ctrl_d2*ctrl_m2;
      const double ctrl_l2 = p[17*EXO_LANES + l];
      const double x17 = ctrl_l2*ctrl_m3;
      const double x62 = ctrl_g*sin_q1_m_q2;
      const double ctrl_d3 = p[21*EXO_LANES + l];
      const double x19 = ctrl_d3*ctrl_m3;
      const double x61 = cos_q1_m_q2_p_q3*ctrl_g*x19;
      const double x63 = x15*x62 + x17*x62 + x61;
      const double Gc_1 = ctrl_d1*ctrl_m1*x59 + ctrl_m2*x60 + ctrl_m3*x60 + x63;
      const double x71 = -p[29*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q1dot) - p[26*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) + ref[6*EXO_LANES + l];
      const double x72 = -p[30*EXO_LANES + l]*(-ref[4*EXO_LANES + l] + q2dot) - p[27*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) + ref[7*EXO_LANES + l];
      const double x73 = -p[31*EXO_LANES + l]*(-ref[5*EXO_LANES + l] + q3dot) - p[28*EXO_LANES + l]*(q3 - ref[2*EXO_LANES + l]) + ref[8*EXO_LANES + l];
      const double x13 = ctrl_l1*ctrl_l1;
      const double x14 = cos_q2*ctrl_l1;
      const double x16 = x14*x15;
      const double x18 = x14*x17;
      const double x22 = ctrl_d3*x17;
      const double x23 = sin_q3*x22;
      const double x24 = p[24*EXO_LANES + l] + ctrl_m3*(ctrl_d3*ctrl_d3);
      const double x25 = p[23*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x23 + x24;
      const double x20 = ctrl_l1*x19;
      const double x21 = sin_q2_m_q3*x20;
      const double Mc1_1 = p[22*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x13 + ctrl_m3*x13 + 2*x16 + 2*x18 + 2*x21 + x25;
      const double Mc1_2 = -x16 - x18 - x21 - x25;
      const double x26 = -x23 + x24;
      const double Mc1_3 = x21 + x26;
      const double x64 = p[32*EXO_LANES + l]*(Mc1_1*q1dot + Mc1_2*q2dot + Mc1_3*q3dot - state[6*EXO_LANES + l]);
      const double x48 = ctrl_l1*sin_q2;
      const double x49 = q2dot*x48;
      const double x50 = x15*x49;
      const double x51 = x17*x49;
      const double x52 = cos_q3*x22;
      const double x53 = q3dot*x52;
      const double x54 = q2dot*x53;
      const double x55 = x29*x52 + x30*x53 - 2*x54;
      const double x46 = cos_q2_m_q3*x20;
      const double x47 = q3dot*x46;
      const double cc_1 = 2*cos_q2_m_q3*ctrl_d3*ctrl_l1*ctrl_m3*q1dot*q2dot + 2*cos_q2_m_q3*ctrl_d3*ctrl_l1*ctrl_m3*q2dot*q3dot + ctrl_d2*ctrl_l1*ctrl_m2*sin_q2*x27 + ctrl_l1*ctrl_l2*ctrl_m3*sin_q2*x27 - x27*x46 - x29*x46 - x30*x47 - x30*x50 - x30*x51 - x55;
      const double x74 = Mc1_1*x71 + Mc1_2*x72 + Mc1_3*x73 + cc_1 - x64;
      const double x75 = Gc_1 + x74;
      const double M_y0_1 = -G_1 - c_1 + x70 + x75;
      const double M2_3 = -x12;
      const double M_U3_2 = M2_3 - M_L3_1*M1_2;
      const double M_D2 = x11 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double M_L3_2 = M_U3_2*M_iD2;
      const double M_D3 = x10 - M_L3_1*M1_3 - M_L3_2*M_U3_2;
      const double M_iD3 = 1.0/M_D3;
      const double x83 = on*(p[61*EXO_LANES + l] + x42*x66 - x67*x68);
      const double x37 = q1dot*q1dot;
      const double x39 = x28*x37;
      const double c_3 = x27*x35 - x33*x35 + x35*x37 + x39;
      const double x78 = on*(p[60*EXO_LANES + l] - x65*x66 - x67*x69);
      const double x38 = x32*x37;
      const double c_2 = x2*x38 + x36 + x38*x4 - x39;
      const double G_2 = -x45;
      const double Gc_2 = -x63;
      const double Mc2_3 = -x26;
      const double x56 = x37*x48;
      const double x57 = x37*x46;
      const double cc_2 = x15*x56 + x17*x56 + x55 - x57;
      const double x76 = p[33*EXO_LANES + l]*(Mc1_2*q1dot + x25*q2dot + Mc2_3*q3dot - state[7*EXO_LANES + l]);
      const double x77 = -x76;
      const double x79 = Mc1_2*x71 + x25*x72 + Mc2_3*x73 + cc_2 + x77;
      const double x80 = Gc_2 + x79;
      const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 + x78 + x80;
      const double x58 = q1dot*x52;
      const double cc_3 = -2*q2dot*x58 + x27*x52 + x37*x52 + x57;
      const double x81 = p[34*EXO_LANES + l]*(Mc1_3*q1dot + Mc2_3*q2dot + x24*q3dot - state[8*EXO_LANES + l]);
      const double x82 = -x81;
      const double x84 = Mc1_3*x71 + Mc2_3*x72 + x24*x73 + cc_3 + x82;
      const double x85 = x61 + x84;
      const double M_y0_3 = -x43 - M_L3_1*M_y0_1 - M_L3_2*M_y0_2 - c_3 + x83 + x85;
      const double M_x0_3 = M_iD3*M_y0_3;
      const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = M_x0_3;
      const double x88 = q1dot*x48;
      const double x89 = x15*x88;
      const double x90 = x17*x88;
      const double x86 = -q2dot*x46 + x47 + x53;
      const double x87 = x50 + x51 + x86;
      const double x91 = q1dot*x46;
      const double x92 = -q2dot*x52 + x58;
      const double x93 = x91 + x92;
      dx[6*EXO_LANES + l] = -q1dot*x87 + q2dot*(x53 + x89 + x90 - x91) + q3dot*x93 + x64 + x74;
      dx[7*EXO_LANES + l] = q1dot*(x87 - x89 - x90 + x91) - q3dot*x92 - x54 + x76 + x79;
      dx[8*EXO_LANES + l] = q1dot*(-x86 - x93) + q2dot*(x53 + x92) + x81 + x84;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: momentum DO, full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, xi1, xi2, xi3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dxi1, dxi2, dxi3
 */
void exo3_lanes_do_full_state_momentum_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_d1 = p[6*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_m3 = p[2*EXO_LANES + l], plant_l1 = p[3*EXO_LANES + l];
      const double x0 = plant_l1*plant_l1;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double x1 = cos_q2*plant_l1;
      const double plant_d2 = p[7*EXO_LANES + l];
      const double x2 = plant_d2*plant_m2;
      const double x3 = x1*x2;
      const double plant_l2 = p[4*EXO_LANES + l];
      const double x4 = plant_l2*plant_m3;
      const double x5 = x1*x4;
      const double sin_q3 = trig[4*EXO_LANES + l], plant_d3 = p[8*EXO_LANES + l];
      const double x8 = plant_d3*x4;
      const double x9 = sin_q3*x8;
      const double x10 = p[11*EXO_LANES + l] + plant_m3*(plant_d3*plant_d3);
      const double x11 = p[10*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
      const double x6 = plant_d3*plant_l1*plant_m3;
      const double cos_q3 = trig[5*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double x7 = sin_q2_m_q3*x6;
      const double M1_1 = p[9*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = -x11 - x3 - x5 - x7;
      const double M_L2_1 = M1_2*M_iD1;
      const double x12 = x10 - x9;
      const double M1_3 = x12 + x7;
      const double M_L3_1 = M1_3*M_iD1;
      const double friction_fc1 = p[66*EXO_LANES + l], on = dist_on[l];
      const double x72 = 1.0/p[69*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x40 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double x74 = p[48*EXO_LANES + l]*(q1 - q1dot*p[54*EXO_LANES + l]) + p[50*EXO_LANES + l]*(q2 - q2dot*p[56*EXO_LANES + l]) + p[52*EXO_LANES + l]*(q3 - q3dot*p[58*EXO_LANES + l]);
      const double x75 = p[47*EXO_LANES + l]*(q1 - q1dot*p[53*EXO_LANES + l]) + p[49*EXO_LANES + l]*(q2 - q2dot*p[55*EXO_LANES + l]) + p[51*EXO_LANES + l]*(q3 - q3dot*p[57*EXO_LANES + l]);
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x76 = plant_d3*sin_q1_m_q2_p_q3;
      const double x77 = cos_q1_m_q2*plant_l2 - x76;
      const double x44 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x42 = cos_q1_m_q2_p_q3*plant_d3;
      const double x73 = x42 + x44;
      const double x78 = p[59*EXO_LANES + l] + x74*(x40 + x73) + x75*(cos_q1*plant_l1 + x77);
      const double x27 = q2dot*q2dot;
      const double x29 = q3dot*q3dot;
      const double x30 = 2*q1dot;
      const double x31 = q3dot*x30;
      const double x32 = plant_l1*sin_q2;
      const double x33 = q2dot*x30;
      const double x34 = x32*x33;
      const double x35 = cos_q3*x8;
      const double x36 = -2*q2dot*q3dot*x35 + x29*x35 + x31*x35;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double x28 = cos_q2_m_q3*x6;
      const double c_1 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q2dot + 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q2dot*q3dot + plant_d2*plant_l1*plant_m2*sin_q2*x27 + plant_l1*plant_l2*plant_m3*sin_q2*x27 - x2*x34 - x27*x28 - x28*x29 - x28*x31 - x34*x4 - x36;
      const double plant_g = p[12*EXO_LANES + l];
      const double x41 = plant_g*plant_m3;
      const double x43 = x41*x42;
      const double x45 = plant_g*sin_q1_m_q2*x2 + x41*x44 + x43;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x40 + x40*x41 + x45;
      const double tau_max1 = p[70*EXO_LANES + l], ctrl_d1 = p[19*EXO_LANES + l], ctrl_m1 = p[13*EXO_LANES + l];
      const double ctrl_m2 = p[14*EXO_LANES + l], ctrl_m3 = p[15*EXO_LANES + l], ctrl_g = p[25*EXO_LANES + l];
      const double x59 = ctrl_g*sin_q1;
      const double ctrl_l1 = p[16*EXO_LANES + l];
      const double x60 = ctrl_l1*x59;
      const double ctrl_d2 = p[20*EXO_LANES + l];
      const double x15 = ctrl_d2*ctrl_m2;
      const double ctrl_l2 = p[17*EXO_LANES + l];
      const double x17 = ctrl_l2*ctrl_m3;
      const double x62 = ctrl_g*sin_q1_m_q2;
      const double ctrl_d3 = p[21*EXO_LANES + l];
      const double x19 = ctrl_d3*ctrl_m3;
      const double x61 = cos_q1_m_q2_p_q3*ctrl_g*x19;
      const double x63 = x15*x62 + x17*x62 + x61;
      const double Gc_1 = ctrl_d1*ctrl_m1*x59 + ctrl_m2*x60 + ctrl_m3*x60 + x63;
      const double x65 = -p[29*EXO_LANES + l]*(-ref[3*EXO_LANES + l] + q1dot) - p[26*EXO_LANES + l]*(q1 - ref[0*EXO_LANES + l]) + ref[6*EXO_LANES + l];
      const double x66 = -p[30*EXO_LANES + l]*(-ref[4*EXO_LANES + l] + q2dot) - p[27*EXO_LANES + l]*(q2 - ref[1*EXO_LANES + l]) + ref[7*EXO_LANES + l];
      const double x67 = -p[31*EXO_LANES + l]*(-ref[5*EXO_LANES + l] + q3dot) - p[28*EXO_LANES + l]*(q3 - ref[2*EXO_LANES + l]) + ref[8*EXO_LANES + l];
      const double x13 = ctrl_l1*ctrl_l1;
      const double x14 = cos_q2*ctrl_l1;
      const double x16 = x14*x15;
      const double x18 = x14*x17;
      const double x22 = ctrl_d3*x17;
      const double x23 = sin_q3*x22;
      const double x24 = p[24*EXO_LANES + l] + ctrl_m3*(ctrl_d3*ctrl_d3);
      const double x25 = p[23*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x23 + x24;
      const double x20 = ctrl_l1*x19;
      const double x21 = sin_q2_m_q3*x20;
      const double Mc1_1 = p[22*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x13 + ctrl_m3*x13 + 2*x16 + 2*x18 + 2*x21 + x25;
      const double Mc1_2 = -x16 - x18 - x21 - x25;
      const double x26 = -x23 + x24;
      const double Mc1_3 = x21 + x26;
      const double x64 = p[32*EXO_LANES + l]*(Mc1_1*q1dot + Mc1_2*q2dot + Mc1_3*q3dot - state[6*EXO_LANES + l]);
      const double x48 = ctrl_l1*sin_q2;
      const double x49 = q2dot*x48;
      const double x50 = x15*x49;
      const double x51 = x17*x49;
      const double x52 = cos_q3*x22;
      const double x53 = q3dot*x52;
      const double x54 = q2dot*x53;
      const double x55 = x29*x52 + x30*x53 - 2*x54;
      const double x46 = cos_q2_m_q3*x20;
      const double x47 = q3dot*x46;
      const double cc_1 = 2*cos_q2_m_q3*ctrl_d3*ctrl_l1*ctrl_m3*q1dot*q2dot + 2*cos_q2_m_q3*ctrl_d3*ctrl_l1*ctrl_m3*q2dot*q3dot + ctrl_d2*ctrl_l1*ctrl_m2*sin_q2*x27 + ctrl_l1*ctrl_l2*ctrl_m3*sin_q2*x27 - x27*x46 - x29*x46 - x30*x47 - x30*x50 - x30*x51 - x55;
      const double x68 = Mc1_1*x65 + Mc1_2*x66 + Mc1_3*x67 + cc_1 - x64;
      const double x69 = Gc_1 + x68;
      const double x70 = fmin(fmax(x69, -tau_max1), tau_max1);
      const double x71 = -x70;
      const double M_y0_1 = -G_1 - c_1 - p[63*EXO_LANES + l]*q1dot + on*x78 - x71 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x72)
      ));
      const double M2_3 = -x12;
      const double M_U3_2 = M2_3 - M_L3_1*M1_2;
      const double M_D2 = x11 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double M_L3_2 = M_U3_2*M_iD2;
      const double M_D3 = x10 - M_L3_1*M1_3 - M_L3_2*M_U3_2;
      const double M_iD3 = 1.0/M_D3;
      const double friction_fc3 = p[68*EXO_LANES + l];
      const double x92 = p[61*EXO_LANES + l] + x42*x74 - x75*x76;
      const double x37 = q1dot*q1dot;
      const double x39 = x28*x37;
      const double c_3 = x27*x35 - x33*x35 + x35*x37 + x39;
      const double friction_fc2 = p[67*EXO_LANES + l];
      const double x85 = p[60*EXO_LANES + l] - x73*x74 - x75*x77;
      const double x38 = x32*x37;
      const double c_2 = x2*x38 + x36 + x38*x4 - x39;
      const double G_2 = -x45;
      const double tau_max2 = p[71*EXO_LANES + l];
      const double Gc_2 = -x63;
      const double Mc2_3 = -x26;
      const double x56 = x37*x48;
      const double x57 = x37*x46;
      const double cc_2 = x15*x56 + x17*x56 + x55 - x57;
      const double x79 = p[33*EXO_LANES + l]*(Mc1_2*q1dot + x25*q2dot + Mc2_3*q3dot - state[7*EXO_LANES + l]);
      const double x80 = -x79;
      const double x81 = Mc1_2*x65 + x25*x66 + Mc2_3*x67 + cc_2 + x80;
      const double x82 = Gc_2 + x81;
      const double x83 = fmin(fmax(x82, -tau_max2), tau_max2);
      const double x84 = -x83;
      const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 - p[64*EXO_LANES + l]*q2dot + on*x85 - x84 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x72)
      ));
      const double tau_max3 = p[72*EXO_LANES + l];
      const double x58 = q1dot*x52;
      const double cc_3 = -2*q2dot*x58 + x27*x52 + x37*x52 + x57;
      const double x86 = p[34*EXO_LANES + l]*(Mc1_3*q1dot + Mc2_3*q2dot + x24*q3dot - state[8*EXO_LANES + l]);
      const double x87 = -x86;
      const double x88 = Mc1_3*x65 + Mc2_3*x66 + x24*x67 + cc_3 + x87;
      const double x89 = x61 + x88;
      const double x90 = fmin(fmax(x89, -tau_max3), tau_max3);
      const double x91 = -x90;
      const double M_y0_3 = -x43 - M_L3_1*M_y0_1 - M_L3_2*M_y0_2 - c_3 - p[65*EXO_LANES + l]*q3dot + on*x92 - x91 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x72)
      ));
      const double M_x0_3 = M_iD3*M_y0_3;
      const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = M_x0_3;
      const double x95 = q1dot*x48;
      const double x96 = x15*x95;
      const double x97 = x17*x95;
      const double x93 = -q2dot*x46 + x47 + x53;
      const double x94 = x50 + x51 + x93;
      const double x98 = q1dot*x46;
      const double x99 = -q2dot*x52 + x58;
      const double x100 = x98 + x99;
      const double excess1 = x69 + x71;
      dx[6*EXO_LANES + l] = -excess1 - q1dot*x94 + q2dot*(x53 + x96 + x97 - x98) + q3dot*x100 + x64 + x68;
      const double excess2 = x82 + x84;
      dx[7*EXO_LANES + l] = -excess2 + q1dot*(x94 - x96 - x97 + x98) - q3dot*x99 - x54 + x79 + x81;
      const double excess3 = x89 + x91;
      dx[8*EXO_LANES + l] = -excess3 + q1dot*(-x100 - x93) + q2dot*(x53 + x99) + x86 + x88;
   }
}

/* closed loop, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, xi1, xi2, xi3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dxi1, dxi2, dxi3
 */
void exo3_lanes_hgo_do_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_d1 = p[6*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_m3 = p[2*EXO_LANES + l], plant_l1 = p[3*EXO_LANES + l];
      const double x0 = plant_l1*plant_l1;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double x1 = cos_q2*plant_l1;
      const double plant_d2 = p[7*EXO_LANES + l];
      const double x2 = plant_d2*plant_m2;
      const double x3 = x1*x2;
      const double plant_l2 = p[4*EXO_LANES + l];
      const double x4 = plant_l2*plant_m3;
      const double x5 = x1*x4;
      const double sin_q3 = trig[4*EXO_LANES + l], plant_d3 = p[8*EXO_LANES + l];
      const double x8 = plant_d3*x4;
      const double x9 = sin_q3*x8;
      const double x10 = p[11*EXO_LANES + l] + plant_m3*(plant_d3*plant_d3);
      const double x11 = p[10*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
      const double x6 = plant_d3*plant_l1*plant_m3;
      const double cos_q3 = trig[5*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double x7 = sin_q2_m_q3*x6;
      const double M1_1 = p[9*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = -x11 - x3 - x5 - x7;
      const double M_L2_1 = M1_2*M_iD1;
      const double x12 = x10 - x9;
      const double M1_3 = x12 + x7;
      const double M_L3_1 = M1_3*M_iD1;
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l], on = dist_on[l];
      const double x40 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double x70 = p[48*EXO_LANES + l]*(q1 - q1dot*p[54*EXO_LANES + l]) + p[50*EXO_LANES + l]*(q2 - q2dot*p[56*EXO_LANES + l]) + p[52*EXO_LANES + l]*(q3 - q3dot*p[58*EXO_LANES + l]);
      const double x71 = p[47*EXO_LANES + l]*(q1 - q1dot*p[53*EXO_LANES + l]) + p[49*EXO_LANES + l]*(q2 - q2dot*p[55*EXO_LANES + l]) + p[51*EXO_LANES + l]*(q3 - q3dot*p[57*EXO_LANES + l]);
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x72 = plant_d3*sin_q1_m_q2_p_q3;
      const double x73 = cos_q1_m_q2*plant_l2 - x72;
      const double x44 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x42 = cos_q1_m_q2_p_q3*plant_d3;
      const double x69 = x42 + x44;
      const double x74 = on*(p[59*EXO_LANES + l] + x70*(x40 + x69) + x71*(cos_q1*plant_l1 + x73));
      const double x27 = q2dot*q2dot;
      const double x29 = q3dot*q3dot;
      const double x30 = 2*q1dot;
      const double x31 = q3dot*x30;
      const double x32 = plant_l1*sin_q2;
      const double x33 = q2dot*x30;
      const double x34 = x32*x33;
      const double x35 = cos_q3*x8;
      const double x36 = -2*q2dot*q3dot*x35 + x29*x35 + x31*x35;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double x28 = cos_q2_m_q3*x6;
      const double c_1 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q2dot + 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q2dot*q3dot + plant_d2*plant_l1*plant_m2*sin_q2*x27 + plant_l1*plant_l2*plant_m3*sin_q2*x27 - x2*x34 - x27*x28 - x28*x29 - x28*x31 - x34*x4 - x36;
      const double plant_g = p[12*EXO_LANES + l];
      const double x41 = plant_g*plant_m3;
      const double x43 = x41*x42;
      const double x45 = plant_g*sin_q1_m_q2*x2 + x41*x44 + x43;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x40 + x40*x41 + x45;
      const double ctrl_d1 = p[19*EXO_LANES + l], ctrl_m1 = p[13*EXO_LANES + l], ctrl_m2 = p[14*EXO_LANES + l];
      const double ctrl_m3 = p[15*EXO_LANES + l], ctrl_g = p[25*EXO_LANES + l], sin_qhat1 = trig[6*EXO_LANES + l];
      const double x63 = ctrl_g*sin_qhat1;
      const double ctrl_l1 = p[16*EXO_LANES + l];
      const double x64 = ctrl_l1*x63;
      const double ctrl_d2 = p[20*EXO_LANES + l];
      const double x15 = ctrl_d2*ctrl_m2;
      const double ctrl_l2 = p[17*EXO_LANES + l];
      const double x17 = ctrl_l2*ctrl_m3;
      const double cos_qhat1 = trig[7*EXO_LANES + l], cos_qhat2 = trig[9*EXO_LANES + l];
      const double sin_qhat2 = trig[8*EXO_LANES + l];
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double x66 = ctrl_g*sin_qhat1_m_qhat2;
      const double ctrl_d3 = p[21*EXO_LANES + l];
      const double x19 = ctrl_d3*ctrl_m3;
      const double cos_qhat3 = trig[11*EXO_LANES + l], sin_qhat3 = trig[10*EXO_LANES + l];
      const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
      const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
      const double x65 = cos_qhat1_m_qhat2_p_qhat3*ctrl_g*x19;
      const double x67 = x15*x66 + x17*x66 + x65;
      const double Gc_1 = ctrl_d1*ctrl_m1*x63 + ctrl_m2*x64 + ctrl_m3*x64 + x67;
      const double q1d_ddot = ref[6*EXO_LANES + l], what1 = state[7*EXO_LANES + l];
      const double x76 = -what1;
      const double x77 = p[29*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x76);
      const double x78 = -state[6*EXO_LANES + l];
      const double x79 = p[26*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x78);
      const double x80 = q1d_ddot - x77 - x79;
      const double q2d_ddot = ref[7*EXO_LANES + l], what2 = state[9*EXO_LANES + l];
      const double x81 = -what2;
      const double x82 = p[30*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x81);
      const double x83 = -state[8*EXO_LANES + l];
      const double x84 = p[27*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x83);
      const double x85 = q2d_ddot - x82 - x84;
      const double q3d_ddot = ref[8*EXO_LANES + l], what3 = state[11*EXO_LANES + l];
      const double x86 = -what3;
      const double x87 = p[31*EXO_LANES + l]*(-ref[5*EXO_LANES + l] - x86);
      const double x88 = -state[10*EXO_LANES + l];
      const double x89 = p[28*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x88);
      const double x90 = q3d_ddot - x87 - x89;
      const double x13 = ctrl_l1*ctrl_l1;
      const double x14 = cos_qhat2*ctrl_l1;
      const double x16 = x14*x15;
      const double x18 = x14*x17;
      const double x22 = ctrl_d3*x17;
      const double x23 = sin_qhat3*x22;
      const double x24 = p[24*EXO_LANES + l] + ctrl_m3*(ctrl_d3*ctrl_d3);
      const double x25 = p[23*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x23 + x24;
      const double x20 = ctrl_l1*x19;
      const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
      const double x21 = sin_qhat2_m_qhat3*x20;
      const double Mc1_1 = p[22*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x13 + ctrl_m3*x13 + 2*x16 + 2*x18 + 2*x21 + x25;
      const double Mc1_2 = -x16 - x18 - x21 - x25;
      const double x26 = -x23 + x24;
      const double Mc1_3 = x21 + x26;
      const double x46 = what2*what2;
      const double x48 = what3*what3;
      const double x50 = 2*what1;
      const double x51 = ctrl_l1*sin_qhat2;
      const double x52 = what2*x51;
      const double x53 = x15*x52;
      const double x54 = x17*x52;
      const double x55 = cos_qhat3*x22;
      const double x56 = what3*x55;
      const double x57 = what2*x56;
      const double x58 = x48*x55 + x50*x56 - 2*x57;
      const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
      const double x47 = cos_qhat2_m_qhat3*x20;
      const double x49 = what3*x47;
      const double cc_1 = 2*cos_qhat2_m_qhat3*ctrl_d3*ctrl_l1*ctrl_m3*what1*what2 + 2*cos_qhat2_m_qhat3*ctrl_d3*ctrl_l1*ctrl_m3*what2*what3 + ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*x46 + ctrl_l1*ctrl_l2*ctrl_m3*sin_qhat2*x46 - x46*x47 - x47*x48 - x49*x50 - x50*x53 - x50*x54 - x58;
      const double x68 = p[32*EXO_LANES + l]*(Mc1_1*what1 + Mc1_2*what2 + Mc1_3*what3 - state[12*EXO_LANES + l]);
      const double x75 = -x68;
      const double x91 = Mc1_1*x80 + Mc1_2*x85 + Mc1_3*x90 + cc_1 + x75;
      const double x92 = Gc_1 + x91;
      const double M_y0_1 = -G_1 - c_1 + x74 + x92;
      const double M2_3 = -x12;
      const double M_U3_2 = M2_3 - M_L3_1*M1_2;
      const double M_D2 = x11 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double M_L3_2 = M_U3_2*M_iD2;
      const double M_D3 = x10 - M_L3_1*M1_3 - M_L3_2*M_U3_2;
      const double M_iD3 = 1.0/M_D3;
      const double x100 = on*(p[61*EXO_LANES + l] + x42*x70 - x71*x72);
      const double x37 = q1dot*q1dot;
      const double x39 = x28*x37;
      const double c_3 = x27*x35 - x33*x35 + x35*x37 + x39;
      const double x95 = on*(p[60*EXO_LANES + l] - x69*x70 - x71*x73);
      const double x38 = x32*x37;
      const double c_2 = x2*x38 + x36 + x38*x4 - x39;
      const double G_2 = -x45;
      const double Gc_2 = -x67;
      const double Mc2_3 = -x26;
      const double x59 = what1*what1;
      const double x60 = x51*x59;
      const double x61 = x47*x59;
      const double cc_2 = x15*x60 + x17*x60 + x58 - x61;
      const double x93 = p[33*EXO_LANES + l]*(Mc1_2*what1 + x25*what2 + Mc2_3*what3 - state[13*EXO_LANES + l]);
      const double x94 = -x93;
      const double x96 = Mc1_2*x80 + x25*x85 + Mc2_3*x90 + cc_2 + x94;
      const double x97 = Gc_2 + x96;
      const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 + x95 + x97;
      const double x62 = what1*x55;
      const double cc_3 = -2*what2*x62 + x46*x55 + x55*x59 + x61;
      const double x98 = p[34*EXO_LANES + l]*(Mc1_3*what1 + Mc2_3*what2 + x24*what3 - state[14*EXO_LANES + l]);
      const double x99 = -x98;
      const double x101 = Mc1_3*x80 + Mc2_3*x85 + x24*x90 + cc_3 + x99;
      const double x102 = x65 + x101;
      const double M_y0_3 = -x43 - M_L3_1*M_y0_1 - M_L3_2*M_y0_2 - c_3 + x100 + x102;
      const double M_x0_3 = M_iD3*M_y0_3;
      const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = M_x0_3;
      const double theta1 = p[35*EXO_LANES + l];
      const double x103 = -q1 - x78;
      dx[6*EXO_LANES + l] = -2*theta1*x103 - x76;
      const double hgo_uses_tauhat = p[73*EXO_LANES + l];
      const double Mc_iD1 = 1.0/Mc1_1;
      const double Mc_L2_1 = Mc1_2*Mc_iD1;
      const double Mc_L3_1 = Mc1_3*Mc_iD1;
      const double Mc_U3_2 = Mc2_3 - Mc_L3_1*Mc1_2;
      const double Mc_D2 = x25 - Mc_L2_1*Mc1_2;
      const double Mc_iD2 = 1.0/Mc_D2;
      const double Mc_L3_2 = Mc_U3_2*Mc_iD2;
      const double Mc_D3 = x24 - Mc_L3_1*Mc1_3 - Mc_L3_2*Mc_U3_2;
      const double Mc_iD3 = 1.0/Mc_D3;
      const double Mc_y0_2 = -Mc_L2_1*x68 - x94;
      const double Mc_y0_3 = -Mc_L3_1*x68 - Mc_L3_2*Mc_y0_2 - x99;
      const double Mc_x0_3 = Mc_iD3*Mc_y0_3;
      const double Mc_x0_2 = -Mc_L3_2*Mc_x0_3 + Mc_iD2*Mc_y0_2;
      const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 - Mc_L3_1*Mc_x0_3 + Mc_iD1*x68;
      const double Mc_y1_2 = -Mc_L2_1*x75 - x93;
      const double Mc_y1_3 = -Mc_L3_1*x75 - Mc_L3_2*Mc_y1_2 - x98;
      const double Mc_x1_3 = Mc_iD3*Mc_y1_3;
      const double Mc_x1_2 = -Mc_L3_2*Mc_x1_3 + Mc_iD2*Mc_y1_2;
      const double Mc_x1_1 = -Mc_L2_1*Mc_x1_2 - Mc_L3_1*Mc_x1_3 + Mc_iD1*x75;
      dx[7*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + q1d_ddot - x103*theta1*theta1 - x77 - x79;
      const double theta2 = p[36*EXO_LANES + l];
      const double x104 = -q2 - x83;
      dx[8*EXO_LANES + l] = -2*theta2*x104 - x81;
      dx[9*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + q2d_ddot - x104*theta2*theta2 - x82 - x84;
      const double theta3 = p[37*EXO_LANES + l];
      const double x105 = -q3 - x88;
      dx[10*EXO_LANES + l] = -2*theta3*x105 - x86;
      dx[11*EXO_LANES + l] = Mc_x0_3*hgo_uses_tauhat + Mc_x1_3 + q3d_ddot - x105*theta3*theta3 - x87 - x89;
      const double x108 = what1*x51;
      const double x109 = x108*x15;
      const double x110 = x108*x17;
      const double x106 = -what2*x47 + x49 + x56;
      const double x107 = x106 + x53 + x54;
      const double x111 = what1*x47;
      const double x112 = -what2*x55 + x62;
      const double x113 = x111 + x112;
      dx[12*EXO_LANES + l] = -what1*x107 + what2*(x109 + x110 - x111 + x56) + what3*x113 + x68 + x91;
      dx[13*EXO_LANES + l] = what1*(x107 - x109 - x110 + x111) - what3*x112 - x57 + x93 + x96;
      dx[14*EXO_LANES + l] = what1*(-x106 - x113) + what2*(x112 + x56) + x101 + x98;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, xi1, xi2, xi3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dxi1, dxi2, dxi3
 */
void exo3_lanes_hgo_do_momentum_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, const double * restrict ref, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double q1dot = state[1*EXO_LANES + l];
      dx[l] = q1dot;
      const double plant_d1 = p[6*EXO_LANES + l], plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l];
      const double plant_m3 = p[2*EXO_LANES + l], plant_l1 = p[3*EXO_LANES + l];
      const double x0 = plant_l1*plant_l1;
      const double cos_q2 = trig[3*EXO_LANES + l];
      const double x1 = cos_q2*plant_l1;
      const double plant_d2 = p[7*EXO_LANES + l];
      const double x2 = plant_d2*plant_m2;
      const double x3 = x1*x2;
      const double plant_l2 = p[4*EXO_LANES + l];
      const double x4 = plant_l2*plant_m3;
      const double x5 = x1*x4;
      const double sin_q3 = trig[4*EXO_LANES + l], plant_d3 = p[8*EXO_LANES + l];
      const double x8 = plant_d3*x4;
      const double x9 = sin_q3*x8;
      const double x10 = p[11*EXO_LANES + l] + plant_m3*(plant_d3*plant_d3);
      const double x11 = p[10*EXO_LANES + l] + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
      const double x6 = plant_d3*plant_l1*plant_m3;
      const double cos_q3 = trig[5*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
      const double x7 = sin_q2_m_q3*x6;
      const double M1_1 = p[9*EXO_LANES + l] + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7;
      const double M_iD1 = 1.0/M1_1;
      const double M1_2 = -x11 - x3 - x5 - x7;
      const double M_L2_1 = M1_2*M_iD1;
      const double x12 = x10 - x9;
      const double M1_3 = x12 + x7;
      const double M_L3_1 = M1_3*M_iD1;
      const double friction_fc1 = p[66*EXO_LANES + l], on = dist_on[l];
      const double x88 = 1.0/p[69*EXO_LANES + l];
      const double cos_q1 = trig[1*EXO_LANES + l], sin_q1 = trig[0*EXO_LANES + l];
      const double x40 = plant_l1*sin_q1;
      const double q1 = state[0*EXO_LANES + l], q2 = state[2*EXO_LANES + l], q2dot = state[3*EXO_LANES + l];
      const double q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double x90 = p[48*EXO_LANES + l]*(q1 - q1dot*p[54*EXO_LANES + l]) + p[50*EXO_LANES + l]*(q2 - q2dot*p[56*EXO_LANES + l]) + p[52*EXO_LANES + l]*(q3 - q3dot*p[58*EXO_LANES + l]);
      const double x91 = p[47*EXO_LANES + l]*(q1 - q1dot*p[53*EXO_LANES + l]) + p[49*EXO_LANES + l]*(q2 - q2dot*p[55*EXO_LANES + l]) + p[51*EXO_LANES + l]*(q3 - q3dot*p[57*EXO_LANES + l]);
      const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
      const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
      const double x92 = plant_d3*sin_q1_m_q2_p_q3;
      const double x93 = cos_q1_m_q2*plant_l2 - x92;
      const double x44 = plant_l2*sin_q1_m_q2;
      const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
      const double x42 = cos_q1_m_q2_p_q3*plant_d3;
      const double x89 = x42 + x44;
      const double x94 = p[59*EXO_LANES + l] + x90*(x40 + x89) + x91*(cos_q1*plant_l1 + x93);
      const double x27 = q2dot*q2dot;
      const double x29 = q3dot*q3dot;
      const double x30 = 2*q1dot;
      const double x31 = q3dot*x30;
      const double x32 = plant_l1*sin_q2;
      const double x33 = q2dot*x30;
      const double x34 = x32*x33;
      const double x35 = cos_q3*x8;
      const double x36 = -2*q2dot*q3dot*x35 + x29*x35 + x31*x35;
      const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double x28 = cos_q2_m_q3*x6;
      const double c_1 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q2dot + 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q2dot*q3dot + plant_d2*plant_l1*plant_m2*sin_q2*x27 + plant_l1*plant_l2*plant_m3*sin_q2*x27 - x2*x34 - x27*x28 - x28*x29 - x28*x31 - x34*x4 - x36;
      const double plant_g = p[12*EXO_LANES + l];
      const double x41 = plant_g*plant_m3;
      const double x43 = x41*x42;
      const double x45 = plant_g*sin_q1_m_q2*x2 + x41*x44 + x43;
      const double G_1 = plant_d1*plant_g*plant_m1*sin_q1 + plant_g*plant_m2*x40 + x40*x41 + x45;
      const double tau_max1 = p[70*EXO_LANES + l], ctrl_d1 = p[19*EXO_LANES + l], ctrl_m1 = p[13*EXO_LANES + l];
      const double ctrl_m2 = p[14*EXO_LANES + l], ctrl_m3 = p[15*EXO_LANES + l], ctrl_g = p[25*EXO_LANES + l];
      const double sin_qhat1 = trig[6*EXO_LANES + l];
      const double x63 = ctrl_g*sin_qhat1;
      const double ctrl_l1 = p[16*EXO_LANES + l];
      const double x64 = ctrl_l1*x63;
      const double ctrl_d2 = p[20*EXO_LANES + l];
      const double x15 = ctrl_d2*ctrl_m2;
      const double ctrl_l2 = p[17*EXO_LANES + l];
      const double x17 = ctrl_l2*ctrl_m3;
      const double cos_qhat1 = trig[7*EXO_LANES + l], cos_qhat2 = trig[9*EXO_LANES + l];
      const double sin_qhat2 = trig[8*EXO_LANES + l];
      const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
      const double x66 = ctrl_g*sin_qhat1_m_qhat2;
      const double ctrl_d3 = p[21*EXO_LANES + l];
      const double x19 = ctrl_d3*ctrl_m3;
      const double cos_qhat3 = trig[11*EXO_LANES + l], sin_qhat3 = trig[10*EXO_LANES + l];
      const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
      const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
      const double x65 = cos_qhat1_m_qhat2_p_qhat3*ctrl_g*x19;
      const double x67 = x15*x66 + x17*x66 + x65;
      const double Gc_1 = ctrl_d1*ctrl_m1*x63 + ctrl_m2*x64 + ctrl_m3*x64 + x67;
      const double q1d_ddot = ref[6*EXO_LANES + l], what1 = state[7*EXO_LANES + l];
      const double x69 = -what1;
      const double x70 = p[29*EXO_LANES + l]*(-ref[3*EXO_LANES + l] - x69);
      const double x71 = -state[6*EXO_LANES + l];
      const double x72 = p[26*EXO_LANES + l]*(-ref[0*EXO_LANES + l] - x71);
      const double x73 = q1d_ddot - x70 - x72;
      const double q2d_ddot = ref[7*EXO_LANES + l], what2 = state[9*EXO_LANES + l];
      const double x74 = -what2;
      const double x75 = p[30*EXO_LANES + l]*(-ref[4*EXO_LANES + l] - x74);
      const double x76 = -state[8*EXO_LANES + l];
      const double x77 = p[27*EXO_LANES + l]*(-ref[1*EXO_LANES + l] - x76);
      const double x78 = q2d_ddot - x75 - x77;
      const double q3d_ddot = ref[8*EXO_LANES + l], what3 = state[11*EXO_LANES + l];
      const double x79 = -what3;
      const double x80 = p[31*EXO_LANES + l]*(-ref[5*EXO_LANES + l] - x79);
      const double x81 = -state[10*EXO_LANES + l];
      const double x82 = p[28*EXO_LANES + l]*(-ref[2*EXO_LANES + l] - x81);
      const double x83 = q3d_ddot - x80 - x82;
      const double x13 = ctrl_l1*ctrl_l1;
      const double x14 = cos_qhat2*ctrl_l1;
      const double x16 = x14*x15;
      const double x18 = x14*x17;
      const double x22 = ctrl_d3*x17;
      const double x23 = sin_qhat3*x22;
      const double x24 = p[24*EXO_LANES + l] + ctrl_m3*(ctrl_d3*ctrl_d3);
      const double x25 = p[23*EXO_LANES + l] + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x23 + x24;
      const double x20 = ctrl_l1*x19;
      const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
      const double x21 = sin_qhat2_m_qhat3*x20;
      const double Mc1_1 = p[22*EXO_LANES + l] + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x13 + ctrl_m3*x13 + 2*x16 + 2*x18 + 2*x21 + x25;
      const double Mc1_2 = -x16 - x18 - x21 - x25;
      const double x26 = -x23 + x24;
      const double Mc1_3 = x21 + x26;
      const double x68 = p[32*EXO_LANES + l]*(Mc1_1*what1 + Mc1_2*what2 + Mc1_3*what3 - state[12*EXO_LANES + l]);
      const double x46 = what2*what2;
      const double x48 = what3*what3;
      const double x50 = 2*what1;
      const double x51 = ctrl_l1*sin_qhat2;
      const double x52 = what2*x51;
      const double x53 = x15*x52;
      const double x54 = x17*x52;
      const double x55 = cos_qhat3*x22;
      const double x56 = what3*x55;
      const double x57 = what2*x56;
      const double x58 = x48*x55 + x50*x56 - 2*x57;
      const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
      const double x47 = cos_qhat2_m_qhat3*x20;
      const double x49 = what3*x47;
      const double cc_1 = 2*cos_qhat2_m_qhat3*ctrl_d3*ctrl_l1*ctrl_m3*what1*what2 + 2*cos_qhat2_m_qhat3*ctrl_d3*ctrl_l1*ctrl_m3*what2*what3 + ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*x46 + ctrl_l1*ctrl_l2*ctrl_m3*sin_qhat2*x46 - x46*x47 - x47*x48 - x49*x50 - x50*x53 - x50*x54 - x58;
      const double x84 = Mc1_1*x73 + Mc1_2*x78 + Mc1_3*x83 + cc_1 - x68;
      const double x85 = Gc_1 + x84;
      const double x86 = fmin(fmax(x85, -tau_max1), tau_max1);
      const double x87 = -x86;
      const double M_y0_1 = -G_1 - c_1 - p[63*EXO_LANES + l]*q1dot + on*x94 - x87 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x88)
      ));
      const double M2_3 = -x12;
      const double M_U3_2 = M2_3 - M_L3_1*M1_2;
      const double M_D2 = x11 - M_L2_1*M1_2;
      const double M_iD2 = 1.0/M_D2;
      const double M_L3_2 = M_U3_2*M_iD2;
      const double M_D3 = x10 - M_L3_1*M1_3 - M_L3_2*M_U3_2;
      const double M_iD3 = 1.0/M_D3;
      const double friction_fc3 = p[68*EXO_LANES + l];
      const double x108 = p[61*EXO_LANES + l] + x42*x90 - x91*x92;
      const double x37 = q1dot*q1dot;
      const double x39 = x28*x37;
      const double c_3 = x27*x35 - x33*x35 + x35*x37 + x39;
      const double friction_fc2 = p[67*EXO_LANES + l];
      const double x101 = p[60*EXO_LANES + l] - x89*x90 - x91*x93;
      const double x38 = x32*x37;
      const double c_2 = x2*x38 + x36 + x38*x4 - x39;
      const double G_2 = -x45;
      const double tau_max2 = p[71*EXO_LANES + l];
      const double Gc_2 = -x67;
      const double Mc2_3 = -x26;
      const double x59 = what1*what1;
      const double x60 = x51*x59;
      const double x61 = x47*x59;
      const double cc_2 = x15*x60 + x17*x60 + x58 - x61;
      const double x95 = p[33*EXO_LANES + l]*(Mc1_2*what1 + x25*what2 + Mc2_3*what3 - state[13*EXO_LANES + l]);
      const double x96 = -x95;
      const double x97 = Mc1_2*x73 + x25*x78 + Mc2_3*x83 + cc_2 + x96;
      const double x98 = Gc_2 + x97;
      const double x99 = fmin(fmax(x98, -tau_max2), tau_max2);
      const double x100 = -x99;
      const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 - p[64*EXO_LANES + l]*q2dot + on*x101 - x100 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x88)
      ));
      const double tau_max3 = p[72*EXO_LANES + l];
      const double x62 = what1*x55;
      const double cc_3 = -2*what2*x62 + x46*x55 + x55*x59 + x61;
      const double x102 = p[34*EXO_LANES + l]*(Mc1_3*what1 + Mc2_3*what2 + x24*what3 - state[14*EXO_LANES + l]);
      const double x103 = -x102;
      const double x104 = Mc1_3*x73 + Mc2_3*x78 + x24*x83 + cc_3 + x103;
      const double x105 = x65 + x104;
      const double x106 = fmin(fmax(x105, -tau_max3), tau_max3);
      const double x107 = -x106;
      const double M_y0_3 = -x43 - M_L3_1*M_y0_1 - M_L3_2*M_y0_2 - c_3 - p[65*EXO_LANES + l]*q3dot + on*x108 - x107 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x88)
      ));
      const double M_x0_3 = M_iD3*M_y0_3;
      const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
      const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
      dx[EXO_LANES + l] = M_x0_1;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = M_x0_2;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = M_x0_3;
      const double theta1 = p[35*EXO_LANES + l];
      const double x109 = -q1 - x71;
      dx[6*EXO_LANES + l] = -2*theta1*x109 - x69;
      const double hgo_uses_tauhat = p[73*EXO_LANES + l];
      const double Mc_iD1 = 1.0/Mc1_1;
      const double Mc_L2_1 = Mc1_2*Mc_iD1;
      const double Mc_L3_1 = Mc1_3*Mc_iD1;
      const double Mc_U3_2 = Mc2_3 - Mc_L3_1*Mc1_2;
      const double Mc_D2 = x25 - Mc_L2_1*Mc1_2;
      const double Mc_iD2 = 1.0/Mc_D2;
      const double Mc_L3_2 = Mc_U3_2*Mc_iD2;
      const double Mc_D3 = x24 - Mc_L3_1*Mc1_3 - Mc_L3_2*Mc_U3_2;
      const double Mc_iD3 = 1.0/Mc_D3;
      const double Mc_y0_2 = -Mc_L2_1*x68 - x96;
      const double Mc_y0_3 = -Mc_L3_1*x68 - Mc_L3_2*Mc_y0_2 - x103;
      const double Mc_x0_3 = Mc_iD3*Mc_y0_3;
      const double Mc_x0_2 = -Mc_L3_2*Mc_x0_3 + Mc_iD2*Mc_y0_2;
      const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 - Mc_L3_1*Mc_x0_3 + Mc_iD1*x68;
      const double excess1 = x85 + x87;
      const double Mc_y1_1 = -excess1 - x68;
      const double excess2 = x100 + x98;
      const double Mc_y1_2 = -Mc_L2_1*Mc_y1_1 - excess2 - x95;
      const double excess3 = x105 + x107;
      const double Mc_y1_3 = -Mc_L3_1*Mc_y1_1 - Mc_L3_2*Mc_y1_2 - excess3 - x102;
      const double Mc_x1_3 = Mc_iD3*Mc_y1_3;
      const double Mc_x1_2 = -Mc_L3_2*Mc_x1_3 + Mc_iD2*Mc_y1_2;
      const double Mc_x1_1 = -Mc_L2_1*Mc_x1_2 - Mc_L3_1*Mc_x1_3 + Mc_iD1*Mc_y1_1;
      dx[7*EXO_LANES + l] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + q1d_ddot - x109*theta1*theta1 - x70 - x72;
      const double theta2 = p[36*EXO_LANES + l];
      const double x110 = -q2 - x76;
      dx[8*EXO_LANES + l] = -2*theta2*x110 - x74;
      dx[9*EXO_LANES + l] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + q2d_ddot - x110*theta2*theta2 - x75 - x77;
      const double theta3 = p[37*EXO_LANES + l];
      const double x111 = -q3 - x81;
      dx[10*EXO_LANES + l] = -2*theta3*x111 - x79;
      dx[11*EXO_LANES + l] = Mc_x0_3*hgo_uses_tauhat + Mc_x1_3 + q3d_ddot - x111*theta3*theta3 - x80 - x82;
      const double x114 = what1*x51;
      const double x115 = x114*x15;
      const double x116 = x114*x17;
      const double x112 = -what2*x47 + x49 + x56;
      const double x113 = x112 + x53 + x54;
      const double x117 = what1*x47;
      const double x118 = -what2*x55 + x62;
      const double x119 = x117 + x118;
      dx[12*EXO_LANES + l] = -excess1 - what1*x113 + what2*(x115 + x116 - x117 + x56) + what3*x119 + x68 + x84;
      dx[13*EXO_LANES + l] = -excess2 + what1*(x113 - x115 - x116 + x117) - what3*x118 - x57 + x95 + x97;
      dx[14*EXO_LANES + l] = -excess3 + what1*(-x112 - x119) + what2*(x118 + x56) + x102 + x104;
   }
}
