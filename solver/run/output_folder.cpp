#include "run/output_folder.hpp"

#include <stdexcept>
#include <system_error>

namespace sphst {

void prepare_output_folder(const std::filesystem::path& dir, bool overwrite) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
    throw std::runtime_error("cannot use " + dir.string() + " as the output folder: a file of that name is in the way");
  if (std::filesystem::is_directory(dir, ec) && !std::filesystem::is_empty(dir, ec)) {
    if (!overwrite)
      throw std::runtime_error("output folder " + dir.string() + " exists and is not empty (pass --overwrite to replace it)");
    for (const auto& entry : std::filesystem::directory_iterator(dir)) std::filesystem::remove_all(entry.path());
  }
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw std::runtime_error("cannot create output folder " + dir.string() + (ec ? ": " + ec.message() : ""));
}

int rewind_output_folder(const std::filesystem::path& dir, const RunCursor& cursor) {
  int removed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::filesystem::path name = entry.path().filename();
    const Index particle_step = std::max(step_of_output_file(name, "particles_", ".vtp"), step_of_output_file(name, "walls_", ".vtp"));
    const Index checkpoint_step = step_of_output_file(name, "checkpoint_", ".ckpt");
    const bool temporary = name.string().starts_with(".") && name.string().ends_with(".tmp");
    if (temporary || particle_step > cursor.step || checkpoint_step > cursor.step) {
      std::filesystem::remove(entry.path());
      ++removed;
    }
  }
  return removed;
}

}  // namespace sphst
