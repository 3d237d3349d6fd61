#pragma once
// Runs a validated scene: builds the particles, steps them to t_end and writes the output
// folder (particles_NNNNNN.vtp + particles.pvd, diagnostics.csv, summary.json, scene.toml,
// checkpoint_NNNNNN.ckpt), or continues a run from one of its checkpoints.
#include <filesystem>
#include <optional>

#include "io/run_summary.hpp"
#include "scene/scene_config.hpp"
#include "scene/scene_document.hpp"

namespace sphst {

struct RunOptions {
  std::filesystem::path out_dir;
  int threads = 1;                 // OpenMP threads for the step
  bool overwrite = false;          // replace the contents of a non-empty out_dir
  std::optional<std::filesystem::path> restart;  // continue from this checkpoint (in out_dir, its folder)
  bool terminal = false;           // progress line rewritten in place
  double progress_interval = 2.0;  // seconds between progress lines
};

// Everything that can be checked before output is checked before the folder is touched:
// a SceneError (scene or particle file) or a CheckpointError leaves the folder as it was.
// SIGINT and SIGTERM end the run after the current step with a checkpoint, a particle file
// and status "interrupted". A failing write throws std::runtime_error naming the file, after
// summary.json has recorded status "failed" where the folder still takes it.
RunSummary run_scene(const SceneConfig& scene, const SceneDocument& document, const RunOptions& options);

}  // namespace sphst
