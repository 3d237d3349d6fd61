#include "io/run_summary.hpp"

#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "sphst/build_info.hpp"

namespace sphst {

void write_run_summary(const std::filesystem::path& dir, const RunSummary& s) {
  nlohmann::ordered_json j;
  j["status"] = s.status();
  if (!s.error.empty()) j["error"] = s.error;
  if (s.blow_up)
    j["blow_up"] = {{"step", s.blow_up->step}, {"time", s.blow_up->time},
                    {"particle", s.blow_up->particle}, {"reason", s.blow_up->reason}};
  if (!s.interrupted_by.empty()) j["interrupted_by"] = s.interrupted_by;
  if (!s.restarted_from.empty()) j["restarted_from"] = s.restarted_from;
  if (!s.last_checkpoint.empty()) j["last_checkpoint"] = s.last_checkpoint;
  j["particles"] = s.particles;
  j["steps"] = s.steps;
  j["t_end"] = s.t_end;
  j["wall_seconds"] = s.wall_seconds;
  j["particle_steps_per_second"] = s.particle_steps_per_second;
  j["neighbour_list_builds"] = s.neighbour_list_builds;
  j["stage_seconds"] = s.stage_seconds;
  j["provenance"] = {{"sphst_version", build_info::version},
                     {"git_commit", build_info::git_commit},
                     {"compiler", build_info::compiler},
                     {"cxx_flags", build_info::cxx_flags},
                     {"build_type", build_info::build_type},
                     {"real", real_name()},
                     {"threads", s.threads},
                     {"seeds", s.seeds},
                     {"scene_file", s.scene_file},
                     {"scene_hash", s.scene_hash}};
  if (!s.particle_file_hash.empty()) j["provenance"]["particle_file_hash"] = s.particle_file_hash;
  write_file_atomically(dir / "summary.json", j.dump(2) + "\n");
}

}  // namespace sphst
