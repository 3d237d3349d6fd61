#pragma once
// `sphst geometry SCENE.toml --out DIR [--set key=value ...] [--threads N] [--overwrite]`: builds
// the scene's particles (lattice regions or particle file) and computes the interface geometry
// once, without time stepping, into DIR/geometry.csv (interface/geometry_csv.hpp).
#include <CLI/CLI.hpp>

namespace sphst {

// Registers the subcommand on app. When chosen it runs while app parses and ends the program by
// throwing CLI::RuntimeError with the exit code (cli::parse returns it): 0 on success, 2 for a
// scene error (message naming file, key and reason; nothing written), 1 otherwise (app/cli.hpp).
void add_geometry_command(CLI::App& app);

}  // namespace sphst
