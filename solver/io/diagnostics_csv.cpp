#include "io/diagnostics_csv.hpp"

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace sphst {

DiagnosticsCsv::DiagnosticsCsv(const std::filesystem::path& path) : path_(path), file_(std::fopen(path.c_str(), "w")) {
  if (!file_) throw std::runtime_error("cannot create " + path.string());
  write(
      "step,t,dt,kinetic_energy,momentum_x,momentum_y,momentum_z,angular_momentum_z,mass,max_speed,"
      "compressional_energy,thermal_energy,surface_energy,potential_energy,total_energy,viscous_dissipation\n");
  flush();
}

DiagnosticsCsv::DiagnosticsCsv(const std::filesystem::path& path, std::uintmax_t bytes) : path_(path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size < bytes)
    throw std::runtime_error(path.string() + " is shorter than at the checkpoint (" + std::to_string(bytes) + " bytes)");
  std::filesystem::resize_file(path, bytes, ec);
  if (ec) throw std::runtime_error("cannot cut " + path.string() + " back to the checkpoint: " + ec.message());
  file_ = std::fopen(path.c_str(), "a");
  if (!file_) throw std::runtime_error("cannot open " + path.string());
  bytes_ = bytes;
}

DiagnosticsCsv::~DiagnosticsCsv() {
  if (file_) std::fclose(file_);
}

void DiagnosticsCsv::append(Index step, Real t, Real dt, const Diagnostics& d) {
  char row[512];
  std::snprintf(row, sizeof row, "%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                static_cast<long long>(step), t, dt, d.kinetic_energy, d.momentum[0], d.momentum[1], d.momentum[2],
                d.angular_momentum_z, d.mass, d.max_speed, d.compressional_energy, d.thermal_energy, d.surface_energy,
                d.potential_energy, d.total_energy(), d.viscous_dissipation);
  write(row);
}

void DiagnosticsCsv::write(std::string_view text) {
  if (!file_) throw std::runtime_error("cannot write " + path_.string() + " after a failed write");
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) fail();  // a buffer flush inside failed
  bytes_ += text.size();
}

void DiagnosticsCsv::flush() {
  if (!file_) throw std::runtime_error("cannot write " + path_.string() + " after a failed write");
  if (std::fflush(file_) != 0 || std::ferror(file_)) fail();
}

void DiagnosticsCsv::fail() {
  // Drop what is still buffered, then cut a partly written row off the end of the file.
  std::fclose(file_);
  file_ = nullptr;
  std::error_code ec;  // a device such as /dev/full has no size and holds nothing to cut
  const std::uintmax_t size = std::filesystem::file_size(path_, ec);
  if (!ec && size > 0) {
    std::ifstream in(path_, std::ios::binary);
    const std::uintmax_t tail = std::min<std::uintmax_t>(size, 4096);  // longer than any row
    std::string bytes(tail, '\0');
    in.seekg(static_cast<std::streamoff>(size - tail));
    in.read(bytes.data(), static_cast<std::streamsize>(tail));
    const std::size_t newline = bytes.rfind('\n');
    const std::uintmax_t whole = newline == std::string::npos ? 0 : size - tail + newline + 1;
    if (in && whole < size) std::filesystem::resize_file(path_, whole, ec);
  }
  throw std::runtime_error("cannot write " + path_.string());
}

}  // namespace sphst
