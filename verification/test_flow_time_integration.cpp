// Time integration: the energy error of velocity Verlet shrinks as dt^2 on a conservative
// semi-discrete system, and the predictor-corrector keeps its energy error bounded too.
#include <gtest/gtest.h>

#include <cmath>

#include "flow_test_support.hpp"
#include "setup/make_particles.hpp"

namespace sphst {
namespace {

// Total energy (kinetic + compressional) is conserved by the semi-discrete equations only with
// summation density, the p/rho^2 pressure form, no viscosity and no XSPH (FORMULATION.md §2);
// a symplectic integrator then has an energy error O(dt^2). Random velocities of speed 1
// (Mach 0.1) in a periodic box make the energy exchange between kinetic and compressional.
Real max_energy_error(Real dt, IntegratorType integrator) {
  SceneConfig scene = test::box_scene(2, 0.5, 0.02, KernelType::quintic, 1.3, true);
  scene.phases = {{"fluid", 1.0, 10.0, 0.0}};
  scene.physics.pressure = PressureForm::rho2;
  scene.time.integrator = integrator;
  scene.initial_velocity = {InitialVelocityConfig::Type::random, 1.0, 1};
  Simulation<2> sim(scene, make_particles<2>(scene));  // 25 x 25 lattice
  const Real e0 = sim.diagnostics().total_energy();
  Real worst = 0;
  const int steps = static_cast<int>(std::lround(0.04 / dt));
  for (int s = 0; s < steps; ++s) {
    sim.step(dt);
    worst = std::max(worst, std::abs(sim.diagnostics().total_energy() - e0));
  }
  return worst / e0;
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

}  // namespace
}  // namespace sphst
