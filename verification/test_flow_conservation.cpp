// Conservation by construction: pairwise-antisymmetric forces keep the total momentum to
// round-off, central pressure forces keep the angular momentum, viscosities only dissipate,
// XSPH moves no momentum, and the thermal energy equation balances the kinetic energy.
#include <gtest/gtest.h>

#include <limits>

#include "flow_test_support.hpp"

namespace sphst {
namespace {

constexpr Real eps = std::numeric_limits<Real>::epsilon();

struct Variant {
  const char* name;
  DensityForm density;
  PressureForm pressure;
  ViscosityModel viscosity;
  IntegratorType integrator;
  ParticleVolume volume = ParticleVolume::mass_over_density;
};

class MomentumConservation : public ::testing::TestWithParam<Variant> {};

// Random particles with unequal masses, densities and phases in a periodic box: every step adds
// pairwise-antisymmetric impulses m_a a_ab dt = -m_b a_ba dt, so the total momentum changes
// only by rounding. Summing particle a's terms rounds by at most n_nb eps sum_b |a_ab|
// (n_nb = neighbour count), and each velocity update by eps |v|; so per step
// |dP| <= n_nb eps (dt sum_a m_a sum_b |a_ab|) + 2 eps sum_a m_a |v_a|, the bound checked here
// step by step with the magnitudes recomputed by brute force.
TEST_P(MomentumConservation, TotalMomentumStaysAtRoundOff) {
  const Variant v = GetParam();
  SceneConfig scene = test::box_scene(2, 1.0, 0.04, KernelType::quintic, 1.3, true);
  scene.physics.density = v.density;
  scene.physics.pressure = v.pressure;
  scene.physics.volume = v.volume;
  scene.physics.viscosity = v.viscosity;
  scene.physics.artificial_alpha = 0.1;
  scene.time.integrator = v.integrator;
  std::vector<Real> mu = {0, 0};
  if (v.viscosity == ViscosityModel::morris) {
    scene.phases[0].mu = 0.01;
    scene.phases[1].mu = 0.05;
    mu = {0.01, 0.05};
  }
  Simulation<2> sim(scene, test::random_particles<2>(scene, 600, 1.0, 3));
  const Domain<2> domain = make_domain<2>(scene);
  const Kernel<QuinticSpline, 2> kernel(scene.h());
  const Real dt = 2e-4;  // below the sound limit 0.25 h / (c + v) = 1.2e-3 and the force limit
  const Vec<2> P0 = test::total_momentum(sim.particles());
  Real bound = 0, worst_ratio = 0;
  for (int step = 0; step < 100; ++step) {
    const test::ForceScales scales = test::pair_force_scales(sim.particles(), domain, kernel, mu, 0.1, 10.0);
    const Real evaluations = v.integrator == IntegratorType::pec ? 2 : 1;
    bound += evaluations * (static_cast<Real>(scales.max_neighbours) * eps * dt * scales.momentum +
                            2 * eps * test::momentum_magnitude(sim.particles()));
    sim.step(dt);
    const Real drift = (test::total_momentum(sim.particles()) - P0).norm();
    ASSERT_LE(drift, bound) << "step " << step;
    worst_ratio = std::max(worst_ratio, drift / bound);
  }
  // The drift relative to the momentum scale, for the record.
  std::cout << v.name << ": |P - P0| / sum m|v| = " << (test::total_momentum(sim.particles()) - P0).norm() / test::momentum_magnitude(sim.particles())
            << " after 100 steps; at most " << worst_ratio << " of the round-off bound\n";
  EXPECT_GT(test::momentum_magnitude(sim.particles()), 0);
}

INSTANTIATE_TEST_SUITE_P(
    Flow, MomentumConservation,
    ::testing::Values(
        Variant{"symmetric_morris_summation_verlet", DensityForm::summation, PressureForm::symmetric, ViscosityModel::morris, IntegratorType::verlet},
        Variant{"rho2_artificial_continuity_verlet", DensityForm::continuity, PressureForm::rho2, ViscosityModel::artificial, IntegratorType::verlet},
        Variant{"symmetric_inviscid_continuity_pec", DensityForm::continuity, PressureForm::symmetric, ViscosityModel::none, IntegratorType::pec},
        Variant{"rho2_morris_summation_pec", DensityForm::summation, PressureForm::rho2, ViscosityModel::morris, IntegratorType::pec},
        Variant{"hu_adams_morris_number_summation_verlet", DensityForm::summation, PressureForm::hu_adams,
                ViscosityModel::morris, IntegratorType::verlet, ParticleVolume::inverse_number_density},
        Variant{"hu_adams_artificial_number_continuity_pec", DensityForm::continuity, PressureForm::hu_adams,
                ViscosityModel::artificial, IntegratorType::pec, ParticleVolume::inverse_number_density}),
    [](const auto& info) { return std::string(info.param.name); });

// Pressure forces are central (along r_ab) in every form, so on a free cloud (open axes) they
// exert no net torque, and velocity Verlet conserves the angular momentum of central forces
// exactly; only rounding remains: per step |dL| <= n_nb eps dt sum_a m_a |x_a| sum_b |a_ab|
// + 3 eps sum_a m_a |x_a| |v_a|.
TEST(AngularMomentum, PressureForcesOnAFreeCloud) {
  for (PressureForm form : {PressureForm::symmetric, PressureForm::rho2, PressureForm::hu_adams}) {
    SceneConfig scene = test::box_scene(2, 1.0, 0.04, KernelType::cubic, 1.5, false);
    scene.physics.pressure = form;
    Particles<2> cloud = test::random_particles<2>(scene, 500, 0.5, 9);
    for (auto& x : cloud.position) x -= Vec<2>(0.5, 0.5);  // about the origin
    Simulation<2> sim(scene, std::move(cloud));
    const Domain<2> domain = make_domain<2>(scene);
    const Kernel<CubicSpline, 2> kernel(scene.h());
    auto angular = [&] {
      Real L = 0, scale = 0;
      const auto& p = sim.particles();
      for (std::size_t a = 0; a < static_cast<std::size_t>(p.owned); ++a) {
        L += p.mass[a] * (p.position[a][0] * p.velocity[a][1] - p.position[a][1] * p.velocity[a][0]);
        scale += p.mass[a] * p.position[a].norm() * p.velocity[a].norm();
      }
      return std::pair{L, scale};
    };
    const Real L0 = angular().first;
    Real bound = 0;
    for (int step = 0; step < 100; ++step) {
      const test::ForceScales scales = test::pair_force_scales(sim.particles(), domain, kernel, {0, 0}, 0, 10);
      bound += static_cast<Real>(scales.max_neighbours) * eps * 2e-4 * scales.angular + 3 * eps * angular().second;
      sim.step(2e-4);
      ASSERT_LE(std::abs(angular().first - L0), bound) << "step " << step;
    }
    EXPECT_GT(angular().second, 0);
  }
}

// Evaluates once at t = 0 with continuity density at rho0, so the pressure vanishes and the
// acceleration is the viscous one alone; returns the rate of change of kinetic energy.
Real viscous_power(ViscosityModel model) {
  SceneConfig scene = test::box_scene(2, 1.0, 0.04, KernelType::quintic, 1.5, true);
  scene.physics.density = DensityForm::continuity;
  scene.physics.viscosity = model;
  scene.physics.artificial_alpha = 0.1;
  if (model == ViscosityModel::morris) scene.phases = {{"a", 1.0, 10.0, 0.02}, {"b", 2.0, 10.0, 0.1}};
  Particles<2> p = test::random_particles<2>(scene, 600, 1.0, 5);
  for (std::size_t a = 0; a < p.density.size(); ++a) p.density[a] = scene.phases[static_cast<std::size_t>(p.phase[a])].rho0;
  Simulation<2> sim(scene, std::move(p));
  Real power = 0;
  for (std::size_t a = 0; a < static_cast<std::size_t>(sim.particles().owned); ++a) {
    EXPECT_EQ(sim.particles().pressure[a], 0.0);
    power += sim.particles().mass[a] * sim.particles().velocity[a].dot(sim.rates().acceleration[a]);
  }
  return power;
}

// Both viscosities only remove kinetic energy: Morris' because r_ab . grad W_ab <= 0 makes the
// symmetrised sum -1/2 sum m_a m_b (...) |v_ab|^2 <= 0; Monaghan's because it acts only on
// approaching pairs and then opposes their approach.
TEST(Viscosity, MorrisAndArtificialOnlyDissipate) {
  EXPECT_LT(viscous_power(ViscosityModel::morris), 0);
  EXPECT_LT(viscous_power(ViscosityModel::artificial), 0);
  EXPECT_EQ(viscous_power(ViscosityModel::none), 0);  // no pressure, no viscosity: no force at all
}

// XSPH's correction is antisymmetric in the pair (m_a m_b v_ba W / rho_ab), so the mass-weighted
// corrections sum to zero (moving particles with it transports no momentum), and it vanishes
// for a uniform velocity.
TEST(Xsph, MovesNoMomentumAndVanishesForUniformFlow) {
  SceneConfig scene = test::box_scene(2, 1.0, 0.04, KernelType::quintic, 1.5, true);
  scene.physics.xsph = 0.5;
  Simulation<2> sim(scene, test::random_particles<2>(scene, 600, 1.0, 11));
  Vec<2> sum = Vec<2>::Zero();
  Real scale = 0;
  const auto& p = sim.particles();
  for (std::size_t a = 0; a < static_cast<std::size_t>(p.owned); ++a) {
    sum += p.mass[a] * sim.rates().xsph_velocity[a];
    scale += p.mass[a] * sim.rates().xsph_velocity[a].norm();
  }
  EXPECT_GT(scale, 0);
  EXPECT_LE(sum.norm(), 100 * eps * scale);  // n_nb (~70) roundings of terms bounded by the scale

  Particles<2> uniform = test::random_particles<2>(scene, 600, 1.0, 11);
  for (auto& v : uniform.velocity) v = Vec<2>(0.3, -0.2);
  Simulation<2> flat(scene, std::move(uniform));
  for (const auto& dv : flat.rates().xsph_velocity) EXPECT_EQ(dv, Vec<2>::Zero());
}

// With the p/rho^2 pressure form, the symmetric thermal energy equation (R 2.19) returns to
// u exactly the work the pressure does on the velocities: sum m v.a + sum m du/dt = 0 pairwise.
TEST(ThermalEnergy, BalancesTheKineticEnergyOfPressureWork) {
  SceneConfig scene = test::box_scene(2, 1.0, 0.04, KernelType::wendland_c4, 1.5, true);
  scene.physics.pressure = PressureForm::rho2;
  scene.physics.thermal_energy = true;
  Simulation<2> sim(scene, test::random_particles<2>(scene, 600, 1.0, 13));
  const auto& p = sim.particles();
  Real kinetic_power = 0, thermal_power = 0, scale = 0;
  for (std::size_t a = 0; a < static_cast<std::size_t>(p.owned); ++a) {
    kinetic_power += p.mass[a] * p.velocity[a].dot(sim.rates().acceleration[a]);
    thermal_power += p.mass[a] * sim.rates().energy_rate[a];
    scale += p.mass[a] * std::abs(sim.rates().energy_rate[a]) + p.mass[a] * std::abs(p.velocity[a].dot(sim.rates().acceleration[a]));
  }
  EXPECT_GT(std::abs(thermal_power), 1e3 * eps * scale);  // the test is not trivially zero
  EXPECT_LE(std::abs(kinetic_power + thermal_power), 200 * eps * scale);
}

}  // namespace
}  // namespace sphst
