"""Build exogen's compiled runtime from the generated C (generated/) and its Cython wrappers (src/exogen).

exogen._native: every model's kernels and embedded controllers, the one RK4
step and run loop, the Stepper and the scalar batch (portable flags).
exogen._lanes: every model's structure-of-arrays kernels for SIMD batches,
vectorised for the build machine (EXOGEN_MARCH, default "native"; set it
empty for a portable build) with glibc's vector sin/cos (libmvec) on x86-64
Linux.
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
GENERATED = Path("generated")
MACROS = [("NPY_NO_DEPRECATED_API", "NPY_1_7_API_VERSION")]
INCLUDE = ["generated", "src/exogen", numpy.get_include()]


def generated(pattern):
    return sorted(str(p) for p in GENERATED.glob(pattern))


native = Extension(
    "exogen._native",
    sources=["src/exogen/_native.pyx"] + generated("*_kernels.c") + generated("*_controller*.c"),
    include_dirs=INCLUDE, define_macros=MACROS,
    extra_compile_args=["-O3", "-fno-math-errno"],
    libraries=["m"],
)

lanes = Extension(
    "exogen._lanes",
    sources=["src/exogen/_lanes.pyx"] + generated("*_lanes.c"),
    include_dirs=INCLUDE,
    define_macros=MACROS + [("EXO_OMP_SIMD", "1")] + ([("EXO_LIBMVEC", "1")] if LIBMVEC else []),
    # no -ffast-math: the arithmetic is the scalar kernels' (no FMA contraction either); only sin/cos differ
    extra_compile_args=["-O3", "-fno-math-errno", "-fopenmp-simd", "-ffp-contract=off",
                        "-fno-builtin-sin", "-fno-builtin-cos", "-fno-builtin-tanh"] + ([f"-march={MARCH}"] if MARCH else []),
    libraries=(["mvec"] if LIBMVEC else []) + ["m"],
)

setup(
    package_dir={"exogen": "src/exogen", "exogen.scenarios": "scenarios", "exogen.generated": "generated",
                 "exogen.model_files": "models"},
    packages=["exogen", "exogen.sweep", "exogen.fmu", "exogen.scenarios", "exogen.generated", "exogen.model_files"],
    # the model files, the scenarios, the embedded controllers' sources and what the FMUs compile travel
    # with the wheel (exogen.controller_sources, exogen.fmu); the Cython intermediate C does not
    package_data={"exogen.scenarios": ["*.toml", "*.csv", "sweeps/*.toml"], "exogen.model_files": ["*.toml"],
                  "exogen.generated": ["*.c", "*.h"], "exogen.fmu": ["*.c"], "exogen": ["native/*.h"]},
    include_package_data=False,
    ext_modules=cythonize([native, lanes], include_path=["generated", "src/exogen"], language_level=3),
)
