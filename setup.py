"""Build the compiled core: the generated C (generated/) and its Cython wrapper (src/exogen)."""
import numpy
from Cython.Build import cythonize
from setuptools import Extension, setup

core = Extension(
    "exogen._core",
    sources=["src/exogen/_core.pyx", "generated/exo_model.c", "generated/exo_closed_loop.c"],
    include_dirs=["generated", numpy.get_include()],
    define_macros=[("NPY_NO_DEPRECATED_API", "NPY_1_7_API_VERSION")],
    extra_compile_args=["-O3", "-fno-math-errno"],
    libraries=["m"],
)

setup(
    package_dir={"exogen": "src/exogen", "exogen.scenarios": "scenarios"},
    packages=["exogen", "exogen.scenarios"],
    package_data={"exogen.scenarios": ["*.toml"]},
    ext_modules=cythonize([core], include_path=["generated"], language_level=3),
)
