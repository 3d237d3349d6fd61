#include "setup/particle_csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "scene/scene_document.hpp"

namespace sphst {
namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string field = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto first = field.find_first_not_of(" \t\r");
    const auto last = field.find_last_not_of(" \t\r");
    fields.push_back(first == std::string::npos ? "" : field.substr(first, last - first + 1));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

class CsvErrors {
 public:
  explicit CsvErrors(std::filesystem::path file) : file_(std::move(file)) {}
  [[noreturn]] void fail(std::size_t line, const std::string& reason) const {
    throw SceneError(file_, "particles.file", "line " + std::to_string(line) + ": " + reason);
  }

 private:
  std::filesystem::path file_;
};

Real parse_number(const std::string& text, const std::string& column, std::size_t line, const CsvErrors& errors) {
  Real value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    errors.fail(line, "column '" + column + "': '" + text + "' is not a finite number");
  return value;
}

}  // namespace

ParticleSeed read_particle_csv(const std::filesystem::path& file, int dim, int num_phases) {
  std::ifstream in(file);
  if (!in) throw SceneError(file, "particles.file", "cannot open the particle file");
  return read_particle_csv(in, file, dim, num_phases);
}

ParticleSeed read_particle_csv(std::istream& in, const std::filesystem::path& file, int dim, int num_phases) {
  const CsvErrors errors(file);

  // Column roles: 0..2 position, 3..5 velocity, 6 phase, 7 volume.
  constexpr int phase_role = 6, volume_role = 7;
  const std::array<std::string, 3> coordinates = {"x", "y", "z"}, velocities = {"u", "v", "w"};
  std::map<std::string, int> role_of_name;
  for (int k = 0; k < dim; ++k) {
    role_of_name[coordinates[k]] = k;
    role_of_name[velocities[k]] = 3 + k;
  }
  role_of_name["phase"] = phase_role;
  role_of_name["volume"] = volume_role;

  std::vector<std::string> header;
  std::array<bool, 8> present{};
  ParticleSeed seed;
  std::string line;
  for (std::size_t line_number = 1; std::getline(in, line); ++line_number) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::vector<std::string> fields = split_fields(line);
    if (header.empty()) {
      for (const std::string& name : fields) {
        const auto it = role_of_name.find(name);
        if (it == role_of_name.end())
          errors.fail(line_number, "unknown column '" + name + "' for a " + std::to_string(dim) + "D scene (columns: x,y" +
                                       (dim == 3 ? ",z" : "") + ",phase[,u,v" + (dim == 3 ? ",w" : "") + "][,volume])");
        if (present[it->second]) errors.fail(line_number, "column '" + name + "' appears twice");
        present[it->second] = true;
      }
      header = fields;
      for (int k = 0; k < dim; ++k)
        if (!present[k]) errors.fail(line_number, "missing column '" + coordinates[k] + "'");
      if (!present[phase_role]) errors.fail(line_number, "missing column 'phase'");
      int velocity_columns = 0;
      for (int k = 0; k < dim; ++k) velocity_columns += present[3 + k];
      if (velocity_columns != 0 && velocity_columns != dim)
        errors.fail(line_number, "give all velocity columns (u,v" + std::string(dim == 3 ? ",w" : "") + ") or none");
      continue;
    }
    if (fields.size() != header.size())
      errors.fail(line_number, "expected " + std::to_string(header.size()) + " fields, found " + std::to_string(fields.size()));
    std::array<Real, 8> value{};
    for (std::size_t f = 0; f < fields.size(); ++f)
      value[role_of_name.at(header[f])] = parse_number(fields[f], header[f], line_number, errors);

    const Real phase = value[phase_role];
    if (phase != std::floor(phase) || phase < 0 || phase >= num_phases)
      errors.fail(line_number, "column 'phase': " + std::to_string(phase) + " is not an integer in [0, " +
                                   std::to_string(num_phases) + ")");
    if (present[volume_role] && !(value[volume_role] > 0)) errors.fail(line_number, "column 'volume' must be > 0");
    seed.position.push_back({value[0], value[1], value[2]});
    seed.phase.push_back(static_cast<std::int32_t>(phase));
    if (present[3]) seed.velocity.push_back({value[3], value[4], value[5]});
    if (present[volume_role]) seed.volume.push_back(value[volume_role]);
  }
  if (header.empty()) throw SceneError(file, "particles.file", "the particle file has no header line");
  if (seed.size() == 0) throw SceneError(file, "particles.file", "the particle file has no particles");
  return seed;
}

}  // namespace sphst
