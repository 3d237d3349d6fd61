#pragma once
// ParaView output: one VTK XML PolyData file (.vtp) per output step, written by VTK's XML
// writer with every particle field as point data, and a particles.pvd collection listing
// them with their times (rewritten whole after every file, so it is always valid XML).
#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "neighbours/domain.hpp"
#include "particles/particles.hpp"

namespace sphst {

// Point arrays a particle file carries beside the particle fields (`[output] fields`), each over the
// owned particles in storage order.
template <int Dim>
struct ExtraPointArrays {
  std::vector<std::pair<std::string, std::span<const Real>>> scalars;
  std::vector<std::pair<std::string, std::span<const Vec<Dim>>>> vectors;
};

// Writes particles_NNNNNN.vtp (NNNNNN = step) into dir and returns its file name; with wall
// particles also walls_NNNNNN.vtp, the walls with the values the fluid gave them (their own
// series, walls.pvd). Positions are written wrapped into the domain's periodic box (between
// neighbour-list rebuilds a particle may stand up to half the skin beyond it, run/simulation.hpp).
template <int Dim>
std::filesystem::path write_particles_vtp(const std::filesystem::path& dir, Index step, Real time,
                                          const Particles<Dim>& particles, const Domain<Dim>& domain,
                                          const ExtraPointArrays<Dim>& extra = {});

// The wall file written beside a particle file: walls_NNNNNN.vtp for particles_NNNNNN.vtp.
std::filesystem::path wall_file_name(const std::filesystem::path& particle_file);

// particles.pvd, listing the particle files with their times, rewritten whole after every file;
// with walls also walls.pvd, listing the wall files of the same steps.
class PvdSeries {
 public:
  struct Entry {
    Real time;
    std::filesystem::path file;
  };
  PvdSeries(std::filesystem::path dir, bool walls) : dir_(std::move(dir)), walls_(walls) {}
  // A series that continues `entries` (a restart): particles.pvd (and walls.pvd) rewritten at once.
  PvdSeries(std::filesystem::path dir, bool walls, std::vector<Entry> entries);
  // Adds a dataset and rewrites particles.pvd atomically.
  void add(Real time, const std::filesystem::path& file_name);
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  void write() const;
  std::filesystem::path dir_;
  bool walls_ = false;
  std::vector<Entry> entries_;
};

}  // namespace sphst
