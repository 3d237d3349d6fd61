#include "stability_verdict.hpp"

#include <algorithm>
#include <cmath>

namespace sphst::stability {

const char* status_name(Status status) {
  switch (status) {
    case Status::stable: return "stable";
    case Status::degraded: return "degraded";
    case Status::blown_up: return "blown_up";
  }
  return "";
}

std::string Verdict::reasons() const {
  std::string text;
  for (auto [holds, name] : {std::pair{ke_growth, "ke_growth"}, {crossed, "crossed"}, {widened, "widened"}, {inaccurate, "inaccurate"}})
    if (holds) text += std::string(text.empty() ? "" : ";") + name;
  return text;
}

Verdict judge(const morris_cases::DropCaseResult& run) {
  const auto& first = run.samples.front();
  const auto& last = run.samples.back();
  const double t_half = 0.5 * last.t;  // the second half of the run: past the start-up transient
  Verdict v;
  for (const auto& s : run.samples) {
    if (s.t <= t_half) v.ke_early_max = std::max(v.ke_early_max, s.kinetic_energy);
    else v.ke_late_max = std::max(v.ke_late_max, s.kinetic_energy);
  }
  v.crossed_final = last.crossed;
  v.width_initial = first.transition_width;
  v.width_final = last.transition_width;
  const double expected = run.sigma / run.radius;
  v.pressure_jump = morris_cases::mean_pressure_jump(run, t_half);
  v.pressure_jump_error = (v.pressure_jump - expected) / expected;
  v.capillary_number = morris_cases::capillary_number(run, t_half);
  if (run.blown_up) {
    v.status = Status::blown_up;
    return v;
  }
  v.ke_growth = v.ke_late_max > ke_growth_factor * v.ke_early_max;
  v.crossed = v.crossed_final > first.crossed;
  v.widened = v.width_final - v.width_initial > widening_dx * run.dx;
  v.inaccurate = std::abs(v.pressure_jump_error) > jump_error_limit;  // false for NaN (no jump to judge)
  if (v.ke_growth || v.crossed || v.widened || v.inaccurate) v.status = Status::degraded;
  return v;
}

}  // namespace sphst::stability
