/* Embedded sampled-data controller of model exo2 (hip and knee, the paper's leg (Table 1)), double precision: HGO (27), DO (12), flatness law (18-19, 28-29) or state feedback; models/exo2.toml.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#ifndef EXO2_CONTROLLER_H
#define EXO2_CONTROLLER_H

typedef double exo2_real;

/* Joints, in the order of every array of 2: q1 hip (thigh), q2 knee (shank). */
enum { EXO2_JOINTS = 2, EXO2_N_OBS = 8 };

/* Controller configurations (the scenarios' four), observer discretizations and observers. */
enum { EXO2_CTRL_NOMINAL = 0, EXO2_CTRL_DO = 1, EXO2_CTRL_HGO_DO = 2, EXO2_CTRL_HGO_DO_FB = 3 };
enum { EXO2_RK4 = 0, EXO2_EULER = 1 };
enum { EXO2_HGO = 0, EXO2_FILTERED_HGO = 1 };
/* Control laws (docs/state-feedback.md), what the state feedback is fed, and its operating point. */
enum { EXO2_FLATNESS = 0, EXO2_STATE_FEEDBACK = 1 };
enum { EXO2_FEEDBACK_STATE = 0, EXO2_FEEDBACK_HGO = 1 };
enum { EXO2_FEEDFORWARD_NONE = 0, EXO2_FEEDFORWARD_REFERENCE = 1 };

/* What a step did: OK; SATURATED: some joint's torque was clipped to its limit; BAD_MEASUREMENT:
 * a measurement it reads was not finite, nothing advanced, the last torque held; BAD_STATE: the
 * update was not finite, rolled back, the last torque held. */
typedef enum { EXO2_OK = 0, EXO2_SATURATED = 1, EXO2_BAD_MEASUREMENT = 2, EXO2_BAD_STATE = 3 } exo2_status;

typedef struct {
    exo2_real m[2];  /* link masses [kg] */
    exo2_real l[2];  /* link lengths [m] */
    exo2_real d[2];  /* centre of mass along the link from the proximal joint [m] */
    exo2_real d_perp[2];  /* centre of mass across the link, positive towards its turning side [m] (docs/design.md 1) */
    exo2_real I[2];  /* link inertias about the centre of mass [kg m^2] */
    exo2_real g;  /* gravity [m/s^2] */
} exo2_controller_model;

/* The model file's chain (models/exo2.toml): an initialiser of exo2_controller_model. */
#define EXO2_MODEL_FILE_VALUES {{3.0, 2.0}, {0.5, 0.4}, {0.25, 0.2}, {0.0, 0.0}, {0.05, 0.02}, 9.81}

typedef struct {
    exo2_controller_model model;  /* the controller's model of the chain */
    exo2_real kp[2];  /* position gains [1/s^2] */
    exo2_real kd[2];  /* velocity gains [1/s] */
    exo2_real alpha[2];  /* disturbance observer gains [1/s] */
    exo2_real theta[2];  /* high-gain observer gains [1/s] */
    exo2_real tau_max[2];  /* actuator limit |tau_i| <= tau_max_i [N m] (INFINITY or a large number: none) */
    exo2_real Ts;  /* sample period [s] */
    int config;   /* EXO2_CTRL_NOMINAL, _DO (measured qdot), _HGO_DO (as printed),
                     _HGO_DO_FB (HGO fed tauhat) */
    int method;   /* EXO2_RK4 (default) or EXO2_EULER: the observers' integration over one sample */
    int observer; /* EXO2_HGO (27) or EXO2_FILTERED_HGO (low-pass filtered innovation) */
    /* The law: EXO2_FLATNESS (0, eq. 18-19, 28-29) or EXO2_STATE_FEEDBACK, tau = u_eq - K (x - x_eq)
     * (docs/state-feedback.md); the members below are read by the state feedback only (zero them otherwise). */
    int law;
    int feedback;    /* x: EXO2_FEEDBACK_STATE the measured (q, qdot_meas), EXO2_FEEDBACK_HGO the HGO's
                        estimate (qhat, what; an HGO configuration) */
    int feedforward; /* EXO2_FEEDFORWARD_NONE: x_eq, u_eq below; _REFERENCE: x_eq = (q_d, qdot_d), u_eq =
                        M(q_d) qddot_d + c(q_d, qdot_d) + G(q_d) of the controller's model (eq. 1) */
    int do_ff;       /* 1: minus the DO's torque-unit estimate M tauhat (17), as the flatness law (18) */
    exo2_real K[2 * 2 * 2];  /* the gain, 2 rows of 2 x 2, row-major, on x = (q1, qdot1, q2, ...) */
    exo2_real x_eq[2 * 2];      /* the operating point's state, (q1, qdot1, q2, ...) */
    exo2_real u_eq[2];          /* and its torque [N m] */
} exo2_controller_params;

typedef struct {
    exo2_real s[8];        /* observer state: qhat1, what1, ..., qhat2, what2, then z1..z2,
                                then eta1..eta2 (filtered HGO) */
    exo2_real tau[2];          /* torque applied (after the limit) since the last sample: zero-order hold */
    exo2_real tauhat[2];       /* DO estimate, acceleration units (12) */
    exo2_real tauhat_d[2];     /* its torque-unit form M tauhat (17) */
    long k;                   /* samples taken since init or reset (stops at LONG_MAX) */
} exo2_controller;

/* Start the estimates at the first measured angles q0, velocities and disturbance at zero. */
void exo2_controller_init(exo2_controller *c, const exo2_controller_params *p, const exo2_real q0[2]);

/* Restart the observers from the measurement q (as init): qhat = q, what = 0, tauhat = 0, torque 0. */
void exo2_controller_reset(exo2_controller *c, const exo2_controller_params *p, const exo2_real q[2]);

/* One sample: advance the observers over Ts with the held torque, then the law (the flatness law toward the
 * reference q_d, qdot_d, qddot_d of this sample, or the state feedback), clipped to [-tau_max, tau_max].
 * qdot_meas is read by the NOMINAL and DO configurations and by the state feedback fed the state (there
 * NULL is a BAD_MEASUREMENT; NULL is fine otherwise: an HGO measures angles only). tau_out: the torque. */
exo2_status exo2_controller_step(exo2_controller *c, const exo2_controller_params *p,
    const exo2_real q_meas[2], const exo2_real qdot_meas[2], const exo2_real q_d[2],
    const exo2_real qdot_d[2], const exo2_real qddot_d[2], exo2_real tau_out[2]);

/* Optional helper, not called by step: q_d = amp sin(freq t) + offset and its exact derivatives. */
void exo2_controller_sine_reference(exo2_real t, const exo2_real amp[2], const exo2_real freq[2],
    const exo2_real offset[2], exo2_real q_d[2], exo2_real qdot_d[2], exo2_real qddot_d[2]);

#endif
