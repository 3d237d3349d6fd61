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
    case DropCase::oscillating_sphere: return std::string("scenes/sphere_3d/") + drop_case_name(c) + ".toml";
    case DropCase::density_ratio_static_drop: return "scenes/density_ratio/static_drop.toml";
    case DropCase::density_ratio_oscillating_drop: return "scenes/density_ratio/oscillating_drop.toml";
    default: return std::string("scenes/morris/") + drop_case_name(c) + ".toml";
  }
}

}  // namespace

std::string DropCaseConfig::label() const {
  char text[200];
  char hdx_text[32] = "scene";
  if (hdx) std::snprintf(hdx_text, sizeof hdx_text, "%g", *hdx);
  std::snprintf(text, sizeof text, "%s_%s_%s_hdx%s_n%d", drop_case_name(drop_case), surface_tension_model<2>(model).name,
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

// The drop's nominal radius: the disc's (ball's), or the equal-area circle's for the square.
Real nominal_radius(const SceneConfig& scene) {
  const RegionConfig& r = scene.regions.at(0);
  if (r.shape == RegionConfig::Shape::ball) return r.radius;
  return std::sqrt((r.max[0] - r.min[0]) * (r.max[1] - r.min[1]) / std::numbers::pi);
}

template <int Dim>
Vec<Dim> nominal_center(const SceneConfig& scene) {
  const RegionConfig& r = scene.regions.at(0);
  Vec<Dim> c;
  for (int k = 0; k < Dim; ++k) {
    const auto s = static_cast<std::size_t>(k);
    c[k] = r.shape == RegionConfig::Shape::ball ? r.center[s] : 0.5 * (r.min[s] + r.max[s]);
  }
  return c;
}

// Radius of the disc (ball) of this area (volume), and the length (area) of its boundary.
Real equal_volume_radius(int dim, Real volume) {
  return dim == 2 ? std::sqrt(volume / std::numbers::pi) : std::cbrt(3 * volume / (4 * std::numbers::pi));
}
Real sphere_surface(int dim, Real radius) { return dim == 2 ? 2 * std::numbers::pi * radius : 4 * std::numbers::pi * radius * radius; }

// Measures the drop (phase 1) in the frame of its centroid; positions by minimum image from the
// nominal centre, so a drop across the periodic boundary is measured whole.
template <int Dim>
DropSample measure(const Simulation<Dim>& sim, const Domain<Dim>& domain, const Diagnostics& d, Real t, const Vec<Dim>& center,
                   Real radius, Real support, Real dx) {
  const auto& p = sim.particles();
  const auto n = static_cast<std::size_t>(p.owned);
  Vec<Dim> centroid = Vec<Dim>::Zero();
  Real drop_mass = 0, drop_volume = 0, speed_sum = 0;
  for (std::size_t a = 0; a < n; ++a) {
    speed_sum += p.velocity[a].norm();
    if (p.phase[a] != 1) continue;
    centroid += p.mass[a] * domain.minimum_image(p.position[a] - center);
    drop_mass += p.mass[a];
    drop_volume += p.mass[a] / p.density[a];
  }
  centroid /= drop_mass;
  const Real dividing = equal_volume_radius(Dim, drop_volume), margin = crossing_margin_dx * dx;
  Vec<Dim> second_moment = Vec<Dim>::Zero();  // sum m x_k^2 over the drop
  Real x_min = 0, x_max = 0, corner = 0, quarter_x = 0, quarter_mass = 0;
  Real p_in = 0, p_out = 0, misplaced = 0;
  Index n_in = 0, n_out = 0;
  int crossed = 0;
  for (std::size_t a = 0; a < n; ++a) {
    const Vec<Dim> r = domain.minimum_image(p.position[a] - center) - centroid;
    const Real distance = r.norm();
    if (distance < radius - support) p_in += p.pressure[a], ++n_in;
    if (distance > radius + support) p_out += p.pressure[a], ++n_out;
    const Real wrong_side = p.phase[a] == 1 ? distance - dividing : dividing - distance;  // > 0: on the other phase's side
    if (wrong_side > 0) misplaced += p.mass[a] / p.density[a] * wrong_side;
    crossed += wrong_side > margin;
    if (p.phase[a] != 1) continue;
    second_moment += p.mass[a] * r.cwiseProduct(r);
    x_min = std::min(x_min, r[0]);
    x_max = std::max(x_max, r[0]);
    corner = std::max(corner, distance);
    if (r[0] > 0 && r[1] > 0) quarter_x += p.mass[a] * r[0], quarter_mass += p.mass[a];
  }
  const Vec<Dim> mean_square = second_moment / drop_mass;
  DropSample s{};
  s.t = t;
  s.kinetic_energy = d.kinetic_energy;
  s.max_speed = d.max_speed;
  s.mean_speed = speed_sum / static_cast<Real>(n);
  s.pressure_jump = (n_in > 0 && n_out > 0) ? p_in / static_cast<Real>(n_in) - p_out / static_cast<Real>(n_out) : NAN;
  s.deformation = mean_square[0] - mean_square.tail(Dim - 1).sum() / (Dim - 1);
  s.x_semi_axis = 0.5 * (x_max - x_min);
  s.quarter_com_x = quarter_mass > 0 ? quarter_x / quarter_mass : 0;
  s.equivalent_radius = std::sqrt((Dim + 2) / Real(Dim) * mean_square.sum());  // <r^2> = d R^2 / (d + 2) in a ball
  s.corner_radius = corner;
  s.dividing_radius = dividing;
  s.crossed = crossed;
  s.transition_width = std::sqrt(2 * misplaced / sphere_surface(Dim, dividing));  // DropSample::transition_width
  return s;
}

template <int Dim>
DropCaseResult run_drop_case(const DropCaseConfig& config, const SceneConfig& scene) {
  Simulation<Dim> sim(scene, make_particles<Dim>(scene));
  const Domain<Dim> domain = make_domain<Dim>(scene);
  DropCaseResult result;
  result.config = config;
  result.config.kernel = scene.kernel;
  result.config.hdx = scene.hdx;
  result.dim = Dim;
  result.radius = nominal_radius(scene);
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
  const Vec<Dim> center = nominal_center<Dim>(scene);
  const auto start = std::chrono::steady_clock::now();
  result.samples.push_back(measure(sim, domain, sim.diagnostics(), 0, center, result.radius, result.support, result.dx));
  const TimeLoop loop{.t_end = scene.t_end, .blowup_ke_factor = scene.time.blowup_ke_factor, .fixed_dt = scene.dt};
  const LoopEnd end = run_time_loop(sim, loop, [&](const StepReport& s) {
    if (s.step % config.record_every == 0 || s.last())
      result.samples.push_back(measure(sim, domain, s.diagnostics, s.t, center, result.radius, result.support, result.dx));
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

namespace {

// The time at which y crosses `level` between samples i - 1 and i (linear interpolation).
double crossing_time(const std::vector<double>& t, const std::vector<double>& y, std::size_t i, double level) {
  const double a = y[i - 1] - level, b = y[i] - level;
  return t[i - 1] + (t[i] - t[i - 1]) * a / (a - b);
}

}  // namespace

std::optional<double> period_from_crossings(const std::vector<double>& t, const std::vector<double>& y) {
  if (y.size() < 3) return std::nullopt;
  double mean = 0, lo = y[0], hi = y[0];
  for (double v : y) mean += v / static_cast<double>(y.size()), lo = std::min(lo, v), hi = std::max(hi, v);
  const double band = 0.25 * 0.5 * (hi - lo);  // hysteresis: a crossing goes from beyond -band to beyond +band
  std::vector<double> crossings;
  int side = 0;  // -1 below the band, +1 above, 0 not yet known
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double v = y[i] - mean;
    const int now = v > band ? 1 : v < -band ? -1 : 0;
    if (now == 0) continue;
    if (side != 0 && now != side) {
      std::size_t j = i;  // the crossing of the mean between the last sample on the old side and this one
      while (j > 0 && (y[j - 1] - mean) * now > 0) --j;
      crossings.push_back(crossing_time(t, y, j, mean));
    }
    side = now;
  }
  if (crossings.size() < 2) return std::nullopt;
  return 2 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

std::optional<double> first_period_about(const std::vector<double>& t, const std::vector<double>& y, double level) {
  std::vector<double> crossings;
  for (std::size_t i = 1; i < y.size() && crossings.size() < 2; ++i) {
    const double a = y[i - 1] - level, b = y[i] - level;
    if ((a < 0 && b >= 0) || (a > 0 && b <= 0)) crossings.push_back(crossing_time(t, y, i, level));
  }
  if (crossings.size() < 2) return std::nullopt;
  return 2 * (crossings[1] - crossings[0]);
}

std::optional<double> sample_period(const DropCaseResult& result, double DropSample::*quantity) {
  std::vector<double> t, y;
  for (const DropSample& s : result.samples) t.push_back(s.t), y.push_back(s.*quantity);
  return period_from_crossings(t, y);
}

}  // namespace sphst::morris_cases
