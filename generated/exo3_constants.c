/* Model exo3 (hip, knee and ankle: the paper's leg with a Winter-scaled foot) of exo3.toml: the closed loops' parameter-only values.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#include <math.h>

#include "exo3_kernels.h"

/* The closed loops' parameter-only values (derive/constants.py) into c[112], one vector for every loop of
 * the model, each loop reading its own rows (derive/templates/constants.c); c NULL: the count. */
int exo3_constants(const void * params, double * c)
{
   /* {row, index}: the record's doubles the loops read as they are (the record holds doubles only) */
   static const unsigned short copies[37][2] = {
      {27, 67}, {28, 58}, {29, 11}, {30, 65}, {31, 66}, {32, 4}, {33, 57}, {34, 3}, {35, 55}, {36, 53},
      {37, 56}, {38, 15}, {39, 8}, {40, 54}, {41, 59}, {42, 60}, {43, 61}, {44, 62}, {45, 63}, {46, 64},
      {51, 72}, {52, 73}, {53, 74}, {57, 78}, {58, 77}, {59, 76}, {91, 31}, {95, 39}, {96, 40}, {97, 38},
      {99, 36}, {100, 37}, {101, 33}, {102, 35}, {103, 32}, {104, 34}, {111, 79}
   };
   if (!c) return 112;
   const double *record = (const double *)params;
   const exo3_params *p = (const exo3_params *)params;
   for (int i = 0; i < 37; ++i)
      c[copies[i][0]] = record[copies[i][1]];
   c[0] = -p->plant.d_perp[2];
   c[1] = p->plant.m[1] + p->plant.m[2];
   c[2] = p->plant.d[0]*p->plant.m[0] + p->plant.l[0]*c[1];
   c[3] = p->plant.d[1]*p->plant.m[1] + p->plant.l[1]*p->plant.m[2];
   c[4] = p->plant.d[2]*p->plant.m[2];
   c[5] = p->plant.l[0]*c[4];
   c[6] = p->plant.l[1]*c[4];
   c[7] = p->plant.d_perp[0]*p->plant.m[0];
   c[8] = p->plant.d_perp[1]*p->plant.m[1];
   c[9] = p->plant.l[0]*c[8];
   c[10] = p->plant.d_perp[2]*p->plant.m[2];
   c[11] = p->plant.l[0]*c[10];
   c[12] = -c[9];
   c[13] = p->plant.l[0]*c[3];
   c[14] = -c[5];
   c[15] = -c[11];
   c[16] = -c[6];
   c[17] = p->plant.l[1]*c[10];
   c[18] = p->plant.I[2] + p->plant.m[2]*(p->plant.d[2]*p->plant.d[2] + p->plant.d_perp[2]*p->plant.d_perp[2]);
   c[19] = -c[18];
   c[20] = -p->plant.l[1]*c[10];
   c[21] = -c[19];
   c[22] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1] + p->plant.d_perp[1]*p->plant.d_perp[1]) + p->plant.m[2]*(p->plant.l[1]*p->plant.l[1]) + c[19];
   c[23] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0] + p->plant.d_perp[0]*p->plant.d_perp[0]) + c[1]*(p->plant.l[0]*p->plant.l[0]);
   c[24] = -c[10];
   c[25] = c[18];
   c[26] = -c[25];
   c[47] = 1.0/p->friction_eps;
   c[48] = -p->friction_b[0];
   c[49] = -p->friction_b[1];
   c[50] = -p->friction_b[2];
   c[54] = -p->tau_max[2];
   c[55] = -p->tau_max[1];
   c[56] = -p->tau_max[0];
   c[60] = -p->kd[0];
   c[61] = -p->kp[0];
   c[62] = -p->kd[1];
   c[63] = -p->kp[1];
   c[64] = -p->kd[2];
   c[65] = -p->kp[2];
   c[66] = p->ctrl.m[1] + p->ctrl.m[2];
   c[67] = p->ctrl.d[0]*p->ctrl.m[0] + p->ctrl.l[0]*c[66];
   c[68] = p->ctrl.d[1]*p->ctrl.m[1] + p->ctrl.l[1]*p->ctrl.m[2];
   c[69] = p->ctrl.d[2]*p->ctrl.m[2];
   c[70] = p->ctrl.l[0]*c[69];
   c[71] = p->ctrl.l[1]*c[69];
   c[72] = p->ctrl.d_perp[0]*p->ctrl.m[0];
   c[73] = p->ctrl.d_perp[1]*p->ctrl.m[1];
   c[74] = p->ctrl.l[0]*c[73];
   c[75] = p->ctrl.d_perp[2]*p->ctrl.m[2];
   c[76] = p->ctrl.l[0]*c[75];
   c[77] = -c[74];
   c[78] = p->ctrl.l[0]*c[68];
   c[79] = -c[70];
   c[80] = -c[76];
   c[81] = -c[71];
   c[82] = p->ctrl.l[1]*c[75];
   c[83] = p->ctrl.I[2] + p->ctrl.m[2]*(p->ctrl.d[2]*p->ctrl.d[2] + p->ctrl.d_perp[2]*p->ctrl.d_perp[2]);
   c[84] = -c[83];
   c[85] = -p->ctrl.l[1]*c[75];
   c[86] = -c[84];
   c[87] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1] + p->ctrl.d_perp[1]*p->ctrl.d_perp[1]) + p->ctrl.m[2]*(p->ctrl.l[1]*p->ctrl.l[1]) + c[84];
   c[88] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0] + p->ctrl.d_perp[0]*p->ctrl.d_perp[0]) + c[66]*(p->ctrl.l[0]*p->ctrl.l[0]);
   c[89] = -c[75];
   c[90] = c[83];
   c[92] = -p->alpha[0];
   c[93] = -p->alpha[1];
   c[94] = -p->alpha[2];
   c[98] = -c[90];
   c[105] = -2*p->theta[0];
   c[106] = -(p->theta[0]*p->theta[0]);
   c[107] = -2*p->theta[1];
   c[108] = -(p->theta[1]*p->theta[1]);
   c[109] = -2*p->theta[2];
   c[110] = -(p->theta[2]*p->theta[2]);
   (void)p;
   return 112;
}
