// A run made to explode (fixed dt far above the sound limit, allowed by allow_unstable_dt)
// is detected, reported with the step, the time and a particle, and leaves the output written
// before it valid: every file listed in particles.pvd reads back whole, diagnostics.csv has
// complete rows, summary.json says "blown_up". Without allow_unstable_dt the same scene is
// refused before anything is written.
#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "run/run_scene.hpp"

namespace sphst {
namespace {

class BlowUp : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("sphst_blow_up_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  SceneDocument flat_interface(const std::vector<std::string>& overrides) {
    SceneDocument doc = SceneDocument::load(std::filesystem::path(SPHST_SOURCE_DIR) / "verification/cases/static_interface/static_flat_interface.toml");
    for (const auto& o : overrides) doc.apply_override(o);
    return doc;
  }
  std::filesystem::path dir_;
};

TEST_F(BlowUp, DetectedReportedAndEarlierOutputIntact) {
  // The sound limit is 0.25 h / c = 1.9e-4; dt = 4e-3 is 21 x that (8 x still ran stably).
  SceneDocument doc = flat_interface({"time.dt=4e-3", "time.allow_unstable_dt=true", "output.every=2"});
  const SceneConfig scene = read_scene_config(doc);
  RunOptions options;
  options.out_dir = dir_;
  options.threads = 1;
  const RunSummary summary = run_scene(scene, doc, options);
  ASSERT_TRUE(summary.blow_up.has_value()) << "the run did not blow up in " << summary.steps << " steps";
  EXPECT_GT(summary.blow_up->step, 0);
  EXPECT_EQ(summary.blow_up->step, summary.steps);
  EXPECT_GE(summary.blow_up->particle, 0);
  EXPECT_LT(summary.blow_up->particle, 5000);
  EXPECT_FALSE(summary.blow_up->reason.empty());
  std::cout << "blew up at step " << summary.blow_up->step << ", t = " << summary.blow_up->time << ", particle "
            << summary.blow_up->particle << ": " << summary.blow_up->reason << "\n";

  const nlohmann::json json = nlohmann::json::parse(std::ifstream(dir_ / "summary.json"));
  EXPECT_EQ(json["status"], "blown_up");
  EXPECT_EQ(json["blow_up"]["step"], summary.blow_up->step);

  std::ifstream pvd_file(dir_ / "particles.pvd");
  const std::string pvd((std::istreambuf_iterator<char>(pvd_file)), std::istreambuf_iterator<char>());
  EXPECT_NE(pvd.find("</VTKFile>"), std::string::npos);  // closed, valid XML
  int files = 0;
  const std::regex entry("file=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), entry); it != std::sregex_iterator(); ++it, ++files) {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((dir_ / (*it)[1].str()).c_str());
    reader->Update();
    EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 5000) << (*it)[1].str();
  }
  EXPECT_GE(files, 1);
  for (const auto& entry_path : std::filesystem::directory_iterator(dir_))
    EXPECT_NE(entry_path.path().extension(), ".tmp") << "a half-written file was left: " << entry_path.path();

  std::ifstream csv(dir_ / "diagnostics.csv");
  std::string line;
  std::getline(csv, line);
  const auto columns = std::count(line.begin(), line.end(), ',');
  int rows = 0;
  while (std::getline(csv, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), columns) << "row " << rows;
    EXPECT_EQ(line.find("nan"), std::string::npos) << "row " << rows;
    ++rows;
  }
  EXPECT_EQ(rows, summary.steps);  // rows 0 .. steps-1: the blown-up step is not recorded as data
}

TEST_F(BlowUp, FixedTimeStepAboveTheLimitIsRefusedWithoutTheFlag) {
  SceneDocument doc = flat_interface({"time.dt=1.5e-3"});
  const SceneConfig scene = read_scene_config(doc);
  RunOptions options;
  options.out_dir = dir_;
  try {
    run_scene(scene, doc, options);
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key(), "time.dt");
    EXPECT_NE(e.reason().find("exceeds the sound limit"), std::string::npos) << e.what();
    EXPECT_NE(e.reason().find("ratio"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir_));
}

}  // namespace
}  // namespace sphst
