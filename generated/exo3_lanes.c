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
      const double tau_load1 = p[59*EXO_LANES + l], tau_load2 = p[60*EXO_LANES + l], tau_load3 = p[61*EXO_LANES + l];
      const double k11 = p[47*EXO_LANES + l], k12 = p[48*EXO_LANES + l], k21 = p[49*EXO_LANES + l];
      const double k22 = p[50*EXO_LANES + l], k31 = p[51*EXO_LANES + l], k32 = p[52*EXO_LANES + l];
      const double r11 = p[53*EXO_LANES + l], r12 = p[54*EXO_LANES + l], r21 = p[55*EXO_LANES + l];
      const double r22 = p[56*EXO_LANES + l], r31 = p[57*EXO_LANES + l], r32 = p[58*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q3d = ref[2*EXO_LANES + l];
      const double q1d_dot = ref[3*EXO_LANES + l], q2d_dot = ref[4*EXO_LANES + l], q3d_dot = ref[5*EXO_LANES + l];
      const double q1d_ddot = ref[6*EXO_LANES + l], q2d_ddot = ref[7*EXO_LANES + l], q3d_ddot = ref[8*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l], sin_q3 = trig[4*EXO_LANES + l], cos_q3 = trig[5*EXO_LANES + l];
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
      const double x26 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
      const double x27 = ctrl_l1*ctrl_l1;
      const double x28 = cos_q2*ctrl_l1;
      const double x29 = ctrl_d2*ctrl_m2;
      const double x30 = x28*x29;
      const double x31 = ctrl_l2*ctrl_m3;
      const double x32 = x28*x31;
      const double x33 = ctrl_l1*ctrl_m3;
      const double x34 = ctrl_d3*x33;
      const double x35 = x34*x7;
      const double x36 = ctrl_d3*x31;
      const double x37 = sin_q3*x36;
      const double x38 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
      const double x39 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x37 + x38;
      const double x40 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
      const double x41 = -x30 - x32 - x35 - x39;
      const double x42 = -kd3*(-q3d_dot + q3dot) - kp3*(q3 - q3d) + q3d_ddot;
      const double x43 = -x37 + x38;
      const double x44 = x35 + x43;
      const double x45 = ctrl_g*sin_q1;
      const double x46 = ctrl_g*x21;
      const double x47 = x29*x46;
      const double x48 = x31*x46;
      const double x49 = plant_g*x20;
      const double x50 = plant_g*x1*x21;
      const double x51 = plant_g*plant_m3;
      const double x52 = x22*x51;
      const double x53 = q3dot*q3dot;
      const double x54 = cos_q3*x53;
      const double x55 = x10*x54;
      const double x56 = q2dot*q2dot;
      const double x57 = sin_q2*x56;
      const double x58 = ctrl_l1*x57;
      const double x59 = x17*x8;
      const double x60 = x36*x54;
      const double x61 = plant_l1*x57;
      const double x62 = x17*x34;
      const double x63 = cos_q3*x36;
      const double x64 = 2*q3dot;
      const double x65 = q1dot*x64;
      const double x66 = x63*x65;
      const double x67 = cos_q3*x10;
      const double x68 = q2dot*x64;
      const double x69 = x67*x68;
      const double x70 = 2*q1dot*q2dot;
      const double x71 = sin_q2*x70;
      const double x72 = ctrl_l1*x71;
      const double x73 = x65*x67;
      const double x74 = x63*x68;
      const double x75 = plant_l1*x71;
      const double x76 = ctrl_d3*ctrl_g*ctrl_m3*x23;
      const double x77 = x24*x51;
      const double x78 = x76 - x77;
      const double x79 = ctrl_d1*ctrl_m1*x45 + ctrl_l1*ctrl_m2*x45 + on*(tau_load1 + x15*(cos_q1*plant_l1 + x16 - x18) + x19*(x20 + x25)) - plant_d1*plant_g*plant_m1*sin_q1 - plant_m2*x49 - plant_m3*x49 - x1*x61 + x1*x75 + x26*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x27 + ctrl_m3*x27 + 2*x30 + 2*x32 + 2*x35 + x39) + x29*x58 - x29*x72 + x31*x58 - x31*x72 + x33*x45 - x4*x61 + x4*x75 + x40*x41 + x42*x44 + x47 + x48 - x50 - x52 + x53*x59 - x53*x62 + x55 + x56*x59 - x56*x62 + x59*x65 - x59*x68 - x59*x70 - x60 - x62*x65 + x62*x68 + x62*x70 - x66 - x69 + x73 + x74 + x78;
      const double x80 = -x11 + x12;
      const double x81 = x80 + x9;
      const double x82 = -x13 - x3 - x5 - x9;
      const double x83 = 1.0/(x13 - x14*x82*x82);
      const double x84 = x14*x82;
      const double x85 = -x80 - x81*x84;
      const double x86 = -x43;
      const double x87 = q1dot*q1dot;
      const double x88 = sin_q2*x87;
      const double x89 = ctrl_l1*x88;
      const double x90 = plant_l1*x88;
      const double x91 = x59*x87;
      const double x92 = x62*x87;
      const double x93 = x14*x79;
      const double x94 = on*(tau_load2 + x15*(-x16 + x18) - x19*x25) - x1*x90 + x26*x41 + x29*x89 + x31*x89 + x39*x40 - x4*x90 + x42*x86 - x47 - x48 + x50 + x52 - x55 + x60 + x66 + x69 - x73 - x74 - x76 + x77 - x82*x93 + x91 - x92;
      const double x95 = (on*(tau_load3 - x15*x18 + x19*x24) + x26*x44 + x38*x42 + x40*x86 + x56*x63 - x56*x67 - x63*x70 + x63*x87 + x67*x70 - x67*x87 + x78 - x81*x93 - x83*x85*x94 - x91 + x92)*1.0/(x12 - x14*x81*x81 - x83*x85*x85);
      const double x96 = -x83*x85*x95 + x83*x94;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x14*x79 - x14*x81*x95 - x84*x96;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x96;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = x95;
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
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q3d = ref[2*EXO_LANES + l];
      const double q1d_dot = ref[3*EXO_LANES + l], q2d_dot = ref[4*EXO_LANES + l], q3d_dot = ref[5*EXO_LANES + l];
      const double q1d_ddot = ref[6*EXO_LANES + l], q2d_ddot = ref[7*EXO_LANES + l], q3d_ddot = ref[8*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l], sin_q3 = trig[4*EXO_LANES + l], cos_q3 = trig[5*EXO_LANES + l];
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
      const double x63 = -kd3*(-q3d_dot + q3dot) - kp3*(q3 - q3d) + q3d_ddot;
      const double x64 = x60*x7;
      const double x65 = sin_q3*x51;
      const double x66 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
      const double x67 = -x65 + x66;
      const double x68 = x64 + x67;
      const double x69 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
      const double x70 = cos_q2*ctrl_l1;
      const double x71 = x48*x70;
      const double x72 = x50*x70;
      const double x73 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x65 + x66;
      const double x74 = -x64 - x71 - x72 - x73;
      const double x75 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
      const double x76 = ctrl_l1*ctrl_l1;
      const double x77 = -friction_b1*q1dot + on*(tau_load1 + x41*(cos_q1*plant_l1 + x42 - x43) + x44*(x15 + x45)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x34 + plant_d3*plant_l1*plant_m3*x17*x34 + plant_d3*plant_l1*plant_m3*x26*x34 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x16 - plant_m3*x16 - x1*x19 - x19*x4 + x22 - x24*x35 - x25 + x28 - x30 - x33 - x35*x36 - x40 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x37)
      )) + fmin(fmax(ctrl_d1*ctrl_m1*x46 + ctrl_l1*ctrl_m2*x46 - x17*x61 - x21*x61 + x24*x61 - x26*x61 + x36*x61 + x46*x47 + x48*x49 - x48*x55 + x49*x50 - x50*x55 - x53 + x54 - x56 + x58 + x59 + x62 + x63*x68 + x69*x74 + x75*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x76 + ctrl_m3*x76 + 2*x64 + 2*x71 + 2*x72 + x73), -tau_max1), tau_max1);
      const double x78 = -x11 + x12;
      const double x79 = x78 + x9;
      const double x80 = -x13 - x3 - x5 - x9;
      const double x81 = 1.0/(x13 - x14*x80*x80);
      const double x82 = x14*x80;
      const double x83 = -x78 - x79*x82;
      const double x84 = q1dot*q1dot;
      const double x85 = x35*x84;
      const double x86 = x61*x84;
      const double x87 = -x67;
      const double x88 = x14*x77;
      const double x89 = sin_q2*x84;
      const double x90 = plant_l1*x89;
      const double x91 = ctrl_l1*x89;
      const double x92 = -friction_b2*q2dot + on*(tau_load2 + x41*(-x42 + x43) - x44*x45) - x1*x90 - x22 + x25 - x28 + x30 + x33 - x4*x90 + x40 - x80*x88 + x85 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x37)
      )) + fmin(fmax(x48*x91 + x50*x91 + x53 - x54 + x56 - x58 - x59 - x62 + x63*x87 + x69*x73 + x74*x75 - x86, -tau_max2), tau_max2);
      const double x93 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot - friction_b3*q3dot + on*(tau_load3 + x39*x44 - x41*x43) - x17*x20 - x20*x84 - x40 - x79*x88 - x81*x83*x92 - x85 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x37)
      )) + fmin(fmax(x17*x52 - x36*x52 + x52*x84 + x62 + x63*x66 + x68*x75 + x69*x87 + x86, -tau_max3), tau_max3))*1.0/(x12 - x14*x79*x79 - x81*x83*x83);
      const double x94 = -x81*x83*x93 + x81*x92;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x14*x77 - x14*x79*x93 - x82*x94;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x94;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = x93;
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
      const double tau_load1 = p[59*EXO_LANES + l], tau_load2 = p[60*EXO_LANES + l], tau_load3 = p[61*EXO_LANES + l];
      const double k11 = p[47*EXO_LANES + l], k12 = p[48*EXO_LANES + l], k21 = p[49*EXO_LANES + l];
      const double k22 = p[50*EXO_LANES + l], k31 = p[51*EXO_LANES + l], k32 = p[52*EXO_LANES + l];
      const double r11 = p[53*EXO_LANES + l], r12 = p[54*EXO_LANES + l], r21 = p[55*EXO_LANES + l];
      const double r22 = p[56*EXO_LANES + l], r31 = p[57*EXO_LANES + l], r32 = p[58*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double z1 = state[6*EXO_LANES + l], z2 = state[7*EXO_LANES + l], z3 = state[8*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q3d = ref[2*EXO_LANES + l];
      const double q1d_dot = ref[3*EXO_LANES + l], q2d_dot = ref[4*EXO_LANES + l], q3d_dot = ref[5*EXO_LANES + l];
      const double q1d_ddot = ref[6*EXO_LANES + l], q2d_ddot = ref[7*EXO_LANES + l], q3d_ddot = ref[8*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l], sin_q3 = trig[4*EXO_LANES + l], cos_q3 = trig[5*EXO_LANES + l];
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
      const double x34 = alpha3*q3dot + z3;
      const double x35 = -q3d_ddot + x34;
      const double x36 = -kd3*(-q3d_dot + q3dot) - kp3*(q3 - q3d) - x35;
      const double x37 = alpha1*q1dot + z1;
      const double x38 = -q1d_ddot + x37;
      const double x39 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) - x38;
      const double x40 = ctrl_l1*ctrl_l1;
      const double x41 = cos_q2*ctrl_l1;
      const double x42 = ctrl_d2*ctrl_m2;
      const double x43 = x41*x42;
      const double x44 = ctrl_l2*ctrl_m3;
      const double x45 = x41*x44;
      const double x46 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x30 + x31;
      const double x47 = alpha2*q2dot + z2;
      const double x48 = -q2d_ddot + x47;
      const double x49 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) - x48;
      const double x50 = -x28 - x43 - x45 - x46;
      const double x51 = ctrl_g*sin_q1;
      const double x52 = ctrl_l1*x51;
      const double x53 = ctrl_g*x21;
      const double x54 = x42*x53;
      const double x55 = x44*x53;
      const double x56 = plant_g*x20;
      const double x57 = plant_g*x1*x21;
      const double x58 = plant_g*plant_m3;
      const double x59 = x22*x58;
      const double x60 = q3dot*q3dot;
      const double x61 = cos_q3*x60;
      const double x62 = x10*x61;
      const double x63 = q2dot*q2dot;
      const double x64 = sin_q2*x63;
      const double x65 = ctrl_l1*x64;
      const double x66 = x17*x8;
      const double x67 = x29*x61;
      const double x68 = plant_l1*x64;
      const double x69 = x17*x27;
      const double x70 = cos_q3*x29;
      const double x71 = 2*q3dot;
      const double x72 = q1dot*x71;
      const double x73 = x70*x72;
      const double x74 = cos_q3*x10;
      const double x75 = q2dot*x71;
      const double x76 = x74*x75;
      const double x77 = 2*q1dot*q2dot;
      const double x78 = sin_q2*x77;
      const double x79 = ctrl_l1*x78;
      const double x80 = x72*x74;
      const double x81 = x70*x75;
      const double x82 = plant_l1*x78;
      const double x83 = ctrl_g*x23*x26;
      const double x84 = x24*x58;
      const double x85 = x83 - x84;
      const double x86 = ctrl_d1*ctrl_m1*x51 + ctrl_m2*x52 + ctrl_m3*x52 + on*(tau_load1 + x15*(cos_q1*plant_l1 + x16 - x18) + x19*(x20 + x25)) - plant_d1*plant_g*plant_m1*sin_q1 - plant_m2*x56 - plant_m3*x56 - x1*x68 + x1*x82 + x33*x36 + x39*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x40 + ctrl_m3*x40 + 2*x28 + 2*x43 + 2*x45 + x46) - x4*x68 + x4*x82 + x42*x65 - x42*x79 + x44*x65 - x44*x79 + x49*x50 + x54 + x55 - x57 - x59 + x60*x66 - x60*x69 + x62 + x63*x66 - x63*x69 + x66*x72 - x66*x75 - x66*x77 - x67 - x69*x72 + x69*x75 + x69*x77 - x73 - x76 + x80 + x81 + x85;
      const double x87 = -x11 + x12;
      const double x88 = x87 + x9;
      const double x89 = -x13 - x3 - x5 - x9;
      const double x90 = 1.0/(x13 - x14*x89*x89);
      const double x91 = x14*x89;
      const double x92 = -x87 - x88*x91;
      const double x93 = -x32;
      const double x94 = q1dot*q1dot;
      const double x95 = sin_q2*x94;
      const double x96 = ctrl_l1*x95;
      const double x97 = plant_l1*x95;
      const double x98 = x66*x94;
      const double x99 = x69*x94;
      const double x100 = x14*x86;
      const double x101 = on*(tau_load2 + x15*(-x16 + x18) - x19*x25) - x1*x97 - x100*x89 + x36*x93 + x39*x50 - x4*x97 + x42*x96 + x44*x96 + x46*x49 - x54 - x55 + x57 + x59 - x62 + x67 + x73 + x76 - x80 - x81 - x83 + x84 + x98 - x99;
      const double x102 = (on*(tau_load3 - x15*x18 + x19*x24) - x100*x88 - x101*x90*x92 + x31*x36 + x33*x39 + x49*x93 + x63*x70 - x63*x74 - x70*x77 + x70*x94 + x74*x77 - x74*x94 + x85 - x98 + x99)*1.0/(x12 - x14*x88*x88 - x90*x92*x92);
      const double x103 = x101*x90 - x102*x90*x92;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = -x102*x14*x88 - x103*x91 + x14*x86;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x103;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = x102;
      dx[6*EXO_LANES + l] = -alpha1*x37 - alpha1*(kd1*q1d_dot - kd1*q1dot - kp1*q1 + kp1*q1d - x38);
      dx[7*EXO_LANES + l] = -alpha2*x47 - alpha2*(kd2*q2d_dot - kd2*q2dot - kp2*q2 + kp2*q2d - x48);
      dx[8*EXO_LANES + l] = -alpha3*x34 - alpha3*(kd3*q3d_dot - kd3*q3dot - kp3*q3 + kp3*q3d - x35);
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
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q3d = ref[2*EXO_LANES + l];
      const double q1d_dot = ref[3*EXO_LANES + l], q2d_dot = ref[4*EXO_LANES + l], q3d_dot = ref[5*EXO_LANES + l];
      const double q1d_ddot = ref[6*EXO_LANES + l], q2d_ddot = ref[7*EXO_LANES + l], q3d_ddot = ref[8*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l], sin_q3 = trig[4*EXO_LANES + l], cos_q3 = trig[5*EXO_LANES + l];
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
      const double x54 = alpha3*q3dot + z3;
      const double x55 = -kd3*(-q3d_dot + q3dot) - kp3*(q3 - q3d) + q3d_ddot - x54;
      const double x56 = alpha1*q1dot + z1;
      const double x57 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot - x56;
      const double x58 = ctrl_l1*ctrl_l1;
      const double x59 = cos_q2*ctrl_l1;
      const double x60 = ctrl_d2*ctrl_m2;
      const double x61 = x59*x60;
      const double x62 = ctrl_l2*ctrl_m3;
      const double x63 = x59*x62;
      const double x64 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x50 + x51;
      const double x65 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x58 + ctrl_m3*x58 + 2*x48 + 2*x61 + 2*x63 + x64;
      const double x66 = alpha2*q2dot + z2;
      const double x67 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot - x66;
      const double x68 = -x48 - x61 - x63 - x64;
      const double x69 = ctrl_g*x38*x46;
      const double x70 = ctrl_g*sin_q1;
      const double x71 = ctrl_l1*x70;
      const double x72 = ctrl_l1*x18;
      const double x73 = x34*x47;
      const double x74 = ctrl_l1*sin_q2*x36;
      const double x75 = ctrl_g*x29;
      const double x76 = x60*x75;
      const double x77 = x62*x75;
      const double x78 = x27*x49;
      const double x79 = cos_q3*x49;
      const double x80 = x21*x79;
      const double x81 = x24*x79;
      const double x82 = x76 + x77 - x78 - x80 + x81;
      const double x83 = ctrl_d1*ctrl_m1*x70 + ctrl_m2*x71 + ctrl_m3*x71 - x17*x73 - x21*x73 + x24*x73 - x26*x73 + x36*x73 + x60*x72 - x60*x74 + x62*x72 - x62*x74 + x69 + x82;
      const double x84 = -fmin(fmax(x53*x55 + x57*x65 + x67*x68 + x83, -tau_max1), tau_max1);
      const double x85 = -friction_b1*q1dot + on*(tau_load1 + x41*(cos_q1*plant_l1 + x42 - x43) + x44*(x15 + x45)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x34 + plant_d3*plant_l1*plant_m3*x17*x34 + plant_d3*plant_l1*plant_m3*x26*x34 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x16 - plant_m3*x16 - x1*x19 - x19*x4 + x22 - x24*x35 - x25 + x28 - x30 - x33 - x35*x36 - x40 - x84 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x37)
      ));
      const double x86 = -x11 + x12;
      const double x87 = x86 + x9;
      const double x88 = -x13 - x3 - x5 - x9;
      const double x89 = 1.0/(x13 - x14*x88*x88);
      const double x90 = x14*x88;
      const double x91 = -x86 - x87*x90;
      const double x92 = q1dot*q1dot;
      const double x93 = x35*x92;
      const double x94 = -x52;
      const double x95 = x73*x92;
      const double x96 = x69 + x95;
      const double x97 = x17*x79 - x36*x79 + x79*x92 + x96;
      const double x98 = -fmin(fmax(x51*x55 + x53*x57 + x67*x94 + x97, -tau_max3), tau_max3);
      const double x99 = x14*x85;
      const double x100 = sin_q2*x92;
      const double x101 = plant_l1*x100;
      const double x102 = ctrl_l1*x100;
      const double x103 = x102*x60;
      const double x104 = x102*x62;
      const double x105 = fmin(fmax(x103 + x104 + x55*x94 + x57*x68 + x64*x67 - x69 - x76 - x77 + x78 + x80 - x81 - x95, -tau_max2), tau_max2);
      const double x106 = -friction_b2*q2dot + on*(tau_load2 + x41*(-x42 + x43) - x44*x45) - x1*x101 - x101*x4 + x105 - x22 + x25 - x28 + x30 + x33 + x40 - x88*x99 + x93 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x37)
      ));
      const double x107 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot - friction_b3*q3dot + on*(tau_load3 + x39*x44 - x41*x43) - x106*x89*x91 - x17*x20 - x20*x92 - x40 - x87*x99 - x93 - x98 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x37)
      )))*1.0/(x12 - x14*x87*x87 - x89*x91*x91);
      const double x108 = x106*x89 - x107*x89*x91;
      const double x109 = x53*x53;
      const double x110 = x68*x68;
      const double x111 = x94*x94;
      const double x112 = 1.0/(-x109*x64 - x110*x51 - x111*x65 + x51*x64*x65 + 2*x53*x68*x94);
      const double x113 = -x53*x64 + x68*x94;
      const double x114 = -x97 - x98;
      const double x115 = -x51*x68 + x53*x94;
      const double x116 = -x103 - x104 + x105 + x82 + x96;
      const double x117 = -x83 - x84;
      const double x118 = x53*x68 - x65*x94;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = -x107*x14*x87 - x108*x90 + x14*x85;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x108;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = x107;
      dx[6*EXO_LANES + l] = -alpha1*x112*(x113*x114 + x115*x116 + x117*(-x111 + x51*x64)) - alpha1*x56;
      dx[7*EXO_LANES + l] = -alpha2*x112*(x114*x118 + x115*x117 + x116*(-x109 + x51*x65)) - alpha2*x66;
      dx[8*EXO_LANES + l] = -alpha3*x112*(x113*x117 + x114*(-x110 + x64*x65) + x116*x118) - alpha3*x54;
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
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q3d = ref[2*EXO_LANES + l];
      const double q1d_dot = ref[3*EXO_LANES + l], q2d_dot = ref[4*EXO_LANES + l], q3d_dot = ref[5*EXO_LANES + l];
      const double q1d_ddot = ref[6*EXO_LANES + l], q2d_ddot = ref[7*EXO_LANES + l], q3d_ddot = ref[8*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l], sin_q3 = trig[4*EXO_LANES + l], cos_q3 = trig[5*EXO_LANES + l];
      const double sin_qhat1 = trig[6*EXO_LANES + l], cos_qhat1 = trig[7*EXO_LANES + l];
      const double sin_qhat2 = trig[8*EXO_LANES + l], cos_qhat2 = trig[9*EXO_LANES + l];
      const double sin_qhat3 = trig[10*EXO_LANES + l], cos_qhat3 = trig[11*EXO_LANES + l];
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
      const double x35 = alpha3*what3 + z3;
      const double x36 = -q3d_ddot + x35;
      const double x37 = -kd3*(-q3d_dot - x33) - kp3*(-q3d - x34) - x36;
      const double x38 = -what1;
      const double x39 = -qhat1;
      const double x40 = alpha1*what1 + z1;
      const double x41 = -q1d_ddot + x40;
      const double x42 = -kd1*(-q1d_dot - x38) - kp1*(-q1d - x39) - x41;
      const double x43 = ctrl_l1*ctrl_l1;
      const double x44 = cos_qhat2*ctrl_l1;
      const double x45 = ctrl_d2*ctrl_m2;
      const double x46 = x44*x45;
      const double x47 = ctrl_l2*ctrl_m3;
      const double x48 = x44*x47;
      const double x49 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x29 + x30;
      const double x50 = -what2;
      const double x51 = -qhat2;
      const double x52 = alpha2*what2 + z2;
      const double x53 = -q2d_ddot + x52;
      const double x54 = -kd2*(-q2d_dot - x50) - kp2*(-q2d - x51) - x53;
      const double x55 = -x27 - x46 - x48 - x49;
      const double x56 = ctrl_g*sin_qhat1;
      const double x57 = ctrl_l1*x56;
      const double x58 = ctrl_g*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
      const double x59 = x45*x58;
      const double x60 = x47*x58;
      const double x61 = plant_g*x19;
      const double x62 = plant_g*x1*x20;
      const double x63 = plant_g*plant_m3;
      const double x64 = x21*x63;
      const double x65 = q3dot*q3dot;
      const double x66 = cos_q3*x9;
      const double x67 = x65*x66;
      const double x68 = what2*what2;
      const double x69 = ctrl_l1*sin_qhat2;
      const double x70 = x68*x69;
      const double x71 = q2dot*q2dot;
      const double x72 = x16*x7;
      const double x73 = what3*what3;
      const double x74 = cos_qhat3*x28;
      const double x75 = x73*x74;
      const double x76 = plant_l1*sin_q2;
      const double x77 = x71*x76;
      const double x78 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
      const double x79 = x26*x78;
      const double x80 = 2*q2dot;
      const double x81 = q3dot*x80;
      const double x82 = x66*x81;
      const double x83 = 2*what1;
      const double x84 = what3*x83;
      const double x85 = x74*x84;
      const double x86 = q1dot*x80;
      const double x87 = what2*x83;
      const double x88 = x69*x87;
      const double x89 = 2*q1dot*q3dot;
      const double x90 = x66*x89;
      const double x91 = 2*what2*what3;
      const double x92 = x74*x91;
      const double x93 = x76*x86;
      const double x94 = ctrl_g*x25*(cos_qhat1*x78 - sin_qhat1*x24);
      const double x95 = x22*x63;
      const double x96 = x94 - x95;
      const double x97 = ctrl_d1*ctrl_m1*x56 + ctrl_m2*x57 + ctrl_m3*x57 + on*(tau_load1 + x14*(cos_q1*plant_l1 + x15 - x17) + x18*(x19 + x23)) - plant_d1*plant_g*plant_m1*sin_q1 - plant_m2*x61 - plant_m3*x61 - x1*x77 + x1*x93 + x32*x37 - x4*x77 + x4*x93 + x42*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x43 + ctrl_m3*x43 + 2*x27 + 2*x46 + 2*x48 + x49) + x45*x70 - x45*x88 + x47*x70 - x47*x88 + x54*x55 + x59 + x60 - x62 - x64 + x65*x72 + x67 - x68*x79 + x71*x72 - x72*x81 - x72*x86 + x72*x89 - x73*x79 - x75 - x79*x84 + x79*x87 + x79*x91 - x82 - x85 + x90 + x92 + x96;
      const double x98 = -x10 + x11;
      const double x99 = x8 + x98;
      const double x100 = -x12 - x3 - x5 - x8;
      const double x101 = 1.0/(x12 - x13*x100*x100);
      const double x102 = x100*x13;
      const double x103 = -x102*x99 - x98;
      const double x104 = -x31;
      const double x105 = what1*what1;
      const double x106 = x105*x69;
      const double x107 = q1dot*q1dot;
      const double x108 = x107*x76;
      const double x109 = x107*x72;
      const double x110 = x105*x79;
      const double x111 = x13*x97;
      const double x112 = on*(tau_load2 + x14*(-x15 + x17) - x18*x23) - x1*x108 - x100*x111 + x104*x37 + x106*x45 + x106*x47 - x108*x4 + x109 - x110 + x42*x55 + x49*x54 - x59 - x60 + x62 + x64 - x67 + x75 + x82 + x85 - x90 - x92 - x94 + x95;
      const double x113 = (on*(tau_load3 - x14*x17 + x18*x22) - x101*x103*x112 + x104*x54 + x105*x74 - x107*x66 - x109 + x110 - x111*x99 + x30*x37 + x32*x42 - x66*x71 + x66*x86 + x68*x74 - x74*x87 + x96)*1.0/(-x101*x103*x103 + x11 - x13*x99*x99);
      const double x114 = -x101*x103*x113 + x101*x112;
      const double x115 = -q1 - x39;
      const double x116 = -kd1*q1d_dot + kd1*what1 - kp1*q1d + kp1*qhat1 + x41;
      const double x117 = -q2 - x51;
      const double x118 = -kd2*q2d_dot + kd2*what2 - kp2*q2d + kp2*qhat2 + x53;
      const double x119 = -q3 - x34;
      const double x120 = -kd3*q3d_dot + kd3*what3 - kp3*q3d + kp3*qhat3 + x36;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = -x102*x114 - x113*x13*x99 + x13*x97;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x114;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = x113;
      dx[6*EXO_LANES + l] = -2*theta1*x115 - x38;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x40 - x115*theta1*theta1 - x116;
      dx[8*EXO_LANES + l] = -2*theta2*x117 - x50;
      dx[9*EXO_LANES + l] = hgo_uses_tauhat*x52 - x117*theta2*theta2 - x118;
      dx[10*EXO_LANES + l] = -2*theta3*x119 - x33;
      dx[11*EXO_LANES + l] = hgo_uses_tauhat*x35 - x119*theta3*theta3 - x120;
      dx[12*EXO_LANES + l] = alpha1*x116 - alpha1*x40;
      dx[13*EXO_LANES + l] = alpha2*x118 - alpha2*x52;
      dx[14*EXO_LANES + l] = alpha3*x120 - alpha3*x35;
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
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q3d = ref[2*EXO_LANES + l];
      const double q1d_dot = ref[3*EXO_LANES + l], q2d_dot = ref[4*EXO_LANES + l], q3d_dot = ref[5*EXO_LANES + l];
      const double q1d_ddot = ref[6*EXO_LANES + l], q2d_ddot = ref[7*EXO_LANES + l], q3d_ddot = ref[8*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l], sin_q3 = trig[4*EXO_LANES + l], cos_q3 = trig[5*EXO_LANES + l];
      const double sin_qhat1 = trig[6*EXO_LANES + l], cos_qhat1 = trig[7*EXO_LANES + l];
      const double sin_qhat2 = trig[8*EXO_LANES + l], cos_qhat2 = trig[9*EXO_LANES + l];
      const double sin_qhat3 = trig[10*EXO_LANES + l], cos_qhat3 = trig[11*EXO_LANES + l];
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
      const double x52 = alpha3*what3 + z3;
      const double x53 = -kd3*(-q3d_dot - x50) - kp3*(-q3d - x51) + q3d_ddot - x52;
      const double x54 = -what1;
      const double x55 = -qhat1;
      const double x56 = alpha1*what1 + z1;
      const double x57 = -kd1*(-q1d_dot - x54) - kp1*(-q1d - x55) + q1d_ddot - x56;
      const double x58 = ctrl_l1*ctrl_l1;
      const double x59 = cos_qhat2*ctrl_l1;
      const double x60 = ctrl_d2*ctrl_m2;
      const double x61 = x59*x60;
      const double x62 = ctrl_l2*ctrl_m3;
      const double x63 = x59*x62;
      const double x64 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x46 + x47;
      const double x65 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x58 + ctrl_m3*x58 + 2*x44 + 2*x61 + 2*x63 + x64;
      const double x66 = -what2;
      const double x67 = -qhat2;
      const double x68 = alpha2*what2 + z2;
      const double x69 = -kd2*(-q2d_dot - x66) - kp2*(-q2d - x67) + q2d_ddot - x68;
      const double x70 = -x44 - x61 - x63 - x64;
      const double x71 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
      const double x72 = ctrl_g*x42*(cos_qhat1*x71 - sin_qhat1*x41);
      const double x73 = ctrl_g*sin_qhat1;
      const double x74 = ctrl_l1*x73;
      const double x75 = what2*what2;
      const double x76 = ctrl_l1*sin_qhat2;
      const double x77 = x75*x76;
      const double x78 = x43*x71;
      const double x79 = what3*what3;
      const double x80 = 2*what1;
      const double x81 = what2*x80;
      const double x82 = x76*x81;
      const double x83 = what3*x80;
      const double x84 = 2*what2*what3;
      const double x85 = ctrl_g*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
      const double x86 = x60*x85;
      const double x87 = x62*x85;
      const double x88 = cos_qhat3*x45;
      const double x89 = x79*x88;
      const double x90 = x83*x88;
      const double x91 = x84*x88;
      const double x92 = x86 + x87 - x89 - x90 + x91;
      const double x93 = ctrl_d1*ctrl_m1*x73 + ctrl_m2*x74 + ctrl_m3*x74 + x60*x77 - x60*x82 + x62*x77 - x62*x82 + x72 - x75*x78 - x78*x79 + x78*x81 - x78*x83 + x78*x84 + x92;
      const double x94 = -fmin(fmax(x49*x53 + x57*x65 + x69*x70 + x93, -tau_max1), tau_max1);
      const double x95 = -friction_b1*q1dot + on*(tau_load1 + x36*(cos_q1*plant_l1 + x37 - x38) + x39*(x14 + x40)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x31 + plant_d3*plant_l1*plant_m3*x16*x31 + plant_d3*plant_l1*plant_m3*x24*x31 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x15 - plant_m3*x15 - q1dot*x21*x32 - x1*x18 - x18*x4 + x20 - x22*x32 - x23 + x25 - x27 - x30 - x35 - x94 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x33)
      ));
      const double x96 = -x10 + x11;
      const double x97 = x8 + x96;
      const double x98 = -x12 - x3 - x5 - x8;
      const double x99 = 1.0/(x12 - x13*x98*x98);
      const double x100 = x13*x98;
      const double x101 = -x100*x97 - x96;
      const double x102 = q1dot*q1dot;
      const double x103 = x102*x32;
      const double x104 = -x48;
      const double x105 = what1*what1;
      const double x106 = x105*x78;
      const double x107 = x106 + x72;
      const double x108 = x105*x88 + x107 + x75*x88 - x81*x88;
      const double x109 = -fmin(fmax(x104*x69 + x108 + x47*x53 + x49*x57, -tau_max3), tau_max3);
      const double x110 = x13*x95;
      const double x111 = x102*x17;
      const double x112 = x105*x76;
      const double x113 = x112*x60;
      const double x114 = x112*x62;
      const double x115 = fmin(fmax(x104*x53 - x106 + x113 + x114 + x57*x70 + x64*x69 - x72 - x86 - x87 + x89 + x90 - x91, -tau_max2), tau_max2);
      const double x116 = -friction_b2*q2dot + on*(tau_load2 + x36*(-x37 + x38) - x39*x40) - x1*x111 + x103 - x110*x98 - x111*x4 + x115 - x20 + x23 - x25 + x27 + x30 + x35 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x33)
      ));
      const double x117 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot - friction_b3*q3dot + on*(tau_load3 + x34*x39 - x36*x38) - x101*x116*x99 - x102*x19 - x103 - x109 - x110*x97 - x16*x19 - x35 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x33)
      )))*1.0/(x11 - x13*x97*x97 - x99*x101*x101);
      const double x118 = -x101*x117*x99 + x116*x99;
      const double x119 = -q1 - x55;
      const double x120 = x49*x49;
      const double x121 = x70*x70;
      const double x122 = x104*x104;
      const double x123 = 1.0/(2*x104*x49*x70 - x120*x64 - x121*x47 - x122*x65 + x47*x64*x65);
      const double x124 = x104*x70 - x49*x64;
      const double x125 = -x108 - x109;
      const double x126 = x104*x49 - x47*x70;
      const double x127 = x107 - x113 - x114 + x115 + x92;
      const double x128 = -x93 - x94;
      const double x129 = x123*(x124*x125 + x126*x127 + x128*(-x122 + x47*x64));
      const double x130 = -q2 - x67;
      const double x131 = -x104*x65 + x49*x70;
      const double x132 = x123*(x125*x131 + x126*x128 + x127*(-x120 + x47*x65));
      const double x133 = -q3 - x51;
      const double x134 = x123*(x124*x128 + x125*(-x121 + x64*x65) + x127*x131);
      dx[l] = q1dot;
      dx[EXO_LANES + l] = -x100*x118 - x117*x13*x97 + x13*x95;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x118;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = x117;
      dx[6*EXO_LANES + l] = -2*theta1*x119 - x54;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*x56 - x119*theta1*theta1 + x129;
      dx[8*EXO_LANES + l] = -2*theta2*x130 - x66;
      dx[9*EXO_LANES + l] = hgo_uses_tauhat*x68 - x130*theta2*theta2 + x132;
      dx[10*EXO_LANES + l] = -2*theta3*x133 - x50;
      dx[11*EXO_LANES + l] = hgo_uses_tauhat*x52 - x133*theta3*theta3 + x134;
      dx[12*EXO_LANES + l] = -alpha1*x129 - alpha1*x56;
      dx[13*EXO_LANES + l] = -alpha2*x132 - alpha2*x68;
      dx[14*EXO_LANES + l] = -alpha3*x134 - alpha3*x52;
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
      const double tau_load1 = p[59*EXO_LANES + l], tau_load2 = p[60*EXO_LANES + l], tau_load3 = p[61*EXO_LANES + l];
      const double k11 = p[47*EXO_LANES + l], k12 = p[48*EXO_LANES + l], k21 = p[49*EXO_LANES + l];
      const double k22 = p[50*EXO_LANES + l], k31 = p[51*EXO_LANES + l], k32 = p[52*EXO_LANES + l];
      const double r11 = p[53*EXO_LANES + l], r12 = p[54*EXO_LANES + l], r21 = p[55*EXO_LANES + l];
      const double r22 = p[56*EXO_LANES + l], r31 = p[57*EXO_LANES + l], r32 = p[58*EXO_LANES + l];
      const double q1 = state[0*EXO_LANES + l], q1dot = state[1*EXO_LANES + l], q2 = state[2*EXO_LANES + l];
      const double q2dot = state[3*EXO_LANES + l], q3 = state[4*EXO_LANES + l], q3dot = state[5*EXO_LANES + l];
      const double xi1 = state[6*EXO_LANES + l], xi2 = state[7*EXO_LANES + l], xi3 = state[8*EXO_LANES + l];
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q3d = ref[2*EXO_LANES + l];
      const double q1d_dot = ref[3*EXO_LANES + l], q2d_dot = ref[4*EXO_LANES + l], q3d_dot = ref[5*EXO_LANES + l];
      const double q1d_ddot = ref[6*EXO_LANES + l], q2d_ddot = ref[7*EXO_LANES + l], q3d_ddot = ref[8*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l], sin_q3 = trig[4*EXO_LANES + l], cos_q3 = trig[5*EXO_LANES + l];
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
      const double x70 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
      const double x71 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
      const double x72 = -kd3*(-q3d_dot + q3dot) - kp3*(q3 - q3d) + q3d_ddot;
      const double x73 = ctrl_l1*x56;
      const double x74 = x30*x52;
      const double x75 = x17*x27;
      const double x76 = cos_q3*x30;
      const double x77 = q3dot*x76;
      const double x78 = x62*x77;
      const double x79 = ctrl_l1*sin_q2;
      const double x80 = q2dot*x79;
      const double x81 = x36*x80;
      const double x82 = x29*x80;
      const double x83 = q3dot*x75;
      const double x84 = x60*x77;
      const double x85 = q2dot*x75;
      const double x86 = 2*q3dot*x85 + x29*x73 + x34*x72 + x36*x73 + x40*x71 + x42*x70 - x51*x75 - x54*x75 - x62*x81 - x62*x82 - x62*x83 + x62*x85 - x74 - x78 + x84;
      const double x87 = -alpha1*(q1dot*x42 + q2dot*x40 + q3dot*x34 - xi1) + ctrl_d1*ctrl_m1*x43 + ctrl_l1*ctrl_m2*x43 + on*(tau_load1 + x15*(cos_q1*plant_l1 + x16 - x18) + x19*(x20 + x25)) - plant_d1*plant_g*plant_m1*sin_q1 - plant_m2*x47 - plant_m3*x47 - x1*x57 + x1*x66 + x26*x43 - x4*x57 + x4*x66 + x45 + x46 - x48 - x50 + x51*x55 + x53 + x54*x55 - x55*x63 - x60*x64 - x61 + x62*x64 + x65 + x69 + x86;
      const double x88 = -x11 + x12;
      const double x89 = x88 + x9;
      const double x90 = -x13 - x3 - x5 - x9;
      const double x91 = 1.0/(x13 - x14*x90*x90);
      const double x92 = x14*x90;
      const double x93 = -x88 - x89*x92;
      const double x94 = -x33;
      const double x95 = x14*x87;
      const double x96 = q1dot*q1dot;
      const double x97 = x55*x96;
      const double x98 = sin_q2*x96;
      const double x99 = plant_l1*x98;
      const double x100 = ctrl_l1*x98;
      const double x101 = x75*x96;
      const double x102 = x100*x29 + x100*x36 - x101 + x39*x71 + x40*x70 + x72*x94 + x74 + x78;
      const double x103 = -alpha2*(q1dot*x40 + q2dot*x39 + q3dot*x94 - xi2) + on*(tau_load2 + x15*(-x16 + x18) - x19*x25) - x1*x99 + x102 - x4*x99 - x45 - x46 + x48 + x50 - x53 + x61 - x65 - x67 + x68 - x84 - x90*x95 + x97;
      const double x104 = q1dot*x76;
      const double x105 = x101 - x104*x60 + x32*x72 + x34*x70 + x54*x76 + x71*x94 + x76*x96;
      const double x106 = (-alpha3*(q1dot*x34 + q2dot*x94 + q3dot*x32 - xi3) + on*(tau_load3 - x15*x18 + x19*x24) - x103*x91*x93 + x105 - x54*x58 + x58*x63 - x58*x96 + x69 - x89*x95 - x97)*1.0/(x12 - x14*x89*x89 - x91*x93*x93);
      const double x107 = x103*x91 - x106*x91*x93;
      const double x108 = x77 + x83 - x85;
      const double x109 = x108 + x81 + x82;
      const double x110 = q1dot*x79;
      const double x111 = x110*x36;
      const double x112 = x110*x29;
      const double x113 = q1dot*x75;
      const double x114 = -q2dot*x76 + x104;
      const double x115 = x113 + x114;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = -x106*x14*x89 - x107*x92 + x14*x87;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x107;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = x106;
      dx[6*EXO_LANES + l] = -q1dot*x109 + q2dot*(x111 + x112 - x113 + x77) + q3dot*x115 + x86;
      dx[7*EXO_LANES + l] = q1dot*(x109 - x111 - x112 + x113) - 3*q2dot*x77 - q3dot*x114 + x102;
      dx[8*EXO_LANES + l] = q1dot*(-x108 - x115) + q2dot*(x114 + x77) + x105;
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
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q3d = ref[2*EXO_LANES + l];
      const double q1d_dot = ref[3*EXO_LANES + l], q2d_dot = ref[4*EXO_LANES + l], q3d_dot = ref[5*EXO_LANES + l];
      const double q1d_ddot = ref[6*EXO_LANES + l], q2d_ddot = ref[7*EXO_LANES + l], q3d_ddot = ref[8*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l], sin_q3 = trig[4*EXO_LANES + l], cos_q3 = trig[5*EXO_LANES + l];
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
      const double x45 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
      const double x46 = ctrl_l1*ctrl_l1;
      const double x47 = cos_q2*ctrl_l1;
      const double x48 = ctrl_d2*ctrl_m2;
      const double x49 = x47*x48;
      const double x50 = ctrl_l2*ctrl_m3;
      const double x51 = x47*x50;
      const double x52 = ctrl_l1*ctrl_m3;
      const double x53 = ctrl_d3*x52;
      const double x54 = x53*x7;
      const double x55 = ctrl_d3*x50;
      const double x56 = sin_q3*x55;
      const double x57 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
      const double x58 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x56 + x57;
      const double x59 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x46 + ctrl_m3*x46 + 2*x49 + 2*x51 + 2*x54 + x58;
      const double x60 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
      const double x61 = -x49 - x51 - x54 - x58;
      const double x62 = -kd3*(-q3d_dot + q3dot) - kp3*(q3 - q3d) + q3d_ddot;
      const double x63 = -x56 + x57;
      const double x64 = x54 + x63;
      const double x65 = ctrl_l1*x18;
      const double x66 = x27*x55;
      const double x67 = x34*x53;
      const double x68 = cos_q3*x55;
      const double x69 = q3dot*x68;
      const double x70 = x21*x69;
      const double x71 = ctrl_l1*sin_q2;
      const double x72 = q2dot*x71;
      const double x73 = x48*x72;
      const double x74 = x50*x72;
      const double x75 = q3dot*x67;
      const double x76 = q2dot*x69;
      const double x77 = 2*x76;
      const double x78 = q2dot*x67;
      const double x79 = ctrl_g*sin_q1;
      const double x80 = ctrl_g*x29;
      const double x81 = x48*x80;
      const double x82 = ctrl_d3*ctrl_g*ctrl_m3*x37;
      const double x83 = x50*x80;
      const double x84 = x81 + x82 + x83;
      const double x85 = -alpha1*(q1dot*x59 + q2dot*x61 + q3dot*x64 - xi1) + ctrl_d1*ctrl_m1*x79 + ctrl_l1*ctrl_m2*x79 + x52*x79 + x84;
      const double x86 = -fmin(fmax(2*q3dot*x78 - x17*x67 - x21*x73 - x21*x74 - x21*x75 + x21*x78 - x26*x67 + x45*x59 + x48*x65 + x50*x65 + x60*x61 + x62*x64 - x66 - x70 + x77 + x85, -tau_max1), tau_max1);
      const double x87 = -friction_b1*q1dot + on*(tau_load1 + x40*(cos_q1*plant_l1 + x41 - x42) + x43*(x15 + x44)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x34 + plant_d3*plant_l1*plant_m3*x17*x34 + plant_d3*plant_l1*plant_m3*x26*x34 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x16 - plant_m3*x16 - q1dot*x23*x35 - x1*x19 - x19*x4 + x22 - x24*x35 - x25 + x28 - x30 - x33 - x39 - x86 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x36)
      ));
      const double x88 = -x11 + x12;
      const double x89 = x88 + x9;
      const double x90 = -x13 - x3 - x5 - x9;
      const double x91 = 1.0/(x13 - x14*x90*x90);
      const double x92 = x14*x90;
      const double x93 = -x88 - x89*x92;
      const double x94 = q1dot*q1dot;
      const double x95 = x35*x94;
      const double x96 = q1dot*x68;
      const double x97 = x67*x94;
      const double x98 = -x63;
      const double x99 = alpha3*(q1dot*x64 + q2dot*x98 + q3dot*x57 - xi3);
      const double x100 = fmin(fmax(x17*x68 - x23*x96 + x45*x64 + x57*x62 + x60*x98 + x68*x94 + x82 + x97 - x99, -tau_max3), tau_max3);
      const double x101 = x14*x87;
      const double x102 = sin_q2*x94;
      const double x103 = plant_l1*x102;
      const double x104 = ctrl_l1*x102;
      const double x105 = -x82;
      const double x106 = alpha2*(q1dot*x61 + q2dot*x58 + q3dot*x98 - xi2);
      const double x107 = fmin(fmax(x104*x48 + x104*x50 + x105 - x106 + x45*x61 + x58*x60 + x62*x98 + x66 + x70 - x77 - x81 - x83 - x97, -tau_max2), tau_max2);
      const double x108 = -friction_b2*q2dot + on*(tau_load2 + x40*(-x41 + x42) - x43*x44) - x1*x103 - x101*x90 - x103*x4 + x107 - x22 + x25 - x28 + x30 + x33 + x39 + x95 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x36)
      ));
      const double x109 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot - friction_b3*q3dot + on*(tau_load3 + x38*x43 - x40*x42) + x100 - x101*x89 - x108*x91*x93 - x17*x20 - x20*x94 - x39 - x95 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x36)
      )))*1.0/(x12 - x14*x89*x89 - x91*x93*x93);
      const double x110 = x108*x91 - x109*x91*x93;
      const double x111 = x69 + x75 - x78;
      const double x112 = x111 + x73 + x74;
      const double x113 = q1dot*x71;
      const double x114 = x113*x48;
      const double x115 = x113*x50;
      const double x116 = q1dot*x67;
      const double x117 = -q2dot*x68 + x96;
      const double x118 = x116 + x117;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = -x109*x14*x89 - x110*x92 + x14*x87;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x110;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = x109;
      dx[6*EXO_LANES + l] = -q1dot*x112 + q2dot*(x114 + x115 - x116 + x69) + q3dot*x118 - x85 - x86;
      dx[7*EXO_LANES + l] = q1dot*(x112 - x114 - x115 + x116) - q3dot*x117 + x106 + x107 - x76 + x84;
      dx[8*EXO_LANES + l] = q1dot*(-x111 - x118) + q2dot*(x117 + x69) + x100 + x105 + x99;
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
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q3d = ref[2*EXO_LANES + l];
      const double q1d_dot = ref[3*EXO_LANES + l], q2d_dot = ref[4*EXO_LANES + l], q3d_dot = ref[5*EXO_LANES + l];
      const double q1d_ddot = ref[6*EXO_LANES + l], q2d_ddot = ref[7*EXO_LANES + l], q3d_ddot = ref[8*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l], sin_q3 = trig[4*EXO_LANES + l], cos_q3 = trig[5*EXO_LANES + l];
      const double sin_qhat1 = trig[6*EXO_LANES + l], cos_qhat1 = trig[7*EXO_LANES + l];
      const double sin_qhat2 = trig[8*EXO_LANES + l], cos_qhat2 = trig[9*EXO_LANES + l];
      const double sin_qhat3 = trig[10*EXO_LANES + l], cos_qhat3 = trig[11*EXO_LANES + l];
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
      const double x79 = -what1;
      const double x80 = -qhat1;
      const double x81 = -kd1*(-q1d_dot - x79) - kp1*(-q1d - x80) + q1d_ddot;
      const double x82 = -what2;
      const double x83 = -qhat2;
      const double x84 = -kd2*(-q2d_dot - x82) - kp2*(-q2d - x83) + q2d_ddot;
      const double x85 = -what3;
      const double x86 = -qhat3;
      const double x87 = -kd3*(-q3d_dot - x85) - kp3*(-q3d - x86) + q3d_ddot;
      const double x88 = x60*x87 + x70*x84 + x77*x81;
      const double x89 = -x78 + x88;
      const double x90 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
      const double x91 = ctrl_d3*ctrl_g*ctrl_m3*(cos_qhat1*x90 - sin_qhat1*x50);
      const double x92 = x22*x33;
      const double x93 = x91 - x92;
      const double x94 = what2*what2;
      const double x95 = ctrl_l1*sin_qhat2;
      const double x96 = x94*x95;
      const double x97 = what3*what3;
      const double x98 = cos_qhat3*x54;
      const double x99 = x97*x98;
      const double x100 = ctrl_d3*x25*x90;
      const double x101 = what3*x98;
      const double x102 = 2*what1;
      const double x103 = x101*x102;
      const double x104 = what2*x95;
      const double x105 = x104*x26;
      const double x106 = x104*x29;
      const double x107 = what3*x100;
      const double x108 = 2*what2;
      const double x109 = x101*x108;
      const double x110 = what2*x100;
      const double x111 = 2*what3*x110 - x100*x94 - x100*x97 - x102*x105 - x102*x106 - x102*x107 + x102*x110 - x103 + x109 + x26*x96 + x29*x96 - x99;
      const double x112 = ctrl_d1*ctrl_m1*x24 + ctrl_l1*ctrl_m2*x24 + on*(tau_load1 + x14*(cos_q1*plant_l1 + x15 - x17) + x18*(x19 + x23)) - plant_d1*plant_g*plant_m1*sin_q1 - plant_m2*x31 - plant_m3*x31 - x1*x41 + x1*x48 + x111 + x24*x25 + x28 + x30 - x32 - x34 + x35*x39 + x37 + x38*x39 - x39*x43 - x39*x45 + x39*x46 - x4*x41 + x4*x48 - x44 + x47 + x89 + x93;
      const double x113 = -x10 + x11;
      const double x114 = x113 + x8;
      const double x115 = -x12 - x3 - x5 - x8;
      const double x116 = 1.0/(x12 - x13*x115*x115);
      const double x117 = x115*x13;
      const double x118 = -x113 - x114*x117;
      const double x119 = x112*x13;
      const double x120 = q1dot*q1dot;
      const double x121 = x120*x39;
      const double x122 = x120*x40;
      const double x123 = -x59;
      const double x124 = alpha2*(what1*x70 + what2*x69 + what3*x123 - xi2);
      const double x125 = x123*x87 + x69*x84 + x70*x81;
      const double x126 = -x124 + x125;
      const double x127 = what1*what1;
      const double x128 = x127*x95;
      const double x129 = x100*x127;
      const double x130 = x103 + x128*x26 + x128*x29 - x129 + x99;
      const double x131 = on*(tau_load2 + x14*(-x15 + x17) - x18*x23) - x1*x122 - x109 - x115*x119 + x121 - x122*x4 + x126 + x130 - x28 - x30 + x32 + x34 - x37 + x44 - x47 - x91 + x92;
      const double x132 = alpha3*(what1*x60 + what2*x123 + what3*x58 - xi3);
      const double x133 = x123*x84 + x58*x87 + x60*x81;
      const double x134 = -x132 + x133;
      const double x135 = what1*x98;
      const double x136 = -x108*x135 + x127*x98 + x129 + x94*x98;
      const double x137 = (on*(tau_load3 - x14*x17 + x18*x22) - x114*x119 - x116*x118*x131 - x120*x36 - x121 + x134 + x136 - x36*x38 + x36*x45 + x93)*1.0/(x11 - x116*x118*x118 - x13*x114*x114);
      const double x138 = -x116*x118*x137 + x116*x131;
      const double x139 = -q1 - x80;
      const double x140 = x60*x60;
      const double x141 = x70*x70;
      const double x142 = x123*x123;
      const double x143 = 1.0/(2*x123*x60*x70 - x140*x69 - x141*x58 - x142*x77 + x58*x69*x77);
      const double x144 = x123*x70 - x60*x69;
      const double x145 = x123*x60 - x58*x70;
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
      const double x156 = -ctrl_I2*x53 - ctrl_l1*x26*x49*x54 - x147*x148 - x148*x149*x49 + x155 - x53*x65;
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
      const double x177 = x176*x29;
      const double x178 = sin_qhat3*sin_qhat3;
      const double x179 = ctrl_d2*x73;
      const double x180 = 2*x179;
      const double x181 = x168*x176;
      const double x182 = x164*x178;
      const double x183 = x51*x51;
      const double x184 = x166*x183;
      const double x185 = 1.0/(ctrl_I1*x157 - 2*ctrl_d2*x175*x177 - x151*x176*x180 - x153*x180*x49 + x157*x71 + x157*x73 + x157*x74 + x158*x57 + x159*x65 + x159*x67 + x160*x65 + x161*x71 + x161*x73 + x162*x71 + x162*x74 + x163*x71 + x163*x73 + x164*x71 + x164*x73 - x165*x178 + x165 + x166*x65 - x167*x183 + x167 + x168*x57 - x169*x176 + x169 - x172*x176 + x172 - x173*x176 - x173*x178 - x173*x183 - 2*x173*x49*x51 + x173 + x174*x71 - x181*x57 - x182*x71 - x182*x73 - x184*x65);
      const double x186 = x132*x185;
      const double x187 = x157 + x161 + x162 + x163 + x164 + x174 - x182;
      const double x188 = x155 + x187;
      const double x189 = x124*x185;
      const double x190 = x185*x78;
      const double x191 = -q2 - x83;
      const double x192 = -x123*x77 + x60*x70;
      const double x193 = ctrl_I3*x71 + ctrl_I3*x74 + x159 + x160 + x166 + x175 - x184 + x57*x71 + x57*x73;
      const double x194 = ctrl_l2*x72;
      const double x195 = sin_qhat3*x149*x194;
      const double x196 = cos_qhat2*x147*x194;
      const double x197 = cos_qhat2*ctrl_m3*x179*x52;
      const double x198 = -ctrl_I1*x55 + x156 + x193 - x195 - x196 - x197 - x55*x71 - x55*x73;
      const double x199 = -q3 - x86;
      const double x200 = x101 + x107 - x110;
      const double x201 = x105 + x106 + x200;
      const double x202 = what1*x95;
      const double x203 = x202*x26;
      const double x204 = x202*x29;
      const double x205 = what1*x100;
      const double x206 = -what2*x98 + x135;
      const double x207 = x205 + x206;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x112*x13 - x114*x13*x137 - x117*x138;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x138;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = x137;
      dx[6*EXO_LANES + l] = -2*theta1*x139 - x79;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*(x156*x186 + x187*x190 + x188*x189) - x139*theta1*theta1 + x143*(x126*x145 + x134*x144 + x89*(-x142 + x58*x69));
      dx[8*EXO_LANES + l] = -2*theta2*x191 - x82;
      dx[9*EXO_LANES + l] = hgo_uses_tauhat*(x186*x198 + x188*x190 + x189*(ctrl_I3*x75 + ctrl_I3*x76 + 2*x152 + 2*x154 + x187 + x193 + x57*x75)) + x143*(x126*(-x140 + x58*x77) + x134*x192 + x145*x89) - x191*theta2*theta2;
      dx[10*EXO_LANES + l] = -2*theta3*x199 - x85;
      dx[11*EXO_LANES + l] = hgo_uses_tauhat*(x156*x190 + x186*(ctrl_I1*x65 + ctrl_I1*x67 - ctrl_I1*x68 + ctrl_I2*x71 + ctrl_I2*x73 + ctrl_I2*x74 + x158 + x168 - x171*x176 + x171 - x177*x180 - x181 + x193 - 2*x195 - 2*x196 - 2*x197 + x65*x71 + x65*x74 + x67*x71 + x67*x73 - x68*x71 - x68*x73) + x189*x198) + x143*(x126*x192 + x134*(-x141 + x69*x77) + x144*x89) - x199*theta3*theta3;
      dx[12*EXO_LANES + l] = -what1*x201 + what2*(x101 + x203 + x204 - x205) + what3*x207 + x111 + x88;
      dx[13*EXO_LANES + l] = what1*(x201 - x203 - x204 + x205) - 3*what2*x101 - what3*x206 + x125 + x130;
      dx[14*EXO_LANES + l] = what1*(-x200 - x207) + what2*(x101 + x206) + x133 + x136;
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
      const double q1d = ref[0*EXO_LANES + l], q2d = ref[1*EXO_LANES + l], q3d = ref[2*EXO_LANES + l];
      const double q1d_dot = ref[3*EXO_LANES + l], q2d_dot = ref[4*EXO_LANES + l], q3d_dot = ref[5*EXO_LANES + l];
      const double q1d_ddot = ref[6*EXO_LANES + l], q2d_ddot = ref[7*EXO_LANES + l], q3d_ddot = ref[8*EXO_LANES + l];
      const double on = dist_on[l];
      const double sin_q1 = trig[0*EXO_LANES + l], cos_q1 = trig[1*EXO_LANES + l], sin_q2 = trig[2*EXO_LANES + l];
      const double cos_q2 = trig[3*EXO_LANES + l], sin_q3 = trig[4*EXO_LANES + l], cos_q3 = trig[5*EXO_LANES + l];
      const double sin_qhat1 = trig[6*EXO_LANES + l], cos_qhat1 = trig[7*EXO_LANES + l];
      const double sin_qhat2 = trig[8*EXO_LANES + l], cos_qhat2 = trig[9*EXO_LANES + l];
      const double sin_qhat3 = trig[10*EXO_LANES + l], cos_qhat3 = trig[11*EXO_LANES + l];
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
      const double x84 = -what1;
      const double x85 = -qhat1;
      const double x86 = -kd1*(-q1d_dot - x84) - kp1*(-q1d - x85) + q1d_ddot;
      const double x87 = -what2;
      const double x88 = -qhat2;
      const double x89 = -kd2*(-q2d_dot - x87) - kp2*(-q2d - x88) + q2d_ddot;
      const double x90 = -what3;
      const double x91 = -qhat3;
      const double x92 = -kd3*(-q3d_dot - x90) - kp3*(-q3d - x91) + q3d_ddot;
      const double x93 = what2*what2;
      const double x94 = ctrl_l1*sin_qhat2;
      const double x95 = x93*x94;
      const double x96 = ctrl_d3*x41*x50;
      const double x97 = what3*what3;
      const double x98 = what2*x94;
      const double x99 = x45*x98;
      const double x100 = 2*what1;
      const double x101 = x48*x98;
      const double x102 = what3*x96;
      const double x103 = what2*x96;
      const double x104 = cos_qhat3*x54;
      const double x105 = x104*x97;
      const double x106 = what3*x104;
      const double x107 = x100*x106;
      const double x108 = what2*x106;
      const double x109 = 2*x108;
      const double x110 = -x105 - x107 + x109;
      const double x111 = 2*what3*x103 - x100*x101 - x100*x102 + x100*x103 - x100*x99 + x110 + x45*x95 + x48*x95 - x93*x96 - x96*x97;
      const double x112 = -fmin(fmax(x111 + x44 + x47 + x49 + x60*x92 + x70*x89 + x77*x86 + x79 + x81 + x82 + x83, -tau_max1), tau_max1);
      const double x113 = -friction_b1*q1dot + on*(tau_load1 + x36*(cos_q1*plant_l1 + x37 - x38) + x39*(x14 + x40)) - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x31 + plant_d3*plant_l1*plant_m3*x16*x31 + plant_d3*plant_l1*plant_m3*x24*x31 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x15 - plant_m3*x15 - q1dot*x21*x32 - x1*x18 - x112 - x18*x4 + x20 - x22*x32 - x23 + x25 - x27 - x30 - x35 - ((friction_fc1 == 0) ? (
         0
      )
      : (
         friction_fc1*tanh(q1dot*x33)
      ));
      const double x114 = -x10 + x11;
      const double x115 = x114 + x8;
      const double x116 = -x12 - x3 - x5 - x8;
      const double x117 = 1.0/(x12 - x13*x116*x116);
      const double x118 = x116*x13;
      const double x119 = -x114 - x115*x118;
      const double x120 = q1dot*q1dot;
      const double x121 = x120*x32;
      const double x122 = -x59;
      const double x123 = alpha3*(what1*x60 + what2*x122 + what3*x58 - xi3);
      const double x124 = what1*what1;
      const double x125 = what1*x104;
      const double x126 = x124*x96;
      const double x127 = x126 + x44;
      const double x128 = -2*what2*x125 + x104*x124 + x104*x93 + x127;
      const double x129 = fmin(fmax(x122*x89 - x123 + x128 + x58*x92 + x60*x86, -tau_max3), tau_max3);
      const double x130 = -x129;
      const double x131 = x113*x13;
      const double x132 = x120*x17;
      const double x133 = x124*x94;
      const double x134 = x133*x45;
      const double x135 = x133*x48;
      const double x136 = -x44;
      const double x137 = alpha2*(what1*x70 + what2*x69 + what3*x122 - xi2);
      const double x138 = fmin(fmax(x105 + x107 - x109 + x122*x92 - x126 + x134 + x135 + x136 - x137 - x47 - x49 + x69*x89 + x70*x86, -tau_max2), tau_max2);
      const double x139 = -friction_b2*q2dot + on*(tau_load2 + x36*(-x37 + x38) - x39*x40) - x1*x132 - x116*x131 + x121 - x132*x4 + x138 - x20 + x23 - x25 + x27 + x30 + x35 - ((friction_fc2 == 0) ? (
         0
      )
      : (
         friction_fc2*tanh(q2dot*x33)
      ));
      const double x140 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot - friction_b3*q3dot + on*(tau_load3 + x34*x39 - x36*x38) - x115*x131 - x117*x119*x139 - x120*x19 - x121 - x130 - x16*x19 - x35 - ((friction_fc3 == 0) ? (
         0
      )
      : (
         friction_fc3*tanh(q3dot*x33)
      )))*1.0/(x11 - x117*x119*x119 - x13*x115*x115);
      const double x141 = -x117*x119*x140 + x117*x139;
      const double x142 = -q1 - x85;
      const double x143 = ctrl_m3*ctrl_m3;
      const double x144 = x143*x52;
      const double x145 = ctrl_l1*x66;
      const double x146 = ctrl_d3*x143;
      const double x147 = x143*x56;
      const double x148 = ctrl_l2*x147;
      const double x149 = x148*x61;
      const double x150 = x148*x51;
      const double x151 = ctrl_l1*sin_qhat3*x150;
      const double x152 = ctrl_I3*x62 + ctrl_I3*x63 + x149 + x151 + x57*x62;
      const double x153 = -ctrl_I2*x53 - ctrl_l1*x42*x45*x54 - x144*x145 - x145*x146*x42 + x152 - x53*x65;
      const double x154 = ctrl_I2*ctrl_I3;
      const double x155 = ctrl_I1*ctrl_I2;
      const double x156 = ctrl_I1*ctrl_I3;
      const double x157 = ctrl_I1*x57;
      const double x158 = ctrl_I2*x57;
      const double x159 = ctrl_I3*x65;
      const double x160 = ctrl_I3*x67;
      const double x161 = x147*x66;
      const double x162 = ctrl_I1*x161;
      const double x163 = x147*x72;
      const double x164 = ctrl_I2*x163;
      const double x165 = x64*x72*(ctrl_m2*ctrl_m2);
      const double x166 = ctrl_I3*x165;
      const double x167 = x66*x72;
      const double x168 = x143*x167;
      const double x169 = ctrl_I3*x168;
      const double x170 = x167*x56*(ctrl_m3*ctrl_m3*ctrl_m3);
      const double x171 = x57*x65;
      const double x172 = ctrl_I3*x73;
      const double x173 = cos_qhat2*cos_qhat2;
      const double x174 = x173*x48;
      const double x175 = sin_qhat3*sin_qhat3;
      const double x176 = ctrl_d2*x73;
      const double x177 = 2*x176;
      const double x178 = x165*x173;
      const double x179 = x161*x175;
      const double x180 = x51*x51;
      const double x181 = x163*x180;
      const double x182 = 1.0/(ctrl_I1*x154 - 2*ctrl_d2*x172*x174 - x148*x173*x177 - x150*x177*x42 + x154*x71 + x154*x73 + x154*x74 + x155*x57 + x156*x65 + x156*x67 + x157*x65 + x158*x71 + x158*x73 + x159*x71 + x159*x74 + x160*x71 + x160*x73 + x161*x71 + x161*x73 - x162*x175 + x162 + x163*x65 - x164*x180 + x164 + x165*x57 - x166*x173 + x166 - x169*x173 + x169 - x170*x173 - x170*x175 - x170*x180 - 2*x170*x42*x51 + x170 + x171*x71 - x178*x57 - x179*x71 - x179*x73 - x181*x65);
      const double x183 = x123*x182;
      const double x184 = x154 + x158 + x159 + x160 + x161 + x171 - x179;
      const double x185 = x152 + x184;
      const double x186 = x137*x182;
      const double x187 = x182*x78;
      const double x188 = x60*x60;
      const double x189 = x70*x70;
      const double x190 = x122*x122;
      const double x191 = 1.0/(2*x122*x60*x70 - x188*x69 - x189*x58 - x190*x77 + x58*x69*x77);
      const double x192 = x122*x70 - x60*x69;
      const double x193 = -x128 - x130;
      const double x194 = x122*x60 - x58*x70;
      const double x195 = x138 + x47 + x49;
      const double x196 = x110 + x127 - x134 - x135 + x195;
      const double x197 = x112 + x44 + x47 + x49 + x81 + x82 + x83;
      const double x198 = -x111 - x197;
      const double x199 = -q2 - x88;
      const double x200 = -x122*x77 + x60*x70;
      const double x201 = ctrl_I3*x71 + ctrl_I3*x74 + x156 + x157 + x163 + x172 - x181 + x57*x71 + x57*x73;
      const double x202 = ctrl_l2*x72;
      const double x203 = sin_qhat3*x146*x202;
      const double x204 = cos_qhat2*x144*x202;
      const double x205 = cos_qhat2*ctrl_m3*x176*x52;
      const double x206 = -ctrl_I1*x55 + x153 + x201 - x203 - x204 - x205 - x55*x71 - x55*x73;
      const double x207 = -q3 - x91;
      const double x208 = x102 - x103 + x106;
      const double x209 = x101 + x208 + x99;
      const double x210 = what1*x94;
      const double x211 = x210*x45;
      const double x212 = x210*x48;
      const double x213 = what1*x96;
      const double x214 = -what2*x104 + x125;
      const double x215 = x213 + x214;
      dx[l] = q1dot;
      dx[EXO_LANES + l] = x113*x13 - x115*x13*x140 - x118*x141;
      dx[2*EXO_LANES + l] = q2dot;
      dx[3*EXO_LANES + l] = x141;
      dx[4*EXO_LANES + l] = q3dot;
      dx[5*EXO_LANES + l] = x140;
      dx[6*EXO_LANES + l] = -2*theta1*x142 - x84;
      dx[7*EXO_LANES + l] = hgo_uses_tauhat*(x153*x183 + x184*x187 + x185*x186) - x142*theta1*theta1 + x191*(x192*x193 + x194*x196 + x198*(-x190 + x58*x69));
      dx[8*EXO_LANES + l] = -2*theta2*x199 - x87;
      dx[9*EXO_LANES + l] = hgo_uses_tauhat*(x183*x206 + x185*x187 + x186*(ctrl_I3*x75 + ctrl_I3*x76 + 2*x149 + 2*x151 + x184 + x201 + x57*x75)) + x191*(x193*x200 + x194*x198 + x196*(-x188 + x58*x77)) - x199*theta2*theta2;
      dx[10*EXO_LANES + l] = -2*theta3*x207 - x90;
      dx[11*EXO_LANES + l] = hgo_uses_tauhat*(x153*x187 + x183*(ctrl_I1*x65 + ctrl_I1*x67 - ctrl_I1*x68 + ctrl_I2*x71 + ctrl_I2*x73 + ctrl_I2*x74 + x155 + x165 - x168*x173 + x168 - x174*x177 - x178 + x201 - 2*x203 - 2*x204 - 2*x205 + x65*x71 + x65*x74 + x67*x71 + x67*x73 - x68*x71 - x68*x73) + x186*x206) + x191*(x192*x198 + x193*(-x189 + x69*x77) + x196*x200) - x207*theta3*theta3;
      dx[12*EXO_LANES + l] = -what1*x209 + what2*(x106 + x211 + x212 - x213) + what3*x215 - x197 - x79;
      dx[13*EXO_LANES + l] = what1*(x209 - x211 - x212 + x213) - what3*x214 - x108 + x137 + x195 + x44;
      dx[14*EXO_LANES + l] = what1*(-x208 - x215) + what2*(x106 + x214) + x123 + x129 + x136;
   }
}
