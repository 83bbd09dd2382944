/* Model exo2 (hip and knee, the paper's leg (Table 1)) of exo2.toml: the closed loops' parameter-only values.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#include <math.h>

#include "exo2_kernels.h"

/* exo2_passive_lagrangian's parameter-only values into c[23] (derive/constants.py); c NULL: the count */
int exo2_passive_lagrangian_constants(const void * params, double * c)
{
   if (!c) return 23;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.g;
   c[3] = p->tau_load[0];
   c[4] = p->k[0][0];
   c[5] = p->k[0][1];
   c[6] = p->tau_load[1];
   c[7] = p->k[1][0];
   c[8] = p->k[1][1];
   c[9] = p->plant.d[0]*p->plant.m[0] + p->plant.l[0]*p->plant.m[1];
   c[10] = p->plant.d[1]*p->plant.m[1];
   c[11] = p->plant.d_perp[0]*p->plant.m[0];
   c[12] = p->plant.d_perp[1]*p->plant.m[1];
   c[13] = p->plant.l[0]*c[12];
   c[14] = -c[13];
   c[15] = p->plant.l[0]*c[10];
   c[16] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1] + p->plant.d_perp[1]*p->plant.d_perp[1]);
   c[17] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0] + p->plant.d_perp[0]*p->plant.d_perp[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) - c[16];
   c[18] = c[16];
   c[19] = p->r[0][0];
   c[20] = p->r[0][1];
   c[21] = p->r[1][0];
   c[22] = p->r[1][1];
   return 23;
}

/* exo2_passive_lagrangian_x's parameter-only values into c[28] (derive/constants.py); c NULL: the count */
int exo2_passive_lagrangian_x_constants(const void * params, double * c)
{
   if (!c) return 28;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.g;
   c[3] = p->tau_load[0];
   c[4] = p->friction_fc[0];
   c[5] = p->k[0][0];
   c[6] = p->k[0][1];
   c[7] = p->tau_load[1];
   c[8] = p->friction_fc[1];
   c[9] = p->k[1][0];
   c[10] = p->k[1][1];
   c[11] = 1.0/p->friction_eps;
   c[12] = p->plant.d[0]*p->plant.m[0] + p->plant.l[0]*p->plant.m[1];
   c[13] = p->plant.d[1]*p->plant.m[1];
   c[14] = p->plant.d_perp[0]*p->plant.m[0];
   c[15] = p->plant.d_perp[1]*p->plant.m[1];
   c[16] = p->plant.l[0]*c[15];
   c[17] = -c[16];
   c[18] = p->plant.l[0]*c[13];
   c[19] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1] + p->plant.d_perp[1]*p->plant.d_perp[1]);
   c[20] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0] + p->plant.d_perp[0]*p->plant.d_perp[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) - c[19];
   c[21] = c[19];
   c[22] = -p->friction_b[0];
   c[23] = -p->friction_b[1];
   c[24] = p->r[0][0];
   c[25] = p->r[0][1];
   c[26] = p->r[1][0];
   c[27] = p->r[1][1];
   return 28;
}

/* exo2_passive_paper's parameter-only values into c[20] (derive/constants.py); c NULL: the count */
int exo2_passive_paper_constants(const void * params, double * c)
{
   if (!c) return 20;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->tau_load[0];
   c[3] = p->k[0][0];
   c[4] = p->k[0][1];
   c[5] = p->tau_load[1];
   c[6] = p->k[1][0];
   c[7] = p->k[1][1];
   const double x0 = p->plant.d[1]*p->plant.m[1];
   c[8] = p->plant.l[0]*x0;
   c[9] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]);
   c[10] = p->plant.g*x0;
   c[11] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) + c[9];
   c[12] = c[9];
   c[13] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[14] = p->plant.g*p->plant.m[1];
   c[15] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[16] = p->r[0][0];
   c[17] = p->r[0][1];
   c[18] = p->r[1][0];
   c[19] = p->r[1][1];
   return 20;
}

/* exo2_passive_paper_x's parameter-only values into c[25] (derive/constants.py); c NULL: the count */
int exo2_passive_paper_x_constants(const void * params, double * c)
{
   if (!c) return 25;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->tau_load[0];
   c[3] = p->friction_fc[0];
   c[4] = p->k[0][0];
   c[5] = p->k[0][1];
   c[6] = p->tau_load[1];
   c[7] = p->friction_fc[1];
   c[8] = p->k[1][0];
   c[9] = p->k[1][1];
   const double x0 = p->plant.d[1]*p->plant.m[1];
   c[10] = p->plant.l[0]*x0;
   c[11] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]);
   c[12] = 1.0/p->friction_eps;
   c[13] = p->plant.g*x0;
   c[14] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) + c[11];
   c[15] = c[11];
   c[16] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[17] = p->plant.g*p->plant.m[1];
   c[18] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[19] = -p->friction_b[0];
   c[20] = -p->friction_b[1];
   c[21] = p->r[0][0];
   c[22] = p->r[0][1];
   c[23] = p->r[1][0];
   c[24] = p->r[1][1];
   return 25;
}

/* exo2_driven_lagrangian's parameter-only values into c[23] (derive/constants.py); c NULL: the count */
int exo2_driven_lagrangian_constants(const void * params, double * c)
{
   if (!c) return 23;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.g;
   c[3] = p->tau_load[0];
   c[4] = p->k[0][0];
   c[5] = p->k[0][1];
   c[6] = p->tau_load[1];
   c[7] = p->k[1][0];
   c[8] = p->k[1][1];
   c[9] = p->plant.d[0]*p->plant.m[0] + p->plant.l[0]*p->plant.m[1];
   c[10] = p->plant.d[1]*p->plant.m[1];
   c[11] = p->plant.d_perp[0]*p->plant.m[0];
   c[12] = p->plant.d_perp[1]*p->plant.m[1];
   c[13] = p->plant.l[0]*c[12];
   c[14] = -c[13];
   c[15] = p->plant.l[0]*c[10];
   c[16] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1] + p->plant.d_perp[1]*p->plant.d_perp[1]);
   c[17] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0] + p->plant.d_perp[0]*p->plant.d_perp[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) - c[16];
   c[18] = c[16];
   c[19] = p->r[0][0];
   c[20] = p->r[0][1];
   c[21] = p->r[1][0];
   c[22] = p->r[1][1];
   return 23;
}

/* exo2_driven_lagrangian_x's parameter-only values into c[32] (derive/constants.py); c NULL: the count */
int exo2_driven_lagrangian_x_constants(const void * params, double * c)
{
   if (!c) return 32;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.g;
   c[3] = p->tau_load[0];
   c[4] = p->friction_fc[0];
   c[5] = p->tau_max[0];
   c[6] = p->k[0][0];
   c[7] = p->k[0][1];
   c[8] = p->tau_load[1];
   c[9] = p->friction_fc[1];
   c[10] = p->tau_max[1];
   c[11] = p->k[1][0];
   c[12] = p->k[1][1];
   c[13] = -p->tau_max[1];
   c[14] = 1.0/p->friction_eps;
   c[15] = -p->tau_max[0];
   c[16] = p->plant.d[0]*p->plant.m[0] + p->plant.l[0]*p->plant.m[1];
   c[17] = p->plant.d[1]*p->plant.m[1];
   c[18] = p->plant.d_perp[0]*p->plant.m[0];
   c[19] = p->plant.d_perp[1]*p->plant.m[1];
   c[20] = p->plant.l[0]*c[19];
   c[21] = -c[20];
   c[22] = p->plant.l[0]*c[17];
   c[23] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1] + p->plant.d_perp[1]*p->plant.d_perp[1]);
   c[24] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0] + p->plant.d_perp[0]*p->plant.d_perp[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) - c[23];
   c[25] = c[23];
   c[26] = -p->friction_b[0];
   c[27] = -p->friction_b[1];
   c[28] = p->r[0][0];
   c[29] = p->r[0][1];
   c[30] = p->r[1][0];
   c[31] = p->r[1][1];
   return 32;
}

/* exo2_driven_paper's parameter-only values into c[20] (derive/constants.py); c NULL: the count */
int exo2_driven_paper_constants(const void * params, double * c)
{
   if (!c) return 20;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->tau_load[0];
   c[3] = p->k[0][0];
   c[4] = p->k[0][1];
   c[5] = p->tau_load[1];
   c[6] = p->k[1][0];
   c[7] = p->k[1][1];
   const double x0 = p->plant.d[1]*p->plant.m[1];
   c[8] = p->plant.l[0]*x0;
   c[9] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]);
   c[10] = p->plant.g*x0;
   c[11] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) + c[9];
   c[12] = c[9];
   c[13] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[14] = p->plant.g*p->plant.m[1];
   c[15] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[16] = p->r[0][0];
   c[17] = p->r[0][1];
   c[18] = p->r[1][0];
   c[19] = p->r[1][1];
   return 20;
}

/* exo2_driven_paper_x's parameter-only values into c[29] (derive/constants.py); c NULL: the count */
int exo2_driven_paper_x_constants(const void * params, double * c)
{
   if (!c) return 29;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->tau_load[0];
   c[3] = p->friction_fc[0];
   c[4] = p->tau_max[0];
   c[5] = p->k[0][0];
   c[6] = p->k[0][1];
   c[7] = p->tau_load[1];
   c[8] = p->friction_fc[1];
   c[9] = p->tau_max[1];
   c[10] = p->k[1][0];
   c[11] = p->k[1][1];
   const double x0 = p->plant.d[1]*p->plant.m[1];
   c[12] = p->plant.l[0]*x0;
   c[13] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]);
   c[14] = -p->tau_max[1];
   c[15] = 1.0/p->friction_eps;
   c[16] = -p->tau_max[0];
   c[17] = p->plant.g*x0;
   c[18] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) + c[13];
   c[19] = c[13];
   c[20] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[21] = p->plant.g*p->plant.m[1];
   c[22] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[23] = -p->friction_b[0];
   c[24] = -p->friction_b[1];
   c[25] = p->r[0][0];
   c[26] = p->r[0][1];
   c[27] = p->r[1][0];
   c[28] = p->r[1][1];
   return 29;
}

/* exo2_nominal_lagrangian's parameter-only values into c[38] (derive/constants.py); c NULL: the count */
int exo2_nominal_lagrangian_constants(const void * params, double * c)
{
   if (!c) return 38;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.g;
   c[3] = p->ctrl.g;
   c[4] = p->tau_load[0];
   c[5] = p->k[0][0];
   c[6] = p->k[0][1];
   c[7] = p->tau_load[1];
   c[8] = p->k[1][0];
   c[9] = p->k[1][1];
   c[10] = -p->kd[0];
   c[11] = -p->kp[0];
   c[12] = -p->kd[1];
   c[13] = -p->kp[1];
   c[14] = p->plant.d[0]*p->plant.m[0] + p->plant.l[0]*p->plant.m[1];
   c[15] = p->plant.d[1]*p->plant.m[1];
   c[16] = p->plant.d_perp[0]*p->plant.m[0];
   c[17] = p->plant.d_perp[1]*p->plant.m[1];
   c[18] = p->plant.l[0]*c[17];
   c[19] = -c[18];
   c[20] = p->plant.l[0]*c[15];
   c[21] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1] + p->plant.d_perp[1]*p->plant.d_perp[1]);
   c[22] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0] + p->plant.d_perp[0]*p->plant.d_perp[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) - c[21];
   c[23] = p->ctrl.d[0]*p->ctrl.m[0] + p->ctrl.l[0]*p->ctrl.m[1];
   c[24] = p->ctrl.d[1]*p->ctrl.m[1];
   c[25] = p->ctrl.d_perp[0]*p->ctrl.m[0];
   c[26] = p->ctrl.d_perp[1]*p->ctrl.m[1];
   c[27] = p->ctrl.l[0]*c[26];
   c[28] = -c[27];
   c[29] = p->ctrl.l[0]*c[24];
   c[30] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1] + p->ctrl.d_perp[1]*p->ctrl.d_perp[1]);
   c[31] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0] + p->ctrl.d_perp[0]*p->ctrl.d_perp[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) - c[30];
   c[32] = c[21];
   c[33] = c[30];
   c[34] = p->r[0][0];
   c[35] = p->r[0][1];
   c[36] = p->r[1][0];
   c[37] = p->r[1][1];
   return 38;
}

/* exo2_nominal_lagrangian_x's parameter-only values into c[47] (derive/constants.py); c NULL: the count */
int exo2_nominal_lagrangian_x_constants(const void * params, double * c)
{
   if (!c) return 47;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.g;
   c[3] = p->ctrl.g;
   c[4] = p->tau_load[0];
   c[5] = p->friction_fc[0];
   c[6] = p->tau_max[0];
   c[7] = p->k[0][0];
   c[8] = p->k[0][1];
   c[9] = p->tau_load[1];
   c[10] = p->friction_fc[1];
   c[11] = p->tau_max[1];
   c[12] = p->k[1][0];
   c[13] = p->k[1][1];
   c[14] = 1.0/p->friction_eps;
   c[15] = -p->kd[0];
   c[16] = -p->kp[0];
   c[17] = -p->kd[1];
   c[18] = -p->kp[1];
   c[19] = p->plant.d[0]*p->plant.m[0] + p->plant.l[0]*p->plant.m[1];
   c[20] = p->plant.d[1]*p->plant.m[1];
   c[21] = p->plant.d_perp[0]*p->plant.m[0];
   c[22] = p->plant.d_perp[1]*p->plant.m[1];
   c[23] = p->plant.l[0]*c[22];
   c[24] = -c[23];
   c[25] = p->plant.l[0]*c[20];
   c[26] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1] + p->plant.d_perp[1]*p->plant.d_perp[1]);
   c[27] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0] + p->plant.d_perp[0]*p->plant.d_perp[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) - c[26];
   c[28] = p->ctrl.d[0]*p->ctrl.m[0] + p->ctrl.l[0]*p->ctrl.m[1];
   c[29] = p->ctrl.d[1]*p->ctrl.m[1];
   c[30] = p->ctrl.d_perp[0]*p->ctrl.m[0];
   c[31] = p->ctrl.d_perp[1]*p->ctrl.m[1];
   c[32] = p->ctrl.l[0]*c[31];
   c[33] = -c[32];
   c[34] = p->ctrl.l[0]*c[29];
   c[35] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1] + p->ctrl.d_perp[1]*p->ctrl.d_perp[1]);
   c[36] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0] + p->ctrl.d_perp[0]*p->ctrl.d_perp[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) - c[35];
   c[37] = c[26];
   c[38] = c[35];
   c[39] = -p->tau_max[0];
   c[40] = -p->friction_b[0];
   c[41] = -p->tau_max[1];
   c[42] = -p->friction_b[1];
   c[43] = p->r[0][0];
   c[44] = p->r[0][1];
   c[45] = p->r[1][0];
   c[46] = p->r[1][1];
   return 47;
}

/* exo2_nominal_paper's parameter-only values into c[33] (derive/constants.py); c NULL: the count */
int exo2_nominal_paper_constants(const void * params, double * c)
{
   if (!c) return 33;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->ctrl.g;
   c[3] = p->tau_load[0];
   c[4] = p->k[0][0];
   c[5] = p->k[0][1];
   c[6] = p->tau_load[1];
   c[7] = p->k[1][0];
   c[8] = p->k[1][1];
   const double x0 = p->plant.d[1]*p->plant.m[1];
   c[9] = p->plant.l[0]*x0;
   c[10] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]);
   const double x4 = p->ctrl.d[1]*p->ctrl.m[1];
   c[11] = p->ctrl.l[0]*x4;
   c[12] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1]);
   c[13] = -p->kd[0];
   c[14] = -p->kp[0];
   c[15] = -p->kd[1];
   c[16] = -p->kp[1];
   c[17] = p->plant.g*x0;
   c[18] = p->ctrl.g*x4;
   c[19] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) + c[10];
   c[20] = c[10];
   c[21] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) + c[12];
   c[22] = c[12];
   c[23] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[24] = p->plant.g*p->plant.m[1];
   c[25] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[26] = p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   c[27] = p->ctrl.d[0]*p->ctrl.m[0];
   c[28] = p->ctrl.l[0]*p->ctrl.m[1];
   c[29] = p->r[0][0];
   c[30] = p->r[0][1];
   c[31] = p->r[1][0];
   c[32] = p->r[1][1];
   return 33;
}

/* exo2_nominal_paper_x's parameter-only values into c[42] (derive/constants.py); c NULL: the count */
int exo2_nominal_paper_x_constants(const void * params, double * c)
{
   if (!c) return 42;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->ctrl.g;
   c[3] = p->tau_load[0];
   c[4] = p->friction_fc[0];
   c[5] = p->tau_max[0];
   c[6] = p->k[0][0];
   c[7] = p->k[0][1];
   c[8] = p->tau_load[1];
   c[9] = p->friction_fc[1];
   c[10] = p->tau_max[1];
   c[11] = p->k[1][0];
   c[12] = p->k[1][1];
   const double x0 = p->plant.d[1]*p->plant.m[1];
   c[13] = p->plant.l[0]*x0;
   c[14] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]);
   const double x4 = p->ctrl.d[1]*p->ctrl.m[1];
   c[15] = p->ctrl.l[0]*x4;
   c[16] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1]);
   c[17] = 1.0/p->friction_eps;
   c[18] = -p->kd[0];
   c[19] = -p->kp[0];
   c[20] = -p->kd[1];
   c[21] = -p->kp[1];
   c[22] = p->plant.g*x0;
   c[23] = p->ctrl.g*x4;
   c[24] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) + c[14];
   c[25] = c[14];
   c[26] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) + c[16];
   c[27] = c[16];
   c[28] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[29] = p->plant.g*p->plant.m[1];
   c[30] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[31] = p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   c[32] = p->ctrl.d[0]*p->ctrl.m[0];
   c[33] = p->ctrl.l[0]*p->ctrl.m[1];
   c[34] = -p->tau_max[0];
   c[35] = -p->friction_b[0];
   c[36] = -p->tau_max[1];
   c[37] = -p->friction_b[1];
   c[38] = p->r[0][0];
   c[39] = p->r[0][1];
   c[40] = p->r[1][0];
   c[41] = p->r[1][1];
   return 42;
}

/* exo2_do_full_state_lagrangian's parameter-only values into c[42] (derive/constants.py); c NULL: the count */
int exo2_do_full_state_lagrangian_constants(const void * params, double * c)
{
   if (!c) return 42;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.g;
   c[3] = p->ctrl.g;
   c[4] = p->alpha[0];
   c[5] = p->tau_load[0];
   c[6] = p->k[0][0];
   c[7] = p->k[0][1];
   c[8] = p->alpha[1];
   c[9] = p->tau_load[1];
   c[10] = p->k[1][0];
   c[11] = p->k[1][1];
   c[12] = -p->kd[0];
   c[13] = -p->kp[0];
   c[14] = -p->kd[1];
   c[15] = -p->kp[1];
   c[16] = p->plant.d[0]*p->plant.m[0] + p->plant.l[0]*p->plant.m[1];
   c[17] = p->plant.d[1]*p->plant.m[1];
   c[18] = p->plant.d_perp[0]*p->plant.m[0];
   c[19] = p->plant.d_perp[1]*p->plant.m[1];
   c[20] = p->plant.l[0]*c[19];
   c[21] = -c[20];
   c[22] = p->plant.l[0]*c[17];
   c[23] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1] + p->plant.d_perp[1]*p->plant.d_perp[1]);
   c[24] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0] + p->plant.d_perp[0]*p->plant.d_perp[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) - c[23];
   c[25] = p->ctrl.d[0]*p->ctrl.m[0] + p->ctrl.l[0]*p->ctrl.m[1];
   c[26] = p->ctrl.d[1]*p->ctrl.m[1];
   c[27] = p->ctrl.d_perp[0]*p->ctrl.m[0];
   c[28] = p->ctrl.d_perp[1]*p->ctrl.m[1];
   c[29] = p->ctrl.l[0]*c[28];
   c[30] = -c[29];
   c[31] = p->ctrl.l[0]*c[26];
   c[32] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1] + p->ctrl.d_perp[1]*p->ctrl.d_perp[1]);
   c[33] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0] + p->ctrl.d_perp[0]*p->ctrl.d_perp[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) - c[32];
   c[34] = c[23];
   c[35] = c[32];
   c[36] = -p->alpha[0];
   c[37] = -p->alpha[1];
   c[38] = p->r[0][0];
   c[39] = p->r[0][1];
   c[40] = p->r[1][0];
   c[41] = p->r[1][1];
   return 42;
}

/* exo2_do_full_state_lagrangian_x's parameter-only values into c[52] (derive/constants.py); c NULL: the count */
int exo2_do_full_state_lagrangian_x_constants(const void * params, double * c)
{
   if (!c) return 52;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.g;
   c[3] = p->ctrl.g;
   c[4] = p->kp[0];
   c[5] = p->kd[0];
   c[6] = p->alpha[0];
   c[7] = p->tau_load[0];
   c[8] = p->friction_fc[0];
   c[9] = p->tau_max[0];
   c[10] = p->k[0][0];
   c[11] = p->k[0][1];
   c[12] = p->kp[1];
   c[13] = p->kd[1];
   c[14] = p->alpha[1];
   c[15] = p->tau_load[1];
   c[16] = p->friction_fc[1];
   c[17] = p->tau_max[1];
   c[18] = p->k[1][0];
   c[19] = p->k[1][1];
   c[20] = 1.0/p->friction_eps;
   c[21] = p->plant.d[0]*p->plant.m[0] + p->plant.l[0]*p->plant.m[1];
   c[22] = p->plant.d[1]*p->plant.m[1];
   c[23] = p->plant.d_perp[0]*p->plant.m[0];
   c[24] = p->plant.d_perp[1]*p->plant.m[1];
   c[25] = p->plant.l[0]*c[24];
   c[26] = -c[25];
   c[27] = p->plant.l[0]*c[22];
   c[28] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1] + p->plant.d_perp[1]*p->plant.d_perp[1]);
   c[29] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0] + p->plant.d_perp[0]*p->plant.d_perp[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) - c[28];
   c[30] = p->ctrl.d[0]*p->ctrl.m[0] + p->ctrl.l[0]*p->ctrl.m[1];
   c[31] = p->ctrl.d[1]*p->ctrl.m[1];
   c[32] = p->ctrl.d_perp[0]*p->ctrl.m[0];
   c[33] = p->ctrl.d_perp[1]*p->ctrl.m[1];
   c[34] = p->ctrl.l[0]*c[33];
   c[35] = -c[34];
   c[36] = p->ctrl.l[0]*c[31];
   c[37] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1] + p->ctrl.d_perp[1]*p->ctrl.d_perp[1]);
   c[38] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0] + p->ctrl.d_perp[0]*p->ctrl.d_perp[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) - c[37];
   c[39] = c[28];
   c[40] = c[37];
   c[41] = -p->tau_max[0];
   c[42] = -p->friction_b[0];
   c[43] = -p->tau_max[1];
   c[44] = -p->friction_b[1];
   c[45] = -c[40];
   c[46] = -p->alpha[0];
   c[47] = -p->alpha[1];
   c[48] = p->r[0][0];
   c[49] = p->r[0][1];
   c[50] = p->r[1][0];
   c[51] = p->r[1][1];
   return 52;
}

/* exo2_do_full_state_paper's parameter-only values into c[37] (derive/constants.py); c NULL: the count */
int exo2_do_full_state_paper_constants(const void * params, double * c)
{
   if (!c) return 37;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->ctrl.g;
   c[3] = p->alpha[0];
   c[4] = p->tau_load[0];
   c[5] = p->k[0][0];
   c[6] = p->k[0][1];
   c[7] = p->alpha[1];
   c[8] = p->tau_load[1];
   c[9] = p->k[1][0];
   c[10] = p->k[1][1];
   const double x0 = p->plant.d[1]*p->plant.m[1];
   c[11] = p->plant.l[0]*x0;
   c[12] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]);
   const double x4 = p->ctrl.d[1]*p->ctrl.m[1];
   c[13] = p->ctrl.l[0]*x4;
   c[14] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1]);
   c[15] = -p->kd[0];
   c[16] = -p->kp[0];
   c[17] = -p->kd[1];
   c[18] = -p->kp[1];
   c[19] = p->plant.g*x0;
   c[20] = p->ctrl.g*x4;
   c[21] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) + c[12];
   c[22] = c[12];
   c[23] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) + c[14];
   c[24] = c[14];
   c[25] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[26] = p->plant.g*p->plant.m[1];
   c[27] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[28] = p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   c[29] = p->ctrl.d[0]*p->ctrl.m[0];
   c[30] = p->ctrl.l[0]*p->ctrl.m[1];
   c[31] = -p->alpha[0];
   c[32] = -p->alpha[1];
   c[33] = p->r[0][0];
   c[34] = p->r[0][1];
   c[35] = p->r[1][0];
   c[36] = p->r[1][1];
   return 37;
}

/* exo2_do_full_state_paper_x's parameter-only values into c[47] (derive/constants.py); c NULL: the count */
int exo2_do_full_state_paper_x_constants(const void * params, double * c)
{
   if (!c) return 47;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->ctrl.g;
   c[3] = p->kp[0];
   c[4] = p->kd[0];
   c[5] = p->alpha[0];
   c[6] = p->tau_load[0];
   c[7] = p->friction_fc[0];
   c[8] = p->tau_max[0];
   c[9] = p->k[0][0];
   c[10] = p->k[0][1];
   c[11] = p->kp[1];
   c[12] = p->kd[1];
   c[13] = p->alpha[1];
   c[14] = p->tau_load[1];
   c[15] = p->friction_fc[1];
   c[16] = p->tau_max[1];
   c[17] = p->k[1][0];
   c[18] = p->k[1][1];
   const double x0 = p->plant.d[1]*p->plant.m[1];
   c[19] = p->plant.l[0]*x0;
   c[20] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]);
   const double x4 = p->ctrl.d[1]*p->ctrl.m[1];
   c[21] = p->ctrl.l[0]*x4;
   c[22] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1]);
   c[23] = 1.0/p->friction_eps;
   c[24] = p->plant.g*x0;
   c[25] = p->ctrl.g*x4;
   c[26] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) + c[20];
   c[27] = c[20];
   c[28] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) + c[22];
   c[29] = c[22];
   c[30] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[31] = p->plant.g*p->plant.m[1];
   c[32] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[33] = p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   c[34] = p->ctrl.d[0]*p->ctrl.m[0];
   c[35] = p->ctrl.l[0]*p->ctrl.m[1];
   c[36] = -p->tau_max[0];
   c[37] = -p->friction_b[0];
   c[38] = -p->tau_max[1];
   c[39] = -p->friction_b[1];
   c[40] = -c[29];
   c[41] = -p->alpha[0];
   c[42] = -p->alpha[1];
   c[43] = p->r[0][0];
   c[44] = p->r[0][1];
   c[45] = p->r[1][0];
   c[46] = p->r[1][1];
   return 47;
}

/* exo2_hgo_do_lagrangian's parameter-only values into c[47] (derive/constants.py); c NULL: the count */
int exo2_hgo_do_lagrangian_constants(const void * params, double * c)
{
   if (!c) return 47;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.g;
   c[3] = p->ctrl.g;
   c[4] = p->hgo_uses_tauhat;
   c[5] = p->kp[0];
   c[6] = p->kd[0];
   c[7] = p->alpha[0];
   c[8] = p->tau_load[0];
   c[9] = p->k[0][0];
   c[10] = p->k[0][1];
   c[11] = p->kp[1];
   c[12] = p->kd[1];
   c[13] = p->alpha[1];
   c[14] = p->tau_load[1];
   c[15] = p->k[1][0];
   c[16] = p->k[1][1];
   c[17] = p->plant.d[0]*p->plant.m[0] + p->plant.l[0]*p->plant.m[1];
   c[18] = p->plant.d[1]*p->plant.m[1];
   c[19] = p->plant.d_perp[0]*p->plant.m[0];
   c[20] = p->plant.d_perp[1]*p->plant.m[1];
   c[21] = p->plant.l[0]*c[20];
   c[22] = -c[21];
   c[23] = p->plant.l[0]*c[18];
   c[24] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1] + p->plant.d_perp[1]*p->plant.d_perp[1]);
   c[25] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0] + p->plant.d_perp[0]*p->plant.d_perp[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) - c[24];
   c[26] = p->ctrl.d[0]*p->ctrl.m[0] + p->ctrl.l[0]*p->ctrl.m[1];
   c[27] = p->ctrl.d[1]*p->ctrl.m[1];
   c[28] = p->ctrl.d_perp[0]*p->ctrl.m[0];
   c[29] = p->ctrl.d_perp[1]*p->ctrl.m[1];
   c[30] = p->ctrl.l[0]*c[29];
   c[31] = -c[30];
   c[32] = p->ctrl.l[0]*c[27];
   c[33] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1] + p->ctrl.d_perp[1]*p->ctrl.d_perp[1]);
   c[34] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0] + p->ctrl.d_perp[0]*p->ctrl.d_perp[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) - c[33];
   c[35] = c[24];
   c[36] = c[33];
   c[37] = -2*p->theta[0];
   c[38] = -(p->theta[0]*p->theta[0]);
   c[39] = -2*p->theta[1];
   c[40] = -(p->theta[1]*p->theta[1]);
   c[41] = -p->alpha[0];
   c[42] = -p->alpha[1];
   c[43] = p->r[0][0];
   c[44] = p->r[0][1];
   c[45] = p->r[1][0];
   c[46] = p->r[1][1];
   return 47;
}

/* exo2_hgo_do_lagrangian_x's parameter-only values into c[57] (derive/constants.py); c NULL: the count */
int exo2_hgo_do_lagrangian_x_constants(const void * params, double * c)
{
   if (!c) return 57;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.g;
   c[3] = p->ctrl.g;
   c[4] = p->hgo_uses_tauhat;
   c[5] = p->kp[0];
   c[6] = p->kd[0];
   c[7] = p->alpha[0];
   c[8] = p->tau_load[0];
   c[9] = p->friction_fc[0];
   c[10] = p->tau_max[0];
   c[11] = p->k[0][0];
   c[12] = p->k[0][1];
   c[13] = p->kp[1];
   c[14] = p->kd[1];
   c[15] = p->alpha[1];
   c[16] = p->tau_load[1];
   c[17] = p->friction_fc[1];
   c[18] = p->tau_max[1];
   c[19] = p->k[1][0];
   c[20] = p->k[1][1];
   c[21] = 1.0/p->friction_eps;
   c[22] = p->plant.d[0]*p->plant.m[0] + p->plant.l[0]*p->plant.m[1];
   c[23] = p->plant.d[1]*p->plant.m[1];
   c[24] = p->plant.d_perp[0]*p->plant.m[0];
   c[25] = p->plant.d_perp[1]*p->plant.m[1];
   c[26] = p->plant.l[0]*c[25];
   c[27] = -c[26];
   c[28] = p->plant.l[0]*c[23];
   c[29] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1] + p->plant.d_perp[1]*p->plant.d_perp[1]);
   c[30] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0] + p->plant.d_perp[0]*p->plant.d_perp[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) - c[29];
   c[31] = p->ctrl.d[0]*p->ctrl.m[0] + p->ctrl.l[0]*p->ctrl.m[1];
   c[32] = p->ctrl.d[1]*p->ctrl.m[1];
   c[33] = p->ctrl.d_perp[0]*p->ctrl.m[0];
   c[34] = p->ctrl.d_perp[1]*p->ctrl.m[1];
   c[35] = p->ctrl.l[0]*c[34];
   c[36] = -c[35];
   c[37] = p->ctrl.l[0]*c[32];
   c[38] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1] + p->ctrl.d_perp[1]*p->ctrl.d_perp[1]);
   c[39] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0] + p->ctrl.d_perp[0]*p->ctrl.d_perp[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) - c[38];
   c[40] = c[29];
   c[41] = c[38];
   c[42] = -p->tau_max[0];
   c[43] = -p->friction_b[0];
   c[44] = -p->tau_max[1];
   c[45] = -p->friction_b[1];
   c[46] = -c[41];
   c[47] = -2*p->theta[0];
   c[48] = -(p->theta[0]*p->theta[0]);
   c[49] = -2*p->theta[1];
   c[50] = -(p->theta[1]*p->theta[1]);
   c[51] = -p->alpha[0];
   c[52] = -p->alpha[1];
   c[53] = p->r[0][0];
   c[54] = p->r[0][1];
   c[55] = p->r[1][0];
   c[56] = p->r[1][1];
   return 57;
}

/* exo2_hgo_do_paper's parameter-only values into c[42] (derive/constants.py); c NULL: the count */
int exo2_hgo_do_paper_constants(const void * params, double * c)
{
   if (!c) return 42;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->ctrl.g;
   c[3] = p->hgo_uses_tauhat;
   c[4] = p->kp[0];
   c[5] = p->kd[0];
   c[6] = p->alpha[0];
   c[7] = p->tau_load[0];
   c[8] = p->k[0][0];
   c[9] = p->k[0][1];
   c[10] = p->kp[1];
   c[11] = p->kd[1];
   c[12] = p->alpha[1];
   c[13] = p->tau_load[1];
   c[14] = p->k[1][0];
   c[15] = p->k[1][1];
   const double x0 = p->plant.d[1]*p->plant.m[1];
   c[16] = p->plant.l[0]*x0;
   c[17] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]);
   const double x4 = p->ctrl.d[1]*p->ctrl.m[1];
   c[18] = p->ctrl.l[0]*x4;
   c[19] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1]);
   c[20] = p->plant.g*x0;
   c[21] = p->ctrl.g*x4;
   c[22] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) + c[17];
   c[23] = c[17];
   c[24] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) + c[19];
   c[25] = c[19];
   c[26] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[27] = p->plant.g*p->plant.m[1];
   c[28] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[29] = p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   c[30] = p->ctrl.d[0]*p->ctrl.m[0];
   c[31] = p->ctrl.l[0]*p->ctrl.m[1];
   c[32] = -2*p->theta[0];
   c[33] = -(p->theta[0]*p->theta[0]);
   c[34] = -2*p->theta[1];
   c[35] = -(p->theta[1]*p->theta[1]);
   c[36] = -p->alpha[0];
   c[37] = -p->alpha[1];
   c[38] = p->r[0][0];
   c[39] = p->r[0][1];
   c[40] = p->r[1][0];
   c[41] = p->r[1][1];
   return 42;
}

/* exo2_hgo_do_paper_x's parameter-only values into c[52] (derive/constants.py); c NULL: the count */
int exo2_hgo_do_paper_x_constants(const void * params, double * c)
{
   if (!c) return 52;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->ctrl.g;
   c[3] = p->hgo_uses_tauhat;
   c[4] = p->kp[0];
   c[5] = p->kd[0];
   c[6] = p->alpha[0];
   c[7] = p->tau_load[0];
   c[8] = p->friction_fc[0];
   c[9] = p->tau_max[0];
   c[10] = p->k[0][0];
   c[11] = p->k[0][1];
   c[12] = p->kp[1];
   c[13] = p->kd[1];
   c[14] = p->alpha[1];
   c[15] = p->tau_load[1];
   c[16] = p->friction_fc[1];
   c[17] = p->tau_max[1];
   c[18] = p->k[1][0];
   c[19] = p->k[1][1];
   const double x0 = p->plant.d[1]*p->plant.m[1];
   c[20] = p->plant.l[0]*x0;
   c[21] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]);
   const double x4 = p->ctrl.d[1]*p->ctrl.m[1];
   c[22] = p->ctrl.l[0]*x4;
   c[23] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1]);
   c[24] = 1.0/p->friction_eps;
   c[25] = p->plant.g*x0;
   c[26] = p->ctrl.g*x4;
   c[27] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) + c[21];
   c[28] = c[21];
   c[29] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) + c[23];
   c[30] = c[23];
   c[31] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[32] = p->plant.g*p->plant.m[1];
   c[33] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[34] = p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   c[35] = p->ctrl.d[0]*p->ctrl.m[0];
   c[36] = p->ctrl.l[0]*p->ctrl.m[1];
   c[37] = -p->tau_max[0];
   c[38] = -p->friction_b[0];
   c[39] = -p->tau_max[1];
   c[40] = -p->friction_b[1];
   c[41] = -c[30];
   c[42] = -2*p->theta[0];
   c[43] = -(p->theta[0]*p->theta[0]);
   c[44] = -2*p->theta[1];
   c[45] = -(p->theta[1]*p->theta[1]);
   c[46] = -p->alpha[0];
   c[47] = -p->alpha[1];
   c[48] = p->r[0][0];
   c[49] = p->r[0][1];
   c[50] = p->r[1][0];
   c[51] = p->r[1][1];
   return 52;
}

/* exo2_do_full_state_momentum_lagrangian's parameter-only values into c[40] (derive/constants.py); c NULL: the count */
int exo2_do_full_state_momentum_lagrangian_constants(const void * params, double * c)
{
   if (!c) return 40;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.g;
   c[3] = p->ctrl.g;
   c[4] = p->alpha[0];
   c[5] = p->tau_load[0];
   c[6] = p->k[0][0];
   c[7] = p->k[0][1];
   c[8] = p->alpha[1];
   c[9] = p->tau_load[1];
   c[10] = p->k[1][0];
   c[11] = p->k[1][1];
   c[12] = -p->kd[0];
   c[13] = -p->kp[0];
   c[14] = -p->kd[1];
   c[15] = -p->kp[1];
   c[16] = p->plant.d[0]*p->plant.m[0] + p->plant.l[0]*p->plant.m[1];
   c[17] = p->plant.d[1]*p->plant.m[1];
   c[18] = p->plant.d_perp[0]*p->plant.m[0];
   c[19] = p->plant.d_perp[1]*p->plant.m[1];
   c[20] = p->plant.l[0]*c[19];
   c[21] = -c[20];
   c[22] = p->plant.l[0]*c[17];
   c[23] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1] + p->plant.d_perp[1]*p->plant.d_perp[1]);
   c[24] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0] + p->plant.d_perp[0]*p->plant.d_perp[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) - c[23];
   c[25] = p->ctrl.d[0]*p->ctrl.m[0] + p->ctrl.l[0]*p->ctrl.m[1];
   c[26] = p->ctrl.d[1]*p->ctrl.m[1];
   c[27] = p->ctrl.d_perp[0]*p->ctrl.m[0];
   c[28] = p->ctrl.d_perp[1]*p->ctrl.m[1];
   c[29] = p->ctrl.l[0]*c[28];
   c[30] = -c[29];
   c[31] = p->ctrl.l[0]*c[26];
   c[32] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1] + p->ctrl.d_perp[1]*p->ctrl.d_perp[1]);
   c[33] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0] + p->ctrl.d_perp[0]*p->ctrl.d_perp[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) - c[32];
   c[34] = c[23];
   c[35] = c[32];
   c[36] = p->r[0][0];
   c[37] = p->r[0][1];
   c[38] = p->r[1][0];
   c[39] = p->r[1][1];
   return 40;
}

/* exo2_do_full_state_momentum_lagrangian_x's parameter-only values into c[49] (derive/constants.py); c NULL: the count */
int exo2_do_full_state_momentum_lagrangian_x_constants(const void * params, double * c)
{
   if (!c) return 49;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.g;
   c[3] = p->ctrl.g;
   c[4] = p->alpha[0];
   c[5] = p->tau_load[0];
   c[6] = p->friction_fc[0];
   c[7] = p->tau_max[0];
   c[8] = p->k[0][0];
   c[9] = p->k[0][1];
   c[10] = p->alpha[1];
   c[11] = p->tau_load[1];
   c[12] = p->friction_fc[1];
   c[13] = p->tau_max[1];
   c[14] = p->k[1][0];
   c[15] = p->k[1][1];
   c[16] = -p->kd[0];
   c[17] = -p->kp[0];
   c[18] = -p->kd[1];
   c[19] = -p->kp[1];
   c[20] = 1.0/p->friction_eps;
   c[21] = p->plant.d[0]*p->plant.m[0] + p->plant.l[0]*p->plant.m[1];
   c[22] = p->plant.d[1]*p->plant.m[1];
   c[23] = p->plant.d_perp[0]*p->plant.m[0];
   c[24] = p->plant.d_perp[1]*p->plant.m[1];
   c[25] = p->plant.l[0]*c[24];
   c[26] = -c[25];
   c[27] = p->plant.l[0]*c[22];
   c[28] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1] + p->plant.d_perp[1]*p->plant.d_perp[1]);
   c[29] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0] + p->plant.d_perp[0]*p->plant.d_perp[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) - c[28];
   c[30] = p->ctrl.d[0]*p->ctrl.m[0] + p->ctrl.l[0]*p->ctrl.m[1];
   c[31] = p->ctrl.d[1]*p->ctrl.m[1];
   c[32] = p->ctrl.d_perp[0]*p->ctrl.m[0];
   c[33] = p->ctrl.d_perp[1]*p->ctrl.m[1];
   c[34] = p->ctrl.l[0]*c[33];
   c[35] = -c[34];
   c[36] = p->ctrl.l[0]*c[31];
   c[37] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1] + p->ctrl.d_perp[1]*p->ctrl.d_perp[1]);
   c[38] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0] + p->ctrl.d_perp[0]*p->ctrl.d_perp[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) - c[37];
   c[39] = c[28];
   c[40] = c[37];
   c[41] = -p->tau_max[0];
   c[42] = -p->friction_b[0];
   c[43] = -p->tau_max[1];
   c[44] = -p->friction_b[1];
   c[45] = p->r[0][0];
   c[46] = p->r[0][1];
   c[47] = p->r[1][0];
   c[48] = p->r[1][1];
   return 49;
}

/* exo2_do_full_state_momentum_paper's parameter-only values into c[35] (derive/constants.py); c NULL: the count */
int exo2_do_full_state_momentum_paper_constants(const void * params, double * c)
{
   if (!c) return 35;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->ctrl.g;
   c[3] = p->alpha[0];
   c[4] = p->tau_load[0];
   c[5] = p->k[0][0];
   c[6] = p->k[0][1];
   c[7] = p->alpha[1];
   c[8] = p->tau_load[1];
   c[9] = p->k[1][0];
   c[10] = p->k[1][1];
   const double x0 = p->plant.d[1]*p->plant.m[1];
   c[11] = p->plant.l[0]*x0;
   c[12] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]);
   const double x4 = p->ctrl.d[1]*p->ctrl.m[1];
   c[13] = p->ctrl.l[0]*x4;
   c[14] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1]);
   c[15] = -p->kd[0];
   c[16] = -p->kp[0];
   c[17] = -p->kd[1];
   c[18] = -p->kp[1];
   c[19] = p->plant.g*x0;
   c[20] = p->ctrl.g*x4;
   c[21] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) + c[12];
   c[22] = c[12];
   c[23] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) + c[14];
   c[24] = c[14];
   c[25] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[26] = p->plant.g*p->plant.m[1];
   c[27] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[28] = p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   c[29] = p->ctrl.d[0]*p->ctrl.m[0];
   c[30] = p->ctrl.l[0]*p->ctrl.m[1];
   c[31] = p->r[0][0];
   c[32] = p->r[0][1];
   c[33] = p->r[1][0];
   c[34] = p->r[1][1];
   return 35;
}

/* exo2_do_full_state_momentum_paper_x's parameter-only values into c[44] (derive/constants.py); c NULL: the count */
int exo2_do_full_state_momentum_paper_x_constants(const void * params, double * c)
{
   if (!c) return 44;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->ctrl.g;
   c[3] = p->alpha[0];
   c[4] = p->tau_load[0];
   c[5] = p->friction_fc[0];
   c[6] = p->tau_max[0];
   c[7] = p->k[0][0];
   c[8] = p->k[0][1];
   c[9] = p->alpha[1];
   c[10] = p->tau_load[1];
   c[11] = p->friction_fc[1];
   c[12] = p->tau_max[1];
   c[13] = p->k[1][0];
   c[14] = p->k[1][1];
   const double x0 = p->plant.d[1]*p->plant.m[1];
   c[15] = p->plant.l[0]*x0;
   c[16] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]);
   const double x4 = p->ctrl.d[1]*p->ctrl.m[1];
   c[17] = p->ctrl.l[0]*x4;
   c[18] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1]);
   c[19] = -p->kd[0];
   c[20] = -p->kp[0];
   c[21] = -p->kd[1];
   c[22] = -p->kp[1];
   c[23] = 1.0/p->friction_eps;
   c[24] = p->plant.g*x0;
   c[25] = p->ctrl.g*x4;
   c[26] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) + c[16];
   c[27] = c[16];
   c[28] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) + c[18];
   c[29] = c[18];
   c[30] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[31] = p->plant.g*p->plant.m[1];
   c[32] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[33] = p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   c[34] = p->ctrl.d[0]*p->ctrl.m[0];
   c[35] = p->ctrl.l[0]*p->ctrl.m[1];
   c[36] = -p->tau_max[0];
   c[37] = -p->friction_b[0];
   c[38] = -p->tau_max[1];
   c[39] = -p->friction_b[1];
   c[40] = p->r[0][0];
   c[41] = p->r[0][1];
   c[42] = p->r[1][0];
   c[43] = p->r[1][1];
   return 44;
}

/* exo2_hgo_do_momentum_lagrangian's parameter-only values into c[46] (derive/constants.py); c NULL: the count */
int exo2_hgo_do_momentum_lagrangian_constants(const void * params, double * c)
{
   if (!c) return 46;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.g;
   c[3] = p->ctrl.g;
   c[4] = p->hgo_uses_tauhat;
   c[5] = p->kp[0];
   c[6] = p->kd[0];
   c[7] = p->alpha[0];
   c[8] = p->tau_load[0];
   c[9] = p->k[0][0];
   c[10] = p->k[0][1];
   c[11] = p->kp[1];
   c[12] = p->kd[1];
   c[13] = p->alpha[1];
   c[14] = p->tau_load[1];
   c[15] = p->k[1][0];
   c[16] = p->k[1][1];
   c[17] = p->plant.d[0]*p->plant.m[0] + p->plant.l[0]*p->plant.m[1];
   c[18] = p->plant.d[1]*p->plant.m[1];
   c[19] = p->plant.d_perp[0]*p->plant.m[0];
   c[20] = p->plant.d_perp[1]*p->plant.m[1];
   c[21] = p->plant.l[0]*c[20];
   c[22] = -c[21];
   c[23] = p->plant.l[0]*c[18];
   c[24] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1] + p->plant.d_perp[1]*p->plant.d_perp[1]);
   c[25] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0] + p->plant.d_perp[0]*p->plant.d_perp[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) - c[24];
   c[26] = p->ctrl.d[0]*p->ctrl.m[0] + p->ctrl.l[0]*p->ctrl.m[1];
   c[27] = p->ctrl.d[1]*p->ctrl.m[1];
   c[28] = p->ctrl.d_perp[0]*p->ctrl.m[0];
   c[29] = p->ctrl.d_perp[1]*p->ctrl.m[1];
   c[30] = p->ctrl.l[0]*c[29];
   c[31] = -c[30];
   c[32] = p->ctrl.l[0]*c[27];
   c[33] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1] + p->ctrl.d_perp[1]*p->ctrl.d_perp[1]);
   c[34] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0] + p->ctrl.d_perp[0]*p->ctrl.d_perp[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) - c[33];
   c[35] = c[24];
   c[36] = c[33];
   c[37] = -c[36];
   c[38] = -2*p->theta[0];
   c[39] = -(p->theta[0]*p->theta[0]);
   c[40] = -2*p->theta[1];
   c[41] = -(p->theta[1]*p->theta[1]);
   c[42] = p->r[0][0];
   c[43] = p->r[0][1];
   c[44] = p->r[1][0];
   c[45] = p->r[1][1];
   return 46;
}

/* exo2_hgo_do_momentum_lagrangian_x's parameter-only values into c[54] (derive/constants.py); c NULL: the count */
int exo2_hgo_do_momentum_lagrangian_x_constants(const void * params, double * c)
{
   if (!c) return 54;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->plant.g;
   c[3] = p->ctrl.g;
   c[4] = p->hgo_uses_tauhat;
   c[5] = p->kp[0];
   c[6] = p->kd[0];
   c[7] = p->alpha[0];
   c[8] = p->tau_load[0];
   c[9] = p->friction_fc[0];
   c[10] = p->tau_max[0];
   c[11] = p->k[0][0];
   c[12] = p->k[0][1];
   c[13] = p->kp[1];
   c[14] = p->kd[1];
   c[15] = p->alpha[1];
   c[16] = p->tau_load[1];
   c[17] = p->friction_fc[1];
   c[18] = p->tau_max[1];
   c[19] = p->k[1][0];
   c[20] = p->k[1][1];
   c[21] = 1.0/p->friction_eps;
   c[22] = p->plant.d[0]*p->plant.m[0] + p->plant.l[0]*p->plant.m[1];
   c[23] = p->plant.d[1]*p->plant.m[1];
   c[24] = p->plant.d_perp[0]*p->plant.m[0];
   c[25] = p->plant.d_perp[1]*p->plant.m[1];
   c[26] = p->plant.l[0]*c[25];
   c[27] = -c[26];
   c[28] = p->plant.l[0]*c[23];
   c[29] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1] + p->plant.d_perp[1]*p->plant.d_perp[1]);
   c[30] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0] + p->plant.d_perp[0]*p->plant.d_perp[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) - c[29];
   c[31] = p->ctrl.d[0]*p->ctrl.m[0] + p->ctrl.l[0]*p->ctrl.m[1];
   c[32] = p->ctrl.d[1]*p->ctrl.m[1];
   c[33] = p->ctrl.d_perp[0]*p->ctrl.m[0];
   c[34] = p->ctrl.d_perp[1]*p->ctrl.m[1];
   c[35] = p->ctrl.l[0]*c[34];
   c[36] = -c[35];
   c[37] = p->ctrl.l[0]*c[32];
   c[38] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1] + p->ctrl.d_perp[1]*p->ctrl.d_perp[1]);
   c[39] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0] + p->ctrl.d_perp[0]*p->ctrl.d_perp[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) - c[38];
   c[40] = c[29];
   c[41] = c[38];
   c[42] = -p->tau_max[0];
   c[43] = -p->friction_b[0];
   c[44] = -p->tau_max[1];
   c[45] = -p->friction_b[1];
   c[46] = -2*p->theta[0];
   c[47] = -(p->theta[0]*p->theta[0]);
   c[48] = -2*p->theta[1];
   c[49] = -(p->theta[1]*p->theta[1]);
   c[50] = p->r[0][0];
   c[51] = p->r[0][1];
   c[52] = p->r[1][0];
   c[53] = p->r[1][1];
   return 54;
}

/* exo2_hgo_do_momentum_paper's parameter-only values into c[41] (derive/constants.py); c NULL: the count */
int exo2_hgo_do_momentum_paper_constants(const void * params, double * c)
{
   if (!c) return 41;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->ctrl.g;
   c[3] = p->hgo_uses_tauhat;
   c[4] = p->kp[0];
   c[5] = p->kd[0];
   c[6] = p->alpha[0];
   c[7] = p->tau_load[0];
   c[8] = p->k[0][0];
   c[9] = p->k[0][1];
   c[10] = p->kp[1];
   c[11] = p->kd[1];
   c[12] = p->alpha[1];
   c[13] = p->tau_load[1];
   c[14] = p->k[1][0];
   c[15] = p->k[1][1];
   const double x0 = p->plant.d[1]*p->plant.m[1];
   c[16] = p->plant.l[0]*x0;
   c[17] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]);
   const double x4 = p->ctrl.d[1]*p->ctrl.m[1];
   c[18] = p->ctrl.l[0]*x4;
   c[19] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1]);
   c[20] = p->plant.g*x0;
   c[21] = p->ctrl.g*x4;
   c[22] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) + c[17];
   c[23] = c[17];
   c[24] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) + c[19];
   c[25] = c[19];
   c[26] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[27] = p->plant.g*p->plant.m[1];
   c[28] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[29] = p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   c[30] = p->ctrl.d[0]*p->ctrl.m[0];
   c[31] = p->ctrl.l[0]*p->ctrl.m[1];
   c[32] = -c[25];
   c[33] = -2*p->theta[0];
   c[34] = -(p->theta[0]*p->theta[0]);
   c[35] = -2*p->theta[1];
   c[36] = -(p->theta[1]*p->theta[1]);
   c[37] = p->r[0][0];
   c[38] = p->r[0][1];
   c[39] = p->r[1][0];
   c[40] = p->r[1][1];
   return 41;
}

/* exo2_hgo_do_momentum_paper_x's parameter-only values into c[49] (derive/constants.py); c NULL: the count */
int exo2_hgo_do_momentum_paper_x_constants(const void * params, double * c)
{
   if (!c) return 49;
   const exo2_params *p = (const exo2_params *)params;
   c[0] = p->plant.l[0];
   c[1] = p->plant.l[1];
   c[2] = p->ctrl.g;
   c[3] = p->hgo_uses_tauhat;
   c[4] = p->kp[0];
   c[5] = p->kd[0];
   c[6] = p->alpha[0];
   c[7] = p->tau_load[0];
   c[8] = p->friction_fc[0];
   c[9] = p->tau_max[0];
   c[10] = p->k[0][0];
   c[11] = p->k[0][1];
   c[12] = p->kp[1];
   c[13] = p->kd[1];
   c[14] = p->alpha[1];
   c[15] = p->tau_load[1];
   c[16] = p->friction_fc[1];
   c[17] = p->tau_max[1];
   c[18] = p->k[1][0];
   c[19] = p->k[1][1];
   const double x0 = p->plant.d[1]*p->plant.m[1];
   c[20] = p->plant.l[0]*x0;
   c[21] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]);
   const double x4 = p->ctrl.d[1]*p->ctrl.m[1];
   c[22] = p->ctrl.l[0]*x4;
   c[23] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1]);
   c[24] = 1.0/p->friction_eps;
   c[25] = p->plant.g*x0;
   c[26] = p->ctrl.g*x4;
   c[27] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) + c[21];
   c[28] = c[21];
   c[29] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) + c[23];
   c[30] = c[23];
   c[31] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[32] = p->plant.g*p->plant.m[1];
   c[33] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[34] = p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   c[35] = p->ctrl.d[0]*p->ctrl.m[0];
   c[36] = p->ctrl.l[0]*p->ctrl.m[1];
   c[37] = -p->tau_max[0];
   c[38] = -p->friction_b[0];
   c[39] = -p->tau_max[1];
   c[40] = -p->friction_b[1];
   c[41] = -2*p->theta[0];
   c[42] = -(p->theta[0]*p->theta[0]);
   c[43] = -2*p->theta[1];
   c[44] = -(p->theta[1]*p->theta[1]);
   c[45] = p->r[0][0];
   c[46] = p->r[0][1];
   c[47] = p->r[1][0];
   c[48] = p->r[1][1];
   return 49;
}

