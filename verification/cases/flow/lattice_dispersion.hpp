#pragma once
// What the SPH operators do to one Fourier mode on a perfect periodic square lattice: the
// exact semi-discrete decay rate of Morris' viscosity and sound speed of the pressure
// gradient, as lattice sums. The flow cases compare their measured rates with these (the time
// integration and the nonlinear terms are all that is left) and with the continuum values
// (the spatial discretisation error, which must converge).
#include <array>
#include <cmath>

#include "kernels/kernel.hpp"

namespace sphst::flow_cases {

// Calls fn(r) for every lattice offset r within the support (the origin excluded).
template <int Dim, class Kernel, class Fn>
void for_each_lattice_offset(const Kernel& kernel, Real dx, Fn&& fn) {
  const int reach = static_cast<int>(std::ceil(kernel.support() / dx));
  std::array<int, Dim> i{};
  i.fill(-reach);
  while (true) {
    Vec<Dim> r;
    for (int k = 0; k < Dim; ++k) r[k] = i[k] * dx;
    if (r.squaredNorm() > 0 && r.norm() < kernel.support()) fn(r);
    int k = 0;
    while (k < Dim && ++i[k] > reach) i[k++] = -reach;
    if (k == Dim) break;
  }
}

// S0 = dx^d sum_b W(r_b) (the lattice's summation density over rho0), including r = 0.
template <int Dim, class Kernel>
Real lattice_density_factor(const Kernel& kernel, Real dx) {
  Real S0 = std::pow(dx, Dim) * kernel.W(0);
  for_each_lattice_offset<Dim>(kernel, dx, [&](const Vec<Dim>& r) { S0 += std::pow(dx, Dim) * kernel.W(r.norm()); });
  return S0;
}

// Morris viscosity (R 4.7) on the mode v e^{i k.x} with rho = rho0 S0 (summation density on
// the lattice) and mu = nu rho0: dv/dt = -nu Lambda v with
// Lambda = -(2/S0^2) dx^d sum_b F(r) r^2/(r^2 + eta^2) (1 - cos k.r)  (-> |k|^2 as h -> 0).
template <int Dim, class Kernel>
Real morris_viscous_eigenvalue(const Kernel& kernel, Real dx, const Vec<Dim>& k) {
  const Real S0 = lattice_density_factor<Dim>(kernel, dx), eta2 = 0.01 * kernel.h() * kernel.h();
  Real sum = 0;
  for_each_lattice_offset<Dim>(kernel, dx, [&](const Vec<Dim>& r) {
    const Real r2 = r.squaredNorm();
    sum += kernel.F(r.norm()) * r2 / (r2 + eta2) * (1 - std::cos(k.dot(r)));
  });
  return -2 * std::pow(dx, Dim) * sum / (S0 * S0);
}

// Summation density with the symmetric pressure force (R 4.1, 4.6) on a longitudinal mode
// along x: omega = c |G| / S0 with G = dx^d sum_b dW/dx(r) sin(k r_x)  (-> -k as h -> 0).
template <int Dim, class Kernel>
Real lattice_sound_speed_factor(const Kernel& kernel, Real dx, Real k) {
  const Real S0 = lattice_density_factor<Dim>(kernel, dx);
  Real G = 0;
  for_each_lattice_offset<Dim>(kernel, dx, [&](const Vec<Dim>& r) {
    G += std::pow(dx, Dim) * kernel.F(r.norm()) * r[0] * std::sin(k * r[0]);
  });
  return std::abs(G) / (S0 * k);  // omega / (c k)
}

}  // namespace sphst::flow_cases
