#include "morris_case.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "case_scene.hpp"
#include "run/fixed_time_step.hpp"
#include "run/time_loop.hpp"
#include "scene/scene_document.hpp"
#include "setup/make_particles.hpp"
#include "setup/scene_domain.hpp"
#include "surface_tension/surface_tension.hpp"

namespace sphst::morris_cases {

constexpr DropCase all_drop_cases[] = {DropCase::equilibrium_rod, DropCase::square_droplet, DropCase::oscillating_rod,
                                      DropCase::static_sphere, DropCase::oscillating_sphere,
                                      DropCase::density_ratio_static_drop, DropCase::density_ratio_oscillating_drop};

DropCase parse_drop_case(const std::string& name) {
  std::string names;
  for (DropCase c : all_drop_cases) {
    if (name == drop_case_name(c)) return c;
    names += std::string(names.empty() ? "" : ", ") + drop_case_name(c);
  }
  throw std::invalid_argument("unknown case '" + name + "' (" + names + ")");
}

const char* drop_case_name(DropCase c) {
  switch (c) {
    case DropCase::equilibrium_rod: return "equilibrium_rod";
    case DropCase::square_droplet: return "square_droplet";
    case DropCase::oscillating_rod: return "oscillating_rod";
    case DropCase::static_sphere: return "static_sphere";
    case DropCase::oscillating_sphere: return "oscillating_sphere";
    case DropCase::density_ratio_static_drop: return "density_ratio_static_drop";
    case DropCase::density_ratio_oscillating_drop: return "density_ratio_oscillating_drop";
  }
  return "";
}

namespace {

// The case's scene file, relative to the source tree.
std::string scene_file(DropCase c) {
  switch (c) {
    case DropCase::static_sphere:
    case DropCase::oscillating_sphere: return std::string("verification/cases/sphere_3d/") + drop_case_name(c) + ".toml";
    case DropCase::density_ratio_static_drop: return "verification/cases/density_ratio/static_drop.toml";
    case DropCase::density_ratio_oscillating_drop: return "verification/cases/density_ratio/oscillating_drop.toml";
    default: return std::string("verification/cases/morris/") + drop_case_name(c) + ".toml";
  }
}

}  // namespace

std::string DropCaseConfig::model_name() const {
  const bool stabilised = drop_case_scene(*this).physics.surface_tension.stabilised;
  return std::string(surface_tension_model<2>(model).name) + (stabilised ? "_stabilised" : "");
}

std::string DropCaseConfig::label() const {
  char text[200];
  char hdx_text[32] = "scene";
  if (hdx) std::snprintf(hdx_text, sizeof hdx_text, "%g", *hdx);
  std::snprintf(text, sizeof text, "%s_%s_%s_hdx%s_n%d", drop_case_name(drop_case), model_name().c_str(),
                kernel ? std::string(kernel_name(*kernel)).c_str() : "scene", hdx_text, particles_across);
  std::string name = text;
  if (mu) {
    std::snprintf(text, sizeof text, "_mu%g", *mu);
    name += text;
  }
  if (density_ratio) {
    std::snprintf(text, sizeof text, "_ratio%g", *density_ratio);
    name += text;
  }
  if (mass_formulation) name += "_mass";
  return name;
}

SceneConfig drop_case_scene(const DropCaseConfig& config) {
  SceneDocument doc = SceneDocument::load(std::filesystem::path(SPHST_SOURCE_DIR) / scene_file(config.drop_case));
  cases::override_surface_tension(doc, config.model, doc.get<double>("physics.surface_tension.sigma"));
  if (config.kernel) cases::override_string(doc, "discretization.kernel", std::string(kernel_name(*config.kernel)));
  if (config.hdx) cases::override_number(doc, "discretization.hdx", *config.hdx);
  cases::override_number(doc, "discretization.dx", 1.0 / config.particles_across);
  if (config.mu) cases::override_viscosity(doc, *config.mu);
  if (config.density_ratio) {
    const double ratio = *config.density_ratio;
    cases::override_number(doc, "phase.0.rho0", doc.get<double>("phase.1.rho0") / ratio);
    cases::override_number(doc, "phase.0.c", doc.get<double>("phase.1.c") * std::sqrt(ratio));
    cases::override_number(doc, "phase.0.mu", doc.get_or<double>("phase.1.mu", 0) / ratio);
  }
  if (config.mass_formulation) {
    cases::override_string(doc, "physics.particle_volume", "mass_over_density");
    cases::override_string(doc, "physics.pressure", "symmetric");
  }
  if (config.t_end) cases::override_number(doc, "time.t_end", *config.t_end);
  for (const std::string& o : config.overrides) doc.apply_override(o);
  return read_scene_config(doc);
}

namespace {

template <int Dim>
DropCaseResult run_drop_case(const DropCaseConfig& config, const SceneConfig& scene) {
  Simulation<Dim> sim(scene, make_particles<Dim>(scene));
  const Domain<Dim> domain = make_domain<Dim>(scene);
  DropCaseResult result;
  result.config = config;
  result.config.kernel = scene.kernel;
  result.config.hdx = scene.hdx;
  result.dim = Dim;
  const analysis::NominalDrop drop = analysis::nominal_drop(scene).value();  // every drop case places one
  result.radius = drop.radius;
  result.support = sim.model().support();
  result.dx = scene.dx;
  result.mu = scene.phases.at(1).mu;
  result.volume = scene.physics.volume;
  result.sigma = scene.physics.surface_tension.sigma;
  result.rho_out = scene.phases.at(0).rho0;
  result.rho_in = scene.phases.at(1).rho0;
  result.particles = sim.particles().owned;
  result.fixed_dt = scene.dt;
  result.initial_limits = sim.time_step_limits(sim.diagnostics().max_speed);
  check_fixed_time_step(scene, result.initial_limits);  // as `sphst run` does: a run past a limit by mistake reports garbage
  Vec<Dim> center;
  for (int k = 0; k < Dim; ++k) center[k] = drop.center[static_cast<std::size_t>(k)];
  const auto start = std::chrono::steady_clock::now();
  result.samples.push_back(analysis::measure_drop(sim.particles(), domain, sim.diagnostics(), 0, center, result.radius, result.support, result.dx));
  const TimeLoop loop{.t_end = scene.t_end, .blowup_ke_factor = scene.time.blowup_ke_factor, .fixed_dt = scene.dt};
  const LoopEnd end = run_time_loop(sim, loop, [&](const StepReport& s) {
    if (s.step % config.record_every == 0 || s.last())
      result.samples.push_back(analysis::measure_drop(sim.particles(), domain, s.diagnostics, s.t, center, result.radius, result.support, result.dx));
  });
  result.steps = end.step;
  result.blown_up = end.blow_up.has_value();
  result.blow_up_reason = end.blow_up ? end.blow_up->reason : "";
  result.blow_up_particle = end.blow_up ? end.blow_up->particle : -1;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace

DropCaseResult run_drop_case(const DropCaseConfig& config) {
  const SceneConfig scene = drop_case_scene(config);
  return scene.dim == 2 ? run_drop_case<2>(config, scene) : run_drop_case<3>(config, scene);
}

int study_record_every(const DropCaseConfig& config) {
  const SceneConfig scene = drop_case_scene(config);
  const double sound_ratio = scene.phases.at(0).c / scene.phases.at(1).c;
  return std::max(1, config.particles_across / 10) * std::max(1, static_cast<int>(std::lround(sound_ratio)));
}

double laplace_pressure_jump(const DropCaseResult& result) { return (result.dim - 1) * result.sigma / result.radius; }

double inviscid_mode2_period(const DropCaseResult& r) {
  const double n = 2, R3 = std::pow(r.radius, 3);
  const double omega2 = r.dim == 2 ? n * (n * n - 1) * r.sigma / ((r.rho_in + r.rho_out) * R3)
                                   : n * (n - 1) * (n + 1) * (n + 2) * r.sigma / (((n + 1) * r.rho_in + n * r.rho_out) * R3);
  return 2 * std::numbers::pi / std::sqrt(omega2);
}

double mean_pressure_jump(const DropCaseResult& result, double t_from) {
  double sum = 0;
  int count = 0;
  for (const DropSample& s : result.samples)
    if (s.t >= t_from && std::isfinite(s.pressure_jump)) sum += s.pressure_jump, ++count;
  return count > 0 ? sum / count : NAN;
}

double late_max_speed(const DropCaseResult& result, double t_from) {
  double speed = 0;
  for (const DropSample& s : result.samples)
    if (s.t >= t_from) speed = std::max(speed, s.max_speed);
  return speed;
}

double capillary_number(const DropCaseResult& result, double t_from) {
  return result.mu * late_max_speed(result, t_from) / result.sigma;
}

std::optional<double> sample_period(const DropCaseResult& result, double DropSample::*quantity) {
  std::vector<double> t, y;
  for (const DropSample& s : result.samples) t.push_back(s.t), y.push_back(s.*quantity);
  return period_from_crossings(t, y);
}

}  // namespace sphst::morris_cases
