#pragma once
// Cell-centred lattice fill of the box domain, x = min + (i + 1/2) dx per axis, with phases
// assigned by the scene's regions (later regions win over earlier ones).
#include "scene/scene_config.hpp"
#include "setup/particle_seed.hpp"

namespace sphst {

// Throws SceneError (key discretization.dx) if a domain length is not a whole number of dx.
ParticleSeed fill_lattice(const SceneConfig& scene);

// The wall particles of the scene's walled axes ([domain] walls): the same lattice continued
// `layers` rows beyond min and max on each walled axis (and across the corners where two walled
// axes meet), every point outside the domain on some walled axis; phases by the same regions.
// Empty without walls.
ParticleSeed fill_walls(const SceneConfig& scene, int layers);

// The phase the lattice fill gives point x: the last region containing it, else fill_phase.
int phase_at(const SceneConfig& scene, const std::array<Real, 3>& x);

// True when point x (dim components used) lies strictly inside the region.
bool region_contains(const RegionConfig& region, const std::array<Real, 3>& x, int dim);

}  // namespace sphst
