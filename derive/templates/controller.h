${BANNER}#ifndef ${NS}_CONTROLLER_H
#define ${NS}_CONTROLLER_H

typedef ${REAL} ${ns}_real;

/* Joints, in the order of every array of ${N}: ${JOINTS}. */
enum { ${NS}_JOINTS = ${N}, ${NS}_N_OBS = ${N_OBS} };

/* Controller configurations (the scenarios' four), observer discretizations and observers. */
enum { ${CONFIGS} };
enum { ${NS}_RK4 = 0, ${NS}_EULER = 1 };
enum { ${NS}_HGO = 0, ${NS}_FILTERED_HGO = 1 };
/* Control laws (docs/state-feedback.md), what the state feedback is fed, and its operating point. */
enum { ${NS}_FLATNESS = 0, ${NS}_STATE_FEEDBACK = 1 };
enum { ${NS}_FEEDBACK_STATE = 0, ${NS}_FEEDBACK_HGO = 1 };
enum { ${NS}_FEEDFORWARD_NONE = 0, ${NS}_FEEDFORWARD_REFERENCE = 1 };

/* What a step did: OK; SATURATED: some joint's torque was clipped to its limit; BAD_MEASUREMENT:
 * a measurement it reads was not finite, nothing advanced, the last torque held; BAD_STATE: the
 * update was not finite, rolled back, the last torque held. */
typedef enum { ${STATUS} } ${ns}_status;

typedef struct {
${MODEL}} ${ns}_controller_model;

/* The model file's chain (${SOURCE}): an initialiser of ${ns}_controller_model. */
#define ${NS}_MODEL_FILE_VALUES ${MODEL_VALUES}

typedef struct {
${PARAMS}    int config;   /* ${NS}_CTRL_NOMINAL, _DO (measured qdot), _HGO_DO (as printed),
                     _HGO_DO_FB (HGO fed tauhat) */
    int method;   /* ${NS}_RK4 (default) or ${NS}_EULER: the observers' integration over one sample */
    int observer; /* ${NS}_HGO (27) or ${NS}_FILTERED_HGO (low-pass filtered innovation) */
    /* The law: ${NS}_FLATNESS (0, eq. 18-19, 28-29) or ${NS}_STATE_FEEDBACK, tau = u_eq - K (x - x_eq)
     * (docs/state-feedback.md); the members below are read by the state feedback only (zero them otherwise). */
    int law;
    int feedback;    /* x: ${NS}_FEEDBACK_STATE the measured (q, qdot_meas), ${NS}_FEEDBACK_HGO the HGO's
                        estimate (qhat, what; an HGO configuration) */
    int feedforward; /* ${NS}_FEEDFORWARD_NONE: x_eq, u_eq below; _REFERENCE: x_eq = (q_d, qdot_d), u_eq =
                        M(q_d) qddot_d + c(q_d, qdot_d) + G(q_d) of the controller's model (eq. 1) */
    int do_ff;       /* 1: minus the DO's torque-unit estimate M tauhat (17), as the flatness law (18) */
    ${ns}_real K[${N} * 2 * ${N}];  /* the gain, ${N} rows of 2 x ${N}, row-major, on x = (q1, qdot1, q2, ...) */
    ${ns}_real x_eq[2 * ${N}];      /* the operating point's state, (q1, qdot1, q2, ...) */
    ${ns}_real u_eq[${N}];          /* and its torque [N m] */
} ${ns}_controller_params;

typedef struct {
    ${ns}_real s[${N_OBS}];        /* observer state: qhat1, what1, ..., qhat${N}, what${N}, then z1..z${N},
                                then eta1..eta${N} (filtered HGO) */
    ${ns}_real tau[${N}];          /* torque applied (after the limit) since the last sample: zero-order hold */
    ${ns}_real tauhat[${N}];       /* DO estimate, acceleration units (12) */
    ${ns}_real tauhat_d[${N}];     /* its torque-unit form M tauhat (17) */
    long k;                   /* samples taken since init or reset (stops at LONG_MAX) */
} ${ns}_controller;

/* Start the estimates at the first measured angles q0, velocities and disturbance at zero. */
void ${ns}_controller_init(${ns}_controller *c, const ${ns}_controller_params *p, const ${ns}_real q0[${N}]);

/* Restart the observers from the measurement q (as init): qhat = q, what = 0, tauhat = 0, torque 0. */
void ${ns}_controller_reset(${ns}_controller *c, const ${ns}_controller_params *p, const ${ns}_real q[${N}]);

/* One sample: advance the observers over Ts with the held torque, then the law (the flatness law toward the
 * reference q_d, qdot_d, qddot_d of this sample, or the state feedback), clipped to [-tau_max, tau_max].
 * qdot_meas is read by the NOMINAL and DO configurations and by the state feedback fed the state (there
 * NULL is a BAD_MEASUREMENT; NULL is fine otherwise: an HGO measures angles only). tau_out: the torque. */
${ns}_status ${ns}_controller_step(${ns}_controller *c, const ${ns}_controller_params *p,
    const ${ns}_real q_meas[${N}], const ${ns}_real qdot_meas[${N}], const ${ns}_real q_d[${N}],
    const ${ns}_real qdot_d[${N}], const ${ns}_real qddot_d[${N}], ${ns}_real tau_out[${N}]);

/* Optional helper, not called by step: q_d = amp sin(freq t) + offset and its exact derivatives. */
void ${ns}_controller_sine_reference(${ns}_real t, const ${ns}_real amp[${N}], const ${ns}_real freq[${N}],
    const ${ns}_real offset[${N}], ${ns}_real q_d[${N}], ${ns}_real qdot_d[${N}], ${ns}_real qddot_d[${N}]);

#endif
