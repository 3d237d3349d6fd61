// Cost of one time step of the static flat interface scene (docs/formulation.md §6.1, 5000
// particles, quintic hdx 1.5) with each flow term switched on or off, at 1 and 2 threads:
// a term that is off costs nothing. items_per_second = particle-steps per second.
// Run: ./build/benchmarks/bench_step
#include <benchmark/benchmark.h>
#include <omp.h>

#include "run/simulation.hpp"
#include "scene/scene_document.hpp"
#include "setup/make_particles.hpp"

namespace sphst {
namespace {

const std::vector<std::pair<const char*, std::vector<std::string>>> variants = {
    {"inviscid_summation_verlet", {}},
    {"morris_viscosity", {"physics.viscosity=\"morris\"", "phase.0.mu=0.05", "phase.1.mu=0.05"}},
    {"artificial_viscosity", {"physics.viscosity=\"artificial\"", "physics.artificial_alpha=0.05"}},
    {"continuity_density", {"physics.density=\"continuity\""}},
    {"xsph", {"physics.xsph=0.5"}},
    {"thermal_energy", {"physics.thermal_energy=true"}},
    {"pec_integrator", {"time.integrator=\"pec\""}},
};

void BM_Step(benchmark::State& state) {
  const auto& [name, overrides] = variants[static_cast<std::size_t>(state.range(0))];
  omp_set_num_threads(static_cast<int>(state.range(1)));
  SceneDocument doc = SceneDocument::load(std::filesystem::path(SPHST_SOURCE_DIR) / "verification/cases/static_interface/static_flat_interface.toml");
  for (const auto& o : overrides) doc.apply_override(o);
  const SceneConfig scene = read_scene_config(doc);
  Simulation<2> sim(scene, make_particles<2>(scene));
  const Real dt = 1.649e-4;  // the fixed dt of the peer comparison (issue 7)
  for (auto _ : state) sim.step(dt);
  state.SetLabel(name);
  state.SetItemsProcessed(state.iterations() * sim.particles().size());
}

BENCHMARK(BM_Step)
    ->ArgsProduct({benchmark::CreateDenseRange(0, static_cast<int>(variants.size()) - 1, 1), {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sphst
