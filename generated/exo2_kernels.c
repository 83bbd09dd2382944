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

/* closed loop, the plant alone, tau = 0 (eq. 1)
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_passive_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[18], par1 = pc[15], cos_q2 = trig[3], sin_q2 = trig[2];
   const double plant_q_R1_2 = cos_q2*par1 + pc[16] + sin_q2*pc[13];
   const double M1_2 = -plant_q_R1_2;
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[19] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[20] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[21] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[22] * state[3];
   const double x1 = pc[4]*q1_del1 + pc[7]*q2_del1;
   const double x3 = pc[5]*q1_del2 + pc[8]*q2_del2;
   const double plant_l2 = pc[1];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x4 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x2 = cos_q1_m_q2*plant_l2;
   const double x7 = pc[3] + x1*(cos_q1*plant_l1 + x2) + x3*(plant_l1*sin_q1 + x4);
   const double plant_q_A1_2 = cos_q2*pc[14] + par1*sin_q2;
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = pc[2];
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[12] + pc[10]*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[11] + pc[9]*sin_q1) + plant_q_Gsum2;
   const double x8 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x7;
   const double x5 = pc[6] - x1*x2 - x3*x4;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double x6 = -G_2 - c_2 + dist_on*x5;
   const double plant_q_R1_1 = pc[17] + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x6 + M2_2*x8);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x6 - M1_2*x8);
   dx[3] = M_x0_2;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = dist_on*x7;
      out[3] = dist_on*x5;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = ref[0];
      out[9] = ref[2];
      out[10] = ref[1];
      out[11] = ref[3];
   }
}

/* closed loop, with plant friction and actuator limit, the plant alone, tau = 0 (eq. 1)
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_passive_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[21], par1 = pc[18], cos_q2 = trig[3], sin_q2 = trig[2];
   const double plant_q_R1_2 = cos_q2*par1 + pc[19] + sin_q2*pc[16];
   const double M1_2 = -plant_q_R1_2;
   const double friction_fc1 = pc[4], x1 = pc[11], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[24] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[25] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[26] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[27] * state[3];
   const double x2 = pc[5]*q1_del1 + pc[9]*q2_del1;
   const double x4 = pc[6]*q1_del2 + pc[10]*q2_del2;
   const double plant_l2 = pc[1];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x5 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x3 = cos_q1_m_q2*plant_l2;
   const double x8 = pc[3] + x2*(cos_q1*plant_l1 + x3) + x4*(plant_l1*sin_q1 + x5);
   const double plant_q_A1_2 = cos_q2*pc[17] + par1*sin_q2;
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = pc[2];
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[15] + pc[13]*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[14] + pc[12]*sin_q1) + plant_q_Gsum2;
   const double x9 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x8 + pc[22]*q1dot - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x1)
   ));
   const double friction_fc2 = pc[8];
   const double x6 = pc[7] - x2*x3 - x4*x5;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double x7 = -G_2 - c_2 + dist_on*x6 + pc[23]*q2dot - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x1)
   ));
   const double plant_q_R1_1 = pc[20] + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x7 + M2_2*x9);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x7 - M1_2*x9);
   dx[3] = M_x0_2;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = dist_on*x8;
      out[3] = dist_on*x6;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = ref[0];
      out[9] = ref[2];
      out[10] = ref[1];
      out[11] = ref[3];
   }
}

/* closed loop, the plant alone, tau = 0 (eq. 1)
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_passive_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[12], x1 = pc[8], cos_q2 = trig[3];
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + pc[9];
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double x6 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[16] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[17] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[18] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[19] * state[3];
   const double x7 = pc[3]*q1_del1 + pc[6]*q2_del1;
   const double x9 = pc[4]*q1_del2 + pc[7]*q2_del2;
   const double plant_l2 = pc[1], sin_q2 = trig[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x10 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x8 = cos_q1_m_q2*plant_l2;
   const double x13 = pc[2] + x7*(cos_q1*plant_l1 + x8) + x9*(x10 + x6);
   const double q2dot = state[3];
   const double x4 = sin_q2*x1;
   const double c_1 = pc[13]*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x4;
   const double x5 = pc[10]*sin_q1_m_q2;
   const double G_1 = pc[14]*x6 + pc[15]*sin_q1 + x5;
   const double x14 = -G_1 - c_1 + dist_on*x13;
   const double x11 = pc[5] - x10*x9 - x7*x8;
   const double c_2 = x4*(q1dot*q1dot);
   const double x12 = -x5 - c_2 + dist_on*x11;
   const double M1_1 = pc[11] + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x12 + M2_2*x14);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x12 - M1_2*x14);
   dx[3] = M_x0_2;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = dist_on*x13;
      out[3] = dist_on*x11;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = ref[0];
      out[9] = ref[2];
      out[10] = ref[1];
      out[11] = ref[3];
   }
}

/* closed loop, with plant friction and actuator limit, the plant alone, tau = 0 (eq. 1)
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_passive_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[15], x1 = pc[10], cos_q2 = trig[3];
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + pc[11];
   const double friction_fc1 = pc[3], x7 = pc[12], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double x6 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[21] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[22] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[23] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[24] * state[3];
   const double x8 = pc[4]*q1_del1 + pc[8]*q2_del1;
   const double x10 = pc[5]*q1_del2 + pc[9]*q2_del2;
   const double plant_l2 = pc[1], sin_q2 = trig[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x11 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x9 = cos_q1_m_q2*plant_l2;
   const double x14 = pc[2] + x10*(x11 + x6) + x8*(cos_q1*plant_l1 + x9);
   const double q2dot = state[3];
   const double x4 = sin_q2*x1;
   const double c_1 = pc[16]*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x4;
   const double x5 = pc[13]*sin_q1_m_q2;
   const double G_1 = pc[17]*x6 + pc[18]*sin_q1 + x5;
   const double x15 = -G_1 - c_1 + dist_on*x14 + pc[19]*q1dot - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x7)
   ));
   const double friction_fc2 = pc[7];
   const double x12 = pc[6] - x10*x11 - x8*x9;
   const double c_2 = x4*(q1dot*q1dot);
   const double x13 = -x5 - c_2 + dist_on*x12 + pc[20]*q2dot - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x7)
   ));
   const double M1_1 = pc[14] + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x13 + M2_2*x15);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x13 - M1_2*x15);
   dx[3] = M_x0_2;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = dist_on*x14;
      out[3] = dist_on*x12;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = ref[0];
      out[9] = ref[2];
      out[10] = ref[1];
      out[11] = ref[3];
   }
}

/* closed loop, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   in[6]: q1, q1dot, q2, q2dot, u1, u2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, du1, du2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_driven_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[18], par1 = pc[15], cos_q2 = trig[3], sin_q2 = trig[2];
   const double plant_q_R1_2 = cos_q2*par1 + pc[16] + sin_q2*pc[13];
   const double M1_2 = -plant_q_R1_2;
   const double u1 = state[4], cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[19] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[20] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[21] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[22] * state[3];
   const double x1 = pc[4]*q1_del1 + pc[7]*q2_del1;
   const double x3 = pc[5]*q1_del2 + pc[8]*q2_del2;
   const double plant_l2 = pc[1];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x4 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x2 = cos_q1_m_q2*plant_l2;
   const double x7 = pc[3] + x1*(cos_q1*plant_l1 + x2) + x3*(plant_l1*sin_q1 + x4);
   const double plant_q_A1_2 = cos_q2*pc[14] + par1*sin_q2;
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = pc[2];
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[12] + pc[10]*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[11] + pc[9]*sin_q1) + plant_q_Gsum2;
   const double x8 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x7 + u1;
   const double u2 = state[5];
   const double x5 = pc[6] - x1*x2 - x3*x4;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double x6 = -G_2 - c_2 + dist_on*x5 + u2;
   const double plant_q_R1_1 = pc[17] + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x6 + M2_2*x8);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x6 - M1_2*x8);
   dx[3] = M_x0_2;
   dx[4] = 0;
   dx[5] = 0;
   if (out) {
      out[0] = u1;
      out[1] = u2;
      out[2] = dist_on*x7;
      out[3] = dist_on*x5;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = ref[0];
      out[9] = ref[2];
      out[10] = ref[1];
      out[11] = ref[3];
   }
}

/* closed loop, with plant friction and actuator limit, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   in[6]: q1, q1dot, q2, q2dot, u1, u2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, du1, du2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_driven_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[25], par3 = pc[22], cos_q2 = trig[3], sin_q2 = trig[2];
   const double plant_q_R1_2 = cos_q2*par3 + pc[23] + sin_q2*pc[20];
   const double M1_2 = -plant_q_R1_2;
   const double friction_fc1 = pc[4], x2 = pc[14];
   const double x9 = fmin(fmax(state[4], pc[15]), pc[5]);
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[28] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[29] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[30] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[31] * state[3];
   const double x3 = pc[6]*q1_del1 + pc[11]*q2_del1;
   const double x5 = pc[7]*q1_del2 + pc[12]*q2_del2;
   const double plant_l2 = pc[1];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x6 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x4 = cos_q1_m_q2*plant_l2;
   const double x10 = pc[3] + x3*(cos_q1*plant_l1 + x4) + x5*(plant_l1*sin_q1 + x6);
   const double plant_q_A1_2 = cos_q2*pc[21] + par3*sin_q2;
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = pc[2];
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[19] + pc[17]*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[18] + pc[16]*sin_q1) + plant_q_Gsum2;
   const double x11 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x10 + pc[26]*q1dot + x9 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x2)
   ));
   const double friction_fc2 = pc[9];
   const double x1 = fmin(fmax(state[5], pc[13]), pc[10]);
   const double x7 = pc[8] - x3*x4 - x5*x6;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double x8 = -G_2 - c_2 + dist_on*x7 + pc[27]*q2dot + x1 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x2)
   ));
   const double plant_q_R1_1 = pc[24] + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x8 + M2_2*x11);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x8 - M1_2*x11);
   dx[3] = M_x0_2;
   dx[4] = 0;
   dx[5] = 0;
   if (out) {
      out[0] = x9;
      out[1] = x1;
      out[2] = dist_on*x10;
      out[3] = dist_on*x7;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = ref[0];
      out[9] = ref[2];
      out[10] = ref[1];
      out[11] = ref[3];
   }
}

/* closed loop, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   in[6]: q1, q1dot, q2, q2dot, u1, u2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, du1, du2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_driven_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[12], x1 = pc[8], cos_q2 = trig[3];
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + pc[9];
   const double u1 = state[4], cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double x6 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[16] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[17] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[18] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[19] * state[3];
   const double x7 = pc[3]*q1_del1 + pc[6]*q2_del1;
   const double x9 = pc[4]*q1_del2 + pc[7]*q2_del2;
   const double plant_l2 = pc[1], sin_q2 = trig[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x10 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x8 = cos_q1_m_q2*plant_l2;
   const double x13 = pc[2] + x7*(cos_q1*plant_l1 + x8) + x9*(x10 + x6);
   const double q2dot = state[3];
   const double x4 = sin_q2*x1;
   const double c_1 = pc[13]*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x4;
   const double x5 = pc[10]*sin_q1_m_q2;
   const double G_1 = pc[14]*x6 + pc[15]*sin_q1 + x5;
   const double x14 = -G_1 - c_1 + dist_on*x13 + u1;
   const double u2 = state[5];
   const double x11 = pc[5] - x10*x9 - x7*x8;
   const double c_2 = x4*(q1dot*q1dot);
   const double x12 = -x5 - c_2 + dist_on*x11 + u2;
   const double M1_1 = pc[11] + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x12 + M2_2*x14);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x12 - M1_2*x14);
   dx[3] = M_x0_2;
   dx[4] = 0;
   dx[5] = 0;
   if (out) {
      out[0] = u1;
      out[1] = u2;
      out[2] = dist_on*x13;
      out[3] = dist_on*x11;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = ref[0];
      out[9] = ref[2];
      out[10] = ref[1];
      out[11] = ref[3];
   }
}

/* closed loop, with plant friction and actuator limit, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   in[6]: q1, q1dot, q2, q2dot, u1, u2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, du1, du2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_driven_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[19], x1 = pc[12], cos_q2 = trig[3];
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + pc[13];
   const double friction_fc1 = pc[3], x8 = pc[15];
   const double x15 = fmin(fmax(state[4], pc[16]), pc[4]);
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double x6 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[25] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[26] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[27] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[28] * state[3];
   const double x9 = pc[5]*q1_del1 + pc[10]*q2_del1;
   const double x11 = pc[6]*q1_del2 + pc[11]*q2_del2;
   const double plant_l2 = pc[1], sin_q2 = trig[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x12 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x10 = cos_q1_m_q2*plant_l2;
   const double x16 = pc[2] + x11*(x12 + x6) + x9*(cos_q1*plant_l1 + x10);
   const double q2dot = state[3];
   const double x4 = sin_q2*x1;
   const double c_1 = pc[20]*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x4;
   const double x5 = pc[17]*sin_q1_m_q2;
   const double G_1 = pc[21]*x6 + pc[22]*sin_q1 + x5;
   const double x17 = -G_1 - c_1 + dist_on*x16 + pc[23]*q1dot + x15 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x8)
   ));
   const double friction_fc2 = pc[8];
   const double x7 = fmin(fmax(state[5], pc[14]), pc[9]);
   const double x13 = pc[7] - x10*x9 - x11*x12;
   const double c_2 = x4*(q1dot*q1dot);
   const double x14 = -x5 - c_2 + dist_on*x13 + pc[24]*q2dot + x7 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x8)
   ));
   const double M1_1 = pc[18] + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x14 + M2_2*x17);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x14 - M1_2*x17);
   dx[3] = M_x0_2;
   dx[4] = 0;
   dx[5] = 0;
   if (out) {
      out[0] = x15;
      out[1] = x7;
      out[2] = dist_on*x16;
      out[3] = dist_on*x13;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = ref[0];
      out[9] = ref[2];
      out[10] = ref[1];
      out[11] = ref[3];
   }
}

/* closed loop, section 6.1: flatness law (18-19) without DO
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_nominal_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[32], par5 = pc[20], cos_q2 = trig[3], sin_q2 = trig[2];
   const double plant_q_R1_2 = cos_q2*par5 + pc[21] + sin_q2*pc[18];
   const double M1_2 = -plant_q_R1_2;
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[34] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[35] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[36] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[37] * state[3];
   const double x5 = pc[5]*q1_del1 + pc[8]*q2_del1;
   const double x7 = pc[6]*q1_del2 + pc[9]*q2_del2;
   const double plant_l2 = pc[1];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x8 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x6 = cos_q1_m_q2*plant_l2;
   const double x14 = dist_on*(pc[4] + x5*(cos_q1*plant_l1 + x6) + x7*(plant_l1*sin_q1 + x8));
   const double plant_q_A1_2 = cos_q2*pc[19] + par5*sin_q2;
   const double q2dot = state[3];
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double x3 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*x3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = pc[2];
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[17] + pc[15]*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[16] + pc[14]*sin_q1) + plant_q_Gsum2;
   const double q1d = ref[0], q1d_dot = ref[2];
   const double x10 = pc[10]*(-q1d_dot + q1dot) + pc[11]*(state[0] - q1d) + ref[4];
   const double q2d = ref[1], q2d_dot = ref[3];
   const double x11 = pc[12]*(-q2d_dot - x0) + pc[13]*(state[2] - q2d) + ref[5];
   const double par8 = pc[29];
   const double ctrl_q_R1_2 = cos_q2*par8 + pc[30] + sin_q2*pc[27];
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 + pc[31];
   const double ctrl_q_A1_2 = cos_q2*pc[28] + par8*sin_q2;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
   const double ctrl_g = pc[3];
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[26] + pc[24]*sin_q1_m_q2);
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[25] + pc[23]*sin_q1) + ctrl_q_Gsum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x15 = ctrl_q_Gsum1 + ctrl_q_R1_1*x10 + Mc1_2*x11 + ctrl_q_csum1;
   const double x16 = -plant_q_Gsum1 - plant_q_csum1 + x14 + x15;
   const double x9 = dist_on*(pc[7] - x5*x6 - x7*x8);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x12 = Gc_2 + Mc1_2*x10 + pc[33]*x11 + cc_2;
   const double x13 = -G_2 - c_2 + x12 + x9;
   const double plant_q_R1_1 = pc[22] + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x13 + M2_2*x16);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x13 - M1_2*x16);
   dx[3] = M_x0_2;
   if (out) {
      out[0] = x15;
      out[1] = x12;
      out[2] = x14;
      out[3] = x9;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.1: flatness law (18-19) without DO
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_nominal_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[37], par5 = pc[25], cos_q2 = trig[3], sin_q2 = trig[2];
   const double plant_q_R1_2 = cos_q2*par5 + pc[26] + sin_q2*pc[23];
   const double M1_2 = -plant_q_R1_2;
   const double friction_fc1 = pc[5], x5 = pc[14], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[43] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[44] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[45] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[46] * state[3];
   const double x6 = pc[7]*q1_del1 + pc[12]*q2_del1;
   const double x8 = pc[8]*q1_del2 + pc[13]*q2_del2;
   const double plant_l2 = pc[1];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x9 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x7 = cos_q1_m_q2*plant_l2;
   const double x15 = pc[4] + x6*(cos_q1*plant_l1 + x7) + x8*(plant_l1*sin_q1 + x9);
   const double plant_q_A1_2 = cos_q2*pc[24] + par5*sin_q2;
   const double q2dot = state[3];
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double x3 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*x3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = pc[2];
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[22] + pc[20]*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[21] + pc[19]*sin_q1) + plant_q_Gsum2;
   const double q1d = ref[0], q1d_dot = ref[2];
   const double x11 = pc[15]*(-q1d_dot + q1dot) + pc[16]*(state[0] - q1d) + ref[4];
   const double q2d = ref[1], q2d_dot = ref[3];
   const double x12 = pc[17]*(-q2d_dot - x0) + pc[18]*(state[2] - q2d) + ref[5];
   const double par8 = pc[34];
   const double ctrl_q_R1_2 = cos_q2*par8 + pc[35] + sin_q2*pc[32];
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 + pc[36];
   const double ctrl_q_A1_2 = cos_q2*pc[33] + par8*sin_q2;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
   const double ctrl_g = pc[3];
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[31] + pc[29]*sin_q1_m_q2);
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[30] + pc[28]*sin_q1) + ctrl_q_Gsum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x16 = fmin(fmax(ctrl_q_Gsum1 + ctrl_q_R1_1*x11 + Mc1_2*x12 + ctrl_q_csum1, pc[39]), pc[6]);
   const double x17 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x15 + pc[40]*q1dot + x16 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x5)
   ));
   const double friction_fc2 = pc[10];
   const double x10 = pc[9] - x6*x7 - x8*x9;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x13 = fmin(fmax(Gc_2 + Mc1_2*x11 + pc[38]*x12 + cc_2, pc[41]), pc[11]);
   const double x14 = -G_2 - c_2 + dist_on*x10 + pc[42]*q2dot + x13 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x5)
   ));
   const double plant_q_R1_1 = pc[27] + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x14 + M2_2*x17);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x14 - M1_2*x17);
   dx[3] = M_x0_2;
   if (out) {
      out[0] = x16;
      out[1] = x13;
      out[2] = dist_on*x15;
      out[3] = dist_on*x10;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* closed loop, section 6.1: flatness law (18-19) without DO
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_nominal_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[20], x1 = pc[9], cos_q2 = trig[3];
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + pc[10];
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double x13 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[29] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[30] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[31] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[32] * state[3];
   const double x17 = pc[4]*q1_del1 + pc[7]*q2_del1;
   const double x19 = pc[5]*q1_del2 + pc[8]*q2_del2;
   const double plant_l2 = pc[1], sin_q2 = trig[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x20 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x18 = cos_q1_m_q2*plant_l2;
   const double x26 = dist_on*(pc[3] + x17*(cos_q1*plant_l1 + x18) + x19*(x13 + x20));
   const double x8 = sin_q2*x1;
   const double q2dot = state[3];
   const double x9 = 2*q1dot*q2dot;
   const double x10 = q2dot*q2dot;
   const double c_1 = pc[23]*sin_q2*x10 - x8*x9;
   const double x12 = pc[17]*sin_q1_m_q2;
   const double G_1 = pc[25]*sin_q1 + pc[24]*x13 + x12;
   const double q1d = ref[0], q1d_dot = ref[2];
   const double x22 = pc[13]*(-q1d_dot + q1dot) + pc[14]*(state[0] - q1d) + ref[4];
   const double q2d = ref[1], q2d_dot = ref[3];
   const double x23 = pc[15]*(-q2d_dot + q2dot) + pc[16]*(state[2] - q2d) + ref[5];
   const double x5 = pc[11];
   const double x6 = cos_q2*x5;
   const double Mc1_1 = pc[21] + 2*x6;
   const double Mc1_2 = x6 + pc[12];
   const double x14 = sin_q2*x5;
   const double cc_1 = pc[26]*sin_q2*x10 - x14*x9;
   const double x15 = pc[2]*sin_q1;
   const double x16 = pc[18]*sin_q1_m_q2;
   const double Gc_1 = pc[27]*x15 + pc[28]*x15 + x16;
   const double x27 = Gc_1 + Mc1_1*x22 + Mc1_2*x23 + cc_1;
   const double x28 = -G_1 - c_1 + x26 + x27;
   const double x21 = dist_on*(pc[6] - x17*x18 - x19*x20);
   const double x11 = q1dot*q1dot;
   const double c_2 = x11*x8;
   const double cc_2 = x11*x14;
   const double x24 = x16 + Mc1_2*x22 + pc[22]*x23 + cc_2;
   const double x25 = -x12 - c_2 + x21 + x24;
   const double M1_1 = pc[19] + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x25 + M2_2*x28);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x25 - M1_2*x28);
   dx[3] = M_x0_2;
   if (out) {
      out[0] = x27;
      out[1] = x24;
      out[2] = x26;
      out[3] = x21;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.1: flatness law (18-19) without DO
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_nominal_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[25], x1 = pc[13], cos_q2 = trig[3];
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + pc[14];
   const double friction_fc1 = pc[4], x17 = pc[17], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double x13 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[38] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[39] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[40] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[41] * state[3];
   const double x18 = pc[6]*q1_del1 + pc[11]*q2_del1;
   const double x20 = pc[7]*q1_del2 + pc[12]*q2_del2;
   const double plant_l2 = pc[1], sin_q2 = trig[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x21 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x19 = cos_q1_m_q2*plant_l2;
   const double x27 = pc[3] + x18*(cos_q1*plant_l1 + x19) + x20*(x13 + x21);
   const double x8 = sin_q2*x1;
   const double q2dot = state[3];
   const double x9 = 2*q1dot*q2dot;
   const double x10 = q2dot*q2dot;
   const double c_1 = pc[28]*sin_q2*x10 - x8*x9;
   const double x12 = pc[22]*sin_q1_m_q2;
   const double G_1 = pc[30]*sin_q1 + pc[29]*x13 + x12;
   const double q1d = ref[0], q1d_dot = ref[2];
   const double x23 = pc[18]*(-q1d_dot + q1dot) + pc[19]*(state[0] - q1d) + ref[4];
   const double q2d = ref[1], q2d_dot = ref[3];
   const double x24 = pc[20]*(-q2d_dot + q2dot) + pc[21]*(state[2] - q2d) + ref[5];
   const double x5 = pc[15];
   const double x6 = cos_q2*x5;
   const double Mc1_1 = pc[26] + 2*x6;
   const double Mc1_2 = x6 + pc[16];
   const double x14 = sin_q2*x5;
   const double cc_1 = pc[31]*sin_q2*x10 - x14*x9;
   const double x15 = pc[2]*sin_q1;
   const double x16 = pc[23]*sin_q1_m_q2;
   const double Gc_1 = pc[32]*x15 + pc[33]*x15 + x16;
   const double x28 = fmin(fmax(Gc_1 + Mc1_1*x23 + Mc1_2*x24 + cc_1, pc[34]), pc[5]);
   const double x29 = -G_1 - c_1 + dist_on*x27 + pc[35]*q1dot + x28 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x17)
   ));
   const double friction_fc2 = pc[9];
   const double x22 = pc[8] - x18*x19 - x20*x21;
   const double x11 = q1dot*q1dot;
   const double c_2 = x11*x8;
   const double cc_2 = x11*x14;
   const double x25 = fmin(fmax(x16 + Mc1_2*x23 + pc[27]*x24 + cc_2, pc[36]), pc[10]);
   const double x26 = -x12 - c_2 + dist_on*x22 + pc[37]*q2dot + x25 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x17)
   ));
   const double M1_1 = pc[24] + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x26 + M2_2*x29);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x26 - M1_2*x29);
   dx[3] = M_x0_2;
   if (out) {
      out[0] = x28;
      out[1] = x25;
      out[2] = dist_on*x27;
      out[3] = dist_on*x22;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* closed loop, section 6.2: flatness law with DO (12), full state
 *   in[6]: q1, q1dot, q2, q2dot, z1, z2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_do_full_state_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[34], par5 = pc[22], cos_q2 = trig[3], sin_q2 = trig[2];
   const double plant_q_R1_2 = cos_q2*par5 + pc[23] + sin_q2*pc[20];
   const double M1_2 = -plant_q_R1_2;
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[38] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[39] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[40] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[41] * state[3];
   const double x5 = pc[6]*q1_del1 + pc[10]*q2_del1;
   const double x7 = pc[7]*q1_del2 + pc[11]*q2_del2;
   const double plant_l2 = pc[1];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x8 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x6 = cos_q1_m_q2*plant_l2;
   const double x16 = dist_on*(pc[5] + x5*(cos_q1*plant_l1 + x6) + x7*(plant_l1*sin_q1 + x8));
   const double plant_q_A1_2 = cos_q2*pc[21] + par5*sin_q2;
   const double q2dot = state[3];
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double x3 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*x3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = pc[2];
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[19] + pc[17]*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[18] + pc[16]*sin_q1) + plant_q_Gsum2;
   const double q1d = ref[0], q1d_dot = ref[2];
   const double x10 = pc[4]*q1dot + state[4];
   const double x11 = pc[12]*(-q1d_dot + q1dot) + pc[13]*(state[0] - q1d) + ref[4] - x10;
   const double q2d = ref[1], q2d_dot = ref[3];
   const double x12 = pc[8]*q2dot + state[5];
   const double x13 = pc[14]*(-q2d_dot - x0) + pc[15]*(state[2] - q2d) + ref[5] - x12;
   const double par8 = pc[31];
   const double ctrl_q_R1_2 = cos_q2*par8 + pc[32] + sin_q2*pc[29];
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 + pc[33];
   const double ctrl_q_A1_2 = cos_q2*pc[30] + par8*sin_q2;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
   const double ctrl_g = pc[3];
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[28] + pc[26]*sin_q1_m_q2);
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[27] + pc[25]*sin_q1) + ctrl_q_Gsum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x17 = ctrl_q_Gsum1 + ctrl_q_R1_1*x11 + Mc1_2*x13 + ctrl_q_csum1;
   const double x18 = -plant_q_Gsum1 - plant_q_csum1 + x16 + x17;
   const double x9 = dist_on*(pc[9] - x5*x6 - x7*x8);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Mc2_2 = pc[35];
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x14 = Gc_2 + Mc1_2*x11 + Mc2_2*x13 + cc_2;
   const double x15 = -G_2 - c_2 + x14 + x9;
   const double plant_q_R1_1 = pc[24] + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x15 + M2_2*x18);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x15 - M1_2*x18);
   dx[3] = M_x0_2;
   const double par10 = pc[36];
   dx[4] = par10*x10 + par10*x11;
   const double par11 = pc[37];
   dx[5] = par11*x12 + par11*x13;
   if (out) {
      out[0] = x17;
      out[1] = x14;
      out[2] = x16;
      out[3] = x9;
      out[4] = x10;
      out[5] = x12;
      out[6] = ctrl_q_R1_1*x10 + Mc1_2*x12;
      out[7] = Mc1_2*x10 + Mc2_2*x12;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   in[6]: q1, q1dot, q2, q2dot, z1, z2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_do_full_state_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[39], par1 = pc[27], cos_q2 = trig[3], sin_q2 = trig[2];
   const double plant_q_R1_2 = cos_q2*par1 + pc[28] + sin_q2*pc[25];
   const double M1_2 = -plant_q_R1_2;
   const double friction_fc1 = pc[8], x17 = pc[20], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[48] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[49] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[50] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[51] * state[3];
   const double x18 = pc[10]*q1_del1 + pc[18]*q2_del1;
   const double x20 = pc[11]*q1_del2 + pc[19]*q2_del2;
   const double plant_l2 = pc[1];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x21 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x19 = cos_q1_m_q2*plant_l2;
   const double x24 = pc[7] + x18*(cos_q1*plant_l1 + x19) + x20*(plant_l1*sin_q1 + x21);
   const double plant_q_A1_2 = cos_q2*pc[26] + par1*sin_q2;
   const double q2dot = state[3];
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double x3 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*x3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = pc[2];
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[24] + pc[22]*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[23] + pc[21]*sin_q1) + plant_q_Gsum2;
   const double q1d = ref[0], q1d_dot = ref[2];
   const double x5 = pc[6]*q1dot + state[4];
   const double x6 = pc[5]*(-q1d_dot + q1dot) + pc[4]*(state[0] - q1d) - ref[4] + x5;
   const double x7 = -x6;
   const double q2d = ref[1], q2d_dot = ref[3];
   const double x8 = pc[14]*q2dot + state[5];
   const double x9 = pc[13]*(-q2d_dot - x0) + pc[12]*(state[2] - q2d) - ref[5] + x8;
   const double x10 = -x9;
   const double par4 = pc[36];
   const double ctrl_q_R1_2 = cos_q2*par4 + pc[37] + sin_q2*pc[34];
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 + pc[38];
   const double ctrl_q_A1_2 = cos_q2*pc[35] + par4*sin_q2;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
   const double ctrl_g = pc[3];
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[33] + pc[31]*sin_q1_m_q2);
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[32] + pc[30]*sin_q1) + ctrl_q_Gsum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x11 = ctrl_q_Gsum1 + ctrl_q_R1_1*x7 + Mc1_2*x10 + ctrl_q_csum1;
   const double x12 = fmin(fmax(x11, pc[41]), pc[9]);
   const double x13 = -x12;
   const double x25 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x24 + pc[42]*q1dot - x13 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x17)
   ));
   const double friction_fc2 = pc[16];
   const double x22 = pc[15] - x18*x19 - x20*x21;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Mc2_2 = pc[40];
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x14 = Gc_2 + Mc1_2*x7 + Mc2_2*x10 + cc_2;
   const double x15 = fmin(fmax(x14, pc[43]), pc[17]);
   const double x16 = -x15;
   const double x23 = -G_2 - c_2 + dist_on*x22 + pc[44]*q2dot - x16 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x17)
   ));
   const double plant_q_R1_1 = pc[29] + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x23 + M2_2*x25);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x23 - M1_2*x25);
   dx[3] = M_x0_2;
   const double par11 = pc[46];
   const double excess1 = x11 + x13;
   const double excess2 = x14 + x16;
   const double Mc_det = ctrl_q_R1_1*Mc2_2 - (Mc1_2*Mc1_2);
   const double Mc_idet = 1.0/Mc_det;
   const double Mc_x0_1 = Mc_idet*(Mc1_2*excess2 + excess1*pc[45]);
   dx[4] = par11*x5 + par11*(Mc_x0_1 - x6);
   const double par12 = pc[47];
   const double Mc_x0_2 = Mc_idet*(-ctrl_q_R1_1*excess2 + Mc1_2*excess1);
   dx[5] = par12*x8 + par12*(Mc_x0_2 - x9);
   if (out) {
      out[0] = x12;
      out[1] = x15;
      out[2] = dist_on*x24;
      out[3] = dist_on*x22;
      out[4] = x5;
      out[5] = x8;
      out[6] = ctrl_q_R1_1*x5 + Mc1_2*x8;
      out[7] = Mc1_2*x5 + Mc2_2*x8;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* closed loop, section 6.2: flatness law with DO (12), full state
 *   in[6]: q1, q1dot, q2, q2dot, z1, z2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_do_full_state_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[22], x1 = pc[11], cos_q2 = trig[3];
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + pc[12];
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double x13 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[33] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[34] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[35] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[36] * state[3];
   const double x17 = pc[5]*q1_del1 + pc[9]*q2_del1;
   const double x19 = pc[6]*q1_del2 + pc[10]*q2_del2;
   const double plant_l2 = pc[1], sin_q2 = trig[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x20 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x18 = cos_q1_m_q2*plant_l2;
   const double x28 = dist_on*(pc[4] + x17*(cos_q1*plant_l1 + x18) + x19*(x13 + x20));
   const double x8 = sin_q2*x1;
   const double q2dot = state[3];
   const double x9 = 2*q1dot*q2dot;
   const double x10 = q2dot*q2dot;
   const double c_1 = pc[25]*sin_q2*x10 - x8*x9;
   const double x12 = pc[19]*sin_q1_m_q2;
   const double G_1 = pc[27]*sin_q1 + pc[26]*x13 + x12;
   const double q1d = ref[0], q1d_dot = ref[2];
   const double x22 = pc[3]*q1dot + state[4];
   const double x23 = pc[15]*(-q1d_dot + q1dot) + pc[16]*(state[0] - q1d) + ref[4] - x22;
   const double q2d = ref[1], q2d_dot = ref[3];
   const double x24 = pc[7]*q2dot + state[5];
   const double x25 = pc[17]*(-q2d_dot + q2dot) + pc[18]*(state[2] - q2d) + ref[5] - x24;
   const double x5 = pc[13];
   const double x6 = cos_q2*x5;
   const double Mc1_1 = pc[23] + 2*x6;
   const double Mc1_2 = x6 + pc[14];
   const double x14 = sin_q2*x5;
   const double cc_1 = pc[28]*sin_q2*x10 - x14*x9;
   const double x15 = pc[2]*sin_q1;
   const double x16 = pc[20]*sin_q1_m_q2;
   const double Gc_1 = pc[29]*x15 + pc[30]*x15 + x16;
   const double x29 = Gc_1 + Mc1_1*x23 + Mc1_2*x25 + cc_1;
   const double x30 = -G_1 - c_1 + x28 + x29;
   const double x21 = dist_on*(pc[8] - x17*x18 - x19*x20);
   const double x11 = q1dot*q1dot;
   const double c_2 = x11*x8;
   const double Mc2_2 = pc[24];
   const double cc_2 = x11*x14;
   const double x26 = x16 + Mc1_2*x23 + Mc2_2*x25 + cc_2;
   const double x27 = -x12 - c_2 + x21 + x26;
   const double M1_1 = pc[21] + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x27 + M2_2*x30);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x27 - M1_2*x30);
   dx[3] = M_x0_2;
   const double par14 = pc[31];
   dx[4] = par14*x22 + par14*x23;
   const double par15 = pc[32];
   dx[5] = par15*x24 + par15*x25;
   if (out) {
      out[0] = x29;
      out[1] = x26;
      out[2] = x28;
      out[3] = x21;
      out[4] = x22;
      out[5] = x24;
      out[6] = Mc1_1*x22 + Mc1_2*x24;
      out[7] = Mc1_2*x22 + Mc2_2*x24;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   in[6]: q1, q1dot, q2, q2dot, z1, z2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_do_full_state_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[27], x1 = pc[19], cos_q2 = trig[3];
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + pc[20];
   const double friction_fc1 = pc[7], x29 = pc[23], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double x13 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[43] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[44] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[45] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[46] * state[3];
   const double x30 = pc[9]*q1_del1 + pc[17]*q2_del1;
   const double x32 = pc[10]*q1_del2 + pc[18]*q2_del2;
   const double plant_l2 = pc[1], sin_q2 = trig[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x33 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x31 = cos_q1_m_q2*plant_l2;
   const double x36 = pc[6] + x30*(cos_q1*plant_l1 + x31) + x32*(x13 + x33);
   const double x8 = sin_q2*x1;
   const double q2dot = state[3];
   const double x9 = 2*q1dot*q2dot;
   const double x10 = q2dot*q2dot;
   const double c_1 = pc[30]*sin_q2*x10 - x8*x9;
   const double x12 = pc[24]*sin_q1_m_q2;
   const double G_1 = pc[31]*x13 + pc[32]*sin_q1 + x12;
   const double q1d = ref[0], q1d_dot = ref[2];
   const double x17 = pc[5]*q1dot + state[4];
   const double x18 = pc[4]*(-q1d_dot + q1dot) + pc[3]*(state[0] - q1d) - ref[4] + x17;
   const double x19 = -x18;
   const double q2d = ref[1], q2d_dot = ref[3];
   const double x20 = pc[13]*q2dot + state[5];
   const double x21 = pc[12]*(-q2d_dot + q2dot) + pc[11]*(state[2] - q2d) - ref[5] + x20;
   const double x22 = -x21;
   const double x5 = pc[21];
   const double x6 = cos_q2*x5;
   const double Mc1_1 = pc[28] + 2*x6;
   const double Mc1_2 = x6 + pc[22];
   const double x14 = sin_q2*x5;
   const double cc_1 = pc[33]*sin_q2*x10 - x14*x9;
   const double x15 = pc[2]*sin_q1;
   const double x16 = pc[25]*sin_q1_m_q2;
   const double Gc_1 = pc[34]*x15 + pc[35]*x15 + x16;
   const double x23 = Gc_1 + Mc1_1*x19 + Mc1_2*x22 + cc_1;
   const double x24 = fmin(fmax(x23, pc[36]), pc[8]);
   const double x25 = -x24;
   const double x37 = -G_1 - c_1 + dist_on*x36 + pc[37]*q1dot - x25 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x29)
   ));
   const double friction_fc2 = pc[15];
   const double x34 = pc[14] - x30*x31 - x32*x33;
   const double x11 = q1dot*q1dot;
   const double c_2 = x11*x8;
   const double Mc2_2 = pc[29];
   const double cc_2 = x11*x14;
   const double x26 = x16 + Mc1_2*x19 + Mc2_2*x22 + cc_2;
   const double x27 = fmin(fmax(x26, pc[38]), pc[16]);
   const double x28 = -x27;
   const double x35 = -x12 - c_2 + dist_on*x34 + pc[39]*q2dot - x28 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x29)
   ));
   const double M1_1 = pc[26] + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x35 + M2_2*x37);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x35 - M1_2*x37);
   dx[3] = M_x0_2;
   const double par15 = pc[41];
   const double excess1 = x23 + x25;
   const double excess2 = x26 + x28;
   const double Mc_det = Mc1_1*Mc2_2 - (Mc1_2*Mc1_2);
   const double Mc_idet = 1.0/Mc_det;
   const double Mc_x0_1 = Mc_idet*(Mc1_2*excess2 + excess1*pc[40]);
   dx[4] = par15*x17 + par15*(Mc_x0_1 - x18);
   const double par16 = pc[42];
   const double Mc_x0_2 = Mc_idet*(-Mc1_1*excess2 + Mc1_2*excess1);
   dx[5] = par16*x20 + par16*(Mc_x0_2 - x21);
   if (out) {
      out[0] = x24;
      out[1] = x27;
      out[2] = dist_on*x36;
      out[3] = dist_on*x34;
      out[4] = x17;
      out[5] = x20;
      out[6] = Mc1_1*x17 + Mc1_2*x20;
      out[7] = Mc1_2*x17 + Mc2_2*x20;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* closed loop, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_hgo_do_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[35], par1 = pc[23], cos_q2 = trig[3], sin_q2 = trig[2];
   const double plant_q_R1_2 = cos_q2*par1 + pc[24] + sin_q2*pc[21];
   const double M1_2 = -plant_q_R1_2;
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[43] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[44] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[45] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[46] * state[3];
   const double x3 = pc[9]*q1_del1 + pc[15]*q2_del1;
   const double x5 = pc[10]*q1_del2 + pc[16]*q2_del2;
   const double plant_l2 = pc[1];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x6 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x4 = cos_q1_m_q2*plant_l2;
   const double x19 = dist_on*(pc[8] + x3*(cos_q1*plant_l1 + x4) + x5*(plant_l1*sin_q1 + x6));
   const double plant_q_A1_2 = cos_q2*pc[22] + par1*sin_q2;
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = pc[2];
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[20] + pc[18]*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[19] + pc[17]*sin_q1) + plant_q_Gsum2;
   const double q1d = ref[0], q1d_dot = ref[2], what1 = state[5];
   const double x8 = -what1;
   const double x9 = -state[4];
   const double x10 = pc[7]*what1 + state[8];
   const double x11 = pc[6]*(-q1d_dot - x8) + pc[5]*(-q1d - x9) - ref[4] + x10;
   const double x12 = -x11;
   const double q2d = ref[1], q2d_dot = ref[3], what2 = state[7];
   const double x1 = -what2;
   const double x13 = -state[6];
   const double x14 = pc[13]*what2 + state[9];
   const double x15 = pc[12]*(-q2d_dot - x1) + pc[11]*(-q2d - x13) - ref[5] + x14;
   const double x16 = -x15;
   const double cos_qhat2 = trig[7], sin_qhat2 = trig[6], par4 = pc[32];
   const double ctrl_qhat_R1_2 = cos_qhat2*par4 + pc[33] + sin_qhat2*pc[30];
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 + pc[34];
   const double ctrl_qhat_A1_2 = cos_qhat2*pc[31] + par4*sin_qhat2;
   const double ctrl_qhat_w2 = what1 + x1;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_csum2;
   const double cos_qhat1 = trig[5], sin_qhat1 = trig[4], ctrl_g = pc[3];
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*pc[29] + pc[27]*sin_qhat1_m_qhat2);
   const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*pc[28] + pc[26]*sin_qhat1) + ctrl_qhat_Gsum2;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   const double x20 = ctrl_qhat_Gsum1 + ctrl_qhat_R1_1*x12 + Mc1_2*x16 + ctrl_qhat_csum1;
   const double x21 = -plant_q_Gsum1 - plant_q_csum1 + x19 + x20;
   const double x7 = dist_on*(pc[14] - x3*x4 - x5*x6);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Mc2_2 = pc[36];
   const double cc_2 = -ctrl_qhat_csum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   const double x17 = Gc_2 + Mc1_2*x12 + Mc2_2*x16 + cc_2;
   const double x18 = -G_2 - c_2 + x17 + x7;
   const double plant_q_R1_1 = pc[25] + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x18 + M2_2*x21);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x18 - M1_2*x21);
   dx[3] = M_x0_2;
   const double x22 = -state[0] - x9;
   dx[4] = pc[37]*x22 - x8;
   const double hgo_uses_tauhat = pc[4];
   dx[5] = hgo_uses_tauhat*x10 + pc[38]*x22 - x11;
   const double x23 = -state[2] - x13;
   dx[6] = pc[39]*x23 - x1;
   dx[7] = hgo_uses_tauhat*x14 + pc[40]*x23 - x15;
   const double par10 = pc[41];
   dx[8] = par10*x10 + par10*x12;
   const double par11 = pc[42];
   dx[9] = par11*x14 + par11*x16;
   if (out) {
      out[0] = x20;
      out[1] = x17;
      out[2] = x19;
      out[3] = x7;
      out[4] = x10;
      out[5] = x14;
      out[6] = ctrl_qhat_R1_1*x10 + Mc1_2*x14;
      out[7] = Mc1_2*x10 + Mc2_2*x14;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_hgo_do_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[40], par1 = pc[28], cos_q2 = trig[3], sin_q2 = trig[2];
   const double plant_q_R1_2 = cos_q2*par1 + pc[29] + sin_q2*pc[26];
   const double M1_2 = -plant_q_R1_2;
   const double friction_fc1 = pc[9], x18 = pc[21], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[53] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[54] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[55] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[56] * state[3];
   const double x19 = pc[11]*q1_del1 + pc[19]*q2_del1;
   const double x21 = pc[12]*q1_del2 + pc[20]*q2_del2;
   const double plant_l2 = pc[1];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x22 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x20 = cos_q1_m_q2*plant_l2;
   const double x25 = pc[8] + x19*(cos_q1*plant_l1 + x20) + x21*(plant_l1*sin_q1 + x22);
   const double plant_q_A1_2 = cos_q2*pc[27] + par1*sin_q2;
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = pc[2];
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[25] + pc[23]*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[24] + pc[22]*sin_q1) + plant_q_Gsum2;
   const double q1d = ref[0], q1d_dot = ref[2], what1 = state[5];
   const double x3 = -what1;
   const double x4 = -state[4];
   const double x5 = pc[7]*what1 + state[8];
   const double x6 = pc[6]*(-q1d_dot - x3) + pc[5]*(-q1d - x4) - ref[4] + x5;
   const double x7 = -x6;
   const double q2d = ref[1], q2d_dot = ref[3], what2 = state[7];
   const double x1 = -what2;
   const double x8 = -state[6];
   const double x9 = pc[15]*what2 + state[9];
   const double x10 = pc[14]*(-q2d_dot - x1) + pc[13]*(-q2d - x8) - ref[5] + x9;
   const double x11 = -x10;
   const double cos_qhat2 = trig[7], sin_qhat2 = trig[6], par4 = pc[37];
   const double ctrl_qhat_R1_2 = cos_qhat2*par4 + pc[38] + sin_qhat2*pc[35];
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 + pc[39];
   const double ctrl_qhat_A1_2 = cos_qhat2*pc[36] + par4*sin_qhat2;
   const double ctrl_qhat_w2 = what1 + x1;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_csum2;
   const double cos_qhat1 = trig[5], sin_qhat1 = trig[4], ctrl_g = pc[3];
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*pc[34] + pc[32]*sin_qhat1_m_qhat2);
   const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*pc[33] + pc[31]*sin_qhat1) + ctrl_qhat_Gsum2;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   const double x12 = ctrl_qhat_Gsum1 + ctrl_qhat_R1_1*x7 + Mc1_2*x11 + ctrl_qhat_csum1;
   const double x13 = fmin(fmax(x12, pc[42]), pc[10]);
   const double x14 = -x13;
   const double x26 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x25 + pc[43]*q1dot - x14 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x18)
   ));
   const double friction_fc2 = pc[17];
   const double x23 = pc[16] - x19*x20 - x21*x22;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Mc2_2 = pc[41];
   const double cc_2 = -ctrl_qhat_csum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   const double x15 = Gc_2 + Mc1_2*x7 + Mc2_2*x11 + cc_2;
   const double x16 = fmin(fmax(x15, pc[44]), pc[18]);
   const double x17 = -x16;
   const double x24 = -G_2 - c_2 + dist_on*x23 + pc[45]*q2dot - x17 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x18)
   ));
   const double plant_q_R1_1 = pc[30] + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x24 + M2_2*x26);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x24 - M1_2*x26);
   dx[3] = M_x0_2;
   const double x29 = -state[0] - x4;
   dx[4] = pc[47]*x29 - x3;
   const double hgo_uses_tauhat = pc[4];
   const double excess1 = x12 + x14;
   const double excess2 = x15 + x17;
   const double Mc_det = ctrl_qhat_R1_1*Mc2_2 - (Mc1_2*Mc1_2);
   const double Mc_idet = 1.0/Mc_det;
   const double x27 = Mc_idet*(Mc1_2*excess2 + excess1*pc[46]);
   dx[5] = x27 + hgo_uses_tauhat*x5 + pc[48]*x29 - x6;
   const double x30 = -state[2] - x8;
   dx[6] = pc[49]*x30 - x1;
   const double x28 = Mc_idet*(-ctrl_qhat_R1_1*excess2 + Mc1_2*excess1);
   dx[7] = x28 + hgo_uses_tauhat*x9 + pc[50]*x30 - x10;
   const double par15 = pc[51];
   dx[8] = par15*x5 + par15*(x27 - x6);
   const double par16 = pc[52];
   dx[9] = par16*x9 + par16*(x28 - x10);
   if (out) {
      out[0] = x13;
      out[1] = x16;
      out[2] = dist_on*x25;
      out[3] = dist_on*x23;
      out[4] = x5;
      out[5] = x9;
      out[6] = ctrl_qhat_R1_1*x5 + Mc1_2*x9;
      out[7] = Mc1_2*x5 + Mc2_2*x9;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* closed loop, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_hgo_do_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[23], x1 = pc[16], cos_q2 = trig[3];
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + pc[17];
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double x10 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[38] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[39] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[40] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[41] * state[3];
   const double x14 = pc[8]*q1_del1 + pc[14]*q2_del1;
   const double x16 = pc[9]*q1_del2 + pc[15]*q2_del2;
   const double plant_l2 = pc[1], sin_q2 = trig[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x17 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x15 = cos_q1_m_q2*plant_l2;
   const double x31 = dist_on*(pc[7] + x14*(cos_q1*plant_l1 + x15) + x16*(x10 + x17));
   const double q2dot = state[3];
   const double x8 = sin_q2*x1;
   const double c_1 = pc[26]*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
   const double x9 = pc[20]*sin_q1_m_q2;
   const double G_1 = pc[27]*x10 + pc[28]*sin_q1 + x9;
   const double q1d = ref[0], q1d_dot = ref[2], what1 = state[5];
   const double x19 = -what1;
   const double x20 = -state[4];
   const double x21 = pc[6]*what1 + state[8];
   const double x22 = pc[5]*(-q1d_dot - x19) + pc[4]*(-q1d - x20) - ref[4] + x21;
   const double x23 = -x22;
   const double q2d = ref[1], q2d_dot = ref[3], what2 = state[7];
   const double x24 = -what2;
   const double x25 = -state[6];
   const double x26 = pc[12]*what2 + state[9];
   const double x27 = pc[11]*(-q2d_dot - x24) + pc[10]*(-q2d - x25) - ref[5] + x26;
   const double x28 = -x27;
   const double cos_qhat2 = trig[7], x5 = pc[18];
   const double x6 = cos_qhat2*x5;
   const double Mc1_1 = pc[24] + 2*x6;
   const double Mc1_2 = x6 + pc[19];
   const double sin_qhat2 = trig[6];
   const double x11 = sin_qhat2*x5;
   const double cc_1 = pc[29]*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
   const double sin_qhat1 = trig[4];
   const double x12 = pc[2]*sin_qhat1;
   const double sin_qhat1_m_qhat2 = -trig[5]*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double x13 = pc[21]*sin_qhat1_m_qhat2;
   const double Gc_1 = pc[30]*x12 + pc[31]*x12 + x13;
   const double x32 = Gc_1 + Mc1_1*x23 + Mc1_2*x28 + cc_1;
   const double x33 = -G_1 - c_1 + x31 + x32;
   const double x18 = dist_on*(pc[13] - x14*x15 - x16*x17);
   const double c_2 = x8*(q1dot*q1dot);
   const double Mc2_2 = pc[25];
   const double cc_2 = x11*(what1*what1);
   const double x29 = x13 + Mc1_2*x23 + Mc2_2*x28 + cc_2;
   const double x30 = -x9 - c_2 + x18 + x29;
   const double M1_1 = pc[22] + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x30 + M2_2*x33);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x30 - M1_2*x33);
   dx[3] = M_x0_2;
   const double x34 = -state[0] - x20;
   dx[4] = pc[32]*x34 - x19;
   const double hgo_uses_tauhat = pc[3];
   dx[5] = hgo_uses_tauhat*x21 + pc[33]*x34 - x22;
   const double x35 = -state[2] - x25;
   dx[6] = pc[34]*x35 - x24;
   dx[7] = hgo_uses_tauhat*x26 + pc[35]*x35 - x27;
   const double par14 = pc[36];
   dx[8] = par14*x21 + par14*x23;
   const double par15 = pc[37];
   dx[9] = par15*x26 + par15*x28;
   if (out) {
      out[0] = x32;
      out[1] = x29;
      out[2] = x31;
      out[3] = x18;
      out[4] = x21;
      out[5] = x26;
      out[6] = Mc1_1*x21 + Mc1_2*x26;
      out[7] = Mc1_2*x21 + Mc2_2*x26;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_hgo_do_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[28], x1 = pc[20], cos_q2 = trig[3];
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + pc[21];
   const double friction_fc1 = pc[8], x30 = pc[24], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double x10 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[48] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[49] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[50] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[51] * state[3];
   const double x31 = pc[10]*q1_del1 + pc[18]*q2_del1;
   const double x33 = pc[11]*q1_del2 + pc[19]*q2_del2;
   const double plant_l2 = pc[1], sin_q2 = trig[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x34 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x32 = cos_q1_m_q2*plant_l2;
   const double x37 = pc[7] + x31*(cos_q1*plant_l1 + x32) + x33*(x10 + x34);
   const double q2dot = state[3];
   const double x8 = sin_q2*x1;
   const double c_1 = pc[31]*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
   const double x9 = pc[25]*sin_q1_m_q2;
   const double G_1 = pc[32]*x10 + pc[33]*sin_q1 + x9;
   const double q1d = ref[0], q1d_dot = ref[2], what1 = state[5];
   const double x14 = -what1;
   const double x15 = -state[4];
   const double x16 = pc[6]*what1 + state[8];
   const double x17 = pc[5]*(-q1d_dot - x14) + pc[4]*(-q1d - x15) - ref[4] + x16;
   const double x18 = -x17;
   const double q2d = ref[1], q2d_dot = ref[3], what2 = state[7];
   const double x19 = -what2;
   const double x20 = -state[6];
   const double x21 = pc[14]*what2 + state[9];
   const double x22 = pc[13]*(-q2d_dot - x19) + pc[12]*(-q2d - x20) - ref[5] + x21;
   const double x23 = -x22;
   const double cos_qhat2 = trig[7], x5 = pc[22];
   const double x6 = cos_qhat2*x5;
   const double Mc1_1 = pc[29] + 2*x6;
   const double Mc1_2 = x6 + pc[23];
   const double sin_qhat2 = trig[6];
   const double x11 = sin_qhat2*x5;
   const double cc_1 = pc[34]*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
   const double sin_qhat1 = trig[4];
   const double x12 = pc[2]*sin_qhat1;
   const double sin_qhat1_m_qhat2 = -trig[5]*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double x13 = pc[26]*sin_qhat1_m_qhat2;
   const double Gc_1 = pc[35]*x12 + pc[36]*x12 + x13;
   const double x24 = Gc_1 + Mc1_1*x18 + Mc1_2*x23 + cc_1;
   const double x25 = fmin(fmax(x24, pc[37]), pc[9]);
   const double x26 = -x25;
   const double x38 = -G_1 - c_1 + dist_on*x37 + pc[38]*q1dot - x26 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x30)
   ));
   const double friction_fc2 = pc[16];
   const double x35 = pc[15] - x31*x32 - x33*x34;
   const double c_2 = x8*(q1dot*q1dot);
   const double Mc2_2 = pc[30];
   const double cc_2 = x11*(what1*what1);
   const double x27 = x13 + Mc1_2*x18 + Mc2_2*x23 + cc_2;
   const double x28 = fmin(fmax(x27, pc[39]), pc[17]);
   const double x29 = -x28;
   const double x36 = -x9 - c_2 + dist_on*x35 + pc[40]*q2dot - x29 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x30)
   ));
   const double M1_1 = pc[27] + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x36 + M2_2*x38);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x36 - M1_2*x38);
   dx[3] = M_x0_2;
   const double x41 = -state[0] - x15;
   dx[4] = pc[42]*x41 - x14;
   const double hgo_uses_tauhat = pc[3];
   const double excess1 = x24 + x26;
   const double excess2 = x27 + x29;
   const double Mc_det = Mc1_1*Mc2_2 - (Mc1_2*Mc1_2);
   const double Mc_idet = 1.0/Mc_det;
   const double x39 = Mc_idet*(Mc1_2*excess2 + excess1*pc[41]);
   dx[5] = x39 + hgo_uses_tauhat*x16 + pc[43]*x41 - x17;
   const double x42 = -state[2] - x20;
   dx[6] = pc[44]*x42 - x19;
   const double x40 = Mc_idet*(-Mc1_1*excess2 + Mc1_2*excess1);
   dx[7] = x40 + hgo_uses_tauhat*x21 + pc[45]*x42 - x22;
   const double par19 = pc[46];
   dx[8] = par19*x16 + par19*(x39 - x17);
   const double par20 = pc[47];
   dx[9] = par20*x21 + par20*(x40 - x22);
   if (out) {
      out[0] = x25;
      out[1] = x28;
      out[2] = dist_on*x37;
      out[3] = dist_on*x35;
      out[4] = x16;
      out[5] = x21;
      out[6] = Mc1_1*x16 + Mc1_2*x21;
      out[7] = Mc1_2*x16 + Mc2_2*x21;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* closed loop, beyond the paper: momentum DO, full state
 *   in[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_do_full_state_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[34], par5 = pc[22], cos_q2 = trig[3], sin_q2 = trig[2];
   const double plant_q_R1_2 = cos_q2*par5 + pc[23] + sin_q2*pc[20];
   const double M1_2 = -plant_q_R1_2;
   const double plant_q_R1_1 = pc[24] + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[36] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[37] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[38] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[39] * state[3];
   const double x9 = pc[6]*q1_del1 + pc[10]*q2_del1;
   const double x11 = pc[7]*q1_del2 + pc[11]*q2_del2;
   const double plant_l2 = pc[1];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x12 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x10 = cos_q1_m_q2*plant_l2;
   const double x19 = dist_on*(pc[5] + x11*(plant_l1*sin_q1 + x12) + x9*(cos_q1*plant_l1 + x10));
   const double plant_q_A1_2 = cos_q2*pc[21] + par5*sin_q2;
   const double q2dot = state[3];
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double x3 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*x3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = pc[2];
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[19] + pc[17]*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[18] + pc[16]*sin_q1) + plant_q_Gsum2;
   const double ctrl_g = pc[3];
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[28] + pc[26]*sin_q1_m_q2);
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[27] + pc[25]*sin_q1) + ctrl_q_Gsum2;
   const double q1d = ref[0], q1d_dot = ref[2];
   const double x14 = pc[12]*(-q1d_dot + q1dot) + pc[13]*(state[0] - q1d) + ref[4];
   const double q2d = ref[1], q2d_dot = ref[3];
   const double x15 = pc[14]*(-q2d_dot - x0) + pc[15]*(state[2] - q2d) + ref[5];
   const double par8 = pc[31];
   const double ctrl_q_R1_2 = cos_q2*par8 + pc[32] + sin_q2*pc[29];
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 + pc[33];
   const double ctrl_q_A1_2 = cos_q2*pc[30] + par8*sin_q2;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x7 = pc[4]*(ctrl_q_R1_1*q1dot + Mc1_2*q2dot - state[4]);
   const double x20 = ctrl_q_R1_1*x14 + Mc1_2*x15 + ctrl_q_csum1 - x7;
   const double x21 = ctrl_q_Gsum1 + x20;
   const double x22 = -plant_q_Gsum1 - plant_q_csum1 + x19 + x21;
   const double x13 = dist_on*(pc[9] - x10*x9 - x11*x12);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double Mc2_2 = pc[35];
   const double x8 = pc[8]*(Mc1_2*q1dot + Mc2_2*q2dot - state[5]);
   const double cc_2 = -ctrl_q_csum2;
   const double x16 = Mc1_2*x14 + Mc2_2*x15 + cc_2 - x8;
   const double x17 = Gc_2 + x16;
   const double x18 = -G_2 - c_2 + x13 + x17;
   const double M_x0_1 = M_idet*(-M1_2*x18 + M2_2*x22);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x18 - M1_2*x22);
   dx[3] = M_x0_2;
   const double x5 = ctrl_q_A1_2*x1*q1dot;
   const double x6 = -x5;
   const double ctrl_q_tsum1 = -x5 - x6;
   dx[4] = ctrl_q_tsum1 + x20 + x7;
   dx[5] = x16 + x6 + x8;
   if (out) {
      out[0] = x21;
      out[1] = x17;
      out[2] = x19;
      out[3] = x13;
      const double Mc_det = ctrl_q_R1_1*Mc2_2 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double Mc_x0_1 = Mc_idet*(-Mc1_2*x8 + Mc2_2*x7);
      out[4] = Mc_x0_1;
      const double Mc_x0_2 = Mc_idet*(ctrl_q_R1_1*x8 - Mc1_2*x7);
      out[5] = Mc_x0_2;
      out[6] = x7;
      out[7] = x8;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: momentum DO, full state
 *   in[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_do_full_state_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[39], par5 = pc[27], cos_q2 = trig[3], sin_q2 = trig[2];
   const double plant_q_R1_2 = cos_q2*par5 + pc[28] + sin_q2*pc[25];
   const double M1_2 = -plant_q_R1_2;
   const double plant_q_R1_1 = pc[29] + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double friction_fc1 = pc[6], x19 = pc[20], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[45] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[46] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[47] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[48] * state[3];
   const double x20 = pc[8]*q1_del1 + pc[14]*q2_del1;
   const double x22 = pc[9]*q1_del2 + pc[15]*q2_del2;
   const double plant_l2 = pc[1];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x23 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x21 = cos_q1_m_q2*plant_l2;
   const double x26 = pc[5] + x20*(cos_q1*plant_l1 + x21) + x22*(plant_l1*sin_q1 + x23);
   const double plant_q_A1_2 = cos_q2*pc[26] + par5*sin_q2;
   const double q2dot = state[3];
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double x3 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*x3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = pc[2];
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[24] + pc[22]*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[23] + pc[21]*sin_q1) + plant_q_Gsum2;
   const double ctrl_g = pc[3];
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[33] + pc[31]*sin_q1_m_q2);
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[32] + pc[30]*sin_q1) + ctrl_q_Gsum2;
   const double q1d = ref[0], q1d_dot = ref[2];
   const double x8 = pc[16]*(-q1d_dot + q1dot) + pc[17]*(state[0] - q1d) + ref[4];
   const double q2d = ref[1], q2d_dot = ref[3];
   const double x9 = pc[18]*(-q2d_dot - x0) + pc[19]*(state[2] - q2d) + ref[5];
   const double par8 = pc[36];
   const double ctrl_q_R1_2 = cos_q2*par8 + pc[37] + sin_q2*pc[34];
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 + pc[38];
   const double ctrl_q_A1_2 = cos_q2*pc[35] + par8*sin_q2;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x7 = pc[4]*(ctrl_q_R1_1*q1dot + Mc1_2*q2dot - state[4]);
   const double x10 = ctrl_q_R1_1*x8 + Mc1_2*x9 + ctrl_q_csum1 - x7;
   const double x11 = ctrl_q_Gsum1 + x10;
   const double x12 = fmin(fmax(x11, pc[41]), pc[7]);
   const double x13 = -x12;
   const double x27 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x26 + pc[42]*q1dot - x13 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x19)
   ));
   const double friction_fc2 = pc[12];
   const double x24 = pc[11] - x20*x21 - x22*x23;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double Mc2_2 = pc[40];
   const double x14 = pc[10]*(Mc1_2*q1dot + Mc2_2*q2dot - state[5]);
   const double cc_2 = -ctrl_q_csum2;
   const double x15 = Mc1_2*x8 + Mc2_2*x9 + cc_2 - x14;
   const double x16 = Gc_2 + x15;
   const double x17 = fmin(fmax(x16, pc[43]), pc[13]);
   const double x18 = -x17;
   const double x25 = -G_2 - c_2 + dist_on*x24 + pc[44]*q2dot - x18 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x19)
   ));
   const double M_x0_1 = M_idet*(-M1_2*x25 + M2_2*x27);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x25 - M1_2*x27);
   dx[3] = M_x0_2;
   const double x5 = ctrl_q_A1_2*x1*q1dot;
   const double x6 = -x5;
   const double ctrl_q_tsum1 = -x5 - x6;
   const double excess1 = x11 + x13;
   dx[4] = ctrl_q_tsum1 - excess1 + x10 + x7;
   const double excess2 = x16 + x18;
   dx[5] = -excess2 + x14 + x15 + x6;
   if (out) {
      out[0] = x12;
      out[1] = x17;
      out[2] = dist_on*x26;
      out[3] = dist_on*x24;
      const double Mc_det = ctrl_q_R1_1*Mc2_2 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double Mc_x0_1 = Mc_idet*(-Mc1_2*x14 + Mc2_2*x7);
      out[4] = Mc_x0_1;
      const double Mc_x0_2 = Mc_idet*(ctrl_q_R1_1*x14 - Mc1_2*x7);
      out[5] = Mc_x0_2;
      out[6] = x7;
      out[7] = x14;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* closed loop, beyond the paper: momentum DO, full state
 *   in[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_do_full_state_momentum_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[22], x1 = pc[11], cos_q2 = trig[3];
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + pc[12];
   const double M1_1 = pc[21] + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double x13 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[31] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[32] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[33] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[34] * state[3];
   const double x19 = pc[5]*q1_del1 + pc[9]*q2_del1;
   const double x21 = pc[6]*q1_del2 + pc[10]*q2_del2;
   const double plant_l2 = pc[1], sin_q2 = trig[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x22 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x20 = cos_q1_m_q2*plant_l2;
   const double x29 = dist_on*(pc[4] + x19*(cos_q1*plant_l1 + x20) + x21*(x13 + x22));
   const double q2dot = state[3];
   const double x8 = sin_q2*x1;
   const double x9 = 2*q1dot;
   const double x10 = q2dot*q2dot;
   const double c_1 = pc[25]*sin_q2*x10 - q2dot*x8*x9;
   const double x12 = pc[19]*sin_q1_m_q2;
   const double G_1 = pc[27]*sin_q1 + pc[26]*x13 + x12;
   const double x15 = pc[2]*sin_q1;
   const double x16 = pc[20]*sin_q1_m_q2;
   const double Gc_1 = pc[29]*x15 + pc[30]*x15 + x16;
   const double q1d = ref[0], q1d_dot = ref[2];
   const double x24 = pc[15]*(-q1d_dot + q1dot) + pc[16]*(state[0] - q1d) + ref[4];
   const double q2d = ref[1], q2d_dot = ref[3];
   const double x25 = pc[17]*(-q2d_dot + q2dot) + pc[18]*(state[2] - q2d) + ref[5];
   const double x5 = pc[13];
   const double x6 = cos_q2*x5;
   const double Mc1_1 = pc[23] + 2*x6;
   const double Mc1_2 = x6 + pc[14];
   const double x17 = pc[3]*(Mc1_1*q1dot + Mc1_2*q2dot - state[4]);
   const double par11 = pc[28];
   const double x14 = sin_q2*x5;
   const double cc_1 = par11*sin_q2*x10 - q2dot*x14*x9;
   const double x30 = Mc1_1*x24 + Mc1_2*x25 + cc_1 - x17;
   const double x31 = Gc_1 + x30;
   const double x32 = -G_1 - c_1 + x29 + x31;
   const double x23 = dist_on*(pc[8] - x19*x20 - x21*x22);
   const double x11 = q1dot*q1dot;
   const double c_2 = x11*x8;
   const double Mc2_2 = pc[24];
   const double x18 = pc[7]*(Mc1_2*q1dot + Mc2_2*q2dot - state[5]);
   const double cc_2 = x11*x14;
   const double x26 = Mc1_2*x24 + Mc2_2*x25 + cc_2 - x18;
   const double x27 = x16 + x26;
   const double x28 = -x12 - c_2 + x23 + x27;
   const double M_x0_1 = M_idet*(-M1_2*x28 + M2_2*x32);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x28 - M1_2*x32);
   dx[3] = M_x0_2;
   dx[4] = x17 + x30;
   dx[5] = q1dot*(par11*q2dot*sin_q2 - q1dot*x14) + x18 + x26;
   if (out) {
      out[0] = x31;
      out[1] = x27;
      out[2] = x29;
      out[3] = x23;
      const double Mc_det = Mc1_1*Mc2_2 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double Mc_x0_1 = Mc_idet*(-Mc1_2*x18 + Mc2_2*x17);
      out[4] = Mc_x0_1;
      const double Mc_x0_2 = Mc_idet*(Mc1_1*x18 - Mc1_2*x17);
      out[5] = Mc_x0_2;
      out[6] = x17;
      out[7] = x18;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: momentum DO, full state
 *   in[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_do_full_state_momentum_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[27], x1 = pc[15], cos_q2 = trig[3];
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + pc[16];
   const double M1_1 = pc[26] + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double friction_fc1 = pc[5], x29 = pc[23], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double x13 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[40] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[41] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[42] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[43] * state[3];
   const double x30 = pc[7]*q1_del1 + pc[13]*q2_del1;
   const double x32 = pc[8]*q1_del2 + pc[14]*q2_del2;
   const double plant_l2 = pc[1], sin_q2 = trig[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x33 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x31 = cos_q1_m_q2*plant_l2;
   const double x36 = pc[4] + x30*(cos_q1*plant_l1 + x31) + x32*(x13 + x33);
   const double q2dot = state[3];
   const double x8 = sin_q2*x1;
   const double x9 = 2*q1dot;
   const double x10 = q2dot*q2dot;
   const double c_1 = pc[30]*sin_q2*x10 - q2dot*x8*x9;
   const double x12 = pc[24]*sin_q1_m_q2;
   const double G_1 = pc[32]*sin_q1 + pc[31]*x13 + x12;
   const double x15 = pc[2]*sin_q1;
   const double x16 = pc[25]*sin_q1_m_q2;
   const double Gc_1 = pc[34]*x15 + pc[35]*x15 + x16;
   const double q1d = ref[0], q1d_dot = ref[2];
   const double x18 = pc[19]*(-q1d_dot + q1dot) + pc[20]*(state[0] - q1d) + ref[4];
   const double q2d = ref[1], q2d_dot = ref[3];
   const double x19 = pc[21]*(-q2d_dot + q2dot) + pc[22]*(state[2] - q2d) + ref[5];
   const double x5 = pc[17];
   const double x6 = cos_q2*x5;
   const double Mc1_1 = pc[28] + 2*x6;
   const double Mc1_2 = x6 + pc[18];
   const double x17 = pc[3]*(Mc1_1*q1dot + Mc1_2*q2dot - state[4]);
   const double par11 = pc[33];
   const double x14 = sin_q2*x5;
   const double cc_1 = par11*sin_q2*x10 - q2dot*x14*x9;
   const double x20 = Mc1_1*x18 + Mc1_2*x19 + cc_1 - x17;
   const double x21 = Gc_1 + x20;
   const double x22 = fmin(fmax(x21, pc[36]), pc[6]);
   const double x23 = -x22;
   const double x37 = -G_1 - c_1 + dist_on*x36 + pc[37]*q1dot - x23 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x29)
   ));
   const double friction_fc2 = pc[11];
   const double x34 = pc[10] - x30*x31 - x32*x33;
   const double x11 = q1dot*q1dot;
   const double c_2 = x11*x8;
   const double Mc2_2 = pc[29];
   const double x24 = pc[9]*(Mc1_2*q1dot + Mc2_2*q2dot - state[5]);
   const double cc_2 = x11*x14;
   const double x25 = Mc1_2*x18 + Mc2_2*x19 + cc_2 - x24;
   const double x26 = x16 + x25;
   const double x27 = fmin(fmax(x26, pc[38]), pc[12]);
   const double x28 = -x27;
   const double x35 = -x12 - c_2 + dist_on*x34 + pc[39]*q2dot - x28 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x29)
   ));
   const double M_x0_1 = M_idet*(-M1_2*x35 + M2_2*x37);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x35 - M1_2*x37);
   dx[3] = M_x0_2;
   const double excess1 = x21 + x23;
   dx[4] = -excess1 + x17 + x20;
   const double excess2 = x26 + x28;
   dx[5] = -excess2 + q1dot*(par11*q2dot*sin_q2 - q1dot*x14) + x24 + x25;
   if (out) {
      out[0] = x22;
      out[1] = x27;
      out[2] = dist_on*x36;
      out[3] = dist_on*x34;
      const double Mc_det = Mc1_1*Mc2_2 - (Mc1_2*Mc1_2);
      const double Mc_idet = 1.0/Mc_det;
      const double Mc_x0_1 = Mc_idet*(-Mc1_2*x24 + Mc2_2*x17);
      out[4] = Mc_x0_1;
      const double Mc_x0_2 = Mc_idet*(Mc1_1*x24 - Mc1_2*x17);
      out[5] = Mc_x0_2;
      out[6] = x17;
      out[7] = x24;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* closed loop, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_hgo_do_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[35], par1 = pc[23], cos_q2 = trig[3], sin_q2 = trig[2];
   const double plant_q_R1_2 = cos_q2*par1 + pc[24] + sin_q2*pc[21];
   const double M1_2 = -plant_q_R1_2;
   const double plant_q_R1_1 = pc[25] + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[42] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[43] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[44] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[45] * state[3];
   const double x9 = pc[9]*q1_del1 + pc[15]*q2_del1;
   const double x11 = pc[10]*q1_del2 + pc[16]*q2_del2;
   const double plant_l2 = pc[1];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x12 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x10 = cos_q1_m_q2*plant_l2;
   const double x26 = dist_on*(pc[8] + x11*(plant_l1*sin_q1 + x12) + x9*(cos_q1*plant_l1 + x10));
   const double plant_q_A1_2 = cos_q2*pc[22] + par1*sin_q2;
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = pc[2];
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[20] + pc[18]*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[19] + pc[17]*sin_q1) + plant_q_Gsum2;
   const double cos_qhat1 = trig[5], sin_qhat1 = trig[4], cos_qhat2 = trig[7], sin_qhat2 = trig[6];
   const double ctrl_g = pc[3];
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*pc[29] + pc[27]*sin_qhat1_m_qhat2);
   const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*pc[28] + pc[26]*sin_qhat1) + ctrl_qhat_Gsum2;
   const double q1d_ddot = ref[4], q1d_dot = ref[2], what1 = state[5];
   const double x14 = -what1;
   const double x15 = pc[6]*(-q1d_dot - x14);
   const double q1d = ref[0];
   const double x16 = -state[4];
   const double x17 = pc[5]*(-q1d - x16);
   const double x18 = q1d_ddot - x15 - x17;
   const double q2d_ddot = ref[5], q2d_dot = ref[3], what2 = state[7];
   const double x1 = -what2;
   const double x19 = pc[12]*(-q2d_dot - x1);
   const double q2d = ref[1];
   const double x20 = -state[6];
   const double x21 = pc[11]*(-q2d - x20);
   const double x22 = q2d_ddot - x19 - x21;
   const double par4 = pc[32];
   const double ctrl_qhat_R1_2 = cos_qhat2*par4 + pc[33] + sin_qhat2*pc[30];
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 + pc[34];
   const double ctrl_qhat_A1_2 = cos_qhat2*pc[31] + par4*sin_qhat2;
   const double ctrl_qhat_w2 = what1 + x1;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_csum2;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   const double x5 = pc[7]*(ctrl_qhat_R1_1*what1 + Mc1_2*what2 - state[8]);
   const double x27 = ctrl_qhat_R1_1*x18 + Mc1_2*x22 + ctrl_qhat_csum1 - x5;
   const double x28 = ctrl_qhat_Gsum1 + x27;
   const double x29 = -plant_q_Gsum1 - plant_q_csum1 + x26 + x28;
   const double x13 = dist_on*(pc[14] - x10*x9 - x11*x12);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   const double Mc2_2 = pc[36];
   const double x6 = pc[13]*(Mc1_2*what1 + Mc2_2*what2 - state[9]);
   const double cc_2 = -ctrl_qhat_csum2;
   const double x23 = Mc1_2*x18 + Mc2_2*x22 + cc_2 - x6;
   const double x24 = Gc_2 + x23;
   const double x25 = -G_2 - c_2 + x13 + x24;
   const double M_x0_1 = M_idet*(-M1_2*x25 + M2_2*x29);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x25 - M1_2*x29);
   dx[3] = M_x0_2;
   const double x30 = -state[0] - x16;
   dx[4] = pc[38]*x30 - x14;
   const double hgo_uses_tauhat = pc[4];
   const double Mc_det = ctrl_qhat_R1_1*Mc2_2 - (Mc1_2*Mc1_2);
   const double Mc_idet = 1.0/Mc_det;
   const double x7 = Mc1_2*x6 + pc[37]*x5;
   const double Mc_x0_1 = -Mc_idet*x7;
   const double Mc_x1_1 = Mc_idet*x7;
   dx[5] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + pc[39]*x30 + q1d_ddot - x15 - x17;
   const double x31 = -state[2] - x20;
   dx[6] = pc[40]*x31 - x1;
   const double x8 = ctrl_qhat_R1_1*x6 - Mc1_2*x5;
   const double Mc_x0_2 = Mc_idet*x8;
   const double Mc_x1_2 = -Mc_idet*x8;
   dx[7] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + pc[41]*x31 + q2d_ddot - x19 - x21;
   const double x3 = ctrl_qhat_A1_2*ctrl_qhat_w2*what1;
   const double x4 = -x3;
   const double ctrl_qhat_tsum1 = -x3 - x4;
   dx[8] = ctrl_qhat_tsum1 + x27 + x5;
   dx[9] = x23 + x4 + x6;
   if (out) {
      out[0] = x28;
      out[1] = x24;
      out[2] = x26;
      out[3] = x13;
      out[4] = Mc_x0_1;
      out[5] = Mc_x0_2;
      out[6] = x5;
      out[7] = x6;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_hgo_do_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[40], par1 = pc[28], cos_q2 = trig[3], sin_q2 = trig[2];
   const double plant_q_R1_2 = cos_q2*par1 + pc[29] + sin_q2*pc[26];
   const double M1_2 = -plant_q_R1_2;
   const double plant_q_R1_1 = pc[30] + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double friction_fc1 = pc[9], x24 = pc[21], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[50] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[51] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[52] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[53] * state[3];
   const double x25 = pc[11]*q1_del1 + pc[19]*q2_del1;
   const double x27 = pc[12]*q1_del2 + pc[20]*q2_del2;
   const double plant_l2 = pc[1];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x28 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x26 = cos_q1_m_q2*plant_l2;
   const double x31 = pc[8] + x25*(cos_q1*plant_l1 + x26) + x27*(plant_l1*sin_q1 + x28);
   const double plant_q_A1_2 = cos_q2*pc[27] + par1*sin_q2;
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = pc[2];
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[25] + pc[23]*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[24] + pc[22]*sin_q1) + plant_q_Gsum2;
   const double cos_qhat1 = trig[5], sin_qhat1 = trig[4], cos_qhat2 = trig[7], sin_qhat2 = trig[6];
   const double ctrl_g = pc[3];
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*pc[34] + pc[32]*sin_qhat1_m_qhat2);
   const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*pc[33] + pc[31]*sin_qhat1) + ctrl_qhat_Gsum2;
   const double q1d_ddot = ref[4], q1d_dot = ref[2], what1 = state[5];
   const double x6 = -what1;
   const double x7 = pc[6]*(-q1d_dot - x6);
   const double q1d = ref[0];
   const double x8 = -state[4];
   const double x9 = pc[5]*(-q1d - x8);
   const double x10 = q1d_ddot - x7 - x9;
   const double q2d_ddot = ref[5], q2d_dot = ref[3], what2 = state[7];
   const double x1 = -what2;
   const double x11 = pc[14]*(-q2d_dot - x1);
   const double q2d = ref[1];
   const double x12 = -state[6];
   const double x13 = pc[13]*(-q2d - x12);
   const double x14 = q2d_ddot - x11 - x13;
   const double par4 = pc[37];
   const double ctrl_qhat_R1_2 = cos_qhat2*par4 + pc[38] + sin_qhat2*pc[35];
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 + pc[39];
   const double ctrl_qhat_A1_2 = cos_qhat2*pc[36] + par4*sin_qhat2;
   const double ctrl_qhat_w2 = what1 + x1;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_csum2;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   const double x5 = pc[7]*(ctrl_qhat_R1_1*what1 + Mc1_2*what2 - state[8]);
   const double x15 = ctrl_qhat_R1_1*x10 + Mc1_2*x14 + ctrl_qhat_csum1 - x5;
   const double x16 = ctrl_qhat_Gsum1 + x15;
   const double x17 = fmin(fmax(x16, pc[42]), pc[10]);
   const double x18 = -x17;
   const double x32 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x31 + pc[43]*q1dot - x18 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x24)
   ));
   const double friction_fc2 = pc[17];
   const double x29 = pc[16] - x25*x26 - x27*x28;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   const double Mc2_2 = pc[41];
   const double x19 = pc[15]*(Mc1_2*what1 + Mc2_2*what2 - state[9]);
   const double cc_2 = -ctrl_qhat_csum2;
   const double x20 = Mc1_2*x10 + Mc2_2*x14 + cc_2 - x19;
   const double x21 = Gc_2 + x20;
   const double x22 = fmin(fmax(x21, pc[44]), pc[18]);
   const double x23 = -x22;
   const double x30 = -G_2 - c_2 + dist_on*x29 + pc[45]*q2dot - x23 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x24)
   ));
   const double M_x0_1 = M_idet*(-M1_2*x30 + M2_2*x32);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x30 - M1_2*x32);
   dx[3] = M_x0_2;
   const double x35 = -state[0] - x8;
   dx[4] = pc[46]*x35 - x6;
   const double hgo_uses_tauhat = pc[4];
   const double Mc_det = ctrl_qhat_R1_1*Mc2_2 - (Mc1_2*Mc1_2);
   const double Mc_idet = 1.0/Mc_det;
   const double Mc_x0_1 = Mc_idet*(-Mc1_2*x19 + Mc2_2*x5);
   const double excess1 = x16 + x18;
   const double x34 = -excess1 - x5;
   const double excess2 = x21 + x23;
   const double x33 = -excess2 - x19;
   const double Mc_x1_1 = Mc_idet*(-Mc1_2*x33 + Mc2_2*x34);
   dx[5] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + pc[47]*x35 + q1d_ddot - x7 - x9;
   const double x36 = -state[2] - x12;
   dx[6] = pc[48]*x36 - x1;
   const double Mc_x0_2 = Mc_idet*(ctrl_qhat_R1_1*x19 - Mc1_2*x5);
   const double Mc_x1_2 = Mc_idet*(ctrl_qhat_R1_1*x33 - Mc1_2*x34);
   dx[7] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + pc[49]*x36 + q2d_ddot - x11 - x13;
   const double x3 = ctrl_qhat_A1_2*ctrl_qhat_w2*what1;
   const double x4 = -x3;
   const double ctrl_qhat_tsum1 = -x3 - x4;
   dx[8] = ctrl_qhat_tsum1 - excess1 + x15 + x5;
   dx[9] = -excess2 + x19 + x20 + x4;
   if (out) {
      out[0] = x17;
      out[1] = x22;
      out[2] = dist_on*x31;
      out[3] = dist_on*x29;
      out[4] = Mc_x0_1;
      out[5] = Mc_x0_2;
      out[6] = x5;
      out[7] = x19;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* closed loop, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_hgo_do_momentum_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[23], x1 = pc[16], cos_q2 = trig[3];
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + pc[17];
   const double M1_1 = pc[22] + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double x10 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[37] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[38] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[39] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[40] * state[3];
   const double x18 = pc[8]*q1_del1 + pc[14]*q2_del1;
   const double x20 = pc[9]*q1_del2 + pc[15]*q2_del2;
   const double plant_l2 = pc[1], sin_q2 = trig[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x21 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x19 = cos_q1_m_q2*plant_l2;
   const double x36 = dist_on*(pc[7] + x18*(cos_q1*plant_l1 + x19) + x20*(x10 + x21));
   const double q2dot = state[3];
   const double x8 = sin_q2*x1;
   const double c_1 = pc[26]*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
   const double x9 = pc[20]*sin_q1_m_q2;
   const double G_1 = pc[27]*x10 + pc[28]*sin_q1 + x9;
   const double sin_qhat1 = trig[4];
   const double x12 = pc[2]*sin_qhat1;
   const double cos_qhat2 = trig[7], sin_qhat2 = trig[6];
   const double sin_qhat1_m_qhat2 = -trig[5]*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double x13 = pc[21]*sin_qhat1_m_qhat2;
   const double Gc_1 = pc[30]*x12 + pc[31]*x12 + x13;
   const double q1d_ddot = ref[4], q1d_dot = ref[2], what1 = state[5];
   const double x23 = -what1;
   const double x24 = pc[5]*(-q1d_dot - x23);
   const double q1d = ref[0];
   const double x25 = -state[4];
   const double x26 = pc[4]*(-q1d - x25);
   const double x27 = q1d_ddot - x24 - x26;
   const double q2d_ddot = ref[5], q2d_dot = ref[3], what2 = state[7];
   const double x28 = -what2;
   const double x29 = pc[11]*(-q2d_dot - x28);
   const double q2d = ref[1];
   const double x30 = -state[6];
   const double x31 = pc[10]*(-q2d - x30);
   const double x32 = q2d_ddot - x29 - x31;
   const double x5 = pc[18];
   const double x6 = cos_qhat2*x5;
   const double Mc1_1 = pc[24] + 2*x6;
   const double Mc1_2 = x6 + pc[19];
   const double x14 = pc[6]*(Mc1_1*what1 + Mc1_2*what2 - state[8]);
   const double par7 = pc[29];
   const double x11 = sin_qhat2*x5;
   const double cc_1 = par7*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
   const double x37 = Mc1_1*x27 + Mc1_2*x32 + cc_1 - x14;
   const double x38 = Gc_1 + x37;
   const double x39 = -G_1 - c_1 + x36 + x38;
   const double x22 = dist_on*(pc[13] - x18*x19 - x20*x21);
   const double c_2 = x8*(q1dot*q1dot);
   const double Mc2_2 = pc[25];
   const double x15 = pc[12]*(Mc1_2*what1 + Mc2_2*what2 - state[9]);
   const double cc_2 = x11*(what1*what1);
   const double x33 = Mc1_2*x27 + Mc2_2*x32 + cc_2 - x15;
   const double x34 = x13 + x33;
   const double x35 = -x9 - c_2 + x22 + x34;
   const double M_x0_1 = M_idet*(-M1_2*x35 + M2_2*x39);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x35 - M1_2*x39);
   dx[3] = M_x0_2;
   const double x40 = -state[0] - x25;
   dx[4] = pc[33]*x40 - x23;
   const double hgo_uses_tauhat = pc[3];
   const double Mc_det = Mc1_1*Mc2_2 - (Mc1_2*Mc1_2);
   const double Mc_idet = 1.0/Mc_det;
   const double x16 = Mc1_2*x15 + pc[32]*x14;
   const double Mc_x0_1 = -Mc_idet*x16;
   const double Mc_x1_1 = Mc_idet*x16;
   dx[5] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + pc[34]*x40 + q1d_ddot - x24 - x26;
   const double x41 = -state[2] - x30;
   dx[6] = pc[35]*x41 - x28;
   const double x17 = Mc1_1*x15 - Mc1_2*x14;
   const double Mc_x0_2 = Mc_idet*x17;
   const double Mc_x1_2 = -Mc_idet*x17;
   dx[7] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + pc[36]*x41 + q2d_ddot - x29 - x31;
   dx[8] = x14 + x37;
   dx[9] = what1*(par7*sin_qhat2*what2 - what1*x11) + x15 + x33;
   if (out) {
      out[0] = x38;
      out[1] = x34;
      out[2] = x36;
      out[3] = x22;
      out[4] = Mc_x0_1;
      out[5] = Mc_x0_2;
      out[6] = x14;
      out[7] = x15;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
EXO_HOT void exo2_hgo_do_momentum_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * ref, const double * qdel, double * dx, double * out)
{
   (void)t;
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M2_2 = pc[28], x1 = pc[20], cos_q2 = trig[3];
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + pc[21];
   const double M1_1 = pc[27] + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double friction_fc1 = pc[8], x34 = pc[24], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double x10 = plant_l1*sin_q1;
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[45] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[46] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[47] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[48] * state[3];
   const double x35 = pc[10]*q1_del1 + pc[18]*q2_del1;
   const double x37 = pc[11]*q1_del2 + pc[19]*q2_del2;
   const double plant_l2 = pc[1], sin_q2 = trig[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x38 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x36 = cos_q1_m_q2*plant_l2;
   const double x41 = pc[7] + x35*(cos_q1*plant_l1 + x36) + x37*(x10 + x38);
   const double q2dot = state[3];
   const double x8 = sin_q2*x1;
   const double c_1 = pc[31]*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
   const double x9 = pc[25]*sin_q1_m_q2;
   const double G_1 = pc[32]*x10 + pc[33]*sin_q1 + x9;
   const double sin_qhat1 = trig[4];
   const double x12 = pc[2]*sin_qhat1;
   const double cos_qhat2 = trig[7], sin_qhat2 = trig[6];
   const double sin_qhat1_m_qhat2 = -trig[5]*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double x13 = pc[26]*sin_qhat1_m_qhat2;
   const double Gc_1 = pc[35]*x12 + pc[36]*x12 + x13;
   const double q1d_ddot = ref[4], q1d_dot = ref[2], what1 = state[5];
   const double x15 = -what1;
   const double x16 = pc[5]*(-q1d_dot - x15);
   const double q1d = ref[0];
   const double x17 = -state[4];
   const double x18 = pc[4]*(-q1d - x17);
   const double x19 = q1d_ddot - x16 - x18;
   const double q2d_ddot = ref[5], q2d_dot = ref[3], what2 = state[7];
   const double x20 = -what2;
   const double x21 = pc[13]*(-q2d_dot - x20);
   const double q2d = ref[1];
   const double x22 = -state[6];
   const double x23 = pc[12]*(-q2d - x22);
   const double x24 = q2d_ddot - x21 - x23;
   const double x5 = pc[22];
   const double x6 = cos_qhat2*x5;
   const double Mc1_1 = pc[29] + 2*x6;
   const double Mc1_2 = x6 + pc[23];
   const double x14 = pc[6]*(Mc1_1*what1 + Mc1_2*what2 - state[8]);
   const double par7 = pc[34];
   const double x11 = sin_qhat2*x5;
   const double cc_1 = par7*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
   const double x25 = Mc1_1*x19 + Mc1_2*x24 + cc_1 - x14;
   const double x26 = Gc_1 + x25;
   const double x27 = fmin(fmax(x26, pc[37]), pc[9]);
   const double x28 = -x27;
   const double x42 = -G_1 - c_1 + dist_on*x41 + pc[38]*q1dot - x28 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x34)
   ));
   const double friction_fc2 = pc[16];
   const double x39 = pc[15] - x35*x36 - x37*x38;
   const double c_2 = x8*(q1dot*q1dot);
   const double Mc2_2 = pc[30];
   const double x29 = pc[14]*(Mc1_2*what1 + Mc2_2*what2 - state[9]);
   const double cc_2 = x11*(what1*what1);
   const double x30 = Mc1_2*x19 + Mc2_2*x24 + cc_2 - x29;
   const double x31 = x13 + x30;
   const double x32 = fmin(fmax(x31, pc[39]), pc[17]);
   const double x33 = -x32;
   const double x40 = -x9 - c_2 + dist_on*x39 + pc[40]*q2dot - x33 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x34)
   ));
   const double M_x0_1 = M_idet*(-M1_2*x40 + M2_2*x42);
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x40 - M1_2*x42);
   dx[3] = M_x0_2;
   const double x45 = -state[0] - x17;
   dx[4] = pc[41]*x45 - x15;
   const double hgo_uses_tauhat = pc[3];
   const double Mc_det = Mc1_1*Mc2_2 - (Mc1_2*Mc1_2);
   const double Mc_idet = 1.0/Mc_det;
   const double Mc_x0_1 = Mc_idet*(-Mc1_2*x29 + Mc2_2*x14);
   const double excess1 = x26 + x28;
   const double x44 = -excess1 - x14;
   const double excess2 = x31 + x33;
   const double x43 = -excess2 - x29;
   const double Mc_x1_1 = Mc_idet*(-Mc1_2*x43 + Mc2_2*x44);
   dx[5] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + pc[42]*x45 + q1d_ddot - x16 - x18;
   const double x46 = -state[2] - x22;
   dx[6] = pc[43]*x46 - x20;
   const double Mc_x0_2 = Mc_idet*(Mc1_1*x29 - Mc1_2*x14);
   const double Mc_x1_2 = Mc_idet*(Mc1_1*x43 - Mc1_2*x44);
   dx[7] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + pc[44]*x46 + q2d_ddot - x21 - x23;
   dx[8] = -excess1 + x14 + x25;
   dx[9] = -excess2 + what1*(par7*sin_qhat2*what2 - what1*x11) + x29 + x30;
   if (out) {
      out[0] = x27;
      out[1] = x32;
      out[2] = dist_on*x41;
      out[3] = dist_on*x39;
      out[4] = Mc_x0_1;
      out[5] = Mc_x0_2;
      out[6] = x14;
      out[7] = x29;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}
