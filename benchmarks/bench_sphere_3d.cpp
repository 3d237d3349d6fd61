// Whole-step cost of the 3D static sphere (scenes/sphere_3d/static_sphere.toml: Wendland C2,
// hdx 1.5, 30 particles across, 27 000 particles, Morris viscosity), for each surface-tension
// model, with the Verlet list reused (the scene's default skin) and rebuilt every step (skin 0),
// on 1 and 2 threads, at the scene's automatic time step at rest. items_per_second =
// particle-steps per second; us_STAGE: the step's own stage timers, microseconds per step;
// pairs and candidates per particle and the list's bytes per particle (its buffers' capacity).
// Run: ./build/benchmarks/bench_sphere_3d
#include <benchmark/benchmark.h>
#include <omp.h>

#include <filesystem>
#include <map>
#include <string>

#include "run/simulation.hpp"
#include "scene/scene_document.hpp"
#include "setup/make_particles.hpp"

namespace sphst {
namespace {

constexpr const char* models[] = {"csf", "stress", "singularity_free"};

// range(0): model, range(1): 0 = skin 0 (a rebuild every step), 1 = the default skin,
// range(2): threads.
void BM_StaticSphere(benchmark::State& state) {
  const char* model = models[state.range(0)];
  const bool reuse = state.range(1) != 0;
  omp_set_num_threads(static_cast<int>(state.range(2)));
  SceneDocument doc = SceneDocument::load(std::filesystem::path(SPHST_SOURCE_DIR) / "scenes/sphere_3d/static_sphere.toml");
  doc.apply_override(std::string("physics.surface_tension={model=\"") + model + "\", sigma=1.0}");
  if (!reuse) doc.apply_override("discretization.skin=0");
  const SceneConfig scene = read_scene_config(doc);
  Simulation<3> sim(scene, make_particles<3>(scene));
  const Real dt = smallest_limit(sim.time_step_limits(0)).dt;
  sim.step(dt);  // warm: every buffer at its size
  const std::map<std::string, double> before = sim.timers().seconds();
  const Index builds_before = sim.neighbour_builds();
  for (auto _ : state) sim.step(dt);
  const auto n = static_cast<double>(sim.particles().owned);
  state.SetItemsProcessed(state.iterations() * sim.particles().owned);
  state.SetLabel(std::string(model) + (reuse ? " skin " + std::to_string(scene.skin) : " skin 0"));
  state.counters["particles"] = n;
  state.counters["pairs_per_particle"] = static_cast<double>(sim.neighbours().size()) / n;
  state.counters["candidates_per_particle"] = static_cast<double>(sim.neighbours().candidates()) / n;
  state.counters["list_bytes_per_particle"] = static_cast<double>(sim.neighbours().bytes()) / n;
  state.counters["steps_per_build"] =
      static_cast<double>(state.iterations()) / static_cast<double>(std::max<Index>(1, sim.neighbour_builds() - builds_before));
  for (const auto& [stage, seconds] : sim.timers().seconds())
    state.counters["us_" + stage] = (seconds - before.at(stage)) * 1e6 / static_cast<double>(state.iterations());
}
BENCHMARK(BM_StaticSphere)
    ->ArgsProduct({{0, 1, 2}, {0, 1}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sphst

