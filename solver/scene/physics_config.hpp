#pragma once
// Flow-physics choices of a scene (docs/formulation.md §2, §5): [physics] and the [time] keys of
// the integrator. Each term is selectable and absent from the step when not selected.
#include <array>
#include <vector>

#include "core/types.hpp"

namespace sphst {

struct SceneConfig;
class SceneDocument;

enum class DensityForm { summation, continuity };          // R 4.1; R 2.8
// What a particle's volume V = m/rho is: mass over a density summed from the neighbours' masses
// (Morris 2000, R 4.1), or one over the particle number density sum_b W_ab (Hu & Adams 2006),
// which makes rho_a = m_a sum_b W_ab blind to the neighbours' phases (density ratios to 1:1000).
enum class ParticleVolume { mass_over_density, inverse_number_density };
enum class EosType { isothermal, tait };                   // R 4.5; R 2.22
enum class PressureForm { symmetric, rho2, hu_adams };     // R 4.6; R 2.11; Hu & Adams 2006
enum class ViscosityModel { none, morris, artificial };    // R 4.7; R 2.12-2.14
enum class IntegratorType { pec, verlet };

// A surface-tension model: its place in the registry of surface_tension/surface_tension.cpp (a
// scene names it by its registered name; -1 is "none"). The built-in models, in registry order:
struct SurfaceTensionModel {
  int index = -1;
  static const SurfaceTensionModel none, csf, stress, singularity_free, variational, stress_hu_adams;
  friend bool operator==(SurfaceTensionModel, SurfaceTensionModel) = default;
};
inline constexpr SurfaceTensionModel SurfaceTensionModel::none{-1};
inline constexpr SurfaceTensionModel SurfaceTensionModel::csf{0};               // R 4.18
inline constexpr SurfaceTensionModel SurfaceTensionModel::stress{1};            // R 4.19-4.22
inline constexpr SurfaceTensionModel SurfaceTensionModel::singularity_free{2};  // R 4.23-4.25
inline constexpr SurfaceTensionModel SurfaceTensionModel::variational{3};       // docs/formulation.md §4
inline constexpr SurfaceTensionModel SurfaceTensionModel::stress_hu_adams{4};   // Hu & Adams 2006

// One [[physics.surface_tension.pair]] of a scene with three or more phases: the coefficient of
// the interface between phases i and j.
struct SurfaceTensionPair {
  int i = 0, j = 0;
  Real sigma = 0;
};

// [physics] surface_tension = { model = ..., sigma = ..., stabilised = ... } (docs/formulation.md §4).
// Two phases give sigma; three or more give pairs (SurfaceTensionPhases).
struct SurfaceTensionConfig {
  SurfaceTensionModel model = SurfaceTensionModel::none;
  Real sigma = 0;           // two phases: surface-tension coefficient (> 0 unless model = "none")
  bool stabilised = false;  // stress model only: S* = S - I max(delta_s) (R 4.22)
};

// Three or more phases: [[physics.surface_tension.pair]], one per pair of phases, and their
// phase-wise decomposition sigma_k + sigma_l = sigma_kl (surface_tension/phase_decomposition.hpp).
// Empty for two phases (and without surface tension).
struct SurfaceTensionPhases {
  std::vector<SurfaceTensionPair> pairs;  // sigma_kl of every pair, as given
  std::vector<Real> phase_sigma;          // sigma_k per phase
  bool multiphase() const { return !phase_sigma.empty(); }
};

struct PhysicsConfig {
  DensityForm density = DensityForm::summation;
  ParticleVolume volume = ParticleVolume::mass_over_density;
  EosType eos = EosType::isothermal;
  PressureForm pressure = PressureForm::symmetric;
  ViscosityModel viscosity = ViscosityModel::none;
  Real artificial_alpha = 0;    // Monaghan alpha (viscosity = "artificial")
  Real xsph = 0;                // XSPH epsilon, 0 = off (R 2.21)
  Real background_pressure = 0;  // p_b added to every phase's EOS, 0 = off (docs/formulation.md §2)
  Real shifting = 0;            // particle-shifting coefficient A (Skillen et al. 2013), 0 = off
  bool thermal_energy = false;  // evolve u by R 2.19 (only when asked for)
  SurfaceTensionConfig surface_tension;
  SurfaceTensionPhases surface_tension_phases;  // three or more phases only
  std::array<Real, 3> gravity{};  // body force per unit mass (unused components 0); zero = off
  bool has_gravity() const { return gravity[0] != 0 || gravity[1] != 0 || gravity[2] != 0; }
};

struct TimeIntegrationConfig {
  IntegratorType integrator = IntegratorType::verlet;
  bool allow_unstable_dt = false;  // a fixed dt above a stability limit warns instead of failing
  Real blowup_ke_factor = 1e3;     // kinetic energy above this multiple of its start = blown up
};

// Reads [physics] and the integrator keys of [time] (after the phases are read).
void read_physics_config(SceneDocument& document, SceneConfig& config);

}  // namespace sphst
