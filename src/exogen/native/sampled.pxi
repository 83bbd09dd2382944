# A run's sampled-data hook (native/loop.h exo_sampler): the generated embedded controller
# (NAME_controller.c) every n_sub steps on measured angles, its torque held in the driven plant's state.
# Included by _native.pyx after native/loop.pxi.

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
