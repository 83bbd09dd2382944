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
   const double M3_3 = pc[33], par5 = pc[26], cos_q3 = trig[5], sin_q3 = trig[4];
   const double plant_q_R2_3 = cos_q3*pc[28] + par5*sin_q3 + pc[29];
   const double plant_q_R2_2 = pc[30] + 2*plant_q_R2_3;
   const double x5 = -plant_q_R2_3;
   const double x6 = x5*x5;
   const double par4 = pc[25], cos_q2 = trig[3], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par4 + plant_q_R2_3 + sin_q2_m_q3*pc[18];
   const double par2 = pc[23];
   const double plant_q_R1_2 = cos_q2*par2 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[21] + x5;
   const double M1_2 = -plant_q_R1_2;
   const double x9 = M1_2*x5 - plant_q_R1_3*plant_q_R2_2;
   const double par12 = pc[34];
   const double x18 = M1_2*par12 + plant_q_R1_3*x5;
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[35] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[36] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[37] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[38] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[39] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[40] * state[5];
   const double x11 = pc[7]*q1_del2 + pc[10]*q2_del2 + pc[13]*q3_del2;
   const double x15 = pc[6]*q1_del1 + pc[9]*q2_del1 + pc[12]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x19 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x13 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x12 = cos_q1_m_q2_p_q3*pc[3];
   const double x10 = cos_q1_m_q2_p_q3*plant_d3 + pc[14]*sin_q1_m_q2_p_q3;
   const double x20 = plant_l2*sin_q1_m_q2 + x10;
   const double x23 = pc[5] + x11*(plant_l1*sin_q1 + x20) + x15*(cos_q1*plant_l1 - x12 - x13 + x19);
   const double plant_q_A1_2 = cos_q2*pc[22] + par2*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[24] + par4*sin_q2_m_q3;
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = state[5];
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par5 + pc[27]*sin_q3;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = pc[4];
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[17] + pc[32]*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[20] + pc[16]*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[19] + pc[15]*sin_q1) + plant_q_Gsum2;
   const double x24 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x23;
   const double x14 = x12 + x13;
   const double x21 = pc[8] - x11*x20 + x15*(x14 - x19);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double x22 = -G_2 - c_2 + dist_on*x21;
   const double x16 = pc[11] + x10*x11 - x14*x15;
   const double x17 = -plant_q_Gsum3 - plant_q_csum3 + dist_on*x16;
   const double plant_q_R1_1 = pc[31] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x7 = M1_2*M1_2;
   const double x8 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x6 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x8 + par12*x7;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x17*x9 + x18*x22 + x24*(plant_q_R2_2*M3_3 - x6));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x25 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x17*x25 + x18*x24 + x22*(plant_q_R1_1*M3_3 - x8));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x17*(plant_q_R1_1*plant_q_R2_2 - x7) + x22*x25 + x24*x9);
   dx[5] = M_x0_3;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = 0;
      out[3] = dist_on*x23;
      out[4] = dist_on*x21;
      out[5] = dist_on*x16;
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
   const double M3_3 = pc[37], par5 = pc[30], cos_q3 = trig[5], sin_q3 = trig[4];
   const double plant_q_R2_3 = cos_q3*pc[32] + par5*sin_q3 + pc[33];
   const double plant_q_R2_2 = pc[34] + 2*plant_q_R2_3;
   const double x5 = -plant_q_R2_3;
   const double x6 = x5*x5;
   const double par4 = pc[29], cos_q2 = trig[3], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par4 + plant_q_R2_3 + sin_q2_m_q3*pc[22];
   const double par2 = pc[27];
   const double plant_q_R1_2 = cos_q2*par2 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[25] + x5;
   const double M1_2 = -plant_q_R1_2;
   const double x9 = M1_2*x5 - plant_q_R1_3*plant_q_R2_2;
   const double par12 = pc[38];
   const double x19 = M1_2*par12 + plant_q_R1_3*x5;
   const double friction_fc1 = pc[6], x10 = pc[17], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[42] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[43] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[44] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[45] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[46] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[47] * state[5];
   const double x12 = pc[8]*q1_del2 + pc[12]*q2_del2 + pc[16]*q3_del2;
   const double x16 = pc[7]*q1_del1 + pc[11]*q2_del1 + pc[15]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x20 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x14 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x13 = cos_q1_m_q2_p_q3*pc[3];
   const double x11 = cos_q1_m_q2_p_q3*plant_d3 + pc[18]*sin_q1_m_q2_p_q3;
   const double x21 = plant_l2*sin_q1_m_q2 + x11;
   const double x24 = pc[5] + x12*(plant_l1*sin_q1 + x21) + x16*(cos_q1*plant_l1 - x13 - x14 + x20);
   const double plant_q_A1_2 = cos_q2*pc[26] + par2*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[28] + par4*sin_q2_m_q3;
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = state[5];
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par5 + pc[31]*sin_q3;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = pc[4];
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[21] + pc[36]*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[24] + pc[20]*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[23] + pc[19]*sin_q1) + plant_q_Gsum2;
   const double x25 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x24 + pc[39]*q1dot - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x10)
   ));
   const double friction_fc2 = pc[10];
   const double x15 = x13 + x14;
   const double x22 = pc[9] - x12*x21 + x16*(x15 - x20);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double x23 = -G_2 - c_2 + dist_on*x22 + pc[40]*q2dot - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x10)
   ));
   const double friction_fc3 = pc[14];
   const double x17 = pc[13] + x11*x12 - x15*x16;
   const double x18 = -plant_q_Gsum3 - plant_q_csum3 + dist_on*x17 + pc[41]*q3dot - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x10)
   ));
   const double plant_q_R1_1 = pc[35] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x7 = M1_2*M1_2;
   const double x8 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x6 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x8 + par12*x7;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x18*x9 + x19*x23 + x25*(plant_q_R2_2*M3_3 - x6));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x26 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x18*x26 + x19*x25 + x23*(plant_q_R1_1*M3_3 - x8));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x18*(plant_q_R1_1*plant_q_R2_2 - x7) + x23*x26 + x25*x9);
   dx[5] = M_x0_3;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = 0;
      out[3] = dist_on*x24;
      out[4] = dist_on*x22;
      out[5] = dist_on*x17;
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
   const double M3_3 = pc[33], par5 = pc[26], cos_q3 = trig[5], sin_q3 = trig[4];
   const double plant_q_R2_3 = cos_q3*pc[28] + par5*sin_q3 + pc[29];
   const double plant_q_R2_2 = pc[30] + 2*plant_q_R2_3;
   const double x5 = -plant_q_R2_3;
   const double x6 = x5*x5;
   const double par4 = pc[25], cos_q2 = trig[3], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par4 + plant_q_R2_3 + sin_q2_m_q3*pc[18];
   const double par2 = pc[23];
   const double plant_q_R1_2 = cos_q2*par2 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[21] + x5;
   const double M1_2 = -plant_q_R1_2;
   const double x9 = M1_2*x5 - plant_q_R1_3*plant_q_R2_2;
   const double par12 = pc[34];
   const double x18 = M1_2*par12 + plant_q_R1_3*x5;
   const double u1 = state[6], cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[35] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[36] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[37] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[38] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[39] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[40] * state[5];
   const double x11 = pc[7]*q1_del2 + pc[10]*q2_del2 + pc[13]*q3_del2;
   const double x15 = pc[6]*q1_del1 + pc[9]*q2_del1 + pc[12]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x19 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x13 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x12 = cos_q1_m_q2_p_q3*pc[3];
   const double x10 = cos_q1_m_q2_p_q3*plant_d3 + pc[14]*sin_q1_m_q2_p_q3;
   const double x20 = plant_l2*sin_q1_m_q2 + x10;
   const double x23 = pc[5] + x11*(plant_l1*sin_q1 + x20) + x15*(cos_q1*plant_l1 - x12 - x13 + x19);
   const double plant_q_A1_2 = cos_q2*pc[22] + par2*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[24] + par4*sin_q2_m_q3;
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = state[5];
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par5 + pc[27]*sin_q3;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = pc[4];
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[17] + pc[32]*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[20] + pc[16]*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[19] + pc[15]*sin_q1) + plant_q_Gsum2;
   const double x24 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x23 + u1;
   const double u2 = state[7];
   const double x14 = x12 + x13;
   const double x21 = pc[8] - x11*x20 + x15*(x14 - x19);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double x22 = -G_2 - c_2 + dist_on*x21 + u2;
   const double u3 = state[8];
   const double x16 = pc[11] + x10*x11 - x14*x15;
   const double x17 = -plant_q_Gsum3 - plant_q_csum3 + dist_on*x16 + u3;
   const double plant_q_R1_1 = pc[31] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x7 = M1_2*M1_2;
   const double x8 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x6 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x8 + par12*x7;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x17*x9 + x18*x22 + x24*(plant_q_R2_2*M3_3 - x6));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x25 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x17*x25 + x18*x24 + x22*(plant_q_R1_1*M3_3 - x8));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x17*(plant_q_R1_1*plant_q_R2_2 - x7) + x22*x25 + x24*x9);
   dx[5] = M_x0_3;
   dx[6] = 0;
   dx[7] = 0;
   dx[8] = 0;
   if (out) {
      out[0] = u1;
      out[1] = u2;
      out[2] = u3;
      out[3] = dist_on*x23;
      out[4] = dist_on*x21;
      out[5] = dist_on*x16;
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
   const double M3_3 = pc[43], par8 = pc[36], cos_q3 = trig[5], sin_q3 = trig[4];
   const double plant_q_R2_3 = cos_q3*pc[38] + pc[39] + par8*sin_q3;
   const double plant_q_R2_2 = pc[40] + 2*plant_q_R2_3;
   const double x5 = -plant_q_R2_3;
   const double x6 = x5*x5;
   const double par7 = pc[35], cos_q2 = trig[3], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par7 + plant_q_R2_3 + sin_q2_m_q3*pc[28];
   const double par5 = pc[33];
   const double plant_q_R1_2 = cos_q2*par5 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[31] + x5;
   const double M1_2 = -plant_q_R1_2;
   const double x9 = M1_2*x5 - plant_q_R1_3*plant_q_R2_2;
   const double par15 = pc[44];
   const double x20 = M1_2*par15 + plant_q_R1_3*x5;
   const double friction_fc1 = pc[6], x11 = pc[21];
   const double x26 = fmin(fmax(state[6], pc[23]), pc[7]);
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[48] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[49] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[50] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[51] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[52] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[53] * state[5];
   const double x13 = pc[9]*q1_del2 + pc[14]*q2_del2 + pc[19]*q3_del2;
   const double x17 = pc[8]*q1_del1 + pc[13]*q2_del1 + pc[18]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x22 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x15 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x14 = cos_q1_m_q2_p_q3*pc[3];
   const double x12 = cos_q1_m_q2_p_q3*plant_d3 + pc[24]*sin_q1_m_q2_p_q3;
   const double x23 = plant_l2*sin_q1_m_q2 + x12;
   const double x27 = pc[5] + x13*(plant_l1*sin_q1 + x23) + x17*(cos_q1*plant_l1 - x14 - x15 + x22);
   const double plant_q_A1_2 = cos_q2*pc[32] + par5*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[34] + par7*sin_q2_m_q3;
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = state[5];
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par8 + pc[37]*sin_q3;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = pc[4];
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[27] + pc[42]*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[30] + pc[26]*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[29] + pc[25]*sin_q1) + plant_q_Gsum2;
   const double x28 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x27 + pc[45]*q1dot + x26 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x11)
   ));
   const double friction_fc2 = pc[11];
   const double x21 = fmin(fmax(state[7], pc[22]), pc[12]);
   const double x16 = x14 + x15;
   const double x24 = pc[10] - x13*x23 + x17*(x16 - x22);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double x25 = -G_2 - c_2 + dist_on*x24 + pc[46]*q2dot + x21 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x11)
   ));
   const double friction_fc3 = pc[16];
   const double x10 = fmin(fmax(state[8], pc[20]), pc[17]);
   const double x18 = pc[15] + x12*x13 - x16*x17;
   const double x19 = -plant_q_Gsum3 - plant_q_csum3 + dist_on*x18 + pc[47]*q3dot + x10 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x11)
   ));
   const double plant_q_R1_1 = pc[41] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x7 = M1_2*M1_2;
   const double x8 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x6 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x8 + par15*x7;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x19*x9 + x20*x25 + x28*(plant_q_R2_2*M3_3 - x6));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x29 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x19*x29 + x20*x28 + x25*(plant_q_R1_1*M3_3 - x8));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x19*(plant_q_R1_1*plant_q_R2_2 - x7) + x25*x29 + x28*x9);
   dx[5] = M_x0_3;
   dx[6] = 0;
   dx[7] = 0;
   dx[8] = 0;
   if (out) {
      out[0] = x26;
      out[1] = x21;
      out[2] = x10;
      out[3] = dist_on*x27;
      out[4] = dist_on*x24;
      out[5] = dist_on*x18;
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
   const double M3_3 = pc[58], par11 = pc[33], cos_q3 = trig[5], sin_q3 = trig[4];
   const double plant_q_R2_3 = cos_q3*pc[35] + par11*sin_q3 + pc[36];
   const double plant_q_R2_2 = pc[37] + 2*plant_q_R2_3;
   const double x8 = -plant_q_R2_3;
   const double x15 = x8*x8;
   const double par10 = pc[32], cos_q2 = trig[3], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par10 + plant_q_R2_3 + sin_q2_m_q3*pc[25];
   const double par8 = pc[30];
   const double plant_q_R1_2 = cos_q2*par8 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[28] + x8;
   const double M1_2 = -plant_q_R1_2;
   const double x18 = M1_2*x8 - plant_q_R1_3*plant_q_R2_2;
   const double par29 = pc[59];
   const double x31 = M1_2*par29 + plant_q_R1_3*x8;
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[61] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[62] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[63] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[64] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[65] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[66] * state[5];
   const double x20 = pc[8]*q1_del2 + pc[11]*q2_del2 + pc[14]*q3_del2;
   const double x24 = pc[7]*q1_del1 + pc[10]*q2_del1 + pc[13]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x32 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x22 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x21 = cos_q1_m_q2_p_q3*pc[3];
   const double x19 = cos_q1_m_q2_p_q3*plant_d3 + pc[21]*sin_q1_m_q2_p_q3;
   const double x33 = plant_l2*sin_q1_m_q2 + x19;
   const double x37 = dist_on*(pc[6] + x20*(plant_l1*sin_q1 + x33) + x24*(cos_q1*plant_l1 - x21 - x22 + x32));
   const double plant_q_A1_2 = cos_q2*pc[29] + par8*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[31] + par10*sin_q2_m_q3;
   const double q2dot = state[3];
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double q3dot = state[5];
   const double plant_q_w3 = x1 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double x6 = q1dot*q1dot;
   const double plant_q_A2_3 = cos_q3*par11 + pc[34]*sin_q3;
   const double plant_q_csum3 = -plant_q_A1_3*x6 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*x6 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = pc[4];
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[24] + pc[39]*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[27] + pc[23]*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[26] + pc[22]*sin_q1) + plant_q_Gsum2;
   const double q1d = ref[0], q1d_dot = ref[3];
   const double x26 = pc[15]*(-q1d_dot + q1dot) + pc[16]*(state[0] - q1d) + ref[6];
   const double q2d = ref[1], q2d_dot = ref[4];
   const double x27 = pc[17]*(-q2d_dot - x0) + pc[18]*(state[2] - q2d) + ref[7];
   const double q3d = ref[2], q3d_dot = ref[5];
   const double x28 = pc[19]*(-q3d_dot + q3dot) + pc[20]*(state[4] - q3d) + ref[8];
   const double par21 = pc[50], par22 = pc[51];
   const double ctrl_q_R2_3 = cos_q3*pc[53] + par22*sin_q3 + pc[54];
   const double ctrl_q_R1_3 = cos_q2_m_q3*par21 + ctrl_q_R2_3 + sin_q2_m_q3*pc[43];
   const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[55];
   const double par19 = pc[48];
   const double x14 = -ctrl_q_R2_3;
   const double ctrl_q_R1_2 = cos_q2*par19 + ctrl_q_R1_3 + ctrl_q_R2_2 + sin_q2*pc[46] + x14;
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[56];
   const double ctrl_q_A1_2 = cos_q2*pc[47] + par19*sin_q2;
   const double ctrl_q_A1_3 = cos_q2_m_q3*pc[49] + par21*sin_q2_m_q3;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_w3 = x1 + q3dot;
   const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
   const double ctrl_q_A2_3 = cos_q3*par22 + pc[52]*sin_q3;
   const double ctrl_q_csum3 = -ctrl_q_A1_3*x6 - ctrl_q_A2_3*ctrl_q_wsq2;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x6 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
   const double ctrl_g = pc[5];
   const double ctrl_q_Gsum3 = ctrl_g*(cos_q1_m_q2_p_q3*pc[42] + pc[57]*sin_q1_m_q2_p_q3);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[45] + pc[41]*sin_q1_m_q2) + ctrl_q_Gsum3;
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[44] + pc[40]*sin_q1) + ctrl_q_Gsum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x38 = ctrl_q_Gsum1 + ctrl_q_R1_1*x26 + Mc1_2*x27 + ctrl_q_R1_3*x28 + ctrl_q_csum1;
   const double x39 = -plant_q_Gsum1 - plant_q_csum1 + x37 + x38;
   const double x23 = x21 + x22;
   const double x34 = dist_on*(pc[9] - x20*x33 + x24*(x23 - x32));
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x35 = Gc_2 + Mc1_2*x26 + ctrl_q_R2_2*x27 + x14*x28 + cc_2;
   const double x36 = -G_2 - c_2 + x34 + x35;
   const double x25 = dist_on*(pc[12] + x19*x20 - x23*x24);
   const double x29 = ctrl_q_Gsum3 + ctrl_q_R1_3*x26 + x14*x27 + pc[60]*x28 + ctrl_q_csum3;
   const double x30 = -plant_q_Gsum3 - plant_q_csum3 + x25 + x29;
   const double plant_q_R1_1 = pc[38] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x16 = M1_2*M1_2;
   const double x17 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x15 + 2*M1_2*plant_q_R1_3*x8 - plant_q_R2_2*x17 + par29*x16;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x18*x30 + x31*x36 + x39*(plant_q_R2_2*M3_3 - x15));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x40 = -plant_q_R1_1*x8 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x30*x40 + x31*x39 + x36*(plant_q_R1_1*M3_3 - x17));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x18*x39 + x30*(plant_q_R1_1*plant_q_R2_2 - x16) + x36*x40);
   dx[5] = M_x0_3;
   if (out) {
      out[0] = x38;
      out[1] = x35;
      out[2] = x29;
      out[3] = x37;
      out[4] = x34;
      out[5] = x25;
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
   const double M3_3 = pc[65], par11 = pc[40], cos_q3 = trig[5], sin_q3 = trig[4];
   const double plant_q_R2_3 = cos_q3*pc[42] + par11*sin_q3 + pc[43];
   const double plant_q_R2_2 = pc[44] + 2*plant_q_R2_3;
   const double x8 = -plant_q_R2_3;
   const double x15 = x8*x8;
   const double par10 = pc[39], cos_q2 = trig[3], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par10 + plant_q_R2_3 + sin_q2_m_q3*pc[32];
   const double par8 = pc[37];
   const double plant_q_R1_2 = cos_q2*par8 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[35] + x8;
   const double M1_2 = -plant_q_R1_2;
   const double x18 = M1_2*x8 - plant_q_R1_3*plant_q_R2_2;
   const double par29 = pc[66];
   const double x32 = M1_2*par29 + plant_q_R1_3*x8;
   const double friction_fc1 = pc[7], x19 = pc[21], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[74] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[75] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[76] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[77] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[78] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[79] * state[5];
   const double x21 = pc[10]*q1_del2 + pc[15]*q2_del2 + pc[20]*q3_del2;
   const double x25 = pc[9]*q1_del1 + pc[14]*q2_del1 + pc[19]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x33 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x23 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x22 = cos_q1_m_q2_p_q3*pc[3];
   const double x20 = cos_q1_m_q2_p_q3*plant_d3 + pc[28]*sin_q1_m_q2_p_q3;
   const double x34 = plant_l2*sin_q1_m_q2 + x20;
   const double x38 = pc[6] + x21*(plant_l1*sin_q1 + x34) + x25*(cos_q1*plant_l1 - x22 - x23 + x33);
   const double plant_q_A1_2 = cos_q2*pc[36] + par8*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[38] + par10*sin_q2_m_q3;
   const double q2dot = state[3];
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double q3dot = state[5];
   const double plant_q_w3 = x1 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double x6 = q1dot*q1dot;
   const double plant_q_A2_3 = cos_q3*par11 + pc[41]*sin_q3;
   const double plant_q_csum3 = -plant_q_A1_3*x6 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*x6 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = pc[4];
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[31] + pc[46]*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[34] + pc[30]*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[33] + pc[29]*sin_q1) + plant_q_Gsum2;
   const double q1d = ref[0], q1d_dot = ref[3];
   const double x27 = pc[22]*(-q1d_dot + q1dot) + pc[23]*(state[0] - q1d) + ref[6];
   const double q2d = ref[1], q2d_dot = ref[4];
   const double x28 = pc[24]*(-q2d_dot - x0) + pc[25]*(state[2] - q2d) + ref[7];
   const double q3d = ref[2], q3d_dot = ref[5];
   const double x29 = pc[26]*(-q3d_dot + q3dot) + pc[27]*(state[4] - q3d) + ref[8];
   const double par21 = pc[57], par22 = pc[58];
   const double ctrl_q_R2_3 = cos_q3*pc[60] + par22*sin_q3 + pc[61];
   const double ctrl_q_R1_3 = cos_q2_m_q3*par21 + ctrl_q_R2_3 + sin_q2_m_q3*pc[50];
   const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[62];
   const double par19 = pc[55];
   const double x14 = -ctrl_q_R2_3;
   const double ctrl_q_R1_2 = cos_q2*par19 + ctrl_q_R1_3 + ctrl_q_R2_2 + sin_q2*pc[53] + x14;
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[63];
   const double ctrl_q_A1_2 = cos_q2*pc[54] + par19*sin_q2;
   const double ctrl_q_A1_3 = cos_q2_m_q3*pc[56] + par21*sin_q2_m_q3;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_w3 = x1 + q3dot;
   const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
   const double ctrl_q_A2_3 = cos_q3*par22 + pc[59]*sin_q3;
   const double ctrl_q_csum3 = -ctrl_q_A1_3*x6 - ctrl_q_A2_3*ctrl_q_wsq2;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x6 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
   const double ctrl_g = pc[5];
   const double ctrl_q_Gsum3 = ctrl_g*(cos_q1_m_q2_p_q3*pc[49] + pc[64]*sin_q1_m_q2_p_q3);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[52] + pc[48]*sin_q1_m_q2) + ctrl_q_Gsum3;
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[51] + pc[47]*sin_q1) + ctrl_q_Gsum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x39 = fmin(fmax(ctrl_q_Gsum1 + ctrl_q_R1_1*x27 + Mc1_2*x28 + ctrl_q_R1_3*x29 + ctrl_q_csum1, pc[68]), pc[8]);
   const double x40 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x38 + pc[69]*q1dot + x39 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x19)
   ));
   const double friction_fc2 = pc[12];
   const double x24 = x22 + x23;
   const double x35 = pc[11] - x21*x34 + x25*(x24 - x33);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x36 = fmin(fmax(Gc_2 + Mc1_2*x27 + ctrl_q_R2_2*x28 + x14*x29 + cc_2, pc[70]), pc[13]);
   const double x37 = -G_2 - c_2 + dist_on*x35 + pc[71]*q2dot + x36 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x19)
   ));
   const double friction_fc3 = pc[17];
   const double x26 = pc[16] + x20*x21 - x24*x25;
   const double x30 = fmin(fmax(ctrl_q_Gsum3 + ctrl_q_R1_3*x27 + x14*x28 + pc[67]*x29 + ctrl_q_csum3, pc[72]), pc[18]);
   const double x31 = -plant_q_Gsum3 - plant_q_csum3 + dist_on*x26 + pc[73]*q3dot + x30 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x19)
   ));
   const double plant_q_R1_1 = pc[45] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x16 = M1_2*M1_2;
   const double x17 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x15 + 2*M1_2*plant_q_R1_3*x8 - plant_q_R2_2*x17 + par29*x16;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x18*x31 + x32*x37 + x40*(plant_q_R2_2*M3_3 - x15));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x41 = -plant_q_R1_1*x8 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x31*x41 + x32*x40 + x37*(plant_q_R1_1*M3_3 - x17));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x18*x40 + x31*(plant_q_R1_1*plant_q_R2_2 - x16) + x37*x41);
   dx[5] = M_x0_3;
   if (out) {
      out[0] = x39;
      out[1] = x36;
      out[2] = x30;
      out[3] = dist_on*x38;
      out[4] = dist_on*x35;
      out[5] = dist_on*x26;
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
   const double M3_3 = pc[61], par11 = pc[36], cos_q3 = trig[5], sin_q3 = trig[4];
   const double plant_q_R2_3 = cos_q3*pc[38] + par11*sin_q3 + pc[39];
   const double plant_q_R2_2 = pc[40] + 2*plant_q_R2_3;
   const double x8 = -plant_q_R2_3;
   const double x15 = x8*x8;
   const double par10 = pc[35], cos_q2 = trig[3], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par10 + plant_q_R2_3 + sin_q2_m_q3*pc[28];
   const double par8 = pc[33];
   const double plant_q_R1_2 = cos_q2*par8 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[31] + x8;
   const double M1_2 = -plant_q_R1_2;
   const double x18 = M1_2*x8 - plant_q_R1_3*plant_q_R2_2;
   const double par29 = pc[62];
   const double x34 = M1_2*par29 + plant_q_R1_3*x8;
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[67] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[68] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[69] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[70] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[71] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[72] * state[5];
   const double x20 = pc[9]*q1_del2 + pc[13]*q2_del2 + pc[17]*q3_del2;
   const double x24 = pc[8]*q1_del1 + pc[12]*q2_del1 + pc[16]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x35 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x22 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x21 = cos_q1_m_q2_p_q3*pc[3];
   const double x19 = cos_q1_m_q2_p_q3*plant_d3 + pc[24]*sin_q1_m_q2_p_q3;
   const double x36 = plant_l2*sin_q1_m_q2 + x19;
   const double x40 = dist_on*(pc[7] + x20*(plant_l1*sin_q1 + x36) + x24*(cos_q1*plant_l1 - x21 - x22 + x35));
   const double plant_q_A1_2 = cos_q2*pc[32] + par8*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[34] + par10*sin_q2_m_q3;
   const double q2dot = state[3];
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double q3dot = state[5];
   const double plant_q_w3 = x1 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double x6 = q1dot*q1dot;
   const double plant_q_A2_3 = cos_q3*par11 + pc[37]*sin_q3;
   const double plant_q_csum3 = -plant_q_A1_3*x6 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*x6 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = pc[4];
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[27] + pc[42]*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[30] + pc[26]*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[29] + pc[25]*sin_q1) + plant_q_Gsum2;
   const double q1d = ref[0], q1d_dot = ref[3];
   const double x26 = pc[6]*q1dot + state[6];
   const double x27 = pc[18]*(-q1d_dot + q1dot) + pc[19]*(state[0] - q1d) + ref[6] - x26;
   const double q2d = ref[1], q2d_dot = ref[4];
   const double x28 = pc[10]*q2dot + state[7];
   const double x29 = pc[20]*(-q2d_dot - x0) + pc[21]*(state[2] - q2d) + ref[7] - x28;
   const double q3d = ref[2], q3d_dot = ref[5];
   const double x30 = pc[14]*q3dot + state[8];
   const double x31 = pc[22]*(-q3d_dot + q3dot) + pc[23]*(state[4] - q3d) + ref[8] - x30;
   const double par21 = pc[53], par22 = pc[54];
   const double ctrl_q_R2_3 = cos_q3*pc[56] + par22*sin_q3 + pc[57];
   const double ctrl_q_R1_3 = cos_q2_m_q3*par21 + ctrl_q_R2_3 + sin_q2_m_q3*pc[46];
   const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[58];
   const double par19 = pc[51];
   const double x14 = -ctrl_q_R2_3;
   const double ctrl_q_R1_2 = cos_q2*par19 + ctrl_q_R1_3 + ctrl_q_R2_2 + sin_q2*pc[49] + x14;
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[59];
   const double ctrl_q_A1_2 = cos_q2*pc[50] + par19*sin_q2;
   const double ctrl_q_A1_3 = cos_q2_m_q3*pc[52] + par21*sin_q2_m_q3;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_w3 = x1 + q3dot;
   const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
   const double ctrl_q_A2_3 = cos_q3*par22 + pc[55]*sin_q3;
   const double ctrl_q_csum3 = -ctrl_q_A1_3*x6 - ctrl_q_A2_3*ctrl_q_wsq2;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x6 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
   const double ctrl_g = pc[5];
   const double ctrl_q_Gsum3 = ctrl_g*(cos_q1_m_q2_p_q3*pc[45] + pc[60]*sin_q1_m_q2_p_q3);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[48] + pc[44]*sin_q1_m_q2) + ctrl_q_Gsum3;
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[47] + pc[43]*sin_q1) + ctrl_q_Gsum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x41 = ctrl_q_Gsum1 + ctrl_q_R1_1*x27 + Mc1_2*x29 + ctrl_q_R1_3*x31 + ctrl_q_csum1;
   const double x42 = -plant_q_Gsum1 - plant_q_csum1 + x40 + x41;
   const double x23 = x21 + x22;
   const double x37 = dist_on*(pc[11] - x20*x36 + x24*(x23 - x35));
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x38 = Gc_2 + Mc1_2*x27 + ctrl_q_R2_2*x29 + x14*x31 + cc_2;
   const double x39 = -G_2 - c_2 + x37 + x38;
   const double x25 = dist_on*(pc[15] + x19*x20 - x23*x24);
   const double Mc3_3 = pc[63];
   const double x32 = ctrl_q_Gsum3 + ctrl_q_R1_3*x27 + x14*x29 + Mc3_3*x31 + ctrl_q_csum3;
   const double x33 = -plant_q_Gsum3 - plant_q_csum3 + x25 + x32;
   const double plant_q_R1_1 = pc[41] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x16 = M1_2*M1_2;
   const double x17 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x15 + 2*M1_2*plant_q_R1_3*x8 - plant_q_R2_2*x17 + par29*x16;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x18*x33 + x34*x39 + x42*(plant_q_R2_2*M3_3 - x15));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x43 = -plant_q_R1_1*x8 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x33*x43 + x34*x42 + x39*(plant_q_R1_1*M3_3 - x17));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x18*x42 + x33*(plant_q_R1_1*plant_q_R2_2 - x16) + x39*x43);
   dx[5] = M_x0_3;
   const double par30 = pc[64];
   dx[6] = par30*x26 + par30*x27;
   const double par31 = pc[65];
   dx[7] = par31*x28 + par31*x29;
   const double par32 = pc[66];
   dx[8] = par32*x30 + par32*x31;
   if (out) {
      out[0] = x41;
      out[1] = x38;
      out[2] = x32;
      out[3] = x40;
      out[4] = x37;
      out[5] = x25;
      out[6] = x26;
      out[7] = x28;
      out[8] = x30;
      out[9] = ctrl_q_R1_1*x26 + Mc1_2*x28 + ctrl_q_R1_3*x30;
      out[10] = Mc1_2*x26 + ctrl_q_R2_2*x28 + x14*x30;
      out[11] = ctrl_q_R1_3*x26 + x14*x28 + Mc3_3*x30;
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
   const double M3_3 = pc[68], par5 = pc[43], cos_q3 = trig[5], sin_q3 = trig[4];
   const double plant_q_R2_3 = cos_q3*pc[45] + par5*sin_q3 + pc[46];
   const double plant_q_R2_2 = pc[47] + 2*plant_q_R2_3;
   const double x8 = -plant_q_R2_3;
   const double x33 = x8*x8;
   const double par4 = pc[42], cos_q2 = trig[3], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par4 + plant_q_R2_3 + sin_q2_m_q3*pc[35];
   const double par2 = pc[40];
   const double plant_q_R1_2 = cos_q2*par2 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[38] + x8;
   const double M1_2 = -plant_q_R1_2;
   const double x36 = M1_2*x8 - plant_q_R1_3*plant_q_R2_2;
   const double par23 = pc[69];
   const double x46 = M1_2*par23 + plant_q_R1_3*x8;
   const double friction_fc1 = pc[10], x37 = pc[30], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[81] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[82] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[83] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[84] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[85] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[86] * state[5];
   const double x39 = pc[13]*q1_del2 + pc[21]*q2_del2 + pc[29]*q3_del2;
   const double x43 = pc[12]*q1_del1 + pc[20]*q2_del1 + pc[28]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x47 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x41 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x40 = cos_q1_m_q2_p_q3*pc[3];
   const double x38 = cos_q1_m_q2_p_q3*plant_d3 + pc[31]*sin_q1_m_q2_p_q3;
   const double x48 = plant_l2*sin_q1_m_q2 + x38;
   const double x51 = pc[9] + x39*(plant_l1*sin_q1 + x48) + x43*(cos_q1*plant_l1 - x40 - x41 + x47);
   const double plant_q_A1_2 = cos_q2*pc[39] + par2*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[41] + par4*sin_q2_m_q3;
   const double q2dot = state[3];
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double q3dot = state[5];
   const double plant_q_w3 = x1 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double x6 = q1dot*q1dot;
   const double plant_q_A2_3 = cos_q3*par5 + pc[44]*sin_q3;
   const double plant_q_csum3 = -plant_q_A1_3*x6 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*x6 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = pc[4];
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[34] + pc[49]*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[37] + pc[33]*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[36] + pc[32]*sin_q1) + plant_q_Gsum2;
   const double q1d = ref[0], q1d_dot = ref[3];
   const double x15 = pc[8]*q1dot + state[6];
   const double x16 = pc[7]*(-q1d_dot + q1dot) + pc[6]*(state[0] - q1d) - ref[6] + x15;
   const double x17 = -x16;
   const double q2d = ref[1], q2d_dot = ref[4];
   const double x18 = pc[16]*q2dot + state[7];
   const double x19 = pc[15]*(-q2d_dot - x0) + pc[14]*(state[2] - q2d) - ref[7] + x18;
   const double x20 = -x19;
   const double q3d = ref[2], q3d_dot = ref[5];
   const double x21 = pc[24]*q3dot + state[8];
   const double x22 = pc[23]*(-q3d_dot + q3dot) + pc[22]*(state[4] - q3d) - ref[8] + x21;
   const double x23 = -x22;
   const double par15 = pc[60], par16 = pc[61];
   const double ctrl_q_R2_3 = cos_q3*pc[63] + par16*sin_q3 + pc[64];
   const double ctrl_q_R1_3 = cos_q2_m_q3*par15 + ctrl_q_R2_3 + sin_q2_m_q3*pc[53];
   const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[65];
   const double par13 = pc[58];
   const double x14 = -ctrl_q_R2_3;
   const double ctrl_q_R1_2 = cos_q2*par13 + ctrl_q_R1_3 + ctrl_q_R2_2 + sin_q2*pc[56] + x14;
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[66];
   const double ctrl_q_A1_2 = cos_q2*pc[57] + par13*sin_q2;
   const double ctrl_q_A1_3 = cos_q2_m_q3*pc[59] + par15*sin_q2_m_q3;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_w3 = x1 + q3dot;
   const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
   const double ctrl_q_A2_3 = cos_q3*par16 + pc[62]*sin_q3;
   const double ctrl_q_csum3 = -ctrl_q_A1_3*x6 - ctrl_q_A2_3*ctrl_q_wsq2;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x6 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
   const double ctrl_g = pc[5];
   const double ctrl_q_Gsum3 = ctrl_g*(cos_q1_m_q2_p_q3*pc[52] + pc[67]*sin_q1_m_q2_p_q3);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[55] + pc[51]*sin_q1_m_q2) + ctrl_q_Gsum3;
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[54] + pc[50]*sin_q1) + ctrl_q_Gsum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x24 = ctrl_q_Gsum1 + ctrl_q_R1_1*x17 + Mc1_2*x20 + ctrl_q_R1_3*x23 + ctrl_q_csum1;
   const double x25 = fmin(fmax(x24, pc[72]), pc[11]);
   const double x26 = -x25;
   const double x52 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x51 + pc[73]*q1dot - x26 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x37)
   ));
   const double friction_fc2 = pc[18];
   const double x42 = x40 + x41;
   const double x49 = pc[17] - x39*x48 + x43*(x42 - x47);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x27 = Gc_2 + Mc1_2*x17 + ctrl_q_R2_2*x20 + x14*x23 + cc_2;
   const double x28 = fmin(fmax(x27, pc[74]), pc[19]);
   const double x29 = -x28;
   const double x50 = -G_2 - c_2 + dist_on*x49 + pc[75]*q2dot - x29 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x37)
   ));
   const double friction_fc3 = pc[26];
   const double x44 = pc[25] + x38*x39 - x42*x43;
   const double Mc3_3 = pc[70];
   const double x30 = ctrl_q_Gsum3 + ctrl_q_R1_3*x17 + x14*x20 + Mc3_3*x23 + ctrl_q_csum3;
   const double x31 = fmin(fmax(x30, pc[76]), pc[27]);
   const double x32 = -x31;
   const double x45 = -plant_q_Gsum3 - plant_q_csum3 + dist_on*x44 + pc[77]*q3dot - x32 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x37)
   ));
   const double plant_q_R1_1 = pc[48] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x34 = M1_2*M1_2;
   const double x35 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x33 + 2*M1_2*plant_q_R1_3*x8 - plant_q_R2_2*x35 + par23*x34;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x36*x45 + x46*x50 + x52*(plant_q_R2_2*M3_3 - x33));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x53 = -plant_q_R1_1*x8 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x45*x53 + x46*x52 + x50*(plant_q_R1_1*M3_3 - x35));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x36*x52 + x45*(plant_q_R1_1*plant_q_R2_2 - x34) + x50*x53);
   dx[5] = M_x0_3;
   const double par31 = pc[78];
   const double x54 = x14*x14;
   const double x58 = Mc1_2*x14 - ctrl_q_R1_3*ctrl_q_R2_2;
   const double par24 = pc[71];
   const double x57 = Mc1_2*par24 + ctrl_q_R1_3*x14;
   const double excess1 = x24 + x26;
   const double excess2 = x27 + x29;
   const double excess3 = x30 + x32;
   const double x55 = Mc1_2*Mc1_2;
   const double x56 = ctrl_q_R1_3*ctrl_q_R1_3;
   const double Mc_det = ctrl_q_R1_1*ctrl_q_R2_2*Mc3_3 - ctrl_q_R1_1*x54 + 2*Mc1_2*ctrl_q_R1_3*x14 - ctrl_q_R2_2*x56 + par24*x55;
   const double Mc_idet = 1.0/Mc_det;
   const double Mc_x0_1 = Mc_idet*(-excess1*(ctrl_q_R2_2*Mc3_3 - x54) - excess2*x57 - excess3*x58);
   dx[6] = par31*x15 + par31*(Mc_x0_1 - x16);
   const double par32 = pc[79];
   const double x59 = -ctrl_q_R1_1*x14 + Mc1_2*ctrl_q_R1_3;
   const double Mc_x0_2 = Mc_idet*(-excess1*x57 - excess2*(ctrl_q_R1_1*Mc3_3 - x56) - excess3*x59);
   dx[7] = par32*x18 + par32*(Mc_x0_2 - x19);
   const double par33 = pc[80];
   const double Mc_x0_3 = Mc_idet*(-excess1*x58 - excess2*x59 - excess3*(ctrl_q_R1_1*ctrl_q_R2_2 - x55));
   dx[8] = par33*x21 + par33*(Mc_x0_3 - x22);
   if (out) {
      out[0] = x25;
      out[1] = x28;
      out[2] = x31;
      out[3] = dist_on*x51;
      out[4] = dist_on*x49;
      out[5] = dist_on*x44;
      out[6] = x15;
      out[7] = x18;
      out[8] = x21;
      out[9] = ctrl_q_R1_1*x15 + Mc1_2*x18 + ctrl_q_R1_3*x21;
      out[10] = Mc1_2*x15 + ctrl_q_R2_2*x18 + x14*x21;
      out[11] = ctrl_q_R1_3*x15 + x14*x18 + Mc3_3*x21;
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
   const double M3_3 = pc[62], par5 = pc[37], cos_q3 = trig[5], sin_q3 = trig[4];
   const double plant_q_R2_3 = cos_q3*pc[39] + par5*sin_q3 + pc[40];
   const double plant_q_R2_2 = pc[41] + 2*plant_q_R2_3;
   const double x5 = -plant_q_R2_3;
   const double x13 = x5*x5;
   const double par4 = pc[36], cos_q2 = trig[3], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par4 + plant_q_R2_3 + sin_q2_m_q3*pc[29];
   const double par2 = pc[34];
   const double plant_q_R1_2 = cos_q2*par2 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[32] + x5;
   const double M1_2 = -plant_q_R1_2;
   const double x16 = M1_2*x5 - plant_q_R1_3*plant_q_R2_2;
   const double par23 = pc[63];
   const double x40 = M1_2*par23 + plant_q_R1_3*x5;
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[74] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[75] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[76] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[77] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[78] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[79] * state[5];
   const double x18 = pc[12]*q1_del2 + pc[18]*q2_del2 + pc[24]*q3_del2;
   const double x22 = pc[11]*q1_del1 + pc[17]*q2_del1 + pc[23]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x41 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x20 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x19 = cos_q1_m_q2_p_q3*pc[3];
   const double x17 = cos_q1_m_q2_p_q3*plant_d3 + pc[25]*sin_q1_m_q2_p_q3;
   const double x42 = plant_l2*sin_q1_m_q2 + x17;
   const double x46 = dist_on*(pc[10] + x18*(plant_l1*sin_q1 + x42) + x22*(cos_q1*plant_l1 - x19 - x20 + x41));
   const double plant_q_A1_2 = cos_q2*pc[33] + par2*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[35] + par4*sin_q2_m_q3;
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = state[5];
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par5 + pc[38]*sin_q3;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = pc[4];
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[28] + pc[43]*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[31] + pc[27]*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[30] + pc[26]*sin_q1) + plant_q_Gsum2;
   const double q1d = ref[0], q1d_dot = ref[3], what1 = state[7];
   const double x24 = -what1;
   const double x25 = -state[6];
   const double x26 = pc[9]*what1 + state[12];
   const double x27 = pc[8]*(-q1d_dot - x24) + pc[7]*(-q1d - x25) - ref[6] + x26;
   const double x28 = -x27;
   const double q2d = ref[1], q2d_dot = ref[4], what2 = state[9];
   const double x6 = -what2;
   const double x29 = -state[8];
   const double x30 = pc[15]*what2 + state[13];
   const double x31 = pc[14]*(-q2d_dot - x6) + pc[13]*(-q2d - x29) - ref[7] + x30;
   const double x32 = -x31;
   const double q3d = ref[2], q3d_dot = ref[5], what3 = state[11];
   const double x33 = -what3;
   const double x34 = -state[10];
   const double x35 = pc[21]*what3 + state[14];
   const double x36 = pc[20]*(-q3d_dot - x33) + pc[19]*(-q3d - x34) - ref[8] + x35;
   const double x37 = -x36;
   const double par15 = pc[54], cos_qhat2 = trig[9], cos_qhat3 = trig[11], sin_qhat2 = trig[8];
   const double sin_qhat3 = trig[10];
   const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double par16 = pc[55];
   const double ctrl_qhat_R2_3 = cos_qhat3*pc[57] + par16*sin_qhat3 + pc[58];
   const double ctrl_qhat_R1_3 = cos_qhat2_m_qhat3*par15 + ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*pc[47];
   const double ctrl_qhat_R2_2 = 2*ctrl_qhat_R2_3 + pc[59];
   const double par13 = pc[52];
   const double x12 = -ctrl_qhat_R2_3;
   const double ctrl_qhat_R1_2 = cos_qhat2*par13 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + sin_qhat2*pc[50] + x12;
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + pc[60];
   const double ctrl_qhat_A1_2 = cos_qhat2*pc[51] + par13*sin_qhat2;
   const double ctrl_qhat_A1_3 = cos_qhat2_m_qhat3*pc[53] + par15*sin_qhat2_m_qhat3;
   const double ctrl_qhat_w2 = what1 + x6;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
   const double ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
   const double ctrl_qhat_A2_3 = cos_qhat3*par16 + pc[56]*sin_qhat3;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
   const double cos_qhat1 = trig[7], sin_qhat1 = trig[6], ctrl_g = pc[5];
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double sin_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*sin_qhat3 + cos_qhat3*sin_qhat1_m_qhat2;
   const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const double ctrl_qhat_Gsum3 = ctrl_g*(cos_qhat1_m_qhat2_p_qhat3*pc[46] + pc[61]*sin_qhat1_m_qhat2_p_qhat3);
   const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*pc[49] + pc[45]*sin_qhat1_m_qhat2) + ctrl_qhat_Gsum3;
   const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*pc[48] + pc[44]*sin_qhat1) + ctrl_qhat_Gsum2;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   const double x47 = ctrl_qhat_Gsum1 + ctrl_qhat_R1_1*x28 + Mc1_2*x32 + ctrl_qhat_R1_3*x37 + ctrl_qhat_csum1;
   const double x48 = -plant_q_Gsum1 - plant_q_csum1 + x46 + x47;
   const double x21 = x19 + x20;
   const double x43 = dist_on*(pc[16] - x18*x42 + x22*(x21 - x41));
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_qhat_csum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   const double x44 = Gc_2 + Mc1_2*x28 + ctrl_qhat_R2_2*x32 + x12*x37 + cc_2;
   const double x45 = -G_2 - c_2 + x43 + x44;
   const double x23 = dist_on*(pc[22] + x17*x18 - x21*x22);
   const double Mc3_3 = pc[64];
   const double x38 = ctrl_qhat_Gsum3 + ctrl_qhat_R1_3*x28 + x12*x32 + Mc3_3*x37 + ctrl_qhat_csum3;
   const double x39 = -plant_q_Gsum3 - plant_q_csum3 + x23 + x38;
   const double plant_q_R1_1 = pc[42] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x14 = M1_2*M1_2;
   const double x15 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x13 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x15 + par23*x14;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x16*x39 + x40*x45 + x48*(plant_q_R2_2*M3_3 - x13));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x49 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x39*x49 + x40*x48 + x45*(plant_q_R1_1*M3_3 - x15));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x16*x48 + x39*(plant_q_R1_1*plant_q_R2_2 - x14) + x45*x49);
   dx[5] = M_x0_3;
   const double x50 = -state[0] - x25;
   dx[6] = pc[65]*x50 - x24;
   const double hgo_uses_tauhat = pc[6];
   dx[7] = hgo_uses_tauhat*x26 + pc[66]*x50 - x27;
   const double x51 = -state[2] - x29;
   dx[8] = pc[67]*x51 - x6;
   dx[9] = hgo_uses_tauhat*x30 + pc[68]*x51 - x31;
   const double x52 = -state[4] - x34;
   dx[10] = pc[69]*x52 - x33;
   dx[11] = hgo_uses_tauhat*x35 + pc[70]*x52 - x36;
   const double par30 = pc[71];
   dx[12] = par30*x26 + par30*x28;
   const double par31 = pc[72];
   dx[13] = par31*x30 + par31*x32;
   const double par32 = pc[73];
   dx[14] = par32*x35 + par32*x37;
   if (out) {
      out[0] = x47;
      out[1] = x44;
      out[2] = x38;
      out[3] = x46;
      out[4] = x43;
      out[5] = x23;
      out[6] = x26;
      out[7] = x30;
      out[8] = x35;
      out[9] = ctrl_qhat_R1_1*x26 + Mc1_2*x30 + ctrl_qhat_R1_3*x35;
      out[10] = Mc1_2*x26 + ctrl_qhat_R2_2*x30 + x12*x35;
      out[11] = ctrl_qhat_R1_3*x26 + x12*x30 + Mc3_3*x35;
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
   const double M3_3 = pc[69], par5 = pc[44], cos_q3 = trig[5], sin_q3 = trig[4];
   const double plant_q_R2_3 = cos_q3*pc[46] + par5*sin_q3 + pc[47];
   const double plant_q_R2_2 = pc[48] + 2*plant_q_R2_3;
   const double x5 = -plant_q_R2_3;
   const double x36 = x5*x5;
   const double par4 = pc[43], cos_q2 = trig[3], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par4 + plant_q_R2_3 + sin_q2_m_q3*pc[36];
   const double par2 = pc[41];
   const double plant_q_R1_2 = cos_q2*par2 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[39] + x5;
   const double M1_2 = -plant_q_R1_2;
   const double x39 = M1_2*x5 - plant_q_R1_3*plant_q_R2_2;
   const double par23 = pc[70];
   const double x49 = M1_2*par23 + plant_q_R1_3*x5;
   const double friction_fc1 = pc[11], x40 = pc[31], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[88] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[89] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[90] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[91] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[92] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[93] * state[5];
   const double x42 = pc[14]*q1_del2 + pc[22]*q2_del2 + pc[30]*q3_del2;
   const double x46 = pc[13]*q1_del1 + pc[21]*q2_del1 + pc[29]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x50 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x44 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x43 = cos_q1_m_q2_p_q3*pc[3];
   const double x41 = cos_q1_m_q2_p_q3*plant_d3 + pc[32]*sin_q1_m_q2_p_q3;
   const double x51 = plant_l2*sin_q1_m_q2 + x41;
   const double x54 = pc[10] + x42*(plant_l1*sin_q1 + x51) + x46*(cos_q1*plant_l1 - x43 - x44 + x50);
   const double plant_q_A1_2 = cos_q2*pc[40] + par2*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[42] + par4*sin_q2_m_q3;
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = state[5];
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par5 + pc[45]*sin_q3;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = pc[4];
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[35] + pc[50]*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[38] + pc[34]*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[37] + pc[33]*sin_q1) + plant_q_Gsum2;
   const double q1d = ref[0], q1d_dot = ref[3], what1 = state[7];
   const double x13 = -what1;
   const double x14 = -state[6];
   const double x15 = pc[9]*what1 + state[12];
   const double x16 = pc[8]*(-q1d_dot - x13) + pc[7]*(-q1d - x14) - ref[6] + x15;
   const double x17 = -x16;
   const double q2d = ref[1], q2d_dot = ref[4], what2 = state[9];
   const double x6 = -what2;
   const double x18 = -state[8];
   const double x19 = pc[17]*what2 + state[13];
   const double x20 = pc[16]*(-q2d_dot - x6) + pc[15]*(-q2d - x18) - ref[7] + x19;
   const double x21 = -x20;
   const double q3d = ref[2], q3d_dot = ref[5], what3 = state[11];
   const double x22 = -what3;
   const double x23 = -state[10];
   const double x24 = pc[25]*what3 + state[14];
   const double x25 = pc[24]*(-q3d_dot - x22) + pc[23]*(-q3d - x23) - ref[8] + x24;
   const double x26 = -x25;
   const double par15 = pc[61], cos_qhat2 = trig[9], cos_qhat3 = trig[11], sin_qhat2 = trig[8];
   const double sin_qhat3 = trig[10];
   const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double par16 = pc[62];
   const double ctrl_qhat_R2_3 = cos_qhat3*pc[64] + par16*sin_qhat3 + pc[65];
   const double ctrl_qhat_R1_3 = cos_qhat2_m_qhat3*par15 + ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*pc[54];
   const double ctrl_qhat_R2_2 = 2*ctrl_qhat_R2_3 + pc[66];
   const double par13 = pc[59];
   const double x12 = -ctrl_qhat_R2_3;
   const double ctrl_qhat_R1_2 = cos_qhat2*par13 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + sin_qhat2*pc[57] + x12;
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + pc[67];
   const double ctrl_qhat_A1_2 = cos_qhat2*pc[58] + par13*sin_qhat2;
   const double ctrl_qhat_A1_3 = cos_qhat2_m_qhat3*pc[60] + par15*sin_qhat2_m_qhat3;
   const double ctrl_qhat_w2 = what1 + x6;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
   const double ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
   const double ctrl_qhat_A2_3 = cos_qhat3*par16 + pc[63]*sin_qhat3;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
   const double cos_qhat1 = trig[7], sin_qhat1 = trig[6], ctrl_g = pc[5];
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double sin_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*sin_qhat3 + cos_qhat3*sin_qhat1_m_qhat2;
   const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const double ctrl_qhat_Gsum3 = ctrl_g*(cos_qhat1_m_qhat2_p_qhat3*pc[53] + pc[68]*sin_qhat1_m_qhat2_p_qhat3);
   const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*pc[56] + pc[52]*sin_qhat1_m_qhat2) + ctrl_qhat_Gsum3;
   const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*pc[55] + pc[51]*sin_qhat1) + ctrl_qhat_Gsum2;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   const double x27 = ctrl_qhat_Gsum1 + ctrl_qhat_R1_1*x17 + Mc1_2*x21 + ctrl_qhat_R1_3*x26 + ctrl_qhat_csum1;
   const double x28 = fmin(fmax(x27, pc[73]), pc[12]);
   const double x29 = -x28;
   const double x55 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x54 + pc[74]*q1dot - x29 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x40)
   ));
   const double friction_fc2 = pc[19];
   const double x45 = x43 + x44;
   const double x52 = pc[18] - x42*x51 + x46*(x45 - x50);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_qhat_csum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   const double x30 = Gc_2 + Mc1_2*x17 + ctrl_qhat_R2_2*x21 + x12*x26 + cc_2;
   const double x31 = fmin(fmax(x30, pc[75]), pc[20]);
   const double x32 = -x31;
   const double x53 = -G_2 - c_2 + dist_on*x52 + pc[76]*q2dot - x32 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x40)
   ));
   const double friction_fc3 = pc[27];
   const double x47 = pc[26] + x41*x42 - x45*x46;
   const double Mc3_3 = pc[71];
   const double x33 = ctrl_qhat_Gsum3 + ctrl_qhat_R1_3*x17 + x12*x21 + Mc3_3*x26 + ctrl_qhat_csum3;
   const double x34 = fmin(fmax(x33, pc[77]), pc[28]);
   const double x35 = -x34;
   const double x48 = -plant_q_Gsum3 - plant_q_csum3 + dist_on*x47 + pc[78]*q3dot - x35 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x40)
   ));
   const double plant_q_R1_1 = pc[49] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x37 = M1_2*M1_2;
   const double x38 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x36 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x38 + par23*x37;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x39*x48 + x49*x53 + x55*(plant_q_R2_2*M3_3 - x36));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x56 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x48*x56 + x49*x55 + x53*(plant_q_R1_1*M3_3 - x38));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x39*x55 + x48*(plant_q_R1_1*plant_q_R2_2 - x37) + x53*x56);
   dx[5] = M_x0_3;
   const double x66 = -state[0] - x14;
   dx[6] = pc[79]*x66 - x13;
   const double hgo_uses_tauhat = pc[6];
   const double x57 = x12*x12;
   const double x61 = Mc1_2*x12 - ctrl_qhat_R1_3*ctrl_qhat_R2_2;
   const double par24 = pc[72];
   const double x60 = Mc1_2*par24 + ctrl_qhat_R1_3*x12;
   const double excess1 = x27 + x29;
   const double excess2 = x30 + x32;
   const double excess3 = x33 + x35;
   const double x58 = Mc1_2*Mc1_2;
   const double x59 = ctrl_qhat_R1_3*ctrl_qhat_R1_3;
   const double Mc_det = ctrl_qhat_R1_1*ctrl_qhat_R2_2*Mc3_3 - ctrl_qhat_R1_1*x57 + 2*Mc1_2*ctrl_qhat_R1_3*x12 - ctrl_qhat_R2_2*x59 + par24*x58;
   const double Mc_idet = 1.0/Mc_det;
   const double x62 = Mc_idet*(-excess1*(ctrl_qhat_R2_2*Mc3_3 - x57) - excess2*x60 - excess3*x61);
   dx[7] = x62 + hgo_uses_tauhat*x15 + pc[80]*x66 - x16;
   const double x67 = -state[2] - x18;
   dx[8] = pc[81]*x67 - x6;
   const double x63 = -ctrl_qhat_R1_1*x12 + Mc1_2*ctrl_qhat_R1_3;
   const double x64 = Mc_idet*(-excess1*x60 - excess2*(ctrl_qhat_R1_1*Mc3_3 - x59) - excess3*x63);
   dx[9] = x64 + hgo_uses_tauhat*x19 + pc[82]*x67 - x20;
   const double x68 = -state[4] - x23;
   dx[10] = pc[83]*x68 - x22;
   const double x65 = Mc_idet*(-excess1*x61 - excess2*x63 - excess3*(ctrl_qhat_R1_1*ctrl_qhat_R2_2 - x58));
   dx[11] = x65 + hgo_uses_tauhat*x24 + pc[84]*x68 - x25;
   const double par37 = pc[85];
   dx[12] = par37*x15 + par37*(x62 - x16);
   const double par38 = pc[86];
   dx[13] = par38*x19 + par38*(x64 - x20);
   const double par39 = pc[87];
   dx[14] = par39*x24 + par39*(x65 - x25);
   if (out) {
      out[0] = x28;
      out[1] = x31;
      out[2] = x34;
      out[3] = dist_on*x54;
      out[4] = dist_on*x52;
      out[5] = dist_on*x47;
      out[6] = x15;
      out[7] = x19;
      out[8] = x24;
      out[9] = ctrl_qhat_R1_1*x15 + Mc1_2*x19 + ctrl_qhat_R1_3*x24;
      out[10] = Mc1_2*x15 + ctrl_qhat_R2_2*x19 + x12*x24;
      out[11] = ctrl_qhat_R1_3*x15 + x12*x19 + Mc3_3*x24;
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
   const double M3_3 = pc[61], par11 = pc[36], cos_q3 = trig[5], sin_q3 = trig[4];
   const double plant_q_R2_3 = cos_q3*pc[38] + par11*sin_q3 + pc[39];
   const double plant_q_R2_2 = pc[40] + 2*plant_q_R2_3;
   const double x8 = -plant_q_R2_3;
   const double x18 = x8*x8;
   const double par10 = pc[35], cos_q2 = trig[3], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par10 + plant_q_R2_3 + sin_q2_m_q3*pc[28];
   const double par8 = pc[33];
   const double plant_q_R1_2 = cos_q2*par8 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[31] + x8;
   const double M1_2 = -plant_q_R1_2;
   const double x27 = M1_2*x8 - plant_q_R1_3*plant_q_R2_2;
   const double par29 = pc[62];
   const double x41 = M1_2*par29 + plant_q_R1_3*x8;
   const double plant_q_R1_1 = pc[41] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x19 = M1_2*M1_2;
   const double x20 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x18 + 2*M1_2*plant_q_R1_3*x8 - plant_q_R2_2*x20 + par29*x19;
   const double M_idet = 1.0/M_det;
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[65] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[66] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[67] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[68] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[69] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[70] * state[5];
   const double x29 = pc[9]*q1_del2 + pc[13]*q2_del2 + pc[17]*q3_del2;
   const double x33 = pc[8]*q1_del1 + pc[12]*q2_del1 + pc[16]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x42 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x31 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x30 = cos_q1_m_q2_p_q3*pc[3];
   const double x28 = cos_q1_m_q2_p_q3*plant_d3 + pc[24]*sin_q1_m_q2_p_q3;
   const double x43 = plant_l2*sin_q1_m_q2 + x28;
   const double x48 = dist_on*(pc[7] + x29*(plant_l1*sin_q1 + x43) + x33*(cos_q1*plant_l1 - x30 - x31 + x42));
   const double plant_q_A1_2 = cos_q2*pc[32] + par8*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[34] + par10*sin_q2_m_q3;
   const double q2dot = state[3];
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double q3dot = state[5];
   const double plant_q_w3 = x1 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double x6 = q1dot*q1dot;
   const double plant_q_A2_3 = cos_q3*par11 + pc[37]*sin_q3;
   const double plant_q_csum3 = -plant_q_A1_3*x6 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*x6 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = pc[4];
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[27] + pc[42]*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[30] + pc[26]*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[29] + pc[25]*sin_q1) + plant_q_Gsum2;
   const double ctrl_g = pc[5];
   const double ctrl_q_Gsum3 = ctrl_g*(cos_q1_m_q2_p_q3*pc[45] + pc[60]*sin_q1_m_q2_p_q3);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[48] + pc[44]*sin_q1_m_q2) + ctrl_q_Gsum3;
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[47] + pc[43]*sin_q1) + ctrl_q_Gsum2;
   const double q1d = ref[0], q1d_dot = ref[3];
   const double x35 = pc[18]*(-q1d_dot + q1dot) + pc[19]*(state[0] - q1d) + ref[6];
   const double q2d = ref[1], q2d_dot = ref[4];
   const double x36 = pc[20]*(-q2d_dot - x0) + pc[21]*(state[2] - q2d) + ref[7];
   const double q3d = ref[2], q3d_dot = ref[5];
   const double x37 = pc[22]*(-q3d_dot + q3dot) + pc[23]*(state[4] - q3d) + ref[8];
   const double par21 = pc[53], par22 = pc[54];
   const double ctrl_q_R2_3 = cos_q3*pc[56] + par22*sin_q3 + pc[57];
   const double ctrl_q_R1_3 = cos_q2_m_q3*par21 + ctrl_q_R2_3 + sin_q2_m_q3*pc[46];
   const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[58];
   const double par19 = pc[51];
   const double x14 = -ctrl_q_R2_3;
   const double ctrl_q_R1_2 = cos_q2*par19 + ctrl_q_R1_3 + ctrl_q_R2_2 + sin_q2*pc[49] + x14;
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[59];
   const double ctrl_q_A1_2 = cos_q2*pc[50] + par19*sin_q2;
   const double ctrl_q_A1_3 = cos_q2_m_q3*pc[52] + par21*sin_q2_m_q3;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_w3 = x1 + q3dot;
   const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
   const double ctrl_q_A2_3 = cos_q3*par22 + pc[55]*sin_q3;
   const double ctrl_q_csum3 = -ctrl_q_A1_3*x6 - ctrl_q_A2_3*ctrl_q_wsq2;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x6 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x21 = pc[6]*(ctrl_q_R1_1*q1dot + Mc1_2*q2dot + ctrl_q_R1_3*q3dot - state[6]);
   const double x49 = ctrl_q_R1_1*x35 + Mc1_2*x36 + ctrl_q_R1_3*x37 + ctrl_q_csum1 - x21;
   const double x50 = ctrl_q_Gsum1 + x49;
   const double x51 = -plant_q_Gsum1 - plant_q_csum1 + x48 + x50;
   const double x32 = x30 + x31;
   const double x44 = dist_on*(pc[11] - x29*x43 + x33*(x32 - x42));
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x22 = pc[10]*(Mc1_2*q1dot + ctrl_q_R2_2*q2dot + x14*q3dot - state[7]);
   const double cc_2 = -ctrl_q_csum2;
   const double x45 = Mc1_2*x35 + ctrl_q_R2_2*x36 + x14*x37 + cc_2 - x22;
   const double x46 = Gc_2 + x45;
   const double x47 = -G_2 - c_2 + x44 + x46;
   const double x34 = dist_on*(pc[15] + x28*x29 - x32*x33);
   const double Mc3_3 = pc[63];
   const double x23 = pc[14]*(ctrl_q_R1_3*q1dot + x14*q2dot + Mc3_3*q3dot - state[8]);
   const double x38 = ctrl_q_R1_3*x35 + x14*x36 + Mc3_3*x37 + ctrl_q_csum3 - x23;
   const double x39 = ctrl_q_Gsum3 + x38;
   const double x40 = -plant_q_Gsum3 - plant_q_csum3 + x34 + x39;
   const double M_x0_1 = M_idet*(x27*x40 + x41*x47 + x51*(plant_q_R2_2*M3_3 - x18));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x52 = -plant_q_R1_1*x8 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x40*x52 + x41*x51 + x47*(plant_q_R1_1*M3_3 - x20));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x27*x51 + x40*(plant_q_R1_1*plant_q_R2_2 - x19) + x47*x52);
   dx[5] = M_x0_3;
   const double ctrl_q_tsum3 = -ctrl_q_w3*(-ctrl_q_A1_3*q1dot - ctrl_q_A2_3*x1);
   const double ctrl_q_tsum2 = ctrl_q_tsum3 - x1*(-ctrl_q_A1_2*q1dot + ctrl_q_A2_3*ctrl_q_w3);
   const double ctrl_q_tsum1 = ctrl_q_tsum2 - q1dot*(ctrl_q_A1_2*x1 + ctrl_q_A1_3*ctrl_q_w3);
   dx[6] = ctrl_q_tsum1 + x21 + x49;
   dx[7] = -ctrl_q_tsum2 + x22 + x45;
   dx[8] = ctrl_q_tsum3 + x23 + x38;
   if (out) {
      out[0] = x50;
      out[1] = x46;
      out[2] = x39;
      out[3] = x48;
      out[4] = x44;
      out[5] = x34;
      const double x15 = x14*x14;
      const double x25 = Mc1_2*x14 - ctrl_q_R1_3*ctrl_q_R2_2;
      const double par30 = pc[64];
      const double x24 = Mc1_2*par30 + ctrl_q_R1_3*x14;
      const double x16 = Mc1_2*Mc1_2;
      const double x17 = ctrl_q_R1_3*ctrl_q_R1_3;
      const double Mc_det = ctrl_q_R1_1*ctrl_q_R2_2*Mc3_3 - ctrl_q_R1_1*x15 + 2*Mc1_2*ctrl_q_R1_3*x14 - ctrl_q_R2_2*x17 + par30*x16;
      const double Mc_idet = 1.0/Mc_det;
      const double Mc_x0_1 = Mc_idet*(x21*(ctrl_q_R2_2*Mc3_3 - x15) + x22*x24 + x23*x25);
      out[6] = Mc_x0_1;
      const double x26 = -ctrl_q_R1_1*x14 + Mc1_2*ctrl_q_R1_3;
      const double Mc_x0_2 = Mc_idet*(x21*x24 + x22*(ctrl_q_R1_1*Mc3_3 - x17) + x23*x26);
      out[7] = Mc_x0_2;
      const double Mc_x0_3 = Mc_idet*(x21*x25 + x22*x26 + x23*(ctrl_q_R1_1*ctrl_q_R2_2 - x16));
      out[8] = Mc_x0_3;
      out[9] = x21;
      out[10] = x22;
      out[11] = x23;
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
   const double M3_3 = pc[68], par11 = pc[43], cos_q3 = trig[5], sin_q3 = trig[4];
   const double plant_q_R2_3 = cos_q3*pc[45] + par11*sin_q3 + pc[46];
   const double plant_q_R2_2 = pc[47] + 2*plant_q_R2_3;
   const double x8 = -plant_q_R2_3;
   const double x18 = x8*x8;
   const double par10 = pc[42], cos_q2 = trig[3], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par10 + plant_q_R2_3 + sin_q2_m_q3*pc[35];
   const double par8 = pc[40];
   const double plant_q_R1_2 = cos_q2*par8 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[38] + x8;
   const double M1_2 = -plant_q_R1_2;
   const double x42 = M1_2*x8 - plant_q_R1_3*plant_q_R2_2;
   const double par29 = pc[69];
   const double x52 = M1_2*par29 + plant_q_R1_3*x8;
   const double plant_q_R1_1 = pc[48] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x19 = M1_2*M1_2;
   const double x20 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x18 + 2*M1_2*plant_q_R1_3*x8 - plant_q_R2_2*x20 + par29*x19;
   const double M_idet = 1.0/M_det;
   const double friction_fc1 = pc[8], x43 = pc[30], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[78] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[79] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[80] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[81] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[82] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[83] * state[5];
   const double x45 = pc[11]*q1_del2 + pc[17]*q2_del2 + pc[23]*q3_del2;
   const double x49 = pc[10]*q1_del1 + pc[16]*q2_del1 + pc[22]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x53 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x47 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x46 = cos_q1_m_q2_p_q3*pc[3];
   const double x44 = cos_q1_m_q2_p_q3*plant_d3 + pc[31]*sin_q1_m_q2_p_q3;
   const double x54 = plant_l2*sin_q1_m_q2 + x44;
   const double x57 = pc[7] + x45*(plant_l1*sin_q1 + x54) + x49*(cos_q1*plant_l1 - x46 - x47 + x53);
   const double plant_q_A1_2 = cos_q2*pc[39] + par8*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[41] + par10*sin_q2_m_q3;
   const double q2dot = state[3];
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double q3dot = state[5];
   const double plant_q_w3 = x1 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double x6 = q1dot*q1dot;
   const double plant_q_A2_3 = cos_q3*par11 + pc[44]*sin_q3;
   const double plant_q_csum3 = -plant_q_A1_3*x6 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*x6 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = pc[4];
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[34] + pc[49]*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[37] + pc[33]*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[36] + pc[32]*sin_q1) + plant_q_Gsum2;
   const double ctrl_g = pc[5];
   const double ctrl_q_Gsum3 = ctrl_g*(cos_q1_m_q2_p_q3*pc[52] + pc[67]*sin_q1_m_q2_p_q3);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*pc[55] + pc[51]*sin_q1_m_q2) + ctrl_q_Gsum3;
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*pc[54] + pc[50]*sin_q1) + ctrl_q_Gsum2;
   const double q1d = ref[0], q1d_dot = ref[3];
   const double x22 = pc[24]*(-q1d_dot + q1dot) + pc[25]*(state[0] - q1d) + ref[6];
   const double q2d = ref[1], q2d_dot = ref[4];
   const double x23 = pc[26]*(-q2d_dot - x0) + pc[27]*(state[2] - q2d) + ref[7];
   const double q3d = ref[2], q3d_dot = ref[5];
   const double x24 = pc[28]*(-q3d_dot + q3dot) + pc[29]*(state[4] - q3d) + ref[8];
   const double par21 = pc[60], par22 = pc[61];
   const double ctrl_q_R2_3 = cos_q3*pc[63] + par22*sin_q3 + pc[64];
   const double ctrl_q_R1_3 = cos_q2_m_q3*par21 + ctrl_q_R2_3 + sin_q2_m_q3*pc[53];
   const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + pc[65];
   const double par19 = pc[58];
   const double x14 = -ctrl_q_R2_3;
   const double ctrl_q_R1_2 = cos_q2*par19 + ctrl_q_R1_3 + ctrl_q_R2_2 + sin_q2*pc[56] + x14;
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + pc[66];
   const double ctrl_q_A1_2 = cos_q2*pc[57] + par19*sin_q2;
   const double ctrl_q_A1_3 = cos_q2_m_q3*pc[59] + par21*sin_q2_m_q3;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_w3 = x1 + q3dot;
   const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
   const double ctrl_q_A2_3 = cos_q3*par22 + pc[62]*sin_q3;
   const double ctrl_q_csum3 = -ctrl_q_A1_3*x6 - ctrl_q_A2_3*ctrl_q_wsq2;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x6 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x21 = pc[6]*(ctrl_q_R1_1*q1dot + Mc1_2*q2dot + ctrl_q_R1_3*q3dot - state[6]);
   const double x25 = ctrl_q_R1_1*x22 + Mc1_2*x23 + ctrl_q_R1_3*x24 + ctrl_q_csum1 - x21;
   const double x26 = ctrl_q_Gsum1 + x25;
   const double x27 = fmin(fmax(x26, pc[72]), pc[9]);
   const double x28 = -x27;
   const double x58 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x57 + pc[73]*q1dot - x28 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x43)
   ));
   const double friction_fc2 = pc[14];
   const double x48 = x46 + x47;
   const double x55 = pc[13] - x45*x54 + x49*(x48 - x53);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x29 = pc[12]*(Mc1_2*q1dot + ctrl_q_R2_2*q2dot + x14*q3dot - state[7]);
   const double cc_2 = -ctrl_q_csum2;
   const double x30 = Mc1_2*x22 + ctrl_q_R2_2*x23 + x14*x24 + cc_2 - x29;
   const double x31 = Gc_2 + x30;
   const double x32 = fmin(fmax(x31, pc[74]), pc[15]);
   const double x33 = -x32;
   const double x56 = -G_2 - c_2 + dist_on*x55 + pc[75]*q2dot - x33 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x43)
   ));
   const double friction_fc3 = pc[20];
   const double x50 = pc[19] + x44*x45 - x48*x49;
   const double Mc3_3 = pc[70];
   const double x34 = pc[18]*(ctrl_q_R1_3*q1dot + x14*q2dot + Mc3_3*q3dot - state[8]);
   const double x38 = ctrl_q_R1_3*x22 + x14*x23 + Mc3_3*x24 + ctrl_q_csum3 - x34;
   const double x39 = ctrl_q_Gsum3 + x38;
   const double x40 = fmin(fmax(x39, pc[76]), pc[21]);
   const double x41 = -x40;
   const double x51 = -plant_q_Gsum3 - plant_q_csum3 + dist_on*x50 + pc[77]*q3dot - x41 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x43)
   ));
   const double M_x0_1 = M_idet*(x42*x51 + x52*x56 + x58*(plant_q_R2_2*M3_3 - x18));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x59 = -plant_q_R1_1*x8 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x51*x59 + x52*x58 + x56*(plant_q_R1_1*M3_3 - x20));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x42*x58 + x51*(plant_q_R1_1*plant_q_R2_2 - x19) + x56*x59);
   dx[5] = M_x0_3;
   const double ctrl_q_tsum3 = -ctrl_q_w3*(-ctrl_q_A1_3*q1dot - ctrl_q_A2_3*x1);
   const double ctrl_q_tsum2 = ctrl_q_tsum3 - x1*(-ctrl_q_A1_2*q1dot + ctrl_q_A2_3*ctrl_q_w3);
   const double ctrl_q_tsum1 = ctrl_q_tsum2 - q1dot*(ctrl_q_A1_2*x1 + ctrl_q_A1_3*ctrl_q_w3);
   const double excess1 = x26 + x28;
   dx[6] = ctrl_q_tsum1 - excess1 + x21 + x25;
   const double excess2 = x31 + x33;
   dx[7] = -ctrl_q_tsum2 - excess2 + x29 + x30;
   const double excess3 = x39 + x41;
   dx[8] = ctrl_q_tsum3 - excess3 + x34 + x38;
   if (out) {
      out[0] = x27;
      out[1] = x32;
      out[2] = x40;
      out[3] = dist_on*x57;
      out[4] = dist_on*x55;
      out[5] = dist_on*x50;
      const double x15 = x14*x14;
      const double x36 = Mc1_2*x14 - ctrl_q_R1_3*ctrl_q_R2_2;
      const double par30 = pc[71];
      const double x35 = Mc1_2*par30 + ctrl_q_R1_3*x14;
      const double x16 = Mc1_2*Mc1_2;
      const double x17 = ctrl_q_R1_3*ctrl_q_R1_3;
      const double Mc_det = ctrl_q_R1_1*ctrl_q_R2_2*Mc3_3 - ctrl_q_R1_1*x15 + 2*Mc1_2*ctrl_q_R1_3*x14 - ctrl_q_R2_2*x17 + par30*x16;
      const double Mc_idet = 1.0/Mc_det;
      const double Mc_x0_1 = Mc_idet*(x21*(ctrl_q_R2_2*Mc3_3 - x15) + x29*x35 + x34*x36);
      out[6] = Mc_x0_1;
      const double x37 = -ctrl_q_R1_1*x14 + Mc1_2*ctrl_q_R1_3;
      const double Mc_x0_2 = Mc_idet*(x21*x35 + x29*(ctrl_q_R1_1*Mc3_3 - x17) + x34*x37);
      out[7] = Mc_x0_2;
      const double Mc_x0_3 = Mc_idet*(x21*x36 + x29*x37 + x34*(ctrl_q_R1_1*ctrl_q_R2_2 - x16));
      out[8] = Mc_x0_3;
      out[9] = x21;
      out[10] = x29;
      out[11] = x34;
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
   const double M3_3 = pc[62], par5 = pc[37], cos_q3 = trig[5], sin_q3 = trig[4];
   const double plant_q_R2_3 = cos_q3*pc[39] + par5*sin_q3 + pc[40];
   const double plant_q_R2_2 = pc[41] + 2*plant_q_R2_3;
   const double x5 = -plant_q_R2_3;
   const double x16 = x5*x5;
   const double par4 = pc[36], cos_q2 = trig[3], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par4 + plant_q_R2_3 + sin_q2_m_q3*pc[29];
   const double par2 = pc[34];
   const double plant_q_R1_2 = cos_q2*par2 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[32] + x5;
   const double M1_2 = -plant_q_R1_2;
   const double x28 = M1_2*x5 - plant_q_R1_3*plant_q_R2_2;
   const double par23 = pc[63];
   const double x53 = M1_2*par23 + plant_q_R1_3*x5;
   const double plant_q_R1_1 = pc[42] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x17 = M1_2*M1_2;
   const double x18 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x16 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x18 + par23*x17;
   const double M_idet = 1.0/M_det;
   const double cos_q1 = trig[1], sin_q1 = trig[0], plant_l1 = pc[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[72] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[73] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[74] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[75] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[76] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[77] * state[5];
   const double x30 = pc[12]*q1_del2 + pc[18]*q2_del2 + pc[24]*q3_del2;
   const double x34 = pc[11]*q1_del1 + pc[17]*q2_del1 + pc[23]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x54 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x32 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x31 = cos_q1_m_q2_p_q3*pc[3];
   const double x29 = cos_q1_m_q2_p_q3*plant_d3 + pc[25]*sin_q1_m_q2_p_q3;
   const double x55 = plant_l2*sin_q1_m_q2 + x29;
   const double x60 = dist_on*(pc[10] + x30*(plant_l1*sin_q1 + x55) + x34*(cos_q1*plant_l1 - x31 - x32 + x54));
   const double plant_q_A1_2 = cos_q2*pc[33] + par2*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[35] + par4*sin_q2_m_q3;
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = state[5];
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par5 + pc[38]*sin_q3;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = pc[4];
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[28] + pc[43]*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[31] + pc[27]*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[30] + pc[26]*sin_q1) + plant_q_Gsum2;
   const double cos_qhat1 = trig[7], sin_qhat1 = trig[6], cos_qhat2 = trig[9], sin_qhat2 = trig[8];
   const double ctrl_g = pc[5];
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double cos_qhat3 = trig[11], sin_qhat3 = trig[10];
   const double sin_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*sin_qhat3 + cos_qhat3*sin_qhat1_m_qhat2;
   const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const double ctrl_qhat_Gsum3 = ctrl_g*(cos_qhat1_m_qhat2_p_qhat3*pc[46] + pc[61]*sin_qhat1_m_qhat2_p_qhat3);
   const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*pc[49] + pc[45]*sin_qhat1_m_qhat2) + ctrl_qhat_Gsum3;
   const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*pc[48] + pc[44]*sin_qhat1) + ctrl_qhat_Gsum2;
   const double q1d_ddot = ref[6], q1d_dot = ref[3], what1 = state[7];
   const double x36 = -what1;
   const double x37 = pc[8]*(-q1d_dot - x36);
   const double q1d = ref[0];
   const double x38 = -state[6];
   const double x39 = pc[7]*(-q1d - x38);
   const double x40 = q1d_ddot - x37 - x39;
   const double q2d_ddot = ref[7], q2d_dot = ref[4], what2 = state[9];
   const double x6 = -what2;
   const double x41 = pc[14]*(-q2d_dot - x6);
   const double q2d = ref[1];
   const double x42 = -state[8];
   const double x43 = pc[13]*(-q2d - x42);
   const double x44 = q2d_ddot - x41 - x43;
   const double q3d_ddot = ref[8], q3d_dot = ref[5], what3 = state[11];
   const double x45 = -what3;
   const double x46 = pc[20]*(-q3d_dot - x45);
   const double q3d = ref[2];
   const double x47 = -state[10];
   const double x48 = pc[19]*(-q3d - x47);
   const double x49 = q3d_ddot - x46 - x48;
   const double par15 = pc[54];
   const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double par16 = pc[55];
   const double ctrl_qhat_R2_3 = cos_qhat3*pc[57] + par16*sin_qhat3 + pc[58];
   const double ctrl_qhat_R1_3 = cos_qhat2_m_qhat3*par15 + ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*pc[47];
   const double ctrl_qhat_R2_2 = 2*ctrl_qhat_R2_3 + pc[59];
   const double par13 = pc[52];
   const double x12 = -ctrl_qhat_R2_3;
   const double ctrl_qhat_R1_2 = cos_qhat2*par13 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + sin_qhat2*pc[50] + x12;
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + pc[60];
   const double ctrl_qhat_A1_2 = cos_qhat2*pc[51] + par13*sin_qhat2;
   const double ctrl_qhat_A1_3 = cos_qhat2_m_qhat3*pc[53] + par15*sin_qhat2_m_qhat3;
   const double ctrl_qhat_w2 = what1 + x6;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
   const double ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
   const double ctrl_qhat_A2_3 = cos_qhat3*par16 + pc[56]*sin_qhat3;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   const double x19 = pc[9]*(ctrl_qhat_R1_1*what1 + Mc1_2*what2 + ctrl_qhat_R1_3*what3 - state[12]);
   const double x61 = ctrl_qhat_R1_1*x40 + Mc1_2*x44 + ctrl_qhat_R1_3*x49 + ctrl_qhat_csum1 - x19;
   const double x62 = ctrl_qhat_Gsum1 + x61;
   const double x63 = -plant_q_Gsum1 - plant_q_csum1 + x60 + x62;
   const double x33 = x31 + x32;
   const double x56 = dist_on*(pc[16] - x30*x55 + x34*(x33 - x54));
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   const double x20 = pc[15]*(Mc1_2*what1 + ctrl_qhat_R2_2*what2 + x12*what3 - state[13]);
   const double cc_2 = -ctrl_qhat_csum2;
   const double x57 = Mc1_2*x40 + ctrl_qhat_R2_2*x44 + x12*x49 + cc_2 - x20;
   const double x58 = Gc_2 + x57;
   const double x59 = -G_2 - c_2 + x56 + x58;
   const double x35 = dist_on*(pc[22] + x29*x30 - x33*x34);
   const double Mc3_3 = pc[64];
   const double x21 = pc[21]*(ctrl_qhat_R1_3*what1 + x12*what2 + Mc3_3*what3 - state[14]);
   const double x50 = ctrl_qhat_R1_3*x40 + x12*x44 + Mc3_3*x49 + ctrl_qhat_csum3 - x21;
   const double x51 = ctrl_qhat_Gsum3 + x50;
   const double x52 = -plant_q_Gsum3 - plant_q_csum3 + x35 + x51;
   const double M_x0_1 = M_idet*(x28*x52 + x53*x59 + x63*(plant_q_R2_2*M3_3 - x16));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x64 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x52*x64 + x53*x63 + x59*(plant_q_R1_1*M3_3 - x18));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x28*x63 + x52*(plant_q_R1_1*plant_q_R2_2 - x17) + x59*x64);
   dx[5] = M_x0_3;
   const double x65 = -state[0] - x38;
   dx[6] = pc[66]*x65 - x36;
   const double hgo_uses_tauhat = pc[6], par24 = pc[65];
   const double x14 = Mc1_2*Mc1_2;
   const double x15 = ctrl_qhat_R1_3*ctrl_qhat_R1_3;
   const double x13 = x12*x12;
   const double Mc_det = ctrl_qhat_R1_1*ctrl_qhat_R2_2*Mc3_3 - ctrl_qhat_R1_1*x13 + 2*Mc1_2*ctrl_qhat_R1_3*x12 - ctrl_qhat_R2_2*x15 + par24*x14;
   const double Mc_idet = 1.0/Mc_det;
   const double x23 = Mc1_2*x12 - ctrl_qhat_R1_3*ctrl_qhat_R2_2;
   const double x22 = Mc1_2*par24 + ctrl_qhat_R1_3*x12;
   const double x24 = x19*(ctrl_qhat_R2_2*Mc3_3 - x13) + x20*x22 + x21*x23;
   const double Mc_x0_1 = Mc_idet*x24;
   const double Mc_x1_1 = -Mc_idet*x24;
   dx[7] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + pc[67]*x65 + q1d_ddot - x37 - x39;
   const double x66 = -state[2] - x42;
   dx[8] = pc[68]*x66 - x6;
   const double x25 = -ctrl_qhat_R1_1*x12 + Mc1_2*ctrl_qhat_R1_3;
   const double x26 = x19*x22 + x20*(ctrl_qhat_R1_1*Mc3_3 - x15) + x21*x25;
   const double Mc_x0_2 = Mc_idet*x26;
   const double Mc_x1_2 = -Mc_idet*x26;
   dx[9] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + pc[69]*x66 + q2d_ddot - x41 - x43;
   const double x67 = -state[4] - x47;
   dx[10] = pc[70]*x67 - x45;
   const double x27 = x19*x23 + x20*x25 + x21*(ctrl_qhat_R1_1*ctrl_qhat_R2_2 - x14);
   const double Mc_x0_3 = Mc_idet*x27;
   const double Mc_x1_3 = -Mc_idet*x27;
   dx[11] = Mc_x0_3*hgo_uses_tauhat + Mc_x1_3 + pc[71]*x67 + q3d_ddot - x46 - x48;
   const double ctrl_qhat_tsum3 = -ctrl_qhat_w3*(-ctrl_qhat_A1_3*what1 - ctrl_qhat_A2_3*ctrl_qhat_w2);
   const double ctrl_qhat_tsum2 = ctrl_qhat_tsum3 - ctrl_qhat_w2*(-ctrl_qhat_A1_2*what1 + ctrl_qhat_A2_3*ctrl_qhat_w3);
   const double ctrl_qhat_tsum1 = ctrl_qhat_tsum2 - what1*(ctrl_qhat_A1_2*ctrl_qhat_w2 + ctrl_qhat_A1_3*ctrl_qhat_w3);
   dx[12] = ctrl_qhat_tsum1 + x19 + x61;
   dx[13] = -ctrl_qhat_tsum2 + x20 + x57;
   dx[14] = ctrl_qhat_tsum3 + x21 + x50;
   if (out) {
      out[0] = x62;
      out[1] = x58;
      out[2] = x51;
      out[3] = x60;
      out[4] = x56;
      out[5] = x35;
      out[6] = Mc_x0_1;
      out[7] = Mc_x0_2;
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
   const double M3_3 = pc[69], par5 = pc[44], cos_q3 = trig[5], sin_q3 = trig[4];
   const double plant_q_R2_3 = cos_q3*pc[46] + par5*sin_q3 + pc[47];
   const double plant_q_R2_2 = pc[48] + 2*plant_q_R2_3;
   const double x5 = -plant_q_R2_3;
   const double x16 = x5*x5;
   const double par4 = pc[43], cos_q2 = trig[3], sin_q2 = trig[2];
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par4 + plant_q_R2_3 + sin_q2_m_q3*pc[36];
   const double par2 = pc[41];
   const double plant_q_R1_2 = cos_q2*par2 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*pc[39] + x5;
   const double M1_2 = -plant_q_R1_2;
   const double x54 = M1_2*x5 - plant_q_R1_3*plant_q_R2_2;
   const double par23 = pc[70];
   const double x64 = M1_2*par23 + plant_q_R1_3*x5;
   const double plant_q_R1_1 = pc[49] + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x17 = M1_2*M1_2;
   const double x18 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x16 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x18 + par23*x17;
   const double M_idet = 1.0/M_det;
   const double friction_fc1 = pc[11], x55 = pc[31], plant_l1 = pc[0], cos_q1 = trig[1], sin_q1 = trig[0];
   const double q1_del1 = qdel ? qdel[0] : state[0] - pc[85] * state[1];
   const double q1_del2 = qdel ? qdel[1] : state[0] - pc[86] * state[1];
   const double q2_del1 = qdel ? qdel[2] : state[2] - pc[87] * state[3];
   const double q2_del2 = qdel ? qdel[3] : state[2] - pc[88] * state[3];
   const double q3_del1 = qdel ? qdel[4] : state[4] - pc[89] * state[5];
   const double q3_del2 = qdel ? qdel[5] : state[4] - pc[90] * state[5];
   const double x57 = pc[14]*q1_del2 + pc[22]*q2_del2 + pc[30]*q3_del2;
   const double x61 = pc[13]*q1_del1 + pc[21]*q2_del1 + pc[29]*q3_del1;
   const double plant_l2 = pc[1];
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x65 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = pc[2];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x59 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x58 = cos_q1_m_q2_p_q3*pc[3];
   const double x56 = cos_q1_m_q2_p_q3*plant_d3 + pc[32]*sin_q1_m_q2_p_q3;
   const double x66 = plant_l2*sin_q1_m_q2 + x56;
   const double x69 = pc[10] + x57*(plant_l1*sin_q1 + x66) + x61*(cos_q1*plant_l1 - x58 - x59 + x65);
   const double plant_q_A1_2 = cos_q2*pc[40] + par2*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*pc[42] + par4*sin_q2_m_q3;
   const double q2dot = state[3];
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = state[5];
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par5 + pc[45]*sin_q3;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = pc[4];
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*pc[35] + pc[50]*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*pc[38] + pc[34]*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*pc[37] + pc[33]*sin_q1) + plant_q_Gsum2;
   const double cos_qhat1 = trig[7], sin_qhat1 = trig[6], cos_qhat2 = trig[9], sin_qhat2 = trig[8];
   const double ctrl_g = pc[5];
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double cos_qhat3 = trig[11], sin_qhat3 = trig[10];
   const double sin_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*sin_qhat3 + cos_qhat3*sin_qhat1_m_qhat2;
   const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const double ctrl_qhat_Gsum3 = ctrl_g*(cos_qhat1_m_qhat2_p_qhat3*pc[53] + pc[68]*sin_qhat1_m_qhat2_p_qhat3);
   const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*pc[56] + pc[52]*sin_qhat1_m_qhat2) + ctrl_qhat_Gsum3;
   const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*pc[55] + pc[51]*sin_qhat1) + ctrl_qhat_Gsum2;
   const double q1d_ddot = ref[6], q1d_dot = ref[3], what1 = state[7];
   const double x20 = -what1;
   const double x21 = pc[8]*(-q1d_dot - x20);
   const double q1d = ref[0];
   const double x22 = -state[6];
   const double x23 = pc[7]*(-q1d - x22);
   const double x24 = q1d_ddot - x21 - x23;
   const double q2d_ddot = ref[7], q2d_dot = ref[4], what2 = state[9];
   const double x6 = -what2;
   const double x25 = pc[16]*(-q2d_dot - x6);
   const double q2d = ref[1];
   const double x26 = -state[8];
   const double x27 = pc[15]*(-q2d - x26);
   const double x28 = q2d_ddot - x25 - x27;
   const double q3d_ddot = ref[8], q3d_dot = ref[5], what3 = state[11];
   const double x29 = -what3;
   const double x30 = pc[24]*(-q3d_dot - x29);
   const double q3d = ref[2];
   const double x31 = -state[10];
   const double x32 = pc[23]*(-q3d - x31);
   const double x33 = q3d_ddot - x30 - x32;
   const double par15 = pc[61];
   const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double par16 = pc[62];
   const double ctrl_qhat_R2_3 = cos_qhat3*pc[64] + par16*sin_qhat3 + pc[65];
   const double ctrl_qhat_R1_3 = cos_qhat2_m_qhat3*par15 + ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*pc[54];
   const double ctrl_qhat_R2_2 = 2*ctrl_qhat_R2_3 + pc[66];
   const double par13 = pc[59];
   const double x12 = -ctrl_qhat_R2_3;
   const double ctrl_qhat_R1_2 = cos_qhat2*par13 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + sin_qhat2*pc[57] + x12;
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + pc[67];
   const double ctrl_qhat_A1_2 = cos_qhat2*pc[58] + par13*sin_qhat2;
   const double ctrl_qhat_A1_3 = cos_qhat2_m_qhat3*pc[60] + par15*sin_qhat2_m_qhat3;
   const double ctrl_qhat_w2 = what1 + x6;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
   const double ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
   const double ctrl_qhat_A2_3 = cos_qhat3*par16 + pc[63]*sin_qhat3;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   const double x19 = pc[9]*(ctrl_qhat_R1_1*what1 + Mc1_2*what2 + ctrl_qhat_R1_3*what3 - state[12]);
   const double x34 = ctrl_qhat_R1_1*x24 + Mc1_2*x28 + ctrl_qhat_R1_3*x33 + ctrl_qhat_csum1 - x19;
   const double x35 = ctrl_qhat_Gsum1 + x34;
   const double x36 = fmin(fmax(x35, pc[73]), pc[12]);
   const double x37 = -x36;
   const double x70 = -plant_q_Gsum1 - plant_q_csum1 + dist_on*x69 + pc[74]*q1dot - x37 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x55)
   ));
   const double friction_fc2 = pc[19];
   const double x60 = x58 + x59;
   const double x67 = pc[18] - x57*x66 + x61*(x60 - x65);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   const double x38 = pc[17]*(Mc1_2*what1 + ctrl_qhat_R2_2*what2 + x12*what3 - state[13]);
   const double cc_2 = -ctrl_qhat_csum2;
   const double x39 = Mc1_2*x24 + ctrl_qhat_R2_2*x28 + x12*x33 + cc_2 - x38;
   const double x40 = Gc_2 + x39;
   const double x41 = fmin(fmax(x40, pc[75]), pc[20]);
   const double x42 = -x41;
   const double x68 = -G_2 - c_2 + dist_on*x67 + pc[76]*q2dot - x42 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x55)
   ));
   const double friction_fc3 = pc[27];
   const double x62 = pc[26] + x56*x57 - x60*x61;
   const double Mc3_3 = pc[71];
   const double x43 = pc[25]*(ctrl_qhat_R1_3*what1 + x12*what2 + Mc3_3*what3 - state[14]);
   const double x50 = ctrl_qhat_R1_3*x24 + x12*x28 + Mc3_3*x33 + ctrl_qhat_csum3 - x43;
   const double x51 = ctrl_qhat_Gsum3 + x50;
   const double x52 = fmin(fmax(x51, pc[77]), pc[28]);
   const double x53 = -x52;
   const double x63 = -plant_q_Gsum3 - plant_q_csum3 + dist_on*x62 + pc[78]*q3dot - x53 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x55)
   ));
   const double M_x0_1 = M_idet*(x54*x63 + x64*x68 + x70*(plant_q_R2_2*M3_3 - x16));
   dx[1] = M_x0_1;
   dx[2] = q2dot;
   const double x71 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x63*x71 + x64*x70 + x68*(plant_q_R1_1*M3_3 - x18));
   dx[3] = M_x0_2;
   dx[4] = q3dot;
   const double M_x0_3 = M_idet*(x54*x70 + x63*(plant_q_R1_1*plant_q_R2_2 - x17) + x68*x71);
   dx[5] = M_x0_3;
   const double x75 = -state[0] - x22;
   dx[6] = pc[79]*x75 - x20;
   const double hgo_uses_tauhat = pc[6];
   const double x45 = Mc1_2*x12 - ctrl_qhat_R1_3*ctrl_qhat_R2_2;
   const double par24 = pc[72];
   const double x44 = Mc1_2*par24 + ctrl_qhat_R1_3*x12;
   const double x13 = x12*x12;
   const double x46 = ctrl_qhat_R2_2*Mc3_3 - x13;
   const double x14 = Mc1_2*Mc1_2;
   const double x15 = ctrl_qhat_R1_3*ctrl_qhat_R1_3;
   const double Mc_det = ctrl_qhat_R1_1*ctrl_qhat_R2_2*Mc3_3 - ctrl_qhat_R1_1*x13 + 2*Mc1_2*ctrl_qhat_R1_3*x12 - ctrl_qhat_R2_2*x15 + par24*x14;
   const double Mc_idet = 1.0/Mc_det;
   const double Mc_x0_1 = Mc_idet*(x19*x46 + x38*x44 + x43*x45);
   const double excess1 = x35 + x37;
   const double x74 = -excess1 - x19;
   const double excess2 = x40 + x42;
   const double x72 = -excess2 - x38;
   const double excess3 = x51 + x53;
   const double x73 = -excess3 - x43;
   const double Mc_x1_1 = Mc_idet*(x44*x72 + x45*x73 + x46*x74);
   dx[7] = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + pc[80]*x75 + q1d_ddot - x21 - x23;
   const double x76 = -state[2] - x26;
   dx[8] = pc[81]*x76 - x6;
   const double x47 = -ctrl_qhat_R1_1*x12 + Mc1_2*ctrl_qhat_R1_3;
   const double x48 = ctrl_qhat_R1_1*Mc3_3 - x15;
   const double Mc_x0_2 = Mc_idet*(x19*x44 + x38*x48 + x43*x47);
   const double Mc_x1_2 = Mc_idet*(x44*x74 + x47*x73 + x48*x72);
   dx[9] = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + pc[82]*x76 + q2d_ddot - x25 - x27;
   const double x77 = -state[4] - x31;
   dx[10] = pc[83]*x77 - x29;
   const double x49 = ctrl_qhat_R1_1*ctrl_qhat_R2_2 - x14;
   const double Mc_x0_3 = Mc_idet*(x19*x45 + x38*x47 + x43*x49);
   const double Mc_x1_3 = Mc_idet*(x45*x74 + x47*x72 + x49*x73);
   dx[11] = Mc_x0_3*hgo_uses_tauhat + Mc_x1_3 + pc[84]*x77 + q3d_ddot - x30 - x32;
   const double ctrl_qhat_tsum3 = -ctrl_qhat_w3*(-ctrl_qhat_A1_3*what1 - ctrl_qhat_A2_3*ctrl_qhat_w2);
   const double ctrl_qhat_tsum2 = ctrl_qhat_tsum3 - ctrl_qhat_w2*(-ctrl_qhat_A1_2*what1 + ctrl_qhat_A2_3*ctrl_qhat_w3);
   const double ctrl_qhat_tsum1 = ctrl_qhat_tsum2 - what1*(ctrl_qhat_A1_2*ctrl_qhat_w2 + ctrl_qhat_A1_3*ctrl_qhat_w3);
   dx[12] = ctrl_qhat_tsum1 - excess1 + x19 + x34;
   dx[13] = -ctrl_qhat_tsum2 - excess2 + x38 + x39;
   dx[14] = ctrl_qhat_tsum3 - excess3 + x43 + x50;
   if (out) {
      out[0] = x36;
      out[1] = x41;
      out[2] = x52;
      out[3] = dist_on*x69;
      out[4] = dist_on*x67;
      out[5] = dist_on*x62;
      out[6] = Mc_x0_1;
      out[7] = Mc_x0_2;
      out[8] = Mc_x0_3;
      out[9] = x19;
      out[10] = x38;
      out[11] = x43;
      out[12] = q1d;
      out[13] = q1d_dot;
      out[14] = q2d;
      out[15] = q2d_dot;
      out[16] = q3d;
      out[17] = q3d_dot;
   }
}
