#pragma once
// summary.json: what a run did, how fast, how it ended, and the provenance needed to trust
// and reproduce it (commit, compiler and flags, threads, seeds, hash of the scene as run).
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "run/blow_up.hpp"

namespace sphst {

struct RunSummary {
  Index particles = 0;
  Index steps = 0;
  Real t_end = 0;  // simulated time reached
  double wall_seconds = 0;
  double particle_steps_per_second = 0;
  Index neighbour_list_builds = 0;  // in this invocation (the Verlet lists are refreshed between builds)
  std::optional<BlowUp> blow_up;  // status "blown_up" when set
  std::string interrupted_by;     // status "interrupted": the signal that stopped the run
  std::string error;              // status "failed": the write that failed
  std::string restarted_from;     // the checkpoint this part of the run continued from, if any
  std::string last_checkpoint;    // the last checkpoint written, if any
  int threads = 1;
  std::vector<std::uint64_t> seeds;
  std::string scene_file;
  std::string scene_hash;          // of scene.toml as written to the output folder
  std::string particle_file_hash;  // of the particle CSV, when the scene reads one
  std::map<std::string, double> stage_seconds;  // wall time per stage of the step

  // "failed", "blown_up", "interrupted" or "ok".
  const char* status() const {
    if (!error.empty()) return "failed";
    if (blow_up) return "blown_up";
    if (!interrupted_by.empty()) return "interrupted";
    return "ok";
  }
};

// Writes DIR/summary.json atomically (with the build provenance of build_info.hpp).
void write_run_summary(const std::filesystem::path& dir, const RunSummary& summary);

}  // namespace sphst
