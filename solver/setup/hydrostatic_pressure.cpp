#include "setup/hydrostatic_pressure.hpp"

#include <cmath>
#include <stdexcept>

#include "setup/lattice_fill.hpp"

namespace sphst {

Real hydrostatic_pressure(const SceneConfig& scene, const EquationOfState& eos, const std::array<Real, 3>& x) {
  int axis = -1;
  for (int k = 0; k < scene.dim; ++k)
    if (scene.physics.gravity[static_cast<std::size_t>(k)] != 0) axis = axis < 0 ? k : scene.dim;
  if (axis < 0 || axis == scene.dim) throw std::invalid_argument("hydrostatic_pressure: gravity must act along one axis");
  const auto k = static_cast<std::size_t>(axis);
  const Real g = std::abs(scene.physics.gravity[k]), up = scene.physics.gravity[k] < 0 ? 1 : -1;  // "up" is against g
  const Real top = up > 0 ? scene.domain_max[k] : scene.domain_min[k];
  const Real depth = (top - x[k]) * up;  // > 0 below the top
  const Real sign = depth < 0 ? -1 : 1, cells = std::abs(depth) / scene.dx;
  const auto whole = static_cast<long long>(std::floor(cells + 1e-9));
  const Real part = std::max<Real>(cells - static_cast<Real>(whole), 0) * scene.dx;
  // One Runge-Kutta step of dp/dd = g rho(p) over the depth increment dd in the cell of the point
  // `offset` (in depth, towards the top) from x.
  auto step = [&](Real p, Real offset, Real dd) {
    std::array<Real, 3> point = x;
    point[k] -= up * offset;
    const int phase = phase_at(scene, point);
    auto f = [&](Real q) { return g * eos.density(phase, q); };
    const Real k1 = f(p), k2 = f(p + 0.5 * dd * k1), k3 = f(p + 0.5 * dd * k2), k4 = f(p + dd * k3);
    return p + dd / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  };
  Real p = eos.background;  // at the top (the background pressure, 0 without one)
  for (long long i = whole; i >= 1; --i) p = step(p, -sign * scene.dx * static_cast<Real>(i), sign * scene.dx);  // top down
  return step(p, 0, sign * part);  // x's own part of its cell
}

}  // namespace sphst
