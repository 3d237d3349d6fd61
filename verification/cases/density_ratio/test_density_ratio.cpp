// The short gates of the drops at a density ratio of 1000 (docs/formulation.md §6.7), on the
// drop-case library of ../morris (morris_case.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "morris_case.hpp"
#include "surface_tension/surface_tension.hpp"

namespace sphst::morris_cases {
namespace {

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

// The static drop at 1:1000 (verification/cases/density_ratio/static_drop.toml) at 25 across, t = 0.2, with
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
