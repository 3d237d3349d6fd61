#pragma once
// What the study programs' command lines share. They parse with CLI11 and app/cli.hpp's parse,
// as the sphst program does: an unknown option, a missing value or a bad one is a usage error
// (exit 2, the reason on stderr) before anything is written; --help lists the options.
#include <CLI/CLI.hpp>

#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "kernels/kernel_type.hpp"
#include "surface_tension/surface_tension.hpp"

namespace sphst::cases {

// Accepts a value that `parse` takes; else parse's std::invalid_argument message (it names the
// valid values) is the usage error.
template <class Parse>
CLI::Validator accepted_by(Parse parse, std::string type_name) {
  return CLI::Validator(
      [parse](std::string& value) -> std::string {
        try {
          parse(value);
          return {};
        } catch (const std::invalid_argument& error) {
          return error.what();
        }
      },
      std::move(type_name));
}

// A registered surface-tension model's name (surface_tension.cpp).
inline CLI::Validator model_name() {
  return accepted_by([](const std::string& name) { surface_tension_model_named(name); }, "MODEL");
}

// A kernel's name (kernels/kernel_type.hpp).
inline CLI::Validator kernel_name_check() {
  return accepted_by([](const std::string& name) { parse_kernel_type(name); }, "KERNEL");
}

// The models a study's --model options name (checked by model_name), or every registered one.
inline std::vector<SurfaceTensionModel> models_named(const std::vector<std::string>& names) {
  if (names.empty()) return all_surface_tension_models();
  std::vector<SurfaceTensionModel> models;
  for (const std::string& name : names) models.push_back(surface_tension_model_named(name));
  return models;
}

}  // namespace sphst::cases
