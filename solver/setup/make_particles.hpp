#pragma once
// Builds the solver's particles from a scene: lattice fill (displaced by the interface wave when
// the scene has one) or CSV file, masses m = rho0 dx^d (rho0 * volume from the file; rho0 dx^d J
// with the wave, J its Jacobian), density rho0, pressure 0, colour from the phase, and the
// initial velocities. Original ids follow the generation (or file) order. The wall particles of
// [domain] walls (a support thick) follow the fluid: Particles::walls. With [initial]
// hydrostatic, densities, masses and pressures are those at rest under gravity.
#include "particles/particles.hpp"
#include "scene/scene_config.hpp"

namespace sphst {

template <int Dim>
Particles<Dim> make_particles(const SceneConfig& scene);

}  // namespace sphst
