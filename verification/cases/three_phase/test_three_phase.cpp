// The Neumann-triangle gate (docs/formulation.md §6.7; Hu & Adams 2006): the lens of
// verification/cases/three_phase/neumann_lens.toml (equal coefficients, every angle 120 deg) with CSF at 50
// particles across, run to t = 0.5 (8.6 capillary times sqrt(rho R^3 / sigma) of the initial disc;
// the spreading lens's kinetic energy peaks at t = 0.05 and is below 2 % of the peak at t = 0.5,
// reports/results/three_phase), then measured: the largest relative error of the six angles at the
// two triple points against the Neumann triangle's, bounded by gates.csv (reports/gate_baselines.py:
// the error plus 3 x the measurement's resolution 2 dx / R_min over sqrt 3, a uniform error's
// standard deviation: the interface points locate an interface to within dx, the triple point
// moves by up to dx along each arc, turning its tangent by dx / R).
//
// What the gate guards is the phase-wise decomposition of the coefficients at this resolution:
// fed the unequal coefficients (sigma_02 = sigma_12 = 0.7: a wrong ratio), the lens's angles
// move by up to 30 deg and the gate fails (the planted-fault test below). It does not show
// convergence: the angle error at 50 across (3.5 deg) is smaller than at 100 and 150 across, where
// the lens settles 9-13 deg from 120 (reports/results/three_phase: a converged departure the
// geometry issue investigates). A common scale of all three coefficients leaves the angles as they
// are; the drop-case gates catch that. The measured area between the arcs, for the measurement's
// same resolution, is within dx/2 times the lens perimeter P of the initial disc's area (the flow
// conserves the lens's volume; the arcs' area is the measurement): |A - pi R0^2| <= P dx / 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "gate_bounds.hpp"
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

const std::filesystem::path gates_file = std::filesystem::path(SPHST_SOURCE_DIR) / "verification/cases/three_phase/gates.csv";

LensResult gate_run(SigmaSet sigmas) {
  LensConfig c;
  c.model = SurfaceTensionModel::csf;
  c.sigmas = sigmas;
  c.resolution = 50;
  c.t_end = 0.5;
  return run_lens(c);
}

TEST(NeumannTriangleGate, EqualCoefficientsCsf50) {
  const LensResult r = gate_run(SigmaSet::equal);
  ASSERT_FALSE(r.blown_up) << r.blow_up_reason;
  const LensShape& s = r.shape;
  ASSERT_TRUE(s.valid) << "no lens: the fitted arcs do not intersect";
  const cases::GateBound bound = cases::gate_bound(gates_file, "lens_angles", "csf");
  const double error = largest_angle_error(s, r.neumann);
  std::printf("lens angles left %.3f %.3f %.3f deg: largest error %.2f %% (bound %.2f %%)\n", s.angles[0][0] * deg,
              s.angles[0][1] * deg, s.angles[0][2] * deg, 100 * error, 100 * bound.upper);
  EXPECT_TRUE(bound.error_holds(error)) << "largest angle error " << error << " outside [" << bound.lower << ", " << bound.upper << "]";
  EXPECT_NEAR(s.area, r.initial_area, s.perimeter * r.dx / 2) << "lens area from the arcs";
  RecordProperty("wall_seconds", std::to_string(r.wall_seconds));
}

TEST(NeumannTriangleGate, CatchesAWrongCoefficientRatio) {
  const LensResult r = gate_run(SigmaSet::unequal);  // the decomposition fed sigma_02 = sigma_12 = 0.7 instead of 1
  ASSERT_TRUE(r.shape.valid);
  const cases::GateBound bound = cases::gate_bound(gates_file, "lens_angles", "csf");
  EXPECT_FALSE(bound.error_holds(largest_angle_error(r.shape, neumann_angles(1, 1, 1))));
}

}  // namespace
}  // namespace sphst::three_phase
