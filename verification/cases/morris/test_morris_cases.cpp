// The analyses of the Morris drop cases (morris_case.hpp) against signals whose answer is known
// (the period of a damped oscillation, also when it is quantised in steps as the x semi-axis is;
// the time-averaged pressure jump), and the short gates of the three cases (docs/formulation.md
// §6.3-6.5): equilibrium rod, square droplet, oscillating rod. The 3D and density-ratio drops'
// gates are in ../sphere_3d and ../density_ratio.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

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

// The equilibrium rod at 25 particles across (R = 6.25 dx), t = 2, quintic hdx 1.5: the pressure
// jump is within 20 % of sigma/R = 4. The bound comes from the study's convergence
// (reports/results/morris/equilibrium_rod): CSF +13 %, +2.8 %, -0.4 % and singularity-free
// +6.1 %, +2.2 %, -0.15 % at 25, 50, 100 across (both converging to sigma/R), so 20 % is the
// 25-across error with a margin of half of it; a wrong sign (-4), a factor 2 (8) or a half (2) of the force is off by
// 50 % or more. The stress form's jump does not converge (4.44, 2.39, 1.49: its instability), so
// it is held only to running without a blow-up at this resolution.
TEST(MorrisCases, EquilibriumRodPressureJumpIsSigmaOverR) {
  for (SurfaceTensionModel model : {SurfaceTensionModel::csf, SurfaceTensionModel::singularity_free, SurfaceTensionModel::stress}) {
    DropCaseConfig c;
    c.model = model;
    c.particles_across = 25;
    c.t_end = 2.0;
    const DropCaseResult r = run_drop_case(c);
    const double jump = mean_pressure_jump(r, 1.0), expected = r.sigma / r.radius;
    std::printf("%s: pressure jump %.4f (sigma/R %.4f), %ld steps\n", c.label().c_str(), jump, expected, r.steps);
    EXPECT_FALSE(r.blown_up) << c.label() << ": " << r.blow_up_reason;
    if (model != SurfaceTensionModel::stress) {
      EXPECT_NEAR(jump, expected, 0.2 * expected) << c.label();
    }
  }
}

// The square droplet at 40 across (dx = 0.025), t = 0.6 (relaxed: at mu = 0.05 the corners have
// retracted by then; the jump over [0.3, 0.6] differs from the full study's over [1.5, 3] by
// 1.3 % for CSF and 3.3 % for the singularity-free form). Against the equal-area
// circle R = 0.3 / sqrt(pi): (1) the corners have gone: the largest |x - xc| is at most R + dx/2
// (a disc of particle centres reaches R - dx/2 .. R; the square starts at 0.1945); (2) the
// equivalent radius sqrt(2 <|x - xc|^2>) is within 3 % of R (the particles keep their area; the
// study gives -1.3 % and -0.7 % at 40 and 80 across: the lattice's second moment, O(dx)); (3) the
// jump is within 20 % of sigma/R = 5.908: the study's CSF jumps 6.451, 6.034 at 40, 80 across
// (t = 3) converge at order 2.1, so the 40-across error estimate is (6.451 - 6.034) x 4/3 =
// 0.556 (9.4 %); 20 % is twice that (the gate's own CSF error is +10.6 %, SF +6.5 %), and a force
// off by a factor 2 (or 1/2) moves the jump by 100 % (50 %). The stress form (jump 3.92 at 40 across: its instability) only runs without a blow-up.
TEST(MorrisCases, SquareDropletRelaxesToTheEqualAreaCircle) {
  for (SurfaceTensionModel model : {SurfaceTensionModel::csf, SurfaceTensionModel::singularity_free, SurfaceTensionModel::stress}) {
    DropCaseConfig c;
    c.drop_case = DropCase::square_droplet;
    c.model = model;
    c.particles_across = 40;
    c.t_end = 0.6;
    c.record_every = 4;  // the study's n / 10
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
    EXPECT_NEAR(jump, r.sigma / R, 0.2 * r.sigma / R) << c.label();
  }
}

// The oscillating rod at 50 across (R = 10 dx), mu = 0.005, t = 1 (the study's run, so its period
// is reproduced exactly; a shorter run's crossings of the mean are biased by the start-up): the period of
// the deformation moment against the viscous mode-2 period T = 0.344028 of a rod in an equal fluid
// at nu = 0.005 (reference/viscous_rod.py: viscous_rod_mode(2, 1, 1, 0.005, 0.2), tested there;
// the inviscid 0.3245 is 6 % shorter). The study's CSF periods 0.3733, 0.3557 at 50, 100 across
// are +8.5 %, +3.4 %: order 1.3, so the 50-across error estimate is
// (0.3733 - 0.3557) x 2^1.3 / (2^1.3 - 1) = 0.030 (8.6 %). Bound: 15 %, 1.75 times that; a force
// off by a factor 2 or 1/2 scales the period by 0.71 or 1.41, from the measured +8.5 % to -23 % or
// +53 %, both beyond it.
// CSF only: the singularity-free period is +17.9 % at 50 across, the stress form's +34 % (its
// instability); they are gated by the rod and square cases.
TEST(MorrisCases, OscillatingRodPeriodIsTheViscousModeTwoPeriod) {
  const double viscous_period = 0.344028;
  DropCaseConfig c;
  c.drop_case = DropCase::oscillating_rod;
  c.model = SurfaceTensionModel::csf;
  c.particles_across = 50;
  c.t_end = 1.0;
  c.record_every = 5;  // the study's n / 10
  const DropCaseResult r = run_drop_case(c);
  ASSERT_FALSE(r.blown_up) << c.label() << ": " << r.blow_up_reason;
  const auto period = sample_period(r, &DropSample::deformation);
  ASSERT_TRUE(period) << c.label() << ": no oscillation of the deformation moment";
  std::printf("%s: period %.4f (viscous reference %.4f, %+.1f %%)\n", c.label().c_str(), *period, viscous_period,
              100 * (*period / viscous_period - 1));
  EXPECT_NEAR(*period, viscous_period, 0.15 * viscous_period);
}


}  // namespace
}  // namespace sphst::morris_cases
