"""Build the compiled core: the generated C (generated/) and its Cython wrappers (src/exogen).

exogen._core: the scalar kernels, RK4 loop, Stepper and batch (portable flags).
exogen._chain: every model's own namespace (models/*.toml), n joints, one RK4 loop.
exogen._lanes: the structure-of-arrays kernels for batches, vectorised for the
build machine (EXOGEN_MARCH, default "native"; set it empty for a portable
build) with glibc's vector sin/cos (libmvec) on x86-64 Linux.
"""
import os
import platform
import sys
from pathlib import Path

import numpy
from Cython.Build import cythonize
from setuptools import Extension, setup

LIBMVEC = sys.platform.startswith("linux") and platform.machine() in ("x86_64", "AMD64")
MARCH = os.environ.get("EXOGEN_MARCH", "native")

core = Extension(
    "exogen._core",
    sources=["src/exogen/_core.pyx", "generated/exo_model.c", "generated/exo_closed_loop.c",
             "generated/exo_controller.c", "generated/exo_controller_f32.c"],
    include_dirs=["generated", numpy.get_include()],
    define_macros=[("NPY_NO_DEPRECATED_API", "NPY_1_7_API_VERSION")],
    extra_compile_args=["-O3", "-fno-math-errno"],
    libraries=["m"],
)

# every model's own namespace (models/*.toml -> generated/NAME_closed_loop.c); exo_ is the full 2-DoF build
chain = Extension(
    "exogen._chain",
    sources=["src/exogen/_chain.pyx"] + sorted(str(p) for p in Path("generated").glob("*_closed_loop.c")
                                                if p.name != "exo_closed_loop.c"),
    include_dirs=["generated", numpy.get_include()],
    define_macros=[("NPY_NO_DEPRECATED_API", "NPY_1_7_API_VERSION")],
    extra_compile_args=["-O3", "-fno-math-errno"],
    libraries=["m"],
)

lanes = Extension(
    "exogen._lanes",
    sources=["src/exogen/_lanes.pyx", "generated/exo_lanes.c"],
    include_dirs=["generated", numpy.get_include()],
    define_macros=[("NPY_NO_DEPRECATED_API", "NPY_1_7_API_VERSION"), ("EXO_OMP_SIMD", "1")]
    + ([("EXO_LIBMVEC", "1")] if LIBMVEC else []),
    # no -ffast-math: the arithmetic is the scalar kernels' (no FMA contraction either); only sin/cos differ
    extra_compile_args=["-O3", "-fno-math-errno", "-fopenmp-simd", "-ffp-contract=off",
                        "-fno-builtin-sin", "-fno-builtin-cos", "-fno-builtin-tanh"] + ([f"-march={MARCH}"] if MARCH else []),
    libraries=(["mvec"] if LIBMVEC else []) + ["m"],
)

setup(
    package_dir={"exogen": "src/exogen", "exogen.scenarios": "scenarios"},
    packages=["exogen", "exogen.sweep", "exogen.scenarios"],
    package_data={"exogen.scenarios": ["*.toml", "sweeps/*.toml"]},
    ext_modules=cythonize([core, chain, lanes], include_path=["generated"], language_level=3),
)
