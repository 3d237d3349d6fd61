// Walls and gravity (issue: beyond Morris): the wall layers of [domain] walls, the hydrostatic
// initial state, the wall particles' extrapolated state (physics/wall_boundary.hpp, Adami et al.
// 2012) against fields whose answer is known, the neighbour list with walls against brute force,
// and the scene's refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "hydrostatic_column.hpp"
#include "kernels/kernel.hpp"
#include "neighbours/cell_grid.hpp"
#include "neighbours/neighbour_list.hpp"
#include "physics/fluid_model.hpp"
#include "physics/wall_boundary.hpp"
#include "scene/scene_document.hpp"
#include "setup/make_particles.hpp"
#include "run/simulation.hpp"
#include "setup/scene_domain.hpp"

namespace sphst {
namespace {

// A periodic-in-x column between walls at y = 0 and y = 1 under g = (0, -1): one phase, or a
// heavy phase (rho0 = 2) below y = 0.5 and a light one above.
std::string column_scene(bool two_layers, const std::string& extra = "") {
  std::string text = R"(dim = 2
[domain]
min = [0.0, 0.0]
max = [0.2, 1.0]
periodic = [true, false]
walls = [false, true]
[discretization]
dx = 0.02
kernel = "quintic"
hdx = 1.5
[[phase]]
name = "light"
rho0 = 1.0
c = 10.0
)";
  if (two_layers) text += "[[phase]]\nname = \"heavy\"\nrho0 = 2.0\nc = 10.0\n";
  text += "[physics]\ngravity = [0.0, -1.0]\n[particles]\nfill_phase = 0\n";
  if (two_layers) text += "[[particles.region]]\nshape = \"band\"\naxis = 1\nmin = -1.0\nmax = 0.5\nphase = 1\n";
  text += "[initial]\nhydrostatic = true\n[time]\nt_end = 1.0\ndt = \"auto\"\n[output]\nevery = 100\n" + extra;
  return text;
}

SceneConfig read(const std::string& text) {
  SceneDocument doc = SceneDocument::parse(text, "column.toml");
  return read_scene_config(doc);
}

// The exact column at height y (p = 0 at the top, y = 1; c = 10, g = 1): one layer of rho0 = 1, or
// rho0 = 1 above y = 0.5 on rho0 = 2 below, which starts from the upper layer's pressure at their face.
Real exact_pressure(Real y, bool two_layers) {
  using hydrostatic::isothermal_layer_pressure;
  if (!two_layers || y >= 0.5) return isothermal_layer_pressure(1 - y, 0, 1, 10, 1);
  return isothermal_layer_pressure(0.5 - y, isothermal_layer_pressure(0.5, 0, 1, 10, 1), 2, 10, 1);
}

// (1) Wall layers: 5 rows (ceil(support / dx) = ceil(0.09 / 0.02)) below y = 0 and above y = 1,
// on the fluid's lattice, after the fluid. (2) The hydrostatic start: pressure and density at
// every particle, walls included, match the exact isothermal solution, layered or not, to the
// Runge-Kutta error (relative (g dx / c^2)^4 per cell, ~1e-17) times the 55 cells: round-off.
TEST(Walls, LayersAndHydrostaticStartMatchTheExactColumn) {
  for (bool two_layers : {false, true}) {
    const SceneConfig scene = read(column_scene(two_layers));
    const Particles<2> p = make_particles<2>(scene);
    ASSERT_EQ(p.owned, 10 * 50);
    ASSERT_EQ(p.walls, 2 * 5 * 10);
    Real worst = 0;
    for (Index a = 0; a < p.owned + p.walls; ++a) {
      const auto s = static_cast<std::size_t>(a);
      const Real y = p.position[s][1];
      if (a >= p.owned) {
        EXPECT_TRUE(y < 0 || y > 1) << y;
      }
      const Real exact = exact_pressure(y, two_layers);
      worst = std::max(worst, std::abs(p.pressure[s] - exact));
      const Real rho0 = two_layers && y < 0.5 ? 2.0 : 1.0;
      EXPECT_NEAR(p.density[s], rho0 + p.pressure[s] / 100, 1e-14);  // the isothermal EOS's inverse
      EXPECT_NEAR(p.mass[s], p.density[s] * 0.02 * 0.02, 1e-17);
    }
    EXPECT_LT(worst, 1e-13) << (two_layers ? "two layers" : "one layer");
  }
}

// The wall particles' pressure (Adami Eq. 27) of a fluid with a linear field p_f = P0 - rho0 g y
// at uniform density rho0 is exact: p_f + rho0 g . (x_w - x_f) = P0 - rho0 g y_w for every f, so the
// Shepard mean of it is too, to round-off (P0 ~ 1: 1e-13). Its velocity is the mirror -v of a
// uniform fluid velocity v (no slip), its colour the fluid's, its density the EOS's of p_w and its
// mass that density in dx^2. Only the walls within the support of some fluid are checked (the
// outer rows see no fluid and keep p = 0).
TEST(Walls, WallStateExtrapolatesALinearPressureExactly) {
  const SceneConfig scene = read(column_scene(false));
  Particles<2> p = make_particles<2>(scene);
  const FluidModel<2> model(scene);
  CellGrid<2> grid(make_domain<2>(scene), model.support());
  ParticleReorderer<2>().apply(p, grid.build(std::span<const Vec<2>>(p.position.data(), static_cast<std::size_t>(p.owned))));
  const Real P0 = 1.0, rho0 = 1.0, g = 1.0;
  const Vec<2> v(0.3, -0.1);
  for (Index a = 0; a < p.owned; ++a) {
    const auto s = static_cast<std::size_t>(a);
    p.density[s] = rho0;
    p.pressure[s] = P0 - rho0 * g * p.position[s][1];
    p.velocity[s] = v;
    p.color[s] = 0;
  }
  NeighbourList<2> wall_neighbours;
  wall_neighbours.build_for_points(grid, p.position, p.owned, p.walls);
  with_kernel<2>(scene.kernel, scene.h(), [&](const auto& kernel) {
    update_wall_particles(kernel, wall_neighbours, p, model.eos(), Vec<2>(0, -g), 0.02 * 0.02);
  });
  int reached = 0;
  for (Index w = p.owned; w < p.owned + p.walls; ++w) {
    const auto s = static_cast<std::size_t>(w);
    const Real y = p.position[s][1], gap = y < 0 ? -y : y - 1;  // distance from the fluid's edge
    if (gap > model.support() - 0.01) continue;               // no fluid particle within the support
    ++reached;
    EXPECT_NEAR(p.pressure[s], P0 - rho0 * g * y, 1e-13) << "y = " << y;
    EXPECT_NEAR((p.velocity[s] + v).norm(), 0, 1e-14);
    EXPECT_EQ(p.color[s], 0);
    EXPECT_NEAR(p.density[s], rho0 + p.pressure[s] / 100, 1e-15);
    EXPECT_NEAR(p.mass[s], p.density[s] * 0.02 * 0.02, 1e-18);
  }
  EXPECT_EQ(reached, 2 * 4 * 10);  // 4 of the 5 rows on either side lie within 0.09 - 0.01 of the fluid
}

// The neighbour list with walls holds, for every fluid particle, exactly the brute-force
// neighbours among all particles (fluid and wall), with the same |r_ab|.
TEST(Walls, NeighbourListWithWallsMatchesBruteForce) {
  const SceneConfig scene = read(column_scene(true));
  Particles<2> p = make_particles<2>(scene);
  for (Index a = 0; a < p.owned; ++a) {  // off the lattice, so pairs at the cut-off are not all ties
    const auto s = static_cast<std::size_t>(a);
    p.position[s] += 0.004 * Vec<2>(std::sin(7.0 * static_cast<Real>(a)), std::cos(3.0 * static_cast<Real>(a)));
  }
  const Domain<2> domain = make_domain<2>(scene);
  for (auto& x : p.position) x = domain.wrap(x);
  const Real support = FluidModel<2>(scene).support();
  CellGrid<2> grid(domain, support), wall_grid(domain, support);
  ParticleReorderer<2> reorder;
  reorder.apply(p, wall_grid.build(std::span<const Vec<2>>(p.position.data() + p.owned, static_cast<std::size_t>(p.walls))),
                static_cast<std::size_t>(p.owned));
  reorder.apply(p, grid.build(std::span<const Vec<2>>(p.position.data(), static_cast<std::size_t>(p.owned))));
  NeighbourList<2> list;
  list.build(grid, p.position, p.owned, &wall_grid);
  int wall_pairs = 0;
  for (Index a = 0; a < p.owned; ++a) {
    std::set<std::pair<Index, Real>> from_list, brute;
    list.for_each_pair(a, [&](Index b, const Vec<2>&, Real r) {
      from_list.emplace(p.id[static_cast<std::size_t>(b)], r);
      wall_pairs += b >= p.owned;
    });
    for_each_neighbour_brute_force<2>(a, p.position, domain, support, [&](Index b, const Vec<2>&, Real r2) {
      brute.emplace(p.id[static_cast<std::size_t>(b)], std::sqrt(r2));
    });
    ASSERT_EQ(from_list, brute) << "particle " << p.id[static_cast<std::size_t>(a)];
  }
  EXPECT_GT(wall_pairs, 0);
}

// The hydrostatic column (verification/cases/hydrostatic/hydrostatic_column.toml, shortened to t = 1, about 7
// acoustic crossings H / c) keeps its state:
// (1) no flow: max |v| stays below 1e-3 sqrt(g H). The runs of the scene give 3e-4 to 5e-4 over
// t = 5: a standing acoustic ripple. Without the wall condition's g . r term the wall pressure
// would lack rho0 g r ~ 0.05 over the support, and the bottom rows would be pushed by that
// deficit divided by rho0 h: an acceleration ~1 at once.
// (2) the pressure profile: every fluid particle's p is within rho0 c max|v| + 2e-4 of the
// exact column plus the uniform offset c^2 rho0 (S - 1) of the lattice sum S (quintic hdx 1.5:
// S - 1 = 1.55e-4, an offset of 0.0155 that no force sees). rho0 c |v| is the pressure of an
// acoustic wave of speed |v| (the ripple: 4.6e-3 at its 4.6e-4); 2e-4 covers the offset's 1 %
// variation with the hydrostatic density. An error of g r in the wall pressure would shift the
// bottom rows by rho0 g r ~ 0.05.
// (3) mass exactly. The energy budget is printed, not held: the Adami wall condition is not
// derived from a Lagrangian (the walls' mass follows their extrapolated pressure), so the total
// energy is not a discrete invariant with walls.
TEST(Walls, HydrostaticColumnStaysAtRest) {
  const hydrostatic::ColumnResult r = hydrostatic::run_hydrostatic_column(0.02, 1.0, 1);
  ASSERT_TRUE(r.blow_up.empty()) << r.blow_up;
  Real worst_speed = 0;
  for (const hydrostatic::ColumnSample& s : r.samples) worst_speed = std::max(worst_speed, s.max_speed);
  EXPECT_LT(worst_speed, 1e-3);
  const Real worst_pressure = r.samples.back().max_pressure_error;
  EXPECT_LT(worst_pressure, r.rho0 * r.c * worst_speed + 2e-4);
  EXPECT_EQ(r.mass_change, 0.0);
  std::printf("hydrostatic column, t = %.2f: max |v| %.3e, lattice-sum offset %.4f, max |p - p_exact - offset| %.3e, "
              "energy change %.3e of %.4f\n", r.samples.back().t, worst_speed, r.offset, worst_pressure, r.energy_change,
              r.energy0);
}

TEST(Walls, SceneRefusesWallsOnAPeriodicAxisAndGravityAlongOne) {
  auto reason_of = [](const std::string& text, const std::string& key) {
    try {
      read(text);
    } catch (const SceneError& error) {
      EXPECT_EQ(error.key(), key) << error.what();
      return std::string(error.reason());
    }
    ADD_FAILURE() << "no SceneError for " << key;
    return std::string();
  };
  std::string text = column_scene(false);
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  EXPECT_NE(reason_of(replaced("walls = [false, true]", "walls = [true, true]"), "domain.walls").find("periodic"),
            std::string::npos);
  EXPECT_NE(reason_of(replaced("gravity = [0.0, -1.0]", "gravity = [1.0, -1.0]"), "physics.gravity").find("periodic axis 0"),
            std::string::npos);
  EXPECT_NE(reason_of(replaced("gravity = [0.0, -1.0]", "gravity = [0.0, 0.0]"), "initial.hydrostatic").find("gravity"),
            std::string::npos);
  EXPECT_NE(reason_of(replaced("gravity = [0.0, -1.0]", "gravity = [0.0, nan]"), "physics.gravity").find("finite"),
            std::string::npos);
}

}  // namespace
}  // namespace sphst
