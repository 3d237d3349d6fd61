// Each stage of one force evaluation of the static flat interface with surface tension
// (docs/formulation.md §6.1; the speed issue's target configuration: summation density, difference
// normals, Morris' corrected curvature, symmetric pressure, inviscid), on the state after 100
// steps: grid build + reorder, neighbour-list build, density, smoothed colour, difference normal,
// curvature, pressure force and each surface-tension model's acceleration. 2D: the 5000-particle
// scene (dx = 0.01); 3D: the same band in a 0.4 x 1 x 0.4 box at dx = 0.02 (20 000 particles).
// Every stage uses the scene's kernel at hdx 1.5 (hdx_normal = hdx_curvature = hdx).
// items_per_second = neighbour pairs per second for the pair sweeps (a itself included, as the
// list holds it), particles per second for the grid build and the per-particle CSF force. One
// thread's pairs per second are what the speed issue's loop-bound estimate is compared with:
// bench_kernels' W and grad W, and BM_PairStream here (the list read, r_ab and one gathered
// value per pair, no kernel); benchmarks/loop_bound.py makes the comparison.
// Built twice: bench_stages (double) and bench_stages_f32 (float, SPHST_REAL_FLOAT).
// Run: ./build/benchmarks/bench_stages [--benchmark_filter=...]
#include <benchmark/benchmark.h>
#include <omp.h>

#include <string>
#include <vector>

#include "interface/geometry_stages.hpp"
#include "physics/fluid_model_impl.hpp"
#include "run/simulation.hpp"
#include "setup/make_particles.hpp"
#include "target_scene.hpp"

namespace sphst {
namespace {

constexpr const char* kernels[] = {"cubic", "quintic"};
constexpr const char* models[] = {"csf", "singularity_free", "stress"};

// The state is taken after this many steps: on the initial lattice every particle sees the same
// neighbour geometry and any data-dependent branch is predicted perfectly, which a run's
// disordered particles never allow (the density sweep ran twice as fast there as in the step).
constexpr int warm_steps = 100;

// A scene's state after warm_steps steps, its neighbour list and interface fields, ready for any stage.
template <int Dim>
struct StageState {
  SceneConfig scene;
  EvaluationContext context;
  Particles<Dim> p;
  CellGrid<Dim> grid;
  NeighbourList<Dim> neighbours;
  Rates<Dim> rates;

  StageState(const char* kernel, const char* model, int threads)
      : scene(target_scene<Dim>(kernel, model, Dim == 2 ? 0.01 : 0.02)), context(make_evaluation_context(scene)),
        grid(make_domain<Dim>(scene), context.support) {
    omp_set_num_threads(threads);
    Simulation<Dim> sim(scene, make_particles<Dim>(scene));
    for (int step = 0; step < warm_steps; ++step) sim.step(Real(1.649e-4));  // the peer's fixed dt (issue 7)
    p = sim.particles();
    rates = sim.rates();
    ParticleReorderer<Dim>().apply(p, grid.build(p.position));
    neighbours.build(grid, p.position, p.owned);
  }
};

enum class Stage { grid, neighbour_list, density, smoothed_color, difference_normal, curvature, pressure_force, surface_tension };
constexpr const char* stage_names[] = {"grid_build_reorder", "neighbour_list", "density", "smoothed_color",
                                       "difference_normal", "curvature_morris_corrected", "pressure_force",
                                       "surface_tension"};

// One call of a stage on the state (the surface-tension stage: the scene's model).
template <int Dim, class K>
void run_stage(Stage stage, StageState<Dim>& s, const K& kernel, ParticleReorderer<Dim>& reorder) {
  InterfaceFields<Dim>& g = s.rates.interface;
  switch (stage) {
    case Stage::grid: return reorder.apply(s.p, s.grid.build(s.p.position));
    case Stage::neighbour_list: return s.neighbours.build(s.grid, s.p.position, s.p.owned);
    case Stage::density: return fluid_detail::density_summation_sweep<ParticleVolume::mass_over_density>(kernel, s.neighbours, s.p);
    case Stage::smoothed_color: return compute_smoothed_color(s.p, s.neighbours, kernel, g);
    case Stage::difference_normal: return compute_difference_normals(s.p, s.neighbours, kernel, g);
    case Stage::curvature: return compute_curvature<MorrisCorrectedCurvature>(s.p, s.neighbours, kernel, g);
    case Stage::pressure_force: {
      const std::vector<Real> mu(2, Real(0)), c(2, Real(20));
      const fluid_detail::ForceInputs<Dim> in{s.p, s.p.pressure, mu, c, kernel.h(), 0, false};
      return fluid_detail::force_sweep<PressureForm::symmetric, ViscosityModel::none, false>(kernel, s.neighbours, in,
                                                                                            s.rates);
    }
    case Stage::surface_tension: {
      const SurfaceTensionModelEntry<Dim>& model = surface_tension_model<Dim>(s.scene.physics.surface_tension.model);
      const SurfaceTensionInputs<Dim> in{s.p, s.neighbours, g, s.scene, s.context, s.context.sigma};
      if (model.force_pressure) model.force_pressure(in, s.rates.force_pressure);
      return model.add_acceleration(in, s.rates.acceleration);
    }
  }
}

// range(0): stage, range(1): kernel, range(2): threads, range(3): surface-tension model.
template <int Dim>
void BM_Stage(benchmark::State& state) {
  const auto stage = static_cast<Stage>(state.range(0));
  const char* kernel = kernels[state.range(1)];
  const int threads = static_cast<int>(state.range(2));
  const char* model = models[state.range(3)];
  StageState<Dim> s(kernel, model, threads);
  ParticleReorderer<Dim> reorder;
  with_kernel<Dim>(s.scene.kernel, s.scene.h(), [&](const auto& k) {
    for (auto _ : state) run_stage(stage, s, k, reorder);
  });
  const bool per_particle = stage == Stage::grid || (stage == Stage::surface_tension && std::string(model) == "csf");
  const double pairs = static_cast<double>(s.neighbours.size()), particles = static_cast<double>(s.p.owned);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(per_particle ? particles : pairs));
  state.counters["pairs_per_particle"] = pairs / particles;
  state.SetLabel(std::string(stage_names[state.range(0)]) + (stage == Stage::surface_tension ? std::string(" ") + model : "") +
                 " " + kernel + " " + std::to_string(Dim) + "D " + (sizeof(Real) == 4 ? "float" : "double"));
}

// The floor of a pair sweep without a kernel: the list read, r_ab rebuilt from the positions and
// one gathered value (the mass) per pair, summed per particle and stored. range(0): kernel (sets the list), range(1): threads.
template <int Dim>
void BM_PairStream(benchmark::State& state) {
  StageState<Dim> s(kernels[state.range(0)], "csf", static_cast<int>(state.range(1)));
  std::vector<Real> out(s.p.mass.size());
  for (auto _ : state) {
    for_each_owned_particle(s.p.owned, [&](Index a) {
      Real sum = 0;
      s.neighbours.for_each_pair(a, [&](Index b, const Vec<Dim>& r_ab, Real r) {
        sum += s.p.mass[static_cast<std::size_t>(b)] * (r + r_ab[0]);
      });
      out[static_cast<std::size_t>(a)] = sum;
    });
    benchmark::DoNotOptimize(out.data());
  }
  const double pairs = static_cast<double>(s.neighbours.size());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(pairs));
  state.SetLabel(std::string(kernels[state.range(0)]) + " " + std::to_string(Dim) + "D " +
                 (sizeof(Real) == 4 ? "float" : "double"));
}

// Stages 0..6 with the CSF scene; the surface-tension stage for each model.
void stage_args(benchmark::internal::Benchmark* b) {
  for (int threads : {1, 2})
    for (int kernel : {0, 1}) {
      for (int stage = 0; stage <= static_cast<int>(Stage::pressure_force); ++stage) b->Args({stage, kernel, threads, 0});
      for (int model = 0; model < 3; ++model) b->Args({static_cast<int>(Stage::surface_tension), kernel, threads, model});
    }
}

BENCHMARK(BM_Stage<2>)->Apply(stage_args)->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Stage<3>)->Apply(stage_args)->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PairStream<2>)->ArgsProduct({{0, 1}, {1, 2}})->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PairStream<3>)->ArgsProduct({{0, 1}, {1, 2}})->UseRealTime()->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sphst
