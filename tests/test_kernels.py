"""Generated C against the SymPy it came from (a printer check), the compiled closed loops against the
hand-written numpy reference (an independent check), compiler strictness, no shared buffers (issues 2, 12, 13)."""
import re
import shutil
import subprocess

import numpy as np
import pytest
import sympy as sp

import exogen
from derive.kernels import Delayed, Kernel, Param, UnknownSymbol
from exogen.sim import reference

from conftest import ROOT, catalogue, ideal, model_specs, random_params

N_POINTS = 1000
MODELS = [s.name for s in model_specs()]
BLOCK_CASES = [(name, i) for name in MODELS for i in range(len(exogen.model(name).meta["blocks"]))]
LOOP_CASES = [(name, i) for name in MODELS for i in range(len(exogen.model(name).meta["loops"]))]


def record_value(p, path):
    """The record member at a typed read's path (derive.kernels.Param: ("plant", "m", 0)), over records p (N,)."""
    value = p
    for x in (x for x in path if isinstance(x, str)):
        value = value[x]
    return value[(Ellipsis, *(x for x in path if not isinstance(x, str)))]


def access(read, p, inputs, t=None, on=None, trig=None, qdel=None, ref=None):
    """The values a kernel's typed input read (derive.kernels Arg, Param, Delayed) takes, from Python values
    (qdel: (N, 2n), NaN where a point has no delayed angles)."""
    if isinstance(read, Param):
        return record_value(p, read.path)
    if isinstance(read, Delayed):
        taylor = inputs[:, read.q.index] - record_value(p, read.r.path) * inputs[:, read.qdot.index]
        return taylor if qdel is None else np.where(np.isnan(qdel[:, read.slot]), taylor, qdel[:, read.slot])
    if read.index is None:
        return {"t": t, "dist_on": on}[read.array]
    return {"trig": trig, "ref": ref}.get(read.array, inputs)[:, read.index]


def random_inputs(rng, names, size):
    cols = []
    for name in names:
        if "dot" in name or name.startswith(("what", "u", "tau", "z", "xi")):
            cols.append(rng.uniform(-3, 3, size))
        else:
            cols.append(rng.uniform(-np.pi, np.pi, size))
    return np.column_stack(cols)


def reference_values(p, t):
    """The record's sine reference (section 6.1) at t: q_d per joint, then qdot_d, then qddot_d (the
    closed loops' ref input, generated meta "reference_layout")."""
    A, w, o = p["ref_amp"], p["ref_freq"], p["ref_offset"]
    s, c = np.sin(w * t[:, None]), np.cos(w * t[:, None])
    return np.hstack([A * s + o, A * w * c, -A * w**2 * s])


def loop_trig(states, angles):
    """A closed loop's trig input: sin, cos of each angle state (the meta's `angles` of the mode)."""
    w = states[:, angles]
    return np.stack([np.sin(w), np.cos(w)], axis=2).reshape(len(states), -1)


def evaluate_sympy(exprs, inputs_of, p, inputs, defs=(), **where):
    """SymPy expressions lambdified once and evaluated over all points (p: records (N,)); defs: the
    kernel's intermediate assignments [(symbol, expr)], each evaluated in turn (each reads earlier ones)."""
    values = {}

    def lambdified(es):
        syms = sorted(set().union(*(sp.sympify(e).free_symbols for e in es)), key=str)
        f = sp.lambdify(syms, es, modules="numpy", cse=True)
        return f(*[values[s] if s in values else access(inputs_of[s], p, inputs, **where) for s in syms])

    for sym, e in defs:
        values[sym] = np.broadcast_to(np.asarray(lambdified([e])[0], dtype=float), (inputs.shape[0],))
    out = lambdified(exprs)
    return np.column_stack([np.broadcast_to(np.asarray(o, dtype=float), (inputs.shape[0],)) for o in out])


def assert_close(compiled, expected, name, rtol=1e-12):
    scale = np.maximum(np.abs(expected).max(axis=1, keepdims=True), 1e-300)
    rel = np.abs(compiled - expected) / scale
    assert rel.max() <= rtol, f"{name}: max relative error {rel.max():.3g}"


def call_block(m, what, variant, x, p):
    """The public Model method of block `what` at its input vector x."""
    n = m.n
    if what == "c":
        return m.c(x[0::2], x[1::2], variant, p)
    if what == "qddot":
        return m.qddot(x[0:2 * n:2], x[1:2 * n:2], x[2 * n:], variant, p)
    if what == "linearize":
        return np.concatenate([a.ravel() for a in m.linearize(x[0:2 * n:2], x[1:2 * n:2], x[2 * n:], variant, p)])
    if what.endswith("_jacobian"):             # exogen.linearize's pieces (src/exogen/sim/jacobian.py)
        return m._block(what, variant, x, p, {})
    return getattr(m, what)(x, variant, p).ravel()


@pytest.mark.parametrize("name, index", BLOCK_CASES, ids=[f"{n}-{exogen.model(n).meta['blocks'][i]['variant']}_"
                                                           f"{exogen.model(n).meta['blocks'][i]['name']}"
                                                           for n, i in BLOCK_CASES])
def test_block_kernel_equals_its_sympy_expression(name, index, rng):
    """1,000 random inputs, each with its own random parameter set, to 1e-12 of the output's scale."""
    m, kernel = exogen.model(name), catalogue(name)[0][index]
    info = m.meta["blocks"][index]
    assert kernel.name == f"{info['variant']}_{info['name']}" and kernel.in_names == info["inputs"]
    inputs = random_inputs(rng, kernel.in_names, N_POINTS)
    params = np.array([random_params(rng, m.dtype) for _ in range(N_POINTS)])
    compiled = np.array([call_block(m, info["name"], info["variant"], inputs[i], params[i])
                         for i in range(N_POINTS)])
    expected = evaluate_sympy(kernel.outputs, kernel.inputs, params, inputs, kernel.defs)
    assert_close(compiled, expected, f"{name}_{kernel.name}")


@pytest.mark.parametrize("name, index", LOOP_CASES, ids=[f"{n}-{'_'.join(map(str, exogen.model(n).meta['loops'][i]))}"
                                                          for n, i in LOOP_CASES])
def test_loop_kernel_equals_its_sympy_expression(name, index, rng):
    """dx and the recorded outputs, with the Taylor delay (qdel NULL) and given delayed angles."""
    m = exogen.model(name)
    _, keys, loops, _ = catalogue(name)
    key, kernel = keys[index], loops[index]
    assert [key.mode, key.variant, key.extended] == m.meta["loops"][index]
    assert kernel.in_names == m.states(key.mode) and kernel.extra_names == m.outputs
    states = random_inputs(rng, kernel.in_names, N_POINTS)
    ts, ons = rng.uniform(0, 30, N_POINTS), rng.integers(0, 2, N_POINTS)
    params = np.array([random_params(rng, m.dtype) for _ in range(N_POINTS)])
    given = rng.integers(0, 2, N_POINTS).astype(bool)           # half the points with delayed angles
    qdel = np.where(given[:, None], rng.uniform(-np.pi, np.pi, (N_POINTS, 2 * m.n)), np.nan)
    dx, out = zip(*[m.closed_loop(key.mode, ts[i], states[i], params[i], bool(ons[i]), key.variant, key.extended,
                                  qdel[i].reshape(m.n, 2) if given[i] else None) for i in range(N_POINTS)])
    where = dict(t=ts, on=ons.astype(float), trig=loop_trig(states, m.meta["angles"][key.mode]),
                 ref=reference_values(params, ts), qdel=qdel)
    for got, exprs in ((dx, kernel.outputs), (out, kernel.extra)):
        assert_close(np.array(got), evaluate_sympy(exprs, kernel.inputs, params, states, kernel.defs, **where),
                     kernel.name)


def reference_state(rng, mode, n_points):
    """Random closed-loop states of exo2's `mode` (angles, rates, observer states)."""
    names = exogen.model("exo2").states(mode)
    return random_inputs(rng, names, n_points)


@pytest.mark.parametrize("extended", [False, True], ids=["ideal", "extended"])
@pytest.mark.parametrize("variant", ["lagrangian", "paper"])
@pytest.mark.parametrize("mode", exogen.model("exo2").meta["modes"])
def test_exo2_closed_loop_equals_the_numpy_reference(mode, variant, extended, rng):
    """The compiled loop against src/exogen/sim/reference.py (written by hand from the equations), at 1,000
    random states and records, to 1e-12 of each point's scale; with the Taylor delay in the kernel and
    with the same delayed angles q_i - r_ij qdot_i given as qdel."""
    m = exogen.model("exo2")
    states = reference_state(rng, mode, N_POINTS)
    ts, ons = rng.uniform(0, 30, N_POINTS), rng.integers(0, 2, N_POINTS)
    dx, out, ref_dx, ref_out = [], [], [], []
    for i in range(N_POINTS):
        p = random_params(rng)
        p = p if extended else ideal(p)
        qdel = None
        if i % 2:
            q, w = states[i, 0:4:2], states[i, 1:4:2]
            qdel = q[:, None] - p["r"] * w[:, None]
        a, b = m.closed_loop(mode, ts[i], states[i], p, bool(ons[i]), variant, extended, qdel)
        c, d = reference.closed_loop(mode, variant, ts[i], list(states[i]), reference.prepare(p), float(ons[i]))
        dx.append(a), out.append(b), ref_dx.append(c), ref_out.append(d)
    assert_close(np.array(dx), np.array(ref_dx, dtype=float), f"{mode}_{variant} dx")
    assert_close(np.array(out), np.array(ref_out, dtype=float), f"{mode}_{variant} outputs")


def test_extended_loop_differs_from_the_ideal_one_only_by_friction_and_limit(rng):
    """With friction and a hit limit the two plants differ; with neither they agree to rounding."""
    m = exogen.model("exo2")
    p = random_params(rng)
    p["friction_b"], p["tau_max"] = [0.3, 0.2], [1e-3, 1e-3]
    x = rng.uniform(-1, 1, 10)
    a = m.closed_loop("hgo_do", 1.0, x, p, True, extended=False)[0]
    b = m.closed_loop("hgo_do", 1.0, x, p, True, extended=True)[0]
    assert np.abs(a - b).max() > 1e-3
    q = ideal(p)
    a = m.closed_loop("hgo_do", 1.0, x, q, True, extended=False)[0]
    assert np.abs(a - m.closed_loop("hgo_do", 1.0, x, q, True, extended=True)[0]).max() <= 1e-12 * np.abs(a).max()


@pytest.mark.parametrize("name", MODELS)
def test_M_positive_definite_at_random_states(name, rng):
    m = exogen.model(name)
    for variant in m.variants:
        for _ in range(N_POINTS):
            M = m.M(rng.uniform(-np.pi, np.pi, m.n), variant, random_params(rng, m.dtype))
            assert np.array_equal(M, M.T)
            assert np.all(np.linalg.eigvalsh(M) > 0)


def test_kernel_results_are_never_a_shared_buffer(rng):
    m = exogen.model("exo2")
    p = random_params(rng)
    first = m.M([0.1, 0.2], params=p)
    kept = first.copy()
    second = m.M([1.0, -0.5], params=p)
    assert second is not first and np.array_equal(first, kept) and not np.array_equal(first, second)
    s1, o1 = m.closed_loop("hgo_do", 0.0, np.zeros(10), p)
    kept = s1.copy(), o1.copy()
    m.closed_loop("hgo_do", 1.0, np.ones(10), p, True)
    assert np.array_equal(s1, kept[0]) and np.array_equal(o1, kept[1])


@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")
@pytest.mark.parametrize("source", sorted((ROOT / "generated").glob("*.c")), ids=lambda p: p.name)
def test_generated_c_compiles_strict_c99(source, tmp_path):
    cmd = ["gcc", "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-I", str(ROOT / "src" / "exogen" / "native"),
           "-c", str(source), "-o", str(tmp_path / "k.o")]
    res = subprocess.run(cmd, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr


@pytest.mark.parametrize("source", sorted((ROOT / "generated").glob("*_kernels.c")), ids=lambda p: p.name)
def test_sin_cos_computed_once_per_angle(source):
    """Each function (the model kernels, the closed loops' bodies) calls sin and cos at most once per distinct
    argument (docs: once per state vector)."""
    text = source.read_text() + source.with_name(source.name.replace("_kernels.c", "_loops.h")).read_text()
    bodies = re.findall(r"\{\n(.*?)\n\}", text, re.S)
    assert len(bodies) >= 10
    for body in bodies:
        calls = re.findall(r"\b(sin|cos)\(([^;]*?)\);", body)
        assert len(calls) == len(set(calls)), calls
        assert len(re.findall(r"\b(?:sin|cos)\(", body)) == len(calls)


@pytest.mark.parametrize("source", sorted((ROOT / "generated").glob("*_loops.h")), ids=lambda p: p.name)
def test_closed_loops_call_no_sin_or_cos(source):
    """The closed loops (scalar and SIMD lanes, one body each) take every angle's sin and cos as an input, the
    reference as ref: none calls them."""
    text = source.read_text()
    functions = re.findall(r"\nEXO_LOOP\((\w+)\)\n\{(.*?)\n\}", text, re.S)
    assert len(functions) >= 7
    for fname, body in functions:
        assert not re.search(r"\b(?:sin|cos)\(", body), fname


@pytest.mark.parametrize("name", MODELS)
def test_lane_kernels_are_their_loops_on_the_loops_constants(name):
    """A lane kernel is its closed loop's body (NAME_loops.h) instantiated again: the loop's operation count,
    no read of the parameter record in any body, and only rows below the count of the model's constants
    (NAME_constants, one function for every loop, in NAME_constants.c, which the lanes' table names)."""
    prefix = exogen.models.meta(name)["name"] + "_"
    kernels_h = (ROOT / "generated" / f"{prefix}kernels.h").read_text()
    lanes_h = (ROOT / "generated" / f"{prefix}lanes.h").read_text()
    loops_h = (ROOT / "generated" / f"{prefix}loops.h").read_text()
    constants_c = (ROOT / "generated" / f"{prefix}constants.c").read_text()
    table_c = (ROOT / "generated" / f"{prefix}lanes_table.c").read_text()
    ops = dict(re.findall(r"\*   (\w+): (\d+) ops", kernels_h))
    count = int(re.search(rf"#define {prefix.upper()}CONSTANTS (\d+)", kernels_h).group(1))
    lanes = re.findall(r"\*   (\w+): (\d+) ops", lanes_h)
    assert len(lanes) == len(exogen.models.meta(name)["lanes"]) >= 5
    assert "p->" not in loops_h
    for lane, n_ops in lanes:
        loop = lane.replace(f"{prefix}lanes_", prefix, 1)
        assert n_ops == ops[loop], lane
        body_of = loop[len(prefix):].removesuffix("_x")        # an extended loop NAME_x: the body of NAME
        body = re.search(rf"EXO_LOOP\({body_of}\)\n\{{.*?\n\}}", loops_h, re.S).group(0)
        rows = [int(i) for i in re.findall(r"\bEXO_PC\((\d+)\)", body)]
        assert rows and max(rows) < count, lane
    assert constants_c.count(f"int {prefix}constants(") == 1
    assert table_c.count(f"{prefix}constants,") == len(lanes)


def test_a_symbol_that_is_no_input_is_refused_naming_it():
    """Generation-time check (as PyDy's C printer): every free symbol of a kernel is an input or an intermediate."""
    from derive.emit import CGenerator
    from derive.kernels import Arg
    x, y, w, stray = sp.symbols("x y w stray", real=True)
    good = Kernel("k", "a kernel", "block", {x: Arg("in", 0), y: Arg("in", 1)}, [x * w + y], ["o"], ["x", "y"],
                  defs=[(w, x + 1)])
    assert "out[0] = " in CGenerator("t_").function(good)[0]
    for k in (Kernel("k", "a kernel", "block", {x: Arg("in", 0)}, [x + stray], ["o"], ["x"]),
              Kernel("k", "a kernel", "block", {x: Arg("in", 0)}, [x], ["o"], ["x"], defs=[(w, stray * x)])):
        with pytest.raises(UnknownSymbol, match=r"^kernel k: an? \w+ reads stray, which is neither") as e:
            CGenerator("t_").function(k)
        assert "\n" not in str(e.value)


def test_generated_files_say_they_are_generated():
    for f in (ROOT / "generated").iterdir():
        if f.is_file():
            assert "GENERATED FILE" in f.read_text()[:400], f.name
            assert "Do not edit" in f.read_text()[:400], f.name


@pytest.mark.parametrize("name", MODELS)
def test_generated_tables_are_the_catalogue_of_the_model_file(name):
    """generated/NAME_meta.py lists exactly derive.systems.catalogue's kernels, in its order."""
    spec = next(s for s in model_specs() if s.name == name)
    blocks, keys, loops, lanes = catalogue(name)
    info = exogen.models.meta(name)
    assert [f"{b['variant']}_{b['name']}" for b in info["blocks"]] == [k.name for k in blocks]
    assert [tuple(k) for k in info["loops"]] == [(k.mode, k.variant, k.extended) for k in keys]
    lane_keys = [k for k in keys if k.mode in ("nominal", "do_full_state", "hgo_do", "do_full_state_momentum",
                                                   "hgo_do_momentum")]
    assert [tuple(k) for k in info["lanes"]] == [(k.mode, k.variant, k.extended) for k in lane_keys]
    assert len(lanes) == len(lane_keys)
    assert info["n"] == spec.n and info["defaults"]["m"] == list(spec.m) and info["variants"] == list(spec.variants)
    assert info["joints"] == list(spec.joint_names) and info["links"] == list(spec.link_names)


def test_models_table_is_the_model_files():
    assert exogen.models.names() == tuple(s.name for s in model_specs())
    assert {s.name: s.variants for s in model_specs()} == {"exo2": ("lagrangian", "paper"), "exo3": ("lagrangian",)}
