// Kernel evaluation speed: W(r) and grad W(r_ab, r) of every kernel, 2D and 3D, over 4096 pair
// vectors uniformly distributed inside the support (as the pairs a sweep keeps) with r known (as
// the neighbour list gives it), one thread. Built in double and in float (bench_kernels_f32).
// items_per_second = kernel evaluations per second: a floor for a pair loop's cost, against
// which the sweeps' pairs per second are read (the speed issue's loop-bound estimate).
// Run: ./build/benchmarks/bench_kernels
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "kernels/kernel.hpp"
#include "kernels/kernel_type.hpp"

namespace sphst {
namespace {

constexpr Real h = 0.015;  // hdx 1.5 at dx = 0.01
constexpr std::size_t pairs = 4096;

template <int Dim>
std::vector<Vec<Dim>> pair_vectors(Real support) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<Real> u(-support, support);
  std::vector<Vec<Dim>> r(pairs);
  for (auto& v : r)
    do
      for (int k = 0; k < Dim; ++k) v[k] = u(rng);
    while (v.norm() >= support || v.norm() == 0);
  return r;
}

// range(0): kernel (index into all_kernel_types).
template <int Dim>
void BM_KernelValue(benchmark::State& state) {
  const KernelType type = all_kernel_types[static_cast<std::size_t>(state.range(0))];
  with_kernel<Dim>(type, h, [&](const auto& kernel) {
    const auto r_ab = pair_vectors<Dim>(kernel.support());
    std::vector<Real> r(pairs);
    for (std::size_t i = 0; i < pairs; ++i) r[i] = r_ab[i].norm();
    for (auto _ : state) {
      Real sum = 0;
      for (Real x : r) sum += kernel.W(x);
      benchmark::DoNotOptimize(sum);
    }
  });
  state.SetLabel(std::string(kernel_name(type)) + " " + std::to_string(Dim) + "D");
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(pairs));
}

template <int Dim>
void BM_KernelGradient(benchmark::State& state) {
  const KernelType type = all_kernel_types[static_cast<std::size_t>(state.range(0))];
  with_kernel<Dim>(type, h, [&](const auto& kernel) {
    const auto r_ab = pair_vectors<Dim>(kernel.support());
    std::vector<Real> r(pairs);  // as the neighbour list carries it: no square root per call
    for (std::size_t i = 0; i < pairs; ++i) r[i] = r_ab[i].norm();
    for (auto _ : state) {
      Vec<Dim> sum = Vec<Dim>::Zero();
      for (std::size_t i = 0; i < pairs; ++i) sum += kernel.grad(r_ab[i], r[i]);
      benchmark::DoNotOptimize(sum);
    }
  });
  state.SetLabel(std::string(kernel_name(type)) + " " + std::to_string(Dim) + "D");
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(pairs));
}

const auto kernel_indices = benchmark::CreateDenseRange(0, static_cast<int>(all_kernel_types.size()) - 1, 1);
BENCHMARK(BM_KernelValue<2>)->ArgsProduct({kernel_indices});
BENCHMARK(BM_KernelValue<3>)->ArgsProduct({kernel_indices});
BENCHMARK(BM_KernelGradient<2>)->ArgsProduct({kernel_indices});
BENCHMARK(BM_KernelGradient<3>)->ArgsProduct({kernel_indices});

}  // namespace
}  // namespace sphst
