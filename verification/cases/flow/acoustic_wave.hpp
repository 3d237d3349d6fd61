#pragma once
// Standing sound wave (EOS check): a periodic strip 1 x H (H = 16 dx), u = U cos(2 pi x),
// U = 1e-3 c (linear), c = 10, inviscid, summation density, symmetric pressure, Verlet at
// 0.5 x the automatic time step, for two periods T = 1/c. The mode amplitude
// A(t) = sum m u cos(kx) / sum m cos^2(kx) oscillates as cos(omega t); omega comes from its
// zero crossings and is compared with c k and with the lattice prediction.
#include <cmath>

#include "kernels/kernel_type.hpp"

namespace sphst::flow_cases {

struct AcousticResult {
  int n = 0;
  double measured_speed_ratio = 0;  // omega / (c k)
  double lattice_speed_ratio = 0;   // |G| / (S0 k) (lattice_dispersion.hpp)
  double dt = 0;
  double omega_dt = 0;
  double error() const { return std::abs(measured_speed_ratio - 1); }
  double error_vs_lattice() const { return std::abs(measured_speed_ratio - lattice_speed_ratio) / lattice_speed_ratio; }
};

AcousticResult run_acoustic_wave(int n, KernelType kernel, double hdx);

}  // namespace sphst::flow_cases
