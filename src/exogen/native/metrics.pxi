# The compiled tracking metrics (native/metrics.h), declared for _native.pyx and _lanes.pyx.

cdef extern from "native/metrics.h" nogil:
    void exo_metrics_step(int lanes, int joints, int trapezoid, double dt, const double *e, double *prev,
                          const double *on, const double *after, double *met)
