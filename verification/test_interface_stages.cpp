// The interface-geometry stages as code: the cell-grid path against a brute-force neighbour
// path that visits each stage's own support only (so the shared grid, built for the largest
// support, and the per-stage rejection by W = F = 0 beyond a kernel's support are checked
// together), independence of the thread count, refusal of a grid smaller than a stage's support,
// the dispatch from a SceneConfig, the units of reliable_eps, and geometry.csv.
#include <gtest/gtest.h>
#include <omp.h>
#include <unistd.h>

#include <bit>
#include <cstring>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "interface/geometry_csv.hpp"
#include "interface/geometry_stages.hpp"
#include "interface/interface_geometry.hpp"
#include "interface_test_support.hpp"
#include "kernels/kernel.hpp"
#include "exact_interfaces.hpp"
#include "particle_arrangements.hpp"

namespace sphst {
namespace {

using test::gamma;

const study::ArrangementSpec jittered{study::Arrangement::jittered, 0.2, 7};

// Stage by stage, the same inputs through CellGrid<2> (support of both stages) and through
// BruteForceNeighbours with the stage's own support: the pair terms are bitwise the same (the
// same pair vectors, neighbours/cell_grid.hpp; pairs beyond a kernel's support add exact zeros),
// so the sums differ only by their order, by at most 2 gamma_N sum |terms| (N the neighbours in
// the stage's support). The sums of absolute terms are bounded with S_a = sum V W and
// G_a = sum V |grad W|: c~: S_a; raw n: G_a; difference n: G_a max|c~_b - c~_a|; the curvature
// numerators: 2 G_a (|n^_b - n^_a| <= 2; simple: G_a); Morris' f_a: S_a; Adami's moment: s G_a
// (|r_ab| < s, the support). A quotient q = -D / f moves by at most (|dD| + |q| |df|) / |f|.
template <class K>
void check_stages_against_brute_force(const K& kn, const K& kc, NormalForm form) {
  const auto shape = study::centred_ball<2>();
  Particles<2> p = study::arrange_particles(*shape, 1.0 / 40, jittered);
  CellGrid<2> grid(shape->domain(), std::max(kn.support(), kc.support()));
  ParticleReorderer<2>().apply(p, grid.build(p.position));
  const test::BruteForceNeighbours<2> own_n{shape->domain(), kn.support()}, own_c{shape->domain(), kc.support()};
  const test::KernelSums sn = test::kernel_sums(p, own_n, kn), sc = test::kernel_sums(p, own_c, kc);

  InterfaceFields<2> fast, slow;
  compute_interface_normals(p, grid, kn, form, 0.01, fast);
  slow = fast;
  compute_smoothed_color(p, own_n, kn, slow);
  Real c_spread = 0;
  for (Index a = 0; a < p.owned; ++a) c_spread = std::max(c_spread, fast.color_smoothed[static_cast<std::size_t>(a)]);
  Index reliable = 0;
  for (Index a = 0; a < p.owned; ++a) {
    const auto s = static_cast<std::size_t>(a);
    EXPECT_NEAR(slow.color_smoothed[s], fast.color_smoothed[s], 2 * gamma(sn.count[s]) * sn.s[s]);
    reliable += fast.reliable[s];
  }
  EXPECT_GT(reliable, 0);
  slow = fast;
  if (form == NormalForm::raw) compute_raw_normals(p, own_n, kn, slow);
  else compute_difference_normals(p, own_n, kn, slow);
  for (Index a = 0; a < p.owned; ++a) {
    const auto s = static_cast<std::size_t>(a);
    const Real terms = sn.g[s] * (form == NormalForm::raw ? 1 : c_spread);
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(slow.normal[s][k], fast.normal[s][k], 2 * gamma(sn.count[s]) * terms);
  }

  for (CurvatureForm curvature : {CurvatureForm::simple, CurvatureForm::difference, CurvatureForm::morris_corrected,
                                  CurvatureForm::adami2010}) {
    SCOPED_TRACE("curvature form " + std::to_string(static_cast<int>(curvature)));
    with_curvature_form(curvature, [&]<class Form>() {
      compute_curvature<Form>(p, grid, kc, fast);
      slow = fast;
      compute_curvature<Form>(p, own_c, kc, slow);
    });
    for (Index a = 0; a < p.owned; ++a) {
      const auto s = static_cast<std::size_t>(a);
      if (!fast.reliable[s]) {
        EXPECT_EQ(slow.kappa[s], 0);
        continue;
      }
      // The denominators of the two quotient forms, summed here over the reliable pairs.
      Real f = 0, moment = 0;
      own_c.for_each_neighbour(a, std::span<const Vec<2>>(p.position), [&](Index b, const Vec<2>& r_ab, Real r2) {
        const auto sb = static_cast<std::size_t>(b);
        if (!fast.reliable[sb]) return;
        const Real r = std::sqrt(r2);
        f += fast.volume[sb] * kc.W(r);
        moment += fast.volume[sb] * r_ab.dot(kc.grad(r_ab, r));
      });
      const Real sum_error = 2 * gamma(sc.count[s]);
      const Real dD = sum_error * (curvature == CurvatureForm::simple ? 1 : 2) * sc.g[s];
      const Real kappa = std::abs(fast.kappa[s]);
      Real tol = dD;
      if (curvature == CurvatureForm::morris_corrected) tol = (dD + kappa * sum_error * sc.s[s]) / f;
      if (curvature == CurvatureForm::adami2010) tol = (2 * dD + kappa * sum_error * kc.support() * sc.g[s]) / std::abs(moment);
      EXPECT_NEAR(slow.kappa[s], fast.kappa[s], tol);
    }
  }
}

TEST(InterfaceStages, CellGridMatchesBruteForceOverEachStagesOwnSupport) {
  const Real dx = 1.0 / 40;
  for (NormalForm form : {NormalForm::raw, NormalForm::difference}) {
    check_stages_against_brute_force(Kernel<QuinticSpline, 2>(1.0 * dx), Kernel<QuinticSpline, 2>(1.6 * dx), form);
    check_stages_against_brute_force(Kernel<CubicSpline, 2>(1.7 * dx), Kernel<CubicSpline, 2>(1.2 * dx), form);
  }
}

template <class T>
bool bitwise_equal(const std::vector<T>& x, const std::vector<T>& y) {
  if (x.size() != y.size()) return false;
  return std::memcmp(x.data(), y.data(), x.size() * sizeof(T)) == 0;
}

// A gather writes only its own particle and sums its neighbours in the grid's order, whatever
// the thread that runs it: the fields are bitwise the same for 1 and 2 threads.
TEST(InterfaceStages, ResultsDoNotDependOnTheThreadCount) {
  const auto shape = study::centred_ball<2>();
  Particles<2> p = study::arrange_particles(*shape, 1.0 / 80, jittered);
  const Kernel<QuinticSpline, 2> kn(1.5 / 80), kc(2.0 / 80);
  CellGrid<2> grid(shape->domain(), kc.support());
  ParticleReorderer<2>().apply(p, grid.build(p.position));
  InterfaceConfig config;
  config.curvature = CurvatureForm::adami2010;
  const int threads = omp_get_max_threads();
  InterfaceFields<2> one, two;
  omp_set_num_threads(1);
  compute_interface_geometry(p, grid, kn, kc, config, one);
  omp_set_num_threads(2);
  compute_interface_geometry(p, grid, kn, kc, config, two);
  omp_set_num_threads(threads);
  EXPECT_TRUE(bitwise_equal(one.color_smoothed, two.color_smoothed));
  EXPECT_TRUE(bitwise_equal(one.normal, two.normal));
  EXPECT_TRUE(bitwise_equal(one.unit_normal, two.unit_normal));
  EXPECT_TRUE(bitwise_equal(one.reliable, two.reliable));
  EXPECT_TRUE(bitwise_equal(one.kappa, two.kappa));
}

TEST(InterfaceStages, AGridSmallerThanAStagesSupportIsRefused) {
  const auto shape = study::centred_ball<2>();
  Particles<2> p = study::arrange_particles(*shape, 1.0 / 40, {study::Arrangement::lattice});
  const Kernel<CubicSpline, 2> kn(1.0 / 40), kc(1.5 / 40);
  CellGrid<2> grid(shape->domain(), kn.support());
  ParticleReorderer<2>().apply(p, grid.build(p.position));
  InterfaceFields<2> g;
  compute_interface_normals(p, grid, kn, NormalForm::difference, 0.01, g);
  EXPECT_THROW(compute_curvature<MorrisCorrectedCurvature>(p, grid, kc, g), std::invalid_argument);
}

// A scene with every interface key set away from its default: the SceneConfig entry point gives
// bitwise the fields of the templated pipeline with the kernels it names, the stages' h are
// hdx_normal dx and hdx_curvature dx (not hdx dx), and reliable_eps is in units of 1 / h_normal.
TEST(InterfaceScene, SceneEntryPointDispatchesTheScenesChoices) {
  const auto shape = study::centred_ball<2>();
  SceneConfig scene;
  scene.dim = 2;
  scene.dx = 1.0 / 50;
  scene.kernel = KernelType::cubic;
  scene.hdx = 1.0;
  scene.interface.normal = NormalForm::raw;
  scene.interface.curvature = CurvatureForm::adami2010;
  scene.interface.reliable_eps = 0.05;
  scene.interface.hdx_normal = 1.3;
  scene.interface.hdx_curvature = 1.8;
  const Kernel<CubicSpline, 2> kn(1.3 * scene.dx), kc(1.8 * scene.dx);
  const EvaluationContext context = make_evaluation_context(scene);
  EXPECT_EQ(context.normal.h, kn.h());
  EXPECT_EQ(context.curvature.h, kc.h());
  EXPECT_EQ(context.interface_support, kc.support());

  Particles<2> p = study::arrange_particles(*shape, scene.dx, jittered);
  CellGrid<2> grid(shape->domain(), context.interface_support);
  ParticleReorderer<2>().apply(p, grid.build(p.position));
  InterfaceFields<2> from_scene, templated;
  compute_interface_geometry(context, scene.interface, p, grid, from_scene);
  compute_interface_geometry(p, grid, kn, kc, scene.interface, templated);
  EXPECT_TRUE(bitwise_equal(from_scene.normal, templated.normal));
  EXPECT_TRUE(bitwise_equal(from_scene.kappa, templated.kappa));
  Index reliable = 0;
  for (Index a = 0; a < p.owned; ++a) {
    const auto s = static_cast<std::size_t>(a);
    EXPECT_EQ(from_scene.reliable[s] != 0, from_scene.normal_magnitude[s] > 0.05 / kn.h());
    reliable += from_scene.reliable[s];
  }
  EXPECT_GT(reliable, 0);

  CellGrid<2> small(shape->domain(), kn.support());  // never built: the refusal comes before any sweep
  EXPECT_THROW(compute_interface_geometry(context, scene.interface, p, small, from_scene), std::invalid_argument);
}

// geometry.csv: the documented header, one row per particle in id order with 12 columns, and the
// numbers at round-trip precision (a value read back is bitwise the one written).
TEST(GeometryCsv, HeaderRowsInIdOrderAndRoundTripValues) {
  const auto shape = study::centred_ball<2>();
  Particles<2> p = study::arrange_particles(*shape, 1.0 / 20, jittered);
  const Kernel<QuinticSpline, 2> k(1.5 / 20);
  CellGrid<2> grid(shape->domain(), k.support());
  ParticleReorderer<2>().apply(p, grid.build(p.position));  // storage order is no longer id order
  InterfaceFields<2> g;
  compute_interface_geometry(p, grid, k, k, InterfaceConfig{}, g);
  const auto path = std::filesystem::temp_directory_path() / ("sphst_geometry_" + std::to_string(getpid()) + ".csv");
  write_geometry_csv(path, p, g);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "id,x,y,z,phase,color_smoothed,nx,ny,nz,normal_magnitude,reliable,kappa");
  std::vector<Index> slot_of(static_cast<std::size_t>(p.owned));
  for (Index a = 0; a < p.owned; ++a) slot_of[static_cast<std::size_t>(p.id[static_cast<std::size_t>(a)])] = a;
  Index row = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 12u) << line;
    ASSERT_EQ(std::stoll(cells[0]), row);
    const auto s = static_cast<std::size_t>(slot_of[static_cast<std::size_t>(row)]);
    EXPECT_EQ(std::stod(cells[1]), p.position[s][0]);
    EXPECT_EQ(std::stod(cells[3]), 0.0);
    EXPECT_EQ(std::stoi(cells[4]), p.phase[s]);
    EXPECT_EQ(std::stod(cells[6]), g.unit_normal[s][0]);
    EXPECT_EQ(std::stoi(cells[10]), g.reliable[s]);
    EXPECT_EQ(std::stod(cells[11]), g.kappa[s]);
    ++row;
  }
  EXPECT_EQ(row, p.owned);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace sphst
