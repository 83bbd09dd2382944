/* Model exo3 (hip, knee and ankle: the paper's leg with a Winter-scaled foot) of exo3.toml: the closed loops' parameter-only values.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#include <math.h>

#include "exo3_kernels.h"

/* The closed loops' parameter-only values (derive/constants.py) into c[113], one vector for every loop of
 * the model, each loop reading its own rows (derive/templates/constants.c); c NULL: the count. */
int exo3_constants(const void * params, double * c)
{
   /* {row, index}: the record's doubles the loops read as they are (the record holds doubles only) */
   static const unsigned short copies[37][2] = {
      {32, 67}, {33, 58}, {34, 65}, {35, 66}, {36, 4}, {37, 54}, {38, 72}, {39, 11}, {40, 57}, {41, 3},
      {42, 55}, {43, 53}, {44, 56}, {45, 73}, {46, 15}, {47, 8}, {48, 74}, {49, 59}, {50, 60}, {51, 61},
      {52, 62}, {53, 63}, {54, 64}, {58, 78}, {59, 77}, {60, 76}, {92, 31}, {97, 36}, {98, 37}, {99, 39},
      {100, 38}, {101, 35}, {102, 32}, {103, 33}, {104, 40}, {105, 34}, {112, 79}
   };
   if (!c) return 113;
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
   c[27] = 1.0/p->friction_eps;
   c[28] = -p->friction_b[2];
   c[29] = -p->plant.l[1];
   c[30] = -p->friction_b[1];
   c[31] = -p->friction_b[0];
   c[55] = -p->tau_max[2];
   c[56] = -p->tau_max[1];
   c[57] = -p->tau_max[0];
   c[61] = -p->kd[0];
   c[62] = -p->kp[0];
   c[63] = -p->kd[1];
   c[64] = -p->kp[1];
   c[65] = -p->kd[2];
   c[66] = -p->kp[2];
   c[67] = p->ctrl.m[1] + p->ctrl.m[2];
   c[68] = p->ctrl.d[0]*p->ctrl.m[0] + p->ctrl.l[0]*c[67];
   c[69] = p->ctrl.d[1]*p->ctrl.m[1] + p->ctrl.l[1]*p->ctrl.m[2];
   c[70] = p->ctrl.d[2]*p->ctrl.m[2];
   c[71] = p->ctrl.l[0]*c[70];
   c[72] = p->ctrl.l[1]*c[70];
   c[73] = p->ctrl.d_perp[0]*p->ctrl.m[0];
   c[74] = p->ctrl.d_perp[1]*p->ctrl.m[1];
   c[75] = p->ctrl.l[0]*c[74];
   c[76] = p->ctrl.d_perp[2]*p->ctrl.m[2];
   c[77] = p->ctrl.l[0]*c[76];
   c[78] = -c[75];
   c[79] = p->ctrl.l[0]*c[69];
   c[80] = -c[71];
   c[81] = -c[77];
   c[82] = -c[72];
   c[83] = p->ctrl.l[1]*c[76];
   c[84] = p->ctrl.I[2] + p->ctrl.m[2]*(p->ctrl.d[2]*p->ctrl.d[2] + p->ctrl.d_perp[2]*p->ctrl.d_perp[2]);
   c[85] = -c[84];
   c[86] = -p->ctrl.l[1]*c[76];
   c[87] = -c[85];
   c[88] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1] + p->ctrl.d_perp[1]*p->ctrl.d_perp[1]) + p->ctrl.m[2]*(p->ctrl.l[1]*p->ctrl.l[1]) + c[85];
   c[89] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0] + p->ctrl.d_perp[0]*p->ctrl.d_perp[0]) + c[67]*(p->ctrl.l[0]*p->ctrl.l[0]);
   c[90] = -c[76];
   c[91] = c[84];
   c[93] = -c[91];
   c[94] = -p->alpha[0];
   c[95] = -p->alpha[1];
   c[96] = -p->alpha[2];
   c[106] = -2*p->theta[0];
   c[107] = -(p->theta[0]*p->theta[0]);
   c[108] = -2*p->theta[1];
   c[109] = -(p->theta[1]*p->theta[1]);
   c[110] = -2*p->theta[2];
   c[111] = -(p->theta[2]*p->theta[2]);
   (void)p;
   return 113;
}
