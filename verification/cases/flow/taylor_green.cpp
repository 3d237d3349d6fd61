#include "taylor_green.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <vector>

#include "lattice_dispersion.hpp"
#include "run/simulation.hpp"
#include "run/time_loop.hpp"
#include "setup/make_particles.hpp"

namespace sphst::flow_cases {

TaylorGreenResult run_taylor_green(int n, KernelType kernel_type, double hdx) {
  constexpr Real U = 0.1, c = 1.0, nu = 0.1, rho0 = 1.0, t_end = 0.1;
  const Real k = 2 * std::numbers::pi, dx = 1.0 / n;
  SceneConfig scene;
  scene.dim = 2;
  scene.domain_max = {1, 1, 0};
  scene.periodic = {true, true, false};
  scene.dx = dx;
  scene.kernel = kernel_type;
  scene.hdx = hdx;
  scene.phases = {{"fluid", rho0, c, nu * rho0}};
  scene.physics.viscosity = ViscosityModel::morris;
  scene.t_end = t_end;

  Particles<2> p = make_particles<2>(scene);  // the cell-centred lattice of the box
  for (std::size_t a = 0; a < p.position.size(); ++a) {
    const Real x = p.position[a][0], y = p.position[a][1];
    p.velocity[a] = Vec<2>(-U * std::cos(k * x) * std::sin(k * y), U * std::sin(k * x) * std::cos(k * y));
  }
  Simulation<2> sim(scene, std::move(p));

  TaylorGreenResult result;
  result.n = n;
  result.analytic_rate = 4 * nu * k * k;
  result.dt = 0.9 * smallest_limit(sim.time_step_limits(U)).dt;
  const Real lambda = nu * with_kernel<2>(kernel_type, scene.h(), [&](const auto& kernel) {
    return morris_viscous_eigenvalue<2>(kernel, dx, Vec<2>(k, k));
  });
  // Verlet's two half kicks multiply v by (1 - lambda dt/2)^2 per step, so KE by its square.
  result.lattice_rate = -4 * std::log(1 - 0.5 * lambda * result.dt) / result.dt;

  std::vector<double> t{0}, ln_ke{std::log(sim.diagnostics().kinetic_energy)};
  const auto samples = static_cast<std::size_t>(std::ceil(t_end / result.dt)) + 2;  // the steps, t = 0 and a round-off step
  t.reserve(samples);
  ln_ke.reserve(samples);
  const auto start = std::chrono::steady_clock::now();
  const TimeLoop loop{.t_end = t_end, .blowup_ke_factor = scene.time.blowup_ke_factor, .fixed_dt = result.dt};
  result.steps = run_time_loop(sim, loop, [&](const StepReport& s) {
                   t.push_back(s.t);
                   ln_ke.push_back(std::log(s.diagnostics.kinetic_energy));
                 }).step;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.particle_steps_per_second = static_cast<double>(result.steps) * n * n / seconds;

  // Least-squares slope of ln KE against t.
  double mt = 0, my = 0;
  for (std::size_t i = 0; i < t.size(); ++i) { mt += t[i] / t.size(); my += ln_ke[i] / t.size(); }
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < t.size(); ++i) { sxy += (t[i] - mt) * (ln_ke[i] - my); sxx += (t[i] - mt) * (t[i] - mt); }
  result.measured_rate = -sxy / sxx;
  return result;
}

}  // namespace sphst::flow_cases
