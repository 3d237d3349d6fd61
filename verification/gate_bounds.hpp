// A gate's bounds as its case folder stores them (CASE/gates.csv, written by reports/gate_baselines.py
// from a run of the gate's configuration): the reference value the gate measures against and the
// bounds on its relative error, measured / reference - 1 (or, for a gate over several values such
// as a lens's angles, the largest of their relative errors: error_holds). Lines starting with '#' are the file's provenance and margin
// rule; the first other line names the columns.
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sphst::cases {

struct GateBound {
  double reference = NAN;
  double lower = NAN, upper = NAN;  // on measured / reference - 1
  std::string commit;               // the commit the baseline run was made at

  double relative_error(double measured) const { return measured / reference - 1; }
  bool error_holds(double e) const { return std::isfinite(e) && e >= lower && e <= upper; }
  bool holds(double measured) const { return error_holds(relative_error(measured)); }
};

// The rows of a gate file (the gates' bounds here, the static-interface KE gate's too): '#' lines
// are its provenance, the first other line names the columns, each row maps them to its cells.
// Throws naming the file when it cannot be read or a row's cells are not the header's columns.
inline std::vector<std::map<std::string, std::string>> read_gate_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    if (line.back() == ',') cells.emplace_back();  // getline drops a last empty cell
    if (header.empty()) {
      header = cells;
      continue;
    }
    if (cells.size() != header.size()) throw std::runtime_error(file.string() + ": a row whose cells are not the header's columns: " + line);
    std::map<std::string, std::string>& row = rows.emplace_back();
    for (std::size_t i = 0; i < header.size(); ++i) row[header[i]] = cells[i];
  }
  return rows;
}

// The bound of `gate` for `model` in `file`; throws naming the file when it is missing.
inline GateBound gate_bound(const std::filesystem::path& file, const std::string& gate, const std::string& model) {
  for (const auto& row : read_gate_file(file))
    if (row.at("gate") == gate && row.at("model") == model) {
      const auto number = [&](const std::string& column) {
        try {
          return std::stod(row.at(column));
        } catch (const std::exception&) {
          throw std::runtime_error(file.string() + ": gate '" + gate + "', model '" + model + "': column '" + column +
                                   "' is not a number ('" + row.at(column) + "'): write the baseline with reports/gate_baselines.py");
        }
      };
      return GateBound{number("reference"), number("lower"), number("upper"), row.at("commit")};
    }
  throw std::runtime_error(file.string() + ": no bound for gate '" + gate + "', model '" + model + "'");
}

}  // namespace sphst::cases
