"""The passive plant against PyDy, per right-hand side (issue 16): `make bench-passive`.

For each model file (default: every generated model), the plant alone, tau = 0
(docs/design.md section 2, eq. 1), two ways in one C executable
(bench/passive_pydy.c), compiled once with one set of flags (flags()): the
compiled peers' (bench/peers CFLAGS: those of exogen's x86-64-v3 copy, a level
valgrind decodes, with FMA contraction) and exogen's flattened loop:

- PyDy: the chain built independently in sympy.physics.mechanics (a frame per
  link rotated about z by its relative angle theta_j, the centre of mass at
  -d_i along the link, gravity -g along y), KanesMethod's mass matrix and
  forcing printed to C by pydy.codegen.c_code.CMatrixGenerator, the solve in
  the C shim (adjugate for n = 2, LDL^T beyond), in the common RK4 loop
  bench/peers/rk4_loop.h; state [theta, u], libm sin and cos in every call;
- exogen: the generated passive closed loop NAME_passive_lagrangian in
  exogen's own loop (loop.h exo_advance over exo_rk4_step, as Stepper.step(n):
  no stored samples; specialised for the models' shapes, generated/exo_shapes.h,
  as exogen._native builds it), its parameter-only constants computed once per run
  (NAME_passive_lagrangian_constants), its sin and cos carried from step to step.

The conventions are mapped, not assumed: theta_j = s_j q_j + rest_j (section 1,
the joint signs and rest angles of the model file), u_j = s_j qdot_j; the
mapping is checked first by comparing PyDy's compiled qddot with
exogen.model(NAME).qddot and with the passive kernel at 64 random states to
1e-12 relative, then both final states after --duration seconds at h = 1 ms.
Reported per right-hand side evaluation: CPU ns (median of interleaved rounds)
and instructions (callgrind: per RK4 step / 4, the (11000 - 1000)-step
difference so that start-up cancels), for both loops and for each right-hand
side called alone on 64 precomputed states (exogen's kernel with its trig
given, PyDy's with its libm trig inside). Writes bench/passive_pydy.json and
the passive-pydy section of docs/benchmarks.md. Skips with a line when pydy is
not installed (pip install -e '.[bench]').
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "bench")]

from compare_builds import machine  # noqa: E402
from peers import CFLAGS, section_file, write_section  # noqa: E402
from peers.table import IR_STEPS, TOL, deviation  # noqa: E402

H = 1e-3
#: both sides' flags beyond the peers' CFLAGS: exogen's EXO_HOT (setup.py) without target_clones (-march instead)
FLAGS = ["-DEXO_HOT=__attribute__((flatten))"]
#: the measures, in table order: (key, label, callgrind toggle)
MEASURES = [("pydy_loop", "PyDy C, common RK4 loop (per step / 4)", "peer_run*"),
            ("exo_loop", "exogen passive kernel, exogen's loop (per step / 4)", "run_exo_loop*"),
            ("pydy_rhs", "PyDy C right-hand side alone (libm sin, cos inside)", "run_pydy_rhs*"),
            ("exo_kernel", "exogen passive kernel alone (trig given)", "run_exo_kernel*")]
CHECK_STATES = 64


def spec(name):
    """The model file models/NAME.toml, as derive/ reads it (links, joint signs and rest angles)."""
    from derive.model_file import load_model
    return load_model(ROOT / "models" / f"{name}.toml")


@dataclass(frozen=True)
class Mapping:
    """exogen's joint angles q to PyDy's relative link angles: theta_j = s_j q_j + rest_j (section 1)."""

    signs: np.ndarray
    rest: np.ndarray

    @classmethod
    def of(cls, chain):
        return cls(np.array(chain.signs, float), np.array([float(r) for r in chain.rest]))

    def to_pydy(self, x):
        """exogen's [q1, q1dot, ...] to PyDy's [theta, u]."""
        x = np.asarray(x, float)
        return np.concatenate([self.signs * x[0::2] + self.rest, self.signs * x[1::2]])

    def to_exo(self, y):
        """PyDy's [theta, u] to exogen's [q1, q1dot, ...]."""
        n, y = len(self.signs), np.asarray(y, float)
        x = np.empty(2 * n)
        x[0::2], x[1::2] = self.signs * (y[:n] - self.rest), self.signs * y[n:]
        return x

    def qddot(self, dy):
        """PyDy's state derivative [thetadot, udot] to exogen's qddot."""
        return self.signs * np.asarray(dy, float)[len(self.signs):]


def mechanics(n):
    """The n-link planar chain in sympy.physics.mechanics (KanesMethod): (constants, theta, u, M, F) with
    M(theta) udot = F(theta, u); constants m, l, d, I per link, then g."""
    import sympy as sp
    import sympy.physics.mechanics as me
    theta, u = me.dynamicsymbols(f"theta1:{n + 1}"), me.dynamicsymbols(f"u1:{n + 1}")
    m, l, d, inertia = (sp.symbols(f"{k}1:{n + 1}") for k in ("m", "l", "d", "I"))
    g = sp.Symbol("g")
    N, hip = me.ReferenceFrame("N"), me.Point("O")
    hip.set_vel(N, 0)
    parent, joint, bodies, loads = N, hip, [], []
    for i in range(n):
        A = me.ReferenceFrame(f"A{i + 1}")
        A.orient_axis(parent, parent.z, theta[i])
        A.set_ang_vel(parent, u[i] * parent.z)
        com = joint.locatenew(f"C{i + 1}", -d[i] * A.y)      # the link hangs along -A.y at theta = 0
        com.v2pt_theory(joint, N, A)
        end = joint.locatenew(f"P{i + 1}", -l[i] * A.y)
        end.v2pt_theory(joint, N, A)
        bodies.append(me.RigidBody(f"link{i + 1}", com, A, m[i], (me.inertia(A, 0, 0, inertia[i]), com)))
        loads.append((com, -m[i] * g * N.y))
        parent, joint = A, end
    t = me.dynamicsymbols._t
    kane = me.KanesMethod(N, q_ind=theta, u_ind=u, kd_eqs=[a.diff(t) - b for a, b in zip(theta, u)])
    kane.kanes_equations(bodies, loads)
    return [*m, *l, *d, *inertia, g], theta, u, kane.mass_matrix, kane.forcing.subs(kane.kindiffdict())


def constants(s):
    """The PyDy constants' values from the model file: m, l, d, I per link, then g."""
    return [*s.m, *s.l, *s.d, *s.I, s.g]


def params_record(name, s):
    """exogen's parameter record of the model (its defaults, from the same model file), checked against it."""
    import exogen
    rec = exogen.model(name).params()
    plant = rec["plant"]
    got = [*plant["m"], *plant["l"], *plant["d"], *plant["I"], plant["g"]]
    if not np.allclose(got, constants(s), rtol=0, atol=0):
        raise SystemExit(f"error: exogen's {name} parameters {got} are not models/{name}.toml's {constants(s)}")
    return rec


def build(name, work, march):
    """PyDy's C for the model and the harness, compiled with one set of flags: the executable's path."""
    from pydy.codegen.c_code import CMatrixGenerator

    from exogen.models.registry import meta
    s, info = spec(name), meta(name)
    work.mkdir(parents=True, exist_ok=True)
    consts, theta, u, M, F = mechanics(s.n)
    _, source = CMatrixGenerator([consts, theta, u], [M, F]).doprint()
    (work / "pydy_rhs.c").write_text(source + "\n")
    (work / "params.bin").write_bytes(params_record(name, s).tobytes())
    exe = work / f"passive_pydy_{name}"
    angles = ", ".join(map(str, info["angles"]["passive"]))
    cmd = ["gcc", "-std=c99", *flags(march), f"-DPEER_DOF={s.n}",
           f"-DMODEL_PARAMS={name}_params", f"-DMODEL_PASSIVE={name}_passive_lagrangian",
           f'-DMODEL_KERNELS="{name}_kernels.h"', f"-DMODEL_NOUT={len(info['outputs'])}",
           f"-DMODEL_ANGLES={{{angles}}}", f"-I{work}",
           f"-I{ROOT / 'generated'}", f"-I{ROOT / 'src' / 'exogen' / 'native'}", f"-I{ROOT / 'bench'}",
           str(ROOT / "bench" / "passive_pydy.c"), str(ROOT / "generated" / f"{name}_kernels.c"),
           str(ROOT / "generated" / f"{name}_constants.c"), "-o", str(exe), "-lm"]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise SystemExit(f"error: building the {name} harness failed:\n{done.stderr.strip()[-3000:]}")
    return exe, s


class Harness:
    """The compiled harness of one model (bench/passive_pydy.c's usage)."""

    def __init__(self, exe, s, x0):
        self.exe, self.n, self.map = exe, s.n, Mapping.of(s.chain)
        self.x0, self.y0 = np.asarray(x0, float), self.map.to_pydy(x0)
        self.consts = constants(s)

    def argv(self, mode, steps=1, rounds=1):
        nums = [*self.consts, *self.x0, *self.y0]
        return [str(self.exe), mode, str(self.exe.parent / "params.bin"), repr(H), str(steps), str(rounds),
                *map(repr, map(float, nums))]

    def call(self, mode, steps=1, rounds=1, stdin=None):
        done = subprocess.run(self.argv(mode, steps, rounds), input=stdin, capture_output=True, text=True)
        if done.returncode != 0:
            raise SystemExit(f"error: {self.exe.name} {mode}: {done.stderr.strip() or 'failed'}")
        return done.stdout.strip().split("\n")

    def rhs(self, which, states):
        """The right-hand side (PyDy's or exogen's passive kernel's) at each state (rows)."""
        text = "\n".join(" ".join(map(repr, map(float, row))) for row in states) + "\n"
        return np.array([line.split() for line in self.call(f"{which}_rhs", stdin=text)], dtype=float)


def random_states(n, count, seed=16):
    """exogen states [q1, q1dot, ...]: angles in [-2, 2] rad, rates in [-3, 3] rad/s."""
    rng = np.random.default_rng(seed)
    x = np.empty((count, 2 * n))
    x[:, 0::2], x[:, 1::2] = rng.uniform(-2, 2, (count, n)), rng.uniform(-3, 3, (count, n))
    return x


def check_conventions(name, harness):
    """Worst relative deviations of PyDy's compiled qddot (mapped) from exogen.model(NAME).qddot, and of the
    passive kernel's from it, at random states."""
    import exogen
    model, n, mp = exogen.model(name), harness.n, harness.map
    x = random_states(n, CHECK_STATES)
    pydy = np.array([mp.qddot(dy) for dy in harness.rhs("pydy", [mp.to_pydy(row) for row in x])])
    ref = np.array([model.qddot(row[0::2], row[1::2], np.zeros(n)) for row in x])
    kernel = harness.rhs("exo", x)[:, 1::2]
    worst = max(deviation(p, r) for p, r in zip(pydy, ref))
    return worst, max(deviation(k, r) for k, r in zip(kernel, ref))


def initial_state(n):
    """A swing from rest: q = 0.4, 0.3, 0.2, ... rad, qdot = 0."""
    x = np.zeros(2 * n)
    x[0::2] = [0.4 - 0.1 * (j % 4) for j in range(n)]
    return x


def callgrind_split(cmd, where, toggle, kernel):
    """Instructions (Ir) of one run under callgrind, in `toggle`'s function and what it calls: {"total", "libm"
    (sin, cos), "kernel" (the function named kernel, called through the loop's pointer)}; None if it failed."""
    out = Path(where) / f"callgrind.{os.getpid()}.out"
    done = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", f"--toggle-collect={toggle}",
                           *map(str, cmd)], cwd=tempfile.gettempdir(), capture_output=True, text=True)
    if done.returncode != 0:
        sys.stderr.write(f"callgrind {cmd[1]} failed:\n{done.stderr[-2000:]}")
        return None
    text = subprocess.run(["callgrind_annotate", "--threshold=100", "--auto=no", str(out)], capture_output=True,
                          text=True, check=True).stdout
    out.unlink()
    totals, functions = text.split("PROGRAM TOTALS", 1)
    ir = {"total": 0, "libm": 0, "kernel": 0}
    for count, rest in re.findall(r"^\s*([\d,]+) \([\s\d.]+%\)\s+(\S.*)$", functions, re.M):
        n, function = int(count.replace(",", "")), rest.split(" [")[0].rsplit(":", 1)[-1]
        ir["total"] += n
        if "/math/" in rest or "libm.so" in rest:
            ir["libm"] += n
        elif function == kernel:
            ir["kernel"] += n
    if ir["total"] != int(totals.rsplit("\n", 1)[-1].split()[0].replace(",", "")):
        raise SystemExit(f"error: callgrind_annotate's functions do not add up to its total:\n{text[-2000:]}")
    return ir


def measure(name, work, args):
    """One model's row: agreement, ns and instructions per right-hand side of the four measures."""
    exe, s = build(name, work / name, args.march)
    h = Harness(exe, s, initial_state(s.n))
    qddot_dev, kernel_dev = check_conventions(name, h)
    if qddot_dev > TOL or kernel_dev > TOL:
        raise SystemExit(f"error: {name}: PyDy's qddot deviates from exogen.model's by {qddot_dev:.1e} (the passive "
                         f"kernel's by {kernel_dev:.1e}), more than {TOL:g}: the mapping or the equations differ")
    steps = int(round(args.duration / H))
    lines = h.call("time", steps, args.rounds)
    got = dict(line.split() for line in lines[:5])
    pydy_final, exo_final = (np.array(line.split(), dtype=float) for line in lines[5:7])
    final_dev = deviation(h.map.to_exo(pydy_final), exo_final)
    if final_dev > TOL:
        raise SystemExit(f"error: {name}: the final states after {args.duration} s differ by {final_dev:.1e}")
    row = {"model": name, "n": s.n, "qddot_vs_pydy": qddot_dev, "kernel_vs_pydy": kernel_dev,
           "final_vs_pydy": final_dev, "duration_s": args.duration, "steps": steps, "rounds": args.rounds,
           "ns": {k: float(got[k]) for k, _, _ in MEASURES}, "exo_over_pydy": float(got["ratio"])}
    if args.callgrind:
        row["ir"], row["ir_libm"], row["ir_kernel"] = {}, {}, {}
        for key, _, toggle in MEASURES:
            a, b = (callgrind_split(h.argv(f"count:{key}", n), work, toggle, f"{name}_passive_lagrangian")
                    for n in IR_STEPS)
            for part, into in (("total", row["ir"]), ("libm", row["ir_libm"]), ("kernel", row["ir_kernel"])):
                into[key] = None if a is None or b is None else (b[part] - a[part]) / (4 * (IR_STEPS[1] - IR_STEPS[0]))
    return row


def irs(r, key):
    """(instructions, of which libm, of which the passive kernel) of a row's measure, as printed."""
    return tuple("-" if r.get(f) is None or r[f].get(key) is None or (f == "ir_kernel" and key.startswith("pydy"))
                 else f"{r[f][key]:,.0f}" for f in ("ir", "ir_libm", "ir_kernel"))


def markdown(rows, info, command, march):
    flags_ = " ".join(flags(march))
    lines = [f"Measured by `{command}` on {info['cpu']} ({info['cpus']} cpus, {info['platform']}), one thread; "
             f"both sides compiled together by `gcc -std=c99 {flags_}`.", "",
             "| model | per right-hand side | ns | instructions | of which libm | of which the passive kernel |",
             "|---|---|---:|---:|---:|---:|"]
    for r in rows:
        lines += [f"| {r['model']} | {label} | {r['ns'][key]:.1f} | {' | '.join(irs(r, key))} |"
                  for key, label, _ in MEASURES]
    lines += ["", "| model | exogen loop / PyDy loop (time) | qddot vs exogen.model | final state vs exogen |",
              "|---|---:|---:|---:|"]
    lines += [f"| {r['model']} | {r['exo_over_pydy']:.2f} | {r['qddot_vs_pydy']:.1e} | {r['final_vs_pydy']:.1e} |"
              for r in rows]
    for r in rows:
        if r.get("ir") and None not in r["ir"].values():
            ir = r["ir"]
            outside, libm = ir["exo_loop"] - r["ir_kernel"]["exo_loop"], r["ir_libm"]["exo_loop"]
            lines += ["", f"{r['model']}: exogen's loop spends {outside:,.0f} instructions per right-hand side outside "
                      f"its kernel ({libm:,.0f} of them in libm); PyDy's loop "
                      f"{ir['pydy_loop'] - ir['pydy_rhs']:,.0f} more than its right-hand side called alone."]
    lines += ["", f"ns: CPU time of the thread, medians of {rows[0]['rounds']} interleaved rounds "
              f"({rows[0]['steps']} RK4 steps at h = 1 ms per loop and round; the right-hand sides alone: as many "
              "calls on 64 precomputed states, independent, so that they overlap where the loop's stages wait on "
              f"each other). Instructions: callgrind, the ({IR_STEPS[1]} - {IR_STEPS[0]})-step difference / 4 per "
              "right-hand side, in the measure's run function and what it calls; libm: sin, cos and sincos; the "
              "passive kernel: NAME_passive_lagrangian, called by exogen's loop through its function pointer. "
              "Agreement: PyDy's compiled qddot, mapped by theta_j = s_j q_j + rest_j, against "
              f"exogen.model(NAME).qddot at {CHECK_STATES} random states, and the final states of the timed runs "
              "(max relative deviation, each required <= 1e-12)."]
    return "\n".join(lines) + "\n"


def flags(march):
    """Both sides' flags: the peers' CFLAGS with -march=MARCH in place of theirs (none: no -march), FLAGS."""
    return [*(f for f in CFLAGS if not f.startswith("-march=")), *([] if march == "none" else [f"-march={march}"]),
            *FLAGS]


def parser():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--models", nargs="+", help="model names (default: every generated model)")
    ap.add_argument("--quick", action="store_true", help="exo2 only, 15 rounds")
    ap.add_argument("--rounds", type=int, default=51, help="interleaved rounds (at most 201)")
    ap.add_argument("--duration", type=float, default=5.0, help="simulated seconds per timed run")
    ap.add_argument("--march", default="x86-64-v3", help="-march of both sides (one valgrind decodes; none: no "
                    "-march, exogen's portable copy)")
    ap.add_argument("--no-callgrind", action="store_true")
    ap.add_argument("--out", default=str(ROOT / "bench" / "passive_pydy.json"))
    ap.add_argument("--docs", type=section_file("passive-pydy"), default=str(ROOT / "docs" / "benchmarks.md"))
    return ap


def section(quick, callgrind, command):
    """bench.py's row: run() with --quick (exo2, 15 rounds) or the defaults; nothing written."""
    args = parser().parse_args((["--quick"] if quick else []) + ([] if callgrind else ["--no-callgrind"]))
    args.command = command
    return run(args)


def main(argv=None):
    args = parser().parse_args(argv)
    args.command = " ".join(["python bench/passive_pydy.py", *(sys.argv[1:] if argv is None else argv)])
    result = run(args)
    if result is None:
        return 0
    tmp = Path(args.out).with_name(f".{Path(args.out).name}.tmp")
    tmp.write_text(json.dumps(result, indent=2) + "\n")
    tmp.replace(args.out)
    write_section(Path(args.docs), "passive-pydy", markdown(result["rows"], result["machine"], result["command"],
                                                            args.march))
    print(f"wrote {args.out}")
    return 0


def run(args):
    """Every model's row, printed as measured; None (and a line) when pydy is missing."""
    try:
        import pydy.codegen.c_code  # noqa: F401
    except ImportError:
        print("passive plant vs PyDy: skipped: pydy is not installed (pip install -e '.[bench]')")
        return None
    from exogen.models.registry import names
    models = ["exo2"] if args.quick else (args.models or names())
    unknown = [m for m in models if m not in names()]
    if unknown:
        raise SystemExit(f"error: unknown model {unknown[0]!r}; allowed: {', '.join(names())}")
    if args.quick:
        args.rounds = min(args.rounds, 15)
    args.callgrind = not args.no_callgrind and shutil.which("valgrind") is not None
    work = ROOT / "build" / "passive_pydy"
    print(f"passive plant, per right-hand side: PyDy C vs exogen ({args.rounds} interleaved rounds of "
          f"{args.duration} s; -march={args.march})" + ("" if args.callgrind else "; no callgrind"))
    rows = []
    for name in models:
        r = measure(name, work, args)
        rows.append(r)
        for key, label, _ in MEASURES:
            ir, libm, kernel = irs(r, key)
            print(f"  {name:5s} {label:54s} {r['ns'][key]:6.1f} ns {ir:>6s} Ir ({libm:>4s} libm, {kernel:>4s} kernel)")
        print(f"  {name:5s} exogen loop / PyDy loop {r['exo_over_pydy']:.2f}; qddot {r['qddot_vs_pydy']:.1e}, "
              f"final state {r['final_vs_pydy']:.1e} from PyDy's", flush=True)
    return {"machine": machine(), "command": args.command, "march": args.march, "cflags": flags(args.march),
            "rounds": args.rounds, "quick": args.quick, "rows": rows}


if __name__ == "__main__":
    sys.exit(main())
