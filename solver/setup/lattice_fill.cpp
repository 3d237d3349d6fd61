#include "setup/lattice_fill.hpp"

#include <cmath>
#include <cstdint>
#include <sstream>

namespace sphst {

bool region_contains(const RegionConfig& region, const std::array<Real, 3>& x, int dim) {
  switch (region.shape) {
    case RegionConfig::Shape::box:
      for (int k = 0; k < dim; ++k)
        if (!(region.min[k] < x[k] && x[k] < region.max[k])) return false;
      return true;
    case RegionConfig::Shape::band:
      return region.lower < x[region.axis] && x[region.axis] < region.upper;
    case RegionConfig::Shape::ball: {
      Real r2 = 0;
      for (int k = 0; k < dim; ++k) r2 += (x[k] - region.center[k]) * (x[k] - region.center[k]);
      return r2 < region.radius * region.radius;
    }
  }
  return false;
}

namespace {

// Lattice cells per axis of the domain; throws SceneError if a length is not a whole number of dx.
std::array<std::int64_t, 3> lattice_counts(const SceneConfig& scene) {
  std::array<std::int64_t, 3> count{1, 1, 1};
  for (int k = 0; k < scene.dim; ++k) {
    const Real cells = (scene.domain_max[k] - scene.domain_min[k]) / scene.dx;
    count[k] = std::llround(cells);
    // A periodic lattice must tile its box exactly; an open one should fill it exactly too.
    if (count[k] < 1 || std::abs(cells - static_cast<Real>(count[k])) > 1e-9 * cells) {
      std::ostringstream reason;
      reason << "domain length " << scene.domain_max[k] - scene.domain_min[k] << " on axis " << k
             << " is not a whole number of dx = " << scene.dx;
      throw SceneError(scene.file, "discretization.dx", reason.str());
    }
  }
  return count;
}

// Appends the lattice points with indices first[a] <= index[a] < last[a] for which keep(index)
// holds, each with the phase the regions give it.
template <class Keep>
void append_lattice(const SceneConfig& scene, const std::array<std::int64_t, 3>& first, const std::array<std::int64_t, 3>& last,
                    Keep&& keep, ParticleSeed& seed) {
  for (std::int64_t k = first[2]; k < last[2]; ++k)
    for (std::int64_t j = first[1]; j < last[1]; ++j)
      for (std::int64_t i = first[0]; i < last[0]; ++i) {
        const std::array<std::int64_t, 3> index{i, j, k};
        if (!keep(index)) continue;
        std::array<Real, 3> x{};
        for (int a = 0; a < scene.dim; ++a)
          x[a] = scene.domain_min[a] + (static_cast<Real>(index[a]) + 0.5) * scene.dx;
        seed.position.push_back(x);
        seed.phase.push_back(phase_at(scene, x));
      }
}

}  // namespace

int phase_at(const SceneConfig& scene, const std::array<Real, 3>& x) {
  int phase = scene.fill_phase;
  for (const RegionConfig& region : scene.regions)
    if (region_contains(region, x, scene.dim)) phase = region.phase;
  return phase;
}

ParticleSeed fill_lattice(const SceneConfig& scene) {
  const std::array<std::int64_t, 3> count = lattice_counts(scene);
  ParticleSeed seed;
  seed.position.reserve(static_cast<std::size_t>(count[0] * count[1] * count[2]));
  seed.phase.reserve(seed.position.capacity());
  append_lattice(scene, {0, 0, 0}, count, [](const auto&) { return true; }, seed);
  return seed;
}

ParticleSeed fill_walls(const SceneConfig& scene, int layers) {
  const std::array<std::int64_t, 3> count = lattice_counts(scene);
  std::array<std::int64_t, 3> first{0, 0, 0}, last = count;
  for (int k = 0; k < scene.dim; ++k)
    if (scene.walls[k]) first[k] = -layers, last[k] = count[k] + layers;
  ParticleSeed seed;
  append_lattice(scene, first, last, [&](const std::array<std::int64_t, 3>& index) {
    for (int k = 0; k < scene.dim; ++k)
      if (index[k] < 0 || index[k] >= count[k]) return true;  // beyond the domain: only on a walled axis
    return false;
  }, seed);
  return seed;
}

}  // namespace sphst
