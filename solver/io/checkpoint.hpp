#pragma once
// Checkpoints (checkpoint_NNNNNN.ckpt): the whole state a run continues from, so that a run
// restarted from step k reaches bitwise the state of the uninterrupted run at every later step.
// That is every particle array in storage order, the rates of the last evaluation (the next
// step starts from them), the time, and what the output folder held at step k.
//
// Format: the line "sphst-checkpoint/1", a one-line JSON header (dimension, real, byte order,
// particle count, step, the hash of the scene as run, the output files, each array's name and
// size, and a hash of the binary part), then the arrays as raw bytes in header order.
#include <cstdint>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/vtk_output.hpp"
#include "particles/particles.hpp"
#include "physics/fluid_model.hpp"

namespace sphst {

// A checkpoint that cannot be used: what() is "<file>: <reason>".
class CheckpointError : public std::runtime_error {
 public:
  CheckpointError(const std::filesystem::path& file, const std::string& reason)
      : std::runtime_error(file.string() + ": " + reason) {}
};

// Where a run stands after a step, and what its output folder held then.
struct RunCursor {
  Index step = 0;
  Real t = 0;
  Real initial_kinetic_energy = 0;  // the blow-up check compares against it
  double wall_seconds = 0;          // of the run so far, over all its restarts
  std::map<std::string, double> stage_seconds;
  Index neighbour_list_builds = 0;           // of the run so far, over all its restarts
  std::string scene_hash;                    // of the scene as run: a restart must match it
  std::uintmax_t diagnostics_bytes = 0;      // length of diagnostics.csv up to this step
  std::vector<PvdSeries::Entry> particle_files;  // particles.pvd up to this step
};

// The file name of the checkpoint written after `step`.
std::filesystem::path checkpoint_file_name(Index step);
// The step of a checkpoint or particle file name (particles_000120.vtp -> 120), or -1.
Index step_of_output_file(const std::filesystem::path& name, const std::string& prefix, const std::string& extension);

// Writes the checkpoint atomically (temporary file, then rename); throws std::runtime_error
// naming the file on failure.
template <int Dim>
void write_checkpoint(const std::filesystem::path& file, const RunCursor& cursor, const Particles<Dim>& particles,
                      const Rates<Dim>& rates);

// A checkpoint opened for a restart: the header is read and checked on construction (a file
// that is not a checkpoint, or is of another dimension, precision or byte order, throws
// CheckpointError).
class CheckpointFile {
 public:
  CheckpointFile(std::filesystem::path file, int dim);

  const std::filesystem::path& file() const { return file_; }
  const RunCursor& cursor() const { return cursor_; }
  Index particles() const { return particles_; }  // owned (fluid) particles
  Index walls() const { return walls_; }          // wall particles after them

  // Fills `particles` and `rates`, whose arrays the caller has sized as the scene's models use
  // them: every array must be in the file with exactly that size, and the binary part must
  // match its hash. Throws CheckpointError naming the array otherwise.
  template <int Dim>
  void read_arrays(Particles<Dim>& particles, Rates<Dim>& rates) const;

 private:
  struct ArrayRecord {
    std::string name;
    std::uintmax_t bytes;
  };
  std::filesystem::path file_;
  RunCursor cursor_;
  Index particles_ = 0, walls_ = 0;
  Real max_acceleration_ = 0;
  std::vector<ArrayRecord> arrays_;
  std::string blob_hash_;
  std::uintmax_t blob_offset_ = 0;
};

}  // namespace sphst
