#pragma once
// The time loop of the verification cases: steps a simulation to t_end with the automatic time
// step (docs/formulation.md §5), or with `fixed_dt` when given (a stability study's deliberately
// unstable step; the last step is clipped to land on t_end), landing exactly on each time in
// `stops` (a gate's end time), stops at a blow-up (run/blow_up.hpp), and calls
// on_step(t, step, diagnostics, last) after every step (last: the final call, at t_end or at the
// blow-up).
#include <algorithm>
#include <initializer_list>
#include <optional>
#include <string>

#include "run/blow_up.hpp"
#include "run/simulation.hpp"

namespace sphst::cases {

struct LoopEnd {
  double t = 0;
  long steps = 0;
  std::optional<std::string> blow_up;  // the reason, when the run blew up
  Index blow_up_particle = -1;         // the original id of the particle blow_up_reason blames
};

template <int Dim, class OnStep>
LoopEnd run_case_loop(Simulation<Dim>& sim, Real t_end, Real ke_factor, std::initializer_list<Real> stops, OnStep&& on_step,
                      std::optional<Real> fixed_dt = std::nullopt) {
  LoopEnd end;
  Diagnostics d = sim.diagnostics();
  const Real ke0 = d.kinetic_energy, c_max = sim.model().max_sound_speed();
  while (end.t < t_end * (1 - 1e-12)) {
    Real until = t_end;
    for (Real s : stops)
      if (end.t < s && s < until) until = s;
    const Real remaining = static_cast<Real>(until - end.t);
    const Real dt = std::min<Real>(fixed_dt ? *fixed_dt : smallest_limit(sim.time_step_limits(d.max_speed)).dt, remaining);
    sim.step(dt);
    end.t = dt == remaining ? until : end.t + dt;
    ++end.steps;
    d = sim.diagnostics();
    if (const auto bad = blow_up_reason(d, ke0, ke_factor, c_max)) {
      end.blow_up = bad->second;
      end.blow_up_particle = bad->first;
    }
    on_step(end.t, end.steps, d, end.blow_up || !(end.t < t_end * (1 - 1e-12)));
    if (end.blow_up) break;
  }
  return end;
}

}  // namespace sphst::cases
