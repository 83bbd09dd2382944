/* Model exo2 (hip and knee, the paper's leg (Table 1)) of exo2.toml: the closed loops' parameter-only values.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#include <math.h>

#include "exo2_kernels.h"

/* The closed loops' parameter-only values (derive/constants.py) into c[76], one vector for every loop of
 * the model, each loop reading its own rows (derive/templates/constants.c); c NULL: the count. */
int exo2_constants(const void * params, double * c)
{
   /* {row, index}: the record's doubles the loops read as they are (the record holds doubles only) */
   static const unsigned short copies[25][2] = {
      {10, 44}, {11, 45}, {12, 3}, {13, 2}, {14, 38}, {15, 39}, {16, 36}, {17, 10}, {18, 37}, {19, 40},
      {20, 41}, {21, 42}, {22, 43}, {26, 49}, {27, 50}, {37, 53}, {38, 52}, {53, 21}, {63, 26}, {64, 27},
      {66, 25}, {67, 23}, {68, 24}, {69, 22}, {75, 54}
   };
   if (!c) return 76;
   const double *record = (const double *)params;
   const exo2_params *p = (const exo2_params *)params;
   for (int i = 0; i < 25; ++i)
      c[copies[i][0]] = record[copies[i][1]];
   c[0] = p->plant.d[0]*p->plant.m[0] + p->plant.l[0]*p->plant.m[1];
   c[1] = p->plant.d[1]*p->plant.m[1];
   c[2] = p->plant.d_perp[0]*p->plant.m[0];
   c[3] = p->plant.d_perp[1]*p->plant.m[1];
   c[4] = p->plant.l[0]*c[3];
   c[5] = -c[4];
   c[6] = p->plant.l[0]*c[1];
   c[7] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1] + p->plant.d_perp[1]*p->plant.d_perp[1]);
   c[8] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0] + p->plant.d_perp[0]*p->plant.d_perp[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) - c[7];
   c[9] = c[7];
   c[23] = 1.0/p->friction_eps;
   c[24] = -p->friction_b[0];
   c[25] = -p->friction_b[1];
   c[28] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]);
   c[29] = p->plant.g*c[1];
   c[30] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) + c[28];
   c[31] = c[28];
   c[32] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[33] = p->plant.g*p->plant.m[1];
   c[34] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[35] = -p->tau_max[1];
   c[36] = -p->tau_max[0];
   c[39] = -p->kd[0];
   c[40] = -p->kp[0];
   c[41] = -p->kd[1];
   c[42] = -p->kp[1];
   c[43] = p->ctrl.d[0]*p->ctrl.m[0] + p->ctrl.l[0]*p->ctrl.m[1];
   c[44] = p->ctrl.d[1]*p->ctrl.m[1];
   c[45] = p->ctrl.d_perp[0]*p->ctrl.m[0];
   c[46] = p->ctrl.d_perp[1]*p->ctrl.m[1];
   c[47] = p->ctrl.l[0]*c[46];
   c[48] = -c[47];
   c[49] = p->ctrl.l[0]*c[44];
   c[50] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1] + p->ctrl.d_perp[1]*p->ctrl.d_perp[1]);
   c[51] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0] + p->ctrl.d_perp[0]*p->ctrl.d_perp[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) - c[50];
   c[52] = c[50];
   c[54] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1]);
   c[55] = p->ctrl.g*c[44];
   c[56] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) + c[54];
   c[57] = c[54];
   c[58] = p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   c[59] = p->ctrl.d[0]*p->ctrl.m[0];
   c[60] = p->ctrl.l[0]*p->ctrl.m[1];
   c[61] = -p->alpha[0];
   c[62] = -p->alpha[1];
   c[65] = -c[52];
   c[70] = -c[57];
   c[71] = -2*p->theta[0];
   c[72] = -(p->theta[0]*p->theta[0]);
   c[73] = -2*p->theta[1];
   c[74] = -(p->theta[1]*p->theta[1]);
   (void)p;
   return 76;
}
