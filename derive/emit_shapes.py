"""generated/exo_shapes.h: the shapes the run loop is specialised for (docs/design.md section 7).

One X(n, A, J) per distinct (state entries, angle states, joints) of every
closed loop of every model, from the same state layouts as NAME_meta.py, so
that src/exogen/native/loop.h compiles exo_advance with constant sizes for
each (its stage, update and trig loops unrolled) and never restates a size.
"""
from .emit import GENERATED_BY, c_comment
from .systems import MODES, angle_states, state_names


def shapes(specs):
    """The sorted distinct (n, A, J) of every model's closed loops."""
    found = set()
    for spec in specs:
        for mode in MODES:
            names = state_names(mode, spec.n)
            found.add((len(names), len(angle_states(names)), spec.n))
    return sorted(found)


def shapes_h(specs):
    """The header's text: EXO_SHAPES(X) listing shapes(specs)."""
    models = ", ".join(spec.name for spec in specs)
    what = c_comment(f"Models {models}: the closed loops' shapes X(state entries, angle states, joints).")
    head = (f"/* {what}\n * src/exogen/native/loop.h specialises exo_advance for each.\n *\n"
            f" * GENERATED FILE: written by exogen's {c_comment(GENERATED_BY)}. Do not edit by hand:\n"
            f" * change derive/ or models/ and run `make derive`.\n */")
    cases = " ".join(f"X({n}, {a}, {j})" for n, a, j in shapes(specs))
    return f"{head}\n#ifndef EXO_SHAPES_H\n#define EXO_SHAPES_H\n\n#define EXO_SHAPES(X) {cases}\n\n#endif\n"
