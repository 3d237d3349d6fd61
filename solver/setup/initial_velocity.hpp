#pragma once
// Random initial velocities of fixed magnitude (docs/formulation.md §6.1): every particle gets
// `speed` in a direction drawn from a portable generator (std::mt19937_64, whose output the
// standard fixes, mapped to angles by our own arithmetic), then the mass-weighted mean is
// subtracted so the total momentum is zero. Particles are visited in original-id order, so
// the field depends only on the seed and the particle set.
#include <cstdint>
#include <span>
#include <vector>

#include "core/types.hpp"

namespace sphst {

template <int Dim>
void assign_random_velocities(std::span<Vec<Dim>> velocity, std::span<const Real> mass, Real speed,
                              std::uint64_t seed);

// The oscillating rod's initial field (docs/formulation.md §6.5, after Morris 2000), x, y from the centre:
// u = V0 (x/r0)(1 - y^2/(r0 r)) e^(-r/r0), v = -V0 (y/r0)(1 - x^2/(r0 r)) e^(-r/r0); 0 at r = 0.
Vec<2> oscillating_rod_velocity(const Vec<2>& position, const Vec<2>& center, Real V0, Real r0);

// The mode-2 potential flow of a drop of radius R about `center` (Lamb 1932 §275; docs/formulation.md §7),
// the exact linear initial condition of a pure mode-2 oscillation released at zero deformation:
// phi = A P(x) inside, B P(x) / r^(d+2) outside (the Kelvin transform of P, harmonic), with P the
// harmonic x^2 - y^2 (2D) or x^2 - (y^2 + z^2)/2 (3D, axisymmetric about x), A = U / (2R) and
// B = -2 A R^(d+2) / d, so v_r is continuous at r = R and equals U at the poles (+-R, 0, 0).
template <int Dim>
Vec<Dim> drop_mode2_velocity(const Vec<Dim>& position, const Vec<Dim>& center, Real radius, Real U);

}  // namespace sphst
