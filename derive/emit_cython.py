"""The seam as data: per model a plain-data table (NAME_meta.py) and one Cython table of kernel pointers.

The runtime (src/exogen) reads every layout fact from here: the state
layout of each mode, the recorded outputs, the parameter struct, the kernel
tables' order. `exo_models.pxi` declares every model's C and returns its
kernels by (model, index), the index being the row of the meta's tables, so
no kernel name is ever built or parsed at run time.
"""
import pprint

from .emit import GENERATED_BY, SIGNATURES
from .kernels import flat_layout, model_fields, param_fields
from .systems import LANE_MODES, MODES, angle_states, output_names, reference_layout, state_names


def _c_type(t):
    """A C argument type of emit.SIGNATURES as Cython declares it (no restrict)."""
    return t.replace("*restrict", "*")


#: the kernel ABI: C signatures as the Cython tables declare them, the kernels' from derive/emit.py SIGNATURES
ABI = {**{sig: ("void", ", ".join(_c_type(t) for _, t in args)) for sig, args in SIGNATURES.items()},
       "consts": ("int", "const void *, double *"),
       # the embedded controllers' type-erased shims (derive/emit_controller.py controller_pxi)
       "ctrl_params": ("int", "void *, const double *, int, int, int"),
       "ctrl_init": ("int", "void *, const void *, const double *"),
       "ctrl_step": ("int", "void *, const void *, const double *, const double *, const double *, const double *, "
                            "const double *, double *"),
       "ctrl_log": ("int", "const void *, double *"),
       "ctrl_set": ("int", "void *, const double *")}
#: the kernels' C arguments as the Cython declarations spell them ("in" is a Python keyword)
ARGS = {sig: ", ".join(_c_type(t) + ("" if t.endswith("*") else " ") + ("inp" if nm == "in" else nm) for nm, t in args)
        for sig, args in SIGNATURES.items()}


def meta(spec, index, blocks, keys, loops, lanes, extra=None):
    """The plain-data description of one model's generated C (what NAME_meta.py holds)."""
    n = spec.n
    lane_keys = [k for k in keys if k.mode in LANE_MODES]
    return {
        "name": spec.name, "index": index, "description": spec.description, "n": n,
        "links": list(spec.link_names), "joints": list(spec.joint_names), "variants": list(spec.variants),
        "defaults": {"m": list(spec.m), "l": list(spec.l), "d": list(spec.d), "I": list(spec.I), "g": spec.g,
                     "k": [list(r) for r in spec.k]},
        "model_fields": [list(f) for f in model_fields(n)],
        "param_fields": [list(f) for f in param_fields(n)],
        "n_params": len(flat_layout(n)),
        "modes": {m: state_names(m, n) for m in MODES},
        "angles": {m: angle_states(state_names(m, n)) for m in MODES},
        "outputs": output_names(n),
        "blocks": [{"variant": k.name.split("_", 1)[0], "name": k.name.split("_", 1)[1], "inputs": k.in_names,
                    "outputs": k.out_names, "doc": k.doc} for k in blocks],
        "loops": [[k.mode, k.variant, k.extended] for k in keys],
        "lanes": [[k.mode, k.variant, k.extended] for k in lane_keys],
        # the closed loops' `ref` input (3n doubles): q_d per joint, then qdot_d, then qddot_d
        "reference_layout": reference_layout(n),
        **(extra or {}),
    }


def meta_py(info):
    """NAME_meta.py: the model's table as a Python literal (imports nothing)."""
    return (f'"""GENERATED FILE: written by exogen\'s {GENERATED_BY}. Do not edit by hand.\n\n'
            f'Model {info["name"]}: layouts and kernel tables of generated/{info["name"]}_*.c, as plain data.\n"""\n'
            f"META = {pprint.pformat(info, width=110, sort_dicts=False)}\n")


def package_init(names):
    """generated/__init__.py: every model's META by name (exogen.generated.MODELS)."""
    lines = [f'"""GENERATED FILE: written by exogen\'s {GENERATED_BY}. Do not edit by hand.',
             "", "Every model file's generated metadata (models/*.toml), as plain data.", '"""']
    lines += [f"from .{name}_meta import META as _{name}" for name in names]
    lines += ["", "MODELS = {" + ", ".join(f"{name!r}: _{name}" for name in names) + "}", ""]
    return "\n".join(lines)


def _declarations(spec, blocks, loops, extra_pxi):
    p = spec.prefix
    out = [f'cdef extern from "{p}params.h" nogil:', f"    ctypedef struct {p}params:", "        pass", "",
           f'cdef extern from "{p}kernels.h" nogil:']
    out += [f"    void {p}{k.name}({ARGS['block']})" for k in blocks]
    out += [f"    void {p}{k.name}({ARGS['loop']})" for k in loops]
    out += [f"    int {p}{k.name}_constants(const void *params, double *c)" for k in loops]
    return out + ["", extra_pxi or ""]


def _lane_declarations(spec, lanes):
    p = spec.prefix
    out = [f'cdef extern from "{p}lanes.h" nogil:'] + [f"    void {p}lanes_{k.name}({ARGS['lanes']})" for k in lanes]
    out += ["", f'cdef extern from "{p}kernels.h" nogil:']         # the loops' constants, which the lanes take
    return out + [f"    int {p}{k.name}_constants(const void *params, double *c)" for k in lanes] + [""]


def _switch(fn, ret, models):
    """A dispatcher `cdef ret fn(int model, int index)` over models [(spec, [C names])]."""
    out = [f"cdef {ret} {fn}(int model, int index) noexcept nogil:"]
    for i, (spec, names) in enumerate(models):
        out.append(f"    {'if' if i == 0 else 'elif'} model == {i}:")
        for j, name in enumerate(names):
            out += [f"        {'if' if j == 0 else 'elif'} index == {j}:", f"            return {name}"]
    return out + ["    return NULL", ""]


def _angles(models):
    """`loop_angles(model, index, out)`: the angle states of each closed loop (their sin and cos, trig input)."""
    out = ["cdef int loop_angles(int model, int index, int *out) noexcept nogil:",
           "    \"\"\"The closed loop's angle state entries into out (at most EXO_MAX_ANGLES); their count, or -1.\"\"\""]
    for i, (spec, keys) in enumerate(models):
        out.append(f"    {'if' if i == 0 else 'elif'} model == {i}:")
        for j, key in enumerate(keys):
            rows = angle_states(state_names(key.mode, spec.n))
            out += [f"        {'if' if j == 0 else 'elif'} index == {j}:"]
            out += [f"            out[{a}] = {r}" for a, r in enumerate(rows)] + [f"            return {len(rows)}"]
    return out + ["    return -1", ""]


def _head(what, sigs):
    out = [f"# GENERATED FILE: written by exogen's {GENERATED_BY}. Do not edit by hand.",
           f"# {what}: by (model, index), the rows of generated/NAME_meta.py's tables.", ""]
    return out + [f"ctypedef {ABI[s][0]} (*{s}_fn)({ABI[s][1]}) noexcept nogil" for s in sigs] + [""]


def _controllers(specs):
    """Dispatchers of the embedded controllers by (model, precision: 0 double, 1 float)."""
    out = ["cdef size_t ctrl_size(int model, int index) noexcept nogil:",
           "    \"\"\"index 0, 1: the double build's params and state structs; 2, 3: the float build's.\"\"\""]
    for i, spec in enumerate(specs):
        out.append(f"    {'if' if i == 0 else 'elif'} model == {i}:")
        for j, (ns, what) in enumerate([(ns, w) for ns in (spec.name, f"{spec.name}_f32")
                                        for w in ("controller_params", "controller")]):
            out += [f"        {'if' if j == 0 else 'elif'} index == {j}:", f"            return sizeof({ns}_{what})"]
    out += ["    return 0", ""]
    for verb, fn in (("params", "ctrl_params"), ("init", "ctrl_init"), ("reset", "ctrl_init"),
                     ("step", "ctrl_step"), ("log", "ctrl_log"), ("set_observer", "ctrl_set")):
        out += _switch(f"ctrl_{verb}_pointer", f"{fn}_fn",
                       [(s, [f"{s.name}_ctrl_{verb}_d", f"{s.name}_ctrl_{verb}_f"]) for s in specs])
    return out


def models_pxi(models):
    """exo_models.pxi (scalar kernels, for exogen._native) and exo_lanes.pxi (lane kernels, exogen._lanes_*).

    models: [(spec, blocks, loops, lanes, extra_pxi, keys)] in META index order.
    """
    out = _head("Every model's kernels", ("block", "loop", "consts", "ctrl_params", "ctrl_init", "ctrl_step",
                                          "ctrl_log", "ctrl_set"))
    for spec, blocks, loops, _, extra_pxi, _ in models:
        out += _declarations(spec, blocks, loops, extra_pxi)
    out += [f"N_MODELS = {len(models)}", "", "cdef size_t params_size(int model) noexcept nogil:"]
    out += [f"    if model == {i}:\n        return sizeof({m[0].prefix}params)" for i, m in enumerate(models)]
    out += ["    return 0", "", "cdef int model_joints(int model) noexcept nogil:"]
    out += [f"    if model == {i}:\n        return {m[0].n}" for i, m in enumerate(models)]
    out += ["    return 0", ""]
    out += _switch("block_pointer", "block_fn", [(m[0], [m[0].prefix + k.name for k in m[1]]) for m in models])
    out += _switch("loop_pointer", "loop_fn", [(m[0], [m[0].prefix + k.name for k in m[2]]) for m in models])
    out += _switch("consts_pointer", "consts_fn", [(m[0], [f"{m[0].prefix}{k.name}_constants" for k in m[2]])
                                                   for m in models])
    out += _angles([(m[0], m[5]) for m in models])
    out += _controllers([m[0] for m in models])
    lanes = _head("Every model's lane kernels and their constants", ("lanes", "consts"))
    for spec, _, _, kernels, _, _ in models:
        lanes += _lane_declarations(spec, kernels)
    lanes += _switch("lanes_pointer", "lanes_fn", [(m[0], [f"{m[0].prefix}lanes_{k.name}" for k in m[3]])
                                                  for m in models])
    lanes += _switch("lanes_consts_pointer", "consts_fn", [(m[0], [f"{m[0].prefix}{k.name}_constants"
                                                                   for k in m[3]]) for m in models])
    return "\n".join(out), "\n".join(lanes)
