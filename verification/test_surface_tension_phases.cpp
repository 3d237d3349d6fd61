// Surface tension of three or more phases (docs/formulation.md §3-4; Hu & Adams 2006): the phase-wise
// decomposition of the pair coefficients, the scene keys and their refusals, and the forces of
// the per-phase colours against the two-phase model they must reduce to.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "flow_test_support.hpp"
#include "run/simulation.hpp"
#include "scene/scene_document.hpp"
#include "setup/make_particles.hpp"
#include "surface_tension/phase_decomposition.hpp"
#include "surface_tension/phase_wise.hpp"
#include "surface_tension/surface_tension.hpp"

namespace sphst {
namespace {

constexpr Real eps = std::numeric_limits<Real>::epsilon();

std::string refusal(int phases, const std::vector<SurfaceTensionPair>& pairs) {
  try {
    phase_wise_sigma(phases, pairs);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

// N = 3: the unique solution sigma_0 = (s01 + s02 - s12)/2 and cyclically, in any pair order.
TEST(PhaseDecomposition, ThreePhasesExact) {
  const std::vector<Real> sigma = phase_wise_sigma(3, std::vector<SurfaceTensionPair>{{1, 2, 0.6}, {0, 1, 1.0}, {2, 0, 0.8}});
  ASSERT_EQ(sigma.size(), 3u);
  // Round-off of a 3x3 least-squares solve on O(1) data: a few eps.
  EXPECT_NEAR(sigma[0], (1.0 + 0.8 - 0.6) / 2, 8 * eps);
  EXPECT_NEAR(sigma[1], (1.0 + 0.6 - 0.8) / 2, 8 * eps);
  EXPECT_NEAR(sigma[2], (0.8 + 0.6 - 1.0) / 2, 8 * eps);
}

std::vector<SurfaceTensionPair> pairs_of(const std::vector<Real>& sigma_k) {
  std::vector<SurfaceTensionPair> pairs;
  for (int i = 0; i < static_cast<int>(sigma_k.size()); ++i)
    for (int j = i + 1; j < static_cast<int>(sigma_k.size()); ++j)
      pairs.push_back({i, j, sigma_k[static_cast<std::size_t>(i)] + sigma_k[static_cast<std::size_t>(j)]});
  return pairs;
}

// N = 4: six pairs, four unknowns. A consistent set (made from sigma_k) comes back to round-off;
// one pair moved by 1 % of its value cannot be split and is refused, as is the triangle inequality.
TEST(PhaseDecomposition, FourPhasesConsistentAndInconsistent) {
  const std::vector<Real> sigma_k = {0.1, 0.25, 0.4, 0.7};
  const std::vector<Real> sigma = phase_wise_sigma(4, pairs_of(sigma_k));
  for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(sigma[k], sigma_k[k], 16 * eps);
  std::vector<SurfaceTensionPair> moved = pairs_of(sigma_k);
  moved[4].sigma *= 1.01;  // pair [1, 3]
  const std::string why = refusal(4, moved);
  EXPECT_NE(why.find("cannot be split"), std::string::npos) << why;
  EXPECT_NE(why.find("pair ["), std::string::npos) << why;
}

TEST(PhaseDecomposition, TriangleInequalityRefused) {
  // s01 = 1 > s02 + s12 = 0.6: sigma_2 = -0.2.
  const std::string why = refusal(3, {{0, 1, 1.0}, {0, 2, 0.3}, {1, 2, 0.3}});
  EXPECT_NE(why.find("phase 2"), std::string::npos) << why;
  EXPECT_NE(why.find("triangle inequality"), std::string::npos) << why;
  // On the boundary (s12 = s01 + s02) sigma_0 = 0, accepted: exactly 0, not -round-off.
  EXPECT_EQ(phase_wise_sigma(3, std::vector<SurfaceTensionPair>{{0, 1, 1.0}, {0, 2, 0.5}, {1, 2, 1.5}})[0], 0.0);
}

TEST(PhaseDecomposition, BadPairsRefused) {
  EXPECT_NE(refusal(3, {{0, 1, 1.0}, {0, 2, 1.0}}).find("pair [1, 2] is missing"), std::string::npos);
  EXPECT_NE(refusal(3, {{0, 1, 1.0}, {1, 0, 1.0}, {0, 2, 1.0}, {1, 2, 1.0}}).find("more than once"), std::string::npos);
  EXPECT_NE(refusal(3, {{0, 3, 1.0}, {0, 1, 1.0}, {1, 2, 1.0}}).find("out of range"), std::string::npos);
  EXPECT_NE(refusal(3, {{1, 1, 1.0}, {0, 1, 1.0}, {1, 2, 1.0}}).find("must differ"), std::string::npos);
  EXPECT_NE(refusal(3, {{0, 1, -1.0}, {0, 2, 1.0}, {1, 2, 1.0}}).find(">= 0"), std::string::npos);
}

// ---- Scene keys ----

const std::string three_phase_head = R"(
dim = 2
[domain]
min = [0.0, 0.0]
max = [1.0, 1.0]
periodic = [true, true]
[discretization]
dx = 0.05
kernel = "quintic"
hdx = 1.5
[[phase]]
name = "a"
rho0 = 1.0
c = 10.0
[[phase]]
name = "b"
rho0 = 1.0
c = 10.0
[[phase]]
name = "c"
rho0 = 1.0
c = 10.0
[particles]
fill_phase = 0
[time]
t_end = 0.1
dt = "auto"
[output]
every = 10
)";

std::string pair_table(int i, int j, double sigma) {
  return "[[physics.surface_tension.pair]]\nphases = [" + std::to_string(i) + ", " + std::to_string(j) +
         "]\nsigma = " + std::to_string(sigma) + "\n";
}

const std::string model_table = "[physics.surface_tension]\nmodel = \"csf\"\n";

SceneConfig read_text(const std::string& text) {
  SceneDocument doc = SceneDocument::parse(text, "three.toml");
  return read_scene_config(doc);
}

void expect_scene_error(const std::string& text, const std::string& key, const std::string& reason_part) {
  try {
    read_text(text);
    ADD_FAILURE() << "no SceneError; expected key '" << key << "'";
  } catch (const SceneError& error) {
    EXPECT_EQ(error.key(), key) << error.what();
    EXPECT_NE(error.reason().find(reason_part), std::string::npos) << error.what();
  }
}

TEST(SurfaceTensionPhaseScene, ReadsPairsAndSplitsThem) {
  const SceneConfig s = read_text(three_phase_head + model_table + pair_table(0, 1, 1.0) + pair_table(2, 0, 0.8) +
                                  pair_table(1, 2, 0.6));
  const SurfaceTensionPhases& st = s.physics.surface_tension_phases;
  ASSERT_TRUE(st.multiphase());
  ASSERT_EQ(st.pairs.size(), 3u);
  EXPECT_EQ(st.pairs[1].i, 2);
  EXPECT_EQ(st.pairs[1].j, 0);
  EXPECT_NEAR(st.phase_sigma[0], 0.6, 8 * eps);
  EXPECT_NEAR(st.phase_sigma[2], 0.2, 8 * eps);
  // The capillary limit of the worst pair: the largest sigma_kl at equal densities.
  EXPECT_EQ(capillary_time_step(s, s.h()), capillary_time_step_limit(s.h(), 1.0, 1.0));
}

TEST(SurfaceTensionPhaseScene, Refusals) {
  const std::string pairs = pair_table(0, 1, 1.0) + pair_table(0, 2, 1.0) + pair_table(1, 2, 1.0);
  const std::string key = "physics.surface_tension.pair";
  expect_scene_error(three_phase_head + model_table, key, "missing");
  expect_scene_error(three_phase_head + model_table + pair_table(0, 1, 1.0) + pair_table(0, 2, 1.0), key,
                     "pair [1, 2] is missing");
  expect_scene_error(three_phase_head + model_table + pairs + pair_table(2, 1, 1.0), key + ".3.phases", "more than once");
  expect_scene_error(three_phase_head + model_table + pair_table(0, 3, 1.0) + pairs, key + ".0.phases", "out of range");
  expect_scene_error(three_phase_head + model_table + pair_table(1, 1, 1.0) + pairs, key + ".0.phases", "must differ");
  expect_scene_error(three_phase_head + model_table + pair_table(0, 1, -1.0) + pair_table(0, 2, 1.0) + pair_table(1, 2, 1.0),
                     key + ".0.sigma", ">= 0");
  expect_scene_error(three_phase_head + model_table + pair_table(0, 1, 1.0) + pair_table(0, 2, 0.3) + pair_table(1, 2, 0.3),
                     key, "triangle inequality");
  expect_scene_error(three_phase_head + model_table + "sigma = 1.0\n" + pairs, "physics.surface_tension.sigma", "not one sigma");
  expect_scene_error(three_phase_head + "[physics.surface_tension]\nmodel = \"none\"\n" + pairs, key,
                     "applies only with a surface-tension model");
  // Pairs in a two-phase scene: two phases give sigma.
  std::string two = three_phase_head;
  two.erase(two.rfind("[[phase]]"), std::string("[[phase]]\nname = \"c\"\nrho0 = 1.0\nc = 10.0\n").size());
  expect_scene_error(two + model_table + "sigma = 1.0\n" + pair_table(0, 1, 1.0), key, "three or more phases");
  // Walls extrapolate one colour.
  std::string walled = three_phase_head;
  walled.replace(walled.find("periodic = [true, true]"), 23, "periodic = [true, false]\nwalls = [false, true]");
  expect_scene_error(walled + model_table + pairs, "domain.walls", "not supported");
}

// ---- Forces ----

// A periodic unit box at dx = 0.02, quintic hdx 1.5, continuity density at rho0 (p = 0 exactly:
// the acceleration is surface tension's, and for the singularity-free form its p* part), a disc
// of phase 1 (R = 0.2, off centre) in phase 0, and phase 2 either absent or a band.
SceneConfig force_scene(SurfaceTensionModel model, int phases, bool band_of_phase_2) {
  SceneConfig s = test::box_scene(2, 1.0, 0.02, KernelType::quintic, 1.5, true);
  s.phases = {{"a", 1.0, 20.0, 0.0}, {"b", 1.0, 20.0, 0.0}};
  if (phases == 3) s.phases.push_back({"c", 1.0, 20.0, 0.0});
  s.physics.density = DensityForm::continuity;
  s.physics.surface_tension.model = model;
  s.interface.hdx_normal = s.interface.hdx_curvature = s.hdx;
  RegionConfig disc;
  disc.shape = RegionConfig::Shape::ball;
  disc.center = {0.47, 0.53, 0};
  disc.radius = 0.2;
  disc.phase = 1;
  s.regions = {disc};
  if (band_of_phase_2) s.regions.push_back(test::band_region(0.6, 0.85, 2));
  return s;
}

void set_pairs(SceneConfig& s, Real s01, Real s02, Real s12) {
  s.physics.surface_tension_phases.pairs = {{0, 1, s01}, {0, 2, s02}, {1, 2, s12}};
  s.physics.surface_tension_phases.phase_sigma = phase_wise_sigma(3, s.physics.surface_tension_phases.pairs);
}

Real max_norm(const std::vector<Vec<2>>& a) {
  Real m = 0;
  for (const Vec<2>& v : a) m = std::max(m, v.norm());
  return m;
}

class PhaseForces : public ::testing::TestWithParam<SurfaceTensionModel> {};

// Phase 2 declared but absent and sigma_0 = 0 (s12 = s01 + s02): phase 0's and phase 2's terms
// add exact zeros and phase 1's colour is the two-phase colour, so every model's acceleration is
// bitwise the two-phase one with sigma = s01.
TEST_P(PhaseForces, AbsentPhaseWithZeroSigma0IsBitwiseTwoPhase) {
  SceneConfig two = force_scene(GetParam(), 2, false);
  two.physics.surface_tension.sigma = 1.0;
  SceneConfig three = force_scene(GetParam(), 3, false);
  set_pairs(three, 1.0, 0.5, 1.5);
  ASSERT_EQ(three.physics.surface_tension_phases.phase_sigma[0], 0.0);
  const Simulation<2> a(two, make_particles<2>(two)), b(three, make_particles<2>(three));
  ASSERT_EQ(a.particles().owned, b.particles().owned);
  for (std::size_t i = 0; i < static_cast<std::size_t>(a.particles().owned); ++i)
    ASSERT_EQ(a.rates().acceleration[i], b.rates().acceleration[i]) << "particle " << i;
  EXPECT_EQ(a.diagnostics().surface_energy, b.diagnostics().surface_energy);
}

// Phase 2 absent, general coefficients (sigma_0 = 0.4, sigma_1 = 0.6, sigma_2 = 0.3): C_0 = 1 - C_1,
// so on this uniform lattice at t = 0 (Shepard sum S and sum_b V_b grad W uniform to round-off) the
// geometry of C_0 is that of C_1 with n and kappa flipped, and CSF's and the stress form's terms
// are one term with sigma_0 + sigma_1 = s01. The singularity-free form splits differently (p*
// gains sigma_0 kappa_1 S, which its force's sigma_0 S grad kappa_1 cancels): here exactly, as the
// pressure force and grad kappa use the same kernel (hdx_curvature = hdx) and S is uniform; on a
// disordered arrangement only to discretisation error. Round-off bound: sums of ~100 terms (eps
// each) amplified at most 1/(|n| h) <= 1/reliable_eps = 100 by the normalisation n / |n| of the
// curvature, about 100 * 100 * eps = 2e-12; 1e-9 max|a| leaves a margin of a few hundred.
TEST_P(PhaseForces, AbsentPhaseIsTwoPhaseWithSigma01) {
  SceneConfig two = force_scene(GetParam(), 2, false);
  two.physics.surface_tension.sigma = 1.0;
  SceneConfig three = force_scene(GetParam(), 3, false);
  set_pairs(three, 1.0, 0.7, 0.9);
  const Simulation<2> a(two, make_particles<2>(two)), b(three, make_particles<2>(three));
  const Real scale = max_norm(a.rates().acceleration);
  ASSERT_GT(scale, 0);
  Real diff = 0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(a.particles().owned); ++i)
    diff = std::max(diff, (a.rates().acceleration[i] - b.rates().acceleration[i]).norm());
  EXPECT_LE(diff, 1e-9 * scale) << "max |a_3 - a_2| = " << diff << ", max |a_2| = " << scale;
  RecordProperty("relative_difference", std::to_string(diff / scale * 1e15) + "e-15");
  // Surface energy sum_k sigma_k sum V |n_k| = (sigma_0 + sigma_1) sum V |n_1| to the same round-off.
  EXPECT_NEAR(a.diagnostics().surface_energy, b.diagnostics().surface_energy, 1e-9 * a.diagnostics().surface_energy);
}

// Three phases present (a disc of 1 and a band of 2 in 0, crossing), the stress form: the sum of
// its pair terms over every particle vanishes to round-off (each pair's term is antisymmetric, for
// every phase's geometry). Bound: the sum of ~N*100 terms of size max|m a| eps.
TEST(PhaseForces, StressFormConservesMomentumWithThreePhases) {
  SceneConfig s = force_scene(SurfaceTensionModel::stress, 3, true);
  set_pairs(s, 1.0, 0.8, 0.6);
  Particles<2> p = make_particles<2>(s);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<Real> u(-0.2 * s.dx, 0.2 * s.dx);
  for (auto& x : p.position) x += Vec<2>(u(rng), u(rng));  // no symmetry to hide an error
  const Simulation<2> sim(s, std::move(p));
  Vec<2> total = Vec<2>::Zero();
  Real scale = 0;
  const auto& q = sim.particles();
  for (std::size_t a = 0; a < static_cast<std::size_t>(q.owned); ++a) {
    EXPECT_EQ(q.pressure[a], 0.0);
    total += q.mass[a] * sim.rates().acceleration[a];
    scale = std::max(scale, q.mass[a] * sim.rates().acceleration[a].norm());
  }
  ASSERT_GT(scale, 0);
  EXPECT_LE(total.norm(), 100.0 * static_cast<Real>(q.owned) * eps * scale) << "sum m a = " << total.transpose();
}

INSTANTIATE_TEST_SUITE_P(Models, PhaseForces,
                         ::testing::Values(SurfaceTensionModel::csf, SurfaceTensionModel::stress,
                                           SurfaceTensionModel::singularity_free),
                         [](const auto& info) { return std::string(surface_tension_model<2>(info.param).name); });

}  // namespace
}  // namespace sphst
