// The short gates of the 3D drops (docs/formulation.md §6.8): static sphere, oscillating sphere,
// on the drop-case library of ../morris (morris_case.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <optional>

#include "drop_gates.hpp"
#include "morris_case.hpp"
#include "surface_tension/surface_tension.hpp"

namespace sphst::morris_cases {
namespace {

// The gates of the 3D drops, bounded as the 2D ones (../morris/drop_gates.hpp, gates.csv here) and
// each failing on a planted doubled or halved surface tension. The 2D Laplace value sigma/R in
// place of 2 sigma/R, or the 2D mode-2 frequency, is the same fault as a halved sigma for the jump
// and close to it for the period.
const std::filesystem::path gates_file = std::filesystem::path(SPHST_SOURCE_DIR) / "verification/cases/sphere_3d/gates.csv";

// The static sphere at 20 across (R = 5 dx), Wendland C2 hdx 1.5, CSF, t = 0.4: the jump's mean
// over the second half against 2 sigma / R = 8 (the study, t = 1: +8.3 %, +3.8 %, +1.3 % at 20,
// 30, 40 across).
TEST(MorrisCases, StaticSpherePressureJumpIsTwoSigmaOverR) {
  const DropCaseConfig c = gate_config(DropCase::static_sphere, SurfaceTensionModel::csf, 20, 0.4);
  const double jump = gate_jump(c);
  const GateBound bound = gate_bound(gates_file, "sphere_jump", "csf");
  std::printf("%s: pressure jump %.4f (2 sigma/R %.4f)\n", c.label().c_str(), jump, bound.reference);
  EXPECT_EQ(bound.reference, 8.0);
  expect_within(bound, jump, c.label());
}

TEST(MorrisCases, StaticSphereGateCatchesADoubledOrHalvedSurfaceTension) {
  const DropCaseConfig c = gate_config(DropCase::static_sphere, SurfaceTensionModel::csf, 20, 0.4);
  const GateBound bound = gate_bound(gates_file, "sphere_jump", "csf");
  expect_sigma_faults_caught(c, bound, gate_jump);
}

// The oscillating sphere at 20 across (R = 5 dx), CSF, mu = 0.005, t = 1 (the study's run): the
// period of the deformation moment against the inviscid 3D mode-2 period T0 = 0.3585 (Lamb 1932
// §275). No viscous 3D reference for two fluids is implemented, so the bound is what can be said
// without one: the period is not shorter than T0 (viscosity and the finite amplitude lengthen it)
// and within the stored error plus its margin above it; a doubled sigma (x0.71) falls below T0.
TEST(MorrisCases, OscillatingSpherePeriodIsTheModeTwoPeriod) {
  const DropCaseConfig c = gate_config(DropCase::oscillating_sphere, SurfaceTensionModel::csf, 20, 1.0);
  const double period = gate_period(c);
  const GateBound bound = gate_bound(gates_file, "sphere_period", "csf");
  std::printf("%s: period %.4f (inviscid 3D mode 2 %.4f, %+.1f %%)\n", c.label().c_str(), period, bound.reference,
              100 * bound.relative_error(period));
  EXPECT_NEAR(bound.reference, 0.358484, 1e-6);
  EXPECT_EQ(bound.lower, 0.0);
  expect_within(bound, period, c.label());
}

TEST(MorrisCases, OscillatingSphereGateCatchesADoubledOrHalvedSurfaceTension) {
  const DropCaseConfig c = gate_config(DropCase::oscillating_sphere, SurfaceTensionModel::csf, 20, 1.0);
  const GateBound bound = gate_bound(gates_file, "sphere_period", "csf");
  expect_sigma_faults_caught(c, bound, gate_period);
}

}  // namespace
}  // namespace sphst::morris_cases
