#pragma once
// The flow physics of one particle pair (a, b), each formula once, as small inline functions.
// Notation of docs/formulation.md: r_ab = r_a - r_b, v_ab = v_a - v_b, grad_W = grad_a W_ab.
#include <algorithm>

#include "core/types.hpp"

namespace sphst {

// Summation density, Morris 2000 (R 4.1): contribution m_b W_ab to rho_a.
inline Real density_summation_term(Real m_b, Real W) { return m_b * W; }

// Number-density summation, Hu & Adams 2006: rho_a = m_a sigma_a with sigma_a = sum_b W_ab
// (so V_a = m_a / rho_a = 1 / sigma_a): the contribution m_a W_ab to rho_a.
inline Real number_density_summation_term(Real m_a, Real W) { return m_a * W; }

// Continuity equation (R 2.8): contribution m v_ab . grad_a W_ab to drho_a/dt, with m = m_b
// (mass over density) or m = m_a (number density, the time derivative of m_a sum_b W_ab).
template <int Dim>
Real continuity_term(Real m, const Vec<Dim>& v_ab, const Vec<Dim>& grad_W) {
  return m * v_ab.dot(grad_W);
}

// Symmetric pressure acceleration, Morris 2000 (R 4.6): -m_b (p_a + p_b)/(rho_a rho_b) grad_a W_ab.
template <int Dim>
Vec<Dim> symmetric_pressure_term(Real m_b, Real p_a, Real p_b, Real rho_a, Real rho_b, const Vec<Dim>& grad_W) {
  return (-m_b * (p_a + p_b) / (rho_a * rho_b)) * grad_W;
}

// Pressure acceleration in the p/rho^2 form (R 2.11): -m_b (p_a/rho_a^2 + p_b/rho_b^2) grad_a W_ab.
template <int Dim>
Vec<Dim> rho2_pressure_term(Real m_b, Real p_a, Real p_b, Real rho_a, Real rho_b, const Vec<Dim>& grad_W) {
  return (-m_b * (p_a / (rho_a * rho_a) + p_b / (rho_b * rho_b))) * grad_W;
}

// Inter-particle-averaged pressure acceleration, Hu & Adams 2006:
// -(p_a V_a^2 + p_b V_b^2) / m_a grad_a W_ab with V = m / rho. Pairwise antisymmetric in force;
// with number-density summation it conserves energy (as rho2 does with mass summation).
template <int Dim>
Vec<Dim> hu_adams_pressure_term(Real m_a, Real p_a, Real p_b, Real V_a, Real V_b, const Vec<Dim>& grad_W) {
  return (-(p_a * V_a * V_a + p_b * V_b * V_b) / m_a) * grad_W;
}

// Laminar viscosity, Morris et al. 1997 (R 4.7) with dynamic viscosity:
// m_b (mu_a + mu_b)/(rho_a rho_b) (r_ab . grad_a W_ab)/(|r_ab|^2 + eta^2) v_ab, eta^2 = 0.01 h^2.
template <int Dim>
Vec<Dim> morris_viscosity_term(Real m_b, Real mu_a, Real mu_b, Real rho_a, Real rho_b, const Vec<Dim>& r_ab, Real r2,
                               const Vec<Dim>& grad_W, const Vec<Dim>& v_ab, Real eta2) {
  return (m_b * (mu_a + mu_b) / (rho_a * rho_b) * r_ab.dot(grad_W) / (r2 + eta2)) * v_ab;
}

// Monaghan artificial viscosity (R 2.12-2.14): -m_b Pi_ab grad_a W_ab with
// Pi_ab = -nu min(v_ab . r_ab, 0)/(|r_ab|^2 + 0.01 h^2), nu = alpha h c_ab / rho_ab (approaching pairs only).
template <int Dim>
Vec<Dim> artificial_viscosity_term(Real m_b, Real alpha, Real h, Real c_ab, Real rho_ab, const Vec<Dim>& r_ab, Real r2,
                                   const Vec<Dim>& v_ab, const Vec<Dim>& grad_W) {
  const Real nu = alpha * h * c_ab / rho_ab;
  const Real pi_ab = -nu * std::min(v_ab.dot(r_ab), Real(0)) / (r2 + 0.01 * h * h);
  return (-m_b * pi_ab) * grad_W;
}

// XSPH velocity correction (R 2.21): eps m_b v_ba / rho_ab W_ab, rho_ab = (rho_a + rho_b)/2.
template <int Dim>
Vec<Dim> xsph_term(Real eps, Real m_b, const Vec<Dim>& v_ba, Real rho_a, Real rho_b, Real W) {
  return (eps * m_b * W / (0.5 * (rho_a + rho_b))) * v_ba;
}

// Particle-shifting concentration gradient, Lind et al. (2012) with their anti-clumping term
// (R = 0.2, n = 4): V_b (1 + R (W_ab / W(dx))^n) grad_a W_ab.
template <int Dim>
Vec<Dim> shifting_gradient_term(Real V_b, Real W, Real W_dx, const Vec<Dim>& grad_W) {
  const Real ratio2 = (W / W_dx) * (W / W_dx);
  return (V_b * (1 + 0.2 * ratio2 * ratio2)) * grad_W;
}

// Particle-shifting velocity, Skillen et al. (2013) (shift D grad C with D = A h |v| dt, so
// the shift per unit time does not depend on dt), with the component along the interface
// normal removed where it is reliable so that particles do not diffuse across the interface
// (as Mokos et al. 2017 do for two phases).
template <int Dim>
Vec<Dim> shifting_velocity(Real A, Real h, Real speed, Vec<Dim> grad_C, const Vec<Dim>& interface_normal_unit) {
  grad_C -= grad_C.dot(interface_normal_unit) * interface_normal_unit;
  return (-A * h * speed) * grad_C;
}

// Thermal energy equation, symmetric form (R 2.19 with its typo corrected to p_a/rho_a^2):
// du_a/dt contribution 1/2 m_b (p_a/rho_a^2 + p_b/rho_b^2) v_ab . grad_a W_ab.
template <int Dim>
Real thermal_energy_term(Real m_b, Real p_a, Real p_b, Real rho_a, Real rho_b, const Vec<Dim>& v_ab,
                         const Vec<Dim>& grad_W) {
  return 0.5 * m_b * (p_a / (rho_a * rho_a) + p_b / (rho_b * rho_b)) * v_ab.dot(grad_W);
}

}  // namespace sphst
