#include "setup/initial_velocity.hpp"

#include <cmath>
#include <numbers>
#include <random>

namespace sphst {
namespace {

// Uniform in [0, 1) from the top 53 bits: identical on every platform.
Real uniform01(std::mt19937_64& rng) { return static_cast<Real>(rng() >> 11) * 0x1.0p-53; }

template <int Dim>
Vec<Dim> random_direction(std::mt19937_64& rng) {
  const Real phi = 2 * std::numbers::pi * uniform01(rng);
  if constexpr (Dim == 2) {
    return Vec<Dim>(std::cos(phi), std::sin(phi));
  } else {
    const Real z = 2 * uniform01(rng) - 1;  // uniform on the sphere (Archimedes)
    const Real s = std::sqrt(1 - z * z);
    return Vec<Dim>(s * std::cos(phi), s * std::sin(phi), z);
  }
}

}  // namespace

template <int Dim>
void assign_random_velocities(std::span<Vec<Dim>> velocity, std::span<const Real> mass, Real speed,
                              std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Vec<Dim> momentum = Vec<Dim>::Zero();
  Real total_mass = 0;
  for (std::size_t i = 0; i < velocity.size(); ++i) {
    velocity[i] = speed * random_direction<Dim>(rng);
    momentum += mass[i] * velocity[i];
    total_mass += mass[i];
  }
  const Vec<Dim> mean = momentum / total_mass;
  for (auto& v : velocity) v -= mean;
}

Vec<2> oscillating_rod_velocity(const Vec<2>& position, const Vec<2>& center, Real V0, Real r0) {
  const Vec<2> d = position - center;
  const Real r = d.norm();
  if (r == 0) return Vec<2>::Zero();
  const Real decay = V0 * std::exp(-r / r0) / r0;
  return Vec<2>(decay * d[0] * (1 - d[1] * d[1] / (r0 * r)), -decay * d[1] * (1 - d[0] * d[0] / (r0 * r)));
}

template <int Dim>
Vec<Dim> drop_mode2_velocity(const Vec<Dim>& position, const Vec<Dim>& center, Real radius, Real U) {
  const Vec<Dim> x = position - center;
  Vec<Dim> grad_P = -x * (Dim == 2 ? 2 : 1);  // P = x^2 - y^2 (2D), x^2 - (y^2 + z^2)/2 (3D)
  grad_P[0] = 2 * x[0];
  const Real P = 0.5 * x.dot(grad_P), A = U / (2 * radius), r2 = x.squaredNorm();
  if (r2 < radius * radius) return A * grad_P;
  constexpr int m = Dim + 2;
  const Real B = -2 * A * std::pow(radius, m) / Dim, r_m = std::pow(r2, -0.5 * m);
  return B * r_m * (grad_P - m * P / r2 * x);
}

template void assign_random_velocities<2>(std::span<Vec<2>>, std::span<const Real>, Real, std::uint64_t);
template void assign_random_velocities<3>(std::span<Vec<3>>, std::span<const Real>, Real, std::uint64_t);
template Vec<2> drop_mode2_velocity<2>(const Vec<2>&, const Vec<2>&, Real, Real);
template Vec<3> drop_mode2_velocity<3>(const Vec<3>&, const Vec<3>&, Real, Real);

}  // namespace sphst
