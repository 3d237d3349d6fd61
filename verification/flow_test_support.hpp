#pragma once
// Builders shared by the flow tests: scenes made in code (no TOML), particle sets, and the
// brute-force magnitude scales that round-off bounds are stated in.
#include <random>

#include "kernels/kernel.hpp"
#include "particles/particles.hpp"
#include "physics/pair_terms.hpp"
#include "run/simulation.hpp"
#include "scene/scene_config.hpp"

namespace sphst::test {

// A periodic (or open) box [0, L]^Dim with one or two phases; the caller picks the physics.
inline SceneConfig box_scene(int dim, Real length, Real dx, KernelType kernel, Real hdx, bool periodic) {
  SceneConfig s;
  s.file = "test-scene";
  s.dim = dim;
  for (int k = 0; k < dim; ++k) {
    s.domain_min[k] = 0;
    s.domain_max[k] = length;
    s.periodic[k] = periodic;
  }
  s.dx = dx;
  s.kernel = kernel;
  s.hdx = hdx;
  s.phases = {{"light", 1.0, 10.0, 0.0}, {"heavy", 2.0, 10.0, 0.0}};
  s.t_end = 1;
  s.output_every = 1;
  return s;
}

// A band region lower < y < upper of `phase` (the flat interfaces of docs/formulation.md §6.1).
inline RegionConfig band_region(Real lower, Real upper, int phase = 1) {
  RegionConfig band;
  band.shape = RegionConfig::Shape::band;
  band.axis = 1;
  band.lower = lower;
  band.upper = upper;
  band.phase = phase;
  return band;
}

// n random particles in [0, L)^Dim, random phases, masses rho0 dx^d times a factor in [0.5, 1.5],
// random velocities of magnitude up to `speed`.
template <int Dim>
Particles<Dim> random_particles(const SceneConfig& s, Index n, Real speed, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<Real> u(0, 1);
  Particles<Dim> p;
  p.resize(n);
  for (Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    for (int d = 0; d < Dim; ++d) {
      p.position[k][d] = s.domain_min[d] + u(rng) * (s.domain_max[d] - s.domain_min[d]);
      p.velocity[k][d] = speed * (2 * u(rng) - 1);
    }
    p.phase[k] = u(rng) < 0.5 ? 0 : 1;
    p.color[k] = p.phase[k];
    const Real rho0 = s.phases[static_cast<std::size_t>(p.phase[k])].rho0;
    p.mass[k] = rho0 * std::pow(s.dx, Dim) * (0.5 + u(rng));
    p.density[k] = rho0 * (0.98 + 0.04 * u(rng));  // a continuity density starts off rho0
    p.id[k] = i;
  }
  return p;
}

// Round-off scales of a conservation check, by brute force over the particle pairs with the
// same pair functions: sum_a m_a sum_b |a_ab| (the magnitudes whose rounding can leak into the
// total momentum) and the same weighted by |x_a| (for angular momentum about the origin).
struct ForceScales {
  Real momentum = 0, angular = 0;
  Index max_neighbours = 0;
};

template <int Dim, class Kernel>
ForceScales pair_force_scales(const Particles<Dim>& p, const Domain<Dim>& domain, const Kernel& kernel,
                              const std::vector<Real>& mu_per_phase, Real alpha, Real c_max) {
  ForceScales s;
  for (Index a = 0; a < p.owned; ++a) {
    const auto sa = static_cast<std::size_t>(a);
    Real magnitude = 0;
    Index neighbours = 0;
    for_each_neighbour_brute_force<Dim>(a, p.position, domain, kernel.support(), [&](Index b, const Vec<Dim>& r_ab, Real r2) {
      if (b == a) return;
      const auto sb = static_cast<std::size_t>(b);
      const Vec<Dim> grad_W = kernel.grad(r_ab, std::sqrt(r2));
      magnitude += symmetric_pressure_term<Dim>(p.mass[sb], std::abs(p.pressure[sa]), std::abs(p.pressure[sb]),
                                                p.density[sa], p.density[sb], grad_W).norm() +
                   rho2_pressure_term<Dim>(p.mass[sb], std::abs(p.pressure[sa]), std::abs(p.pressure[sb]),
                                           p.density[sa], p.density[sb], grad_W).norm() +
                   hu_adams_pressure_term<Dim>(p.mass[sa], std::abs(p.pressure[sa]), std::abs(p.pressure[sb]),
                                               p.mass[sa] / p.density[sa], p.mass[sb] / p.density[sb], grad_W).norm();
      const Real mu = mu_per_phase[static_cast<std::size_t>(p.phase[sa])] + mu_per_phase[static_cast<std::size_t>(p.phase[sb])];
      magnitude += std::abs(p.mass[sb] * mu / (p.density[sa] * p.density[sb]) * r_ab.dot(grad_W) / r2) *
                   (p.velocity[sa] - p.velocity[sb]).norm();
      const Vec<Dim> approaching = -(p.velocity[sa] - p.velocity[sb]).norm() * r_ab / std::sqrt(r2);
      magnitude += artificial_viscosity_term<Dim>(p.mass[sb], alpha, kernel.h(), c_max,
                                                  0.5 * (p.density[sa] + p.density[sb]), r_ab, r2, approaching, grad_W)
                       .norm();
      ++neighbours;
    });
    s.momentum += p.mass[sa] * magnitude;
    s.angular += p.mass[sa] * magnitude * p.position[sa].norm();
    s.max_neighbours = std::max(s.max_neighbours, neighbours);
  }
  return s;
}

template <int Dim>
Vec<Dim> total_momentum(const Particles<Dim>& p) {
  Vec<Dim> P = Vec<Dim>::Zero();
  for (Index a = 0; a < p.owned; ++a) P += p.mass[static_cast<std::size_t>(a)] * p.velocity[static_cast<std::size_t>(a)];
  return P;
}

template <int Dim>
Real momentum_magnitude(const Particles<Dim>& p) {
  Real s = 0;
  for (Index a = 0; a < p.owned; ++a) s += p.mass[static_cast<std::size_t>(a)] * p.velocity[static_cast<std::size_t>(a)].norm();
  return s;
}

}  // namespace sphst::test
