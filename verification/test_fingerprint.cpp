// The physics fingerprint (run/physics_fingerprint.hpp): its runs use every model, kernel and
// form a scene can choose; it is the same for any thread count; and a one-ulp change of one input
// changes that run's hash and no other's.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "run/physics_fingerprint.hpp"
#include "scene/interface_config.hpp"
#include "scene/scene_config.hpp"
#include "surface_tension/surface_tension.hpp"

namespace sphst {
namespace {

std::vector<SceneConfig> fingerprint_scenes() {
  std::vector<SceneConfig> scenes;
  for (FingerprintCase c : fingerprint_cases()) scenes.push_back(read_scene_config(c.scene));
  return scenes;
}

// The values of one scene choice that the runs take, as ints.
template <class Get>
std::set<int> used(const std::vector<SceneConfig>& scenes, Get get) {
  std::set<int> values;
  for (const SceneConfig& s : scenes) values.insert(static_cast<int>(get(s)));
  return values;
}

TEST(PhysicsFingerprint, RunsUseEveryModelKernelAndForm) {
  const std::vector<SceneConfig> scenes = fingerprint_scenes();
  std::set<int> models = {SurfaceTensionModel::none.index};
  for (SurfaceTensionModel m : all_surface_tension_models()) models.insert(m.index);
  EXPECT_EQ(used(scenes, [](const SceneConfig& s) { return s.physics.surface_tension.model.index; }), models);
  std::set<int> kernels;
  for (KernelType k : all_kernel_types) kernels.insert(static_cast<int>(k));
  EXPECT_EQ(used(scenes, [](const SceneConfig& s) { return s.kernel; }), kernels);
  EXPECT_EQ(used(scenes, [](const SceneConfig& s) { return s.dim; }), (std::set<int>{2, 3}));
  EXPECT_EQ(used(scenes, [](const SceneConfig& s) { return s.physics.density; }), (std::set<int>{0, 1}));  // summation, continuity
  EXPECT_EQ(used(scenes, [](const SceneConfig& s) { return s.physics.volume; }), (std::set<int>{0, 1}));
  EXPECT_EQ(used(scenes, [](const SceneConfig& s) { return s.physics.eos; }), (std::set<int>{0, 1}));
  EXPECT_EQ(used(scenes, [](const SceneConfig& s) { return s.physics.pressure; }), (std::set<int>{0, 1, 2}));
  EXPECT_EQ(used(scenes, [](const SceneConfig& s) { return s.physics.viscosity; }), (std::set<int>{1, 2}));  // morris, artificial
  EXPECT_EQ(used(scenes, [](const SceneConfig& s) { return s.time.integrator; }), (std::set<int>{0, 1}));
  EXPECT_EQ(used(scenes, [](const SceneConfig& s) { return s.pair_storage; }), (std::set<int>{0, 1}));
  std::set<int> normals, curvatures;
  for (const auto& [name, form] : normal_form_names) normals.insert(static_cast<int>(form));
  for (const auto& [name, form] : curvature_form_names) curvatures.insert(static_cast<int>(form));
  EXPECT_EQ(used(scenes, [](const SceneConfig& s) { return s.interface.normal; }), normals);
  EXPECT_EQ(used(scenes, [](const SceneConfig& s) { return s.interface.curvature; }), curvatures);
  // and the rest a scene can switch on: walls, gravity, hydrostatic start, three phases, XSPH,
  // shifting, thermal energy, the stabilised stress, per-stage h, no skin.
  bool walls = false, gravity = false, hydrostatic = false, three_phases = false, xsph = false, shifting = false,
       thermal = false, stabilised = false, stage_h = false, no_skin = false;
  for (const SceneConfig& s : scenes) {
    walls |= s.walls[0] || s.walls[1] || s.walls[2];
    gravity |= s.physics.has_gravity();
    hydrostatic |= s.initial_hydrostatic;
    three_phases |= s.phases.size() >= 3;
    xsph |= s.physics.xsph > 0;
    shifting |= s.physics.shifting > 0;
    thermal |= s.physics.thermal_energy;
    stabilised |= s.physics.surface_tension.stabilised;
    stage_h |= s.interface.hdx_curvature != s.hdx;
    no_skin |= s.skin == 0;
  }
  EXPECT_TRUE(walls && gravity && hydrostatic && three_phases && xsph && shifting && thermal && stabilised && stage_h &&
              no_skin);
}

TEST(PhysicsFingerprint, IsTheSameForOneAndTwoThreads) {
  omp_set_num_threads(1);
  const PhysicsFingerprint one = physics_fingerprint();
  omp_set_num_threads(2);
  const PhysicsFingerprint two = physics_fingerprint();
  omp_set_num_threads(1);
  ASSERT_EQ(one.runs.size(), two.runs.size());
  for (std::size_t i = 0; i < one.runs.size(); ++i) EXPECT_EQ(one.runs[i].hash, two.runs[i].hash) << one.runs[i].name;
  EXPECT_EQ(one.hash, two.hash);
  EXPECT_EQ(one.hash.size(), 16u);
}

TEST(PhysicsFingerprint, OneUlpOfSigmaChangesThatRunAlone) {
  std::vector<FingerprintCase> cases = fingerprint_cases();
  FingerprintCase changed = cases.front();  // the CSF rod, sigma = 1
  char sigma[80];
  std::snprintf(sigma, sizeof sigma, "physics.surface_tension={model='csf', sigma=%.17g}",
                static_cast<double>(std::nextafter(Real(1), Real(2))));  // one ulp of the build's Real
  changed.scene.apply_override(sigma);
  const FingerprintRun base = run_fingerprint_case(cases.front()), moved = run_fingerprint_case(changed);
  EXPECT_NE(base.hash, moved.hash);
  EXPECT_EQ(base.steps, moved.steps);
  EXPECT_EQ(run_fingerprint_case(cases[1]).hash, run_fingerprint_case(cases[1]).hash);  // the others repeat
}

}  // namespace
}  // namespace sphst
