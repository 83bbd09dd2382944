# GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`). Do not edit by hand.
# Cython declarations of every model's namespace (models/*.toml), included by src/exogen/_chain.pyx.

cdef extern from "exo2_params.h" nogil:
    ctypedef struct exo2_model:
        double m[2]
        double l[2]
        double d[2]
        double I[2]
        double g
    ctypedef struct exo2_params:
        exo2_model plant
        exo2_model ctrl
        double kp[2]
        double kd[2]
        double alpha[2]
        double theta[2]
        double ref_amp[2]
        double ref_freq[2]
        double ref_offset[2]
        double k[2][2]
        double r[2][2]
        double tau_load[2]
        double t_on
        double hgo_uses_tauhat

cdef extern from "exo2_closed_loop.h" nogil:
    void exo2_reference_trig(double t, const exo2_params *p, double *out)
    void exo2_rhs_passive_lagrangian_ref(double t, const double *state, const exo2_params *p, int dist_on, const double *trig, double *out)
    void exo2_rhs_passive_lagrangian(double t, const double *state, const exo2_params *p, int dist_on, double *out)
    void exo2_record_passive_lagrangian_ref(double t, const double *state, const exo2_params *p, int dist_on, const double *trig, double *out)
    void exo2_record_passive_lagrangian(double t, const double *state, const exo2_params *p, int dist_on, double *out)
    void exo2_rhs_nominal_lagrangian_ref(double t, const double *state, const exo2_params *p, int dist_on, const double *trig, double *out)
    void exo2_rhs_nominal_lagrangian(double t, const double *state, const exo2_params *p, int dist_on, double *out)
    void exo2_record_nominal_lagrangian_ref(double t, const double *state, const exo2_params *p, int dist_on, const double *trig, double *out)
    void exo2_record_nominal_lagrangian(double t, const double *state, const exo2_params *p, int dist_on, double *out)
    void exo2_rhs_do_full_state_lagrangian_ref(double t, const double *state, const exo2_params *p, int dist_on, const double *trig, double *out)
    void exo2_rhs_do_full_state_lagrangian(double t, const double *state, const exo2_params *p, int dist_on, double *out)
    void exo2_record_do_full_state_lagrangian_ref(double t, const double *state, const exo2_params *p, int dist_on, const double *trig, double *out)
    void exo2_record_do_full_state_lagrangian(double t, const double *state, const exo2_params *p, int dist_on, double *out)
    void exo2_rhs_hgo_do_lagrangian_ref(double t, const double *state, const exo2_params *p, int dist_on, const double *trig, double *out)
    void exo2_rhs_hgo_do_lagrangian(double t, const double *state, const exo2_params *p, int dist_on, double *out)
    void exo2_record_hgo_do_lagrangian_ref(double t, const double *state, const exo2_params *p, int dist_on, const double *trig, double *out)
    void exo2_record_hgo_do_lagrangian(double t, const double *state, const exo2_params *p, int dist_on, double *out)

cdef extern from "exo3_params.h" nogil:
    ctypedef struct exo3_model:
        double m[3]
        double l[3]
        double d[3]
        double I[3]
        double g
    ctypedef struct exo3_params:
        exo3_model plant
        exo3_model ctrl
        double kp[3]
        double kd[3]
        double alpha[3]
        double theta[3]
        double ref_amp[3]
        double ref_freq[3]
        double ref_offset[3]
        double k[3][2]
        double r[3][2]
        double tau_load[3]
        double t_on
        double hgo_uses_tauhat

cdef extern from "exo3_closed_loop.h" nogil:
    void exo3_reference_trig(double t, const exo3_params *p, double *out)
    void exo3_rhs_passive_lagrangian_ref(double t, const double *state, const exo3_params *p, int dist_on, const double *trig, double *out)
    void exo3_rhs_passive_lagrangian(double t, const double *state, const exo3_params *p, int dist_on, double *out)
    void exo3_record_passive_lagrangian_ref(double t, const double *state, const exo3_params *p, int dist_on, const double *trig, double *out)
    void exo3_record_passive_lagrangian(double t, const double *state, const exo3_params *p, int dist_on, double *out)
    void exo3_rhs_nominal_lagrangian_ref(double t, const double *state, const exo3_params *p, int dist_on, const double *trig, double *out)
    void exo3_rhs_nominal_lagrangian(double t, const double *state, const exo3_params *p, int dist_on, double *out)
    void exo3_record_nominal_lagrangian_ref(double t, const double *state, const exo3_params *p, int dist_on, const double *trig, double *out)
    void exo3_record_nominal_lagrangian(double t, const double *state, const exo3_params *p, int dist_on, double *out)
    void exo3_rhs_do_full_state_lagrangian_ref(double t, const double *state, const exo3_params *p, int dist_on, const double *trig, double *out)
    void exo3_rhs_do_full_state_lagrangian(double t, const double *state, const exo3_params *p, int dist_on, double *out)
    void exo3_record_do_full_state_lagrangian_ref(double t, const double *state, const exo3_params *p, int dist_on, const double *trig, double *out)
    void exo3_record_do_full_state_lagrangian(double t, const double *state, const exo3_params *p, int dist_on, double *out)
    void exo3_rhs_hgo_do_lagrangian_ref(double t, const double *state, const exo3_params *p, int dist_on, const double *trig, double *out)
    void exo3_rhs_hgo_do_lagrangian(double t, const double *state, const exo3_params *p, int dist_on, double *out)
    void exo3_record_hgo_do_lagrangian_ref(double t, const double *state, const exo3_params *p, int dist_on, const double *trig, double *out)
    void exo3_record_hgo_do_lagrangian(double t, const double *state, const exo3_params *p, int dist_on, double *out)

#: model name -> what its namespace holds: joints, defaults (the model file's numbers), layouts
CHAIN_MODELS = {
    'exo2': {
        'n': 2, 'description': "hip and knee, the paper's leg (Table 1)",
        'links': ('thigh', 'shank'), 'joints': ('hip', 'knee'),
        'defaults': {'m': [3.0, 2.0], 'l': [0.5, 0.4], 'd': [0.25, 0.2], 'I': [0.05, 0.02], 'g': 9.81, 'k': [[0.1, 0.1], [0.2, 0.2]]},
        'model_fields': [
            ('m', 2, 'link masses [kg]'),
            ('l', 2, 'link lengths [m]'),
            ('d', 2, 'centre-of-mass distances from the proximal joint [m]'),
            ('I', 2, 'link inertias about the centre of mass [kg m^2]'),
            ('g', None, 'gravity [m/s^2]'),
        ],
        'param_fields': [
            ('plant', 'model', 'the simulated plant'),
            ('ctrl', 'model', "the controller's and observers' model of it"),
            ('kp', 2, 'position gains [1/s^2]'),
            ('kd', 2, 'velocity gains [1/s]'),
            ('alpha', 2, 'disturbance observer gains [1/s]'),
            ('theta', 2, 'high-gain observer gains [1/s]'),
            ('ref_amp', 2, 'reference amplitudes [rad]'),
            ('ref_freq', 2, 'reference frequencies [rad/s]'),
            ('ref_offset', 2, 'reference offsets [rad]'),
            ('k', (2, 2), "k[i][j]: stiffness of joint i's angle in force component j (x, y) [N/rad]"),
            ('r', (2, 2), "r[i][j]: delay of joint i's angle in force component j [s]"),
            ('tau_load', 2, 'load torque step [N m]'),
            ('t_on', None, 'disturbance onset [s]'),
            ('hgo_uses_tauhat', None, '1: HGO fed by the DO estimate, 0: as printed (DESIGN.md section 6)'),
        ],
        'modes': {'passive': ('q1', 'q1dot', 'q2', 'q2dot'), 'nominal': ('q1', 'q1dot', 'q2', 'q2dot'), 'do_full_state': ('q1', 'q1dot', 'q2', 'q2dot', 'z1', 'z2'), 'hgo_do': ('q1', 'q1dot', 'q2', 'q2dot', 'qhat1', 'what1', 'qhat2', 'what2', 'z1', 'z2')},
        'outputs': ('tau1', 'tau2', 'tau_d1', 'tau_d2', 'tauhat1', 'tauhat2', 'tauhat_d1', 'tauhat_d2', 'q1d', 'q1d_dot', 'q2d', 'q2d_dot'),
        'kernels': ('reference_trig', 'rhs_passive_lagrangian_ref', 'rhs_passive_lagrangian', 'record_passive_lagrangian_ref', 'record_passive_lagrangian', 'rhs_nominal_lagrangian_ref', 'rhs_nominal_lagrangian', 'record_nominal_lagrangian_ref', 'record_nominal_lagrangian', 'rhs_do_full_state_lagrangian_ref', 'rhs_do_full_state_lagrangian', 'record_do_full_state_lagrangian_ref', 'record_do_full_state_lagrangian', 'rhs_hgo_do_lagrangian_ref', 'rhs_hgo_do_lagrangian', 'record_hgo_do_lagrangian_ref', 'record_hgo_do_lagrangian'),
    },
    'exo3': {
        'n': 3, 'description': "hip, knee and ankle: the paper's leg with a Winter-scaled foot",
        'links': ('thigh', 'shank', 'foot'), 'joints': ('hip', 'knee', 'ankle'),
        'defaults': {'m': [3.0, 2.0, 0.62], 'l': [0.5, 0.4, 0.25], 'd': [0.25, 0.2, 0.125], 'I': [0.05, 0.02, 0.0087], 'g': 9.81, 'k': [[0.1, 0.1], [0.2, 0.2], [0.1, 0.1]]},
        'model_fields': [
            ('m', 3, 'link masses [kg]'),
            ('l', 3, 'link lengths [m]'),
            ('d', 3, 'centre-of-mass distances from the proximal joint [m]'),
            ('I', 3, 'link inertias about the centre of mass [kg m^2]'),
            ('g', None, 'gravity [m/s^2]'),
        ],
        'param_fields': [
            ('plant', 'model', 'the simulated plant'),
            ('ctrl', 'model', "the controller's and observers' model of it"),
            ('kp', 3, 'position gains [1/s^2]'),
            ('kd', 3, 'velocity gains [1/s]'),
            ('alpha', 3, 'disturbance observer gains [1/s]'),
            ('theta', 3, 'high-gain observer gains [1/s]'),
            ('ref_amp', 3, 'reference amplitudes [rad]'),
            ('ref_freq', 3, 'reference frequencies [rad/s]'),
            ('ref_offset', 3, 'reference offsets [rad]'),
            ('k', (3, 2), "k[i][j]: stiffness of joint i's angle in force component j (x, y) [N/rad]"),
            ('r', (3, 2), "r[i][j]: delay of joint i's angle in force component j [s]"),
            ('tau_load', 3, 'load torque step [N m]'),
            ('t_on', None, 'disturbance onset [s]'),
            ('hgo_uses_tauhat', None, '1: HGO fed by the DO estimate, 0: as printed (DESIGN.md section 6)'),
        ],
        'modes': {'passive': ('q1', 'q1dot', 'q2', 'q2dot', 'q3', 'q3dot'), 'nominal': ('q1', 'q1dot', 'q2', 'q2dot', 'q3', 'q3dot'), 'do_full_state': ('q1', 'q1dot', 'q2', 'q2dot', 'q3', 'q3dot', 'z1', 'z2', 'z3'), 'hgo_do': ('q1', 'q1dot', 'q2', 'q2dot', 'q3', 'q3dot', 'qhat1', 'what1', 'qhat2', 'what2', 'qhat3', 'what3', 'z1', 'z2', 'z3')},
        'outputs': ('tau1', 'tau2', 'tau3', 'tau_d1', 'tau_d2', 'tau_d3', 'tauhat1', 'tauhat2', 'tauhat3', 'tauhat_d1', 'tauhat_d2', 'tauhat_d3', 'q1d', 'q1d_dot', 'q2d', 'q2d_dot', 'q3d', 'q3d_dot'),
        'kernels': ('reference_trig', 'rhs_passive_lagrangian_ref', 'rhs_passive_lagrangian', 'record_passive_lagrangian_ref', 'record_passive_lagrangian', 'rhs_nominal_lagrangian_ref', 'rhs_nominal_lagrangian', 'record_nominal_lagrangian_ref', 'record_nominal_lagrangian', 'rhs_do_full_state_lagrangian_ref', 'rhs_do_full_state_lagrangian', 'record_do_full_state_lagrangian_ref', 'record_do_full_state_lagrangian', 'rhs_hgo_do_lagrangian_ref', 'rhs_hgo_do_lagrangian', 'record_hgo_do_lagrangian_ref', 'record_hgo_do_lagrangian'),
    },
}

cdef size_t chain_params_size(int model) noexcept nogil:
    if model == 0:
        return sizeof(exo2_params)
    if model == 1:
        return sizeof(exo3_params)
    return 0

cdef int chain_call(int model, int kernel, double t, const double *state, const void *p, int dist_on,
                    const double *trig, double *out) noexcept nogil:
    """Kernel number `kernel` of model number `model` (CHAIN_MODELS order); -1 if there is none."""
    if model == 0:
        if kernel == 0:
            exo2_reference_trig(t, <const exo2_params *>p, out)
        elif kernel == 1:
            exo2_rhs_passive_lagrangian_ref(t, state, <const exo2_params *>p, dist_on, trig, out)
        elif kernel == 2:
            exo2_rhs_passive_lagrangian(t, state, <const exo2_params *>p, dist_on, out)
        elif kernel == 3:
            exo2_record_passive_lagrangian_ref(t, state, <const exo2_params *>p, dist_on, trig, out)
        elif kernel == 4:
            exo2_record_passive_lagrangian(t, state, <const exo2_params *>p, dist_on, out)
        elif kernel == 5:
            exo2_rhs_nominal_lagrangian_ref(t, state, <const exo2_params *>p, dist_on, trig, out)
        elif kernel == 6:
            exo2_rhs_nominal_lagrangian(t, state, <const exo2_params *>p, dist_on, out)
        elif kernel == 7:
            exo2_record_nominal_lagrangian_ref(t, state, <const exo2_params *>p, dist_on, trig, out)
        elif kernel == 8:
            exo2_record_nominal_lagrangian(t, state, <const exo2_params *>p, dist_on, out)
        elif kernel == 9:
            exo2_rhs_do_full_state_lagrangian_ref(t, state, <const exo2_params *>p, dist_on, trig, out)
        elif kernel == 10:
            exo2_rhs_do_full_state_lagrangian(t, state, <const exo2_params *>p, dist_on, out)
        elif kernel == 11:
            exo2_record_do_full_state_lagrangian_ref(t, state, <const exo2_params *>p, dist_on, trig, out)
        elif kernel == 12:
            exo2_record_do_full_state_lagrangian(t, state, <const exo2_params *>p, dist_on, out)
        elif kernel == 13:
            exo2_rhs_hgo_do_lagrangian_ref(t, state, <const exo2_params *>p, dist_on, trig, out)
        elif kernel == 14:
            exo2_rhs_hgo_do_lagrangian(t, state, <const exo2_params *>p, dist_on, out)
        elif kernel == 15:
            exo2_record_hgo_do_lagrangian_ref(t, state, <const exo2_params *>p, dist_on, trig, out)
        elif kernel == 16:
            exo2_record_hgo_do_lagrangian(t, state, <const exo2_params *>p, dist_on, out)
        else:
            return -1
    elif model == 1:
        if kernel == 0:
            exo3_reference_trig(t, <const exo3_params *>p, out)
        elif kernel == 1:
            exo3_rhs_passive_lagrangian_ref(t, state, <const exo3_params *>p, dist_on, trig, out)
        elif kernel == 2:
            exo3_rhs_passive_lagrangian(t, state, <const exo3_params *>p, dist_on, out)
        elif kernel == 3:
            exo3_record_passive_lagrangian_ref(t, state, <const exo3_params *>p, dist_on, trig, out)
        elif kernel == 4:
            exo3_record_passive_lagrangian(t, state, <const exo3_params *>p, dist_on, out)
        elif kernel == 5:
            exo3_rhs_nominal_lagrangian_ref(t, state, <const exo3_params *>p, dist_on, trig, out)
        elif kernel == 6:
            exo3_rhs_nominal_lagrangian(t, state, <const exo3_params *>p, dist_on, out)
        elif kernel == 7:
            exo3_record_nominal_lagrangian_ref(t, state, <const exo3_params *>p, dist_on, trig, out)
        elif kernel == 8:
            exo3_record_nominal_lagrangian(t, state, <const exo3_params *>p, dist_on, out)
        elif kernel == 9:
            exo3_rhs_do_full_state_lagrangian_ref(t, state, <const exo3_params *>p, dist_on, trig, out)
        elif kernel == 10:
            exo3_rhs_do_full_state_lagrangian(t, state, <const exo3_params *>p, dist_on, out)
        elif kernel == 11:
            exo3_record_do_full_state_lagrangian_ref(t, state, <const exo3_params *>p, dist_on, trig, out)
        elif kernel == 12:
            exo3_record_do_full_state_lagrangian(t, state, <const exo3_params *>p, dist_on, out)
        elif kernel == 13:
            exo3_rhs_hgo_do_lagrangian_ref(t, state, <const exo3_params *>p, dist_on, trig, out)
        elif kernel == 14:
            exo3_rhs_hgo_do_lagrangian(t, state, <const exo3_params *>p, dist_on, out)
        elif kernel == 15:
            exo3_record_hgo_do_lagrangian_ref(t, state, <const exo3_params *>p, dist_on, trig, out)
        elif kernel == 16:
            exo3_record_hgo_do_lagrangian(t, state, <const exo3_params *>p, dist_on, out)
        else:
            return -1
    else:
        return -1
    return 0
