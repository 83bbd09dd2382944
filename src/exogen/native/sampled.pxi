# The sampled-data hook of the run loop: the generated embedded controller (NAME_controller.c) every
# n_sub steps on measured angles, its torque held in the driven plant's state. Included by _native.pyx.

cdef struct Sampler:
    long n_sub               # plant steps per controller sample
    int joints
    int u_index              # first entry of the held torque in the driven plant's state
    void *ctrl               # the controller's state and parameters (NAME_controller, _params)
    const void *cparams
    ctrl_step_fn step
    ctrl_log_fn log
    const double *noise      # (samples, joints) angle noise
    double quantum           # encoder resolution (0: none)
    const double *amp        # the sinusoidal reference (section 6.1), per joint
    const double *freq
    const double *offset
    int status               # the last sample's status (NAME_OK, ...)
    long faults              # samples whose status was not OK


cdef inline void sample(Sampler *smp, long k, double h, double *x) noexcept nogil:
    """One controller sample at step k: measure, the reference at t = k h, step, hold the torque."""
    cdef double q[MAX_JOINTS]
    cdef double w[MAX_JOINTS]
    cdef double qd[3 * MAX_JOINTS]
    cdef double tau[MAX_JOINTS]
    cdef int i, J = smp.joints
    cdef long j = k // smp.n_sub     # the noise has a row per sample (Controller.sampler checks the count)
    cdef double t = k * h, s, c
    for i in range(J):
        q[i] = x[2 * i] + smp.noise[j * J + i]
        if smp.quantum > 0:
            q[i] = smp.quantum * floor(q[i] / smp.quantum + 0.5)
        w[i] = x[2 * i + 1]
        s, c = sin(smp.freq[i] * t), cos(smp.freq[i] * t)
        qd[i] = smp.amp[i] * s + smp.offset[i]
        qd[J + i] = smp.amp[i] * smp.freq[i] * c
        qd[2 * J + i] = -smp.amp[i] * smp.freq[i] * smp.freq[i] * s
    smp.status = smp.step(smp.ctrl, smp.cparams, q, w, qd, qd + J, qd + 2 * J, tau)
    if smp.status != 0:
        smp.faults += 1
    for i in range(J):
        x[smp.u_index + i] = tau[i]


cdef inline void sampler_log(const Sampler *smp, double *out) noexcept nogil:
    smp.log(smp.ctrl, out)


cdef class _Sampled:
    """A run's sampler: the controller it calls, the noise and the reference it reads (Controller.sampler)."""
    cdef Sampler s
    cdef readonly int n_log
    cdef readonly long samples
    cdef object keep

    @property
    def faults(self):
        """Samples whose status was not OK."""
        return self.s.faults
