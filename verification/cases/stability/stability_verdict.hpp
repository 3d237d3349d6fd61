#pragma once
// The verdict on one run of the stability map, computed from the run's own samples:
//   blown_up: the solver's blow-up detector (run/blow_up.hpp) stopped it;
//   degraded: it reached t_end but its kinetic energy grew, particles crossed the interface, the
//             interface's colour transition widened, or its pressure jump is inaccurate (thresholds
//             below, each from dx, the run or the base case's own error);
//   stable:   otherwise.
// And its accuracy next to it: the pressure-jump error and the late capillary number.
#include <string>

#include "morris_case.hpp"

namespace sphst::stability {

// KE growth: the largest kinetic energy over the second half of the run above this multiple of
// the largest over the first half. The start-up transient (the Laplace jump building up from a
// uniform pressure) is in the first half and decays viscously (R^2 / nu = 1.25 at the base
// case), after which the parasitic flow is statistically steady: the maxima of a steady signal
// over two equal windows differ by far less than a decade, so a decade of KE (sqrt 10 = 3.2 in
// speed) over the first half's maximum, transient included, is energy the scheme has created.
inline constexpr double ke_growth_factor = 10;

// Interface widening: the colour transition's rms width (DropSample::transition_width) at the end
// more than this many dx above its initial value: its +-1 rms band has then grown by more than one
// particle layer (dx), more than the re-packing of the layers either side of the interface (each
// particle moving by at most dx / 2) can do: the phases interpenetrate.
inline constexpr double widening_dx = 0.5;

// Inaccurate: the time-mean pressure jump more than this fraction off sigma / R. At the map's 25
// across the base case's own error is +6 % to +11 % for the three models (the discretisation error
// at R = 6.25 dx), so an error beyond 25 %, over twice the largest, is a run gone wrong, not a
// coarse one: a stable-looking run that is not right. (No jump, R < support: not judged.)
inline constexpr double jump_error_limit = 0.25;

enum class Status { stable, degraded, blown_up };
const char* status_name(Status status);

struct Verdict {
  Status status = Status::stable;
  // degraded's reasons (all false when blown up)
  bool ke_growth = false, crossed = false, widened = false, inaccurate = false;
  double ke_early_max = 0, ke_late_max = 0;  // over t <= t_final / 2 and t > t_final / 2
  int crossed_final = 0;                     // particles across the interface at the end
  double width_initial = 0, width_final = 0;  // transition_width at t = 0 and at the end
  // accuracy over the second half of the run (as morris_study): the mean pressure jump, its
  // relative error against sigma / R, and mu max|v| / sigma
  double pressure_jump = 0, pressure_jump_error = 0, capillary_number = 0;
  std::string reasons() const;  // "ke_growth;crossed;widened;inaccurate": those that hold
};

Verdict judge(const morris_cases::DropCaseResult& run);

}  // namespace sphst::stability
