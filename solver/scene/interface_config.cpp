#include "scene/interface_config.hpp"

#include "scene/scene_config.hpp"
#include "scene/value_checks.hpp"

namespace sphst {

void read_interface_config(SceneDocument& doc, SceneConfig& config) {
  using namespace scene_checks;
  InterfaceConfig& interface = config.interface;
  interface.hdx_normal = doc.has("discretization.hdx_normal") ? positive(doc, "discretization.hdx_normal") : config.hdx;
  interface.hdx_curvature =
      doc.has("discretization.hdx_curvature") ? positive(doc, "discretization.hdx_curvature") : config.hdx;
  interface.normal = choice<NormalForm>(doc, "interface.normal", normal_form_names, "difference");
  interface.curvature = choice<CurvatureForm>(doc, "interface.curvature", curvature_form_names, "morris_corrected");
  if (doc.has("interface.reliable_eps")) interface.reliable_eps = positive(doc, "interface.reliable_eps");
}

}  // namespace sphst
