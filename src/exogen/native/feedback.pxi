# State feedback in the loop (native/feedback.h): tau = u_eq - K (x - x_eq) as a run's sampled-data hook
# over a model's embedded controller (its observers). Included by _native.pyx after native/controller.pxi.

cdef extern from "native/feedback.h" nogil:
    ctypedef struct FeedbackLaw "exo_feedback":
        int joints
        int source
        int track
        int do_ff
        double K[2 * EXO_MAX_JOINTS * EXO_MAX_JOINTS]
        double x_eq[2 * EXO_MAX_JOINTS]
        double u_eq[EXO_MAX_JOINTS]
        double tau_max[EXO_MAX_JOINTS]
        block_fn M
        block_fn c
        block_fn G
        const void *record
        void *inner
        const void *inner_p
        ctrl_step_fn inner_step
        ctrl_log_fn inner_log
        ctrl_set_fn inner_torque
        double tau[EXO_MAX_JOINTS]
    int feedback_step "exo_feedback_step"(void *ctrl, const void *p, const double *q, const double *w,
                                          const double *qd, const double *qdd, const double *qddd, double *tau)
    int feedback_log "exo_feedback_log"(const void *ctrl, double *out)


cdef class Feedback:
    """The state-feedback law of a run (exogen.sim.feedback): K (joints, 2 joints), x_eq, u_eq, tau_max; source 0
    the measured state, 1 the HGO's estimate; track: x_eq, u_eq along the reference (the blocks M, c, G at
    rows blocks of model on record raw); do_ff: minus M tauhat. inner: the Controller running the observers."""
    cdef FeedbackLaw f
    cdef object keep

    def __cinit__(self, Kernels model, Controller inner, double[:, ::1] K, double[::1] x_eq, double[::1] u_eq,
                  double[::1] tau_max, int source, int track, int do_ff, raw, int[::1] blocks):
        cdef int J = inner.joints, i, j
        if (J != model.t.joints or K.shape[0] != J or K.shape[1] != 2 * J or x_eq.shape[0] != 2 * J
                or u_eq.shape[0] != J or tau_max.shape[0] != J or blocks.shape[0] != 3 or inner.n_log != 7 * J):
            raise ValueError(f"feedback: K ({J}, {2 * J}), x_eq {2 * J}, u_eq and tau_max {J} numbers")
        if any(not 0 <= blocks[i] < model.t.n_blocks for i in range(3)) or source not in (0, 1):
            raise ValueError("feedback: blocks of the model, source 0 or 1")
        own = np.frombuffer(bytes(raw), dtype=np.uint8).copy()
        cdef const unsigned char *p = _record(model, own)
        self.keep = (inner, own, model)
        self.f.joints, self.f.source, self.f.track, self.f.do_ff = J, source, track != 0, do_ff != 0
        for i in range(J):
            for j in range(2 * J):
                self.f.K[i * 2 * J + j] = K[i, j]
            self.f.x_eq[2 * i], self.f.x_eq[2 * i + 1] = x_eq[2 * i], x_eq[2 * i + 1]
            self.f.u_eq[i], self.f.tau_max[i], self.f.tau[i] = u_eq[i], tau_max[i], 0.0
        self.f.M, self.f.c, self.f.G = model.t.blocks[blocks[0]], model.t.blocks[blocks[1]], model.t.blocks[blocks[2]]
        self.f.record = p
        self.f.inner, self.f.inner_p = inner.c, inner.p
        self.f.inner_step, self.f.inner_log, self.f.inner_torque = inner.step_, inner.log_, inner.torque_

    def step(self, double[::1] q, w, double[::1] qd, double[::1] qdd, double[::1] qddd):
        """One sample of the law (exo_feedback_step): (torque to hold, status); w, the measured qdot, is read
        with source 0 (the caller passes it there) and may be None with the HGO's estimate."""
        cdef int J = self.f.joints
        cdef double[::1] wv
        cdef const double *wp = NULL
        if q.shape[0] != J or qd.shape[0] != J or qdd.shape[0] != J or qddd.shape[0] != J:
            raise ValueError(f"q and the reference take {J} entries")
        if w is not None:
            wv = w
            if wv.shape[0] != J:
                raise ValueError(f"qdot takes {J} entries")
            wp = &wv[0]
        elif self.f.source == 0:
            raise ValueError("qdot: the state feedback fed the state reads the measured qdot")
        tau = np.empty(J)
        cdef double[::1] tv = tau
        status = feedback_step(&self.f, NULL, &q[0], wp, &qd[0], &qdd[0], &qddd[0], &tv[0])
        return tau, status

    def sampler(self, long n_sub, double[:, ::1] noise, double quantum, int u_index):
        """The run loop's sampled-data hook (Sampler) around this law, for one run."""
        cdef int J = self.f.joints
        if n_sub < 1 or noise.shape[1] != J:
            raise ValueError("sampler: n_sub >= 1 and noise per joint")
        cdef _Sampled out = _Sampled()
        out.keep = (self, np.asarray(noise))
        out.n_log, out.samples = 7 * J, noise.shape[0]
        out.s.n_sub, out.s.joints, out.s.u_index = n_sub, J, u_index
        out.s.ctrl, out.s.cparams, out.s.step, out.s.log = &self.f, NULL, feedback_step, feedback_log
        out.s.noise, out.s.quantum = &noise[0, 0], quantum
        out.s.ref = NULL
        out.s.status, out.s.faults = 0, 0
        return out
