#pragma once
// Interface-geometry choices of a scene (docs/formulation.md §3): [interface] and the per-stage
// smoothing lengths [discretization] hdx_normal, hdx_curvature.
#include <array>
#include <string_view>
#include <utility>

#include "core/types.hpp"

namespace sphst {

struct SceneConfig;
class SceneDocument;

enum class NormalForm { raw, difference };  // R 4.8; R 4.10
enum class CurvatureForm { simple, difference, morris_corrected, adami2010 };  // R 4.11; R 4.12; R 4.15-4.17; Adami 2010

// The scene-file names of the forms ([interface] normal, curvature).
inline constexpr std::array<std::pair<std::string_view, NormalForm>, 2> normal_form_names{
    {{"raw", NormalForm::raw}, {"difference", NormalForm::difference}}};
inline constexpr std::array<std::pair<std::string_view, CurvatureForm>, 4> curvature_form_names{
    {{"simple", CurvatureForm::simple},
     {"difference", CurvatureForm::difference},
     {"morris_corrected", CurvatureForm::morris_corrected},
     {"adami2010", CurvatureForm::adami2010}}};

struct InterfaceConfig {
  NormalForm normal = NormalForm::difference;
  CurvatureForm curvature = CurvatureForm::morris_corrected;
  Real reliable_eps = 0.01;  // |n| > reliable_eps / h_normal marks a reliable normal (R 4.13)
  Real hdx_normal = 0;       // h/dx of the colour, normal and delta stage (default: hdx)
  Real hdx_curvature = 0;    // h/dx of the curvature stage (default: hdx)
};

// Reads [interface] and the per-stage hdx keys into config.interface (after hdx is read).
void read_interface_config(SceneDocument& document, SceneConfig& config);

}  // namespace sphst
