// The short gates of the 3D drops (docs/formulation.md §6.8): static sphere, oscillating sphere,
// on the drop-case library of ../morris (morris_case.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "morris_case.hpp"
#include "surface_tension/surface_tension.hpp"

namespace sphst::morris_cases {
namespace {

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

}  // namespace
}  // namespace sphst::morris_cases
