/* Model exo3 (hip, knee and ankle: the paper's leg with a Winter-scaled foot) of models/exo3.toml: model kernels and closed loops.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#include <math.h>

#include "exo3_kernels.h"

/* sin, cos of ref_freq_i t per joint: the trig input of the closed loops
 *   in[0]: 
 *   out[6]: sin(ref_freq1*t), cos(ref_freq1*t), sin(ref_freq2*t), cos(ref_freq2*t), sin(ref_freq3*t), cos(ref_freq3*t)
 */
void exo3_reference_trig(double t, const void * params, double * out)
{
   const exo3_params *p = (const exo3_params *)params;
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1], ref_freq3 = p->ref_freq[2];
   const double sin_ref_freq1t = sin(ref_freq1*t);
   const double cos_ref_freq1t = cos(ref_freq1*t);
   const double sin_ref_freq2t = sin(ref_freq2*t);
   const double cos_ref_freq2t = cos(ref_freq2*t);
   const double sin_ref_freq3t = sin(ref_freq3*t);
   const double cos_ref_freq3t = cos(ref_freq3*t);
   out[0] = sin_ref_freq1t;
   out[1] = cos_ref_freq1t;
   out[2] = sin_ref_freq2t;
   out[3] = cos_ref_freq2t;
   out[4] = sin_ref_freq3t;
   out[5] = cos_ref_freq3t;
}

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

/* plant Jacobians A = df/dx + dg/dx tau (2n x 2n) and B = g (2n x n), row-major, of xdot = f(x) + g(x) tau with the plant's friction (eq. 1-4, section 10.4)
 *   in[9]: q1, qdot1, q2, qdot2, q3, qdot3, tau1, tau2, tau3
 *   out[54]: A11, A12, A13, A14, A15, A16, A21, A22, A23, A24, A25, A26, A31, A32, A33, A34, A35, A36, A41, A42, A43, A44, A45, A46, A51, A52, A53, A54, A55, A56, A61, A62, A63, A64, A65, A66, B11, B12, B13, B21, B22, B23, B31, B32, B33, B41, B42, B43, B51, B52, B53, B61, B62, B63
 */
void exo3_lagrangian_linearize(const double * in, const void * params, double * out)
{
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1], plant_I3 = p->plant.I[2];
   const double plant_g = p->plant.g;
   const double friction_eps = p->friction_eps;
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1], friction_b3 = p->friction_b[2];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double friction_fc3 = p->friction_fc[2];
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
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x0 = cos_q1*plant_g;
   const double x1 = plant_d1*plant_m1;
   const double x2 = plant_l1*plant_m2;
   const double x3 = plant_g*plant_m3;
   const double x4 = plant_l1*x3;
   const double x5 = plant_d3*x3;
   const double x6 = sin_q1_m_q2_p_q3*x5;
   const double x7 = -x6;
   const double x8 = plant_d2*plant_g*plant_m2;
   const double x9 = cos_q1_m_q2*x8;
   const double x10 = plant_l2*x3;
   const double x11 = cos_q1_m_q2*x10;
   const double x12 = x11 + x7 + x9;
   const double x13 = -cos_q1*x4 - x0*x1 - x0*x2 - x12;
   const double x14 = plant_l1*plant_l1;
   const double x15 = plant_d2*x2;
   const double x16 = cos_q2*x15;
   const double x17 = plant_l1*plant_m3;
   const double x18 = plant_l2*x17;
   const double x19 = cos_q2*x18;
   const double x20 = plant_d3*x17;
   const double x21 = sin_q2_m_q3*x20;
   const double x22 = 2*x21;
   const double x23 = plant_d3*plant_l2*plant_m3;
   const double x24 = sin_q3*x23;
   const double x25 = 2*x24;
   const double x26 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x27 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - x25 + x26;
   const double x28 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x14 + plant_m3*x14 + 2*x16 + 2*x19 + x22 + x27);
   const double x29 = -x24 + x26;
   const double x30 = x21 + x29;
   const double x31 = -x16 - x19 - x21 - x27;
   const double x32 = x27 - x28*x31*x31;
   const double x33 = 1.0/x32;
   const double x34 = x28*x30;
   const double x35 = -x29 - x31*x34;
   const double x36 = x35*x35;
   const double x37 = 1.0/(x26 - x28*x30*x30 - x33*x36);
   const double x38 = x13*x28;
   const double x39 = x12 - x31*x38;
   const double x40 = x37*(-x30*x38 - x33*x35*x39 - x7);
   const double x41 = x33*x35;
   const double x42 = x33*x39 - x40*x41;
   const double x43 = x28*x31;
   const double x44 = friction_fc1 == 0;
   const double x45 = 1.0/friction_eps;
   const double x46 = tanh(qdot1*x45);
   const double x47 = cos_q2_m_q3*x20;
   const double x48 = 2*x47;
   const double x49 = qdot2*x48;
   const double x50 = qdot3*x48 - x49;
   const double x51 = cos_q3*x23;
   const double x52 = 2*x51;
   const double x53 = qdot3*x52;
   const double x54 = sin_q2*x15;
   const double x55 = 2*x54;
   const double x56 = sin_q2*x18;
   const double x57 = 2*x56;
   const double x58 = qdot2*x55 + qdot2*x57 + x53;
   const double x59 = -friction_b1 + x50 + x58 - ((x44) ? (
      0
   )
   : (
      friction_fc1*x45*(1 - (x46*x46))
   ));
   const double x60 = qdot1*x48;
   const double x61 = qdot1*x55;
   const double x62 = qdot1*x57;
   const double x63 = x28*x59;
   const double x64 = -x31*x63 - x53 + x60 - x61 - x62;
   const double x65 = qdot2*x52;
   const double x66 = qdot1*x52;
   const double x67 = -x65 + x66;
   const double x68 = x37*(-x30*x63 - x33*x35*x64 - x60 - x67);
   const double x69 = x33*x64 - x41*x68;
   const double x70 = qdot2*qdot2;
   const double x71 = x21*x70;
   const double x72 = qdot3*qdot3;
   const double x73 = x21*x72;
   const double x74 = qdot1*x22;
   const double x75 = qdot2*x74;
   const double x76 = qdot3*x74;
   const double x77 = qdot2*qdot3;
   const double x78 = x22*x77;
   const double x79 = cos_q1_m_q2_p_q3*x5;
   const double x80 = qdot1*qdot1;
   const double x81 = x47*x80;
   const double x82 = friction_fc3 == 0;
   const double x83 = tanh(qdot3*x45);
   const double x84 = plant_g*sin_q1;
   const double x85 = sin_q1_m_q2*x8;
   const double x86 = sin_q1_m_q2*x10;
   const double x87 = qdot1*x53;
   const double x88 = qdot2*x53;
   const double x89 = x51*x72;
   const double x90 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*qdot1*qdot3 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x70 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x72 - friction_b1*qdot1 + 2*plant_d2*plant_l1*plant_m2*qdot1*qdot2*sin_q2 + 2*plant_l1*plant_l2*plant_m3*qdot1*qdot2*sin_q2 - qdot1*x49 - qdot3*x49 - sin_q1*x4 + tau1 - x1*x84 - x2*x84 - x54*x70 - x56*x70 - x79 - x85 - x86 + x87 - x88 + x89 - ((x44) ? (
      0
   )
   : (
      friction_fc1*x46
   ));
   const double x91 = x28*x90;
   const double x92 = friction_fc2 == 0;
   const double x93 = tanh(qdot2*x45);
   const double x94 = -friction_b2*qdot2 + tau2 - x31*x91 - x54*x80 - x56*x80 + x79 + x81 + x85 + x86 - x87 + x88 - x89 - ((x92) ? (
      0
   )
   : (
      friction_fc2*x93
   ));
   const double x95 = x37*(2*cos_q3*plant_d3*plant_l2*plant_m3*qdot1*qdot2 - friction_b3*qdot3 + tau3 - x30*x91 - x33*x35*x94 - x51*x70 - x51*x80 - x79 - x81 - ((x82) ? (
      0
   )
   : (
      friction_fc3*x83
   )));
   const double x96 = -x47 + x54 + x56;
   const double x97 = x33*x94 - x41*x95;
   const double x98 = x28*x90 - x34*x95 - x43*x97;
   const double x99 = 2*cos_q2*plant_d2*plant_l1*plant_m2*qdot1*qdot2 + 2*cos_q2*plant_l1*plant_l2*plant_m3*qdot1*qdot2 + x11 - x16*x70 - x19*x70 - x47*x95 - x6 - x71 - x73 + x75 - x76 + x78 + x9 - x96*x97 - x98*(x48 - x55 - x57);
   const double x100 = x28*x99;
   const double x101 = x21*x80;
   const double x102 = -x100*x31 - x101 - x12 - x16*x80 - x19*x80 - x96*x98;
   const double x103 = -x101 + x6;
   const double x104 = x37*(-x100*x30 - x102*x33*x35 - x103 - x47*x98);
   const double x105 = x102*x33 - x104*x41;
   const double x106 = x50 + x60;
   const double x107 = -x106 - x58 + x61 + x62;
   const double x108 = x107*x28;
   const double x109 = -friction_b2 - x108*x31 + x53 - ((x92) ? (
      0
   )
   : (
      friction_fc2*x45*(1 - (x93*x93))
   ));
   const double x110 = x37*(-x108*x30 - x109*x33*x35 - x65 + x66);
   const double x111 = x109*x33 - x110*x41;
   const double x112 = x24*x72;
   const double x113 = qdot1*qdot3*x25;
   const double x114 = x25*x77;
   const double x115 = -x47 - x51;
   const double x116 = x47 + x52;
   const double x117 = -x112 - x113 + x114 - x115*x95 - x116*x97 - x7 + x71 + x73 - x75 + x76 - x78 - x98*(-x48 - x52);
   const double x118 = x117*x28;
   const double x119 = 2*cos_q3*plant_d3*plant_l2*plant_m3*x97 - x103 + x112 + x113 - x114 - x116*x98 - x118*x31 - x51*x95;
   const double x120 = x37*(plant_d3*plant_l2*plant_m3*sin_q3*x70 + plant_d3*plant_l2*plant_m3*sin_q3*x80 - qdot1*qdot2*x25 - x101 - x115*x98 - x118*x30 - x119*x33*x35 - x51*x97 - x7);
   const double x121 = x119*x33 - x120*x41;
   const double x122 = x53 + x67;
   const double x123 = x106 + x122;
   const double x124 = x123*x28;
   const double x125 = -x122 - x124*x31;
   const double x126 = x37*(-friction_b3 - x124*x30 - x125*x33*x35 - ((x82) ? (
      0
   )
   : (
      friction_fc3*x45*(1 - (x83*x83))
   )));
   const double x127 = x125*x33 - x126*x41;
   const double x128 = x33*x43;
   const double x129 = x128*x35;
   const double x130 = x37*(x129 - x34);
   const double x131 = -x128 - x130*x41;
   const double x132 = x33 + x36*x37*1.0/(x32*x32);
   const double x133 = -x37*x41;
   out[0] = 0;
   out[1] = 1;
   out[2] = 0;
   out[3] = 0;
   out[4] = 0;
   out[5] = 0;
   out[6] = x13*x28 - x34*x40 - x42*x43;
   out[7] = x28*x59 - x34*x68 - x43*x69;
   out[8] = -x104*x34 - x105*x43 + x28*x99;
   out[9] = x107*x28 - x110*x34 - x111*x43;
   out[10] = x117*x28 - x120*x34 - x121*x43;
   out[11] = x123*x28 - x126*x34 - x127*x43;
   out[12] = 0;
   out[13] = 0;
   out[14] = 0;
   out[15] = 1;
   out[16] = 0;
   out[17] = 0;
   out[18] = x42;
   out[19] = x69;
   out[20] = x105;
   out[21] = x111;
   out[22] = x121;
   out[23] = x127;
   out[24] = 0;
   out[25] = 0;
   out[26] = 0;
   out[27] = 0;
   out[28] = 0;
   out[29] = 1;
   out[30] = x40;
   out[31] = x68;
   out[32] = x104;
   out[33] = x110;
   out[34] = x120;
   out[35] = x126;
   out[36] = 0;
   out[37] = 0;
   out[38] = 0;
   out[39] = -x130*x34 - x131*x43 + x28;
   out[40] = -x132*x43 + x28*x30*x33*x35*x37;
   out[41] = x129*x37 - x34*x37;
   out[42] = 0;
   out[43] = 0;
   out[44] = 0;
   out[45] = x131;
   out[46] = x132;
   out[47] = x133;
   out[48] = 0;
   out[49] = 0;
   out[50] = 0;
   out[51] = x130;
   out[52] = x133;
   out[53] = x37;
}

/* d tau_d/dx, n x 2n row-major, of J^T F + tau_load, F with the Taylor delay (eq. 6-9); the loops scale it by dist_on
 *   in[6]: q1, qdot1, q2, qdot2, q3, qdot3
 *   out[18]: Dtau_d11, Dtau_d12, Dtau_d13, Dtau_d14, Dtau_d15, Dtau_d16, Dtau_d21, Dtau_d22, Dtau_d23, Dtau_d24, Dtau_d25, Dtau_d26, Dtau_d31, Dtau_d32, Dtau_d33, Dtau_d34, Dtau_d35, Dtau_d36
 */
void exo3_lagrangian_tau_d_jacobian(const double * in, const void * params, double * out)
{
   const exo3_params *p = (const exo3_params *)params;
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d3 = p->plant.d[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double r11 = p->r[0][0], r12 = p->r[0][1], r21 = p->r[1][0], r22 = p->r[1][1], r31 = p->r[2][0];
   const double r32 = p->r[2][1];
   const double q1 = in[0], qdot1 = in[1], q2 = in[2], qdot2 = in[3], q3 = in[4], qdot3 = in[5];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double cos_q1_m_q2 = cos(q1 - q2);
   const double sin_q1_m_q2_p_q3 = sin(q1 - q2 + q3);
   const double cos_q1_m_q2_p_q3 = cos(q1 - q2 + q3);
   const double x0 = cos_q1_m_q2_p_q3*plant_d3;
   const double x1 = plant_l2*sin_q1_m_q2 + x0;
   const double x2 = plant_l1*sin_q1 + x1;
   const double x3 = k12*x2;
   const double x4 = plant_d3*sin_q1_m_q2_p_q3;
   const double x5 = cos_q1_m_q2*plant_l2 - x4;
   const double x6 = cos_q1*plant_l1 + x5;
   const double x7 = k11*x6;
   const double x8 = k12*(q1 - qdot1*r12) + k22*(q2 - qdot2*r22) + k32*(q3 - qdot3*r32);
   const double x9 = k11*(q1 - qdot1*r11) + k21*(q2 - qdot2*r21) + k31*(q3 - qdot3*r31);
   const double x10 = k21*x6;
   const double x11 = k22*x2;
   const double x12 = -x5;
   const double x13 = x1*x9 + x12*x8;
   const double x14 = x0*x9 + x4*x8;
   const double x15 = k11*x12;
   const double x16 = -x1;
   const double x17 = k12*x16;
   const double x18 = k21*x12;
   const double x19 = k22*x16;
   const double x20 = k31*x12;
   const double x21 = k32*x16;
   const double x22 = k22*x0;
   out[0] = -x2*x9 + x3 + x6*x8 + x7;
   out[1] = -r11*x7 - r12*x3;
   out[2] = x10 + x11 + x13;
   out[3] = -r21*x10 - r22*x11;
   out[4] = k31*x6 + k32*x2 - x14;
   out[5] = -k31*r31*x6 - k32*r32*x2;
   out[6] = x13 + x15 + x17;
   out[7] = -r11*x15 - r12*x17;
   out[8] = x16*x9 + x18 + x19 + x5*x8;
   out[9] = -r21*x18 - r22*x19;
   out[10] = x14 + x20 + x21;
   out[11] = -r31*x20 - r32*x21;
   out[12] = cos_q1_m_q2_p_q3*k12*plant_d3 - k11*x4 - x14;
   out[13] = k11*plant_d3*r11*sin_q1_m_q2_p_q3 - k12*r12*x0;
   out[14] = -k21*x4 + x14 + x22;
   out[15] = k21*plant_d3*r21*sin_q1_m_q2_p_q3 - r22*x22;
   out[16] = cos_q1_m_q2_p_q3*k32*plant_d3 - k31*x4 - x14;
   out[17] = k31*plant_d3*r31*sin_q1_m_q2_p_q3 - k32*r32*x0;
}

/* d(M(q) y)/dq (n x n), then d(C(q, qdot)^T qdot - G(q))/dx (n x 2n), row-major: the momentum DO's terms (section 10.1)
 *   in[9]: q1, qdot1, q2, qdot2, q3, qdot3, y1, y2, y3
 *   out[27]: DMy11, DMy12, DMy13, DMy21, DMy22, DMy23, DMy31, DMy32, DMy33, Dp11, Dp12, Dp13, Dp14, Dp15, Dp16, Dp21, Dp22, Dp23, Dp24, Dp25, Dp26, Dp31, Dp32, Dp33, Dp34, Dp35, Dp36
 */
void exo3_lagrangian_momentum_jacobian(const double * in, const void * params, double * out)
{
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_g = p->plant.g;
   const double q1 = in[0], qdot1 = in[1], q2 = in[2], qdot2 = in[3], q3 = in[4], qdot3 = in[5], y1 = in[6];
   const double y2 = in[7], y3 = in[8];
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
   const double x0 = plant_d3*plant_m3;
   const double x1 = plant_l1*x0;
   const double x2 = cos_q2_m_q3*x1;
   const double x3 = plant_l1*sin_q2;
   const double x4 = plant_d2*plant_m2;
   const double x5 = x3*x4;
   const double x6 = plant_l2*plant_m3;
   const double x7 = x3*x6;
   const double x8 = -x2 + x5 + x7;
   const double x9 = 2*x2;
   const double x10 = plant_d3*x6;
   const double x11 = cos_q3*x10;
   const double x12 = 2*x11;
   const double x13 = x12 + x2;
   const double x14 = x11 + x2;
   const double x15 = -x14;
   const double x16 = cos_q1*plant_g;
   const double x17 = plant_l1*x16;
   const double x18 = cos_q1_m_q2*plant_g;
   const double x19 = plant_g*sin_q1_m_q2_p_q3*x0;
   const double x20 = -x19;
   const double x21 = x18*x4 + x18*x6 + x20;
   const double x22 = qdot3*x11;
   const double x23 = -qdot2*x2 + qdot3*x2;
   const double x24 = qdot2*x5 + qdot2*x7 + x23;
   const double x25 = cos_q2*plant_l1;
   const double x26 = qdot2*x25;
   const double x27 = x26*x4;
   const double x28 = x26*x6;
   const double x29 = sin_q2_m_q3*x1;
   const double x30 = qdot2*x29;
   const double x31 = qdot3*x29;
   const double x32 = x30 - x31;
   const double x33 = qdot1*x25;
   const double x34 = qdot1*x29;
   const double x35 = x33*x4 + x33*x6 + x34;
   const double x36 = qdot1*x5;
   const double x37 = qdot1*x7;
   const double x38 = qdot1*x2;
   const double x39 = -qdot1*x8;
   const double x40 = sin_q3*x10;
   const double x41 = qdot3*x40;
   const double x42 = qdot2*x40;
   const double x43 = qdot1*x40;
   const double x44 = x34 + x42 - x43;
   const double x45 = qdot1*x15;
   const double x46 = qdot1*x11;
   const double x47 = x38 + x46;
   const double x48 = -x30 + x31;
   const double x49 = -x42 + x43;
   const double x50 = -x41;
   const double x51 = x34 + x48;
   const double x52 = -qdot2*x12 + x22;
   out[0] = 0;
   out[1] = x2*y3 + x8*y2 + y1*(-2*x5 - 2*x7 + x9);
   out[2] = x13*y2 + x15*y3 + y1*(-x12 - x9);
   out[3] = 0;
   out[4] = x8*y1;
   out[5] = x11*y3 - x12*y2 + x13*y1;
   out[6] = 0;
   out[7] = x2*y1;
   out[8] = x11*y2 + x15*y1;
   out[9] = -plant_d1*plant_m1*x16 - plant_m2*x17 - plant_m3*x17 - x21;
   out[10] = qdot2*x8 + qdot3*x14 - x22 - x24;
   out[11] = -qdot1*x31 + qdot1*(-x27 - x28 - x32) + qdot2*x35 + x21;
   out[12] = x36 + x37 - x38 + x39;
   out[13] = qdot1*(x32 + x41) + qdot2*(-x34 - x41) + qdot3*x44 + x19;
   out[14] = x45 + x47;
   out[15] = x21;
   out[16] = x24 - x36 - x37 + x38 + x39;
   out[17] = qdot1*(x27 + x28 - x35 - x48) - x21;
   out[18] = qdot1*x8;
   out[19] = qdot1*(x50 + x51) + qdot2*x41 + qdot3*x49 + x20;
   out[20] = qdot1*x14 - x46;
   out[21] = x19;
   out[22] = qdot1*x15 - x23 - x47 - x52;
   out[23] = qdot1*x51 - x19;
   out[24] = qdot1*x14 + x46 + x52;
   out[25] = qdot1*(-x44 - x48 - x50) + qdot2*(-x41 - x49) + x19;
   out[26] = qdot2*x11 + x45;
}

/* closed loop, the plant alone, tau = 0 (eq. 1)
 *   in[6]: q1, q1dot, q2, q2dot, q3, q3dot
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_passive_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1], plant_I3 = p->plant.I[2];
   const double plant_g = p->plant.g;
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1], ref_amp3 = p->ref_amp[2];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1], ref_freq3 = p->ref_freq[2];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1], ref_offset3 = p->ref_offset[2];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], trig4 = trig[4];
   const double trig5 = trig[5];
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
      out[12] = ref_amp1*trig0 + ref_offset1;
      out[13] = ref_amp1*ref_freq1*trig1;
      out[14] = ref_amp2*trig2 + ref_offset2;
      out[15] = ref_amp2*ref_freq2*trig3;
      out[16] = ref_amp3*trig4 + ref_offset3;
      out[17] = ref_amp3*ref_freq3*trig5;
   }
}

/* closed loop, with plant friction and actuator limit, the plant alone, tau = 0 (eq. 1)
 *   in[6]: q1, q1dot, q2, q2dot, q3, q3dot
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_passive_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1], plant_I3 = p->plant.I[2];
   const double plant_g = p->plant.g;
   const double friction_eps = p->friction_eps;
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1], ref_amp3 = p->ref_amp[2];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1], ref_freq3 = p->ref_freq[2];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1], ref_offset3 = p->ref_offset[2];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1], friction_b3 = p->friction_b[2];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double friction_fc3 = p->friction_fc[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], trig4 = trig[4];
   const double trig5 = trig[5];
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
      out[12] = ref_amp1*trig0 + ref_offset1;
      out[13] = ref_amp1*ref_freq1*trig1;
      out[14] = ref_amp2*trig2 + ref_offset2;
      out[15] = ref_amp2*ref_freq2*trig3;
      out[16] = ref_amp3*trig4 + ref_offset3;
      out[17] = ref_amp3*ref_freq3*trig5;
   }
}

/* closed loop, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, u1, u2, u3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, du1, du2, du3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_driven_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1], plant_I3 = p->plant.I[2];
   const double plant_g = p->plant.g;
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1], ref_amp3 = p->ref_amp[2];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1], ref_freq3 = p->ref_freq[2];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1], ref_offset3 = p->ref_offset[2];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double u1 = state[6], u2 = state[7], u3 = state[8];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], trig4 = trig[4];
   const double trig5 = trig[5];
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
      out[12] = ref_amp1*trig0 + ref_offset1;
      out[13] = ref_amp1*ref_freq1*trig1;
      out[14] = ref_amp2*trig2 + ref_offset2;
      out[15] = ref_amp2*ref_freq2*trig3;
      out[16] = ref_amp3*trig4 + ref_offset3;
      out[17] = ref_amp3*ref_freq3*trig5;
   }
}

/* closed loop, with plant friction and actuator limit, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, u1, u2, u3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, du1, du2, du3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_driven_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo3_params *p = (const exo3_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1], plant_I3 = p->plant.I[2];
   const double plant_g = p->plant.g;
   const double friction_eps = p->friction_eps;
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1], ref_amp3 = p->ref_amp[2];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1], ref_freq3 = p->ref_freq[2];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1], ref_offset3 = p->ref_offset[2];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1], friction_b3 = p->friction_b[2];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double friction_fc3 = p->friction_fc[2];
   const double tau_max1 = p->tau_max[0], tau_max2 = p->tau_max[1], tau_max3 = p->tau_max[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double u1 = state[6], u2 = state[7], u3 = state[8];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], trig4 = trig[4];
   const double trig5 = trig[5];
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
      out[12] = ref_amp1*trig0 + ref_offset1;
      out[13] = ref_amp1*ref_freq1*trig1;
      out[14] = ref_amp2*trig2 + ref_offset2;
      out[15] = ref_amp2*ref_freq2*trig3;
      out[16] = ref_amp3*trig4 + ref_offset3;
      out[17] = ref_amp3*ref_freq3*trig5;
   }
}

/* closed loop, section 6.1: flatness law (18-19) without DO
 *   in[6]: q1, q1dot, q2, q2dot, q3, q3dot
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_nominal_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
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
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1], ref_amp3 = p->ref_amp[2];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1], ref_freq3 = p->ref_freq[2];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1], ref_offset3 = p->ref_offset[2];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], trig4 = trig[4];
   const double trig5 = trig[5];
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
   const double x64 = sin_q2_m_q3*x56;
   const double x65 = sin_q3*x58;
   const double x66 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
   const double x67 = -x65 + x66;
   const double x68 = x64 + x67;
   const double x69 = ref_amp3*trig4;
   const double x70 = ref_amp3*ref_freq3*trig5;
   const double x71 = ref_offset3 + x69;
   const double x72 = -kd3*(q3dot - x70) - kp3*(q3 - x71) - x69*ref_freq3*ref_freq3;
   const double x73 = ref_amp2*trig2;
   const double x74 = ref_amp2*ref_freq2*trig3;
   const double x75 = ref_offset2 + x73;
   const double x76 = -kd2*(q2dot - x74) - kp2*(q2 - x75) - x73*ref_freq2*ref_freq2;
   const double x77 = cos_q2*ctrl_l1;
   const double x78 = x49*x77;
   const double x79 = x53*x77;
   const double x80 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x65 + x66;
   const double x81 = -x64 - x78 - x79 - x80;
   const double x82 = ref_amp1*trig0;
   const double x83 = ref_amp1*ref_freq1*trig1;
   const double x84 = ref_offset1 + x82;
   const double x85 = -kd1*(q1dot - x83) - kp1*(q1 - x84) - x82*ref_freq1*ref_freq1;
   const double x86 = ctrl_l1*ctrl_l1;
   const double x87 = ctrl_d1*ctrl_m1*x48 + ctrl_m2*x52 + ctrl_m3*x52 - x28*x57 - x30*x57 + x39*x57 - x41*x57 + x43*x57 + x47 + x49*x55 - x49*x62 + x51 + x53*x55 - x53*x62 + x54 - x60 + x61 - x63 + x68*x72 + x76*x81 + x85*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x86 + ctrl_m3*x86 + 2*x64 + 2*x78 + 2*x79 + x80);
   const double x88 = -plant_d1*plant_g*plant_m1*sin_q1 - x14*x17 + x16 - x17*x25 - x2*x34 + x2*x45 + x24 - x26 - x27 + x28*x29 + x29*x30 + x29*x41 + x32 - x34*x4 - x35*x36 - x36*x37 + x4*x45 - x40 + x42 + x87;
   const double x89 = x10 - x9;
   const double x90 = x7 + x89;
   const double x91 = -x11 - x3 - x5 - x7;
   const double x92 = 1.0/(x11 - x12*x91*x91);
   const double x93 = x12*x91;
   const double x94 = -x89 - x90*x93;
   const double x95 = dist_on*(tau_load3 + x13*x20 - x21*x22);
   const double x96 = dist_on*(tau_load2 - x19*x20 - x21*x23);
   const double x97 = x12*x88;
   const double x98 = q1dot*q1dot;
   const double x99 = x29*x98;
   const double x100 = sin_q2*x98;
   const double x101 = plant_l1*x100;
   const double x102 = ctrl_l1*x100;
   const double x103 = x57*x98;
   const double x104 = -x67;
   const double x105 = x102*x49 + x102*x53 - x103 + x104*x72 - x47 - x51 - x54 + x60 - x61 + x63 + x76*x80 + x81*x85;
   const double x106 = -x101*x2 - x101*x4 + x105 + x15 + x26 + x27 - x32 + x40 - x42 - x91*x97 + x96 + x99;
   const double x107 = x103 + x104*x76 + x28*x59 - x43*x59 + x47 + x59*x98 + x66*x72 + x68*x85;
   const double x108 = (-x106*x92*x94 + x107 + x16 - x28*x38 + x38*x43 - x38*x98 - x90*x97 + x95 - x99)*1.0/(x10 - x12*x90*x90 - x92*x94*x94);
   const double x109 = x106*x92 - x108*x92*x94;
   dx[0] = q1dot;
   dx[1] = -x108*x12*x90 - x109*x93 + x12*x88;
   dx[2] = q2dot;
   dx[3] = x109;
   dx[4] = q3dot;
   dx[5] = x108;
   if (out) {
      out[0] = x87;
      out[1] = x105;
      out[2] = x107;
      out[3] = x24;
      out[4] = x96;
      out[5] = x95;
      out[6] = 0;
      out[7] = 0;
      out[8] = 0;
      out[9] = 0;
      out[10] = 0;
      out[11] = 0;
      out[12] = x84;
      out[13] = x83;
      out[14] = x75;
      out[15] = x74;
      out[16] = x71;
      out[17] = x70;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.1: flatness law (18-19) without DO
 *   in[6]: q1, q1dot, q2, q2dot, q3, q3dot
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_nominal_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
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
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1], ref_amp3 = p->ref_amp[2];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1], ref_freq3 = p->ref_freq[2];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1], ref_offset3 = p->ref_offset[2];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1], friction_b3 = p->friction_b[2];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double friction_fc3 = p->friction_fc[2];
   const double tau_max1 = p->tau_max[0], tau_max2 = p->tau_max[1], tau_max3 = p->tau_max[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], trig4 = trig[4];
   const double trig5 = trig[5];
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
   const double x43 = sin_q2_m_q3*x28;
   const double x44 = sin_q3*x35;
   const double x45 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
   const double x46 = -x44 + x45;
   const double x47 = x43 + x46;
   const double x48 = ref_amp3*trig4;
   const double x49 = ref_amp3*ref_freq3*trig5;
   const double x50 = ref_offset3 + x48;
   const double x51 = -kd3*(q3dot - x49) - kp3*(q3 - x50) - x48*ref_freq3*ref_freq3;
   const double x52 = ref_amp2*trig2;
   const double x53 = ref_amp2*ref_freq2*trig3;
   const double x54 = ref_offset2 + x52;
   const double x55 = -kd2*(q2dot - x53) - kp2*(q2 - x54) - x52*ref_freq2*ref_freq2;
   const double x56 = cos_q2*ctrl_l1;
   const double x57 = x19*x56;
   const double x58 = x23*x56;
   const double x59 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x44 + x45;
   const double x60 = -x43 - x57 - x58 - x59;
   const double x61 = ref_amp1*trig0;
   const double x62 = ref_amp1*ref_freq1*trig1;
   const double x63 = ref_offset1 + x61;
   const double x64 = -kd1*(q1dot - x62) - kp1*(q1 - x63) - x61*ref_freq1*ref_freq1;
   const double x65 = ctrl_l1*ctrl_l1;
   const double x66 = fmin(fmax(ctrl_d1*ctrl_m1*x18 + ctrl_m2*x22 + ctrl_m3*x22 + x17 + x19*x27 - x19*x39 + x21 + x23*x27 - x23*x39 + x24 - x25*x29 + x29*x31 - x29*x33 + x29*x34 - x29*x40 - x37 + x38 - x42 + x47*x51 + x55*x60 + x64*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x65 + ctrl_m3*x65 + 2*x43 + 2*x57 + 2*x58 + x59), -tau_max1), tau_max1);
   const double x67 = plant_l1*sin_q1;
   const double x68 = plant_l2*sin_q1_m_q2;
   const double x69 = x13 + x68;
   const double x70 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x71 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x72 = plant_d3*sin_q1_m_q2_p_q3;
   const double x73 = cos_q1_m_q2*plant_l2 - x72;
   const double x74 = tau_load1 + x70*(x67 + x69) + x71*(cos_q1*plant_l1 + x73);
   const double x75 = plant_g*plant_m2;
   const double x76 = plant_l1*x26;
   const double x77 = cos_q2_m_q3*x6;
   const double x78 = x30*x77;
   const double x79 = 1.0/friction_eps;
   const double x80 = cos_q3*x8;
   const double x81 = q3dot*x80;
   const double x82 = plant_d2*sin_q1_m_q2*x75 + x14*x68 + x30*x81 - x32*x81 - x41*x8;
   const double x83 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q3dot + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x25 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x40 + dist_on*x74 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - q1dot*x78 - q3dot*x78 - x14*x67 - x15 - x2*x76 - x4*x76 + x66 - x67*x75 - x82 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x79)
   ));
   const double x84 = x10 - x9;
   const double x85 = x7 + x84;
   const double x86 = -x11 - x3 - x5 - x7;
   const double x87 = 1.0/(x11 - x12*x86*x86);
   const double x88 = x12*x86;
   const double x89 = -x84 - x85*x88;
   const double x90 = q1dot*q1dot;
   const double x91 = x29*x90;
   const double x92 = -x46;
   const double x93 = fmin(fmax(x17 + x25*x36 - x31*x36 + x36*x90 + x45*x51 + x47*x64 + x55*x92 + x91, -tau_max3), tau_max3);
   const double x94 = tau_load3 + x13*x70 - x71*x72;
   const double x95 = dist_on*(tau_load2 - x69*x70 - x71*x73);
   const double x96 = x12*x83;
   const double x97 = sin_q2*x90;
   const double x98 = plant_l1*x97;
   const double x99 = ctrl_l1*x97;
   const double x100 = fmin(fmax(-x17 + x19*x99 - x21 + x23*x99 - x24 + x37 - x38 + x42 + x51*x92 + x55*x59 + x60*x64 - x91, -tau_max2), tau_max2);
   const double x101 = x15 + x77*x90;
   const double x102 = -friction_b2*q2dot + x100 + x101 - x2*x98 - x4*x98 + x82 - x86*x96 + x95 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x79)
   ));
   const double x103 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x94 - friction_b3*q3dot - x101 - x102*x87*x89 - x25*x80 - x80*x90 - x85*x96 + x93 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x79)
   )))*1.0/(x10 - x12*x85*x85 - x87*x89*x89);
   const double x104 = x102*x87 - x103*x87*x89;
   dx[0] = q1dot;
   dx[1] = -x103*x12*x85 - x104*x88 + x12*x83;
   dx[2] = q2dot;
   dx[3] = x104;
   dx[4] = q3dot;
   dx[5] = x103;
   if (out) {
      out[0] = x66;
      out[1] = x100;
      out[2] = x93;
      out[3] = dist_on*x74;
      out[4] = x95;
      out[5] = dist_on*x94;
      out[6] = 0;
      out[7] = 0;
      out[8] = 0;
      out[9] = 0;
      out[10] = 0;
      out[11] = 0;
      out[12] = x63;
      out[13] = x62;
      out[14] = x54;
      out[15] = x53;
      out[16] = x50;
      out[17] = x49;
   }
}

/* closed loop, section 6.2: flatness law with DO (12), full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, z1, z2, z3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dz1, dz2, dz3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_do_full_state_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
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
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1], ref_amp3 = p->ref_amp[2];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1], ref_freq3 = p->ref_freq[2];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1], ref_offset3 = p->ref_offset[2];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double z1 = state[6], z2 = state[7], z3 = state[8];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], trig4 = trig[4];
   const double trig5 = trig[5];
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
   const double x69 = ref_amp3*ref_freq3*trig5;
   const double x70 = ref_amp3*trig4;
   const double x71 = ref_offset3 + x70;
   const double x72 = alpha3*q3dot + z3;
   const double x73 = x70*(ref_freq3*ref_freq3) + x72;
   const double x74 = -kd3*(q3dot - x69) - kp3*(q3 - x71) - x73;
   const double x75 = ref_amp2*ref_freq2*trig3;
   const double x76 = ref_amp2*trig2;
   const double x77 = ref_offset2 + x76;
   const double x78 = alpha2*q2dot + z2;
   const double x79 = x76*(ref_freq2*ref_freq2) + x78;
   const double x80 = -kd2*(q2dot - x75) - kp2*(q2 - x77) - x79;
   const double x81 = cos_q2*ctrl_l1;
   const double x82 = x49*x81;
   const double x83 = x53*x81;
   const double x84 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x65 + x66;
   const double x85 = -x64 - x82 - x83 - x84;
   const double x86 = ref_amp1*ref_freq1*trig1;
   const double x87 = ref_amp1*trig0;
   const double x88 = ref_offset1 + x87;
   const double x89 = alpha1*q1dot + z1;
   const double x90 = x87*(ref_freq1*ref_freq1) + x89;
   const double x91 = -kd1*(q1dot - x86) - kp1*(q1 - x88) - x90;
   const double x92 = ctrl_l1*ctrl_l1;
   const double x93 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x92 + ctrl_m3*x92 + 2*x64 + 2*x82 + 2*x83 + x84;
   const double x94 = ctrl_d1*ctrl_m1*x48 + ctrl_m2*x52 + ctrl_m3*x52 - x28*x57 - x30*x57 + x39*x57 - x41*x57 + x43*x57 + x47 + x49*x55 - x49*x62 + x51 + x53*x55 - x53*x62 + x54 - x60 + x61 - x63 + x68*x74 + x80*x85 + x91*x93;
   const double x95 = -plant_d1*plant_g*plant_m1*sin_q1 - x14*x17 + x16 - x17*x25 - x2*x34 + x2*x45 + x24 - x26 - x27 + x28*x29 + x29*x30 + x29*x41 + x32 - x34*x4 - x35*x36 - x36*x37 + x4*x45 - x40 + x42 + x94;
   const double x96 = x10 - x9;
   const double x97 = x7 + x96;
   const double x98 = -x11 - x3 - x5 - x7;
   const double x99 = 1.0/(x11 - x12*x98*x98);
   const double x100 = x12*x98;
   const double x101 = -x100*x97 - x96;
   const double x102 = dist_on*(tau_load3 + x13*x20 - x21*x22);
   const double x103 = dist_on*(tau_load2 - x19*x20 - x21*x23);
   const double x104 = x12*x95;
   const double x105 = q1dot*q1dot;
   const double x106 = x105*x29;
   const double x107 = sin_q2*x105;
   const double x108 = plant_l1*x107;
   const double x109 = ctrl_l1*x107;
   const double x110 = x105*x57;
   const double x111 = -x67;
   const double x112 = x109*x49 + x109*x53 - x110 + x111*x74 - x47 - x51 - x54 + x60 - x61 + x63 + x80*x84 + x85*x91;
   const double x113 = x103 - x104*x98 + x106 - x108*x2 - x108*x4 + x112 + x15 + x26 + x27 - x32 + x40 - x42;
   const double x114 = x105*x59 + x110 + x111*x80 + x28*x59 - x43*x59 + x47 + x66*x74 + x68*x91;
   const double x115 = (-x101*x113*x99 + x102 - x104*x97 - x105*x38 - x106 + x114 + x16 - x28*x38 + x38*x43)*1.0/(x10 - x12*x97*x97 - x99*x101*x101);
   const double x116 = -x101*x115*x99 + x113*x99;
   dx[0] = q1dot;
   dx[1] = -x100*x116 - x115*x12*x97 + x12*x95;
   dx[2] = q2dot;
   dx[3] = x116;
   dx[4] = q3dot;
   dx[5] = x115;
   dx[6] = -alpha1*x89 - alpha1*(-kd1*q1dot + kd1*ref_amp1*ref_freq1*trig1 - kp1*q1 + kp1*ref_amp1*trig0 + kp1*ref_offset1 - x90);
   dx[7] = -alpha2*x78 - alpha2*(-kd2*q2dot + kd2*ref_amp2*ref_freq2*trig3 - kp2*q2 + kp2*ref_amp2*trig2 + kp2*ref_offset2 - x79);
   dx[8] = -alpha3*x72 - alpha3*(-kd3*q3dot + kd3*ref_amp3*ref_freq3*trig5 - kp3*q3 + kp3*ref_amp3*trig4 + kp3*ref_offset3 - x73);
   if (out) {
      out[0] = x94;
      out[1] = x112;
      out[2] = x114;
      out[3] = x24;
      out[4] = x103;
      out[5] = x102;
      out[6] = x89;
      out[7] = x78;
      out[8] = x72;
      out[9] = x68*x72 + x78*x85 + x89*x93;
      out[10] = x111*x72 + x78*x84 + x85*x89;
      out[11] = x111*x78 + x66*x72 + x68*x89;
      out[12] = x88;
      out[13] = x86;
      out[14] = x77;
      out[15] = x75;
      out[16] = x71;
      out[17] = x69;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, z1, z2, z3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dz1, dz2, dz3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_do_full_state_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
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
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1], ref_amp3 = p->ref_amp[2];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1], ref_freq3 = p->ref_freq[2];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1], ref_offset3 = p->ref_offset[2];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1], friction_b3 = p->friction_b[2];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double friction_fc3 = p->friction_fc[2];
   const double tau_max1 = p->tau_max[0], tau_max2 = p->tau_max[1], tau_max3 = p->tau_max[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double z1 = state[6], z2 = state[7], z3 = state[8];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], trig4 = trig[4];
   const double trig5 = trig[5];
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
   const double x24 = ref_amp3*ref_freq3*trig5;
   const double x25 = ref_amp3*trig4;
   const double x26 = ref_offset3 + x25;
   const double x27 = alpha3*q3dot + z3;
   const double x28 = -kd3*(q3dot - x24) - kp3*(q3 - x26) - x25*ref_freq3*ref_freq3 - x27;
   const double x29 = ref_amp1*ref_freq1*trig1;
   const double x30 = ref_amp1*trig0;
   const double x31 = ref_offset1 + x30;
   const double x32 = alpha1*q1dot + z1;
   const double x33 = -kd1*(q1dot - x29) - kp1*(q1 - x31) - x30*ref_freq1*ref_freq1 - x32;
   const double x34 = ctrl_l1*ctrl_l1;
   const double x35 = cos_q2*ctrl_l1;
   const double x36 = ctrl_d2*ctrl_m2;
   const double x37 = x35*x36;
   const double x38 = ctrl_l2*ctrl_m3;
   const double x39 = x35*x38;
   const double x40 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x20 + x21;
   const double x41 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x34 + ctrl_m3*x34 + 2*x18 + 2*x37 + 2*x39 + x40;
   const double x42 = ref_amp2*ref_freq2*trig3;
   const double x43 = ref_amp2*trig2;
   const double x44 = ref_offset2 + x43;
   const double x45 = alpha2*q2dot + z2;
   const double x46 = -kd2*(q2dot - x42) - kp2*(q2 - x44) - x43*ref_freq2*ref_freq2 - x45;
   const double x47 = -x18 - x37 - x39 - x40;
   const double x48 = cos_q1_m_q2_p_q3*ctrl_g*x16;
   const double x49 = ctrl_g*sin_q1;
   const double x50 = ctrl_l1*x49;
   const double x51 = q2dot*q2dot;
   const double x52 = sin_q2*x51;
   const double x53 = ctrl_l1*x52;
   const double x54 = cos_q2_m_q3*x17;
   const double x55 = q3dot*q3dot;
   const double x56 = 2*q1dot;
   const double x57 = q3dot*x56;
   const double x58 = 2*q2dot;
   const double x59 = q1dot*x58;
   const double x60 = ctrl_l1*sin_q2*x59;
   const double x61 = q3dot*x58;
   const double x62 = ctrl_g*sin_q1_m_q2;
   const double x63 = x36*x62;
   const double x64 = x38*x62;
   const double x65 = cos_q3*x55;
   const double x66 = x19*x65;
   const double x67 = cos_q3*x19;
   const double x68 = x57*x67;
   const double x69 = x61*x67;
   const double x70 = x63 + x64 - x66 - x68 + x69;
   const double x71 = ctrl_d1*ctrl_m1*x49 + ctrl_m2*x50 + ctrl_m3*x50 + x36*x53 - x36*x60 + x38*x53 - x38*x60 + x48 - x51*x54 - x54*x55 - x54*x57 + x54*x59 + x54*x61 + x70;
   const double x72 = fmin(fmax(x23*x28 + x33*x41 + x46*x47 + x71, -tau_max1), tau_max1);
   const double x73 = -x72;
   const double x74 = plant_l1*sin_q1;
   const double x75 = plant_l2*sin_q1_m_q2;
   const double x76 = x13 + x75;
   const double x77 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x78 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x79 = plant_d3*sin_q1_m_q2_p_q3;
   const double x80 = cos_q1_m_q2*plant_l2 - x79;
   const double x81 = tau_load1 + x77*(x74 + x76) + x78*(cos_q1*plant_l1 + x80);
   const double x82 = plant_g*plant_m2;
   const double x83 = plant_l1*x52;
   const double x84 = cos_q2_m_q3*x6;
   const double x85 = x58*x84;
   const double x86 = 1.0/friction_eps;
   const double x87 = cos_q3*x8;
   const double x88 = q3dot*x87;
   const double x89 = plant_d2*sin_q1_m_q2*x82 + x14*x75 - x56*x88 + x58*x88 - x65*x8;
   const double x90 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q3dot + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x51 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x55 + dist_on*x81 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - q1dot*x85 - q3dot*x85 - x14*x74 - x15 - x2*x83 - x4*x83 - x73 - x74*x82 - x89 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x86)
   ));
   const double x91 = x10 - x9;
   const double x92 = x7 + x91;
   const double x93 = -x11 - x3 - x5 - x7;
   const double x94 = 1.0/(x11 - x12*x93*x93);
   const double x95 = x12*x93;
   const double x96 = -x91 - x92*x95;
   const double x97 = -x22;
   const double x98 = q1dot*q1dot;
   const double x99 = x54*x98;
   const double x100 = x48 + x99;
   const double x101 = x100 + x51*x67 - x59*x67 + x67*x98;
   const double x102 = fmin(fmax(x101 + x21*x28 + x23*x33 + x46*x97, -tau_max3), tau_max3);
   const double x103 = -x102;
   const double x104 = tau_load3 + x13*x77 - x78*x79;
   const double x105 = sin_q2*x98;
   const double x106 = ctrl_l1*x105;
   const double x107 = x106*x36;
   const double x108 = x106*x38;
   const double x109 = fmin(fmax(x107 + x108 + x28*x97 + x33*x47 + x40*x46 - x48 - x63 - x64 + x66 + x68 - x69 - x99, -tau_max2), tau_max2);
   const double x110 = dist_on*(tau_load2 - x76*x77 - x78*x80);
   const double x111 = x12*x90;
   const double x112 = plant_l1*x105;
   const double x113 = x15 + x84*x98;
   const double x114 = -friction_b2*q2dot + x109 + x110 - x111*x93 - x112*x2 - x112*x4 + x113 + x89 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x86)
   ));
   const double x115 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x104 - friction_b3*q3dot - x103 - x111*x92 - x113 - x114*x94*x96 - x51*x87 - x87*x98 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x86)
   )))*1.0/(x10 - x12*x92*x92 - x94*x96*x96);
   const double x116 = x114*x94 - x115*x94*x96;
   const double x117 = x23*x23;
   const double x118 = x47*x47;
   const double x119 = x97*x97;
   const double x120 = 1.0/(-x117*x40 - x118*x21 - x119*x41 + x21*x40*x41 + 2*x23*x47*x97);
   const double x121 = -x23*x40 + x47*x97;
   const double x122 = -x101 - x103;
   const double x123 = -x21*x47 + x23*x97;
   const double x124 = x100 - x107 - x108 + x109 + x70;
   const double x125 = -x71 - x73;
   const double x126 = x23*x47 - x41*x97;
   dx[0] = q1dot;
   dx[1] = -x115*x12*x92 - x116*x95 + x12*x90;
   dx[2] = q2dot;
   dx[3] = x116;
   dx[4] = q3dot;
   dx[5] = x115;
   dx[6] = -alpha1*x120*(x121*x122 + x123*x124 + x125*(-x119 + x21*x40)) - alpha1*x32;
   dx[7] = -alpha2*x120*(x122*x126 + x123*x125 + x124*(-x117 + x21*x41)) - alpha2*x45;
   dx[8] = -alpha3*x120*(x121*x125 + x122*(-x118 + x40*x41) + x124*x126) - alpha3*x27;
   if (out) {
      out[0] = x72;
      out[1] = x109;
      out[2] = x102;
      out[3] = dist_on*x81;
      out[4] = x110;
      out[5] = dist_on*x104;
      out[6] = x32;
      out[7] = x45;
      out[8] = x27;
      out[9] = x23*x27 + x32*x41 + x45*x47;
      out[10] = x27*x97 + x32*x47 + x40*x45;
      out[11] = x21*x27 + x23*x32 + x45*x97;
      out[12] = x31;
      out[13] = x29;
      out[14] = x44;
      out[15] = x42;
      out[16] = x26;
      out[17] = x24;
   }
}

/* closed loop, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, z1, z2, z3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dz1, dz2, dz3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_hgo_do_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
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
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1], ref_amp3 = p->ref_amp[2];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1], ref_freq3 = p->ref_freq[2];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1], ref_offset3 = p->ref_offset[2];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double qhat1 = state[6], what1 = state[7], qhat2 = state[8], what2 = state[9], qhat3 = state[10];
   const double what3 = state[11], z1 = state[12], z2 = state[13], z3 = state[14];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], trig4 = trig[4];
   const double trig5 = trig[5];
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
   const double x74 = ref_amp3*ref_freq3*trig5;
   const double x75 = -qhat3;
   const double x76 = ref_amp3*trig4;
   const double x77 = ref_offset3 + x76;
   const double x78 = alpha3*what3 + z3;
   const double x79 = x76*(ref_freq3*ref_freq3) + x78;
   const double x80 = -kd3*(-x73 - x74) - kp3*(-x75 - x77) - x79;
   const double x81 = -what2;
   const double x82 = ref_amp2*ref_freq2*trig3;
   const double x83 = -qhat2;
   const double x84 = ref_amp2*trig2;
   const double x85 = ref_offset2 + x84;
   const double x86 = alpha2*what2 + z2;
   const double x87 = x84*(ref_freq2*ref_freq2) + x86;
   const double x88 = -kd2*(-x81 - x82) - kp2*(-x83 - x85) - x87;
   const double x89 = cos_qhat2*ctrl_l1;
   const double x90 = x46*x89;
   const double x91 = x50*x89;
   const double x92 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x69 + x70;
   const double x93 = -x68 - x90 - x91 - x92;
   const double x94 = -what1;
   const double x95 = ref_amp1*ref_freq1*trig1;
   const double x96 = -qhat1;
   const double x97 = ref_amp1*trig0;
   const double x98 = ref_offset1 + x97;
   const double x99 = alpha1*what1 + z1;
   const double x100 = x97*(ref_freq1*ref_freq1) + x99;
   const double x101 = -kd1*(-x94 - x95) - kp1*(-x96 - x98) - x100;
   const double x102 = ctrl_l1*ctrl_l1;
   const double x103 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x102 + ctrl_m3*x102 + 2*x68 + 2*x90 + 2*x91 + x92;
   const double x104 = ctrl_d1*ctrl_m1*x45 + ctrl_m2*x49 + ctrl_m3*x49 + x101*x103 + x44 + x46*x54 - x46*x65 + x48 + x50*x54 - x50*x65 + x51 - x52*x56 + x56*x58 - x56*x59 + x56*x60 - x56*x66 - x63 + x64 - x67 + x72*x80 + x88*x93;
   const double x105 = -plant_d1*plant_g*plant_m1*sin_q1 - q1dot*x36 + q3dot*x29*x39 - q3dot*x36 + x104 - x14*x17 + x16 - x17*x25 - x2*x34 + x2*x42 + x24 - x26 - x27 + x28*x29 + x29*x30 + x32 - x34*x4 - x38 + x4*x42 + x40;
   const double x106 = x10 - x9;
   const double x107 = x106 + x7;
   const double x108 = -x11 - x3 - x5 - x7;
   const double x109 = 1.0/(x11 - x12*x108*x108);
   const double x110 = x108*x12;
   const double x111 = -x106 - x107*x110;
   const double x112 = dist_on*(tau_load3 + x13*x20 - x21*x22);
   const double x113 = dist_on*(tau_load2 - x19*x20 - x21*x23);
   const double x114 = x105*x12;
   const double x115 = q1dot*q1dot;
   const double x116 = x115*x29;
   const double x117 = x115*x33;
   const double x118 = what1*what1;
   const double x119 = x118*x53;
   const double x120 = x118*x56;
   const double x121 = -x71;
   const double x122 = x101*x93 + x119*x46 + x119*x50 - x120 + x121*x80 - x44 - x48 - x51 + x63 - x64 + x67 + x88*x92;
   const double x123 = -x108*x114 + x113 + x116 - x117*x2 - x117*x4 + x122 + x15 + x26 + x27 - x32 + x38 - x40;
   const double x124 = x101*x72 + x118*x62 + x120 + x121*x88 + x44 + x52*x62 - x58*x62 + x70*x80;
   const double x125 = (-x107*x114 - x109*x111*x123 + x112 - x115*x31 - x116 + x124 + x16 - x28*x31 + x31*x41)*1.0/(x10 - x109*x111*x111 - x12*x107*x107);
   const double x126 = -x109*x111*x125 + x109*x123;
   const double x127 = -q1 - x96;
   const double x128 = -kd1*ref_amp1*ref_freq1*trig1 + kd1*what1 + kp1*qhat1 - kp1*ref_amp1*trig0 - kp1*ref_offset1 + x100;
   const double x129 = -q2 - x83;
   const double x130 = -kd2*ref_amp2*ref_freq2*trig3 + kd2*what2 + kp2*qhat2 - kp2*ref_amp2*trig2 - kp2*ref_offset2 + x87;
   const double x131 = -q3 - x75;
   const double x132 = -kd3*ref_amp3*ref_freq3*trig5 + kd3*what3 + kp3*qhat3 - kp3*ref_amp3*trig4 - kp3*ref_offset3 + x79;
   dx[0] = q1dot;
   dx[1] = x105*x12 - x107*x12*x125 - x110*x126;
   dx[2] = q2dot;
   dx[3] = x126;
   dx[4] = q3dot;
   dx[5] = x125;
   dx[6] = -2*theta1*x127 - x94;
   dx[7] = hgo_uses_tauhat*x99 - x127*theta1*theta1 - x128;
   dx[8] = -2*theta2*x129 - x81;
   dx[9] = hgo_uses_tauhat*x86 - x129*theta2*theta2 - x130;
   dx[10] = -2*theta3*x131 - x73;
   dx[11] = hgo_uses_tauhat*x78 - x131*theta3*theta3 - x132;
   dx[12] = alpha1*x128 - alpha1*x99;
   dx[13] = alpha2*x130 - alpha2*x86;
   dx[14] = alpha3*x132 - alpha3*x78;
   if (out) {
      out[0] = x104;
      out[1] = x122;
      out[2] = x124;
      out[3] = x24;
      out[4] = x113;
      out[5] = x112;
      out[6] = x99;
      out[7] = x86;
      out[8] = x78;
      out[9] = x103*x99 + x72*x78 + x86*x93;
      out[10] = x121*x78 + x86*x92 + x93*x99;
      out[11] = x121*x86 + x70*x78 + x72*x99;
      out[12] = x98;
      out[13] = x95;
      out[14] = x85;
      out[15] = x82;
      out[16] = x77;
      out[17] = x74;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, z1, z2, z3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dz1, dz2, dz3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_hgo_do_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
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
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1], ref_amp3 = p->ref_amp[2];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1], ref_freq3 = p->ref_freq[2];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1], ref_offset3 = p->ref_offset[2];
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
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], trig4 = trig[4];
   const double trig5 = trig[5];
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
   const double x25 = ref_amp3*ref_freq3*trig5;
   const double x26 = -qhat3;
   const double x27 = ref_amp3*trig4;
   const double x28 = ref_offset3 + x27;
   const double x29 = alpha3*what3 + z3;
   const double x30 = -kd3*(-x24 - x25) - kp3*(-x26 - x28) - x27*ref_freq3*ref_freq3 - x29;
   const double x31 = -what1;
   const double x32 = ref_amp1*ref_freq1*trig1;
   const double x33 = -qhat1;
   const double x34 = ref_amp1*trig0;
   const double x35 = ref_offset1 + x34;
   const double x36 = alpha1*what1 + z1;
   const double x37 = -kd1*(-x31 - x32) - kp1*(-x33 - x35) - x34*ref_freq1*ref_freq1 - x36;
   const double x38 = ctrl_l1*ctrl_l1;
   const double x39 = cos_qhat2*ctrl_l1;
   const double x40 = ctrl_d2*ctrl_m2;
   const double x41 = x39*x40;
   const double x42 = ctrl_l2*ctrl_m3;
   const double x43 = x39*x42;
   const double x44 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x20 + x21;
   const double x45 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x38 + ctrl_m3*x38 + 2*x18 + 2*x41 + 2*x43 + x44;
   const double x46 = -what2;
   const double x47 = ref_amp2*ref_freq2*trig3;
   const double x48 = -qhat2;
   const double x49 = ref_amp2*trig2;
   const double x50 = ref_offset2 + x49;
   const double x51 = alpha2*what2 + z2;
   const double x52 = -kd2*(-x46 - x47) - kp2*(-x48 - x50) - x49*ref_freq2*ref_freq2 - x51;
   const double x53 = -x18 - x41 - x43 - x44;
   const double x54 = cos_qhat1_m_qhat2_p_qhat3*ctrl_g*x16;
   const double x55 = ctrl_g*sin_qhat1;
   const double x56 = ctrl_l1*x55;
   const double x57 = what2*what2;
   const double x58 = ctrl_l1*sin_qhat2;
   const double x59 = x57*x58;
   const double x60 = cos_qhat2_m_qhat3*x17;
   const double x61 = what3*what3;
   const double x62 = 2*what1;
   const double x63 = what3*x62;
   const double x64 = what2*x62;
   const double x65 = x58*x64;
   const double x66 = 2*what2*what3;
   const double x67 = ctrl_g*sin_qhat1_m_qhat2;
   const double x68 = x40*x67;
   const double x69 = x42*x67;
   const double x70 = cos_qhat3*x19;
   const double x71 = x61*x70;
   const double x72 = x63*x70;
   const double x73 = x66*x70;
   const double x74 = x68 + x69 - x71 - x72 + x73;
   const double x75 = ctrl_d1*ctrl_m1*x55 + ctrl_m2*x56 + ctrl_m3*x56 + x40*x59 - x40*x65 + x42*x59 - x42*x65 + x54 - x57*x60 - x60*x61 - x60*x63 + x60*x64 + x60*x66 + x74;
   const double x76 = fmin(fmax(x23*x30 + x37*x45 + x52*x53 + x75, -tau_max1), tau_max1);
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
   const double x87 = q2dot*q2dot;
   const double x88 = plant_l1*sin_q2;
   const double x89 = x87*x88;
   const double x90 = q3dot*q3dot;
   const double x91 = cos_q2_m_q3*x6;
   const double x92 = 2*q2dot;
   const double x93 = x91*x92;
   const double x94 = 1.0/friction_eps;
   const double x95 = cos_q3*x8;
   const double x96 = q3dot*x95;
   const double x97 = plant_d2*sin_q1_m_q2*x86 - 2*q1dot*x96 + x14*x79 - x90*x95 + x92*x96;
   const double x98 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q3dot + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x87 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x90 + dist_on*x85 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - q1dot*x93 - q3dot*x93 - x14*x78 - x15 - x2*x89 - x4*x89 - x77 - x78*x86 - x97 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x94)
   ));
   const double x99 = x10 - x9;
   const double x100 = x7 + x99;
   const double x101 = -x11 - x3 - x5 - x7;
   const double x102 = 1.0/(x11 - x12*x101*x101);
   const double x103 = x101*x12;
   const double x104 = -x100*x103 - x99;
   const double x105 = -x22;
   const double x106 = what1*what1;
   const double x107 = x106*x60;
   const double x108 = x107 + x54;
   const double x109 = x106*x70 + x108 + x57*x70 - x64*x70;
   const double x110 = fmin(fmax(x105*x52 + x109 + x21*x30 + x23*x37, -tau_max3), tau_max3);
   const double x111 = -x110;
   const double x112 = tau_load3 + x13*x81 - x82*x83;
   const double x113 = x106*x58;
   const double x114 = x113*x40;
   const double x115 = x113*x42;
   const double x116 = fmin(fmax(x105*x30 - x107 + x114 + x115 + x37*x53 + x44*x52 - x54 - x68 - x69 + x71 + x72 - x73, -tau_max2), tau_max2);
   const double x117 = dist_on*(tau_load2 - x80*x81 - x82*x84);
   const double x118 = x12*x98;
   const double x119 = q1dot*q1dot;
   const double x120 = x119*x88;
   const double x121 = x119*x91 + x15;
   const double x122 = -friction_b2*q2dot - x101*x118 + x116 + x117 - x120*x2 - x120*x4 + x121 + x97 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x94)
   ));
   const double x123 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x112 - friction_b3*q3dot - x100*x118 - x102*x104*x122 - x111 - x119*x95 - x121 - x87*x95 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x94)
   )))*1.0/(x10 - x102*x104*x104 - x12*x100*x100);
   const double x124 = -x102*x104*x123 + x102*x122;
   const double x125 = -q1 - x33;
   const double x126 = x23*x23;
   const double x127 = x53*x53;
   const double x128 = x105*x105;
   const double x129 = 1.0/(2*x105*x23*x53 - x126*x44 - x127*x21 - x128*x45 + x21*x44*x45);
   const double x130 = x105*x53 - x23*x44;
   const double x131 = -x109 - x111;
   const double x132 = x105*x23 - x21*x53;
   const double x133 = x108 - x114 - x115 + x116 + x74;
   const double x134 = -x75 - x77;
   const double x135 = x129*(x130*x131 + x132*x133 + x134*(-x128 + x21*x44));
   const double x136 = -q2 - x48;
   const double x137 = -x105*x45 + x23*x53;
   const double x138 = x129*(x131*x137 + x132*x134 + x133*(-x126 + x21*x45));
   const double x139 = -q3 - x26;
   const double x140 = x129*(x130*x134 + x131*(-x127 + x44*x45) + x133*x137);
   dx[0] = q1dot;
   dx[1] = -x100*x12*x123 - x103*x124 + x12*x98;
   dx[2] = q2dot;
   dx[3] = x124;
   dx[4] = q3dot;
   dx[5] = x123;
   dx[6] = -2*theta1*x125 - x31;
   dx[7] = hgo_uses_tauhat*x36 - x125*theta1*theta1 + x135;
   dx[8] = -2*theta2*x136 - x46;
   dx[9] = hgo_uses_tauhat*x51 - x136*theta2*theta2 + x138;
   dx[10] = -2*theta3*x139 - x24;
   dx[11] = hgo_uses_tauhat*x29 - x139*theta3*theta3 + x140;
   dx[12] = -alpha1*x135 - alpha1*x36;
   dx[13] = -alpha2*x138 - alpha2*x51;
   dx[14] = -alpha3*x140 - alpha3*x29;
   if (out) {
      out[0] = x76;
      out[1] = x116;
      out[2] = x110;
      out[3] = dist_on*x85;
      out[4] = x117;
      out[5] = dist_on*x112;
      out[6] = x36;
      out[7] = x51;
      out[8] = x29;
      out[9] = x23*x29 + x36*x45 + x51*x53;
      out[10] = x105*x29 + x36*x53 + x44*x51;
      out[11] = x105*x51 + x21*x29 + x23*x36;
      out[12] = x35;
      out[13] = x32;
      out[14] = x50;
      out[15] = x47;
      out[16] = x28;
      out[17] = x25;
   }
}

/* closed loop, beyond the paper: momentum DO, full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, xi1, xi2, xi3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dxi1, dxi2, dxi3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_do_full_state_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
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
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1], ref_amp3 = p->ref_amp[2];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1], ref_freq3 = p->ref_freq[2];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1], ref_offset3 = p->ref_offset[2];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double xi1 = state[6], xi2 = state[7], xi3 = state[8];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], trig4 = trig[4];
   const double trig5 = trig[5];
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
   const double x80 = ref_amp1*trig0;
   const double x81 = ref_amp1*ref_freq1*trig1;
   const double x82 = ref_offset1 + x80;
   const double x83 = -kd1*(q1dot - x81) - kp1*(q1 - x82) - x80*ref_freq1*ref_freq1;
   const double x84 = ref_amp2*trig2;
   const double x85 = ref_amp2*ref_freq2*trig3;
   const double x86 = ref_offset2 + x84;
   const double x87 = -kd2*(q2dot - x85) - kp2*(q2 - x86) - x84*ref_freq2*ref_freq2;
   const double x88 = ref_amp3*trig4;
   const double x89 = ref_amp3*ref_freq3*trig5;
   const double x90 = ref_offset3 + x88;
   const double x91 = -kd3*(q3dot - x89) - kp3*(q3 - x90) - x88*ref_freq3*ref_freq3;
   const double x92 = ctrl_l1*x28;
   const double x93 = sin_q2*x92;
   const double x94 = cos_q2_m_q3*x44;
   const double x95 = ctrl_l1*x94;
   const double x96 = x31*x49;
   const double x97 = q3dot*x95;
   const double x98 = cos_q3*x49;
   const double x99 = q3dot*x98;
   const double x100 = x35*x99;
   const double x101 = ctrl_l1*sin_q2;
   const double x102 = q2dot*x101;
   const double x103 = x102*x57;
   const double x104 = x102*x48;
   const double x105 = q2dot*x95;
   const double x106 = 2*q2dot;
   const double x107 = x106*x99;
   const double x108 = -x100 - x103*x35 - x104*x35 + x105*x35 + x105*x37 + x107 - x30*x95 - x35*x97 + x48*x93 + x55*x91 + x57*x93 + x66*x87 + x73*x83 - x92*x94 - x96;
   const double x109 = ctrl_d1*ctrl_m1*x75 + ctrl_m2*x76 + ctrl_m3*x76 + x108 + x45 - x74 + x78 + x79;
   const double x110 = -plant_d1*plant_g*plant_m1*sin_q1 + x109 - x14*x17 + x16 - x17*x25 - x2*x34 + x2*x43 + x24 - x26 - x27 + x28*x29 + x29*x30 + x29*x41 + x32 - x34*x4 - x35*x36 - x36*x37 + x4*x43 - x40 + x42;
   const double x111 = x10 - x9;
   const double x112 = x111 + x7;
   const double x113 = -x11 - x3 - x5 - x7;
   const double x114 = 1.0/(x11 - x12*x113*x113);
   const double x115 = x113*x12;
   const double x116 = -x111 - x112*x115;
   const double x117 = dist_on*(tau_load3 + x13*x20 - x21*x22);
   const double x118 = dist_on*(tau_load2 - x19*x20 - x21*x23);
   const double x119 = x110*x12;
   const double x120 = q1dot*q1dot;
   const double x121 = x120*x29;
   const double x122 = x120*x33;
   const double x123 = -x54;
   const double x124 = alpha2*(q1dot*x66 + q2dot*x65 + q3dot*x123 - xi2);
   const double x125 = x101*x120;
   const double x126 = x120*x95;
   const double x127 = x100 + x123*x91 + x125*x48 + x125*x57 - x126 + x65*x87 + x66*x83 + x96;
   const double x128 = -x107 - x124 + x127 - x45 - x78 - x79;
   const double x129 = -x113*x119 + x118 + x121 - x122*x2 - x122*x4 + x128 + x15 + x26 + x27 - x32 + x40 - x42;
   const double x130 = alpha3*(q1dot*x55 + q2dot*x123 + q3dot*x53 - xi3);
   const double x131 = q1dot*x98;
   const double x132 = -x106*x131 + x120*x98 + x123*x87 + x126 + x28*x98 + x53*x91 + x55*x83;
   const double x133 = -x130 + x132 + x45;
   const double x134 = (-x112*x119 - x114*x116*x129 + x117 - x120*x38 - x121 + x133 + x16 - x28*x38 + x35*x39)*1.0/(x10 - x114*x116*x116 - x12*x112*x112);
   const double x135 = -x114*x116*x134 + x114*x129;
   const double x136 = -x105 + x97 + x99;
   const double x137 = x103 + x104 + x136;
   const double x138 = q1dot*x101;
   const double x139 = x138*x57;
   const double x140 = x138*x48;
   const double x141 = q1dot*x95;
   const double x142 = -q2dot*x98 + x131;
   const double x143 = x141 + x142;
   dx[0] = q1dot;
   dx[1] = x110*x12 - x112*x12*x134 - x115*x135;
   dx[2] = q2dot;
   dx[3] = x135;
   dx[4] = q3dot;
   dx[5] = x134;
   dx[6] = -q1dot*x137 + q2dot*(x139 + x140 - x141 + x99) + q3dot*x143 + x108;
   dx[7] = q1dot*(x137 - x139 - x140 + x141) - 3*q2dot*x99 - q3dot*x142 + x127;
   dx[8] = q1dot*(-x136 - x143) + q2dot*(x142 + x99) + x132;
   if (out) {
      const double x144 = ctrl_m3*ctrl_m3;
      const double x145 = ctrl_d3*x144;
      const double x146 = x145*x62;
      const double x147 = x144*x51;
      const double x148 = ctrl_l2*x147;
      const double x149 = x148*x56;
      const double x150 = sin_q3*x148;
      const double x151 = x150*x46;
      const double x152 = ctrl_I3*x58 + ctrl_I3*x59 + x149 + x151 + x52*x58;
      const double x153 = -ctrl_I2*x47 - sin_q3*x146*x56 - x146*x46 + x152 - x47*x61 - x50*x58;
      const double x154 = ctrl_I2*ctrl_I3;
      const double x155 = ctrl_I1*ctrl_I2;
      const double x156 = ctrl_I1*ctrl_I3;
      const double x157 = ctrl_I1*x52;
      const double x158 = ctrl_I2*x52;
      const double x159 = ctrl_I3*x61;
      const double x160 = ctrl_I3*x63;
      const double x161 = x147*x62;
      const double x162 = ctrl_I1*x161;
      const double x163 = x147*x68;
      const double x164 = ctrl_I2*x163;
      const double x165 = x60*x68*(ctrl_m2*ctrl_m2);
      const double x166 = ctrl_I3*x165;
      const double x167 = x62*x68;
      const double x168 = x144*x167;
      const double x169 = ctrl_I3*x168;
      const double x170 = x167*x51*(ctrl_m3*ctrl_m3*ctrl_m3);
      const double x171 = x52*x61;
      const double x172 = ctrl_I3*x69;
      const double x173 = cos_q2*cos_q2;
      const double x174 = 2*x173*x48;
      const double x175 = sin_q3*sin_q3;
      const double x176 = sin_q2_m_q3*sin_q2_m_q3;
      const double x177 = cos_q2*sin_q2_m_q3;
      const double x178 = ctrl_d2*x69;
      const double x179 = x177*x178;
      const double x180 = x165*x173;
      const double x181 = x161*x175;
      const double x182 = x163*x176;
      const double x183 = 1.0/(ctrl_I1*x154 - ctrl_d2*x172*x174 - 2*sin_q3*x170*x177 - 2*x148*x173*x178 - 2*x150*x179 + x154*x67 + x154*x69 + x154*x70 + x155*x52 + x156*x61 + x156*x63 + x157*x61 + x158*x67 + x158*x69 + x159*x67 + x159*x70 + x160*x67 + x160*x69 + x161*x67 + x161*x69 - x162*x175 + x162 + x163*x61 - x164*x176 + x164 + x165*x52 - x166*x173 + x166 - x169*x173 + x169 - x170*x173 - x170*x175 - x170*x176 + x170 + x171*x67 - x180*x52 - x181*x67 - x181*x69 - x182*x61);
      const double x184 = x130*x183;
      const double x185 = x154 + x158 + x159 + x160 + x161 + x171 - x181;
      const double x186 = x183*x74;
      const double x187 = x152 + x185;
      const double x188 = x124*x183;
      const double x189 = ctrl_I3*x67 + ctrl_I3*x70 + x156 + x157 + x163 + x172 - x182 + x52*x67 + x52*x69;
      const double x190 = ctrl_l2*x145*x68;
      const double x191 = sin_q3*x190;
      const double x192 = x177*x190;
      const double x193 = x179*x44;
      const double x194 = -ctrl_I1*x50 + x153 + x189 - x191 - x192 - x193 - x50*x67 - x50*x69;
      out[0] = x109;
      out[1] = x128;
      out[2] = x133;
      out[3] = x24;
      out[4] = x118;
      out[5] = x117;
      out[6] = x153*x184 + x185*x186 + x187*x188;
      out[7] = x184*x194 + x186*x187 + x188*(ctrl_I3*x71 + ctrl_I3*x72 + 2*x149 + 2*x151 + x185 + x189 + x52*x71);
      out[8] = x153*x186 + x184*(ctrl_I1*x61 + ctrl_I1*x63 - ctrl_I1*x64 + ctrl_I2*x67 + ctrl_I2*x69 + ctrl_I2*x70 + x155 + x165 - x168*x173 + x168 - x174*x178 - x180 + x189 - 2*x191 - 2*x192 - 2*x193 + x61*x67 + x61*x70 + x63*x67 + x63*x69 - x64*x67 - x64*x69) + x188*x194;
      out[9] = x74;
      out[10] = x124;
      out[11] = x130;
      out[12] = x82;
      out[13] = x81;
      out[14] = x86;
      out[15] = x85;
      out[16] = x90;
      out[17] = x89;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: momentum DO, full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, xi1, xi2, xi3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dxi1, dxi2, dxi3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_do_full_state_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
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
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1], ref_amp3 = p->ref_amp[2];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1], ref_freq3 = p->ref_freq[2];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1], ref_offset3 = p->ref_offset[2];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1], friction_b3 = p->friction_b[2];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double friction_fc3 = p->friction_fc[2];
   const double tau_max1 = p->tau_max[0], tau_max2 = p->tau_max[1], tau_max3 = p->tau_max[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double xi1 = state[6], xi2 = state[7], xi3 = state[8];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], trig4 = trig[4];
   const double trig5 = trig[5];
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
   const double x16 = ref_amp1*trig0;
   const double x17 = ref_amp1*ref_freq1*trig1;
   const double x18 = ref_offset1 + x16;
   const double x19 = -kd1*(q1dot - x17) - kp1*(q1 - x18) - x16*ref_freq1*ref_freq1;
   const double x20 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x21 = ctrl_l1*ctrl_l1;
   const double x22 = ctrl_m2*x21;
   const double x23 = ctrl_m3*x21;
   const double x24 = cos_q2*ctrl_l1;
   const double x25 = ctrl_d2*ctrl_m2;
   const double x26 = x24*x25;
   const double x27 = 2*x26;
   const double x28 = ctrl_l2*ctrl_m3;
   const double x29 = x24*x28;
   const double x30 = 2*x29;
   const double x31 = ctrl_d3*ctrl_m3;
   const double x32 = ctrl_l1*sin_q2_m_q3;
   const double x33 = x31*x32;
   const double x34 = ctrl_d2*ctrl_d2;
   const double x35 = ctrl_m2*x34;
   const double x36 = ctrl_l2*ctrl_l2;
   const double x37 = ctrl_m3*x36;
   const double x38 = ctrl_d3*x28;
   const double x39 = sin_q3*x38;
   const double x40 = 2*x39;
   const double x41 = ctrl_d3*ctrl_d3;
   const double x42 = ctrl_m3*x41;
   const double x43 = ctrl_I3 + x42;
   const double x44 = ctrl_I2 + x35 + x37 - x40 + x43;
   const double x45 = ctrl_I1 + x20 + x22 + x23 + x27 + x30 + 2*x33 + x44;
   const double x46 = ref_amp2*trig2;
   const double x47 = ref_amp2*ref_freq2*trig3;
   const double x48 = ref_offset2 + x46;
   const double x49 = -kd2*(q2dot - x47) - kp2*(q2 - x48) - x46*ref_freq2*ref_freq2;
   const double x50 = -x26 - x29 - x33 - x44;
   const double x51 = -x39 + x43;
   const double x52 = x33 + x51;
   const double x53 = ref_amp3*trig4;
   const double x54 = ref_amp3*ref_freq3*trig5;
   const double x55 = ref_offset3 + x53;
   const double x56 = -kd3*(q3dot - x54) - kp3*(q3 - x55) - x53*ref_freq3*ref_freq3;
   const double x57 = q2dot*q2dot;
   const double x58 = sin_q2*x57;
   const double x59 = ctrl_l1*x58;
   const double x60 = cos_q2_m_q3*ctrl_l1*x31;
   const double x61 = q3dot*q3dot;
   const double x62 = cos_q3*x61;
   const double x63 = x38*x62;
   const double x64 = q3dot*x60;
   const double x65 = 2*q1dot;
   const double x66 = cos_q3*x38;
   const double x67 = q3dot*x66;
   const double x68 = x65*x67;
   const double x69 = ctrl_l1*sin_q2;
   const double x70 = q2dot*x69;
   const double x71 = x25*x70;
   const double x72 = x28*x70;
   const double x73 = q2dot*x60;
   const double x74 = q2dot*x67;
   const double x75 = 2*x74;
   const double x76 = alpha1*(q1dot*x45 + q2dot*x50 + q3dot*x52 - xi1);
   const double x77 = ctrl_g*sin_q1;
   const double x78 = ctrl_l1*x77;
   const double x79 = cos_q1_m_q2_p_q3*ctrl_g*x31;
   const double x80 = ctrl_g*sin_q1_m_q2;
   const double x81 = x25*x80;
   const double x82 = x28*x80;
   const double x83 = x79 + x81 + x82;
   const double x84 = ctrl_d1*ctrl_m1*x77 + ctrl_m2*x78 + ctrl_m3*x78 - x76 + x83;
   const double x85 = fmin(fmax(2*q3dot*x73 + x19*x45 + x25*x59 + x28*x59 + x49*x50 + x52*x56 - x57*x60 - x60*x61 - x63 - x64*x65 - x65*x71 - x65*x72 + x65*x73 - x68 + x75 + x84, -tau_max1), tau_max1);
   const double x86 = -x85;
   const double x87 = plant_l1*sin_q1;
   const double x88 = plant_l2*sin_q1_m_q2;
   const double x89 = x13 + x88;
   const double x90 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x91 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x92 = plant_d3*sin_q1_m_q2_p_q3;
   const double x93 = cos_q1_m_q2*plant_l2 - x92;
   const double x94 = tau_load1 + x90*(x87 + x89) + x91*(cos_q1*plant_l1 + x93);
   const double x95 = plant_g*plant_m2;
   const double x96 = plant_l1*x58;
   const double x97 = cos_q2_m_q3*x6;
   const double x98 = 2*q2dot;
   const double x99 = x97*x98;
   const double x100 = 1.0/friction_eps;
   const double x101 = cos_q3*x8;
   const double x102 = q3dot*x101;
   const double x103 = plant_d2*sin_q1_m_q2*x95 - x102*x65 + x102*x98 + x14*x88 - x62*x8;
   const double x104 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q3dot + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x57 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x61 + dist_on*x94 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - q1dot*x99 - q3dot*x99 - x103 - x14*x87 - x15 - x2*x96 - x4*x96 - x86 - x87*x95 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x100)
   ));
   const double x105 = x10 - x9;
   const double x106 = x105 + x7;
   const double x107 = -x11 - x3 - x5 - x7;
   const double x108 = 1.0/(x11 - x12*x107*x107);
   const double x109 = x107*x12;
   const double x110 = -x105 - x106*x109;
   const double x111 = q1dot*q1dot;
   const double x112 = x111*x60;
   const double x113 = q1dot*x66;
   const double x114 = -x51;
   const double x115 = alpha3*(q1dot*x52 + q2dot*x114 + q3dot*x43 - xi3);
   const double x116 = fmin(fmax(x111*x66 + x112 - x113*x98 + x114*x49 - x115 + x19*x52 + x43*x56 + x57*x66 + x79, -tau_max3), tau_max3);
   const double x117 = tau_load3 + x13*x90 - x91*x92;
   const double x118 = -x79;
   const double x119 = sin_q2*x111;
   const double x120 = ctrl_l1*x119;
   const double x121 = alpha2*(q1dot*x50 + q2dot*x44 + q3dot*x114 - xi2);
   const double x122 = fmin(fmax(-x112 + x114*x56 + x118 + x120*x25 + x120*x28 - x121 + x19*x50 + x44*x49 + x63 + x68 - x75 - x81 - x82, -tau_max2), tau_max2);
   const double x123 = dist_on*(tau_load2 - x89*x90 - x91*x93);
   const double x124 = x104*x12;
   const double x125 = plant_l1*x119;
   const double x126 = x111*x97 + x15;
   const double x127 = -friction_b2*q2dot + x103 - x107*x124 + x122 + x123 - x125*x2 - x125*x4 + x126 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x100)
   ));
   const double x128 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x117 - friction_b3*q3dot - x101*x111 - x101*x57 - x106*x124 - x108*x110*x127 + x116 - x126 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x100)
   )))*1.0/(x10 - x108*x110*x110 - x12*x106*x106);
   const double x129 = -x108*x110*x128 + x108*x127;
   const double x130 = x64 + x67 - x73;
   const double x131 = x130 + x71 + x72;
   const double x132 = q1dot*x69;
   const double x133 = x132*x25;
   const double x134 = x132*x28;
   const double x135 = q1dot*x60;
   const double x136 = -q2dot*x66 + x113;
   const double x137 = x135 + x136;
   dx[0] = q1dot;
   dx[1] = x104*x12 - x106*x12*x128 - x109*x129;
   dx[2] = q2dot;
   dx[3] = x129;
   dx[4] = q3dot;
   dx[5] = x128;
   dx[6] = -q1dot*x131 + q2dot*(x133 + x134 - x135 + x67) + q3dot*x137 - x84 - x86;
   dx[7] = q1dot*(x131 - x133 - x134 + x135) - q3dot*x136 + x121 + x122 - x74 + x83;
   dx[8] = q1dot*(-x130 - x137) + q2dot*(x136 + x67) + x115 + x116 + x118;
   if (out) {
      const double x138 = ctrl_m3*ctrl_m3;
      const double x139 = ctrl_d3*x138;
      const double x140 = x139*x36;
      const double x141 = x138*x41;
      const double x142 = ctrl_l2*x141;
      const double x143 = x142*x24;
      const double x144 = sin_q3*x142;
      const double x145 = x144*x32;
      const double x146 = ctrl_I3*x26 + ctrl_I3*x29 + x143 + x145 + x26*x42;
      const double x147 = -ctrl_I2*x33 - sin_q3*x140*x24 - x140*x32 + x146 - x26*x39 - x33*x35;
      const double x148 = ctrl_I2*ctrl_I3;
      const double x149 = ctrl_I1*ctrl_I2;
      const double x150 = ctrl_I1*ctrl_I3;
      const double x151 = ctrl_I1*x42;
      const double x152 = ctrl_I2*x42;
      const double x153 = ctrl_I3*x35;
      const double x154 = ctrl_I3*x37;
      const double x155 = x141*x36;
      const double x156 = ctrl_I1*x155;
      const double x157 = x141*x21;
      const double x158 = ctrl_I2*x157;
      const double x159 = x21*x34*(ctrl_m2*ctrl_m2);
      const double x160 = ctrl_I3*x159;
      const double x161 = x21*x36;
      const double x162 = x138*x161;
      const double x163 = ctrl_I3*x162;
      const double x164 = x161*x41*(ctrl_m3*ctrl_m3*ctrl_m3);
      const double x165 = x35*x42;
      const double x166 = ctrl_I3*x22;
      const double x167 = cos_q2*cos_q2;
      const double x168 = 2*x167*x28;
      const double x169 = sin_q3*sin_q3;
      const double x170 = sin_q2_m_q3*sin_q2_m_q3;
      const double x171 = cos_q2*sin_q2_m_q3;
      const double x172 = ctrl_d2*x22;
      const double x173 = x171*x172;
      const double x174 = x159*x167;
      const double x175 = x155*x169;
      const double x176 = x157*x170;
      const double x177 = 1.0/(ctrl_I1*x148 - ctrl_d2*x166*x168 - 2*sin_q3*x164*x171 - 2*x142*x167*x172 - 2*x144*x173 + x148*x20 + x148*x22 + x148*x23 + x149*x42 + x150*x35 + x150*x37 + x151*x35 + x152*x20 + x152*x22 + x153*x20 + x153*x23 + x154*x20 + x154*x22 + x155*x20 + x155*x22 - x156*x169 + x156 + x157*x35 - x158*x170 + x158 + x159*x42 - x160*x167 + x160 - x163*x167 + x163 - x164*x167 - x164*x169 - x164*x170 + x164 + x165*x20 - x174*x42 - x175*x20 - x175*x22 - x176*x35);
      const double x178 = x115*x177;
      const double x179 = x148 + x152 + x153 + x154 + x155 + x165 - x175;
      const double x180 = x177*x76;
      const double x181 = x146 + x179;
      const double x182 = x121*x177;
      const double x183 = ctrl_I3*x20 + ctrl_I3*x23 + x150 + x151 + x157 + x166 - x176 + x20*x42 + x22*x42;
      const double x184 = ctrl_l2*x139*x21;
      const double x185 = sin_q3*x184;
      const double x186 = x171*x184;
      const double x187 = x173*x31;
      const double x188 = -ctrl_I1*x39 + x147 + x183 - x185 - x186 - x187 - x20*x39 - x22*x39;
      out[0] = x85;
      out[1] = x122;
      out[2] = x116;
      out[3] = dist_on*x94;
      out[4] = x123;
      out[5] = dist_on*x117;
      out[6] = x147*x178 + x179*x180 + x181*x182;
      out[7] = x178*x188 + x180*x181 + x182*(ctrl_I3*x27 + ctrl_I3*x30 + 2*x143 + 2*x145 + x179 + x183 + x27*x42);
      out[8] = x147*x180 + x178*(ctrl_I1*x35 + ctrl_I1*x37 - ctrl_I1*x40 + ctrl_I2*x20 + ctrl_I2*x22 + ctrl_I2*x23 + x149 + x159 - x162*x167 + x162 - x168*x172 - x174 + x183 - 2*x185 - 2*x186 - 2*x187 + x20*x35 + x20*x37 - x20*x40 + x22*x37 - x22*x40 + x23*x35) + x182*x188;
      out[9] = x76;
      out[10] = x121;
      out[11] = x115;
      out[12] = x18;
      out[13] = x17;
      out[14] = x48;
      out[15] = x47;
      out[16] = x55;
      out[17] = x54;
   }
}

/* closed loop, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, xi1, xi2, xi3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dxi1, dxi2, dxi3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_hgo_do_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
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
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1], ref_amp3 = p->ref_amp[2];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1], ref_freq3 = p->ref_freq[2];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1], ref_offset3 = p->ref_offset[2];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1], tau_load3 = p->tau_load[2];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1], k31 = p->k[2][0];
   const double k32 = p->k[2][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], q3 = state[4], q3dot = state[5];
   const double qhat1 = state[6], what1 = state[7], qhat2 = state[8], what2 = state[9], qhat3 = state[10];
   const double what3 = state[11], xi1 = state[12], xi2 = state[13], xi3 = state[14];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], trig4 = trig[4];
   const double trig5 = trig[5];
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
   const double x79 = ref_amp1*trig0;
   const double x80 = -what1;
   const double x81 = ref_amp1*ref_freq1*trig1;
   const double x82 = -qhat1;
   const double x83 = ref_offset1 + x79;
   const double x84 = -kd1*(-x80 - x81) - kp1*(-x82 - x83) - x79*ref_freq1*ref_freq1;
   const double x85 = ref_amp2*trig2;
   const double x86 = -what2;
   const double x87 = ref_amp2*ref_freq2*trig3;
   const double x88 = -qhat2;
   const double x89 = ref_offset2 + x85;
   const double x90 = -kd2*(-x86 - x87) - kp2*(-x88 - x89) - x85*ref_freq2*ref_freq2;
   const double x91 = ref_amp3*trig4;
   const double x92 = -what3;
   const double x93 = ref_amp3*ref_freq3*trig5;
   const double x94 = -qhat3;
   const double x95 = ref_offset3 + x91;
   const double x96 = -kd3*(-x92 - x93) - kp3*(-x94 - x95) - x91*ref_freq3*ref_freq3;
   const double x97 = x60*x96 + x70*x90 + x77*x84;
   const double x98 = -x78 + x97;
   const double x99 = what2*what2;
   const double x100 = ctrl_l1*x99;
   const double x101 = sin_qhat2*x100;
   const double x102 = cos_qhat2_m_qhat3*x43;
   const double x103 = what3*what3;
   const double x104 = ctrl_l1*x102;
   const double x105 = cos_qhat3*x54;
   const double x106 = x103*x105;
   const double x107 = what3*x104;
   const double x108 = 2*what1;
   const double x109 = what3*x105;
   const double x110 = x108*x109;
   const double x111 = ctrl_l1*sin_qhat2;
   const double x112 = what2*x111;
   const double x113 = x112*x47;
   const double x114 = x112*x50;
   const double x115 = what2*x104;
   const double x116 = 2*what2;
   const double x117 = x109*x116;
   const double x118 = 2*what3*x115 - x100*x102 + x101*x47 + x101*x50 - x103*x104 - x106 - x107*x108 - x108*x113 - x108*x114 + x108*x115 - x110 + x117;
   const double x119 = ctrl_d1*ctrl_m1*x45 + ctrl_m2*x46 + ctrl_m3*x46 + x118 + x44 + x49 + x51 + x98;
   const double x120 = -plant_d1*plant_g*plant_m1*sin_q1 - q1dot*x36 + q3dot*x29*x39 - q3dot*x36 + x119 - x14*x17 + x16 - x17*x25 - x2*x34 + x2*x42 + x24 - x26 - x27 + x28*x29 + x29*x30 + x32 - x34*x4 - x38 + x4*x42 + x40;
   const double x121 = x10 - x9;
   const double x122 = x121 + x7;
   const double x123 = -x11 - x3 - x5 - x7;
   const double x124 = 1.0/(x11 - x12*x123*x123);
   const double x125 = x12*x123;
   const double x126 = -x121 - x122*x125;
   const double x127 = dist_on*(tau_load3 + x13*x20 - x21*x22);
   const double x128 = dist_on*(tau_load2 - x19*x20 - x21*x23);
   const double x129 = x12*x120;
   const double x130 = q1dot*q1dot;
   const double x131 = x130*x29;
   const double x132 = x130*x33;
   const double x133 = -x59;
   const double x134 = alpha2*(what1*x70 + what2*x69 + what3*x133 - xi2);
   const double x135 = x133*x96 + x69*x90 + x70*x84;
   const double x136 = -x134 + x135;
   const double x137 = what1*what1;
   const double x138 = x111*x137;
   const double x139 = x104*x137;
   const double x140 = x106 + x110 + x138*x47 + x138*x50 - x139;
   const double x141 = -x117 + x136 + x140 - x44 - x49 - x51;
   const double x142 = -x123*x129 + x128 + x131 - x132*x2 - x132*x4 + x141 + x15 + x26 + x27 - x32 + x38 - x40;
   const double x143 = alpha3*(what1*x60 + what2*x133 + what3*x58 - xi3);
   const double x144 = x133*x90 + x58*x96 + x60*x84;
   const double x145 = -x143 + x144;
   const double x146 = what1*x105;
   const double x147 = x105*x137 + x105*x99 - x116*x146 + x139;
   const double x148 = x145 + x147 + x44;
   const double x149 = (-x122*x129 - x124*x126*x142 + x127 - x130*x31 - x131 + x148 + x16 - x28*x31 + x31*x41)*1.0/(x10 - x12*x122*x122 - x124*x126*x126);
   const double x150 = -x124*x126*x149 + x124*x142;
   const double x151 = -q1 - x82;
   const double x152 = x60*x60;
   const double x153 = x70*x70;
   const double x154 = x133*x133;
   const double x155 = 1.0/(2*x133*x60*x70 - x152*x69 - x153*x58 - x154*x77 + x58*x69*x77);
   const double x156 = x133*x70 - x60*x69;
   const double x157 = x133*x60 - x58*x70;
   const double x158 = ctrl_m3*ctrl_m3;
   const double x159 = ctrl_d3*x158;
   const double x160 = x159*x66;
   const double x161 = x158*x56;
   const double x162 = ctrl_l2*x161;
   const double x163 = x162*x61;
   const double x164 = sin_qhat3*x162;
   const double x165 = x164*x52;
   const double x166 = ctrl_I3*x62 + ctrl_I3*x63 + x163 + x165 + x57*x62;
   const double x167 = -ctrl_I2*x53 - sin_qhat3*x160*x61 - x160*x52 + x166 - x53*x65 - x55*x62;
   const double x168 = ctrl_I2*ctrl_I3;
   const double x169 = ctrl_I1*ctrl_I2;
   const double x170 = ctrl_I1*ctrl_I3;
   const double x171 = ctrl_I1*x57;
   const double x172 = ctrl_I2*x57;
   const double x173 = ctrl_I3*x65;
   const double x174 = ctrl_I3*x67;
   const double x175 = x161*x66;
   const double x176 = ctrl_I1*x175;
   const double x177 = x161*x72;
   const double x178 = ctrl_I2*x177;
   const double x179 = x64*x72*(ctrl_m2*ctrl_m2);
   const double x180 = ctrl_I3*x179;
   const double x181 = x66*x72;
   const double x182 = x158*x181;
   const double x183 = ctrl_I3*x182;
   const double x184 = x181*x56*(ctrl_m3*ctrl_m3*ctrl_m3);
   const double x185 = x57*x65;
   const double x186 = ctrl_I3*x73;
   const double x187 = cos_qhat2*cos_qhat2;
   const double x188 = 2*x187*x50;
   const double x189 = sin_qhat3*sin_qhat3;
   const double x190 = sin_qhat2_m_qhat3*sin_qhat2_m_qhat3;
   const double x191 = cos_qhat2*sin_qhat2_m_qhat3;
   const double x192 = ctrl_d2*x73;
   const double x193 = x191*x192;
   const double x194 = x179*x187;
   const double x195 = x175*x189;
   const double x196 = x177*x190;
   const double x197 = 1.0/(ctrl_I1*x168 - ctrl_d2*x186*x188 - 2*sin_qhat3*x184*x191 - 2*x162*x187*x192 - 2*x164*x193 + x168*x71 + x168*x73 + x168*x74 + x169*x57 + x170*x65 + x170*x67 + x171*x65 + x172*x71 + x172*x73 + x173*x71 + x173*x74 + x174*x71 + x174*x73 + x175*x71 + x175*x73 - x176*x189 + x176 + x177*x65 - x178*x190 + x178 + x179*x57 - x180*x187 + x180 - x183*x187 + x183 - x184*x187 - x184*x189 - x184*x190 + x184 + x185*x71 - x194*x57 - x195*x71 - x195*x73 - x196*x65);
   const double x198 = x143*x197;
   const double x199 = x168 + x172 + x173 + x174 + x175 + x185 - x195;
   const double x200 = x197*x78;
   const double x201 = x166 + x199;
   const double x202 = x134*x197;
   const double x203 = x167*x198 + x199*x200 + x201*x202;
   const double x204 = -q2 - x88;
   const double x205 = -x133*x77 + x60*x70;
   const double x206 = ctrl_I3*x71 + ctrl_I3*x74 + x170 + x171 + x177 + x186 - x196 + x57*x71 + x57*x73;
   const double x207 = ctrl_l2*x159*x72;
   const double x208 = sin_qhat3*x207;
   const double x209 = x191*x207;
   const double x210 = x193*x43;
   const double x211 = -ctrl_I1*x55 + x167 + x206 - x208 - x209 - x210 - x55*x71 - x55*x73;
   const double x212 = x198*x211 + x200*x201 + x202*(ctrl_I3*x75 + ctrl_I3*x76 + 2*x163 + 2*x165 + x199 + x206 + x57*x75);
   const double x213 = -q3 - x94;
   const double x214 = x167*x200 + x198*(ctrl_I1*x65 + ctrl_I1*x67 - ctrl_I1*x68 + ctrl_I2*x71 + ctrl_I2*x73 + ctrl_I2*x74 + x169 + x179 - x182*x187 + x182 - x188*x192 - x194 + x206 - 2*x208 - 2*x209 - 2*x210 + x65*x71 + x65*x74 + x67*x71 + x67*x73 - x68*x71 - x68*x73) + x202*x211;
   const double x215 = x107 + x109 - x115;
   const double x216 = x113 + x114 + x215;
   const double x217 = what1*x111;
   const double x218 = x217*x47;
   const double x219 = x217*x50;
   const double x220 = what1*x104;
   const double x221 = -what2*x105 + x146;
   const double x222 = x220 + x221;
   dx[0] = q1dot;
   dx[1] = x12*x120 - x12*x122*x149 - x125*x150;
   dx[2] = q2dot;
   dx[3] = x150;
   dx[4] = q3dot;
   dx[5] = x149;
   dx[6] = -2*theta1*x151 - x80;
   dx[7] = hgo_uses_tauhat*x203 - x151*theta1*theta1 + x155*(x136*x157 + x145*x156 + x98*(-x154 + x58*x69));
   dx[8] = -2*theta2*x204 - x86;
   dx[9] = hgo_uses_tauhat*x212 + x155*(x136*(-x152 + x58*x77) + x145*x205 + x157*x98) - x204*theta2*theta2;
   dx[10] = -2*theta3*x213 - x92;
   dx[11] = hgo_uses_tauhat*x214 + x155*(x136*x205 + x145*(-x153 + x69*x77) + x156*x98) - x213*theta3*theta3;
   dx[12] = -what1*x216 + what2*(x109 + x218 + x219 - x220) + what3*x222 + x118 + x97;
   dx[13] = what1*(x216 - x218 - x219 + x220) - 3*what2*x109 - what3*x221 + x135 + x140;
   dx[14] = what1*(-x215 - x222) + what2*(x109 + x221) + x144 + x147;
   if (out) {
      out[0] = x119;
      out[1] = x141;
      out[2] = x148;
      out[3] = x24;
      out[4] = x128;
      out[5] = x127;
      out[6] = x203;
      out[7] = x212;
      out[8] = x214;
      out[9] = x78;
      out[10] = x134;
      out[11] = x143;
      out[12] = x83;
      out[13] = x81;
      out[14] = x89;
      out[15] = x87;
      out[16] = x95;
      out[17] = x93;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, xi1, xi2, xi3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dxi1, dxi2, dxi3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
void exo3_hgo_do_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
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
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1], ref_amp3 = p->ref_amp[2];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1], ref_freq3 = p->ref_freq[2];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1], ref_offset3 = p->ref_offset[2];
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
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], trig4 = trig[4];
   const double trig5 = trig[5];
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
   const double x56 = ref_amp1*trig0;
   const double x57 = -what1;
   const double x58 = ref_amp1*ref_freq1*trig1;
   const double x59 = -qhat1;
   const double x60 = ref_offset1 + x56;
   const double x61 = -kd1*(-x57 - x58) - kp1*(-x59 - x60) - x56*ref_freq1*ref_freq1;
   const double x62 = ref_amp2*trig2;
   const double x63 = -what2;
   const double x64 = ref_amp2*ref_freq2*trig3;
   const double x65 = -qhat2;
   const double x66 = ref_offset2 + x62;
   const double x67 = -kd2*(-x63 - x64) - kp2*(-x65 - x66) - x62*ref_freq2*ref_freq2;
   const double x68 = ref_amp3*trig4;
   const double x69 = -what3;
   const double x70 = ref_amp3*ref_freq3*trig5;
   const double x71 = -qhat3;
   const double x72 = ref_offset3 + x68;
   const double x73 = -kd3*(-x69 - x70) - kp3*(-x71 - x72) - x68*ref_freq3*ref_freq3;
   const double x74 = what2*what2;
   const double x75 = ctrl_l1*x74;
   const double x76 = sin_qhat2*x75;
   const double x77 = cos_qhat2_m_qhat3*x16;
   const double x78 = what3*what3;
   const double x79 = ctrl_l1*x77;
   const double x80 = what3*x79;
   const double x81 = 2*what1;
   const double x82 = ctrl_l1*sin_qhat2;
   const double x83 = what2*x82;
   const double x84 = x18*x83;
   const double x85 = x21*x83;
   const double x86 = what2*x79;
   const double x87 = cos_qhat3*x25;
   const double x88 = x78*x87;
   const double x89 = what3*x87;
   const double x90 = x81*x89;
   const double x91 = what2*x89;
   const double x92 = 2*x91;
   const double x93 = -x88 - x90 + x92;
   const double x94 = 2*what3*x86 + x18*x76 + x21*x76 - x75*x77 - x78*x79 - x80*x81 - x81*x84 - x81*x85 + x81*x86 + x93;
   const double x95 = fmin(fmax(x17 + x20 + x22 + x31*x73 + x41*x67 + x48*x61 + x50 + x52 + x54 + x55 + x94, -tau_max1), tau_max1);
   const double x96 = -x95;
   const double x97 = plant_l1*sin_q1;
   const double x98 = plant_l2*sin_q1_m_q2;
   const double x99 = x13 + x98;
   const double x100 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x101 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x102 = plant_d3*sin_q1_m_q2_p_q3;
   const double x103 = cos_q1_m_q2*plant_l2 - x102;
   const double x104 = tau_load1 + x100*(x97 + x99) + x101*(cos_q1*plant_l1 + x103);
   const double x105 = plant_g*plant_m2;
   const double x106 = q2dot*q2dot;
   const double x107 = plant_l1*sin_q2;
   const double x108 = x106*x107;
   const double x109 = q3dot*q3dot;
   const double x110 = cos_q2_m_q3*x6;
   const double x111 = 2*q2dot;
   const double x112 = x110*x111;
   const double x113 = 1.0/friction_eps;
   const double x114 = cos_q3*x8;
   const double x115 = q3dot*x114;
   const double x116 = plant_d2*sin_q1_m_q2*x105 - 2*q1dot*x115 - x109*x114 + x111*x115 + x14*x98;
   const double x117 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*q1dot*q3dot + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x106 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x109 + dist_on*x104 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - q1dot*x112 - q3dot*x112 - x105*x97 - x108*x2 - x108*x4 - x116 - x14*x97 - x15 - x96 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x113)
   ));
   const double x118 = x10 - x9;
   const double x119 = x118 + x7;
   const double x120 = -x11 - x3 - x5 - x7;
   const double x121 = 1.0/(x11 - x12*x120*x120);
   const double x122 = x12*x120;
   const double x123 = -x118 - x119*x122;
   const double x124 = -x30;
   const double x125 = alpha3*(what1*x31 + what2*x124 + what3*x29 - xi3);
   const double x126 = what1*what1;
   const double x127 = what1*x87;
   const double x128 = x126*x79;
   const double x129 = x128 + x17;
   const double x130 = -2*what2*x127 + x126*x87 + x129 + x74*x87;
   const double x131 = fmin(fmax(x124*x67 - x125 + x130 + x29*x73 + x31*x61, -tau_max3), tau_max3);
   const double x132 = -x131;
   const double x133 = tau_load3 + x100*x13 - x101*x102;
   const double x134 = -x17;
   const double x135 = x126*x82;
   const double x136 = x135*x18;
   const double x137 = x135*x21;
   const double x138 = alpha2*(what1*x41 + what2*x40 + what3*x124 - xi2);
   const double x139 = fmin(fmax(x124*x73 - x128 + x134 + x136 + x137 - x138 - x20 - x22 + x40*x67 + x41*x61 + x88 + x90 - x92, -tau_max2), tau_max2);
   const double x140 = dist_on*(tau_load2 - x100*x99 - x101*x103);
   const double x141 = x117*x12;
   const double x142 = q1dot*q1dot;
   const double x143 = x107*x142;
   const double x144 = x110*x142 + x15;
   const double x145 = -friction_b2*q2dot + x116 - x120*x141 + x139 + x140 - x143*x2 - x143*x4 + x144 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x113)
   ));
   const double x146 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x133 - friction_b3*q3dot - x106*x114 - x114*x142 - x119*x141 - x121*x123*x145 - x132 - x144 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x113)
   )))*1.0/(x10 - x12*x119*x119 - x121*x123*x123);
   const double x147 = -x121*x123*x146 + x121*x145;
   const double x148 = -q1 - x59;
   const double x149 = x31*x31;
   const double x150 = x41*x41;
   const double x151 = x124*x124;
   const double x152 = 1.0/(2*x124*x31*x41 - x149*x40 - x150*x29 - x151*x48 + x29*x40*x48);
   const double x153 = x124*x41 - x31*x40;
   const double x154 = -x130 - x132;
   const double x155 = x124*x31 - x29*x41;
   const double x156 = x139 + x20 + x22;
   const double x157 = x129 - x136 - x137 + x156 + x93;
   const double x158 = x17 + x20 + x22 + x52 + x54 + x55 + x96;
   const double x159 = -x158 - x94;
   const double x160 = ctrl_m3*ctrl_m3;
   const double x161 = ctrl_d3*x160;
   const double x162 = x161*x37;
   const double x163 = x160*x27;
   const double x164 = ctrl_l2*x163;
   const double x165 = x164*x32;
   const double x166 = sin_qhat3*x164;
   const double x167 = x166*x23;
   const double x168 = ctrl_I3*x33 + ctrl_I3*x34 + x165 + x167 + x28*x33;
   const double x169 = -ctrl_I2*x24 - sin_qhat3*x162*x32 - x162*x23 + x168 - x24*x36 - x26*x33;
   const double x170 = ctrl_I2*ctrl_I3;
   const double x171 = ctrl_I1*ctrl_I2;
   const double x172 = ctrl_I1*ctrl_I3;
   const double x173 = ctrl_I1*x28;
   const double x174 = ctrl_I2*x28;
   const double x175 = ctrl_I3*x36;
   const double x176 = ctrl_I3*x38;
   const double x177 = x163*x37;
   const double x178 = ctrl_I1*x177;
   const double x179 = x163*x43;
   const double x180 = ctrl_I2*x179;
   const double x181 = x35*x43*(ctrl_m2*ctrl_m2);
   const double x182 = ctrl_I3*x181;
   const double x183 = x37*x43;
   const double x184 = x160*x183;
   const double x185 = ctrl_I3*x184;
   const double x186 = x183*x27*(ctrl_m3*ctrl_m3*ctrl_m3);
   const double x187 = x28*x36;
   const double x188 = ctrl_I3*x44;
   const double x189 = cos_qhat2*cos_qhat2;
   const double x190 = 2*x189*x21;
   const double x191 = sin_qhat3*sin_qhat3;
   const double x192 = sin_qhat2_m_qhat3*sin_qhat2_m_qhat3;
   const double x193 = cos_qhat2*sin_qhat2_m_qhat3;
   const double x194 = ctrl_d2*x44;
   const double x195 = x193*x194;
   const double x196 = x181*x189;
   const double x197 = x177*x191;
   const double x198 = x179*x192;
   const double x199 = 1.0/(ctrl_I1*x170 - ctrl_d2*x188*x190 - 2*sin_qhat3*x186*x193 - 2*x164*x189*x194 - 2*x166*x195 + x170*x42 + x170*x44 + x170*x45 + x171*x28 + x172*x36 + x172*x38 + x173*x36 + x174*x42 + x174*x44 + x175*x42 + x175*x45 + x176*x42 + x176*x44 + x177*x42 + x177*x44 - x178*x191 + x178 + x179*x36 - x180*x192 + x180 + x181*x28 - x182*x189 + x182 - x185*x189 + x185 - x186*x189 - x186*x191 - x186*x192 + x186 + x187*x42 - x196*x28 - x197*x42 - x197*x44 - x198*x36);
   const double x200 = x125*x199;
   const double x201 = x170 + x174 + x175 + x176 + x177 + x187 - x197;
   const double x202 = x199*x49;
   const double x203 = x168 + x201;
   const double x204 = x138*x199;
   const double x205 = x169*x200 + x201*x202 + x203*x204;
   const double x206 = -q2 - x65;
   const double x207 = -x124*x48 + x31*x41;
   const double x208 = ctrl_I3*x42 + ctrl_I3*x45 + x172 + x173 + x179 + x188 - x198 + x28*x42 + x28*x44;
   const double x209 = ctrl_l2*x161*x43;
   const double x210 = sin_qhat3*x209;
   const double x211 = x193*x209;
   const double x212 = x16*x195;
   const double x213 = -ctrl_I1*x26 + x169 + x208 - x210 - x211 - x212 - x26*x42 - x26*x44;
   const double x214 = x200*x213 + x202*x203 + x204*(ctrl_I3*x46 + ctrl_I3*x47 + 2*x165 + 2*x167 + x201 + x208 + x28*x46);
   const double x215 = -q3 - x71;
   const double x216 = x169*x202 + x200*(ctrl_I1*x36 + ctrl_I1*x38 - ctrl_I1*x39 + ctrl_I2*x42 + ctrl_I2*x44 + ctrl_I2*x45 + x171 + x181 - x184*x189 + x184 - x190*x194 - x196 + x208 - 2*x210 - 2*x211 - 2*x212 + x36*x42 + x36*x45 + x38*x42 + x38*x44 - x39*x42 - x39*x44) + x204*x213;
   const double x217 = x80 - x86 + x89;
   const double x218 = x217 + x84 + x85;
   const double x219 = what1*x82;
   const double x220 = x18*x219;
   const double x221 = x21*x219;
   const double x222 = what1*x79;
   const double x223 = -what2*x87 + x127;
   const double x224 = x222 + x223;
   dx[0] = q1dot;
   dx[1] = x117*x12 - x119*x12*x146 - x122*x147;
   dx[2] = q2dot;
   dx[3] = x147;
   dx[4] = q3dot;
   dx[5] = x146;
   dx[6] = -2*theta1*x148 - x57;
   dx[7] = hgo_uses_tauhat*x205 - x148*theta1*theta1 + x152*(x153*x154 + x155*x157 + x159*(-x151 + x29*x40));
   dx[8] = -2*theta2*x206 - x63;
   dx[9] = hgo_uses_tauhat*x214 + x152*(x154*x207 + x155*x159 + x157*(-x149 + x29*x48)) - x206*theta2*theta2;
   dx[10] = -2*theta3*x215 - x69;
   dx[11] = hgo_uses_tauhat*x216 + x152*(x153*x159 + x154*(-x150 + x40*x48) + x157*x207) - x215*theta3*theta3;
   dx[12] = -what1*x218 + what2*(x220 + x221 - x222 + x89) + what3*x224 - x158 - x50;
   dx[13] = what1*(x218 - x220 - x221 + x222) - what3*x223 + x138 + x156 + x17 - x91;
   dx[14] = what1*(-x217 - x224) + what2*(x223 + x89) + x125 + x131 + x134;
   if (out) {
      out[0] = x95;
      out[1] = x139;
      out[2] = x131;
      out[3] = dist_on*x104;
      out[4] = x140;
      out[5] = dist_on*x133;
      out[6] = x205;
      out[7] = x214;
      out[8] = x216;
      out[9] = x49;
      out[10] = x138;
      out[11] = x125;
      out[12] = x60;
      out[13] = x58;
      out[14] = x66;
      out[15] = x64;
      out[16] = x72;
      out[17] = x70;
   }
}
