// The analyses of the Morris drop cases (morris_case.hpp) against signals whose answer is known
// (the period of a damped oscillation, also when it is quantised in steps as the x semi-axis is;
// the time-averaged pressure jump), and the short gates of the three cases (docs/formulation.md
// §6.3-6.5): equilibrium rod, square droplet, oscillating rod. The 3D and density-ratio drops'
// gates are in ../sphere_3d and ../density_ratio.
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

// y = A e^(-gamma t) sin(2 pi t / T) sampled every dt: the crossings of the mean fall at multiples
// of T/2 up to the shift of the mean by the damping (a fraction gamma T / (2 pi)^2 of T at most)
// and the linear interpolation between samples (O(dt^2 / T)).
TEST(MorrisCases, PeriodFromCrossingsOfADampedOscillation) {
  const double T = 0.3245, gamma = 0.5, dt = 1e-3;
  std::vector<double> t, y, quantised;
  for (int i = 0; i <= 1000; ++i) {
    t.push_back(i * dt);
    y.push_back(0.01 * std::exp(-gamma * t.back()) * std::sin(2 * std::numbers::pi * t.back() / T));
    quantised.push_back(0.2 + 0.02 * std::round(y.back() / 0.002));  // steps of a tenth of the amplitude
  }
  const auto clean = period_from_crossings(t, y), stepped = period_from_crossings(t, quantised);
  ASSERT_TRUE(clean && stepped);
  EXPECT_NEAR(*clean, T, 0.01 * T);
  EXPECT_NEAR(*stepped, T, 0.03 * T);  // steps move each crossing by up to dt x amplitude / step slope
  EXPECT_FALSE(period_from_crossings({0, 1, 2}, {0, 1, 2}));  // no oscillation, no period
}

TEST(MorrisCases, PressureJumpIsAveragedOverTheLateSamples) {
  DropCaseResult r;
  for (int i = 0; i <= 10; ++i) {
    DropSample sample{};
    sample.t = 0.1 * i;
    sample.pressure_jump = i < 5 ? 100.0 : 4.0 + (i % 2 ? 0.1 : -0.1);
    r.samples.push_back(sample);
  }
  EXPECT_NEAR(mean_pressure_jump(r, 0.5), 4.0, 1e-12);  // samples 5..10: three at 4.1, three at 3.9; the 100s excluded
}

// The gates of the three cases: each measures what the study measures, on the study's own run of
// its configuration (the study's sampling), against the bounds stored in gates.csv
// (reports/gate_baselines.py: |error| + 3 x its uncertainty on both sides, a period's lower bound
// 0), and each must fail on the faults it is there to catch, planted here through the scene: the
// surface tension doubled or halved (a force off by a factor 2: a wrong coefficient, a lost or
// doubled pair term, the 2D curvature in 3D). A sign flip is not plantable through the scene
// (sigma > 0 is enforced); it moves the jump and the period further than a halving does.
const std::filesystem::path gates_file = std::filesystem::path(SPHST_SOURCE_DIR) / "verification/cases/morris/gates.csv";

// The equilibrium rod at 25 across (R = 6.25 dx), t = 2, quintic hdx 1.5: the pressure jump's time
// mean over the second half against sigma/R = 4. The stress form's jump does not converge (its
// instability: -40 %, -63 % at 50, 100 across), so it is held only to running without a blow-up.
TEST(MorrisCases, EquilibriumRodPressureJumpIsSigmaOverR) {
  for (SurfaceTensionModel model : {SurfaceTensionModel::csf, SurfaceTensionModel::singularity_free, SurfaceTensionModel::stress}) {
    const DropCaseConfig c = gate_config(DropCase::equilibrium_rod, model, 25, 2.0);
    const double jump = gate_jump(c);
    std::printf("%s: pressure jump %.4f\n", c.label().c_str(), jump);
    if (model == SurfaceTensionModel::stress) continue;
    const GateBound bound = gate_bound(gates_file, "rod_jump", surface_tension_model<2>(model).name);
    expect_within(bound, jump, c.label());
  }
}

TEST(MorrisCases, EquilibriumRodGateCatchesADoubledOrHalvedSurfaceTension) {
  const DropCaseConfig c = gate_config(DropCase::equilibrium_rod, SurfaceTensionModel::csf, 25, 2.0);
  const GateBound bound = gate_bound(gates_file, "rod_jump", "csf");
  expect_sigma_faults_caught(c, bound, gate_jump);
}

// The square droplet at 40 across (dx = 0.025), t = 0.6 (relaxed: at mu = 0.05 the corners have
// retracted by then), against the equal-area circle R = 0.3 / sqrt(pi): (1) the corners have gone:
// the largest |x - xc| is at most R + dx/2 (a disc of particle centres reaches R - dx/2 .. R; the
// square starts at 0.1945); (2) the equivalent radius sqrt(2 <|x - xc|^2>) is within 3 % of R (the
// particles keep their area; the study gives -1.3 % and -0.7 % at 40 and 80 across: the lattice's
// second moment, O(dx)); (3) the jump against sigma/R = 5.908, bounded as the rod's. The stress
// form only runs without a blow-up.
TEST(MorrisCases, SquareDropletRelaxesToTheEqualAreaCircle) {
  for (SurfaceTensionModel model : {SurfaceTensionModel::csf, SurfaceTensionModel::singularity_free, SurfaceTensionModel::stress}) {
    const DropCaseConfig c = gate_config(DropCase::square_droplet, model, 40, 0.6);
    const DropCaseResult r = run_drop_case(c);
    const double R = 0.3 / std::sqrt(std::numbers::pi), jump = mean_pressure_jump(r, 0.3);
    const DropSample& last = r.samples.back();
    std::printf("%s: jump %.4f (sigma/R %.4f), corner %.4f (start %.4f), equivalent radius %.4f (R %.4f)\n",
                c.label().c_str(), jump, r.sigma / R, last.corner_radius, r.samples.front().corner_radius,
                last.equivalent_radius, R);
    ASSERT_FALSE(r.blown_up) << c.label() << ": " << r.blow_up_reason;
    if (model == SurfaceTensionModel::stress) continue;
    EXPECT_LE(last.corner_radius, R + 0.5 * r.dx) << c.label();
    EXPECT_NEAR(last.equivalent_radius, R, 0.03 * R) << c.label();
    const GateBound bound = gate_bound(gates_file, "square_jump", surface_tension_model<2>(model).name);
    EXPECT_NEAR(bound.reference, r.sigma / R, 1e-4) << "the stored reference is this case's sigma/R";
    expect_within(bound, jump, c.label());
  }
}

TEST(MorrisCases, SquareDropletGateCatchesADoubledOrHalvedSurfaceTension) {
  const DropCaseConfig c = gate_config(DropCase::square_droplet, SurfaceTensionModel::csf, 40, 0.6);
  const GateBound bound = gate_bound(gates_file, "square_jump", "csf");
  expect_sigma_faults_caught(c, bound, gate_jump);
}

// The oscillating rod at 50 across (R = 10 dx), mu = 0.005, t = 1 (the study's run): the period of
// the deformation moment from crossings of its mean against the exact viscous mode-2 period
// T = 0.344028 of a rod in an equal fluid at nu = 0.005 (reference/viscous_rod.py; the inviscid
// 0.3245 is 6 % shorter). CSF only: the singularity-free and stress periods (+17.9 %, +34 % at 50
// across) are gated by the rod and square jumps.
TEST(MorrisCases, OscillatingRodPeriodIsTheViscousModeTwoPeriod) {
  const DropCaseConfig c = gate_config(DropCase::oscillating_rod, SurfaceTensionModel::csf, 50, 1.0);
  const double period = gate_period(c);
  const GateBound bound = gate_bound(gates_file, "rod_period", "csf");
  std::printf("%s: period %.4f (viscous reference %.4f, %+.1f %%)\n", c.label().c_str(), period, bound.reference,
              100 * bound.relative_error(period));
  EXPECT_NEAR(bound.reference, 0.344028, 1e-6);
  expect_within(bound, period, c.label());
}

TEST(MorrisCases, OscillatingRodGateCatchesADoubledOrHalvedSurfaceTension) {
  const DropCaseConfig c = gate_config(DropCase::oscillating_rod, SurfaceTensionModel::csf, 50, 1.0);
  const GateBound bound = gate_bound(gates_file, "rod_period", "csf");
  expect_sigma_faults_caught(c, bound, gate_period);
}

}  // namespace
}  // namespace sphst::morris_cases
