// The run engine (run/time_loop.hpp) on a tiny scene: a 10 x 10 periodic lattice of one fluid
// with random velocities of speed 1 (Mach 0.1), so the automatic step changes from step to step.
// Its contract holds exactly, not to a tolerance: each step is the automatic (or fixed) step
// unless clipped, a clipped step lands exactly on its stop time or t_end, an on_step asking to
// stop ends the loop at that step and a loop resumed from there repeats the uninterrupted run
// bitwise, and a blow-up is reported with its step and particle.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "flow_test_support.hpp"
#include "run/time_loop.hpp"
#include "setup/make_particles.hpp"

namespace sphst {
namespace {

SceneConfig tiny_box() {
  SceneConfig scene = test::box_scene(2, 0.2, 0.02, KernelType::quintic, 1.3, true);  // 10 x 10, c = 10
  scene.phases = {{"fluid", 1.0, 10.0, 0.0}};
  scene.initial_velocity = {InitialVelocityConfig::Type::random, 1.0, 7};
  return scene;
}

struct Record {
  Index step;
  Real t, dt, kinetic_energy;
  bool at_end;
  bool operator==(const Record&) const = default;
};

// The reports of a loop over a fresh simulation of tiny_box().
std::vector<Record> records_of(const TimeLoop& loop) {
  const SceneConfig scene = tiny_box();
  Simulation<2> sim(scene, make_particles<2>(scene));
  std::vector<Record> records;
  run_time_loop(sim, loop, [&](const StepReport& s) {
    records.push_back({s.step, s.t, s.dt, s.diagnostics.kinetic_energy, s.at_end});
  });
  return records;
}

TEST(TimeLoop, AutomaticStepLandsExactlyOnTheStopTimeAndOnTEnd) {
  const SceneConfig scene = tiny_box();
  Simulation<2> sim(scene, make_particles<2>(scene));
  const Real t_end = 0.01, stop = 0.00437;  // about 17 steps of the sound limit 0.25 h / (c + v) = 5.9e-4
  const Real stops[] = {stop};
  // The step the engine takes next: the automatic one at the state on_step sees.
  Real automatic = time_step(sim, std::nullopt, sim.diagnostics().max_speed), t_previous = 0;
  int landed_on_stop = 0, reports = 0;
  const LoopEnd end = run_time_loop(sim, {.t_end = t_end, .blowup_ke_factor = 1e3, .stops = stops}, [&](const StepReport& s) {
    ++reports;
    const Real until = t_previous < stop ? stop : t_end;
    const bool clipped = until - t_previous <= automatic;
    EXPECT_EQ(s.dt, clipped ? until - t_previous : automatic) << "step " << s.step;
    EXPECT_EQ(s.t, clipped ? until : t_previous + s.dt) << "step " << s.step;
    EXPECT_EQ(s.at_end, s.t == t_end) << "step " << s.step;
    landed_on_stop += s.t == stop;
    automatic = time_step(sim, std::nullopt, s.diagnostics.max_speed);
    t_previous = s.t;
  });
  EXPECT_EQ(landed_on_stop, 1);
  EXPECT_EQ(end.t, t_end);
  EXPECT_EQ(end.step, reports);
  EXPECT_GT(reports, 10);
  EXPECT_FALSE(end.blow_up);
  EXPECT_FALSE(end.stopped);
}

TEST(TimeLoop, FixedStepIsKeptAndClippedOnlyToLandOnTheStopsAndTEnd) {
  // A first stop inside the first step, then one less than a step after it: t + (s2 - t) is one
  // ulp below s2 (the subtraction rounds; s2 - t is exact only for t >= s2 / 2, Sterbenz), so
  // only the landing rule t = s2 puts the run on s2.
  const Real dt = 3e-4, t_end = 0.01, s1 = 5.06e-5, s2 = 2.35e-4;
  ASSERT_NE(s1 + (s2 - s1), s2);
  const Real stops[] = {s2, s1};  // in any order
  const std::vector<Record> records = records_of({.t_end = t_end, .blowup_ke_factor = 1e3, .fixed_dt = dt, .stops = stops});
  Real t = 0;
  int clipped = 0;
  for (const Record& r : records) {
    const Real until = t < s1 ? s1 : t < s2 ? s2 : t_end;
    if (until - t <= dt) {
      ++clipped;
      EXPECT_EQ(r.dt, until - t) << "step " << r.step;
      t = until;
    } else {
      EXPECT_EQ(r.dt, dt) << "step " << r.step;
      t += dt;
    }
    EXPECT_EQ(r.t, t) << "step " << r.step;
    EXPECT_EQ(r.at_end, t == t_end) << "step " << r.step;
  }
  EXPECT_EQ(clipped, 3);
  ASSERT_GE(records.size(), 2u);
  EXPECT_EQ(records[1].t, s2);
  EXPECT_EQ(records.back().t, t_end);
  EXPECT_EQ(records.size(), 35u);  // s1, s2, 32 whole steps (to 0.009835) and the last of 1.65e-4
}

TEST(TimeLoop, StopRequestEndsTheLoopAtThatStepAndTheLoopResumesBitwise) {
  const TimeLoop whole{.t_end = 0.01, .blowup_ke_factor = 1e3};
  const std::vector<Record> uninterrupted = records_of(whole);
  ASSERT_GT(uninterrupted.size(), 6u);

  const SceneConfig scene = tiny_box();
  Simulation<2> sim(scene, make_particles<2>(scene));
  const Real ke0 = sim.diagnostics().kinetic_energy;
  std::vector<Record> records;
  const auto record = [&](const StepReport& s) {
    records.push_back({s.step, s.t, s.dt, s.diagnostics.kinetic_energy, s.at_end});
    return s.step == 4 ? LoopControl::stop : LoopControl::go_on;
  };
  const LoopEnd first = run_time_loop(sim, whole, record);
  EXPECT_TRUE(first.stopped);
  EXPECT_EQ(first.step, 4);
  ASSERT_EQ(records.size(), 4u);
  EXPECT_EQ(first.t, records.back().t);

  TimeLoop rest = whole;
  rest.start_step = first.step;
  rest.start_t = first.t;
  rest.initial_kinetic_energy = ke0;
  const LoopEnd second = run_time_loop(sim, rest, record);
  EXPECT_FALSE(second.stopped);
  EXPECT_EQ(records, uninterrupted);
  EXPECT_EQ(second.step, uninterrupted.back().step);
  EXPECT_EQ(second.t, whole.t_end);
}

TEST(TimeLoop, BlowUpIsReportedWithItsStepAndParticle) {
  const SceneConfig scene = tiny_box();
  Simulation<2> sim(scene, make_particles<2>(scene));
  const Index culprit = 37;  // an original id
  int reports = 0;
  std::optional<BlowUp> seen;
  const LoopEnd end = run_time_loop(sim, {.t_end = 1, .blowup_ke_factor = 1e3}, [&](const StepReport& s) {
    ++reports;
    if (s.blow_up) seen = s.blow_up;
    EXPECT_EQ(s.last(), s.blow_up.has_value());
    if (s.step != 2) return;
    // Three times the sound speed: 9 x the mean squared speed on one of 100 particles keeps the
    // kinetic energy below 1e3 x its start, so the speed check is the one that fires.
    auto& p = sim.particles();
    const auto slot = static_cast<std::size_t>(std::find(p.id.begin(), p.id.end(), culprit) - p.id.begin());
    p.velocity[slot] = Vec<2>(30, 0);
  });
  ASSERT_TRUE(end.blow_up);
  EXPECT_EQ(reports, 3);
  EXPECT_EQ(end.step, 3);
  EXPECT_EQ(end.blow_up->step, 3);
  EXPECT_EQ(end.blow_up->time, end.t);
  EXPECT_EQ(end.blow_up->particle, culprit);
  EXPECT_EQ(end.blow_up->reason.rfind("speed ", 0), 0u) << end.blow_up->reason;
  ASSERT_TRUE(seen);
  EXPECT_EQ(seen->step, 3);
  EXPECT_FALSE(end.stopped);
}

}  // namespace
}  // namespace sphst
