#pragma once
// Cell-centred lattice fill of the box domain, x = min + (i + 1/2) dx per axis, with phases
// assigned by the scene's regions (later regions win over earlier ones).
#include "scene/scene_config.hpp"
#include "setup/particle_seed.hpp"

namespace sphst {

// Throws SceneError (key discretization.dx) if a domain length is not a whole number of dx.
ParticleSeed fill_lattice(const SceneConfig& scene);

// True when point x (dim components used) lies strictly inside the region.
bool region_contains(const RegionConfig& region, const std::array<Real, 3>& x, int dim);

}  // namespace sphst
