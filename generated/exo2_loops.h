/* Model exo2 (hip and knee, the paper's leg (Table 1)) of exo2.toml: the closed loops' bodies, included by the scalar kernels and the lanes.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
/* Every loop's optional outputs out[12] (NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot */

#ifndef EXO_LANES_BODY
/* closed loop, the plant alone, tau = 0 (eq. 1)
 *   state[4] (dx: its derivative): q1, q1dot, q2, q2dot */
EXO_LOOP(passive_lagrangian)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(9), par1 = EXO_PC(6), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double plant_q_R1_2 = cos_q2*par1 + EXO_PC(7) + sin_q2*EXO_PC(4);
   const double M1_2 = -plant_q_R1_2;
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(13);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x1 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x3 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x4 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x2 = cos_q1_m_q2*plant_l2;
   const double x7 = EXO_PC(10) + x1*(cos_q1*plant_l1 + x2) + x3*(plant_l1*sin_q1 + x4);
   const double plant_q_A1_2 = cos_q2*EXO_PC(5) + par1*sin_q2;
   const double q2dot = EXO_STATE(3);
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = EXO_PC(17);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(3) + EXO_PC(1)*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(2) + EXO_PC(0)*sin_q1) + plant_q_Gsum2;
   const double x8 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x7;
   const double x5 = EXO_PC(11) - x1*x2 - x3*x4;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double x6 = -G_2 - c_2 + EXO_DIST_ON*x5;
   const double plant_q_R1_1 = EXO_PC(8) + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x6 + M2_2*x8);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x6 - M1_2*x8);
   EXO_DX(3) = M_x0_2;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = EXO_DIST_ON*x7;
      out[3] = EXO_DIST_ON*x5;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = EXO_REF(0);
      out[9] = EXO_REF(2);
      out[10] = EXO_REF(1);
      out[11] = EXO_REF(3);
   }
   EXO_END
}
#endif

#ifndef EXO_LANES_BODY
/* closed loop, with plant friction and actuator limit, the plant alone, tau = 0 (eq. 1)
 *   state[4] (dx: its derivative): q1, q1dot, q2, q2dot */
EXO_LOOP(passive_lagrangian_x)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(9), par1 = EXO_PC(6), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double plant_q_R1_2 = cos_q2*par1 + EXO_PC(7) + sin_q2*EXO_PC(4);
   const double M1_2 = -plant_q_R1_2;
   const double friction_fc1 = EXO_PC(26), x1 = EXO_PC(23), plant_l1 = EXO_PC(13), cos_q1 = EXO_TRIG(1);
   const double sin_q1 = EXO_TRIG(0);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x2 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x4 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x5 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x3 = cos_q1_m_q2*plant_l2;
   const double x8 = EXO_PC(10) + x2*(cos_q1*plant_l1 + x3) + x4*(plant_l1*sin_q1 + x5);
   const double plant_q_A1_2 = cos_q2*EXO_PC(5) + par1*sin_q2;
   const double q2dot = EXO_STATE(3);
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = EXO_PC(17);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(3) + EXO_PC(1)*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(2) + EXO_PC(0)*sin_q1) + plant_q_Gsum2;
   const double x9 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x8 + EXO_PC(24)*q1dot - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x1)
   ));
   const double friction_fc2 = EXO_PC(27);
   const double x6 = EXO_PC(11) - x2*x3 - x4*x5;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double x7 = -G_2 - c_2 + EXO_DIST_ON*x6 + EXO_PC(25)*q2dot - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x1)
   ));
   const double plant_q_R1_1 = EXO_PC(8) + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x7 + M2_2*x9);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x7 - M1_2*x9);
   EXO_DX(3) = M_x0_2;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = EXO_DIST_ON*x8;
      out[3] = EXO_DIST_ON*x6;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = EXO_REF(0);
      out[9] = EXO_REF(2);
      out[10] = EXO_REF(1);
      out[11] = EXO_REF(3);
   }
   EXO_END
}
#endif

#ifndef EXO_LANES_BODY
/* closed loop, the plant alone, tau = 0 (eq. 1)
 *   state[4] (dx: its derivative): q1, q1dot, q2, q2dot */
EXO_LOOP(passive_paper)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(31), x1 = EXO_PC(6), cos_q2 = EXO_TRIG(3);
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + EXO_PC(28);
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(13);
   const double x6 = plant_l1*sin_q1;
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x7 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x9 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12), sin_q2 = EXO_TRIG(2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x10 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x8 = cos_q1_m_q2*plant_l2;
   const double x13 = EXO_PC(10) + x7*(cos_q1*plant_l1 + x8) + x9*(x10 + x6);
   const double q2dot = EXO_STATE(3);
   const double x4 = sin_q2*x1;
   const double c_1 = EXO_PC(32)*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x4;
   const double x5 = EXO_PC(29)*sin_q1_m_q2;
   const double G_1 = EXO_PC(33)*x6 + EXO_PC(34)*sin_q1 + x5;
   const double x14 = -G_1 - c_1 + EXO_DIST_ON*x13;
   const double x11 = EXO_PC(11) - x10*x9 - x7*x8;
   const double c_2 = x4*(q1dot*q1dot);
   const double x12 = -x5 - c_2 + EXO_DIST_ON*x11;
   const double M1_1 = EXO_PC(30) + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x12 + M2_2*x14);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x12 - M1_2*x14);
   EXO_DX(3) = M_x0_2;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = EXO_DIST_ON*x13;
      out[3] = EXO_DIST_ON*x11;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = EXO_REF(0);
      out[9] = EXO_REF(2);
      out[10] = EXO_REF(1);
      out[11] = EXO_REF(3);
   }
   EXO_END
}
#endif

#ifndef EXO_LANES_BODY
/* closed loop, with plant friction and actuator limit, the plant alone, tau = 0 (eq. 1)
 *   state[4] (dx: its derivative): q1, q1dot, q2, q2dot */
EXO_LOOP(passive_paper_x)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(31), x1 = EXO_PC(6), cos_q2 = EXO_TRIG(3);
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + EXO_PC(28);
   const double friction_fc1 = EXO_PC(26), x7 = EXO_PC(23), plant_l1 = EXO_PC(13), cos_q1 = EXO_TRIG(1);
   const double sin_q1 = EXO_TRIG(0);
   const double x6 = plant_l1*sin_q1;
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x8 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x10 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12), sin_q2 = EXO_TRIG(2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x11 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x9 = cos_q1_m_q2*plant_l2;
   const double x14 = EXO_PC(10) + x10*(x11 + x6) + x8*(cos_q1*plant_l1 + x9);
   const double q2dot = EXO_STATE(3);
   const double x4 = sin_q2*x1;
   const double c_1 = EXO_PC(32)*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x4;
   const double x5 = EXO_PC(29)*sin_q1_m_q2;
   const double G_1 = EXO_PC(33)*x6 + EXO_PC(34)*sin_q1 + x5;
   const double x15 = -G_1 - c_1 + EXO_DIST_ON*x14 + EXO_PC(24)*q1dot - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x7)
   ));
   const double friction_fc2 = EXO_PC(27);
   const double x12 = EXO_PC(11) - x10*x11 - x8*x9;
   const double c_2 = x4*(q1dot*q1dot);
   const double x13 = -x5 - c_2 + EXO_DIST_ON*x12 + EXO_PC(25)*q2dot - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x7)
   ));
   const double M1_1 = EXO_PC(30) + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x13 + M2_2*x15);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x13 - M1_2*x15);
   EXO_DX(3) = M_x0_2;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = EXO_DIST_ON*x14;
      out[3] = EXO_DIST_ON*x12;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = EXO_REF(0);
      out[9] = EXO_REF(2);
      out[10] = EXO_REF(1);
      out[11] = EXO_REF(3);
   }
   EXO_END
}
#endif

#ifndef EXO_LANES_BODY
/* closed loop, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   state[6] (dx: its derivative): q1, q1dot, q2, q2dot, u1, u2 */
EXO_LOOP(driven_lagrangian)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(9), par1 = EXO_PC(6), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double plant_q_R1_2 = cos_q2*par1 + EXO_PC(7) + sin_q2*EXO_PC(4);
   const double M1_2 = -plant_q_R1_2;
   const double u1 = EXO_STATE(4), cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(13);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x1 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x3 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x4 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x2 = cos_q1_m_q2*plant_l2;
   const double x7 = EXO_PC(10) + x1*(cos_q1*plant_l1 + x2) + x3*(plant_l1*sin_q1 + x4);
   const double plant_q_A1_2 = cos_q2*EXO_PC(5) + par1*sin_q2;
   const double q2dot = EXO_STATE(3);
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = EXO_PC(17);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(3) + EXO_PC(1)*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(2) + EXO_PC(0)*sin_q1) + plant_q_Gsum2;
   const double x8 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x7 + u1;
   const double u2 = EXO_STATE(5);
   const double x5 = EXO_PC(11) - x1*x2 - x3*x4;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double x6 = -G_2 - c_2 + EXO_DIST_ON*x5 + u2;
   const double plant_q_R1_1 = EXO_PC(8) + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x6 + M2_2*x8);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x6 - M1_2*x8);
   EXO_DX(3) = M_x0_2;
   EXO_DX(4) = 0;
   EXO_DX(5) = 0;
   if (out) {
      out[0] = u1;
      out[1] = u2;
      out[2] = EXO_DIST_ON*x7;
      out[3] = EXO_DIST_ON*x5;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = EXO_REF(0);
      out[9] = EXO_REF(2);
      out[10] = EXO_REF(1);
      out[11] = EXO_REF(3);
   }
   EXO_END
}
#endif

#ifndef EXO_LANES_BODY
/* closed loop, with plant friction and actuator limit, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   state[6] (dx: its derivative): q1, q1dot, q2, q2dot, u1, u2 */
EXO_LOOP(driven_lagrangian_x)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(9), par3 = EXO_PC(6), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double plant_q_R1_2 = cos_q2*par3 + EXO_PC(7) + sin_q2*EXO_PC(4);
   const double M1_2 = -plant_q_R1_2;
   const double friction_fc1 = EXO_PC(26), x2 = EXO_PC(23);
   const double x9 = fmin(fmax(EXO_STATE(4), EXO_PC(36)), EXO_PC(38));
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(13);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x3 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x5 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x6 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x4 = cos_q1_m_q2*plant_l2;
   const double x10 = EXO_PC(10) + x3*(cos_q1*plant_l1 + x4) + x5*(plant_l1*sin_q1 + x6);
   const double plant_q_A1_2 = cos_q2*EXO_PC(5) + par3*sin_q2;
   const double q2dot = EXO_STATE(3);
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = EXO_PC(17);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(3) + EXO_PC(1)*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(2) + EXO_PC(0)*sin_q1) + plant_q_Gsum2;
   const double x11 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x10 + EXO_PC(24)*q1dot + x9 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x2)
   ));
   const double friction_fc2 = EXO_PC(27);
   const double x1 = fmin(fmax(EXO_STATE(5), EXO_PC(35)), EXO_PC(37));
   const double x7 = EXO_PC(11) - x3*x4 - x5*x6;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double x8 = -G_2 - c_2 + EXO_DIST_ON*x7 + EXO_PC(25)*q2dot + x1 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x2)
   ));
   const double plant_q_R1_1 = EXO_PC(8) + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x8 + M2_2*x11);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x8 - M1_2*x11);
   EXO_DX(3) = M_x0_2;
   EXO_DX(4) = 0;
   EXO_DX(5) = 0;
   if (out) {
      out[0] = x9;
      out[1] = x1;
      out[2] = EXO_DIST_ON*x10;
      out[3] = EXO_DIST_ON*x7;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = EXO_REF(0);
      out[9] = EXO_REF(2);
      out[10] = EXO_REF(1);
      out[11] = EXO_REF(3);
   }
   EXO_END
}
#endif

#ifndef EXO_LANES_BODY
/* closed loop, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   state[6] (dx: its derivative): q1, q1dot, q2, q2dot, u1, u2 */
EXO_LOOP(driven_paper)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(31), x1 = EXO_PC(6), cos_q2 = EXO_TRIG(3);
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + EXO_PC(28);
   const double u1 = EXO_STATE(4), cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(13);
   const double x6 = plant_l1*sin_q1;
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x7 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x9 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12), sin_q2 = EXO_TRIG(2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x10 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x8 = cos_q1_m_q2*plant_l2;
   const double x13 = EXO_PC(10) + x7*(cos_q1*plant_l1 + x8) + x9*(x10 + x6);
   const double q2dot = EXO_STATE(3);
   const double x4 = sin_q2*x1;
   const double c_1 = EXO_PC(32)*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x4;
   const double x5 = EXO_PC(29)*sin_q1_m_q2;
   const double G_1 = EXO_PC(33)*x6 + EXO_PC(34)*sin_q1 + x5;
   const double x14 = -G_1 - c_1 + EXO_DIST_ON*x13 + u1;
   const double u2 = EXO_STATE(5);
   const double x11 = EXO_PC(11) - x10*x9 - x7*x8;
   const double c_2 = x4*(q1dot*q1dot);
   const double x12 = -x5 - c_2 + EXO_DIST_ON*x11 + u2;
   const double M1_1 = EXO_PC(30) + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x12 + M2_2*x14);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x12 - M1_2*x14);
   EXO_DX(3) = M_x0_2;
   EXO_DX(4) = 0;
   EXO_DX(5) = 0;
   if (out) {
      out[0] = u1;
      out[1] = u2;
      out[2] = EXO_DIST_ON*x13;
      out[3] = EXO_DIST_ON*x11;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = EXO_REF(0);
      out[9] = EXO_REF(2);
      out[10] = EXO_REF(1);
      out[11] = EXO_REF(3);
   }
   EXO_END
}
#endif

#ifndef EXO_LANES_BODY
/* closed loop, with plant friction and actuator limit, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   state[6] (dx: its derivative): q1, q1dot, q2, q2dot, u1, u2 */
EXO_LOOP(driven_paper_x)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(31), x1 = EXO_PC(6), cos_q2 = EXO_TRIG(3);
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + EXO_PC(28);
   const double friction_fc1 = EXO_PC(26), x8 = EXO_PC(23);
   const double x15 = fmin(fmax(EXO_STATE(4), EXO_PC(36)), EXO_PC(38));
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(13);
   const double x6 = plant_l1*sin_q1;
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x9 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x11 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12), sin_q2 = EXO_TRIG(2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x12 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x10 = cos_q1_m_q2*plant_l2;
   const double x16 = EXO_PC(10) + x11*(x12 + x6) + x9*(cos_q1*plant_l1 + x10);
   const double q2dot = EXO_STATE(3);
   const double x4 = sin_q2*x1;
   const double c_1 = EXO_PC(32)*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x4;
   const double x5 = EXO_PC(29)*sin_q1_m_q2;
   const double G_1 = EXO_PC(33)*x6 + EXO_PC(34)*sin_q1 + x5;
   const double x17 = -G_1 - c_1 + EXO_DIST_ON*x16 + EXO_PC(24)*q1dot + x15 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x8)
   ));
   const double friction_fc2 = EXO_PC(27);
   const double x7 = fmin(fmax(EXO_STATE(5), EXO_PC(35)), EXO_PC(37));
   const double x13 = EXO_PC(11) - x10*x9 - x11*x12;
   const double c_2 = x4*(q1dot*q1dot);
   const double x14 = -x5 - c_2 + EXO_DIST_ON*x13 + EXO_PC(25)*q2dot + x7 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x8)
   ));
   const double M1_1 = EXO_PC(30) + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x14 + M2_2*x17);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x14 - M1_2*x17);
   EXO_DX(3) = M_x0_2;
   EXO_DX(4) = 0;
   EXO_DX(5) = 0;
   if (out) {
      out[0] = x15;
      out[1] = x7;
      out[2] = EXO_DIST_ON*x16;
      out[3] = EXO_DIST_ON*x13;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = EXO_REF(0);
      out[9] = EXO_REF(2);
      out[10] = EXO_REF(1);
      out[11] = EXO_REF(3);
   }
   EXO_END
}
#endif

/* closed loop, section 6.1: flatness law (18-19) without DO
 *   state[4] (dx: its derivative): q1, q1dot, q2, q2dot */
EXO_LOOP(nominal_lagrangian)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(9), par5 = EXO_PC(6), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double plant_q_R1_2 = cos_q2*par5 + EXO_PC(7) + sin_q2*EXO_PC(4);
   const double M1_2 = -plant_q_R1_2;
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(13);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x5 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x7 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x8 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x6 = cos_q1_m_q2*plant_l2;
   const double x14 = EXO_DIST_ON*(EXO_PC(10) + x5*(cos_q1*plant_l1 + x6) + x7*(plant_l1*sin_q1 + x8));
   const double plant_q_A1_2 = cos_q2*EXO_PC(5) + par5*sin_q2;
   const double q2dot = EXO_STATE(3);
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double x3 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*x3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = EXO_PC(17);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(3) + EXO_PC(1)*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(2) + EXO_PC(0)*sin_q1) + plant_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2);
   const double x10 = EXO_PC(39)*(-q1d_dot + q1dot) + EXO_PC(40)*(EXO_STATE(0) - q1d) + EXO_REF(4);
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3);
   const double x11 = EXO_PC(41)*(-q2d_dot - x0) + EXO_PC(42)*(EXO_STATE(2) - q2d) + EXO_REF(5);
   const double par8 = EXO_PC(49);
   const double ctrl_q_R1_2 = cos_q2*par8 + EXO_PC(50) + sin_q2*EXO_PC(47);
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 + EXO_PC(51);
   const double ctrl_q_A1_2 = cos_q2*EXO_PC(48) + par8*sin_q2;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
   const double ctrl_g = EXO_PC(53);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*EXO_PC(46) + EXO_PC(44)*sin_q1_m_q2);
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*EXO_PC(45) + EXO_PC(43)*sin_q1) + ctrl_q_Gsum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x15 = ctrl_q_Gsum1 + ctrl_q_R1_1*x10 + Mc1_2*x11 + ctrl_q_csum1;
   const double x16 = -plant_q_Gsum1 - plant_q_csum1 + x14 + x15;
   const double x9 = EXO_DIST_ON*(EXO_PC(11) - x5*x6 - x7*x8);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x12 = Gc_2 + Mc1_2*x10 + EXO_PC(52)*x11 + cc_2;
   const double x13 = -G_2 - c_2 + x12 + x9;
   const double plant_q_R1_1 = EXO_PC(8) + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x13 + M2_2*x16);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x13 - M1_2*x16);
   EXO_DX(3) = M_x0_2;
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
   EXO_END
}

/* closed loop, with plant friction and actuator limit, section 6.1: flatness law (18-19) without DO
 *   state[4] (dx: its derivative): q1, q1dot, q2, q2dot */
EXO_LOOP(nominal_lagrangian_x)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(9), par5 = EXO_PC(6), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double plant_q_R1_2 = cos_q2*par5 + EXO_PC(7) + sin_q2*EXO_PC(4);
   const double M1_2 = -plant_q_R1_2;
   const double friction_fc1 = EXO_PC(26), x5 = EXO_PC(23), plant_l1 = EXO_PC(13), cos_q1 = EXO_TRIG(1);
   const double sin_q1 = EXO_TRIG(0);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x6 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x8 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x9 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x7 = cos_q1_m_q2*plant_l2;
   const double x15 = EXO_PC(10) + x6*(cos_q1*plant_l1 + x7) + x8*(plant_l1*sin_q1 + x9);
   const double plant_q_A1_2 = cos_q2*EXO_PC(5) + par5*sin_q2;
   const double q2dot = EXO_STATE(3);
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double x3 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*x3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = EXO_PC(17);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(3) + EXO_PC(1)*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(2) + EXO_PC(0)*sin_q1) + plant_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2);
   const double x11 = EXO_PC(39)*(-q1d_dot + q1dot) + EXO_PC(40)*(EXO_STATE(0) - q1d) + EXO_REF(4);
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3);
   const double x12 = EXO_PC(41)*(-q2d_dot - x0) + EXO_PC(42)*(EXO_STATE(2) - q2d) + EXO_REF(5);
   const double par8 = EXO_PC(49);
   const double ctrl_q_R1_2 = cos_q2*par8 + EXO_PC(50) + sin_q2*EXO_PC(47);
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 + EXO_PC(51);
   const double ctrl_q_A1_2 = cos_q2*EXO_PC(48) + par8*sin_q2;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
   const double ctrl_g = EXO_PC(53);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*EXO_PC(46) + EXO_PC(44)*sin_q1_m_q2);
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*EXO_PC(45) + EXO_PC(43)*sin_q1) + ctrl_q_Gsum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x16 = fmin(fmax(ctrl_q_Gsum1 + ctrl_q_R1_1*x11 + Mc1_2*x12 + ctrl_q_csum1, EXO_PC(36)), EXO_PC(38));
   const double x17 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x15 + EXO_PC(24)*q1dot + x16 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x5)
   ));
   const double friction_fc2 = EXO_PC(27);
   const double x10 = EXO_PC(11) - x6*x7 - x8*x9;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x13 = fmin(fmax(Gc_2 + Mc1_2*x11 + EXO_PC(52)*x12 + cc_2, EXO_PC(35)), EXO_PC(37));
   const double x14 = -G_2 - c_2 + EXO_DIST_ON*x10 + EXO_PC(25)*q2dot + x13 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x5)
   ));
   const double plant_q_R1_1 = EXO_PC(8) + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x14 + M2_2*x17);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x14 - M1_2*x17);
   EXO_DX(3) = M_x0_2;
   if (out) {
      out[0] = x16;
      out[1] = x13;
      out[2] = EXO_DIST_ON*x15;
      out[3] = EXO_DIST_ON*x10;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
   EXO_END
}

/* closed loop, section 6.1: flatness law (18-19) without DO
 *   state[4] (dx: its derivative): q1, q1dot, q2, q2dot */
EXO_LOOP(nominal_paper)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(31), x1 = EXO_PC(6), cos_q2 = EXO_TRIG(3);
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + EXO_PC(28);
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(13);
   const double x13 = plant_l1*sin_q1;
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x17 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x19 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12), sin_q2 = EXO_TRIG(2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x20 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x18 = cos_q1_m_q2*plant_l2;
   const double x26 = EXO_DIST_ON*(EXO_PC(10) + x17*(cos_q1*plant_l1 + x18) + x19*(x13 + x20));
   const double x8 = sin_q2*x1;
   const double q2dot = EXO_STATE(3);
   const double x9 = 2*q1dot*q2dot;
   const double x10 = q2dot*q2dot;
   const double c_1 = EXO_PC(32)*sin_q2*x10 - x8*x9;
   const double x12 = EXO_PC(29)*sin_q1_m_q2;
   const double G_1 = EXO_PC(34)*sin_q1 + EXO_PC(33)*x13 + x12;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2);
   const double x22 = EXO_PC(39)*(-q1d_dot + q1dot) + EXO_PC(40)*(EXO_STATE(0) - q1d) + EXO_REF(4);
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3);
   const double x23 = EXO_PC(41)*(-q2d_dot + q2dot) + EXO_PC(42)*(EXO_STATE(2) - q2d) + EXO_REF(5);
   const double x5 = EXO_PC(49);
   const double x6 = cos_q2*x5;
   const double Mc1_1 = EXO_PC(56) + 2*x6;
   const double Mc1_2 = x6 + EXO_PC(54);
   const double x14 = sin_q2*x5;
   const double cc_1 = EXO_PC(58)*sin_q2*x10 - x14*x9;
   const double x15 = EXO_PC(53)*sin_q1;
   const double x16 = EXO_PC(55)*sin_q1_m_q2;
   const double Gc_1 = EXO_PC(59)*x15 + EXO_PC(60)*x15 + x16;
   const double x27 = Gc_1 + Mc1_1*x22 + Mc1_2*x23 + cc_1;
   const double x28 = -G_1 - c_1 + x26 + x27;
   const double x21 = EXO_DIST_ON*(EXO_PC(11) - x17*x18 - x19*x20);
   const double x11 = q1dot*q1dot;
   const double c_2 = x11*x8;
   const double cc_2 = x11*x14;
   const double x24 = x16 + Mc1_2*x22 + EXO_PC(57)*x23 + cc_2;
   const double x25 = -x12 - c_2 + x21 + x24;
   const double M1_1 = EXO_PC(30) + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x25 + M2_2*x28);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x25 - M1_2*x28);
   EXO_DX(3) = M_x0_2;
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
   EXO_END
}

/* closed loop, with plant friction and actuator limit, section 6.1: flatness law (18-19) without DO
 *   state[4] (dx: its derivative): q1, q1dot, q2, q2dot */
EXO_LOOP(nominal_paper_x)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(31), x1 = EXO_PC(6), cos_q2 = EXO_TRIG(3);
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + EXO_PC(28);
   const double friction_fc1 = EXO_PC(26), x17 = EXO_PC(23), plant_l1 = EXO_PC(13), cos_q1 = EXO_TRIG(1);
   const double sin_q1 = EXO_TRIG(0);
   const double x13 = plant_l1*sin_q1;
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x18 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x20 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12), sin_q2 = EXO_TRIG(2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x21 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x19 = cos_q1_m_q2*plant_l2;
   const double x27 = EXO_PC(10) + x18*(cos_q1*plant_l1 + x19) + x20*(x13 + x21);
   const double x8 = sin_q2*x1;
   const double q2dot = EXO_STATE(3);
   const double x9 = 2*q1dot*q2dot;
   const double x10 = q2dot*q2dot;
   const double c_1 = EXO_PC(32)*sin_q2*x10 - x8*x9;
   const double x12 = EXO_PC(29)*sin_q1_m_q2;
   const double G_1 = EXO_PC(34)*sin_q1 + EXO_PC(33)*x13 + x12;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2);
   const double x23 = EXO_PC(39)*(-q1d_dot + q1dot) + EXO_PC(40)*(EXO_STATE(0) - q1d) + EXO_REF(4);
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3);
   const double x24 = EXO_PC(41)*(-q2d_dot + q2dot) + EXO_PC(42)*(EXO_STATE(2) - q2d) + EXO_REF(5);
   const double x5 = EXO_PC(49);
   const double x6 = cos_q2*x5;
   const double Mc1_1 = EXO_PC(56) + 2*x6;
   const double Mc1_2 = x6 + EXO_PC(54);
   const double x14 = sin_q2*x5;
   const double cc_1 = EXO_PC(58)*sin_q2*x10 - x14*x9;
   const double x15 = EXO_PC(53)*sin_q1;
   const double x16 = EXO_PC(55)*sin_q1_m_q2;
   const double Gc_1 = EXO_PC(59)*x15 + EXO_PC(60)*x15 + x16;
   const double x28 = fmin(fmax(Gc_1 + Mc1_1*x23 + Mc1_2*x24 + cc_1, EXO_PC(36)), EXO_PC(38));
   const double x29 = -G_1 - c_1 + EXO_DIST_ON*x27 + EXO_PC(24)*q1dot + x28 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x17)
   ));
   const double friction_fc2 = EXO_PC(27);
   const double x22 = EXO_PC(11) - x18*x19 - x20*x21;
   const double x11 = q1dot*q1dot;
   const double c_2 = x11*x8;
   const double cc_2 = x11*x14;
   const double x25 = fmin(fmax(x16 + Mc1_2*x23 + EXO_PC(57)*x24 + cc_2, EXO_PC(35)), EXO_PC(37));
   const double x26 = -x12 - c_2 + EXO_DIST_ON*x22 + EXO_PC(25)*q2dot + x25 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x17)
   ));
   const double M1_1 = EXO_PC(30) + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x26 + M2_2*x29);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x26 - M1_2*x29);
   EXO_DX(3) = M_x0_2;
   if (out) {
      out[0] = x28;
      out[1] = x25;
      out[2] = EXO_DIST_ON*x27;
      out[3] = EXO_DIST_ON*x22;
      out[4] = 0;
      out[5] = 0;
      out[6] = 0;
      out[7] = 0;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
   EXO_END
}

/* closed loop, section 6.2: flatness law with DO (12), full state
 *   state[6] (dx: its derivative): q1, q1dot, q2, q2dot, z1, z2 */
EXO_LOOP(do_full_state_lagrangian)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(9), par5 = EXO_PC(6), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double plant_q_R1_2 = cos_q2*par5 + EXO_PC(7) + sin_q2*EXO_PC(4);
   const double M1_2 = -plant_q_R1_2;
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(13);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x5 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x7 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x8 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x6 = cos_q1_m_q2*plant_l2;
   const double x16 = EXO_DIST_ON*(EXO_PC(10) + x5*(cos_q1*plant_l1 + x6) + x7*(plant_l1*sin_q1 + x8));
   const double plant_q_A1_2 = cos_q2*EXO_PC(5) + par5*sin_q2;
   const double q2dot = EXO_STATE(3);
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double x3 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*x3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = EXO_PC(17);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(3) + EXO_PC(1)*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(2) + EXO_PC(0)*sin_q1) + plant_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2);
   const double x10 = EXO_PC(63)*q1dot + EXO_STATE(4);
   const double x11 = EXO_PC(39)*(-q1d_dot + q1dot) + EXO_PC(40)*(EXO_STATE(0) - q1d) + EXO_REF(4) - x10;
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3);
   const double x12 = EXO_PC(64)*q2dot + EXO_STATE(5);
   const double x13 = EXO_PC(41)*(-q2d_dot - x0) + EXO_PC(42)*(EXO_STATE(2) - q2d) + EXO_REF(5) - x12;
   const double par8 = EXO_PC(49);
   const double ctrl_q_R1_2 = cos_q2*par8 + EXO_PC(50) + sin_q2*EXO_PC(47);
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 + EXO_PC(51);
   const double ctrl_q_A1_2 = cos_q2*EXO_PC(48) + par8*sin_q2;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
   const double ctrl_g = EXO_PC(53);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*EXO_PC(46) + EXO_PC(44)*sin_q1_m_q2);
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*EXO_PC(45) + EXO_PC(43)*sin_q1) + ctrl_q_Gsum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x17 = ctrl_q_Gsum1 + ctrl_q_R1_1*x11 + Mc1_2*x13 + ctrl_q_csum1;
   const double x18 = -plant_q_Gsum1 - plant_q_csum1 + x16 + x17;
   const double x9 = EXO_DIST_ON*(EXO_PC(11) - x5*x6 - x7*x8);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Mc2_2 = EXO_PC(52);
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x14 = Gc_2 + Mc1_2*x11 + Mc2_2*x13 + cc_2;
   const double x15 = -G_2 - c_2 + x14 + x9;
   const double plant_q_R1_1 = EXO_PC(8) + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x15 + M2_2*x18);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x15 - M1_2*x18);
   EXO_DX(3) = M_x0_2;
   const double par10 = EXO_PC(61);
   EXO_DX(4) = par10*x10 + par10*x11;
   const double par11 = EXO_PC(62);
   EXO_DX(5) = par11*x12 + par11*x13;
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
   EXO_END
}

/* closed loop, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   state[6] (dx: its derivative): q1, q1dot, q2, q2dot, z1, z2 */
EXO_LOOP(do_full_state_lagrangian_x)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(9), par1 = EXO_PC(6), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double plant_q_R1_2 = cos_q2*par1 + EXO_PC(7) + sin_q2*EXO_PC(4);
   const double M1_2 = -plant_q_R1_2;
   const double friction_fc1 = EXO_PC(26), x17 = EXO_PC(23), plant_l1 = EXO_PC(13), cos_q1 = EXO_TRIG(1);
   const double sin_q1 = EXO_TRIG(0);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x18 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x20 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x21 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x19 = cos_q1_m_q2*plant_l2;
   const double x24 = EXO_PC(10) + x18*(cos_q1*plant_l1 + x19) + x20*(plant_l1*sin_q1 + x21);
   const double plant_q_A1_2 = cos_q2*EXO_PC(5) + par1*sin_q2;
   const double q2dot = EXO_STATE(3);
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double x3 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*x3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = EXO_PC(17);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(3) + EXO_PC(1)*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(2) + EXO_PC(0)*sin_q1) + plant_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2);
   const double x5 = EXO_PC(63)*q1dot + EXO_STATE(4);
   const double x6 = EXO_PC(68)*(-q1d_dot + q1dot) + EXO_PC(69)*(EXO_STATE(0) - q1d) - EXO_REF(4) + x5;
   const double x7 = -x6;
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3);
   const double x8 = EXO_PC(64)*q2dot + EXO_STATE(5);
   const double x9 = EXO_PC(66)*(-q2d_dot - x0) + EXO_PC(67)*(EXO_STATE(2) - q2d) - EXO_REF(5) + x8;
   const double x10 = -x9;
   const double par4 = EXO_PC(49);
   const double ctrl_q_R1_2 = cos_q2*par4 + EXO_PC(50) + sin_q2*EXO_PC(47);
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 + EXO_PC(51);
   const double ctrl_q_A1_2 = cos_q2*EXO_PC(48) + par4*sin_q2;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
   const double ctrl_g = EXO_PC(53);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*EXO_PC(46) + EXO_PC(44)*sin_q1_m_q2);
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*EXO_PC(45) + EXO_PC(43)*sin_q1) + ctrl_q_Gsum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x11 = ctrl_q_Gsum1 + ctrl_q_R1_1*x7 + Mc1_2*x10 + ctrl_q_csum1;
   const double x12 = fmin(fmax(x11, EXO_PC(36)), EXO_PC(38));
   const double x13 = -x12;
   const double x25 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x24 + EXO_PC(24)*q1dot - x13 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x17)
   ));
   const double friction_fc2 = EXO_PC(27);
   const double x22 = EXO_PC(11) - x18*x19 - x20*x21;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Mc2_2 = EXO_PC(52);
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x14 = Gc_2 + Mc1_2*x7 + Mc2_2*x10 + cc_2;
   const double x15 = fmin(fmax(x14, EXO_PC(35)), EXO_PC(37));
   const double x16 = -x15;
   const double x23 = -G_2 - c_2 + EXO_DIST_ON*x22 + EXO_PC(25)*q2dot - x16 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x17)
   ));
   const double plant_q_R1_1 = EXO_PC(8) + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x23 + M2_2*x25);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x23 - M1_2*x25);
   EXO_DX(3) = M_x0_2;
   const double par11 = EXO_PC(61);
   const double excess1 = x11 + x13;
   const double excess2 = x14 + x16;
   const double Mc_det = ctrl_q_R1_1*Mc2_2 - (Mc1_2*Mc1_2);
   const double Mc_idet = 1.0/Mc_det;
   const double Mc_x0_1 = Mc_idet*(Mc1_2*excess2 + excess1*EXO_PC(65));
   EXO_DX(4) = par11*x5 + par11*(Mc_x0_1 - x6);
   const double par12 = EXO_PC(62);
   const double Mc_x0_2 = Mc_idet*(-ctrl_q_R1_1*excess2 + Mc1_2*excess1);
   EXO_DX(5) = par12*x8 + par12*(Mc_x0_2 - x9);
   if (out) {
      out[0] = x12;
      out[1] = x15;
      out[2] = EXO_DIST_ON*x24;
      out[3] = EXO_DIST_ON*x22;
      out[4] = x5;
      out[5] = x8;
      out[6] = ctrl_q_R1_1*x5 + Mc1_2*x8;
      out[7] = Mc1_2*x5 + Mc2_2*x8;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
   EXO_END
}

/* closed loop, section 6.2: flatness law with DO (12), full state
 *   state[6] (dx: its derivative): q1, q1dot, q2, q2dot, z1, z2 */
EXO_LOOP(do_full_state_paper)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(31), x1 = EXO_PC(6), cos_q2 = EXO_TRIG(3);
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + EXO_PC(28);
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(13);
   const double x13 = plant_l1*sin_q1;
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x17 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x19 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12), sin_q2 = EXO_TRIG(2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x20 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x18 = cos_q1_m_q2*plant_l2;
   const double x28 = EXO_DIST_ON*(EXO_PC(10) + x17*(cos_q1*plant_l1 + x18) + x19*(x13 + x20));
   const double x8 = sin_q2*x1;
   const double q2dot = EXO_STATE(3);
   const double x9 = 2*q1dot*q2dot;
   const double x10 = q2dot*q2dot;
   const double c_1 = EXO_PC(32)*sin_q2*x10 - x8*x9;
   const double x12 = EXO_PC(29)*sin_q1_m_q2;
   const double G_1 = EXO_PC(34)*sin_q1 + EXO_PC(33)*x13 + x12;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2);
   const double x22 = EXO_PC(63)*q1dot + EXO_STATE(4);
   const double x23 = EXO_PC(39)*(-q1d_dot + q1dot) + EXO_PC(40)*(EXO_STATE(0) - q1d) + EXO_REF(4) - x22;
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3);
   const double x24 = EXO_PC(64)*q2dot + EXO_STATE(5);
   const double x25 = EXO_PC(41)*(-q2d_dot + q2dot) + EXO_PC(42)*(EXO_STATE(2) - q2d) + EXO_REF(5) - x24;
   const double x5 = EXO_PC(49);
   const double x6 = cos_q2*x5;
   const double Mc1_1 = EXO_PC(56) + 2*x6;
   const double Mc1_2 = x6 + EXO_PC(54);
   const double x14 = sin_q2*x5;
   const double cc_1 = EXO_PC(58)*sin_q2*x10 - x14*x9;
   const double x15 = EXO_PC(53)*sin_q1;
   const double x16 = EXO_PC(55)*sin_q1_m_q2;
   const double Gc_1 = EXO_PC(59)*x15 + EXO_PC(60)*x15 + x16;
   const double x29 = Gc_1 + Mc1_1*x23 + Mc1_2*x25 + cc_1;
   const double x30 = -G_1 - c_1 + x28 + x29;
   const double x21 = EXO_DIST_ON*(EXO_PC(11) - x17*x18 - x19*x20);
   const double x11 = q1dot*q1dot;
   const double c_2 = x11*x8;
   const double Mc2_2 = EXO_PC(57);
   const double cc_2 = x11*x14;
   const double x26 = x16 + Mc1_2*x23 + Mc2_2*x25 + cc_2;
   const double x27 = -x12 - c_2 + x21 + x26;
   const double M1_1 = EXO_PC(30) + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x27 + M2_2*x30);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x27 - M1_2*x30);
   EXO_DX(3) = M_x0_2;
   const double par14 = EXO_PC(61);
   EXO_DX(4) = par14*x22 + par14*x23;
   const double par15 = EXO_PC(62);
   EXO_DX(5) = par15*x24 + par15*x25;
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
   EXO_END
}

/* closed loop, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   state[6] (dx: its derivative): q1, q1dot, q2, q2dot, z1, z2 */
EXO_LOOP(do_full_state_paper_x)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(31), x1 = EXO_PC(6), cos_q2 = EXO_TRIG(3);
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + EXO_PC(28);
   const double friction_fc1 = EXO_PC(26), x29 = EXO_PC(23), plant_l1 = EXO_PC(13), cos_q1 = EXO_TRIG(1);
   const double sin_q1 = EXO_TRIG(0);
   const double x13 = plant_l1*sin_q1;
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x30 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x32 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12), sin_q2 = EXO_TRIG(2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x33 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x31 = cos_q1_m_q2*plant_l2;
   const double x36 = EXO_PC(10) + x30*(cos_q1*plant_l1 + x31) + x32*(x13 + x33);
   const double x8 = sin_q2*x1;
   const double q2dot = EXO_STATE(3);
   const double x9 = 2*q1dot*q2dot;
   const double x10 = q2dot*q2dot;
   const double c_1 = EXO_PC(32)*sin_q2*x10 - x8*x9;
   const double x12 = EXO_PC(29)*sin_q1_m_q2;
   const double G_1 = EXO_PC(33)*x13 + EXO_PC(34)*sin_q1 + x12;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2);
   const double x17 = EXO_PC(63)*q1dot + EXO_STATE(4);
   const double x18 = EXO_PC(68)*(-q1d_dot + q1dot) + EXO_PC(69)*(EXO_STATE(0) - q1d) - EXO_REF(4) + x17;
   const double x19 = -x18;
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3);
   const double x20 = EXO_PC(64)*q2dot + EXO_STATE(5);
   const double x21 = EXO_PC(66)*(-q2d_dot + q2dot) + EXO_PC(67)*(EXO_STATE(2) - q2d) - EXO_REF(5) + x20;
   const double x22 = -x21;
   const double x5 = EXO_PC(49);
   const double x6 = cos_q2*x5;
   const double Mc1_1 = EXO_PC(56) + 2*x6;
   const double Mc1_2 = x6 + EXO_PC(54);
   const double x14 = sin_q2*x5;
   const double cc_1 = EXO_PC(58)*sin_q2*x10 - x14*x9;
   const double x15 = EXO_PC(53)*sin_q1;
   const double x16 = EXO_PC(55)*sin_q1_m_q2;
   const double Gc_1 = EXO_PC(59)*x15 + EXO_PC(60)*x15 + x16;
   const double x23 = Gc_1 + Mc1_1*x19 + Mc1_2*x22 + cc_1;
   const double x24 = fmin(fmax(x23, EXO_PC(36)), EXO_PC(38));
   const double x25 = -x24;
   const double x37 = -G_1 - c_1 + EXO_DIST_ON*x36 + EXO_PC(24)*q1dot - x25 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x29)
   ));
   const double friction_fc2 = EXO_PC(27);
   const double x34 = EXO_PC(11) - x30*x31 - x32*x33;
   const double x11 = q1dot*q1dot;
   const double c_2 = x11*x8;
   const double Mc2_2 = EXO_PC(57);
   const double cc_2 = x11*x14;
   const double x26 = x16 + Mc1_2*x19 + Mc2_2*x22 + cc_2;
   const double x27 = fmin(fmax(x26, EXO_PC(35)), EXO_PC(37));
   const double x28 = -x27;
   const double x35 = -x12 - c_2 + EXO_DIST_ON*x34 + EXO_PC(25)*q2dot - x28 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x29)
   ));
   const double M1_1 = EXO_PC(30) + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x35 + M2_2*x37);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x35 - M1_2*x37);
   EXO_DX(3) = M_x0_2;
   const double par15 = EXO_PC(61);
   const double excess1 = x23 + x25;
   const double excess2 = x26 + x28;
   const double Mc_det = Mc1_1*Mc2_2 - (Mc1_2*Mc1_2);
   const double Mc_idet = 1.0/Mc_det;
   const double Mc_x0_1 = Mc_idet*(Mc1_2*excess2 + excess1*EXO_PC(70));
   EXO_DX(4) = par15*x17 + par15*(Mc_x0_1 - x18);
   const double par16 = EXO_PC(62);
   const double Mc_x0_2 = Mc_idet*(-Mc1_1*excess2 + Mc1_2*excess1);
   EXO_DX(5) = par16*x20 + par16*(Mc_x0_2 - x21);
   if (out) {
      out[0] = x24;
      out[1] = x27;
      out[2] = EXO_DIST_ON*x36;
      out[3] = EXO_DIST_ON*x34;
      out[4] = x17;
      out[5] = x20;
      out[6] = Mc1_1*x17 + Mc1_2*x20;
      out[7] = Mc1_2*x17 + Mc2_2*x20;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
   EXO_END
}

/* closed loop, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   state[10] (dx: its derivative): q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2 */
EXO_LOOP(hgo_do_lagrangian)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_CARRY(4, 4, 5)
   EXO_CARRY(6, 6, 7)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2) && EXO_FIT(4) && EXO_FIT(6))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(9), par1 = EXO_PC(6), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double plant_q_R1_2 = cos_q2*par1 + EXO_PC(7) + sin_q2*EXO_PC(4);
   const double M1_2 = -plant_q_R1_2;
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(13);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x3 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x5 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x6 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x4 = cos_q1_m_q2*plant_l2;
   const double x19 = EXO_DIST_ON*(EXO_PC(10) + x3*(cos_q1*plant_l1 + x4) + x5*(plant_l1*sin_q1 + x6));
   const double plant_q_A1_2 = cos_q2*EXO_PC(5) + par1*sin_q2;
   const double q2dot = EXO_STATE(3);
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = EXO_PC(17);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(3) + EXO_PC(1)*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(2) + EXO_PC(0)*sin_q1) + plant_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2), what1 = EXO_STATE(5);
   const double x8 = -what1;
   const double x9 = -EXO_STATE(4);
   const double x10 = EXO_PC(63)*what1 + EXO_STATE(8);
   const double x11 = EXO_PC(68)*(-q1d_dot - x8) + EXO_PC(69)*(-q1d - x9) - EXO_REF(4) + x10;
   const double x12 = -x11;
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3), what2 = EXO_STATE(7);
   const double x1 = -what2;
   const double x13 = -EXO_STATE(6);
   const double x14 = EXO_PC(64)*what2 + EXO_STATE(9);
   const double x15 = EXO_PC(66)*(-q2d_dot - x1) + EXO_PC(67)*(-q2d - x13) - EXO_REF(5) + x14;
   const double x16 = -x15;
   const double cos_qhat2 = EXO_TRIG(7), sin_qhat2 = EXO_TRIG(6), par4 = EXO_PC(49);
   const double ctrl_qhat_R1_2 = cos_qhat2*par4 + EXO_PC(50) + sin_qhat2*EXO_PC(47);
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 + EXO_PC(51);
   const double ctrl_qhat_A1_2 = cos_qhat2*EXO_PC(48) + par4*sin_qhat2;
   const double ctrl_qhat_w2 = what1 + x1;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_csum2;
   const double cos_qhat1 = EXO_TRIG(5), sin_qhat1 = EXO_TRIG(4), ctrl_g = EXO_PC(53);
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*EXO_PC(46) + EXO_PC(44)*sin_qhat1_m_qhat2);
   const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*EXO_PC(45) + EXO_PC(43)*sin_qhat1) + ctrl_qhat_Gsum2;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   const double x20 = ctrl_qhat_Gsum1 + ctrl_qhat_R1_1*x12 + Mc1_2*x16 + ctrl_qhat_csum1;
   const double x21 = -plant_q_Gsum1 - plant_q_csum1 + x19 + x20;
   const double x7 = EXO_DIST_ON*(EXO_PC(11) - x3*x4 - x5*x6);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Mc2_2 = EXO_PC(52);
   const double cc_2 = -ctrl_qhat_csum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   const double x17 = Gc_2 + Mc1_2*x12 + Mc2_2*x16 + cc_2;
   const double x18 = -G_2 - c_2 + x17 + x7;
   const double plant_q_R1_1 = EXO_PC(8) + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x18 + M2_2*x21);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x18 - M1_2*x21);
   EXO_DX(3) = M_x0_2;
   const double x22 = -EXO_STATE(0) - x9;
   EXO_DX(4) = EXO_PC(71)*x22 - x8;
   const double hgo_uses_tauhat = EXO_PC(75);
   EXO_DX(5) = hgo_uses_tauhat*x10 + EXO_PC(72)*x22 - x11;
   const double x23 = -EXO_STATE(2) - x13;
   EXO_DX(6) = EXO_PC(73)*x23 - x1;
   EXO_DX(7) = hgo_uses_tauhat*x14 + EXO_PC(74)*x23 - x15;
   const double par10 = EXO_PC(61);
   EXO_DX(8) = par10*x10 + par10*x12;
   const double par11 = EXO_PC(62);
   EXO_DX(9) = par11*x14 + par11*x16;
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
   EXO_END
}

/* closed loop, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   state[10] (dx: its derivative): q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2 */
EXO_LOOP(hgo_do_lagrangian_x)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_CARRY(4, 4, 5)
   EXO_CARRY(6, 6, 7)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2) && EXO_FIT(4) && EXO_FIT(6))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(9), par1 = EXO_PC(6), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double plant_q_R1_2 = cos_q2*par1 + EXO_PC(7) + sin_q2*EXO_PC(4);
   const double M1_2 = -plant_q_R1_2;
   const double friction_fc1 = EXO_PC(26), x18 = EXO_PC(23), plant_l1 = EXO_PC(13), cos_q1 = EXO_TRIG(1);
   const double sin_q1 = EXO_TRIG(0);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x19 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x21 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x22 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x20 = cos_q1_m_q2*plant_l2;
   const double x25 = EXO_PC(10) + x19*(cos_q1*plant_l1 + x20) + x21*(plant_l1*sin_q1 + x22);
   const double plant_q_A1_2 = cos_q2*EXO_PC(5) + par1*sin_q2;
   const double q2dot = EXO_STATE(3);
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = EXO_PC(17);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(3) + EXO_PC(1)*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(2) + EXO_PC(0)*sin_q1) + plant_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2), what1 = EXO_STATE(5);
   const double x3 = -what1;
   const double x4 = -EXO_STATE(4);
   const double x5 = EXO_PC(63)*what1 + EXO_STATE(8);
   const double x6 = EXO_PC(68)*(-q1d_dot - x3) + EXO_PC(69)*(-q1d - x4) - EXO_REF(4) + x5;
   const double x7 = -x6;
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3), what2 = EXO_STATE(7);
   const double x1 = -what2;
   const double x8 = -EXO_STATE(6);
   const double x9 = EXO_PC(64)*what2 + EXO_STATE(9);
   const double x10 = EXO_PC(66)*(-q2d_dot - x1) + EXO_PC(67)*(-q2d - x8) - EXO_REF(5) + x9;
   const double x11 = -x10;
   const double cos_qhat2 = EXO_TRIG(7), sin_qhat2 = EXO_TRIG(6), par4 = EXO_PC(49);
   const double ctrl_qhat_R1_2 = cos_qhat2*par4 + EXO_PC(50) + sin_qhat2*EXO_PC(47);
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 + EXO_PC(51);
   const double ctrl_qhat_A1_2 = cos_qhat2*EXO_PC(48) + par4*sin_qhat2;
   const double ctrl_qhat_w2 = what1 + x1;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_csum2;
   const double cos_qhat1 = EXO_TRIG(5), sin_qhat1 = EXO_TRIG(4), ctrl_g = EXO_PC(53);
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*EXO_PC(46) + EXO_PC(44)*sin_qhat1_m_qhat2);
   const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*EXO_PC(45) + EXO_PC(43)*sin_qhat1) + ctrl_qhat_Gsum2;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   const double x12 = ctrl_qhat_Gsum1 + ctrl_qhat_R1_1*x7 + Mc1_2*x11 + ctrl_qhat_csum1;
   const double x13 = fmin(fmax(x12, EXO_PC(36)), EXO_PC(38));
   const double x14 = -x13;
   const double x26 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x25 + EXO_PC(24)*q1dot - x14 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x18)
   ));
   const double friction_fc2 = EXO_PC(27);
   const double x23 = EXO_PC(11) - x19*x20 - x21*x22;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Mc2_2 = EXO_PC(52);
   const double cc_2 = -ctrl_qhat_csum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   const double x15 = Gc_2 + Mc1_2*x7 + Mc2_2*x11 + cc_2;
   const double x16 = fmin(fmax(x15, EXO_PC(35)), EXO_PC(37));
   const double x17 = -x16;
   const double x24 = -G_2 - c_2 + EXO_DIST_ON*x23 + EXO_PC(25)*q2dot - x17 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x18)
   ));
   const double plant_q_R1_1 = EXO_PC(8) + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x24 + M2_2*x26);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x24 - M1_2*x26);
   EXO_DX(3) = M_x0_2;
   const double x29 = -EXO_STATE(0) - x4;
   EXO_DX(4) = EXO_PC(71)*x29 - x3;
   const double hgo_uses_tauhat = EXO_PC(75);
   const double excess1 = x12 + x14;
   const double excess2 = x15 + x17;
   const double Mc_det = ctrl_qhat_R1_1*Mc2_2 - (Mc1_2*Mc1_2);
   const double Mc_idet = 1.0/Mc_det;
   const double x27 = Mc_idet*(Mc1_2*excess2 + excess1*EXO_PC(65));
   EXO_DX(5) = x27 + hgo_uses_tauhat*x5 + EXO_PC(72)*x29 - x6;
   const double x30 = -EXO_STATE(2) - x8;
   EXO_DX(6) = EXO_PC(73)*x30 - x1;
   const double x28 = Mc_idet*(-ctrl_qhat_R1_1*excess2 + Mc1_2*excess1);
   EXO_DX(7) = x28 + hgo_uses_tauhat*x9 + EXO_PC(74)*x30 - x10;
   const double par15 = EXO_PC(61);
   EXO_DX(8) = par15*x5 + par15*(x27 - x6);
   const double par16 = EXO_PC(62);
   EXO_DX(9) = par16*x9 + par16*(x28 - x10);
   if (out) {
      out[0] = x13;
      out[1] = x16;
      out[2] = EXO_DIST_ON*x25;
      out[3] = EXO_DIST_ON*x23;
      out[4] = x5;
      out[5] = x9;
      out[6] = ctrl_qhat_R1_1*x5 + Mc1_2*x9;
      out[7] = Mc1_2*x5 + Mc2_2*x9;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
   EXO_END
}

/* closed loop, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   state[10] (dx: its derivative): q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2 */
EXO_LOOP(hgo_do_paper)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_CARRY(4, 4, 5)
   EXO_CARRY(6, 6, 7)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2) && EXO_FIT(4) && EXO_FIT(6))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(31), x1 = EXO_PC(6), cos_q2 = EXO_TRIG(3);
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + EXO_PC(28);
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(13);
   const double x10 = plant_l1*sin_q1;
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x14 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x16 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12), sin_q2 = EXO_TRIG(2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x17 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x15 = cos_q1_m_q2*plant_l2;
   const double x31 = EXO_DIST_ON*(EXO_PC(10) + x14*(cos_q1*plant_l1 + x15) + x16*(x10 + x17));
   const double q2dot = EXO_STATE(3);
   const double x8 = sin_q2*x1;
   const double c_1 = EXO_PC(32)*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
   const double x9 = EXO_PC(29)*sin_q1_m_q2;
   const double G_1 = EXO_PC(33)*x10 + EXO_PC(34)*sin_q1 + x9;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2), what1 = EXO_STATE(5);
   const double x19 = -what1;
   const double x20 = -EXO_STATE(4);
   const double x21 = EXO_PC(63)*what1 + EXO_STATE(8);
   const double x22 = EXO_PC(68)*(-q1d_dot - x19) + EXO_PC(69)*(-q1d - x20) - EXO_REF(4) + x21;
   const double x23 = -x22;
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3), what2 = EXO_STATE(7);
   const double x24 = -what2;
   const double x25 = -EXO_STATE(6);
   const double x26 = EXO_PC(64)*what2 + EXO_STATE(9);
   const double x27 = EXO_PC(66)*(-q2d_dot - x24) + EXO_PC(67)*(-q2d - x25) - EXO_REF(5) + x26;
   const double x28 = -x27;
   const double cos_qhat2 = EXO_TRIG(7), x5 = EXO_PC(49);
   const double x6 = cos_qhat2*x5;
   const double Mc1_1 = EXO_PC(56) + 2*x6;
   const double Mc1_2 = x6 + EXO_PC(54);
   const double sin_qhat2 = EXO_TRIG(6);
   const double x11 = sin_qhat2*x5;
   const double cc_1 = EXO_PC(58)*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
   const double sin_qhat1 = EXO_TRIG(4);
   const double x12 = EXO_PC(53)*sin_qhat1;
   const double sin_qhat1_m_qhat2 = -EXO_TRIG(5)*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double x13 = EXO_PC(55)*sin_qhat1_m_qhat2;
   const double Gc_1 = EXO_PC(59)*x12 + EXO_PC(60)*x12 + x13;
   const double x32 = Gc_1 + Mc1_1*x23 + Mc1_2*x28 + cc_1;
   const double x33 = -G_1 - c_1 + x31 + x32;
   const double x18 = EXO_DIST_ON*(EXO_PC(11) - x14*x15 - x16*x17);
   const double c_2 = x8*(q1dot*q1dot);
   const double Mc2_2 = EXO_PC(57);
   const double cc_2 = x11*(what1*what1);
   const double x29 = x13 + Mc1_2*x23 + Mc2_2*x28 + cc_2;
   const double x30 = -x9 - c_2 + x18 + x29;
   const double M1_1 = EXO_PC(30) + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x30 + M2_2*x33);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x30 - M1_2*x33);
   EXO_DX(3) = M_x0_2;
   const double x34 = -EXO_STATE(0) - x20;
   EXO_DX(4) = EXO_PC(71)*x34 - x19;
   const double hgo_uses_tauhat = EXO_PC(75);
   EXO_DX(5) = hgo_uses_tauhat*x21 + EXO_PC(72)*x34 - x22;
   const double x35 = -EXO_STATE(2) - x25;
   EXO_DX(6) = EXO_PC(73)*x35 - x24;
   EXO_DX(7) = hgo_uses_tauhat*x26 + EXO_PC(74)*x35 - x27;
   const double par14 = EXO_PC(61);
   EXO_DX(8) = par14*x21 + par14*x23;
   const double par15 = EXO_PC(62);
   EXO_DX(9) = par15*x26 + par15*x28;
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
   EXO_END
}

/* closed loop, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   state[10] (dx: its derivative): q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, z1, z2 */
EXO_LOOP(hgo_do_paper_x)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_CARRY(4, 4, 5)
   EXO_CARRY(6, 6, 7)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2) && EXO_FIT(4) && EXO_FIT(6))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(31), x1 = EXO_PC(6), cos_q2 = EXO_TRIG(3);
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + EXO_PC(28);
   const double friction_fc1 = EXO_PC(26), x30 = EXO_PC(23), plant_l1 = EXO_PC(13), cos_q1 = EXO_TRIG(1);
   const double sin_q1 = EXO_TRIG(0);
   const double x10 = plant_l1*sin_q1;
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x31 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x33 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12), sin_q2 = EXO_TRIG(2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x34 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x32 = cos_q1_m_q2*plant_l2;
   const double x37 = EXO_PC(10) + x31*(cos_q1*plant_l1 + x32) + x33*(x10 + x34);
   const double q2dot = EXO_STATE(3);
   const double x8 = sin_q2*x1;
   const double c_1 = EXO_PC(32)*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
   const double x9 = EXO_PC(29)*sin_q1_m_q2;
   const double G_1 = EXO_PC(33)*x10 + EXO_PC(34)*sin_q1 + x9;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2), what1 = EXO_STATE(5);
   const double x14 = -what1;
   const double x15 = -EXO_STATE(4);
   const double x16 = EXO_PC(63)*what1 + EXO_STATE(8);
   const double x17 = EXO_PC(68)*(-q1d_dot - x14) + EXO_PC(69)*(-q1d - x15) - EXO_REF(4) + x16;
   const double x18 = -x17;
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3), what2 = EXO_STATE(7);
   const double x19 = -what2;
   const double x20 = -EXO_STATE(6);
   const double x21 = EXO_PC(64)*what2 + EXO_STATE(9);
   const double x22 = EXO_PC(66)*(-q2d_dot - x19) + EXO_PC(67)*(-q2d - x20) - EXO_REF(5) + x21;
   const double x23 = -x22;
   const double cos_qhat2 = EXO_TRIG(7), x5 = EXO_PC(49);
   const double x6 = cos_qhat2*x5;
   const double Mc1_1 = EXO_PC(56) + 2*x6;
   const double Mc1_2 = x6 + EXO_PC(54);
   const double sin_qhat2 = EXO_TRIG(6);
   const double x11 = sin_qhat2*x5;
   const double cc_1 = EXO_PC(58)*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
   const double sin_qhat1 = EXO_TRIG(4);
   const double x12 = EXO_PC(53)*sin_qhat1;
   const double sin_qhat1_m_qhat2 = -EXO_TRIG(5)*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double x13 = EXO_PC(55)*sin_qhat1_m_qhat2;
   const double Gc_1 = EXO_PC(59)*x12 + EXO_PC(60)*x12 + x13;
   const double x24 = Gc_1 + Mc1_1*x18 + Mc1_2*x23 + cc_1;
   const double x25 = fmin(fmax(x24, EXO_PC(36)), EXO_PC(38));
   const double x26 = -x25;
   const double x38 = -G_1 - c_1 + EXO_DIST_ON*x37 + EXO_PC(24)*q1dot - x26 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x30)
   ));
   const double friction_fc2 = EXO_PC(27);
   const double x35 = EXO_PC(11) - x31*x32 - x33*x34;
   const double c_2 = x8*(q1dot*q1dot);
   const double Mc2_2 = EXO_PC(57);
   const double cc_2 = x11*(what1*what1);
   const double x27 = x13 + Mc1_2*x18 + Mc2_2*x23 + cc_2;
   const double x28 = fmin(fmax(x27, EXO_PC(35)), EXO_PC(37));
   const double x29 = -x28;
   const double x36 = -x9 - c_2 + EXO_DIST_ON*x35 + EXO_PC(25)*q2dot - x29 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x30)
   ));
   const double M1_1 = EXO_PC(30) + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(-M1_2*x36 + M2_2*x38);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x36 - M1_2*x38);
   EXO_DX(3) = M_x0_2;
   const double x41 = -EXO_STATE(0) - x15;
   EXO_DX(4) = EXO_PC(71)*x41 - x14;
   const double hgo_uses_tauhat = EXO_PC(75);
   const double excess1 = x24 + x26;
   const double excess2 = x27 + x29;
   const double Mc_det = Mc1_1*Mc2_2 - (Mc1_2*Mc1_2);
   const double Mc_idet = 1.0/Mc_det;
   const double x39 = Mc_idet*(Mc1_2*excess2 + excess1*EXO_PC(70));
   EXO_DX(5) = x39 + hgo_uses_tauhat*x16 + EXO_PC(72)*x41 - x17;
   const double x42 = -EXO_STATE(2) - x20;
   EXO_DX(6) = EXO_PC(73)*x42 - x19;
   const double x40 = Mc_idet*(-Mc1_1*excess2 + Mc1_2*excess1);
   EXO_DX(7) = x40 + hgo_uses_tauhat*x21 + EXO_PC(74)*x42 - x22;
   const double par19 = EXO_PC(61);
   EXO_DX(8) = par19*x16 + par19*(x39 - x17);
   const double par20 = EXO_PC(62);
   EXO_DX(9) = par20*x21 + par20*(x40 - x22);
   if (out) {
      out[0] = x25;
      out[1] = x28;
      out[2] = EXO_DIST_ON*x37;
      out[3] = EXO_DIST_ON*x35;
      out[4] = x16;
      out[5] = x21;
      out[6] = Mc1_1*x16 + Mc1_2*x21;
      out[7] = Mc1_2*x16 + Mc2_2*x21;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
   EXO_END
}

/* closed loop, beyond the paper: momentum DO, full state
 *   state[6] (dx: its derivative): q1, q1dot, q2, q2dot, xi1, xi2 */
EXO_LOOP(do_full_state_momentum_lagrangian)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(9), par5 = EXO_PC(6), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double plant_q_R1_2 = cos_q2*par5 + EXO_PC(7) + sin_q2*EXO_PC(4);
   const double M1_2 = -plant_q_R1_2;
   const double plant_q_R1_1 = EXO_PC(8) + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(13);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x9 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x11 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x12 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x10 = cos_q1_m_q2*plant_l2;
   const double x19 = EXO_DIST_ON*(EXO_PC(10) + x11*(plant_l1*sin_q1 + x12) + x9*(cos_q1*plant_l1 + x10));
   const double plant_q_A1_2 = cos_q2*EXO_PC(5) + par5*sin_q2;
   const double q2dot = EXO_STATE(3);
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double x3 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*x3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = EXO_PC(17);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(3) + EXO_PC(1)*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(2) + EXO_PC(0)*sin_q1) + plant_q_Gsum2;
   const double ctrl_g = EXO_PC(53);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*EXO_PC(46) + EXO_PC(44)*sin_q1_m_q2);
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*EXO_PC(45) + EXO_PC(43)*sin_q1) + ctrl_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2);
   const double x14 = EXO_PC(39)*(-q1d_dot + q1dot) + EXO_PC(40)*(EXO_STATE(0) - q1d) + EXO_REF(4);
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3);
   const double x15 = EXO_PC(41)*(-q2d_dot - x0) + EXO_PC(42)*(EXO_STATE(2) - q2d) + EXO_REF(5);
   const double par8 = EXO_PC(49);
   const double ctrl_q_R1_2 = cos_q2*par8 + EXO_PC(50) + sin_q2*EXO_PC(47);
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 + EXO_PC(51);
   const double ctrl_q_A1_2 = cos_q2*EXO_PC(48) + par8*sin_q2;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x7 = EXO_PC(63)*(ctrl_q_R1_1*q1dot + Mc1_2*q2dot - EXO_STATE(4));
   const double x20 = ctrl_q_R1_1*x14 + Mc1_2*x15 + ctrl_q_csum1 - x7;
   const double x21 = ctrl_q_Gsum1 + x20;
   const double x22 = -plant_q_Gsum1 - plant_q_csum1 + x19 + x21;
   const double x13 = EXO_DIST_ON*(EXO_PC(11) - x10*x9 - x11*x12);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double Mc2_2 = EXO_PC(52);
   const double x8 = EXO_PC(64)*(Mc1_2*q1dot + Mc2_2*q2dot - EXO_STATE(5));
   const double cc_2 = -ctrl_q_csum2;
   const double x16 = Mc1_2*x14 + Mc2_2*x15 + cc_2 - x8;
   const double x17 = Gc_2 + x16;
   const double x18 = -G_2 - c_2 + x13 + x17;
   const double M_x0_1 = M_idet*(-M1_2*x18 + M2_2*x22);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x18 - M1_2*x22);
   EXO_DX(3) = M_x0_2;
   const double x5 = ctrl_q_A1_2*x1*q1dot;
   const double x6 = -x5;
   const double ctrl_q_tsum1 = -x5 - x6;
   EXO_DX(4) = ctrl_q_tsum1 + x20 + x7;
   EXO_DX(5) = x16 + x6 + x8;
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
   EXO_END
}

/* closed loop, with plant friction and actuator limit, beyond the paper: momentum DO, full state
 *   state[6] (dx: its derivative): q1, q1dot, q2, q2dot, xi1, xi2 */
EXO_LOOP(do_full_state_momentum_lagrangian_x)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(9), par5 = EXO_PC(6), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double plant_q_R1_2 = cos_q2*par5 + EXO_PC(7) + sin_q2*EXO_PC(4);
   const double M1_2 = -plant_q_R1_2;
   const double plant_q_R1_1 = EXO_PC(8) + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double friction_fc1 = EXO_PC(26), x19 = EXO_PC(23), plant_l1 = EXO_PC(13), cos_q1 = EXO_TRIG(1);
   const double sin_q1 = EXO_TRIG(0);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x20 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x22 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x23 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x21 = cos_q1_m_q2*plant_l2;
   const double x26 = EXO_PC(10) + x20*(cos_q1*plant_l1 + x21) + x22*(plant_l1*sin_q1 + x23);
   const double plant_q_A1_2 = cos_q2*EXO_PC(5) + par5*sin_q2;
   const double q2dot = EXO_STATE(3);
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double x3 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*x3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = EXO_PC(17);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(3) + EXO_PC(1)*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(2) + EXO_PC(0)*sin_q1) + plant_q_Gsum2;
   const double ctrl_g = EXO_PC(53);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*EXO_PC(46) + EXO_PC(44)*sin_q1_m_q2);
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*EXO_PC(45) + EXO_PC(43)*sin_q1) + ctrl_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2);
   const double x8 = EXO_PC(39)*(-q1d_dot + q1dot) + EXO_PC(40)*(EXO_STATE(0) - q1d) + EXO_REF(4);
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3);
   const double x9 = EXO_PC(41)*(-q2d_dot - x0) + EXO_PC(42)*(EXO_STATE(2) - q2d) + EXO_REF(5);
   const double par8 = EXO_PC(49);
   const double ctrl_q_R1_2 = cos_q2*par8 + EXO_PC(50) + sin_q2*EXO_PC(47);
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 + EXO_PC(51);
   const double ctrl_q_A1_2 = cos_q2*EXO_PC(48) + par8*sin_q2;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x7 = EXO_PC(63)*(ctrl_q_R1_1*q1dot + Mc1_2*q2dot - EXO_STATE(4));
   const double x10 = ctrl_q_R1_1*x8 + Mc1_2*x9 + ctrl_q_csum1 - x7;
   const double x11 = ctrl_q_Gsum1 + x10;
   const double x12 = fmin(fmax(x11, EXO_PC(36)), EXO_PC(38));
   const double x13 = -x12;
   const double x27 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x26 + EXO_PC(24)*q1dot - x13 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x19)
   ));
   const double friction_fc2 = EXO_PC(27);
   const double x24 = EXO_PC(11) - x20*x21 - x22*x23;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double Mc2_2 = EXO_PC(52);
   const double x14 = EXO_PC(64)*(Mc1_2*q1dot + Mc2_2*q2dot - EXO_STATE(5));
   const double cc_2 = -ctrl_q_csum2;
   const double x15 = Mc1_2*x8 + Mc2_2*x9 + cc_2 - x14;
   const double x16 = Gc_2 + x15;
   const double x17 = fmin(fmax(x16, EXO_PC(35)), EXO_PC(37));
   const double x18 = -x17;
   const double x25 = -G_2 - c_2 + EXO_DIST_ON*x24 + EXO_PC(25)*q2dot - x18 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x19)
   ));
   const double M_x0_1 = M_idet*(-M1_2*x25 + M2_2*x27);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x25 - M1_2*x27);
   EXO_DX(3) = M_x0_2;
   const double x5 = ctrl_q_A1_2*x1*q1dot;
   const double x6 = -x5;
   const double ctrl_q_tsum1 = -x5 - x6;
   const double excess1 = x11 + x13;
   EXO_DX(4) = ctrl_q_tsum1 - excess1 + x10 + x7;
   const double excess2 = x16 + x18;
   EXO_DX(5) = -excess2 + x14 + x15 + x6;
   if (out) {
      out[0] = x12;
      out[1] = x17;
      out[2] = EXO_DIST_ON*x26;
      out[3] = EXO_DIST_ON*x24;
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
   EXO_END
}

/* closed loop, beyond the paper: momentum DO, full state
 *   state[6] (dx: its derivative): q1, q1dot, q2, q2dot, xi1, xi2 */
EXO_LOOP(do_full_state_momentum_paper)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(31), x1 = EXO_PC(6), cos_q2 = EXO_TRIG(3);
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + EXO_PC(28);
   const double M1_1 = EXO_PC(30) + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(13);
   const double x13 = plant_l1*sin_q1;
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x19 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x21 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12), sin_q2 = EXO_TRIG(2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x22 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x20 = cos_q1_m_q2*plant_l2;
   const double x29 = EXO_DIST_ON*(EXO_PC(10) + x19*(cos_q1*plant_l1 + x20) + x21*(x13 + x22));
   const double q2dot = EXO_STATE(3);
   const double x8 = sin_q2*x1;
   const double x9 = 2*q1dot;
   const double x10 = q2dot*q2dot;
   const double c_1 = EXO_PC(32)*sin_q2*x10 - q2dot*x8*x9;
   const double x12 = EXO_PC(29)*sin_q1_m_q2;
   const double G_1 = EXO_PC(34)*sin_q1 + EXO_PC(33)*x13 + x12;
   const double x15 = EXO_PC(53)*sin_q1;
   const double x16 = EXO_PC(55)*sin_q1_m_q2;
   const double Gc_1 = EXO_PC(59)*x15 + EXO_PC(60)*x15 + x16;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2);
   const double x24 = EXO_PC(39)*(-q1d_dot + q1dot) + EXO_PC(40)*(EXO_STATE(0) - q1d) + EXO_REF(4);
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3);
   const double x25 = EXO_PC(41)*(-q2d_dot + q2dot) + EXO_PC(42)*(EXO_STATE(2) - q2d) + EXO_REF(5);
   const double x5 = EXO_PC(49);
   const double x6 = cos_q2*x5;
   const double Mc1_1 = EXO_PC(56) + 2*x6;
   const double Mc1_2 = x6 + EXO_PC(54);
   const double x17 = EXO_PC(63)*(Mc1_1*q1dot + Mc1_2*q2dot - EXO_STATE(4));
   const double par11 = EXO_PC(58);
   const double x14 = sin_q2*x5;
   const double cc_1 = par11*sin_q2*x10 - q2dot*x14*x9;
   const double x30 = Mc1_1*x24 + Mc1_2*x25 + cc_1 - x17;
   const double x31 = Gc_1 + x30;
   const double x32 = -G_1 - c_1 + x29 + x31;
   const double x23 = EXO_DIST_ON*(EXO_PC(11) - x19*x20 - x21*x22);
   const double x11 = q1dot*q1dot;
   const double c_2 = x11*x8;
   const double Mc2_2 = EXO_PC(57);
   const double x18 = EXO_PC(64)*(Mc1_2*q1dot + Mc2_2*q2dot - EXO_STATE(5));
   const double cc_2 = x11*x14;
   const double x26 = Mc1_2*x24 + Mc2_2*x25 + cc_2 - x18;
   const double x27 = x16 + x26;
   const double x28 = -x12 - c_2 + x23 + x27;
   const double M_x0_1 = M_idet*(-M1_2*x28 + M2_2*x32);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x28 - M1_2*x32);
   EXO_DX(3) = M_x0_2;
   EXO_DX(4) = x17 + x30;
   EXO_DX(5) = q1dot*(par11*q2dot*sin_q2 - q1dot*x14) + x18 + x26;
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
   EXO_END
}

/* closed loop, with plant friction and actuator limit, beyond the paper: momentum DO, full state
 *   state[6] (dx: its derivative): q1, q1dot, q2, q2dot, xi1, xi2 */
EXO_LOOP(do_full_state_momentum_paper_x)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(31), x1 = EXO_PC(6), cos_q2 = EXO_TRIG(3);
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + EXO_PC(28);
   const double M1_1 = EXO_PC(30) + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double friction_fc1 = EXO_PC(26), x29 = EXO_PC(23), plant_l1 = EXO_PC(13), cos_q1 = EXO_TRIG(1);
   const double sin_q1 = EXO_TRIG(0);
   const double x13 = plant_l1*sin_q1;
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x30 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x32 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12), sin_q2 = EXO_TRIG(2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x33 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x31 = cos_q1_m_q2*plant_l2;
   const double x36 = EXO_PC(10) + x30*(cos_q1*plant_l1 + x31) + x32*(x13 + x33);
   const double q2dot = EXO_STATE(3);
   const double x8 = sin_q2*x1;
   const double x9 = 2*q1dot;
   const double x10 = q2dot*q2dot;
   const double c_1 = EXO_PC(32)*sin_q2*x10 - q2dot*x8*x9;
   const double x12 = EXO_PC(29)*sin_q1_m_q2;
   const double G_1 = EXO_PC(34)*sin_q1 + EXO_PC(33)*x13 + x12;
   const double x15 = EXO_PC(53)*sin_q1;
   const double x16 = EXO_PC(55)*sin_q1_m_q2;
   const double Gc_1 = EXO_PC(59)*x15 + EXO_PC(60)*x15 + x16;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2);
   const double x18 = EXO_PC(39)*(-q1d_dot + q1dot) + EXO_PC(40)*(EXO_STATE(0) - q1d) + EXO_REF(4);
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3);
   const double x19 = EXO_PC(41)*(-q2d_dot + q2dot) + EXO_PC(42)*(EXO_STATE(2) - q2d) + EXO_REF(5);
   const double x5 = EXO_PC(49);
   const double x6 = cos_q2*x5;
   const double Mc1_1 = EXO_PC(56) + 2*x6;
   const double Mc1_2 = x6 + EXO_PC(54);
   const double x17 = EXO_PC(63)*(Mc1_1*q1dot + Mc1_2*q2dot - EXO_STATE(4));
   const double par11 = EXO_PC(58);
   const double x14 = sin_q2*x5;
   const double cc_1 = par11*sin_q2*x10 - q2dot*x14*x9;
   const double x20 = Mc1_1*x18 + Mc1_2*x19 + cc_1 - x17;
   const double x21 = Gc_1 + x20;
   const double x22 = fmin(fmax(x21, EXO_PC(36)), EXO_PC(38));
   const double x23 = -x22;
   const double x37 = -G_1 - c_1 + EXO_DIST_ON*x36 + EXO_PC(24)*q1dot - x23 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x29)
   ));
   const double friction_fc2 = EXO_PC(27);
   const double x34 = EXO_PC(11) - x30*x31 - x32*x33;
   const double x11 = q1dot*q1dot;
   const double c_2 = x11*x8;
   const double Mc2_2 = EXO_PC(57);
   const double x24 = EXO_PC(64)*(Mc1_2*q1dot + Mc2_2*q2dot - EXO_STATE(5));
   const double cc_2 = x11*x14;
   const double x25 = Mc1_2*x18 + Mc2_2*x19 + cc_2 - x24;
   const double x26 = x16 + x25;
   const double x27 = fmin(fmax(x26, EXO_PC(35)), EXO_PC(37));
   const double x28 = -x27;
   const double x35 = -x12 - c_2 + EXO_DIST_ON*x34 + EXO_PC(25)*q2dot - x28 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x29)
   ));
   const double M_x0_1 = M_idet*(-M1_2*x35 + M2_2*x37);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x35 - M1_2*x37);
   EXO_DX(3) = M_x0_2;
   const double excess1 = x21 + x23;
   EXO_DX(4) = -excess1 + x17 + x20;
   const double excess2 = x26 + x28;
   EXO_DX(5) = -excess2 + q1dot*(par11*q2dot*sin_q2 - q1dot*x14) + x24 + x25;
   if (out) {
      out[0] = x22;
      out[1] = x27;
      out[2] = EXO_DIST_ON*x36;
      out[3] = EXO_DIST_ON*x34;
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
   EXO_END
}

/* closed loop, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   state[10] (dx: its derivative): q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2 */
EXO_LOOP(hgo_do_momentum_lagrangian)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_CARRY(4, 4, 5)
   EXO_CARRY(6, 6, 7)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2) && EXO_FIT(4) && EXO_FIT(6))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(9), par1 = EXO_PC(6), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double plant_q_R1_2 = cos_q2*par1 + EXO_PC(7) + sin_q2*EXO_PC(4);
   const double M1_2 = -plant_q_R1_2;
   const double plant_q_R1_1 = EXO_PC(8) + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(13);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x9 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x11 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x12 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x10 = cos_q1_m_q2*plant_l2;
   const double x26 = EXO_DIST_ON*(EXO_PC(10) + x11*(plant_l1*sin_q1 + x12) + x9*(cos_q1*plant_l1 + x10));
   const double plant_q_A1_2 = cos_q2*EXO_PC(5) + par1*sin_q2;
   const double q2dot = EXO_STATE(3);
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = EXO_PC(17);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(3) + EXO_PC(1)*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(2) + EXO_PC(0)*sin_q1) + plant_q_Gsum2;
   const double cos_qhat1 = EXO_TRIG(5), sin_qhat1 = EXO_TRIG(4), cos_qhat2 = EXO_TRIG(7);
   const double sin_qhat2 = EXO_TRIG(6), ctrl_g = EXO_PC(53);
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*EXO_PC(46) + EXO_PC(44)*sin_qhat1_m_qhat2);
   const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*EXO_PC(45) + EXO_PC(43)*sin_qhat1) + ctrl_qhat_Gsum2;
   const double q1d_ddot = EXO_REF(4), q1d_dot = EXO_REF(2), what1 = EXO_STATE(5);
   const double x14 = -what1;
   const double x15 = EXO_PC(68)*(-q1d_dot - x14);
   const double q1d = EXO_REF(0);
   const double x16 = -EXO_STATE(4);
   const double x17 = EXO_PC(69)*(-q1d - x16);
   const double x18 = q1d_ddot - x15 - x17;
   const double q2d_ddot = EXO_REF(5), q2d_dot = EXO_REF(3), what2 = EXO_STATE(7);
   const double x1 = -what2;
   const double x19 = EXO_PC(66)*(-q2d_dot - x1);
   const double q2d = EXO_REF(1);
   const double x20 = -EXO_STATE(6);
   const double x21 = EXO_PC(67)*(-q2d - x20);
   const double x22 = q2d_ddot - x19 - x21;
   const double par4 = EXO_PC(49);
   const double ctrl_qhat_R1_2 = cos_qhat2*par4 + EXO_PC(50) + sin_qhat2*EXO_PC(47);
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 + EXO_PC(51);
   const double ctrl_qhat_A1_2 = cos_qhat2*EXO_PC(48) + par4*sin_qhat2;
   const double ctrl_qhat_w2 = what1 + x1;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_csum2;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   const double x5 = EXO_PC(63)*(ctrl_qhat_R1_1*what1 + Mc1_2*what2 - EXO_STATE(8));
   const double x27 = ctrl_qhat_R1_1*x18 + Mc1_2*x22 + ctrl_qhat_csum1 - x5;
   const double x28 = ctrl_qhat_Gsum1 + x27;
   const double x29 = -plant_q_Gsum1 - plant_q_csum1 + x26 + x28;
   const double x13 = EXO_DIST_ON*(EXO_PC(11) - x10*x9 - x11*x12);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   const double Mc2_2 = EXO_PC(52);
   const double x6 = EXO_PC(64)*(Mc1_2*what1 + Mc2_2*what2 - EXO_STATE(9));
   const double cc_2 = -ctrl_qhat_csum2;
   const double x23 = Mc1_2*x18 + Mc2_2*x22 + cc_2 - x6;
   const double x24 = Gc_2 + x23;
   const double x25 = -G_2 - c_2 + x13 + x24;
   const double M_x0_1 = M_idet*(-M1_2*x25 + M2_2*x29);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x25 - M1_2*x29);
   EXO_DX(3) = M_x0_2;
   const double x30 = -EXO_STATE(0) - x16;
   EXO_DX(4) = EXO_PC(71)*x30 - x14;
   const double hgo_uses_tauhat = EXO_PC(75);
   const double Mc_det = ctrl_qhat_R1_1*Mc2_2 - (Mc1_2*Mc1_2);
   const double Mc_idet = 1.0/Mc_det;
   const double x7 = Mc1_2*x6 + EXO_PC(65)*x5;
   const double Mc_x0_1 = -Mc_idet*x7;
   const double Mc_x1_1 = Mc_idet*x7;
   EXO_DX(5) = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + EXO_PC(72)*x30 + q1d_ddot - x15 - x17;
   const double x31 = -EXO_STATE(2) - x20;
   EXO_DX(6) = EXO_PC(73)*x31 - x1;
   const double x8 = ctrl_qhat_R1_1*x6 - Mc1_2*x5;
   const double Mc_x0_2 = Mc_idet*x8;
   const double Mc_x1_2 = -Mc_idet*x8;
   EXO_DX(7) = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + EXO_PC(74)*x31 + q2d_ddot - x19 - x21;
   const double x3 = ctrl_qhat_A1_2*ctrl_qhat_w2*what1;
   const double x4 = -x3;
   const double ctrl_qhat_tsum1 = -x3 - x4;
   EXO_DX(8) = ctrl_qhat_tsum1 + x27 + x5;
   EXO_DX(9) = x23 + x4 + x6;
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
   EXO_END
}

/* closed loop, with plant friction and actuator limit, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   state[10] (dx: its derivative): q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2 */
EXO_LOOP(hgo_do_momentum_lagrangian_x)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_CARRY(4, 4, 5)
   EXO_CARRY(6, 6, 7)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2) && EXO_FIT(4) && EXO_FIT(6))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(9), par1 = EXO_PC(6), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double plant_q_R1_2 = cos_q2*par1 + EXO_PC(7) + sin_q2*EXO_PC(4);
   const double M1_2 = -plant_q_R1_2;
   const double plant_q_R1_1 = EXO_PC(8) + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double friction_fc1 = EXO_PC(26), x24 = EXO_PC(23), plant_l1 = EXO_PC(13), cos_q1 = EXO_TRIG(1);
   const double sin_q1 = EXO_TRIG(0);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x25 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x27 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x28 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x26 = cos_q1_m_q2*plant_l2;
   const double x31 = EXO_PC(10) + x25*(cos_q1*plant_l1 + x26) + x27*(plant_l1*sin_q1 + x28);
   const double plant_q_A1_2 = cos_q2*EXO_PC(5) + par1*sin_q2;
   const double q2dot = EXO_STATE(3);
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = EXO_PC(17);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(3) + EXO_PC(1)*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(2) + EXO_PC(0)*sin_q1) + plant_q_Gsum2;
   const double cos_qhat1 = EXO_TRIG(5), sin_qhat1 = EXO_TRIG(4), cos_qhat2 = EXO_TRIG(7);
   const double sin_qhat2 = EXO_TRIG(6), ctrl_g = EXO_PC(53);
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*EXO_PC(46) + EXO_PC(44)*sin_qhat1_m_qhat2);
   const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*EXO_PC(45) + EXO_PC(43)*sin_qhat1) + ctrl_qhat_Gsum2;
   const double q1d_ddot = EXO_REF(4), q1d_dot = EXO_REF(2), what1 = EXO_STATE(5);
   const double x6 = -what1;
   const double x7 = EXO_PC(68)*(-q1d_dot - x6);
   const double q1d = EXO_REF(0);
   const double x8 = -EXO_STATE(4);
   const double x9 = EXO_PC(69)*(-q1d - x8);
   const double x10 = q1d_ddot - x7 - x9;
   const double q2d_ddot = EXO_REF(5), q2d_dot = EXO_REF(3), what2 = EXO_STATE(7);
   const double x1 = -what2;
   const double x11 = EXO_PC(66)*(-q2d_dot - x1);
   const double q2d = EXO_REF(1);
   const double x12 = -EXO_STATE(6);
   const double x13 = EXO_PC(67)*(-q2d - x12);
   const double x14 = q2d_ddot - x11 - x13;
   const double par4 = EXO_PC(49);
   const double ctrl_qhat_R1_2 = cos_qhat2*par4 + EXO_PC(50) + sin_qhat2*EXO_PC(47);
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 + EXO_PC(51);
   const double ctrl_qhat_A1_2 = cos_qhat2*EXO_PC(48) + par4*sin_qhat2;
   const double ctrl_qhat_w2 = what1 + x1;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_csum2;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   const double x5 = EXO_PC(63)*(ctrl_qhat_R1_1*what1 + Mc1_2*what2 - EXO_STATE(8));
   const double x15 = ctrl_qhat_R1_1*x10 + Mc1_2*x14 + ctrl_qhat_csum1 - x5;
   const double x16 = ctrl_qhat_Gsum1 + x15;
   const double x17 = fmin(fmax(x16, EXO_PC(36)), EXO_PC(38));
   const double x18 = -x17;
   const double x32 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x31 + EXO_PC(24)*q1dot - x18 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x24)
   ));
   const double friction_fc2 = EXO_PC(27);
   const double x29 = EXO_PC(11) - x25*x26 - x27*x28;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   const double Mc2_2 = EXO_PC(52);
   const double x19 = EXO_PC(64)*(Mc1_2*what1 + Mc2_2*what2 - EXO_STATE(9));
   const double cc_2 = -ctrl_qhat_csum2;
   const double x20 = Mc1_2*x10 + Mc2_2*x14 + cc_2 - x19;
   const double x21 = Gc_2 + x20;
   const double x22 = fmin(fmax(x21, EXO_PC(35)), EXO_PC(37));
   const double x23 = -x22;
   const double x30 = -G_2 - c_2 + EXO_DIST_ON*x29 + EXO_PC(25)*q2dot - x23 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x24)
   ));
   const double M_x0_1 = M_idet*(-M1_2*x30 + M2_2*x32);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(plant_q_R1_1*x30 - M1_2*x32);
   EXO_DX(3) = M_x0_2;
   const double x35 = -EXO_STATE(0) - x8;
   EXO_DX(4) = EXO_PC(71)*x35 - x6;
   const double hgo_uses_tauhat = EXO_PC(75);
   const double Mc_det = ctrl_qhat_R1_1*Mc2_2 - (Mc1_2*Mc1_2);
   const double Mc_idet = 1.0/Mc_det;
   const double Mc_x0_1 = Mc_idet*(-Mc1_2*x19 + Mc2_2*x5);
   const double excess1 = x16 + x18;
   const double x34 = -excess1 - x5;
   const double excess2 = x21 + x23;
   const double x33 = -excess2 - x19;
   const double Mc_x1_1 = Mc_idet*(-Mc1_2*x33 + Mc2_2*x34);
   EXO_DX(5) = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + EXO_PC(72)*x35 + q1d_ddot - x7 - x9;
   const double x36 = -EXO_STATE(2) - x12;
   EXO_DX(6) = EXO_PC(73)*x36 - x1;
   const double Mc_x0_2 = Mc_idet*(ctrl_qhat_R1_1*x19 - Mc1_2*x5);
   const double Mc_x1_2 = Mc_idet*(ctrl_qhat_R1_1*x33 - Mc1_2*x34);
   EXO_DX(7) = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + EXO_PC(74)*x36 + q2d_ddot - x11 - x13;
   const double x3 = ctrl_qhat_A1_2*ctrl_qhat_w2*what1;
   const double x4 = -x3;
   const double ctrl_qhat_tsum1 = -x3 - x4;
   EXO_DX(8) = ctrl_qhat_tsum1 - excess1 + x15 + x5;
   EXO_DX(9) = -excess2 + x19 + x20 + x4;
   if (out) {
      out[0] = x17;
      out[1] = x22;
      out[2] = EXO_DIST_ON*x31;
      out[3] = EXO_DIST_ON*x29;
      out[4] = Mc_x0_1;
      out[5] = Mc_x0_2;
      out[6] = x5;
      out[7] = x19;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
   EXO_END
}

/* closed loop, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   state[10] (dx: its derivative): q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2 */
EXO_LOOP(hgo_do_momentum_paper)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_CARRY(4, 4, 5)
   EXO_CARRY(6, 6, 7)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2) && EXO_FIT(4) && EXO_FIT(6))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(31), x1 = EXO_PC(6), cos_q2 = EXO_TRIG(3);
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + EXO_PC(28);
   const double M1_1 = EXO_PC(30) + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(13);
   const double x10 = plant_l1*sin_q1;
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x18 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x20 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12), sin_q2 = EXO_TRIG(2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x21 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x19 = cos_q1_m_q2*plant_l2;
   const double x36 = EXO_DIST_ON*(EXO_PC(10) + x18*(cos_q1*plant_l1 + x19) + x20*(x10 + x21));
   const double q2dot = EXO_STATE(3);
   const double x8 = sin_q2*x1;
   const double c_1 = EXO_PC(32)*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
   const double x9 = EXO_PC(29)*sin_q1_m_q2;
   const double G_1 = EXO_PC(33)*x10 + EXO_PC(34)*sin_q1 + x9;
   const double sin_qhat1 = EXO_TRIG(4);
   const double x12 = EXO_PC(53)*sin_qhat1;
   const double cos_qhat2 = EXO_TRIG(7), sin_qhat2 = EXO_TRIG(6);
   const double sin_qhat1_m_qhat2 = -EXO_TRIG(5)*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double x13 = EXO_PC(55)*sin_qhat1_m_qhat2;
   const double Gc_1 = EXO_PC(59)*x12 + EXO_PC(60)*x12 + x13;
   const double q1d_ddot = EXO_REF(4), q1d_dot = EXO_REF(2), what1 = EXO_STATE(5);
   const double x23 = -what1;
   const double x24 = EXO_PC(68)*(-q1d_dot - x23);
   const double q1d = EXO_REF(0);
   const double x25 = -EXO_STATE(4);
   const double x26 = EXO_PC(69)*(-q1d - x25);
   const double x27 = q1d_ddot - x24 - x26;
   const double q2d_ddot = EXO_REF(5), q2d_dot = EXO_REF(3), what2 = EXO_STATE(7);
   const double x28 = -what2;
   const double x29 = EXO_PC(66)*(-q2d_dot - x28);
   const double q2d = EXO_REF(1);
   const double x30 = -EXO_STATE(6);
   const double x31 = EXO_PC(67)*(-q2d - x30);
   const double x32 = q2d_ddot - x29 - x31;
   const double x5 = EXO_PC(49);
   const double x6 = cos_qhat2*x5;
   const double Mc1_1 = EXO_PC(56) + 2*x6;
   const double Mc1_2 = x6 + EXO_PC(54);
   const double x14 = EXO_PC(63)*(Mc1_1*what1 + Mc1_2*what2 - EXO_STATE(8));
   const double par7 = EXO_PC(58);
   const double x11 = sin_qhat2*x5;
   const double cc_1 = par7*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
   const double x37 = Mc1_1*x27 + Mc1_2*x32 + cc_1 - x14;
   const double x38 = Gc_1 + x37;
   const double x39 = -G_1 - c_1 + x36 + x38;
   const double x22 = EXO_DIST_ON*(EXO_PC(11) - x18*x19 - x20*x21);
   const double c_2 = x8*(q1dot*q1dot);
   const double Mc2_2 = EXO_PC(57);
   const double x15 = EXO_PC(64)*(Mc1_2*what1 + Mc2_2*what2 - EXO_STATE(9));
   const double cc_2 = x11*(what1*what1);
   const double x33 = Mc1_2*x27 + Mc2_2*x32 + cc_2 - x15;
   const double x34 = x13 + x33;
   const double x35 = -x9 - c_2 + x22 + x34;
   const double M_x0_1 = M_idet*(-M1_2*x35 + M2_2*x39);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x35 - M1_2*x39);
   EXO_DX(3) = M_x0_2;
   const double x40 = -EXO_STATE(0) - x25;
   EXO_DX(4) = EXO_PC(71)*x40 - x23;
   const double hgo_uses_tauhat = EXO_PC(75);
   const double Mc_det = Mc1_1*Mc2_2 - (Mc1_2*Mc1_2);
   const double Mc_idet = 1.0/Mc_det;
   const double x16 = Mc1_2*x15 + EXO_PC(70)*x14;
   const double Mc_x0_1 = -Mc_idet*x16;
   const double Mc_x1_1 = Mc_idet*x16;
   EXO_DX(5) = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + EXO_PC(72)*x40 + q1d_ddot - x24 - x26;
   const double x41 = -EXO_STATE(2) - x30;
   EXO_DX(6) = EXO_PC(73)*x41 - x28;
   const double x17 = Mc1_1*x15 - Mc1_2*x14;
   const double Mc_x0_2 = Mc_idet*x17;
   const double Mc_x1_2 = -Mc_idet*x17;
   EXO_DX(7) = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + EXO_PC(74)*x41 + q2d_ddot - x29 - x31;
   EXO_DX(8) = x14 + x37;
   EXO_DX(9) = what1*(par7*sin_qhat2*what2 - what1*x11) + x15 + x33;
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
   EXO_END
}

/* closed loop, with plant friction and actuator limit, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   state[10] (dx: its derivative): q1, q1dot, q2, q2dot, qhat1, what1, qhat2, what2, xi1, xi2 */
EXO_LOOP(hgo_do_momentum_paper_x)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_CARRY(4, 4, 5)
   EXO_CARRY(6, 6, 7)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2) && EXO_FIT(4) && EXO_FIT(6))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(31), x1 = EXO_PC(6), cos_q2 = EXO_TRIG(3);
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + EXO_PC(28);
   const double M1_1 = EXO_PC(30) + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double friction_fc1 = EXO_PC(26), x34 = EXO_PC(23), plant_l1 = EXO_PC(13), cos_q1 = EXO_TRIG(1);
   const double sin_q1 = EXO_TRIG(0);
   const double x10 = plant_l1*sin_q1;
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(19) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(20) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(21) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(22) * EXO_STATE(3));
   const double x35 = EXO_PC(16)*q1_del1 + EXO_PC(14)*q2_del1;
   const double x37 = EXO_PC(18)*q1_del2 + EXO_PC(15)*q2_del2;
   const double plant_l2 = EXO_PC(12), sin_q2 = EXO_TRIG(2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x38 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x36 = cos_q1_m_q2*plant_l2;
   const double x41 = EXO_PC(10) + x35*(cos_q1*plant_l1 + x36) + x37*(x10 + x38);
   const double q2dot = EXO_STATE(3);
   const double x8 = sin_q2*x1;
   const double c_1 = EXO_PC(32)*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
   const double x9 = EXO_PC(29)*sin_q1_m_q2;
   const double G_1 = EXO_PC(33)*x10 + EXO_PC(34)*sin_q1 + x9;
   const double sin_qhat1 = EXO_TRIG(4);
   const double x12 = EXO_PC(53)*sin_qhat1;
   const double cos_qhat2 = EXO_TRIG(7), sin_qhat2 = EXO_TRIG(6);
   const double sin_qhat1_m_qhat2 = -EXO_TRIG(5)*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double x13 = EXO_PC(55)*sin_qhat1_m_qhat2;
   const double Gc_1 = EXO_PC(59)*x12 + EXO_PC(60)*x12 + x13;
   const double q1d_ddot = EXO_REF(4), q1d_dot = EXO_REF(2), what1 = EXO_STATE(5);
   const double x15 = -what1;
   const double x16 = EXO_PC(68)*(-q1d_dot - x15);
   const double q1d = EXO_REF(0);
   const double x17 = -EXO_STATE(4);
   const double x18 = EXO_PC(69)*(-q1d - x17);
   const double x19 = q1d_ddot - x16 - x18;
   const double q2d_ddot = EXO_REF(5), q2d_dot = EXO_REF(3), what2 = EXO_STATE(7);
   const double x20 = -what2;
   const double x21 = EXO_PC(66)*(-q2d_dot - x20);
   const double q2d = EXO_REF(1);
   const double x22 = -EXO_STATE(6);
   const double x23 = EXO_PC(67)*(-q2d - x22);
   const double x24 = q2d_ddot - x21 - x23;
   const double x5 = EXO_PC(49);
   const double x6 = cos_qhat2*x5;
   const double Mc1_1 = EXO_PC(56) + 2*x6;
   const double Mc1_2 = x6 + EXO_PC(54);
   const double x14 = EXO_PC(63)*(Mc1_1*what1 + Mc1_2*what2 - EXO_STATE(8));
   const double par7 = EXO_PC(58);
   const double x11 = sin_qhat2*x5;
   const double cc_1 = par7*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
   const double x25 = Mc1_1*x19 + Mc1_2*x24 + cc_1 - x14;
   const double x26 = Gc_1 + x25;
   const double x27 = fmin(fmax(x26, EXO_PC(36)), EXO_PC(38));
   const double x28 = -x27;
   const double x42 = -G_1 - c_1 + EXO_DIST_ON*x41 + EXO_PC(24)*q1dot - x28 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x34)
   ));
   const double friction_fc2 = EXO_PC(27);
   const double x39 = EXO_PC(11) - x35*x36 - x37*x38;
   const double c_2 = x8*(q1dot*q1dot);
   const double Mc2_2 = EXO_PC(57);
   const double x29 = EXO_PC(64)*(Mc1_2*what1 + Mc2_2*what2 - EXO_STATE(9));
   const double cc_2 = x11*(what1*what1);
   const double x30 = Mc1_2*x19 + Mc2_2*x24 + cc_2 - x29;
   const double x31 = x13 + x30;
   const double x32 = fmin(fmax(x31, EXO_PC(35)), EXO_PC(37));
   const double x33 = -x32;
   const double x40 = -x9 - c_2 + EXO_DIST_ON*x39 + EXO_PC(25)*q2dot - x33 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x34)
   ));
   const double M_x0_1 = M_idet*(-M1_2*x40 + M2_2*x42);
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double M_x0_2 = M_idet*(M1_1*x40 - M1_2*x42);
   EXO_DX(3) = M_x0_2;
   const double x45 = -EXO_STATE(0) - x17;
   EXO_DX(4) = EXO_PC(71)*x45 - x15;
   const double hgo_uses_tauhat = EXO_PC(75);
   const double Mc_det = Mc1_1*Mc2_2 - (Mc1_2*Mc1_2);
   const double Mc_idet = 1.0/Mc_det;
   const double Mc_x0_1 = Mc_idet*(-Mc1_2*x29 + Mc2_2*x14);
   const double excess1 = x26 + x28;
   const double x44 = -excess1 - x14;
   const double excess2 = x31 + x33;
   const double x43 = -excess2 - x29;
   const double Mc_x1_1 = Mc_idet*(-Mc1_2*x43 + Mc2_2*x44);
   EXO_DX(5) = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + EXO_PC(72)*x45 + q1d_ddot - x16 - x18;
   const double x46 = -EXO_STATE(2) - x22;
   EXO_DX(6) = EXO_PC(73)*x46 - x20;
   const double Mc_x0_2 = Mc_idet*(Mc1_1*x29 - Mc1_2*x14);
   const double Mc_x1_2 = Mc_idet*(Mc1_1*x43 - Mc1_2*x44);
   EXO_DX(7) = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + EXO_PC(74)*x46 + q2d_ddot - x21 - x23;
   EXO_DX(8) = -excess1 + x14 + x25;
   EXO_DX(9) = -excess2 + what1*(par7*sin_qhat2*what2 - what1*x11) + x29 + x30;
   if (out) {
      out[0] = x27;
      out[1] = x32;
      out[2] = EXO_DIST_ON*x41;
      out[3] = EXO_DIST_ON*x39;
      out[4] = Mc_x0_1;
      out[5] = Mc_x0_2;
      out[6] = x14;
      out[7] = x29;
      out[8] = q1d;
      out[9] = q1d_dot;
      out[10] = q2d;
      out[11] = q2d_dot;
   }
   EXO_END
}
