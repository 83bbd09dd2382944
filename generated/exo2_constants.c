/* Model exo2 (hip and knee, the paper's leg (Table 1)) of exo2.toml: the closed loops' parameter-only values.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#include <math.h>

#include "exo2_kernels.h"

/* The closed loops' parameter-only values (derive/constants.py) into c[78], one vector for every loop of
 * the model, each loop reading its own rows (derive/templates/constants.c); c NULL: the count. */
int exo2_constants(const void * params, double * c)
{
   /* {row, index}: the record's doubles the loops read as they are (the record holds doubles only) */
   static const unsigned short copies[25][2] = {
      {14, 49}, {15, 44}, {16, 45}, {17, 3}, {18, 2}, {19, 38}, {20, 39}, {21, 36}, {22, 50}, {23, 10},
      {24, 37}, {25, 40}, {26, 41}, {27, 42}, {28, 43}, {38, 53}, {39, 52}, {54, 21}, {65, 25}, {66, 27},
      {67, 23}, {68, 26}, {69, 24}, {70, 22}, {76, 54}
   };
   if (!c) return 78;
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
   c[10] = 1.0/p->friction_eps;
   c[11] = -p->friction_b[0];
   c[12] = -p->plant.l[1];
   c[13] = -p->friction_b[1];
   c[29] = p->plant.I[1] + p->plant.m[1]*(p->plant.d[1]*p->plant.d[1]);
   c[30] = p->plant.g*c[1];
   c[31] = p->plant.I[0] + p->plant.m[0]*(p->plant.d[0]*p->plant.d[0]) + p->plant.m[1]*(p->plant.l[0]*p->plant.l[0]) + c[29];
   c[32] = c[29];
   c[33] = p->plant.d[1]*p->plant.l[0]*p->plant.m[1];
   c[34] = p->plant.g*p->plant.m[1];
   c[35] = p->plant.d[0]*p->plant.g*p->plant.m[0];
   c[36] = -p->tau_max[0];
   c[37] = -p->tau_max[1];
   c[40] = -p->kd[0];
   c[41] = -p->kp[0];
   c[42] = -p->kd[1];
   c[43] = -p->kp[1];
   c[44] = p->ctrl.d[0]*p->ctrl.m[0] + p->ctrl.l[0]*p->ctrl.m[1];
   c[45] = p->ctrl.d[1]*p->ctrl.m[1];
   c[46] = p->ctrl.d_perp[0]*p->ctrl.m[0];
   c[47] = p->ctrl.d_perp[1]*p->ctrl.m[1];
   c[48] = p->ctrl.l[0]*c[47];
   c[49] = -c[48];
   c[50] = p->ctrl.l[0]*c[45];
   c[51] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1] + p->ctrl.d_perp[1]*p->ctrl.d_perp[1]);
   c[52] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0] + p->ctrl.d_perp[0]*p->ctrl.d_perp[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) - c[51];
   c[53] = c[51];
   c[55] = p->ctrl.I[1] + p->ctrl.m[1]*(p->ctrl.d[1]*p->ctrl.d[1]);
   c[56] = p->ctrl.g*c[45];
   c[57] = p->ctrl.I[0] + p->ctrl.m[0]*(p->ctrl.d[0]*p->ctrl.d[0]) + p->ctrl.m[1]*(p->ctrl.l[0]*p->ctrl.l[0]) + c[55];
   c[58] = c[55];
   c[59] = p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   c[60] = p->ctrl.d[0]*p->ctrl.m[0];
   c[61] = p->ctrl.l[0]*p->ctrl.m[1];
   c[62] = -c[53];
   c[63] = -p->alpha[0];
   c[64] = -p->alpha[1];
   c[71] = -c[58];
   c[72] = -2*p->theta[0];
   c[73] = -(p->theta[0]*p->theta[0]);
   c[74] = -2*p->theta[1];
   c[75] = -(p->theta[1]*p->theta[1]);
   c[77] = -p->ctrl.d[1]*p->ctrl.l[0]*p->ctrl.m[1];
   (void)p;
   return 78;
}
