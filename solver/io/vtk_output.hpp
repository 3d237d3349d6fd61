#pragma once
// ParaView output: one VTK XML PolyData file (.vtp) per output step, written by VTK's XML
// writer with every particle field as point data, and a particles.pvd collection listing
// them with their times (rewritten whole after every file, so it is always valid XML).
#include <filesystem>
#include <vector>

#include "neighbours/domain.hpp"
#include "particles/particles.hpp"

namespace sphst {

// Writes particles_NNNNNN.vtp (NNNNNN = step) into dir and returns its file name. Positions are
// written wrapped into the domain's periodic box (between neighbour-list rebuilds a particle
// may stand up to half the skin beyond it, run/simulation.hpp).
template <int Dim>
std::filesystem::path write_particles_vtp(const std::filesystem::path& dir, Index step, Real time,
                                          const Particles<Dim>& particles, const Domain<Dim>& domain);

class PvdSeries {
 public:
  struct Entry {
    Real time;
    std::filesystem::path file;
  };
  explicit PvdSeries(std::filesystem::path dir) : dir_(std::move(dir)) {}
  // A series that continues `entries` (a restart): particles.pvd is rewritten at once.
  PvdSeries(std::filesystem::path dir, std::vector<Entry> entries);
  // Adds a dataset and rewrites particles.pvd atomically.
  void add(Real time, const std::filesystem::path& file_name);
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  void write() const;
  std::filesystem::path dir_;
  std::vector<Entry> entries_;
};

}  // namespace sphst
