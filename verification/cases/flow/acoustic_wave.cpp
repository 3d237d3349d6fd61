#include "acoustic_wave.hpp"

#include <numbers>
#include <vector>

#include "lattice_dispersion.hpp"
#include "run/simulation.hpp"
#include "run/time_loop.hpp"
#include "setup/make_particles.hpp"

namespace sphst::flow_cases {

AcousticResult run_acoustic_wave(int n, KernelType kernel_type, double hdx) {
  constexpr Real c = 10, rho0 = 1, U = 1e-3 * c;
  const Real k = 2 * std::numbers::pi, dx = 1.0 / n;
  const int rows = 16;
  SceneConfig scene;
  scene.dim = 2;
  scene.domain_max = {1, rows * dx, 0};
  scene.periodic = {true, true, false};
  scene.dx = dx;
  scene.kernel = kernel_type;
  scene.hdx = hdx;
  scene.phases = {{"gas", rho0, c, 0}};
  Particles<2> p = make_particles<2>(scene);  // the cell-centred lattice of the strip
  for (std::size_t a = 0; a < p.position.size(); ++a) p.velocity[a] = Vec<2>(U * std::cos(k * p.position[a][0]), 0);
  Simulation<2> sim(scene, std::move(p));

  AcousticResult result;
  result.n = n;
  result.dt = 0.5 * smallest_limit(sim.time_step_limits(U)).dt;
  result.omega_dt = c * k * result.dt;
  result.lattice_speed_ratio = with_kernel<2>(kernel_type, scene.h(), [&](const auto& kernel) {
    return lattice_sound_speed_factor<2>(kernel, dx, k);
  });
  auto amplitude = [&] {
    const auto& q = sim.particles();
    Real num = 0, den = 0;
    for (std::size_t a = 0; a < static_cast<std::size_t>(q.owned); ++a) {
      const Real w = std::cos(k * q.position[a][0]);
      num += q.mass[a] * q.velocity[a][0] * w;
      den += q.mass[a] * w * w;
    }
    return num / den;
  };
  // Zero crossings of A(t) by linear interpolation; they are T/2 apart (four in two periods).
  std::vector<Real> crossings;
  crossings.reserve(8);
  Real previous = amplitude();
  const TimeLoop loop{.t_end = 2 / c, .blowup_ke_factor = scene.time.blowup_ke_factor, .fixed_dt = result.dt};
  run_time_loop(sim, loop, [&](const StepReport& s) {
    const Real current = amplitude();
    if ((previous > 0) != (current > 0)) crossings.push_back(s.t - s.dt * current / (current - previous));
    previous = current;
  });
  const Real half_period = (crossings.back() - crossings.front()) / static_cast<Real>(crossings.size() - 1);
  result.measured_speed_ratio = (std::numbers::pi / half_period) / (c * k);
  return result;
}

}  // namespace sphst::flow_cases
