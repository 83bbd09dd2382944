/* Embedded sampled-data controller, double precision: HGO (27), DO (12), flatness law (18-19, 28-29).
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of ../shared/DESIGN.md. Do not edit by hand:
 * change derive/ and run `make derive`.
 */
#ifndef EXO_CONTROLLER_H
#define EXO_CONTROLLER_H

typedef double exo_real;

/* Controller configurations (the scenarios' four) and observer discretizations. */
enum { EXO_CTRL_NOMINAL = 0, EXO_CTRL_DO = 1, EXO_CTRL_HGO_DO = 2, EXO_CTRL_HGO_DO_FB = 3 };
enum { EXO_RK4 = 0, EXO_EULER = 1 };
enum { EXO_HGO = 0, EXO_FILTERED_HGO = 1 };

typedef struct {
    exo_real m[2];  /* link masses [kg] */
    exo_real l[2];  /* link lengths [m] */
    exo_real d[2];  /* centre-of-mass distances [m] */
    exo_real I[2];  /* link inertias [kg m^2] */
    exo_real g;  /* gravity [m/s^2] */
} exo_controller_model;

typedef struct {
    exo_controller_model model;  /* the controller's model of the leg */
    exo_real kp[2];  /* position gains [1/s^2] */
    exo_real kd[2];  /* velocity gains [1/s] */
    exo_real alpha[2];  /* disturbance observer gains [1/s] */
    exo_real theta[2];  /* high-gain observer gains [1/s] */
    exo_real ref_amp[2];  /* reference amplitudes [rad] */
    exo_real ref_freq[2];  /* reference frequencies [rad/s] */
    exo_real ref_offset[2];  /* reference offsets [rad] */
    exo_real Ts;  /* sample period [s] */
    int config;   /* EXO_CTRL_NOMINAL, _DO (measured qdot), _HGO_DO (as printed), _HGO_DO_FB (HGO fed tauhat) */
    int method;   /* EXO_RK4 (default) or EXO_EULER: the observers' integration over one sample */
    int observer; /* EXO_HGO (27) or EXO_FILTERED_HGO (low-pass filtered innovation) */
} exo_controller_params;

typedef struct {
    exo_real s[8];        /* observer state: qhat1, what1, ..., then z1, ..., then eta1, ... */
    exo_real tau[2];          /* torque applied since the last sample (zero-order hold) */
    exo_real tauhat[2];       /* DO estimate, acceleration units */
    exo_real tauhat_d[2];     /* its torque-unit form M tauhat */
    long k;                   /* samples taken */
} exo_controller;

/* Start the estimates at the first measured angles q0, velocities and disturbance at zero. */
void exo_controller_init(exo_controller *c, const exo_controller_params *p, const exo_real q0[2]);

/* One sample at time t: advance the observers over Ts with the held torque, then the flatness law.
 * qdot_meas is read by the full-state configurations only (NULL is fine with an HGO). */
void exo_controller_step(exo_controller *c, const exo_controller_params *p, exo_real t,
                        const exo_real q_meas[2], const exo_real qdot_meas[2], exo_real tau_out[2]);

#endif
