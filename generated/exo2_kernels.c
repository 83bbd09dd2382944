/* Model exo2 (hip and knee, the paper's leg (Table 1)) of models/exo2.toml: model kernels and closed loops.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#include <math.h>

#include "exo2_kernels.h"

/* sin, cos of ref_freq_i t per joint: the trig input of the closed loops
 *   in[0]: 
 *   out[4]: sin(ref_freq1*t), cos(ref_freq1*t), sin(ref_freq2*t), cos(ref_freq2*t)
 */
void exo2_reference_trig(double t, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double sin_ref_freq1t = sin(ref_freq1*t);
   const double cos_ref_freq1t = cos(ref_freq1*t);
   const double sin_ref_freq2t = sin(ref_freq2*t);
   const double cos_ref_freq2t = cos(ref_freq2*t);
   out[0] = sin_ref_freq1t;
   out[1] = cos_ref_freq1t;
   out[2] = sin_ref_freq2t;
   out[3] = cos_ref_freq2t;
}

/* inertia matrix M(q), row-major (eq. 1-2)
 *   in[2]: q1, q2
 *   out[4]: M11, M12, M21, M22
 */
void exo2_lagrangian_M(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double q2 = in[1];
   const double cos_q2 = cos(q2);
   const double x0 = cos_q2*plant_d2*plant_l1*plant_m2;
   const double x1 = plant_I2 + plant_m2*(plant_d2*plant_d2);
   const double x2 = -x0 - x1;
   out[0] = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x0 + x1;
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
   const double plant_l1 = p->plant.l[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_d2 = p->plant.d[1];
   const double qdot1 = in[1], q2 = in[2], qdot2 = in[3];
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
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_g = p->plant.g;
   const double q1 = in[0], q2 = in[1];
   const double sin_q1 = sin(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double x0 = plant_g*sin_q1;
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
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double q1 = in[0], q2 = in[1];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double cos_q1_m_q2 = cos(q1 - q2);
   const double x0 = cos_q1_m_q2*plant_l2;
   const double x1 = plant_l2*sin_q1_m_q2;
   out[0] = cos_q1*plant_l1 + x0;
   out[1] = -x0;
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
   const double q1 = in[0], q2 = in[1];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double cos_q1_m_q2 = cos(q1 - q2);
   out[0] = plant_l1*sin_q1 + plant_l2*sin_q1_m_q2;
   out[1] = -cos_q1*plant_l1 - cos_q1_m_q2*plant_l2 + plant_l1 + plant_l2;
}

/* forward dynamics qddot = M^-1 (tau - c - G), no interaction (eq. 1, 4)
 *   in[6]: q1, qdot1, q2, qdot2, tau1, tau2
 *   out[2]: q1ddot, q2ddot
 */
void exo2_lagrangian_qddot(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double q1 = in[0], qdot1 = in[1], q2 = in[2], qdot2 = in[3], tau1 = in[4], tau2 = in[5];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x0 = plant_l1*plant_m2;
   const double x1 = plant_d2*x0;
   const double x2 = cos_q2*x1;
   const double x3 = plant_d2*plant_d2;
   const double x4 = plant_m2*x3;
   const double x5 = plant_I2 + x4;
   const double x6 = x2 + x5;
   const double x7 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_l1*plant_l1;
   const double x9 = plant_m2*x8;
   const double x10 = x3*x8*(plant_m2*plant_m2);
   const double x11 = 1.0/(plant_I1*plant_I2 + plant_I1*x4 + plant_I2*x7 + plant_I2*x9 + x10 - x10*cos_q2*cos_q2 + x4*x7);
   const double x12 = plant_d2*plant_g*plant_m2*sin_q1_m_q2;
   const double x13 = sin_q2*x1;
   const double x14 = x11*(tau2 + x12 - x13*qdot1*qdot1);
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
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double friction_eps = p->friction_eps;
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double q1 = in[0], qdot1 = in[1], q2 = in[2], qdot2 = in[3], tau1 = in[4], tau2 = in[5];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x0 = plant_l1*plant_m2;
   const double x1 = plant_d2*x0;
   const double x2 = cos_q2*x1;
   const double x3 = plant_d2*plant_d2;
   const double x4 = plant_m2*x3;
   const double x5 = plant_I2 + x4;
   const double x6 = x2 + x5;
   const double x7 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_l1*plant_l1;
   const double x9 = plant_m2*x8;
   const double x10 = x3*x8*(plant_m2*plant_m2);
   const double x11 = 1.0/(plant_I1*plant_I2 + plant_I1*x4 + plant_I2*x7 + plant_I2*x9 + x10 - x10*cos_q2*cos_q2 + x4*x7);
   const double x12 = x11*x6;
   const double x13 = plant_d2*plant_g*plant_m2;
   const double x14 = cos_q1_m_q2*x13;
   const double x15 = cos_q1*plant_g;
   const double x16 = plant_d1*plant_m1;
   const double x17 = -x0*x15 - x14 - x15*x16;
   const double x18 = x11*x5;
   const double x19 = sin_q2*x1;
   const double x20 = 2*x19;
   const double x21 = qdot1*x20;
   const double x22 = -qdot2*x20;
   const double x23 = friction_fc1 == 0;
   const double x24 = 1.0/friction_eps;
   const double x25 = tanh(qdot1*x24);
   const double x26 = -friction_b1 - x22 - ((x23) ? (
      0
   )
   : (
      friction_fc1*x24*(1 - (x25*x25))
   ));
   const double x27 = qdot1*qdot1;
   const double x28 = sin_q1_m_q2*x13;
   const double x29 = friction_fc2 == 0;
   const double x30 = tanh(qdot2*x24);
   const double x31 = -friction_b2*qdot2 + tau2 - x19*x27 + x28 - ((x29) ? (
      0
   )
   : (
      friction_fc2*x30
   ));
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
   const double x40 = x21 + x22;
   const double x41 = -friction_b2 - ((x29) ? (
      0
   )
   : (
      friction_fc2*x24*(1 - (x30*x30))
   ));
   out[0] = 0;
   out[1] = 1;
   out[2] = 0;
   out[3] = 0;
   out[4] = x12*x14 + x17*x18;
   out[5] = x11*x26*x5 - x12*x21;
   out[6] = x12*x36 + x18*x39;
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
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double r11 = p->r[0][0], r12 = p->r[0][1], r21 = p->r[1][0], r22 = p->r[1][1];
   const double q1 = in[0], qdot1 = in[1], q2 = in[2], qdot2 = in[3];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double cos_q1_m_q2 = cos(q1 - q2);
   const double x0 = cos_q1_m_q2*plant_l2;
   const double x1 = cos_q1*plant_l1 + x0;
   const double x2 = k11*x1;
   const double x3 = plant_l2*sin_q1_m_q2;
   const double x4 = plant_l1*sin_q1 + x3;
   const double x5 = k12*x4;
   const double x6 = k12*(q1 - qdot1*r12) + k22*(q2 - qdot2*r22);
   const double x7 = k11*(q1 - qdot1*r11) + k21*(q2 - qdot2*r21);
   const double x8 = k21*x1;
   const double x9 = k22*x4;
   const double x10 = x3*x7;
   const double x11 = x0*x6;
   const double x12 = x10 - x11;
   const double x13 = k11*x0;
   const double x14 = k12*x3;
   const double x15 = k21*x0;
   const double x16 = k22*x3;
   out[0] = x1*x6 + x2 - x4*x7 + x5;
   out[1] = -r11*x2 - r12*x5;
   out[2] = x12 + x8 + x9;
   out[3] = -r21*x8 - r22*x9;
   out[4] = x10 - x11 - x13 - x14;
   out[5] = r11*x13 + r12*x14;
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
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_g = p->plant.g;
   const double q1 = in[0], qdot1 = in[1], q2 = in[2], qdot2 = in[3], y1 = in[4], y2 = in[5];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x0 = plant_l1*plant_m2;
   const double x1 = plant_d2*x0;
   const double x2 = sin_q2*x1;
   const double x3 = x2*y1;
   const double x4 = cos_q1*plant_g;
   const double x5 = cos_q1_m_q2*plant_d2*plant_g*plant_m2;
   const double x6 = qdot1*x2;
   out[0] = 0;
   out[1] = plant_d2*plant_l1*plant_m2*sin_q2*y2 - 2*x3;
   out[2] = 0;
   out[3] = x3;
   out[4] = -plant_d1*plant_m1*x4 - x0*x4 - x5;
   out[5] = 0;
   out[6] = x5;
   out[7] = 0;
   out[8] = x5;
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
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double q2 = in[1];
   const double cos_q2 = cos(q2);
   const double x0 = cos_q2*plant_d2*plant_l1*plant_m2;
   const double x1 = plant_I2 + plant_m2*(plant_d2*plant_d2);
   const double x2 = x0 + x1;
   out[0] = plant_I1 + plant_m1*(plant_d1*plant_d1) + plant_m2*(plant_l1*plant_l1) + 2*x0 + x1;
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
   const double plant_l1 = p->plant.l[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_d2 = p->plant.d[1];
   const double qdot1 = in[1], q2 = in[2], qdot2 = in[3];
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
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_g = p->plant.g;
   const double q1 = in[0], q2 = in[1];
   const double sin_q1 = sin(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double x0 = plant_g*sin_q1;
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
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double q1 = in[0], q2 = in[1];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double cos_q1_m_q2 = cos(q1 - q2);
   const double x0 = cos_q1_m_q2*plant_l2;
   const double x1 = plant_l2*sin_q1_m_q2;
   out[0] = cos_q1*plant_l1 + x0;
   out[1] = -x0;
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
   const double q1 = in[0], q2 = in[1];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double cos_q1_m_q2 = cos(q1 - q2);
   out[0] = plant_l1*sin_q1 + plant_l2*sin_q1_m_q2;
   out[1] = -cos_q1*plant_l1 - cos_q1_m_q2*plant_l2 + plant_l1 + plant_l2;
}

/* forward dynamics qddot = M^-1 (tau - c - G), no interaction (eq. 1, 4)
 *   in[6]: q1, qdot1, q2, qdot2, tau1, tau2
 *   out[2]: q1ddot, q2ddot
 */
void exo2_paper_qddot(const double * in, const void * params, double * out)
{
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double q1 = in[0], qdot1 = in[1], q2 = in[2], qdot2 = in[3], tau1 = in[4], tau2 = in[5];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x0 = plant_l1*plant_m2;
   const double x1 = plant_d2*x0;
   const double x2 = cos_q2*x1;
   const double x3 = plant_d2*plant_d2;
   const double x4 = plant_m2*x3;
   const double x5 = plant_I2 + x4;
   const double x6 = -x2 - x5;
   const double x7 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_l1*plant_l1;
   const double x9 = plant_m2*x8;
   const double x10 = x3*x8*(plant_m2*plant_m2);
   const double x11 = 1.0/(plant_I1*plant_I2 + plant_I1*x4 + plant_I2*x7 + plant_I2*x9 + x10 - x10*cos_q2*cos_q2 + x4*x7);
   const double x12 = plant_d2*plant_g*plant_m2*sin_q1_m_q2;
   const double x13 = sin_q2*x1;
   const double x14 = x11*(tau2 - x12 - x13*qdot1*qdot1);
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
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double friction_eps = p->friction_eps;
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double q1 = in[0], qdot1 = in[1], q2 = in[2], qdot2 = in[3], tau1 = in[4], tau2 = in[5];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x0 = plant_l1*plant_m2;
   const double x1 = plant_d2*x0;
   const double x2 = cos_q2*x1;
   const double x3 = plant_d2*plant_d2;
   const double x4 = plant_m2*x3;
   const double x5 = plant_I2 + x4;
   const double x6 = -x2 - x5;
   const double x7 = plant_m1*(plant_d1*plant_d1);
   const double x8 = plant_l1*plant_l1;
   const double x9 = plant_m2*x8;
   const double x10 = x3*x8*(plant_m2*plant_m2);
   const double x11 = 1.0/(plant_I1*plant_I2 + plant_I1*x4 + plant_I2*x7 + plant_I2*x9 + x10 - x10*cos_q2*cos_q2 + x4*x7);
   const double x12 = x11*x6;
   const double x13 = plant_d2*plant_g*plant_m2;
   const double x14 = cos_q1_m_q2*x13;
   const double x15 = cos_q1*plant_g;
   const double x16 = plant_d1*plant_m1;
   const double x17 = -x0*x15 - x14 - x15*x16;
   const double x18 = sin_q2*x1;
   const double x19 = 2*x18;
   const double x20 = qdot1*x19;
   const double x21 = -qdot2*x19;
   const double x22 = friction_fc1 == 0;
   const double x23 = 1.0/friction_eps;
   const double x24 = tanh(qdot1*x23);
   const double x25 = -friction_b1 - x21 - ((x22) ? (
      0
   )
   : (
      friction_fc1*x23*(1 - (x24*x24))
   ));
   const double x26 = qdot1*qdot1;
   const double x27 = sin_q1_m_q2*x13;
   const double x28 = friction_fc2 == 0;
   const double x29 = tanh(qdot2*x23);
   const double x30 = -friction_b2*qdot2 + tau2 - x18*x26 - x27 - ((x28) ? (
      0
   )
   : (
      friction_fc2*x29
   ));
   const double x31 = plant_g*sin_q1;
   const double x32 = qdot2*qdot2;
   const double x33 = -friction_b1*qdot1 + 2*plant_d2*plant_l1*plant_m2*qdot1*qdot2*sin_q2 + tau1 - x0*x31 - x16*x31 - x18*x32 - x27 - ((x22) ? (
      0
   )
   : (
      friction_fc1*x24
   ));
   const double x34 = x11*x5;
   const double x35 = x18*(x12*x30 + x33*x34);
   const double x36 = x14 - x2*x26 + x35;
   const double x37 = 2*x2;
   const double x38 = x11*(plant_I1 + x37 + x5 + x7 + x9);
   const double x39 = qdot1*qdot2*x37 + x14 + x18*(x12*x33 + x30*x38) - x2*x32 + 2*x35;
   const double x40 = x20 + x21;
   const double x41 = -friction_b2 - ((x28) ? (
      0
   )
   : (
      friction_fc2*x23*(1 - (x29*x29))
   ));
   out[0] = 0;
   out[1] = 1;
   out[2] = 0;
   out[3] = 0;
   out[4] = x11*x17*x5 - x12*x14;
   out[5] = x11*x25*x5 - x12*x20;
   out[6] = x12*x36 + x34*x39;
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
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double r11 = p->r[0][0], r12 = p->r[0][1], r21 = p->r[1][0], r22 = p->r[1][1];
   const double q1 = in[0], qdot1 = in[1], q2 = in[2], qdot2 = in[3];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double cos_q1_m_q2 = cos(q1 - q2);
   const double x0 = cos_q1_m_q2*plant_l2;
   const double x1 = cos_q1*plant_l1 + x0;
   const double x2 = k11*x1;
   const double x3 = plant_l2*sin_q1_m_q2;
   const double x4 = plant_l1*sin_q1 + x3;
   const double x5 = k12*x4;
   const double x6 = k12*(q1 - qdot1*r12) + k22*(q2 - qdot2*r22);
   const double x7 = k11*(q1 - qdot1*r11) + k21*(q2 - qdot2*r21);
   const double x8 = k21*x1;
   const double x9 = k22*x4;
   const double x10 = x3*x7;
   const double x11 = x0*x6;
   const double x12 = x10 - x11;
   const double x13 = k11*x0;
   const double x14 = k12*x3;
   const double x15 = k21*x0;
   const double x16 = k22*x3;
   out[0] = x1*x6 + x2 - x4*x7 + x5;
   out[1] = -r11*x2 - r12*x5;
   out[2] = x12 + x8 + x9;
   out[3] = -r21*x8 - r22*x9;
   out[4] = x10 - x11 - x13 - x14;
   out[5] = r11*x13 + r12*x14;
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
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_g = p->plant.g;
   const double q1 = in[0], qdot1 = in[1], q2 = in[2], qdot2 = in[3], y1 = in[4], y2 = in[5];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x0 = plant_l1*plant_m2;
   const double x1 = plant_d2*x0;
   const double x2 = sin_q2*x1;
   const double x3 = x2*y1;
   const double x4 = cos_q1*plant_g;
   const double x5 = cos_q1_m_q2*plant_d2*plant_g*plant_m2;
   const double x6 = qdot1*x2;
   out[0] = 0;
   out[1] = -x2*y2 - 2*x3;
   out[2] = 0;
   out[3] = -x3;
   out[4] = -plant_d1*plant_m1*x4 - x0*x4 - x5;
   out[5] = 0;
   out[6] = x5;
   out[7] = 0;
   out[8] = -x5;
   out[9] = plant_d2*plant_l1*plant_m2*qdot2*sin_q2 - 2*x6;
   out[10] = qdot1*(cos_q2*plant_d2*plant_l1*plant_m2*qdot2 - cos_q2*qdot1*x1) + x5;
   out[11] = x6;
}

/* closed loop, the plant alone, tau = 0 (eq. 1)
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_passive_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1dot = state[1], q2dot = state[3];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = x1 + x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = k11*q1_del1 + k21*q2_del1;
   const double x16 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x17 = k12*q1_del2 + k22*q2_del2;
   const double x18 = plant_l2*x12;
   const double x19 = dist_on*(tau_load2 - x15*x16 - x17*x18);
   const double x20 = x10*(-x11*q1dot*q1dot + x14 + x19);
   const double x21 = plant_l1*sin_q1;
   const double x22 = tau_load1 + x15*(cos_q1*plant_l1 + x16) + x17*(x18 + x21);
   const double x23 = x10*(dist_on*x22 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x21 - x14);
   dx[0] = q1dot;
   dx[1] = x20*x5 + x23*x4;
   dx[2] = q2dot;
   dx[3] = x20*(plant_I1 + 2*x1 + x4 + x6 + x8) + x23*x5;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = dist_on*x22;
      out[3] = x19;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = ref_amp1*trig0 + ref_offset1;
      out[9] = ref_amp1*ref_freq1*trig1;
      out[10] = ref_amp2*trig2 + ref_offset2;
      out[11] = ref_amp2*ref_freq2*trig3;
   }
}

/* closed loop, with plant friction and actuator limit, the plant alone, tau = 0 (eq. 1)
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_passive_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double friction_eps = p->friction_eps;
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1dot = state[1], q2dot = state[3];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = x1 + x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*q1_del1 + k21*q2_del1;
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*q1_del2 + k22*q2_del2;
   const double x19 = plant_l2*x12;
   const double x20 = tau_load2 - x16*x17 - x18*x19;
   const double x21 = x10*(dist_on*x20 - friction_b2*q2dot - x11*q1dot*q1dot + x14 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x22 = plant_l1*sin_q1;
   const double x23 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x22);
   const double x24 = x10*(dist_on*x23 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x22 - x14 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   dx[0] = q1dot;
   dx[1] = x21*x5 + x24*x4;
   dx[2] = q2dot;
   dx[3] = x21*(plant_I1 + 2*x1 + x4 + x6 + x8) + x24*x5;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = dist_on*x23;
      out[3] = dist_on*x20;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = ref_amp1*trig0 + ref_offset1;
      out[9] = ref_amp1*ref_freq1*trig1;
      out[10] = ref_amp2*trig2 + ref_offset2;
      out[11] = ref_amp2*ref_freq2*trig3;
   }
}

/* closed loop, the plant alone, tau = 0 (eq. 1)
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_passive_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1dot = state[1], q2dot = state[3];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = k11*q1_del1 + k21*q2_del1;
   const double x16 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x17 = k12*q1_del2 + k22*q2_del2;
   const double x18 = plant_l2*x12;
   const double x19 = tau_load2 - x15*x16 - x17*x18;
   const double x20 = x10*(dist_on*x19 - x11*q1dot*q1dot - x14);
   const double x21 = plant_l1*sin_q1;
   const double x22 = tau_load1 + x15*(cos_q1*plant_l1 + x16) + x17*(x18 + x21);
   const double x23 = x10*(dist_on*x22 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x21 - x14);
   dx[0] = q1dot;
   dx[1] = x20*x5 + x23*x4;
   dx[2] = q2dot;
   dx[3] = x20*(plant_I1 + 2*x1 + x4 + x6 + x8) + x23*x5;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = dist_on*x22;
      out[3] = dist_on*x19;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = ref_amp1*trig0 + ref_offset1;
      out[9] = ref_amp1*ref_freq1*trig1;
      out[10] = ref_amp2*trig2 + ref_offset2;
      out[11] = ref_amp2*ref_freq2*trig3;
   }
}

/* closed loop, with plant friction and actuator limit, the plant alone, tau = 0 (eq. 1)
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_passive_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double friction_eps = p->friction_eps;
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1dot = state[1], q2dot = state[3];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*q1_del1 + k21*q2_del1;
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*q1_del2 + k22*q2_del2;
   const double x19 = plant_l2*x12;
   const double x20 = tau_load2 - x16*x17 - x18*x19;
   const double x21 = x10*(dist_on*x20 - friction_b2*q2dot - x11*q1dot*q1dot - x14 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x22 = plant_l1*sin_q1;
   const double x23 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x22);
   const double x24 = x10*(dist_on*x23 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x22 - x14 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   dx[0] = q1dot;
   dx[1] = x21*x5 + x24*x4;
   dx[2] = q2dot;
   dx[3] = x21*(plant_I1 + 2*x1 + x4 + x6 + x8) + x24*x5;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = dist_on*x23;
      out[3] = dist_on*x20;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = ref_amp1*trig0 + ref_offset1;
      out[9] = ref_amp1*ref_freq1*trig1;
      out[10] = ref_amp2*trig2 + ref_offset2;
      out[11] = ref_amp2*ref_freq2*trig3;
   }
}

/* closed loop, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   in[6]: q1, q1dot, q2, q2dot, u1, u2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, du1, du2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_driven_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1dot = state[1], q2dot = state[3], u1 = state[4], u2 = state[5];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = x1 + x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = k11*q1_del1 + k21*q2_del1;
   const double x16 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x17 = k12*q1_del2 + k22*q2_del2;
   const double x18 = plant_l2*x12;
   const double x19 = dist_on*(tau_load2 - x15*x16 - x17*x18);
   const double x20 = x10*(u2 - x11*q1dot*q1dot + x14 + x19);
   const double x21 = plant_l1*sin_q1;
   const double x22 = tau_load1 + x15*(cos_q1*plant_l1 + x16) + x17*(x18 + x21);
   const double x23 = x10*(dist_on*x22 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + u1 - x11*q2dot*q2dot - x13*x21 - x14);
   dx[0] = q1dot;
   dx[1] = x20*x5 + x23*x4;
   dx[2] = q2dot;
   dx[3] = x20*(plant_I1 + 2*x1 + x4 + x6 + x8) + x23*x5;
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
      out[8] = ref_amp1*trig0 + ref_offset1;
      out[9] = ref_amp1*ref_freq1*trig1;
      out[10] = ref_amp2*trig2 + ref_offset2;
      out[11] = ref_amp2*ref_freq2*trig3;
   }
}

/* closed loop, with plant friction and actuator limit, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   in[6]: q1, q1dot, q2, q2dot, u1, u2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, du1, du2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_driven_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double friction_eps = p->friction_eps;
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double tau_max1 = p->tau_max[0], tau_max2 = p->tau_max[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1dot = state[1], q2dot = state[3], u1 = state[4], u2 = state[5];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = x1 + x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = fmin(fmax(u2, -tau_max2), tau_max2);
   const double x12 = sin_q2*x0;
   const double x13 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x14 = plant_g*plant_m2;
   const double x15 = plant_d2*x13*x14;
   const double x16 = 1.0/friction_eps;
   const double x17 = k11*q1_del1 + k21*q2_del1;
   const double x18 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x19 = k12*q1_del2 + k22*q2_del2;
   const double x20 = plant_l2*x13;
   const double x21 = dist_on*(tau_load2 - x17*x18 - x19*x20);
   const double x22 = x10*(-friction_b2*q2dot + x11 - x12*q1dot*q1dot + x15 + x21 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x16)
   )));
   const double x23 = plant_l1*sin_q1;
   const double x24 = fmin(fmax(u1, -tau_max1), tau_max1);
   const double x25 = tau_load1 + x17*(cos_q1*plant_l1 + x18) + x19*(x20 + x23);
   const double x26 = x10*(dist_on*x25 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x12*q2dot*q2dot - x14*x23 - x15 + x24 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x16)
   )));
   dx[0] = q1dot;
   dx[1] = x22*x5 + x26*x4;
   dx[2] = q2dot;
   dx[3] = x22*(plant_I1 + 2*x1 + x4 + x6 + x8) + x26*x5;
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
      out[8] = ref_amp1*trig0 + ref_offset1;
      out[9] = ref_amp1*ref_freq1*trig1;
      out[10] = ref_amp2*trig2 + ref_offset2;
      out[11] = ref_amp2*ref_freq2*trig3;
   }
}

/* closed loop, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   in[6]: q1, q1dot, q2, q2dot, u1, u2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, du1, du2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_driven_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1dot = state[1], q2dot = state[3], u1 = state[4], u2 = state[5];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = k11*q1_del1 + k21*q2_del1;
   const double x16 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x17 = k12*q1_del2 + k22*q2_del2;
   const double x18 = plant_l2*x12;
   const double x19 = dist_on*(tau_load2 - x15*x16 - x17*x18);
   const double x20 = x10*(u2 - x11*q1dot*q1dot - x14 + x19);
   const double x21 = plant_l1*sin_q1;
   const double x22 = tau_load1 + x15*(cos_q1*plant_l1 + x16) + x17*(x18 + x21);
   const double x23 = x10*(dist_on*x22 - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 + u1 - x11*q2dot*q2dot - x13*x21 - x14);
   dx[0] = q1dot;
   dx[1] = x20*x5 + x23*x4;
   dx[2] = q2dot;
   dx[3] = x20*(plant_I1 + 2*x1 + x4 + x6 + x8) + x23*x5;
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
      out[8] = ref_amp1*trig0 + ref_offset1;
      out[9] = ref_amp1*ref_freq1*trig1;
      out[10] = ref_amp2*trig2 + ref_offset2;
      out[11] = ref_amp2*ref_freq2*trig3;
   }
}

/* closed loop, with plant friction and actuator limit, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   in[6]: q1, q1dot, q2, q2dot, u1, u2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, du1, du2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_driven_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double friction_eps = p->friction_eps;
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double tau_max1 = p->tau_max[0], tau_max2 = p->tau_max[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1dot = state[1], q2dot = state[3], u1 = state[4], u2 = state[5];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = fmin(fmax(u2, -tau_max2), tau_max2);
   const double x13 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x14 = plant_g*plant_m2;
   const double x15 = plant_d2*x13*x14;
   const double x16 = 1.0/friction_eps;
   const double x17 = k11*q1_del1 + k21*q2_del1;
   const double x18 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x19 = k12*q1_del2 + k22*q2_del2;
   const double x20 = plant_l2*x13;
   const double x21 = tau_load2 - x17*x18 - x19*x20;
   const double x22 = x10*(dist_on*x21 - friction_b2*q2dot - x11*q1dot*q1dot + x12 - x15 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x16)
   )));
   const double x23 = plant_l1*sin_q1;
   const double x24 = fmin(fmax(u1, -tau_max1), tau_max1);
   const double x25 = tau_load1 + x17*(cos_q1*plant_l1 + x18) + x19*(x20 + x23);
   const double x26 = x10*(dist_on*x25 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x14*x23 - x15 + x24 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x16)
   )));
   dx[0] = q1dot;
   dx[1] = x22*x5 + x26*x4;
   dx[2] = q2dot;
   dx[3] = x22*(plant_I1 + 2*x1 + x4 + x6 + x8) + x26*x5;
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
      out[8] = ref_amp1*trig0 + ref_offset1;
      out[9] = ref_amp1*ref_freq1*trig1;
      out[10] = ref_amp2*trig2 + ref_offset2;
      out[11] = ref_amp2*ref_freq2*trig3;
   }
}

/* closed loop, section 6.1: flatness law (18-19) without DO
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_nominal_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double kp1 = p->kp[0], kp2 = p->kp[1];
   const double kd1 = p->kd[0], kd2 = p->kd[1];
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = x1 + x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = k11*q1_del1 + k21*q2_del1;
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*q1_del2 + k22*q2_del2;
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = dist_on*(tau_load2 - x11*x12 - x13*x15);
   const double x17 = plant_g*plant_m2;
   const double x18 = plant_d2*x14*x17;
   const double x19 = sin_q2*(q1dot*q1dot);
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = ctrl_d2*ctrl_g*ctrl_m2*x14;
   const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x24 = ref_amp2*trig2;
   const double x25 = ref_amp2*ref_freq2*trig3;
   const double x26 = ref_offset2 + x24;
   const double x27 = -kd2*(q2dot - x25) - kp2*(q2 - x26) - x24*ref_freq2*ref_freq2;
   const double x28 = cos_q2*x21;
   const double x29 = -x23 - x28;
   const double x30 = ref_amp1*trig0;
   const double x31 = ref_amp1*ref_freq1*trig1;
   const double x32 = ref_offset1 + x30;
   const double x33 = -kd1*(q1dot - x31) - kp1*(q1 - x32) - x30*ref_freq1*ref_freq1;
   const double x34 = x19*x21 - x22 + x23*x27 + x29*x33;
   const double x35 = x10*(-x0*x19 + x16 + x18 + x34);
   const double x36 = plant_l1*sin_q1;
   const double x37 = dist_on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x36));
   const double x38 = sin_q2*(q2dot*q2dot);
   const double x39 = 2*q1dot*q2dot*sin_q2;
   const double x40 = ctrl_g*sin_q1;
   const double x41 = ctrl_d1*ctrl_m1*x40 + x20*x40 + x21*x38 - x21*x39 + x22 + x27*x29 + x33*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23 + 2*x28);
   const double x42 = x10*(-plant_d1*plant_g*plant_m1*sin_q1 - x0*x38 + x0*x39 - x17*x36 - x18 + x37 + x41);
   dx[0] = q1dot;
   dx[1] = x35*x5 + x4*x42;
   dx[2] = q2dot;
   dx[3] = x35*(plant_I1 + 2*x1 + x4 + x6 + x8) + x42*x5;
   if (out) {
      out[0] = x41;
      out[1] = x34;
      out[2] = x37;
      out[3] = x16;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = x32;
      out[9] = x31;
      out[10] = x26;
      out[11] = x25;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.1: flatness law (18-19) without DO
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_nominal_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double friction_eps = p->friction_eps;
   const double kp1 = p->kp[0], kp2 = p->kp[1];
   const double kd1 = p->kd[0], kd2 = p->kd[1];
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double tau_max1 = p->tau_max[0], tau_max2 = p->tau_max[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = x1 + x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*(q1dot*q1dot);
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*q1_del1 + k21*q2_del1;
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*q1_del2 + k22*q2_del2;
   const double x19 = plant_l2*x12;
   const double x20 = dist_on*(tau_load2 - x16*x17 - x18*x19);
   const double x21 = ctrl_l1*ctrl_m2;
   const double x22 = ctrl_d2*x21;
   const double x23 = ctrl_d2*ctrl_g*ctrl_m2*x12;
   const double x24 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x25 = ref_amp2*trig2;
   const double x26 = ref_amp2*ref_freq2*trig3;
   const double x27 = ref_offset2 + x25;
   const double x28 = -kd2*(q2dot - x26) - kp2*(q2 - x27) - x25*ref_freq2*ref_freq2;
   const double x29 = cos_q2*x22;
   const double x30 = -x24 - x29;
   const double x31 = ref_amp1*trig0;
   const double x32 = ref_amp1*ref_freq1*trig1;
   const double x33 = ref_offset1 + x31;
   const double x34 = -kd1*(q1dot - x32) - kp1*(q1 - x33) - x31*ref_freq1*ref_freq1;
   const double x35 = fmin(fmax(x11*x22 - x23 + x24*x28 + x30*x34, -tau_max2), tau_max2);
   const double x36 = x10*(-friction_b2*q2dot - x0*x11 + x14 + x20 + x35 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x37 = plant_l1*sin_q1;
   const double x38 = sin_q2*(q2dot*q2dot);
   const double x39 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x37);
   const double x40 = ctrl_g*sin_q1;
   const double x41 = fmin(fmax(ctrl_d1*ctrl_m1*x40 - 2*q1dot*q2dot*sin_q2*x22 + x21*x40 + x22*x38 + x23 + x28*x30 + x34*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x24 + 2*x29), -tau_max1), tau_max1);
   const double x42 = x10*(dist_on*x39 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x38 - x13*x37 - x14 + x41 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   dx[0] = q1dot;
   dx[1] = x36*x5 + x4*x42;
   dx[2] = q2dot;
   dx[3] = x36*(plant_I1 + 2*x1 + x4 + x6 + x8) + x42*x5;
   if (out) {
      out[0] = x41;
      out[1] = x35;
      out[2] = dist_on*x39;
      out[3] = x20;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = x33;
      out[9] = x32;
      out[10] = x27;
      out[11] = x26;
   }
}

/* closed loop, section 6.1: flatness law (18-19) without DO
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_nominal_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double kp1 = p->kp[0], kp2 = p->kp[1];
   const double kd1 = p->kd[0], kd2 = p->kd[1];
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = k11*q1_del1 + k21*q2_del1;
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*q1_del2 + k22*q2_del2;
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = dist_on*(tau_load2 - x11*x12 - x13*x15);
   const double x17 = plant_g*plant_m2;
   const double x18 = -plant_d2*x14*x17;
   const double x19 = sin_q2*(q1dot*q1dot);
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = ctrl_d2*ctrl_g*ctrl_m2*x14;
   const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x24 = ref_amp2*trig2;
   const double x25 = ref_amp2*ref_freq2*trig3;
   const double x26 = ref_offset2 + x24;
   const double x27 = -kd2*(q2dot - x25) - kp2*(q2 - x26) - x24*ref_freq2*ref_freq2;
   const double x28 = cos_q2*x21;
   const double x29 = x23 + x28;
   const double x30 = ref_amp1*trig0;
   const double x31 = ref_amp1*ref_freq1*trig1;
   const double x32 = ref_offset1 + x30;
   const double x33 = -kd1*(q1dot - x31) - kp1*(q1 - x32) - x30*ref_freq1*ref_freq1;
   const double x34 = x19*x21 + x22 + x23*x27 + x29*x33;
   const double x35 = x10*(-x0*x19 + x16 + x18 + x34);
   const double x36 = plant_l1*sin_q1;
   const double x37 = dist_on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x36));
   const double x38 = sin_q2*(q2dot*q2dot);
   const double x39 = 2*q1dot*q2dot*sin_q2;
   const double x40 = ctrl_g*sin_q1;
   const double x41 = ctrl_d1*ctrl_m1*x40 + x20*x40 + x21*x38 - x21*x39 + x22 + x27*x29 + x33*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23 + 2*x28);
   const double x42 = x10*(-plant_d1*plant_g*plant_m1*sin_q1 - x0*x38 + x0*x39 - x17*x36 + x18 + x37 + x41);
   dx[0] = q1dot;
   dx[1] = x35*x5 + x4*x42;
   dx[2] = q2dot;
   dx[3] = x35*(plant_I1 + 2*x1 + x4 + x6 + x8) + x42*x5;
   if (out) {
      out[0] = x41;
      out[1] = x34;
      out[2] = x37;
      out[3] = x16;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = x32;
      out[9] = x31;
      out[10] = x26;
      out[11] = x25;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.1: flatness law (18-19) without DO
 *   in[4]: q1, q1dot, q2, q2dot
 *   dx[4]: dq1, dq1dot, dq2, dq2dot
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_nominal_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double friction_eps = p->friction_eps;
   const double kp1 = p->kp[0], kp2 = p->kp[1];
   const double kd1 = p->kd[0], kd2 = p->kd[1];
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double tau_max1 = p->tau_max[0], tau_max2 = p->tau_max[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*(q1dot*q1dot);
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*q1_del1 + k21*q2_del1;
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*q1_del2 + k22*q2_del2;
   const double x19 = plant_l2*x12;
   const double x20 = tau_load2 - x16*x17 - x18*x19;
   const double x21 = ctrl_l1*ctrl_m2;
   const double x22 = ctrl_d2*x21;
   const double x23 = ctrl_d2*ctrl_g*ctrl_m2*x12;
   const double x24 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x25 = ref_amp2*trig2;
   const double x26 = ref_amp2*ref_freq2*trig3;
   const double x27 = ref_offset2 + x25;
   const double x28 = -kd2*(q2dot - x26) - kp2*(q2 - x27) - x25*ref_freq2*ref_freq2;
   const double x29 = cos_q2*x22;
   const double x30 = x24 + x29;
   const double x31 = ref_amp1*trig0;
   const double x32 = ref_amp1*ref_freq1*trig1;
   const double x33 = ref_offset1 + x31;
   const double x34 = -kd1*(q1dot - x32) - kp1*(q1 - x33) - x31*ref_freq1*ref_freq1;
   const double x35 = fmin(fmax(x11*x22 + x23 + x24*x28 + x30*x34, -tau_max2), tau_max2);
   const double x36 = x10*(dist_on*x20 - friction_b2*q2dot - x0*x11 - x14 + x35 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x37 = plant_l1*sin_q1;
   const double x38 = sin_q2*(q2dot*q2dot);
   const double x39 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x37);
   const double x40 = ctrl_g*sin_q1;
   const double x41 = fmin(fmax(ctrl_d1*ctrl_m1*x40 - 2*q1dot*q2dot*sin_q2*x22 + x21*x40 + x22*x38 + x23 + x28*x30 + x34*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x24 + 2*x29), -tau_max1), tau_max1);
   const double x42 = x10*(dist_on*x39 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x38 - x13*x37 - x14 + x41 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   dx[0] = q1dot;
   dx[1] = x36*x5 + x4*x42;
   dx[2] = q2dot;
   dx[3] = x36*(plant_I1 + 2*x1 + x4 + x6 + x8) + x42*x5;
   if (out) {
      out[0] = x41;
      out[1] = x35;
      out[2] = dist_on*x39;
      out[3] = dist_on*x20;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = x33;
      out[9] = x32;
      out[10] = x27;
      out[11] = x26;
   }
}

/* closed loop, section 6.2: flatness law with DO (12), full state
 *   in[6]: q1, q1dot, q2, q2dot, z1, z2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_do_full_state_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double kp1 = p->kp[0], kp2 = p->kp[1];
   const double kd1 = p->kd[0], kd2 = p->kd[1];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1];
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], z1 = state[4], z2 = state[5];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = x1 + x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = k11*q1_del1 + k21*q2_del1;
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*q1_del2 + k22*q2_del2;
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = dist_on*(tau_load2 - x11*x12 - x13*x15);
   const double x17 = plant_g*plant_m2;
   const double x18 = plant_d2*x14*x17;
   const double x19 = sin_q2*(q1dot*q1dot);
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = ctrl_d2*ctrl_g*ctrl_m2*x14;
   const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x24 = ref_amp2*ref_freq2*trig3;
   const double x25 = ref_amp2*trig2;
   const double x26 = ref_offset2 + x25;
   const double x27 = alpha2*q2dot + z2;
   const double x28 = x25*(ref_freq2*ref_freq2) + x27;
   const double x29 = -kd2*(q2dot - x24) - kp2*(q2 - x26) - x28;
   const double x30 = cos_q2*x21;
   const double x31 = -x23 - x30;
   const double x32 = ref_amp1*ref_freq1*trig1;
   const double x33 = ref_amp1*trig0;
   const double x34 = ref_offset1 + x33;
   const double x35 = alpha1*q1dot + z1;
   const double x36 = x33*(ref_freq1*ref_freq1) + x35;
   const double x37 = -kd1*(q1dot - x32) - kp1*(q1 - x34) - x36;
   const double x38 = x19*x21 - x22 + x23*x29 + x31*x37;
   const double x39 = x10*(-x0*x19 + x16 + x18 + x38);
   const double x40 = plant_l1*sin_q1;
   const double x41 = dist_on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x40));
   const double x42 = sin_q2*(q2dot*q2dot);
   const double x43 = 2*q1dot*q2dot*sin_q2;
   const double x44 = ctrl_g*sin_q1;
   const double x45 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23 + 2*x30;
   const double x46 = ctrl_d1*ctrl_m1*x44 + x20*x44 + x21*x42 - x21*x43 + x22 + x29*x31 + x37*x45;
   const double x47 = x10*(-plant_d1*plant_g*plant_m1*sin_q1 - x0*x42 + x0*x43 - x17*x40 - x18 + x41 + x46);
   dx[0] = q1dot;
   dx[1] = x39*x5 + x4*x47;
   dx[2] = q2dot;
   dx[3] = x39*(plant_I1 + 2*x1 + x4 + x6 + x8) + x47*x5;
   dx[4] = -alpha1*x35 - alpha1*(-kd1*q1dot + kd1*ref_amp1*ref_freq1*trig1 - kp1*q1 + kp1*ref_amp1*trig0 + kp1*ref_offset1 - x36);
   dx[5] = -alpha2*x27 - alpha2*(-kd2*q2dot + kd2*ref_amp2*ref_freq2*trig3 - kp2*q2 + kp2*ref_amp2*trig2 + kp2*ref_offset2 - x28);
   if (out) {
      out[0] = x46;
      out[1] = x38;
      out[2] = x41;
      out[3] = x16;
      out[4] = x35;
      out[5] = x27;
      out[6] = x27*x31 + x35*x45;
      out[7] = x23*x27 + x31*x35;
      out[8] = x34;
      out[9] = x32;
      out[10] = x26;
      out[11] = x24;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   in[6]: q1, q1dot, q2, q2dot, z1, z2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_do_full_state_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double friction_eps = p->friction_eps;
   const double kp1 = p->kp[0], kp2 = p->kp[1];
   const double kd1 = p->kd[0], kd2 = p->kd[1];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1];
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double tau_max1 = p->tau_max[0], tau_max2 = p->tau_max[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], z1 = state[4], z2 = state[5];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = x1 + x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*(q1dot*q1dot);
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*q1_del1 + k21*q2_del1;
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*q1_del2 + k22*q2_del2;
   const double x19 = plant_l2*x12;
   const double x20 = dist_on*(tau_load2 - x16*x17 - x18*x19);
   const double x21 = ctrl_l1*ctrl_m2;
   const double x22 = ctrl_d2*x21;
   const double x23 = ctrl_d2*ctrl_g*ctrl_m2*x12;
   const double x24 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x25 = ref_amp2*ref_freq2*trig3;
   const double x26 = ref_amp2*trig2;
   const double x27 = ref_offset2 + x26;
   const double x28 = ref_freq2*ref_freq2;
   const double x29 = x26*x28;
   const double x30 = alpha2*q2dot;
   const double x31 = x30 + z2;
   const double x32 = -kd2*(q2dot - x25) - kp2*(q2 - x27) - x29 - x31;
   const double x33 = cos_q2*x22;
   const double x34 = -x24 - x33;
   const double x35 = ref_amp1*ref_freq1*trig1;
   const double x36 = ref_amp1*trig0;
   const double x37 = ref_offset1 + x36;
   const double x38 = ref_freq1*ref_freq1;
   const double x39 = x36*x38;
   const double x40 = alpha1*q1dot;
   const double x41 = x40 + z1;
   const double x42 = -kd1*(q1dot - x35) - kp1*(q1 - x37) - x39 - x41;
   const double x43 = x11*x22 - x23 + x24*x32 + x34*x42;
   const double x44 = fmin(fmax(x43, -tau_max2), tau_max2);
   const double x45 = x10*(-friction_b2*q2dot - x0*x11 + x14 + x20 + x44 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x46 = plant_l1*sin_q1;
   const double x47 = sin_q2*(q2dot*q2dot);
   const double x48 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x46);
   const double x49 = ctrl_g*sin_q1;
   const double x50 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x24 + 2*x33;
   const double x51 = ctrl_d1*ctrl_m1*x49 - 2*q1dot*q2dot*sin_q2*x22 + x21*x49 + x22*x47 + x23 + x32*x34 + x42*x50;
   const double x52 = fmin(fmax(x51, -tau_max1), tau_max1);
   const double x53 = -x52;
   const double x54 = x10*(dist_on*x48 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x47 - x13*x46 - x14 - x53 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   const double x55 = x34*x34;
   const double x56 = x24*x50;
   const double x57 = 1.0/(-x55 + x56);
   const double x58 = kp1*x55;
   const double x59 = x43 - x44;
   const double x60 = x51 + x53;
   const double x61 = kp2*x55;
   dx[0] = q1dot;
   dx[1] = x4*x54 + x45*x5;
   dx[2] = q2dot;
   dx[3] = x45*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x54;
   dx[4] = -alpha1*x41 - alpha1*x57*(alpha1*q1dot*x55 + kd1*q1dot*x55 - kd1*q1dot*x56 + kd1*ref_amp1*ref_freq1*trig1*x24*x50 - kd1*x35*x55 + kp1*q1*x55 - kp1*q1*x56 + kp1*ref_amp1*trig0*x24*x50 + kp1*ref_offset1*x24*x50 + ref_amp1*trig0*x38*x55 - ref_offset1*x58 - x24*x60 + x34*x59 - x36*x58 - x39*x56 - x40*x56 + x55*z1 - x56*z1);
   dx[5] = -alpha2*x31 - alpha2*x57*(alpha2*q2dot*x55 + kd2*q2dot*x55 - kd2*q2dot*x56 + kd2*ref_amp2*ref_freq2*trig3*x24*x50 - kd2*x25*x55 + kp2*q2*x55 - kp2*q2*x56 + kp2*ref_amp2*trig2*x24*x50 + kp2*ref_offset2*x24*x50 + ref_amp2*trig2*x28*x55 - ref_offset2*x61 - x26*x61 - x29*x56 - x30*x56 + x34*x60 - x50*x59 + x55*z2 - x56*z2);
   if (out) {
      out[0] = x52;
      out[1] = x44;
      out[2] = dist_on*x48;
      out[3] = x20;
      out[4] = x41;
      out[5] = x31;
      out[6] = x31*x34 + x41*x50;
      out[7] = x24*x31 + x34*x41;
      out[8] = x37;
      out[9] = x35;
      out[10] = x27;
      out[11] = x25;
   }
}

/* closed loop, section 6.2: flatness law with DO (12), full state
 *   in[6]: q1, q1dot, q2, q2dot, z1, z2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_do_full_state_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double kp1 = p->kp[0], kp2 = p->kp[1];
   const double kd1 = p->kd[0], kd2 = p->kd[1];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1];
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], z1 = state[4], z2 = state[5];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = k11*q1_del1 + k21*q2_del1;
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*q1_del2 + k22*q2_del2;
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = dist_on*(tau_load2 - x11*x12 - x13*x15);
   const double x17 = plant_g*plant_m2;
   const double x18 = -plant_d2*x14*x17;
   const double x19 = sin_q2*(q1dot*q1dot);
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = ctrl_d2*ctrl_g*ctrl_m2*x14;
   const double x23 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x24 = ref_amp2*ref_freq2*trig3;
   const double x25 = ref_amp2*trig2;
   const double x26 = ref_offset2 + x25;
   const double x27 = alpha2*q2dot + z2;
   const double x28 = x25*(ref_freq2*ref_freq2) + x27;
   const double x29 = -kd2*(q2dot - x24) - kp2*(q2 - x26) - x28;
   const double x30 = cos_q2*x21;
   const double x31 = x23 + x30;
   const double x32 = ref_amp1*ref_freq1*trig1;
   const double x33 = ref_amp1*trig0;
   const double x34 = ref_offset1 + x33;
   const double x35 = alpha1*q1dot + z1;
   const double x36 = x33*(ref_freq1*ref_freq1) + x35;
   const double x37 = -kd1*(q1dot - x32) - kp1*(q1 - x34) - x36;
   const double x38 = x19*x21 + x22 + x23*x29 + x31*x37;
   const double x39 = x10*(-x0*x19 + x16 + x18 + x38);
   const double x40 = plant_l1*sin_q1;
   const double x41 = dist_on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x40));
   const double x42 = sin_q2*(q2dot*q2dot);
   const double x43 = 2*q1dot*q2dot*sin_q2;
   const double x44 = ctrl_g*sin_q1;
   const double x45 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x23 + 2*x30;
   const double x46 = ctrl_d1*ctrl_m1*x44 + x20*x44 + x21*x42 - x21*x43 + x22 + x29*x31 + x37*x45;
   const double x47 = x10*(-plant_d1*plant_g*plant_m1*sin_q1 - x0*x42 + x0*x43 - x17*x40 + x18 + x41 + x46);
   dx[0] = q1dot;
   dx[1] = x39*x5 + x4*x47;
   dx[2] = q2dot;
   dx[3] = x39*(plant_I1 + 2*x1 + x4 + x6 + x8) + x47*x5;
   dx[4] = -alpha1*x35 - alpha1*(-kd1*q1dot + kd1*ref_amp1*ref_freq1*trig1 - kp1*q1 + kp1*ref_amp1*trig0 + kp1*ref_offset1 - x36);
   dx[5] = -alpha2*x27 - alpha2*(-kd2*q2dot + kd2*ref_amp2*ref_freq2*trig3 - kp2*q2 + kp2*ref_amp2*trig2 + kp2*ref_offset2 - x28);
   if (out) {
      out[0] = x46;
      out[1] = x38;
      out[2] = x41;
      out[3] = x16;
      out[4] = x35;
      out[5] = x27;
      out[6] = x27*x31 + x35*x45;
      out[7] = x23*x27 + x31*x35;
      out[8] = x34;
      out[9] = x32;
      out[10] = x26;
      out[11] = x24;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   in[6]: q1, q1dot, q2, q2dot, z1, z2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dz1, dz2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_do_full_state_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double friction_eps = p->friction_eps;
   const double kp1 = p->kp[0], kp2 = p->kp[1];
   const double kd1 = p->kd[0], kd2 = p->kd[1];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1];
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double tau_max1 = p->tau_max[0], tau_max2 = p->tau_max[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], z1 = state[4], z2 = state[5];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*(q1dot*q1dot);
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*q1_del1 + k21*q2_del1;
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*q1_del2 + k22*q2_del2;
   const double x19 = plant_l2*x12;
   const double x20 = tau_load2 - x16*x17 - x18*x19;
   const double x21 = ctrl_l1*ctrl_m2;
   const double x22 = ctrl_d2*x21;
   const double x23 = ctrl_d2*ctrl_g*ctrl_m2*x12;
   const double x24 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x25 = ref_amp2*ref_freq2*trig3;
   const double x26 = ref_amp2*trig2;
   const double x27 = ref_offset2 + x26;
   const double x28 = ref_freq2*ref_freq2;
   const double x29 = x26*x28;
   const double x30 = alpha2*q2dot;
   const double x31 = x30 + z2;
   const double x32 = -kd2*(q2dot - x25) - kp2*(q2 - x27) - x29 - x31;
   const double x33 = cos_q2*x22;
   const double x34 = x24 + x33;
   const double x35 = ref_amp1*ref_freq1*trig1;
   const double x36 = ref_amp1*trig0;
   const double x37 = ref_offset1 + x36;
   const double x38 = ref_freq1*ref_freq1;
   const double x39 = x36*x38;
   const double x40 = alpha1*q1dot;
   const double x41 = x40 + z1;
   const double x42 = -kd1*(q1dot - x35) - kp1*(q1 - x37) - x39 - x41;
   const double x43 = x11*x22 + x23 + x24*x32 + x34*x42;
   const double x44 = fmin(fmax(x43, -tau_max2), tau_max2);
   const double x45 = -x44;
   const double x46 = x10*(dist_on*x20 - friction_b2*q2dot - x0*x11 - x14 - x45 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x47 = plant_l1*sin_q1;
   const double x48 = sin_q2*(q2dot*q2dot);
   const double x49 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x47);
   const double x50 = ctrl_g*sin_q1;
   const double x51 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x24 + 2*x33;
   const double x52 = ctrl_d1*ctrl_m1*x50 - 2*q1dot*q2dot*sin_q2*x22 + x21*x50 + x22*x48 + x23 + x32*x34 + x42*x51;
   const double x53 = fmin(fmax(x52, -tau_max1), tau_max1);
   const double x54 = -x53;
   const double x55 = x10*(dist_on*x49 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x48 - x13*x47 - x14 - x54 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   const double x56 = x34*x34;
   const double x57 = x24*x51;
   const double x58 = 1.0/(-x56 + x57);
   const double x59 = kp1*x56;
   const double x60 = x43 + x45;
   const double x61 = x52 + x54;
   const double x62 = kp2*x56;
   dx[0] = q1dot;
   dx[1] = x4*x55 + x46*x5;
   dx[2] = q2dot;
   dx[3] = x46*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x55;
   dx[4] = -alpha1*x41 - alpha1*x58*(alpha1*q1dot*x56 + kd1*q1dot*x56 - kd1*q1dot*x57 + kd1*ref_amp1*ref_freq1*trig1*x24*x51 - kd1*x35*x56 + kp1*q1*x56 - kp1*q1*x57 + kp1*ref_amp1*trig0*x24*x51 + kp1*ref_offset1*x24*x51 + ref_amp1*trig0*x38*x56 - ref_offset1*x59 - x24*x61 + x34*x60 - x36*x59 - x39*x57 - x40*x57 + x56*z1 - x57*z1);
   dx[5] = -alpha2*x31 - alpha2*x58*(alpha2*q2dot*x56 + kd2*q2dot*x56 - kd2*q2dot*x57 + kd2*ref_amp2*ref_freq2*trig3*x24*x51 - kd2*x25*x56 + kp2*q2*x56 - kp2*q2*x57 + kp2*ref_amp2*trig2*x24*x51 + kp2*ref_offset2*x24*x51 + ref_amp2*trig2*x28*x56 - ref_offset2*x62 - x26*x62 - x29*x57 - x30*x57 + x34*x61 - x51*x60 + x56*z2 - x57*z2);
   if (out) {
      out[0] = x53;
      out[1] = x44;
      out[2] = dist_on*x49;
      out[3] = dist_on*x20;
      out[4] = x41;
      out[5] = x31;
      out[6] = x31*x34 + x41*x51;
      out[7] = x24*x31 + x34*x41;
      out[8] = x37;
      out[9] = x35;
      out[10] = x27;
      out[11] = x25;
   }
}

/* closed loop, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_hgo_do_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   const double kp1 = p->kp[0], kp2 = p->kp[1];
   const double kd1 = p->kd[0], kd2 = p->kd[1];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1];
   const double theta1 = p->theta[0], theta2 = p->theta[1];
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], qhat1 = state[4];
   const double what1 = state[5], qhat2 = state[6], what2 = state[7], z1 = state[8], z2 = state[9];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7], sin_qhat1 = trig[8], cos_qhat1 = trig[9];
   const double sin_qhat2 = trig[10], cos_qhat2 = trig[11];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = x1 + x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = k11*q1_del1 + k21*q2_del1;
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*q1_del2 + k22*q2_del2;
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = dist_on*(tau_load2 - x11*x12 - x13*x15);
   const double x17 = plant_g*plant_m2;
   const double x18 = plant_d2*x14*x17;
   const double x19 = sin_q2*x0;
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = sin_qhat2*x21;
   const double x23 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x24 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x25 = -what2;
   const double x26 = ref_amp2*ref_freq2*trig3;
   const double x27 = -qhat2;
   const double x28 = ref_amp2*trig2;
   const double x29 = ref_offset2 + x28;
   const double x30 = alpha2*what2 + z2;
   const double x31 = x28*(ref_freq2*ref_freq2) + x30;
   const double x32 = -kd2*(-x25 - x26) - kp2*(-x27 - x29) - x31;
   const double x33 = cos_qhat2*x21;
   const double x34 = -x24 - x33;
   const double x35 = -what1;
   const double x36 = ref_amp1*ref_freq1*trig1;
   const double x37 = -qhat1;
   const double x38 = ref_amp1*trig0;
   const double x39 = ref_offset1 + x38;
   const double x40 = alpha1*what1 + z1;
   const double x41 = x38*(ref_freq1*ref_freq1) + x40;
   const double x42 = -kd1*(-x35 - x36) - kp1*(-x37 - x39) - x41;
   const double x43 = x22*(what1*what1) - x23 + x24*x32 + x34*x42;
   const double x44 = x10*(x16 + x18 - x19*q1dot*q1dot + x43);
   const double x45 = plant_l1*sin_q1;
   const double x46 = dist_on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x45));
   const double x47 = ctrl_g*sin_qhat1;
   const double x48 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x24 + 2*x33;
   const double x49 = ctrl_d1*ctrl_m1*x47 - 2*what1*what2*x22 + x20*x47 + x22*(what2*what2) + x23 + x32*x34 + x42*x48;
   const double x50 = x10*(-plant_d1*plant_g*plant_m1*sin_q1 + 2*q1dot*q2dot*x19 - x17*x45 - x18 - x19*q2dot*q2dot + x46 + x49);
   const double x51 = -q1 - x37;
   const double x52 = -kd1*ref_amp1*ref_freq1*trig1 + kd1*what1 + kp1*qhat1 - kp1*ref_amp1*trig0 - kp1*ref_offset1 + x41;
   const double x53 = -q2 - x27;
   const double x54 = -kd2*ref_amp2*ref_freq2*trig3 + kd2*what2 + kp2*qhat2 - kp2*ref_amp2*trig2 - kp2*ref_offset2 + x31;
   dx[0] = q1dot;
   dx[1] = x4*x50 + x44*x5;
   dx[2] = q2dot;
   dx[3] = x44*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x50;
   dx[4] = -2*theta1*x51 - x35;
   dx[5] = hgo_uses_tauhat*x40 - x51*theta1*theta1 - x52;
   dx[6] = -2*theta2*x53 - x25;
   dx[7] = hgo_uses_tauhat*x30 - x53*theta2*theta2 - x54;
   dx[8] = -alpha1*x40 + alpha1*x52;
   dx[9] = -alpha2*x30 + alpha2*x54;
   if (out) {
      out[0] = x49;
      out[1] = x43;
      out[2] = x46;
      out[3] = x16;
      out[4] = x40;
      out[5] = x30;
      out[6] = x30*x34 + x40*x48;
      out[7] = x24*x30 + x34*x40;
      out[8] = x39;
      out[9] = x36;
      out[10] = x29;
      out[11] = x26;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_hgo_do_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   const double friction_eps = p->friction_eps;
   const double kp1 = p->kp[0], kp2 = p->kp[1];
   const double kd1 = p->kd[0], kd2 = p->kd[1];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1];
   const double theta1 = p->theta[0], theta2 = p->theta[1];
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double tau_max1 = p->tau_max[0], tau_max2 = p->tau_max[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], qhat1 = state[4];
   const double what1 = state[5], qhat2 = state[6], what2 = state[7], z1 = state[8], z2 = state[9];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7], sin_qhat1 = trig[8], cos_qhat1 = trig[9];
   const double sin_qhat2 = trig[10], cos_qhat2 = trig[11];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = x1 + x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*q1_del1 + k21*q2_del1;
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*q1_del2 + k22*q2_del2;
   const double x19 = plant_l2*x12;
   const double x20 = dist_on*(tau_load2 - x16*x17 - x18*x19);
   const double x21 = ctrl_l1*ctrl_m2;
   const double x22 = ctrl_d2*x21;
   const double x23 = sin_qhat2*x22;
   const double x24 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x25 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x26 = -what2;
   const double x27 = ref_amp2*ref_freq2*trig3;
   const double x28 = -qhat2;
   const double x29 = ref_amp2*trig2;
   const double x30 = ref_offset2 + x29;
   const double x31 = ref_freq2*ref_freq2;
   const double x32 = x29*x31;
   const double x33 = alpha2*what2;
   const double x34 = x33 + z2;
   const double x35 = -kd2*(-x26 - x27) - kp2*(-x28 - x30) - x32 - x34;
   const double x36 = cos_qhat2*x22;
   const double x37 = -x25 - x36;
   const double x38 = -what1;
   const double x39 = ref_amp1*ref_freq1*trig1;
   const double x40 = -qhat1;
   const double x41 = ref_amp1*trig0;
   const double x42 = ref_offset1 + x41;
   const double x43 = ref_freq1*ref_freq1;
   const double x44 = x41*x43;
   const double x45 = alpha1*what1;
   const double x46 = x45 + z1;
   const double x47 = -kd1*(-x38 - x39) - kp1*(-x40 - x42) - x44 - x46;
   const double x48 = x23*(what1*what1) - x24 + x25*x35 + x37*x47;
   const double x49 = fmin(fmax(x48, -tau_max2), tau_max2);
   const double x50 = x10*(-friction_b2*q2dot - x11*q1dot*q1dot + x14 + x20 + x49 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x51 = plant_l1*sin_q1;
   const double x52 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x51);
   const double x53 = ctrl_g*sin_qhat1;
   const double x54 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x25 + 2*x36;
   const double x55 = ctrl_d1*ctrl_m1*x53 - 2*what1*what2*x23 + x21*x53 + x23*(what2*what2) + x24 + x35*x37 + x47*x54;
   const double x56 = fmin(fmax(x55, -tau_max1), tau_max1);
   const double x57 = -x56;
   const double x58 = x10*(dist_on*x52 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x51 - x14 - x57 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   const double x59 = -q1 - x40;
   const double x60 = x37*x37;
   const double x61 = x25*x54;
   const double x62 = 1.0/(-x60 + x61);
   const double x63 = kp1*x60;
   const double x64 = x48 - x49;
   const double x65 = x55 + x57;
   const double x66 = x62*(alpha1*what1*x60 + kd1*ref_amp1*ref_freq1*trig1*x25*x54 + kd1*what1*x60 - kd1*what1*x61 - kd1*x39*x60 + kp1*qhat1*x60 - kp1*qhat1*x61 + kp1*ref_amp1*trig0*x25*x54 + kp1*ref_offset1*x25*x54 + ref_amp1*trig0*x43*x60 - ref_offset1*x63 - x25*x65 + x37*x64 - x41*x63 - x44*x61 - x45*x61 + x60*z1 - x61*z1);
   const double x67 = -q2 - x28;
   const double x68 = kp2*x60;
   const double x69 = x62*(alpha2*what2*x60 + kd2*ref_amp2*ref_freq2*trig3*x25*x54 + kd2*what2*x60 - kd2*what2*x61 - kd2*x27*x60 + kp2*qhat2*x60 - kp2*qhat2*x61 + kp2*ref_amp2*trig2*x25*x54 + kp2*ref_offset2*x25*x54 + ref_amp2*trig2*x31*x60 - ref_offset2*x68 - x29*x68 - x32*x61 - x33*x61 + x37*x65 - x54*x64 + x60*z2 - x61*z2);
   dx[0] = q1dot;
   dx[1] = x4*x58 + x5*x50;
   dx[2] = q2dot;
   dx[3] = x5*x58 + x50*(plant_I1 + 2*x1 + x4 + x6 + x8);
   dx[4] = -2*theta1*x59 - x38;
   dx[5] = hgo_uses_tauhat*x46 - x59*theta1*theta1 + x66;
   dx[6] = -2*theta2*x67 - x26;
   dx[7] = hgo_uses_tauhat*x34 - x67*theta2*theta2 + x69;
   dx[8] = -alpha1*x46 - alpha1*x66;
   dx[9] = -alpha2*x34 - alpha2*x69;
   if (out) {
      out[0] = x56;
      out[1] = x49;
      out[2] = dist_on*x52;
      out[3] = x20;
      out[4] = x46;
      out[5] = x34;
      out[6] = x34*x37 + x46*x54;
      out[7] = x25*x34 + x37*x46;
      out[8] = x42;
      out[9] = x39;
      out[10] = x30;
      out[11] = x27;
   }
}

/* closed loop, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_hgo_do_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   const double kp1 = p->kp[0], kp2 = p->kp[1];
   const double kd1 = p->kd[0], kd2 = p->kd[1];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1];
   const double theta1 = p->theta[0], theta2 = p->theta[1];
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], qhat1 = state[4];
   const double what1 = state[5], qhat2 = state[6], what2 = state[7], z1 = state[8], z2 = state[9];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7], sin_qhat1 = trig[8], cos_qhat1 = trig[9];
   const double sin_qhat2 = trig[10], cos_qhat2 = trig[11];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = k11*q1_del1 + k21*q2_del1;
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*q1_del2 + k22*q2_del2;
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = dist_on*(tau_load2 - x11*x12 - x13*x15);
   const double x17 = plant_g*plant_m2;
   const double x18 = -plant_d2*x14*x17;
   const double x19 = sin_q2*x0;
   const double x20 = ctrl_l1*ctrl_m2;
   const double x21 = ctrl_d2*x20;
   const double x22 = sin_qhat2*x21;
   const double x23 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x24 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x25 = -what2;
   const double x26 = ref_amp2*ref_freq2*trig3;
   const double x27 = -qhat2;
   const double x28 = ref_amp2*trig2;
   const double x29 = ref_offset2 + x28;
   const double x30 = alpha2*what2 + z2;
   const double x31 = x28*(ref_freq2*ref_freq2) + x30;
   const double x32 = -kd2*(-x25 - x26) - kp2*(-x27 - x29) - x31;
   const double x33 = cos_qhat2*x21;
   const double x34 = x24 + x33;
   const double x35 = -what1;
   const double x36 = ref_amp1*ref_freq1*trig1;
   const double x37 = -qhat1;
   const double x38 = ref_amp1*trig0;
   const double x39 = ref_offset1 + x38;
   const double x40 = alpha1*what1 + z1;
   const double x41 = x38*(ref_freq1*ref_freq1) + x40;
   const double x42 = -kd1*(-x35 - x36) - kp1*(-x37 - x39) - x41;
   const double x43 = x22*(what1*what1) + x23 + x24*x32 + x34*x42;
   const double x44 = x10*(x16 + x18 - x19*q1dot*q1dot + x43);
   const double x45 = plant_l1*sin_q1;
   const double x46 = dist_on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x45));
   const double x47 = ctrl_g*sin_qhat1;
   const double x48 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x24 + 2*x33;
   const double x49 = ctrl_d1*ctrl_m1*x47 - 2*what1*what2*x22 + x20*x47 + x22*(what2*what2) + x23 + x32*x34 + x42*x48;
   const double x50 = x10*(-plant_d1*plant_g*plant_m1*sin_q1 + 2*q1dot*q2dot*x19 - x17*x45 + x18 - x19*q2dot*q2dot + x46 + x49);
   const double x51 = -q1 - x37;
   const double x52 = -kd1*ref_amp1*ref_freq1*trig1 + kd1*what1 + kp1*qhat1 - kp1*ref_amp1*trig0 - kp1*ref_offset1 + x41;
   const double x53 = -q2 - x27;
   const double x54 = -kd2*ref_amp2*ref_freq2*trig3 + kd2*what2 + kp2*qhat2 - kp2*ref_amp2*trig2 - kp2*ref_offset2 + x31;
   dx[0] = q1dot;
   dx[1] = x4*x50 + x44*x5;
   dx[2] = q2dot;
   dx[3] = x44*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x50;
   dx[4] = -2*theta1*x51 - x35;
   dx[5] = hgo_uses_tauhat*x40 - x51*theta1*theta1 - x52;
   dx[6] = -2*theta2*x53 - x25;
   dx[7] = hgo_uses_tauhat*x30 - x53*theta2*theta2 - x54;
   dx[8] = -alpha1*x40 + alpha1*x52;
   dx[9] = -alpha2*x30 + alpha2*x54;
   if (out) {
      out[0] = x49;
      out[1] = x43;
      out[2] = x46;
      out[3] = x16;
      out[4] = x40;
      out[5] = x30;
      out[6] = x30*x34 + x40*x48;
      out[7] = x24*x30 + x34*x40;
      out[8] = x39;
      out[9] = x36;
      out[10] = x29;
      out[11] = x26;
   }
}

/* closed loop, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dz1, dz2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_hgo_do_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   const double friction_eps = p->friction_eps;
   const double kp1 = p->kp[0], kp2 = p->kp[1];
   const double kd1 = p->kd[0], kd2 = p->kd[1];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1];
   const double theta1 = p->theta[0], theta2 = p->theta[1];
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double tau_max1 = p->tau_max[0], tau_max2 = p->tau_max[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], qhat1 = state[4];
   const double what1 = state[5], qhat2 = state[6], what2 = state[7], z1 = state[8], z2 = state[9];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7], sin_qhat1 = trig[8], cos_qhat1 = trig[9];
   const double sin_qhat2 = trig[10], cos_qhat2 = trig[11];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*q1_del1 + k21*q2_del1;
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*q1_del2 + k22*q2_del2;
   const double x19 = plant_l2*x12;
   const double x20 = tau_load2 - x16*x17 - x18*x19;
   const double x21 = ctrl_l1*ctrl_m2;
   const double x22 = ctrl_d2*x21;
   const double x23 = sin_qhat2*x22;
   const double x24 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x25 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x26 = -what2;
   const double x27 = ref_amp2*ref_freq2*trig3;
   const double x28 = -qhat2;
   const double x29 = ref_amp2*trig2;
   const double x30 = ref_offset2 + x29;
   const double x31 = ref_freq2*ref_freq2;
   const double x32 = x29*x31;
   const double x33 = alpha2*what2;
   const double x34 = x33 + z2;
   const double x35 = -kd2*(-x26 - x27) - kp2*(-x28 - x30) - x32 - x34;
   const double x36 = cos_qhat2*x22;
   const double x37 = x25 + x36;
   const double x38 = -what1;
   const double x39 = ref_amp1*ref_freq1*trig1;
   const double x40 = -qhat1;
   const double x41 = ref_amp1*trig0;
   const double x42 = ref_offset1 + x41;
   const double x43 = ref_freq1*ref_freq1;
   const double x44 = x41*x43;
   const double x45 = alpha1*what1;
   const double x46 = x45 + z1;
   const double x47 = -kd1*(-x38 - x39) - kp1*(-x40 - x42) - x44 - x46;
   const double x48 = x23*(what1*what1) + x24 + x25*x35 + x37*x47;
   const double x49 = fmin(fmax(x48, -tau_max2), tau_max2);
   const double x50 = -x49;
   const double x51 = x10*(dist_on*x20 - friction_b2*q2dot - x11*q1dot*q1dot - x14 - x50 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x52 = plant_l1*sin_q1;
   const double x53 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x52);
   const double x54 = ctrl_g*sin_qhat1;
   const double x55 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + x25 + 2*x36;
   const double x56 = ctrl_d1*ctrl_m1*x54 - 2*what1*what2*x23 + x21*x54 + x23*(what2*what2) + x24 + x35*x37 + x47*x55;
   const double x57 = fmin(fmax(x56, -tau_max1), tau_max1);
   const double x58 = -x57;
   const double x59 = x10*(dist_on*x53 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x52 - x14 - x58 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   const double x60 = -q1 - x40;
   const double x61 = x37*x37;
   const double x62 = x25*x55;
   const double x63 = 1.0/(-x61 + x62);
   const double x64 = kp1*x61;
   const double x65 = x48 + x50;
   const double x66 = x56 + x58;
   const double x67 = x63*(alpha1*what1*x61 + kd1*ref_amp1*ref_freq1*trig1*x25*x55 + kd1*what1*x61 - kd1*what1*x62 - kd1*x39*x61 + kp1*qhat1*x61 - kp1*qhat1*x62 + kp1*ref_amp1*trig0*x25*x55 + kp1*ref_offset1*x25*x55 + ref_amp1*trig0*x43*x61 - ref_offset1*x64 - x25*x66 + x37*x65 - x41*x64 - x44*x62 - x45*x62 + x61*z1 - x62*z1);
   const double x68 = -q2 - x28;
   const double x69 = kp2*x61;
   const double x70 = x63*(alpha2*what2*x61 + kd2*ref_amp2*ref_freq2*trig3*x25*x55 + kd2*what2*x61 - kd2*what2*x62 - kd2*x27*x61 + kp2*qhat2*x61 - kp2*qhat2*x62 + kp2*ref_amp2*trig2*x25*x55 + kp2*ref_offset2*x25*x55 + ref_amp2*trig2*x31*x61 - ref_offset2*x69 - x29*x69 - x32*x62 - x33*x62 + x37*x66 - x55*x65 + x61*z2 - x62*z2);
   dx[0] = q1dot;
   dx[1] = x4*x59 + x5*x51;
   dx[2] = q2dot;
   dx[3] = x5*x59 + x51*(plant_I1 + 2*x1 + x4 + x6 + x8);
   dx[4] = -2*theta1*x60 - x38;
   dx[5] = hgo_uses_tauhat*x46 - x60*theta1*theta1 + x67;
   dx[6] = -2*theta2*x68 - x26;
   dx[7] = hgo_uses_tauhat*x34 - x68*theta2*theta2 + x70;
   dx[8] = -alpha1*x46 - alpha1*x67;
   dx[9] = -alpha2*x34 - alpha2*x70;
   if (out) {
      out[0] = x57;
      out[1] = x49;
      out[2] = dist_on*x53;
      out[3] = dist_on*x20;
      out[4] = x46;
      out[5] = x34;
      out[6] = x34*x37 + x46*x55;
      out[7] = x25*x34 + x37*x46;
      out[8] = x42;
      out[9] = x39;
      out[10] = x30;
      out[11] = x27;
   }
}

/* closed loop, beyond the paper: momentum DO, full state
 *   in[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_do_full_state_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double kp1 = p->kp[0], kp2 = p->kp[1];
   const double kd1 = p->kd[0], kd2 = p->kd[1];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1];
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], xi1 = state[4], xi2 = state[5];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = x1 + x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = cos_q2*cos_q2;
   const double x11 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 - x10*x9 + x3*x6 + x9);
   const double x12 = k11*q1_del1 + k21*q2_del1;
   const double x13 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x14 = k12*q1_del2 + k22*q2_del2;
   const double x15 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x16 = plant_l2*x15;
   const double x17 = dist_on*(tau_load2 - x12*x13 - x14*x16);
   const double x18 = plant_g*plant_m2;
   const double x19 = plant_d2*x15*x18;
   const double x20 = sin_q2*(q1dot*q1dot);
   const double x21 = ctrl_d2*ctrl_d2;
   const double x22 = ctrl_m2*x21;
   const double x23 = ctrl_I2 + x22;
   const double x24 = ctrl_l1*ctrl_m2;
   const double x25 = ctrl_d2*x24;
   const double x26 = cos_q2*x25;
   const double x27 = x23 + x26;
   const double x28 = -x27;
   const double x29 = alpha2*(q1dot*x28 + q2dot*x23 - xi2);
   const double x30 = ctrl_d2*ctrl_g*ctrl_m2*x15;
   const double x31 = ref_amp2*trig2;
   const double x32 = ref_amp2*ref_freq2*trig3;
   const double x33 = ref_offset2 + x31;
   const double x34 = -kd2*(q2dot - x32) - kp2*(q2 - x33) - x31*ref_freq2*ref_freq2;
   const double x35 = ref_amp1*trig0;
   const double x36 = ref_amp1*ref_freq1*trig1;
   const double x37 = ref_offset1 + x35;
   const double x38 = -kd1*(q1dot - x36) - kp1*(q1 - x37) - x35*ref_freq1*ref_freq1;
   const double x39 = x20*x25 + x23*x34 + x28*x38;
   const double x40 = -x29 - x30 + x39;
   const double x41 = x11*(-x0*x20 + x17 + x19 + x40);
   const double x42 = plant_l1*sin_q1;
   const double x43 = dist_on*(tau_load1 + x12*(cos_q1*plant_l1 + x13) + x14*(x16 + x42));
   const double x44 = sin_q2*(q2dot*q2dot);
   const double x45 = 2*q1dot;
   const double x46 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x47 = ctrl_l1*ctrl_l1;
   const double x48 = ctrl_m2*x47;
   const double x49 = ctrl_I1 + x23 + 2*x26 + x46 + x48;
   const double x50 = alpha1*(q1dot*x49 + q2dot*x28 - xi1);
   const double x51 = ctrl_g*sin_q1;
   const double x52 = sin_q2*x25;
   const double x53 = -q2dot*x45*x52 + x25*x44 + x28*x34 + x38*x49;
   const double x54 = ctrl_d1*ctrl_m1*x51 + x24*x51 + x30 - x50 + x53;
   const double x55 = x11*(-plant_d1*plant_g*plant_m1*sin_q1 + q2dot*sin_q2*x0*x45 - x0*x44 - x18*x42 - x19 + x43 + x54);
   dx[0] = q1dot;
   dx[1] = x4*x55 + x41*x5;
   dx[2] = q2dot;
   dx[3] = x41*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x55;
   dx[4] = x53;
   dx[5] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x52) + x39;
   if (out) {
      const double x56 = x21*x47*(ctrl_m2*ctrl_m2);
      const double x57 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x22 + ctrl_I2*x46 + ctrl_I2*x48 - x10*x56 + x22*x46 + x56);
      const double x58 = x29*x57;
      const double x59 = x50*x57;
      out[0] = x54;
      out[1] = x40;
      out[2] = x43;
      out[3] = x17;
      out[4] = x23*x59 + x27*x58;
      out[5] = x27*x59 + x49*x58;
      out[6] = x50;
      out[7] = x29;
      out[8] = x37;
      out[9] = x36;
      out[10] = x33;
      out[11] = x32;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: momentum DO, full state
 *   in[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_do_full_state_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double friction_eps = p->friction_eps;
   const double kp1 = p->kp[0], kp2 = p->kp[1];
   const double kd1 = p->kd[0], kd2 = p->kd[1];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1];
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double tau_max1 = p->tau_max[0], tau_max2 = p->tau_max[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], xi1 = state[4], xi2 = state[5];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = x1 + x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = cos_q2*cos_q2;
   const double x11 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 - x10*x9 + x3*x6 + x9);
   const double x12 = sin_q2*(q1dot*q1dot);
   const double x13 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x14 = plant_g*plant_m2;
   const double x15 = plant_d2*x13*x14;
   const double x16 = 1.0/friction_eps;
   const double x17 = k11*q1_del1 + k21*q2_del1;
   const double x18 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x19 = k12*q1_del2 + k22*q2_del2;
   const double x20 = plant_l2*x13;
   const double x21 = dist_on*(tau_load2 - x17*x18 - x19*x20);
   const double x22 = ctrl_l1*ctrl_m2;
   const double x23 = ctrl_d2*x22;
   const double x24 = ctrl_d2*ctrl_g*ctrl_m2*x13;
   const double x25 = ctrl_d2*ctrl_d2;
   const double x26 = ctrl_m2*x25;
   const double x27 = ctrl_I2 + x26;
   const double x28 = cos_q2*x23;
   const double x29 = x27 + x28;
   const double x30 = -x29;
   const double x31 = alpha2*(q1dot*x30 + q2dot*x27 - xi2);
   const double x32 = ref_amp2*trig2;
   const double x33 = ref_amp2*ref_freq2*trig3;
   const double x34 = ref_offset2 + x32;
   const double x35 = -kd2*(q2dot - x33) - kp2*(q2 - x34) - x32*ref_freq2*ref_freq2;
   const double x36 = ref_amp1*trig0;
   const double x37 = ref_amp1*ref_freq1*trig1;
   const double x38 = ref_offset1 + x36;
   const double x39 = -kd1*(q1dot - x37) - kp1*(q1 - x38) - x36*ref_freq1*ref_freq1;
   const double x40 = fmin(fmax(x12*x23 - x24 + x27*x35 + x30*x39 - x31, -tau_max2), tau_max2);
   const double x41 = x11*(-friction_b2*q2dot - x0*x12 + x15 + x21 + x40 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x16)
   )));
   const double x42 = plant_l1*sin_q1;
   const double x43 = sin_q2*(q2dot*q2dot);
   const double x44 = tau_load1 + x17*(cos_q1*plant_l1 + x18) + x19*(x20 + x42);
   const double x45 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x46 = ctrl_l1*ctrl_l1;
   const double x47 = ctrl_m2*x46;
   const double x48 = ctrl_I1 + x27 + 2*x28 + x45 + x47;
   const double x49 = sin_q2*x23;
   const double x50 = alpha1*(q1dot*x48 + q2dot*x30 - xi1);
   const double x51 = ctrl_g*sin_q1;
   const double x52 = ctrl_d1*ctrl_m1*x51 + x22*x51 + x24 - x50;
   const double x53 = fmin(fmax(-2*q1dot*q2dot*x49 + x23*x43 + x30*x35 + x39*x48 + x52, -tau_max1), tau_max1);
   const double x54 = -x53;
   const double x55 = x11*(dist_on*x44 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x43 - x14*x42 - x15 - x54 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x16)
   )));
   dx[0] = q1dot;
   dx[1] = x4*x55 + x41*x5;
   dx[2] = q2dot;
   dx[3] = x41*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x55;
   dx[4] = -x52 - x54;
   dx[5] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x49) + x24 + x31 + x40;
   if (out) {
      const double x56 = x25*x46*(ctrl_m2*ctrl_m2);
      const double x57 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x26 + ctrl_I2*x45 + ctrl_I2*x47 - x10*x56 + x26*x45 + x56);
      const double x58 = x31*x57;
      const double x59 = x50*x57;
      out[0] = x53;
      out[1] = x40;
      out[2] = dist_on*x44;
      out[3] = x21;
      out[4] = x27*x59 + x29*x58;
      out[5] = x29*x59 + x48*x58;
      out[6] = x50;
      out[7] = x31;
      out[8] = x38;
      out[9] = x37;
      out[10] = x34;
      out[11] = x33;
   }
}

/* closed loop, beyond the paper: momentum DO, full state
 *   in[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_do_full_state_momentum_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double kp1 = p->kp[0], kp2 = p->kp[1];
   const double kd1 = p->kd[0], kd2 = p->kd[1];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1];
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], xi1 = state[4], xi2 = state[5];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = cos_q2*cos_q2;
   const double x11 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 - x10*x9 + x3*x6 + x9);
   const double x12 = k11*q1_del1 + k21*q2_del1;
   const double x13 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x14 = k12*q1_del2 + k22*q2_del2;
   const double x15 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x16 = plant_l2*x15;
   const double x17 = dist_on*(tau_load2 - x12*x13 - x14*x16);
   const double x18 = plant_g*plant_m2;
   const double x19 = -plant_d2*x15*x18;
   const double x20 = sin_q2*(q1dot*q1dot);
   const double x21 = ctrl_d2*ctrl_d2;
   const double x22 = ctrl_m2*x21;
   const double x23 = ctrl_I2 + x22;
   const double x24 = ctrl_l1*ctrl_m2;
   const double x25 = ctrl_d2*x24;
   const double x26 = cos_q2*x25;
   const double x27 = x23 + x26;
   const double x28 = alpha2*(q1dot*x27 + q2dot*x23 - xi2);
   const double x29 = ctrl_d2*ctrl_g*ctrl_m2*x15;
   const double x30 = ref_amp2*trig2;
   const double x31 = ref_amp2*ref_freq2*trig3;
   const double x32 = ref_offset2 + x30;
   const double x33 = -kd2*(q2dot - x31) - kp2*(q2 - x32) - x30*ref_freq2*ref_freq2;
   const double x34 = ref_amp1*trig0;
   const double x35 = ref_amp1*ref_freq1*trig1;
   const double x36 = ref_offset1 + x34;
   const double x37 = -kd1*(q1dot - x35) - kp1*(q1 - x36) - x34*ref_freq1*ref_freq1;
   const double x38 = x20*x25 + x23*x33 + x27*x37;
   const double x39 = -x28 + x29 + x38;
   const double x40 = x11*(-x0*x20 + x17 + x19 + x39);
   const double x41 = plant_l1*sin_q1;
   const double x42 = dist_on*(tau_load1 + x12*(cos_q1*plant_l1 + x13) + x14*(x16 + x41));
   const double x43 = sin_q2*(q2dot*q2dot);
   const double x44 = 2*q1dot;
   const double x45 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x46 = ctrl_l1*ctrl_l1;
   const double x47 = ctrl_m2*x46;
   const double x48 = ctrl_I1 + x23 + 2*x26 + x45 + x47;
   const double x49 = alpha1*(q1dot*x48 + q2dot*x27 - xi1);
   const double x50 = ctrl_g*sin_q1;
   const double x51 = sin_q2*x25;
   const double x52 = -q2dot*x44*x51 + x25*x43 + x27*x33 + x37*x48;
   const double x53 = ctrl_d1*ctrl_m1*x50 + x24*x50 + x29 - x49 + x52;
   const double x54 = x11*(-plant_d1*plant_g*plant_m1*sin_q1 + q2dot*sin_q2*x0*x44 - x0*x43 - x18*x41 + x19 + x42 + x53);
   dx[0] = q1dot;
   dx[1] = x4*x54 + x40*x5;
   dx[2] = q2dot;
   dx[3] = x40*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x54;
   dx[4] = x52;
   dx[5] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x51) + x38;
   if (out) {
      const double x55 = -x27;
      const double x56 = x21*x46*(ctrl_m2*ctrl_m2);
      const double x57 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x22 + ctrl_I2*x45 + ctrl_I2*x47 - x10*x56 + x22*x45 + x56);
      const double x58 = x28*x57;
      const double x59 = x49*x57;
      out[0] = x53;
      out[1] = x39;
      out[2] = x42;
      out[3] = x17;
      out[4] = x23*x59 + x55*x58;
      out[5] = x48*x58 + x55*x59;
      out[6] = x49;
      out[7] = x28;
      out[8] = x36;
      out[9] = x35;
      out[10] = x32;
      out[11] = x31;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: momentum DO, full state
 *   in[6]: q1, q1dot, q2, q2dot, xi1, xi2
 *   dx[6]: dq1, dq1dot, dq2, dq2dot, dxi1, dxi2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_do_full_state_momentum_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double friction_eps = p->friction_eps;
   const double kp1 = p->kp[0], kp2 = p->kp[1];
   const double kd1 = p->kd[0], kd2 = p->kd[1];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1];
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double tau_max1 = p->tau_max[0], tau_max2 = p->tau_max[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], xi1 = state[4], xi2 = state[5];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = cos_q2*cos_q2;
   const double x11 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 - x10*x9 + x3*x6 + x9);
   const double x12 = sin_q2*(q1dot*q1dot);
   const double x13 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x14 = plant_g*plant_m2;
   const double x15 = plant_d2*x13*x14;
   const double x16 = 1.0/friction_eps;
   const double x17 = k11*q1_del1 + k21*q2_del1;
   const double x18 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x19 = k12*q1_del2 + k22*q2_del2;
   const double x20 = plant_l2*x13;
   const double x21 = tau_load2 - x17*x18 - x19*x20;
   const double x22 = ctrl_l1*ctrl_m2;
   const double x23 = ctrl_d2*x22;
   const double x24 = ctrl_d2*ctrl_g*ctrl_m2*x13;
   const double x25 = ctrl_d2*ctrl_d2;
   const double x26 = ctrl_m2*x25;
   const double x27 = ctrl_I2 + x26;
   const double x28 = cos_q2*x23;
   const double x29 = x27 + x28;
   const double x30 = alpha2*(q1dot*x29 + q2dot*x27 - xi2);
   const double x31 = ref_amp2*trig2;
   const double x32 = ref_amp2*ref_freq2*trig3;
   const double x33 = ref_offset2 + x31;
   const double x34 = -kd2*(q2dot - x32) - kp2*(q2 - x33) - x31*ref_freq2*ref_freq2;
   const double x35 = ref_amp1*trig0;
   const double x36 = ref_amp1*ref_freq1*trig1;
   const double x37 = ref_offset1 + x35;
   const double x38 = -kd1*(q1dot - x36) - kp1*(q1 - x37) - x35*ref_freq1*ref_freq1;
   const double x39 = fmin(fmax(x12*x23 + x24 + x27*x34 + x29*x38 - x30, -tau_max2), tau_max2);
   const double x40 = x11*(dist_on*x21 - friction_b2*q2dot - x0*x12 - x15 + x39 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x16)
   )));
   const double x41 = plant_l1*sin_q1;
   const double x42 = sin_q2*(q2dot*q2dot);
   const double x43 = tau_load1 + x17*(cos_q1*plant_l1 + x18) + x19*(x20 + x41);
   const double x44 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x45 = ctrl_l1*ctrl_l1;
   const double x46 = ctrl_m2*x45;
   const double x47 = ctrl_I1 + x27 + 2*x28 + x44 + x46;
   const double x48 = sin_q2*x23;
   const double x49 = alpha1*(q1dot*x47 + q2dot*x29 - xi1);
   const double x50 = ctrl_g*sin_q1;
   const double x51 = ctrl_d1*ctrl_m1*x50 + x22*x50 + x24 - x49;
   const double x52 = fmin(fmax(-2*q1dot*q2dot*x48 + x23*x42 + x29*x34 + x38*x47 + x51, -tau_max1), tau_max1);
   const double x53 = -x52;
   const double x54 = x11*(dist_on*x43 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x0*x42 - x14*x41 - x15 - x53 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x16)
   )));
   dx[0] = q1dot;
   dx[1] = x4*x54 + x40*x5;
   dx[2] = q2dot;
   dx[3] = x40*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x54;
   dx[4] = -x51 - x53;
   dx[5] = q1dot*(ctrl_d2*ctrl_l1*ctrl_m2*q2dot*sin_q2 - q1dot*x48) - x24 + x30 + x39;
   if (out) {
      const double x55 = -x29;
      const double x56 = x25*x45*(ctrl_m2*ctrl_m2);
      const double x57 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x26 + ctrl_I2*x44 + ctrl_I2*x46 - x10*x56 + x26*x44 + x56);
      const double x58 = x30*x57;
      const double x59 = x49*x57;
      out[0] = x52;
      out[1] = x39;
      out[2] = dist_on*x43;
      out[3] = dist_on*x21;
      out[4] = x27*x59 + x55*x58;
      out[5] = x47*x58 + x55*x59;
      out[6] = x49;
      out[7] = x30;
      out[8] = x37;
      out[9] = x36;
      out[10] = x33;
      out[11] = x32;
   }
}

/* closed loop, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_hgo_do_momentum_lagrangian(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   const double kp1 = p->kp[0], kp2 = p->kp[1];
   const double kd1 = p->kd[0], kd2 = p->kd[1];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1];
   const double theta1 = p->theta[0], theta2 = p->theta[1];
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], qhat1 = state[4];
   const double what1 = state[5], qhat2 = state[6], what2 = state[7], xi1 = state[8], xi2 = state[9];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7], sin_qhat1 = trig[8], cos_qhat1 = trig[9];
   const double sin_qhat2 = trig[10], cos_qhat2 = trig[11];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = x1 + x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = k11*q1_del1 + k21*q2_del1;
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*q1_del2 + k22*q2_del2;
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = dist_on*(tau_load2 - x11*x12 - x13*x15);
   const double x17 = plant_g*plant_m2;
   const double x18 = plant_d2*x14*x17;
   const double x19 = sin_q2*x0;
   const double x20 = ctrl_d2*ctrl_d2;
   const double x21 = ctrl_m2*x20;
   const double x22 = ctrl_I2 + x21;
   const double x23 = what2*x22;
   const double x24 = ctrl_l1*ctrl_m2;
   const double x25 = ctrl_d2*x24;
   const double x26 = cos_qhat2*x25;
   const double x27 = x22 + x26;
   const double x28 = -x27;
   const double x29 = what1*x28 + x23 - xi2;
   const double x30 = alpha2*x29;
   const double x31 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x32 = ref_amp2*trig2;
   const double x33 = x32*(ref_freq2*ref_freq2);
   const double x34 = -what2;
   const double x35 = ref_amp2*ref_freq2*trig3;
   const double x36 = -qhat2;
   const double x37 = ref_offset2 + x32;
   const double x38 = -kd2*(-x34 - x35) - kp2*(-x36 - x37) - x33;
   const double x39 = ref_freq1*ref_freq1;
   const double x40 = ref_amp1*trig0;
   const double x41 = x39*x40;
   const double x42 = -what1;
   const double x43 = ref_amp1*ref_freq1*trig1;
   const double x44 = -qhat1;
   const double x45 = ref_offset1 + x40;
   const double x46 = -kd1*(-x42 - x43) - kp1*(-x44 - x45) - x41;
   const double x47 = sin_qhat2*x25;
   const double x48 = x22*x38 + x28*x46 + x47*(what1*what1);
   const double x49 = -x30 - x31 + x48;
   const double x50 = x10*(x16 + x18 - x19*q1dot*q1dot + x49);
   const double x51 = plant_l1*sin_q1;
   const double x52 = dist_on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x51));
   const double x53 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x54 = ctrl_l1*ctrl_l1;
   const double x55 = ctrl_m2*x54;
   const double x56 = ctrl_I1 + x22 + 2*x26 + x53 + x55;
   const double x57 = what1*x56;
   const double x58 = alpha1*(what2*x28 + x57 - xi1);
   const double x59 = ctrl_g*sin_qhat1;
   const double x60 = -2*what1*what2*x47 + x28*x38 + x46*x56 + x47*(what2*what2);
   const double x61 = ctrl_d1*ctrl_m1*x59 + x24*x59 + x31 - x58 + x60;
   const double x62 = x10*(-plant_d1*plant_g*plant_m1*sin_q1 + 2*q1dot*q2dot*x19 - x17*x51 - x18 - x19*q2dot*q2dot + x52 + x61);
   const double x63 = -q1 - x44;
   const double x64 = x20*x54*(ctrl_m2*ctrl_m2);
   const double x65 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x21 + ctrl_I2*x53 + ctrl_I2*x55 + x21*x53 + x64 - x64*cos_qhat2*cos_qhat2);
   const double x66 = x27*x65;
   const double x67 = x22*x58;
   const double x68 = x30*x66 + x65*x67;
   const double x69 = x28*x28;
   const double x70 = x22*x56;
   const double x71 = 1.0/(-x69 + x70);
   const double x72 = kp1*x69;
   const double x73 = -q2 - x36;
   const double x74 = x30*x56;
   const double x75 = x58*x66 + x65*x74;
   const double x76 = kd2*x69;
   const double x77 = kp2*x69;
   const double x78 = kp2*x70;
   dx[0] = q1dot;
   dx[1] = x4*x62 + x5*x50;
   dx[2] = q2dot;
   dx[3] = x5*x62 + x50*(plant_I1 + 2*x1 + x4 + x6 + x8);
   dx[4] = -2*theta1*x63 - x42;
   dx[5] = hgo_uses_tauhat*x68 - x63*theta1*theta1 + x71*(alpha2*x28*x29 + kd1*ref_amp1*ref_freq1*trig1*x22*x56 + kd1*what1*x69 - kd1*x22*x57 - kd1*x43*x69 + kp1*qhat1*x69 - kp1*qhat1*x70 + kp1*ref_amp1*trig0*x22*x56 + kp1*ref_offset1*x22*x56 + ref_amp1*trig0*x39*x69 - ref_offset1*x72 - x40*x72 - x41*x70 - x67);
   dx[6] = -2*theta2*x73 - x34;
   dx[7] = hgo_uses_tauhat*x75 + x71*(-kd2*x23*x56 + kd2*x35*x70 + qhat2*x77 - qhat2*x78 - ref_offset2*x77 + ref_offset2*x78 + what2*x76 + x28*x58 - x32*x77 + x32*x78 + x33*x69 - x33*x70 - x35*x76 - x74) - x73*theta2*theta2;
   dx[8] = x60;
   dx[9] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x47) + x48;
   if (out) {
      out[0] = x61;
      out[1] = x49;
      out[2] = x52;
      out[3] = x16;
      out[4] = x68;
      out[5] = x75;
      out[6] = x58;
      out[7] = x30;
      out[8] = x45;
      out[9] = x43;
      out[10] = x37;
      out[11] = x35;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_hgo_do_momentum_lagrangian_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   const double friction_eps = p->friction_eps;
   const double kp1 = p->kp[0], kp2 = p->kp[1];
   const double kd1 = p->kd[0], kd2 = p->kd[1];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1];
   const double theta1 = p->theta[0], theta2 = p->theta[1];
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double tau_max1 = p->tau_max[0], tau_max2 = p->tau_max[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], qhat1 = state[4];
   const double what1 = state[5], qhat2 = state[6], what2 = state[7], xi1 = state[8], xi2 = state[9];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7], sin_qhat1 = trig[8], cos_qhat1 = trig[9];
   const double sin_qhat2 = trig[10], cos_qhat2 = trig[11];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = x1 + x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*q1_del1 + k21*q2_del1;
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*q1_del2 + k22*q2_del2;
   const double x19 = plant_l2*x12;
   const double x20 = dist_on*(tau_load2 - x16*x17 - x18*x19);
   const double x21 = what1*what1;
   const double x22 = ctrl_l1*ctrl_m2;
   const double x23 = ctrl_d2*x22;
   const double x24 = sin_qhat2*x23;
   const double x25 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x26 = ctrl_d2*ctrl_d2;
   const double x27 = ctrl_m2*x26;
   const double x28 = ctrl_I2 + x27;
   const double x29 = what2*x28;
   const double x30 = cos_qhat2*x23;
   const double x31 = x28 + x30;
   const double x32 = -x31;
   const double x33 = what1*x32 + x29 - xi2;
   const double x34 = alpha2*x33;
   const double x35 = ref_amp2*trig2;
   const double x36 = x35*(ref_freq2*ref_freq2);
   const double x37 = -what2;
   const double x38 = ref_amp2*ref_freq2*trig3;
   const double x39 = -qhat2;
   const double x40 = ref_offset2 + x35;
   const double x41 = -kd2*(-x37 - x38) - kp2*(-x39 - x40) - x36;
   const double x42 = ref_freq1*ref_freq1;
   const double x43 = ref_amp1*trig0;
   const double x44 = x42*x43;
   const double x45 = -what1;
   const double x46 = ref_amp1*ref_freq1*trig1;
   const double x47 = -qhat1;
   const double x48 = ref_offset1 + x43;
   const double x49 = -kd1*(-x45 - x46) - kp1*(-x47 - x48) - x44;
   const double x50 = fmin(fmax(x21*x24 - x25 + x28*x41 + x32*x49 - x34, -tau_max2), tau_max2);
   const double x51 = x10*(-friction_b2*q2dot - x11*q1dot*q1dot + x14 + x20 + x50 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x52 = plant_l1*sin_q1;
   const double x53 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x52);
   const double x54 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x55 = ctrl_l1*ctrl_l1;
   const double x56 = ctrl_m2*x55;
   const double x57 = ctrl_I1 + x28 + 2*x30 + x54 + x56;
   const double x58 = what1*x57;
   const double x59 = alpha1*(what2*x32 + x58 - xi1);
   const double x60 = ctrl_g*sin_qhat1;
   const double x61 = ctrl_d1*ctrl_m1*x60 + x22*x60 + x25 - x59;
   const double x62 = -2*what1*what2*x24 + x24*(what2*what2) + x32*x41 + x49*x57;
   const double x63 = fmin(fmax(x61 + x62, -tau_max1), tau_max1);
   const double x64 = -x63;
   const double x65 = x10*(dist_on*x53 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x52 - x14 - x64 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   const double x66 = -q1 - x47;
   const double x67 = x26*x55*(ctrl_m2*ctrl_m2);
   const double x68 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x27 + ctrl_I2*x54 + ctrl_I2*x56 + x27*x54 + x67 - x67*cos_qhat2*cos_qhat2);
   const double x69 = x31*x68;
   const double x70 = x28*x59;
   const double x71 = x34*x69 + x68*x70;
   const double x72 = x32*x32;
   const double x73 = x28*x57;
   const double x74 = 1.0/(-x72 + x73);
   const double x75 = kp1*x72;
   const double x76 = x25 + x34 + x50;
   const double x77 = ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*x21 + x28*x41 + x32*x49 - x76;
   const double x78 = x61 + x64;
   const double x79 = x62 + x78;
   const double x80 = -q2 - x39;
   const double x81 = x34*x57;
   const double x82 = x59*x69 + x68*x81;
   const double x83 = kd2*x72;
   const double x84 = kp2*x72;
   const double x85 = kp2*x73;
   dx[0] = q1dot;
   dx[1] = x4*x65 + x5*x51;
   dx[2] = q2dot;
   dx[3] = x5*x65 + x51*(plant_I1 + 2*x1 + x4 + x6 + x8);
   dx[4] = -2*theta1*x66 - x45;
   dx[5] = hgo_uses_tauhat*x71 - x66*theta1*theta1 + x74*(alpha2*x32*x33 + kd1*ref_amp1*ref_freq1*trig1*x28*x57 + kd1*what1*x72 - kd1*x28*x58 - kd1*x46*x72 + kp1*qhat1*x72 - kp1*qhat1*x73 + kp1*ref_amp1*trig0*x28*x57 + kp1*ref_offset1*x28*x57 + ref_amp1*trig0*x42*x72 - ref_offset1*x75 - x28*x79 + x32*x77 - x43*x75 - x44*x73 - x70);
   dx[6] = -2*theta2*x80 - x37;
   dx[7] = hgo_uses_tauhat*x82 + x74*(-kd2*x29*x57 + kd2*x38*x73 + qhat2*x84 - qhat2*x85 - ref_offset2*x84 + ref_offset2*x85 + what2*x83 + x32*x59 + x32*x79 - x35*x84 + x35*x85 + x36*x72 - x36*x73 - x38*x83 - x57*x77 - x81) - x80*theta2*theta2;
   dx[8] = -x78;
   dx[9] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x24) + x76;
   if (out) {
      out[0] = x63;
      out[1] = x50;
      out[2] = dist_on*x53;
      out[3] = x20;
      out[4] = x71;
      out[5] = x82;
      out[6] = x59;
      out[7] = x34;
      out[8] = x48;
      out[9] = x46;
      out[10] = x40;
      out[11] = x38;
   }
}

/* closed loop, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_hgo_do_momentum_paper(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   const double kp1 = p->kp[0], kp2 = p->kp[1];
   const double kd1 = p->kd[0], kd2 = p->kd[1];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1];
   const double theta1 = p->theta[0], theta2 = p->theta[1];
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], qhat1 = state[4];
   const double what1 = state[5], qhat2 = state[6], what2 = state[7], xi1 = state[8], xi2 = state[9];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7], sin_qhat1 = trig[8], cos_qhat1 = trig[9];
   const double sin_qhat2 = trig[10], cos_qhat2 = trig[11];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = k11*q1_del1 + k21*q2_del1;
   const double x12 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x13 = k12*q1_del2 + k22*q2_del2;
   const double x14 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x15 = plant_l2*x14;
   const double x16 = dist_on*(tau_load2 - x11*x12 - x13*x15);
   const double x17 = plant_g*plant_m2;
   const double x18 = -plant_d2*x14*x17;
   const double x19 = sin_q2*x0;
   const double x20 = ctrl_d2*ctrl_d2;
   const double x21 = ctrl_m2*x20;
   const double x22 = ctrl_I2 + x21;
   const double x23 = what2*x22;
   const double x24 = ctrl_l1*ctrl_m2;
   const double x25 = ctrl_d2*x24;
   const double x26 = cos_qhat2*x25;
   const double x27 = x22 + x26;
   const double x28 = what1*x27 + x23 - xi2;
   const double x29 = alpha2*x28;
   const double x30 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x31 = ref_amp2*trig2;
   const double x32 = x31*(ref_freq2*ref_freq2);
   const double x33 = -what2;
   const double x34 = ref_amp2*ref_freq2*trig3;
   const double x35 = -qhat2;
   const double x36 = ref_offset2 + x31;
   const double x37 = -kd2*(-x33 - x34) - kp2*(-x35 - x36) - x32;
   const double x38 = ref_freq1*ref_freq1;
   const double x39 = ref_amp1*trig0;
   const double x40 = x38*x39;
   const double x41 = -what1;
   const double x42 = ref_amp1*ref_freq1*trig1;
   const double x43 = -qhat1;
   const double x44 = ref_offset1 + x39;
   const double x45 = -kd1*(-x41 - x42) - kp1*(-x43 - x44) - x40;
   const double x46 = sin_qhat2*x25;
   const double x47 = x22*x37 + x27*x45 + x46*(what1*what1);
   const double x48 = -x29 + x30 + x47;
   const double x49 = x10*(x16 + x18 - x19*q1dot*q1dot + x48);
   const double x50 = plant_l1*sin_q1;
   const double x51 = dist_on*(tau_load1 + x11*(cos_q1*plant_l1 + x12) + x13*(x15 + x50));
   const double x52 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x53 = ctrl_l1*ctrl_l1;
   const double x54 = ctrl_m2*x53;
   const double x55 = ctrl_I1 + x22 + 2*x26 + x52 + x54;
   const double x56 = what1*x55;
   const double x57 = alpha1*(what2*x27 + x56 - xi1);
   const double x58 = ctrl_g*sin_qhat1;
   const double x59 = -2*what1*what2*x46 + x27*x37 + x45*x55 + x46*(what2*what2);
   const double x60 = ctrl_d1*ctrl_m1*x58 + x24*x58 + x30 - x57 + x59;
   const double x61 = x10*(-plant_d1*plant_g*plant_m1*sin_q1 + 2*q1dot*q2dot*x19 - x17*x50 + x18 - x19*q2dot*q2dot + x51 + x60);
   const double x62 = -q1 - x43;
   const double x63 = x20*x53*(ctrl_m2*ctrl_m2);
   const double x64 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x21 + ctrl_I2*x52 + ctrl_I2*x54 + x21*x52 + x63 - x63*cos_qhat2*cos_qhat2);
   const double x65 = -x27*x64;
   const double x66 = x22*x57;
   const double x67 = x29*x65 + x64*x66;
   const double x68 = x27*x27;
   const double x69 = x22*x55;
   const double x70 = 1.0/(-x68 + x69);
   const double x71 = kp1*x68;
   const double x72 = -q2 - x35;
   const double x73 = x29*x55;
   const double x74 = x57*x65 + x64*x73;
   const double x75 = kd2*x68;
   const double x76 = kp2*x68;
   const double x77 = kp2*x69;
   dx[0] = q1dot;
   dx[1] = x4*x61 + x49*x5;
   dx[2] = q2dot;
   dx[3] = x49*(plant_I1 + 2*x1 + x4 + x6 + x8) + x5*x61;
   dx[4] = -2*theta1*x62 - x41;
   dx[5] = hgo_uses_tauhat*x67 - x62*theta1*theta1 + x70*(alpha2*x27*x28 + kd1*ref_amp1*ref_freq1*trig1*x22*x55 + kd1*what1*x68 - kd1*x22*x56 - kd1*x42*x68 + kp1*qhat1*x68 - kp1*qhat1*x69 + kp1*ref_amp1*trig0*x22*x55 + kp1*ref_offset1*x22*x55 + ref_amp1*trig0*x38*x68 - ref_offset1*x71 - x39*x71 - x40*x69 - x66);
   dx[6] = -2*theta2*x72 - x33;
   dx[7] = hgo_uses_tauhat*x74 + x70*(-kd2*x23*x55 + kd2*x34*x69 + qhat2*x76 - qhat2*x77 - ref_offset2*x76 + ref_offset2*x77 + what2*x75 + x27*x57 - x31*x76 + x31*x77 + x32*x68 - x32*x69 - x34*x75 - x73) - x72*theta2*theta2;
   dx[8] = x59;
   dx[9] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x46) + x47;
   if (out) {
      out[0] = x60;
      out[1] = x48;
      out[2] = x51;
      out[3] = x16;
      out[4] = x67;
      out[5] = x74;
      out[6] = x57;
      out[7] = x29;
      out[8] = x44;
      out[9] = x42;
      out[10] = x36;
      out[11] = x34;
   }
}

/* closed loop, with plant friction and actuator limit, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   in[10]: q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2
 *   dx[10]: dq1, dq1dot, dq2, dq2dot, dqhat1, dwhat1, dqhat2, dwhat2, dxi1, dxi2
 *   out[12] (optional, NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot
 */
void exo2_hgo_do_momentum_paper_x(double t, const double * state, const void * params, int dist_on, const double * trig, const double * qdel, double * dx, double * out)
{
   (void)t;
   const exo2_params *p = (const exo2_params *)params;
   const double plant_m1 = p->plant.m[0], plant_m2 = p->plant.m[1];
   const double plant_l1 = p->plant.l[0], plant_l2 = p->plant.l[1];
   const double plant_d1 = p->plant.d[0], plant_d2 = p->plant.d[1];
   const double plant_I1 = p->plant.I[0], plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double ctrl_m1 = p->ctrl.m[0], ctrl_m2 = p->ctrl.m[1];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0], ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I1 = p->ctrl.I[0], ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   const double friction_eps = p->friction_eps;
   const double kp1 = p->kp[0], kp2 = p->kp[1];
   const double kd1 = p->kd[0], kd2 = p->kd[1];
   const double alpha1 = p->alpha[0], alpha2 = p->alpha[1];
   const double theta1 = p->theta[0], theta2 = p->theta[1];
   const double ref_amp1 = p->ref_amp[0], ref_amp2 = p->ref_amp[1];
   const double ref_freq1 = p->ref_freq[0], ref_freq2 = p->ref_freq[1];
   const double ref_offset1 = p->ref_offset[0], ref_offset2 = p->ref_offset[1];
   const double tau_load1 = p->tau_load[0], tau_load2 = p->tau_load[1];
   const double friction_b1 = p->friction_b[0], friction_b2 = p->friction_b[1];
   const double friction_fc1 = p->friction_fc[0], friction_fc2 = p->friction_fc[1];
   const double tau_max1 = p->tau_max[0], tau_max2 = p->tau_max[1];
   const double k11 = p->k[0][0], k12 = p->k[0][1], k21 = p->k[1][0], k22 = p->k[1][1];
   const double q1 = state[0], q1dot = state[1], q2 = state[2], q2dot = state[3], qhat1 = state[4];
   const double what1 = state[5], qhat2 = state[6], what2 = state[7], xi1 = state[8], xi2 = state[9];
   const double trig0 = trig[0], trig1 = trig[1], trig2 = trig[2], trig3 = trig[3], sin_q1 = trig[4];
   const double cos_q1 = trig[5], sin_q2 = trig[6], cos_q2 = trig[7], sin_qhat1 = trig[8], cos_qhat1 = trig[9];
   const double sin_qhat2 = trig[10], cos_qhat2 = trig[11];
   double q1_del1, q1_del2, q2_del1, q2_del2;
   if (qdel) {
      q1_del1 = qdel[0];
      q1_del2 = qdel[1];
      q2_del1 = qdel[2];
      q2_del2 = qdel[3];
   } else {
      q1_del1 = state[0] - p->r[0][0] * state[1];
      q1_del2 = state[0] - p->r[0][1] * state[1];
      q2_del1 = state[2] - p->r[1][0] * state[3];
      q2_del2 = state[2] - p->r[1][1] * state[3];
   }
   const double x0 = plant_d2*plant_l1*plant_m2;
   const double x1 = cos_q2*x0;
   const double x2 = plant_d2*plant_d2;
   const double x3 = plant_m2*x2;
   const double x4 = plant_I2 + x3;
   const double x5 = -x1 - x4;
   const double x6 = plant_m1*(plant_d1*plant_d1);
   const double x7 = plant_l1*plant_l1;
   const double x8 = plant_m2*x7;
   const double x9 = x2*x7*(plant_m2*plant_m2);
   const double x10 = 1.0/(plant_I1*plant_I2 + plant_I1*x3 + plant_I2*x6 + plant_I2*x8 + x3*x6 + x9 - x9*cos_q2*cos_q2);
   const double x11 = sin_q2*x0;
   const double x12 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x13 = plant_g*plant_m2;
   const double x14 = plant_d2*x12*x13;
   const double x15 = 1.0/friction_eps;
   const double x16 = k11*q1_del1 + k21*q2_del1;
   const double x17 = plant_l2*(cos_q1*cos_q2 + sin_q1*sin_q2);
   const double x18 = k12*q1_del2 + k22*q2_del2;
   const double x19 = plant_l2*x12;
   const double x20 = tau_load2 - x16*x17 - x18*x19;
   const double x21 = ctrl_l1*ctrl_m2;
   const double x22 = ctrl_d2*x21;
   const double x23 = sin_qhat2*x22;
   const double x24 = ctrl_d2*ctrl_g*ctrl_m2*(-cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1);
   const double x25 = ctrl_d2*ctrl_d2;
   const double x26 = ctrl_m2*x25;
   const double x27 = ctrl_I2 + x26;
   const double x28 = what2*x27;
   const double x29 = cos_qhat2*x22;
   const double x30 = x27 + x29;
   const double x31 = what1*x30 + x28 - xi2;
   const double x32 = alpha2*x31;
   const double x33 = ref_amp2*trig2;
   const double x34 = x33*(ref_freq2*ref_freq2);
   const double x35 = -what2;
   const double x36 = ref_amp2*ref_freq2*trig3;
   const double x37 = -qhat2;
   const double x38 = ref_offset2 + x33;
   const double x39 = -kd2*(-x35 - x36) - kp2*(-x37 - x38) - x34;
   const double x40 = ref_freq1*ref_freq1;
   const double x41 = ref_amp1*trig0;
   const double x42 = x40*x41;
   const double x43 = -what1;
   const double x44 = ref_amp1*ref_freq1*trig1;
   const double x45 = -qhat1;
   const double x46 = ref_offset1 + x41;
   const double x47 = -kd1*(-x43 - x44) - kp1*(-x45 - x46) - x42;
   const double x48 = x23*(what1*what1) + x24 + x27*x39 + x30*x47 - x32;
   const double x49 = fmin(fmax(x48, -tau_max2), tau_max2);
   const double x50 = -x49;
   const double x51 = x10*(dist_on*x20 - friction_b2*q2dot - x11*q1dot*q1dot - x14 - x50 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   )));
   const double x52 = plant_l1*sin_q1;
   const double x53 = tau_load1 + x16*(cos_q1*plant_l1 + x17) + x18*(x19 + x52);
   const double x54 = ctrl_m1*(ctrl_d1*ctrl_d1);
   const double x55 = ctrl_l1*ctrl_l1;
   const double x56 = ctrl_m2*x55;
   const double x57 = ctrl_I1 + x27 + 2*x29 + x54 + x56;
   const double x58 = what1*x57;
   const double x59 = alpha1*(what2*x30 + x58 - xi1);
   const double x60 = ctrl_g*sin_qhat1;
   const double x61 = ctrl_d1*ctrl_m1*x60 + x21*x60 + x24 - x59;
   const double x62 = -2*what1*what2*x23 + x23*(what2*what2) + x30*x39 + x47*x57;
   const double x63 = fmin(fmax(x61 + x62, -tau_max1), tau_max1);
   const double x64 = -x63;
   const double x65 = x10*(dist_on*x53 - friction_b1*q1dot - plant_d1*plant_g*plant_m1*sin_q1 + 2*plant_d2*plant_l1*plant_m2*q1dot*q2dot*sin_q2 - x11*q2dot*q2dot - x13*x52 - x14 - x64 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   )));
   const double x66 = -q1 - x45;
   const double x67 = x25*x55*(ctrl_m2*ctrl_m2);
   const double x68 = 1.0/(ctrl_I1*ctrl_I2 + ctrl_I1*x26 + ctrl_I2*x54 + ctrl_I2*x56 + x26*x54 + x67 - x67*cos_qhat2*cos_qhat2);
   const double x69 = -x30*x68;
   const double x70 = x27*x59;
   const double x71 = x32*x69 + x68*x70;
   const double x72 = x30*x30;
   const double x73 = x27*x57;
   const double x74 = 1.0/(-x72 + x73);
   const double x75 = kp1*x72;
   const double x76 = x48 + x50;
   const double x77 = x61 + x64;
   const double x78 = x62 + x77;
   const double x79 = -q2 - x37;
   const double x80 = x32*x57;
   const double x81 = x59*x69 + x68*x80;
   const double x82 = kd2*x72;
   const double x83 = kp2*x72;
   const double x84 = kp2*x73;
   dx[0] = q1dot;
   dx[1] = x4*x65 + x5*x51;
   dx[2] = q2dot;
   dx[3] = x5*x65 + x51*(plant_I1 + 2*x1 + x4 + x6 + x8);
   dx[4] = -2*theta1*x66 - x43;
   dx[5] = hgo_uses_tauhat*x71 - x66*theta1*theta1 + x74*(alpha2*x30*x31 + kd1*ref_amp1*ref_freq1*trig1*x27*x57 + kd1*what1*x72 - kd1*x27*x58 - kd1*x44*x72 + kp1*qhat1*x72 - kp1*qhat1*x73 + kp1*ref_amp1*trig0*x27*x57 + kp1*ref_offset1*x27*x57 + ref_amp1*trig0*x40*x72 - ref_offset1*x75 - x27*x78 + x30*x76 - x41*x75 - x42*x73 - x70);
   dx[6] = -2*theta2*x79 - x35;
   dx[7] = hgo_uses_tauhat*x81 + x74*(-kd2*x28*x57 + kd2*x36*x73 + qhat2*x83 - qhat2*x84 - ref_offset2*x83 + ref_offset2*x84 + what2*x82 + x30*x59 + x30*x78 - x33*x83 + x33*x84 + x34*x72 - x34*x73 - x36*x82 - x57*x76 - x80) - x79*theta2*theta2;
   dx[8] = -x77;
   dx[9] = what1*(ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what2 - what1*x23) - x24 + x32 + x49;
   if (out) {
      out[0] = x63;
      out[1] = x49;
      out[2] = dist_on*x53;
      out[3] = dist_on*x20;
      out[4] = x71;
      out[5] = x81;
      out[6] = x59;
      out[7] = x32;
      out[8] = x46;
      out[9] = x44;
      out[10] = x38;
      out[11] = x36;
   }
}
