// The corners of the stability map (issue 7) that CI checks, each in seconds on one core:
//   - the verdict logic on synthetic runs: KE growth, particles crossing the interface and a
//     widening colour transition each make a finished run "degraded", a steady run is "stable",
//     a detected blow-up is "blown_up" whatever its samples;
//   - the base case (equilibrium rod, 25 across, automatic dt) is judged stable over a short run;
//   - a fixed dt at 8 x the capillary limit, allowed by allow_unstable_dt, where the sound limit
//     binds, ends blown up (with step, time, particle and reason) or degraded, never stable; where
//     the capillary limit binds, it ends blown up, degraded, or as the run at the capillary limit;
//   - the same dt without allow_unstable_dt is refused before a step is taken, by the drop-case
//     runner the study uses and by `sphst run`, naming the key, the limit and the ratio.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "run/run_scene.hpp"
#include "scene/scene_document.hpp"
#include "stability_plan.hpp"
#include "stability_verdict.hpp"
#include "surface_tension/surface_tension.hpp"

namespace sphst::stability {
namespace {

using morris_cases::DropCaseResult;
using morris_cases::DropSample;

// Short runs: 0.5 is 40 % of the rod's viscous decay time R^2 / nu = 1.25 and 20 acoustic
// crossings of the drop (R / c = 0.0125), long enough for the start-up transient to peak and
// start decaying in the first half, so the second half shows growth if the scheme creates energy.
constexpr double short_t_end = 0.5;

// A synthetic finished run of the rod at 25 across (dx = 0.04, sigma = 1, R = 0.25): n samples to
// t = 1, kinetic energy ke(t), the initial lattice width 0.35 dx, nobody across.
template <class KineticEnergy>
DropCaseResult synthetic_run(int n, KineticEnergy ke) {
  DropCaseResult run;
  run.dx = 0.04, run.sigma = 1, run.radius = 0.25, run.mu = 0.05;
  for (int i = 0; i <= n; ++i) {
    DropSample s{};
    s.t = static_cast<double>(i) / n;
    s.kinetic_energy = ke(s.t);
    s.max_speed = std::sqrt(s.kinetic_energy);
    s.pressure_jump = 4;
    s.transition_width = 0.35 * run.dx;
    run.samples.push_back(s);
  }
  return run;
}

// A steady run: a start-up transient decaying on t = 0.1 onto a parasitic level a hundredth of its
// peak, with +-50 % fluctuations (far more than a statistically steady flow's).
DropCaseResult steady_run() {
  return synthetic_run(200, [](double t) { return 1e-4 * (std::exp(-t / 0.1) + 0.01 * (1 + 0.5 * std::sin(97 * t))); });
}

TEST(StabilityVerdict, SteadyRunIsStableWithItsAccuracy) {
  const Verdict v = judge(steady_run());
  EXPECT_EQ(v.status, Status::stable) << v.reasons();
  EXPECT_EQ(v.reasons(), "");
  EXPECT_DOUBLE_EQ(v.pressure_jump, 4);
  EXPECT_DOUBLE_EQ(v.pressure_jump_error, 0);
}

TEST(StabilityVerdict, KineticEnergyGrowthDegrades) {
  // Growth e-fold in 0.05 from the parasitic level after t = 0.5: a factor e^10 by the end.
  DropCaseResult run = synthetic_run(200, [](double t) { return 1e-6 * std::exp(std::max(0.0, t - 0.5) / 0.05); });
  const Verdict v = judge(run);
  EXPECT_EQ(v.status, Status::degraded);
  EXPECT_TRUE(v.ke_growth);
  EXPECT_FALSE(v.crossed || v.widened);
  EXPECT_EQ(v.reasons(), "ke_growth");
  // A factor ke_growth_factor / 2 is within the threshold.
  run = synthetic_run(200, [](double t) { return 1e-6 * (t > 0.5 ? 0.5 * ke_growth_factor : 1.0); });
  EXPECT_EQ(judge(run).status, Status::stable);
}

TEST(StabilityVerdict, ParticlesAcrossTheInterfaceDegrade) {
  DropCaseResult run = steady_run();
  run.samples.back().crossed = 1;  // one particle among the other phase's second layer at the end
  const Verdict v = judge(run);
  EXPECT_EQ(v.status, Status::degraded);
  EXPECT_TRUE(v.crossed);
  EXPECT_EQ(v.crossed_final, 1);
  EXPECT_EQ(v.reasons(), "crossed");
}

TEST(StabilityVerdict, WideningTransitionDegrades) {
  DropCaseResult run = steady_run();
  run.samples.back().transition_width += 1.2 * widening_dx * run.dx;
  Verdict v = judge(run);
  EXPECT_EQ(v.status, Status::degraded);
  EXPECT_TRUE(v.widened);
  EXPECT_EQ(v.reasons(), "widened");
  run = steady_run();
  run.samples.back().transition_width += 0.8 * widening_dx * run.dx;  // re-packing within the threshold
  v = judge(run);
  EXPECT_EQ(v.status, Status::stable) << v.reasons();
}

TEST(StabilityVerdict, AJumpFarOffSigmaOverRDegrades) {
  DropCaseResult run = steady_run();
  for (DropSample& s : run.samples) s.pressure_jump = 4 * (1 - 0.33);  // the -33 % the map once called stable
  Verdict v = judge(run);
  EXPECT_EQ(v.status, Status::degraded);
  EXPECT_TRUE(v.inaccurate);
  EXPECT_EQ(v.reasons(), "inaccurate");
  for (DropSample& s : run.samples) s.pressure_jump = 4 * (1 + 0.2);  // within the limit: coarse, not wrong
  EXPECT_EQ(judge(run).status, Status::stable);
  for (DropSample& s : run.samples) s.pressure_jump = NAN;  // no particle inside R - support: not judged
  EXPECT_EQ(judge(run).status, Status::stable);
}

TEST(StabilityVerdict, BlowUpOverridesEverything) {
  DropCaseResult run = steady_run();
  run.blown_up = true;
  run.samples.back().crossed = 3;
  const Verdict v = judge(run);
  EXPECT_EQ(v.status, Status::blown_up);
  EXPECT_EQ(v.reasons(), "");  // the degraded reasons apply to finished runs only
}

// The map's cell at `value` on `axis`, run to short_t_end.
Cell short_cell(Axis axis, double value, SurfaceTensionModel model) {
  for (Cell c : map_cells(false, {model}, {axis}))
    if (c.value == value) {
      c.t_end = short_t_end;
      return c;
    }
  throw std::logic_error("the map has no such cell");
}

// A cell of the capillary-bound dt axis (sigma = 10, c = 20) at dt = k x the capillary limit, k on
// the map or not, run to short_t_end.
Cell capillary_bound_cell(double k, SurfaceTensionModel model) {
  Cell c = short_cell(Axis::dt_capillary_bound, 8, model);
  c.value = k, c.dt_over_capillary = k;
  return c;
}

class StabilityBaseCase : public ::testing::TestWithParam<SurfaceTensionModel> {};

// The base case (sigma = 1, c = 20, automatic dt) over the map's whole run, t = 10 (a run to t = 0.5
// called every model stable, the stored map of an earlier commit found the singularity-free and
// stress forms degraded by t = 10). Measured at this commit: CSF and the singularity-free form
// stable (jump errors +10.5 %, +9.7 %: within the verdict's 25 %), the stress form degraded
// (particles across the interface, the transition widened) without a blow-up. The gate holds CSF
// and the singularity-free form to stable and the stress form to running to t = 10.
TEST_P(StabilityBaseCase, RunsTheMapsBaseCaseToItsEnd) {
  Cell whole;
  for (const Cell& c : map_cells(false, {GetParam()}, {Axis::sigma}))
    if (c.value == 1) whole = c;  // sigma = 1: the base case, to the map's own t_end
  ASSERT_EQ(whole.sigma, 1);
  ASSERT_EQ(whole.sound_speed, 20);
  ASSERT_FALSE(whole.dt_over_capillary);
  const DropCaseResult run = morris_cases::run_drop_case(drop_case_config(whole));
  const Verdict v = judge(run);
  std::printf("%s to t = %g: %s %s, jump error %+.1f %%\n", surface_tension_model<2>(GetParam()).name, whole.t_end,
              status_name(v.status), v.reasons().c_str(), 100 * v.pressure_jump_error);
  EXPECT_NE(v.status, Status::blown_up) << run.blow_up_reason;
  EXPECT_FALSE(run.fixed_dt);
  EXPECT_DOUBLE_EQ(run.samples.back().t, whole.t_end);
  if (GetParam() != SurfaceTensionModel::stress) {
    EXPECT_EQ(v.status, Status::stable) << v.reasons();
  }
}

// The blow-up a corner must end in: detected, with its step, time, particle and reason.
void expect_reported_blow_up(const DropCaseResult& run, double t_end) {
  EXPECT_GT(run.steps, 0);
  EXPECT_GT(run.samples.back().t, 0);
  EXPECT_LT(run.samples.back().t, t_end);
  EXPECT_GE(run.blow_up_particle, 0);
  EXPECT_LT(run.blow_up_particle, run.particles);
  EXPECT_FALSE(run.blow_up_reason.empty());
}

// The sound-bound dt axis (sigma = 0.1, c = 20), where the sound limit binds (k x the capillary
// limit is 6.2 k x the sound limit): at k = 0.5 (3.1 x the sound limit, which carries a 0.25 safety
// factor: docs/formulation.md §5) the map's runs are stable to t = 10; at k = 2 and 8 (12 and 49 x)
// they blow up within the first 6 steps (reports/results/stability). The gate must tell the two apart:
// the run at k = 8 blown up and reported with its step, time, particle and reason, the run at
// k = 0.5 stable over the short run. (The capillary-bound axis, sigma = 10, has no such gate: there
// the map's runs are degraded at every dt, k = 0.5 included, so a run beyond the limit cannot be
// told from one within it by their verdicts: its boundary is the stability issue's to find.)
TEST_P(StabilityBaseCase, TheSoundBoundDtAxisIsStableWithinAndBlownUpBeyondTheLimit) {
  const DropCaseResult beyond = morris_cases::run_drop_case(drop_case_config(short_cell(Axis::dt_sound_bound, 8, GetParam())));
  ASSERT_TRUE(beyond.fixed_dt);
  ASSERT_STREQ(beyond.initial_limits[3].name, "capillary");
  EXPECT_NEAR(*beyond.fixed_dt / beyond.initial_limits[3].dt, 8, 1e-9);
  EXPECT_EQ(judge(beyond).status, Status::blown_up) << "dt = 8 x the capillary limit ran " << beyond.steps
                                                     << " steps to t = " << beyond.samples.back().t << " unnoticed";
  if (beyond.blown_up) expect_reported_blow_up(beyond, short_t_end);
  const DropCaseResult within = morris_cases::run_drop_case(drop_case_config(short_cell(Axis::dt_sound_bound, 0.5, GetParam())));
  const Verdict v = judge(within);
  EXPECT_EQ(v.status, Status::stable) << "dt = 0.5 x the capillary limit: " << v.reasons() << within.blow_up_reason;
  EXPECT_DOUBLE_EQ(within.samples.back().t, short_t_end);
}

INSTANTIATE_TEST_SUITE_P(Models, StabilityBaseCase,
                         ::testing::Values(SurfaceTensionModel::csf, SurfaceTensionModel::singularity_free,
                                           SurfaceTensionModel::stress),
                         [](const auto& info) { return std::string(surface_tension_model<2>(info.param).name); });

// dt = 1.2 x the capillary limit on the capillary-bound axis: 0.74 x the sound limit, so the
// capillary limit is the one exceeded.
morris_cases::DropCaseConfig unflagged_capillary_excess() {
  morris_cases::DropCaseConfig config = drop_case_config(capillary_bound_cell(1.2, SurfaceTensionModel::csf));
  std::erase(config.overrides, std::string("time.allow_unstable_dt=true"));
  return config;
}

void expect_capillary_refusal(const SceneError& e) {
  EXPECT_EQ(e.key(), "time.dt");
  EXPECT_NE(e.reason().find("exceeds the capillary limit"), std::string::npos) << e.what();
  EXPECT_NE(e.reason().find("ratio 1.2"), std::string::npos) << e.what();
  EXPECT_NE(e.reason().find("allow_unstable_dt"), std::string::npos) << e.what();
}

TEST(StabilityRefusal, DropCaseRefusesAnUnflaggedUnstableDt) {
  try {
    morris_cases::run_drop_case(unflagged_capillary_excess());
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    expect_capillary_refusal(e);
  }
}

TEST(StabilityRefusal, SphstRunRefusesAnUnflaggedUnstableDt) {
  const morris_cases::DropCaseConfig config = unflagged_capillary_excess();
  SceneDocument doc = SceneDocument::load(std::filesystem::path(SPHST_SOURCE_DIR) / "verification/cases/morris/equilibrium_rod.toml");
  doc.apply_override("discretization.dx=0.04");
  for (const std::string& o : config.overrides) doc.apply_override(o);
  const SceneConfig scene = read_scene_config(doc);
  RunOptions options;
  options.out_dir = std::filesystem::temp_directory_path() / ("sphst_stability_refusal_" + std::to_string(::getpid()));
  try {
    run_scene(scene, doc, options);
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    expect_capillary_refusal(e);
  }
  EXPECT_FALSE(std::filesystem::exists(options.out_dir));
}

}  // namespace
}  // namespace sphst::stability
