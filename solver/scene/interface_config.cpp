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

  const std::string normal = doc.get_or<std::string>("interface.normal", "difference");
  if (normal == "raw") interface.normal = NormalForm::raw;
  else if (normal == "difference") interface.normal = NormalForm::difference;
  else doc.fail("interface.normal", "expected \"raw\" or \"difference\", got \"" + normal + "\"");

  const std::string curvature = doc.get_or<std::string>("interface.curvature", "morris_corrected");
  if (curvature == "simple") interface.curvature = CurvatureForm::simple;
  else if (curvature == "difference") interface.curvature = CurvatureForm::difference;
  else if (curvature == "morris_corrected") interface.curvature = CurvatureForm::morris_corrected;
  else if (curvature == "adami2010") interface.curvature = CurvatureForm::adami2010;
  else
    doc.fail("interface.curvature",
             "expected \"simple\", \"difference\", \"morris_corrected\" or \"adami2010\", got \"" + curvature + "\"");

  if (doc.has("interface.reliable_eps")) interface.reliable_eps = positive(doc, "interface.reliable_eps");
}

}  // namespace sphst
