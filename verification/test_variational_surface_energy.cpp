// The variational surface tension (surface_tension/variational_surface_energy.hpp, docs/formulation.md §4):
// its force is minus the gradient of the surface energy the diagnostics report, by central differences
// of that energy; its pair terms cancel, so the total force is round-off on drops, bands and jittered
// clouds in 2D and 3D; E_s is rotation invariant, so the total torque is round-off away from a
// periodic wrap (test_scene.cpp: the truncated Gaussian is refused). Everything over test::BruteForceNeighbours.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <random>
#include <span>
#include <vector>

#include "flow_test_support.hpp"
#include "interface_test_support.hpp"
#include "physics/evaluation_context.hpp"
#include "scene/scene_config.hpp"
#include "setup/make_particles.hpp"
#include "surface_tension/variational_surface_energy.hpp"

namespace sphst {
namespace {

using test::gamma;
constexpr Real u = test::unit_roundoff;

enum class Shape { drop, band, cloud };

// A colour-1 drop (disc or sphere, R = 0.27 off centre), a band 0.3 < y < 0.7, or a random phase per
// particle (a cloud), on the lattice of a unit box (dx = 0.05 in 2D, 0.1 in 3D) jittered by +-0.2 dx.
template <int Dim>
SceneConfig shape_scene(Shape shape, bool periodic) {
  SceneConfig s = test::box_scene(Dim, 1.0, Dim == 2 ? 0.05 : 0.1, KernelType::quintic, 1.5, periodic);
  s.phases = {{"outer", 1.0, 20.0, 0.0}, {"inner", 1.0, 20.0, 0.0}};
  s.physics.surface_tension = {SurfaceTensionModel::variational, 1.0, false};
  s.interface.hdx_normal = s.interface.hdx_curvature = s.hdx;  // what reading a scene file sets
  if (shape == Shape::band) s.regions = {test::band_region(0.3, 0.7)};
  if (shape == Shape::drop) {
    RegionConfig ball;
    ball.shape = RegionConfig::Shape::ball;
    ball.center = {0.52, 0.47, 0.49};
    ball.radius = 0.27;
    ball.phase = 1;
    s.regions = {ball};
  }
  return s;
}

template <int Dim>
Particles<Dim> shape_particles(const SceneConfig& s, Shape shape) {
  Particles<Dim> p = make_particles<Dim>(s);
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<Real> jitter(-0.2 * s.dx, 0.2 * s.dx), coin(0, 1);
  for (std::size_t a = 0; a < p.position.size(); ++a) {
    for (int k = 0; k < Dim; ++k) p.position[a][k] += jitter(rng);
    if (shape == Shape::cloud) p.phase[a] = coin(rng) < 0.5 ? 0 : 1;
    p.color[a] = p.phase[a];
  }
  return p;
}

// The model's energy and force over brute-force neighbours.
template <int Dim>
struct Evaluator {
  const SceneConfig& scene;
  EvaluationContext context = make_evaluation_context(scene);
  test::BruteForceNeighbours<Dim> neighbours{make_domain<Dim>(scene), context.support};
  Real sigma = scene.physics.surface_tension.sigma;

  InterfaceFields<Dim> geometry(const Particles<Dim>& p) const {
    InterfaceFields<Dim> g;
    g.resize(p.size());
    compute_variational_geometry<Dim>(scene, context, p, neighbours, {}, g);
    return g;
  }
  Real energy(const Particles<Dim>& p) const { return surface_energy(p, geometry(p), sigma); }
  std::vector<Vec<Dim>> force(const Particles<Dim>& p) const {
    const InterfaceFields<Dim> g = geometry(p);
    std::vector<Vec<Dim>> acc(static_cast<std::size_t>(p.size()), Vec<Dim>::Zero());
    add_variational_acceleration(SurfaceTensionInputs<Dim, test::BruteForceNeighbours<Dim>>{p, neighbours, g, scene, context, sigma},
                                 std::span<Vec<Dim>>(acc));
    for (std::size_t a = 0; a < acc.size(); ++a) acc[a] *= p.mass[a];
    return acc;
  }
  // Per particle k: sum_b |f_kb| (the pair terms' magnitudes) and the neighbour count.
  std::pair<std::vector<Real>, Index> pair_magnitudes(const Particles<Dim>& p) const {
    const InterfaceFields<Dim> g = geometry(p);
    std::vector<Real> sum(static_cast<std::size_t>(p.size()), 0);
    Index n_nb = 0;
    with_stage_kernel<Dim>(context, context.normal, [&](const auto& kernel) {
      for (Index a = 0; a < p.owned; ++a) {
        const auto sa = static_cast<std::size_t>(a);
        Index count = 0;
        neighbours.for_each_neighbour(a, std::span<const Vec<Dim>>(p.position), [&](Index b, const Vec<Dim>& r_ab, Real r2) {
          const auto sb = static_cast<std::size_t>(b);
          const Vec<Dim> Hn = kernel.hessian(r_ab) * (g.unit_normal[sa] + g.unit_normal[sb]);
          sum[sa] += surface_energy_pair_force<Dim>(sigma, g.volume[sa], g.volume[sb], p.color[sa], p.color[sb], Hn).norm();
          ++count;
          (void)r2;
        });
        n_nb = std::max(n_nb, count);
      }
    });
    return {sum, n_nb};
  }
};

// The interface particles (|n| h > reliable_eps) in index order.
template <int Dim>
std::vector<std::size_t> interface_particles(const Evaluator<Dim>& e, const Particles<Dim>& p) {
  const InterfaceFields<Dim> g = e.geometry(p);
  std::vector<std::size_t> picked;
  for (std::size_t a = 0; a < static_cast<std::size_t>(p.owned); ++a)
    if (g.reliable[a]) picked.push_back(a);
  return picked;
}

// F = -grad E_s by central differences, dE/dx ~ (E(x + d) - E(x - d)) / 2d: the truncation error is
// d^2 E'''/6, so the relative error falls about 100 x per decade of d until round-off, u E / d, takes
// over. At five interface particles, every component: the relative error at d = 1e-2 dx is above that
// at 1e-3 dx, and at d = 1e-4 dx it is below 1e-6 (the bar; the estimates above give ~1e-8).
template <int Dim>
void check_energy_gradient(Shape shape) {
  const SceneConfig s = shape_scene<Dim>(shape, true);
  const Evaluator<Dim> e{s};
  Particles<Dim> p = shape_particles<Dim>(s, shape);
  const std::vector<Vec<Dim>> F = e.force(p);
  const std::vector<std::size_t> picked = interface_particles(e, p);
  ASSERT_GE(picked.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    const std::size_t a = picked[i * picked.size() / 5];
    for (int k = 0; k < Dim; ++k) {
      Real previous = 0;
      for (Real step : {1e-2, 1e-3, 1e-4}) {
        const Real d = step * s.dx, x = p.position[a][k];
        p.position[a][k] = x + d;
        const Real plus = e.energy(p);
        p.position[a][k] = x - d;
        const Real minus = e.energy(p);
        p.position[a][k] = x;
        const Real fd = -(plus - minus) / (2 * d);
        const Real error = std::abs(fd - F[a][k]) / F[a].norm();
        if (step == 1e-3) {
          EXPECT_LT(error, previous) << "particle " << a << " axis " << k;
        }
        if (step == 1e-4) {
          EXPECT_LT(error, 1e-6) << "particle " << a << " axis " << k;
        }
        if (i == 0 && k == 0) std::printf("%dD particle %zu: d = %.0e dx, relative error %.2e\n", Dim, a, step, error);
        previous = error;
      }
    }
  }
}

TEST(VariationalSurfaceEnergy, ForceIsMinusTheEnergyGradient2D) {
  check_energy_gradient<2>(Shape::drop);
  check_energy_gradient<2>(Shape::cloud);
}
TEST(VariationalSurfaceEnergy, ForceIsMinusTheEnergyGradient3D) { check_energy_gradient<3>(Shape::drop); }

// The pair terms f_kb = -f_bk (up to the rounding of each, a few u |f|), so |sum_k F_k| is the
// rounding of the per-particle sums: at most (gamma_{n_nb} + 4u) sum_k sum_b |f_kb|.
template <int Dim>
void check_total_force(Shape shape) {
  const SceneConfig s = shape_scene<Dim>(shape, true);
  const Evaluator<Dim> e{s};
  const Particles<Dim> p = shape_particles<Dim>(s, shape);
  const std::vector<Vec<Dim>> F = e.force(p);
  const auto [magnitude, n_nb] = e.pair_magnitudes(p);
  Vec<Dim> total = Vec<Dim>::Zero();
  Real scale = 0;
  for (std::size_t a = 0; a < F.size(); ++a) {
    total += F[a];
    scale += magnitude[a];
  }
  ASSERT_GT(scale, 0);
  const Real bound = (gamma(n_nb + static_cast<Index>(F.size())) + 4 * u) * scale;
  EXPECT_LE(total.norm(), bound);
  std::printf("%dD shape %d: |sum F| = %.2e (bound %.2e, sum |f| %.2e)\n", Dim, static_cast<int>(shape), total.norm(), bound,
              scale);
}

TEST(VariationalSurfaceEnergy, PairForcesCancel) {
  for (Shape shape : {Shape::drop, Shape::band, Shape::cloud}) check_total_force<2>(shape);
  for (Shape shape : {Shape::drop, Shape::band, Shape::cloud}) check_total_force<3>(shape);
}

// E_s depends on the positions only through the pair vectors' lengths and mutual angles, so it is
// invariant under rotations and sum_k x_k x F_k = 0 exactly; computed, it is the rounding of F_k
// (of n^ and of the pair sums: at most 2 gamma_{n_nb} + 8u relative to sum_b |f_kb|) times |x_k - c|. In an open box
// (no periodic wrap, which breaks the rotation invariance), a drop and a jittered cloud.
template <int Dim>
void check_torque(Shape shape) {
  const SceneConfig s = shape_scene<Dim>(shape, false);
  const Evaluator<Dim> e{s};
  const Particles<Dim> p = shape_particles<Dim>(s, shape);
  const std::vector<Vec<Dim>> F = e.force(p);
  const auto [magnitude, n_nb] = e.pair_magnitudes(p);
  const Vec<3> c(0.5, 0.5, 0.5);
  Vec<3> torque = Vec<3>::Zero();
  Real bound = 0;
  for (std::size_t a = 0; a < F.size(); ++a) {
    Vec<3> x = Vec<3>::Zero(), f = Vec<3>::Zero();
    x.head<Dim>() = p.position[a];
    f.head<Dim>() = F[a];
    torque += (x - c).cross(f);
    bound += (x - c).norm() * (2 * gamma(n_nb) + 8 * u) * magnitude[a];
  }
  Real lever = 0;  // sum |x - c| |F|, the torque an error of order one would give
  for (std::size_t a = 0; a < F.size(); ++a) {
    Vec<3> x = Vec<3>::Zero();
    x.head<Dim>() = p.position[a];
    lever += (x - c).norm() * F[a].norm();
  }
  EXPECT_LE(torque.norm(), bound);
  std::printf("%dD shape %d: |torque| = %.2e (bound %.2e; sum |x - c| |F| = %.2e)\n", Dim, static_cast<int>(shape),
              torque.norm(), bound, lever);
}

TEST(VariationalSurfaceEnergy, TotalTorqueVanishesInAnOpenBox) {
  for (Shape shape : {Shape::drop, Shape::cloud}) check_torque<2>(shape);
  check_torque<3>(Shape::drop);
}

// max |E - E0| / E0 of the total energy (kinetic + compressional + surface) over t in [0, 2e-3] of the
// §6.1 band at dx = 0.02 (random velocities 0.05), inviscid, summation density, rho2, Verlet, fixed dt,
// with the background pressure p_b, and Morris viscosity mu > 0 when given (the error then is that of the
// budget E + D, D the viscous dissipation; `dissipated`: D / E0 at the end).
Real max_energy_error(Real dt, Real background_pressure, Real mu = 0, Real* dissipated = nullptr) {
  SceneConfig s = test::box_scene(2, 0.5, 0.02, KernelType::quintic, 1.5, true);
  s.domain_max[1] = 1.0;
  s.phases = {{"outer", 1.0, 20.0, mu}, {"band", 1.0, 20.0, mu}};
  if (mu > 0) s.physics.viscosity = ViscosityModel::morris;
  s.physics.pressure = PressureForm::rho2;
  s.physics.background_pressure = background_pressure;
  s.physics.surface_tension = {SurfaceTensionModel::variational, 1.0, false};
  s.interface.hdx_normal = s.interface.hdx_curvature = s.hdx;
  s.regions = {test::band_region(0.25, 0.75)};
  s.initial_velocity = {InitialVelocityConfig::Type::random, 0.05, 1};
  Simulation<2> sim(s, make_particles<2>(s));
  const Real e0 = sim.diagnostics().energy_budget();
  EXPECT_GT(sim.diagnostics().surface_energy, 0.5 * e0);  // the surface energy is most of it
  Real worst = 0;
  for (int step = 0; step < static_cast<int>(std::lround(2e-3 / dt)); ++step) {
    sim.step(dt);
    worst = std::max(worst, std::abs(sim.diagnostics().energy_budget() - e0));
  }
  if (dissipated) *dissipated = sim.diagnostics().viscous_dissipation / e0;
  return worst / e0;
}

// The force being the exact gradient of E_s, the semi-discrete system is Hamiltonian and Verlet's energy
// error is O(dt^2) (as test_flow_time_integration.cpp holds the flow alone to): observed orders within
// 0.25 of 2 from dt = 1e-4 (0.6 of the sound limit 0.25 h/c) down by halves, and well above round-off;
// with no background pressure and with p_b = 10 sigma/h (whose energy is part of the compressional one).
// (Without p_b the interface does not stay static meanwhile: docs/formulation.md §4.)
TEST(VariationalSurfaceEnergy, TotalEnergyErrorIsSecondOrderInDt) {
  for (Real p_b : {0.0, 10 / 0.03}) {
    const Real e1 = max_energy_error(1e-4, p_b), e2 = max_energy_error(5e-5, p_b), e3 = max_energy_error(2.5e-5, p_b);
    const Real order12 = std::log2(e1 / e2), order23 = std::log2(e2 / e3);
    std::printf("variational, p_b %.1f: max |E - E0|/E0 = %.3e, %.3e, %.3e; observed orders %.3f, %.3f\n", p_b, e1, e2, e3,
                order12, order23);
    EXPECT_NEAR(order12, 2.0, 0.25);
    EXPECT_NEAR(order23, 2.0, 0.25);
    EXPECT_GT(e3, 1e-10);
  }
}

// With Morris viscosity mu = 0.05 (the §6.1 scene's) the energy lost equals the viscous dissipation to
// the same order: the budget E + D errs by O(dt^2) (orders within 0.25 of 2, as above), far below D.
TEST(VariationalSurfaceEnergy, EnergyLostEqualsViscousDissipationToSecondOrder) {
  Real d3 = 0;
  const Real e1 = max_energy_error(1e-4, 0, 0.05), e2 = max_energy_error(5e-5, 0, 0.05),
             e3 = max_energy_error(2.5e-5, 0, 0.05, &d3);
  const Real order12 = std::log2(e1 / e2), order23 = std::log2(e2 / e3);
  std::printf("variational, mu 0.05: D/E0 = %.3e; max |E + D - E0|/E0 = %.3e, %.3e, %.3e; observed orders %.3f, %.3f\n", d3,
              e1, e2, e3, order12, order23);
  EXPECT_GT(d3, 100 * e1);
  EXPECT_NEAR(order12, 2.0, 0.25);
  EXPECT_NEAR(order23, 2.0, 0.25);
  EXPECT_GT(e3, 1e-10);
}

// No interface, no energy: the regularised delta is 0 at n = 0, so a one-colour box has E_s = 0 exactly.
TEST(VariationalSurfaceEnergy, OneColourHasNoEnergy) {
  SceneConfig s = shape_scene<2>(Shape::drop, true);
  s.regions.clear();
  const Evaluator<2> e{s};
  EXPECT_EQ(e.energy(shape_particles<2>(s, Shape::drop)), 0.0);
}

}  // namespace
}  // namespace sphst
