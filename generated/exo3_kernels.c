/* Model exo3 (hip, knee and ankle: the paper's leg with a Winter-scaled foot) of exo3.toml: model kernels and closed loops.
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
   const double plant_d1 = p->plant.d[0], plant_l1 = p->plant.l[0], plant_m2 = p->plant.m[1];
   const double plant_m3 = p->plant.m[2];
   const double plant_q_mu1 = plant_m2 + plant_m3;
   const double plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2], plant_l2 = p->plant.l[1];
   const double plant_q_R3_3 = p->plant.I[2] + plant_m3*(plant_d3*plant_d3);
   const double x0 = -plant_q_R3_3;
   const double q3 = in[2];
   const double sin_q3 = sin(q3);
   const double plant_q_s3 = plant_d3*plant_m3;
   const double plant_q_R2_3 = -plant_l2*plant_q_s3*sin_q3 - x0;
   const double plant_q_R2_2 = p->plant.I[1] + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + 2*plant_q_R2_3 + x0;
   const double q2 = in[1];
   const double cos_q2 = cos(q2);
   const double plant_q_s2 = plant_d2*plant_m2 + plant_l2*plant_m3;
   const double x1 = -plant_q_R2_3;
   const double sin_q2 = sin(q2);
   const double cos_q3 = cos(q3);
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double plant_q_R1_3 = plant_l1*plant_q_s3*sin_q2_m_q3 + plant_q_R2_3;
   const double plant_q_R1_2 = cos_q2*plant_l1*plant_q_s2 + plant_q_R1_3 + plant_q_R2_2 + x1;
   const double plant_q_R1_1 = p->plant.I[0] + p->plant.m[0]*(plant_d1*plant_d1) + 2*plant_q_R1_2 - plant_q_R2_2 + plant_q_mu1*(plant_l1*plant_l1);
   out[0] = plant_q_R1_1;
   const double x2 = -plant_q_R1_2;
   out[1] = x2;
   out[2] = plant_q_R1_3;
   out[3] = x2;
   out[4] = plant_q_R2_2;
   out[5] = x1;
   out[6] = plant_q_R1_3;
   out[7] = x1;
   out[8] = plant_q_R3_3;
}

/* Coriolis and centrifugal vector c(q, qdot) = C(q, qdot) qdot (eq. 1-2)
 *   in[6]: q1, qdot1, q2, qdot2, q3, qdot3
 *   out[3]: c1, c2, c3
 */
void exo3_lagrangian_c(const double * in, const void * params, double * out)
{
   const exo3_params *p = (const exo3_params *)params;
   const double plant_l1 = p->plant.l[0], q2 = in[2];
   const double sin_q2 = sin(q2);
   const double plant_l2 = p->plant.l[1], plant_m3 = p->plant.m[2];
   const double plant_q_s2 = p->plant.d[1]*p->plant.m[1] + plant_l2*plant_m3;
   const double plant_q_A1_2 = plant_l1*plant_q_s2*sin_q2;
   const double cos_q2 = cos(q2);
   const double q3 = in[4];
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_s3 = p->plant.d[2]*plant_m3;
   const double plant_q_A1_3 = -cos_q2_m_q3*plant_l1*plant_q_s3;
   const double qdot1 = in[1];
   const double plant_q_w2 = qdot1 - in[3];
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_w3 = plant_q_w2 + in[5];
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = -cos_q3*plant_l2*plant_q_s3;
   const double plant_q_wsq1 = qdot1*qdot1;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   out[0] = plant_q_csum1;
   out[1] = -plant_q_csum2;
   out[2] = plant_q_csum3;
}

/* gravity vector G(q) = dV/dq (eq. 1-2)
 *   in[3]: q1, q2, q3
 *   out[3]: G1, G2, G3
 */
void exo3_lagrangian_G(const double * in, const void * params, double * out)
{
   const exo3_params *p = (const exo3_params *)params;
   const double plant_g = p->plant.g, q1 = in[0];
   const double sin_q1 = sin(q1);
   const double plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_q_mu1 = plant_m2 + plant_m3;
   const double plant_q_s1 = p->plant.d[0]*p->plant.m[0] + p->plant.l[0]*plant_q_mu1;
   const double q2 = in[1];
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double plant_q_s2 = p->plant.d[1]*plant_m2 + p->plant.l[1]*plant_m3;
   const double cos_q1_m_q2_p_q3 = cos(q1 - q2 + in[2]);
   const double plant_q_s3 = p->plant.d[2]*plant_m3;
   const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*plant_g*plant_q_s3;
   const double plant_q_Gsum2 = plant_g*plant_q_s2*sin_q1_m_q2 + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*plant_q_s1*sin_q1 + plant_q_Gsum2;
   out[0] = plant_q_Gsum1;
   out[1] = -plant_q_Gsum2;
   out[2] = plant_q_Gsum3;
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
   const double plant_d3 = p->plant.d[2], plant_m3 = p->plant.m[2];
   const double plant_q_R3_3 = p->plant.I[2] + plant_m3*(plant_d3*plant_d3);
   const double plant_d2 = p->plant.d[1], plant_l2 = p->plant.l[1], plant_m2 = p->plant.m[1];
   const double x3 = -plant_q_R3_3;
   const double q3 = in[4];
   const double sin_q3 = sin(q3);
   const double plant_q_s3 = plant_d3*plant_m3;
   const double x2 = plant_l2*plant_q_s3;
   const double plant_q_R2_3 = -sin_q3*x2 - x3;
   const double plant_q_R2_2 = p->plant.I[1] + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) + 2*plant_q_R2_3 + x3;
   const double q2 = in[2];
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double cos_q3 = cos(q3);
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_l1 = p->plant.l[0];
   const double x1 = plant_l1*plant_q_s3;
   const double plant_q_A1_3 = -cos_q2_m_q3*x1;
   const double plant_q_A2_3 = -cos_q3*x2;
   const double qdot1 = in[1];
   const double plant_q_wsq1 = qdot1*qdot1;
   const double plant_q_w2 = qdot1 - in[3];
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_g = p->plant.g, q1 = in[0];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*plant_g*plant_q_s3;
   const double x11 = -plant_q_Gsum3 - plant_q_csum3 + in[8];
   const double plant_q_s2 = plant_d2*plant_m2 + plant_l2*plant_m3;
   const double x0 = plant_l1*plant_q_s2;
   const double plant_q_A1_2 = sin_q2*x0;
   const double plant_q_w3 = plant_q_w2 + in[5];
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_Gsum2 = plant_g*plant_q_s2*sin_q1_m_q2 + plant_q_Gsum3;
   const double x8 = plant_q_Gsum2 + plant_q_csum2 + in[7];
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_d1 = p->plant.d[0], plant_m1 = p->plant.m[0];
   const double plant_q_mu1 = plant_m2 + plant_m3;
   const double plant_q_s1 = plant_d1*plant_m1 + plant_l1*plant_q_mu1;
   const double plant_q_Gsum1 = plant_g*plant_q_s1*sin_q1 + plant_q_Gsum2;
   const double x12 = -plant_q_Gsum1 - plant_q_csum1 + in[6];
   const double x4 = -plant_q_R2_3;
   const double x5 = x4*x4;
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*x1;
   const double plant_q_R1_2 = cos_q2*x0 + plant_q_R1_3 + plant_q_R2_2 + x4;
   const double M1_2 = -plant_q_R1_2;
   const double x10 = M1_2*x4 - plant_q_R1_3*plant_q_R2_2;
   const double x9 = -M1_2*plant_q_R3_3 + plant_q_R1_3*x4;
   const double plant_q_R1_1 = p->plant.I[0] + plant_m1*(plant_d1*plant_d1) + 2*plant_q_R1_2 - plant_q_R2_2 + plant_q_mu1*(plant_l1*plant_l1);
   const double x6 = M1_2*M1_2;
   const double x7 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*plant_q_R3_3 - plant_q_R1_1*x5 + 2*M1_2*plant_q_R1_3*x4 - plant_q_R2_2*x7 - plant_q_R3_3*x6;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x10*x11 + x12*(plant_q_R2_2*plant_q_R3_3 - x5) + x8*x9);
   out[0] = M_x0_1;
   const double x13 = -plant_q_R1_1*x4 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x11*x13 + x12*x9 + x8*(plant_q_R1_1*plant_q_R3_3 - x7));
   out[1] = M_x0_2;
   const double M_x0_3 = M_idet*(x10*x12 + x11*(plant_q_R1_1*plant_q_R2_2 - x6) + x13*x8);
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
   const double q3 = in[4];
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double q1 = in[0];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double q2 = in[2];
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double plant_g = p->plant.g, plant_d3 = p->plant.d[2], plant_m3 = p->plant.m[2];
   const double x6 = plant_d3*plant_m3;
   const double x26 = plant_g*x6;
   const double x55 = sin_q1_m_q2_p_q3*x26;
   const double plant_d2 = p->plant.d[1], plant_m2 = p->plant.m[1];
   const double x2 = plant_d2*plant_m2;
   const double x56 = cos_q1_m_q2*plant_g;
   const double x57 = x2*x56;
   const double plant_l2 = p->plant.l[1];
   const double x4 = plant_l2*plant_m3;
   const double x58 = x4*x56;
   const double x59 = -x55;
   const double x60 = x57 + x58 + x59;
   const double plant_d1 = p->plant.d[0], plant_m1 = p->plant.m[0];
   const double x45 = plant_d1*plant_m1;
   const double x61 = cos_q1*plant_g;
   const double plant_l1 = p->plant.l[0];
   const double x62 = plant_l1*x61;
   const double x63 = -plant_m2*x62 - plant_m3*x62 - x45*x61 - x60;
   const double x10 = plant_d3*x4;
   const double x11 = sin_q3*x10;
   const double x12 = 2*x11;
   const double x13 = p->plant.I[2] + plant_m3*(plant_d3*plant_d3);
   const double x14 = p->plant.I[1] + plant_m2*(plant_d2*plant_d2) + plant_m3*(plant_l2*plant_l2) - x12 + x13;
   const double x1 = cos_q2*plant_l1;
   const double x3 = x1*x2;
   const double x5 = x1*x4;
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double x7 = plant_l1*x6;
   const double x8 = sin_q2_m_q3*x7;
   const double M1_2 = -x14 - x3 - x5 - x8;
   const double x15 = -x11 + x13;
   const double M1_3 = x15 + x8;
   const double M2_3 = -x15;
   const double x19 = M1_2*M2_3 - M1_3*x14;
   const double x31 = -M1_2*x13 + M1_3*M2_3;
   const double x16 = M2_3*M2_3;
   const double x43 = x14*x13 - x16;
   const double x0 = plant_l1*plant_l1;
   const double x9 = 2*x8;
   const double M1_1 = p->plant.I[0] + plant_m1*(plant_d1*plant_d1) + plant_m2*x0 + plant_m3*x0 + x14 + 2*x3 + 2*x5 + x9;
   const double x17 = M1_2*M1_2;
   const double x18 = M1_3*M1_3;
   const double M_det = M1_1*x14*x13 - M1_1*x16 + 2*M1_2*M1_3*M2_3 - x14*x18 - x13*x17;
   const double M_idet = 1.0/M_det;
   const double M_x1_1 = M_idet*(x19*x55 + x31*x60 + x43*x63);
   out[6] = M_x1_1;
   const double qdot1 = in[1];
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x28 = cos_q2_m_q3*x7;
   const double x47 = 2*x28;
   const double x64 = qdot1*x47;
   const double qdot2 = in[3];
   const double x21 = cos_q3*x10;
   const double x39 = 2*x21;
   const double x65 = qdot1*x39 - qdot2*x39;
   const double x66 = x64 + x65;
   const double x67 = -x66;
   const double qdot3 = in[5];
   const double x40 = qdot3*x39;
   const double x34 = plant_l1*sin_q2;
   const double x35 = x2*x34;
   const double x68 = 2*x35;
   const double x69 = qdot1*x68;
   const double x36 = x34*x4;
   const double x70 = 2*x36;
   const double x71 = qdot1*x70;
   const double x72 = -x40 + x64 - x69 - x71;
   const double friction_b1 = p->friction_b[0], friction_fc1 = p->friction_fc[0];
   const double x24 = 1.0/p->friction_eps;
   const double x49 = friction_fc1 == 0;
   const double x50 = tanh(qdot1*x24);
   const double x48 = qdot2*x47;
   const double x73 = qdot3*x47 + x40 - x48;
   const double x74 = qdot2*x68 + qdot2*x70 + x73;
   const double x75 = -friction_b1 + x74 - ((x49) ? (
      0
   )
   : (
      friction_fc1*x24*(1 - (x50*x50))
   ));
   const double M_x2_1 = M_idet*(x19*x67 + x31*x72 + x43*x75);
   out[7] = M_x2_1;
   const double x20 = qdot1*qdot1;
   const double x76 = x20*x8;
   const double x77 = x55 - x76;
   const double friction_b3 = p->friction_b[2], friction_fc3 = p->friction_fc[2];
   const double x22 = qdot2*qdot2;
   const double x23 = friction_fc3 == 0;
   const double x25 = tanh(qdot3*x24);
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x27 = cos_q1_m_q2_p_q3*x26;
   const double x29 = x20*x28 + x27;
   const double x30 = 2*cos_q3*plant_d3*plant_l2*plant_m3*qdot1*qdot2 - friction_b3*qdot3 + in[8] - x20*x21 - x21*x22 - x29 - ((x23) ? (
      0
   )
   : (
      friction_fc3*x25
   ));
   const double friction_b2 = p->friction_b[1], friction_fc2 = p->friction_fc[1];
   const double x32 = friction_fc2 == 0;
   const double x33 = tanh(qdot2*x24);
   const double x37 = plant_g*sin_q1_m_q2;
   const double x38 = qdot3*qdot3;
   const double x41 = -qdot1*x40 + qdot2*x40 + x2*x37 - x21*x38 + x37*x4;
   const double x42 = -friction_b2*qdot2 + in[7] - x20*x35 - x20*x36 + x29 + x41 - ((x32) ? (
      0
   )
   : (
      friction_fc2*x33
   ));
   const double x44 = plant_g*sin_q1;
   const double x46 = plant_l1*x44;
   const double x51 = 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*qdot1*qdot3 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x22 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x38 - friction_b1*qdot1 + 2*plant_d2*plant_l1*plant_m2*qdot1*qdot2*sin_q2 + 2*plant_l1*plant_l2*plant_m3*qdot1*qdot2*sin_q2 - plant_m2*x46 - plant_m3*x46 - qdot1*x48 - qdot3*x48 + in[6] - x22*x35 - x22*x36 - x27 - x41 - x44*x45 - ((x49) ? (
      0
   )
   : (
      friction_fc1*x50
   ));
   const double M_x0_1 = M_idet*(x19*x30 + x31*x42 + x43*x51);
   const double x78 = -M_x0_1*x28 - x77;
   const double x79 = -x28 + x35 + x36;
   const double x80 = -M_x0_1*x79 - x20*x3 - x20*x5 - x60 - x76;
   const double x81 = x22*x8;
   const double x82 = x38*x8;
   const double x83 = qdot1*x9;
   const double x84 = qdot2*x83;
   const double x85 = qdot3*x83;
   const double x86 = qdot2*qdot3;
   const double x87 = x86*x9;
   const double x52 = -M1_1*M2_3 + M1_2*M1_3;
   const double x53 = M1_1*x13 - x18;
   const double M_x0_2 = M_idet*(x30*x52 + x31*x51 + x42*x53);
   const double x54 = M1_1*x14 - x17;
   const double M_x0_3 = M_idet*(x19*x51 + x30*x54 + x42*x52);
   const double x88 = -M_x0_1*(x47 - x68 - x70) - M_x0_2*x79 - M_x0_3*x28 + 2*cos_q2*plant_d2*plant_l1*plant_m2*qdot1*qdot2 + 2*cos_q2*plant_l1*plant_l2*plant_m3*qdot1*qdot2 - x22*x3 - x22*x5 - x55 + x57 + x58 - x81 - x82 + x84 - x85 + x87;
   const double M_x3_1 = M_idet*(x19*x78 + x31*x80 + x43*x88);
   out[8] = M_x3_1;
   const double x89 = -friction_b2 + x40 - ((x32) ? (
      0
   )
   : (
      friction_fc2*x24*(1 - (x33*x33))
   ));
   const double x90 = -x64 + x69 + x71 - x74;
   const double M_x4_1 = M_idet*(x19*x65 + x31*x89 + x43*x90);
   out[9] = M_x4_1;
   const double x91 = -x21 - x28;
   const double x92 = -M_x0_1*x91 - M_x0_2*x21 + plant_d3*plant_l2*plant_m3*sin_q3*x20 + plant_d3*plant_l2*plant_m3*sin_q3*x22 - qdot1*qdot2*x12 - x59 - x76;
   const double x93 = x28 + x39;
   const double x94 = x11*x38;
   const double x95 = qdot1*qdot3*x12;
   const double x96 = x12*x86;
   const double x97 = -M_x0_1*x93 + 2*M_x0_2*cos_q3*plant_d3*plant_l2*plant_m3 - M_x0_3*x21 - x77 + x94 + x95 - x96;
   const double x98 = -M_x0_1*(-x39 - x47) - M_x0_2*x93 - M_x0_3*x91 - x59 + x81 + x82 - x84 + x85 - x87 - x94 - x95 + x96;
   const double M_x5_1 = M_idet*(x19*x92 + x31*x97 + x43*x98);
   out[10] = M_x5_1;
   const double x99 = -x40 - x65;
   const double x100 = -friction_b3 - ((x23) ? (
      0
   )
   : (
      friction_fc3*x24*(1 - (x25*x25))
   ));
   const double x101 = x66 + x73;
   const double M_x6_1 = M_idet*(x100*x19 + x101*x43 + x31*x99);
   out[11] = M_x6_1;
   out[12] = 0;
   out[13] = 0;
   out[14] = 0;
   out[15] = 1;
   out[16] = 0;
   out[17] = 0;
   const double M_x1_2 = M_idet*(x31*x63 + x52*x55 + x53*x60);
   out[18] = M_x1_2;
   const double M_x2_2 = M_idet*(x31*x75 + x52*x67 + x53*x72);
   out[19] = M_x2_2;
   const double M_x3_2 = M_idet*(x31*x88 + x52*x78 + x53*x80);
   out[20] = M_x3_2;
   const double M_x4_2 = M_idet*(x31*x90 + x52*x65 + x53*x89);
   out[21] = M_x4_2;
   const double M_x5_2 = M_idet*(x31*x98 + x52*x92 + x53*x97);
   out[22] = M_x5_2;
   const double M_x6_2 = M_idet*(x100*x52 + x101*x31 + x53*x99);
   out[23] = M_x6_2;
   out[24] = 0;
   out[25] = 0;
   out[26] = 0;
   out[27] = 0;
   out[28] = 0;
   out[29] = 1;
   const double M_x1_3 = M_idet*(x19*x63 + x52*x60 + x54*x55);
   out[30] = M_x1_3;
   const double M_x2_3 = M_idet*(x19*x75 + x52*x72 + x54*x67);
   out[31] = M_x2_3;
   const double M_x3_3 = M_idet*(x19*x88 + x52*x80 + x54*x78);
   out[32] = M_x3_3;
   const double M_x4_3 = M_idet*(x19*x90 + x52*x89 + x54*x65);
   out[33] = M_x4_3;
   const double M_x5_3 = M_idet*(x19*x98 + x52*x97 + x54*x92);
   out[34] = M_x5_3;
   const double M_x6_3 = M_idet*(x100*x54 + x101*x19 + x52*x99);
   out[35] = M_x6_3;
   out[36] = 0;
   out[37] = 0;
   out[38] = 0;
   const double M_x7_1 = M_idet*x43;
   out[39] = M_x7_1;
   const double x102 = M_idet*x31;
   out[40] = x102;
   const double x103 = M_idet*x19;
   out[41] = x103;
   out[42] = 0;
   out[43] = 0;
   out[44] = 0;
   out[45] = x102;
   const double M_x8_2 = M_idet*x53;
   out[46] = M_x8_2;
   const double x104 = M_idet*x52;
   out[47] = x104;
   out[48] = 0;
   out[49] = 0;
   out[50] = 0;
   out[51] = x103;
   out[52] = x104;
   const double M_x9_3 = M_idet*x54;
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
   const double M3_3 = pc[22], par1 = pc[15], sin_q3 = trig[4];
   const double plant_q_R2_3 = par1*sin_q3 + pc[16];
   const double plant_q_R2_2 = pc[17] + 2*plant_q_R2_3;
   const double x4 = -plant_q_R2_3;
   const double x5 = x4*x4;
   const double cos_q2 = trig[3], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[13];
   const double x0 = pc[12];
   const double plant_q_R1_2 = cos_q2*x0 + plant_q_R1_3 + plant_q_R2_2 + x4;
   const double M1_2 = -plant_q_R1_2;
   const double x8 = M1_2*x4 - plant_q_R1_3*plant_q_R2_2;
   const double par8 = pc[23];
   const double x15 = M1_2*par8 + plant_q_R1_3*x4;
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[24] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[25] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[26] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[27] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[28] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[29] * state[5];
   const double x9 = pc[5]*q1_del2 + pc[8]*q2_del2 + pc[11]*q3_del2;
   const double x11 = pc[4]*q1_del1 + pc[7]*q2_del1 + pc[10]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x12 = plant_d3*sin_q1_m_q2_p_q3;
   const double x16 = cos_q1_m_q2*plant_l2 - x12;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x10 = cos_q1_m_q2_p_q3*plant_d3;
   const double x17 = plant_l2*sin_q1_m_q2 + x10;
   const double x20 = pc[3] + x11*(cos_q1*plant_l1 + x16) + x9*(plant_l1*sin_q1 + x17);
   const double plant_q_A1_2 = sin_q2*x0;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[14];
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = state[5];
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par1;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[19];
   const double plant_q_Gsum2 = pc[20]*sin_q1_m_q2 + plant_q_Gsum3;
   const double plant_q_Gsum1 = pc[21]*sin_q1 + plant_q_Gsum2;
   const double x21 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x20;
   const double x18 = pc[6] - x11*x16 - x17*x9;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double x19 = -G_2 - c_2 + dist_on*x18;
   const double x13 = pc[9] + x10*x9 - x11*x12;
   const double x14 = -plant_q_Gsum3 - plant_q_csum3 + dist_on*x13;
   const double plant_q_R1_1 = pc[18] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x6 = M1_2*M1_2;
   const double x7 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x5 + 2*M1_2*plant_q_R1_3*x4 - plant_q_R2_2*x7 + par8*x6;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x14*x8 + x15*x19 + x21*(plant_q_R2_2*M3_3 - x5));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x22 = -plant_q_R1_1*x4 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x14*x22 + x15*x21 + x19*(plant_q_R1_1*M3_3 - x7));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x14*(plant_q_R1_1*plant_q_R2_2 - x6) + x19*x22 + x21*x8);
   dx[5] = M_x0_3;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = 0;
      out[3] = dist_on*x20;
      out[4] = dist_on*x18;
      out[5] = dist_on*x13;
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
   const double M3_3 = pc[26], par1 = pc[19], sin_q3 = trig[4];
   const double plant_q_R2_3 = par1*sin_q3 + pc[20];
   const double plant_q_R2_2 = pc[21] + 2*plant_q_R2_3;
   const double x4 = -plant_q_R2_3;
   const double x5 = x4*x4;
   const double cos_q2 = trig[3], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[17];
   const double x0 = pc[16];
   const double plant_q_R1_2 = cos_q2*x0 + plant_q_R1_3 + plant_q_R2_2 + x4;
   const double M1_2 = -plant_q_R1_2;
   const double x8 = M1_2*x4 - plant_q_R1_3*plant_q_R2_2;
   const double par8 = pc[27];
   const double x16 = M1_2*par8 + plant_q_R1_3*x4;
   const double friction_fc1 = pc[4], x9 = pc[15], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[31] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[32] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[33] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[34] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[35] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[36] * state[5];
   const double x10 = pc[6]*q1_del2 + pc[10]*q2_del2 + pc[14]*q3_del2;
   const double x12 = pc[5]*q1_del1 + pc[9]*q2_del1 + pc[13]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x13 = plant_d3*sin_q1_m_q2_p_q3;
   const double x17 = cos_q1_m_q2*plant_l2 - x13;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x11 = cos_q1_m_q2_p_q3*plant_d3;
   const double x18 = plant_l2*sin_q1_m_q2 + x11;
   const double x21 = pc[3] + x10*(plant_l1*sin_q1 + x18) + x12*(cos_q1*plant_l1 + x17);
   const double plant_q_A1_2 = sin_q2*x0;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[18];
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = state[5];
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par1;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[23];
   const double plant_q_Gsum2 = pc[24]*sin_q1_m_q2 + plant_q_Gsum3;
   const double plant_q_Gsum1 = pc[25]*sin_q1 + plant_q_Gsum2;
   const double x22 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x21 + pc[28]*q1dot - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x9)
   ));
   const double friction_fc2 = pc[8];
   const double x19 = pc[7] - x10*x18 - x12*x17;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double x20 = -G_2 - c_2 + dist_on*x19 + pc[29]*q2dot - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x9)
   ));
   const double friction_fc3 = pc[12];
   const double x14 = pc[11] + x10*x11 - x12*x13;
   const double x15 = -plant_q_Gsum3 - plant_q_csum3 + dist_on*x14 + pc[30]*q3dot - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x9)
   ));
   const double plant_q_R1_1 = pc[22] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x6 = M1_2*M1_2;
   const double x7 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x5 + 2*M1_2*plant_q_R1_3*x4 - plant_q_R2_2*x7 + par8*x6;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x15*x8 + x16*x20 + x22*(plant_q_R2_2*M3_3 - x5));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x23 = -plant_q_R1_1*x4 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x15*x23 + x16*x22 + x20*(plant_q_R1_1*M3_3 - x7));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x15*(plant_q_R1_1*plant_q_R2_2 - x6) + x20*x23 + x22*x8);
   dx[5] = M_x0_3;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = 0;
      out[3] = dist_on*x21;
      out[4] = dist_on*x19;
      out[5] = dist_on*x14;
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
   const double M3_3 = pc[22], par1 = pc[15], sin_q3 = trig[4];
   const double plant_q_R2_3 = par1*sin_q3 + pc[16];
   const double plant_q_R2_2 = pc[17] + 2*plant_q_R2_3;
   const double x4 = -plant_q_R2_3;
   const double x5 = x4*x4;
   const double cos_q2 = trig[3], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[13];
   const double x0 = pc[12];
   const double plant_q_R1_2 = cos_q2*x0 + plant_q_R1_3 + plant_q_R2_2 + x4;
   const double M1_2 = -plant_q_R1_2;
   const double x8 = M1_2*x4 - plant_q_R1_3*plant_q_R2_2;
   const double par8 = pc[23];
   const double x15 = M1_2*par8 + plant_q_R1_3*x4;
   const double u1 = state[6], cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[24] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[25] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[26] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[27] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[28] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[29] * state[5];
   const double x9 = pc[5]*q1_del2 + pc[8]*q2_del2 + pc[11]*q3_del2;
   const double x11 = pc[4]*q1_del1 + pc[7]*q2_del1 + pc[10]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x12 = plant_d3*sin_q1_m_q2_p_q3;
   const double x16 = cos_q1_m_q2*plant_l2 - x12;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x10 = cos_q1_m_q2_p_q3*plant_d3;
   const double x17 = plant_l2*sin_q1_m_q2 + x10;
   const double x20 = pc[3] + x11*(cos_q1*plant_l1 + x16) + x9*(plant_l1*sin_q1 + x17);
   const double plant_q_A1_2 = sin_q2*x0;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[14];
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = state[5];
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par1;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[19];
   const double plant_q_Gsum2 = pc[20]*sin_q1_m_q2 + plant_q_Gsum3;
   const double plant_q_Gsum1 = pc[21]*sin_q1 + plant_q_Gsum2;
   const double x21 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x20 + u1;
   const double u2 = state[7];
   const double x18 = pc[6] - x11*x16 - x17*x9;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double x19 = -G_2 - c_2 + dist_on*x18 + u2;
   const double u3 = state[8];
   const double x13 = pc[9] + x10*x9 - x11*x12;
   const double x14 = -plant_q_Gsum3 - plant_q_csum3 + dist_on*x13 + u3;
   const double plant_q_R1_1 = pc[18] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x6 = M1_2*M1_2;
   const double x7 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x5 + 2*M1_2*plant_q_R1_3*x4 - plant_q_R2_2*x7 + par8*x6;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x14*x8 + x15*x19 + x21*(plant_q_R2_2*M3_3 - x5));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x22 = -plant_q_R1_1*x4 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x14*x22 + x15*x21 + x19*(plant_q_R1_1*M3_3 - x7));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x14*(plant_q_R1_1*plant_q_R2_2 - x6) + x19*x22 + x21*x8);
   dx[5] = M_x0_3;
   dx[6] = 0;
   dx[7] = 0;
   dx[8] = 0;
   if (out) {
      out[0] = u1;
      out[1] = u2;
      out[2] = u3;
      out[3] = dist_on*x20;
      out[4] = dist_on*x18;
      out[5] = dist_on*x13;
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
   const double M3_3 = pc[32], par4 = pc[25], sin_q3 = trig[4];
   const double plant_q_R2_3 = par4*sin_q3 + pc[26];
   const double plant_q_R2_2 = pc[27] + 2*plant_q_R2_3;
   const double x4 = -plant_q_R2_3;
   const double x5 = x4*x4;
   const double cos_q2 = trig[3], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[23];
   const double x0 = pc[22];
   const double plant_q_R1_2 = cos_q2*x0 + plant_q_R1_3 + plant_q_R2_2 + x4;
   const double M1_2 = -plant_q_R1_2;
   const double x8 = M1_2*x4 - plant_q_R1_3*plant_q_R2_2;
   const double par11 = pc[33];
   const double x17 = M1_2*par11 + plant_q_R1_3*x4;
   const double friction_fc1 = pc[4], x10 = pc[19];
   const double x23 = fmin(fmax(state[6], pc[21]), pc[5]);
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[37] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[38] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[39] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[40] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[41] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[42] * state[5];
   const double x11 = pc[7]*q1_del2 + pc[12]*q2_del2 + pc[17]*q3_del2;
   const double x13 = pc[6]*q1_del1 + pc[11]*q2_del1 + pc[16]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x14 = plant_d3*sin_q1_m_q2_p_q3;
   const double x19 = cos_q1_m_q2*plant_l2 - x14;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x12 = cos_q1_m_q2_p_q3*plant_d3;
   const double x20 = plant_l2*sin_q1_m_q2 + x12;
   const double x24 = pc[3] + x11*(plant_l1*sin_q1 + x20) + x13*(cos_q1*plant_l1 + x19);
   const double plant_q_A1_2 = sin_q2*x0;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[24];
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = state[5];
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par4;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[29];
   const double plant_q_Gsum2 = pc[30]*sin_q1_m_q2 + plant_q_Gsum3;
   const double plant_q_Gsum1 = pc[31]*sin_q1 + plant_q_Gsum2;
   const double x25 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x24 + pc[34]*q1dot + x23 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x10)
   ));
   const double friction_fc2 = pc[9];
   const double x18 = fmin(fmax(state[7], pc[20]), pc[10]);
   const double x21 = pc[8] - x11*x20 - x13*x19;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double x22 = -G_2 - c_2 + dist_on*x21 + pc[35]*q2dot + x18 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x10)
   ));
   const double friction_fc3 = pc[14];
   const double x9 = fmin(fmax(state[8], pc[18]), pc[15]);
   const double x15 = pc[13] + x11*x12 - x13*x14;
   const double x16 = -plant_q_Gsum3 - plant_q_csum3 + dist_on*x15 + pc[36]*q3dot + x9 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x10)
   ));
   const double plant_q_R1_1 = pc[28] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x6 = M1_2*M1_2;
   const double x7 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x5 + 2*M1_2*plant_q_R1_3*x4 - plant_q_R2_2*x7 + par11*x6;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x16*x8 + x17*x22 + x25*(plant_q_R2_2*M3_3 - x5));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x26 = -plant_q_R1_1*x4 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x16*x26 + x17*x25 + x22*(plant_q_R1_1*M3_3 - x7));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x16*(plant_q_R1_1*plant_q_R2_2 - x6) + x22*x26 + x25*x8);
   dx[5] = M_x0_3;
   dx[6] = 0;
   dx[7] = 0;
   dx[8] = 0;
   if (out) {
      out[0] = x23;
      out[1] = x18;
      out[2] = x9;
      out[3] = dist_on*x24;
      out[4] = dist_on*x21;
      out[5] = dist_on*x15;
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
   const double M3_3 = pc[38], par7 = pc[21], sin_q3 = trig[4];
   const double plant_q_R2_3 = par7*sin_q3 + pc[22];
   const double plant_q_R2_2 = pc[23] + 2*plant_q_R2_3;
   const double x7 = -plant_q_R2_3;
   const double x13 = x7*x7;
   const double cos_q2 = trig[3], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[19];
   const double x2 = pc[18];
   const double plant_q_R1_2 = cos_q2*x2 + plant_q_R1_3 + plant_q_R2_2 + x7;
   const double M1_2 = -plant_q_R1_2;
   const double x16 = M1_2*x7 - plant_q_R1_3*plant_q_R2_2;
   const double par22 = pc[39];
   const double x27 = M1_2*par22 + plant_q_R1_3*x7;
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[41] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[42] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[43] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[44] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[45] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[46] * state[5];
   const double x17 = pc[5]*q1_del2 + pc[8]*q2_del2 + pc[11]*q3_del2;
   const double x19 = pc[4]*q1_del1 + pc[7]*q2_del1 + pc[10]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x20 = plant_d3*sin_q1_m_q2_p_q3;
   const double x28 = cos_q1_m_q2*plant_l2 - x20;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x18 = cos_q1_m_q2_p_q3*plant_d3;
   const double x29 = plant_l2*sin_q1_m_q2 + x18;
   const double x33 = dist_on*(pc[3] + x17*(plant_l1*sin_q1 + x29) + x19*(cos_q1*plant_l1 + x28));
   const double plant_q_A1_2 = sin_q2*x2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[20];
   const double q2dot = state[3];
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double q3dot = state[5];
   const double plant_q_w3 = x1 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double x5 = q1dot*q1dot;
   const double plant_q_A2_3 = cos_q3*par7;
   const double plant_q_csum3 = -plant_q_A1_3*x5 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*x5 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[25];
   const double plant_q_Gsum2 = pc[26]*sin_q1_m_q2 + plant_q_Gsum3;
   const double plant_q_Gsum1 = pc[27]*sin_q1 + plant_q_Gsum2;
   const double q1d = ref[0], q1d_dot = ref[3];
   const double x22 = pc[12]*(-q1d_dot + q1dot) + pc[13]*(state[0] - q1d) + ref[6];
   const double q2d = ref[1], q2d_dot = ref[4];
   const double x23 = pc[14]*(-q2d_dot - x0) + pc[15]*(state[2] - q2d) + ref[7];
   const double q3d = ref[2], q3d_dot = ref[5];
   const double x24 = pc[16]*(-q3d_dot + q3dot) + pc[17]*(state[4] - q3d) + ref[8];
   const double par15 = pc[31];
   const double ctrl_q_R2_3 = par15*sin_q3 + pc[32];
   const double ctrl_q_R1_3 = ctrl_q_R2_3 + sin_q2_m_q3*pc[29];
   const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[33];
   const double x8 = pc[28];
   const double x12 = -ctrl_q_R2_3;
   const double ctrl_q_R1_2 = cos_q2*x8 + ctrl_q_R1_3 + ctrl_q_R2_2 + x12;
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[34];
   const double ctrl_q_A1_2 = sin_q2*x8;
   const double ctrl_q_A1_3 = cos_q2_m_q3*pc[30];
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_w3 = x1 + q3dot;
   const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
   const double ctrl_q_A2_3 = cos_q3*par15;
   const double ctrl_q_csum3 = -ctrl_q_A1_3*x5 - ctrl_q_A2_3*ctrl_q_wsq2;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x5 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
   const double ctrl_q_Gsum3 = cos_q1_m_q2_p_q3*pc[35];
   const double ctrl_q_Gsum2 = ctrl_q_Gsum3 + pc[36]*sin_q1_m_q2;
   const double ctrl_q_Gsum1 = ctrl_q_Gsum2 + pc[37]*sin_q1;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x34 = ctrl_q_Gsum1 + ctrl_q_R1_1*x22 + Mc1_2*x23 + ctrl_q_R1_3*x24 + ctrl_q_csum1;
   const double x35 = -plant_q_Gsum1 - plant_q_csum1 + x33 + x34;
   const double x30 = dist_on*(pc[6] - x17*x29 - x19*x28);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x31 = Gc_2 + Mc1_2*x22 + ctrl_q_R2_2*x23 + x12*x24 + cc_2;
   const double x32 = -G_2 - c_2 + x30 + x31;
   const double x21 = dist_on*(pc[9] + x17*x18 - x19*x20);
   const double x25 = ctrl_q_Gsum3 + ctrl_q_R1_3*x22 + x12*x23 + pc[40]*x24 + ctrl_q_csum3;
   const double x26 = -plant_q_Gsum3 - plant_q_csum3 + x21 + x25;
   const double plant_q_R1_1 = pc[24] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x14 = M1_2*M1_2;
   const double x15 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x13 + 2*M1_2*plant_q_R1_3*x7 - plant_q_R2_2*x15 + par22*x14;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x16*x26 + x27*x32 + x35*(plant_q_R2_2*M3_3 - x13));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x36 = -plant_q_R1_1*x7 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x26*x36 + x27*x35 + x32*(plant_q_R1_1*M3_3 - x15));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x16*x35 + x26*(plant_q_R1_1*plant_q_R2_2 - x14) + x32*x36);
   dx[5] = M_x0_3;
   if (out) {
      out[0] = x34;
      out[1] = x31;
      out[2] = x25;
      out[3] = x33;
      out[4] = x30;
      out[5] = x21;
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
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M3_3 = pc[45], par7 = pc[28], sin_q3 = trig[4];
   const double plant_q_R2_3 = par7*sin_q3 + pc[29];
   const double plant_q_R2_2 = pc[30] + 2*plant_q_R2_3;
   const double x7 = -plant_q_R2_3;
   const double x13 = x7*x7;
   const double cos_q2 = trig[3], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[26];
   const double x2 = pc[25];
   const double plant_q_R1_2 = cos_q2*x2 + plant_q_R1_3 + plant_q_R2_2 + x7;
   const double M1_2 = -plant_q_R1_2;
   const double x16 = M1_2*x7 - plant_q_R1_3*plant_q_R2_2;
   const double par22 = pc[46];
   const double x28 = M1_2*par22 + plant_q_R1_3*x7;
   const double friction_fc1 = pc[4], x17 = pc[18], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[54] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[55] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[56] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[57] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[58] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[59] * state[5];
   const double x18 = pc[7]*q1_del2 + pc[12]*q2_del2 + pc[17]*q3_del2;
   const double x20 = pc[6]*q1_del1 + pc[11]*q2_del1 + pc[16]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x21 = plant_d3*sin_q1_m_q2_p_q3;
   const double x29 = cos_q1_m_q2*plant_l2 - x21;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x19 = cos_q1_m_q2_p_q3*plant_d3;
   const double x30 = plant_l2*sin_q1_m_q2 + x19;
   const double x34 = pc[3] + x18*(plant_l1*sin_q1 + x30) + x20*(cos_q1*plant_l1 + x29);
   const double plant_q_A1_2 = sin_q2*x2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[27];
   const double q2dot = state[3];
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double q3dot = state[5];
   const double plant_q_w3 = x1 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double x5 = q1dot*q1dot;
   const double plant_q_A2_3 = cos_q3*par7;
   const double plant_q_csum3 = -plant_q_A1_3*x5 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*x5 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[32];
   const double plant_q_Gsum2 = pc[33]*sin_q1_m_q2 + plant_q_Gsum3;
   const double plant_q_Gsum1 = pc[34]*sin_q1 + plant_q_Gsum2;
   const double q1d = ref[0], q1d_dot = ref[3];
   const double x23 = pc[19]*(-q1d_dot + q1dot) + pc[20]*(state[0] - q1d) + ref[6];
   const double q2d = ref[1], q2d_dot = ref[4];
   const double x24 = pc[21]*(-q2d_dot - x0) + pc[22]*(state[2] - q2d) + ref[7];
   const double q3d = ref[2], q3d_dot = ref[5];
   const double x25 = pc[23]*(-q3d_dot + q3dot) + pc[24]*(state[4] - q3d) + ref[8];
   const double par15 = pc[38];
   const double ctrl_q_R2_3 = par15*sin_q3 + pc[39];
   const double ctrl_q_R1_3 = ctrl_q_R2_3 + sin_q2_m_q3*pc[36];
   const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[40];
   const double x8 = pc[35];
   const double x12 = -ctrl_q_R2_3;
   const double ctrl_q_R1_2 = cos_q2*x8 + ctrl_q_R1_3 + ctrl_q_R2_2 + x12;
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[41];
   const double ctrl_q_A1_2 = sin_q2*x8;
   const double ctrl_q_A1_3 = cos_q2_m_q3*pc[37];
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_w3 = x1 + q3dot;
   const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
   const double ctrl_q_A2_3 = cos_q3*par15;
   const double ctrl_q_csum3 = -ctrl_q_A1_3*x5 - ctrl_q_A2_3*ctrl_q_wsq2;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x5 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
   const double ctrl_q_Gsum3 = cos_q1_m_q2_p_q3*pc[42];
   const double ctrl_q_Gsum2 = ctrl_q_Gsum3 + pc[43]*sin_q1_m_q2;
   const double ctrl_q_Gsum1 = ctrl_q_Gsum2 + pc[44]*sin_q1;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x35 = fmin(fmax(ctrl_q_Gsum1 + ctrl_q_R1_1*x23 + Mc1_2*x24 + ctrl_q_R1_3*x25 + ctrl_q_csum1, pc[48]), pc[5]);
   const double x36 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x34 + pc[49]*q1dot + x35 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x17)
   ));
   const double friction_fc2 = pc[9];
   const double x31 = pc[8] - x18*x30 - x20*x29;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x32 = fmin(fmax(Gc_2 + Mc1_2*x23 + ctrl_q_R2_2*x24 + x12*x25 + cc_2, pc[50]), pc[10]);
   const double x33 = -G_2 - c_2 + dist_on*x31 + pc[51]*q2dot + x32 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x17)
   ));
   const double friction_fc3 = pc[14];
   const double x22 = pc[13] + x18*x19 - x20*x21;
   const double x26 = fmin(fmax(ctrl_q_Gsum3 + ctrl_q_R1_3*x23 + x12*x24 + pc[47]*x25 + ctrl_q_csum3, pc[52]), pc[15]);
   const double x27 = -plant_q_Gsum3 - plant_q_csum3 + dist_on*x22 + pc[53]*q3dot + x26 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x17)
   ));
   const double plant_q_R1_1 = pc[31] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x14 = M1_2*M1_2;
   const double x15 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x13 + 2*M1_2*plant_q_R1_3*x7 - plant_q_R2_2*x15 + par22*x14;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x16*x27 + x28*x33 + x36*(plant_q_R2_2*M3_3 - x13));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x37 = -plant_q_R1_1*x7 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x27*x37 + x28*x36 + x33*(plant_q_R1_1*M3_3 - x15));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x16*x36 + x27*(plant_q_R1_1*plant_q_R2_2 - x14) + x33*x37);
   dx[5] = M_x0_3;
   if (out) {
      out[0] = x35;
      out[1] = x32;
      out[2] = x26;
      out[3] = dist_on*x34;
      out[4] = dist_on*x31;
      out[5] = dist_on*x22;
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
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M3_3 = pc[41], par7 = pc[24], sin_q3 = trig[4];
   const double plant_q_R2_3 = par7*sin_q3 + pc[25];
   const double plant_q_R2_2 = pc[26] + 2*plant_q_R2_3;
   const double x7 = -plant_q_R2_3;
   const double x13 = x7*x7;
   const double cos_q2 = trig[3], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[22];
   const double x2 = pc[21];
   const double plant_q_R1_2 = cos_q2*x2 + plant_q_R1_3 + plant_q_R2_2 + x7;
   const double M1_2 = -plant_q_R1_2;
   const double x16 = M1_2*x7 - plant_q_R1_3*plant_q_R2_2;
   const double par22 = pc[42];
   const double x30 = M1_2*par22 + plant_q_R1_3*x7;
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[47] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[48] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[49] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[50] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[51] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[52] * state[5];
   const double x17 = pc[6]*q1_del2 + pc[10]*q2_del2 + pc[14]*q3_del2;
   const double x19 = pc[5]*q1_del1 + pc[9]*q2_del1 + pc[13]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x20 = plant_d3*sin_q1_m_q2_p_q3;
   const double x31 = cos_q1_m_q2*plant_l2 - x20;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x18 = cos_q1_m_q2_p_q3*plant_d3;
   const double x32 = plant_l2*sin_q1_m_q2 + x18;
   const double x36 = dist_on*(pc[4] + x17*(plant_l1*sin_q1 + x32) + x19*(cos_q1*plant_l1 + x31));
   const double plant_q_A1_2 = sin_q2*x2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[23];
   const double q2dot = state[3];
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double q3dot = state[5];
   const double plant_q_w3 = x1 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double x5 = q1dot*q1dot;
   const double plant_q_A2_3 = cos_q3*par7;
   const double plant_q_csum3 = -plant_q_A1_3*x5 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*x5 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[28];
   const double plant_q_Gsum2 = pc[29]*sin_q1_m_q2 + plant_q_Gsum3;
   const double plant_q_Gsum1 = pc[30]*sin_q1 + plant_q_Gsum2;
   const double q1d = ref[0], q1d_dot = ref[3];
   const double x22 = pc[3]*q1dot + state[6];
   const double x23 = pc[15]*(-q1d_dot + q1dot) + pc[16]*(state[0] - q1d) + ref[6] - x22;
   const double q2d = ref[1], q2d_dot = ref[4];
   const double x24 = pc[7]*q2dot + state[7];
   const double x25 = pc[17]*(-q2d_dot - x0) + pc[18]*(state[2] - q2d) + ref[7] - x24;
   const double q3d = ref[2], q3d_dot = ref[5];
   const double x26 = pc[11]*q3dot + state[8];
   const double x27 = pc[19]*(-q3d_dot + q3dot) + pc[20]*(state[4] - q3d) + ref[8] - x26;
   const double par15 = pc[34];
   const double ctrl_q_R2_3 = par15*sin_q3 + pc[35];
   const double ctrl_q_R1_3 = ctrl_q_R2_3 + sin_q2_m_q3*pc[32];
   const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[36];
   const double x8 = pc[31];
   const double x12 = -ctrl_q_R2_3;
   const double ctrl_q_R1_2 = cos_q2*x8 + ctrl_q_R1_3 + ctrl_q_R2_2 + x12;
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[37];
   const double ctrl_q_A1_2 = sin_q2*x8;
   const double ctrl_q_A1_3 = cos_q2_m_q3*pc[33];
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_w3 = x1 + q3dot;
   const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
   const double ctrl_q_A2_3 = cos_q3*par15;
   const double ctrl_q_csum3 = -ctrl_q_A1_3*x5 - ctrl_q_A2_3*ctrl_q_wsq2;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x5 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
   const double ctrl_q_Gsum3 = cos_q1_m_q2_p_q3*pc[38];
   const double ctrl_q_Gsum2 = ctrl_q_Gsum3 + pc[39]*sin_q1_m_q2;
   const double ctrl_q_Gsum1 = ctrl_q_Gsum2 + pc[40]*sin_q1;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x37 = ctrl_q_Gsum1 + ctrl_q_R1_1*x23 + Mc1_2*x25 + ctrl_q_R1_3*x27 + ctrl_q_csum1;
   const double x38 = -plant_q_Gsum1 - plant_q_csum1 + x36 + x37;
   const double x33 = dist_on*(pc[8] - x17*x32 - x19*x31);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x34 = Gc_2 + Mc1_2*x23 + ctrl_q_R2_2*x25 + x12*x27 + cc_2;
   const double x35 = -G_2 - c_2 + x33 + x34;
   const double x21 = dist_on*(pc[12] + x17*x18 - x19*x20);
   const double Mc3_3 = pc[43];
   const double x28 = ctrl_q_Gsum3 + ctrl_q_R1_3*x23 + x12*x25 + Mc3_3*x27 + ctrl_q_csum3;
   const double x29 = -plant_q_Gsum3 - plant_q_csum3 + x21 + x28;
   const double plant_q_R1_1 = pc[27] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x14 = M1_2*M1_2;
   const double x15 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x13 + 2*M1_2*plant_q_R1_3*x7 - plant_q_R2_2*x15 + par22*x14;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x16*x29 + x30*x35 + x38*(plant_q_R2_2*M3_3 - x13));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x39 = -plant_q_R1_1*x7 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x29*x39 + x30*x38 + x35*(plant_q_R1_1*M3_3 - x15));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x16*x38 + x29*(plant_q_R1_1*plant_q_R2_2 - x14) + x35*x39);
   dx[5] = M_x0_3;
   const double par23 = pc[44];
   dx[6] = par23*x22 + par23*x23;
   const double par24 = pc[45];
   dx[7] = par24*x24 + par24*x25;
   const double par25 = pc[46];
   dx[8] = par25*x26 + par25*x27;
   if (out) {
      out[0] = x37;
      out[1] = x34;
      out[2] = x28;
      out[3] = x36;
      out[4] = x33;
      out[5] = x21;
      out[6] = x22;
      out[7] = x24;
      out[8] = x26;
      out[9] = ctrl_q_R1_1*x22 + Mc1_2*x24 + ctrl_q_R1_3*x26;
      out[10] = Mc1_2*x22 + ctrl_q_R2_2*x24 + x12*x26;
      out[11] = ctrl_q_R1_3*x22 + x12*x24 + Mc3_3*x26;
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
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M3_3 = pc[48], par1 = pc[31], sin_q3 = trig[4];
   const double plant_q_R2_3 = par1*sin_q3 + pc[32];
   const double plant_q_R2_2 = pc[33] + 2*plant_q_R2_3;
   const double x7 = -plant_q_R2_3;
   const double x31 = x7*x7;
   const double cos_q2 = trig[3], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[29];
   const double x2 = pc[28];
   const double plant_q_R1_2 = cos_q2*x2 + plant_q_R1_3 + plant_q_R2_2 + x7;
   const double M1_2 = -plant_q_R1_2;
   const double x34 = M1_2*x7 - plant_q_R1_3*plant_q_R2_2;
   const double par16 = pc[49];
   const double x42 = M1_2*par16 + plant_q_R1_3*x7;
   const double friction_fc1 = pc[7], x35 = pc[27], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[61] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[62] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[63] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[64] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[65] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[66] * state[5];
   const double x36 = pc[10]*q1_del2 + pc[18]*q2_del2 + pc[26]*q3_del2;
   const double x38 = pc[9]*q1_del1 + pc[17]*q2_del1 + pc[25]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x39 = plant_d3*sin_q1_m_q2_p_q3;
   const double x43 = cos_q1_m_q2*plant_l2 - x39;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x37 = cos_q1_m_q2_p_q3*plant_d3;
   const double x44 = plant_l2*sin_q1_m_q2 + x37;
   const double x47 = pc[6] + x36*(plant_l1*sin_q1 + x44) + x38*(cos_q1*plant_l1 + x43);
   const double plant_q_A1_2 = sin_q2*x2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[30];
   const double q2dot = state[3];
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double q3dot = state[5];
   const double plant_q_w3 = x1 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double x5 = q1dot*q1dot;
   const double plant_q_A2_3 = cos_q3*par1;
   const double plant_q_csum3 = -plant_q_A1_3*x5 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*x5 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[35];
   const double plant_q_Gsum2 = pc[36]*sin_q1_m_q2 + plant_q_Gsum3;
   const double plant_q_Gsum1 = pc[37]*sin_q1 + plant_q_Gsum2;
   const double q1d = ref[0], q1d_dot = ref[3];
   const double x13 = pc[5]*q1dot + state[6];
   const double x14 = pc[4]*(-q1d_dot + q1dot) + pc[3]*(state[0] - q1d) - ref[6] + x13;
   const double x15 = -x14;
   const double q2d = ref[1], q2d_dot = ref[4];
   const double x16 = pc[13]*q2dot + state[7];
   const double x17 = pc[12]*(-q2d_dot - x0) + pc[11]*(state[2] - q2d) - ref[7] + x16;
   const double x18 = -x17;
   const double q3d = ref[2], q3d_dot = ref[5];
   const double x19 = pc[21]*q3dot + state[8];
   const double x20 = pc[20]*(-q3d_dot + q3dot) + pc[19]*(state[4] - q3d) - ref[8] + x19;
   const double x21 = -x20;
   const double par9 = pc[41];
   const double ctrl_q_R2_3 = pc[42] + par9*sin_q3;
   const double ctrl_q_R1_3 = ctrl_q_R2_3 + sin_q2_m_q3*pc[39];
   const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[43];
   const double x8 = pc[38];
   const double x12 = -ctrl_q_R2_3;
   const double ctrl_q_R1_2 = cos_q2*x8 + ctrl_q_R1_3 + ctrl_q_R2_2 + x12;
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[44];
   const double ctrl_q_A1_2 = sin_q2*x8;
   const double ctrl_q_A1_3 = cos_q2_m_q3*pc[40];
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_w3 = x1 + q3dot;
   const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
   const double ctrl_q_A2_3 = cos_q3*par9;
   const double ctrl_q_csum3 = -ctrl_q_A1_3*x5 - ctrl_q_A2_3*ctrl_q_wsq2;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x5 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
   const double ctrl_q_Gsum3 = cos_q1_m_q2_p_q3*pc[45];
   const double ctrl_q_Gsum2 = ctrl_q_Gsum3 + pc[46]*sin_q1_m_q2;
   const double ctrl_q_Gsum1 = ctrl_q_Gsum2 + pc[47]*sin_q1;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x22 = ctrl_q_Gsum1 + ctrl_q_R1_1*x15 + Mc1_2*x18 + ctrl_q_R1_3*x21 + ctrl_q_csum1;
   const double x23 = fmin(fmax(x22, pc[52]), pc[8]);
   const double x24 = -x23;
   const double x48 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x47 + pc[53]*q1dot - x24 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x35)
   ));
   const double friction_fc2 = pc[15];
   const double x45 = pc[14] - x36*x44 - x38*x43;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x25 = Gc_2 + Mc1_2*x15 + ctrl_q_R2_2*x18 + x12*x21 + cc_2;
   const double x26 = fmin(fmax(x25, pc[54]), pc[16]);
   const double x27 = -x26;
   const double x46 = -G_2 - c_2 + dist_on*x45 + pc[55]*q2dot - x27 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x35)
   ));
   const double friction_fc3 = pc[23];
   const double x40 = pc[22] + x36*x37 - x38*x39;
   const double Mc3_3 = pc[50];
   const double x28 = ctrl_q_Gsum3 + ctrl_q_R1_3*x15 + x12*x18 + Mc3_3*x21 + ctrl_q_csum3;
   const double x29 = fmin(fmax(x28, pc[56]), pc[24]);
   const double x30 = -x29;
   const double x41 = -plant_q_Gsum3 - plant_q_csum3 + dist_on*x40 + pc[57]*q3dot - x30 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x35)
   ));
   const double plant_q_R1_1 = pc[34] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x32 = M1_2*M1_2;
   const double x33 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x31 + 2*M1_2*plant_q_R1_3*x7 - plant_q_R2_2*x33 + par16*x32;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x34*x41 + x42*x46 + x48*(plant_q_R2_2*M3_3 - x31));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x49 = -plant_q_R1_1*x7 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x41*x49 + x42*x48 + x46*(plant_q_R1_1*M3_3 - x33));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x34*x48 + x41*(plant_q_R1_1*plant_q_R2_2 - x32) + x46*x49);
   dx[5] = M_x0_3;
   const double par24 = pc[58];
   const double x50 = x12*x12;
   const double x54 = Mc1_2*x12 - ctrl_q_R1_3*ctrl_q_R2_2;
   const double par17 = pc[51];
   const double x53 = Mc1_2*par17 + ctrl_q_R1_3*x12;
   const double excess1 = x22 + x24;
   const double excess2 = x25 + x27;
   const double excess3 = x28 + x30;
   const double x51 = Mc1_2*Mc1_2;
   const double x52 = ctrl_q_R1_3*ctrl_q_R1_3;
   const double Mc_det = ctrl_q_R1_1*ctrl_q_R2_2*Mc3_3 - ctrl_q_R1_1*x50 + 2*Mc1_2*ctrl_q_R1_3*x12 - ctrl_q_R2_2*x52 + par17*x51;
   const double Mc_idet = 1.0/Mc_det;
   const double Mc_x0_1 = Mc_idet*(-excess1*(ctrl_q_R2_2*Mc3_3 - x50) - excess2*x53 - excess3*x54);
   dx[6] = par24*x13 + par24*(Mc_x0_1 - x14);
   const double par25 = pc[59];
   const double x55 = -ctrl_q_R1_1*x12 + Mc1_2*ctrl_q_R1_3;
   const double Mc_x0_2 = Mc_idet*(-excess1*x53 - excess2*(ctrl_q_R1_1*Mc3_3 - x52) - excess3*x55);
   dx[7] = par25*x16 + par25*(Mc_x0_2 - x17);
   const double par26 = pc[60];
   const double Mc_x0_3 = Mc_idet*(-excess1*x54 - excess2*x55 - excess3*(ctrl_q_R1_1*ctrl_q_R2_2 - x51));
   dx[8] = par26*x19 + par26*(Mc_x0_3 - x20);
   if (out) {
      out[0] = x23;
      out[1] = x26;
      out[2] = x29;
      out[3] = dist_on*x47;
      out[4] = dist_on*x45;
      out[5] = dist_on*x40;
      out[6] = x13;
      out[7] = x16;
      out[8] = x19;
      out[9] = ctrl_q_R1_1*x13 + Mc1_2*x16 + ctrl_q_R1_3*x19;
      out[10] = Mc1_2*x13 + ctrl_q_R2_2*x16 + x12*x19;
      out[11] = ctrl_q_R1_3*x13 + x12*x16 + Mc3_3*x19;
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
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M3_3 = pc[42], par1 = pc[25], sin_q3 = trig[4];
   const double plant_q_R2_3 = par1*sin_q3 + pc[26];
   const double plant_q_R2_2 = pc[27] + 2*plant_q_R2_3;
   const double x4 = -plant_q_R2_3;
   const double x11 = x4*x4;
   const double cos_q2 = trig[3], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[23];
   const double x0 = pc[22];
   const double plant_q_R1_2 = cos_q2*x0 + plant_q_R1_3 + plant_q_R2_2 + x4;
   const double M1_2 = -plant_q_R1_2;
   const double x14 = M1_2*x4 - plant_q_R1_3*plant_q_R2_2;
   const double par16 = pc[43];
   const double x36 = M1_2*par16 + plant_q_R1_3*x4;
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[54] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[55] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[56] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[57] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[58] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[59] * state[5];
   const double x15 = pc[9]*q1_del2 + pc[15]*q2_del2 + pc[21]*q3_del2;
   const double x17 = pc[8]*q1_del1 + pc[14]*q2_del1 + pc[20]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x18 = plant_d3*sin_q1_m_q2_p_q3;
   const double x37 = cos_q1_m_q2*plant_l2 - x18;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x16 = cos_q1_m_q2_p_q3*plant_d3;
   const double x38 = plant_l2*sin_q1_m_q2 + x16;
   const double x42 = dist_on*(pc[7] + x15*(plant_l1*sin_q1 + x38) + x17*(cos_q1*plant_l1 + x37));
   const double plant_q_A1_2 = sin_q2*x0;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[24];
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = state[5];
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par1;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[29];
   const double plant_q_Gsum2 = pc[30]*sin_q1_m_q2 + plant_q_Gsum3;
   const double plant_q_Gsum1 = pc[31]*sin_q1 + plant_q_Gsum2;
   const double q1d = ref[0], q1d_dot = ref[3], what1 = state[7];
   const double x20 = -what1;
   const double x21 = -state[6];
   const double x22 = pc[6]*what1 + state[12];
   const double x23 = pc[5]*(-q1d_dot - x20) + pc[4]*(-q1d - x21) - ref[6] + x22;
   const double x24 = -x23;
   const double q2d = ref[1], q2d_dot = ref[4], what2 = state[9];
   const double x5 = -what2;
   const double x25 = -state[8];
   const double x26 = pc[12]*what2 + state[13];
   const double x27 = pc[11]*(-q2d_dot - x5) + pc[10]*(-q2d - x25) - ref[7] + x26;
   const double x28 = -x27;
   const double q3d = ref[2], q3d_dot = ref[5], what3 = state[11];
   const double x29 = -what3;
   const double x30 = -state[10];
   const double x31 = pc[18]*what3 + state[14];
   const double x32 = pc[17]*(-q3d_dot - x29) + pc[16]*(-q3d - x30) - ref[8] + x31;
   const double x33 = -x32;
   const double cos_qhat2 = trig[9], cos_qhat3 = trig[11], sin_qhat2 = trig[8], sin_qhat3 = trig[10];
   const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const double par9 = pc[35];
   const double ctrl_qhat_R2_3 = pc[36] + par9*sin_qhat3;
   const double ctrl_qhat_R1_3 = ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*pc[33];
   const double ctrl_qhat_R2_2 = 2*ctrl_qhat_R2_3 + pc[37];
   const double x6 = pc[32];
   const double x10 = -ctrl_qhat_R2_3;
   const double ctrl_qhat_R1_2 = cos_qhat2*x6 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + x10;
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + pc[38];
   const double ctrl_qhat_A1_2 = sin_qhat2*x6;
   const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double ctrl_qhat_A1_3 = cos_qhat2_m_qhat3*pc[34];
   const double ctrl_qhat_w2 = what1 + x5;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
   const double ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
   const double ctrl_qhat_A2_3 = cos_qhat3*par9;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
   const double sin_qhat1 = trig[6], cos_qhat1 = trig[7];
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const double ctrl_qhat_Gsum3 = cos_qhat1_m_qhat2_p_qhat3*pc[39];
   const double ctrl_qhat_Gsum2 = ctrl_qhat_Gsum3 + pc[40]*sin_qhat1_m_qhat2;
   const double ctrl_qhat_Gsum1 = ctrl_qhat_Gsum2 + pc[41]*sin_qhat1;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   const double x43 = ctrl_qhat_Gsum1 + ctrl_qhat_R1_1*x24 + Mc1_2*x28 + ctrl_qhat_R1_3*x33 + ctrl_qhat_csum1;
   const double x44 = -plant_q_Gsum1 - plant_q_csum1 + x42 + x43;
   const double x39 = dist_on*(pc[13] - x15*x38 - x17*x37);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_qhat_csum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   const double x40 = Gc_2 + Mc1_2*x24 + ctrl_qhat_R2_2*x28 + x10*x33 + cc_2;
   const double x41 = -G_2 - c_2 + x39 + x40;
   const double x19 = dist_on*(pc[19] + x15*x16 - x17*x18);
   const double Mc3_3 = pc[44];
   const double x34 = ctrl_qhat_Gsum3 + ctrl_qhat_R1_3*x24 + x10*x28 + Mc3_3*x33 + ctrl_qhat_csum3;
   const double x35 = -plant_q_Gsum3 - plant_q_csum3 + x19 + x34;
   const double plant_q_R1_1 = pc[28] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x12 = M1_2*M1_2;
   const double x13 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x11 + 2*M1_2*plant_q_R1_3*x4 - plant_q_R2_2*x13 + par16*x12;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x14*x35 + x36*x41 + x44*(plant_q_R2_2*M3_3 - x11));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x45 = -plant_q_R1_1*x4 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x35*x45 + x36*x44 + x41*(plant_q_R1_1*M3_3 - x13));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x14*x44 + x35*(plant_q_R1_1*plant_q_R2_2 - x12) + x41*x45);
   dx[5] = M_x0_3;
   const double x46 = -state[0] - x21;
   dx[6] = pc[45]*x46 - x20;
   const double hgo_uses_tauhat = pc[3];
   dx[7] = hgo_uses_tauhat*x22 + pc[46]*x46 - x23;
   const double x47 = -state[2] - x25;
   dx[8] = pc[47]*x47 - x5;
   dx[9] = hgo_uses_tauhat*x26 + pc[48]*x47 - x27;
   const double x48 = -state[4] - x30;
   dx[10] = pc[49]*x48 - x29;
   dx[11] = hgo_uses_tauhat*x31 + pc[50]*x48 - x32;
   const double par23 = pc[51];
   dx[12] = par23*x22 + par23*x24;
   const double par24 = pc[52];
   dx[13] = par24*x26 + par24*x28;
   const double par25 = pc[53];
   dx[14] = par25*x31 + par25*x33;
   if (out) {
      out[0] = x43;
      out[1] = x40;
      out[2] = x34;
      out[3] = x42;
      out[4] = x39;
      out[5] = x19;
      out[6] = x22;
      out[7] = x26;
      out[8] = x31;
      out[9] = ctrl_qhat_R1_1*x22 + Mc1_2*x26 + ctrl_qhat_R1_3*x31;
      out[10] = Mc1_2*x22 + ctrl_qhat_R2_2*x26 + x10*x31;
      out[11] = ctrl_qhat_R1_3*x22 + x10*x26 + Mc3_3*x31;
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
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M3_3 = pc[49], par1 = pc[32], sin_q3 = trig[4];
   const double plant_q_R2_3 = par1*sin_q3 + pc[33];
   const double plant_q_R2_2 = pc[34] + 2*plant_q_R2_3;
   const double x4 = -plant_q_R2_3;
   const double x34 = x4*x4;
   const double cos_q2 = trig[3], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[30];
   const double x0 = pc[29];
   const double plant_q_R1_2 = cos_q2*x0 + plant_q_R1_3 + plant_q_R2_2 + x4;
   const double M1_2 = -plant_q_R1_2;
   const double x37 = M1_2*x4 - plant_q_R1_3*plant_q_R2_2;
   const double par16 = pc[50];
   const double x45 = M1_2*par16 + plant_q_R1_3*x4;
   const double friction_fc1 = pc[8], x38 = pc[28], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[68] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[69] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[70] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[71] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[72] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[73] * state[5];
   const double x39 = pc[11]*q1_del2 + pc[19]*q2_del2 + pc[27]*q3_del2;
   const double x41 = pc[10]*q1_del1 + pc[18]*q2_del1 + pc[26]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x42 = plant_d3*sin_q1_m_q2_p_q3;
   const double x46 = cos_q1_m_q2*plant_l2 - x42;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x40 = cos_q1_m_q2_p_q3*plant_d3;
   const double x47 = plant_l2*sin_q1_m_q2 + x40;
   const double x50 = pc[7] + x39*(plant_l1*sin_q1 + x47) + x41*(cos_q1*plant_l1 + x46);
   const double plant_q_A1_2 = sin_q2*x0;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[31];
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = state[5];
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par1;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[36];
   const double plant_q_Gsum2 = pc[37]*sin_q1_m_q2 + plant_q_Gsum3;
   const double plant_q_Gsum1 = pc[38]*sin_q1 + plant_q_Gsum2;
   const double q1d = ref[0], q1d_dot = ref[3], what1 = state[7];
   const double x11 = -what1;
   const double x12 = -state[6];
   const double x13 = pc[6]*what1 + state[12];
   const double x14 = pc[5]*(-q1d_dot - x11) + pc[4]*(-q1d - x12) - ref[6] + x13;
   const double x15 = -x14;
   const double q2d = ref[1], q2d_dot = ref[4], what2 = state[9];
   const double x5 = -what2;
   const double x16 = -state[8];
   const double x17 = pc[14]*what2 + state[13];
   const double x18 = pc[13]*(-q2d_dot - x5) + pc[12]*(-q2d - x16) - ref[7] + x17;
   const double x19 = -x18;
   const double q3d = ref[2], q3d_dot = ref[5], what3 = state[11];
   const double x20 = -what3;
   const double x21 = -state[10];
   const double x22 = pc[22]*what3 + state[14];
   const double x23 = pc[21]*(-q3d_dot - x20) + pc[20]*(-q3d - x21) - ref[8] + x22;
   const double x24 = -x23;
   const double cos_qhat2 = trig[9], cos_qhat3 = trig[11], sin_qhat2 = trig[8], sin_qhat3 = trig[10];
   const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const double par9 = pc[42];
   const double ctrl_qhat_R2_3 = pc[43] + par9*sin_qhat3;
   const double ctrl_qhat_R1_3 = ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*pc[40];
   const double ctrl_qhat_R2_2 = 2*ctrl_qhat_R2_3 + pc[44];
   const double x6 = pc[39];
   const double x10 = -ctrl_qhat_R2_3;
   const double ctrl_qhat_R1_2 = cos_qhat2*x6 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + x10;
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + pc[45];
   const double ctrl_qhat_A1_2 = sin_qhat2*x6;
   const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double ctrl_qhat_A1_3 = cos_qhat2_m_qhat3*pc[41];
   const double ctrl_qhat_w2 = what1 + x5;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
   const double ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
   const double ctrl_qhat_A2_3 = cos_qhat3*par9;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
   const double sin_qhat1 = trig[6], cos_qhat1 = trig[7];
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const double ctrl_qhat_Gsum3 = cos_qhat1_m_qhat2_p_qhat3*pc[46];
   const double ctrl_qhat_Gsum2 = ctrl_qhat_Gsum3 + pc[47]*sin_qhat1_m_qhat2;
   const double ctrl_qhat_Gsum1 = ctrl_qhat_Gsum2 + pc[48]*sin_qhat1;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   const double x25 = ctrl_qhat_Gsum1 + ctrl_qhat_R1_1*x15 + Mc1_2*x19 + ctrl_qhat_R1_3*x24 + ctrl_qhat_csum1;
   const double x26 = fmin(fmax(x25, pc[53]), pc[9]);
   const double x27 = -x26;
   const double x51 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x50 + pc[54]*q1dot - x27 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x38)
   ));
   const double friction_fc2 = pc[16];
   const double x48 = pc[15] - x39*x47 - x41*x46;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_qhat_csum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   const double x28 = Gc_2 + Mc1_2*x15 + ctrl_qhat_R2_2*x19 + x10*x24 + cc_2;
   const double x29 = fmin(fmax(x28, pc[55]), pc[17]);
   const double x30 = -x29;
   const double x49 = -G_2 - c_2 + dist_on*x48 + pc[56]*q2dot - x30 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x38)
   ));
   const double friction_fc3 = pc[24];
   const double x43 = pc[23] + x39*x40 - x41*x42;
   const double Mc3_3 = pc[51];
   const double x31 = ctrl_qhat_Gsum3 + ctrl_qhat_R1_3*x15 + x10*x19 + Mc3_3*x24 + ctrl_qhat_csum3;
   const double x32 = fmin(fmax(x31, pc[57]), pc[25]);
   const double x33 = -x32;
   const double x44 = -plant_q_Gsum3 - plant_q_csum3 + dist_on*x43 + pc[58]*q3dot - x33 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x38)
   ));
   const double plant_q_R1_1 = pc[35] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x35 = M1_2*M1_2;
   const double x36 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x34 + 2*M1_2*plant_q_R1_3*x4 - plant_q_R2_2*x36 + par16*x35;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x37*x44 + x45*x49 + x51*(plant_q_R2_2*M3_3 - x34));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x52 = -plant_q_R1_1*x4 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x44*x52 + x45*x51 + x49*(plant_q_R1_1*M3_3 - x36));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x37*x51 + x44*(plant_q_R1_1*plant_q_R2_2 - x35) + x49*x52);
   dx[5] = M_x0_3;
   const double x62 = -state[0] - x12;
   dx[6] = pc[59]*x62 - x11;
   const double hgo_uses_tauhat = pc[3];
   const double x53 = x10*x10;
   const double x57 = Mc1_2*x10 - ctrl_qhat_R1_3*ctrl_qhat_R2_2;
   const double par17 = pc[52];
   const double x56 = Mc1_2*par17 + ctrl_qhat_R1_3*x10;
   const double excess1 = x25 + x27;
   const double excess2 = x28 + x30;
   const double excess3 = x31 + x33;
   const double x54 = Mc1_2*Mc1_2;
   const double x55 = ctrl_qhat_R1_3*ctrl_qhat_R1_3;
   const double Mc_det = ctrl_qhat_R1_1*ctrl_qhat_R2_2*Mc3_3 - ctrl_qhat_R1_1*x53 + 2*Mc1_2*ctrl_qhat_R1_3*x10 - ctrl_qhat_R2_2*x55 + par17*x54;
   const double Mc_idet = 1.0/Mc_det;
   const double x58 = Mc_idet*(-excess1*(ctrl_qhat_R2_2*Mc3_3 - x53) - excess2*x56 - excess3*x57);
   dx[7] = x58 + hgo_uses_tauhat*x13 + pc[60]*x62 - x14;
   const double x63 = -state[2] - x16;
   dx[8] = pc[61]*x63 - x5;
   const double x59 = -ctrl_qhat_R1_1*x10 + Mc1_2*ctrl_qhat_R1_3;
   const double x60 = Mc_idet*(-excess1*x56 - excess2*(ctrl_qhat_R1_1*Mc3_3 - x55) - excess3*x59);
   dx[9] = x60 + hgo_uses_tauhat*x17 + pc[62]*x63 - x18;
   const double x64 = -state[4] - x21;
   dx[10] = pc[63]*x64 - x20;
   const double x61 = Mc_idet*(-excess1*x57 - excess2*x59 - excess3*(ctrl_qhat_R1_1*ctrl_qhat_R2_2 - x54));
   dx[11] = x61 + hgo_uses_tauhat*x22 + pc[64]*x64 - x23;
   const double par30 = pc[65];
   dx[12] = par30*x13 + par30*(x58 - x14);
   const double par31 = pc[66];
   dx[13] = par31*x17 + par31*(x60 - x18);
   const double par32 = pc[67];
   dx[14] = par32*x22 + par32*(x61 - x23);
   if (out) {
      out[0] = x26;
      out[1] = x29;
      out[2] = x32;
      out[3] = dist_on*x50;
      out[4] = dist_on*x48;
      out[5] = dist_on*x43;
      out[6] = x13;
      out[7] = x17;
      out[8] = x22;
      out[9] = ctrl_qhat_R1_1*x13 + Mc1_2*x17 + ctrl_qhat_R1_3*x22;
      out[10] = Mc1_2*x13 + ctrl_qhat_R2_2*x17 + x10*x22;
      out[11] = ctrl_qhat_R1_3*x13 + x10*x17 + Mc3_3*x22;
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
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M3_3 = pc[41], par7 = pc[24], sin_q3 = trig[4];
   const double plant_q_R2_3 = par7*sin_q3 + pc[25];
   const double plant_q_R2_2 = pc[26] + 2*plant_q_R2_3;
   const double x7 = -plant_q_R2_3;
   const double x16 = x7*x7;
   const double cos_q2 = trig[3], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[22];
   const double x2 = pc[21];
   const double plant_q_R1_2 = cos_q2*x2 + plant_q_R1_3 + plant_q_R2_2 + x7;
   const double M1_2 = -plant_q_R1_2;
   const double x25 = M1_2*x7 - plant_q_R1_3*plant_q_R2_2;
   const double par22 = pc[42];
   const double x37 = M1_2*par22 + plant_q_R1_3*x7;
   const double plant_q_R1_1 = pc[27] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x17 = M1_2*M1_2;
   const double x18 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x16 + 2*M1_2*plant_q_R1_3*x7 - plant_q_R2_2*x18 + par22*x17;
   const double M_idet = 1.0/M_det;
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[45] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[46] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[47] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[48] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[49] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[50] * state[5];
   const double x26 = pc[6]*q1_del2 + pc[10]*q2_del2 + pc[14]*q3_del2;
   const double x28 = pc[5]*q1_del1 + pc[9]*q2_del1 + pc[13]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x29 = plant_d3*sin_q1_m_q2_p_q3;
   const double x38 = cos_q1_m_q2*plant_l2 - x29;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x27 = cos_q1_m_q2_p_q3*plant_d3;
   const double x39 = plant_l2*sin_q1_m_q2 + x27;
   const double x44 = dist_on*(pc[4] + x26*(plant_l1*sin_q1 + x39) + x28*(cos_q1*plant_l1 + x38));
   const double plant_q_A1_2 = sin_q2*x2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[23];
   const double q2dot = state[3];
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double q3dot = state[5];
   const double plant_q_w3 = x1 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double x5 = q1dot*q1dot;
   const double plant_q_A2_3 = cos_q3*par7;
   const double plant_q_csum3 = -plant_q_A1_3*x5 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*x5 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[28];
   const double plant_q_Gsum2 = pc[29]*sin_q1_m_q2 + plant_q_Gsum3;
   const double plant_q_Gsum1 = pc[30]*sin_q1 + plant_q_Gsum2;
   const double ctrl_q_Gsum3 = cos_q1_m_q2_p_q3*pc[38];
   const double ctrl_q_Gsum2 = ctrl_q_Gsum3 + pc[39]*sin_q1_m_q2;
   const double ctrl_q_Gsum1 = ctrl_q_Gsum2 + pc[40]*sin_q1;
   const double q1d = ref[0], q1d_dot = ref[3];
   const double x31 = pc[15]*(-q1d_dot + q1dot) + pc[16]*(state[0] - q1d) + ref[6];
   const double q2d = ref[1], q2d_dot = ref[4];
   const double x32 = pc[17]*(-q2d_dot - x0) + pc[18]*(state[2] - q2d) + ref[7];
   const double q3d = ref[2], q3d_dot = ref[5];
   const double x33 = pc[19]*(-q3d_dot + q3dot) + pc[20]*(state[4] - q3d) + ref[8];
   const double par15 = pc[34];
   const double ctrl_q_R2_3 = par15*sin_q3 + pc[35];
   const double ctrl_q_R1_3 = ctrl_q_R2_3 + sin_q2_m_q3*pc[32];
   const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[36];
   const double x8 = pc[31];
   const double x12 = -ctrl_q_R2_3;
   const double ctrl_q_R1_2 = cos_q2*x8 + ctrl_q_R1_3 + ctrl_q_R2_2 + x12;
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[37];
   const double ctrl_q_A1_2 = sin_q2*x8;
   const double ctrl_q_A1_3 = cos_q2_m_q3*pc[33];
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_w3 = x1 + q3dot;
   const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
   const double ctrl_q_A2_3 = cos_q3*par15;
   const double ctrl_q_csum3 = -ctrl_q_A1_3*x5 - ctrl_q_A2_3*ctrl_q_wsq2;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x5 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x19 = pc[3]*(ctrl_q_R1_1*q1dot + Mc1_2*q2dot + ctrl_q_R1_3*q3dot - state[6]);
   const double x45 = ctrl_q_R1_1*x31 + Mc1_2*x32 + ctrl_q_R1_3*x33 + ctrl_q_csum1 - x19;
   const double x46 = ctrl_q_Gsum1 + x45;
   const double x47 = -plant_q_Gsum1 - plant_q_csum1 + x44 + x46;
   const double x40 = dist_on*(pc[8] - x26*x39 - x28*x38);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x20 = pc[7]*(Mc1_2*q1dot + ctrl_q_R2_2*q2dot + x12*q3dot - state[7]);
   const double cc_2 = -ctrl_q_csum2;
   const double x41 = Mc1_2*x31 + ctrl_q_R2_2*x32 + x12*x33 + cc_2 - x20;
   const double x42 = Gc_2 + x41;
   const double x43 = -G_2 - c_2 + x40 + x42;
   const double x30 = dist_on*(pc[12] + x26*x27 - x28*x29);
   const double Mc3_3 = pc[43];
   const double x21 = pc[11]*(ctrl_q_R1_3*q1dot + x12*q2dot + Mc3_3*q3dot - state[8]);
   const double x34 = ctrl_q_R1_3*x31 + x12*x32 + Mc3_3*x33 + ctrl_q_csum3 - x21;
   const double x35 = ctrl_q_Gsum3 + x34;
   const double x36 = -plant_q_Gsum3 - plant_q_csum3 + x30 + x35;
   const double M_x0_1 = M_idet*(x25*x36 + x37*x43 + x47*(plant_q_R2_2*M3_3 - x16));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x48 = -plant_q_R1_1*x7 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x36*x48 + x37*x47 + x43*(plant_q_R1_1*M3_3 - x18));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x25*x47 + x36*(plant_q_R1_1*plant_q_R2_2 - x17) + x43*x48);
   dx[5] = M_x0_3;
   const double ctrl_q_tsum3 = -ctrl_q_w3*(-ctrl_q_A1_3*q1dot - ctrl_q_A2_3*x1);
   const double ctrl_q_tsum2 = ctrl_q_tsum3 - x1*(-ctrl_q_A1_2*q1dot + ctrl_q_A2_3*ctrl_q_w3);
   const double ctrl_q_tsum1 = ctrl_q_tsum2 - q1dot*(ctrl_q_A1_2*x1 + ctrl_q_A1_3*ctrl_q_w3);
   dx[6] = ctrl_q_tsum1 + x19 + x45;
   dx[7] = -ctrl_q_tsum2 + x20 + x41;
   dx[8] = ctrl_q_tsum3 + x21 + x34;
   if (out) {
      out[0] = x46;
      out[1] = x42;
      out[2] = x35;
      out[3] = x44;
      out[4] = x40;
      out[5] = x30;
      const double x13 = x12*x12;
      const double x23 = Mc1_2*x12 - ctrl_q_R1_3*ctrl_q_R2_2;
      const double par23 = pc[44];
      const double x22 = Mc1_2*par23 + ctrl_q_R1_3*x12;
      const double x14 = Mc1_2*Mc1_2;
      const double x15 = ctrl_q_R1_3*ctrl_q_R1_3;
      const double Mc_det = ctrl_q_R1_1*ctrl_q_R2_2*Mc3_3 - ctrl_q_R1_1*x13 + 2*Mc1_2*ctrl_q_R1_3*x12 - ctrl_q_R2_2*x15 + par23*x14;
      const double Mc_idet = 1.0/Mc_det;
      const double Mc_x0_1 = Mc_idet*(x19*(ctrl_q_R2_2*Mc3_3 - x13) + x20*x22 + x21*x23);
      out[6] = Mc_x0_1;
      const double x24 = -ctrl_q_R1_1*x12 + Mc1_2*ctrl_q_R1_3;
      const double Mc_x0_2 = Mc_idet*(x19*x22 + x20*(ctrl_q_R1_1*Mc3_3 - x15) + x21*x24);
      out[7] = Mc_x0_2;
      const double Mc_x0_3 = Mc_idet*(x19*x23 + x20*x24 + x21*(ctrl_q_R1_1*ctrl_q_R2_2 - x14));
      out[8] = Mc_x0_3;
      out[9] = x19;
      out[10] = x20;
      out[11] = x21;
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
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M3_3 = pc[48], par7 = pc[31], sin_q3 = trig[4];
   const double plant_q_R2_3 = par7*sin_q3 + pc[32];
   const double plant_q_R2_2 = pc[33] + 2*plant_q_R2_3;
   const double x7 = -plant_q_R2_3;
   const double x16 = x7*x7;
   const double cos_q2 = trig[3], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[29];
   const double x2 = pc[28];
   const double plant_q_R1_2 = cos_q2*x2 + plant_q_R1_3 + plant_q_R2_2 + x7;
   const double M1_2 = -plant_q_R1_2;
   const double x40 = M1_2*x7 - plant_q_R1_3*plant_q_R2_2;
   const double par22 = pc[49];
   const double x48 = M1_2*par22 + plant_q_R1_3*x7;
   const double plant_q_R1_1 = pc[34] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x17 = M1_2*M1_2;
   const double x18 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x16 + 2*M1_2*plant_q_R1_3*x7 - plant_q_R2_2*x18 + par22*x17;
   const double M_idet = 1.0/M_det;
   const double friction_fc1 = pc[5], x41 = pc[27], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[58] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[59] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[60] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[61] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[62] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[63] * state[5];
   const double x42 = pc[8]*q1_del2 + pc[14]*q2_del2 + pc[20]*q3_del2;
   const double x44 = pc[7]*q1_del1 + pc[13]*q2_del1 + pc[19]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x45 = plant_d3*sin_q1_m_q2_p_q3;
   const double x49 = cos_q1_m_q2*plant_l2 - x45;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x43 = cos_q1_m_q2_p_q3*plant_d3;
   const double x50 = plant_l2*sin_q1_m_q2 + x43;
   const double x53 = pc[4] + x42*(plant_l1*sin_q1 + x50) + x44*(cos_q1*plant_l1 + x49);
   const double plant_q_A1_2 = sin_q2*x2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[30];
   const double q2dot = state[3];
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double q3dot = state[5];
   const double plant_q_w3 = x1 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double x5 = q1dot*q1dot;
   const double plant_q_A2_3 = cos_q3*par7;
   const double plant_q_csum3 = -plant_q_A1_3*x5 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*x5 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[35];
   const double plant_q_Gsum2 = pc[36]*sin_q1_m_q2 + plant_q_Gsum3;
   const double plant_q_Gsum1 = pc[37]*sin_q1 + plant_q_Gsum2;
   const double ctrl_q_Gsum3 = cos_q1_m_q2_p_q3*pc[45];
   const double ctrl_q_Gsum2 = ctrl_q_Gsum3 + pc[46]*sin_q1_m_q2;
   const double ctrl_q_Gsum1 = ctrl_q_Gsum2 + pc[47]*sin_q1;
   const double q1d = ref[0], q1d_dot = ref[3];
   const double x20 = pc[21]*(-q1d_dot + q1dot) + pc[22]*(state[0] - q1d) + ref[6];
   const double q2d = ref[1], q2d_dot = ref[4];
   const double x21 = pc[23]*(-q2d_dot - x0) + pc[24]*(state[2] - q2d) + ref[7];
   const double q3d = ref[2], q3d_dot = ref[5];
   const double x22 = pc[25]*(-q3d_dot + q3dot) + pc[26]*(state[4] - q3d) + ref[8];
   const double par15 = pc[41];
   const double ctrl_q_R2_3 = par15*sin_q3 + pc[42];
   const double ctrl_q_R1_3 = ctrl_q_R2_3 + sin_q2_m_q3*pc[39];
   const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[43];
   const double x8 = pc[38];
   const double x12 = -ctrl_q_R2_3;
   const double ctrl_q_R1_2 = cos_q2*x8 + ctrl_q_R1_3 + ctrl_q_R2_2 + x12;
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[44];
   const double ctrl_q_A1_2 = sin_q2*x8;
   const double ctrl_q_A1_3 = cos_q2_m_q3*pc[40];
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_w3 = x1 + q3dot;
   const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
   const double ctrl_q_A2_3 = cos_q3*par15;
   const double ctrl_q_csum3 = -ctrl_q_A1_3*x5 - ctrl_q_A2_3*ctrl_q_wsq2;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x5 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x19 = pc[3]*(ctrl_q_R1_1*q1dot + Mc1_2*q2dot + ctrl_q_R1_3*q3dot - state[6]);
   const double x23 = ctrl_q_R1_1*x20 + Mc1_2*x21 + ctrl_q_R1_3*x22 + ctrl_q_csum1 - x19;
   const double x24 = ctrl_q_Gsum1 + x23;
   const double x25 = fmin(fmax(x24, pc[52]), pc[6]);
   const double x26 = -x25;
   const double x54 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x53 + pc[53]*q1dot - x26 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x41)
   ));
   const double friction_fc2 = pc[11];
   const double x51 = pc[10] - x42*x50 - x44*x49;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x27 = pc[9]*(Mc1_2*q1dot + ctrl_q_R2_2*q2dot + x12*q3dot - state[7]);
   const double cc_2 = -ctrl_q_csum2;
   const double x28 = Mc1_2*x20 + ctrl_q_R2_2*x21 + x12*x22 + cc_2 - x27;
   const double x29 = Gc_2 + x28;
   const double x30 = fmin(fmax(x29, pc[54]), pc[12]);
   const double x31 = -x30;
   const double x52 = -G_2 - c_2 + dist_on*x51 + pc[55]*q2dot - x31 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x41)
   ));
   const double friction_fc3 = pc[17];
   const double x46 = pc[16] + x42*x43 - x44*x45;
   const double Mc3_3 = pc[50];
   const double x32 = pc[15]*(ctrl_q_R1_3*q1dot + x12*q2dot + Mc3_3*q3dot - state[8]);
   const double x36 = ctrl_q_R1_3*x20 + x12*x21 + Mc3_3*x22 + ctrl_q_csum3 - x32;
   const double x37 = ctrl_q_Gsum3 + x36;
   const double x38 = fmin(fmax(x37, pc[56]), pc[18]);
   const double x39 = -x38;
   const double x47 = -plant_q_Gsum3 - plant_q_csum3 + dist_on*x46 + pc[57]*q3dot - x39 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x41)
   ));
   const double M_x0_1 = M_idet*(x40*x47 + x48*x52 + x54*(plant_q_R2_2*M3_3 - x16));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x55 = -plant_q_R1_1*x7 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x47*x55 + x48*x54 + x52*(plant_q_R1_1*M3_3 - x18));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x40*x54 + x47*(plant_q_R1_1*plant_q_R2_2 - x17) + x52*x55);
   dx[5] = M_x0_3;
   const double ctrl_q_tsum3 = -ctrl_q_w3*(-ctrl_q_A1_3*q1dot - ctrl_q_A2_3*x1);
   const double ctrl_q_tsum2 = ctrl_q_tsum3 - x1*(-ctrl_q_A1_2*q1dot + ctrl_q_A2_3*ctrl_q_w3);
   const double ctrl_q_tsum1 = ctrl_q_tsum2 - q1dot*(ctrl_q_A1_2*x1 + ctrl_q_A1_3*ctrl_q_w3);
   const double excess1 = x24 + x26;
   dx[6] = ctrl_q_tsum1 - excess1 + x19 + x23;
   const double excess2 = x29 + x31;
   dx[7] = -ctrl_q_tsum2 - excess2 + x27 + x28;
   const double excess3 = x37 + x39;
   dx[8] = ctrl_q_tsum3 - excess3 + x32 + x36;
   if (out) {
      out[0] = x25;
      out[1] = x30;
      out[2] = x38;
      out[3] = dist_on*x53;
      out[4] = dist_on*x51;
      out[5] = dist_on*x46;
      const double x13 = x12*x12;
      const double x34 = Mc1_2*x12 - ctrl_q_R1_3*ctrl_q_R2_2;
      const double par23 = pc[51];
      const double x33 = Mc1_2*par23 + ctrl_q_R1_3*x12;
      const double x14 = Mc1_2*Mc1_2;
      const double x15 = ctrl_q_R1_3*ctrl_q_R1_3;
      const double Mc_det = ctrl_q_R1_1*ctrl_q_R2_2*Mc3_3 - ctrl_q_R1_1*x13 + 2*Mc1_2*ctrl_q_R1_3*x12 - ctrl_q_R2_2*x15 + par23*x14;
      const double Mc_idet = 1.0/Mc_det;
      const double Mc_x0_1 = Mc_idet*(x19*(ctrl_q_R2_2*Mc3_3 - x13) + x27*x33 + x32*x34);
      out[6] = Mc_x0_1;
      const double x35 = -ctrl_q_R1_1*x12 + Mc1_2*ctrl_q_R1_3;
      const double Mc_x0_2 = Mc_idet*(x19*x33 + x27*(ctrl_q_R1_1*Mc3_3 - x15) + x32*x35);
      out[7] = Mc_x0_2;
      const double Mc_x0_3 = Mc_idet*(x19*x34 + x27*x35 + x32*(ctrl_q_R1_1*ctrl_q_R2_2 - x14));
      out[8] = Mc_x0_3;
      out[9] = x19;
      out[10] = x27;
      out[11] = x32;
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
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M3_3 = pc[42], par1 = pc[25], sin_q3 = trig[4];
   const double plant_q_R2_3 = par1*sin_q3 + pc[26];
   const double plant_q_R2_2 = pc[27] + 2*plant_q_R2_3;
   const double x4 = -plant_q_R2_3;
   const double x14 = x4*x4;
   const double cos_q2 = trig[3], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[23];
   const double x0 = pc[22];
   const double plant_q_R1_2 = cos_q2*x0 + plant_q_R1_3 + plant_q_R2_2 + x4;
   const double M1_2 = -plant_q_R1_2;
   const double x26 = M1_2*x4 - plant_q_R1_3*plant_q_R2_2;
   const double par16 = pc[43];
   const double x49 = M1_2*par16 + plant_q_R1_3*x4;
   const double plant_q_R1_1 = pc[28] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x15 = M1_2*M1_2;
   const double x16 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x14 + 2*M1_2*plant_q_R1_3*x4 - plant_q_R2_2*x16 + par16*x15;
   const double M_idet = 1.0/M_det;
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[52] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[53] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[54] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[55] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[56] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[57] * state[5];
   const double x27 = pc[9]*q1_del2 + pc[15]*q2_del2 + pc[21]*q3_del2;
   const double x29 = pc[8]*q1_del1 + pc[14]*q2_del1 + pc[20]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x30 = plant_d3*sin_q1_m_q2_p_q3;
   const double x50 = cos_q1_m_q2*plant_l2 - x30;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x28 = cos_q1_m_q2_p_q3*plant_d3;
   const double x51 = plant_l2*sin_q1_m_q2 + x28;
   const double x56 = dist_on*(pc[7] + x27*(plant_l1*sin_q1 + x51) + x29*(cos_q1*plant_l1 + x50));
   const double plant_q_A1_2 = sin_q2*x0;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[24];
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = state[5];
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par1;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[29];
   const double plant_q_Gsum2 = pc[30]*sin_q1_m_q2 + plant_q_Gsum3;
   const double plant_q_Gsum1 = pc[31]*sin_q1 + plant_q_Gsum2;
   const double sin_qhat1 = trig[6], cos_qhat1 = trig[7], cos_qhat2 = trig[9], sin_qhat2 = trig[8];
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat3 = trig[11], sin_qhat3 = trig[10];
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const double ctrl_qhat_Gsum3 = cos_qhat1_m_qhat2_p_qhat3*pc[39];
   const double ctrl_qhat_Gsum2 = ctrl_qhat_Gsum3 + pc[40]*sin_qhat1_m_qhat2;
   const double ctrl_qhat_Gsum1 = ctrl_qhat_Gsum2 + pc[41]*sin_qhat1;
   const double q1d_ddot = ref[6], q1d_dot = ref[3], what1 = state[7];
   const double x32 = -what1;
   const double x33 = pc[5]*(-q1d_dot - x32);
   const double q1d = ref[0];
   const double x34 = -state[6];
   const double x35 = pc[4]*(-q1d - x34);
   const double x36 = q1d_ddot - x33 - x35;
   const double q2d_ddot = ref[7], q2d_dot = ref[4], what2 = state[9];
   const double x5 = -what2;
   const double x37 = pc[11]*(-q2d_dot - x5);
   const double q2d = ref[1];
   const double x38 = -state[8];
   const double x39 = pc[10]*(-q2d - x38);
   const double x40 = q2d_ddot - x37 - x39;
   const double q3d_ddot = ref[8], q3d_dot = ref[5], what3 = state[11];
   const double x41 = -what3;
   const double x42 = pc[17]*(-q3d_dot - x41);
   const double q3d = ref[2];
   const double x43 = -state[10];
   const double x44 = pc[16]*(-q3d - x43);
   const double x45 = q3d_ddot - x42 - x44;
   const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const double par9 = pc[35];
   const double ctrl_qhat_R2_3 = pc[36] + par9*sin_qhat3;
   const double ctrl_qhat_R1_3 = ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*pc[33];
   const double ctrl_qhat_R2_2 = 2*ctrl_qhat_R2_3 + pc[37];
   const double x6 = pc[32];
   const double x10 = -ctrl_qhat_R2_3;
   const double ctrl_qhat_R1_2 = cos_qhat2*x6 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + x10;
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + pc[38];
   const double ctrl_qhat_A1_2 = sin_qhat2*x6;
   const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double ctrl_qhat_A1_3 = cos_qhat2_m_qhat3*pc[34];
   const double ctrl_qhat_w2 = what1 + x5;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
   const double ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
   const double ctrl_qhat_A2_3 = cos_qhat3*par9;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   const double x17 = pc[6]*(ctrl_qhat_R1_1*what1 + Mc1_2*what2 + ctrl_qhat_R1_3*what3 - state[12]);
   const double x57 = ctrl_qhat_R1_1*x36 + Mc1_2*x40 + ctrl_qhat_R1_3*x45 + ctrl_qhat_csum1 - x17;
   const double x58 = ctrl_qhat_Gsum1 + x57;
   const double x59 = -plant_q_Gsum1 - plant_q_csum1 + x56 + x58;
   const double x52 = dist_on*(pc[13] - x27*x51 - x29*x50);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   const double x18 = pc[12]*(Mc1_2*what1 + ctrl_qhat_R2_2*what2 + x10*what3 - state[13]);
   const double cc_2 = -ctrl_qhat_csum2;
   const double x53 = Mc1_2*x36 + ctrl_qhat_R2_2*x40 + x10*x45 + cc_2 - x18;
   const double x54 = Gc_2 + x53;
   const double x55 = -G_2 - c_2 + x52 + x54;
   const double x31 = dist_on*(pc[19] + x27*x28 - x29*x30);
   const double Mc3_3 = pc[44];
   const double x19 = pc[18]*(ctrl_qhat_R1_3*what1 + x10*what2 + Mc3_3*what3 - state[14]);
   const double x46 = ctrl_qhat_R1_3*x36 + x10*x40 + Mc3_3*x45 + ctrl_qhat_csum3 - x19;
   const double x47 = ctrl_qhat_Gsum3 + x46;
   const double x48 = -plant_q_Gsum3 - plant_q_csum3 + x31 + x47;
   const double M_x0_1 = M_idet*(x26*x48 + x49*x55 + x59*(plant_q_R2_2*M3_3 - x14));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x60 = -plant_q_R1_1*x4 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x48*x60 + x49*x59 + x55*(plant_q_R1_1*M3_3 - x16));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x26*x59 + x48*(plant_q_R1_1*plant_q_R2_2 - x15) + x55*x60);
   dx[5] = M_x0_3;
   const double x61 = -state[0] - x34;
   dx[6] = pc[46]*x61 - x32;
   const double hgo_uses_tauhat = pc[3], par17 = pc[45];
   const double x12 = Mc1_2*Mc1_2;
   const double x13 = ctrl_qhat_R1_3*ctrl_qhat_R1_3;
   const double x11 = x10*x10;
   const double Mc_det = ctrl_qhat_R1_1*ctrl_qhat_R2_2*Mc3_3 - ctrl_qhat_R1_1*x11 + 2*Mc1_2*ctrl_qhat_R1_3*x10 - ctrl_qhat_R2_2*x13 + par17*x12;
   const double Mc_idet = 1.0/Mc_det;
   const double x21 = Mc1_2*x10 - ctrl_qhat_R1_3*ctrl_qhat_R2_2;
   const double x20 = Mc1_2*par17 + ctrl_qhat_R1_3*x10;
   const double x22 = x17*(ctrl_qhat_R2_2*Mc3_3 - x11) + x18*x20 + x19*x21;
   const double Mc_x0_1 = Mc_idet*x22;
   const double Mc_x1_1 = -Mc_idet*x22;
   dx[7] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + pc[47]*x61 + q1d_ddot - x33 - x35;
   const double x62 = -state[2] - x38;
   dx[8] = pc[48]*x62 - x5;
   const double x23 = -ctrl_qhat_R1_1*x10 + Mc1_2*ctrl_qhat_R1_3;
   const double x24 = x17*x20 + x18*(ctrl_qhat_R1_1*Mc3_3 - x13) + x19*x23;
   const double Mc_x0_2 = Mc_idet*x24;
   const double Mc_x1_2 = -Mc_idet*x24;
   dx[9] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + pc[49]*x62 + q2d_ddot - x37 - x39;
   const double x63 = -state[4] - x43;
   dx[10] = pc[50]*x63 - x41;
   const double x25 = x17*x21 + x18*x23 + x19*(ctrl_qhat_R1_1*ctrl_qhat_R2_2 - x12);
   const double Mc_x0_3 = Mc_idet*x25;
   const double Mc_x1_3 = -Mc_idet*x25;
   dx[11] = Mc_x0_3*hgo_uses_tauhat + Mc_x1_3 + pc[51]*x63 + q3d_ddot - x42 - x44;
   const double ctrl_qhat_tsum3 = -ctrl_qhat_w3*(-ctrl_qhat_A1_3*what1 - ctrl_qhat_A2_3*ctrl_qhat_w2);
   const double ctrl_qhat_tsum2 = ctrl_qhat_tsum3 - ctrl_qhat_w2*(-ctrl_qhat_A1_2*what1 + ctrl_qhat_A2_3*ctrl_qhat_w3);
   const double ctrl_qhat_tsum1 = ctrl_qhat_tsum2 - what1*(ctrl_qhat_A1_2*ctrl_qhat_w2 + ctrl_qhat_A1_3*ctrl_qhat_w3);
   dx[12] = ctrl_qhat_tsum1 + x17 + x57;
   dx[13] = -ctrl_qhat_tsum2 + x18 + x53;
   dx[14] = ctrl_qhat_tsum3 + x19 + x46;
   if (out) {
      out[0] = x58;
      out[1] = x54;
      out[2] = x47;
      out[3] = x56;
      out[4] = x52;
      out[5] = x31;
      out[6] = Mc_x0_1;
      out[7] = Mc_x0_2;
      out[8] = Mc_x0_3;
      out[9] = x17;
      out[10] = x18;
      out[11] = x19;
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
   const double *pc = (const double *)params;
   const double q1dot = state[1];
   dx[0] = q1dot;
   const double M3_3 = pc[49], par1 = pc[32], sin_q3 = trig[4];
   const double plant_q_R2_3 = par1*sin_q3 + pc[33];
   const double plant_q_R2_2 = pc[34] + 2*plant_q_R2_3;
   const double x4 = -plant_q_R2_3;
   const double x14 = x4*x4;
   const double cos_q2 = trig[3], cos_q3 = trig[5], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double plant_q_R1_3 = plant_q_R2_3 + sin_q2_m_q3*pc[30];
   const double x0 = pc[29];
   const double plant_q_R1_2 = cos_q2*x0 + plant_q_R1_3 + plant_q_R2_2 + x4;
   const double M1_2 = -plant_q_R1_2;
   const double x52 = M1_2*x4 - plant_q_R1_3*plant_q_R2_2;
   const double par16 = pc[50];
   const double x60 = M1_2*par16 + plant_q_R1_3*x4;
   const double plant_q_R1_1 = pc[35] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x15 = M1_2*M1_2;
   const double x16 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x14 + 2*M1_2*plant_q_R1_3*x4 - plant_q_R2_2*x16 + par16*x15;
   const double M_idet = 1.0/M_det;
   const double friction_fc1 = pc[8], x53 = pc[28], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[65] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[66] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[67] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[68] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[69] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[70] * state[5];
   const double x54 = pc[11]*q1_del2 + pc[19]*q2_del2 + pc[27]*q3_del2;
   const double x56 = pc[10]*q1_del1 + pc[18]*q2_del1 + pc[26]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x57 = plant_d3*sin_q1_m_q2_p_q3;
   const double x61 = cos_q1_m_q2*plant_l2 - x57;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x55 = cos_q1_m_q2_p_q3*plant_d3;
   const double x62 = plant_l2*sin_q1_m_q2 + x55;
   const double x65 = pc[7] + x54*(plant_l1*sin_q1 + x62) + x56*(cos_q1*plant_l1 + x61);
   const double plant_q_A1_2 = sin_q2*x0;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[31];
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = state[5];
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par1;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_q_Gsum3 = cos_q1_m_q2_p_q3*pc[36];
   const double plant_q_Gsum2 = pc[37]*sin_q1_m_q2 + plant_q_Gsum3;
   const double plant_q_Gsum1 = pc[38]*sin_q1 + plant_q_Gsum2;
   const double sin_qhat1 = trig[6], cos_qhat1 = trig[7], cos_qhat2 = trig[9], sin_qhat2 = trig[8];
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat3 = trig[11], sin_qhat3 = trig[10];
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const double ctrl_qhat_Gsum3 = cos_qhat1_m_qhat2_p_qhat3*pc[46];
   const double ctrl_qhat_Gsum2 = ctrl_qhat_Gsum3 + pc[47]*sin_qhat1_m_qhat2;
   const double ctrl_qhat_Gsum1 = ctrl_qhat_Gsum2 + pc[48]*sin_qhat1;
   const double q1d_ddot = ref[6], q1d_dot = ref[3], what1 = state[7];
   const double x18 = -what1;
   const double x19 = pc[5]*(-q1d_dot - x18);
   const double q1d = ref[0];
   const double x20 = -state[6];
   const double x21 = pc[4]*(-q1d - x20);
   const double x22 = q1d_ddot - x19 - x21;
   const double q2d_ddot = ref[7], q2d_dot = ref[4], what2 = state[9];
   const double x5 = -what2;
   const double x23 = pc[13]*(-q2d_dot - x5);
   const double q2d = ref[1];
   const double x24 = -state[8];
   const double x25 = pc[12]*(-q2d - x24);
   const double x26 = q2d_ddot - x23 - x25;
   const double q3d_ddot = ref[8], q3d_dot = ref[5], what3 = state[11];
   const double x27 = -what3;
   const double x28 = pc[21]*(-q3d_dot - x27);
   const double q3d = ref[2];
   const double x29 = -state[10];
   const double x30 = pc[20]*(-q3d - x29);
   const double x31 = q3d_ddot - x28 - x30;
   const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const double par9 = pc[42];
   const double ctrl_qhat_R2_3 = pc[43] + par9*sin_qhat3;
   const double ctrl_qhat_R1_3 = ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*pc[40];
   const double ctrl_qhat_R2_2 = 2*ctrl_qhat_R2_3 + pc[44];
   const double x6 = pc[39];
   const double x10 = -ctrl_qhat_R2_3;
   const double ctrl_qhat_R1_2 = cos_qhat2*x6 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + x10;
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + pc[45];
   const double ctrl_qhat_A1_2 = sin_qhat2*x6;
   const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double ctrl_qhat_A1_3 = cos_qhat2_m_qhat3*pc[41];
   const double ctrl_qhat_w2 = what1 + x5;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
   const double ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
   const double ctrl_qhat_A2_3 = cos_qhat3*par9;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   const double x17 = pc[6]*(ctrl_qhat_R1_1*what1 + Mc1_2*what2 + ctrl_qhat_R1_3*what3 - state[12]);
   const double x32 = ctrl_qhat_R1_1*x22 + Mc1_2*x26 + ctrl_qhat_R1_3*x31 + ctrl_qhat_csum1 - x17;
   const double x33 = ctrl_qhat_Gsum1 + x32;
   const double x34 = fmin(fmax(x33, pc[53]), pc[9]);
   const double x35 = -x34;
   const double x66 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x65 + pc[54]*q1dot - x35 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x53)
   ));
   const double friction_fc2 = pc[16];
   const double x63 = pc[15] - x54*x62 - x56*x61;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   const double x36 = pc[14]*(Mc1_2*what1 + ctrl_qhat_R2_2*what2 + x10*what3 - state[13]);
   const double cc_2 = -ctrl_qhat_csum2;
   const double x37 = Mc1_2*x22 + ctrl_qhat_R2_2*x26 + x10*x31 + cc_2 - x36;
   const double x38 = Gc_2 + x37;
   const double x39 = fmin(fmax(x38, pc[55]), pc[17]);
   const double x40 = -x39;
   const double x64 = -G_2 - c_2 + dist_on*x63 + pc[56]*q2dot - x40 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x53)
   ));
   const double friction_fc3 = pc[24];
   const double x58 = pc[23] + x54*x55 - x56*x57;
   const double Mc3_3 = pc[51];
   const double x41 = pc[22]*(ctrl_qhat_R1_3*what1 + x10*what2 + Mc3_3*what3 - state[14]);
   const double x48 = ctrl_qhat_R1_3*x22 + x10*x26 + Mc3_3*x31 + ctrl_qhat_csum3 - x41;
   const double x49 = ctrl_qhat_Gsum3 + x48;
   const double x50 = fmin(fmax(x49, pc[57]), pc[25]);
   const double x51 = -x50;
   const double x59 = -plant_q_Gsum3 - plant_q_csum3 + dist_on*x58 + pc[58]*q3dot - x51 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x53)
   ));
   const double M_x0_1 = M_idet*(x52*x59 + x60*x64 + x66*(plant_q_R2_2*M3_3 - x14));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x67 = -plant_q_R1_1*x4 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x59*x67 + x60*x66 + x64*(plant_q_R1_1*M3_3 - x16));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x52*x66 + x59*(plant_q_R1_1*plant_q_R2_2 - x15) + x64*x67);
   dx[5] = M_x0_3;
   const double x71 = -state[0] - x20;
   dx[6] = pc[59]*x71 - x18;
   const double hgo_uses_tauhat = pc[3];
   const double x43 = Mc1_2*x10 - ctrl_qhat_R1_3*ctrl_qhat_R2_2;
   const double par17 = pc[52];
   const double x42 = Mc1_2*par17 + ctrl_qhat_R1_3*x10;
   const double x11 = x10*x10;
   const double x44 = ctrl_qhat_R2_2*Mc3_3 - x11;
   const double x12 = Mc1_2*Mc1_2;
   const double x13 = ctrl_qhat_R1_3*ctrl_qhat_R1_3;
   const double Mc_det = ctrl_qhat_R1_1*ctrl_qhat_R2_2*Mc3_3 - ctrl_qhat_R1_1*x11 + 2*Mc1_2*ctrl_qhat_R1_3*x10 - ctrl_qhat_R2_2*x13 + par17*x12;
   const double Mc_idet = 1.0/Mc_det;
   const double Mc_x0_1 = Mc_idet*(x17*x44 + x36*x42 + x41*x43);
   const double excess1 = x33 + x35;
   const double x70 = -excess1 - x17;
   const double excess2 = x38 + x40;
   const double x68 = -excess2 - x36;
   const double excess3 = x49 + x51;
   const double x69 = -excess3 - x41;
   const double Mc_x1_1 = Mc_idet*(x42*x68 + x43*x69 + x44*x70);
   dx[7] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + pc[60]*x71 + q1d_ddot - x19 - x21;
   const double x72 = -state[2] - x24;
   dx[8] = pc[61]*x72 - x5;
   const double x45 = -ctrl_qhat_R1_1*x10 + Mc1_2*ctrl_qhat_R1_3;
   const double x46 = ctrl_qhat_R1_1*Mc3_3 - x13;
   const double Mc_x0_2 = Mc_idet*(x17*x42 + x36*x46 + x41*x45);
   const double Mc_x1_2 = Mc_idet*(x42*x70 + x45*x69 + x46*x68);
   dx[9] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + pc[62]*x72 + q2d_ddot - x23 - x25;
   const double x73 = -state[4] - x29;
   dx[10] = pc[63]*x73 - x27;
   const double x47 = ctrl_qhat_R1_1*ctrl_qhat_R2_2 - x12;
   const double Mc_x0_3 = Mc_idet*(x17*x43 + x36*x45 + x41*x47);
   const double Mc_x1_3 = Mc_idet*(x43*x70 + x45*x68 + x47*x69);
   dx[11] = Mc_x0_3*hgo_uses_tauhat + Mc_x1_3 + pc[64]*x73 + q3d_ddot - x28 - x30;
   const double ctrl_qhat_tsum3 = -ctrl_qhat_w3*(-ctrl_qhat_A1_3*what1 - ctrl_qhat_A2_3*ctrl_qhat_w2);
   const double ctrl_qhat_tsum2 = ctrl_qhat_tsum3 - ctrl_qhat_w2*(-ctrl_qhat_A1_2*what1 + ctrl_qhat_A2_3*ctrl_qhat_w3);
   const double ctrl_qhat_tsum1 = ctrl_qhat_tsum2 - what1*(ctrl_qhat_A1_2*ctrl_qhat_w2 + ctrl_qhat_A1_3*ctrl_qhat_w3);
   dx[12] = ctrl_qhat_tsum1 - excess1 + x17 + x32;
   dx[13] = -ctrl_qhat_tsum2 - excess2 + x36 + x37;
   dx[14] = ctrl_qhat_tsum3 - excess3 + x41 + x48;
   if (out) {
      out[0] = x34;
      out[1] = x39;
      out[2] = x50;
      out[3] = dist_on*x65;
      out[4] = dist_on*x63;
      out[5] = dist_on*x58;
      out[6] = Mc_x0_1;
      out[7] = Mc_x0_2;
      out[8] = Mc_x0_3;
      out[9] = x17;
      out[10] = x36;
      out[11] = x41;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}
