// Whole-step cost of the 3D static sphere (verification/cases/sphere_3d/static_sphere.toml: Wendland C2,
// hdx 1.5, 30 particles across, 27 000 particles, Morris viscosity), for each surface-tension
// model, with the Verlet list reused (the scene's default skin) and rebuilt every step (skin 0),
// on 1 and 2 threads, with full and compact pair storage, at the scene's automatic time step at
// rest; and CSF across N (BM_SphereScaling). The counters: benchmarks/step_benchmark.hpp.
// Run: ./build/benchmarks/bench_sphere_3d
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "scene/scene_document.hpp"
#include "step_benchmark.hpp"

namespace sphst {
namespace {

constexpr const char* models[] = {"csf", "stress", "singularity_free"};
constexpr const char* pair_storages[] = {"full", "compact"};

// The static sphere with a surface-tension model, pair storage, skin and particles across (30:
// the scene's own dx).
SceneConfig sphere_scene(const char* model, const char* storage, bool reuse, long across) {
  SceneDocument doc = SceneDocument::load(std::filesystem::path(SPHST_SOURCE_DIR) / "verification/cases/sphere_3d/static_sphere.toml");
  doc.apply_override(std::string("physics.surface_tension={model=\"") + model + "\", sigma=1.0}");
  doc.apply_override(std::string("discretization.pair_storage=\"") + storage + "\"");
  char spacing[64];
  std::snprintf(spacing, sizeof spacing, "discretization.dx=%.17g", 1.0 / static_cast<double>(across));
  doc.apply_override(spacing);
  if (!reuse) doc.apply_override("discretization.skin=0");
  return read_scene_config(doc);
}

Real automatic_dt_at_rest(const Simulation<3>& sim) { return smallest_limit(sim.time_step_limits(0)).dt; }

// range(0): model, range(1): 0 = skin 0 (a rebuild every step), 1 = the default skin,
// range(2): threads, range(3): pair storage (0 full, 1 compact).
void BM_StaticSphere(benchmark::State& state) {
  const char* model = models[state.range(0)];
  const bool reuse = state.range(1) != 0;
  const char* storage = pair_storages[state.range(3)];
  const SceneConfig scene = sphere_scene(model, storage, reuse, 30);
  state.SetLabel(std::string(model) + (reuse ? " skin " + std::to_string(scene.skin) : " skin 0") + " " + storage);
  run_steps<3>(state, scene, automatic_dt_at_rest, static_cast<int>(state.range(2)));
}
BENCHMARK(BM_StaticSphere)
    ->ArgsProduct({{0, 1, 2}, {0, 1}, {1, 2}, {0, 1}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The cost per particle-step across N in 3D: CSF, the default skin, 22, 46 and 100 particles
// across (about 1e4, 1e5 and 1e6 particles). range(0): across, range(1): threads, range(2):
// pair storage.
void BM_SphereScaling(benchmark::State& state) {
  const char* storage = pair_storages[state.range(2)];
  state.SetLabel(std::string("csf skin 0.1 ") + storage);
  run_steps<3>(state, sphere_scene("csf", storage, true, state.range(0)), automatic_dt_at_rest,
               static_cast<int>(state.range(1)));
}
BENCHMARK(BM_SphereScaling)
    ->ArgsProduct({{22, 46, 100}, {1, 2}, {0, 1}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

}  // namespace
}  // namespace sphst

