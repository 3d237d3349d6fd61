// The analyses of the Morris drop cases (verification/morris_cases/morris_case.hpp) against
// signals whose answer is known (the period of a damped oscillation, also when it is quantised
// in steps as the x semi-axis is; the time-averaged pressure jump), and the short gates of the
// three cases (docs/formulation.md §6.3-6.5): equilibrium rod, square droplet, oscillating rod, and
// of their 3D counterparts (§6.8): static sphere, oscillating sphere, and of the drops at a
// density ratio of 1000 (§6.7).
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

// The static sphere at 20 across (R = 5 dx), Wendland C2 hdx 1.5, CSF, t = 0.4: the mean jump over
// t >= 0.2 is within 15 % of 2 sigma / R = 8. The study (t = 1, mean over the second half) gives
// +8.3 %, +3.8 %, +1.3 % at 20, 30, 40 across (orders 2.0 and 3.6: converging to 2 sigma / R), so
// 15 % is the 20-across error with a margin of 3/4 of it for the shorter average (acoustic
// ringing of +-4 about the mean at this resolution); a force off by a factor 2 or 1/2 moves the
// jump by about +100 % or -50 %. The 2D rod's sigma/R in place of 2 sigma/R would be -50 %.
// A 3D case with CSF at 20 across, sampled as the study does (every n / 10 steps), to t_end.
DropCaseResult run_sphere_case(DropCase drop_case, double t_end) {
  DropCaseConfig c;
  c.drop_case = drop_case;
  c.model = SurfaceTensionModel::csf;
  c.particles_across = 20;
  c.t_end = t_end;
  c.record_every = 2;
  return run_drop_case(c);
}

TEST(MorrisCases, StaticSpherePressureJumpIsTwoSigmaOverR) {
  const DropCaseResult r = run_sphere_case(DropCase::static_sphere, 0.4);
  ASSERT_FALSE(r.blown_up) << r.config.label() << ": " << r.blow_up_reason;
  const double jump = mean_pressure_jump(r, 0.2), expected = laplace_pressure_jump(r);
  std::printf("%s: pressure jump %.4f (2 sigma/R %.4f), %ld steps, %ld particles\n", r.config.label().c_str(), jump, expected,
              r.steps, r.particles);
  EXPECT_EQ(expected, 8.0);
  EXPECT_NEAR(jump, expected, 0.15 * expected);
}

// The oscillating sphere at 20 across (R = 5 dx), CSF, mu = 0.005, t = 1 (the study's run): the
// period of the deformation moment against the inviscid 3D mode-2 period T0 = 0.3585 (Lamb 1932
// §275). The study's periods are +32.1 %, +18.6 %, +15.8 % over T0 at 20, 30, 40 across,
// converging from above (towards a limit a few % over T0: viscosity and the finite amplitude
// U/omega = 0.11 R lengthen it; no 3D viscous reference is implemented). The window is half to
// 1.5 times the 20-across error, +16 % to +48 %: a force off by a factor 2 or 1/2 scales the
// period by 0.71 or 1.41, to -6.6 % or +86 %, both outside it, and so would the 2D mode-2
// frequency (T = 0.4534, +26 %, is inside: the study's convergence, not this gate, tells 2D from 3D).
TEST(MorrisCases, OscillatingSpherePeriodIsTheModeTwoPeriod) {
  const DropCaseResult r = run_sphere_case(DropCase::oscillating_sphere, 1.0);
  ASSERT_FALSE(r.blown_up) << r.config.label() << ": " << r.blow_up_reason;
  const auto period = sample_period(r, &DropSample::deformation);
  ASSERT_TRUE(period) << r.config.label() << ": no oscillation of the deformation moment";
  const double T0 = inviscid_mode2_period(r);
  std::printf("%s: period %.4f (inviscid 3D mode 2 %.4f, %+.1f %%)\n", r.config.label().c_str(), *period, T0,
              100 * (*period / T0 - 1));
  EXPECT_NEAR(T0, 0.358484, 1e-6);
  EXPECT_GT(*period, 1.16 * T0);
  EXPECT_LT(*period, 1.48 * T0);
}

// A density-ratio case with CSF at 25 across (R = 6.25 dx for the static drop), sampled as the
// study samples it, to t_end.
DropCaseResult run_density_ratio_case(DropCase drop_case, double t_end, std::optional<double> ratio, bool mass) {
  DropCaseConfig c;
  c.drop_case = drop_case;
  c.model = SurfaceTensionModel::csf;
  c.particles_across = 25;
  c.t_end = t_end;
  c.density_ratio = ratio;
  c.mass_formulation = mass;
  c.record_every = study_record_every(c);
  return run_drop_case(c);
}

// The static drop at 1:1000 (scenes/density_ratio/static_drop.toml) at 25 across, t = 0.2, with
// number-density volumes: the jump is within 20 % of sigma/R = 4, the equilibrium rod gate's
// bound at the same resolution (the rod's CSF error there is +13 %: the volume formulation at
// ratio 1 is that rod, and at 1:1000 it must converge to the same Laplace jump; a wrong sign, a
// factor 2 or a half of the force is off by 50 % or more). The same drop at ratio 1 is held to
// the same bound. The control: Morris' mass summation at 1:1000 gives the light particles next to
// the drop some 300 times their density (test_flow_building_blocks), a pressure c^2 rho0 x 300 =
// 1.2e5 against a jump of 4, and must blow up: if it did not, this case would not test what the
// volume formulation is for.
TEST(MorrisCases, DensityRatio1000StaticDropPressureJumpIsSigmaOverR) {
  for (std::optional<double> ratio : {std::optional<double>(), std::optional<double>(1.0)}) {
    const DropCaseResult r = run_density_ratio_case(DropCase::density_ratio_static_drop, 0.2, ratio, false);
    ASSERT_FALSE(r.blown_up) << r.config.label() << ": " << r.blow_up_reason;
    const double jump = mean_pressure_jump(r, 0.1), expected = laplace_pressure_jump(r);
    std::printf("%s: rho_in/rho_out %g, pressure jump %.4f (sigma/R %.4f), late max|v| %.3g, %ld steps\n",
                r.config.label().c_str(), r.rho_in / r.rho_out, jump, expected, late_max_speed(r, 0.1), r.steps);
    EXPECT_NEAR(r.rho_in / r.rho_out, ratio.value_or(1000.0), 1e-9);
    EXPECT_EQ(expected, 4.0);
    EXPECT_NEAR(jump, expected, 0.2 * expected);
  }
  const DropCaseResult mass = run_density_ratio_case(DropCase::density_ratio_static_drop, 0.2, std::nullopt, true);
  std::printf("%s: %s\n", mass.config.label().c_str(), mass.blown_up ? mass.blow_up_reason.c_str() : "ran");
  EXPECT_TRUE(mass.blown_up);
}

// The oscillating drop at 1:1000 against the same drop at ratio 1, CSF, 25 across (R = 5 dx),
// t = 0.6 (the study's runs): the inviscid mode-2 period scales as sqrt(rho_in + rho_out), so
// T(1:1000) / T(1:1) = sqrt(1.001 / 2) = 0.7075 (docs/formulation.md §7). At this resolution each
// period is 45-50 % long, but the ratio is what tests the density ratio: the study's ratios are
// 0.680 and 0.688 at 25 and 50 across (it moves 1.2 % with resolution), and the viscous
// lengthening differs between the two (at most the ratio-1 drop's +6 % of viscous_rod.py: the
// light fluid's viscosity is a thousandth). Bound: 0.7075 within 10 %, above 6 % plus twice the
// resolution change. It fails when the light fluid acts with an effective density above 0.21
// (sqrt((1 + 0.21) / 2) = 0.778), as a smeared mass-summation density would make it, and when the
// period does not shorten at all (ratio 1).
// The period is the first one, from the first two crossings of D = 0 (the circle): at 1:1000 the
// light fluid's noise amplifies round-off, so two runs whose sums differ only in summation order
// (Verlet-list skin 0 and 0.1) agree in D to 1e-8 until t = 0.1 and visibly part after t = 0.3
// (D at t = 0.45: -0.7e-3 against -0.1e-3), and a period averaged over t <= 0.6 moved from 0.33
// to 0.25 between them; the first period is 0.2871 and 0.2845 (ratio 0.662 and 0.656: a spread of
// 1 %, well inside the bound), the ratio-1 drop's 0.4336 in both.
TEST(MorrisCases, DensityRatio1000OscillatingDropPeriodScalesWithTheDensities) {
  double period[2] = {0, 0};
  int i = 0;
  for (std::optional<double> ratio : {std::optional<double>(), std::optional<double>(1.0)}) {
    const DropCaseResult r = run_density_ratio_case(DropCase::density_ratio_oscillating_drop, 0.6, ratio, false);
    ASSERT_FALSE(r.blown_up) << r.config.label() << ": " << r.blow_up_reason;
    std::vector<double> t, D;
    for (const DropSample& sample : r.samples) t.push_back(sample.t), D.push_back(sample.deformation);
    const auto T = first_period_about(t, D, 0);
    ASSERT_TRUE(T) << r.config.label() << ": no oscillation of the deformation moment";
    period[i++] = *T;
    std::printf("%s: period %.4f (inviscid %.4f, %+.1f %%), %ld steps\n", r.config.label().c_str(), *T,
                inviscid_mode2_period(r), 100 * (*T / inviscid_mode2_period(r) - 1), r.steps);
  }
  const double expected = std::sqrt(1.001 / 2);
  std::printf("T(1:1000) / T(1:1) = %.4f (inviscid %.4f)\n", period[0] / period[1], expected);
  EXPECT_NEAR(period[0] / period[1], expected, 0.1 * expected);
}

}  // namespace
}  // namespace sphst::morris_cases
