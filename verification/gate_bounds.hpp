// A gate's bounds as its case folder stores them (CASE/gates.csv, written by reports/gate_baselines.py
// from a run of the gate's configuration): the reference value the gate measures against and the
// bounds on its relative error, measured / reference - 1 (or, for a gate over several values such
// as a lens's angles, the largest of their relative errors: error_holds). Lines starting with '#' are the file's provenance and margin
// rule; the first other line names the columns.
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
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

inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

// The bound of `gate` for `model` in `file`; throws naming the file when it is missing.
inline GateBound gate_bound(const std::filesystem::path& file, const std::string& gate, const std::string& model) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  std::vector<std::string> header;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> cells = split_csv_line(line);
    if (header.empty()) {
      header = cells;
      continue;
    }
    auto cell = [&](const std::string& name) -> const std::string& {
      for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name && i < cells.size()) return cells[i];
      throw std::runtime_error(file.string() + ": no column '" + name + "'");
    };
    if (cell("gate") != gate || cell("model") != model) continue;
    return GateBound{std::stod(cell("reference")), std::stod(cell("lower")), std::stod(cell("upper")), cell("commit")};
  }
  throw std::runtime_error(file.string() + ": no bound for gate '" + gate + "', model '" + model + "'");
}

}  // namespace sphst::cases
