/* Model exo2 (hip and knee, the paper's leg (Table 1)) of exo2.toml: the closed loops' bodies, included by the scalar kernels and the lanes.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
/* Every loop's optional outputs out[12] (NULL: not computed): tau1, tau2, tau_d1, tau_d2, tauhat1, tauhat2, tauhat_d1, tauhat_d2, q1d, q1d_dot, q2d, q2d_dot */

/* A body is the ideal loop's NAME and its extended twin's NAME_x (plant friction and actuator limit): the
 * includer includes this file twice, with EXO_X 0 and 1, and EXO_XSEL(ideal, extended) is the value of the
 * loop compiled (derive/kernels.py twin). */
#undef EXO_XSEL
#if EXO_X
#define EXO_XSEL(ideal, extended) (extended)
#else
#define EXO_XSEL(ideal, extended) (ideal)
#endif

#ifndef EXO_LANES_BODY
/* closed loop, the plant alone, tau = 0 (eq. 1); passive_lagrangian_x (EXO_X 1): with plant friction and actuator limit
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
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(18);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(25) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(26) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(27) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(28) * EXO_STATE(3));
   const double x1 = EXO_PC(21)*q1_del1 + EXO_PC(19)*q2_del1;
   const double x3 = EXO_PC(24)*q1_del2 + EXO_PC(20)*q2_del2;
   const double plant_l2 = EXO_PC(17);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x4 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x2 = cos_q1_m_q2*plant_l2;
   const double x7 = EXO_PC(15) + x1*(cos_q1*plant_l1 + x2) + x3*(plant_l1*sin_q1 + x4);
   const double plant_q_A1_2 = cos_q2*EXO_PC(5) + par1*sin_q2;
   const double q2dot = EXO_STATE(3);
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = EXO_PC(23);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(3) + EXO_PC(1)*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(2) + EXO_PC(0)*sin_q1) + plant_q_Gsum2;
   #if !EXO_X
   const double x8 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x7;
   #endif
   const double x5 = EXO_PC(16) - x1*x2 - x3*x4;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   #if !EXO_X
   const double x6 = -G_2 - c_2 + EXO_DIST_ON*x5;
   #endif
   const double plant_q_R1_1 = EXO_PC(8) + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   #if !EXO_X
   const double M_x0_1 = M_idet*(-M1_2*x6 + M2_2*x8);
   #else
   const double friction_fc1 = EXO_PC(14), x9 = EXO_PC(10);
   const double x10 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x7 + EXO_PC(11)*q1dot - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x9)
   ));
   const double friction_fc2 = EXO_PC(22), par4 = EXO_PC(12);
   const double x11 = -G_2 - c_2 + EXO_DIST_ON*(cos_q1_m_q2*par4*x1 + par4*sin_q1_m_q2*x3 + EXO_PC(16)) + EXO_PC(13)*q2dot - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x9)
   ));
   const double M_x0_1_x = M_idet*(-M1_2*x11 + M2_2*x10);
   #endif
   EXO_DX(1) = EXO_XSEL(M_x0_1, M_x0_1_x);
   EXO_DX(2) = q2dot;
   #if !EXO_X
   const double M_x0_2 = M_idet*(plant_q_R1_1*x6 - M1_2*x8);
   #else
   const double M_x0_2_x = M_idet*(plant_q_R1_1*x11 - M1_2*x10);
   #endif
   EXO_DX(3) = EXO_XSEL(M_x0_2, M_x0_2_x);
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
/* closed loop, the plant alone, tau = 0 (eq. 1); passive_paper_x (EXO_X 1): with plant friction and actuator limit
 *   state[4] (dx: its derivative): q1, q1dot, q2, q2dot */
EXO_LOOP(passive_paper)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(32), x1 = EXO_PC(6), cos_q2 = EXO_TRIG(3);
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + EXO_PC(29);
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(18);
   const double x6 = plant_l1*sin_q1;
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(25) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(26) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(27) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(28) * EXO_STATE(3));
   const double x7 = EXO_PC(21)*q1_del1 + EXO_PC(19)*q2_del1;
   const double x9 = EXO_PC(24)*q1_del2 + EXO_PC(20)*q2_del2;
   const double plant_l2 = EXO_PC(17), sin_q2 = EXO_TRIG(2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x10 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x8 = cos_q1_m_q2*plant_l2;
   const double x13 = EXO_PC(15) + x7*(cos_q1*plant_l1 + x8) + x9*(x10 + x6);
   const double q2dot = EXO_STATE(3);
   const double x4 = sin_q2*x1;
   const double c_1 = EXO_PC(33)*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x4;
   const double x5 = EXO_PC(30)*sin_q1_m_q2;
   const double G_1 = EXO_PC(34)*x6 + EXO_PC(35)*sin_q1 + x5;
   #if !EXO_X
   const double x14 = -G_1 - c_1 + EXO_DIST_ON*x13;
   #endif
   const double x11 = EXO_PC(16) - x10*x9 - x7*x8;
   const double c_2 = x4*(q1dot*q1dot);
   #if !EXO_X
   const double x12 = -x5 - c_2 + EXO_DIST_ON*x11;
   #endif
   const double M1_1 = EXO_PC(31) + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   #if !EXO_X
   const double M_x0_1 = M_idet*(-M1_2*x12 + M2_2*x14);
   #else
   const double friction_fc1 = EXO_PC(14), x15 = EXO_PC(10);
   const double x16 = -G_1 - c_1 + EXO_DIST_ON*x13 + EXO_PC(11)*q1dot - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x15)
   ));
   const double friction_fc2 = EXO_PC(22), par6 = EXO_PC(12);
   const double x17 = -x5 - c_2 + EXO_DIST_ON*(cos_q1_m_q2*par6*x7 + par6*sin_q1_m_q2*x9 + EXO_PC(16)) + EXO_PC(13)*q2dot - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x15)
   ));
   const double M_x0_1_x = M_idet*(-M1_2*x17 + M2_2*x16);
   #endif
   EXO_DX(1) = EXO_XSEL(M_x0_1, M_x0_1_x);
   EXO_DX(2) = q2dot;
   #if !EXO_X
   const double M_x0_2 = M_idet*(M1_1*x12 - M1_2*x14);
   #else
   const double M_x0_2_x = M_idet*(M1_1*x17 - M1_2*x16);
   #endif
   EXO_DX(3) = EXO_XSEL(M_x0_2, M_x0_2_x);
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
/* closed loop, the plant with a held torque u (a sampled-data controller's zero-order hold); driven_lagrangian_x (EXO_X 1): with plant friction and actuator limit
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
   const double u1 = EXO_STATE(4), cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(18);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(25) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(26) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(27) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(28) * EXO_STATE(3));
   const double x1 = EXO_PC(21)*q1_del1 + EXO_PC(19)*q2_del1;
   const double x3 = EXO_PC(24)*q1_del2 + EXO_PC(20)*q2_del2;
   const double plant_l2 = EXO_PC(17);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x4 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x2 = cos_q1_m_q2*plant_l2;
   const double x7 = EXO_PC(15) + x1*(cos_q1*plant_l1 + x2) + x3*(plant_l1*sin_q1 + x4);
   const double plant_q_A1_2 = cos_q2*EXO_PC(5) + par1*sin_q2;
   const double q2dot = EXO_STATE(3);
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = EXO_PC(23);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(3) + EXO_PC(1)*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(2) + EXO_PC(0)*sin_q1) + plant_q_Gsum2;
   #if !EXO_X
   const double x8 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x7 + u1;
   #endif
   const double u2 = EXO_STATE(5);
   const double x5 = EXO_PC(16) - x1*x2 - x3*x4;
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   #if !EXO_X
   const double x6 = -G_2 - c_2 + EXO_DIST_ON*x5 + u2;
   #endif
   const double plant_q_R1_1 = EXO_PC(8) + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   #if !EXO_X
   const double M_x0_1 = M_idet*(-M1_2*x6 + M2_2*x8);
   #else
   const double friction_fc1 = EXO_PC(14), x10 = EXO_PC(10);
   const double x9 = fmin(fmax(u1, EXO_PC(36)), EXO_PC(39));
   const double x11 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x7 + EXO_PC(11)*q1dot + x9 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x10)
   ));
   const double friction_fc2 = EXO_PC(22), par6 = EXO_PC(12);
   const double x12 = fmin(fmax(u2, EXO_PC(37)), EXO_PC(38));
   const double x13 = -G_2 - c_2 + EXO_DIST_ON*(cos_q1_m_q2*par6*x1 + par6*sin_q1_m_q2*x3 + EXO_PC(16)) + EXO_PC(13)*q2dot + x12 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x10)
   ));
   const double M_x0_1_x = M_idet*(-M1_2*x13 + M2_2*x11);
   #endif
   EXO_DX(1) = EXO_XSEL(M_x0_1, M_x0_1_x);
   EXO_DX(2) = q2dot;
   #if !EXO_X
   const double M_x0_2 = M_idet*(plant_q_R1_1*x6 - M1_2*x8);
   #else
   const double M_x0_2_x = M_idet*(plant_q_R1_1*x13 - M1_2*x11);
   #endif
   EXO_DX(3) = EXO_XSEL(M_x0_2, M_x0_2_x);
   EXO_DX(4) = 0;
   EXO_DX(5) = 0;
   if (out) {
      out[0] = EXO_XSEL(u1, x9);
      out[1] = EXO_XSEL(u2, x12);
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
/* closed loop, the plant with a held torque u (a sampled-data controller's zero-order hold); driven_paper_x (EXO_X 1): with plant friction and actuator limit
 *   state[6] (dx: its derivative): q1, q1dot, q2, q2dot, u1, u2 */
EXO_LOOP(driven_paper)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(32), x1 = EXO_PC(6), cos_q2 = EXO_TRIG(3);
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + EXO_PC(29);
   const double u1 = EXO_STATE(4), cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(18);
   const double x6 = plant_l1*sin_q1;
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(25) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(26) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(27) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(28) * EXO_STATE(3));
   const double x7 = EXO_PC(21)*q1_del1 + EXO_PC(19)*q2_del1;
   const double x9 = EXO_PC(24)*q1_del2 + EXO_PC(20)*q2_del2;
   const double plant_l2 = EXO_PC(17), sin_q2 = EXO_TRIG(2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x10 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x8 = cos_q1_m_q2*plant_l2;
   const double x13 = EXO_PC(15) + x7*(cos_q1*plant_l1 + x8) + x9*(x10 + x6);
   const double q2dot = EXO_STATE(3);
   const double x4 = sin_q2*x1;
   const double c_1 = EXO_PC(33)*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x4;
   const double x5 = EXO_PC(30)*sin_q1_m_q2;
   const double G_1 = EXO_PC(34)*x6 + EXO_PC(35)*sin_q1 + x5;
   #if !EXO_X
   const double x14 = -G_1 - c_1 + EXO_DIST_ON*x13 + u1;
   #endif
   const double u2 = EXO_STATE(5);
   const double x11 = EXO_PC(16) - x10*x9 - x7*x8;
   const double c_2 = x4*(q1dot*q1dot);
   #if !EXO_X
   const double x12 = -x5 - c_2 + EXO_DIST_ON*x11 + u2;
   #endif
   const double M1_1 = EXO_PC(31) + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   #if !EXO_X
   const double M_x0_1 = M_idet*(-M1_2*x12 + M2_2*x14);
   #else
   const double friction_fc1 = EXO_PC(14), x16 = EXO_PC(10);
   const double x15 = fmin(fmax(u1, EXO_PC(36)), EXO_PC(39));
   const double x17 = -G_1 - c_1 + EXO_DIST_ON*x13 + EXO_PC(11)*q1dot + x15 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x16)
   ));
   const double friction_fc2 = EXO_PC(22), par8 = EXO_PC(12);
   const double x18 = fmin(fmax(u2, EXO_PC(37)), EXO_PC(38));
   const double x19 = -x5 - c_2 + EXO_DIST_ON*(cos_q1_m_q2*par8*x7 + par8*sin_q1_m_q2*x9 + EXO_PC(16)) + EXO_PC(13)*q2dot + x18 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x16)
   ));
   const double M_x0_1_x = M_idet*(-M1_2*x19 + M2_2*x17);
   #endif
   EXO_DX(1) = EXO_XSEL(M_x0_1, M_x0_1_x);
   EXO_DX(2) = q2dot;
   #if !EXO_X
   const double M_x0_2 = M_idet*(M1_1*x12 - M1_2*x14);
   #else
   const double M_x0_2_x = M_idet*(M1_1*x19 - M1_2*x17);
   #endif
   EXO_DX(3) = EXO_XSEL(M_x0_2, M_x0_2_x);
   EXO_DX(4) = 0;
   EXO_DX(5) = 0;
   if (out) {
      out[0] = EXO_XSEL(u1, x15);
      out[1] = EXO_XSEL(u2, x18);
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

/* closed loop, section 6.1: flatness law (18-19) without DO; nominal_lagrangian_x (EXO_X 1): with plant friction and actuator limit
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
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(18);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(25) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(26) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(27) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(28) * EXO_STATE(3));
   const double x5 = EXO_PC(21)*q1_del1 + EXO_PC(19)*q2_del1;
   const double x7 = EXO_PC(24)*q1_del2 + EXO_PC(20)*q2_del2;
   const double plant_l2 = EXO_PC(17);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x8 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x6 = cos_q1_m_q2*plant_l2;
   const double x14 = EXO_DIST_ON*(EXO_PC(15) + x5*(cos_q1*plant_l1 + x6) + x7*(plant_l1*sin_q1 + x8));
   const double plant_q_A1_2 = cos_q2*EXO_PC(5) + par5*sin_q2;
   const double q2dot = EXO_STATE(3);
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double x3 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*x3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = EXO_PC(23);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(3) + EXO_PC(1)*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(2) + EXO_PC(0)*sin_q1) + plant_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2);
   const double x10 = EXO_PC(40)*(-q1d_dot + q1dot) + EXO_PC(41)*(EXO_STATE(0) - q1d) + EXO_REF(4);
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3);
   #if !EXO_X
   const double x11 = EXO_PC(42)*(-q2d_dot - x0) + EXO_PC(43)*(EXO_STATE(2) - q2d) + EXO_REF(5);
   #endif
   const double par8 = EXO_PC(50);
   const double ctrl_q_R1_2 = cos_q2*par8 + EXO_PC(51) + sin_q2*EXO_PC(48);
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 + EXO_PC(52);
   const double ctrl_q_A1_2 = cos_q2*EXO_PC(49) + par8*sin_q2;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
   const double ctrl_g = EXO_PC(54);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*EXO_PC(47) + EXO_PC(45)*sin_q1_m_q2);
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*EXO_PC(46) + EXO_PC(44)*sin_q1) + ctrl_q_Gsum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   #if !EXO_X
   const double x15 = ctrl_q_Gsum1 + ctrl_q_R1_1*x10 + Mc1_2*x11 + ctrl_q_csum1;
   const double x16 = -plant_q_Gsum1 - plant_q_csum1 + x14 + x15;
   #endif
   const double x9 = EXO_DIST_ON*(EXO_PC(16) - x5*x6 - x7*x8);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   #if !EXO_X
   const double x12 = Gc_2 + Mc1_2*x10 + EXO_PC(53)*x11 + cc_2;
   const double x13 = -G_2 - c_2 + x12 + x9;
   #endif
   const double plant_q_R1_1 = EXO_PC(8) + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   #if !EXO_X
   const double M_x0_1 = M_idet*(-M1_2*x13 + M2_2*x16);
   #else
   const double friction_fc1 = EXO_PC(14), x17 = EXO_PC(10);
   const double x18 = EXO_PC(42)*(-q2d_dot + q2dot) + EXO_PC(43)*(EXO_STATE(2) - q2d) + EXO_REF(5);
   const double x19 = fmin(fmax(ctrl_q_Gsum1 + ctrl_q_R1_1*x10 + Mc1_2*x18 + ctrl_q_csum1, EXO_PC(36)), EXO_PC(39));
   const double x20 = -plant_q_Gsum1 - plant_q_csum1 + EXO_PC(11)*q1dot + x14 + x19 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x17)
   ));
   const double friction_fc2 = EXO_PC(22), par13 = EXO_PC(12);
   const double x21 = fmin(fmax(Gc_2 + Mc1_2*x10 + EXO_PC(53)*x18 + cc_2, EXO_PC(37)), EXO_PC(38));
   const double x22 = -G_2 - c_2 + EXO_DIST_ON*(cos_q1_m_q2*par13*x5 + par13*sin_q1_m_q2*x7 + EXO_PC(16)) + EXO_PC(13)*q2dot + x21 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x17)
   ));
   const double M_x0_1_x = M_idet*(-M1_2*x22 + M2_2*x20);
   #endif
   EXO_DX(1) = EXO_XSEL(M_x0_1, M_x0_1_x);
   EXO_DX(2) = q2dot;
   #if !EXO_X
   const double M_x0_2 = M_idet*(plant_q_R1_1*x13 - M1_2*x16);
   #else
   const double M_x0_2_x = M_idet*(plant_q_R1_1*x22 - M1_2*x20);
   #endif
   EXO_DX(3) = EXO_XSEL(M_x0_2, M_x0_2_x);
   if (out) {
      out[0] = EXO_XSEL(x15, x19);
      out[1] = EXO_XSEL(x12, x21);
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

/* closed loop, section 6.1: flatness law (18-19) without DO; nominal_paper_x (EXO_X 1): with plant friction and actuator limit
 *   state[4] (dx: its derivative): q1, q1dot, q2, q2dot */
EXO_LOOP(nominal_paper)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(32), x1 = EXO_PC(6), cos_q2 = EXO_TRIG(3);
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + EXO_PC(29);
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(18);
   const double x13 = plant_l1*sin_q1;
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(25) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(26) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(27) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(28) * EXO_STATE(3));
   const double x17 = EXO_PC(21)*q1_del1 + EXO_PC(19)*q2_del1;
   const double x19 = EXO_PC(24)*q1_del2 + EXO_PC(20)*q2_del2;
   const double plant_l2 = EXO_PC(17), sin_q2 = EXO_TRIG(2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x20 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x18 = cos_q1_m_q2*plant_l2;
   const double x26 = EXO_DIST_ON*(EXO_PC(15) + x17*(cos_q1*plant_l1 + x18) + x19*(x13 + x20));
   const double x8 = sin_q2*x1;
   const double q2dot = EXO_STATE(3);
   const double x9 = 2*q1dot*q2dot;
   const double x10 = q2dot*q2dot;
   const double c_1 = EXO_PC(33)*sin_q2*x10 - x8*x9;
   const double x12 = EXO_PC(30)*sin_q1_m_q2;
   const double G_1 = EXO_PC(35)*sin_q1 + EXO_PC(34)*x13 + x12;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2);
   const double x22 = EXO_PC(40)*(-q1d_dot + q1dot) + EXO_PC(41)*(EXO_STATE(0) - q1d) + EXO_REF(4);
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3);
   const double x23 = EXO_PC(42)*(-q2d_dot + q2dot) + EXO_PC(43)*(EXO_STATE(2) - q2d) + EXO_REF(5);
   const double x5 = EXO_PC(50);
   const double x6 = cos_q2*x5;
   const double Mc1_1 = EXO_PC(57) + 2*x6;
   const double Mc1_2 = x6 + EXO_PC(55);
   const double x14 = sin_q2*x5;
   const double cc_1 = EXO_PC(59)*sin_q2*x10 - x14*x9;
   const double x15 = EXO_PC(54)*sin_q1;
   const double x16 = EXO_PC(56)*sin_q1_m_q2;
   const double Gc_1 = EXO_PC(60)*x15 + EXO_PC(61)*x15 + x16;
   const double x27 = Gc_1 + Mc1_1*x22 + Mc1_2*x23 + cc_1;
   #if !EXO_X
   const double x28 = -G_1 - c_1 + x26 + x27;
   #endif
   const double x21 = EXO_DIST_ON*(EXO_PC(16) - x17*x18 - x19*x20);
   const double x11 = q1dot*q1dot;
   const double c_2 = x11*x8;
   const double cc_2 = x11*x14;
   const double x24 = x16 + Mc1_2*x22 + EXO_PC(58)*x23 + cc_2;
   #if !EXO_X
   const double x25 = -x12 - c_2 + x21 + x24;
   #endif
   const double M1_1 = EXO_PC(31) + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   #if !EXO_X
   const double M_x0_1 = M_idet*(-M1_2*x25 + M2_2*x28);
   #else
   const double friction_fc1 = EXO_PC(14), x30 = EXO_PC(10);
   const double x29 = fmin(fmax(x27, EXO_PC(36)), EXO_PC(39));
   const double x31 = -G_1 - c_1 + EXO_PC(11)*q1dot + x26 + x29 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x30)
   ));
   const double friction_fc2 = EXO_PC(22), par17 = EXO_PC(12);
   const double x32 = fmin(fmax(x24, EXO_PC(37)), EXO_PC(38));
   const double x33 = -x12 - c_2 + EXO_DIST_ON*(cos_q1_m_q2*par17*x17 + par17*sin_q1_m_q2*x19 + EXO_PC(16)) + EXO_PC(13)*q2dot + x32 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x30)
   ));
   const double M_x0_1_x = M_idet*(-M1_2*x33 + M2_2*x31);
   #endif
   EXO_DX(1) = EXO_XSEL(M_x0_1, M_x0_1_x);
   EXO_DX(2) = q2dot;
   #if !EXO_X
   const double M_x0_2 = M_idet*(M1_1*x25 - M1_2*x28);
   #else
   const double M_x0_2_x = M_idet*(M1_1*x33 - M1_2*x31);
   #endif
   EXO_DX(3) = EXO_XSEL(M_x0_2, M_x0_2_x);
   if (out) {
      out[0] = EXO_XSEL(x27, x29);
      out[1] = EXO_XSEL(x24, x32);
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

/* closed loop, section 6.2: flatness law with DO (12), full state; do_full_state_lagrangian_x (EXO_X 1): with plant friction and actuator limit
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
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(18);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(25) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(26) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(27) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(28) * EXO_STATE(3));
   const double x5 = EXO_PC(21)*q1_del1 + EXO_PC(19)*q2_del1;
   const double x7 = EXO_PC(24)*q1_del2 + EXO_PC(20)*q2_del2;
   const double plant_l2 = EXO_PC(17);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x8 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x6 = cos_q1_m_q2*plant_l2;
   const double x16 = EXO_DIST_ON*(EXO_PC(15) + x5*(cos_q1*plant_l1 + x6) + x7*(plant_l1*sin_q1 + x8));
   const double plant_q_A1_2 = cos_q2*EXO_PC(5) + par5*sin_q2;
   const double q2dot = EXO_STATE(3);
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double x3 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*x3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = EXO_PC(23);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(3) + EXO_PC(1)*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(2) + EXO_PC(0)*sin_q1) + plant_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2);
   const double x10 = EXO_PC(68)*q1dot + EXO_STATE(4);
   #if !EXO_X
   const double x11 = EXO_PC(40)*(-q1d_dot + q1dot) + EXO_PC(41)*(EXO_STATE(0) - q1d) + EXO_REF(4) - x10;
   #endif
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3);
   const double x12 = EXO_PC(66)*q2dot + EXO_STATE(5);
   #if !EXO_X
   const double x13 = EXO_PC(42)*(-q2d_dot - x0) + EXO_PC(43)*(EXO_STATE(2) - q2d) + EXO_REF(5) - x12;
   #endif
   const double par8 = EXO_PC(50);
   const double ctrl_q_R1_2 = cos_q2*par8 + EXO_PC(51) + sin_q2*EXO_PC(48);
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 + EXO_PC(52);
   const double ctrl_q_A1_2 = cos_q2*EXO_PC(49) + par8*sin_q2;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
   const double ctrl_g = EXO_PC(54);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*EXO_PC(47) + EXO_PC(45)*sin_q1_m_q2);
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*EXO_PC(46) + EXO_PC(44)*sin_q1) + ctrl_q_Gsum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   #if !EXO_X
   const double x17 = ctrl_q_Gsum1 + ctrl_q_R1_1*x11 + Mc1_2*x13 + ctrl_q_csum1;
   const double x18 = -plant_q_Gsum1 - plant_q_csum1 + x16 + x17;
   #endif
   const double x9 = EXO_DIST_ON*(EXO_PC(16) - x5*x6 - x7*x8);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Mc2_2 = EXO_PC(53);
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   #if !EXO_X
   const double x14 = Gc_2 + Mc1_2*x11 + Mc2_2*x13 + cc_2;
   const double x15 = -G_2 - c_2 + x14 + x9;
   #endif
   const double plant_q_R1_1 = EXO_PC(8) + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   #if !EXO_X
   const double M_x0_1 = M_idet*(-M1_2*x15 + M2_2*x18);
   #else
   const double friction_fc1 = EXO_PC(14), x29 = EXO_PC(10);
   const double x19 = EXO_PC(68)*q1dot + EXO_PC(69)*(-q1d_dot + q1dot) + EXO_PC(70)*(EXO_STATE(0) - q1d) - EXO_REF(4) + EXO_STATE(4);
   const double x20 = -x19;
   const double x21 = EXO_PC(66)*q2dot + EXO_PC(65)*(-q2d_dot + q2dot) + EXO_PC(67)*(EXO_STATE(2) - q2d) - EXO_REF(5) + EXO_STATE(5);
   const double x22 = -x21;
   const double x23 = ctrl_q_Gsum1 + ctrl_q_R1_1*x20 + Mc1_2*x22 + ctrl_q_csum1;
   const double x24 = fmin(fmax(x23, EXO_PC(36)), EXO_PC(39));
   const double x25 = -x24;
   const double x30 = -plant_q_Gsum1 - plant_q_csum1 + EXO_PC(11)*q1dot + x16 - x25 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x29)
   ));
   const double friction_fc2 = EXO_PC(22), par13 = EXO_PC(12);
   const double x26 = Gc_2 + Mc1_2*x20 + Mc2_2*x22 + cc_2;
   const double x27 = fmin(fmax(x26, EXO_PC(37)), EXO_PC(38));
   const double x28 = -x27;
   const double x31 = -G_2 - c_2 + EXO_DIST_ON*(cos_q1_m_q2*par13*x5 + par13*sin_q1_m_q2*x7 + EXO_PC(16)) + EXO_PC(13)*q2dot - x28 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x29)
   ));
   const double M_x0_1_x = M_idet*(-M1_2*x31 + M2_2*x30);
   #endif
   EXO_DX(1) = EXO_XSEL(M_x0_1, M_x0_1_x);
   EXO_DX(2) = q2dot;
   #if !EXO_X
   const double M_x0_2 = M_idet*(plant_q_R1_1*x15 - M1_2*x18);
   #else
   const double M_x0_2_x = M_idet*(plant_q_R1_1*x31 - M1_2*x30);
   #endif
   EXO_DX(3) = EXO_XSEL(M_x0_2, M_x0_2_x);
   const double par16 = EXO_PC(63);
   #if EXO_X
   const double excess1 = x23 + x25;
   const double excess2 = x26 + x28;
   const double Mc_det = ctrl_q_R1_1*Mc2_2 - (Mc1_2*Mc1_2);
   const double Mc_idet = 1.0/Mc_det;
   const double Mc_x0_1 = Mc_idet*(Mc1_2*excess2 + excess1*EXO_PC(62));
   #endif
   EXO_DX(4) = EXO_XSEL(par16*x10 + par16*x11, par16*x10 + par16*(Mc_x0_1 - x19));
   const double par17 = EXO_PC(64);
   #if EXO_X
   const double Mc_x0_2 = Mc_idet*(-ctrl_q_R1_1*excess2 + Mc1_2*excess1);
   #endif
   EXO_DX(5) = EXO_XSEL(par17*x12 + par17*x13, par17*x12 + par17*(Mc_x0_2 - x21));
   if (out) {
      out[0] = EXO_XSEL(x17, x24);
      out[1] = EXO_XSEL(x14, x27);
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

/* closed loop, section 6.2: flatness law with DO (12), full state; do_full_state_paper_x (EXO_X 1): with plant friction and actuator limit
 *   state[6] (dx: its derivative): q1, q1dot, q2, q2dot, z1, z2 */
EXO_LOOP(do_full_state_paper)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(32), x1 = EXO_PC(6), cos_q2 = EXO_TRIG(3);
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + EXO_PC(29);
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(18);
   const double x13 = plant_l1*sin_q1;
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(25) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(26) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(27) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(28) * EXO_STATE(3));
   const double x17 = EXO_PC(21)*q1_del1 + EXO_PC(19)*q2_del1;
   const double x19 = EXO_PC(24)*q1_del2 + EXO_PC(20)*q2_del2;
   const double plant_l2 = EXO_PC(17), sin_q2 = EXO_TRIG(2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x20 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x18 = cos_q1_m_q2*plant_l2;
   const double x28 = EXO_DIST_ON*(EXO_PC(15) + x17*(cos_q1*plant_l1 + x18) + x19*(x13 + x20));
   const double x8 = sin_q2*x1;
   const double q2dot = EXO_STATE(3);
   const double x9 = 2*q1dot*q2dot;
   const double x10 = q2dot*q2dot;
   const double c_1 = EXO_PC(33)*sin_q2*x10 - x8*x9;
   const double x12 = EXO_PC(30)*sin_q1_m_q2;
   const double G_1 = EXO_PC(35)*sin_q1 + EXO_PC(34)*x13 + x12;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2);
   const double x22 = EXO_PC(68)*q1dot + EXO_STATE(4);
   #if !EXO_X
   const double x23 = EXO_PC(40)*(-q1d_dot + q1dot) + EXO_PC(41)*(EXO_STATE(0) - q1d) + EXO_REF(4) - x22;
   #endif
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3);
   const double x24 = EXO_PC(66)*q2dot + EXO_STATE(5);
   #if !EXO_X
   const double x25 = EXO_PC(42)*(-q2d_dot + q2dot) + EXO_PC(43)*(EXO_STATE(2) - q2d) + EXO_REF(5) - x24;
   #endif
   const double x5 = EXO_PC(50);
   const double x6 = cos_q2*x5;
   const double Mc1_1 = EXO_PC(57) + 2*x6;
   const double Mc1_2 = x6 + EXO_PC(55);
   const double x14 = sin_q2*x5;
   const double cc_1 = EXO_PC(59)*sin_q2*x10 - x14*x9;
   const double x15 = EXO_PC(54)*sin_q1;
   const double x16 = EXO_PC(56)*sin_q1_m_q2;
   const double Gc_1 = EXO_PC(60)*x15 + EXO_PC(61)*x15 + x16;
   #if !EXO_X
   const double x29 = Gc_1 + Mc1_1*x23 + Mc1_2*x25 + cc_1;
   const double x30 = -G_1 - c_1 + x28 + x29;
   #endif
   const double x21 = EXO_DIST_ON*(EXO_PC(16) - x17*x18 - x19*x20);
   const double x11 = q1dot*q1dot;
   const double c_2 = x11*x8;
   const double Mc2_2 = EXO_PC(58);
   const double cc_2 = x11*x14;
   #if !EXO_X
   const double x26 = x16 + Mc1_2*x23 + Mc2_2*x25 + cc_2;
   const double x27 = -x12 - c_2 + x21 + x26;
   #endif
   const double M1_1 = EXO_PC(31) + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   #if !EXO_X
   const double M_x0_1 = M_idet*(-M1_2*x27 + M2_2*x30);
   #else
   const double friction_fc1 = EXO_PC(14), x41 = EXO_PC(10);
   const double x31 = EXO_PC(68)*q1dot + EXO_PC(69)*(-q1d_dot + q1dot) + EXO_PC(70)*(EXO_STATE(0) - q1d) - EXO_REF(4) + EXO_STATE(4);
   const double x32 = -x31;
   const double x33 = EXO_PC(66)*q2dot + EXO_PC(65)*(-q2d_dot + q2dot) + EXO_PC(67)*(EXO_STATE(2) - q2d) - EXO_REF(5) + EXO_STATE(5);
   const double x34 = -x33;
   const double x35 = Gc_1 + Mc1_1*x32 + Mc1_2*x34 + cc_1;
   const double x36 = fmin(fmax(x35, EXO_PC(36)), EXO_PC(39));
   const double x37 = -x36;
   const double x42 = -G_1 - c_1 + EXO_PC(11)*q1dot + x28 - x37 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x41)
   ));
   const double friction_fc2 = EXO_PC(22), par17 = EXO_PC(12);
   const double x38 = x16 + Mc1_2*x32 + Mc2_2*x34 + cc_2;
   const double x39 = fmin(fmax(x38, EXO_PC(37)), EXO_PC(38));
   const double x40 = -x39;
   const double x43 = -x12 - c_2 + EXO_DIST_ON*(cos_q1_m_q2*par17*x17 + par17*sin_q1_m_q2*x19 + EXO_PC(16)) + EXO_PC(13)*q2dot - x40 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x41)
   ));
   const double M_x0_1_x = M_idet*(-M1_2*x43 + M2_2*x42);
   #endif
   EXO_DX(1) = EXO_XSEL(M_x0_1, M_x0_1_x);
   EXO_DX(2) = q2dot;
   #if !EXO_X
   const double M_x0_2 = M_idet*(M1_1*x27 - M1_2*x30);
   #else
   const double M_x0_2_x = M_idet*(M1_1*x43 - M1_2*x42);
   #endif
   EXO_DX(3) = EXO_XSEL(M_x0_2, M_x0_2_x);
   const double par20 = EXO_PC(63);
   #if EXO_X
   const double excess1 = x35 + x37;
   const double excess2 = x38 + x40;
   const double Mc_det = Mc1_1*Mc2_2 - (Mc1_2*Mc1_2);
   const double Mc_idet = 1.0/Mc_det;
   const double Mc_x0_1 = Mc_idet*(Mc1_2*excess2 + excess1*EXO_PC(71));
   #endif
   EXO_DX(4) = EXO_XSEL(par20*x22 + par20*x23, par20*x22 + par20*(Mc_x0_1 - x31));
   const double par21 = EXO_PC(64);
   #if EXO_X
   const double Mc_x0_2 = Mc_idet*(-Mc1_1*excess2 + Mc1_2*excess1);
   #endif
   EXO_DX(5) = EXO_XSEL(par21*x24 + par21*x25, par21*x24 + par21*(Mc_x0_2 - x33));
   if (out) {
      out[0] = EXO_XSEL(x29, x36);
      out[1] = EXO_XSEL(x26, x39);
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

/* closed loop, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29); hgo_do_lagrangian_x (EXO_X 1): with plant friction and actuator limit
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
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(18);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(25) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(26) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(27) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(28) * EXO_STATE(3));
   const double x3 = EXO_PC(21)*q1_del1 + EXO_PC(19)*q2_del1;
   const double x5 = EXO_PC(24)*q1_del2 + EXO_PC(20)*q2_del2;
   const double plant_l2 = EXO_PC(17);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x6 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x4 = cos_q1_m_q2*plant_l2;
   const double x19 = EXO_DIST_ON*(EXO_PC(15) + x3*(cos_q1*plant_l1 + x4) + x5*(plant_l1*sin_q1 + x6));
   const double plant_q_A1_2 = cos_q2*EXO_PC(5) + par1*sin_q2;
   const double q2dot = EXO_STATE(3);
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = EXO_PC(23);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(3) + EXO_PC(1)*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(2) + EXO_PC(0)*sin_q1) + plant_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2), what1 = EXO_STATE(5);
   const double x8 = -what1;
   const double x9 = -EXO_STATE(4);
   const double x10 = EXO_PC(68)*what1 + EXO_STATE(8);
   #if !EXO_X
   const double x11 = EXO_PC(69)*(-q1d_dot - x8) + EXO_PC(70)*(-q1d - x9) - EXO_REF(4) + x10;
   const double x12 = -x11;
   #endif
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3), what2 = EXO_STATE(7);
   const double x1 = -what2;
   const double x13 = -EXO_STATE(6);
   const double x14 = EXO_PC(66)*what2 + EXO_STATE(9);
   #if !EXO_X
   const double x15 = EXO_PC(65)*(-q2d_dot - x1) + EXO_PC(67)*(-q2d - x13) - EXO_REF(5) + x14;
   const double x16 = -x15;
   #endif
   const double cos_qhat2 = EXO_TRIG(7), sin_qhat2 = EXO_TRIG(6), par4 = EXO_PC(50);
   const double ctrl_qhat_R1_2 = cos_qhat2*par4 + EXO_PC(51) + sin_qhat2*EXO_PC(48);
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 + EXO_PC(52);
   const double ctrl_qhat_A1_2 = cos_qhat2*EXO_PC(49) + par4*sin_qhat2;
   const double ctrl_qhat_w2 = what1 + x1;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_csum2;
   const double cos_qhat1 = EXO_TRIG(5), sin_qhat1 = EXO_TRIG(4), ctrl_g = EXO_PC(54);
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*EXO_PC(47) + EXO_PC(45)*sin_qhat1_m_qhat2);
   const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*EXO_PC(46) + EXO_PC(44)*sin_qhat1) + ctrl_qhat_Gsum2;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   #if !EXO_X
   const double x20 = ctrl_qhat_Gsum1 + ctrl_qhat_R1_1*x12 + Mc1_2*x16 + ctrl_qhat_csum1;
   const double x21 = -plant_q_Gsum1 - plant_q_csum1 + x19 + x20;
   #endif
   const double x7 = EXO_DIST_ON*(EXO_PC(16) - x3*x4 - x5*x6);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Mc2_2 = EXO_PC(53);
   const double cc_2 = -ctrl_qhat_csum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   #if !EXO_X
   const double x17 = Gc_2 + Mc1_2*x12 + Mc2_2*x16 + cc_2;
   const double x18 = -G_2 - c_2 + x17 + x7;
   #endif
   const double plant_q_R1_1 = EXO_PC(8) + 2*plant_q_R1_2;
   const double M_det = plant_q_R1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   #if !EXO_X
   const double M_x0_1 = M_idet*(-M1_2*x18 + M2_2*x21);
   #else
   const double friction_fc1 = EXO_PC(14), x36 = EXO_PC(10);
   const double x25 = EXO_PC(68)*what1 + EXO_PC(69)*(-q1d_dot + what1) + EXO_PC(70)*(-q1d - x9) - EXO_REF(4) + EXO_STATE(8);
   const double x26 = -x25;
   const double x28 = EXO_PC(66)*what2 + EXO_PC(65)*(-q2d_dot + what2) + EXO_PC(67)*(-q2d - x13) - EXO_REF(5) + EXO_STATE(9);
   const double x29 = -x28;
   const double x30 = ctrl_qhat_Gsum1 + ctrl_qhat_R1_1*x26 + Mc1_2*x29 + ctrl_qhat_csum1;
   const double x31 = fmin(fmax(x30, EXO_PC(36)), EXO_PC(39));
   const double x32 = -x31;
   const double x37 = -plant_q_Gsum1 - plant_q_csum1 + EXO_PC(11)*q1dot + x19 - x32 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x36)
   ));
   const double friction_fc2 = EXO_PC(22), par9 = EXO_PC(12);
   const double x33 = Gc_2 + Mc1_2*x26 + Mc2_2*x29 + cc_2;
   const double x34 = fmin(fmax(x33, EXO_PC(37)), EXO_PC(38));
   const double x35 = -x34;
   const double x38 = -G_2 - c_2 + EXO_DIST_ON*(cos_q1_m_q2*par9*x3 + par9*sin_q1_m_q2*x5 + EXO_PC(16)) + EXO_PC(13)*q2dot - x35 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x36)
   ));
   const double M_x0_1_x = M_idet*(-M1_2*x38 + M2_2*x37);
   #endif
   EXO_DX(1) = EXO_XSEL(M_x0_1, M_x0_1_x);
   EXO_DX(2) = q2dot;
   #if !EXO_X
   const double M_x0_2 = M_idet*(plant_q_R1_1*x18 - M1_2*x21);
   #else
   const double M_x0_2_x = M_idet*(plant_q_R1_1*x38 - M1_2*x37);
   #endif
   EXO_DX(3) = EXO_XSEL(M_x0_2, M_x0_2_x);
   const double x22 = -EXO_STATE(0) - x9;
   EXO_DX(4) = EXO_PC(72)*x22 - x8;
   const double hgo_uses_tauhat = EXO_PC(76);
   #if EXO_X
   const double excess1 = x30 + x32;
   const double excess2 = x33 + x35;
   const double Mc_det = ctrl_qhat_R1_1*Mc2_2 - (Mc1_2*Mc1_2);
   const double Mc_idet = 1.0/Mc_det;
   const double x39 = Mc_idet*(Mc1_2*excess2 + excess1*EXO_PC(62));
   #endif
   EXO_DX(5) = EXO_XSEL(hgo_uses_tauhat*x10 + EXO_PC(73)*x22 - x11, x39 + hgo_uses_tauhat*x10 + EXO_PC(73)*(-EXO_STATE(0) - x9) - x25);
   const double x23 = -EXO_STATE(2) - x13;
   EXO_DX(6) = EXO_PC(74)*x23 - x1;
   #if EXO_X
   const double x40 = Mc_idet*(-ctrl_qhat_R1_1*excess2 + Mc1_2*excess1);
   #endif
   EXO_DX(7) = EXO_XSEL(hgo_uses_tauhat*x14 + EXO_PC(75)*x23 - x15, x40 + hgo_uses_tauhat*x14 + EXO_PC(75)*(-EXO_STATE(2) - x13) - x28);
   const double par16 = EXO_PC(63);
   EXO_DX(8) = EXO_XSEL(par16*x10 + par16*x12, par16*x10 + par16*(x39 - x25));
   const double par17 = EXO_PC(64);
   EXO_DX(9) = EXO_XSEL(par17*x14 + par17*x16, par17*x14 + par17*(x40 - x28));
   if (out) {
      out[0] = EXO_XSEL(x20, x31);
      out[1] = EXO_XSEL(x17, x34);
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

/* closed loop, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29); hgo_do_paper_x (EXO_X 1): with plant friction and actuator limit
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
   const double M2_2 = EXO_PC(32), x1 = EXO_PC(6), cos_q2 = EXO_TRIG(3);
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + EXO_PC(29);
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(18);
   const double x10 = plant_l1*sin_q1;
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(25) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(26) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(27) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(28) * EXO_STATE(3));
   const double x14 = EXO_PC(21)*q1_del1 + EXO_PC(19)*q2_del1;
   const double x16 = EXO_PC(24)*q1_del2 + EXO_PC(20)*q2_del2;
   const double plant_l2 = EXO_PC(17), sin_q2 = EXO_TRIG(2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x17 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x15 = cos_q1_m_q2*plant_l2;
   const double x31 = EXO_DIST_ON*(EXO_PC(15) + x14*(cos_q1*plant_l1 + x15) + x16*(x10 + x17));
   const double q2dot = EXO_STATE(3);
   const double x8 = sin_q2*x1;
   const double c_1 = EXO_PC(33)*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
   const double x9 = EXO_PC(30)*sin_q1_m_q2;
   const double G_1 = EXO_PC(34)*x10 + EXO_PC(35)*sin_q1 + x9;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2), what1 = EXO_STATE(5);
   const double x19 = -what1;
   const double x20 = -EXO_STATE(4);
   const double x21 = EXO_PC(68)*what1 + EXO_STATE(8);
   #if !EXO_X
   const double x22 = EXO_PC(69)*(-q1d_dot - x19) + EXO_PC(70)*(-q1d - x20) - EXO_REF(4) + x21;
   const double x23 = -x22;
   #endif
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3), what2 = EXO_STATE(7);
   const double x24 = -what2;
   const double x25 = -EXO_STATE(6);
   const double x26 = EXO_PC(66)*what2 + EXO_STATE(9);
   #if !EXO_X
   const double x27 = EXO_PC(65)*(-q2d_dot - x24) + EXO_PC(67)*(-q2d - x25) - EXO_REF(5) + x26;
   const double x28 = -x27;
   #endif
   const double cos_qhat2 = EXO_TRIG(7), x5 = EXO_PC(50);
   const double x6 = cos_qhat2*x5;
   const double Mc1_1 = EXO_PC(57) + 2*x6;
   const double Mc1_2 = x6 + EXO_PC(55);
   const double sin_qhat2 = EXO_TRIG(6);
   const double x11 = sin_qhat2*x5;
   const double cc_1 = EXO_PC(59)*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
   const double sin_qhat1 = EXO_TRIG(4);
   const double x12 = EXO_PC(54)*sin_qhat1;
   const double sin_qhat1_m_qhat2 = -EXO_TRIG(5)*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double x13 = EXO_PC(56)*sin_qhat1_m_qhat2;
   const double Gc_1 = EXO_PC(60)*x12 + EXO_PC(61)*x12 + x13;
   #if !EXO_X
   const double x32 = Gc_1 + Mc1_1*x23 + Mc1_2*x28 + cc_1;
   const double x33 = -G_1 - c_1 + x31 + x32;
   #endif
   const double x18 = EXO_DIST_ON*(EXO_PC(16) - x14*x15 - x16*x17);
   const double c_2 = x8*(q1dot*q1dot);
   const double Mc2_2 = EXO_PC(58);
   const double cc_2 = x11*(what1*what1);
   #if !EXO_X
   const double x29 = x13 + Mc1_2*x23 + Mc2_2*x28 + cc_2;
   const double x30 = -x9 - c_2 + x18 + x29;
   #endif
   const double M1_1 = EXO_PC(31) + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   #if !EXO_X
   const double M_x0_1 = M_idet*(-M1_2*x30 + M2_2*x33);
   #else
   const double friction_fc1 = EXO_PC(14), x48 = EXO_PC(10);
   const double x37 = EXO_PC(68)*what1 + EXO_PC(69)*(-q1d_dot + what1) + EXO_PC(70)*(-q1d - x20) - EXO_REF(4) + EXO_STATE(8);
   const double x38 = -x37;
   const double x40 = EXO_PC(66)*what2 + EXO_PC(65)*(-q2d_dot + what2) + EXO_PC(67)*(-q2d - x25) - EXO_REF(5) + EXO_STATE(9);
   const double x41 = -x40;
   const double x42 = Gc_1 + Mc1_1*x38 + Mc1_2*x41 + cc_1;
   const double x43 = fmin(fmax(x42, EXO_PC(36)), EXO_PC(39));
   const double x44 = -x43;
   const double x49 = -G_1 - c_1 + EXO_PC(11)*q1dot + x31 - x44 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x48)
   ));
   const double friction_fc2 = EXO_PC(22), par13 = EXO_PC(12);
   const double x45 = x13 + Mc1_2*x38 + Mc2_2*x41 + cc_2;
   const double x46 = fmin(fmax(x45, EXO_PC(37)), EXO_PC(38));
   const double x47 = -x46;
   const double x50 = -x9 - c_2 + EXO_DIST_ON*(cos_q1_m_q2*par13*x14 + par13*sin_q1_m_q2*x16 + EXO_PC(16)) + EXO_PC(13)*q2dot - x47 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x48)
   ));
   const double M_x0_1_x = M_idet*(-M1_2*x50 + M2_2*x49);
   #endif
   EXO_DX(1) = EXO_XSEL(M_x0_1, M_x0_1_x);
   EXO_DX(2) = q2dot;
   #if !EXO_X
   const double M_x0_2 = M_idet*(M1_1*x30 - M1_2*x33);
   #else
   const double M_x0_2_x = M_idet*(M1_1*x50 - M1_2*x49);
   #endif
   EXO_DX(3) = EXO_XSEL(M_x0_2, M_x0_2_x);
   const double x34 = -EXO_STATE(0) - x20;
   EXO_DX(4) = EXO_PC(72)*x34 - x19;
   const double hgo_uses_tauhat = EXO_PC(76);
   #if EXO_X
   const double excess1 = x42 + x44;
   const double excess2 = x45 + x47;
   const double Mc_det = Mc1_1*Mc2_2 - (Mc1_2*Mc1_2);
   const double Mc_idet = 1.0/Mc_det;
   const double x51 = Mc_idet*(Mc1_2*excess2 + excess1*EXO_PC(71));
   #endif
   EXO_DX(5) = EXO_XSEL(hgo_uses_tauhat*x21 + EXO_PC(73)*x34 - x22, x51 + hgo_uses_tauhat*x21 + EXO_PC(73)*(-EXO_STATE(0) - x20) - x37);
   const double x35 = -EXO_STATE(2) - x25;
   EXO_DX(6) = EXO_PC(74)*x35 - x24;
   #if EXO_X
   const double x52 = Mc_idet*(-Mc1_1*excess2 + Mc1_2*excess1);
   #endif
   EXO_DX(7) = EXO_XSEL(hgo_uses_tauhat*x26 + EXO_PC(75)*x35 - x27, x52 + hgo_uses_tauhat*x26 + EXO_PC(75)*(-EXO_STATE(2) - x25) - x40);
   const double par20 = EXO_PC(63);
   EXO_DX(8) = EXO_XSEL(par20*x21 + par20*x23, par20*x21 + par20*(x51 - x37));
   const double par21 = EXO_PC(64);
   EXO_DX(9) = EXO_XSEL(par21*x26 + par21*x28, par21*x26 + par21*(x52 - x40));
   if (out) {
      out[0] = EXO_XSEL(x32, x43);
      out[1] = EXO_XSEL(x29, x46);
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

/* closed loop, beyond the paper: momentum DO, full state; do_full_state_momentum_lagrangian_x (EXO_X 1): with plant friction and actuator limit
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
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(18);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(25) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(26) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(27) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(28) * EXO_STATE(3));
   const double x9 = EXO_PC(21)*q1_del1 + EXO_PC(19)*q2_del1;
   const double x11 = EXO_PC(24)*q1_del2 + EXO_PC(20)*q2_del2;
   const double plant_l2 = EXO_PC(17);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x12 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x10 = cos_q1_m_q2*plant_l2;
   const double x19 = EXO_DIST_ON*(EXO_PC(15) + x11*(plant_l1*sin_q1 + x12) + x9*(cos_q1*plant_l1 + x10));
   const double plant_q_A1_2 = cos_q2*EXO_PC(5) + par5*sin_q2;
   const double q2dot = EXO_STATE(3);
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double x3 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*x3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = EXO_PC(23);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(3) + EXO_PC(1)*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(2) + EXO_PC(0)*sin_q1) + plant_q_Gsum2;
   const double ctrl_g = EXO_PC(54);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*EXO_PC(47) + EXO_PC(45)*sin_q1_m_q2);
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*EXO_PC(46) + EXO_PC(44)*sin_q1) + ctrl_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2);
   const double x14 = EXO_PC(40)*(-q1d_dot + q1dot) + EXO_PC(41)*(EXO_STATE(0) - q1d) + EXO_REF(4);
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3);
   #if !EXO_X
   const double x15 = EXO_PC(42)*(-q2d_dot - x0) + EXO_PC(43)*(EXO_STATE(2) - q2d) + EXO_REF(5);
   #endif
   const double par8 = EXO_PC(50);
   const double ctrl_q_R1_2 = cos_q2*par8 + EXO_PC(51) + sin_q2*EXO_PC(48);
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 + EXO_PC(52);
   const double ctrl_q_A1_2 = cos_q2*EXO_PC(49) + par8*sin_q2;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_csum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x7 = EXO_PC(68)*(ctrl_q_R1_1*q1dot + Mc1_2*q2dot - EXO_STATE(4));
   #if !EXO_X
   const double x20 = ctrl_q_R1_1*x14 + Mc1_2*x15 + ctrl_q_csum1 - x7;
   const double x21 = ctrl_q_Gsum1 + x20;
   const double x22 = -plant_q_Gsum1 - plant_q_csum1 + x19 + x21;
   #endif
   const double x13 = EXO_DIST_ON*(EXO_PC(16) - x10*x9 - x11*x12);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double Mc2_2 = EXO_PC(53);
   const double x8 = EXO_PC(66)*(Mc1_2*q1dot + Mc2_2*q2dot - EXO_STATE(5));
   const double cc_2 = -ctrl_q_csum2;
   #if !EXO_X
   const double x16 = Mc1_2*x14 + Mc2_2*x15 + cc_2 - x8;
   const double x17 = Gc_2 + x16;
   const double x18 = -G_2 - c_2 + x13 + x17;
   const double M_x0_1 = M_idet*(-M1_2*x18 + M2_2*x22);
   #else
   const double friction_fc1 = EXO_PC(14), x32 = EXO_PC(10);
   const double x23 = EXO_PC(42)*(-q2d_dot + q2dot) + EXO_PC(43)*(EXO_STATE(2) - q2d) + EXO_REF(5);
   const double x24 = ctrl_q_R1_1*x14 + Mc1_2*x23 + ctrl_q_csum1 - x7;
   const double x25 = ctrl_q_Gsum1 + x24;
   const double x26 = fmin(fmax(x25, EXO_PC(36)), EXO_PC(39));
   const double x27 = -x26;
   const double x33 = -plant_q_Gsum1 - plant_q_csum1 + EXO_PC(11)*q1dot + x19 - x27 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x32)
   ));
   const double friction_fc2 = EXO_PC(22), par13 = EXO_PC(12);
   const double x28 = Mc1_2*x14 + Mc2_2*x23 + cc_2 - x8;
   const double x29 = Gc_2 + x28;
   const double x30 = fmin(fmax(x29, EXO_PC(37)), EXO_PC(38));
   const double x31 = -x30;
   const double x34 = -G_2 - c_2 + EXO_DIST_ON*(cos_q1_m_q2*par13*x9 + par13*sin_q1_m_q2*x11 + EXO_PC(16)) + EXO_PC(13)*q2dot - x31 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x32)
   ));
   const double M_x0_1_x = M_idet*(-M1_2*x34 + M2_2*x33);
   #endif
   EXO_DX(1) = EXO_XSEL(M_x0_1, M_x0_1_x);
   EXO_DX(2) = q2dot;
   #if !EXO_X
   const double M_x0_2 = M_idet*(plant_q_R1_1*x18 - M1_2*x22);
   #else
   const double M_x0_2_x = M_idet*(plant_q_R1_1*x34 - M1_2*x33);
   #endif
   EXO_DX(3) = EXO_XSEL(M_x0_2, M_x0_2_x);
   const double x5 = ctrl_q_A1_2*x1*q1dot;
   const double x6 = -x5;
   const double ctrl_q_tsum1 = -x5 - x6;
   #if EXO_X
   const double excess1 = x25 + x27;
   #endif
   EXO_DX(4) = EXO_XSEL(ctrl_q_tsum1 + x20 + x7, ctrl_q_tsum1 - excess1 + x24 + x7);
   #if EXO_X
   const double excess2 = x29 + x31;
   #endif
   EXO_DX(5) = EXO_XSEL(x16 + x6 + x8, -excess2 + x28 + x6 + x8);
   if (out) {
      out[0] = EXO_XSEL(x21, x26);
      out[1] = EXO_XSEL(x17, x30);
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

/* closed loop, beyond the paper: momentum DO, full state; do_full_state_momentum_paper_x (EXO_X 1): with plant friction and actuator limit
 *   state[6] (dx: its derivative): q1, q1dot, q2, q2dot, xi1, xi2 */
EXO_LOOP(do_full_state_momentum_paper)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M2_2 = EXO_PC(32), x1 = EXO_PC(6), cos_q2 = EXO_TRIG(3);
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + EXO_PC(29);
   const double M1_1 = EXO_PC(31) + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(18);
   const double x13 = plant_l1*sin_q1;
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(25) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(26) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(27) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(28) * EXO_STATE(3));
   const double x19 = EXO_PC(21)*q1_del1 + EXO_PC(19)*q2_del1;
   const double x21 = EXO_PC(24)*q1_del2 + EXO_PC(20)*q2_del2;
   const double plant_l2 = EXO_PC(17), sin_q2 = EXO_TRIG(2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x22 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x20 = cos_q1_m_q2*plant_l2;
   const double x29 = EXO_DIST_ON*(EXO_PC(15) + x19*(cos_q1*plant_l1 + x20) + x21*(x13 + x22));
   const double q2dot = EXO_STATE(3);
   const double x8 = sin_q2*x1;
   const double x9 = 2*q1dot;
   const double x10 = q2dot*q2dot;
   const double c_1 = EXO_PC(33)*sin_q2*x10 - q2dot*x8*x9;
   const double x12 = EXO_PC(30)*sin_q1_m_q2;
   const double G_1 = EXO_PC(35)*sin_q1 + EXO_PC(34)*x13 + x12;
   const double x15 = EXO_PC(54)*sin_q1;
   const double x16 = EXO_PC(56)*sin_q1_m_q2;
   const double Gc_1 = EXO_PC(60)*x15 + EXO_PC(61)*x15 + x16;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(2);
   const double x24 = EXO_PC(40)*(-q1d_dot + q1dot) + EXO_PC(41)*(EXO_STATE(0) - q1d) + EXO_REF(4);
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(3);
   const double x25 = EXO_PC(42)*(-q2d_dot + q2dot) + EXO_PC(43)*(EXO_STATE(2) - q2d) + EXO_REF(5);
   const double x5 = EXO_PC(50);
   const double x6 = cos_q2*x5;
   const double Mc1_1 = EXO_PC(57) + 2*x6;
   const double Mc1_2 = x6 + EXO_PC(55);
   const double x17 = EXO_PC(68)*(Mc1_1*q1dot + Mc1_2*q2dot - EXO_STATE(4));
   const double par11 = EXO_PC(59);
   const double x14 = sin_q2*x5;
   const double cc_1 = par11*sin_q2*x10 - q2dot*x14*x9;
   const double x30 = Mc1_1*x24 + Mc1_2*x25 + cc_1 - x17;
   const double x31 = Gc_1 + x30;
   #if !EXO_X
   const double x32 = -G_1 - c_1 + x29 + x31;
   #endif
   const double x23 = EXO_DIST_ON*(EXO_PC(16) - x19*x20 - x21*x22);
   const double x11 = q1dot*q1dot;
   const double c_2 = x11*x8;
   const double Mc2_2 = EXO_PC(58);
   const double x18 = EXO_PC(66)*(Mc1_2*q1dot + Mc2_2*q2dot - EXO_STATE(5));
   const double cc_2 = x11*x14;
   const double x26 = Mc1_2*x24 + Mc2_2*x25 + cc_2 - x18;
   const double x27 = x16 + x26;
   #if !EXO_X
   const double x28 = -x12 - c_2 + x23 + x27;
   const double M_x0_1 = M_idet*(-M1_2*x28 + M2_2*x32);
   #else
   const double friction_fc1 = EXO_PC(14), x41 = EXO_PC(10);
   const double x35 = fmin(fmax(x31, EXO_PC(36)), EXO_PC(39));
   const double x36 = -x35;
   const double x42 = -G_1 - c_1 + EXO_PC(11)*q1dot + x29 - x36 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x41)
   ));
   const double friction_fc2 = EXO_PC(22), par17 = EXO_PC(12);
   const double x39 = fmin(fmax(x27, EXO_PC(37)), EXO_PC(38));
   const double x40 = -x39;
   const double x43 = -x12 - c_2 + EXO_DIST_ON*(cos_q1_m_q2*par17*x19 + par17*sin_q1_m_q2*x21 + EXO_PC(16)) + EXO_PC(13)*q2dot - x40 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x41)
   ));
   const double M_x0_1_x = M_idet*(-M1_2*x43 + M2_2*x42);
   #endif
   EXO_DX(1) = EXO_XSEL(M_x0_1, M_x0_1_x);
   EXO_DX(2) = q2dot;
   #if !EXO_X
   const double M_x0_2 = M_idet*(M1_1*x28 - M1_2*x32);
   #else
   const double M_x0_2_x = M_idet*(M1_1*x43 - M1_2*x42);
   #endif
   EXO_DX(3) = EXO_XSEL(M_x0_2, M_x0_2_x);
   #if EXO_X
   const double excess1 = x31 + x36;
   #endif
   EXO_DX(4) = EXO_XSEL(x17 + x30, -excess1 + x17 + x30);
   #if EXO_X
   const double excess2 = x27 + x40;
   #endif
   EXO_DX(5) = EXO_XSEL(q1dot*(par11*q2dot*sin_q2 - q1dot*x14) + x18 + x26, -excess2 + q1dot*(par11*q2dot*sin_q2 + EXO_PC(77)*q1dot*sin_q2) + x18 + x26);
   if (out) {
      out[0] = EXO_XSEL(x31, x35);
      out[1] = EXO_XSEL(x27, x39);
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

/* closed loop, beyond the paper: HGO (27) -> momentum DO -> flatness law; hgo_do_momentum_lagrangian_x (EXO_X 1): with plant friction and actuator limit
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
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(18);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(25) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(26) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(27) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(28) * EXO_STATE(3));
   const double x9 = EXO_PC(21)*q1_del1 + EXO_PC(19)*q2_del1;
   const double x11 = EXO_PC(24)*q1_del2 + EXO_PC(20)*q2_del2;
   const double plant_l2 = EXO_PC(17);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x12 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x10 = cos_q1_m_q2*plant_l2;
   const double x26 = EXO_DIST_ON*(EXO_PC(15) + x11*(plant_l1*sin_q1 + x12) + x9*(cos_q1*plant_l1 + x10));
   const double plant_q_A1_2 = cos_q2*EXO_PC(5) + par1*sin_q2;
   const double q2dot = EXO_STATE(3);
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_csum2;
   const double plant_g = EXO_PC(23);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(3) + EXO_PC(1)*sin_q1_m_q2);
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(2) + EXO_PC(0)*sin_q1) + plant_q_Gsum2;
   const double cos_qhat1 = EXO_TRIG(5), sin_qhat1 = EXO_TRIG(4), cos_qhat2 = EXO_TRIG(7);
   const double sin_qhat2 = EXO_TRIG(6), ctrl_g = EXO_PC(54);
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*EXO_PC(47) + EXO_PC(45)*sin_qhat1_m_qhat2);
   const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*EXO_PC(46) + EXO_PC(44)*sin_qhat1) + ctrl_qhat_Gsum2;
   const double q1d_ddot = EXO_REF(4), q1d_dot = EXO_REF(2), what1 = EXO_STATE(5);
   const double x14 = -what1;
   #if !EXO_X
   const double x15 = EXO_PC(69)*(-q1d_dot - x14);
   #endif
   const double q1d = EXO_REF(0);
   const double x16 = -EXO_STATE(4);
   const double x17 = EXO_PC(70)*(-q1d - x16);
   #if !EXO_X
   const double x18 = q1d_ddot - x15 - x17;
   #endif
   const double q2d_ddot = EXO_REF(5), q2d_dot = EXO_REF(3), what2 = EXO_STATE(7);
   const double x1 = -what2;
   #if !EXO_X
   const double x19 = EXO_PC(65)*(-q2d_dot - x1);
   #endif
   const double q2d = EXO_REF(1);
   const double x20 = -EXO_STATE(6);
   const double x21 = EXO_PC(67)*(-q2d - x20);
   #if !EXO_X
   const double x22 = q2d_ddot - x19 - x21;
   #endif
   const double par4 = EXO_PC(50);
   const double ctrl_qhat_R1_2 = cos_qhat2*par4 + EXO_PC(51) + sin_qhat2*EXO_PC(48);
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 + EXO_PC(52);
   const double ctrl_qhat_A1_2 = cos_qhat2*EXO_PC(49) + par4*sin_qhat2;
   const double ctrl_qhat_w2 = what1 + x1;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_csum2;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   const double x5 = EXO_PC(68)*(ctrl_qhat_R1_1*what1 + Mc1_2*what2 - EXO_STATE(8));
   #if !EXO_X
   const double x27 = ctrl_qhat_R1_1*x18 + Mc1_2*x22 + ctrl_qhat_csum1 - x5;
   const double x28 = ctrl_qhat_Gsum1 + x27;
   const double x29 = -plant_q_Gsum1 - plant_q_csum1 + x26 + x28;
   #endif
   const double x13 = EXO_DIST_ON*(EXO_PC(16) - x10*x9 - x11*x12);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   const double Mc2_2 = EXO_PC(53);
   const double x6 = EXO_PC(66)*(Mc1_2*what1 + Mc2_2*what2 - EXO_STATE(9));
   const double cc_2 = -ctrl_qhat_csum2;
   #if !EXO_X
   const double x23 = Mc1_2*x18 + Mc2_2*x22 + cc_2 - x6;
   const double x24 = Gc_2 + x23;
   const double x25 = -G_2 - c_2 + x13 + x24;
   const double M_x0_1 = M_idet*(-M1_2*x25 + M2_2*x29);
   #else
   const double friction_fc1 = EXO_PC(14), x48 = EXO_PC(10);
   const double x32 = EXO_PC(69)*(-q1d_dot + what1);
   const double x35 = q1d_ddot - x17 - x32;
   const double x36 = EXO_PC(65)*(-q2d_dot + what2);
   const double x39 = q2d_ddot - x21 - x36;
   const double x40 = ctrl_qhat_R1_1*x35 + Mc1_2*x39 + ctrl_qhat_csum1 - x5;
   const double x41 = ctrl_qhat_Gsum1 + x40;
   const double x42 = fmin(fmax(x41, EXO_PC(36)), EXO_PC(39));
   const double x43 = -x42;
   const double x49 = -plant_q_Gsum1 - plant_q_csum1 + EXO_PC(11)*q1dot + x26 - x43 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x48)
   ));
   const double friction_fc2 = EXO_PC(22), par10 = EXO_PC(12);
   const double x44 = Mc1_2*x35 + Mc2_2*x39 + cc_2 - x6;
   const double x45 = Gc_2 + x44;
   const double x46 = fmin(fmax(x45, EXO_PC(37)), EXO_PC(38));
   const double x47 = -x46;
   const double x50 = -G_2 - c_2 + EXO_DIST_ON*(cos_q1_m_q2*par10*x9 + par10*sin_q1_m_q2*x11 + EXO_PC(16)) + EXO_PC(13)*q2dot - x47 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x48)
   ));
   const double M_x0_1_x = M_idet*(-M1_2*x50 + M2_2*x49);
   #endif
   EXO_DX(1) = EXO_XSEL(M_x0_1, M_x0_1_x);
   EXO_DX(2) = q2dot;
   #if !EXO_X
   const double M_x0_2 = M_idet*(plant_q_R1_1*x25 - M1_2*x29);
   #else
   const double M_x0_2_x = M_idet*(plant_q_R1_1*x50 - M1_2*x49);
   #endif
   EXO_DX(3) = EXO_XSEL(M_x0_2, M_x0_2_x);
   const double x30 = -EXO_STATE(0) - x16;
   EXO_DX(4) = EXO_PC(72)*x30 - x14;
   const double hgo_uses_tauhat = EXO_PC(76);
   const double Mc_det = ctrl_qhat_R1_1*Mc2_2 - (Mc1_2*Mc1_2);
   const double Mc_idet = 1.0/Mc_det;
   const double x7 = Mc1_2*x6 + EXO_PC(62)*x5;
   const double Mc_x0_1 = -Mc_idet*x7;
   #if !EXO_X
   const double Mc_x1_1 = Mc_idet*x7;
   #else
   const double excess1 = x41 + x43;
   const double x52 = -excess1 - x5;
   const double excess2 = x45 + x47;
   const double x51 = -excess2 - x6;
   const double Mc_x1_1_x = Mc_idet*(-Mc1_2*x51 + Mc2_2*x52);
   #endif
   EXO_DX(5) = EXO_XSEL(Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + EXO_PC(73)*x30 + q1d_ddot - x15 - x17, Mc_x0_1*hgo_uses_tauhat + Mc_x1_1_x + EXO_PC(73)*(-EXO_STATE(0) - x16) + q1d_ddot - x17 - x32);
   const double x31 = -EXO_STATE(2) - x20;
   EXO_DX(6) = EXO_PC(74)*x31 - x1;
   const double x8 = ctrl_qhat_R1_1*x6 - Mc1_2*x5;
   const double Mc_x0_2 = Mc_idet*x8;
   #if !EXO_X
   const double Mc_x1_2 = -Mc_idet*x8;
   #else
   const double Mc_x1_2_x = Mc_idet*(ctrl_qhat_R1_1*x51 - Mc1_2*x52);
   #endif
   EXO_DX(7) = EXO_XSEL(Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + EXO_PC(75)*x31 + q2d_ddot - x19 - x21, Mc_x0_2*hgo_uses_tauhat + Mc_x1_2_x + EXO_PC(75)*(-EXO_STATE(2) - x20) + q2d_ddot - x21 - x36);
   const double x3 = ctrl_qhat_A1_2*ctrl_qhat_w2*what1;
   const double x4 = -x3;
   const double ctrl_qhat_tsum1 = -x3 - x4;
   EXO_DX(8) = EXO_XSEL(ctrl_qhat_tsum1 + x27 + x5, ctrl_qhat_tsum1 - excess1 + x40 + x5);
   EXO_DX(9) = EXO_XSEL(x23 + x4 + x6, -excess2 + x4 + x44 + x6);
   if (out) {
      out[0] = EXO_XSEL(x28, x42);
      out[1] = EXO_XSEL(x24, x46);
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

/* closed loop, beyond the paper: HGO (27) -> momentum DO -> flatness law; hgo_do_momentum_paper_x (EXO_X 1): with plant friction and actuator limit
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
   const double M2_2 = EXO_PC(32), x1 = EXO_PC(6), cos_q2 = EXO_TRIG(3);
   const double x2 = cos_q2*x1;
   const double M1_2 = x2 + EXO_PC(29);
   const double M1_1 = EXO_PC(31) + 2*x2;
   const double M_det = M1_1*M2_2 - (M1_2*M1_2);
   const double M_idet = 1.0/M_det;
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(18);
   const double x10 = plant_l1*sin_q1;
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(25) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(26) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(27) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(28) * EXO_STATE(3));
   const double x18 = EXO_PC(21)*q1_del1 + EXO_PC(19)*q2_del1;
   const double x20 = EXO_PC(24)*q1_del2 + EXO_PC(20)*q2_del2;
   const double plant_l2 = EXO_PC(17), sin_q2 = EXO_TRIG(2);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double x21 = plant_l2*sin_q1_m_q2;
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x19 = cos_q1_m_q2*plant_l2;
   const double x36 = EXO_DIST_ON*(EXO_PC(15) + x18*(cos_q1*plant_l1 + x19) + x20*(x10 + x21));
   const double q2dot = EXO_STATE(3);
   const double x8 = sin_q2*x1;
   const double c_1 = EXO_PC(33)*sin_q2*(q2dot*q2dot) - 2*q1dot*q2dot*x8;
   const double x9 = EXO_PC(30)*sin_q1_m_q2;
   const double G_1 = EXO_PC(34)*x10 + EXO_PC(35)*sin_q1 + x9;
   const double sin_qhat1 = EXO_TRIG(4);
   const double x12 = EXO_PC(54)*sin_qhat1;
   const double cos_qhat2 = EXO_TRIG(7), sin_qhat2 = EXO_TRIG(6);
   const double sin_qhat1_m_qhat2 = -EXO_TRIG(5)*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double x13 = EXO_PC(56)*sin_qhat1_m_qhat2;
   const double Gc_1 = EXO_PC(60)*x12 + EXO_PC(61)*x12 + x13;
   const double q1d_ddot = EXO_REF(4), q1d_dot = EXO_REF(2), what1 = EXO_STATE(5);
   const double x23 = -what1;
   #if !EXO_X
   const double x24 = EXO_PC(69)*(-q1d_dot - x23);
   #endif
   const double q1d = EXO_REF(0);
   const double x25 = -EXO_STATE(4);
   const double x26 = EXO_PC(70)*(-q1d - x25);
   #if !EXO_X
   const double x27 = q1d_ddot - x24 - x26;
   #endif
   const double q2d_ddot = EXO_REF(5), q2d_dot = EXO_REF(3), what2 = EXO_STATE(7);
   const double x28 = -what2;
   #if !EXO_X
   const double x29 = EXO_PC(65)*(-q2d_dot - x28);
   #endif
   const double q2d = EXO_REF(1);
   const double x30 = -EXO_STATE(6);
   const double x31 = EXO_PC(67)*(-q2d - x30);
   #if !EXO_X
   const double x32 = q2d_ddot - x29 - x31;
   #endif
   const double x5 = EXO_PC(50);
   const double x6 = cos_qhat2*x5;
   const double Mc1_1 = EXO_PC(57) + 2*x6;
   const double Mc1_2 = x6 + EXO_PC(55);
   const double x14 = EXO_PC(68)*(Mc1_1*what1 + Mc1_2*what2 - EXO_STATE(8));
   const double par7 = EXO_PC(59);
   const double x11 = sin_qhat2*x5;
   const double cc_1 = par7*sin_qhat2*(what2*what2) - 2*what1*what2*x11;
   #if !EXO_X
   const double x37 = Mc1_1*x27 + Mc1_2*x32 + cc_1 - x14;
   const double x38 = Gc_1 + x37;
   const double x39 = -G_1 - c_1 + x36 + x38;
   #endif
   const double x22 = EXO_DIST_ON*(EXO_PC(16) - x18*x19 - x20*x21);
   const double c_2 = x8*(q1dot*q1dot);
   const double Mc2_2 = EXO_PC(58);
   const double x15 = EXO_PC(66)*(Mc1_2*what1 + Mc2_2*what2 - EXO_STATE(9));
   const double cc_2 = x11*(what1*what1);
   #if !EXO_X
   const double x33 = Mc1_2*x27 + Mc2_2*x32 + cc_2 - x15;
   const double x34 = x13 + x33;
   const double x35 = -x9 - c_2 + x22 + x34;
   const double M_x0_1 = M_idet*(-M1_2*x35 + M2_2*x39);
   #else
   const double friction_fc1 = EXO_PC(14), x58 = EXO_PC(10);
   const double x42 = EXO_PC(69)*(-q1d_dot + what1);
   const double x45 = q1d_ddot - x26 - x42;
   const double x46 = EXO_PC(65)*(-q2d_dot + what2);
   const double x49 = q2d_ddot - x31 - x46;
   const double x50 = Mc1_1*x45 + Mc1_2*x49 + cc_1 - x14;
   const double x51 = Gc_1 + x50;
   const double x52 = fmin(fmax(x51, EXO_PC(36)), EXO_PC(39));
   const double x53 = -x52;
   const double x59 = -G_1 - c_1 + EXO_PC(11)*q1dot + x36 - x53 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x58)
   ));
   const double friction_fc2 = EXO_PC(22), par14 = EXO_PC(12);
   const double x54 = Mc1_2*x45 + Mc2_2*x49 + cc_2 - x15;
   const double x55 = x13 + x54;
   const double x56 = fmin(fmax(x55, EXO_PC(37)), EXO_PC(38));
   const double x57 = -x56;
   const double x60 = -x9 - c_2 + EXO_DIST_ON*(cos_q1_m_q2*par14*x18 + par14*sin_q1_m_q2*x20 + EXO_PC(16)) + EXO_PC(13)*q2dot - x57 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x58)
   ));
   const double M_x0_1_x = M_idet*(-M1_2*x60 + M2_2*x59);
   #endif
   EXO_DX(1) = EXO_XSEL(M_x0_1, M_x0_1_x);
   EXO_DX(2) = q2dot;
   #if !EXO_X
   const double M_x0_2 = M_idet*(M1_1*x35 - M1_2*x39);
   #else
   const double M_x0_2_x = M_idet*(M1_1*x60 - M1_2*x59);
   #endif
   EXO_DX(3) = EXO_XSEL(M_x0_2, M_x0_2_x);
   const double x40 = -EXO_STATE(0) - x25;
   EXO_DX(4) = EXO_PC(72)*x40 - x23;
   const double hgo_uses_tauhat = EXO_PC(76);
   const double Mc_det = Mc1_1*Mc2_2 - (Mc1_2*Mc1_2);
   const double Mc_idet = 1.0/Mc_det;
   const double x16 = Mc1_2*x15 + EXO_PC(71)*x14;
   const double Mc_x0_1 = -Mc_idet*x16;
   #if !EXO_X
   const double Mc_x1_1 = Mc_idet*x16;
   #else
   const double excess1 = x51 + x53;
   const double x62 = -excess1 - x14;
   const double excess2 = x55 + x57;
   const double x61 = -excess2 - x15;
   const double Mc_x1_1_x = Mc_idet*(-Mc1_2*x61 + Mc2_2*x62);
   #endif
   EXO_DX(5) = EXO_XSEL(Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + EXO_PC(73)*x40 + q1d_ddot - x24 - x26, Mc_x0_1*hgo_uses_tauhat + Mc_x1_1_x + EXO_PC(73)*(-EXO_STATE(0) - x25) + q1d_ddot - x26 - x42);
   const double x41 = -EXO_STATE(2) - x30;
   EXO_DX(6) = EXO_PC(74)*x41 - x28;
   const double x17 = Mc1_1*x15 - Mc1_2*x14;
   const double Mc_x0_2 = Mc_idet*x17;
   #if !EXO_X
   const double Mc_x1_2 = -Mc_idet*x17;
   #else
   const double Mc_x1_2_x = Mc_idet*(Mc1_1*x61 - Mc1_2*x62);
   #endif
   EXO_DX(7) = EXO_XSEL(Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + EXO_PC(75)*x41 + q2d_ddot - x29 - x31, Mc_x0_2*hgo_uses_tauhat + Mc_x1_2_x + EXO_PC(75)*(-EXO_STATE(2) - x30) + q2d_ddot - x31 - x46);
   EXO_DX(8) = EXO_XSEL(x14 + x37, -excess1 + x14 + x50);
   EXO_DX(9) = EXO_XSEL(what1*(par7*sin_qhat2*what2 - what1*x11) + x15 + x33, -excess2 + what1*(EXO_PC(77)*sin_qhat2*what1 + par7*sin_qhat2*what2) + x15 + x54);
   if (out) {
      out[0] = EXO_XSEL(x38, x52);
      out[1] = EXO_XSEL(x34, x56);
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
