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

/* sin, cos of ref_freq_i t per joint: the trig input of the closed loops
 *   in[0]: 
 *   out[6]: sin(ref_freq1*t), cos(ref_freq1*t), sin(ref_freq2*t), cos(ref_freq2*t), sin(ref_freq3*t), cos(ref_freq3*t)
 */
void exo3_lanes_reference_trig(double t, const double * restrict p, const double * restrict trig, double * restrict out)
{
   (void)trig;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double ref_freq1 = p[41*EXO_LANES + l], ref_freq2 = p[42*EXO_LANES + l], ref_freq3 = p[43*EXO_LANES + l];
      const double sin_ref_freq1t = sin(ref_freq1*t);
      const double cos_ref_freq1t = cos(ref_freq1*t);
      const double sin_ref_freq2t = sin(ref_freq2*t);
      const double cos_ref_freq2t = cos(ref_freq2*t);
      const double sin_ref_freq3t = sin(ref_freq3*t);
      const double cos_ref_freq3t = cos(ref_freq3*t);
      out[l] = sin_ref_freq1t;
      out[EXO_LANES + l] = cos_ref_freq1t;
      out[2*EXO_LANES + l] = sin_ref_freq2t;
      out[3*EXO_LANES + l] = cos_ref_freq2t;
      out[4*EXO_LANES + l] = sin_ref_freq3t;
      out[5*EXO_LANES + l] = cos_ref_freq3t;
   }
}

/* q_d, qdot_d per joint (interleaved) from trig (section 6.1)
 *   in[0]: 
 *   out[6]: q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_lanes_reference(double t, const double * restrict p, const double * restrict trig, double * restrict out)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double ref_amp1 = p[38*EXO_LANES + l], ref_amp2 = p[39*EXO_LANES + l], ref_amp3 = p[40*EXO_LANES + l];
      const double ref_freq1 = p[41*EXO_LANES + l], ref_freq2 = p[42*EXO_LANES + l], ref_freq3 = p[43*EXO_LANES + l];
      const double ref_offset1 = p[44*EXO_LANES + l], ref_offset2 = p[45*EXO_LANES + l];
      const double ref_offset3 = p[46*EXO_LANES + l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], trig4 = trig[4*EXO_LANES + l], trig5 = trig[5*EXO_LANES + l];
      out[l] = ref_amp1*trig0 + ref_offset1;
      out[EXO_LANES + l] = ref_amp1*ref_freq1*trig1;
      out[2*EXO_LANES + l] = ref_amp2*trig2 + ref_offset2;
      out[3*EXO_LANES + l] = ref_amp2*ref_freq2*trig3;
      out[4*EXO_LANES + l] = ref_amp3*trig4 + ref_offset3;
      out[5*EXO_LANES + l] = ref_amp3*ref_freq3*trig5;
   }
}

/* closed loop, section 6.1: flatness law (18-19) without DO
 *   in[6]: q1, q1dot, q2, q2dot, q3, q3dot
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot
 */
void exo3_lanes_nominal_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], plant_m3 = p[2*EXO_LANES + l];
      const double plant_l1 = p[3*EXO_LANES + l], plant_l2 = p[4*EXO_LANES + l];
      const double plant_d1 = p[6*EXO_LANES + l], plant_d2 = p[7*EXO_LANES + l], plant_d3 = p[8*EXO_LANES + l];
      const double plant_I1 = p[9*EXO_LANES + l], plant_I2 = p[10*EXO_LANES + l], plant_I3 = p[11*EXO_LANES + l];
      const double plant_g = p[12*EXO_LANES + l];
      const double ctrl_m1 = p[13*EXO_LANES + l], ctrl_m2 = p[14*EXO_LANES + l], ctrl_m3 = p[15*EXO_LANES + l];
      const double ctrl_l1 = p[16*EXO_LANES + l], ctrl_l2 = p[17*EXO_LANES + l];
      const double ctrl_d1 = p[19*EXO_LANES + l], ctrl_d2 = p[20*EXO_LANES + l], ctrl_d3 = p[21*EXO_LANES + l];
      const double ctrl_I1 = p[22*EXO_LANES + l], ctrl_I2 = p[23*EXO_LANES + l], ctrl_I3 = p[24*EXO_LANES + l];
      const double ctrl_g = p[25*EXO_LANES + l];
      const double kp1 = p[26*EXO_LANES + l], kp2 = p[27*EXO_LANES + l], kp3 = p[28*EXO_LANES + l];
      const double kd1 = p[29*EXO_LANES + l], kd2 = p[30*EXO_LANES + l], kd3 = p[31*EXO_LANES + l];
      const double ref_amp1 = p[38*EXO_LANES + l], ref_amp2 = p[39*EXO_LANES + l], ref_amp3 = p[40*EXO_LANES + l];
      const double ref_freq1 = p[41*EXO_LANES + l], ref_freq2 = p[42*EXO_LANES + l], ref_freq3 = p[43*EXO_LANES + l];
      const double ref_offset1 = p[44*EXO_LANES + l], ref_offset2 = p[45*EXO_LANES + l];
      const double ref_offset3 = p[46*EXO_LANES + l];
      const double tau_load1 = p[59*EXO_LANES + l], tau_load2 = p[60*EXO_LANES + l], tau_load3 = p[61*EXO_LANES + l];
      const double k11 = p[47*EXO_LANES + l], k12 = p[48*EXO_LANES + l], k21 = p[49*EXO_LANES + l];
      const double k22 = p[50*EXO_LANES + l], k31 = p[51*EXO_LANES + l], k32 = p[52*EXO_LANES + l];
      const double r11 = p[53*EXO_LANES + l], r12 = p[54*EXO_LANES + l], r21 = p[55*EXO_LANES + l];
      const double r22 = p[56*EXO_LANES + l], r31 = p[57*EXO_LANES + l], r32 = p[58*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], trig4 = trig[4*EXO_LANES + l], trig5 = trig[5*EXO_LANES + l];
      const double sin_q1 = trig[6*EXO_LANES + l], cos_q1 = trig[7*EXO_LANES + l], sin_q2 = trig[8*EXO_LANES + l];
      const double cos_q2 = trig[9*EXO_LANES + l], sin_q3 = trig[10*EXO_LANES + l], cos_q3 = trig[11*EXO_LANES + l];
      const double x0 = plant_l1*plant_l1;
      const double x1 = plant_d2*plant_m2;
      const double x2 = cos_q2*plant_l1;
      const double x3 = x1*x2;
      const double x4 = plant_l2*plant_m3;
      const double x5 = x2*x4;
      const double x6 = cos_q2*sin_q3 - cos_q3*sin_q2;
      const double x7 = -x6;
      const double x8 = plant_d3*plant_l1*plant_m3;
      const double x9 = x7*x8;
      const double x10 = plant_d3*x4;
      const double x11 = sin_q3*x10;
      const double x12 = plant_I3 + plant_m3*(plant_d3*plant_d3);
      const double x13 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x11 + x12;
      const double x14 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x13 + 2*x3 + 2*x5 + 2*x9);
      const double x15 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21) + k31*(q3 - q3dot*r31);
      const double x16 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x17 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double x18 = plant_d3*(cos_q1*x6 + sin_q1*x17);
      const double x19 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22) + k32*(q3 - q3dot*r32);
      const double x20 = plant_l1*sin_q1;
      const double x21 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x22 = plant_l2*x21;
      const double x23 = cos_q1*x17 - sin_q1*x6;
      const double x24 = plant_d3*x23;
      const double x25 = x22 + x24;
      const double x26 = ref_amp1*trig0;
      const double x27 = -kd1*(q1dot - ref_amp1*ref_freq1*trig1) - kp1*(q1 - ref_offset1 - x26) - x26*ref_freq1*ref_freq1;
      const double x28 = ctrl_l1*ctrl_l1;
      const double x29 = cos_q2*ctrl_l1;
      const double x30 = ctrl_d2*ctrl_m2;
      const double x31 = x29*x30;
      const double x32 = ctrl_l2*ctrl_m3;
      const double x33 = x29*x32;
      const double x34 = ctrl_l1*ctrl_m3;
      const double x35 = ctrl_d3*x34;
      const double x36 = x35*x7;
      const double x37 = ctrl_d3*x32;
      const double x38 = sin_q3*x37;
      const double x39 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
      const double x40 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x38 + x39;
      const double x41 = ref_amp2*trig2;
      const double x42 = -kd2*(q2dot - ref_amp2*ref_freq2*trig3) - kp2*(q2 - ref_offset2 - x41) - x41*ref_freq2*ref_freq2;
      const double x43 = -x31 - x33 - x36 - x40;
      const double x44 = -x38 + x39;
      const double x45 = x36 + x44;
      const double x46 = ref_amp3*trig4;
      const double x47 = -kd3*(q3dot - ref_amp3*ref_freq3*trig5) - kp3*(q3 - ref_offset3 - x46) - x46*ref_freq3*ref_freq3;
      const double x48 = ctrl_g*sin_q1;
      const double x49 = ctrl_g*x21;
      const double x50 = x30*x49;
      const double x51 = x32*x49;
      const double x52 = plant_g*x20;
      const double x53 = plant_g*x1*x21;
      const double x54 = plant_g*plant_m3;
      const double x55 = x22*x54;
      const double x56 = q3dot*q3dot;
      const double x57 = cos_q3*x56;
      const double x58 = x10*x57;
      const double x59 = q2dot*q2dot;
      const double x60 = sin_q2*x59;
      const double x61 = ctrl_l1*x60;
      const double x62 = x17*x8;
      const double x63 = x37*x57;
      const double x64 = plant_l1*x60;
      const double x65 = x17*x35;
      const double x66 = cos_q3*x37;
      const double x67 = 2*q3dot;
      const double x68 = q1dot*x67;
      const double x69 = x66*x68;
      const double x70 = cos_q3*x10;
      const double x71 = q2dot*x67;
      const double x72 = x70*x71;
      const double x73 = 2*q1dot*q2dot;
      const double x74 = sin_q2*x73;
      const double x75 = ctrl_l1*x74;
      const double x76 = x68*x70;
      const double x77 = x66*x71;
      const double x78 = plant_l1*x74;
      const double x79 = ctrl_d3*ctrl_g*ctrl_m3*x23;
      const double x80 = x24*x54;
      const double x81 = x79 - x80;
      const double x82 = ctrl_d1*ctrl_m1*x48 + ctrl_l1*ctrl_m2*x48 + on*(tau_load1 + x15*(cos_q1*plant_l1 + x16 - x18) + x19*(x20 + x25)) - plant_d1*plant_g*plant_m1*sin_q1 - plant_m2*x52 - plant_m3*x52 - x1*x64 + x1*x78 + x27*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x28 + ctrl_m3*x28 + 2*x31 + 2*x33 + 2*x36 + x40) + x30*x61 - x30*x75 + x32*x61 - x32*x75 + x34*x48 - x4*x64 + x4*x78 + x42*x43 + x45*x47 + x50 + x51 - x53 - x55 + x56*x62 - x56*x65 + x58 + x59*x62 - x59*x65 + x62*x68 - x62*x71 - x62*x73 - x63 - x65*x68 + x65*x71 + x65*x73 - x69 - x72 + x76 + x77 + x81;
      const double x83 = -x11 + x12;
      const double x84 = x83 + x9;
      const double x85 = -x13 - x3 - x5 - x9;
      const double x86 = 1.0/(x13 - x14*x85*x85);
      const double x87 = x14*x85;
      const double x88 = -x83 - x84*x87;
      const double x89 = -x44;
      const double x90 = q1dot*q1dot;
      const double x91 = sin_q2*x90;
      const double x92 = ctrl_l1*x91;
      const double x93 = plant_l1*x91;
      const double x94 = x62*x90;
      const double x95 = x65*x90;
      const double x96 = x14*x82;
      const double x97 = on*(tau_load2 + x15*(-x16 + x18) - x19*x25) - x1*x93 + x27*x43 + x30*x92 + x32*x92 - x4*x93 + x40*x42 + x47*x89 - x50 - x51 + x53 + x55 - x58 + x63 + x69 + x72 - x76 - x77 - x79 + x80 - x85*x96 + x94 - x95;
      const double x98 = (on*(tau_load3 - x15*x18 + x19*x24) + x27*x45 + x39*x47 + x42*x89 + x59*x66 - x59*x70 - x66*x73 + x66*x90 + x70*x73 - x70*x90 + x81 - x84*x96 - x86*x88*x97 - x94 + x95)*1.0/(x12 - x14*x84*x84 - x86*x88*x88);
      const double x99 = -x86*x88*x98 + x86*x97;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x14*x82 - x14*x84*x98 - x87*x99;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x99;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = x98;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.1: flatness law (18-19) without DO
 *   in[6]: q1, q1dot, q2, q2dot, q3, q3dot
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot
 */
void exo3_lanes_nominal_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], plant_m3 = p[2*EXO_LANES + l];
      const double plant_l1 = p[3*EXO_LANES + l], plant_l2 = p[4*EXO_LANES + l];
      const double plant_d1 = p[6*EXO_LANES + l], plant_d2 = p[7*EXO_LANES + l], plant_d3 = p[8*EXO_LANES + l];
      const double plant_I1 = p[9*EXO_LANES + l], plant_I2 = p[10*EXO_LANES + l], plant_I3 = p[11*EXO_LANES + l];
      const double plant_g = p[12*EXO_LANES + l];
      const double ctrl_m1 = p[13*EXO_LANES + l], ctrl_m2 = p[14*EXO_LANES + l], ctrl_m3 = p[15*EXO_LANES + l];
      const double ctrl_l1 = p[16*EXO_LANES + l], ctrl_l2 = p[17*EXO_LANES + l];
      const double ctrl_d1 = p[19*EXO_LANES + l], ctrl_d2 = p[20*EXO_LANES + l], ctrl_d3 = p[21*EXO_LANES + l];
      const double ctrl_I1 = p[22*EXO_LANES + l], ctrl_I2 = p[23*EXO_LANES + l], ctrl_I3 = p[24*EXO_LANES + l];
      const double ctrl_g = p[25*EXO_LANES + l];
      const double friction_eps = p[69*EXO_LANES + l];
      const double kp1 = p[26*EXO_LANES + l], kp2 = p[27*EXO_LANES + l], kp3 = p[28*EXO_LANES + l];
      const double kd1 = p[29*EXO_LANES + l], kd2 = p[30*EXO_LANES + l], kd3 = p[31*EXO_LANES + l];
      const double ref_amp1 = p[38*EXO_LANES + l], ref_amp2 = p[39*EXO_LANES + l], ref_amp3 = p[40*EXO_LANES + l];
      const double ref_freq1 = p[41*EXO_LANES + l], ref_freq2 = p[42*EXO_LANES + l], ref_freq3 = p[43*EXO_LANES + l];
      const double ref_offset1 = p[44*EXO_LANES + l], ref_offset2 = p[45*EXO_LANES + l];
      const double ref_offset3 = p[46*EXO_LANES + l];
      const double tau_load1 = p[59*EXO_LANES + l], tau_load2 = p[60*EXO_LANES + l], tau_load3 = p[61*EXO_LANES + l];
      const double friction_b1 = p[63*EXO_LANES + l], friction_b2 = p[64*EXO_LANES + l];
      const double friction_b3 = p[65*EXO_LANES + l];
      const double friction_fc1 = p[66*EXO_LANES + l], friction_fc2 = p[67*EXO_LANES + l];
      const double friction_fc3 = p[68*EXO_LANES + l];
      const double tau_max1 = p[70*EXO_LANES + l], tau_max2 = p[71*EXO_LANES + l], tau_max3 = p[72*EXO_LANES + l];
      const double k11 = p[47*EXO_LANES + l], k12 = p[48*EXO_LANES + l], k21 = p[49*EXO_LANES + l];
      const double k22 = p[50*EXO_LANES + l], k31 = p[51*EXO_LANES + l], k32 = p[52*EXO_LANES + l];
      const double r11 = p[53*EXO_LANES + l], r12 = p[54*EXO_LANES + l], r21 = p[55*EXO_LANES + l];
      const double r22 = p[56*EXO_LANES + l], r31 = p[57*EXO_LANES + l], r32 = p[58*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], trig4 = trig[4*EXO_LANES + l], trig5 = trig[5*EXO_LANES + l];
      const double sin_q1 = trig[6*EXO_LANES + l], cos_q1 = trig[7*EXO_LANES + l], sin_q2 = trig[8*EXO_LANES + l];
      const double cos_q2 = trig[9*EXO_LANES + l], sin_q3 = trig[10*EXO_LANES + l], cos_q3 = trig[11*EXO_LANES + l];
      const double x0 = plant_l1*plant_l1;
      const double x1 = plant_d2*plant_m2;
      const double x2 = cos_q2*plant_l1;
      const double x3 = x1*x2;
      const double x4 = plant_l2*plant_m3;
      const double x5 = x2*x4;
      const double x6 = cos_q2*sin_q3 - cos_q3*sin_q2;
      const double x7 = -x6;
      const double x8 = plant_d3*plant_l1*plant_m3;
      const double x9 = x7*x8;
      const double x10 = plant_d3*x4;
      const double x11 = sin_q3*x10;
      const double x12 = plant_I3 + plant_m3*(plant_d3*plant_d3);
      const double x13 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x11 + x12;
      const double x14 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x13 + 2*x3 + 2*x5 + 2*x9);
      const double x15 = plant_l1*sin_q1;
      const double x16 = plant_g*x15;
      const double x17 = q2dot*q2dot;
      const double x18 = sin_q2*x17;
      const double x19 = plant_l1*x18;
      const double x20 = cos_q3*x10;
      const double x21 = 2*q1dot*q3dot;
      const double x22 = x20*x21;
      const double x23 = 2*q2dot;
      const double x24 = q3dot*x23;
      const double x25 = x20*x24;
      const double x26 = q3dot*q3dot;
      const double x27 = cos_q3*x26;
      const double x28 = x10*x27;
      const double x29 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x30 = plant_g*x1*x29;
      const double x31 = plant_l2*x29;
      const double x32 = plant_g*plant_m3;
      const double x33 = x31*x32;
      const double x34 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double x35 = x34*x8;
      const double x36 = q1dot*x23;
      const double x37 = 1.0/friction_eps;
      const double x38 = cos_q1*x34 - sin_q1*x6;
      const double x39 = plant_d3*x38;
      const double x40 = x32*x39;
      const double x41 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21) + k31*(q3 - q3dot*r31);
      const double x42 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x43 = plant_d3*(cos_q1*x6 + sin_q1*x34);
      const double x44 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22) + k32*(q3 - q3dot*r32);
      const double x45 = x31 + x39;
      const double x46 = ctrl_g*sin_q1;
      const double x47 = ctrl_l1*ctrl_m3;
      const double x48 = ctrl_d2*ctrl_m2;
      const double x49 = ctrl_l1*x18;
      const double x50 = ctrl_l2*ctrl_m3;
      const double x51 = ctrl_d3*x50;
      const double x52 = cos_q3*x51;
      const double x53 = x21*x52;
      const double x54 = x24*x52;
      const double x55 = ctrl_l1*sin_q2*x36;
      const double x56 = x27*x51;
      const double x57 = ctrl_g*x29;
      const double x58 = x48*x57;
      const double x59 = x50*x57;
      const double x60 = ctrl_d3*x47;
      const double x61 = x34*x60;
      const double x62 = ctrl_d3*ctrl_g*ctrl_m3*x38;
      const double x63 = x60*x7;
      const double x64 = sin_q3*x51;
      const double x65 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
      const double x66 = -x64 + x65;
      const double x67 = x63 + x66;
      const double x68 = ref_amp3*trig4;
      const double x69 = -kd3*(q3dot - ref_amp3*ref_freq3*trig5) - kp3*(q3 - ref_offset3 - x68) - x68*ref_freq3*ref_freq3;
      const double x70 = ref_amp2*trig2;
      const double x71 = -kd2*(q2dot - ref_amp2*ref_freq2*trig3) - kp2*(q2 - ref_offset2 - x70) - x70*ref_freq2*ref_freq2;
      const double x72 = cos_q2*ctrl_l1;
      const double x73 = x48*x72;
      const double x74 = x50*x72;
      const double x75 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x64 + x65;
      const double x76 = -x63 - x73 - x74 - x75;
      const double x77 = ref_amp1*trig0;
      const double x78 = -kd1*(q1dot - ref_amp1*ref_freq1*trig1) - kp1*(q1 - ref_offset1 - x77) - x77*ref_freq1*ref_freq1;
      const double x79 = ctrl_l1*ctrl_l1;
      const double x80 = -friction_b1*q1dot + on*(tau_load1 + x41*(cos_q1*plant_l1 + x42 - x43) + x44*(x15 + x45)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x34 + plant_d3*plant_l1*plant_m3*x17*x34 + plant_d3*plant_l1*plant_m3*x26*x34 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x16 - plant_m3*x16 - x1*x19 - x19*x4 + x22 - x24*x35 - x25 + x28 - x30 - x33 - x35*x36 - x40 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x37)
      )) + fmin(fmax(ctrl_d1*ctrl_m1*x46 + ctrl_l1*ctrl_m2*x46 - x17*x61 - x21*x61 + x24*x61 - x26*x61 + x36*x61 + x46*x47 + x48*x49 - x48*x55 + x49*x50 - x50*x55 - x53 + x54 - x56 + x58 + x59 + x62 + x67*x69 + x71*x76 + x78*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x79 + ctrl_m3*x79 + 2*x63 + 2*x73 + 2*x74 + x75), -tau_max1), tau_max1);
      const double x81 = -x11 + x12;
      const double x82 = x81 + x9;
      const double x83 = -x13 - x3 - x5 - x9;
      const double x84 = 1.0/(x13 - x14*x83*x83);
      const double x85 = x14*x83;
      const double x86 = -x81 - x82*x85;
      const double x87 = q1dot*q1dot;
      const double x88 = x35*x87;
      const double x89 = x61*x87;
      const double x90 = -x66;
      const double x91 = x14*x80;
      const double x92 = sin_q2*x87;
      const double x93 = plant_l1*x92;
      const double x94 = ctrl_l1*x92;
      const double x95 = -friction_b2*q2dot + on*(tau_load2 + x41*(-x42 + x43) - x44*x45) - x1*x93 - x22 + x25 - x28 + x30 + x33 - x4*x93 + x40 - x83*x91 + x88 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x37)
      )) + fmin(fmax(x48*x94 + x50*x94 + x53 - x54 + x56 - x58 - x59 - x62 + x69*x90 + x71*x75 + x76*x78 - x89, -tau_max2), tau_max2);
      const double x96 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot - friction_b3*q3dot + on*(tau_load3 + x39*x44 - x41*x43) - x17*x20 - x20*x87 - x40 - x82*x91 - x84*x86*x95 - x88 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x37)
      )) + fmin(fmax(x17*x52 - x36*x52 + x52*x87 + x62 + x65*x69 + x67*x78 + x71*x90 + x89, -tau_max3), tau_max3))*1.0/(x12 - x14*x82*x82 - x84*x86*x86);
      const double x97 = -x84*x86*x96 + x84*x95;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x14*x80 - x14*x82*x96 - x85*x97;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x97;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = x96;
   }
}

/* closed loop, section 6.2: flatness law with DO (12), full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, z1, z2, z3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dz1, dz2, dz3
 */
void exo3_lanes_do_full_state_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], plant_m3 = p[2*EXO_LANES + l];
      const double plant_l1 = p[3*EXO_LANES + l], plant_l2 = p[4*EXO_LANES + l];
      const double plant_d1 = p[6*EXO_LANES + l], plant_d2 = p[7*EXO_LANES + l], plant_d3 = p[8*EXO_LANES + l];
      const double plant_I1 = p[9*EXO_LANES + l], plant_I2 = p[10*EXO_LANES + l], plant_I3 = p[11*EXO_LANES + l];
      const double plant_g = p[12*EXO_LANES + l];
      const double ctrl_m1 = p[13*EXO_LANES + l], ctrl_m2 = p[14*EXO_LANES + l], ctrl_m3 = p[15*EXO_LANES + l];
      const double ctrl_l1 = p[16*EXO_LANES + l], ctrl_l2 = p[17*EXO_LANES + l];
      const double ctrl_d1 = p[19*EXO_LANES + l], ctrl_d2 = p[20*EXO_LANES + l], ctrl_d3 = p[21*EXO_LANES + l];
      const double ctrl_I1 = p[22*EXO_LANES + l], ctrl_I2 = p[23*EXO_LANES + l], ctrl_I3 = p[24*EXO_LANES + l];
      const double ctrl_g = p[25*EXO_LANES + l];
      const double kp1 = p[26*EXO_LANES + l], kp2 = p[27*EXO_LANES + l], kp3 = p[28*EXO_LANES + l];
      const double kd1 = p[29*EXO_LANES + l], kd2 = p[30*EXO_LANES + l], kd3 = p[31*EXO_LANES + l];
      const double alpha1 = p[32*EXO_LANES + l], alpha2 = p[33*EXO_LANES + l], alpha3 = p[34*EXO_LANES + l];
      const double ref_amp1 = p[38*EXO_LANES + l], ref_amp2 = p[39*EXO_LANES + l], ref_amp3 = p[40*EXO_LANES + l];
      const double ref_freq1 = p[41*EXO_LANES + l], ref_freq2 = p[42*EXO_LANES + l], ref_freq3 = p[43*EXO_LANES + l];
      const double ref_offset1 = p[44*EXO_LANES + l], ref_offset2 = p[45*EXO_LANES + l];
      const double ref_offset3 = p[46*EXO_LANES + l];
      const double tau_load1 = p[59*EXO_LANES + l], tau_load2 = p[60*EXO_LANES + l], tau_load3 = p[61*EXO_LANES + l];
      const double k11 = p[47*EXO_LANES + l], k12 = p[48*EXO_LANES + l], k21 = p[49*EXO_LANES + l];
      const double k22 = p[50*EXO_LANES + l], k31 = p[51*EXO_LANES + l], k32 = p[52*EXO_LANES + l];
      const double r11 = p[53*EXO_LANES + l], r12 = p[54*EXO_LANES + l], r21 = p[55*EXO_LANES + l];
      const double r22 = p[56*EXO_LANES + l], r31 = p[57*EXO_LANES + l], r32 = p[58*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double z1 = state[6*EXO_LANES + l], z2 = state[7*EXO_LANES + l], z3 = state[8*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], trig4 = trig[4*EXO_LANES + l], trig5 = trig[5*EXO_LANES + l];
      const double sin_q1 = trig[6*EXO_LANES + l], cos_q1 = trig[7*EXO_LANES + l], sin_q2 = trig[8*EXO_LANES + l];
      const double cos_q2 = trig[9*EXO_LANES + l], sin_q3 = trig[10*EXO_LANES + l], cos_q3 = trig[11*EXO_LANES + l];
      const double x0 = plant_l1*plant_l1;
      const double x1 = plant_d2*plant_m2;
      const double x2 = cos_q2*plant_l1;
      const double x3 = x1*x2;
      const double x4 = plant_l2*plant_m3;
      const double x5 = x2*x4;
      const double x6 = cos_q2*sin_q3 - cos_q3*sin_q2;
      const double x7 = -x6;
      const double x8 = plant_d3*plant_l1*plant_m3;
      const double x9 = x7*x8;
      const double x10 = plant_d3*x4;
      const double x11 = sin_q3*x10;
      const double x12 = plant_I3 + plant_m3*(plant_d3*plant_d3);
      const double x13 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x11 + x12;
      const double x14 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x13 + 2*x3 + 2*x5 + 2*x9);
      const double x15 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21) + k31*(q3 - q3dot*r31);
      const double x16 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x17 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double x18 = plant_d3*(cos_q1*x6 + sin_q1*x17);
      const double x19 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22) + k32*(q3 - q3dot*r32);
      const double x20 = plant_l1*sin_q1;
      const double x21 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x22 = plant_l2*x21;
      const double x23 = cos_q1*x17 - sin_q1*x6;
      const double x24 = plant_d3*x23;
      const double x25 = x22 + x24;
      const double x26 = ctrl_d3*ctrl_m3;
      const double x27 = ctrl_l1*x26;
      const double x28 = x27*x7;
      const double x29 = ctrl_l2*x26;
      const double x30 = sin_q3*x29;
      const double x31 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
      const double x32 = -x30 + x31;
      const double x33 = x28 + x32;
      const double x34 = ref_amp3*trig4;
      const double x35 = alpha3*q3dot + z3;
      const double x36 = x34*(ref_freq3*ref_freq3) + x35;
      const double x37 = -kd3*(q3dot - ref_amp3*ref_freq3*trig5) - kp3*(q3 - ref_offset3 - x34) - x36;
      const double x38 = ref_amp1*trig0;
      const double x39 = alpha1*q1dot + z1;
      const double x40 = x38*(ref_freq1*ref_freq1) + x39;
      const double x41 = -kd1*(q1dot - ref_amp1*ref_freq1*trig1) - kp1*(q1 - ref_offset1 - x38) - x40;
      const double x42 = ctrl_l1*ctrl_l1;
      const double x43 = cos_q2*ctrl_l1;
      const double x44 = ctrl_d2*ctrl_m2;
      const double x45 = x43*x44;
      const double x46 = ctrl_l2*ctrl_m3;
      const double x47 = x43*x46;
      const double x48 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x30 + x31;
      const double x49 = ref_amp2*trig2;
      const double x50 = alpha2*q2dot + z2;
      const double x51 = x49*(ref_freq2*ref_freq2) + x50;
      const double x52 = -kd2*(q2dot - ref_amp2*ref_freq2*trig3) - kp2*(q2 - ref_offset2 - x49) - x51;
      const double x53 = -x28 - x45 - x47 - x48;
      const double x54 = ctrl_g*sin_q1;
      const double x55 = ctrl_l1*x54;
      const double x56 = ctrl_g*x21;
      const double x57 = x44*x56;
      const double x58 = x46*x56;
      const double x59 = plant_g*x20;
      const double x60 = plant_g*x1*x21;
      const double x61 = plant_g*plant_m3;
      const double x62 = x22*x61;
      const double x63 = q3dot*q3dot;
      const double x64 = cos_q3*x63;
      const double x65 = x10*x64;
      const double x66 = q2dot*q2dot;
      const double x67 = sin_q2*x66;
      const double x68 = ctrl_l1*x67;
      const double x69 = x17*x8;
      const double x70 = x29*x64;
      const double x71 = plant_l1*x67;
      const double x72 = x17*x27;
      const double x73 = cos_q3*x29;
      const double x74 = 2*q3dot;
      const double x75 = q1dot*x74;
      const double x76 = x73*x75;
      const double x77 = cos_q3*x10;
      const double x78 = q2dot*x74;
      const double x79 = x77*x78;
      const double x80 = 2*q1dot*q2dot;
      const double x81 = sin_q2*x80;
      const double x82 = ctrl_l1*x81;
      const double x83 = x75*x77;
      const double x84 = x73*x78;
      const double x85 = plant_l1*x81;
      const double x86 = ctrl_g*x23*x26;
      const double x87 = x24*x61;
      const double x88 = x86 - x87;
      const double x89 = ctrl_d1*ctrl_m1*x54 + ctrl_m2*x55 + ctrl_m3*x55 + on*(tau_load1 + x15*(cos_q1*plant_l1 + x16 - x18) + x19*(x20 + x25)) - plant_d1*plant_g*plant_m1*sin_q1 - plant_m2*x59 - plant_m3*x59 - x1*x71 + x1*x85 + x33*x37 - x4*x71 + x4*x85 + x41*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x42 + ctrl_m3*x42 + 2*x28 + 2*x45 + 2*x47 + x48) + x44*x68 - x44*x82 + x46*x68 - x46*x82 + x52*x53 + x57 + x58 - x60 - x62 + x63*x69 - x63*x72 + x65 + x66*x69 - x66*x72 + x69*x75 - x69*x78 - x69*x80 - x70 - x72*x75 + x72*x78 + x72*x80 - x76 - x79 + x83 + x84 + x88;
      const double x90 = -x11 + x12;
      const double x91 = x9 + x90;
      const double x92 = -x13 - x3 - x5 - x9;
      const double x93 = 1.0/(x13 - x14*x92*x92);
      const double x94 = x14*x92;
      const double x95 = -x90 - x91*x94;
      const double x96 = -x32;
      const double x97 = q1dot*q1dot;
      const double x98 = sin_q2*x97;
      const double x99 = ctrl_l1*x98;
      const double x100 = plant_l1*x98;
      const double x101 = x69*x97;
      const double x102 = x72*x97;
      const double x103 = x14*x89;
      const double x104 = on*(tau_load2 + x15*(-x16 + x18) - x19*x25) - x1*x100 - x100*x4 + x101 - x102 - x103*x92 + x37*x96 + x41*x53 + x44*x99 + x46*x99 + x48*x52 - x57 - x58 + x60 + x62 - x65 + x70 + x76 + x79 - x83 - x84 - x86 + x87;
      const double x105 = (on*(tau_load3 - x15*x18 + x19*x24) - x101 + x102 - x103*x91 - x104*x93*x95 + x31*x37 + x33*x41 + x52*x96 + x66*x73 - x66*x77 - x73*x80 + x73*x97 + x77*x80 - x77*x97 + x88)*1.0/(x12 - x14*x91*x91 - x93*x95*x95);
      const double x106 = x104*x93 - x105*x93*x95;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = -x105*x14*x91 - x106*x94 + x14*x89;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x106;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = x105;
      dx[6*EXO_LANES + l] = -alpha1*x39 - alpha1*(-kd1*q1dot + kd1*ref_amp1*ref_freq1*trig1 - kp1*q1 + kp1*ref_amp1*trig0 + kp1*ref_offset1 - x40);
      dx[7*EXO_LANES + l] = -alpha2*x50 - alpha2*(-kd2*q2dot + kd2*ref_amp2*ref_freq2*trig3 - kp2*q2 + kp2*ref_amp2*trig2 + kp2*ref_offset2 - x51);
      dx[8*EXO_LANES + l] = -alpha3*x35 - alpha3*(-kd3*q3dot + kd3*ref_amp3*ref_freq3*trig5 - kp3*q3 + kp3*ref_amp3*trig4 + kp3*ref_offset3 - x36);
   }
}

/* closed loop, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, z1, z2, z3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dz1, dz2, dz3
 */
void exo3_lanes_do_full_state_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], plant_m3 = p[2*EXO_LANES + l];
      const double plant_l1 = p[3*EXO_LANES + l], plant_l2 = p[4*EXO_LANES + l];
      const double plant_d1 = p[6*EXO_LANES + l], plant_d2 = p[7*EXO_LANES + l], plant_d3 = p[8*EXO_LANES + l];
      const double plant_I1 = p[9*EXO_LANES + l], plant_I2 = p[10*EXO_LANES + l], plant_I3 = p[11*EXO_LANES + l];
      const double plant_g = p[12*EXO_LANES + l];
      const double ctrl_m1 = p[13*EXO_LANES + l], ctrl_m2 = p[14*EXO_LANES + l], ctrl_m3 = p[15*EXO_LANES + l];
      const double ctrl_l1 = p[16*EXO_LANES + l], ctrl_l2 = p[17*EXO_LANES + l];
      const double ctrl_d1 = p[19*EXO_LANES + l], ctrl_d2 = p[20*EXO_LANES + l], ctrl_d3 = p[21*EXO_LANES + l];
      const double ctrl_I1 = p[22*EXO_LANES + l], ctrl_I2 = p[23*EXO_LANES + l], ctrl_I3 = p[24*EXO_LANES + l];
      const double ctrl_g = p[25*EXO_LANES + l];
      const double friction_eps = p[69*EXO_LANES + l];
      const double kp1 = p[26*EXO_LANES + l], kp2 = p[27*EXO_LANES + l], kp3 = p[28*EXO_LANES + l];
      const double kd1 = p[29*EXO_LANES + l], kd2 = p[30*EXO_LANES + l], kd3 = p[31*EXO_LANES + l];
      const double alpha1 = p[32*EXO_LANES + l], alpha2 = p[33*EXO_LANES + l], alpha3 = p[34*EXO_LANES + l];
      const double ref_amp1 = p[38*EXO_LANES + l], ref_amp2 = p[39*EXO_LANES + l], ref_amp3 = p[40*EXO_LANES + l];
      const double ref_freq1 = p[41*EXO_LANES + l], ref_freq2 = p[42*EXO_LANES + l], ref_freq3 = p[43*EXO_LANES + l];
      const double ref_offset1 = p[44*EXO_LANES + l], ref_offset2 = p[45*EXO_LANES + l];
      const double ref_offset3 = p[46*EXO_LANES + l];
      const double tau_load1 = p[59*EXO_LANES + l], tau_load2 = p[60*EXO_LANES + l], tau_load3 = p[61*EXO_LANES + l];
      const double friction_b1 = p[63*EXO_LANES + l], friction_b2 = p[64*EXO_LANES + l];
      const double friction_b3 = p[65*EXO_LANES + l];
      const double friction_fc1 = p[66*EXO_LANES + l], friction_fc2 = p[67*EXO_LANES + l];
      const double friction_fc3 = p[68*EXO_LANES + l];
      const double tau_max1 = p[70*EXO_LANES + l], tau_max2 = p[71*EXO_LANES + l], tau_max3 = p[72*EXO_LANES + l];
      const double k11 = p[47*EXO_LANES + l], k12 = p[48*EXO_LANES + l], k21 = p[49*EXO_LANES + l];
      const double k22 = p[50*EXO_LANES + l], k31 = p[51*EXO_LANES + l], k32 = p[52*EXO_LANES + l];
      const double r11 = p[53*EXO_LANES + l], r12 = p[54*EXO_LANES + l], r21 = p[55*EXO_LANES + l];
      const double r22 = p[56*EXO_LANES + l], r31 = p[57*EXO_LANES + l], r32 = p[58*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double z1 = state[6*EXO_LANES + l], z2 = state[7*EXO_LANES + l], z3 = state[8*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], trig4 = trig[4*EXO_LANES + l], trig5 = trig[5*EXO_LANES + l];
      const double sin_q1 = trig[6*EXO_LANES + l], cos_q1 = trig[7*EXO_LANES + l], sin_q2 = trig[8*EXO_LANES + l];
      const double cos_q2 = trig[9*EXO_LANES + l], sin_q3 = trig[10*EXO_LANES + l], cos_q3 = trig[11*EXO_LANES + l];
      const double x0 = plant_l1*plant_l1;
      const double x1 = plant_d2*plant_m2;
      const double x2 = cos_q2*plant_l1;
      const double x3 = x1*x2;
      const double x4 = plant_l2*plant_m3;
      const double x5 = x2*x4;
      const double x6 = cos_q2*sin_q3 - cos_q3*sin_q2;
      const double x7 = -x6;
      const double x8 = plant_d3*plant_l1*plant_m3;
      const double x9 = x7*x8;
      const double x10 = plant_d3*x4;
      const double x11 = sin_q3*x10;
      const double x12 = plant_I3 + plant_m3*(plant_d3*plant_d3);
      const double x13 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x11 + x12;
      const double x14 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x13 + 2*x3 + 2*x5 + 2*x9);
      const double x15 = plant_l1*sin_q1;
      const double x16 = plant_g*x15;
      const double x17 = q2dot*q2dot;
      const double x18 = sin_q2*x17;
      const double x19 = plant_l1*x18;
      const double x20 = cos_q3*x10;
      const double x21 = 2*q1dot*q3dot;
      const double x22 = x20*x21;
      const double x23 = 2*q2dot;
      const double x24 = q3dot*x23;
      const double x25 = x20*x24;
      const double x26 = q3dot*q3dot;
      const double x27 = cos_q3*x26;
      const double x28 = x10*x27;
      const double x29 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x30 = plant_g*x1*x29;
      const double x31 = plant_l2*x29;
      const double x32 = plant_g*plant_m3;
      const double x33 = x31*x32;
      const double x34 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double x35 = x34*x8;
      const double x36 = q1dot*x23;
      const double x37 = 1.0/friction_eps;
      const double x38 = cos_q1*x34 - sin_q1*x6;
      const double x39 = plant_d3*x38;
      const double x40 = x32*x39;
      const double x41 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21) + k31*(q3 - q3dot*r31);
      const double x42 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x43 = plant_d3*(cos_q1*x6 + sin_q1*x34);
      const double x44 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22) + k32*(q3 - q3dot*r32);
      const double x45 = x31 + x39;
      const double x46 = ctrl_d3*ctrl_m3;
      const double x47 = ctrl_l1*x46;
      const double x48 = x47*x7;
      const double x49 = ctrl_l2*x46;
      const double x50 = sin_q3*x49;
      const double x51 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
      const double x52 = -x50 + x51;
      const double x53 = x48 + x52;
      const double x54 = ref_amp3*trig4;
      const double x55 = alpha3*q3dot + z3;
      const double x56 = -kd3*(q3dot - ref_amp3*ref_freq3*trig5) - kp3*(q3 - ref_offset3 - x54) - x54*ref_freq3*ref_freq3 - x55;
      const double x57 = ref_amp1*trig0;
      const double x58 = alpha1*q1dot + z1;
      const double x59 = -kd1*(q1dot - ref_amp1*ref_freq1*trig1) - kp1*(q1 - ref_offset1 - x57) - x57*ref_freq1*ref_freq1 - x58;
      const double x60 = ctrl_l1*ctrl_l1;
      const double x61 = cos_q2*ctrl_l1;
      const double x62 = ctrl_d2*ctrl_m2;
      const double x63 = x61*x62;
      const double x64 = ctrl_l2*ctrl_m3;
      const double x65 = x61*x64;
      const double x66 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x50 + x51;
      const double x67 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x60 + ctrl_m3*x60 + 2*x48 + 2*x63 + 2*x65 + x66;
      const double x68 = ref_amp2*trig2;
      const double x69 = alpha2*q2dot + z2;
      const double x70 = -kd2*(q2dot - ref_amp2*ref_freq2*trig3) - kp2*(q2 - ref_offset2 - x68) - x68*ref_freq2*ref_freq2 - x69;
      const double x71 = -x48 - x63 - x65 - x66;
      const double x72 = ctrl_g*x38*x46;
      const double x73 = ctrl_g*sin_q1;
      const double x74 = ctrl_l1*x73;
      const double x75 = ctrl_l1*x18;
      const double x76 = x34*x47;
      const double x77 = ctrl_l1*sin_q2*x36;
      const double x78 = ctrl_g*x29;
      const double x79 = x62*x78;
      const double x80 = x64*x78;
      const double x81 = x27*x49;
      const double x82 = cos_q3*x49;
      const double x83 = x21*x82;
      const double x84 = x24*x82;
      const double x85 = x79 + x80 - x81 - x83 + x84;
      const double x86 = ctrl_d1*ctrl_m1*x73 + ctrl_m2*x74 + ctrl_m3*x74 - x17*x76 - x21*x76 + x24*x76 - x26*x76 + x36*x76 + x62*x75 - x62*x77 + x64*x75 - x64*x77 + x72 + x85;
      const double x87 = -fmin(fmax(x53*x56 + x59*x67 + x70*x71 + x86, -tau_max1), tau_max1);
      const double x88 = -friction_b1*q1dot + on*(tau_load1 + x41*(cos_q1*plant_l1 + x42 - x43) + x44*(x15 + x45)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x34 + plant_d3*plant_l1*plant_m3*x17*x34 + plant_d3*plant_l1*plant_m3*x26*x34 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x16 - plant_m3*x16 - x1*x19 - x19*x4 + x22 - x24*x35 - x25 + x28 - x30 - x33 - x35*x36 - x40 - x87 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x37)
      ));
      const double x89 = -x11 + x12;
      const double x90 = x89 + x9;
      const double x91 = -x13 - x3 - x5 - x9;
      const double x92 = 1.0/(x13 - x14*x91*x91);
      const double x93 = x14*x91;
      const double x94 = -x89 - x90*x93;
      const double x95 = q1dot*q1dot;
      const double x96 = x35*x95;
      const double x97 = -x52;
      const double x98 = x76*x95;
      const double x99 = x72 + x98;
      const double x100 = x17*x82 - x36*x82 + x82*x95 + x99;
      const double x101 = -fmin(fmax(x100 + x51*x56 + x53*x59 + x70*x97, -tau_max3), tau_max3);
      const double x102 = x14*x88;
      const double x103 = sin_q2*x95;
      const double x104 = plant_l1*x103;
      const double x105 = ctrl_l1*x103;
      const double x106 = x105*x62;
      const double x107 = x105*x64;
      const double x108 = fmin(fmax(x106 + x107 + x56*x97 + x59*x71 + x66*x70 - x72 - x79 - x80 + x81 + x83 - x84 - x98, -tau_max2), tau_max2);
      const double x109 = -friction_b2*q2dot + on*(tau_load2 + x41*(-x42 + x43) - x44*x45) - x1*x104 - x102*x91 - x104*x4 + x108 - x22 + x25 - x28 + x30 + x33 + x40 + x96 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x37)
      ));
      const double x110 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot - friction_b3*q3dot + on*(tau_load3 + x39*x44 - x41*x43) - x101 - x102*x90 - x109*x92*x94 - x17*x20 - x20*x95 - x40 - x96 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x37)
      )))*1.0/(x12 - x14*x90*x90 - x92*x94*x94);
      const double x111 = x109*x92 - x110*x92*x94;
      const double x112 = x53*x53;
      const double x113 = x71*x71;
      const double x114 = x97*x97;
      const double x115 = 1.0/(-x112*x66 - x113*x51 - x114*x67 + x51*x66*x67 + 2*x53*x71*x97);
      const double x116 = -x53*x66 + x71*x97;
      const double x117 = -x100 - x101;
      const double x118 = -x51*x71 + x53*x97;
      const double x119 = -x106 - x107 + x108 + x85 + x99;
      const double x120 = -x86 - x87;
      const double x121 = x53*x71 - x67*x97;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = -x110*x14*x90 - x111*x93 + x14*x88;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x111;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = x110;
      dx[6*EXO_LANES + l] = -alpha1*x115*(x116*x117 + x118*x119 + x120*(-x114 + x51*x66)) - alpha1*x58;
      dx[7*EXO_LANES + l] = -alpha2*x115*(x117*x121 + x118*x120 + x119*(-x112 + x51*x67)) - alpha2*x69;
      dx[8*EXO_LANES + l] = -alpha3*x115*(x116*x120 + x117*(-x113 + x66*x67) + x119*x121) - alpha3*x55;
   }
}

/* closed loop, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, z1, z2, z3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dz1, dz2, dz3
 */
void exo3_lanes_hgo_do_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], plant_m3 = p[2*EXO_LANES + l];
      const double plant_l1 = p[3*EXO_LANES + l], plant_l2 = p[4*EXO_LANES + l];
      const double plant_d1 = p[6*EXO_LANES + l], plant_d2 = p[7*EXO_LANES + l], plant_d3 = p[8*EXO_LANES + l];
      const double plant_I1 = p[9*EXO_LANES + l], plant_I2 = p[10*EXO_LANES + l], plant_I3 = p[11*EXO_LANES + l];
      const double plant_g = p[12*EXO_LANES + l];
      const double ctrl_m1 = p[13*EXO_LANES + l], ctrl_m2 = p[14*EXO_LANES + l], ctrl_m3 = p[15*EXO_LANES + l];
      const double ctrl_l1 = p[16*EXO_LANES + l], ctrl_l2 = p[17*EXO_LANES + l];
      const double ctrl_d1 = p[19*EXO_LANES + l], ctrl_d2 = p[20*EXO_LANES + l], ctrl_d3 = p[21*EXO_LANES + l];
      const double ctrl_I1 = p[22*EXO_LANES + l], ctrl_I2 = p[23*EXO_LANES + l], ctrl_I3 = p[24*EXO_LANES + l];
      const double ctrl_g = p[25*EXO_LANES + l];
      const double hgo_uses_tauhat = p[73*EXO_LANES + l];
      const double kp1 = p[26*EXO_LANES + l], kp2 = p[27*EXO_LANES + l], kp3 = p[28*EXO_LANES + l];
      const double kd1 = p[29*EXO_LANES + l], kd2 = p[30*EXO_LANES + l], kd3 = p[31*EXO_LANES + l];
      const double alpha1 = p[32*EXO_LANES + l], alpha2 = p[33*EXO_LANES + l], alpha3 = p[34*EXO_LANES + l];
      const double theta1 = p[35*EXO_LANES + l], theta2 = p[36*EXO_LANES + l], theta3 = p[37*EXO_LANES + l];
      const double ref_amp1 = p[38*EXO_LANES + l], ref_amp2 = p[39*EXO_LANES + l], ref_amp3 = p[40*EXO_LANES + l];
      const double ref_freq1 = p[41*EXO_LANES + l], ref_freq2 = p[42*EXO_LANES + l], ref_freq3 = p[43*EXO_LANES + l];
      const double ref_offset1 = p[44*EXO_LANES + l], ref_offset2 = p[45*EXO_LANES + l];
      const double ref_offset3 = p[46*EXO_LANES + l];
      const double tau_load1 = p[59*EXO_LANES + l], tau_load2 = p[60*EXO_LANES + l], tau_load3 = p[61*EXO_LANES + l];
      const double k11 = p[47*EXO_LANES + l], k12 = p[48*EXO_LANES + l], k21 = p[49*EXO_LANES + l];
      const double k22 = p[50*EXO_LANES + l], k31 = p[51*EXO_LANES + l], k32 = p[52*EXO_LANES + l];
      const double r11 = p[53*EXO_LANES + l], r12 = p[54*EXO_LANES + l], r21 = p[55*EXO_LANES + l];
      const double r22 = p[56*EXO_LANES + l], r31 = p[57*EXO_LANES + l], r32 = p[58*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double qhat1 = state[6*EXO_LANES + l], what1 = state[7*EXO_LANES + l], qhat2 = state[8*EXO_LANES + l];
      const double what2 = state[9*EXO_LANES + l], qhat3 = state[10*EXO_LANES + l], what3 = state[11*EXO_LANES + l];
      const double z1 = state[12*EXO_LANES + l], z2 = state[13*EXO_LANES + l], z3 = state[14*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], trig4 = trig[4*EXO_LANES + l], trig5 = trig[5*EXO_LANES + l];
      const double sin_q1 = trig[6*EXO_LANES + l], cos_q1 = trig[7*EXO_LANES + l], sin_q2 = trig[8*EXO_LANES + l];
      const double cos_q2 = trig[9*EXO_LANES + l], sin_q3 = trig[10*EXO_LANES + l], cos_q3 = trig[11*EXO_LANES + l];
      const double sin_qhat1 = trig[12*EXO_LANES + l], cos_qhat1 = trig[13*EXO_LANES + l];
      const double sin_qhat2 = trig[14*EXO_LANES + l], cos_qhat2 = trig[15*EXO_LANES + l];
      const double sin_qhat3 = trig[16*EXO_LANES + l], cos_qhat3 = trig[17*EXO_LANES + l];
      const double x0 = plant_l1*plant_l1;
      const double x1 = plant_d2*plant_m2;
      const double x2 = cos_q2*plant_l1;
      const double x3 = x1*x2;
      const double x4 = plant_l2*plant_m3;
      const double x5 = x2*x4;
      const double x6 = cos_q2*sin_q3 - cos_q3*sin_q2;
      const double x7 = plant_d3*plant_l1*plant_m3;
      const double x8 = -x6*x7;
      const double x9 = plant_d3*x4;
      const double x10 = sin_q3*x9;
      const double x11 = plant_I3 + plant_m3*(plant_d3*plant_d3);
      const double x12 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x10 + x11;
      const double x13 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x12 + 2*x3 + 2*x5 + 2*x8);
      const double x14 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21) + k31*(q3 - q3dot*r31);
      const double x15 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x16 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double x17 = plant_d3*(cos_q1*x6 + sin_q1*x16);
      const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22) + k32*(q3 - q3dot*r32);
      const double x19 = plant_l1*sin_q1;
      const double x20 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x21 = plant_l2*x20;
      const double x22 = plant_d3*(cos_q1*x16 - sin_q1*x6);
      const double x23 = x21 + x22;
      const double x24 = cos_qhat2*sin_qhat3 - cos_qhat3*sin_qhat2;
      const double x25 = ctrl_d3*ctrl_m3;
      const double x26 = ctrl_l1*x25;
      const double x27 = -x24*x26;
      const double x28 = ctrl_l2*x25;
      const double x29 = sin_qhat3*x28;
      const double x30 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
      const double x31 = -x29 + x30;
      const double x32 = x27 + x31;
      const double x33 = -what3;
      const double x34 = -qhat3;
      const double x35 = ref_amp3*trig4;
      const double x36 = alpha3*what3 + z3;
      const double x37 = x35*(ref_freq3*ref_freq3) + x36;
      const double x38 = -kd3*(-ref_amp3*ref_freq3*trig5 - x33) - kp3*(-ref_offset3 - x34 - x35) - x37;
      const double x39 = -what1;
      const double x40 = -qhat1;
      const double x41 = ref_amp1*trig0;
      const double x42 = alpha1*what1 + z1;
      const double x43 = x41*(ref_freq1*ref_freq1) + x42;
      const double x44 = -kd1*(-ref_amp1*ref_freq1*trig1 - x39) - kp1*(-ref_offset1 - x40 - x41) - x43;
      const double x45 = ctrl_l1*ctrl_l1;
      const double x46 = cos_qhat2*ctrl_l1;
      const double x47 = ctrl_d2*ctrl_m2;
      const double x48 = x46*x47;
      const double x49 = ctrl_l2*ctrl_m3;
      const double x50 = x46*x49;
      const double x51 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x29 + x30;
      const double x52 = -what2;
      const double x53 = -qhat2;
      const double x54 = ref_amp2*trig2;
      const double x55 = alpha2*what2 + z2;
      const double x56 = x54*(ref_freq2*ref_freq2) + x55;
      const double x57 = -kd2*(-ref_amp2*ref_freq2*trig3 - x52) - kp2*(-ref_offset2 - x53 - x54) - x56;
      const double x58 = -x27 - x48 - x50 - x51;
      const double x59 = ctrl_g*sin_qhat1;
      const double x60 = ctrl_l1*x59;
      const double x61 = ctrl_g*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
      const double x62 = x47*x61;
      const double x63 = x49*x61;
      const double x64 = plant_g*x19;
      const double x65 = plant_g*x1*x20;
      const double x66 = plant_g*plant_m3;
      const double x67 = x21*x66;
      const double x68 = q3dot*q3dot;
      const double x69 = cos_q3*x9;
      const double x70 = x68*x69;
      const double x71 = what2*what2;
      const double x72 = ctrl_l1*sin_qhat2;
      const double x73 = x71*x72;
      const double x74 = q2dot*q2dot;
      const double x75 = x16*x7;
      const double x76 = what3*what3;
      const double x77 = cos_qhat3*x28;
      const double x78 = x76*x77;
      const double x79 = plant_l1*sin_q2;
      const double x80 = x74*x79;
      const double x81 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
      const double x82 = x26*x81;
      const double x83 = 2*q2dot;
      const double x84 = q3dot*x83;
      const double x85 = x69*x84;
      const double x86 = 2*what1;
      const double x87 = what3*x86;
      const double x88 = x77*x87;
      const double x89 = q1dot*x83;
      const double x90 = what2*x86;
      const double x91 = x72*x90;
      const double x92 = 2*q1dot*q3dot;
      const double x93 = x69*x92;
      const double x94 = 2*what2*what3;
      const double x95 = x77*x94;
      const double x96 = x79*x89;
      const double x97 = ctrl_g*x25*(cos_qhat1*x81 - sin_qhat1*x24);
      const double x98 = x22*x66;
      const double x99 = x97 - x98;
      const double x100 = ctrl_d1*ctrl_m1*x59 + ctrl_m2*x60 + ctrl_m3*x60 + on*(tau_load1 + x14*(cos_q1*plant_l1 + x15 - x17) + x18*(x19 + x23)) - plant_d1*plant_g*plant_m1*sin_q1 - plant_m2*x64 - plant_m3*x64 - x1*x80 + x1*x96 + x32*x38 - x4*x80 + x4*x96 + x44*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x45 + ctrl_m3*x45 + 2*x27 + 2*x48 + 2*x50 + x51) + x47*x73 - x47*x91 + x49*x73 - x49*x91 + x57*x58 + x62 + x63 - x65 - x67 + x68*x75 + x70 - x71*x82 + x74*x75 - x75*x84 - x75*x89 + x75*x92 - x76*x82 - x78 - x82*x87 + x82*x90 + x82*x94 - x85 - x88 + x93 + x95 + x99;
      const double x101 = -x10 + x11;
      const double x102 = x101 + x8;
      const double x103 = -x12 - x3 - x5 - x8;
      const double x104 = 1.0/(x12 - x13*x103*x103);
      const double x105 = x103*x13;
      const double x106 = -x101 - x102*x105;
      const double x107 = -x31;
      const double x108 = what1*what1;
      const double x109 = x108*x72;
      const double x110 = q1dot*q1dot;
      const double x111 = x110*x79;
      const double x112 = x110*x75;
      const double x113 = x108*x82;
      const double x114 = x100*x13;
      const double x115 = on*(tau_load2 + x14*(-x15 + x17) - x18*x23) - x1*x111 - x103*x114 + x107*x38 + x109*x47 + x109*x49 - x111*x4 + x112 - x113 + x44*x58 + x51*x57 - x62 - x63 + x65 + x67 - x70 + x78 + x85 + x88 - x93 - x95 - x97 + x98;
      const double x116 = (on*(tau_load3 - x14*x17 + x18*x22) - x102*x114 - x104*x106*x115 + x107*x57 + x108*x77 - x110*x69 - x112 + x113 + x30*x38 + x32*x44 - x69*x74 + x69*x89 + x71*x77 - x77*x90 + x99)*1.0/(-x104*x106*x106 + x11 - x13*x102*x102);
      const double x117 = -x104*x106*x116 + x104*x115;
      const double x118 = -q1 - x40;
      const double x119 = -kd1*ref_amp1*ref_freq1*trig1 + kd1*what1 + kp1*qhat1 - kp1*ref_amp1*trig0 - kp1*ref_offset1 + x43;
      const double x120 = -q2 - x53;
      const double x121 = -kd2*ref_amp2*ref_freq2*trig3 + kd2*what2 + kp2*qhat2 - kp2*ref_amp2*trig2 - kp2*ref_offset2 + x56;
      const double x122 = -q3 - x34;
      const double x123 = -kd3*ref_amp3*ref_freq3*trig5 + kd3*what3 + kp3*qhat3 - kp3*ref_amp3*trig4 - kp3*ref_offset3 + x37;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x100*x13 - x102*x116*x13 - x105*x117;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x117;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = x116;
      dx[6*EXO_LANES + l] = -2*theta1*x118 - x39;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x42 - x118*theta1*theta1 - x119;
      dx[8*EXO_LANES + l] = -2*theta2*x120 - x52;
      dx[9*EXO_LANES + l] = hgo_uses_tauhat*x55 - x120*theta2*theta2 - x121;
      dx[10*EXO_LANES + l] = -2*theta3*x122 - x33;
      dx[11*EXO_LANES + l] = hgo_uses_tauhat*x36 - x122*theta3*theta3 - x123;
      dx[12*EXO_LANES + l] = alpha1*x119 - alpha1*x42;
      dx[13*EXO_LANES + l] = alpha2*x121 - alpha2*x55;
      dx[14*EXO_LANES + l] = alpha3*x123 - alpha3*x36;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, z1, z2, z3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dz1, dz2, dz3
 */
void exo3_lanes_hgo_do_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], plant_m3 = p[2*EXO_LANES + l];
      const double plant_l1 = p[3*EXO_LANES + l], plant_l2 = p[4*EXO_LANES + l];
      const double plant_d1 = p[6*EXO_LANES + l], plant_d2 = p[7*EXO_LANES + l], plant_d3 = p[8*EXO_LANES + l];
      const double plant_I1 = p[9*EXO_LANES + l], plant_I2 = p[10*EXO_LANES + l], plant_I3 = p[11*EXO_LANES + l];
      const double plant_g = p[12*EXO_LANES + l];
      const double ctrl_m1 = p[13*EXO_LANES + l], ctrl_m2 = p[14*EXO_LANES + l], ctrl_m3 = p[15*EXO_LANES + l];
      const double ctrl_l1 = p[16*EXO_LANES + l], ctrl_l2 = p[17*EXO_LANES + l];
      const double ctrl_d1 = p[19*EXO_LANES + l], ctrl_d2 = p[20*EXO_LANES + l], ctrl_d3 = p[21*EXO_LANES + l];
      const double ctrl_I1 = p[22*EXO_LANES + l], ctrl_I2 = p[23*EXO_LANES + l], ctrl_I3 = p[24*EXO_LANES + l];
      const double ctrl_g = p[25*EXO_LANES + l];
      const double hgo_uses_tauhat = p[73*EXO_LANES + l];
      const double friction_eps = p[69*EXO_LANES + l];
      const double kp1 = p[26*EXO_LANES + l], kp2 = p[27*EXO_LANES + l], kp3 = p[28*EXO_LANES + l];
      const double kd1 = p[29*EXO_LANES + l], kd2 = p[30*EXO_LANES + l], kd3 = p[31*EXO_LANES + l];
      const double alpha1 = p[32*EXO_LANES + l], alpha2 = p[33*EXO_LANES + l], alpha3 = p[34*EXO_LANES + l];
      const double theta1 = p[35*EXO_LANES + l], theta2 = p[36*EXO_LANES + l], theta3 = p[37*EXO_LANES + l];
      const double ref_amp1 = p[38*EXO_LANES + l], ref_amp2 = p[39*EXO_LANES + l], ref_amp3 = p[40*EXO_LANES + l];
      const double ref_freq1 = p[41*EXO_LANES + l], ref_freq2 = p[42*EXO_LANES + l], ref_freq3 = p[43*EXO_LANES + l];
      const double ref_offset1 = p[44*EXO_LANES + l], ref_offset2 = p[45*EXO_LANES + l];
      const double ref_offset3 = p[46*EXO_LANES + l];
      const double tau_load1 = p[59*EXO_LANES + l], tau_load2 = p[60*EXO_LANES + l], tau_load3 = p[61*EXO_LANES + l];
      const double friction_b1 = p[63*EXO_LANES + l], friction_b2 = p[64*EXO_LANES + l];
      const double friction_b3 = p[65*EXO_LANES + l];
      const double friction_fc1 = p[66*EXO_LANES + l], friction_fc2 = p[67*EXO_LANES + l];
      const double friction_fc3 = p[68*EXO_LANES + l];
      const double tau_max1 = p[70*EXO_LANES + l], tau_max2 = p[71*EXO_LANES + l], tau_max3 = p[72*EXO_LANES + l];
      const double k11 = p[47*EXO_LANES + l], k12 = p[48*EXO_LANES + l], k21 = p[49*EXO_LANES + l];
      const double k22 = p[50*EXO_LANES + l], k31 = p[51*EXO_LANES + l], k32 = p[52*EXO_LANES + l];
      const double r11 = p[53*EXO_LANES + l], r12 = p[54*EXO_LANES + l], r21 = p[55*EXO_LANES + l];
      const double r22 = p[56*EXO_LANES + l], r31 = p[57*EXO_LANES + l], r32 = p[58*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double qhat1 = state[6*EXO_LANES + l], what1 = state[7*EXO_LANES + l], qhat2 = state[8*EXO_LANES + l];
      const double what2 = state[9*EXO_LANES + l], qhat3 = state[10*EXO_LANES + l], what3 = state[11*EXO_LANES + l];
      const double z1 = state[12*EXO_LANES + l], z2 = state[13*EXO_LANES + l], z3 = state[14*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], trig4 = trig[4*EXO_LANES + l], trig5 = trig[5*EXO_LANES + l];
      const double sin_q1 = trig[6*EXO_LANES + l], cos_q1 = trig[7*EXO_LANES + l], sin_q2 = trig[8*EXO_LANES + l];
      const double cos_q2 = trig[9*EXO_LANES + l], sin_q3 = trig[10*EXO_LANES + l], cos_q3 = trig[11*EXO_LANES + l];
      const double sin_qhat1 = trig[12*EXO_LANES + l], cos_qhat1 = trig[13*EXO_LANES + l];
      const double sin_qhat2 = trig[14*EXO_LANES + l], cos_qhat2 = trig[15*EXO_LANES + l];
      const double sin_qhat3 = trig[16*EXO_LANES + l], cos_qhat3 = trig[17*EXO_LANES + l];
      const double x0 = plant_l1*plant_l1;
      const double x1 = plant_d2*plant_m2;
      const double x2 = cos_q2*plant_l1;
      const double x3 = x1*x2;
      const double x4 = plant_l2*plant_m3;
      const double x5 = x2*x4;
      const double x6 = cos_q2*sin_q3 - cos_q3*sin_q2;
      const double x7 = plant_d3*plant_l1*plant_m3;
      const double x8 = -x6*x7;
      const double x9 = plant_d3*x4;
      const double x10 = sin_q3*x9;
      const double x11 = plant_I3 + plant_m3*(plant_d3*plant_d3);
      const double x12 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x10 + x11;
      const double x13 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x12 + 2*x3 + 2*x5 + 2*x8);
      const double x14 = plant_l1*sin_q1;
      const double x15 = plant_g*x14;
      const double x16 = q2dot*q2dot;
      const double x17 = plant_l1*sin_q2;
      const double x18 = x16*x17;
      const double x19 = cos_q3*x9;
      const double x20 = 2*q1dot*q3dot*x19;
      const double x21 = 2*q2dot;
      const double x22 = q3dot*x21;
      const double x23 = x19*x22;
      const double x24 = q3dot*q3dot;
      const double x25 = x19*x24;
      const double x26 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x27 = plant_g*x1*x26;
      const double x28 = plant_l2*x26;
      const double x29 = plant_g*plant_m3;
      const double x30 = x28*x29;
      const double x31 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double x32 = x31*x7;
      const double x33 = 1.0/friction_eps;
      const double x34 = plant_d3*(cos_q1*x31 - sin_q1*x6);
      const double x35 = x29*x34;
      const double x36 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21) + k31*(q3 - q3dot*r31);
      const double x37 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x38 = plant_d3*(cos_q1*x6 + sin_q1*x31);
      const double x39 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22) + k32*(q3 - q3dot*r32);
      const double x40 = x28 + x34;
      const double x41 = cos_qhat2*sin_qhat3 - cos_qhat3*sin_qhat2;
      const double x42 = ctrl_d3*ctrl_m3;
      const double x43 = ctrl_l1*x42;
      const double x44 = -x41*x43;
      const double x45 = ctrl_l2*x42;
      const double x46 = sin_qhat3*x45;
      const double x47 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
      const double x48 = -x46 + x47;
      const double x49 = x44 + x48;
      const double x50 = -what3;
      const double x51 = -qhat3;
      const double x52 = ref_amp3*trig4;
      const double x53 = alpha3*what3 + z3;
      const double x54 = -kd3*(-ref_amp3*ref_freq3*trig5 - x50) - kp3*(-ref_offset3 - x51 - x52) - x52*ref_freq3*ref_freq3 - x53;
      const double x55 = -what1;
      const double x56 = -qhat1;
      const double x57 = ref_amp1*trig0;
      const double x58 = alpha1*what1 + z1;
      const double x59 = -kd1*(-ref_amp1*ref_freq1*trig1 - x55) - kp1*(-ref_offset1 - x56 - x57) - x57*ref_freq1*ref_freq1 - x58;
      const double x60 = ctrl_l1*ctrl_l1;
      const double x61 = cos_qhat2*ctrl_l1;
      const double x62 = ctrl_d2*ctrl_m2;
      const double x63 = x61*x62;
      const double x64 = ctrl_l2*ctrl_m3;
      const double x65 = x61*x64;
      const double x66 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x46 + x47;
      const double x67 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x60 + ctrl_m3*x60 + 2*x44 + 2*x63 + 2*x65 + x66;
      const double x68 = -what2;
      const double x69 = -qhat2;
      const double x70 = ref_amp2*trig2;
      const double x71 = alpha2*what2 + z2;
      const double x72 = -kd2*(-ref_amp2*ref_freq2*trig3 - x68) - kp2*(-ref_offset2 - x69 - x70) - x70*ref_freq2*ref_freq2 - x71;
      const double x73 = -x44 - x63 - x65 - x66;
      const double x74 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
      const double x75 = ctrl_g*x42*(cos_qhat1*x74 - sin_qhat1*x41);
      const double x76 = ctrl_g*sin_qhat1;
      const double x77 = ctrl_l1*x76;
      const double x78 = what2*what2;
      const double x79 = ctrl_l1*sin_qhat2;
      const double x80 = x78*x79;
      const double x81 = x43*x74;
      const double x82 = what3*what3;
      const double x83 = 2*what1;
      const double x84 = what2*x83;
      const double x85 = x79*x84;
      const double x86 = what3*x83;
      const double x87 = 2*what2*what3;
      const double x88 = ctrl_g*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
      const double x89 = x62*x88;
      const double x90 = x64*x88;
      const double x91 = cos_qhat3*x45;
      const double x92 = x82*x91;
      const double x93 = x86*x91;
      const double x94 = x87*x91;
      const double x95 = x89 + x90 - x92 - x93 + x94;
      const double x96 = ctrl_d1*ctrl_m1*x76 + ctrl_m2*x77 + ctrl_m3*x77 + x62*x80 - x62*x85 + x64*x80 - x64*x85 + x75 - x78*x81 - x81*x82 + x81*x84 - x81*x86 + x81*x87 + x95;
      const double x97 = -fmin(fmax(x49*x54 + x59*x67 + x72*x73 + x96, -tau_max1), tau_max1);
      const double x98 = -friction_b1*q1dot + on*(tau_load1 + x36*(cos_q1*plant_l1 + x37 - x38) + x39*(x14 + x40)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x31 + plant_d3*plant_l1*plant_m3*x16*x31 + plant_d3*plant_l1*plant_m3*x24*x31 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x15 - plant_m3*x15 - q1dot*x21*x32 - x1*x18 - x18*x4 + x20 - x22*x32 - x23 + x25 - x27 - x30 - x35 - x97 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x33)
      ));
      const double x99 = -x10 + x11;
      const double x100 = x8 + x99;
      const double x101 = -x12 - x3 - x5 - x8;
      const double x102 = 1.0/(x12 - x13*x101*x101);
      const double x103 = x101*x13;
      const double x104 = -x100*x103 - x99;
      const double x105 = q1dot*q1dot;
      const double x106 = x105*x32;
      const double x107 = -x48;
      const double x108 = what1*what1;
      const double x109 = x108*x81;
      const double x110 = x109 + x75;
      const double x111 = x108*x91 + x110 + x78*x91 - x84*x91;
      const double x112 = -fmin(fmax(x107*x72 + x111 + x47*x54 + x49*x59, -tau_max3), tau_max3);
      const double x113 = x13*x98;
      const double x114 = x105*x17;
      const double x115 = x108*x79;
      const double x116 = x115*x62;
      const double x117 = x115*x64;
      const double x118 = fmin(fmax(x107*x54 - x109 + x116 + x117 + x59*x73 + x66*x72 - x75 - x89 - x90 + x92 + x93 - x94, -tau_max2), tau_max2);
      const double x119 = -friction_b2*q2dot + on*(tau_load2 + x36*(-x37 + x38) - x39*x40) - x1*x114 - x101*x113 + x106 - x114*x4 + x118 - x20 + x23 - x25 + x27 + x30 + x35 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x33)
      ));
      const double x120 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot - friction_b3*q3dot + on*(tau_load3 + x34*x39 - x36*x38) - x100*x113 - x102*x104*x119 - x105*x19 - x106 - x112 - x16*x19 - x35 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x33)
      )))*1.0/(-x102*x104*x104 + x11 - x13*x100*x100);
      const double x121 = -x102*x104*x120 + x102*x119;
      const double x122 = -q1 - x56;
      const double x123 = x49*x49;
      const double x124 = x73*x73;
      const double x125 = x107*x107;
      const double x126 = 1.0/(2*x107*x49*x73 - x123*x66 - x124*x47 - x125*x67 + x47*x66*x67);
      const double x127 = x107*x73 - x49*x66;
      const double x128 = -x111 - x112;
      const double x129 = x107*x49 - x47*x73;
      const double x130 = x110 - x116 - x117 + x118 + x95;
      const double x131 = -x96 - x97;
      const double x132 = x126*(x127*x128 + x129*x130 + x131*(-x125 + x47*x66));
      const double x133 = -q2 - x69;
      const double x134 = -x107*x67 + x49*x73;
      const double x135 = x126*(x128*x134 + x129*x131 + x130*(-x123 + x47*x67));
      const double x136 = -q3 - x51;
      const double x137 = x126*(x127*x131 + x128*(-x124 + x66*x67) + x130*x134);
      dx[l] = q1dot;
      dx[EXO_LANES + l] = -x100*x120*x13 - x103*x121 + x13*x98;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x121;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = x120;
      dx[6*EXO_LANES + l] = -2*theta1*x122 - x55;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x58 - x122*theta1*theta1 + x132;
      dx[8*EXO_LANES + l] = -2*theta2*x133 - x68;
      dx[9*EXO_LANES + l] = hgo_uses_tauhat*x71 - x133*theta2*theta2 + x135;
      dx[10*EXO_LANES + l] = -2*theta3*x136 - x50;
      dx[11*EXO_LANES + l] = hgo_uses_tauhat*x53 - x136*theta3*theta3 + x137;
      dx[12*EXO_LANES + l] = -alpha1*x132 - alpha1*x58;
      dx[13*EXO_LANES + l] = -alpha2*x135 - alpha2*x71;
      dx[14*EXO_LANES + l] = -alpha3*x137 - alpha3*x53;
   }
}

/* closed loop, beyond the paper: momentum DO, full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, xi1, xi2, xi3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dxi1, dxi2, dxi3
 */
void exo3_lanes_do_full_state_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], plant_m3 = p[2*EXO_LANES + l];
      const double plant_l1 = p[3*EXO_LANES + l], plant_l2 = p[4*EXO_LANES + l];
      const double plant_d1 = p[6*EXO_LANES + l], plant_d2 = p[7*EXO_LANES + l], plant_d3 = p[8*EXO_LANES + l];
      const double plant_I1 = p[9*EXO_LANES + l], plant_I2 = p[10*EXO_LANES + l], plant_I3 = p[11*EXO_LANES + l];
      const double plant_g = p[12*EXO_LANES + l];
      const double ctrl_m1 = p[13*EXO_LANES + l], ctrl_m2 = p[14*EXO_LANES + l], ctrl_m3 = p[15*EXO_LANES + l];
      const double ctrl_l1 = p[16*EXO_LANES + l], ctrl_l2 = p[17*EXO_LANES + l];
      const double ctrl_d1 = p[19*EXO_LANES + l], ctrl_d2 = p[20*EXO_LANES + l], ctrl_d3 = p[21*EXO_LANES + l];
      const double ctrl_I1 = p[22*EXO_LANES + l], ctrl_I2 = p[23*EXO_LANES + l], ctrl_I3 = p[24*EXO_LANES + l];
      const double ctrl_g = p[25*EXO_LANES + l];
      const double kp1 = p[26*EXO_LANES + l], kp2 = p[27*EXO_LANES + l], kp3 = p[28*EXO_LANES + l];
      const double kd1 = p[29*EXO_LANES + l], kd2 = p[30*EXO_LANES + l], kd3 = p[31*EXO_LANES + l];
      const double alpha1 = p[32*EXO_LANES + l], alpha2 = p[33*EXO_LANES + l], alpha3 = p[34*EXO_LANES + l];
      const double ref_amp1 = p[38*EXO_LANES + l], ref_amp2 = p[39*EXO_LANES + l], ref_amp3 = p[40*EXO_LANES + l];
      const double ref_freq1 = p[41*EXO_LANES + l], ref_freq2 = p[42*EXO_LANES + l], ref_freq3 = p[43*EXO_LANES + l];
      const double ref_offset1 = p[44*EXO_LANES + l], ref_offset2 = p[45*EXO_LANES + l];
      const double ref_offset3 = p[46*EXO_LANES + l];
      const double tau_load1 = p[59*EXO_LANES + l], tau_load2 = p[60*EXO_LANES + l], tau_load3 = p[61*EXO_LANES + l];
      const double k11 = p[47*EXO_LANES + l], k12 = p[48*EXO_LANES + l], k21 = p[49*EXO_LANES + l];
      const double k22 = p[50*EXO_LANES + l], k31 = p[51*EXO_LANES + l], k32 = p[52*EXO_LANES + l];
      const double r11 = p[53*EXO_LANES + l], r12 = p[54*EXO_LANES + l], r21 = p[55*EXO_LANES + l];
      const double r22 = p[56*EXO_LANES + l], r31 = p[57*EXO_LANES + l], r32 = p[58*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double xi1 = state[6*EXO_LANES + l], xi2 = state[7*EXO_LANES + l], xi3 = state[8*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], trig4 = trig[4*EXO_LANES + l], trig5 = trig[5*EXO_LANES + l];
      const double sin_q1 = trig[6*EXO_LANES + l], cos_q1 = trig[7*EXO_LANES + l], sin_q2 = trig[8*EXO_LANES + l];
      const double cos_q2 = trig[9*EXO_LANES + l], sin_q3 = trig[10*EXO_LANES + l], cos_q3 = trig[11*EXO_LANES + l];
      const double x0 = plant_l1*plant_l1;
      const double x1 = plant_d2*plant_m2;
      const double x2 = cos_q2*plant_l1;
      const double x3 = x1*x2;
      const double x4 = plant_l2*plant_m3;
      const double x5 = x2*x4;
      const double x6 = cos_q2*sin_q3 - cos_q3*sin_q2;
      const double x7 = -x6;
      const double x8 = plant_d3*plant_l1*plant_m3;
      const double x9 = x7*x8;
      const double x10 = plant_d3*x4;
      const double x11 = sin_q3*x10;
      const double x12 = plant_I3 + plant_m3*(plant_d3*plant_d3);
      const double x13 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x11 + x12;
      const double x14 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x13 + 2*x3 + 2*x5 + 2*x9);
      const double x15 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21) + k31*(q3 - q3dot*r31);
      const double x16 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x17 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double x18 = plant_d3*(cos_q1*x6 + sin_q1*x17);
      const double x19 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22) + k32*(q3 - q3dot*r32);
      const double x20 = plant_l1*sin_q1;
      const double x21 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x22 = plant_l2*x21;
      const double x23 = cos_q1*x17 - sin_q1*x6;
      const double x24 = plant_d3*x23;
      const double x25 = x22 + x24;
      const double x26 = ctrl_l1*ctrl_m3;
      const double x27 = ctrl_d3*x26;
      const double x28 = x27*x7;
      const double x29 = ctrl_l2*ctrl_m3;
      const double x30 = ctrl_d3*x29;
      const double x31 = sin_q3*x30;
      const double x32 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
      const double x33 = -x31 + x32;
      const double x34 = x28 + x33;
      const double x35 = cos_q2*ctrl_l1;
      const double x36 = ctrl_d2*ctrl_m2;
      const double x37 = x35*x36;
      const double x38 = x29*x35;
      const double x39 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x31 + x32;
      const double x40 = -x28 - x37 - x38 - x39;
      const double x41 = ctrl_l1*ctrl_l1;
      const double x42 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x41 + ctrl_m3*x41 + 2*x28 + 2*x37 + 2*x38 + x39;
      const double x43 = ctrl_g*sin_q1;
      const double x44 = ctrl_g*x21;
      const double x45 = x36*x44;
      const double x46 = x29*x44;
      const double x47 = plant_g*x20;
      const double x48 = plant_g*x1*x21;
      const double x49 = plant_g*plant_m3;
      const double x50 = x22*x49;
      const double x51 = q3dot*q3dot;
      const double x52 = cos_q3*x51;
      const double x53 = x10*x52;
      const double x54 = q2dot*q2dot;
      const double x55 = x17*x8;
      const double x56 = sin_q2*x54;
      const double x57 = plant_l1*x56;
      const double x58 = cos_q3*x10;
      const double x59 = q3dot*x58;
      const double x60 = 2*q2dot;
      const double x61 = x59*x60;
      const double x62 = 2*q1dot;
      const double x63 = q2dot*x62;
      const double x64 = q3dot*x55;
      const double x65 = x59*x62;
      const double x66 = plant_l1*sin_q2*x63;
      const double x67 = ctrl_d3*ctrl_g*ctrl_m3*x23;
      const double x68 = x24*x49;
      const double x69 = x67 - x68;
      const double x70 = ref_amp1*trig0;
      const double x71 = -kd1*(q1dot - ref_amp1*ref_freq1*trig1) - kp1*(q1 - ref_offset1 - x70) - x70*ref_freq1*ref_freq1;
      const double x72 = ref_amp2*trig2;
      const double x73 = -kd2*(q2dot - ref_amp2*ref_freq2*trig3) - kp2*(q2 - ref_offset2 - x72) - x72*ref_freq2*ref_freq2;
      const double x74 = ref_amp3*trig4;
      const double x75 = -kd3*(q3dot - ref_amp3*ref_freq3*trig5) - kp3*(q3 - ref_offset3 - x74) - x74*ref_freq3*ref_freq3;
      const double x76 = ctrl_l1*x56;
      const double x77 = x30*x52;
      const double x78 = x17*x27;
      const double x79 = cos_q3*x30;
      const double x80 = q3dot*x79;
      const double x81 = x62*x80;
      const double x82 = ctrl_l1*sin_q2;
      const double x83 = q2dot*x82;
      const double x84 = x36*x83;
      const double x85 = x29*x83;
      const double x86 = q3dot*x78;
      const double x87 = x60*x80;
      const double x88 = q2dot*x78;
      const double x89 = 2*q3dot*x88 + x29*x76 + x34*x75 + x36*x76 + x40*x73 + x42*x71 - x51*x78 - x54*x78 - x62*x84 - x62*x85 - x62*x86 + x62*x88 - x77 - x81 + x87;
      const double x90 = -alpha1*(q1dot*x42 + q2dot*x40 + q3dot*x34 - xi1) + ctrl_d1*ctrl_m1*x43 + ctrl_l1*ctrl_m2*x43 + on*(tau_load1 + x15*(cos_q1*plant_l1 + x16 - x18) + x19*(x20 + x25)) - plant_d1*plant_g*plant_m1*sin_q1 - plant_m2*x47 - plant_m3*x47 - x1*x57 + x1*x66 + x26*x43 - x4*x57 + x4*x66 + x45 + x46 - x48 - x50 + x51*x55 + x53 + x54*x55 - x55*x63 - x60*x64 - x61 + x62*x64 + x65 + x69 + x89;
      const double x91 = -x11 + x12;
      const double x92 = x9 + x91;
      const double x93 = -x13 - x3 - x5 - x9;
      const double x94 = 1.0/(x13 - x14*x93*x93);
      const double x95 = x14*x93;
      const double x96 = -x91 - x92*x95;
      const double x97 = -x33;
      const double x98 = x14*x90;
      const double x99 = q1dot*q1dot;
      const double x100 = x55*x99;
      const double x101 = sin_q2*x99;
      const double x102 = plant_l1*x101;
      const double x103 = ctrl_l1*x101;
      const double x104 = x78*x99;
      const double x105 = x103*x29 + x103*x36 - x104 + x39*x73 + x40*x71 + x75*x97 + x77 + x81;
      const double x106 = -alpha2*(q1dot*x40 + q2dot*x39 + q3dot*x97 - xi2) + on*(tau_load2 + x15*(-x16 + x18) - x19*x25) - x1*x102 + x100 - x102*x4 + x105 - x45 - x46 + x48 + x50 - x53 + x61 - x65 - x67 + x68 - x87 - x93*x98;
      const double x107 = q1dot*x79;
      const double x108 = x104 - x107*x60 + x32*x75 + x34*x71 + x54*x79 + x73*x97 + x79*x99;
      const double x109 = (-alpha3*(q1dot*x34 + q2dot*x97 + q3dot*x32 - xi3) + on*(tau_load3 - x15*x18 + x19*x24) - x100 - x106*x94*x96 + x108 - x54*x58 + x58*x63 - x58*x99 + x69 - x92*x98)*1.0/(x12 - x14*x92*x92 - x94*x96*x96);
      const double x110 = x106*x94 - x109*x94*x96;
      const double x111 = x80 + x86 - x88;
      const double x112 = x111 + x84 + x85;
      const double x113 = q1dot*x82;
      const double x114 = x113*x36;
      const double x115 = x113*x29;
      const double x116 = q1dot*x78;
      const double x117 = -q2dot*x79 + x107;
      const double x118 = x116 + x117;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = -x109*x14*x92 - x110*x95 + x14*x90;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x110;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = x109;
      dx[6*EXO_LANES + l] = -q1dot*x112 + q2dot*(x114 + x115 - x116 + x80) + q3dot*x118 + x89;
      dx[7*EXO_LANES + l] = q1dot*(x112 - x114 - x115 + x116) - 3*q2dot*x80 - q3dot*x117 + x105;
      dx[8*EXO_LANES + l] = q1dot*(-x111 - x118) + q2dot*(x117 + x80) + x108;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: momentum DO, full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, xi1, xi2, xi3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dxi1, dxi2, dxi3
 */
void exo3_lanes_do_full_state_momentum_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], plant_m3 = p[2*EXO_LANES + l];
      const double plant_l1 = p[3*EXO_LANES + l], plant_l2 = p[4*EXO_LANES + l];
      const double plant_d1 = p[6*EXO_LANES + l], plant_d2 = p[7*EXO_LANES + l], plant_d3 = p[8*EXO_LANES + l];
      const double plant_I1 = p[9*EXO_LANES + l], plant_I2 = p[10*EXO_LANES + l], plant_I3 = p[11*EXO_LANES + l];
      const double plant_g = p[12*EXO_LANES + l];
      const double ctrl_m1 = p[13*EXO_LANES + l], ctrl_m2 = p[14*EXO_LANES + l], ctrl_m3 = p[15*EXO_LANES + l];
      const double ctrl_l1 = p[16*EXO_LANES + l], ctrl_l2 = p[17*EXO_LANES + l];
      const double ctrl_d1 = p[19*EXO_LANES + l], ctrl_d2 = p[20*EXO_LANES + l], ctrl_d3 = p[21*EXO_LANES + l];
      const double ctrl_I1 = p[22*EXO_LANES + l], ctrl_I2 = p[23*EXO_LANES + l], ctrl_I3 = p[24*EXO_LANES + l];
      const double ctrl_g = p[25*EXO_LANES + l];
      const double friction_eps = p[69*EXO_LANES + l];
      const double kp1 = p[26*EXO_LANES + l], kp2 = p[27*EXO_LANES + l], kp3 = p[28*EXO_LANES + l];
      const double kd1 = p[29*EXO_LANES + l], kd2 = p[30*EXO_LANES + l], kd3 = p[31*EXO_LANES + l];
      const double alpha1 = p[32*EXO_LANES + l], alpha2 = p[33*EXO_LANES + l], alpha3 = p[34*EXO_LANES + l];
      const double ref_amp1 = p[38*EXO_LANES + l], ref_amp2 = p[39*EXO_LANES + l], ref_amp3 = p[40*EXO_LANES + l];
      const double ref_freq1 = p[41*EXO_LANES + l], ref_freq2 = p[42*EXO_LANES + l], ref_freq3 = p[43*EXO_LANES + l];
      const double ref_offset1 = p[44*EXO_LANES + l], ref_offset2 = p[45*EXO_LANES + l];
      const double ref_offset3 = p[46*EXO_LANES + l];
      const double tau_load1 = p[59*EXO_LANES + l], tau_load2 = p[60*EXO_LANES + l], tau_load3 = p[61*EXO_LANES + l];
      const double friction_b1 = p[63*EXO_LANES + l], friction_b2 = p[64*EXO_LANES + l];
      const double friction_b3 = p[65*EXO_LANES + l];
      const double friction_fc1 = p[66*EXO_LANES + l], friction_fc2 = p[67*EXO_LANES + l];
      const double friction_fc3 = p[68*EXO_LANES + l];
      const double tau_max1 = p[70*EXO_LANES + l], tau_max2 = p[71*EXO_LANES + l], tau_max3 = p[72*EXO_LANES + l];
      const double k11 = p[47*EXO_LANES + l], k12 = p[48*EXO_LANES + l], k21 = p[49*EXO_LANES + l];
      const double k22 = p[50*EXO_LANES + l], k31 = p[51*EXO_LANES + l], k32 = p[52*EXO_LANES + l];
      const double r11 = p[53*EXO_LANES + l], r12 = p[54*EXO_LANES + l], r21 = p[55*EXO_LANES + l];
      const double r22 = p[56*EXO_LANES + l], r31 = p[57*EXO_LANES + l], r32 = p[58*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double xi1 = state[6*EXO_LANES + l], xi2 = state[7*EXO_LANES + l], xi3 = state[8*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], trig4 = trig[4*EXO_LANES + l], trig5 = trig[5*EXO_LANES + l];
      const double sin_q1 = trig[6*EXO_LANES + l], cos_q1 = trig[7*EXO_LANES + l], sin_q2 = trig[8*EXO_LANES + l];
      const double cos_q2 = trig[9*EXO_LANES + l], sin_q3 = trig[10*EXO_LANES + l], cos_q3 = trig[11*EXO_LANES + l];
      const double x0 = plant_l1*plant_l1;
      const double x1 = plant_d2*plant_m2;
      const double x2 = cos_q2*plant_l1;
      const double x3 = x1*x2;
      const double x4 = plant_l2*plant_m3;
      const double x5 = x2*x4;
      const double x6 = cos_q2*sin_q3 - cos_q3*sin_q2;
      const double x7 = -x6;
      const double x8 = plant_d3*plant_l1*plant_m3;
      const double x9 = x7*x8;
      const double x10 = plant_d3*x4;
      const double x11 = sin_q3*x10;
      const double x12 = plant_I3 + plant_m3*(plant_d3*plant_d3);
      const double x13 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x11 + x12;
      const double x14 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x13 + 2*x3 + 2*x5 + 2*x9);
      const double x15 = plant_l1*sin_q1;
      const double x16 = plant_g*x15;
      const double x17 = q2dot*q2dot;
      const double x18 = sin_q2*x17;
      const double x19 = plant_l1*x18;
      const double x20 = cos_q3*x10;
      const double x21 = 2*q1dot;
      const double x22 = q3dot*x20*x21;
      const double x23 = 2*q2dot;
      const double x24 = q3dot*x23;
      const double x25 = x20*x24;
      const double x26 = q3dot*q3dot;
      const double x27 = cos_q3*x26;
      const double x28 = x10*x27;
      const double x29 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x30 = plant_g*x1*x29;
      const double x31 = plant_l2*x29;
      const double x32 = plant_g*plant_m3;
      const double x33 = x31*x32;
      const double x34 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double x35 = x34*x8;
      const double x36 = 1.0/friction_eps;
      const double x37 = cos_q1*x34 - sin_q1*x6;
      const double x38 = plant_d3*x37;
      const double x39 = x32*x38;
      const double x40 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21) + k31*(q3 - q3dot*r31);
      const double x41 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x42 = plant_d3*(cos_q1*x6 + sin_q1*x34);
      const double x43 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22) + k32*(q3 - q3dot*r32);
      const double x44 = x31 + x38;
      const double x45 = ref_amp1*trig0;
      const double x46 = -kd1*(q1dot - ref_amp1*ref_freq1*trig1) - kp1*(q1 - ref_offset1 - x45) - x45*ref_freq1*ref_freq1;
      const double x47 = ctrl_l1*ctrl_l1;
      const double x48 = cos_q2*ctrl_l1;
      const double x49 = ctrl_d2*ctrl_m2;
      const double x50 = x48*x49;
      const double x51 = ctrl_l2*ctrl_m3;
      const double x52 = x48*x51;
      const double x53 = ctrl_l1*ctrl_m3;
      const double x54 = ctrl_d3*x53;
      const double x55 = x54*x7;
      const double x56 = ctrl_d3*x51;
      const double x57 = sin_q3*x56;
      const double x58 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
      const double x59 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x57 + x58;
      const double x60 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x47 + ctrl_m3*x47 + 2*x50 + 2*x52 + 2*x55 + x59;
      const double x61 = ref_amp2*trig2;
      const double x62 = -kd2*(q2dot - ref_amp2*ref_freq2*trig3) - kp2*(q2 - ref_offset2 - x61) - x61*ref_freq2*ref_freq2;
      const double x63 = -x50 - x52 - x55 - x59;
      const double x64 = -x57 + x58;
      const double x65 = x55 + x64;
      const double x66 = ref_amp3*trig4;
      const double x67 = -kd3*(q3dot - ref_amp3*ref_freq3*trig5) - kp3*(q3 - ref_offset3 - x66) - x66*ref_freq3*ref_freq3;
      const double x68 = ctrl_l1*x18;
      const double x69 = x27*x56;
      const double x70 = x34*x54;
      const double x71 = cos_q3*x56;
      const double x72 = q3dot*x71;
      const double x73 = x21*x72;
      const double x74 = ctrl_l1*sin_q2;
      const double x75 = q2dot*x74;
      const double x76 = x49*x75;
      const double x77 = x51*x75;
      const double x78 = q3dot*x70;
      const double x79 = q2dot*x72;
      const double x80 = 2*x79;
      const double x81 = q2dot*x70;
      const double x82 = ctrl_g*sin_q1;
      const double x83 = ctrl_g*x29;
      const double x84 = x49*x83;
      const double x85 = ctrl_d3*ctrl_g*ctrl_m3*x37;
      const double x86 = x51*x83;
      const double x87 = x84 + x85 + x86;
      const double x88 = -alpha1*(q1dot*x60 + q2dot*x63 + q3dot*x65 - xi1) + ctrl_d1*ctrl_m1*x82 + ctrl_l1*ctrl_m2*x82 + x53*x82 + x87;
      const double x89 = -fmin(fmax(2*q3dot*x81 - x17*x70 - x21*x76 - x21*x77 - x21*x78 + x21*x81 - x26*x70 + x46*x60 + x49*x68 + x51*x68 + x62*x63 + x65*x67 - x69 - x73 + x80 + x88, -tau_max1), tau_max1);
      const double x90 = -friction_b1*q1dot + on*(tau_load1 + x40*(cos_q1*plant_l1 + x41 - x42) + x43*(x15 + x44)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x34 + plant_d3*plant_l1*plant_m3*x17*x34 + plant_d3*plant_l1*plant_m3*x26*x34 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x16 - plant_m3*x16 - q1dot*x23*x35 - x1*x19 - x19*x4 + x22 - x24*x35 - x25 + x28 - x30 - x33 - x39 - x89 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x36)
      ));
      const double x91 = -x11 + x12;
      const double x92 = x9 + x91;
      const double x93 = -x13 - x3 - x5 - x9;
      const double x94 = 1.0/(x13 - x14*x93*x93);
      const double x95 = x14*x93;
      const double x96 = -x91 - x92*x95;
      const double x97 = q1dot*q1dot;
      const double x98 = x35*x97;
      const double x99 = q1dot*x71;
      const double x100 = x70*x97;
      const double x101 = -x64;
      const double x102 = alpha3*(q1dot*x65 + q2dot*x101 + q3dot*x58 - xi3);
      const double x103 = fmin(fmax(x100 + x101*x62 - x102 + x17*x71 - x23*x99 + x46*x65 + x58*x67 + x71*x97 + x85, -tau_max3), tau_max3);
      const double x104 = x14*x90;
      const double x105 = sin_q2*x97;
      const double x106 = plant_l1*x105;
      const double x107 = ctrl_l1*x105;
      const double x108 = -x85;
      const double x109 = alpha2*(q1dot*x63 + q2dot*x59 + q3dot*x101 - xi2);
      const double x110 = fmin(fmax(-x100 + x101*x67 + x107*x49 + x107*x51 + x108 - x109 + x46*x63 + x59*x62 + x69 + x73 - x80 - x84 - x86, -tau_max2), tau_max2);
      const double x111 = -friction_b2*q2dot + on*(tau_load2 + x40*(-x41 + x42) - x43*x44) - x1*x106 - x104*x93 - x106*x4 + x110 - x22 + x25 - x28 + x30 + x33 + x39 + x98 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x36)
      ));
      const double x112 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot - friction_b3*q3dot + on*(tau_load3 + x38*x43 - x40*x42) + x103 - x104*x92 - x111*x94*x96 - x17*x20 - x20*x97 - x39 - x98 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x36)
      )))*1.0/(x12 - x14*x92*x92 - x94*x96*x96);
      const double x113 = x111*x94 - x112*x94*x96;
      const double x114 = x72 + x78 - x81;
      const double x115 = x114 + x76 + x77;
      const double x116 = q1dot*x74;
      const double x117 = x116*x49;
      const double x118 = x116*x51;
      const double x119 = q1dot*x70;
      const double x120 = -q2dot*x71 + x99;
      const double x121 = x119 + x120;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = -x112*x14*x92 - x113*x95 + x14*x90;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x113;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = x112;
      dx[6*EXO_LANES + l] = -q1dot*x115 + q2dot*(x117 + x118 - x119 + x72) + q3dot*x121 - x88 - x89;
      dx[7*EXO_LANES + l] = q1dot*(x115 - x117 - x118 + x119) - q3dot*x120 + x109 + x110 - x79 + x87;
      dx[8*EXO_LANES + l] = q1dot*(-x114 - x121) + q2dot*(x120 + x72) + x102 + x103 + x108;
   }
}

/* closed loop, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, xi1, xi2, xi3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dxi1, dxi2, dxi3
 */
void exo3_lanes_hgo_do_momentum_lagrangian(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], plant_m3 = p[2*EXO_LANES + l];
      const double plant_l1 = p[3*EXO_LANES + l], plant_l2 = p[4*EXO_LANES + l];
      const double plant_d1 = p[6*EXO_LANES + l], plant_d2 = p[7*EXO_LANES + l], plant_d3 = p[8*EXO_LANES + l];
      const double plant_I1 = p[9*EXO_LANES + l], plant_I2 = p[10*EXO_LANES + l], plant_I3 = p[11*EXO_LANES + l];
      const double plant_g = p[12*EXO_LANES + l];
      const double ctrl_m1 = p[13*EXO_LANES + l], ctrl_m2 = p[14*EXO_LANES + l], ctrl_m3 = p[15*EXO_LANES + l];
      const double ctrl_l1 = p[16*EXO_LANES + l], ctrl_l2 = p[17*EXO_LANES + l];
      const double ctrl_d1 = p[19*EXO_LANES + l], ctrl_d2 = p[20*EXO_LANES + l], ctrl_d3 = p[21*EXO_LANES + l];
      const double ctrl_I1 = p[22*EXO_LANES + l], ctrl_I2 = p[23*EXO_LANES + l], ctrl_I3 = p[24*EXO_LANES + l];
      const double ctrl_g = p[25*EXO_LANES + l];
      const double hgo_uses_tauhat = p[73*EXO_LANES + l];
      const double kp1 = p[26*EXO_LANES + l], kp2 = p[27*EXO_LANES + l], kp3 = p[28*EXO_LANES + l];
      const double kd1 = p[29*EXO_LANES + l], kd2 = p[30*EXO_LANES + l], kd3 = p[31*EXO_LANES + l];
      const double alpha1 = p[32*EXO_LANES + l], alpha2 = p[33*EXO_LANES + l], alpha3 = p[34*EXO_LANES + l];
      const double theta1 = p[35*EXO_LANES + l], theta2 = p[36*EXO_LANES + l], theta3 = p[37*EXO_LANES + l];
      const double ref_amp1 = p[38*EXO_LANES + l], ref_amp2 = p[39*EXO_LANES + l], ref_amp3 = p[40*EXO_LANES + l];
      const double ref_freq1 = p[41*EXO_LANES + l], ref_freq2 = p[42*EXO_LANES + l], ref_freq3 = p[43*EXO_LANES + l];
      const double ref_offset1 = p[44*EXO_LANES + l], ref_offset2 = p[45*EXO_LANES + l];
      const double ref_offset3 = p[46*EXO_LANES + l];
      const double tau_load1 = p[59*EXO_LANES + l], tau_load2 = p[60*EXO_LANES + l], tau_load3 = p[61*EXO_LANES + l];
      const double k11 = p[47*EXO_LANES + l], k12 = p[48*EXO_LANES + l], k21 = p[49*EXO_LANES + l];
      const double k22 = p[50*EXO_LANES + l], k31 = p[51*EXO_LANES + l], k32 = p[52*EXO_LANES + l];
      const double r11 = p[53*EXO_LANES + l], r12 = p[54*EXO_LANES + l], r21 = p[55*EXO_LANES + l];
      const double r22 = p[56*EXO_LANES + l], r31 = p[57*EXO_LANES + l], r32 = p[58*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double qhat1 = state[6*EXO_LANES + l], what1 = state[7*EXO_LANES + l], qhat2 = state[8*EXO_LANES + l];
      const double what2 = state[9*EXO_LANES + l], qhat3 = state[10*EXO_LANES + l], what3 = state[11*EXO_LANES + l];
      const double xi1 = state[12*EXO_LANES + l], xi2 = state[13*EXO_LANES + l], xi3 = state[14*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], trig4 = trig[4*EXO_LANES + l], trig5 = trig[5*EXO_LANES + l];
      const double sin_q1 = trig[6*EXO_LANES + l], cos_q1 = trig[7*EXO_LANES + l], sin_q2 = trig[8*EXO_LANES + l];
      const double cos_q2 = trig[9*EXO_LANES + l], sin_q3 = trig[10*EXO_LANES + l], cos_q3 = trig[11*EXO_LANES + l];
      const double sin_qhat1 = trig[12*EXO_LANES + l], cos_qhat1 = trig[13*EXO_LANES + l];
      const double sin_qhat2 = trig[14*EXO_LANES + l], cos_qhat2 = trig[15*EXO_LANES + l];
      const double sin_qhat3 = trig[16*EXO_LANES + l], cos_qhat3 = trig[17*EXO_LANES + l];
      const double x0 = plant_l1*plant_l1;
      const double x1 = plant_d2*plant_m2;
      const double x2 = cos_q2*plant_l1;
      const double x3 = x1*x2;
      const double x4 = plant_l2*plant_m3;
      const double x5 = x2*x4;
      const double x6 = cos_q2*sin_q3 - cos_q3*sin_q2;
      const double x7 = plant_d3*plant_l1*plant_m3;
      const double x8 = -x6*x7;
      const double x9 = plant_d3*x4;
      const double x10 = sin_q3*x9;
      const double x11 = plant_I3 + plant_m3*(plant_d3*plant_d3);
      const double x12 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x10 + x11;
      const double x13 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x12 + 2*x3 + 2*x5 + 2*x8);
      const double x14 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21) + k31*(q3 - q3dot*r31);
      const double x15 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x16 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double x17 = plant_d3*(cos_q1*x6 + sin_q1*x16);
      const double x18 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22) + k32*(q3 - q3dot*r32);
      const double x19 = plant_l1*sin_q1;
      const double x20 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x21 = plant_l2*x20;
      const double x22 = plant_d3*(cos_q1*x16 - sin_q1*x6);
      const double x23 = x21 + x22;
      const double x24 = ctrl_g*sin_qhat1;
      const double x25 = ctrl_l1*ctrl_m3;
      const double x26 = ctrl_d2*ctrl_m2;
      const double x27 = ctrl_g*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
      const double x28 = x26*x27;
      const double x29 = ctrl_l2*ctrl_m3;
      const double x30 = x27*x29;
      const double x31 = plant_g*x19;
      const double x32 = plant_g*x1*x20;
      const double x33 = plant_g*plant_m3;
      const double x34 = x21*x33;
      const double x35 = q3dot*q3dot;
      const double x36 = cos_q3*x9;
      const double x37 = x35*x36;
      const double x38 = q2dot*q2dot;
      const double x39 = x16*x7;
      const double x40 = plant_l1*sin_q2;
      const double x41 = x38*x40;
      const double x42 = 2*q2dot;
      const double x43 = q3dot*x42;
      const double x44 = x36*x43;
      const double x45 = q1dot*x42;
      const double x46 = 2*q1dot*q3dot;
      const double x47 = x36*x46;
      const double x48 = x40*x45;
      const double x49 = cos_qhat2*sin_qhat3;
      const double x50 = -cos_qhat3*sin_qhat2 + x49;
      const double x51 = -x50;
      const double x52 = ctrl_d3*x51;
      const double x53 = x25*x52;
      const double x54 = ctrl_d3*x29;
      const double x55 = sin_qhat3*x54;
      const double x56 = ctrl_d3*ctrl_d3;
      const double x57 = ctrl_m3*x56;
      const double x58 = ctrl_I3 + x57;
      const double x59 = -x55 + x58;
      const double x60 = x53 + x59;
      const double x61 = cos_qhat2*ctrl_l1;
      const double x62 = x26*x61;
      const double x63 = x29*x61;
      const double x64 = ctrl_d2*ctrl_d2;
      const double x65 = ctrl_m2*x64;
      const double x66 = ctrl_l2*ctrl_l2;
      const double x67 = ctrl_m3*x66;
      const double x68 = 2*x55;
      const double x69 = ctrl_I2 + x58 + x65 + x67 - x68;
      const double x70 = -x53 - x62 - x63 - x69;
      const double x71 = ctrl_m1*(ctrl_d1*ctrl_d1);
      const double x72 = ctrl_l1*ctrl_l1;
      const double x73 = ctrl_m2*x72;
      const double x74 = ctrl_m3*x72;
      const double x75 = 2*x62;
      const double x76 = 2*x63;
      const double x77 = ctrl_I1 + 2*x53 + x69 + x71 + x73 + x74 + x75 + x76;
      const double x78 = alpha1*(what1*x77 + what2*x70 + what3*x60 - xi1);
      const double x79 = ref_amp1*trig0;
      const double x80 = -what1;
      const double x81 = -qhat1;
      const double x82 = -kd1*(-ref_amp1*ref_freq1*trig1 - x80) - kp1*(-ref_offset1 - x79 - x81) - x79*ref_freq1*ref_freq1;
      const double x83 = ref_amp2*trig2;
      const double x84 = -what2;
      const double x85 = -qhat2;
      const double x86 = -kd2*(-ref_amp2*ref_freq2*trig3 - x84) - kp2*(-ref_offset2 - x83 - x85) - x83*ref_freq2*ref_freq2;
      const double x87 = ref_amp3*trig4;
      const double x88 = -what3;
      const double x89 = -qhat3;
      const double x90 = -kd3*(-ref_amp3*ref_freq3*trig5 - x88) - kp3*(-ref_offset3 - x87 - x89) - x87*ref_freq3*ref_freq3;
      const double x91 = x60*x90 + x70*x86 + x77*x82;
      const double x92 = -x78 + x91;
      const double x93 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
      const double x94 = ctrl_d3*ctrl_g*ctrl_m3*(cos_qhat1*x93 - sin_qhat1*x50);
      const double x95 = x22*x33;
      const double x96 = x94 - x95;
      const double x97 = what2*what2;
      const double x98 = ctrl_l1*sin_qhat2;
      const double x99 = x97*x98;
      const double x100 = what3*what3;
      const double x101 = cos_qhat3*x54;
      const double x102 = x100*x101;
      const double x103 = ctrl_d3*x25*x93;
      const double x104 = what3*x101;
      const double x105 = 2*what1;
      const double x106 = x104*x105;
      const double x107 = what2*x98;
      const double x108 = x107*x26;
      const double x109 = x107*x29;
      const double x110 = what3*x103;
      const double x111 = 2*what2;
      const double x112 = x104*x111;
      const double x113 = what2*x103;
      const double x114 = 2*what3*x113 - x100*x103 - x102 - x103*x97 - x105*x108 - x105*x109 - x105*x110 + x105*x113 - x106 + x112 + x26*x99 + x29*x99;
      const double x115 = ctrl_d1*ctrl_m1*x24 + ctrl_l1*ctrl_m2*x24 + on*(tau_load1 + x14*(cos_q1*plant_l1 + x15 - x17) + x18*(x19 + x23)) - plant_d1*plant_g*plant_m1*sin_q1 - plant_m2*x31 - plant_m3*x31 - x1*x41 + x1*x48 + x114 + x24*x25 + x28 + x30 - x32 - x34 + x35*x39 + x37 + x38*x39 - x39*x43 - x39*x45 + x39*x46 - x4*x41 + x4*x48 - x44 + x47 + x92 + x96;
      const double x116 = -x10 + x11;
      const double x117 = x116 + x8;
      const double x118 = -x12 - x3 - x5 - x8;
      const double x119 = 1.0/(x12 - x13*x118*x118);
      const double x120 = x118*x13;
      const double x121 = -x116 - x117*x120;
      const double x122 = x115*x13;
      const double x123 = q1dot*q1dot;
      const double x124 = x123*x39;
      const double x125 = x123*x40;
      const double x126 = -x59;
      const double x127 = alpha2*(what1*x70 + what2*x69 + what3*x126 - xi2);
      const double x128 = x126*x90 + x69*x86 + x70*x82;
      const double x129 = -x127 + x128;
      const double x130 = what1*what1;
      const double x131 = x130*x98;
      const double x132 = x103*x130;
      const double x133 = x102 + x106 + x131*x26 + x131*x29 - x132;
      const double x134 = on*(tau_load2 + x14*(-x15 + x17) - x18*x23) - x1*x125 - x112 - x118*x122 + x124 - x125*x4 + x129 + x133 - x28 - x30 + x32 + x34 - x37 + x44 - x47 - x94 + x95;
      const double x135 = alpha3*(what1*x60 + what2*x126 + what3*x58 - xi3);
      const double x136 = x126*x86 + x58*x90 + x60*x82;
      const double x137 = -x135 + x136;
      const double x138 = what1*x101;
      const double x139 = x101*x130 + x101*x97 - x111*x138 + x132;
      const double x140 = (on*(tau_load3 - x14*x17 + x18*x22) - x117*x122 - x119*x121*x134 - x123*x36 - x124 + x137 + x139 - x36*x38 + x36*x45 + x96)*1.0/(x11 - x119*x121*x121 - x13*x117*x117);
      const double x141 = -x119*x121*x140 + x119*x134;
      const double x142 = -q1 - x81;
      const double x143 = x60*x60;
      const double x144 = x70*x70;
      const double x145 = x126*x126;
      const double x146 = 1.0/(2*x126*x60*x70 - x143*x69 - x144*x58 - x145*x77 + x58*x69*x77);
      const double x147 = x126*x70 - x60*x69;
      const double x148 = x126*x60 - x58*x70;
      const double x149 = ctrl_m3*ctrl_m3;
      const double x150 = x149*x52;
      const double x151 = ctrl_l1*x66;
      const double x152 = ctrl_d3*x149;
      const double x153 = x149*x56;
      const double x154 = ctrl_l2*x153;
      const double x155 = x154*x61;
      const double x156 = x154*x51;
      const double x157 = ctrl_l1*sin_qhat3*x156;
      const double x158 = ctrl_I3*x62 + ctrl_I3*x63 + x155 + x157 + x57*x62;
      const double x159 = -ctrl_I2*x53 - ctrl_l1*x26*x49*x54 - x150*x151 - x151*x152*x49 + x158 - x53*x65;
      const double x160 = ctrl_I2*ctrl_I3;
      const double x161 = ctrl_I1*ctrl_I2;
      const double x162 = ctrl_I1*ctrl_I3;
      const double x163 = ctrl_I1*x57;
      const double x164 = ctrl_I2*x57;
      const double x165 = ctrl_I3*x65;
      const double x166 = ctrl_I3*x67;
      const double x167 = x153*x66;
      const double x168 = ctrl_I1*x167;
      const double x169 = x153*x72;
      const double x170 = ctrl_I2*x169;
      const double x171 = x64*x72*(ctrl_m2*ctrl_m2);
      const double x172 = ctrl_I3*x171;
      const double x173 = x66*x72;
      const double x174 = x149*x173;
      const double x175 = ctrl_I3*x174;
      const double x176 = x173*x56*(ctrl_m3*ctrl_m3*ctrl_m3);
      const double x177 = x57*x65;
      const double x178 = ctrl_I3*x73;
      const double x179 = cos_qhat2*cos_qhat2;
      const double x180 = x179*x29;
      const double x181 = sin_qhat3*sin_qhat3;
      const double x182 = ctrl_d2*x73;
      const double x183 = 2*x182;
      const double x184 = x171*x179;
      const double x185 = x167*x181;
      const double x186 = x51*x51;
      const double x187 = x169*x186;
      const double x188 = 1.0/(ctrl_I1*x160 - 2*ctrl_d2*x178*x180 - x154*x179*x183 - x156*x183*x49 + x160*x71 + x160*x73 + x160*x74 + x161*x57 + x162*x65 + x162*x67 + x163*x65 + x164*x71 + x164*x73 + x165*x71 + x165*x74 + x166*x71 + x166*x73 + x167*x71 + x167*x73 - x168*x181 + x168 + x169*x65 - x170*x186 + x170 + x171*x57 - x172*x179 + x172 - x175*x179 + x175 - x176*x179 - x176*x181 - x176*x186 - 2*x176*x49*x51 + x176 + x177*x71 - x184*x57 - x185*x71 - x185*x73 - x187*x65);
      const double x189 = x135*x188;
      const double x190 = x160 + x164 + x165 + x166 + x167 + x177 - x185;
      const double x191 = x158 + x190;
      const double x192 = x127*x188;
      const double x193 = x188*x78;
      const double x194 = -q2 - x85;
      const double x195 = -x126*x77 + x60*x70;
      const double x196 = ctrl_I3*x71 + ctrl_I3*x74 + x162 + x163 + x169 + x178 - x187 + x57*x71 + x57*x73;
      const double x197 = ctrl_l2*x72;
      const double x198 = sin_qhat3*x152*x197;
      const double x199 = cos_qhat2*x150*x197;
      const double x200 = cos_qhat2*ctrl_m3*x182*x52;
      const double x201 = -ctrl_I1*x55 + x159 + x196 - x198 - x199 - x200 - x55*x71 - x55*x73;
      const double x202 = -q3 - x89;
      const double x203 = x104 + x110 - x113;
      const double x204 = x108 + x109 + x203;
      const double x205 = what1*x98;
      const double x206 = x205*x26;
      const double x207 = x205*x29;
      const double x208 = what1*x103;
      const double x209 = -what2*x101 + x138;
      const double x210 = x208 + x209;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x115*x13 - x117*x13*x140 - x120*x141;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x141;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = x140;
      dx[6*EXO_LANES + l] = -2*theta1*x142 - x80;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*(x159*x189 + x190*x193 + x191*x192) - x142*theta1*theta1 + x146*(x129*x148 + x137*x147 + x92*(-x145 + x58*x69));
      dx[8*EXO_LANES + l] = -2*theta2*x194 - x84;
      dx[9*EXO_LANES + l] = hgo_uses_tauhat*(x189*x201 + x191*x193 + x192*(ctrl_I3*x75 + ctrl_I3*x76 + 2*x155 + 2*x157 + x190 + x196 + x57*x75)) + x146*(x129*(-x143 + x58*x77) + x137*x195 + x148*x92) - x194*theta2*theta2;
      dx[10*EXO_LANES + l] = -2*theta3*x202 - x88;
      dx[11*EXO_LANES + l] = hgo_uses_tauhat*(x159*x193 + x189*(ctrl_I1*x65 + ctrl_I1*x67 - ctrl_I1*x68 + ctrl_I2*x71 + ctrl_I2*x73 + ctrl_I2*x74 + x161 + x171 - x174*x179 + x174 - x180*x183 - x184 + x196 - 2*x198 - 2*x199 - 2*x200 + x65*x71 + x65*x74 + x67*x71 + x67*x73 - x68*x71 - x68*x73) + x192*x201) + x146*(x129*x195 + x137*(-x144 + x69*x77) + x147*x92) - x202*theta3*theta3;
      dx[12*EXO_LANES + l] = -what1*x204 + what2*(x104 + x206 + x207 - x208) + what3*x210 + x114 + x91;
      dx[13*EXO_LANES + l] = what1*(x204 - x206 - x207 + x208) - 3*what2*x104 - what3*x209 + x128 + x133;
      dx[14*EXO_LANES + l] = what1*(-x203 - x210) + what2*(x104 + x209) + x136 + x139;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, xi1, xi2, xi3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dxi1, dxi2, dxi3
 */
void exo3_lanes_hgo_do_momentum_lagrangian_x(double t, const double * restrict state, const double * restrict p, const double * restrict dist_on, const double * restrict trig, double * restrict dx)
{
   (void)t;
   EXO_SIMD
   for (int l = 0; l < EXO_LANES; ++l) {
      const double plant_m1 = p[0*EXO_LANES + l], plant_m2 = p[1*EXO_LANES + l], plant_m3 = p[2*EXO_LANES + l];
      const double plant_l1 = p[3*EXO_LANES + l], plant_l2 = p[4*EXO_LANES + l];
      const double plant_d1 = p[6*EXO_LANES + l], plant_d2 = p[7*EXO_LANES + l], plant_d3 = p[8*EXO_LANES + l];
      const double plant_I1 = p[9*EXO_LANES + l], plant_I2 = p[10*EXO_LANES + l], plant_I3 = p[11*EXO_LANES + l];
      const double plant_g = p[12*EXO_LANES + l];
      const double ctrl_m1 = p[13*EXO_LANES + l], ctrl_m2 = p[14*EXO_LANES + l], ctrl_m3 = p[15*EXO_LANES + l];
      const double ctrl_l1 = p[16*EXO_LANES + l], ctrl_l2 = p[17*EXO_LANES + l];
      const double ctrl_d1 = p[19*EXO_LANES + l], ctrl_d2 = p[20*EXO_LANES + l], ctrl_d3 = p[21*EXO_LANES + l];
      const double ctrl_I1 = p[22*EXO_LANES + l], ctrl_I2 = p[23*EXO_LANES + l], ctrl_I3 = p[24*EXO_LANES + l];
      const double ctrl_g = p[25*EXO_LANES + l];
      const double hgo_uses_tauhat = p[73*EXO_LANES + l];
      const double friction_eps = p[69*EXO_LANES + l];
      const double kp1 = p[26*EXO_LANES + l], kp2 = p[27*EXO_LANES + l], kp3 = p[28*EXO_LANES + l];
      const double kd1 = p[29*EXO_LANES + l], kd2 = p[30*EXO_LANES + l], kd3 = p[31*EXO_LANES + l];
      const double alpha1 = p[32*EXO_LANES + l], alpha2 = p[33*EXO_LANES + l], alpha3 = p[34*EXO_LANES + l];
      const double theta1 = p[35*EXO_LANES + l], theta2 = p[36*EXO_LANES + l], theta3 = p[37*EXO_LANES + l];
      const double ref_amp1 = p[38*EXO_LANES + l], ref_amp2 = p[39*EXO_LANES + l], ref_amp3 = p[40*EXO_LANES + l];
      const double ref_freq1 = p[41*EXO_LANES + l], ref_freq2 = p[42*EXO_LANES + l], ref_freq3 = p[43*EXO_LANES + l];
      const double ref_offset1 = p[44*EXO_LANES + l], ref_offset2 = p[45*EXO_LANES + l];
      const double ref_offset3 = p[46*EXO_LANES + l];
      const double tau_load1 = p[59*EXO_LANES + l], tau_load2 = p[60*EXO_LANES + l], tau_load3 = p[61*EXO_LANES + l];
      const double friction_b1 = p[63*EXO_LANES + l], friction_b2 = p[64*EXO_LANES + l];
      const double friction_b3 = p[65*EXO_LANES + l];
      const double friction_fc1 = p[66*EXO_LANES + l], friction_fc2 = p[67*EXO_LANES + l];
      const double friction_fc3 = p[68*EXO_LANES + l];
      const double tau_max1 = p[70*EXO_LANES + l], tau_max2 = p[71*EXO_LANES + l], tau_max3 = p[72*EXO_LANES + l];
      const double k11 = p[47*EXO_LANES + l], k12 = p[48*EXO_LANES + l], k21 = p[49*EXO_LANES + l];
      const double k22 = p[50*EXO_LANES + l], k31 = p[51*EXO_LANES + l], k32 = p[52*EXO_LANES + l];
      const double r11 = p[53*EXO_LANES + l], r12 = p[54*EXO_LANES + l], r21 = p[55*EXO_LANES + l];
      const double r22 = p[56*EXO_LANES + l], r31 = p[57*EXO_LANES + l], r32 = p[58*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double qhat1 = state[6*EXO_LANES + l], what1 = state[7*EXO_LANES + l], qhat2 = state[8*EXO_LANES + l];
      const double what2 = state[9*EXO_LANES + l], qhat3 = state[10*EXO_LANES + l], what3 = state[11*EXO_LANES + l];
      const double xi1 = state[12*EXO_LANES + l], xi2 = state[13*EXO_LANES + l], xi3 = state[14*EXO_LANES + l];
      const double on = dist_on[l];
      const double trig0 = trig[0*EXO_LANES + l], trig1 = trig[1*EXO_LANES + l], trig2 = trig[2*EXO_LANES + l];
      const double trig3 = trig[3*EXO_LANES + l], trig4 = trig[4*EXO_LANES + l], trig5 = trig[5*EXO_LANES + l];
      const double sin_q1 = trig[6*EXO_LANES + l], cos_q1 = trig[7*EXO_LANES + l], sin_q2 = trig[8*EXO_LANES + l];
      const double cos_q2 = trig[9*EXO_LANES + l], sin_q3 = trig[10*EXO_LANES + l], cos_q3 = trig[11*EXO_LANES + l];
      const double sin_qhat1 = trig[12*EXO_LANES + l], cos_qhat1 = trig[13*EXO_LANES + l];
      const double sin_qhat2 = trig[14*EXO_LANES + l], cos_qhat2 = trig[15*EXO_LANES + l];
      const double sin_qhat3 = trig[16*EXO_LANES + l], cos_qhat3 = trig[17*EXO_LANES + l];
      const double x0 = plant_l1*plant_l1;
      const double x1 = plant_d2*plant_m2;
      const double x2 = cos_q2*plant_l1;
      const double x3 = x1*x2;
      const double x4 = plant_l2*plant_m3;
      const double x5 = x2*x4;
      const double x6 = cos_q2*sin_q3 - cos_q3*sin_q2;
      const double x7 = plant_d3*plant_l1*plant_m3;
      const double x8 = -x6*x7;
      const double x9 = plant_d3*x4;
      const double x10 = sin_q3*x9;
      const double x11 = plant_I3 + plant_m3*(plant_d3*plant_d3);
      const double x12 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x10 + x11;
      const double x13 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x12 + 2*x3 + 2*x5 + 2*x8);
      const double x14 = plant_l1*sin_q1;
      const double x15 = plant_g*x14;
      const double x16 = q2dot*q2dot;
      const double x17 = plant_l1*sin_q2;
      const double x18 = x16*x17;
      const double x19 = cos_q3*x9;
      const double x20 = 2*q1dot*q3dot*x19;
      const double x21 = 2*q2dot;
      const double x22 = q3dot*x21;
      const double x23 = x19*x22;
      const double x24 = q3dot*q3dot;
      const double x25 = x19*x24;
      const double x26 = -cos_q1*sin_q2 + cos_q2*sin_q1;
      const double x27 = plant_g*x1*x26;
      const double x28 = plant_l2*x26;
      const double x29 = plant_g*plant_m3;
      const double x30 = x28*x29;
      const double x31 = cos_q2*cos_q3 + sin_q2*sin_q3;
      const double x32 = x31*x7;
      const double x33 = 1.0/friction_eps;
      const double x34 = plant_d3*(cos_q1*x31 - sin_q1*x6);
      const double x35 = x29*x34;
      const double x36 = k11*(q1 - q1dot*r11) + k21*(q2 - q2dot*r21) + k31*(q3 - q3dot*r31);
      const double x37 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
      const double x38 = plant_d3*(cos_q1*x6 + sin_q1*x31);
      const double x39 = k12*(q1 - q1dot*r12) + k22*(q2 - q2dot*r22) + k32*(q3 - q3dot*r32);
      const double x40 = x28 + x34;
      const double x41 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
      const double x42 = cos_qhat2*sin_qhat3;
      const double x43 = -cos_qhat3*sin_qhat2 + x42;
      const double x44 = ctrl_d3*ctrl_g*ctrl_m3*(cos_qhat1*x41 - sin_qhat1*x43);
      const double x45 = ctrl_d2*ctrl_m2;
      const double x46 = ctrl_g*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
      const double x47 = x45*x46;
      const double x48 = ctrl_l2*ctrl_m3;
      const double x49 = x46*x48;
      const double x50 = ctrl_l1*ctrl_m3;
      const double x51 = -x43;
      const double x52 = ctrl_d3*x51;
      const double x53 = x50*x52;
      const double x54 = ctrl_d3*x48;
      const double x55 = sin_qhat3*x54;
      const double x56 = ctrl_d3*ctrl_d3;
      const double x57 = ctrl_m3*x56;
      const double x58 = ctrl_I3 + x57;
      const double x59 = -x55 + x58;
      const double x60 = x53 + x59;
      const double x61 = cos_qhat2*ctrl_l1;
      const double x62 = x45*x61;
      const double x63 = x48*x61;
      const double x64 = ctrl_d2*ctrl_d2;
      const double x65 = ctrl_m2*x64;
      const double x66 = ctrl_l2*ctrl_l2;
      const double x67 = ctrl_m3*x66;
      const double x68 = 2*x55;
      const double x69 = ctrl_I2 + x58 + x65 + x67 - x68;
      const double x70 = -x53 - x62 - x63 - x69;
      const double x71 = ctrl_m1*(ctrl_d1*ctrl_d1);
      const double x72 = ctrl_l1*ctrl_l1;
      const double x73 = ctrl_m2*x72;
      const double x74 = ctrl_m3*x72;
      const double x75 = 2*x62;
      const double x76 = 2*x63;
      const double x77 = ctrl_I1 + 2*x53 + x69 + x71 + x73 + x74 + x75 + x76;
      const double x78 = alpha1*(what1*x77 + what2*x70 + what3*x60 - xi1);
      const double x79 = -x78;
      const double x80 = ctrl_g*sin_qhat1;
      const double x81 = ctrl_d1*ctrl_m1*x80;
      const double x82 = ctrl_l1*ctrl_m2*x80;
      const double x83 = x50*x80;
      const double x84 = ref_amp1*trig0;
      const double x85 = -what1;
      const double x86 = -qhat1;
      const double x87 = -kd1*(-ref_amp1*ref_freq1*trig1 - x85) - kp1*(-ref_offset1 - x84 - x86) - x84*ref_freq1*ref_freq1;
      const double x88 = ref_amp2*trig2;
      const double x89 = -what2;
      const double x90 = -qhat2;
      const double x91 = -kd2*(-ref_amp2*ref_freq2*trig3 - x89) - kp2*(-ref_offset2 - x88 - x90) - x88*ref_freq2*ref_freq2;
      const double x92 = ref_amp3*trig4;
      const double x93 = -what3;
      const double x94 = -qhat3;
      const double x95 = -kd3*(-ref_amp3*ref_freq3*trig5 - x93) - kp3*(-ref_offset3 - x92 - x94) - x92*ref_freq3*ref_freq3;
      const double x96 = what2*what2;
      const double x97 = ctrl_l1*sin_qhat2;
      const double x98 = x96*x97;
      const double x99 = ctrl_d3*x41*x50;
      const double x100 = what3*what3;
      const double x101 = what2*x97;
      const double x102 = x101*x45;
      const double x103 = 2*what1;
      const double x104 = x101*x48;
      const double x105 = what3*x99;
      const double x106 = what2*x99;
      const double x107 = cos_qhat3*x54;
      const double x108 = x100*x107;
      const double x109 = what3*x107;
      const double x110 = x103*x109;
      const double x111 = what2*x109;
      const double x112 = 2*x111;
      const double x113 = -x108 - x110 + x112;
      const double x114 = 2*what3*x106 - x100*x99 - x102*x103 - x103*x104 - x103*x105 + x103*x106 + x113 + x45*x98 + x48*x98 - x96*x99;
      const double x115 = -fmin(fmax(x114 + x44 + x47 + x49 + x60*x95 + x70*x91 + x77*x87 + x79 + x81 + x82 + x83, -tau_max1), tau_max1);
      const double x116 = -friction_b1*q1dot + on*(tau_load1 + x36*(cos_q1*plant_l1 + x37 - x38) + x39*(x14 + x40)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x31 + plant_d3*plant_l1*plant_m3*x16*x31 + plant_d3*plant_l1*plant_m3*x24*x31 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x15 - plant_m3*x15 - q1dot*x21*x32 - x1*x18 - x115 - x18*x4 + x20 - x22*x32 - x23 + x25 - x27 - x30 - x35 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x33)
      ));
      const double x117 = -x10 + x11;
      const double x118 = x117 + x8;
      const double x119 = -x12 - x3 - x5 - x8;
      const double x120 = 1.0/(x12 - x13*x119*x119);
      const double x121 = x119*x13;
      const double x122 = -x117 - x118*x121;
      const double x123 = q1dot*q1dot;
      const double x124 = x123*x32;
      const double x125 = -x59;
      const double x126 = alpha3*(what1*x60 + what2*x125 + what3*x58 - xi3);
      const double x127 = what1*what1;
      const double x128 = what1*x107;
      const double x129 = x127*x99;
      const double x130 = x129 + x44;
      const double x131 = -2*what2*x128 + x107*x127 + x107*x96 + x130;
      const double x132 = fmin(fmax(x125*x91 - x126 + x131 + x58*x95 + x60*x87, -tau_max3), tau_max3);
      const double x133 = -x132;
      const double x134 = x116*x13;
      const double x135 = x123*x17;
      const double x136 = x127*x97;
      const double x137 = x136*x45;
      const double x138 = x136*x48;
      const double x139 = -x44;
      const double x140 = alpha2*(what1*x70 + what2*x69 + what3*x125 - xi2);
      const double x141 = fmin(fmax(x108 + x110 - x112 + x125*x95 - x129 + x137 + x138 + x139 - x140 - x47 - x49 + x69*x91 + x70*x87, -tau_max2), tau_max2);
      const double x142 = -friction_b2*q2dot + on*(tau_load2 + x36*(-x37 + x38) - x39*x40) - x1*x135 - x119*x134 + x124 - x135*x4 + x141 - x20 + x23 - x25 + x27 + x30 + x35 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x33)
      ));
      const double x143 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot - friction_b3*q3dot + on*(tau_load3 + x34*x39 - x36*x38) - x118*x134 - x120*x122*x142 - x123*x19 - x124 - x133 - x16*x19 - x35 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x33)
      )))*1.0/(x11 - x120*x122*x122 - x13*x118*x118);
      const double x144 = -x120*x122*x143 + x120*x142;
      const double x145 = -q1 - x86;
      const double x146 = ctrl_m3*ctrl_m3;
      const double x147 = x146*x52;
      const double x148 = ctrl_l1*x66;
      const double x149 = ctrl_d3*x146;
      const double x150 = x146*x56;
      const double x151 = ctrl_l2*x150;
      const double x152 = x151*x61;
      const double x153 = x151*x51;
      const double x154 = ctrl_l1*sin_qhat3*x153;
      const double x155 = ctrl_I3*x62 + ctrl_I3*x63 + x152 + x154 + x57*x62;
      const double x156 = -ctrl_I2*x53 - ctrl_l1*x42*x45*x54 - x147*x148 - x148*x149*x42 + x155 - x53*x65;
      const double x157 = ctrl_I2*ctrl_I3;
      const double x158 = ctrl_I1*ctrl_I2;
      const double x159 = ctrl_I1*ctrl_I3;
      const double x160 = ctrl_I1*x57;
      const double x161 = ctrl_I2*x57;
      const double x162 = ctrl_I3*x65;
      const double x163 = ctrl_I3*x67;
      const double x164 = x150*x66;
      const double x165 = ctrl_I1*x164;
      const double x166 = x150*x72;
      const double x167 = ctrl_I2*x166;
      const double x168 = x64*x72*(ctrl_m2*ctrl_m2);
      const double x169 = ctrl_I3*x168;
      const double x170 = x66*x72;
      const double x171 = x146*x170;
      const double x172 = ctrl_I3*x171;
      const double x173 = x170*x56*(ctrl_m3*ctrl_m3*ctrl_m3);
      const double x174 = x57*x65;
      const double x175 = ctrl_I3*x73;
      const double x176 = cos_qhat2*cos_qhat2;
      const double x177 = x176*x48;
      const double x178 = sin_qhat3*sin_qhat3;
      const double x179 = ctrl_d2*x73;
      const double x180 = 2*x179;
      const double x181 = x168*x176;
      const double x182 = x164*x178;
      const double x183 = x51*x51;
      const double x184 = x166*x183;
      const double x185 = 1.0/(ctrl_I1*x157 - 2*ctrl_d2*x175*x177 - x151*x176*x180 - x153*x180*x42 + x157*x71 + x157*x73 + x157*x74 + x158*x57 + x159*x65 + x159*x67 + x160*x65 + x161*x71 + x161*x73 + x162*x71 + x162*x74 + x163*x71 + x163*x73 + x164*x71 + x164*x73 - x165*x178 + x165 + x166*x65 - x167*x183 + x167 + x168*x57 - x169*x176 + x169 - x172*x176 + x172 - x173*x176 - x173*x178 - x173*x183 - 2*x173*x42*x51 + x173 + x174*x71 - x181*x57 - x182*x71 - x182*x73 - x184*x65);
      const double x186 = x126*x185;
      const double x187 = x157 + x161 + x162 + x163 + x164 + x174 - x182;
      const double x188 = x155 + x187;
      const double x189 = x140*x185;
      const double x190 = x185*x78;
      const double x191 = x60*x60;
      const double x192 = x70*x70;
      const double x193 = x125*x125;
      const double x194 = 1.0/(2*x125*x60*x70 - x191*x69 - x192*x58 - x193*x77 + x58*x69*x77);
      const double x195 = x125*x70 - x60*x69;
      const double x196 = -x131 - x133;
      const double x197 = x125*x60 - x58*x70;
      const double x198 = x141 + x47 + x49;
      const double x199 = x113 + x130 - x137 - x138 + x198;
      const double x200 = x115 + x44 + x47 + x49 + x81 + x82 + x83;
      const double x201 = -x114 - x200;
      const double x202 = -q2 - x90;
      const double x203 = -x125*x77 + x60*x70;
      const double x204 = ctrl_I3*x71 + ctrl_I3*x74 + x159 + x160 + x166 + x175 - x184 + x57*x71 + x57*x73;
      const double x205 = ctrl_l2*x72;
      const double x206 = sin_qhat3*x149*x205;
      const double x207 = cos_qhat2*x147*x205;
      const double x208 = cos_qhat2*ctrl_m3*x179*x52;
      const double x209 = -ctrl_I1*x55 + x156 + x204 - x206 - x207 - x208 - x55*x71 - x55*x73;
      const double x210 = -q3 - x94;
      const double x211 = x105 - x106 + x109;
      const double x212 = x102 + x104 + x211;
      const double x213 = what1*x97;
      const double x214 = x213*x45;
      const double x215 = x213*x48;
      const double x216 = what1*x99;
      const double x217 = -what2*x107 + x128;
      const double x218 = x216 + x217;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x116*x13 - x118*x13*x143 - x121*x144;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x144;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = x143;
      dx[6*EXO_LANES + l] = -2*theta1*x145 - x85;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*(x156*x186 + x187*x190 + x188*x189) - x145*theta1*theta1 + x194*(x195*x196 + x197*x199 + x201*(-x193 + x58*x69));
      dx[8*EXO_LANES + l] = -2*theta2*x202 - x89;
      dx[9*EXO_LANES + l] = hgo_uses_tauhat*(x186*x209 + x188*x190 + x189*(ctrl_I3*x75 + ctrl_I3*x76 + 2*x152 + 2*x154 + x187 + x204 + x57*x75)) + x194*(x196*x203 + x197*x201 + x199*(-x191 + x58*x77)) - x202*theta2*theta2;
      dx[10*EXO_LANES + l] = -2*theta3*x210 - x93;
      dx[11*EXO_LANES + l] = hgo_uses_tauhat*(x156*x190 + x186*(ctrl_I1*x65 + ctrl_I1*x67 - ctrl_I1*x68 + ctrl_I2*x71 + ctrl_I2*x73 + ctrl_I2*x74 + x158 + x168 - x171*x176 + x171 - x177*x180 - x181 + x204 - 2*x206 - 2*x207 - 2*x208 + x65*x71 + x65*x74 + x67*x71 + x67*x73 - x68*x71 - x68*x73) + x189*x209) + x194*(x195*x201 + x196*(-x192 + x69*x77) + x199*x203) - x210*theta3*theta3;
      dx[12*EXO_LANES + l] = -what1*x212 + what2*(x109 + x214 + x215 - x216) + what3*x218 - x200 - x79;
      dx[13*EXO_LANES + l] = what1*(x212 - x214 - x215 + x216) - what3*x217 - x111 + x140 + x198 + x44;
      dx[14*EXO_LANES + l] = what1*(-x211 - x218) + what2*(x109 + x217) + x126 + x132 + x139;
   }
}
