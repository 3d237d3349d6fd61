#pragma once
// `sphst fingerprint [--threads N]`: runs the fixed short runs of run/physics_fingerprint.hpp and
// prints one line per run (name, particles, steps, time reached, hash), then, as its last line,
// the build's physics fingerprint alone.
#include <CLI/CLI.hpp>

namespace sphst {

// Registers the subcommand on app; when chosen it runs the set and ends the program with exit
// code 0 (CLI::RuntimeError, as app/geometry_command.hpp).
void add_fingerprint_command(CLI::App& app);

}  // namespace sphst
