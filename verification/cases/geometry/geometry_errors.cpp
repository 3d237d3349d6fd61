#include "geometry_errors.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace sphst::study {

template <int Dim>
Real angle_between(const Vec<Dim>& u, const Vec<Dim>& v) {
  Real cross;
  if constexpr (Dim == 2) cross = std::abs(u[0] * v[1] - u[1] * v[0]);
  else cross = u.cross(v).norm();
  return std::atan2(cross, u.dot(v));
}
template Real angle_between<2>(const Vec<2>&, const Vec<2>&);
template Real angle_between<3>(const Vec<3>&, const Vec<3>&);

template <int Dim>
GeometryErrors measure_errors(const Particles<Dim>& p, const InterfaceFields<Dim>& g, const ExactInterface<Dim>& shape,
                              Real band) {
  GeometryErrors e;
  Real angle2 = 0, kappa2 = 0, level2 = 0, weighted = 0, weight = 0;
  for (Index a = 0; a < p.owned; ++a) {
    const auto s = static_cast<std::size_t>(a);
    if (!g.reliable[s]) continue;
    const InterfacePoint<Dim> exact = shape.closest(p.position[s]);
    if (!(std::abs(exact.distance) < band)) continue;
    const Real angle = angle_between<Dim>(g.unit_normal[s], exact.normal);
    const Real dk = g.kappa[s] - exact.kappa, dk_level = g.kappa[s] - exact.kappa_level;
    ++e.count;
    angle2 += angle * angle;
    kappa2 += dk * dk;
    level2 += dk_level * dk_level;
    e.angle_linf = std::max(e.angle_linf, angle);
    e.kappa_linf = std::max(e.kappa_linf, std::abs(dk));
    e.kappa_level_linf = std::max(e.kappa_level_linf, std::abs(dk_level));
    const Real w = g.volume[s] * g.normal_magnitude[s];
    weighted += dk * w;
    weight += w;
  }
  if (e.count > 0) {
    e.angle_l2 = std::sqrt(angle2 / static_cast<Real>(e.count));
    e.kappa_l2 = std::sqrt(kappa2 / static_cast<Real>(e.count));
    e.kappa_level_l2 = std::sqrt(level2 / static_cast<Real>(e.count));
    e.kappa_mean_error = weighted / weight;
  }
  return e;
}

template GeometryErrors measure_errors<2>(const Particles<2>&, const InterfaceFields<2>&, const ExactInterface<2>&, Real);
template GeometryErrors measure_errors<3>(const Particles<3>&, const InterfaceFields<3>&, const ExactInterface<3>&, Real);

}  // namespace sphst::study
