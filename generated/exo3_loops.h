/* Model exo3 (hip, knee and ankle: the paper's leg with a Winter-scaled foot) of exo3.toml: the closed loops' bodies, included by the scalar kernels and the lanes.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
/* Every loop's optional outputs out[18] (NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot */

#ifndef EXO_LANES_BODY
/* closed loop, the plant alone, tau = 0 (eq. 1)
 *   state[6] (dx: its derivative): q1, q1dot, q2, q2dot, q3, q3dot */
EXO_LOOP(passive_lagrangian)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_CARRY(4, 4, 5)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2) && EXO_FIT(4))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M3_3 = EXO_PC(25), par5 = EXO_PC(16), cos_q3 = EXO_TRIG(5), sin_q3 = EXO_TRIG(4);
   const double plant_q_R2_3 = cos_q3*EXO_PC(20) + par5*sin_q3 + EXO_PC(21);
   const double plant_q_R2_2 = EXO_PC(22) + 2*plant_q_R2_3;
   const double x5 = -plant_q_R2_3;
   const double x6 = x5*x5;
   const double par4 = EXO_PC(15), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par4 + plant_q_R2_3 + sin_q2_m_q3*EXO_PC(5);
   const double par2 = EXO_PC(13);
   const double plant_q_R1_2 = cos_q2*par2 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*EXO_PC(9) + x5;
   const double M1_2 = -plant_q_R1_2;
   const double x9 = M1_2*x5 - plant_q_R1_3*plant_q_R2_2;
   const double par12 = EXO_PC(26);
   const double x18 = M1_2*par12 + plant_q_R1_3*x5;
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(34);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(41) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(42) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(43) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(44) * EXO_STATE(3));
   const double q3_del1 = EXO_QDEL(4, EXO_STATE(4) - EXO_PC(45) * EXO_STATE(5));
   const double q3_del2 = EXO_QDEL(5, EXO_STATE(4) - EXO_PC(46) * EXO_STATE(5));
   const double x11 = EXO_PC(40)*q1_del2 + EXO_PC(37)*q2_del2 + EXO_PC(28)*q3_del2;
   const double x15 = EXO_PC(36)*q1_del1 + EXO_PC(35)*q2_del1 + EXO_PC(33)*q3_del1;
   const double plant_l2 = EXO_PC(32);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x19 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = EXO_PC(39);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x13 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x12 = cos_q1_m_q2_p_q3*EXO_PC(29);
   const double x10 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3;
   const double x20 = plant_l2*sin_q1_m_q2 + x10;
   const double x23 = EXO_PC(30) + x11*(plant_l1*sin_q1 + x20) + x15*(cos_q1*plant_l1 - x12 - x13 + x19);
   const double plant_q_A1_2 = cos_q2*EXO_PC(12) + par2*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*EXO_PC(14) + par4*sin_q2_m_q3;
   const double q2dot = EXO_STATE(3);
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = EXO_STATE(5);
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par5 + EXO_PC(17)*sin_q3;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = EXO_PC(38);
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*EXO_PC(4) + EXO_PC(24)*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(8) + EXO_PC(3)*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(7) + EXO_PC(2)*sin_q1) + plant_q_Gsum2;
   const double x24 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x23;
   const double x14 = x12 + x13;
   const double x21 = EXO_PC(31) - x11*x20 + x15*(x14 - x19);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double x22 = -G_2 - c_2 + EXO_DIST_ON*x21;
   const double x16 = EXO_PC(27) + x10*x11 - x14*x15;
   const double x17 = -plant_q_Gsum3 - plant_q_csum3 + EXO_DIST_ON*x16;
   const double plant_q_R1_1 = EXO_PC(23) + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x7 = M1_2*M1_2;
   const double x8 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x6 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x8 + par12*x7;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x17*x9 + x18*x22 + x24*(plant_q_R2_2*M3_3 - x6));
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double x25 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x17*x25 + x18*x24 + x22*(plant_q_R1_1*M3_3 - x8));
   EXO_DX(3) = M_x0_2;
   EXO_DX(4) = q3dot;
   const double M_x0_3 = M_idet*(x17*(plant_q_R1_1*plant_q_R2_2 - x7) + x22*x25 + x24*x9);
   EXO_DX(5) = M_x0_3;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = 0;
      out[3] = EXO_DIST_ON*x23;
      out[4] = EXO_DIST_ON*x21;
      out[5] = EXO_DIST_ON*x16;
      out[6] = 0;
      out[7] = 0;
      out[8] = 0;
      out[9] = 0;
      out[10] = 0;
      out[11] = 0;
      out[12] = EXO_REF(0);
      out[13] = EXO_REF(3);
      out[14] = EXO_REF(1);
      out[15] = EXO_REF(4);
      out[16] = EXO_REF(2);
      out[17] = EXO_REF(5);
   }
   EXO_END
}
#endif

#ifndef EXO_LANES_BODY
/* closed loop, with plant friction and actuator limit, the plant alone, tau = 0 (eq. 1)
 *   state[6] (dx: its derivative): q1, q1dot, q2, q2dot, q3, q3dot */
EXO_LOOP(passive_lagrangian_x)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_CARRY(4, 4, 5)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2) && EXO_FIT(4))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M3_3 = EXO_PC(25), par5 = EXO_PC(16), cos_q3 = EXO_TRIG(5), sin_q3 = EXO_TRIG(4);
   const double plant_q_R2_3 = cos_q3*EXO_PC(20) + par5*sin_q3 + EXO_PC(21);
   const double plant_q_R2_2 = EXO_PC(22) + 2*plant_q_R2_3;
   const double x5 = -plant_q_R2_3;
   const double x6 = x5*x5;
   const double par4 = EXO_PC(15), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par4 + plant_q_R2_3 + sin_q2_m_q3*EXO_PC(5);
   const double par2 = EXO_PC(13);
   const double plant_q_R1_2 = cos_q2*par2 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*EXO_PC(9) + x5;
   const double M1_2 = -plant_q_R1_2;
   const double x9 = M1_2*x5 - plant_q_R1_3*plant_q_R2_2;
   const double par12 = EXO_PC(26);
   const double x19 = M1_2*par12 + plant_q_R1_3*x5;
   const double friction_fc1 = EXO_PC(51), x10 = EXO_PC(47), plant_l1 = EXO_PC(34), cos_q1 = EXO_TRIG(1);
   const double sin_q1 = EXO_TRIG(0);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(41) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(42) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(43) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(44) * EXO_STATE(3));
   const double q3_del1 = EXO_QDEL(4, EXO_STATE(4) - EXO_PC(45) * EXO_STATE(5));
   const double q3_del2 = EXO_QDEL(5, EXO_STATE(4) - EXO_PC(46) * EXO_STATE(5));
   const double x12 = EXO_PC(40)*q1_del2 + EXO_PC(37)*q2_del2 + EXO_PC(28)*q3_del2;
   const double x16 = EXO_PC(36)*q1_del1 + EXO_PC(35)*q2_del1 + EXO_PC(33)*q3_del1;
   const double plant_l2 = EXO_PC(32);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x20 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = EXO_PC(39);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x14 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x13 = cos_q1_m_q2_p_q3*EXO_PC(29);
   const double x11 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3;
   const double x21 = plant_l2*sin_q1_m_q2 + x11;
   const double x24 = EXO_PC(30) + x12*(plant_l1*sin_q1 + x21) + x16*(cos_q1*plant_l1 - x13 - x14 + x20);
   const double plant_q_A1_2 = cos_q2*EXO_PC(12) + par2*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*EXO_PC(14) + par4*sin_q2_m_q3;
   const double q2dot = EXO_STATE(3);
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = EXO_STATE(5);
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par5 + EXO_PC(17)*sin_q3;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = EXO_PC(38);
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*EXO_PC(4) + EXO_PC(24)*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(8) + EXO_PC(3)*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(7) + EXO_PC(2)*sin_q1) + plant_q_Gsum2;
   const double x25 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x24 + EXO_PC(48)*q1dot - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x10)
   ));
   const double friction_fc2 = EXO_PC(52);
   const double x15 = x13 + x14;
   const double x22 = EXO_PC(31) - x12*x21 + x16*(x15 - x20);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double x23 = -G_2 - c_2 + EXO_DIST_ON*x22 + EXO_PC(49)*q2dot - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x10)
   ));
   const double friction_fc3 = EXO_PC(53);
   const double x17 = EXO_PC(27) + x11*x12 - x15*x16;
   const double x18 = -plant_q_Gsum3 - plant_q_csum3 + EXO_DIST_ON*x17 + EXO_PC(50)*q3dot - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x10)
   ));
   const double plant_q_R1_1 = EXO_PC(23) + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x7 = M1_2*M1_2;
   const double x8 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x6 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x8 + par12*x7;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x18*x9 + x19*x23 + x25*(plant_q_R2_2*M3_3 - x6));
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double x26 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x18*x26 + x19*x25 + x23*(plant_q_R1_1*M3_3 - x8));
   EXO_DX(3) = M_x0_2;
   EXO_DX(4) = q3dot;
   const double M_x0_3 = M_idet*(x18*(plant_q_R1_1*plant_q_R2_2 - x7) + x23*x26 + x25*x9);
   EXO_DX(5) = M_x0_3;
   if (out) {
      out[0] = 0;
      out[1] = 0;
      out[2] = 0;
      out[3] = EXO_DIST_ON*x24;
      out[4] = EXO_DIST_ON*x22;
      out[5] = EXO_DIST_ON*x17;
      out[6] = 0;
      out[7] = 0;
      out[8] = 0;
      out[9] = 0;
      out[10] = 0;
      out[11] = 0;
      out[12] = EXO_REF(0);
      out[13] = EXO_REF(3);
      out[14] = EXO_REF(1);
      out[15] = EXO_REF(4);
      out[16] = EXO_REF(2);
      out[17] = EXO_REF(5);
   }
   EXO_END
}
#endif

#ifndef EXO_LANES_BODY
/* closed loop, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   state[9] (dx: its derivative): q1, q1dot, q2, q2dot, q3, q3dot, u1, u2, u3 */
EXO_LOOP(driven_lagrangian)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_CARRY(4, 4, 5)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2) && EXO_FIT(4))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M3_3 = EXO_PC(25), par5 = EXO_PC(16), cos_q3 = EXO_TRIG(5), sin_q3 = EXO_TRIG(4);
   const double plant_q_R2_3 = cos_q3*EXO_PC(20) + par5*sin_q3 + EXO_PC(21);
   const double plant_q_R2_2 = EXO_PC(22) + 2*plant_q_R2_3;
   const double x5 = -plant_q_R2_3;
   const double x6 = x5*x5;
   const double par4 = EXO_PC(15), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par4 + plant_q_R2_3 + sin_q2_m_q3*EXO_PC(5);
   const double par2 = EXO_PC(13);
   const double plant_q_R1_2 = cos_q2*par2 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*EXO_PC(9) + x5;
   const double M1_2 = -plant_q_R1_2;
   const double x9 = M1_2*x5 - plant_q_R1_3*plant_q_R2_2;
   const double par12 = EXO_PC(26);
   const double x18 = M1_2*par12 + plant_q_R1_3*x5;
   const double u1 = EXO_STATE(6), cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(34);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(41) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(42) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(43) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(44) * EXO_STATE(3));
   const double q3_del1 = EXO_QDEL(4, EXO_STATE(4) - EXO_PC(45) * EXO_STATE(5));
   const double q3_del2 = EXO_QDEL(5, EXO_STATE(4) - EXO_PC(46) * EXO_STATE(5));
   const double x11 = EXO_PC(40)*q1_del2 + EXO_PC(37)*q2_del2 + EXO_PC(28)*q3_del2;
   const double x15 = EXO_PC(36)*q1_del1 + EXO_PC(35)*q2_del1 + EXO_PC(33)*q3_del1;
   const double plant_l2 = EXO_PC(32);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x19 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = EXO_PC(39);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x13 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x12 = cos_q1_m_q2_p_q3*EXO_PC(29);
   const double x10 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3;
   const double x20 = plant_l2*sin_q1_m_q2 + x10;
   const double x23 = EXO_PC(30) + x11*(plant_l1*sin_q1 + x20) + x15*(cos_q1*plant_l1 - x12 - x13 + x19);
   const double plant_q_A1_2 = cos_q2*EXO_PC(12) + par2*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*EXO_PC(14) + par4*sin_q2_m_q3;
   const double q2dot = EXO_STATE(3);
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = EXO_STATE(5);
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par5 + EXO_PC(17)*sin_q3;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = EXO_PC(38);
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*EXO_PC(4) + EXO_PC(24)*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(8) + EXO_PC(3)*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(7) + EXO_PC(2)*sin_q1) + plant_q_Gsum2;
   const double x24 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x23 + u1;
   const double u2 = EXO_STATE(7);
   const double x14 = x12 + x13;
   const double x21 = EXO_PC(31) - x11*x20 + x15*(x14 - x19);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double x22 = -G_2 - c_2 + EXO_DIST_ON*x21 + u2;
   const double u3 = EXO_STATE(8);
   const double x16 = EXO_PC(27) + x10*x11 - x14*x15;
   const double x17 = -plant_q_Gsum3 - plant_q_csum3 + EXO_DIST_ON*x16 + u3;
   const double plant_q_R1_1 = EXO_PC(23) + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x7 = M1_2*M1_2;
   const double x8 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x6 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x8 + par12*x7;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x17*x9 + x18*x22 + x24*(plant_q_R2_2*M3_3 - x6));
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double x25 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x17*x25 + x18*x24 + x22*(plant_q_R1_1*M3_3 - x8));
   EXO_DX(3) = M_x0_2;
   EXO_DX(4) = q3dot;
   const double M_x0_3 = M_idet*(x17*(plant_q_R1_1*plant_q_R2_2 - x7) + x22*x25 + x24*x9);
   EXO_DX(5) = M_x0_3;
   EXO_DX(6) = 0;
   EXO_DX(7) = 0;
   EXO_DX(8) = 0;
   if (out) {
      out[0] = u1;
      out[1] = u2;
      out[2] = u3;
      out[3] = EXO_DIST_ON*x23;
      out[4] = EXO_DIST_ON*x21;
      out[5] = EXO_DIST_ON*x16;
      out[6] = 0;
      out[7] = 0;
      out[8] = 0;
      out[9] = 0;
      out[10] = 0;
      out[11] = 0;
      out[12] = EXO_REF(0);
      out[13] = EXO_REF(3);
      out[14] = EXO_REF(1);
      out[15] = EXO_REF(4);
      out[16] = EXO_REF(2);
      out[17] = EXO_REF(5);
   }
   EXO_END
}
#endif

#ifndef EXO_LANES_BODY
/* closed loop, with plant friction and actuator limit, the plant with a held torque u (a sampled-data controller's zero-order hold)
 *   state[9] (dx: its derivative): q1, q1dot, q2, q2dot, q3, q3dot, u1, u2, u3 */
EXO_LOOP(driven_lagrangian_x)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_CARRY(4, 4, 5)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2) && EXO_FIT(4))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M3_3 = EXO_PC(25), par8 = EXO_PC(16), cos_q3 = EXO_TRIG(5), sin_q3 = EXO_TRIG(4);
   const double plant_q_R2_3 = cos_q3*EXO_PC(20) + EXO_PC(21) + par8*sin_q3;
   const double plant_q_R2_2 = EXO_PC(22) + 2*plant_q_R2_3;
   const double x5 = -plant_q_R2_3;
   const double x6 = x5*x5;
   const double par7 = EXO_PC(15), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par7 + plant_q_R2_3 + sin_q2_m_q3*EXO_PC(5);
   const double par5 = EXO_PC(13);
   const double plant_q_R1_2 = cos_q2*par5 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*EXO_PC(9) + x5;
   const double M1_2 = -plant_q_R1_2;
   const double x9 = M1_2*x5 - plant_q_R1_3*plant_q_R2_2;
   const double par15 = EXO_PC(26);
   const double x20 = M1_2*par15 + plant_q_R1_3*x5;
   const double friction_fc1 = EXO_PC(51), x11 = EXO_PC(47);
   const double x26 = fmin(fmax(EXO_STATE(6), EXO_PC(56)), EXO_PC(59));
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(34);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(41) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(42) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(43) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(44) * EXO_STATE(3));
   const double q3_del1 = EXO_QDEL(4, EXO_STATE(4) - EXO_PC(45) * EXO_STATE(5));
   const double q3_del2 = EXO_QDEL(5, EXO_STATE(4) - EXO_PC(46) * EXO_STATE(5));
   const double x13 = EXO_PC(40)*q1_del2 + EXO_PC(37)*q2_del2 + EXO_PC(28)*q3_del2;
   const double x17 = EXO_PC(36)*q1_del1 + EXO_PC(35)*q2_del1 + EXO_PC(33)*q3_del1;
   const double plant_l2 = EXO_PC(32);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x22 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = EXO_PC(39);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x15 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x14 = cos_q1_m_q2_p_q3*EXO_PC(29);
   const double x12 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3;
   const double x23 = plant_l2*sin_q1_m_q2 + x12;
   const double x27 = EXO_PC(30) + x13*(plant_l1*sin_q1 + x23) + x17*(cos_q1*plant_l1 - x14 - x15 + x22);
   const double plant_q_A1_2 = cos_q2*EXO_PC(12) + par5*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*EXO_PC(14) + par7*sin_q2_m_q3;
   const double q2dot = EXO_STATE(3);
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = EXO_STATE(5);
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par8 + EXO_PC(17)*sin_q3;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = EXO_PC(38);
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*EXO_PC(4) + EXO_PC(24)*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(8) + EXO_PC(3)*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(7) + EXO_PC(2)*sin_q1) + plant_q_Gsum2;
   const double x28 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x27 + EXO_PC(48)*q1dot + x26 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x11)
   ));
   const double friction_fc2 = EXO_PC(52);
   const double x21 = fmin(fmax(EXO_STATE(7), EXO_PC(55)), EXO_PC(58));
   const double x16 = x14 + x15;
   const double x24 = EXO_PC(31) - x13*x23 + x17*(x16 - x22);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double x25 = -G_2 - c_2 + EXO_DIST_ON*x24 + EXO_PC(49)*q2dot + x21 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x11)
   ));
   const double friction_fc3 = EXO_PC(53);
   const double x10 = fmin(fmax(EXO_STATE(8), EXO_PC(54)), EXO_PC(57));
   const double x18 = EXO_PC(27) + x12*x13 - x16*x17;
   const double x19 = -plant_q_Gsum3 - plant_q_csum3 + EXO_DIST_ON*x18 + EXO_PC(50)*q3dot + x10 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x11)
   ));
   const double plant_q_R1_1 = EXO_PC(23) + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x7 = M1_2*M1_2;
   const double x8 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x6 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x8 + par15*x7;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x19*x9 + x20*x25 + x28*(plant_q_R2_2*M3_3 - x6));
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double x29 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x19*x29 + x20*x28 + x25*(plant_q_R1_1*M3_3 - x8));
   EXO_DX(3) = M_x0_2;
   EXO_DX(4) = q3dot;
   const double M_x0_3 = M_idet*(x19*(plant_q_R1_1*plant_q_R2_2 - x7) + x25*x29 + x28*x9);
   EXO_DX(5) = M_x0_3;
   EXO_DX(6) = 0;
   EXO_DX(7) = 0;
   EXO_DX(8) = 0;
   if (out) {
      out[0] = x26;
      out[1] = x21;
      out[2] = x10;
      out[3] = EXO_DIST_ON*x27;
      out[4] = EXO_DIST_ON*x24;
      out[5] = EXO_DIST_ON*x18;
      out[6] = 0;
      out[7] = 0;
      out[8] = 0;
      out[9] = 0;
      out[10] = 0;
      out[11] = 0;
      out[12] = EXO_REF(0);
      out[13] = EXO_REF(3);
      out[14] = EXO_REF(1);
      out[15] = EXO_REF(4);
      out[16] = EXO_REF(2);
      out[17] = EXO_REF(5);
   }
   EXO_END
}
#endif

/* closed loop, section 6.1: flatness law (18-19) without DO
 *   state[6] (dx: its derivative): q1, q1dot, q2, q2dot, q3, q3dot */
EXO_LOOP(nominal_lagrangian)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_CARRY(4, 4, 5)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2) && EXO_FIT(4))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M3_3 = EXO_PC(25), par11 = EXO_PC(16), cos_q3 = EXO_TRIG(5), sin_q3 = EXO_TRIG(4);
   const double plant_q_R2_3 = cos_q3*EXO_PC(20) + par11*sin_q3 + EXO_PC(21);
   const double plant_q_R2_2 = EXO_PC(22) + 2*plant_q_R2_3;
   const double x8 = -plant_q_R2_3;
   const double x15 = x8*x8;
   const double par10 = EXO_PC(15), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par10 + plant_q_R2_3 + sin_q2_m_q3*EXO_PC(5);
   const double par8 = EXO_PC(13);
   const double plant_q_R1_2 = cos_q2*par8 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*EXO_PC(9) + x8;
   const double M1_2 = -plant_q_R1_2;
   const double x18 = M1_2*x8 - plant_q_R1_3*plant_q_R2_2;
   const double par29 = EXO_PC(26);
   const double x31 = M1_2*par29 + plant_q_R1_3*x8;
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(34);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(41) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(42) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(43) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(44) * EXO_STATE(3));
   const double q3_del1 = EXO_QDEL(4, EXO_STATE(4) - EXO_PC(45) * EXO_STATE(5));
   const double q3_del2 = EXO_QDEL(5, EXO_STATE(4) - EXO_PC(46) * EXO_STATE(5));
   const double x20 = EXO_PC(40)*q1_del2 + EXO_PC(37)*q2_del2 + EXO_PC(28)*q3_del2;
   const double x24 = EXO_PC(36)*q1_del1 + EXO_PC(35)*q2_del1 + EXO_PC(33)*q3_del1;
   const double plant_l2 = EXO_PC(32);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x32 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = EXO_PC(39);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x22 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x21 = cos_q1_m_q2_p_q3*EXO_PC(29);
   const double x19 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3;
   const double x33 = plant_l2*sin_q1_m_q2 + x19;
   const double x37 = EXO_DIST_ON*(EXO_PC(30) + x20*(plant_l1*sin_q1 + x33) + x24*(cos_q1*plant_l1 - x21 - x22 + x32));
   const double plant_q_A1_2 = cos_q2*EXO_PC(12) + par8*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*EXO_PC(14) + par10*sin_q2_m_q3;
   const double q2dot = EXO_STATE(3);
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double q3dot = EXO_STATE(5);
   const double plant_q_w3 = x1 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double x6 = q1dot*q1dot;
   const double plant_q_A2_3 = cos_q3*par11 + EXO_PC(17)*sin_q3;
   const double plant_q_csum3 = -plant_q_A1_3*x6 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*x6 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = EXO_PC(38);
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*EXO_PC(4) + EXO_PC(24)*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(8) + EXO_PC(3)*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(7) + EXO_PC(2)*sin_q1) + plant_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(3);
   const double x26 = EXO_PC(60)*(-q1d_dot + q1dot) + EXO_PC(61)*(EXO_STATE(0) - q1d) + EXO_REF(6);
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(4);
   const double x27 = EXO_PC(62)*(-q2d_dot - x0) + EXO_PC(63)*(EXO_STATE(2) - q2d) + EXO_REF(7);
   const double q3d = EXO_REF(2), q3d_dot = EXO_REF(5);
   const double x28 = EXO_PC(64)*(-q3d_dot + q3dot) + EXO_PC(65)*(EXO_STATE(4) - q3d) + EXO_REF(8);
   const double par21 = EXO_PC(80), par22 = EXO_PC(81);
   const double ctrl_q_R2_3 = cos_q3*EXO_PC(85) + par22*sin_q3 + EXO_PC(86);
   const double ctrl_q_R1_3 = cos_q2_m_q3*par21 + ctrl_q_R2_3 + sin_q2_m_q3*EXO_PC(70);
   const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + EXO_PC(87);
   const double par19 = EXO_PC(78);
   const double x14 = -ctrl_q_R2_3;
   const double ctrl_q_R1_2 = cos_q2*par19 + ctrl_q_R1_3 + ctrl_q_R2_2 + sin_q2*EXO_PC(74) + x14;
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + EXO_PC(88);
   const double ctrl_q_A1_2 = cos_q2*EXO_PC(77) + par19*sin_q2;
   const double ctrl_q_A1_3 = cos_q2_m_q3*EXO_PC(79) + par21*sin_q2_m_q3;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_w3 = x1 + q3dot;
   const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
   const double ctrl_q_A2_3 = cos_q3*par22 + EXO_PC(82)*sin_q3;
   const double ctrl_q_csum3 = -ctrl_q_A1_3*x6 - ctrl_q_A2_3*ctrl_q_wsq2;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x6 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
   const double ctrl_g = EXO_PC(91);
   const double ctrl_q_Gsum3 = ctrl_g*(cos_q1_m_q2_p_q3*EXO_PC(69) + EXO_PC(89)*sin_q1_m_q2_p_q3);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*EXO_PC(73) + EXO_PC(68)*sin_q1_m_q2) + ctrl_q_Gsum3;
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*EXO_PC(72) + EXO_PC(67)*sin_q1) + ctrl_q_Gsum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x38 = ctrl_q_Gsum1 + ctrl_q_R1_1*x26 + Mc1_2*x27 + ctrl_q_R1_3*x28 + ctrl_q_csum1;
   const double x39 = -plant_q_Gsum1 - plant_q_csum1 + x37 + x38;
   const double x23 = x21 + x22;
   const double x34 = EXO_DIST_ON*(EXO_PC(31) - x20*x33 + x24*(x23 - x32));
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x35 = Gc_2 + Mc1_2*x26 + ctrl_q_R2_2*x27 + x14*x28 + cc_2;
   const double x36 = -G_2 - c_2 + x34 + x35;
   const double x25 = EXO_DIST_ON*(EXO_PC(27) + x19*x20 - x23*x24);
   const double x29 = ctrl_q_Gsum3 + ctrl_q_R1_3*x26 + x14*x27 + EXO_PC(90)*x28 + ctrl_q_csum3;
   const double x30 = -plant_q_Gsum3 - plant_q_csum3 + x25 + x29;
   const double plant_q_R1_1 = EXO_PC(23) + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x16 = M1_2*M1_2;
   const double x17 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x15 + 2*M1_2*plant_q_R1_3*x8 - plant_q_R2_2*x17 + par29*x16;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x18*x30 + x31*x36 + x39*(plant_q_R2_2*M3_3 - x15));
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double x40 = -plant_q_R1_1*x8 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x30*x40 + x31*x39 + x36*(plant_q_R1_1*M3_3 - x17));
   EXO_DX(3) = M_x0_2;
   EXO_DX(4) = q3dot;
   const double M_x0_3 = M_idet*(x18*x39 + x30*(plant_q_R1_1*plant_q_R2_2 - x16) + x36*x40);
   EXO_DX(5) = M_x0_3;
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
   EXO_END
}

/* closed loop, with plant friction and actuator limit, section 6.1: flatness law (18-19) without DO
 *   state[6] (dx: its derivative): q1, q1dot, q2, q2dot, q3, q3dot */
EXO_LOOP(nominal_lagrangian_x)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_CARRY(4, 4, 5)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2) && EXO_FIT(4))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M3_3 = EXO_PC(25), par11 = EXO_PC(16), cos_q3 = EXO_TRIG(5), sin_q3 = EXO_TRIG(4);
   const double plant_q_R2_3 = cos_q3*EXO_PC(20) + par11*sin_q3 + EXO_PC(21);
   const double plant_q_R2_2 = EXO_PC(22) + 2*plant_q_R2_3;
   const double x8 = -plant_q_R2_3;
   const double x15 = x8*x8;
   const double par10 = EXO_PC(15), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par10 + plant_q_R2_3 + sin_q2_m_q3*EXO_PC(5);
   const double par8 = EXO_PC(13);
   const double plant_q_R1_2 = cos_q2*par8 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*EXO_PC(9) + x8;
   const double M1_2 = -plant_q_R1_2;
   const double x18 = M1_2*x8 - plant_q_R1_3*plant_q_R2_2;
   const double par29 = EXO_PC(26);
   const double x32 = M1_2*par29 + plant_q_R1_3*x8;
   const double friction_fc1 = EXO_PC(51), x19 = EXO_PC(47), plant_l1 = EXO_PC(34), cos_q1 = EXO_TRIG(1);
   const double sin_q1 = EXO_TRIG(0);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(41) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(42) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(43) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(44) * EXO_STATE(3));
   const double q3_del1 = EXO_QDEL(4, EXO_STATE(4) - EXO_PC(45) * EXO_STATE(5));
   const double q3_del2 = EXO_QDEL(5, EXO_STATE(4) - EXO_PC(46) * EXO_STATE(5));
   const double x21 = EXO_PC(40)*q1_del2 + EXO_PC(37)*q2_del2 + EXO_PC(28)*q3_del2;
   const double x25 = EXO_PC(36)*q1_del1 + EXO_PC(35)*q2_del1 + EXO_PC(33)*q3_del1;
   const double plant_l2 = EXO_PC(32);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x33 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = EXO_PC(39);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x23 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x22 = cos_q1_m_q2_p_q3*EXO_PC(29);
   const double x20 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3;
   const double x34 = plant_l2*sin_q1_m_q2 + x20;
   const double x38 = EXO_PC(30) + x21*(plant_l1*sin_q1 + x34) + x25*(cos_q1*plant_l1 - x22 - x23 + x33);
   const double plant_q_A1_2 = cos_q2*EXO_PC(12) + par8*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*EXO_PC(14) + par10*sin_q2_m_q3;
   const double q2dot = EXO_STATE(3);
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double q3dot = EXO_STATE(5);
   const double plant_q_w3 = x1 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double x6 = q1dot*q1dot;
   const double plant_q_A2_3 = cos_q3*par11 + EXO_PC(17)*sin_q3;
   const double plant_q_csum3 = -plant_q_A1_3*x6 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*x6 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = EXO_PC(38);
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*EXO_PC(4) + EXO_PC(24)*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(8) + EXO_PC(3)*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(7) + EXO_PC(2)*sin_q1) + plant_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(3);
   const double x27 = EXO_PC(60)*(-q1d_dot + q1dot) + EXO_PC(61)*(EXO_STATE(0) - q1d) + EXO_REF(6);
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(4);
   const double x28 = EXO_PC(62)*(-q2d_dot - x0) + EXO_PC(63)*(EXO_STATE(2) - q2d) + EXO_REF(7);
   const double q3d = EXO_REF(2), q3d_dot = EXO_REF(5);
   const double x29 = EXO_PC(64)*(-q3d_dot + q3dot) + EXO_PC(65)*(EXO_STATE(4) - q3d) + EXO_REF(8);
   const double par21 = EXO_PC(80), par22 = EXO_PC(81);
   const double ctrl_q_R2_3 = cos_q3*EXO_PC(85) + par22*sin_q3 + EXO_PC(86);
   const double ctrl_q_R1_3 = cos_q2_m_q3*par21 + ctrl_q_R2_3 + sin_q2_m_q3*EXO_PC(70);
   const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + EXO_PC(87);
   const double par19 = EXO_PC(78);
   const double x14 = -ctrl_q_R2_3;
   const double ctrl_q_R1_2 = cos_q2*par19 + ctrl_q_R1_3 + ctrl_q_R2_2 + sin_q2*EXO_PC(74) + x14;
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + EXO_PC(88);
   const double ctrl_q_A1_2 = cos_q2*EXO_PC(77) + par19*sin_q2;
   const double ctrl_q_A1_3 = cos_q2_m_q3*EXO_PC(79) + par21*sin_q2_m_q3;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_w3 = x1 + q3dot;
   const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
   const double ctrl_q_A2_3 = cos_q3*par22 + EXO_PC(82)*sin_q3;
   const double ctrl_q_csum3 = -ctrl_q_A1_3*x6 - ctrl_q_A2_3*ctrl_q_wsq2;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x6 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
   const double ctrl_g = EXO_PC(91);
   const double ctrl_q_Gsum3 = ctrl_g*(cos_q1_m_q2_p_q3*EXO_PC(69) + EXO_PC(89)*sin_q1_m_q2_p_q3);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*EXO_PC(73) + EXO_PC(68)*sin_q1_m_q2) + ctrl_q_Gsum3;
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*EXO_PC(72) + EXO_PC(67)*sin_q1) + ctrl_q_Gsum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x39 = fmin(fmax(ctrl_q_Gsum1 + ctrl_q_R1_1*x27 + Mc1_2*x28 + ctrl_q_R1_3*x29 + ctrl_q_csum1, EXO_PC(56)), EXO_PC(59));
   const double x40 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x38 + EXO_PC(48)*q1dot + x39 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x19)
   ));
   const double friction_fc2 = EXO_PC(52);
   const double x24 = x22 + x23;
   const double x35 = EXO_PC(31) - x21*x34 + x25*(x24 - x33);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x36 = fmin(fmax(Gc_2 + Mc1_2*x27 + ctrl_q_R2_2*x28 + x14*x29 + cc_2, EXO_PC(55)), EXO_PC(58));
   const double x37 = -G_2 - c_2 + EXO_DIST_ON*x35 + EXO_PC(49)*q2dot + x36 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x19)
   ));
   const double friction_fc3 = EXO_PC(53);
   const double x26 = EXO_PC(27) + x20*x21 - x24*x25;
   const double x30 = fmin(fmax(ctrl_q_Gsum3 + ctrl_q_R1_3*x27 + x14*x28 + EXO_PC(90)*x29 + ctrl_q_csum3, EXO_PC(54)), EXO_PC(57));
   const double x31 = -plant_q_Gsum3 - plant_q_csum3 + EXO_DIST_ON*x26 + EXO_PC(50)*q3dot + x30 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x19)
   ));
   const double plant_q_R1_1 = EXO_PC(23) + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x16 = M1_2*M1_2;
   const double x17 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x15 + 2*M1_2*plant_q_R1_3*x8 - plant_q_R2_2*x17 + par29*x16;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x18*x31 + x32*x37 + x40*(plant_q_R2_2*M3_3 - x15));
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double x41 = -plant_q_R1_1*x8 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x31*x41 + x32*x40 + x37*(plant_q_R1_1*M3_3 - x17));
   EXO_DX(3) = M_x0_2;
   EXO_DX(4) = q3dot;
   const double M_x0_3 = M_idet*(x18*x40 + x31*(plant_q_R1_1*plant_q_R2_2 - x16) + x37*x41);
   EXO_DX(5) = M_x0_3;
   if (out) {
      out[0] = x39;
      out[1] = x36;
      out[2] = x30;
      out[3] = EXO_DIST_ON*x38;
      out[4] = EXO_DIST_ON*x35;
      out[5] = EXO_DIST_ON*x26;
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
   EXO_END
}

/* closed loop, section 6.2: flatness law with DO (12), full state
 *   state[9] (dx: its derivative): q1, q1dot, q2, q2dot, q3, q3dot, z1, z2, z3 */
EXO_LOOP(do_full_state_lagrangian)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_CARRY(4, 4, 5)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2) && EXO_FIT(4))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M3_3 = EXO_PC(25), par11 = EXO_PC(16), cos_q3 = EXO_TRIG(5), sin_q3 = EXO_TRIG(4);
   const double plant_q_R2_3 = cos_q3*EXO_PC(20) + par11*sin_q3 + EXO_PC(21);
   const double plant_q_R2_2 = EXO_PC(22) + 2*plant_q_R2_3;
   const double x8 = -plant_q_R2_3;
   const double x15 = x8*x8;
   const double par10 = EXO_PC(15), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par10 + plant_q_R2_3 + sin_q2_m_q3*EXO_PC(5);
   const double par8 = EXO_PC(13);
   const double plant_q_R1_2 = cos_q2*par8 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*EXO_PC(9) + x8;
   const double M1_2 = -plant_q_R1_2;
   const double x18 = M1_2*x8 - plant_q_R1_3*plant_q_R2_2;
   const double par29 = EXO_PC(26);
   const double x34 = M1_2*par29 + plant_q_R1_3*x8;
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(34);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(41) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(42) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(43) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(44) * EXO_STATE(3));
   const double q3_del1 = EXO_QDEL(4, EXO_STATE(4) - EXO_PC(45) * EXO_STATE(5));
   const double q3_del2 = EXO_QDEL(5, EXO_STATE(4) - EXO_PC(46) * EXO_STATE(5));
   const double x20 = EXO_PC(40)*q1_del2 + EXO_PC(37)*q2_del2 + EXO_PC(28)*q3_del2;
   const double x24 = EXO_PC(36)*q1_del1 + EXO_PC(35)*q2_del1 + EXO_PC(33)*q3_del1;
   const double plant_l2 = EXO_PC(32);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x35 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = EXO_PC(39);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x22 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x21 = cos_q1_m_q2_p_q3*EXO_PC(29);
   const double x19 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3;
   const double x36 = plant_l2*sin_q1_m_q2 + x19;
   const double x40 = EXO_DIST_ON*(EXO_PC(30) + x20*(plant_l1*sin_q1 + x36) + x24*(cos_q1*plant_l1 - x21 - x22 + x35));
   const double plant_q_A1_2 = cos_q2*EXO_PC(12) + par8*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*EXO_PC(14) + par10*sin_q2_m_q3;
   const double q2dot = EXO_STATE(3);
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double q3dot = EXO_STATE(5);
   const double plant_q_w3 = x1 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double x6 = q1dot*q1dot;
   const double plant_q_A2_3 = cos_q3*par11 + EXO_PC(17)*sin_q3;
   const double plant_q_csum3 = -plant_q_A1_3*x6 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*x6 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = EXO_PC(38);
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*EXO_PC(4) + EXO_PC(24)*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(8) + EXO_PC(3)*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(7) + EXO_PC(2)*sin_q1) + plant_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(3);
   const double x26 = EXO_PC(97)*q1dot + EXO_STATE(6);
   const double x27 = EXO_PC(60)*(-q1d_dot + q1dot) + EXO_PC(61)*(EXO_STATE(0) - q1d) + EXO_REF(6) - x26;
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(4);
   const double x28 = EXO_PC(95)*q2dot + EXO_STATE(7);
   const double x29 = EXO_PC(62)*(-q2d_dot - x0) + EXO_PC(63)*(EXO_STATE(2) - q2d) + EXO_REF(7) - x28;
   const double q3d = EXO_REF(2), q3d_dot = EXO_REF(5);
   const double x30 = EXO_PC(96)*q3dot + EXO_STATE(8);
   const double x31 = EXO_PC(64)*(-q3d_dot + q3dot) + EXO_PC(65)*(EXO_STATE(4) - q3d) + EXO_REF(8) - x30;
   const double par21 = EXO_PC(80), par22 = EXO_PC(81);
   const double ctrl_q_R2_3 = cos_q3*EXO_PC(85) + par22*sin_q3 + EXO_PC(86);
   const double ctrl_q_R1_3 = cos_q2_m_q3*par21 + ctrl_q_R2_3 + sin_q2_m_q3*EXO_PC(70);
   const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + EXO_PC(87);
   const double par19 = EXO_PC(78);
   const double x14 = -ctrl_q_R2_3;
   const double ctrl_q_R1_2 = cos_q2*par19 + ctrl_q_R1_3 + ctrl_q_R2_2 + sin_q2*EXO_PC(74) + x14;
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + EXO_PC(88);
   const double ctrl_q_A1_2 = cos_q2*EXO_PC(77) + par19*sin_q2;
   const double ctrl_q_A1_3 = cos_q2_m_q3*EXO_PC(79) + par21*sin_q2_m_q3;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_w3 = x1 + q3dot;
   const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
   const double ctrl_q_A2_3 = cos_q3*par22 + EXO_PC(82)*sin_q3;
   const double ctrl_q_csum3 = -ctrl_q_A1_3*x6 - ctrl_q_A2_3*ctrl_q_wsq2;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x6 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
   const double ctrl_g = EXO_PC(91);
   const double ctrl_q_Gsum3 = ctrl_g*(cos_q1_m_q2_p_q3*EXO_PC(69) + EXO_PC(89)*sin_q1_m_q2_p_q3);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*EXO_PC(73) + EXO_PC(68)*sin_q1_m_q2) + ctrl_q_Gsum3;
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*EXO_PC(72) + EXO_PC(67)*sin_q1) + ctrl_q_Gsum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x41 = ctrl_q_Gsum1 + ctrl_q_R1_1*x27 + Mc1_2*x29 + ctrl_q_R1_3*x31 + ctrl_q_csum1;
   const double x42 = -plant_q_Gsum1 - plant_q_csum1 + x40 + x41;
   const double x23 = x21 + x22;
   const double x37 = EXO_DIST_ON*(EXO_PC(31) - x20*x36 + x24*(x23 - x35));
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x38 = Gc_2 + Mc1_2*x27 + ctrl_q_R2_2*x29 + x14*x31 + cc_2;
   const double x39 = -G_2 - c_2 + x37 + x38;
   const double x25 = EXO_DIST_ON*(EXO_PC(27) + x19*x20 - x23*x24);
   const double Mc3_3 = EXO_PC(90);
   const double x32 = ctrl_q_Gsum3 + ctrl_q_R1_3*x27 + x14*x29 + Mc3_3*x31 + ctrl_q_csum3;
   const double x33 = -plant_q_Gsum3 - plant_q_csum3 + x25 + x32;
   const double plant_q_R1_1 = EXO_PC(23) + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x16 = M1_2*M1_2;
   const double x17 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x15 + 2*M1_2*plant_q_R1_3*x8 - plant_q_R2_2*x17 + par29*x16;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x18*x33 + x34*x39 + x42*(plant_q_R2_2*M3_3 - x15));
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double x43 = -plant_q_R1_1*x8 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x33*x43 + x34*x42 + x39*(plant_q_R1_1*M3_3 - x17));
   EXO_DX(3) = M_x0_2;
   EXO_DX(4) = q3dot;
   const double M_x0_3 = M_idet*(x18*x42 + x33*(plant_q_R1_1*plant_q_R2_2 - x16) + x39*x43);
   EXO_DX(5) = M_x0_3;
   const double par30 = EXO_PC(92);
   EXO_DX(6) = par30*x26 + par30*x27;
   const double par31 = EXO_PC(93);
   EXO_DX(7) = par31*x28 + par31*x29;
   const double par32 = EXO_PC(94);
   EXO_DX(8) = par32*x30 + par32*x31;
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
   EXO_END
}

/* closed loop, with plant friction and actuator limit, section 6.2: flatness law with DO (12), full state
 *   state[9] (dx: its derivative): q1, q1dot, q2, q2dot, q3, q3dot, z1, z2, z3 */
EXO_LOOP(do_full_state_lagrangian_x)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_CARRY(4, 4, 5)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2) && EXO_FIT(4))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M3_3 = EXO_PC(25), par5 = EXO_PC(16), cos_q3 = EXO_TRIG(5), sin_q3 = EXO_TRIG(4);
   const double plant_q_R2_3 = cos_q3*EXO_PC(20) + par5*sin_q3 + EXO_PC(21);
   const double plant_q_R2_2 = EXO_PC(22) + 2*plant_q_R2_3;
   const double x8 = -plant_q_R2_3;
   const double x33 = x8*x8;
   const double par4 = EXO_PC(15), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par4 + plant_q_R2_3 + sin_q2_m_q3*EXO_PC(5);
   const double par2 = EXO_PC(13);
   const double plant_q_R1_2 = cos_q2*par2 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*EXO_PC(9) + x8;
   const double M1_2 = -plant_q_R1_2;
   const double x36 = M1_2*x8 - plant_q_R1_3*plant_q_R2_2;
   const double par23 = EXO_PC(26);
   const double x46 = M1_2*par23 + plant_q_R1_3*x8;
   const double friction_fc1 = EXO_PC(51), x37 = EXO_PC(47), plant_l1 = EXO_PC(34), cos_q1 = EXO_TRIG(1);
   const double sin_q1 = EXO_TRIG(0);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(41) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(42) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(43) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(44) * EXO_STATE(3));
   const double q3_del1 = EXO_QDEL(4, EXO_STATE(4) - EXO_PC(45) * EXO_STATE(5));
   const double q3_del2 = EXO_QDEL(5, EXO_STATE(4) - EXO_PC(46) * EXO_STATE(5));
   const double x39 = EXO_PC(40)*q1_del2 + EXO_PC(37)*q2_del2 + EXO_PC(28)*q3_del2;
   const double x43 = EXO_PC(36)*q1_del1 + EXO_PC(35)*q2_del1 + EXO_PC(33)*q3_del1;
   const double plant_l2 = EXO_PC(32);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x47 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = EXO_PC(39);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x41 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x40 = cos_q1_m_q2_p_q3*EXO_PC(29);
   const double x38 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3;
   const double x48 = plant_l2*sin_q1_m_q2 + x38;
   const double x51 = EXO_PC(30) + x39*(plant_l1*sin_q1 + x48) + x43*(cos_q1*plant_l1 - x40 - x41 + x47);
   const double plant_q_A1_2 = cos_q2*EXO_PC(12) + par2*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*EXO_PC(14) + par4*sin_q2_m_q3;
   const double q2dot = EXO_STATE(3);
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double q3dot = EXO_STATE(5);
   const double plant_q_w3 = x1 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double x6 = q1dot*q1dot;
   const double plant_q_A2_3 = cos_q3*par5 + EXO_PC(17)*sin_q3;
   const double plant_q_csum3 = -plant_q_A1_3*x6 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*x6 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = EXO_PC(38);
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*EXO_PC(4) + EXO_PC(24)*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(8) + EXO_PC(3)*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(7) + EXO_PC(2)*sin_q1) + plant_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(3);
   const double x15 = EXO_PC(97)*q1dot + EXO_STATE(6);
   const double x16 = EXO_PC(102)*(-q1d_dot + q1dot) + EXO_PC(103)*(EXO_STATE(0) - q1d) - EXO_REF(6) + x15;
   const double x17 = -x16;
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(4);
   const double x18 = EXO_PC(95)*q2dot + EXO_STATE(7);
   const double x19 = EXO_PC(99)*(-q2d_dot - x0) + EXO_PC(101)*(EXO_STATE(2) - q2d) - EXO_REF(7) + x18;
   const double x20 = -x19;
   const double q3d = EXO_REF(2), q3d_dot = EXO_REF(5);
   const double x21 = EXO_PC(96)*q3dot + EXO_STATE(8);
   const double x22 = EXO_PC(100)*(-q3d_dot + q3dot) + EXO_PC(104)*(EXO_STATE(4) - q3d) - EXO_REF(8) + x21;
   const double x23 = -x22;
   const double par15 = EXO_PC(80), par16 = EXO_PC(81);
   const double ctrl_q_R2_3 = cos_q3*EXO_PC(85) + par16*sin_q3 + EXO_PC(86);
   const double ctrl_q_R1_3 = cos_q2_m_q3*par15 + ctrl_q_R2_3 + sin_q2_m_q3*EXO_PC(70);
   const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + EXO_PC(87);
   const double par13 = EXO_PC(78);
   const double x14 = -ctrl_q_R2_3;
   const double ctrl_q_R1_2 = cos_q2*par13 + ctrl_q_R1_3 + ctrl_q_R2_2 + sin_q2*EXO_PC(74) + x14;
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + EXO_PC(88);
   const double ctrl_q_A1_2 = cos_q2*EXO_PC(77) + par13*sin_q2;
   const double ctrl_q_A1_3 = cos_q2_m_q3*EXO_PC(79) + par15*sin_q2_m_q3;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_w3 = x1 + q3dot;
   const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
   const double ctrl_q_A2_3 = cos_q3*par16 + EXO_PC(82)*sin_q3;
   const double ctrl_q_csum3 = -ctrl_q_A1_3*x6 - ctrl_q_A2_3*ctrl_q_wsq2;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x6 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
   const double ctrl_g = EXO_PC(91);
   const double ctrl_q_Gsum3 = ctrl_g*(cos_q1_m_q2_p_q3*EXO_PC(69) + EXO_PC(89)*sin_q1_m_q2_p_q3);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*EXO_PC(73) + EXO_PC(68)*sin_q1_m_q2) + ctrl_q_Gsum3;
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*EXO_PC(72) + EXO_PC(67)*sin_q1) + ctrl_q_Gsum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x24 = ctrl_q_Gsum1 + ctrl_q_R1_1*x17 + Mc1_2*x20 + ctrl_q_R1_3*x23 + ctrl_q_csum1;
   const double x25 = fmin(fmax(x24, EXO_PC(56)), EXO_PC(59));
   const double x26 = -x25;
   const double x52 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x51 + EXO_PC(48)*q1dot - x26 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x37)
   ));
   const double friction_fc2 = EXO_PC(52);
   const double x42 = x40 + x41;
   const double x49 = EXO_PC(31) - x39*x48 + x43*(x42 - x47);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x27 = Gc_2 + Mc1_2*x17 + ctrl_q_R2_2*x20 + x14*x23 + cc_2;
   const double x28 = fmin(fmax(x27, EXO_PC(55)), EXO_PC(58));
   const double x29 = -x28;
   const double x50 = -G_2 - c_2 + EXO_DIST_ON*x49 + EXO_PC(49)*q2dot - x29 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x37)
   ));
   const double friction_fc3 = EXO_PC(53);
   const double x44 = EXO_PC(27) + x38*x39 - x42*x43;
   const double Mc3_3 = EXO_PC(90);
   const double x30 = ctrl_q_Gsum3 + ctrl_q_R1_3*x17 + x14*x20 + Mc3_3*x23 + ctrl_q_csum3;
   const double x31 = fmin(fmax(x30, EXO_PC(54)), EXO_PC(57));
   const double x32 = -x31;
   const double x45 = -plant_q_Gsum3 - plant_q_csum3 + EXO_DIST_ON*x44 + EXO_PC(50)*q3dot - x32 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x37)
   ));
   const double plant_q_R1_1 = EXO_PC(23) + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x34 = M1_2*M1_2;
   const double x35 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x33 + 2*M1_2*plant_q_R1_3*x8 - plant_q_R2_2*x35 + par23*x34;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x36*x45 + x46*x50 + x52*(plant_q_R2_2*M3_3 - x33));
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double x53 = -plant_q_R1_1*x8 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x45*x53 + x46*x52 + x50*(plant_q_R1_1*M3_3 - x35));
   EXO_DX(3) = M_x0_2;
   EXO_DX(4) = q3dot;
   const double M_x0_3 = M_idet*(x36*x52 + x45*(plant_q_R1_1*plant_q_R2_2 - x34) + x50*x53);
   EXO_DX(5) = M_x0_3;
   const double par31 = EXO_PC(92);
   const double x54 = x14*x14;
   const double x58 = Mc1_2*x14 - ctrl_q_R1_3*ctrl_q_R2_2;
   const double par24 = EXO_PC(98);
   const double x57 = Mc1_2*par24 + ctrl_q_R1_3*x14;
   const double excess1 = x24 + x26;
   const double excess2 = x27 + x29;
   const double excess3 = x30 + x32;
   const double x55 = Mc1_2*Mc1_2;
   const double x56 = ctrl_q_R1_3*ctrl_q_R1_3;
   const double Mc_det = ctrl_q_R1_1*ctrl_q_R2_2*Mc3_3 - ctrl_q_R1_1*x54 + 2*Mc1_2*ctrl_q_R1_3*x14 - ctrl_q_R2_2*x56 + par24*x55;
   const double Mc_idet = 1.0/Mc_det;
   const double Mc_x0_1 = Mc_idet*(-excess1*(ctrl_q_R2_2*Mc3_3 - x54) - excess2*x57 - excess3*x58);
   EXO_DX(6) = par31*x15 + par31*(Mc_x0_1 - x16);
   const double par32 = EXO_PC(93);
   const double x59 = -ctrl_q_R1_1*x14 + Mc1_2*ctrl_q_R1_3;
   const double Mc_x0_2 = Mc_idet*(-excess1*x57 - excess2*(ctrl_q_R1_1*Mc3_3 - x56) - excess3*x59);
   EXO_DX(7) = par32*x18 + par32*(Mc_x0_2 - x19);
   const double par33 = EXO_PC(94);
   const double Mc_x0_3 = Mc_idet*(-excess1*x58 - excess2*x59 - excess3*(ctrl_q_R1_1*ctrl_q_R2_2 - x55));
   EXO_DX(8) = par33*x21 + par33*(Mc_x0_3 - x22);
   if (out) {
      out[0] = x25;
      out[1] = x28;
      out[2] = x31;
      out[3] = EXO_DIST_ON*x51;
      out[4] = EXO_DIST_ON*x49;
      out[5] = EXO_DIST_ON*x44;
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
   EXO_END
}

/* closed loop, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   state[15] (dx: its derivative): q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, z1, z2, z3 */
EXO_LOOP(hgo_do_lagrangian)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_CARRY(4, 4, 5)
   EXO_CARRY(6, 6, 7)
   EXO_CARRY(8, 8, 9)
   EXO_CARRY(10, 10, 11)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2) && EXO_FIT(4) && EXO_FIT(6) && EXO_FIT(8) && EXO_FIT(10))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M3_3 = EXO_PC(25), par5 = EXO_PC(16), cos_q3 = EXO_TRIG(5), sin_q3 = EXO_TRIG(4);
   const double plant_q_R2_3 = cos_q3*EXO_PC(20) + par5*sin_q3 + EXO_PC(21);
   const double plant_q_R2_2 = EXO_PC(22) + 2*plant_q_R2_3;
   const double x5 = -plant_q_R2_3;
   const double x13 = x5*x5;
   const double par4 = EXO_PC(15), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par4 + plant_q_R2_3 + sin_q2_m_q3*EXO_PC(5);
   const double par2 = EXO_PC(13);
   const double plant_q_R1_2 = cos_q2*par2 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*EXO_PC(9) + x5;
   const double M1_2 = -plant_q_R1_2;
   const double x16 = M1_2*x5 - plant_q_R1_3*plant_q_R2_2;
   const double par23 = EXO_PC(26);
   const double x40 = M1_2*par23 + plant_q_R1_3*x5;
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(34);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(41) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(42) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(43) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(44) * EXO_STATE(3));
   const double q3_del1 = EXO_QDEL(4, EXO_STATE(4) - EXO_PC(45) * EXO_STATE(5));
   const double q3_del2 = EXO_QDEL(5, EXO_STATE(4) - EXO_PC(46) * EXO_STATE(5));
   const double x18 = EXO_PC(40)*q1_del2 + EXO_PC(37)*q2_del2 + EXO_PC(28)*q3_del2;
   const double x22 = EXO_PC(36)*q1_del1 + EXO_PC(35)*q2_del1 + EXO_PC(33)*q3_del1;
   const double plant_l2 = EXO_PC(32);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x41 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = EXO_PC(39);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x20 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x19 = cos_q1_m_q2_p_q3*EXO_PC(29);
   const double x17 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3;
   const double x42 = plant_l2*sin_q1_m_q2 + x17;
   const double x46 = EXO_DIST_ON*(EXO_PC(30) + x18*(plant_l1*sin_q1 + x42) + x22*(cos_q1*plant_l1 - x19 - x20 + x41));
   const double plant_q_A1_2 = cos_q2*EXO_PC(12) + par2*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*EXO_PC(14) + par4*sin_q2_m_q3;
   const double q2dot = EXO_STATE(3);
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = EXO_STATE(5);
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par5 + EXO_PC(17)*sin_q3;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = EXO_PC(38);
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*EXO_PC(4) + EXO_PC(24)*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(8) + EXO_PC(3)*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(7) + EXO_PC(2)*sin_q1) + plant_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(3), what1 = EXO_STATE(7);
   const double x24 = -what1;
   const double x25 = -EXO_STATE(6);
   const double x26 = EXO_PC(97)*what1 + EXO_STATE(12);
   const double x27 = EXO_PC(102)*(-q1d_dot - x24) + EXO_PC(103)*(-q1d - x25) - EXO_REF(6) + x26;
   const double x28 = -x27;
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(4), what2 = EXO_STATE(9);
   const double x6 = -what2;
   const double x29 = -EXO_STATE(8);
   const double x30 = EXO_PC(95)*what2 + EXO_STATE(13);
   const double x31 = EXO_PC(99)*(-q2d_dot - x6) + EXO_PC(101)*(-q2d - x29) - EXO_REF(7) + x30;
   const double x32 = -x31;
   const double q3d = EXO_REF(2), q3d_dot = EXO_REF(5), what3 = EXO_STATE(11);
   const double x33 = -what3;
   const double x34 = -EXO_STATE(10);
   const double x35 = EXO_PC(96)*what3 + EXO_STATE(14);
   const double x36 = EXO_PC(100)*(-q3d_dot - x33) + EXO_PC(104)*(-q3d - x34) - EXO_REF(8) + x35;
   const double x37 = -x36;
   const double par15 = EXO_PC(80), cos_qhat2 = EXO_TRIG(9), cos_qhat3 = EXO_TRIG(11), sin_qhat2 = EXO_TRIG(8);
   const double sin_qhat3 = EXO_TRIG(10);
   const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double par16 = EXO_PC(81);
   const double ctrl_qhat_R2_3 = cos_qhat3*EXO_PC(85) + par16*sin_qhat3 + EXO_PC(86);
   const double ctrl_qhat_R1_3 = cos_qhat2_m_qhat3*par15 + ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*EXO_PC(70);
   const double ctrl_qhat_R2_2 = 2*ctrl_qhat_R2_3 + EXO_PC(87);
   const double par13 = EXO_PC(78);
   const double x12 = -ctrl_qhat_R2_3;
   const double ctrl_qhat_R1_2 = cos_qhat2*par13 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + sin_qhat2*EXO_PC(74) + x12;
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + EXO_PC(88);
   const double ctrl_qhat_A1_2 = cos_qhat2*EXO_PC(77) + par13*sin_qhat2;
   const double ctrl_qhat_A1_3 = cos_qhat2_m_qhat3*EXO_PC(79) + par15*sin_qhat2_m_qhat3;
   const double ctrl_qhat_w2 = what1 + x6;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
   const double ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
   const double ctrl_qhat_A2_3 = cos_qhat3*par16 + EXO_PC(82)*sin_qhat3;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
   const double cos_qhat1 = EXO_TRIG(7), sin_qhat1 = EXO_TRIG(6), ctrl_g = EXO_PC(91);
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double sin_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*sin_qhat3 + cos_qhat3*sin_qhat1_m_qhat2;
   const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const double ctrl_qhat_Gsum3 = ctrl_g*(cos_qhat1_m_qhat2_p_qhat3*EXO_PC(69) + EXO_PC(89)*sin_qhat1_m_qhat2_p_qhat3);
   const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*EXO_PC(73) + EXO_PC(68)*sin_qhat1_m_qhat2) + ctrl_qhat_Gsum3;
   const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*EXO_PC(72) + EXO_PC(67)*sin_qhat1) + ctrl_qhat_Gsum2;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   const double x47 = ctrl_qhat_Gsum1 + ctrl_qhat_R1_1*x28 + Mc1_2*x32 + ctrl_qhat_R1_3*x37 + ctrl_qhat_csum1;
   const double x48 = -plant_q_Gsum1 - plant_q_csum1 + x46 + x47;
   const double x21 = x19 + x20;
   const double x43 = EXO_DIST_ON*(EXO_PC(31) - x18*x42 + x22*(x21 - x41));
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_qhat_csum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   const double x44 = Gc_2 + Mc1_2*x28 + ctrl_qhat_R2_2*x32 + x12*x37 + cc_2;
   const double x45 = -G_2 - c_2 + x43 + x44;
   const double x23 = EXO_DIST_ON*(EXO_PC(27) + x17*x18 - x21*x22);
   const double Mc3_3 = EXO_PC(90);
   const double x38 = ctrl_qhat_Gsum3 + ctrl_qhat_R1_3*x28 + x12*x32 + Mc3_3*x37 + ctrl_qhat_csum3;
   const double x39 = -plant_q_Gsum3 - plant_q_csum3 + x23 + x38;
   const double plant_q_R1_1 = EXO_PC(23) + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x14 = M1_2*M1_2;
   const double x15 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x13 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x15 + par23*x14;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x16*x39 + x40*x45 + x48*(plant_q_R2_2*M3_3 - x13));
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double x49 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x39*x49 + x40*x48 + x45*(plant_q_R1_1*M3_3 - x15));
   EXO_DX(3) = M_x0_2;
   EXO_DX(4) = q3dot;
   const double M_x0_3 = M_idet*(x16*x48 + x39*(plant_q_R1_1*plant_q_R2_2 - x14) + x45*x49);
   EXO_DX(5) = M_x0_3;
   const double x50 = -EXO_STATE(0) - x25;
   EXO_DX(6) = EXO_PC(105)*x50 - x24;
   const double hgo_uses_tauhat = EXO_PC(111);
   EXO_DX(7) = hgo_uses_tauhat*x26 + EXO_PC(106)*x50 - x27;
   const double x51 = -EXO_STATE(2) - x29;
   EXO_DX(8) = EXO_PC(107)*x51 - x6;
   EXO_DX(9) = hgo_uses_tauhat*x30 + EXO_PC(108)*x51 - x31;
   const double x52 = -EXO_STATE(4) - x34;
   EXO_DX(10) = EXO_PC(109)*x52 - x33;
   EXO_DX(11) = hgo_uses_tauhat*x35 + EXO_PC(110)*x52 - x36;
   const double par30 = EXO_PC(92);
   EXO_DX(12) = par30*x26 + par30*x28;
   const double par31 = EXO_PC(93);
   EXO_DX(13) = par31*x30 + par31*x32;
   const double par32 = EXO_PC(94);
   EXO_DX(14) = par32*x35 + par32*x37;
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
   EXO_END
}

/* closed loop, with plant friction and actuator limit, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29)
 *   state[15] (dx: its derivative): q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, z1, z2, z3 */
EXO_LOOP(hgo_do_lagrangian_x)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_CARRY(4, 4, 5)
   EXO_CARRY(6, 6, 7)
   EXO_CARRY(8, 8, 9)
   EXO_CARRY(10, 10, 11)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2) && EXO_FIT(4) && EXO_FIT(6) && EXO_FIT(8) && EXO_FIT(10))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M3_3 = EXO_PC(25), par5 = EXO_PC(16), cos_q3 = EXO_TRIG(5), sin_q3 = EXO_TRIG(4);
   const double plant_q_R2_3 = cos_q3*EXO_PC(20) + par5*sin_q3 + EXO_PC(21);
   const double plant_q_R2_2 = EXO_PC(22) + 2*plant_q_R2_3;
   const double x5 = -plant_q_R2_3;
   const double x36 = x5*x5;
   const double par4 = EXO_PC(15), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par4 + plant_q_R2_3 + sin_q2_m_q3*EXO_PC(5);
   const double par2 = EXO_PC(13);
   const double plant_q_R1_2 = cos_q2*par2 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*EXO_PC(9) + x5;
   const double M1_2 = -plant_q_R1_2;
   const double x39 = M1_2*x5 - plant_q_R1_3*plant_q_R2_2;
   const double par23 = EXO_PC(26);
   const double x49 = M1_2*par23 + plant_q_R1_3*x5;
   const double friction_fc1 = EXO_PC(51), x40 = EXO_PC(47), plant_l1 = EXO_PC(34), cos_q1 = EXO_TRIG(1);
   const double sin_q1 = EXO_TRIG(0);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(41) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(42) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(43) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(44) * EXO_STATE(3));
   const double q3_del1 = EXO_QDEL(4, EXO_STATE(4) - EXO_PC(45) * EXO_STATE(5));
   const double q3_del2 = EXO_QDEL(5, EXO_STATE(4) - EXO_PC(46) * EXO_STATE(5));
   const double x42 = EXO_PC(40)*q1_del2 + EXO_PC(37)*q2_del2 + EXO_PC(28)*q3_del2;
   const double x46 = EXO_PC(36)*q1_del1 + EXO_PC(35)*q2_del1 + EXO_PC(33)*q3_del1;
   const double plant_l2 = EXO_PC(32);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x50 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = EXO_PC(39);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x44 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x43 = cos_q1_m_q2_p_q3*EXO_PC(29);
   const double x41 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3;
   const double x51 = plant_l2*sin_q1_m_q2 + x41;
   const double x54 = EXO_PC(30) + x42*(plant_l1*sin_q1 + x51) + x46*(cos_q1*plant_l1 - x43 - x44 + x50);
   const double plant_q_A1_2 = cos_q2*EXO_PC(12) + par2*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*EXO_PC(14) + par4*sin_q2_m_q3;
   const double q2dot = EXO_STATE(3);
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = EXO_STATE(5);
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par5 + EXO_PC(17)*sin_q3;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = EXO_PC(38);
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*EXO_PC(4) + EXO_PC(24)*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(8) + EXO_PC(3)*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(7) + EXO_PC(2)*sin_q1) + plant_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(3), what1 = EXO_STATE(7);
   const double x13 = -what1;
   const double x14 = -EXO_STATE(6);
   const double x15 = EXO_PC(97)*what1 + EXO_STATE(12);
   const double x16 = EXO_PC(102)*(-q1d_dot - x13) + EXO_PC(103)*(-q1d - x14) - EXO_REF(6) + x15;
   const double x17 = -x16;
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(4), what2 = EXO_STATE(9);
   const double x6 = -what2;
   const double x18 = -EXO_STATE(8);
   const double x19 = EXO_PC(95)*what2 + EXO_STATE(13);
   const double x20 = EXO_PC(99)*(-q2d_dot - x6) + EXO_PC(101)*(-q2d - x18) - EXO_REF(7) + x19;
   const double x21 = -x20;
   const double q3d = EXO_REF(2), q3d_dot = EXO_REF(5), what3 = EXO_STATE(11);
   const double x22 = -what3;
   const double x23 = -EXO_STATE(10);
   const double x24 = EXO_PC(96)*what3 + EXO_STATE(14);
   const double x25 = EXO_PC(100)*(-q3d_dot - x22) + EXO_PC(104)*(-q3d - x23) - EXO_REF(8) + x24;
   const double x26 = -x25;
   const double par15 = EXO_PC(80), cos_qhat2 = EXO_TRIG(9), cos_qhat3 = EXO_TRIG(11), sin_qhat2 = EXO_TRIG(8);
   const double sin_qhat3 = EXO_TRIG(10);
   const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double par16 = EXO_PC(81);
   const double ctrl_qhat_R2_3 = cos_qhat3*EXO_PC(85) + par16*sin_qhat3 + EXO_PC(86);
   const double ctrl_qhat_R1_3 = cos_qhat2_m_qhat3*par15 + ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*EXO_PC(70);
   const double ctrl_qhat_R2_2 = 2*ctrl_qhat_R2_3 + EXO_PC(87);
   const double par13 = EXO_PC(78);
   const double x12 = -ctrl_qhat_R2_3;
   const double ctrl_qhat_R1_2 = cos_qhat2*par13 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + sin_qhat2*EXO_PC(74) + x12;
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + EXO_PC(88);
   const double ctrl_qhat_A1_2 = cos_qhat2*EXO_PC(77) + par13*sin_qhat2;
   const double ctrl_qhat_A1_3 = cos_qhat2_m_qhat3*EXO_PC(79) + par15*sin_qhat2_m_qhat3;
   const double ctrl_qhat_w2 = what1 + x6;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
   const double ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
   const double ctrl_qhat_A2_3 = cos_qhat3*par16 + EXO_PC(82)*sin_qhat3;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
   const double cos_qhat1 = EXO_TRIG(7), sin_qhat1 = EXO_TRIG(6), ctrl_g = EXO_PC(91);
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double sin_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*sin_qhat3 + cos_qhat3*sin_qhat1_m_qhat2;
   const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const double ctrl_qhat_Gsum3 = ctrl_g*(cos_qhat1_m_qhat2_p_qhat3*EXO_PC(69) + EXO_PC(89)*sin_qhat1_m_qhat2_p_qhat3);
   const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*EXO_PC(73) + EXO_PC(68)*sin_qhat1_m_qhat2) + ctrl_qhat_Gsum3;
   const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*EXO_PC(72) + EXO_PC(67)*sin_qhat1) + ctrl_qhat_Gsum2;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   const double x27 = ctrl_qhat_Gsum1 + ctrl_qhat_R1_1*x17 + Mc1_2*x21 + ctrl_qhat_R1_3*x26 + ctrl_qhat_csum1;
   const double x28 = fmin(fmax(x27, EXO_PC(56)), EXO_PC(59));
   const double x29 = -x28;
   const double x55 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x54 + EXO_PC(48)*q1dot - x29 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x40)
   ));
   const double friction_fc2 = EXO_PC(52);
   const double x45 = x43 + x44;
   const double x52 = EXO_PC(31) - x42*x51 + x46*(x45 - x50);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_qhat_csum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   const double x30 = Gc_2 + Mc1_2*x17 + ctrl_qhat_R2_2*x21 + x12*x26 + cc_2;
   const double x31 = fmin(fmax(x30, EXO_PC(55)), EXO_PC(58));
   const double x32 = -x31;
   const double x53 = -G_2 - c_2 + EXO_DIST_ON*x52 + EXO_PC(49)*q2dot - x32 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x40)
   ));
   const double friction_fc3 = EXO_PC(53);
   const double x47 = EXO_PC(27) + x41*x42 - x45*x46;
   const double Mc3_3 = EXO_PC(90);
   const double x33 = ctrl_qhat_Gsum3 + ctrl_qhat_R1_3*x17 + x12*x21 + Mc3_3*x26 + ctrl_qhat_csum3;
   const double x34 = fmin(fmax(x33, EXO_PC(54)), EXO_PC(57));
   const double x35 = -x34;
   const double x48 = -plant_q_Gsum3 - plant_q_csum3 + EXO_DIST_ON*x47 + EXO_PC(50)*q3dot - x35 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x40)
   ));
   const double plant_q_R1_1 = EXO_PC(23) + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x37 = M1_2*M1_2;
   const double x38 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x36 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x38 + par23*x37;
   const double M_idet = 1.0/M_det;
   const double M_x0_1 = M_idet*(x39*x48 + x49*x53 + x55*(plant_q_R2_2*M3_3 - x36));
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double x56 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x48*x56 + x49*x55 + x53*(plant_q_R1_1*M3_3 - x38));
   EXO_DX(3) = M_x0_2;
   EXO_DX(4) = q3dot;
   const double M_x0_3 = M_idet*(x39*x55 + x48*(plant_q_R1_1*plant_q_R2_2 - x37) + x53*x56);
   EXO_DX(5) = M_x0_3;
   const double x66 = -EXO_STATE(0) - x14;
   EXO_DX(6) = EXO_PC(105)*x66 - x13;
   const double hgo_uses_tauhat = EXO_PC(111);
   const double x57 = x12*x12;
   const double x61 = Mc1_2*x12 - ctrl_qhat_R1_3*ctrl_qhat_R2_2;
   const double par24 = EXO_PC(98);
   const double x60 = Mc1_2*par24 + ctrl_qhat_R1_3*x12;
   const double excess1 = x27 + x29;
   const double excess2 = x30 + x32;
   const double excess3 = x33 + x35;
   const double x58 = Mc1_2*Mc1_2;
   const double x59 = ctrl_qhat_R1_3*ctrl_qhat_R1_3;
   const double Mc_det = ctrl_qhat_R1_1*ctrl_qhat_R2_2*Mc3_3 - ctrl_qhat_R1_1*x57 + 2*Mc1_2*ctrl_qhat_R1_3*x12 - ctrl_qhat_R2_2*x59 + par24*x58;
   const double Mc_idet = 1.0/Mc_det;
   const double x62 = Mc_idet*(-excess1*(ctrl_qhat_R2_2*Mc3_3 - x57) - excess2*x60 - excess3*x61);
   EXO_DX(7) = x62 + hgo_uses_tauhat*x15 + EXO_PC(106)*x66 - x16;
   const double x67 = -EXO_STATE(2) - x18;
   EXO_DX(8) = EXO_PC(107)*x67 - x6;
   const double x63 = -ctrl_qhat_R1_1*x12 + Mc1_2*ctrl_qhat_R1_3;
   const double x64 = Mc_idet*(-excess1*x60 - excess2*(ctrl_qhat_R1_1*Mc3_3 - x59) - excess3*x63);
   EXO_DX(9) = x64 + hgo_uses_tauhat*x19 + EXO_PC(108)*x67 - x20;
   const double x68 = -EXO_STATE(4) - x23;
   EXO_DX(10) = EXO_PC(109)*x68 - x22;
   const double x65 = Mc_idet*(-excess1*x61 - excess2*x63 - excess3*(ctrl_qhat_R1_1*ctrl_qhat_R2_2 - x58));
   EXO_DX(11) = x65 + hgo_uses_tauhat*x24 + EXO_PC(110)*x68 - x25;
   const double par37 = EXO_PC(92);
   EXO_DX(12) = par37*x15 + par37*(x62 - x16);
   const double par38 = EXO_PC(93);
   EXO_DX(13) = par38*x19 + par38*(x64 - x20);
   const double par39 = EXO_PC(94);
   EXO_DX(14) = par39*x24 + par39*(x65 - x25);
   if (out) {
      out[0] = x28;
      out[1] = x31;
      out[2] = x34;
      out[3] = EXO_DIST_ON*x54;
      out[4] = EXO_DIST_ON*x52;
      out[5] = EXO_DIST_ON*x47;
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
   EXO_END
}

/* closed loop, beyond the paper: momentum DO, full state
 *   state[9] (dx: its derivative): q1, q1dot, q2, q2dot, q3, q3dot, xi1, xi2, xi3 */
EXO_LOOP(do_full_state_momentum_lagrangian)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_CARRY(4, 4, 5)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2) && EXO_FIT(4))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M3_3 = EXO_PC(25), par11 = EXO_PC(16), cos_q3 = EXO_TRIG(5), sin_q3 = EXO_TRIG(4);
   const double plant_q_R2_3 = cos_q3*EXO_PC(20) + par11*sin_q3 + EXO_PC(21);
   const double plant_q_R2_2 = EXO_PC(22) + 2*plant_q_R2_3;
   const double x8 = -plant_q_R2_3;
   const double x18 = x8*x8;
   const double par10 = EXO_PC(15), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par10 + plant_q_R2_3 + sin_q2_m_q3*EXO_PC(5);
   const double par8 = EXO_PC(13);
   const double plant_q_R1_2 = cos_q2*par8 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*EXO_PC(9) + x8;
   const double M1_2 = -plant_q_R1_2;
   const double x27 = M1_2*x8 - plant_q_R1_3*plant_q_R2_2;
   const double par29 = EXO_PC(26);
   const double x41 = M1_2*par29 + plant_q_R1_3*x8;
   const double plant_q_R1_1 = EXO_PC(23) + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x19 = M1_2*M1_2;
   const double x20 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x18 + 2*M1_2*plant_q_R1_3*x8 - plant_q_R2_2*x20 + par29*x19;
   const double M_idet = 1.0/M_det;
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(34);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(41) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(42) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(43) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(44) * EXO_STATE(3));
   const double q3_del1 = EXO_QDEL(4, EXO_STATE(4) - EXO_PC(45) * EXO_STATE(5));
   const double q3_del2 = EXO_QDEL(5, EXO_STATE(4) - EXO_PC(46) * EXO_STATE(5));
   const double x29 = EXO_PC(40)*q1_del2 + EXO_PC(37)*q2_del2 + EXO_PC(28)*q3_del2;
   const double x33 = EXO_PC(36)*q1_del1 + EXO_PC(35)*q2_del1 + EXO_PC(33)*q3_del1;
   const double plant_l2 = EXO_PC(32);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x42 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = EXO_PC(39);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x31 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x30 = cos_q1_m_q2_p_q3*EXO_PC(29);
   const double x28 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3;
   const double x43 = plant_l2*sin_q1_m_q2 + x28;
   const double x48 = EXO_DIST_ON*(EXO_PC(30) + x29*(plant_l1*sin_q1 + x43) + x33*(cos_q1*plant_l1 - x30 - x31 + x42));
   const double plant_q_A1_2 = cos_q2*EXO_PC(12) + par8*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*EXO_PC(14) + par10*sin_q2_m_q3;
   const double q2dot = EXO_STATE(3);
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double q3dot = EXO_STATE(5);
   const double plant_q_w3 = x1 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double x6 = q1dot*q1dot;
   const double plant_q_A2_3 = cos_q3*par11 + EXO_PC(17)*sin_q3;
   const double plant_q_csum3 = -plant_q_A1_3*x6 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*x6 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = EXO_PC(38);
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*EXO_PC(4) + EXO_PC(24)*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(8) + EXO_PC(3)*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(7) + EXO_PC(2)*sin_q1) + plant_q_Gsum2;
   const double ctrl_g = EXO_PC(91);
   const double ctrl_q_Gsum3 = ctrl_g*(cos_q1_m_q2_p_q3*EXO_PC(69) + EXO_PC(89)*sin_q1_m_q2_p_q3);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*EXO_PC(73) + EXO_PC(68)*sin_q1_m_q2) + ctrl_q_Gsum3;
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*EXO_PC(72) + EXO_PC(67)*sin_q1) + ctrl_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(3);
   const double x35 = EXO_PC(60)*(-q1d_dot + q1dot) + EXO_PC(61)*(EXO_STATE(0) - q1d) + EXO_REF(6);
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(4);
   const double x36 = EXO_PC(62)*(-q2d_dot - x0) + EXO_PC(63)*(EXO_STATE(2) - q2d) + EXO_REF(7);
   const double q3d = EXO_REF(2), q3d_dot = EXO_REF(5);
   const double x37 = EXO_PC(64)*(-q3d_dot + q3dot) + EXO_PC(65)*(EXO_STATE(4) - q3d) + EXO_REF(8);
   const double par21 = EXO_PC(80), par22 = EXO_PC(81);
   const double ctrl_q_R2_3 = cos_q3*EXO_PC(85) + par22*sin_q3 + EXO_PC(86);
   const double ctrl_q_R1_3 = cos_q2_m_q3*par21 + ctrl_q_R2_3 + sin_q2_m_q3*EXO_PC(70);
   const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + EXO_PC(87);
   const double par19 = EXO_PC(78);
   const double x14 = -ctrl_q_R2_3;
   const double ctrl_q_R1_2 = cos_q2*par19 + ctrl_q_R1_3 + ctrl_q_R2_2 + sin_q2*EXO_PC(74) + x14;
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + EXO_PC(88);
   const double ctrl_q_A1_2 = cos_q2*EXO_PC(77) + par19*sin_q2;
   const double ctrl_q_A1_3 = cos_q2_m_q3*EXO_PC(79) + par21*sin_q2_m_q3;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_w3 = x1 + q3dot;
   const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
   const double ctrl_q_A2_3 = cos_q3*par22 + EXO_PC(82)*sin_q3;
   const double ctrl_q_csum3 = -ctrl_q_A1_3*x6 - ctrl_q_A2_3*ctrl_q_wsq2;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x6 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x21 = EXO_PC(97)*(ctrl_q_R1_1*q1dot + Mc1_2*q2dot + ctrl_q_R1_3*q3dot - EXO_STATE(6));
   const double x49 = ctrl_q_R1_1*x35 + Mc1_2*x36 + ctrl_q_R1_3*x37 + ctrl_q_csum1 - x21;
   const double x50 = ctrl_q_Gsum1 + x49;
   const double x51 = -plant_q_Gsum1 - plant_q_csum1 + x48 + x50;
   const double x32 = x30 + x31;
   const double x44 = EXO_DIST_ON*(EXO_PC(31) - x29*x43 + x33*(x32 - x42));
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x22 = EXO_PC(95)*(Mc1_2*q1dot + ctrl_q_R2_2*q2dot + x14*q3dot - EXO_STATE(7));
   const double cc_2 = -ctrl_q_csum2;
   const double x45 = Mc1_2*x35 + ctrl_q_R2_2*x36 + x14*x37 + cc_2 - x22;
   const double x46 = Gc_2 + x45;
   const double x47 = -G_2 - c_2 + x44 + x46;
   const double x34 = EXO_DIST_ON*(EXO_PC(27) + x28*x29 - x32*x33);
   const double Mc3_3 = EXO_PC(90);
   const double x23 = EXO_PC(96)*(ctrl_q_R1_3*q1dot + x14*q2dot + Mc3_3*q3dot - EXO_STATE(8));
   const double x38 = ctrl_q_R1_3*x35 + x14*x36 + Mc3_3*x37 + ctrl_q_csum3 - x23;
   const double x39 = ctrl_q_Gsum3 + x38;
   const double x40 = -plant_q_Gsum3 - plant_q_csum3 + x34 + x39;
   const double M_x0_1 = M_idet*(x27*x40 + x41*x47 + x51*(plant_q_R2_2*M3_3 - x18));
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double x52 = -plant_q_R1_1*x8 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x40*x52 + x41*x51 + x47*(plant_q_R1_1*M3_3 - x20));
   EXO_DX(3) = M_x0_2;
   EXO_DX(4) = q3dot;
   const double M_x0_3 = M_idet*(x27*x51 + x40*(plant_q_R1_1*plant_q_R2_2 - x19) + x47*x52);
   EXO_DX(5) = M_x0_3;
   const double ctrl_q_tsum3 = -ctrl_q_w3*(-ctrl_q_A1_3*q1dot - ctrl_q_A2_3*x1);
   const double ctrl_q_tsum2 = ctrl_q_tsum3 - x1*(-ctrl_q_A1_2*q1dot + ctrl_q_A2_3*ctrl_q_w3);
   const double ctrl_q_tsum1 = ctrl_q_tsum2 - q1dot*(ctrl_q_A1_2*x1 + ctrl_q_A1_3*ctrl_q_w3);
   EXO_DX(6) = ctrl_q_tsum1 + x21 + x49;
   EXO_DX(7) = -ctrl_q_tsum2 + x22 + x45;
   EXO_DX(8) = ctrl_q_tsum3 + x23 + x38;
   if (out) {
      out[0] = x50;
      out[1] = x46;
      out[2] = x39;
      out[3] = x48;
      out[4] = x44;
      out[5] = x34;
      const double x15 = x14*x14;
      const double x25 = Mc1_2*x14 - ctrl_q_R1_3*ctrl_q_R2_2;
      const double par30 = EXO_PC(98);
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
   EXO_END
}

/* closed loop, with plant friction and actuator limit, beyond the paper: momentum DO, full state
 *   state[9] (dx: its derivative): q1, q1dot, q2, q2dot, q3, q3dot, xi1, xi2, xi3 */
EXO_LOOP(do_full_state_momentum_lagrangian_x)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_CARRY(4, 4, 5)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2) && EXO_FIT(4))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M3_3 = EXO_PC(25), par11 = EXO_PC(16), cos_q3 = EXO_TRIG(5), sin_q3 = EXO_TRIG(4);
   const double plant_q_R2_3 = cos_q3*EXO_PC(20) + par11*sin_q3 + EXO_PC(21);
   const double plant_q_R2_2 = EXO_PC(22) + 2*plant_q_R2_3;
   const double x8 = -plant_q_R2_3;
   const double x18 = x8*x8;
   const double par10 = EXO_PC(15), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par10 + plant_q_R2_3 + sin_q2_m_q3*EXO_PC(5);
   const double par8 = EXO_PC(13);
   const double plant_q_R1_2 = cos_q2*par8 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*EXO_PC(9) + x8;
   const double M1_2 = -plant_q_R1_2;
   const double x42 = M1_2*x8 - plant_q_R1_3*plant_q_R2_2;
   const double par29 = EXO_PC(26);
   const double x52 = M1_2*par29 + plant_q_R1_3*x8;
   const double plant_q_R1_1 = EXO_PC(23) + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x19 = M1_2*M1_2;
   const double x20 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x18 + 2*M1_2*plant_q_R1_3*x8 - plant_q_R2_2*x20 + par29*x19;
   const double M_idet = 1.0/M_det;
   const double friction_fc1 = EXO_PC(51), x43 = EXO_PC(47), plant_l1 = EXO_PC(34), cos_q1 = EXO_TRIG(1);
   const double sin_q1 = EXO_TRIG(0);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(41) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(42) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(43) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(44) * EXO_STATE(3));
   const double q3_del1 = EXO_QDEL(4, EXO_STATE(4) - EXO_PC(45) * EXO_STATE(5));
   const double q3_del2 = EXO_QDEL(5, EXO_STATE(4) - EXO_PC(46) * EXO_STATE(5));
   const double x45 = EXO_PC(40)*q1_del2 + EXO_PC(37)*q2_del2 + EXO_PC(28)*q3_del2;
   const double x49 = EXO_PC(36)*q1_del1 + EXO_PC(35)*q2_del1 + EXO_PC(33)*q3_del1;
   const double plant_l2 = EXO_PC(32);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x53 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = EXO_PC(39);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x47 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x46 = cos_q1_m_q2_p_q3*EXO_PC(29);
   const double x44 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3;
   const double x54 = plant_l2*sin_q1_m_q2 + x44;
   const double x57 = EXO_PC(30) + x45*(plant_l1*sin_q1 + x54) + x49*(cos_q1*plant_l1 - x46 - x47 + x53);
   const double plant_q_A1_2 = cos_q2*EXO_PC(12) + par8*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*EXO_PC(14) + par10*sin_q2_m_q3;
   const double q2dot = EXO_STATE(3);
   const double x0 = -q2dot;
   const double x1 = q1dot + x0;
   const double plant_q_wsq2 = x1*x1;
   const double q3dot = EXO_STATE(5);
   const double plant_q_w3 = x1 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double x6 = q1dot*q1dot;
   const double plant_q_A2_3 = cos_q3*par11 + EXO_PC(17)*sin_q3;
   const double plant_q_csum3 = -plant_q_A1_3*x6 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*x6 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = EXO_PC(38);
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*EXO_PC(4) + EXO_PC(24)*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(8) + EXO_PC(3)*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(7) + EXO_PC(2)*sin_q1) + plant_q_Gsum2;
   const double ctrl_g = EXO_PC(91);
   const double ctrl_q_Gsum3 = ctrl_g*(cos_q1_m_q2_p_q3*EXO_PC(69) + EXO_PC(89)*sin_q1_m_q2_p_q3);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*EXO_PC(73) + EXO_PC(68)*sin_q1_m_q2) + ctrl_q_Gsum3;
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*EXO_PC(72) + EXO_PC(67)*sin_q1) + ctrl_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(3);
   const double x22 = EXO_PC(60)*(-q1d_dot + q1dot) + EXO_PC(61)*(EXO_STATE(0) - q1d) + EXO_REF(6);
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(4);
   const double x23 = EXO_PC(62)*(-q2d_dot - x0) + EXO_PC(63)*(EXO_STATE(2) - q2d) + EXO_REF(7);
   const double q3d = EXO_REF(2), q3d_dot = EXO_REF(5);
   const double x24 = EXO_PC(64)*(-q3d_dot + q3dot) + EXO_PC(65)*(EXO_STATE(4) - q3d) + EXO_REF(8);
   const double par21 = EXO_PC(80), par22 = EXO_PC(81);
   const double ctrl_q_R2_3 = cos_q3*EXO_PC(85) + par22*sin_q3 + EXO_PC(86);
   const double ctrl_q_R1_3 = cos_q2_m_q3*par21 + ctrl_q_R2_3 + sin_q2_m_q3*EXO_PC(70);
   const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + EXO_PC(87);
   const double par19 = EXO_PC(78);
   const double x14 = -ctrl_q_R2_3;
   const double ctrl_q_R1_2 = cos_q2*par19 + ctrl_q_R1_3 + ctrl_q_R2_2 + sin_q2*EXO_PC(74) + x14;
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + EXO_PC(88);
   const double ctrl_q_A1_2 = cos_q2*EXO_PC(77) + par19*sin_q2;
   const double ctrl_q_A1_3 = cos_q2_m_q3*EXO_PC(79) + par21*sin_q2_m_q3;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_w3 = x1 + q3dot;
   const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
   const double ctrl_q_A2_3 = cos_q3*par22 + EXO_PC(82)*sin_q3;
   const double ctrl_q_csum3 = -ctrl_q_A1_3*x6 - ctrl_q_A2_3*ctrl_q_wsq2;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x6 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x21 = EXO_PC(97)*(ctrl_q_R1_1*q1dot + Mc1_2*q2dot + ctrl_q_R1_3*q3dot - EXO_STATE(6));
   const double x25 = ctrl_q_R1_1*x22 + Mc1_2*x23 + ctrl_q_R1_3*x24 + ctrl_q_csum1 - x21;
   const double x26 = ctrl_q_Gsum1 + x25;
   const double x27 = fmin(fmax(x26, EXO_PC(56)), EXO_PC(59));
   const double x28 = -x27;
   const double x58 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x57 + EXO_PC(48)*q1dot - x28 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x43)
   ));
   const double friction_fc2 = EXO_PC(52);
   const double x48 = x46 + x47;
   const double x55 = EXO_PC(31) - x45*x54 + x49*(x48 - x53);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x29 = EXO_PC(95)*(Mc1_2*q1dot + ctrl_q_R2_2*q2dot + x14*q3dot - EXO_STATE(7));
   const double cc_2 = -ctrl_q_csum2;
   const double x30 = Mc1_2*x22 + ctrl_q_R2_2*x23 + x14*x24 + cc_2 - x29;
   const double x31 = Gc_2 + x30;
   const double x32 = fmin(fmax(x31, EXO_PC(55)), EXO_PC(58));
   const double x33 = -x32;
   const double x56 = -G_2 - c_2 + EXO_DIST_ON*x55 + EXO_PC(49)*q2dot - x33 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x43)
   ));
   const double friction_fc3 = EXO_PC(53);
   const double x50 = EXO_PC(27) + x44*x45 - x48*x49;
   const double Mc3_3 = EXO_PC(90);
   const double x34 = EXO_PC(96)*(ctrl_q_R1_3*q1dot + x14*q2dot + Mc3_3*q3dot - EXO_STATE(8));
   const double x38 = ctrl_q_R1_3*x22 + x14*x23 + Mc3_3*x24 + ctrl_q_csum3 - x34;
   const double x39 = ctrl_q_Gsum3 + x38;
   const double x40 = fmin(fmax(x39, EXO_PC(54)), EXO_PC(57));
   const double x41 = -x40;
   const double x51 = -plant_q_Gsum3 - plant_q_csum3 + EXO_DIST_ON*x50 + EXO_PC(50)*q3dot - x41 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x43)
   ));
   const double M_x0_1 = M_idet*(x42*x51 + x52*x56 + x58*(plant_q_R2_2*M3_3 - x18));
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double x59 = -plant_q_R1_1*x8 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x51*x59 + x52*x58 + x56*(plant_q_R1_1*M3_3 - x20));
   EXO_DX(3) = M_x0_2;
   EXO_DX(4) = q3dot;
   const double M_x0_3 = M_idet*(x42*x58 + x51*(plant_q_R1_1*plant_q_R2_2 - x19) + x56*x59);
   EXO_DX(5) = M_x0_3;
   const double ctrl_q_tsum3 = -ctrl_q_w3*(-ctrl_q_A1_3*q1dot - ctrl_q_A2_3*x1);
   const double ctrl_q_tsum2 = ctrl_q_tsum3 - x1*(-ctrl_q_A1_2*q1dot + ctrl_q_A2_3*ctrl_q_w3);
   const double ctrl_q_tsum1 = ctrl_q_tsum2 - q1dot*(ctrl_q_A1_2*x1 + ctrl_q_A1_3*ctrl_q_w3);
   const double excess1 = x26 + x28;
   EXO_DX(6) = ctrl_q_tsum1 - excess1 + x21 + x25;
   const double excess2 = x31 + x33;
   EXO_DX(7) = -ctrl_q_tsum2 - excess2 + x29 + x30;
   const double excess3 = x39 + x41;
   EXO_DX(8) = ctrl_q_tsum3 - excess3 + x34 + x38;
   if (out) {
      out[0] = x27;
      out[1] = x32;
      out[2] = x40;
      out[3] = EXO_DIST_ON*x57;
      out[4] = EXO_DIST_ON*x55;
      out[5] = EXO_DIST_ON*x50;
      const double x15 = x14*x14;
      const double x36 = Mc1_2*x14 - ctrl_q_R1_3*ctrl_q_R2_2;
      const double par30 = EXO_PC(98);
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
   EXO_END
}

/* closed loop, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   state[15] (dx: its derivative): q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, xi1, xi2, xi3 */
EXO_LOOP(hgo_do_momentum_lagrangian)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_CARRY(4, 4, 5)
   EXO_CARRY(6, 6, 7)
   EXO_CARRY(8, 8, 9)
   EXO_CARRY(10, 10, 11)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2) && EXO_FIT(4) && EXO_FIT(6) && EXO_FIT(8) && EXO_FIT(10))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M3_3 = EXO_PC(25), par5 = EXO_PC(16), cos_q3 = EXO_TRIG(5), sin_q3 = EXO_TRIG(4);
   const double plant_q_R2_3 = cos_q3*EXO_PC(20) + par5*sin_q3 + EXO_PC(21);
   const double plant_q_R2_2 = EXO_PC(22) + 2*plant_q_R2_3;
   const double x5 = -plant_q_R2_3;
   const double x16 = x5*x5;
   const double par4 = EXO_PC(15), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par4 + plant_q_R2_3 + sin_q2_m_q3*EXO_PC(5);
   const double par2 = EXO_PC(13);
   const double plant_q_R1_2 = cos_q2*par2 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*EXO_PC(9) + x5;
   const double M1_2 = -plant_q_R1_2;
   const double x28 = M1_2*x5 - plant_q_R1_3*plant_q_R2_2;
   const double par23 = EXO_PC(26);
   const double x53 = M1_2*par23 + plant_q_R1_3*x5;
   const double plant_q_R1_1 = EXO_PC(23) + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x17 = M1_2*M1_2;
   const double x18 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x16 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x18 + par23*x17;
   const double M_idet = 1.0/M_det;
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(34);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(41) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(42) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(43) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(44) * EXO_STATE(3));
   const double q3_del1 = EXO_QDEL(4, EXO_STATE(4) - EXO_PC(45) * EXO_STATE(5));
   const double q3_del2 = EXO_QDEL(5, EXO_STATE(4) - EXO_PC(46) * EXO_STATE(5));
   const double x30 = EXO_PC(40)*q1_del2 + EXO_PC(37)*q2_del2 + EXO_PC(28)*q3_del2;
   const double x34 = EXO_PC(36)*q1_del1 + EXO_PC(35)*q2_del1 + EXO_PC(33)*q3_del1;
   const double plant_l2 = EXO_PC(32);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x54 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = EXO_PC(39);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x32 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x31 = cos_q1_m_q2_p_q3*EXO_PC(29);
   const double x29 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3;
   const double x55 = plant_l2*sin_q1_m_q2 + x29;
   const double x60 = EXO_DIST_ON*(EXO_PC(30) + x30*(plant_l1*sin_q1 + x55) + x34*(cos_q1*plant_l1 - x31 - x32 + x54));
   const double plant_q_A1_2 = cos_q2*EXO_PC(12) + par2*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*EXO_PC(14) + par4*sin_q2_m_q3;
   const double q2dot = EXO_STATE(3);
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = EXO_STATE(5);
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par5 + EXO_PC(17)*sin_q3;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = EXO_PC(38);
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*EXO_PC(4) + EXO_PC(24)*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(8) + EXO_PC(3)*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(7) + EXO_PC(2)*sin_q1) + plant_q_Gsum2;
   const double cos_qhat1 = EXO_TRIG(7), sin_qhat1 = EXO_TRIG(6), cos_qhat2 = EXO_TRIG(9);
   const double sin_qhat2 = EXO_TRIG(8), ctrl_g = EXO_PC(91);
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double cos_qhat3 = EXO_TRIG(11), sin_qhat3 = EXO_TRIG(10);
   const double sin_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*sin_qhat3 + cos_qhat3*sin_qhat1_m_qhat2;
   const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const double ctrl_qhat_Gsum3 = ctrl_g*(cos_qhat1_m_qhat2_p_qhat3*EXO_PC(69) + EXO_PC(89)*sin_qhat1_m_qhat2_p_qhat3);
   const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*EXO_PC(73) + EXO_PC(68)*sin_qhat1_m_qhat2) + ctrl_qhat_Gsum3;
   const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*EXO_PC(72) + EXO_PC(67)*sin_qhat1) + ctrl_qhat_Gsum2;
   const double q1d_ddot = EXO_REF(6), q1d_dot = EXO_REF(3), what1 = EXO_STATE(7);
   const double x36 = -what1;
   const double x37 = EXO_PC(102)*(-q1d_dot - x36);
   const double q1d = EXO_REF(0);
   const double x38 = -EXO_STATE(6);
   const double x39 = EXO_PC(103)*(-q1d - x38);
   const double x40 = q1d_ddot - x37 - x39;
   const double q2d_ddot = EXO_REF(7), q2d_dot = EXO_REF(4), what2 = EXO_STATE(9);
   const double x6 = -what2;
   const double x41 = EXO_PC(99)*(-q2d_dot - x6);
   const double q2d = EXO_REF(1);
   const double x42 = -EXO_STATE(8);
   const double x43 = EXO_PC(101)*(-q2d - x42);
   const double x44 = q2d_ddot - x41 - x43;
   const double q3d_ddot = EXO_REF(8), q3d_dot = EXO_REF(5), what3 = EXO_STATE(11);
   const double x45 = -what3;
   const double x46 = EXO_PC(100)*(-q3d_dot - x45);
   const double q3d = EXO_REF(2);
   const double x47 = -EXO_STATE(10);
   const double x48 = EXO_PC(104)*(-q3d - x47);
   const double x49 = q3d_ddot - x46 - x48;
   const double par15 = EXO_PC(80);
   const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double par16 = EXO_PC(81);
   const double ctrl_qhat_R2_3 = cos_qhat3*EXO_PC(85) + par16*sin_qhat3 + EXO_PC(86);
   const double ctrl_qhat_R1_3 = cos_qhat2_m_qhat3*par15 + ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*EXO_PC(70);
   const double ctrl_qhat_R2_2 = 2*ctrl_qhat_R2_3 + EXO_PC(87);
   const double par13 = EXO_PC(78);
   const double x12 = -ctrl_qhat_R2_3;
   const double ctrl_qhat_R1_2 = cos_qhat2*par13 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + sin_qhat2*EXO_PC(74) + x12;
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + EXO_PC(88);
   const double ctrl_qhat_A1_2 = cos_qhat2*EXO_PC(77) + par13*sin_qhat2;
   const double ctrl_qhat_A1_3 = cos_qhat2_m_qhat3*EXO_PC(79) + par15*sin_qhat2_m_qhat3;
   const double ctrl_qhat_w2 = what1 + x6;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
   const double ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
   const double ctrl_qhat_A2_3 = cos_qhat3*par16 + EXO_PC(82)*sin_qhat3;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   const double x19 = EXO_PC(97)*(ctrl_qhat_R1_1*what1 + Mc1_2*what2 + ctrl_qhat_R1_3*what3 - EXO_STATE(12));
   const double x61 = ctrl_qhat_R1_1*x40 + Mc1_2*x44 + ctrl_qhat_R1_3*x49 + ctrl_qhat_csum1 - x19;
   const double x62 = ctrl_qhat_Gsum1 + x61;
   const double x63 = -plant_q_Gsum1 - plant_q_csum1 + x60 + x62;
   const double x33 = x31 + x32;
   const double x56 = EXO_DIST_ON*(EXO_PC(31) - x30*x55 + x34*(x33 - x54));
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   const double x20 = EXO_PC(95)*(Mc1_2*what1 + ctrl_qhat_R2_2*what2 + x12*what3 - EXO_STATE(13));
   const double cc_2 = -ctrl_qhat_csum2;
   const double x57 = Mc1_2*x40 + ctrl_qhat_R2_2*x44 + x12*x49 + cc_2 - x20;
   const double x58 = Gc_2 + x57;
   const double x59 = -G_2 - c_2 + x56 + x58;
   const double x35 = EXO_DIST_ON*(EXO_PC(27) + x29*x30 - x33*x34);
   const double Mc3_3 = EXO_PC(90);
   const double x21 = EXO_PC(96)*(ctrl_qhat_R1_3*what1 + x12*what2 + Mc3_3*what3 - EXO_STATE(14));
   const double x50 = ctrl_qhat_R1_3*x40 + x12*x44 + Mc3_3*x49 + ctrl_qhat_csum3 - x21;
   const double x51 = ctrl_qhat_Gsum3 + x50;
   const double x52 = -plant_q_Gsum3 - plant_q_csum3 + x35 + x51;
   const double M_x0_1 = M_idet*(x28*x52 + x53*x59 + x63*(plant_q_R2_2*M3_3 - x16));
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double x64 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x52*x64 + x53*x63 + x59*(plant_q_R1_1*M3_3 - x18));
   EXO_DX(3) = M_x0_2;
   EXO_DX(4) = q3dot;
   const double M_x0_3 = M_idet*(x28*x63 + x52*(plant_q_R1_1*plant_q_R2_2 - x17) + x59*x64);
   EXO_DX(5) = M_x0_3;
   const double x65 = -EXO_STATE(0) - x38;
   EXO_DX(6) = EXO_PC(105)*x65 - x36;
   const double hgo_uses_tauhat = EXO_PC(111), par24 = EXO_PC(98);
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
   EXO_DX(7) = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + EXO_PC(106)*x65 + q1d_ddot - x37 - x39;
   const double x66 = -EXO_STATE(2) - x42;
   EXO_DX(8) = EXO_PC(107)*x66 - x6;
   const double x25 = -ctrl_qhat_R1_1*x12 + Mc1_2*ctrl_qhat_R1_3;
   const double x26 = x19*x22 + x20*(ctrl_qhat_R1_1*Mc3_3 - x15) + x21*x25;
   const double Mc_x0_2 = Mc_idet*x26;
   const double Mc_x1_2 = -Mc_idet*x26;
   EXO_DX(9) = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + EXO_PC(108)*x66 + q2d_ddot - x41 - x43;
   const double x67 = -EXO_STATE(4) - x47;
   EXO_DX(10) = EXO_PC(109)*x67 - x45;
   const double x27 = x19*x23 + x20*x25 + x21*(ctrl_qhat_R1_1*ctrl_qhat_R2_2 - x14);
   const double Mc_x0_3 = Mc_idet*x27;
   const double Mc_x1_3 = -Mc_idet*x27;
   EXO_DX(11) = Mc_x0_3*hgo_uses_tauhat + Mc_x1_3 + EXO_PC(110)*x67 + q3d_ddot - x46 - x48;
   const double ctrl_qhat_tsum3 = -ctrl_qhat_w3*(-ctrl_qhat_A1_3*what1 - ctrl_qhat_A2_3*ctrl_qhat_w2);
   const double ctrl_qhat_tsum2 = ctrl_qhat_tsum3 - ctrl_qhat_w2*(-ctrl_qhat_A1_2*what1 + ctrl_qhat_A2_3*ctrl_qhat_w3);
   const double ctrl_qhat_tsum1 = ctrl_qhat_tsum2 - what1*(ctrl_qhat_A1_2*ctrl_qhat_w2 + ctrl_qhat_A1_3*ctrl_qhat_w3);
   EXO_DX(12) = ctrl_qhat_tsum1 + x19 + x61;
   EXO_DX(13) = -ctrl_qhat_tsum2 + x20 + x57;
   EXO_DX(14) = ctrl_qhat_tsum3 + x21 + x50;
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
   EXO_END
}

/* closed loop, with plant friction and actuator limit, beyond the paper: HGO (27) -> momentum DO -> flatness law
 *   state[15] (dx: its derivative): q1, q1dot, q2, q2dot, q3, q3dot, qhat1, what1, qhat2, what2, qhat3, what3, xi1, xi2, xi3 */
EXO_LOOP(hgo_do_momentum_lagrangian_x)
{
   EXO_BEGIN
   EXO_CARRY(0, 0, 1)
   EXO_CARRY(2, 2, 3)
   EXO_CARRY(4, 4, 5)
   EXO_CARRY(6, 6, 7)
   EXO_CARRY(8, 8, 9)
   EXO_CARRY(10, 10, 11)
   EXO_BIG(EXO_FIT(0) && EXO_FIT(2) && EXO_FIT(4) && EXO_FIT(6) && EXO_FIT(8) && EXO_FIT(10))
   const double q1dot = EXO_STATE(1);
   EXO_DX(0) = q1dot;
   const double M3_3 = EXO_PC(25), par5 = EXO_PC(16), cos_q3 = EXO_TRIG(5), sin_q3 = EXO_TRIG(4);
   const double plant_q_R2_3 = cos_q3*EXO_PC(20) + par5*sin_q3 + EXO_PC(21);
   const double plant_q_R2_2 = EXO_PC(22) + 2*plant_q_R2_3;
   const double x5 = -plant_q_R2_3;
   const double x16 = x5*x5;
   const double par4 = EXO_PC(15), cos_q2 = EXO_TRIG(3), sin_q2 = EXO_TRIG(2);
   const double sin_q2_m_q3 = -cos_q2*sin_q3 + cos_q3*sin_q2;
   const double cos_q2_m_q3 = cos_q2*cos_q3 + sin_q2*sin_q3;
   const double plant_q_R1_3 = cos_q2_m_q3*par4 + plant_q_R2_3 + sin_q2_m_q3*EXO_PC(5);
   const double par2 = EXO_PC(13);
   const double plant_q_R1_2 = cos_q2*par2 + plant_q_R1_3 + plant_q_R2_2 + sin_q2*EXO_PC(9) + x5;
   const double M1_2 = -plant_q_R1_2;
   const double x54 = M1_2*x5 - plant_q_R1_3*plant_q_R2_2;
   const double par23 = EXO_PC(26);
   const double x64 = M1_2*par23 + plant_q_R1_3*x5;
   const double plant_q_R1_1 = EXO_PC(23) + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x17 = M1_2*M1_2;
   const double x18 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x16 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x18 + par23*x17;
   const double M_idet = 1.0/M_det;
   const double friction_fc1 = EXO_PC(51), x55 = EXO_PC(47), plant_l1 = EXO_PC(34), cos_q1 = EXO_TRIG(1);
   const double sin_q1 = EXO_TRIG(0);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(41) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(42) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(43) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(44) * EXO_STATE(3));
   const double q3_del1 = EXO_QDEL(4, EXO_STATE(4) - EXO_PC(45) * EXO_STATE(5));
   const double q3_del2 = EXO_QDEL(5, EXO_STATE(4) - EXO_PC(46) * EXO_STATE(5));
   const double x57 = EXO_PC(40)*q1_del2 + EXO_PC(37)*q2_del2 + EXO_PC(28)*q3_del2;
   const double x61 = EXO_PC(36)*q1_del1 + EXO_PC(35)*q2_del1 + EXO_PC(33)*q3_del1;
   const double plant_l2 = EXO_PC(32);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x65 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = EXO_PC(39);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x59 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x58 = cos_q1_m_q2_p_q3*EXO_PC(29);
   const double x56 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3;
   const double x66 = plant_l2*sin_q1_m_q2 + x56;
   const double x69 = EXO_PC(30) + x57*(plant_l1*sin_q1 + x66) + x61*(cos_q1*plant_l1 - x58 - x59 + x65);
   const double plant_q_A1_2 = cos_q2*EXO_PC(12) + par2*sin_q2;
   const double plant_q_A1_3 = cos_q2_m_q3*EXO_PC(14) + par4*sin_q2_m_q3;
   const double q2dot = EXO_STATE(3);
   const double plant_q_w2 = q1dot - q2dot;
   const double plant_q_wsq2 = plant_q_w2*plant_q_w2;
   const double q3dot = EXO_STATE(5);
   const double plant_q_w3 = plant_q_w2 + q3dot;
   const double plant_q_wsq3 = plant_q_w3*plant_q_w3;
   const double plant_q_A2_3 = cos_q3*par5 + EXO_PC(17)*sin_q3;
   const double plant_q_wsq1 = q1dot*q1dot;
   const double plant_q_csum3 = -plant_q_A1_3*plant_q_wsq1 - plant_q_A2_3*plant_q_wsq2;
   const double plant_q_csum2 = -plant_q_A1_2*plant_q_wsq1 + plant_q_A2_3*plant_q_wsq3 + plant_q_csum3;
   const double plant_q_csum1 = plant_q_A1_2*plant_q_wsq2 + plant_q_A1_3*plant_q_wsq3 + plant_q_csum2;
   const double plant_g = EXO_PC(38);
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*EXO_PC(4) + EXO_PC(24)*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(8) + EXO_PC(3)*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(7) + EXO_PC(2)*sin_q1) + plant_q_Gsum2;
   const double cos_qhat1 = EXO_TRIG(7), sin_qhat1 = EXO_TRIG(6), cos_qhat2 = EXO_TRIG(9);
   const double sin_qhat2 = EXO_TRIG(8), ctrl_g = EXO_PC(91);
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double cos_qhat3 = EXO_TRIG(11), sin_qhat3 = EXO_TRIG(10);
   const double sin_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*sin_qhat3 + cos_qhat3*sin_qhat1_m_qhat2;
   const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const double ctrl_qhat_Gsum3 = ctrl_g*(cos_qhat1_m_qhat2_p_qhat3*EXO_PC(69) + EXO_PC(89)*sin_qhat1_m_qhat2_p_qhat3);
   const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*EXO_PC(73) + EXO_PC(68)*sin_qhat1_m_qhat2) + ctrl_qhat_Gsum3;
   const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*EXO_PC(72) + EXO_PC(67)*sin_qhat1) + ctrl_qhat_Gsum2;
   const double q1d_ddot = EXO_REF(6), q1d_dot = EXO_REF(3), what1 = EXO_STATE(7);
   const double x20 = -what1;
   const double x21 = EXO_PC(102)*(-q1d_dot - x20);
   const double q1d = EXO_REF(0);
   const double x22 = -EXO_STATE(6);
   const double x23 = EXO_PC(103)*(-q1d - x22);
   const double x24 = q1d_ddot - x21 - x23;
   const double q2d_ddot = EXO_REF(7), q2d_dot = EXO_REF(4), what2 = EXO_STATE(9);
   const double x6 = -what2;
   const double x25 = EXO_PC(99)*(-q2d_dot - x6);
   const double q2d = EXO_REF(1);
   const double x26 = -EXO_STATE(8);
   const double x27 = EXO_PC(101)*(-q2d - x26);
   const double x28 = q2d_ddot - x25 - x27;
   const double q3d_ddot = EXO_REF(8), q3d_dot = EXO_REF(5), what3 = EXO_STATE(11);
   const double x29 = -what3;
   const double x30 = EXO_PC(100)*(-q3d_dot - x29);
   const double q3d = EXO_REF(2);
   const double x31 = -EXO_STATE(10);
   const double x32 = EXO_PC(104)*(-q3d - x31);
   const double x33 = q3d_ddot - x30 - x32;
   const double par15 = EXO_PC(80);
   const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double par16 = EXO_PC(81);
   const double ctrl_qhat_R2_3 = cos_qhat3*EXO_PC(85) + par16*sin_qhat3 + EXO_PC(86);
   const double ctrl_qhat_R1_3 = cos_qhat2_m_qhat3*par15 + ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*EXO_PC(70);
   const double ctrl_qhat_R2_2 = 2*ctrl_qhat_R2_3 + EXO_PC(87);
   const double par13 = EXO_PC(78);
   const double x12 = -ctrl_qhat_R2_3;
   const double ctrl_qhat_R1_2 = cos_qhat2*par13 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + sin_qhat2*EXO_PC(74) + x12;
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + EXO_PC(88);
   const double ctrl_qhat_A1_2 = cos_qhat2*EXO_PC(77) + par13*sin_qhat2;
   const double ctrl_qhat_A1_3 = cos_qhat2_m_qhat3*EXO_PC(79) + par15*sin_qhat2_m_qhat3;
   const double ctrl_qhat_w2 = what1 + x6;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
   const double ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
   const double ctrl_qhat_A2_3 = cos_qhat3*par16 + EXO_PC(82)*sin_qhat3;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   const double x19 = EXO_PC(97)*(ctrl_qhat_R1_1*what1 + Mc1_2*what2 + ctrl_qhat_R1_3*what3 - EXO_STATE(12));
   const double x34 = ctrl_qhat_R1_1*x24 + Mc1_2*x28 + ctrl_qhat_R1_3*x33 + ctrl_qhat_csum1 - x19;
   const double x35 = ctrl_qhat_Gsum1 + x34;
   const double x36 = fmin(fmax(x35, EXO_PC(56)), EXO_PC(59));
   const double x37 = -x36;
   const double x70 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x69 + EXO_PC(48)*q1dot - x37 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x55)
   ));
   const double friction_fc2 = EXO_PC(52);
   const double x60 = x58 + x59;
   const double x67 = EXO_PC(31) - x57*x66 + x61*(x60 - x65);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   const double x38 = EXO_PC(95)*(Mc1_2*what1 + ctrl_qhat_R2_2*what2 + x12*what3 - EXO_STATE(13));
   const double cc_2 = -ctrl_qhat_csum2;
   const double x39 = Mc1_2*x24 + ctrl_qhat_R2_2*x28 + x12*x33 + cc_2 - x38;
   const double x40 = Gc_2 + x39;
   const double x41 = fmin(fmax(x40, EXO_PC(55)), EXO_PC(58));
   const double x42 = -x41;
   const double x68 = -G_2 - c_2 + EXO_DIST_ON*x67 + EXO_PC(49)*q2dot - x42 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x55)
   ));
   const double friction_fc3 = EXO_PC(53);
   const double x62 = EXO_PC(27) + x56*x57 - x60*x61;
   const double Mc3_3 = EXO_PC(90);
   const double x43 = EXO_PC(96)*(ctrl_qhat_R1_3*what1 + x12*what2 + Mc3_3*what3 - EXO_STATE(14));
   const double x50 = ctrl_qhat_R1_3*x24 + x12*x28 + Mc3_3*x33 + ctrl_qhat_csum3 - x43;
   const double x51 = ctrl_qhat_Gsum3 + x50;
   const double x52 = fmin(fmax(x51, EXO_PC(54)), EXO_PC(57));
   const double x53 = -x52;
   const double x63 = -plant_q_Gsum3 - plant_q_csum3 + EXO_DIST_ON*x62 + EXO_PC(50)*q3dot - x53 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x55)
   ));
   const double M_x0_1 = M_idet*(x54*x63 + x64*x68 + x70*(plant_q_R2_2*M3_3 - x16));
   EXO_DX(1) = M_x0_1;
   EXO_DX(2) = q2dot;
   const double x71 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
   const double M_x0_2 = M_idet*(x63*x71 + x64*x70 + x68*(plant_q_R1_1*M3_3 - x18));
   EXO_DX(3) = M_x0_2;
   EXO_DX(4) = q3dot;
   const double M_x0_3 = M_idet*(x54*x70 + x63*(plant_q_R1_1*plant_q_R2_2 - x17) + x68*x71);
   EXO_DX(5) = M_x0_3;
   const double x75 = -EXO_STATE(0) - x22;
   EXO_DX(6) = EXO_PC(105)*x75 - x20;
   const double hgo_uses_tauhat = EXO_PC(111);
   const double x45 = Mc1_2*x12 - ctrl_qhat_R1_3*ctrl_qhat_R2_2;
   const double par24 = EXO_PC(98);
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
   EXO_DX(7) = Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + EXO_PC(106)*x75 + q1d_ddot - x21 - x23;
   const double x76 = -EXO_STATE(2) - x26;
   EXO_DX(8) = EXO_PC(107)*x76 - x6;
   const double x47 = -ctrl_qhat_R1_1*x12 + Mc1_2*ctrl_qhat_R1_3;
   const double x48 = ctrl_qhat_R1_1*Mc3_3 - x15;
   const double Mc_x0_2 = Mc_idet*(x19*x44 + x38*x48 + x43*x47);
   const double Mc_x1_2 = Mc_idet*(x44*x74 + x47*x73 + x48*x72);
   EXO_DX(9) = Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + EXO_PC(108)*x76 + q2d_ddot - x25 - x27;
   const double x77 = -EXO_STATE(4) - x31;
   EXO_DX(10) = EXO_PC(109)*x77 - x29;
   const double x49 = ctrl_qhat_R1_1*ctrl_qhat_R2_2 - x14;
   const double Mc_x0_3 = Mc_idet*(x19*x45 + x38*x47 + x43*x49);
   const double Mc_x1_3 = Mc_idet*(x45*x74 + x47*x72 + x49*x73);
   EXO_DX(11) = Mc_x0_3*hgo_uses_tauhat + Mc_x1_3 + EXO_PC(110)*x77 + q3d_ddot - x30 - x32;
   const double ctrl_qhat_tsum3 = -ctrl_qhat_w3*(-ctrl_qhat_A1_3*what1 - ctrl_qhat_A2_3*ctrl_qhat_w2);
   const double ctrl_qhat_tsum2 = ctrl_qhat_tsum3 - ctrl_qhat_w2*(-ctrl_qhat_A1_2*what1 + ctrl_qhat_A2_3*ctrl_qhat_w3);
   const double ctrl_qhat_tsum1 = ctrl_qhat_tsum2 - what1*(ctrl_qhat_A1_2*ctrl_qhat_w2 + ctrl_qhat_A1_3*ctrl_qhat_w3);
   EXO_DX(12) = ctrl_qhat_tsum1 - excess1 + x19 + x34;
   EXO_DX(13) = -ctrl_qhat_tsum2 - excess2 + x38 + x39;
   EXO_DX(14) = ctrl_qhat_tsum3 - excess3 + x43 + x50;
   if (out) {
      out[0] = x36;
      out[1] = x41;
      out[2] = x52;
      out[3] = EXO_DIST_ON*x69;
      out[4] = EXO_DIST_ON*x67;
      out[5] = EXO_DIST_ON*x62;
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
   EXO_END
}
