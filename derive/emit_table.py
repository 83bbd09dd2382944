"""The seam as C: per model its kernel table (NAME_table.c, NAME_lanes_table.c) from template files.

The runtime reads every kernel, size and angle state of a model from these
tables (src/exogen/native/table.h), in the order of the model's metadata
(NAME_meta.py "blocks", "loops", "lanes"); no runtime code names a model or a
kernel. The derivation hash, stamped here and into the metadata, ties the
compiled table to the C it was compiled from.
"""
import hashlib
from pathlib import Path
from string import Template

from .emit import GENERATED_BY
from .embedded import param_fields
from .kernels import model_fields
from .systems import angle_states, state_names

TEMPLATES = Path(__file__).with_name("templates")


def _template(name):
    return Template((TEMPLATES / name).read_text())


def derivation_hash(files):
    """sha256 of a model's generated files {name: text} (its C and its symbolic form), in name order."""
    h = hashlib.sha256()
    for name in sorted(files):
        h.update(name.encode() + b"\0" + files[name].encode() + b"\0")
    return h.hexdigest()


def _fills(n, real):
    """The params shim's assignments, values in controller_meta's order: (per-joint lines, scalar lines, the
    index of Ts among the values)."""
    cast = f"({real})" if real == "float" else ""
    arrays, scalars, at, ts = [], [], 0, None
    for where, fields in (("q->model.", model_fields(n)), ("q->", param_fields(n))):
        for name, shape, _ in fields:
            if shape == "model":
                continue
            if shape is None:
                scalars.append(f"    {where}{name} = {cast}values[{at}];")
                ts = at if name == "Ts" else ts
                at += 1
            else:
                arrays.append(f"        {where}{name}[i] = {cast}values[{at} + i];")
                at += shape
    return arrays, scalars, ts


def _shims(spec):
    """Both precisions' controller shims (templates/shims.c)."""
    out = []
    for ns, real, suffix in ((spec.name, "double", "d"), (f"{spec.name}_f32", "float", "f")):
        arrays, scalars, ts = _fills(spec.n, real)
        out.append(_template("shims.c").substitute(
            NAME=spec.name, NS=ns, REAL=real, SUFFIX=suffix, JOINTS=spec.n, N_OBS=4 * spec.n, TS=ts,
            ARRAYS="\n".join(arrays), SCALARS="\n".join(scalars)))
    return "\n".join(out)


def table_c(spec, blocks, keys, loops, digest):
    """NAME_table.c: the model's scalar kernels, closed loops with their angle states, controller shims."""
    p = spec.prefix
    names, entries = {}, []           # one array per distinct list of angle states
    for key, loop in zip(keys, loops):
        rows = tuple(angle_states(state_names(key.mode, spec.n)))
        names.setdefault(rows, f"angles_{len(names)}")
        entries.append(f"    {{{p}{loop.name}, {p}constants, {len(rows)}, {names[rows]}}},")
    angles = [f"static const int {nm}[{max(len(rows), 1)}] = {{{', '.join(map(str, rows)) or '0'}}};"
              for rows, nm in names.items()]
    return _template("table.c").substitute(
        NAME=spec.name, SOURCE=f"{spec.name}.toml", GENERATED_BY=GENERATED_BY, HASH=digest, JOINTS=spec.n,
        SHIMS=_shims(spec), N_BLOCKS=len(blocks), BLOCKS="\n".join(f"    {p}{k.name}," for k in blocks),
        ANGLES="\n".join(angles), N_LOOPS=len(loops), LOOPS="\n".join(entries))


def lanes_table_c(spec, lanes, digest):
    """NAME_lanes_table.c: the model's lane kernels and the constants each reads."""
    p = spec.prefix
    return _template("lanes_table.c").substitute(
        NAME=spec.name, SOURCE=f"{spec.name}.toml", GENERATED_BY=GENERATED_BY, HASH=digest, N_LANES=len(lanes),
        LANES="\n".join(f"    {p}lanes_{k.name}," for k in lanes),
        CONSTS="\n".join(f"    {p}constants," for k in lanes))
