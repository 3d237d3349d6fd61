#pragma once
// The point arrays `[output] fields` can add to the particle files (docs/scene_reference.md), by
// the names a scene gives them.
#include <array>
#include <string_view>
#include <utility>

namespace sphst {

enum class OutputField { color_smoothed, normal, curvature, reliable, volume, p_star, surface_tension_acceleration, acceleration };

inline constexpr std::array<std::pair<std::string_view, OutputField>, 8> output_field_names{{
    {"color_smoothed", OutputField::color_smoothed},  // c~ (R 4.9)
    {"normal", OutputField::normal},                  // n (R 4.8 or 4.10)
    {"curvature", OutputField::curvature},            // kappa
    {"reliable", OutputField::reliable},              // N (R 4.13): 1 or 0
    {"volume", OutputField::volume},                  // V = m / rho
    {"p_star", OutputField::p_star},                  // the pressure the pressure force sees (singularity-free: p*)
    {"surface_tension_acceleration", OutputField::surface_tension_acceleration},  // the model's acceleration alone
    {"acceleration", OutputField::acceleration},      // the total acceleration dv/dt
}};

// The interface geometry's fields: computed only with a two-phase surface-tension model.
constexpr bool is_interface_field(OutputField f) {
  return f == OutputField::color_smoothed || f == OutputField::normal || f == OutputField::curvature ||
         f == OutputField::reliable;
}
constexpr bool is_vector_field(OutputField f) {
  return f == OutputField::normal || f == OutputField::surface_tension_acceleration || f == OutputField::acceleration;
}

}  // namespace sphst
