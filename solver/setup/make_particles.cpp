#include "setup/make_particles.hpp"

#include <array>
#include <cmath>
#include <span>
#include <vector>

#include "physics/fluid_model.hpp"
#include "setup/hydrostatic_pressure.hpp"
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

  // Wall layers as thick as the model's support (physics/wall_boundary.hpp), after the fluid.
  const FluidModel<Dim> model(scene);
  const ParticleSeed walls = fill_walls(scene, static_cast<int>(std::ceil(model.support() / scene.dx)));
  const auto n_walls = static_cast<Index>(walls.size());

  Particles<Dim> p;
  p.resize(n + n_walls);
  p.owned = n;
  p.walls = n_walls;
  const Real lattice_volume = std::pow(scene.dx, Dim);
  // Slot s holds particle `id` at x, at rest, with its colour and its phase's rest density (or,
  // with [initial] hydrostatic, the density of the hydrostatic pressure there).
  auto place = [&](Index id, const std::array<Real, 3>& x, std::int32_t phase, Real volume) {
    const auto s = static_cast<std::size_t>(id);
    const Real pressure = scene.initial_hydrostatic ? hydrostatic_pressure(scene, model.eos(), x) : 0;
    const Real rho = scene.initial_hydrostatic ? model.eos().density(phase, pressure)
                                               : scene.phases[static_cast<std::size_t>(phase)].rho0;
    p.id[s] = id;
    for (int k = 0; k < Dim; ++k) p.position[s][k] = x[static_cast<std::size_t>(k)];
    p.phase[s] = phase;
    p.mass[s] = rho * volume;
    p.density[s] = rho;
    p.pressure[s] = pressure;
    p.color[s] = phase == 0 ? 0.0 : 1.0;
    p.velocity[s].setZero();
  };
  for (Index i = 0; i < n; ++i) {
    const auto s = static_cast<std::size_t>(i);
    place(i, seed.position[s], seed.phase[s], seed.volume.empty() ? lattice_volume : seed.volume[s]);
    if (scene.initial_velocity.type == InitialVelocityConfig::Type::file)
      for (int k = 0; k < Dim; ++k) p.velocity[s][k] = seed.velocity[s][k];
  }
  for (Index w = 0; w < n_walls; ++w)
    place(n + w, walls.position[static_cast<std::size_t>(w)], walls.phase[static_cast<std::size_t>(w)], lattice_volume);
  const InitialVelocityConfig& v0 = scene.initial_velocity;
  const auto fluid = static_cast<std::size_t>(n);
  if (v0.type == InitialVelocityConfig::Type::random)
    assign_random_velocities<Dim>(std::span(p.velocity).first(fluid), std::span<const Real>(p.mass).first(fluid), v0.speed, v0.seed);
  if constexpr (Dim == 2)
    if (v0.type == InitialVelocityConfig::Type::oscillating_rod)
      for (std::size_t s = 0; s < fluid; ++s)
        p.velocity[s] = oscillating_rod_velocity(p.position[s], Vec<2>(v0.center[0], v0.center[1]), v0.V0, v0.r0);
  if (v0.type == InitialVelocityConfig::Type::drop_mode2) {
    Vec<Dim> center;
    for (int k = 0; k < Dim; ++k) center[k] = v0.center[static_cast<std::size_t>(k)];
    for (std::size_t s = 0; s < fluid; ++s) p.velocity[s] = drop_mode2_velocity<Dim>(p.position[s], center, v0.radius, v0.U);
  }
  return p;
}

template Particles<2> make_particles<2>(const SceneConfig&);
template Particles<3> make_particles<3>(const SceneConfig&);

}  // namespace sphst
