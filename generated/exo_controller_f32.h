/* Embedded sampled-data controller, single precision: HGO (27), DO (12), flatness law (18-19, 28-29).
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of ../shared/DESIGN.md. Do not edit by hand:
 * change derive/ and run `make derive`.
 */
#ifndef EXOF_CONTROLLER_H
#define EXOF_CONTROLLER_H

typedef float exof_real;

/* Controller configurations (the scenarios' four) and observer discretizations. */
enum { EXOF_CTRL_NOMINAL = 0, EXOF_CTRL_DO = 1, EXOF_CTRL_HGO_DO = 2, EXOF_CTRL_HGO_DO_FB = 3 };
enum { EXOF_RK4 = 0, EXOF_EULER = 1 };
enum { EXOF_HGO = 0, EXOF_FILTERED_HGO = 1 };

typedef struct {
    exof_real m[2];  /* link masses [kg] */
    exof_real l[2];  /* link lengths [m] */
    exof_real d[2];  /* centre-of-mass distances [m] */
    exof_real I[2];  /* link inertias [kg m^2] */
    exof_real g;  /* gravity [m/s^2] */
} exof_controller_model;

typedef struct {
    exof_controller_model model;  /* the controller's model of the leg */
    exof_real kp[2];  /* position gains [1/s^2] */
    exof_real kd[2];  /* velocity gains [1/s] */
    exof_real alpha[2];  /* disturbance observer gains [1/s] */
    exof_real theta[2];  /* high-gain observer gains [1/s] */
    exof_real ref_amp[2];  /* reference amplitudes [rad] */
    exof_real ref_freq[2];  /* reference frequencies [rad/s] */
    exof_real ref_offset[2];  /* reference offsets [rad] */
    exof_real Ts;  /* sample period [s] */
    int config;   /* EXOF_CTRL_NOMINAL, _DO (measured qdot), _HGO_DO (as printed), _HGO_DO_FB (HGO fed tauhat) */
    int method;   /* EXOF_RK4 (default) or EXOF_EULER: the observers' integration over one sample */
    int observer; /* EXOF_HGO (27) or EXOF_FILTERED_HGO (low-pass filtered innovation) */
} exof_controller_params;

typedef struct {
    exof_real s[8];        /* observer state: qhat1, what1, ..., then z1, ..., then eta1, ... */
    exof_real tau[2];          /* torque applied since the last sample (zero-order hold) */
    exof_real tauhat[2];       /* DO estimate, acceleration units */
    exof_real tauhat_d[2];     /* its torque-unit form M tauhat */
    long k;                   /* samples taken */
} exof_controller;

/* Start the estimates at the first measured angles q0, velocities and disturbance at zero. */
void exof_controller_init(exof_controller *c, const exof_controller_params *p, const exof_real q0[2]);

/* One sample at time t: advance the observers over Ts with the held torque, then the flatness law.
 * qdot_meas is read by the full-state configurations only (NULL is fine with an HGO). */
void exof_controller_step(exof_controller *c, const exof_controller_params *p, exof_real t,
                        const exof_real q_meas[2], const exof_real qdot_meas[2], exof_real tau_out[2]);

#endif
