# GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`). Do not edit by hand.
# Cython declarations of the generated C kernels, included by src/exogen/_core.pyx.

cdef extern from "exo_params.h" nogil:
    ctypedef struct exo_model:
        double m[2]
        double l[2]
        double d[2]
        double I[2]
        double g
    ctypedef struct exo_params:
        exo_model plant
        exo_model ctrl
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
        double friction_b[2]
        double friction_fc[2]
        double friction_eps
        double tau_max[2]
        double hgo_uses_tauhat

cdef extern from "exo_model.h" nogil:
    void exo_lagrangian_M(const double *inp, const exo_params *p, double *out)
    void exo_lagrangian_c(const double *inp, const exo_params *p, double *out)
    void exo_lagrangian_G(const double *inp, const exo_params *p, double *out)
    void exo_lagrangian_det(const double *inp, const exo_params *p, double *out)
    void exo_lagrangian_Minv(const double *inp, const exo_params *p, double *out)
    void exo_lagrangian_f(const double *inp, const exo_params *p, double *out)
    void exo_lagrangian_g(const double *inp, const exo_params *p, double *out)
    void exo_lagrangian_Phi(const double *inp, const exo_params *p, double *out)
    void exo_lagrangian_do_rhs(const double *inp, const exo_params *p, double *out)
    void exo_lagrangian_hgo_rhs(const double *inp, const exo_params *p, double *out)
    void exo_lagrangian_flatness(const double *inp, const exo_params *p, double *out)
    void exo_foot(const double *inp, const exo_params *p, double *out)
    void exo_J(const double *inp, const exo_params *p, double *out)
    void exo_tau_d_taylor(const double *inp, const exo_params *p, double *out)
    void exo_tau_d_delayed(const double *inp, const exo_params *p, double *out)
    void exo_reference(const double *inp, const exo_params *p, double *out)
    void exo_paper_M(const double *inp, const exo_params *p, double *out)
    void exo_paper_c(const double *inp, const exo_params *p, double *out)
    void exo_paper_G(const double *inp, const exo_params *p, double *out)
    void exo_paper_det(const double *inp, const exo_params *p, double *out)
    void exo_paper_Minv(const double *inp, const exo_params *p, double *out)
    void exo_paper_f(const double *inp, const exo_params *p, double *out)
    void exo_paper_g(const double *inp, const exo_params *p, double *out)
    void exo_paper_Phi(const double *inp, const exo_params *p, double *out)
    void exo_paper_do_rhs(const double *inp, const exo_params *p, double *out)
    void exo_paper_hgo_rhs(const double *inp, const exo_params *p, double *out)
    void exo_paper_flatness(const double *inp, const exo_params *p, double *out)

cdef extern from "exo_closed_loop.h" nogil:
    void exo_reference_trig(double t, const exo_params *p, double *out)
    void exo_rhs_passive_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhs_passive_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_record_passive_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_record_passive_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhs_passive_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhs_passive_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_record_passive_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_record_passive_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhs_driven_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhs_driven_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_record_driven_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_record_driven_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhs_driven_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhs_driven_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_record_driven_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_record_driven_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhs_nominal_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhs_nominal_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_record_nominal_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_record_nominal_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhs_nominal_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhs_nominal_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_record_nominal_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_record_nominal_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhs_do_full_state_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhs_do_full_state_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_record_do_full_state_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_record_do_full_state_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhs_do_full_state_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhs_do_full_state_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_record_do_full_state_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_record_do_full_state_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhs_hgo_do_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhs_hgo_do_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_record_hgo_do_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_record_hgo_do_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhs_hgo_do_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhs_hgo_do_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_record_hgo_do_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_record_hgo_do_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhs_do_full_state_momentum_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhs_do_full_state_momentum_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_record_do_full_state_momentum_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_record_do_full_state_momentum_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhs_do_full_state_momentum_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhs_do_full_state_momentum_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_record_do_full_state_momentum_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_record_do_full_state_momentum_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhs_hgo_do_momentum_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhs_hgo_do_momentum_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_record_hgo_do_momentum_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_record_hgo_do_momentum_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhs_hgo_do_momentum_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhs_hgo_do_momentum_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_record_hgo_do_momentum_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_record_hgo_do_momentum_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhsx_passive_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhsx_passive_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_recordx_passive_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_recordx_passive_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhsx_passive_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhsx_passive_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_recordx_passive_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_recordx_passive_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhsx_driven_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhsx_driven_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_recordx_driven_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_recordx_driven_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhsx_driven_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhsx_driven_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_recordx_driven_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_recordx_driven_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhsx_nominal_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhsx_nominal_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_recordx_nominal_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_recordx_nominal_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhsx_nominal_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhsx_nominal_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_recordx_nominal_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_recordx_nominal_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhsx_do_full_state_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhsx_do_full_state_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_recordx_do_full_state_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_recordx_do_full_state_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhsx_do_full_state_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhsx_do_full_state_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_recordx_do_full_state_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_recordx_do_full_state_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhsx_hgo_do_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhsx_hgo_do_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_recordx_hgo_do_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_recordx_hgo_do_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhsx_hgo_do_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhsx_hgo_do_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_recordx_hgo_do_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_recordx_hgo_do_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhsx_do_full_state_momentum_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhsx_do_full_state_momentum_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_recordx_do_full_state_momentum_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_recordx_do_full_state_momentum_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhsx_do_full_state_momentum_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhsx_do_full_state_momentum_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_recordx_do_full_state_momentum_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_recordx_do_full_state_momentum_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhsx_hgo_do_momentum_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhsx_hgo_do_momentum_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_recordx_hgo_do_momentum_lagrangian_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_recordx_hgo_do_momentum_lagrangian(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhsx_hgo_do_momentum_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_rhsx_hgo_do_momentum_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_recordx_hgo_do_momentum_paper_ref(double t, const double *state, const exo_params *p, int dist_on, const double *trig, double *out)
    void exo_recordx_hgo_do_momentum_paper(double t, const double *state, const exo_params *p, int dist_on, double *out)
    void exo_rhsd_nominal_lagrangian(double t, const double *state, const exo_params *p, int dist_on, const double *qdel, double *out)
    void exo_recordd_nominal_lagrangian(double t, const double *state, const exo_params *p, int dist_on, const double *qdel, double *out)
    void exo_rhsd_nominal_paper(double t, const double *state, const exo_params *p, int dist_on, const double *qdel, double *out)
    void exo_recordd_nominal_paper(double t, const double *state, const exo_params *p, int dist_on, const double *qdel, double *out)
    void exo_rhsd_do_full_state_lagrangian(double t, const double *state, const exo_params *p, int dist_on, const double *qdel, double *out)
    void exo_recordd_do_full_state_lagrangian(double t, const double *state, const exo_params *p, int dist_on, const double *qdel, double *out)
    void exo_rhsd_do_full_state_paper(double t, const double *state, const exo_params *p, int dist_on, const double *qdel, double *out)
    void exo_recordd_do_full_state_paper(double t, const double *state, const exo_params *p, int dist_on, const double *qdel, double *out)
    void exo_rhsd_hgo_do_lagrangian(double t, const double *state, const exo_params *p, int dist_on, const double *qdel, double *out)
    void exo_recordd_hgo_do_lagrangian(double t, const double *state, const exo_params *p, int dist_on, const double *qdel, double *out)
    void exo_rhsd_hgo_do_paper(double t, const double *state, const exo_params *p, int dist_on, const double *qdel, double *out)
    void exo_recordd_hgo_do_paper(double t, const double *state, const exo_params *p, int dist_on, const double *qdel, double *out)

ctypedef void (*delayed_fn)(double, const double *, const exo_params *, int, const double *, double *) noexcept nogil
ctypedef void (*block_fn)(const double *, const exo_params *, double *) noexcept nogil
ctypedef void (*loop_fn)(double, const double *, const exo_params *, int, double *) noexcept nogil
ctypedef void (*loopref_fn)(double, const double *, const exo_params *, int, const double *, double *) noexcept nogil

MODEL_FIELDS = [
    ('m', 2, 'link masses [kg]'),
    ('l', 2, 'link lengths [m]'),
    ('d', 2, 'centre-of-mass distances from the proximal joint [m]'),
    ('I', 2, 'link inertias about the centre of mass [kg m^2]'),
    ('g', None, 'gravity [m/s^2]'),
]
PARAM_FIELDS = [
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
    ('friction_b', 2, 'plant viscous friction b [N m s/rad] (unmodelled by the controller)'),
    ('friction_fc', 2, 'plant Coulomb friction Fc [N m]: Fc tanh(qdot / eps)'),
    ('friction_eps', None, 'velocity scale eps of the smooth Coulomb term [rad/s]'),
    ('tau_max', 2, 'actuator limit: |tau| <= tau_max [N m] (infinity: none)'),
    ('hgo_uses_tauhat', None, '1: HGO fed by the DO estimate, 0: as printed (DESIGN.md section 6)'),
]

#: block kernels: name -> (input names, output names, doc)
BLOCKS = {
    'lagrangian_M': (('q1', 'q2'), ('M11', 'M12', 'M21', 'M22'), 'inertia matrix M(q), row-major (eq. 1)'),
    'lagrangian_c': (('q1', 'q2', 'qdot1', 'qdot2'), ('c1', 'c2'), 'Coriolis vector c(q, qdot) = C qdot (eq. 1)'),
    'lagrangian_G': (('q1', 'q2'), ('G1', 'G2'), 'gravity vector G(q) (eq. 1)'),
    'lagrangian_det': (('q1', 'q2'), ('det',), 'det M(q) (eq. 4)'),
    'lagrangian_Minv': (('q1', 'q2'), ('Minv11', 'Minv12', 'Minv21', 'Minv22'), 'M(q)^-1, row-major (eq. 4)'),
    'lagrangian_f': (('q1', 'qdot1', 'q2', 'qdot2'), ('f2', 'f4'), 'f = -Minv (c + G): f2, f4 (eq. 3-4)'),
    'lagrangian_g': (('q1', 'q2'), ('g21', 'g22', 'g41', 'g42'), 'g = Minv: g21, g22, g41, g42 (eq. 3-4)'),
    'lagrangian_Phi': (('q1', 'qdot1', 'q2', 'qdot2', 'u1', 'u2'), ('Phi1', 'Phi2'), "Phi(x, u) = Minv (u - c - G), controller's model (eq. 10)"),
    'lagrangian_do_rhs': (('z1', 'z2', 'q1', 'qdot1', 'q2', 'qdot2', 'u1', 'u2'), ('z1dot', 'z2dot'), 'disturbance observer zdot (eq. 12, DESIGN.md section 4), w = qdot input'),
    'lagrangian_hgo_rhs': (('qhat1', 'what1', 'qhat2', 'what2', 'qm1', 'qm2', 'u1', 'u2', 'tauhat1', 'tauhat2'), ('qhat1dot', 'what1dot', 'qhat2dot', 'what2dot'), 'high-gain observer xhat_dot (eq. 27, DESIGN.md section 6), qm measured'),
    'lagrangian_flatness': (('t', 'q1', 'qdot1', 'q2', 'qdot2', 'tauhat1', 'tauhat2'), ('tau1', 'tau2'), "flatness torque tau = M v + c + G, controller's model (eq. 18-19, 28-29)"),
    'foot': (('q1', 'q2'), ('x', 'y'), "interaction point (x, y) relative to the hip's x (eq. 5, erratum 3)"),
    'J': (('q1', 'q2'), ('J11', 'J12', 'J21', 'J22'), 'J = d(x, y)/dq, row-major (eq. 6, erratum 4)'),
    'tau_d_taylor': (('q1', 'qdot1', 'q2', 'qdot2', 'dist_on'), ('tau_d1', 'tau_d2'), 'tau_d = on (J^T F + tau_load), Taylor delay (eq. 7-9)'),
    'tau_d_delayed': (('q1', 'q2', 'q1_del1', 'q1_del2', 'q2_del1', 'q2_del2', 'dist_on'), ('tau_d1', 'tau_d2'), 'tau_d = on (J^T F + tau_load), F from q_i(t - r_ij) inputs (eq. 5-6)'),
    'reference': (('t',), ('q1d', 'q1d_dot', 'q2d', 'q2d_dot', 'q1d_ddot', 'q2d_ddot'), 'q_d, qdot_d per joint (interleaved), then qddot_d (section 6.1)'),
    'paper_M': (('q1', 'q2'), ('M11', 'M12', 'M21', 'M22'), 'inertia matrix M(q), row-major (eq. 1)'),
    'paper_c': (('q1', 'q2', 'qdot1', 'qdot2'), ('c1', 'c2'), 'Coriolis vector c(q, qdot) = C qdot (eq. 1)'),
    'paper_G': (('q1', 'q2'), ('G1', 'G2'), 'gravity vector G(q) (eq. 1)'),
    'paper_det': (('q1', 'q2'), ('det',), 'det M(q) (eq. 4)'),
    'paper_Minv': (('q1', 'q2'), ('Minv11', 'Minv12', 'Minv21', 'Minv22'), 'M(q)^-1, row-major (eq. 4)'),
    'paper_f': (('q1', 'qdot1', 'q2', 'qdot2'), ('f2', 'f4'), 'f = -Minv (c + G): f2, f4 (eq. 3-4)'),
    'paper_g': (('q1', 'q2'), ('g21', 'g22', 'g41', 'g42'), 'g = Minv: g21, g22, g41, g42 (eq. 3-4)'),
    'paper_Phi': (('q1', 'qdot1', 'q2', 'qdot2', 'u1', 'u2'), ('Phi1', 'Phi2'), "Phi(x, u) = Minv (u - c - G), controller's model (eq. 10)"),
    'paper_do_rhs': (('z1', 'z2', 'q1', 'qdot1', 'q2', 'qdot2', 'u1', 'u2'), ('z1dot', 'z2dot'), 'disturbance observer zdot (eq. 12, DESIGN.md section 4), w = qdot input'),
    'paper_hgo_rhs': (('qhat1', 'what1', 'qhat2', 'what2', 'qm1', 'qm2', 'u1', 'u2', 'tauhat1', 'tauhat2'), ('qhat1dot', 'what1dot', 'qhat2dot', 'what2dot'), 'high-gain observer xhat_dot (eq. 27, DESIGN.md section 6), qm measured'),
    'paper_flatness': (('t', 'q1', 'qdot1', 'q2', 'qdot2', 'tauhat1', 'tauhat2'), ('tau1', 'tau2'), "flatness torque tau = M v + c + G, controller's model (eq. 18-19, 28-29)"),
}

#: closed loops: mode -> state names
MODES = {
    'passive': ('q1', 'q1dot', 'q2', 'q2dot'),
    'driven': ('q1', 'q1dot', 'q2', 'q2dot', 'u1', 'u2'),
    'nominal': ('q1', 'q1dot', 'q2', 'q2dot'),
    'do_full_state': ('q1', 'q1dot', 'q2', 'q2dot', 'z1', 'z2'),
    'hgo_do': ('q1', 'q1dot', 'q2', 'q2dot', 'qhat1', 'what1', 'qhat2', 'what2', 'z1', 'z2'),
    'do_full_state_momentum': ('q1', 'q1dot', 'q2', 'q2dot', 'xi1', 'xi2'),
    'hgo_do_momentum': ('q1', 'q1dot', 'q2', 'q2dot', 'qhat1', 'what1', 'qhat2', 'what2', 'xi1', 'xi2'),
}
OUTPUT_NAMES = ('tau1', 'tau2', 'tau_d1', 'tau_d2', 'tauhat1', 'tauhat2', 'tauhat_d1', 'tauhat_d2', 'q1d', 'q1d_dot', 'q2d', 'q2d_dot')

cdef block_fn block_pointer(str name):
    if name == 'lagrangian_M':
        return exo_lagrangian_M
    if name == 'lagrangian_c':
        return exo_lagrangian_c
    if name == 'lagrangian_G':
        return exo_lagrangian_G
    if name == 'lagrangian_det':
        return exo_lagrangian_det
    if name == 'lagrangian_Minv':
        return exo_lagrangian_Minv
    if name == 'lagrangian_f':
        return exo_lagrangian_f
    if name == 'lagrangian_g':
        return exo_lagrangian_g
    if name == 'lagrangian_Phi':
        return exo_lagrangian_Phi
    if name == 'lagrangian_do_rhs':
        return exo_lagrangian_do_rhs
    if name == 'lagrangian_hgo_rhs':
        return exo_lagrangian_hgo_rhs
    if name == 'lagrangian_flatness':
        return exo_lagrangian_flatness
    if name == 'foot':
        return exo_foot
    if name == 'J':
        return exo_J
    if name == 'tau_d_taylor':
        return exo_tau_d_taylor
    if name == 'tau_d_delayed':
        return exo_tau_d_delayed
    if name == 'reference':
        return exo_reference
    if name == 'paper_M':
        return exo_paper_M
    if name == 'paper_c':
        return exo_paper_c
    if name == 'paper_G':
        return exo_paper_G
    if name == 'paper_det':
        return exo_paper_det
    if name == 'paper_Minv':
        return exo_paper_Minv
    if name == 'paper_f':
        return exo_paper_f
    if name == 'paper_g':
        return exo_paper_g
    if name == 'paper_Phi':
        return exo_paper_Phi
    if name == 'paper_do_rhs':
        return exo_paper_do_rhs
    if name == 'paper_hgo_rhs':
        return exo_paper_hgo_rhs
    if name == 'paper_flatness':
        return exo_paper_flatness
    return NULL

cdef loop_fn loop_pointer(str name):
    if name == 'rhs_passive_lagrangian':
        return exo_rhs_passive_lagrangian
    if name == 'record_passive_lagrangian':
        return exo_record_passive_lagrangian
    if name == 'rhs_passive_paper':
        return exo_rhs_passive_paper
    if name == 'record_passive_paper':
        return exo_record_passive_paper
    if name == 'rhs_driven_lagrangian':
        return exo_rhs_driven_lagrangian
    if name == 'record_driven_lagrangian':
        return exo_record_driven_lagrangian
    if name == 'rhs_driven_paper':
        return exo_rhs_driven_paper
    if name == 'record_driven_paper':
        return exo_record_driven_paper
    if name == 'rhs_nominal_lagrangian':
        return exo_rhs_nominal_lagrangian
    if name == 'record_nominal_lagrangian':
        return exo_record_nominal_lagrangian
    if name == 'rhs_nominal_paper':
        return exo_rhs_nominal_paper
    if name == 'record_nominal_paper':
        return exo_record_nominal_paper
    if name == 'rhs_do_full_state_lagrangian':
        return exo_rhs_do_full_state_lagrangian
    if name == 'record_do_full_state_lagrangian':
        return exo_record_do_full_state_lagrangian
    if name == 'rhs_do_full_state_paper':
        return exo_rhs_do_full_state_paper
    if name == 'record_do_full_state_paper':
        return exo_record_do_full_state_paper
    if name == 'rhs_hgo_do_lagrangian':
        return exo_rhs_hgo_do_lagrangian
    if name == 'record_hgo_do_lagrangian':
        return exo_record_hgo_do_lagrangian
    if name == 'rhs_hgo_do_paper':
        return exo_rhs_hgo_do_paper
    if name == 'record_hgo_do_paper':
        return exo_record_hgo_do_paper
    if name == 'rhs_do_full_state_momentum_lagrangian':
        return exo_rhs_do_full_state_momentum_lagrangian
    if name == 'record_do_full_state_momentum_lagrangian':
        return exo_record_do_full_state_momentum_lagrangian
    if name == 'rhs_do_full_state_momentum_paper':
        return exo_rhs_do_full_state_momentum_paper
    if name == 'record_do_full_state_momentum_paper':
        return exo_record_do_full_state_momentum_paper
    if name == 'rhs_hgo_do_momentum_lagrangian':
        return exo_rhs_hgo_do_momentum_lagrangian
    if name == 'record_hgo_do_momentum_lagrangian':
        return exo_record_hgo_do_momentum_lagrangian
    if name == 'rhs_hgo_do_momentum_paper':
        return exo_rhs_hgo_do_momentum_paper
    if name == 'record_hgo_do_momentum_paper':
        return exo_record_hgo_do_momentum_paper
    if name == 'rhsx_passive_lagrangian':
        return exo_rhsx_passive_lagrangian
    if name == 'recordx_passive_lagrangian':
        return exo_recordx_passive_lagrangian
    if name == 'rhsx_passive_paper':
        return exo_rhsx_passive_paper
    if name == 'recordx_passive_paper':
        return exo_recordx_passive_paper
    if name == 'rhsx_driven_lagrangian':
        return exo_rhsx_driven_lagrangian
    if name == 'recordx_driven_lagrangian':
        return exo_recordx_driven_lagrangian
    if name == 'rhsx_driven_paper':
        return exo_rhsx_driven_paper
    if name == 'recordx_driven_paper':
        return exo_recordx_driven_paper
    if name == 'rhsx_nominal_lagrangian':
        return exo_rhsx_nominal_lagrangian
    if name == 'recordx_nominal_lagrangian':
        return exo_recordx_nominal_lagrangian
    if name == 'rhsx_nominal_paper':
        return exo_rhsx_nominal_paper
    if name == 'recordx_nominal_paper':
        return exo_recordx_nominal_paper
    if name == 'rhsx_do_full_state_lagrangian':
        return exo_rhsx_do_full_state_lagrangian
    if name == 'recordx_do_full_state_lagrangian':
        return exo_recordx_do_full_state_lagrangian
    if name == 'rhsx_do_full_state_paper':
        return exo_rhsx_do_full_state_paper
    if name == 'recordx_do_full_state_paper':
        return exo_recordx_do_full_state_paper
    if name == 'rhsx_hgo_do_lagrangian':
        return exo_rhsx_hgo_do_lagrangian
    if name == 'recordx_hgo_do_lagrangian':
        return exo_recordx_hgo_do_lagrangian
    if name == 'rhsx_hgo_do_paper':
        return exo_rhsx_hgo_do_paper
    if name == 'recordx_hgo_do_paper':
        return exo_recordx_hgo_do_paper
    if name == 'rhsx_do_full_state_momentum_lagrangian':
        return exo_rhsx_do_full_state_momentum_lagrangian
    if name == 'recordx_do_full_state_momentum_lagrangian':
        return exo_recordx_do_full_state_momentum_lagrangian
    if name == 'rhsx_do_full_state_momentum_paper':
        return exo_rhsx_do_full_state_momentum_paper
    if name == 'recordx_do_full_state_momentum_paper':
        return exo_recordx_do_full_state_momentum_paper
    if name == 'rhsx_hgo_do_momentum_lagrangian':
        return exo_rhsx_hgo_do_momentum_lagrangian
    if name == 'recordx_hgo_do_momentum_lagrangian':
        return exo_recordx_hgo_do_momentum_lagrangian
    if name == 'rhsx_hgo_do_momentum_paper':
        return exo_rhsx_hgo_do_momentum_paper
    if name == 'recordx_hgo_do_momentum_paper':
        return exo_recordx_hgo_do_momentum_paper
    return NULL

cdef loopref_fn loopref_pointer(str name):
    """NAME_ref: the loop kernel NAME with the reference's sin and cos as an input (reference_trig)."""
    if name == 'rhs_passive_lagrangian_ref':
        return exo_rhs_passive_lagrangian_ref
    if name == 'record_passive_lagrangian_ref':
        return exo_record_passive_lagrangian_ref
    if name == 'rhs_passive_paper_ref':
        return exo_rhs_passive_paper_ref
    if name == 'record_passive_paper_ref':
        return exo_record_passive_paper_ref
    if name == 'rhs_driven_lagrangian_ref':
        return exo_rhs_driven_lagrangian_ref
    if name == 'record_driven_lagrangian_ref':
        return exo_record_driven_lagrangian_ref
    if name == 'rhs_driven_paper_ref':
        return exo_rhs_driven_paper_ref
    if name == 'record_driven_paper_ref':
        return exo_record_driven_paper_ref
    if name == 'rhs_nominal_lagrangian_ref':
        return exo_rhs_nominal_lagrangian_ref
    if name == 'record_nominal_lagrangian_ref':
        return exo_record_nominal_lagrangian_ref
    if name == 'rhs_nominal_paper_ref':
        return exo_rhs_nominal_paper_ref
    if name == 'record_nominal_paper_ref':
        return exo_record_nominal_paper_ref
    if name == 'rhs_do_full_state_lagrangian_ref':
        return exo_rhs_do_full_state_lagrangian_ref
    if name == 'record_do_full_state_lagrangian_ref':
        return exo_record_do_full_state_lagrangian_ref
    if name == 'rhs_do_full_state_paper_ref':
        return exo_rhs_do_full_state_paper_ref
    if name == 'record_do_full_state_paper_ref':
        return exo_record_do_full_state_paper_ref
    if name == 'rhs_hgo_do_lagrangian_ref':
        return exo_rhs_hgo_do_lagrangian_ref
    if name == 'record_hgo_do_lagrangian_ref':
        return exo_record_hgo_do_lagrangian_ref
    if name == 'rhs_hgo_do_paper_ref':
        return exo_rhs_hgo_do_paper_ref
    if name == 'record_hgo_do_paper_ref':
        return exo_record_hgo_do_paper_ref
    if name == 'rhs_do_full_state_momentum_lagrangian_ref':
        return exo_rhs_do_full_state_momentum_lagrangian_ref
    if name == 'record_do_full_state_momentum_lagrangian_ref':
        return exo_record_do_full_state_momentum_lagrangian_ref
    if name == 'rhs_do_full_state_momentum_paper_ref':
        return exo_rhs_do_full_state_momentum_paper_ref
    if name == 'record_do_full_state_momentum_paper_ref':
        return exo_record_do_full_state_momentum_paper_ref
    if name == 'rhs_hgo_do_momentum_lagrangian_ref':
        return exo_rhs_hgo_do_momentum_lagrangian_ref
    if name == 'record_hgo_do_momentum_lagrangian_ref':
        return exo_record_hgo_do_momentum_lagrangian_ref
    if name == 'rhs_hgo_do_momentum_paper_ref':
        return exo_rhs_hgo_do_momentum_paper_ref
    if name == 'record_hgo_do_momentum_paper_ref':
        return exo_record_hgo_do_momentum_paper_ref
    if name == 'rhsx_passive_lagrangian_ref':
        return exo_rhsx_passive_lagrangian_ref
    if name == 'recordx_passive_lagrangian_ref':
        return exo_recordx_passive_lagrangian_ref
    if name == 'rhsx_passive_paper_ref':
        return exo_rhsx_passive_paper_ref
    if name == 'recordx_passive_paper_ref':
        return exo_recordx_passive_paper_ref
    if name == 'rhsx_driven_lagrangian_ref':
        return exo_rhsx_driven_lagrangian_ref
    if name == 'recordx_driven_lagrangian_ref':
        return exo_recordx_driven_lagrangian_ref
    if name == 'rhsx_driven_paper_ref':
        return exo_rhsx_driven_paper_ref
    if name == 'recordx_driven_paper_ref':
        return exo_recordx_driven_paper_ref
    if name == 'rhsx_nominal_lagrangian_ref':
        return exo_rhsx_nominal_lagrangian_ref
    if name == 'recordx_nominal_lagrangian_ref':
        return exo_recordx_nominal_lagrangian_ref
    if name == 'rhsx_nominal_paper_ref':
        return exo_rhsx_nominal_paper_ref
    if name == 'recordx_nominal_paper_ref':
        return exo_recordx_nominal_paper_ref
    if name == 'rhsx_do_full_state_lagrangian_ref':
        return exo_rhsx_do_full_state_lagrangian_ref
    if name == 'recordx_do_full_state_lagrangian_ref':
        return exo_recordx_do_full_state_lagrangian_ref
    if name == 'rhsx_do_full_state_paper_ref':
        return exo_rhsx_do_full_state_paper_ref
    if name == 'recordx_do_full_state_paper_ref':
        return exo_recordx_do_full_state_paper_ref
    if name == 'rhsx_hgo_do_lagrangian_ref':
        return exo_rhsx_hgo_do_lagrangian_ref
    if name == 'recordx_hgo_do_lagrangian_ref':
        return exo_recordx_hgo_do_lagrangian_ref
    if name == 'rhsx_hgo_do_paper_ref':
        return exo_rhsx_hgo_do_paper_ref
    if name == 'recordx_hgo_do_paper_ref':
        return exo_recordx_hgo_do_paper_ref
    if name == 'rhsx_do_full_state_momentum_lagrangian_ref':
        return exo_rhsx_do_full_state_momentum_lagrangian_ref
    if name == 'recordx_do_full_state_momentum_lagrangian_ref':
        return exo_recordx_do_full_state_momentum_lagrangian_ref
    if name == 'rhsx_do_full_state_momentum_paper_ref':
        return exo_rhsx_do_full_state_momentum_paper_ref
    if name == 'recordx_do_full_state_momentum_paper_ref':
        return exo_recordx_do_full_state_momentum_paper_ref
    if name == 'rhsx_hgo_do_momentum_lagrangian_ref':
        return exo_rhsx_hgo_do_momentum_lagrangian_ref
    if name == 'recordx_hgo_do_momentum_lagrangian_ref':
        return exo_recordx_hgo_do_momentum_lagrangian_ref
    if name == 'rhsx_hgo_do_momentum_paper_ref':
        return exo_rhsx_hgo_do_momentum_paper_ref
    if name == 'recordx_hgo_do_momentum_paper_ref':
        return exo_recordx_hgo_do_momentum_paper_ref
    return NULL

N_TRIG = 4

cdef delayed_fn delayed_pointer(str name):
    if name == 'rhsd_nominal_lagrangian':
        return exo_rhsd_nominal_lagrangian
    if name == 'recordd_nominal_lagrangian':
        return exo_recordd_nominal_lagrangian
    if name == 'rhsd_nominal_paper':
        return exo_rhsd_nominal_paper
    if name == 'recordd_nominal_paper':
        return exo_recordd_nominal_paper
    if name == 'rhsd_do_full_state_lagrangian':
        return exo_rhsd_do_full_state_lagrangian
    if name == 'recordd_do_full_state_lagrangian':
        return exo_recordd_do_full_state_lagrangian
    if name == 'rhsd_do_full_state_paper':
        return exo_rhsd_do_full_state_paper
    if name == 'recordd_do_full_state_paper':
        return exo_recordd_do_full_state_paper
    if name == 'rhsd_hgo_do_lagrangian':
        return exo_rhsd_hgo_do_lagrangian
    if name == 'recordd_hgo_do_lagrangian':
        return exo_recordd_hgo_do_lagrangian
    if name == 'rhsd_hgo_do_paper':
        return exo_rhsd_hgo_do_paper
    if name == 'recordd_hgo_do_paper':
        return exo_recordd_hgo_do_paper
    return NULL
