#pragma once
// What the verification cases and their study programs share besides the time loop: the
// overrides a case applies to its scene file (as `sphst run --set` would).
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>

#include "scene/scene_document.hpp"
#include "surface_tension/surface_tension.hpp"

namespace sphst::cases {

inline void override_number(SceneDocument& doc, const std::string& key, double value) {
  char text[64];
  std::snprintf(text, sizeof text, "=%.17g", value);
  doc.apply_override(key + text);
}

inline void override_string(SceneDocument& doc, const std::string& key, const std::string& value) {
  doc.apply_override(key + "=\"" + value + "\"");
}

inline void override_surface_tension(SceneDocument& doc, SurfaceTensionModel model, double sigma) {
  char text[160];
  std::snprintf(text, sizeof text, "physics.surface_tension={model=\"%s\", sigma=%.17g}", surface_tension_model<2>(model).name,
                sigma);
  doc.apply_override(text);
}

// Morris viscosity mu in both phases of a two-phase scene.
inline void override_viscosity(SceneDocument& doc, double mu) {
  override_string(doc, "physics.viscosity", "morris");
  for (const char* key : {"phase.0.mu", "phase.1.mu"}) override_number(doc, key, mu);
}

}  // namespace sphst::cases
