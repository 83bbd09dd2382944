"""The seam as data: per model a plain-data table (NAME_meta.py) beside its C kernel table (emit_table.py).

The runtime (src/exogen) reads every layout fact from here: the state
layout of each mode, the recorded outputs, the parameter struct, the kernel
tables' order (the rows of NAME_table.c's arrays), and the derivation hash
that the compiled table must carry; no kernel name is ever built or parsed
at run time.
"""
import pprint

from .emit import GENERATED_BY
from .kernels import flat_layout, model_fields, param_fields
from .systems import LANE_MODES, MODES, angle_states, output_names, reference_layout, state_names


def meta(spec, digest, blocks, keys, loops, lanes, extra=None):
    """The plain-data description of one model's generated C (what NAME_meta.py holds)."""
    n = spec.n
    lane_keys = [k for k in keys if k.mode in LANE_MODES]
    return {
        "name": spec.name, "hash": digest, "description": spec.description, "n": n,
        "links": list(spec.link_names), "joints": list(spec.joint_names), "variants": list(spec.variants),
        "defaults": {"m": list(spec.m), "l": list(spec.l), "d": list(spec.d),
                     "d_perp": list(spec.d_perp), "I": list(spec.I), "g": spec.g,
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
        "symbols": symbols(spec, loops),
        **(extra or {}),
    }


def symbols(spec, loops):
    """The C names a build outside the runtime compiles against (exogen.fmu): each closed loop's kernel, its
    constants function (one for every loop) and their count's macro, in the "loops" order; the files of the
    scalar kernels and of each precision's controller (namespace, header, source), and the source the float one
    includes (copied with it, not compiled alone: NAME_controller_f32.c is NAME_controller.c with EXO_SINGLE)."""
    p = spec.prefix
    return {"params": f"{p}params",
            "loops": [[p + k.name, f"{p}constants", f"{p.upper()}CONSTANTS"] for k in loops],
            "headers": [f"{p}params.h", f"{p}kernels.h", f"{p}loops.h"], "sources": [f"{p}kernels.c", f"{p}constants.c"],
            "controller": {"double": [spec.name, f"{p}controller.h", f"{p}controller.c"],
                           "float": [f"{p}f32", f"{p}controller_f32.h", f"{p}controller_f32.c"]},
            "controller_includes": [f"{p}controller.c"]}


def meta_py(info):
    """NAME_meta.py: the model's table as a Python literal (imports nothing)."""
    return (f'"""GENERATED FILE: written by exogen\'s {GENERATED_BY}. Do not edit by hand.\n\n'
            f'Model {info["name"]}: layouts and kernel tables of generated/{info["name"]}_*.c, as plain data.\n"""\n'
            f"META = {pprint.pformat(info, width=110, sort_dicts=False)}\n")


def package_init():
    """generated/__init__.py: the package of the shipped models' generated files (it lists none: the runtime
    finds each model's NAME_meta.py)."""
    return (f'"""GENERATED FILE: written by exogen\'s {GENERATED_BY}. Do not edit by hand.\n\n'
            "The shipped models' generated C and metadata (NAME_meta.py, plain data), as package data.\n"
            '"""\n')
