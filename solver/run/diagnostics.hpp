#pragma once
// Global diagnostics of one step, reduced in storage order (a fixed order, so the result does
// not depend on the thread count), and the first non-finite particle for blow-up detection.
#include <array>
#include <cmath>
#include <optional>

#include "particles/particles.hpp"

namespace sphst {

struct Diagnostics {
  Real kinetic_energy = 0;        // sum 1/2 m |v|^2
  std::array<Real, 3> momentum{};  // sum m v
  Real angular_momentum_z = 0;    // sum m (x v_y - y v_x), about the origin
  Real mass = 0;
  Real max_speed = 0;
  Index fastest_particle = -1;            // original id of the particle at max_speed
  std::optional<Index> first_non_finite;  // original id of the first particle with a NaN/inf
  // Energy budget (docs/formulation.md §2), filled by the simulation from its models:
  Real compressional_energy = 0;  // sum m u(rho), u the EOS's compressional energy per unit mass
  Real thermal_energy = 0;        // sum m u_thermal (0 unless the thermal energy equation is on)
  Real surface_energy = 0;        // sigma sum V delta_s (0 without surface tension)
  Real potential_energy = 0;      // -sum m g . x (0 without gravity)
  Real viscous_dissipation = 0;   // kinetic energy the viscous force has taken since t = 0 (0 without viscosity)
  Real total_energy() const { return kinetic_energy + compressional_energy + surface_energy + potential_energy; }
  // What an energy-conserving discretisation keeps constant (to the integrator's order): the total
  // energy plus what viscosity has dissipated.
  Real energy_budget() const { return total_energy() + viscous_dissipation; }
};

template <int Dim>
Diagnostics compute_diagnostics(const Particles<Dim>& p) {
  Diagnostics d;
  Index bad_slot = p.owned;
  for (Index i = 0; i < p.owned; ++i) {
    const auto s = static_cast<std::size_t>(i);
    const Vec<Dim>& v = p.velocity[s];
    const Vec<Dim>& x = p.position[s];
    const Real m = p.mass[s];
    const Real v2 = v.squaredNorm();
    d.kinetic_energy += 0.5 * m * v2;
    for (int k = 0; k < Dim; ++k) d.momentum[k] += m * v[k];
    d.angular_momentum_z += m * (x[0] * v[1] - x[1] * v[0]);
    d.mass += m;
    if (std::sqrt(v2) > d.max_speed) {
      d.max_speed = std::sqrt(v2);
      d.fastest_particle = p.id[s];
    }
    const bool finite = std::isfinite(v2) && x.allFinite() && std::isfinite(p.density[s]) && std::isfinite(p.pressure[s]);
    if (!finite && (bad_slot == p.owned || p.id[s] < p.id[static_cast<std::size_t>(bad_slot)])) bad_slot = i;
  }
  if (bad_slot != p.owned) d.first_non_finite = p.id[static_cast<std::size_t>(bad_slot)];
  return d;
}

}  // namespace sphst
