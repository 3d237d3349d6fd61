// Whole-step cost of the 3D static sphere (scenes/sphere_3d/static_sphere.toml: Wendland C2,
// hdx 1.5, 30 particles across, 27 000 particles, Morris viscosity), for each surface-tension
// model, with the Verlet list reused (the scene's default skin) and rebuilt every step (skin 0),
// on 1 and 2 threads, with full and compact pair storage, at the scene's automatic time step at
// rest. The counters: benchmarks/step_benchmark.hpp.
// Run: ./build/benchmarks/bench_sphere_3d
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "scene/scene_document.hpp"
#include "step_benchmark.hpp"

namespace sphst {
namespace {

constexpr const char* models[] = {"csf", "stress", "singularity_free"};
constexpr const char* pair_storages[] = {"full", "compact"};

// range(0): model, range(1): 0 = skin 0 (a rebuild every step), 1 = the default skin,
// range(2): threads, range(3): pair storage (0 full, 1 compact).
void BM_StaticSphere(benchmark::State& state) {
  const char* model = models[state.range(0)];
  const bool reuse = state.range(1) != 0;
  const char* storage = pair_storages[state.range(3)];
  SceneDocument doc = SceneDocument::load(std::filesystem::path(SPHST_SOURCE_DIR) / "scenes/sphere_3d/static_sphere.toml");
  doc.apply_override(std::string("physics.surface_tension={model=\"") + model + "\", sigma=1.0}");
  doc.apply_override(std::string("discretization.pair_storage=\"") + storage + "\"");
  if (!reuse) doc.apply_override("discretization.skin=0");
  const SceneConfig scene = read_scene_config(doc);
  state.SetLabel(std::string(model) + (reuse ? " skin " + std::to_string(scene.skin) : " skin 0") + " " + storage);
  const auto automatic_dt_at_rest = [](const Simulation<3>& sim) { return smallest_limit(sim.time_step_limits(0)).dt; };
  run_steps<3>(state, scene, automatic_dt_at_rest, static_cast<int>(state.range(2)));
}
BENCHMARK(BM_StaticSphere)
    ->ArgsProduct({{0, 1, 2}, {0, 1}, {1, 2}, {0, 1}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sphst

