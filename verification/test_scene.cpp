// Scene files: reading into SceneConfig, every class of error, --set overrides, the scene as run.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>

#include "scene/scene_config.hpp"
#include "scene/scene_keys.hpp"
#include "scene/scene_document.hpp"

namespace sphst {
namespace {

// The static flat interface of docs/formulation.md §6.1. The two phases are spelt differently
// (1.0 / 1) so that a test can replace a value of one of them.
const std::string flat_interface = R"(# Static flat interface
dim = 2

[domain]
min = [0.0, 0.0]
max = [0.5, 1.0]
periodic = [true, true]

[discretization]
dx = 0.01
kernel = "quintic"
hdx = 1.5

[[phase]]
name = "outer"
rho0 = 1.0
c = 20.0
mu = 0.0

[[phase]]
name = "inner"
rho0 = 1
c = 20

[particles]
fill_phase = 0

[[particles.region]]
shape = "band"
axis = 1
min = 0.25
max = 0.75
phase = 1

[initial]
velocity = { type = "random", speed = 0.05, seed = 1 }

[time]
t_end = 0.5
dt = "auto"

[output]
every = 200
)";

// text with the first occurrence of from replaced by to (which must occur).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the scene";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

class SceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    folder_ = std::filesystem::temp_directory_path() /
              ("sphst_test_scene_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  std::filesystem::path write(const std::string& text, const std::string& name = "scene.toml") {
    const std::filesystem::path file = folder_ / name;
    std::ofstream(file) << text;
    return file;
  }

  SceneConfig read(const std::string& text) {
    SceneDocument doc = SceneDocument::load(write(text));
    return read_scene_config(doc);
  }

  // Reading text must fail at key with exactly this reason (or one containing it).
  void expect_error(const std::string& text, const std::string& key, const std::string& reason,
                    bool exact = true) {
    const std::filesystem::path file = folder_ / "scene.toml";
    try {
      read(text);
      ADD_FAILURE() << "no SceneError; expected key '" << key << "': " << reason;
    } catch (const SceneError& error) {
      EXPECT_EQ(error.file(), file);
      EXPECT_EQ(error.key(), key) << error.what();
      if (exact) EXPECT_EQ(error.reason(), reason);
      else EXPECT_NE(error.reason().find(reason), std::string::npos) << error.what();
    }
  }

  std::filesystem::path folder_;
};

TEST_F(SceneTest, FlatInterfaceReadsIntoConfig) {
  const SceneConfig config = read(flat_interface);
  EXPECT_EQ(config.file, folder_ / "scene.toml");
  EXPECT_EQ(config.dim, 2);
  EXPECT_EQ(config.domain_min, (std::array<Real, 3>{0, 0, 0}));
  EXPECT_EQ(config.domain_max, (std::array<Real, 3>{0.5, 1, 0}));
  EXPECT_EQ(config.periodic, (std::array<bool, 3>{true, true, false}));
  EXPECT_EQ(config.dx, 0.01);
  EXPECT_EQ(config.kernel, KernelType::quintic);
  EXPECT_EQ(config.hdx, 1.5);
  EXPECT_DOUBLE_EQ(config.h(), 0.015);
  EXPECT_EQ(config.pair_storage, PairStorage::full);  // the default
  ASSERT_EQ(config.phases.size(), 2u);
  EXPECT_EQ(config.phases[0].name, "outer");
  EXPECT_EQ(config.phases[1].name, "inner");
  EXPECT_EQ(config.phases[1].rho0, 1.0);
  EXPECT_EQ(config.phases[1].c, 20.0);
  EXPECT_EQ(config.phases[1].mu, 0.0);
  EXPECT_FALSE(config.particle_file);
  EXPECT_EQ(config.fill_phase, 0);
  ASSERT_EQ(config.regions.size(), 1u);
  EXPECT_EQ(config.regions[0].shape, RegionConfig::Shape::band);
  EXPECT_EQ(config.regions[0].axis, 1);
  EXPECT_EQ(config.regions[0].lower, 0.25);
  EXPECT_EQ(config.regions[0].upper, 0.75);
  EXPECT_EQ(config.regions[0].phase, 1);
  EXPECT_EQ(config.initial_velocity.type, InitialVelocityConfig::Type::random);
  EXPECT_EQ(config.initial_velocity.speed, 0.05);
  EXPECT_EQ(config.initial_velocity.seed, 1u);
  EXPECT_EQ(config.t_end, 0.5);
  EXPECT_FALSE(config.dt);
  EXPECT_EQ(config.output_every, 200);
  EXPECT_EQ(config.diagnostics_every, 1);
}

// The example of docs/scene_reference.md is the same scene.
TEST_F(SceneTest, ReferenceExampleReads) {
  std::ifstream in(std::filesystem::path(SPHST_SOURCE_DIR) / "docs" / "scene_reference.md");
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t start = page.find("```toml\n");
  ASSERT_NE(start, std::string::npos);
  const std::size_t end = page.find("```", start + 8);
  const std::string example = page.substr(start + 8, end - start - 8);
  EXPECT_EQ(SceneDocument::load(write(example, "example.toml")).content_hash(),
            SceneDocument::load(write(replaced(replaced(flat_interface, "rho0 = 1\n", "rho0 = 1.0\n"),
                                               "c = 20\n", "c = 20.0\nmu = 0.0\n")))
                .content_hash());
  EXPECT_NO_THROW(read(example));
}

TEST_F(SceneTest, DefaultsAndOtherShapes) {
  std::string text = replaced(flat_interface, "periodic = [true, true]\n", "");
  text = replaced(text, "velocity = { type = \"random\", speed = 0.05, seed = 1 }\n", "");
  text = replaced(text, "dt = \"auto\"", "dt = 1e-4");
  text = replaced(text, "[[particles.region]]", R"([[particles.region]]
shape = "box"
min = [0.1, 0.2]
max = [0.3, 0.4]
phase = 1

[[particles.region]]
shape = "disc"
center = [0.25, 0.5]
radius = 0.1
phase = 0

[[particles.region]])");
  const SceneConfig config = read(text);
  EXPECT_EQ(config.periodic, (std::array<bool, 3>{false, false, false}));
  EXPECT_EQ(config.initial_velocity.type, InitialVelocityConfig::Type::zero);
  EXPECT_EQ(config.dt, 1e-4);
  ASSERT_EQ(config.regions.size(), 3u);
  EXPECT_EQ(config.regions[0].shape, RegionConfig::Shape::box);
  EXPECT_EQ(config.regions[0].min, (std::array<Real, 3>{0.1, 0.2, 0}));
  EXPECT_EQ(config.regions[0].max, (std::array<Real, 3>{0.3, 0.4, 0}));
  EXPECT_EQ(config.regions[1].shape, RegionConfig::Shape::ball);
  EXPECT_EQ(config.regions[1].center, (std::array<Real, 3>{0.25, 0.5, 0}));
  EXPECT_EQ(config.regions[1].radius, 0.1);
  EXPECT_EQ(config.regions[1].phase, 0);
  EXPECT_EQ(config.regions[2].shape, RegionConfig::Shape::band);
}

TEST_F(SceneTest, ParticleFileResolvedAgainstSceneFolder) {
  write("x,y,u,v\n", "particles.csv");
  std::string text = replaced(flat_interface, "fill_phase = 0", "file = \"particles.csv\"");
  text = replaced(text, "[[particles.region]]\nshape = \"band\"\naxis = 1\nmin = 0.25\nmax = 0.75\nphase = 1\n", "");
  text = replaced(text, "{ type = \"random\", speed = 0.05, seed = 1 }", "{ type = \"file\" }");
  const SceneConfig config = read(text);
  EXPECT_EQ(config.particle_file, folder_ / "particles.csv");
  EXPECT_TRUE(config.regions.empty());
  EXPECT_EQ(config.initial_velocity.type, InitialVelocityConfig::Type::file);
}

TEST_F(SceneTest, ErrorMessageNamesFileAndKey) {
  const std::filesystem::path file = write(replaced(flat_interface, "dx = 0.01", "dx = 0"));
  SceneDocument doc = SceneDocument::load(file);
  try {
    read_scene_config(doc);
    FAIL() << "no SceneError";
  } catch (const SceneError& error) {
    EXPECT_EQ(std::string(error.what()), file.string() + ": key 'discretization.dx': must be > 0 and finite (got 0)");
  }
}

TEST_F(SceneTest, UnknownTopLevelKey) {
  expect_error("foo = 1\n" + flat_interface, "foo", "unknown key");
  expect_error("dimm = 3\n" + flat_interface, "dimm", "unknown key (did you mean 'dim'?)");
}

TEST_F(SceneTest, UnknownNestedKey) {
  expect_error(replaced(flat_interface, "hdx = 1.5", "hdx = 1.5\nhddx = 1.5"), "discretization.hddx",
               "unknown key (did you mean 'discretization.hdx'?)");
  expect_error(replaced(flat_interface, "speed = 0.05", "speed = 0.05, spead = 1"), "initial.velocity.spead",
               "unknown key (did you mean 'initial.velocity.speed'?)");
  expect_error(replaced(flat_interface, "c = 20\n", "c = 20\nmuu = 0.1\n"), "phase.1.muu",
               "unknown key (did you mean 'phase.1.mu'?)");
  expect_error(flat_interface + "[extra]\n", "extra", "unknown key");
}

// A misspelt table or key is named before the missing-key or cross-key error it would cause.
TEST_F(SceneTest, TyposAreNamedBeforeTheErrorsTheyCause) {
  expect_error(replaced(flat_interface, "hdx = 1.5", "hdxx = 1.5"), "discretization.hdxx",
               "unknown key (did you mean 'discretization.hdx'?)");  // not "missing discretization.hdx"
  const std::string viscous = replaced(replaced(flat_interface, "c = 20\n", "c = 20\nmu = 0.1\n"), "[time]",
                                       "[physics]\nviscosity = \"morris\"\n\n[time]");
  ASSERT_NO_THROW(read(viscous));
  expect_error(replaced(viscous, "[physics]", "[physic]"), "physic.viscosity",
               "unknown key (did you mean 'physics.viscosity'?)");  // not "phase.1.mu needs viscosity"
  expect_error(replaced(viscous, "mu = 0.1", "muu = 0.1"), "phase.1.muu", "unknown key (did you mean 'phase.1.mu'?)");
}

// [output] fields: known names, each once, and only what the scene computes.
TEST_F(SceneTest, OutputFields) {
  const std::string csf = replaced(flat_interface, "[time]", "[physics]\nsurface_tension = { model = \"csf\", sigma = 1.0 }\n\n[time]");
  const auto with_fields = [](const std::string& scene, const std::string& list) {
    return replaced(scene, "every = 200", "every = 200\nfields = " + list);
  };
  EXPECT_EQ(read(with_fields(csf, "[\"curvature\", \"volume\"]")).output_fields,
            (std::vector<OutputField>{OutputField::curvature, OutputField::volume}));
  EXPECT_TRUE(read(csf).output_fields.empty());  // the default output is unchanged
  expect_error(with_fields(csf, "[\"curvatur\"]"), "output.fields.0",
               "unknown field 'curvatur' (valid: color_smoothed, normal, curvature, reliable, volume, p_star, surface_tension_acceleration, acceleration)");
  expect_error(with_fields(flat_interface, "[\"volume\", \"normal\"]"), "output.fields.1",
               "'normal' is computed only with a surface-tension model and two phases");
  expect_error(with_fields(csf, "[\"p_star\"]"), "output.fields.0",
               "'p_star' needs a surface-tension model that replaces the pressure (singularity_free)");
  expect_error(with_fields(csf, "[\"volume\", \"volume\"]"), "output.fields.1", "'volume' is listed twice");
}

// The list of keys is the reference's: each is documented in docs/scene_reference.md.
TEST(SceneKeys, EveryKeyIsDocumented) {
  std::ifstream in(std::string(SPHST_SOURCE_DIR) + "/docs/scene_reference.md");
  const std::string reference((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(reference.empty());
  for (std::string_view key : scene_keys) {
    const std::string name(key.substr(key.rfind('.') == std::string_view::npos ? 0 : key.rfind('.') + 1));
    EXPECT_NE(reference.find("`" + name + "`"), std::string::npos) << key;
  }
}

TEST_F(SceneTest, FirstUnknownKeyInFileOrder) {
  expect_error("zzz = 1\n" + flat_interface + "aaa = 1\n", "zzz", "unknown key");
}

TEST_F(SceneTest, WrongType) {
  expect_error(replaced(flat_interface, "dx = 0.01", "dx = \"small\""), "discretization.dx",
               "expected number, got string");
  expect_error(replaced(flat_interface, "dim = 2", "dim = 2.0"), "dim", "expected integer, got float");
  expect_error(replaced(flat_interface, "min = [0.0, 0.0]", "min = [0.0, \"a\"]"), "domain.min.1",
               "expected number, got string");
  expect_error(replaced(flat_interface, "periodic = [true, true]", "periodic = true"), "domain.periodic",
               "expected array, got boolean");
  expect_error(replaced(flat_interface, "min = [0.0, 0.0]", "min = [0.0, 0.0, 0.0]"), "domain.min",
               "expected 2 values (one per axis), got 3");
  expect_error(replaced(flat_interface, "{ type = \"random\", speed = 0.05, seed = 1 }", "1"), "initial.velocity",
               "expected table, got integer");
}

TEST_F(SceneTest, MissingRequiredKey) {
  expect_error(replaced(flat_interface, "t_end = 0.5\n", ""), "time.t_end", "missing required key");
  expect_error(replaced(flat_interface, "name = \"inner\"\n", ""), "phase.1.name", "missing required key");
  expect_error(replaced(flat_interface, ", seed = 1", ""), "initial.velocity.seed", "missing required key");
}

TEST_F(SceneTest, OscillatingRodVelocity) {
  const std::string rod = "{ type = \"oscillating_rod\", V0 = 10, r0 = 0.05, center = [0.25, 0.5] }";
  const SceneConfig config = read(replaced(flat_interface, "{ type = \"random\", speed = 0.05, seed = 1 }", rod));
  EXPECT_EQ(config.initial_velocity.type, InitialVelocityConfig::Type::oscillating_rod);
  EXPECT_EQ(config.initial_velocity.V0, 10.0);
  EXPECT_EQ(config.initial_velocity.r0, 0.05);
  EXPECT_EQ(config.initial_velocity.center[0], 0.25);
  EXPECT_EQ(config.initial_velocity.center[1], 0.5);
  expect_error(replaced(flat_interface, "{ type = \"random\", speed = 0.05, seed = 1 }",
                        "{ type = \"oscillating_rod\", V0 = 10, center = [0.25, 0.5] }"),
               "initial.velocity.r0", "missing required key");
  expect_error(replaced(flat_interface, "{ type = \"random\", speed = 0.05, seed = 1 }",
                        "{ type = \"oscillating_rod\", V0 = -1, r0 = 0.05, center = [0.25, 0.5] }"),
               "initial.velocity.V0", "must be > 0", false);
}

TEST_F(SceneTest, DropModeTwoVelocity) {
  const std::string random = "{ type = \"random\", speed = 0.05, seed = 1 }";
  const SceneConfig config =
      read(replaced(flat_interface, random, "{ type = \"drop_mode2\", U = 0.5, radius = 0.2, center = [0.25, 0.5] }"));
  EXPECT_EQ(config.initial_velocity.type, InitialVelocityConfig::Type::drop_mode2);
  EXPECT_EQ(config.initial_velocity.U, 0.5);
  EXPECT_EQ(config.initial_velocity.radius, 0.2);
  EXPECT_EQ(config.initial_velocity.center[1], 0.5);
  expect_error(replaced(flat_interface, random, "{ type = \"drop_mode2\", U = 0.5, center = [0.25, 0.5] }"),
               "initial.velocity.radius", "missing required key");
  expect_error(replaced(flat_interface, random, "{ type = \"drop_mode2\", U = 0.5, radius = 0, center = [0.25, 0.5] }"),
               "initial.velocity.radius", "must be > 0", false);
  expect_error(replaced(flat_interface, random, "{ type = \"drop_mode2\", U = 0.5, radius = 0.2, center = [0.25] }"),
               "initial.velocity.center", "", false);
}

TEST_F(SceneTest, NonPositiveSpacingAndSmoothingLength) {
  expect_error(replaced(flat_interface, "dx = 0.01", "dx = 0"), "discretization.dx", "must be > 0 and finite (got 0)");
  expect_error(replaced(flat_interface, "dx = 0.01", "dx = -0.01"), "discretization.dx",
               "must be > 0 and finite (got -0.01)");
  expect_error(replaced(flat_interface, "hdx = 1.5", "hdx = 0.0"), "discretization.hdx", "must be > 0 and finite (got 0)");
  expect_error(replaced(flat_interface, "hdx = 1.5", "hdx = inf"), "discretization.hdx", "must be > 0 and finite (got inf)");
  expect_error(replaced(flat_interface, "dx = 0.01", "dx = nan"), "discretization.dx", "must be > 0 and finite (got nan)");
}

TEST_F(SceneTest, NonPhysicalPhase) {
  expect_error(replaced(flat_interface, "rho0 = 1\n", "rho0 = -1\n"), "phase.1.rho0", "must be > 0 and finite (got -1)");
  expect_error(replaced(flat_interface, "mu = 0.0", "mu = -0.5"), "phase.0.mu", "must be >= 0 and finite (got -0.5)");
  expect_error(replaced(flat_interface, "\"inner\"", "\"outer\""), "phase.1.name",
               "duplicate phase name 'outer'");
}

TEST_F(SceneTest, BadKernelName) {
  expect_error(replaced(flat_interface, "\"quintic\"", "\"quintik\""), "discretization.kernel",
               "unknown kernel 'quintik' (valid: cubic, quintic, wendland_c2, wendland_c4, gaussian)");
}

TEST_F(SceneTest, BadTimeStep) {
  expect_error(replaced(flat_interface, "\"auto\"", "\"fast\""), "time.dt",
               "expected \"auto\" or a number > 0, got \"fast\"");
  expect_error(replaced(flat_interface, "\"auto\"", "-1e-4"), "time.dt", "must be > 0 and finite (got -0.0001)");
}

TEST_F(SceneTest, OutOfRangeIndex) {
  expect_error(replaced(flat_interface, "phase = 1", "phase = 2"), "particles.region.0.phase",
               "must be in 0..1 (got 2)");
  expect_error(replaced(flat_interface, "fill_phase = 0", "fill_phase = -1"), "particles.fill_phase",
               "must be in 0..1 (got -1)");
  expect_error(replaced(flat_interface, "axis = 1", "axis = 2"), "particles.region.0.axis",
               "must be in 0..1 (got 2)");
  expect_error(replaced(flat_interface, "dim = 2", "dim = 4"), "dim", "must be in 2..3 (got 4)");
  expect_error(replaced(flat_interface, "every = 200", "every = 0"), "output.every", "must be >= 1 (got 0)");
}

TEST_F(SceneTest, BadRegion) {
  expect_error(replaced(flat_interface, "max = 0.75", "max = 0.2"), "particles.region.0.max",
               "must exceed min = 0.25 (got 0.2)");
  expect_error(replaced(flat_interface, "\"band\"", "\"sphere\""), "particles.region.0.shape",
               "expected \"box\", \"band\" or \"disc\" in 2D, got \"sphere\"");
  expect_error(replaced(flat_interface, "max = [0.5, 1.0]", "max = [0.5, 0.0]"), "domain.max",
               "must be finite and exceed min on every axis (axis 1: min 0, max 0)");
}

TEST_F(SceneTest, ParticleFileAndRegionsTogether) {
  write("x,y\n", "particles.csv");
  expect_error(replaced(flat_interface, "fill_phase = 0", "file = \"particles.csv\""), "particles",
               "give either file or a lattice fill (fill_phase, [[particles.region]], interface_wave), not both");
}

TEST_F(SceneTest, MissingParticleFile) {
  std::string text = replaced(flat_interface, "fill_phase = 0", "file = \"missing.csv\"");
  text = replaced(text, "[[particles.region]]\nshape = \"band\"\naxis = 1\nmin = 0.25\nmax = 0.75\nphase = 1\n", "");
  expect_error(text, "particles.file", "file not found: " + (folder_ / "missing.csv").string());
}

TEST_F(SceneTest, VelocityFromFileNeedsParticleFile) {
  expect_error(replaced(flat_interface, "type = \"random\", speed = 0.05, seed = 1", "type = \"file\""),
               "initial.velocity.type", "\"file\" needs a particle file ([particles] file)");
}

TEST_F(SceneTest, SyntaxErrorGivesLine) {
  expect_error("dim = 2\n\n[domain\nmin = [0, 0]\n", "", "TOML syntax error at line 3", false);
}

TEST_F(SceneTest, ParseFromMemoryEqualsLoad) {
  const std::filesystem::path file = write(flat_interface);
  SceneDocument loaded = SceneDocument::load(file);
  SceneDocument parsed = SceneDocument::parse(flat_interface, file);
  EXPECT_EQ(parsed.file(), file);
  EXPECT_EQ(parsed.to_toml(), loaded.to_toml());
  EXPECT_EQ(read_scene_config(parsed).regions.size(), read_scene_config(loaded).regions.size());
}

TEST_F(SceneTest, ParseErrorNamesTheGivenName) {
  try {
    SceneDocument::parse("dim = 2\n[domain\n", "in_memory/scene.toml");
    FAIL() << "no SceneError";
  } catch (const SceneError& error) {
    EXPECT_EQ(error.file(), "in_memory/scene.toml");
    EXPECT_EQ(error.key(), "");
    EXPECT_NE(error.reason().find("TOML syntax error at line 2"), std::string::npos) << error.what();
  }
}

// toml++ 3.3.0 reaches __builtin_unreachable when it asks whether some non-ASCII code points are
// whitespace (ci/sanitizer_ignorelist.txt); the reader must still give the TOML answer.
TEST_F(SceneTest, NonAsciiCodePointsGiveTheTomlAnswer) {
  EXPECT_THROW(SceneDocument::parse("\xd0\xa0", "s.toml"), SceneError);  // U+0420, found by fuzz_scene_reader
  EXPECT_THROW(SceneDocument::parse("dx = 1.\xc2\xa7\n", "s.toml"), SceneError);
  SceneDocument doc = SceneDocument::parse("s = \"\"\"\\\n\xc2\xa7\"\"\"\n", "s.toml");  // toml++ issue 190
  EXPECT_EQ(doc.get<std::string>("s"), "\xc2\xa7");
}

TEST_F(SceneTest, MissingSceneFile) {
  try {
    SceneDocument::load(folder_ / "nowhere.toml");
    FAIL() << "no SceneError";
  } catch (const SceneError& error) {
    EXPECT_EQ(error.file(), folder_ / "nowhere.toml");
    EXPECT_EQ(error.key(), "");
    EXPECT_EQ(error.reason(), "cannot read the scene file");
  }
}

TEST_F(SceneTest, OverrideFloat) {
  SceneDocument doc = SceneDocument::load(write(flat_interface));
  doc.apply_override("discretization.dx=0.02");
  doc.apply_override(" time.dt = 1e-4 ");
  const SceneConfig config = read_scene_config(doc);
  EXPECT_EQ(config.dx, 0.02);
  EXPECT_EQ(config.dt, 1e-4);
}

TEST_F(SceneTest, OverrideArrayOfTablesAndInlineTable) {
  SceneDocument doc = SceneDocument::load(write(flat_interface));
  doc.apply_override("phase.1.mu=0.1");
  doc.apply_override("physics.viscosity=\"morris\"");
  doc.apply_override("initial.velocity.speed=0.2");
  doc.apply_override("domain.periodic=[false, true]");
  const SceneConfig config = read_scene_config(doc);
  EXPECT_EQ(config.phases[0].mu, 0.0);
  EXPECT_EQ(config.phases[1].mu, 0.1);
  EXPECT_EQ(config.initial_velocity.speed, 0.2);
  EXPECT_EQ(config.periodic, (std::array<bool, 3>{false, true, false}));
}

TEST_F(SceneTest, OverrideOfUnknownKeyFailsAsUnknown) {
  for (const std::string key : {"discretization.hddx", "extra.table.key"}) {
    SceneDocument doc = SceneDocument::load(write(flat_interface));
    doc.apply_override(key + "=2");
    try {
      read_scene_config(doc);
      ADD_FAILURE() << "no SceneError for " << key;
    } catch (const SceneError& error) {
      EXPECT_EQ(error.key(), key);
      EXPECT_EQ(error.reason().substr(0, 11), "unknown key");
    }
  }
}

TEST_F(SceneTest, MalformedOverride) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"discretization.dx", "discretization.dx"},         // no '='
      {"=0.1", ""},                                       // empty key
      {"discretization..dx=0.1", "discretization..dx"},   // empty component
      {"discretization.dx=", "discretization.dx"},        // no value
      {"discretization.dx=0.0.1", "discretization.dx"},   // not a TOML value
      {"discretization.kernel=cubic", "discretization.kernel"},  // unquoted string
      {"phase.2.mu=0.1", "phase.2.mu"},                   // index out of range
      {"phase.x.mu=0.1", "phase.x.mu"},                   // not an index
      {"dim.x=1", "dim.x"},                               // dim is not a table
  };
  for (const auto& [assignment, key] : cases) {
    SceneDocument doc = SceneDocument::load(write(flat_interface));
    try {
      doc.apply_override(assignment);
      ADD_FAILURE() << "no SceneError for '" << assignment << "'";
    } catch (const SceneError& error) {
      EXPECT_EQ(error.key(), key) << error.what();
      EXPECT_EQ(error.reason().substr(0, 18), "malformed override") << error.what();
    }
  }
}

TEST_F(SceneTest, SceneAsRunRoundTrips) {
  SceneDocument doc = SceneDocument::load(write(flat_interface));
  doc.apply_override("phase.1.mu=0.1");
  doc.apply_override("physics.viscosity=\"morris\"");
  doc.apply_override("time.t_end=0.3333333333333333");
  const std::string text = doc.to_toml();
  EXPECT_EQ(toml::parse(text), toml::parse(replaced(replaced(flat_interface, "c = 20\n", "c = 20\nmu = 0.1\n"),
                                                    "t_end = 0.5", "t_end = 0.3333333333333333") +
                                           "\n[physics]\nviscosity = \"morris\"\n"));
  SceneDocument again = SceneDocument::load(write(text, "as_run.toml"));
  EXPECT_EQ(again.to_toml(), text);
  EXPECT_EQ(again.content_hash(), doc.content_hash());
  EXPECT_EQ(read_scene_config(again).phases[1].mu, 0.1);
}

// toml++ 3.3.0 casts log10 of such values out of range when it lays out an array
// (ci/sanitizer_ignorelist.txt); the scene as run must still hold them exactly.
TEST_F(SceneTest, SceneAsRunWithSmallAndNonFiniteArrayValuesRoundTrips) {
  const std::string text = "a = [0.1, 0.0, -0.05, 1e-300]\nb = [inf, -inf]\nc = [[0.01], [-0.001]]\n";
  EXPECT_EQ(toml::parse(SceneDocument::parse(text, "s.toml").to_toml()), toml::parse(text));
  const toml::table nan = toml::parse(SceneDocument::parse("d = [nan, 0.01]\n", "s.toml").to_toml());
  EXPECT_TRUE(std::isnan(nan["d"][0].value_or(0.0)));
  EXPECT_EQ(nan["d"][1].value_or(0.0), 0.01);
}

TEST_F(SceneTest, HashIdentifiesContent) {
  SceneDocument doc = SceneDocument::load(write(flat_interface));
  const std::string hash = doc.content_hash();
  EXPECT_EQ(hash.size(), 16u);
  EXPECT_EQ(hash.find_first_not_of("0123456789abcdef"), std::string::npos);
  // Comments and layout do not change it; a value does.
  EXPECT_EQ(SceneDocument::load(write("# another comment\n\n" + flat_interface, "b.toml")).content_hash(), hash);
  doc.apply_override("discretization.dx=0.02");
  EXPECT_NE(doc.content_hash(), hash);
}

TEST_F(SceneTest, PhysicsKeysAndTheirDefaults) {
  SceneConfig config = read(flat_interface);
  EXPECT_EQ(config.physics.density, DensityForm::summation);
  EXPECT_EQ(config.physics.volume, ParticleVolume::mass_over_density);
  EXPECT_EQ(config.physics.eos, EosType::isothermal);
  EXPECT_EQ(config.physics.pressure, PressureForm::symmetric);
  EXPECT_EQ(config.physics.viscosity, ViscosityModel::none);
  EXPECT_EQ(config.physics.xsph, 0.0);
  EXPECT_EQ(config.physics.shifting, 0.0);
  EXPECT_EQ(config.physics.background_pressure, 0.0);
  EXPECT_FALSE(config.physics.thermal_energy);
  EXPECT_EQ(config.time.integrator, IntegratorType::verlet);
  EXPECT_FALSE(config.time.allow_unstable_dt);
  const std::string with_gamma =
      replaced(replaced(flat_interface, "mu = 0.0", "mu = 0.0\ngamma = 7"), "c = 20\n", "c = 20\ngamma = 1.4\n");
  config = read(with_gamma + "\n[physics]\ndensity = \"continuity\"\neos = \"tait\"\npressure = \"rho2\"\n"
                "viscosity = \"artificial\"\nartificial_alpha = 0.05\nxsph = 0.5\nshifting = 2\nthermal_energy = true\n"
                "background_pressure = 30\n");
  EXPECT_EQ(config.physics.density, DensityForm::continuity);
  EXPECT_EQ(config.physics.pressure, PressureForm::rho2);
  EXPECT_EQ(config.physics.viscosity, ViscosityModel::artificial);
  EXPECT_EQ(config.physics.artificial_alpha, 0.05);
  EXPECT_EQ(config.physics.xsph, 0.5);
  EXPECT_EQ(config.physics.shifting, 2.0);
  EXPECT_EQ(config.physics.background_pressure, 30.0);
  EXPECT_TRUE(config.physics.thermal_energy);
  EXPECT_EQ(config.phases[0].gamma, 7.0);
  EXPECT_EQ(config.phases[1].gamma, 1.4);
  config = read(flat_interface + "\n[physics]\nparticle_volume = \"inverse_number_density\"\npressure = \"hu_adams\"\n");
  EXPECT_EQ(config.physics.volume, ParticleVolume::inverse_number_density);
  EXPECT_EQ(config.physics.pressure, PressureForm::hu_adams);
}

TEST_F(SceneTest, PhysicsKeyErrors) {
  expect_error(flat_interface + "\n[physics]\nviscosity = \"laminar\"\n", "physics.viscosity",
               "expected one of \"none\", \"morris\", \"artificial\", got \"laminar\"");
  expect_error(replaced(flat_interface, "mu = 0.0", "mu = 0.1"), "phase.0.mu",
               "mu > 0 needs [physics] viscosity = \"morris\"", false);
  expect_error(flat_interface + "\n[physics]\nviscosity = \"artificial\"\n", "physics.artificial_alpha",
               "missing required key");
  expect_error(flat_interface + "\n[physics]\nartificial_alpha = 0.1\n", "physics.artificial_alpha",
               "applies only to viscosity = \"artificial\"");
  expect_error(flat_interface + "\n[physics]\nparticle_volume = \"number\"\n", "physics.particle_volume",
               "expected one of \"mass_over_density\", \"inverse_number_density\", got \"number\"");
  expect_error(flat_interface + "\n[physics]\nxsph = 1.5\n", "physics.xsph", "must be <= 1 (got 1.5)");
  expect_error(flat_interface + "\n[physics]\nshifting = -1\n", "physics.shifting", "must be >= 0 and finite (got -1)");
  expect_error(flat_interface + "\n[physics]\nbackground_pressure = -5\n", "physics.background_pressure",
               "must be >= 0 and finite (got -5)");
  expect_error(flat_interface + "\n[physics]\nshifting = 20\n", "physics.shifting", "must be <= 10 (Skillen et al. use 1 to 6) (got 20)");
  expect_error(flat_interface + "\n[physics]\neos = \"tait\"\n", "phase.0.gamma", "missing required key");
  expect_error(replaced(flat_interface, "mu = 0.0", "mu = 0.0\ngamma = 7"), "phase.0.gamma",
               "applies only to eos = \"tait\"");
  expect_error(replaced(flat_interface, "dt = \"auto\"", "dt = \"auto\"\nintegrator = \"euler\""), "time.integrator",
               "expected one of \"pec\", \"verlet\", got \"euler\"");
  expect_error(replaced(flat_interface, "dt = \"auto\"", "dt = \"auto\"\nblowup_ke_factor = 0.5"),
               "time.blowup_ke_factor", "must be > 1 (got 0.5)");  expect_error(replaced(flat_interface, "hdx = 1.5", "hdx = 1.5\npair_storage = \"small\""), "discretization.pair_storage",
               "expected one of \"full\", \"compact\", got \"small\"");
}

TEST_F(SceneTest, SurfaceTensionKeys) {
  SceneConfig config = read(flat_interface + "\n[physics]\nsurface_tension = { model = \"stress\", sigma = 2.5, stabilised = true }\n");
  EXPECT_EQ(config.physics.surface_tension.model, SurfaceTensionModel::stress);
  EXPECT_EQ(config.physics.surface_tension.sigma, 2.5);
  EXPECT_TRUE(config.physics.surface_tension.stabilised);
  EXPECT_EQ(read(flat_interface).physics.surface_tension.model, SurfaceTensionModel::none);
  expect_error(flat_interface + "\n[physics]\nsurface_tension = { model = \"csf\" }\n", "physics.surface_tension.sigma",
               "missing required key");
  expect_error(flat_interface + "\n[physics]\nsurface_tension = { model = \"csf\", sigma = -1 }\n",
               "physics.surface_tension.sigma", "must be > 0 and finite (got -1)");
  expect_error(flat_interface + "\n[physics]\nsurface_tension = { model = \"csf\", sigma = 1, stabilised = true }\n",
               "physics.surface_tension.stabilised", "applies only to model = \"stress\"");
  expect_error(flat_interface + "\n[physics]\nsurface_tension = { model = \"brackbill\", sigma = 1 }\n",
               "physics.surface_tension.model",
               "expected \"none\" or a registered model (csf, stress, singularity_free, variational, stress_hu_adams), got \"brackbill\"");
  // The variational model is the exact gradient of a surface energy: the truncated Gaussian, whose W jumps at
  // its cutoff, has none (solver/surface_tension/variational_surface_energy.hpp).
  expect_error(replaced(flat_interface, "kernel = \"quintic\"", "kernel = \"gaussian\"") +
                   "\n[physics]\nsurface_tension = { model = \"variational\", sigma = 1 }\n",
               "physics.surface_tension.model", "truncated Gaussian", false);
}

}  // namespace
}  // namespace sphst
