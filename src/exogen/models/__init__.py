"""Models: a model file's compiled kernels, built (build), cached (cache) and loaded by name or path
(registry), the SIMD target (lanes), parameter records (record), positions and energy (kinematics) and SymPy
expressions (symbolic)."""
from ..errors import ModelError
from .registry import (BUILT, LINK_KEYS, REBUILD, Model, as_vector, check_record, controller_sources, meta, model,
                       names, native, params_dtype, resolve, shown)

__all__ = ["BUILT", "LINK_KEYS", "REBUILD", "Model", "ModelError", "as_vector", "check_record", "controller_sources",
           "meta", "model", "names", "native", "params_dtype", "resolve", "shown"]
