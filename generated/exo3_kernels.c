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
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0];
   const double x0 = plant_l1*plant_l1;
   const double plant_d2 = p->plant.d[1];
   const double q2 = in[1];
   const double cos_q2 = cos(q2);
   const double x1 = cos_q2*plant_l1;
   const double x2 = plant_d2*plant_m2*x1;
   const double plant_l2 = p->plant.l[1];
   const double x3 = plant_l2*plant_m3;
   const double x4 = x1*x3;
   const double plant_d3 = p->plant.d[2];
   const double sin_q2 = sin(q2);
   const double q3 = in[2];
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double x5 = plant_d3*plant_l1*plant_m3*sin_q2_m_q3;
   const double plant_I2 = p->plant.I[1];
   const double x6 = plant_d3*sin_q3*x3;
   const double plant_I3 = p->plant.I[2];
   const double x7 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x8 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x6 + x7;
   out[0] = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + 2*x2 + 2*x4 + 2*x5 + x8;
   const double x9 = -x2 - x4 - x5 - x8;
   out[1] = x9;
   const double x10 = -x6 + x7;
   const double x11 = x10 + x5;
   out[2] = x11;
   out[3] = x9;
   out[4] = x8;
   const double x12 = -x10;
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
   const double plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double qdot1 = in[1], qdot2 = in[3], qdot3 = in[5], q2 = in[2];
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double q3 = in[4];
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
   out[0] = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*qdot1*qdot2 + 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*qdot2*qdot3 + plant_d2*plant_l1*plant_m2*sin_q2*x0 + plant_l1*plant_l2*plant_m3*sin_q2*x0 - plant_l1*x0*x1 - x10*x9 - x12 - x2*x3 - x3*x5 - x6*x9;
   const double x13 = qdot1*qdot1;
   const double x14 = x13*x7;
   const double x15 = x13*x3;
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
   const double plant_d1 = p->plant.d[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double q1 = in[0];
   const double sin_q1 = sin(q1);
   const double plant_g = p->plant.g;
   const double x0 = plant_g*sin_q1;
   const double plant_m3 = p->plant.m[2];
   const double x1 = plant_g*plant_m3;
   const double plant_d2 = p->plant.d[1];
   const double plant_l2 = p->plant.l[1];
   const double q2 = in[1];
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double plant_d3 = p->plant.d[2];
   const double q3 = in[2];
   const double cos_q1_m_q2_p_q3 = cos(q1 - q2 + q3);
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
   const double plant_l1 = p->plant.l[0];
   const double q1 = in[0];
   const double cos_q1 = cos(q1);
   const double plant_l2 = p->plant.l[1];
   const double q2 = in[1];
   const double cos_q1_m_q2 = cos(q1 - q2);
   const double plant_d3 = p->plant.d[2];
   const double q3 = in[2];
   const double sin_q1_m_q2_p_q3 = sin(q1 - q2 + q3);
   const double x0 = -plant_d3*sin_q1_m_q2_p_q3;
   const double x1 = cos_q1_m_q2*plant_l2 + x0;
   out[0] = cos_q1*plant_l1 + x1;
   out[1] = -x1;
   out[2] = x0;
   const double sin_q1 = sin(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double cos_q1_m_q2_p_q3 = cos(q1 - q2 + q3);
   const double x2 = cos_q1_m_q2_p_q3*plant_d3;
   const double x3 = plant_l2*sin_q1_m_q2 + x2;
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
   const double plant_d3 = p->plant.d[2];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double q1 = in[0];
   const double sin_q1 = sin(q1);
   const double q2 = in[1];
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double q3 = in[2];
   const double cos_q1_m_q2_p_q3 = cos(q1 - q2 + q3);
   out[0] = cos_q1_m_q2_p_q3*plant_d3 + plant_l1*sin_q1 + plant_l2*sin_q1_m_q2;
   const double plant_l3 = p->plant.l[2];
   const double cos_q1 = cos(q1);
   const double cos_q1_m_q2 = cos(q1 - q2);
   const double sin_q1_m_q2_p_q3 = sin(q1 - q2 + q3);
   out[1] = -cos_q1*plant_l1 - cos_q1_m_q2*plant_l2 + plant_d3*sin_q1_m_q2_p_q3 + plant_l1 + plant_l2 + plant_l3;
}

/* forward dynamics qddot = M^-1 (tau - c - G), no interaction (eq. 1, 4)
 *   in[9]: q1, qdot1, q2, qdot2, q3, qdot3, tau1, tau2, tau3
 *   out[3]: q1ddot, q2ddot, q3ddot
 */
void exo3_lagrangian_qddot(const double * in, const void * params, double * out)
{
   const exo3_params *p = (const exo3_params *)params;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0];
   const double x0 = plant_l1*plant_l1;
   const double q2 = in[2];
   const double cos_q2 = cos(q2);
   const double plant_d2 = p->plant.d[1];
   const double x1 = plant_l1*plant_m2;
   const double x2 = plant_d2*x1;
   const double x3 = cos_q2*x2;
   const double plant_l2 = p->plant.l[1];
   const double x4 = plant_l1*plant_m3;
   const double x5 = plant_l2*x4;
   const double x6 = cos_q2*x5;
   const double sin_q2 = sin(q2);
   const double q3 = in[4];
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double plant_d3 = p->plant.d[2];
   const double x7 = plant_d3*x4;
   const double x8 = sin_q2_m_q3*x7;
   const double plant_I2 = p->plant.I[1];
   const double x9 = plant_d3*plant_l2*plant_m3;
   const double x10 = sin_q3*x9;
   const double plant_I3 = p->plant.I[2];
   const double x11 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x12 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x10 + x11;
   const double x13 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x12 + 2*x3 + 2*x6 + 2*x8);
   const double qdot1 = in[1], qdot2 = in[3], qdot3 = in[5], tau1 = in[6], q1 = in[0];
   const double sin_q1 = sin(q1);
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_g = p->plant.g;
   const double x14 = plant_g*plant_m3;
   const double cos_q1 = cos(q1);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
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
   const double x31 = x13*x29;
   const double tau3 = in[8];
   const double x30 = 1.0/(x12 - x13*x29*x29);
   const double x32 = -x27 - x28*x31;
   const double x33 = x13*x26;
   const double x34 = qdot1*qdot1;
   const double x36 = x15 + x20*x34;
   const double tau2 = in[7];
   const double x35 = sin_q2*x34;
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
   out[0] = 0;
   out[1] = 1;
   out[2] = 0;
   out[3] = 0;
   out[4] = 0;
   out[5] = 0;
   const double q1 = in[0];
   const double cos_q1 = cos(q1);
   const double plant_g = p->plant.g;
   const double x0 = cos_q1*plant_g;
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x1 = plant_d1*plant_m1;
   const double plant_l1 = p->plant.l[0];
   const double plant_m2 = p->plant.m[1];
   const double x2 = plant_l1*plant_m2;
   const double plant_m3 = p->plant.m[2];
   const double x3 = plant_g*plant_m3;
   const double x4 = plant_l1*x3;
   const double q3 = in[4];
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double sin_q1 = sin(q1);
   const double q2 = in[2];
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double plant_d3 = p->plant.d[2];
   const double x5 = plant_d3*x3;
   const double x6 = sin_q1_m_q2_p_q3*x5;
   const double x7 = -x6;
   const double plant_d2 = p->plant.d[1];
   const double x8 = plant_d2*plant_g*plant_m2;
   const double x9 = cos_q1_m_q2*x8;
   const double plant_l2 = p->plant.l[1];
   const double x10 = plant_l2*x3;
   const double x11 = cos_q1_m_q2*x10;
   const double x12 = x11 + x7 + x9;
   const double x13 = -cos_q1*x4 - x0*x1 - x0*x2 - x12;
   const double plant_I1 = p->plant.I[0];
   const double x14 = plant_l1*plant_l1;
   const double x15 = plant_d2*x2;
   const double x16 = cos_q2*x15;
   const double x17 = plant_l1*plant_m3;
   const double x18 = plant_l2*x17;
   const double x19 = cos_q2*x18;
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double x20 = plant_d3*x17;
   const double x21 = sin_q2_m_q3*x20;
   const double x22 = 2*x21;
   const double plant_I2 = p->plant.I[1];
   const double x23 = plant_d3*plant_l2*plant_m3;
   const double x24 = sin_q3*x23;
   const double x25 = 2*x24;
   const double plant_I3 = p->plant.I[2];
   const double x26 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x27 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - x25 + x26;
   const double x28 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x14 + plant_m3*x14 + 2*x16 + 2*x19 + x22 + x27);
   const double x29 = -x24 + x26;
   const double x30 = x21 + x29;
   const double x34 = x28*x30;
   const double x31 = -x16 - x19 - x21 - x27;
   const double x32 = x27 - x28*x31*x31;
   const double x33 = 1.0/x32;
   const double x35 = -x29 - x31*x34;
   const double x36 = x35*x35;
   const double x37 = 1.0/(x26 - x28*x30*x30 - x33*x36);
   const double x38 = x13*x28;
   const double x39 = x12 - x31*x38;
   const double x40 = x37*(-x30*x38 - x33*x35*x39 - x7);
   const double x41 = x33*x35;
   const double x42 = x33*x39 - x40*x41;
   const double x43 = x28*x31;
   out[6] = x13*x28 - x34*x40 - x42*x43;
   const double friction_b1 = p->friction_b[0];
   const double friction_fc1 = p->friction_fc[0];
   const double x44 = friction_fc1 == 0;
   const double friction_eps = p->friction_eps;
   const double x45 = 1.0/friction_eps;
   const double qdot1 = in[1];
   const double x46 = tanh(qdot1*x45);
   const double qdot3 = in[5];
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x47 = cos_q2_m_q3*x20;
   const double x48 = 2*x47;
   const double qdot2 = in[3];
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
   const double x63 = x28*x59;
   const double x61 = qdot1*x55;
   const double x62 = qdot1*x57;
   const double x64 = -x31*x63 - x53 + x60 - x61 - x62;
   const double x65 = qdot2*x52;
   const double x66 = qdot1*x52;
   const double x67 = -x65 + x66;
   const double x68 = x37*(-x30*x63 - x33*x35*x64 - x60 - x67);
   const double x69 = x33*x64 - x41*x68;
   out[7] = x28*x59 - x34*x68 - x43*x69;
   const double x70 = qdot2*qdot2;
   const double x71 = x21*x70;
   const double x72 = qdot3*qdot3;
   const double x73 = x21*x72;
   const double x74 = qdot1*x22;
   const double x75 = qdot2*x74;
   const double x76 = qdot3*x74;
   const double x77 = qdot2*qdot3;
   const double x78 = x22*x77;
   const double friction_b3 = p->friction_b[2];
   const double friction_fc3 = p->friction_fc[2];
   const double tau3 = in[8];
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x79 = cos_q1_m_q2_p_q3*x5;
   const double x80 = qdot1*qdot1;
   const double x81 = x47*x80;
   const double x82 = friction_fc3 == 0;
   const double x83 = tanh(qdot3*x45);
   const double tau1 = in[6];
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
   const double friction_b2 = p->friction_b[1];
   const double friction_fc2 = p->friction_fc[1];
   const double tau2 = in[7];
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
   out[8] = -x104*x34 - x105*x43 + x28*x99;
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
   out[9] = x107*x28 - x110*x34 - x111*x43;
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
   out[10] = x117*x28 - x120*x34 - x121*x43;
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
   const double x128 = x33*x43;
   const double x129 = x128*x35;
   const double x130 = x37*(x129 - x34);
   const double x131 = -x128 - x130*x41;
   out[39] = -x130*x34 - x131*x43 + x28;
   const double x132 = x33 + x36*x37*1.0/(x32*x32);
   out[40] = -x132*x43 + x28*x30*x33*x35*x37;
   out[41] = x129*x37 - x34*x37;
   out[42] = 0;
   out[43] = 0;
   out[44] = 0;
   out[45] = x131;
   out[46] = x132;
   const double x133 = -x37*x41;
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
   const double plant_l1 = p->plant.l[0];
   const double q1 = in[0];
   const double sin_q1 = sin(q1);
   const double plant_l2 = p->plant.l[1];
   const double q2 = in[2];
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double plant_d3 = p->plant.d[2];
   const double q3 = in[4];
   const double cos_q1_m_q2_p_q3 = cos(q1 - q2 + q3);
   const double x0 = cos_q1_m_q2_p_q3*plant_d3;
   const double x1 = plant_l2*sin_q1_m_q2 + x0;
   const double x2 = plant_l1*sin_q1 + x1;
   const double k12 = p->k[0][1];
   const double x3 = k12*x2;
   const double cos_q1 = cos(q1);
   const double cos_q1_m_q2 = cos(q1 - q2);
   const double sin_q1_m_q2_p_q3 = sin(q1 - q2 + q3);
   const double x4 = plant_d3*sin_q1_m_q2_p_q3;
   const double x5 = cos_q1_m_q2*plant_l2 - x4;
   const double x6 = cos_q1*plant_l1 + x5;
   const double k11 = p->k[0][0];
   const double x7 = k11*x6;
   const double k22 = p->k[1][1], k32 = p->k[2][1];
   const double qdot1 = in[1], qdot2 = in[3], qdot3 = in[5];
   const double r12 = p->r[0][1], r22 = p->r[1][1], r32 = p->r[2][1];
   const double x8 = k12*(q1 - qdot1*r12) + k22*(q2 - qdot2*r22) + k32*(q3 - qdot3*r32);
   const double k21 = p->k[1][0], k31 = p->k[2][0];
   const double r11 = p->r[0][0], r21 = p->r[1][0], r31 = p->r[2][0];
   const double x9 = k11*(q1 - qdot1*r11) + k21*(q2 - qdot2*r21) + k31*(q3 - qdot3*r31);
   out[0] = -x2*x9 + x3 + x6*x8 + x7;
   out[1] = -r11*x7 - r12*x3;
   const double x10 = k21*x6;
   const double x11 = k22*x2;
   const double x12 = -x5;
   const double x13 = x1*x9 + x12*x8;
   out[2] = x10 + x11 + x13;
   out[3] = -r21*x10 - r22*x11;
   const double x14 = x0*x9 + x4*x8;
   out[4] = k31*x6 + k32*x2 - x14;
   out[5] = -k31*r31*x6 - k32*r32*x2;
   const double x15 = k11*x12;
   const double x16 = -x1;
   const double x17 = k12*x16;
   out[6] = x13 + x15 + x17;
   out[7] = -r11*x15 - r12*x17;
   const double x18 = k21*x12;
   const double x19 = k22*x16;
   out[8] = x16*x9 + x18 + x19 + x5*x8;
   out[9] = -r21*x18 - r22*x19;
   const double x20 = k31*x12;
   const double x21 = k32*x16;
   out[10] = x14 + x20 + x21;
   out[11] = -r31*x20 - r32*x21;
   out[12] = cos_q1_m_q2_p_q3*k12*plant_d3 - k11*x4 - x14;
   out[13] = k11*plant_d3*r11*sin_q1_m_q2_p_q3 - k12*r12*x0;
   const double x22 = k22*x0;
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
   out[0] = 0;
   const double y1 = in[6], y2 = in[7], y3 = in[8], q2 = in[2];
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double q3 = in[4];
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_l1 = p->plant.l[0];
   const double plant_d3 = p->plant.d[2];
   const double plant_m3 = p->plant.m[2];
   const double x0 = plant_d3*plant_m3;
   const double x1 = plant_l1*x0;
   const double x2 = cos_q2_m_q3*x1;
   const double x3 = plant_l1*sin_q2;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x4 = plant_d2*plant_m2;
   const double x5 = x3*x4;
   const double plant_l2 = p->plant.l[1];
   const double x6 = plant_l2*plant_m3;
   const double x7 = x3*x6;
   const double x8 = -x2 + x5 + x7;
   const double x9 = 2*x2;
   out[1] = x2*y3 + x8*y2 + y1*(-2*x5 - 2*x7 + x9);
   const double x10 = plant_d3*x6;
   const double x11 = cos_q3*x10;
   const double x12 = 2*x11;
   const double x13 = x12 + x2;
   const double x14 = x11 + x2;
   const double x15 = -x14;
   out[2] = x13*y2 + x15*y3 + y1*(-x12 - x9);
   out[3] = 0;
   out[4] = x8*y1;
   out[5] = x11*y3 - x12*y2 + x13*y1;
   out[6] = 0;
   out[7] = x2*y1;
   out[8] = x11*y2 + x15*y1;
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double plant_g = p->plant.g;
   const double q1 = in[0];
   const double cos_q1 = cos(q1);
   const double x16 = cos_q1*plant_g;
   const double x17 = plant_l1*x16;
   const double sin_q1 = sin(q1);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x18 = cos_q1_m_q2*plant_g;
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x19 = plant_g*sin_q1_m_q2_p_q3*x0;
   const double x20 = -x19;
   const double x21 = x18*x4 + x18*x6 + x20;
   out[9] = -plant_d1*plant_m1*x16 - plant_m2*x17 - plant_m3*x17 - x21;
   const double qdot2 = in[3], qdot3 = in[5];
   const double x22 = qdot3*x11;
   const double x23 = -qdot2*x2 + qdot3*x2;
   const double x24 = qdot2*x5 + qdot2*x7 + x23;
   out[10] = qdot2*x8 + qdot3*x14 - x22 - x24;
   const double qdot1 = in[1];
   const double x25 = cos_q2*plant_l1;
   const double x26 = qdot2*x25;
   const double x27 = x26*x4;
   const double x28 = x26*x6;
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double x29 = sin_q2_m_q3*x1;
   const double x31 = qdot3*x29;
   const double x30 = qdot2*x29;
   const double x32 = x30 - x31;
   const double x33 = qdot1*x25;
   const double x34 = qdot1*x29;
   const double x35 = x33*x4 + x33*x6 + x34;
   out[11] = -qdot1*x31 + qdot1*(-x27 - x28 - x32) + qdot2*x35 + x21;
   const double x36 = qdot1*x5;
   const double x37 = qdot1*x7;
   const double x38 = qdot1*x2;
   const double x39 = -qdot1*x8;
   out[12] = x36 + x37 - x38 + x39;
   const double x40 = sin_q3*x10;
   const double x41 = qdot3*x40;
   const double x42 = qdot2*x40;
   const double x43 = qdot1*x40;
   const double x44 = x34 + x42 - x43;
   out[13] = qdot1*(x32 + x41) + qdot2*(-x34 - x41) + qdot3*x44 + x19;
   const double x45 = qdot1*x15;
   const double x46 = qdot1*x11;
   const double x47 = x38 + x46;
   out[14] = x45 + x47;
   out[15] = x21;
   out[16] = x24 - x36 - x37 + x38 + x39;
   const double x48 = -x30 + x31;
   out[17] = qdot1*(x27 + x28 - x35 - x48) - x21;
   out[18] = qdot1*x8;
   const double x49 = -x42 + x43;
   const double x50 = -x41;
   const double x51 = x34 + x48;
   out[19] = qdot1*(x50 + x51) + qdot2*x41 + qdot3*x49 + x20;
   out[20] = qdot1*x14 - x46;
   out[21] = x19;
   const double x52 = -qdot2*x12 + x22;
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
EXO_HOT void exo3_passive_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo3_params *p = (const exo3_params *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0];
   const double x0 = plant_l1*plant_l1;
   const double plant_d2 = p->plant.d[1];
   const double x1 = plant_d2*plant_m2;
   const double cos_q2 = trig[3];
   const double x2 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double plant_l2 = p->plant.l[1];
   const double x4 = plant_l2*plant_m3;
   const double x5 = x2*x4;
   const double cos_q3 = trig[5], sin_q2 = trig[2], sin_q3 = trig[4];
   const double x6 = cos_q2*sin_q3 - cos_q3*sin_q2;
   const double plant_d3 = p->plant.d[2];
   const double x7 = plant_d3*plant_l1*plant_m3;
   const double x8 = -x6*x7;
   const double plant_I2 = p->plant.I[1];
   const double x9 = plant_d3*x4;
   const double x10 = sin_q3*x9;
   const double plant_I3 = p->plant.I[2];
   const double x11 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x12 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x10 + x11;
   const double x13 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x12 + 2*x3 + 2*x5 + 2*x8);
   const double plant_g = p->plant.g;
   const double q2dot = state[3], q3dot = state[5];
   const double sin_q1 = trig[0];
   const double x14 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double cos_q1 = trig[1];
   const double x15 = plant_d3*(cos_q1*x14 - sin_q1*x6);
   const double x16 = plant_g*plant_m3;
   const double x17 = x15*x16;
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0], k21 = p->k[1][0], k31 = p->k[2][0];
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
   const double x18 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x19 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x20 = plant_d3*(cos_q1*x6 + sin_q1*x14);
   const double k12 = p->k[0][1], k22 = p->k[1][1], k32 = p->k[2][1];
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
   const double x42 = x13*x40;
   const double x41 = 1.0/(x12 - x13*x40*x40);
   const double x43 = -x38 - x39*x42;
   const double tau_load3 = p->tau_load[2];
   const double x44 = tau_load3 + x15*x21 - x18*x20;
   const double x46 = x13*x37;
   const double x47 = q1dot*q1dot;
   const double x49 = x17 + x32*x47;
   const double tau_load2 = p->tau_load[1];
   const double x45 = dist_on*(tau_load2 + x18*(-x19 + x20) - x21*x25);
   const double x48 = x29*x47;
   const double x50 = -x1*x48 + x36 - x4*x48 - x40*x46 + x45 + x49;
   const double x51 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x44 - x28*x35 - x35*x47 - x39*x46 - x41*x43*x50 - x49)*1.0/(x11 - x13*x39*x39 - x41*x43*x43);
   const double x52 = -x41*x43*x51 + x41*x50;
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
      const double q1d = ref[0];
      out[12] = q1d;
      const double q1d_dot = ref[3];
      out[13] = q1d_dot;
      const double q2d = ref[1];
      out[14] = q2d;
      const double q2d_dot = ref[4];
      out[15] = q2d_dot;
      const double q3d = ref[2];
      out[16] = q3d;
      const double q3d_dot = ref[5];
      out[17] = q3d_dot;
   }
}

/* closed loop, with plant friction and actuator limit, the plant alone, tau = 0 (eq. 1)
 *   in[6]: q1, q1dot, q2, q2dot, q3, q3dot
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
EXO_HOT void exo3_passive_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo3_params *p = (const exo3_params *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0];
   const double x0 = plant_l1*plant_l1;
   const double plant_d2 = p->plant.d[1];
   const double x1 = plant_d2*plant_m2;
   const double cos_q2 = trig[3];
   const double x2 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double plant_l2 = p->plant.l[1];
   const double x4 = plant_l2*plant_m3;
   const double x5 = x2*x4;
   const double cos_q3 = trig[5], sin_q2 = trig[2], sin_q3 = trig[4];
   const double x6 = cos_q2*sin_q3 - cos_q3*sin_q2;
   const double plant_d3 = p->plant.d[2];
   const double x7 = plant_d3*plant_l1*plant_m3;
   const double x8 = -x6*x7;
   const double plant_I2 = p->plant.I[1];
   const double x9 = plant_d3*x4;
   const double x10 = sin_q3*x9;
   const double plant_I3 = p->plant.I[2];
   const double x11 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x12 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x10 + x11;
   const double x13 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x12 + 2*x3 + 2*x5 + 2*x8);
   const double friction_b1 = p->friction_b[0];
   const double friction_fc1 = p->friction_fc[0];
   const double plant_g = p->plant.g;
   const double q2dot = state[3], q3dot = state[5];
   const double sin_q1 = trig[0];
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
   const double cos_q1 = trig[1];
   const double x26 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x27 = plant_g*x1*x26;
   const double x28 = plant_l2*x26;
   const double x29 = plant_g*plant_m3;
   const double x30 = x28*x29;
   const double x31 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x32 = x31*x7;
   const double friction_eps = p->friction_eps;
   const double x33 = 1.0/friction_eps;
   const double x34 = plant_d3*(cos_q1*x31 - sin_q1*x6);
   const double x35 = x29*x34;
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0], k21 = p->k[1][0], k31 = p->k[2][0];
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
   const double x36 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x37 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x38 = plant_d3*(cos_q1*x6 + sin_q1*x31);
   const double k12 = p->k[0][1], k22 = p->k[1][1], k32 = p->k[2][1];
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
   const double x47 = x13*x45;
   const double friction_b3 = p->friction_b[2];
   const double friction_fc3 = p->friction_fc[2];
   const double x46 = 1.0/(x12 - x13*x45*x45);
   const double x48 = -x43 - x44*x47;
   const double x49 = q1dot*q1dot;
   const double x50 = x32*x49;
   const double tau_load3 = p->tau_load[2];
   const double x51 = tau_load3 + x34*x39 - x36*x38;
   const double x52 = x13*x42;
   const double friction_b2 = p->friction_b[1];
   const double friction_fc2 = p->friction_fc[1];
   const double x53 = x17*x49;
   const double tau_load2 = p->tau_load[1];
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
      const double q1d = ref[0];
      out[12] = q1d;
      const double q1d_dot = ref[3];
      out[13] = q1d_dot;
      const double q2d = ref[1];
      out[14] = q2d;
      const double q2d_dot = ref[4];
      out[15] = q2d_dot;
      const double q3d = ref[2];
      out[16] = q3d;
      const double q3d_dot = ref[5];
      out[17] = q3d_dot;
   }
}

/* closed loop, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, u1, u2, u3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, du1, du2, du3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
EXO_HOT void exo3_driven_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo3_params *p = (const exo3_params *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0];
   const double x0 = plant_l1*plant_l1;
   const double plant_d2 = p->plant.d[1];
   const double x1 = plant_d2*plant_m2;
   const double cos_q2 = trig[3];
   const double x2 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double plant_l2 = p->plant.l[1];
   const double x4 = plant_l2*plant_m3;
   const double x5 = x2*x4;
   const double cos_q3 = trig[5], sin_q2 = trig[2], sin_q3 = trig[4];
   const double x6 = cos_q2*sin_q3 - cos_q3*sin_q2;
   const double plant_d3 = p->plant.d[2];
   const double x7 = plant_d3*plant_l1*plant_m3;
   const double x8 = -x6*x7;
   const double plant_I2 = p->plant.I[1];
   const double x9 = plant_d3*x4;
   const double x10 = sin_q3*x9;
   const double plant_I3 = p->plant.I[2];
   const double x11 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x12 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x10 + x11;
   const double x13 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x12 + 2*x3 + 2*x5 + 2*x8);
   const double plant_g = p->plant.g;
   const double q2dot = state[3], q3dot = state[5], u1 = state[6];
   const double sin_q1 = trig[0];
   const double x14 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double cos_q1 = trig[1];
   const double x15 = plant_d3*(cos_q1*x14 - sin_q1*x6);
   const double x16 = plant_g*plant_m3;
   const double x17 = x15*x16;
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0], k21 = p->k[1][0], k31 = p->k[2][0];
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
   const double x18 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x19 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x20 = plant_d3*(cos_q1*x6 + sin_q1*x14);
   const double k12 = p->k[0][1], k22 = p->k[1][1], k32 = p->k[2][1];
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
   const double x42 = x13*x40;
   const double u3 = state[8];
   const double x41 = 1.0/(x12 - x13*x40*x40);
   const double x43 = -x38 - x39*x42;
   const double tau_load3 = p->tau_load[2];
   const double x44 = tau_load3 + x15*x21 - x18*x20;
   const double x46 = x13*x37;
   const double x47 = q1dot*q1dot;
   const double x49 = x17 + x32*x47;
   const double u2 = state[7];
   const double tau_load2 = p->tau_load[1];
   const double x45 = dist_on*(tau_load2 + x18*(-x19 + x20) - x21*x25);
   const double x48 = x29*x47;
   const double x50 = u2 - x1*x48 + x36 - x4*x48 - x40*x46 + x45 + x49;
   const double x51 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x44 + u3 - x28*x35 - x35*x47 - x39*x46 - x41*x43*x50 - x49)*1.0/(x11 - x13*x39*x39 - x41*x43*x43);
   const double x52 = -x41*x43*x51 + x41*x50;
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
      const double q1d = ref[0];
      out[12] = q1d;
      const double q1d_dot = ref[3];
      out[13] = q1d_dot;
      const double q2d = ref[1];
      out[14] = q2d;
      const double q2d_dot = ref[4];
      out[15] = q2d_dot;
      const double q3d = ref[2];
      out[16] = q3d;
      const double q3d_dot = ref[5];
      out[17] = q3d_dot;
   }
}

/* closed loop, with plant friction and actuator limit, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, u1, u2, u3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, du1, du2, du3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
EXO_HOT void exo3_driven_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo3_params *p = (const exo3_params *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0];
   const double x0 = plant_l1*plant_l1;
   const double plant_d2 = p->plant.d[1];
   const double x1 = plant_d2*plant_m2;
   const double cos_q2 = trig[3];
   const double x2 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double plant_l2 = p->plant.l[1];
   const double x4 = plant_l2*plant_m3;
   const double x5 = x2*x4;
   const double cos_q3 = trig[5], sin_q2 = trig[2], sin_q3 = trig[4];
   const double x6 = cos_q2*sin_q3 - cos_q3*sin_q2;
   const double plant_d3 = p->plant.d[2];
   const double x7 = plant_d3*plant_l1*plant_m3;
   const double x8 = -x6*x7;
   const double plant_I2 = p->plant.I[1];
   const double x9 = plant_d3*x4;
   const double x10 = sin_q3*x9;
   const double plant_I3 = p->plant.I[2];
   const double x11 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x12 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x10 + x11;
   const double x13 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x12 + 2*x3 + 2*x5 + 2*x8);
   const double friction_b1 = p->friction_b[0];
   const double friction_fc1 = p->friction_fc[0];
   const double plant_g = p->plant.g;
   const double q2dot = state[3], q3dot = state[5];
   const double sin_q1 = trig[0];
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
   const double tau_max1 = p->tau_max[0];
   const double u1 = state[6];
   const double x26 = fmin(fmax(u1, -tau_max1), tau_max1);
   const double cos_q1 = trig[1];
   const double x27 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x28 = plant_g*x1*x27;
   const double x29 = plant_l2*x27;
   const double x30 = plant_g*plant_m3;
   const double x31 = x29*x30;
   const double x32 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x33 = x32*x7;
   const double friction_eps = p->friction_eps;
   const double x34 = 1.0/friction_eps;
   const double x35 = plant_d3*(cos_q1*x32 - sin_q1*x6);
   const double x36 = x30*x35;
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0], k21 = p->k[1][0], k31 = p->k[2][0];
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
   const double x37 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x38 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x39 = plant_d3*(cos_q1*x6 + sin_q1*x32);
   const double k12 = p->k[0][1], k22 = p->k[1][1], k32 = p->k[2][1];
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
   const double x48 = x13*x46;
   const double friction_b3 = p->friction_b[2];
   const double friction_fc3 = p->friction_fc[2];
   const double x47 = 1.0/(x12 - x13*x46*x46);
   const double x49 = -x44 - x45*x48;
   const double x50 = q1dot*q1dot;
   const double tau_max3 = p->tau_max[2];
   const double u3 = state[8];
   const double x51 = fmin(fmax(u3, -tau_max3), tau_max3);
   const double x52 = x33*x50;
   const double tau_load3 = p->tau_load[2];
   const double x53 = tau_load3 + x35*x40 - x37*x39;
   const double x54 = x13*x43;
   const double friction_b2 = p->friction_b[1];
   const double friction_fc2 = p->friction_fc[1];
   const double x55 = x17*x50;
   const double tau_max2 = p->tau_max[1];
   const double u2 = state[7];
   const double x56 = fmin(fmax(u2, -tau_max2), tau_max2);
   const double tau_load2 = p->tau_load[1];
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
      const double q1d = ref[0];
      out[12] = q1d;
      const double q1d_dot = ref[3];
      out[13] = q1d_dot;
      const double q2d = ref[1];
      out[14] = q2d;
      const double q2d_dot = ref[4];
      out[15] = q2d_dot;
      const double q3d = ref[2];
      out[16] = q3d;
      const double q3d_dot = ref[5];
      out[17] = q3d_dot;
   }
}

/* closed loop, section 6.1: flatness law (18-19) without DO
 *   in[6]: q1, q1dot, q2, q2dot, q3, q3dot
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
EXO_HOT void exo3_nominal_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo3_params *p = (const exo3_params *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0];
   const double x0 = plant_l1*plant_l1;
   const double plant_d2 = p->plant.d[1];
   const double x1 = plant_d2*plant_m2;
   const double cos_q2 = trig[3];
   const double x2 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double plant_l2 = p->plant.l[1];
   const double x4 = plant_l2*plant_m3;
   const double x5 = x2*x4;
   const double cos_q3 = trig[5], sin_q2 = trig[2], sin_q3 = trig[4];
   const double x6 = cos_q2*sin_q3 - cos_q3*sin_q2;
   const double x7 = -x6;
   const double plant_d3 = p->plant.d[2];
   const double x8 = plant_d3*plant_l1*plant_m3;
   const double x9 = x7*x8;
   const double plant_I2 = p->plant.I[1];
   const double x10 = plant_d3*x4;
   const double x11 = sin_q3*x10;
   const double plant_I3 = p->plant.I[2];
   const double x12 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x13 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x11 + x12;
   const double x14 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x13 + 2*x3 + 2*x5 + 2*x9);
   const double plant_g = p->plant.g;
   const double sin_q1 = trig[0], cos_q1 = trig[1];
   const double x15 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x16 = cos_q1*x15 - sin_q1*x6;
   const double x17 = plant_d3*x16;
   const double x18 = plant_g*plant_m3;
   const double x19 = x17*x18;
   const double x20 = -x19;
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0], k21 = p->k[1][0], k31 = p->k[2][0];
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
   const double x21 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x22 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x23 = plant_d3*(cos_q1*x6 + sin_q1*x15);
   const double k12 = p->k[0][1], k22 = p->k[1][1], k32 = p->k[2][1];
   const double x24 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x25 = plant_l1*sin_q1;
   const double x26 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x27 = plant_l2*x26;
   const double x28 = x17 + x27;
   const double x29 = dist_on*(tau_load1 + x21*(cos_q1*plant_l1 + x22 - x23) + x24*(x25 + x28));
   const double x30 = plant_g*x25;
   const double x31 = plant_g*x1*x26;
   const double x32 = x18*x27;
   const double q3dot = state[5];
   const double x33 = q3dot*q3dot;
   const double x34 = cos_q3*x33;
   const double x35 = x10*x34;
   const double q2dot = state[3];
   const double x36 = q2dot*q2dot;
   const double x37 = x15*x8;
   const double x38 = sin_q2*x36;
   const double x39 = plant_l1*x38;
   const double x41 = 2*q3dot;
   const double x42 = q2dot*x41;
   const double x40 = cos_q3*x10;
   const double x43 = x40*x42;
   const double x44 = 2*q1dot*q2dot;
   const double x45 = q1dot*x41;
   const double x46 = x40*x45;
   const double x47 = sin_q2*x44;
   const double x48 = plant_l1*x47;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1], ctrl_m3 = p->ctrl.m[2];
   const double ctrl_g = p->ctrl.g;
   const double x49 = ctrl_g*sin_q1;
   const double x50 = ctrl_l1*ctrl_m3;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x51 = ctrl_d2*ctrl_m2;
   const double x52 = ctrl_l1*x38;
   const double ctrl_l2 = p->ctrl.l[1];
   const double x53 = ctrl_l2*ctrl_m3;
   const double ctrl_d3 = p->ctrl.d[2];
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
   const double kd3 = p->kd[2];
   const double kp3 = p->kp[2];
   const double q3 = state[4];
   const double q3d = ref[2], q3d_ddot = ref[8], q3d_dot = ref[5];
   const double x66 = -kd3*(-q3d_dot + q3dot) - kp3*(q3 - q3d) + q3d_ddot;
   const double x67 = x63*x7;
   const double x68 = sin_q3*x54;
   const double ctrl_I3 = p->ctrl.I[2];
   const double x69 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
   const double x70 = -x68 + x69;
   const double x71 = x67 + x70;
   const double kd2 = p->kd[1];
   const double kp2 = p->kp[1];
   const double q2 = state[2];
   const double q2d = ref[1], q2d_ddot = ref[7], q2d_dot = ref[4];
   const double x72 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
   const double x73 = cos_q2*ctrl_l1;
   const double x74 = x51*x73;
   const double x75 = x53*x73;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x76 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x68 + x69;
   const double x77 = -x67 - x74 - x75 - x76;
   const double kd1 = p->kd[0];
   const double kp1 = p->kp[0];
   const double q1 = state[0];
   const double q1d = ref[0], q1d_ddot = ref[6], q1d_dot = ref[3];
   const double x78 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
   const double x79 = ctrl_l1*ctrl_l1;
   const double x80 = ctrl_d1*ctrl_m1*x49 + ctrl_l1*ctrl_m2*x49 - x33*x64 - x36*x64 + x42*x64 + x44*x64 - x45*x64 + x49*x50 + x51*x52 - x51*x58 + x52*x53 - x53*x58 - x56 + x57 - x59 + x61 + x62 + x65 + x66*x71 + x72*x77 + x78*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x79 + ctrl_m3*x79 + 2*x67 + 2*x74 + 2*x75 + x76);
   const double x81 = -plant_d1*plant_g*plant_m1*sin_q1 - plant_m2*x30 - plant_m3*x30 - x1*x39 + x1*x48 + x20 + x29 - x31 - x32 + x33*x37 + x35 + x36*x37 - x37*x42 - x37*x44 + x37*x45 - x39*x4 + x4*x48 - x43 + x46 + x80;
   const double x82 = -x11 + x12;
   const double x83 = x82 + x9;
   const double x84 = -x13 - x3 - x5 - x9;
   const double x86 = x14*x84;
   const double x85 = 1.0/(x13 - x14*x84*x84);
   const double x87 = -x82 - x83*x86;
   const double tau_load3 = p->tau_load[2];
   const double x88 = dist_on*(tau_load3 + x17*x24 - x21*x23);
   const double x90 = x14*x81;
   const double x91 = q1dot*q1dot;
   const double x92 = x37*x91;
   const double tau_load2 = p->tau_load[1];
   const double x89 = dist_on*(tau_load2 + x21*(-x22 + x23) - x24*x28);
   const double x93 = sin_q2*x91;
   const double x94 = plant_l1*x93;
   const double x95 = ctrl_l1*x93;
   const double x96 = x64*x91;
   const double x97 = -x70;
   const double x98 = x51*x95 + x53*x95 + x56 - x57 + x59 - x61 - x62 - x65 + x66*x97 + x72*x76 + x77*x78 - x96;
   const double x99 = -x1*x94 + x19 + x31 + x32 - x35 - x4*x94 + x43 - x46 - x84*x90 + x89 + x92 + x98;
   const double x100 = x36*x55 - x44*x55 + x55*x91 + x65 + x66*x69 + x71*x78 + x72*x97 + x96;
   const double x101 = (x100 + x20 - x36*x40 + x40*x44 - x40*x91 - x83*x90 - x85*x87*x99 + x88 - x92)*1.0/(x12 - x14*x83*x83 - x85*x87*x87);
   const double x102 = -x101*x85*x87 + x85*x99;
   dx[1] = -x101*x14*x83 - x102*x86 + x14*x81;
   dx[2] = q2dot;
   dx[3] = x102;
   dx[4] = q3dot;
   dx[5] = x101;
   if (out) {
      out[0] = x80;
      out[1] = x98;
      out[2] = x100;
      out[3] = x29;
      out[4] = x89;
      out[5] = x88;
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
EXO_HOT void exo3_nominal_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo3_params *p = (const exo3_params *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0];
   const double x0 = plant_l1*plant_l1;
   const double plant_d2 = p->plant.d[1];
   const double x1 = plant_d2*plant_m2;
   const double cos_q2 = trig[3];
   const double x2 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double plant_l2 = p->plant.l[1];
   const double x4 = plant_l2*plant_m3;
   const double x5 = x2*x4;
   const double cos_q3 = trig[5], sin_q2 = trig[2], sin_q3 = trig[4];
   const double x6 = cos_q2*sin_q3 - cos_q3*sin_q2;
   const double x7 = -x6;
   const double plant_d3 = p->plant.d[2];
   const double x8 = plant_d3*plant_l1*plant_m3;
   const double x9 = x7*x8;
   const double plant_I2 = p->plant.I[1];
   const double x10 = plant_d3*x4;
   const double x11 = sin_q3*x10;
   const double plant_I3 = p->plant.I[2];
   const double x12 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x13 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x11 + x12;
   const double x14 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x13 + 2*x3 + 2*x5 + 2*x9);
   const double friction_b1 = p->friction_b[0];
   const double friction_fc1 = p->friction_fc[0];
   const double plant_g = p->plant.g;
   const double q2dot = state[3], q3dot = state[5];
   const double sin_q1 = trig[0];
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
   const double cos_q1 = trig[1];
   const double x29 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x30 = plant_g*x1*x29;
   const double x31 = plant_l2*x29;
   const double x32 = plant_g*plant_m3;
   const double x33 = x31*x32;
   const double x34 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x35 = x34*x8;
   const double x36 = q1dot*x23;
   const double friction_eps = p->friction_eps;
   const double x37 = 1.0/friction_eps;
   const double x38 = cos_q1*x34 - sin_q1*x6;
   const double x39 = plant_d3*x38;
   const double x40 = x32*x39;
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0], k21 = p->k[1][0], k31 = p->k[2][0];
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
   const double x41 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x42 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x43 = plant_d3*(cos_q1*x6 + sin_q1*x34);
   const double k12 = p->k[0][1], k22 = p->k[1][1], k32 = p->k[2][1];
   const double x44 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x45 = x31 + x39;
   const double x46 = tau_load1 + x41*(cos_q1*plant_l1 + x42 - x43) + x44*(x15 + x45);
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1], ctrl_m3 = p->ctrl.m[2];
   const double tau_max1 = p->tau_max[0];
   const double ctrl_g = p->ctrl.g;
   const double x47 = ctrl_g*sin_q1;
   const double x48 = ctrl_l1*ctrl_m3;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x49 = ctrl_d2*ctrl_m2;
   const double x50 = ctrl_l1*x18;
   const double ctrl_l2 = p->ctrl.l[1];
   const double x51 = ctrl_l2*ctrl_m3;
   const double ctrl_d3 = p->ctrl.d[2];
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
   const double kd3 = p->kd[2];
   const double kp3 = p->kp[2];
   const double q3 = state[4];
   const double q3d = ref[2], q3d_ddot = ref[8], q3d_dot = ref[5];
   const double x64 = -kd3*(-q3d_dot + q3dot) - kp3*(q3 - q3d) + q3d_ddot;
   const double x65 = x61*x7;
   const double x66 = sin_q3*x52;
   const double ctrl_I3 = p->ctrl.I[2];
   const double x67 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
   const double x68 = -x66 + x67;
   const double x69 = x65 + x68;
   const double kd2 = p->kd[1];
   const double kp2 = p->kp[1];
   const double q2 = state[2];
   const double q2d = ref[1], q2d_ddot = ref[7], q2d_dot = ref[4];
   const double x70 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
   const double x71 = cos_q2*ctrl_l1;
   const double x72 = x49*x71;
   const double x73 = x51*x71;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x74 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x66 + x67;
   const double x75 = -x65 - x72 - x73 - x74;
   const double kd1 = p->kd[0];
   const double kp1 = p->kp[0];
   const double q1 = state[0];
   const double q1d = ref[0], q1d_ddot = ref[6], q1d_dot = ref[3];
   const double x76 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
   const double x77 = ctrl_l1*ctrl_l1;
   const double x78 = fmin(fmax(ctrl_d1*ctrl_m1*x47 + ctrl_l1*ctrl_m2*x47 - x17*x62 - x21*x62 + x24*x62 - x26*x62 + x36*x62 + x47*x48 + x49*x50 - x49*x56 + x50*x51 - x51*x56 - x54 + x55 - x57 + x59 + x60 + x63 + x64*x69 + x70*x75 + x76*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x77 + ctrl_m3*x77 + 2*x65 + 2*x72 + 2*x73 + x74), -tau_max1), tau_max1);
   const double x79 = dist_on*x46 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x34 + plant_d3*plant_l1*plant_m3*x17*x34 + plant_d3*plant_l1*plant_m3*x26*x34 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x16 - plant_m3*x16 - x1*x19 - x19*x4 + x22 - x24*x35 - x25 + x28 - x30 - x33 - x35*x36 - x40 + x78 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x37)
   ));
   const double x80 = -x11 + x12;
   const double x81 = x80 + x9;
   const double x82 = -x13 - x3 - x5 - x9;
   const double x84 = x14*x82;
   const double friction_b3 = p->friction_b[2];
   const double friction_fc3 = p->friction_fc[2];
   const double x83 = 1.0/(x13 - x14*x82*x82);
   const double x85 = -x80 - x81*x84;
   const double x86 = q1dot*q1dot;
   const double x87 = x35*x86;
   const double tau_load3 = p->tau_load[2];
   const double x88 = tau_load3 + x39*x44 - x41*x43;
   const double tau_max3 = p->tau_max[2];
   const double x89 = x62*x86;
   const double x90 = -x68;
   const double x91 = fmin(fmax(x17*x53 - x36*x53 + x53*x86 + x63 + x64*x67 + x69*x76 + x70*x90 + x89, -tau_max3), tau_max3);
   const double x92 = x14*x79;
   const double friction_b2 = p->friction_b[1];
   const double friction_fc2 = p->friction_fc[1];
   const double x93 = sin_q2*x86;
   const double x94 = plant_l1*x93;
   const double tau_load2 = p->tau_load[1];
   const double x95 = tau_load2 + x41*(-x42 + x43) - x44*x45;
   const double tau_max2 = p->tau_max[1];
   const double x96 = ctrl_l1*x93;
   const double x97 = fmin(fmax(x49*x96 + x51*x96 + x54 - x55 + x57 - x59 - x60 - x63 + x64*x90 + x70*x74 + x75*x76 - x89, -tau_max2), tau_max2);
   const double x98 = dist_on*x95 - friction_b2*q2dot - x1*x94 - x22 + x25 - x28 + x30 + x33 - x4*x94 + x40 - x82*x92 + x87 + x97 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x37)
   ));
   const double x99 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x88 - friction_b3*q3dot - x17*x20 - x20*x86 - x40 - x81*x92 - x83*x85*x98 - x87 + x91 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x37)
   )))*1.0/(x12 - x14*x81*x81 - x83*x85*x85);
   const double x100 = -x83*x85*x99 + x83*x98;
   dx[1] = -x100*x84 + x14*x79 - x14*x81*x99;
   dx[2] = q2dot;
   dx[3] = x100;
   dx[4] = q3dot;
   dx[5] = x99;
   if (out) {
      out[0] = x78;
      out[1] = x97;
      out[2] = x91;
      out[3] = dist_on*x46;
      out[4] = dist_on*x95;
      out[5] = dist_on*x88;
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
EXO_HOT void exo3_do_full_state_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo3_params *p = (const exo3_params *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0];
   const double x0 = plant_l1*plant_l1;
   const double plant_d2 = p->plant.d[1];
   const double x1 = plant_d2*plant_m2;
   const double cos_q2 = trig[3];
   const double x2 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double plant_l2 = p->plant.l[1];
   const double x4 = plant_l2*plant_m3;
   const double x5 = x2*x4;
   const double cos_q3 = trig[5], sin_q2 = trig[2], sin_q3 = trig[4];
   const double x6 = cos_q2*sin_q3 - cos_q3*sin_q2;
   const double x7 = -x6;
   const double plant_d3 = p->plant.d[2];
   const double x8 = plant_d3*plant_l1*plant_m3;
   const double x9 = x7*x8;
   const double plant_I2 = p->plant.I[1];
   const double x10 = plant_d3*x4;
   const double x11 = sin_q3*x10;
   const double plant_I3 = p->plant.I[2];
   const double x12 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x13 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x11 + x12;
   const double x14 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x13 + 2*x3 + 2*x5 + 2*x9);
   const double plant_g = p->plant.g;
   const double sin_q1 = trig[0], cos_q1 = trig[1];
   const double x15 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x16 = cos_q1*x15 - sin_q1*x6;
   const double x17 = plant_d3*x16;
   const double x18 = plant_g*plant_m3;
   const double x19 = x17*x18;
   const double x20 = -x19;
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0], k21 = p->k[1][0], k31 = p->k[2][0];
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
   const double x21 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x22 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x23 = plant_d3*(cos_q1*x6 + sin_q1*x15);
   const double k12 = p->k[0][1], k22 = p->k[1][1], k32 = p->k[2][1];
   const double x24 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x25 = plant_l1*sin_q1;
   const double x26 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x27 = plant_l2*x26;
   const double x28 = x17 + x27;
   const double x29 = dist_on*(tau_load1 + x21*(cos_q1*plant_l1 + x22 - x23) + x24*(x25 + x28));
   const double x30 = plant_g*x25;
   const double x31 = plant_g*x1*x26;
   const double x32 = x18*x27;
   const double q3dot = state[5];
   const double x33 = q3dot*q3dot;
   const double x34 = cos_q3*x33;
   const double x35 = x10*x34;
   const double q2dot = state[3];
   const double x36 = q2dot*q2dot;
   const double x37 = x15*x8;
   const double x38 = sin_q2*x36;
   const double x39 = plant_l1*x38;
   const double x41 = 2*q3dot;
   const double x42 = q2dot*x41;
   const double x40 = cos_q3*x10;
   const double x43 = x40*x42;
   const double x44 = 2*q1dot*q2dot;
   const double x45 = q1dot*x41;
   const double x46 = x40*x45;
   const double x47 = sin_q2*x44;
   const double x48 = plant_l1*x47;
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1], ctrl_m3 = p->ctrl.m[2];
   const double ctrl_g = p->ctrl.g;
   const double x49 = ctrl_g*sin_q1;
   const double ctrl_l1 = p->ctrl.l[0];
   const double x50 = ctrl_l1*x49;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x51 = ctrl_d2*ctrl_m2;
   const double x52 = ctrl_l1*x38;
   const double ctrl_l2 = p->ctrl.l[1];
   const double x53 = ctrl_l2*ctrl_m3;
   const double ctrl_d3 = p->ctrl.d[2];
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
   const double ctrl_I3 = p->ctrl.I[2];
   const double x69 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
   const double x70 = -x68 + x69;
   const double x71 = x67 + x70;
   const double kd3 = p->kd[2];
   const double kp3 = p->kp[2];
   const double q3 = state[4], z3 = state[8];
   const double q3d = ref[2], q3d_dot = ref[5], q3d_ddot = ref[8];
   const double alpha3 = p->alpha[2];
   const double x72 = alpha3*q3dot + z3;
   const double x73 = -q3d_ddot + x72;
   const double x74 = -kd3*(-q3d_dot + q3dot) - kp3*(q3 - q3d) - x73;
   const double kd2 = p->kd[1];
   const double kp2 = p->kp[1];
   const double q2 = state[2], z2 = state[7];
   const double q2d = ref[1], q2d_dot = ref[4], q2d_ddot = ref[7];
   const double alpha2 = p->alpha[1];
   const double x75 = alpha2*q2dot + z2;
   const double x76 = -q2d_ddot + x75;
   const double x77 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) - x76;
   const double x78 = cos_q2*ctrl_l1;
   const double x79 = x51*x78;
   const double x80 = x53*x78;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x81 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x68 + x69;
   const double x82 = -x67 - x79 - x80 - x81;
   const double kd1 = p->kd[0];
   const double kp1 = p->kp[0];
   const double q1 = state[0], z1 = state[6];
   const double q1d = ref[0], q1d_dot = ref[3], q1d_ddot = ref[6];
   const double alpha1 = p->alpha[0];
   const double x83 = alpha1*q1dot + z1;
   const double x84 = -q1d_ddot + x83;
   const double x85 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) - x84;
   const double ctrl_I1 = p->ctrl.I[0];
   const double x86 = ctrl_l1*ctrl_l1;
   const double x87 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x86 + ctrl_m3*x86 + 2*x67 + 2*x79 + 2*x80 + x81;
   const double x88 = ctrl_d1*ctrl_m1*x49 + ctrl_m2*x50 + ctrl_m3*x50 - x33*x65 - x36*x65 + x42*x65 + x44*x65 - x45*x65 + x51*x52 - x51*x59 + x52*x53 - x53*x59 - x57 + x58 - x60 + x62 + x63 + x66 + x71*x74 + x77*x82 + x85*x87;
   const double x89 = -plant_d1*plant_g*plant_m1*sin_q1 - plant_m2*x30 - plant_m3*x30 - x1*x39 + x1*x48 + x20 + x29 - x31 - x32 + x33*x37 + x35 + x36*x37 - x37*x42 - x37*x44 + x37*x45 - x39*x4 + x4*x48 - x43 + x46 + x88;
   const double x90 = -x11 + x12;
   const double x91 = x9 + x90;
   const double x92 = -x13 - x3 - x5 - x9;
   const double x94 = x14*x92;
   const double x93 = 1.0/(x13 - x14*x92*x92);
   const double x95 = -x90 - x91*x94;
   const double tau_load3 = p->tau_load[2];
   const double x96 = dist_on*(tau_load3 + x17*x24 - x21*x23);
   const double x98 = x14*x89;
   const double x99 = q1dot*q1dot;
   const double x100 = x37*x99;
   const double tau_load2 = p->tau_load[1];
   const double x97 = dist_on*(tau_load2 + x21*(-x22 + x23) - x24*x28);
   const double x101 = sin_q2*x99;
   const double x102 = plant_l1*x101;
   const double x103 = ctrl_l1*x101;
   const double x104 = x65*x99;
   const double x105 = -x70;
   const double x106 = x103*x51 + x103*x53 - x104 + x105*x74 + x57 - x58 + x60 - x62 - x63 - x66 + x77*x81 + x82*x85;
   const double x107 = -x1*x102 + x100 - x102*x4 + x106 + x19 + x31 + x32 - x35 + x43 - x46 - x92*x98 + x97;
   const double x108 = x104 + x105*x77 + x36*x56 - x44*x56 + x56*x99 + x66 + x69*x74 + x71*x85;
   const double x109 = (-x100 - x107*x93*x95 + x108 + x20 - x36*x40 + x40*x44 - x40*x99 - x91*x98 + x96)*1.0/(x12 - x14*x91*x91 - x93*x95*x95);
   const double x110 = x107*x93 - x109*x93*x95;
   dx[1] = -x109*x14*x91 - x110*x94 + x14*x89;
   dx[2] = q2dot;
   dx[3] = x110;
   dx[4] = q3dot;
   dx[5] = x109;
   dx[6] = -alpha1*x83 - alpha1*(kd1*q1d_dot - kd1*q1dot - kp1*q1 + kp1*q1d - x84);
   dx[7] = -alpha2*x75 - alpha2*(kd2*q2d_dot - kd2*q2dot - kp2*q2 + kp2*q2d - x76);
   dx[8] = -alpha3*x72 - alpha3*(kd3*q3d_dot - kd3*q3dot - kp3*q3 + kp3*q3d - x73);
   if (out) {
      out[0] = x88;
      out[1] = x106;
      out[2] = x108;
      out[3] = x29;
      out[4] = x97;
      out[5] = x96;
      out[6] = x83;
      out[7] = x75;
      out[8] = x72;
      out[9] = x71*x72 + x75*x82 + x83*x87;
      out[10] = x105*x72 + x75*x81 + x82*x83;
      out[11] = x105*x75 + x69*x72 + x71*x83;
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
EXO_HOT void exo3_do_full_state_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo3_params *p = (const exo3_params *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0];
   const double x0 = plant_l1*plant_l1;
   const double plant_d2 = p->plant.d[1];
   const double x1 = plant_d2*plant_m2;
   const double cos_q2 = trig[3];
   const double x2 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double plant_l2 = p->plant.l[1];
   const double x4 = plant_l2*plant_m3;
   const double x5 = x2*x4;
   const double cos_q3 = trig[5], sin_q2 = trig[2], sin_q3 = trig[4];
   const double x6 = cos_q2*sin_q3 - cos_q3*sin_q2;
   const double x7 = -x6;
   const double plant_d3 = p->plant.d[2];
   const double x8 = plant_d3*plant_l1*plant_m3;
   const double x9 = x7*x8;
   const double plant_I2 = p->plant.I[1];
   const double x10 = plant_d3*x4;
   const double x11 = sin_q3*x10;
   const double plant_I3 = p->plant.I[2];
   const double x12 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x13 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x11 + x12;
   const double x14 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x13 + 2*x3 + 2*x5 + 2*x9);
   const double friction_b1 = p->friction_b[0];
   const double friction_fc1 = p->friction_fc[0];
   const double plant_g = p->plant.g;
   const double q2dot = state[3], q3dot = state[5];
   const double sin_q1 = trig[0];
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
   const double cos_q1 = trig[1];
   const double x29 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x30 = plant_g*x1*x29;
   const double x31 = plant_l2*x29;
   const double x32 = plant_g*plant_m3;
   const double x33 = x31*x32;
   const double x34 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x35 = x34*x8;
   const double x36 = q1dot*x23;
   const double friction_eps = p->friction_eps;
   const double x37 = 1.0/friction_eps;
   const double x38 = cos_q1*x34 - sin_q1*x6;
   const double x39 = plant_d3*x38;
   const double x40 = x32*x39;
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0], k21 = p->k[1][0], k31 = p->k[2][0];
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
   const double x41 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x42 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x43 = plant_d3*(cos_q1*x6 + sin_q1*x34);
   const double k12 = p->k[0][1], k22 = p->k[1][1], k32 = p->k[2][1];
   const double x44 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x45 = x31 + x39;
   const double x46 = tau_load1 + x41*(cos_q1*plant_l1 + x42 - x43) + x44*(x15 + x45);
   const double tau_max1 = p->tau_max[0];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d3 = p->ctrl.d[2];
   const double ctrl_m3 = p->ctrl.m[2];
   const double x47 = ctrl_d3*ctrl_m3;
   const double x48 = ctrl_l1*x47;
   const double x49 = x48*x7;
   const double ctrl_l2 = p->ctrl.l[1];
   const double x50 = ctrl_l2*x47;
   const double x51 = sin_q3*x50;
   const double ctrl_I3 = p->ctrl.I[2];
   const double x52 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
   const double x53 = -x51 + x52;
   const double x54 = x49 + x53;
   const double kd3 = p->kd[2];
   const double kp3 = p->kp[2];
   const double q3 = state[4], z3 = state[8];
   const double q3d = ref[2], q3d_ddot = ref[8], q3d_dot = ref[5];
   const double alpha3 = p->alpha[2];
   const double x55 = alpha3*q3dot + z3;
   const double x56 = -kd3*(-q3d_dot + q3dot) - kp3*(q3 - q3d) + q3d_ddot - x55;
   const double kd1 = p->kd[0];
   const double kp1 = p->kp[0];
   const double q1 = state[0], z1 = state[6];
   const double q1d = ref[0], q1d_ddot = ref[6], q1d_dot = ref[3];
   const double alpha1 = p->alpha[0];
   const double x57 = alpha1*q1dot + z1;
   const double x58 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot - x57;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1];
   const double x59 = ctrl_l1*ctrl_l1;
   const double x60 = cos_q2*ctrl_l1;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x61 = ctrl_d2*ctrl_m2;
   const double x62 = x60*x61;
   const double x63 = ctrl_l2*ctrl_m3;
   const double x64 = x60*x63;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x65 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x51 + x52;
   const double x66 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x59 + ctrl_m3*x59 + 2*x49 + 2*x62 + 2*x64 + x65;
   const double kd2 = p->kd[1];
   const double kp2 = p->kp[1];
   const double q2 = state[2], z2 = state[7];
   const double q2d = ref[1], q2d_ddot = ref[7], q2d_dot = ref[4];
   const double alpha2 = p->alpha[1];
   const double x67 = alpha2*q2dot + z2;
   const double x68 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot - x67;
   const double x69 = -x49 - x62 - x64 - x65;
   const double ctrl_g = p->ctrl.g;
   const double x70 = ctrl_g*x38*x47;
   const double x71 = ctrl_g*sin_q1;
   const double x72 = ctrl_l1*x71;
   const double x73 = ctrl_l1*x18;
   const double x74 = x34*x48;
   const double x75 = ctrl_l1*sin_q2*x36;
   const double x76 = ctrl_g*x29;
   const double x77 = x61*x76;
   const double x78 = x63*x76;
   const double x79 = x27*x50;
   const double x80 = cos_q3*x50;
   const double x81 = x21*x80;
   const double x82 = x24*x80;
   const double x83 = x77 + x78 - x79 - x81 + x82;
   const double x84 = ctrl_d1*ctrl_m1*x71 + ctrl_m2*x72 + ctrl_m3*x72 - x17*x74 - x21*x74 + x24*x74 - x26*x74 + x36*x74 + x61*x73 - x61*x75 + x63*x73 - x63*x75 + x70 + x83;
   const double x85 = fmin(fmax(x54*x56 + x58*x66 + x68*x69 + x84, -tau_max1), tau_max1);
   const double x86 = -x85;
   const double x87 = dist_on*x46 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x34 + plant_d3*plant_l1*plant_m3*x17*x34 + plant_d3*plant_l1*plant_m3*x26*x34 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x16 - plant_m3*x16 - x1*x19 - x19*x4 + x22 - x24*x35 - x25 + x28 - x30 - x33 - x35*x36 - x40 - x86 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x37)
   ));
   const double x88 = -x11 + x12;
   const double x89 = x88 + x9;
   const double x90 = -x13 - x3 - x5 - x9;
   const double x92 = x14*x90;
   const double friction_b3 = p->friction_b[2];
   const double friction_fc3 = p->friction_fc[2];
   const double x91 = 1.0/(x13 - x14*x90*x90);
   const double x93 = -x88 - x89*x92;
   const double x94 = q1dot*q1dot;
   const double x95 = x35*x94;
   const double tau_load3 = p->tau_load[2];
   const double x96 = tau_load3 + x39*x44 - x41*x43;
   const double tau_max3 = p->tau_max[2];
   const double x97 = -x53;
   const double x98 = x74*x94;
   const double x99 = x70 + x98;
   const double x100 = x17*x80 - x36*x80 + x80*x94 + x99;
   const double x101 = fmin(fmax(x100 + x52*x56 + x54*x58 + x68*x97, -tau_max3), tau_max3);
   const double x102 = -x101;
   const double x103 = x14*x87;
   const double friction_b2 = p->friction_b[1];
   const double friction_fc2 = p->friction_fc[1];
   const double x104 = sin_q2*x94;
   const double x105 = plant_l1*x104;
   const double tau_load2 = p->tau_load[1];
   const double x106 = tau_load2 + x41*(-x42 + x43) - x44*x45;
   const double tau_max2 = p->tau_max[1];
   const double x107 = ctrl_l1*x104;
   const double x108 = x107*x61;
   const double x109 = x107*x63;
   const double x110 = fmin(fmax(x108 + x109 + x56*x97 + x58*x69 + x65*x68 - x70 - x77 - x78 + x79 + x81 - x82 - x98, -tau_max2), tau_max2);
   const double x111 = dist_on*x106 - friction_b2*q2dot - x1*x105 - x103*x90 - x105*x4 + x110 - x22 + x25 - x28 + x30 + x33 + x40 + x95 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x37)
   ));
   const double x112 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x96 - friction_b3*q3dot - x102 - x103*x89 - x111*x91*x93 - x17*x20 - x20*x94 - x40 - x95 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x37)
   )))*1.0/(x12 - x14*x89*x89 - x91*x93*x93);
   const double x113 = x111*x91 - x112*x91*x93;
   dx[1] = -x112*x14*x89 - x113*x92 + x14*x87;
   dx[2] = q2dot;
   dx[3] = x113;
   dx[4] = q3dot;
   dx[5] = x112;
   const double x116 = x97*x97;
   const double x114 = x54*x54;
   const double x115 = x69*x69;
   const double x117 = 1.0/(-x114*x65 - x115*x52 - x116*x66 + x52*x65*x66 + 2*x54*x69*x97);
   const double x118 = -x54*x65 + x69*x97;
   const double x119 = -x100 - x102;
   const double x120 = -x52*x69 + x54*x97;
   const double x121 = -x108 - x109 + x110 + x83 + x99;
   const double x122 = -x84 - x86;
   dx[6] = -alpha1*x117*(x118*x119 + x120*x121 + x122*(-x116 + x52*x65)) - alpha1*x57;
   const double x123 = x54*x69 - x66*x97;
   dx[7] = -alpha2*x117*(x119*x123 + x120*x122 + x121*(-x114 + x52*x66)) - alpha2*x67;
   dx[8] = -alpha3*x117*(x118*x122 + x119*(-x115 + x65*x66) + x121*x123) - alpha3*x55;
   if (out) {
      out[0] = x85;
      out[1] = x110;
      out[2] = x101;
      out[3] = dist_on*x46;
      out[4] = dist_on*x106;
      out[5] = dist_on*x96;
      out[6] = x57;
      out[7] = x67;
      out[8] = x55;
      out[9] = x54*x55 + x57*x66 + x67*x69;
      out[10] = x55*x97 + x57*x69 + x65*x67;
      out[11] = x52*x55 + x54*x57 + x67*x97;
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
EXO_HOT void exo3_hgo_do_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo3_params *p = (const exo3_params *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0];
   const double x0 = plant_l1*plant_l1;
   const double plant_d2 = p->plant.d[1];
   const double x1 = plant_d2*plant_m2;
   const double cos_q2 = trig[3];
   const double x2 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double plant_l2 = p->plant.l[1];
   const double x4 = plant_l2*plant_m3;
   const double x5 = x2*x4;
   const double cos_q3 = trig[5], sin_q2 = trig[2], sin_q3 = trig[4];
   const double x6 = cos_q2*sin_q3 - cos_q3*sin_q2;
   const double plant_d3 = p->plant.d[2];
   const double x7 = plant_d3*plant_l1*plant_m3;
   const double x8 = -x6*x7;
   const double plant_I2 = p->plant.I[1];
   const double x9 = plant_d3*x4;
   const double x10 = sin_q3*x9;
   const double plant_I3 = p->plant.I[2];
   const double x11 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x12 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x10 + x11;
   const double x13 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x12 + 2*x3 + 2*x5 + 2*x8);
   const double plant_g = p->plant.g;
   const double sin_q1 = trig[0], cos_q1 = trig[1];
   const double x14 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x15 = plant_d3*(cos_q1*x14 - sin_q1*x6);
   const double x16 = plant_g*plant_m3;
   const double x17 = x15*x16;
   const double x18 = -x17;
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0], k21 = p->k[1][0], k31 = p->k[2][0];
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
   const double x19 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x20 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x21 = plant_d3*(cos_q1*x6 + sin_q1*x14);
   const double k12 = p->k[0][1], k22 = p->k[1][1], k32 = p->k[2][1];
   const double x22 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x23 = plant_l1*sin_q1;
   const double x24 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x25 = plant_l2*x24;
   const double x26 = x15 + x25;
   const double x27 = dist_on*(tau_load1 + x19*(cos_q1*plant_l1 + x20 - x21) + x22*(x23 + x26));
   const double x28 = plant_g*x23;
   const double x29 = plant_g*x1*x24;
   const double x30 = x16*x25;
   const double q3dot = state[5];
   const double x31 = q3dot*q3dot;
   const double x32 = cos_q3*x9;
   const double x33 = x31*x32;
   const double q2dot = state[3];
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
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1], ctrl_m3 = p->ctrl.m[2];
   const double ctrl_g = p->ctrl.g;
   const double sin_qhat1 = trig[6];
   const double x45 = ctrl_g*sin_qhat1;
   const double ctrl_l1 = p->ctrl.l[0];
   const double x46 = ctrl_l1*x45;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x47 = ctrl_d2*ctrl_m2;
   const double what2 = state[9];
   const double x48 = what2*what2;
   const double sin_qhat2 = trig[8];
   const double x49 = ctrl_l1*sin_qhat2;
   const double x50 = x48*x49;
   const double ctrl_l2 = p->ctrl.l[1];
   const double x51 = ctrl_l2*ctrl_m3;
   const double what3 = state[11], what1 = state[7];
   const double x55 = 2*what1;
   const double x56 = what3*x55;
   const double cos_qhat3 = trig[11];
   const double ctrl_d3 = p->ctrl.d[2];
   const double x52 = ctrl_d3*ctrl_m3;
   const double x53 = ctrl_l2*x52;
   const double x54 = cos_qhat3*x53;
   const double x57 = x54*x56;
   const double x58 = 2*what2*what3;
   const double x59 = x54*x58;
   const double x60 = what2*x55;
   const double x61 = x49*x60;
   const double x62 = what3*what3;
   const double x63 = x54*x62;
   const double cos_qhat1 = trig[7], cos_qhat2 = trig[9];
   const double x64 = ctrl_g*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x65 = x47*x64;
   const double x66 = x51*x64;
   const double sin_qhat3 = trig[10];
   const double x67 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double x68 = ctrl_l1*x52;
   const double x69 = x67*x68;
   const double x70 = cos_qhat2*sin_qhat3 - cos_qhat3*sin_qhat2;
   const double x71 = ctrl_g*x52*(cos_qhat1*x67 - sin_qhat1*x70);
   const double x72 = -x68*x70;
   const double x73 = sin_qhat3*x53;
   const double ctrl_I3 = p->ctrl.I[2];
   const double x74 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
   const double x75 = -x73 + x74;
   const double x76 = x72 + x75;
   const double kd3 = p->kd[2];
   const double kp3 = p->kp[2];
   const double q3d = ref[2], q3d_dot = ref[5];
   const double x77 = -what3;
   const double qhat3 = state[10];
   const double x78 = -qhat3;
   const double q3d_ddot = ref[8];
   const double alpha3 = p->alpha[2];
   const double z3 = state[14];
   const double x79 = alpha3*what3 + z3;
   const double x80 = -q3d_ddot + x79;
   const double x81 = -kd3*(-q3d_dot - x77) - kp3*(-q3d - x78) - x80;
   const double kd2 = p->kd[1];
   const double kp2 = p->kp[1];
   const double q2d = ref[1], q2d_dot = ref[4];
   const double x82 = -what2;
   const double qhat2 = state[8];
   const double x83 = -qhat2;
   const double q2d_ddot = ref[7];
   const double alpha2 = p->alpha[1];
   const double z2 = state[13];
   const double x84 = alpha2*what2 + z2;
   const double x85 = -q2d_ddot + x84;
   const double x86 = -kd2*(-q2d_dot - x82) - kp2*(-q2d - x83) - x85;
   const double x87 = cos_qhat2*ctrl_l1;
   const double x88 = x47*x87;
   const double x89 = x51*x87;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x90 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x73 + x74;
   const double x91 = -x72 - x88 - x89 - x90;
   const double kd1 = p->kd[0];
   const double kp1 = p->kp[0];
   const double q1d = ref[0], q1d_dot = ref[3];
   const double x92 = -what1;
   const double qhat1 = state[6];
   const double x93 = -qhat1;
   const double q1d_ddot = ref[6];
   const double alpha1 = p->alpha[0];
   const double z1 = state[12];
   const double x94 = alpha1*what1 + z1;
   const double x95 = -q1d_ddot + x94;
   const double x96 = -kd1*(-q1d_dot - x92) - kp1*(-q1d - x93) - x95;
   const double ctrl_I1 = p->ctrl.I[0];
   const double x97 = ctrl_l1*ctrl_l1;
   const double x98 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x97 + ctrl_m3*x97 + 2*x72 + 2*x88 + 2*x89 + x90;
   const double x99 = ctrl_d1*ctrl_m1*x45 + ctrl_m2*x46 + ctrl_m3*x46 + x47*x50 - x47*x61 - x48*x69 + x50*x51 - x51*x61 - x56*x69 - x57 + x58*x69 + x59 + x60*x69 - x62*x69 - x63 + x65 + x66 + x71 + x76*x81 + x86*x91 + x96*x98;
   const double x100 = -plant_d1*plant_g*plant_m1*sin_q1 - plant_m2*x28 - plant_m3*x28 - x1*x37 + x1*x44 + x18 + x27 - x29 - x30 + x31*x35 + x33 + x34*x35 - x35*x39 - x35*x41 + x35*x42 - x37*x4 + x4*x44 - x40 + x43 + x99;
   const double x101 = -x10 + x11;
   const double x102 = x101 + x8;
   const double x103 = -x12 - x3 - x5 - x8;
   const double x105 = x103*x13;
   const double x104 = 1.0/(x12 - x13*x103*x103);
   const double x106 = -x101 - x102*x105;
   const double tau_load3 = p->tau_load[2];
   const double x107 = dist_on*(tau_load3 + x15*x22 - x19*x21);
   const double x109 = x100*x13;
   const double x110 = q1dot*q1dot;
   const double x111 = x110*x35;
   const double tau_load2 = p->tau_load[1];
   const double x108 = dist_on*(tau_load2 + x19*(-x20 + x21) - x22*x26);
   const double x112 = x110*x36;
   const double x113 = what1*what1;
   const double x114 = x113*x49;
   const double x115 = x113*x69;
   const double x116 = -x75;
   const double x117 = x114*x47 + x114*x51 - x115 + x116*x81 + x57 - x59 + x63 - x65 - x66 - x71 + x86*x90 + x91*x96;
   const double x118 = -x1*x112 - x103*x109 + x108 + x111 - x112*x4 + x117 + x17 + x29 + x30 - x33 + x40 - x43;
   const double x119 = x113*x54 + x115 + x116*x86 + x48*x54 - x54*x60 + x71 + x74*x81 + x76*x96;
   const double x120 = (-x102*x109 - x104*x106*x118 + x107 - x110*x32 - x111 + x119 + x18 - x32*x34 + x32*x41)*1.0/(-x104*x106*x106 + x11 - x13*x102*x102);
   const double x121 = -x104*x106*x120 + x104*x118;
   dx[1] = x100*x13 - x102*x120*x13 - x105*x121;
   dx[2] = q2dot;
   dx[3] = x121;
   dx[4] = q3dot;
   dx[5] = x120;
   const double theta1 = p->theta[0];
   const double q1 = state[0];
   const double x122 = -q1 - x93;
   dx[6] = -2*theta1*x122 - x92;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   const double x123 = -kd1*q1d_dot + kd1*what1 - kp1*q1d + kp1*qhat1 + x95;
   dx[7] = hgo_uses_tauhat*x94 - x122*theta1*theta1 - x123;
   const double theta2 = p->theta[1];
   const double q2 = state[2];
   const double x124 = -q2 - x83;
   dx[8] = -2*theta2*x124 - x82;
   const double x125 = -kd2*q2d_dot + kd2*what2 - kp2*q2d + kp2*qhat2 + x85;
   dx[9] = hgo_uses_tauhat*x84 - x124*theta2*theta2 - x125;
   const double theta3 = p->theta[2];
   const double q3 = state[4];
   const double x126 = -q3 - x78;
   dx[10] = -2*theta3*x126 - x77;
   const double x127 = -kd3*q3d_dot + kd3*what3 - kp3*q3d + kp3*qhat3 + x80;
   dx[11] = hgo_uses_tauhat*x79 - x126*theta3*theta3 - x127;
   dx[12] = alpha1*x123 - alpha1*x94;
   dx[13] = alpha2*x125 - alpha2*x84;
   dx[14] = alpha3*x127 - alpha3*x79;
   if (out) {
      out[0] = x99;
      out[1] = x117;
      out[2] = x119;
      out[3] = x27;
      out[4] = x108;
      out[5] = x107;
      out[6] = x94;
      out[7] = x84;
      out[8] = x79;
      out[9] = x76*x79 + x84*x91 + x94*x98;
      out[10] = x116*x79 + x84*x90 + x91*x94;
      out[11] = x116*x84 + x74*x79 + x76*x94;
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
EXO_HOT void exo3_hgo_do_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo3_params *p = (const exo3_params *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0];
   const double x0 = plant_l1*plant_l1;
   const double plant_d2 = p->plant.d[1];
   const double x1 = plant_d2*plant_m2;
   const double cos_q2 = trig[3];
   const double x2 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double plant_l2 = p->plant.l[1];
   const double x4 = plant_l2*plant_m3;
   const double x5 = x2*x4;
   const double cos_q3 = trig[5], sin_q2 = trig[2], sin_q3 = trig[4];
   const double x6 = cos_q2*sin_q3 - cos_q3*sin_q2;
   const double plant_d3 = p->plant.d[2];
   const double x7 = plant_d3*plant_l1*plant_m3;
   const double x8 = -x6*x7;
   const double plant_I2 = p->plant.I[1];
   const double x9 = plant_d3*x4;
   const double x10 = sin_q3*x9;
   const double plant_I3 = p->plant.I[2];
   const double x11 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x12 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x10 + x11;
   const double x13 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x12 + 2*x3 + 2*x5 + 2*x8);
   const double friction_b1 = p->friction_b[0];
   const double friction_fc1 = p->friction_fc[0];
   const double plant_g = p->plant.g;
   const double q2dot = state[3], q3dot = state[5];
   const double sin_q1 = trig[0];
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
   const double cos_q1 = trig[1];
   const double x26 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x27 = plant_g*x1*x26;
   const double x28 = plant_l2*x26;
   const double x29 = plant_g*plant_m3;
   const double x30 = x28*x29;
   const double x31 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x32 = x31*x7;
   const double friction_eps = p->friction_eps;
   const double x33 = 1.0/friction_eps;
   const double x34 = plant_d3*(cos_q1*x31 - sin_q1*x6);
   const double x35 = x29*x34;
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0], k21 = p->k[1][0], k31 = p->k[2][0];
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
   const double x36 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x37 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x38 = plant_d3*(cos_q1*x6 + sin_q1*x31);
   const double k12 = p->k[0][1], k22 = p->k[1][1], k32 = p->k[2][1];
   const double x39 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x40 = x28 + x34;
   const double x41 = tau_load1 + x36*(cos_q1*plant_l1 + x37 - x38) + x39*(x14 + x40);
   const double tau_max1 = p->tau_max[0];
   const double cos_qhat2 = trig[9], cos_qhat3 = trig[11], sin_qhat2 = trig[8], sin_qhat3 = trig[10];
   const double x42 = cos_qhat2*sin_qhat3 - cos_qhat3*sin_qhat2;
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d3 = p->ctrl.d[2];
   const double ctrl_m3 = p->ctrl.m[2];
   const double x43 = ctrl_d3*ctrl_m3;
   const double x44 = ctrl_l1*x43;
   const double x45 = -x42*x44;
   const double ctrl_l2 = p->ctrl.l[1];
   const double x46 = ctrl_l2*x43;
   const double x47 = sin_qhat3*x46;
   const double ctrl_I3 = p->ctrl.I[2];
   const double x48 = ctrl_I3 + ctrl_m3*(ctrl_d3*ctrl_d3);
   const double x49 = -x47 + x48;
   const double x50 = x45 + x49;
   const double kd3 = p->kd[2];
   const double kp3 = p->kp[2];
   const double q3d = ref[2], q3d_ddot = ref[8], q3d_dot = ref[5];
   const double what3 = state[11];
   const double x51 = -what3;
   const double qhat3 = state[10];
   const double x52 = -qhat3;
   const double alpha3 = p->alpha[2];
   const double z3 = state[14];
   const double x53 = alpha3*what3 + z3;
   const double x54 = -kd3*(-q3d_dot - x51) - kp3*(-q3d - x52) + q3d_ddot - x53;
   const double kd1 = p->kd[0];
   const double kp1 = p->kp[0];
   const double q1d = ref[0], q1d_ddot = ref[6], q1d_dot = ref[3];
   const double what1 = state[7];
   const double x55 = -what1;
   const double qhat1 = state[6];
   const double x56 = -qhat1;
   const double alpha1 = p->alpha[0];
   const double z1 = state[12];
   const double x57 = alpha1*what1 + z1;
   const double x58 = -kd1*(-q1d_dot - x55) - kp1*(-q1d - x56) + q1d_ddot - x57;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1];
   const double x59 = ctrl_l1*ctrl_l1;
   const double x60 = cos_qhat2*ctrl_l1;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x61 = ctrl_d2*ctrl_m2;
   const double x62 = x60*x61;
   const double x63 = ctrl_l2*ctrl_m3;
   const double x64 = x60*x63;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x65 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2) + ctrl_m3*(ctrl_l2*ctrl_l2) - 2*x47 + x48;
   const double x66 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*x59 + ctrl_m3*x59 + 2*x45 + 2*x62 + 2*x64 + x65;
   const double kd2 = p->kd[1];
   const double kp2 = p->kp[1];
   const double q2d = ref[1], q2d_ddot = ref[7], q2d_dot = ref[4];
   const double what2 = state[9];
   const double x67 = -what2;
   const double qhat2 = state[8];
   const double x68 = -qhat2;
   const double alpha2 = p->alpha[1];
   const double z2 = state[13];
   const double x69 = alpha2*what2 + z2;
   const double x70 = -kd2*(-q2d_dot - x67) - kp2*(-q2d - x68) + q2d_ddot - x69;
   const double x71 = -x45 - x62 - x64 - x65;
   const double cos_qhat1 = trig[7], sin_qhat1 = trig[6];
   const double ctrl_g = p->ctrl.g;
   const double x72 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double x73 = ctrl_g*x43*(cos_qhat1*x72 - sin_qhat1*x42);
   const double x74 = ctrl_g*sin_qhat1;
   const double x75 = ctrl_l1*x74;
   const double x76 = what2*what2;
   const double x77 = ctrl_l1*sin_qhat2;
   const double x78 = x76*x77;
   const double x79 = x44*x72;
   const double x80 = what3*what3;
   const double x81 = 2*what1;
   const double x82 = what2*x81;
   const double x83 = x77*x82;
   const double x84 = what3*x81;
   const double x85 = 2*what2*what3;
   const double x86 = ctrl_g*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x87 = x61*x86;
   const double x88 = x63*x86;
   const double x89 = cos_qhat3*x46;
   const double x90 = x80*x89;
   const double x91 = x84*x89;
   const double x92 = x85*x89;
   const double x93 = x87 + x88 - x90 - x91 + x92;
   const double x94 = ctrl_d1*ctrl_m1*x74 + ctrl_m2*x75 + ctrl_m3*x75 + x61*x78 - x61*x83 + x63*x78 - x63*x83 + x73 - x76*x79 - x79*x80 + x79*x82 - x79*x84 + x79*x85 + x93;
   const double x95 = fmin(fmax(x50*x54 + x58*x66 + x70*x71 + x94, -tau_max1), tau_max1);
   const double x96 = -x95;
   const double x97 = dist_on*x41 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x31 + plant_d3*plant_l1*plant_m3*x16*x31 + plant_d3*plant_l1*plant_m3*x24*x31 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x15 - plant_m3*x15 - q1dot*x21*x32 - x1*x18 - x18*x4 + x20 - x22*x32 - x23 + x25 - x27 - x30 - x35 - x96 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x33)
   ));
   const double x98 = -x10 + x11;
   const double x99 = x8 + x98;
   const double x100 = -x12 - x3 - x5 - x8;
   const double x102 = x100*x13;
   const double friction_b3 = p->friction_b[2];
   const double friction_fc3 = p->friction_fc[2];
   const double x101 = 1.0/(x12 - x13*x100*x100);
   const double x103 = -x102*x99 - x98;
   const double x104 = q1dot*q1dot;
   const double x105 = x104*x32;
   const double tau_load3 = p->tau_load[2];
   const double x106 = tau_load3 + x34*x39 - x36*x38;
   const double tau_max3 = p->tau_max[2];
   const double x107 = -x49;
   const double x108 = what1*what1;
   const double x109 = x108*x79;
   const double x110 = x109 + x73;
   const double x111 = x108*x89 + x110 + x76*x89 - x82*x89;
   const double x112 = fmin(fmax(x107*x70 + x111 + x48*x54 + x50*x58, -tau_max3), tau_max3);
   const double x113 = -x112;
   const double x114 = x13*x97;
   const double friction_b2 = p->friction_b[1];
   const double friction_fc2 = p->friction_fc[1];
   const double x115 = x104*x17;
   const double tau_load2 = p->tau_load[1];
   const double x116 = tau_load2 + x36*(-x37 + x38) - x39*x40;
   const double tau_max2 = p->tau_max[1];
   const double x117 = x108*x77;
   const double x118 = x117*x61;
   const double x119 = x117*x63;
   const double x120 = fmin(fmax(x107*x54 - x109 + x118 + x119 + x58*x71 + x65*x70 - x73 - x87 - x88 + x90 + x91 - x92, -tau_max2), tau_max2);
   const double x121 = dist_on*x116 - friction_b2*q2dot - x1*x115 - x100*x114 + x105 - x115*x4 + x120 - x20 + x23 - x25 + x27 + x30 + x35 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x33)
   ));
   const double x122 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x106 - friction_b3*q3dot - x101*x103*x121 - x104*x19 - x105 - x113 - x114*x99 - x16*x19 - x35 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x33)
   )))*1.0/(-x101*x103*x103 + x11 - x13*x99*x99);
   const double x123 = -x101*x103*x122 + x101*x121;
   dx[1] = -x102*x123 - x122*x13*x99 + x13*x97;
   dx[2] = q2dot;
   dx[3] = x123;
   dx[4] = q3dot;
   dx[5] = x122;
   const double theta1 = p->theta[0];
   const double q1 = state[0];
   const double x124 = -q1 - x56;
   dx[6] = -2*theta1*x124 - x55;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   const double x127 = x107*x107;
   const double x125 = x50*x50;
   const double x126 = x71*x71;
   const double x128 = 1.0/(2*x107*x50*x71 - x125*x65 - x126*x48 - x127*x66 + x48*x65*x66);
   const double x129 = x107*x71 - x50*x65;
   const double x130 = -x111 - x113;
   const double x131 = x107*x50 - x48*x71;
   const double x132 = x110 - x118 - x119 + x120 + x93;
   const double x133 = -x94 - x96;
   const double x134 = x128*(x129*x130 + x131*x132 + x133*(-x127 + x48*x65));
   dx[7] = hgo_uses_tauhat*x57 - x124*theta1*theta1 + x134;
   const double theta2 = p->theta[1];
   const double q2 = state[2];
   const double x135 = -q2 - x68;
   dx[8] = -2*theta2*x135 - x67;
   const double x136 = -x107*x66 + x50*x71;
   const double x137 = x128*(x130*x136 + x131*x133 + x132*(-x125 + x48*x66));
   dx[9] = hgo_uses_tauhat*x69 - x135*theta2*theta2 + x137;
   const double theta3 = p->theta[2];
   const double q3 = state[4];
   const double x138 = -q3 - x52;
   dx[10] = -2*theta3*x138 - x51;
   const double x139 = x128*(x129*x133 + x130*(-x126 + x65*x66) + x132*x136);
   dx[11] = hgo_uses_tauhat*x53 - x138*theta3*theta3 + x139;
   dx[12] = -alpha1*x134 - alpha1*x57;
   dx[13] = -alpha2*x137 - alpha2*x69;
   dx[14] = -alpha3*x139 - alpha3*x53;
   if (out) {
      out[0] = x95;
      out[1] = x120;
      out[2] = x112;
      out[3] = dist_on*x41;
      out[4] = dist_on*x116;
      out[5] = dist_on*x106;
      out[6] = x57;
      out[7] = x69;
      out[8] = x53;
      out[9] = x50*x53 + x57*x66 + x69*x71;
      out[10] = x107*x53 + x57*x71 + x65*x69;
      out[11] = x107*x69 + x48*x53 + x50*x57;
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
EXO_HOT void exo3_do_full_state_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo3_params *p = (const exo3_params *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0];
   const double x0 = plant_l1*plant_l1;
   const double plant_d2 = p->plant.d[1];
   const double x1 = plant_d2*plant_m2;
   const double cos_q2 = trig[3];
   const double x2 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double plant_l2 = p->plant.l[1];
   const double x4 = plant_l2*plant_m3;
   const double x5 = x2*x4;
   const double cos_q3 = trig[5], sin_q2 = trig[2], sin_q3 = trig[4];
   const double x6 = cos_q2*sin_q3;
   const double x7 = -cos_q3*sin_q2 + x6;
   const double x8 = -x7;
   const double plant_d3 = p->plant.d[2];
   const double x9 = plant_d3*plant_l1*plant_m3;
   const double x10 = x8*x9;
   const double plant_I2 = p->plant.I[1];
   const double x11 = plant_d3*x4;
   const double x12 = sin_q3*x11;
   const double plant_I3 = p->plant.I[2];
   const double x13 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x14 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x12 + x13;
   const double x15 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + 2*x10 + x14 + 2*x3 + 2*x5);
   const double plant_g = p->plant.g;
   const double q2dot = state[3], q3dot = state[5];
   const double sin_q1 = trig[0], cos_q1 = trig[1];
   const double x16 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x17 = cos_q1*x16 - sin_q1*x7;
   const double x18 = plant_d3*x17;
   const double x19 = plant_g*plant_m3;
   const double x20 = x18*x19;
   const double x21 = -x20;
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0], k21 = p->k[1][0], k31 = p->k[2][0];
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
   const double x22 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x23 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x24 = plant_d3*(cos_q1*x7 + sin_q1*x16);
   const double k12 = p->k[0][1], k22 = p->k[1][1], k32 = p->k[2][1];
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
   const double x43 = 2*q2dot;
   const double x41 = cos_q3*x11;
   const double x42 = q3dot*x41;
   const double x44 = x42*x43;
   const double x45 = 2*q1dot;
   const double x46 = x38*x45;
   const double x47 = x42*x45;
   const double x48 = q2dot*sin_q2;
   const double x49 = plant_l1*x45*x48;
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d3 = p->ctrl.d[2];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1], ctrl_m3 = p->ctrl.m[2];
   const double ctrl_g = p->ctrl.g;
   const double x50 = ctrl_d3*ctrl_g*ctrl_m3*x17;
   const double x51 = ctrl_l1*ctrl_m3;
   const double alpha1 = p->alpha[0];
   const double xi1 = state[6];
   const double x52 = ctrl_d3*x8;
   const double x53 = x51*x52;
   const double ctrl_l2 = p->ctrl.l[1];
   const double x54 = ctrl_l2*ctrl_m3;
   const double x55 = ctrl_d3*x54;
   const double x56 = sin_q3*x55;
   const double ctrl_I3 = p->ctrl.I[2];
   const double x57 = ctrl_d3*ctrl_d3;
   const double x58 = ctrl_m3*x57;
   const double x59 = ctrl_I3 + x58;
   const double x60 = -x56 + x59;
   const double x61 = x53 + x60;
   const double x62 = cos_q2*ctrl_l1;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x63 = ctrl_d2*ctrl_m2;
   const double x64 = x62*x63;
   const double x65 = x54*x62;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x66 = ctrl_d2*ctrl_d2;
   const double x67 = ctrl_m2*x66;
   const double x68 = ctrl_l2*ctrl_l2;
   const double x69 = ctrl_m3*x68;
   const double x70 = 2*x56;
   const double x71 = ctrl_I2 + x59 + x67 + x69 - x70;
   const double x72 = -x53 - x64 - x65 - x71;
   const double ctrl_I1 = p->ctrl.I[0];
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
   const double kd1 = p->kd[0];
   const double kp1 = p->kp[0];
   const double q1 = state[0];
   const double q1d = ref[0], q1d_ddot = ref[6], q1d_dot = ref[3];
   const double x85 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
   const double kd2 = p->kd[1];
   const double kp2 = p->kp[1];
   const double q2 = state[2];
   const double q2d = ref[1], q2d_ddot = ref[7], q2d_dot = ref[4];
   const double x86 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
   const double kd3 = p->kd[2];
   const double kp3 = p->kp[2];
   const double q3 = state[4];
   const double q3d = ref[2], q3d_ddot = ref[8], q3d_dot = ref[5];
   const double x87 = -kd3*(-q3d_dot + q3dot) - kp3*(q3 - q3d) + q3d_ddot;
   const double x88 = ctrl_l1*x63;
   const double x89 = ctrl_l1*x54;
   const double x90 = x35*x55;
   const double x91 = ctrl_d3*x16*x51;
   const double x92 = cos_q3*x55;
   const double x93 = q3dot*x92;
   const double x94 = x45*x93;
   const double x95 = x48*x88;
   const double x96 = x48*x89;
   const double x97 = q3dot*x91;
   const double x98 = x43*x93;
   const double x99 = q2dot*x91;
   const double x100 = 2*q3dot*x99 - x34*x91 - x37*x91 + x39*x88 + x39*x89 - x45*x95 - x45*x96 - x45*x97 + x45*x99 + x61*x87 + x72*x86 + x79*x85 - x90 - x94 + x98;
   const double x101 = ctrl_d1*ctrl_m1*x81 + ctrl_l1*ctrl_m2*x81 + x100 + x50 + x51*x81 - x80 + x83 + x84;
   const double x102 = -plant_d1*plant_g*plant_m1*sin_q1 - plant_m2*x31 - plant_m3*x31 - q2dot*x46 - q3dot*x38*x43 + q3dot*x46 - x1*x40 + x1*x49 + x101 + x21 + x30 - x32 - x33 + x34*x38 + x36 + x37*x38 - x4*x40 + x4*x49 - x44 + x47;
   const double x103 = -x12 + x13;
   const double x104 = x10 + x103;
   const double x105 = -x10 - x14 - x3 - x5;
   const double x107 = x105*x15;
   const double x106 = 1.0/(x14 - x15*x105*x105);
   const double x108 = -x103 - x104*x107;
   const double tau_load3 = p->tau_load[2];
   const double x109 = dist_on*(tau_load3 + x18*x25 - x22*x24);
   const double x111 = x102*x15;
   const double x112 = q1dot*q1dot;
   const double x113 = x112*x38;
   const double tau_load2 = p->tau_load[1];
   const double x110 = dist_on*(tau_load2 + x22*(-x23 + x24) - x25*x29);
   const double x114 = sin_q2*x112;
   const double x115 = plant_l1*x114;
   const double alpha2 = p->alpha[1];
   const double xi2 = state[7];
   const double x116 = -x60;
   const double x117 = alpha2*(q1dot*x72 + q2dot*x71 + q3dot*x116 - xi2);
   const double x118 = x112*x91;
   const double x119 = x114*x88 + x114*x89 + x116*x87 - x118 + x71*x86 + x72*x85 + x90 + x94;
   const double x120 = -x117 + x119 - x50 - x83 - x84 - x98;
   const double x121 = -x1*x115 - x105*x111 + x110 + x113 - x115*x4 + x120 + x20 + x32 + x33 - x36 + x44 - x47;
   const double alpha3 = p->alpha[2];
   const double xi3 = state[8];
   const double x122 = alpha3*(q1dot*x61 + q2dot*x116 + q3dot*x59 - xi3);
   const double x123 = q1dot*x92;
   const double x124 = x112*x92 + x116*x86 + x118 - x123*x43 + x37*x92 + x59*x87 + x61*x85;
   const double x125 = -x122 + x124 + x50;
   const double x126 = (q2dot*x41*x45 - x104*x111 - x106*x108*x121 + x109 - x112*x41 - x113 + x125 + x21 - x37*x41)*1.0/(-x106*x108*x108 + x13 - x15*x104*x104);
   const double x127 = -x106*x108*x126 + x106*x121;
   dx[1] = x102*x15 - x104*x126*x15 - x107*x127;
   dx[2] = q2dot;
   dx[3] = x127;
   dx[4] = q3dot;
   dx[5] = x126;
   const double x128 = x93 + x97 - x99;
   const double x129 = x128 + x95 + x96;
   const double x130 = q1dot*sin_q2;
   const double x131 = x130*x88;
   const double x132 = x130*x89;
   const double x133 = q1dot*x91;
   const double x134 = -q2dot*x92 + x123;
   const double x135 = x133 + x134;
   dx[6] = -q1dot*x129 + q2dot*(x131 + x132 - x133 + x93) + q3dot*x135 + x100;
   dx[7] = q1dot*(x129 - x131 - x132 + x133) - 3*q2dot*x93 - q3dot*x134 + x119;
   dx[8] = q1dot*(-x128 - x135) + q2dot*(x134 + x93) + x124;
   if (out) {
      out[0] = x101;
      out[1] = x120;
      out[2] = x125;
      out[3] = x30;
      out[4] = x110;
      out[5] = x109;
      const double x136 = ctrl_m3*ctrl_m3;
      const double x137 = x136*x52;
      const double x138 = ctrl_l1*x68;
      const double x139 = ctrl_d3*x136;
      const double x140 = x136*x57;
      const double x141 = ctrl_l2*x140;
      const double x142 = x141*x62;
      const double x143 = x141*x8;
      const double x144 = ctrl_l1*sin_q3*x143;
      const double x145 = ctrl_I3*x64 + ctrl_I3*x65 + x142 + x144 + x58*x64;
      const double x146 = -ctrl_I2*x53 - x137*x138 - x138*x139*x6 + x145 - x53*x67 - x55*x6*x88;
      const double x147 = ctrl_I2*ctrl_I3;
      const double x148 = ctrl_I1*ctrl_I2;
      const double x149 = ctrl_I1*ctrl_I3;
      const double x150 = ctrl_I1*x58;
      const double x151 = ctrl_I2*x58;
      const double x152 = ctrl_I3*x67;
      const double x153 = ctrl_I3*x69;
      const double x154 = x140*x68;
      const double x155 = ctrl_I1*x154;
      const double x156 = x140*x74;
      const double x157 = ctrl_I2*x156;
      const double x158 = x66*x74*(ctrl_m2*ctrl_m2);
      const double x159 = ctrl_I3*x158;
      const double x160 = x68*x74;
      const double x161 = x136*x160;
      const double x162 = ctrl_I3*x161;
      const double x163 = x160*x57*(ctrl_m3*ctrl_m3*ctrl_m3);
      const double x164 = x58*x67;
      const double x165 = ctrl_I3*x75;
      const double x166 = cos_q2*cos_q2;
      const double x167 = x166*x54;
      const double x168 = sin_q3*sin_q3;
      const double x169 = ctrl_d2*x75;
      const double x170 = 2*x169;
      const double x171 = x158*x166;
      const double x172 = x154*x168;
      const double x173 = x8*x8;
      const double x174 = x156*x173;
      const double x175 = 1.0/(ctrl_I1*x147 - 2*ctrl_d2*x165*x167 - x141*x166*x170 - x143*x170*x6 + x147*x73 + x147*x75 + x147*x76 + x148*x58 + x149*x67 + x149*x69 + x150*x67 + x151*x73 + x151*x75 + x152*x73 + x152*x76 + x153*x73 + x153*x75 + x154*x73 + x154*x75 - x155*x168 + x155 + x156*x67 - x157*x173 + x157 + x158*x58 - x159*x166 + x159 - x162*x166 + x162 - x163*x166 - x163*x168 - x163*x173 - 2*x163*x6*x8 + x163 + x164*x73 - x171*x58 - x172*x73 - x172*x75 - x174*x67);
      const double x176 = x122*x175;
      const double x177 = x147 + x151 + x152 + x153 + x154 + x164 - x172;
      const double x178 = x145 + x177;
      const double x179 = x117*x175;
      const double x180 = x175*x80;
      out[6] = x146*x176 + x177*x180 + x178*x179;
      const double x181 = ctrl_I3*x73 + ctrl_I3*x76 + x149 + x150 + x156 + x165 - x174 + x58*x73 + x58*x75;
      const double x182 = ctrl_l2*x74;
      const double x183 = sin_q3*x139*x182;
      const double x184 = cos_q2*x137*x182;
      const double x185 = cos_q2*ctrl_m3*x169*x52;
      const double x186 = -ctrl_I1*x56 + x146 + x181 - x183 - x184 - x185 - x56*x73 - x56*x75;
      out[7] = x176*x186 + x178*x180 + x179*(ctrl_I3*x77 + ctrl_I3*x78 + 2*x142 + 2*x144 + x177 + x181 + x58*x77);
      out[8] = x146*x180 + x176*(ctrl_I1*x67 + ctrl_I1*x69 - ctrl_I1*x70 + ctrl_I2*x73 + ctrl_I2*x75 + ctrl_I2*x76 + x148 + x158 - x161*x166 + x161 - x167*x170 - x171 + x181 - 2*x183 - 2*x184 - 2*x185 + x67*x73 + x67*x76 + x69*x73 + x69*x75 - x70*x73 - x70*x75) + x179*x186;
      out[9] = x80;
      out[10] = x117;
      out[11] = x122;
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
EXO_HOT void exo3_do_full_state_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo3_params *p = (const exo3_params *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0];
   const double x0 = plant_l1*plant_l1;
   const double plant_d2 = p->plant.d[1];
   const double x1 = plant_d2*plant_m2;
   const double cos_q2 = trig[3];
   const double x2 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double plant_l2 = p->plant.l[1];
   const double x4 = plant_l2*plant_m3;
   const double x5 = x2*x4;
   const double cos_q3 = trig[5], sin_q2 = trig[2], sin_q3 = trig[4];
   const double x6 = cos_q2*sin_q3;
   const double x7 = -cos_q3*sin_q2 + x6;
   const double x8 = -x7;
   const double plant_d3 = p->plant.d[2];
   const double x9 = plant_d3*plant_l1*plant_m3;
   const double x10 = x8*x9;
   const double plant_I2 = p->plant.I[1];
   const double x11 = plant_d3*x4;
   const double x12 = sin_q3*x11;
   const double plant_I3 = p->plant.I[2];
   const double x13 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x14 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x12 + x13;
   const double x15 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + 2*x10 + x14 + 2*x3 + 2*x5);
   const double friction_b1 = p->friction_b[0];
   const double friction_fc1 = p->friction_fc[0];
   const double plant_g = p->plant.g;
   const double q2dot = state[3], q3dot = state[5];
   const double sin_q1 = trig[0];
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
   const double cos_q1 = trig[1];
   const double x30 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x31 = plant_g*x1*x30;
   const double x32 = plant_l2*x30;
   const double x33 = plant_g*plant_m3;
   const double x34 = x32*x33;
   const double x35 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x36 = x35*x9;
   const double friction_eps = p->friction_eps;
   const double x37 = 1.0/friction_eps;
   const double x38 = cos_q1*x35 - sin_q1*x7;
   const double x39 = plant_d3*x38;
   const double x40 = x33*x39;
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0], k21 = p->k[1][0], k31 = p->k[2][0];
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
   const double x41 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x42 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x43 = plant_d3*(cos_q1*x7 + sin_q1*x35);
   const double k12 = p->k[0][1], k22 = p->k[1][1], k32 = p->k[2][1];
   const double x44 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x45 = x32 + x39;
   const double x46 = tau_load1 + x41*(cos_q1*plant_l1 + x42 - x43) + x44*(x16 + x45);
   const double tau_max1 = p->tau_max[0];
   const double kd1 = p->kd[0];
   const double kp1 = p->kp[0];
   const double q1 = state[0];
   const double q1d = ref[0], q1d_ddot = ref[6], q1d_dot = ref[3];
   const double x47 = -kd1*(-q1d_dot + q1dot) - kp1*(q1 - q1d) + q1d_ddot;
   const double ctrl_d2 = p->ctrl.d[1];
   const double ctrl_m2 = p->ctrl.m[1];
   const double x53 = ctrl_d2*ctrl_m2;
   const double ctrl_l2 = p->ctrl.l[1];
   const double ctrl_m3 = p->ctrl.m[2];
   const double x56 = ctrl_l2*ctrl_m3;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0];
   const double x48 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double ctrl_l1 = p->ctrl.l[0];
   const double x49 = ctrl_l1*ctrl_l1;
   const double x50 = ctrl_m2*x49;
   const double x51 = ctrl_m3*x49;
   const double x52 = cos_q2*ctrl_l1;
   const double x54 = x52*x53;
   const double x55 = 2*x54;
   const double x57 = x52*x56;
   const double x58 = 2*x57;
   const double x59 = ctrl_l1*ctrl_m3;
   const double ctrl_d3 = p->ctrl.d[2];
   const double x60 = ctrl_d3*x8;
   const double x61 = x59*x60;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x62 = ctrl_d2*ctrl_d2;
   const double x63 = ctrl_m2*x62;
   const double x64 = ctrl_l2*ctrl_l2;
   const double x65 = ctrl_m3*x64;
   const double x66 = ctrl_d3*x56;
   const double x67 = sin_q3*x66;
   const double x68 = 2*x67;
   const double ctrl_I3 = p->ctrl.I[2];
   const double x69 = ctrl_d3*ctrl_d3;
   const double x70 = ctrl_m3*x69;
   const double x71 = ctrl_I3 + x70;
   const double x72 = ctrl_I2 + x63 + x65 - x68 + x71;
   const double x73 = ctrl_I1 + x48 + x50 + x51 + x55 + x58 + 2*x61 + x72;
   const double kd2 = p->kd[1];
   const double kp2 = p->kp[1];
   const double q2 = state[2];
   const double q2d = ref[1], q2d_ddot = ref[7], q2d_dot = ref[4];
   const double x74 = -kd2*(-q2d_dot + q2dot) - kp2*(q2 - q2d) + q2d_ddot;
   const double x75 = -x54 - x57 - x61 - x72;
   const double kd3 = p->kd[2];
   const double kp3 = p->kp[2];
   const double q3 = state[4];
   const double q3d = ref[2], q3d_ddot = ref[8], q3d_dot = ref[5];
   const double x76 = -kd3*(-q3d_dot + q3dot) - kp3*(q3 - q3d) + q3d_ddot;
   const double x77 = -x67 + x71;
   const double x78 = x61 + x77;
   const double x79 = ctrl_l1*x19;
   const double x80 = x28*x66;
   const double x81 = ctrl_d3*x35*x59;
   const double x82 = cos_q3*x66;
   const double x83 = q3dot*x82;
   const double x84 = x22*x83;
   const double x85 = ctrl_l1*sin_q2;
   const double x86 = q2dot*x85;
   const double x87 = x53*x86;
   const double x88 = x56*x86;
   const double x89 = q3dot*x81;
   const double x90 = q2dot*x83;
   const double x91 = 2*x90;
   const double x92 = q2dot*x81;
   const double alpha1 = p->alpha[0];
   const double xi1 = state[6];
   const double x93 = alpha1*(q1dot*x73 + q2dot*x75 + q3dot*x78 - xi1);
   const double ctrl_g = p->ctrl.g;
   const double x94 = ctrl_g*sin_q1;
   const double x95 = ctrl_g*x30;
   const double x96 = x53*x95;
   const double x97 = ctrl_d3*ctrl_g*ctrl_m3*x38;
   const double x98 = x56*x95;
   const double x99 = x96 + x97 + x98;
   const double x100 = ctrl_d1*ctrl_m1*x94 + ctrl_l1*ctrl_m2*x94 + x59*x94 - x93 + x99;
   const double x101 = fmin(fmax(2*q3dot*x92 + x100 - x18*x81 - x22*x87 - x22*x88 - x22*x89 + x22*x92 - x27*x81 + x47*x73 + x53*x79 + x56*x79 + x74*x75 + x76*x78 - x80 - x84 + x91, -tau_max1), tau_max1);
   const double x102 = -x101;
   const double x103 = dist_on*x46 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x35 + plant_d3*plant_l1*plant_m3*x18*x35 + plant_d3*plant_l1*plant_m3*x27*x35 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x17 - plant_m3*x17 - q1dot*x24*x36 - x1*x20 - x102 - x20*x4 + x23 - x25*x36 - x26 + x29 - x31 - x34 - x40 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x37)
   ));
   const double x104 = -x12 + x13;
   const double x105 = x10 + x104;
   const double x106 = -x10 - x14 - x3 - x5;
   const double x108 = x106*x15;
   const double friction_b3 = p->friction_b[2];
   const double friction_fc3 = p->friction_fc[2];
   const double x107 = 1.0/(x14 - x15*x106*x106);
   const double x109 = -x104 - x105*x108;
   const double x110 = q1dot*q1dot;
   const double x111 = x110*x36;
   const double tau_load3 = p->tau_load[2];
   const double x112 = tau_load3 + x39*x44 - x41*x43;
   const double tau_max3 = p->tau_max[2];
   const double x113 = q1dot*x82;
   const double x114 = x110*x81;
   const double x115 = -x77;
   const double alpha3 = p->alpha[2];
   const double xi3 = state[8];
   const double x116 = alpha3*(q1dot*x78 + q2dot*x115 + q3dot*x71 - xi3);
   const double x117 = fmin(fmax(x110*x82 - x113*x24 + x114 + x115*x74 - x116 + x18*x82 + x47*x78 + x71*x76 + x97, -tau_max3), tau_max3);
   const double x118 = x103*x15;
   const double friction_b2 = p->friction_b[1];
   const double friction_fc2 = p->friction_fc[1];
   const double x119 = sin_q2*x110;
   const double x120 = plant_l1*x119;
   const double tau_load2 = p->tau_load[1];
   const double x121 = tau_load2 + x41*(-x42 + x43) - x44*x45;
   const double tau_max2 = p->tau_max[1];
   const double x122 = ctrl_l1*x119;
   const double x123 = -x97;
   const double alpha2 = p->alpha[1];
   const double xi2 = state[7];
   const double x124 = alpha2*(q1dot*x75 + q2dot*x72 + q3dot*x115 - xi2);
   const double x125 = fmin(fmax(-x114 + x115*x76 + x122*x53 + x122*x56 + x123 - x124 + x47*x75 + x72*x74 + x80 + x84 - x91 - x96 - x98, -tau_max2), tau_max2);
   const double x126 = dist_on*x121 - friction_b2*q2dot - x1*x120 - x106*x118 + x111 - x120*x4 + x125 - x23 + x26 - x29 + x31 + x34 + x40 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x37)
   ));
   const double x127 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x112 - friction_b3*q3dot - x105*x118 - x107*x109*x126 - x110*x21 - x111 + x117 - x18*x21 - x40 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x37)
   )))*1.0/(-x107*x109*x109 + x13 - x15*x105*x105);
   const double x128 = -x107*x109*x127 + x107*x126;
   dx[1] = x103*x15 - x105*x127*x15 - x108*x128;
   dx[2] = q2dot;
   dx[3] = x128;
   dx[4] = q3dot;
   dx[5] = x127;
   const double x129 = x83 + x89 - x92;
   const double x130 = x129 + x87 + x88;
   const double x131 = q1dot*x85;
   const double x132 = x131*x53;
   const double x133 = x131*x56;
   const double x134 = q1dot*x81;
   const double x135 = -q2dot*x82 + x113;
   const double x136 = x134 + x135;
   dx[6] = -q1dot*x130 + q2dot*(x132 + x133 - x134 + x83) + q3dot*x136 - x100 - x102;
   dx[7] = q1dot*(x130 - x132 - x133 + x134) - q3dot*x135 + x124 + x125 - x90 + x99;
   dx[8] = q1dot*(-x129 - x136) + q2dot*(x135 + x83) + x116 + x117 + x123;
   if (out) {
      out[0] = x101;
      out[1] = x125;
      out[2] = x117;
      out[3] = dist_on*x46;
      out[4] = dist_on*x121;
      out[5] = dist_on*x112;
      const double x137 = ctrl_m3*ctrl_m3;
      const double x138 = x137*x60;
      const double x139 = ctrl_l1*x64;
      const double x140 = ctrl_d3*x137;
      const double x141 = x137*x69;
      const double x142 = ctrl_l2*x141;
      const double x143 = x142*x52;
      const double x144 = x142*x8;
      const double x145 = ctrl_l1*sin_q3*x144;
      const double x146 = ctrl_I3*x54 + ctrl_I3*x57 + x143 + x145 + x54*x70;
      const double x147 = -ctrl_I2*x61 - ctrl_l1*x53*x6*x66 - x138*x139 - x139*x140*x6 + x146 - x61*x63;
      const double x148 = ctrl_I2*ctrl_I3;
      const double x149 = ctrl_I1*ctrl_I2;
      const double x150 = ctrl_I1*ctrl_I3;
      const double x151 = ctrl_I1*x70;
      const double x152 = ctrl_I2*x70;
      const double x153 = ctrl_I3*x63;
      const double x154 = ctrl_I3*x65;
      const double x155 = x141*x64;
      const double x156 = ctrl_I1*x155;
      const double x157 = x141*x49;
      const double x158 = ctrl_I2*x157;
      const double x159 = x49*x62*(ctrl_m2*ctrl_m2);
      const double x160 = ctrl_I3*x159;
      const double x161 = x49*x64;
      const double x162 = x137*x161;
      const double x163 = ctrl_I3*x162;
      const double x164 = x161*x69*(ctrl_m3*ctrl_m3*ctrl_m3);
      const double x165 = x63*x70;
      const double x166 = ctrl_I3*x50;
      const double x167 = cos_q2*cos_q2;
      const double x168 = x167*x56;
      const double x169 = sin_q3*sin_q3;
      const double x170 = ctrl_d2*x50;
      const double x171 = 2*x170;
      const double x172 = x159*x167;
      const double x173 = x155*x169;
      const double x174 = x8*x8;
      const double x175 = x157*x174;
      const double x176 = 1.0/(ctrl_I1*x148 - 2*ctrl_d2*x166*x168 - x142*x167*x171 - x144*x171*x6 + x148*x48 + x148*x50 + x148*x51 + x149*x70 + x150*x63 + x150*x65 + x151*x63 + x152*x48 + x152*x50 + x153*x48 + x153*x51 + x154*x48 + x154*x50 + x155*x48 + x155*x50 - x156*x169 + x156 + x157*x63 - x158*x174 + x158 + x159*x70 - x160*x167 + x160 - x163*x167 + x163 - x164*x167 - x164*x169 - x164*x174 - 2*x164*x6*x8 + x164 + x165*x48 - x172*x70 - x173*x48 - x173*x50 - x175*x63);
      const double x177 = x116*x176;
      const double x178 = x148 + x152 + x153 + x154 + x155 + x165 - x173;
      const double x179 = x146 + x178;
      const double x180 = x124*x176;
      const double x181 = x176*x93;
      out[6] = x147*x177 + x178*x181 + x179*x180;
      const double x182 = ctrl_I3*x48 + ctrl_I3*x51 + x150 + x151 + x157 + x166 - x175 + x48*x70 + x50*x70;
      const double x183 = ctrl_l2*x49;
      const double x184 = sin_q3*x140*x183;
      const double x185 = cos_q2*x138*x183;
      const double x186 = cos_q2*ctrl_m3*x170*x60;
      const double x187 = -ctrl_I1*x67 + x147 + x182 - x184 - x185 - x186 - x48*x67 - x50*x67;
      out[7] = x177*x187 + x179*x181 + x180*(ctrl_I3*x55 + ctrl_I3*x58 + 2*x143 + 2*x145 + x178 + x182 + x55*x70);
      out[8] = x147*x181 + x177*(ctrl_I1*x63 + ctrl_I1*x65 - ctrl_I1*x68 + ctrl_I2*x48 + ctrl_I2*x50 + ctrl_I2*x51 + x149 + x159 - x162*x167 + x162 - x168*x171 - x172 + x182 - 2*x184 - 2*x185 - 2*x186 + x48*x63 + x48*x65 - x48*x68 + x50*x65 - x50*x68 + x51*x63) + x180*x187;
      out[9] = x93;
      out[10] = x124;
      out[11] = x116;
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
EXO_HOT void exo3_hgo_do_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo3_params *p = (const exo3_params *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0];
   const double x0 = plant_l1*plant_l1;
   const double plant_d2 = p->plant.d[1];
   const double x1 = plant_d2*plant_m2;
   const double cos_q2 = trig[3];
   const double x2 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double plant_l2 = p->plant.l[1];
   const double x4 = plant_l2*plant_m3;
   const double x5 = x2*x4;
   const double cos_q3 = trig[5], sin_q2 = trig[2], sin_q3 = trig[4];
   const double x6 = cos_q2*sin_q3 - cos_q3*sin_q2;
   const double plant_d3 = p->plant.d[2];
   const double x7 = plant_d3*plant_l1*plant_m3;
   const double x8 = -x6*x7;
   const double plant_I2 = p->plant.I[1];
   const double x9 = plant_d3*x4;
   const double x10 = sin_q3*x9;
   const double plant_I3 = p->plant.I[2];
   const double x11 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x12 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x10 + x11;
   const double x13 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x12 + 2*x3 + 2*x5 + 2*x8);
   const double plant_g = p->plant.g;
   const double sin_q1 = trig[0], cos_q1 = trig[1];
   const double x14 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x15 = plant_d3*(cos_q1*x14 - sin_q1*x6);
   const double x16 = plant_g*plant_m3;
   const double x17 = x15*x16;
   const double x18 = -x17;
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0], k21 = p->k[1][0], k31 = p->k[2][0];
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
   const double x19 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x20 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x21 = plant_d3*(cos_q1*x6 + sin_q1*x14);
   const double k12 = p->k[0][1], k22 = p->k[1][1], k32 = p->k[2][1];
   const double x22 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x23 = plant_l1*sin_q1;
   const double x24 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x25 = plant_l2*x24;
   const double x26 = x15 + x25;
   const double x27 = dist_on*(tau_load1 + x19*(cos_q1*plant_l1 + x20 - x21) + x22*(x23 + x26));
   const double x28 = plant_g*x23;
   const double x29 = plant_g*x1*x24;
   const double x30 = x16*x25;
   const double q3dot = state[5];
   const double x31 = q3dot*q3dot;
   const double x32 = cos_q3*x9;
   const double x33 = x31*x32;
   const double q2dot = state[3];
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
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d3 = p->ctrl.d[2];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1], ctrl_m3 = p->ctrl.m[2];
   const double cos_qhat1 = trig[7], sin_qhat1 = trig[6], cos_qhat2 = trig[9], cos_qhat3 = trig[11];
   const double sin_qhat2 = trig[8], sin_qhat3 = trig[10];
   const double ctrl_g = p->ctrl.g;
   const double x45 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double x46 = cos_qhat2*sin_qhat3;
   const double x47 = -cos_qhat3*sin_qhat2 + x46;
   const double x48 = ctrl_d3*ctrl_g*ctrl_m3*(cos_qhat1*x45 - sin_qhat1*x47);
   const double x49 = ctrl_g*sin_qhat1;
   const double x50 = ctrl_l1*ctrl_m3;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x51 = ctrl_d2*ctrl_m2;
   const double x52 = ctrl_g*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x53 = x51*x52;
   const double ctrl_l2 = p->ctrl.l[1];
   const double x54 = ctrl_l2*ctrl_m3;
   const double x55 = x52*x54;
   const double alpha1 = p->alpha[0];
   const double what1 = state[7], what2 = state[9], what3 = state[11], xi1 = state[12];
   const double x56 = -x47;
   const double x57 = ctrl_d3*x56;
   const double x58 = x50*x57;
   const double x59 = ctrl_d3*x54;
   const double x60 = sin_qhat3*x59;
   const double ctrl_I3 = p->ctrl.I[2];
   const double x61 = ctrl_d3*ctrl_d3;
   const double x62 = ctrl_m3*x61;
   const double x63 = ctrl_I3 + x62;
   const double x64 = -x60 + x63;
   const double x65 = x58 + x64;
   const double x66 = cos_qhat2*ctrl_l1;
   const double x67 = x51*x66;
   const double x68 = x54*x66;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x69 = ctrl_d2*ctrl_d2;
   const double x70 = ctrl_m2*x69;
   const double x71 = ctrl_l2*ctrl_l2;
   const double x72 = ctrl_m3*x71;
   const double x73 = 2*x60;
   const double x74 = ctrl_I2 + x63 + x70 + x72 - x73;
   const double x75 = -x58 - x67 - x68 - x74;
   const double ctrl_I1 = p->ctrl.I[0];
   const double x76 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x77 = ctrl_l1*ctrl_l1;
   const double x78 = ctrl_m2*x77;
   const double x79 = ctrl_m3*x77;
   const double x80 = 2*x67;
   const double x81 = 2*x68;
   const double x82 = ctrl_I1 + 2*x58 + x74 + x76 + x78 + x79 + x80 + x81;
   const double x83 = alpha1*(what1*x82 + what2*x75 + what3*x65 - xi1);
   const double kd1 = p->kd[0];
   const double kp1 = p->kp[0];
   const double q1d = ref[0], q1d_ddot = ref[6], q1d_dot = ref[3];
   const double x84 = -what1;
   const double qhat1 = state[6];
   const double x85 = -qhat1;
   const double x86 = -kd1*(-q1d_dot - x84) - kp1*(-q1d - x85) + q1d_ddot;
   const double kd2 = p->kd[1];
   const double kp2 = p->kp[1];
   const double q2d = ref[1], q2d_ddot = ref[7], q2d_dot = ref[4];
   const double x87 = -what2;
   const double qhat2 = state[8];
   const double x88 = -qhat2;
   const double x89 = -kd2*(-q2d_dot - x87) - kp2*(-q2d - x88) + q2d_ddot;
   const double kd3 = p->kd[2];
   const double kp3 = p->kp[2];
   const double q3d = ref[2], q3d_ddot = ref[8], q3d_dot = ref[5];
   const double x90 = -what3;
   const double qhat3 = state[10];
   const double x91 = -qhat3;
   const double x92 = -kd3*(-q3d_dot - x90) - kp3*(-q3d - x91) + q3d_ddot;
   const double x93 = x65*x92 + x75*x89 + x82*x86;
   const double x94 = -x83 + x93;
   const double x95 = what2*what2;
   const double x96 = ctrl_l1*sin_qhat2;
   const double x97 = x95*x96;
   const double x98 = what3*what3;
   const double x99 = cos_qhat3*x59;
   const double x100 = x98*x99;
   const double x101 = ctrl_d3*x45*x50;
   const double x103 = 2*what1;
   const double x102 = what3*x99;
   const double x104 = x102*x103;
   const double x105 = what2*x96;
   const double x106 = x105*x51;
   const double x107 = x105*x54;
   const double x108 = what3*x101;
   const double x109 = 2*what2;
   const double x110 = x102*x109;
   const double x111 = what2*x101;
   const double x112 = 2*what3*x111 - x100 - x101*x95 - x101*x98 - x103*x106 - x103*x107 - x103*x108 + x103*x111 - x104 + x110 + x51*x97 + x54*x97;
   const double x113 = ctrl_d1*ctrl_m1*x49 + ctrl_l1*ctrl_m2*x49 + x112 + x48 + x49*x50 + x53 + x55 + x94;
   const double x114 = -plant_d1*plant_g*plant_m1*sin_q1 - plant_m2*x28 - plant_m3*x28 - x1*x37 + x1*x44 + x113 + x18 + x27 - x29 - x30 + x31*x35 + x33 + x34*x35 - x35*x39 - x35*x41 + x35*x42 - x37*x4 + x4*x44 - x40 + x43;
   const double x115 = -x10 + x11;
   const double x116 = x115 + x8;
   const double x117 = -x12 - x3 - x5 - x8;
   const double x119 = x117*x13;
   const double x118 = 1.0/(x12 - x13*x117*x117);
   const double x120 = -x115 - x116*x119;
   const double tau_load3 = p->tau_load[2];
   const double x121 = dist_on*(tau_load3 + x15*x22 - x19*x21);
   const double x123 = x114*x13;
   const double x124 = q1dot*q1dot;
   const double x125 = x124*x35;
   const double tau_load2 = p->tau_load[1];
   const double x122 = dist_on*(tau_load2 + x19*(-x20 + x21) - x22*x26);
   const double x126 = x124*x36;
   const double alpha2 = p->alpha[1];
   const double xi2 = state[13];
   const double x127 = -x64;
   const double x128 = alpha2*(what1*x75 + what2*x74 + what3*x127 - xi2);
   const double x129 = x127*x92 + x74*x89 + x75*x86;
   const double x130 = -x128 + x129;
   const double x131 = what1*what1;
   const double x132 = x131*x96;
   const double x133 = x101*x131;
   const double x134 = x100 + x104 + x132*x51 + x132*x54 - x133;
   const double x135 = -x110 + x130 + x134 - x48 - x53 - x55;
   const double x136 = -x1*x126 - x117*x123 + x122 + x125 - x126*x4 + x135 + x17 + x29 + x30 - x33 + x40 - x43;
   const double alpha3 = p->alpha[2];
   const double xi3 = state[14];
   const double x137 = alpha3*(what1*x65 + what2*x127 + what3*x63 - xi3);
   const double x138 = x127*x89 + x63*x92 + x65*x86;
   const double x139 = -x137 + x138;
   const double x140 = what1*x99;
   const double x141 = -x109*x140 + x131*x99 + x133 + x95*x99;
   const double x142 = x139 + x141 + x48;
   const double x143 = (-x116*x123 - x118*x120*x136 + x121 - x124*x32 - x125 + x142 + x18 - x32*x34 + x32*x41)*1.0/(x11 - x118*x120*x120 - x13*x116*x116);
   const double x144 = -x118*x120*x143 + x118*x136;
   dx[1] = x114*x13 - x116*x13*x143 - x119*x144;
   dx[2] = q2dot;
   dx[3] = x144;
   dx[4] = q3dot;
   dx[5] = x143;
   const double theta1 = p->theta[0];
   const double q1 = state[0];
   const double x145 = -q1 - x85;
   dx[6] = -2*theta1*x145 - x84;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   const double x148 = x127*x127;
   const double x146 = x65*x65;
   const double x147 = x75*x75;
   const double x149 = 1.0/(2*x127*x65*x75 - x146*x74 - x147*x63 - x148*x82 + x63*x74*x82);
   const double x150 = x127*x75 - x65*x74;
   const double x151 = x127*x65 - x63*x75;
   const double x152 = ctrl_m3*ctrl_m3;
   const double x153 = x152*x57;
   const double x154 = ctrl_l1*x71;
   const double x155 = ctrl_d3*x152;
   const double x156 = x152*x61;
   const double x157 = ctrl_l2*x156;
   const double x158 = x157*x66;
   const double x159 = x157*x56;
   const double x160 = ctrl_l1*sin_qhat3*x159;
   const double x161 = ctrl_I3*x67 + ctrl_I3*x68 + x158 + x160 + x62*x67;
   const double x162 = -ctrl_I2*x58 - ctrl_l1*x46*x51*x59 - x153*x154 - x154*x155*x46 + x161 - x58*x70;
   const double x163 = ctrl_I2*ctrl_I3;
   const double x164 = ctrl_I1*ctrl_I2;
   const double x165 = ctrl_I1*ctrl_I3;
   const double x166 = ctrl_I1*x62;
   const double x167 = ctrl_I2*x62;
   const double x168 = ctrl_I3*x70;
   const double x169 = ctrl_I3*x72;
   const double x170 = x156*x71;
   const double x171 = ctrl_I1*x170;
   const double x172 = x156*x77;
   const double x173 = ctrl_I2*x172;
   const double x174 = x69*x77*(ctrl_m2*ctrl_m2);
   const double x175 = ctrl_I3*x174;
   const double x176 = x71*x77;
   const double x177 = x152*x176;
   const double x178 = ctrl_I3*x177;
   const double x179 = x176*x61*(ctrl_m3*ctrl_m3*ctrl_m3);
   const double x180 = x62*x70;
   const double x181 = ctrl_I3*x78;
   const double x182 = cos_qhat2*cos_qhat2;
   const double x183 = x182*x54;
   const double x184 = sin_qhat3*sin_qhat3;
   const double x185 = ctrl_d2*x78;
   const double x186 = 2*x185;
   const double x187 = x174*x182;
   const double x188 = x170*x184;
   const double x189 = x56*x56;
   const double x190 = x172*x189;
   const double x191 = 1.0/(ctrl_I1*x163 - 2*ctrl_d2*x181*x183 - x157*x182*x186 - x159*x186*x46 + x163*x76 + x163*x78 + x163*x79 + x164*x62 + x165*x70 + x165*x72 + x166*x70 + x167*x76 + x167*x78 + x168*x76 + x168*x79 + x169*x76 + x169*x78 + x170*x76 + x170*x78 - x171*x184 + x171 + x172*x70 - x173*x189 + x173 + x174*x62 - x175*x182 + x175 - x178*x182 + x178 - x179*x182 - x179*x184 - x179*x189 - 2*x179*x46*x56 + x179 + x180*x76 - x187*x62 - x188*x76 - x188*x78 - x190*x70);
   const double x192 = x137*x191;
   const double x193 = x163 + x167 + x168 + x169 + x170 + x180 - x188;
   const double x194 = x161 + x193;
   const double x195 = x128*x191;
   const double x196 = x191*x83;
   const double x197 = x162*x192 + x193*x196 + x194*x195;
   dx[7] = hgo_uses_tauhat*x197 - x145*theta1*theta1 + x149*(x130*x151 + x139*x150 + x94*(-x148 + x63*x74));
   const double theta2 = p->theta[1];
   const double q2 = state[2];
   const double x198 = -q2 - x88;
   dx[8] = -2*theta2*x198 - x87;
   const double x199 = -x127*x82 + x65*x75;
   const double x200 = ctrl_I3*x76 + ctrl_I3*x79 + x165 + x166 + x172 + x181 - x190 + x62*x76 + x62*x78;
   const double x201 = ctrl_l2*x77;
   const double x202 = sin_qhat3*x155*x201;
   const double x203 = cos_qhat2*x153*x201;
   const double x204 = cos_qhat2*ctrl_m3*x185*x57;
   const double x205 = -ctrl_I1*x60 + x162 + x200 - x202 - x203 - x204 - x60*x76 - x60*x78;
   const double x206 = x192*x205 + x194*x196 + x195*(ctrl_I3*x80 + ctrl_I3*x81 + 2*x158 + 2*x160 + x193 + x200 + x62*x80);
   dx[9] = hgo_uses_tauhat*x206 + x149*(x130*(-x146 + x63*x82) + x139*x199 + x151*x94) - x198*theta2*theta2;
   const double theta3 = p->theta[2];
   const double q3 = state[4];
   const double x207 = -q3 - x91;
   dx[10] = -2*theta3*x207 - x90;
   const double x208 = x162*x196 + x192*(ctrl_I1*x70 + ctrl_I1*x72 - ctrl_I1*x73 + ctrl_I2*x76 + ctrl_I2*x78 + ctrl_I2*x79 + x164 + x174 - x177*x182 + x177 - x183*x186 - x187 + x200 - 2*x202 - 2*x203 - 2*x204 + x70*x76 + x70*x79 + x72*x76 + x72*x78 - x73*x76 - x73*x78) + x195*x205;
   dx[11] = hgo_uses_tauhat*x208 + x149*(x130*x199 + x139*(-x147 + x74*x82) + x150*x94) - x207*theta3*theta3;
   const double x209 = x102 + x108 - x111;
   const double x210 = x106 + x107 + x209;
   const double x211 = what1*x96;
   const double x212 = x211*x51;
   const double x213 = x211*x54;
   const double x214 = what1*x101;
   const double x215 = -what2*x99 + x140;
   const double x216 = x214 + x215;
   dx[12] = -what1*x210 + what2*(x102 + x212 + x213 - x214) + what3*x216 + x112 + x93;
   dx[13] = what1*(x210 - x212 - x213 + x214) - 3*what2*x102 - what3*x215 + x129 + x134;
   dx[14] = what1*(-x209 - x216) + what2*(x102 + x215) + x138 + x141;
   if (out) {
      out[0] = x113;
      out[1] = x135;
      out[2] = x142;
      out[3] = x27;
      out[4] = x122;
      out[5] = x121;
      out[6] = x197;
      out[7] = x206;
      out[8] = x208;
      out[9] = x83;
      out[10] = x128;
      out[11] = x137;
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
EXO_HOT void exo3_hgo_do_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo3_params *p = (const exo3_params *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0];
   const double x0 = plant_l1*plant_l1;
   const double plant_d2 = p->plant.d[1];
   const double x1 = plant_d2*plant_m2;
   const double cos_q2 = trig[3];
   const double x2 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double plant_l2 = p->plant.l[1];
   const double x4 = plant_l2*plant_m3;
   const double x5 = x2*x4;
   const double cos_q3 = trig[5], sin_q2 = trig[2], sin_q3 = trig[4];
   const double x6 = cos_q2*sin_q3 - cos_q3*sin_q2;
   const double plant_d3 = p->plant.d[2];
   const double x7 = plant_d3*plant_l1*plant_m3;
   const double x8 = -x6*x7;
   const double plant_I2 = p->plant.I[1];
   const double x9 = plant_d3*x4;
   const double x10 = sin_q3*x9;
   const double plant_I3 = p->plant.I[2];
   const double x11 = plant_I3 + plant_m3*(plant_d3*plant_d3);
   const double x12 = plant_I2 + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x10 + x11;
   const double x13 = 1.0/(plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x12 + 2*x3 + 2*x5 + 2*x8);
   const double friction_b1 = p->friction_b[0];
   const double friction_fc1 = p->friction_fc[0];
   const double plant_g = p->plant.g;
   const double q2dot = state[3], q3dot = state[5];
   const double sin_q1 = trig[0];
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
   const double cos_q1 = trig[1];
   const double x26 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x27 = plant_g*x1*x26;
   const double x28 = plant_l2*x26;
   const double x29 = plant_g*plant_m3;
   const double x30 = x28*x29;
   const double x31 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x32 = x31*x7;
   const double friction_eps = p->friction_eps;
   const double x33 = 1.0/friction_eps;
   const double x34 = plant_d3*(cos_q1*x31 - sin_q1*x6);
   const double x35 = x29*x34;
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0], k21 = p->k[1][0], k31 = p->k[2][0];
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
   const double x36 = k11*q1_del1 + k21*q2_del1 + k31*q3_del1;
   const double x37 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x38 = plant_d3*(cos_q1*x6 + sin_q1*x31);
   const double k12 = p->k[0][1], k22 = p->k[1][1], k32 = p->k[2][1];
   const double x39 = k12*q1_del2 + k22*q2_del2 + k32*q3_del2;
   const double x40 = x28 + x34;
   const double x41 = tau_load1 + x36*(cos_q1*plant_l1 + x37 - x38) + x39*(x14 + x40);
   const double tau_max1 = p->tau_max[0];
   const double cos_qhat1 = trig[7], sin_qhat1 = trig[6], cos_qhat2 = trig[9], cos_qhat3 = trig[11];
   const double sin_qhat2 = trig[8], sin_qhat3 = trig[10];
   const double ctrl_d3 = p->ctrl.d[2];
   const double ctrl_g = p->ctrl.g;
   const double ctrl_m3 = p->ctrl.m[2];
   const double x42 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double x43 = cos_qhat2*sin_qhat3;
   const double x44 = -cos_qhat3*sin_qhat2 + x43;
   const double x45 = ctrl_d3*ctrl_g*ctrl_m3*(cos_qhat1*x42 - sin_qhat1*x44);
   const double ctrl_d2 = p->ctrl.d[1];
   const double ctrl_m2 = p->ctrl.m[1];
   const double x46 = ctrl_d2*ctrl_m2;
   const double x47 = ctrl_g*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x48 = x46*x47;
   const double ctrl_l2 = p->ctrl.l[1];
   const double x49 = ctrl_l2*ctrl_m3;
   const double x50 = x47*x49;
   const double ctrl_l1 = p->ctrl.l[0];
   const double x51 = ctrl_l1*ctrl_m3;
   const double x52 = -x44;
   const double x53 = ctrl_d3*x52;
   const double x54 = x51*x53;
   const double x55 = ctrl_d3*x49;
   const double x56 = sin_qhat3*x55;
   const double ctrl_I3 = p->ctrl.I[2];
   const double x57 = ctrl_d3*ctrl_d3;
   const double x58 = ctrl_m3*x57;
   const double x59 = ctrl_I3 + x58;
   const double x60 = -x56 + x59;
   const double x61 = x54 + x60;
   const double x62 = cos_qhat2*ctrl_l1;
   const double x63 = x46*x62;
   const double x64 = x49*x62;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x65 = ctrl_d2*ctrl_d2;
   const double x66 = ctrl_m2*x65;
   const double x67 = ctrl_l2*ctrl_l2;
   const double x68 = ctrl_m3*x67;
   const double x69 = 2*x56;
   const double x70 = ctrl_I2 + x59 + x66 + x68 - x69;
   const double x71 = -x54 - x63 - x64 - x70;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0];
   const double x72 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x73 = ctrl_l1*ctrl_l1;
   const double x74 = ctrl_m2*x73;
   const double x75 = ctrl_m3*x73;
   const double x76 = 2*x63;
   const double x77 = 2*x64;
   const double x78 = ctrl_I1 + 2*x54 + x70 + x72 + x74 + x75 + x76 + x77;
   const double alpha1 = p->alpha[0];
   const double what1 = state[7], what2 = state[9], what3 = state[11], xi1 = state[12];
   const double x79 = alpha1*(what1*x78 + what2*x71 + what3*x61 - xi1);
   const double x80 = -x79;
   const double x81 = ctrl_g*sin_qhat1;
   const double x82 = ctrl_d1*ctrl_m1*x81;
   const double x83 = ctrl_l1*ctrl_m2*x81;
   const double x84 = x51*x81;
   const double kd1 = p->kd[0];
   const double kp1 = p->kp[0];
   const double q1d = ref[0], q1d_ddot = ref[6], q1d_dot = ref[3];
   const double x85 = -what1;
   const double qhat1 = state[6];
   const double x86 = -qhat1;
   const double x87 = -kd1*(-q1d_dot - x85) - kp1*(-q1d - x86) + q1d_ddot;
   const double kd2 = p->kd[1];
   const double kp2 = p->kp[1];
   const double q2d = ref[1], q2d_ddot = ref[7], q2d_dot = ref[4];
   const double x88 = -what2;
   const double qhat2 = state[8];
   const double x89 = -qhat2;
   const double x90 = -kd2*(-q2d_dot - x88) - kp2*(-q2d - x89) + q2d_ddot;
   const double kd3 = p->kd[2];
   const double kp3 = p->kp[2];
   const double q3d = ref[2], q3d_ddot = ref[8], q3d_dot = ref[5];
   const double x91 = -what3;
   const double qhat3 = state[10];
   const double x92 = -qhat3;
   const double x93 = -kd3*(-q3d_dot - x91) - kp3*(-q3d - x92) + q3d_ddot;
   const double x94 = what2*what2;
   const double x95 = ctrl_l1*sin_qhat2;
   const double x96 = x94*x95;
   const double x97 = ctrl_d3*x42*x51;
   const double x98 = what3*what3;
   const double x99 = what2*x95;
   const double x100 = x46*x99;
   const double x101 = 2*what1;
   const double x102 = x49*x99;
   const double x103 = what3*x97;
   const double x104 = what2*x97;
   const double x105 = cos_qhat3*x55;
   const double x106 = x105*x98;
   const double x107 = what3*x105;
   const double x108 = x101*x107;
   const double x109 = what2*x107;
   const double x110 = 2*x109;
   const double x111 = -x106 - x108 + x110;
   const double x112 = 2*what3*x104 - x100*x101 - x101*x102 - x101*x103 + x101*x104 + x111 + x46*x96 + x49*x96 - x94*x97 - x97*x98;
   const double x113 = fmin(fmax(x112 + x45 + x48 + x50 + x61*x93 + x71*x90 + x78*x87 + x80 + x82 + x83 + x84, -tau_max1), tau_max1);
   const double x114 = -x113;
   const double x115 = dist_on*x41 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + 2*plant_d3*plant_l1*plant_m3*q1dot*q3dot*x31 + plant_d3*plant_l1*plant_m3*x16*x31 + plant_d3*plant_l1*plant_m3*x24*x31 + 2*plant_l1*plant_l2*plant_m3*q1dot*q2dot*sin_q2 - plant_m2*x15 - plant_m3*x15 - q1dot*x21*x32 - x1*x18 - x114 - x18*x4 + x20 - x22*x32 - x23 + x25 - x27 - x30 - x35 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x33)
   ));
   const double x116 = -x10 + x11;
   const double x117 = x116 + x8;
   const double x118 = -x12 - x3 - x5 - x8;
   const double x120 = x118*x13;
   const double friction_b3 = p->friction_b[2];
   const double friction_fc3 = p->friction_fc[2];
   const double x119 = 1.0/(x12 - x13*x118*x118);
   const double x121 = -x116 - x117*x120;
   const double x122 = q1dot*q1dot;
   const double x123 = x122*x32;
   const double tau_load3 = p->tau_load[2];
   const double x124 = tau_load3 + x34*x39 - x36*x38;
   const double tau_max3 = p->tau_max[2];
   const double x125 = -x60;
   const double alpha3 = p->alpha[2];
   const double xi3 = state[14];
   const double x126 = alpha3*(what1*x61 + what2*x125 + what3*x59 - xi3);
   const double x127 = what1*what1;
   const double x128 = what1*x105;
   const double x129 = x127*x97;
   const double x130 = x129 + x45;
   const double x131 = -2*what2*x128 + x105*x127 + x105*x94 + x130;
   const double x132 = fmin(fmax(x125*x90 - x126 + x131 + x59*x93 + x61*x87, -tau_max3), tau_max3);
   const double x133 = -x132;
   const double x134 = x115*x13;
   const double friction_b2 = p->friction_b[1];
   const double friction_fc2 = p->friction_fc[1];
   const double x135 = x122*x17;
   const double tau_load2 = p->tau_load[1];
   const double x136 = tau_load2 + x36*(-x37 + x38) - x39*x40;
   const double tau_max2 = p->tau_max[1];
   const double x137 = x127*x95;
   const double x138 = x137*x46;
   const double x139 = x137*x49;
   const double x140 = -x45;
   const double alpha2 = p->alpha[1];
   const double xi2 = state[13];
   const double x141 = alpha2*(what1*x71 + what2*x70 + what3*x125 - xi2);
   const double x142 = fmin(fmax(x106 + x108 - x110 + x125*x93 - x129 + x138 + x139 + x140 - x141 - x48 - x50 + x70*x90 + x71*x87, -tau_max2), tau_max2);
   const double x143 = dist_on*x136 - friction_b2*q2dot - x1*x135 - x118*x134 + x123 - x135*x4 + x142 - x20 + x23 - x25 + x27 + x30 + x35 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x33)
   ));
   const double x144 = (2*cos_q3*plant_d3*plant_l2*plant_m3*q1dot*q2dot + dist_on*x124 - friction_b3*q3dot - x117*x134 - x119*x121*x143 - x122*x19 - x123 - x133 - x16*x19 - x35 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x33)
   )))*1.0/(x11 - x119*x121*x121 - x13*x117*x117);
   const double x145 = -x119*x121*x144 + x119*x143;
   dx[1] = x115*x13 - x117*x13*x144 - x120*x145;
   dx[2] = q2dot;
   dx[3] = x145;
   dx[4] = q3dot;
   dx[5] = x144;
   const double theta1 = p->theta[0];
   const double q1 = state[0];
   const double x146 = -q1 - x86;
   dx[6] = -2*theta1*x146 - x85;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   const double x147 = ctrl_m3*ctrl_m3;
   const double x148 = x147*x53;
   const double x149 = ctrl_l1*x67;
   const double x150 = ctrl_d3*x147;
   const double x151 = x147*x57;
   const double x152 = ctrl_l2*x151;
   const double x153 = x152*x62;
   const double x154 = x152*x52;
   const double x155 = ctrl_l1*sin_qhat3*x154;
   const double x156 = ctrl_I3*x63 + ctrl_I3*x64 + x153 + x155 + x58*x63;
   const double x157 = -ctrl_I2*x54 - ctrl_l1*x43*x46*x55 - x148*x149 - x149*x150*x43 + x156 - x54*x66;
   const double x158 = ctrl_I2*ctrl_I3;
   const double x159 = ctrl_I1*ctrl_I2;
   const double x160 = ctrl_I1*ctrl_I3;
   const double x161 = ctrl_I1*x58;
   const double x162 = ctrl_I2*x58;
   const double x163 = ctrl_I3*x66;
   const double x164 = ctrl_I3*x68;
   const double x165 = x151*x67;
   const double x166 = ctrl_I1*x165;
   const double x167 = x151*x73;
   const double x168 = ctrl_I2*x167;
   const double x169 = x65*x73*(ctrl_m2*ctrl_m2);
   const double x170 = ctrl_I3*x169;
   const double x171 = x67*x73;
   const double x172 = x147*x171;
   const double x173 = ctrl_I3*x172;
   const double x174 = x171*x57*(ctrl_m3*ctrl_m3*ctrl_m3);
   const double x175 = x58*x66;
   const double x176 = ctrl_I3*x74;
   const double x177 = cos_qhat2*cos_qhat2;
   const double x178 = x177*x49;
   const double x179 = sin_qhat3*sin_qhat3;
   const double x180 = ctrl_d2*x74;
   const double x181 = 2*x180;
   const double x182 = x169*x177;
   const double x183 = x165*x179;
   const double x184 = x52*x52;
   const double x185 = x167*x184;
   const double x186 = 1.0/(ctrl_I1*x158 - 2*ctrl_d2*x176*x178 - x152*x177*x181 - x154*x181*x43 + x158*x72 + x158*x74 + x158*x75 + x159*x58 + x160*x66 + x160*x68 + x161*x66 + x162*x72 + x162*x74 + x163*x72 + x163*x75 + x164*x72 + x164*x74 + x165*x72 + x165*x74 - x166*x179 + x166 + x167*x66 - x168*x184 + x168 + x169*x58 - x170*x177 + x170 - x173*x177 + x173 - x174*x177 - x174*x179 - x174*x184 - 2*x174*x43*x52 + x174 + x175*x72 - x182*x58 - x183*x72 - x183*x74 - x185*x66);
   const double x187 = x126*x186;
   const double x188 = x158 + x162 + x163 + x164 + x165 + x175 - x183;
   const double x189 = x156 + x188;
   const double x190 = x141*x186;
   const double x191 = x186*x79;
   const double x192 = x157*x187 + x188*x191 + x189*x190;
   const double x195 = x125*x125;
   const double x193 = x61*x61;
   const double x194 = x71*x71;
   const double x196 = 1.0/(2*x125*x61*x71 - x193*x70 - x194*x59 - x195*x78 + x59*x70*x78);
   const double x197 = x125*x71 - x61*x70;
   const double x198 = -x131 - x133;
   const double x199 = x125*x61 - x59*x71;
   const double x200 = x142 + x48 + x50;
   const double x201 = x111 + x130 - x138 - x139 + x200;
   const double x202 = x114 + x45 + x48 + x50 + x82 + x83 + x84;
   const double x203 = -x112 - x202;
   dx[7] = hgo_uses_tauhat*x192 - x146*theta1*theta1 + x196*(x197*x198 + x199*x201 + x203*(-x195 + x59*x70));
   const double theta2 = p->theta[1];
   const double q2 = state[2];
   const double x204 = -q2 - x89;
   dx[8] = -2*theta2*x204 - x88;
   const double x205 = -x125*x78 + x61*x71;
   const double x206 = ctrl_I3*x72 + ctrl_I3*x75 + x160 + x161 + x167 + x176 - x185 + x58*x72 + x58*x74;
   const double x207 = ctrl_l2*x73;
   const double x208 = sin_qhat3*x150*x207;
   const double x209 = cos_qhat2*x148*x207;
   const double x210 = cos_qhat2*ctrl_m3*x180*x53;
   const double x211 = -ctrl_I1*x56 + x157 + x206 - x208 - x209 - x210 - x56*x72 - x56*x74;
   const double x212 = x187*x211 + x189*x191 + x190*(ctrl_I3*x76 + ctrl_I3*x77 + 2*x153 + 2*x155 + x188 + x206 + x58*x76);
   dx[9] = hgo_uses_tauhat*x212 + x196*(x198*x205 + x199*x203 + x201*(-x193 + x59*x78)) - x204*theta2*theta2;
   const double theta3 = p->theta[2];
   const double q3 = state[4];
   const double x213 = -q3 - x92;
   dx[10] = -2*theta3*x213 - x91;
   const double x214 = x157*x191 + x187*(ctrl_I1*x66 + ctrl_I1*x68 - ctrl_I1*x69 + ctrl_I2*x72 + ctrl_I2*x74 + ctrl_I2*x75 + x159 + x169 - x172*x177 + x172 - x178*x181 - x182 + x206 - 2*x208 - 2*x209 - 2*x210 + x66*x72 + x66*x75 + x68*x72 + x68*x74 - x69*x72 - x69*x74) + x190*x211;
   dx[11] = hgo_uses_tauhat*x214 + x196*(x197*x203 + x198*(-x194 + x70*x78) + x201*x205) - x213*theta3*theta3;
   const double x215 = x103 - x104 + x107;
   const double x216 = x100 + x102 + x215;
   const double x217 = what1*x95;
   const double x218 = x217*x46;
   const double x219 = x217*x49;
   const double x220 = what1*x97;
   const double x221 = -what2*x105 + x128;
   const double x222 = x220 + x221;
   dx[12] = -what1*x216 + what2*(x107 + x218 + x219 - x220) + what3*x222 - x202 - x80;
   dx[13] = what1*(x216 - x218 - x219 + x220) - what3*x221 - x109 + x141 + x200 + x45;
   dx[14] = what1*(-x215 - x222) + what2*(x107 + x221) + x126 + x132 + x140;
   if (out) {
      out[0] = x113;
      out[1] = x142;
      out[2] = x132;
      out[3] = dist_on*x41;
      out[4] = dist_on*x136;
      out[5] = dist_on*x124;
      out[6] = x192;
      out[7] = x212;
      out[8] = x214;
      out[9] = x79;
      out[10] = x141;
      out[11] = x126;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}
