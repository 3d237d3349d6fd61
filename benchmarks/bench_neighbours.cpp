// Neighbour search speed: grid build (bin + counting sort + reorder of every particle array)
// and a gather sweep over all neighbour pairs, 2D and 3D, 1 and 2 threads.
// items_processed = particles; the counter "pairs_per_second" counts visited pairs (r < support).
// Run: ./build/benchmarks/bench_neighbours [--benchmark_filter=...]
#include <benchmark/benchmark.h>
#include <omp.h>

#include <random>

#include "neighbours/cell_grid.hpp"
#include "particles/particles.hpp"

namespace sphst {
namespace {

constexpr Real dx = 0.01;
constexpr Real support = 3 * 1.5 * dx;  // quintic, hdx 1.5 (68 neighbours in 2D, 388 in 3D)

// A jittered lattice filling a periodic cube with side n dx, in random storage order.
template <int Dim>
Particles<Dim> jittered_lattice(int n_side, Domain<Dim>& domain) {
  domain.min = Vec<Dim>::Zero();
  domain.max = Vec<Dim>::Constant(n_side * dx);
  domain.periodic.fill(true);
  Index n = 1;
  for (int k = 0; k < Dim; ++k) n *= n_side;
  Particles<Dim> p;
  p.resize(n);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<Real> jitter(-0.1 * dx, 0.1 * dx);
  for (Index i = 0; i < n; ++i) {
    Index rest = i;
    for (int k = 0; k < Dim; ++k) {
      p.position[static_cast<std::size_t>(i)][k] = (static_cast<Real>(rest % n_side) + 0.5) * dx + jitter(rng);
      rest /= n_side;
    }
    p.position[static_cast<std::size_t>(i)] = domain.wrap(p.position[static_cast<std::size_t>(i)]);
    p.id[static_cast<std::size_t>(i)] = i;
  }
  std::vector<Index> shuffle(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) shuffle[static_cast<std::size_t>(i)] = i;
  std::shuffle(shuffle.begin(), shuffle.end(), rng);
  ParticleReorderer<Dim>().apply(p, shuffle);
  return p;
}

template <int Dim>
void BM_GridBuildAndReorder(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  Domain<Dim> domain;
  Particles<Dim> p = jittered_lattice<Dim>(static_cast<int>(state.range(0)), domain);
  CellGrid<Dim> grid(domain, support);
  ParticleReorderer<Dim> reorder;
  for (auto _ : state) {
    reorder.apply(p, grid.build(p.position));
    benchmark::DoNotOptimize(p.position.data());
  }
  state.SetItemsProcessed(state.iterations() * p.size());
}

template <int Dim>
void BM_NeighbourSweep(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  Domain<Dim> domain;
  Particles<Dim> p = jittered_lattice<Dim>(static_cast<int>(state.range(0)), domain);
  CellGrid<Dim> grid(domain, support);
  ParticleReorderer<Dim>().apply(p, grid.build(p.position));
  std::vector<Real> out(static_cast<std::size_t>(p.size()));
  Index pairs = 0;
  for (auto _ : state) {
    pairs = 0;
#pragma omp parallel for schedule(static) reduction(+ : pairs)
    for (Index a = 0; a < p.owned; ++a) {
      Real sum = 0;
      Index count = 0;
      grid.for_each_neighbour(a, p.position, [&](Index, const Vec<Dim>&, Real r2) {
        sum += r2;
        ++count;
      });
      out[static_cast<std::size_t>(a)] = sum;
      pairs += count;
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * p.size());
  state.counters["neighbours_per_particle"] = static_cast<double>(pairs) / static_cast<double>(p.size());
  state.counters["pairs_per_second"] =
      benchmark::Counter(static_cast<double>(pairs) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// 2D: 200 x 200 = 40 000 particles; 3D: 40^3 = 64 000 particles. Second argument: threads.
BENCHMARK(BM_GridBuildAndReorder<2>)->Args({200, 1})->Args({200, 2})->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GridBuildAndReorder<3>)->Args({40, 1})->Args({40, 2})->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NeighbourSweep<2>)->Args({200, 1})->Args({200, 2})->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NeighbourSweep<3>)->Args({40, 1})->Args({40, 2})->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sphst
