#pragma once
// The surface-tension formulas of Morris (2000) and of the variational model (docs/formulation.md §4), each once. Convention
// (§3): n = grad c points into colour 1, kappa = -div n^ (+1/R on a colour-1 disc), so the
// capillary force sigma kappa n points into the drop.
#include <cmath>

#include "core/types.hpp"

namespace sphst {

// CSF acceleration, Morris 2000 (R 4.18): -(sigma/rho_a) (div n^)_a n_a = (sigma/rho_a) kappa_a n_a,
// with the unnormalised n_a (its magnitude is the surface delta).
template <int Dim>
Vec<Dim> csf_acceleration(Real sigma, Real rho_a, Real kappa_a, const Vec<Dim>& n_a) {
  return (sigma * kappa_a / rho_a) * n_a;
}

// Capillary stress S = delta_s (I - n^ (x) n^) (R 4.21), zero where the normal is not reliable,
// minus I max(delta_s) in the stabilised form (R 4.22; `offset` = max delta_s, else 0).
template <int Dim>
Mat<Dim> capillary_stress(Real delta, const Vec<Dim>& unit_normal, bool reliable, Real offset) {
  const Mat<Dim> S = reliable ? Mat<Dim>(delta * (Mat<Dim>::Identity() - unit_normal * unit_normal.transpose()))
                              : Mat<Dim>::Zero();
  return S - offset * Mat<Dim>::Identity();
}

// The capillary stress applied to a vector g without forming it (R 4.21-4.22):
// S g = delta_s (g - n^ (n^ . g)) where the normal is reliable, minus offset g.
template <int Dim>
Vec<Dim> capillary_stress_times(Real delta, const Vec<Dim>& unit_normal, bool reliable, Real offset, const Vec<Dim>& g) {
  const Vec<Dim> Sg = reliable ? Vec<Dim>(delta * (g - unit_normal * unit_normal.dot(g))) : Vec<Dim>::Zero();
  return Sg - offset * g;
}

// Momentum-conserving stress acceleration, Lafaurie et al. 1994 / Morris 2000 (R 4.20):
// sigma m_b (S_a + S_b)/(rho_a rho_b) . grad_a W_ab, antisymmetric in the pair, from
// S_a grad_a W_ab and S_b grad_a W_ab (capillary_stress_times).
template <int Dim>
Vec<Dim> stress_term(Real sigma, Real m_b, const Vec<Dim>& S_a_grad_W, const Vec<Dim>& S_b_grad_W, Real rho_a, Real rho_b) {
  return (sigma * m_b / (rho_a * rho_b)) * (S_a_grad_W + S_b_grad_W);
}

// Hu & Adams 2006 colour-gradient pair term (JCP 213:844, Eq. 17 as used by Adami et al. 2010 Eq. 14):
// (V_a^2 + V_b^2) c~_ab grad_a W_ab / V_a, with the density-weighted inter-particle colour
// c~_ab = (rho_b c_a + rho_a c_b) / (rho_a + rho_b).
template <int Dim>
Vec<Dim> hu_adams_color_gradient_term(Real V_a, Real V_b, Real c_a, Real c_b, Real rho_a, Real rho_b, const Vec<Dim>& grad_W) {
  const Real c_ab = (rho_b * c_a + rho_a * c_b) / (rho_a + rho_b);
  return ((V_a * V_a + V_b * V_b) * c_ab / V_a) * grad_W;
}

// The Hu & Adams 2006 surface stress applied to a vector g (Eq. 13): Pi g = |grad c| (g / d - n^ (n^ . g)) in d
// dimensions (sigma factored out), where the gradient is reliable; 0 elsewhere.
template <int Dim>
Vec<Dim> hu_adams_stress_times(Real magnitude, const Vec<Dim>& unit_normal, bool reliable, const Vec<Dim>& g) {
  return reliable ? Vec<Dim>(magnitude * (g / Real(Dim) - unit_normal * unit_normal.dot(g))) : Vec<Dim>::Zero();
}

// Hu & Adams 2006 surface-stress acceleration pair term (Eq. 12): (sigma / m_a) (V_a^2 Pi_a + V_b^2 Pi_b) grad_a W_ab,
// from Pi_a grad_a W_ab and Pi_b grad_a W_ab (hu_adams_stress_times); antisymmetric as a force.
template <int Dim>
Vec<Dim> hu_adams_stress_term(Real sigma, Real m_a, Real V_a, Real V_b, const Vec<Dim>& Pi_a_grad_W, const Vec<Dim>& Pi_b_grad_W) {
  return (sigma / m_a) * (V_a * V_a * Pi_a_grad_W + V_b * V_b * Pi_b_grad_W);
}

// Singularity-free pressure, Morris 2000 (R 4.24): p* = p - sigma kappa c.
inline Real singularity_free_pressure(Real p, Real sigma, Real kappa, Real c) { return p - sigma * kappa * c; }

// Singularity-free force per unit mass, Morris 2000 (R 4.25): -(sigma/rho_a) c_a grad kappa_a.
template <int Dim>
Vec<Dim> singularity_free_acceleration(Real sigma, Real rho_a, Real c_a, const Vec<Dim>& grad_kappa) {
  return (-sigma * c_a / rho_a) * grad_kappa;
}

// Regularised surface delta of the variational model (docs/formulation.md §4): sqrt(|n|^2 + eps^2) - eps,
// smooth at n = 0 and 0 there, so that sigma sum_a V_a delta_a is 0 without an interface.
template <int Dim>
Real regularised_surface_delta(const Vec<Dim>& n, Real eps) {
  return std::sqrt(n.squaredNorm() + eps * eps) - eps;
}

// Its gradient with respect to n: n / sqrt(|n|^2 + eps^2) (the unit normal where |n| >> eps).
template <int Dim>
Vec<Dim> regularised_unit_normal(const Vec<Dim>& n, Real eps) {
  return n / std::sqrt(n.squaredNorm() + eps * eps);
}

// Variational pair force, the exact -dE_s/dx_k pair term of E_s = sigma sum_a V_a delta_a with the
// colour-difference normal at fixed V (docs/formulation.md §4):
// -sigma V_k V_b (c_b - c_k) H_kb (n^_k + n^_b), given H_kb (n^_k + n^_b); antisymmetric in k, b.
template <int Dim>
Vec<Dim> surface_energy_pair_force(Real sigma, Real V_k, Real V_b, Real c_k, Real c_b, const Vec<Dim>& H_times_normals) {
  return (-sigma * V_k * V_b * (c_b - c_k)) * H_times_normals;
}

// Capillary time-step limit, Brackbill et al. 1992 Eq. 61 / Morris 2000 Eq. 28 (docs/formulation.md §5):
// 0.25 sqrt(rho_avg h^3 / (2 pi sigma)).
Real capillary_time_step_limit(Real h, Real rho_avg, Real sigma);

}  // namespace sphst
