#pragma once
// `sphst analyse DIR`: the analysis of a finished run folder (analysis/run_analysis.hpp), printed
// and written as DIR/analysis.json and DIR/analysis_series.csv.
#include <CLI/CLI.hpp>

namespace sphst {

// Registers the subcommand on app; when chosen it analyses the folder and ends the program with
// exit code 0, or 1 naming the file it could not read (CLI::RuntimeError, as app/geometry_command.hpp).
void add_analyse_command(CLI::App& app);

}  // namespace sphst
