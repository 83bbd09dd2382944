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
   const double plant_d1 = p->plant.d[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_l1 = p->plant.l[0];
   const double x0 = plant_l1*plant_l1;
   const double plant_d2 = p->plant.d[1], q2 = in[1];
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
   const double x6 = plant_d3*sin_q3*x3;
   const double x7 = p->plant.I[2] + plant_m3*(plant_d3*plant_d3);
   const double x8 = p->plant.I[1] + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x6 + x7;
   out[0] = p->plant.I[0] + p->plant.m[0]*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + 2*x2 + 2*x4 + 2*x5 + x8;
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
   const double plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2], plant_l1 = p->plant.l[0];
   const double plant_l2 = p->plant.l[1], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2], qdot1 = in[1];
   const double qdot2 = in[3], qdot3 = in[5], q2 = in[2];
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
   const double plant_l1 = p->plant.l[0], plant_m2 = p->plant.m[1], q1 = in[0];
   const double sin_q1 = sin(q1);
   const double plant_g = p->plant.g;
   const double x0 = plant_g*sin_q1;
   const double x1 = plant_g*p->plant.m[2];
   const double q2 = in[1];
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double cos_q1_m_q2_p_q3 = cos(q1 - q2 + in[2]);
   const double x2 = cos_q1_m_q2_p_q3*p->plant.d[2]*x1;
   const double x3 = p->plant.d[1]*plant_g*plant_m2*sin_q1_m_q2 + p->plant.l[1]*sin_q1_m_q2*x1 + x2;
   out[0] = p->plant.d[0]*p->plant.m[0]*x0 + plant_l1*plant_m2*x0 + plant_l1*sin_q1*x1 + x3;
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
   const double plant_l1 = p->plant.l[0], q1 = in[0];
   const double cos_q1 = cos(q1);
   const double plant_l2 = p->plant.l[1], q2 = in[1];
   const double cos_q1_m_q2 = cos(q1 - q2);
   const double plant_d3 = p->plant.d[2], q3 = in[2];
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
   const double plant_d3 = p->plant.d[2], plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1], q1 = in[0];
   const double sin_q1 = sin(q1);
   const double q2 = in[1];
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double q3 = in[2];
   const double cos_q1_m_q2_p_q3 = cos(q1 - q2 + q3);
   out[0] = cos_q1_m_q2_p_q3*plant_d3 + plant_l1*sin_q1 + plant_l2*sin_q1_m_q2;
   const double cos_q1 = cos(q1);
   const double cos_q1_m_q2 = cos(q1 - q2);
   const double sin_q1_m_q2_p_q3 = sin(q1 - q2 + q3);
   out[1] = -cos_q1*plant_l1 - cos_q1_m_q2*plant_l2 + plant_d3*sin_q1_m_q2_p_q3 + plant_l1 + plant_l2 + p->plant.l[2];
}

/* forward dynamics qddot = M^-1 (tau - c - G), no interaction (eq. 1, 4)
 *   in[9]: q1, qdot1, q2, qdot2, q3, qdot3, tau1, tau2, tau3
 *   out[3]: q1ddot, q2ddot, q3ddot
 */
void exo3_lagrangian_qddot(const double * in, const void * params, double * out)
{
   const exo3_params *p = (const exo3_params *)params;
   const double plant_d1 = p->plant.d[0], plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_m3 = p->plant.m[2], plant_l1 = p->plant.l[0];
   const double x0 = plant_l1*plant_l1;
   const double q2 = in[2];
   const double cos_q2 = cos(q2);
   const double x1 = cos_q2*plant_l1;
   const double plant_d2 = p->plant.d[1];
   const double x2 = plant_d2*plant_m2;
   const double x3 = x1*x2;
   const double plant_l2 = p->plant.l[1];
   const double x4 = plant_l2*plant_m3;
   const double x5 = x1*x4;
   const double sin_q2 = sin(q2);
   const double q3 = in[4];
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double plant_d3 = p->plant.d[2];
   const double x6 = plant_d3*plant_m3;
   const double x7 = plant_l1*x6;
   const double x8 = sin_q2_m_q3*x7;
   const double x9 = plant_d3*x4;
   const double x10 = sin_q3*x9;
   const double x11 = p->plant.I[2] + plant_m3*(plant_d3*plant_d3);
   const double x12 = p->plant.I[1] + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - 2*x10 + x11;
   const double M1_1 = p->plant.I[0] + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x12 + 2*x3 + 2*x5 + 2*x8;
   const double M_iD1 = 1.0/M1_1;
   const double M1_2 = -x12 - x3 - x5 - x8;
   const double M_L2_1 = M1_2*M_iD1;
   const double x13 = -x10 + x11;
   const double M1_3 = x13 + x8;
   const double M_L3_1 = M1_3*M_iD1;
   const double qdot1 = in[1], qdot2 = in[3], qdot3 = in[5];
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_g = p->plant.g, q1 = in[0];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x14 = cos_q1_m_q2_p_q3*plant_g*x6;
   const double x15 = plant_g*sin_q1;
   const double x16 = plant_l1*x15;
   const double x17 = qdot2*qdot2;
   const double x18 = plant_l1*sin_q2;
   const double x19 = x17*x18;
   const double x20 = qdot3*qdot3;
   const double x21 = cos_q2_m_q3*x7;
   const double x22 = 2*qdot2;
   const double x23 = x21*x22;
   const double x24 = plant_g*sin_q1_m_q2;
   const double x25 = cos_q3*x9;
   const double x26 = qdot3*x25;
   const double x27 = -2*qdot1*x26 + x2*x24 - x20*x25 + x22*x26 + x24*x4;
   const double M_y0_1 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*qdot1*qdot3 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x17 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x20 - plant_d1*plant_m1*x15 + 2*plant_d2*plant_l1*plant_m2*qdot1*qdot2*sin_q2 + 2*plant_l1*plant_l2*plant_m3*qdot1*qdot2*sin_q2 - plant_m2*x16 - plant_m3*x16 - qdot1*x23 - qdot3*x23 + in[6] - x14 - x19*x2 - x19*x4 - x27;
   const double M2_3 = -x13;
   const double M_U3_2 = M2_3 - M_L3_1*M1_2;
   const double M_D2 = x12 - M_L2_1*M1_2;
   const double M_iD2 = 1.0/M_D2;
   const double M_L3_2 = M_U3_2*M_iD2;
   const double M_D3 = x11 - M_L3_1*M1_3 - M_L3_2*M_U3_2;
   const double M_iD3 = 1.0/M_D3;
   const double x28 = qdot1*qdot1;
   const double x30 = x14 + x21*x28;
   const double x29 = x18*x28;
   const double M_y0_2 = -M_L2_1*M_y0_1 + in[7] - x2*x29 + x27 - x29*x4 + x30;
   const double M_y0_3 = -M_L3_1*M_y0_1 - M_L3_2*M_y0_2 + 2*cos_q3*plant_d3*plant_l2*plant_m3*qdot1*qdot2 + in[8] - x17*x25 - x25*x28 - x30;
   const double M_x0_3 = M_iD3*M_y0_3;
   const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
   const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
   out[0] = M_x0_1;
   out[1] = M_x0_2;
   out[2] = M_x0_3;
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
   const double plant_d1 = p->plant.d[0], plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_m3 = p->plant.m[2], plant_l1 = p->plant.l[0];
   const double x0 = plant_l1*plant_l1;
   const double q2 = in[2];
   const double cos_q2 = cos(q2);
   const double x1 = cos_q2*plant_l1;
   const double plant_d2 = p->plant.d[1];
   const double x2 = plant_d2*plant_m2;
   const double x3 = x1*x2;
   const double plant_l2 = p->plant.l[1];
   const double x4 = plant_l2*plant_m3;
   const double x5 = x1*x4;
   const double sin_q2 = sin(q2);
   const double q3 = in[4];
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double plant_d3 = p->plant.d[2];
   const double x6 = plant_d3*plant_m3;
   const double x7 = plant_l1*x6;
   const double x8 = sin_q2_m_q3*x7;
   const double x9 = 2*x8;
   const double x10 = plant_d3*x4;
   const double x11 = sin_q3*x10;
   const double x12 = 2*x11;
   const double x13 = p->plant.I[2] + plant_m3*(plant_d3*plant_d3);
   const double x14 = p->plant.I[1] + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - x12 + x13;
   const double M1_1 = p->plant.I[0] + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x14 + 2*x3 + 2*x5 + x9;
   const double M_iD1 = 1.0/M1_1;
   const double M1_2 = -x14 - x3 - x5 - x8;
   const double M_L2_1 = M1_2*M_iD1;
   const double x15 = -x11 + x13;
   const double M1_3 = x15 + x8;
   const double M_L3_1 = M1_3*M_iD1;
   const double x19 = plant_d1*plant_m1;
   const double plant_g = p->plant.g, q1 = in[0];
   const double cos_q1 = cos(q1);
   const double x47 = cos_q1*plant_g;
   const double x48 = plant_l1*x47;
   const double sin_q1 = sin(q1);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x16 = plant_g*x6;
   const double x49 = sin_q1_m_q2_p_q3*x16;
   const double x50 = -x49;
   const double x51 = cos_q1_m_q2*plant_g;
   const double x52 = x2*x51;
   const double x53 = x4*x51;
   const double x54 = x50 + x52 + x53;
   const double M_y1_1 = -plant_m2*x48 - plant_m3*x48 - x19*x47 - x54;
   const double M2_3 = -x15;
   const double M_U3_2 = M2_3 - M_L3_1*M1_2;
   const double M_D2 = x14 - M_L2_1*M1_2;
   const double M_iD2 = 1.0/M_D2;
   const double M_L3_2 = M_U3_2*M_iD2;
   const double M_D3 = x13 - M_L3_1*M1_3 - M_L3_2*M_U3_2;
   const double M_iD3 = 1.0/M_D3;
   const double x55 = x49 - x52 - x53;
   const double M_y1_2 = -M_L2_1*M_y1_1 - x55;
   const double M_y1_3 = -M_L3_1*M_y1_1 - M_L3_2*M_y1_2 - x50;
   const double M_x1_3 = M_iD3*M_y1_3;
   const double M_x1_2 = -M_L3_2*M_x1_3 + M_iD2*M_y1_2;
   const double M_x1_1 = -M_L2_1*M_x1_2 - M_L3_1*M_x1_3 + M_iD1*M_y1_1;
   out[6] = M_x1_1;
   const double friction_b1 = p->friction_b[0], friction_fc1 = p->friction_fc[0];
   const double x38 = friction_fc1 == 0;
   const double x39 = 1.0/p->friction_eps;
   const double qdot1 = in[1];
   const double x40 = tanh(qdot1*x39);
   const double qdot3 = in[5];
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x28 = cos_q2_m_q3*x7;
   const double x29 = 2*x28;
   const double qdot2 = in[3];
   const double x30 = qdot2*x29;
   const double x56 = qdot3*x29 - x30;
   const double x31 = cos_q3*x10;
   const double x32 = 2*x31;
   const double x33 = qdot3*x32;
   const double x25 = plant_l1*sin_q2;
   const double x26 = x2*x25;
   const double x57 = 2*x26;
   const double x27 = x25*x4;
   const double x58 = 2*x27;
   const double x59 = qdot2*x57 + qdot2*x58 + x33;
   const double M_y2_1 = -friction_b1 + x56 + x59 - ((x38) ? (
      0
   )
   : (
      friction_fc1*x39*(1 - (x40*x40))
   ));
   const double x60 = qdot1*x29;
   const double x63 = qdot2*x32;
   const double x64 = qdot1*x32;
   const double x65 = -x63 + x64;
   const double x61 = qdot1*x57;
   const double x62 = qdot1*x58;
   const double M_y2_2 = -M_L2_1*M_y2_1 - x33 + x60 - x61 - x62;
   const double M_y2_3 = -M_L3_1*M_y2_1 - M_L3_2*M_y2_2 - x60 - x65;
   const double M_x2_3 = M_iD3*M_y2_3;
   const double M_x2_2 = -M_L3_2*M_x2_3 + M_iD2*M_y2_2;
   const double M_x2_1 = -M_L2_1*M_x2_2 - M_L3_1*M_x2_3 + M_iD1*M_y2_1;
   out[7] = M_x2_1;
   const double x24 = qdot2*qdot2;
   const double x66 = x26 + x27 - x28;
   const double x67 = x24*x8;
   const double x36 = qdot3*qdot3;
   const double x68 = x36*x8;
   const double x69 = qdot1*x9;
   const double x70 = qdot2*x69;
   const double x71 = qdot2*qdot3;
   const double x72 = x71*x9;
   const double x73 = qdot3*x69;
   const double friction_b3 = p->friction_b[2], friction_fc3 = p->friction_fc[2];
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x17 = cos_q1_m_q2_p_q3*x16;
   const double x41 = qdot1*qdot1;
   const double x42 = x28*x41;
   const double x45 = friction_fc3 == 0;
   const double x46 = tanh(qdot3*x39);
   const double x18 = plant_g*sin_q1;
   const double x20 = plant_g*sin_q1_m_q2;
   const double x21 = x2*x20;
   const double x22 = plant_l1*x18;
   const double x23 = x20*x4;
   const double x34 = qdot1*x33;
   const double x35 = qdot2*x33;
   const double x37 = x31*x36;
   const double M_y0_1 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*qdot1*qdot3 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x24 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x36 - friction_b1*qdot1 + 2*plant_d2*plant_l1*plant_m2*qdot1*qdot2*sin_q2 + 2*plant_l1*plant_l2*plant_m3*qdot1*qdot2*sin_q2 - plant_m2*x22 - plant_m3*x22 - qdot1*x30 - qdot3*x30 + in[6] - x17 - x18*x19 - x21 - x23 - x24*x26 - x24*x27 + x34 - x35 + x37 - ((x38) ? (
      0
   )
   : (
      friction_fc1*x40
   ));
   const double friction_b2 = p->friction_b[1], friction_fc2 = p->friction_fc[1];
   const double x43 = friction_fc2 == 0;
   const double x44 = tanh(qdot2*x39);
   const double M_y0_2 = -M_L2_1*M_y0_1 - friction_b2*qdot2 + in[7] + x17 + x21 + x23 - x26*x41 - x27*x41 - x34 + x35 - x37 + x42 - ((x43) ? (
      0
   )
   : (
      friction_fc2*x44
   ));
   const double M_y0_3 = -M_L3_1*M_y0_1 - M_L3_2*M_y0_2 + 2*cos_q3*plant_d3*plant_l2*plant_m3*qdot1*qdot2 - friction_b3*qdot3 + in[8] - x17 - x24*x31 - x31*x41 - x42 - ((x45) ? (
      0
   )
   : (
      friction_fc3*x46
   ));
   const double M_x0_3 = M_iD3*M_y0_3;
   const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
   const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
   const double M_y3_1 = -M_x0_1*(x29 - x57 - x58) - M_x0_2*x66 - M_x0_3*x28 + 2*cos_q2*plant_d2*plant_l1*plant_m2*qdot1*qdot2 + 2*cos_q2*plant_l1*plant_l2*plant_m3*qdot1*qdot2 - x24*x3 - x24*x5 - x55 - x67 - x68 + x70 + x72 - x73;
   const double x74 = x41*x8;
   const double x75 = x49 - x74;
   const double M_y3_2 = -M_L2_1*M_y3_1 - M_x0_1*x66 - x3*x41 - x41*x5 - x54 - x74;
   const double M_y3_3 = -M_L3_1*M_y3_1 - M_L3_2*M_y3_2 - M_x0_1*x28 - x75;
   const double M_x3_3 = M_iD3*M_y3_3;
   const double M_x3_2 = -M_L3_2*M_x3_3 + M_iD2*M_y3_2;
   const double M_x3_1 = -M_L2_1*M_x3_2 - M_L3_1*M_x3_3 + M_iD1*M_y3_1;
   out[8] = M_x3_1;
   const double x76 = x56 + x60;
   const double M_y4_1 = -x59 + x61 + x62 - x76;
   const double M_y4_2 = -M_L2_1*M_y4_1 - friction_b2 + x33 - ((x43) ? (
      0
   )
   : (
      friction_fc2*x39*(1 - (x44*x44))
   ));
   const double M_y4_3 = -M_L3_1*M_y4_1 - M_L3_2*M_y4_2 - x63 + x64;
   const double M_x4_3 = M_iD3*M_y4_3;
   const double M_x4_2 = -M_L3_2*M_x4_3 + M_iD2*M_y4_2;
   const double M_x4_1 = -M_L2_1*M_x4_2 - M_L3_1*M_x4_3 + M_iD1*M_y4_1;
   out[9] = M_x4_1;
   const double x77 = x11*x36;
   const double x78 = qdot1*qdot3*x12;
   const double x79 = x12*x71;
   const double x80 = x28 + x32;
   const double x81 = -x28 - x31;
   const double M_y5_1 = -M_x0_1*(-x29 - x32) - M_x0_2*x80 - M_x0_3*x81 - x50 + x67 + x68 - x70 - x72 + x73 - x77 - x78 + x79;
   const double M_y5_2 = -M_L2_1*M_y5_1 - M_x0_1*x80 + 2*M_x0_2*cos_q3*plant_d3*plant_l2*plant_m3 - M_x0_3*x31 - x75 + x77 + x78 - x79;
   const double M_y5_3 = -M_L3_1*M_y5_1 - M_L3_2*M_y5_2 - M_x0_1*x81 - M_x0_2*x31 + plant_d3*plant_l2*plant_m3*sin_q3*x24 + plant_d3*plant_l2*plant_m3*sin_q3*x41 - qdot1*qdot2*x12 - x50 - x74;
   const double M_x5_3 = M_iD3*M_y5_3;
   const double M_x5_2 = -M_L3_2*M_x5_3 + M_iD2*M_y5_2;
   const double M_x5_1 = -M_L2_1*M_x5_2 - M_L3_1*M_x5_3 + M_iD1*M_y5_1;
   out[10] = M_x5_1;
   const double x82 = x33 + x65;
   const double M_y6_1 = x76 + x82;
   const double M_y6_2 = -M_L2_1*M_y6_1 - x82;
   const double M_y6_3 = -M_L3_1*M_y6_1 - M_L3_2*M_y6_2 - friction_b3 - ((x45) ? (
      0
   )
   : (
      friction_fc3*x39*(1 - (x46*x46))
   ));
   const double M_x6_3 = M_iD3*M_y6_3;
   const double M_x6_2 = -M_L3_2*M_x6_3 + M_iD2*M_y6_2;
   const double M_x6_1 = -M_L2_1*M_x6_2 - M_L3_1*M_x6_3 + M_iD1*M_y6_1;
   out[11] = M_x6_1;
   out[12] = 0;
   out[13] = 0;
   out[14] = 0;
   out[15] = 1;
   out[16] = 0;
   out[17] = 0;
   out[18] = M_x1_2;
   out[19] = M_x2_2;
   out[20] = M_x3_2;
   out[21] = M_x4_2;
   out[22] = M_x5_2;
   out[23] = M_x6_2;
   out[24] = 0;
   out[25] = 0;
   out[26] = 0;
   out[27] = 0;
   out[28] = 0;
   out[29] = 1;
   out[30] = M_x1_3;
   out[31] = M_x2_3;
   out[32] = M_x3_3;
   out[33] = M_x4_3;
   out[34] = M_x5_3;
   out[35] = M_x6_3;
   out[36] = 0;
   out[37] = 0;
   out[38] = 0;
   const double M_y7_1 = 1;
   const double M_y7_2 = -M_L2_1*M_y7_1;
   const double M_y7_3 = -M_L3_1*M_y7_1 - M_L3_2*M_y7_2;
   const double M_x7_3 = M_iD3*M_y7_3;
   const double M_x7_2 = -M_L3_2*M_x7_3 + M_iD2*M_y7_2;
   const double M_x7_1 = -M_L2_1*M_x7_2 - M_L3_1*M_x7_3 + M_iD1*M_y7_1;
   out[39] = M_x7_1;
   const double M_y8_2 = 1;
   const double M_y8_3 = -M_L3_2*M_y8_2;
   const double M_x8_3 = M_iD3*M_y8_3;
   const double M_x8_2 = -M_L3_2*M_x8_3 + M_iD2*M_y8_2;
   const double M_x8_1 = -M_L2_1*M_x8_2 - M_L3_1*M_x8_3;
   out[40] = M_x8_1;
   const double M_y9_3 = 1;
   const double M_x9_3 = M_iD3*M_y9_3;
   const double M_x9_2 = -M_L3_2*M_x9_3;
   const double M_x9_1 = -M_L2_1*M_x9_2 - M_L3_1*M_x9_3;
   out[41] = M_x9_1;
   out[42] = 0;
   out[43] = 0;
   out[44] = 0;
   out[45] = M_x7_2;
   out[46] = M_x8_2;
   out[47] = M_x9_2;
   out[48] = 0;
   out[49] = 0;
   out[50] = 0;
   out[51] = M_x7_3;
   out[52] = M_x8_3;
   out[53] = M_x9_3;
}

/* d tau_d/dx, n x 2n row-major, of J^T F + tau_load, F with the Taylor delay (eq. 6-9); the loops scale it by dist_on
 *   in[6]: q1, qdot1, q2, qdot2, q3, qdot3
 *   out[18]: Dtau_d11, Dtau_d12, Dtau_d13, Dtau_d14, Dtau_d15, Dtau_d16, Dtau_d21, Dtau_d22, Dtau_d23, Dtau_d24, Dtau_d25, Dtau_d26, Dtau_d31, Dtau_d32, Dtau_d33, Dtau_d34, Dtau_d35, Dtau_d36
 */
void exo3_lagrangian_tau_d_jacobian(const double * in, const void * params, double * out)
{
   const exo3_params *p = (const exo3_params *)params;
   const double plant_l1 = p->plant.l[0], q1 = in[0];
   const double sin_q1 = sin(q1);
   const double plant_l2 = p->plant.l[1], q2 = in[2];
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double plant_d3 = p->plant.d[2], q3 = in[4];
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
   const double k22 = p->k[1][1], k32 = p->k[2][1], qdot1 = in[1], qdot2 = in[3], qdot3 = in[5], r12 = p->r[0][1];
   const double r22 = p->r[1][1], r32 = p->r[2][1];
   const double x8 = k12*(q1 - qdot1*r12) + k22*(q2 - qdot2*r22) + k32*(q3 - qdot3*r32);
   const double k21 = p->k[1][0], k31 = p->k[2][0], r11 = p->r[0][0], r21 = p->r[1][0], r31 = p->r[2][0];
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
   const double plant_l1 = p->plant.l[0], plant_d3 = p->plant.d[2], plant_m3 = p->plant.m[2];
   const double x0 = plant_d3*plant_m3;
   const double x1 = plant_l1*x0;
   const double x2 = cos_q2_m_q3*x1;
   const double x3 = plant_l1*sin_q2;
   const double plant_m2 = p->plant.m[1];
   const double x4 = p->plant.d[1]*plant_m2;
   const double x5 = x3*x4;
   const double x6 = p->plant.l[1]*plant_m3;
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
   const double plant_g = p->plant.g, q1 = in[0];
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
   out[9] = -p->plant.d[0]*p->plant.m[0]*x16 - plant_m2*x17 - plant_m3*x17 - x21;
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

/* exo3_passive_lagrangian's parameter-only values into c[35] (derive/constants.py); c NULL: the count */
int exo3_passive_lagrangian_constants(const void * params, double * c)
{
   if (!c) return 35;
   const exo3_params *p = (const exo3_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.d[2];
   c[3] = p->tau_load[0];
   c[4] = p->k[0][0];
   c[5] = p->k[0][1];
   c[6] = p->tau_load[1];
   c[7] = p->k[1][0];
   c[8] = p->k[1][1];
   c[9] = p->tau_load[2];
   c[10] = p->k[2][0];
   c[11] = p->k[2][1];
   c[12] = p->plant.d[1]*p->plant.m[1];
   c[13] = p->plant.l[1]*p->plant.m[2];
   c[14] = p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[15] = p->plant.d[2]*c[13];
   c[16] = p->plant.I[2] + p->plant.m[2]*(p->plant.d[2]*p->plant.d[2]);
   c[17] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]) + p->plant.m[2]*(p->plant.l[1]*p->plant.l[1]) + c[16];
   c[18] = p->plant.g*p->plant.m[2];
   c[19] = p->plant.g*c[12];
   const double x0 = p->plant.l[0]*p->plant.l[0];
   c[20] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*x0 + p->plant.m[2]*x0;
   c[21] = c[16];
   c[22] = -c[12];
   c[23] = -c[13];
   c[24] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[25] = p->plant.l[0]*p->plant.l[1]*p->plant.m[2];
   c[26] = 2*p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[27] = p->plant.g*p->plant.m[1];
   c[28] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[29] = p->r[0][0];
   c[30] = p->r[0][1];
   c[31] = p->r[1][0];
   c[32] = p->r[1][1];
   c[33] = p->r[2][0];
   c[34] = p->r[2][1];
   return 35;
}

/* closed loop, the plant alone, tau = 0 (eq. 1)
 *   in[6]: q1, q1dot, q2, q2dot, q3, q3dot
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
EXO_HOT void exo3_passive_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double x2 = pc[12], plant_l1 = pc[0], cos_q2 = trig[3];
   const double x1 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double x4 = pc[13];
   const double x5 = x1*x4;
   const double sin_q3 = trig[4], x8 = pc[15];
   const double x9 = sin_q3*x8;
   const double x11 = pc[17] - 2*x9;
   const double x6 = pc[14], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double x7 = sin_q2_m_q3*x6;
   const double M1_1 = pc[20] + x11 + 2*x3 + 2*x5 + 2*x7;
   const double M_iD1 = 1.0/M1_1;
   const double M1_2 = -x11 - x3 - x5 - x7;
   const double M_L2_1 = M1_2*M_iD1;
   const double x12 = pc[16] - x9;
   const double M1_3 = x12 + x7;
   const double M_L3_1 = M1_3*M_iD1;
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x26 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[29] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[30] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[31] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[32] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[33] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[34] * state[5];
   const double x33 = pc[5]*q1_del2 + pc[8]*q2_del2 + pc[11]*q3_del2;
   const double x34 = pc[4]*q1_del1 + pc[7]*q2_del1 + pc[10]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x35 = plant_d3*sin_q1_m_q2_p_q3;
   const double x36 = cos_q1_m_q2*plant_l2 - x35;
   const double x30 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x28 = cos_q1_m_q2_p_q3*plant_d3;
   const double x32 = x28 + x30;
   const double x37 = pc[3] + x33*(x26 + x32) + x34*(cos_q1*plant_l1 + x36);
   const double par7 = pc[26], q2dot = state[3], q3dot = state[5];
   const double x13 = q2dot*q2dot;
   const double x15 = q3dot*q3dot;
   const double x16 = 2*q1dot;
   const double x17 = q3dot*x16;
   const double x18 = plant_l1*sin_q2;
   const double x19 = q2dot*x16;
   const double x20 = x18*x19;
   const double x21 = cos_q3*x8;
   const double x22 = -2*q2dot*q3dot*x21 + x15*x21 + x17*x21;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x14 = cos_q2_m_q3*x6;
   const double c_1 = cos_q2_m_q3*par7*q1dot*q2dot + cos_q2_m_q3*par7*q2dot*q3dot + pc[22]*x20 + pc[23]*x20 + pc[24]*sin_q2*x13 + pc[25]*sin_q2*x13 - x13*x14 - x14*x15 - x14*x17 - x22;
   const double x27 = pc[18];
   const double x29 = x27*x28;
   const double x31 = pc[19]*sin_q1_m_q2 + x27*x30 + x29;
   const double G_1 = pc[27]*x26 + pc[28]*sin_q1 + x26*x27 + x31;
   const double M_y0_1 = -G_1 - c_1 + dist_on*x37;
   const double M2_3 = -x12;
   const double M_U3_2 = M2_3 - M_L3_1*M1_2;
   const double M_D2 = x11 - M_L2_1*M1_2;
   const double M_iD2 = 1.0/M_D2;
   const double M_L3_2 = M_U3_2*M_iD2;
   const double M_D3 = pc[21] - M_L3_1*M1_3 - M_L3_2*M_U3_2;
   const double M_iD3 = 1.0/M_D3;
   const double x39 = pc[9] + x28*x33 - x34*x35;
   const double x23 = q1dot*q1dot;
   const double x25 = x14*x23;
   const double c_3 = x13*x21 - x19*x21 + x21*x23 + x25;
   const double x38 = pc[6] - x32*x33 - x34*x36;
   const double x24 = x18*x23;
   const double c_2 = x2*x24 + x22 + x24*x4 - x25;
   const double G_2 = -x31;
   const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 + dist_on*x38;
   const double M_y0_3 = -x29 - M_L3_1*M_y0_1 - M_L3_2*M_y0_2 - c_3 + dist_on*x39;
   const double M_x0_3 = M_iD3*M_y0_3;
   const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
   const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   dx[5] = M_x0_3;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = 0;
      out[3] = dist_on*x37;
      out[4] = dist_on*x38;
      out[5] = dist_on*x39;
      out[6] = 0;
      out[7] = 0;
      out[8] = 0;
      out[9] = 0;
      out[10] = 0;
      out[11] = 0;
      out[12] = ref[0];
      out[13] = ref[3];
      out[14] = ref[1];
      out[15] = ref[4];
      out[16] = ref[2];
      out[17] = ref[5];
   }
}

/* exo3_passive_lagrangian_x's parameter-only values into c[42] (derive/constants.py); c NULL: the count */
int exo3_passive_lagrangian_x_constants(const void * params, double * c)
{
   if (!c) return 42;
   const exo3_params *p = (const exo3_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.d[2];
   c[3] = p->tau_load[0];
   c[4] = p->friction_fc[0];
   c[5] = p->k[0][0];
   c[6] = p->k[0][1];
   c[7] = p->tau_load[1];
   c[8] = p->friction_fc[1];
   c[9] = p->k[1][0];
   c[10] = p->k[1][1];
   c[11] = p->tau_load[2];
   c[12] = p->friction_fc[2];
   c[13] = p->k[2][0];
   c[14] = p->k[2][1];
   c[15] = p->plant.d[1]*p->plant.m[1];
   c[16] = p->plant.l[1]*p->plant.m[2];
   c[17] = p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[18] = p->plant.d[2]*c[16];
   c[19] = p->plant.I[2] + p->plant.m[2]*(p->plant.d[2]*p->plant.d[2]);
   c[20] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]) + p->plant.m[2]*(p->plant.l[1]*p->plant.l[1]) + c[19];
   c[21] = p->plant.g*p->plant.m[2];
   c[22] = 1.0/p->friction_eps;
   c[23] = p->plant.g*c[15];
   const double x0 = p->plant.l[0]*p->plant.l[0];
   c[24] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*x0 + p->plant.m[2]*x0;
   c[25] = c[19];
   c[26] = -c[15];
   c[27] = -c[16];
   c[28] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[29] = p->plant.l[0]*p->plant.l[1]*p->plant.m[2];
   c[30] = 2*p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[31] = p->plant.g*p->plant.m[1];
   c[32] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[33] = -p->friction_b[0];
   c[34] = -p->friction_b[1];
   c[35] = -p->friction_b[2];
   c[36] = p->r[0][0];
   c[37] = p->r[0][1];
   c[38] = p->r[1][0];
   c[39] = p->r[1][1];
   c[40] = p->r[2][0];
   c[41] = p->r[2][1];
   return 42;
}

/* closed loop, with plant friction and actuator limit, the plant alone, tau = 0 (eq. 1)
 *   in[6]: q1, q1dot, q2, q2dot, q3, q3dot
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
EXO_HOT void exo3_passive_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double x2 = pc[15], plant_l1 = pc[0], cos_q2 = trig[3];
   const double x1 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double x4 = pc[16];
   const double x5 = x1*x4;
   const double sin_q3 = trig[4], x8 = pc[18];
   const double x9 = sin_q3*x8;
   const double x11 = pc[20] - 2*x9;
   const double x6 = pc[17], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double x7 = sin_q2_m_q3*x6;
   const double M1_1 = pc[24] + x11 + 2*x3 + 2*x5 + 2*x7;
   const double M_iD1 = 1.0/M1_1;
   const double M1_2 = -x11 - x3 - x5 - x7;
   const double M_L2_1 = M1_2*M_iD1;
   const double x12 = pc[19] - x9;
   const double M1_3 = x12 + x7;
   const double M_L3_1 = M1_3*M_iD1;
   const double friction_fc1 = pc[4], x32 = pc[22], cos_q1 = trig[1], sin_q1 = trig[0];
   const double x26 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[36] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[37] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[38] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[39] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[40] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[41] * state[5];
   const double x34 = pc[6]*q1_del2 + pc[10]*q2_del2 + pc[14]*q3_del2;
   const double x35 = pc[5]*q1_del1 + pc[9]*q2_del1 + pc[13]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x36 = plant_d3*sin_q1_m_q2_p_q3;
   const double x37 = cos_q1_m_q2*plant_l2 - x36;
   const double x30 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x28 = cos_q1_m_q2_p_q3*plant_d3;
   const double x33 = x28 + x30;
   const double x38 = pc[3] + x34*(x26 + x33) + x35*(cos_q1*plant_l1 + x37);
   const double par7 = pc[30], q2dot = state[3], q3dot = state[5];
   const double x13 = q2dot*q2dot;
   const double x15 = q3dot*q3dot;
   const double x16 = 2*q1dot;
   const double x17 = q3dot*x16;
   const double x18 = plant_l1*sin_q2;
   const double x19 = q2dot*x16;
   const double x20 = x18*x19;
   const double x21 = cos_q3*x8;
   const double x22 = -2*q2dot*q3dot*x21 + x15*x21 + x17*x21;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x14 = cos_q2_m_q3*x6;
   const double c_1 = cos_q2_m_q3*par7*q1dot*q2dot + cos_q2_m_q3*par7*q2dot*q3dot + pc[26]*x20 + pc[27]*x20 + pc[28]*sin_q2*x13 + pc[29]*sin_q2*x13 - x13*x14 - x14*x15 - x14*x17 - x22;
   const double x27 = pc[21];
   const double x29 = x27*x28;
   const double x31 = pc[23]*sin_q1_m_q2 + x27*x30 + x29;
   const double G_1 = pc[31]*x26 + pc[32]*sin_q1 + x26*x27 + x31;
   const double M_y0_1 = -G_1 - c_1 + dist_on*x38 + pc[33]*q1dot - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x32)
   ));
   const double M2_3 = -x12;
   const double M_U3_2 = M2_3 - M_L3_1*M1_2;
   const double M_D2 = x11 - M_L2_1*M1_2;
   const double M_iD2 = 1.0/M_D2;
   const double M_L3_2 = M_U3_2*M_iD2;
   const double M_D3 = pc[25] - M_L3_1*M1_3 - M_L3_2*M_U3_2;
   const double M_iD3 = 1.0/M_D3;
   const double friction_fc3 = pc[12];
   const double x40 = pc[11] + x28*x34 - x35*x36;
   const double x23 = q1dot*q1dot;
   const double x25 = x14*x23;
   const double c_3 = x13*x21 - x19*x21 + x21*x23 + x25;
   const double friction_fc2 = pc[8];
   const double x39 = pc[7] - x33*x34 - x35*x37;
   const double x24 = x18*x23;
   const double c_2 = x2*x24 + x22 + x24*x4 - x25;
   const double G_2 = -x31;
   const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 + dist_on*x39 + pc[34]*q2dot - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x32)
   ));
   const double M_y0_3 = -x29 - M_L3_1*M_y0_1 - M_L3_2*M_y0_2 - c_3 + dist_on*x40 + pc[35]*q3dot - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x32)
   ));
   const double M_x0_3 = M_iD3*M_y0_3;
   const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
   const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   dx[5] = M_x0_3;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = 0;
      out[3] = dist_on*x38;
      out[4] = dist_on*x39;
      out[5] = dist_on*x40;
      out[6] = 0;
      out[7] = 0;
      out[8] = 0;
      out[9] = 0;
      out[10] = 0;
      out[11] = 0;
      out[12] = ref[0];
      out[13] = ref[3];
      out[14] = ref[1];
      out[15] = ref[4];
      out[16] = ref[2];
      out[17] = ref[5];
   }
}

/* exo3_driven_lagrangian's parameter-only values into c[35] (derive/constants.py); c NULL: the count */
int exo3_driven_lagrangian_constants(const void * params, double * c)
{
   if (!c) return 35;
   const exo3_params *p = (const exo3_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.d[2];
   c[3] = p->tau_load[0];
   c[4] = p->k[0][0];
   c[5] = p->k[0][1];
   c[6] = p->tau_load[1];
   c[7] = p->k[1][0];
   c[8] = p->k[1][1];
   c[9] = p->tau_load[2];
   c[10] = p->k[2][0];
   c[11] = p->k[2][1];
   c[12] = p->plant.d[1]*p->plant.m[1];
   c[13] = p->plant.l[1]*p->plant.m[2];
   c[14] = p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[15] = p->plant.d[2]*c[13];
   c[16] = p->plant.I[2] + p->plant.m[2]*(p->plant.d[2]*p->plant.d[2]);
   c[17] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]) + p->plant.m[2]*(p->plant.l[1]*p->plant.l[1]) + c[16];
   c[18] = p->plant.g*p->plant.m[2];
   c[19] = p->plant.g*c[12];
   const double x0 = p->plant.l[0]*p->plant.l[0];
   c[20] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*x0 + p->plant.m[2]*x0;
   c[21] = c[16];
   c[22] = -c[12];
   c[23] = -c[13];
   c[24] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[25] = p->plant.l[0]*p->plant.l[1]*p->plant.m[2];
   c[26] = 2*p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[27] = p->plant.g*p->plant.m[1];
   c[28] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[29] = p->r[0][0];
   c[30] = p->r[0][1];
   c[31] = p->r[1][0];
   c[32] = p->r[1][1];
   c[33] = p->r[2][0];
   c[34] = p->r[2][1];
   return 35;
}

/* closed loop, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, u1, u2, u3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, du1, du2, du3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
EXO_HOT void exo3_driven_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double x2 = pc[12], plant_l1 = pc[0], cos_q2 = trig[3];
   const double x1 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double x4 = pc[13];
   const double x5 = x1*x4;
   const double sin_q3 = trig[4], x8 = pc[15];
   const double x9 = sin_q3*x8;
   const double x11 = pc[17] - 2*x9;
   const double x6 = pc[14], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double x7 = sin_q2_m_q3*x6;
   const double M1_1 = pc[20] + x11 + 2*x3 + 2*x5 + 2*x7;
   const double M_iD1 = 1.0/M1_1;
   const double M1_2 = -x11 - x3 - x5 - x7;
   const double M_L2_1 = M1_2*M_iD1;
   const double x12 = pc[16] - x9;
   const double M1_3 = x12 + x7;
   const double M_L3_1 = M1_3*M_iD1;
   const double u1 = state[6], cos_q1 = trig[1], sin_q1 = trig[0];
   const double x26 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[29] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[30] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[31] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[32] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[33] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[34] * state[5];
   const double x33 = pc[5]*q1_del2 + pc[8]*q2_del2 + pc[11]*q3_del2;
   const double x34 = pc[4]*q1_del1 + pc[7]*q2_del1 + pc[10]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x35 = plant_d3*sin_q1_m_q2_p_q3;
   const double x36 = cos_q1_m_q2*plant_l2 - x35;
   const double x30 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x28 = cos_q1_m_q2_p_q3*plant_d3;
   const double x32 = x28 + x30;
   const double x37 = pc[3] + x33*(x26 + x32) + x34*(cos_q1*plant_l1 + x36);
   const double par7 = pc[26], q2dot = state[3], q3dot = state[5];
   const double x13 = q2dot*q2dot;
   const double x15 = q3dot*q3dot;
   const double x16 = 2*q1dot;
   const double x17 = q3dot*x16;
   const double x18 = plant_l1*sin_q2;
   const double x19 = q2dot*x16;
   const double x20 = x18*x19;
   const double x21 = cos_q3*x8;
   const double x22 = -2*q2dot*q3dot*x21 + x15*x21 + x17*x21;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x14 = cos_q2_m_q3*x6;
   const double c_1 = cos_q2_m_q3*par7*q1dot*q2dot + cos_q2_m_q3*par7*q2dot*q3dot + pc[22]*x20 + pc[23]*x20 + pc[24]*sin_q2*x13 + pc[25]*sin_q2*x13 - x13*x14 - x14*x15 - x14*x17 - x22;
   const double x27 = pc[18];
   const double x29 = x27*x28;
   const double x31 = pc[19]*sin_q1_m_q2 + x27*x30 + x29;
   const double G_1 = pc[27]*x26 + pc[28]*sin_q1 + x26*x27 + x31;
   const double M_y0_1 = -G_1 - c_1 + dist_on*x37 + u1;
   const double M2_3 = -x12;
   const double M_U3_2 = M2_3 - M_L3_1*M1_2;
   const double M_D2 = x11 - M_L2_1*M1_2;
   const double M_iD2 = 1.0/M_D2;
   const double M_L3_2 = M_U3_2*M_iD2;
   const double M_D3 = pc[21] - M_L3_1*M1_3 - M_L3_2*M_U3_2;
   const double M_iD3 = 1.0/M_D3;
   const double u3 = state[8];
   const double x39 = pc[9] + x28*x33 - x34*x35;
   const double x23 = q1dot*q1dot;
   const double x25 = x14*x23;
   const double c_3 = x13*x21 - x19*x21 + x21*x23 + x25;
   const double u2 = state[7];
   const double x38 = pc[6] - x32*x33 - x34*x36;
   const double x24 = x18*x23;
   const double c_2 = x2*x24 + x22 + x24*x4 - x25;
   const double G_2 = -x31;
   const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 + dist_on*x38 + u2;
   const double M_y0_3 = -x29 - M_L3_1*M_y0_1 - M_L3_2*M_y0_2 - c_3 + dist_on*x39 + u3;
   const double M_x0_3 = M_iD3*M_y0_3;
   const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
   const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   dx[5] = M_x0_3;
   dx[6] = 0;
   dx[7] = 0;
   dx[8] = 0;
   if (out) {
      out[0] = u1;
      out[1] = u2;
      out[2] = u3;
      out[3] = dist_on*x37;
      out[4] = dist_on*x38;
      out[5] = dist_on*x39;
      out[6] = 0;
      out[7] = 0;
      out[8] = 0;
      out[9] = 0;
      out[10] = 0;
      out[11] = 0;
      out[12] = ref[0];
      out[13] = ref[3];
      out[14] = ref[1];
      out[15] = ref[4];
      out[16] = ref[2];
      out[17] = ref[5];
   }
}

/* exo3_driven_lagrangian_x's parameter-only values into c[48] (derive/constants.py); c NULL: the count */
int exo3_driven_lagrangian_x_constants(const void * params, double * c)
{
   if (!c) return 48;
   const exo3_params *p = (const exo3_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.d[2];
   c[3] = p->tau_load[0];
   c[4] = p->friction_fc[0];
   c[5] = p->tau_max[0];
   c[6] = p->k[0][0];
   c[7] = p->k[0][1];
   c[8] = p->tau_load[1];
   c[9] = p->friction_fc[1];
   c[10] = p->tau_max[1];
   c[11] = p->k[1][0];
   c[12] = p->k[1][1];
   c[13] = p->tau_load[2];
   c[14] = p->friction_fc[2];
   c[15] = p->tau_max[2];
   c[16] = p->k[2][0];
   c[17] = p->k[2][1];
   c[18] = p->plant.d[1]*p->plant.m[1];
   c[19] = p->plant.l[1]*p->plant.m[2];
   c[20] = p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[21] = p->plant.d[2]*c[19];
   c[22] = p->plant.I[2] + p->plant.m[2]*(p->plant.d[2]*p->plant.d[2]);
   c[23] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]) + p->plant.m[2]*(p->plant.l[1]*p->plant.l[1]) + c[22];
   c[24] = p->plant.g*p->plant.m[2];
   c[25] = -p->tau_max[0];
   c[26] = 1.0/p->friction_eps;
   c[27] = -p->tau_max[1];
   c[28] = -p->tau_max[2];
   c[29] = p->plant.g*c[18];
   const double x0 = p->plant.l[0]*p->plant.l[0];
   c[30] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*x0 + p->plant.m[2]*x0;
   c[31] = c[22];
   c[32] = -c[18];
   c[33] = -c[19];
   c[34] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[35] = p->plant.l[0]*p->plant.l[1]*p->plant.m[2];
   c[36] = 2*p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[37] = p->plant.g*p->plant.m[1];
   c[38] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[39] = -p->friction_b[0];
   c[40] = -p->friction_b[1];
   c[41] = -p->friction_b[2];
   c[42] = p->r[0][0];
   c[43] = p->r[0][1];
   c[44] = p->r[1][0];
   c[45] = p->r[1][1];
   c[46] = p->r[2][0];
   c[47] = p->r[2][1];
   return 48;
}

/* closed loop, with plant friction and actuator limit, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, u1, u2, u3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, du1, du2, du3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
EXO_HOT void exo3_driven_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double x2 = pc[18], plant_l1 = pc[0], cos_q2 = trig[3];
   const double x1 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double x4 = pc[19];
   const double x5 = x1*x4;
   const double sin_q3 = trig[4], x8 = pc[21];
   const double x9 = sin_q3*x8;
   const double x11 = pc[23] - 2*x9;
   const double x6 = pc[20], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double x7 = sin_q2_m_q3*x6;
   const double M1_1 = pc[30] + x11 + 2*x3 + 2*x5 + 2*x7;
   const double M_iD1 = 1.0/M1_1;
   const double M1_2 = -x11 - x3 - x5 - x7;
   const double M_L2_1 = M1_2*M_iD1;
   const double x12 = pc[22] - x9;
   const double M1_3 = x12 + x7;
   const double M_L3_1 = M1_3*M_iD1;
   const double friction_fc1 = pc[4], x33 = pc[26];
   const double x32 = fmin(fmax(state[6], pc[25]), pc[5]);
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x26 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[42] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[43] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[44] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[45] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[46] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[47] * state[5];
   const double x35 = pc[7]*q1_del2 + pc[12]*q2_del2 + pc[17]*q3_del2;
   const double x36 = pc[6]*q1_del1 + pc[11]*q2_del1 + pc[16]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x37 = plant_d3*sin_q1_m_q2_p_q3;
   const double x38 = cos_q1_m_q2*plant_l2 - x37;
   const double x30 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x28 = cos_q1_m_q2_p_q3*plant_d3;
   const double x34 = x28 + x30;
   const double x39 = pc[3] + x35*(x26 + x34) + x36*(cos_q1*plant_l1 + x38);
   const double par10 = pc[36], q2dot = state[3], q3dot = state[5];
   const double x13 = q2dot*q2dot;
   const double x15 = q3dot*q3dot;
   const double x16 = 2*q1dot;
   const double x17 = q3dot*x16;
   const double x18 = plant_l1*sin_q2;
   const double x19 = q2dot*x16;
   const double x20 = x18*x19;
   const double x21 = cos_q3*x8;
   const double x22 = -2*q2dot*q3dot*x21 + x15*x21 + x17*x21;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x14 = cos_q2_m_q3*x6;
   const double c_1 = cos_q2_m_q3*par10*q1dot*q2dot + cos_q2_m_q3*par10*q2dot*q3dot + pc[32]*x20 + pc[33]*x20 + pc[34]*sin_q2*x13 + pc[35]*sin_q2*x13 - x13*x14 - x14*x15 - x14*x17 - x22;
   const double x27 = pc[24];
   const double x29 = x27*x28;
   const double x31 = pc[29]*sin_q1_m_q2 + x27*x30 + x29;
   const double G_1 = pc[37]*x26 + pc[38]*sin_q1 + x26*x27 + x31;
   const double M_y0_1 = -G_1 - c_1 + dist_on*x39 + pc[39]*q1dot + x32 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x33)
   ));
   const double M2_3 = -x12;
   const double M_U3_2 = M2_3 - M_L3_1*M1_2;
   const double M_D2 = x11 - M_L2_1*M1_2;
   const double M_iD2 = 1.0/M_D2;
   const double M_L3_2 = M_U3_2*M_iD2;
   const double M_D3 = pc[31] - M_L3_1*M1_3 - M_L3_2*M_U3_2;
   const double M_iD3 = 1.0/M_D3;
   const double friction_fc3 = pc[14];
   const double x42 = fmin(fmax(state[8], pc[28]), pc[15]);
   const double x43 = pc[13] + x28*x35 - x36*x37;
   const double x23 = q1dot*q1dot;
   const double x25 = x14*x23;
   const double c_3 = x13*x21 - x19*x21 + x21*x23 + x25;
   const double friction_fc2 = pc[9];
   const double x40 = fmin(fmax(state[7], pc[27]), pc[10]);
   const double x41 = pc[8] - x34*x35 - x36*x38;
   const double x24 = x18*x23;
   const double c_2 = x2*x24 + x22 + x24*x4 - x25;
   const double G_2 = -x31;
   const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 + dist_on*x41 + pc[40]*q2dot + x40 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x33)
   ));
   const double M_y0_3 = -x29 - M_L3_1*M_y0_1 - M_L3_2*M_y0_2 - c_3 + dist_on*x43 + pc[41]*q3dot + x42 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x33)
   ));
   const double M_x0_3 = M_iD3*M_y0_3;
   const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
   const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   dx[5] = M_x0_3;
   dx[6] = 0;
   dx[7] = 0;
   dx[8] = 0;
   if (out) {
      out[0] = x32;
      out[1] = x40;
      out[2] = x42;
      out[3] = dist_on*x39;
      out[4] = dist_on*x41;
      out[5] = dist_on*x43;
      out[6] = 0;
      out[7] = 0;
      out[8] = 0;
      out[9] = 0;
      out[10] = 0;
      out[11] = 0;
      out[12] = ref[0];
      out[13] = ref[3];
      out[14] = ref[1];
      out[15] = ref[4];
      out[16] = ref[2];
      out[17] = ref[5];
   }
}

/* exo3_nominal_lagrangian's parameter-only values into c[60] (derive/constants.py); c NULL: the count */
int exo3_nominal_lagrangian_constants(const void * params, double * c)
{
   if (!c) return 60;
   const exo3_params *p = (const exo3_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.d[2];
   c[3] = p->ctrl.l[0];
   c[4] = p->ctrl.m[1];
   c[5] = p->ctrl.m[2];
   c[6] = p->ctrl.g;
   c[7] = p->tau_load[0];
   c[8] = p->k[0][0];
   c[9] = p->k[0][1];
   c[10] = p->tau_load[1];
   c[11] = p->k[1][0];
   c[12] = p->k[1][1];
   c[13] = p->tau_load[2];
   c[14] = p->k[2][0];
   c[15] = p->k[2][1];
   c[16] = p->plant.d[1]*p->plant.m[1];
   c[17] = p->plant.l[1]*p->plant.m[2];
   c[18] = p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[19] = p->plant.d[2]*c[17];
   c[20] = p->plant.I[2] + p->plant.m[2]*(p->plant.d[2]*p->plant.d[2]);
   c[21] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]) + p->plant.m[2]*(p->plant.l[1]*p->plant.l[1]) + c[20];
   c[22] = p->ctrl.d[1]*p->ctrl.m[1];
   c[23] = p->ctrl.l[1]*p->ctrl.m[2];
   const double x19 = p->ctrl.d[2]*p->ctrl.m[2];
   c[24] = p->ctrl.l[0]*x19;
   c[25] = p->ctrl.d[2]*c[23];
   c[26] = p->ctrl.I[2] + p->ctrl.m[2]*(p->ctrl.d[2]*p->ctrl.d[2]);
   c[27] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1]) + p->ctrl.m[2]*(p->ctrl.l[1]*p->ctrl.l[1]) + c[26];
   c[28] = p->plant.g*p->plant.m[2];
   c[29] = -p->kd[0];
   c[30] = -p->kp[0];
   c[31] = -p->kd[1];
   c[32] = -p->kp[1];
   c[33] = -p->kd[2];
   c[34] = -p->kp[2];
   c[35] = p->plant.g*c[16];
   c[36] = p->ctrl.g*x19;
   const double x0 = p->plant.l[0]*p->plant.l[0];
   c[37] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*x0 + p->plant.m[2]*x0;
   c[38] = c[20];
   const double x13 = p->ctrl.l[0]*p->ctrl.l[0];
   c[39] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0]) + p->ctrl.m[1]*x13 + p->ctrl.m[2]*x13;
   c[40] = c[26];
   c[41] = -c[16];
   c[42] = -c[17];
   c[43] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[44] = p->plant.l[0]*p->plant.l[1]*p->plant.m[2];
   c[45] = 2*p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[46] = p->plant.g*p->plant.m[1];
   c[47] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[48] = -c[22];
   c[49] = -c[23];
   c[50] = p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   c[51] = p->ctrl.l[0]*p->ctrl.l[1]*p->ctrl.m[2];
   c[52] = 2*p->ctrl.d[2]*p->ctrl.l[0]*p->ctrl.m[2];
   c[53] = p->ctrl.d[0]*p->ctrl.m[0];
   c[54] = p->r[0][0];
   c[55] = p->r[0][1];
   c[56] = p->r[1][0];
   c[57] = p->r[1][1];
   c[58] = p->r[2][0];
   c[59] = p->r[2][1];
   return 60;
}

/* closed loop, section 6.1: flatness law (18-19) without DO
 *   in[6]: q1, q1dot, q2, q2dot, q3, q3dot
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
EXO_HOT void exo3_nominal_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double x2 = pc[16], plant_l1 = pc[0], cos_q2 = trig[3];
   const double x1 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double x4 = pc[17];
   const double x5 = x1*x4;
   const double sin_q3 = trig[4], x8 = pc[19];
   const double x9 = sin_q3*x8;
   const double x11 = pc[21] - 2*x9;
   const double x6 = pc[18], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double x7 = sin_q2_m_q3*x6;
   const double M1_1 = pc[37] + x11 + 2*x3 + 2*x5 + 2*x7;
   const double M_iD1 = 1.0/M1_1;
   const double M1_2 = -x11 - x3 - x5 - x7;
   const double M_L2_1 = M1_2*M_iD1;
   const double x12 = pc[20] - x9;
   const double M1_3 = x12 + x7;
   const double M_L3_1 = M1_3*M_iD1;
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x41 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[54] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[55] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[56] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[57] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[58] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[59] * state[5];
   const double x60 = pc[9]*q1_del2 + pc[12]*q2_del2 + pc[15]*q3_del2;
   const double x61 = pc[8]*q1_del1 + pc[11]*q2_del1 + pc[14]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x62 = plant_d3*sin_q1_m_q2_p_q3;
   const double x63 = cos_q1_m_q2*plant_l2 - x62;
   const double x45 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x43 = cos_q1_m_q2_p_q3*plant_d3;
   const double x59 = x43 + x45;
   const double x64 = dist_on*(pc[7] + x60*(x41 + x59) + x61*(cos_q1*plant_l1 + x63));
   const double par16 = pc[45], q2dot = state[3], q3dot = state[5];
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
   const double c_1 = cos_q2_m_q3*par16*q1dot*q2dot + cos_q2_m_q3*par16*q2dot*q3dot + pc[41]*x34 + pc[42]*x34 + pc[43]*sin_q2*x27 + pc[44]*sin_q2*x27 - x27*x28 - x28*x29 - x28*x31 - x37;
   const double x42 = pc[28];
   const double x44 = x42*x43;
   const double x46 = pc[35]*sin_q1_m_q2 + x42*x45 + x44;
   const double G_1 = pc[46]*x41 + pc[47]*sin_q1 + x41*x42 + x46;
   const double q1d = ref[0], q1d_dot = ref[3];
   const double x65 = pc[29]*(-q1d_dot + q1dot) + pc[30]*(state[0] - q1d) + ref[6];
   const double q2d = ref[1], q2d_dot = ref[4];
   const double x66 = pc[31]*(-q2d_dot + q2dot) + pc[32]*(state[2] - q2d) + ref[7];
   const double q3d = ref[2], q3d_dot = ref[5];
   const double x67 = pc[33]*(-q3d_dot + q3dot) + pc[34]*(state[4] - q3d) + ref[8];
   const double x15 = pc[22], ctrl_l1 = pc[3];
   const double x14 = cos_q2*ctrl_l1;
   const double x16 = x14*x15;
   const double x17 = pc[23];
   const double x18 = x14*x17;
   const double x22 = pc[25];
   const double x23 = sin_q3*x22;
   const double x25 = pc[27] - 2*x23;
   const double x20 = pc[24];
   const double x21 = sin_q2_m_q3*x20;
   const double Mc1_1 = pc[39] + 2*x16 + 2*x18 + 2*x21 + x25;
   const double Mc1_2 = -x16 - x18 - x21 - x25;
   const double x26 = -x23 + pc[26];
   const double Mc1_3 = x21 + x26;
   const double par23 = pc[52];
   const double x48 = ctrl_l1*sin_q2;
   const double x49 = x33*x48;
   const double x50 = cos_q3*x22;
   const double x51 = x29*x50 + x31*x50 - x36*x50;
   const double x47 = cos_q2_m_q3*x20;
   const double cc_1 = cos_q2_m_q3*par23*q1dot*q2dot + cos_q2_m_q3*par23*q2dot*q3dot + pc[48]*x49 + pc[49]*x49 + pc[50]*sin_q2*x27 + pc[51]*sin_q2*x27 - x27*x47 - x29*x47 - x31*x47 - x51;
   const double ctrl_g = pc[6];
   const double x54 = ctrl_g*sin_q1;
   const double x55 = ctrl_l1*x54;
   const double x57 = ctrl_g*sin_q1_m_q2;
   const double x56 = cos_q1_m_q2_p_q3*pc[36];
   const double x58 = x15*x57 + x17*x57 + x56;
   const double Gc_1 = pc[4]*x55 + pc[5]*x55 + pc[53]*x54 + x58;
   const double x68 = Gc_1 + Mc1_1*x65 + Mc1_2*x66 + Mc1_3*x67 + cc_1;
   const double M_y0_1 = -G_1 - c_1 + x64 + x68;
   const double M2_3 = -x12;
   const double M_U3_2 = M2_3 - M_L3_1*M1_2;
   const double M_D2 = x11 - M_L2_1*M1_2;
   const double M_iD2 = 1.0/M_D2;
   const double M_L3_2 = M_U3_2*M_iD2;
   const double M_D3 = pc[38] - M_L3_1*M1_3 - M_L3_2*M_U3_2;
   const double M_iD3 = 1.0/M_D3;
   const double x71 = dist_on*(pc[13] + x43*x60 - x61*x62);
   const double x38 = q1dot*q1dot;
   const double x40 = x28*x38;
   const double c_3 = x27*x35 - x33*x35 + x35*x38 + x40;
   const double Mc2_3 = -x26;
   const double x53 = x38*x47;
   const double cc_3 = x27*x50 - x33*x50 + x38*x50 + x53;
   const double x72 = x56 + Mc1_3*x65 + Mc2_3*x66 + pc[40]*x67 + cc_3;
   const double x69 = dist_on*(pc[10] - x59*x60 - x61*x63);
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
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   dx[5] = M_x0_3;
   if (out) {
      out[0] = x68;
      out[1] = x70;
      out[2] = x72;
      out[3] = x64;
      out[4] = x69;
      out[5] = x71;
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

/* exo3_nominal_lagrangian_x's parameter-only values into c[73] (derive/constants.py); c NULL: the count */
int exo3_nominal_lagrangian_x_constants(const void * params, double * c)
{
   if (!c) return 73;
   const exo3_params *p = (const exo3_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.d[2];
   c[3] = p->ctrl.l[0];
   c[4] = p->ctrl.m[1];
   c[5] = p->ctrl.m[2];
   c[6] = p->ctrl.g;
   c[7] = p->tau_load[0];
   c[8] = p->friction_fc[0];
   c[9] = p->tau_max[0];
   c[10] = p->k[0][0];
   c[11] = p->k[0][1];
   c[12] = p->tau_load[1];
   c[13] = p->friction_fc[1];
   c[14] = p->tau_max[1];
   c[15] = p->k[1][0];
   c[16] = p->k[1][1];
   c[17] = p->tau_load[2];
   c[18] = p->friction_fc[2];
   c[19] = p->tau_max[2];
   c[20] = p->k[2][0];
   c[21] = p->k[2][1];
   c[22] = p->plant.d[1]*p->plant.m[1];
   c[23] = p->plant.l[1]*p->plant.m[2];
   c[24] = p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[25] = p->plant.d[2]*c[23];
   c[26] = p->plant.I[2] + p->plant.m[2]*(p->plant.d[2]*p->plant.d[2]);
   c[27] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]) + p->plant.m[2]*(p->plant.l[1]*p->plant.l[1]) + c[26];
   c[28] = p->ctrl.d[1]*p->ctrl.m[1];
   c[29] = p->ctrl.l[1]*p->ctrl.m[2];
   const double x19 = p->ctrl.d[2]*p->ctrl.m[2];
   c[30] = p->ctrl.l[0]*x19;
   c[31] = p->ctrl.d[2]*c[29];
   c[32] = p->ctrl.I[2] + p->ctrl.m[2]*(p->ctrl.d[2]*p->ctrl.d[2]);
   c[33] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1]) + p->ctrl.m[2]*(p->ctrl.l[1]*p->ctrl.l[1]) + c[32];
   c[34] = p->plant.g*p->plant.m[2];
   c[35] = 1.0/p->friction_eps;
   c[36] = -p->kd[0];
   c[37] = -p->kp[0];
   c[38] = -p->kd[1];
   c[39] = -p->kp[1];
   c[40] = -p->kd[2];
   c[41] = -p->kp[2];
   c[42] = p->plant.g*c[22];
   c[43] = p->ctrl.g*x19;
   const double x0 = p->plant.l[0]*p->plant.l[0];
   c[44] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*x0 + p->plant.m[2]*x0;
   c[45] = c[26];
   const double x13 = p->ctrl.l[0]*p->ctrl.l[0];
   c[46] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0]) + p->ctrl.m[1]*x13 + p->ctrl.m[2]*x13;
   c[47] = c[32];
   c[48] = -c[22];
   c[49] = -c[23];
   c[50] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[51] = p->plant.l[0]*p->plant.l[1]*p->plant.m[2];
   c[52] = 2*p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[53] = p->plant.g*p->plant.m[1];
   c[54] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[55] = -c[28];
   c[56] = -c[29];
   c[57] = p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   c[58] = p->ctrl.l[0]*p->ctrl.l[1]*p->ctrl.m[2];
   c[59] = 2*p->ctrl.d[2]*p->ctrl.l[0]*p->ctrl.m[2];
   c[60] = p->ctrl.d[0]*p->ctrl.m[0];
   c[61] = -p->tau_max[0];
   c[62] = -p->tau_max[1];
   c[63] = -p->tau_max[2];
   c[64] = -p->friction_b[0];
   c[65] = -p->friction_b[1];
   c[66] = -p->friction_b[2];
   c[67] = p->r[0][0];
   c[68] = p->r[0][1];
   c[69] = p->r[1][0];
   c[70] = p->r[1][1];
   c[71] = p->r[2][0];
   c[72] = p->r[2][1];
   return 73;
}

/* closed loop, with plant friction and actuator limit, section 6.1: flatness law (18-19) without DO
 *   in[6]: q1, q1dot, q2, q2dot, q3, q3dot
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
EXO_HOT void exo3_nominal_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double x2 = pc[22], plant_l1 = pc[0], cos_q2 = trig[3];
   const double x1 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double x4 = pc[23];
   const double x5 = x1*x4;
   const double sin_q3 = trig[4], x8 = pc[25];
   const double x9 = sin_q3*x8;
   const double x11 = pc[27] - 2*x9;
   const double x6 = pc[24], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double x7 = sin_q2_m_q3*x6;
   const double M1_1 = pc[44] + x11 + 2*x3 + 2*x5 + 2*x7;
   const double M_iD1 = 1.0/M1_1;
   const double M1_2 = -x11 - x3 - x5 - x7;
   const double M_L2_1 = M1_2*M_iD1;
   const double x12 = pc[26] - x9;
   const double M1_3 = x12 + x7;
   const double M_L3_1 = M1_3*M_iD1;
   const double friction_fc1 = pc[8], x59 = pc[35], cos_q1 = trig[1], sin_q1 = trig[0];
   const double x41 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[67] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[68] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[69] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[70] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[71] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[72] * state[5];
   const double x61 = pc[11]*q1_del2 + pc[16]*q2_del2 + pc[21]*q3_del2;
   const double x62 = pc[10]*q1_del1 + pc[15]*q2_del1 + pc[20]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x63 = plant_d3*sin_q1_m_q2_p_q3;
   const double x64 = cos_q1_m_q2*plant_l2 - x63;
   const double x45 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x43 = cos_q1_m_q2_p_q3*plant_d3;
   const double x60 = x43 + x45;
   const double x65 = pc[7] + x61*(x41 + x60) + x62*(cos_q1*plant_l1 + x64);
   const double par16 = pc[52], q2dot = state[3], q3dot = state[5];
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
   const double c_1 = cos_q2_m_q3*par16*q1dot*q2dot + cos_q2_m_q3*par16*q2dot*q3dot + pc[48]*x34 + pc[49]*x34 + pc[50]*sin_q2*x27 + pc[51]*sin_q2*x27 - x27*x28 - x28*x29 - x28*x31 - x37;
   const double x42 = pc[34];
   const double x44 = x42*x43;
   const double x46 = pc[42]*sin_q1_m_q2 + x42*x45 + x44;
   const double G_1 = pc[53]*x41 + pc[54]*sin_q1 + x41*x42 + x46;
   const double q1d = ref[0], q1d_dot = ref[3];
   const double x66 = pc[36]*(-q1d_dot + q1dot) + pc[37]*(state[0] - q1d) + ref[6];
   const double q2d = ref[1], q2d_dot = ref[4];
   const double x67 = pc[38]*(-q2d_dot + q2dot) + pc[39]*(state[2] - q2d) + ref[7];
   const double q3d = ref[2], q3d_dot = ref[5];
   const double x68 = pc[40]*(-q3d_dot + q3dot) + pc[41]*(state[4] - q3d) + ref[8];
   const double x15 = pc[28], ctrl_l1 = pc[3];
   const double x14 = cos_q2*ctrl_l1;
   const double x16 = x14*x15;
   const double x17 = pc[29];
   const double x18 = x14*x17;
   const double x22 = pc[31];
   const double x23 = sin_q3*x22;
   const double x25 = pc[33] - 2*x23;
   const double x20 = pc[30];
   const double x21 = sin_q2_m_q3*x20;
   const double Mc1_1 = pc[46] + 2*x16 + 2*x18 + 2*x21 + x25;
   const double Mc1_2 = -x16 - x18 - x21 - x25;
   const double x26 = -x23 + pc[32];
   const double Mc1_3 = x21 + x26;
   const double par23 = pc[59];
   const double x48 = ctrl_l1*sin_q2;
   const double x49 = x33*x48;
   const double x50 = cos_q3*x22;
   const double x51 = x29*x50 + x31*x50 - x36*x50;
   const double x47 = cos_q2_m_q3*x20;
   const double cc_1 = cos_q2_m_q3*par23*q1dot*q2dot + cos_q2_m_q3*par23*q2dot*q3dot + pc[55]*x49 + pc[56]*x49 + pc[57]*sin_q2*x27 + pc[58]*sin_q2*x27 - x27*x47 - x29*x47 - x31*x47 - x51;
   const double ctrl_g = pc[6];
   const double x54 = ctrl_g*sin_q1;
   const double x55 = ctrl_l1*x54;
   const double x57 = ctrl_g*sin_q1_m_q2;
   const double x56 = cos_q1_m_q2_p_q3*pc[43];
   const double x58 = x15*x57 + x17*x57 + x56;
   const double Gc_1 = pc[4]*x55 + pc[5]*x55 + pc[60]*x54 + x58;
   const double x69 = fmin(fmax(Gc_1 + Mc1_1*x66 + Mc1_2*x67 + Mc1_3*x68 + cc_1, pc[61]), pc[9]);
   const double M_y0_1 = -G_1 - c_1 + dist_on*x65 + pc[64]*q1dot + x69 - ((friction_fc1 == 0) ? (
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
   const double M_D3 = pc[45] - M_L3_1*M1_3 - M_L3_2*M_U3_2;
   const double M_iD3 = 1.0/M_D3;
   const double friction_fc3 = pc[18];
   const double x72 = pc[17] + x43*x61 - x62*x63;
   const double x38 = q1dot*q1dot;
   const double x40 = x28*x38;
   const double c_3 = x27*x35 - x33*x35 + x35*x38 + x40;
   const double Mc2_3 = -x26;
   const double x53 = x38*x47;
   const double cc_3 = x27*x50 - x33*x50 + x38*x50 + x53;
   const double x73 = fmin(fmax(x56 + Mc1_3*x66 + Mc2_3*x67 + pc[47]*x68 + cc_3, pc[63]), pc[19]);
   const double friction_fc2 = pc[13];
   const double x70 = pc[12] - x60*x61 - x62*x64;
   const double x39 = x32*x38;
   const double c_2 = x2*x39 + x37 + x39*x4 - x40;
   const double G_2 = -x46;
   const double x52 = x38*x48;
   const double cc_2 = x15*x52 + x17*x52 + x51 - x53;
   const double Gc_2 = -x58;
   const double x71 = fmin(fmax(Gc_2 + Mc1_2*x66 + x25*x67 + Mc2_3*x68 + cc_2, pc[62]), pc[14]);
   const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 + dist_on*x70 + pc[65]*q2dot + x71 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x59)
   ));
   const double M_y0_3 = -x44 - M_L3_1*M_y0_1 - M_L3_2*M_y0_2 - c_3 + dist_on*x72 + pc[66]*q3dot + x73 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x59)
   ));
   const double M_x0_3 = M_iD3*M_y0_3;
   const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
   const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   dx[5] = M_x0_3;
   if (out) {
      out[0] = x69;
      out[1] = x71;
      out[2] = x73;
      out[3] = dist_on*x65;
      out[4] = dist_on*x70;
      out[5] = dist_on*x72;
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

/* exo3_do_full_state_lagrangian's parameter-only values into c[66] (derive/constants.py); c NULL: the count */
int exo3_do_full_state_lagrangian_constants(const void * params, double * c)
{
   if (!c) return 66;
   const exo3_params *p = (const exo3_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.d[2];
   c[3] = p->ctrl.l[0];
   c[4] = p->ctrl.m[1];
   c[5] = p->ctrl.m[2];
   c[6] = p->ctrl.g;
   c[7] = p->alpha[0];
   c[8] = p->tau_load[0];
   c[9] = p->k[0][0];
   c[10] = p->k[0][1];
   c[11] = p->alpha[1];
   c[12] = p->tau_load[1];
   c[13] = p->k[1][0];
   c[14] = p->k[1][1];
   c[15] = p->alpha[2];
   c[16] = p->tau_load[2];
   c[17] = p->k[2][0];
   c[18] = p->k[2][1];
   c[19] = p->plant.d[1]*p->plant.m[1];
   c[20] = p->plant.l[1]*p->plant.m[2];
   c[21] = p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[22] = p->plant.d[2]*c[20];
   c[23] = p->plant.I[2] + p->plant.m[2]*(p->plant.d[2]*p->plant.d[2]);
   c[24] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]) + p->plant.m[2]*(p->plant.l[1]*p->plant.l[1]) + c[23];
   c[25] = p->ctrl.d[1]*p->ctrl.m[1];
   c[26] = p->ctrl.l[1]*p->ctrl.m[2];
   const double x19 = p->ctrl.d[2]*p->ctrl.m[2];
   c[27] = p->ctrl.l[0]*x19;
   c[28] = p->ctrl.d[2]*c[26];
   c[29] = p->ctrl.I[2] + p->ctrl.m[2]*(p->ctrl.d[2]*p->ctrl.d[2]);
   c[30] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1]) + p->ctrl.m[2]*(p->ctrl.l[1]*p->ctrl.l[1]) + c[29];
   c[31] = p->plant.g*p->plant.m[2];
   c[32] = -p->kd[0];
   c[33] = -p->kp[0];
   c[34] = -p->kd[1];
   c[35] = -p->kp[1];
   c[36] = -p->kd[2];
   c[37] = -p->kp[2];
   c[38] = p->plant.g*c[19];
   c[39] = p->ctrl.g*x19;
   const double x0 = p->plant.l[0]*p->plant.l[0];
   c[40] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*x0 + p->plant.m[2]*x0;
   c[41] = c[23];
   const double x13 = p->ctrl.l[0]*p->ctrl.l[0];
   c[42] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0]) + p->ctrl.m[1]*x13 + p->ctrl.m[2]*x13;
   c[43] = c[29];
   c[44] = -c[19];
   c[45] = -c[20];
   c[46] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[47] = p->plant.l[0]*p->plant.l[1]*p->plant.m[2];
   c[48] = 2*p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[49] = p->plant.g*p->plant.m[1];
   c[50] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[51] = -c[25];
   c[52] = -c[26];
   c[53] = p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   c[54] = p->ctrl.l[0]*p->ctrl.l[1]*p->ctrl.m[2];
   c[55] = 2*p->ctrl.d[2]*p->ctrl.l[0]*p->ctrl.m[2];
   c[56] = p->ctrl.d[0]*p->ctrl.m[0];
   c[57] = -p->alpha[0];
   c[58] = -p->alpha[1];
   c[59] = -p->alpha[2];
   c[60] = p->r[0][0];
   c[61] = p->r[0][1];
   c[62] = p->r[1][0];
   c[63] = p->r[1][1];
   c[64] = p->r[2][0];
   c[65] = p->r[2][1];
   return 66;
}

/* closed loop, section 6.2: flatness law with DO (12), full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, z1, z2, z3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dz1, dz2, dz3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
EXO_HOT void exo3_do_full_state_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double x2 = pc[19], plant_l1 = pc[0], cos_q2 = trig[3];
   const double x1 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double x4 = pc[20];
   const double x5 = x1*x4;
   const double sin_q3 = trig[4], x8 = pc[22];
   const double x9 = sin_q3*x8;
   const double x11 = pc[24] - 2*x9;
   const double x6 = pc[21], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double x7 = sin_q2_m_q3*x6;
   const double M1_1 = pc[40] + x11 + 2*x3 + 2*x5 + 2*x7;
   const double M_iD1 = 1.0/M1_1;
   const double M1_2 = -x11 - x3 - x5 - x7;
   const double M_L2_1 = M1_2*M_iD1;
   const double x12 = pc[23] - x9;
   const double M1_3 = x12 + x7;
   const double M_L3_1 = M1_3*M_iD1;
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x41 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[60] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[61] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[62] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[63] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[64] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[65] * state[5];
   const double x60 = pc[10]*q1_del2 + pc[14]*q2_del2 + pc[18]*q3_del2;
   const double x61 = pc[9]*q1_del1 + pc[13]*q2_del1 + pc[17]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x62 = plant_d3*sin_q1_m_q2_p_q3;
   const double x63 = cos_q1_m_q2*plant_l2 - x62;
   const double x45 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x43 = cos_q1_m_q2_p_q3*plant_d3;
   const double x59 = x43 + x45;
   const double x64 = dist_on*(pc[8] + x60*(x41 + x59) + x61*(cos_q1*plant_l1 + x63));
   const double par16 = pc[48], q2dot = state[3], q3dot = state[5];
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
   const double c_1 = cos_q2_m_q3*par16*q1dot*q2dot + cos_q2_m_q3*par16*q2dot*q3dot + pc[44]*x34 + pc[45]*x34 + pc[46]*sin_q2*x27 + pc[47]*sin_q2*x27 - x27*x28 - x28*x29 - x28*x31 - x37;
   const double x42 = pc[31];
   const double x44 = x42*x43;
   const double x46 = pc[38]*sin_q1_m_q2 + x42*x45 + x44;
   const double G_1 = pc[49]*x41 + pc[50]*sin_q1 + x41*x42 + x46;
   const double q1d = ref[0], q1d_dot = ref[3];
   const double x65 = pc[7]*q1dot + state[6];
   const double x66 = pc[32]*(-q1d_dot + q1dot) + pc[33]*(state[0] - q1d) + ref[6] - x65;
   const double q2d = ref[1], q2d_dot = ref[4];
   const double x67 = pc[11]*q2dot + state[7];
   const double x68 = pc[34]*(-q2d_dot + q2dot) + pc[35]*(state[2] - q2d) + ref[7] - x67;
   const double q3d = ref[2], q3d_dot = ref[5];
   const double x69 = pc[15]*q3dot + state[8];
   const double x70 = pc[36]*(-q3d_dot + q3dot) + pc[37]*(state[4] - q3d) + ref[8] - x69;
   const double x15 = pc[25], ctrl_l1 = pc[3];
   const double x14 = cos_q2*ctrl_l1;
   const double x16 = x14*x15;
   const double x17 = pc[26];
   const double x18 = x14*x17;
   const double x22 = pc[28];
   const double x23 = sin_q3*x22;
   const double x25 = pc[30] - 2*x23;
   const double x20 = pc[27];
   const double x21 = sin_q2_m_q3*x20;
   const double Mc1_1 = pc[42] + 2*x16 + 2*x18 + 2*x21 + x25;
   const double Mc1_2 = -x16 - x18 - x21 - x25;
   const double x26 = -x23 + pc[29];
   const double Mc1_3 = x21 + x26;
   const double par23 = pc[55];
   const double x48 = ctrl_l1*sin_q2;
   const double x49 = x33*x48;
   const double x50 = cos_q3*x22;
   const double x51 = x29*x50 + x31*x50 - x36*x50;
   const double x47 = cos_q2_m_q3*x20;
   const double cc_1 = cos_q2_m_q3*par23*q1dot*q2dot + cos_q2_m_q3*par23*q2dot*q3dot + pc[51]*x49 + pc[52]*x49 + pc[53]*sin_q2*x27 + pc[54]*sin_q2*x27 - x27*x47 - x29*x47 - x31*x47 - x51;
   const double ctrl_g = pc[6];
   const double x54 = ctrl_g*sin_q1;
   const double x55 = ctrl_l1*x54;
   const double x57 = ctrl_g*sin_q1_m_q2;
   const double x56 = cos_q1_m_q2_p_q3*pc[39];
   const double x58 = x15*x57 + x17*x57 + x56;
   const double Gc_1 = pc[4]*x55 + pc[5]*x55 + pc[56]*x54 + x58;
   const double x71 = Gc_1 + Mc1_1*x66 + Mc1_2*x68 + Mc1_3*x70 + cc_1;
   const double M_y0_1 = -G_1 - c_1 + x64 + x71;
   const double M2_3 = -x12;
   const double M_U3_2 = M2_3 - M_L3_1*M1_2;
   const double M_D2 = x11 - M_L2_1*M1_2;
   const double M_iD2 = 1.0/M_D2;
   const double M_L3_2 = M_U3_2*M_iD2;
   const double M_D3 = pc[41] - M_L3_1*M1_3 - M_L3_2*M_U3_2;
   const double M_iD3 = 1.0/M_D3;
   const double x74 = dist_on*(pc[16] + x43*x60 - x61*x62);
   const double x38 = q1dot*q1dot;
   const double x40 = x28*x38;
   const double c_3 = x27*x35 - x33*x35 + x35*x38 + x40;
   const double Mc3_3 = pc[43];
   const double Mc2_3 = -x26;
   const double x53 = x38*x47;
   const double cc_3 = x27*x50 - x33*x50 + x38*x50 + x53;
   const double x75 = x56 + Mc1_3*x66 + Mc2_3*x68 + Mc3_3*x70 + cc_3;
   const double x72 = dist_on*(pc[12] - x59*x60 - x61*x63);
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
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   dx[5] = M_x0_3;
   const double par25 = pc[57];
   dx[6] = par25*x65 + par25*x66;
   const double par26 = pc[58];
   dx[7] = par26*x67 + par26*x68;
   const double par27 = pc[59];
   dx[8] = par27*x69 + par27*x70;
   if (out) {
      out[0] = x71;
      out[1] = x73;
      out[2] = x75;
      out[3] = x64;
      out[4] = x72;
      out[5] = x74;
      out[6] = x65;
      out[7] = x67;
      out[8] = x69;
      out[9] = Mc1_1*x65 + Mc1_2*x67 + Mc1_3*x69;
      out[10] = Mc1_2*x65 + x25*x67 + Mc2_3*x69;
      out[11] = Mc1_3*x65 + Mc2_3*x67 + Mc3_3*x69;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}

/* exo3_do_full_state_lagrangian_x's parameter-only values into c[79] (derive/constants.py); c NULL: the count */
int exo3_do_full_state_lagrangian_x_constants(const void * params, double * c)
{
   if (!c) return 79;
   const exo3_params *p = (const exo3_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.d[2];
   c[3] = p->ctrl.l[0];
   c[4] = p->ctrl.m[1];
   c[5] = p->ctrl.m[2];
   c[6] = p->ctrl.g;
   c[7] = p->kp[0];
   c[8] = p->kd[0];
   c[9] = p->alpha[0];
   c[10] = p->tau_load[0];
   c[11] = p->friction_fc[0];
   c[12] = p->tau_max[0];
   c[13] = p->k[0][0];
   c[14] = p->k[0][1];
   c[15] = p->kp[1];
   c[16] = p->kd[1];
   c[17] = p->alpha[1];
   c[18] = p->tau_load[1];
   c[19] = p->friction_fc[1];
   c[20] = p->tau_max[1];
   c[21] = p->k[1][0];
   c[22] = p->k[1][1];
   c[23] = p->kp[2];
   c[24] = p->kd[2];
   c[25] = p->alpha[2];
   c[26] = p->tau_load[2];
   c[27] = p->friction_fc[2];
   c[28] = p->tau_max[2];
   c[29] = p->k[2][0];
   c[30] = p->k[2][1];
   c[31] = p->plant.d[1]*p->plant.m[1];
   c[32] = p->plant.l[1]*p->plant.m[2];
   c[33] = p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[34] = p->plant.d[2]*c[32];
   c[35] = p->plant.I[2] + p->plant.m[2]*(p->plant.d[2]*p->plant.d[2]);
   c[36] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]) + p->plant.m[2]*(p->plant.l[1]*p->plant.l[1]) + c[35];
   c[37] = p->ctrl.d[1]*p->ctrl.m[1];
   c[38] = p->ctrl.l[1]*p->ctrl.m[2];
   const double x19 = p->ctrl.d[2]*p->ctrl.m[2];
   c[39] = p->ctrl.l[0]*x19;
   c[40] = p->ctrl.d[2]*c[38];
   c[41] = p->ctrl.I[2] + p->ctrl.m[2]*(p->ctrl.d[2]*p->ctrl.d[2]);
   c[42] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1]) + p->ctrl.m[2]*(p->ctrl.l[1]*p->ctrl.l[1]) + c[41];
   c[43] = p->plant.g*p->plant.m[2];
   c[44] = 1.0/p->friction_eps;
   c[45] = p->plant.g*c[31];
   c[46] = p->ctrl.g*x19;
   const double x0 = p->plant.l[0]*p->plant.l[0];
   c[47] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*x0 + p->plant.m[2]*x0;
   c[48] = c[35];
   const double x13 = p->ctrl.l[0]*p->ctrl.l[0];
   c[49] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0]) + p->ctrl.m[1]*x13 + p->ctrl.m[2]*x13;
   c[50] = c[41];
   c[51] = -c[31];
   c[52] = -c[32];
   c[53] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[54] = p->plant.l[0]*p->plant.l[1]*p->plant.m[2];
   c[55] = 2*p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[56] = p->plant.g*p->plant.m[1];
   c[57] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[58] = -c[37];
   c[59] = -c[38];
   c[60] = p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   c[61] = p->ctrl.l[0]*p->ctrl.l[1]*p->ctrl.m[2];
   c[62] = 2*p->ctrl.d[2]*p->ctrl.l[0]*p->ctrl.m[2];
   c[63] = p->ctrl.d[0]*p->ctrl.m[0];
   c[64] = -p->tau_max[0];
   c[65] = -p->tau_max[1];
   c[66] = -p->tau_max[2];
   c[67] = -p->friction_b[0];
   c[68] = -p->friction_b[1];
   c[69] = -p->friction_b[2];
   c[70] = -p->alpha[0];
   c[71] = -p->alpha[1];
   c[72] = -p->alpha[2];
   c[73] = p->r[0][0];
   c[74] = p->r[0][1];
   c[75] = p->r[1][0];
   c[76] = p->r[1][1];
   c[77] = p->r[2][0];
   c[78] = p->r[2][1];
   return 79;
}

/* closed loop, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, z1, z2, z3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dz1, dz2, dz3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
EXO_HOT void exo3_do_full_state_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double x2 = pc[31], plant_l1 = pc[0], cos_q2 = trig[3];
   const double x1 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double x4 = pc[32];
   const double x5 = x1*x4;
   const double sin_q3 = trig[4], x8 = pc[34];
   const double x9 = sin_q3*x8;
   const double x11 = pc[36] - 2*x9;
   const double x6 = pc[33], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double x7 = sin_q2_m_q3*x6;
   const double M1_1 = pc[47] + x11 + 2*x3 + 2*x5 + 2*x7;
   const double M_iD1 = 1.0/M1_1;
   const double M1_2 = -x11 - x3 - x5 - x7;
   const double M_L2_1 = M1_2*M_iD1;
   const double x12 = pc[35] - x9;
   const double M1_3 = x12 + x7;
   const double M_L3_1 = M1_3*M_iD1;
   const double friction_fc1 = pc[11], x77 = pc[44], cos_q1 = trig[1], sin_q1 = trig[0];
   const double x41 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[73] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[74] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[75] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[76] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[77] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[78] * state[5];
   const double x79 = pc[14]*q1_del2 + pc[22]*q2_del2 + pc[30]*q3_del2;
   const double x80 = pc[13]*q1_del1 + pc[21]*q2_del1 + pc[29]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x81 = plant_d3*sin_q1_m_q2_p_q3;
   const double x82 = cos_q1_m_q2*plant_l2 - x81;
   const double x45 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x43 = cos_q1_m_q2_p_q3*plant_d3;
   const double x78 = x43 + x45;
   const double x83 = pc[10] + x79*(x41 + x78) + x80*(cos_q1*plant_l1 + x82);
   const double par10 = pc[55], q2dot = state[3], q3dot = state[5];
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
   const double c_1 = cos_q2_m_q3*par10*q1dot*q2dot + cos_q2_m_q3*par10*q2dot*q3dot + pc[51]*x34 + pc[52]*x34 + pc[53]*sin_q2*x27 + pc[54]*sin_q2*x27 - x27*x28 - x28*x29 - x28*x31 - x37;
   const double x42 = pc[43];
   const double x44 = x42*x43;
   const double x46 = pc[45]*sin_q1_m_q2 + x42*x45 + x44;
   const double G_1 = pc[56]*x41 + pc[57]*sin_q1 + x41*x42 + x46;
   const double q1d = ref[0], q1d_dot = ref[3];
   const double x59 = pc[9]*q1dot + state[6];
   const double x60 = pc[8]*(-q1d_dot + q1dot) + pc[7]*(state[0] - q1d) - ref[6] + x59;
   const double x61 = -x60;
   const double q2d = ref[1], q2d_dot = ref[4];
   const double x62 = pc[17]*q2dot + state[7];
   const double x63 = pc[16]*(-q2d_dot + q2dot) + pc[15]*(state[2] - q2d) - ref[7] + x62;
   const double x64 = -x63;
   const double q3d = ref[2], q3d_dot = ref[5];
   const double x65 = pc[25]*q3dot + state[8];
   const double x66 = pc[24]*(-q3d_dot + q3dot) + pc[23]*(state[4] - q3d) - ref[8] + x65;
   const double x67 = -x66;
   const double x15 = pc[37], ctrl_l1 = pc[3];
   const double x14 = cos_q2*ctrl_l1;
   const double x16 = x14*x15;
   const double x17 = pc[38];
   const double x18 = x14*x17;
   const double x22 = pc[40];
   const double x23 = sin_q3*x22;
   const double x25 = pc[42] - 2*x23;
   const double x20 = pc[39];
   const double x21 = sin_q2_m_q3*x20;
   const double Mc1_1 = pc[49] + 2*x16 + 2*x18 + 2*x21 + x25;
   const double Mc1_2 = -x16 - x18 - x21 - x25;
   const double x26 = -x23 + pc[41];
   const double Mc1_3 = x21 + x26;
   const double par17 = pc[62];
   const double x48 = ctrl_l1*sin_q2;
   const double x49 = x33*x48;
   const double x50 = cos_q3*x22;
   const double x51 = x29*x50 + x31*x50 - x36*x50;
   const double x47 = cos_q2_m_q3*x20;
   const double cc_1 = cos_q2_m_q3*par17*q1dot*q2dot + cos_q2_m_q3*par17*q2dot*q3dot + pc[58]*x49 + pc[59]*x49 + pc[60]*sin_q2*x27 + pc[61]*sin_q2*x27 - x27*x47 - x29*x47 - x31*x47 - x51;
   const double ctrl_g = pc[6];
   const double x54 = ctrl_g*sin_q1;
   const double x55 = ctrl_l1*x54;
   const double x57 = ctrl_g*sin_q1_m_q2;
   const double x56 = cos_q1_m_q2_p_q3*pc[46];
   const double x58 = x15*x57 + x17*x57 + x56;
   const double Gc_1 = pc[4]*x55 + pc[5]*x55 + pc[63]*x54 + x58;
   const double x68 = Gc_1 + Mc1_1*x61 + Mc1_2*x64 + Mc1_3*x67 + cc_1;
   const double x69 = fmin(fmax(x68, pc[64]), pc[12]);
   const double x70 = -x69;
   const double M_y0_1 = -G_1 - c_1 + dist_on*x83 + pc[67]*q1dot - x70 - ((friction_fc1 == 0) ? (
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
   const double M_D3 = pc[48] - M_L3_1*M1_3 - M_L3_2*M_U3_2;
   const double M_iD3 = 1.0/M_D3;
   const double friction_fc3 = pc[27];
   const double x85 = pc[26] + x43*x79 - x80*x81;
   const double x38 = q1dot*q1dot;
   const double x40 = x28*x38;
   const double c_3 = x27*x35 - x33*x35 + x35*x38 + x40;
   const double Mc3_3 = pc[50];
   const double Mc2_3 = -x26;
   const double x53 = x38*x47;
   const double cc_3 = x27*x50 - x33*x50 + x38*x50 + x53;
   const double x74 = x56 + Mc1_3*x61 + Mc2_3*x64 + Mc3_3*x67 + cc_3;
   const double x75 = fmin(fmax(x74, pc[66]), pc[28]);
   const double x76 = -x75;
   const double friction_fc2 = pc[19];
   const double x84 = pc[18] - x78*x79 - x80*x82;
   const double x39 = x32*x38;
   const double c_2 = x2*x39 + x37 + x39*x4 - x40;
   const double G_2 = -x46;
   const double x52 = x38*x48;
   const double cc_2 = x15*x52 + x17*x52 + x51 - x53;
   const double Gc_2 = -x58;
   const double x71 = Gc_2 + Mc1_2*x61 + x25*x64 + Mc2_3*x67 + cc_2;
   const double x72 = fmin(fmax(x71, pc[65]), pc[20]);
   const double x73 = -x72;
   const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 + dist_on*x84 + pc[68]*q2dot - x73 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x77)
   ));
   const double M_y0_3 = -x44 - M_L3_1*M_y0_1 - M_L3_2*M_y0_2 - c_3 + dist_on*x85 + pc[69]*q3dot - x76 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x77)
   ));
   const double M_x0_3 = M_iD3*M_y0_3;
   const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
   const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   dx[5] = M_x0_3;
   const double par25 = pc[70];
   const double Mc_iD1 = 1.0/Mc1_1;
   const double Mc_L2_1 = Mc1_2*Mc_iD1;
   const double Mc_L3_1 = Mc1_3*Mc_iD1;
   const double excess1 = x68 + x70;
   const double Mc_y0_1 = -excess1;
   const double Mc_U3_2 = Mc2_3 - Mc_L3_1*Mc1_2;
   const double Mc_D2 = x25 - Mc_L2_1*Mc1_2;
   const double Mc_iD2 = 1.0/Mc_D2;
   const double Mc_L3_2 = Mc_U3_2*Mc_iD2;
   const double Mc_D3 = Mc3_3 - Mc_L3_1*Mc1_3 - Mc_L3_2*Mc_U3_2;
   const double Mc_iD3 = 1.0/Mc_D3;
   const double excess3 = x74 + x76;
   const double excess2 = x71 + x73;
   const double Mc_y0_2 = -Mc_L2_1*Mc_y0_1 - excess2;
   const double Mc_y0_3 = -Mc_L3_1*Mc_y0_1 - Mc_L3_2*Mc_y0_2 - excess3;
   const double Mc_x0_3 = Mc_iD3*Mc_y0_3;
   const double Mc_x0_2 = -Mc_L3_2*Mc_x0_3 + Mc_iD2*Mc_y0_2;
   const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 - Mc_L3_1*Mc_x0_3 + Mc_iD1*Mc_y0_1;
   dx[6] = par25*x59 + par25*(Mc_x0_1 - x60);
   const double par26 = pc[71];
   dx[7] = par26*x62 + par26*(Mc_x0_2 - x63);
   const double par27 = pc[72];
   dx[8] = par27*x65 + par27*(Mc_x0_3 - x66);
   if (out) {
      out[0] = x69;
      out[1] = x72;
      out[2] = x75;
      out[3] = dist_on*x83;
      out[4] = dist_on*x84;
      out[5] = dist_on*x85;
      out[6] = x59;
      out[7] = x62;
      out[8] = x65;
      out[9] = Mc1_1*x59 + Mc1_2*x62 + Mc1_3*x65;
      out[10] = Mc1_2*x59 + x25*x62 + Mc2_3*x65;
      out[11] = Mc1_3*x59 + Mc2_3*x62 + Mc3_3*x65;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}

/* exo3_hgo_do_lagrangian's parameter-only values into c[73] (derive/constants.py); c NULL: the count */
int exo3_hgo_do_lagrangian_constants(const void * params, double * c)
{
   if (!c) return 73;
   const exo3_params *p = (const exo3_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.d[2];
   c[3] = p->ctrl.l[0];
   c[4] = p->ctrl.m[1];
   c[5] = p->ctrl.m[2];
   c[6] = p->ctrl.g;
   c[7] = p->hgo_uses_tauhat;
   c[8] = p->kp[0];
   c[9] = p->kd[0];
   c[10] = p->alpha[0];
   c[11] = p->tau_load[0];
   c[12] = p->k[0][0];
   c[13] = p->k[0][1];
   c[14] = p->kp[1];
   c[15] = p->kd[1];
   c[16] = p->alpha[1];
   c[17] = p->tau_load[1];
   c[18] = p->k[1][0];
   c[19] = p->k[1][1];
   c[20] = p->kp[2];
   c[21] = p->kd[2];
   c[22] = p->alpha[2];
   c[23] = p->tau_load[2];
   c[24] = p->k[2][0];
   c[25] = p->k[2][1];
   c[26] = p->plant.d[1]*p->plant.m[1];
   c[27] = p->plant.l[1]*p->plant.m[2];
   c[28] = p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[29] = p->plant.d[2]*c[27];
   c[30] = p->plant.I[2] + p->plant.m[2]*(p->plant.d[2]*p->plant.d[2]);
   c[31] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]) + p->plant.m[2]*(p->plant.l[1]*p->plant.l[1]) + c[30];
   c[32] = p->ctrl.d[1]*p->ctrl.m[1];
   c[33] = p->ctrl.l[1]*p->ctrl.m[2];
   const double x19 = p->ctrl.d[2]*p->ctrl.m[2];
   c[34] = p->ctrl.l[0]*x19;
   c[35] = p->ctrl.d[2]*c[33];
   c[36] = p->ctrl.I[2] + p->ctrl.m[2]*(p->ctrl.d[2]*p->ctrl.d[2]);
   c[37] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1]) + p->ctrl.m[2]*(p->ctrl.l[1]*p->ctrl.l[1]) + c[36];
   c[38] = p->plant.g*p->plant.m[2];
   c[39] = p->plant.g*c[26];
   c[40] = p->ctrl.g*x19;
   const double x0 = p->plant.l[0]*p->plant.l[0];
   c[41] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*x0 + p->plant.m[2]*x0;
   c[42] = c[30];
   const double x13 = p->ctrl.l[0]*p->ctrl.l[0];
   c[43] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0]) + p->ctrl.m[1]*x13 + p->ctrl.m[2]*x13;
   c[44] = c[36];
   c[45] = -c[26];
   c[46] = -c[27];
   c[47] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[48] = p->plant.l[0]*p->plant.l[1]*p->plant.m[2];
   c[49] = 2*p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[50] = p->plant.g*p->plant.m[1];
   c[51] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[52] = -c[32];
   c[53] = -c[33];
   c[54] = p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   c[55] = p->ctrl.l[0]*p->ctrl.l[1]*p->ctrl.m[2];
   c[56] = 2*p->ctrl.d[2]*p->ctrl.l[0]*p->ctrl.m[2];
   c[57] = p->ctrl.d[0]*p->ctrl.m[0];
   c[58] = -2*p->theta[0];
   c[59] = -(p->theta[0]*p->theta[0]);
   c[60] = -2*p->theta[1];
   c[61] = -(p->theta[1]*p->theta[1]);
   c[62] = -2*p->theta[2];
   c[63] = -(p->theta[2]*p->theta[2]);
   c[64] = -p->alpha[0];
   c[65] = -p->alpha[1];
   c[66] = -p->alpha[2];
   c[67] = p->r[0][0];
   c[68] = p->r[0][1];
   c[69] = p->r[1][0];
   c[70] = p->r[1][1];
   c[71] = p->r[2][0];
   c[72] = p->r[2][1];
   return 73;
}

/* closed loop, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, z1, z2, z3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dz1, dz2, dz3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
EXO_HOT void exo3_hgo_do_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double x2 = pc[26], plant_l1 = pc[0], cos_q2 = trig[3];
   const double x1 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double x4 = pc[27];
   const double x5 = x1*x4;
   const double sin_q3 = trig[4], x8 = pc[29];
   const double x9 = sin_q3*x8;
   const double x11 = pc[31] - 2*x9;
   const double x6 = pc[28], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double x7 = sin_q2_m_q3*x6;
   const double M1_1 = pc[41] + x11 + 2*x3 + 2*x5 + 2*x7;
   const double M_iD1 = 1.0/M1_1;
   const double M1_2 = -x11 - x3 - x5 - x7;
   const double M_L2_1 = M1_2*M_iD1;
   const double x12 = pc[30] - x9;
   const double M1_3 = x12 + x7;
   const double M_L3_1 = M1_3*M_iD1;
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x40 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[67] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[68] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[69] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[70] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[71] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[72] * state[5];
   const double x65 = pc[13]*q1_del2 + pc[19]*q2_del2 + pc[25]*q3_del2;
   const double x66 = pc[12]*q1_del1 + pc[18]*q2_del1 + pc[24]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x67 = plant_d3*sin_q1_m_q2_p_q3;
   const double x68 = cos_q1_m_q2*plant_l2 - x67;
   const double x44 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x42 = cos_q1_m_q2_p_q3*plant_d3;
   const double x64 = x42 + x44;
   const double x69 = dist_on*(pc[11] + x65*(x40 + x64) + x66*(cos_q1*plant_l1 + x68));
   const double par10 = pc[49], q2dot = state[3], q3dot = state[5];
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
   const double c_1 = cos_q2_m_q3*par10*q1dot*q2dot + cos_q2_m_q3*par10*q2dot*q3dot + pc[45]*x34 + pc[46]*x34 + pc[47]*sin_q2*x27 + pc[48]*sin_q2*x27 - x27*x28 - x28*x29 - x28*x31 - x36;
   const double x41 = pc[38];
   const double x43 = x41*x42;
   const double x45 = pc[39]*sin_q1_m_q2 + x41*x44 + x43;
   const double G_1 = pc[50]*x40 + pc[51]*sin_q1 + x40*x41 + x45;
   const double q1d = ref[0], q1d_dot = ref[3], what1 = state[7];
   const double x70 = -what1;
   const double x71 = -state[6];
   const double x72 = pc[10]*what1 + state[12];
   const double x73 = pc[9]*(-q1d_dot - x70) + pc[8]*(-q1d - x71) - ref[6] + x72;
   const double x74 = -x73;
   const double q2d = ref[1], q2d_dot = ref[4], what2 = state[9];
   const double x75 = -what2;
   const double x76 = -state[8];
   const double x77 = pc[16]*what2 + state[13];
   const double x78 = pc[15]*(-q2d_dot - x75) + pc[14]*(-q2d - x76) - ref[7] + x77;
   const double x79 = -x78;
   const double q3d = ref[2], q3d_dot = ref[5], what3 = state[11];
   const double x80 = -what3;
   const double x81 = -state[10];
   const double x82 = pc[22]*what3 + state[14];
   const double x83 = pc[21]*(-q3d_dot - x80) + pc[20]*(-q3d - x81) - ref[8] + x82;
   const double x84 = -x83;
   const double x15 = pc[32], ctrl_l1 = pc[3], cos_qhat2 = trig[9];
   const double x14 = cos_qhat2*ctrl_l1;
   const double x16 = x14*x15;
   const double x17 = pc[33];
   const double x18 = x14*x17;
   const double sin_qhat3 = trig[10], x22 = pc[35];
   const double x23 = sin_qhat3*x22;
   const double x25 = pc[37] - 2*x23;
   const double x20 = pc[34], cos_qhat3 = trig[11], sin_qhat2 = trig[8];
   const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const double x21 = sin_qhat2_m_qhat3*x20;
   const double Mc1_1 = pc[43] + 2*x16 + 2*x18 + 2*x21 + x25;
   const double Mc1_2 = -x16 - x18 - x21 - x25;
   const double x26 = -x23 + pc[36];
   const double Mc1_3 = x21 + x26;
   const double par17 = pc[56];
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
   const double cc_1 = cos_qhat2_m_qhat3*par17*what1*what2 + cos_qhat2_m_qhat3*par17*what2*what3 + pc[52]*x53 + pc[53]*x53 + pc[54]*sin_qhat2*x46 + pc[55]*sin_qhat2*x46 - x46*x47 - x47*x48 - x47*x50 - x55;
   const double ctrl_g = pc[6], sin_qhat1 = trig[6];
   const double x59 = ctrl_g*sin_qhat1;
   const double x60 = ctrl_l1*x59;
   const double cos_qhat1 = trig[7];
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double x62 = ctrl_g*sin_qhat1_m_qhat2;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const double x61 = cos_qhat1_m_qhat2_p_qhat3*pc[40];
   const double x63 = x15*x62 + x17*x62 + x61;
   const double Gc_1 = pc[4]*x60 + pc[5]*x60 + pc[57]*x59 + x63;
   const double x85 = Gc_1 + Mc1_1*x74 + Mc1_2*x79 + Mc1_3*x84 + cc_1;
   const double M_y0_1 = -G_1 - c_1 + x69 + x85;
   const double M2_3 = -x12;
   const double M_U3_2 = M2_3 - M_L3_1*M1_2;
   const double M_D2 = x11 - M_L2_1*M1_2;
   const double M_iD2 = 1.0/M_D2;
   const double M_L3_2 = M_U3_2*M_iD2;
   const double M_D3 = pc[42] - M_L3_1*M1_3 - M_L3_2*M_U3_2;
   const double M_iD3 = 1.0/M_D3;
   const double x88 = dist_on*(pc[23] + x42*x65 - x66*x67);
   const double x37 = q1dot*q1dot;
   const double x39 = x28*x37;
   const double c_3 = x27*x35 - x33*x35 + x35*x37 + x39;
   const double Mc3_3 = pc[44];
   const double Mc2_3 = -x26;
   const double x56 = what1*what1;
   const double x58 = x47*x56;
   const double cc_3 = x46*x54 - x52*x54 + x54*x56 + x58;
   const double x89 = x61 + Mc1_3*x74 + Mc2_3*x79 + Mc3_3*x84 + cc_3;
   const double x86 = dist_on*(pc[17] - x64*x65 - x66*x68);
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
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   dx[5] = M_x0_3;
   const double x90 = -state[0] - x71;
   dx[6] = pc[58]*x90 - x70;
   const double hgo_uses_tauhat = pc[7];
   dx[7] = hgo_uses_tauhat*x72 + pc[59]*x90 - x73;
   const double x91 = -state[2] - x76;
   dx[8] = pc[60]*x91 - x75;
   dx[9] = hgo_uses_tauhat*x77 + pc[61]*x91 - x78;
   const double x92 = -state[4] - x81;
   dx[10] = pc[62]*x92 - x80;
   dx[11] = hgo_uses_tauhat*x82 + pc[63]*x92 - x83;
   const double par25 = pc[64];
   dx[12] = par25*x72 + par25*x74;
   const double par26 = pc[65];
   dx[13] = par26*x77 + par26*x79;
   const double par27 = pc[66];
   dx[14] = par27*x82 + par27*x84;
   if (out) {
      out[0] = x85;
      out[1] = x87;
      out[2] = x89;
      out[3] = x69;
      out[4] = x86;
      out[5] = x88;
      out[6] = x72;
      out[7] = x77;
      out[8] = x82;
      out[9] = Mc1_1*x72 + Mc1_2*x77 + Mc1_3*x82;
      out[10] = Mc1_2*x72 + x25*x77 + Mc2_3*x82;
      out[11] = Mc1_3*x72 + Mc2_3*x77 + Mc3_3*x82;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}

/* exo3_hgo_do_lagrangian_x's parameter-only values into c[86] (derive/constants.py); c NULL: the count */
int exo3_hgo_do_lagrangian_x_constants(const void * params, double * c)
{
   if (!c) return 86;
   const exo3_params *p = (const exo3_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.d[2];
   c[3] = p->ctrl.l[0];
   c[4] = p->ctrl.m[1];
   c[5] = p->ctrl.m[2];
   c[6] = p->ctrl.g;
   c[7] = p->hgo_uses_tauhat;
   c[8] = p->kp[0];
   c[9] = p->kd[0];
   c[10] = p->alpha[0];
   c[11] = p->tau_load[0];
   c[12] = p->friction_fc[0];
   c[13] = p->tau_max[0];
   c[14] = p->k[0][0];
   c[15] = p->k[0][1];
   c[16] = p->kp[1];
   c[17] = p->kd[1];
   c[18] = p->alpha[1];
   c[19] = p->tau_load[1];
   c[20] = p->friction_fc[1];
   c[21] = p->tau_max[1];
   c[22] = p->k[1][0];
   c[23] = p->k[1][1];
   c[24] = p->kp[2];
   c[25] = p->kd[2];
   c[26] = p->alpha[2];
   c[27] = p->tau_load[2];
   c[28] = p->friction_fc[2];
   c[29] = p->tau_max[2];
   c[30] = p->k[2][0];
   c[31] = p->k[2][1];
   c[32] = p->plant.d[1]*p->plant.m[1];
   c[33] = p->plant.l[1]*p->plant.m[2];
   c[34] = p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[35] = p->plant.d[2]*c[33];
   c[36] = p->plant.I[2] + p->plant.m[2]*(p->plant.d[2]*p->plant.d[2]);
   c[37] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]) + p->plant.m[2]*(p->plant.l[1]*p->plant.l[1]) + c[36];
   c[38] = p->ctrl.d[1]*p->ctrl.m[1];
   c[39] = p->ctrl.l[1]*p->ctrl.m[2];
   const double x19 = p->ctrl.d[2]*p->ctrl.m[2];
   c[40] = p->ctrl.l[0]*x19;
   c[41] = p->ctrl.d[2]*c[39];
   c[42] = p->ctrl.I[2] + p->ctrl.m[2]*(p->ctrl.d[2]*p->ctrl.d[2]);
   c[43] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1]) + p->ctrl.m[2]*(p->ctrl.l[1]*p->ctrl.l[1]) + c[42];
   c[44] = p->plant.g*p->plant.m[2];
   c[45] = 1.0/p->friction_eps;
   c[46] = p->plant.g*c[32];
   c[47] = p->ctrl.g*x19;
   const double x0 = p->plant.l[0]*p->plant.l[0];
   c[48] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*x0 + p->plant.m[2]*x0;
   c[49] = c[36];
   const double x13 = p->ctrl.l[0]*p->ctrl.l[0];
   c[50] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0]) + p->ctrl.m[1]*x13 + p->ctrl.m[2]*x13;
   c[51] = c[42];
   c[52] = -c[32];
   c[53] = -c[33];
   c[54] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[55] = p->plant.l[0]*p->plant.l[1]*p->plant.m[2];
   c[56] = 2*p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[57] = p->plant.g*p->plant.m[1];
   c[58] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[59] = -c[38];
   c[60] = -c[39];
   c[61] = p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   c[62] = p->ctrl.l[0]*p->ctrl.l[1]*p->ctrl.m[2];
   c[63] = 2*p->ctrl.d[2]*p->ctrl.l[0]*p->ctrl.m[2];
   c[64] = p->ctrl.d[0]*p->ctrl.m[0];
   c[65] = -p->tau_max[0];
   c[66] = -p->tau_max[1];
   c[67] = -p->tau_max[2];
   c[68] = -p->friction_b[0];
   c[69] = -p->friction_b[1];
   c[70] = -p->friction_b[2];
   c[71] = -2*p->theta[0];
   c[72] = -(p->theta[0]*p->theta[0]);
   c[73] = -2*p->theta[1];
   c[74] = -(p->theta[1]*p->theta[1]);
   c[75] = -2*p->theta[2];
   c[76] = -(p->theta[2]*p->theta[2]);
   c[77] = -p->alpha[0];
   c[78] = -p->alpha[1];
   c[79] = -p->alpha[2];
   c[80] = p->r[0][0];
   c[81] = p->r[0][1];
   c[82] = p->r[1][0];
   c[83] = p->r[1][1];
   c[84] = p->r[2][0];
   c[85] = p->r[2][1];
   return 86;
}

/* closed loop, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, z1, z2, z3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dz1, dz2, dz3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
EXO_HOT void exo3_hgo_do_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double x2 = pc[32], plant_l1 = pc[0], cos_q2 = trig[3];
   const double x1 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double x4 = pc[33];
   const double x5 = x1*x4;
   const double sin_q3 = trig[4], x8 = pc[35];
   const double x9 = sin_q3*x8;
   const double x11 = pc[37] - 2*x9;
   const double x6 = pc[34], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double x7 = sin_q2_m_q3*x6;
   const double M1_1 = pc[48] + x11 + 2*x3 + 2*x5 + 2*x7;
   const double M_iD1 = 1.0/M1_1;
   const double M1_2 = -x11 - x3 - x5 - x7;
   const double M_L2_1 = M1_2*M_iD1;
   const double x12 = pc[36] - x9;
   const double M1_3 = x12 + x7;
   const double M_L3_1 = M1_3*M_iD1;
   const double friction_fc1 = pc[12], x88 = pc[45], cos_q1 = trig[1], sin_q1 = trig[0];
   const double x40 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[80] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[81] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[82] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[83] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[84] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[85] * state[5];
   const double x90 = pc[15]*q1_del2 + pc[23]*q2_del2 + pc[31]*q3_del2;
   const double x91 = pc[14]*q1_del1 + pc[22]*q2_del1 + pc[30]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x92 = plant_d3*sin_q1_m_q2_p_q3;
   const double x93 = cos_q1_m_q2*plant_l2 - x92;
   const double x44 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x42 = cos_q1_m_q2_p_q3*plant_d3;
   const double x89 = x42 + x44;
   const double x94 = pc[11] + x90*(x40 + x89) + x91*(cos_q1*plant_l1 + x93);
   const double par10 = pc[56], q2dot = state[3], q3dot = state[5];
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
   const double c_1 = cos_q2_m_q3*par10*q1dot*q2dot + cos_q2_m_q3*par10*q2dot*q3dot + pc[52]*x34 + pc[53]*x34 + pc[54]*sin_q2*x27 + pc[55]*sin_q2*x27 - x27*x28 - x28*x29 - x28*x31 - x36;
   const double x41 = pc[44];
   const double x43 = x41*x42;
   const double x45 = pc[46]*sin_q1_m_q2 + x41*x44 + x43;
   const double G_1 = pc[57]*x40 + pc[58]*sin_q1 + x40*x41 + x45;
   const double q1d = ref[0], q1d_dot = ref[3], what1 = state[7];
   const double x64 = -what1;
   const double x65 = -state[6];
   const double x66 = pc[10]*what1 + state[12];
   const double x67 = pc[9]*(-q1d_dot - x64) + pc[8]*(-q1d - x65) - ref[6] + x66;
   const double x68 = -x67;
   const double q2d = ref[1], q2d_dot = ref[4], what2 = state[9];
   const double x69 = -what2;
   const double x70 = -state[8];
   const double x71 = pc[18]*what2 + state[13];
   const double x72 = pc[17]*(-q2d_dot - x69) + pc[16]*(-q2d - x70) - ref[7] + x71;
   const double x73 = -x72;
   const double q3d = ref[2], q3d_dot = ref[5], what3 = state[11];
   const double x74 = -what3;
   const double x75 = -state[10];
   const double x76 = pc[26]*what3 + state[14];
   const double x77 = pc[25]*(-q3d_dot - x74) + pc[24]*(-q3d - x75) - ref[8] + x76;
   const double x78 = -x77;
   const double x15 = pc[38], ctrl_l1 = pc[3], cos_qhat2 = trig[9];
   const double x14 = cos_qhat2*ctrl_l1;
   const double x16 = x14*x15;
   const double x17 = pc[39];
   const double x18 = x14*x17;
   const double sin_qhat3 = trig[10], x22 = pc[41];
   const double x23 = sin_qhat3*x22;
   const double x25 = pc[43] - 2*x23;
   const double x20 = pc[40], cos_qhat3 = trig[11], sin_qhat2 = trig[8];
   const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const double x21 = sin_qhat2_m_qhat3*x20;
   const double Mc1_1 = pc[50] + 2*x16 + 2*x18 + 2*x21 + x25;
   const double Mc1_2 = -x16 - x18 - x21 - x25;
   const double x26 = -x23 + pc[42];
   const double Mc1_3 = x21 + x26;
   const double par17 = pc[63];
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
   const double cc_1 = cos_qhat2_m_qhat3*par17*what1*what2 + cos_qhat2_m_qhat3*par17*what2*what3 + pc[59]*x53 + pc[60]*x53 + pc[61]*sin_qhat2*x46 + pc[62]*sin_qhat2*x46 - x46*x47 - x47*x48 - x47*x50 - x55;
   const double ctrl_g = pc[6], sin_qhat1 = trig[6];
   const double x59 = ctrl_g*sin_qhat1;
   const double x60 = ctrl_l1*x59;
   const double cos_qhat1 = trig[7];
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double x62 = ctrl_g*sin_qhat1_m_qhat2;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const double x61 = cos_qhat1_m_qhat2_p_qhat3*pc[47];
   const double x63 = x15*x62 + x17*x62 + x61;
   const double Gc_1 = pc[4]*x60 + pc[5]*x60 + pc[64]*x59 + x63;
   const double x79 = Gc_1 + Mc1_1*x68 + Mc1_2*x73 + Mc1_3*x78 + cc_1;
   const double x80 = fmin(fmax(x79, pc[65]), pc[13]);
   const double x81 = -x80;
   const double M_y0_1 = -G_1 - c_1 + dist_on*x94 + pc[68]*q1dot - x81 - ((friction_fc1 == 0) ? (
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
   const double M_D3 = pc[49] - M_L3_1*M1_3 - M_L3_2*M_U3_2;
   const double M_iD3 = 1.0/M_D3;
   const double friction_fc3 = pc[28];
   const double x96 = pc[27] + x42*x90 - x91*x92;
   const double x37 = q1dot*q1dot;
   const double x39 = x28*x37;
   const double c_3 = x27*x35 - x33*x35 + x35*x37 + x39;
   const double Mc3_3 = pc[51];
   const double Mc2_3 = -x26;
   const double x56 = what1*what1;
   const double x58 = x47*x56;
   const double cc_3 = x46*x54 - x52*x54 + x54*x56 + x58;
   const double x85 = x61 + Mc1_3*x68 + Mc2_3*x73 + Mc3_3*x78 + cc_3;
   const double x86 = fmin(fmax(x85, pc[67]), pc[29]);
   const double x87 = -x86;
   const double friction_fc2 = pc[20];
   const double x95 = pc[19] - x89*x90 - x91*x93;
   const double x38 = x32*x37;
   const double c_2 = x2*x38 + x36 + x38*x4 - x39;
   const double G_2 = -x45;
   const double x57 = x51*x56;
   const double cc_2 = x15*x57 + x17*x57 + x55 - x58;
   const double Gc_2 = -x63;
   const double x82 = Gc_2 + Mc1_2*x68 + x25*x73 + Mc2_3*x78 + cc_2;
   const double x83 = fmin(fmax(x82, pc[66]), pc[21]);
   const double x84 = -x83;
   const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 + dist_on*x95 + pc[69]*q2dot - x84 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x88)
   ));
   const double M_y0_3 = -x43 - M_L3_1*M_y0_1 - M_L3_2*M_y0_2 - c_3 + dist_on*x96 + pc[70]*q3dot - x87 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x88)
   ));
   const double M_x0_3 = M_iD3*M_y0_3;
   const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
   const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   dx[5] = M_x0_3;
   const double x98 = -state[0] - x65;
   dx[6] = pc[71]*x98 - x64;
   const double hgo_uses_tauhat = pc[7];
   const double excess1 = x79 + x81;
   const double x97 = -excess1;
   const double Mc_iD1 = 1.0/Mc1_1;
   const double Mc_L2_1 = Mc1_2*Mc_iD1;
   const double Mc_L3_1 = Mc1_3*Mc_iD1;
   const double Mc_U3_2 = Mc2_3 - Mc_L3_1*Mc1_2;
   const double Mc_D2 = x25 - Mc_L2_1*Mc1_2;
   const double Mc_iD2 = 1.0/Mc_D2;
   const double Mc_L3_2 = Mc_U3_2*Mc_iD2;
   const double Mc_D3 = Mc3_3 - Mc_L3_1*Mc1_3 - Mc_L3_2*Mc_U3_2;
   const double Mc_iD3 = 1.0/Mc_D3;
   const double excess3 = x85 + x87;
   const double excess2 = x82 + x84;
   const double Mc_y0_2 = -Mc_L2_1*x97 - excess2;
   const double Mc_y0_3 = -Mc_L3_1*x97 - Mc_L3_2*Mc_y0_2 - excess3;
   const double Mc_x0_3 = Mc_iD3*Mc_y0_3;
   const double Mc_x0_2 = -Mc_L3_2*Mc_x0_3 + Mc_iD2*Mc_y0_2;
   const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 - Mc_L3_1*Mc_x0_3 + Mc_iD1*x97;
   dx[7] = Mc_x0_1 + hgo_uses_tauhat*x66 + pc[72]*x98 - x67;
   const double x99 = -state[2] - x70;
   dx[8] = pc[73]*x99 - x69;
   dx[9] = Mc_x0_2 + hgo_uses_tauhat*x71 + pc[74]*x99 - x72;
   const double x100 = -state[4] - x75;
   dx[10] = pc[75]*x100 - x74;
   dx[11] = Mc_x0_3 + hgo_uses_tauhat*x76 + pc[76]*x100 - x77;
   const double par31 = pc[77];
   const double Mc_y1_2 = -Mc_L2_1*x97 - excess2;
   const double Mc_y1_3 = -Mc_L3_1*x97 - Mc_L3_2*Mc_y1_2 - excess3;
   const double Mc_x1_3 = Mc_iD3*Mc_y1_3;
   const double Mc_x1_2 = -Mc_L3_2*Mc_x1_3 + Mc_iD2*Mc_y1_2;
   const double Mc_x1_1 = -Mc_L2_1*Mc_x1_2 - Mc_L3_1*Mc_x1_3 + Mc_iD1*x97;
   dx[12] = par31*x66 + par31*(Mc_x1_1 - x67);
   const double par32 = pc[78];
   dx[13] = par32*x71 + par32*(Mc_x1_2 - x72);
   const double par33 = pc[79];
   dx[14] = par33*x76 + par33*(Mc_x1_3 - x77);
   if (out) {
      out[0] = x80;
      out[1] = x83;
      out[2] = x86;
      out[3] = dist_on*x94;
      out[4] = dist_on*x95;
      out[5] = dist_on*x96;
      out[6] = x66;
      out[7] = x71;
      out[8] = x76;
      out[9] = Mc1_1*x66 + Mc1_2*x71 + Mc1_3*x76;
      out[10] = Mc1_2*x66 + x25*x71 + Mc2_3*x76;
      out[11] = Mc1_3*x66 + Mc2_3*x71 + Mc3_3*x76;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}

/* exo3_do_full_state_momentum_lagrangian's parameter-only values into c[61] (derive/constants.py); c NULL: the count */
int exo3_do_full_state_momentum_lagrangian_constants(const void * params, double * c)
{
   if (!c) return 61;
   const exo3_params *p = (const exo3_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.d[2];
   c[3] = p->ctrl.l[0];
   c[4] = p->ctrl.m[1];
   c[5] = p->ctrl.m[2];
   c[6] = p->ctrl.g;
   c[7] = p->alpha[0];
   c[8] = p->tau_load[0];
   c[9] = p->k[0][0];
   c[10] = p->k[0][1];
   c[11] = p->alpha[1];
   c[12] = p->tau_load[1];
   c[13] = p->k[1][0];
   c[14] = p->k[1][1];
   c[15] = p->alpha[2];
   c[16] = p->tau_load[2];
   c[17] = p->k[2][0];
   c[18] = p->k[2][1];
   c[19] = p->plant.d[1]*p->plant.m[1];
   c[20] = p->plant.l[1]*p->plant.m[2];
   c[21] = p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[22] = p->plant.d[2]*c[20];
   c[23] = p->plant.I[2] + p->plant.m[2]*(p->plant.d[2]*p->plant.d[2]);
   c[24] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]) + p->plant.m[2]*(p->plant.l[1]*p->plant.l[1]) + c[23];
   c[25] = p->ctrl.d[1]*p->ctrl.m[1];
   c[26] = p->ctrl.l[1]*p->ctrl.m[2];
   const double x19 = p->ctrl.d[2]*p->ctrl.m[2];
   c[27] = p->ctrl.l[0]*x19;
   c[28] = p->ctrl.d[2]*c[26];
   c[29] = p->ctrl.I[2] + p->ctrl.m[2]*(p->ctrl.d[2]*p->ctrl.d[2]);
   c[30] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1]) + p->ctrl.m[2]*(p->ctrl.l[1]*p->ctrl.l[1]) + c[29];
   c[31] = p->plant.g*p->plant.m[2];
   c[32] = -p->kd[0];
   c[33] = -p->kp[0];
   c[34] = -p->kd[1];
   c[35] = -p->kp[1];
   c[36] = -p->kd[2];
   c[37] = -p->kp[2];
   c[38] = p->plant.g*c[19];
   c[39] = p->ctrl.g*x19;
   const double x0 = p->plant.l[0]*p->plant.l[0];
   c[40] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*x0 + p->plant.m[2]*x0;
   c[41] = c[23];
   const double x13 = p->ctrl.l[0]*p->ctrl.l[0];
   c[42] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0]) + p->ctrl.m[1]*x13 + p->ctrl.m[2]*x13;
   c[43] = c[29];
   c[44] = -c[19];
   c[45] = -c[20];
   c[46] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[47] = p->plant.l[0]*p->plant.l[1]*p->plant.m[2];
   c[48] = 2*p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[49] = p->plant.g*p->plant.m[1];
   c[50] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[51] = p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   c[52] = p->ctrl.l[0]*p->ctrl.l[1]*p->ctrl.m[2];
   c[53] = 2*p->ctrl.d[2]*p->ctrl.l[0]*p->ctrl.m[2];
   c[54] = p->ctrl.d[0]*p->ctrl.m[0];
   c[55] = p->r[0][0];
   c[56] = p->r[0][1];
   c[57] = p->r[1][0];
   c[58] = p->r[1][1];
   c[59] = p->r[2][0];
   c[60] = p->r[2][1];
   return 61;
}

/* closed loop, beyond the paper: momentum DO, full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, xi1, xi2, xi3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dxi1, dxi2, dxi3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
EXO_HOT void exo3_do_full_state_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double x2 = pc[19], plant_l1 = pc[0], cos_q2 = trig[3];
   const double x1 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double x4 = pc[20];
   const double x5 = x1*x4;
   const double sin_q3 = trig[4], x8 = pc[22];
   const double x9 = sin_q3*x8;
   const double x11 = pc[24] - 2*x9;
   const double x6 = pc[21], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double x7 = sin_q2_m_q3*x6;
   const double M1_1 = pc[40] + x11 + 2*x3 + 2*x5 + 2*x7;
   const double M_iD1 = 1.0/M1_1;
   const double M1_2 = -x11 - x3 - x5 - x7;
   const double M_L2_1 = M1_2*M_iD1;
   const double x12 = pc[23] - x9;
   const double M1_3 = x12 + x7;
   const double M_L3_1 = M1_3*M_iD1;
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x40 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[55] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[56] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[57] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[58] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[59] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[60] * state[5];
   const double x66 = pc[10]*q1_del2 + pc[14]*q2_del2 + pc[18]*q3_del2;
   const double x67 = pc[9]*q1_del1 + pc[13]*q2_del1 + pc[17]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x68 = plant_d3*sin_q1_m_q2_p_q3;
   const double x69 = cos_q1_m_q2*plant_l2 - x68;
   const double x44 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x42 = cos_q1_m_q2_p_q3*plant_d3;
   const double x65 = x42 + x44;
   const double x70 = dist_on*(pc[8] + x66*(x40 + x65) + x67*(cos_q1*plant_l1 + x69));
   const double par16 = pc[48], q2dot = state[3], q3dot = state[5];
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
   const double c_1 = cos_q2_m_q3*par16*q1dot*q2dot + cos_q2_m_q3*par16*q2dot*q3dot + pc[44]*x34 + pc[45]*x34 + pc[46]*sin_q2*x27 + pc[47]*sin_q2*x27 - x27*x28 - x28*x29 - x28*x31 - x36;
   const double x41 = pc[31];
   const double x43 = x41*x42;
   const double x45 = pc[38]*sin_q1_m_q2 + x41*x44 + x43;
   const double G_1 = pc[49]*x40 + pc[50]*sin_q1 + x40*x41 + x45;
   const double ctrl_g = pc[6];
   const double x59 = ctrl_g*sin_q1;
   const double ctrl_l1 = pc[3];
   const double x60 = ctrl_l1*x59;
   const double x15 = pc[25], x17 = pc[26];
   const double x62 = ctrl_g*sin_q1_m_q2;
   const double x61 = cos_q1_m_q2_p_q3*pc[39];
   const double x63 = x15*x62 + x17*x62 + x61;
   const double Gc_1 = pc[4]*x60 + pc[5]*x60 + pc[54]*x59 + x63;
   const double q1d = ref[0], q1d_dot = ref[3];
   const double x71 = pc[32]*(-q1d_dot + q1dot) + pc[33]*(state[0] - q1d) + ref[6];
   const double q2d = ref[1], q2d_dot = ref[4];
   const double x72 = pc[34]*(-q2d_dot + q2dot) + pc[35]*(state[2] - q2d) + ref[7];
   const double q3d = ref[2], q3d_dot = ref[5];
   const double x73 = pc[36]*(-q3d_dot + q3dot) + pc[37]*(state[4] - q3d) + ref[8];
   const double x14 = cos_q2*ctrl_l1;
   const double x16 = x14*x15;
   const double x18 = x14*x17;
   const double x22 = pc[28];
   const double x23 = sin_q3*x22;
   const double x25 = pc[30] - 2*x23;
   const double x20 = pc[27];
   const double x21 = sin_q2_m_q3*x20;
   const double Mc1_1 = pc[42] + 2*x16 + 2*x18 + 2*x21 + x25;
   const double Mc1_2 = -x16 - x18 - x21 - x25;
   const double x26 = -x23 + pc[29];
   const double Mc1_3 = x21 + x26;
   const double x64 = pc[7]*(Mc1_1*q1dot + Mc1_2*q2dot + Mc1_3*q3dot - state[6]);
   const double par21 = pc[53];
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
   const double cc_1 = cos_q2_m_q3*par21*q1dot*q2dot + cos_q2_m_q3*par21*q2dot*q3dot + pc[51]*sin_q2*x27 + pc[52]*sin_q2*x27 - x27*x46 - x29*x46 - x30*x47 - x30*x50 - x30*x51 - x55;
   const double x74 = Mc1_1*x71 + Mc1_2*x72 + Mc1_3*x73 + cc_1 - x64;
   const double x75 = Gc_1 + x74;
   const double M_y0_1 = -G_1 - c_1 + x70 + x75;
   const double M2_3 = -x12;
   const double M_U3_2 = M2_3 - M_L3_1*M1_2;
   const double M_D2 = x11 - M_L2_1*M1_2;
   const double M_iD2 = 1.0/M_D2;
   const double M_L3_2 = M_U3_2*M_iD2;
   const double M_D3 = pc[41] - M_L3_1*M1_3 - M_L3_2*M_U3_2;
   const double M_iD3 = 1.0/M_D3;
   const double x83 = dist_on*(pc[16] + x42*x66 - x67*x68);
   const double x37 = q1dot*q1dot;
   const double x39 = x28*x37;
   const double c_3 = x27*x35 - x33*x35 + x35*x37 + x39;
   const double x78 = dist_on*(pc[12] - x65*x66 - x67*x69);
   const double x38 = x32*x37;
   const double c_2 = x2*x38 + x36 + x38*x4 - x39;
   const double G_2 = -x45;
   const double Gc_2 = -x63;
   const double Mc2_3 = -x26;
   const double x56 = x37*x48;
   const double x57 = x37*x46;
   const double cc_2 = x15*x56 + x17*x56 + x55 - x57;
   const double x76 = pc[11]*(Mc1_2*q1dot + x25*q2dot + Mc2_3*q3dot - state[7]);
   const double x77 = -x76;
   const double x79 = Mc1_2*x71 + x25*x72 + Mc2_3*x73 + cc_2 + x77;
   const double x80 = Gc_2 + x79;
   const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 + x78 + x80;
   const double Mc3_3 = pc[43];
   const double x58 = q1dot*x52;
   const double cc_3 = -2*q2dot*x58 + x27*x52 + x37*x52 + x57;
   const double x81 = pc[15]*(Mc1_3*q1dot + Mc2_3*q2dot + Mc3_3*q3dot - state[8]);
   const double x82 = -x81;
   const double x84 = Mc1_3*x71 + Mc2_3*x72 + Mc3_3*x73 + cc_3 + x82;
   const double x85 = x61 + x84;
   const double M_y0_3 = -x43 - M_L3_1*M_y0_1 - M_L3_2*M_y0_2 - c_3 + x83 + x85;
   const double M_x0_3 = M_iD3*M_y0_3;
   const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
   const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   dx[5] = M_x0_3;
   const double x88 = q1dot*x48;
   const double x89 = x15*x88;
   const double x90 = x17*x88;
   const double x86 = -q2dot*x46 + x47 + x53;
   const double x87 = x50 + x51 + x86;
   const double x91 = q1dot*x46;
   const double x92 = -q2dot*x52 + x58;
   const double x93 = x91 + x92;
   dx[6] = -q1dot*x87 + q2dot*(x53 + x89 + x90 - x91) + q3dot*x93 + x64 + x74;
   dx[7] = q1dot*(x87 - x89 - x90 + x91) - q3dot*x92 - x54 + x76 + x79;
   dx[8] = q1dot*(-x86 - x93) + q2dot*(x53 + x92) + x81 + x84;
   if (out) {
      out[0] = x75;
      out[1] = x80;
      out[2] = x85;
      out[3] = x70;
      out[4] = x78;
      out[5] = x83;
      const double Mc_iD1 = 1.0/Mc1_1;
      const double Mc_L2_1 = Mc1_2*Mc_iD1;
      const double Mc_L3_1 = Mc1_3*Mc_iD1;
      const double Mc_U3_2 = Mc2_3 - Mc_L3_1*Mc1_2;
      const double Mc_D2 = x25 - Mc_L2_1*Mc1_2;
      const double Mc_iD2 = 1.0/Mc_D2;
      const double Mc_L3_2 = Mc_U3_2*Mc_iD2;
      const double Mc_D3 = Mc3_3 - Mc_L3_1*Mc1_3 - Mc_L3_2*Mc_U3_2;
      const double Mc_iD3 = 1.0/Mc_D3;
      const double Mc_y0_2 = -Mc_L2_1*x64 - x77;
      const double Mc_y0_3 = -Mc_L3_1*x64 - Mc_L3_2*Mc_y0_2 - x82;
      const double Mc_x0_3 = Mc_iD3*Mc_y0_3;
      const double Mc_x0_2 = -Mc_L3_2*Mc_x0_3 + Mc_iD2*Mc_y0_2;
      const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 - Mc_L3_1*Mc_x0_3 + Mc_iD1*x64;
      out[6] = Mc_x0_1;
      out[7] = Mc_x0_2;
      out[8] = Mc_x0_3;
      out[9] = x64;
      out[10] = x76;
      out[11] = x81;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}

/* exo3_do_full_state_momentum_lagrangian_x's parameter-only values into c[74] (derive/constants.py); c NULL: the count */
int exo3_do_full_state_momentum_lagrangian_x_constants(const void * params, double * c)
{
   if (!c) return 74;
   const exo3_params *p = (const exo3_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.d[2];
   c[3] = p->ctrl.l[0];
   c[4] = p->ctrl.m[1];
   c[5] = p->ctrl.m[2];
   c[6] = p->ctrl.g;
   c[7] = p->alpha[0];
   c[8] = p->tau_load[0];
   c[9] = p->friction_fc[0];
   c[10] = p->tau_max[0];
   c[11] = p->k[0][0];
   c[12] = p->k[0][1];
   c[13] = p->alpha[1];
   c[14] = p->tau_load[1];
   c[15] = p->friction_fc[1];
   c[16] = p->tau_max[1];
   c[17] = p->k[1][0];
   c[18] = p->k[1][1];
   c[19] = p->alpha[2];
   c[20] = p->tau_load[2];
   c[21] = p->friction_fc[2];
   c[22] = p->tau_max[2];
   c[23] = p->k[2][0];
   c[24] = p->k[2][1];
   c[25] = p->plant.d[1]*p->plant.m[1];
   c[26] = p->plant.l[1]*p->plant.m[2];
   c[27] = p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[28] = p->plant.d[2]*c[26];
   c[29] = p->plant.I[2] + p->plant.m[2]*(p->plant.d[2]*p->plant.d[2]);
   c[30] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]) + p->plant.m[2]*(p->plant.l[1]*p->plant.l[1]) + c[29];
   c[31] = p->ctrl.d[1]*p->ctrl.m[1];
   c[32] = p->ctrl.l[1]*p->ctrl.m[2];
   const double x19 = p->ctrl.d[2]*p->ctrl.m[2];
   c[33] = p->ctrl.l[0]*x19;
   c[34] = p->ctrl.d[2]*c[32];
   c[35] = p->ctrl.I[2] + p->ctrl.m[2]*(p->ctrl.d[2]*p->ctrl.d[2]);
   c[36] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1]) + p->ctrl.m[2]*(p->ctrl.l[1]*p->ctrl.l[1]) + c[35];
   c[37] = p->plant.g*p->plant.m[2];
   c[38] = -p->kd[0];
   c[39] = -p->kp[0];
   c[40] = -p->kd[1];
   c[41] = -p->kp[1];
   c[42] = -p->kd[2];
   c[43] = -p->kp[2];
   c[44] = 1.0/p->friction_eps;
   c[45] = p->plant.g*c[25];
   c[46] = p->ctrl.g*x19;
   const double x0 = p->plant.l[0]*p->plant.l[0];
   c[47] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*x0 + p->plant.m[2]*x0;
   c[48] = c[29];
   const double x13 = p->ctrl.l[0]*p->ctrl.l[0];
   c[49] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0]) + p->ctrl.m[1]*x13 + p->ctrl.m[2]*x13;
   c[50] = c[35];
   c[51] = -c[25];
   c[52] = -c[26];
   c[53] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[54] = p->plant.l[0]*p->plant.l[1]*p->plant.m[2];
   c[55] = 2*p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[56] = p->plant.g*p->plant.m[1];
   c[57] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[58] = p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   c[59] = p->ctrl.l[0]*p->ctrl.l[1]*p->ctrl.m[2];
   c[60] = 2*p->ctrl.d[2]*p->ctrl.l[0]*p->ctrl.m[2];
   c[61] = p->ctrl.d[0]*p->ctrl.m[0];
   c[62] = -p->tau_max[0];
   c[63] = -p->friction_b[0];
   c[64] = -p->tau_max[1];
   c[65] = -p->friction_b[1];
   c[66] = -p->tau_max[2];
   c[67] = -p->friction_b[2];
   c[68] = p->r[0][0];
   c[69] = p->r[0][1];
   c[70] = p->r[1][0];
   c[71] = p->r[1][1];
   c[72] = p->r[2][0];
   c[73] = p->r[2][1];
   return 74;
}

/* closed loop, with plant friction and actuator limit, beyond the paper: momentum DO, full state
 *   in[9]: q1, q1dot, q2, q2dot, q3, q3dot, xi1, xi2, xi3
 *   dx[9]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dxi1, dxi2, dxi3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
EXO_HOT void exo3_do_full_state_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double x2 = pc[25], plant_l1 = pc[0], cos_q2 = trig[3];
   const double x1 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double x4 = pc[26];
   const double x5 = x1*x4;
   const double sin_q3 = trig[4], x8 = pc[28];
   const double x9 = sin_q3*x8;
   const double x11 = pc[30] - 2*x9;
   const double x6 = pc[27], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double x7 = sin_q2_m_q3*x6;
   const double M1_1 = pc[47] + x11 + 2*x3 + 2*x5 + 2*x7;
   const double M_iD1 = 1.0/M1_1;
   const double M1_2 = -x11 - x3 - x5 - x7;
   const double M_L2_1 = M1_2*M_iD1;
   const double x12 = pc[29] - x9;
   const double M1_3 = x12 + x7;
   const double M_L3_1 = M1_3*M_iD1;
   const double friction_fc1 = pc[9], x72 = pc[44], cos_q1 = trig[1], sin_q1 = trig[0];
   const double x40 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[68] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[69] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[70] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[71] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[72] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[73] * state[5];
   const double x74 = pc[12]*q1_del2 + pc[18]*q2_del2 + pc[24]*q3_del2;
   const double x75 = pc[11]*q1_del1 + pc[17]*q2_del1 + pc[23]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x76 = plant_d3*sin_q1_m_q2_p_q3;
   const double x77 = cos_q1_m_q2*plant_l2 - x76;
   const double x44 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x42 = cos_q1_m_q2_p_q3*plant_d3;
   const double x73 = x42 + x44;
   const double x78 = pc[8] + x74*(x40 + x73) + x75*(cos_q1*plant_l1 + x77);
   const double par16 = pc[55], q2dot = state[3], q3dot = state[5];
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
   const double c_1 = cos_q2_m_q3*par16*q1dot*q2dot + cos_q2_m_q3*par16*q2dot*q3dot + pc[51]*x34 + pc[52]*x34 + pc[53]*sin_q2*x27 + pc[54]*sin_q2*x27 - x27*x28 - x28*x29 - x28*x31 - x36;
   const double x41 = pc[37];
   const double x43 = x41*x42;
   const double x45 = pc[45]*sin_q1_m_q2 + x41*x44 + x43;
   const double G_1 = pc[56]*x40 + pc[57]*sin_q1 + x40*x41 + x45;
   const double ctrl_g = pc[6];
   const double x59 = ctrl_g*sin_q1;
   const double ctrl_l1 = pc[3];
   const double x60 = ctrl_l1*x59;
   const double x15 = pc[31], x17 = pc[32];
   const double x62 = ctrl_g*sin_q1_m_q2;
   const double x61 = cos_q1_m_q2_p_q3*pc[46];
   const double x63 = x15*x62 + x17*x62 + x61;
   const double Gc_1 = pc[4]*x60 + pc[5]*x60 + pc[61]*x59 + x63;
   const double q1d = ref[0], q1d_dot = ref[3];
   const double x65 = pc[38]*(-q1d_dot + q1dot) + pc[39]*(state[0] - q1d) + ref[6];
   const double q2d = ref[1], q2d_dot = ref[4];
   const double x66 = pc[40]*(-q2d_dot + q2dot) + pc[41]*(state[2] - q2d) + ref[7];
   const double q3d = ref[2], q3d_dot = ref[5];
   const double x67 = pc[42]*(-q3d_dot + q3dot) + pc[43]*(state[4] - q3d) + ref[8];
   const double x14 = cos_q2*ctrl_l1;
   const double x16 = x14*x15;
   const double x18 = x14*x17;
   const double x22 = pc[34];
   const double x23 = sin_q3*x22;
   const double x25 = pc[36] - 2*x23;
   const double x20 = pc[33];
   const double x21 = sin_q2_m_q3*x20;
   const double Mc1_1 = pc[49] + 2*x16 + 2*x18 + 2*x21 + x25;
   const double Mc1_2 = -x16 - x18 - x21 - x25;
   const double x26 = -x23 + pc[35];
   const double Mc1_3 = x21 + x26;
   const double x64 = pc[7]*(Mc1_1*q1dot + Mc1_2*q2dot + Mc1_3*q3dot - state[6]);
   const double par21 = pc[60];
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
   const double cc_1 = cos_q2_m_q3*par21*q1dot*q2dot + cos_q2_m_q3*par21*q2dot*q3dot + pc[58]*sin_q2*x27 + pc[59]*sin_q2*x27 - x27*x46 - x29*x46 - x30*x47 - x30*x50 - x30*x51 - x55;
   const double x68 = Mc1_1*x65 + Mc1_2*x66 + Mc1_3*x67 + cc_1 - x64;
   const double x69 = Gc_1 + x68;
   const double x70 = fmin(fmax(x69, pc[62]), pc[10]);
   const double x71 = -x70;
   const double M_y0_1 = -G_1 - c_1 + dist_on*x78 + pc[63]*q1dot - x71 - ((friction_fc1 == 0) ? (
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
   const double M_D3 = pc[48] - M_L3_1*M1_3 - M_L3_2*M_U3_2;
   const double M_iD3 = 1.0/M_D3;
   const double friction_fc3 = pc[21];
   const double x92 = pc[20] + x42*x74 - x75*x76;
   const double x37 = q1dot*q1dot;
   const double x39 = x28*x37;
   const double c_3 = x27*x35 - x33*x35 + x35*x37 + x39;
   const double friction_fc2 = pc[15];
   const double x85 = pc[14] - x73*x74 - x75*x77;
   const double x38 = x32*x37;
   const double c_2 = x2*x38 + x36 + x38*x4 - x39;
   const double G_2 = -x45;
   const double Gc_2 = -x63;
   const double Mc2_3 = -x26;
   const double x56 = x37*x48;
   const double x57 = x37*x46;
   const double cc_2 = x15*x56 + x17*x56 + x55 - x57;
   const double x79 = pc[13]*(Mc1_2*q1dot + x25*q2dot + Mc2_3*q3dot - state[7]);
   const double x80 = -x79;
   const double x81 = Mc1_2*x65 + x25*x66 + Mc2_3*x67 + cc_2 + x80;
   const double x82 = Gc_2 + x81;
   const double x83 = fmin(fmax(x82, pc[64]), pc[16]);
   const double x84 = -x83;
   const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 + dist_on*x85 + pc[65]*q2dot - x84 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x72)
   ));
   const double Mc3_3 = pc[50];
   const double x58 = q1dot*x52;
   const double cc_3 = -2*q2dot*x58 + x27*x52 + x37*x52 + x57;
   const double x86 = pc[19]*(Mc1_3*q1dot + Mc2_3*q2dot + Mc3_3*q3dot - state[8]);
   const double x87 = -x86;
   const double x88 = Mc1_3*x65 + Mc2_3*x66 + Mc3_3*x67 + cc_3 + x87;
   const double x89 = x61 + x88;
   const double x90 = fmin(fmax(x89, pc[66]), pc[22]);
   const double x91 = -x90;
   const double M_y0_3 = -x43 - M_L3_1*M_y0_1 - M_L3_2*M_y0_2 - c_3 + dist_on*x92 + pc[67]*q3dot - x91 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x72)
   ));
   const double M_x0_3 = M_iD3*M_y0_3;
   const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
   const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   dx[5] = M_x0_3;
   const double x95 = q1dot*x48;
   const double x96 = x15*x95;
   const double x97 = x17*x95;
   const double x93 = -q2dot*x46 + x47 + x53;
   const double x94 = x50 + x51 + x93;
   const double x98 = q1dot*x46;
   const double x99 = -q2dot*x52 + x58;
   const double x100 = x98 + x99;
   const double excess1 = x69 + x71;
   dx[6] = -excess1 - q1dot*x94 + q2dot*(x53 + x96 + x97 - x98) + q3dot*x100 + x64 + x68;
   const double excess2 = x82 + x84;
   dx[7] = -excess2 + q1dot*(x94 - x96 - x97 + x98) - q3dot*x99 - x54 + x79 + x81;
   const double excess3 = x89 + x91;
   dx[8] = -excess3 + q1dot*(-x100 - x93) + q2dot*(x53 + x99) + x86 + x88;
   if (out) {
      out[0] = x70;
      out[1] = x83;
      out[2] = x90;
      out[3] = dist_on*x78;
      out[4] = dist_on*x85;
      out[5] = dist_on*x92;
      const double Mc_iD1 = 1.0/Mc1_1;
      const double Mc_L2_1 = Mc1_2*Mc_iD1;
      const double Mc_L3_1 = Mc1_3*Mc_iD1;
      const double Mc_U3_2 = Mc2_3 - Mc_L3_1*Mc1_2;
      const double Mc_D2 = x25 - Mc_L2_1*Mc1_2;
      const double Mc_iD2 = 1.0/Mc_D2;
      const double Mc_L3_2 = Mc_U3_2*Mc_iD2;
      const double Mc_D3 = Mc3_3 - Mc_L3_1*Mc1_3 - Mc_L3_2*Mc_U3_2;
      const double Mc_iD3 = 1.0/Mc_D3;
      const double Mc_y0_2 = -Mc_L2_1*x64 - x80;
      const double Mc_y0_3 = -Mc_L3_1*x64 - Mc_L3_2*Mc_y0_2 - x87;
      const double Mc_x0_3 = Mc_iD3*Mc_y0_3;
      const double Mc_x0_2 = -Mc_L3_2*Mc_x0_3 + Mc_iD2*Mc_y0_2;
      const double Mc_x0_1 = -Mc_L2_1*Mc_x0_2 - Mc_L3_1*Mc_x0_3 + Mc_iD1*x64;
      out[6] = Mc_x0_1;
      out[7] = Mc_x0_2;
      out[8] = Mc_x0_3;
      out[9] = x64;
      out[10] = x79;
      out[11] = x86;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}

/* exo3_hgo_do_momentum_lagrangian's parameter-only values into c[68] (derive/constants.py); c NULL: the count */
int exo3_hgo_do_momentum_lagrangian_constants(const void * params, double * c)
{
   if (!c) return 68;
   const exo3_params *p = (const exo3_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.d[2];
   c[3] = p->ctrl.l[0];
   c[4] = p->ctrl.m[1];
   c[5] = p->ctrl.m[2];
   c[6] = p->ctrl.g;
   c[7] = p->hgo_uses_tauhat;
   c[8] = p->kp[0];
   c[9] = p->kd[0];
   c[10] = p->alpha[0];
   c[11] = p->tau_load[0];
   c[12] = p->k[0][0];
   c[13] = p->k[0][1];
   c[14] = p->kp[1];
   c[15] = p->kd[1];
   c[16] = p->alpha[1];
   c[17] = p->tau_load[1];
   c[18] = p->k[1][0];
   c[19] = p->k[1][1];
   c[20] = p->kp[2];
   c[21] = p->kd[2];
   c[22] = p->alpha[2];
   c[23] = p->tau_load[2];
   c[24] = p->k[2][0];
   c[25] = p->k[2][1];
   c[26] = p->plant.d[1]*p->plant.m[1];
   c[27] = p->plant.l[1]*p->plant.m[2];
   c[28] = p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[29] = p->plant.d[2]*c[27];
   c[30] = p->plant.I[2] + p->plant.m[2]*(p->plant.d[2]*p->plant.d[2]);
   c[31] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]) + p->plant.m[2]*(p->plant.l[1]*p->plant.l[1]) + c[30];
   c[32] = p->ctrl.d[1]*p->ctrl.m[1];
   c[33] = p->ctrl.l[1]*p->ctrl.m[2];
   const double x19 = p->ctrl.d[2]*p->ctrl.m[2];
   c[34] = p->ctrl.l[0]*x19;
   c[35] = p->ctrl.d[2]*c[33];
   c[36] = p->ctrl.I[2] + p->ctrl.m[2]*(p->ctrl.d[2]*p->ctrl.d[2]);
   c[37] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1]) + p->ctrl.m[2]*(p->ctrl.l[1]*p->ctrl.l[1]) + c[36];
   c[38] = p->plant.g*p->plant.m[2];
   c[39] = p->plant.g*c[26];
   c[40] = p->ctrl.g*x19;
   const double x0 = p->plant.l[0]*p->plant.l[0];
   c[41] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*x0 + p->plant.m[2]*x0;
   c[42] = c[30];
   const double x13 = p->ctrl.l[0]*p->ctrl.l[0];
   c[43] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0]) + p->ctrl.m[1]*x13 + p->ctrl.m[2]*x13;
   c[44] = c[36];
   c[45] = -c[26];
   c[46] = -c[27];
   c[47] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[48] = p->plant.l[0]*p->plant.l[1]*p->plant.m[2];
   c[49] = 2*p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[50] = p->plant.g*p->plant.m[1];
   c[51] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[52] = p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   c[53] = p->ctrl.l[0]*p->ctrl.l[1]*p->ctrl.m[2];
   c[54] = 2*p->ctrl.d[2]*p->ctrl.l[0]*p->ctrl.m[2];
   c[55] = p->ctrl.d[0]*p->ctrl.m[0];
   c[56] = -2*p->theta[0];
   c[57] = -(p->theta[0]*p->theta[0]);
   c[58] = -2*p->theta[1];
   c[59] = -(p->theta[1]*p->theta[1]);
   c[60] = -2*p->theta[2];
   c[61] = -(p->theta[2]*p->theta[2]);
   c[62] = p->r[0][0];
   c[63] = p->r[0][1];
   c[64] = p->r[1][0];
   c[65] = p->r[1][1];
   c[66] = p->r[2][0];
   c[67] = p->r[2][1];
   return 68;
}

/* closed loop, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, xi1, xi2, xi3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dxi1, dxi2, dxi3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
EXO_HOT void exo3_hgo_do_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double x2 = pc[26], plant_l1 = pc[0], cos_q2 = trig[3];
   const double x1 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double x4 = pc[27];
   const double x5 = x1*x4;
   const double sin_q3 = trig[4], x8 = pc[29];
   const double x9 = sin_q3*x8;
   const double x11 = pc[31] - 2*x9;
   const double x6 = pc[28], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double x7 = sin_q2_m_q3*x6;
   const double M1_1 = pc[41] + x11 + 2*x3 + 2*x5 + 2*x7;
   const double M_iD1 = 1.0/M1_1;
   const double M1_2 = -x11 - x3 - x5 - x7;
   const double M_L2_1 = M1_2*M_iD1;
   const double x12 = pc[30] - x9;
   const double M1_3 = x12 + x7;
   const double M_L3_1 = M1_3*M_iD1;
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x40 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[62] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[63] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[64] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[65] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[66] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[67] * state[5];
   const double x70 = pc[13]*q1_del2 + pc[19]*q2_del2 + pc[25]*q3_del2;
   const double x71 = pc[12]*q1_del1 + pc[18]*q2_del1 + pc[24]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x72 = plant_d3*sin_q1_m_q2_p_q3;
   const double x73 = cos_q1_m_q2*plant_l2 - x72;
   const double x44 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x42 = cos_q1_m_q2_p_q3*plant_d3;
   const double x69 = x42 + x44;
   const double x74 = dist_on*(pc[11] + x70*(x40 + x69) + x71*(cos_q1*plant_l1 + x73));
   const double par10 = pc[49], q2dot = state[3], q3dot = state[5];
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
   const double c_1 = cos_q2_m_q3*par10*q1dot*q2dot + cos_q2_m_q3*par10*q2dot*q3dot + pc[45]*x34 + pc[46]*x34 + pc[47]*sin_q2*x27 + pc[48]*sin_q2*x27 - x27*x28 - x28*x29 - x28*x31 - x36;
   const double x41 = pc[38];
   const double x43 = x41*x42;
   const double x45 = pc[39]*sin_q1_m_q2 + x41*x44 + x43;
   const double G_1 = pc[50]*x40 + pc[51]*sin_q1 + x40*x41 + x45;
   const double ctrl_g = pc[6], sin_qhat1 = trig[6];
   const double x63 = ctrl_g*sin_qhat1;
   const double ctrl_l1 = pc[3];
   const double x64 = ctrl_l1*x63;
   const double x15 = pc[32], x17 = pc[33], cos_qhat1 = trig[7], cos_qhat2 = trig[9], sin_qhat2 = trig[8];
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double x66 = ctrl_g*sin_qhat1_m_qhat2;
   const double cos_qhat3 = trig[11], sin_qhat3 = trig[10];
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const double x65 = cos_qhat1_m_qhat2_p_qhat3*pc[40];
   const double x67 = x15*x66 + x17*x66 + x65;
   const double Gc_1 = pc[4]*x64 + pc[5]*x64 + pc[55]*x63 + x67;
   const double q1d_ddot = ref[6], q1d_dot = ref[3], what1 = state[7];
   const double x76 = -what1;
   const double x77 = pc[9]*(-q1d_dot - x76);
   const double q1d = ref[0];
   const double x78 = -state[6];
   const double x79 = pc[8]*(-q1d - x78);
   const double x80 = q1d_ddot - x77 - x79;
   const double q2d_ddot = ref[7], q2d_dot = ref[4], what2 = state[9];
   const double x81 = -what2;
   const double x82 = pc[15]*(-q2d_dot - x81);
   const double q2d = ref[1];
   const double x83 = -state[8];
   const double x84 = pc[14]*(-q2d - x83);
   const double x85 = q2d_ddot - x82 - x84;
   const double q3d_ddot = ref[8], q3d_dot = ref[5], what3 = state[11];
   const double x86 = -what3;
   const double x87 = pc[21]*(-q3d_dot - x86);
   const double q3d = ref[2];
   const double x88 = -state[10];
   const double x89 = pc[20]*(-q3d - x88);
   const double x90 = q3d_ddot - x87 - x89;
   const double x14 = cos_qhat2*ctrl_l1;
   const double x16 = x14*x15;
   const double x18 = x14*x17;
   const double x22 = pc[35];
   const double x23 = sin_qhat3*x22;
   const double x25 = pc[37] - 2*x23;
   const double x20 = pc[34];
   const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const double x21 = sin_qhat2_m_qhat3*x20;
   const double Mc1_1 = pc[43] + 2*x16 + 2*x18 + 2*x21 + x25;
   const double Mc1_2 = -x16 - x18 - x21 - x25;
   const double x26 = -x23 + pc[36];
   const double Mc1_3 = x21 + x26;
   const double par15 = pc[54];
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
   const double cc_1 = cos_qhat2_m_qhat3*par15*what1*what2 + cos_qhat2_m_qhat3*par15*what2*what3 + pc[52]*sin_qhat2*x46 + pc[53]*sin_qhat2*x46 - x46*x47 - x47*x48 - x49*x50 - x50*x53 - x50*x54 - x58;
   const double x68 = pc[10]*(Mc1_1*what1 + Mc1_2*what2 + Mc1_3*what3 - state[12]);
   const double x75 = -x68;
   const double x91 = Mc1_1*x80 + Mc1_2*x85 + Mc1_3*x90 + cc_1 + x75;
   const double x92 = Gc_1 + x91;
   const double M_y0_1 = -G_1 - c_1 + x74 + x92;
   const double M2_3 = -x12;
   const double M_U3_2 = M2_3 - M_L3_1*M1_2;
   const double M_D2 = x11 - M_L2_1*M1_2;
   const double M_iD2 = 1.0/M_D2;
   const double M_L3_2 = M_U3_2*M_iD2;
   const double M_D3 = pc[42] - M_L3_1*M1_3 - M_L3_2*M_U3_2;
   const double M_iD3 = 1.0/M_D3;
   const double x100 = dist_on*(pc[23] + x42*x70 - x71*x72);
   const double x37 = q1dot*q1dot;
   const double x39 = x28*x37;
   const double c_3 = x27*x35 - x33*x35 + x35*x37 + x39;
   const double x95 = dist_on*(pc[17] - x69*x70 - x71*x73);
   const double x38 = x32*x37;
   const double c_2 = x2*x38 + x36 + x38*x4 - x39;
   const double G_2 = -x45;
   const double Gc_2 = -x67;
   const double Mc2_3 = -x26;
   const double x59 = what1*what1;
   const double x60 = x51*x59;
   const double x61 = x47*x59;
   const double cc_2 = x15*x60 + x17*x60 + x58 - x61;
   const double x93 = pc[16]*(Mc1_2*what1 + x25*what2 + Mc2_3*what3 - state[13]);
   const double x94 = -x93;
   const double x96 = Mc1_2*x80 + x25*x85 + Mc2_3*x90 + cc_2 + x94;
   const double x97 = Gc_2 + x96;
   const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 + x95 + x97;
   const double Mc3_3 = pc[44];
   const double x62 = what1*x55;
   const double cc_3 = -2*what2*x62 + x46*x55 + x55*x59 + x61;
   const double x98 = pc[22]*(Mc1_3*what1 + Mc2_3*what2 + Mc3_3*what3 - state[14]);
   const double x99 = -x98;
   const double x101 = Mc1_3*x80 + Mc2_3*x85 + Mc3_3*x90 + cc_3 + x99;
   const double x102 = x65 + x101;
   const double M_y0_3 = -x43 - M_L3_1*M_y0_1 - M_L3_2*M_y0_2 - c_3 + x100 + x102;
   const double M_x0_3 = M_iD3*M_y0_3;
   const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
   const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   dx[5] = M_x0_3;
   const double x103 = -state[0] - x78;
   dx[6] = pc[56]*x103 - x76;
   const double hgo_uses_tauhat = pc[7];
   const double Mc_iD1 = 1.0/Mc1_1;
   const double Mc_L2_1 = Mc1_2*Mc_iD1;
   const double Mc_L3_1 = Mc1_3*Mc_iD1;
   const double Mc_U3_2 = Mc2_3 - Mc_L3_1*Mc1_2;
   const double Mc_D2 = x25 - Mc_L2_1*Mc1_2;
   const double Mc_iD2 = 1.0/Mc_D2;
   const double Mc_L3_2 = Mc_U3_2*Mc_iD2;
   const double Mc_D3 = Mc3_3 - Mc_L3_1*Mc1_3 - Mc_L3_2*Mc_U3_2;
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
   dx[7] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + pc[57]*x103 + q1d_ddot - x77 - x79;
   const double x104 = -state[2] - x83;
   dx[8] = pc[58]*x104 - x81;
   dx[9] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + pc[59]*x104 + q2d_ddot - x82 - x84;
   const double x105 = -state[4] - x88;
   dx[10] = pc[60]*x105 - x86;
   dx[11] = Mc_x0_3*hgo_uses_tauhat + Mc_x1_3 + pc[61]*x105 + q3d_ddot - x87 - x89;
   const double x108 = what1*x51;
   const double x109 = x108*x15;
   const double x110 = x108*x17;
   const double x106 = -what2*x47 + x49 + x56;
   const double x107 = x106 + x53 + x54;
   const double x111 = what1*x47;
   const double x112 = -what2*x55 + x62;
   const double x113 = x111 + x112;
   dx[12] = -what1*x107 + what2*(x109 + x110 - x111 + x56) + what3*x113 + x68 + x91;
   dx[13] = what1*(x107 - x109 - x110 + x111) - what3*x112 - x57 + x93 + x96;
   dx[14] = what1*(-x106 - x113) + what2*(x112 + x56) + x101 + x98;
   if (out) {
      out[0] = x92;
      out[1] = x97;
      out[2] = x102;
      out[3] = x74;
      out[4] = x95;
      out[5] = x100;
      out[6] = Mc_x0_1;
      out[7] = Mc_x0_2;
      out[8] = Mc_x0_3;
      out[9] = x68;
      out[10] = x93;
      out[11] = x98;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}

/* exo3_hgo_do_momentum_lagrangian_x's parameter-only values into c[81] (derive/constants.py); c NULL: the count */
int exo3_hgo_do_momentum_lagrangian_x_constants(const void * params, double * c)
{
   if (!c) return 81;
   const exo3_params *p = (const exo3_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.d[2];
   c[3] = p->ctrl.l[0];
   c[4] = p->ctrl.m[1];
   c[5] = p->ctrl.m[2];
   c[6] = p->ctrl.g;
   c[7] = p->hgo_uses_tauhat;
   c[8] = p->kp[0];
   c[9] = p->kd[0];
   c[10] = p->alpha[0];
   c[11] = p->tau_load[0];
   c[12] = p->friction_fc[0];
   c[13] = p->tau_max[0];
   c[14] = p->k[0][0];
   c[15] = p->k[0][1];
   c[16] = p->kp[1];
   c[17] = p->kd[1];
   c[18] = p->alpha[1];
   c[19] = p->tau_load[1];
   c[20] = p->friction_fc[1];
   c[21] = p->tau_max[1];
   c[22] = p->k[1][0];
   c[23] = p->k[1][1];
   c[24] = p->kp[2];
   c[25] = p->kd[2];
   c[26] = p->alpha[2];
   c[27] = p->tau_load[2];
   c[28] = p->friction_fc[2];
   c[29] = p->tau_max[2];
   c[30] = p->k[2][0];
   c[31] = p->k[2][1];
   c[32] = p->plant.d[1]*p->plant.m[1];
   c[33] = p->plant.l[1]*p->plant.m[2];
   c[34] = p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[35] = p->plant.d[2]*c[33];
   c[36] = p->plant.I[2] + p->plant.m[2]*(p->plant.d[2]*p->plant.d[2]);
   c[37] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]) + p->plant.m[2]*(p->plant.l[1]*p->plant.l[1]) + c[36];
   c[38] = p->ctrl.d[1]*p->ctrl.m[1];
   c[39] = p->ctrl.l[1]*p->ctrl.m[2];
   const double x19 = p->ctrl.d[2]*p->ctrl.m[2];
   c[40] = p->ctrl.l[0]*x19;
   c[41] = p->ctrl.d[2]*c[39];
   c[42] = p->ctrl.I[2] + p->ctrl.m[2]*(p->ctrl.d[2]*p->ctrl.d[2]);
   c[43] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1]) + p->ctrl.m[2]*(p->ctrl.l[1]*p->ctrl.l[1]) + c[42];
   c[44] = p->plant.g*p->plant.m[2];
   c[45] = 1.0/p->friction_eps;
   c[46] = p->plant.g*c[32];
   c[47] = p->ctrl.g*x19;
   const double x0 = p->plant.l[0]*p->plant.l[0];
   c[48] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*x0 + p->plant.m[2]*x0;
   c[49] = c[36];
   const double x13 = p->ctrl.l[0]*p->ctrl.l[0];
   c[50] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0]) + p->ctrl.m[1]*x13 + p->ctrl.m[2]*x13;
   c[51] = c[42];
   c[52] = -c[32];
   c[53] = -c[33];
   c[54] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[55] = p->plant.l[0]*p->plant.l[1]*p->plant.m[2];
   c[56] = 2*p->plant.d[2]*p->plant.l[0]*p->plant.m[2];
   c[57] = p->plant.g*p->plant.m[1];
   c[58] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[59] = p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   c[60] = p->ctrl.l[0]*p->ctrl.l[1]*p->ctrl.m[2];
   c[61] = 2*p->ctrl.d[2]*p->ctrl.l[0]*p->ctrl.m[2];
   c[62] = p->ctrl.d[0]*p->ctrl.m[0];
   c[63] = -p->tau_max[0];
   c[64] = -p->friction_b[0];
   c[65] = -p->tau_max[1];
   c[66] = -p->friction_b[1];
   c[67] = -p->tau_max[2];
   c[68] = -p->friction_b[2];
   c[69] = -2*p->theta[0];
   c[70] = -(p->theta[0]*p->theta[0]);
   c[71] = -2*p->theta[1];
   c[72] = -(p->theta[1]*p->theta[1]);
   c[73] = -2*p->theta[2];
   c[74] = -(p->theta[2]*p->theta[2]);
   c[75] = p->r[0][0];
   c[76] = p->r[0][1];
   c[77] = p->r[1][0];
   c[78] = p->r[1][1];
   c[79] = p->r[2][0];
   c[80] = p->r[2][1];
   return 81;
}

/* closed loop, with plant friction and actuator limit, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[15]: q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, xi1, xi2, xi3
 *   dx[15]: dq1, dq1dot, dq2, dq2dot, dq3, dq3dot, dqhat1, dwhat1, dqhat2, dwhat2, dqhat3, dwhat3, dxi1, dxi2, dxi3
 *   out[18] (optional, NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot
 */
EXO_HOT void exo3_hgo_do_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double x2 = pc[32], plant_l1 = pc[0], cos_q2 = trig[3];
   const double x1 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double x4 = pc[33];
   const double x5 = x1*x4;
   const double sin_q3 = trig[4], x8 = pc[35];
   const double x9 = sin_q3*x8;
   const double x11 = pc[37] - 2*x9;
   const double x6 = pc[34], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double x7 = sin_q2_m_q3*x6;
   const double M1_1 = pc[48] + x11 + 2*x3 + 2*x5 + 2*x7;
   const double M_iD1 = 1.0/M1_1;
   const double M1_2 = -x11 - x3 - x5 - x7;
   const double M_L2_1 = M1_2*M_iD1;
   const double x12 = pc[36] - x9;
   const double M1_3 = x12 + x7;
   const double M_L3_1 = M1_3*M_iD1;
   const double friction_fc1 = pc[12], x88 = pc[45], cos_q1 = trig[1], sin_q1 = trig[0];
   const double x40 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[75] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[76] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[77] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[78] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[79] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[80] * state[5];
   const double x90 = pc[15]*q1_del2 + pc[23]*q2_del2 + pc[31]*q3_del2;
   const double x91 = pc[14]*q1_del1 + pc[22]*q2_del1 + pc[30]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x92 = plant_d3*sin_q1_m_q2_p_q3;
   const double x93 = cos_q1_m_q2*plant_l2 - x92;
   const double x44 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x42 = cos_q1_m_q2_p_q3*plant_d3;
   const double x89 = x42 + x44;
   const double x94 = pc[11] + x90*(x40 + x89) + x91*(cos_q1*plant_l1 + x93);
   const double par10 = pc[56], q2dot = state[3], q3dot = state[5];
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
   const double c_1 = cos_q2_m_q3*par10*q1dot*q2dot + cos_q2_m_q3*par10*q2dot*q3dot + pc[52]*x34 + pc[53]*x34 + pc[54]*sin_q2*x27 + pc[55]*sin_q2*x27 - x27*x28 - x28*x29 - x28*x31 - x36;
   const double x41 = pc[44];
   const double x43 = x41*x42;
   const double x45 = pc[46]*sin_q1_m_q2 + x41*x44 + x43;
   const double G_1 = pc[57]*x40 + pc[58]*sin_q1 + x40*x41 + x45;
   const double ctrl_g = pc[6], sin_qhat1 = trig[6];
   const double x63 = ctrl_g*sin_qhat1;
   const double ctrl_l1 = pc[3];
   const double x64 = ctrl_l1*x63;
   const double x15 = pc[38], x17 = pc[39], cos_qhat1 = trig[7], cos_qhat2 = trig[9], sin_qhat2 = trig[8];
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double x66 = ctrl_g*sin_qhat1_m_qhat2;
   const double cos_qhat3 = trig[11], sin_qhat3 = trig[10];
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const double x65 = cos_qhat1_m_qhat2_p_qhat3*pc[47];
   const double x67 = x15*x66 + x17*x66 + x65;
   const double Gc_1 = pc[4]*x64 + pc[5]*x64 + pc[62]*x63 + x67;
   const double q1d_ddot = ref[6], q1d_dot = ref[3], what1 = state[7];
   const double x69 = -what1;
   const double x70 = pc[9]*(-q1d_dot - x69);
   const double q1d = ref[0];
   const double x71 = -state[6];
   const double x72 = pc[8]*(-q1d - x71);
   const double x73 = q1d_ddot - x70 - x72;
   const double q2d_ddot = ref[7], q2d_dot = ref[4], what2 = state[9];
   const double x74 = -what2;
   const double x75 = pc[17]*(-q2d_dot - x74);
   const double q2d = ref[1];
   const double x76 = -state[8];
   const double x77 = pc[16]*(-q2d - x76);
   const double x78 = q2d_ddot - x75 - x77;
   const double q3d_ddot = ref[8], q3d_dot = ref[5], what3 = state[11];
   const double x79 = -what3;
   const double x80 = pc[25]*(-q3d_dot - x79);
   const double q3d = ref[2];
   const double x81 = -state[10];
   const double x82 = pc[24]*(-q3d - x81);
   const double x83 = q3d_ddot - x80 - x82;
   const double x14 = cos_qhat2*ctrl_l1;
   const double x16 = x14*x15;
   const double x18 = x14*x17;
   const double x22 = pc[41];
   const double x23 = sin_qhat3*x22;
   const double x25 = pc[43] - 2*x23;
   const double x20 = pc[40];
   const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const double x21 = sin_qhat2_m_qhat3*x20;
   const double Mc1_1 = pc[50] + 2*x16 + 2*x18 + 2*x21 + x25;
   const double Mc1_2 = -x16 - x18 - x21 - x25;
   const double x26 = -x23 + pc[42];
   const double Mc1_3 = x21 + x26;
   const double x68 = pc[10]*(Mc1_1*what1 + Mc1_2*what2 + Mc1_3*what3 - state[12]);
   const double par15 = pc[61];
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
   const double cc_1 = cos_qhat2_m_qhat3*par15*what1*what2 + cos_qhat2_m_qhat3*par15*what2*what3 + pc[59]*sin_qhat2*x46 + pc[60]*sin_qhat2*x46 - x46*x47 - x47*x48 - x49*x50 - x50*x53 - x50*x54 - x58;
   const double x84 = Mc1_1*x73 + Mc1_2*x78 + Mc1_3*x83 + cc_1 - x68;
   const double x85 = Gc_1 + x84;
   const double x86 = fmin(fmax(x85, pc[63]), pc[13]);
   const double x87 = -x86;
   const double M_y0_1 = -G_1 - c_1 + dist_on*x94 + pc[64]*q1dot - x87 - ((friction_fc1 == 0) ? (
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
   const double M_D3 = pc[49] - M_L3_1*M1_3 - M_L3_2*M_U3_2;
   const double M_iD3 = 1.0/M_D3;
   const double friction_fc3 = pc[28];
   const double x108 = pc[27] + x42*x90 - x91*x92;
   const double x37 = q1dot*q1dot;
   const double x39 = x28*x37;
   const double c_3 = x27*x35 - x33*x35 + x35*x37 + x39;
   const double friction_fc2 = pc[20];
   const double x101 = pc[19] - x89*x90 - x91*x93;
   const double x38 = x32*x37;
   const double c_2 = x2*x38 + x36 + x38*x4 - x39;
   const double G_2 = -x45;
   const double Gc_2 = -x67;
   const double Mc2_3 = -x26;
   const double x59 = what1*what1;
   const double x60 = x51*x59;
   const double x61 = x47*x59;
   const double cc_2 = x15*x60 + x17*x60 + x58 - x61;
   const double x95 = pc[18]*(Mc1_2*what1 + x25*what2 + Mc2_3*what3 - state[13]);
   const double x96 = -x95;
   const double x97 = Mc1_2*x73 + x25*x78 + Mc2_3*x83 + cc_2 + x96;
   const double x98 = Gc_2 + x97;
   const double x99 = fmin(fmax(x98, pc[65]), pc[21]);
   const double x100 = -x99;
   const double M_y0_2 = -G_2 - M_L2_1*M_y0_1 - c_2 + dist_on*x101 + pc[66]*q2dot - x100 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x88)
   ));
   const double Mc3_3 = pc[51];
   const double x62 = what1*x55;
   const double cc_3 = -2*what2*x62 + x46*x55 + x55*x59 + x61;
   const double x102 = pc[26]*(Mc1_3*what1 + Mc2_3*what2 + Mc3_3*what3 - state[14]);
   const double x103 = -x102;
   const double x104 = Mc1_3*x73 + Mc2_3*x78 + Mc3_3*x83 + cc_3 + x103;
   const double x105 = x65 + x104;
   const double x106 = fmin(fmax(x105, pc[67]), pc[29]);
   const double x107 = -x106;
   const double M_y0_3 = -x43 - M_L3_1*M_y0_1 - M_L3_2*M_y0_2 - c_3 + dist_on*x108 + pc[68]*q3dot - x107 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x88)
   ));
   const double M_x0_3 = M_iD3*M_y0_3;
   const double M_x0_2 = -M_L3_2*M_x0_3 + M_iD2*M_y0_2;
   const double M_x0_1 = -M_L2_1*M_x0_2 - M_L3_1*M_x0_3 + M_iD1*M_y0_1;
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   dx[5] = M_x0_3;
   const double x109 = -state[0] - x71;
   dx[6] = pc[69]*x109 - x69;
   const double hgo_uses_tauhat = pc[7];
   const double Mc_iD1 = 1.0/Mc1_1;
   const double Mc_L2_1 = Mc1_2*Mc_iD1;
   const double Mc_L3_1 = Mc1_3*Mc_iD1;
   const double Mc_U3_2 = Mc2_3 - Mc_L3_1*Mc1_2;
   const double Mc_D2 = x25 - Mc_L2_1*Mc1_2;
   const double Mc_iD2 = 1.0/Mc_D2;
   const double Mc_L3_2 = Mc_U3_2*Mc_iD2;
   const double Mc_D3 = Mc3_3 - Mc_L3_1*Mc1_3 - Mc_L3_2*Mc_U3_2;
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
   dx[7] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + pc[70]*x109 + q1d_ddot - x70 - x72;
   const double x110 = -state[2] - x76;
   dx[8] = pc[71]*x110 - x74;
   dx[9] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + pc[72]*x110 + q2d_ddot - x75 - x77;
   const double x111 = -state[4] - x81;
   dx[10] = pc[73]*x111 - x79;
   dx[11] = Mc_x0_3*hgo_uses_tauhat + Mc_x1_3 + pc[74]*x111 + q3d_ddot - x80 - x82;
   const double x114 = what1*x51;
   const double x115 = x114*x15;
   const double x116 = x114*x17;
   const double x112 = -what2*x47 + x49 + x56;
   const double x113 = x112 + x53 + x54;
   const double x117 = what1*x47;
   const double x118 = -what2*x55 + x62;
   const double x119 = x117 + x118;
   dx[12] = -excess1 - what1*x113 + what2*(x115 + x116 - x117 + x56) + what3*x119 + x68 + x84;
   dx[13] = -excess2 + what1*(x113 - x115 - x116 + x117) - what3*x118 - x57 + x95 + x97;
   dx[14] = -excess3 + what1*(-x112 - x119) + what2*(x118 + x56) + x102 + x104;
   if (out) {
      out[0] = x86;
      out[1] = x99;
      out[2] = x106;
      out[3] = dist_on*x94;
      out[4] = dist_on*x101;
      out[5] = dist_on*x108;
      out[6] = Mc_x0_1;
      out[7] = Mc_x0_2;
      out[8] = Mc_x0_3;
      out[9] = x68;
      out[10] = x95;
      out[11] = x102;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}
