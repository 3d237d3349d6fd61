#pragma once
// diagnostics.csv: one row per diagnostics step, columns
// step,t,dt,kinetic_energy,momentum_x,momentum_y,momentum_z,angular_momentum_z,mass,max_speed,
// compressional_energy,thermal_energy,surface_energy,total_energy (= kinetic + compressional +
// surface), every value
// printed to round-trip precision. Rows are flushed whole.
#include <cstdio>
#include <filesystem>

#include "run/diagnostics.hpp"

namespace sphst {

class DiagnosticsCsv {
 public:
  explicit DiagnosticsCsv(const std::filesystem::path& path);
  ~DiagnosticsCsv();
  DiagnosticsCsv(const DiagnosticsCsv&) = delete;
  DiagnosticsCsv& operator=(const DiagnosticsCsv&) = delete;

  void append(Index step, Real t, Real dt, const Diagnostics& d);
  void flush();  // throws std::runtime_error naming the file if a write failed

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
};

}  // namespace sphst
