#include "static_interface.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "case_scene.hpp"
#include "interface/geometry_stages.hpp"
#include "run/simulation.hpp"
#include "run/time_loop.hpp"
#include "scene/scene_document.hpp"
#include "setup/make_particles.hpp"
#include "surface_tension/surface_tension.hpp"

namespace sphst::surface_tension_cases {

std::string StaticInterfaceConfig::model_name() const {
  return std::string(surface_tension_model<2>(model).name) + (stabilised ? "_stabilised" : "");
}

std::string StaticInterfaceConfig::label() const {
  char text[160];
  std::snprintf(text, sizeof text, "%s_hdx%.1f_n%.1f_k%.1f_%s_seed%u", std::string(kernel_name(kernel)).c_str(), hdx,
                hdx_normal, hdx_curvature, model_name().c_str(), seed);
  std::string name = text;
  const auto add = [&](const char* tag, double value) {  // "_TAG%g" for a remedy that is on (value > 0)
    if (value <= 0) return;
    std::snprintf(text, sizeof text, "_%s%g", tag, value);
    name += text;
  };
  add("mu", mu);
  add("shift", shifting);
  if (!pressure.empty()) name += "_" + pressure;
  add("pb", background_pressure);
  add("relax", relax_time);
  return name;
}

double StaticInterfaceResult::max_log10_ke_growth() const {
  double worst = -1e300;
  for (const auto& s : samples) worst = std::max(worst, s.log10_mean_ke - samples.front().log10_mean_ke);
  return worst;
}

int StaticInterfaceResult::max_crossed() const {
  int worst = 0;
  for (const auto& s : samples) worst = std::max(worst, s.crossed);
  return worst;
}

StaticInterfaceResult run_static_interface(const StaticInterfaceConfig& config) {
  SceneDocument doc = SceneDocument::load(std::filesystem::path(SPHST_SOURCE_DIR) / "verification/cases/static_interface/static_flat_interface.toml");
  cases::override_surface_tension(doc, config.model, config.sigma);
  if (config.stabilised) doc.apply_override("physics.surface_tension.stabilised=true");
  cases::override_string(doc, "discretization.kernel", std::string(kernel_name(config.kernel)));
  cases::override_number(doc, "discretization.hdx", config.hdx);
  cases::override_number(doc, "discretization.hdx_normal", config.hdx_normal);
  cases::override_number(doc, "discretization.hdx_curvature", config.hdx_curvature);
  cases::override_number(doc, "time.t_end", config.t_end);
  doc.apply_override("initial.velocity.seed=" + std::to_string(config.seed));
  if (config.mu > 0) cases::override_viscosity(doc, config.mu);
  if (config.shifting > 0) cases::override_number(doc, "physics.shifting", config.shifting);
  if (!config.pressure.empty()) cases::override_string(doc, "physics.pressure", config.pressure);
  if (config.background_pressure > 0) cases::override_number(doc, "physics.background_pressure", config.background_pressure);
  const SceneConfig scene = read_scene_config(doc);
  Particles<2> initial = make_particles<2>(scene);  // in id order, with the scene's initial velocities
  if (config.relax_time > 0) {
    SceneDocument relax_doc = doc;
    cases::override_viscosity(relax_doc, config.relax_mu);
    relax_doc.apply_override("initial.velocity={type=\"zero\"}");
    cases::override_number(relax_doc, "time.t_end", config.relax_time);
    const SceneConfig relax_scene = read_scene_config(relax_doc);
    Simulation<2> relax(relax_scene, make_particles<2>(relax_scene), config.force);
    const LoopEnd end = run_time_loop(relax, TimeLoop{.t_end = config.relax_time, .blowup_ke_factor = 1e300},
                                      [](const StepReport&) {});
    const Particles<2>& relaxed = relax.particles();
    for (std::size_t a = 0; a < static_cast<std::size_t>(relaxed.owned); ++a) {
      if (!relaxed.position[a].allFinite())
        throw std::runtime_error("static interface: the relaxation of " + config.label() + " blew up at t = " +
                                 std::to_string(end.t));
      initial.position[static_cast<std::size_t>(relaxed.id[a])] = relaxed.position[a];
    }
  }

  Simulation<2> sim(scene, std::move(initial), config.force);

  const Real dx = scene.dx, lower = 0.25, upper = 0.75, margin = 1.5 * dx;
  const Real capillary_speed = std::sqrt(config.sigma / (scene.phases[0].rho0 * dx));
  StaticInterfaceResult result;
  result.config = config;
  // The thickness reads the smoothed colour of docs/formulation.md §3, computed here whatever geometry the
  // model uses (the variational model's has none), with the normal stage's kernel.
  InterfaceFields<2> g;
  auto record = [&](Real t, const Diagnostics& d) {
    const auto& p = sim.particles();
    g.resize(p.size());
    compute_volumes(p, g);
    with_stage_kernel<2>(sim.model().context(), sim.model().context().normal,
                         [&](const auto& kernel) { compute_smoothed_color(p, sim.neighbours(), kernel, g); });
    int crossed = 0;
    Index diffuse = 0;
    for (std::size_t a = 0; a < static_cast<std::size_t>(p.owned); ++a) {
      const Real y = p.position[a][1];
      const bool in_band = p.phase[a] == 1;
      crossed += in_band ? (y < lower - margin || y > upper + margin) : (y > lower + margin && y < upper - margin);
      diffuse += g.color_smoothed[a] > 0.05 && g.color_smoothed[a] < 0.95;
    }
    const Real interface_length = 2 * (scene.domain_max[0] - scene.domain_min[0]);
    result.samples.push_back({t, std::log10(d.kinetic_energy / static_cast<Real>(p.owned)), d.max_speed / capillary_speed,
                              d.kinetic_energy, d.compressional_energy, d.surface_energy, crossed,
                              static_cast<Real>(diffuse) * dx * dx / interface_length});
  };
  const auto start = std::chrono::steady_clock::now();
  const Diagnostics d0 = sim.diagnostics();
  record(0, d0);
  const Real gate[] = {config.t_gate};
  const TimeLoop loop{.t_end = config.t_end, .blowup_ke_factor = scene.time.blowup_ke_factor, .stops = gate};
  const LoopEnd end = run_time_loop(sim, loop, [&](const StepReport& s) {
    if (s.t == config.t_gate) result.log10_ke_growth_at_gate = std::log10(s.diagnostics.kinetic_energy) - std::log10(d0.kinetic_energy);
    if (s.step % config.record_every == 0 || s.last()) record(s.t, s.diagnostics);
  });
  result.steps = end.step;
  result.blown_up = end.blow_up.has_value();
  result.blow_up_reason = end.blow_up ? end.blow_up->reason : "";
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace sphst::surface_tension_cases
