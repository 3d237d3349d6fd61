#pragma once
// The check of a scene's fixed time step against the stability limits (docs/formulation.md §5).
#include <span>

#include "physics/time_step_limits.hpp"
#include "scene/scene_config.hpp"

namespace sphst {

// A fixed dt (scene.dt) above a stability limit at the initial state is a SceneError naming the
// scene file, time.dt, the limit and the ratio, unless the scene sets [time] allow_unstable_dt
// (then a warning on stderr): stability studies exceed a limit on purpose. An automatic dt passes.
void check_fixed_time_step(const SceneConfig& scene, std::span<const TimeStepLimit> limits);

}  // namespace sphst
