/* Model exo2 (hip and knee, the paper's leg (Table 1)) of models/exo2.toml: model kernels and closed loops.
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
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_l1 = p->plant.l[0];
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double q2 = in[1];
   const double cos_q2 = cos(q2);
   const double x0 = cos_q2*plant_d2*plant_l1*plant_m2;
   const double plant_I2 = p->plant.I[1];
   const double x1 = plant_I2 + plant_m2*(plant_d2*plant_d2);
   out[0] = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x0 + x1;
   const double x2 = -x0 - x1;
   out[1] = x2;
   out[2] = x2;
   out[3] = x1;
}

/* Coriolis and centrifugal vector c(q, qdot) = C(q, qdot) qdot (eq. 1-2)
 *   in[4]: q1, qdot1, q2, qdot2
 *   out[2]: c1, c2
 */
void exo2_lagrangian_c(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_d2 = p->plant.d[1];
   const double plant_l1 = p->plant.l[0];
   const double plant_m2 = p->plant.m[1];
   const double qdot1 = in[1], qdot2 = in[3], q2 = in[2];
   const double sin_q2 = sin(q2);
   const double x0 = plant_d2*plant_l1*plant_m2*sin_q2;
   out[0] = plant_d2*plant_l1*plant_m2*sin_q2*(qdot2*qdot2) - 2*qdot1*qdot2*x0;
   out[1] = x0*(qdot1*qdot1);
}

/* gravity vector G(q) = dV/dq (eq. 1-2)
 *   in[2]: q1, q2
 *   out[2]: G1, G2
 */
void exo2_lagrangian_G(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_d1 = p->plant.d[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_g = p->plant.g;
   const double q1 = in[0];
   const double sin_q1 = sin(q1);
   const double x0 = plant_g*sin_q1;
   const double plant_d2 = p->plant.d[1];
   const double q2 = in[1];
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double x1 = plant_d2*plant_g*plant_m2*sin_q1_m_q2;
   out[0] = plant_d1*plant_m1*x0 + plant_l1*plant_m2*x0 + x1;
   out[1] = -x1;
}

/* J = d(x, y)/dq of the interaction point, row-major (eq. 6, erratum 4)
 *   in[2]: q1, q2
 *   out[4]: J11, J12, J21, J22
 */
void exo2_lagrangian_J(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   const double q1 = in[0];
   const double cos_q1 = cos(q1);
   const double plant_l2 = p->plant.l[1];
   const double q2 = in[1];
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
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double q1 = in[0];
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
   const double plant_I2 = p->plant.I[1];
   const double plant_m2 = p->plant.m[1];
   const double plant_d2 = p->plant.d[1];
   const double x3 = plant_d2*plant_d2;
   const double x4 = plant_m2*x3;
   const double x5 = plant_I2 + x4;
   const double q2 = in[2];
   const double cos_q2 = cos(q2);
   const double plant_l1 = p->plant.l[0];
   const double x0 = plant_l1*plant_m2;
   const double x1 = plant_d2*x0;
   const double x2 = cos_q2*x1;
   const double x6 = x2 + x5;
   const double qdot1 = in[1], tau2 = in[5];
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x7 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_l1*plant_l1;
   const double x9 = plant_m2*x8;
   const double x10 = x3*x8*(plant_m2*plant_m2);
   const double x11 = 1.0/(plant_I1*plant_I2 + plant_I1*x4 + plant_I2*x7 + plant_I2*x9 + x10 - x10*cos_q2*cos_q2 + x4*x7);
   const double plant_g = p->plant.g;
   const double q1 = in[0];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x12 = plant_d2*plant_g*plant_m2*sin_q1_m_q2;
   const double x13 = sin_q2*x1;
   const double x14 = x11*(tau2 + x12 - x13*qdot1*qdot1);
   const double qdot2 = in[3], tau1 = in[4];
   const double x15 = plant_g*sin_q1;
   const double x16 = x11*(-plant_d1*plant_m1*x15 + 2*plant_d2*plant_l1*plant_m2*qdot1*qdot2*sin_q2 + tau1 - x0*x15 - x12 - x13*qdot2*qdot2);
   out[0] = x14*x6 + x16*x5;
   out[1] = x14*(plant_I1 + 2*x2 + x5 + x7 + x9) + x16*x6;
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
   const double q2 = in[2];
   const double cos_q2 = cos(q2);
   const double plant_d2 = p->plant.d[1];
   const double plant_l1 = p->plant.l[0];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_l1*plant_m2;
   const double x1 = plant_d2*x0;
   const double x2 = cos_q2*x1;
   const double plant_I2 = p->plant.I[1];
   const double x3 = plant_d2*plant_d2;
   const double x4 = plant_m2*x3;
   const double x5 = plant_I2 + x4;
   const double x6 = x2 + x5;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x7 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_l1*plant_l1;
   const double x9 = plant_m2*x8;
   const double x10 = x3*x8*(plant_m2*plant_m2);
   const double x11 = 1.0/(plant_I1*plant_I2 + plant_I1*x4 + plant_I2*x7 + plant_I2*x9 + x10 - x10*cos_q2*cos_q2 + x4*x7);
   const double x12 = x11*x6;
   const double q1 = in[0];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_g = p->plant.g;
   const double x13 = plant_d2*plant_g*plant_m2;
   const double x14 = cos_q1_m_q2*x13;
   const double x15 = cos_q1*plant_g;
   const double x16 = plant_d1*plant_m1;
   const double x17 = -x0*x15 - x14 - x15*x16;
   const double x18 = x11*x5;
   out[4] = x12*x14 + x17*x18;
   const double qdot1 = in[1];
   const double x19 = sin_q2*x1;
   const double x20 = 2*x19;
   const double x21 = qdot1*x20;
   const double friction_b1 = p->friction_b[0];
   const double friction_fc1 = p->friction_fc[0];
   const double qdot2 = in[3];
   const double x22 = -qdot2*x20;
   const double x23 = friction_fc1 == 0;
   const double friction_eps = p->friction_eps;
   const double x24 = 1.0/friction_eps;
   const double x25 = tanh(qdot1*x24);
   const double x26 = -friction_b1 - x22 - ((x23) ? (
      0
   )
   : (
      friction_fc1*x24*(1 - (x25*x25))
   ));
   out[5] = x11*x26*x5 - x12*x21;
   const double x27 = qdot1*qdot1;
   const double friction_b2 = p->friction_b[1];
   const double friction_fc2 = p->friction_fc[1];
   const double tau2 = in[5];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x28 = sin_q1_m_q2*x13;
   const double x29 = friction_fc2 == 0;
   const double x30 = tanh(qdot2*x24);
   const double x31 = -friction_b2*qdot2 + tau2 - x19*x27 + x28 - ((x29) ? (
      0
   )
   : (
      friction_fc2*x30
   ));
   const double tau1 = in[4];
   const double x32 = plant_g*sin_q1;
   const double x33 = qdot2*qdot2;
   const double x34 = -friction_b1*qdot1 + 2*plant_d2*plant_l1*plant_m2*qdot1*qdot2*sin_q2 + tau1 - x0*x32 - x16*x32 - x19*x33 - x28 - ((x23) ? (
      0
   )
   : (
      friction_fc1*x25
   ));
   const double x35 = x19*(x12*x31 + x18*x34);
   const double x36 = -x14 - x2*x27 - x35;
   const double x37 = 2*x2;
   const double x38 = x11*(plant_I1 + x37 + x5 + x7 + x9);
   const double x39 = qdot1*qdot2*x37 + x14 - x19*(x12*x34 + x31*x38) - x2*x33 + 2*x35;
   out[6] = x12*x36 + x18*x39;
   const double x40 = x21 + x22;
   const double x41 = -friction_b2 - ((x29) ? (
      0
   )
   : (
      friction_fc2*x24*(1 - (x30*x30))
   ));
   out[7] = x12*x41 + x18*x40;
   out[8] = 0;
   out[9] = 0;
   out[10] = 0;
   out[11] = 1;
   out[12] = x12*x17 + x14*x38;
   out[13] = x11*x26*x6 - x21*x38;
   out[14] = x12*x39 + x36*x38;
   out[15] = x12*x40 + x38*x41;
   out[16] = 0;
   out[17] = 0;
   out[18] = x18;
   out[19] = x12;
   out[20] = 0;
   out[21] = 0;
   out[22] = x12;
   out[23] = x38;
}

/* d tau_d/dx, n x 2n row-major, of J^T F + tau_load, F with the Taylor delay (eq. 6-9); the loops scale it by dist_on
 *   in[4]: q1, qdot1, q2, qdot2
 *   out[8]: Dtau_d11, Dtau_d12, Dtau_d13, Dtau_d14, Dtau_d21, Dtau_d22, Dtau_d23, Dtau_d24
 */
void exo2_lagrangian_tau_d_jacobian(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   const double q1 = in[0];
   const double cos_q1 = cos(q1);
   const double plant_l2 = p->plant.l[1];
   const double q2 = in[2];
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
   const double k22 = p->k[1][1];
   const double qdot1 = in[1], qdot2 = in[3];
   const double r12 = p->r[0][1], r22 = p->r[1][1];
   const double x6 = k12*(q1 - qdot1*r12) + k22*(q2 - qdot2*r22);
   const double k21 = p->k[1][0];
   const double r11 = p->r[0][0], r21 = p->r[1][0];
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
   const double plant_d2 = p->plant.d[1];
   const double plant_l1 = p->plant.l[0];
   const double plant_m2 = p->plant.m[1];
   const double y2 = in[5], q2 = in[2];
   const double sin_q2 = sin(q2);
   const double y1 = in[4];
   const double x0 = plant_l1*plant_m2;
   const double x1 = plant_d2*x0;
   const double x2 = sin_q2*x1;
   const double x3 = x2*y1;
   out[1] = plant_d2*plant_l1*plant_m2*sin_q2*y2 - 2*x3;
   out[2] = 0;
   out[3] = x3;
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double plant_g = p->plant.g;
   const double q1 = in[0];
   const double cos_q1 = cos(q1);
   const double x4 = cos_q1*plant_g;
   const double sin_q1 = sin(q1);
   const double cos_q2 = cos(q2);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x5 = cos_q1_m_q2*plant_d2*plant_g*plant_m2;
   out[4] = -plant_d1*plant_m1*x4 - x0*x4 - x5;
   out[5] = 0;
   out[6] = x5;
   out[7] = 0;
   out[8] = x5;
   const double qdot2 = in[3], qdot1 = in[1];
   const double x6 = qdot1*x2;
   out[9] = plant_d2*plant_l1*plant_m2*qdot2*sin_q2 - 2*x6;
   out[10] = qdot1*(cos_q2*plant_d2*plant_l1*plant_m2*qdot2 - cos_q2*qdot1*x1) - x5;
   out[11] = x6;
}

/* inertia matrix M(q), row-major (eq. 1-2)
 *   in[2]: q1, q2
 *   out[4]: M11, M12, M21, M22
 */
void exo2_paper_M(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_l1 = p->plant.l[0];
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double q2 = in[1];
   const double cos_q2 = cos(q2);
   const double x0 = cos_q2*plant_d2*plant_l1*plant_m2;
   const double plant_I2 = p->plant.I[1];
   const double x1 = plant_I2 + plant_m2*(plant_d2*plant_d2);
   out[0] = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x0 + x1;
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
   const double plant_d2 = p->plant.d[1];
   const double plant_l1 = p->plant.l[0];
   const double plant_m2 = p->plant.m[1];
   const double qdot1 = in[1], qdot2 = in[3], q2 = in[2];
   const double sin_q2 = sin(q2);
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
   const double plant_d1 = p->plant.d[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_g = p->plant.g;
   const double q1 = in[0];
   const double sin_q1 = sin(q1);
   const double x0 = plant_g*sin_q1;
   const double plant_d2 = p->plant.d[1];
   const double q2 = in[1];
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double x1 = plant_d2*plant_g*plant_m2*sin_q1_m_q2;
   out[0] = plant_d1*plant_m1*x0 + plant_l1*plant_m2*x0 + x1;
   out[1] = x1;
}

/* J = d(x, y)/dq of the interaction point, row-major (eq. 6, erratum 4)
 *   in[2]: q1, q2
 *   out[4]: J11, J12, J21, J22
 */
void exo2_paper_J(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   const double q1 = in[0];
   const double cos_q1 = cos(q1);
   const double plant_l2 = p->plant.l[1];
   const double q2 = in[1];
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
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double q1 = in[0];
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
   const double plant_I2 = p->plant.I[1];
   const double plant_m2 = p->plant.m[1];
   const double plant_d2 = p->plant.d[1];
   const double x3 = plant_d2*plant_d2;
   const double x4 = plant_m2*x3;
   const double x5 = plant_I2 + x4;
   const double q2 = in[2];
   const double cos_q2 = cos(q2);
   const double plant_l1 = p->plant.l[0];
   const double x0 = plant_l1*plant_m2;
   const double x1 = plant_d2*x0;
   const double x2 = cos_q2*x1;
   const double x6 = -x2 - x5;
   const double qdot1 = in[1], tau2 = in[5];
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x7 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_l1*plant_l1;
   const double x9 = plant_m2*x8;
   const double x10 = x3*x8*(plant_m2*plant_m2);
   const double x11 = 1.0/(plant_I1*plant_I2 + plant_I1*x4 + plant_I2*x7 + plant_I2*x9 + x10 - x10*cos_q2*cos_q2 + x4*x7);
   const double plant_g = p->plant.g;
   const double q1 = in[0];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x12 = plant_d2*plant_g*plant_m2*sin_q1_m_q2;
   const double x13 = sin_q2*x1;
   const double x14 = x11*(tau2 - x12 - x13*qdot1*qdot1);
   const double qdot2 = in[3], tau1 = in[4];
   const double x15 = plant_g*sin_q1;
   const double x16 = x11*(-plant_d1*plant_m1*x15 + 2*plant_d2*plant_l1*plant_m2*qdot1*qdot2*sin_q2 + tau1 - x0*x15 - x12 - x13*qdot2*qdot2);
   out[0] = x14*x6 + x16*x5;
   out[1] = x14*(plant_I1 + 2*x2 + x5 + x7 + x9) + x16*x6;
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
   const double plant_I2 = p->plant.I[1];
   const double plant_m2 = p->plant.m[1];
   const double plant_d2 = p->plant.d[1];
   const double x3 = plant_d2*plant_d2;
   const double x4 = plant_m2*x3;
   const double x5 = plant_I2 + x4;
   const double plant_I1 = p->plant.I[0];
   const double q2 = in[2];
   const double cos_q2 = cos(q2);
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x7 = plant_m1*(plant_d1*plant_d1);
   const double plant_l1 = p->plant.l[0];
   const double x8 = plant_l1*plant_l1;
   const double x9 = plant_m2*x8;
   const double x10 = x3*x8*(plant_m2*plant_m2);
   const double x11 = 1.0/(plant_I1*plant_I2 + plant_I1*x4 + plant_I2*x7 + plant_I2*x9 + x10 - x10*cos_q2*cos_q2 + x4*x7);
   const double x0 = plant_l1*plant_m2;
   const double x1 = plant_d2*x0;
   const double x2 = cos_q2*x1;
   const double x6 = -x2 - x5;
   const double x12 = x11*x6;
   const double q1 = in[0];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double plant_g = p->plant.g;
   const double x13 = plant_d2*plant_g*plant_m2;
   const double x14 = cos_q1_m_q2*x13;
   const double x15 = cos_q1*plant_g;
   const double x16 = plant_d1*plant_m1;
   const double x17 = -x0*x15 - x14 - x15*x16;
   out[4] = x11*x17*x5 - x12*x14;
   const double qdot1 = in[1];
   const double x18 = sin_q2*x1;
   const double x19 = 2*x18;
   const double x20 = qdot1*x19;
   const double friction_b1 = p->friction_b[0];
   const double friction_fc1 = p->friction_fc[0];
   const double qdot2 = in[3];
   const double x21 = -qdot2*x19;
   const double x22 = friction_fc1 == 0;
   const double friction_eps = p->friction_eps;
   const double x23 = 1.0/friction_eps;
   const double x24 = tanh(qdot1*x23);
   const double x25 = -friction_b1 - x21 - ((x22) ? (
      0
   )
   : (
      friction_fc1*x23*(1 - (x24*x24))
   ));
   out[5] = x11*x25*x5 - x12*x20;
   const double x34 = x11*x5;
   const double x26 = qdot1*qdot1;
   const double friction_b2 = p->friction_b[1];
   const double friction_fc2 = p->friction_fc[1];
   const double tau2 = in[5];
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x27 = sin_q1_m_q2*x13;
   const double x28 = friction_fc2 == 0;
   const double x29 = tanh(qdot2*x23);
   const double x30 = -friction_b2*qdot2 + tau2 - x18*x26 - x27 - ((x28) ? (
      0
   )
   : (
      friction_fc2*x29
   ));
   const double tau1 = in[4];
   const double x31 = plant_g*sin_q1;
   const double x32 = qdot2*qdot2;
   const double x33 = -friction_b1*qdot1 + 2*plant_d2*plant_l1*plant_m2*qdot1*qdot2*sin_q2 + tau1 - x0*x31 - x16*x31 - x18*x32 - x27 - ((x22) ? (
      0
   )
   : (
      friction_fc1*x24
   ));
   const double x35 = x18*(x12*x30 + x33*x34);
   const double x36 = x14 - x2*x26 + x35;
   const double x37 = 2*x2;
   const double x38 = x11*(plant_I1 + x37 + x5 + x7 + x9);
   const double x39 = qdot1*qdot2*x37 + x14 + x18*(x12*x33 + x30*x38) - x2*x32 + 2*x35;
   out[6] = x12*x36 + x34*x39;
   const double x40 = x20 + x21;
   const double x41 = -friction_b2 - ((x28) ? (
      0
   )
   : (
      friction_fc2*x23*(1 - (x29*x29))
   ));
   out[7] = x12*x41 + x34*x40;
   out[8] = 0;
   out[9] = 0;
   out[10] = 0;
   out[11] = 1;
   out[12] = x11*x17*x6 - x14*x38;
   out[13] = x11*x25*x6 - x20*x38;
   out[14] = x12*x39 + x36*x38;
   out[15] = x12*x40 + x38*x41;
   out[16] = 0;
   out[17] = 0;
   out[18] = x34;
   out[19] = x12;
   out[20] = 0;
   out[21] = 0;
   out[22] = x12;
   out[23] = x38;
}

/* d tau_d/dx, n x 2n row-major, of J^T F + tau_load, F with the Taylor delay (eq. 6-9); the loops scale it by dist_on
 *   in[4]: q1, qdot1, q2, qdot2
 *   out[8]: Dtau_d11, Dtau_d12, Dtau_d13, Dtau_d14, Dtau_d21, Dtau_d22, Dtau_d23, Dtau_d24
 */
void exo2_paper_tau_d_jacobian(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   const double q1 = in[0];
   const double cos_q1 = cos(q1);
   const double plant_l2 = p->plant.l[1];
   const double q2 = in[2];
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
   const double k22 = p->k[1][1];
   const double qdot1 = in[1], qdot2 = in[3];
   const double r12 = p->r[0][1], r22 = p->r[1][1];
   const double x6 = k12*(q1 - qdot1*r12) + k22*(q2 - qdot2*r22);
   const double k21 = p->k[1][0];
   const double r11 = p->r[0][0], r21 = p->r[1][0];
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
   const double y2 = in[5], q2 = in[2];
   const double sin_q2 = sin(q2);
   const double plant_d2 = p->plant.d[1];
   const double plant_l1 = p->plant.l[0];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_l1*plant_m2;
   const double x1 = plant_d2*x0;
   const double x2 = sin_q2*x1;
   const double y1 = in[4];
   const double x3 = x2*y1;
   out[1] = -x2*y2 - 2*x3;
   out[2] = 0;
   out[3] = -x3;
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double plant_g = p->plant.g;
   const double q1 = in[0];
   const double cos_q1 = cos(q1);
   const double x4 = cos_q1*plant_g;
   const double sin_q1 = sin(q1);
   const double cos_q2 = cos(q2);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x5 = cos_q1_m_q2*plant_d2*plant_g*plant_m2;
   out[4] = -plant_d1*plant_m1*x4 - x0*x4 - x5;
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

/* The parameter-only values of exo2_passive_lagrangian (derive/constants.py), once per parameter
 * set into c[21], which the closed loop reads as its params. c NULL: the count only. */
int exo2_passive_lagrangian_constants(const void * params, double * c)
{
   if (!c)
      return 21;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double tau_load1 = p->tau_load[0];
   c[2] = tau_load1;
   const double k11 = p->k[0][0];
   c[3] = k11;
   const double k12 = p->k[0][1];
   c[4] = k12;
   const double tau_load2 = p->tau_load[1];
   c[5] = tau_load2;
   const double k21 = p->k[1][0];
   c[6] = k21;
   const double k22 = p->k[1][1];
   c[7] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[8] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[9] = x4;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par0 = -x9;
   c[10] = par0;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par1 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[11] = par1;
   const double plant_g = p->plant.g;
   const double x13 = plant_g*plant_m2;
   const double par2 = plant_d2*x13;
   c[12] = par2;
   const double par3 = -x13;
   c[13] = par3;
   const double par4 = -plant_d1*plant_g*plant_m1;
   c[14] = par4;
   const double par5 = 2*plant_d2*plant_l1*plant_m2;
   c[15] = par5;
   const double par6 = plant_I1 + x4 + x6 + x8;
   c[16] = par6;
   c[17] = p->r[0][0];
   c[18] = p->r[0][1];
   c[19] = p->r[1][0];
   c[20] = p->r[1][1];
   return 21;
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
   const double x4 = pc[9], x0 = pc[8];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = x1 + x4;
   const double par0 = pc[10], par1 = pc[11];
   const double x10 = 1.0/(par0*(cos_q2*cos_q2) + par1);
   const double sin_q2 = trig[2];
   const double x11 = sin_q2*x0;
   const double par2 = pc[12];
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x14 = par2*x12;
   const double tau_load2 = pc[5], k11 = pc[3], k21 = pc[6];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[17] * state[1];
      q1_del2 = state[0] - pc[18] * state[1];
      q2_del1 = state[2] - pc[19] * state[3];
      q2_del2 = state[2] - pc[20] * state[3];
   }
   const double x15 = k11*q1_del1 + k21*q2_del1;
   const double plant_l2 = pc[1];
   const double x16 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[4], k22 = pc[7];
   const double x17 = k12*q1_del2 + k22*q2_del2;
   const double x18 = plant_l2*x12;
   const double x19 = dist_on*(tau_load2 - x15*x16 - x17*x18);
   const double x20 = x10*(-x11*q1dot*q1dot + x14 + x19);
   const double par3 = pc[13], par4 = pc[14], par5 = pc[15], plant_l1 = pc[0];
   const double q2dot = state[3];
   const double x21 = plant_l1*sin_q1;
   const double tau_load1 = pc[2];
   const double x22 = tau_load1 + x15*(cos_q1*plant_l1 + x16) + x17*(x18 + x21);
   const double x23 = x10*(dist_on*x22 + par3*x21 + par4*sin_q1 + par5*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x14);
   dx[1] = x20*x5 + x23*x4;
   dx[2] = q2dot;
   const double par6 = pc[16];
   dx[3] = x20*(par6 + 2*x1) + x23*x5;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = dist_on*x22;
      out[3] = x19;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      const double q1d = ref[0];
      out[8] = q1d;
      const double q1d_dot = ref[2];
      out[9] = q1d_dot;
      const double q2d = ref[1];
      out[10] = q2d;
      const double q2d_dot = ref[3];
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_passive_lagrangian_x (derive/constants.py), once per parameter
 * set into c[26], which the closed loop reads as its params. c NULL: the count only. */
int exo2_passive_lagrangian_x_constants(const void * params, double * c)
{
   if (!c)
      return 26;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double tau_load1 = p->tau_load[0];
   c[2] = tau_load1;
   const double friction_fc1 = p->friction_fc[0];
   c[3] = friction_fc1;
   const double k11 = p->k[0][0];
   c[4] = k11;
   const double k12 = p->k[0][1];
   c[5] = k12;
   const double tau_load2 = p->tau_load[1];
   c[6] = tau_load2;
   const double friction_fc2 = p->friction_fc[1];
   c[7] = friction_fc2;
   const double k21 = p->k[1][0];
   c[8] = k21;
   const double k22 = p->k[1][1];
   c[9] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[10] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[11] = x4;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par0 = -x9;
   c[12] = par0;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par1 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[13] = par1;
   const double plant_g = p->plant.g;
   const double x13 = plant_g*plant_m2;
   const double par2 = plant_d2*x13;
   c[14] = par2;
   const double friction_eps = p->friction_eps;
   const double x15 = 1.0/friction_eps;
   c[15] = x15;
   const double friction_b2 = p->friction_b[1];
   const double par3 = -friction_b2;
   c[16] = par3;
   const double friction_b1 = p->friction_b[0];
   const double par4 = -friction_b1;
   c[17] = par4;
   const double par5 = -x13;
   c[18] = par5;
   const double par6 = -plant_d1*plant_g*plant_m1;
   c[19] = par6;
   const double par7 = 2*plant_d2*plant_l1*plant_m2;
   c[20] = par7;
   const double par8 = plant_I1 + x4 + x6 + x8;
   c[21] = par8;
   c[22] = p->r[0][0];
   c[23] = p->r[0][1];
   c[24] = p->r[1][0];
   c[25] = p->r[1][1];
   return 26;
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
   const double x4 = pc[11], x0 = pc[10];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = x1 + x4;
   const double friction_fc2 = pc[7], par3 = pc[16], x15 = pc[15], par0 = pc[12], par1 = pc[13];
   const double q2dot = state[3];
   const double x10 = 1.0/(par0*(cos_q2*cos_q2) + par1);
   const double sin_q2 = trig[2];
   const double x11 = sin_q2*x0;
   const double par2 = pc[14];
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x14 = par2*x12;
   const double tau_load2 = pc[6], k11 = pc[4], k21 = pc[8];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[22] * state[1];
      q1_del2 = state[0] - pc[23] * state[1];
      q2_del1 = state[2] - pc[24] * state[3];
      q2_del2 = state[2] - pc[25] * state[3];
   }
   const double x16 = k11*q1_del1 + k21*q2_del1;
   const double plant_l2 = pc[1];
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[5], k22 = pc[9];
   const double x18 = k12*q1_del2 + k22*q2_del2;
   const double x19 = plant_l2*x12;
   const double x20 = tau_load2 - x16*x17 - x18*x19;
   const double x21 = x10*(dist_on*x20 + par3*q2dot - x11*q1dot*q1dot + x14 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double friction_fc1 = pc[3], par4 = pc[17], par5 = pc[18], par6 = pc[19], par7 = pc[20];
   const double plant_l1 = pc[0];
   const double x22 = plant_l1*sin_q1;
   const double tau_load1 = pc[2];
   const double x23 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x22);
   const double x24 = x10*(dist_on*x23 + par4*q1dot + par5*x22 + par6*sin_q1 + par7*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x14 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   dx[1] = x21*x5 + x24*x4;
   dx[2] = q2dot;
   const double par8 = pc[21];
   dx[3] = x21*(par8 + 2*x1) + x24*x5;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = dist_on*x23;
      out[3] = dist_on*x20;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      const double q1d = ref[0];
      out[8] = q1d;
      const double q1d_dot = ref[2];
      out[9] = q1d_dot;
      const double q2d = ref[1];
      out[10] = q2d;
      const double q2d_dot = ref[3];
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_passive_paper (derive/constants.py), once per parameter
 * set into c[22], which the closed loop reads as its params. c NULL: the count only. */
int exo2_passive_paper_constants(const void * params, double * c)
{
   if (!c)
      return 22;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double tau_load1 = p->tau_load[0];
   c[2] = tau_load1;
   const double k11 = p->k[0][0];
   c[3] = k11;
   const double k12 = p->k[0][1];
   c[4] = k12;
   const double tau_load2 = p->tau_load[1];
   c[5] = tau_load2;
   const double k21 = p->k[1][0];
   c[6] = k21;
   const double k22 = p->k[1][1];
   c[7] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[8] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[9] = x4;
   const double par0 = -x4;
   c[10] = par0;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par1 = -x9;
   c[11] = par1;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par2 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[12] = par2;
   const double plant_g = p->plant.g;
   const double x13 = plant_g*plant_m2;
   const double par3 = plant_d2*x13;
   c[13] = par3;
   const double par4 = -x13;
   c[14] = par4;
   const double par5 = -plant_d1*plant_g*plant_m1;
   c[15] = par5;
   const double par6 = 2*plant_d2*plant_l1*plant_m2;
   c[16] = par6;
   const double par7 = plant_I1 + x4 + x6 + x8;
   c[17] = par7;
   c[18] = p->r[0][0];
   c[19] = p->r[0][1];
   c[20] = p->r[1][0];
   c[21] = p->r[1][1];
   return 22;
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
   const double x4 = pc[9], par0 = pc[10], x0 = pc[8];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = par0 - x1;
   const double par1 = pc[11], par2 = pc[12];
   const double x10 = 1.0/(par1*(cos_q2*cos_q2) + par2);
   const double sin_q2 = trig[2];
   const double x11 = sin_q2*x0;
   const double par3 = pc[13];
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x14 = par3*x12;
   const double tau_load2 = pc[5], k11 = pc[3], k21 = pc[6];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[18] * state[1];
      q1_del2 = state[0] - pc[19] * state[1];
      q2_del1 = state[2] - pc[20] * state[3];
      q2_del2 = state[2] - pc[21] * state[3];
   }
   const double x15 = k11*q1_del1 + k21*q2_del1;
   const double plant_l2 = pc[1];
   const double x16 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[4], k22 = pc[7];
   const double x17 = k12*q1_del2 + k22*q2_del2;
   const double x18 = plant_l2*x12;
   const double x19 = tau_load2 - x15*x16 - x17*x18;
   const double x20 = x10*(dist_on*x19 - x11*q1dot*q1dot - x14);
   const double par4 = pc[14], par5 = pc[15], par6 = pc[16], plant_l1 = pc[0];
   const double q2dot = state[3];
   const double x21 = plant_l1*sin_q1;
   const double tau_load1 = pc[2];
   const double x22 = tau_load1 + x15*(cos_q1*plant_l1 + x16) + x17*(x18 + x21);
   const double x23 = x10*(dist_on*x22 + par4*x21 + par5*sin_q1 + par6*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x14);
   dx[1] = x20*x5 + x23*x4;
   dx[2] = q2dot;
   const double par7 = pc[17];
   dx[3] = x20*(par7 + 2*x1) + x23*x5;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = dist_on*x22;
      out[3] = dist_on*x19;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      const double q1d = ref[0];
      out[8] = q1d;
      const double q1d_dot = ref[2];
      out[9] = q1d_dot;
      const double q2d = ref[1];
      out[10] = q2d;
      const double q2d_dot = ref[3];
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_passive_paper_x (derive/constants.py), once per parameter
 * set into c[27], which the closed loop reads as its params. c NULL: the count only. */
int exo2_passive_paper_x_constants(const void * params, double * c)
{
   if (!c)
      return 27;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double tau_load1 = p->tau_load[0];
   c[2] = tau_load1;
   const double friction_fc1 = p->friction_fc[0];
   c[3] = friction_fc1;
   const double k11 = p->k[0][0];
   c[4] = k11;
   const double k12 = p->k[0][1];
   c[5] = k12;
   const double tau_load2 = p->tau_load[1];
   c[6] = tau_load2;
   const double friction_fc2 = p->friction_fc[1];
   c[7] = friction_fc2;
   const double k21 = p->k[1][0];
   c[8] = k21;
   const double k22 = p->k[1][1];
   c[9] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[10] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[11] = x4;
   const double par0 = -x4;
   c[12] = par0;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par1 = -x9;
   c[13] = par1;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par2 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[14] = par2;
   const double plant_g = p->plant.g;
   const double x13 = plant_g*plant_m2;
   const double par3 = plant_d2*x13;
   c[15] = par3;
   const double friction_eps = p->friction_eps;
   const double x15 = 1.0/friction_eps;
   c[16] = x15;
   const double friction_b2 = p->friction_b[1];
   const double par4 = -friction_b2;
   c[17] = par4;
   const double friction_b1 = p->friction_b[0];
   const double par5 = -friction_b1;
   c[18] = par5;
   const double par6 = -x13;
   c[19] = par6;
   const double par7 = -plant_d1*plant_g*plant_m1;
   c[20] = par7;
   const double par8 = 2*plant_d2*plant_l1*plant_m2;
   c[21] = par8;
   const double par9 = plant_I1 + x4 + x6 + x8;
   c[22] = par9;
   c[23] = p->r[0][0];
   c[24] = p->r[0][1];
   c[25] = p->r[1][0];
   c[26] = p->r[1][1];
   return 27;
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
   const double x4 = pc[11], par0 = pc[12], x0 = pc[10];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = par0 - x1;
   const double friction_fc2 = pc[7], par4 = pc[17], x15 = pc[16], par1 = pc[13], par2 = pc[14];
   const double q2dot = state[3];
   const double x10 = 1.0/(par1*(cos_q2*cos_q2) + par2);
   const double sin_q2 = trig[2];
   const double x11 = sin_q2*x0;
   const double par3 = pc[15];
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x14 = par3*x12;
   const double tau_load2 = pc[6], k11 = pc[4], k21 = pc[8];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[23] * state[1];
      q1_del2 = state[0] - pc[24] * state[1];
      q2_del1 = state[2] - pc[25] * state[3];
      q2_del2 = state[2] - pc[26] * state[3];
   }
   const double x16 = k11*q1_del1 + k21*q2_del1;
   const double plant_l2 = pc[1];
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[5], k22 = pc[9];
   const double x18 = k12*q1_del2 + k22*q2_del2;
   const double x19 = plant_l2*x12;
   const double x20 = tau_load2 - x16*x17 - x18*x19;
   const double x21 = x10*(dist_on*x20 + par4*q2dot - x11*q1dot*q1dot - x14 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double friction_fc1 = pc[3], par5 = pc[18], par6 = pc[19], par7 = pc[20], par8 = pc[21];
   const double plant_l1 = pc[0];
   const double x22 = plant_l1*sin_q1;
   const double tau_load1 = pc[2];
   const double x23 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x22);
   const double x24 = x10*(dist_on*x23 + par5*q1dot + par6*x22 + par7*sin_q1 + par8*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x14 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   dx[1] = x21*x5 + x24*x4;
   dx[2] = q2dot;
   const double par9 = pc[22];
   dx[3] = x21*(par9 + 2*x1) + x24*x5;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = dist_on*x23;
      out[3] = dist_on*x20;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      const double q1d = ref[0];
      out[8] = q1d;
      const double q1d_dot = ref[2];
      out[9] = q1d_dot;
      const double q2d = ref[1];
      out[10] = q2d;
      const double q2d_dot = ref[3];
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_driven_lagrangian (derive/constants.py), once per parameter
 * set into c[21], which the closed loop reads as its params. c NULL: the count only. */
int exo2_driven_lagrangian_constants(const void * params, double * c)
{
   if (!c)
      return 21;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double tau_load1 = p->tau_load[0];
   c[2] = tau_load1;
   const double k11 = p->k[0][0];
   c[3] = k11;
   const double k12 = p->k[0][1];
   c[4] = k12;
   const double tau_load2 = p->tau_load[1];
   c[5] = tau_load2;
   const double k21 = p->k[1][0];
   c[6] = k21;
   const double k22 = p->k[1][1];
   c[7] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[8] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[9] = x4;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par0 = -x9;
   c[10] = par0;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par1 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[11] = par1;
   const double plant_g = p->plant.g;
   const double x13 = plant_g*plant_m2;
   const double par2 = plant_d2*x13;
   c[12] = par2;
   const double par3 = -x13;
   c[13] = par3;
   const double par4 = -plant_d1*plant_g*plant_m1;
   c[14] = par4;
   const double par5 = 2*plant_d2*plant_l1*plant_m2;
   c[15] = par5;
   const double par6 = plant_I1 + x4 + x6 + x8;
   c[16] = par6;
   c[17] = p->r[0][0];
   c[18] = p->r[0][1];
   c[19] = p->r[1][0];
   c[20] = p->r[1][1];
   return 21;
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
   const double x4 = pc[9], x0 = pc[8];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = x1 + x4;
   const double u2 = state[5];
   const double par0 = pc[10], par1 = pc[11];
   const double x10 = 1.0/(par0*(cos_q2*cos_q2) + par1);
   const double sin_q2 = trig[2];
   const double x11 = sin_q2*x0;
   const double par2 = pc[12];
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x14 = par2*x12;
   const double tau_load2 = pc[5], k11 = pc[3], k21 = pc[6];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[17] * state[1];
      q1_del2 = state[0] - pc[18] * state[1];
      q2_del1 = state[2] - pc[19] * state[3];
      q2_del2 = state[2] - pc[20] * state[3];
   }
   const double x15 = k11*q1_del1 + k21*q2_del1;
   const double plant_l2 = pc[1];
   const double x16 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[4], k22 = pc[7];
   const double x17 = k12*q1_del2 + k22*q2_del2;
   const double x18 = plant_l2*x12;
   const double x19 = dist_on*(tau_load2 - x15*x16 - x17*x18);
   const double x20 = x10*(u2 - x11*q1dot*q1dot + x14 + x19);
   const double par3 = pc[13], par4 = pc[14], par5 = pc[15], plant_l1 = pc[0];
   const double q2dot = state[3], u1 = state[4];
   const double x21 = plant_l1*sin_q1;
   const double tau_load1 = pc[2];
   const double x22 = tau_load1 + x15*(cos_q1*plant_l1 + x16) + x17*(x18 + x21);
   const double x23 = x10*(dist_on*x22 + par3*x21 + par4*sin_q1 + par5*q1dot*q2dot*sin_q2 + u1 - x11*q2dot*q2dot - x14);
   dx[1] = x20*x5 + x23*x4;
   dx[2] = q2dot;
   const double par6 = pc[16];
   dx[3] = x20*(par6 + 2*x1) + x23*x5;
   dx[4] = 0;
   dx[5] = 0;
   if (out) {
      out[0] = u1;
      out[1] = u2;
      out[2] = dist_on*x22;
      out[3] = x19;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      const double q1d = ref[0];
      out[8] = q1d;
      const double q1d_dot = ref[2];
      out[9] = q1d_dot;
      const double q2d = ref[1];
      out[10] = q2d;
      const double q2d_dot = ref[3];
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_driven_lagrangian_x (derive/constants.py), once per parameter
 * set into c[30], which the closed loop reads as its params. c NULL: the count only. */
int exo2_driven_lagrangian_x_constants(const void * params, double * c)
{
   if (!c)
      return 30;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double tau_load1 = p->tau_load[0];
   c[2] = tau_load1;
   const double friction_fc1 = p->friction_fc[0];
   c[3] = friction_fc1;
   const double tau_max1 = p->tau_max[0];
   c[4] = tau_max1;
   const double k11 = p->k[0][0];
   c[5] = k11;
   const double k12 = p->k[0][1];
   c[6] = k12;
   const double tau_load2 = p->tau_load[1];
   c[7] = tau_load2;
   const double friction_fc2 = p->friction_fc[1];
   c[8] = friction_fc2;
   const double tau_max2 = p->tau_max[1];
   c[9] = tau_max2;
   const double k21 = p->k[1][0];
   c[10] = k21;
   const double k22 = p->k[1][1];
   c[11] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[12] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[13] = x4;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par0 = -x9;
   c[14] = par0;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par1 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[15] = par1;
   const double par2 = -tau_max2;
   c[16] = par2;
   const double plant_g = p->plant.g;
   const double x14 = plant_g*plant_m2;
   const double par3 = plant_d2*x14;
   c[17] = par3;
   const double friction_eps = p->friction_eps;
   const double x16 = 1.0/friction_eps;
   c[18] = x16;
   const double friction_b2 = p->friction_b[1];
   const double par4 = -friction_b2;
   c[19] = par4;
   const double par5 = -tau_max1;
   c[20] = par5;
   const double friction_b1 = p->friction_b[0];
   const double par6 = -friction_b1;
   c[21] = par6;
   const double par7 = -x14;
   c[22] = par7;
   const double par8 = -plant_d1*plant_g*plant_m1;
   c[23] = par8;
   const double par9 = 2*plant_d2*plant_l1*plant_m2;
   c[24] = par9;
   const double par10 = plant_I1 + x4 + x6 + x8;
   c[25] = par10;
   c[26] = p->r[0][0];
   c[27] = p->r[0][1];
   c[28] = p->r[1][0];
   c[29] = p->r[1][1];
   return 30;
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
   const double x4 = pc[13], x0 = pc[12];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = x1 + x4;
   const double friction_fc2 = pc[8], par4 = pc[19], x16 = pc[18], par0 = pc[14], par1 = pc[15];
   const double q2dot = state[3];
   const double x10 = 1.0/(par0*(cos_q2*cos_q2) + par1);
   const double par2 = pc[16], tau_max2 = pc[9];
   const double u2 = state[5];
   const double x11 = fmin(fmax(u2, par2), tau_max2);
   const double sin_q2 = trig[2];
   const double x12 = sin_q2*x0;
   const double par3 = pc[17];
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x13 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = par3*x13;
   const double tau_load2 = pc[7], k11 = pc[5], k21 = pc[10];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[26] * state[1];
      q1_del2 = state[0] - pc[27] * state[1];
      q2_del1 = state[2] - pc[28] * state[3];
      q2_del2 = state[2] - pc[29] * state[3];
   }
   const double x17 = k11*q1_del1 + k21*q2_del1;
   const double plant_l2 = pc[1];
   const double x18 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[6], k22 = pc[11];
   const double x19 = k12*q1_del2 + k22*q2_del2;
   const double x20 = plant_l2*x13;
   const double x21 = dist_on*(tau_load2 - x17*x18 - x19*x20);
   const double x22 = x10*(par4*q2dot + x11 - x12*q1dot*q1dot + x15 + x21 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x16)
   )));
   const double friction_fc1 = pc[3], par6 = pc[21], par7 = pc[22], par8 = pc[23], par9 = pc[24];
   const double plant_l1 = pc[0];
   const double x23 = plant_l1*sin_q1;
   const double par5 = pc[20], tau_max1 = pc[4];
   const double u1 = state[4];
   const double x24 = fmin(fmax(u1, par5), tau_max1);
   const double tau_load1 = pc[2];
   const double x25 = tau_load1 + x17*(cos_q1*plant_l1 + x18) + x19*(x20 + x23);
   const double x26 = x10*(dist_on*x25 + par6*q1dot + par7*x23 + par8*sin_q1 + par9*q1dot*q2dot*sin_q2 - x12*q2dot*q2dot - x15 + x24 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x16)
   )));
   dx[1] = x22*x5 + x26*x4;
   dx[2] = q2dot;
   const double par10 = pc[25];
   dx[3] = x22*(par10 + 2*x1) + x26*x5;
   dx[4] = 0;
   dx[5] = 0;
   if (out) {
      out[0] = x24;
      out[1] = x11;
      out[2] = dist_on*x25;
      out[3] = x21;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      const double q1d = ref[0];
      out[8] = q1d;
      const double q1d_dot = ref[2];
      out[9] = q1d_dot;
      const double q2d = ref[1];
      out[10] = q2d;
      const double q2d_dot = ref[3];
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_driven_paper (derive/constants.py), once per parameter
 * set into c[22], which the closed loop reads as its params. c NULL: the count only. */
int exo2_driven_paper_constants(const void * params, double * c)
{
   if (!c)
      return 22;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double tau_load1 = p->tau_load[0];
   c[2] = tau_load1;
   const double k11 = p->k[0][0];
   c[3] = k11;
   const double k12 = p->k[0][1];
   c[4] = k12;
   const double tau_load2 = p->tau_load[1];
   c[5] = tau_load2;
   const double k21 = p->k[1][0];
   c[6] = k21;
   const double k22 = p->k[1][1];
   c[7] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[8] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[9] = x4;
   const double par0 = -x4;
   c[10] = par0;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par1 = -x9;
   c[11] = par1;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par2 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[12] = par2;
   const double plant_g = p->plant.g;
   const double x13 = plant_g*plant_m2;
   const double par3 = plant_d2*x13;
   c[13] = par3;
   const double par4 = -x13;
   c[14] = par4;
   const double par5 = -plant_d1*plant_g*plant_m1;
   c[15] = par5;
   const double par6 = 2*plant_d2*plant_l1*plant_m2;
   c[16] = par6;
   const double par7 = plant_I1 + x4 + x6 + x8;
   c[17] = par7;
   c[18] = p->r[0][0];
   c[19] = p->r[0][1];
   c[20] = p->r[1][0];
   c[21] = p->r[1][1];
   return 22;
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
   const double x4 = pc[9], par0 = pc[10], x0 = pc[8];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = par0 - x1;
   const double u2 = state[5];
   const double par1 = pc[11], par2 = pc[12];
   const double x10 = 1.0/(par1*(cos_q2*cos_q2) + par2);
   const double sin_q2 = trig[2];
   const double x11 = sin_q2*x0;
   const double par3 = pc[13];
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x14 = par3*x12;
   const double tau_load2 = pc[5], k11 = pc[3], k21 = pc[6];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[18] * state[1];
      q1_del2 = state[0] - pc[19] * state[1];
      q2_del1 = state[2] - pc[20] * state[3];
      q2_del2 = state[2] - pc[21] * state[3];
   }
   const double x15 = k11*q1_del1 + k21*q2_del1;
   const double plant_l2 = pc[1];
   const double x16 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[4], k22 = pc[7];
   const double x17 = k12*q1_del2 + k22*q2_del2;
   const double x18 = plant_l2*x12;
   const double x19 = dist_on*(tau_load2 - x15*x16 - x17*x18);
   const double x20 = x10*(u2 - x11*q1dot*q1dot - x14 + x19);
   const double par4 = pc[14], par5 = pc[15], par6 = pc[16], plant_l1 = pc[0];
   const double q2dot = state[3], u1 = state[4];
   const double x21 = plant_l1*sin_q1;
   const double tau_load1 = pc[2];
   const double x22 = tau_load1 + x15*(cos_q1*plant_l1 + x16) + x17*(x18 + x21);
   const double x23 = x10*(dist_on*x22 + par4*x21 + par5*sin_q1 + par6*q1dot*q2dot*sin_q2 + u1 - x11*q2dot*q2dot - x14);
   dx[1] = x20*x5 + x23*x4;
   dx[2] = q2dot;
   const double par7 = pc[17];
   dx[3] = x20*(par7 + 2*x1) + x23*x5;
   dx[4] = 0;
   dx[5] = 0;
   if (out) {
      out[0] = u1;
      out[1] = u2;
      out[2] = dist_on*x22;
      out[3] = x19;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      const double q1d = ref[0];
      out[8] = q1d;
      const double q1d_dot = ref[2];
      out[9] = q1d_dot;
      const double q2d = ref[1];
      out[10] = q2d;
      const double q2d_dot = ref[3];
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_driven_paper_x (derive/constants.py), once per parameter
 * set into c[31], which the closed loop reads as its params. c NULL: the count only. */
int exo2_driven_paper_x_constants(const void * params, double * c)
{
   if (!c)
      return 31;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double tau_load1 = p->tau_load[0];
   c[2] = tau_load1;
   const double friction_fc1 = p->friction_fc[0];
   c[3] = friction_fc1;
   const double tau_max1 = p->tau_max[0];
   c[4] = tau_max1;
   const double k11 = p->k[0][0];
   c[5] = k11;
   const double k12 = p->k[0][1];
   c[6] = k12;
   const double tau_load2 = p->tau_load[1];
   c[7] = tau_load2;
   const double friction_fc2 = p->friction_fc[1];
   c[8] = friction_fc2;
   const double tau_max2 = p->tau_max[1];
   c[9] = tau_max2;
   const double k21 = p->k[1][0];
   c[10] = k21;
   const double k22 = p->k[1][1];
   c[11] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[12] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[13] = x4;
   const double par0 = -x4;
   c[14] = par0;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par1 = -x9;
   c[15] = par1;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par2 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[16] = par2;
   const double par3 = -tau_max2;
   c[17] = par3;
   const double plant_g = p->plant.g;
   const double x14 = plant_g*plant_m2;
   const double par4 = plant_d2*x14;
   c[18] = par4;
   const double friction_eps = p->friction_eps;
   const double x16 = 1.0/friction_eps;
   c[19] = x16;
   const double friction_b2 = p->friction_b[1];
   const double par5 = -friction_b2;
   c[20] = par5;
   const double par6 = -tau_max1;
   c[21] = par6;
   const double friction_b1 = p->friction_b[0];
   const double par7 = -friction_b1;
   c[22] = par7;
   const double par8 = -x14;
   c[23] = par8;
   const double par9 = -plant_d1*plant_g*plant_m1;
   c[24] = par9;
   const double par10 = 2*plant_d2*plant_l1*plant_m2;
   c[25] = par10;
   const double par11 = plant_I1 + x4 + x6 + x8;
   c[26] = par11;
   c[27] = p->r[0][0];
   c[28] = p->r[0][1];
   c[29] = p->r[1][0];
   c[30] = p->r[1][1];
   return 31;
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
   const double x4 = pc[13], par0 = pc[14], x0 = pc[12];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = par0 - x1;
   const double friction_fc2 = pc[8], par5 = pc[20], x16 = pc[19], par1 = pc[15], par2 = pc[16];
   const double q2dot = state[3];
   const double x10 = 1.0/(par1*(cos_q2*cos_q2) + par2);
   const double sin_q2 = trig[2];
   const double x11 = sin_q2*x0;
   const double par3 = pc[17], tau_max2 = pc[9];
   const double u2 = state[5];
   const double x12 = fmin(fmax(u2, par3), tau_max2);
   const double par4 = pc[18];
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x13 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = par4*x13;
   const double tau_load2 = pc[7], k11 = pc[5], k21 = pc[10];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[27] * state[1];
      q1_del2 = state[0] - pc[28] * state[1];
      q2_del1 = state[2] - pc[29] * state[3];
      q2_del2 = state[2] - pc[30] * state[3];
   }
   const double x17 = k11*q1_del1 + k21*q2_del1;
   const double plant_l2 = pc[1];
   const double x18 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[6], k22 = pc[11];
   const double x19 = k12*q1_del2 + k22*q2_del2;
   const double x20 = plant_l2*x13;
   const double x21 = tau_load2 - x17*x18 - x19*x20;
   const double x22 = x10*(dist_on*x21 + par5*q2dot - x11*q1dot*q1dot + x12 - x15 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x16)
   )));
   const double friction_fc1 = pc[3], par10 = pc[25], par7 = pc[22], par8 = pc[23], par9 = pc[24];
   const double plant_l1 = pc[0];
   const double x23 = plant_l1*sin_q1;
   const double par6 = pc[21], tau_max1 = pc[4];
   const double u1 = state[4];
   const double x24 = fmin(fmax(u1, par6), tau_max1);
   const double tau_load1 = pc[2];
   const double x25 = tau_load1 + x17*(cos_q1*plant_l1 + x18) + x19*(x20 + x23);
   const double x26 = x10*(dist_on*x25 + par10*q1dot*q2dot*sin_q2 + par7*q1dot + par8*x23 + par9*sin_q1 - x11*q2dot*q2dot - x15 + x24 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x16)
   )));
   dx[1] = x22*x5 + x26*x4;
   dx[2] = q2dot;
   const double par11 = pc[26];
   dx[3] = x22*(par11 + 2*x1) + x26*x5;
   dx[4] = 0;
   dx[5] = 0;
   if (out) {
      out[0] = x24;
      out[1] = x12;
      out[2] = dist_on*x25;
      out[3] = dist_on*x21;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      const double q1d = ref[0];
      out[8] = q1d;
      const double q1d_dot = ref[2];
      out[9] = q1d_dot;
      const double q2d = ref[1];
      out[10] = q2d;
      const double q2d_dot = ref[3];
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_nominal_lagrangian (derive/constants.py), once per parameter
 * set into c[34], which the closed loop reads as its params. c NULL: the count only. */
int exo2_nominal_lagrangian_constants(const void * params, double * c)
{
   if (!c)
      return 34;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double ctrl_g = p->ctrl.g;
   c[2] = ctrl_g;
   const double tau_load1 = p->tau_load[0];
   c[3] = tau_load1;
   const double k11 = p->k[0][0];
   c[4] = k11;
   const double k12 = p->k[0][1];
   c[5] = k12;
   const double tau_load2 = p->tau_load[1];
   c[6] = tau_load2;
   const double k21 = p->k[1][0];
   c[7] = k21;
   const double k22 = p->k[1][1];
   c[8] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[9] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[10] = x4;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par0 = -x9;
   c[11] = par0;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par1 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[12] = par1;
   const double plant_g = p->plant.g;
   const double x17 = plant_g*plant_m2;
   const double par2 = plant_d2*x17;
   c[13] = par2;
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double x20 = ctrl_l1*ctrl_m2;
   c[14] = x20;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x21 = ctrl_d2*x20;
   c[15] = x21;
   const double par3 = ctrl_d2*ctrl_g*ctrl_m2;
   c[16] = par3;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   c[17] = x23;
   const double kd2 = p->kd[1];
   const double par4 = -kd2;
   c[18] = par4;
   const double kp2 = p->kp[1];
   const double par5 = -kp2;
   c[19] = par5;
   const double par6 = -x23;
   c[20] = par6;
   const double kd1 = p->kd[0];
   const double par7 = -kd1;
   c[21] = par7;
   const double kp1 = p->kp[0];
   const double par8 = -kp1;
   c[22] = par8;
   const double par9 = -x0;
   c[23] = par9;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0];
   const double par10 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23;
   c[24] = par10;
   const double par11 = -x21;
   c[25] = par11;
   const double par12 = ctrl_d1*ctrl_m1;
   c[26] = par12;
   const double par13 = -x17;
   c[27] = par13;
   const double par14 = -plant_d1*plant_g*plant_m1;
   c[28] = par14;
   const double par15 = plant_I1 + x4 + x6 + x8;
   c[29] = par15;
   c[30] = p->r[0][0];
   c[31] = p->r[0][1];
   c[32] = p->r[1][0];
   c[33] = p->r[1][1];
   return 34;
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
   const double x4 = pc[10], x0 = pc[9];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = x1 + x4;
   const double par9 = pc[23], par0 = pc[11], par1 = pc[12];
   const double x10 = 1.0/(par0*(cos_q2*cos_q2) + par1);
   const double tau_load2 = pc[6], k11 = pc[4], k21 = pc[7];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[30] * state[1];
      q1_del2 = state[0] - pc[31] * state[1];
      q2_del1 = state[2] - pc[32] * state[3];
      q2_del2 = state[2] - pc[33] * state[3];
   }
   const double x11 = k11*q1_del1 + k21*q2_del1;
   const double cos_q1 = trig[1], sin_q1 = trig[0], sin_q2 = trig[2];
   const double plant_l2 = pc[1];
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[5], k22 = pc[8];
   const double x13 = k12*q1_del2 + k22*q2_del2;
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = dist_on*(tau_load2 - x11*x12 - x13*x15);
   const double par2 = pc[13];
   const double x18 = par2*x14;
   const double x19 = sin_q2*(q1dot*q1dot);
   const double x21 = pc[15], x23 = pc[17], par3 = pc[16];
   const double x22 = par3*x14;
   const double par4 = pc[18], par5 = pc[19];
   const double q2 = state[2], q2dot = state[3];
   const double q2d = ref[1], q2d_ddot = ref[5], q2d_dot = ref[3];
   const double x24 = par4*(-q2d_dot + q2dot) + par5*(q2 - q2d) + q2d_ddot;
   const double par6 = pc[20];
   const double x25 = cos_q2*x21;
   const double x26 = par6 - x25;
   const double par7 = pc[21], par8 = pc[22];
   const double q1 = state[0];
   const double q1d = ref[0], q1d_ddot = ref[4], q1d_dot = ref[2];
   const double x27 = par7*(-q1d_dot + q1dot) + par8*(q1 - q1d) + q1d_ddot;
   const double x28 = x19*x21 - x22 + x23*x24 + x26*x27;
   const double x29 = x10*(par9*x19 + x16 + x18 + x28);
   const double par13 = pc[27], par14 = pc[28], plant_l1 = pc[0];
   const double x30 = plant_l1*sin_q1;
   const double tau_load1 = pc[3];
   const double x31 = dist_on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x30));
   const double x32 = sin_q2*(q2dot*q2dot);
   const double x33 = 2*q1dot*q2dot*sin_q2;
   const double par10 = pc[24], par11 = pc[25], par12 = pc[26], x20 = pc[14], ctrl_g = pc[2];
   const double x34 = ctrl_g*sin_q1;
   const double x35 = par11*x33 + par12*x34 + x20*x34 + x21*x32 + x22 + x24*x26 + x27*(par10 + 2*x25);
   const double x36 = x10*(par13*x30 + par14*sin_q1 + par9*x32 + x0*x33 - x18 + x31 + x35);
   dx[1] = x29*x5 + x36*x4;
   dx[2] = q2dot;
   const double par15 = pc[29];
   dx[3] = x29*(par15 + 2*x1) + x36*x5;
   if (out) {
      out[0] = x35;
      out[1] = x28;
      out[2] = x31;
      out[3] = x16;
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

/* The parameter-only values of exo2_nominal_lagrangian_x (derive/constants.py), once per parameter
 * set into c[44], which the closed loop reads as its params. c NULL: the count only. */
int exo2_nominal_lagrangian_x_constants(const void * params, double * c)
{
   if (!c)
      return 44;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double ctrl_g = p->ctrl.g;
   c[2] = ctrl_g;
   const double tau_load1 = p->tau_load[0];
   c[3] = tau_load1;
   const double friction_fc1 = p->friction_fc[0];
   c[4] = friction_fc1;
   const double tau_max1 = p->tau_max[0];
   c[5] = tau_max1;
   const double k11 = p->k[0][0];
   c[6] = k11;
   const double k12 = p->k[0][1];
   c[7] = k12;
   const double tau_load2 = p->tau_load[1];
   c[8] = tau_load2;
   const double friction_fc2 = p->friction_fc[1];
   c[9] = friction_fc2;
   const double tau_max2 = p->tau_max[1];
   c[10] = tau_max2;
   const double k21 = p->k[1][0];
   c[11] = k21;
   const double k22 = p->k[1][1];
   c[12] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[13] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[14] = x4;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par0 = -x9;
   c[15] = par0;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par1 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[16] = par1;
   const double plant_g = p->plant.g;
   const double x13 = plant_g*plant_m2;
   const double par2 = plant_d2*x13;
   c[17] = par2;
   const double friction_eps = p->friction_eps;
   const double x15 = 1.0/friction_eps;
   c[18] = x15;
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double x21 = ctrl_l1*ctrl_m2;
   c[19] = x21;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x22 = ctrl_d2*x21;
   c[20] = x22;
   const double par3 = ctrl_d2*ctrl_g*ctrl_m2;
   c[21] = par3;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x24 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   c[22] = x24;
   const double kd2 = p->kd[1];
   const double par4 = -kd2;
   c[23] = par4;
   const double kp2 = p->kp[1];
   const double par5 = -kp2;
   c[24] = par5;
   const double par6 = -x24;
   c[25] = par6;
   const double kd1 = p->kd[0];
   const double par7 = -kd1;
   c[26] = par7;
   const double kp1 = p->kp[0];
   const double par8 = -kp1;
   c[27] = par8;
   const double par9 = -tau_max2;
   c[28] = par9;
   const double friction_b2 = p->friction_b[1];
   const double par10 = -friction_b2;
   c[29] = par10;
   const double par11 = -x0;
   c[30] = par11;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0];
   const double par12 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x24;
   c[31] = par12;
   const double par13 = ctrl_d1*ctrl_m1;
   c[32] = par13;
   const double par14 = -2*x22;
   c[33] = par14;
   const double par15 = -tau_max1;
   c[34] = par15;
   const double friction_b1 = p->friction_b[0];
   const double par16 = -friction_b1;
   c[35] = par16;
   const double par17 = -x13;
   c[36] = par17;
   const double par18 = -plant_d1*plant_g*plant_m1;
   c[37] = par18;
   const double par19 = 2*plant_d2*plant_l1*plant_m2;
   c[38] = par19;
   const double par20 = plant_I1 + x4 + x6 + x8;
   c[39] = par20;
   c[40] = p->r[0][0];
   c[41] = p->r[0][1];
   c[42] = p->r[1][0];
   c[43] = p->r[1][1];
   return 44;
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
   const double x4 = pc[14], x0 = pc[13];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = x1 + x4;
   const double friction_fc2 = pc[9], par10 = pc[29], par11 = pc[30], x15 = pc[18], par0 = pc[15], par1 = pc[16];
   const double q2dot = state[3];
   const double x10 = 1.0/(par0*(cos_q2*cos_q2) + par1);
   const double sin_q2 = trig[2];
   const double x11 = sin_q2*(q1dot*q1dot);
   const double par2 = pc[17];
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x14 = par2*x12;
   const double tau_load2 = pc[8], k11 = pc[6], k21 = pc[11];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[40] * state[1];
      q1_del2 = state[0] - pc[41] * state[1];
      q2_del1 = state[2] - pc[42] * state[3];
      q2_del2 = state[2] - pc[43] * state[3];
   }
   const double x16 = k11*q1_del1 + k21*q2_del1;
   const double plant_l2 = pc[1];
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[7], k22 = pc[12];
   const double x18 = k12*q1_del2 + k22*q2_del2;
   const double x19 = plant_l2*x12;
   const double x20 = dist_on*(tau_load2 - x16*x17 - x18*x19);
   const double par9 = pc[28], tau_max2 = pc[10], x22 = pc[20], x24 = pc[22], par3 = pc[21];
   const double x23 = par3*x12;
   const double par4 = pc[23], par5 = pc[24];
   const double q2 = state[2];
   const double q2d = ref[1], q2d_ddot = ref[5], q2d_dot = ref[3];
   const double x25 = par4*(-q2d_dot + q2dot) + par5*(q2 - q2d) + q2d_ddot;
   const double par6 = pc[25];
   const double x26 = cos_q2*x22;
   const double x27 = par6 - x26;
   const double par7 = pc[26], par8 = pc[27];
   const double q1 = state[0];
   const double q1d = ref[0], q1d_ddot = ref[4], q1d_dot = ref[2];
   const double x28 = par7*(-q1d_dot + q1dot) + par8*(q1 - q1d) + q1d_ddot;
   const double x29 = fmin(fmax(x11*x22 - x23 + x24*x25 + x27*x28, par9), tau_max2);
   const double x30 = x10*(par10*q2dot + par11*x11 + x14 + x20 + x29 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double friction_fc1 = pc[4], par16 = pc[35], par17 = pc[36], par18 = pc[37], par19 = pc[38];
   const double plant_l1 = pc[0];
   const double x31 = plant_l1*sin_q1;
   const double x32 = sin_q2*(q2dot*q2dot);
   const double tau_load1 = pc[3];
   const double x33 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x31);
   const double par12 = pc[31], par13 = pc[32], par14 = pc[33], par15 = pc[34], tau_max1 = pc[5], x21 = pc[19];
   const double ctrl_g = pc[2];
   const double x34 = ctrl_g*sin_q1;
   const double x35 = fmin(fmax(par13*x34 + par14*q1dot*q2dot*sin_q2 + x21*x34 + x22*x32 + x23 + x25*x27 + x28*(par12 + 2*x26), par15), tau_max1);
   const double x36 = x10*(dist_on*x33 + par11*x32 + par16*q1dot + par17*x31 + par18*sin_q1 + par19*q1dot*q2dot*sin_q2 - x14 + x35 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   dx[1] = x30*x5 + x36*x4;
   dx[2] = q2dot;
   const double par20 = pc[39];
   dx[3] = x30*(par20 + 2*x1) + x36*x5;
   if (out) {
      out[0] = x35;
      out[1] = x29;
      out[2] = dist_on*x33;
      out[3] = x20;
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

/* The parameter-only values of exo2_nominal_paper (derive/constants.py), once per parameter
 * set into c[34], which the closed loop reads as its params. c NULL: the count only. */
int exo2_nominal_paper_constants(const void * params, double * c)
{
   if (!c)
      return 34;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double ctrl_g = p->ctrl.g;
   c[2] = ctrl_g;
   const double tau_load1 = p->tau_load[0];
   c[3] = tau_load1;
   const double k11 = p->k[0][0];
   c[4] = k11;
   const double k12 = p->k[0][1];
   c[5] = k12;
   const double tau_load2 = p->tau_load[1];
   c[6] = tau_load2;
   const double k21 = p->k[1][0];
   c[7] = k21;
   const double k22 = p->k[1][1];
   c[8] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[9] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[10] = x4;
   const double par0 = -x4;
   c[11] = par0;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par1 = -x9;
   c[12] = par1;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par2 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[13] = par2;
   const double plant_g = p->plant.g;
   const double x17 = plant_g*plant_m2;
   const double par3 = -plant_d2*x17;
   c[14] = par3;
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double x20 = ctrl_l1*ctrl_m2;
   c[15] = x20;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x21 = ctrl_d2*x20;
   c[16] = x21;
   const double par4 = ctrl_d2*ctrl_g*ctrl_m2;
   c[17] = par4;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   c[18] = x23;
   const double kd2 = p->kd[1];
   const double par5 = -kd2;
   c[19] = par5;
   const double kp2 = p->kp[1];
   const double par6 = -kp2;
   c[20] = par6;
   const double kd1 = p->kd[0];
   const double par7 = -kd1;
   c[21] = par7;
   const double kp1 = p->kp[0];
   const double par8 = -kp1;
   c[22] = par8;
   const double par9 = -x0;
   c[23] = par9;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0];
   const double par10 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23;
   c[24] = par10;
   const double par11 = -x21;
   c[25] = par11;
   const double par12 = ctrl_d1*ctrl_m1;
   c[26] = par12;
   const double par13 = -x17;
   c[27] = par13;
   const double par14 = -plant_d1*plant_g*plant_m1;
   c[28] = par14;
   const double par15 = plant_I1 + x4 + x6 + x8;
   c[29] = par15;
   c[30] = p->r[0][0];
   c[31] = p->r[0][1];
   c[32] = p->r[1][0];
   c[33] = p->r[1][1];
   return 34;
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
   const double x4 = pc[10], par0 = pc[11], x0 = pc[9];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = par0 - x1;
   const double par9 = pc[23], par1 = pc[12], par2 = pc[13];
   const double x10 = 1.0/(par1*(cos_q2*cos_q2) + par2);
   const double tau_load2 = pc[6], k11 = pc[4], k21 = pc[7];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[30] * state[1];
      q1_del2 = state[0] - pc[31] * state[1];
      q2_del1 = state[2] - pc[32] * state[3];
      q2_del2 = state[2] - pc[33] * state[3];
   }
   const double x11 = k11*q1_del1 + k21*q2_del1;
   const double cos_q1 = trig[1], sin_q1 = trig[0], sin_q2 = trig[2];
   const double plant_l2 = pc[1];
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[5], k22 = pc[8];
   const double x13 = k12*q1_del2 + k22*q2_del2;
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = dist_on*(tau_load2 - x11*x12 - x13*x15);
   const double par3 = pc[14];
   const double x18 = par3*x14;
   const double x19 = sin_q2*(q1dot*q1dot);
   const double x21 = pc[16], x23 = pc[18], par4 = pc[17];
   const double x22 = par4*x14;
   const double par5 = pc[19], par6 = pc[20];
   const double q2 = state[2], q2dot = state[3];
   const double q2d = ref[1], q2d_ddot = ref[5], q2d_dot = ref[3];
   const double x24 = par5*(-q2d_dot + q2dot) + par6*(q2 - q2d) + q2d_ddot;
   const double x25 = cos_q2*x21;
   const double x26 = x23 + x25;
   const double par7 = pc[21], par8 = pc[22];
   const double q1 = state[0];
   const double q1d = ref[0], q1d_ddot = ref[4], q1d_dot = ref[2];
   const double x27 = par7*(-q1d_dot + q1dot) + par8*(q1 - q1d) + q1d_ddot;
   const double x28 = x19*x21 + x22 + x23*x24 + x26*x27;
   const double x29 = x10*(par9*x19 + x16 + x18 + x28);
   const double par13 = pc[27], par14 = pc[28], plant_l1 = pc[0];
   const double x30 = plant_l1*sin_q1;
   const double tau_load1 = pc[3];
   const double x31 = dist_on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x30));
   const double x32 = sin_q2*(q2dot*q2dot);
   const double x33 = 2*q1dot*q2dot*sin_q2;
   const double par10 = pc[24], par11 = pc[25], par12 = pc[26], x20 = pc[15], ctrl_g = pc[2];
   const double x34 = ctrl_g*sin_q1;
   const double x35 = par11*x33 + par12*x34 + x20*x34 + x21*x32 + x22 + x24*x26 + x27*(par10 + 2*x25);
   const double x36 = x10*(par13*x30 + par14*sin_q1 + par9*x32 + x0*x33 + x18 + x31 + x35);
   dx[1] = x29*x5 + x36*x4;
   dx[2] = q2dot;
   const double par15 = pc[29];
   dx[3] = x29*(par15 + 2*x1) + x36*x5;
   if (out) {
      out[0] = x35;
      out[1] = x28;
      out[2] = x31;
      out[3] = x16;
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

/* The parameter-only values of exo2_nominal_paper_x (derive/constants.py), once per parameter
 * set into c[44], which the closed loop reads as its params. c NULL: the count only. */
int exo2_nominal_paper_x_constants(const void * params, double * c)
{
   if (!c)
      return 44;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double ctrl_g = p->ctrl.g;
   c[2] = ctrl_g;
   const double tau_load1 = p->tau_load[0];
   c[3] = tau_load1;
   const double friction_fc1 = p->friction_fc[0];
   c[4] = friction_fc1;
   const double tau_max1 = p->tau_max[0];
   c[5] = tau_max1;
   const double k11 = p->k[0][0];
   c[6] = k11;
   const double k12 = p->k[0][1];
   c[7] = k12;
   const double tau_load2 = p->tau_load[1];
   c[8] = tau_load2;
   const double friction_fc2 = p->friction_fc[1];
   c[9] = friction_fc2;
   const double tau_max2 = p->tau_max[1];
   c[10] = tau_max2;
   const double k21 = p->k[1][0];
   c[11] = k21;
   const double k22 = p->k[1][1];
   c[12] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[13] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[14] = x4;
   const double par0 = -x4;
   c[15] = par0;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par1 = -x9;
   c[16] = par1;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par2 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[17] = par2;
   const double plant_g = p->plant.g;
   const double x13 = plant_g*plant_m2;
   const double par3 = plant_d2*x13;
   c[18] = par3;
   const double friction_eps = p->friction_eps;
   const double x15 = 1.0/friction_eps;
   c[19] = x15;
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double x21 = ctrl_l1*ctrl_m2;
   c[20] = x21;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x22 = ctrl_d2*x21;
   c[21] = x22;
   const double par4 = ctrl_d2*ctrl_g*ctrl_m2;
   c[22] = par4;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x24 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   c[23] = x24;
   const double kd2 = p->kd[1];
   const double par5 = -kd2;
   c[24] = par5;
   const double kp2 = p->kp[1];
   const double par6 = -kp2;
   c[25] = par6;
   const double kd1 = p->kd[0];
   const double par7 = -kd1;
   c[26] = par7;
   const double kp1 = p->kp[0];
   const double par8 = -kp1;
   c[27] = par8;
   const double par9 = -tau_max2;
   c[28] = par9;
   const double friction_b2 = p->friction_b[1];
   const double par10 = -friction_b2;
   c[29] = par10;
   const double par11 = -x0;
   c[30] = par11;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0];
   const double par12 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x24;
   c[31] = par12;
   const double par13 = ctrl_d1*ctrl_m1;
   c[32] = par13;
   const double par14 = -2*x22;
   c[33] = par14;
   const double par15 = -tau_max1;
   c[34] = par15;
   const double friction_b1 = p->friction_b[0];
   const double par16 = -friction_b1;
   c[35] = par16;
   const double par17 = -x13;
   c[36] = par17;
   const double par18 = -plant_d1*plant_g*plant_m1;
   c[37] = par18;
   const double par19 = 2*plant_d2*plant_l1*plant_m2;
   c[38] = par19;
   const double par20 = plant_I1 + x4 + x6 + x8;
   c[39] = par20;
   c[40] = p->r[0][0];
   c[41] = p->r[0][1];
   c[42] = p->r[1][0];
   c[43] = p->r[1][1];
   return 44;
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
   const double x4 = pc[14], par0 = pc[15], x0 = pc[13];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = par0 - x1;
   const double friction_fc2 = pc[9], par10 = pc[29], par11 = pc[30], x15 = pc[19], par1 = pc[16], par2 = pc[17];
   const double q2dot = state[3];
   const double x10 = 1.0/(par1*(cos_q2*cos_q2) + par2);
   const double sin_q2 = trig[2];
   const double x11 = sin_q2*(q1dot*q1dot);
   const double par3 = pc[18];
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x14 = par3*x12;
   const double tau_load2 = pc[8], k11 = pc[6], k21 = pc[11];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[40] * state[1];
      q1_del2 = state[0] - pc[41] * state[1];
      q2_del1 = state[2] - pc[42] * state[3];
      q2_del2 = state[2] - pc[43] * state[3];
   }
   const double x16 = k11*q1_del1 + k21*q2_del1;
   const double plant_l2 = pc[1];
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[7], k22 = pc[12];
   const double x18 = k12*q1_del2 + k22*q2_del2;
   const double x19 = plant_l2*x12;
   const double x20 = tau_load2 - x16*x17 - x18*x19;
   const double par9 = pc[28], tau_max2 = pc[10], x22 = pc[21], x24 = pc[23], par4 = pc[22];
   const double x23 = par4*x12;
   const double par5 = pc[24], par6 = pc[25];
   const double q2 = state[2];
   const double q2d = ref[1], q2d_ddot = ref[5], q2d_dot = ref[3];
   const double x25 = par5*(-q2d_dot + q2dot) + par6*(q2 - q2d) + q2d_ddot;
   const double x26 = cos_q2*x22;
   const double x27 = x24 + x26;
   const double par7 = pc[26], par8 = pc[27];
   const double q1 = state[0];
   const double q1d = ref[0], q1d_ddot = ref[4], q1d_dot = ref[2];
   const double x28 = par7*(-q1d_dot + q1dot) + par8*(q1 - q1d) + q1d_ddot;
   const double x29 = fmin(fmax(x11*x22 + x23 + x24*x25 + x27*x28, par9), tau_max2);
   const double x30 = x10*(dist_on*x20 + par10*q2dot + par11*x11 - x14 + x29 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double friction_fc1 = pc[4], par16 = pc[35], par17 = pc[36], par18 = pc[37], par19 = pc[38];
   const double plant_l1 = pc[0];
   const double x31 = plant_l1*sin_q1;
   const double x32 = sin_q2*(q2dot*q2dot);
   const double tau_load1 = pc[3];
   const double x33 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x31);
   const double par12 = pc[31], par13 = pc[32], par14 = pc[33], par15 = pc[34], tau_max1 = pc[5], x21 = pc[20];
   const double ctrl_g = pc[2];
   const double x34 = ctrl_g*sin_q1;
   const double x35 = fmin(fmax(par13*x34 + par14*q1dot*q2dot*sin_q2 + x21*x34 + x22*x32 + x23 + x25*x27 + x28*(par12 + 2*x26), par15), tau_max1);
   const double x36 = x10*(dist_on*x33 + par11*x32 + par16*q1dot + par17*x31 + par18*sin_q1 + par19*q1dot*q2dot*sin_q2 - x14 + x35 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   dx[1] = x30*x5 + x36*x4;
   dx[2] = q2dot;
   const double par20 = pc[39];
   dx[3] = x30*(par20 + 2*x1) + x36*x5;
   if (out) {
      out[0] = x35;
      out[1] = x29;
      out[2] = dist_on*x33;
      out[3] = dist_on*x20;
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

/* The parameter-only values of exo2_do_full_state_lagrangian (derive/constants.py), once per parameter
 * set into c[42], which the closed loop reads as its params. c NULL: the count only. */
int exo2_do_full_state_lagrangian_constants(const void * params, double * c)
{
   if (!c)
      return 42;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double ctrl_g = p->ctrl.g;
   c[2] = ctrl_g;
   const double kp1 = p->kp[0];
   c[3] = kp1;
   const double kd1 = p->kd[0];
   c[4] = kd1;
   const double alpha1 = p->alpha[0];
   c[5] = alpha1;
   const double tau_load1 = p->tau_load[0];
   c[6] = tau_load1;
   const double k11 = p->k[0][0];
   c[7] = k11;
   const double k12 = p->k[0][1];
   c[8] = k12;
   const double kp2 = p->kp[1];
   c[9] = kp2;
   const double kd2 = p->kd[1];
   c[10] = kd2;
   const double alpha2 = p->alpha[1];
   c[11] = alpha2;
   const double tau_load2 = p->tau_load[1];
   c[12] = tau_load2;
   const double k21 = p->k[1][0];
   c[13] = k21;
   const double k22 = p->k[1][1];
   c[14] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[15] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[16] = x4;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par0 = -x9;
   c[17] = par0;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par1 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[18] = par1;
   const double plant_g = p->plant.g;
   const double x17 = plant_g*plant_m2;
   const double par2 = plant_d2*x17;
   c[19] = par2;
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double x20 = ctrl_l1*ctrl_m2;
   c[20] = x20;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x21 = ctrl_d2*x20;
   c[21] = x21;
   const double par3 = ctrl_d2*ctrl_g*ctrl_m2;
   c[22] = par3;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   c[23] = x23;
   const double par4 = -kd2;
   c[24] = par4;
   const double par5 = -kp2;
   c[25] = par5;
   const double par6 = -x23;
   c[26] = par6;
   const double par7 = -kd1;
   c[27] = par7;
   const double par8 = -kp1;
   c[28] = par8;
   const double par9 = -x0;
   c[29] = par9;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0];
   const double par10 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23;
   c[30] = par10;
   const double par11 = -x21;
   c[31] = par11;
   const double par12 = ctrl_d1*ctrl_m1;
   c[32] = par12;
   const double par13 = -x17;
   c[33] = par13;
   const double par14 = -plant_d1*plant_g*plant_m1;
   c[34] = par14;
   const double par15 = plant_I1 + x4 + x6 + x8;
   c[35] = par15;
   const double par16 = -alpha1;
   c[36] = par16;
   const double par17 = -alpha2;
   c[37] = par17;
   c[38] = p->r[0][0];
   c[39] = p->r[0][1];
   c[40] = p->r[1][0];
   c[41] = p->r[1][1];
   return 42;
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
   const double x4 = pc[16], x0 = pc[15];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = x1 + x4;
   const double par9 = pc[29], par0 = pc[17], par1 = pc[18];
   const double x10 = 1.0/(par0*(cos_q2*cos_q2) + par1);
   const double tau_load2 = pc[12], k11 = pc[7], k21 = pc[13];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[38] * state[1];
      q1_del2 = state[0] - pc[39] * state[1];
      q2_del1 = state[2] - pc[40] * state[3];
      q2_del2 = state[2] - pc[41] * state[3];
   }
   const double x11 = k11*q1_del1 + k21*q2_del1;
   const double cos_q1 = trig[1], sin_q1 = trig[0], sin_q2 = trig[2];
   const double plant_l2 = pc[1];
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[8], k22 = pc[14];
   const double x13 = k12*q1_del2 + k22*q2_del2;
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = dist_on*(tau_load2 - x11*x12 - x13*x15);
   const double par2 = pc[19];
   const double x18 = par2*x14;
   const double x19 = sin_q2*(q1dot*q1dot);
   const double x21 = pc[21], x23 = pc[23], par3 = pc[22];
   const double x22 = par3*x14;
   const double par4 = pc[24], par5 = pc[25], alpha2 = pc[11];
   const double q2 = state[2], q2dot = state[3], z2 = state[5];
   const double q2d = ref[1], q2d_dot = ref[3], q2d_ddot = ref[5];
   const double x24 = alpha2*q2dot + z2;
   const double x25 = -q2d_ddot + x24;
   const double x26 = par4*(-q2d_dot + q2dot) + par5*(q2 - q2d) - x25;
   const double par6 = pc[26];
   const double x27 = cos_q2*x21;
   const double x28 = par6 - x27;
   const double par7 = pc[27], par8 = pc[28], alpha1 = pc[5];
   const double q1 = state[0], z1 = state[4];
   const double q1d = ref[0], q1d_dot = ref[2], q1d_ddot = ref[4];
   const double x29 = alpha1*q1dot + z1;
   const double x30 = -q1d_ddot + x29;
   const double x31 = par7*(-q1d_dot + q1dot) + par8*(q1 - q1d) - x30;
   const double x32 = x19*x21 - x22 + x23*x26 + x28*x31;
   const double x33 = x10*(par9*x19 + x16 + x18 + x32);
   const double par13 = pc[33], par14 = pc[34], plant_l1 = pc[0];
   const double x34 = plant_l1*sin_q1;
   const double tau_load1 = pc[6];
   const double x35 = dist_on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x34));
   const double x36 = sin_q2*(q2dot*q2dot);
   const double x37 = 2*q1dot*q2dot*sin_q2;
   const double par11 = pc[31], par12 = pc[32], x20 = pc[20], ctrl_g = pc[2];
   const double x38 = ctrl_g*sin_q1;
   const double par10 = pc[30];
   const double x39 = par10 + 2*x27;
   const double x40 = par11*x37 + par12*x38 + x20*x38 + x21*x36 + x22 + x26*x28 + x31*x39;
   const double x41 = x10*(par13*x34 + par14*sin_q1 + par9*x36 + x0*x37 - x18 + x35 + x40);
   dx[1] = x33*x5 + x4*x41;
   dx[2] = q2dot;
   const double par15 = pc[35];
   dx[3] = x33*(par15 + 2*x1) + x41*x5;
   const double kd1 = pc[4], kp1 = pc[3], par16 = pc[36];
   dx[4] = par16*x29 + par16*(kd1*q1d_dot + kp1*q1d + par7*q1dot + par8*q1 - x30);
   const double kd2 = pc[10], kp2 = pc[9], par17 = pc[37];
   dx[5] = par17*x24 + par17*(kd2*q2d_dot + kp2*q2d + par4*q2dot + par5*q2 - x25);
   if (out) {
      out[0] = x40;
      out[1] = x32;
      out[2] = x35;
      out[3] = x16;
      out[4] = x29;
      out[5] = x24;
      out[6] = x24*x28 + x29*x39;
      out[7] = x23*x24 + x28*x29;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_do_full_state_lagrangian_x (derive/constants.py), once per parameter
 * set into c[48], which the closed loop reads as its params. c NULL: the count only. */
int exo2_do_full_state_lagrangian_x_constants(const void * params, double * c)
{
   if (!c)
      return 48;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double ctrl_g = p->ctrl.g;
   c[2] = ctrl_g;
   const double alpha1 = p->alpha[0];
   c[3] = alpha1;
   const double tau_load1 = p->tau_load[0];
   c[4] = tau_load1;
   const double friction_fc1 = p->friction_fc[0];
   c[5] = friction_fc1;
   const double tau_max1 = p->tau_max[0];
   c[6] = tau_max1;
   const double k11 = p->k[0][0];
   c[7] = k11;
   const double k12 = p->k[0][1];
   c[8] = k12;
   const double alpha2 = p->alpha[1];
   c[9] = alpha2;
   const double tau_load2 = p->tau_load[1];
   c[10] = tau_load2;
   const double friction_fc2 = p->friction_fc[1];
   c[11] = friction_fc2;
   const double tau_max2 = p->tau_max[1];
   c[12] = tau_max2;
   const double k21 = p->k[1][0];
   c[13] = k21;
   const double k22 = p->k[1][1];
   c[14] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[15] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[16] = x4;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par0 = -x9;
   c[17] = par0;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par1 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[18] = par1;
   const double plant_g = p->plant.g;
   const double x13 = plant_g*plant_m2;
   const double par2 = plant_d2*x13;
   c[19] = par2;
   const double friction_eps = p->friction_eps;
   const double x15 = 1.0/friction_eps;
   c[20] = x15;
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double x21 = ctrl_l1*ctrl_m2;
   c[21] = x21;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x22 = ctrl_d2*x21;
   c[22] = x22;
   const double par3 = ctrl_d2*ctrl_g*ctrl_m2;
   c[23] = par3;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x25 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   c[24] = x25;
   const double kd2 = p->kd[1];
   const double par4 = -kd2;
   c[25] = par4;
   const double kp2 = p->kp[1];
   const double par5 = -kp2;
   c[26] = par5;
   const double par6 = -x25;
   c[27] = par6;
   const double kd1 = p->kd[0];
   const double par7 = -kd1;
   c[28] = par7;
   const double kp1 = p->kp[0];
   const double par8 = -kp1;
   c[29] = par8;
   const double par9 = -tau_max2;
   c[30] = par9;
   const double friction_b2 = p->friction_b[1];
   const double par10 = -friction_b2;
   c[31] = par10;
   const double par11 = -x0;
   c[32] = par11;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0];
   const double par12 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x25;
   c[33] = par12;
   const double par13 = ctrl_d1*ctrl_m1;
   c[34] = par13;
   const double par14 = -2*x22;
   c[35] = par14;
   const double par15 = -tau_max1;
   c[36] = par15;
   const double friction_b1 = p->friction_b[0];
   const double par16 = -friction_b1;
   c[37] = par16;
   const double par17 = -x13;
   c[38] = par17;
   const double par18 = -plant_d1*plant_g*plant_m1;
   c[39] = par18;
   const double par19 = 2*plant_d2*plant_l1*plant_m2;
   c[40] = par19;
   const double par20 = plant_I1 + x4 + x6 + x8;
   c[41] = par20;
   const double par21 = -alpha1;
   c[42] = par21;
   const double par22 = -alpha2;
   c[43] = par22;
   c[44] = p->r[0][0];
   c[45] = p->r[0][1];
   c[46] = p->r[1][0];
   c[47] = p->r[1][1];
   return 48;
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
   const double x4 = pc[16], x0 = pc[15];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = x1 + x4;
   const double friction_fc2 = pc[11], par10 = pc[31], par11 = pc[32], x15 = pc[20], par0 = pc[17], par1 = pc[18];
   const double q2dot = state[3];
   const double x10 = 1.0/(par0*(cos_q2*cos_q2) + par1);
   const double sin_q2 = trig[2];
   const double x11 = sin_q2*(q1dot*q1dot);
   const double par2 = pc[19];
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x14 = par2*x12;
   const double tau_load2 = pc[10], k11 = pc[7], k21 = pc[13];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[44] * state[1];
      q1_del2 = state[0] - pc[45] * state[1];
      q2_del1 = state[2] - pc[46] * state[3];
      q2_del2 = state[2] - pc[47] * state[3];
   }
   const double x16 = k11*q1_del1 + k21*q2_del1;
   const double plant_l2 = pc[1];
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[8], k22 = pc[14];
   const double x18 = k12*q1_del2 + k22*q2_del2;
   const double x19 = plant_l2*x12;
   const double x20 = dist_on*(tau_load2 - x16*x17 - x18*x19);
   const double par9 = pc[30], tau_max2 = pc[12], x25 = pc[24], x22 = pc[22];
   const double x23 = x11*x22;
   const double par3 = pc[23];
   const double x24 = par3*x12;
   const double par4 = pc[25], par5 = pc[26], alpha2 = pc[9];
   const double q2 = state[2], z2 = state[5];
   const double q2d = ref[1], q2d_ddot = ref[5], q2d_dot = ref[3];
   const double x26 = alpha2*q2dot + z2;
   const double x27 = par4*(-q2d_dot + q2dot) + par5*(q2 - q2d) + q2d_ddot - x26;
   const double par6 = pc[27];
   const double x28 = cos_q2*x22;
   const double x29 = par6 - x28;
   const double par7 = pc[28], par8 = pc[29], alpha1 = pc[3];
   const double q1 = state[0], z1 = state[4];
   const double q1d = ref[0], q1d_ddot = ref[4], q1d_dot = ref[2];
   const double x30 = alpha1*q1dot + z1;
   const double x31 = par7*(-q1d_dot + q1dot) + par8*(q1 - q1d) + q1d_ddot - x30;
   const double x32 = fmin(fmax(x23 - x24 + x25*x27 + x29*x31, par9), tau_max2);
   const double x33 = x10*(par10*q2dot + par11*x11 + x14 + x20 + x32 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double friction_fc1 = pc[5], par16 = pc[37], par17 = pc[38], par18 = pc[39], par19 = pc[40];
   const double plant_l1 = pc[0];
   const double x34 = plant_l1*sin_q1;
   const double x35 = sin_q2*(q2dot*q2dot);
   const double tau_load1 = pc[4];
   const double x36 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x34);
   const double par15 = pc[36], tau_max1 = pc[6], par12 = pc[33];
   const double x37 = par12 + 2*x28;
   const double par13 = pc[34], par14 = pc[35], x21 = pc[21], ctrl_g = pc[2];
   const double x38 = ctrl_g*sin_q1;
   const double x39 = par13*x38 + par14*q1dot*q2dot*sin_q2 + x21*x38 + x22*x35 + x24;
   const double x40 = fmin(fmax(x27*x29 + x31*x37 + x39, par15), tau_max1);
   const double x41 = -x40;
   const double x42 = x10*(dist_on*x36 + par11*x35 + par16*q1dot + par17*x34 + par18*sin_q1 + par19*q1dot*q2dot*sin_q2 - x14 - x41 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   dx[1] = x33*x5 + x4*x42;
   dx[2] = q2dot;
   const double par20 = pc[41];
   dx[3] = x33*(par20 + 2*x1) + x42*x5;
   const double par21 = pc[42];
   const double x43 = 1.0/(x25*x37 - (x29*x29));
   const double x44 = -x23 + x24 + x32;
   const double x45 = -x39 - x41;
   dx[4] = par21*x30 + par21*x43*(x25*x45 - x29*x44);
   const double par22 = pc[43];
   dx[5] = par22*x26 + par22*x43*(-x29*x45 + x37*x44);
   if (out) {
      out[0] = x40;
      out[1] = x32;
      out[2] = dist_on*x36;
      out[3] = x20;
      out[4] = x30;
      out[5] = x26;
      out[6] = x26*x29 + x30*x37;
      out[7] = x25*x26 + x29*x30;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_do_full_state_paper (derive/constants.py), once per parameter
 * set into c[42], which the closed loop reads as its params. c NULL: the count only. */
int exo2_do_full_state_paper_constants(const void * params, double * c)
{
   if (!c)
      return 42;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double ctrl_g = p->ctrl.g;
   c[2] = ctrl_g;
   const double kp1 = p->kp[0];
   c[3] = kp1;
   const double kd1 = p->kd[0];
   c[4] = kd1;
   const double alpha1 = p->alpha[0];
   c[5] = alpha1;
   const double tau_load1 = p->tau_load[0];
   c[6] = tau_load1;
   const double k11 = p->k[0][0];
   c[7] = k11;
   const double k12 = p->k[0][1];
   c[8] = k12;
   const double kp2 = p->kp[1];
   c[9] = kp2;
   const double kd2 = p->kd[1];
   c[10] = kd2;
   const double alpha2 = p->alpha[1];
   c[11] = alpha2;
   const double tau_load2 = p->tau_load[1];
   c[12] = tau_load2;
   const double k21 = p->k[1][0];
   c[13] = k21;
   const double k22 = p->k[1][1];
   c[14] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[15] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[16] = x4;
   const double par0 = -x4;
   c[17] = par0;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par1 = -x9;
   c[18] = par1;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par2 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[19] = par2;
   const double plant_g = p->plant.g;
   const double x17 = plant_g*plant_m2;
   const double par3 = -plant_d2*x17;
   c[20] = par3;
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double x20 = ctrl_l1*ctrl_m2;
   c[21] = x20;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x21 = ctrl_d2*x20;
   c[22] = x21;
   const double par4 = ctrl_d2*ctrl_g*ctrl_m2;
   c[23] = par4;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   c[24] = x23;
   const double par5 = -kd2;
   c[25] = par5;
   const double par6 = -kp2;
   c[26] = par6;
   const double par7 = -kd1;
   c[27] = par7;
   const double par8 = -kp1;
   c[28] = par8;
   const double par9 = -x0;
   c[29] = par9;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0];
   const double par10 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23;
   c[30] = par10;
   const double par11 = -x21;
   c[31] = par11;
   const double par12 = ctrl_d1*ctrl_m1;
   c[32] = par12;
   const double par13 = -x17;
   c[33] = par13;
   const double par14 = -plant_d1*plant_g*plant_m1;
   c[34] = par14;
   const double par15 = plant_I1 + x4 + x6 + x8;
   c[35] = par15;
   const double par16 = -alpha1;
   c[36] = par16;
   const double par17 = -alpha2;
   c[37] = par17;
   c[38] = p->r[0][0];
   c[39] = p->r[0][1];
   c[40] = p->r[1][0];
   c[41] = p->r[1][1];
   return 42;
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
   const double x4 = pc[16], par0 = pc[17], x0 = pc[15];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = par0 - x1;
   const double par9 = pc[29], par1 = pc[18], par2 = pc[19];
   const double x10 = 1.0/(par1*(cos_q2*cos_q2) + par2);
   const double tau_load2 = pc[12], k11 = pc[7], k21 = pc[13];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[38] * state[1];
      q1_del2 = state[0] - pc[39] * state[1];
      q2_del1 = state[2] - pc[40] * state[3];
      q2_del2 = state[2] - pc[41] * state[3];
   }
   const double x11 = k11*q1_del1 + k21*q2_del1;
   const double cos_q1 = trig[1], sin_q1 = trig[0], sin_q2 = trig[2];
   const double plant_l2 = pc[1];
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[8], k22 = pc[14];
   const double x13 = k12*q1_del2 + k22*q2_del2;
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = dist_on*(tau_load2 - x11*x12 - x13*x15);
   const double par3 = pc[20];
   const double x18 = par3*x14;
   const double x19 = sin_q2*(q1dot*q1dot);
   const double x21 = pc[22], x23 = pc[24], par4 = pc[23];
   const double x22 = par4*x14;
   const double par5 = pc[25], par6 = pc[26], alpha2 = pc[11];
   const double q2 = state[2], q2dot = state[3], z2 = state[5];
   const double q2d = ref[1], q2d_dot = ref[3], q2d_ddot = ref[5];
   const double x24 = alpha2*q2dot + z2;
   const double x25 = -q2d_ddot + x24;
   const double x26 = par5*(-q2d_dot + q2dot) + par6*(q2 - q2d) - x25;
   const double x27 = cos_q2*x21;
   const double x28 = x23 + x27;
   const double par7 = pc[27], par8 = pc[28], alpha1 = pc[5];
   const double q1 = state[0], z1 = state[4];
   const double q1d = ref[0], q1d_dot = ref[2], q1d_ddot = ref[4];
   const double x29 = alpha1*q1dot + z1;
   const double x30 = -q1d_ddot + x29;
   const double x31 = par7*(-q1d_dot + q1dot) + par8*(q1 - q1d) - x30;
   const double x32 = x19*x21 + x22 + x23*x26 + x28*x31;
   const double x33 = x10*(par9*x19 + x16 + x18 + x32);
   const double par13 = pc[33], par14 = pc[34], plant_l1 = pc[0];
   const double x34 = plant_l1*sin_q1;
   const double tau_load1 = pc[6];
   const double x35 = dist_on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x34));
   const double x36 = sin_q2*(q2dot*q2dot);
   const double x37 = 2*q1dot*q2dot*sin_q2;
   const double par11 = pc[31], par12 = pc[32], x20 = pc[21], ctrl_g = pc[2];
   const double x38 = ctrl_g*sin_q1;
   const double par10 = pc[30];
   const double x39 = par10 + 2*x27;
   const double x40 = par11*x37 + par12*x38 + x20*x38 + x21*x36 + x22 + x26*x28 + x31*x39;
   const double x41 = x10*(par13*x34 + par14*sin_q1 + par9*x36 + x0*x37 + x18 + x35 + x40);
   dx[1] = x33*x5 + x4*x41;
   dx[2] = q2dot;
   const double par15 = pc[35];
   dx[3] = x33*(par15 + 2*x1) + x41*x5;
   const double kd1 = pc[4], kp1 = pc[3], par16 = pc[36];
   dx[4] = par16*x29 + par16*(kd1*q1d_dot + kp1*q1d + par7*q1dot + par8*q1 - x30);
   const double kd2 = pc[10], kp2 = pc[9], par17 = pc[37];
   dx[5] = par17*x24 + par17*(kd2*q2d_dot + kp2*q2d + par5*q2dot + par6*q2 - x25);
   if (out) {
      out[0] = x40;
      out[1] = x32;
      out[2] = x35;
      out[3] = x16;
      out[4] = x29;
      out[5] = x24;
      out[6] = x24*x28 + x29*x39;
      out[7] = x23*x24 + x28*x29;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_do_full_state_paper_x (derive/constants.py), once per parameter
 * set into c[48], which the closed loop reads as its params. c NULL: the count only. */
int exo2_do_full_state_paper_x_constants(const void * params, double * c)
{
   if (!c)
      return 48;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double ctrl_g = p->ctrl.g;
   c[2] = ctrl_g;
   const double alpha1 = p->alpha[0];
   c[3] = alpha1;
   const double tau_load1 = p->tau_load[0];
   c[4] = tau_load1;
   const double friction_fc1 = p->friction_fc[0];
   c[5] = friction_fc1;
   const double tau_max1 = p->tau_max[0];
   c[6] = tau_max1;
   const double k11 = p->k[0][0];
   c[7] = k11;
   const double k12 = p->k[0][1];
   c[8] = k12;
   const double alpha2 = p->alpha[1];
   c[9] = alpha2;
   const double tau_load2 = p->tau_load[1];
   c[10] = tau_load2;
   const double friction_fc2 = p->friction_fc[1];
   c[11] = friction_fc2;
   const double tau_max2 = p->tau_max[1];
   c[12] = tau_max2;
   const double k21 = p->k[1][0];
   c[13] = k21;
   const double k22 = p->k[1][1];
   c[14] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[15] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[16] = x4;
   const double par0 = -x4;
   c[17] = par0;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par1 = -x9;
   c[18] = par1;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par2 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[19] = par2;
   const double plant_g = p->plant.g;
   const double x13 = plant_g*plant_m2;
   const double par3 = plant_d2*x13;
   c[20] = par3;
   const double friction_eps = p->friction_eps;
   const double x15 = 1.0/friction_eps;
   c[21] = x15;
   const double ctrl_I2 = p->ctrl.I[1];
   const double ctrl_d2 = p->ctrl.d[1];
   const double ctrl_m2 = p->ctrl.m[1];
   const double x21 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   c[22] = x21;
   const double kd2 = p->kd[1];
   const double par4 = -kd2;
   c[23] = par4;
   const double kp2 = p->kp[1];
   const double par5 = -kp2;
   c[24] = par5;
   const double ctrl_l1 = p->ctrl.l[0];
   const double x24 = ctrl_l1*ctrl_m2;
   c[25] = x24;
   const double x25 = ctrl_d2*x24;
   c[26] = x25;
   const double kd1 = p->kd[0];
   const double par6 = -kd1;
   c[27] = par6;
   const double kp1 = p->kp[0];
   const double par7 = -kp1;
   c[28] = par7;
   const double par8 = ctrl_d2*ctrl_g*ctrl_m2;
   c[29] = par8;
   const double par9 = -tau_max2;
   c[30] = par9;
   const double friction_b2 = p->friction_b[1];
   const double par10 = -friction_b2;
   c[31] = par10;
   const double par11 = -x0;
   c[32] = par11;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0];
   const double par12 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x21;
   c[33] = par12;
   const double par13 = ctrl_d1*ctrl_m1;
   c[34] = par13;
   const double par14 = -2*x25;
   c[35] = par14;
   const double par15 = -tau_max1;
   c[36] = par15;
   const double friction_b1 = p->friction_b[0];
   const double par16 = -friction_b1;
   c[37] = par16;
   const double par17 = -x13;
   c[38] = par17;
   const double par18 = -plant_d1*plant_g*plant_m1;
   c[39] = par18;
   const double par19 = 2*plant_d2*plant_l1*plant_m2;
   c[40] = par19;
   const double par20 = plant_I1 + x4 + x6 + x8;
   c[41] = par20;
   const double par21 = -alpha1;
   c[42] = par21;
   const double par22 = -alpha2;
   c[43] = par22;
   c[44] = p->r[0][0];
   c[45] = p->r[0][1];
   c[46] = p->r[1][0];
   c[47] = p->r[1][1];
   return 48;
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
   const double x4 = pc[16], par0 = pc[17], x0 = pc[15];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = par0 - x1;
   const double friction_fc2 = pc[11], par10 = pc[31], par11 = pc[32], x15 = pc[21], par1 = pc[18], par2 = pc[19];
   const double q2dot = state[3];
   const double x10 = 1.0/(par1*(cos_q2*cos_q2) + par2);
   const double sin_q2 = trig[2];
   const double x11 = sin_q2*(q1dot*q1dot);
   const double par3 = pc[20];
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x14 = par3*x12;
   const double tau_load2 = pc[10], k11 = pc[7], k21 = pc[13];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[44] * state[1];
      q1_del2 = state[0] - pc[45] * state[1];
      q2_del1 = state[2] - pc[46] * state[3];
      q2_del2 = state[2] - pc[47] * state[3];
   }
   const double x16 = k11*q1_del1 + k21*q2_del1;
   const double plant_l2 = pc[1];
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[8], k22 = pc[14];
   const double x18 = k12*q1_del2 + k22*q2_del2;
   const double x19 = plant_l2*x12;
   const double x20 = tau_load2 - x16*x17 - x18*x19;
   const double par9 = pc[30], tau_max2 = pc[12], x21 = pc[22], par4 = pc[23], par5 = pc[24], alpha2 = pc[9];
   const double q2 = state[2], z2 = state[5];
   const double q2d = ref[1], q2d_ddot = ref[5], q2d_dot = ref[3];
   const double x22 = alpha2*q2dot + z2;
   const double x23 = par4*(-q2d_dot + q2dot) + par5*(q2 - q2d) + q2d_ddot - x22;
   const double x25 = pc[26];
   const double x26 = cos_q2*x25;
   const double x27 = x21 + x26;
   const double par6 = pc[27], par7 = pc[28], alpha1 = pc[3];
   const double q1 = state[0], z1 = state[4];
   const double q1d = ref[0], q1d_ddot = ref[4], q1d_dot = ref[2];
   const double x28 = alpha1*q1dot + z1;
   const double x29 = par6*(-q1d_dot + q1dot) + par7*(q1 - q1d) + q1d_ddot - x28;
   const double par8 = pc[29];
   const double x30 = par8*x12;
   const double x31 = x11*x25 + x30;
   const double x32 = fmin(fmax(x21*x23 + x27*x29 + x31, par9), tau_max2);
   const double x33 = -x32;
   const double x34 = x10*(dist_on*x20 + par10*q2dot + par11*x11 - x14 - x33 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double friction_fc1 = pc[5], par16 = pc[37], par17 = pc[38], par18 = pc[39], par19 = pc[40];
   const double plant_l1 = pc[0];
   const double x35 = plant_l1*sin_q1;
   const double x36 = sin_q2*(q2dot*q2dot);
   const double tau_load1 = pc[4];
   const double x37 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x35);
   const double par15 = pc[36], tau_max1 = pc[6], par12 = pc[33];
   const double x38 = par12 + 2*x26;
   const double par13 = pc[34], par14 = pc[35], x24 = pc[25], ctrl_g = pc[2];
   const double x39 = ctrl_g*sin_q1;
   const double x40 = par13*x39 + par14*q1dot*q2dot*sin_q2 + x24*x39 + x25*x36 + x30;
   const double x41 = fmin(fmax(x23*x27 + x29*x38 + x40, par15), tau_max1);
   const double x42 = -x41;
   const double x43 = x10*(dist_on*x37 + par11*x36 + par16*q1dot + par17*x35 + par18*sin_q1 + par19*q1dot*q2dot*sin_q2 - x14 - x42 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   dx[1] = x34*x5 + x4*x43;
   dx[2] = q2dot;
   const double par20 = pc[41];
   dx[3] = x34*(par20 + 2*x1) + x43*x5;
   const double par21 = pc[42];
   const double x44 = 1.0/(x21*x38 - (x27*x27));
   const double x45 = -x31 - x33;
   const double x46 = -x40 - x42;
   dx[4] = par21*x28 + par21*x44*(x21*x46 - x27*x45);
   const double par22 = pc[43];
   dx[5] = par22*x22 + par22*x44*(-x27*x46 + x38*x45);
   if (out) {
      out[0] = x41;
      out[1] = x32;
      out[2] = dist_on*x37;
      out[3] = dist_on*x20;
      out[4] = x28;
      out[5] = x22;
      out[6] = x22*x27 + x28*x38;
      out[7] = x21*x22 + x27*x28;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_hgo_do_lagrangian (derive/constants.py), once per parameter
 * set into c[45], which the closed loop reads as its params. c NULL: the count only. */
int exo2_hgo_do_lagrangian_constants(const void * params, double * c)
{
   if (!c)
      return 45;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double ctrl_g = p->ctrl.g;
   c[2] = ctrl_g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   c[3] = hgo_uses_tauhat;
   const double kp1 = p->kp[0];
   c[4] = kp1;
   const double kd1 = p->kd[0];
   c[5] = kd1;
   const double alpha1 = p->alpha[0];
   c[6] = alpha1;
   const double tau_load1 = p->tau_load[0];
   c[7] = tau_load1;
   const double k11 = p->k[0][0];
   c[8] = k11;
   const double k12 = p->k[0][1];
   c[9] = k12;
   const double kp2 = p->kp[1];
   c[10] = kp2;
   const double kd2 = p->kd[1];
   c[11] = kd2;
   const double alpha2 = p->alpha[1];
   c[12] = alpha2;
   const double tau_load2 = p->tau_load[1];
   c[13] = tau_load2;
   const double k21 = p->k[1][0];
   c[14] = k21;
   const double k22 = p->k[1][1];
   c[15] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[16] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[17] = x4;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par0 = -x9;
   c[18] = par0;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par1 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[19] = par1;
   const double plant_g = p->plant.g;
   const double x17 = plant_g*plant_m2;
   const double par2 = plant_d2*x17;
   c[20] = par2;
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double x20 = ctrl_l1*ctrl_m2;
   c[21] = x20;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x21 = ctrl_d2*x20;
   c[22] = x21;
   const double par3 = ctrl_d2*ctrl_g*ctrl_m2;
   c[23] = par3;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x24 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   c[24] = x24;
   const double par4 = -kd2;
   c[25] = par4;
   const double par5 = -kp2;
   c[26] = par5;
   const double par6 = -x24;
   c[27] = par6;
   const double par7 = -kd1;
   c[28] = par7;
   const double par8 = -kp1;
   c[29] = par8;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0];
   const double par9 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x24;
   c[30] = par9;
   const double par10 = ctrl_d1*ctrl_m1;
   c[31] = par10;
   const double par11 = -x17;
   c[32] = par11;
   const double par12 = -plant_d1*plant_g*plant_m1;
   c[33] = par12;
   const double par13 = plant_I1 + x4 + x6 + x8;
   c[34] = par13;
   const double theta1 = p->theta[0];
   const double par14 = -2*theta1;
   c[35] = par14;
   const double par15 = -(theta1*theta1);
   c[36] = par15;
   const double theta2 = p->theta[1];
   const double par16 = -2*theta2;
   c[37] = par16;
   const double par17 = -(theta2*theta2);
   c[38] = par17;
   const double par18 = -alpha1;
   c[39] = par18;
   const double par19 = -alpha2;
   c[40] = par19;
   c[41] = p->r[0][0];
   c[42] = p->r[0][1];
   c[43] = p->r[1][0];
   c[44] = p->r[1][1];
   return 45;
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
   const double x4 = pc[17], x0 = pc[16];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = x1 + x4;
   const double par0 = pc[18], par1 = pc[19];
   const double x10 = 1.0/(par0*(cos_q2*cos_q2) + par1);
   const double tau_load2 = pc[13], k11 = pc[8], k21 = pc[14];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[41] * state[1];
      q1_del2 = state[0] - pc[42] * state[1];
      q2_del1 = state[2] - pc[43] * state[3];
      q2_del2 = state[2] - pc[44] * state[3];
   }
   const double x11 = k11*q1_del1 + k21*q2_del1;
   const double cos_q1 = trig[1], sin_q1 = trig[0], sin_q2 = trig[2];
   const double plant_l2 = pc[1];
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[9], k22 = pc[15];
   const double x13 = k12*q1_del2 + k22*q2_del2;
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = dist_on*(tau_load2 - x11*x12 - x13*x15);
   const double par2 = pc[20];
   const double x18 = par2*x14;
   const double x19 = sin_q2*x0;
   const double what1 = state[5];
   const double x24 = pc[24], x21 = pc[22];
   const double sin_qhat2 = trig[6];
   const double x22 = sin_qhat2*x21;
   const double cos_qhat1 = trig[5], cos_qhat2 = trig[7], sin_qhat1 = trig[4];
   const double par3 = pc[23];
   const double x23 = par3*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double par4 = pc[25], par5 = pc[26];
   const double q2d = ref[1], q2d_dot = ref[3];
   const double what2 = state[7];
   const double x25 = -what2;
   const double qhat2 = state[6];
   const double x26 = -qhat2;
   const double q2d_ddot = ref[5];
   const double alpha2 = pc[12];
   const double z2 = state[9];
   const double x27 = alpha2*what2 + z2;
   const double x28 = -q2d_ddot + x27;
   const double x29 = par4*(-q2d_dot - x25) + par5*(-q2d - x26) - x28;
   const double par6 = pc[27];
   const double x30 = cos_qhat2*x21;
   const double x31 = par6 - x30;
   const double par7 = pc[28], par8 = pc[29];
   const double q1d = ref[0], q1d_dot = ref[2];
   const double x32 = -what1;
   const double qhat1 = state[4];
   const double x33 = -qhat1;
   const double q1d_ddot = ref[4];
   const double alpha1 = pc[6];
   const double z1 = state[8];
   const double x34 = alpha1*what1 + z1;
   const double x35 = -q1d_ddot + x34;
   const double x36 = par7*(-q1d_dot - x32) + par8*(-q1d - x33) - x35;
   const double x37 = x22*(what1*what1) - x23 + x24*x29 + x31*x36;
   const double x38 = x10*(x16 + x18 - x19*q1dot*q1dot + x37);
   const double par11 = pc[32], par12 = pc[33], plant_l1 = pc[0];
   const double q2dot = state[3];
   const double x39 = plant_l1*sin_q1;
   const double tau_load1 = pc[7];
   const double x40 = dist_on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x39));
   const double par10 = pc[31], x20 = pc[21], ctrl_g = pc[2];
   const double x41 = ctrl_g*sin_qhat1;
   const double par9 = pc[30];
   const double x42 = par9 + 2*x30;
   const double x43 = par10*x41 - 2*what1*what2*x22 + x20*x41 + x22*(what2*what2) + x23 + x29*x31 + x36*x42;
   const double x44 = x10*(par11*x39 + par12*sin_q1 + 2*q1dot*q2dot*x19 - x18 - x19*q2dot*q2dot + x40 + x43);
   dx[1] = x38*x5 + x4*x44;
   dx[2] = q2dot;
   const double par13 = pc[34];
   dx[3] = x38*(par13 + 2*x1) + x44*x5;
   const double par14 = pc[35];
   const double q1 = state[0];
   const double x45 = -q1 - x33;
   dx[4] = par14*x45 - x32;
   const double hgo_uses_tauhat = pc[3], par15 = pc[36], kd1 = pc[5], kp1 = pc[4];
   const double x46 = kd1*what1 + kp1*qhat1 + par7*q1d_dot + par8*q1d + x35;
   dx[5] = hgo_uses_tauhat*x34 + par15*x45 - x46;
   const double par16 = pc[37];
   const double q2 = state[2];
   const double x47 = -q2 - x26;
   dx[6] = par16*x47 - x25;
   const double par17 = pc[38], kd2 = pc[11], kp2 = pc[10];
   const double x48 = kd2*what2 + kp2*qhat2 + par4*q2d_dot + par5*q2d + x28;
   dx[7] = hgo_uses_tauhat*x27 + par17*x47 - x48;
   const double par18 = pc[39];
   dx[8] = alpha1*x46 + par18*x34;
   const double par19 = pc[40];
   dx[9] = alpha2*x48 + par19*x27;
   if (out) {
      out[0] = x43;
      out[1] = x37;
      out[2] = x40;
      out[3] = x16;
      out[4] = x34;
      out[5] = x27;
      out[6] = x27*x31 + x34*x42;
      out[7] = x24*x27 + x31*x34;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_hgo_do_lagrangian_x (derive/constants.py), once per parameter
 * set into c[51], which the closed loop reads as its params. c NULL: the count only. */
int exo2_hgo_do_lagrangian_x_constants(const void * params, double * c)
{
   if (!c)
      return 51;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double ctrl_g = p->ctrl.g;
   c[2] = ctrl_g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   c[3] = hgo_uses_tauhat;
   const double alpha1 = p->alpha[0];
   c[4] = alpha1;
   const double tau_load1 = p->tau_load[0];
   c[5] = tau_load1;
   const double friction_fc1 = p->friction_fc[0];
   c[6] = friction_fc1;
   const double tau_max1 = p->tau_max[0];
   c[7] = tau_max1;
   const double k11 = p->k[0][0];
   c[8] = k11;
   const double k12 = p->k[0][1];
   c[9] = k12;
   const double alpha2 = p->alpha[1];
   c[10] = alpha2;
   const double tau_load2 = p->tau_load[1];
   c[11] = tau_load2;
   const double friction_fc2 = p->friction_fc[1];
   c[12] = friction_fc2;
   const double tau_max2 = p->tau_max[1];
   c[13] = tau_max2;
   const double k21 = p->k[1][0];
   c[14] = k21;
   const double k22 = p->k[1][1];
   c[15] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[16] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[17] = x4;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par0 = -x9;
   c[18] = par0;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par1 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[19] = par1;
   const double plant_g = p->plant.g;
   const double x13 = plant_g*plant_m2;
   const double par2 = plant_d2*x13;
   c[20] = par2;
   const double friction_eps = p->friction_eps;
   const double x15 = 1.0/friction_eps;
   c[21] = x15;
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double x21 = ctrl_l1*ctrl_m2;
   c[22] = x21;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x22 = ctrl_d2*x21;
   c[23] = x22;
   const double par3 = ctrl_d2*ctrl_g*ctrl_m2;
   c[24] = par3;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x26 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   c[25] = x26;
   const double kd2 = p->kd[1];
   const double par4 = -kd2;
   c[26] = par4;
   const double kp2 = p->kp[1];
   const double par5 = -kp2;
   c[27] = par5;
   const double par6 = -x26;
   c[28] = par6;
   const double kd1 = p->kd[0];
   const double par7 = -kd1;
   c[29] = par7;
   const double kp1 = p->kp[0];
   const double par8 = -kp1;
   c[30] = par8;
   const double par9 = -tau_max2;
   c[31] = par9;
   const double friction_b2 = p->friction_b[1];
   const double par10 = -friction_b2;
   c[32] = par10;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0];
   const double par11 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x26;
   c[33] = par11;
   const double par12 = ctrl_d1*ctrl_m1;
   c[34] = par12;
   const double par13 = -tau_max1;
   c[35] = par13;
   const double friction_b1 = p->friction_b[0];
   const double par14 = -friction_b1;
   c[36] = par14;
   const double par15 = -x13;
   c[37] = par15;
   const double par16 = -plant_d1*plant_g*plant_m1;
   c[38] = par16;
   const double par17 = 2*plant_d2*plant_l1*plant_m2;
   c[39] = par17;
   const double par18 = plant_I1 + x4 + x6 + x8;
   c[40] = par18;
   const double theta1 = p->theta[0];
   const double par19 = -2*theta1;
   c[41] = par19;
   const double par20 = -(theta1*theta1);
   c[42] = par20;
   const double theta2 = p->theta[1];
   const double par21 = -2*theta2;
   c[43] = par21;
   const double par22 = -(theta2*theta2);
   c[44] = par22;
   const double par23 = -alpha1;
   c[45] = par23;
   const double par24 = -alpha2;
   c[46] = par24;
   c[47] = p->r[0][0];
   c[48] = p->r[0][1];
   c[49] = p->r[1][0];
   c[50] = p->r[1][1];
   return 51;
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
   const double x4 = pc[17], x0 = pc[16];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = x1 + x4;
   const double friction_fc2 = pc[12], par10 = pc[32], x15 = pc[21], par0 = pc[18], par1 = pc[19];
   const double q2dot = state[3];
   const double x10 = 1.0/(par0*(cos_q2*cos_q2) + par1);
   const double sin_q2 = trig[2];
   const double x11 = sin_q2*x0;
   const double par2 = pc[20];
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x14 = par2*x12;
   const double tau_load2 = pc[11], k11 = pc[8], k21 = pc[14];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[47] * state[1];
      q1_del2 = state[0] - pc[48] * state[1];
      q2_del1 = state[2] - pc[49] * state[3];
      q2_del2 = state[2] - pc[50] * state[3];
   }
   const double x16 = k11*q1_del1 + k21*q2_del1;
   const double plant_l2 = pc[1];
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[9], k22 = pc[15];
   const double x18 = k12*q1_del2 + k22*q2_del2;
   const double x19 = plant_l2*x12;
   const double x20 = dist_on*(tau_load2 - x16*x17 - x18*x19);
   const double par9 = pc[31], tau_max2 = pc[13], x26 = pc[25], x22 = pc[23];
   const double what1 = state[5];
   const double sin_qhat2 = trig[6];
   const double x23 = sin_qhat2*x22;
   const double x24 = x23*(what1*what1);
   const double cos_qhat1 = trig[5], cos_qhat2 = trig[7], sin_qhat1 = trig[4];
   const double par3 = pc[24];
   const double x25 = par3*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double par4 = pc[26], par5 = pc[27];
   const double q2d = ref[1], q2d_ddot = ref[5], q2d_dot = ref[3];
   const double what2 = state[7];
   const double x27 = -what2;
   const double qhat2 = state[6];
   const double x28 = -qhat2;
   const double alpha2 = pc[10];
   const double z2 = state[9];
   const double x29 = alpha2*what2 + z2;
   const double x30 = par4*(-q2d_dot - x27) + par5*(-q2d - x28) + q2d_ddot - x29;
   const double par6 = pc[28];
   const double x31 = cos_qhat2*x22;
   const double x32 = par6 - x31;
   const double par7 = pc[29], par8 = pc[30];
   const double q1d = ref[0], q1d_ddot = ref[4], q1d_dot = ref[2];
   const double x33 = -what1;
   const double qhat1 = state[4];
   const double x34 = -qhat1;
   const double alpha1 = pc[4];
   const double z1 = state[8];
   const double x35 = alpha1*what1 + z1;
   const double x36 = par7*(-q1d_dot - x33) + par8*(-q1d - x34) + q1d_ddot - x35;
   const double x37 = fmin(fmax(x24 - x25 + x26*x30 + x32*x36, par9), tau_max2);
   const double x38 = x10*(par10*q2dot - x11*q1dot*q1dot + x14 + x20 + x37 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double friction_fc1 = pc[6], par14 = pc[36], par15 = pc[37], par16 = pc[38], par17 = pc[39];
   const double plant_l1 = pc[0];
   const double x39 = plant_l1*sin_q1;
   const double tau_load1 = pc[5];
   const double x40 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x39);
   const double par13 = pc[35], tau_max1 = pc[7], par11 = pc[33];
   const double x41 = par11 + 2*x31;
   const double par12 = pc[34], x21 = pc[22], ctrl_g = pc[2];
   const double x42 = ctrl_g*sin_qhat1;
   const double x43 = par12*x42 - 2*what1*what2*x23 + x21*x42 + x23*(what2*what2) + x25;
   const double x44 = fmin(fmax(x30*x32 + x36*x41 + x43, par13), tau_max1);
   const double x45 = -x44;
   const double x46 = x10*(dist_on*x40 + par14*q1dot + par15*x39 + par16*sin_q1 + par17*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x14 - x45 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   dx[1] = x38*x5 + x4*x46;
   dx[2] = q2dot;
   const double par18 = pc[40];
   dx[3] = x38*(par18 + 2*x1) + x46*x5;
   const double par19 = pc[41];
   const double q1 = state[0];
   const double x47 = -q1 - x34;
   dx[4] = par19*x47 - x33;
   const double hgo_uses_tauhat = pc[3], par20 = pc[42];
   const double x48 = 1.0/(x26*x41 - (x32*x32));
   const double x49 = -x24 + x25 + x37;
   const double x50 = -x43 - x45;
   const double x51 = x48*(x26*x50 - x32*x49);
   dx[5] = hgo_uses_tauhat*x35 + par20*x47 + x51;
   const double par21 = pc[43];
   const double q2 = state[2];
   const double x52 = -q2 - x28;
   dx[6] = par21*x52 - x27;
   const double par22 = pc[44];
   const double x53 = x48*(-x32*x50 + x41*x49);
   dx[7] = hgo_uses_tauhat*x29 + par22*x52 + x53;
   const double par23 = pc[45];
   dx[8] = par23*x35 + par23*x51;
   const double par24 = pc[46];
   dx[9] = par24*x29 + par24*x53;
   if (out) {
      out[0] = x44;
      out[1] = x37;
      out[2] = dist_on*x40;
      out[3] = x20;
      out[4] = x35;
      out[5] = x29;
      out[6] = x29*x32 + x35*x41;
      out[7] = x26*x29 + x32*x35;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_hgo_do_paper (derive/constants.py), once per parameter
 * set into c[45], which the closed loop reads as its params. c NULL: the count only. */
int exo2_hgo_do_paper_constants(const void * params, double * c)
{
   if (!c)
      return 45;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double ctrl_g = p->ctrl.g;
   c[2] = ctrl_g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   c[3] = hgo_uses_tauhat;
   const double kp1 = p->kp[0];
   c[4] = kp1;
   const double kd1 = p->kd[0];
   c[5] = kd1;
   const double alpha1 = p->alpha[0];
   c[6] = alpha1;
   const double tau_load1 = p->tau_load[0];
   c[7] = tau_load1;
   const double k11 = p->k[0][0];
   c[8] = k11;
   const double k12 = p->k[0][1];
   c[9] = k12;
   const double kp2 = p->kp[1];
   c[10] = kp2;
   const double kd2 = p->kd[1];
   c[11] = kd2;
   const double alpha2 = p->alpha[1];
   c[12] = alpha2;
   const double tau_load2 = p->tau_load[1];
   c[13] = tau_load2;
   const double k21 = p->k[1][0];
   c[14] = k21;
   const double k22 = p->k[1][1];
   c[15] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[16] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[17] = x4;
   const double par0 = -x4;
   c[18] = par0;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par1 = -x9;
   c[19] = par1;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par2 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[20] = par2;
   const double plant_g = p->plant.g;
   const double x17 = plant_g*plant_m2;
   const double par3 = -plant_d2*x17;
   c[21] = par3;
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double x20 = ctrl_l1*ctrl_m2;
   c[22] = x20;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x21 = ctrl_d2*x20;
   c[23] = x21;
   const double par4 = ctrl_d2*ctrl_g*ctrl_m2;
   c[24] = par4;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x24 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   c[25] = x24;
   const double par5 = -kd2;
   c[26] = par5;
   const double par6 = -kp2;
   c[27] = par6;
   const double par7 = -kd1;
   c[28] = par7;
   const double par8 = -kp1;
   c[29] = par8;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0];
   const double par9 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x24;
   c[30] = par9;
   const double par10 = ctrl_d1*ctrl_m1;
   c[31] = par10;
   const double par11 = -x17;
   c[32] = par11;
   const double par12 = -plant_d1*plant_g*plant_m1;
   c[33] = par12;
   const double par13 = plant_I1 + x4 + x6 + x8;
   c[34] = par13;
   const double theta1 = p->theta[0];
   const double par14 = -2*theta1;
   c[35] = par14;
   const double par15 = -(theta1*theta1);
   c[36] = par15;
   const double theta2 = p->theta[1];
   const double par16 = -2*theta2;
   c[37] = par16;
   const double par17 = -(theta2*theta2);
   c[38] = par17;
   const double par18 = -alpha1;
   c[39] = par18;
   const double par19 = -alpha2;
   c[40] = par19;
   c[41] = p->r[0][0];
   c[42] = p->r[0][1];
   c[43] = p->r[1][0];
   c[44] = p->r[1][1];
   return 45;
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
   const double x4 = pc[17], par0 = pc[18], x0 = pc[16];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = par0 - x1;
   const double par1 = pc[19], par2 = pc[20];
   const double x10 = 1.0/(par1*(cos_q2*cos_q2) + par2);
   const double tau_load2 = pc[13], k11 = pc[8], k21 = pc[14];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[41] * state[1];
      q1_del2 = state[0] - pc[42] * state[1];
      q2_del1 = state[2] - pc[43] * state[3];
      q2_del2 = state[2] - pc[44] * state[3];
   }
   const double x11 = k11*q1_del1 + k21*q2_del1;
   const double cos_q1 = trig[1], sin_q1 = trig[0], sin_q2 = trig[2];
   const double plant_l2 = pc[1];
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[9], k22 = pc[15];
   const double x13 = k12*q1_del2 + k22*q2_del2;
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = dist_on*(tau_load2 - x11*x12 - x13*x15);
   const double par3 = pc[21];
   const double x18 = par3*x14;
   const double x19 = sin_q2*x0;
   const double what1 = state[5];
   const double x24 = pc[25], x21 = pc[23];
   const double sin_qhat2 = trig[6];
   const double x22 = sin_qhat2*x21;
   const double cos_qhat1 = trig[5], cos_qhat2 = trig[7], sin_qhat1 = trig[4];
   const double par4 = pc[24];
   const double x23 = par4*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double par5 = pc[26], par6 = pc[27];
   const double q2d = ref[1], q2d_dot = ref[3];
   const double what2 = state[7];
   const double x25 = -what2;
   const double qhat2 = state[6];
   const double x26 = -qhat2;
   const double q2d_ddot = ref[5];
   const double alpha2 = pc[12];
   const double z2 = state[9];
   const double x27 = alpha2*what2 + z2;
   const double x28 = -q2d_ddot + x27;
   const double x29 = par5*(-q2d_dot - x25) + par6*(-q2d - x26) - x28;
   const double x30 = cos_qhat2*x21;
   const double x31 = x24 + x30;
   const double par7 = pc[28], par8 = pc[29];
   const double q1d = ref[0], q1d_dot = ref[2];
   const double x32 = -what1;
   const double qhat1 = state[4];
   const double x33 = -qhat1;
   const double q1d_ddot = ref[4];
   const double alpha1 = pc[6];
   const double z1 = state[8];
   const double x34 = alpha1*what1 + z1;
   const double x35 = -q1d_ddot + x34;
   const double x36 = par7*(-q1d_dot - x32) + par8*(-q1d - x33) - x35;
   const double x37 = x22*(what1*what1) + x23 + x24*x29 + x31*x36;
   const double x38 = x10*(x16 + x18 - x19*q1dot*q1dot + x37);
   const double par11 = pc[32], par12 = pc[33], plant_l1 = pc[0];
   const double q2dot = state[3];
   const double x39 = plant_l1*sin_q1;
   const double tau_load1 = pc[7];
   const double x40 = dist_on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x39));
   const double par10 = pc[31], x20 = pc[22], ctrl_g = pc[2];
   const double x41 = ctrl_g*sin_qhat1;
   const double par9 = pc[30];
   const double x42 = par9 + 2*x30;
   const double x43 = par10*x41 - 2*what1*what2*x22 + x20*x41 + x22*(what2*what2) + x23 + x29*x31 + x36*x42;
   const double x44 = x10*(par11*x39 + par12*sin_q1 + 2*q1dot*q2dot*x19 + x18 - x19*q2dot*q2dot + x40 + x43);
   dx[1] = x38*x5 + x4*x44;
   dx[2] = q2dot;
   const double par13 = pc[34];
   dx[3] = x38*(par13 + 2*x1) + x44*x5;
   const double par14 = pc[35];
   const double q1 = state[0];
   const double x45 = -q1 - x33;
   dx[4] = par14*x45 - x32;
   const double hgo_uses_tauhat = pc[3], par15 = pc[36], kd1 = pc[5], kp1 = pc[4];
   const double x46 = kd1*what1 + kp1*qhat1 + par7*q1d_dot + par8*q1d + x35;
   dx[5] = hgo_uses_tauhat*x34 + par15*x45 - x46;
   const double par16 = pc[37];
   const double q2 = state[2];
   const double x47 = -q2 - x26;
   dx[6] = par16*x47 - x25;
   const double par17 = pc[38], kd2 = pc[11], kp2 = pc[10];
   const double x48 = kd2*what2 + kp2*qhat2 + par5*q2d_dot + par6*q2d + x28;
   dx[7] = hgo_uses_tauhat*x27 + par17*x47 - x48;
   const double par18 = pc[39];
   dx[8] = alpha1*x46 + par18*x34;
   const double par19 = pc[40];
   dx[9] = alpha2*x48 + par19*x27;
   if (out) {
      out[0] = x43;
      out[1] = x37;
      out[2] = x40;
      out[3] = x16;
      out[4] = x34;
      out[5] = x27;
      out[6] = x27*x31 + x34*x42;
      out[7] = x24*x27 + x31*x34;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_hgo_do_paper_x (derive/constants.py), once per parameter
 * set into c[51], which the closed loop reads as its params. c NULL: the count only. */
int exo2_hgo_do_paper_x_constants(const void * params, double * c)
{
   if (!c)
      return 51;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double ctrl_g = p->ctrl.g;
   c[2] = ctrl_g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   c[3] = hgo_uses_tauhat;
   const double alpha1 = p->alpha[0];
   c[4] = alpha1;
   const double tau_load1 = p->tau_load[0];
   c[5] = tau_load1;
   const double friction_fc1 = p->friction_fc[0];
   c[6] = friction_fc1;
   const double tau_max1 = p->tau_max[0];
   c[7] = tau_max1;
   const double k11 = p->k[0][0];
   c[8] = k11;
   const double k12 = p->k[0][1];
   c[9] = k12;
   const double alpha2 = p->alpha[1];
   c[10] = alpha2;
   const double tau_load2 = p->tau_load[1];
   c[11] = tau_load2;
   const double friction_fc2 = p->friction_fc[1];
   c[12] = friction_fc2;
   const double tau_max2 = p->tau_max[1];
   c[13] = tau_max2;
   const double k21 = p->k[1][0];
   c[14] = k21;
   const double k22 = p->k[1][1];
   c[15] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[16] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[17] = x4;
   const double par0 = -x4;
   c[18] = par0;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par1 = -x9;
   c[19] = par1;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par2 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[20] = par2;
   const double plant_g = p->plant.g;
   const double x13 = plant_g*plant_m2;
   const double par3 = plant_d2*x13;
   c[21] = par3;
   const double friction_eps = p->friction_eps;
   const double x15 = 1.0/friction_eps;
   c[22] = x15;
   const double ctrl_I2 = p->ctrl.I[1];
   const double ctrl_d2 = p->ctrl.d[1];
   const double ctrl_m2 = p->ctrl.m[1];
   const double x21 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   c[23] = x21;
   const double kd2 = p->kd[1];
   const double par4 = -kd2;
   c[24] = par4;
   const double kp2 = p->kp[1];
   const double par5 = -kp2;
   c[25] = par5;
   const double ctrl_l1 = p->ctrl.l[0];
   const double x26 = ctrl_l1*ctrl_m2;
   c[26] = x26;
   const double x27 = ctrl_d2*x26;
   c[27] = x27;
   const double kd1 = p->kd[0];
   const double par6 = -kd1;
   c[28] = par6;
   const double kp1 = p->kp[0];
   const double par7 = -kp1;
   c[29] = par7;
   const double par8 = ctrl_d2*ctrl_g*ctrl_m2;
   c[30] = par8;
   const double par9 = -tau_max2;
   c[31] = par9;
   const double friction_b2 = p->friction_b[1];
   const double par10 = -friction_b2;
   c[32] = par10;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0];
   const double par11 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x21;
   c[33] = par11;
   const double par12 = ctrl_d1*ctrl_m1;
   c[34] = par12;
   const double par13 = -tau_max1;
   c[35] = par13;
   const double friction_b1 = p->friction_b[0];
   const double par14 = -friction_b1;
   c[36] = par14;
   const double par15 = -x13;
   c[37] = par15;
   const double par16 = -plant_d1*plant_g*plant_m1;
   c[38] = par16;
   const double par17 = 2*plant_d2*plant_l1*plant_m2;
   c[39] = par17;
   const double par18 = plant_I1 + x4 + x6 + x8;
   c[40] = par18;
   const double theta1 = p->theta[0];
   const double par19 = -2*theta1;
   c[41] = par19;
   const double par20 = -(theta1*theta1);
   c[42] = par20;
   const double theta2 = p->theta[1];
   const double par21 = -2*theta2;
   c[43] = par21;
   const double par22 = -(theta2*theta2);
   c[44] = par22;
   const double par23 = -alpha1;
   c[45] = par23;
   const double par24 = -alpha2;
   c[46] = par24;
   c[47] = p->r[0][0];
   c[48] = p->r[0][1];
   c[49] = p->r[1][0];
   c[50] = p->r[1][1];
   return 51;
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
   const double x4 = pc[17], par0 = pc[18], x0 = pc[16];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = par0 - x1;
   const double friction_fc2 = pc[12], par10 = pc[32], x15 = pc[22], par1 = pc[19], par2 = pc[20];
   const double q2dot = state[3];
   const double x10 = 1.0/(par1*(cos_q2*cos_q2) + par2);
   const double sin_q2 = trig[2];
   const double x11 = sin_q2*x0;
   const double par3 = pc[21];
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x14 = par3*x12;
   const double tau_load2 = pc[11], k11 = pc[8], k21 = pc[14];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[47] * state[1];
      q1_del2 = state[0] - pc[48] * state[1];
      q2_del1 = state[2] - pc[49] * state[3];
      q2_del2 = state[2] - pc[50] * state[3];
   }
   const double x16 = k11*q1_del1 + k21*q2_del1;
   const double plant_l2 = pc[1];
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[9], k22 = pc[15];
   const double x18 = k12*q1_del2 + k22*q2_del2;
   const double x19 = plant_l2*x12;
   const double x20 = tau_load2 - x16*x17 - x18*x19;
   const double par9 = pc[31], tau_max2 = pc[13], x21 = pc[23], par4 = pc[24], par5 = pc[25];
   const double q2d = ref[1], q2d_ddot = ref[5], q2d_dot = ref[3];
   const double what2 = state[7];
   const double x22 = -what2;
   const double qhat2 = state[6];
   const double x23 = -qhat2;
   const double alpha2 = pc[10];
   const double z2 = state[9];
   const double x24 = alpha2*what2 + z2;
   const double x25 = par4*(-q2d_dot - x22) + par5*(-q2d - x23) + q2d_ddot - x24;
   const double cos_qhat2 = trig[7];
   const double x27 = pc[27];
   const double x28 = cos_qhat2*x27;
   const double x29 = x21 + x28;
   const double par6 = pc[28], par7 = pc[29];
   const double q1d = ref[0], q1d_ddot = ref[4], q1d_dot = ref[2];
   const double what1 = state[5];
   const double x30 = -what1;
   const double qhat1 = state[4];
   const double x31 = -qhat1;
   const double alpha1 = pc[4];
   const double z1 = state[8];
   const double x32 = alpha1*what1 + z1;
   const double x33 = par6*(-q1d_dot - x30) + par7*(-q1d - x31) + q1d_ddot - x32;
   const double cos_qhat1 = trig[5], sin_qhat1 = trig[4], sin_qhat2 = trig[6];
   const double par8 = pc[30];
   const double x34 = par8*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x35 = sin_qhat2*x27;
   const double x36 = x34 + x35*(what1*what1);
   const double x37 = fmin(fmax(x21*x25 + x29*x33 + x36, par9), tau_max2);
   const double x38 = -x37;
   const double x39 = x10*(dist_on*x20 + par10*q2dot - x11*q1dot*q1dot - x14 - x38 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double friction_fc1 = pc[6], par14 = pc[36], par15 = pc[37], par16 = pc[38], par17 = pc[39];
   const double plant_l1 = pc[0];
   const double x40 = plant_l1*sin_q1;
   const double tau_load1 = pc[5];
   const double x41 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x40);
   const double par13 = pc[35], tau_max1 = pc[7], par11 = pc[33];
   const double x42 = par11 + 2*x28;
   const double par12 = pc[34], x26 = pc[26], ctrl_g = pc[2];
   const double x43 = ctrl_g*sin_qhat1;
   const double x44 = par12*x43 - 2*what1*what2*x35 + x26*x43 + x34 + x35*(what2*what2);
   const double x45 = fmin(fmax(x25*x29 + x33*x42 + x44, par13), tau_max1);
   const double x46 = -x45;
   const double x47 = x10*(dist_on*x41 + par14*q1dot + par15*x40 + par16*sin_q1 + par17*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x14 - x46 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   dx[1] = x39*x5 + x4*x47;
   dx[2] = q2dot;
   const double par18 = pc[40];
   dx[3] = x39*(par18 + 2*x1) + x47*x5;
   const double par19 = pc[41];
   const double q1 = state[0];
   const double x48 = -q1 - x31;
   dx[4] = par19*x48 - x30;
   const double hgo_uses_tauhat = pc[3], par20 = pc[42];
   const double x49 = 1.0/(x21*x42 - (x29*x29));
   const double x50 = -x36 - x38;
   const double x51 = -x44 - x46;
   const double x52 = x49*(x21*x51 - x29*x50);
   dx[5] = hgo_uses_tauhat*x32 + par20*x48 + x52;
   const double par21 = pc[43];
   const double q2 = state[2];
   const double x53 = -q2 - x23;
   dx[6] = par21*x53 - x22;
   const double par22 = pc[44];
   const double x54 = x49*(-x29*x51 + x42*x50);
   dx[7] = hgo_uses_tauhat*x24 + par22*x53 + x54;
   const double par23 = pc[45];
   dx[8] = par23*x32 + par23*x52;
   const double par24 = pc[46];
   dx[9] = par24*x24 + par24*x54;
   if (out) {
      out[0] = x45;
      out[1] = x37;
      out[2] = dist_on*x41;
      out[3] = dist_on*x20;
      out[4] = x32;
      out[5] = x24;
      out[6] = x24*x29 + x32*x42;
      out[7] = x21*x24 + x29*x32;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_do_full_state_momentum_lagrangian (derive/constants.py), once per parameter
 * set into c[37], which the closed loop reads as its params. c NULL: the count only. */
int exo2_do_full_state_momentum_lagrangian_constants(const void * params, double * c)
{
   if (!c)
      return 37;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double ctrl_g = p->ctrl.g;
   c[2] = ctrl_g;
   const double alpha1 = p->alpha[0];
   c[3] = alpha1;
   const double tau_load1 = p->tau_load[0];
   c[4] = tau_load1;
   const double k11 = p->k[0][0];
   c[5] = k11;
   const double k12 = p->k[0][1];
   c[6] = k12;
   const double alpha2 = p->alpha[1];
   c[7] = alpha2;
   const double tau_load2 = p->tau_load[1];
   c[8] = tau_load2;
   const double k21 = p->k[1][0];
   c[9] = k21;
   const double k22 = p->k[1][1];
   c[10] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[11] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[12] = x4;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par0 = -x9;
   c[13] = par0;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par1 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[14] = par1;
   const double plant_g = p->plant.g;
   const double x18 = plant_g*plant_m2;
   const double par2 = plant_d2*x18;
   c[15] = par2;
   const double ctrl_I2 = p->ctrl.I[1];
   const double ctrl_m2 = p->ctrl.m[1];
   const double ctrl_d2 = p->ctrl.d[1];
   const double x21 = ctrl_d2*ctrl_d2;
   const double x22 = ctrl_m2*x21;
   const double x23 = ctrl_I2 + x22;
   c[16] = x23;
   const double ctrl_l1 = p->ctrl.l[0];
   const double x24 = ctrl_l1*ctrl_m2;
   c[17] = x24;
   const double x25 = ctrl_d2*x24;
   c[18] = x25;
   const double par3 = ctrl_d2*ctrl_g*ctrl_m2;
   c[19] = par3;
   const double kd2 = p->kd[1];
   const double par4 = -kd2;
   c[20] = par4;
   const double kp2 = p->kp[1];
   const double par5 = -kp2;
   c[21] = par5;
   const double kd1 = p->kd[0];
   const double par6 = -kd1;
   c[22] = par6;
   const double kp1 = p->kp[0];
   const double par7 = -kp1;
   c[23] = par7;
   const double par8 = -x0;
   c[24] = par8;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0];
   const double x40 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x41 = ctrl_l1*ctrl_l1;
   const double x42 = ctrl_m2*x41;
   const double par9 = ctrl_I1 + x23 + x40 + x42;
   c[25] = par9;
   const double par10 = ctrl_d1*ctrl_m1;
   c[26] = par10;
   const double par11 = -x18;
   c[27] = par11;
   const double par12 = -plant_d1*plant_g*plant_m1;
   c[28] = par12;
   const double x50 = x21*x41*(ctrl_m2*ctrl_m2);
   const double par13 = -x50;
   c[29] = par13;
   const double par14 = ctrl_I1*ctrl_I2 + ctrl_I1*x22 + ctrl_I2*x40 + ctrl_I2*x42 + x22*x40 + x50;
   c[30] = par14;
   const double par15 = plant_I1 + x4 + x6 + x8;
   c[31] = par15;
   const double par16 = ctrl_d2*ctrl_l1*ctrl_m2;
   c[32] = par16;
   c[33] = p->r[0][0];
   c[34] = p->r[0][1];
   c[35] = p->r[1][0];
   c[36] = p->r[1][1];
   return 37;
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
   const double x4 = pc[12], x0 = pc[11];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = x1 + x4;
   const double par8 = pc[24], par0 = pc[13], par1 = pc[14];
   const double x10 = cos_q2*cos_q2;
   const double x11 = 1.0/(par0*x10 + par1);
   const double tau_load2 = pc[8], k11 = pc[5], k21 = pc[9];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[33] * state[1];
      q1_del2 = state[0] - pc[34] * state[1];
      q2_del1 = state[2] - pc[35] * state[3];
      q2_del2 = state[2] - pc[36] * state[3];
   }
   const double x12 = k11*q1_del1 + k21*q2_del1;
   const double cos_q1 = trig[1], sin_q1 = trig[0], sin_q2 = trig[2];
   const double plant_l2 = pc[1];
   const double x13 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[6], k22 = pc[10];
   const double x14 = k12*q1_del2 + k22*q2_del2;
   const double x15 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x16 = plant_l2*x15;
   const double x17 = dist_on*(tau_load2 - x12*x13 - x14*x16);
   const double par2 = pc[15];
   const double x19 = par2*x15;
   const double x20 = sin_q2*(q1dot*q1dot);
   const double alpha2 = pc[7], x23 = pc[16], x25 = pc[18];
   const double q2dot = state[3], xi2 = state[5];
   const double x26 = cos_q2*x25;
   const double x27 = x23 + x26;
   const double x28 = -x27;
   const double x29 = alpha2*(q1dot*x28 + q2dot*x23 - xi2);
   const double par3 = pc[19];
   const double x30 = par3*x15;
   const double par4 = pc[20], par5 = pc[21];
   const double q2 = state[2];
   const double q2d = ref[1], q2d_ddot = ref[5], q2d_dot = ref[3];
   const double x31 = par4*(-q2d_dot + q2dot) + par5*(q2 - q2d) + q2d_ddot;
   const double par6 = pc[22], par7 = pc[23];
   const double q1 = state[0];
   const double q1d = ref[0], q1d_ddot = ref[4], q1d_dot = ref[2];
   const double x32 = par6*(-q1d_dot + q1dot) + par7*(q1 - q1d) + q1d_ddot;
   const double x33 = x20*x25 + x23*x31 + x28*x32;
   const double x34 = -x29 - x30 + x33;
   const double x35 = x11*(par8*x20 + x17 + x19 + x34);
   const double par11 = pc[27], par12 = pc[28], plant_l1 = pc[0];
   const double x36 = plant_l1*sin_q1;
   const double tau_load1 = pc[4];
   const double x37 = dist_on*(tau_load1 + x12*(cos_q1*plant_l1 + x13) + x14*(x16 + x36));
   const double x38 = sin_q2*(q2dot*q2dot);
   const double x39 = 2*q1dot;
   const double par10 = pc[26], x24 = pc[17], alpha1 = pc[3], par9 = pc[25];
   const double xi1 = state[4];
   const double x43 = par9 + 2*x26;
   const double x44 = alpha1*(q1dot*x43 + q2dot*x28 - xi1);
   const double ctrl_g = pc[2];
   const double x45 = ctrl_g*sin_q1;
   const double x46 = sin_q2*x25;
   const double x47 = -q2dot*x39*x46 + x25*x38 + x28*x31 + x32*x43;
   const double x48 = par10*x45 + x24*x45 + x30 - x44 + x47;
   const double x49 = x11*(par11*x36 + par12*sin_q1 + par8*x38 + q2dot*sin_q2*x0*x39 - x19 + x37 + x48);
   dx[1] = x35*x5 + x4*x49;
   dx[2] = q2dot;
   const double par15 = pc[31];
   dx[3] = x35*(par15 + 2*x1) + x49*x5;
   dx[4] = x47;
   const double par16 = pc[32];
   dx[5] = q1dot*(par16*q2dot*sin_q2 - q1dot*x46) + x33;
   if (out) {
      out[0] = x48;
      out[1] = x34;
      out[2] = x37;
      out[3] = x17;
      const double par13 = pc[29], par14 = pc[30];
      const double x51 = 1.0/(par13*x10 + par14);
      const double x52 = x29*x51;
      const double x53 = x44*x51;
      out[4] = x23*x53 + x27*x52;
      out[5] = x27*x53 + x43*x52;
      out[6] = x44;
      out[7] = x29;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_do_full_state_momentum_lagrangian_x (derive/constants.py), once per parameter
 * set into c[47], which the closed loop reads as its params. c NULL: the count only. */
int exo2_do_full_state_momentum_lagrangian_x_constants(const void * params, double * c)
{
   if (!c)
      return 47;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double ctrl_g = p->ctrl.g;
   c[2] = ctrl_g;
   const double alpha1 = p->alpha[0];
   c[3] = alpha1;
   const double tau_load1 = p->tau_load[0];
   c[4] = tau_load1;
   const double friction_fc1 = p->friction_fc[0];
   c[5] = friction_fc1;
   const double tau_max1 = p->tau_max[0];
   c[6] = tau_max1;
   const double k11 = p->k[0][0];
   c[7] = k11;
   const double k12 = p->k[0][1];
   c[8] = k12;
   const double alpha2 = p->alpha[1];
   c[9] = alpha2;
   const double tau_load2 = p->tau_load[1];
   c[10] = tau_load2;
   const double friction_fc2 = p->friction_fc[1];
   c[11] = friction_fc2;
   const double tau_max2 = p->tau_max[1];
   c[12] = tau_max2;
   const double k21 = p->k[1][0];
   c[13] = k21;
   const double k22 = p->k[1][1];
   c[14] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[15] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[16] = x4;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par0 = -x9;
   c[17] = par0;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par1 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[18] = par1;
   const double plant_g = p->plant.g;
   const double x14 = plant_g*plant_m2;
   const double par2 = plant_d2*x14;
   c[19] = par2;
   const double friction_eps = p->friction_eps;
   const double x16 = 1.0/friction_eps;
   c[20] = x16;
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double x22 = ctrl_l1*ctrl_m2;
   c[21] = x22;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x23 = ctrl_d2*x22;
   c[22] = x23;
   const double par3 = ctrl_d2*ctrl_g*ctrl_m2;
   c[23] = par3;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x25 = ctrl_d2*ctrl_d2;
   const double x26 = ctrl_m2*x25;
   const double x27 = ctrl_I2 + x26;
   c[24] = x27;
   const double kd2 = p->kd[1];
   const double par4 = -kd2;
   c[25] = par4;
   const double kp2 = p->kp[1];
   const double par5 = -kp2;
   c[26] = par5;
   const double kd1 = p->kd[0];
   const double par6 = -kd1;
   c[27] = par6;
   const double kp1 = p->kp[0];
   const double par7 = -kp1;
   c[28] = par7;
   const double par8 = -tau_max2;
   c[29] = par8;
   const double friction_b2 = p->friction_b[1];
   const double par9 = -friction_b2;
   c[30] = par9;
   const double par10 = -x0;
   c[31] = par10;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0];
   const double x39 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x40 = ctrl_l1*ctrl_l1;
   const double x41 = ctrl_m2*x40;
   const double par11 = ctrl_I1 + x27 + x39 + x41;
   c[32] = par11;
   const double par12 = ctrl_d1*ctrl_m1;
   c[33] = par12;
   const double par13 = -tau_max1;
   c[34] = par13;
   const double friction_b1 = p->friction_b[0];
   const double par14 = -friction_b1;
   c[35] = par14;
   const double par15 = -x14;
   c[36] = par15;
   const double par16 = -plant_d1*plant_g*plant_m1;
   c[37] = par16;
   const double par17 = 2*plant_d2*plant_l1*plant_m2;
   c[38] = par17;
   const double x50 = x25*x40*(ctrl_m2*ctrl_m2);
   const double par18 = -x50;
   c[39] = par18;
   const double par19 = ctrl_I1*ctrl_I2 + ctrl_I1*x26 + ctrl_I2*x39 + ctrl_I2*x41 + x26*x39 + x50;
   c[40] = par19;
   const double par20 = plant_I1 + x4 + x6 + x8;
   c[41] = par20;
   const double par21 = ctrl_d2*ctrl_l1*ctrl_m2;
   c[42] = par21;
   c[43] = p->r[0][0];
   c[44] = p->r[0][1];
   c[45] = p->r[1][0];
   c[46] = p->r[1][1];
   return 47;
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
   const double x4 = pc[16], x0 = pc[15];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = x1 + x4;
   const double friction_fc2 = pc[11], par10 = pc[31], par9 = pc[30], x16 = pc[20], par0 = pc[17], par1 = pc[18];
   const double q2dot = state[3];
   const double x10 = cos_q2*cos_q2;
   const double x11 = 1.0/(par0*x10 + par1);
   const double sin_q2 = trig[2];
   const double x12 = sin_q2*(q1dot*q1dot);
   const double par2 = pc[19];
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x13 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = par2*x13;
   const double tau_load2 = pc[10], k11 = pc[7], k21 = pc[13];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[43] * state[1];
      q1_del2 = state[0] - pc[44] * state[1];
      q2_del1 = state[2] - pc[45] * state[3];
      q2_del2 = state[2] - pc[46] * state[3];
   }
   const double x17 = k11*q1_del1 + k21*q2_del1;
   const double plant_l2 = pc[1];
   const double x18 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[8], k22 = pc[14];
   const double x19 = k12*q1_del2 + k22*q2_del2;
   const double x20 = plant_l2*x13;
   const double x21 = dist_on*(tau_load2 - x17*x18 - x19*x20);
   const double par8 = pc[29], tau_max2 = pc[12], x23 = pc[22], x27 = pc[24], par3 = pc[23];
   const double x24 = par3*x13;
   const double par4 = pc[25], par5 = pc[26];
   const double q2 = state[2];
   const double q2d = ref[1], q2d_ddot = ref[5], q2d_dot = ref[3];
   const double x28 = par4*(-q2d_dot + q2dot) + par5*(q2 - q2d) + q2d_ddot;
   const double x29 = cos_q2*x23;
   const double x30 = x27 + x29;
   const double x31 = -x30;
   const double alpha2 = pc[9];
   const double xi2 = state[5];
   const double x32 = alpha2*(q1dot*x31 + q2dot*x27 - xi2);
   const double par6 = pc[27], par7 = pc[28];
   const double q1 = state[0];
   const double q1d = ref[0], q1d_ddot = ref[4], q1d_dot = ref[2];
   const double x33 = par6*(-q1d_dot + q1dot) + par7*(q1 - q1d) + q1d_ddot;
   const double x34 = fmin(fmax(x12*x23 - x24 + x27*x28 + x31*x33 - x32, par8), tau_max2);
   const double x35 = x11*(par10*x12 + par9*q2dot + x15 + x21 + x34 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x16)
   )));
   const double friction_fc1 = pc[5], par14 = pc[35], par15 = pc[36], par16 = pc[37], par17 = pc[38];
   const double plant_l1 = pc[0];
   const double x36 = plant_l1*sin_q1;
   const double x37 = sin_q2*(q2dot*q2dot);
   const double tau_load1 = pc[4];
   const double x38 = tau_load1 + x17*(cos_q1*plant_l1 + x18) + x19*(x20 + x36);
   const double par13 = pc[34], tau_max1 = pc[6], par11 = pc[32];
   const double x42 = par11 + 2*x29;
   const double x43 = sin_q2*x23;
   const double par12 = pc[33], x22 = pc[21], alpha1 = pc[3];
   const double xi1 = state[4];
   const double x44 = alpha1*(q1dot*x42 + q2dot*x31 - xi1);
   const double ctrl_g = pc[2];
   const double x45 = ctrl_g*sin_q1;
   const double x46 = par12*x45 + x22*x45 + x24 - x44;
   const double x47 = fmin(fmax(-2*q1dot*q2dot*x43 + x23*x37 + x28*x31 + x33*x42 + x46, par13), tau_max1);
   const double x48 = -x47;
   const double x49 = x11*(dist_on*x38 + par10*x37 + par14*q1dot + par15*x36 + par16*sin_q1 + par17*q1dot*q2dot*sin_q2 - x15 - x48 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x16)
   )));
   dx[1] = x35*x5 + x4*x49;
   dx[2] = q2dot;
   const double par20 = pc[41];
   dx[3] = x35*(par20 + 2*x1) + x49*x5;
   dx[4] = -x46 - x48;
   const double par21 = pc[42];
   dx[5] = q1dot*(par21*q2dot*sin_q2 - q1dot*x43) + x24 + x32 + x34;
   if (out) {
      out[0] = x47;
      out[1] = x34;
      out[2] = dist_on*x38;
      out[3] = x21;
      const double par18 = pc[39], par19 = pc[40];
      const double x51 = 1.0/(par18*x10 + par19);
      const double x52 = x32*x51;
      const double x53 = x44*x51;
      out[4] = x27*x53 + x30*x52;
      out[5] = x30*x53 + x42*x52;
      out[6] = x44;
      out[7] = x32;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_do_full_state_momentum_paper (derive/constants.py), once per parameter
 * set into c[38], which the closed loop reads as its params. c NULL: the count only. */
int exo2_do_full_state_momentum_paper_constants(const void * params, double * c)
{
   if (!c)
      return 38;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double ctrl_g = p->ctrl.g;
   c[2] = ctrl_g;
   const double alpha1 = p->alpha[0];
   c[3] = alpha1;
   const double tau_load1 = p->tau_load[0];
   c[4] = tau_load1;
   const double k11 = p->k[0][0];
   c[5] = k11;
   const double k12 = p->k[0][1];
   c[6] = k12;
   const double alpha2 = p->alpha[1];
   c[7] = alpha2;
   const double tau_load2 = p->tau_load[1];
   c[8] = tau_load2;
   const double k21 = p->k[1][0];
   c[9] = k21;
   const double k22 = p->k[1][1];
   c[10] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[11] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[12] = x4;
   const double par0 = -x4;
   c[13] = par0;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par1 = -x9;
   c[14] = par1;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par2 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[15] = par2;
   const double plant_g = p->plant.g;
   const double x18 = plant_g*plant_m2;
   const double par3 = -plant_d2*x18;
   c[16] = par3;
   const double ctrl_I2 = p->ctrl.I[1];
   const double ctrl_m2 = p->ctrl.m[1];
   const double ctrl_d2 = p->ctrl.d[1];
   const double x21 = ctrl_d2*ctrl_d2;
   const double x22 = ctrl_m2*x21;
   const double x23 = ctrl_I2 + x22;
   c[17] = x23;
   const double ctrl_l1 = p->ctrl.l[0];
   const double x24 = ctrl_l1*ctrl_m2;
   c[18] = x24;
   const double x25 = ctrl_d2*x24;
   c[19] = x25;
   const double par4 = ctrl_d2*ctrl_g*ctrl_m2;
   c[20] = par4;
   const double kd2 = p->kd[1];
   const double par5 = -kd2;
   c[21] = par5;
   const double kp2 = p->kp[1];
   const double par6 = -kp2;
   c[22] = par6;
   const double kd1 = p->kd[0];
   const double par7 = -kd1;
   c[23] = par7;
   const double kp1 = p->kp[0];
   const double par8 = -kp1;
   c[24] = par8;
   const double par9 = -x0;
   c[25] = par9;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0];
   const double x39 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x40 = ctrl_l1*ctrl_l1;
   const double x41 = ctrl_m2*x40;
   const double par10 = ctrl_I1 + x23 + x39 + x41;
   c[26] = par10;
   const double par11 = ctrl_d1*ctrl_m1;
   c[27] = par11;
   const double par12 = -x18;
   c[28] = par12;
   const double par13 = -plant_d1*plant_g*plant_m1;
   c[29] = par13;
   const double x50 = x21*x40*(ctrl_m2*ctrl_m2);
   const double par14 = -x50;
   c[30] = par14;
   const double par15 = ctrl_I1*ctrl_I2 + ctrl_I1*x22 + ctrl_I2*x39 + ctrl_I2*x41 + x22*x39 + x50;
   c[31] = par15;
   const double par16 = plant_I1 + x4 + x6 + x8;
   c[32] = par16;
   const double par17 = ctrl_d2*ctrl_l1*ctrl_m2;
   c[33] = par17;
   c[34] = p->r[0][0];
   c[35] = p->r[0][1];
   c[36] = p->r[1][0];
   c[37] = p->r[1][1];
   return 38;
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
   const double x4 = pc[12], par0 = pc[13], x0 = pc[11];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = par0 - x1;
   const double par9 = pc[25], par1 = pc[14], par2 = pc[15];
   const double x10 = cos_q2*cos_q2;
   const double x11 = 1.0/(par1*x10 + par2);
   const double tau_load2 = pc[8], k11 = pc[5], k21 = pc[9];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[34] * state[1];
      q1_del2 = state[0] - pc[35] * state[1];
      q2_del1 = state[2] - pc[36] * state[3];
      q2_del2 = state[2] - pc[37] * state[3];
   }
   const double x12 = k11*q1_del1 + k21*q2_del1;
   const double cos_q1 = trig[1], sin_q1 = trig[0], sin_q2 = trig[2];
   const double plant_l2 = pc[1];
   const double x13 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[6], k22 = pc[10];
   const double x14 = k12*q1_del2 + k22*q2_del2;
   const double x15 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x16 = plant_l2*x15;
   const double x17 = dist_on*(tau_load2 - x12*x13 - x14*x16);
   const double par3 = pc[16];
   const double x19 = par3*x15;
   const double x20 = sin_q2*(q1dot*q1dot);
   const double alpha2 = pc[7], x23 = pc[17], x25 = pc[19];
   const double q2dot = state[3], xi2 = state[5];
   const double x26 = cos_q2*x25;
   const double x27 = x23 + x26;
   const double x28 = alpha2*(q1dot*x27 + q2dot*x23 - xi2);
   const double par4 = pc[20];
   const double x29 = par4*x15;
   const double par5 = pc[21], par6 = pc[22];
   const double q2 = state[2];
   const double q2d = ref[1], q2d_ddot = ref[5], q2d_dot = ref[3];
   const double x30 = par5*(-q2d_dot + q2dot) + par6*(q2 - q2d) + q2d_ddot;
   const double par7 = pc[23], par8 = pc[24];
   const double q1 = state[0];
   const double q1d = ref[0], q1d_ddot = ref[4], q1d_dot = ref[2];
   const double x31 = par7*(-q1d_dot + q1dot) + par8*(q1 - q1d) + q1d_ddot;
   const double x32 = x20*x25 + x23*x30 + x27*x31;
   const double x33 = -x28 + x29 + x32;
   const double x34 = x11*(par9*x20 + x17 + x19 + x33);
   const double par12 = pc[28], par13 = pc[29], plant_l1 = pc[0];
   const double x35 = plant_l1*sin_q1;
   const double tau_load1 = pc[4];
   const double x36 = dist_on*(tau_load1 + x12*(cos_q1*plant_l1 + x13) + x14*(x16 + x35));
   const double x37 = sin_q2*(q2dot*q2dot);
   const double x38 = 2*q1dot;
   const double par11 = pc[27], x24 = pc[18], alpha1 = pc[3], par10 = pc[26];
   const double xi1 = state[4];
   const double x42 = par10 + 2*x26;
   const double x43 = alpha1*(q1dot*x42 + q2dot*x27 - xi1);
   const double ctrl_g = pc[2];
   const double x44 = ctrl_g*sin_q1;
   const double x45 = sin_q2*x25;
   const double x46 = -q2dot*x38*x45 + x25*x37 + x27*x30 + x31*x42;
   const double x47 = par11*x44 + x24*x44 + x29 - x43 + x46;
   const double x48 = x11*(par12*x35 + par13*sin_q1 + par9*x37 + q2dot*sin_q2*x0*x38 + x19 + x36 + x47);
   dx[1] = x34*x5 + x4*x48;
   dx[2] = q2dot;
   const double par16 = pc[32];
   dx[3] = x34*(par16 + 2*x1) + x48*x5;
   dx[4] = x46;
   const double par17 = pc[33];
   dx[5] = q1dot*(par17*q2dot*sin_q2 - q1dot*x45) + x32;
   if (out) {
      out[0] = x47;
      out[1] = x33;
      out[2] = x36;
      out[3] = x17;
      const double x49 = -x27;
      const double par14 = pc[30], par15 = pc[31];
      const double x51 = 1.0/(par14*x10 + par15);
      const double x52 = x28*x51;
      const double x53 = x43*x51;
      out[4] = x23*x53 + x49*x52;
      out[5] = x42*x52 + x49*x53;
      out[6] = x43;
      out[7] = x28;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_do_full_state_momentum_paper_x (derive/constants.py), once per parameter
 * set into c[48], which the closed loop reads as its params. c NULL: the count only. */
int exo2_do_full_state_momentum_paper_x_constants(const void * params, double * c)
{
   if (!c)
      return 48;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double ctrl_g = p->ctrl.g;
   c[2] = ctrl_g;
   const double alpha1 = p->alpha[0];
   c[3] = alpha1;
   const double tau_load1 = p->tau_load[0];
   c[4] = tau_load1;
   const double friction_fc1 = p->friction_fc[0];
   c[5] = friction_fc1;
   const double tau_max1 = p->tau_max[0];
   c[6] = tau_max1;
   const double k11 = p->k[0][0];
   c[7] = k11;
   const double k12 = p->k[0][1];
   c[8] = k12;
   const double alpha2 = p->alpha[1];
   c[9] = alpha2;
   const double tau_load2 = p->tau_load[1];
   c[10] = tau_load2;
   const double friction_fc2 = p->friction_fc[1];
   c[11] = friction_fc2;
   const double tau_max2 = p->tau_max[1];
   c[12] = tau_max2;
   const double k21 = p->k[1][0];
   c[13] = k21;
   const double k22 = p->k[1][1];
   c[14] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[15] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[16] = x4;
   const double par0 = -x4;
   c[17] = par0;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par1 = -x9;
   c[18] = par1;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par2 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[19] = par2;
   const double plant_g = p->plant.g;
   const double x14 = plant_g*plant_m2;
   const double par3 = plant_d2*x14;
   c[20] = par3;
   const double friction_eps = p->friction_eps;
   const double x16 = 1.0/friction_eps;
   c[21] = x16;
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double x22 = ctrl_l1*ctrl_m2;
   c[22] = x22;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x23 = ctrl_d2*x22;
   c[23] = x23;
   const double par4 = ctrl_d2*ctrl_g*ctrl_m2;
   c[24] = par4;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x25 = ctrl_d2*ctrl_d2;
   const double x26 = ctrl_m2*x25;
   const double x27 = ctrl_I2 + x26;
   c[25] = x27;
   const double kd2 = p->kd[1];
   const double par5 = -kd2;
   c[26] = par5;
   const double kp2 = p->kp[1];
   const double par6 = -kp2;
   c[27] = par6;
   const double kd1 = p->kd[0];
   const double par7 = -kd1;
   c[28] = par7;
   const double kp1 = p->kp[0];
   const double par8 = -kp1;
   c[29] = par8;
   const double par9 = -tau_max2;
   c[30] = par9;
   const double friction_b2 = p->friction_b[1];
   const double par10 = -friction_b2;
   c[31] = par10;
   const double par11 = -x0;
   c[32] = par11;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0];
   const double x38 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x39 = ctrl_l1*ctrl_l1;
   const double x40 = ctrl_m2*x39;
   const double par12 = ctrl_I1 + x27 + x38 + x40;
   c[33] = par12;
   const double par13 = ctrl_d1*ctrl_m1;
   c[34] = par13;
   const double par14 = -tau_max1;
   c[35] = par14;
   const double friction_b1 = p->friction_b[0];
   const double par15 = -friction_b1;
   c[36] = par15;
   const double par16 = -x14;
   c[37] = par16;
   const double par17 = -plant_d1*plant_g*plant_m1;
   c[38] = par17;
   const double par18 = 2*plant_d2*plant_l1*plant_m2;
   c[39] = par18;
   const double x50 = x25*x39*(ctrl_m2*ctrl_m2);
   const double par19 = -x50;
   c[40] = par19;
   const double par20 = ctrl_I1*ctrl_I2 + ctrl_I1*x26 + ctrl_I2*x38 + ctrl_I2*x40 + x26*x38 + x50;
   c[41] = par20;
   const double par21 = plant_I1 + x4 + x6 + x8;
   c[42] = par21;
   const double par22 = ctrl_d2*ctrl_l1*ctrl_m2;
   c[43] = par22;
   c[44] = p->r[0][0];
   c[45] = p->r[0][1];
   c[46] = p->r[1][0];
   c[47] = p->r[1][1];
   return 48;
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
   const double x4 = pc[16], par0 = pc[17], x0 = pc[15];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = par0 - x1;
   const double friction_fc2 = pc[11], par10 = pc[31], par11 = pc[32], x16 = pc[21], par1 = pc[18], par2 = pc[19];
   const double q2dot = state[3];
   const double x10 = cos_q2*cos_q2;
   const double x11 = 1.0/(par1*x10 + par2);
   const double sin_q2 = trig[2];
   const double x12 = sin_q2*(q1dot*q1dot);
   const double par3 = pc[20];
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x13 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = par3*x13;
   const double tau_load2 = pc[10], k11 = pc[7], k21 = pc[13];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[44] * state[1];
      q1_del2 = state[0] - pc[45] * state[1];
      q2_del1 = state[2] - pc[46] * state[3];
      q2_del2 = state[2] - pc[47] * state[3];
   }
   const double x17 = k11*q1_del1 + k21*q2_del1;
   const double plant_l2 = pc[1];
   const double x18 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[8], k22 = pc[14];
   const double x19 = k12*q1_del2 + k22*q2_del2;
   const double x20 = plant_l2*x13;
   const double x21 = tau_load2 - x17*x18 - x19*x20;
   const double par9 = pc[30], tau_max2 = pc[12], x23 = pc[23], x27 = pc[25], par4 = pc[24];
   const double x24 = par4*x13;
   const double par5 = pc[26], par6 = pc[27];
   const double q2 = state[2];
   const double q2d = ref[1], q2d_ddot = ref[5], q2d_dot = ref[3];
   const double x28 = par5*(-q2d_dot + q2dot) + par6*(q2 - q2d) + q2d_ddot;
   const double x29 = cos_q2*x23;
   const double x30 = x27 + x29;
   const double alpha2 = pc[9];
   const double xi2 = state[5];
   const double x31 = alpha2*(q1dot*x30 + q2dot*x27 - xi2);
   const double par7 = pc[28], par8 = pc[29];
   const double q1 = state[0];
   const double q1d = ref[0], q1d_ddot = ref[4], q1d_dot = ref[2];
   const double x32 = par7*(-q1d_dot + q1dot) + par8*(q1 - q1d) + q1d_ddot;
   const double x33 = fmin(fmax(x12*x23 + x24 + x27*x28 + x30*x32 - x31, par9), tau_max2);
   const double x34 = x11*(dist_on*x21 + par10*q2dot + par11*x12 - x15 + x33 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x16)
   )));
   const double friction_fc1 = pc[5], par15 = pc[36], par16 = pc[37], par17 = pc[38], par18 = pc[39];
   const double plant_l1 = pc[0];
   const double x35 = plant_l1*sin_q1;
   const double x36 = sin_q2*(q2dot*q2dot);
   const double tau_load1 = pc[4];
   const double x37 = tau_load1 + x17*(cos_q1*plant_l1 + x18) + x19*(x20 + x35);
   const double par14 = pc[35], tau_max1 = pc[6], par12 = pc[33];
   const double x41 = par12 + 2*x29;
   const double x42 = sin_q2*x23;
   const double par13 = pc[34], x22 = pc[22], alpha1 = pc[3];
   const double xi1 = state[4];
   const double x43 = alpha1*(q1dot*x41 + q2dot*x30 - xi1);
   const double ctrl_g = pc[2];
   const double x44 = ctrl_g*sin_q1;
   const double x45 = par13*x44 + x22*x44 + x24 - x43;
   const double x46 = fmin(fmax(-2*q1dot*q2dot*x42 + x23*x36 + x28*x30 + x32*x41 + x45, par14), tau_max1);
   const double x47 = -x46;
   const double x48 = x11*(dist_on*x37 + par11*x36 + par15*q1dot + par16*x35 + par17*sin_q1 + par18*q1dot*q2dot*sin_q2 - x15 - x47 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x16)
   )));
   dx[1] = x34*x5 + x4*x48;
   dx[2] = q2dot;
   const double par21 = pc[42];
   dx[3] = x34*(par21 + 2*x1) + x48*x5;
   dx[4] = -x45 - x47;
   const double par22 = pc[43];
   dx[5] = q1dot*(par22*q2dot*sin_q2 - q1dot*x42) - x24 + x31 + x33;
   if (out) {
      out[0] = x46;
      out[1] = x33;
      out[2] = dist_on*x37;
      out[3] = dist_on*x21;
      const double x49 = -x30;
      const double par19 = pc[40], par20 = pc[41];
      const double x51 = 1.0/(par19*x10 + par20);
      const double x52 = x31*x51;
      const double x53 = x43*x51;
      out[4] = x27*x53 + x49*x52;
      out[5] = x41*x52 + x49*x53;
      out[6] = x43;
      out[7] = x31;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_hgo_do_momentum_lagrangian (derive/constants.py), once per parameter
 * set into c[41], which the closed loop reads as its params. c NULL: the count only. */
int exo2_hgo_do_momentum_lagrangian_constants(const void * params, double * c)
{
   if (!c)
      return 41;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double ctrl_g = p->ctrl.g;
   c[2] = ctrl_g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   c[3] = hgo_uses_tauhat;
   const double alpha1 = p->alpha[0];
   c[4] = alpha1;
   const double tau_load1 = p->tau_load[0];
   c[5] = tau_load1;
   const double k11 = p->k[0][0];
   c[6] = k11;
   const double k12 = p->k[0][1];
   c[7] = k12;
   const double alpha2 = p->alpha[1];
   c[8] = alpha2;
   const double tau_load2 = p->tau_load[1];
   c[9] = tau_load2;
   const double k21 = p->k[1][0];
   c[10] = k21;
   const double k22 = p->k[1][1];
   c[11] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[12] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[13] = x4;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par0 = -x9;
   c[14] = par0;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par1 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[15] = par1;
   const double plant_g = p->plant.g;
   const double x17 = plant_g*plant_m2;
   const double par2 = plant_d2*x17;
   c[16] = par2;
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double x20 = ctrl_l1*ctrl_m2;
   c[17] = x20;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x21 = ctrl_d2*x20;
   c[18] = x21;
   const double par3 = ctrl_d2*ctrl_g*ctrl_m2;
   c[19] = par3;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x25 = ctrl_d2*ctrl_d2;
   const double x26 = ctrl_m2*x25;
   const double x27 = ctrl_I2 + x26;
   c[20] = x27;
   const double kd2 = p->kd[1];
   const double par4 = -kd2;
   c[21] = par4;
   const double kp2 = p->kp[1];
   const double par5 = -kp2;
   c[22] = par5;
   const double kd1 = p->kd[0];
   const double par6 = -kd1;
   c[23] = par6;
   const double kp1 = p->kp[0];
   const double par7 = -kp1;
   c[24] = par7;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0];
   const double x45 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x46 = ctrl_l1*ctrl_l1;
   const double x47 = ctrl_m2*x46;
   const double par8 = ctrl_I1 + x27 + x45 + x47;
   c[25] = par8;
   const double par9 = ctrl_d1*ctrl_m1;
   c[26] = par9;
   const double par10 = -x17;
   c[27] = par10;
   const double par11 = -plant_d1*plant_g*plant_m1;
   c[28] = par11;
   const double x56 = x25*x46*(ctrl_m2*ctrl_m2);
   const double par12 = -x56;
   c[29] = par12;
   const double par13 = ctrl_I1*ctrl_I2 + ctrl_I1*x26 + ctrl_I2*x45 + ctrl_I2*x47 + x26*x45 + x56;
   c[30] = par13;
   const double par14 = plant_I1 + x4 + x6 + x8;
   c[31] = par14;
   const double theta1 = p->theta[0];
   const double par15 = -2*theta1;
   c[32] = par15;
   const double par16 = -(theta1*theta1);
   c[33] = par16;
   const double theta2 = p->theta[1];
   const double par17 = -2*theta2;
   c[34] = par17;
   const double par18 = -(theta2*theta2);
   c[35] = par18;
   const double par19 = ctrl_d2*ctrl_l1*ctrl_m2;
   c[36] = par19;
   c[37] = p->r[0][0];
   c[38] = p->r[0][1];
   c[39] = p->r[1][0];
   c[40] = p->r[1][1];
   return 41;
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
   const double x4 = pc[13], x0 = pc[12];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = x1 + x4;
   const double par0 = pc[14], par1 = pc[15];
   const double x10 = 1.0/(par0*(cos_q2*cos_q2) + par1);
   const double tau_load2 = pc[9], k11 = pc[6], k21 = pc[10];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[37] * state[1];
      q1_del2 = state[0] - pc[38] * state[1];
      q2_del1 = state[2] - pc[39] * state[3];
      q2_del2 = state[2] - pc[40] * state[3];
   }
   const double x11 = k11*q1_del1 + k21*q2_del1;
   const double cos_q1 = trig[1], sin_q1 = trig[0], sin_q2 = trig[2];
   const double plant_l2 = pc[1];
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[7], k22 = pc[11];
   const double x13 = k12*q1_del2 + k22*q2_del2;
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = dist_on*(tau_load2 - x11*x12 - x13*x15);
   const double par2 = pc[16];
   const double x18 = par2*x14;
   const double x19 = sin_q2*x0;
   const double what1 = state[5];
   const double sin_qhat2 = trig[6];
   const double x21 = pc[18];
   const double x22 = sin_qhat2*x21;
   const double x23 = x22*(what1*what1);
   const double cos_qhat1 = trig[5], cos_qhat2 = trig[7], sin_qhat1 = trig[4];
   const double par3 = pc[19];
   const double x24 = par3*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double alpha2 = pc[8], x27 = pc[20];
   const double what2 = state[7], xi2 = state[9];
   const double x28 = cos_qhat2*x21;
   const double x29 = x27 + x28;
   const double x30 = -x29;
   const double x31 = alpha2*(what1*x30 + what2*x27 - xi2);
   const double par4 = pc[21], par5 = pc[22];
   const double q2d = ref[1], q2d_ddot = ref[5], q2d_dot = ref[3];
   const double x32 = -what2;
   const double qhat2 = state[6];
   const double x33 = -qhat2;
   const double x34 = par4*(-q2d_dot - x32) + par5*(-q2d - x33) + q2d_ddot;
   const double par6 = pc[23], par7 = pc[24];
   const double q1d = ref[0], q1d_ddot = ref[4], q1d_dot = ref[2];
   const double x35 = -what1;
   const double qhat1 = state[4];
   const double x36 = -qhat1;
   const double x37 = par6*(-q1d_dot - x35) + par7*(-q1d - x36) + q1d_ddot;
   const double x38 = x27*x34 + x30*x37;
   const double x39 = -x31 + x38;
   const double x40 = x23 - x24 + x39;
   const double x41 = x10*(x16 + x18 - x19*q1dot*q1dot + x40);
   const double par10 = pc[27], par11 = pc[28], plant_l1 = pc[0];
   const double q2dot = state[3];
   const double x42 = plant_l1*sin_q1;
   const double tau_load1 = pc[5];
   const double x43 = dist_on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x42));
   const double par9 = pc[26], x20 = pc[17], ctrl_g = pc[2];
   const double x44 = ctrl_g*sin_qhat1;
   const double alpha1 = pc[4], par8 = pc[25];
   const double xi1 = state[8];
   const double x48 = par8 + 2*x28;
   const double x49 = alpha1*(what1*x48 + what2*x30 - xi1);
   const double x50 = x30*x34 + x37*x48;
   const double x51 = -x49 + x50;
   const double x52 = -2*what1*what2*x22 + x22*(what2*what2);
   const double x53 = par9*x44 + x20*x44 + x24 + x51 + x52;
   const double x54 = x10*(par10*x42 + par11*sin_q1 + 2*q1dot*q2dot*x19 - x18 - x19*q2dot*q2dot + x43 + x53);
   dx[1] = x4*x54 + x41*x5;
   dx[2] = q2dot;
   const double par14 = pc[31];
   dx[3] = x41*(par14 + 2*x1) + x5*x54;
   const double par15 = pc[32];
   const double q1 = state[0];
   const double x55 = -q1 - x36;
   dx[4] = par15*x55 - x35;
   const double hgo_uses_tauhat = pc[3], par16 = pc[33], par12 = pc[29], par13 = pc[30];
   const double x57 = 1.0/(par12*(cos_qhat2*cos_qhat2) + par13);
   const double x58 = x31*x57;
   const double x59 = x49*x57;
   const double x60 = x27*x59 + x29*x58;
   const double x61 = 1.0/(x27*x48 - (x30*x30));
   dx[5] = hgo_uses_tauhat*x60 + par16*x55 + x61*(x27*x51 - x30*x39);
   const double par17 = pc[34];
   const double q2 = state[2];
   const double x62 = -q2 - x33;
   dx[6] = par17*x62 - x32;
   const double par18 = pc[35];
   const double x63 = x29*x59 + x48*x58;
   dx[7] = hgo_uses_tauhat*x63 + par18*x62 + x61*(-x30*x51 + x39*x48);
   dx[8] = x50 + x52;
   const double par19 = pc[36];
   dx[9] = what1*(par19*sin_qhat2*what2 - what1*x22) + x23 + x38;
   if (out) {
      out[0] = x53;
      out[1] = x40;
      out[2] = x43;
      out[3] = x16;
      out[4] = x60;
      out[5] = x63;
      out[6] = x49;
      out[7] = x31;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_hgo_do_momentum_lagrangian_x (derive/constants.py), once per parameter
 * set into c[51], which the closed loop reads as its params. c NULL: the count only. */
int exo2_hgo_do_momentum_lagrangian_x_constants(const void * params, double * c)
{
   if (!c)
      return 51;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double ctrl_g = p->ctrl.g;
   c[2] = ctrl_g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   c[3] = hgo_uses_tauhat;
   const double alpha1 = p->alpha[0];
   c[4] = alpha1;
   const double tau_load1 = p->tau_load[0];
   c[5] = tau_load1;
   const double friction_fc1 = p->friction_fc[0];
   c[6] = friction_fc1;
   const double tau_max1 = p->tau_max[0];
   c[7] = tau_max1;
   const double k11 = p->k[0][0];
   c[8] = k11;
   const double k12 = p->k[0][1];
   c[9] = k12;
   const double alpha2 = p->alpha[1];
   c[10] = alpha2;
   const double tau_load2 = p->tau_load[1];
   c[11] = tau_load2;
   const double friction_fc2 = p->friction_fc[1];
   c[12] = friction_fc2;
   const double tau_max2 = p->tau_max[1];
   c[13] = tau_max2;
   const double k21 = p->k[1][0];
   c[14] = k21;
   const double k22 = p->k[1][1];
   c[15] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[16] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[17] = x4;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par0 = -x9;
   c[18] = par0;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par1 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[19] = par1;
   const double plant_g = p->plant.g;
   const double x13 = plant_g*plant_m2;
   const double par2 = plant_d2*x13;
   c[20] = par2;
   const double friction_eps = p->friction_eps;
   const double x15 = 1.0/friction_eps;
   c[21] = x15;
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double x21 = ctrl_l1*ctrl_m2;
   c[22] = x21;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x22 = ctrl_d2*x21;
   c[23] = x22;
   const double par3 = ctrl_d2*ctrl_g*ctrl_m2;
   c[24] = par3;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x26 = ctrl_d2*ctrl_d2;
   const double x27 = ctrl_m2*x26;
   const double x28 = ctrl_I2 + x27;
   c[25] = x28;
   const double kd2 = p->kd[1];
   const double par4 = -kd2;
   c[26] = par4;
   const double kp2 = p->kp[1];
   const double par5 = -kp2;
   c[27] = par5;
   const double kd1 = p->kd[0];
   const double par6 = -kd1;
   c[28] = par6;
   const double kp1 = p->kp[0];
   const double par7 = -kp1;
   c[29] = par7;
   const double par8 = -tau_max2;
   c[30] = par8;
   const double friction_b2 = p->friction_b[1];
   const double par9 = -friction_b2;
   c[31] = par9;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0];
   const double x43 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x44 = ctrl_l1*ctrl_l1;
   const double x45 = ctrl_m2*x44;
   const double par10 = ctrl_I1 + x28 + x43 + x45;
   c[32] = par10;
   const double par11 = ctrl_d1*ctrl_m1;
   c[33] = par11;
   const double par12 = -tau_max1;
   c[34] = par12;
   const double friction_b1 = p->friction_b[0];
   const double par13 = -friction_b1;
   c[35] = par13;
   const double par14 = -x13;
   c[36] = par14;
   const double par15 = -plant_d1*plant_g*plant_m1;
   c[37] = par15;
   const double par16 = 2*plant_d2*plant_l1*plant_m2;
   c[38] = par16;
   const double x57 = x26*x44*(ctrl_m2*ctrl_m2);
   const double par17 = -x57;
   c[39] = par17;
   const double par18 = ctrl_I1*ctrl_I2 + ctrl_I1*x27 + ctrl_I2*x43 + ctrl_I2*x45 + x27*x43 + x57;
   c[40] = par18;
   const double par19 = plant_I1 + x4 + x6 + x8;
   c[41] = par19;
   const double theta1 = p->theta[0];
   const double par20 = -2*theta1;
   c[42] = par20;
   const double par21 = -(theta1*theta1);
   c[43] = par21;
   const double theta2 = p->theta[1];
   const double par22 = -2*theta2;
   c[44] = par22;
   const double par23 = -(theta2*theta2);
   c[45] = par23;
   const double par24 = ctrl_d2*ctrl_l1*ctrl_m2;
   c[46] = par24;
   c[47] = p->r[0][0];
   c[48] = p->r[0][1];
   c[49] = p->r[1][0];
   c[50] = p->r[1][1];
   return 51;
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
   const double x4 = pc[17], x0 = pc[16];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = x1 + x4;
   const double friction_fc2 = pc[12], par9 = pc[31], x15 = pc[21], par0 = pc[18], par1 = pc[19];
   const double q2dot = state[3];
   const double x10 = 1.0/(par0*(cos_q2*cos_q2) + par1);
   const double sin_q2 = trig[2];
   const double x11 = sin_q2*x0;
   const double par2 = pc[20];
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x14 = par2*x12;
   const double tau_load2 = pc[11], k11 = pc[8], k21 = pc[14];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[47] * state[1];
      q1_del2 = state[0] - pc[48] * state[1];
      q2_del1 = state[2] - pc[49] * state[3];
      q2_del2 = state[2] - pc[50] * state[3];
   }
   const double x16 = k11*q1_del1 + k21*q2_del1;
   const double plant_l2 = pc[1];
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[9], k22 = pc[15];
   const double x18 = k12*q1_del2 + k22*q2_del2;
   const double x19 = plant_l2*x12;
   const double x20 = dist_on*(tau_load2 - x16*x17 - x18*x19);
   const double par8 = pc[30], tau_max2 = pc[13], x28 = pc[25], x22 = pc[23];
   const double what1 = state[5];
   const double sin_qhat2 = trig[6];
   const double x23 = sin_qhat2*x22;
   const double x24 = x23*(what1*what1);
   const double cos_qhat1 = trig[5], cos_qhat2 = trig[7], sin_qhat1 = trig[4];
   const double par3 = pc[24];
   const double x25 = par3*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double par4 = pc[26], par5 = pc[27];
   const double q2d = ref[1], q2d_ddot = ref[5], q2d_dot = ref[3];
   const double what2 = state[7];
   const double x29 = -what2;
   const double qhat2 = state[6];
   const double x30 = -qhat2;
   const double x31 = par4*(-q2d_dot - x29) + par5*(-q2d - x30) + q2d_ddot;
   const double x32 = cos_qhat2*x22;
   const double x33 = x28 + x32;
   const double x34 = -x33;
   const double alpha2 = pc[10];
   const double xi2 = state[9];
   const double x35 = alpha2*(what1*x34 + what2*x28 - xi2);
   const double par6 = pc[28], par7 = pc[29];
   const double q1d = ref[0], q1d_ddot = ref[4], q1d_dot = ref[2];
   const double x36 = -what1;
   const double qhat1 = state[4];
   const double x37 = -qhat1;
   const double x38 = par6*(-q1d_dot - x36) + par7*(-q1d - x37) + q1d_ddot;
   const double x39 = fmin(fmax(x24 - x25 + x28*x31 + x34*x38 - x35, par8), tau_max2);
   const double x40 = x10*(par9*q2dot - x11*q1dot*q1dot + x14 + x20 + x39 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double friction_fc1 = pc[6], par13 = pc[35], par14 = pc[36], par15 = pc[37], par16 = pc[38];
   const double plant_l1 = pc[0];
   const double x41 = plant_l1*sin_q1;
   const double tau_load1 = pc[5];
   const double x42 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x41);
   const double par12 = pc[34], tau_max1 = pc[7], par10 = pc[32];
   const double x46 = par10 + 2*x32;
   const double alpha1 = pc[4];
   const double xi1 = state[8];
   const double x47 = alpha1*(what1*x46 + what2*x34 - xi1);
   const double x48 = -x47;
   const double par11 = pc[33], ctrl_g = pc[2];
   const double x49 = ctrl_g*sin_qhat1;
   const double x50 = par11*x49;
   const double x21 = pc[22];
   const double x51 = x21*x49;
   const double x52 = -2*what1*what2*x23 + x23*(what2*what2);
   const double x53 = fmin(fmax(x25 + x31*x34 + x38*x46 + x48 + x50 + x51 + x52, par12), tau_max1);
   const double x54 = -x53;
   const double x55 = x10*(dist_on*x42 + par13*q1dot + par14*x41 + par15*sin_q1 + par16*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x14 - x54 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   dx[1] = x4*x55 + x40*x5;
   dx[2] = q2dot;
   const double par19 = pc[41];
   dx[3] = x40*(par19 + 2*x1) + x5*x55;
   const double par20 = pc[42];
   const double q1 = state[0];
   const double x56 = -q1 - x37;
   dx[4] = par20*x56 - x36;
   const double hgo_uses_tauhat = pc[3], par21 = pc[43], par17 = pc[39], par18 = pc[40];
   const double x58 = 1.0/(par17*(cos_qhat2*cos_qhat2) + par18);
   const double x59 = x35*x58;
   const double x60 = x47*x58;
   const double x61 = x28*x60 + x33*x59;
   const double x62 = 1.0/(x28*x46 - (x34*x34));
   const double x63 = x25 + x39;
   const double x64 = -x24 + x63;
   const double x65 = x25 + x50 + x51 + x54;
   const double x66 = -x52 - x65;
   dx[5] = hgo_uses_tauhat*x61 + par21*x56 + x62*(x28*x66 - x34*x64);
   const double par22 = pc[44];
   const double q2 = state[2];
   const double x67 = -q2 - x30;
   dx[6] = par22*x67 - x29;
   const double par23 = pc[45];
   const double x68 = x33*x60 + x46*x59;
   dx[7] = hgo_uses_tauhat*x68 + par23*x67 + x62*(-x34*x66 + x46*x64);
   dx[8] = -x48 - x65;
   const double par24 = pc[46];
   dx[9] = what1*(par24*sin_qhat2*what2 - what1*x23) + x35 + x63;
   if (out) {
      out[0] = x53;
      out[1] = x39;
      out[2] = dist_on*x42;
      out[3] = x20;
      out[4] = x61;
      out[5] = x68;
      out[6] = x47;
      out[7] = x35;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_hgo_do_momentum_paper (derive/constants.py), once per parameter
 * set into c[42], which the closed loop reads as its params. c NULL: the count only. */
int exo2_hgo_do_momentum_paper_constants(const void * params, double * c)
{
   if (!c)
      return 42;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double ctrl_g = p->ctrl.g;
   c[2] = ctrl_g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   c[3] = hgo_uses_tauhat;
   const double alpha1 = p->alpha[0];
   c[4] = alpha1;
   const double tau_load1 = p->tau_load[0];
   c[5] = tau_load1;
   const double k11 = p->k[0][0];
   c[6] = k11;
   const double k12 = p->k[0][1];
   c[7] = k12;
   const double alpha2 = p->alpha[1];
   c[8] = alpha2;
   const double tau_load2 = p->tau_load[1];
   c[9] = tau_load2;
   const double k21 = p->k[1][0];
   c[10] = k21;
   const double k22 = p->k[1][1];
   c[11] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[12] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[13] = x4;
   const double par0 = -x4;
   c[14] = par0;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par1 = -x9;
   c[15] = par1;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par2 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[16] = par2;
   const double plant_g = p->plant.g;
   const double x17 = plant_g*plant_m2;
   const double par3 = -plant_d2*x17;
   c[17] = par3;
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double x20 = ctrl_l1*ctrl_m2;
   c[18] = x20;
   const double ctrl_d2 = p->ctrl.d[1];
   const double x21 = ctrl_d2*x20;
   c[19] = x21;
   const double par4 = ctrl_d2*ctrl_g*ctrl_m2;
   c[20] = par4;
   const double ctrl_I2 = p->ctrl.I[1];
   const double x25 = ctrl_d2*ctrl_d2;
   const double x26 = ctrl_m2*x25;
   const double x27 = ctrl_I2 + x26;
   c[21] = x27;
   const double kd2 = p->kd[1];
   const double par5 = -kd2;
   c[22] = par5;
   const double kp2 = p->kp[1];
   const double par6 = -kp2;
   c[23] = par6;
   const double kd1 = p->kd[0];
   const double par7 = -kd1;
   c[24] = par7;
   const double kp1 = p->kp[0];
   const double par8 = -kp1;
   c[25] = par8;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0];
   const double x44 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x45 = ctrl_l1*ctrl_l1;
   const double x46 = ctrl_m2*x45;
   const double par9 = ctrl_I1 + x27 + x44 + x46;
   c[26] = par9;
   const double par10 = ctrl_d1*ctrl_m1;
   c[27] = par10;
   const double par11 = -x17;
   c[28] = par11;
   const double par12 = -plant_d1*plant_g*plant_m1;
   c[29] = par12;
   const double x56 = x25*x45*(ctrl_m2*ctrl_m2);
   const double par13 = -x56;
   c[30] = par13;
   const double par14 = ctrl_I1*ctrl_I2 + ctrl_I1*x26 + ctrl_I2*x44 + ctrl_I2*x46 + x26*x44 + x56;
   c[31] = par14;
   const double par15 = plant_I1 + x4 + x6 + x8;
   c[32] = par15;
   const double theta1 = p->theta[0];
   const double par16 = -2*theta1;
   c[33] = par16;
   const double par17 = -(theta1*theta1);
   c[34] = par17;
   const double theta2 = p->theta[1];
   const double par18 = -2*theta2;
   c[35] = par18;
   const double par19 = -(theta2*theta2);
   c[36] = par19;
   const double par20 = ctrl_d2*ctrl_l1*ctrl_m2;
   c[37] = par20;
   c[38] = p->r[0][0];
   c[39] = p->r[0][1];
   c[40] = p->r[1][0];
   c[41] = p->r[1][1];
   return 42;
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
   const double x4 = pc[13], par0 = pc[14], x0 = pc[12];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = par0 - x1;
   const double par1 = pc[15], par2 = pc[16];
   const double x10 = 1.0/(par1*(cos_q2*cos_q2) + par2);
   const double tau_load2 = pc[9], k11 = pc[6], k21 = pc[10];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[38] * state[1];
      q1_del2 = state[0] - pc[39] * state[1];
      q2_del1 = state[2] - pc[40] * state[3];
      q2_del2 = state[2] - pc[41] * state[3];
   }
   const double x11 = k11*q1_del1 + k21*q2_del1;
   const double cos_q1 = trig[1], sin_q1 = trig[0], sin_q2 = trig[2];
   const double plant_l2 = pc[1];
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[7], k22 = pc[11];
   const double x13 = k12*q1_del2 + k22*q2_del2;
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = dist_on*(tau_load2 - x11*x12 - x13*x15);
   const double par3 = pc[17];
   const double x18 = par3*x14;
   const double x19 = sin_q2*x0;
   const double what1 = state[5];
   const double sin_qhat2 = trig[6];
   const double x21 = pc[19];
   const double x22 = sin_qhat2*x21;
   const double x23 = x22*(what1*what1);
   const double cos_qhat1 = trig[5], cos_qhat2 = trig[7], sin_qhat1 = trig[4];
   const double par4 = pc[20];
   const double x24 = par4*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double alpha2 = pc[8], x27 = pc[21];
   const double what2 = state[7], xi2 = state[9];
   const double x28 = cos_qhat2*x21;
   const double x29 = x27 + x28;
   const double x30 = alpha2*(what1*x29 + what2*x27 - xi2);
   const double par5 = pc[22], par6 = pc[23];
   const double q2d = ref[1], q2d_ddot = ref[5], q2d_dot = ref[3];
   const double x31 = -what2;
   const double qhat2 = state[6];
   const double x32 = -qhat2;
   const double x33 = par5*(-q2d_dot - x31) + par6*(-q2d - x32) + q2d_ddot;
   const double par7 = pc[24], par8 = pc[25];
   const double q1d = ref[0], q1d_ddot = ref[4], q1d_dot = ref[2];
   const double x34 = -what1;
   const double qhat1 = state[4];
   const double x35 = -qhat1;
   const double x36 = par7*(-q1d_dot - x34) + par8*(-q1d - x35) + q1d_ddot;
   const double x37 = x27*x33 + x29*x36;
   const double x38 = -x30 + x37;
   const double x39 = x23 + x24 + x38;
   const double x40 = x10*(x16 + x18 - x19*q1dot*q1dot + x39);
   const double par11 = pc[28], par12 = pc[29], plant_l1 = pc[0];
   const double q2dot = state[3];
   const double x41 = plant_l1*sin_q1;
   const double tau_load1 = pc[5];
   const double x42 = dist_on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x41));
   const double par10 = pc[27], x20 = pc[18], ctrl_g = pc[2];
   const double x43 = ctrl_g*sin_qhat1;
   const double alpha1 = pc[4], par9 = pc[26];
   const double xi1 = state[8];
   const double x47 = par9 + 2*x28;
   const double x48 = alpha1*(what1*x47 + what2*x29 - xi1);
   const double x49 = x29*x33 + x36*x47;
   const double x50 = -x48 + x49;
   const double x51 = -2*what1*what2*x22 + x22*(what2*what2);
   const double x52 = par10*x43 + x20*x43 + x24 + x50 + x51;
   const double x53 = x10*(par11*x41 + par12*sin_q1 + 2*q1dot*q2dot*x19 + x18 - x19*q2dot*q2dot + x42 + x52);
   dx[1] = x4*x53 + x40*x5;
   dx[2] = q2dot;
   const double par15 = pc[32];
   dx[3] = x40*(par15 + 2*x1) + x5*x53;
   const double par16 = pc[33];
   const double q1 = state[0];
   const double x54 = -q1 - x35;
   dx[4] = par16*x54 - x34;
   const double hgo_uses_tauhat = pc[3], par17 = pc[34];
   const double x55 = -x29;
   const double par13 = pc[30], par14 = pc[31];
   const double x57 = 1.0/(par13*(cos_qhat2*cos_qhat2) + par14);
   const double x58 = x30*x57;
   const double x59 = x48*x57;
   const double x60 = x27*x59 + x55*x58;
   const double x61 = 1.0/(x27*x47 - (x29*x29));
   dx[5] = hgo_uses_tauhat*x60 + par17*x54 + x61*(x27*x50 - x29*x38);
   const double par18 = pc[35];
   const double q2 = state[2];
   const double x62 = -q2 - x32;
   dx[6] = par18*x62 - x31;
   const double par19 = pc[36];
   const double x63 = x47*x58 + x55*x59;
   dx[7] = hgo_uses_tauhat*x63 + par19*x62 + x61*(-x29*x50 + x38*x47);
   dx[8] = x49 + x51;
   const double par20 = pc[37];
   dx[9] = what1*(par20*sin_qhat2*what2 - what1*x22) + x23 + x37;
   if (out) {
      out[0] = x52;
      out[1] = x39;
      out[2] = x42;
      out[3] = x16;
      out[4] = x60;
      out[5] = x63;
      out[6] = x48;
      out[7] = x30;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}

/* The parameter-only values of exo2_hgo_do_momentum_paper_x (derive/constants.py), once per parameter
 * set into c[52], which the closed loop reads as its params. c NULL: the count only. */
int exo2_hgo_do_momentum_paper_x_constants(const void * params, double * c)
{
   if (!c)
      return 52;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_l1 = p->plant.l[0];
   c[0] = plant_l1;
   const double plant_l2 = p->plant.l[1];
   c[1] = plant_l2;
   const double ctrl_g = p->ctrl.g;
   c[2] = ctrl_g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   c[3] = hgo_uses_tauhat;
   const double alpha1 = p->alpha[0];
   c[4] = alpha1;
   const double tau_load1 = p->tau_load[0];
   c[5] = tau_load1;
   const double friction_fc1 = p->friction_fc[0];
   c[6] = friction_fc1;
   const double tau_max1 = p->tau_max[0];
   c[7] = tau_max1;
   const double k11 = p->k[0][0];
   c[8] = k11;
   const double k12 = p->k[0][1];
   c[9] = k12;
   const double alpha2 = p->alpha[1];
   c[10] = alpha2;
   const double tau_load2 = p->tau_load[1];
   c[11] = tau_load2;
   const double friction_fc2 = p->friction_fc[1];
   c[12] = friction_fc2;
   const double tau_max2 = p->tau_max[1];
   c[13] = tau_max2;
   const double k21 = p->k[1][0];
   c[14] = k21;
   const double k22 = p->k[1][1];
   c[15] = k22;
   const double plant_d2 = p->plant.d[1];
   const double plant_m2 = p->plant.m[1];
   const double x0 = plant_d2*plant_l1*plant_m2;
   c[16] = x0;
   const double plant_I2 = p->plant.I[1];
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   c[17] = x4;
   const double par0 = -x4;
   c[18] = par0;
   const double x7 = plant_l1*plant_l1;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double par1 = -x9;
   c[19] = par1;
   const double plant_I1 = p->plant.I[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m1 = p->plant.m[0];
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_m2*x7;
   const double par2 = plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9;
   c[20] = par2;
   const double plant_g = p->plant.g;
   const double x13 = plant_g*plant_m2;
   const double par3 = plant_d2*x13;
   c[21] = par3;
   const double friction_eps = p->friction_eps;
   const double x15 = 1.0/friction_eps;
   c[22] = x15;
   const double ctrl_I2 = p->ctrl.I[1];
   const double ctrl_m2 = p->ctrl.m[1];
   const double ctrl_d2 = p->ctrl.d[1];
   const double x21 = ctrl_d2*ctrl_d2;
   const double x22 = ctrl_m2*x21;
   const double x23 = ctrl_I2 + x22;
   c[23] = x23;
   const double kd2 = p->kd[1];
   const double par4 = -kd2;
   c[24] = par4;
   const double kp2 = p->kp[1];
   const double par5 = -kp2;
   c[25] = par5;
   const double ctrl_l1 = p->ctrl.l[0];
   const double x27 = ctrl_l1*ctrl_m2;
   c[26] = x27;
   const double x28 = ctrl_d2*x27;
   c[27] = x28;
   const double kd1 = p->kd[0];
   const double par6 = -kd1;
   c[28] = par6;
   const double kp1 = p->kp[0];
   const double par7 = -kp1;
   c[29] = par7;
   const double par8 = ctrl_d2*ctrl_g*ctrl_m2;
   c[30] = par8;
   const double par9 = -tau_max2;
   c[31] = par9;
   const double friction_b2 = p->friction_b[1];
   const double par10 = -friction_b2;
   c[32] = par10;
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_m1 = p->ctrl.m[0];
   const double x43 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x44 = ctrl_l1*ctrl_l1;
   const double x45 = ctrl_m2*x44;
   const double par11 = ctrl_I1 + x23 + x43 + x45;
   c[33] = par11;
   const double par12 = ctrl_d1*ctrl_m1;
   c[34] = par12;
   const double par13 = -tau_max1;
   c[35] = par13;
   const double friction_b1 = p->friction_b[0];
   const double par14 = -friction_b1;
   c[36] = par14;
   const double par15 = -x13;
   c[37] = par15;
   const double par16 = -plant_d1*plant_g*plant_m1;
   c[38] = par16;
   const double par17 = 2*plant_d2*plant_l1*plant_m2;
   c[39] = par17;
   const double x58 = x21*x44*(ctrl_m2*ctrl_m2);
   const double par18 = -x58;
   c[40] = par18;
   const double par19 = ctrl_I1*ctrl_I2 + ctrl_I1*x22 + ctrl_I2*x43 + ctrl_I2*x45 + x22*x43 + x58;
   c[41] = par19;
   const double par20 = plant_I1 + x4 + x6 + x8;
   c[42] = par20;
   const double theta1 = p->theta[0];
   const double par21 = -2*theta1;
   c[43] = par21;
   const double par22 = -(theta1*theta1);
   c[44] = par22;
   const double theta2 = p->theta[1];
   const double par23 = -2*theta2;
   c[45] = par23;
   const double par24 = -(theta2*theta2);
   c[46] = par24;
   const double par25 = ctrl_d2*ctrl_l1*ctrl_m2;
   c[47] = par25;
   c[48] = p->r[0][0];
   c[49] = p->r[0][1];
   c[50] = p->r[1][0];
   c[51] = p->r[1][1];
   return 52;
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
   const double x4 = pc[17], par0 = pc[18], x0 = pc[16];
   const double cos_q2 = trig[3];
   const double x1 = cos_q2*x0;
   const double x5 = par0 - x1;
   const double friction_fc2 = pc[12], par10 = pc[32], x15 = pc[22], par1 = pc[19], par2 = pc[20];
   const double q2dot = state[3];
   const double x10 = 1.0/(par1*(cos_q2*cos_q2) + par2);
   const double sin_q2 = trig[2];
   const double x11 = sin_q2*x0;
   const double par3 = pc[21];
   const double cos_q1 = trig[1], sin_q1 = trig[0];
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x14 = par3*x12;
   const double tau_load2 = pc[11], k11 = pc[8], k21 = pc[14];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - pc[48] * state[1];
      q1_del2 = state[0] - pc[49] * state[1];
      q2_del1 = state[2] - pc[50] * state[3];
      q2_del2 = state[2] - pc[51] * state[3];
   }
   const double x16 = k11*q1_del1 + k21*q2_del1;
   const double plant_l2 = pc[1];
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double k12 = pc[9], k22 = pc[15];
   const double x18 = k12*q1_del2 + k22*q2_del2;
   const double x19 = plant_l2*x12;
   const double x20 = tau_load2 - x16*x17 - x18*x19;
   const double par9 = pc[31], tau_max2 = pc[13], x23 = pc[23], par4 = pc[24], par5 = pc[25];
   const double q2d = ref[1], q2d_ddot = ref[5], q2d_dot = ref[3];
   const double what2 = state[7];
   const double x24 = -what2;
   const double qhat2 = state[6];
   const double x25 = -qhat2;
   const double x26 = par4*(-q2d_dot - x24) + par5*(-q2d - x25) + q2d_ddot;
   const double cos_qhat2 = trig[7];
   const double x28 = pc[27];
   const double x29 = cos_qhat2*x28;
   const double x30 = x23 + x29;
   const double par6 = pc[28], par7 = pc[29];
   const double q1d = ref[0], q1d_ddot = ref[4], q1d_dot = ref[2];
   const double what1 = state[5];
   const double x31 = -what1;
   const double qhat1 = state[4];
   const double x32 = -qhat1;
   const double x33 = par6*(-q1d_dot - x31) + par7*(-q1d - x32) + q1d_ddot;
   const double alpha2 = pc[10];
   const double xi2 = state[9];
   const double x34 = alpha2*(what1*x30 + what2*x23 - xi2);
   const double cos_qhat1 = trig[5], sin_qhat1 = trig[4], sin_qhat2 = trig[6];
   const double par8 = pc[30];
   const double x35 = par8*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x36 = sin_qhat2*x28;
   const double x37 = x35 + x36*(what1*what1);
   const double x38 = fmin(fmax(x23*x26 + x30*x33 - x34 + x37, par9), tau_max2);
   const double x39 = -x38;
   const double x40 = x10*(dist_on*x20 + par10*q2dot - x11*q1dot*q1dot - x14 - x39 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double friction_fc1 = pc[6], par14 = pc[36], par15 = pc[37], par16 = pc[38], par17 = pc[39];
   const double plant_l1 = pc[0];
   const double x41 = plant_l1*sin_q1;
   const double tau_load1 = pc[5];
   const double x42 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x41);
   const double par13 = pc[35], tau_max1 = pc[7], par11 = pc[33];
   const double x46 = par11 + 2*x29;
   const double alpha1 = pc[4];
   const double xi1 = state[8];
   const double x47 = alpha1*(what1*x46 + what2*x30 - xi1);
   const double x48 = -x47;
   const double par12 = pc[34], ctrl_g = pc[2];
   const double x49 = ctrl_g*sin_qhat1;
   const double x50 = par12*x49;
   const double x27 = pc[26];
   const double x51 = x27*x49;
   const double x52 = -2*what1*what2*x36 + x36*(what2*what2);
   const double x53 = fmin(fmax(x26*x30 + x33*x46 + x35 + x48 + x50 + x51 + x52, par13), tau_max1);
   const double x54 = -x53;
   const double x55 = x10*(dist_on*x42 + par14*q1dot + par15*x41 + par16*sin_q1 + par17*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x14 - x54 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   dx[1] = x4*x55 + x40*x5;
   dx[2] = q2dot;
   const double par20 = pc[42];
   dx[3] = x40*(par20 + 2*x1) + x5*x55;
   const double par21 = pc[43];
   const double q1 = state[0];
   const double x56 = -q1 - x32;
   dx[4] = par21*x56 - x31;
   const double hgo_uses_tauhat = pc[3], par22 = pc[44];
   const double x57 = -x30;
   const double par18 = pc[40], par19 = pc[41];
   const double x59 = 1.0/(par18*(cos_qhat2*cos_qhat2) + par19);
   const double x60 = x34*x59;
   const double x61 = x47*x59;
   const double x62 = x23*x61 + x57*x60;
   const double x63 = 1.0/(x23*x46 - (x30*x30));
   const double x64 = -x37 - x39;
   const double x65 = x35 + x50 + x51 + x54;
   const double x66 = -x52 - x65;
   dx[5] = hgo_uses_tauhat*x62 + par22*x56 + x63*(x23*x66 - x30*x64);
   const double par23 = pc[45];
   const double q2 = state[2];
   const double x67 = -q2 - x25;
   dx[6] = par23*x67 - x24;
   const double par24 = pc[46];
   const double x68 = x46*x60 + x57*x61;
   dx[7] = hgo_uses_tauhat*x68 + par24*x67 + x63*(-x30*x66 + x46*x64);
   dx[8] = -x48 - x65;
   const double par25 = pc[47];
   dx[9] = what1*(par25*sin_qhat2*what2 - what1*x36) + x34 - x35 + x38;
   if (out) {
      out[0] = x53;
      out[1] = x38;
      out[2] = dist_on*x42;
      out[3] = dist_on*x20;
      out[4] = x62;
      out[5] = x68;
      out[6] = x47;
      out[7] = x34;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
}
