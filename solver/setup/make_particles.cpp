#include "setup/make_particles.hpp"

#include <array>
#include <cmath>
#include <vector>

#include "setup/initial_velocity.hpp"
#include "setup/interface_wave_displacement.hpp"
#include "setup/lattice_fill.hpp"
#include "setup/particle_csv.hpp"

namespace sphst {
namespace {

// Moves the lattice points by the interface wave's displacement (phases stay the lattice's) and
// returns each point's volume dx^d J, J the mapping's Jacobian, so that m = rho0 V keeps the
// summation density at rho0. s: the signed distance from the level, by minimum image on a
// periodic normal axis.
std::vector<Real> displace_by_interface_wave(const SceneConfig& scene, ParticleSeed& seed) {
  const InterfaceWaveConfig& w = *scene.interface_wave;
  const Real length = scene.domain_max[w.normal_axis] - scene.domain_min[w.normal_axis];
  std::vector<Real> volume(seed.size());
  for (std::size_t i = 0; i < seed.size(); ++i) {
    std::array<Real, 3>& x = seed.position[i];
    Real s = x[w.normal_axis] - w.level;
    if (scene.periodic[w.normal_axis]) s -= length * std::round(s / length);
    const WaveDisplacement xi = interface_wave_displacement(w.amplitude, w.wavelength, w.extent, x[w.along_axis], s);
    x[w.along_axis] += xi.along;
    x[w.normal_axis] += xi.normal;
    volume[i] = std::pow(scene.dx, scene.dim) * xi.jacobian;
  }
  return volume;
}

}  // namespace

template <int Dim>
Particles<Dim> make_particles(const SceneConfig& scene) {
  const int num_phases = static_cast<int>(scene.phases.size());
  ParticleSeed seed = scene.particle_file ? read_particle_csv(*scene.particle_file, Dim, num_phases) : fill_lattice(scene);
  if (scene.interface_wave) seed.volume = displace_by_interface_wave(scene, seed);  // lattice fill only (scene reader)
  const auto n = static_cast<Index>(seed.size());
  if (scene.initial_velocity.type == InitialVelocityConfig::Type::file && seed.velocity.empty())
    throw SceneError(scene.file, "initial.velocity.type",
                     "\"file\" needs velocity columns in the particle file " + scene.particle_file->string());
  if (scene.initial_velocity.type != InitialVelocityConfig::Type::file && !seed.velocity.empty())
    throw SceneError(scene.file, "initial.velocity.type",
                     "the particle file has velocity columns; set type = \"file\" to use them (they are never ignored)");

  Particles<Dim> p;
  p.resize(n);
  const Real lattice_volume = std::pow(scene.dx, Dim);
  for (Index i = 0; i < n; ++i) {
    const auto s = static_cast<std::size_t>(i);
    const PhaseConfig& phase = scene.phases[static_cast<std::size_t>(seed.phase[s])];
    p.id[s] = i;
    for (int k = 0; k < Dim; ++k) p.position[s][k] = seed.position[s][k];
    p.phase[s] = seed.phase[s];
    p.mass[s] = phase.rho0 * (seed.volume.empty() ? lattice_volume : seed.volume[s]);
    p.density[s] = phase.rho0;
    p.pressure[s] = 0;
    p.color[s] = seed.phase[s] == 0 ? 0.0 : 1.0;
    p.velocity[s].setZero();
    if (scene.initial_velocity.type == InitialVelocityConfig::Type::file)
      for (int k = 0; k < Dim; ++k) p.velocity[s][k] = seed.velocity[s][k];
  }
  const InitialVelocityConfig& v0 = scene.initial_velocity;
  if (v0.type == InitialVelocityConfig::Type::random) assign_random_velocities<Dim>(p.velocity, p.mass, v0.speed, v0.seed);
  if constexpr (Dim == 2)
    if (v0.type == InitialVelocityConfig::Type::oscillating_rod)
      for (std::size_t s = 0; s < p.velocity.size(); ++s)
        p.velocity[s] = oscillating_rod_velocity(p.position[s], Vec<2>(v0.center[0], v0.center[1]), v0.V0, v0.r0);
  return p;
}

template Particles<2> make_particles<2>(const SceneConfig&);
template Particles<3> make_particles<3>(const SceneConfig&);

}  // namespace sphst
