// Surface-tension forces (docs/formulation.md §4) on static drops, from one evaluation with the EOS
// pressure switched off (continuity density at rho0 gives p = 0 exactly), so the acceleration
// is the surface tension's alone (for the singularity-free form including its p* part).
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "flow_test_support.hpp"
#include "interface/geometry_stages.hpp"
#include "interface/interface_geometry.hpp"
#include "setup/make_particles.hpp"
#include "surface_tension/surface_tension.hpp"
#include "surface_tension/surface_tension_pairs.hpp"

namespace sphst {
namespace {

constexpr Real eps = std::numeric_limits<Real>::epsilon();

struct Drop {
  Real radius = 0.25;
  Vec<2> center = Vec<2>(0.5, 0.5);
  Real jitter = 0;  // in units of dx
  unsigned seed = 17;  // of the jitter
};

// A colour-1 disc in a periodic unit box on a cell-centred lattice (optionally jittered).
SceneConfig drop_scene(SurfaceTensionModel model, Real dx, const Drop& drop) {
  SceneConfig s = test::box_scene(2, 1.0, dx, KernelType::quintic, 1.5, true);
  s.phases = {{"outer", 1.0, 20.0, 0.0}, {"drop", 1.0, 20.0, 0.0}};
  s.physics.density = DensityForm::continuity;
  s.physics.surface_tension = {model, 1.0, false};
  RegionConfig disc;
  disc.shape = RegionConfig::Shape::ball;
  disc.center = {drop.center[0], drop.center[1], 0};
  disc.radius = drop.radius;
  disc.phase = 1;
  s.regions = {disc};
  s.interface.hdx_normal = s.interface.hdx_curvature = s.hdx;
  return s;
}

Simulation<2> static_drop(const SceneConfig& scene, const Drop& drop) {
  Particles<2> p = make_particles<2>(scene);
  std::mt19937_64 rng(drop.seed);
  std::uniform_real_distribution<Real> u(-drop.jitter * scene.dx, drop.jitter * scene.dx);
  for (auto& x : p.position) x += Vec<2>(u(rng), u(rng));
  return Simulation<2>(scene, std::move(p));
}

// sum m a over the particles selected by `where` (on the drop centre's frame).
template <class Where>
Vec<2> net_force(const Simulation<2>& sim, const Drop& drop, Where where) {
  Vec<2> F = Vec<2>::Zero();
  const auto& p = sim.particles();
  for (std::size_t a = 0; a < static_cast<std::size_t>(p.owned); ++a) {
    EXPECT_EQ(p.pressure[a], 0.0);
    if (where(p.position[a] - drop.center)) F += p.mass[a] * sim.rates().acceleration[a];
  }
  return F;
}

// The §6.1 flat band at dx = 0.02 (0.5 x 1 periodic box, random velocities 0.05): an interface
// that evolves from the first step.
SceneConfig evolving_band_scene(SurfaceTensionModel model) {
  SceneConfig s = test::box_scene(2, 0.5, 0.02, KernelType::quintic, 1.5, true);
  s.domain_max[1] = 1.0;
  s.phases = {{"outer", 1.0, 20.0, 0.0}, {"band", 1.0, 20.0, 0.0}};
  s.physics.surface_tension = {model, 1.0, false};
  s.interface.hdx_normal = s.interface.hdx_curvature = s.hdx;
  s.regions = {test::band_region(0.25, 0.75)};
  s.initial_velocity = {InitialVelocityConfig::Type::random, 0.05, 1};
  return s;
}

class SurfaceTensionModels : public ::testing::TestWithParam<SurfaceTensionModel> {};

// The force on the upper half of a static circle is 2 sigma towards the centre whatever R
// (sigma/R times the chord 2R): it catches a wrong sign (-2 sigma) or factor. The tolerance,
// 15 %, is the discretisation error allowed at R/h >= 11 (the curvature study measures the
// averaged curvature to a few per cent there); a sign or factor-2 error is off by 100 %.
// The Hu & Adams (2006) stress sigma |grad c| (I/d - n^ n^) differs from the others' sigma |grad c| (I - n^ n^) by
// the isotropic -sigma (1 - 1/d) |grad c| I, a pressure confined to the interface (the fluid's pressure balances it
// there, the Laplace jump between the bulks is unchanged): its flux through the cut at the two crossings removes
// 2 sigma (1 - 1/d), so its surface force alone on the upper half is 2 sigma / d = sigma in 2D.
TEST_P(SurfaceTensionModels, UpperHalfOfACircleIsPulledDownBy2Sigma) {
  const Real expected = GetParam() == SurfaceTensionModel::stress_hu_adams ? -2.0 / 2 : -2.0;
  for (Real radius : {0.2, 0.3}) {
    const Drop drop{radius};
    const Simulation<2> sim = static_drop(drop_scene(GetParam(), 0.01, drop), drop);
    const Vec<2> F = net_force(sim, drop, [](const Vec<2>& r) { return r[1] > 0; });
    std::printf("R %.2f: F_upper = (%.4f, %.4f), expected (0, %.1f)\n", radius, F[0], F[1], expected);
    EXPECT_NEAR(F[1], expected, 0.15 * std::abs(expected)) << "R " << radius;
    EXPECT_NEAR(F[0], 0.0, 0.3) << "R " << radius;
  }
}

// The net surface-tension force on a closed interface at rest vanishes: to round-off for the
// stress form (pairwise antisymmetric: at most n_nb eps of the summed pair magnitudes, bounded
// by N n_nb eps 2 sigma), to discretisation error for CSF and the singularity-free form. On an
// off-centre lattice drop (R = 0.23 at (0.437, 0.561), no symmetry of the lattice to hide an
// error) that error converges: below 1 % of the 2 sigma half-circle force and falling as dx
// halves. On a jittered drop (+-0.1 dx) it does not: pointwise curvature noise grows as dx
// falls at fixed h/dx (measured: CSF 1.8e-2, 1.0e-1, 1.5e-1 and singularity-free 0.17, 0.53,
// 0.39 for dx = 0.02, 0.01, 0.005), so there CSF and the singularity-free form are held to what
// independent per-particle noise would give, |sum f_a| <= 4 sqrt(sum |f_a|^2) (four standard
// deviations; measured 0.10 <= 1.25 and 0.55 <= 2.4), and the stress form to round-off.
TEST_P(SurfaceTensionModels, NetForceOnAClosedInterfaceVanishes) {
  const SurfaceTensionModel model = GetParam();
  Real previous = 0;
  for (Real dx : {0.02, 0.01}) {
    const Drop drop{0.23, Vec<2>(0.437, 0.561)};
    const Simulation<2> sim = static_drop(drop_scene(model, dx, drop), drop);
    const Real F = net_force(sim, drop, [](const Vec<2>&) { return true; }).norm();
    std::printf("dx %.3f: |net force| = %.3e\n", dx, F);
    if (surface_tension_model<2>(model).pairwise_antisymmetric) {
      EXPECT_LE(F, eps * static_cast<Real>(sim.particles().owned) * 100 * 2.0);
    } else {
      EXPECT_LE(F, 0.01 * 2.0);
      if (previous > 0) {
        EXPECT_LT(F, previous);
      }
    }
    previous = F;
  }
  const Drop jittered{0.23, Vec<2>(0.437, 0.561), 0.1};
  const Simulation<2> sim = static_drop(drop_scene(model, 0.01, jittered), jittered);
  const Real F = net_force(sim, jittered, [](const Vec<2>&) { return true; }).norm();
  Real squares = 0;
  for (std::size_t a = 0; a < static_cast<std::size_t>(sim.particles().owned); ++a)
    squares += (sim.particles().mass[a] * sim.rates().acceleration[a]).squaredNorm();
  std::printf("jittered, dx 0.01: |net force| = %.3e, random-sign scale 4 sqrt(sum |f|^2) = %.3e\n", F,
              4 * std::sqrt(squares));
  if (surface_tension_model<2>(model).pairwise_antisymmetric) {
    EXPECT_LE(F, eps * static_cast<Real>(sim.particles().owned) * 100 * 2.0);
  } else {
    EXPECT_LE(F, 4 * std::sqrt(squares));
  }
}

// The stabilised stress S* = S - I max(delta) (R 4.22) adds the uniform isotropic stress -sigma max(delta) I, whose
// discrete divergence -2 sigma max(delta) sum_b m_b / (rho_a rho_b) grad_a W_ab vanishes on a uniform lattice at rest:
// there S* and S give the same acceleration to round-off (the rounding of a sum of n terms: at most n eps of
// sigma max(delta) sum_b m_b/(rho_a rho_b) |grad_a W_ab|, n the particle's neighbours), while the offset itself is large (max(delta) ~ 1/h). So the half-circle force
// (-2 sigma: the uniform part's fluxes through the two cuts of the periodic box cancel) and the net force (round-off,
// pairwise antisymmetric) hold for S* as for S; on a disordered arrangement the offset is a real positive pressure.
TEST(SurfaceTension, StabilisedStressEqualsTheStressOnAUniformLatticeAtRest) {
  const Drop drop{0.23, Vec<2>(0.437, 0.561)};
  SceneConfig plain = drop_scene(SurfaceTensionModel::stress, 0.01, drop), stabilised = plain;
  stabilised.physics.surface_tension.stabilised = true;
  const Simulation<2> S = static_drop(plain, drop), S_star = static_drop(stabilised, drop);
  const auto& p = S_star.particles();
  const Domain<2> domain = make_domain<2>(stabilised);
  const Kernel<QuinticSpline, 2> kernel(stabilised.h());
  Real offset = 0;
  for (std::size_t a = 0; a < static_cast<std::size_t>(p.owned); ++a)
    offset = std::max(offset, S_star.rates().interface.normal_magnitude[a]);
  Real worst = 0, net = 0;
  Vec<2> F = Vec<2>::Zero();
  for (std::size_t a = 0; a < static_cast<std::size_t>(p.owned); ++a) {
    Real scale = 0;  // sigma offset sum_b m_b / (rho_a rho_b) |grad_a W_ab|
    Index neighbours = 0;
    for_each_neighbour_brute_force<2>(static_cast<Index>(a), p.position, domain, S_star.model().support(),
                                      [&](Index b, const Vec<2>& r_ab, Real r2) {
                                        const auto sb = static_cast<std::size_t>(b);
                                        scale += offset * p.mass[sb] / (p.density[a] * p.density[sb]) *
                                                 kernel.grad(r_ab, std::sqrt(r2)).norm();
                                        ++neighbours;
                                      });
    const Real difference = (S_star.rates().acceleration[a] - S.rates().acceleration[a]).norm();
    worst = std::max(worst, difference / (eps * scale));
    EXPECT_LE(difference, static_cast<Real>(neighbours) * eps * scale) << "particle " << a;
    F += p.mass[a] * S_star.rates().acceleration[a];
    net += (p.mass[a] * S_star.rates().acceleration[a]).norm();
  }
  const Vec<2> upper = net_force(S_star, drop, [](const Vec<2>& r) { return r[1] > 0; });
  std::printf("S* vs S: offset max delta = %.1f (1/h = %.1f), worst |difference| = %.1f eps of its scale; net force %.2e; "
              "upper half (%.4f, %.4f)\n", offset, 1 / stabilised.h(), worst, F.norm(), upper[0], upper[1]);
  EXPECT_GT(offset * stabilised.h(), 0.3);  // the offset is not small: the identity is not trivial
  EXPECT_LE(F.norm(), eps * static_cast<Real>(p.owned) * 100 * 2.0);
  EXPECT_NEAR(upper[1], -2.0, 0.3);
  EXPECT_NEAR(upper[0], 0.0, 0.3);
}

// The Hu & Adams (2006) colour gradient (1/V_a) sum_b (V_a^2 + V_b^2) c~_ab grad_a W_ab reduces, at equal volumes
// and densities, to V sum_b c_b grad W_ab + V c_a sum_b grad W_ab, and the second sum vanishes on a uniform
// periodic lattice: the gradient is then the raw normal of R 4.8 to round-off (a few eps of sum_b V |grad W_ab|
// per particle), on an off-centre disc (continuity density: rho = rho0 exactly at the start).
TEST(SurfaceTension, HuAdamsGradientIsTheRawNormalOnAUniformLattice) {
  const Drop drop{0.23, Vec<2>(0.437, 0.561)};
  const SceneConfig s = drop_scene(SurfaceTensionModel::stress_hu_adams, 0.02, drop);
  const Simulation<2> sim = static_drop(s, drop);
  const auto& p = sim.particles();
  const InterfaceFields<2>& hu_adams = sim.rates().interface;
  InterfaceFields<2> raw;
  raw.resize(p.size());
  compute_volumes(p, raw);
  const Kernel<QuinticSpline, 2> kernel(s.h());
  compute_raw_normals(p, sim.neighbours(), kernel, raw);
  const Domain<2> domain = make_domain<2>(s);
  Real worst = 0, largest = 0;
  int interface = 0;
  for (std::size_t a = 0; a < static_cast<std::size_t>(p.owned); ++a) {
    Real scale = 0;  // sum_b V_b |grad W_ab|
    for_each_neighbour_brute_force<2>(static_cast<Index>(a), p.position, domain, sim.model().support(),
                                      [&](Index b, const Vec<2>& r_ab, Real r2) {
                                        scale += raw.volume[static_cast<std::size_t>(b)] * kernel.grad(r_ab, std::sqrt(r2)).norm();
                                      });
    const Real difference = (hu_adams.normal[a] - raw.normal[a]).norm();
    worst = std::max(worst, difference / (eps * scale));
    largest = std::max(largest, raw.normal[a].norm());
    interface += hu_adams.reliable[a] != 0;
    EXPECT_LE(difference, 64 * eps * scale) << "particle " << a;
  }
  std::printf("Hu & Adams vs raw normal: worst |difference| = %.1f eps sum V |grad W|; max |n| = %.2f, %d reliable\n", worst,
              largest, interface);
  EXPECT_GT(largest, 10.0);    // there is an interface (|n| ~ 1/h = 33 on it)
  EXPECT_GT(interface, 100);
}

INSTANTIATE_TEST_SUITE_P(Models, SurfaceTensionModels,
                         ::testing::Values(SurfaceTensionModel::csf, SurfaceTensionModel::stress,
                                           SurfaceTensionModel::singularity_free, SurfaceTensionModel::stress_hu_adams),
                         [](const auto& info) { return std::string(surface_tension_model<2>(info.param).name); });

// The built-in constants of scene/physics_config.hpp are the registry's first entries, in order;
// a name looks up its model, an unknown name is refused with the registered names.
TEST(SurfaceTensionRegistry, BuiltInModelsAreRegisteredUnderTheirNames) {
  EXPECT_STREQ(surface_tension_model<2>(SurfaceTensionModel::csf).name, "csf");
  EXPECT_STREQ(surface_tension_model<3>(SurfaceTensionModel::stress).name, "stress");
  EXPECT_STREQ(surface_tension_model<2>(SurfaceTensionModel::singularity_free).name, "singularity_free");
  EXPECT_STREQ(surface_tension_model<3>(SurfaceTensionModel::variational).name, "variational");
  EXPECT_EQ(surface_tension_model_named("stress"), SurfaceTensionModel::stress);
  // The stress and variational forms are pairwise antisymmetric (StressFormConservesMomentumToRoundOff,
  // VariationalSurfaceEnergy.PairForcesCancel hold them to round-off; CsfAndSingularityFreeMomentumDriftIsTheNetSurfaceForce
  // measures the others' drift); only the variational one is an energy gradient with its own geometry.
  EXPECT_TRUE(surface_tension_model<2>(SurfaceTensionModel::variational).pairwise_antisymmetric);
  EXPECT_TRUE(surface_tension_model<2>(SurfaceTensionModel::variational).energy_gradient);
  EXPECT_NE(surface_tension_model<3>(SurfaceTensionModel::variational).compute_geometry, nullptr);
  EXPECT_EQ(surface_tension_model<3>(SurfaceTensionModel::csf).compute_geometry, nullptr);
  EXPECT_TRUE(surface_tension_model<2>(SurfaceTensionModel::stress).pairwise_antisymmetric);
  EXPECT_STREQ(surface_tension_model<2>(SurfaceTensionModel::stress_hu_adams).name, "stress_hu_adams");
  EXPECT_TRUE(surface_tension_model<2>(SurfaceTensionModel::stress_hu_adams).pairwise_antisymmetric);
  EXPECT_FALSE(surface_tension_model<2>(SurfaceTensionModel::stress_hu_adams).energy_gradient);
  EXPECT_TRUE(surface_tension_model<3>(SurfaceTensionModel::stress).pairwise_antisymmetric);
  EXPECT_FALSE(surface_tension_model<2>(SurfaceTensionModel::csf).pairwise_antisymmetric);
  EXPECT_FALSE(surface_tension_model<2>(SurfaceTensionModel::singularity_free).pairwise_antisymmetric);
  EXPECT_THROW(surface_tension_model<2>(SurfaceTensionModel::none), std::invalid_argument);
  try {
    surface_tension_model_named("brackbill");
    FAIL() << "an unknown name was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("registered: csf, stress, singularity_free, variational, stress_hu_adams"), std::string::npos) << error.what();
  }
}

// The half-circle check must catch a broken force. Built through the library API (a scene
// rejects a negative sigma): the registered CSF force with its sign flipped, and with a factor
// of 2, computed on the same geometry; the 2 sigma criterion of the test above fails for both.
bool upper_half_force_is_2_sigma(const SurfaceTensionModelEntry<2>& model, Real factor) {
  const Drop drop{0.25};
  const SceneConfig scene = drop_scene(SurfaceTensionModel::csf, 0.01, drop);
  Simulation<2> sim = static_drop(scene, drop);  // sorted particles, density, geometry
  const auto& p = sim.particles();
  CellGrid<2> grid(make_domain<2>(scene), sim.model().support());
  Particles<2> sorted = p;
  ParticleReorderer<2>().apply(sorted, grid.build(sorted.position));
  NeighbourList<2> neighbours;
  neighbours.build(grid, sorted.position, sorted.owned);
  InterfaceFields<2> geometry;
  compute_interface_geometry(sim.model().context(), scene.interface, sorted, grid, geometry);
  std::vector<Vec<2>> acceleration(static_cast<std::size_t>(sorted.size()), Vec<2>::Zero());
  model.add_acceleration({sorted, neighbours, geometry, scene, sim.model().context(), factor * scene.physics.surface_tension.sigma},
                         acceleration);
  Vec<2> F = Vec<2>::Zero();
  for (std::size_t a = 0; a < acceleration.size(); ++a)
    if (sorted.position[a][1] > drop.center[1]) F += sorted.mass[a] * acceleration[a];
  return std::abs(F[1] + 2.0) <= 0.3 && std::abs(F[0]) <= 0.3;
}

TEST(SurfaceTension, TheHalfCircleCheckCatchesAWrongSignOrFactor) {
  const SurfaceTensionModelEntry<2>& csf = surface_tension_model<2>(SurfaceTensionModel::csf);
  EXPECT_TRUE(upper_half_force_is_2_sigma(csf, 1.0));
  EXPECT_FALSE(upper_half_force_is_2_sigma(csf, -1.0));  // wrong sign
  EXPECT_FALSE(upper_half_force_is_2_sigma(csf, 2.0));   // wrong factor
  EXPECT_FALSE(upper_half_force_is_2_sigma(csf, 0.5));
}

// A square drop of colour 1 contracts towards a circle: its corners, at sqrt(2) times the
// half-side from the centre, move inward, while with sigma -> 0 they stay (viscous, from rest;
// t = 0.05 is several capillary times dx/sqrt(sigma/(rho dx)) = 4e-3 but short of an overshoot).
TEST(SurfaceTension, ASquareDropContractsTowardsACircle) {
  auto corner_radius = [](SurfaceTensionModel model, Real sigma) {
    SceneConfig s = test::box_scene(2, 1.0, 0.025, KernelType::quintic, 1.5, true);
    s.phases = {{"outer", 1.0, 20.0, 0.05}, {"drop", 1.0, 20.0, 0.05}};
    s.physics.viscosity = ViscosityModel::morris;
    s.physics.surface_tension = {model, sigma, false};
    s.interface.hdx_normal = s.interface.hdx_curvature = s.hdx;
    RegionConfig square;
    square.min = {0.35, 0.35, 0};
    square.max = {0.65, 0.65, 0};
    square.phase = 1;
    s.regions = {square};
    Simulation<2> sim(s, make_particles<2>(s));
    for (int step = 0; step < 125; ++step) sim.step(4e-4);  // below the sound (4.7e-4) and capillary (7.2e-4) limits
    Real radius = 0;
    const auto& p = sim.particles();
    for (std::size_t a = 0; a < static_cast<std::size_t>(p.owned); ++a)
      if (p.phase[a] == 1) radius = std::max(radius, (p.position[a] - Vec<2>(0.5, 0.5)).norm());
    return radius;
  };
  for (SurfaceTensionModel model : {SurfaceTensionModel::csf, SurfaceTensionModel::stress, SurfaceTensionModel::singularity_free}) {
    const Real still = corner_radius(model, 1e-6), contracted = corner_radius(model, 1.0);
    const char* name = surface_tension_model<2>(model).name;
    std::printf("%s: corner radius %.4f with sigma = 1e-6, %.4f with sigma = 1 (initial 0.1945)\n", name, still,
                contracted);
    EXPECT_LT(contracted, still - 0.5 * 0.025) << name;  // inward by more than half a spacing
  }
}

// The stress form keeps the total momentum to round-off while the flat interface of §6.1
// evolves (periodic box, random velocities): per step |dP| <= n_nb eps dt sum_a m_a sum_b |a_ab|
// + 2 eps sum m |v|, with the pair magnitudes |a_ab| <= m_b/(rho_a rho_b) (|p_a| + |p_b| +
// sigma (|S_a| + |S_b|)) |grad W| recomputed by brute force each step.
TEST(SurfaceTension, StressFormConservesMomentumToRoundOff) {
  const SceneConfig s = evolving_band_scene(SurfaceTensionModel::stress);
  Simulation<2> sim(s, make_particles<2>(s));
  const Kernel<QuinticSpline, 2> kernel(s.h());
  const Domain<2> domain = make_domain<2>(s);
  const Vec<2> P0 = test::total_momentum(sim.particles());
  const Real dt = 2e-4;
  Real bound = 0;
  for (int step = 0; step < 40; ++step) {
    const auto& p = sim.particles();
    const auto& g = sim.rates().interface;
    Real magnitude = 0;
    Index n_nb = 0;
    for (Index a = 0; a < p.owned; ++a) {
      const auto sa = static_cast<std::size_t>(a);
      Index count = 0;
      for_each_neighbour_brute_force<2>(a, p.position, domain, sim.model().support(), [&](Index b, const Vec<2>& r_ab, Real r2) {
        const auto sb = static_cast<std::size_t>(b);
        const Real S = capillary_stress<2>(g.normal_magnitude[sa], g.unit_normal[sa], g.reliable[sa], 0).norm() +
                       capillary_stress<2>(g.normal_magnitude[sb], g.unit_normal[sb], g.reliable[sb], 0).norm();
        magnitude += p.mass[sa] * p.mass[sb] / (p.density[sa] * p.density[sb]) *
                     (std::abs(p.pressure[sa]) + std::abs(p.pressure[sb]) + S) * kernel.grad(r_ab, std::sqrt(r2)).norm();
        ++count;
      });
      n_nb = std::max(n_nb, count);
    }
    bound += static_cast<Real>(n_nb) * eps * dt * magnitude + 2 * eps * test::momentum_magnitude(p);
    sim.step(dt);
    ASSERT_LE((test::total_momentum(sim.particles()) - P0).norm(), bound) << "step " << step;
  }
  std::printf("stress: |P - P0| = %.2e after 40 steps (bound %.2e, sum m|v| %.2e)\n",
              (test::total_momentum(sim.particles()) - P0).norm(), bound, test::momentum_magnitude(sim.particles()));
}

// The stress form's pair force (S_a + S_b) grad W is not central, so angular momentum is not
// conserved by construction. Summing r_ab x f_ab over the pairs gives the discrete torque
// exactly: tau = sigma sum_a V_a eps:(S_a M_a) with the neighbour moment M_a = sum_b V_b F(r_ab)
// r_ab (x) r_ab (F = grad W / r, curvature-stage kernel) and eps:(S M) = (S M)_21 - (S M)_12.
// S_a is symmetric, so only the deviatoric part of M_a (its anisotropy) contributes:
// |tau| <= sqrt(2) sigma sum_a V_a |S_a| |dev M_a| (Frobenius norms). On a lattice M_a is
// isotropic and tau is round-off; on a jittered drop it is the quadrature error of M_a, which
// does not shrink at fixed h/dx but does at fixed h (more neighbours per kernel): the test
// checks the identity, the bound, and that the bound falls as dx halves at fixed h = 0.03.
TEST(SurfaceTension, StressFormTorqueIsTheNeighbourMomentAnisotropy) {
  Real previous_bound = 0;
  for (Real dx : {0.02, 0.01, 0.005}) {
    const Drop drop{0.23, Vec<2>(0.437, 0.561), 0.1};
    SceneConfig scene = drop_scene(SurfaceTensionModel::stress, dx, drop);
    scene.hdx = scene.interface.hdx_normal = scene.interface.hdx_curvature = 0.03 / dx;
    const Simulation<2> sim = static_drop(scene, drop);
    const auto& p = sim.particles();
    const auto& g = sim.rates().interface;
    const Kernel<QuinticSpline, 2> kernel(sim.model().context().curvature.h);
    const Domain<2> domain = make_domain<2>(scene);
    CellGrid<2> grid(domain, kernel.support());
    std::vector<Vec<2>> sorted(p.position.begin(), p.position.end());  // positions in this grid's cell order
    const std::vector<Index> order(grid.build(sorted).begin(), grid.build(sorted).end());  // order[k]: index in p
    for (std::size_t k = 0; k < order.size(); ++k) sorted[k] = p.position[static_cast<std::size_t>(order[k])];
    Real torque = 0, identity = 0, bound = 0, magnitude = 0;
    for (std::size_t a = 0; a < static_cast<std::size_t>(p.owned); ++a) {
      const Vec<2> r = p.position[a] - drop.center;
      const Vec<2> f = p.mass[a] * sim.rates().acceleration[a];
      torque += r[0] * f[1] - r[1] * f[0];
      magnitude += r.norm() * f.norm();
    }
    for (std::size_t k = 0; k < order.size(); ++k) {
      const auto a = static_cast<std::size_t>(order[k]);  // index into p of the k-th sorted particle
      const Mat<2> S = capillary_stress<2>(g.normal_magnitude[a], g.unit_normal[a], g.reliable[a], 0);
      if (S.isZero(0)) continue;
      Mat<2> M = Mat<2>::Zero();
      grid.for_each_neighbour(static_cast<Index>(k), sorted, [&](Index b, const Vec<2>& r_ab, Real r2) {
        const auto sb = static_cast<std::size_t>(order[static_cast<std::size_t>(b)]);
        if (r2 > 0) M += (p.mass[sb] / p.density[sb]) * kernel.F(std::sqrt(r2)) * (r_ab * r_ab.transpose());
      });
      const Mat<2> SM = S * M, dev = M - 0.5 * M.trace() * Mat<2>::Identity();
      const Real V = p.mass[a] / p.density[a];
      identity += scene.physics.surface_tension.sigma * V * (SM(1, 0) - SM(0, 1));
      bound += std::sqrt(2.0) * scene.physics.surface_tension.sigma * V * S.norm() * dev.norm();
    }
    std::printf("dx %.3f (hdx %.1f): torque %+.3e, identity %+.3e, bound %.3e, sum |r x f| %.3e\n", dx, scene.hdx,
                torque, identity, bound, magnitude);
    EXPECT_NEAR(torque, identity, 1e3 * eps * magnitude);
    EXPECT_LE(std::abs(torque), bound);
    if (previous_bound > 0) {
      EXPECT_LT(bound, previous_bound);
    }
    previous_bound = bound;
  }
}

// CSF and the singularity-free form are not pairwise antisymmetric, so the total momentum
// drifts on an evolving interface (the §6.1 band with random velocities, dx = 0.02). Analysis:
// (1) the pressure (and p*) pair terms are antisymmetric, so the drift is exactly the
// time-integrated net surface-tension force, Verlet's trapezoid sum dt/2 (F_n + F_n+1), up to
// the pressure terms' round-off n_nb eps dt sum_a m_a sum_b |a_ab|; (2) that net force is the
// sum of per-particle curvature-noise forces f_a, which at worst add like independent random
// signs: |sum f_a| <= 4 sqrt(sum |f_a|^2) (four standard deviations). A systematic one-sided
// error (a bias that adds up like N rather than sqrt N) breaks (2). Measured over 100 steps:
// |P - P0| ~ 1e-7 for both, far below bound (2) (the curvature-noise forces nearly cancel).
TEST(SurfaceTension, CsfAndSingularityFreeMomentumDriftIsTheNetSurfaceForce) {
  for (SurfaceTensionModel model : {SurfaceTensionModel::csf, SurfaceTensionModel::singularity_free}) {
    const SceneConfig s = evolving_band_scene(model);
    Simulation<2> sim(s, make_particles<2>(s));
    const Kernel<QuinticSpline, 2> kernel(s.h());
    const Real dt = 2e-4;
    const Vec<2> P0 = test::total_momentum(sim.particles());
    // Net surface-tension force at the current state, with the checks' scales.
    auto surface_force = [&](Real& random_sign_bound, Real& pressure_round_off) {
      const auto& p = sim.particles();
      const NeighbourList<2>& neighbours = sim.neighbours();  // the simulation's own pairs at this state
      std::vector<Vec<2>> acc(p.position.size(), Vec<2>::Zero());
      surface_tension_model<2>(model).add_acceleration({p, neighbours, sim.rates().interface, s, sim.model().context(), 1.0}, acc);
      Vec<2> F = Vec<2>::Zero();
      Real squares = 0, magnitude = 0;
      const std::span<const Real> pressure = sim.rates().force_pressure.empty() ? std::span<const Real>(p.pressure)
                                                                                 : std::span<const Real>(sim.rates().force_pressure);
      for (std::size_t a = 0; a < static_cast<std::size_t>(p.owned); ++a) {
        F += p.mass[a] * acc[a];
        squares += (p.mass[a] * acc[a]).squaredNorm();
        neighbours.for_each_pair(static_cast<Index>(a), [&](Index b, const Vec<2>& r_ab, Real r) {
          const auto sb = static_cast<std::size_t>(b);
          if (r > 0)
            magnitude += p.mass[a] * p.mass[sb] / (p.density[a] * p.density[sb]) *
                         (std::abs(pressure[a]) + std::abs(pressure[sb])) * kernel.grad(r_ab, r).norm();
        });
      }
      random_sign_bound = 4 * std::sqrt(squares);
      pressure_round_off = 200 * eps * dt * magnitude;  // n_nb <= 200 neighbours at quintic hdx 1.5
      return F;
    };
    Real random_bound = 0, round_off = 0, round_off_next = 0, largest_ratio = 0;
    Vec<2> F = surface_force(random_bound, round_off), trapezoid = Vec<2>::Zero();
    Real budget_bound = 2 * eps * test::momentum_magnitude(sim.particles());
    for (int step = 0; step < 100; ++step) {
      sim.step(dt);
      const Vec<2> F_next = surface_force(random_bound, round_off_next);
      trapezoid += 0.5 * dt * (F + F_next);
      budget_bound += round_off + round_off_next + 2 * eps * test::momentum_magnitude(sim.particles());
      ASSERT_LE(F_next.norm(), random_bound) << "step " << step;
      largest_ratio = std::max(largest_ratio, F_next.norm() / random_bound);
      const Vec<2> drift = test::total_momentum(sim.particles()) - P0;
      ASSERT_LE((drift - trapezoid).norm(), budget_bound) << "step " << step;
      F = F_next;
      round_off = round_off_next;
    }
    std::printf("%s: |P - P0| = %.3e after 100 steps (sum m|v| %.3e), budget residual bound %.1e, "
                "largest |F| / 4 sqrt(sum f^2) = %.2e\n",
                surface_tension_model<2>(model).name, (test::total_momentum(sim.particles()) - P0).norm(),
                test::momentum_magnitude(sim.particles()), budget_bound, largest_ratio);
  }
}

// The stress applied to a vector (capillary_stress_times, what the stress sweep uses) is the
// matrix of R 4.21-4.22 times it, to round-off (a few units of 1e-16 relative), for reliable
// and unreliable normals, with and without the stabilising offset, 2D and 3D.
template <int Dim>
void check_stress_times_vector(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<Real> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    Vec<Dim> n, g;
    for (int k = 0; k < Dim; ++k) n[k] = u(rng), g[k] = u(rng);
    n.normalize();
    const Real delta = 10 * std::abs(u(rng)), offset = trial % 2 ? 12 * std::abs(u(rng)) : 0;
    const bool reliable = trial % 3 != 0;
    const Vec<Dim> expected = capillary_stress<Dim>(delta, n, reliable, offset) * g;
    const Vec<Dim> got = capillary_stress_times<Dim>(delta, n, reliable, offset, g);
    ASSERT_LE((got - expected).norm(), 8 * eps * (delta + offset) * g.norm()) << "trial " << trial;
  }
}

// The drift test above holds the pressure and viscous terms to antisymmetry; it cannot catch a
// wrong surface force (its net force comes from the same call), and its random-sign bound lets a
// one-sided bias of about 4 / sqrt(N) of each particle's force through. This one catches any bias:
// on the band with a flow of both its mirror symmetries (v_x = A sin(2 pi x / Lx) cos(2 pi y) odd
// about x = Lx / 2 and even about y = 1/2, v_y = -A cos(2 pi x / Lx) sin(2 pi y) the reverse; the
// lattice and the band are symmetric too) each particle's force is the mirror image of its
// images', so the exact net surface force is zero at every step. In floating point it is the
// round-off of the forces' n_nb-term sums (n_nb <= 100 at quintic hdx 1.5) and of the mirror
// images' eps-level asymmetry, which the flow amplifies over the 50 steps: bounded by
// 1e4 eps sum |f_a| (n_nb eps, times 100 for the amplification). A CSF force with a one-sided error of
// 1e-6 of each particle's force (a planted fault) is 1e-6 sum |f_a| off: caught.
Real largest_symmetric_net_force(const SurfaceTensionModelEntry<2>& model, SurfaceTensionModel scene_model) {
  SceneConfig s = evolving_band_scene(scene_model);
  s.initial_velocity = {};
  Particles<2> particles = make_particles<2>(s);
  const Real A = 0.05, Lx = s.domain_max[0] - s.domain_min[0];
  for (std::size_t a = 0; a < particles.position.size(); ++a) {
    const Real x = 2 * std::numbers::pi * particles.position[a][0] / Lx, y = 2 * std::numbers::pi * particles.position[a][1];
    particles.velocity[a] = Vec<2>(A * std::sin(x) * std::cos(y), -A * std::cos(x) * std::sin(y));
  }
  Simulation<2> sim(s, std::move(particles), &model);
  Real worst = 0;
  for (int step = 0; step <= 50; ++step) {
    const auto& p = sim.particles();
    std::vector<Vec<2>> acc(p.position.size(), Vec<2>::Zero());
    model.add_acceleration({p, sim.neighbours(), sim.rates().interface, s, sim.model().context(), s.physics.surface_tension.sigma},
                           acc);
    Vec<2> F = Vec<2>::Zero();
    Real total = 0;
    for (std::size_t a = 0; a < static_cast<std::size_t>(p.owned); ++a) F += p.mass[a] * acc[a], total += p.mass[a] * acc[a].norm();
    worst = std::max(worst, F.norm() / total);
    sim.step(2e-4);
  }
  return worst;
}

// CSF with a one-sided error of 1e-6 of each particle's force along x: a planted fault.
void csf_with_a_bias(const SurfaceTensionInputs<2>& in, std::span<Vec<2>> acceleration) {
  std::vector<Vec<2>> own(acceleration.size(), Vec<2>::Zero());
  surface_tension_model<2>(SurfaceTensionModel::csf).add_acceleration(in, own);
  for (std::size_t a = 0; a < own.size(); ++a) acceleration[a] += own[a] + 1e-6 * own[a].norm() * Vec<2>::UnitX();
}

TEST(SurfaceTension, NetForceOfAMirrorSymmetricFlowIsRoundOffAndABiasIsCaught) {
  for (SurfaceTensionModel model : {SurfaceTensionModel::csf, SurfaceTensionModel::singularity_free}) {
    const Real worst = largest_symmetric_net_force(surface_tension_model<2>(model), model);
    std::printf("%s: largest |sum f| / sum |f| over 50 steps %.2e (bound %.2e)\n", surface_tension_model<2>(model).name,
                worst, 1e4 * eps);
    EXPECT_LE(worst, 1e4 * eps) << surface_tension_model<2>(model).name;
  }
  static const SurfaceTensionModelEntry<2> biased{"csf_biased", csf_with_a_bias, nullptr};
  const Real worst = largest_symmetric_net_force(biased, SurfaceTensionModel::csf);
  std::printf("csf with a 1e-6 bias: %.2e\n", worst);
  EXPECT_GT(worst, 1e4 * eps);
}

TEST(SurfaceTension, StressTimesAVectorIsTheStressMatrixTimesIt) {
  check_stress_times_vector<2>(3);
  check_stress_times_vector<3>(4);
}

TEST(SurfaceTension, CapillaryTimeStepOfSection5) {
  // dx = 0.01, hdx 1.5, rho 1, sigma 1: 0.25 sqrt(h^3 / (2 pi)) = 1.8e-4 (docs/formulation.md §5).
  EXPECT_NEAR(capillary_time_step_limit(0.015, 1.0, 1.0), 1.8e-4, 0.05e-4);
  EXPECT_DOUBLE_EQ(capillary_time_step_limit(0.015, 1.0, 4.0), 0.5 * capillary_time_step_limit(0.015, 1.0, 1.0));
}

}  // namespace
}  // namespace sphst
