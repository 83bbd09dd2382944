# The generated embedded controllers (NAME_controller.c, _f32.c) of every model, one class over all
# of them through the shims of the model's kernel table (native/table.h exo_ctrl_entry). Included by _native.pyx.


cdef class Controller:
    """One model's embedded controller in one precision, one board sample per step() (exogen.Controller).

    values: the parameters in the shim's order (generated meta "controller"/"param_values"); config,
    method, observer: the enums' numbers; q0: the first measured angles.
    """
    cdef void *c
    cdef void *p
    cdef ctrl_init_fn reset_
    cdef ctrl_step_fn step_
    cdef ctrl_log_fn log_
    cdef ctrl_set_fn set_
    cdef ctrl_set_fn torque_
    cdef object kernels                  # the model's Kernels: its library holds the shims
    cdef readonly int joints
    cdef readonly int n_log
    cdef readonly int status

    def __cinit__(self, Kernels model, int single, int joints, int n_log, double[::1] values, int config,
                  int method, int observer, double[::1] q0):
        if single not in (0, 1) or joints != model.t.joints or joints > MAX_JOINTS or q0.shape[0] != joints:
            raise ValueError(f"model {model.name} has no controller of {joints} joints")
        cdef const CtrlEntry *e = &model.t.ctrl[single]
        cdef ctrl_params_fn fill = e.params
        cdef ctrl_init_fn init = e.init
        self.reset_, self.step_, self.log_, self.set_, self.torque_ = e.reset, e.step, e.log, e.set_observer, e.set_torque
        self.joints, self.n_log, self.kernels = joints, n_log, model
        self.p = malloc(e.params_size)
        self.c = malloc(e.state_size)
        if self.p == NULL or self.c == NULL:
            raise MemoryError()
        memset(self.p, 0, e.params_size)      # members the shim does not set (law, K, ...): zero, the flatness law
        if fill(self.p, &values[0], config, method, observer) != 0:
            raise ValueError("controller parameters: Ts must be > 0 and the configuration known")
        init(self.c, self.p, &q0[0])

    def __dealloc__(self):
        free(self.c)
        free(self.p)

    def step(self, double[::1] q, w, double[::1] qd, double[::1] qdd, double[::1] qddd):
        """One sample: (torque to hold, status) from the measured q (and qdot, w) and the reference."""
        cdef double[::1] wv
        cdef const double *wp = NULL
        if w is not None:
            wv = w
            wp = &wv[0]
        tau = np.empty(self.joints)
        cdef double[::1] tv = tau
        self.status = self.step_(self.c, self.p, &q[0], wp, &qd[0], &qdd[0], &qddd[0], &tv[0])
        return tau, self.status

    def reset(self, double[::1] q):
        """Restart the observers from the measured angles q."""
        self.reset_(self.c, self.p, &q[0])

    def set_observer(self, double[::1] s):
        """Overwrite the observer state s (4 joints: qhat, what per joint, then z, then eta)."""
        self.set_(self.c, &s[0])

    def set_torque(self, double[::1] tau):
        """Overwrite the torque held since the last sample (joints entries: the observers' input over the next)."""
        if tau.shape[0] != self.joints:
            raise ValueError(f"tau: expected {self.joints} numbers")
        self.torque_(self.c, &tau[0])

    def log(self):
        """[observer state (4 joints), tauhat, tauhat_d, the torque held], as the sampled runs log it."""
        out = np.empty(self.n_log)
        cdef double[::1] ov = out
        self.log_(self.c, &ov[0])
        return out

    def sampler(self, long n_sub, double[:, ::1] noise, double quantum, int u_index):
        """The run loop's sampled-data hook (Sampler) around this controller, for one run; it tracks the
        reference of the Stepper it is given to (Stepper sets its ref)."""
        cdef int J = self.joints
        if n_sub < 1 or noise.shape[1] != J:
            raise ValueError("sampler: n_sub >= 1 and noise per joint")
        cdef _Sampled out = _Sampled()
        out.keep = (self, np.asarray(noise))
        out.n_log, out.samples = self.n_log, noise.shape[0]
        out.s.n_sub, out.s.joints, out.s.u_index = n_sub, J, u_index
        out.s.ctrl, out.s.cparams, out.s.step, out.s.log = self.c, self.p, self.step_, self.log_
        out.s.noise, out.s.quantum = &noise[0, 0], quantum
        out.s.ref = NULL
        out.s.status, out.s.faults = 0, 0
        return out

    def time_steps(self, long calls, double[::1] q, double[::1] qd, double[::1] qdd, double[::1] qddd):
        """Seconds for `calls` steps in a C loop, the first angle moving by 1e-6 rad a call (make bench)."""
        import time
        cdef double qm[MAX_JOINTS]
        cdef double tau[MAX_JOINTS]
        cdef long k
        cdef int i
        if q.shape[0] != self.joints or qd.shape[0] != self.joints:
            raise ValueError(f"q and the reference take {self.joints} entries")
        for i in range(self.joints):
            qm[i] = q[i]
        t0 = time.perf_counter()
        with nogil:
            for k in range(calls):
                qm[0] = q[0] + 1e-6 * (k % 100)
                self.step_(self.c, self.p, qm, qm, &qd[0], &qdd[0], &qddd[0], tau)
        return time.perf_counter() - t0
