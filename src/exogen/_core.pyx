# cython: language_level=3, boundscheck=False, wraparound=False, cdivision=True, initializedcheck=False
"""Compiled core: the generated kernels, a fixed-step RK4 loop and a one-step Stepper.

Everything per step runs without the GIL and without allocation; the only
state lives in the arguments and in the Stepper object, so two simulations in
two threads never share anything.
"""
import numpy as np

from libc.math cimport NAN, fabs, isfinite
from libc.stdlib cimport free, malloc
from libc.string cimport memcpy

include "exo_kernels.pxi"

cdef enum:
    MAX_STATE = 32


def _model_dtype():
    return np.dtype([(name, np.float64) if shape is None else (name, np.float64, shape)
                     for name, shape, _ in MODEL_FIELDS])


def _params_dtype():
    fields = []
    for name, shape, _ in PARAM_FIELDS:
        if isinstance(shape, str):
            fields.append((name, _model_dtype()))
        elif shape is None:
            fields.append((name, np.float64))
        else:
            fields.append((name, np.float64, shape))
    return np.dtype(fields)


#: numpy structured dtype laid out exactly as the C struct exo_params.
PARAMS_DTYPE = _params_dtype()
if PARAMS_DTYPE.itemsize != sizeof(exo_params):
    raise ImportError(f"exo_params layout mismatch: numpy {PARAMS_DTYPE.itemsize} B, C {sizeof(exo_params)} B")

N_OUTPUTS = len(OUTPUT_NAMES)
cdef enum:
    N_OUT = 12          # len(OUTPUT_NAMES), checked at import
if N_OUTPUTS != N_OUT:
    raise ImportError(f"generated kernels record {N_OUTPUTS} outputs, the core expects {N_OUT}")


cdef int _load_params(object params, exo_params *out) except -1:
    arr = np.asarray(params)
    if arr.dtype != PARAMS_DTYPE or arr.size != 1:
        raise TypeError("params must be one record of exogen.PARAMS_DTYPE")
    cdef bytes raw = np.ascontiguousarray(arr).reshape(()).tobytes()
    memcpy(out, <const char *>raw, sizeof(exo_params))
    return 0


cdef inline int rk4_step(loop_fn rec, loop_fn f, double t, double h, double *x, int n, const exo_params *p,
                         int on, double *work) noexcept nogil:
    """Classical RK4: x <- x + h/6 (k1 + 2 k2 + 2 k3 + k4). Returns 0 if the new state is not finite.

    Stage 1 is the record kernel, so that every path (run, Stepper, batch)
    computes k1 alike and the outputs at the step's start come for free.
    work: [k1 (n) | outputs (N_OUT) | k2 | k3 | k4 | stage state] = 5 n + N_OUT doubles.
    """
    cdef double *k1 = work
    cdef double *k2 = work + n + N_OUT
    cdef double *k3 = k2 + n
    cdef double *k4 = k3 + n
    cdef double *xs = k4 + n
    cdef double half = 0.5 * h
    cdef int i
    cdef int finite = 1
    rec(t, x, p, on, work)
    for i in range(n):
        xs[i] = x[i] + half * k1[i]
    f(t + half, xs, p, on, k2)
    for i in range(n):
        xs[i] = x[i] + half * k2[i]
    f(t + half, xs, p, on, k3)
    for i in range(n):
        xs[i] = x[i] + h * k3[i]
    f(t + h, xs, p, on, k4)
    for i in range(n):
        x[i] = x[i] + (h / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
        if not isfinite(x[i]):
            finite = 0
    return finite


cdef loop_fn _loop(str name) except NULL:
    cdef loop_fn f = loop_pointer(name)
    if f == NULL:
        raise KeyError(f"no closed-loop kernel {name!r}")
    return f


def kernel(str name, inp, params):
    """Evaluate the block kernel `name` (see BLOCKS) at one input vector; returns a new array."""
    if name not in BLOCKS:
        raise KeyError(f"no kernel {name!r}; available: {', '.join(BLOCKS)}")
    ins, outs, _ = BLOCKS[name]
    cdef double[::1] x = np.ascontiguousarray(inp, dtype=np.float64).reshape(-1)
    if x.shape[0] != len(ins):
        raise ValueError(f"kernel {name!r} takes {len(ins)} inputs ({', '.join(ins)}), got {x.shape[0]}")
    cdef exo_params p
    _load_params(params, &p)
    result = np.empty(len(outs))
    cdef double[::1] out = result
    cdef block_fn f = block_pointer(name)
    with nogil:
        f(&x[0], &p, &out[0])
    return result


def loop_kernel(str name, double t, state, params, int dist_on):
    """Evaluate a closed-loop kernel (rhs_MODE_VARIANT, or record_MODE_VARIANT: derivative then outputs)."""
    cdef loop_fn f = _loop(name)
    mode = name.split("_", 1)[1].rsplit("_", 1)[0]
    n_state = len(MODES[mode])
    n_out = {"rhs": n_state, "record": n_state + N_OUTPUTS}[name.split("_", 1)[0]]
    cdef double[::1] x = np.ascontiguousarray(state, dtype=np.float64).reshape(-1)
    if x.shape[0] != len(MODES[mode]):
        raise ValueError(f"mode {mode!r} has {len(MODES[mode])} states, got {x.shape[0]}")
    cdef exo_params p
    _load_params(params, &p)
    result = np.empty(n_out)
    cdef double[::1] out = result
    with nogil:
        f(t, &x[0], &p, dist_on, &out[0])
    return result


def run(str mode, str variant, params, x0, double h, long n_steps, long decimate, long k_on):
    """Integrate n_steps of RK4 from x0, storing every decimate-th step.

    The disturbance is on in every stage of a step that starts at step index
    k >= k_on. Returns (t, states, outputs, n_stored, bad) where bad is None
    or (t, state) of the first non-finite state, after which nothing is stored.
    """
    cdef loop_fn f = _loop(f"rhs_{mode}_{variant}")
    cdef loop_fn rec = _loop(f"record_{mode}_{variant}")
    cdef exo_params p
    _load_params(params, &p)
    cdef int n = len(MODES[mode])
    cdef double[::1] x = np.array(x0, dtype=np.float64).reshape(-1)
    if x.shape[0] != n:
        raise ValueError(f"mode {mode!r} has {n} states, got {x.shape[0]}")
    if n_steps < 1 or decimate < 1:
        raise ValueError("n_steps and decimate must be >= 1")
    cdef long n_samples = n_steps // decimate + 1
    t_arr = np.empty(n_samples)
    states = np.empty((n_samples, n))
    outputs = np.empty((n_samples, N_OUT))
    cdef double[::1] tv = t_arr
    cdef double[:, ::1] xs = states
    cdef double[:, ::1] ys = outputs
    cdef double *work = <double *>malloc((5 * n + N_OUT) * sizeof(double))
    if work == NULL:
        raise MemoryError()
    cdef long k = 0, s = 0, bad_k = -1
    cdef int i, j, store, finite
    with nogil:
        while True:
            store = k % decimate == 0
            if store:
                tv[s] = k * h
                for i in range(n):
                    xs[s, i] = x[i]
            if k == n_steps:
                rec(k * h, &x[0], &p, k >= k_on, work)
                finite = 1
            else:
                finite = rk4_step(rec, f, k * h, h, &x[0], n, &p, k >= k_on, work)
            if store:
                for j in range(N_OUT):
                    ys[s, j] = work[n + j]
                s += 1
            if not finite:
                bad_k = k + 1
                break
            if k == n_steps:
                break
            k += 1
    free(work)
    bad = None if bad_k < 0 else (bad_k * h, np.asarray(x).copy())
    return t_arr[:s], states[:s], outputs[:s], s, bad


cdef class CoreStepper:
    """The RK4 loop of `run`, advanced one step at a time from Python; same numbers bit for bit."""

    cdef exo_params p
    cdef loop_fn f
    cdef loop_fn rec
    cdef double x[MAX_STATE]
    cdef double work[5 * MAX_STATE + N_OUT]
    cdef readonly int n
    cdef readonly long k
    cdef readonly long k_on
    cdef readonly double h

    def __init__(self, str mode, str variant, params, x0, double h, long k_on):
        self.f = _loop(f"rhs_{mode}_{variant}")
        self.rec = _loop(f"record_{mode}_{variant}")
        _load_params(params, &self.p)
        x = np.asarray(x0, dtype=np.float64).reshape(-1)
        if x.shape[0] != len(MODES[mode]):
            raise ValueError(f"mode {mode!r} has {len(MODES[mode])} states, got {x.shape[0]}")
        if x.shape[0] > MAX_STATE:
            raise ValueError(f"at most {MAX_STATE} states")
        self.n = x.shape[0]
        for i in range(self.n):
            self.x[i] = x[i]
        self.h = h
        self.k = 0
        self.k_on = k_on

    cpdef bint step(self):
        """Advance one RK4 step; returns False when the new state is not finite."""
        cdef int finite = rk4_step(self.rec, self.f, self.k * self.h, self.h, self.x, self.n, &self.p,
                                   self.k >= self.k_on, self.work)
        self.k += 1
        return finite

    @property
    def t(self):
        """Time of the current state: k h."""
        return self.k * self.h

    @property
    def state(self):
        """A copy of the current closed-loop state."""
        return np.array(<double[:self.n]>self.x)

    def outputs(self):
        """Recorded outputs (OUTPUT_NAMES) at the current state, as `run` stores them."""
        cdef double buf[MAX_STATE + N_OUT]
        self.rec(self.k * self.h, self.x, &self.p, self.k >= self.k_on, buf)
        return np.array(<double[:N_OUT]>(buf + self.n))


cdef void _batch_run(loop_fn rec, loop_fn f, const exo_params *p, double *x, int n, double h, long n_steps,
                     long k_on, long decimate, double *traj, double *met, double *t_bad,
                     double *work) noexcept nogil:
    """One run of a batch: RK4 in place on x, tracking-error metrics into met, states into traj if given.

    met: [IAE1, IAE2, ISE1, ISE2, SSE1, SSE2] over the whole run, then the same over k >= k_on.
    The reference comes from the recorded outputs of each step's first stage.
    """
    cdef double e[2]
    cdef double e_prev[2]
    cdef long k = 0, s = 0
    cdef int i, j, finite
    cdef double t
    for j in range(12):
        met[j] = 0.0
    t_bad[0] = NAN
    while True:
        t = k * h
        if traj != NULL and k % decimate == 0:
            for i in range(n):
                traj[s * n + i] = x[i]
            s += 1
        e[0] = x[0]
        e[1] = x[2]
        if k == n_steps:
            rec(t, x, p, k >= k_on, work)
            finite = 1
        else:
            finite = rk4_step(rec, f, t, h, x, n, p, k >= k_on, work)
        e[0] -= work[n + 8]      # q1 - q1d
        e[1] -= work[n + 10]     # q2 - q2d
        for j in range(2):
            met[4 + j] += e[j] * e[j]
            if k >= k_on:
                met[10 + j] += e[j] * e[j]
            if k > 0:
                met[j] += 0.5 * h * (fabs(e_prev[j]) + fabs(e[j]))
                met[2 + j] += 0.5 * h * (e_prev[j] * e_prev[j] + e[j] * e[j])
                if k > k_on:
                    met[6 + j] += 0.5 * h * (fabs(e_prev[j]) + fabs(e[j]))
                    met[8 + j] += 0.5 * h * (e_prev[j] * e_prev[j] + e[j] * e[j])
            e_prev[j] = e[j]
        if not finite:
            t_bad[0] = (k + 1) * h
            break
        if k == n_steps:
            break
        k += 1


def run_batch_chunk(str mode, str variant, params, double[:, ::1] x, double h, long n_steps, long[::1] k_on,
                    long decimate, traj, double[:, ::1] met, double[::1] t_bad, Py_ssize_t start, Py_ssize_t stop):
    """Runs start..stop of a batch, in place on x (N, n), met (N, 12), t_bad (N,), traj (N, samples, n) or None.

    k_on (N,): each run's first step with the disturbance on.

    Releases the GIL: call it from several threads on disjoint ranges.
    """
    cdef loop_fn f = _loop(f"rhs_{mode}_{variant}")
    cdef loop_fn rec = _loop(f"record_{mode}_{variant}")
    arr = np.ascontiguousarray(params)
    if arr.dtype != PARAMS_DTYPE or arr.ndim != 1 or arr.shape[0] != x.shape[0]:
        raise TypeError("params must be a 1-d array of exogen.PARAMS_DTYPE, one record per run")
    cdef int n = x.shape[1]
    if n != len(MODES[mode]):
        raise ValueError(f"mode {mode!r} has {len(MODES[mode])} states, got {n}")
    cdef const unsigned char[::1] raw = arr.view(np.uint8).reshape(-1)
    cdef const exo_params *pp = <const exo_params *>&raw[0]
    cdef double[:, :, ::1] tv
    cdef double *tp = NULL
    cdef Py_ssize_t samples = 0
    if traj is not None:
        tv = traj
        samples = tv.shape[1]
    cdef double *work = <double *>malloc((5 * n + N_OUT) * sizeof(double))
    if work == NULL:
        raise MemoryError()
    cdef Py_ssize_t i
    with nogil:
        for i in range(start, stop):
            if samples:
                tp = &tv[i, 0, 0]
            _batch_run(rec, f, pp + i, &x[i, 0], n, h, n_steps, k_on[i], decimate, tp, &met[i, 0], &t_bad[i], work)
    free(work)
