// The Neumann-triangle gate (docs/formulation.md §6.7; Hu & Adams 2006): the lens of
// verification/cases/three_phase/neumann_lens.toml (equal coefficients, every angle 120 deg) with CSF at 50
// particles across, run to t = 0.5 (8.6 capillary times sqrt(rho R^3 / sigma) of the initial disc;
// the spreading lens's kinetic energy peaks at t = 0.05 and is below 2 % of the peak at t = 0.5,
// reports/results/three_phase), then measured.
//
// The bound on each angle, derived from the measurement's resolution: the interface points are
// midpoints of particle pairs across an interface, so they locate it to within one particle
// spacing dx, and the triple point (where the fitted arcs meet) is located along each arc to
// within dx; a shift dx along an arc of radius R turns its tangent by dx / R. An angle is the
// difference of two tangents, so |theta - theta_Neumann| <= 2 dx / R_min, R_min the smaller fitted
// radius (here dx = 0.02 and, for the 120-deg lens with the initial disc's area, two segments of
// half-angle 60 deg, A = 2 R^2 (pi/3 - sin 60 cos 60) = 1.228 R^2 = pi 0.15^2, so R = 0.24: about
// 10 deg). The measured area between the arcs, for the same reason, is within dx/2 times the lens
// perimeter P of the initial disc's area (the flow conserves the lens's volume; the arcs' area is
// the measurement): |A - pi R0^2| <= P dx / 2.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "neumann_lens_case.hpp"

namespace sphst::three_phase {
namespace {

constexpr double deg = 180 / std::numbers::pi;

TEST(NeumannTriangle, ExactAnglesFromTheLawOfCosines) {
  const auto equal = neumann_angles(1, 1, 1);
  for (double a : equal) EXPECT_NEAR(a * deg, 120, 1e-12);
  const auto unequal = neumann_angles(1, 0.7, 0.7);  // s01, s02, s12
  EXPECT_NEAR(unequal[2] * deg, std::acos(0.02 / 0.98) * deg, 1e-12);
  EXPECT_NEAR(unequal[0] + unequal[1] + unequal[2], 2 * std::numbers::pi, 1e-12);
  // Lami: s12 / sin(theta_0) = s02 / sin(theta_1) = s01 / sin(theta_2).
  const auto asym = neumann_angles(1, 0.8, 0.6);
  EXPECT_NEAR(0.6 / std::sin(asym[0]), 0.8 / std::sin(asym[1]), 1e-12);
  EXPECT_NEAR(0.6 / std::sin(asym[0]), 1.0 / std::sin(asym[2]), 1e-12);
}

TEST(NeumannTriangleGate, EqualCoefficientsCsf50) {
  LensConfig c;
  c.model = SurfaceTensionModel::csf;
  c.sigmas = SigmaSet::equal;
  c.resolution = 50;
  c.t_end = 0.5;
  const LensResult r = run_lens(c);
  ASSERT_FALSE(r.blown_up) << r.blow_up_reason;
  const LensShape& s = r.shape;
  ASSERT_TRUE(s.valid) << "no lens: the fitted arcs do not intersect";
  const double r_min = std::min(s.arc_02.radius, s.arc_12.radius);
  const double bound = 2 * r.dx / r_min;
  for (std::size_t side = 0; side < 2; ++side)
    for (std::size_t k = 0; k < 3; ++k)
      EXPECT_NEAR(s.angles[side][k], r.neumann[k], bound)
          << (side ? "right" : "left") << " triple point, angle inside phase " << k << ": " << s.angles[side][k] * deg
          << " deg vs " << r.neumann[k] * deg << " +- " << bound * deg;
  EXPECT_NEAR(s.area, r.initial_area, s.perimeter * r.dx / 2) << "lens area from the arcs";
  RecordProperty("angles_left_deg", std::to_string(s.angles[0][0] * deg) + " " + std::to_string(s.angles[0][1] * deg) + " " +
                                        std::to_string(s.angles[0][2] * deg));
  RecordProperty("wall_seconds", std::to_string(r.wall_seconds));
}

}  // namespace
}  // namespace sphst::three_phase
