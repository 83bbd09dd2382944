/* Model exo2 (hip and knee, the paper's leg (Table 1)) of exo2.toml: model kernels and closed loops.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#include <math.h>

#include "exo2_kernels.h"

/* inertia matrix M(q), row-major (eq. 1-2)
 *   in[2]: q1, q2
 *   out[4]: M11, M12, M21, M22
 */
void exo2_lagrangian_M(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_d_perp1 = p->plant.d_perp[0];
   const double plant_d_perp2 = p->plant.d_perp[1], plant_l1 = p->plant.l[0], plant_m2 = p->plant.m[1];
   const double plant_q_R2_2 = p->plant.I[1] + plant_m2*(plant_d2*plant_d2 + plant_d_perp2*plant_d_perp2);
   const double q2 = in[1];
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double plant_q_s2 = plant_d2*plant_m2;
   const double plant_q_h2 = plant_d_perp2*plant_m2;
   const double plant_q_R1_2 = cos_q2*plant_l1*plant_q_s2 + plant_l1*plant_q_h2*sin_q2 + plant_q_R2_2;
   const double plant_q_R1_1 = p->plant.I[0] + p->plant.m[0]*(plant_d1*plant_d1 + plant_d_perp1*plant_d_perp1) + plant_m2*(plant_l1*plant_l1) + 2*plant_q_R1_2 - plant_q_R2_2;
   out[0] = plant_q_R1_1;
   const double x0 = -plant_q_R1_2;
   out[1] = x0;
   out[2] = x0;
   out[3] = plant_q_R2_2;
}

/* Coriolis and centrifugal vector c(q, qdot) = C(q, qdot) qdot (eq. 1-2)
 *   in[4]: q1, qdot1, q2, qdot2
 *   out[2]: c1, c2
 */
void exo2_lagrangian_c(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0], q2 = in[2];
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double plant_m2 = p->plant.m[1];
   const double plant_q_s2 = p->plant.d[1]*plant_m2;
   const double plant_q_h2 = p->plant.d_perp[1]*plant_m2;
   const double plant_q_A1_2 = -cos_q2*plant_l1*plant_q_h2 + plant_l1*plant_q_s2*sin_q2;
   const double qdot1 = in[1];
   const double plant_q_w2 = qdot1 - in[3];
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_wsq1 = qdot1*qdot1;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   out[0] = plant_q_csum1;
   out[1] = -plant_q_csum2;
}

/* gravity vector G(q) = dV/dq (eq. 1-2)
 *   in[2]: q1, q2
 *   out[2]: G1, G2
 */
void exo2_lagrangian_G(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_g = p->plant.g, q1 = in[0];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_q_s1 = p->plant.d[0]*plant_m1 + p->plant.l[0]*plant_m2;
   const double plant_q_h1 = p->plant.d_perp[0]*plant_m1;
   const double q2 = in[1];
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double cos_q1_m_q2 = cos(q1 - q2);
   const double plant_q_s2 = p->plant.d[1]*plant_m2;
   const double plant_q_h2 = p->plant.d_perp[1]*plant_m2;
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*plant_q_h2 + plant_q_s2*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*plant_q_h1 + plant_q_s1*sin_q1) + plant_q_Gsum2;
   out[0] = plant_q_Gsum1;
   out[1] = -plant_q_Gsum2;
}

/* J = d(x, y)/dq of the interaction point, row-major (eq. 6, erratum 4)
 *   in[2]: q1, q2
 *   out[4]: J11, J12, J21, J22
 */
void exo2_lagrangian_J(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0], q1 = in[0];
   const double cos_q1 = cos(q1);
   const double plant_l2 = p->plant.l[1], q2 = in[1];
   const double cos_q1_m_q2 = cos(q1 - q2);
   const double x0 = cos_q1_m_q2*plant_l2;
   out[0] = cos_q1*plant_l1 + x0;
   out[1] = -x0;
   const double sin_q1 = sin(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double x1 = plant_l2*sin_q1_m_q2;
   out[2] = plant_l1*sin_q1 + x1;
   out[3] = -x1;
}

/* interaction point (x, y), the hip at (0, sum l) (eq. 5, erratum 3)
 *   in[2]: q1, q2
 *   out[2]: x, y
 */
void exo2_lagrangian_foot(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1], q1 = in[0];
   const double sin_q1 = sin(q1);
   const double q2 = in[1];
   const double sin_q1_m_q2 = sin(q1 - q2);
   out[0] = plant_l1*sin_q1 + plant_l2*sin_q1_m_q2;
   const double cos_q1 = cos(q1);
   const double cos_q1_m_q2 = cos(q1 - q2);
   out[1] = -cos_q1*plant_l1 - cos_q1_m_q2*plant_l2 + plant_l1 + plant_l2;
}

/* forward dynamics qddot = M^-1 (tau - c - G), no interaction (eq. 1, 4)
 *   in[6]: q1, qdot1, q2, qdot2, tau1, tau2
 *   out[2]: q1ddot, q2ddot
 */
void exo2_lagrangian_qddot(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_d2 = p->plant.d[1], plant_d_perp2 = p->plant.d_perp[1], plant_m2 = p->plant.m[1];
   const double plant_q_R2_2 = p->plant.I[1] + plant_m2*(plant_d2*plant_d2 + plant_d_perp2*plant_d_perp2);
   const double plant_l1 = p->plant.l[0], q2 = in[2];
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double plant_q_s2 = plant_d2*plant_m2;
   const double plant_q_h2 = plant_d_perp2*plant_m2;
   const double x0 = plant_l1*plant_q_h2;
   const double plant_q_A1_2 = -cos_q2*x0 + plant_l1*plant_q_s2*sin_q2;
   const double qdot1 = in[1];
   const double plant_q_wsq1 = qdot1*qdot1;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
   const double plant_g = p->plant.g, q1 = in[0];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*plant_q_h2 + plant_q_s2*sin_q1_m_q2);
   const double x2 = plant_q_Gsum2 + plant_q_csum2 + in[5];
   const double plant_q_w2 = qdot1 - in[3];
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_d1 = p->plant.d[0], plant_m1 = p->plant.m[0];
   const double plant_q_s1 = plant_d1*plant_m1 + plant_l1*plant_m2;
   const double plant_d_perp1 = p->plant.d_perp[0];
   const double plant_q_h1 = plant_d_perp1*plant_m1;
   const double plant_q_Gsum1 = plant_g*(cos_q1*plant_q_h1 + plant_q_s1*sin_q1) + plant_q_Gsum2;
   const double x3 = -plant_q_Gsum1 - plant_q_csum1 + in[4];
   const double plant_q_R1_2 = cos_q2*plant_l1*plant_q_s2 + plant_q_R2_2 + sin_q2*x0;
   const double M1_2 = -plant_q_R1_2;
   const double plant_q_R1_1 = p->plant.I[0] + plant_m1*(plant_d1*plant_d1 + plant_d_perp1*plant_d_perp1) + plant_m2*(plant_l1*plant_l1) + 2*plant_q_R1_2 - plant_q_R2_2;
   const double M_det = plant_q_R1_1*plant_q_R2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x2 + plant_q_R2_2*x3);
   out[0] = M_x0_1;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x2 - M1_2*x3);
   out[1] = M_x0_2;
}

/* plant Jacobians A = df/dx + dg/dx tau (2n x 2n) and B = g (2n x n), row-major, of xdot = f(x) + g(x) tau with the plant's friction (eq. 1-4, section 10.4)
 *   in[6]: q1, qdot1, q2, qdot2, tau1, tau2
 *   out[24]: A11, A12, A13, A14, A21, A22, A23, A24, A31, A32, A33, A34, A41, A42, A43, A44, B11, B12, B21, B22, B31, B32, B41, B42
 */
void exo2_lagrangian_linearize(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   out[0] = 0;
   out[1] = 1;
   out[2] = 0;
   out[3] = 0;
   const double plant_d2 = p->plant.d[1], plant_d_perp2 = p->plant.d_perp[1], plant_m2 = p->plant.m[1];
   const double x5 = p->plant.I[1] + plant_m2*(plant_d2*plant_d2) + plant_m2*(plant_d_perp2*plant_d_perp2);
   const double q1 = in[0];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double q2 = in[2];
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_g = p->plant.g;
   const double x12 = plant_g*plant_m2;
   const double x14 = plant_d2*x12;
   const double x26 = cos_q1_m_q2*x14;
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_d_perp2*x12;
   const double x27 = sin_q1_m_q2*x13;
   const double x28 = x26 - x27;
   const double plant_d_perp1 = p->plant.d_perp[0], plant_m1 = p->plant.m[0], plant_d1 = p->plant.d[0];
   const double x17 = plant_g*plant_m1;
   const double x18 = plant_d1*x17;
   const double plant_l1 = p->plant.l[0];
   const double x0 = plant_l1*plant_m2;
   const double x19 = plant_g*x0;
   const double x29 = -cos_q1*x18 - cos_q1*x19 + plant_d_perp1*plant_g*plant_m1*sin_q1 - x28;
   const double x1 = plant_d2*x0;
   const double x2 = cos_q2*x1;
   const double x3 = plant_d_perp2*x0;
   const double x4 = sin_q2*x3;
   const double M1_2 = -x2 - x4 - x5;
   const double M1_1 = p->plant.I[0] + plant_m1*(plant_d1*plant_d1) + plant_m1*(plant_d_perp1*plant_d_perp1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + 2*x4 + x5;
   const double M_det = M1_1*x5 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x1_1 = M_idet*(-M1_2*x28 + x5*x29);
   out[4] = M_x1_1;
   const double qdot1 = in[1];
   const double x10 = cos_q2*x3;
   const double x21 = 2*x10;
   const double x11 = sin_q2*x1;
   const double x30 = 2*x11;
   const double x31 = qdot1*x21 - qdot1*x30;
   const double friction_b1 = p->friction_b[0], friction_fc1 = p->friction_fc[0];
   const double x7 = 1.0/p->friction_eps;
   const double qdot2 = in[3];
   const double x22 = qdot2*x21;
   const double x23 = friction_fc1 == 0;
   const double x24 = tanh(qdot1*x7);
   const double x32 = qdot2*x30;
   const double x33 = -friction_b1 - x22 + x32 - ((x23) ? (
      0
   )
   : (
      friction_fc1*x7*(1 - (x24*x24))
   ));
   const double M_x2_1 = M_idet*(-M1_2*x31 + x5*x33);
   out[5] = M_x2_1;
   const double x9 = qdot1*qdot1;
   const double x34 = plant_d2*plant_l1*plant_m2*sin_q2 - x10;
   const double friction_b2 = p->friction_b[1], friction_fc2 = p->friction_fc[1];
   const double x6 = friction_fc2 == 0;
   const double x8 = tanh(qdot2*x7);
   const double x15 = cos_q1_m_q2*x13 + sin_q1_m_q2*x14;
   const double x16 = -friction_b2*qdot2 + in[5] + x10*x9 - x11*x9 + x15 - ((x6) ? (
      0
   )
   : (
      friction_fc2*x8
   ));
   const double x20 = qdot2*qdot2;
   const double x25 = -cos_q1*plant_d_perp1*x17 + cos_q2*plant_d_perp2*plant_l1*plant_m2*x20 - friction_b1*qdot1 + 2*plant_d2*plant_l1*plant_m2*qdot1*qdot2*sin_q2 - qdot1*x22 - sin_q1*x18 - sin_q1*x19 + in[4] - x11*x20 - x15 - ((x23) ? (
      0
   )
   : (
      friction_fc1*x24
   ));
   const double M_x0_1 = M_idet*(-M1_2*x16 + x5*x25);
   const double x35 = -M_x0_1*x34 - x2*x9 - x28 - x4*x9;
   const double M_x0_2 = M_idet*(M1_1*x16 - M1_2*x25);
   const double x36 = -M_x0_1*(x21 - x30) - M_x0_2*x34 + 2*cos_q2*plant_d2*plant_l1*plant_m2*qdot1*qdot2 + 2*plant_d_perp2*plant_l1*plant_m2*qdot1*qdot2*sin_q2 - x2*x20 - x20*x4 + x26 - x27;
   const double M_x3_1 = M_idet*(-M1_2*x35 + x5*x36);
   out[6] = M_x3_1;
   const double x37 = x22 - x31 - x32;
   const double x38 = -friction_b2 - ((x6) ? (
      0
   )
   : (
      friction_fc2*x7*(1 - (x8*x8))
   ));
   const double M_x4_1 = M_idet*(-M1_2*x38 + x5*x37);
   out[7] = M_x4_1;
   out[8] = 0;
   out[9] = 0;
   out[10] = 0;
   out[11] = 1;
   const double M_x1_2 = M_idet*(M1_1*x28 - M1_2*x29);
   out[12] = M_x1_2;
   const double M_x2_2 = M_idet*(M1_1*x31 - M1_2*x33);
   out[13] = M_x2_2;
   const double M_x3_2 = M_idet*(M1_1*x35 - M1_2*x36);
   out[14] = M_x3_2;
   const double M_x4_2 = M_idet*(M1_1*x38 - M1_2*x37);
   out[15] = M_x4_2;
   out[16] = 0;
   out[17] = 0;
   const double M_x5_1 = x5*M_idet;
   out[18] = M_x5_1;
   const double x39 = -M1_2*M_idet;
   out[19] = x39;
   out[20] = 0;
   out[21] = 0;
   out[22] = x39;
   const double M_x6_2 = M1_1*M_idet;
   out[23] = M_x6_2;
}

/* d tau_d/dx, n x 2n row-major, of J^T F + tau_load, F with the Taylor delay (eq. 6-9); the loops scale it by dist_on
 *   in[4]: q1, qdot1, q2, qdot2
 *   out[8]: Dtau_d11, Dtau_d12, Dtau_d13, Dtau_d14, Dtau_d21, Dtau_d22, Dtau_d23, Dtau_d24
 */
void exo2_lagrangian_tau_d_jacobian(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0], q1 = in[0];
   const double cos_q1 = cos(q1);
   const double plant_l2 = p->plant.l[1], q2 = in[2];
   const double cos_q1_m_q2 = cos(q1 - q2);
   const double x0 = cos_q1_m_q2*plant_l2;
   const double x1 = cos_q1*plant_l1 + x0;
   const double k11 = p->k[0][0];
   const double x2 = k11*x1;
   const double sin_q1 = sin(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double x3 = plant_l2*sin_q1_m_q2;
   const double x4 = plant_l1*sin_q1 + x3;
   const double k12 = p->k[0][1];
   const double x5 = k12*x4;
   const double k22 = p->k[1][1], qdot1 = in[1], qdot2 = in[3], r12 = p->r[0][1], r22 = p->r[1][1];
   const double x6 = k12*(q1 - qdot1*r12) + k22*(q2 - qdot2*r22);
   const double k21 = p->k[1][0], r11 = p->r[0][0], r21 = p->r[1][0];
   const double x7 = k11*(q1 - qdot1*r11) + k21*(q2 - qdot2*r21);
   out[0] = x1*x6 + x2 - x4*x7 + x5;
   out[1] = -r11*x2 - r12*x5;
   const double x8 = k21*x1;
   const double x9 = k22*x4;
   const double x10 = x3*x7;
   const double x11 = x0*x6;
   const double x12 = x10 - x11;
   out[2] = x12 + x8 + x9;
   out[3] = -r21*x8 - r22*x9;
   const double x13 = k11*x0;
   const double x14 = k12*x3;
   out[4] = x10 - x11 - x13 - x14;
   out[5] = r11*x13 + r12*x14;
   const double x15 = k21*x0;
   const double x16 = k22*x3;
   out[6] = -x12 - x15 - x16;
   out[7] = r21*x15 + r22*x16;
}

/* d(M(q) y)/dq (n x n), then d(C(q, qdot)^T qdot - G(q))/dx (n x 2n), row-major: the momentum DO's terms (section 10.1)
 *   in[6]: q1, qdot1, q2, qdot2, y1, y2
 *   out[12]: DMy11, DMy12, DMy21, DMy22, Dp11, Dp12, Dp13, Dp14, Dp21, Dp22, Dp23, Dp24
 */
void exo2_lagrangian_momentum_jacobian(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   out[0] = 0;
   const double y1 = in[4], q2 = in[2];
   const double cos_q2 = cos(q2);
   const double plant_d_perp2 = p->plant.d_perp[1], plant_l1 = p->plant.l[0], plant_m2 = p->plant.m[1];
   const double x0 = plant_l1*plant_m2;
   const double x1 = plant_d_perp2*x0;
   const double x2 = cos_q2*x1;
   const double plant_d2 = p->plant.d[1];
   const double sin_q2 = sin(q2);
   const double x3 = -plant_d2*plant_l1*plant_m2*sin_q2 + x2;
   const double x4 = -x3;
   const double x5 = plant_d2*x0;
   const double x6 = sin_q2*x5;
   out[1] = x4*in[5] + y1*(2*x2 - 2*x6);
   out[2] = 0;
   out[3] = x4*y1;
   const double plant_g = p->plant.g, plant_m1 = p->plant.m[0], q1 = in[0];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x7 = plant_g*plant_m2;
   const double x8 = cos_q1_m_q2*plant_d2*x7;
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x9 = plant_d_perp2*sin_q1_m_q2*x7;
   const double x10 = x8 - x9;
   out[4] = -cos_q1*p->plant.d[0]*plant_g*plant_m1 - cos_q1*plant_g*x0 + p->plant.d_perp[0]*plant_g*plant_m1*sin_q1 - x10;
   const double qdot2 = in[3];
   const double x11 = qdot2*x2;
   const double x12 = qdot2*x6;
   out[5] = qdot2*x4 + x11 - x12;
   const double qdot1 = in[1];
   const double x13 = cos_q2*x5;
   const double x14 = qdot2*x13;
   const double x15 = sin_q2*x1;
   const double x16 = qdot2*x15;
   const double x17 = qdot1*x13 + qdot1*x15;
   out[6] = qdot1*(-x14 - x16) + qdot2*x17 + x10;
   const double x18 = qdot1*x6;
   const double x19 = qdot1*x2;
   const double x20 = qdot1*x3;
   out[7] = x18 - x19 + x20;
   out[8] = x10;
   out[9] = -x11 + x12 - x18 + x19 + x20;
   out[10] = qdot1*(x14 + x16 - x17) - x8 + x9;
   out[11] = qdot1*x4;
}

/* inertia matrix M(q), row-major (eq. 1-2)
 *   in[2]: q1, q2
 *   out[4]: M11, M12, M21, M22
 */
void exo2_paper_M(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1], plant_l1 = p->plant.l[0];
   const double plant_m2 = p->plant.m[1];
   const double cos_q2 = cos(in[1]);
   const double x0 = cos_q2*plant_d2*plant_l1*plant_m2;
   const double x1 = p->plant.I[1] + plant_m2*(plant_d2*plant_d2);
   out[0] = p->plant.I[0] + p->plant.m[0]*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x0 + x1;
   const double x2 = x0 + x1;
   out[1] = x2;
   out[2] = x2;
   out[3] = x1;
}

/* Coriolis and centrifugal vector c(q, qdot) = C(q, qdot) qdot (eq. 1-2)
 *   in[4]: q1, qdot1, q2, qdot2
 *   out[2]: c1, c2
 */
void exo2_paper_c(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_d2 = p->plant.d[1], plant_l1 = p->plant.l[0], plant_m2 = p->plant.m[1], qdot1 = in[1];
   const double qdot2 = in[3];
   const double sin_q2 = sin(in[2]);
   const double x0 = plant_d2*plant_l1*plant_m2*sin_q2;
   out[0] = plant_d2*plant_l1*plant_m2*sin_q2*(qdot2*qdot2) - 2*qdot1*qdot2*x0;
   out[1] = x0*(qdot1*qdot1);
}

/* gravity vector G(q) = dV/dq (eq. 1-2)
 *   in[2]: q1, q2
 *   out[2]: G1, G2
 */
void exo2_paper_G(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m2 = p->plant.m[1], plant_g = p->plant.g, q1 = in[0];
   const double sin_q1 = sin(q1);
   const double x0 = plant_g*sin_q1;
   const double sin_q1_m_q2 = sin(q1 - in[1]);
   const double x1 = p->plant.d[1]*plant_g*plant_m2*sin_q1_m_q2;
   out[0] = p->plant.d[0]*p->plant.m[0]*x0 + p->plant.l[0]*plant_m2*x0 + x1;
   out[1] = x1;
}

/* J = d(x, y)/dq of the interaction point, row-major (eq. 6, erratum 4)
 *   in[2]: q1, q2
 *   out[4]: J11, J12, J21, J22
 */
void exo2_paper_J(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0], q1 = in[0];
   const double cos_q1 = cos(q1);
   const double plant_l2 = p->plant.l[1], q2 = in[1];
   const double cos_q1_m_q2 = cos(q1 - q2);
   const double x0 = cos_q1_m_q2*plant_l2;
   out[0] = cos_q1*plant_l1 + x0;
   out[1] = -x0;
   const double sin_q1 = sin(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double x1 = plant_l2*sin_q1_m_q2;
   out[2] = plant_l1*sin_q1 + x1;
   out[3] = -x1;
}

/* interaction point (x, y), the hip at (0, sum l) (eq. 5, erratum 3)
 *   in[2]: q1, q2
 *   out[2]: x, y
 */
void exo2_paper_foot(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1], q1 = in[0];
   const double sin_q1 = sin(q1);
   const double q2 = in[1];
   const double sin_q1_m_q2 = sin(q1 - q2);
   out[0] = plant_l1*sin_q1 + plant_l2*sin_q1_m_q2;
   const double cos_q1 = cos(q1);
   const double cos_q1_m_q2 = cos(q1 - q2);
   out[1] = -cos_q1*plant_l1 - cos_q1_m_q2*plant_l2 + plant_l1 + plant_l2;
}

/* forward dynamics qddot = M^-1 (tau - c - G), no interaction (eq. 1, 4)
 *   in[6]: q1, qdot1, q2, qdot2, tau1, tau2
 *   out[2]: q1ddot, q2ddot
 */
void exo2_paper_qddot(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_d2 = p->plant.d[1], plant_m2 = p->plant.m[1];
   const double x3 = p->plant.I[1] + plant_m2*(plant_d2*plant_d2);
   const double qdot1 = in[1], q1 = in[0], plant_g = p->plant.g;
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double q2 = in[2];
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x0 = plant_d2*plant_m2;
   const double x4 = plant_g*sin_q1_m_q2*x0;
   const double plant_l1 = p->plant.l[0];
   const double x1 = plant_l1*x0;
   const double x5 = sin_q2*x1;
   const double x6 = in[5] - x4 - x5*qdot1*qdot1;
   const double plant_d1 = p->plant.d[0], plant_m1 = p->plant.m[0], qdot2 = in[3];
   const double x7 = plant_g*sin_q1;
   const double x8 = -plant_d1*plant_m1*x7 + 2*plant_d2*plant_l1*plant_m2*qdot1*qdot2*sin_q2 - plant_l1*plant_m2*x7 + in[4] - x4 - x5*qdot2*qdot2;
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + x3;
   const double M1_1 = p->plant.I[0] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x2 + x3;
   const double M_det = M1_1*x3 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x6 + x3*x8);
   out[0] = M_x0_1;
   const double M_x0_2 = M_idet*(M1_1*x6 - M1_2*x8);
   out[1] = M_x0_2;
}

/* plant Jacobians A = df/dx + dg/dx tau (2n x 2n) and B = g (2n x n), row-major, of xdot = f(x) + g(x) tau with the plant's friction (eq. 1-4, section 10.4)
 *   in[6]: q1, qdot1, q2, qdot2, tau1, tau2
 *   out[24]: A11, A12, A13, A14, A21, A22, A23, A24, A31, A32, A33, A34, A41, A42, A43, A44, B11, B12, B21, B22, B31, B32, B41, B42
 */
void exo2_paper_linearize(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   out[0] = 0;
   out[1] = 1;
   out[2] = 0;
   out[3] = 0;
   const double plant_d2 = p->plant.d[1], plant_m2 = p->plant.m[1];
   const double x4 = p->plant.I[1] + plant_m2*(plant_d2*plant_d2);
   const double q1 = in[0];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double q2 = in[2];
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_g = p->plant.g;
   const double x0 = plant_d2*plant_m2;
   const double x5 = plant_g*x0;
   const double x20 = cos_q1_m_q2*x5;
   const double plant_d1 = p->plant.d[0], plant_m1 = p->plant.m[0];
   const double x14 = plant_d1*plant_m1;
   const double plant_l1 = p->plant.l[0];
   const double x15 = plant_l1*plant_m2;
   const double x21 = cos_q1*plant_g;
   const double x22 = -x14*x21 - x15*x21 - x20;
   const double x1 = plant_l1*x0;
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + x4;
   const double x3 = 2*x2;
   const double M1_1 = p->plant.I[0] + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + x3 + x4;
   const double M_det = M1_1*x4 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x1_1 = M_idet*(M1_2*x20 + x4*x22);
   out[4] = M_x1_1;
   const double qdot1 = in[1];
   const double x8 = sin_q2*x1;
   const double x23 = 2*x8;
   const double x24 = qdot1*x23;
   const double friction_b1 = p->friction_b[0], friction_fc1 = p->friction_fc[0];
   const double x10 = 1.0/p->friction_eps;
   const double x17 = friction_fc1 == 0;
   const double x18 = tanh(qdot1*x10);
   const double qdot2 = in[3];
   const double x25 = -qdot2*x23;
   const double x26 = -friction_b1 - x25 - ((x17) ? (
      0
   )
   : (
      friction_fc1*x10*(1 - (x18*x18))
   ));
   const double M_x2_1 = M_idet*(M1_2*x24 + x4*x26);
   out[5] = M_x2_1;
   const double x7 = qdot1*qdot1;
   const double friction_b2 = p->friction_b[1], friction_fc2 = p->friction_fc[1];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x6 = sin_q1_m_q2*x5;
   const double x9 = friction_fc2 == 0;
   const double x11 = tanh(qdot2*x10);
   const double x12 = -friction_b2*qdot2 + in[5] - x6 - x7*x8 - ((x9) ? (
      0
   )
   : (
      friction_fc2*x11
   ));
   const double x13 = plant_g*sin_q1;
   const double x16 = qdot2*qdot2;
   const double x19 = -friction_b1*qdot1 + 2*plant_d2*plant_l1*plant_m2*qdot1*qdot2*sin_q2 + in[4] - x13*x14 - x13*x15 - x16*x8 - x6 - ((x17) ? (
      0
   )
   : (
      friction_fc1*x18
   ));
   const double M_x0_1 = M_idet*(-M1_2*x12 + x4*x19);
   const double x27 = M_x0_1*x8;
   const double x28 = -x2*x7 + x20 + x27;
   const double M_x0_2 = M_idet*(M1_1*x12 - M1_2*x19);
   const double x29 = M_x0_2*x8 + qdot1*qdot2*x3 - x16*x2 + x20 + 2*x27;
   const double M_x3_1 = M_idet*(-M1_2*x28 + x4*x29);
   out[6] = M_x3_1;
   const double x30 = x24 + x25;
   const double x31 = -friction_b2 - ((x9) ? (
      0
   )
   : (
      friction_fc2*x10*(1 - (x11*x11))
   ));
   const double M_x4_1 = M_idet*(-M1_2*x31 + x4*x30);
   out[7] = M_x4_1;
   out[8] = 0;
   out[9] = 0;
   out[10] = 0;
   out[11] = 1;
   const double M_x1_2 = M_idet*(-M1_1*x20 - M1_2*x22);
   out[12] = M_x1_2;
   const double M_x2_2 = M_idet*(-M1_1*x24 - M1_2*x26);
   out[13] = M_x2_2;
   const double M_x3_2 = M_idet*(M1_1*x28 - M1_2*x29);
   out[14] = M_x3_2;
   const double M_x4_2 = M_idet*(M1_1*x31 - M1_2*x30);
   out[15] = M_x4_2;
   out[16] = 0;
   out[17] = 0;
   const double M_x5_1 = x4*M_idet;
   out[18] = M_x5_1;
   const double x32 = -M1_2*M_idet;
   out[19] = x32;
   out[20] = 0;
   out[21] = 0;
   out[22] = x32;
   const double M_x6_2 = M1_1*M_idet;
   out[23] = M_x6_2;
}

/* d tau_d/dx, n x 2n row-major, of J^T F + tau_load, F with the Taylor delay (eq. 6-9); the loops scale it by dist_on
 *   in[4]: q1, qdot1, q2, qdot2
 *   out[8]: Dtau_d11, Dtau_d12, Dtau_d13, Dtau_d14, Dtau_d21, Dtau_d22, Dtau_d23, Dtau_d24
 */
void exo2_paper_tau_d_jacobian(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0], q1 = in[0];
   const double cos_q1 = cos(q1);
   const double plant_l2 = p->plant.l[1], q2 = in[2];
   const double cos_q1_m_q2 = cos(q1 - q2);
   const double x0 = cos_q1_m_q2*plant_l2;
   const double x1 = cos_q1*plant_l1 + x0;
   const double k11 = p->k[0][0];
   const double x2 = k11*x1;
   const double sin_q1 = sin(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double x3 = plant_l2*sin_q1_m_q2;
   const double x4 = plant_l1*sin_q1 + x3;
   const double k12 = p->k[0][1];
   const double x5 = k12*x4;
   const double k22 = p->k[1][1], qdot1 = in[1], qdot2 = in[3], r12 = p->r[0][1], r22 = p->r[1][1];
   const double x6 = k12*(q1 - qdot1*r12) + k22*(q2 - qdot2*r22);
   const double k21 = p->k[1][0], r11 = p->r[0][0], r21 = p->r[1][0];
   const double x7 = k11*(q1 - qdot1*r11) + k21*(q2 - qdot2*r21);
   out[0] = x1*x6 + x2 - x4*x7 + x5;
   out[1] = -r11*x2 - r12*x5;
   const double x8 = k21*x1;
   const double x9 = k22*x4;
   const double x10 = x3*x7;
   const double x11 = x0*x6;
   const double x12 = x10 - x11;
   out[2] = x12 + x8 + x9;
   out[3] = -r21*x8 - r22*x9;
   const double x13 = k11*x0;
   const double x14 = k12*x3;
   out[4] = x10 - x11 - x13 - x14;
   out[5] = r11*x13 + r12*x14;
   const double x15 = k21*x0;
   const double x16 = k22*x3;
   out[6] = -x12 - x15 - x16;
   out[7] = r21*x15 + r22*x16;
}

/* d(M(q) y)/dq (n x n), then d(C(q, qdot)^T qdot - G(q))/dx (n x 2n), row-major: the momentum DO's terms (section 10.1)
 *   in[6]: q1, qdot1, q2, qdot2, y1, y2
 *   out[12]: DMy11, DMy12, DMy21, DMy22, Dp11, Dp12, Dp13, Dp14, Dp21, Dp22, Dp23, Dp24
 */
void exo2_paper_momentum_jacobian(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   out[0] = 0;
   const double q2 = in[2];
   const double sin_q2 = sin(q2);
   const double plant_d2 = p->plant.d[1], plant_l1 = p->plant.l[0], plant_m2 = p->plant.m[1];
   const double x0 = plant_l1*plant_m2;
   const double x1 = plant_d2*x0;
   const double x2 = sin_q2*x1;
   const double x3 = x2*in[4];
   out[1] = -x2*in[5] - 2*x3;
   out[2] = 0;
   out[3] = -x3;
   const double plant_g = p->plant.g, q1 = in[0];
   const double cos_q1 = cos(q1);
   const double x4 = cos_q1*plant_g;
   const double sin_q1 = sin(q1);
   const double cos_q2 = cos(q2);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x5 = cos_q1_m_q2*plant_d2*plant_g*plant_m2;
   out[4] = -p->plant.d[0]*p->plant.m[0]*x4 - x0*x4 - x5;
   out[5] = 0;
   out[6] = x5;
   out[7] = 0;
   out[8] = -x5;
   const double qdot2 = in[3], qdot1 = in[1];
   const double x6 = qdot1*x2;
   out[9] = plant_d2*plant_l1*plant_m2*qdot2*sin_q2 - 2*x6;
   out[10] = qdot1*(cos_q2*plant_d2*plant_l1*plant_m2*qdot2 - cos_q2*qdot1*x1) + x5;
   out[11] = x6;
}

/* The closed loops, scalar: their bodies (exo2_loops.h) with the macros below, one state per call
 * (derive/templates/loop_scalar.c). A read of argument a is EXO_A(i); the record's values are read from
 * the loop's constants pc (exo2_constants, the kernel's params); a delayed angle is the caller's qdel[k],
 * without qdel its Taylor form (eq. 7-8). Included twice: the ideal loops (EXO_X 0), their extended twins. */
#define EXO_LOOP(name) EXO_HOT void EXO_FN(name)(double t, const double * state, const void * params, \
    int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
#define EXO_BEGIN const double *pc = (const double *)params; \
    (void)t; (void)dist_on; (void)trig; (void)ref; (void)qdel; (void)out;
#define EXO_END
#define EXO_CARRY(i, s, c)
#define EXO_BIG(fits)
#define EXO_STATE(i) state[i]
#define EXO_REF(i) ref[i]
#define EXO_TRIG(i) trig[i]
#define EXO_PC(i) pc[i]
#define EXO_T t
#define EXO_DIST_ON dist_on
#define EXO_DX(i) dx[i]
#define EXO_QDEL(k, taylor) (qdel ? qdel[k] : (taylor))

#define EXO_X 0
#define EXO_FN(name) exo2_##name
#include "exo2_loops.h"
#undef EXO_X
#undef EXO_FN
#define EXO_X 1
#define EXO_FN(name) exo2_##name##_x
#include "exo2_loops.h"
