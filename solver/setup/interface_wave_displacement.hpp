#pragma once
// The displacement that carries a flat interface onto level + a sin(kx) (scene key
// [particles.interface_wave], docs/scene_reference.md): the capillary-wave case's initial shape
// (Prosperetti 1981; docs/formulation.md §6.6). It derives from the stream function
// psi = (a/k) cos(kx) f(|s|/d) (s the signed distance from the level, d the extent), so it is
// divergence-free whatever f, and with f(u) = (1 - u)^2 (1 + 2u) for u < 1, 0 beyond, it is
// continuous with its gradient across the interface (no slip, no gap between the phases, unlike
// the potential-flow field a e^(-k|s|), whose tangential part jumps by 2a cos(kx) and opens a
// gap of up to 2 a^2 k between them), moves the interface points straight along the normal by
// exactly a sin(kx), and leaves every point beyond the extent where it is.
#include <cmath>
#include <numbers>

#include "core/types.hpp"

namespace sphst {

struct WaveDisplacement {
  Real along = 0, normal = 0;  // the displacement's components along the wave and along the normal
  Real jacobian = 1;           // det(I + grad xi): the area (volume) ratio of the mapping at this point
};

// xi_normal = a sin(kx) f, xi_along = (a/k) cos(kx) df/ds, the Jacobian exactly
// det(I + grad xi) = 1 - a^2 (sin^2(kx) (df/ds)^2 + cos^2(kx) f d^2f/ds^2) (the trace of
// grad xi vanishes). x: the coordinate along the wave, s: the signed distance from the level.
inline WaveDisplacement interface_wave_displacement(Real amplitude, Real wavelength, Real extent, Real x, Real s) {
  const Real u = std::abs(s) / extent;
  if (u >= 1) return {};
  const Real k = 2 * std::numbers::pi / wavelength, side = s < 0 ? -1 : 1;
  const Real f = (1 - u) * (1 - u) * (1 + 2 * u);
  const Real df = side * 6 * u * (u - 1) / extent;  // df/ds
  const Real d2f = (12 * u - 6) / (extent * extent);  // d^2f/ds^2
  const Real sin_kx = std::sin(k * x), cos_kx = std::cos(k * x), a = amplitude;
  WaveDisplacement xi;
  xi.normal = a * sin_kx * f;
  xi.along = a / k * cos_kx * df;
  xi.jacobian = 1 - a * a * (sin_kx * sin_kx * df * df + cos_kx * cos_kx * f * d2f);
  return xi;
}

// A bound of |grad xi| (Frobenius) over all points: the largest |entries| a k, 1.5 a/d (twice)
// and 6 a/(k d^2). Below 1 the mapping x + xi(x) is one-to-one (a contraction's perturbation).
inline Real interface_wave_gradient_bound(Real amplitude, Real wavelength, Real extent) {
  const Real k = 2 * std::numbers::pi / wavelength, a = std::abs(amplitude), d = extent;
  return a * std::sqrt(k * k + 2 * 2.25 / (d * d) + 36 / (k * k * d * d * d * d));
}

}  // namespace sphst
