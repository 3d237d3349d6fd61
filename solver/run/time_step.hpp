#pragma once
// Time-step limits of FORMULATION.md §5. dt = "auto" takes the smallest limit in force.
#include "core/types.hpp"

namespace sphst {

// Sound (CFL) limit: C_cfl h / (c + v_max), C_cfl = 0.25 (FORMULATION.md §5).
inline Real sound_time_step_limit(Real h, Real c_max, Real v_max) { return 0.25 * h / (c_max + v_max); }

}  // namespace sphst
