#include "io/atomic_file.hpp"

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace sphst {

std::filesystem::path temporary_sibling(const std::filesystem::path& path) {
  return path.parent_path() / ("." + path.filename().string() + ".tmp");
}

void commit_temporary(const std::filesystem::path& temporary, const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) throw std::runtime_error("cannot move " + temporary.string() + " to " + path.string() + ": " + ec.message());
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path temporary = temporary_sibling(path);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + path.string());
  }
  commit_temporary(temporary, path);
}

}  // namespace sphst
