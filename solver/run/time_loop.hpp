#pragma once
// The run engine: the one time loop of `sphst run` (run/run_scene.cpp) and of every verification
// case. It steps a Simulation from a start (t = 0, or a restart's cursor) to t_end, each step
// with the automatic time step (the smallest stability limit at the current state,
// docs/formulation.md §5) or with a fixed dt (a scene's time.dt, a study's step), clipped only to
// land on t_end or on the first of the given stop times (a gate's time) ahead. The time rule: a
// clipped step lands exactly on its time (t = until), any other step accumulates t += dt, and the
// loop ends once t is within a relative 1e-12 of t_end (the round-off of the accumulation: t is
// then t_end exactly if the last step was clipped, the accumulated sum otherwise). t + (until - t)
// is the same number whenever t >= until / 2 (the subtraction is then exact, Sterbenz), as at
// the end of any run of more than a few steps: only a stop reached from before half its time
// (test_time_loop.cpp) tells the rules apart, and there only the landing rule lands. After each
// step the engine computes the diagnostics, looks for a blow-up (run/blow_up.hpp) and calls
// on_step(const StepReport&): the caller's output, checkpoints, diagnostics rows, progress and
// signal handling. The loop ends at t_end, at a blow-up (after on_step has seen it), or after a
// step whose on_step returned LoopControl::stop (an on_step returning void never stops it). It
// allocates nothing but a blow-up's reason.
#include <algorithm>
#include <concepts>
#include <functional>
#include <optional>
#include <span>
#include <type_traits>

#include "run/blow_up.hpp"
#include "run/diagnostics.hpp"
#include "run/simulation.hpp"

namespace sphst {

struct TimeLoop {
  Real t_end = 0;
  Real blowup_ke_factor = 0;       // a blow-up: kinetic energy above this multiple of initial_kinetic_energy
  std::optional<Real> fixed_dt{};  // the step; the automatic one when empty
  std::span<const Real> stops{};   // times landed on exactly (those between the start and t_end)
  Index start_step = 0;            // a restart's cursor: the steps and time already run
  Real start_t = 0;
  std::optional<Real> initial_kinetic_energy{};  // the blow-up reference: a restart's (the run's at t = 0), else the start's
};

// What on_step sees after each step.
struct StepReport {
  Index step;  // steps run, the restart's included
  Real t;      // time reached
  Real dt;     // of this step
  const Diagnostics& diagnostics;       // at t
  const std::optional<BlowUp>& blow_up;  // found at this step: the loop ends after on_step
  bool at_end;                           // t reached t_end: the loop ends after on_step
  bool last() const { return at_end || blow_up.has_value(); }
};

enum class LoopControl { go_on, stop };

struct LoopEnd {
  Index step = 0;
  Real t = 0;
  std::optional<BlowUp> blow_up{};
  bool stopped = false;  // on_step asked to stop
};

// The time step the engine takes from a state whose diagnostics found max_speed (before clipping).
template <int Dim>
Real time_step(const Simulation<Dim>& sim, std::optional<Real> fixed_dt, Real max_speed) {
  return fixed_dt ? *fixed_dt : smallest_limit(sim.time_step_limits(max_speed)).dt;  // docs/formulation.md §5
}

template <int Dim, class OnStep>
  requires std::invocable<OnStep&, const StepReport&>
LoopEnd run_time_loop(Simulation<Dim>& sim, const TimeLoop& loop, OnStep&& on_step) {
  Diagnostics d = sim.diagnostics();
  const Real ke0 = loop.initial_kinetic_energy.value_or(d.kinetic_energy), c_max = sim.model().max_sound_speed();
  const Real t_stop = loop.t_end * (1 - 1e-12);  // t accumulates round-off
  LoopEnd end{.step = loop.start_step, .t = loop.start_t};
  while (end.t < t_stop) {
    Real until = loop.t_end;
    for (const Real s : loop.stops)
      if (end.t < s && s < until) until = s;
    const Real remaining = until - end.t;
    const Real dt = std::min(time_step(sim, loop.fixed_dt, d.max_speed), remaining);
    sim.step(dt);
    end.t = dt == remaining ? until : end.t + dt;
    ++end.step;
    sim.timers().time("diagnostics", [&] { d = sim.diagnostics(); });
    end.blow_up = detect_blow_up(d, end.step, end.t, ke0, loop.blowup_ke_factor, c_max);
    const StepReport report{end.step, end.t, dt, d, end.blow_up, !(end.t < t_stop)};
    if constexpr (std::is_void_v<std::invoke_result_t<OnStep&, const StepReport&>>) {
      std::invoke(on_step, report);
    } else if (std::invoke(on_step, report) == LoopControl::stop) {
      end.stopped = true;
      break;
    }
    if (end.blow_up) break;
  }
  return end;
}

}  // namespace sphst
