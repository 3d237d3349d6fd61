#include "surface_tension/surface_tension.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "surface_tension/csf_morris2000.hpp"
#include "surface_tension/singularity_free_morris2000.hpp"
#include "surface_tension/stress_hu_adams2006.hpp"
#include "surface_tension/stress_lafaurie1994.hpp"
#include "surface_tension/variational_surface_energy.hpp"

namespace sphst {

Real capillary_time_step_limit(Real h, Real rho_avg, Real sigma) {
  return 0.25 * std::sqrt(rho_avg * h * h * h / (2 * std::numbers::pi * sigma));
}

namespace {

// The registry: one line per model (docs/adding_a_surface_tension_model.md). The first five are
// the built-in constants of scene/physics_config.hpp, in this order.
template <int Dim>
std::span<const SurfaceTensionModelEntry<Dim>> registry() {
  static const SurfaceTensionModelEntry<Dim> models[] = {
      {"csf", add_csf_acceleration<Dim>, nullptr},
      {"stress", add_stress_acceleration<Dim>, nullptr, true},
      {"singularity_free", add_singularity_free_acceleration<Dim>, singularity_free_force_pressure<Dim>},
      {"variational", add_variational_acceleration<Dim>, nullptr, true, compute_variational_geometry<Dim>, true},
      {"stress_hu_adams", add_hu_adams_stress_acceleration<Dim>, nullptr, true, compute_hu_adams_geometry<Dim>},
  };
  return models;
}

}  // namespace

template <int Dim>
const SurfaceTensionModelEntry<Dim>& surface_tension_model(SurfaceTensionModel model) {
  const auto models = registry<Dim>();
  if (model.index < 0 || model.index >= static_cast<int>(models.size()))
    throw std::invalid_argument("surface_tension_model: no registered model with index " + std::to_string(model.index));
  return models[static_cast<std::size_t>(model.index)];
}

SurfaceTensionModel surface_tension_model_named(std::string_view name) {
  const auto models = registry<2>();
  for (std::size_t i = 0; i < models.size(); ++i)
    if (name == models[i].name) return SurfaceTensionModel{static_cast<int>(i)};
  throw std::invalid_argument("unknown surface-tension model '" + std::string(name) + "' (registered: " +
                              registered_surface_tension_models() + ")");
}

std::vector<SurfaceTensionModel> all_surface_tension_models() {
  std::vector<SurfaceTensionModel> models;
  for (std::size_t i = 0; i < registry<2>().size(); ++i) models.push_back(SurfaceTensionModel{static_cast<int>(i)});
  return models;
}

std::string registered_surface_tension_models() {
  std::string names;
  for (const auto& model : registry<2>()) {
    if (!names.empty()) names += ", ";
    names += model.name;
  }
  return names;
}

template <int Dim>
Real surface_energy(const Particles<Dim>& p, const InterfaceFields<Dim>& g, Real sigma) {
  Real energy = 0;
  for (Index a = 0; a < p.owned; ++a) {
    const auto s = static_cast<std::size_t>(a);
    energy += g.volume[s] * g.normal_magnitude[s];
  }
  return sigma * energy;
}

template const SurfaceTensionModelEntry<2>& surface_tension_model<2>(SurfaceTensionModel);
template const SurfaceTensionModelEntry<3>& surface_tension_model<3>(SurfaceTensionModel);
template Real surface_energy<2>(const Particles<2>&, const InterfaceFields<2>&, Real);
template Real surface_energy<3>(const Particles<3>&, const InterfaceFields<3>&, Real);

}  // namespace sphst
