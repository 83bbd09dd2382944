"""Physical bounds of a link's numbers, the one table that model files (derive/model_file.py) and the runtime's
entry points (scenario keys, parameter records, Model.params; exogen.bounds) check. Standard library only:
the runtime imports it without SymPy. beyond them the model is no body a planar chain describes, and M(q) or its inverse leaves the
doubles (qddot inf). Inclusive; the centre of mass (d along the link, d_perp across it) may lie on either
side of the joint and beyond the link's end."""
import math

#: key: (lowest, highest, unit, what); from a 1 mg, 0.1 mm link to a 1000 t, 1 km one; g up to 100 g0
LINK_BOUNDS = {"m": (1e-6, 1e6, "kg", "link mass"), "l": (1e-4, 1e3, "m", "link length"),
               "d": (-1e3, 1e3, "m", "centre of mass along the link"),
               "d_perp": (-1e3, 1e3, "m", "centre of mass across the link"),
               "I": (1e-12, 1e6, "kg m^2", "link inertia about the centre of mass"),
               "g": (1e-6, 1e3, "m/s^2", "gravity")}


def allowed(key):
    """The bounds of link key as text: [1e-06, 1e+06] kg."""
    lo, hi, unit, _ = LINK_BOUNDS[key]
    return f"[{lo:g}, {hi:g}] {unit}"


def outside(key, value):
    """Is value (a number) outside the physical bounds of link key (or not finite)?"""
    lo, hi, _, _ = LINK_BOUNDS[key]
    return not (math.isfinite(value) and lo <= value <= hi)
