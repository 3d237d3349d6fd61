#pragma once
// `sphst models`: the surface-tension models, kernels, normal forms and curvature forms a scene
// can name, one line each, with the key that names them and the default where there is one.
#include <CLI/CLI.hpp>

namespace sphst {

// Registers the subcommand on app; when chosen it prints the lists and ends the program with
// exit code 0 (CLI::RuntimeError, as app/geometry_command.hpp).
void add_models_command(CLI::App& app);

}  // namespace sphst
