#pragma once
// The simulation box of a scene: [domain] min, max, periodic.
#include "neighbours/domain.hpp"
#include "scene/scene_config.hpp"

namespace sphst {

template <int Dim>
Domain<Dim> make_domain(const SceneConfig& scene) {
  Domain<Dim> d;
  for (int k = 0; k < Dim; ++k) {
    d.min[k] = scene.domain_min[k];
    d.max[k] = scene.domain_max[k];
    d.periodic[k] = scene.periodic[k];
  }
  return d;
}

}  // namespace sphst
