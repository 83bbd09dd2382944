/* Model exo3 (hip, knee and ankle: the paper's leg with a Winter-scaled foot) of exo3.toml: the closed loops' bodies, included by the scalar kernels and the lanes.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
/* Every loop's optional outputs out[18] (NULL: not computed): tau1, tau2, tau3, tau_d1, tau_d2, tau_d3, tauhat1, tauhat2, tauhat3, tauhat_d1, tauhat_d2, tauhat_d3, q1d, q1d_dot, q2d, q2d_dot, q3d, q3d_dot */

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
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(41);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(49) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(50) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(51) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(52) * EXO_STATE(3));
   const double q3_del1 = EXO_QDEL(4, EXO_STATE(4) - EXO_PC(53) * EXO_STATE(5));
   const double q3_del2 = EXO_QDEL(5, EXO_STATE(4) - EXO_PC(54) * EXO_STATE(5));
   const double x11 = EXO_PC(37)*q1_del2 + EXO_PC(44)*q2_del2 + EXO_PC(33)*q3_del2;
   const double x15 = EXO_PC(43)*q1_del1 + EXO_PC(42)*q2_del1 + EXO_PC(40)*q3_del1;
   const double plant_l2 = EXO_PC(36);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x19 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = EXO_PC(47);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x13 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x12 = cos_q1_m_q2_p_q3*EXO_PC(39);
   const double x10 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3;
   const double x20 = plant_l2*sin_q1_m_q2 + x10;
   const double x23 = EXO_PC(34) + x11*(plant_l1*sin_q1 + x20) + x15*(cos_q1*plant_l1 - x12 - x13 + x19);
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
   const double plant_g = EXO_PC(46);
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*EXO_PC(4) + EXO_PC(24)*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(8) + EXO_PC(3)*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(7) + EXO_PC(2)*sin_q1) + plant_q_Gsum2;
   #if !EXO_X
   const double x24 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x23;
   #endif
   const double x14 = x12 + x13;
   const double x21 = EXO_PC(35) - x11*x20 + x15*(x14 - x19);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   #if !EXO_X
   const double x22 = -G_2 - c_2 + EXO_DIST_ON*x21;
   #endif
   const double x16 = EXO_PC(32) + x10*x11 - x14*x15;
   #if !EXO_X
   const double x17 = -plant_q_Gsum3 - plant_q_csum3 + EXO_DIST_ON*x16;
   #endif
   const double plant_q_R1_1 = EXO_PC(23) + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x7 = M1_2*M1_2;
   const double x8 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x6 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x8 + par12*x7;
   const double M_idet = 1.0/M_det;
   #if !EXO_X
   const double M_x0_1 = M_idet*(x17*x9 + x18*x22 + x24*(plant_q_R2_2*M3_3 - x6));
   #else
   const double friction_fc3 = EXO_PC(48), x26 = EXO_PC(27);
   const double x29 = -plant_q_Gsum3 - plant_q_csum3 + EXO_DIST_ON*(EXO_PC(32) + x10*x11 + x15*(-x12 - x13)) + EXO_PC(28)*q3dot - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x26)
   ));
   const double friction_fc2 = EXO_PC(45);
   const double x30 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3 + plant_l2*sin_q1_m_q2;
   const double x31 = -G_2 - c_2 + EXO_DIST_ON*(EXO_PC(35) - x11*x30 + x15*(cos_q1_m_q2*EXO_PC(29) + x12 + x13)) + EXO_PC(30)*q2dot - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x26)
   ));
   const double friction_fc1 = EXO_PC(38);
   const double x32 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*(EXO_PC(34) + x11*(plant_l1*sin_q1 + x30) + x15*(cos_q1*plant_l1 - x12 - x13 + x19)) + EXO_PC(31)*q1dot - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x26)
   ));
   const double M_x0_1_x = M_idet*(x18*x31 + x29*x9 + x32*(plant_q_R2_2*M3_3 - x6));
   #endif
   EXO_DX(1) = EXO_XSEL(M_x0_1, M_x0_1_x);
   EXO_DX(2) = q2dot;
   const double x25 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
   #if !EXO_X
   const double M_x0_2 = M_idet*(x17*x25 + x18*x24 + x22*(plant_q_R1_1*M3_3 - x8));
   #else
   const double M_x0_2_x = M_idet*(x18*x32 + x25*x29 + x31*(plant_q_R1_1*M3_3 - x8));
   #endif
   EXO_DX(3) = EXO_XSEL(M_x0_2, M_x0_2_x);
   EXO_DX(4) = q3dot;
   #if !EXO_X
   const double M_x0_3 = M_idet*(x17*(plant_q_R1_1*plant_q_R2_2 - x7) + x22*x25 + x24*x9);
   #else
   const double M_x0_3_x = M_idet*(x25*x31 + x29*(plant_q_R1_1*plant_q_R2_2 - x7) + x32*x9);
   #endif
   EXO_DX(5) = EXO_XSEL(M_x0_3, M_x0_3_x);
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
/* closed loop, the plant with a held torque u (a sampled-data controller's zero-order hold); driven_lagrangian_x (EXO_X 1): with plant friction and actuator limit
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
   const double u1 = EXO_STATE(6), cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(41);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(49) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(50) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(51) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(52) * EXO_STATE(3));
   const double q3_del1 = EXO_QDEL(4, EXO_STATE(4) - EXO_PC(53) * EXO_STATE(5));
   const double q3_del2 = EXO_QDEL(5, EXO_STATE(4) - EXO_PC(54) * EXO_STATE(5));
   const double x11 = EXO_PC(37)*q1_del2 + EXO_PC(44)*q2_del2 + EXO_PC(33)*q3_del2;
   const double x15 = EXO_PC(43)*q1_del1 + EXO_PC(42)*q2_del1 + EXO_PC(40)*q3_del1;
   const double plant_l2 = EXO_PC(36);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x19 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = EXO_PC(47);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x13 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x12 = cos_q1_m_q2_p_q3*EXO_PC(39);
   const double x10 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3;
   const double x20 = plant_l2*sin_q1_m_q2 + x10;
   const double x23 = EXO_PC(34) + x11*(plant_l1*sin_q1 + x20) + x15*(cos_q1*plant_l1 - x12 - x13 + x19);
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
   const double plant_g = EXO_PC(46);
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*EXO_PC(4) + EXO_PC(24)*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(8) + EXO_PC(3)*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(7) + EXO_PC(2)*sin_q1) + plant_q_Gsum2;
   #if !EXO_X
   const double x24 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*x23 + u1;
   #endif
   const double u2 = EXO_STATE(7);
   const double x14 = x12 + x13;
   const double x21 = EXO_PC(35) - x11*x20 + x15*(x14 - x19);
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   #if !EXO_X
   const double x22 = -G_2 - c_2 + EXO_DIST_ON*x21 + u2;
   #endif
   const double u3 = EXO_STATE(8);
   const double x16 = EXO_PC(32) + x10*x11 - x14*x15;
   #if !EXO_X
   const double x17 = -plant_q_Gsum3 - plant_q_csum3 + EXO_DIST_ON*x16 + u3;
   #endif
   const double plant_q_R1_1 = EXO_PC(23) + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x7 = M1_2*M1_2;
   const double x8 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x6 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x8 + par12*x7;
   const double M_idet = 1.0/M_det;
   #if !EXO_X
   const double M_x0_1 = M_idet*(x17*x9 + x18*x22 + x24*(plant_q_R2_2*M3_3 - x6));
   #else
   const double friction_fc3 = EXO_PC(48), x27 = EXO_PC(27);
   const double x26 = fmin(fmax(u3, EXO_PC(55)), EXO_PC(58));
   const double x30 = -plant_q_Gsum3 - plant_q_csum3 + EXO_DIST_ON*(EXO_PC(32) + x10*x11 + x15*(-x12 - x13)) + EXO_PC(28)*q3dot + x26 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x27)
   ));
   const double friction_fc2 = EXO_PC(45);
   const double x31 = fmin(fmax(u2, EXO_PC(56)), EXO_PC(59));
   const double x32 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3 + plant_l2*sin_q1_m_q2;
   const double x33 = -G_2 - c_2 + EXO_DIST_ON*(EXO_PC(35) - x11*x32 + x15*(cos_q1_m_q2*EXO_PC(29) + x12 + x13)) + EXO_PC(30)*q2dot + x31 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x27)
   ));
   const double friction_fc1 = EXO_PC(38);
   const double x34 = fmin(fmax(u1, EXO_PC(57)), EXO_PC(60));
   const double x35 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*(EXO_PC(34) + x11*(plant_l1*sin_q1 + x32) + x15*(cos_q1*plant_l1 - x12 - x13 + x19)) + EXO_PC(31)*q1dot + x34 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x27)
   ));
   const double M_x0_1_x = M_idet*(x18*x33 + x30*x9 + x35*(plant_q_R2_2*M3_3 - x6));
   #endif
   EXO_DX(1) = EXO_XSEL(M_x0_1, M_x0_1_x);
   EXO_DX(2) = q2dot;
   const double x25 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
   #if !EXO_X
   const double M_x0_2 = M_idet*(x17*x25 + x18*x24 + x22*(plant_q_R1_1*M3_3 - x8));
   #else
   const double M_x0_2_x = M_idet*(x18*x35 + x25*x30 + x33*(plant_q_R1_1*M3_3 - x8));
   #endif
   EXO_DX(3) = EXO_XSEL(M_x0_2, M_x0_2_x);
   EXO_DX(4) = q3dot;
   #if !EXO_X
   const double M_x0_3 = M_idet*(x17*(plant_q_R1_1*plant_q_R2_2 - x7) + x22*x25 + x24*x9);
   #else
   const double M_x0_3_x = M_idet*(x25*x33 + x30*(plant_q_R1_1*plant_q_R2_2 - x7) + x35*x9);
   #endif
   EXO_DX(5) = EXO_XSEL(M_x0_3, M_x0_3_x);
   EXO_DX(6) = 0;
   EXO_DX(7) = 0;
   EXO_DX(8) = 0;
   if (out) {
      out[0] = EXO_XSEL(u1, x34);
      out[1] = EXO_XSEL(u2, x31);
      out[2] = EXO_XSEL(u3, x26);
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

/* closed loop, section 6.1: flatness law (18-19) without DO; nominal_lagrangian_x (EXO_X 1): with plant friction and actuator limit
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
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(41);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(49) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(50) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(51) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(52) * EXO_STATE(3));
   const double q3_del1 = EXO_QDEL(4, EXO_STATE(4) - EXO_PC(53) * EXO_STATE(5));
   const double q3_del2 = EXO_QDEL(5, EXO_STATE(4) - EXO_PC(54) * EXO_STATE(5));
   const double x20 = EXO_PC(37)*q1_del2 + EXO_PC(44)*q2_del2 + EXO_PC(33)*q3_del2;
   const double x24 = EXO_PC(43)*q1_del1 + EXO_PC(42)*q2_del1 + EXO_PC(40)*q3_del1;
   const double plant_l2 = EXO_PC(36);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x32 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = EXO_PC(47);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x22 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x21 = cos_q1_m_q2_p_q3*EXO_PC(39);
   const double x19 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3;
   const double x33 = plant_l2*sin_q1_m_q2 + x19;
   const double x37 = EXO_DIST_ON*(EXO_PC(34) + x20*(plant_l1*sin_q1 + x33) + x24*(cos_q1*plant_l1 - x21 - x22 + x32));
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
   const double plant_g = EXO_PC(46);
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*EXO_PC(4) + EXO_PC(24)*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(8) + EXO_PC(3)*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(7) + EXO_PC(2)*sin_q1) + plant_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(3);
   const double x26 = EXO_PC(61)*(-q1d_dot + q1dot) + EXO_PC(62)*(EXO_STATE(0) - q1d) + EXO_REF(6);
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(4);
   #if !EXO_X
   const double x27 = EXO_PC(63)*(-q2d_dot - x0) + EXO_PC(64)*(EXO_STATE(2) - q2d) + EXO_REF(7);
   #endif
   const double q3d = EXO_REF(2), q3d_dot = EXO_REF(5);
   const double x28 = EXO_PC(65)*(-q3d_dot + q3dot) + EXO_PC(66)*(EXO_STATE(4) - q3d) + EXO_REF(8);
   const double par21 = EXO_PC(81), par22 = EXO_PC(82);
   const double ctrl_q_R2_3 = cos_q3*EXO_PC(86) + par22*sin_q3 + EXO_PC(87);
   const double ctrl_q_R1_3 = cos_q2_m_q3*par21 + ctrl_q_R2_3 + sin_q2_m_q3*EXO_PC(71);
   const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + EXO_PC(88);
   const double par19 = EXO_PC(79);
   const double x14 = -ctrl_q_R2_3;
   const double ctrl_q_R1_2 = cos_q2*par19 + ctrl_q_R1_3 + ctrl_q_R2_2 + sin_q2*EXO_PC(75) + x14;
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + EXO_PC(89);
   const double ctrl_q_A1_2 = cos_q2*EXO_PC(78) + par19*sin_q2;
   const double ctrl_q_A1_3 = cos_q2_m_q3*EXO_PC(80) + par21*sin_q2_m_q3;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_w3 = x1 + q3dot;
   const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
   const double ctrl_q_A2_3 = cos_q3*par22 + EXO_PC(83)*sin_q3;
   const double ctrl_q_csum3 = -ctrl_q_A1_3*x6 - ctrl_q_A2_3*ctrl_q_wsq2;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x6 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
   const double ctrl_g = EXO_PC(92);
   const double ctrl_q_Gsum3 = ctrl_g*(cos_q1_m_q2_p_q3*EXO_PC(70) + EXO_PC(90)*sin_q1_m_q2_p_q3);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*EXO_PC(74) + EXO_PC(69)*sin_q1_m_q2) + ctrl_q_Gsum3;
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*EXO_PC(73) + EXO_PC(68)*sin_q1) + ctrl_q_Gsum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   #if !EXO_X
   const double x38 = ctrl_q_Gsum1 + ctrl_q_R1_1*x26 + Mc1_2*x27 + ctrl_q_R1_3*x28 + ctrl_q_csum1;
   const double x39 = -plant_q_Gsum1 - plant_q_csum1 + x37 + x38;
   #endif
   const double x23 = x21 + x22;
   const double x34 = EXO_DIST_ON*(EXO_PC(35) - x20*x33 + x24*(x23 - x32));
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   #if !EXO_X
   const double x35 = Gc_2 + Mc1_2*x26 + ctrl_q_R2_2*x27 + x14*x28 + cc_2;
   const double x36 = -G_2 - c_2 + x34 + x35;
   #endif
   const double x25 = EXO_DIST_ON*(EXO_PC(32) + x19*x20 - x23*x24);
   #if !EXO_X
   const double x29 = ctrl_q_Gsum3 + ctrl_q_R1_3*x26 + x14*x27 + EXO_PC(91)*x28 + ctrl_q_csum3;
   const double x30 = -plant_q_Gsum3 - plant_q_csum3 + x25 + x29;
   #endif
   const double plant_q_R1_1 = EXO_PC(23) + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x16 = M1_2*M1_2;
   const double x17 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x15 + 2*M1_2*plant_q_R1_3*x8 - plant_q_R2_2*x17 + par29*x16;
   const double M_idet = 1.0/M_det;
   #if !EXO_X
   const double M_x0_1 = M_idet*(x18*x30 + x31*x36 + x39*(plant_q_R2_2*M3_3 - x15));
   #else
   const double friction_fc3 = EXO_PC(48), x41 = EXO_PC(27);
   const double x44 = EXO_PC(63)*(-q2d_dot + q2dot) + EXO_PC(64)*(EXO_STATE(2) - q2d) + EXO_REF(7);
   const double x45 = fmin(fmax(ctrl_q_Gsum3 + ctrl_q_R1_3*x26 + x14*x44 + EXO_PC(91)*x28 + ctrl_q_csum3, EXO_PC(55)), EXO_PC(58));
   const double x46 = -plant_q_Gsum3 - plant_q_csum3 + EXO_DIST_ON*(EXO_PC(32) + x19*x20 + x24*(-x21 - x22)) + EXO_PC(28)*q3dot + x45 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x41)
   ));
   const double friction_fc2 = EXO_PC(45);
   const double x47 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3 + plant_l2*sin_q1_m_q2;
   const double x48 = fmin(fmax(Gc_2 + Mc1_2*x26 + ctrl_q_R2_2*x44 + x14*x28 + cc_2, EXO_PC(56)), EXO_PC(59));
   const double x49 = -G_2 - c_2 + EXO_DIST_ON*(EXO_PC(35) - x20*x47 + x24*(cos_q1_m_q2*EXO_PC(29) + x21 + x22)) + EXO_PC(30)*q2dot + x48 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x41)
   ));
   const double friction_fc1 = EXO_PC(38);
   const double x50 = fmin(fmax(ctrl_q_Gsum1 + ctrl_q_R1_1*x26 + Mc1_2*x44 + ctrl_q_R1_3*x28 + ctrl_q_csum1, EXO_PC(57)), EXO_PC(60));
   const double x51 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*(EXO_PC(34) + x20*(plant_l1*sin_q1 + x47) + x24*(cos_q1*plant_l1 - x21 - x22 + x32)) + EXO_PC(31)*q1dot + x50 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x41)
   ));
   const double M_x0_1_x = M_idet*(x18*x46 + x31*x49 + x51*(plant_q_R2_2*M3_3 - x15));
   #endif
   EXO_DX(1) = EXO_XSEL(M_x0_1, M_x0_1_x);
   EXO_DX(2) = q2dot;
   const double x40 = -plant_q_R1_1*x8 + M1_2*plant_q_R1_3;
   #if !EXO_X
   const double M_x0_2 = M_idet*(x30*x40 + x31*x39 + x36*(plant_q_R1_1*M3_3 - x17));
   #else
   const double M_x0_2_x = M_idet*(x31*x51 + x40*x46 + x49*(plant_q_R1_1*M3_3 - x17));
   #endif
   EXO_DX(3) = EXO_XSEL(M_x0_2, M_x0_2_x);
   EXO_DX(4) = q3dot;
   #if !EXO_X
   const double M_x0_3 = M_idet*(x18*x39 + x30*(plant_q_R1_1*plant_q_R2_2 - x16) + x36*x40);
   #else
   const double M_x0_3_x = M_idet*(x18*x51 + x40*x49 + x46*(plant_q_R1_1*plant_q_R2_2 - x16));
   #endif
   EXO_DX(5) = EXO_XSEL(M_x0_3, M_x0_3_x);
   if (out) {
      out[0] = EXO_XSEL(x38, x50);
      out[1] = EXO_XSEL(x35, x48);
      out[2] = EXO_XSEL(x29, x45);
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

/* closed loop, section 6.2: flatness law with DO (12), full state; do_full_state_lagrangian_x (EXO_X 1): with plant friction and actuator limit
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
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(41);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(49) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(50) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(51) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(52) * EXO_STATE(3));
   const double q3_del1 = EXO_QDEL(4, EXO_STATE(4) - EXO_PC(53) * EXO_STATE(5));
   const double q3_del2 = EXO_QDEL(5, EXO_STATE(4) - EXO_PC(54) * EXO_STATE(5));
   const double x20 = EXO_PC(37)*q1_del2 + EXO_PC(44)*q2_del2 + EXO_PC(33)*q3_del2;
   const double x24 = EXO_PC(43)*q1_del1 + EXO_PC(42)*q2_del1 + EXO_PC(40)*q3_del1;
   const double plant_l2 = EXO_PC(36);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x35 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = EXO_PC(47);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x22 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x21 = cos_q1_m_q2_p_q3*EXO_PC(39);
   const double x19 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3;
   const double x36 = plant_l2*sin_q1_m_q2 + x19;
   const double x40 = EXO_DIST_ON*(EXO_PC(34) + x20*(plant_l1*sin_q1 + x36) + x24*(cos_q1*plant_l1 - x21 - x22 + x35));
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
   const double plant_g = EXO_PC(46);
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*EXO_PC(4) + EXO_PC(24)*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(8) + EXO_PC(3)*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(7) + EXO_PC(2)*sin_q1) + plant_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(3);
   const double x26 = EXO_PC(100)*q1dot + EXO_STATE(6);
   #if !EXO_X
   const double x27 = EXO_PC(61)*(-q1d_dot + q1dot) + EXO_PC(62)*(EXO_STATE(0) - q1d) + EXO_REF(6) - x26;
   #endif
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(4);
   const double x28 = EXO_PC(99)*q2dot + EXO_STATE(7);
   #if !EXO_X
   const double x29 = EXO_PC(63)*(-q2d_dot - x0) + EXO_PC(64)*(EXO_STATE(2) - q2d) + EXO_REF(7) - x28;
   #endif
   const double q3d = EXO_REF(2), q3d_dot = EXO_REF(5);
   const double x30 = EXO_PC(104)*q3dot + EXO_STATE(8);
   #if !EXO_X
   const double x31 = EXO_PC(65)*(-q3d_dot + q3dot) + EXO_PC(66)*(EXO_STATE(4) - q3d) + EXO_REF(8) - x30;
   #endif
   const double par21 = EXO_PC(81), par22 = EXO_PC(82);
   const double ctrl_q_R2_3 = cos_q3*EXO_PC(86) + par22*sin_q3 + EXO_PC(87);
   const double ctrl_q_R1_3 = cos_q2_m_q3*par21 + ctrl_q_R2_3 + sin_q2_m_q3*EXO_PC(71);
   const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + EXO_PC(88);
   const double par19 = EXO_PC(79);
   const double x14 = -ctrl_q_R2_3;
   const double ctrl_q_R1_2 = cos_q2*par19 + ctrl_q_R1_3 + ctrl_q_R2_2 + sin_q2*EXO_PC(75) + x14;
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + EXO_PC(89);
   const double ctrl_q_A1_2 = cos_q2*EXO_PC(78) + par19*sin_q2;
   const double ctrl_q_A1_3 = cos_q2_m_q3*EXO_PC(80) + par21*sin_q2_m_q3;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_w3 = x1 + q3dot;
   const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
   const double ctrl_q_A2_3 = cos_q3*par22 + EXO_PC(83)*sin_q3;
   const double ctrl_q_csum3 = -ctrl_q_A1_3*x6 - ctrl_q_A2_3*ctrl_q_wsq2;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x6 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
   const double ctrl_g = EXO_PC(92);
   const double ctrl_q_Gsum3 = ctrl_g*(cos_q1_m_q2_p_q3*EXO_PC(70) + EXO_PC(90)*sin_q1_m_q2_p_q3);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*EXO_PC(74) + EXO_PC(69)*sin_q1_m_q2) + ctrl_q_Gsum3;
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*EXO_PC(73) + EXO_PC(68)*sin_q1) + ctrl_q_Gsum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   #if !EXO_X
   const double x41 = ctrl_q_Gsum1 + ctrl_q_R1_1*x27 + Mc1_2*x29 + ctrl_q_R1_3*x31 + ctrl_q_csum1;
   const double x42 = -plant_q_Gsum1 - plant_q_csum1 + x40 + x41;
   #endif
   const double x23 = x21 + x22;
   const double x37 = EXO_DIST_ON*(EXO_PC(35) - x20*x36 + x24*(x23 - x35));
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_q_csum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   #if !EXO_X
   const double x38 = Gc_2 + Mc1_2*x27 + ctrl_q_R2_2*x29 + x14*x31 + cc_2;
   const double x39 = -G_2 - c_2 + x37 + x38;
   #endif
   const double x25 = EXO_DIST_ON*(EXO_PC(32) + x19*x20 - x23*x24);
   const double Mc3_3 = EXO_PC(91);
   #if !EXO_X
   const double x32 = ctrl_q_Gsum3 + ctrl_q_R1_3*x27 + x14*x29 + Mc3_3*x31 + ctrl_q_csum3;
   const double x33 = -plant_q_Gsum3 - plant_q_csum3 + x25 + x32;
   #endif
   const double plant_q_R1_1 = EXO_PC(23) + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x16 = M1_2*M1_2;
   const double x17 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x15 + 2*M1_2*plant_q_R1_3*x8 - plant_q_R2_2*x17 + par29*x16;
   const double M_idet = 1.0/M_det;
   #if !EXO_X
   const double M_x0_1 = M_idet*(x18*x33 + x34*x39 + x42*(plant_q_R2_2*M3_3 - x15));
   #else
   const double friction_fc3 = EXO_PC(48), x59 = EXO_PC(27);
   const double x44 = EXO_PC(100)*q1dot + EXO_PC(101)*(-q1d_dot + q1dot) + EXO_PC(102)*(EXO_STATE(0) - q1d) - EXO_REF(6) + EXO_STATE(6);
   const double x45 = -x44;
   const double x46 = EXO_PC(99)*q2dot + EXO_PC(97)*(-q2d_dot + q2dot) + EXO_PC(103)*(EXO_STATE(2) - q2d) - EXO_REF(7) + EXO_STATE(7);
   const double x47 = -x46;
   const double x48 = EXO_PC(104)*q3dot + EXO_PC(98)*(-q3d_dot + q3dot) + EXO_PC(105)*(EXO_STATE(4) - q3d) - EXO_REF(8) + EXO_STATE(8);
   const double x49 = -x48;
   const double x56 = ctrl_q_Gsum3 + ctrl_q_R1_3*x45 + x14*x47 + Mc3_3*x49 + ctrl_q_csum3;
   const double x57 = fmin(fmax(x56, EXO_PC(55)), EXO_PC(58));
   const double x58 = -x57;
   const double x62 = -plant_q_Gsum3 - plant_q_csum3 + EXO_DIST_ON*(EXO_PC(32) + x19*x20 + x24*(-x21 - x22)) + EXO_PC(28)*q3dot - x58 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x59)
   ));
   const double friction_fc2 = EXO_PC(45);
   const double x53 = Gc_2 + Mc1_2*x45 + ctrl_q_R2_2*x47 + x14*x49 + cc_2;
   const double x54 = fmin(fmax(x53, EXO_PC(56)), EXO_PC(59));
   const double x55 = -x54;
   const double x63 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3 + plant_l2*sin_q1_m_q2;
   const double x64 = -G_2 - c_2 + EXO_DIST_ON*(EXO_PC(35) - x20*x63 + x24*(cos_q1_m_q2*EXO_PC(29) + x21 + x22)) + EXO_PC(30)*q2dot - x55 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x59)
   ));
   const double friction_fc1 = EXO_PC(38);
   const double x50 = ctrl_q_Gsum1 + ctrl_q_R1_1*x45 + Mc1_2*x47 + ctrl_q_R1_3*x49 + ctrl_q_csum1;
   const double x51 = fmin(fmax(x50, EXO_PC(57)), EXO_PC(60));
   const double x52 = -x51;
   const double x65 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*(EXO_PC(34) + x20*(plant_l1*sin_q1 + x63) + x24*(cos_q1*plant_l1 - x21 - x22 + x35)) + EXO_PC(31)*q1dot - x52 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x59)
   ));
   const double M_x0_1_x = M_idet*(x18*x62 + x34*x64 + x65*(plant_q_R2_2*M3_3 - x15));
   #endif
   EXO_DX(1) = EXO_XSEL(M_x0_1, M_x0_1_x);
   EXO_DX(2) = q2dot;
   const double x43 = -plant_q_R1_1*x8 + M1_2*plant_q_R1_3;
   #if !EXO_X
   const double M_x0_2 = M_idet*(x33*x43 + x34*x42 + x39*(plant_q_R1_1*M3_3 - x17));
   #else
   const double M_x0_2_x = M_idet*(x34*x65 + x43*x62 + x64*(plant_q_R1_1*M3_3 - x17));
   #endif
   EXO_DX(3) = EXO_XSEL(M_x0_2, M_x0_2_x);
   EXO_DX(4) = q3dot;
   #if !EXO_X
   const double M_x0_3 = M_idet*(x18*x42 + x33*(plant_q_R1_1*plant_q_R2_2 - x16) + x39*x43);
   #else
   const double M_x0_3_x = M_idet*(x18*x65 + x43*x64 + x62*(plant_q_R1_1*plant_q_R2_2 - x16));
   #endif
   EXO_DX(5) = EXO_XSEL(M_x0_3, M_x0_3_x);
   const double par38 = EXO_PC(94);
   #if EXO_X
   const double x66 = x14*x14;
   const double par37 = EXO_PC(93);
   const double x69 = Mc1_2*par37 + ctrl_q_R1_3*x14;
   const double x70 = Mc1_2*x14 - ctrl_q_R1_3*ctrl_q_R2_2;
   const double excess1 = x50 + x52;
   const double excess2 = x53 + x55;
   const double excess3 = x56 + x58;
   const double x67 = Mc1_2*Mc1_2;
   const double x68 = ctrl_q_R1_3*ctrl_q_R1_3;
   const double Mc_det = ctrl_q_R1_1*ctrl_q_R2_2*Mc3_3 - ctrl_q_R1_1*x66 + 2*Mc1_2*ctrl_q_R1_3*x14 - ctrl_q_R2_2*x68 + par37*x67;
   const double Mc_idet = 1.0/Mc_det;
   const double Mc_x0_1 = Mc_idet*(-excess1*(ctrl_q_R2_2*Mc3_3 - x66) - excess2*x69 - excess3*x70);
   #endif
   EXO_DX(6) = EXO_XSEL(par38*x26 + par38*x27, par38*x26 + par38*(Mc_x0_1 - x44));
   const double par39 = EXO_PC(95);
   #if EXO_X
   const double x71 = -ctrl_q_R1_1*x14 + Mc1_2*ctrl_q_R1_3;
   const double Mc_x0_2 = Mc_idet*(-excess1*x69 - excess2*(ctrl_q_R1_1*Mc3_3 - x68) - excess3*x71);
   #endif
   EXO_DX(7) = EXO_XSEL(par39*x28 + par39*x29, par39*x28 + par39*(Mc_x0_2 - x46));
   const double par40 = EXO_PC(96);
   #if EXO_X
   const double Mc_x0_3 = Mc_idet*(-excess1*x70 - excess2*x71 - excess3*(ctrl_q_R1_1*ctrl_q_R2_2 - x67));
   #endif
   EXO_DX(8) = EXO_XSEL(par40*x30 + par40*x31, par40*x30 + par40*(Mc_x0_3 - x48));
   if (out) {
      out[0] = EXO_XSEL(x41, x51);
      out[1] = EXO_XSEL(x38, x54);
      out[2] = EXO_XSEL(x32, x57);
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

/* closed loop, section 6.3: HGO (27) -> DO (12) -> flatness law (28-29); hgo_do_lagrangian_x (EXO_X 1): with plant friction and actuator limit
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
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(41);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(49) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(50) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(51) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(52) * EXO_STATE(3));
   const double q3_del1 = EXO_QDEL(4, EXO_STATE(4) - EXO_PC(53) * EXO_STATE(5));
   const double q3_del2 = EXO_QDEL(5, EXO_STATE(4) - EXO_PC(54) * EXO_STATE(5));
   const double x18 = EXO_PC(37)*q1_del2 + EXO_PC(44)*q2_del2 + EXO_PC(33)*q3_del2;
   const double x22 = EXO_PC(43)*q1_del1 + EXO_PC(42)*q2_del1 + EXO_PC(40)*q3_del1;
   const double plant_l2 = EXO_PC(36);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x41 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = EXO_PC(47);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x20 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x19 = cos_q1_m_q2_p_q3*EXO_PC(39);
   const double x17 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3;
   const double x42 = plant_l2*sin_q1_m_q2 + x17;
   const double x46 = EXO_DIST_ON*(EXO_PC(34) + x18*(plant_l1*sin_q1 + x42) + x22*(cos_q1*plant_l1 - x19 - x20 + x41));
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
   const double plant_g = EXO_PC(46);
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*EXO_PC(4) + EXO_PC(24)*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(8) + EXO_PC(3)*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(7) + EXO_PC(2)*sin_q1) + plant_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(3), what1 = EXO_STATE(7);
   const double x24 = -what1;
   const double x25 = -EXO_STATE(6);
   const double x26 = EXO_PC(100)*what1 + EXO_STATE(12);
   #if !EXO_X
   const double x27 = EXO_PC(101)*(-q1d_dot - x24) + EXO_PC(102)*(-q1d - x25) - EXO_REF(6) + x26;
   const double x28 = -x27;
   #endif
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(4), what2 = EXO_STATE(9);
   const double x6 = -what2;
   const double x29 = -EXO_STATE(8);
   const double x30 = EXO_PC(99)*what2 + EXO_STATE(13);
   #if !EXO_X
   const double x31 = EXO_PC(97)*(-q2d_dot - x6) + EXO_PC(103)*(-q2d - x29) - EXO_REF(7) + x30;
   const double x32 = -x31;
   #endif
   const double q3d = EXO_REF(2), q3d_dot = EXO_REF(5), what3 = EXO_STATE(11);
   const double x33 = -what3;
   const double x34 = -EXO_STATE(10);
   const double x35 = EXO_PC(104)*what3 + EXO_STATE(14);
   #if !EXO_X
   const double x36 = EXO_PC(98)*(-q3d_dot - x33) + EXO_PC(105)*(-q3d - x34) - EXO_REF(8) + x35;
   const double x37 = -x36;
   #endif
   const double par15 = EXO_PC(81), cos_qhat2 = EXO_TRIG(9), cos_qhat3 = EXO_TRIG(11), sin_qhat2 = EXO_TRIG(8);
   const double sin_qhat3 = EXO_TRIG(10);
   const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double par16 = EXO_PC(82);
   const double ctrl_qhat_R2_3 = cos_qhat3*EXO_PC(86) + par16*sin_qhat3 + EXO_PC(87);
   const double ctrl_qhat_R1_3 = cos_qhat2_m_qhat3*par15 + ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*EXO_PC(71);
   const double ctrl_qhat_R2_2 = 2*ctrl_qhat_R2_3 + EXO_PC(88);
   const double par13 = EXO_PC(79);
   const double x12 = -ctrl_qhat_R2_3;
   const double ctrl_qhat_R1_2 = cos_qhat2*par13 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + sin_qhat2*EXO_PC(75) + x12;
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + EXO_PC(89);
   const double ctrl_qhat_A1_2 = cos_qhat2*EXO_PC(78) + par13*sin_qhat2;
   const double ctrl_qhat_A1_3 = cos_qhat2_m_qhat3*EXO_PC(80) + par15*sin_qhat2_m_qhat3;
   const double ctrl_qhat_w2 = what1 + x6;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
   const double ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
   const double ctrl_qhat_A2_3 = cos_qhat3*par16 + EXO_PC(83)*sin_qhat3;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
   const double cos_qhat1 = EXO_TRIG(7), sin_qhat1 = EXO_TRIG(6), ctrl_g = EXO_PC(92);
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double sin_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*sin_qhat3 + cos_qhat3*sin_qhat1_m_qhat2;
   const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const double ctrl_qhat_Gsum3 = ctrl_g*(cos_qhat1_m_qhat2_p_qhat3*EXO_PC(70) + EXO_PC(90)*sin_qhat1_m_qhat2_p_qhat3);
   const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*EXO_PC(74) + EXO_PC(69)*sin_qhat1_m_qhat2) + ctrl_qhat_Gsum3;
   const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*EXO_PC(73) + EXO_PC(68)*sin_qhat1) + ctrl_qhat_Gsum2;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   #if !EXO_X
   const double x47 = ctrl_qhat_Gsum1 + ctrl_qhat_R1_1*x28 + Mc1_2*x32 + ctrl_qhat_R1_3*x37 + ctrl_qhat_csum1;
   const double x48 = -plant_q_Gsum1 - plant_q_csum1 + x46 + x47;
   #endif
   const double x21 = x19 + x20;
   const double x43 = EXO_DIST_ON*(EXO_PC(35) - x18*x42 + x22*(x21 - x41));
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double cc_2 = -ctrl_qhat_csum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   #if !EXO_X
   const double x44 = Gc_2 + Mc1_2*x28 + ctrl_qhat_R2_2*x32 + x12*x37 + cc_2;
   const double x45 = -G_2 - c_2 + x43 + x44;
   #endif
   const double x23 = EXO_DIST_ON*(EXO_PC(32) + x17*x18 - x21*x22);
   const double Mc3_3 = EXO_PC(91);
   #if !EXO_X
   const double x38 = ctrl_qhat_Gsum3 + ctrl_qhat_R1_3*x28 + x12*x32 + Mc3_3*x37 + ctrl_qhat_csum3;
   const double x39 = -plant_q_Gsum3 - plant_q_csum3 + x23 + x38;
   #endif
   const double plant_q_R1_1 = EXO_PC(23) + 2*plant_q_R1_2 - plant_q_R2_2;
   const double x14 = M1_2*M1_2;
   const double x15 = plant_q_R1_3*plant_q_R1_3;
   const double M_det = plant_q_R1_1*plant_q_R2_2*M3_3 - plant_q_R1_1*x13 + 2*M1_2*plant_q_R1_3*x5 - plant_q_R2_2*x15 + par23*x14;
   const double M_idet = 1.0/M_det;
   #if !EXO_X
   const double M_x0_1 = M_idet*(x16*x39 + x40*x45 + x48*(plant_q_R2_2*M3_3 - x13));
   #else
   const double friction_fc3 = EXO_PC(48), x71 = EXO_PC(27);
   const double x54 = EXO_PC(100)*what1 + EXO_PC(101)*(-q1d_dot + what1) + EXO_PC(102)*(-q1d - x25) - EXO_REF(6) + EXO_STATE(12);
   const double x55 = -x54;
   const double x57 = EXO_PC(99)*what2 + EXO_PC(97)*(-q2d_dot + what2) + EXO_PC(103)*(-q2d - x29) - EXO_REF(7) + EXO_STATE(13);
   const double x58 = -x57;
   const double x60 = EXO_PC(104)*what3 + EXO_PC(98)*(-q3d_dot + what3) + EXO_PC(105)*(-q3d - x34) - EXO_REF(8) + EXO_STATE(14);
   const double x61 = -x60;
   const double x68 = ctrl_qhat_Gsum3 + ctrl_qhat_R1_3*x55 + x12*x58 + Mc3_3*x61 + ctrl_qhat_csum3;
   const double x69 = fmin(fmax(x68, EXO_PC(55)), EXO_PC(58));
   const double x70 = -x69;
   const double x74 = -plant_q_Gsum3 - plant_q_csum3 + EXO_DIST_ON*(EXO_PC(32) + x17*x18 + x22*(-x19 - x20)) + EXO_PC(28)*q3dot - x70 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x71)
   ));
   const double friction_fc2 = EXO_PC(45);
   const double x65 = Gc_2 + Mc1_2*x55 + ctrl_qhat_R2_2*x58 + x12*x61 + cc_2;
   const double x66 = fmin(fmax(x65, EXO_PC(56)), EXO_PC(59));
   const double x67 = -x66;
   const double x75 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3 + plant_l2*sin_q1_m_q2;
   const double x76 = -G_2 - c_2 + EXO_DIST_ON*(EXO_PC(35) - x18*x75 + x22*(cos_q1_m_q2*EXO_PC(29) + x19 + x20)) + EXO_PC(30)*q2dot - x67 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x71)
   ));
   const double friction_fc1 = EXO_PC(38);
   const double x62 = ctrl_qhat_Gsum1 + ctrl_qhat_R1_1*x55 + Mc1_2*x58 + ctrl_qhat_R1_3*x61 + ctrl_qhat_csum1;
   const double x63 = fmin(fmax(x62, EXO_PC(57)), EXO_PC(60));
   const double x64 = -x63;
   const double x77 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*(EXO_PC(34) + x18*(plant_l1*sin_q1 + x75) + x22*(cos_q1*plant_l1 - x19 - x20 + x41)) + EXO_PC(31)*q1dot - x64 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x71)
   ));
   const double M_x0_1_x = M_idet*(x16*x74 + x40*x76 + x77*(plant_q_R2_2*M3_3 - x13));
   #endif
   EXO_DX(1) = EXO_XSEL(M_x0_1, M_x0_1_x);
   EXO_DX(2) = q2dot;
   const double x49 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
   #if !EXO_X
   const double M_x0_2 = M_idet*(x39*x49 + x40*x48 + x45*(plant_q_R1_1*M3_3 - x15));
   #else
   const double M_x0_2_x = M_idet*(x40*x77 + x49*x74 + x76*(plant_q_R1_1*M3_3 - x15));
   #endif
   EXO_DX(3) = EXO_XSEL(M_x0_2, M_x0_2_x);
   EXO_DX(4) = q3dot;
   #if !EXO_X
   const double M_x0_3 = M_idet*(x16*x48 + x39*(plant_q_R1_1*plant_q_R2_2 - x14) + x45*x49);
   #else
   const double M_x0_3_x = M_idet*(x16*x77 + x49*x76 + x74*(plant_q_R1_1*plant_q_R2_2 - x14));
   #endif
   EXO_DX(5) = EXO_XSEL(M_x0_3, M_x0_3_x);
   const double x50 = -EXO_STATE(0) - x25;
   EXO_DX(6) = EXO_PC(106)*x50 - x24;
   const double hgo_uses_tauhat = EXO_PC(112);
   #if EXO_X
   const double x78 = x12*x12;
   const double par31 = EXO_PC(93);
   const double x81 = Mc1_2*par31 + ctrl_qhat_R1_3*x12;
   const double x82 = Mc1_2*x12 - ctrl_qhat_R1_3*ctrl_qhat_R2_2;
   const double excess1 = x62 + x64;
   const double excess2 = x65 + x67;
   const double excess3 = x68 + x70;
   const double x79 = Mc1_2*Mc1_2;
   const double x80 = ctrl_qhat_R1_3*ctrl_qhat_R1_3;
   const double Mc_det = ctrl_qhat_R1_1*ctrl_qhat_R2_2*Mc3_3 - ctrl_qhat_R1_1*x78 + 2*Mc1_2*ctrl_qhat_R1_3*x12 - ctrl_qhat_R2_2*x80 + par31*x79;
   const double Mc_idet = 1.0/Mc_det;
   const double x83 = Mc_idet*(-excess1*(ctrl_qhat_R2_2*Mc3_3 - x78) - excess2*x81 - excess3*x82);
   #endif
   EXO_DX(7) = EXO_XSEL(hgo_uses_tauhat*x26 + EXO_PC(107)*x50 - x27, x83 + hgo_uses_tauhat*x26 + EXO_PC(107)*(-EXO_STATE(0) - x25) - x54);
   const double x51 = -EXO_STATE(2) - x29;
   EXO_DX(8) = EXO_PC(108)*x51 - x6;
   #if EXO_X
   const double x84 = -ctrl_qhat_R1_1*x12 + Mc1_2*ctrl_qhat_R1_3;
   const double x85 = Mc_idet*(-excess1*x81 - excess2*(ctrl_qhat_R1_1*Mc3_3 - x80) - excess3*x84);
   #endif
   EXO_DX(9) = EXO_XSEL(hgo_uses_tauhat*x30 + EXO_PC(109)*x51 - x31, x85 + hgo_uses_tauhat*x30 + EXO_PC(109)*(-EXO_STATE(2) - x29) - x57);
   const double x52 = -EXO_STATE(4) - x34;
   EXO_DX(10) = EXO_PC(110)*x52 - x33;
   #if EXO_X
   const double x86 = Mc_idet*(-excess1*x82 - excess2*x84 - excess3*(ctrl_qhat_R1_1*ctrl_qhat_R2_2 - x79));
   #endif
   EXO_DX(11) = EXO_XSEL(hgo_uses_tauhat*x35 + EXO_PC(111)*x52 - x36, x86 + hgo_uses_tauhat*x35 + EXO_PC(111)*(-EXO_STATE(4) - x34) - x60);
   const double par38 = EXO_PC(94);
   EXO_DX(12) = EXO_XSEL(par38*x26 + par38*x28, par38*x26 + par38*(x83 - x54));
   const double par39 = EXO_PC(95);
   EXO_DX(13) = EXO_XSEL(par39*x30 + par39*x32, par39*x30 + par39*(x85 - x57));
   const double par40 = EXO_PC(96);
   EXO_DX(14) = EXO_XSEL(par40*x35 + par40*x37, par40*x35 + par40*(x86 - x60));
   if (out) {
      out[0] = EXO_XSEL(x47, x63);
      out[1] = EXO_XSEL(x44, x66);
      out[2] = EXO_XSEL(x38, x69);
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

/* closed loop, beyond the paper: momentum DO, full state; do_full_state_momentum_lagrangian_x (EXO_X 1): with plant friction and actuator limit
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
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(41);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(49) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(50) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(51) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(52) * EXO_STATE(3));
   const double q3_del1 = EXO_QDEL(4, EXO_STATE(4) - EXO_PC(53) * EXO_STATE(5));
   const double q3_del2 = EXO_QDEL(5, EXO_STATE(4) - EXO_PC(54) * EXO_STATE(5));
   const double x29 = EXO_PC(37)*q1_del2 + EXO_PC(44)*q2_del2 + EXO_PC(33)*q3_del2;
   const double x33 = EXO_PC(43)*q1_del1 + EXO_PC(42)*q2_del1 + EXO_PC(40)*q3_del1;
   const double plant_l2 = EXO_PC(36);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x42 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = EXO_PC(47);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x31 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x30 = cos_q1_m_q2_p_q3*EXO_PC(39);
   const double x28 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3;
   const double x43 = plant_l2*sin_q1_m_q2 + x28;
   const double x48 = EXO_DIST_ON*(EXO_PC(34) + x29*(plant_l1*sin_q1 + x43) + x33*(cos_q1*plant_l1 - x30 - x31 + x42));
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
   const double plant_g = EXO_PC(46);
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*EXO_PC(4) + EXO_PC(24)*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(8) + EXO_PC(3)*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(7) + EXO_PC(2)*sin_q1) + plant_q_Gsum2;
   const double ctrl_g = EXO_PC(92);
   const double ctrl_q_Gsum3 = ctrl_g*(cos_q1_m_q2_p_q3*EXO_PC(70) + EXO_PC(90)*sin_q1_m_q2_p_q3);
   const double ctrl_q_Gsum2 = ctrl_g*(cos_q1_m_q2*EXO_PC(74) + EXO_PC(69)*sin_q1_m_q2) + ctrl_q_Gsum3;
   const double ctrl_q_Gsum1 = ctrl_g*(cos_q1*EXO_PC(73) + EXO_PC(68)*sin_q1) + ctrl_q_Gsum2;
   const double q1d = EXO_REF(0), q1d_dot = EXO_REF(3);
   const double x35 = EXO_PC(61)*(-q1d_dot + q1dot) + EXO_PC(62)*(EXO_STATE(0) - q1d) + EXO_REF(6);
   const double q2d = EXO_REF(1), q2d_dot = EXO_REF(4);
   #if !EXO_X
   const double x36 = EXO_PC(63)*(-q2d_dot - x0) + EXO_PC(64)*(EXO_STATE(2) - q2d) + EXO_REF(7);
   #endif
   const double q3d = EXO_REF(2), q3d_dot = EXO_REF(5);
   const double x37 = EXO_PC(65)*(-q3d_dot + q3dot) + EXO_PC(66)*(EXO_STATE(4) - q3d) + EXO_REF(8);
   const double par21 = EXO_PC(81), par22 = EXO_PC(82);
   const double ctrl_q_R2_3 = cos_q3*EXO_PC(86) + par22*sin_q3 + EXO_PC(87);
   const double ctrl_q_R1_3 = cos_q2_m_q3*par21 + ctrl_q_R2_3 + sin_q2_m_q3*EXO_PC(71);
   const double ctrl_q_R2_2 = 2*ctrl_q_R2_3 + EXO_PC(88);
   const double par19 = EXO_PC(79);
   const double x14 = -ctrl_q_R2_3;
   const double ctrl_q_R1_2 = cos_q2*par19 + ctrl_q_R1_3 + ctrl_q_R2_2 + sin_q2*EXO_PC(75) + x14;
   const double ctrl_q_R1_1 = 2*ctrl_q_R1_2 - ctrl_q_R2_2 + EXO_PC(89);
   const double ctrl_q_A1_2 = cos_q2*EXO_PC(78) + par19*sin_q2;
   const double ctrl_q_A1_3 = cos_q2_m_q3*EXO_PC(80) + par21*sin_q2_m_q3;
   const double ctrl_q_wsq2 = x1*x1;
   const double ctrl_q_w3 = x1 + q3dot;
   const double ctrl_q_wsq3 = ctrl_q_w3*ctrl_q_w3;
   const double ctrl_q_A2_3 = cos_q3*par22 + EXO_PC(83)*sin_q3;
   const double ctrl_q_csum3 = -ctrl_q_A1_3*x6 - ctrl_q_A2_3*ctrl_q_wsq2;
   const double ctrl_q_csum2 = -ctrl_q_A1_2*x6 + ctrl_q_A2_3*ctrl_q_wsq3 + ctrl_q_csum3;
   const double ctrl_q_csum1 = ctrl_q_A1_2*ctrl_q_wsq2 + ctrl_q_A1_3*ctrl_q_wsq3 + ctrl_q_csum2;
   const double Mc1_2 = -ctrl_q_R1_2;
   const double x21 = EXO_PC(100)*(ctrl_q_R1_1*q1dot + Mc1_2*q2dot + ctrl_q_R1_3*q3dot - EXO_STATE(6));
   #if !EXO_X
   const double x49 = ctrl_q_R1_1*x35 + Mc1_2*x36 + ctrl_q_R1_3*x37 + ctrl_q_csum1 - x21;
   const double x50 = ctrl_q_Gsum1 + x49;
   const double x51 = -plant_q_Gsum1 - plant_q_csum1 + x48 + x50;
   #endif
   const double x32 = x30 + x31;
   const double x44 = EXO_DIST_ON*(EXO_PC(35) - x29*x43 + x33*(x32 - x42));
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_q_Gsum2;
   const double x22 = EXO_PC(99)*(Mc1_2*q1dot + ctrl_q_R2_2*q2dot + x14*q3dot - EXO_STATE(7));
   const double cc_2 = -ctrl_q_csum2;
   #if !EXO_X
   const double x45 = Mc1_2*x35 + ctrl_q_R2_2*x36 + x14*x37 + cc_2 - x22;
   const double x46 = Gc_2 + x45;
   const double x47 = -G_2 - c_2 + x44 + x46;
   #endif
   const double x34 = EXO_DIST_ON*(EXO_PC(32) + x28*x29 - x32*x33);
   const double Mc3_3 = EXO_PC(91);
   const double x23 = EXO_PC(104)*(ctrl_q_R1_3*q1dot + x14*q2dot + Mc3_3*q3dot - EXO_STATE(8));
   #if !EXO_X
   const double x38 = ctrl_q_R1_3*x35 + x14*x36 + Mc3_3*x37 + ctrl_q_csum3 - x23;
   const double x39 = ctrl_q_Gsum3 + x38;
   const double x40 = -plant_q_Gsum3 - plant_q_csum3 + x34 + x39;
   const double M_x0_1 = M_idet*(x27*x40 + x41*x47 + x51*(plant_q_R2_2*M3_3 - x18));
   #else
   const double friction_fc3 = EXO_PC(48), x66 = EXO_PC(27);
   const double x53 = EXO_PC(63)*(-q2d_dot + q2dot) + EXO_PC(64)*(EXO_STATE(2) - q2d) + EXO_REF(7);
   const double x62 = ctrl_q_R1_3*x35 + x14*x53 + Mc3_3*x37 + ctrl_q_csum3 - x23;
   const double x63 = ctrl_q_Gsum3 + x62;
   const double x64 = fmin(fmax(x63, EXO_PC(55)), EXO_PC(58));
   const double x65 = -x64;
   const double x69 = -plant_q_Gsum3 - plant_q_csum3 + EXO_DIST_ON*(EXO_PC(32) + x28*x29 + x33*(-x30 - x31)) + EXO_PC(28)*q3dot - x65 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x66)
   ));
   const double friction_fc2 = EXO_PC(45);
   const double x58 = Mc1_2*x35 + ctrl_q_R2_2*x53 + x14*x37 + cc_2 - x22;
   const double x59 = Gc_2 + x58;
   const double x60 = fmin(fmax(x59, EXO_PC(56)), EXO_PC(59));
   const double x61 = -x60;
   const double x70 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3 + plant_l2*sin_q1_m_q2;
   const double x71 = -G_2 - c_2 + EXO_DIST_ON*(EXO_PC(35) - x29*x70 + x33*(cos_q1_m_q2*EXO_PC(29) + x30 + x31)) + EXO_PC(30)*q2dot - x61 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x66)
   ));
   const double friction_fc1 = EXO_PC(38);
   const double x54 = ctrl_q_R1_1*x35 + Mc1_2*x53 + ctrl_q_R1_3*x37 + ctrl_q_csum1 - x21;
   const double x55 = ctrl_q_Gsum1 + x54;
   const double x56 = fmin(fmax(x55, EXO_PC(57)), EXO_PC(60));
   const double x57 = -x56;
   const double x72 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*(EXO_PC(34) + x29*(plant_l1*sin_q1 + x70) + x33*(cos_q1*plant_l1 - x30 - x31 + x42)) + EXO_PC(31)*q1dot - x57 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x66)
   ));
   const double M_x0_1_x = M_idet*(x27*x69 + x41*x71 + x72*(plant_q_R2_2*M3_3 - x18));
   #endif
   EXO_DX(1) = EXO_XSEL(M_x0_1, M_x0_1_x);
   EXO_DX(2) = q2dot;
   const double x52 = -plant_q_R1_1*x8 + M1_2*plant_q_R1_3;
   #if !EXO_X
   const double M_x0_2 = M_idet*(x40*x52 + x41*x51 + x47*(plant_q_R1_1*M3_3 - x20));
   #else
   const double M_x0_2_x = M_idet*(x41*x72 + x52*x69 + x71*(plant_q_R1_1*M3_3 - x20));
   #endif
   EXO_DX(3) = EXO_XSEL(M_x0_2, M_x0_2_x);
   EXO_DX(4) = q3dot;
   #if !EXO_X
   const double M_x0_3 = M_idet*(x27*x51 + x40*(plant_q_R1_1*plant_q_R2_2 - x19) + x47*x52);
   #else
   const double M_x0_3_x = M_idet*(x27*x72 + x52*x71 + x69*(plant_q_R1_1*plant_q_R2_2 - x19));
   #endif
   EXO_DX(5) = EXO_XSEL(M_x0_3, M_x0_3_x);
   const double ctrl_q_tsum3 = -ctrl_q_w3*(-ctrl_q_A1_3*q1dot - ctrl_q_A2_3*x1);
   const double ctrl_q_tsum2 = ctrl_q_tsum3 - x1*(-ctrl_q_A1_2*q1dot + ctrl_q_A2_3*ctrl_q_w3);
   const double ctrl_q_tsum1 = ctrl_q_tsum2 - q1dot*(ctrl_q_A1_2*x1 + ctrl_q_A1_3*ctrl_q_w3);
   #if EXO_X
   const double excess1 = x55 + x57;
   #endif
   EXO_DX(6) = EXO_XSEL(ctrl_q_tsum1 + x21 + x49, ctrl_q_tsum1 - excess1 + x21 + x54);
   #if EXO_X
   const double excess2 = x59 + x61;
   #endif
   EXO_DX(7) = EXO_XSEL(-ctrl_q_tsum2 + x22 + x45, -ctrl_q_tsum2 - excess2 + x22 + x58);
   #if EXO_X
   const double excess3 = x63 + x65;
   #endif
   EXO_DX(8) = EXO_XSEL(ctrl_q_tsum3 + x23 + x38, ctrl_q_tsum3 - excess3 + x23 + x62);
   if (out) {
      out[0] = EXO_XSEL(x50, x56);
      out[1] = EXO_XSEL(x46, x60);
      out[2] = EXO_XSEL(x39, x64);
      out[3] = x48;
      out[4] = x44;
      out[5] = x34;
      const double x15 = x14*x14;
      const double x25 = Mc1_2*x14 - ctrl_q_R1_3*ctrl_q_R2_2;
      const double par30 = EXO_PC(93);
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

/* closed loop, beyond the paper: HGO (27) -> momentum DO -> flatness law; hgo_do_momentum_lagrangian_x (EXO_X 1): with plant friction and actuator limit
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
   const double cos_q1 = EXO_TRIG(1), sin_q1 = EXO_TRIG(0), plant_l1 = EXO_PC(41);
   const double q1_del1 = EXO_QDEL(0, EXO_STATE(0) - EXO_PC(49) * EXO_STATE(1));
   const double q1_del2 = EXO_QDEL(1, EXO_STATE(0) - EXO_PC(50) * EXO_STATE(1));
   const double q2_del1 = EXO_QDEL(2, EXO_STATE(2) - EXO_PC(51) * EXO_STATE(3));
   const double q2_del2 = EXO_QDEL(3, EXO_STATE(2) - EXO_PC(52) * EXO_STATE(3));
   const double q3_del1 = EXO_QDEL(4, EXO_STATE(4) - EXO_PC(53) * EXO_STATE(5));
   const double q3_del2 = EXO_QDEL(5, EXO_STATE(4) - EXO_PC(54) * EXO_STATE(5));
   const double x30 = EXO_PC(37)*q1_del2 + EXO_PC(44)*q2_del2 + EXO_PC(33)*q3_del2;
   const double x34 = EXO_PC(43)*q1_del1 + EXO_PC(42)*q2_del1 + EXO_PC(40)*q3_del1;
   const double plant_l2 = EXO_PC(36);
   const double cos_q1_m_q2 = cos_q1*cos_q2 + sin_q1*sin_q2;
   const double x54 = cos_q1_m_q2*plant_l2;
   const double plant_d3 = EXO_PC(47);
   const double sin_q1_m_q2 = -cos_q1*sin_q2 + cos_q2*sin_q1;
   const double sin_q1_m_q2_p_q3 = cos_q1_m_q2*sin_q3 + cos_q3*sin_q1_m_q2;
   const double x32 = plant_d3*sin_q1_m_q2_p_q3;
   const double cos_q1_m_q2_p_q3 = cos_q1_m_q2*cos_q3 - sin_q1_m_q2*sin_q3;
   const double x31 = cos_q1_m_q2_p_q3*EXO_PC(39);
   const double x29 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3;
   const double x55 = plant_l2*sin_q1_m_q2 + x29;
   const double x60 = EXO_DIST_ON*(EXO_PC(34) + x30*(plant_l1*sin_q1 + x55) + x34*(cos_q1*plant_l1 - x31 - x32 + x54));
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
   const double plant_g = EXO_PC(46);
   const double plant_q_Gsum3 = plant_g*(cos_q1_m_q2_p_q3*EXO_PC(4) + EXO_PC(24)*sin_q1_m_q2_p_q3);
   const double plant_q_Gsum2 = plant_g*(cos_q1_m_q2*EXO_PC(8) + EXO_PC(3)*sin_q1_m_q2) + plant_q_Gsum3;
   const double plant_q_Gsum1 = plant_g*(cos_q1*EXO_PC(7) + EXO_PC(2)*sin_q1) + plant_q_Gsum2;
   const double cos_qhat1 = EXO_TRIG(7), sin_qhat1 = EXO_TRIG(6), cos_qhat2 = EXO_TRIG(9);
   const double sin_qhat2 = EXO_TRIG(8), ctrl_g = EXO_PC(92);
   const double sin_qhat1_m_qhat2 = -cos_qhat1*sin_qhat2 + cos_qhat2*sin_qhat1;
   const double cos_qhat1_m_qhat2 = cos_qhat1*cos_qhat2 + sin_qhat1*sin_qhat2;
   const double cos_qhat3 = EXO_TRIG(11), sin_qhat3 = EXO_TRIG(10);
   const double sin_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*sin_qhat3 + cos_qhat3*sin_qhat1_m_qhat2;
   const double cos_qhat1_m_qhat2_p_qhat3 = cos_qhat1_m_qhat2*cos_qhat3 - sin_qhat1_m_qhat2*sin_qhat3;
   const double ctrl_qhat_Gsum3 = ctrl_g*(cos_qhat1_m_qhat2_p_qhat3*EXO_PC(70) + EXO_PC(90)*sin_qhat1_m_qhat2_p_qhat3);
   const double ctrl_qhat_Gsum2 = ctrl_g*(cos_qhat1_m_qhat2*EXO_PC(74) + EXO_PC(69)*sin_qhat1_m_qhat2) + ctrl_qhat_Gsum3;
   const double ctrl_qhat_Gsum1 = ctrl_g*(cos_qhat1*EXO_PC(73) + EXO_PC(68)*sin_qhat1) + ctrl_qhat_Gsum2;
   const double q1d_ddot = EXO_REF(6), q1d_dot = EXO_REF(3), what1 = EXO_STATE(7);
   const double x36 = -what1;
   #if !EXO_X
   const double x37 = EXO_PC(101)*(-q1d_dot - x36);
   #endif
   const double q1d = EXO_REF(0);
   const double x38 = -EXO_STATE(6);
   const double x39 = EXO_PC(102)*(-q1d - x38);
   #if !EXO_X
   const double x40 = q1d_ddot - x37 - x39;
   #endif
   const double q2d_ddot = EXO_REF(7), q2d_dot = EXO_REF(4), what2 = EXO_STATE(9);
   const double x6 = -what2;
   #if !EXO_X
   const double x41 = EXO_PC(97)*(-q2d_dot - x6);
   #endif
   const double q2d = EXO_REF(1);
   const double x42 = -EXO_STATE(8);
   const double x43 = EXO_PC(103)*(-q2d - x42);
   #if !EXO_X
   const double x44 = q2d_ddot - x41 - x43;
   #endif
   const double q3d_ddot = EXO_REF(8), q3d_dot = EXO_REF(5), what3 = EXO_STATE(11);
   const double x45 = -what3;
   #if !EXO_X
   const double x46 = EXO_PC(98)*(-q3d_dot - x45);
   #endif
   const double q3d = EXO_REF(2);
   const double x47 = -EXO_STATE(10);
   const double x48 = EXO_PC(105)*(-q3d - x47);
   #if !EXO_X
   const double x49 = q3d_ddot - x46 - x48;
   #endif
   const double par15 = EXO_PC(81);
   const double sin_qhat2_m_qhat3 = -cos_qhat2*sin_qhat3 + cos_qhat3*sin_qhat2;
   const double cos_qhat2_m_qhat3 = cos_qhat2*cos_qhat3 + sin_qhat2*sin_qhat3;
   const double par16 = EXO_PC(82);
   const double ctrl_qhat_R2_3 = cos_qhat3*EXO_PC(86) + par16*sin_qhat3 + EXO_PC(87);
   const double ctrl_qhat_R1_3 = cos_qhat2_m_qhat3*par15 + ctrl_qhat_R2_3 + sin_qhat2_m_qhat3*EXO_PC(71);
   const double ctrl_qhat_R2_2 = 2*ctrl_qhat_R2_3 + EXO_PC(88);
   const double par13 = EXO_PC(79);
   const double x12 = -ctrl_qhat_R2_3;
   const double ctrl_qhat_R1_2 = cos_qhat2*par13 + ctrl_qhat_R1_3 + ctrl_qhat_R2_2 + sin_qhat2*EXO_PC(75) + x12;
   const double ctrl_qhat_R1_1 = 2*ctrl_qhat_R1_2 - ctrl_qhat_R2_2 + EXO_PC(89);
   const double ctrl_qhat_A1_2 = cos_qhat2*EXO_PC(78) + par13*sin_qhat2;
   const double ctrl_qhat_A1_3 = cos_qhat2_m_qhat3*EXO_PC(80) + par15*sin_qhat2_m_qhat3;
   const double ctrl_qhat_w2 = what1 + x6;
   const double ctrl_qhat_wsq2 = ctrl_qhat_w2*ctrl_qhat_w2;
   const double ctrl_qhat_w3 = ctrl_qhat_w2 + what3;
   const double ctrl_qhat_wsq3 = ctrl_qhat_w3*ctrl_qhat_w3;
   const double ctrl_qhat_A2_3 = cos_qhat3*par16 + EXO_PC(83)*sin_qhat3;
   const double ctrl_qhat_wsq1 = what1*what1;
   const double ctrl_qhat_csum3 = -ctrl_qhat_A1_3*ctrl_qhat_wsq1 - ctrl_qhat_A2_3*ctrl_qhat_wsq2;
   const double ctrl_qhat_csum2 = -ctrl_qhat_A1_2*ctrl_qhat_wsq1 + ctrl_qhat_A2_3*ctrl_qhat_wsq3 + ctrl_qhat_csum3;
   const double ctrl_qhat_csum1 = ctrl_qhat_A1_2*ctrl_qhat_wsq2 + ctrl_qhat_A1_3*ctrl_qhat_wsq3 + ctrl_qhat_csum2;
   const double Mc1_2 = -ctrl_qhat_R1_2;
   const double x19 = EXO_PC(100)*(ctrl_qhat_R1_1*what1 + Mc1_2*what2 + ctrl_qhat_R1_3*what3 - EXO_STATE(12));
   #if !EXO_X
   const double x61 = ctrl_qhat_R1_1*x40 + Mc1_2*x44 + ctrl_qhat_R1_3*x49 + ctrl_qhat_csum1 - x19;
   const double x62 = ctrl_qhat_Gsum1 + x61;
   const double x63 = -plant_q_Gsum1 - plant_q_csum1 + x60 + x62;
   #endif
   const double x33 = x31 + x32;
   const double x56 = EXO_DIST_ON*(EXO_PC(35) - x30*x55 + x34*(x33 - x54));
   const double c_2 = -plant_q_csum2;
   const double G_2 = -plant_q_Gsum2;
   const double Gc_2 = -ctrl_qhat_Gsum2;
   const double x20 = EXO_PC(99)*(Mc1_2*what1 + ctrl_qhat_R2_2*what2 + x12*what3 - EXO_STATE(13));
   const double cc_2 = -ctrl_qhat_csum2;
   #if !EXO_X
   const double x57 = Mc1_2*x40 + ctrl_qhat_R2_2*x44 + x12*x49 + cc_2 - x20;
   const double x58 = Gc_2 + x57;
   const double x59 = -G_2 - c_2 + x56 + x58;
   #endif
   const double x35 = EXO_DIST_ON*(EXO_PC(32) + x29*x30 - x33*x34);
   const double Mc3_3 = EXO_PC(91);
   const double x21 = EXO_PC(104)*(ctrl_qhat_R1_3*what1 + x12*what2 + Mc3_3*what3 - EXO_STATE(14));
   #if !EXO_X
   const double x50 = ctrl_qhat_R1_3*x40 + x12*x44 + Mc3_3*x49 + ctrl_qhat_csum3 - x21;
   const double x51 = ctrl_qhat_Gsum3 + x50;
   const double x52 = -plant_q_Gsum3 - plant_q_csum3 + x35 + x51;
   const double M_x0_1 = M_idet*(x28*x52 + x53*x59 + x63*(plant_q_R2_2*M3_3 - x16));
   #else
   const double friction_fc3 = EXO_PC(48), x92 = EXO_PC(27);
   const double x68 = EXO_PC(101)*(-q1d_dot + what1);
   const double x71 = q1d_ddot - x39 - x68;
   const double x72 = EXO_PC(97)*(-q2d_dot + what2);
   const double x75 = q2d_ddot - x43 - x72;
   const double x76 = EXO_PC(98)*(-q3d_dot + what3);
   const double x79 = q3d_ddot - x48 - x76;
   const double x88 = ctrl_qhat_R1_3*x71 + x12*x75 + Mc3_3*x79 + ctrl_qhat_csum3 - x21;
   const double x89 = ctrl_qhat_Gsum3 + x88;
   const double x90 = fmin(fmax(x89, EXO_PC(55)), EXO_PC(58));
   const double x91 = -x90;
   const double x95 = -plant_q_Gsum3 - plant_q_csum3 + EXO_DIST_ON*(EXO_PC(32) + x29*x30 + x34*(-x31 - x32)) + EXO_PC(28)*q3dot - x91 - ((friction_fc3 == 0) ? (
      0
   )
   : (
      friction_fc3*tanh(q3dot*x92)
   ));
   const double friction_fc2 = EXO_PC(45);
   const double x84 = Mc1_2*x71 + ctrl_qhat_R2_2*x75 + x12*x79 + cc_2 - x20;
   const double x85 = Gc_2 + x84;
   const double x86 = fmin(fmax(x85, EXO_PC(56)), EXO_PC(59));
   const double x87 = -x86;
   const double x96 = cos_q1_m_q2_p_q3*plant_d3 + EXO_PC(0)*sin_q1_m_q2_p_q3 + plant_l2*sin_q1_m_q2;
   const double x97 = -G_2 - c_2 + EXO_DIST_ON*(EXO_PC(35) - x30*x96 + x34*(cos_q1_m_q2*EXO_PC(29) + x31 + x32)) + EXO_PC(30)*q2dot - x87 - ((friction_fc2 == 0) ? (
      0
   )
   : (
      friction_fc2*tanh(q2dot*x92)
   ));
   const double friction_fc1 = EXO_PC(38);
   const double x80 = ctrl_qhat_R1_1*x71 + Mc1_2*x75 + ctrl_qhat_R1_3*x79 + ctrl_qhat_csum1 - x19;
   const double x81 = ctrl_qhat_Gsum1 + x80;
   const double x82 = fmin(fmax(x81, EXO_PC(57)), EXO_PC(60));
   const double x83 = -x82;
   const double x98 = -plant_q_Gsum1 - plant_q_csum1 + EXO_DIST_ON*(EXO_PC(34) + x30*(plant_l1*sin_q1 + x96) + x34*(cos_q1*plant_l1 - x31 - x32 + x54)) + EXO_PC(31)*q1dot - x83 - ((friction_fc1 == 0) ? (
      0
   )
   : (
      friction_fc1*tanh(q1dot*x92)
   ));
   const double M_x0_1_x = M_idet*(x28*x95 + x53*x97 + x98*(plant_q_R2_2*M3_3 - x16));
   #endif
   EXO_DX(1) = EXO_XSEL(M_x0_1, M_x0_1_x);
   EXO_DX(2) = q2dot;
   const double x64 = -plant_q_R1_1*x5 + M1_2*plant_q_R1_3;
   #if !EXO_X
   const double M_x0_2 = M_idet*(x52*x64 + x53*x63 + x59*(plant_q_R1_1*M3_3 - x18));
   #else
   const double M_x0_2_x = M_idet*(x53*x98 + x64*x95 + x97*(plant_q_R1_1*M3_3 - x18));
   #endif
   EXO_DX(3) = EXO_XSEL(M_x0_2, M_x0_2_x);
   EXO_DX(4) = q3dot;
   #if !EXO_X
   const double M_x0_3 = M_idet*(x28*x63 + x52*(plant_q_R1_1*plant_q_R2_2 - x17) + x59*x64);
   #else
   const double M_x0_3_x = M_idet*(x28*x98 + x64*x97 + x95*(plant_q_R1_1*plant_q_R2_2 - x17));
   #endif
   EXO_DX(5) = EXO_XSEL(M_x0_3, M_x0_3_x);
   const double x65 = -EXO_STATE(0) - x38;
   EXO_DX(6) = EXO_PC(106)*x65 - x36;
   const double hgo_uses_tauhat = EXO_PC(112), par24 = EXO_PC(93);
   const double x14 = Mc1_2*Mc1_2;
   const double x15 = ctrl_qhat_R1_3*ctrl_qhat_R1_3;
   const double x13 = x12*x12;
   const double Mc_det = ctrl_qhat_R1_1*ctrl_qhat_R2_2*Mc3_3 - ctrl_qhat_R1_1*x13 + 2*Mc1_2*ctrl_qhat_R1_3*x12 - ctrl_qhat_R2_2*x15 + par24*x14;
   const double Mc_idet = 1.0/Mc_det;
   const double x23 = Mc1_2*x12 - ctrl_qhat_R1_3*ctrl_qhat_R2_2;
   const double x22 = Mc1_2*par24 + ctrl_qhat_R1_3*x12;
   const double x24 = x19*(ctrl_qhat_R2_2*Mc3_3 - x13) + x20*x22 + x21*x23;
   const double Mc_x0_1 = Mc_idet*x24;
   #if !EXO_X
   const double Mc_x1_1 = -Mc_idet*x24;
   #else
   const double excess1 = x81 + x83;
   const double x101 = -excess1 - x19;
   const double excess2 = x85 + x87;
   const double x99 = -excess2 - x20;
   const double excess3 = x89 + x91;
   const double x100 = -excess3 - x21;
   const double Mc_x1_1_x = Mc_idet*(x100*x23 + x101*(ctrl_qhat_R2_2*Mc3_3 - x13) + x22*x99);
   #endif
   EXO_DX(7) = EXO_XSEL(Mc_x0_1*hgo_uses_tauhat + Mc_x1_1 + EXO_PC(107)*x65 + q1d_ddot - x37 - x39, Mc_x0_1*hgo_uses_tauhat + Mc_x1_1_x + EXO_PC(107)*(-EXO_STATE(0) - x38) + q1d_ddot - x39 - x68);
   const double x66 = -EXO_STATE(2) - x42;
   EXO_DX(8) = EXO_PC(108)*x66 - x6;
   const double x25 = -ctrl_qhat_R1_1*x12 + Mc1_2*ctrl_qhat_R1_3;
   const double x26 = x19*x22 + x20*(ctrl_qhat_R1_1*Mc3_3 - x15) + x21*x25;
   const double Mc_x0_2 = Mc_idet*x26;
   #if !EXO_X
   const double Mc_x1_2 = -Mc_idet*x26;
   #else
   const double Mc_x1_2_x = Mc_idet*(x100*x25 + x101*x22 + x99*(ctrl_qhat_R1_1*Mc3_3 - x15));
   #endif
   EXO_DX(9) = EXO_XSEL(Mc_x0_2*hgo_uses_tauhat + Mc_x1_2 + EXO_PC(109)*x66 + q2d_ddot - x41 - x43, Mc_x0_2*hgo_uses_tauhat + Mc_x1_2_x + EXO_PC(109)*(-EXO_STATE(2) - x42) + q2d_ddot - x43 - x72);
   const double x67 = -EXO_STATE(4) - x47;
   EXO_DX(10) = EXO_PC(110)*x67 - x45;
   const double x27 = x19*x23 + x20*x25 + x21*(ctrl_qhat_R1_1*ctrl_qhat_R2_2 - x14);
   const double Mc_x0_3 = Mc_idet*x27;
   #if !EXO_X
   const double Mc_x1_3 = -Mc_idet*x27;
   #else
   const double Mc_x1_3_x = Mc_idet*(x100*(ctrl_qhat_R1_1*ctrl_qhat_R2_2 - x14) + x101*x23 + x25*x99);
   #endif
   EXO_DX(11) = EXO_XSEL(Mc_x0_3*hgo_uses_tauhat + Mc_x1_3 + EXO_PC(111)*x67 + q3d_ddot - x46 - x48, Mc_x0_3*hgo_uses_tauhat + Mc_x1_3_x + EXO_PC(111)*(-EXO_STATE(4) - x47) + q3d_ddot - x48 - x76);
   const double ctrl_qhat_tsum3 = -ctrl_qhat_w3*(-ctrl_qhat_A1_3*what1 - ctrl_qhat_A2_3*ctrl_qhat_w2);
   const double ctrl_qhat_tsum2 = ctrl_qhat_tsum3 - ctrl_qhat_w2*(-ctrl_qhat_A1_2*what1 + ctrl_qhat_A2_3*ctrl_qhat_w3);
   const double ctrl_qhat_tsum1 = ctrl_qhat_tsum2 - what1*(ctrl_qhat_A1_2*ctrl_qhat_w2 + ctrl_qhat_A1_3*ctrl_qhat_w3);
   EXO_DX(12) = EXO_XSEL(ctrl_qhat_tsum1 + x19 + x61, ctrl_qhat_tsum1 - excess1 + x19 + x80);
   EXO_DX(13) = EXO_XSEL(-ctrl_qhat_tsum2 + x20 + x57, -ctrl_qhat_tsum2 - excess2 + x20 + x84);
   EXO_DX(14) = EXO_XSEL(ctrl_qhat_tsum3 + x21 + x50, ctrl_qhat_tsum3 - excess3 + x21 + x88);
   if (out) {
      out[0] = EXO_XSEL(x62, x82);
      out[1] = EXO_XSEL(x58, x86);
      out[2] = EXO_XSEL(x51, x90);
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
