/* Model exo3 (hip, knee and ankle: the paper's leg with a Winter-scaled foot) of models/exo3.toml: model kernels and closed loops.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#include <math.h>

#include "exo3_kernels.h"

/* inertia matrix M(q), row-major (eq. 1-2)
 *   in[3]: q1, q2, q3
 *   out[9]: M11, M12, M13, M21, M22, M23, M31, M32, M33
 */
void exo3_lagrangian_M(const double * in, const void * params, double * out)
{
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1], plant_I3 = p->plant.I[2];
   const double q2 = in[1], q3 = in[2];
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double x0 = plant_l1*plant_l1;
   const double x1 = cos_q2*plant_l1;
   const double x2 = plant_d2*plant_m2*x1;
   const double x3 = plant_l2*plant_m3;
   const double x4 = x1*x3;
   const double x5 = plant_d3*plant_l1*plant_m3*sin_q2_m_q3;
   const double x6 = plant_d3*sin_q3*x3;
   const double x7 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x8 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x6 + x7;
   const double x9 = -x2 - x4 - x5 - x8;
   const double x10 = -x6 + x7;
   const double x11 = x10 + x5;
   const double x12 = -x10;
   out[0] = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + 2*x2 + 2*x4 + 2*x5 + x8;
   out[1] = x9;
   out[2] = x11;
   out[3] = x9;
   out[4] = x8;
   out[5] = x12;
   out[6] = x11;
   out[7] = x12;
   out[8] = x7;
}

/* Coriolis and centrifugal vector c(q, qdot) = C(q, qdot) qdot (eq. 1-2)
 *   in[6]: q1, qdot1, q2, qdot2, q3, qdot3
 *   out[3]: c1, c2, c3
 */
void exo3_lagrangian_c(const double * in, const void * params, double * out)
{
   const exo3_params *p = (const exo3_params *)params;
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double qdot1 = in[1], q2 = in[2], qdot2 = in[3], q3 = in[4], qdot3 = in[5];
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x0 = qdot2*qdot2;
   const double x1 = cos_q2_m_q3*plant_d3*plant_m3;
   const double x2 = qdot3*qdot3;
   const double x3 = plant_l1*x1;
   const double x4 = 2*qdot1;
   const double x5 = qdot3*x4;
   const double x6 = plant_d2*plant_m2;
   const double x7 = plant_l1*sin_q2;
   const double x8 = qdot2*x4;
   const double x9 = x7*x8;
   const double x10 = plant_l2*plant_m3;
   const double x11 = cos_q3*plant_d3*x10;
   const double x12 = -2*qdot2*qdot3*x11 + x11*x2 + x11*x5;
   const double x13 = qdot1*qdot1;
   const double x14 = x13*x7;
   const double x15 = x13*x3;
   out[0] = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*qdot1*qdot2 + 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*qdot2*qdot3 + plant_d2*plant_l1*plant_m2*sin_q2*x0 + plant_l1*plant_l2*plant_m3*sin_q2*x0 - plant_l1*x0*x1 - x10*x9 - x12 - x2*x3 - x3*x5 - x6*x9;
   out[1] = x10*x14 + x12 + x14*x6 - x15;
   out[2] = x0*x11 + x11*x13 - x11*x8 + x15;
}

/* gravity vector G(q) = dV/dq (eq. 1-2)
 *   in[3]: q1, q2, q3
 *   out[3]: G1, G2, G3
 */
void exo3_lagrangian_G(const double * in, const void * params, double * out)
{
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_g = p->plant.g;
   const double q1 = in[0], q2 = in[1], q3 = in[2];
   const double sin_q1 = sin(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double cos_q1_m_q2_p_q3 = cos(q1 - q2 + q3);
   const double x0 = plant_g*sin_q1;
   const double x1 = plant_g*plant_m3;
   const double x2 = cos_q1_m_q2_p_q3*plant_d3*x1;
   const double x3 = plant_d2*plant_g*plant_m2*sin_q1_m_q2 + plant_l2*sin_q1_m_q2*x1 + x2;
   out[0] = plant_d1*plant_m1*x0 + plant_l1*plant_m2*x0 + plant_l1*sin_q1*x1 + x3;
   out[1] = -x3;
   out[2] = x2;
}

/* J = d(x, y)/dq of the interaction point, row-major (eq. 6, erratum 4)
 *   in[3]: q1, q2, q3
 *   out[6]: J11, J12, J13, J21, J22, J23
 */
void exo3_lagrangian_J(const double * in, const void * params, double * out)
{
   const exo3_params *p = (const exo3_params *)params;
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d3 = p->plant.d[2];
   const double q1 = in[0], q2 = in[1], q3 = in[2];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double cos_q1_m_q2 = cos(q1 - q2);
   const double sin_q1_m_q2_p_q3 = sin(q1 - q2 + q3);
   const double cos_q1_m_q2_p_q3 = cos(q1 - q2 + q3);
   const double x0 = -plant_d3*sin_q1_m_q2_p_q3;
   const double x1 = cos_q1_m_q2*plant_l2 + x0;
   const double x2 = cos_q1_m_q2_p_q3*plant_d3;
   const double x3 = plant_l2*sin_q1_m_q2 + x2;
   out[0] = cos_q1*plant_l1 + x1;
   out[1] = -x1;
   out[2] = x0;
   out[3] = plant_l1*sin_q1 + x3;
   out[4] = -x3;
   out[5] = x2;
}

/* interaction point (x, y), the hip at (0, sum l) (eq. 5, erratum 3)
 *   in[3]: q1, q2, q3
 *   out[2]: x, y
 */
void exo3_lagrangian_foot(const double * in, const void * params, double * out)
{
   const exo3_params *p = (const exo3_params *)params;
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1], plant_l3 = p->plant.l[2];
   const double plant_d3 = p->plant.d[2];
   const double q1 = in[0], q2 = in[1], q3 = in[2];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double cos_q1_m_q2 = cos(q1 - q2);
   const double sin_q1_m_q2_p_q3 = sin(q1 - q2 + q3);
   const double cos_q1_m_q2_p_q3 = cos(q1 - q2 + q3);
   out[0] = cos_q1_m_q2_p_q3*plant_d3 + plant_l1*sin_q1 + plant_l2*sin_q1_m_q2;
   out[1] = -cos_q1*plant_l1 - cos_q1_m_q2*plant_l2 + plant_d3*sin_q1_m_q2_p_q3 + plant_l1 + plant_l2 + plant_l3;
}

/* forward dynamics qddot = M^-1 (tau - c - G), no interaction (eq. 1, 4)
 *   in[9]: q1, qdot1, q2, qdot2, q3, qdot3, tau1, tau2, tau3
 *   out[3]: q1ddot, q2ddot, q3ddot
 */
void exo3_lagrangian_qddot(const double * in, const void * params, double * out)
{
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1], plant_I3 = p->plant.I[2];
   const double plant_g = p->plant.g;
   const double q1 = in[0], qdot1 = in[1], q2 = in[2], qdot2 = in[3], q3 = in[4], qdot3 = in[5], tau1 = in[6];
   const double tau2 = in[7], tau3 = in[8];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x0 = plant_l1*plant_l1;
   const double x1 = plant_l1*plant_m2;
   const double x2 = plant_d2*x1;
   const double x3 = cos_q2*x2;
   const double x4 = plant_l1*plant_m3;
   const double x5 = plant_l2*x4;
   const double x6 = cos_q2*x5;
   const double x7 = plant_d3*x4;
   const double x8 = sin_q2_m_q3*x7;
   const double x9 = plant_d3*plant_l2*plant_m3;
   const double x10 = sin_q3*x9;
   const double x11 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x12 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x10 + x11;
   const double x13 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x12 + 2*x3 + 2*x6 + 2*x8);
   const double x14 = plant_g*plant_m3;
   const double x15 = cos_q1_m_q2_p_q3*plant_d3*x14;
   const double x16 = plant_g*sin_q1;
   const double x17 = qdot2*qdot2;
   const double x18 = sin_q2*x17;
   const double x19 = qdot3*qdot3;
   const double x20 = cos_q2_m_q3*x7;
   const double x21 = 2*qdot2;
   const double x22 = x20*x21;
   const double x23 = cos_q3*x9;
   const double x24 = qdot3*x23;
   const double x25 = plant_d2*plant_g*plant_m2*sin_q1_m_q2 + plant_l2*sin_q1_m_q2*x14 - 2*qdot1*x24 - x19*x23 + x21*x24;
   const double x26 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*qdot1*qdot3 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x17 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x19 - plant_d1*plant_m1*x16 + 2*plant_d2*plant_l1*plant_m2*qdot1*qdot2*sin_q2 + 2*plant_l1*plant_l2*plant_m3*qdot1*qdot2*sin_q2 - plant_l1*sin_q1*x14 - qdot1*x22 - qdot3*x22 + tau1 - x1*x16 - x15 - x18*x2 - x18*x5 - x25;
   const double x27 = -x10 + x11;
   const double x28 = x27 + x8;
   const double x29 = -x12 - x3 - x6 - x8;
   const double x30 = 1.0/(x12 - x13*x29*x29);
   const double x31 = x13*x29;
   const double x32 = -x27 - x28*x31;
   const double x33 = x13*x26;
   const double x34 = qdot1*qdot1;
   const double x35 = sin_q2*x34;
   const double x36 = x15 + x20*x34;
   const double x37 = tau2 - x2*x35 + x25 - x29*x33 - x35*x5 + x36;
   const double x38 = (2*cos_q3*plant_d3*plant_l2*plant_m3*qdot1*qdot2 + tau3 - x17*x23 - x23*x34 - x28*x33 - x30*x32*x37 - x36)*1.0/(x11 - x13*x28*x28 - x30*x32*x32);
   const double x39 = -x30*x32*x38 + x30*x37;
   out[0] = x13*x26 - x13*x28*x38 - x31*x39;
   out[1] = x39;
   out[2] = x38;
}

/* closed loop, the plant alone, tau = 0 (eq. 1)
 *   in[6]: q1, q1dot, q2, q2dot, q3, q3dot
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_passive_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   (void)trig;
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1], plant_I3 = p->plant.I[2];
   const double plant_g = p->plant.g;
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double q1d = ref[0], q2d = ref[1], q3d = ref[2], q1d_dot = ref[3], q2d_dot = ref[4], q3d_dot = ref[5];
   double q1_del1, q1_del2, q2_del1, q2_del2, q3_del1, q3_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
      q3_del1 = qdel[4];
      q3_del2 = qdel[5];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
      q3_del1 = state[4] - p->r[2][0] * state[5];
      q3_del2 = state[4] - p->r[2][1] * state[5];
   }
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x0 = plant_l1*plant_l1;
   const double x1 = cos_q2*plant_l1;
   const double x2 = plant_d2*plant_m2;
   const double x3 = x1*x2;
   const double x4 = plant_l2*plant_m3;
   const double x5 = x1*x4;
   const double x6 = plant_d3*plant_l1*plant_m3;
   const double x7 = sin_q2_m_q3*x6;
   const double x8 = plant_d3*x4;
   const double x9 = sin_q3*x8;
   const double x10 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x11 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
   const double x12 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7);
   const double x13 = cos_q1_m_q2_p_q3*plant_d3;
   const double x14 = plant_g*plant_m3;
   const double x15 = x13*x14;
   const double x16 = plant_l1*sin_q1;
   const double x17 = plant_l2*sin_q1_m_q2;
   const double x18 = x13 + x17;
   const double x19 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x20 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x21 = plant_d3*sin_q1_m_q2_p_q3;
   const double x22 = cos_q1_m_q2*plant_l2 - x21;
   const double x23 = tau_load1 + x19*(x16 + x18) + x20*(cos_q1*plant_l1 + x22);
   const double x24 = plant_g*plant_m2;
   const double x25 = q2dot*q2dot;
   const double x26 = plant_l1*sin_q2;
   const double x27 = x25*x26;
   const double x28 = q3dot*q3dot;
   const double x29 = cos_q2_m_q3*x6;
   const double x30 = 2*q2dot;
   const double x31 = x29*x30;
   const double x32 = cos_q3*x8;
   const double x33 = q3dot*x32;
   const double x34 = plant_d2*sin_q1_m_q2*x24 - 2*q1dot*x33 + x14*x17 - x28*x32 + x30*x33;
   const double x35 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q3dot + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x25 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x28 + dist_on*x23 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - q1dot*x31 - q3dot*x31 - x14*x16 - x15 - x16*x24 - x2*x27 - x27*x4 - x34;
   const double x36 = x10 - x9;
   const double x37 = x36 + x7;
   const double x38 = -x11 - x3 - x5 - x7;
   const double x39 = 1.0/(x11 - x12*x38*x38);
   const double x40 = x12*x38;
   const double x41 = -x36 - x37*x40;
   const double x42 = tau_load3 + x13*x19 - x20*x21;
   const double x43 = dist_on*(tau_load2 - x18*x19 - x20*x22);
   const double x44 = x12*x35;
   const double x45 = q1dot*q1dot;
   const double x46 = x26*x45;
   const double x47 = x15 + x29*x45;
   const double x48 = -x2*x46 + x34 - x38*x44 - x4*x46 + x43 + x47;
   const double x49 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x42 - x25*x32 - x32*x45 - x37*x44 - x39*x41*x48 - x47)*1.0/(x10 - x12*x37*x37 - x39*x41*x41);
   const double x50 = -x39*x41*x49 + x39*x48;
   dx[0] = q1dot;
   dx[1] = x12*x35 - x12*x37*x49 - x40*x50;
   dx[2] = q2dot;
   dx[3] = x50;
   dx[4] = q3dot;
   dx[5] = x49;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = 0;
      out[3] = dist_on*x23;
      out[4] = x43;
      out[5] = dist_on*x42;
      out[6] = 0;
      out[7] = 0;
      out[8] = 0;
      out[9] = 0;
      out[10] = 0;
      out[11] = 0;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}

/* closed loop, with plant friction and actuator limit, the plant alone, tau = 0 (eq. 1)
 *   in[6]: q1, q1dot, q2, q2dot, q3, q3dot
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_passive_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   (void)trig;
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1], plant_I3 = p->plant.I[2];
   const double plant_g = p->plant.g;
   const double friction_eps = p->friction_eps;
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1], friction_b3 = p->friction_b[2];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double friction_fc3 = p->friction_fc[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double q1d = ref[0], q2d = ref[1], q3d = ref[2], q1d_dot = ref[3], q2d_dot = ref[4], q3d_dot = ref[5];
   double q1_del1, q1_del2, q2_del1, q2_del2, q3_del1, q3_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
      q3_del1 = qdel[4];
      q3_del2 = qdel[5];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
      q3_del1 = state[4] - p->r[2][0] * state[5];
      q3_del2 = state[4] - p->r[2][1] * state[5];
   }
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x0 = plant_l1*plant_l1;
   const double x1 = cos_q2*plant_l1;
   const double x2 = plant_d2*plant_m2;
   const double x3 = x1*x2;
   const double x4 = plant_l2*plant_m3;
   const double x5 = x1*x4;
   const double x6 = plant_d3*plant_l1*plant_m3;
   const double x7 = sin_q2_m_q3*x6;
   const double x8 = plant_d3*x4;
   const double x9 = sin_q3*x8;
   const double x10 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x11 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
   const double x12 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7);
   const double x13 = cos_q1_m_q2_p_q3*plant_d3;
   const double x14 = plant_g*plant_m3;
   const double x15 = x13*x14;
   const double x16 = plant_g*plant_m2;
   const double x17 = plant_d2*sin_q1_m_q2*x16;
   const double x18 = plant_l1*sin_q1;
   const double x19 = plant_l2*sin_q1_m_q2;
   const double x20 = x14*x19;
   const double x21 = q2dot*q2dot;
   const double x22 = plant_l1*sin_q2;
   const double x23 = x21*x22;
   const double x24 = cos_q2_m_q3*x6;
   const double x25 = 2*q2dot;
   const double x26 = x24*x25;
   const double x27 = cos_q3*x8;
   const double x28 = q3dot*x27;
   const double x29 = 2*q1dot*x28;
   const double x30 = x25*x28;
   const double x31 = q3dot*q3dot;
   const double x32 = x27*x31;
   const double x33 = 1.0/friction_eps;
   const double x34 = x13 + x19;
   const double x35 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x36 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x37 = plant_d3*sin_q1_m_q2_p_q3;
   const double x38 = cos_q1_m_q2*plant_l2 - x37;
   const double x39 = tau_load1 + x35*(x18 + x34) + x36*(cos_q1*plant_l1 + x38);
   const double x40 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q3dot + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x21 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x31 + dist_on*x39 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - q1dot*x26 - q3dot*x26 - x14*x18 - x15 - x16*x18 - x17 - x2*x23 - x20 - x23*x4 + x29 - x30 + x32 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x33)
   ));
   const double x41 = x10 - x9;
   const double x42 = x41 + x7;
   const double x43 = -x11 - x3 - x5 - x7;
   const double x44 = 1.0/(x11 - x12*x43*x43);
   const double x45 = x12*x43;
   const double x46 = -x41 - x42*x45;
   const double x47 = q1dot*q1dot;
   const double x48 = x24*x47;
   const double x49 = tau_load3 + x13*x35 - x36*x37;
   const double x50 = x12*x40;
   const double x51 = x22*x47;
   const double x52 = tau_load2 - x34*x35 - x36*x38;
   const double x53 = dist_on*x52 - friction_b2*q2dot + x15 + x17 - x2*x51 + x20 - x29 + x30 - x32 - x4*x51 - x43*x50 + x48 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x33)
   ));
   const double x54 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x49 - friction_b3*q3dot - x15 - x21*x27 - x27*x47 - x42*x50 - x44*x46*x53 - x48 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x33)
   )))*1.0/(x10 - x12*x42*x42 - x44*x46*x46);
   const double x55 = -x44*x46*x54 + x44*x53;
   dx[0] = q1dot;
   dx[1] = x12*x40 - x12*x42*x54 - x45*x55;
   dx[2] = q2dot;
   dx[3] = x55;
   dx[4] = q3dot;
   dx[5] = x54;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = 0;
      out[3] = dist_on*x39;
      out[4] = dist_on*x52;
      out[5] = dist_on*x49;
      out[6] = 0;
      out[7] = 0;
      out[8] = 0;
      out[9] = 0;
      out[10] = 0;
      out[11] = 0;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}

/* closed loop, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, u1, u2, u3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, du1, du2, du3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_driven_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   (void)trig;
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1], plant_I3 = p->plant.I[2];
   const double plant_g = p->plant.g;
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double u1 = state[6], u2 = state[7], u3 = state[8];
   const double q1d = ref[0], q2d = ref[1], q3d = ref[2], q1d_dot = ref[3], q2d_dot = ref[4], q3d_dot = ref[5];
   double q1_del1, q1_del2, q2_del1, q2_del2, q3_del1, q3_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
      q3_del1 = qdel[4];
      q3_del2 = qdel[5];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
      q3_del1 = state[4] - p->r[2][0] * state[5];
      q3_del2 = state[4] - p->r[2][1] * state[5];
   }
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x0 = plant_l1*plant_l1;
   const double x1 = cos_q2*plant_l1;
   const double x2 = plant_d2*plant_m2;
   const double x3 = x1*x2;
   const double x4 = plant_l2*plant_m3;
   const double x5 = x1*x4;
   const double x6 = plant_d3*plant_l1*plant_m3;
   const double x7 = sin_q2_m_q3*x6;
   const double x8 = plant_d3*x4;
   const double x9 = sin_q3*x8;
   const double x10 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x11 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
   const double x12 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7);
   const double x13 = cos_q1_m_q2_p_q3*plant_d3;
   const double x14 = plant_g*plant_m3;
   const double x15 = x13*x14;
   const double x16 = plant_l1*sin_q1;
   const double x17 = plant_l2*sin_q1_m_q2;
   const double x18 = x13 + x17;
   const double x19 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x20 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x21 = plant_d3*sin_q1_m_q2_p_q3;
   const double x22 = cos_q1_m_q2*plant_l2 - x21;
   const double x23 = tau_load1 + x19*(x16 + x18) + x20*(cos_q1*plant_l1 + x22);
   const double x24 = plant_g*plant_m2;
   const double x25 = q2dot*q2dot;
   const double x26 = plant_l1*sin_q2;
   const double x27 = x25*x26;
   const double x28 = q3dot*q3dot;
   const double x29 = cos_q2_m_q3*x6;
   const double x30 = 2*q2dot;
   const double x31 = x29*x30;
   const double x32 = cos_q3*x8;
   const double x33 = q3dot*x32;
   const double x34 = plant_d2*sin_q1_m_q2*x24 - 2*q1dot*x33 + x14*x17 - x28*x32 + x30*x33;
   const double x35 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q3dot + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x25 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x28 + dist_on*x23 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - q1dot*x31 - q3dot*x31 + u1 - x14*x16 - x15 - x16*x24 - x2*x27 - x27*x4 - x34;
   const double x36 = x10 - x9;
   const double x37 = x36 + x7;
   const double x38 = -x11 - x3 - x5 - x7;
   const double x39 = 1.0/(x11 - x12*x38*x38);
   const double x40 = x12*x38;
   const double x41 = -x36 - x37*x40;
   const double x42 = tau_load3 + x13*x19 - x20*x21;
   const double x43 = dist_on*(tau_load2 - x18*x19 - x20*x22);
   const double x44 = x12*x35;
   const double x45 = q1dot*q1dot;
   const double x46 = x26*x45;
   const double x47 = x15 + x29*x45;
   const double x48 = u2 - x2*x46 + x34 - x38*x44 - x4*x46 + x43 + x47;
   const double x49 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x42 + u3 - x25*x32 - x32*x45 - x37*x44 - x39*x41*x48 - x47)*1.0/(x10 - x12*x37*x37 - x39*x41*x41);
   const double x50 = -x39*x41*x49 + x39*x48;
   dx[0] = q1dot;
   dx[1] = x12*x35 - x12*x37*x49 - x40*x50;
   dx[2] = q2dot;
   dx[3] = x50;
   dx[4] = q3dot;
   dx[5] = x49;
   dx[6] = 0;
   dx[7] = 0;
   dx[8] = 0;
   if (out) {
      out[0] = u1;
      out[1] = u2;
      out[2] = u3;
      out[3] = dist_on*x23;
      out[4] = x43;
      out[5] = dist_on*x42;
      out[6] = 0;
      out[7] = 0;
      out[8] = 0;
      out[9] = 0;
      out[10] = 0;
      out[11] = 0;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}

/* closed loop, with plant friction and actuator limit, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, u1, u2, u3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, du1, du2, du3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_driven_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   (void)trig;
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1], plant_I3 = p->plant.I[2];
   const double plant_g = p->plant.g;
   const double friction_eps = p->friction_eps;
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1], friction_b3 = p->friction_b[2];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double friction_fc3 = p->friction_fc[2];
   const double tau_max1 = p->tau_max[0], tau_max2 = p->tau_max[1], tau_max3 = p->tau_max[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double u1 = state[6], u2 = state[7], u3 = state[8];
   const double q1d = ref[0], q2d = ref[1], q3d = ref[2], q1d_dot = ref[3], q2d_dot = ref[4], q3d_dot = ref[5];
   double q1_del1, q1_del2, q2_del1, q2_del2, q3_del1, q3_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
      q3_del1 = qdel[4];
      q3_del2 = qdel[5];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
      q3_del1 = state[4] - p->r[2][0] * state[5];
      q3_del2 = state[4] - p->r[2][1] * state[5];
   }
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x0 = plant_l1*plant_l1;
   const double x1 = cos_q2*plant_l1;
   const double x2 = plant_d2*plant_m2;
   const double x3 = x1*x2;
   const double x4 = plant_l2*plant_m3;
   const double x5 = x1*x4;
   const double x6 = plant_d3*plant_l1*plant_m3;
   const double x7 = sin_q2_m_q3*x6;
   const double x8 = plant_d3*x4;
   const double x9 = sin_q3*x8;
   const double x10 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x11 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
   const double x12 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7);
   const double x13 = cos_q1_m_q2_p_q3*plant_d3;
   const double x14 = plant_g*plant_m3;
   const double x15 = x13*x14;
   const double x16 = fmin(fmax(u1, -tau_max1), tau_max1);
   const double x17 = plant_l1*sin_q1;
   const double x18 = plant_l2*sin_q1_m_q2;
   const double x19 = x13 + x18;
   const double x20 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x21 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x22 = plant_d3*sin_q1_m_q2_p_q3;
   const double x23 = cos_q1_m_q2*plant_l2 - x22;
   const double x24 = tau_load1 + x20*(x17 + x19) + x21*(cos_q1*plant_l1 + x23);
   const double x25 = plant_g*plant_m2;
   const double x26 = q2dot*q2dot;
   const double x27 = plant_l1*sin_q2;
   const double x28 = x26*x27;
   const double x29 = q3dot*q3dot;
   const double x30 = cos_q2_m_q3*x6;
   const double x31 = 2*q2dot;
   const double x32 = x30*x31;
   const double x33 = 1.0/friction_eps;
   const double x34 = cos_q3*x8;
   const double x35 = q3dot*x34;
   const double x36 = plant_d2*sin_q1_m_q2*x25 - 2*q1dot*x35 + x14*x18 - x29*x34 + x31*x35;
   const double x37 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q3dot + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x26 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x29 + dist_on*x24 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - q1dot*x32 - q3dot*x32 - x14*x17 - x15 + x16 - x17*x25 - x2*x28 - x28*x4 - x36 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x33)
   ));
   const double x38 = x10 - x9;
   const double x39 = x38 + x7;
   const double x40 = -x11 - x3 - x5 - x7;
   const double x41 = 1.0/(x11 - x12*x40*x40);
   const double x42 = x12*x40;
   const double x43 = -x38 - x39*x42;
   const double x44 = fmin(fmax(u3, -tau_max3), tau_max3);
   const double x45 = tau_load3 + x13*x20 - x21*x22;
   const double x46 = dist_on*(tau_load2 - x19*x20 - x21*x23);
   const double x47 = x12*x37;
   const double x48 = q1dot*q1dot;
   const double x49 = x27*x48;
   const double x50 = fmin(fmax(u2, -tau_max2), tau_max2);
   const double x51 = x15 + x30*x48;
   const double x52 = -friction_b2*q2dot - x2*x49 + x36 - x4*x49 - x40*x47 + x46 + x50 + x51 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x33)
   ));
   const double x53 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x45 - friction_b3*q3dot - x26*x34 - x34*x48 - x39*x47 - x41*x43*x52 + x44 - x51 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x33)
   )))*1.0/(x10 - x12*x39*x39 - x41*x43*x43);
   const double x54 = -x41*x43*x53 + x41*x52;
   dx[0] = q1dot;
   dx[1] = x12*x37 - x12*x39*x53 - x42*x54;
   dx[2] = q2dot;
   dx[3] = x54;
   dx[4] = q3dot;
   dx[5] = x53;
   dx[6] = 0;
   dx[7] = 0;
   dx[8] = 0;
   if (out) {
      out[0] = x16;
      out[1] = x50;
      out[2] = x44;
      out[3] = dist_on*x24;
      out[4] = x46;
      out[5] = dist_on*x45;
      out[6] = 0;
      out[7] = 0;
      out[8] = 0;
      out[9] = 0;
      out[10] = 0;
      out[11] = 0;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}

/* closed loop, section 6.1: flatness law (18-19) without DO
 *   in[6]: q1, q1dot, q2, q2dot, q3, q3dot
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_nominal_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   (void)trig;
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1], plant_I3 = p->plant.I[2];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1], ctrl_m3 = p->ctrl.m[2];
   const double ctrl_l1 = p->ctrl.l[0], ctrl_l2 = p->ctrl.l[1];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1], ctrl_d3 = p->ctrl.d[2];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1], ctrl_I3 = p->ctrl.I[2];
   const double ctrl_g = p->ctrl.g;
   const double kp1 = p->kp[0], kp2 = p->kp[1], kp3 = p->kp[2];
   const double kd1 = p->kd[0], kd2 = p->kd[1], kd3 = p->kd[2];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double q1d = ref[0], q2d = ref[1], q3d = ref[2], q1d_dot = ref[3], q2d_dot = ref[4], q3d_dot = ref[5];
   const double q1d_ddot = ref[6], q2d_ddot = ref[7], q3d_ddot = ref[8];
   double q1_del1, q1_del2, q2_del1, q2_del2, q3_del1, q3_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
      q3_del1 = qdel[4];
      q3_del2 = qdel[5];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
      q3_del1 = state[4] - p->r[2][0] * state[5];
      q3_del2 = state[4] - p->r[2][1] * state[5];
   }
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x0 = plant_l1*plant_l1;
   const double x1 = cos_q2*plant_l1;
   const double x2 = plant_d2*plant_m2;
   const double x3 = x1*x2;
   const double x4 = plant_l2*plant_m3;
   const double x5 = x1*x4;
   const double x6 = plant_d3*plant_l1*plant_m3;
   const double x7 = sin_q2_m_q3*x6;
   const double x8 = plant_d3*x4;
   const double x9 = sin_q3*x8;
   const double x10 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x11 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
   const double x12 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7);
   const double x13 = cos_q1_m_q2_p_q3*plant_d3;
   const double x14 = plant_g*plant_m3;
   const double x15 = x13*x14;
   const double x16 = -x15;
   const double x17 = plant_l1*sin_q1;
   const double x18 = plant_l2*sin_q1_m_q2;
   const double x19 = x13 + x18;
   const double x20 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x21 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x22 = plant_d3*sin_q1_m_q2_p_q3;
   const double x23 = cos_q1_m_q2*plant_l2 - x22;
   const double x24 = dist_on*(tau_load1 + x20*(x17 + x19) + x21*(cos_q1*plant_l1 + x23));
   const double x25 = plant_g*plant_m2;
   const double x26 = plant_d2*sin_q1_m_q2*x25;
   const double x27 = x14*x18;
   const double x28 = q2dot*q2dot;
   const double x29 = cos_q2_m_q3*x6;
   const double x30 = q3dot*q3dot;
   const double x31 = cos_q3*x30;
   const double x32 = x31*x8;
   const double x33 = sin_q2*x28;
   const double x34 = plant_l1*x33;
   const double x35 = 2*q1dot;
   const double x36 = q2dot*x29;
   const double x37 = 2*q3dot;
   const double x38 = cos_q3*x8;
   const double x39 = q2dot*x37;
   const double x40 = x38*x39;
   const double x41 = q3dot*x35;
   const double x42 = x38*x41;
   const double x43 = q2dot*x35;
   const double x44 = sin_q2*x43;
   const double x45 = plant_l1*x44;
   const double x46 = ctrl_d3*ctrl_m3;
   const double x47 = cos_q1_m_q2_p_q3*ctrl_g*x46;
   const double x48 = ctrl_g*sin_q1;
   const double x49 = ctrl_d2*ctrl_m2;
   const double x50 = ctrl_g*sin_q1_m_q2;
   const double x51 = x49*x50;
   const double x52 = ctrl_l1*x48;
   const double x53 = ctrl_l2*ctrl_m3;
   const double x54 = x50*x53;
   const double x55 = ctrl_l1*x33;
   const double x56 = ctrl_l1*x46;
   const double x57 = cos_q2_m_q3*x56;
   const double x58 = ctrl_d3*x53;
   const double x59 = cos_q3*x58;
   const double x60 = x41*x59;
   const double x61 = x39*x59;
   const double x62 = ctrl_l1*x44;
   const double x63 = x31*x58;
   const double x64 = -kd3*(-q3d_dot + q3dot) - kp3*(q3 - q3d) + q3d_ddot;
   const double x65 = sin_q2_m_q3*x56;
   const double x66 = sin_q3*x58;
   const double x67 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
   const double x68 = -x66 + x67;
   const double x69 = x65 + x68;
   const double x70 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
   const double x71 = cos_q2*ctrl_l1;
   const double x72 = x49*x71;
   const double x73 = x53*x71;
   const double x74 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x66 + x67;
   const double x75 = -x65 - x72 - x73 - x74;
   const double x76 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
   const double x77 = ctrl_l1*ctrl_l1;
   const double x78 = ctrl_d1*ctrl_m1*x48 + ctrl_m2*x52 + ctrl_m3*x52 - x28*x57 - x30*x57 + x39*x57 - x41*x57 + x43*x57 + x47 + x49*x55 - x49*x62 + x51 + x53*x55 - x53*x62 + x54 - x60 + x61 - x63 + x64*x69 + x70*x75 + x76*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x77 + ctrl_m3*x77 + 2*x65 + 2*x72 + 2*x73 + x74);
   const double x79 = -plant_d1*plant_g*plant_m1*sin_q1 - x14*x17 + x16 - x17*x25 - x2*x34 + x2*x45 + x24 - x26 - x27 + x28*x29 + x29*x30 + x29*x41 + x32 - x34*x4 - x35*x36 - x36*x37 + x4*x45 - x40 + x42 + x78;
   const double x80 = x10 - x9;
   const double x81 = x7 + x80;
   const double x82 = -x11 - x3 - x5 - x7;
   const double x83 = 1.0/(x11 - x12*x82*x82);
   const double x84 = x12*x82;
   const double x85 = -x80 - x81*x84;
   const double x86 = dist_on*(tau_load3 + x13*x20 - x21*x22);
   const double x87 = dist_on*(tau_load2 - x19*x20 - x21*x23);
   const double x88 = x12*x79;
   const double x89 = q1dot*q1dot;
   const double x90 = x29*x89;
   const double x91 = sin_q2*x89;
   const double x92 = plant_l1*x91;
   const double x93 = ctrl_l1*x91;
   const double x94 = x57*x89;
   const double x95 = -x68;
   const double x96 = -x47 + x49*x93 - x51 + x53*x93 - x54 + x60 - x61 + x63 + x64*x95 + x70*x74 + x75*x76 - x94;
   const double x97 = x15 - x2*x92 + x26 + x27 - x32 - x4*x92 + x40 - x42 - x82*x88 + x87 + x90 + x96;
   const double x98 = x28*x59 - x43*x59 + x47 + x59*x89 + x64*x67 + x69*x76 + x70*x95 + x94;
   const double x99 = (x16 - x28*x38 + x38*x43 - x38*x89 - x81*x88 - x83*x85*x97 + x86 - x90 + x98)*1.0/(x10 - x12*x81*x81 - x83*x85*x85);
   const double x100 = -x83*x85*x99 + x83*x97;
   dx[0] = q1dot;
   dx[1] = -x100*x84 + x12*x79 - x12*x81*x99;
   dx[2] = q2dot;
   dx[3] = x100;
   dx[4] = q3dot;
   dx[5] = x99;
   if (out) {
      out[0] = x78;
      out[1] = x96;
      out[2] = x98;
      out[3] = x24;
      out[4] = x87;
      out[5] = x86;
      out[6] = 0;
      out[7] = 0;
      out[8] = 0;
      out[9] = 0;
      out[10] = 0;
      out[11] = 0;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.1: flatness law (18-19) without DO
 *   in[6]: q1, q1dot, q2, q2dot, q3, q3dot
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_nominal_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   (void)trig;
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1], plant_I3 = p->plant.I[2];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1], ctrl_m3 = p->ctrl.m[2];
   const double ctrl_l1 = p->ctrl.l[0], ctrl_l2 = p->ctrl.l[1];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1], ctrl_d3 = p->ctrl.d[2];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1], ctrl_I3 = p->ctrl.I[2];
   const double ctrl_g = p->ctrl.g;
   const double friction_eps = p->friction_eps;
   const double kp1 = p->kp[0], kp2 = p->kp[1], kp3 = p->kp[2];
   const double kd1 = p->kd[0], kd2 = p->kd[1], kd3 = p->kd[2];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1], friction_b3 = p->friction_b[2];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double friction_fc3 = p->friction_fc[2];
   const double tau_max1 = p->tau_max[0], tau_max2 = p->tau_max[1], tau_max3 = p->tau_max[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double q1d = ref[0], q2d = ref[1], q3d = ref[2], q1d_dot = ref[3], q2d_dot = ref[4], q3d_dot = ref[5];
   const double q1d_ddot = ref[6], q2d_ddot = ref[7], q3d_ddot = ref[8];
   double q1_del1, q1_del2, q2_del1, q2_del2, q3_del1, q3_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
      q3_del1 = qdel[4];
      q3_del2 = qdel[5];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
      q3_del1 = state[4] - p->r[2][0] * state[5];
      q3_del2 = state[4] - p->r[2][1] * state[5];
   }
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x0 = plant_l1*plant_l1;
   const double x1 = cos_q2*plant_l1;
   const double x2 = plant_d2*plant_m2;
   const double x3 = x1*x2;
   const double x4 = plant_l2*plant_m3;
   const double x5 = x1*x4;
   const double x6 = plant_d3*plant_l1*plant_m3;
   const double x7 = sin_q2_m_q3*x6;
   const double x8 = plant_d3*x4;
   const double x9 = sin_q3*x8;
   const double x10 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x11 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
   const double x12 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7);
   const double x13 = cos_q1_m_q2_p_q3*plant_d3;
   const double x14 = plant_g*plant_m3;
   const double x15 = x13*x14;
   const double x16 = ctrl_d3*ctrl_m3;
   const double x17 = cos_q1_m_q2_p_q3*ctrl_g*x16;
   const double x18 = ctrl_g*sin_q1;
   const double x19 = ctrl_d2*ctrl_m2;
   const double x20 = ctrl_g*sin_q1_m_q2;
   const double x21 = x19*x20;
   const double x22 = ctrl_l1*x18;
   const double x23 = ctrl_l2*ctrl_m3;
   const double x24 = x20*x23;
   const double x25 = q2dot*q2dot;
   const double x26 = sin_q2*x25;
   const double x27 = ctrl_l1*x26;
   const double x28 = ctrl_l1*x16;
   const double x29 = cos_q2_m_q3*x28;
   const double x30 = 2*q2dot;
   const double x31 = q1dot*x30;
   const double x32 = 2*q1dot;
   const double x33 = q3dot*x32;
   const double x34 = q3dot*x30;
   const double x35 = ctrl_d3*x23;
   const double x36 = cos_q3*x35;
   const double x37 = x33*x36;
   const double x38 = x34*x36;
   const double x39 = ctrl_l1*sin_q2*x31;
   const double x40 = q3dot*q3dot;
   const double x41 = cos_q3*x40;
   const double x42 = x35*x41;
   const double x43 = -kd3*(-q3d_dot + q3dot) - kp3*(q3 - q3d) + q3d_ddot;
   const double x44 = sin_q2_m_q3*x28;
   const double x45 = sin_q3*x35;
   const double x46 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
   const double x47 = -x45 + x46;
   const double x48 = x44 + x47;
   const double x49 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
   const double x50 = cos_q2*ctrl_l1;
   const double x51 = x19*x50;
   const double x52 = x23*x50;
   const double x53 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x45 + x46;
   const double x54 = -x44 - x51 - x52 - x53;
   const double x55 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
   const double x56 = ctrl_l1*ctrl_l1;
   const double x57 = fmin(fmax(ctrl_d1*ctrl_m1*x18 + ctrl_m2*x22 + ctrl_m3*x22 + x17 + x19*x27 - x19*x39 + x21 + x23*x27 - x23*x39 + x24 - x25*x29 + x29*x31 - x29*x33 + x29*x34 - x29*x40 - x37 + x38 - x42 + x43*x48 + x49*x54 + x55*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x56 + ctrl_m3*x56 + 2*x44 + 2*x51 + 2*x52 + x53), -tau_max1), tau_max1);
   const double x58 = plant_l1*sin_q1;
   const double x59 = plant_l2*sin_q1_m_q2;
   const double x60 = x13 + x59;
   const double x61 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x62 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x63 = plant_d3*sin_q1_m_q2_p_q3;
   const double x64 = cos_q1_m_q2*plant_l2 - x63;
   const double x65 = tau_load1 + x61*(x58 + x60) + x62*(cos_q1*plant_l1 + x64);
   const double x66 = plant_g*plant_m2;
   const double x67 = plant_l1*x26;
   const double x68 = cos_q2_m_q3*x6;
   const double x69 = x30*x68;
   const double x70 = 1.0/friction_eps;
   const double x71 = cos_q3*x8;
   const double x72 = q3dot*x71;
   const double x73 = plant_d2*sin_q1_m_q2*x66 + x14*x59 + x30*x72 - x32*x72 - x41*x8;
   const double x74 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q3dot + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x25 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x40 + dist_on*x65 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - q1dot*x69 - q3dot*x69 - x14*x58 - x15 - x2*x67 - x4*x67 + x57 - x58*x66 - x73 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x70)
   ));
   const double x75 = x10 - x9;
   const double x76 = x7 + x75;
   const double x77 = -x11 - x3 - x5 - x7;
   const double x78 = 1.0/(x11 - x12*x77*x77);
   const double x79 = x12*x77;
   const double x80 = -x75 - x76*x79;
   const double x81 = q1dot*q1dot;
   const double x82 = x29*x81;
   const double x83 = -x47;
   const double x84 = fmin(fmax(x17 + x25*x36 - x31*x36 + x36*x81 + x43*x46 + x48*x55 + x49*x83 + x82, -tau_max3), tau_max3);
   const double x85 = tau_load3 + x13*x61 - x62*x63;
   const double x86 = dist_on*(tau_load2 - x60*x61 - x62*x64);
   const double x87 = x12*x74;
   const double x88 = sin_q2*x81;
   const double x89 = plant_l1*x88;
   const double x90 = ctrl_l1*x88;
   const double x91 = fmin(fmax(-x17 + x19*x90 - x21 + x23*x90 - x24 + x37 - x38 + x42 + x43*x83 + x49*x53 + x54*x55 - x82, -tau_max2), tau_max2);
   const double x92 = x15 + x68*x81;
   const double x93 = -friction_b2*q2dot - x2*x89 - x4*x89 + x73 - x77*x87 + x86 + x91 + x92 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x70)
   ));
   const double x94 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x85 - friction_b3*q3dot - x25*x71 - x71*x81 - x76*x87 - x78*x80*x93 + x84 - x92 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x70)
   )))*1.0/(x10 - x12*x76*x76 - x78*x80*x80);
   const double x95 = -x78*x80*x94 + x78*x93;
   dx[0] = q1dot;
   dx[1] = x12*x74 - x12*x76*x94 - x79*x95;
   dx[2] = q2dot;
   dx[3] = x95;
   dx[4] = q3dot;
   dx[5] = x94;
   if (out) {
      out[0] = x57;
      out[1] = x91;
      out[2] = x84;
      out[3] = dist_on*x65;
      out[4] = x86;
      out[5] = dist_on*x85;
      out[6] = 0;
      out[7] = 0;
      out[8] = 0;
      out[9] = 0;
      out[10] = 0;
      out[11] = 0;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}

/* closed loop, section 6.2: flatness law with DO (12), full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, z1, z2, z3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dz1, dz2, dz3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_do_full_state_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   (void)trig;
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1], plant_I3 = p->plant.I[2];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1], ctrl_m3 = p->ctrl.m[2];
   const double ctrl_l1 = p->ctrl.l[0], ctrl_l2 = p->ctrl.l[1];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1], ctrl_d3 = p->ctrl.d[2];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1], ctrl_I3 = p->ctrl.I[2];
   const double ctrl_g = p->ctrl.g;
   const double kp1 = p->kp[0], kp2 = p->kp[1], kp3 = p->kp[2];
   const double kd1 = p->kd[0], kd2 = p->kd[1], kd3 = p->kd[2];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1], alpha3 = p->alpha[2];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double z1 = state[6], z2 = state[7], z3 = state[8];
   const double q1d = ref[0], q2d = ref[1], q3d = ref[2], q1d_dot = ref[3], q2d_dot = ref[4], q3d_dot = ref[5];
   const double q1d_ddot = ref[6], q2d_ddot = ref[7], q3d_ddot = ref[8];
   double q1_del1, q1_del2, q2_del1, q2_del2, q3_del1, q3_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
      q3_del1 = qdel[4];
      q3_del2 = qdel[5];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
      q3_del1 = state[4] - p->r[2][0] * state[5];
      q3_del2 = state[4] - p->r[2][1] * state[5];
   }
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x0 = plant_l1*plant_l1;
   const double x1 = cos_q2*plant_l1;
   const double x2 = plant_d2*plant_m2;
   const double x3 = x1*x2;
   const double x4 = plant_l2*plant_m3;
   const double x5 = x1*x4;
   const double x6 = plant_d3*plant_l1*plant_m3;
   const double x7 = sin_q2_m_q3*x6;
   const double x8 = plant_d3*x4;
   const double x9 = sin_q3*x8;
   const double x10 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x11 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
   const double x12 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7);
   const double x13 = cos_q1_m_q2_p_q3*plant_d3;
   const double x14 = plant_g*plant_m3;
   const double x15 = x13*x14;
   const double x16 = -x15;
   const double x17 = plant_l1*sin_q1;
   const double x18 = plant_l2*sin_q1_m_q2;
   const double x19 = x13 + x18;
   const double x20 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x21 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x22 = plant_d3*sin_q1_m_q2_p_q3;
   const double x23 = cos_q1_m_q2*plant_l2 - x22;
   const double x24 = dist_on*(tau_load1 + x20*(x17 + x19) + x21*(cos_q1*plant_l1 + x23));
   const double x25 = plant_g*plant_m2;
   const double x26 = plant_d2*sin_q1_m_q2*x25;
   const double x27 = x14*x18;
   const double x28 = q2dot*q2dot;
   const double x29 = cos_q2_m_q3*x6;
   const double x30 = q3dot*q3dot;
   const double x31 = cos_q3*x30;
   const double x32 = x31*x8;
   const double x33 = sin_q2*x28;
   const double x34 = plant_l1*x33;
   const double x35 = 2*q1dot;
   const double x36 = q2dot*x29;
   const double x37 = 2*q3dot;
   const double x38 = cos_q3*x8;
   const double x39 = q2dot*x37;
   const double x40 = x38*x39;
   const double x41 = q3dot*x35;
   const double x42 = x38*x41;
   const double x43 = q2dot*x35;
   const double x44 = sin_q2*x43;
   const double x45 = plant_l1*x44;
   const double x46 = ctrl_d3*ctrl_m3;
   const double x47 = cos_q1_m_q2_p_q3*ctrl_g*x46;
   const double x48 = ctrl_g*sin_q1;
   const double x49 = ctrl_d2*ctrl_m2;
   const double x50 = ctrl_g*sin_q1_m_q2;
   const double x51 = x49*x50;
   const double x52 = ctrl_l1*x48;
   const double x53 = ctrl_l2*ctrl_m3;
   const double x54 = x50*x53;
   const double x55 = ctrl_l1*x33;
   const double x56 = ctrl_l1*x46;
   const double x57 = cos_q2_m_q3*x56;
   const double x58 = ctrl_l2*x46;
   const double x59 = cos_q3*x58;
   const double x60 = x41*x59;
   const double x61 = x39*x59;
   const double x62 = ctrl_l1*x44;
   const double x63 = x31*x58;
   const double x64 = sin_q2_m_q3*x56;
   const double x65 = sin_q3*x58;
   const double x66 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
   const double x67 = -x65 + x66;
   const double x68 = x64 + x67;
   const double x69 = alpha3*q3dot + z3;
   const double x70 = -q3d_ddot + x69;
   const double x71 = -kd3*(-q3d_dot + q3dot) - kp3*(q3 - q3d) - x70;
   const double x72 = alpha2*q2dot + z2;
   const double x73 = -q2d_ddot + x72;
   const double x74 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) - x73;
   const double x75 = cos_q2*ctrl_l1;
   const double x76 = x49*x75;
   const double x77 = x53*x75;
   const double x78 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x65 + x66;
   const double x79 = -x64 - x76 - x77 - x78;
   const double x80 = alpha1*q1dot + z1;
   const double x81 = -q1d_ddot + x80;
   const double x82 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) - x81;
   const double x83 = ctrl_l1*ctrl_l1;
   const double x84 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x83 + ctrl_m3*x83 + 2*x64 + 2*x76 + 2*x77 + x78;
   const double x85 = ctrl_d1*ctrl_m1*x48 + ctrl_m2*x52 + ctrl_m3*x52 - x28*x57 - x30*x57 + x39*x57 - x41*x57 + x43*x57 + x47 + x49*x55 - x49*x62 + x51 + x53*x55 - x53*x62 + x54 - x60 + x61 - x63 + x68*x71 + x74*x79 + x82*x84;
   const double x86 = -plant_d1*plant_g*plant_m1*sin_q1 - x14*x17 + x16 - x17*x25 - x2*x34 + x2*x45 + x24 - x26 - x27 + x28*x29 + x29*x30 + x29*x41 + x32 - x34*x4 - x35*x36 - x36*x37 + x4*x45 - x40 + x42 + x85;
   const double x87 = x10 - x9;
   const double x88 = x7 + x87;
   const double x89 = -x11 - x3 - x5 - x7;
   const double x90 = 1.0/(x11 - x12*x89*x89);
   const double x91 = x12*x89;
   const double x92 = -x87 - x88*x91;
   const double x93 = dist_on*(tau_load3 + x13*x20 - x21*x22);
   const double x94 = dist_on*(tau_load2 - x19*x20 - x21*x23);
   const double x95 = x12*x86;
   const double x96 = q1dot*q1dot;
   const double x97 = x29*x96;
   const double x98 = sin_q2*x96;
   const double x99 = plant_l1*x98;
   const double x100 = ctrl_l1*x98;
   const double x101 = x57*x96;
   const double x102 = -x67;
   const double x103 = x100*x49 + x100*x53 - x101 + x102*x71 - x47 - x51 - x54 + x60 - x61 + x63 + x74*x78 + x79*x82;
   const double x104 = x103 + x15 - x2*x99 + x26 + x27 - x32 - x4*x99 + x40 - x42 - x89*x95 + x94 + x97;
   const double x105 = x101 + x102*x74 + x28*x59 - x43*x59 + x47 + x59*x96 + x66*x71 + x68*x82;
   const double x106 = (-x104*x90*x92 + x105 + x16 - x28*x38 + x38*x43 - x38*x96 - x88*x95 + x93 - x97)*1.0/(x10 - x12*x88*x88 - x90*x92*x92);
   const double x107 = x104*x90 - x106*x90*x92;
   dx[0] = q1dot;
   dx[1] = -x106*x12*x88 - x107*x91 + x12*x86;
   dx[2] = q2dot;
   dx[3] = x107;
   dx[4] = q3dot;
   dx[5] = x106;
   dx[6] = -alpha1*x80 - alpha1*(kd1*q1d_dot - kd1*q1dot - kp1*q1 + kp1*q1d - x81);
   dx[7] = -alpha2*x72 - alpha2*(kd2*q2d_dot - kd2*q2dot - kp2*q2 + kp2*q2d - x73);
   dx[8] = -alpha3*x69 - alpha3*(kd3*q3d_dot - kd3*q3dot - kp3*q3 + kp3*q3d - x70);
   if (out) {
      out[0] = x85;
      out[1] = x103;
      out[2] = x105;
      out[3] = x24;
      out[4] = x94;
      out[5] = x93;
      out[6] = x80;
      out[7] = x72;
      out[8] = x69;
      out[9] = x68*x69 + x72*x79 + x80*x84;
      out[10] = x102*x69 + x72*x78 + x79*x80;
      out[11] = x102*x72 + x66*x69 + x68*x80;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, z1, z2, z3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dz1, dz2, dz3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_do_full_state_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   (void)trig;
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1], plant_I3 = p->plant.I[2];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1], ctrl_m3 = p->ctrl.m[2];
   const double ctrl_l1 = p->ctrl.l[0], ctrl_l2 = p->ctrl.l[1];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1], ctrl_d3 = p->ctrl.d[2];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1], ctrl_I3 = p->ctrl.I[2];
   const double ctrl_g = p->ctrl.g;
   const double friction_eps = p->friction_eps;
   const double kp1 = p->kp[0], kp2 = p->kp[1], kp3 = p->kp[2];
   const double kd1 = p->kd[0], kd2 = p->kd[1], kd3 = p->kd[2];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1], alpha3 = p->alpha[2];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1], friction_b3 = p->friction_b[2];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double friction_fc3 = p->friction_fc[2];
   const double tau_max1 = p->tau_max[0], tau_max2 = p->tau_max[1], tau_max3 = p->tau_max[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double z1 = state[6], z2 = state[7], z3 = state[8];
   const double q1d = ref[0], q2d = ref[1], q3d = ref[2], q1d_dot = ref[3], q2d_dot = ref[4], q3d_dot = ref[5];
   const double q1d_ddot = ref[6], q2d_ddot = ref[7], q3d_ddot = ref[8];
   double q1_del1, q1_del2, q2_del1, q2_del2, q3_del1, q3_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
      q3_del1 = qdel[4];
      q3_del2 = qdel[5];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
      q3_del1 = state[4] - p->r[2][0] * state[5];
      q3_del2 = state[4] - p->r[2][1] * state[5];
   }
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x0 = plant_l1*plant_l1;
   const double x1 = cos_q2*plant_l1;
   const double x2 = plant_d2*plant_m2;
   const double x3 = x1*x2;
   const double x4 = plant_l2*plant_m3;
   const double x5 = x1*x4;
   const double x6 = plant_d3*plant_l1*plant_m3;
   const double x7 = sin_q2_m_q3*x6;
   const double x8 = plant_d3*x4;
   const double x9 = sin_q3*x8;
   const double x10 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x11 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
   const double x12 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7);
   const double x13 = cos_q1_m_q2_p_q3*plant_d3;
   const double x14 = plant_g*plant_m3;
   const double x15 = x13*x14;
   const double x16 = ctrl_d3*ctrl_m3;
   const double x17 = ctrl_l1*x16;
   const double x18 = sin_q2_m_q3*x17;
   const double x19 = ctrl_l2*x16;
   const double x20 = sin_q3*x19;
   const double x21 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
   const double x22 = -x20 + x21;
   const double x23 = x18 + x22;
   const double x24 = alpha3*q3dot + z3;
   const double x25 = -kd3*(-q3d_dot + q3dot) - kp3*(q3 - q3d) + q3d_ddot - x24;
   const double x26 = alpha1*q1dot + z1;
   const double x27 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot - x26;
   const double x28 = ctrl_l1*ctrl_l1;
   const double x29 = cos_q2*ctrl_l1;
   const double x30 = ctrl_d2*ctrl_m2;
   const double x31 = x29*x30;
   const double x32 = ctrl_l2*ctrl_m3;
   const double x33 = x29*x32;
   const double x34 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x20 + x21;
   const double x35 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x28 + ctrl_m3*x28 + 2*x18 + 2*x31 + 2*x33 + x34;
   const double x36 = alpha2*q2dot + z2;
   const double x37 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot - x36;
   const double x38 = -x18 - x31 - x33 - x34;
   const double x39 = cos_q1_m_q2_p_q3*ctrl_g*x16;
   const double x40 = ctrl_g*sin_q1;
   const double x41 = ctrl_l1*x40;
   const double x42 = q2dot*q2dot;
   const double x43 = sin_q2*x42;
   const double x44 = ctrl_l1*x43;
   const double x45 = cos_q2_m_q3*x17;
   const double x46 = q3dot*q3dot;
   const double x47 = 2*q1dot;
   const double x48 = q3dot*x47;
   const double x49 = 2*q2dot;
   const double x50 = q1dot*x49;
   const double x51 = ctrl_l1*sin_q2*x50;
   const double x52 = q3dot*x49;
   const double x53 = ctrl_g*sin_q1_m_q2;
   const double x54 = x30*x53;
   const double x55 = x32*x53;
   const double x56 = cos_q3*x46;
   const double x57 = x19*x56;
   const double x58 = cos_q3*x19;
   const double x59 = x48*x58;
   const double x60 = x52*x58;
   const double x61 = x54 + x55 - x57 - x59 + x60;
   const double x62 = ctrl_d1*ctrl_m1*x40 + ctrl_m2*x41 + ctrl_m3*x41 + x30*x44 - x30*x51 + x32*x44 - x32*x51 + x39 - x42*x45 - x45*x46 - x45*x48 + x45*x50 + x45*x52 + x61;
   const double x63 = fmin(fmax(x23*x25 + x27*x35 + x37*x38 + x62, -tau_max1), tau_max1);
   const double x64 = -x63;
   const double x65 = plant_l1*sin_q1;
   const double x66 = plant_l2*sin_q1_m_q2;
   const double x67 = x13 + x66;
   const double x68 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x69 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x70 = plant_d3*sin_q1_m_q2_p_q3;
   const double x71 = cos_q1_m_q2*plant_l2 - x70;
   const double x72 = tau_load1 + x68*(x65 + x67) + x69*(cos_q1*plant_l1 + x71);
   const double x73 = plant_g*plant_m2;
   const double x74 = plant_l1*x43;
   const double x75 = cos_q2_m_q3*x6;
   const double x76 = x49*x75;
   const double x77 = 1.0/friction_eps;
   const double x78 = cos_q3*x8;
   const double x79 = q3dot*x78;
   const double x80 = plant_d2*sin_q1_m_q2*x73 + x14*x66 - x47*x79 + x49*x79 - x56*x8;
   const double x81 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q3dot + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x42 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x46 + dist_on*x72 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - q1dot*x76 - q3dot*x76 - x14*x65 - x15 - x2*x74 - x4*x74 - x64 - x65*x73 - x80 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x77)
   ));
   const double x82 = x10 - x9;
   const double x83 = x7 + x82;
   const double x84 = -x11 - x3 - x5 - x7;
   const double x85 = 1.0/(x11 - x12*x84*x84);
   const double x86 = x12*x84;
   const double x87 = -x82 - x83*x86;
   const double x88 = -x22;
   const double x89 = q1dot*q1dot;
   const double x90 = x45*x89;
   const double x91 = x39 + x90;
   const double x92 = x42*x58 - x50*x58 + x58*x89 + x91;
   const double x93 = fmin(fmax(x21*x25 + x23*x27 + x37*x88 + x92, -tau_max3), tau_max3);
   const double x94 = -x93;
   const double x95 = tau_load3 + x13*x68 - x69*x70;
   const double x96 = sin_q2*x89;
   const double x97 = ctrl_l1*x96;
   const double x98 = x30*x97;
   const double x99 = x32*x97;
   const double x100 = fmin(fmax(x25*x88 + x27*x38 + x34*x37 - x39 - x54 - x55 + x57 + x59 - x60 - x90 + x98 + x99, -tau_max2), tau_max2);
   const double x101 = dist_on*(tau_load2 - x67*x68 - x69*x71);
   const double x102 = x12*x81;
   const double x103 = plant_l1*x96;
   const double x104 = x15 + x75*x89;
   const double x105 = -friction_b2*q2dot + x100 + x101 - x102*x84 - x103*x2 - x103*x4 + x104 + x80 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x77)
   ));
   const double x106 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x95 - friction_b3*q3dot - x102*x83 - x104 - x105*x85*x87 - x42*x78 - x78*x89 - x94 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x77)
   )))*1.0/(x10 - x12*x83*x83 - x85*x87*x87);
   const double x107 = x105*x85 - x106*x85*x87;
   const double x108 = x23*x23;
   const double x109 = x38*x38;
   const double x110 = x88*x88;
   const double x111 = 1.0/(-x108*x34 - x109*x21 - x110*x35 + x21*x34*x35 + 2*x23*x38*x88);
   const double x112 = -x23*x34 + x38*x88;
   const double x113 = -x92 - x94;
   const double x114 = -x21*x38 + x23*x88;
   const double x115 = x100 + x61 + x91 - x98 - x99;
   const double x116 = -x62 - x64;
   const double x117 = x23*x38 - x35*x88;
   dx[0] = q1dot;
   dx[1] = -x106*x12*x83 - x107*x86 + x12*x81;
   dx[2] = q2dot;
   dx[3] = x107;
   dx[4] = q3dot;
   dx[5] = x106;
   dx[6] = -alpha1*x111*(x112*x113 + x114*x115 + x116*(-x110 + x21*x34)) - alpha1*x26;
   dx[7] = -alpha2*x111*(x113*x117 + x114*x116 + x115*(-x108 + x21*x35)) - alpha2*x36;
   dx[8] = -alpha3*x111*(x112*x116 + x113*(-x109 + x34*x35) + x115*x117) - alpha3*x24;
   if (out) {
      out[0] = x63;
      out[1] = x100;
      out[2] = x93;
      out[3] = dist_on*x72;
      out[4] = x101;
      out[5] = dist_on*x95;
      out[6] = x26;
      out[7] = x36;
      out[8] = x24;
      out[9] = x23*x24 + x26*x35 + x36*x38;
      out[10] = x24*x88 + x26*x38 + x34*x36;
      out[11] = x21*x24 + x23*x26 + x36*x88;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}

/* closed loop, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, z1, z2, z3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dz1, dz2, dz3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_hgo_do_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   (void)trig;
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1], plant_I3 = p->plant.I[2];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1], ctrl_m3 = p->ctrl.m[2];
   const double ctrl_l1 = p->ctrl.l[0], ctrl_l2 = p->ctrl.l[1];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1], ctrl_d3 = p->ctrl.d[2];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1], ctrl_I3 = p->ctrl.I[2];
   const double ctrl_g = p->ctrl.g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   const double kp1 = p->kp[0], kp2 = p->kp[1], kp3 = p->kp[2];
   const double kd1 = p->kd[0], kd2 = p->kd[1], kd3 = p->kd[2];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1], alpha3 = p->alpha[2];
   const double theta1 = p->theta[0], theta2 = p->theta[1], theta3 = p->theta[2];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double qhat1 = state[6], what1 = state[7], qhat2 = state[8], what2 = state[9], qhat3 = state[10];
   const double what3 = state[11], z1 = state[12], z2 = state[13], z3 = state[14];
   const double q1d = ref[0], q2d = ref[1], q3d = ref[2], q1d_dot = ref[3], q2d_dot = ref[4], q3d_dot = ref[5];
   const double q1d_ddot = ref[6], q2d_ddot = ref[7], q3d_ddot = ref[8];
   double q1_del1, q1_del2, q2_del1, q2_del2, q3_del1, q3_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
      q3_del1 = qdel[4];
      q3_del2 = qdel[5];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
      q3_del1 = state[4] - p->r[2][0] * state[5];
      q3_del2 = state[4] - p->r[2][1] * state[5];
   }
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double sin_qhat1 = sin(qhat1);
   const double cos_qhat1 = cos(qhat1);
   const double sin_qhat2 = sin(qhat2);
   const double cos_qhat2 = cos(qhat2);
   const double sin_qhat3 = sin(qhat3);
   const double cos_qhat3 = cos(qhat3);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const double x0 = plant_l1*plant_l1;
   const double x1 = cos_q2*plant_l1;
   const double x2 = plant_d2*plant_m2;
   const double x3 = x1*x2;
   const double x4 = plant_l2*plant_m3;
   const double x5 = x1*x4;
   const double x6 = plant_d3*plant_l1*plant_m3;
   const double x7 = sin_q2_m_q3*x6;
   const double x8 = plant_d3*x4;
   const double x9 = sin_q3*x8;
   const double x10 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x11 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
   const double x12 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7);
   const double x13 = cos_q1_m_q2_p_q3*plant_d3;
   const double x14 = plant_g*plant_m3;
   const double x15 = x13*x14;
   const double x16 = -x15;
   const double x17 = plant_l1*sin_q1;
   const double x18 = plant_l2*sin_q1_m_q2;
   const double x19 = x13 + x18;
   const double x20 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x21 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x22 = plant_d3*sin_q1_m_q2_p_q3;
   const double x23 = cos_q1_m_q2*plant_l2 - x22;
   const double x24 = dist_on*(tau_load1 + x20*(x17 + x19) + x21*(cos_q1*plant_l1 + x23));
   const double x25 = plant_g*plant_m2;
   const double x26 = plant_d2*sin_q1_m_q2*x25;
   const double x27 = x14*x18;
   const double x28 = q2dot*q2dot;
   const double x29 = cos_q2_m_q3*x6;
   const double x30 = q3dot*q3dot;
   const double x31 = cos_q3*x8;
   const double x32 = x30*x31;
   const double x33 = plant_l1*sin_q2;
   const double x34 = x28*x33;
   const double x35 = 2*q2dot;
   const double x36 = x29*x35;
   const double x37 = q3dot*x31;
   const double x38 = x35*x37;
   const double x39 = 2*q1dot;
   const double x40 = x37*x39;
   const double x41 = q1dot*x35;
   const double x42 = x33*x41;
   const double x43 = ctrl_d3*ctrl_m3;
   const double x44 = cos_qhat1_m_qhat2_p_qhat3*ctrl_g*x43;
   const double x45 = ctrl_g*sin_qhat1;
   const double x46 = ctrl_d2*ctrl_m2;
   const double x47 = ctrl_g*sin_qhat1_m_qhat2;
   const double x48 = x46*x47;
   const double x49 = ctrl_l1*x45;
   const double x50 = ctrl_l2*ctrl_m3;
   const double x51 = x47*x50;
   const double x52 = what2*what2;
   const double x53 = ctrl_l1*sin_qhat2;
   const double x54 = x52*x53;
   const double x55 = ctrl_l1*x43;
   const double x56 = cos_qhat2_m_qhat3*x55;
   const double x57 = 2*what1;
   const double x58 = what2*x57;
   const double x59 = what3*x57;
   const double x60 = 2*what2*what3;
   const double x61 = ctrl_l2*x43;
   const double x62 = cos_qhat3*x61;
   const double x63 = x59*x62;
   const double x64 = x60*x62;
   const double x65 = x53*x58;
   const double x66 = what3*what3;
   const double x67 = x62*x66;
   const double x68 = sin_qhat2_m_qhat3*x55;
   const double x69 = sin_qhat3*x61;
   const double x70 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
   const double x71 = -x69 + x70;
   const double x72 = x68 + x71;
   const double x73 = -what3;
   const double x74 = -qhat3;
   const double x75 = alpha3*what3 + z3;
   const double x76 = -q3d_ddot + x75;
   const double x77 = -kd3*(-q3d_dot - x73) - kp3*(-q3d - x74) - x76;
   const double x78 = -what2;
   const double x79 = -qhat2;
   const double x80 = alpha2*what2 + z2;
   const double x81 = -q2d_ddot + x80;
   const double x82 = -kd2*(-q2d_dot - x78) - kp2*(-q2d - x79) - x81;
   const double x83 = cos_qhat2*ctrl_l1;
   const double x84 = x46*x83;
   const double x85 = x50*x83;
   const double x86 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x69 + x70;
   const double x87 = -x68 - x84 - x85 - x86;
   const double x88 = -what1;
   const double x89 = -qhat1;
   const double x90 = alpha1*what1 + z1;
   const double x91 = -q1d_ddot + x90;
   const double x92 = -kd1*(-q1d_dot - x88) - kp1*(-q1d - x89) - x91;
   const double x93 = ctrl_l1*ctrl_l1;
   const double x94 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x93 + ctrl_m3*x93 + 2*x68 + 2*x84 + 2*x85 + x86;
   const double x95 = ctrl_d1*ctrl_m1*x45 + ctrl_m2*x49 + ctrl_m3*x49 + x44 + x46*x54 - x46*x65 + x48 + x50*x54 - x50*x65 + x51 - x52*x56 + x56*x58 - x56*x59 + x56*x60 - x56*x66 - x63 + x64 - x67 + x72*x77 + x82*x87 + x92*x94;
   const double x96 = -plant_d1*plant_g*plant_m1*sin_q1 - q1dot*x36 + q3dot*x29*x39 - q3dot*x36 - x14*x17 + x16 - x17*x25 - x2*x34 + x2*x42 + x24 - x26 - x27 + x28*x29 + x29*x30 + x32 - x34*x4 - x38 + x4*x42 + x40 + x95;
   const double x97 = x10 - x9;
   const double x98 = x7 + x97;
   const double x99 = -x11 - x3 - x5 - x7;
   const double x100 = 1.0/(x11 - x12*x99*x99);
   const double x101 = x12*x99;
   const double x102 = -x101*x98 - x97;
   const double x103 = dist_on*(tau_load3 + x13*x20 - x21*x22);
   const double x104 = dist_on*(tau_load2 - x19*x20 - x21*x23);
   const double x105 = x12*x96;
   const double x106 = q1dot*q1dot;
   const double x107 = x106*x29;
   const double x108 = x106*x33;
   const double x109 = what1*what1;
   const double x110 = x109*x53;
   const double x111 = x109*x56;
   const double x112 = -x71;
   const double x113 = x110*x46 + x110*x50 - x111 + x112*x77 - x44 - x48 - x51 + x63 - x64 + x67 + x82*x86 + x87*x92;
   const double x114 = x104 - x105*x99 + x107 - x108*x2 - x108*x4 + x113 + x15 + x26 + x27 - x32 + x38 - x40;
   const double x115 = x109*x62 + x111 + x112*x82 + x44 + x52*x62 - x58*x62 + x70*x77 + x72*x92;
   const double x116 = (-x100*x102*x114 + x103 - x105*x98 - x106*x31 - x107 + x115 + x16 - x28*x31 + x31*x41)*1.0/(x10 - x100*x102*x102 - x12*x98*x98);
   const double x117 = -x100*x102*x116 + x100*x114;
   const double x118 = -q1 - x89;
   const double x119 = -kd1*q1d_dot + kd1*what1 - kp1*q1d + kp1*qhat1 + x91;
   const double x120 = -q2 - x79;
   const double x121 = -kd2*q2d_dot + kd2*what2 - kp2*q2d + kp2*qhat2 + x81;
   const double x122 = -q3 - x74;
   const double x123 = -kd3*q3d_dot + kd3*what3 - kp3*q3d + kp3*qhat3 + x76;
   dx[0] = q1dot;
   dx[1] = -x101*x117 - x116*x12*x98 + x12*x96;
   dx[2] = q2dot;
   dx[3] = x117;
   dx[4] = q3dot;
   dx[5] = x116;
   dx[6] = -2*theta1*x118 - x88;
   dx[7] = hgo_uses_tauhat*x90 - x118*theta1*theta1 - x119;
   dx[8] = -2*theta2*x120 - x78;
   dx[9] = hgo_uses_tauhat*x80 - x120*theta2*theta2 - x121;
   dx[10] = -2*theta3*x122 - x73;
   dx[11] = hgo_uses_tauhat*x75 - x122*theta3*theta3 - x123;
   dx[12] = alpha1*x119 - alpha1*x90;
   dx[13] = alpha2*x121 - alpha2*x80;
   dx[14] = alpha3*x123 - alpha3*x75;
   if (out) {
      out[0] = x95;
      out[1] = x113;
      out[2] = x115;
      out[3] = x24;
      out[4] = x104;
      out[5] = x103;
      out[6] = x90;
      out[7] = x80;
      out[8] = x75;
      out[9] = x72*x75 + x80*x87 + x90*x94;
      out[10] = x112*x75 + x80*x86 + x87*x90;
      out[11] = x112*x80 + x70*x75 + x72*x90;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, z1, z2, z3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dz1, dz2, dz3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_hgo_do_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   (void)trig;
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1], plant_I3 = p->plant.I[2];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1], ctrl_m3 = p->ctrl.m[2];
   const double ctrl_l1 = p->ctrl.l[0], ctrl_l2 = p->ctrl.l[1];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1], ctrl_d3 = p->ctrl.d[2];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1], ctrl_I3 = p->ctrl.I[2];
   const double ctrl_g = p->ctrl.g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   const double friction_eps = p->friction_eps;
   const double kp1 = p->kp[0], kp2 = p->kp[1], kp3 = p->kp[2];
   const double kd1 = p->kd[0], kd2 = p->kd[1], kd3 = p->kd[2];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1], alpha3 = p->alpha[2];
   const double theta1 = p->theta[0], theta2 = p->theta[1], theta3 = p->theta[2];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1], friction_b3 = p->friction_b[2];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double friction_fc3 = p->friction_fc[2];
   const double tau_max1 = p->tau_max[0], tau_max2 = p->tau_max[1], tau_max3 = p->tau_max[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double qhat1 = state[6], what1 = state[7], qhat2 = state[8], what2 = state[9], qhat3 = state[10];
   const double what3 = state[11], z1 = state[12], z2 = state[13], z3 = state[14];
   const double q1d = ref[0], q2d = ref[1], q3d = ref[2], q1d_dot = ref[3], q2d_dot = ref[4], q3d_dot = ref[5];
   const double q1d_ddot = ref[6], q2d_ddot = ref[7], q3d_ddot = ref[8];
   double q1_del1, q1_del2, q2_del1, q2_del2, q3_del1, q3_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
      q3_del1 = qdel[4];
      q3_del2 = qdel[5];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
      q3_del1 = state[4] - p->r[2][0] * state[5];
      q3_del2 = state[4] - p->r[2][1] * state[5];
   }
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double sin_qhat1 = sin(qhat1);
   const double cos_qhat1 = cos(qhat1);
   const double sin_qhat2 = sin(qhat2);
   const double cos_qhat2 = cos(qhat2);
   const double sin_qhat3 = sin(qhat3);
   const double cos_qhat3 = cos(qhat3);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const double x0 = plant_l1*plant_l1;
   const double x1 = cos_q2*plant_l1;
   const double x2 = plant_d2*plant_m2;
   const double x3 = x1*x2;
   const double x4 = plant_l2*plant_m3;
   const double x5 = x1*x4;
   const double x6 = plant_d3*plant_l1*plant_m3;
   const double x7 = sin_q2_m_q3*x6;
   const double x8 = plant_d3*x4;
   const double x9 = sin_q3*x8;
   const double x10 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x11 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
   const double x12 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7);
   const double x13 = cos_q1_m_q2_p_q3*plant_d3;
   const double x14 = plant_g*plant_m3;
   const double x15 = x13*x14;
   const double x16 = ctrl_d3*ctrl_m3;
   const double x17 = ctrl_l1*x16;
   const double x18 = sin_qhat2_m_qhat3*x17;
   const double x19 = ctrl_l2*x16;
   const double x20 = sin_qhat3*x19;
   const double x21 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
   const double x22 = -x20 + x21;
   const double x23 = x18 + x22;
   const double x24 = -what3;
   const double x25 = -qhat3;
   const double x26 = alpha3*what3 + z3;
   const double x27 = -kd3*(-q3d_dot - x24) - kp3*(-q3d - x25) + q3d_ddot - x26;
   const double x28 = -what1;
   const double x29 = -qhat1;
   const double x30 = alpha1*what1 + z1;
   const double x31 = -kd1*(-q1d_dot - x28) - kp1*(-q1d - x29) + q1d_ddot - x30;
   const double x32 = ctrl_l1*ctrl_l1;
   const double x33 = cos_qhat2*ctrl_l1;
   const double x34 = ctrl_d2*ctrl_m2;
   const double x35 = x33*x34;
   const double x36 = ctrl_l2*ctrl_m3;
   const double x37 = x33*x36;
   const double x38 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x20 + x21;
   const double x39 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x32 + ctrl_m3*x32 + 2*x18 + 2*x35 + 2*x37 + x38;
   const double x40 = -what2;
   const double x41 = -qhat2;
   const double x42 = alpha2*what2 + z2;
   const double x43 = -kd2*(-q2d_dot - x40) - kp2*(-q2d - x41) + q2d_ddot - x42;
   const double x44 = -x18 - x35 - x37 - x38;
   const double x45 = cos_qhat1_m_qhat2_p_qhat3*ctrl_g*x16;
   const double x46 = ctrl_g*sin_qhat1;
   const double x47 = ctrl_l1*x46;
   const double x48 = what2*what2;
   const double x49 = ctrl_l1*sin_qhat2;
   const double x50 = x48*x49;
   const double x51 = cos_qhat2_m_qhat3*x17;
   const double x52 = what3*what3;
   const double x53 = 2*what1;
   const double x54 = what3*x53;
   const double x55 = what2*x53;
   const double x56 = x49*x55;
   const double x57 = 2*what2*what3;
   const double x58 = ctrl_g*sin_qhat1_m_qhat2;
   const double x59 = x34*x58;
   const double x60 = x36*x58;
   const double x61 = cos_qhat3*x19;
   const double x62 = x52*x61;
   const double x63 = x54*x61;
   const double x64 = x57*x61;
   const double x65 = x59 + x60 - x62 - x63 + x64;
   const double x66 = ctrl_d1*ctrl_m1*x46 + ctrl_m2*x47 + ctrl_m3*x47 + x34*x50 - x34*x56 + x36*x50 - x36*x56 + x45 - x48*x51 - x51*x52 - x51*x54 + x51*x55 + x51*x57 + x65;
   const double x67 = fmin(fmax(x23*x27 + x31*x39 + x43*x44 + x66, -tau_max1), tau_max1);
   const double x68 = -x67;
   const double x69 = plant_l1*sin_q1;
   const double x70 = plant_l2*sin_q1_m_q2;
   const double x71 = x13 + x70;
   const double x72 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x73 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x74 = plant_d3*sin_q1_m_q2_p_q3;
   const double x75 = cos_q1_m_q2*plant_l2 - x74;
   const double x76 = tau_load1 + x72*(x69 + x71) + x73*(cos_q1*plant_l1 + x75);
   const double x77 = plant_g*plant_m2;
   const double x78 = q2dot*q2dot;
   const double x79 = plant_l1*sin_q2;
   const double x80 = x78*x79;
   const double x81 = q3dot*q3dot;
   const double x82 = cos_q2_m_q3*x6;
   const double x83 = 2*q2dot;
   const double x84 = x82*x83;
   const double x85 = 1.0/friction_eps;
   const double x86 = cos_q3*x8;
   const double x87 = q3dot*x86;
   const double x88 = plant_d2*sin_q1_m_q2*x77 - 2*q1dot*x87 + x14*x70 - x81*x86 + x83*x87;
   const double x89 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q3dot + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x78 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x81 + dist_on*x76 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - q1dot*x84 - q3dot*x84 - x14*x69 - x15 - x2*x80 - x4*x80 - x68 - x69*x77 - x88 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x85)
   ));
   const double x90 = x10 - x9;
   const double x91 = x7 + x90;
   const double x92 = -x11 - x3 - x5 - x7;
   const double x93 = 1.0/(x11 - x12*x92*x92);
   const double x94 = x12*x92;
   const double x95 = -x90 - x91*x94;
   const double x96 = -x22;
   const double x97 = what1*what1;
   const double x98 = x51*x97;
   const double x99 = x45 + x98;
   const double x100 = x48*x61 - x55*x61 + x61*x97 + x99;
   const double x101 = fmin(fmax(x100 + x21*x27 + x23*x31 + x43*x96, -tau_max3), tau_max3);
   const double x102 = -x101;
   const double x103 = tau_load3 + x13*x72 - x73*x74;
   const double x104 = x49*x97;
   const double x105 = x104*x34;
   const double x106 = x104*x36;
   const double x107 = fmin(fmax(x105 + x106 + x27*x96 + x31*x44 + x38*x43 - x45 - x59 - x60 + x62 + x63 - x64 - x98, -tau_max2), tau_max2);
   const double x108 = dist_on*(tau_load2 - x71*x72 - x73*x75);
   const double x109 = x12*x89;
   const double x110 = q1dot*q1dot;
   const double x111 = x110*x79;
   const double x112 = x110*x82 + x15;
   const double x113 = -friction_b2*q2dot + x107 + x108 - x109*x92 - x111*x2 - x111*x4 + x112 + x88 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x85)
   ));
   const double x114 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x103 - friction_b3*q3dot - x102 - x109*x91 - x110*x86 - x112 - x113*x93*x95 - x78*x86 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x85)
   )))*1.0/(x10 - x12*x91*x91 - x93*x95*x95);
   const double x115 = x113*x93 - x114*x93*x95;
   const double x116 = -q1 - x29;
   const double x117 = x23*x23;
   const double x118 = x44*x44;
   const double x119 = x96*x96;
   const double x120 = 1.0/(-x117*x38 - x118*x21 - x119*x39 + x21*x38*x39 + 2*x23*x44*x96);
   const double x121 = -x23*x38 + x44*x96;
   const double x122 = -x100 - x102;
   const double x123 = -x21*x44 + x23*x96;
   const double x124 = -x105 - x106 + x107 + x65 + x99;
   const double x125 = -x66 - x68;
   const double x126 = x120*(x121*x122 + x123*x124 + x125*(-x119 + x21*x38));
   const double x127 = -q2 - x41;
   const double x128 = x23*x44 - x39*x96;
   const double x129 = x120*(x122*x128 + x123*x125 + x124*(-x117 + x21*x39));
   const double x130 = -q3 - x25;
   const double x131 = x120*(x121*x125 + x122*(-x118 + x38*x39) + x124*x128);
   dx[0] = q1dot;
   dx[1] = -x114*x12*x91 - x115*x94 + x12*x89;
   dx[2] = q2dot;
   dx[3] = x115;
   dx[4] = q3dot;
   dx[5] = x114;
   dx[6] = -2*theta1*x116 - x28;
   dx[7] = hgo_uses_tauhat*x30 - x116*theta1*theta1 + x126;
   dx[8] = -2*theta2*x127 - x40;
   dx[9] = hgo_uses_tauhat*x42 - x127*theta2*theta2 + x129;
   dx[10] = -2*theta3*x130 - x24;
   dx[11] = hgo_uses_tauhat*x26 - x130*theta3*theta3 + x131;
   dx[12] = -alpha1*x126 - alpha1*x30;
   dx[13] = -alpha2*x129 - alpha2*x42;
   dx[14] = -alpha3*x131 - alpha3*x26;
   if (out) {
      out[0] = x67;
      out[1] = x107;
      out[2] = x101;
      out[3] = dist_on*x76;
      out[4] = x108;
      out[5] = dist_on*x103;
      out[6] = x30;
      out[7] = x42;
      out[8] = x26;
      out[9] = x23*x26 + x30*x39 + x42*x44;
      out[10] = x26*x96 + x30*x44 + x38*x42;
      out[11] = x21*x26 + x23*x30 + x42*x96;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}

/* closed loop, beyond the paper: momentum DO, full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, xi1, xi2, xi3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dxi1, dxi2, dxi3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_do_full_state_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   (void)trig;
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1], plant_I3 = p->plant.I[2];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1], ctrl_m3 = p->ctrl.m[2];
   const double ctrl_l1 = p->ctrl.l[0], ctrl_l2 = p->ctrl.l[1];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1], ctrl_d3 = p->ctrl.d[2];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1], ctrl_I3 = p->ctrl.I[2];
   const double ctrl_g = p->ctrl.g;
   const double kp1 = p->kp[0], kp2 = p->kp[1], kp3 = p->kp[2];
   const double kd1 = p->kd[0], kd2 = p->kd[1], kd3 = p->kd[2];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1], alpha3 = p->alpha[2];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double xi1 = state[6], xi2 = state[7], xi3 = state[8];
   const double q1d = ref[0], q2d = ref[1], q3d = ref[2], q1d_dot = ref[3], q2d_dot = ref[4], q3d_dot = ref[5];
   const double q1d_ddot = ref[6], q2d_ddot = ref[7], q3d_ddot = ref[8];
   double q1_del1, q1_del2, q2_del1, q2_del2, q3_del1, q3_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
      q3_del1 = qdel[4];
      q3_del2 = qdel[5];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
      q3_del1 = state[4] - p->r[2][0] * state[5];
      q3_del2 = state[4] - p->r[2][1] * state[5];
   }
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x0 = plant_l1*plant_l1;
   const double x1 = cos_q2*plant_l1;
   const double x2 = plant_d2*plant_m2;
   const double x3 = x1*x2;
   const double x4 = plant_l2*plant_m3;
   const double x5 = x1*x4;
   const double x6 = plant_d3*plant_l1*plant_m3;
   const double x7 = sin_q2_m_q3*x6;
   const double x8 = plant_d3*x4;
   const double x9 = sin_q3*x8;
   const double x10 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x11 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
   const double x12 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7);
   const double x13 = cos_q1_m_q2_p_q3*plant_d3;
   const double x14 = plant_g*plant_m3;
   const double x15 = x13*x14;
   const double x16 = -x15;
   const double x17 = plant_l1*sin_q1;
   const double x18 = plant_l2*sin_q1_m_q2;
   const double x19 = x13 + x18;
   const double x20 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x21 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x22 = plant_d3*sin_q1_m_q2_p_q3;
   const double x23 = cos_q1_m_q2*plant_l2 - x22;
   const double x24 = dist_on*(tau_load1 + x20*(x17 + x19) + x21*(cos_q1*plant_l1 + x23));
   const double x25 = plant_g*plant_m2;
   const double x26 = plant_d2*sin_q1_m_q2*x25;
   const double x27 = x14*x18;
   const double x28 = q2dot*q2dot;
   const double x29 = cos_q2_m_q3*x6;
   const double x30 = q3dot*q3dot;
   const double x31 = cos_q3*x30;
   const double x32 = x31*x8;
   const double x33 = plant_l1*sin_q2;
   const double x34 = x28*x33;
   const double x35 = 2*q1dot;
   const double x36 = q2dot*x29;
   const double x37 = 2*q3dot;
   const double x38 = cos_q3*x8;
   const double x39 = q2dot*x38;
   const double x40 = x37*x39;
   const double x41 = q3dot*x35;
   const double x42 = x38*x41;
   const double x43 = q2dot*x33*x35;
   const double x44 = ctrl_d3*ctrl_m3;
   const double x45 = cos_q1_m_q2_p_q3*ctrl_g*x44;
   const double x46 = ctrl_l1*sin_q2_m_q3;
   const double x47 = x44*x46;
   const double x48 = ctrl_l2*ctrl_m3;
   const double x49 = ctrl_d3*x48;
   const double x50 = sin_q3*x49;
   const double x51 = ctrl_d3*ctrl_d3;
   const double x52 = ctrl_m3*x51;
   const double x53 = ctrl_I3 + x52;
   const double x54 = -x50 + x53;
   const double x55 = x47 + x54;
   const double x56 = cos_q2*ctrl_l1;
   const double x57 = ctrl_d2*ctrl_m2;
   const double x58 = x56*x57;
   const double x59 = x48*x56;
   const double x60 = ctrl_d2*ctrl_d2;
   const double x61 = ctrl_m2*x60;
   const double x62 = ctrl_l2*ctrl_l2;
   const double x63 = ctrl_m3*x62;
   const double x64 = 2*x50;
   const double x65 = ctrl_I2 + x53 + x61 + x63 - x64;
   const double x66 = -x47 - x58 - x59 - x65;
   const double x67 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x68 = ctrl_l1*ctrl_l1;
   const double x69 = ctrl_m2*x68;
   const double x70 = ctrl_m3*x68;
   const double x71 = 2*x58;
   const double x72 = 2*x59;
   const double x73 = ctrl_I1 + 2*x47 + x65 + x67 + x69 + x70 + x71 + x72;
   const double x74 = alpha1*(q1dot*x73 + q2dot*x66 + q3dot*x55 - xi1);
   const double x75 = ctrl_g*sin_q1;
   const double x76 = ctrl_l1*x75;
   const double x77 = ctrl_g*sin_q1_m_q2;
   const double x78 = x57*x77;
   const double x79 = x48*x77;
   const double x80 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
   const double x81 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
   const double x82 = -kd3*(-q3d_dot + q3dot) - kp3*(q3 - q3d) + q3d_ddot;
   const double x83 = ctrl_l1*x28;
   const double x84 = sin_q2*x83;
   const double x85 = cos_q2_m_q3*x44;
   const double x86 = ctrl_l1*x85;
   const double x87 = x31*x49;
   const double x88 = q3dot*x86;
   const double x89 = cos_q3*x49;
   const double x90 = q3dot*x89;
   const double x91 = x35*x90;
   const double x92 = ctrl_l1*sin_q2;
   const double x93 = q2dot*x92;
   const double x94 = x57*x93;
   const double x95 = x48*x93;
   const double x96 = q2dot*x86;
   const double x97 = 2*q2dot;
   const double x98 = x90*x97;
   const double x99 = -x30*x86 - x35*x88 - x35*x94 - x35*x95 + x35*x96 + x37*x96 + x48*x84 + x55*x82 + x57*x84 + x66*x81 + x73*x80 - x83*x85 - x87 - x91 + x98;
   const double x100 = ctrl_d1*ctrl_m1*x75 + ctrl_m2*x76 + ctrl_m3*x76 + x45 - x74 + x78 + x79 + x99;
   const double x101 = -plant_d1*plant_g*plant_m1*sin_q1 + x100 - x14*x17 + x16 - x17*x25 - x2*x34 + x2*x43 + x24 - x26 - x27 + x28*x29 + x29*x30 + x29*x41 + x32 - x34*x4 - x35*x36 - x36*x37 + x4*x43 - x40 + x42;
   const double x102 = x10 - x9;
   const double x103 = x102 + x7;
   const double x104 = -x11 - x3 - x5 - x7;
   const double x105 = 1.0/(x11 - x12*x104*x104);
   const double x106 = x104*x12;
   const double x107 = -x102 - x103*x106;
   const double x108 = dist_on*(tau_load3 + x13*x20 - x21*x22);
   const double x109 = dist_on*(tau_load2 - x19*x20 - x21*x23);
   const double x110 = x101*x12;
   const double x111 = q1dot*q1dot;
   const double x112 = x111*x29;
   const double x113 = x111*x33;
   const double x114 = -x54;
   const double x115 = alpha2*(q1dot*x66 + q2dot*x65 + q3dot*x114 - xi2);
   const double x116 = x111*x92;
   const double x117 = x111*x86;
   const double x118 = x114*x82 + x116*x48 + x116*x57 - x117 + x65*x81 + x66*x80 + x87 + x91;
   const double x119 = -x115 + x118 - x45 - x78 - x79 - x98;
   const double x120 = -x104*x110 + x109 + x112 - x113*x2 - x113*x4 + x119 + x15 + x26 + x27 - x32 + x40 - x42;
   const double x121 = alpha3*(q1dot*x55 + q2dot*x114 + q3dot*x53 - xi3);
   const double x122 = q1dot*x89;
   const double x123 = x111*x89 + x114*x81 + x117 - x122*x97 + x28*x89 + x53*x82 + x55*x80;
   const double x124 = -x121 + x123 + x45;
   const double x125 = (-x103*x110 - x105*x107*x120 + x108 - x111*x38 - x112 + x124 + x16 - x28*x38 + x35*x39)*1.0/(x10 - x105*x107*x107 - x12*x103*x103);
   const double x126 = -x105*x107*x125 + x105*x120;
   const double x127 = x88 + x90 - x96;
   const double x128 = x127 + x94 + x95;
   const double x129 = q1dot*x92;
   const double x130 = x129*x57;
   const double x131 = x129*x48;
   const double x132 = q1dot*x86;
   const double x133 = -q2dot*x89 + x122;
   const double x134 = x132 + x133;
   dx[0] = q1dot;
   dx[1] = x101*x12 - x103*x12*x125 - x106*x126;
   dx[2] = q2dot;
   dx[3] = x126;
   dx[4] = q3dot;
   dx[5] = x125;
   dx[6] = -q1dot*x128 + q2dot*(x130 + x131 - x132 + x90) + q3dot*x134 + x99;
   dx[7] = q1dot*(x128 - x130 - x131 + x132) - 3*q2dot*x90 - q3dot*x133 + x118;
   dx[8] = q1dot*(-x127 - x134) + q2dot*(x133 + x90) + x123;
   if (out) {
      const double x135 = ctrl_m3*ctrl_m3;
      const double x136 = ctrl_d3*x135;
      const double x137 = x136*x62;
      const double x138 = x135*x51;
      const double x139 = ctrl_l2*x138;
      const double x140 = x139*x56;
      const double x141 = sin_q3*x139;
      const double x142 = x141*x46;
      const double x143 = ctrl_I3*x58 + ctrl_I3*x59 + x140 + x142 + x52*x58;
      const double x144 = -ctrl_I2*x47 - sin_q3*x137*x56 - x137*x46 + x143 - x47*x61 - x50*x58;
      const double x145 = ctrl_I2*ctrl_I3;
      const double x146 = ctrl_I1*ctrl_I2;
      const double x147 = ctrl_I1*ctrl_I3;
      const double x148 = ctrl_I1*x52;
      const double x149 = ctrl_I2*x52;
      const double x150 = ctrl_I3*x61;
      const double x151 = ctrl_I3*x63;
      const double x152 = x138*x62;
      const double x153 = ctrl_I1*x152;
      const double x154 = x138*x68;
      const double x155 = ctrl_I2*x154;
      const double x156 = x60*x68*(ctrl_m2*ctrl_m2);
      const double x157 = ctrl_I3*x156;
      const double x158 = x62*x68;
      const double x159 = x135*x158;
      const double x160 = ctrl_I3*x159;
      const double x161 = x158*x51*(ctrl_m3*ctrl_m3*ctrl_m3);
      const double x162 = x52*x61;
      const double x163 = ctrl_I3*x69;
      const double x164 = cos_q2*cos_q2;
      const double x165 = 2*x164*x48;
      const double x166 = sin_q3*sin_q3;
      const double x167 = sin_q2_m_q3*sin_q2_m_q3;
      const double x168 = cos_q2*sin_q2_m_q3;
      const double x169 = ctrl_d2*x69;
      const double x170 = x168*x169;
      const double x171 = x156*x164;
      const double x172 = x152*x166;
      const double x173 = x154*x167;
      const double x174 = 1.0/(ctrl_I1*x145 - ctrl_d2*x163*x165 - 2*sin_q3*x161*x168 - 2*x139*x164*x169 - 2*x141*x170 + x145*x67 + x145*x69 + x145*x70 + x146*x52 + x147*x61 + x147*x63 + x148*x61 + x149*x67 + x149*x69 + x150*x67 + x150*x70 + x151*x67 + x151*x69 + x152*x67 + x152*x69 - x153*x166 + x153 + x154*x61 - x155*x167 + x155 + x156*x52 - x157*x164 + x157 - x160*x164 + x160 - x161*x164 - x161*x166 - x161*x167 + x161 + x162*x67 - x171*x52 - x172*x67 - x172*x69 - x173*x61);
      const double x175 = x121*x174;
      const double x176 = x145 + x149 + x150 + x151 + x152 + x162 - x172;
      const double x177 = x174*x74;
      const double x178 = x143 + x176;
      const double x179 = x115*x174;
      const double x180 = ctrl_I3*x67 + ctrl_I3*x70 + x147 + x148 + x154 + x163 - x173 + x52*x67 + x52*x69;
      const double x181 = ctrl_l2*x136*x68;
      const double x182 = sin_q3*x181;
      const double x183 = x168*x181;
      const double x184 = x170*x44;
      const double x185 = -ctrl_I1*x50 + x144 + x180 - x182 - x183 - x184 - x50*x67 - x50*x69;
      out[0] = x100;
      out[1] = x119;
      out[2] = x124;
      out[3] = x24;
      out[4] = x109;
      out[5] = x108;
      out[6] = x144*x175 + x176*x177 + x178*x179;
      out[7] = x175*x185 + x177*x178 + x179*(ctrl_I3*x71 + ctrl_I3*x72 + 2*x140 + 2*x142 + x176 + x180 + x52*x71);
      out[8] = x144*x177 + x175*(ctrl_I1*x61 + ctrl_I1*x63 - ctrl_I1*x64 + ctrl_I2*x67 + ctrl_I2*x69 + ctrl_I2*x70 + x146 + x156 - x159*x164 + x159 - x165*x169 - x171 + x180 - 2*x182 - 2*x183 - 2*x184 + x61*x67 + x61*x70 + x63*x67 + x63*x69 - x64*x67 - x64*x69) + x179*x185;
      out[9] = x74;
      out[10] = x115;
      out[11] = x121;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: momentum DO, full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, xi1, xi2, xi3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dxi1, dxi2, dxi3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_do_full_state_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   (void)trig;
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1], plant_I3 = p->plant.I[2];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1], ctrl_m3 = p->ctrl.m[2];
   const double ctrl_l1 = p->ctrl.l[0], ctrl_l2 = p->ctrl.l[1];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1], ctrl_d3 = p->ctrl.d[2];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1], ctrl_I3 = p->ctrl.I[2];
   const double ctrl_g = p->ctrl.g;
   const double friction_eps = p->friction_eps;
   const double kp1 = p->kp[0], kp2 = p->kp[1], kp3 = p->kp[2];
   const double kd1 = p->kd[0], kd2 = p->kd[1], kd3 = p->kd[2];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1], alpha3 = p->alpha[2];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1], friction_b3 = p->friction_b[2];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double friction_fc3 = p->friction_fc[2];
   const double tau_max1 = p->tau_max[0], tau_max2 = p->tau_max[1], tau_max3 = p->tau_max[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double xi1 = state[6], xi2 = state[7], xi3 = state[8];
   const double q1d = ref[0], q2d = ref[1], q3d = ref[2], q1d_dot = ref[3], q2d_dot = ref[4], q3d_dot = ref[5];
   const double q1d_ddot = ref[6], q2d_ddot = ref[7], q3d_ddot = ref[8];
   double q1_del1, q1_del2, q2_del1, q2_del2, q3_del1, q3_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
      q3_del1 = qdel[4];
      q3_del2 = qdel[5];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
      q3_del1 = state[4] - p->r[2][0] * state[5];
      q3_del2 = state[4] - p->r[2][1] * state[5];
   }
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x0 = plant_l1*plant_l1;
   const double x1 = cos_q2*plant_l1;
   const double x2 = plant_d2*plant_m2;
   const double x3 = x1*x2;
   const double x4 = plant_l2*plant_m3;
   const double x5 = x1*x4;
   const double x6 = plant_d3*plant_l1*plant_m3;
   const double x7 = sin_q2_m_q3*x6;
   const double x8 = plant_d3*x4;
   const double x9 = sin_q3*x8;
   const double x10 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x11 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
   const double x12 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7);
   const double x13 = cos_q1_m_q2_p_q3*plant_d3;
   const double x14 = plant_g*plant_m3;
   const double x15 = x13*x14;
   const double x16 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
   const double x17 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x18 = ctrl_l1*ctrl_l1;
   const double x19 = ctrl_m2*x18;
   const double x20 = ctrl_m3*x18;
   const double x21 = cos_q2*ctrl_l1;
   const double x22 = ctrl_d2*ctrl_m2;
   const double x23 = x21*x22;
   const double x24 = 2*x23;
   const double x25 = ctrl_l2*ctrl_m3;
   const double x26 = x21*x25;
   const double x27 = 2*x26;
   const double x28 = ctrl_d3*ctrl_m3;
   const double x29 = ctrl_l1*sin_q2_m_q3;
   const double x30 = x28*x29;
   const double x31 = ctrl_d2*ctrl_d2;
   const double x32 = ctrl_m2*x31;
   const double x33 = ctrl_l2*ctrl_l2;
   const double x34 = ctrl_m3*x33;
   const double x35 = ctrl_d3*x25;
   const double x36 = sin_q3*x35;
   const double x37 = 2*x36;
   const double x38 = ctrl_d3*ctrl_d3;
   const double x39 = ctrl_m3*x38;
   const double x40 = ctrl_I3 + x39;
   const double x41 = ctrl_I2 + x32 + x34 - x37 + x40;
   const double x42 = ctrl_I1 + x17 + x19 + x20 + x24 + x27 + 2*x30 + x41;
   const double x43 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
   const double x44 = -x23 - x26 - x30 - x41;
   const double x45 = -kd3*(-q3d_dot + q3dot) - kp3*(q3 - q3d) + q3d_ddot;
   const double x46 = -x36 + x40;
   const double x47 = x30 + x46;
   const double x48 = q2dot*q2dot;
   const double x49 = sin_q2*x48;
   const double x50 = ctrl_l1*x49;
   const double x51 = cos_q2_m_q3*ctrl_l1*x28;
   const double x52 = q3dot*q3dot;
   const double x53 = cos_q3*x52;
   const double x54 = x35*x53;
   const double x55 = q3dot*x51;
   const double x56 = 2*q1dot;
   const double x57 = cos_q3*x35;
   const double x58 = q3dot*x57;
   const double x59 = x56*x58;
   const double x60 = ctrl_l1*sin_q2;
   const double x61 = q2dot*x60;
   const double x62 = x22*x61;
   const double x63 = x25*x61;
   const double x64 = q2dot*x51;
   const double x65 = q2dot*x58;
   const double x66 = 2*x65;
   const double x67 = alpha1*(q1dot*x42 + q2dot*x44 + q3dot*x47 - xi1);
   const double x68 = ctrl_g*sin_q1;
   const double x69 = ctrl_l1*x68;
   const double x70 = cos_q1_m_q2_p_q3*ctrl_g*x28;
   const double x71 = ctrl_g*sin_q1_m_q2;
   const double x72 = x22*x71;
   const double x73 = x25*x71;
   const double x74 = x70 + x72 + x73;
   const double x75 = ctrl_d1*ctrl_m1*x68 + ctrl_m2*x69 + ctrl_m3*x69 - x67 + x74;
   const double x76 = fmin(fmax(2*q3dot*x64 + x16*x42 + x22*x50 + x25*x50 + x43*x44 + x45*x47 - x48*x51 - x51*x52 - x54 - x55*x56 - x56*x62 - x56*x63 + x56*x64 - x59 + x66 + x75, -tau_max1), tau_max1);
   const double x77 = -x76;
   const double x78 = plant_l1*sin_q1;
   const double x79 = plant_l2*sin_q1_m_q2;
   const double x80 = x13 + x79;
   const double x81 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x82 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x83 = plant_d3*sin_q1_m_q2_p_q3;
   const double x84 = cos_q1_m_q2*plant_l2 - x83;
   const double x85 = tau_load1 + x81*(x78 + x80) + x82*(cos_q1*plant_l1 + x84);
   const double x86 = plant_g*plant_m2;
   const double x87 = plant_l1*x49;
   const double x88 = cos_q2_m_q3*x6;
   const double x89 = 2*q2dot;
   const double x90 = x88*x89;
   const double x91 = 1.0/friction_eps;
   const double x92 = cos_q3*x8;
   const double x93 = q3dot*x92;
   const double x94 = plant_d2*sin_q1_m_q2*x86 + x14*x79 - x53*x8 - x56*x93 + x89*x93;
   const double x95 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q3dot + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x48 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x52 + dist_on*x85 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - q1dot*x90 - q3dot*x90 - x14*x78 - x15 - x2*x87 - x4*x87 - x77 - x78*x86 - x94 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x91)
   ));
   const double x96 = x10 - x9;
   const double x97 = x7 + x96;
   const double x98 = -x11 - x3 - x5 - x7;
   const double x99 = 1.0/(x11 - x12*x98*x98);
   const double x100 = x12*x98;
   const double x101 = -x100*x97 - x96;
   const double x102 = q1dot*q1dot;
   const double x103 = x102*x51;
   const double x104 = q1dot*x57;
   const double x105 = -x46;
   const double x106 = alpha3*(q1dot*x47 + q2dot*x105 + q3dot*x40 - xi3);
   const double x107 = fmin(fmax(x102*x57 + x103 - x104*x89 + x105*x43 - x106 + x16*x47 + x40*x45 + x48*x57 + x70, -tau_max3), tau_max3);
   const double x108 = tau_load3 + x13*x81 - x82*x83;
   const double x109 = -x70;
   const double x110 = sin_q2*x102;
   const double x111 = ctrl_l1*x110;
   const double x112 = alpha2*(q1dot*x44 + q2dot*x41 + q3dot*x105 - xi2);
   const double x113 = fmin(fmax(-x103 + x105*x45 + x109 + x111*x22 + x111*x25 - x112 + x16*x44 + x41*x43 + x54 + x59 - x66 - x72 - x73, -tau_max2), tau_max2);
   const double x114 = dist_on*(tau_load2 - x80*x81 - x82*x84);
   const double x115 = x12*x95;
   const double x116 = plant_l1*x110;
   const double x117 = x102*x88 + x15;
   const double x118 = -friction_b2*q2dot + x113 + x114 - x115*x98 - x116*x2 - x116*x4 + x117 + x94 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x91)
   ));
   const double x119 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x108 - friction_b3*q3dot - x101*x118*x99 - x102*x92 + x107 - x115*x97 - x117 - x48*x92 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x91)
   )))*1.0/(x10 - x12*x97*x97 - x99*x101*x101);
   const double x120 = -x101*x119*x99 + x118*x99;
   const double x121 = x55 + x58 - x64;
   const double x122 = x121 + x62 + x63;
   const double x123 = q1dot*x60;
   const double x124 = x123*x22;
   const double x125 = x123*x25;
   const double x126 = q1dot*x51;
   const double x127 = -q2dot*x57 + x104;
   const double x128 = x126 + x127;
   dx[0] = q1dot;
   dx[1] = -x100*x120 - x119*x12*x97 + x12*x95;
   dx[2] = q2dot;
   dx[3] = x120;
   dx[4] = q3dot;
   dx[5] = x119;
   dx[6] = -q1dot*x122 + q2dot*(x124 + x125 - x126 + x58) + q3dot*x128 - x75 - x77;
   dx[7] = q1dot*(x122 - x124 - x125 + x126) - q3dot*x127 + x112 + x113 - x65 + x74;
   dx[8] = q1dot*(-x121 - x128) + q2dot*(x127 + x58) + x106 + x107 + x109;
   if (out) {
      const double x129 = ctrl_m3*ctrl_m3;
      const double x130 = ctrl_d3*x129;
      const double x131 = x130*x33;
      const double x132 = x129*x38;
      const double x133 = ctrl_l2*x132;
      const double x134 = x133*x21;
      const double x135 = sin_q3*x133;
      const double x136 = x135*x29;
      const double x137 = ctrl_I3*x23 + ctrl_I3*x26 + x134 + x136 + x23*x39;
      const double x138 = -ctrl_I2*x30 - sin_q3*x131*x21 - x131*x29 + x137 - x23*x36 - x30*x32;
      const double x139 = ctrl_I2*ctrl_I3;
      const double x140 = ctrl_I1*ctrl_I2;
      const double x141 = ctrl_I1*ctrl_I3;
      const double x142 = ctrl_I1*x39;
      const double x143 = ctrl_I2*x39;
      const double x144 = ctrl_I3*x32;
      const double x145 = ctrl_I3*x34;
      const double x146 = x132*x33;
      const double x147 = ctrl_I1*x146;
      const double x148 = x132*x18;
      const double x149 = ctrl_I2*x148;
      const double x150 = x18*x31*(ctrl_m2*ctrl_m2);
      const double x151 = ctrl_I3*x150;
      const double x152 = x18*x33;
      const double x153 = x129*x152;
      const double x154 = ctrl_I3*x153;
      const double x155 = x152*x38*(ctrl_m3*ctrl_m3*ctrl_m3);
      const double x156 = x32*x39;
      const double x157 = ctrl_I3*x19;
      const double x158 = cos_q2*cos_q2;
      const double x159 = 2*x158*x25;
      const double x160 = sin_q3*sin_q3;
      const double x161 = sin_q2_m_q3*sin_q2_m_q3;
      const double x162 = cos_q2*sin_q2_m_q3;
      const double x163 = ctrl_d2*x19;
      const double x164 = x162*x163;
      const double x165 = x150*x158;
      const double x166 = x146*x160;
      const double x167 = x148*x161;
      const double x168 = 1.0/(ctrl_I1*x139 - ctrl_d2*x157*x159 - 2*sin_q3*x155*x162 - 2*x133*x158*x163 - 2*x135*x164 + x139*x17 + x139*x19 + x139*x20 + x140*x39 + x141*x32 + x141*x34 + x142*x32 + x143*x17 + x143*x19 + x144*x17 + x144*x20 + x145*x17 + x145*x19 + x146*x17 + x146*x19 - x147*x160 + x147 + x148*x32 - x149*x161 + x149 + x150*x39 - x151*x158 + x151 - x154*x158 + x154 - x155*x158 - x155*x160 - x155*x161 + x155 + x156*x17 - x165*x39 - x166*x17 - x166*x19 - x167*x32);
      const double x169 = x106*x168;
      const double x170 = x139 + x143 + x144 + x145 + x146 + x156 - x166;
      const double x171 = x168*x67;
      const double x172 = x137 + x170;
      const double x173 = x112*x168;
      const double x174 = ctrl_I3*x17 + ctrl_I3*x20 + x141 + x142 + x148 + x157 - x167 + x17*x39 + x19*x39;
      const double x175 = ctrl_l2*x130*x18;
      const double x176 = sin_q3*x175;
      const double x177 = x162*x175;
      const double x178 = x164*x28;
      const double x179 = -ctrl_I1*x36 + x138 - x17*x36 + x174 - x176 - x177 - x178 - x19*x36;
      out[0] = x76;
      out[1] = x113;
      out[2] = x107;
      out[3] = dist_on*x85;
      out[4] = x114;
      out[5] = dist_on*x108;
      out[6] = x138*x169 + x170*x171 + x172*x173;
      out[7] = x169*x179 + x171*x172 + x173*(ctrl_I3*x24 + ctrl_I3*x27 + 2*x134 + 2*x136 + x170 + x174 + x24*x39);
      out[8] = x138*x171 + x169*(ctrl_I1*x32 + ctrl_I1*x34 - ctrl_I1*x37 + ctrl_I2*x17 + ctrl_I2*x19 + ctrl_I2*x20 + x140 + x150 - x153*x158 + x153 - x159*x163 - x165 + x17*x32 + x17*x34 - x17*x37 + x174 - 2*x176 - 2*x177 - 2*x178 + x19*x34 - x19*x37 + x20*x32) + x173*x179;
      out[9] = x67;
      out[10] = x112;
      out[11] = x106;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}

/* closed loop, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, xi1, xi2, xi3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dxi1, dxi2, dxi3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_hgo_do_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   (void)trig;
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1], plant_I3 = p->plant.I[2];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1], ctrl_m3 = p->ctrl.m[2];
   const double ctrl_l1 = p->ctrl.l[0], ctrl_l2 = p->ctrl.l[1];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1], ctrl_d3 = p->ctrl.d[2];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1], ctrl_I3 = p->ctrl.I[2];
   const double ctrl_g = p->ctrl.g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   const double kp1 = p->kp[0], kp2 = p->kp[1], kp3 = p->kp[2];
   const double kd1 = p->kd[0], kd2 = p->kd[1], kd3 = p->kd[2];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1], alpha3 = p->alpha[2];
   const double theta1 = p->theta[0], theta2 = p->theta[1], theta3 = p->theta[2];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double qhat1 = state[6], what1 = state[7], qhat2 = state[8], what2 = state[9], qhat3 = state[10];
   const double what3 = state[11], xi1 = state[12], xi2 = state[13], xi3 = state[14];
   const double q1d = ref[0], q2d = ref[1], q3d = ref[2], q1d_dot = ref[3], q2d_dot = ref[4], q3d_dot = ref[5];
   const double q1d_ddot = ref[6], q2d_ddot = ref[7], q3d_ddot = ref[8];
   double q1_del1, q1_del2, q2_del1, q2_del2, q3_del1, q3_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
      q3_del1 = qdel[4];
      q3_del2 = qdel[5];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
      q3_del1 = state[4] - p->r[2][0] * state[5];
      q3_del2 = state[4] - p->r[2][1] * state[5];
   }
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double sin_qhat1 = sin(qhat1);
   const double cos_qhat1 = cos(qhat1);
   const double sin_qhat2 = sin(qhat2);
   const double cos_qhat2 = cos(qhat2);
   const double sin_qhat3 = sin(qhat3);
   const double cos_qhat3 = cos(qhat3);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const double x0 = plant_l1*plant_l1;
   const double x1 = cos_q2*plant_l1;
   const double x2 = plant_d2*plant_m2;
   const double x3 = x1*x2;
   const double x4 = plant_l2*plant_m3;
   const double x5 = x1*x4;
   const double x6 = plant_d3*plant_l1*plant_m3;
   const double x7 = sin_q2_m_q3*x6;
   const double x8 = plant_d3*x4;
   const double x9 = sin_q3*x8;
   const double x10 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x11 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
   const double x12 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7);
   const double x13 = cos_q1_m_q2_p_q3*plant_d3;
   const double x14 = plant_g*plant_m3;
   const double x15 = x13*x14;
   const double x16 = -x15;
   const double x17 = plant_l1*sin_q1;
   const double x18 = plant_l2*sin_q1_m_q2;
   const double x19 = x13 + x18;
   const double x20 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x21 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x22 = plant_d3*sin_q1_m_q2_p_q3;
   const double x23 = cos_q1_m_q2*plant_l2 - x22;
   const double x24 = dist_on*(tau_load1 + x20*(x17 + x19) + x21*(cos_q1*plant_l1 + x23));
   const double x25 = plant_g*plant_m2;
   const double x26 = plant_d2*sin_q1_m_q2*x25;
   const double x27 = x14*x18;
   const double x28 = q2dot*q2dot;
   const double x29 = cos_q2_m_q3*x6;
   const double x30 = q3dot*q3dot;
   const double x31 = cos_q3*x8;
   const double x32 = x30*x31;
   const double x33 = plant_l1*sin_q2;
   const double x34 = x28*x33;
   const double x35 = 2*q2dot;
   const double x36 = x29*x35;
   const double x37 = q3dot*x31;
   const double x38 = x35*x37;
   const double x39 = 2*q1dot;
   const double x40 = x37*x39;
   const double x41 = q1dot*x35;
   const double x42 = x33*x41;
   const double x43 = ctrl_d3*ctrl_m3;
   const double x44 = cos_qhat1_m_qhat2_p_qhat3*ctrl_g*x43;
   const double x45 = ctrl_g*sin_qhat1;
   const double x46 = ctrl_l1*x45;
   const double x47 = ctrl_d2*ctrl_m2;
   const double x48 = ctrl_g*sin_qhat1_m_qhat2;
   const double x49 = x47*x48;
   const double x50 = ctrl_l2*ctrl_m3;
   const double x51 = x48*x50;
   const double x52 = ctrl_l1*sin_qhat2_m_qhat3;
   const double x53 = x43*x52;
   const double x54 = ctrl_d3*x50;
   const double x55 = sin_qhat3*x54;
   const double x56 = ctrl_d3*ctrl_d3;
   const double x57 = ctrl_m3*x56;
   const double x58 = ctrl_I3 + x57;
   const double x59 = -x55 + x58;
   const double x60 = x53 + x59;
   const double x61 = cos_qhat2*ctrl_l1;
   const double x62 = x47*x61;
   const double x63 = x50*x61;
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
   const double x90 = what2*what2;
   const double x91 = ctrl_l1*x90;
   const double x92 = sin_qhat2*x91;
   const double x93 = cos_qhat2_m_qhat3*x43;
   const double x94 = what3*what3;
   const double x95 = ctrl_l1*x93;
   const double x96 = cos_qhat3*x54;
   const double x97 = x94*x96;
   const double x98 = what3*x95;
   const double x99 = 2*what1;
   const double x100 = what3*x96;
   const double x101 = x100*x99;
   const double x102 = ctrl_l1*sin_qhat2;
   const double x103 = what2*x102;
   const double x104 = x103*x47;
   const double x105 = x103*x50;
   const double x106 = what2*x95;
   const double x107 = 2*what2;
   const double x108 = x100*x107;
   const double x109 = 2*what3*x106 - x101 - x104*x99 - x105*x99 + x106*x99 + x108 + x47*x92 + x50*x92 - x91*x93 - x94*x95 - x97 - x98*x99;
   const double x110 = ctrl_d1*ctrl_m1*x45 + ctrl_m2*x46 + ctrl_m3*x46 + x109 + x44 + x49 + x51 + x89;
   const double x111 = -plant_d1*plant_g*plant_m1*sin_q1 - q1dot*x36 + q3dot*x29*x39 - q3dot*x36 + x110 - x14*x17 + x16 - x17*x25 - x2*x34 + x2*x42 + x24 - x26 - x27 + x28*x29 + x29*x30 + x32 - x34*x4 - x38 + x4*x42 + x40;
   const double x112 = x10 - x9;
   const double x113 = x112 + x7;
   const double x114 = -x11 - x3 - x5 - x7;
   const double x115 = 1.0/(x11 - x12*x114*x114);
   const double x116 = x114*x12;
   const double x117 = -x112 - x113*x116;
   const double x118 = dist_on*(tau_load3 + x13*x20 - x21*x22);
   const double x119 = dist_on*(tau_load2 - x19*x20 - x21*x23);
   const double x120 = x111*x12;
   const double x121 = q1dot*q1dot;
   const double x122 = x121*x29;
   const double x123 = x121*x33;
   const double x124 = -x59;
   const double x125 = alpha2*(what1*x70 + what2*x69 + what3*x124 - xi2);
   const double x126 = x124*x87 + x69*x84 + x70*x81;
   const double x127 = -x125 + x126;
   const double x128 = what1*what1;
   const double x129 = x102*x128;
   const double x130 = x128*x95;
   const double x131 = x101 + x129*x47 + x129*x50 - x130 + x97;
   const double x132 = -x108 + x127 + x131 - x44 - x49 - x51;
   const double x133 = -x114*x120 + x119 + x122 - x123*x2 - x123*x4 + x132 + x15 + x26 + x27 - x32 + x38 - x40;
   const double x134 = alpha3*(what1*x60 + what2*x124 + what3*x58 - xi3);
   const double x135 = x124*x84 + x58*x87 + x60*x81;
   const double x136 = -x134 + x135;
   const double x137 = what1*x96;
   const double x138 = -x107*x137 + x128*x96 + x130 + x90*x96;
   const double x139 = x136 + x138 + x44;
   const double x140 = (-x113*x120 - x115*x117*x133 + x118 - x121*x31 - x122 + x139 + x16 - x28*x31 + x31*x41)*1.0/(x10 - x115*x117*x117 - x12*x113*x113);
   const double x141 = -x115*x117*x140 + x115*x133;
   const double x142 = -q1 - x80;
   const double x143 = x60*x60;
   const double x144 = x70*x70;
   const double x145 = x124*x124;
   const double x146 = 1.0/(2*x124*x60*x70 - x143*x69 - x144*x58 - x145*x77 + x58*x69*x77);
   const double x147 = x124*x70 - x60*x69;
   const double x148 = x124*x60 - x58*x70;
   const double x149 = ctrl_m3*ctrl_m3;
   const double x150 = ctrl_d3*x149;
   const double x151 = x150*x66;
   const double x152 = x149*x56;
   const double x153 = ctrl_l2*x152;
   const double x154 = x153*x61;
   const double x155 = sin_qhat3*x153;
   const double x156 = x155*x52;
   const double x157 = ctrl_I3*x62 + ctrl_I3*x63 + x154 + x156 + x57*x62;
   const double x158 = -ctrl_I2*x53 - sin_qhat3*x151*x61 - x151*x52 + x157 - x53*x65 - x55*x62;
   const double x159 = ctrl_I2*ctrl_I3;
   const double x160 = ctrl_I1*ctrl_I2;
   const double x161 = ctrl_I1*ctrl_I3;
   const double x162 = ctrl_I1*x57;
   const double x163 = ctrl_I2*x57;
   const double x164 = ctrl_I3*x65;
   const double x165 = ctrl_I3*x67;
   const double x166 = x152*x66;
   const double x167 = ctrl_I1*x166;
   const double x168 = x152*x72;
   const double x169 = ctrl_I2*x168;
   const double x170 = x64*x72*(ctrl_m2*ctrl_m2);
   const double x171 = ctrl_I3*x170;
   const double x172 = x66*x72;
   const double x173 = x149*x172;
   const double x174 = ctrl_I3*x173;
   const double x175 = x172*x56*(ctrl_m3*ctrl_m3*ctrl_m3);
   const double x176 = x57*x65;
   const double x177 = ctrl_I3*x73;
   const double x178 = cos_qhat2*cos_qhat2;
   const double x179 = 2*x178*x50;
   const double x180 = sin_qhat3*sin_qhat3;
   const double x181 = sin_qhat2_m_qhat3*sin_qhat2_m_qhat3;
   const double x182 = cos_qhat2*sin_qhat2_m_qhat3;
   const double x183 = ctrl_d2*x73;
   const double x184 = x182*x183;
   const double x185 = x170*x178;
   const double x186 = x166*x180;
   const double x187 = x168*x181;
   const double x188 = 1.0/(ctrl_I1*x159 - ctrl_d2*x177*x179 - 2*sin_qhat3*x175*x182 - 2*x153*x178*x183 - 2*x155*x184 + x159*x71 + x159*x73 + x159*x74 + x160*x57 + x161*x65 + x161*x67 + x162*x65 + x163*x71 + x163*x73 + x164*x71 + x164*x74 + x165*x71 + x165*x73 + x166*x71 + x166*x73 - x167*x180 + x167 + x168*x65 - x169*x181 + x169 + x170*x57 - x171*x178 + x171 - x174*x178 + x174 - x175*x178 - x175*x180 - x175*x181 + x175 + x176*x71 - x185*x57 - x186*x71 - x186*x73 - x187*x65);
   const double x189 = x134*x188;
   const double x190 = x159 + x163 + x164 + x165 + x166 + x176 - x186;
   const double x191 = x188*x78;
   const double x192 = x157 + x190;
   const double x193 = x125*x188;
   const double x194 = x158*x189 + x190*x191 + x192*x193;
   const double x195 = -q2 - x83;
   const double x196 = -x124*x77 + x60*x70;
   const double x197 = ctrl_I3*x71 + ctrl_I3*x74 + x161 + x162 + x168 + x177 - x187 + x57*x71 + x57*x73;
   const double x198 = ctrl_l2*x150*x72;
   const double x199 = sin_qhat3*x198;
   const double x200 = x182*x198;
   const double x201 = x184*x43;
   const double x202 = -ctrl_I1*x55 + x158 + x197 - x199 - x200 - x201 - x55*x71 - x55*x73;
   const double x203 = x189*x202 + x191*x192 + x193*(ctrl_I3*x75 + ctrl_I3*x76 + 2*x154 + 2*x156 + x190 + x197 + x57*x75);
   const double x204 = -q3 - x86;
   const double x205 = x158*x191 + x189*(ctrl_I1*x65 + ctrl_I1*x67 - ctrl_I1*x68 + ctrl_I2*x71 + ctrl_I2*x73 + ctrl_I2*x74 + x160 + x170 - x173*x178 + x173 - x179*x183 - x185 + x197 - 2*x199 - 2*x200 - 2*x201 + x65*x71 + x65*x74 + x67*x71 + x67*x73 - x68*x71 - x68*x73) + x193*x202;
   const double x206 = x100 - x106 + x98;
   const double x207 = x104 + x105 + x206;
   const double x208 = what1*x102;
   const double x209 = x208*x47;
   const double x210 = x208*x50;
   const double x211 = what1*x95;
   const double x212 = -what2*x96 + x137;
   const double x213 = x211 + x212;
   dx[0] = q1dot;
   dx[1] = x111*x12 - x113*x12*x140 - x116*x141;
   dx[2] = q2dot;
   dx[3] = x141;
   dx[4] = q3dot;
   dx[5] = x140;
   dx[6] = -2*theta1*x142 - x79;
   dx[7] = hgo_uses_tauhat*x194 - x142*theta1*theta1 + x146*(x127*x148 + x136*x147 + x89*(-x145 + x58*x69));
   dx[8] = -2*theta2*x195 - x82;
   dx[9] = hgo_uses_tauhat*x203 + x146*(x127*(-x143 + x58*x77) + x136*x196 + x148*x89) - x195*theta2*theta2;
   dx[10] = -2*theta3*x204 - x85;
   dx[11] = hgo_uses_tauhat*x205 + x146*(x127*x196 + x136*(-x144 + x69*x77) + x147*x89) - x204*theta3*theta3;
   dx[12] = -what1*x207 + what2*(x100 + x209 + x210 - x211) + what3*x213 + x109 + x88;
   dx[13] = what1*(x207 - x209 - x210 + x211) - 3*what2*x100 - what3*x212 + x126 + x131;
   dx[14] = what1*(-x206 - x213) + what2*(x100 + x212) + x135 + x138;
   if (out) {
      out[0] = x110;
      out[1] = x132;
      out[2] = x139;
      out[3] = x24;
      out[4] = x119;
      out[5] = x118;
      out[6] = x194;
      out[7] = x203;
      out[8] = x205;
      out[9] = x78;
      out[10] = x125;
      out[11] = x134;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, xi1, xi2, xi3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dxi1, dxi2, dxi3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_hgo_do_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   (void)trig;
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1], plant_I3 = p->plant.I[2];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1], ctrl_m3 = p->ctrl.m[2];
   const double ctrl_l1 = p->ctrl.l[0], ctrl_l2 = p->ctrl.l[1];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1], ctrl_d3 = p->ctrl.d[2];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1], ctrl_I3 = p->ctrl.I[2];
   const double ctrl_g = p->ctrl.g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   const double friction_eps = p->friction_eps;
   const double kp1 = p->kp[0], kp2 = p->kp[1], kp3 = p->kp[2];
   const double kd1 = p->kd[0], kd2 = p->kd[1], kd3 = p->kd[2];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1], alpha3 = p->alpha[2];
   const double theta1 = p->theta[0], theta2 = p->theta[1], theta3 = p->theta[2];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1], friction_b3 = p->friction_b[2];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double friction_fc3 = p->friction_fc[2];
   const double tau_max1 = p->tau_max[0], tau_max2 = p->tau_max[1], tau_max3 = p->tau_max[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double qhat1 = state[6], what1 = state[7], qhat2 = state[8], what2 = state[9], qhat3 = state[10];
   const double what3 = state[11], xi1 = state[12], xi2 = state[13], xi3 = state[14];
   const double q1d = ref[0], q2d = ref[1], q3d = ref[2], q1d_dot = ref[3], q2d_dot = ref[4], q3d_dot = ref[5];
   const double q1d_ddot = ref[6], q2d_ddot = ref[7], q3d_ddot = ref[8];
   double q1_del1, q1_del2, q2_del1, q2_del2, q3_del1, q3_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
      q3_del1 = qdel[4];
      q3_del2 = qdel[5];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
      q3_del1 = state[4] - p->r[2][0] * state[5];
      q3_del2 = state[4] - p->r[2][1] * state[5];
   }
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double sin_qhat1 = sin(qhat1);
   const double cos_qhat1 = cos(qhat1);
   const double sin_qhat2 = sin(qhat2);
   const double cos_qhat2 = cos(qhat2);
   const double sin_qhat3 = sin(qhat3);
   const double cos_qhat3 = cos(qhat3);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const double x0 = plant_l1*plant_l1;
   const double x1 = cos_q2*plant_l1;
   const double x2 = plant_d2*plant_m2;
   const double x3 = x1*x2;
   const double x4 = plant_l2*plant_m3;
   const double x5 = x1*x4;
   const double x6 = plant_d3*plant_l1*plant_m3;
   const double x7 = sin_q2_m_q3*x6;
   const double x8 = plant_d3*x4;
   const double x9 = sin_q3*x8;
   const double x10 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x11 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + x10 - 2*x9;
   const double x12 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x11 + 2*x3 + 2*x5 + 2*x7);
   const double x13 = cos_q1_m_q2_p_q3*plant_d3;
   const double x14 = plant_g*plant_m3;
   const double x15 = x13*x14;
   const double x16 = ctrl_d3*ctrl_m3;
   const double x17 = cos_qhat1_m_qhat2_p_qhat3*ctrl_g*x16;
   const double x18 = ctrl_d2*ctrl_m2;
   const double x19 = ctrl_g*sin_qhat1_m_qhat2;
   const double x20 = x18*x19;
   const double x21 = ctrl_l2*ctrl_m3;
   const double x22 = x19*x21;
   const double x23 = ctrl_l1*sin_qhat2_m_qhat3;
   const double x24 = x16*x23;
   const double x25 = ctrl_d3*x21;
   const double x26 = sin_qhat3*x25;
   const double x27 = ctrl_d3*ctrl_d3;
   const double x28 = ctrl_m3*x27;
   const double x29 = ctrl_I3 + x28;
   const double x30 = -x26 + x29;
   const double x31 = x24 + x30;
   const double x32 = cos_qhat2*ctrl_l1;
   const double x33 = x18*x32;
   const double x34 = x21*x32;
   const double x35 = ctrl_d2*ctrl_d2;
   const double x36 = ctrl_m2*x35;
   const double x37 = ctrl_l2*ctrl_l2;
   const double x38 = ctrl_m3*x37;
   const double x39 = 2*x26;
   const double x40 = ctrl_I2 + x29 + x36 + x38 - x39;
   const double x41 = -x24 - x33 - x34 - x40;
   const double x42 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x43 = ctrl_l1*ctrl_l1;
   const double x44 = ctrl_m2*x43;
   const double x45 = ctrl_m3*x43;
   const double x46 = 2*x33;
   const double x47 = 2*x34;
   const double x48 = ctrl_I1 + 2*x24 + x40 + x42 + x44 + x45 + x46 + x47;
   const double x49 = alpha1*(what1*x48 + what2*x41 + what3*x31 - xi1);
   const double x50 = -x49;
   const double x51 = ctrl_g*sin_qhat1;
   const double x52 = ctrl_d1*ctrl_m1*x51;
   const double x53 = ctrl_l1*x51;
   const double x54 = ctrl_m2*x53;
   const double x55 = ctrl_m3*x53;
   const double x56 = -what1;
   const double x57 = -qhat1;
   const double x58 = -kd1*(-q1d_dot - x56) - kp1*(-q1d - x57) + q1d_ddot;
   const double x59 = -what2;
   const double x60 = -qhat2;
   const double x61 = -kd2*(-q2d_dot - x59) - kp2*(-q2d - x60) + q2d_ddot;
   const double x62 = -what3;
   const double x63 = -qhat3;
   const double x64 = -kd3*(-q3d_dot - x62) - kp3*(-q3d - x63) + q3d_ddot;
   const double x65 = what2*what2;
   const double x66 = ctrl_l1*x65;
   const double x67 = sin_qhat2*x66;
   const double x68 = cos_qhat2_m_qhat3*x16;
   const double x69 = what3*what3;
   const double x70 = ctrl_l1*x68;
   const double x71 = what3*x70;
   const double x72 = 2*what1;
   const double x73 = ctrl_l1*sin_qhat2;
   const double x74 = what2*x73;
   const double x75 = x18*x74;
   const double x76 = x21*x74;
   const double x77 = what2*x70;
   const double x78 = cos_qhat3*x25;
   const double x79 = x69*x78;
   const double x80 = what3*x78;
   const double x81 = x72*x80;
   const double x82 = what2*x80;
   const double x83 = 2*x82;
   const double x84 = -x79 - x81 + x83;
   const double x85 = 2*what3*x77 + x18*x67 + x21*x67 - x66*x68 - x69*x70 - x71*x72 - x72*x75 - x72*x76 + x72*x77 + x84;
   const double x86 = fmin(fmax(x17 + x20 + x22 + x31*x64 + x41*x61 + x48*x58 + x50 + x52 + x54 + x55 + x85, -tau_max1), tau_max1);
   const double x87 = -x86;
   const double x88 = plant_l1*sin_q1;
   const double x89 = plant_l2*sin_q1_m_q2;
   const double x90 = x13 + x89;
   const double x91 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x92 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x93 = plant_d3*sin_q1_m_q2_p_q3;
   const double x94 = cos_q1_m_q2*plant_l2 - x93;
   const double x95 = tau_load1 + x91*(x88 + x90) + x92*(cos_q1*plant_l1 + x94);
   const double x96 = plant_g*plant_m2;
   const double x97 = q2dot*q2dot;
   const double x98 = plant_l1*sin_q2;
   const double x99 = x97*x98;
   const double x100 = q3dot*q3dot;
   const double x101 = cos_q2_m_q3*x6;
   const double x102 = 2*q2dot;
   const double x103 = x101*x102;
   const double x104 = 1.0/friction_eps;
   const double x105 = cos_q3*x8;
   const double x106 = q3dot*x105;
   const double x107 = plant_d2*sin_q1_m_q2*x96 - 2*q1dot*x106 - x100*x105 + x102*x106 + x14*x89;
   const double x108 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q3dot + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x100 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x97 + dist_on*x95 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - q1dot*x103 - q3dot*x103 - x107 - x14*x88 - x15 - x2*x99 - x4*x99 - x87 - x88*x96 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x104)
   ));
   const double x109 = x10 - x9;
   const double x110 = x109 + x7;
   const double x111 = -x11 - x3 - x5 - x7;
   const double x112 = 1.0/(x11 - x12*x111*x111);
   const double x113 = x111*x12;
   const double x114 = -x109 - x110*x113;
   const double x115 = -x30;
   const double x116 = alpha3*(what1*x31 + what2*x115 + what3*x29 - xi3);
   const double x117 = what1*what1;
   const double x118 = what1*x78;
   const double x119 = x117*x70;
   const double x120 = x119 + x17;
   const double x121 = -2*what2*x118 + x117*x78 + x120 + x65*x78;
   const double x122 = fmin(fmax(x115*x61 - x116 + x121 + x29*x64 + x31*x58, -tau_max3), tau_max3);
   const double x123 = -x122;
   const double x124 = tau_load3 + x13*x91 - x92*x93;
   const double x125 = -x17;
   const double x126 = x117*x73;
   const double x127 = x126*x18;
   const double x128 = x126*x21;
   const double x129 = alpha2*(what1*x41 + what2*x40 + what3*x115 - xi2);
   const double x130 = fmin(fmax(x115*x64 - x119 + x125 + x127 + x128 - x129 - x20 - x22 + x40*x61 + x41*x58 + x79 + x81 - x83, -tau_max2), tau_max2);
   const double x131 = dist_on*(tau_load2 - x90*x91 - x92*x94);
   const double x132 = x108*x12;
   const double x133 = q1dot*q1dot;
   const double x134 = x133*x98;
   const double x135 = x101*x133 + x15;
   const double x136 = -friction_b2*q2dot + x107 - x111*x132 + x130 + x131 - x134*x2 - x134*x4 + x135 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x104)
   ));
   const double x137 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x124 - friction_b3*q3dot - x105*x133 - x105*x97 - x110*x132 - x112*x114*x136 - x123 - x135 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x104)
   )))*1.0/(x10 - x112*x114*x114 - x12*x110*x110);
   const double x138 = -x112*x114*x137 + x112*x136;
   const double x139 = -q1 - x57;
   const double x140 = x31*x31;
   const double x141 = x41*x41;
   const double x142 = x115*x115;
   const double x143 = 1.0/(2*x115*x31*x41 - x140*x40 - x141*x29 - x142*x48 + x29*x40*x48);
   const double x144 = x115*x41 - x31*x40;
   const double x145 = -x121 - x123;
   const double x146 = x115*x31 - x29*x41;
   const double x147 = x130 + x20 + x22;
   const double x148 = x120 - x127 - x128 + x147 + x84;
   const double x149 = x17 + x20 + x22 + x52 + x54 + x55 + x87;
   const double x150 = -x149 - x85;
   const double x151 = ctrl_m3*ctrl_m3;
   const double x152 = ctrl_d3*x151;
   const double x153 = x152*x37;
   const double x154 = x151*x27;
   const double x155 = ctrl_l2*x154;
   const double x156 = x155*x32;
   const double x157 = sin_qhat3*x155;
   const double x158 = x157*x23;
   const double x159 = ctrl_I3*x33 + ctrl_I3*x34 + x156 + x158 + x28*x33;
   const double x160 = -ctrl_I2*x24 - sin_qhat3*x153*x32 - x153*x23 + x159 - x24*x36 - x26*x33;
   const double x161 = ctrl_I2*ctrl_I3;
   const double x162 = ctrl_I1*ctrl_I2;
   const double x163 = ctrl_I1*ctrl_I3;
   const double x164 = ctrl_I1*x28;
   const double x165 = ctrl_I2*x28;
   const double x166 = ctrl_I3*x36;
   const double x167 = ctrl_I3*x38;
   const double x168 = x154*x37;
   const double x169 = ctrl_I1*x168;
   const double x170 = x154*x43;
   const double x171 = ctrl_I2*x170;
   const double x172 = x35*x43*(ctrl_m2*ctrl_m2);
   const double x173 = ctrl_I3*x172;
   const double x174 = x37*x43;
   const double x175 = x151*x174;
   const double x176 = ctrl_I3*x175;
   const double x177 = x174*x27*(ctrl_m3*ctrl_m3*ctrl_m3);
   const double x178 = x28*x36;
   const double x179 = ctrl_I3*x44;
   const double x180 = cos_qhat2*cos_qhat2;
   const double x181 = 2*x180*x21;
   const double x182 = sin_qhat3*sin_qhat3;
   const double x183 = sin_qhat2_m_qhat3*sin_qhat2_m_qhat3;
   const double x184 = cos_qhat2*sin_qhat2_m_qhat3;
   const double x185 = ctrl_d2*x44;
   const double x186 = x184*x185;
   const double x187 = x172*x180;
   const double x188 = x168*x182;
   const double x189 = x170*x183;
   const double x190 = 1.0/(ctrl_I1*x161 - ctrl_d2*x179*x181 - 2*sin_qhat3*x177*x184 - 2*x155*x180*x185 - 2*x157*x186 + x161*x42 + x161*x44 + x161*x45 + x162*x28 + x163*x36 + x163*x38 + x164*x36 + x165*x42 + x165*x44 + x166*x42 + x166*x45 + x167*x42 + x167*x44 + x168*x42 + x168*x44 - x169*x182 + x169 + x170*x36 - x171*x183 + x171 + x172*x28 - x173*x180 + x173 - x176*x180 + x176 - x177*x180 - x177*x182 - x177*x183 + x177 + x178*x42 - x187*x28 - x188*x42 - x188*x44 - x189*x36);
   const double x191 = x116*x190;
   const double x192 = x161 + x165 + x166 + x167 + x168 + x178 - x188;
   const double x193 = x190*x49;
   const double x194 = x159 + x192;
   const double x195 = x129*x190;
   const double x196 = x160*x191 + x192*x193 + x194*x195;
   const double x197 = -q2 - x60;
   const double x198 = -x115*x48 + x31*x41;
   const double x199 = ctrl_I3*x42 + ctrl_I3*x45 + x163 + x164 + x170 + x179 - x189 + x28*x42 + x28*x44;
   const double x200 = ctrl_l2*x152*x43;
   const double x201 = sin_qhat3*x200;
   const double x202 = x184*x200;
   const double x203 = x16*x186;
   const double x204 = -ctrl_I1*x26 + x160 + x199 - x201 - x202 - x203 - x26*x42 - x26*x44;
   const double x205 = x191*x204 + x193*x194 + x195*(ctrl_I3*x46 + ctrl_I3*x47 + 2*x156 + 2*x158 + x192 + x199 + x28*x46);
   const double x206 = -q3 - x63;
   const double x207 = x160*x193 + x191*(ctrl_I1*x36 + ctrl_I1*x38 - ctrl_I1*x39 + ctrl_I2*x42 + ctrl_I2*x44 + ctrl_I2*x45 + x162 + x172 - x175*x180 + x175 - x181*x185 - x187 + x199 - 2*x201 - 2*x202 - 2*x203 + x36*x42 + x36*x45 + x38*x42 + x38*x44 - x39*x42 - x39*x44) + x195*x204;
   const double x208 = x71 - x77 + x80;
   const double x209 = x208 + x75 + x76;
   const double x210 = what1*x73;
   const double x211 = x18*x210;
   const double x212 = x21*x210;
   const double x213 = what1*x70;
   const double x214 = -what2*x78 + x118;
   const double x215 = x213 + x214;
   dx[0] = q1dot;
   dx[1] = x108*x12 - x110*x12*x137 - x113*x138;
   dx[2] = q2dot;
   dx[3] = x138;
   dx[4] = q3dot;
   dx[5] = x137;
   dx[6] = -2*theta1*x139 - x56;
   dx[7] = hgo_uses_tauhat*x196 - x139*theta1*theta1 + x143*(x144*x145 + x146*x148 + x150*(-x142 + x29*x40));
   dx[8] = -2*theta2*x197 - x59;
   dx[9] = hgo_uses_tauhat*x205 + x143*(x145*x198 + x146*x150 + x148*(-x140 + x29*x48)) - x197*theta2*theta2;
   dx[10] = -2*theta3*x206 - x62;
   dx[11] = hgo_uses_tauhat*x207 + x143*(x144*x150 + x145*(-x141 + x40*x48) + x148*x198) - x206*theta3*theta3;
   dx[12] = -what1*x209 + what2*(x211 + x212 - x213 + x80) + what3*x215 - x149 - x50;
   dx[13] = what1*(x209 - x211 - x212 + x213) - what3*x214 + x129 + x147 + x17 - x82;
   dx[14] = what1*(-x208 - x215) + what2*(x214 + x80) + x116 + x122 + x125;
   if (out) {
      out[0] = x86;
      out[1] = x130;
      out[2] = x122;
      out[3] = dist_on*x95;
      out[4] = x131;
      out[5] = dist_on*x124;
      out[6] = x196;
      out[7] = x205;
      out[8] = x207;
      out[9] = x49;
      out[10] = x129;
      out[11] = x116;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}
