"""Build exogen's compiled runtime (src/exogen) and the shipped models' libraries (generated/).

exogen._native: the one RK4 step and run loop over any model's kernel table,
the Stepper, the scalar batch and the embedded controller's class (on x86-64
Linux the loop for x86-64-v3 and the baseline: hot()). exogen._lanes_TARGET:
the SIMD lane loop (src/exogen/_lanes.pyx), once per target of
exogen.models.lanes.TARGETS on x86 (base, avx2, avx512: -m flags of each target's
features), the base only elsewhere, with glibc's vector sin/cos (libmvec) on
x86-64 Linux. EXOGEN_MARCH=ARCH (e.g. native) builds one module for
-march=ARCH instead. exogen._cpu: the CPU probe and the list of targets built.
The shipped models (every generated/NAME_table.c) are compiled by
src/exogen/models/build.py, the same functions that compile a model loaded by path
into the user's cache, into exogen/_built/ (build_models): one path for every
model.
"""
import os
import runpy
import shutil
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy
from Cython.Build import cythonize
from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

BUILD = runpy.run_path("src/exogen/models/build.py")      # the model compiler: it imports no exogen module at the top
GENERATED = Path("generated")
MACROS = [("NPY_NO_DEPRECATED_API", "NPY_1_7_API_VERSION")]
INCLUDE = ["generated", "src/exogen", numpy.get_include()]


def generated(pattern):
    return sorted(str(p) for p in GENERATED.glob(pattern))


#: what the extensions include: build_ext rebuilds one when any of these is newer (it compares files only)
HEADERS = generated("*.h") + generated("*.pxi") + sorted(str(p) for p in Path("src/exogen/native").iterdir())


def targets():
    """{target: its -m flags} of the lane modules: exogen.models.build's (EXOGEN_MARCH's one, or every target on x86)."""
    return BUILD["lane_targets"]()


def lanes_source(target):
    """build/lanes/_lanes_TARGET.pyx: a copy of src/exogen/_lanes.pyx, so each target is its own module
    (rewritten only when it differs, so that an unchanged source is not compiled again)."""
    src, dst = Path("src/exogen/_lanes.pyx"), Path("build", "lanes", f"_lanes_{target}.pyx")
    dst.parent.mkdir(parents=True, exist_ok=True)
    if not dst.exists() or dst.read_bytes() != src.read_bytes():
        shutil.copyfile(src, dst)
    return str(dst)


def lanes(target):
    """The lane module of one target, EXO_LANES = exogen.models.lanes.WIDTH[target] runs per group, with the flags
    exogen.models.build gives the lane kernels of every model (build.lane_flags)."""
    return Extension(
        f"exogen._lanes_{target}", sources=[lanes_source(target)], include_dirs=INCLUDE, depends=HEADERS,
        define_macros=MACROS, extra_compile_args=BUILD["lane_flags"](target),
        libraries=(["mvec"] if BUILD["LINUX_X86_64"] else []) + ["m"],
    )


native = Extension(
    "exogen._native", sources=["src/exogen/_native.pyx"], include_dirs=INCLUDE, depends=HEADERS,
    define_macros=MACROS,
    # the flags of every model's scalar library (exogen.models.build.scalar_flags): the loop and the closed loops run
    # the same copy (x86-64-v3 or the baseline, GCC's target_clones on x86-64 Linux), without the vectoriser
    extra_compile_args=BUILD["scalar_flags"](), libraries=["m"],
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


class build_models(build_ext):
    """build_ext, then every shipped model's libraries (exogen.models.build) into exogen/_built/ beside the modules:
    src/exogen/_built for an in-place (editable) build. A library is compiled again when any file it is built
    from is newer."""

    def run(self):
        super().run()
        out = Path("src/exogen/_built" if self.inplace else Path(self.build_lib, "exogen", "_built"))
        out.mkdir(parents=True, exist_ok=True)
        deps = HEADERS + generated("*.c")
        jobs = [(name, t) for name in sorted(p.name[:-len("_table.c")] for p in GENERATED.glob("*_table.c")
                                             if not p.name.endswith("_lanes_table.c"))
                for t in [None, *targets()]]
        stale = [(name, t) for name, t in jobs if _newer(deps, out / BUILD["library"](name, t))]
        with ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
            list(pool.map(lambda j: BUILD["compile_library"](GENERATED, j[0], out / BUILD["library"](*j), j[1]),
                          stale))


def _newer(deps, target):
    return not target.exists() or any(Path(d).stat().st_mtime > target.stat().st_mtime for d in deps)


setup(
    package_dir={"exogen": "src/exogen", "exogen.scenarios": "scenarios", "exogen.generated": "generated",
                 "exogen.model_files": "models", "exogen.derive": "derive"},
    packages=["exogen", "exogen.models", "exogen.scenario", "exogen.results", "exogen.sim", "exogen.sweep",
              "exogen.fmu", "exogen.scenarios", "exogen.generated", "exogen.model_files", "exogen.derive"],
    cmdclass={"build_ext": build_models},
    # the model files, the scenarios, the embedded controllers' sources and what the FMUs compile travel
    # with the wheel (exogen.controller_sources, exogen.fmu); the Cython intermediate C does not
    package_data={"exogen.scenarios": ["*.toml", "*.csv", "NOTICE-myosuite.md", "LICENSE-myosuite-Apache-2.0.txt",
                                      "sweeps/*.toml", "robots/*.toml", "robots/*.urdf", "robots/NOTICE.md",
                                      "robots/LICENSE-example-robot-data.txt"], "exogen.model_files": ["*.toml"],
                  "exogen.generated": ["*.c", "*.h"], "exogen.fmu": ["*.c"], "exogen": ["native/*.h", "py.typed"],
                  "exogen.derive": ["templates/*.c", "templates/*.h"]},
    include_package_data=False,
    ext_modules=cythonize([native, cpu] + [lanes(t) for t in targets()],
                          include_path=["generated", "src/exogen"], language_level=3),
)
