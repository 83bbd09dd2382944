"""The SIMD lane kernels for this CPU: the one place that picks a compiled target (docs/install.md).

setup.py compiles src/exogen/_lanes.pyx once per target of TARGETS, with
-m<feature> for each of the target's x86 features: exogen._lanes_base (the
x86-64 baseline, SSE2), _lanes_avx2 (AVX2 + FMA) and _lanes_avx512; on other
machines the base only. With EXOGEN_MARCH set at build time it compiles one
module for that -march instead (exogen._lanes_native). module() imports the
best target the CPU supports, as exogen._cpu's probe reports it
(__builtin_cpu_supports), or the one EXOGEN_LANES names. The targets differ
in the vector width of the arithmetic, the runs per group (WIDTH), FMA
contraction (all but base) and libmvec's sin/cos variant only: each equals
the scalar loop to rounding (docs/design.md, the SIMD batch).

This file imports nothing at the top but the standard library: setup.py reads
TARGETS and WIDTH from it.
"""
import functools
import importlib
import os
import types
from collections.abc import Callable

# target: the x86 features it is compiled for (setup.py passes -m<feature>); later ones are preferred
TARGETS = {
    "base": (),
    "avx2": ("avx2", "fma"),
    "avx512": ("avx2", "fma", "avx512f", "avx512dq", "avx512cd", "avx512bw", "avx512vl"),
}
MARCH = "native"          # the one target of an EXOGEN_MARCH build
# runs per group (EXO_LANES, setup.py): two of the target's vectors of doubles at least, so that a kernel's
# dependency chains (the division by det M) overlap; 16 (four vectors) for avx2 faster than 8 for every
# bundled model and mode, 24 (three) for avx512 faster than 16 and 32 on the whole (docs/install.md)
WIDTH = {"base": 8, "avx2": 16, "avx512": 24, MARCH: 8}
ENV = "EXOGEN_LANES"


def runnable(built: tuple, supports: Callable[[str], bool]) -> list:
    """The built targets whose features `supports(feature)` all reports, in TARGETS' order."""
    return [t for t in built if t == MARCH or all(supports(f) for f in TARGETS[t])]


def pick(built: tuple, supports: Callable[[str], bool], forced: str | None) -> str:
    """The target to run: `forced` (EXOGEN_LANES) if built and supported, else the best runnable one.

    A forced target that is not built or that the CPU lacks is a UsageError (one line).
    """
    from ..errors import UsageError
    ok = runnable(built, supports)
    if not forced:
        return ok[-1]
    if forced not in built:
        raise UsageError(f"{ENV}={forced!r}: not a target of this build; it has {', '.join(built)} "
                         f"(or unset {ENV} for the best this CPU runs)")
    if forced not in ok:
        lacks = [f for f in TARGETS[forced] if not supports(f)]
        raise UsageError(f"{ENV}={forced}: this CPU lacks {', '.join(lacks)}; it runs {', '.join(ok)}")
    return forced


@functools.lru_cache(maxsize=None)
def _chosen(forced: str | None):
    from .. import _cpu
    target = pick(_cpu.BUILT, _cpu.supports, forced)
    return target, importlib.import_module(f"exogen._lanes_{target}")


def target() -> str:
    """The name of the lane target this process runs (module()'s)."""
    return _chosen(os.environ.get(ENV) or None)[0]


def module() -> types.ModuleType:
    """The compiled lane kernels for this process, exogen._lanes_TARGET (run_lanes_chunk, LANES): the target
    EXOGEN_LANES names, else the best this CPU runs; UsageError (one line) for one it cannot run."""
    return _chosen(os.environ.get(ENV) or None)[1]


def native_info() -> dict:
    """Which lane target this process runs: {"lanes", "width", "built", "runnable", "forced", "cpu", "scalar"}.

    built: the targets this build compiled; runnable: those the CPU supports; cpu: its x86 features
    that the targets use, as __builtin_cpu_supports reports them; scalar: the copy of the scalar core
    (simulate, Stepper, the scalar batch) this CPU runs (exogen._native.scalar_copy).
    """
    from .. import _cpu
    from .. import _native
    forced = os.environ.get(ENV) or None
    target, mod = _chosen(forced)
    features = sorted({f for t in TARGETS.values() for f in t})
    return {"lanes": target, "width": int(mod.LANES), "built": list(_cpu.BUILT),
            "runnable": runnable(_cpu.BUILT, _cpu.supports), "forced": forced,
            "cpu": [f for f in features if _cpu.supports(f)], "scalar": _native.scalar_copy()}
