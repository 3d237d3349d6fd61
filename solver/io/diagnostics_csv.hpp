#pragma once
// diagnostics.csv: one row per diagnostics step, columns
// step,t,dt,kinetic_energy,momentum_x,momentum_y,momentum_z,angular_momentum_z,mass,max_speed,
// compressional_energy,thermal_energy,surface_energy,potential_energy,total_energy (= kinetic +
// compressional + surface + potential),viscous_dissipation (the kinetic energy viscosity has taken since
// t = 0: total_energy + viscous_dissipation is the energy budget), every value
// printed to round-trip precision. A write that fails is cut back to the last whole row
// before the error is thrown, so the file never ends in a partial row.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string_view>

#include "run/diagnostics.hpp"

namespace sphst {

class DiagnosticsCsv {
 public:
  explicit DiagnosticsCsv(const std::filesystem::path& path);  // a new file with its header line
  // Continues the file of a restarted run, cut back to `bytes` (its length at the checkpoint).
  DiagnosticsCsv(const std::filesystem::path& path, std::uintmax_t bytes);
  ~DiagnosticsCsv();
  DiagnosticsCsv(const DiagnosticsCsv&) = delete;
  DiagnosticsCsv& operator=(const DiagnosticsCsv&) = delete;

  void append(Index step, Real t, Real dt, const Diagnostics& d);
  void flush();  // throws std::runtime_error naming the file if a write failed
  std::uintmax_t bytes() const { return bytes_; }  // the length of the rows written so far

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  void write(std::string_view text);
  [[noreturn]] void fail();
  std::uintmax_t bytes_ = 0;
};

}  // namespace sphst
