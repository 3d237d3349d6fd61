#pragma once
// Decaying Taylor-Green vortex (2D, periodic unit box): u = -U cos(kx) sin(ky),
// v = U sin(kx) cos(ky), k = 2 pi; the kinetic energy decays as exp(-4 nu k^2 t).
// U = 0.1, c = 1 (Mach 0.1), nu = 0.1 (Re = U L / nu = 1), t_end = 0.1 (KE falls e^-1.6),
// summation density, symmetric pressure, Morris viscosity, velocity Verlet at 0.9 x the
// automatic time step. The measured decay rate (least-squares slope of ln KE) is compared
// with the analytic rate and with the rate the discrete operators predict on the lattice.
#include "kernels/kernel_type.hpp"

namespace sphst::flow_cases {

struct TaylorGreenResult {
  int n = 0;                    // particles per side
  double measured_rate = 0;     // -d ln KE / dt, fitted
  double analytic_rate = 0;     // 4 nu k^2
  double lattice_rate = 0;      // 2 nu Lambda(k) with Verlet's per-step factor (lattice_dispersion.hpp)
  double dt = 0;
  long steps = 0;
  double particle_steps_per_second = 0;
  double error() const { return std::abs(measured_rate - analytic_rate) / analytic_rate; }
  double error_vs_lattice() const { return std::abs(measured_rate - lattice_rate) / lattice_rate; }
};

TaylorGreenResult run_taylor_green(int n, KernelType kernel, double hdx);

}  // namespace sphst::flow_cases
