#include "morris_case.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "case_loop.hpp"
#include "case_scene.hpp"
#include "run/fixed_time_step.hpp"
#include "scene/scene_document.hpp"
#include "setup/make_particles.hpp"
#include "setup/scene_domain.hpp"
#include "surface_tension/surface_tension.hpp"

namespace sphst::morris_cases {

DropCase parse_drop_case(const std::string& name) {
  for (DropCase c : {DropCase::equilibrium_rod, DropCase::square_droplet, DropCase::oscillating_rod})
    if (name == drop_case_name(c)) return c;
  throw std::invalid_argument("unknown case '" + name + "' (equilibrium_rod, square_droplet, oscillating_rod)");
}

const char* drop_case_name(DropCase c) {
  switch (c) {
    case DropCase::equilibrium_rod: return "equilibrium_rod";
    case DropCase::square_droplet: return "square_droplet";
    case DropCase::oscillating_rod: return "oscillating_rod";
  }
  return "";
}

std::string DropCaseConfig::label() const {
  char text[200];
  std::snprintf(text, sizeof text, "%s_%s_%s_hdx%g_n%d", drop_case_name(drop_case), surface_tension_model<2>(model).name,
                std::string(kernel_name(kernel)).c_str(), hdx, particles_across);
  std::string name = text;
  if (mu) {
    std::snprintf(text, sizeof text, "_mu%g", *mu);
    name += text;
  }
  return name;
}

SceneConfig drop_case_scene(const DropCaseConfig& config) {
  SceneDocument doc = SceneDocument::load(std::filesystem::path(SPHST_SOURCE_DIR) / "scenes/morris" /
                                          (std::string(drop_case_name(config.drop_case)) + ".toml"));
  cases::override_surface_tension(doc, config.model, doc.get<double>("physics.surface_tension.sigma"));
  cases::override_string(doc, "discretization.kernel", std::string(kernel_name(config.kernel)));
  cases::override_number(doc, "discretization.hdx", config.hdx);
  cases::override_number(doc, "discretization.dx", 1.0 / config.particles_across);
  if (config.mu) cases::override_viscosity(doc, *config.mu);
  if (config.t_end) cases::override_number(doc, "time.t_end", *config.t_end);
  for (const std::string& o : config.overrides) doc.apply_override(o);
  return read_scene_config(doc);
}

namespace {

// The drop's nominal radius: the disc's, or the equal-area circle's for the square.
Real nominal_radius(const SceneConfig& scene) {
  const RegionConfig& r = scene.regions.at(0);
  if (r.shape == RegionConfig::Shape::ball) return r.radius;
  return std::sqrt((r.max[0] - r.min[0]) * (r.max[1] - r.min[1]) / std::acos(-1.0));
}

Vec<2> nominal_center(const SceneConfig& scene) {
  const RegionConfig& r = scene.regions.at(0);
  if (r.shape == RegionConfig::Shape::ball) return Vec<2>(r.center[0], r.center[1]);
  return Vec<2>(0.5 * (r.min[0] + r.max[0]), 0.5 * (r.min[1] + r.max[1]));
}

// Measures the drop (phase 1) in the frame of its centroid; positions by minimum image from the
// nominal centre, so a drop across the periodic boundary is measured whole.
DropSample measure(const Simulation<2>& sim, const Domain<2>& domain, const Diagnostics& d, Real t, const Vec<2>& center,
                   Real radius, Real support, Real dx) {
  const auto& p = sim.particles();
  const auto n = static_cast<std::size_t>(p.owned);
  Vec<2> centroid = Vec<2>::Zero();
  Real drop_mass = 0, drop_volume = 0, speed_sum = 0;
  for (std::size_t a = 0; a < n; ++a) {
    speed_sum += p.velocity[a].norm();
    if (p.phase[a] != 1) continue;
    centroid += p.mass[a] * domain.minimum_image(p.position[a] - center);
    drop_mass += p.mass[a];
    drop_volume += p.mass[a] / p.density[a];
  }
  centroid /= drop_mass;
  const Real dividing = std::sqrt(drop_volume / std::acos(-1.0)), margin = crossing_margin_dx * dx;
  Real xx = 0, yy = 0, x_min = 0, x_max = 0, corner = 0, quarter_x = 0, quarter_mass = 0;
  Real p_in = 0, p_out = 0, misplaced = 0;
  Index n_in = 0, n_out = 0;
  int crossed = 0;
  for (std::size_t a = 0; a < n; ++a) {
    const Vec<2> r = domain.minimum_image(p.position[a] - center) - centroid;
    const Real distance = r.norm();
    if (distance < radius - support) p_in += p.pressure[a], ++n_in;
    if (distance > radius + support) p_out += p.pressure[a], ++n_out;
    const Real wrong_side = p.phase[a] == 1 ? distance - dividing : dividing - distance;  // > 0: on the other phase's side
    if (wrong_side > 0) misplaced += p.mass[a] / p.density[a] * wrong_side;
    crossed += wrong_side > margin;
    if (p.phase[a] != 1) continue;
    xx += p.mass[a] * r[0] * r[0];
    yy += p.mass[a] * r[1] * r[1];
    x_min = std::min(x_min, r[0]);
    x_max = std::max(x_max, r[0]);
    corner = std::max(corner, distance);
    if (r[0] > 0 && r[1] > 0) quarter_x += p.mass[a] * r[0], quarter_mass += p.mass[a];
  }
  DropSample s{};
  s.t = t;
  s.kinetic_energy = d.kinetic_energy;
  s.max_speed = d.max_speed;
  s.mean_speed = speed_sum / static_cast<Real>(n);
  s.pressure_jump = (n_in > 0 && n_out > 0) ? p_in / static_cast<Real>(n_in) - p_out / static_cast<Real>(n_out) : NAN;
  s.deformation = (xx - yy) / drop_mass;
  s.x_semi_axis = 0.5 * (x_max - x_min);
  s.quarter_com_x = quarter_mass > 0 ? quarter_x / quarter_mass : 0;
  s.equivalent_radius = std::sqrt(2 * (xx + yy) / drop_mass);
  s.corner_radius = corner;
  s.dividing_radius = dividing;
  s.crossed = crossed;
  s.transition_width = std::sqrt(misplaced / (std::acos(-1.0) * dividing));  // DropSample::transition_width
  return s;
}

}  // namespace

DropCaseResult run_drop_case(const DropCaseConfig& config) {
  const SceneConfig scene = drop_case_scene(config);
  Simulation<2> sim(scene, make_particles<2>(scene));
  const Domain<2> domain = make_domain<2>(scene);
  DropCaseResult result;
  result.config = config;
  result.radius = nominal_radius(scene);
  result.support = sim.model().support();
  result.dx = scene.dx;
  result.mu = scene.phases[0].mu;
  result.sigma = scene.physics.surface_tension.sigma;
  result.particles = sim.particles().owned;
  result.fixed_dt = scene.dt;
  result.initial_limits = sim.time_step_limits(sim.diagnostics().max_speed);
  check_fixed_time_step(scene, result.initial_limits);  // as `sphst run` does: a run past a limit by mistake reports garbage
  const Vec<2> center = nominal_center(scene);
  const auto start = std::chrono::steady_clock::now();
  result.samples.push_back(measure(sim, domain, sim.diagnostics(), 0, center, result.radius, result.support, result.dx));
  const cases::LoopEnd end = cases::run_case_loop(
      sim, scene.t_end, scene.time.blowup_ke_factor, {}, [&](Real t, long step, const Diagnostics& d, bool last) {
        if (step % config.record_every == 0 || last)
          result.samples.push_back(measure(sim, domain, d, t, center, result.radius, result.support, result.dx));
      },
      scene.dt);
  result.steps = end.steps;
  result.blown_up = end.blow_up.has_value();
  result.blow_up_reason = end.blow_up.value_or("");
  result.blow_up_particle = end.blow_up_particle;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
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
      const double a = y[j - 1] - mean, b = y[j] - mean;
      crossings.push_back(t[j - 1] + (t[j] - t[j - 1]) * a / (a - b));
    }
    side = now;
  }
  if (crossings.size() < 2) return std::nullopt;
  return 2 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

}  // namespace sphst::morris_cases
