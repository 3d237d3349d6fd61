#include "run/fixed_time_step.hpp"

#include <cstdio>
#include <sstream>
#include <string>

#include "scene/scene_document.hpp"

namespace sphst {
namespace {

std::string format_ratio(Real dt, const TimeStepLimit& limit) {
  std::ostringstream out;
  out << "dt = " << dt << " exceeds the " << limit.name << " limit " << limit.dt << " (ratio " << dt / limit.dt << ")";
  return out.str();
}

}  // namespace

void check_fixed_time_step(const SceneConfig& scene, std::span<const TimeStepLimit> limits) {
  if (!scene.dt) return;
  for (const TimeStepLimit& limit : limits) {
    if (*scene.dt <= limit.dt) continue;
    if (!scene.time.allow_unstable_dt)
      throw SceneError(scene.file, "time.dt",
                       format_ratio(*scene.dt, limit) + "; set [time] allow_unstable_dt = true for a stability study");
    std::fprintf(stderr, "sphst: warning: %s (allowed by allow_unstable_dt)\n", format_ratio(*scene.dt, limit).c_str());
  }
}

}  // namespace sphst
