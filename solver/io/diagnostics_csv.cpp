#include "io/diagnostics_csv.hpp"

#include <stdexcept>

namespace sphst {

DiagnosticsCsv::DiagnosticsCsv(const std::filesystem::path& path) : path_(path), file_(std::fopen(path.c_str(), "w")) {
  if (!file_) throw std::runtime_error("cannot create " + path.string());
  std::fputs(
      "step,t,dt,kinetic_energy,momentum_x,momentum_y,momentum_z,angular_momentum_z,mass,max_speed,"
      "compressional_energy,thermal_energy,surface_energy,total_energy\n",
      file_);
}

DiagnosticsCsv::~DiagnosticsCsv() {
  if (file_) std::fclose(file_);
}

void DiagnosticsCsv::append(Index step, Real t, Real dt, const Diagnostics& d) {
  std::fprintf(file_, "%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
               static_cast<long long>(step), t, dt, d.kinetic_energy, d.momentum[0], d.momentum[1], d.momentum[2],
               d.angular_momentum_z, d.mass, d.max_speed, d.compressional_energy, d.thermal_energy, d.surface_energy,
               d.total_energy());
}

void DiagnosticsCsv::flush() {
  if (std::fflush(file_) != 0 || std::ferror(file_)) throw std::runtime_error("cannot write " + path_.string());
}

}  // namespace sphst
