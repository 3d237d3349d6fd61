// The [output] field surface_tension_acceleration (FluidModel::surface_tension_acceleration) is
// the model's part of the acceleration: on the CSF rod, the total acceleration minus the one of
// the same state without surface tension, to the round-off of the sums.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "run/physics_fingerprint.hpp"
#include "run/simulation.hpp"
#include "scene/scene_config.hpp"
#include "setup/make_particles.hpp"

namespace sphst {
namespace {

TEST(OutputFields, SurfaceTensionAccelerationIsTheModelsPartOfTheAcceleration) {
  FingerprintCase rod = fingerprint_cases().front();  // the CSF rod, 20 across, random initial velocities
  ASSERT_EQ(rod.name, "rod_csf_quintic");
  SceneDocument without = rod.scene;
  without.apply_override("physics.surface_tension={model='none'}");
  const SceneConfig csf_scene = read_scene_config(rod.scene), flow_scene = read_scene_config(without);
  const Simulation<2> csf(csf_scene, make_particles<2>(csf_scene)), flow(flow_scene, make_particles<2>(flow_scene));
  std::vector<Vec<2>> st(static_cast<std::size_t>(csf.particles().owned));
  csf.model().surface_tension_acceleration(csf.particles(), csf.neighbours(), csf.rates(), st);
  Real largest = 0;
  for (std::size_t a = 0; a < st.size(); ++a) {
    ASSERT_EQ(csf.particles().id[a], flow.particles().id[a]);  // the same state in the same order
    const Vec<2> total = csf.rates().acceleration[a], rest = flow.rates().acceleration[a];
    // (rest + f1 + f2 + ...) against rest + (f1 + f2 + ...): each of the ~100 additions rounds once.
    const Real bound = 100 * std::numeric_limits<Real>::epsilon() * (rest.norm() + st[a].norm());
    EXPECT_LE((total - rest - st[a]).norm(), bound) << "particle " << a;
    largest = std::max(largest, st[a].norm());
  }
  EXPECT_GT(largest, 1.0);  // the rod's interface feels the force: kappa sigma / (rho h) ~ 4 / 0.075
}

}  // namespace
}  // namespace sphst
