"""SymForce: the closed loop of bench/peers/equations.py traced with SymForce's symbols, its C++ from
SymForce's code generator, driven by the RK4 loop bench/peers/rk4_loop.h compiled as C++ (with Eigen)."""
from pathlib import Path

from . import Skipped, compile_exe, equations

LABEL = "SymForce codegen C++, C++ RK4 loop"
EIGEN = Path("/usr/include/eigen3")
SHIM = """// SymForce's generated PeerRhs in the common RK4 loop (bench/peers/symforce_peer.py writes this file).
#include "{header}"

#define PEER_N {n}
#define PEER_NP {np_}
typedef struct {{
    Eigen::Matrix<double, PEER_NP, 1> p;
}} peer_params;

static void peer_init(peer_params *P, const double *v)
{{
    for (int i = 0; i < PEER_NP; ++i) P->p[i] = v[i];
}}

static void peer_rhs(const peer_params *P, double t, const double *x, double on, double *dx)
{{
    Eigen::Map<Eigen::Matrix<double, PEER_N, 1>> out(dx);
    out = sym::PeerRhs<double>(t, Eigen::Map<const Eigen::Matrix<double, PEER_N, 1>>(x), P->p, on);
}}

#include "peers/rk4_loop.h"
"""


def build(workdir):
    try:
        import symforce
        symforce.set_symbolic_api("symengine")
        import symforce.symbolic as sf
        from symforce import codegen
        from symforce.codegen import codegen_config
    except ImportError:
        raise Skipped("symforce is not installed (pip install -e '.[bench]')") from None
    if not (EIGEN / "Eigen" / "Core").exists():
        raise Skipped(f"Eigen's headers are not in {EIGEN} (apt-get install libeigen3-dev)")
    rhs = equations.specialise(sf.sin, sf.cos)

    def peer_rhs(t, x, p, on):
        return sf.Matrix(list(rhs(t, x, p, on)))

    config = codegen.CppConfig(zero_epsilon_behavior=codegen_config.ZeroEpsilonBehavior.ALLOW)
    gen = codegen.Codegen.function(peer_rhs, config=config, input_types=[
        sf.Symbol, sf.Matrix(equations.N_STATE, 1), sf.Matrix(len(equations.PARAMS), 1), sf.Symbol])
    paths = gen.generate_function(output_dir=workdir / "symforce", skip_directory_nesting=True)
    header = next(Path(paths.function_dir).glob("*.h"))
    shim = workdir / "symforce_peer.cc"
    shim.write_text(SHIM.format(header=header, n=equations.N_STATE, np_=len(equations.PARAMS)))
    return compile_exe([shim], workdir / "symforce_peer", cxx=True, include=[EIGEN])
