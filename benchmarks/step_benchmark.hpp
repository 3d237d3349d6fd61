#pragma once
// The timed loop of the whole-step benchmarks: a simulation of `scene` on `threads` threads,
// one warm step (every buffer at its size), then one step of dt per iteration; `dt` is a number
// or a function of the simulation at its start (e.g. its automatic step).
// items_per_second = particle-steps per second; the counters us_STAGE are the step's own stage
// timers (run/stage_timers.hpp) in microseconds per step; the fluid's neighbour list is
// described by pairs and candidates per particle, its bytes (NeighbourList::bytes) per
// particle and per pair, and the timed steps per list build.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <map>
#include <string>
#include <type_traits>

#include "run/simulation.hpp"
#include "setup/make_particles.hpp"

namespace sphst {

template <int Dim, class Dt>
void run_steps(benchmark::State& state, const SceneConfig& scene, const Dt& dt_of, int threads) {
  omp_set_num_threads(threads);
  Simulation<Dim> sim(scene, make_particles<Dim>(scene));
  Real dt = 0;
  if constexpr (std::is_invocable_v<const Dt&, const Simulation<Dim>&>) dt = dt_of(sim);
  else dt = dt_of;
  sim.step(dt);
  const std::map<std::string, double> before = sim.timers().seconds();
  const Index builds_before = sim.neighbour_builds();
  for (auto _ : state) sim.step(dt);
  state.SetItemsProcessed(state.iterations() * sim.particles().owned);
  state.counters["particles"] = static_cast<double>(sim.particles().owned);
  for (const auto& [stage, seconds] : sim.timers().seconds())
    state.counters["us_" + stage] = (seconds - before.at(stage)) * 1e6 / static_cast<double>(state.iterations());
  const auto n = static_cast<double>(sim.particles().owned);
  const auto& list = sim.neighbours();
  state.counters["pairs_per_particle"] = static_cast<double>(list.size()) / n;
  state.counters["candidates_per_particle"] = static_cast<double>(list.candidates()) / n;
  state.counters["list_bytes_per_particle"] = static_cast<double>(list.bytes()) / n;
  state.counters["list_bytes_per_pair"] = static_cast<double>(list.bytes()) / static_cast<double>(list.size());
  state.counters["steps_per_build"] = static_cast<double>(state.iterations()) /
                                      static_cast<double>(std::max<Index>(1, sim.neighbour_builds() - builds_before));
}

}  // namespace sphst
