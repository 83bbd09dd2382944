"""Cython backend: declarations of the generated C and a table of its kernels.

Writes a .pxi that src/exogen/_core.pyx includes, so the wrapper never lists
kernels by hand: adding a kernel to derive/kernels.py is enough.
"""
from .kernels import angle_states

GENERATED_BY = "derive/ (python -m derive, `make derive`)"

SIG = {"delayed": "double t, const double *state, const exo_params *p, int dist_on, const double *qdel, "
                  "double *out",
       "lanes": "double t, const double *state, const double *p, const double *dist_on, const double *trig, "
                "double *out",
       "block": "const double *inp, const exo_params *p, double *out",
       "loop": "double t, const double *state, const exo_params *p, int dist_on, double *out",
       "loopref": "double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out",
       "trig": "double t, const exo_params *p, double *out"}


class CythonGenerator:
    """Prints the Cython declarations for the kernels the C backend emitted."""

    def __init__(self, prefix="exo_"):
        self.prefix = prefix

    def _struct(self, name, fields):
        lines = [f"    ctypedef struct {self.prefix}{name}:"]
        for fname, shape, _ in fields:
            if isinstance(shape, str):
                lines.append(f"        {self.prefix}{shape} {fname}")
            else:
                dims = "" if shape is None else "".join(
                    f"[{d}]" for d in (shape if isinstance(shape, tuple) else (shape,)))
                lines.append(f"        double {fname}{dims}")
        return "\n".join(lines)

    @staticmethod
    def _layout(fields):
        out = []
        for fname, shape, doc in fields:
            out.append(f"    ({fname!r}, {shape!r}, {doc!r}),")
        return "\n".join(out)

    def pxi(self, model_fields, param_fields, modules, modes):
        """modules: [(header stem, kernels)]; modes: {mode: state size}."""
        p = self.prefix
        out = [f"# GENERATED FILE: written by exogen's {GENERATED_BY}. Do not edit by hand.",
               "# Cython declarations of the generated C kernels, included by src/exogen/_core.pyx.", "",
               f'cdef extern from "{p}params.h" nogil:',
               self._struct("model", model_fields), self._struct("params", param_fields), ""]
        for stem, kernels in modules:
            out.append(f'cdef extern from "{stem}.h" nogil:')
            out += [f"    void {p}{k.name}({SIG[k.signature]})" for k in kernels]
            out.append("")
        out += ["ctypedef void (*delayed_fn)(double, const double *, const exo_params *, int, const double *, "
                "double *) noexcept nogil",
                "ctypedef void (*block_fn)(const double *, const exo_params *, double *) noexcept nogil",
                "ctypedef void (*loop_fn)(double, const double *, const exo_params *, int, double *) noexcept nogil",
                "ctypedef void (*loopref_fn)(double, const double *, const exo_params *, int, const double *, "
                "double *) noexcept nogil",
                "", "MODEL_FIELDS = [", self._layout(model_fields), "]",
                "PARAM_FIELDS = [", self._layout(param_fields), "]", "",
                "#: block kernels: name -> (input names, output names, doc)", "BLOCKS = {"]
        blocks = [k for _, ks in modules for k in ks if k.signature == "block"]
        loops = [k for _, ks in modules for k in ks if k.signature == "loop"]
        delayed = [k for _, ks in modules for k in ks if k.signature == "delayed"]
        staged = [k for _, ks in modules for k in ks if k.signature == "loopref"]
        n_trig = [len(k.outputs) for _, ks in modules for k in ks if k.signature == "trig"]
        out += [f"    {k.name!r}: ({tuple(k.in_names)!r}, {tuple(k.out_names)!r}, {k.doc!r})," for k in blocks]
        out += ["}", "", "#: closed loops: mode -> state names", "MODES = {"]
        rhs = {k.name.split("_", 1)[1].rsplit("_", 1)[0]: k for k in loops if k.name.startswith("rhs_")}
        out += [f"    {m!r}: {tuple(rhs[m].in_names)!r}," for m in modes]
        n_state = len(loops[0].in_names)
        out += ["}", f"OUTPUT_NAMES = {tuple(loops[1].out_names[n_state:])!r}", "",
                "cdef block_fn block_pointer(str name):"]
        out += [f"    if name == {k.name!r}:\n        return {p}{k.name}" for k in blocks]
        out += ["    return NULL", "", "cdef loop_fn loop_pointer(str name):"]
        out += [f"    if name == {k.name!r}:\n        return {p}{k.name}" for k in loops]
        out += ["    return NULL", "", "cdef loopref_fn loopref_pointer(str name):",
                "    \"\"\"NAME_ref: the loop kernel NAME with the reference's sin and cos as an input (reference_trig).\"\"\""]
        out += [f"    if name == {k.name!r}:\n        return {p}{k.name}" for k in staged]
        out += ["    return NULL", "", f"N_TRIG = {n_trig[0]}", "", "cdef delayed_fn delayed_pointer(str name):"]
        out += [f"    if name == {k.name!r}:\n        return {p}{k.name}" for k in delayed]
        out += ["    return NULL", ""]
        return "\n".join(out)

    def lanes_pxi(self, loops):
        """Declarations of the structure-of-arrays loop kernels, included by src/exogen/_lanes.pyx."""
        p = self.prefix
        out = [f"# GENERATED FILE: written by exogen's {GENERATED_BY}. Do not edit by hand.",
               "# Cython declarations of the structure-of-arrays kernels, included by src/exogen/_lanes.pyx.", "",
               'cdef extern from "exo_lanes.h" nogil:', "    int EXO_LANES"]
        out += [f"    void {p}lanes_{k.name}({SIG['lanes']})" for k in loops]
        out += ["", "ctypedef void (*lanes_fn)(double, const double *, const double *, const double *, const double *, "
                "double *) noexcept nogil", "", "cdef lanes_fn lanes_pointer(str name):"]
        out += [f"    if name == {k.name!r}:\n        return {p}lanes_{k.name}" for k in loops]
        out += ["    return NULL", "", "#: the reference's sin and cos at the head of a lane kernel's trig input",
                f"N_REF_TRIG = {len(loops[0].outputs)}",
                "#: mode -> the state entries that are angles: their sin and cos follow in trig",
                "LANE_ANGLES = {"]
        rhs = {k.name.split("_", 1)[1].rsplit("_", 1)[0]: k for k in loops if k.name.startswith("rhs_")}
        out += [f"    {m!r}: {tuple(angle_states(k.in_names))!r}," for m, k in rhs.items()]
        out += ["}", ""]
        return "\n".join(out)

    def controller_pxi(self):
        """Declarations of the embedded controller in both precisions, included by src/exogen/_core.pyx."""
        from .embedded import MODEL_FIELDS, N, N_OBS, PARAM_FIELDS
        out = [f"# GENERATED FILE: written by exogen's {GENERATED_BY}. Do not edit by hand.",
               "# Cython declarations of the embedded controller (double: exo_, float: exof_).", ""]
        for ns, stem, real in (("exo", "exo_controller", "double"), ("exof", "exo_controller_f32", "float")):
            out += [f'cdef extern from "{stem}.h" nogil:', f"    ctypedef {real} {ns}_real",
                    f"    ctypedef struct {ns}_controller_model:"]
            out += [f"        {ns}_real {n}{'' if s is None else f'[{s}]'}" for n, s, _ in MODEL_FIELDS]
            out += [f"    ctypedef struct {ns}_controller_params:"]
            out += [f"        {ns}_controller_model {n}" if s == "model" else
                    f"        {ns}_real {n}{'' if s is None else f'[{s}]'}" for n, s, _ in PARAM_FIELDS]
            out += ["        int config", "        int method", "        int observer",
                    f"    ctypedef struct {ns}_controller:",
                    f"        {ns}_real s[{N_OBS}]", f"        {ns}_real tau[{N}]", f"        {ns}_real tauhat[{N}]",
                    f"        {ns}_real tauhat_d[{N}]", "        long k",
                    f"    void {ns}_controller_init({ns}_controller *c, const {ns}_controller_params *p, "
                    f"const {ns}_real *q0)",
                    f"    void {ns}_controller_step({ns}_controller *c, const {ns}_controller_params *p, {ns}_real t, "
                    f"const {ns}_real *q_meas, const {ns}_real *qdot_meas, {ns}_real *tau_out)", ""]
        return "\n".join(out)


def chains_pxi(models):
    """Declarations and tables of every model's own namespace, included by src/exogen/_chain.pyx.

    models: [(ModelSpec, model_fields, param_fields, modes {mode: state names}, output names, kernels)].
    chain_call(model, kernel, ...) dispatches to the kernel by index, with the
    parameter record cast to the model's struct, so one RK4 loop serves all;
    it takes the arguments of every signature (loop, loopref, trig) and passes
    each kernel those it has.
    """
    args = {"loop": "t, state, <const {p}params *>p, dist_on, out",
            "loopref": "t, state, <const {p}params *>p, dist_on, trig, out",
            "trig": "t, <const {p}params *>p, out"}
    out = [f"# GENERATED FILE: written by exogen's {GENERATED_BY}. Do not edit by hand.",
           "# Cython declarations of every model's namespace (models/*.toml), included by src/exogen/_chain.pyx.", ""]
    for spec, mfields, pfields, _, _, kernels in models:
        gen = CythonGenerator(spec.prefix)
        p = spec.prefix
        out += [f'cdef extern from "{p}params.h" nogil:', gen._struct("model", mfields), gen._struct("params", pfields),
                "", f'cdef extern from "{p}closed_loop.h" nogil:']
        out += [f"    void {p}{k.name}({SIG[k.signature].replace('exo_params', p + 'params')})" for k in kernels]
        out.append("")
    out += ["#: model name -> what its namespace holds: joints, defaults (the model file's numbers), layouts",
            "CHAIN_MODELS = {"]
    for spec, mfields, pfields, modes, outputs, kernels in models:
        defaults = {"m": list(spec.m), "l": list(spec.l), "d": list(spec.d), "I": list(spec.I), "g": spec.g,
                    "k": [list(r) for r in spec.k]}
        out += [f"    {spec.name!r}: {{",
                f"        'n': {spec.n!r}, 'description': {spec.description!r},",
                f"        'links': {spec.link_names!r}, 'joints': {spec.joint_names!r},",
                f"        'defaults': {defaults!r},",
                "        'model_fields': [", CythonGenerator._layout(mfields).replace("    (", "            ("), "        ],",
                "        'param_fields': [", CythonGenerator._layout(pfields).replace("    (", "            ("), "        ],",
                f"        'modes': {{{', '.join(f'{m!r}: {tuple(v)!r}' for m, v in modes.items())}}},",
                f"        'outputs': {tuple(outputs)!r},",
                f"        'kernels': {tuple(k.name for k in kernels)!r},",
                "    },"]
    out += ["}", "", "cdef size_t chain_params_size(int model) noexcept nogil:"]
    for i, (spec, *_rest) in enumerate(models):
        out += [f"    if model == {i}:", f"        return sizeof({spec.prefix}params)"]
    out += ["    return 0", "",
            "cdef int chain_call(int model, int kernel, double t, const double *state, const void *p, int dist_on,",
            "                    const double *trig, double *out) noexcept nogil:",
            "    \"\"\"Kernel number `kernel` of model number `model` (CHAIN_MODELS order); -1 if there is none.\"\"\""]
    for i, (spec, *_rest, kernels) in enumerate(models):
        out.append(f"    {'if' if i == 0 else 'elif'} model == {i}:")
        for j, k in enumerate(kernels):
            out += [f"        {'if' if j == 0 else 'elif'} kernel == {j}:",
                    f"            {spec.prefix}{k.name}({args[k.signature].format(p=spec.prefix)})"]
        out += ["        else:", "            return -1"]
    out += ["    else:", "        return -1", "    return 0", ""]
    return "\n".join(out)
