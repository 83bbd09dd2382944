"""Build exogen's compiled runtime from the generated C (generated/) and its Cython wrappers (src/exogen).

exogen._native: every model's kernels and embedded controllers, the one RK4
step and run loop, the Stepper and the scalar batch (portable flags; on x86-64
Linux the closed loops and the loop for x86-64-v3 and the baseline: hot()).
exogen._lanes_TARGET: every model's structure-of-arrays kernels for SIMD
batches (src/exogen/_lanes.pyx), once per target of exogen.lanes.TARGETS on
x86 (base, avx2, avx512: -m flags of each target's features), the base only
elsewhere, with glibc's vector sin/cos (libmvec) on x86-64 Linux.
EXOGEN_MARCH=ARCH (e.g. native) builds one module for -march=ARCH instead.
exogen._cpu: the CPU probe and the list of targets built (portable flags);
exogen.lanes picks a target at import.
"""
import os
import platform
import runpy
import shutil
import sys
from pathlib import Path

import numpy
from Cython.Build import cythonize
from setuptools import Extension, setup

X86 = platform.machine().lower() in ("x86_64", "amd64", "i386", "i686")
LIBMVEC = IFUNC = sys.platform.startswith("linux") and platform.machine() in ("x86_64", "AMD64")
MARCH = os.environ.get("EXOGEN_MARCH", "")
LANES = runpy.run_path("src/exogen/lanes.py")      # TARGETS and MARCH only: it imports no exogen module
GENERATED = Path("generated")
MACROS = [("NPY_NO_DEPRECATED_API", "NPY_1_7_API_VERSION")]
INCLUDE = ["generated", "src/exogen", numpy.get_include()]


def generated(pattern):
    return sorted(str(p) for p in GENERATED.glob(pattern))


#: what the extensions include: build_ext rebuilds one when any of these is newer (it compares files only)
HEADERS = generated("*.h") + generated("*.pxi") + sorted(str(p) for p in Path("src/exogen/native").iterdir())


def targets():
    """{target: its -m flags}: EXOGEN_MARCH's one, or every exogen.lanes target on x86, or the base."""
    if MARCH:
        return {LANES["MARCH"]: [f"-march={MARCH}"]}
    if not X86:
        return {"base": []}
    return {name: [f"-m{f}" for f in features] for name, features in LANES["TARGETS"].items()}


def lanes_source(target):
    """build/lanes/_lanes_TARGET.pyx: a copy of src/exogen/_lanes.pyx, so each target is its own module
    (rewritten only when it differs, so that an unchanged source is not compiled again)."""
    src, dst = Path("src/exogen/_lanes.pyx"), Path("build", "lanes", f"_lanes_{target}.pyx")
    dst.parent.mkdir(parents=True, exist_ok=True)
    if not dst.exists() or dst.read_bytes() != src.read_bytes():
        shutil.copyfile(src, dst)
    return str(dst)


def lanes(target, flags):
    """The lane module of one target, EXO_LANES = exogen.lanes.WIDTH[target] runs per group. No -ffast-math:
    the kernels' operations in their order. -fno-trapping-math lets the vectoriser blend the metrics'
    branches (no FP exception is read); -fschedule-insns (with -funroll-loops) interleaves a group's vectors
    in the kernels. The targets with FMA (all but base) contract a * b + c into one rounding: results stay
    within rounding of the scalar loop's, the lanes' contract (docs/design.md, the SIMD lanes)."""
    contract = "off" if target == "base" else "fast"
    return Extension(
        f"exogen._lanes_{target}",
        sources=[lanes_source(target)] + generated("*_lanes.c") + generated("*_constants.c"),
        include_dirs=INCLUDE, depends=HEADERS,
        define_macros=MACROS + [("EXO_OMP_SIMD", "1"), ("EXO_LANES", str(LANES["WIDTH"][target]))]
        + ([("EXO_LIBMVEC", "1")] if LIBMVEC else []),
        extra_compile_args=["-O3", "-fno-math-errno", "-fno-trapping-math", "-fopenmp-simd",
                            f"-ffp-contract={contract}", "-funroll-loops", "-fschedule-insns", "-fsched-pressure",
                            "-fno-builtin-sin", "-fno-builtin-cos", "-fno-builtin-tanh"] + flags,
        libraries=(["mvec"] if LIBMVEC else []) + ["m"],
    )


def hot():
    """(macros, flags) of the scalar core's closed loops and loop entry points (EXO_HOT): with EXOGEN_MARCH,
    -march=MARCH; on x86-64 Linux (ifuncs), GCC's target_clones, a copy for x86-64-v3 (AVX2, FMA contraction)
    and the baseline, the CPU's picked at load; elsewhere the portable build only. No x86-64-v4 copy: on
    the AVX-512 Xeon measured it ran hgo-do's steps at 458 ns against the v3 copy's 279 (docs/install.md)."""
    if MARCH:
        return [], [f"-march={MARCH}"]
    if IFUNC:
        return [("EXO_HOT", '__attribute__((target_clones("arch=x86-64-v3","default"), flatten))'),
                ("EXO_CLONES", "1")], []
    return [], []


HOT_MACROS, HOT_FLAGS = hot()
native = Extension(
    "exogen._native",
    sources=["src/exogen/_native.pyx"] + generated("*_kernels.c") + generated("*_constants.c")
    + generated("*_controller*.c"),
    include_dirs=INCLUDE, depends=HEADERS, define_macros=MACROS + HOT_MACROS,
    # no loop distribution: the loops' short copies stay loops, not calls of memcpy. No vectorisation: a step's
    # values (a kernel's dx, the carried trig) are stored one by one, and a vector load of them that follows
    # (a stage's x + a k, a copy) waits until those stores retire (store-to-load forwarding fails)
    extra_compile_args=["-O3", "-fno-math-errno", "-fno-tree-loop-distribute-patterns", "-fno-tree-vectorize"]
    + HOT_FLAGS,
    libraries=["m"],
)

def built_header():
    """build/lanes/exo_built.h: EXO_BUILT, the targets of this build, for exogen._cpu (a file, not a macro,
    so that changing EXOGEN_MARCH rebuilds _cpu: build_ext compares files only)."""
    path = Path("build", "lanes", "exo_built.h")
    text = f'#define EXO_BUILT "{" ".join(targets())}"\n'
    path.parent.mkdir(parents=True, exist_ok=True)
    if not path.exists() or path.read_text() != text:
        path.write_text(text)
    return str(path)


cpu = Extension("exogen._cpu", sources=["src/exogen/_cpu.pyx"], include_dirs=["build/lanes"],
                depends=[built_header()])

setup(
    package_dir={"exogen": "src/exogen", "exogen.scenarios": "scenarios", "exogen.generated": "generated",
                 "exogen.model_files": "models"},
    packages=["exogen", "exogen.sweep", "exogen.fmu", "exogen.scenarios", "exogen.generated", "exogen.model_files"],
    # the model files, the scenarios, the embedded controllers' sources and what the FMUs compile travel
    # with the wheel (exogen.controller_sources, exogen.fmu); the Cython intermediate C does not
    package_data={"exogen.scenarios": ["*.toml", "*.csv", "sweeps/*.toml"], "exogen.model_files": ["*.toml"],
                  "exogen.generated": ["*.c", "*.h"], "exogen.fmu": ["*.c"], "exogen": ["native/*.h"]},
    include_package_data=False,
    ext_modules=cythonize([native, cpu] + [lanes(t, f) for t, f in targets().items()],
                          include_path=["generated", "src/exogen"], language_level=3),
)
