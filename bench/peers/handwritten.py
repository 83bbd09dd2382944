"""bench/handwritten_hgo_do.c: the closed loop written by hand in C, in the common RK4 loop."""
from . import HERE, compile_exe

LABEL = "hand-written C (bench/handwritten_hgo_do.c)"


def build(workdir):
    return compile_exe([HERE.parent / "handwritten_hgo_do.c"], workdir / "handwritten_hgo_do")
