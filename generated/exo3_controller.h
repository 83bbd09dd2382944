/* Embedded sampled-data controller of model exo3 (hip, knee and ankle: the paper's leg with a Winter-scaled foot), double precision: HGO (27), DO (12), flatness law (18-19, 28-29) or state feedback; models/exo3.toml.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#ifndef EXO3_CONTROLLER_H
#define EXO3_CONTROLLER_H

typedef double exo3_real;

/* Joints, in the order of every array of 3: q1 hip (thigh), q2 knee (shank), q3 ankle (foot). */
enum { EXO3_JOINTS = 3, EXO3_N_OBS = 12 };

/* Controller configurations (the scenarios' four), observer discretizations and observers. */
enum { EXO3_CTRL_NOMINAL = 0, EXO3_CTRL_DO = 1, EXO3_CTRL_HGO_DO = 2, EXO3_CTRL_HGO_DO_FB = 3 };
enum { EXO3_RK4 = 0, EXO3_EULER = 1 };
enum { EXO3_HGO = 0, EXO3_FILTERED_HGO = 1 };
/* Control laws (docs/state-feedback.md), what the state feedback is fed, and its operating point. */
enum { EXO3_FLATNESS = 0, EXO3_STATE_FEEDBACK = 1 };
enum { EXO3_FEEDBACK_STATE = 0, EXO3_FEEDBACK_HGO = 1 };
enum { EXO3_FEEDFORWARD_NONE = 0, EXO3_FEEDFORWARD_REFERENCE = 1 };

/* What a step did: OK; SATURATED: some joint's torque was clipped to its limit; BAD_MEASUREMENT:
 * a measurement it reads was not finite, nothing advanced, the last torque held; BAD_STATE: the
 * update was not finite, rolled back, the last torque held. */
typedef enum { EXO3_OK = 0, EXO3_SATURATED = 1, EXO3_BAD_MEASUREMENT = 2, EXO3_BAD_STATE = 3 } exo3_status;

typedef struct {
    exo3_real m[3];  /* link masses [kg] */
    exo3_real l[3];  /* link lengths [m] */
    exo3_real d[3];  /* centre of mass along the link from the proximal joint [m] */
    exo3_real d_perp[3];  /* centre of mass across the link, positive towards its turning side [m] (docs/design.md 1) */
    exo3_real I[3];  /* link inertias about the centre of mass [kg m^2] */
    exo3_real g;  /* gravity [m/s^2] */
} exo3_controller_model;

/* The model file's chain (models/exo3.toml): an initialiser of exo3_controller_model. */
#define EXO3_MODEL_FILE_VALUES {{3.0, 2.0, 0.62}, {0.5, 0.4, 0.25}, {0.25, 0.2, 0.125}, {0.0, 0.0, 0.0}, {0.05, 0.02, 0.0087}, 9.81}

typedef struct {
    exo3_controller_model model;  /* the controller's model of the chain */
    exo3_real kp[3];  /* position gains [1/s^2] */
    exo3_real kd[3];  /* velocity gains [1/s] */
    exo3_real alpha[3];  /* disturbance observer gains [1/s] */
    exo3_real theta[3];  /* high-gain observer gains [1/s] */
    exo3_real tau_max[3];  /* actuator limit |tau_i| <= tau_max_i [N m] (INFINITY or a large number: none) */
    exo3_real Ts;  /* sample period [s] */
    int config;   /* EXO3_CTRL_NOMINAL, _DO (measured qdot), _HGO_DO (as printed),
                     _HGO_DO_FB (HGO fed tauhat) */
    int method;   /* EXO3_RK4 (default) or EXO3_EULER: the observers' integration over one sample */
    int observer; /* EXO3_HGO (27) or EXO3_FILTERED_HGO (low-pass filtered innovation) */
    /* The law: EXO3_FLATNESS (0, eq. 18-19, 28-29) or EXO3_STATE_FEEDBACK, tau = u_eq - K (x - x_eq)
     * (docs/state-feedback.md); the members below are read by the state feedback only (zero them otherwise). */
    int law;
    int feedback;    /* x: EXO3_FEEDBACK_STATE the measured (q, qdot_meas), EXO3_FEEDBACK_HGO the HGO's
                        estimate (qhat, what; an HGO configuration) */
    int feedforward; /* EXO3_FEEDFORWARD_NONE: x_eq, u_eq below; _REFERENCE: x_eq = (q_d, qdot_d), u_eq =
                        M(q_d) qddot_d + c(q_d, qdot_d) + G(q_d) of the controller's model (eq. 1) */
    int do_ff;       /* 1: minus the DO's torque-unit estimate M tauhat (17), as the flatness law (18) */
    exo3_real K[3 * 2 * 3];  /* the gain, 3 rows of 2 x 3, row-major, on x = (q1, qdot1, q2, ...) */
    exo3_real x_eq[2 * 3];      /* the operating point's state, (q1, qdot1, q2, ...) */
    exo3_real u_eq[3];          /* and its torque [N m] */
} exo3_controller_params;

typedef struct {
    exo3_real s[12];        /* observer state: qhat1, what1, ..., qhat3, what3, then z1..z3,
                                then eta1..eta3 (filtered HGO) */
    exo3_real tau[3];          /* torque applied (after the limit) since the last sample: zero-order hold */
    exo3_real tauhat[3];       /* DO estimate, acceleration units (12) */
    exo3_real tauhat_d[3];     /* its torque-unit form M tauhat (17) */
    long k;                   /* samples taken since init or reset (stops at LONG_MAX) */
} exo3_controller;

/* Start the estimates at the first measured angles q0, velocities and disturbance at zero. */
void exo3_controller_init(exo3_controller *c, const exo3_controller_params *p, const exo3_real q0[3]);

/* Restart the observers from the measurement q (as init): qhat = q, what = 0, tauhat = 0, torque 0. */
void exo3_controller_reset(exo3_controller *c, const exo3_controller_params *p, const exo3_real q[3]);

/* One sample: advance the observers over Ts with the held torque, then the law (the flatness law toward the
 * reference q_d, qdot_d, qddot_d of this sample, or the state feedback), clipped to [-tau_max, tau_max].
 * qdot_meas is read by the NOMINAL and DO configurations and by the state feedback fed the state (there
 * NULL is a BAD_MEASUREMENT; NULL is fine otherwise: an HGO measures angles only). tau_out: the torque. */
exo3_status exo3_controller_step(exo3_controller *c, const exo3_controller_params *p,
    const exo3_real q_meas[3], const exo3_real qdot_meas[3], const exo3_real q_d[3],
    const exo3_real qdot_d[3], const exo3_real qddot_d[3], exo3_real tau_out[3]);

/* Optional helper, not called by step: q_d = amp sin(freq t) + offset and its exact derivatives. */
void exo3_controller_sine_reference(exo3_real t, const exo3_real amp[3], const exo3_real freq[3],
    const exo3_real offset[3], exo3_real q_d[3], exo3_real qdot_d[3], exo3_real qddot_d[3]);

#endif
