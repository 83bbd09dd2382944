# cython: language_level=3, boundscheck=False, wraparound=False, cdivision=True, initializedcheck=False
"""Compiled core: the generated kernels, a fixed-step RK4 loop and a one-step Stepper.

Everything per step runs without the GIL and without allocation; the only
state lives in the arguments and in the Stepper object, so two simulations in
two threads never share anything.
"""
import numpy as np

from libc.math cimport NAN, fabs, floor, isfinite
from libc.stdlib cimport free, malloc
from libc.string cimport memcpy

include "exo_kernels.pxi"
include "exo_controller.pxi"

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
    N_TR = 4            # N_TRIG: the reference's sin and cos (kernel reference_trig), checked at import
if N_OUTPUTS != N_OUT or N_TRIG != N_TR:
    raise ImportError(f"generated kernels record {N_OUTPUTS} outputs and {N_TRIG} reference sin/cos, "
                      f"the core expects {N_OUT} and {N_TR}")


cdef int _load_params(object params, exo_params *out) except -1:
    arr = np.asarray(params)
    if arr.dtype != PARAMS_DTYPE or arr.size != 1:
        raise TypeError("params must be one record of exogen.PARAMS_DTYPE")
    cdef bytes raw = np.ascontiguousarray(arr).reshape(()).tobytes()
    memcpy(out, <const char *>raw, sizeof(exo_params))
    return 0


cdef inline int rk4_step(loopref_fn rec, loopref_fn f, double t, double h, double *x, int n, const exo_params *p,
                         int on, double *work, double *trig) noexcept nogil:
    """Classical RK4: x <- x + h/6 (k1 + 2 k2 + 2 k3 + k4). Returns 0 if the new state is not finite.

    Stage 1 is the record kernel, so that every path (run, Stepper, batch)
    computes k1 alike and the outputs at the step's start come for free.
    work: [k1 (n) | outputs (N_OUT) | k2 | k3 | k4 | stage state] = 5 n + N_OUT doubles.
    trig: [at t | at t + h/2 | at t + h], N_TRIG doubles each, the reference's sin and cos
    (kernels.stage_kernels): on entry the first holds them at t, on return at t + h, the next
    step's t. Stages 2 and 3 share t + h/2.
    """
    cdef double *trig_half = trig + N_TR
    cdef double *trig_end = trig_half + N_TR
    cdef double *k1 = work
    cdef double *k2 = work + n + N_OUT
    cdef double *k3 = k2 + n
    cdef double *k4 = k3 + n
    cdef double *xs = k4 + n
    cdef double half = 0.5 * h
    cdef int i
    cdef int finite = 1
    rec(t, x, p, on, trig, work)
    exo_reference_trig(t + half, p, trig_half)
    exo_reference_trig(t + h, p, trig_end)
    for i in range(n):
        xs[i] = x[i] + half * k1[i]
    f(t + half, xs, p, on, trig_half, k2)
    for i in range(n):
        xs[i] = x[i] + half * k2[i]
    f(t + half, xs, p, on, trig_half, k3)
    for i in range(n):
        xs[i] = x[i] + h * k3[i]
    f(t + h, xs, p, on, trig_end, k4)
    for i in range(n):
        x[i] = x[i] + (h / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
        if not isfinite(x[i]):
            finite = 0
    memcpy(trig, trig_end, N_TR * sizeof(double))
    return finite


cdef inline bint _extended(const exo_params *p) noexcept nogil:
    """Does the run need the extended kernels (plant friction or a finite actuator limit)?"""
    cdef int i
    for i in range(2):
        if p.friction_b[i] != 0.0 or p.friction_fc[i] != 0.0 or isfinite(p.tau_max[i]):
            return True
    return False


def extended(params):
    """True when a parameter record needs the rhsx_/recordx_ kernels (friction or actuator limit)."""
    cdef exo_params p
    _load_params(params, &p)
    return _extended(&p)


cdef loop_fn _loop(str name) except NULL:
    cdef loop_fn f = loop_pointer(name)
    if f == NULL:
        raise KeyError(f"no closed-loop kernel {name!r}")
    return f


cdef loopref_fn _stage(str name) except NULL:
    """The RK4 loops' form of loop kernel `name`: name_ref, the reference's sin and cos an input."""
    cdef loopref_fn f = loopref_pointer(f"{name}_ref")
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
    n_out = {"rhs": n_state, "rhsx": n_state, "record": n_state + N_OUTPUTS,
             "recordx": n_state + N_OUTPUTS}[name.split("_", 1)[0]]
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


def delayed_kernel(str name, double t, state, qdel, params, int dist_on):
    """Evaluate an exact-delay kernel (rhsd_/recordd_MODE_VARIANT); qdel[2 i + j] = q_i(t - r_ij)."""
    cdef delayed_fn f = delayed_pointer(name)
    if f == NULL:
        raise KeyError(f"no exact-delay kernel {name!r}")
    mode = name.split("_", 1)[1].rsplit("_", 1)[0]
    n_state = len(MODES[mode])
    cdef double[::1] x = np.ascontiguousarray(state, dtype=np.float64).reshape(-1)
    cdef double[::1] d = np.ascontiguousarray(qdel, dtype=np.float64).reshape(-1)
    if x.shape[0] != n_state or d.shape[0] != 4:
        raise ValueError(f"{name} takes {n_state} states and 4 delayed angles")
    cdef exo_params p
    _load_params(params, &p)
    result = np.empty(n_state + (N_OUTPUTS if name.startswith("recordd_") else 0))
    cdef double[::1] out = result
    with nogil:
        f(t, &x[0], &p, dist_on, &d[0], &out[0])
    return result


def loop_buffers(str what, int n, int n_out, x0, long n_steps, long decimate):
    """Checked initial state and the stored-sample buffers (t, states, outputs) of a loop run.

    what: the closed loop, for the message; n states, n_out recorded outputs.
    Shared by this module's loops and exogen._chain's.
    """
    x = np.array(x0, dtype=np.float64).reshape(-1)
    if x.shape[0] != n:
        raise ValueError(f"{what} has {n} states, got {x.shape[0]}")
    if n_steps < 1 or decimate < 1:
        raise ValueError("n_steps and decimate must be >= 1")
    n_samples = n_steps // decimate + 1
    return x, np.empty(n_samples), np.empty((n_samples, n)), np.empty((n_samples, n_out))


def run(str mode, str variant, params, x0, double h, long n_steps, long decimate, long k_on):
    """Integrate n_steps of RK4 from x0, storing every decimate-th step.

    The disturbance is on in every stage of a step that starts at step index
    k >= k_on. Returns (t, states, outputs, n_stored, bad) where bad is None
    or (t, state) of the first non-finite state, after which nothing is stored.
    """
    cdef exo_params p
    _load_params(params, &p)
    ext = "x" if _extended(&p) else ""
    cdef loopref_fn f = _stage(f"rhs{ext}_{mode}_{variant}")
    cdef loopref_fn rec = _stage(f"record{ext}_{mode}_{variant}")
    cdef int n = len(MODES[mode])
    cdef double trig[3 * N_TR]
    x_arr, t_arr, states, outputs = loop_buffers(f"mode {mode!r}", n, N_OUT, x0, n_steps, decimate)
    cdef double[::1] x = x_arr
    cdef double[::1] tv = t_arr
    cdef double[:, ::1] xs = states
    cdef double[:, ::1] ys = outputs
    cdef double *work = <double *>malloc((5 * n + N_OUT) * sizeof(double))
    if work == NULL:
        raise MemoryError()
    cdef long k = 0, s = 0, bad_k = -1
    cdef int i, j, store, finite
    with nogil:
        exo_reference_trig(0.0, &p, trig)
        while True:
            store = k % decimate == 0
            if store:
                tv[s] = k * h
                for i in range(n):
                    xs[s, i] = x[i]
            if k == n_steps:
                rec(k * h, &x[0], &p, k >= k_on, trig, work)
                finite = 1
            else:
                finite = rk4_step(rec, f, k * h, h, &x[0], n, &p, k >= k_on, work, trig)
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
    cdef loopref_fn f
    cdef loopref_fn rec
    cdef double trig[3 * N_TR]
    cdef double x[MAX_STATE]
    cdef double work[5 * MAX_STATE + N_OUT]
    cdef readonly int n
    cdef readonly long k
    cdef readonly long k_on
    cdef readonly double h

    def __init__(self, str mode, str variant, params, x0, double h, long k_on):
        _load_params(params, &self.p)
        ext = "x" if _extended(&self.p) else ""
        self.f = _stage(f"rhs{ext}_{mode}_{variant}")
        self.rec = _stage(f"record{ext}_{mode}_{variant}")
        exo_reference_trig(0.0, &self.p, self.trig)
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
                                   self.k >= self.k_on, self.work, self.trig)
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
        self.rec(self.k * self.h, self.x, &self.p, self.k >= self.k_on, self.trig, buf)
        return np.array(<double[:N_OUT]>(buf + self.n))


cdef void _batch_run(loopref_fn rec, loopref_fn f, const exo_params *p, double *x, int n, double h, long n_steps,
                     long k_on, long decimate, double *traj, double *met, double *t_bad,
                     double *work) noexcept nogil:
    """One run of a batch: RK4 in place on x, tracking-error metrics into met, states into traj if given.

    met: [IAE1, IAE2, ISE1, ISE2, SSE1, SSE2] over the whole run, then the same over k >= k_on.
    The reference comes from the recorded outputs of each step's first stage.
    """
    cdef double e[2]
    cdef double e_prev[2]
    cdef double trig[3 * N_TR]
    cdef long k = 0, s = 0
    cdef int i, j, finite
    cdef double t
    for j in range(12):
        met[j] = 0.0
    t_bad[0] = NAN
    exo_reference_trig(0.0, p, trig)
    while True:
        t = k * h
        if traj != NULL and k % decimate == 0:
            for i in range(n):
                traj[s * n + i] = x[i]
            s += 1
        e[0] = x[0]
        e[1] = x[2]
        if k == n_steps:
            rec(t, x, p, k >= k_on, trig, work)
            finite = 1
        else:
            finite = rk4_step(rec, f, t, h, x, n, p, k >= k_on, work, trig)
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
    cdef loopref_fn f = _stage(f"rhs_{mode}_{variant}")
    cdef loopref_fn rec = _stage(f"record_{mode}_{variant}")
    cdef loopref_fn fx = _stage(f"rhsx_{mode}_{variant}")
    cdef loopref_fn recx = _stage(f"recordx_{mode}_{variant}")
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
            # each run takes the kernels simulate() would take for it: bit for bit the same numbers
            _batch_run(recx if _extended(pp + i) else rec, fx if _extended(pp + i) else f, pp + i, &x[i, 0], n, h, n_steps, k_on[i], decimate, tp, &met[i, 0], &t_bad[i], work)
    free(work)


# --- the embedded controller (generated/exo_controller*.c) ---------------------------------------

CONFIGS = {"NOMINAL": 0, "DO": 1, "HGO_DO": 2, "HGO_DO_FB": 3}
METHODS = {"rk4": 0, "euler": 1}
OBSERVERS = {"hgo": 0, "filtered-hgo": 1}


cdef int _ctrl_params(dict d, exo_controller_params *pd, exof_controller_params *pf) except -1:
    """Fill both precisions' parameter structs from a dict of the scenario's values."""
    cdef int i
    for i in range(2):
        pd.model.m[i] = d["m"][i]; pd.model.l[i] = d["l"][i]; pd.model.d[i] = d["d"][i]; pd.model.I[i] = d["I"][i]
        pd.kp[i] = d["kp"][i]; pd.kd[i] = d["kd"][i]; pd.alpha[i] = d["alpha"][i]; pd.theta[i] = d["theta"][i]
        pd.ref_amp[i] = d["ref_amp"][i]; pd.ref_freq[i] = d["ref_freq"][i]; pd.ref_offset[i] = d["ref_offset"][i]
        pf.model.m[i] = d["m"][i]; pf.model.l[i] = d["l"][i]; pf.model.d[i] = d["d"][i]; pf.model.I[i] = d["I"][i]
        pf.kp[i] = d["kp"][i]; pf.kd[i] = d["kd"][i]; pf.alpha[i] = d["alpha"][i]; pf.theta[i] = d["theta"][i]
        pf.ref_amp[i] = d["ref_amp"][i]; pf.ref_freq[i] = d["ref_freq"][i]; pf.ref_offset[i] = d["ref_offset"][i]
    pd.model.g = d["g"]; pf.model.g = d["g"]
    pd.Ts = d["Ts"]; pf.Ts = d["Ts"]
    pd.config = CONFIGS[d["config"]]; pf.config = pd.config
    pd.method = METHODS[d["method"]]; pf.method = pd.method
    pd.observer = OBSERVERS[d.get("observer", "hgo")]; pf.observer = pd.observer
    return 0


cdef class Controller:
    """The generated embedded controller (exo_controller_step), one sample per step() call.

    params: dict with m, l, d, I, g, kp, kd, alpha, theta, ref_amp, ref_freq,
    ref_offset, Ts, config (NOMINAL, DO, HGO_DO, HGO_DO_FB), method (rk4,
    euler); single=True runs the float build.
    """

    cdef exo_controller cd
    cdef exof_controller cf
    cdef exo_controller_params pd
    cdef exof_controller_params pf
    cdef readonly bint single

    def __init__(self, dict params, q0, bint single=False):
        _ctrl_params(params, &self.pd, &self.pf)
        self.single = single
        cdef double q[2]
        cdef float qf[2]
        q[0], q[1] = q0[0], q0[1]
        qf[0], qf[1] = q0[0], q0[1]
        exo_controller_init(&self.cd, &self.pd, q)
        exof_controller_init(&self.cf, &self.pf, qf)

    def set_observer(self, s):
        """Overwrite the observer state [qhat1, what1, qhat2, what2, z1, z2, eta1, eta2] (eta: filtered HGO)."""
        for i in range(len(s)):
            self.cd.s[i] = s[i]
            self.cf.s[i] = s[i]

    def step(self, double t, q_meas, qdot_meas=None):
        """One sample: returns the torque to hold until the next one."""
        cdef double q[2], w[2], tau[2]
        cdef float qf[2], wf[2], tauf[2]
        for i in range(2):
            q[i] = q_meas[i]
            qf[i] = q_meas[i]
            w[i] = 0.0 if qdot_meas is None else qdot_meas[i]
            wf[i] = w[i]
        if self.single:
            exof_controller_step(&self.cf, &self.pf, t, qf, wf, tauf)
            return np.array([tauf[0], tauf[1]])
        exo_controller_step(&self.cd, &self.pd, t, q, w, tau)
        return np.array([tau[0], tau[1]])

    @property
    def observer(self):
        return np.array([self.cf.s[i] if self.single else self.cd.s[i] for i in range(8)])


def time_controller(dict params, bint single, long n):
    """Seconds for n calls of the generated controller step in a C loop (for the benchmark)."""
    import time
    cdef exo_controller cd
    cdef exof_controller cf
    cdef exo_controller_params pd
    cdef exof_controller_params pf
    _ctrl_params(params, &pd, &pf)
    cdef double q[2], w[2], tau[2]
    cdef float qf[2], wf[2], tauf[2]
    cdef long k
    q[0] = q[1] = 0.1
    qf[0] = qf[1] = 0.1
    w[0] = w[1] = wf[0] = wf[1] = 0.0
    exo_controller_init(&cd, &pd, q)
    exof_controller_init(&cf, &pf, qf)
    t0 = time.perf_counter()
    with nogil:
        for k in range(n):
            q[0] = 0.1 + 1e-6 * (k % 100)
            qf[0] = <float>q[0]
            if single:
                exof_controller_step(&cf, &pf, k * 1e-3, qf, wf, tauf)
            else:
                exo_controller_step(&cd, &pd, k * 1e-3, q, w, tau)
    return time.perf_counter() - t0


def run_sampled(str variant, params, dict ctrl, bint single, x0, s0, double h, long n_steps, long n_sub, long k_on,
                double[:, ::1] noise, double quantum):
    """Plant by RK4 at h; the generated controller every n_sub steps on measured angles, torque held.

    Measured angles are q + noise[j] quantized to multiples of `quantum` (0: none);
    the full-state configurations read the true qdot. Returns t, plant states (n, 4),
    plant outputs (n, 12), controller log (n, 8: observer xhat (4), tauhat, tauhat_d), n, bad.
    """
    cdef exo_params p
    _load_params(params, &p)
    ext = "x" if _extended(&p) else ""
    cdef loopref_fn f = _stage(f"rhs{ext}_driven_{variant}")
    cdef loopref_fn rec = _stage(f"record{ext}_driven_{variant}")
    cdef double trig[3 * N_TR]
    cdef Controller c = Controller(ctrl, [x0[0], x0[2]], single)
    c.set_observer(s0)
    cdef double X[6]
    cdef double work[5 * 6 + N_OUT]
    cdef int i
    for i in range(4):
        X[i] = x0[i]
    X[4] = X[5] = 0.0
    t_arr = np.empty(n_steps + 1)
    states = np.empty((n_steps + 1, 4))
    outputs = np.empty((n_steps + 1, N_OUT))
    log = np.empty((n_steps + 1, 8))
    cdef double[::1] tv = t_arr
    cdef double[:, ::1] xs = states
    cdef double[:, ::1] ys = outputs
    cdef double[:, ::1] lg = log
    cdef double q[2], w[2], tau[2]
    cdef float qf[2], wf[2], tauf[2]
    cdef long k = 0, j, bad_k = -1
    cdef int finite, single_ = single
    with nogil:
        exo_reference_trig(0.0, &p, trig)
        while True:
            if k % n_sub == 0:
                j = k // n_sub
                for i in range(2):
                    q[i] = X[2 * i] + noise[j, i]
                    if quantum > 0:
                        q[i] = quantum * floor(q[i] / quantum + 0.5)
                    w[i] = X[2 * i + 1]
                    qf[i] = <float>q[i]
                    wf[i] = <float>w[i]
                if single_:
                    exof_controller_step(&c.cf, &c.pf, <float>(k * h), qf, wf, tauf)
                    X[4], X[5] = tauf[0], tauf[1]
                else:
                    exo_controller_step(&c.cd, &c.pd, k * h, q, w, tau)
                    X[4], X[5] = tau[0], tau[1]
            tv[k] = k * h
            for i in range(4):
                xs[k, i] = X[i]
                lg[k, i] = c.cf.s[i] if single_ else c.cd.s[i]
            for i in range(2):
                lg[k, 4 + i] = c.cf.tauhat[i] if single_ else c.cd.tauhat[i]
                lg[k, 6 + i] = c.cf.tauhat_d[i] if single_ else c.cd.tauhat_d[i]
            if k == n_steps:
                rec(k * h, X, &p, k >= k_on, trig, work)
                finite = 1
            else:
                finite = rk4_step(rec, f, k * h, h, X, 6, &p, k >= k_on, work, trig)
            for i in range(N_OUT):
                ys[k, i] = work[6 + i]
            if not finite:
                bad_k = k + 1
                break
            if k == n_steps:
                break
            k += 1
    n = k + 1
    bad = None if bad_k < 0 else (bad_k * h, np.array([X[0], X[1], X[2], X[3]]))
    return t_arr[:n], states[:n], outputs[:n], log[:n], n, bad


# --- exact delays: the interaction force from the simulated history (interaction.delay = "exact") ---

cdef inline double _hermite(const double *Q, const double *W, int i, long k, double h, double s,
                            double q0) noexcept nogil:
    """q_i(s) from the stored steps 0..k: cubic Hermite from q and qdot; q_i(0) before t = 0.

    A time past step k (a delay shorter than the stage offset) reads step k.
    """
    if s <= 0.0:
        return q0
    cdef long m = <long>floor(s / h)
    if m >= k:
        return Q[2 * k + i]
    cdef double th = s / h - m
    cdef double th2 = th * th, th3 = th2 * th
    return ((2 * th3 - 3 * th2 + 1) * Q[2 * m + i] + (th3 - 2 * th2 + th) * h * W[2 * m + i]
            + (-2 * th3 + 3 * th2) * Q[2 * m + 2 + i] + (th3 - th2) * h * W[2 * m + 2 + i])


cdef inline void _delayed(const double *Q, const double *W, long k, double h, double t, const exo_params *p,
                          const double *x0, double *qdel) noexcept nogil:
    """qdel[2 i + j] = q_i(t - r_ij) from the history."""
    cdef int i, j
    for i in range(2):
        for j in range(2):
            qdel[2 * i + j] = _hermite(Q, W, i, k, h, t - p.r[i][j], x0[2 * i])


def run_delayed(str mode, str variant, params, x0, double h, long n_steps, long decimate, long k_on):
    """`run` with the interaction force from the true delayed angles (history interpolated in each stage)."""
    cdef delayed_fn f = delayed_pointer(f"rhsd_{mode}_{variant}")
    cdef delayed_fn rec = delayed_pointer(f"recordd_{mode}_{variant}")
    if f == NULL or rec == NULL:
        raise KeyError(f"no exact-delay kernels for {mode!r}, {variant!r}")
    cdef exo_params p
    _load_params(params, &p)
    cdef int n = len(MODES[mode])
    x_arr, t_arr, states, outputs = loop_buffers(f"mode {mode!r}", n, N_OUT, x0, n_steps, decimate)
    cdef double[::1] x = x_arr
    hist_q = np.empty((n_steps + 1, 2))
    hist_w = np.empty((n_steps + 1, 2))
    cdef double[::1] tv = t_arr
    cdef double[:, ::1] xs = states
    cdef double[:, ::1] ys = outputs
    cdef double[:, ::1] hq = hist_q
    cdef double[:, ::1] hw = hist_w
    cdef double xinit[4]
    cdef double qdel[4]
    cdef double *work = <double *>malloc((5 * n + N_OUT) * sizeof(double))
    if work == NULL:
        raise MemoryError()
    cdef double *k1 = work
    cdef double *k2 = work + n + N_OUT
    cdef double *k3 = k2 + n
    cdef double *k4 = k3 + n
    cdef double *st = k4 + n
    cdef long k = 0, s = 0, bad_k = -1
    cdef int i, j, on, finite
    cdef double t, half = 0.5 * h
    for i in range(4):
        xinit[i] = x[i]
    with nogil:
        while True:
            t = k * h
            on = k >= k_on
            for i in range(2):
                hq[k, i] = x[2 * i]
                hw[k, i] = x[2 * i + 1]
            if k % decimate == 0:
                tv[s] = t
                for i in range(n):
                    xs[s, i] = x[i]
            _delayed(&hq[0, 0], &hw[0, 0], k, h, t, &p, xinit, qdel)
            rec(t, &x[0], &p, on, qdel, work)
            if k % decimate == 0:
                for j in range(N_OUT):
                    ys[s, j] = work[n + j]
                s += 1
            if k == n_steps:
                break
            for i in range(n):
                st[i] = x[i] + half * k1[i]
            _delayed(&hq[0, 0], &hw[0, 0], k, h, t + half, &p, xinit, qdel)
            f(t + half, st, &p, on, qdel, k2)
            for i in range(n):
                st[i] = x[i] + half * k2[i]
            f(t + half, st, &p, on, qdel, k3)
            for i in range(n):
                st[i] = x[i] + h * k3[i]
            _delayed(&hq[0, 0], &hw[0, 0], k, h, t + h, &p, xinit, qdel)
            f(t + h, st, &p, on, qdel, k4)
            finite = 1
            for i in range(n):
                x[i] = x[i] + (h / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
                if not isfinite(x[i]):
                    finite = 0
            if not finite:
                bad_k = k + 1
                break
            k += 1
    free(work)
    bad = None if bad_k < 0 else (bad_k * h, np.asarray(x).copy())
    return t_arr[:s], states[:s], outputs[:s], s, bad
