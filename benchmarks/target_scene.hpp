#pragma once
// The speed issue's target scene for the benchmarks: the static flat interface (docs/formulation.md
// §6.1, verification/cases/static_interface/static_flat_interface.toml) with a kernel, a surface-tension model (sigma = 1) and
// dx; in 3D the same band in a periodic 0.4 x 1 x 0.4 box.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "scene/scene_config.hpp"
#include "scene/scene_document.hpp"

namespace sphst {

template <int Dim>
SceneConfig target_scene(const char* kernel, const char* model, double dx) {
  SceneDocument doc = SceneDocument::load(std::filesystem::path(SPHST_SOURCE_DIR) / "verification/cases/static_interface/static_flat_interface.toml");
  char spacing[64];
  std::snprintf(spacing, sizeof spacing, "discretization.dx=%.17g", dx);
  std::vector<std::string> overrides = {std::string("discretization.kernel=\"") + kernel + "\"", spacing,
                                        std::string("physics.surface_tension={model=\"") + model + "\", sigma=1.0}"};
  if constexpr (Dim == 3)
    overrides.insert(overrides.end(), {"dim=3", "domain.min=[0.0, 0.0, 0.0]", "domain.max=[0.4, 1.0, 0.4]",
                                       "domain.periodic=[true, true, true]"});
  for (const std::string& o : overrides) doc.apply_override(o);
  return read_scene_config(doc);
}

}  // namespace sphst
