"""Compile a model's generated C into its libraries, and load their kernel tables (docs/design.md section 9).

One path for every model: setup.py compiles the shipped models with these
functions when the wheel is built (into exogen/_built/), exogen.models.cache
compiles a model loaded by path into the user's cache; both are loaded by
load_kernels / load_lanes, which refuse a table whose derivation hash is not
the metadata's. A model's libraries:

    NAME.so              its kernels, closed loops, constants, embedded controllers and
                         kernel table (NAME_table.c): exogen._native runs them
    NAME_lanes_TARGET.so its lane kernels for one SIMD target (exogen.models.lanes), with
                         exogen.models.lanes.WIDTH[TARGET] runs per group: exogen._lanes_TARGET runs them

The scalar flags are exogen._native's own (no vectoriser; on x86-64 Linux the
closed loops as GCC target_clones for x86-64-v3 and the baseline); the lane
flags are exogen._lanes_TARGET's. Plain C99 libraries, no Python headers:
only a C compiler is needed (CC, else the compiler Python was built with, else cc).

This file imports only the standard library at the top: setup.py runs it as a file.
"""
import ctypes
import functools
import os
import platform
import shlex
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

HERE = Path(__file__).resolve().parents[1]       # the exogen package
NATIVE = HERE / "native"                 # table.h, trig.h ...: the runtime's headers, shipped in the wheel
X86 = platform.machine().lower() in ("x86_64", "amd64", "i386", "i686")
LINUX_X86_64 = sys.platform.startswith("linux") and platform.machine().lower() in ("x86_64", "amd64")


class BuildError(RuntimeError):
    """A model could not be compiled or loaded: one line, with the path of the compiler's log when it ran."""


def _lanes():
    """exogen.models.lanes (TARGETS, WIDTH, MARCH), also when this file runs outside the package (setup.py)."""
    try:
        from . import lanes
        return lanes
    except ImportError:
        import runpy
        import types
        return types.SimpleNamespace(**runpy.run_path(str(HERE / "models" / "lanes.py")))


def compiler():
    """The C compiler's command: $CC, else the one Python was built with, else cc; BuildError if not on PATH."""
    cmd = shlex.split(os.environ.get("CC") or sysconfig.get_config_var("CC") or "cc")
    if not cmd or shutil.which(cmd[0]) is None:
        cmd = ["cc"]
    if shutil.which(cmd[0]) is None:
        raise BuildError("no C compiler found (exogen compiles a model's kernels on first use): install one, "
                         "e.g. `apt-get install gcc` or `xcode-select --install`, or set CC")
    return cmd


def compiler_id(cmd):
    """The compiler's path and first line of --version (part of the cache key), asked once per process."""
    return _compiler_id(tuple(cmd))


@functools.lru_cache(maxsize=None)
def _compiler_id(cmd):
    try:
        out = subprocess.run([*cmd, "--version"], capture_output=True, text=True, timeout=30).stdout
    except (OSError, subprocess.SubprocessError) as e:
        raise BuildError(f"the C compiler {cmd[0]!r} does not run: {e}") from None
    return f"{shutil.which(cmd[0])} {(out.splitlines() or [''])[0]}"


def march():
    """EXOGEN_MARCH (e.g. native): the one -march every library is built for, or ''."""
    return os.environ.get("EXOGEN_MARCH", "")


def scalar_flags():
    """exogen._native's flags for a model's scalar library: no loop distribution (short copies stay loops),
    no vectoriser (a step's values are stored one by one; a vector load of them would wait for the stores),
    the closed loops as target_clones on x86-64 Linux (EXO_HOT), -march with EXOGEN_MARCH."""
    flags = ["-O3", "-fno-math-errno", "-fno-tree-loop-distribute-patterns", "-fno-tree-vectorize"]
    if march():
        return flags + [f"-march={march()}"]
    if LINUX_X86_64:
        flags += ['-DEXO_HOT=__attribute__((target_clones("arch=x86-64-v3","default"), flatten))',
                  "-DEXO_CLONES=1"]
    return flags


def lane_targets():
    """{target: its -m flags}: EXOGEN_MARCH's one, or every exogen.models.lanes target on x86, or the base."""
    lanes = _lanes()
    if march():
        return {lanes.MARCH: [f"-march={march()}"]}
    if not X86:
        return {"base": []}
    return {name: [f"-m{f}" for f in features] for name, features in lanes.TARGETS.items()}


def lane_flags(target):
    """exogen._lanes_TARGET's flags: no -ffast-math; -fno-trapping-math lets the vectoriser blend the metrics'
    branches; -fschedule-insns with -funroll-loops interleaves a group's vectors; FMA contraction but on
    the base target (results within rounding of the scalar loop's: docs/design.md, the SIMD lanes)."""
    contract = "off" if target == "base" else "fast"
    flags = ["-O3", "-fno-math-errno", "-fno-trapping-math", "-fopenmp-simd", f"-ffp-contract={contract}",
             "-funroll-loops", "-fschedule-insns", "-fsched-pressure", "-fno-builtin-sin", "-fno-builtin-cos",
             "-fno-builtin-tanh", "-DEXO_OMP_SIMD=1", f"-DEXO_LANES={_lanes().WIDTH[target]}"]
    return flags + (["-DEXO_LIBMVEC=1"] if LINUX_X86_64 else []) + lane_targets()[target]


def library(name, target=None):
    """The file name of model `name`'s scalar library, or of its lane library for `target`."""
    return f"{name}.so" if target is None else f"{name}_lanes_{target}.so"


def sources(src, name, target=None):
    """The generated files a library compiles: the scalar one's, or a lane library's."""
    files = (["kernels", "constants", "controller", "controller_f32", "table"] if target is None
             else ["lanes", "constants", "lanes_table"])
    return [Path(src) / f"{name}_{f}.c" for f in files]


def compile_library(src, name, out, target=None, cmd=None):
    """Compile model `name`'s generated C in folder src into the library `out` (a path); the compiler's output
    goes to out + '.log', kept on failure (BuildError names it) and removed on success."""
    cmd = cmd or compiler()
    flags = scalar_flags() if target is None else lane_flags(target)
    libs = (["-lmvec"] if target is not None and LINUX_X86_64 else []) + ["-lm"]
    out, log = Path(out), Path(f"{out}.log")
    argv = [*cmd, "-fPIC", "-shared", "-fvisibility=hidden", "-DNDEBUG", *flags,
            f"-I{src}", f"-I{NATIVE}", f"-I{HERE}", *map(str, sources(src, name, target)), "-o", str(out), *libs]
    with open(log, "w") as f:
        f.write(shlex.join(argv) + "\n")
        f.flush()
        try:
            done = subprocess.run(argv, stdout=f, stderr=subprocess.STDOUT)
        except OSError as e:
            raise BuildError(f"the C compiler {cmd[0]!r} did not start: {e.strerror}; log: {log}") from None
    if done.returncode != 0:
        raise BuildError(f"compiling model {name} failed (exit {done.returncode}); log: {log}")
    log.unlink()


def _table(path, symbol):
    """(address, library) of the table that `symbol` returns in the library at path."""
    try:
        lib = ctypes.CDLL(str(path))
        get = getattr(lib, symbol)
    except (OSError, AttributeError) as e:
        raise BuildError(f"{path}: not a model library ({e})") from None
    get.restype, get.argtypes = ctypes.c_void_p, []
    return get() or 0, lib


def _check(table, digest, path, how):
    if table.hash != digest:
        raise BuildError(f"{path}: compiled from another derivation (hash {table.hash[:12]}, the model's "
                         f"metadata has {digest[:12]}): {how}")
    return table


def load_kernels(path, digest, how):
    """The Kernels of the scalar library at path, refused (BuildError, saying `how` to rebuild) unless its
    table's hash is `digest`, the model metadata's derivation hash."""
    from .. import _native
    address, lib = _table(path, "exo_model_table_get")
    return _check(_native.Kernels(address, lib), digest, path, how)


def load_lanes(path, digest, module, how):
    """The LaneKernels of the lane library at path for the lane module `module` (exogen._lanes_TARGET)."""
    address, lib = _table(path, "exo_lanes_table_get")
    return _check(module.LaneKernels(address, lib), digest, path, how)
