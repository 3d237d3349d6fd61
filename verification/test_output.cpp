// The output writers and the checkpoint: round trip to the bit, refusal of a checkpoint that does
// not fit, a full disk (/dev/full) and missing folders reported with the path, and the rewind of
// an output folder to a checkpoint.
#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cstring>
#include <fstream>
#include <string>

#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/diagnostics_csv.hpp"
#include "io/vtk_input.hpp"
#include "io/vtk_output.hpp"
#include "run/output_folder.hpp"

namespace sphst {
namespace {

std::filesystem::path fresh_folder(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("sphst_test_output_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A small state with values that no decimal round trip keeps exact (thirds, tiny and huge).
struct State {
  Particles<2> particles;
  Rates<2> rates;
};

State example_state(Index n) {
  State s;
  s.particles.resize(n);
  s.particles.density0.resize(static_cast<std::size_t>(n));
  s.rates.acceleration.resize(static_cast<std::size_t>(n));
  s.rates.interface.resize(n);
  for (Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Real third = Real(1) / Real(3 + i);
    s.particles.position[k] = Vec<2>(third, 1e-300 * third);
    s.particles.velocity[k] = Vec<2>(-third, 1e300 * third);
    s.particles.mass[k] = third * third;
    s.particles.density[k] = 1 + third;
    s.particles.density0[k] = 1 - third;
    s.particles.phase[k] = static_cast<std::int32_t>(i % 2);
    s.particles.id[k] = n - i;
    s.rates.acceleration[k] = Vec<2>(third, -third);
    s.rates.interface.kappa[k] = 4 * third;
    s.rates.interface.reliable[k] = static_cast<std::uint8_t>(i % 2);
  }
  s.rates.max_acceleration = Real(2) / 3;
  return s;
}

RunCursor example_cursor() {
  RunCursor c;
  c.step = 120;
  c.t = Real(1) / 7;
  c.initial_kinetic_energy = Real(1) / 3;
  c.wall_seconds = 1.5;
  c.stage_seconds = {{"density", 0.25}};
  c.neighbour_list_builds = 17;
  c.scene_hash = "0123456789abcdef";
  c.diagnostics_bytes = 4242;
  c.particle_files = {{0, "particles_000000.vtp"}, {Real(1) / 9, "particles_000100.vtp"}};
  return c;
}

// A state shaped like `s` (the arrays a reader sizes from the scene's models), all zero.
State same_shape(const State& s) {
  State empty;
  empty.particles.resize(s.particles.size());
  empty.particles.density0.resize(s.particles.density0.size());
  empty.rates.acceleration.resize(s.rates.acceleration.size());
  empty.rates.interface.resize(static_cast<Index>(s.rates.interface.kappa.size()));
  return empty;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

TEST(Checkpoint, RoundTripIsBitwise) {
  const auto dir = fresh_folder("round_trip");
  const State s = example_state(7);
  write_checkpoint(dir / "checkpoint_000120.ckpt", example_cursor(), s.particles, s.rates);
  EXPECT_FALSE(std::filesystem::exists(temporary_sibling(dir / "checkpoint_000120.ckpt")));

  const CheckpointFile file(dir / "checkpoint_000120.ckpt", 2);
  EXPECT_EQ(file.particles(), 7);
  const RunCursor c = file.cursor(), expected = example_cursor();
  EXPECT_EQ(c.step, expected.step);
  EXPECT_EQ(c.t, expected.t);  // exact: the header's numbers round-trip
  EXPECT_EQ(c.initial_kinetic_energy, expected.initial_kinetic_energy);
  EXPECT_EQ(c.stage_seconds, expected.stage_seconds);
  EXPECT_EQ(c.neighbour_list_builds, expected.neighbour_list_builds);
  EXPECT_EQ(c.scene_hash, expected.scene_hash);
  EXPECT_EQ(c.diagnostics_bytes, expected.diagnostics_bytes);
  ASSERT_EQ(c.particle_files.size(), 2u);
  EXPECT_EQ(c.particle_files[1].time, expected.particle_files[1].time);
  EXPECT_EQ(c.particle_files[1].file, expected.particle_files[1].file);

  State back = same_shape(s);
  file.read_arrays(back.particles, back.rates);
  bool all_same = true;
  int arrays = 0;
  const auto compare = [&](const auto& mine, const auto& theirs) {
    mine.for_each_array([&](const char* name, const auto& array) {
      theirs.for_each_array([&](const char* other, const auto& other_array) {
        if constexpr (std::is_same_v<decltype(array), decltype(other_array)>)
          if (std::strcmp(name, other) == 0) {
            ++arrays;
            if (!same_bits(array, other_array)) {
              all_same = false;
              ADD_FAILURE() << name << " differs after the round trip";
            }
          }
      });
    });
  };
  compare(s.particles, back.particles);
  compare(s.rates, back.rates);
  EXPECT_TRUE(all_same);
  EXPECT_EQ(arrays, 15 + 7 + 7);  // every particle, rate and interface array was compared
  EXPECT_EQ(back.rates.max_acceleration, s.rates.max_acceleration);
}

TEST(Checkpoint, RefusesWhatDoesNotFit) {
  const auto dir = fresh_folder("refuse");
  const State s = example_state(5);
  const auto file = dir / "checkpoint_000120.ckpt";
  write_checkpoint(file, example_cursor(), s.particles, s.rates);

  EXPECT_THROW(CheckpointFile(file, 3), CheckpointError);  // another dimension
  State other = same_shape(s);
  other.rates.density_rate.resize(5);  // a model the checkpoint's scene did not have
  EXPECT_THROW(CheckpointFile(file, 2).read_arrays(other.particles, other.rates), CheckpointError);

  std::string bytes = read(file);
  bytes[bytes.size() - 2] ^= 0x10;  // one bit flipped in the last array
  write_file_atomically(dir / "corrupt.ckpt", bytes);
  State back = same_shape(s);
  try {
    CheckpointFile(dir / "corrupt.ckpt", 2).read_arrays(back.particles, back.rates);
    ADD_FAILURE() << "a corrupt checkpoint was read";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("hash"), std::string::npos) << e.what();
  }
  write_file_atomically(dir / "short.ckpt", bytes.substr(0, bytes.size() - 8));
  EXPECT_THROW(CheckpointFile(dir / "short.ckpt", 2), CheckpointError);
  write_file_atomically(dir / "not.ckpt", "step,t\n1,2\n");
  EXPECT_THROW(CheckpointFile(dir / "not.ckpt", 2), CheckpointError);
}

TEST(OutputFiles, StepOfOutputFileName) {
  EXPECT_EQ(checkpoint_file_name(42), "checkpoint_000042.ckpt");
  EXPECT_EQ(step_of_output_file("checkpoint_000042.ckpt", "checkpoint_", ".ckpt"), 42);
  EXPECT_EQ(step_of_output_file("particles_1234567.vtp", "particles_", ".vtp"), 1234567);
  EXPECT_EQ(step_of_output_file("particles.pvd", "particles_", ".vtp"), -1);
  EXPECT_EQ(step_of_output_file("particles_12a.vtp", "particles_", ".vtp"), -1);
  EXPECT_EQ(step_of_output_file(".particles_000010.vtp.tmp", "particles_", ".vtp"), -1);
}

TEST(OutputFiles, RewindRemovesOnlyWhatCameAfterTheCheckpoint) {
  const auto dir = fresh_folder("rewind");
  for (const char* name : {"particles_000000.vtp", "particles_000100.vtp", "particles_000101.vtp", "checkpoint_000100.ckpt",
                           "checkpoint_000200.ckpt", ".particles_000300.vtp.tmp", "scene.toml", "diagnostics.csv",
                           "walls_000100.vtp", "walls_000101.vtp"})
    write_file_atomically(dir / name, "x");
  RunCursor cursor;
  cursor.step = 100;
  EXPECT_EQ(rewind_output_folder(dir, cursor), 4);
  for (const char* kept : {"particles_000000.vtp", "particles_000100.vtp", "checkpoint_000100.ckpt", "scene.toml",
                           "diagnostics.csv", "walls_000100.vtp"})
    EXPECT_TRUE(std::filesystem::exists(dir / kept)) << kept;

  // The series continues from the checkpoint's entries and is rewritten at once.
  const PvdSeries pvd(dir, true, {{0, "particles_000000.vtp"}, {0.5, "particles_000100.vtp"}});
  const std::string xml = read(dir / "particles.pvd");
  EXPECT_NE(xml.find("particles_000100.vtp"), std::string::npos);
  EXPECT_EQ(xml.find("particles_000101.vtp"), std::string::npos);
  EXPECT_NE(read(dir / "walls.pvd").find("\"walls_000100.vtp\""), std::string::npos);  // the walls' series, same steps
}

// A particle file holds the owned particles with their fields and the [output] fields; the walls
// go to their own file. Read back exactly (raw binary doubles).
TEST(OutputFiles, ParticleFileWithExtraArraysAndTheWallsApart) {
  const auto dir = fresh_folder("vtp");
  State s = example_state(6);
  s.particles.owned = 4;
  s.particles.walls = 2;
  for (std::size_t a = 0; a < 6; ++a) s.particles.position[a] = Vec<2>(0.1 * static_cast<Real>(a) + 0.05, 0.5);
  Domain<2> domain;
  domain.min = Vec<2>(0, 0);
  domain.max = Vec<2>(1, 1);
  ExtraPointArrays<2> extra;
  extra.scalars.emplace_back("curvature", std::span<const Real>(s.rates.interface.kappa.data(), 4));
  extra.vectors.emplace_back("acceleration", std::span<const Vec<2>>(s.rates.acceleration.data(), 4));
  const std::filesystem::path name = write_particles_vtp(dir, 7, Real(0.25), s.particles, domain, extra);
  EXPECT_EQ(name, "particles_000007.vtp");
  const Particles<2> back = read_particles_vtp<2>(dir / name);
  ASSERT_EQ(back.owned, 4);
  for (std::size_t a = 0; a < 4; ++a) {
    EXPECT_EQ(back.mass[a], s.particles.mass[a]);
    EXPECT_EQ(back.velocity[a], s.particles.velocity[a]);
    EXPECT_EQ(back.id[a], s.particles.id[a]);
  }
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((dir / name).c_str());
  reader->Update();
  vtkDataArray* kappa = reader->GetOutput()->GetPointData()->GetArray("curvature");
  vtkDataArray* acceleration = reader->GetOutput()->GetPointData()->GetArray("acceleration");
  ASSERT_TRUE(kappa && acceleration);
  ASSERT_EQ(kappa->GetNumberOfTuples(), 4);
  for (vtkIdType a = 0; a < 4; ++a) {
    EXPECT_EQ(kappa->GetTuple1(a), s.rates.interface.kappa[static_cast<std::size_t>(a)]);
    EXPECT_EQ(acceleration->GetComponent(a, 1), s.rates.acceleration[static_cast<std::size_t>(a)][1]);
  }
  const Particles<2> walls = read_particles_vtp<2>(dir / "walls_000007.vtp");
  ASSERT_EQ(walls.owned, 2);
  EXPECT_EQ(walls.id[0], s.particles.id[4]);
  EXPECT_EQ(walls.mass[1], s.particles.mass[5]);
}

TEST(OutputFiles, AFullDiskIsReportedWithThePath) {
  ASSERT_TRUE(std::filesystem::exists("/dev/full"));
  try {
    DiagnosticsCsv csv("/dev/full");  // the header is flushed at once
    csv.append(1, 0.1, 0.1, Diagnostics{});
    csv.flush();
    ADD_FAILURE() << "writing to /dev/full did not fail";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/full"), std::string::npos) << e.what();
  }
}

TEST(OutputFiles, DiagnosticsContinueFromTheCheckpointLength) {
  const auto dir = fresh_folder("diagnostics");
  std::uintmax_t at_checkpoint = 0;
  {
    DiagnosticsCsv csv(dir / "diagnostics.csv");
    csv.append(0, 0, 0.1, Diagnostics{});
    csv.flush();
    at_checkpoint = csv.bytes();
    csv.append(1, 0.1, 0.1, Diagnostics{});  // a row after the checkpoint: the restart drops it
  }
  const std::string before = read(dir / "diagnostics.csv");
  ASSERT_EQ(at_checkpoint, before.find("\n1,") + 1);
  {
    DiagnosticsCsv csv(dir / "diagnostics.csv", at_checkpoint);
    csv.append(1, 0.1, 0.2, Diagnostics{});
  }
  const std::string after = read(dir / "diagnostics.csv");
  EXPECT_EQ(after.substr(0, at_checkpoint), before.substr(0, at_checkpoint));
  EXPECT_NE(after.find("\n1,0.10000000000000001,0.20000000000000001,"), std::string::npos) << after;
  EXPECT_THROW(DiagnosticsCsv(dir / "diagnostics.csv", after.size() + 1), std::runtime_error);
}

TEST(OutputFiles, MissingFoldersAndFilesInTheWayNameThePath) {
  const auto dir = fresh_folder("in_the_way");
  try {
    write_file_atomically(dir / "missing" / "summary.json", "{}");
    ADD_FAILURE() << "a write into a missing folder succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "missing" / "summary.json").string()), std::string::npos) << e.what();
  }
  write_file_atomically(dir / "a_file", "x");
  for (const auto& target : {dir / "a_file", dir / "a_file" / "below"}) {
    try {
      prepare_output_folder(target, true);
      ADD_FAILURE() << "an output folder was made at " << target;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find((dir / "a_file").string()), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(read(dir / "a_file"), "x");
}

}  // namespace
}  // namespace sphst
