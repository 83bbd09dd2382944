# cython: language_level=3, boundscheck=False, wraparound=False, cdivision=True, initializedcheck=False
"""Compiled core of every model's own namespace (models/*.toml): n-joint closed loops and their RK4 loop.

The kernels are generated per model (prefix NAME_, struct NAME_params);
`chain_call` (generated) dispatches to one by number with the parameter
record cast to its struct, so this one loop serves every model. Like
exogen._core: no allocation per step, no globals, the GIL released.
"""
import numpy as np

from ._core import loop_buffers

from libc.math cimport isfinite
from libc.stdlib cimport free, malloc

include "exo_chains.pxi"

MODELS = tuple(CHAIN_MODELS)


def _model_dtype(str model):
    return np.dtype([(name, np.float64) if shape is None else (name, np.float64, shape)
                     for name, shape, _ in CHAIN_MODELS[model]["model_fields"]])


def params_dtype(str model):
    """numpy structured dtype laid out exactly as the C struct MODEL_params."""
    fields = []
    for name, shape, _ in CHAIN_MODELS[_known(model)]["param_fields"]:
        if isinstance(shape, str):
            fields.append((name, _model_dtype(model)))
        elif shape is None:
            fields.append((name, np.float64))
        else:
            fields.append((name, np.float64, shape))
    dt = np.dtype(fields)
    if dt.itemsize != chain_params_size(MODELS.index(model)):
        raise ImportError(f"{model}_params layout mismatch: numpy {dt.itemsize} B, "
                          f"C {chain_params_size(MODELS.index(model))} B")
    return dt


def _known(str model):
    if model not in CHAIN_MODELS:
        raise KeyError(f"no model {model!r}; generated: {', '.join(MODELS)}")
    return model


def _raw_params(str model, params):
    """The record's doubles, in an aligned array of their own (the struct has doubles only)."""
    arr = np.asarray(params)
    if arr.dtype != params_dtype(model) or arr.size != 1:
        raise TypeError(f"params must be one record of exogen._chain.params_dtype({model!r})")
    return np.frombuffer(np.ascontiguousarray(arr).reshape(()).tobytes(), dtype=np.float64).copy()


cdef int _kernel_id(str model, str name) except -1:
    kernels = CHAIN_MODELS[_known(model)]["kernels"]
    if name not in kernels:
        raise KeyError(f"model {model!r} has no kernel {name!r}; available: {', '.join(kernels)}")
    return kernels.index(name)


def loop_kernel(str model, str name, double t, state, params, int dist_on):
    """Evaluate one closed-loop kernel of a model (rhs_MODE_lagrangian, or record_: derivative then outputs)."""
    if name.endswith("_ref") or name == "reference_trig":
        raise KeyError(f"{name!r} is an RK4 stage kernel (kernels.stage_kernels); evaluate {name[:-4]!r}")
    cdef int kid = _kernel_id(model, name)
    info = CHAIN_MODELS[model]
    mode = name.split("_", 1)[1].rsplit("_", 1)[0]
    n_state = len(info["modes"][mode])
    cdef double[::1] x = np.ascontiguousarray(state, dtype=np.float64).reshape(-1)
    if x.shape[0] != n_state:
        raise ValueError(f"mode {mode!r} of model {model!r} has {n_state} states, got {x.shape[0]}")
    cdef double[::1] raw = _raw_params(model, params)
    result = np.empty(n_state + (len(info["outputs"]) if name.startswith("record_") else 0))
    cdef double[::1] out = result
    cdef int mid = MODELS.index(model)
    cdef const double *p = &raw[0]
    with nogil:
        chain_call(mid, kid, t, &x[0], p, dist_on, NULL, &out[0])
    return result


cdef int _rk4_step(int mid, int rec, int f, int ref, double t, double h, double *x, int n, const void *p, int on,
                   double *work, int n_out, double *trig, int n_trig) noexcept nogil:
    """Classical RK4 in place on x, as exogen._core's rk4_step; stage 1 is the record kernel (outputs at
    work + n). 0 if not finite.

    work: [k1 (n) | outputs (n_out) | k2 | k3 | k4 | stage state] = 5 n + n_out doubles.
    trig: [at t | at t + h/2 | at t + h], n_trig each: the reference's sin and cos (kernel ref), at
    t on entry and at t + h on return.
    """
    cdef double *trig_half = trig + n_trig
    cdef double *trig_end = trig_half + n_trig
    cdef double *k1 = work
    cdef double *k2 = work + n + n_out
    cdef double *k3 = k2 + n
    cdef double *k4 = k3 + n
    cdef double *xs = k4 + n
    cdef double half = 0.5 * h
    cdef int i
    cdef int finite = 1
    chain_call(mid, rec, t, x, p, on, trig, work)
    chain_call(mid, ref, t + half, x, p, on, NULL, trig_half)
    chain_call(mid, ref, t + h, x, p, on, NULL, trig_end)
    for i in range(n):
        xs[i] = x[i] + half * k1[i]
    chain_call(mid, f, t + half, xs, p, on, trig_half, k2)
    for i in range(n):
        xs[i] = x[i] + half * k2[i]
    chain_call(mid, f, t + half, xs, p, on, trig_half, k3)
    for i in range(n):
        xs[i] = x[i] + h * k3[i]
    chain_call(mid, f, t + h, xs, p, on, trig_end, k4)
    for i in range(n):
        x[i] = x[i] + (h / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
        if not isfinite(x[i]):
            finite = 0
    for i in range(n_trig):
        trig[i] = trig_end[i]
    return finite


def run(str model, str mode, params, x0, double h, long n_steps, long decimate, long k_on):
    """exogen._core.run for a model's own namespace: n_steps of RK4 from x0, every decimate-th stored.

    Returns (t, states, outputs, n_stored, bad): bad is None or (t, state)
    of the first non-finite state, after which nothing is stored.
    """
    info = CHAIN_MODELS[_known(model)]
    if mode not in info["modes"]:
        raise KeyError(f"model {model!r} has no closed loop {mode!r}; available: {', '.join(info['modes'])}")
    cdef int f = _kernel_id(model, f"rhs_{mode}_lagrangian_ref")
    cdef int rec = _kernel_id(model, f"record_{mode}_lagrangian_ref")
    cdef int ref = _kernel_id(model, "reference_trig")
    cdef int n_trig = 2 * info["n"]
    cdef int mid = MODELS.index(model)
    cdef int n = len(info["modes"][mode])
    cdef int n_out = len(info["outputs"])
    x_arr, t_arr, states, outputs = loop_buffers(f"mode {mode!r} of model {model!r}", n, n_out, x0, n_steps,
                                                 decimate)
    cdef double[::1] raw = _raw_params(model, params)
    cdef const double *p = &raw[0]
    cdef double[::1] x = x_arr
    cdef double[::1] tv = t_arr
    cdef double[:, ::1] xs = states
    cdef double[:, ::1] ys = outputs
    cdef double *work = <double *>malloc((5 * n + n_out + 3 * n_trig) * sizeof(double))
    if work == NULL:
        raise MemoryError()
    cdef double *trig = work + 5 * n + n_out
    cdef long k = 0, s = 0, bad_k = -1
    cdef int i, j, store, finite
    with nogil:
        chain_call(mid, ref, 0.0, &x[0], p, 0, NULL, trig)
        while True:
            store = k % decimate == 0
            if store:
                tv[s] = k * h
                for i in range(n):
                    xs[s, i] = x[i]
            if k == n_steps:
                chain_call(mid, rec, k * h, &x[0], p, k >= k_on, trig, work)
                finite = 1
            else:
                finite = _rk4_step(mid, rec, f, ref, k * h, h, &x[0], n, p, k >= k_on, work, n_out, trig, n_trig)
            if store:
                for j in range(n_out):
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
