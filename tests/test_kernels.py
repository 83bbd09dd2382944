"""Generated C against the SymPy it came from, compiler strictness, and no shared buffers (issue 2)."""
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

import exogen
from exogen import _chain, _core
from derive.kernels import all_kernels, chain_kernels
from derive.model_file import load_models

from conftest import random_params

ROOT = Path(__file__).resolve().parents[1]
BLOCKS, LOOPS, DELAYED = all_kernels()
N_POINTS = 1000


def access(path, p, inputs, t, on):
    """Read what the C expression `path` reads, from Python values."""
    if path == "t":
        return t
    if path == "dist_on":
        return on
    m = re.fullmatch(r"(in|state)\[(\d+)\]", path)
    if m:
        return inputs[:, int(m.group(2))]
    m = re.fullmatch(r"p->(\w+)(?:\.(\w+))?((?:\[\d+\])*)", path)
    value = p[m.group(1)]
    if m.group(2):
        value = value[m.group(2)]
    idx = tuple(int(i) for i in re.findall(r"\[(\d+)\]", m.group(3)))
    return value[(Ellipsis, *idx)]


def random_inputs(rng, names, size):
    cols = []
    for name in names:
        if name.startswith("dist_on"):
            cols.append(rng.integers(0, 2, size).astype(float))
        elif name == "t":
            cols.append(rng.uniform(0, 30, size))
        elif "dot" in name or name.startswith(("what", "u", "tauhat", "z")):
            cols.append(rng.uniform(-3, 3, size))
        else:
            cols.append(rng.uniform(-np.pi, np.pi, size))
    return np.column_stack(cols)


def evaluate_sympy(kernel, p, inputs, t, on):
    """The kernel's SymPy outputs, lambdified once and evaluated over all points (p: records (n,))."""
    syms = sorted(set().union(*(sp.sympify(e).free_symbols for e in kernel.outputs)), key=str)
    f = sp.lambdify(syms, kernel.outputs, modules="numpy", cse=True)
    vals = [access(kernel.loads[s], p, inputs, t, on) for s in syms]
    out = f(*vals)
    return np.column_stack([np.broadcast_to(np.asarray(o, dtype=float), (inputs.shape[0],)) for o in out])


def assert_close(compiled, symbolic, name):
    scale = np.maximum(np.abs(symbolic).max(axis=1, keepdims=True), 1e-300)
    rel = np.abs(compiled - symbolic) / scale
    assert rel.max() <= 1e-12, f"{name}: max relative error {rel.max():.3g}"


@pytest.mark.parametrize("kernel", BLOCKS, ids=lambda k: k.name)
def test_block_kernel_equals_its_sympy_expression(kernel, rng):
    """1,000 random inputs, each with its own random parameter set, to 1e-12 of the output's scale."""
    inputs = random_inputs(rng, kernel.in_names, N_POINTS)
    params = np.array([random_params(rng) for _ in range(N_POINTS)])
    compiled = np.array([exogen.kernel(kernel.name, inputs[i], params[i]) for i in range(N_POINTS)])
    assert_close(compiled, evaluate_sympy(kernel, params, inputs, None, None), kernel.name)


@pytest.mark.parametrize("kernel", LOOPS, ids=lambda k: k.name)
def test_loop_kernel_equals_its_sympy_expression(kernel, rng):
    states = random_inputs(rng, kernel.in_names, N_POINTS)
    ts = rng.uniform(0, 30, N_POINTS)
    ons = rng.integers(0, 2, N_POINTS)
    params = np.array([random_params(rng) for _ in range(N_POINTS)])
    compiled = np.array([exogen.loop_kernel(kernel.name, ts[i], states[i], params[i], int(ons[i]))
                         for i in range(N_POINTS)])
    assert_close(compiled, evaluate_sympy(kernel, params, states, ts, ons.astype(float)), kernel.name)


@pytest.mark.parametrize("kernel", DELAYED, ids=lambda k: k.name)
def test_delayed_kernel_equals_its_sympy_expression(kernel, rng):
    n = len(kernel.in_names)
    states = random_inputs(rng, kernel.in_names, N_POINTS)
    qdel = rng.uniform(-np.pi, np.pi, (N_POINTS, 4))
    ts, ons = rng.uniform(0, 30, N_POINTS), rng.integers(0, 2, N_POINTS)
    params = np.array([random_params(rng) for _ in range(N_POINTS)])
    compiled = np.array([_core.delayed_kernel(kernel.name, ts[i], states[i], qdel[i], params[i], int(ons[i]))
                         for i in range(N_POINTS)])
    both = np.hstack([states, qdel])
    loads = {s: (f"state[{int(a[5:-1]) + n}]" if a.startswith("qdel[") else a) for s, a in kernel.loads.items()}
    shifted = type(kernel)(kernel.name, kernel.doc, kernel.signature, loads, kernel.outputs, kernel.out_names,
                           kernel.in_names)
    assert_close(compiled, evaluate_sympy(shifted, params, both, ts, ons.astype(float)), kernel.name)


def test_M_positive_definite_at_random_states(rng):
    for variant in ("lagrangian", "paper"):
        for _ in range(N_POINTS):
            p = random_params(rng)
            M = exogen.kernel(f"{variant}_M", rng.uniform(-np.pi, np.pi, 2), p).reshape(2, 2)
            assert M[0, 1] == M[1, 0]
            assert np.all(np.linalg.eigvalsh(M) > 0)


def test_kernel_results_are_never_a_shared_buffer(rng):
    p = random_params(rng)
    first = exogen.kernel("lagrangian_M", [0.1, 0.2], p)
    kept = first.copy()
    second = exogen.kernel("lagrangian_M", [1.0, -0.5], p)
    assert second is not first and np.array_equal(first, kept) and not np.array_equal(first, second)
    s1 = exogen.loop_kernel("rhs_hgo_do_lagrangian", 0.0, np.zeros(10), p, 0)
    kept = s1.copy()
    exogen.loop_kernel("rhs_hgo_do_lagrangian", 1.0, np.ones(10), p, 1)
    assert np.array_equal(s1, kept)


@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")
@pytest.mark.parametrize("source", sorted((ROOT / "generated").glob("*.c")), ids=lambda p: p.name)
def test_generated_c_compiles_strict_c99(source, tmp_path):
    cmd = ["gcc", "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-c", str(source),
           "-o", str(tmp_path / "k.o")]
    res = subprocess.run(cmd, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr


def test_sin_cos_computed_once_per_angle():
    """Each function calls sin and cos at most once per distinct argument (DESIGN: once per state vector)."""
    text = (ROOT / "generated" / "exo_closed_loop.c").read_text()
    for body in re.findall(r"\{\n(.*?)\n\}", text, re.S):
        calls = re.findall(r"\b(sin|cos)\(([^;]*?)\);", body)
        assert len(calls) == len(set(calls)), calls
        assert len(re.findall(r"\b(?:sin|cos)\(", body)) == len(calls)


def test_generated_files_say_they_are_generated():
    for f in (ROOT / "generated").iterdir():
        assert "GENERATED FILE" in f.read_text().splitlines()[0] + f.read_text()[:400], f.name
        assert "Do not edit" in f.read_text()[:400], f.name


def test_block_table_matches_generated_catalogue():
    assert set(_core.BLOCKS) == {k.name for k in BLOCKS}
    assert set(_core.MODES) == {k.name.split("_", 1)[1].rsplit("_", 1)[0] for k in LOOPS}


CHAIN_SPECS = load_models(ROOT / "models")
CHAIN_KERNELS = [(spec.name, k) for spec in CHAIN_SPECS for k in chain_kernels(spec.chain) if k.signature == "loop"]


@pytest.mark.parametrize("name, kernel", CHAIN_KERNELS, ids=lambda v: v if isinstance(v, str) else v.name)
def test_model_namespace_kernel_equals_its_sympy_expression(name, kernel, rng):
    """Every model's own kernels (exo3: qddot by the unrolled LDL^T), 1,000 random points, to 1e-12."""
    n = CHAIN_SPECS[[s.name for s in CHAIN_SPECS].index(name)].n
    dtype = _chain.params_dtype(name)
    states = random_inputs(rng, kernel.in_names, N_POINTS)
    ts, ons = rng.uniform(0, 30, N_POINTS), rng.integers(0, 2, N_POINTS)
    params = np.array([random_params(rng, dtype) for _ in range(N_POINTS)])
    compiled = np.array([_chain.loop_kernel(name, kernel.name, ts[i], states[i], params[i], int(ons[i]))
                         for i in range(N_POINTS)])
    assert compiled.shape[1] == len(kernel.outputs) and n >= 2
    assert_close(compiled, evaluate_sympy(kernel, params, states, ts, ons.astype(float)), f"{name}_{kernel.name}")


def test_model_namespace_table_matches_the_model_files():
    assert _chain.MODELS == tuple(s.name for s in CHAIN_SPECS)
    for spec in CHAIN_SPECS:
        info = _chain.CHAIN_MODELS[spec.name]
        assert info["n"] == spec.n and info["defaults"]["m"] == list(spec.m)
        assert info["kernels"] == tuple(k.name for k in chain_kernels(spec.chain))
