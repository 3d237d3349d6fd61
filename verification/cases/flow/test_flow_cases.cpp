// Short versions of the flow verification cases (the full sweeps: `flow_study`, label "study").
// Each measured rate is compared with two references: the continuum value, and the exact
// value of the discrete SPH operators on the lattice (lattice_dispersion.hpp), which
// separates the spatial discretisation error from everything else.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "acoustic_wave.hpp"
#include "lattice_dispersion.hpp"
#include "taylor_green.hpp"

namespace sphst::flow_cases {
namespace {

// Taylor-Green, quintic hdx 1.5. The lattice prediction is linear and incompressible; what it
// leaves out (compressibility, advection of the particles) is of order Ma^2 = (U/c)^2 = 1 %.
// The lattice operator's own error does not vanish at fixed hdx (its lattice moments are off
// by a fixed amount, like S0 - 1): the study shows the plateau (about 0.9 % for quintic
// hdx 1.5); so the analytic error is bounded by the lattice operator's error plus Ma^2.
TEST(TaylorGreen, DecayRateMatchesTheDiscreteOperatorAndTheAnalyticRate) {
  constexpr double mach2 = 0.01;
  for (int n : {32, 64}) {
    const TaylorGreenResult r = run_taylor_green(n, KernelType::quintic, 1.5);
    const double lattice_error = std::abs(r.lattice_rate - r.analytic_rate) / r.analytic_rate;
    std::printf("n %d: KE decay rate %.5f, analytic 4 nu k^2 = %.5f (error %.2f %%), lattice %.5f (%.2f %%)\n", n,
                r.measured_rate, r.analytic_rate, 100 * r.error(), r.lattice_rate, 100 * r.error_vs_lattice());
    EXPECT_LE(r.error_vs_lattice(), mach2) << n;
    EXPECT_LE(r.error(), lattice_error + mach2) << n;
  }
}

// Standing sound wave, quintic hdx 1.5. Against the lattice prediction, what remains is
// Verlet's frequency error (omega dt)^2/24, the uniform background pressure c^2 rho0 (S0 - 1)
// that the prediction leaves out (relative at most 2 |S0 - 1|, S0 the lattice density factor)
// and the nonlinearity (U/c)^2 = 1e-6. Against c k, the error is the kernel's smoothing, second
// order in k h: the observed order between n = 25 and 50 must be 2 (+- 0.2) (the study: 1.98, 2.00, 2.00 up to n = 200).
TEST(AcousticWave, SoundSpeedMatchesTheDiscreteOperatorAndConvergesAtSecondOrder) {
  const AcousticResult coarse = run_acoustic_wave(25, KernelType::quintic, 1.5);
  const AcousticResult fine = run_acoustic_wave(50, KernelType::quintic, 1.5);
  for (const AcousticResult& r : {coarse, fine}) {
    const Real S0 = lattice_density_factor<2>(Kernel<QuinticSpline, 2>(1.5 / r.n), 1.0 / r.n);
    const double bound = r.omega_dt * r.omega_dt / 24 + 2 * std::abs(S0 - 1) + 1e-6;
    std::printf("n %d: c_measured / c = %.6f (error %.2e), lattice %.6f (%.2e, bound %.2e)\n", r.n, r.measured_speed_ratio,
                r.error(), r.lattice_speed_ratio, r.error_vs_lattice(), bound);
    EXPECT_LE(r.error_vs_lattice(), bound) << r.n;
  }
  const double order = std::log2(coarse.error() / fine.error());
  std::printf("observed order %.3f\n", order);
  EXPECT_NEAR(order, 2.0, 0.2);
}

}  // namespace
}  // namespace sphst::flow_cases
