#pragma once
// Why a run must stop, or nothing: a non-finite value, a kinetic-energy runaway (above
// `ke_factor` times its initial value), or a speed beyond the sound speed (where the weakly
// compressible model no longer holds). A blow-up names the step and time it was found at, the
// original id of the particle to blame, and the reason.
#include <optional>
#include <sstream>
#include <string>

#include "run/diagnostics.hpp"

namespace sphst {

struct BlowUp {
  Index step = 0;
  Real time = 0;
  Index particle = -1;  // original id
  std::string reason;
};

inline std::optional<BlowUp> detect_blow_up(const Diagnostics& d, Index step, Real time, Real initial_ke, Real ke_factor,
                                            Real c_max) {
  if (d.first_non_finite) return BlowUp{step, time, *d.first_non_finite, "non-finite position, velocity, density or pressure"};
  if (initial_ke > 0 && d.kinetic_energy > ke_factor * initial_ke) {
    std::ostringstream reason;
    reason << "kinetic energy " << d.kinetic_energy << " exceeds " << ke_factor << " x its initial value " << initial_ke;
    return BlowUp{step, time, d.fastest_particle, reason.str()};
  }
  if (d.max_speed > c_max) {
    std::ostringstream reason;
    reason << "speed " << d.max_speed << " exceeds the sound speed " << c_max;
    return BlowUp{step, time, d.fastest_particle, reason.str()};
  }
  return std::nullopt;
}

}  // namespace sphst
