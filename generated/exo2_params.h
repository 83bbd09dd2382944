/* Parameter structs of the exogen kernels (docs/design.md sections 2-7).
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#ifndef EXO2_PARAMS_H
#define EXO2_PARAMS_H

typedef struct {
    double m[2];  /* link masses [kg] */
    double l[2];  /* link lengths [m] */
    double d[2];  /* centre of mass along the link from the proximal joint [m] */
    double d_perp[2];  /* centre of mass across the link, positive towards its turning side [m] (docs/design.md 1) */
    double I[2];  /* link inertias about the centre of mass [kg m^2] */
    double g;  /* gravity [m/s^2] */
} exo2_model;

typedef struct {
    exo2_model plant;  /* the simulated plant */
    exo2_model ctrl;  /* the controller's and observers' model of it */
    double kp[2];  /* position gains [1/s^2] */
    double kd[2];  /* velocity gains [1/s] */
    double alpha[2];  /* disturbance observer gains [1/s] */
    double theta[2];  /* high-gain observer gains [1/s] */
    double ref_amp[2];  /* reference amplitudes [rad] */
    double ref_freq[2];  /* reference frequencies [rad/s] */
    double ref_offset[2];  /* reference offsets [rad] */
    double k[2][2];  /* k[i][j]: stiffness of joint i's angle in force component j (x, y) [N/rad] */
    double r[2][2];  /* r[i][j]: delay of joint i's angle in force component j [s] */
    double tau_load[2];  /* load torque step [N m] */
    double t_on;  /* disturbance onset [s] */
    double friction_b[2];  /* plant viscous friction b [N m s/rad] (unmodelled by the controller) */
    double friction_fc[2];  /* plant Coulomb friction Fc [N m]: Fc tanh(qdot / eps) */
    double friction_eps;  /* velocity scale eps of the smooth Coulomb term [rad/s] */
    double tau_max[2];  /* actuator limit: |tau| <= tau_max [N m] (infinity: none) */
    double hgo_uses_tauhat;  /* 1: HGO fed by the DO estimate, 0: as printed (docs/design.md section 6) */
} exo2_params;

#endif
