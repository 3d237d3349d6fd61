#pragma once
// Errors of a computed interface geometry against an ExactInterface, over the reliable particles
// closer than `band` to the interface:
// - normal angle: the angle between n^ and the exact normal at the closest interface point
//   (atan2 of the cross and dot products, accurate for small angles), in radians;
// - kappa: kappa - kappa_exact at the closest interface point; kappa_level: kappa minus the
//   curvature of the parallel curve (surface) through the particle (exact_interfaces.hpp);
// - L2 is the root mean square over the particles (all volumes are alike up to a ring's
//   segment-area spread), Linf the maximum;
// - interface-averaged curvature error: the delta-weighted mean sum_a (kappa_a - kappa_exact,a)
//   V_a |n_a| / sum_a V_a |n_a| (for the circle and sphere, where kappa_exact is constant, the
//   weighted mean curvature minus kappa_exact).
#include <limits>
#include <string>
#include <vector>

#include "interface/interface_fields.hpp"
#include "particles/particles.hpp"
#include "exact_interfaces.hpp"

namespace sphst::study {

struct GeometryErrors {
  Index count = 0;  // reliable particles measured
  Real angle_l2 = 0, angle_linf = 0;
  Real kappa_l2 = 0, kappa_linf = 0;
  Real kappa_level_l2 = 0, kappa_level_linf = 0;
  Real kappa_mean_error = 0;
};

template <int Dim>
GeometryErrors measure_errors(const Particles<Dim>& particles, const InterfaceFields<Dim>& fields,
                              const ExactInterface<Dim>& shape, Real band = std::numeric_limits<Real>::infinity());

// The angle between two unit vectors, accurate near 0 and pi.
template <int Dim>
Real angle_between(const Vec<Dim>& u, const Vec<Dim>& v);

}  // namespace sphst::study
