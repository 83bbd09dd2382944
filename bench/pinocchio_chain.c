/* The glue between bench/pinocchio_aba.cc and one n-chain's generated qddot kernel (bench/pinocchio_aba.py).
 * Compiled per n with -DCHAIN_N=n -DCHAIN_HEADER="chainN_params.h" -DCHAIN_PARAMS=chainN_params: the
 * parameter struct filled with the links. The kernel is the generated one as is, compiled with
 * -DchainN_lagrangian_qddot=chain_qddot so that the harness calls it by one name. */
#include <stddef.h>
#include <string.h>

#include CHAIN_HEADER

int chain_n(void) { return CHAIN_N; }

size_t chain_params_size(void) { return sizeof(CHAIN_PARAMS); }

void chain_fill(void *P, const double *m, const double *l, const double *d, const double *I, double g)
{
    CHAIN_PARAMS *p = (CHAIN_PARAMS *)P;
    memset(p, 0, sizeof *p);
    for (int i = 0; i < CHAIN_N; ++i) {
        p->plant.m[i] = m[i]; p->plant.l[i] = l[i]; p->plant.d[i] = d[i]; p->plant.I[i] = I[i];
    }
    p->plant.g = g;
}
