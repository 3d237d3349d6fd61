#pragma once
// Time-step limits of docs/formulation.md §5. dt = "auto" takes the smallest limit in force; a
// fixed dt above one of them is an error unless the scene allows it (stability studies).
#include <cmath>
#include <limits>

#include "core/types.hpp"

namespace sphst {

// Sound (CFL) limit: C_cfl h / (c + v_max), C_cfl = 0.25 (docs/formulation.md §5).
inline Real sound_time_step_limit(Real h, Real c_max, Real v_max) { return 0.25 * h / (c_max + v_max); }

// Force limit: 0.25 sqrt(h / |a|_max) (docs/formulation.md §5); unbounded without forces.
inline Real force_time_step_limit(Real h, Real a_max) {
  return a_max > 0 ? 0.25 * std::sqrt(h / a_max) : std::numeric_limits<Real>::infinity();
}

// Viscous limit: 0.125 h^2 / nu_max (docs/formulation.md §5); unbounded when inviscid.
inline Real viscous_time_step_limit(Real h, Real nu_max) {
  return nu_max > 0 ? 0.125 * h * h / nu_max : std::numeric_limits<Real>::infinity();
}

struct TimeStepLimit {
  const char* name;  // "sound", "force", "viscous", "capillary"
  Real dt;
};

// The smallest of the limits.
template <class Limits>
TimeStepLimit smallest_limit(const Limits& limits) {
  TimeStepLimit best{"none", std::numeric_limits<Real>::infinity()};
  for (const auto& limit : limits)
    if (limit.dt < best.dt) best = limit;
  return best;
}

}  // namespace sphst
