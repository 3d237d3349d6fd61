#include "setup/lattice_fill.hpp"

#include <cmath>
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

ParticleSeed fill_lattice(const SceneConfig& scene) {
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
  ParticleSeed seed;
  const auto total = static_cast<std::size_t>(count[0] * count[1] * count[2]);
  seed.position.reserve(total);
  seed.phase.reserve(total);
  for (std::int64_t k = 0; k < count[2]; ++k)
    for (std::int64_t j = 0; j < count[1]; ++j)
      for (std::int64_t i = 0; i < count[0]; ++i) {
        const std::array<std::int64_t, 3> index{i, j, k};
        std::array<Real, 3> x{};
        for (int a = 0; a < scene.dim; ++a)
          x[a] = scene.domain_min[a] + (static_cast<Real>(index[a]) + 0.5) * scene.dx;
        int phase = scene.fill_phase;
        for (const RegionConfig& region : scene.regions)
          if (region_contains(region, x, scene.dim)) phase = region.phase;
        seed.position.push_back(x);
        seed.phase.push_back(phase);
      }
  return seed;
}

}  // namespace sphst
