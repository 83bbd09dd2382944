${BANNER}#ifndef ${NS}_CONTROLLER_H
#define ${NS}_CONTROLLER_H

typedef ${REAL} ${ns}_real;

/* Joints, in the order of every array of ${N}: ${JOINTS}. */
enum { ${NS}_JOINTS = ${N}, ${NS}_N_OBS = ${N_OBS} };

/* Controller configurations (the scenarios' four), observer discretizations and observers. */
enum { ${CONFIGS} };
enum { ${NS}_RK4 = 0, ${NS}_EULER = 1 };
enum { ${NS}_HGO = 0, ${NS}_FILTERED_HGO = 1 };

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

/* One sample: advance the observers over Ts with the held torque, then the flatness law toward the
 * reference q_d, qdot_d, qddot_d of this sample, clipped to [-tau_max, tau_max]. qdot_meas is read by
 * the NOMINAL and DO configurations only (NULL is fine with an HGO). tau_out: the torque to apply. */
${ns}_status ${ns}_controller_step(${ns}_controller *c, const ${ns}_controller_params *p,
    const ${ns}_real q_meas[${N}], const ${ns}_real qdot_meas[${N}], const ${ns}_real q_d[${N}],
    const ${ns}_real qdot_d[${N}], const ${ns}_real qddot_d[${N}], ${ns}_real tau_out[${N}]);

/* Optional helper, not called by step: q_d = amp sin(freq t) + offset and its exact derivatives. */
void ${ns}_controller_sine_reference(${ns}_real t, const ${ns}_real amp[${N}], const ${ns}_real freq[${N}],
    const ${ns}_real offset[${N}], ${ns}_real q_d[${N}], ${ns}_real qdot_d[${N}], ${ns}_real qddot_d[${N}]);

#endif
