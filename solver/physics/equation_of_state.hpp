#pragma once
// Equations of state p(rho) and the compressional energy per unit mass u(rho) that goes with
// each (du/drho = p / rho^2, u(rho0) = 0), per phase (docs/formulation.md §2).
#include <cmath>
#include <vector>

#include "core/types.hpp"
#include "scene/physics_config.hpp"

namespace sphst {

// Isothermal EOS, Morris 2000 (R 4.5): p = c^2 (rho - rho0).
inline Real isothermal_pressure(Real rho, Real rho0, Real c) { return c * c * (rho - rho0); }

// Tait EOS (R 2.22): p = (c^2 rho0 / gamma) ((rho/rho0)^gamma - 1).
inline Real tait_pressure(Real rho, Real rho0, Real c, Real gamma) {
  return c * c * rho0 / gamma * (std::pow(rho / rho0, gamma) - 1);
}

// Their inverses, the density at pressure p (the wall particles' density, Adami et al. 2012 Eq. 28):
// rho0 + p / c^2 and rho0 (1 + gamma p / (c^2 rho0))^(1/gamma) (NaN below the Tait EOS's p(0)).
inline Real isothermal_density(Real p, Real rho0, Real c) { return rho0 + p / (c * c); }
inline Real tait_density(Real p, Real rho0, Real c, Real gamma) {
  return rho0 * std::pow(1 + gamma * p / (c * c * rho0), 1 / gamma);
}

// Isothermal compressional energy per unit mass (docs/formulation.md §2): c^2 [ln(rho/rho0) + rho0/rho - 1].
inline Real isothermal_compressional_energy(Real rho, Real rho0, Real c) {
  return c * c * (std::log(rho / rho0) + rho0 / rho - 1);
}

// Tait compressional energy per unit mass, the integral of p/rho^2 from rho0:
// (c^2/gamma) [((rho/rho0)^(gamma-1) - 1)/(gamma-1) + rho0/rho - 1].
inline Real tait_compressional_energy(Real rho, Real rho0, Real c, Real gamma) {
  return c * c / gamma * ((std::pow(rho / rho0, gamma - 1) - 1) / (gamma - 1) + rho0 / rho - 1);
}

// The compressional energy per unit mass of a uniform background pressure p_b added to either EOS
// (docs/formulation.md §2), the integral of p_b / rho^2 from rho0: p_b (1/rho0 - 1/rho).
inline Real background_pressure_energy(Real rho, Real rho0, Real p_b) { return p_b * (1 / rho0 - 1 / rho); }

// The scene's EOS with the constants of each phase and the background pressure p_b (0: none), which
// shifts every phase's p(rho) by p_b and its energy by background_pressure_energy.
struct EquationOfState {
  EosType type = EosType::isothermal;
  std::vector<Real> rho0, c, gamma;  // per phase
  Real background = 0;

  Real pressure(int phase, Real rho) const {
    const auto p = static_cast<std::size_t>(phase);
    return (type == EosType::isothermal ? isothermal_pressure(rho, rho0[p], c[p])
                                        : tait_pressure(rho, rho0[p], c[p], gamma[p])) +
           background;
  }
  Real density(int phase, Real p) const {
    const auto k = static_cast<std::size_t>(phase);
    const Real p_eos = p - background;
    return type == EosType::isothermal ? isothermal_density(p_eos, rho0[k], c[k]) : tait_density(p_eos, rho0[k], c[k], gamma[k]);
  }
  Real compressional_energy(int phase, Real rho) const {
    const auto p = static_cast<std::size_t>(phase);
    return (type == EosType::isothermal ? isothermal_compressional_energy(rho, rho0[p], c[p])
                                        : tait_compressional_energy(rho, rho0[p], c[p], gamma[p])) +
           background_pressure_energy(rho, rho0[p], background);
  }
};

}  // namespace sphst
