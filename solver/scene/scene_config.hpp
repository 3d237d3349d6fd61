#pragma once
// The validated contents of a scene file: what the solver reads once before a run.
// Every key is documented in docs/scene_reference.md.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "io/output_fields.hpp"
#include "kernels/kernel_type.hpp"
#include "neighbours/pair_storage.hpp"
#include "scene/interface_config.hpp"
#include "scene/physics_config.hpp"
#include "scene/scene_document.hpp"

namespace sphst {

// One [[phase]] table.
struct PhaseConfig {
  std::string name;
  Real rho0 = 0;  // reference density (> 0)
  Real c = 0;     // artificial sound speed (> 0)
  Real mu = 0;    // dynamic viscosity (>= 0)
  Real gamma = 7; // Tait exponent (eos = "tait")
};

// One [[particles.region]] table: lattice points inside it take its phase (later regions win).
struct RegionConfig {
  enum class Shape { box, band, ball };  // "box"; "band"; "disc" (2D) or "sphere" (3D) -> ball
  Shape shape = Shape::box;
  int phase = 0;
  std::array<Real, 3> min{}, max{};  // box: corners (unused components 0)
  int axis = 0;                      // band: axis index 0..dim-1 ...
  Real lower = 0, upper = 0;         // ... and its extent lower < coordinate < upper
  std::array<Real, 3> center{};      // ball: centre ...
  Real radius = 0;                   // ... and radius (> 0); inside means |x - centre| < radius
};

// [particles.interface_wave]: the lattice (after its phases are assigned) displaced so that the
// flat interface at `level` becomes level + amplitude sin(2 pi x / wavelength), x the coordinate
// along `along_axis`; points farther than `extent` from the level do not move; masses scaled by
// the mapping's Jacobian (setup/interface_wave_displacement.hpp).
struct InterfaceWaveConfig {
  int normal_axis = 1, along_axis = 0;
  Real level = 0, amplitude = 0, wavelength = 0, extent = 0;
};

struct InitialVelocityConfig {
  enum class Type { zero, random, file, oscillating_rod, drop_mode2 };
  Type type = Type::zero;  // file: velocities from the particle CSV's u,v[,w] columns
  Real speed = 0;          // random: magnitude of every particle's velocity (>= 0) ...
  std::uint64_t seed = 0;  // ... random directions from this seed; the mean is then subtracted
  Real V0 = 0, r0 = 0;     // oscillating_rod (docs/formulation.md §6.5, 2D): amplitude and decay length ...
  Real U = 0, radius = 0;  // drop_mode2 (2D or 3D): radial speed at the poles and the drop's radius ...
  std::array<Real, 3> center{};  // ... either about this centre (unused components 0)
};

struct SceneConfig {
  std::filesystem::path file;  // the scene file as given on the command line
  int dim = 2;                 // 2 or 3

  // [domain]
  std::array<Real, 3> domain_min{}, domain_max{};  // unused components 0
  std::array<bool, 3> periodic{};                  // unused components false
  std::array<bool, 3> walls{};  // fixed wall layers just outside min and max on this (non-periodic) axis

  // [discretization]
  Real dx = 0;  // initial particle spacing (> 0)
  KernelType kernel = KernelType::quintic;
  Real hdx = 0;  // h / dx (> 0)
  // The Verlet-list skin as a fraction of the support radius (>= 0): pairs are listed within
  // (1 + skin) x the support and the list is rebuilt once a particle has moved by half the
  // margin; 0 rebuilds it every evaluation.
  Real skin = 0.1;
  // How the fluid's neighbour list stores its pairs (neighbours/pair_storage.hpp).
  PairStorage pair_storage = PairStorage::full;

  std::vector<PhaseConfig> phases;  // [[phase]], at least one

  // [particles]: either a CSV file or a lattice fill of the domain with regions
  std::optional<std::filesystem::path> particle_file;  // resolved against the scene's folder
  int fill_phase = 0;                                  // lattice points in no region
  std::vector<RegionConfig> regions;
  std::optional<InterfaceWaveConfig> interface_wave;   // lattice fill only

  InitialVelocityConfig initial_velocity;  // [initial] velocity
  bool initial_hydrostatic = false;  // [initial] hydrostatic: density and pressure at rest under gravity (setup/hydrostatic_pressure.hpp)

  // [time]
  Real t_end = 0;          // > 0
  std::optional<Real> dt;  // nullopt: "auto"

  PhysicsConfig physics;           // [physics]
  TimeIntegrationConfig time;      // [time] integrator, allow_unstable_dt, blowup_ke_factor
  InterfaceConfig interface;  // [interface], hdx_normal, hdx_curvature

  // [output]
  int output_every = 0;       // steps between particle files (> 0)
  int diagnostics_every = 1;  // steps between diagnostics rows (> 0)
  int checkpoint_every = 0;   // steps between checkpoints (0: none)
  std::vector<OutputField> output_fields;  // point arrays added to the particle files ([output] fields)

  Real h() const { return hdx * dx; }
};

// Reads and validates every key; throws SceneError (file, key, reason) on the first problem,
// including keys that no reader consumed (unknown keys).
SceneConfig read_scene_config(SceneDocument& document);

}  // namespace sphst
