"""CasADi: the closed loop of bench/peers/equations.py traced in SX, its C from CasADi's code generator
(with CasADi's common-subexpression elimination), driven by the C RK4 loop bench/peers/rk4_loop.h."""
from . import Skipped, compile_exe, equations

LABEL = "CasADi codegen C, C RK4 loop"
SHIM = """/* CasADi's generated peer_rhs in the common RK4 loop (bench/peers/casadi_peer.py writes this file). */
#define _POSIX_C_SOURCE 199309L
#include "peer_rhs.c"

#define PEER_N {n}
#define PEER_NP {np_}
typedef struct {{
    double p[PEER_NP];
}} peer_params;

static void peer_init(peer_params *P, const double *v)
{{
    for (int i = 0; i < PEER_NP; ++i) P->p[i] = v[i];
}}

static void peer_rhs(const peer_params *P, double t, const double *x, double on, double *dx)
{{
    const casadi_real *arg[{sz_arg}] = {{&t, x, P->p, &on}};
    casadi_real *res[{sz_res}] = {{dx}};
    casadi_int iw[{sz_iw}];
    casadi_real w[{sz_w}];
    peer_rhs_casadi(arg, res, iw, w, 0);
}}

#include "peers/rk4_loop.h"
"""


def function():
    """The closed loop as a CasADi Function (t, x, p, on) -> dx, common subexpressions shared."""
    import casadi as ca
    t, on = ca.SX.sym("t"), ca.SX.sym("on")
    x, p = ca.SX.sym("x", equations.N_STATE), ca.SX.sym("p", len(equations.PARAMS))
    dx = equations.specialise(ca.sin, ca.cos)(t, x, p, on)
    return ca.Function("peer_rhs_casadi", [t, x, p, on], [ca.cse(ca.vertcat(*dx))])


def build(workdir):
    try:
        import casadi as ca
    except ImportError:
        raise Skipped("casadi is not installed (pip install -e '.[bench]')") from None
    f = function()
    gen = ca.CodeGenerator("peer_rhs.c", {"with_header": False})
    gen.add(f)
    gen.generate(f"{workdir}/")
    sizes = {"sz_arg": max(f.sz_arg(), 4), "sz_res": max(f.sz_res(), 1), "sz_iw": max(f.sz_iw(), 1),
             "sz_w": max(f.sz_w(), 1)}
    shim = workdir / "casadi_peer.c"
    shim.write_text(SHIM.format(n=equations.N_STATE, np_=len(equations.PARAMS), **sizes))
    return compile_exe([shim], workdir / "casadi_peer", include=[workdir])
