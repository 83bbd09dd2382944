/* Embedded sampled-data controller of model exo2 (hip and knee, the paper's leg (Table 1)), single precision: HGO (27), DO (12), flatness law (18-19, 28-29) or state feedback; models/exo2.toml.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#ifndef EXO2_F32_CONTROLLER_H
#define EXO2_F32_CONTROLLER_H

typedef float exo2_f32_real;

/* Joints, in the order of every array of 2: q1 hip (thigh), q2 knee (shank). */
enum { EXO2_F32_JOINTS = 2, EXO2_F32_N_OBS = 8 };

/* Controller configurations (the scenarios' four), observer discretizations and observers. */
enum { EXO2_F32_CTRL_NOMINAL = 0, EXO2_F32_CTRL_DO = 1, EXO2_F32_CTRL_HGO_DO = 2, EXO2_F32_CTRL_HGO_DO_FB = 3 };
enum { EXO2_F32_RK4 = 0, EXO2_F32_EULER = 1 };
enum { EXO2_F32_HGO = 0, EXO2_F32_FILTERED_HGO = 1 };
/* Control laws (docs/state-feedback.md), what the state feedback is fed, and its operating point. */
enum { EXO2_F32_FLATNESS = 0, EXO2_F32_STATE_FEEDBACK = 1 };
enum { EXO2_F32_FEEDBACK_STATE = 0, EXO2_F32_FEEDBACK_HGO = 1 };
enum { EXO2_F32_FEEDFORWARD_NONE = 0, EXO2_F32_FEEDFORWARD_REFERENCE = 1 };

/* What a step did: OK; SATURATED: some joint's torque was clipped to its limit; BAD_MEASUREMENT:
 * a measurement it reads was not finite, nothing advanced, the last torque held; BAD_STATE: the
 * update was not finite, rolled back, the last torque held. */
typedef enum { EXO2_F32_OK = 0, EXO2_F32_SATURATED = 1, EXO2_F32_BAD_MEASUREMENT = 2, EXO2_F32_BAD_STATE = 3 } exo2_f32_status;

typedef struct {
    exo2_f32_real m[2];  /* link masses [kg] */
    exo2_f32_real l[2];  /* link lengths [m] */
    exo2_f32_real d[2];  /* centre of mass along the link from the proximal joint [m] */
    exo2_f32_real d_perp[2];  /* centre of mass across the link, positive towards its turning side [m] (docs/design.md 1) */
    exo2_f32_real I[2];  /* link inertias about the centre of mass [kg m^2] */
    exo2_f32_real g;  /* gravity [m/s^2] */
} exo2_f32_controller_model;

/* The model file's chain (models/exo2.toml): an initialiser of exo2_f32_controller_model. */
#define EXO2_F32_MODEL_FILE_VALUES {{3.0F, 2.0F}, {0.5F, 0.4F}, {0.25F, 0.2F}, {0.0F, 0.0F}, {0.05F, 0.02F}, 9.81F}

typedef struct {
    exo2_f32_controller_model model;  /* the controller's model of the chain */
    exo2_f32_real kp[2];  /* position gains [1/s^2] */
    exo2_f32_real kd[2];  /* velocity gains [1/s] */
    exo2_f32_real alpha[2];  /* disturbance observer gains [1/s] */
    exo2_f32_real theta[2];  /* high-gain observer gains [1/s] */
    exo2_f32_real tau_max[2];  /* actuator limit |tau_i| <= tau_max_i [N m] (INFINITY or a large number: none) */
    exo2_f32_real Ts;  /* sample period [s] */
    int config;   /* EXO2_F32_CTRL_NOMINAL, _DO (measured qdot), _HGO_DO (as printed),
                     _HGO_DO_FB (HGO fed tauhat) */
    int method;   /* EXO2_F32_RK4 (default) or EXO2_F32_EULER: the observers' integration over one sample */
    int observer; /* EXO2_F32_HGO (27) or EXO2_F32_FILTERED_HGO (low-pass filtered innovation) */
    /* The law: EXO2_F32_FLATNESS (0, eq. 18-19, 28-29) or EXO2_F32_STATE_FEEDBACK, tau = u_eq - K (x - x_eq)
     * (docs/state-feedback.md); the members below are read by the state feedback only (zero them otherwise). */
    int law;
    int feedback;    /* x: EXO2_F32_FEEDBACK_STATE the measured (q, qdot_meas), EXO2_F32_FEEDBACK_HGO the HGO's
                        estimate (qhat, what; an HGO configuration) */
    int feedforward; /* EXO2_F32_FEEDFORWARD_NONE: x_eq, u_eq below; _REFERENCE: x_eq = (q_d, qdot_d), u_eq =
                        M(q_d) qddot_d + c(q_d, qdot_d) + G(q_d) of the controller's model (eq. 1) */
    int do_ff;       /* 1: minus the DO's torque-unit estimate M tauhat (17), as the flatness law (18) */
    exo2_f32_real K[2 * 2 * 2];  /* the gain, 2 rows of 2 x 2, row-major, on x = (q1, qdot1, q2, ...) */
    exo2_f32_real x_eq[2 * 2];      /* the operating point's state, (q1, qdot1, q2, ...) */
    exo2_f32_real u_eq[2];          /* and its torque [N m] */
} exo2_f32_controller_params;

typedef struct {
    exo2_f32_real s[8];        /* observer state: qhat1, what1, ..., qhat2, what2, then z1..z2,
                                then eta1..eta2 (filtered HGO) */
    exo2_f32_real tau[2];          /* torque applied (after the limit) since the last sample: zero-order hold */
    exo2_f32_real tauhat[2];       /* DO estimate, acceleration units (12) */
    exo2_f32_real tauhat_d[2];     /* its torque-unit form M tauhat (17) */
    long k;                   /* samples taken since init or reset (stops at LONG_MAX) */
} exo2_f32_controller;

/* Start the estimates at the first measured angles q0, velocities and disturbance at zero. */
void exo2_f32_controller_init(exo2_f32_controller *c, const exo2_f32_controller_params *p, const exo2_f32_real q0[2]);

/* Restart the observers from the measurement q (as init): qhat = q, what = 0, tauhat = 0, torque 0. */
void exo2_f32_controller_reset(exo2_f32_controller *c, const exo2_f32_controller_params *p, const exo2_f32_real q[2]);

/* One sample: advance the observers over Ts with the held torque, then the law (the flatness law toward the
 * reference q_d, qdot_d, qddot_d of this sample, or the state feedback), clipped to [-tau_max, tau_max].
 * qdot_meas is read by the NOMINAL and DO configurations and by the state feedback fed the state (there
 * NULL is a BAD_MEASUREMENT; NULL is fine otherwise: an HGO measures angles only). tau_out: the torque. */
exo2_f32_status exo2_f32_controller_step(exo2_f32_controller *c, const exo2_f32_controller_params *p,
    const exo2_f32_real q_meas[2], const exo2_f32_real qdot_meas[2], const exo2_f32_real q_d[2],
    const exo2_f32_real qdot_d[2], const exo2_f32_real qddot_d[2], exo2_f32_real tau_out[2]);

/* Optional helper, not called by step: q_d = amp sin(freq t) + offset and its exact derivatives. */
void exo2_f32_controller_sine_reference(exo2_f32_real t, const exo2_f32_real amp[2], const exo2_f32_real freq[2],
    const exo2_f32_real offset[2], exo2_f32_real q_d[2], exo2_f32_real qdot_d[2], exo2_f32_real qddot_d[2]);

#endif
