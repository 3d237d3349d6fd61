#include "hydrostatic_column.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "case_scene.hpp"
#include "kernels/kernel.hpp"
#include "run/time_loop.hpp"
#include "scene/scene_document.hpp"
#include "setup/make_particles.hpp"

namespace sphst::hydrostatic {

Real isothermal_layer_pressure(Real depth, Real p_top, Real rho0, Real c, Real g) {
  const Real c2 = c * c;
  return (p_top + rho0 * c2) * std::exp(g * depth / c2) - rho0 * c2;
}

Real lattice_sum(const SceneConfig& scene) {
  return with_kernel<2>(scene.kernel, scene.h(), [&](const auto& kernel) {
    const int reach = static_cast<int>(std::ceil(kernel.support() / scene.dx));
    Real sum = 0;
    for (int i = -reach; i <= reach; ++i)
      for (int j = -reach; j <= reach; ++j) sum += scene.dx * scene.dx * kernel.W(scene.dx * std::hypot(Real(i), Real(j)));
    return sum;
  });
}

std::string ColumnResult::label() const {
  char text[64];
  std::snprintf(text, sizeof text, "hydrostatic_column_dx%g", static_cast<double>(dx));
  return text;
}

namespace {

Real max_pressure_error(const Particles<2>& p, const ColumnResult& r) {
  Real worst = 0;
  for (Index a = 0; a < p.owned; ++a) {
    const auto s = static_cast<std::size_t>(a);
    const Real exact = isothermal_layer_pressure(r.height - p.position[s][1], 0, r.rho0, r.c, r.gravity) + r.offset;
    worst = std::max(worst, std::abs(p.pressure[s] - exact));
  }
  return worst;
}

}  // namespace

ColumnResult run_hydrostatic_column(Real dx, Real t_end, int record_every) {
  SceneDocument doc = SceneDocument::load(std::filesystem::path(SPHST_SOURCE_DIR) / "verification/cases/hydrostatic/hydrostatic_column.toml");
  cases::override_number(doc, "discretization.dx", dx);
  cases::override_number(doc, "time.t_end", t_end);
  const SceneConfig scene = read_scene_config(doc);
  Simulation<2> sim(scene, make_particles<2>(scene));
  ColumnResult r;
  r.dx = scene.dx;
  r.t_end = scene.t_end;
  r.height = scene.domain_max[1];
  r.gravity = -scene.physics.gravity[1];
  r.c = scene.phases.at(0).c;
  r.rho0 = scene.phases.at(0).rho0;
  r.offset = r.c * r.c * r.rho0 * (lattice_sum(scene) - 1);
  r.particles = sim.particles().owned;
  r.wall_particles = sim.particles().walls;
  const Diagnostics d0 = sim.diagnostics();
  r.energy0 = d0.total_energy();
  const auto start = std::chrono::steady_clock::now();
  r.samples.push_back({0, d0.max_speed, max_pressure_error(sim.particles(), r)});
  const TimeLoop loop{.t_end = scene.t_end, .blowup_ke_factor = scene.time.blowup_ke_factor};
  const LoopEnd end = run_time_loop(sim, loop, [&](const StepReport& s) {
    if (s.step % record_every == 0 || s.last()) r.samples.push_back({s.t, s.diagnostics.max_speed, max_pressure_error(sim.particles(), r)});
  });
  r.steps = end.step;
  r.blow_up = end.blow_up ? end.blow_up->reason : "";
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const Diagnostics d = sim.diagnostics();
  r.mass_change = d.mass - d0.mass;
  r.energy_change = d.total_energy() - d0.total_energy();
  const Particles<2>& p = sim.particles();
  for (Index a = 0; a < p.owned; ++a) {
    const auto s = static_cast<std::size_t>(a);
    r.y.push_back(p.position[s][1]);
    r.pressure.push_back(p.pressure[s]);
    r.exact.push_back(isothermal_layer_pressure(r.height - p.position[s][1], 0, r.rho0, r.c, r.gravity) + r.offset);
  }
  return r;
}

}  // namespace sphst::hydrostatic
