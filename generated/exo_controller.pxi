# GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`). Do not edit by hand.
# Cython declarations of the embedded controller (double: exo_, float: exof_).

cdef extern from "exo_controller.h" nogil:
    ctypedef double exo_real
    ctypedef struct exo_controller_model:
        exo_real m[2]
        exo_real l[2]
        exo_real d[2]
        exo_real I[2]
        exo_real g
    ctypedef struct exo_controller_params:
        exo_controller_model model
        exo_real kp[2]
        exo_real kd[2]
        exo_real alpha[2]
        exo_real theta[2]
        exo_real ref_amp[2]
        exo_real ref_freq[2]
        exo_real ref_offset[2]
        exo_real Ts
        int config
        int method
        int observer
    ctypedef struct exo_controller:
        exo_real s[8]
        exo_real tau[2]
        exo_real tauhat[2]
        exo_real tauhat_d[2]
        long k
    void exo_controller_init(exo_controller *c, const exo_controller_params *p, const exo_real *q0)
    void exo_controller_step(exo_controller *c, const exo_controller_params *p, exo_real t, const exo_real *q_meas, const exo_real *qdot_meas, exo_real *tau_out)

cdef extern from "exo_controller_f32.h" nogil:
    ctypedef float exof_real
    ctypedef struct exof_controller_model:
        exof_real m[2]
        exof_real l[2]
        exof_real d[2]
        exof_real I[2]
        exof_real g
    ctypedef struct exof_controller_params:
        exof_controller_model model
        exof_real kp[2]
        exof_real kd[2]
        exof_real alpha[2]
        exof_real theta[2]
        exof_real ref_amp[2]
        exof_real ref_freq[2]
        exof_real ref_offset[2]
        exof_real Ts
        int config
        int method
        int observer
    ctypedef struct exof_controller:
        exof_real s[8]
        exof_real tau[2]
        exof_real tauhat[2]
        exof_real tauhat_d[2]
        long k
    void exof_controller_init(exof_controller *c, const exof_controller_params *p, const exof_real *q0)
    void exof_controller_step(exof_controller *c, const exof_controller_params *p, exof_real t, const exof_real *q_meas, const exof_real *qdot_meas, exof_real *tau_out)
