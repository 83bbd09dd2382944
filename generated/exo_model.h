/* Model, interaction, observer and controller kernels.
 *
 * GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`) from the
 * Euler-Lagrange model of ../shared/DESIGN.md. Do not edit by hand:
 * change derive/ and run `make derive`.
 */
#ifndef EXO_MODEL_H
#define EXO_MODEL_H

#include "exo_params.h"

void exo_lagrangian_M(const double * in, const exo_params * p, double * out);
void exo_lagrangian_c(const double * in, const exo_params * p, double * out);
void exo_lagrangian_G(const double * in, const exo_params * p, double * out);
void exo_lagrangian_det(const double * in, const exo_params * p, double * out);
void exo_lagrangian_Minv(const double * in, const exo_params * p, double * out);
void exo_lagrangian_f(const double * in, const exo_params * p, double * out);
void exo_lagrangian_g(const double * in, const exo_params * p, double * out);
void exo_lagrangian_Phi(const double * in, const exo_params * p, double * out);
void exo_lagrangian_do_rhs(const double * in, const exo_params * p, double * out);
void exo_lagrangian_hgo_rhs(const double * in, const exo_params * p, double * out);
void exo_lagrangian_flatness(const double * in, const exo_params * p, double * out);
void exo_foot(const double * in, const exo_params * p, double * out);
void exo_J(const double * in, const exo_params * p, double * out);
void exo_tau_d_taylor(const double * in, const exo_params * p, double * out);
void exo_tau_d_delayed(const double * in, const exo_params * p, double * out);
void exo_reference(const double * in, const exo_params * p, double * out);
void exo_paper_M(const double * in, const exo_params * p, double * out);
void exo_paper_c(const double * in, const exo_params * p, double * out);
void exo_paper_G(const double * in, const exo_params * p, double * out);
void exo_paper_det(const double * in, const exo_params * p, double * out);
void exo_paper_Minv(const double * in, const exo_params * p, double * out);
void exo_paper_f(const double * in, const exo_params * p, double * out);
void exo_paper_g(const double * in, const exo_params * p, double * out);
void exo_paper_Phi(const double * in, const exo_params * p, double * out);
void exo_paper_do_rhs(const double * in, const exo_params * p, double * out);
void exo_paper_hgo_rhs(const double * in, const exo_params * p, double * out);
void exo_paper_flatness(const double * in, const exo_params * p, double * out);

#endif
