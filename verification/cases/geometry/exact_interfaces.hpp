#pragma once
// Interfaces with exact normals and curvature (docs/formulation.md §6.2), in periodic boxes, for the
// geometry tests and studies: a flat band, a circle, a sine-wave band and a sphere. Colour 1 is
// inside (the band, the disc, the ball). The exact values at a particle are those of the
// interface point closest to it, in the convention of solver/interface/geometry_pairs.hpp: the
// normal points into colour 1, and kappa = -div n^ (+1/R for the disc, +2/R for the sphere).
// Besides the interface's curvature, the curvature of the parallel curve (surface) through the
// particle: at signed distance d it is sum_i k_i / (1 - k_i d) over the principal curvatures k_i
// (all equal here: one in 2D, 1/R twice on the sphere), 1/r for the disc. It is what SPH
// estimates at a particle off the interface as dx/h -> 0 (the level sets of a smoothed disc are
// circles), so the error against it isolates the discretisation error from the offset d.
#include <memory>
#include <optional>
#include <string>

#include "core/types.hpp"
#include "neighbours/domain.hpp"

namespace sphst::study {

template <int Dim>
struct InterfacePoint {
  Vec<Dim> normal;  // exact unit normal at the closest interface point, into colour 1
  Real kappa = 0;     // exact curvature there
  Real distance = 0;  // signed distance to the interface, > 0 in colour 1
  Real kappa_level = 0;  // curvature of the parallel curve (surface) through the point
};

// The point data from the closest point's normal, principal curvature k (each of the Dim - 1
// equal ones) and signed distance d.
template <int Dim>
InterfacePoint<Dim> interface_point(const Vec<Dim>& normal, Real k, Real d) {
  return {normal, (Dim - 1) * k, d, (Dim - 1) * k / (1 - k * d)};
}

template <int Dim>
class ExactInterface {
 public:
  virtual ~ExactInterface() = default;
  virtual std::string name() const = 0;
  virtual Domain<Dim> domain() const = 0;  // periodic on every axis
  virtual InterfacePoint<Dim> closest(const Vec<Dim>& x) const = 0;
  bool inside(const Vec<Dim>& x) const { return closest(x).distance > 0; }
  // The largest |kappa| on the interface (0 for the flat band): the scale of curvature errors.
  virtual Real curvature_scale() const = 0;
  // The centre of a disc (for ring arrangements); none for other shapes.
  virtual std::optional<Vec<Dim>> center() const { return std::nullopt; }
};

// Band 0.25 < y < 0.75 in the periodic box 0.5 x 1 (docs/formulation.md §6.1): two flat interfaces.
std::unique_ptr<ExactInterface<2>> flat_band();
// Disc (Dim 2) or ball (Dim 3) of radius 0.25 centred in the periodic unit box.
template <int Dim>
std::unique_ptr<ExactInterface<Dim>> centred_ball(Real radius = 0.25);
// Band 0.25 + A sin(2 pi x) < y < 0.75 + A sin(2 pi x) in the periodic unit box (A = 0.05 by
// default: curvature up to 4 pi^2 A = 1.97, radius of curvature >= 0.51, more than twice the
// distance 0.25 of any point to its nearest interface, so the closest point is unique there).
std::unique_ptr<ExactInterface<2>> sine_band(Real amplitude = 0.05);

}  // namespace sphst::study
