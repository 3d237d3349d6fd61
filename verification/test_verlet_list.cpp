// The Verlet list with a skin (neighbours/neighbour_list.hpp, run/simulation.hpp): refreshed
// from its candidates after every particle has moved by less than half the skin, it holds
// exactly the brute-force pairs within the support, periodic images included; in a run it holds
// them at every step, rebuilding when a particle is fast enough to need it and only then; runs
// on 1 and 2 threads are bitwise the same; a skin of 0 rebuilds at every evaluation. The kernel
// table (NeighbourList::tabulate) changes no bit of any rate, and neither does the compact pair
// storage (PairStorage::compact), which holds the same pairs.
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "flow_test_support.hpp"
#include "neighbours/cell_grid.hpp"
#include "neighbours/neighbour_list.hpp"
#include "run/stage_timers.hpp"
#include "setup/make_particles.hpp"
#include "setup/scene_domain.hpp"

namespace sphst {
namespace {

// The list's pairs of query a against the brute force's: the same neighbours, r and r_ab to
// round-off of the coordinates (the list adds the stencil's shift, the brute force rounds the
// minimum image), and no pair twice. Pairs within 1e-12 of the support may fall either way.
// The brute force (cell_grid.hpp) runs over the particles x[0 .. candidates-1].
template <int Dim>
void expect_pairs_of(Index a, const NeighbourList<Dim>& list, std::span<const Vec<Dim>> x, Index candidates,
                     const Domain<Dim>& domain, Real support) {
  std::map<Index, Real> expected;
  for_each_neighbour_brute_force<Dim>(a, x.first(static_cast<std::size_t>(candidates)), domain, support,
                                      [&](Index b, const Vec<Dim>&, Real r2) { expected[b] = std::sqrt(r2); });
  std::map<Index, Real> listed;
  list.for_each_pair(a, [&](Index b, const Vec<Dim>& r_ab, Real r) {
    ASSERT_TRUE(listed.emplace(b, r).second) << "pair (" << a << ", " << b << ") listed twice";
    const Vec<Dim> exact = domain.minimum_image(x[static_cast<std::size_t>(a)] - x[static_cast<std::size_t>(b)]);
    ASSERT_NEAR((r_ab - exact).norm(), 0, 1e-12 * domain.length(0)) << a << ", " << b;
    ASSERT_NEAR(r, r_ab.norm(), 1e-15 * support);
  });
  for (auto it = expected.begin(); it != expected.end();) {
    const auto found = listed.find(it->first);
    if (found == listed.end()) {
      ASSERT_GT(it->second, support * (1 - 1e-12)) << "neighbour " << it->first << " of " << a << " missing at r = " << it->second;
      it = expected.erase(it);
      continue;
    }
    ASSERT_NEAR(found->second, it->second, 1e-12 * support);
    listed.erase(found);
    it = expected.erase(it);
  }
  for (const auto& [b, r] : listed) ASSERT_GT(r, support * (1 - 1e-12)) << "pair (" << a << ", " << b << ") beyond the support";
}

// Random particles in a box (periodic or open) sorted by a grid of reach 1.25 x support; every
// particle then moves by up to just under half the skin in a random direction, without being
// wrapped (some leave the periodic box, as between a run's rebuilds); the refreshed list is the
// brute force's, on 1 and 2 threads, in either pair storage.
template <int Dim>
void check_refresh_after_moves(bool periodic, unsigned seed, PairStorage storage) {
  const Real L = 1, support = 0.16, reach = 1.25 * support, skin = reach - support;
  Domain<Dim> domain;
  for (int k = 0; k < Dim; ++k) {
    domain.min[k] = 0;
    domain.max[k] = L;
    domain.periodic[k] = periodic;
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<Real> u(0, 1);
  std::vector<Vec<Dim>> x(Dim == 2 ? 900 : 3000);
  for (auto& xi : x)
    for (int k = 0; k < Dim; ++k) xi[k] = L * u(rng);
  CellGrid<Dim> grid(domain, reach);
  const auto order = grid.build(x);
  std::vector<Vec<Dim>> sorted(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) sorted[i] = x[static_cast<std::size_t>(order[i])];
  const Index n = static_cast<Index>(sorted.size());
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    std::vector<Vec<Dim>> moved = sorted;
    NeighbourList<Dim> list(storage);
    list.build(grid, moved, n, nullptr, support);
    ASSERT_TRUE(list.keeps_candidates());
    ASSERT_GE(list.candidates(), list.size());
    for (auto& xi : moved) {
      Vec<Dim> d;
      for (int k = 0; k < Dim; ++k) d[k] = 2 * u(rng) - 1;
      xi += (0.5 * skin * (1 - 1e-6) * u(rng) / d.norm()) * d;
    }
    list.refresh();
    for (Index a = 0; a < n; ++a) expect_pairs_of<Dim>(a, list, moved, n, domain, support);
  }
  omp_set_num_threads(1);
}

TEST(VerletList, RefreshAfterMovesWithinHalfTheSkinHoldsEveryPair2D) {
  for (PairStorage storage : {PairStorage::full, PairStorage::compact}) {
    check_refresh_after_moves<2>(true, 1, storage);
    check_refresh_after_moves<2>(false, 2, storage);
  }
}

TEST(VerletList, RefreshAfterMovesWithinHalfTheSkinHoldsEveryPair3D) {
  for (PairStorage storage : {PairStorage::full, PairStorage::compact}) {
    check_refresh_after_moves<3>(true, 3, storage);
    check_refresh_after_moves<3>(false, 4, storage);
  }
}

// Two particles without a skin, in either storage: every pair listed, no candidates, refresh()
// refused; only the full storage keeps a kernel table.
TEST(VerletList, RefreshWithoutASkinIsRefusedAndOnlyFullStorageKeepsATable) {
  Domain<2> domain;
  domain.max = Vec<2>(1, 1);
  CellGrid<2> grid(domain, 0.2);
  std::vector<Vec<2>> x = {Vec<2>(0.1, 0.1), Vec<2>(0.2, 0.1)};
  grid.build(x);
  const Kernel<QuinticSpline, 2> kernel(0.2 / 3);
  for (PairStorage storage : {PairStorage::full, PairStorage::compact}) {
    NeighbourList<2> list(storage);
    list.build(grid, x, 2);
    EXPECT_EQ(list.size(), 4);  // (0, 0), (0, 1), (1, 0), (1, 1)
    EXPECT_FALSE(list.keeps_candidates());
    EXPECT_THROW(list.refresh(), std::logic_error);
    list.tabulate(kernel);
    EXPECT_EQ(list.tabulated(kernel), storage == PairStorage::full);
  }
}

// A two-phase periodic box with random velocities of speed 1 (Mach 0.1), and one particle 30 x
// faster: it crosses half the skin every few steps and forces rebuilds.
SceneConfig stirred_box(Real skin) {
  SceneConfig scene = test::box_scene(2, 0.5, 0.02, KernelType::quintic, 1.3, true);
  scene.regions = {test::band_region(0.125, 0.375)};
  scene.initial_velocity = {InitialVelocityConfig::Type::random, 1.0, 7};
  scene.skin = skin;
  return scene;
}

Particles<2> with_a_fast_particle(Particles<2> p) {
  p.velocity[17] = Vec<2>(30.0, 12.0);
  return p;
}

TEST(VerletList, HoldsEveryPairAtEveryStepOfARunAndRebuildsOnlyWhenNeeded) {
  for (bool fast : {false, true}) {
    SceneConfig scene = stirred_box(0.1);
    scene.pair_storage = fast ? PairStorage::compact : PairStorage::full;
    Particles<2> p = make_particles<2>(scene);
    if (fast) p = with_a_fast_particle(std::move(p));
    Simulation<2> sim(scene, std::move(p));
    const Domain<2> domain = make_domain<2>(scene);
    const Real dt = 2e-4;
    const int steps = 60;
    for (int step = 0; step < steps; ++step) {
      sim.step(dt);
      const auto& particles = sim.particles();
      for (Index a = 0; a < particles.owned; ++a)
        expect_pairs_of<2>(a, sim.neighbours(), particles.position, particles.owned, domain, sim.model().support());
      if (HasFatalFailure()) return;
    }
    // The slow particles move about 2e-4 per step against a half skin of 0.1 x 3 x 1.3 x 0.02 / 2
    // = 3.9e-3: about 20 steps per build. The fast one moves 6.5e-3 per step: a build every step.
    const Index builds = sim.neighbour_builds();
    if (fast) EXPECT_GE(builds, steps) << "the fast particle crosses half the skin every step";
    else EXPECT_LT(builds, steps / 5) << "the list is reused";
    EXPECT_GE(builds, 2);
  }
}

TEST(VerletList, SkinZeroRebuildsAtEveryEvaluation) {
  for (IntegratorType integrator : {IntegratorType::verlet, IntegratorType::pec}) {
    SceneConfig scene = stirred_box(0);
    scene.time.integrator = integrator;
    Simulation<2> sim(scene, make_particles<2>(scene));
    const int steps = 5;
    for (int step = 0; step < steps; ++step) sim.step(1e-4);
    const int evaluations_per_step = integrator == IntegratorType::verlet ? 1 : 2;
    EXPECT_EQ(sim.neighbour_builds(), 1 + evaluations_per_step * steps);
    EXPECT_FALSE(sim.neighbours().keeps_candidates());
  }
}

// Positions and velocities after 60 steps with list reuse and the rebuilds it needs (about one
// in 20 steps), on 1 and 2 threads: bitwise the same.
TEST(VerletList, RunIsBitwiseTheSameOnOneAndTwoThreads) {
  std::vector<Particles<2>> results;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    Simulation<2> sim(stirred_box(0.1), make_particles<2>(stirred_box(0.1)));
    for (int step = 0; step < 60; ++step) sim.step(2e-4);
    EXPECT_GE(sim.neighbour_builds(), 2) << "a rebuild within the run";
    results.push_back(sim.particles());
  }
  omp_set_num_threads(1);
  ASSERT_EQ(results[0].owned, results[1].owned);
  for (Index a = 0; a < results[0].owned; ++a) {
    const auto s = static_cast<std::size_t>(a);
    ASSERT_EQ(results[0].id[s], results[1].id[s]);
    for (int k = 0; k < 2; ++k) {
      ASSERT_EQ(results[0].position[s][k], results[1].position[s][k]) << a;
      ASSERT_EQ(results[0].velocity[s][k], results[1].velocity[s][k]) << a;
    }
  }
}

// The stirred box with every flow sweep switched on (Morris viscosity, continuity density, XSPH,
// the thermal energy) and a surface-tension model, all stages at the flow's h.
SceneConfig every_sweep_box(SurfaceTensionModel st, Real skin) {
  SceneConfig scene = stirred_box(skin);
  scene.phases = {{"light", 1.0, 10.0, 0.01}, {"heavy", 2.0, 10.0, 0.02}};
  scene.physics.viscosity = ViscosityModel::morris;
  scene.physics.density = DensityForm::continuity;
  scene.physics.xsph = 0.3;
  scene.physics.thermal_energy = true;
  scene.physics.surface_tension = {st, 1.0, false};
  scene.interface.hdx_normal = scene.interface.hdx_curvature = scene.hdx;
  return scene;
}

template <class T>
void expect_bitwise_equal(const std::vector<T>& a, const std::vector<T>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_TRUE(a[i] == b[i]) << what << " differs at particle " << i;
}

// The compact storage lists the same pairs in the same order with bitwise the same r (it
// recomputes r from the same r_ab) and keeps no kernel table: a run with every flow sweep and
// each surface-tension model is bitwise the run with full storage, with the Verlet list (and its
// rebuilds, forced by a fast particle) and without a skin, on 2 threads.
TEST(CompactPairStorage, RunIsBitwiseTheRunWithFullStorage) {
  omp_set_num_threads(2);
  for (SurfaceTensionModel st : {SurfaceTensionModel::csf, SurfaceTensionModel::stress, SurfaceTensionModel::singularity_free})
    for (Real skin : {0.0, 0.1}) {
      std::vector<Particles<2>> results;
      for (PairStorage storage : {PairStorage::full, PairStorage::compact}) {
        SceneConfig scene = every_sweep_box(st, skin);
        scene.pair_storage = storage;
        Simulation<2> sim(scene, with_a_fast_particle(make_particles<2>(scene)));
        for (int step = 0; step < 20; ++step) sim.step(1e-4);
        EXPECT_GE(sim.neighbour_builds(), 2);
        EXPECT_EQ(sim.neighbours().storage(), storage);
        results.push_back(sim.particles());
      }
      expect_bitwise_equal(results[0].id, results[1].id, "id");
      expect_bitwise_equal(results[0].position, results[1].position, "position");
      expect_bitwise_equal(results[0].velocity, results[1].velocity, "velocity");
      expect_bitwise_equal(results[0].density, results[1].density, "density");
    }
  omp_set_num_threads(1);
}

// Every rate and interface field of an evaluation that reads W and grad W from the kernel table
// is bitwise that of one that evaluates the kernel, for each surface-tension model with Morris
// viscosity, continuity density, XSPH and the thermal energy switched on (every flow sweep),
// on a moved state (after steps with list reuse). A table of another h is not used.
TEST(KernelTable, EvaluationIsBitwiseTheSameWithAndWithoutTheTable) {
  for (SurfaceTensionModel st : {SurfaceTensionModel::csf, SurfaceTensionModel::stress, SurfaceTensionModel::singularity_free}) {
    const SceneConfig scene = every_sweep_box(st, 0.1);
    Simulation<2> sim(scene, make_particles<2>(scene));
    for (int step = 0; step < 5; ++step) sim.step(1e-4);
    const FluidModel<2> model(scene);
    Particles<2> p = sim.particles();
    CellGrid<2> grid(make_domain<2>(scene), model.support());
    for (auto& x : p.position) x = grid.domain().wrap(x);
    ParticleReorderer<2>().apply(p, grid.build(std::span<const Vec<2>>(p.position)));
    NeighbourList<2> list;
    list.build(grid, p.position, p.owned);
    Particles<2> plain_p = p, table_p = p;
    Rates<2> plain, table;
    model.allocate(plain_p, plain);
    model.allocate(table_p, table);
    StageTimers timers;
    const Kernel<QuinticSpline, 2> kernel(scene.h());
    list.tabulate(Kernel<QuinticSpline, 2>(1.01 * scene.h()));
    EXPECT_FALSE(list.tabulated(kernel)) << "a table of another h";
    model.evaluate(plain_p, list, plain, timers);
    list.tabulate(kernel);
    ASSERT_TRUE(list.tabulated(kernel));
    model.evaluate(table_p, list, table, timers);
    expect_bitwise_equal(plain_p.density, table_p.density, "density");
    expect_bitwise_equal(plain.acceleration, table.acceleration, "acceleration");
    expect_bitwise_equal(plain.density_rate, table.density_rate, "density rate");
    expect_bitwise_equal(plain.xsph_velocity, table.xsph_velocity, "XSPH velocity");
    expect_bitwise_equal(plain.energy_rate, table.energy_rate, "energy rate");
    expect_bitwise_equal(plain.force_pressure, table.force_pressure, "p*");
    expect_bitwise_equal(plain.interface.color_smoothed, table.interface.color_smoothed, "smoothed colour");
    expect_bitwise_equal(plain.interface.normal, table.interface.normal, "normal");
    expect_bitwise_equal(plain.interface.kappa, table.interface.kappa, "curvature");
    Real largest = 0;
    for (const Vec<2>& acc : table.acceleration) largest = std::max(largest, acc.norm());
    EXPECT_GT(largest, 0);
  }
}

}  // namespace
}  // namespace sphst
