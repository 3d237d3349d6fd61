#include "app/models_command.hpp"

#include <iostream>
#include <string>
#include <string_view>

#include "app/cli.hpp"
#include "kernels/kernel_type.hpp"
#include "scene/interface_config.hpp"
#include "surface_tension/surface_tension.hpp"

namespace sphst {
namespace {

// "a, b, c (default b)" from a name table and the default value.
template <class Names, class E>
std::string names_with_default(const Names& names, E fallback) {
  std::string list, chosen;
  for (const auto& [name, value] : names) {
    list += (list.empty() ? "" : ", ") + std::string(name);
    if (value == fallback) chosen = name;
  }
  return list + " (default " + chosen + ")";
}

void print_models(std::ostream& out) {
  std::string kernels;
  for (KernelType type : all_kernel_types) kernels += (kernels.empty() ? "" : ", ") + std::string(kernel_name(type));
  const InterfaceConfig defaults;
  out << "surface-tension models ([physics] surface_tension.model, docs/formulation.md §4): "
      << registered_surface_tension_models() << "\n"
      << "kernels ([discretization] kernel, §1): " << kernels << "\n"
      << "normal forms ([interface] normal, §3): " << names_with_default(normal_form_names, defaults.normal) << "\n"
      << "curvature forms ([interface] curvature, §3): " << names_with_default(curvature_form_names, defaults.curvature)
      << "\n";
}

}  // namespace

void add_models_command(CLI::App& app) {
  CLI::App* models = app.add_subcommand(
      "models", "list the surface-tension models, kernels, normal and curvature forms a scene can name");
  models->callback([] {
    print_models(std::cout);
    throw CLI::RuntimeError(cli::exit_ok);
  });
}

}  // namespace sphst
