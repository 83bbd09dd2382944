"""Physical bounds of a link's numbers (docs/api.md): the table of model files, exogen.derive.bounds, which the
scenario keys, parameter records and Model.params check too."""
from .derive.bounds import LINK_BOUNDS, allowed, outside

__all__ = ["LINK_BOUNDS", "allowed", "outside"]
