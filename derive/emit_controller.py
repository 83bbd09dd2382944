"""Embedded C backend: a firmware-ready sampled-data controller per model file.

Plain C99 for a controller board: no allocation, no globals, no I/O, nothing
from libc but sin and cos (sinf and cosf in single precision). The kernels of
derive/embedded.py (HGO eq. 27, DO eq. 12, flatness law eq. 18-19, 28-29) are
printed by the C99 backend once, in neither precision (ctrl_real, CTRL_R(1.0),
CTRL_SIN); the sample step around them (zero-order hold, RK4 or forward Euler
over one sample period, the law: flatness or the state feedback tau = u_eq -
K (x - x_eq) of docs/state-feedback.md, the actuator limit, the finiteness
checks) is the
hand-written C of templates/controller.c, filled with them by plain
substitution. One source NAME_controller.c builds either precision: double, or
float with EXO_SINGLE (NAME_controller_f32.c defines it and includes the
source); a header per precision (templates/controller.h).

controller_files(spec) gives the files of a model, controller_meta(spec) the
layouts a runtime needs (its type-erased shims: derive/emit_table.py).
"""
import textwrap
from pathlib import Path
from string import Template

from .emit import CGenerator, _Printer, banner, c_comment
from .embedded import CONFIGS, STATUS, controller_kernels, param_fields
from .kernels import model_fields

TEMPLATES = Path(__file__).with_name("templates")


def namespaces(spec):
    """[(namespace, header stem, C floating type)] of the double and the float build."""
    return [(spec.name, f"{spec.name}_controller", "double"),
            (f"{spec.name}_f32", f"{spec.name}_controller_f32", "float")]


def template(name):
    """derive/templates/NAME as a string.Template."""
    return Template((TEMPLATES / name).read_text())


class _NeutralPrinter(_Printer):
    """The C99 printer with literals of neither precision: CTRL_R(1.0), 1.0F where EXO_SINGLE is defined
    (templates/controller.c); sin and cos print as CTRL_SIN, CTRL_COS (the generator's user_functions)."""

    def _print_Float(self, flt):
        return f"CTRL_R({super()._print_Float(flt)})"

    def _print_Rational(self, expr):
        return f"CTRL_R({int(expr.p)}.0)/CTRL_R({int(expr.q)}.0)"


def _copy_function(name, doc, m):
    # straight-line: a copy loop may be compiled to a memcpy call, which the board's code must not need
    body = "".join(f"    dst[{i}] = src[{i}];\n" for i in range(m))
    return (f"/* {doc} (straight-line: no library copy) */\n"
            f"static void ctrl_{name}(ctrl_real *dst, const ctrl_real *src)\n{{\n{body}}}\n")


def _reset_body(n):
    lines = [f"    c->s[{2 * i}] = q[{i}];\n    c->s[{2 * i + 1}] = 0;\n" for i in range(n)]
    lines += [f"    c->s[{i}] = 0;\n" for i in range(2 * n, 4 * n)]
    lines += [f"    c->{a}[{i}] = 0;\n" for a in ("tau", "tauhat", "tauhat_d") for i in range(n)]
    return "".join(lines)


def _literal(x, real):
    """A model file's number as a C literal of type real (F for float: no conversion warning)."""
    return repr(float(x)) + ("F" if real == "float" else "")


class SpecControllerGenerator(CGenerator):
    """Prints one model's controller: its kernels once, in neither precision (templates/controller.c), and
    a header per precision (templates/controller.h)."""

    def __init__(self):
        super().__init__(prefix="ctrl_", real_type="ctrl_real")
        self.settings["user_functions"] = {"sin": "CTRL_SIN", "cos": "CTRL_COS"}
        self.printer = _NeutralPrinter(self.settings)
        r, cr, P = "ctrl_real *", "const ctrl_real *", ("p", "const ctrl_params *")
        self.SIGNATURES = {**CGenerator.SIGNATURES,
                           "obs": [("s", cr), ("qm", cr), ("wm", cr), ("u", cr), P, ("out", r)],
                           "est": [("x", cr), ("z", cr), P, ("out", r)],
                           "flat": [("x", cr), ("tauhat", cr), ("qd", cr), ("qd_dot", cr), ("qd_ddot", cr), P,
                                    ("out", r)]}

    def _doc(self, k):
        reads = textwrap.wrap(c_comment(", ".join(k.in_names)), 100)
        outs = textwrap.wrap(c_comment(", ".join(k.out_names)), 100)
        return (f"/* {c_comment(k.doc)}\n *   reads: " + "\n *          ".join(reads) +
                f"\n *   out[{k.n_out}]: " + "\n *          ".join(outs) + "\n */\n")

    @staticmethod
    def _members(ns, fields):
        out = ""
        for name, shape, doc in fields:
            kind = f"{ns}_controller_model" if shape == "model" else f"{ns}_real"
            dims = "" if shape in (None, "model") else f"[{shape}]"
            out += f"    {kind} {name}{dims};  /* {c_comment(doc)} */\n"
        return out

    @staticmethod
    def _what(spec, precision):
        return c_comment(f"Embedded sampled-data controller of model {spec.name} ({spec.description}), "
                         f"{precision}: HGO (27), DO (12), flatness law (18-19, 28-29) or state feedback; "
                         f"models/{spec.name}.toml.")

    def header(self, spec, ns, real):
        """NAME_controller.h (double) or NAME_controller_f32.h (float): the declarations of one precision."""
        NS, n = ns.upper(), spec.n
        joints = ", ".join(f"q{i + 1} {c_comment(j)} ({c_comment(lk)})"
                           for i, (j, lk) in enumerate(zip(spec.joint_names, spec.link_names)))
        values = [spec.m, spec.l, spec.d, spec.d_perp, spec.I]
        init = "{" + ", ".join("{" + ", ".join(_literal(x, real) for x in v) + "}" for v in values)
        return template("controller.h").substitute(
            BANNER=banner(self._what(spec, "single precision" if real == "float" else "double precision")),
            ns=ns, NS=NS, REAL=real, N=n, N_OBS=4 * n, JOINTS=joints, SOURCE=f"models/{spec.name}.toml",
            CONFIGS=", ".join(f"{NS}_CTRL_{c} = {i}" for i, c in enumerate(CONFIGS)),
            STATUS=", ".join(f"{NS}_{k} = {v}" for k, v in STATUS.items()),
            MODEL=self._members(ns, model_fields(n)), PARAMS=self._members(ns, param_fields(n)),
            MODEL_VALUES=f"{init}, {_literal(spec.g, real)}}}")

    def source(self, spec, kernels):
        """NAME_controller.c, both precisions, and NAME_controller_f32.c, its float build."""
        parts = []
        for k in kernels:
            text, _ = self.function(k)
            parts.append(text.replace(f"void {self.prefix}", f"static void {self.prefix}", 1))
        n = spec.n
        copies = (_copy_function("copy_obs", "dst = src, the observer state", 4 * n) + "\n" +
                  _copy_function("copy_joints", "dst = src, one value per joint", n))
        what = self._what(spec, "double precision, or single with EXO_SINGLE")
        ns = spec.name
        return {f"{ns}_controller.c": template("controller.c").substitute(
                    BANNER=banner(what), ns=ns, NS=ns.upper(), KERNELS="\n".join(parts), COPIES=copies,
                    RESET=_reset_body(n)),
                f"{ns}_controller_f32.c": template("controller_f32.c").substitute(
                    BANNER=banner(self._what(spec, "single precision")), ns=ns)}


def controller_files(spec):
    """{file name: text}: NAME_controller.c (both precisions: EXO_SINGLE selects float), its float build
    NAME_controller_f32.c, and the headers NAME_controller.h (double) and NAME_controller_f32.h (float)."""
    gen = SpecControllerGenerator()
    out = gen.source(spec, controller_kernels(spec))
    for ns, stem, real in namespaces(spec):
        out[f"{stem}.h"] = gen.header(spec, ns, real)
    return out


def controller_meta(spec):
    """Layouts of a model's controller for a runtime: observer size, the shims' values order, enums."""
    n = spec.n
    values = [(name, 1 if shape is None else shape) for name, shape, _ in model_fields(n)]
    values += [(name, 1 if shape is None else shape) for name, shape, _ in param_fields(n) if shape != "model"]
    return {"n": n, "n_obs": 4 * n, "param_values": values, "configs": list(CONFIGS),
            "methods": ["RK4", "EULER"], "observers": ["HGO", "FILTERED_HGO"], "status": dict(STATUS),
            "log": [("s", 4 * n), ("tauhat", n), ("tauhat_d", n), ("tau", n)],
            "namespaces": {real: ns for ns, _, real in namespaces(spec)}}
