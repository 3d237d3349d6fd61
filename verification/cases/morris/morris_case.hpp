#pragma once
// The Morris (2000) drop cases (docs/formulation.md §6.3-6.5; issue: Morris cases), their 3D
// counterparts (§6.8; issue: beyond Morris) and the drops at a density ratio of 1000 (§6.7):
// the scene files verification/cases/morris/{equilibrium_rod,square_droplet,oscillating_rod}.toml,
// verification/cases/sphere_3d/{static_sphere,oscillating_sphere}.toml and
// verification/cases/density_ratio/{static_drop,oscillating_drop}.toml run with a chosen
// surface-tension model, kernel, hdx, resolution and viscosity, and the drop measured every
// `record_every` steps: pressure jump, parasitic speeds, shape (deformation moment, x
// semi-axis, quarter-drop centre of mass, equivalent radius) and the sharpness of the interface
// (particles across it, width of the colour transition). The analyses (time-averaged jump,
// oscillation period) are separate functions of the recorded samples.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "analysis/drop_measure.hpp"
#include "analysis/series_estimates.hpp"
#include "kernels/kernel_type.hpp"
#include "physics/time_step_limits.hpp"
#include "scene/physics_config.hpp"
#include "scene/scene_config.hpp"

namespace sphst::morris_cases {

using analysis::crossing_margin_dx;
using analysis::DropSample;
using analysis::first_period_about;
using analysis::period_from_crossings;

enum class DropCase {
  equilibrium_rod, square_droplet, oscillating_rod, static_sphere, oscillating_sphere,
  density_ratio_static_drop, density_ratio_oscillating_drop  // ../density_ratio (§6.7)
};
DropCase parse_drop_case(const std::string& name);
const char* drop_case_name(DropCase c);

struct DropCaseConfig {
  DropCase drop_case = DropCase::equilibrium_rod;
  SurfaceTensionModel model = SurfaceTensionModel::csf;
  // The scene's when not given (quintic, hdx 1.5 in the Morris scenes; Wendland C2, hdx 1.5 in the
  // 3D ones); run_drop_case's result holds the ones it ran with.
  std::optional<KernelType> kernel;
  std::optional<double> hdx;
  int particles_across = 50;    // of the unit box: dx = 1 / particles_across (the 3D cases' too)
  std::optional<double> mu;     // both phases; the scene's when not given
  std::optional<double> t_end;  // the scene's when not given
  // rho_in / rho_out: the outer phase (0) gets the drop's rho0 over this, the drop's bulk modulus
  // rho0 c^2 and its kinematic viscosity (mu over this). The scene's when not given.
  std::optional<double> density_ratio;
  // Morris' mass formulation (particle_volume = "mass_over_density", symmetric pressure) in place
  // of the scene's: the density-ratio cases' control.
  bool mass_formulation = false;
  int record_every = 10;
  // Further scene overrides in `sphst run --set` syntax, applied last (a stability study's sigma,
  // sound speed, density or fixed dt: "time.dt=1e-4", "time.allow_unstable_dt=true"). A fixed
  // time.dt is used as it is, whatever the limits; label() does not name these.
  std::vector<std::string> overrides;
  // e.g. "equilibrium_rod_csf_quintic_hdx1.5_n50" ("scene" for a kernel or hdx not given), then
  // "_mu0.05", "_ratio1", "_mass" for a viscosity, density ratio, mass formulation given.
  std::string label() const;
  // The model's registered name, "stress_stabilised" when the overrides select S* (R 4.22).
  std::string model_name() const;
};


struct DropCaseResult {
  DropCaseConfig config;
  int dim = 2;
  double radius = 0;   // the nominal radius the pressure-jump regions are measured from
  double support = 0;  // the model's support radius
  double dx = 0, mu = 0, sigma = 0;  // mu: the drop's (phase 1)
  double rho_in = 1, rho_out = 1;  // phase 1's and phase 0's rho0
  ParticleVolume volume = ParticleVolume::mass_over_density;
  std::vector<DropSample> samples;
  bool blown_up = false;
  std::string blow_up_reason;
  long blow_up_particle = -1;  // original id blow_up_reason blamed
  std::optional<double> fixed_dt;                 // the scene's time.dt; nullopt: automatic
  std::array<TimeStepLimit, 4> initial_limits{};  // sound, force, viscous, capillary at t = 0 (docs/formulation.md §5)
  long steps = 0;
  long particles = 0;
  double wall_seconds = 0;
};

// The scene a configuration runs: the case's scene file with the configuration's overrides.
SceneConfig drop_case_scene(const DropCaseConfig& config);

DropCaseResult run_drop_case(const DropCaseConfig& config);

// The studies' sampling: every n / 10 steps (n particles across), times the outer phase's sound
// speed over the drop's (a density-ratio case's steps are that much shorter), so that runs are
// sampled about equally often per unit time.
int study_record_every(const DropCaseConfig& config);

// Young-Laplace: sigma / R (2D), 2 sigma / R (3D) (docs/formulation.md §7).
double laplace_pressure_jump(const DropCaseResult& result);

// The inviscid mode-2 period of the drop (docs/formulation.md §7, Lamb 1932 §275 in 3D) with the
// scene's two densities (phase 1 inside).
double inviscid_mode2_period(const DropCaseResult& result);

// Mean pressure jump over the samples with t >= t_from.
double mean_pressure_jump(const DropCaseResult& result, double t_from);

// Largest max_speed over the samples with t >= t_from.
double late_max_speed(const DropCaseResult& result, double t_from);

// Capillary number mu max|v| / sigma of the parasitic flow over the samples with t >= t_from.
double capillary_number(const DropCaseResult& result, double t_from);

// The period of one sampled quantity of a run (e.g. &DropSample::deformation) by period_from_crossings.
std::optional<double> sample_period(const DropCaseResult& result, double DropSample::*quantity);

}  // namespace sphst::morris_cases
