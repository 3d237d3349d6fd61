// Time integration: the energy error of velocity Verlet shrinks as dt^2 on a conservative
// semi-discrete system, and the predictor-corrector keeps its energy error bounded too.
#include <gtest/gtest.h>

#include <cmath>

#include "flow_test_support.hpp"
#include "setup/make_particles.hpp"

namespace sphst {
namespace {

// Total energy (kinetic + compressional) is conserved by the semi-discrete equations only with
// summation density, the p/rho^2 pressure form, no viscosity and no XSPH (docs/formulation.md §2);
// a symplectic integrator then has an energy error O(dt^2). Random velocities of speed 1
// (Mach 0.1) in a periodic box make the energy exchange between kinetic and compressional.
SceneConfig one_phase_box() {
  SceneConfig scene = test::box_scene(2, 0.5, 0.02, KernelType::quintic, 1.3, true);  // 25 x 25 lattice
  scene.phases = {{"fluid", 1.0, 10.0, 0.0}};
  scene.physics.pressure = PressureForm::rho2;
  return scene;
}

// The same conservation with number-density summation and the Hu & Adams (2006) pressure form
// (pair_terms.hpp: d/dt sum m u(rho) = sum_ab p_a V_a^2 v_ab . grad W_ab cancels the pressure
// work exactly whatever the masses), tried where it matters: a band of density 1 in a fluid of
// density 1e-3 with equal bulk moduli rho0 c^2 (c = 10 and 10 sqrt(1000)).
SceneConfig ratio_1000_band() {
  SceneConfig scene = test::box_scene(2, 0.5, 0.02, KernelType::quintic, 1.3, true);
  scene.phases = {{"air", 1e-3, 10.0 * std::sqrt(1000.0), 0.0}, {"water", 1.0, 10.0, 0.0}};
  scene.regions = {test::band_region(0.125, 0.375)};
  scene.physics.volume = ParticleVolume::inverse_number_density;
  scene.physics.pressure = PressureForm::hu_adams;
  return scene;
}

// max |B - B0| / B0 over `steps` steps of dt, B the energy budget (total energy plus viscous
// dissipation: the total energy alone without viscosity); `dissipated`: D / B0 at the end.
Real max_energy_error(SceneConfig scene, Real dt, int steps, IntegratorType integrator, Real* dissipated = nullptr) {
  scene.time.integrator = integrator;
  scene.initial_velocity = {InitialVelocityConfig::Type::random, 1.0, 1};
  Simulation<2> sim(scene, make_particles<2>(scene));
  const Real e0 = sim.diagnostics().energy_budget();
  Real worst = 0;
  for (int s = 0; s < steps; ++s) {
    sim.step(dt);
    worst = std::max(worst, std::abs(sim.diagnostics().energy_budget() - e0));
  }
  if (dissipated) *dissipated = sim.diagnostics().viscous_dissipation / e0;
  return worst / e0;
}

Real max_energy_error(Real dt, IntegratorType integrator) {
  return max_energy_error(one_phase_box(), dt, static_cast<int>(std::lround(0.04 / dt)), integrator);
}

TEST(TimeIntegration, VerletEnergyErrorShrinksAsDtSquared) {
  // dt from 0.7 of the sound limit 0.25 h / (c + v) = 5.9e-4 down by halves.
  const Real e1 = max_energy_error(4e-4, IntegratorType::verlet);
  const Real e2 = max_energy_error(2e-4, IntegratorType::verlet);
  const Real e3 = max_energy_error(1e-4, IntegratorType::verlet);
  const Real order12 = std::log2(e1 / e2), order23 = std::log2(e2 / e3);
  std::cout << "Verlet max |E - E0|/E0: " << e1 << ", " << e2 << ", " << e3 << "; observed orders " << order12 << ", "
            << order23 << "\n";
  // Theory: 2 for a symplectic second-order method; the margin 0.25 allows the
  // pre-asymptotic range (and e3 >> round-off: N eps ~ 1e-13).
  EXPECT_NEAR(order12, 2.0, 0.25);
  EXPECT_NEAR(order23, 2.0, 0.25);
  EXPECT_GT(e3, 1e-10);
}

TEST(TimeIntegration, PredictorCorrectorEnergyErrorIsSecondOrder) {
  const Real e1 = max_energy_error(4e-4, IntegratorType::pec);
  const Real e2 = max_energy_error(2e-4, IntegratorType::pec);
  const Real order = std::log2(e1 / e2);
  std::cout << "PEC max |E - E0|/E0: " << e1 << ", " << e2 << "; observed order " << order << "\n";
  EXPECT_GT(order, 1.75);  // midpoint: second order (not symplectic, so no bounded-error guarantee)
}

// With Morris viscosity (mu = 0.01: the random lattice-scale motion loses most of its kinetic energy
// by t = 0.04) the energy lost equals the viscous dissipation D to the integrator's order: the budget
// E + D errs by O(dt^2) with Verlet and the predictor-corrector alike (docs/formulation.md §2), while D
// itself is O(1) of the energy, so leaving it out would fail by orders of magnitude.
TEST(TimeIntegration, EnergyLostEqualsViscousDissipationToSecondOrder) {
  SceneConfig scene = one_phase_box();
  scene.phases[0].mu = 0.01;
  scene.physics.viscosity = ViscosityModel::morris;
  // dt from 0.7 of the sound limit down by halves (the predictor-corrector, whose error is not yet
  // asymptotic there, from half of it) to t = 0.04.
  for (IntegratorType integrator : {IntegratorType::verlet, IntegratorType::pec}) {
    const int n = integrator == IntegratorType::verlet ? 100 : 200;
    Real d1 = 0, d3 = 0;
    const Real e1 = max_energy_error(scene, 0.04 / n, n, integrator, &d1);
    const Real e2 = max_energy_error(scene, 0.02 / n, 2 * n, integrator);
    const Real e3 = max_energy_error(scene, 0.01 / n, 4 * n, integrator, &d3);
    const Real order12 = std::log2(e1 / e2), order23 = std::log2(e2 / e3);
    std::cout << (integrator == IntegratorType::verlet ? "Verlet" : "PEC") << ", mu 0.01: D/E0 = " << d1 << " ... " << d3
              << "; max |E + D - E0|/E0 = " << e1 << ", " << e2 << ", " << e3 << "; observed orders " << order12 << ", "
              << order23 << "\n";
    EXPECT_GT(d3, 0.1);                   // the viscosity takes a good part of the energy
    EXPECT_LT(e1, 1e-2 * d1);             // and the budget holds far below that
    EXPECT_NEAR(order12, 2.0, 0.25);      // second order, as without viscosity above
    EXPECT_NEAR(order23, 2.0, 0.25);
    EXPECT_GT(e3, 1e-10);
  }
}

TEST(TimeIntegration, NumberDensityHuAdamsConservesEnergyAtDensityRatio1000) {
  // dt from 0.7 of the light phase's sound limit 0.25 h / (c + v) = 2.05e-5 down by halves, over
  // the same time (100 steps of the largest).
  const Real dt1 = 1.4e-5, t = 100 * dt1;
  const Real e1 = max_energy_error(ratio_1000_band(), dt1, 100, IntegratorType::verlet);
  const Real e2 = max_energy_error(ratio_1000_band(), dt1 / 2, 200, IntegratorType::verlet);
  const Real e3 = max_energy_error(ratio_1000_band(), dt1 / 4, 400, IntegratorType::verlet);
  const Real order12 = std::log2(e1 / e2), order23 = std::log2(e2 / e3);
  std::cout << "ratio 1000, number density, Hu & Adams pressure, to t = " << t << ": max |E - E0|/E0 " << e1 << ", "
            << e2 << ", " << e3 << "; observed orders " << order12 << ", " << order23 << "\n";
  EXPECT_NEAR(order12, 2.0, 0.25);  // as for one phase above
  EXPECT_NEAR(order23, 2.0, 0.25);
  EXPECT_GT(e3, 1e-10);
}

}  // namespace
}  // namespace sphst
