"""Models: a model file's compiled kernels, built (build), cached (cache) and loaded by name or path
(registry), the SIMD target (lanes), parameter records (record) and SymPy expressions (symbolic)."""
from ..errors import ModelError
from .registry import (BUILT, LINK_KEYS, REBUILD, REFERENCE_FIELDS, Model, as_array, as_vector, check_record,
                       controller_sources, default_params, meta, model, names, native, optional, params_dtype,
                       record_sine, resolve, shown)

__all__ = ["BUILT", "LINK_KEYS", "REBUILD", "REFERENCE_FIELDS", "Model", "ModelError", "as_array", "as_vector",
           "check_record", "controller_sources", "default_params", "meta", "model", "names", "native", "optional",
           "params_dtype", "record_sine", "resolve", "shown"]
