#pragma once
// The output folder of a run: made ready for a new run, or rewound to a checkpoint for a
// restart. A new run never mixes with an earlier one's files.
#include <filesystem>

#include "io/checkpoint.hpp"

namespace sphst {

// Creates dir, or empties it when it is not empty and overwrite is set; throws
// std::runtime_error naming the path when dir is not empty without overwrite, or when it
// cannot be created (a file in the way, a parent that is not a folder).
void prepare_output_folder(const std::filesystem::path& dir, bool overwrite);

// Removes what the run wrote after the checkpoint's step: particle files, checkpoints and
// temporaries of an interrupted write (particles.pvd and diagnostics.csv are rewound by their
// writers, PvdSeries and DiagnosticsCsv). Returns the number of files removed.
int rewind_output_folder(const std::filesystem::path& dir, const RunCursor& cursor);

}  // namespace sphst
