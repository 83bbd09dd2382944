"""Every model, shipped or loaded by path: the registry, parameter records and `exogen.model(NAME or PATH)`.

A model is data: its metadata (NAME_meta.py, plain data that derive/ writes)
and its compiled kernel table (exogen.models.build). The shipped models' metadata is
exogen.generated's, their libraries were compiled with the wheel into
exogen/_built/; a model file by path is derived and compiled on first use
into the user's cache (exogen.models.cache). Both load the same way, and a library
whose derivation hash is not its metadata's is refused. The Model's methods
evaluate the compiled C (exogen._native) on numpy arrays:

    m = exogen.model("exo3")                     # or exogen.model("path/to/leg.toml")
    m.n, m.joints, m.links
    m.M(q), m.c(q, qdot), m.G(q), m.J(q), m.foot(q), m.qddot(q, qdot, tau)
    m.linearize(q, qdot, tau) -> (A, B), m.to_control(q, qdot, tau) (python-control)
    m.inverse_dynamics(q, qdot, qddot), m.energy(q, qdot) -> (T, V), m.positions(q) -> (joints, coms)

Parameters default to the model file's numbers; m=, l=, d=, d_perp=, I=, g=
override them by keyword (a number for every joint, or one per joint).
"""
import functools
import importlib
import os
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from . import cache, kinematics
from ..bounds import allowed, outside
from ..errors import ModelError  # noqa: F401  (models.ModelError)
from ..safety import is_path
from .build import BuildError, library, load_kernels, load_lanes
from .cache import read_literal
from .record import check_values

LINK_KEYS = ("m", "l", "d", "d_perp", "I", "g")
BUILT = Path(__file__).resolve().parents[1] / "_built"       # the shipped models' libraries (setup.py)
REBUILD = "rebuild exogen (`make install` in a clone, or pip install it again)"


def native(name="_native"):
    """The compiled runtime (exogen._native), imported on first use: reading models and scenarios loads no
    compiled code (the SIMD lanes: exogen.models.lanes.module())."""
    return importlib.import_module(f"exogen.{name}")


def optional(module: str, extra: str) -> Any:
    """An optional dependency, imported on first use, or ImportError naming the extra that installs it."""
    try:
        return importlib.import_module(module)
    except ImportError:
        raise ImportError(f"{module} is not installed: pip install 'exogen[{extra}]'") from None


def shown(value, width=60):
    """A user's value for a one-line message: its repr on one line, cut to `width` characters."""
    text = " ".join(repr(value).split())
    return text if len(text) <= width else text[:width - 3] + "..."


def _generated():
    return resources.files("exogen.generated")


def names():
    """The shipped models (every exogen.generated NAME_meta.py), sorted."""
    return tuple(sorted(p.name[:-len("_meta.py")] for p in _generated().iterdir() if p.name.endswith("_meta.py")))


def resolve(name, folder=None) -> str:
    """The model's id: a shipped model's name, or a model file's absolute path (relative to `folder`, default
    the current folder); ModelError (one line) for neither."""
    if is_path(name):
        path = Path(folder or os.getcwd()) / os.fspath(name)
        if not path.is_file():
            raise ModelError(f"{path}: {'not a regular file' if path.exists() else 'no such model file'}; "
                             f"a model file is a .toml file (or a shipped name: {', '.join(names())})")
        return str(path.resolve())
    if not isinstance(name, str) or name not in names():
        raise ModelError(f"no model {shown(name)}; shipped: {', '.join(names())}, or a model file's path "
                         f"(a .toml suffix or a path separator)")
    return name


def meta(name):
    """The metadata of model `name` (a shipped name or a model file's path): its NAME_meta.py."""
    return model(name).meta


def params_dtype(name):
    """numpy structured dtype laid out exactly as the C struct NAME_params (doubles only)."""
    return model(name).dtype


def _dtype(info):
    """The parameter record's dtype from the metadata's fields, checked against its size."""
    link = np.dtype([(f, np.float64) if s is None else (f, np.float64, s) for f, s, _ in info["model_fields"]])
    fields = [(f, link) if isinstance(s, str) else (f, np.float64) if s is None else (f, np.float64, tuple(s)
              if isinstance(s, list) else s) for f, s, _ in info["param_fields"]]
    dt = np.dtype(fields)
    if dt.itemsize != 8 * info["n_params"]:
        raise ModelError(f"{info['name']}_params: {dt.itemsize} bytes in numpy, {8 * info['n_params']} generated")
    return dt


def as_array(value, what):
    """value as a float64 array of any shape, or TypeError/ValueError naming `what` (never OverflowError)."""
    try:
        return np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise TypeError(f"{what}: expected numbers, got {type(value).__name__}") from None
    except OverflowError:
        raise ValueError(f"{what}: a number too large for a float") from None


def as_vector(value, size, what, finite=True):
    """A float64 vector of `size` entries (a number stands for all of them), finite unless finite=False,
    or ValueError/TypeError naming `what`."""
    if isinstance(value, (bool, np.bool_)) or value is None:
        raise TypeError(f"{what}: expected {size} numbers, got {shown(value)}")
    try:
        arr = np.array(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise TypeError(f"{what}: expected {size} numbers, got {type(value).__name__}") from None
    except OverflowError:
        raise ValueError(f"{what}: a number too large for a float") from None
    if arr.ndim == 0:
        arr = np.full(size, float(arr))
    if arr.shape != (size,):
        raise ValueError(f"{what}: expected shape ({size},), got {arr.shape}")
    if finite and not np.all(np.isfinite(arr)):
        raise ValueError(f"{what}: must be finite, got {arr.tolist()}")
    return np.ascontiguousarray(arr)


def default_params(name):
    """A record of model `name` with its model file's numbers for plant and controller, no interaction,
    no load, no friction and no actuator limit."""
    info = meta(name)
    p = np.zeros((), params_dtype(name))
    for where in ("plant", "ctrl"):
        for k in LINK_KEYS:
            p[where][k] = info["defaults"][k]
    p["k"] = info["defaults"]["k"]
    p["friction_eps"] = 0.01
    p["tau_max"] = np.inf
    return p


def check_record(name, params, count=None):
    """params as a C-contiguous record array of model `name` (one record, or `count`), as bytes for _native;
    its values checked as simulate_batch checks them (params.check_values: a one-line ScenarioError)."""
    dt = params_dtype(name)
    arr = np.asarray(params)
    if arr.dtype != dt:
        raise TypeError(f"params must be records of exogen.model({name!r}).dtype, got dtype {arr.dtype}")
    if (count is None and arr.size != 1) or (count is not None and arr.shape != (count,)):
        raise ValueError(f"params: expected {'one record' if count is None else f'{count} records'}, "
                         f"got shape {arr.shape}")
    return check_values(arr.reshape(-1))[0].view(np.uint8)


class Model:
    """One model, shipped or by path: its chain, its parameter layout, and its kernels on numpy arrays.

    id: what exogen.model was given, resolved (a shipped name, or a model file's absolute path): scenarios
    keep it as model_file; name: the model file's name; src: the folder of its generated C; libraries: a
    function of a SIMD target (None: the scalar library) giving the path of that library, built if missing.
    """

    def __init__(self, id: str, info: dict, src: Any, libraries: Any, rebuild: str, text: Any = None) -> None:
        self.id, self.meta, self.src, self._libraries, self._rebuild = id, info, src, libraries, rebuild
        self._text = text               # () -> the model file's bytes the kernels were derived from
        self.name = info["name"]
        self.hash = info["hash"]
        self.n = self.meta["n"]
        self.joints = tuple(self.meta["joints"])
        self.links = tuple(self.meta["links"])
        self.variants = tuple(self.meta["variants"])
        self.dtype = _dtype(info)
        self._blocks = {(b["variant"], b["name"]): (i, b) for i, b in enumerate(self.meta["blocks"])}
        self._loops = {tuple(k): i for i, k in enumerate(self.meta["loops"])}
        self._lanes = {tuple(k): i for i, k in enumerate(self.meta["lanes"])}
        # the closed loops' ref input as native/reference.h writes it: q_d, then qdot_d, then qddot_d
        layout = [f"q{i + 1}d{s}" for s in ("", "_dot", "_ddot") for i in range(self.n)]
        if self.meta["reference_layout"] != layout:
            raise ModelError(f"{self.name}_meta.py: reference_layout is not {layout}; {rebuild}")

    def __repr__(self) -> str:
        return f"exogen.model({self.id!r}): {self.n} joints ({', '.join(self.joints)})"

    @functools.cached_property
    def kernels(self) -> Any:
        """The compiled kernel table (exogen._native.Kernels), loaded on first use; its hash checked."""
        try:
            return load_kernels(self._libraries(None), self.hash, self._rebuild)
        except BuildError as e:
            raise ModelError(str(e)) from None

    @functools.lru_cache(maxsize=None)
    def lane_kernels(self, module: Any, target: str) -> Any:
        """The lane kernels for the lane module `module` of SIMD target `target` (exogen.models.lanes), built if missing."""
        try:
            return load_lanes(self._libraries(target), self.hash, module, self._rebuild)
        except BuildError as e:
            raise ModelError(str(e)) from None

    def params(self, **links: ArrayLike) -> np.ndarray:
        """A parameter record with the model file's numbers, the plant's and the controller's model
        overridden by m=, l=, d=, d_perp=, I=, g= (see default_params); d and d_perp of any sign."""
        p = default_params(self.id)
        for key, value in links.items():
            if key not in LINK_KEYS:
                raise TypeError(f"unknown parameter {shown(key)}; allowed: {', '.join(LINK_KEYS)}")
            v = as_vector(value, 1, key)[0] if key == "g" else as_vector(value, self.n, key)
            if any(outside(key, x) for x in np.atleast_1d(v)):
                raise ValueError(f"{key}: must be within {allowed(key)} (physical bounds), got "
                                 f"{np.atleast_1d(v).tolist()}")
            p["plant"][key] = p["ctrl"][key] = v
        return p

    def variant(self, variant: str) -> str:
        if variant not in self.variants:
            raise ValueError(f"model {self.name!r} has variants {', '.join(map(repr, self.variants))}, "
                             f"not {shown(variant)}")
        return variant

    def _block(self, what, variant, inp, params, links):
        index, info = self._blocks[(self.variant(variant), what)]
        if params is not None and links:
            raise TypeError("give params or m=, l=, d=, d_perp=, I=, g=, not both")
        raw = check_record(self.id, self.params(**links) if params is None else params)
        return native().block(self.kernels, index, inp, raw, len(info["outputs"]))

    def _state(self, q, qdot):
        x = np.empty(2 * self.n)
        x[0::2], x[1::2] = as_vector(q, self.n, "q"), as_vector(qdot, self.n, "qdot")
        return x

    def M(self, q: ArrayLike, variant: str = "lagrangian", params: np.ndarray | None = None,
          **links: ArrayLike) -> np.ndarray:
        """Inertia matrix M(q), (n, n) (eq. 1-2)."""
        return self._block("M", variant, as_vector(q, self.n, "q"), params, links).reshape(self.n, self.n)

    def c(self, q: ArrayLike, qdot: ArrayLike, variant: str = "lagrangian", params: np.ndarray | None = None,
          **links: ArrayLike) -> np.ndarray:
        """Coriolis and centrifugal vector c(q, qdot) = C(q, qdot) qdot, (n,) (eq. 1-2)."""
        return self._block("c", variant, self._state(q, qdot), params, links)

    def G(self, q: ArrayLike, variant: str = "lagrangian", params: np.ndarray | None = None,
          **links: ArrayLike) -> np.ndarray:
        """Gravity vector G(q), (n,) (eq. 1-2)."""
        return self._block("G", variant, as_vector(q, self.n, "q"), params, links)

    def J(self, q: ArrayLike, variant: str = "lagrangian", params: np.ndarray | None = None,
          **links: ArrayLike) -> np.ndarray:
        """Jacobian of the interaction point d(x, y)/dq, (2, n) (eq. 6)."""
        return self._block("J", variant, as_vector(q, self.n, "q"), params, links).reshape(2, self.n)

    def foot(self, q: ArrayLike, variant: str = "lagrangian", params: np.ndarray | None = None,
             **links: ArrayLike) -> np.ndarray:
        """Interaction point (x, y), (2,): the hip at (0, sum l) (eq. 5)."""
        return self._block("foot", variant, as_vector(q, self.n, "q"), params, links)

    def qddot(self, q: ArrayLike, qdot: ArrayLike, tau: ArrayLike, variant: str = "lagrangian",
              params: np.ndarray | None = None, **links: ArrayLike) -> np.ndarray:
        """Forward dynamics of the plant without interaction: M^-1 (tau - c - G), (n,) (eq. 1)."""
        inp = np.concatenate([self._state(q, qdot), as_vector(tau, self.n, "tau")])
        return self._block("qddot", variant, inp, params, links)

    def inverse_dynamics(self, q: ArrayLike, qdot: ArrayLike, qddot: ArrayLike, variant: str = "lagrangian",
                         params: np.ndarray | None = None, **links: ArrayLike) -> np.ndarray:
        """Inverse dynamics tau = M(q) qddot + c(q, qdot) + G(q), (n,) (eq. 1, no interaction)."""
        return (self.M(q, variant, params, **links) @ as_vector(qddot, self.n, "qddot")
                + self.c(q, qdot, variant, params, **links) + self.G(q, variant, params, **links))

    @functools.cached_property
    def chain(self) -> kinematics.Chain:
        """The joints' signs, rest angles and interaction point, read from the model file the kernels were
        derived from; checked once against the derived interaction point (the foot kernel)."""
        chain = kinematics.chain_of(self.id, self._text())
        q = np.linspace(0.3, -0.2, self.n)
        p = default_params(self.id)["plant"]
        if not np.allclose(kinematics.contact_point(chain, *kinematics.points(chain, p, q)), self.foot(q),
                           rtol=1e-12, atol=1e-12):
            raise ModelError(f"{self.id}: the model file's chain is not the derived one; {self._rebuild}")
        return chain

    def _record(self, params, links):
        """One parameter record: params (checked), or the model file's numbers with m=, l=, ... overriding."""
        if params is not None and links:
            raise TypeError("give params or m=, l=, d=, d_perp=, I=, g=, not both")
        record = self.params(**links) if params is None else params
        check_record(self.id, record)
        return np.asarray(record).reshape(())

    def positions(self, q: ArrayLike, params: np.ndarray | None = None,
                  **links: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """(joints (n + 1, 2): the hip p_0 = (0, sum l), then each link's distal end p_i; centres of mass
        c_i (n, 2)) at q, in (x forward, y up) [m] (docs/design.md section 1), with the record's plant."""
        return kinematics.points(self.chain, self._record(params, links)["plant"], as_vector(q, self.n, "q"))

    def energy(self, q: ArrayLike, qdot: ArrayLike, params: np.ndarray | None = None,
               **links: ArrayLike) -> tuple[float, float]:
        """(T, V) of the plant [J]: T = 1/2 qdot' M(q) qdot (the lagrangian M), V = sum_i m_i g y(c_i) with
        the ground at y = 0 (docs/design.md section 2: G = dV/dq)."""
        qv, w = as_vector(q, self.n, "q"), as_vector(qdot, self.n, "qdot")
        record = self._record(params, links)
        T = 0.5 * float(w @ self.M(qv, "lagrangian", record) @ w)
        return T, kinematics.potential(record["plant"], kinematics.points(self.chain, record["plant"], qv)[1])

    def rows(self, what: str, inputs: ArrayLike, params: np.ndarray, variant: str = "lagrangian") -> np.ndarray:
        """Block `what` (M, c, G, qddot, ...) at each row of inputs (N, its input size), one record checked
        once: (N, its output size)."""
        index, info = self._blocks[(self.variant(variant), what)]
        raw = check_record(self.id, params)
        inp = np.ascontiguousarray(as_array(inputs, "inputs"))
        if inp.ndim != 2 or not np.all(np.isfinite(inp)):
            raise ValueError(f"inputs: expected finite rows (N, k), got shape {inp.shape}")
        block, kernels, k = native().block, self.kernels, len(info["outputs"])
        return np.array([block(kernels, index, row, raw, k) for row in inp]).reshape(len(inp), k)

    def linearize(self, q: ArrayLike, qdot: ArrayLike, tau: ArrayLike, variant: str = "lagrangian",
                  params: np.ndarray | None = None, **links: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """(A, B) of the plant xdot = f(x) + g(x) tau at (q, qdot, tau), x = [q1, q1dot, ...]: A (2n, 2n),
        B (2n, n), exact (the Jacobians derive/ emits; docs/linearize.md), with the record's plant friction
        (section 10.4; none by default) and without interaction."""
        inp = np.concatenate([self._state(q, qdot), as_vector(tau, self.n, "tau")])
        out, k = self._block("linearize", variant, inp, params, links), 2 * self.n
        return out[:k * k].reshape(k, k), out[k * k:].reshape(k, self.n)

    def to_control(self, q: ArrayLike, qdot: ArrayLike, tau: ArrayLike, variant: str = "lagrangian",
                   params: np.ndarray | None = None, **links: ArrayLike) -> Any:
        """linearize() as a python-control StateSpace: full state out (C = I, D = 0), named states and inputs."""
        control = optional("control", "control")
        A, B = self.linearize(q, qdot, tau, variant, params, **links)
        names = self.states("passive")
        return control.ss(A, B, np.eye(len(names)), np.zeros(B.shape), states=names, outputs=names,
                          inputs=[f"tau{i + 1}" for i in range(self.n)], name=f"{self.name}_{variant}_plant")

    def loop_index(self, mode: str, variant: str = "lagrangian", extended: bool = False) -> int:
        """Row of the closed loop (mode, variant, extended) in the generated kernel table."""
        return self._loops[(mode, self.variant(variant), bool(extended))]

    def lane_index(self, mode: str, variant: str = "lagrangian", extended: bool = False) -> int:
        return self._lanes[(mode, self.variant(variant), bool(extended))]

    def states(self, mode: str) -> list[str]:
        """Names of the closed-loop state entries of `mode`."""
        return list(self.meta["modes"][mode])

    @property
    def outputs(self) -> list[str]:
        """Names of the closed loops' recorded outputs."""
        return list(self.meta["outputs"])

    def columns(self, names: list[str], *patterns: str) -> list[int]:
        """Indices into `names` of pattern.format(i=joint) per joint and pattern, e.g. ("q{i}", "q{i}dot")."""
        return [names.index(p.format(i=i + 1)) for i in range(self.n) for p in patterns]

    def view(self, names: list[str], *patterns: str) -> slice | list[int]:
        """columns() as a slice when evenly spaced (numpy then views, not copies), else the index list."""
        idx = self.columns(names, *patterns)
        step = idx[1] - idx[0] if len(idx) > 1 else 1
        if step > 0 and idx == list(range(idx[0], idx[0] + step * len(idx), step)):
            return slice(idx[0], idx[-1] + 1, step)
        return idx

    def log_slices(self) -> dict[str, slice]:
        """{name: slice} of a sampled run's controller log (generated controller meta "log")."""
        out, at = {}, 0
        for name, size in self.meta["controller"]["log"]:
            out[name], at = slice(at, at + size), at + size
        return out

    def log_names(self) -> list[str]:
        """Names of the log's entries: s = qhat, what per joint, then z, then eta (docs/design.md 10.2, 10.5);
        then tauhat, tauhat_d and tau per joint."""
        joints = range(1, self.n + 1)
        s = [f"{p}{i}" for i in joints for p in ("qhat", "what")] + [f"{p}{i}" for p in ("z", "eta") for i in joints]
        names = []
        for name, size in self.meta["controller"]["log"]:
            part = s if name == "s" else [f"{name}{i}" for i in joints]
            if len(part) != size:
                raise ImportError(f"{self.name}: the controller log's {name} has {size} entries, not {len(part)}")
            names += part
        return names

    def closed_loop(self, mode: str, t: float, state: ArrayLike, params: np.ndarray, dist_on: bool = False,
                    variant: str = "lagrangian", extended: bool = False,
                    qdel: ArrayLike | None = None,
                    reference: Any = None) -> tuple[np.ndarray, np.ndarray]:
        """(dx, outputs) of one closed loop at one state (eq. 1-29); qdel: q_i(t - r_ij), (n, 2), or the
        Taylor delay (eq. 7-8) when None; reference: an exogen.scenario.desired.Desired, or None for the
        record's sine (section 6.1)."""
        index = self.loop_index(mode, variant, extended)
        x = as_vector(state, len(self.states(mode)), "state")
        d = None if qdel is None else as_vector(np.ravel(as_array(qdel, "qdel")), 2 * self.n, "qdel")
        t = float(as_vector(t, 1, "t")[0])
        ref = reference.native(self.dtype) if reference is not None else record_sine(self.dtype, self.n)
        return native().closed_loop(self.kernels, index, t, x, check_record(self.id, params), int(bool(dist_on)),
                                   len(self.outputs), d, ref)


#: the record's reference fields (q_d,i = ref_amp sin(ref_freq t) + ref_offset, section 6.1), in the order
#: native/reference.h's sine reads them
REFERENCE_FIELDS = ("ref_amp", "ref_freq", "ref_offset")


def record_sine(dtype, n, module=None):
    """The compiled _Reference of a record's own sine (kind 0 of native/reference.h), from module
    (exogen._native by default, or a lane module)."""
    return (native() if module is None else module)._Reference(0, n, [dtype.fields[k][1] for k in REFERENCE_FIELDS])


def controller_sources(name: str) -> list[Path]:
    """Paths of model `name`'s embedded controller sources: NAME_controller.c (both precisions: double, or
    float with -DEXO_SINGLE), the headers NAME_controller{,_f32}.h and the float wrapper NAME_controller_f32.c.

    Plain C99 for a controller board (docs/embedded.md, docs/design.md section 10.5): copy the source and one
    precision's header into the firmware project. `name`: a shipped model or a model file's path.
    """
    m = model(name)
    paths = [m.src / f"{m.name}_controller{suffix}.{ext}" for suffix in ("", "_f32") for ext in ("c", "h")]
    missing = [str(p) for p in paths if not p.is_file()]
    if missing:
        raise FileNotFoundError(f"controller sources of {name!r} are not installed: {', '.join(missing)}")
    return [Path(str(p)) for p in paths]


def model(name: str | os.PathLike) -> Model:
    """The Model of a shipped model (exogen.model("exo3")) or of a model file by path
    (exogen.model("path/to/leg.toml"): derived and compiled into the cache on first use)."""
    if isinstance(name, Model):
        return name
    if not is_path(name):
        return _shipped(resolve(name))
    path = Path(resolve(name))
    st = path.stat()
    return _by_path(str(path), st.st_mtime_ns, st.st_size)


@functools.lru_cache(maxsize=None)
def _shipped(name: str) -> Model:
    """A shipped model: exogen.generated's metadata, the libraries setup.py compiled into exogen/_built."""
    src = _generated()
    info = read_literal(Path(str(src / f"{name}_meta.py")), "META")

    def libraries(target):
        return BUILT / library(name, target)
    return Model(name, info, src, libraries, REBUILD,
                 lambda: resources.files("exogen.model_files").joinpath(f"{name}.toml").read_bytes())


def _validated(path: str, text: bytes):
    """The model file's ModelSpec (exogen.derive.model_file), or ModelError: the one line it gets."""
    try:
        from ..derive.model_file import ModelFileError, load_model
    except ImportError as e:
        raise ModelError(f"{path}: loading a model file needs sympy ({e}): pip install sympy") from None
    try:
        return load_model(path, text.decode("utf-8"))
    except UnicodeDecodeError as e:
        raise ModelError(f"{path}: not UTF-8 text ({e.reason} at byte {e.start})") from None
    except ModelFileError as e:
        raise ModelError(str(e)) from None


@functools.lru_cache(maxsize=None)
def _by_path(path: str, mtime_ns: int, size: int) -> Model:
    """A model file by path: validated here (one line, before anything compiles), then its cache entry."""
    text = cache.read_model(Path(path))
    entry = cache.cached(Path(path), text)
    if entry is None:                       # a new file: validated (one line) before anything compiles
        spec = _validated(path, text)
        try:
            entry = cache.ensure(Path(path), spec.name, text)
        except BuildError as e:
            raise ModelError(str(e)) from None
    name = entry.name

    def libraries(target):
        try:
            return entry.library(target) if target is None else cache.ensure(Path(path), name, text,
                                                                              target).library(target)
        except BuildError as e:
            raise ModelError(str(e)) from None
    return Model(path, entry.meta, entry.src, libraries, f"remove {entry.path} (or `exogen-cache clear`) to rebuild it",
                 lambda: text)
