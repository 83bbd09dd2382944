"""GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`). Do not edit by hand.

Every model file's generated metadata (models/*.toml), as plain data.
"""
from .exo2_meta import META as _exo2
from .exo3_meta import META as _exo3

MODELS = {'exo2': _exo2, 'exo3': _exo3}
