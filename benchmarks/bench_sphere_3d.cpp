// Whole-step cost of the 3D static sphere (scenes/sphere_3d/static_sphere.toml: Wendland C2,
// hdx 1.5, 30 particles across, 27 000 particles, Morris viscosity), for each surface-tension
// model, with the Verlet list reused (the scene's default skin) and rebuilt every step (skin 0),
// on 1 and 2 threads, at the scene's automatic time step at rest. items_per_second =
// particle-steps per second; us_STAGE: the step's own stage timers, microseconds per step;
// pairs and candidates per particle and the list's bytes per particle (its buffers' capacity).
// Run: ./build/benchmarks/bench_sphere_3d
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "scene/scene_document.hpp"
#include "step_benchmark.hpp"

namespace sphst {
namespace {

constexpr const char* models[] = {"csf", "stress", "singularity_free"};

// range(0): model, range(1): 0 = skin 0 (a rebuild every step), 1 = the default skin,
// range(2): threads.
void BM_StaticSphere(benchmark::State& state) {
  const char* model = models[state.range(0)];
  const bool reuse = state.range(1) != 0;
  SceneDocument doc = SceneDocument::load(std::filesystem::path(SPHST_SOURCE_DIR) / "scenes/sphere_3d/static_sphere.toml");
  doc.apply_override(std::string("physics.surface_tension={model=\"") + model + "\", sigma=1.0}");
  if (!reuse) doc.apply_override("discretization.skin=0");
  const SceneConfig scene = read_scene_config(doc);
  state.SetLabel(std::string(model) + (reuse ? " skin " + std::to_string(scene.skin) : " skin 0"));
  const auto automatic_dt_at_rest = [](const Simulation<3>& sim) { return smallest_limit(sim.time_step_limits(0)).dt; };
  run_steps<3>(state, scene, automatic_dt_at_rest, static_cast<int>(state.range(2)), [&](const Simulation<3>& sim, double steps_per_build) {
    const auto n = static_cast<double>(sim.particles().owned);
    state.counters["pairs_per_particle"] = static_cast<double>(sim.neighbours().size()) / n;
    state.counters["candidates_per_particle"] = static_cast<double>(sim.neighbours().candidates()) / n;
    state.counters["list_bytes_per_particle"] = static_cast<double>(sim.neighbours().bytes()) / n;
    state.counters["steps_per_build"] = steps_per_build;
  });
}
BENCHMARK(BM_StaticSphere)
    ->ArgsProduct({{0, 1, 2}, {0, 1}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sphst

