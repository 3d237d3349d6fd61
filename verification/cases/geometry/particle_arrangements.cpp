#include "particle_arrangements.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

namespace sphst::study {
namespace {

// Uniform on [-1, 1) from the top 53 bits of a 64-bit Mersenne twister draw (std::mt19937_64's
// sequence is fixed by the standard; uniform_real_distribution's mapping is not).
Real symmetric_uniform(std::mt19937_64& rng) {
  return 2 * (static_cast<Real>(rng() >> 11) * 0x1.0p-53) - 1;
}

template <int Dim>
std::array<std::int64_t, Dim> cells_per_axis(const Domain<Dim>& box, Real dx) {
  std::array<std::int64_t, Dim> n{};
  for (int k = 0; k < Dim; ++k) {
    const Real cells = box.length(k) / dx;
    n[k] = std::llround(cells);
    if (n[k] < 1 || std::abs(cells - static_cast<Real>(n[k])) > 1e-9 * cells)
      throw std::invalid_argument("box length is not a whole number of dx");
  }
  return n;
}

// Calls fn(x) for every cell-centred lattice point of the box.
template <int Dim, class Fn>
void for_each_lattice_point(const Domain<Dim>& box, Real dx, Fn&& fn) {
  const auto n = cells_per_axis(box, dx);
  std::array<std::int64_t, Dim> i{};
  while (true) {
    Vec<Dim> x;
    for (int k = 0; k < Dim; ++k) x[k] = box.min[k] + (static_cast<Real>(i[k]) + 0.5) * dx;
    fn(x);
    int k = 0;
    while (k < Dim && ++i[k] == n[k]) i[k++] = 0;
    if (k == Dim) return;
  }
}

template <int Dim>
Particles<Dim> make(const ExactInterface<Dim>& shape, const std::vector<Vec<Dim>>& x, const std::vector<Real>& volume) {
  Particles<Dim> p;
  p.resize(static_cast<Index>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    const bool inside = shape.inside(x[i]);
    p.position[i] = x[i];
    p.velocity[i].setZero();
    p.mass[i] = volume[i];
    p.density[i] = 1;
    p.pressure[i] = 0;
    p.phase[i] = inside ? 1 : 0;
    p.color[i] = inside ? 1.0 : 0.0;
    p.id[i] = static_cast<Index>(i);
  }
  return p;
}

template <int Dim>
void add_rings(const ExactInterface<Dim>& shape, Real dx, std::vector<Vec<Dim>>& x, std::vector<Real>& volume) {
  if constexpr (Dim != 2) {
    throw std::invalid_argument("ring arrangements are two-dimensional");
  } else {
    const auto centre = shape.center();
    if (!centre) throw std::invalid_argument("ring arrangements need a disc (" + shape.name() + " has no centre)");
    const Domain<2> box = shape.domain();
    Real edge = std::numeric_limits<Real>::infinity();  // distance from the centre to the nearest box side
    for (int k = 0; k < 2; ++k) edge = std::min({edge, (*centre)[k] - box.min[k], box.max[k] - (*centre)[k]});
    const auto rings = static_cast<int>(std::floor(edge / dx + 1e-9));
    for (int k = 0; k < rings; ++k) {
      const Real r = (k + 0.5) * dx;
      const auto count = static_cast<int>(std::lround(2 * std::numbers::pi * r / dx));
      const Real segment = std::numbers::pi * dx * dx * (2 * k + 1) / count;  // pi ((k+1)^2 - k^2) dx^2 / count
      for (int j = 0; j < count; ++j) {
        const Real angle = 2 * std::numbers::pi * (j + 0.5 * (k % 2)) / count;
        x.push_back(*centre + r * Vec<2>(std::cos(angle), std::sin(angle)));
        volume.push_back(segment);
      }
    }
    const Real filled = rings * dx;
    for_each_lattice_point<2>(box, dx, [&](const Vec<2>& point) {
      if ((point - *centre).norm() >= filled) {
        x.push_back(point);
        volume.push_back(dx * dx);
      }
    });
  }
}

}  // namespace

std::string arrangement_name(const ArrangementSpec& spec) {
  switch (spec.kind) {
    case Arrangement::lattice: return "lattice";
    case Arrangement::rings: return "rings";
    case Arrangement::jittered: {
      char text[32];
      std::snprintf(text, sizeof text, "jitter%g", spec.jitter);
      return text;
    }
  }
  throw std::invalid_argument("arrangement_name: invalid Arrangement");
}

template <int Dim>
Particles<Dim> arrange_particles(const ExactInterface<Dim>& shape, Real dx, const ArrangementSpec& spec) {
  const Domain<Dim> box = shape.domain();
  std::vector<Vec<Dim>> x;
  std::vector<Real> volume;
  if (spec.kind == Arrangement::rings) {
    add_rings(shape, dx, x, volume);
  } else {
    std::mt19937_64 rng(spec.seed);
    const Real jitter = spec.kind == Arrangement::jittered ? spec.jitter * dx : 0;
    for_each_lattice_point<Dim>(box, dx, [&](Vec<Dim> point) {
      if (jitter > 0)
        for (int k = 0; k < Dim; ++k) point[k] += jitter * symmetric_uniform(rng);
      x.push_back(box.wrap(point));
      volume.push_back(std::pow(dx, Dim));
    });
  }
  return make(shape, x, volume);
}

template Particles<2> arrange_particles<2>(const ExactInterface<2>&, Real, const ArrangementSpec&);
template Particles<3> arrange_particles<3>(const ExactInterface<3>&, Real, const ArrangementSpec&);

}  // namespace sphst::study
