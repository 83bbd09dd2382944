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
   const double plant_d1 = p->plant.d[0], plant_d_perp1 = p->plant.d_perp[0], plant_l1 = p->plant.l[0];
   const double plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_q_mu1 = plant_m2 + plant_m3;
   const double plant_d2 = p->plant.d[1], plant_d3 = p->plant.d[2], plant_d_perp2 = p->plant.d_perp[1];
   const double plant_d_perp3 = p->plant.d_perp[2], plant_l2 = p->plant.l[1];
   const double plant_q_R3_3 = p->plant.I[2] + plant_m3*(plant_d3*plant_d3 + plant_d_perp3*plant_d_perp3);
   const double x0 = -plant_q_R3_3;
   const double q3 = in[2];
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double plant_q_s3 = plant_d3*plant_m3;
   const double plant_q_h3 = plant_d_perp3*plant_m3;
   const double plant_q_R2_3 = -cos_q3*plant_l2*plant_q_h3 - plant_l2*plant_q_s3*sin_q3 - x0;
   const double plant_q_R2_2 = p->plant.I[1] + plant_m2*(plant_d2*plant_d2 + plant_d_perp2*plant_d_perp2) + plant_m3*(plant_l2*plant_l2) + 2*plant_q_R2_3 + x0;
   const double q2 = in[1];
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double plant_q_s2 = plant_d2*plant_m2 + plant_l2*plant_m3;
   const double plant_q_h2 = plant_d_perp2*plant_m2;
   const double x1 = -plant_q_R2_3;
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = -cos_q2_m_q3*plant_l1*plant_q_h3 + plant_l1*plant_q_s3*sin_q2_m_q3 + plant_q_R2_3;
   const double plant_q_R1_2 = cos_q2*plant_l1*plant_q_s2 + plant_l1*plant_q_h2*sin_q2 + plant_q_R1_3 + plant_q_R2_2 + x1;
   const double plant_q_R1_1 = p->plant.I[0] + p->plant.m[0]*(plant_d1*plant_d1 + plant_d_perp1*plant_d_perp1) + 2*plant_q_R1_2 - plant_q_R2_2 + plant_q_mu1*(plant_l1*plant_l1);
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
   const double cos_q2 = cos(q2);
   const double plant_l2 = p->plant.l[1], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_q_s2 = p->plant.d[1]*plant_m2 + plant_l2*plant_m3;
   const double plant_q_h2 = p->plant.d_perp[1]*plant_m2;
   const double plant_q_A1_2 = -cos_q2*plant_l1*plant_q_h2 + plant_l1*plant_q_s2*sin_q2;
   const double q3 = in[4];
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_s3 = p->plant.d[2]*plant_m3;
   const double plant_q_h3 = p->plant.d_perp[2]*plant_m3;
   const double plant_q_A1_3 = -cos_q2_m_q3*plant_l1*plant_q_s3 - plant_l1*plant_q_h3*sin_q2_m_q3;
   const double qdot1 = in[1];
   const double plant_q_w2 = qdot1 - in[3];
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_w3 = plant_q_w2 + in[5];
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = -cos_q3*plant_l2*plant_q_s3 + plant_l2*plant_q_h3*sin_q3;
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
   const double cos_q1 = cos(q1);
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1], plant_m3 = p->plant.m[2];
   const double plant_q_mu1 = plant_m2 + plant_m3;
   const double plant_q_s1 = p->plant.d[0]*plant_m1 + p->plant.l[0]*plant_q_mu1;
   const double plant_q_h1 = p->plant.d_perp[0]*plant_m1;
   const double q2 = in[1];
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double cos_q1_m_q2 = cos(q1 - q2);
   const double plant_q_s2 = p->plant.d[1]*plant_m2 + p->plant.l[1]*plant_m3;
   const double plant_q_h2 = p->plant.d_perp[1]*plant_m2;
   const double q3 = in[2];
   const double sin_q1_m_q2_p_q3 = sin(q1 - q2 + q3);
   const double cos_q1_m_q2_p_q3 = cos(q1 - q2 + q3);
   const double plant_q_s3 = p->plant.d[2]*plant_m3;
   const double plant_q_h3 = p->plant.d_perp[2]*plant_m3;
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*plant_q_s3 - plant_q_h3*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*plant_q_h2 + plant_q_s2*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*plant_q_h1 + plant_q_s1*sin_q1) + plant_q_Gsum2;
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
   const double x0 = cos_q1_m_q2*plant_l2;
   const double plant_d_perp3 = p->plant.d_perp[2], q3 = in[2];
   const double cos_q1_m_q2_p_q3 = cos(q1 - q2 + q3);
   const double x1 = cos_q1_m_q2_p_q3*plant_d_perp3;
   const double plant_d3 = p->plant.d[2];
   const double sin_q1_m_q2_p_q3 = sin(q1 - q2 + q3);
   const double x2 = plant_d3*sin_q1_m_q2_p_q3;
   out[0] = cos_q1*plant_l1 + x0 - x1 - x2;
   const double x3 = x1 + x2;
   out[1] = -x0 + x3;
   out[2] = -x3;
   const double sin_q1 = sin(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double x4 = cos_q1_m_q2_p_q3*plant_d3 - plant_d_perp3*sin_q1_m_q2_p_q3;
   const double x5 = plant_l2*sin_q1_m_q2 + x4;
   out[3] = plant_l1*sin_q1 + x5;
   out[4] = -x5;
   out[5] = x4;
}

/* interaction point (x, y), the hip at (0, sum l) (eq. 5, erratum 3)
 *   in[3]: q1, q2, q3
 *   out[2]: x, y
 */
void exo3_lagrangian_foot(const double * in, const void * params, double * out)
{
   const exo3_params *p = (const exo3_params *)params;
   const double plant_d3 = p->plant.d[2], plant_d_perp3 = p->plant.d_perp[2], plant_l1 = p->plant.l[0];
   const double plant_l2 = p->plant.l[1], q1 = in[0];
   const double sin_q1 = sin(q1);
   const double q2 = in[1];
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double q3 = in[2];
   const double sin_q1_m_q2_p_q3 = sin(q1 - q2 + q3);
   const double cos_q1_m_q2_p_q3 = cos(q1 - q2 + q3);
   out[0] = cos_q1_m_q2_p_q3*plant_d3 - plant_d_perp3*sin_q1_m_q2_p_q3 + plant_l1*sin_q1 + plant_l2*sin_q1_m_q2;
   const double cos_q1 = cos(q1);
   const double cos_q1_m_q2 = cos(q1 - q2);
   out[1] = -cos_q1*plant_l1 - cos_q1_m_q2*plant_l2 + cos_q1_m_q2_p_q3*plant_d_perp3 + plant_d3*sin_q1_m_q2_p_q3 + plant_l1 + plant_l2 + p->plant.l[2];
}

/* forward dynamics qddot = M^-1 (tau - c - G), no interaction (eq. 1, 4)
 *   in[9]: q1, qdot1, q2, qdot2, q3, qdot3, tau1, tau2, tau3
 *   out[3]: q1ddot, q2ddot, q3ddot
 */
void exo3_lagrangian_qddot(const double * in, const void * params, double * out)
{
   const exo3_params *p = (const exo3_params *)params;
   const double plant_d3 = p->plant.d[2], plant_d_perp3 = p->plant.d_perp[2], plant_m3 = p->plant.m[2];
   const double plant_q_R3_3 = p->plant.I[2] + plant_m3*(plant_d3*plant_d3 + plant_d_perp3*plant_d_perp3);
   const double plant_d2 = p->plant.d[1], plant_d_perp2 = p->plant.d_perp[1], plant_l2 = p->plant.l[1];
   const double plant_m2 = p->plant.m[1];
   const double x4 = -plant_q_R3_3;
   const double q3 = in[4];
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double plant_q_s3 = plant_d3*plant_m3;
   const double x3 = plant_l2*plant_q_s3;
   const double plant_q_h3 = plant_d_perp3*plant_m3;
   const double plant_q_R2_3 = -cos_q3*plant_l2*plant_q_h3 - sin_q3*x3 - x4;
   const double plant_q_R2_2 = p->plant.I[1] + plant_m2*(plant_d2*plant_d2 + plant_d_perp2*plant_d_perp2) + plant_m3*(plant_l2*plant_l2) + 2*plant_q_R2_3 + x4;
   const double q2 = in[2];
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_l1 = p->plant.l[0];
   const double x1 = plant_l1*plant_q_s3;
   const double x2 = plant_l1*plant_q_h3;
   const double plant_q_A1_3 = -cos_q2_m_q3*x1 - sin_q2_m_q3*x2;
   const double plant_q_A2_3 = -cos_q3*x3 + plant_l2*plant_q_h3*sin_q3;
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
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*plant_q_s3 - plant_q_h3*sin_q1_m_q2_p_q3);
   const double x12 = -plant_q_Gsum3 - plant_q_csum3 + in[8];
   const double plant_q_s2 = plant_d2*plant_m2 + plant_l2*plant_m3;
   const double plant_q_h2 = plant_d_perp2*plant_m2;
   const double x0 = plant_l1*plant_q_h2;
   const double plant_q_A1_2 = -cos_q2*x0 + plant_l1*plant_q_s2*sin_q2;
   const double plant_q_w3 = plant_q_w2 + in[5];
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*plant_q_h2 + plant_q_s2*sin_q1_m_q2) + plant_q_Gsum3;
   const double x9 = plant_q_Gsum2 + plant_q_csum2 + in[7];
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_d1 = p->plant.d[0], plant_m1 = p->plant.m[0];
   const double plant_q_mu1 = plant_m2 + plant_m3;
   const double plant_q_s1 = plant_d1*plant_m1 + plant_l1*plant_q_mu1;
   const double plant_d_perp1 = p->plant.d_perp[0];
   const double plant_q_h1 = plant_d_perp1*plant_m1;
   const double plant_q_Gsum1 = plant_g*(cos_q1*plant_q_h1 + plant_q_s1*sin_q1) + plant_q_Gsum2;
   const double x13 = -plant_q_Gsum1 - plant_q_csum1 + in[6];
   const double x5 = -plant_q_R2_3;
   const double x6 = x5*x5;
   const double plant_q_R1_3 = -cos_q2_m_q3*x2 + plant_q_R2_3 + sin_q2_m_q3*x1;
   const double plant_q_R1_2 = cos_q2*plant_l1*plant_q_s2 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*x0 + x5;
   const double M1_2 = -plant_q_R1_2;
   const double x11 = M1_2*x5 - plant_q_R1_3*plant_q_R2_2;
   const double x10 = -M1_2*plant_q_R3_3 + plant_q_R1_3*x5;
   const double plant_q_R1_1 = p->plant.I[0] + plant_m1*(plant_d1*plant_d1 + plant_d_perp1*plant_d_perp1) + 2*plant_q_R1_2 - plant_q_R2_2 + plant_q_mu1*(plant_l1*plant_l1);
   const double x7 = M1_2*M1_2;
   const double x8 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*plant_q_R3_3 - plant_q_R1_1*x6 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x8 - plant_q_R3_3*x7;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x10*x9 + x11*x12 + x13*(plant_q_R2_2*plant_q_R3_3 - x6));
   out[0] = M_x0_1;
   const double x14 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x10*x13 + x12*x14 + x9*(plant_q_R1_1*plant_q_R3_3 - x8));
   out[1] = M_x0_2;
   const double M_x0_3 = M_idet*(x11*x13 + x12*(plant_q_R1_1*plant_q_R2_2 - x7) + x14*x9);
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
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double plant_d_perp3 = p->plant.d_perp[2], plant_g = p->plant.g, plant_m3 = p->plant.m[2];
   const double x41 = plant_g*plant_m3;
   const double x43 = plant_d_perp3*x41;
   const double x79 = cos_q1_m_q2_p_q3*x43;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double plant_d3 = p->plant.d[2];
   const double x42 = plant_d3*x41;
   const double x80 = sin_q1_m_q2_p_q3*x42;
   const double x81 = x79 + x80;
   const double plant_d_perp2 = p->plant.d_perp[1], plant_m2 = p->plant.m[1];
   const double x53 = plant_g*plant_m2;
   const double x54 = plant_d_perp2*x53;
   const double x82 = sin_q1_m_q2*x54;
   const double plant_d2 = p->plant.d[1];
   const double x55 = plant_d2*x53;
   const double x83 = cos_q1_m_q2*x55;
   const double plant_l2 = p->plant.l[1];
   const double x15 = plant_l2*plant_m3;
   const double x56 = plant_g*x15;
   const double x84 = cos_q1_m_q2*x56;
   const double x85 = x81 + x82 - x83 - x84;
   const double x86 = -x85;
   const double plant_d_perp1 = p->plant.d_perp[0], plant_m1 = p->plant.m[0], plant_l1 = p->plant.l[0];
   const double x1 = plant_l1*plant_m3;
   const double x5 = plant_l1*plant_m2;
   const double plant_d1 = p->plant.d[0];
   const double x64 = plant_g*plant_m1;
   const double x65 = plant_d1*x64;
   const double x87 = cos_q1*plant_g;
   const double x88 = -x79 - x80;
   const double x89 = -x82 + x83 + x84 + x88;
   const double x90 = -cos_q1*x65 + plant_d_perp1*plant_g*plant_m1*sin_q1 - x1*x87 - x5*x87 - x89;
   const double x16 = plant_d_perp3*x15;
   const double x17 = cos_q3*x16;
   const double x18 = 2*x17;
   const double x19 = plant_d3*x15;
   const double x20 = sin_q3*x19;
   const double x21 = 2*x20;
   const double x22 = p->plant.I[2] + plant_m3*(plant_d3*plant_d3) + plant_m3*(plant_d_perp3*plant_d_perp3);
   const double x23 = p->plant.I[1] + plant_m2*(plant_d2*plant_d2) + plant_m2*(plant_d_perp2*plant_d_perp2) + plant_m3*(plant_l2*plant_l2) - x18 - x21 + x22;
   const double x6 = plant_d2*x5;
   const double x7 = cos_q2*x6;
   const double x8 = plant_l2*x1;
   const double x9 = cos_q2*x8;
   const double x13 = plant_d_perp2*x5;
   const double x14 = sin_q2*x13;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double x2 = cos_q2_m_q3*x1;
   const double x3 = plant_d_perp3*x2;
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double x10 = sin_q2_m_q3*x1;
   const double x11 = plant_d3*x10;
   const double x24 = x11 - x3;
   const double M1_2 = -x14 - x23 - x24 - x7 - x9;
   const double x25 = -x17 - x20 + x22;
   const double M1_3 = x24 + x25;
   const double M2_3 = -x25;
   const double x29 = M1_2*M2_3 - M1_3*x23;
   const double x47 = -M1_2*x22 + M1_3*M2_3;
   const double x26 = M2_3*M2_3;
   const double x63 = x23*x22 - x26;
   const double x0 = plant_l1*plant_l1;
   const double x4 = 2*x3;
   const double x12 = 2*x11;
   const double M1_1 = p->plant.I[0] + plant_m1*(plant_d1*plant_d1) + plant_m1*(plant_d_perp1*plant_d_perp1) + plant_m2*x0 + plant_m3*x0 + x12 + 2*x14 + x23 - x4 + 2*x7 + 2*x9;
   const double x27 = M1_2*M1_2;
   const double x28 = M1_3*M1_3;
   const double M_det = M1_1*x23*x22 - M1_1*x26 + 2*M1_2*M1_3*M2_3 - x23*x28 - x22*x27;
   const double M_idet = 1.0/M_det;
   const double M_x1_1 = M_idet*(x29*x81 + x47*x86 + x63*x90);
   out[6] = M_x1_1;
   const double qdot1 = in[1], qdot2 = in[3];
   const double x33 = sin_q3*x16;
   const double x34 = 2*x33;
   const double x35 = qdot2*x34;
   const double x31 = cos_q3*x19;
   const double x58 = 2*x31;
   const double x91 = -qdot1*x34 + qdot1*x58 - qdot2*x58 + x35;
   const double x39 = plant_d3*x2;
   const double x69 = 2*x39;
   const double x40 = plant_d_perp3*x10;
   const double x71 = 2*x40;
   const double x92 = qdot1*x69 + qdot1*x71;
   const double x93 = x91 + x92;
   const double x94 = -x93;
   const double qdot3 = in[5];
   const double x59 = qdot3*x58;
   const double x60 = qdot3*x34;
   const double x95 = -x59 + x60;
   const double x50 = cos_q2*x13;
   const double x67 = 2*x50;
   const double x51 = sin_q2*x6;
   const double x96 = 2*x51;
   const double x52 = sin_q2*x8;
   const double x97 = 2*x52;
   const double x98 = qdot1*x67 - qdot1*x96 - qdot1*x97 + x92;
   const double x99 = x95 + x98;
   const double friction_b1 = p->friction_b[0], friction_fc1 = p->friction_fc[0];
   const double x37 = 1.0/p->friction_eps;
   const double x68 = qdot2*x67;
   const double x70 = qdot2*x69;
   const double x72 = qdot2*x71;
   const double x73 = friction_fc1 == 0;
   const double x74 = tanh(qdot1*x37);
   const double x100 = qdot3*x69;
   const double x101 = qdot2*x96;
   const double x102 = qdot3*x71;
   const double x103 = qdot2*x97;
   const double x104 = -friction_b1 + x100 + x101 + x102 + x103 - x68 - x70 - x72 - x95 - ((x73) ? (
      0
   )
   : (
      friction_fc1*x37*(1 - (x74*x74))
   ));
   const double M_x2_1 = M_idet*(x104*x63 + x29*x94 + x47*x99);
   out[7] = M_x2_1;
   const double x105 = x39 + x40;
   const double x30 = qdot1*qdot1;
   const double x106 = x3*x30;
   const double x107 = x11*x30;
   const double x108 = x106 - x107 + x81;
   const double friction_b3 = p->friction_b[2], friction_fc3 = p->friction_fc[2];
   const double x32 = qdot2*qdot2;
   const double x36 = friction_fc3 == 0;
   const double x38 = tanh(qdot3*x37);
   const double x44 = cos_q1_m_q2_p_q3*x42 - sin_q1_m_q2_p_q3*x43;
   const double x45 = x30*x39 + x30*x40 + x44;
   const double x46 = 2*cos_q3*plant_d3*plant_l2*plant_m3*qdot1*qdot2 - friction_b3*qdot3 + plant_d_perp3*plant_l2*plant_m3*sin_q3*x30 + plant_d_perp3*plant_l2*plant_m3*sin_q3*x32 - qdot1*x35 + in[8] - x30*x31 - x31*x32 - x45 - ((x36) ? (
      0
   )
   : (
      friction_fc3*x38
   ));
   const double friction_b2 = p->friction_b[1], friction_fc2 = p->friction_fc[1];
   const double x48 = friction_fc2 == 0;
   const double x49 = tanh(qdot2*x37);
   const double x57 = qdot3*qdot3;
   const double x61 = cos_q1_m_q2*x54 - qdot1*x59 + qdot1*x60 + qdot2*x59 - qdot2*x60 + sin_q1_m_q2*x55 + sin_q1_m_q2*x56 - x31*x57 + x33*x57;
   const double x62 = -friction_b2*qdot2 + in[7] + x30*x50 - x30*x51 - x30*x52 + x45 + x61 - ((x48) ? (
      0
   )
   : (
      friction_fc2*x49
   ));
   const double x66 = plant_g*sin_q1;
   const double x75 = -cos_q1*plant_d_perp1*x64 + cos_q2*plant_d_perp2*plant_l1*plant_m2*x32 + 2*cos_q2_m_q3*plant_d3*plant_l1*plant_m3*qdot1*qdot3 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x32 + cos_q2_m_q3*plant_d3*plant_l1*plant_m3*x57 - friction_b1*qdot1 + 2*plant_d2*plant_l1*plant_m2*qdot1*qdot2*sin_q2 + 2*plant_d_perp3*plant_l1*plant_m3*qdot1*qdot3*sin_q2_m_q3 + plant_d_perp3*plant_l1*plant_m3*sin_q2_m_q3*x32 + plant_d_perp3*plant_l1*plant_m3*sin_q2_m_q3*x57 + 2*plant_l1*plant_l2*plant_m3*qdot1*qdot2*sin_q2 - qdot1*x68 - qdot1*x70 - qdot1*x72 - qdot3*x70 - qdot3*x72 - sin_q1*x65 + in[6] - x1*x66 - x32*x51 - x32*x52 - x44 - x5*x66 - x61 - ((x73) ? (
      0
   )
   : (
      friction_fc1*x74
   ));
   const double M_x0_1 = M_idet*(x29*x46 + x47*x62 + x63*x75);
   const double x109 = -M_x0_1*x105 - x108;
   const double x110 = plant_d2*plant_l1*plant_m2*sin_q2 + plant_l1*plant_l2*plant_m3*sin_q2 - x105 - x50;
   const double x111 = -M_x0_1*x110 + x106 - x107 - x14*x30 - x30*x7 - x30*x9 - x89;
   const double x112 = x69 + x71;
   const double x113 = x11*x32;
   const double x114 = x11*x57;
   const double x115 = x3*x32;
   const double x116 = x3*x57;
   const double x117 = qdot1*qdot3;
   const double x118 = x117*x4;
   const double x119 = qdot1*qdot2;
   const double x120 = x119*x12;
   const double x121 = qdot2*qdot3;
   const double x122 = x12*x121;
   const double x123 = qdot2*x4;
   const double x124 = qdot1*x123;
   const double x125 = qdot3*x123;
   const double x126 = x117*x12;
   const double x76 = -M1_1*M2_3 + M1_2*M1_3;
   const double x77 = M1_1*x22 - x28;
   const double M_x0_2 = M_idet*(x46*x76 + x47*x75 + x62*x77);
   const double x78 = M1_1*x23 - x27;
   const double M_x0_3 = M_idet*(x29*x75 + x46*x78 + x62*x76);
   const double x127 = -M_x0_1*(x112 + x67 - x96 - x97) - M_x0_2*x110 - M_x0_3*x105 + 2*cos_q2*plant_d2*plant_l1*plant_m2*qdot1*qdot2 + 2*cos_q2*plant_l1*plant_l2*plant_m3*qdot1*qdot2 + 2*plant_d_perp2*plant_l1*plant_m2*qdot1*qdot2*sin_q2 - x113 - x114 + x115 + x116 + x118 + x120 + x122 - x124 - x125 - x126 - x14*x32 - x32*x7 - x32*x9 - x85;
   const double M_x3_1 = M_idet*(x109*x29 + x111*x47 + x127*x63);
   out[8] = M_x3_1;
   const double x128 = -friction_b2 - x95 - ((x48) ? (
      0
   )
   : (
      friction_fc2*x37*(1 - (x49*x49))
   ));
   const double x129 = x59 - x60;
   const double x130 = x100 + x102 + x129 - x70 - x72;
   const double x131 = -x101 - x103 - x130 + x68 - x98;
   const double M_x4_1 = M_idet*(x128*x47 + x131*x63 + x29*x91);
   out[9] = M_x4_1;
   const double x132 = x31 - x33;
   const double x133 = -x105 - x132;
   const double x134 = -M_x0_1*x133 - M_x0_2*x132 + x108 - x119*x18 - x119*x21 + x17*x30 + x17*x32 + x20*x30 + x20*x32;
   const double x135 = -x34 + x58;
   const double x136 = x105 + x135;
   const double x137 = x17*x57;
   const double x138 = x20*x57;
   const double x139 = x117*x18;
   const double x140 = x117*x21;
   const double x141 = x121*x18;
   const double x142 = x121*x21;
   const double x143 = -M_x0_1*x136 + M_x0_2*x135 - M_x0_3*x132 - x108 + x137 + x138 + x139 + x140 - x141 - x142;
   const double x144 = -M_x0_1*(-x112 - x135) - M_x0_2*x136 - M_x0_3*x133 + x113 + x114 - x115 - x116 - x118 - x120 - x122 + x124 + x125 + x126 - x137 - x138 - x139 - x140 + x141 + x142 - x88;
   const double M_x5_1 = M_idet*(x134*x29 + x143*x47 + x144*x63);
   out[10] = M_x5_1;
   const double x145 = -friction_b3 - ((x36) ? (
      0
   )
   : (
      friction_fc3*x37*(1 - (x38*x38))
   ));
   const double x146 = -x129 - x91;
   const double x147 = x130 + x93;
   const double M_x6_1 = M_idet*(x145*x29 + x146*x47 + x147*x63);
   out[11] = M_x6_1;
   out[12] = 0;
   out[13] = 0;
   out[14] = 0;
   out[15] = 1;
   out[16] = 0;
   out[17] = 0;
   const double M_x1_2 = M_idet*(x47*x90 + x76*x81 + x77*x86);
   out[18] = M_x1_2;
   const double M_x2_2 = M_idet*(x104*x47 + x76*x94 + x77*x99);
   out[19] = M_x2_2;
   const double M_x3_2 = M_idet*(x109*x76 + x111*x77 + x127*x47);
   out[20] = M_x3_2;
   const double M_x4_2 = M_idet*(x128*x77 + x131*x47 + x76*x91);
   out[21] = M_x4_2;
   const double M_x5_2 = M_idet*(x134*x76 + x143*x77 + x144*x47);
   out[22] = M_x5_2;
   const double M_x6_2 = M_idet*(x145*x76 + x146*x77 + x147*x47);
   out[23] = M_x6_2;
   out[24] = 0;
   out[25] = 0;
   out[26] = 0;
   out[27] = 0;
   out[28] = 0;
   out[29] = 1;
   const double M_x1_3 = M_idet*(x29*x90 + x76*x86 + x78*x81);
   out[30] = M_x1_3;
   const double M_x2_3 = M_idet*(x104*x29 + x76*x99 + x78*x94);
   out[31] = M_x2_3;
   const double M_x3_3 = M_idet*(x109*x78 + x111*x76 + x127*x29);
   out[32] = M_x3_3;
   const double M_x4_3 = M_idet*(x128*x76 + x131*x29 + x78*x91);
   out[33] = M_x4_3;
   const double M_x5_3 = M_idet*(x134*x78 + x143*x76 + x144*x29);
   out[34] = M_x5_3;
   const double M_x6_3 = M_idet*(x145*x78 + x146*x76 + x147*x29);
   out[35] = M_x6_3;
   out[36] = 0;
   out[37] = 0;
   out[38] = 0;
   const double M_x7_1 = M_idet*x63;
   out[39] = M_x7_1;
   const double x148 = M_idet*x47;
   out[40] = x148;
   const double x149 = M_idet*x29;
   out[41] = x149;
   out[42] = 0;
   out[43] = 0;
   out[44] = 0;
   out[45] = x148;
   const double M_x8_2 = M_idet*x77;
   out[46] = M_x8_2;
   const double x150 = M_idet*x76;
   out[47] = x150;
   out[48] = 0;
   out[49] = 0;
   out[50] = 0;
   out[51] = x149;
   out[52] = x150;
   const double M_x9_3 = M_idet*x78;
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
   const double plant_d3 = p->plant.d[2], plant_d_perp3 = p->plant.d_perp[2], q3 = in[4];
   const double sin_q1_m_q2_p_q3 = sin(q1 - q2 + q3);
   const double cos_q1_m_q2_p_q3 = cos(q1 - q2 + q3);
   const double x0 = cos_q1_m_q2_p_q3*plant_d3 - plant_d_perp3*sin_q1_m_q2_p_q3;
   const double x1 = plant_l2*sin_q1_m_q2 + x0;
   const double x2 = plant_l1*sin_q1 + x1;
   const double k12 = p->k[0][1];
   const double x3 = k12*x2;
   const double cos_q1 = cos(q1);
   const double cos_q1_m_q2 = cos(q1 - q2);
   const double x4 = cos_q1_m_q2*plant_l2;
   const double x5 = cos_q1_m_q2_p_q3*plant_d_perp3;
   const double x6 = plant_d3*sin_q1_m_q2_p_q3;
   const double x7 = cos_q1*plant_l1 + x4 - x5 - x6;
   const double k11 = p->k[0][0];
   const double x8 = k11*x7;
   const double k22 = p->k[1][1], k32 = p->k[2][1], qdot1 = in[1], qdot2 = in[3], qdot3 = in[5], r12 = p->r[0][1];
   const double r22 = p->r[1][1], r32 = p->r[2][1];
   const double x9 = k12*(q1 - qdot1*r12) + k22*(q2 - qdot2*r22) + k32*(q3 - qdot3*r32);
   const double k21 = p->k[1][0], k31 = p->k[2][0], r11 = p->r[0][0], r21 = p->r[1][0], r31 = p->r[2][0];
   const double x10 = k11*(q1 - qdot1*r11) + k21*(q2 - qdot2*r21) + k31*(q3 - qdot3*r31);
   out[0] = -x10*x2 + x3 + x7*x9 + x8;
   out[1] = -r11*x8 - r12*x3;
   const double x11 = k21*x7;
   const double x12 = k22*x2;
   const double x13 = x5 + x6;
   const double x14 = x13 - x4;
   const double x15 = x1*x10 + x14*x9;
   out[2] = x11 + x12 + x15;
   out[3] = -r21*x11 - r22*x12;
   const double x16 = k31*x7;
   const double x17 = k32*x2;
   const double x18 = -x13;
   const double x19 = -x0*x10 + x18*x9;
   out[4] = x16 + x17 + x19;
   out[5] = -r31*x16 - r32*x17;
   const double x20 = k11*x14;
   const double x21 = -x1;
   const double x22 = k12*x21;
   out[6] = x15 + x20 + x22;
   out[7] = -r11*x20 - r12*x22;
   const double x23 = k21*x14;
   const double x24 = k22*x21;
   out[8] = x10*x21 - x14*x9 + x23 + x24;
   out[9] = -r21*x23 - r22*x24;
   const double x25 = k31*x14;
   const double x26 = k32*x21;
   const double x27 = x0*x10 + x13*x9;
   out[10] = x25 + x26 + x27;
   out[11] = -r31*x25 - r32*x26;
   const double x28 = k11*x18;
   const double x29 = k12*x0;
   out[12] = x19 + x28 + x29;
   out[13] = -r11*x28 - r12*x29;
   const double x30 = k21*x18;
   const double x31 = k22*x0;
   out[14] = x27 + x30 + x31;
   out[15] = -r21*x30 - r22*x31;
   const double x32 = k31*x18;
   const double x33 = k32*x0;
   out[16] = x19 + x32 + x33;
   out[17] = -r31*x32 - r32*x33;
}

/* d(M(q) y)/dq (n x n), then d(C(q, qdot)^T qdot - G(q))/dx (n x 2n), row-major: the momentum DO's terms (section 10.1)
 *   in[9]: q1, qdot1, q2, qdot2, q3, qdot3, y1, y2, y3
 *   out[27]: DMy11, DMy12, DMy13, DMy21, DMy22, DMy23, DMy31, DMy32, DMy33, Dp11, Dp12, Dp13, Dp14, Dp15, Dp16, Dp21, Dp22, Dp23, Dp24, Dp25, Dp26, Dp31, Dp32, Dp33, Dp34, Dp35, Dp36
 */
void exo3_lagrangian_momentum_jacobian(const double * in, const void * params, double * out)
{
   const exo3_params *p = (const exo3_params *)params;
   out[0] = 0;
   const double y1 = in[6], y2 = in[7], y3 = in[8], q2 = in[2], plant_d3 = p->plant.d[2];
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double q3 = in[4];
   const double sin_q3 = sin(q3);
   const double cos_q3 = cos(q3);
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_l1 = p->plant.l[0], plant_m3 = p->plant.m[2];
   const double x0 = plant_l1*plant_m3;
   const double x1 = cos_q2_m_q3*x0;
   const double x2 = plant_d3*x1;
   const double plant_d_perp3 = p->plant.d_perp[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double x3 = sin_q2_m_q3*x0;
   const double x4 = plant_d_perp3*x3;
   const double x5 = x2 + x4;
   const double plant_m2 = p->plant.m[1];
   const double x6 = p->plant.d_perp[1]*plant_m2;
   const double x7 = cos_q2*plant_l1;
   const double x8 = x6*x7;
   const double plant_d2 = p->plant.d[1], plant_l2 = p->plant.l[1];
   const double x9 = -plant_d2*plant_l1*plant_m2*sin_q2 - plant_l1*plant_l2*plant_m3*sin_q2 + x5 + x8;
   const double x10 = -x9;
   const double x11 = plant_l1*sin_q2;
   const double x12 = plant_d2*plant_m2;
   const double x13 = x11*x12;
   const double x14 = plant_l2*plant_m3;
   const double x15 = x11*x14;
   const double x16 = 2*x2 + 2*x4;
   out[1] = x10*y2 + x5*y3 + y1*(-2*x13 - 2*x15 + x16 + 2*x8);
   const double x17 = plant_d3*x14;
   const double x18 = cos_q3*x17;
   const double x19 = plant_d_perp3*x14;
   const double x20 = sin_q3*x19;
   const double x21 = 2*x18 - 2*x20;
   const double x22 = x21 + x5;
   const double x23 = x18 - x20;
   const double x24 = x23 + x5;
   const double x25 = -x24;
   out[2] = x22*y2 + x25*y3 + y1*(-x16 - x21);
   out[3] = 0;
   out[4] = x10*y1;
   out[5] = -x21*y2 + x22*y1 + x23*y3;
   out[6] = 0;
   out[7] = x5*y1;
   out[8] = x23*y2 + x25*y1;
   const double plant_g = p->plant.g, plant_m1 = p->plant.m[0], q1 = in[0];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double x26 = cos_q1*plant_g;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x27 = cos_q1_m_q2*plant_g;
   const double x28 = x12*x27;
   const double x29 = x14*x27;
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x30 = plant_g*sin_q1_m_q2*x6;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x31 = plant_g*plant_m3;
   const double x32 = cos_q1_m_q2_p_q3*plant_d_perp3*x31;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x33 = plant_d3*sin_q1_m_q2_p_q3*x31;
   const double x34 = -x32 - x33;
   const double x35 = x28 + x29 - x30 + x34;
   out[9] = -cos_q1*p->plant.d[0]*plant_g*plant_m1 + p->plant.d_perp[0]*plant_g*plant_m1*sin_q1 - plant_l1*plant_m2*x26 - x0*x26 - x35;
   const double qdot2 = in[3], qdot3 = in[5];
   const double x36 = qdot2*x8;
   const double x37 = qdot2*x2;
   const double x38 = qdot2*x4;
   const double x39 = qdot3*x2;
   const double x40 = qdot2*x13;
   const double x41 = qdot3*x4;
   const double x42 = qdot2*x15;
   const double x43 = qdot3*x20;
   const double x44 = qdot3*x18;
   const double x45 = x43 - x44;
   out[10] = qdot2*x10 + qdot3*x24 + x36 + x37 + x38 - x39 - x40 - x41 - x42 + x45;
   const double qdot1 = in[1];
   const double x46 = qdot2*x7;
   const double x47 = x12*x46;
   const double x48 = x14*x46;
   const double x49 = x11*x6;
   const double x50 = qdot2*x49;
   const double x51 = plant_d_perp3*x1;
   const double x52 = qdot3*x51;
   const double x53 = plant_d3*x3;
   const double x54 = qdot2*x53;
   const double x55 = qdot2*x51;
   const double x56 = qdot3*x53;
   const double x57 = x52 + x54 - x55 - x56;
   const double x58 = qdot1*x7;
   const double x59 = qdot1*x53;
   const double x60 = qdot1*x51;
   const double x61 = x59 - x60;
   const double x62 = qdot1*x49 + x12*x58 + x14*x58 + x61;
   const double x63 = -x59 + x60;
   out[11] = qdot1*(-x47 - x48 - x50 - x57) + qdot2*x62 + qdot3*x63 + x35;
   const double x64 = qdot1*x13;
   const double x65 = qdot1*x15;
   const double x66 = qdot1*x8;
   const double x67 = qdot1*x2;
   const double x68 = qdot1*x4;
   const double x69 = -x23;
   const double x70 = -x43 + x44;
   const double x71 = qdot1*x9 + qdot3*x69 + x70;
   out[12] = x64 + x65 - x66 - x67 - x68 + x71;
   const double x72 = cos_q3*x19;
   const double x73 = sin_q3*x17;
   const double x74 = qdot3*x72 + qdot3*x73;
   const double x75 = x57 + x74;
   const double x76 = qdot1*x72 + qdot1*x73 - qdot2*x72 - qdot2*x73;
   const double x77 = x63 + x76;
   const double x78 = x32 + x33;
   out[13] = qdot1*x75 + qdot2*(-x61 - x74) - qdot3*x77 + x78;
   const double x79 = qdot1*x25 + qdot2*x23;
   const double x80 = x67 + x68;
   const double x81 = qdot1*x18;
   const double x82 = qdot2*x20;
   const double x83 = qdot2*x18;
   const double x84 = qdot1*x20;
   const double x85 = x81 + x82 - x83 - x84;
   const double x86 = x80 + x85;
   out[14] = x79 + x86;
   const double x87 = -x28 - x29 + x30 + x78;
   out[15] = -x87;
   const double x88 = -x37 - x38 + x39 + x41;
   out[16] = -x36 + x40 + x42 - x64 - x65 + x66 + x71 + x80 + x88;
   out[17] = qdot1*(x47 + x48 + x50 + x52 + x54 - x55 - x56 - x62) + x87;
   out[18] = qdot1*x10 + qdot3*x23 + x45;
   out[19] = qdot1*(-x63 - x75) + qdot2*x74 + qdot3*x76 + x34;
   const double x89 = qdot1*x24 + qdot2*x69;
   out[20] = -x81 - x82 + x83 + x84 + x89;
   out[21] = x78;
   out[22] = qdot1*x25 + qdot2*x23 - x70 - x86 - x88;
   out[23] = qdot1*(-x57 - x63) - x78;
   out[24] = x70 + x85 + x89;
   out[25] = qdot1*(x75 + x77) + qdot2*(-x74 - x76) + x78;
   out[26] = x79;
}

/* The closed loops, scalar: their bodies (exo3_loops.h) with the macros below, one state per call
 * (derive/templates/loop_scalar.c). A read of argument a is EXO_A(i); the record's values are read from
 * the loop's constants pc (exo3_constants, the kernel's params); a delayed angle is the caller's qdel[k],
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
#define EXO_FN(name) exo3_##name
#include "exo3_loops.h"
#undef EXO_X
#undef EXO_FN
#define EXO_X 1
#define EXO_FN(name) exo3_##name##_x
#include "exo3_loops.h"
