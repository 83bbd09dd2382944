"""Size of symbolic closed-loop Jacobians in the generated C (docs/linearize.md): why exogen.linearize composes.

For every ideal closed loop of a model, d(dx)/dstate by SymPy (the Taylor
delay), printed with the project's C99 printer (derive/emit.py, CSE); prints
lines, operations and derive CPU seconds per loop and in total.

    python bench/jacobian_size.py exo2      # needs sympy only
"""
import sys
import time
from pathlib import Path

import sympy as sp

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from derive import interaction  # noqa: E402
from derive.emit import CGenerator  # noqa: E402
from derive.kernels import Kernel, syms  # noqa: E402
from derive.model_file import load_models  # noqa: E402
from derive.systems import closed_loop, loop_keys, trig_input  # noqa: E402


def main(name):
    spec = {s.name: s for s in load_models(ROOT / "models")}[name]
    n, total, cpu = spec.n, 0, 0.0
    c, S, qdel = CGenerator(spec.prefix), syms(n), interaction.delayed_symbols(n)
    for key in loop_keys(spec.variants):
        if key.extended:
            continue
        t0 = time.process_time()
        k = trig_input(closed_loop(key, spec.chain), n)
        s = [sp.Symbol(nm, real=True) for nm in k.in_names]
        taylor = {qdel[i, j]: s[2 * i] - S.ip.r[i, j] * s[2 * i + 1] for i in range(n) for j in range(2)}
        A = sp.Matrix([sp.sympify(e).xreplace(taylor) for e in k.outputs]).jacobian(s)
        loads = {sym: a for sym, a in k.inputs.items() if sym not in taylor}
        text, st = c.function(Kernel(f"{key.name}_A", "A", "loop", loads, list(A),
                                     [f"A{i}" for i in range(len(A))], k.in_names))
        dt = time.process_time() - t0
        total, cpu = total + text.count("\n"), cpu + dt
        print(f"{key.name:36s} state {len(s):2d}  {text.count(chr(10)):5d} lines  {st.ops:6d} ops  {dt:5.1f} s")
    print(f"{name}: {total} lines of C, {cpu:.1f} s CPU for its ideal closed loops' Jacobians")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "exo2")
