# cython: language_level=3, boundscheck=False, wraparound=False, cdivision=True, initializedcheck=False
"""exogen's compiled runtime: every model's generated kernels, one RK4 step and one run loop over them.

The kernels come from a model's compiled kernel table (native/table.h, a
Kernels) by index, the rows of its NAME_meta.py's tables (exogen.models
reads those); nothing here knows a model, a layout or a kernel name. Everything per step runs without
the GIL and without allocation; all state lives in the arguments or in the
Stepper, so two runs in two threads share nothing.

These functions trust their callers (exogen.models, simulate, batch) to have
checked types, shapes and finiteness; each still checks the sizes it
indexes with, so that no call can read or write out of bounds.
"""
import numpy as np

cimport cython
cimport numpy as cnp
from cpython.long cimport PyLong_AsLongAndOverflow
from libc.math cimport NAN, cos, floor, isfinite, sin
from libc.stdlib cimport free, malloc
from libc.string cimport memcpy, memset

cnp.import_array()

include "native/table.pxi"
include "native/metrics.pxi"
include "native/reference.pxi"
include "native/loop.pxi"
include "native/sampled.pxi"

cdef enum:
    MAX_JOINTS = EXO_MAX_JOINTS


cdef class Kernels:
    """One model's compiled kernel table (native/table.h), kept with the library that holds it (exogen.models.build).

    address: what the library's exo_model_table_get() returned; lib: the loaded library, kept alive."""
    cdef const ModelTable *t
    cdef object lib

    def __cinit__(self, size_t address, lib):
        self.t = <const ModelTable *>_table_at(address, 0)
        self.lib = lib

    @property
    def hash(self):
        """The derivation hash the table was compiled with."""
        return self.t.hash.decode()

    @property
    def name(self):
        return self.t.name.decode()

    @property
    def joints(self):
        return self.t.joints

    @property
    def sizes(self):
        """(params_size, n_blocks, n_loops)."""
        return self.t.params_size, self.t.n_blocks, self.t.n_loops

    def __repr__(self):
        return f"<exogen kernels of model {self.name!r}, {self.t.joints} joints>"

cdef extern from *:
    """
    /* The copy of the closed loops and the loop (EXO_HOT) this CPU runs: GCC's target_clones resolver tests
     * the same x86-64 levels in this order; "portable" when the build made one copy only (setup.py). */
    static const char *exo_scalar_copy(void) {
    #if defined(EXO_CLONES) && defined(__GNUC__) && defined(__x86_64__)
        __builtin_cpu_init();
        if (__builtin_cpu_supports("x86-64-v3")) return "x86-64-v3";
        return "default";
    #else
        return "portable";
    #endif
    }
    """
    const char *exo_scalar_copy()


def scalar_copy():
    """Which copy of the scalar core this CPU runs: x86-64-v3, default, or portable (one copy)."""
    return exo_scalar_copy().decode()
include "native/controller.pxi"
include "native/feedback.pxi"


def indices(double[::1] t, double[:, ::1] e):
    """IAE = int |e| dt (30), ISE = int e^2 dt (31), RMSE = sqrt(mean e^2) (32) per column of e (samples, J).

    Returns (IAE, ISE, RMSE), arrays (J,): the batch's compiled metrics, on stored samples.
    """
    cdef Py_ssize_t m = e.shape[0], J = e.shape[1], k
    if t.shape[0] != m or m == 0 or J == 0:
        raise ValueError(f"indices need matching samples: t has {t.shape[0]}, e has {m} x {J}")
    met, prev = np.zeros(6 * J), np.zeros(J)
    cdef double[::1] mv = met
    cdef double[::1] pv = prev
    cdef double zero = 0.0
    with nogil:
        for k in range(m):
            exo_metrics_step(1, <int>J, k > 0, t[k] - t[k - 1] if k > 0 else 0.0, &e[k, 0], &pv[0], &zero,
                             &zero, &mv[0])
    return met[:J].copy(), met[J:2 * J].copy(), np.sqrt(met[2 * J:3 * J] / m)


cdef const unsigned char *_record(Kernels model, object raw, Py_ssize_t count=1) except NULL:
    """The bytes of `count` parameter records of `model` (a C-contiguous uint8 array), checked by size."""
    cdef const unsigned char[::1] view = raw
    cdef Py_ssize_t size = <Py_ssize_t>model.t.params_size
    if view.shape[0] != count * size or view.shape[0] == 0:
        raise ValueError(f"parameter records of model {model.name}: expected {count} x {size} bytes, "
                         f"got {view.shape[0]}")
    return &view[0]


def block(Kernels model, int index, double[::1] inp, raw, int n_out):
    """Evaluate model kernel `index` of `model` at one input vector; a new array of n_out values."""
    if not 0 <= index < model.t.n_blocks:
        raise IndexError(f"model {model.name} has no model kernel {index}")
    cdef block_fn f = model.t.blocks[index]
    cdef const unsigned char *p = _record(model, raw)
    result = np.empty(n_out)
    cdef double[::1] out = result
    with nogil:
        f(&inp[0], p, &out[0])
    return result


def closed_loop(Kernels model, int index, double t, double[::1] state, raw, int dist_on, int n_out, qdel,
                _Reference reference not None, ref_at=None):
    """(dx, outputs) of closed loop `index` at one state; qdel: the delayed angles (None: Taylor); ref_at:
    the kernel's reference input (q_d, qdot_d, qddot_d, 3 joints numbers) in place of reference's at t."""
    cdef const unsigned char *p = _record(model, raw)
    cdef Reference rr = reference.bound(p)
    cdef double ref[3 * MAX_JOINTS]
    cdef System s
    _system(&s, model, index, p, state.shape[0], n_out, model.t.joints, 0.0, 0, reference)
    s.ref = &rr
    cdef double[::1] d
    cdef const double *dp = NULL
    if qdel is not None:
        d = qdel
        dp = &d[0]
    dx, out, consts = np.empty(state.shape[0]), np.empty(n_out), np.empty(max(s.n_consts, 1))
    cdef double[::1] dv = dx
    cdef double[::1] ov = out
    cdef double[::1] cv = consts
    cdef double trig[2 * EXO_MAX_ANGLES]
    cdef double[::1] at
    reference_eval(&rr, t, ref)
    if ref_at is not None:
        at = ref_at
        if at.shape[0] != 3 * model.t.joints:
            raise ValueError(f"ref_at: expected {3 * model.t.joints} numbers (q_d, qdot_d, qddot_d per joint)")
        for i in range(at.shape[0]):
            ref[i] = at[i]
    with nogil:
        trig_at(&s, &state[0], trig)
        s.consts(p, &cv[0])
        s.f(t, &state[0], &cv[0], dist_on, trig, ref, dp, &dv[0], &ov[0])
    return dx, out


cdef int _system(System *s, Kernels model, int index, const void *p, int n, int n_out, int joints, double h,
                 long k_on, _Reference reference) except -1:
    if not 0 <= index < model.t.n_loops:
        raise IndexError(f"model {model.name} has no closed loop {index}")
    cdef const LoopEntry *e = &model.t.loops[index]
    s.f, s.consts = e.f, e.consts
    s.n_consts = s.consts(NULL, NULL)
    if joints > MAX_JOINTS or joints < 1 or n < 2 * joints or reference is None or reference.joints != joints:
        raise ValueError(f"{joints} joints, {n} states, a reference of as many joints: at most {MAX_JOINTS} joints")
    if not 0 <= e.n_angles <= EXO_MAX_ANGLES or any(not 0 <= e.angles[a] < n for a in range(e.n_angles)):
        raise ValueError(f"closed loop {index} of model {model.name}: its angle states do not fit {n} states")
    s.n_angles = e.n_angles
    for a in range(e.n_angles):
        s.angles[a] = e.angles[a]
    s.p, s.n, s.n_out, s.h, s.k_on, s.delay, s.ref = p, n, n_out, h, k_on, NULL, NULL
    return 0


cdef class _Delay:
    """The exact-delay ring of a run (interaction.delay = "exact"): owns its memory."""
    cdef Delay d
    cdef object keep

    def __cinit__(self, int joints, double[::1] r, double[::1] x0, double h):
        if r.shape[0] != 2 * joints or x0.shape[0] < 2 * joints or joints > MAX_JOINTS:
            raise ValueError("exact delays: r needs 2 entries per joint")
        self.keep = np.asarray(r).copy()
        cdef double[::1] rv = self.keep
        self.d.joints = joints
        self.d.size = <long>(np.max(np.asarray(r)) / h) + 3
        self.d.q = <double *>malloc(self.d.size * joints * sizeof(double))
        self.d.w = <double *>malloc(self.d.size * joints * sizeof(double))
        if self.d.q == NULL or self.d.w == NULL:
            raise MemoryError()
        self.d.r = &rv[0]
        for i in range(joints):
            self.d.q0[i] = x0[2 * i]

    def __dealloc__(self):
        free(self.d.q)
        free(self.d.w)


cdef bint _floats(object tau, int J, double *v):
    """v[0 .. J - 1] = tau when it is a 1-D float64 ndarray or a list or tuple of J floats; 0 otherwise."""
    cdef char *data
    cdef Py_ssize_t stride
    cdef int i
    if cnp.PyArray_CheckExact(tau):
        if (cnp.PyArray_TYPE(<cnp.ndarray>tau) != cnp.NPY_DOUBLE or cnp.PyArray_NDIM(<cnp.ndarray>tau) != 1
                or cnp.PyArray_DIM(<cnp.ndarray>tau, 0) != J):
            return 0
        data, stride = cnp.PyArray_BYTES(<cnp.ndarray>tau), cnp.PyArray_STRIDE(<cnp.ndarray>tau, 0)
        for i in range(J):
            v[i] = (<double *>(data + i * stride))[0]
        return 1
    if (type(tau) is not list and type(tau) is not tuple) or len(tau) != J:
        return 0
    for i in range(J):
        item = tau[i]
        if type(item) is not float:
            return 0
        v[i] = <double>item
    return 1


def _torque(tau):
    """tau as a float64 ndarray, or TypeError naming it (Stepper.drive's slow path: not a float64 vector)."""
    if isinstance(tau, (str, bytes, bool, np.bool_)) or tau is None:
        raise TypeError(f"tau: expected numbers (one per joint), got {type(tau).__name__}")
    try:
        arr = np.asarray(tau, dtype=np.float64)
    except OverflowError:
        raise ValueError("tau: a number too large for a float") from None
    except (TypeError, ValueError):
        raise TypeError(f"tau: expected numbers (one per joint), got {type(tau).__name__}") from None
    if arr.ndim != 1:
        raise ValueError(f"tau: expected one number per joint (a vector), got shape {arr.shape}")
    return arr


cdef enum:
    GIL_STEPS = 16            # Stepper.step(n) releases the GIL only for more steps than this


cdef class Run:
    """What one compiled run integrates, the boundary's typed spec (docs/design.md section 9): closed loop
    `index` of `model`, its parameter record (raw: the record's bytes, the model's size), the initial state
    x0 (float64, one axis, at least two entries per joint), n_out outputs per sample, the step h [s], the
    load's first step k_on, the exact delays (a _Delay, or None: Taylor), the sampled controller (a _Sampled,
    or None) and the reference (a _Reference of the model's joints). Checked by type, shape and dtype here,
    so that Stepper and run take it as it is."""
    cdef readonly Kernels model
    cdef readonly int index, n_out, joints
    cdef readonly object raw
    cdef readonly object x0
    cdef readonly double h
    cdef readonly long k_on
    cdef readonly _Delay delay
    cdef readonly _Sampled sampler
    cdef readonly _Reference reference

    def __init__(self, Kernels model not None, int index, raw, x0, *, int n_out, double h, long k_on,
                 _Reference reference not None, _Delay delay=None, _Sampled sampler=None):
        if not 0 <= index < model.t.n_loops:
            raise IndexError(f"model {model.name} has no closed loop {index}")
        _record(model, raw)
        if not isinstance(x0, np.ndarray) or x0.dtype != np.float64 or x0.ndim != 1:
            raise TypeError(f"x0: expected a float64 vector, got {type(x0).__name__} "
                            f"{getattr(x0, 'dtype', '')} {getattr(x0, 'shape', '')}")
        if x0.shape[0] < 2 * model.t.joints or not np.all(np.isfinite(x0)):
            raise ValueError(f"x0: {x0.shape[0]} states; expected finite numbers, at least two per joint "
                             f"({model.t.joints} joints)")
        if not (h > 0 and h < float("inf")) or n_out < 0 or k_on < 0:
            raise ValueError(f"h = {h!r} s must be finite and > 0, n_out = {n_out} and k_on = {k_on} >= 0")
        if reference.joints != model.t.joints:
            raise ValueError(f"the reference has {reference.joints} joints, model {model.name} {model.t.joints}")
        self.model, self.index, self.n_out, self.joints = model, index, n_out, model.t.joints
        self.raw = np.frombuffer(bytes(raw), dtype=np.uint8).copy()
        self.x0 = np.array(x0, dtype=np.float64)
        self.h, self.k_on, self.reference, self.delay, self.sampler = h, k_on, reference, delay, sampler


cdef class Stepper:
    """One closed loop advanced step by step from Python: the run loop of `run`, the same numbers bit for bit.

    spec: the Run (the closed loop, its record, x0, h, k_on, delays, sampler, reference); n_steps: the run's
    length; u_index: the first entry of the held torque in a driven plant's state (drive(); -1: none).
    """
    cdef System s
    cdef Reference rr
    cdef Track *tr
    cdef Sampler *smp
    cdef double *buf
    cdef double *x
    cdef double *work
    cdef double *trig
    cdef object keep
    cdef readonly long k
    cdef readonly long n_steps
    cdef readonly int n
    cdef int joints, u_index

    def __cinit__(self, Run spec not None, long n_steps, int u_index=-1):
        cdef Kernels model = spec.model
        cdef _Delay delay = spec.delay
        cdef _Sampled sampler = spec.sampler
        cdef _Reference reference = spec.reference
        cdef double[::1] x0 = spec.x0
        cdef int joints = spec.joints
        self.keep = (spec.raw.copy(), delay, sampler, reference, model)
        cdef const unsigned char[::1] own = self.keep[0]
        _system(&self.s, model, spec.index, &own[0], x0.shape[0], spec.n_out, joints, spec.h, spec.k_on, reference)
        self.rr = reference.bound(&own[0])
        self.s.ref = &self.rr
        if delay is not None:
            self.s.delay = &delay.d
        if sampler is not None and sampler.samples < n_steps // sampler.s.n_sub + 1:
            raise ValueError(f"the sampler has {sampler.samples} noise rows, the run takes more")
        self.smp = NULL if sampler is None else &sampler.s
        if sampler is not None:
            sampler.s.ref = &self.rr
        self.n, self.k, self.n_steps = x0.shape[0], 0, n_steps
        if not (u_index == -1 or (sampler is None and 2 * joints <= u_index <= self.n - joints)):
            raise ValueError(f"u_index {u_index}: the held torque's {joints} entries must follow the plant's state")
        self.joints, self.u_index = joints, u_index
        cdef int n = self.n
        cdef long size = work_size(n, spec.n_out, joints, self.s.n_consts)
        self.buf = <double *>malloc((n + size + trig_size(self.s.n_angles, joints)) * sizeof(double))
        if self.buf == NULL:
            raise MemoryError()
        self.x, self.work = self.buf, self.buf + n
        self.trig = self.work + size
        for i in range(n):
            self.x[i] = x0[i]
        trig_start(&self.s, 0, self.x, self.trig, self.work)

    def __dealloc__(self):
        free(self.buf)

    # not a binding function: the attribute is a builtin method, called with no bound-method object between
    @cython.binding(False)
    @cython.embedsignature(True)
    @cython.embedsignature.format("clinic")
    def step(self, n=1):
        """Advance n steps (default 1, never past the run's end); returns the number taken, or raises
        exogen.SimulationDiverged when the state stops being finite. Runs of more than GIL_STEPS steps
        release the GIL; a shorter one costs less than releasing it would."""
        return self._advance(n)

    @cython.binding(False)
    @cython.embedsignature(True)
    @cython.embedsignature.format("clinic")
    def drive(self, tau, n=1):
        """Hold the torque tau (the driven plant's u: joints finite numbers) and advance n steps, as step(n);
        a bad tau raises before anything is written."""
        cdef double v[MAX_JOINTS]
        cdef int i
        if self.u_index < 0:
            raise ValueError("this closed loop has no held torque (a driven plant's, u_index)")
        if not _floats(tau, self.joints, v):
            tau = _torque(tau)
            if not _floats(tau, self.joints, v):
                raise ValueError(f"tau: expected {self.joints} numbers (one per joint), got shape {tau.shape}")
        for i in range(self.joints):
            if not isfinite(v[i]):
                raise ValueError(f"tau: must be finite, got {[v[j] for j in range(self.joints)]}")
        for i in range(self.joints):
            self.x[self.u_index + i] = v[i]
        return self._advance(n)

    def set_state(self, x):
        """Overwrite the state (n finite numbers) at the current step; the trig and reference carried from
        step to step restart from it (exo_trig_start). An exact-delay history keeps its past."""
        cdef double[::1] v
        cdef int i
        try:
            v = np.ascontiguousarray(x, dtype=np.float64).reshape(-1)
        except OverflowError:
            raise ValueError("state: a number too large for a float") from None
        except (TypeError, ValueError):
            raise TypeError(f"state: expected {self.n} numbers, got {type(x).__name__}") from None
        if np.ndim(x) != 1 or v.shape[0] != self.n or not np.all(np.isfinite(v)):
            raise ValueError(f"state: expected {self.n} finite numbers, got shape {np.shape(x)}"
                             f"{'' if np.all(np.isfinite(v)) else ' with a non-finite entry'}")
        for i in range(self.n):
            self.x[i] = v[i]
        trig_start(&self.s, self.k, self.x, self.trig, self.work)

    cdef object _advance(self, n):
        cdef int over = 0
        cdef long m = -1, k0 = self.k, k, end
        if type(n) is int:
            m = PyLong_AsLongAndOverflow(n, &over)
        if m < 0 or over:
            m = self._count(n)
        end = self.k + m if m < self.n_steps - self.k else self.n_steps
        if end - self.k > GIL_STEPS:
            with nogil:
                k = advance(&self.s, self.x, self.k, end, self.n_steps, NULL, NULL, self.smp, self.work, self.trig)
        else:
            k = advance(&self.s, self.x, self.k, end, self.n_steps, NULL, NULL, self.smp, self.work, self.trig)
        self.k = -k if k < 0 else k
        if k < 0:
            from .errors import SimulationDiverged
            raise SimulationDiverged(self.k * self.s.h, self.state, None)
        return self.k - k0

    def _count(self, n):
        """step()'s n when it is not an int in 0..LONG_MAX: a whole number >= 0 (huge: the rest of the run)."""
        if type(n) is not int and (isinstance(n, bool) or not isinstance(n, np.integer)):
            raise TypeError(f"n must be a whole number >= 0, got {type(n).__name__}")
        if n < 0:
            raise ValueError(f"n must be a whole number >= 0, got {n}")
        return self.n_steps if n > 1 << 62 else int(n)

    @property
    def state(self):
        """A copy of the current closed-loop state."""
        return np.array(<double[:self.n]>self.x)

    def outputs(self):
        """The recorded outputs at the current state, as `run` stores them."""
        with nogil:
            record_outputs(&self.s, self.k, self.x, self.work, self.trig)
        return np.array(<double[:self.s.n_out]>(self.work + self.n))

    def set_record(self, raw):
        """Overwrite the parameter record (raw: a record's bytes, this model's size) at the current step: the
        kernel's constants, the trig and the reference restart from it (exo_trig_start), as after set_state. A
        run whose record changes between chunks of steps (exogen.sim.schedule) calls it between segment() calls."""
        cdef const unsigned char[::1] new = np.frombuffer(bytes(raw), dtype=np.uint8)
        cdef unsigned char[::1] own = self.keep[0]
        if new.shape[0] != own.shape[0]:
            raise ValueError(f"record: {new.shape[0]} bytes, this model's record has {own.shape[0]}")
        own[:] = new
        self.rr = (<_Reference>self.keep[3]).bound(&own[0])
        trig_start(&self.s, self.k, self.x, self.trig, self.work)

    def record(self, long decimate):
        """Run from step 0 to the end, storing every decimate-th step (simulate()): segment() of a fresh
        Stepper to the end."""
        if self.k != 0:
            raise ValueError("record() runs a fresh Stepper")
        return self.segment(self.n_steps + 1, decimate)

    def segment(self, long k_end, long decimate):
        """Run from the current step to step k_end (n_steps + 1: the end, its last sample recorded), storing
        the steps k with k % decimate == 0: (t, states, outputs, log, bad); log the sampler's per sample (or
        None); bad None or (t, state) of the first non-finite state, after which nothing is stored."""
        if decimate < 1 or not self.k <= k_end <= self.n_steps + 1:
            raise ValueError(f"segment: decimate >= 1 and k_end in {self.k}..{self.n_steps + 1}")
        cdef int n = self.n
        cdef long k0 = self.k
        # the multiples of decimate in [k0, k_end): those below k_end less those below k0 (no negative division)
        samples = (k_end + decimate - 1) // decimate - (k0 + decimate - 1) // decimate
        t_arr, states, outputs = np.empty(samples), np.empty((samples, n)), np.empty((samples, self.s.n_out))
        log = None if self.smp == NULL else np.empty((samples, self.keep[2].n_log))
        if samples == 0:
            return t_arr, states, outputs, log, None
        cdef double[::1] tv = t_arr
        cdef double[:, ::1] xs = states
        cdef double[:, ::1] ys = outputs
        cdef double[:, ::1] lg
        cdef Store st
        st.decimate, st.count, st.t, st.x, st.y, st.log, st.n_log = decimate, 0, &tv[0], &xs[0, 0], &ys[0, 0], NULL, 0
        if log is not None:
            lg = log
            st.log, st.n_log = &lg[0, 0], lg.shape[1]
        cdef long k
        with nogil:
            k = advance(&self.s, self.x, k0, k_end, self.n_steps, &st, NULL, self.smp, self.work, self.trig)
        self.k = (k_end if k_end <= self.n_steps else self.n_steps) if k >= 0 else -k
        m = st.count
        bad = None if k >= 0 else (-k * self.s.h, self.state)
        return t_arr[:m], states[:m], outputs[:m], None if log is None else log[:m], bad


def run(Run spec not None, long n_steps, long decimate):
    """Integrate n_steps of RK4 from spec.x0, storing every decimate-th step: a fresh Stepper's record()."""
    if n_steps < 1:
        raise ValueError("n_steps must be >= 1")
    return Stepper(spec, n_steps).record(decimate)


def _vector(name, value, dtype, size):
    """value as a C-contiguous vector of dtype and size, or TypeError/ValueError naming it."""
    if not isinstance(value, np.ndarray) or value.dtype != dtype or value.ndim != 1:
        raise TypeError(f"{name}: expected a {np.dtype(dtype).name} vector, got {type(value).__name__} "
                        f"{getattr(value, 'dtype', '')}")
    if value.shape[0] != size:
        raise ValueError(f"{name}: {value.shape[0]} entries, expected {size}")
    return np.ascontiguousarray(value)


cdef class Batch:
    """What a batch of N compiled runs integrates, the boundary's typed spec (docs/design.md section 9): the
    closed loops `ideal` and `extended` of `model`, N records (raw: their bytes), which run takes the extended
    loop (use_extended, uint8, N), the step h [s], n_steps, each run's load step k_on (int64, N), decimate,
    n_out outputs, where each joint's q and q_d sit in the state and outputs (q_index, qd_index, int32) and
    the reference. Checked by type, shape and dtype here."""
    cdef readonly Kernels model
    cdef readonly int ideal, extended, n_out
    cdef readonly object raw, use_extended, k_on, q_index, qd_index
    cdef readonly double h
    cdef readonly long n_steps, decimate
    cdef readonly _Reference reference

    def __init__(self, Kernels model not None, int ideal, int extended, raw, *, use_extended, double h,
                 long n_steps, k_on, long decimate, int n_out, q_index, qd_index, _Reference reference not None):
        for index in (ideal, extended):
            if not 0 <= index < model.t.n_loops:
                raise IndexError(f"model {model.name} has no closed loop {index}")
        cdef Py_ssize_t N = len(k_on) if hasattr(k_on, "__len__") else -1
        _record(model, raw, N)
        joints = model.t.joints
        self.use_extended = _vector("use_extended", use_extended, np.uint8, N)
        self.k_on = _vector("k_on", k_on, np.int_, N)
        self.q_index = _vector("q_index", q_index, np.intc, joints)
        self.qd_index = _vector("qd_index", qd_index, np.intc, joints)
        if not (h > 0 and h < float("inf")) or n_steps < 1 or decimate < 1 or n_out < 0:
            raise ValueError(f"h = {h!r} s finite and > 0, n_steps = {n_steps} and decimate = {decimate} >= 1, "
                             f"n_out = {n_out} >= 0")
        if reference.joints != joints:
            raise ValueError(f"the reference has {reference.joints} joints, model {model.name} {joints}")
        self.model, self.ideal, self.extended, self.raw = model, ideal, extended, raw
        self.h, self.n_steps, self.decimate, self.n_out, self.reference = h, n_steps, decimate, n_out, reference


def run_batch_chunk(Batch spec not None, double[:, ::1] x, traj, double[:, ::1] met, double[::1] t_bad,
                    Py_ssize_t start, Py_ssize_t stop):
    """Runs start..stop of a batch, in place on x (N, n), met (N, 6 joints), t_bad (N,), traj or None.

    Each run is `run`'s loop with its record, its kernel (closed loop `ideal`, or `extended` where
    use_extended[i]), its k_on and the reference (a sine's from its own record), so its numbers equal
    simulate()'s bit for bit. Releases the GIL: call it from several threads on disjoint ranges.
    """
    cdef Kernels model = spec.model
    cdef int ideal = spec.ideal, extended = spec.extended, n_out = spec.n_out
    cdef double h = spec.h
    cdef long n_steps = spec.n_steps, decimate = spec.decimate
    cdef _Reference reference = spec.reference
    cdef const unsigned char[::1] use_extended = spec.use_extended
    cdef const long[::1] k_on = spec.k_on
    cdef const int[::1] q_index = spec.q_index
    cdef const int[::1] qd_index = spec.qd_index
    cdef Py_ssize_t N = x.shape[0], size = <Py_ssize_t>model.t.params_size
    cdef const unsigned char *pp = _record(model, spec.raw, N)
    cdef int n = x.shape[1], joints = q_index.shape[0], i
    if not (met.shape[0] == N and met.shape[1] == 6 * joints and t_bad.shape[0] == N and k_on.shape[0] == N
            and 0 <= start <= stop <= N):
        raise ValueError("batch buffers disagree with the number of runs")
    cdef System s
    cdef Reference rr
    _system(&s, model, ideal, pp, n, n_out, joints, h, 0, reference)
    cdef loop_fn f_ideal = s.f
    cdef consts_fn c_ideal = s.consts
    cdef int n_consts = s.n_consts
    _system(&s, model, extended, pp, n, n_out, joints, h, 0, reference)
    cdef loop_fn f_ext = s.f
    cdef consts_fn c_ext = s.consts
    n_consts = max(n_consts, s.n_consts)
    cdef double[:, :, ::1] tv
    cdef Store st
    cdef Store *stp = NULL
    if traj is not None:
        tv = traj
        if tv.shape[0] != N or tv.shape[1] != n_steps // decimate + 1 or tv.shape[2] != n:
            raise ValueError("trajectory buffer has the wrong shape")
        stp = &st
    cdef Track tr
    tr.joints = joints
    for i in range(joints):
        tr.q_index[i], tr.qd_index[i] = q_index[i], qd_index[i]
    cdef long wsize = work_size(n, n_out, joints, n_consts)
    cdef double *work = <double *>malloc((wsize + trig_size(s.n_angles, joints) + n_steps // decimate + 1)
                                         * sizeof(double))
    if work == NULL:
        raise MemoryError()
    cdef double *trig = work + wsize
    cdef double *tbuf = trig + trig_size(s.n_angles, joints)
    cdef Py_ssize_t r
    cdef long k
    with nogil:
        for r in range(start, stop):
            s.p, s.k_on = pp + r * size, k_on[r]
            s.f = f_ext if use_extended[r] else f_ideal
            s.consts = c_ext if use_extended[r] else c_ideal
            if stp != NULL:
                st.decimate, st.count, st.t, st.x, st.y, st.log = decimate, 0, tbuf, &tv[r, 0, 0], NULL, NULL
            memset(&met[r, 0], 0, 6 * joints * sizeof(double))
            memset(tr.prev, 0, joints * sizeof(double))
            tr.met = &met[r, 0]
            t_bad[r] = NAN
            rr = reference.bound(pp + r * size)
            s.ref = &rr
            trig_start(&s, 0, &x[r, 0], trig, work)
            k = advance(&s, &x[r, 0], 0, n_steps + 1, n_steps, stp, &tr, NULL, work, trig)
            if k < 0:
                t_bad[r] = -k * h
    free(work)
