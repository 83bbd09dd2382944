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
   const double q1dot = state[1], q2dot = state[3], q3dot = state[5];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], trig4 = trig[4];
   const double trig5 = trig[5], sin_q1 = trig[6], cos_q1 = trig[7], sin_q2 = trig[8], cos_q2 = trig[9];
   const double sin_q3 = trig[10], cos_q3 = trig[11];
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
   const double x14 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x15 = plant_d3*(cos_q1*x14 - sin_q1*x6);
   const double x16 = plant_g*plant_m3;
   const double x17 = x15*x16;
   const double x18 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x19 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x20 = plant_d3*(cos_q1*x6 + sin_q1*x14);
   const double x21 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x22 = plant_l1*sin_q1;
   const double x23 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x24 = plant_l2*x23;
   const double x25 = x15 + x24;
   const double x26 = tau_load1 + x18*(cos_q1*plant_l1 + x19 - x20) + x21*(x22 + x25);
   const double x27 = plant_g*x22;
   const double x28 = q2dot*q2dot;
   const double x29 = plant_l1*sin_q2;
   const double x30 = x28*x29;
   const double x31 = q3dot*q3dot;
   const double x32 = x14*x7;
   const double x33 = 2*q2dot;
   const double x34 = q3dot*x33;
   const double x35 = cos_q3*x9;
   const double x36 = plant_g*x1*x23 - 2*q1dot*q3dot*x35 + x16*x24 - x31*x35 + x34*x35;
   const double x37 = dist_on*x26 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x14 + plant_d3*plant_l1*plant_m3*x14*x28 + plant_d3*plant_l1*plant_m3*x14*x31 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x27 - plant_m3*x27 - q1dot*x32*x33 - x1*x30 - x17 - x30*x4 - x32*x34 - x36;
   const double x38 = -x10 + x11;
   const double x39 = x38 + x8;
   const double x40 = -x12 - x3 - x5 - x8;
   const double x41 = 1.0/(x12 - x13*x40*x40);
   const double x42 = x13*x40;
   const double x43 = -x38 - x39*x42;
   const double x44 = tau_load3 + x15*x21 - x18*x20;
   const double x45 = dist_on*(tau_load2 + x18*(-x19 + x20) - x21*x25);
   const double x46 = x13*x37;
   const double x47 = q1dot*q1dot;
   const double x48 = x29*x47;
   const double x49 = x17 + x32*x47;
   const double x50 = -x1*x48 + x36 - x4*x48 - x40*x46 + x45 + x49;
   const double x51 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x44 - x28*x35 - x35*x47 - x39*x46 - x41*x43*x50 - x49)*1.0/(x11 - x13*x39*x39 - x41*x43*x43);
   const double x52 = -x41*x43*x51 + x41*x50;
   dx[0] = q1dot;
   dx[1] = x13*x37 - x13*x39*x51 - x42*x52;
   dx[2] = q2dot;
   dx[3] = x52;
   dx[4] = q3dot;
   dx[5] = x51;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = 0;
      out[3] = dist_on*x26;
      out[4] = x45;
      out[5] = dist_on*x44;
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
   const double q1dot = state[1], q2dot = state[3], q3dot = state[5];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], trig4 = trig[4];
   const double trig5 = trig[5], sin_q1 = trig[6], cos_q1 = trig[7], sin_q2 = trig[8], cos_q2 = trig[9];
   const double sin_q3 = trig[10], cos_q3 = trig[11];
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
   const double x36 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x37 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x38 = plant_d3*(cos_q1*x6 + sin_q1*x31);
   const double x39 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x40 = x28 + x34;
   const double x41 = tau_load1 + x36*(cos_q1*plant_l1 + x37 - x38) + x39*(x14 + x40);
   const double x42 = dist_on*x41 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x31 + plant_d3*plant_l1*plant_m3*x16*x31 + plant_d3*plant_l1*plant_m3*x24*x31 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x15 - plant_m3*x15 - q1dot*x21*x32 - x1*x18 - x18*x4 + x20 - x22*x32 - x23 + x25 - x27 - x30 - x35 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x33)
   ));
   const double x43 = -x10 + x11;
   const double x44 = x43 + x8;
   const double x45 = -x12 - x3 - x5 - x8;
   const double x46 = 1.0/(x12 - x13*x45*x45);
   const double x47 = x13*x45;
   const double x48 = -x43 - x44*x47;
   const double x49 = q1dot*q1dot;
   const double x50 = x32*x49;
   const double x51 = tau_load3 + x34*x39 - x36*x38;
   const double x52 = x13*x42;
   const double x53 = x17*x49;
   const double x54 = tau_load2 + x36*(-x37 + x38) - x39*x40;
   const double x55 = dist_on*x54 - friction_b2*q2dot - x1*x53 - x20 + x23 - x25 + x27 + x30 + x35 - x4*x53 - x45*x52 + x50 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x33)
   ));
   const double x56 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x51 - friction_b3*q3dot - x16*x19 - x19*x49 - x35 - x44*x52 - x46*x48*x55 - x50 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x33)
   )))*1.0/(x11 - x13*x44*x44 - x46*x48*x48);
   const double x57 = -x46*x48*x56 + x46*x55;
   dx[0] = q1dot;
   dx[1] = x13*x42 - x13*x44*x56 - x47*x57;
   dx[2] = q2dot;
   dx[3] = x57;
   dx[4] = q3dot;
   dx[5] = x56;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = 0;
      out[3] = dist_on*x41;
      out[4] = dist_on*x54;
      out[5] = dist_on*x51;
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
   const double q1dot = state[1], q2dot = state[3], q3dot = state[5], u1 = state[6], u2 = state[7], u3 = state[8];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], trig4 = trig[4];
   const double trig5 = trig[5], sin_q1 = trig[6], cos_q1 = trig[7], sin_q2 = trig[8], cos_q2 = trig[9];
   const double sin_q3 = trig[10], cos_q3 = trig[11];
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
   const double x14 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x15 = plant_d3*(cos_q1*x14 - sin_q1*x6);
   const double x16 = plant_g*plant_m3;
   const double x17 = x15*x16;
   const double x18 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x19 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x20 = plant_d3*(cos_q1*x6 + sin_q1*x14);
   const double x21 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x22 = plant_l1*sin_q1;
   const double x23 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x24 = plant_l2*x23;
   const double x25 = x15 + x24;
   const double x26 = tau_load1 + x18*(cos_q1*plant_l1 + x19 - x20) + x21*(x22 + x25);
   const double x27 = plant_g*x22;
   const double x28 = q2dot*q2dot;
   const double x29 = plant_l1*sin_q2;
   const double x30 = x28*x29;
   const double x31 = q3dot*q3dot;
   const double x32 = x14*x7;
   const double x33 = 2*q2dot;
   const double x34 = q3dot*x33;
   const double x35 = cos_q3*x9;
   const double x36 = plant_g*x1*x23 - 2*q1dot*q3dot*x35 + x16*x24 - x31*x35 + x34*x35;
   const double x37 = dist_on*x26 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x14 + plant_d3*plant_l1*plant_m3*x14*x28 + plant_d3*plant_l1*plant_m3*x14*x31 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x27 - plant_m3*x27 - q1dot*x32*x33 + u1 - x1*x30 - x17 - x30*x4 - x32*x34 - x36;
   const double x38 = -x10 + x11;
   const double x39 = x38 + x8;
   const double x40 = -x12 - x3 - x5 - x8;
   const double x41 = 1.0/(x12 - x13*x40*x40);
   const double x42 = x13*x40;
   const double x43 = -x38 - x39*x42;
   const double x44 = tau_load3 + x15*x21 - x18*x20;
   const double x45 = dist_on*(tau_load2 + x18*(-x19 + x20) - x21*x25);
   const double x46 = x13*x37;
   const double x47 = q1dot*q1dot;
   const double x48 = x29*x47;
   const double x49 = x17 + x32*x47;
   const double x50 = u2 - x1*x48 + x36 - x4*x48 - x40*x46 + x45 + x49;
   const double x51 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x44 + u3 - x28*x35 - x35*x47 - x39*x46 - x41*x43*x50 - x49)*1.0/(x11 - x13*x39*x39 - x41*x43*x43);
   const double x52 = -x41*x43*x51 + x41*x50;
   dx[0] = q1dot;
   dx[1] = x13*x37 - x13*x39*x51 - x42*x52;
   dx[2] = q2dot;
   dx[3] = x52;
   dx[4] = q3dot;
   dx[5] = x51;
   dx[6] = 0;
   dx[7] = 0;
   dx[8] = 0;
   if (out) {
      out[0] = u1;
      out[1] = u2;
      out[2] = u3;
      out[3] = dist_on*x26;
      out[4] = x45;
      out[5] = dist_on*x44;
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
   const double q1dot = state[1], q2dot = state[3], q3dot = state[5], u1 = state[6], u2 = state[7], u3 = state[8];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], trig4 = trig[4];
   const double trig5 = trig[5], sin_q1 = trig[6], cos_q1 = trig[7], sin_q2 = trig[8], cos_q2 = trig[9];
   const double sin_q3 = trig[10], cos_q3 = trig[11];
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
   const double x26 = fmin(fmax(u1, -tau_max1), tau_max1);
   const double x27 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x28 = plant_g*x1*x27;
   const double x29 = plant_l2*x27;
   const double x30 = plant_g*plant_m3;
   const double x31 = x29*x30;
   const double x32 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x33 = x32*x7;
   const double x34 = 1.0/friction_eps;
   const double x35 = plant_d3*(cos_q1*x32 - sin_q1*x6);
   const double x36 = x30*x35;
   const double x37 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x38 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x39 = plant_d3*(cos_q1*x6 + sin_q1*x32);
   const double x40 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x41 = x29 + x35;
   const double x42 = tau_load1 + x37*(cos_q1*plant_l1 + x38 - x39) + x40*(x14 + x41);
   const double x43 = dist_on*x42 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x32 + plant_d3*plant_l1*plant_m3*x16*x32 + plant_d3*plant_l1*plant_m3*x24*x32 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x15 - plant_m3*x15 - q1dot*x21*x33 - x1*x18 - x18*x4 + x20 - x22*x33 - x23 + x25 + x26 - x28 - x31 - x36 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x34)
   ));
   const double x44 = -x10 + x11;
   const double x45 = x44 + x8;
   const double x46 = -x12 - x3 - x5 - x8;
   const double x47 = 1.0/(x12 - x13*x46*x46);
   const double x48 = x13*x46;
   const double x49 = -x44 - x45*x48;
   const double x50 = q1dot*q1dot;
   const double x51 = fmin(fmax(u3, -tau_max3), tau_max3);
   const double x52 = x33*x50;
   const double x53 = tau_load3 + x35*x40 - x37*x39;
   const double x54 = x13*x43;
   const double x55 = x17*x50;
   const double x56 = fmin(fmax(u2, -tau_max2), tau_max2);
   const double x57 = tau_load2 + x37*(-x38 + x39) - x40*x41;
   const double x58 = dist_on*x57 - friction_b2*q2dot - x1*x55 - x20 + x23 - x25 + x28 + x31 + x36 - x4*x55 - x46*x54 + x52 + x56 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x34)
   ));
   const double x59 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x53 - friction_b3*q3dot - x16*x19 - x19*x50 - x36 - x45*x54 - x47*x49*x58 + x51 - x52 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x34)
   )))*1.0/(x11 - x13*x45*x45 - x47*x49*x49);
   const double x60 = -x47*x49*x59 + x47*x58;
   dx[0] = q1dot;
   dx[1] = x13*x43 - x13*x45*x59 - x48*x60;
   dx[2] = q2dot;
   dx[3] = x60;
   dx[4] = q3dot;
   dx[5] = x59;
   dx[6] = 0;
   dx[7] = 0;
   dx[8] = 0;
   if (out) {
      out[0] = x26;
      out[1] = x56;
      out[2] = x51;
      out[3] = dist_on*x42;
      out[4] = dist_on*x57;
      out[5] = dist_on*x53;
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
   const double trig5 = trig[5], sin_q1 = trig[6], cos_q1 = trig[7], sin_q2 = trig[8], cos_q2 = trig[9];
   const double sin_q3 = trig[10], cos_q3 = trig[11];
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
   const double x15 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x16 = cos_q1*x15 - sin_q1*x6;
   const double x17 = plant_d3*x16;
   const double x18 = plant_g*plant_m3;
   const double x19 = x17*x18;
   const double x20 = -x19;
   const double x21 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x22 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x23 = plant_d3*(cos_q1*x6 + sin_q1*x15);
   const double x24 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x25 = plant_l1*sin_q1;
   const double x26 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x27 = plant_l2*x26;
   const double x28 = x17 + x27;
   const double x29 = dist_on*(tau_load1 + x21*(cos_q1*plant_l1 + x22 - x23) + x24*(x25 + x28));
   const double x30 = plant_g*x25;
   const double x31 = plant_g*x1*x26;
   const double x32 = x18*x27;
   const double x33 = q3dot*q3dot;
   const double x34 = cos_q3*x33;
   const double x35 = x10*x34;
   const double x36 = q2dot*q2dot;
   const double x37 = x15*x8;
   const double x38 = sin_q2*x36;
   const double x39 = plant_l1*x38;
   const double x40 = cos_q3*x10;
   const double x41 = 2*q3dot;
   const double x42 = q2dot*x41;
   const double x43 = x40*x42;
   const double x44 = 2*q1dot*q2dot;
   const double x45 = q1dot*x41;
   const double x46 = x40*x45;
   const double x47 = sin_q2*x44;
   const double x48 = plant_l1*x47;
   const double x49 = ctrl_g*sin_q1;
   const double x50 = ctrl_l1*ctrl_m3;
   const double x51 = ctrl_d2*ctrl_m2;
   const double x52 = ctrl_l1*x38;
   const double x53 = ctrl_l2*ctrl_m3;
   const double x54 = ctrl_d3*x53;
   const double x55 = cos_q3*x54;
   const double x56 = x45*x55;
   const double x57 = x42*x55;
   const double x58 = ctrl_l1*x47;
   const double x59 = x34*x54;
   const double x60 = ctrl_g*x26;
   const double x61 = x51*x60;
   const double x62 = x53*x60;
   const double x63 = ctrl_d3*x50;
   const double x64 = x15*x63;
   const double x65 = ctrl_d3*ctrl_g*ctrl_m3*x16;
   const double x66 = x63*x7;
   const double x67 = sin_q3*x54;
   const double x68 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
   const double x69 = -x67 + x68;
   const double x70 = x66 + x69;
   const double x71 = ref_amp3*trig4;
   const double x72 = ref_amp3*ref_freq3*trig5;
   const double x73 = ref_offset3 + x71;
   const double x74 = -kd3*(q3dot - x72) - kp3*(q3 - x73) - x71*ref_freq3*ref_freq3;
   const double x75 = ref_amp2*trig2;
   const double x76 = ref_amp2*ref_freq2*trig3;
   const double x77 = ref_offset2 + x75;
   const double x78 = -kd2*(q2dot - x76) - kp2*(q2 - x77) - x75*ref_freq2*ref_freq2;
   const double x79 = cos_q2*ctrl_l1;
   const double x80 = x51*x79;
   const double x81 = x53*x79;
   const double x82 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x67 + x68;
   const double x83 = -x66 - x80 - x81 - x82;
   const double x84 = ref_amp1*trig0;
   const double x85 = ref_amp1*ref_freq1*trig1;
   const double x86 = ref_offset1 + x84;
   const double x87 = -kd1*(q1dot - x85) - kp1*(q1 - x86) - x84*ref_freq1*ref_freq1;
   const double x88 = ctrl_l1*ctrl_l1;
   const double x89 = ctrl_d1*ctrl_m1*x49 + ctrl_l1*ctrl_m2*x49 - x33*x64 - x36*x64 + x42*x64 + x44*x64 - x45*x64 + x49*x50 + x51*x52 - x51*x58 + x52*x53 - x53*x58 - x56 + x57 - x59 + x61 + x62 + x65 + x70*x74 + x78*x83 + x87*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x88 + ctrl_m3*x88 + 2*x66 + 2*x80 + 2*x81 + x82);
   const double x90 = -plant_d1*plant_g*plant_m1*sin_q1 - plant_m2*x30 - plant_m3*x30 - x1*x39 + x1*x48 + x20 + x29 - x31 - x32 + x33*x37 + x35 + x36*x37 - x37*x42 - x37*x44 + x37*x45 - x39*x4 + x4*x48 - x43 + x46 + x89;
   const double x91 = -x11 + x12;
   const double x92 = x9 + x91;
   const double x93 = -x13 - x3 - x5 - x9;
   const double x94 = 1.0/(x13 - x14*x93*x93);
   const double x95 = x14*x93;
   const double x96 = -x91 - x92*x95;
   const double x97 = dist_on*(tau_load3 + x17*x24 - x21*x23);
   const double x98 = dist_on*(tau_load2 + x21*(-x22 + x23) - x24*x28);
   const double x99 = x14*x90;
   const double x100 = q1dot*q1dot;
   const double x101 = x100*x37;
   const double x102 = sin_q2*x100;
   const double x103 = plant_l1*x102;
   const double x104 = ctrl_l1*x102;
   const double x105 = x100*x64;
   const double x106 = -x69;
   const double x107 = x104*x51 + x104*x53 - x105 + x106*x74 + x56 - x57 + x59 - x61 - x62 - x65 + x78*x82 + x83*x87;
   const double x108 = -x1*x103 + x101 - x103*x4 + x107 + x19 + x31 + x32 - x35 + x43 - x46 - x93*x99 + x98;
   const double x109 = x100*x55 + x105 + x106*x78 + x36*x55 - x44*x55 + x65 + x68*x74 + x70*x87;
   const double x110 = (-x100*x40 - x101 - x108*x94*x96 + x109 + x20 - x36*x40 + x40*x44 - x92*x99 + x97)*1.0/(x12 - x14*x92*x92 - x94*x96*x96);
   const double x111 = x108*x94 - x110*x94*x96;
   dx[0] = q1dot;
   dx[1] = -x110*x14*x92 - x111*x95 + x14*x90;
   dx[2] = q2dot;
   dx[3] = x111;
   dx[4] = q3dot;
   dx[5] = x110;
   if (out) {
      out[0] = x89;
      out[1] = x107;
      out[2] = x109;
      out[3] = x29;
      out[4] = x98;
      out[5] = x97;
      out[6] = 0;
      out[7] = 0;
      out[8] = 0;
      out[9] = 0;
      out[10] = 0;
      out[11] = 0;
      out[12] = x86;
      out[13] = x85;
      out[14] = x77;
      out[15] = x76;
      out[16] = x73;
      out[17] = x72;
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
   const double trig5 = trig[5], sin_q1 = trig[6], cos_q1 = trig[7], sin_q2 = trig[8], cos_q2 = trig[9];
   const double sin_q3 = trig[10], cos_q3 = trig[11];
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
   const double x41 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x42 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x43 = plant_d3*(cos_q1*x6 + sin_q1*x34);
   const double x44 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x45 = x31 + x39;
   const double x46 = tau_load1 + x41*(cos_q1*plant_l1 + x42 - x43) + x44*(x15 + x45);
   const double x47 = ctrl_g*sin_q1;
   const double x48 = ctrl_l1*ctrl_m3;
   const double x49 = ctrl_d2*ctrl_m2;
   const double x50 = ctrl_l1*x18;
   const double x51 = ctrl_l2*ctrl_m3;
   const double x52 = ctrl_d3*x51;
   const double x53 = cos_q3*x52;
   const double x54 = x21*x53;
   const double x55 = x24*x53;
   const double x56 = ctrl_l1*sin_q2*x36;
   const double x57 = x27*x52;
   const double x58 = ctrl_g*x29;
   const double x59 = x49*x58;
   const double x60 = x51*x58;
   const double x61 = ctrl_d3*x48;
   const double x62 = x34*x61;
   const double x63 = ctrl_d3*ctrl_g*ctrl_m3*x38;
   const double x64 = x61*x7;
   const double x65 = sin_q3*x52;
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
   const double x79 = x51*x77;
   const double x80 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x65 + x66;
   const double x81 = -x64 - x78 - x79 - x80;
   const double x82 = ref_amp1*trig0;
   const double x83 = ref_amp1*ref_freq1*trig1;
   const double x84 = ref_offset1 + x82;
   const double x85 = -kd1*(q1dot - x83) - kp1*(q1 - x84) - x82*ref_freq1*ref_freq1;
   const double x86 = ctrl_l1*ctrl_l1;
   const double x87 = fmin(fmax(ctrl_d1*ctrl_m1*x47 + ctrl_l1*ctrl_m2*x47 - x17*x62 - x21*x62 + x24*x62 - x26*x62 + x36*x62 + x47*x48 + x49*x50 - x49*x56 + x50*x51 - x51*x56 - x54 + x55 - x57 + x59 + x60 + x63 + x68*x72 + x76*x81 + x85*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x86 + ctrl_m3*x86 + 2*x64 + 2*x78 + 2*x79 + x80), -tau_max1), tau_max1);
   const double x88 = dist_on*x46 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x34 + plant_d3*plant_l1*plant_m3*x17*x34 + plant_d3*plant_l1*plant_m3*x26*x34 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x16 - plant_m3*x16 - x1*x19 - x19*x4 + x22 - x24*x35 - x25 + x28 - x30 - x33 - x35*x36 - x40 + x87 - ((friction_fc1 == 0) ? (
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
   const double x97 = tau_load3 + x39*x44 - x41*x43;
   const double x98 = x62*x95;
   const double x99 = -x67;
   const double x100 = fmin(fmax(x17*x53 - x36*x53 + x53*x95 + x63 + x66*x72 + x68*x85 + x76*x99 + x98, -tau_max3), tau_max3);
   const double x101 = x14*x88;
   const double x102 = sin_q2*x95;
   const double x103 = plant_l1*x102;
   const double x104 = tau_load2 + x41*(-x42 + x43) - x44*x45;
   const double x105 = ctrl_l1*x102;
   const double x106 = fmin(fmax(x105*x49 + x105*x51 + x54 - x55 + x57 - x59 - x60 - x63 + x72*x99 + x76*x80 + x81*x85 - x98, -tau_max2), tau_max2);
   const double x107 = dist_on*x104 - friction_b2*q2dot - x1*x103 - x101*x91 - x103*x4 + x106 - x22 + x25 - x28 + x30 + x33 + x40 + x96 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x37)
   ));
   const double x108 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x97 - friction_b3*q3dot + x100 - x101*x90 - x107*x92*x94 - x17*x20 - x20*x95 - x40 - x96 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x37)
   )))*1.0/(x12 - x14*x90*x90 - x92*x94*x94);
   const double x109 = x107*x92 - x108*x92*x94;
   dx[0] = q1dot;
   dx[1] = -x108*x14*x90 - x109*x93 + x14*x88;
   dx[2] = q2dot;
   dx[3] = x109;
   dx[4] = q3dot;
   dx[5] = x108;
   if (out) {
      out[0] = x87;
      out[1] = x106;
      out[2] = x100;
      out[3] = dist_on*x46;
      out[4] = dist_on*x104;
      out[5] = dist_on*x97;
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
   const double trig5 = trig[5], sin_q1 = trig[6], cos_q1 = trig[7], sin_q2 = trig[8], cos_q2 = trig[9];
   const double sin_q3 = trig[10], cos_q3 = trig[11];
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
   const double x15 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x16 = cos_q1*x15 - sin_q1*x6;
   const double x17 = plant_d3*x16;
   const double x18 = plant_g*plant_m3;
   const double x19 = x17*x18;
   const double x20 = -x19;
   const double x21 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x22 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x23 = plant_d3*(cos_q1*x6 + sin_q1*x15);
   const double x24 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x25 = plant_l1*sin_q1;
   const double x26 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x27 = plant_l2*x26;
   const double x28 = x17 + x27;
   const double x29 = dist_on*(tau_load1 + x21*(cos_q1*plant_l1 + x22 - x23) + x24*(x25 + x28));
   const double x30 = plant_g*x25;
   const double x31 = plant_g*x1*x26;
   const double x32 = x18*x27;
   const double x33 = q3dot*q3dot;
   const double x34 = cos_q3*x33;
   const double x35 = x10*x34;
   const double x36 = q2dot*q2dot;
   const double x37 = x15*x8;
   const double x38 = sin_q2*x36;
   const double x39 = plant_l1*x38;
   const double x40 = cos_q3*x10;
   const double x41 = 2*q3dot;
   const double x42 = q2dot*x41;
   const double x43 = x40*x42;
   const double x44 = 2*q1dot*q2dot;
   const double x45 = q1dot*x41;
   const double x46 = x40*x45;
   const double x47 = sin_q2*x44;
   const double x48 = plant_l1*x47;
   const double x49 = ctrl_g*sin_q1;
   const double x50 = ctrl_l1*x49;
   const double x51 = ctrl_d2*ctrl_m2;
   const double x52 = ctrl_l1*x38;
   const double x53 = ctrl_l2*ctrl_m3;
   const double x54 = ctrl_d3*ctrl_m3;
   const double x55 = ctrl_l2*x54;
   const double x56 = cos_q3*x55;
   const double x57 = x45*x56;
   const double x58 = x42*x56;
   const double x59 = ctrl_l1*x47;
   const double x60 = x34*x55;
   const double x61 = ctrl_g*x26;
   const double x62 = x51*x61;
   const double x63 = x53*x61;
   const double x64 = ctrl_l1*x54;
   const double x65 = x15*x64;
   const double x66 = ctrl_g*x16*x54;
   const double x67 = x64*x7;
   const double x68 = sin_q3*x55;
   const double x69 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
   const double x70 = -x68 + x69;
   const double x71 = x67 + x70;
   const double x72 = ref_amp3*ref_freq3*trig5;
   const double x73 = ref_amp3*trig4;
   const double x74 = ref_offset3 + x73;
   const double x75 = alpha3*q3dot + z3;
   const double x76 = x73*(ref_freq3*ref_freq3) + x75;
   const double x77 = -kd3*(q3dot - x72) - kp3*(q3 - x74) - x76;
   const double x78 = ref_amp2*ref_freq2*trig3;
   const double x79 = ref_amp2*trig2;
   const double x80 = ref_offset2 + x79;
   const double x81 = alpha2*q2dot + z2;
   const double x82 = x79*(ref_freq2*ref_freq2) + x81;
   const double x83 = -kd2*(q2dot - x78) - kp2*(q2 - x80) - x82;
   const double x84 = cos_q2*ctrl_l1;
   const double x85 = x51*x84;
   const double x86 = x53*x84;
   const double x87 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x68 + x69;
   const double x88 = -x67 - x85 - x86 - x87;
   const double x89 = ref_amp1*ref_freq1*trig1;
   const double x90 = ref_amp1*trig0;
   const double x91 = ref_offset1 + x90;
   const double x92 = alpha1*q1dot + z1;
   const double x93 = x90*(ref_freq1*ref_freq1) + x92;
   const double x94 = -kd1*(q1dot - x89) - kp1*(q1 - x91) - x93;
   const double x95 = ctrl_l1*ctrl_l1;
   const double x96 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x95 + ctrl_m3*x95 + 2*x67 + 2*x85 + 2*x86 + x87;
   const double x97 = ctrl_d1*ctrl_m1*x49 + ctrl_m2*x50 + ctrl_m3*x50 - x33*x65 - x36*x65 + x42*x65 + x44*x65 - x45*x65 + x51*x52 - x51*x59 + x52*x53 - x53*x59 - x57 + x58 - x60 + x62 + x63 + x66 + x71*x77 + x83*x88 + x94*x96;
   const double x98 = -plant_d1*plant_g*plant_m1*sin_q1 - plant_m2*x30 - plant_m3*x30 - x1*x39 + x1*x48 + x20 + x29 - x31 - x32 + x33*x37 + x35 + x36*x37 - x37*x42 - x37*x44 + x37*x45 - x39*x4 + x4*x48 - x43 + x46 + x97;
   const double x99 = -x11 + x12;
   const double x100 = x9 + x99;
   const double x101 = -x13 - x3 - x5 - x9;
   const double x102 = 1.0/(x13 - x14*x101*x101);
   const double x103 = x101*x14;
   const double x104 = -x100*x103 - x99;
   const double x105 = dist_on*(tau_load3 + x17*x24 - x21*x23);
   const double x106 = dist_on*(tau_load2 + x21*(-x22 + x23) - x24*x28);
   const double x107 = x14*x98;
   const double x108 = q1dot*q1dot;
   const double x109 = x108*x37;
   const double x110 = sin_q2*x108;
   const double x111 = plant_l1*x110;
   const double x112 = ctrl_l1*x110;
   const double x113 = x108*x65;
   const double x114 = -x70;
   const double x115 = x112*x51 + x112*x53 - x113 + x114*x77 + x57 - x58 + x60 - x62 - x63 - x66 + x83*x87 + x88*x94;
   const double x116 = -x1*x111 - x101*x107 + x106 + x109 - x111*x4 + x115 + x19 + x31 + x32 - x35 + x43 - x46;
   const double x117 = x108*x56 + x113 + x114*x83 + x36*x56 - x44*x56 + x66 + x69*x77 + x71*x94;
   const double x118 = (-x100*x107 - x102*x104*x116 + x105 - x108*x40 - x109 + x117 + x20 - x36*x40 + x40*x44)*1.0/(-x102*x104*x104 + x12 - x14*x100*x100);
   const double x119 = -x102*x104*x118 + x102*x116;
   dx[0] = q1dot;
   dx[1] = -x100*x118*x14 - x103*x119 + x14*x98;
   dx[2] = q2dot;
   dx[3] = x119;
   dx[4] = q3dot;
   dx[5] = x118;
   dx[6] = -alpha1*x92 - alpha1*(-kd1*q1dot + kd1*ref_amp1*ref_freq1*trig1 - kp1*q1 + kp1*ref_amp1*trig0 + kp1*ref_offset1 - x93);
   dx[7] = -alpha2*x81 - alpha2*(-kd2*q2dot + kd2*ref_amp2*ref_freq2*trig3 - kp2*q2 + kp2*ref_amp2*trig2 + kp2*ref_offset2 - x82);
   dx[8] = -alpha3*x75 - alpha3*(-kd3*q3dot + kd3*ref_amp3*ref_freq3*trig5 - kp3*q3 + kp3*ref_amp3*trig4 + kp3*ref_offset3 - x76);
   if (out) {
      out[0] = x97;
      out[1] = x115;
      out[2] = x117;
      out[3] = x29;
      out[4] = x106;
      out[5] = x105;
      out[6] = x92;
      out[7] = x81;
      out[8] = x75;
      out[9] = x71*x75 + x81*x88 + x92*x96;
      out[10] = x114*x75 + x81*x87 + x88*x92;
      out[11] = x114*x81 + x69*x75 + x71*x92;
      out[12] = x91;
      out[13] = x89;
      out[14] = x80;
      out[15] = x78;
      out[16] = x74;
      out[17] = x72;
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
   const double trig5 = trig[5], sin_q1 = trig[6], cos_q1 = trig[7], sin_q2 = trig[8], cos_q2 = trig[9];
   const double sin_q3 = trig[10], cos_q3 = trig[11];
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
   const double x41 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x42 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x43 = plant_d3*(cos_q1*x6 + sin_q1*x34);
   const double x44 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x45 = x31 + x39;
   const double x46 = tau_load1 + x41*(cos_q1*plant_l1 + x42 - x43) + x44*(x15 + x45);
   const double x47 = ctrl_d3*ctrl_m3;
   const double x48 = ctrl_l1*x47;
   const double x49 = x48*x7;
   const double x50 = ctrl_l2*x47;
   const double x51 = sin_q3*x50;
   const double x52 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
   const double x53 = -x51 + x52;
   const double x54 = x49 + x53;
   const double x55 = ref_amp3*ref_freq3*trig5;
   const double x56 = ref_amp3*trig4;
   const double x57 = ref_offset3 + x56;
   const double x58 = alpha3*q3dot + z3;
   const double x59 = -kd3*(q3dot - x55) - kp3*(q3 - x57) - x56*ref_freq3*ref_freq3 - x58;
   const double x60 = ref_amp1*ref_freq1*trig1;
   const double x61 = ref_amp1*trig0;
   const double x62 = ref_offset1 + x61;
   const double x63 = alpha1*q1dot + z1;
   const double x64 = -kd1*(q1dot - x60) - kp1*(q1 - x62) - x61*ref_freq1*ref_freq1 - x63;
   const double x65 = ctrl_l1*ctrl_l1;
   const double x66 = cos_q2*ctrl_l1;
   const double x67 = ctrl_d2*ctrl_m2;
   const double x68 = x66*x67;
   const double x69 = ctrl_l2*ctrl_m3;
   const double x70 = x66*x69;
   const double x71 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x51 + x52;
   const double x72 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x65 + ctrl_m3*x65 + 2*x49 + 2*x68 + 2*x70 + x71;
   const double x73 = ref_amp2*ref_freq2*trig3;
   const double x74 = ref_amp2*trig2;
   const double x75 = ref_offset2 + x74;
   const double x76 = alpha2*q2dot + z2;
   const double x77 = -kd2*(q2dot - x73) - kp2*(q2 - x75) - x74*ref_freq2*ref_freq2 - x76;
   const double x78 = -x49 - x68 - x70 - x71;
   const double x79 = ctrl_g*x38*x47;
   const double x80 = ctrl_g*sin_q1;
   const double x81 = ctrl_l1*x80;
   const double x82 = ctrl_l1*x18;
   const double x83 = x34*x48;
   const double x84 = ctrl_l1*sin_q2*x36;
   const double x85 = ctrl_g*x29;
   const double x86 = x67*x85;
   const double x87 = x69*x85;
   const double x88 = x27*x50;
   const double x89 = cos_q3*x50;
   const double x90 = x21*x89;
   const double x91 = x24*x89;
   const double x92 = x86 + x87 - x88 - x90 + x91;
   const double x93 = ctrl_d1*ctrl_m1*x80 + ctrl_m2*x81 + ctrl_m3*x81 - x17*x83 - x21*x83 + x24*x83 - x26*x83 + x36*x83 + x67*x82 - x67*x84 + x69*x82 - x69*x84 + x79 + x92;
   const double x94 = fmin(fmax(x54*x59 + x64*x72 + x77*x78 + x93, -tau_max1), tau_max1);
   const double x95 = -x94;
   const double x96 = dist_on*x46 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x34 + plant_d3*plant_l1*plant_m3*x17*x34 + plant_d3*plant_l1*plant_m3*x26*x34 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x16 - plant_m3*x16 - x1*x19 - x19*x4 + x22 - x24*x35 - x25 + x28 - x30 - x33 - x35*x36 - x40 - x95 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x37)
   ));
   const double x97 = -x11 + x12;
   const double x98 = x9 + x97;
   const double x99 = -x13 - x3 - x5 - x9;
   const double x100 = 1.0/(x13 - x14*x99*x99);
   const double x101 = x14*x99;
   const double x102 = -x101*x98 - x97;
   const double x103 = q1dot*q1dot;
   const double x104 = x103*x35;
   const double x105 = tau_load3 + x39*x44 - x41*x43;
   const double x106 = -x53;
   const double x107 = x103*x83;
   const double x108 = x107 + x79;
   const double x109 = x103*x89 + x108 + x17*x89 - x36*x89;
   const double x110 = fmin(fmax(x106*x77 + x109 + x52*x59 + x54*x64, -tau_max3), tau_max3);
   const double x111 = -x110;
   const double x112 = x14*x96;
   const double x113 = sin_q2*x103;
   const double x114 = plant_l1*x113;
   const double x115 = tau_load2 + x41*(-x42 + x43) - x44*x45;
   const double x116 = ctrl_l1*x113;
   const double x117 = x116*x67;
   const double x118 = x116*x69;
   const double x119 = fmin(fmax(x106*x59 - x107 + x117 + x118 + x64*x78 + x71*x77 - x79 - x86 - x87 + x88 + x90 - x91, -tau_max2), tau_max2);
   const double x120 = dist_on*x115 - friction_b2*q2dot - x1*x114 + x104 - x112*x99 - x114*x4 + x119 - x22 + x25 - x28 + x30 + x33 + x40 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x37)
   ));
   const double x121 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x105 - friction_b3*q3dot - x100*x102*x120 - x103*x20 - x104 - x111 - x112*x98 - x17*x20 - x40 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x37)
   )))*1.0/(-x100*x102*x102 + x12 - x14*x98*x98);
   const double x122 = -x100*x102*x121 + x100*x120;
   const double x123 = x54*x54;
   const double x124 = x78*x78;
   const double x125 = x106*x106;
   const double x126 = 1.0/(2*x106*x54*x78 - x123*x71 - x124*x52 - x125*x72 + x52*x71*x72);
   const double x127 = x106*x78 - x54*x71;
   const double x128 = -x109 - x111;
   const double x129 = x106*x54 - x52*x78;
   const double x130 = x108 - x117 - x118 + x119 + x92;
   const double x131 = -x93 - x95;
   const double x132 = -x106*x72 + x54*x78;
   dx[0] = q1dot;
   dx[1] = -x101*x122 - x121*x14*x98 + x14*x96;
   dx[2] = q2dot;
   dx[3] = x122;
   dx[4] = q3dot;
   dx[5] = x121;
   dx[6] = -alpha1*x126*(x127*x128 + x129*x130 + x131*(-x125 + x52*x71)) - alpha1*x63;
   dx[7] = -alpha2*x126*(x128*x132 + x129*x131 + x130*(-x123 + x52*x72)) - alpha2*x76;
   dx[8] = -alpha3*x126*(x127*x131 + x128*(-x124 + x71*x72) + x130*x132) - alpha3*x58;
   if (out) {
      out[0] = x94;
      out[1] = x119;
      out[2] = x110;
      out[3] = dist_on*x46;
      out[4] = dist_on*x115;
      out[5] = dist_on*x105;
      out[6] = x63;
      out[7] = x76;
      out[8] = x58;
      out[9] = x54*x58 + x63*x72 + x76*x78;
      out[10] = x106*x58 + x63*x78 + x71*x76;
      out[11] = x106*x76 + x52*x58 + x54*x63;
      out[12] = x62;
      out[13] = x60;
      out[14] = x75;
      out[15] = x73;
      out[16] = x57;
      out[17] = x55;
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
   const double trig5 = trig[5], sin_q1 = trig[6], cos_q1 = trig[7], sin_q2 = trig[8], cos_q2 = trig[9];
   const double sin_q3 = trig[10], cos_q3 = trig[11], sin_qhat1 = trig[12], cos_qhat1 = trig[13];
   const double sin_qhat2 = trig[14], cos_qhat2 = trig[15], sin_qhat3 = trig[16], cos_qhat3 = trig[17];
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
   const double x14 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x15 = plant_d3*(cos_q1*x14 - sin_q1*x6);
   const double x16 = plant_g*plant_m3;
   const double x17 = x15*x16;
   const double x18 = -x17;
   const double x19 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x20 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x21 = plant_d3*(cos_q1*x6 + sin_q1*x14);
   const double x22 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x23 = plant_l1*sin_q1;
   const double x24 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x25 = plant_l2*x24;
   const double x26 = x15 + x25;
   const double x27 = dist_on*(tau_load1 + x19*(cos_q1*plant_l1 + x20 - x21) + x22*(x23 + x26));
   const double x28 = plant_g*x23;
   const double x29 = plant_g*x1*x24;
   const double x30 = x16*x25;
   const double x31 = q3dot*q3dot;
   const double x32 = cos_q3*x9;
   const double x33 = x31*x32;
   const double x34 = q2dot*q2dot;
   const double x35 = x14*x7;
   const double x36 = plant_l1*sin_q2;
   const double x37 = x34*x36;
   const double x38 = 2*q2dot;
   const double x39 = q3dot*x38;
   const double x40 = x32*x39;
   const double x41 = q1dot*x38;
   const double x42 = 2*q1dot*q3dot;
   const double x43 = x32*x42;
   const double x44 = x36*x41;
   const double x45 = ctrl_g*sin_qhat1;
   const double x46 = ctrl_l1*x45;
   const double x47 = ctrl_d2*ctrl_m2;
   const double x48 = what2*what2;
   const double x49 = ctrl_l1*sin_qhat2;
   const double x50 = x48*x49;
   const double x51 = ctrl_l2*ctrl_m3;
   const double x52 = ctrl_d3*ctrl_m3;
   const double x53 = ctrl_l2*x52;
   const double x54 = cos_qhat3*x53;
   const double x55 = 2*what1;
   const double x56 = what3*x55;
   const double x57 = x54*x56;
   const double x58 = 2*what2*what3;
   const double x59 = x54*x58;
   const double x60 = what2*x55;
   const double x61 = x49*x60;
   const double x62 = what3*what3;
   const double x63 = x54*x62;
   const double x64 = ctrl_g*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x65 = x47*x64;
   const double x66 = x51*x64;
   const double x67 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double x68 = ctrl_l1*x52;
   const double x69 = x67*x68;
   const double x70 = cos_qhat2*sin_qhat3 - cos_qhat3*sin_qhat2;
   const double x71 = ctrl_g*x52*(cos_qhat1*x67 - sin_qhat1*x70);
   const double x72 = -x68*x70;
   const double x73 = sin_qhat3*x53;
   const double x74 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
   const double x75 = -x73 + x74;
   const double x76 = x72 + x75;
   const double x77 = -what3;
   const double x78 = ref_amp3*ref_freq3*trig5;
   const double x79 = -qhat3;
   const double x80 = ref_amp3*trig4;
   const double x81 = ref_offset3 + x80;
   const double x82 = alpha3*what3 + z3;
   const double x83 = x80*(ref_freq3*ref_freq3) + x82;
   const double x84 = -kd3*(-x77 - x78) - kp3*(-x79 - x81) - x83;
   const double x85 = -what2;
   const double x86 = ref_amp2*ref_freq2*trig3;
   const double x87 = -qhat2;
   const double x88 = ref_amp2*trig2;
   const double x89 = ref_offset2 + x88;
   const double x90 = alpha2*what2 + z2;
   const double x91 = x88*(ref_freq2*ref_freq2) + x90;
   const double x92 = -kd2*(-x85 - x86) - kp2*(-x87 - x89) - x91;
   const double x93 = cos_qhat2*ctrl_l1;
   const double x94 = x47*x93;
   const double x95 = x51*x93;
   const double x96 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x73 + x74;
   const double x97 = -x72 - x94 - x95 - x96;
   const double x98 = -what1;
   const double x99 = ref_amp1*ref_freq1*trig1;
   const double x100 = -qhat1;
   const double x101 = ref_amp1*trig0;
   const double x102 = ref_offset1 + x101;
   const double x103 = alpha1*what1 + z1;
   const double x104 = x101*(ref_freq1*ref_freq1) + x103;
   const double x105 = -kd1*(-x98 - x99) - kp1*(-x100 - x102) - x104;
   const double x106 = ctrl_l1*ctrl_l1;
   const double x107 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x106 + ctrl_m3*x106 + 2*x72 + 2*x94 + 2*x95 + x96;
   const double x108 = ctrl_d1*ctrl_m1*x45 + ctrl_m2*x46 + ctrl_m3*x46 + x105*x107 + x47*x50 - x47*x61 - x48*x69 + x50*x51 - x51*x61 - x56*x69 - x57 + x58*x69 + x59 + x60*x69 - x62*x69 - x63 + x65 + x66 + x71 + x76*x84 + x92*x97;
   const double x109 = -plant_d1*plant_g*plant_m1*sin_q1 - plant_m2*x28 - plant_m3*x28 - x1*x37 + x1*x44 + x108 + x18 + x27 - x29 - x30 + x31*x35 + x33 + x34*x35 - x35*x39 - x35*x41 + x35*x42 - x37*x4 + x4*x44 - x40 + x43;
   const double x110 = -x10 + x11;
   const double x111 = x110 + x8;
   const double x112 = -x12 - x3 - x5 - x8;
   const double x113 = 1.0/(x12 - x13*x112*x112);
   const double x114 = x112*x13;
   const double x115 = -x110 - x111*x114;
   const double x116 = dist_on*(tau_load3 + x15*x22 - x19*x21);
   const double x117 = dist_on*(tau_load2 + x19*(-x20 + x21) - x22*x26);
   const double x118 = x109*x13;
   const double x119 = q1dot*q1dot;
   const double x120 = x119*x35;
   const double x121 = x119*x36;
   const double x122 = what1*what1;
   const double x123 = x122*x49;
   const double x124 = x122*x69;
   const double x125 = -x75;
   const double x126 = x105*x97 + x123*x47 + x123*x51 - x124 + x125*x84 + x57 - x59 + x63 - x65 - x66 - x71 + x92*x96;
   const double x127 = -x1*x121 - x112*x118 + x117 + x120 - x121*x4 + x126 + x17 + x29 + x30 - x33 + x40 - x43;
   const double x128 = x105*x76 + x122*x54 + x124 + x125*x92 + x48*x54 - x54*x60 + x71 + x74*x84;
   const double x129 = (-x111*x118 - x113*x115*x127 + x116 - x119*x32 - x120 + x128 + x18 - x32*x34 + x32*x41)*1.0/(x11 - x113*x115*x115 - x13*x111*x111);
   const double x130 = -x113*x115*x129 + x113*x127;
   const double x131 = -q1 - x100;
   const double x132 = -kd1*ref_amp1*ref_freq1*trig1 + kd1*what1 + kp1*qhat1 - kp1*ref_amp1*trig0 - kp1*ref_offset1 + x104;
   const double x133 = -q2 - x87;
   const double x134 = -kd2*ref_amp2*ref_freq2*trig3 + kd2*what2 + kp2*qhat2 - kp2*ref_amp2*trig2 - kp2*ref_offset2 + x91;
   const double x135 = -q3 - x79;
   const double x136 = -kd3*ref_amp3*ref_freq3*trig5 + kd3*what3 + kp3*qhat3 - kp3*ref_amp3*trig4 - kp3*ref_offset3 + x83;
   dx[0] = q1dot;
   dx[1] = x109*x13 - x111*x129*x13 - x114*x130;
   dx[2] = q2dot;
   dx[3] = x130;
   dx[4] = q3dot;
   dx[5] = x129;
   dx[6] = -2*theta1*x131 - x98;
   dx[7] = hgo_uses_tauhat*x103 - x131*theta1*theta1 - x132;
   dx[8] = -2*theta2*x133 - x85;
   dx[9] = hgo_uses_tauhat*x90 - x133*theta2*theta2 - x134;
   dx[10] = -2*theta3*x135 - x77;
   dx[11] = hgo_uses_tauhat*x82 - x135*theta3*theta3 - x136;
   dx[12] = -alpha1*x103 + alpha1*x132;
   dx[13] = alpha2*x134 - alpha2*x90;
   dx[14] = alpha3*x136 - alpha3*x82;
   if (out) {
      out[0] = x108;
      out[1] = x126;
      out[2] = x128;
      out[3] = x27;
      out[4] = x117;
      out[5] = x116;
      out[6] = x103;
      out[7] = x90;
      out[8] = x82;
      out[9] = x103*x107 + x76*x82 + x90*x97;
      out[10] = x103*x97 + x125*x82 + x90*x96;
      out[11] = x103*x76 + x125*x90 + x74*x82;
      out[12] = x102;
      out[13] = x99;
      out[14] = x89;
      out[15] = x86;
      out[16] = x81;
      out[17] = x78;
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
   const double trig5 = trig[5], sin_q1 = trig[6], cos_q1 = trig[7], sin_q2 = trig[8], cos_q2 = trig[9];
   const double sin_q3 = trig[10], cos_q3 = trig[11], sin_qhat1 = trig[12], cos_qhat1 = trig[13];
   const double sin_qhat2 = trig[14], cos_qhat2 = trig[15], sin_qhat3 = trig[16], cos_qhat3 = trig[17];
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
   const double x36 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x37 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x38 = plant_d3*(cos_q1*x6 + sin_q1*x31);
   const double x39 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x40 = x28 + x34;
   const double x41 = tau_load1 + x36*(cos_q1*plant_l1 + x37 - x38) + x39*(x14 + x40);
   const double x42 = cos_qhat2*sin_qhat3 - cos_qhat3*sin_qhat2;
   const double x43 = ctrl_d3*ctrl_m3;
   const double x44 = ctrl_l1*x43;
   const double x45 = -x42*x44;
   const double x46 = ctrl_l2*x43;
   const double x47 = sin_qhat3*x46;
   const double x48 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
   const double x49 = -x47 + x48;
   const double x50 = x45 + x49;
   const double x51 = -what3;
   const double x52 = ref_amp3*ref_freq3*trig5;
   const double x53 = -qhat3;
   const double x54 = ref_amp3*trig4;
   const double x55 = ref_offset3 + x54;
   const double x56 = alpha3*what3 + z3;
   const double x57 = -kd3*(-x51 - x52) - kp3*(-x53 - x55) - x54*ref_freq3*ref_freq3 - x56;
   const double x58 = -what1;
   const double x59 = ref_amp1*ref_freq1*trig1;
   const double x60 = -qhat1;
   const double x61 = ref_amp1*trig0;
   const double x62 = ref_offset1 + x61;
   const double x63 = alpha1*what1 + z1;
   const double x64 = -kd1*(-x58 - x59) - kp1*(-x60 - x62) - x61*ref_freq1*ref_freq1 - x63;
   const double x65 = ctrl_l1*ctrl_l1;
   const double x66 = cos_qhat2*ctrl_l1;
   const double x67 = ctrl_d2*ctrl_m2;
   const double x68 = x66*x67;
   const double x69 = ctrl_l2*ctrl_m3;
   const double x70 = x66*x69;
   const double x71 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x47 + x48;
   const double x72 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x65 + ctrl_m3*x65 + 2*x45 + 2*x68 + 2*x70 + x71;
   const double x73 = -what2;
   const double x74 = ref_amp2*ref_freq2*trig3;
   const double x75 = -qhat2;
   const double x76 = ref_amp2*trig2;
   const double x77 = ref_offset2 + x76;
   const double x78 = alpha2*what2 + z2;
   const double x79 = -kd2*(-x73 - x74) - kp2*(-x75 - x77) - x76*ref_freq2*ref_freq2 - x78;
   const double x80 = -x45 - x68 - x70 - x71;
   const double x81 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double x82 = ctrl_g*x43*(cos_qhat1*x81 - sin_qhat1*x42);
   const double x83 = ctrl_g*sin_qhat1;
   const double x84 = ctrl_l1*x83;
   const double x85 = what2*what2;
   const double x86 = ctrl_l1*sin_qhat2;
   const double x87 = x85*x86;
   const double x88 = x44*x81;
   const double x89 = what3*what3;
   const double x90 = 2*what1;
   const double x91 = what2*x90;
   const double x92 = x86*x91;
   const double x93 = what3*x90;
   const double x94 = 2*what2*what3;
   const double x95 = ctrl_g*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x96 = x67*x95;
   const double x97 = x69*x95;
   const double x98 = cos_qhat3*x46;
   const double x99 = x89*x98;
   const double x100 = x93*x98;
   const double x101 = x94*x98;
   const double x102 = -x100 + x101 + x96 + x97 - x99;
   const double x103 = ctrl_d1*ctrl_m1*x83 + ctrl_m2*x84 + ctrl_m3*x84 + x102 + x67*x87 - x67*x92 + x69*x87 - x69*x92 + x82 - x85*x88 - x88*x89 + x88*x91 - x88*x93 + x88*x94;
   const double x104 = fmin(fmax(x103 + x50*x57 + x64*x72 + x79*x80, -tau_max1), tau_max1);
   const double x105 = -x104;
   const double x106 = dist_on*x41 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x31 + plant_d3*plant_l1*plant_m3*x16*x31 + plant_d3*plant_l1*plant_m3*x24*x31 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x15 - plant_m3*x15 - q1dot*x21*x32 - x1*x18 - x105 - x18*x4 + x20 - x22*x32 - x23 + x25 - x27 - x30 - x35 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x33)
   ));
   const double x107 = -x10 + x11;
   const double x108 = x107 + x8;
   const double x109 = -x12 - x3 - x5 - x8;
   const double x110 = 1.0/(x12 - x13*x109*x109);
   const double x111 = x109*x13;
   const double x112 = -x107 - x108*x111;
   const double x113 = q1dot*q1dot;
   const double x114 = x113*x32;
   const double x115 = tau_load3 + x34*x39 - x36*x38;
   const double x116 = -x49;
   const double x117 = what1*what1;
   const double x118 = x117*x88;
   const double x119 = x118 + x82;
   const double x120 = x117*x98 + x119 + x85*x98 - x91*x98;
   const double x121 = fmin(fmax(x116*x79 + x120 + x48*x57 + x50*x64, -tau_max3), tau_max3);
   const double x122 = -x121;
   const double x123 = x106*x13;
   const double x124 = x113*x17;
   const double x125 = tau_load2 + x36*(-x37 + x38) - x39*x40;
   const double x126 = x117*x86;
   const double x127 = x126*x67;
   const double x128 = x126*x69;
   const double x129 = fmin(fmax(x100 - x101 + x116*x57 - x118 + x127 + x128 + x64*x80 + x71*x79 - x82 - x96 - x97 + x99, -tau_max2), tau_max2);
   const double x130 = dist_on*x125 - friction_b2*q2dot - x1*x124 - x109*x123 + x114 - x124*x4 + x129 - x20 + x23 - x25 + x27 + x30 + x35 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x33)
   ));
   const double x131 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x115 - friction_b3*q3dot - x108*x123 - x110*x112*x130 - x113*x19 - x114 - x122 - x16*x19 - x35 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x33)
   )))*1.0/(x11 - x110*x112*x112 - x13*x108*x108);
   const double x132 = -x110*x112*x131 + x110*x130;
   const double x133 = -q1 - x60;
   const double x134 = x50*x50;
   const double x135 = x80*x80;
   const double x136 = x116*x116;
   const double x137 = 1.0/(2*x116*x50*x80 - x134*x71 - x135*x48 - x136*x72 + x48*x71*x72);
   const double x138 = x116*x80 - x50*x71;
   const double x139 = -x120 - x122;
   const double x140 = x116*x50 - x48*x80;
   const double x141 = x102 + x119 - x127 - x128 + x129;
   const double x142 = -x103 - x105;
   const double x143 = x137*(x138*x139 + x140*x141 + x142*(-x136 + x48*x71));
   const double x144 = -q2 - x75;
   const double x145 = -x116*x72 + x50*x80;
   const double x146 = x137*(x139*x145 + x140*x142 + x141*(-x134 + x48*x72));
   const double x147 = -q3 - x53;
   const double x148 = x137*(x138*x142 + x139*(-x135 + x71*x72) + x141*x145);
   dx[0] = q1dot;
   dx[1] = x106*x13 - x108*x13*x131 - x111*x132;
   dx[2] = q2dot;
   dx[3] = x132;
   dx[4] = q3dot;
   dx[5] = x131;
   dx[6] = -2*theta1*x133 - x58;
   dx[7] = hgo_uses_tauhat*x63 - x133*theta1*theta1 + x143;
   dx[8] = -2*theta2*x144 - x73;
   dx[9] = hgo_uses_tauhat*x78 - x144*theta2*theta2 + x146;
   dx[10] = -2*theta3*x147 - x51;
   dx[11] = hgo_uses_tauhat*x56 - x147*theta3*theta3 + x148;
   dx[12] = -alpha1*x143 - alpha1*x63;
   dx[13] = -alpha2*x146 - alpha2*x78;
   dx[14] = -alpha3*x148 - alpha3*x56;
   if (out) {
      out[0] = x104;
      out[1] = x129;
      out[2] = x121;
      out[3] = dist_on*x41;
      out[4] = dist_on*x125;
      out[5] = dist_on*x115;
      out[6] = x63;
      out[7] = x78;
      out[8] = x56;
      out[9] = x50*x56 + x63*x72 + x78*x80;
      out[10] = x116*x56 + x63*x80 + x71*x78;
      out[11] = x116*x78 + x48*x56 + x50*x63;
      out[12] = x62;
      out[13] = x59;
      out[14] = x77;
      out[15] = x74;
      out[16] = x55;
      out[17] = x52;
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
   const double trig5 = trig[5], sin_q1 = trig[6], cos_q1 = trig[7], sin_q2 = trig[8], cos_q2 = trig[9];
   const double sin_q3 = trig[10], cos_q3 = trig[11];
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
   const double x0 = plant_l1*plant_l1;
   const double x1 = plant_d2*plant_m2;
   const double x2 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double x4 = plant_l2*plant_m3;
   const double x5 = x2*x4;
   const double x6 = cos_q2*sin_q3;
   const double x7 = -cos_q3*sin_q2 + x6;
   const double x8 = -x7;
   const double x9 = plant_d3*plant_l1*plant_m3;
   const double x10 = x8*x9;
   const double x11 = plant_d3*x4;
   const double x12 = sin_q3*x11;
   const double x13 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x14 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x12 + x13;
   const double x15 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + 2*x10 + x14 + 2*x3 + 2*x5);
   const double x16 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x17 = cos_q1*x16 - sin_q1*x7;
   const double x18 = plant_d3*x17;
   const double x19 = plant_g*plant_m3;
   const double x20 = x18*x19;
   const double x21 = -x20;
   const double x22 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x23 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x24 = plant_d3*(cos_q1*x7 + sin_q1*x16);
   const double x25 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x26 = plant_l1*sin_q1;
   const double x27 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x28 = plant_l2*x27;
   const double x29 = x18 + x28;
   const double x30 = dist_on*(tau_load1 + x22*(cos_q1*plant_l1 + x23 - x24) + x25*(x26 + x29));
   const double x31 = plant_g*x26;
   const double x32 = plant_g*x1*x27;
   const double x33 = x19*x28;
   const double x34 = q3dot*q3dot;
   const double x35 = cos_q3*x34;
   const double x36 = x11*x35;
   const double x37 = q2dot*q2dot;
   const double x38 = x16*x9;
   const double x39 = sin_q2*x37;
   const double x40 = plant_l1*x39;
   const double x41 = cos_q3*x11;
   const double x42 = q3dot*x41;
   const double x43 = 2*q2dot;
   const double x44 = x42*x43;
   const double x45 = 2*q1dot;
   const double x46 = x38*x45;
   const double x47 = x42*x45;
   const double x48 = q2dot*sin_q2;
   const double x49 = plant_l1*x45*x48;
   const double x50 = ctrl_d3*ctrl_g*ctrl_m3*x17;
   const double x51 = ctrl_l1*ctrl_m3;
   const double x52 = ctrl_d3*x8;
   const double x53 = x51*x52;
   const double x54 = ctrl_l2*ctrl_m3;
   const double x55 = ctrl_d3*x54;
   const double x56 = sin_q3*x55;
   const double x57 = ctrl_d3*ctrl_d3;
   const double x58 = ctrl_m3*x57;
   const double x59 = ctrl_I3 + x58;
   const double x60 = -x56 + x59;
   const double x61 = x53 + x60;
   const double x62 = cos_q2*ctrl_l1;
   const double x63 = ctrl_d2*ctrl_m2;
   const double x64 = x62*x63;
   const double x65 = x54*x62;
   const double x66 = ctrl_d2*ctrl_d2;
   const double x67 = ctrl_m2*x66;
   const double x68 = ctrl_l2*ctrl_l2;
   const double x69 = ctrl_m3*x68;
   const double x70 = 2*x56;
   const double x71 = ctrl_I2 + x59 + x67 + x69 - x70;
   const double x72 = -x53 - x64 - x65 - x71;
   const double x73 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x74 = ctrl_l1*ctrl_l1;
   const double x75 = ctrl_m2*x74;
   const double x76 = ctrl_m3*x74;
   const double x77 = 2*x64;
   const double x78 = 2*x65;
   const double x79 = ctrl_I1 + 2*x53 + x71 + x73 + x75 + x76 + x77 + x78;
   const double x80 = alpha1*(q1dot*x79 + q2dot*x72 + q3dot*x61 - xi1);
   const double x81 = ctrl_g*sin_q1;
   const double x82 = ctrl_g*x27;
   const double x83 = x63*x82;
   const double x84 = x54*x82;
   const double x85 = ref_amp1*trig0;
   const double x86 = ref_amp1*ref_freq1*trig1;
   const double x87 = ref_offset1 + x85;
   const double x88 = -kd1*(q1dot - x86) - kp1*(q1 - x87) - x85*ref_freq1*ref_freq1;
   const double x89 = ref_amp2*trig2;
   const double x90 = ref_amp2*ref_freq2*trig3;
   const double x91 = ref_offset2 + x89;
   const double x92 = -kd2*(q2dot - x90) - kp2*(q2 - x91) - x89*ref_freq2*ref_freq2;
   const double x93 = ref_amp3*trig4;
   const double x94 = ref_amp3*ref_freq3*trig5;
   const double x95 = ref_offset3 + x93;
   const double x96 = -kd3*(q3dot - x94) - kp3*(q3 - x95) - x93*ref_freq3*ref_freq3;
   const double x97 = ctrl_l1*x63;
   const double x98 = ctrl_l1*x54;
   const double x99 = x35*x55;
   const double x100 = ctrl_d3*x16*x51;
   const double x101 = cos_q3*x55;
   const double x102 = q3dot*x101;
   const double x103 = x102*x45;
   const double x104 = x48*x97;
   const double x105 = x48*x98;
   const double x106 = q3dot*x100;
   const double x107 = x102*x43;
   const double x108 = q2dot*x100;
   const double x109 = 2*q3dot*x108 - x100*x34 - x100*x37 - x103 - x104*x45 - x105*x45 - x106*x45 + x107 + x108*x45 + x39*x97 + x39*x98 + x61*x96 + x72*x92 + x79*x88 - x99;
   const double x110 = ctrl_d1*ctrl_m1*x81 + ctrl_l1*ctrl_m2*x81 + x109 + x50 + x51*x81 - x80 + x83 + x84;
   const double x111 = -plant_d1*plant_g*plant_m1*sin_q1 - plant_m2*x31 - plant_m3*x31 - q2dot*x46 - q3dot*x38*x43 + q3dot*x46 - x1*x40 + x1*x49 + x110 + x21 + x30 - x32 - x33 + x34*x38 + x36 + x37*x38 - x4*x40 + x4*x49 - x44 + x47;
   const double x112 = -x12 + x13;
   const double x113 = x10 + x112;
   const double x114 = -x10 - x14 - x3 - x5;
   const double x115 = 1.0/(x14 - x15*x114*x114);
   const double x116 = x114*x15;
   const double x117 = -x112 - x113*x116;
   const double x118 = dist_on*(tau_load3 + x18*x25 - x22*x24);
   const double x119 = dist_on*(tau_load2 + x22*(-x23 + x24) - x25*x29);
   const double x120 = x111*x15;
   const double x121 = q1dot*q1dot;
   const double x122 = x121*x38;
   const double x123 = sin_q2*x121;
   const double x124 = plant_l1*x123;
   const double x125 = -x60;
   const double x126 = alpha2*(q1dot*x72 + q2dot*x71 + q3dot*x125 - xi2);
   const double x127 = x100*x121;
   const double x128 = x103 + x123*x97 + x123*x98 + x125*x96 - x127 + x71*x92 + x72*x88 + x99;
   const double x129 = -x107 - x126 + x128 - x50 - x83 - x84;
   const double x130 = -x1*x124 - x114*x120 + x119 + x122 - x124*x4 + x129 + x20 + x32 + x33 - x36 + x44 - x47;
   const double x131 = alpha3*(q1dot*x61 + q2dot*x125 + q3dot*x59 - xi3);
   const double x132 = q1dot*x101;
   const double x133 = x101*x121 + x101*x37 + x125*x92 + x127 - x132*x43 + x59*x96 + x61*x88;
   const double x134 = -x131 + x133 + x50;
   const double x135 = (q2dot*x41*x45 - x113*x120 - x115*x117*x130 + x118 - x121*x41 - x122 + x134 + x21 - x37*x41)*1.0/(-x115*x117*x117 + x13 - x15*x113*x113);
   const double x136 = -x115*x117*x135 + x115*x130;
   const double x137 = x102 + x106 - x108;
   const double x138 = x104 + x105 + x137;
   const double x139 = q1dot*sin_q2;
   const double x140 = x139*x97;
   const double x141 = x139*x98;
   const double x142 = q1dot*x100;
   const double x143 = -q2dot*x101 + x132;
   const double x144 = x142 + x143;
   dx[0] = q1dot;
   dx[1] = x111*x15 - x113*x135*x15 - x116*x136;
   dx[2] = q2dot;
   dx[3] = x136;
   dx[4] = q3dot;
   dx[5] = x135;
   dx[6] = -q1dot*x138 + q2dot*(x102 + x140 + x141 - x142) + q3dot*x144 + x109;
   dx[7] = q1dot*(x138 - x140 - x141 + x142) - 3*q2dot*x102 - q3dot*x143 + x128;
   dx[8] = q1dot*(-x137 - x144) + q2dot*(x102 + x143) + x133;
   if (out) {
      const double x145 = ctrl_m3*ctrl_m3;
      const double x146 = x145*x52;
      const double x147 = ctrl_l1*x68;
      const double x148 = ctrl_d3*x145;
      const double x149 = x145*x57;
      const double x150 = ctrl_l2*x149;
      const double x151 = x150*x62;
      const double x152 = x150*x8;
      const double x153 = ctrl_l1*sin_q3*x152;
      const double x154 = ctrl_I3*x64 + ctrl_I3*x65 + x151 + x153 + x58*x64;
      const double x155 = -ctrl_I2*x53 - x146*x147 - x147*x148*x6 + x154 - x53*x67 - x55*x6*x97;
      const double x156 = ctrl_I2*ctrl_I3;
      const double x157 = ctrl_I1*ctrl_I2;
      const double x158 = ctrl_I1*ctrl_I3;
      const double x159 = ctrl_I1*x58;
      const double x160 = ctrl_I2*x58;
      const double x161 = ctrl_I3*x67;
      const double x162 = ctrl_I3*x69;
      const double x163 = x149*x68;
      const double x164 = ctrl_I1*x163;
      const double x165 = x149*x74;
      const double x166 = ctrl_I2*x165;
      const double x167 = x66*x74*(ctrl_m2*ctrl_m2);
      const double x168 = ctrl_I3*x167;
      const double x169 = x68*x74;
      const double x170 = x145*x169;
      const double x171 = ctrl_I3*x170;
      const double x172 = x169*x57*(ctrl_m3*ctrl_m3*ctrl_m3);
      const double x173 = x58*x67;
      const double x174 = ctrl_I3*x75;
      const double x175 = cos_q2*cos_q2;
      const double x176 = x175*x54;
      const double x177 = sin_q3*sin_q3;
      const double x178 = ctrl_d2*x75;
      const double x179 = 2*x178;
      const double x180 = x167*x175;
      const double x181 = x163*x177;
      const double x182 = x8*x8;
      const double x183 = x165*x182;
      const double x184 = 1.0/(ctrl_I1*x156 - 2*ctrl_d2*x174*x176 - x150*x175*x179 - x152*x179*x6 + x156*x73 + x156*x75 + x156*x76 + x157*x58 + x158*x67 + x158*x69 + x159*x67 + x160*x73 + x160*x75 + x161*x73 + x161*x76 + x162*x73 + x162*x75 + x163*x73 + x163*x75 - x164*x177 + x164 + x165*x67 - x166*x182 + x166 + x167*x58 - x168*x175 + x168 - x171*x175 + x171 - x172*x175 - x172*x177 - x172*x182 - 2*x172*x6*x8 + x172 + x173*x73 - x180*x58 - x181*x73 - x181*x75 - x183*x67);
      const double x185 = x131*x184;
      const double x186 = x156 + x160 + x161 + x162 + x163 + x173 - x181;
      const double x187 = x154 + x186;
      const double x188 = x126*x184;
      const double x189 = x184*x80;
      const double x190 = ctrl_I3*x73 + ctrl_I3*x76 + x158 + x159 + x165 + x174 - x183 + x58*x73 + x58*x75;
      const double x191 = ctrl_l2*x74;
      const double x192 = sin_q3*x148*x191;
      const double x193 = cos_q2*x146*x191;
      const double x194 = cos_q2*ctrl_m3*x178*x52;
      const double x195 = -ctrl_I1*x56 + x155 + x190 - x192 - x193 - x194 - x56*x73 - x56*x75;
      out[0] = x110;
      out[1] = x129;
      out[2] = x134;
      out[3] = x30;
      out[4] = x119;
      out[5] = x118;
      out[6] = x155*x185 + x186*x189 + x187*x188;
      out[7] = x185*x195 + x187*x189 + x188*(ctrl_I3*x77 + ctrl_I3*x78 + 2*x151 + 2*x153 + x186 + x190 + x58*x77);
      out[8] = x155*x189 + x185*(ctrl_I1*x67 + ctrl_I1*x69 - ctrl_I1*x70 + ctrl_I2*x73 + ctrl_I2*x75 + ctrl_I2*x76 + x157 + x167 - x170*x175 + x170 - x176*x179 - x180 + x190 - 2*x192 - 2*x193 - 2*x194 + x67*x73 + x67*x76 + x69*x73 + x69*x75 - x70*x73 - x70*x75) + x188*x195;
      out[9] = x80;
      out[10] = x126;
      out[11] = x131;
      out[12] = x87;
      out[13] = x86;
      out[14] = x91;
      out[15] = x90;
      out[16] = x95;
      out[17] = x94;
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
   const double trig5 = trig[5], sin_q1 = trig[6], cos_q1 = trig[7], sin_q2 = trig[8], cos_q2 = trig[9];
   const double sin_q3 = trig[10], cos_q3 = trig[11];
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
   const double x0 = plant_l1*plant_l1;
   const double x1 = plant_d2*plant_m2;
   const double x2 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double x4 = plant_l2*plant_m3;
   const double x5 = x2*x4;
   const double x6 = cos_q2*sin_q3;
   const double x7 = -cos_q3*sin_q2 + x6;
   const double x8 = -x7;
   const double x9 = plant_d3*plant_l1*plant_m3;
   const double x10 = x8*x9;
   const double x11 = plant_d3*x4;
   const double x12 = sin_q3*x11;
   const double x13 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x14 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x12 + x13;
   const double x15 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + 2*x10 + x14 + 2*x3 + 2*x5);
   const double x16 = plant_l1*sin_q1;
   const double x17 = plant_g*x16;
   const double x18 = q2dot*q2dot;
   const double x19 = sin_q2*x18;
   const double x20 = plant_l1*x19;
   const double x21 = cos_q3*x11;
   const double x22 = 2*q1dot;
   const double x23 = q3dot*x21*x22;
   const double x24 = 2*q2dot;
   const double x25 = q3dot*x24;
   const double x26 = x21*x25;
   const double x27 = q3dot*q3dot;
   const double x28 = cos_q3*x27;
   const double x29 = x11*x28;
   const double x30 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x31 = plant_g*x1*x30;
   const double x32 = plant_l2*x30;
   const double x33 = plant_g*plant_m3;
   const double x34 = x32*x33;
   const double x35 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x36 = x35*x9;
   const double x37 = 1.0/friction_eps;
   const double x38 = cos_q1*x35 - sin_q1*x7;
   const double x39 = plant_d3*x38;
   const double x40 = x33*x39;
   const double x41 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x42 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x43 = plant_d3*(cos_q1*x7 + sin_q1*x35);
   const double x44 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x45 = x32 + x39;
   const double x46 = tau_load1 + x41*(cos_q1*plant_l1 + x42 - x43) + x44*(x16 + x45);
   const double x47 = ref_amp1*trig0;
   const double x48 = ref_amp1*ref_freq1*trig1;
   const double x49 = ref_offset1 + x47;
   const double x50 = -kd1*(q1dot - x48) - kp1*(q1 - x49) - x47*ref_freq1*ref_freq1;
   const double x51 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x52 = ctrl_l1*ctrl_l1;
   const double x53 = ctrl_m2*x52;
   const double x54 = ctrl_m3*x52;
   const double x55 = cos_q2*ctrl_l1;
   const double x56 = ctrl_d2*ctrl_m2;
   const double x57 = x55*x56;
   const double x58 = 2*x57;
   const double x59 = ctrl_l2*ctrl_m3;
   const double x60 = x55*x59;
   const double x61 = 2*x60;
   const double x62 = ctrl_l1*ctrl_m3;
   const double x63 = ctrl_d3*x8;
   const double x64 = x62*x63;
   const double x65 = ctrl_d2*ctrl_d2;
   const double x66 = ctrl_m2*x65;
   const double x67 = ctrl_l2*ctrl_l2;
   const double x68 = ctrl_m3*x67;
   const double x69 = ctrl_d3*x59;
   const double x70 = sin_q3*x69;
   const double x71 = 2*x70;
   const double x72 = ctrl_d3*ctrl_d3;
   const double x73 = ctrl_m3*x72;
   const double x74 = ctrl_I3 + x73;
   const double x75 = ctrl_I2 + x66 + x68 - x71 + x74;
   const double x76 = ctrl_I1 + x51 + x53 + x54 + x58 + x61 + 2*x64 + x75;
   const double x77 = ref_amp2*trig2;
   const double x78 = ref_amp2*ref_freq2*trig3;
   const double x79 = ref_offset2 + x77;
   const double x80 = -kd2*(q2dot - x78) - kp2*(q2 - x79) - x77*ref_freq2*ref_freq2;
   const double x81 = -x57 - x60 - x64 - x75;
   const double x82 = -x70 + x74;
   const double x83 = x64 + x82;
   const double x84 = ref_amp3*trig4;
   const double x85 = ref_amp3*ref_freq3*trig5;
   const double x86 = ref_offset3 + x84;
   const double x87 = -kd3*(q3dot - x85) - kp3*(q3 - x86) - x84*ref_freq3*ref_freq3;
   const double x88 = ctrl_l1*x19;
   const double x89 = x28*x69;
   const double x90 = ctrl_d3*x35*x62;
   const double x91 = cos_q3*x69;
   const double x92 = q3dot*x91;
   const double x93 = x22*x92;
   const double x94 = ctrl_l1*sin_q2;
   const double x95 = q2dot*x94;
   const double x96 = x56*x95;
   const double x97 = x59*x95;
   const double x98 = q3dot*x90;
   const double x99 = q2dot*x92;
   const double x100 = 2*x99;
   const double x101 = q2dot*x90;
   const double x102 = alpha1*(q1dot*x76 + q2dot*x81 + q3dot*x83 - xi1);
   const double x103 = ctrl_g*sin_q1;
   const double x104 = ctrl_g*x30;
   const double x105 = x104*x56;
   const double x106 = ctrl_d3*ctrl_g*ctrl_m3*x38;
   const double x107 = x104*x59;
   const double x108 = x105 + x106 + x107;
   const double x109 = ctrl_d1*ctrl_m1*x103 + ctrl_l1*ctrl_m2*x103 - x102 + x103*x62 + x108;
   const double x110 = fmin(fmax(2*q3dot*x101 + x100 + x101*x22 + x109 - x18*x90 - x22*x96 - x22*x97 - x22*x98 - x27*x90 + x50*x76 + x56*x88 + x59*x88 + x80*x81 + x83*x87 - x89 - x93, -tau_max1), tau_max1);
   const double x111 = -x110;
   const double x112 = dist_on*x46 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x35 + plant_d3*plant_l1*plant_m3*x18*x35 + plant_d3*plant_l1*plant_m3*x27*x35 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x17 - plant_m3*x17 - q1dot*x24*x36 - x1*x20 - x111 - x20*x4 + x23 - x25*x36 - x26 + x29 - x31 - x34 - x40 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x37)
   ));
   const double x113 = -x12 + x13;
   const double x114 = x10 + x113;
   const double x115 = -x10 - x14 - x3 - x5;
   const double x116 = 1.0/(x14 - x15*x115*x115);
   const double x117 = x115*x15;
   const double x118 = -x113 - x114*x117;
   const double x119 = q1dot*q1dot;
   const double x120 = x119*x36;
   const double x121 = tau_load3 + x39*x44 - x41*x43;
   const double x122 = q1dot*x91;
   const double x123 = x119*x90;
   const double x124 = -x82;
   const double x125 = alpha3*(q1dot*x83 + q2dot*x124 + q3dot*x74 - xi3);
   const double x126 = fmin(fmax(x106 + x119*x91 - x122*x24 + x123 + x124*x80 - x125 + x18*x91 + x50*x83 + x74*x87, -tau_max3), tau_max3);
   const double x127 = x112*x15;
   const double x128 = sin_q2*x119;
   const double x129 = plant_l1*x128;
   const double x130 = tau_load2 + x41*(-x42 + x43) - x44*x45;
   const double x131 = ctrl_l1*x128;
   const double x132 = -x106;
   const double x133 = alpha2*(q1dot*x81 + q2dot*x75 + q3dot*x124 - xi2);
   const double x134 = fmin(fmax(-x100 - x105 - x107 - x123 + x124*x87 + x131*x56 + x131*x59 + x132 - x133 + x50*x81 + x75*x80 + x89 + x93, -tau_max2), tau_max2);
   const double x135 = dist_on*x130 - friction_b2*q2dot - x1*x129 - x115*x127 + x120 - x129*x4 + x134 - x23 + x26 - x29 + x31 + x34 + x40 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x37)
   ));
   const double x136 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x121 - friction_b3*q3dot - x114*x127 - x116*x118*x135 - x119*x21 - x120 + x126 - x18*x21 - x40 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x37)
   )))*1.0/(-x116*x118*x118 + x13 - x15*x114*x114);
   const double x137 = -x116*x118*x136 + x116*x135;
   const double x138 = -x101 + x92 + x98;
   const double x139 = x138 + x96 + x97;
   const double x140 = q1dot*x94;
   const double x141 = x140*x56;
   const double x142 = x140*x59;
   const double x143 = q1dot*x90;
   const double x144 = -q2dot*x91 + x122;
   const double x145 = x143 + x144;
   dx[0] = q1dot;
   dx[1] = x112*x15 - x114*x136*x15 - x117*x137;
   dx[2] = q2dot;
   dx[3] = x137;
   dx[4] = q3dot;
   dx[5] = x136;
   dx[6] = -q1dot*x139 + q2dot*(x141 + x142 - x143 + x92) + q3dot*x145 - x109 - x111;
   dx[7] = q1dot*(x139 - x141 - x142 + x143) - q3dot*x144 + x108 + x133 + x134 - x99;
   dx[8] = q1dot*(-x138 - x145) + q2dot*(x144 + x92) + x125 + x126 + x132;
   if (out) {
      const double x146 = ctrl_m3*ctrl_m3;
      const double x147 = x146*x63;
      const double x148 = ctrl_l1*x67;
      const double x149 = ctrl_d3*x146;
      const double x150 = x146*x72;
      const double x151 = ctrl_l2*x150;
      const double x152 = x151*x55;
      const double x153 = x151*x8;
      const double x154 = ctrl_l1*sin_q3*x153;
      const double x155 = ctrl_I3*x57 + ctrl_I3*x60 + x152 + x154 + x57*x73;
      const double x156 = -ctrl_I2*x64 - ctrl_l1*x56*x6*x69 - x147*x148 - x148*x149*x6 + x155 - x64*x66;
      const double x157 = ctrl_I2*ctrl_I3;
      const double x158 = ctrl_I1*ctrl_I2;
      const double x159 = ctrl_I1*ctrl_I3;
      const double x160 = ctrl_I1*x73;
      const double x161 = ctrl_I2*x73;
      const double x162 = ctrl_I3*x66;
      const double x163 = ctrl_I3*x68;
      const double x164 = x150*x67;
      const double x165 = ctrl_I1*x164;
      const double x166 = x150*x52;
      const double x167 = ctrl_I2*x166;
      const double x168 = x52*x65*(ctrl_m2*ctrl_m2);
      const double x169 = ctrl_I3*x168;
      const double x170 = x52*x67;
      const double x171 = x146*x170;
      const double x172 = ctrl_I3*x171;
      const double x173 = x170*x72*(ctrl_m3*ctrl_m3*ctrl_m3);
      const double x174 = x66*x73;
      const double x175 = ctrl_I3*x53;
      const double x176 = cos_q2*cos_q2;
      const double x177 = x176*x59;
      const double x178 = sin_q3*sin_q3;
      const double x179 = ctrl_d2*x53;
      const double x180 = 2*x179;
      const double x181 = x168*x176;
      const double x182 = x164*x178;
      const double x183 = x8*x8;
      const double x184 = x166*x183;
      const double x185 = 1.0/(ctrl_I1*x157 - 2*ctrl_d2*x175*x177 - x151*x176*x180 - x153*x180*x6 + x157*x51 + x157*x53 + x157*x54 + x158*x73 + x159*x66 + x159*x68 + x160*x66 + x161*x51 + x161*x53 + x162*x51 + x162*x54 + x163*x51 + x163*x53 + x164*x51 + x164*x53 - x165*x178 + x165 + x166*x66 - x167*x183 + x167 + x168*x73 - x169*x176 + x169 - x172*x176 + x172 - x173*x176 - x173*x178 - x173*x183 - 2*x173*x6*x8 + x173 + x174*x51 - x181*x73 - x182*x51 - x182*x53 - x184*x66);
      const double x186 = x125*x185;
      const double x187 = x157 + x161 + x162 + x163 + x164 + x174 - x182;
      const double x188 = x155 + x187;
      const double x189 = x133*x185;
      const double x190 = x102*x185;
      const double x191 = ctrl_I3*x51 + ctrl_I3*x54 + x159 + x160 + x166 + x175 - x184 + x51*x73 + x53*x73;
      const double x192 = ctrl_l2*x52;
      const double x193 = sin_q3*x149*x192;
      const double x194 = cos_q2*x147*x192;
      const double x195 = cos_q2*ctrl_m3*x179*x63;
      const double x196 = -ctrl_I1*x70 + x156 + x191 - x193 - x194 - x195 - x51*x70 - x53*x70;
      out[0] = x110;
      out[1] = x134;
      out[2] = x126;
      out[3] = dist_on*x46;
      out[4] = dist_on*x130;
      out[5] = dist_on*x121;
      out[6] = x156*x186 + x187*x190 + x188*x189;
      out[7] = x186*x196 + x188*x190 + x189*(ctrl_I3*x58 + ctrl_I3*x61 + 2*x152 + 2*x154 + x187 + x191 + x58*x73);
      out[8] = x156*x190 + x186*(ctrl_I1*x66 + ctrl_I1*x68 - ctrl_I1*x71 + ctrl_I2*x51 + ctrl_I2*x53 + ctrl_I2*x54 + x158 + x168 - x171*x176 + x171 - x177*x180 - x181 + x191 - 2*x193 - 2*x194 - 2*x195 + x51*x66 + x51*x68 - x51*x71 + x53*x68 - x53*x71 + x54*x66) + x189*x196;
      out[9] = x102;
      out[10] = x133;
      out[11] = x125;
      out[12] = x49;
      out[13] = x48;
      out[14] = x79;
      out[15] = x78;
      out[16] = x86;
      out[17] = x85;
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
   const double trig5 = trig[5], sin_q1 = trig[6], cos_q1 = trig[7], sin_q2 = trig[8], cos_q2 = trig[9];
   const double sin_q3 = trig[10], cos_q3 = trig[11], sin_qhat1 = trig[12], cos_qhat1 = trig[13];
   const double sin_qhat2 = trig[14], cos_qhat2 = trig[15], sin_qhat3 = trig[16], cos_qhat3 = trig[17];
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
   const double x14 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x15 = plant_d3*(cos_q1*x14 - sin_q1*x6);
   const double x16 = plant_g*plant_m3;
   const double x17 = x15*x16;
   const double x18 = -x17;
   const double x19 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x20 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x21 = plant_d3*(cos_q1*x6 + sin_q1*x14);
   const double x22 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x23 = plant_l1*sin_q1;
   const double x24 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x25 = plant_l2*x24;
   const double x26 = x15 + x25;
   const double x27 = dist_on*(tau_load1 + x19*(cos_q1*plant_l1 + x20 - x21) + x22*(x23 + x26));
   const double x28 = plant_g*x23;
   const double x29 = plant_g*x1*x24;
   const double x30 = x16*x25;
   const double x31 = q3dot*q3dot;
   const double x32 = cos_q3*x9;
   const double x33 = x31*x32;
   const double x34 = q2dot*q2dot;
   const double x35 = x14*x7;
   const double x36 = plant_l1*sin_q2;
   const double x37 = x34*x36;
   const double x38 = 2*q2dot;
   const double x39 = q3dot*x38;
   const double x40 = x32*x39;
   const double x41 = q1dot*x38;
   const double x42 = 2*q1dot*q3dot;
   const double x43 = x32*x42;
   const double x44 = x36*x41;
   const double x45 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double x46 = cos_qhat2*sin_qhat3;
   const double x47 = -cos_qhat3*sin_qhat2 + x46;
   const double x48 = ctrl_d3*ctrl_g*ctrl_m3*(cos_qhat1*x45 - sin_qhat1*x47);
   const double x49 = ctrl_g*sin_qhat1;
   const double x50 = ctrl_l1*ctrl_m3;
   const double x51 = ctrl_d2*ctrl_m2;
   const double x52 = ctrl_g*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x53 = x51*x52;
   const double x54 = ctrl_l2*ctrl_m3;
   const double x55 = x52*x54;
   const double x56 = -x47;
   const double x57 = ctrl_d3*x56;
   const double x58 = x50*x57;
   const double x59 = ctrl_d3*x54;
   const double x60 = sin_qhat3*x59;
   const double x61 = ctrl_d3*ctrl_d3;
   const double x62 = ctrl_m3*x61;
   const double x63 = ctrl_I3 + x62;
   const double x64 = -x60 + x63;
   const double x65 = x58 + x64;
   const double x66 = cos_qhat2*ctrl_l1;
   const double x67 = x51*x66;
   const double x68 = x54*x66;
   const double x69 = ctrl_d2*ctrl_d2;
   const double x70 = ctrl_m2*x69;
   const double x71 = ctrl_l2*ctrl_l2;
   const double x72 = ctrl_m3*x71;
   const double x73 = 2*x60;
   const double x74 = ctrl_I2 + x63 + x70 + x72 - x73;
   const double x75 = -x58 - x67 - x68 - x74;
   const double x76 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x77 = ctrl_l1*ctrl_l1;
   const double x78 = ctrl_m2*x77;
   const double x79 = ctrl_m3*x77;
   const double x80 = 2*x67;
   const double x81 = 2*x68;
   const double x82 = ctrl_I1 + 2*x58 + x74 + x76 + x78 + x79 + x80 + x81;
   const double x83 = alpha1*(what1*x82 + what2*x75 + what3*x65 - xi1);
   const double x84 = ref_amp1*trig0;
   const double x85 = -what1;
   const double x86 = ref_amp1*ref_freq1*trig1;
   const double x87 = -qhat1;
   const double x88 = ref_offset1 + x84;
   const double x89 = -kd1*(-x85 - x86) - kp1*(-x87 - x88) - x84*ref_freq1*ref_freq1;
   const double x90 = ref_amp2*trig2;
   const double x91 = -what2;
   const double x92 = ref_amp2*ref_freq2*trig3;
   const double x93 = -qhat2;
   const double x94 = ref_offset2 + x90;
   const double x95 = -kd2*(-x91 - x92) - kp2*(-x93 - x94) - x90*ref_freq2*ref_freq2;
   const double x96 = ref_amp3*trig4;
   const double x97 = -what3;
   const double x98 = ref_amp3*ref_freq3*trig5;
   const double x99 = -qhat3;
   const double x100 = ref_offset3 + x96;
   const double x101 = -kd3*(-x97 - x98) - kp3*(-x100 - x99) - x96*ref_freq3*ref_freq3;
   const double x102 = x101*x65 + x75*x95 + x82*x89;
   const double x103 = x102 - x83;
   const double x104 = what2*what2;
   const double x105 = ctrl_l1*sin_qhat2;
   const double x106 = x104*x105;
   const double x107 = what3*what3;
   const double x108 = cos_qhat3*x59;
   const double x109 = x107*x108;
   const double x110 = ctrl_d3*x45*x50;
   const double x111 = what3*x108;
   const double x112 = 2*what1;
   const double x113 = x111*x112;
   const double x114 = what2*x105;
   const double x115 = x114*x51;
   const double x116 = x114*x54;
   const double x117 = what3*x110;
   const double x118 = 2*what2;
   const double x119 = x111*x118;
   const double x120 = what2*x110;
   const double x121 = 2*what3*x120 - x104*x110 + x106*x51 + x106*x54 - x107*x110 - x109 - x112*x115 - x112*x116 - x112*x117 + x112*x120 - x113 + x119;
   const double x122 = ctrl_d1*ctrl_m1*x49 + ctrl_l1*ctrl_m2*x49 + x103 + x121 + x48 + x49*x50 + x53 + x55;
   const double x123 = -plant_d1*plant_g*plant_m1*sin_q1 - plant_m2*x28 - plant_m3*x28 - x1*x37 + x1*x44 + x122 + x18 + x27 - x29 - x30 + x31*x35 + x33 + x34*x35 - x35*x39 - x35*x41 + x35*x42 - x37*x4 + x4*x44 - x40 + x43;
   const double x124 = -x10 + x11;
   const double x125 = x124 + x8;
   const double x126 = -x12 - x3 - x5 - x8;
   const double x127 = 1.0/(x12 - x13*x126*x126);
   const double x128 = x126*x13;
   const double x129 = -x124 - x125*x128;
   const double x130 = dist_on*(tau_load3 + x15*x22 - x19*x21);
   const double x131 = dist_on*(tau_load2 + x19*(-x20 + x21) - x22*x26);
   const double x132 = x123*x13;
   const double x133 = q1dot*q1dot;
   const double x134 = x133*x35;
   const double x135 = x133*x36;
   const double x136 = -x64;
   const double x137 = alpha2*(what1*x75 + what2*x74 + what3*x136 - xi2);
   const double x138 = x101*x136 + x74*x95 + x75*x89;
   const double x139 = -x137 + x138;
   const double x140 = what1*what1;
   const double x141 = x105*x140;
   const double x142 = x110*x140;
   const double x143 = x109 + x113 + x141*x51 + x141*x54 - x142;
   const double x144 = -x119 + x139 + x143 - x48 - x53 - x55;
   const double x145 = -x1*x135 - x126*x132 + x131 + x134 - x135*x4 + x144 + x17 + x29 + x30 - x33 + x40 - x43;
   const double x146 = alpha3*(what1*x65 + what2*x136 + what3*x63 - xi3);
   const double x147 = x101*x63 + x136*x95 + x65*x89;
   const double x148 = -x146 + x147;
   const double x149 = what1*x108;
   const double x150 = x104*x108 + x108*x140 - x118*x149 + x142;
   const double x151 = x148 + x150 + x48;
   const double x152 = (-x125*x132 - x127*x129*x145 + x130 - x133*x32 - x134 + x151 + x18 - x32*x34 + x32*x41)*1.0/(x11 - x127*x129*x129 - x13*x125*x125);
   const double x153 = -x127*x129*x152 + x127*x145;
   const double x154 = -q1 - x87;
   const double x155 = x65*x65;
   const double x156 = x75*x75;
   const double x157 = x136*x136;
   const double x158 = 1.0/(2*x136*x65*x75 - x155*x74 - x156*x63 - x157*x82 + x63*x74*x82);
   const double x159 = x136*x75 - x65*x74;
   const double x160 = x136*x65 - x63*x75;
   const double x161 = ctrl_m3*ctrl_m3;
   const double x162 = x161*x57;
   const double x163 = ctrl_l1*x71;
   const double x164 = ctrl_d3*x161;
   const double x165 = x161*x61;
   const double x166 = ctrl_l2*x165;
   const double x167 = x166*x66;
   const double x168 = x166*x56;
   const double x169 = ctrl_l1*sin_qhat3*x168;
   const double x170 = ctrl_I3*x67 + ctrl_I3*x68 + x167 + x169 + x62*x67;
   const double x171 = -ctrl_I2*x58 - ctrl_l1*x46*x51*x59 - x162*x163 - x163*x164*x46 + x170 - x58*x70;
   const double x172 = ctrl_I2*ctrl_I3;
   const double x173 = ctrl_I1*ctrl_I2;
   const double x174 = ctrl_I1*ctrl_I3;
   const double x175 = ctrl_I1*x62;
   const double x176 = ctrl_I2*x62;
   const double x177 = ctrl_I3*x70;
   const double x178 = ctrl_I3*x72;
   const double x179 = x165*x71;
   const double x180 = ctrl_I1*x179;
   const double x181 = x165*x77;
   const double x182 = ctrl_I2*x181;
   const double x183 = x69*x77*(ctrl_m2*ctrl_m2);
   const double x184 = ctrl_I3*x183;
   const double x185 = x71*x77;
   const double x186 = x161*x185;
   const double x187 = ctrl_I3*x186;
   const double x188 = x185*x61*(ctrl_m3*ctrl_m3*ctrl_m3);
   const double x189 = x62*x70;
   const double x190 = ctrl_I3*x78;
   const double x191 = cos_qhat2*cos_qhat2;
   const double x192 = x191*x54;
   const double x193 = sin_qhat3*sin_qhat3;
   const double x194 = ctrl_d2*x78;
   const double x195 = 2*x194;
   const double x196 = x183*x191;
   const double x197 = x179*x193;
   const double x198 = x56*x56;
   const double x199 = x181*x198;
   const double x200 = 1.0/(ctrl_I1*x172 - 2*ctrl_d2*x190*x192 - x166*x191*x195 - x168*x195*x46 + x172*x76 + x172*x78 + x172*x79 + x173*x62 + x174*x70 + x174*x72 + x175*x70 + x176*x76 + x176*x78 + x177*x76 + x177*x79 + x178*x76 + x178*x78 + x179*x76 + x179*x78 - x180*x193 + x180 + x181*x70 - x182*x198 + x182 + x183*x62 - x184*x191 + x184 - x187*x191 + x187 - x188*x191 - x188*x193 - x188*x198 - 2*x188*x46*x56 + x188 + x189*x76 - x196*x62 - x197*x76 - x197*x78 - x199*x70);
   const double x201 = x146*x200;
   const double x202 = x172 + x176 + x177 + x178 + x179 + x189 - x197;
   const double x203 = x170 + x202;
   const double x204 = x137*x200;
   const double x205 = x200*x83;
   const double x206 = x171*x201 + x202*x205 + x203*x204;
   const double x207 = -q2 - x93;
   const double x208 = -x136*x82 + x65*x75;
   const double x209 = ctrl_I3*x76 + ctrl_I3*x79 + x174 + x175 + x181 + x190 - x199 + x62*x76 + x62*x78;
   const double x210 = ctrl_l2*x77;
   const double x211 = sin_qhat3*x164*x210;
   const double x212 = cos_qhat2*x162*x210;
   const double x213 = cos_qhat2*ctrl_m3*x194*x57;
   const double x214 = -ctrl_I1*x60 + x171 + x209 - x211 - x212 - x213 - x60*x76 - x60*x78;
   const double x215 = x201*x214 + x203*x205 + x204*(ctrl_I3*x80 + ctrl_I3*x81 + 2*x167 + 2*x169 + x202 + x209 + x62*x80);
   const double x216 = -q3 - x99;
   const double x217 = x171*x205 + x201*(ctrl_I1*x70 + ctrl_I1*x72 - ctrl_I1*x73 + ctrl_I2*x76 + ctrl_I2*x78 + ctrl_I2*x79 + x173 + x183 - x186*x191 + x186 - x192*x195 - x196 + x209 - 2*x211 - 2*x212 - 2*x213 + x70*x76 + x70*x79 + x72*x76 + x72*x78 - x73*x76 - x73*x78) + x204*x214;
   const double x218 = x111 + x117 - x120;
   const double x219 = x115 + x116 + x218;
   const double x220 = what1*x105;
   const double x221 = x220*x51;
   const double x222 = x220*x54;
   const double x223 = what1*x110;
   const double x224 = -what2*x108 + x149;
   const double x225 = x223 + x224;
   dx[0] = q1dot;
   dx[1] = x123*x13 - x125*x13*x152 - x128*x153;
   dx[2] = q2dot;
   dx[3] = x153;
   dx[4] = q3dot;
   dx[5] = x152;
   dx[6] = -2*theta1*x154 - x85;
   dx[7] = hgo_uses_tauhat*x206 - x154*theta1*theta1 + x158*(x103*(-x157 + x63*x74) + x139*x160 + x148*x159);
   dx[8] = -2*theta2*x207 - x91;
   dx[9] = hgo_uses_tauhat*x215 + x158*(x103*x160 + x139*(-x155 + x63*x82) + x148*x208) - x207*theta2*theta2;
   dx[10] = -2*theta3*x216 - x97;
   dx[11] = hgo_uses_tauhat*x217 + x158*(x103*x159 + x139*x208 + x148*(-x156 + x74*x82)) - x216*theta3*theta3;
   dx[12] = -what1*x219 + what2*(x111 + x221 + x222 - x223) + what3*x225 + x102 + x121;
   dx[13] = what1*(x219 - x221 - x222 + x223) - 3*what2*x111 - what3*x224 + x138 + x143;
   dx[14] = what1*(-x218 - x225) + what2*(x111 + x224) + x147 + x150;
   if (out) {
      out[0] = x122;
      out[1] = x144;
      out[2] = x151;
      out[3] = x27;
      out[4] = x131;
      out[5] = x130;
      out[6] = x206;
      out[7] = x215;
      out[8] = x217;
      out[9] = x83;
      out[10] = x137;
      out[11] = x146;
      out[12] = x88;
      out[13] = x86;
      out[14] = x94;
      out[15] = x92;
      out[16] = x100;
      out[17] = x98;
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
   const double trig5 = trig[5], sin_q1 = trig[6], cos_q1 = trig[7], sin_q2 = trig[8], cos_q2 = trig[9];
   const double sin_q3 = trig[10], cos_q3 = trig[11], sin_qhat1 = trig[12], cos_qhat1 = trig[13];
   const double sin_qhat2 = trig[14], cos_qhat2 = trig[15], sin_qhat3 = trig[16], cos_qhat3 = trig[17];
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
   const double x36 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x37 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x38 = plant_d3*(cos_q1*x6 + sin_q1*x31);
   const double x39 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x40 = x28 + x34;
   const double x41 = tau_load1 + x36*(cos_q1*plant_l1 + x37 - x38) + x39*(x14 + x40);
   const double x42 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double x43 = cos_qhat2*sin_qhat3;
   const double x44 = -cos_qhat3*sin_qhat2 + x43;
   const double x45 = ctrl_d3*ctrl_g*ctrl_m3*(cos_qhat1*x42 - sin_qhat1*x44);
   const double x46 = ctrl_d2*ctrl_m2;
   const double x47 = ctrl_g*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x48 = x46*x47;
   const double x49 = ctrl_l2*ctrl_m3;
   const double x50 = x47*x49;
   const double x51 = ctrl_l1*ctrl_m3;
   const double x52 = -x44;
   const double x53 = ctrl_d3*x52;
   const double x54 = x51*x53;
   const double x55 = ctrl_d3*x49;
   const double x56 = sin_qhat3*x55;
   const double x57 = ctrl_d3*ctrl_d3;
   const double x58 = ctrl_m3*x57;
   const double x59 = ctrl_I3 + x58;
   const double x60 = -x56 + x59;
   const double x61 = x54 + x60;
   const double x62 = cos_qhat2*ctrl_l1;
   const double x63 = x46*x62;
   const double x64 = x49*x62;
   const double x65 = ctrl_d2*ctrl_d2;
   const double x66 = ctrl_m2*x65;
   const double x67 = ctrl_l2*ctrl_l2;
   const double x68 = ctrl_m3*x67;
   const double x69 = 2*x56;
   const double x70 = ctrl_I2 + x59 + x66 + x68 - x69;
   const double x71 = -x54 - x63 - x64 - x70;
   const double x72 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x73 = ctrl_l1*ctrl_l1;
   const double x74 = ctrl_m2*x73;
   const double x75 = ctrl_m3*x73;
   const double x76 = 2*x63;
   const double x77 = 2*x64;
   const double x78 = ctrl_I1 + 2*x54 + x70 + x72 + x74 + x75 + x76 + x77;
   const double x79 = alpha1*(what1*x78 + what2*x71 + what3*x61 - xi1);
   const double x80 = -x79;
   const double x81 = ctrl_g*sin_qhat1;
   const double x82 = ctrl_d1*ctrl_m1*x81;
   const double x83 = ctrl_l1*ctrl_m2*x81;
   const double x84 = x51*x81;
   const double x85 = ref_amp1*trig0;
   const double x86 = -what1;
   const double x87 = ref_amp1*ref_freq1*trig1;
   const double x88 = -qhat1;
   const double x89 = ref_offset1 + x85;
   const double x90 = -kd1*(-x86 - x87) - kp1*(-x88 - x89) - x85*ref_freq1*ref_freq1;
   const double x91 = ref_amp2*trig2;
   const double x92 = -what2;
   const double x93 = ref_amp2*ref_freq2*trig3;
   const double x94 = -qhat2;
   const double x95 = ref_offset2 + x91;
   const double x96 = -kd2*(-x92 - x93) - kp2*(-x94 - x95) - x91*ref_freq2*ref_freq2;
   const double x97 = ref_amp3*trig4;
   const double x98 = -what3;
   const double x99 = ref_amp3*ref_freq3*trig5;
   const double x100 = -qhat3;
   const double x101 = ref_offset3 + x97;
   const double x102 = -kd3*(-x98 - x99) - kp3*(-x100 - x101) - x97*ref_freq3*ref_freq3;
   const double x103 = what2*what2;
   const double x104 = ctrl_l1*sin_qhat2;
   const double x105 = x103*x104;
   const double x106 = ctrl_d3*x42*x51;
   const double x107 = what3*what3;
   const double x108 = what2*x104;
   const double x109 = x108*x46;
   const double x110 = 2*what1;
   const double x111 = x108*x49;
   const double x112 = what3*x106;
   const double x113 = what2*x106;
   const double x114 = cos_qhat3*x55;
   const double x115 = x107*x114;
   const double x116 = what3*x114;
   const double x117 = x110*x116;
   const double x118 = what2*x116;
   const double x119 = 2*x118;
   const double x120 = -x115 - x117 + x119;
   const double x121 = 2*what3*x113 - x103*x106 + x105*x46 + x105*x49 - x106*x107 - x109*x110 - x110*x111 - x110*x112 + x110*x113 + x120;
   const double x122 = fmin(fmax(x102*x61 + x121 + x45 + x48 + x50 + x71*x96 + x78*x90 + x80 + x82 + x83 + x84, -tau_max1), tau_max1);
   const double x123 = -x122;
   const double x124 = dist_on*x41 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x31 + plant_d3*plant_l1*plant_m3*x16*x31 + plant_d3*plant_l1*plant_m3*x24*x31 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x15 - plant_m3*x15 - q1dot*x21*x32 - x1*x18 - x123 - x18*x4 + x20 - x22*x32 - x23 + x25 - x27 - x30 - x35 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x33)
   ));
   const double x125 = -x10 + x11;
   const double x126 = x125 + x8;
   const double x127 = -x12 - x3 - x5 - x8;
   const double x128 = 1.0/(x12 - x13*x127*x127);
   const double x129 = x127*x13;
   const double x130 = -x125 - x126*x129;
   const double x131 = q1dot*q1dot;
   const double x132 = x131*x32;
   const double x133 = tau_load3 + x34*x39 - x36*x38;
   const double x134 = -x60;
   const double x135 = alpha3*(what1*x61 + what2*x134 + what3*x59 - xi3);
   const double x136 = what1*what1;
   const double x137 = what1*x114;
   const double x138 = x106*x136;
   const double x139 = x138 + x45;
   const double x140 = -2*what2*x137 + x103*x114 + x114*x136 + x139;
   const double x141 = fmin(fmax(x102*x59 + x134*x96 - x135 + x140 + x61*x90, -tau_max3), tau_max3);
   const double x142 = -x141;
   const double x143 = x124*x13;
   const double x144 = x131*x17;
   const double x145 = tau_load2 + x36*(-x37 + x38) - x39*x40;
   const double x146 = x104*x136;
   const double x147 = x146*x46;
   const double x148 = x146*x49;
   const double x149 = -x45;
   const double x150 = alpha2*(what1*x71 + what2*x70 + what3*x134 - xi2);
   const double x151 = fmin(fmax(x102*x134 + x115 + x117 - x119 - x138 + x147 + x148 + x149 - x150 - x48 - x50 + x70*x96 + x71*x90, -tau_max2), tau_max2);
   const double x152 = dist_on*x145 - friction_b2*q2dot - x1*x144 - x127*x143 + x132 - x144*x4 + x151 - x20 + x23 - x25 + x27 + x30 + x35 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x33)
   ));
   const double x153 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x133 - friction_b3*q3dot - x126*x143 - x128*x130*x152 - x131*x19 - x132 - x142 - x16*x19 - x35 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x33)
   )))*1.0/(x11 - x128*x130*x130 - x13*x126*x126);
   const double x154 = -x128*x130*x153 + x128*x152;
   const double x155 = -q1 - x88;
   const double x156 = ctrl_m3*ctrl_m3;
   const double x157 = x156*x53;
   const double x158 = ctrl_l1*x67;
   const double x159 = ctrl_d3*x156;
   const double x160 = x156*x57;
   const double x161 = ctrl_l2*x160;
   const double x162 = x161*x62;
   const double x163 = x161*x52;
   const double x164 = ctrl_l1*sin_qhat3*x163;
   const double x165 = ctrl_I3*x63 + ctrl_I3*x64 + x162 + x164 + x58*x63;
   const double x166 = -ctrl_I2*x54 - ctrl_l1*x43*x46*x55 - x157*x158 - x158*x159*x43 + x165 - x54*x66;
   const double x167 = ctrl_I2*ctrl_I3;
   const double x168 = ctrl_I1*ctrl_I2;
   const double x169 = ctrl_I1*ctrl_I3;
   const double x170 = ctrl_I1*x58;
   const double x171 = ctrl_I2*x58;
   const double x172 = ctrl_I3*x66;
   const double x173 = ctrl_I3*x68;
   const double x174 = x160*x67;
   const double x175 = ctrl_I1*x174;
   const double x176 = x160*x73;
   const double x177 = ctrl_I2*x176;
   const double x178 = x65*x73*(ctrl_m2*ctrl_m2);
   const double x179 = ctrl_I3*x178;
   const double x180 = x67*x73;
   const double x181 = x156*x180;
   const double x182 = ctrl_I3*x181;
   const double x183 = x180*x57*(ctrl_m3*ctrl_m3*ctrl_m3);
   const double x184 = x58*x66;
   const double x185 = ctrl_I3*x74;
   const double x186 = cos_qhat2*cos_qhat2;
   const double x187 = x186*x49;
   const double x188 = sin_qhat3*sin_qhat3;
   const double x189 = ctrl_d2*x74;
   const double x190 = 2*x189;
   const double x191 = x178*x186;
   const double x192 = x174*x188;
   const double x193 = x52*x52;
   const double x194 = x176*x193;
   const double x195 = 1.0/(ctrl_I1*x167 - 2*ctrl_d2*x185*x187 - x161*x186*x190 - x163*x190*x43 + x167*x72 + x167*x74 + x167*x75 + x168*x58 + x169*x66 + x169*x68 + x170*x66 + x171*x72 + x171*x74 + x172*x72 + x172*x75 + x173*x72 + x173*x74 + x174*x72 + x174*x74 - x175*x188 + x175 + x176*x66 - x177*x193 + x177 + x178*x58 - x179*x186 + x179 - x182*x186 + x182 - x183*x186 - x183*x188 - x183*x193 - 2*x183*x43*x52 + x183 + x184*x72 - x191*x58 - x192*x72 - x192*x74 - x194*x66);
   const double x196 = x135*x195;
   const double x197 = x167 + x171 + x172 + x173 + x174 + x184 - x192;
   const double x198 = x165 + x197;
   const double x199 = x150*x195;
   const double x200 = x195*x79;
   const double x201 = x166*x196 + x197*x200 + x198*x199;
   const double x202 = x61*x61;
   const double x203 = x71*x71;
   const double x204 = x134*x134;
   const double x205 = 1.0/(2*x134*x61*x71 - x202*x70 - x203*x59 - x204*x78 + x59*x70*x78);
   const double x206 = x134*x71 - x61*x70;
   const double x207 = -x140 - x142;
   const double x208 = x134*x61 - x59*x71;
   const double x209 = x151 + x48 + x50;
   const double x210 = x120 + x139 - x147 - x148 + x209;
   const double x211 = x123 + x45 + x48 + x50 + x82 + x83 + x84;
   const double x212 = -x121 - x211;
   const double x213 = -q2 - x94;
   const double x214 = -x134*x78 + x61*x71;
   const double x215 = ctrl_I3*x72 + ctrl_I3*x75 + x169 + x170 + x176 + x185 - x194 + x58*x72 + x58*x74;
   const double x216 = ctrl_l2*x73;
   const double x217 = sin_qhat3*x159*x216;
   const double x218 = cos_qhat2*x157*x216;
   const double x219 = cos_qhat2*ctrl_m3*x189*x53;
   const double x220 = -ctrl_I1*x56 + x166 + x215 - x217 - x218 - x219 - x56*x72 - x56*x74;
   const double x221 = x196*x220 + x198*x200 + x199*(ctrl_I3*x76 + ctrl_I3*x77 + 2*x162 + 2*x164 + x197 + x215 + x58*x76);
   const double x222 = -q3 - x100;
   const double x223 = x166*x200 + x196*(ctrl_I1*x66 + ctrl_I1*x68 - ctrl_I1*x69 + ctrl_I2*x72 + ctrl_I2*x74 + ctrl_I2*x75 + x168 + x178 - x181*x186 + x181 - x187*x190 - x191 + x215 - 2*x217 - 2*x218 - 2*x219 + x66*x72 + x66*x75 + x68*x72 + x68*x74 - x69*x72 - x69*x74) + x199*x220;
   const double x224 = x112 - x113 + x116;
   const double x225 = x109 + x111 + x224;
   const double x226 = what1*x104;
   const double x227 = x226*x46;
   const double x228 = x226*x49;
   const double x229 = what1*x106;
   const double x230 = -what2*x114 + x137;
   const double x231 = x229 + x230;
   dx[0] = q1dot;
   dx[1] = x124*x13 - x126*x13*x153 - x129*x154;
   dx[2] = q2dot;
   dx[3] = x154;
   dx[4] = q3dot;
   dx[5] = x153;
   dx[6] = -2*theta1*x155 - x86;
   dx[7] = hgo_uses_tauhat*x201 - x155*theta1*theta1 + x205*(x206*x207 + x208*x210 + x212*(-x204 + x59*x70));
   dx[8] = -2*theta2*x213 - x92;
   dx[9] = hgo_uses_tauhat*x221 + x205*(x207*x214 + x208*x212 + x210*(-x202 + x59*x78)) - x213*theta2*theta2;
   dx[10] = -2*theta3*x222 - x98;
   dx[11] = hgo_uses_tauhat*x223 + x205*(x206*x212 + x207*(-x203 + x70*x78) + x210*x214) - x222*theta3*theta3;
   dx[12] = -what1*x225 + what2*(x116 + x227 + x228 - x229) + what3*x231 - x211 - x80;
   dx[13] = what1*(x225 - x227 - x228 + x229) - what3*x230 - x118 + x150 + x209 + x45;
   dx[14] = what1*(-x224 - x231) + what2*(x116 + x230) + x135 + x141 + x149;
   if (out) {
      out[0] = x122;
      out[1] = x151;
      out[2] = x141;
      out[3] = dist_on*x41;
      out[4] = dist_on*x145;
      out[5] = dist_on*x133;
      out[6] = x201;
      out[7] = x221;
      out[8] = x223;
      out[9] = x79;
      out[10] = x150;
      out[11] = x135;
      out[12] = x89;
      out[13] = x87;
      out[14] = x95;
      out[15] = x93;
      out[16] = x101;
      out[17] = x99;
   }
}
