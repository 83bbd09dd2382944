/* Parameter structs of the exogen kernels (docs/design.md sections 2-7).
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of docs/design.md. Do not edit by hand:
 * change derive/ or models/ and run `make derive`.
 */
#ifndef EXO3_PARAMS_H
#define EXO3_PARAMS_H

typedef struct {
    double m[3];  /* link masses [kg] */
    double l[3];  /* link lengths [m] */
    double d[3];  /* centre of mass along the link from the proximal joint [m] */
    double d_perp[3];  /* centre of mass across the link, positive towards its turning side [m] (docs/design.md 1) */
    double I[3];  /* link inertias about the centre of mass [kg m^2] */
    double g;  /* gravity [m/s^2] */
} exo3_model;

typedef struct {
    exo3_model plant;  /* the simulated plant */
    exo3_model ctrl;  /* the controller's and observers' model of it */
    double kp[3];  /* position gains [1/s^2] */
    double kd[3];  /* velocity gains [1/s] */
    double alpha[3];  /* disturbance observer gains [1/s] */
    double theta[3];  /* high-gain observer gains [1/s] */
    double ref_amp[3];  /* reference amplitudes [rad] */
    double ref_freq[3];  /* reference frequencies [rad/s] */
    double ref_offset[3];  /* reference offsets [rad] */
    double k[3][2];  /* k[i][j]: stiffness of joint i's angle in force component j (x, y) [N/rad] */
    double r[3][2];  /* r[i][j]: delay of joint i's angle in force component j [s] */
    double tau_load[3];  /* load torque step [N m] */
    double t_on;  /* disturbance onset [s] */
    double friction_b[3];  /* plant viscous friction b [N m s/rad] (unmodelled by the controller) */
    double friction_fc[3];  /* plant Coulomb friction Fc [N m]: Fc tanh(qdot / eps) */
    double friction_eps;  /* velocity scale eps of the smooth Coulomb term [rad/s] */
    double tau_max[3];  /* actuator limit: |tau| <= tau_max [N m] (infinity: none) */
    double hgo_uses_tauhat;  /* 1: HGO fed by the DO estimate, 0: as printed (docs/design.md section 6) */
} exo3_params;

#endif
