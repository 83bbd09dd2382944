/* Model, interaction, observer and controller kernels.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of ../shared/DESIGN.md. Do not edit by hand:
 * change derive/ and run `make derive`.
 */
#include <math.h>

#include "exo_model.h"

/* inertia matrix M(q), row-major (eq. 1)
 *   in[2]: q1, q2
 *   out[4]: M11, M12, M21, M22
 */
void exo_lagrangian_M(const double * in, const exo_params * p, double * out)
{
   const double plant_m1 = p->plant.m[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_I1 = p->plant.I[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_d2 = p->plant.d[1];
   const double plant_I2 = p->plant.I[1];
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

/* Coriolis vector c(q, qdot) = C qdot (eq. 1)
 *   in[4]: q1, q2, qdot1, qdot2
 *   out[2]: c1, c2
 */
void exo_lagrangian_c(const double * in, const exo_params * p, double * out)
{
   const double plant_l1 = p->plant.l[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_d2 = p->plant.d[1];
   const double q2 = in[1];
   const double qdot1 = in[2];
   const double qdot2 = in[3];
   const double sin_q2 = sin(q2);
   const double x0 = plant_d2*plant_l1*plant_m2*sin_q2;
   out[0] = plant_d2*plant_l1*plant_m2*sin_q2*(qdot2*qdot2) - 2*qdot1*qdot2*x0;
   out[1] = x0*(qdot1*qdot1);
}

/* gravity vector G(q) (eq. 1)
 *   in[2]: q1, q2
 *   out[2]: G1, G2
 */
void exo_lagrangian_G(const double * in, const exo_params * p, double * out)
{
   const double plant_m1 = p->plant.m[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_d2 = p->plant.d[1];
   const double plant_g = p->plant.g;
   const double q1 = in[0];
   const double q2 = in[1];
   const double sin_q1 = sin(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double x0 = plant_g*sin_q1;
   const double x1 = plant_d2*plant_g*plant_m2*sin_q1_m_q2;
   out[0] = plant_d1*plant_m1*x0 + plant_l1*plant_m2*x0 + x1;
   out[1] = -x1;
}

/* det M(q) (eq. 4)
 *   in[2]: q1, q2
 *   out[1]: det
 */
void exo_lagrangian_det(const double * in, const exo_params * p, double * out)
{
   const double plant_m1 = p->plant.m[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_I1 = p->plant.I[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_d2 = p->plant.d[1];
   const double plant_I2 = p->plant.I[1];
   const double q2 = in[1];
   const double cos_q2 = cos(q2);
   const double x0 = plant_d2*plant_d2;
   const double x1 = plant_m2*x0;
   const double x2 = plant_m1*(plant_d1*plant_d1);
   const double x3 = plant_l1*plant_l1;
   const double x4 = x0*x3*(plant_m2*plant_m2);
   out[0] = plant_I1*plant_I2 + plant_I1*x1 + plant_I2*plant_m2*x3 + plant_I2*x2 + x1*x2 + x4 - x4*cos_q2*cos_q2;
}

/* M(q)^-1, row-major (eq. 4)
 *   in[2]: q1, q2
 *   out[4]: Minv11, Minv12, Minv21, Minv22
 */
void exo_lagrangian_Minv(const double * in, const exo_params * p, double * out)
{
   const double plant_m1 = p->plant.m[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_I1 = p->plant.I[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_d2 = p->plant.d[1];
   const double plant_I2 = p->plant.I[1];
   const double q2 = in[1];
   const double cos_q2 = cos(q2);
   const double x0 = plant_d2*plant_d2;
   const double x1 = plant_m2*x0;
   const double x2 = plant_I2 + x1;
   const double x3 = plant_m1*(plant_d1*plant_d1);
   const double x4 = plant_l1*plant_l1;
   const double x5 = plant_m2*x4;
   const double x6 = x0*x4*(plant_m2*plant_m2);
   const double x7 = 1.0/(plant_I1*plant_I2 + plant_I1*x1 + plant_I2*x3 + plant_I2*x5 + x1*x3 + x6 - x6*cos_q2*cos_q2);
   const double x8 = cos_q2*plant_d2*plant_l1*plant_m2;
   const double x9 = x7*(x2 + x8);
   out[0] = x2*x7;
   out[1] = x9;
   out[2] = x9;
   out[3] = x7*(plant_I1 + x2 + x3 + x5 + 2*x8);
}

/* f = -Minv (c + G): f2, f4 (eq. 3-4)
 *   in[4]: q1, qdot1, q2, qdot2
 *   out[2]: f2, f4
 */
void exo_lagrangian_f(const double * in, const exo_params * p, double * out)
{
   const double plant_m1 = p->plant.m[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_I1 = p->plant.I[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_d2 = p->plant.d[1];
   const double plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double q1 = in[0];
   const double qdot1 = in[1];
   const double q2 = in[2];
   const double qdot2 = in[3];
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
   const double x13 = x11*(plant_d2*plant_l1*plant_m2*sin_q2*(qdot1*qdot1) - x12);
   const double x14 = plant_g*sin_q1;
   const double x15 = sin_q2*x1;
   const double x16 = x11*(plant_d1*plant_m1*x14 - 2*qdot1*qdot2*x15 + x0*x14 + x12 + x15*(qdot2*qdot2));
   out[0] = -x13*x6 - x16*x5;
   out[1] = -x13*(plant_I1 + 2*x2 + x5 + x7 + x9) - x16*x6;
}

/* g = Minv: g21, g22, g41, g42 (eq. 3-4)
 *   in[2]: q1, q2
 *   out[4]: g21, g22, g41, g42
 */
void exo_lagrangian_g(const double * in, const exo_params * p, double * out)
{
   const double plant_m1 = p->plant.m[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_I1 = p->plant.I[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_d2 = p->plant.d[1];
   const double plant_I2 = p->plant.I[1];
   const double q2 = in[1];
   const double cos_q2 = cos(q2);
   const double x0 = plant_d2*plant_d2;
   const double x1 = plant_m2*x0;
   const double x2 = plant_I2 + x1;
   const double x3 = plant_m1*(plant_d1*plant_d1);
   const double x4 = plant_l1*plant_l1;
   const double x5 = plant_m2*x4;
   const double x6 = x0*x4*(plant_m2*plant_m2);
   const double x7 = 1.0/(plant_I1*plant_I2 + plant_I1*x1 + plant_I2*x3 + plant_I2*x5 + x1*x3 + x6 - x6*cos_q2*cos_q2);
   const double x8 = cos_q2*plant_d2*plant_l1*plant_m2;
   const double x9 = x7*(x2 + x8);
   out[0] = x2*x7;
   out[1] = x9;
   out[2] = x9;
   out[3] = x7*(plant_I1 + x2 + x3 + x5 + 2*x8);
}

/* Phi(x, u) = Minv (u - c - G), controller's model (eq. 10)
 *   in[6]: q1, qdot1, q2, qdot2, u1, u2
 *   out[2]: Phi1, Phi2
 */
void exo_lagrangian_Phi(const double * in, const exo_params * p, double * out)
{
   const double ctrl_m1 = p->ctrl.m[0];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double q1 = in[0];
   const double qdot1 = in[1];
   const double q2 = in[2];
   const double qdot2 = in[3];
   const double u1 = in[4];
   const double u2 = in[5];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x0 = ctrl_l1*ctrl_m2;
   const double x1 = ctrl_d2*x0;
   const double x2 = cos_q2*x1;
   const double x3 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x4 = -x2 - x3;
   const double x5 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x2 + x3;
   const double x6 = 1.0/(x3*x5 - (x4*x4));
   const double x7 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
   const double x8 = sin_q2*x1;
   const double x9 = u2 + x7 - x8*qdot1*qdot1;
   const double x10 = ctrl_g*sin_q1;
   const double x11 = -ctrl_d1*ctrl_m1*x10 + 2*ctrl_d2*ctrl_l1*ctrl_m2*qdot1*qdot2*sin_q2 + u1 - x0*x10 - x7 - x8*qdot2*qdot2;
   out[0] = x6*(x11*x3 - x4*x9);
   out[1] = x6*(-x11*x4 + x5*x9);
}

/* disturbance observer zdot (eq. 12, DESIGN.md section 4), w = qdot input
 *   in[8]: z1, z2, q1, qdot1, q2, qdot2, u1, u2
 *   out[2]: z1dot, z2dot
 */
void exo_lagrangian_do_rhs(const double * in, const exo_params * p, double * out)
{
   const double ctrl_m1 = p->ctrl.m[0];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double alpha1 = p->alpha[0];
   const double alpha2 = p->alpha[1];
   const double z1 = in[0];
   const double z2 = in[1];
   const double q1 = in[2];
   const double qdot1 = in[3];
   const double q2 = in[4];
   const double qdot2 = in[5];
   const double u1 = in[6];
   const double u2 = in[7];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x0 = ctrl_l1*ctrl_m2;
   const double x1 = ctrl_d2*x0;
   const double x2 = cos_q2*x1;
   const double x3 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x4 = -x2 - x3;
   const double x5 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x2 + x3;
   const double x6 = 1.0/(x3*x5 - (x4*x4));
   const double x7 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
   const double x8 = sin_q2*x1;
   const double x9 = u2 + x7 - x8*qdot1*qdot1;
   const double x10 = ctrl_g*sin_q1;
   const double x11 = -ctrl_d1*ctrl_m1*x10 + 2*ctrl_d2*ctrl_l1*ctrl_m2*qdot1*qdot2*sin_q2 + u1 - x0*x10 - x7 - x8*qdot2*qdot2;
   out[0] = -alpha1*x6*(x11*x3 - x4*x9) - alpha1*(alpha1*qdot1 + z1);
   out[1] = -alpha2*x6*(-x11*x4 + x5*x9) - alpha2*(alpha2*qdot2 + z2);
}

/* high-gain observer xhat_dot (eq. 27, DESIGN.md section 6), qm measured
 *   in[10]: qhat1, what1, qhat2, what2, qm1, qm2, u1, u2, tauhat1, tauhat2
 *   out[4]: qhat1dot, what1dot, qhat2dot, what2dot
 */
void exo_lagrangian_hgo_rhs(const double * in, const exo_params * p, double * out)
{
   const double ctrl_m1 = p->ctrl.m[0];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   const double theta1 = p->theta[0];
   const double theta2 = p->theta[1];
   const double qhat1 = in[0];
   const double what1 = in[1];
   const double qhat2 = in[2];
   const double what2 = in[3];
   const double qm1 = in[4];
   const double qm2 = in[5];
   const double u1 = in[6];
   const double u2 = in[7];
   const double tauhat1 = in[8];
   const double tauhat2 = in[9];
   const double sin_qhat1 = sin(qhat1);
   const double cos_qhat1 = cos(qhat1);
   const double sin_qhat2 = sin(qhat2);
   const double cos_qhat2 = cos(qhat2);
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double x0 = qhat1 - qm1;
   const double x1 = ctrl_l1*ctrl_m2;
   const double x2 = ctrl_d2*x1;
   const double x3 = cos_qhat2*x2;
   const double x4 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x5 = -x3 - x4;
   const double x6 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x3 + x4;
   const double x7 = 1.0/(x4*x6 - (x5*x5));
   const double x8 = ctrl_d2*ctrl_g*ctrl_m2*sin_qhat1_m_qhat2;
   const double x9 = sin_qhat2*x2;
   const double x10 = u2 + x8 - x9*what1*what1;
   const double x11 = ctrl_g*sin_qhat1;
   const double x12 = -ctrl_d1*ctrl_m1*x11 + 2*ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what1*what2 + u1 - x1*x11 - x8 - x9*what2*what2;
   const double x13 = qhat2 - qm2;
   out[0] = -2*theta1*x0 + what1;
   out[1] = hgo_uses_tauhat*tauhat1 - x0*theta1*theta1 + x7*(-x10*x5 + x12*x4);
   out[2] = -2*theta2*x13 + what2;
   out[3] = hgo_uses_tauhat*tauhat2 - x13*theta2*theta2 + x7*(x10*x6 - x12*x5);
}

/* flatness torque tau = M v + c + G, controller's model (eq. 18-19, 28-29)
 *   in[7]: t, q1, qdot1, q2, qdot2, tauhat1, tauhat2
 *   out[2]: tau1, tau2
 */
void exo_lagrangian_flatness(const double * in, const exo_params * p, double * out)
{
   const double ctrl_m1 = p->ctrl.m[0];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double kp1 = p->kp[0];
   const double kd1 = p->kd[0];
   const double ref_amp1 = p->ref_amp[0];
   const double ref_freq1 = p->ref_freq[0];
   const double ref_offset1 = p->ref_offset[0];
   const double kp2 = p->kp[1];
   const double kd2 = p->kd[1];
   const double ref_amp2 = p->ref_amp[1];
   const double ref_freq2 = p->ref_freq[1];
   const double ref_offset2 = p->ref_offset[1];
   const double t = in[0];
   const double q1 = in[1];
   const double qdot1 = in[2];
   const double q2 = in[3];
   const double qdot2 = in[4];
   const double tauhat1 = in[5];
   const double tauhat2 = in[6];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_ref_freq1t = sin(ref_freq1*t);
   const double cos_ref_freq1t = cos(ref_freq1*t);
   const double sin_ref_freq2t = sin(ref_freq2*t);
   const double cos_ref_freq2t = cos(ref_freq2*t);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x0 = ctrl_g*sin_q1;
   const double x1 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
   const double x2 = ctrl_l1*ctrl_m2;
   const double x3 = ctrl_d2*x2;
   const double x4 = sin_q2*x3;
   const double x5 = cos_q2*x3;
   const double x6 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x7 = -x5 - x6;
   const double x8 = ref_amp2*sin_ref_freq2t;
   const double x9 = -kd2*(-cos_ref_freq2t*ref_amp2*ref_freq2 + qdot2) - kp2*(q2 - ref_offset2 - x8) - tauhat2 - x8*ref_freq2*ref_freq2;
   const double x10 = ref_amp1*sin_ref_freq1t;
   const double x11 = -kd1*(-cos_ref_freq1t*ref_amp1*ref_freq1 + qdot1) - kp1*(q1 - ref_offset1 - x10) - tauhat1 - x10*ref_freq1*ref_freq1;
   out[0] = ctrl_d1*ctrl_m1*x0 - 2*qdot1*qdot2*x4 + x0*x2 + x1 + x11*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x5 + x6) + x4*(qdot2*qdot2) + x7*x9;
   out[1] = -x1 + x11*x7 + x4*(qdot1*qdot1) + x6*x9;
}

/* interaction point (x, y) relative to the hip's x (eq. 5, erratum 3)
 *   in[2]: q1, q2
 *   out[2]: x, y
 */
void exo_foot(const double * in, const exo_params * p, double * out)
{
   const double plant_l1 = p->plant.l[0];
   const double plant_l2 = p->plant.l[1];
   const double q1 = in[0];
   const double q2 = in[1];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double cos_q1_m_q2 = cos(q1 - q2);
   out[0] = plant_l1*sin_q1 + plant_l2*sin_q1_m_q2;
   out[1] = -cos_q1*plant_l1 - cos_q1_m_q2*plant_l2 + plant_l1 + plant_l2;
}

/* J = d(x, y)/dq, row-major (eq. 6, erratum 4)
 *   in[2]: q1, q2
 *   out[4]: J11, J12, J21, J22
 */
void exo_J(const double * in, const exo_params * p, double * out)
{
   const double plant_l1 = p->plant.l[0];
   const double plant_l2 = p->plant.l[1];
   const double q1 = in[0];
   const double q2 = in[1];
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

/* tau_d = on (J^T F + tau_load), Taylor delay (eq. 7-9)
 *   in[5]: q1, qdot1, q2, qdot2, dist_on
 *   out[2]: tau_d1, tau_d2
 */
void exo_tau_d_taylor(const double * in, const exo_params * p, double * out)
{
   const double plant_l1 = p->plant.l[0];
   const double plant_l2 = p->plant.l[1];
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0];
   const double r11 = p->r[0][0];
   const double k12 = p->k[0][1];
   const double r12 = p->r[0][1];
   const double tau_load2 = p->tau_load[1];
   const double k21 = p->k[1][0];
   const double r21 = p->r[1][0];
   const double k22 = p->k[1][1];
   const double r22 = p->r[1][1];
   const double q1 = in[0];
   const double qdot1 = in[1];
   const double q2 = in[2];
   const double qdot2 = in[3];
   const double dist_on = in[4];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double cos_q1_m_q2 = cos(q1 - q2);
   const double x0 = cos_q1_m_q2*plant_l2;
   const double x1 = k11*(q1 - qdot1*r11) + k21*(q2 - qdot2*r21);
   const double x2 = plant_l2*sin_q1_m_q2;
   const double x3 = k12*(q1 - qdot1*r12) + k22*(q2 - qdot2*r22);
   out[0] = dist_on*(tau_load1 + x1*(cos_q1*plant_l1 + x0) + x3*(plant_l1*sin_q1 + x2));
   out[1] = dist_on*(tau_load2 - x0*x1 - x2*x3);
}

/* tau_d = on (J^T F + tau_load), F from q_i(t - r_ij) inputs (eq. 5-6)
 *   in[7]: q1, q2, q1_del1, q1_del2, q2_del1, q2_del2, dist_on
 *   out[2]: tau_d1, tau_d2
 */
void exo_tau_d_delayed(const double * in, const exo_params * p, double * out)
{
   const double plant_l1 = p->plant.l[0];
   const double plant_l2 = p->plant.l[1];
   const double tau_load1 = p->tau_load[0];
   const double k11 = p->k[0][0];
   const double k12 = p->k[0][1];
   const double tau_load2 = p->tau_load[1];
   const double k21 = p->k[1][0];
   const double k22 = p->k[1][1];
   const double q1 = in[0];
   const double q2 = in[1];
   const double q1_del1 = in[2];
   const double q1_del2 = in[3];
   const double q2_del1 = in[4];
   const double q2_del2 = in[5];
   const double dist_on = in[6];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double cos_q1_m_q2 = cos(q1 - q2);
   const double x0 = cos_q1_m_q2*plant_l2;
   const double x1 = k11*q1_del1 + k21*q2_del1;
   const double x2 = k12*q1_del2 + k22*q2_del2;
   const double x3 = plant_l2*sin_q1_m_q2;
   out[0] = dist_on*(tau_load1 + x1*(cos_q1*plant_l1 + x0) + x2*(plant_l1*sin_q1 + x3));
   out[1] = dist_on*(tau_load2 - x0*x1 - x2*x3);
}

/* q_d, qdot_d per joint (interleaved), then qddot_d (section 6.1)
 *   in[1]: t
 *   out[6]: q1d, q1d_dot, q2d, q2d_dot, q1d_ddot, q2d_ddot
 */
void exo_reference(const double * in, const exo_params * p, double * out)
{
   const double ref_amp1 = p->ref_amp[0];
   const double ref_freq1 = p->ref_freq[0];
   const double ref_offset1 = p->ref_offset[0];
   const double ref_amp2 = p->ref_amp[1];
   const double ref_freq2 = p->ref_freq[1];
   const double ref_offset2 = p->ref_offset[1];
   const double t = in[0];
   const double sin_ref_freq1t = sin(ref_freq1*t);
   const double cos_ref_freq1t = cos(ref_freq1*t);
   const double sin_ref_freq2t = sin(ref_freq2*t);
   const double cos_ref_freq2t = cos(ref_freq2*t);
   const double x0 = ref_amp1*sin_ref_freq1t;
   const double x1 = ref_amp2*sin_ref_freq2t;
   out[0] = ref_offset1 + x0;
   out[1] = cos_ref_freq1t*ref_amp1*ref_freq1;
   out[2] = ref_offset2 + x1;
   out[3] = cos_ref_freq2t*ref_amp2*ref_freq2;
   out[4] = -x0*ref_freq1*ref_freq1;
   out[5] = -x1*ref_freq2*ref_freq2;
}

/* inertia matrix M(q), row-major (eq. 1)
 *   in[2]: q1, q2
 *   out[4]: M11, M12, M21, M22
 */
void exo_paper_M(const double * in, const exo_params * p, double * out)
{
   const double plant_m1 = p->plant.m[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_I1 = p->plant.I[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_d2 = p->plant.d[1];
   const double plant_I2 = p->plant.I[1];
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

/* Coriolis vector c(q, qdot) = C qdot (eq. 1)
 *   in[4]: q1, q2, qdot1, qdot2
 *   out[2]: c1, c2
 */
void exo_paper_c(const double * in, const exo_params * p, double * out)
{
   const double plant_l1 = p->plant.l[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_d2 = p->plant.d[1];
   const double q2 = in[1];
   const double qdot1 = in[2];
   const double qdot2 = in[3];
   const double sin_q2 = sin(q2);
   const double x0 = plant_d2*plant_l1*plant_m2*sin_q2;
   out[0] = plant_d2*plant_l1*plant_m2*sin_q2*(qdot2*qdot2) - 2*qdot1*qdot2*x0;
   out[1] = x0*(qdot1*qdot1);
}

/* gravity vector G(q) (eq. 1)
 *   in[2]: q1, q2
 *   out[2]: G1, G2
 */
void exo_paper_G(const double * in, const exo_params * p, double * out)
{
   const double plant_m1 = p->plant.m[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_d2 = p->plant.d[1];
   const double plant_g = p->plant.g;
   const double q1 = in[0];
   const double q2 = in[1];
   const double sin_q1 = sin(q1);
   const double sin_q1_m_q2 = sin(q1 - q2);
   const double x0 = plant_g*sin_q1;
   const double x1 = plant_d2*plant_g*plant_m2*sin_q1_m_q2;
   out[0] = plant_d1*plant_m1*x0 + plant_l1*plant_m2*x0 + x1;
   out[1] = x1;
}

/* det M(q) (eq. 4)
 *   in[2]: q1, q2
 *   out[1]: det
 */
void exo_paper_det(const double * in, const exo_params * p, double * out)
{
   const double plant_m1 = p->plant.m[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_I1 = p->plant.I[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_d2 = p->plant.d[1];
   const double plant_I2 = p->plant.I[1];
   const double q2 = in[1];
   const double cos_q2 = cos(q2);
   const double x0 = plant_d2*plant_d2;
   const double x1 = plant_m2*x0;
   const double x2 = plant_m1*(plant_d1*plant_d1);
   const double x3 = plant_l1*plant_l1;
   const double x4 = x0*x3*(plant_m2*plant_m2);
   out[0] = plant_I1*plant_I2 + plant_I1*x1 + plant_I2*plant_m2*x3 + plant_I2*x2 + x1*x2 + x4 - x4*cos_q2*cos_q2;
}

/* M(q)^-1, row-major (eq. 4)
 *   in[2]: q1, q2
 *   out[4]: Minv11, Minv12, Minv21, Minv22
 */
void exo_paper_Minv(const double * in, const exo_params * p, double * out)
{
   const double plant_m1 = p->plant.m[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_I1 = p->plant.I[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_d2 = p->plant.d[1];
   const double plant_I2 = p->plant.I[1];
   const double q2 = in[1];
   const double cos_q2 = cos(q2);
   const double x0 = plant_d2*plant_d2;
   const double x1 = plant_m2*x0;
   const double x2 = plant_I2 + x1;
   const double x3 = plant_m1*(plant_d1*plant_d1);
   const double x4 = plant_l1*plant_l1;
   const double x5 = plant_m2*x4;
   const double x6 = x0*x4*(plant_m2*plant_m2);
   const double x7 = 1.0/(plant_I1*plant_I2 + plant_I1*x1 + plant_I2*x3 + plant_I2*x5 + x1*x3 + x6 - x6*cos_q2*cos_q2);
   const double x8 = cos_q2*plant_d2*plant_l1*plant_m2;
   const double x9 = x7*(-x2 - x8);
   out[0] = x2*x7;
   out[1] = x9;
   out[2] = x9;
   out[3] = x7*(plant_I1 + x2 + x3 + x5 + 2*x8);
}

/* f = -Minv (c + G): f2, f4 (eq. 3-4)
 *   in[4]: q1, qdot1, q2, qdot2
 *   out[2]: f2, f4
 */
void exo_paper_f(const double * in, const exo_params * p, double * out)
{
   const double plant_m1 = p->plant.m[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_I1 = p->plant.I[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_d2 = p->plant.d[1];
   const double plant_I2 = p->plant.I[1];
   const double plant_g = p->plant.g;
   const double q1 = in[0];
   const double qdot1 = in[1];
   const double q2 = in[2];
   const double qdot2 = in[3];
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
   const double x14 = x11*(x12 + x13*(qdot1*qdot1));
   const double x15 = plant_g*sin_q1;
   const double x16 = x11*(plant_d1*plant_m1*x15 - 2*qdot1*qdot2*x13 + x0*x15 + x12 + x13*(qdot2*qdot2));
   out[0] = -x14*x6 - x16*x5;
   out[1] = -x14*(plant_I1 + 2*x2 + x5 + x7 + x9) - x16*x6;
}

/* g = Minv: g21, g22, g41, g42 (eq. 3-4)
 *   in[2]: q1, q2
 *   out[4]: g21, g22, g41, g42
 */
void exo_paper_g(const double * in, const exo_params * p, double * out)
{
   const double plant_m1 = p->plant.m[0];
   const double plant_l1 = p->plant.l[0];
   const double plant_d1 = p->plant.d[0];
   const double plant_I1 = p->plant.I[0];
   const double plant_m2 = p->plant.m[1];
   const double plant_d2 = p->plant.d[1];
   const double plant_I2 = p->plant.I[1];
   const double q2 = in[1];
   const double cos_q2 = cos(q2);
   const double x0 = plant_d2*plant_d2;
   const double x1 = plant_m2*x0;
   const double x2 = plant_I2 + x1;
   const double x3 = plant_m1*(plant_d1*plant_d1);
   const double x4 = plant_l1*plant_l1;
   const double x5 = plant_m2*x4;
   const double x6 = x0*x4*(plant_m2*plant_m2);
   const double x7 = 1.0/(plant_I1*plant_I2 + plant_I1*x1 + plant_I2*x3 + plant_I2*x5 + x1*x3 + x6 - x6*cos_q2*cos_q2);
   const double x8 = cos_q2*plant_d2*plant_l1*plant_m2;
   const double x9 = x7*(-x2 - x8);
   out[0] = x2*x7;
   out[1] = x9;
   out[2] = x9;
   out[3] = x7*(plant_I1 + x2 + x3 + x5 + 2*x8);
}

/* Phi(x, u) = Minv (u - c - G), controller's model (eq. 10)
 *   in[6]: q1, qdot1, q2, qdot2, u1, u2
 *   out[2]: Phi1, Phi2
 */
void exo_paper_Phi(const double * in, const exo_params * p, double * out)
{
   const double ctrl_m1 = p->ctrl.m[0];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double q1 = in[0];
   const double qdot1 = in[1];
   const double q2 = in[2];
   const double qdot2 = in[3];
   const double u1 = in[4];
   const double u2 = in[5];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x0 = ctrl_l1*ctrl_m2;
   const double x1 = ctrl_d2*x0;
   const double x2 = cos_q2*x1;
   const double x3 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x4 = x2 + x3;
   const double x5 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x2 + x3;
   const double x6 = 1.0/(x3*x5 - (x4*x4));
   const double x7 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
   const double x8 = sin_q2*x1;
   const double x9 = u2 - x7 - x8*qdot1*qdot1;
   const double x10 = ctrl_g*sin_q1;
   const double x11 = -ctrl_d1*ctrl_m1*x10 + 2*ctrl_d2*ctrl_l1*ctrl_m2*qdot1*qdot2*sin_q2 + u1 - x0*x10 - x7 - x8*qdot2*qdot2;
   out[0] = x6*(x11*x3 - x4*x9);
   out[1] = x6*(-x11*x4 + x5*x9);
}

/* disturbance observer zdot (eq. 12, DESIGN.md section 4), w = qdot input
 *   in[8]: z1, z2, q1, qdot1, q2, qdot2, u1, u2
 *   out[2]: z1dot, z2dot
 */
void exo_paper_do_rhs(const double * in, const exo_params * p, double * out)
{
   const double ctrl_m1 = p->ctrl.m[0];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double alpha1 = p->alpha[0];
   const double alpha2 = p->alpha[1];
   const double z1 = in[0];
   const double z2 = in[1];
   const double q1 = in[2];
   const double qdot1 = in[3];
   const double q2 = in[4];
   const double qdot2 = in[5];
   const double u1 = in[6];
   const double u2 = in[7];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x0 = ctrl_l1*ctrl_m2;
   const double x1 = ctrl_d2*x0;
   const double x2 = cos_q2*x1;
   const double x3 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x4 = x2 + x3;
   const double x5 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x2 + x3;
   const double x6 = 1.0/(x3*x5 - (x4*x4));
   const double x7 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
   const double x8 = sin_q2*x1;
   const double x9 = u2 - x7 - x8*qdot1*qdot1;
   const double x10 = ctrl_g*sin_q1;
   const double x11 = -ctrl_d1*ctrl_m1*x10 + 2*ctrl_d2*ctrl_l1*ctrl_m2*qdot1*qdot2*sin_q2 + u1 - x0*x10 - x7 - x8*qdot2*qdot2;
   out[0] = -alpha1*x6*(x11*x3 - x4*x9) - alpha1*(alpha1*qdot1 + z1);
   out[1] = -alpha2*x6*(-x11*x4 + x5*x9) - alpha2*(alpha2*qdot2 + z2);
}

/* high-gain observer xhat_dot (eq. 27, DESIGN.md section 6), qm measured
 *   in[10]: qhat1, what1, qhat2, what2, qm1, qm2, u1, u2, tauhat1, tauhat2
 *   out[4]: qhat1dot, what1dot, qhat2dot, what2dot
 */
void exo_paper_hgo_rhs(const double * in, const exo_params * p, double * out)
{
   const double ctrl_m1 = p->ctrl.m[0];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double hgo_uses_tauhat = p->hgo_uses_tauhat;
   const double theta1 = p->theta[0];
   const double theta2 = p->theta[1];
   const double qhat1 = in[0];
   const double what1 = in[1];
   const double qhat2 = in[2];
   const double what2 = in[3];
   const double qm1 = in[4];
   const double qm2 = in[5];
   const double u1 = in[6];
   const double u2 = in[7];
   const double tauhat1 = in[8];
   const double tauhat2 = in[9];
   const double sin_qhat1 = sin(qhat1);
   const double cos_qhat1 = cos(qhat1);
   const double sin_qhat2 = sin(qhat2);
   const double cos_qhat2 = cos(qhat2);
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double x0 = qhat1 - qm1;
   const double x1 = ctrl_l1*ctrl_m2;
   const double x2 = ctrl_d2*x1;
   const double x3 = cos_qhat2*x2;
   const double x4 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x5 = x3 + x4;
   const double x6 = ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x3 + x4;
   const double x7 = 1.0/(x4*x6 - (x5*x5));
   const double x8 = ctrl_d2*ctrl_g*ctrl_m2*sin_qhat1_m_qhat2;
   const double x9 = sin_qhat2*x2;
   const double x10 = u2 - x8 - x9*what1*what1;
   const double x11 = ctrl_g*sin_qhat1;
   const double x12 = -ctrl_d1*ctrl_m1*x11 + 2*ctrl_d2*ctrl_l1*ctrl_m2*sin_qhat2*what1*what2 + u1 - x1*x11 - x8 - x9*what2*what2;
   const double x13 = qhat2 - qm2;
   out[0] = -2*theta1*x0 + what1;
   out[1] = hgo_uses_tauhat*tauhat1 - x0*theta1*theta1 + x7*(-x10*x5 + x12*x4);
   out[2] = -2*theta2*x13 + what2;
   out[3] = hgo_uses_tauhat*tauhat2 - x13*theta2*theta2 + x7*(x10*x6 - x12*x5);
}

/* flatness torque tau = M v + c + G, controller's model (eq. 18-19, 28-29)
 *   in[7]: t, q1, qdot1, q2, qdot2, tauhat1, tauhat2
 *   out[2]: tau1, tau2
 */
void exo_paper_flatness(const double * in, const exo_params * p, double * out)
{
   const double ctrl_m1 = p->ctrl.m[0];
   const double ctrl_l1 = p->ctrl.l[0];
   const double ctrl_d1 = p->ctrl.d[0];
   const double ctrl_I1 = p->ctrl.I[0];
   const double ctrl_m2 = p->ctrl.m[1];
   const double ctrl_d2 = p->ctrl.d[1];
   const double ctrl_I2 = p->ctrl.I[1];
   const double ctrl_g = p->ctrl.g;
   const double kp1 = p->kp[0];
   const double kd1 = p->kd[0];
   const double ref_amp1 = p->ref_amp[0];
   const double ref_freq1 = p->ref_freq[0];
   const double ref_offset1 = p->ref_offset[0];
   const double kp2 = p->kp[1];
   const double kd2 = p->kd[1];
   const double ref_amp2 = p->ref_amp[1];
   const double ref_freq2 = p->ref_freq[1];
   const double ref_offset2 = p->ref_offset[1];
   const double t = in[0];
   const double q1 = in[1];
   const double qdot1 = in[2];
   const double q2 = in[3];
   const double qdot2 = in[4];
   const double tauhat1 = in[5];
   const double tauhat2 = in[6];
   const double sin_q1 = sin(q1);
   const double cos_q1 = cos(q1);
   const double sin_q2 = sin(q2);
   const double cos_q2 = cos(q2);
   const double sin_ref_freq1t = sin(ref_freq1*t);
   const double cos_ref_freq1t = cos(ref_freq1*t);
   const double sin_ref_freq2t = sin(ref_freq2*t);
   const double cos_ref_freq2t = cos(ref_freq2*t);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x0 = ctrl_g*sin_q1;
   const double x1 = ctrl_d2*ctrl_g*ctrl_m2*sin_q1_m_q2;
   const double x2 = ctrl_l1*ctrl_m2;
   const double x3 = ctrl_d2*x2;
   const double x4 = sin_q2*x3;
   const double x5 = cos_q2*x3;
   const double x6 = ctrl_I2 + ctrl_m2*(ctrl_d2*ctrl_d2);
   const double x7 = x5 + x6;
   const double x8 = ref_amp2*sin_ref_freq2t;
   const double x9 = -kd2*(-cos_ref_freq2t*ref_amp2*ref_freq2 + qdot2) - kp2*(q2 - ref_offset2 - x8) - tauhat2 - x8*ref_freq2*ref_freq2;
   const double x10 = ref_amp1*sin_ref_freq1t;
   const double x11 = -kd1*(-cos_ref_freq1t*ref_amp1*ref_freq1 + qdot1) - kp1*(q1 - ref_offset1 - x10) - tauhat1 - x10*ref_freq1*ref_freq1;
   out[0] = ctrl_d1*ctrl_m1*x0 - 2*qdot1*qdot2*x4 + x0*x2 + x1 + x11*(ctrl_I1 + ctrl_m1*(ctrl_d1*ctrl_d1) + ctrl_m2*(ctrl_l1*ctrl_l1) + 2*x5 + x6) + x4*(qdot2*qdot2) + x7*x9;
   out[1] = x1 + x11*x7 + x4*(qdot1*qdot1) + x6*x9;
}
