"""The peers `make bench` measures exogen against (issue 16), each optional.

Each module builds one peer of the hgo-do closed loop (bench/peers/equations.py,
or bench/handwritten_hgo_do.c) and returns a runner with
run(sc, reps) -> (final state, median ns per RK4 step); the compiled ones
(C or C++ under bench/peers/rk4_loop.h) also give argv(sc, reps, n_steps)
for callgrind. A peer whose package is not installed raises Skipped, which
bench.py prints as one line.
"""
import argparse
import importlib
import os
import subprocess
from pathlib import Path

import numpy as np

from . import equations

HERE = Path(__file__).resolve().parent
#: C flags of exogen._native's scalar core as its x86-64-v3 copy runs it (setup.py: no vectoriser; hot(): AVX2
#: and FMA contraction; the copy an AVX2 CPU and valgrind run), for every compiled peer
CFLAGS = ["-O3", "-fno-math-errno", "-fno-tree-vectorize", "-march=x86-64-v3", "-ffp-contract=fast"]
#: the peers in table order: module name (in this package) per row
MODULES = ["numba_peer", "casadi_peer", "symforce_peer", "handwritten"]


class Skipped(Exception):
    """The peer cannot run here (its package is missing); the message says why."""


def compile_exe(sources, exe, cxx=False, include=()):
    """Build one peer executable with exogen's flags (C99, or C++17 for SymForce)."""
    std = ["g++", "-std=c++17"] if cxx else ["gcc", "-std=c99"]
    flags = [f"-I{d}" for d in (HERE.parent, *include)]
    subprocess.run([*std, *CFLAGS, *flags, *map(str, sources), "-o", str(exe), "-lm"], check=True,
                   capture_output=True, text=True)
    return Compiled(exe)


class Compiled:
    """A peer executable driven by bench/peers/rk4_loop.h."""

    def __init__(self, exe):
        self.exe = Path(exe)

    def argv(self, sc, reps, n_steps):
        nums = [*equations.vector(sc), *sc.initial_state()]
        return [str(self.exe), str(reps), str(n_steps), str(sc.k_on), repr(float(sc.h)), *map(repr, map(float, nums))]

    def run(self, sc, reps=1):
        out = subprocess.run(self.argv(sc, reps, sc.n_steps), check=True, capture_output=True, text=True)
        state, ns = out.stdout.split("\n")[:2]
        return np.array(state.split(), dtype=float), float(ns)


def build(name, workdir):
    """The runner of peer `name` (a module of this package), built in workdir; raises Skipped."""
    return importlib.import_module(f"{__name__}.{name}").build(Path(workdir))


def markers(name: str) -> tuple[str, str]:
    """The comments that open and close section NAME of a markdown file (docs/benchmarks.md)."""
    return f"<!-- {name}:begin -->", f"<!-- {name}:end -->"


def section_file(name: str):
    """An argparse type for --docs: a readable markdown file with a <!-- NAME:begin --> ... <!-- NAME:end -->
    section, checked before the run (not after it) with a one-line usage error."""
    def check(value: str) -> Path:
        try:
            doc = Path(value).read_text()
        except OSError as e:
            raise argparse.ArgumentTypeError(f"cannot read {value}: {e.strerror}") from None
        begin, end = markers(name)
        if begin not in doc or end not in doc:
            raise argparse.ArgumentTypeError(f"{value} has no {begin} ... {end} section")
        return Path(value)
    return check


def write_section(path: Path, name: str, text: str) -> None:
    """Replace the text between <!-- NAME:begin --> and <!-- NAME:end --> in path (docs/benchmarks.md),
    atomically."""
    begin, end = markers(name)
    doc = path.read_text()
    if begin not in doc or end not in doc:
        raise SystemExit(f"error: {path} has no {begin} ... {end} section")
    head, rest = doc.split(begin, 1)
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(f"{head}{begin}\n{text}{end}{rest.split(end, 1)[1]}")
    os.replace(tmp, path)
    print(f"wrote the {name} section of {path}")
