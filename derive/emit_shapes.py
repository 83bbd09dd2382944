"""generated/exo_shapes.h: the shapes the run loop is specialised for (docs/design.md section 7).

One X(n, A, J) per distinct (state entries, angle states, joints) of every
closed loop of a chain of J = 2..4 joints (JOINTS: the legs an exoskeleton
has, hip and knee to hip, knee, ankle and one more), from the same state
layouts as NAME_meta.py, so that src/exogen/native/loop.h compiles
exo_advance with constant sizes for each (its stage, update and trig loops
unrolled) and never restates a size. It names no model: a model file loaded
by path of 2..4 joints runs the same specialised loop as a shipped one; any
other runs the same loop with its sizes read at run time.
"""
from .emit import GENERATED_BY, c_comment
from .systems import MODES, angle_states, state_names

JOINTS = (2, 3, 4)


def shapes(joints=JOINTS):
    """The sorted distinct (n, A, J) of the closed loops of chains of these joint counts."""
    found = set()
    for J in joints:
        for mode in MODES:
            names = state_names(mode, J)
            found.add((len(names), len(angle_states(names)), J))
    return sorted(found)


def shapes_h(joints=JOINTS):
    """The header's text: EXO_SHAPES(X) listing shapes(joints)."""
    what = c_comment(f"Chains of {', '.join(map(str, joints))} joints: the closed loops' shapes X(state entries, "
                     f"angle states, joints).")
    head = (f"/* {what}\n * src/exogen/native/loop.h specialises exo_advance for each.\n *\n"
            f" * GENERATED FILE: written by exogen's {c_comment(GENERATED_BY)}. Do not edit by hand:\n"
            f" * change derive/ and run `make derive`.\n */")
    cases = " ".join(f"X({n}, {a}, {j})" for n, a, j in shapes(joints))
    return f"{head}\n#ifndef EXO_SHAPES_H\n#define EXO_SHAPES_H\n\n#define EXO_SHAPES(X) {cases}\n\n#endif\n"
