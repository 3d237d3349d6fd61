#pragma once
// Particles as generated (lattice fill or CSV file), before they are turned into solver
// storage: positions in up to 3 components, phase, and the optional per-particle columns.
#include <array>
#include <cstdint>
#include <vector>

#include "core/types.hpp"

namespace sphst {

struct ParticleSeed {
  std::vector<std::array<Real, 3>> position;  // unused components 0
  std::vector<std::int32_t> phase;
  std::vector<std::array<Real, 3>> velocity;  // empty unless the source gave velocities
  std::vector<Real> volume;                   // empty unless the source gave volumes
  std::size_t size() const { return position.size(); }
};

}  // namespace sphst
