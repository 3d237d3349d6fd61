// Whole-step cost of the static flat interface with surface tension (docs/formulation.md §6.1; the
// speed issue's target configuration): CSF, summation density, difference normals, Morris'
// corrected curvature, output off, the peer's fixed dt 1.649e-4, cubic or quintic at hdx 1.5,
// 1 and 2 threads; and the same across N (1e4 to 1e6 particles: an even number nx of particles
// across 0.5, so none sits on an interface), where the cost per particle-step should stay flat,
// with dt scaled as the capillary limit, dx^1.5. items_per_second = particle-steps per second;
// the counters us_STAGE are the step's own stage timers, microseconds per step.
// BM_ModelStep: the same step for each registered surface-tension model.
// Run: ./build/benchmarks/bench_static_interface [--benchmark_filter=Scaling]
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "step_benchmark.hpp"
#include "surface_tension/surface_tension.hpp"
#include "target_scene.hpp"

namespace sphst {
namespace {

constexpr const char* kernels[] = {"cubic", "quintic"};

constexpr double peer_dx = 0.01, peer_dt = 1.649e-4;  // the peer's scene and fixed dt (issue 7)

// range(0): kernel, range(1): threads, range(2): 0 = skin 0 (the neighbour list rebuilt every
// step), 1 = the default skin (the Verlet list reused).
void BM_TargetStep(benchmark::State& state) {
  const char* kernel = kernels[state.range(0)];
  SceneConfig scene = target_scene<2>(kernel, "csf", peer_dx);
  if (state.range(2) == 0) scene.skin = 0;
  state.SetLabel(std::string(kernel) + " hdx 1.5 csf skin " + std::to_string(scene.skin));
  run_steps<2>(state, scene, peer_dt, static_cast<int>(state.range(1)));
}
BENCHMARK(BM_TargetStep)->ArgsProduct({{0, 1}, {1, 2}, {0, 1}})->UseRealTime()->Unit(benchmark::kMillisecond);

// range(0): the registered surface-tension model (registry order), range(1): threads; quintic hdx 1.5,
// the same scene and dt for each, so a model's cost against CSF's is a ratio within one run. The
// variational model adds the background pressure 10 sigma/h (docs/formulation.md §4) without which the
// lattice flies apart within 20 steps; it costs one addition per particle.
void BM_ModelStep(benchmark::State& state) {
  const SurfaceTensionModel model{static_cast<int>(state.range(0))};
  const char* name = surface_tension_model<2>(model).name;
  SceneConfig scene = target_scene<2>("quintic", name, peer_dx);
  if (model == SurfaceTensionModel::variational) scene.physics.background_pressure = 10 / scene.h();
  state.SetLabel(std::string("quintic hdx 1.5 ") + name);
  run_steps<2>(state, scene, peer_dt, static_cast<int>(state.range(1)));
}
BENCHMARK(BM_ModelStep)
    ->ArgsProduct({benchmark::CreateDenseRange(0, static_cast<int>(all_surface_tension_models().size()) - 1, 1), {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// range(0): particles wanted (2 nx^2 of them), range(1): threads, range(2): pair storage (0
// full, 1 compact); cubic.
void BM_Scaling(benchmark::State& state) {
  const long nx = 2 * std::lround(std::sqrt(static_cast<double>(state.range(0)) / 8));  // even
  const double dx = 0.5 / static_cast<double>(nx);
  SceneConfig scene = target_scene<2>("cubic", "csf", dx);
  scene.pair_storage = state.range(2) == 0 ? PairStorage::full : PairStorage::compact;
  state.SetLabel(std::string("cubic hdx 1.5 csf ") + (state.range(2) == 0 ? "full" : "compact"));
  run_steps<2>(state, scene, peer_dt * std::pow(dx / peer_dx, 1.5), static_cast<int>(state.range(1)));
}
BENCHMARK(BM_Scaling)
    ->ArgsProduct({{10000, 100000, 1000000}, {1, 2}, {0, 1}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

}  // namespace
}  // namespace sphst
