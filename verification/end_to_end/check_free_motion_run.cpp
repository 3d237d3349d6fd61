// Checks the output folder of a free-motion run of the static flat interface scene as a whole:
// the file contract (names, columns, arrays, provenance) and the physics of free motion
// (velocities unchanged, x(t) = x(0) + v t with periodic wrap, mass and energy exact).
// Usage: check_free_motion_run DIR. Exit code 0 when every check holds.
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "scene/scene_document.hpp"

namespace {

int failures = 0;
void check(bool ok, const std::string& what) {
  if (!ok) {
    ++failures;
    if (failures <= 20) std::cerr << "FAILED: " << what << "\n";
  }
}

struct Snapshot {
  double time = 0;
  std::map<long long, std::array<double, 6>> by_id;  // id -> x, y, z, u, v, w
  vtkIdType points = 0;
};

Snapshot read_vtp(const std::string& path, double time) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  Snapshot s;
  s.time = time;
  s.points = poly->GetNumberOfPoints();
  check(s.points > 0, path + ": has points");
  for (const char* name : {"id", "phase", "mass", "density", "pressure", "velocity", "color"})
    check(poly->GetPointData()->GetArray(name) != nullptr, path + ": has point array '" + name + "'");
  vtkDataArray* id = poly->GetPointData()->GetArray("id");
  vtkDataArray* velocity = poly->GetPointData()->GetArray("velocity");
  if (!id || !velocity) return s;
  check(velocity->GetNumberOfComponents() == 3, path + ": velocity has 3 components");
  for (vtkIdType i = 0; i < s.points; ++i) {
    double x[3];
    poly->GetPoint(i, x);
    const auto key = static_cast<long long>(id->GetTuple1(i));
    check(s.by_id.count(key) == 0, path + ": ids are unique");
    s.by_id[key] = {x[0], x[1], x[2], velocity->GetComponent(i, 0), velocity->GetComponent(i, 1), velocity->GetComponent(i, 2)};
  }
  return s;
}

std::vector<std::vector<double>> read_csv(const std::string& path, std::string& header) {
  std::ifstream in(path);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::stringstream ss(line);
    for (std::string field; std::getline(ss, field, ',');) row.push_back(std::stod(field));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: check_free_motion_run DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  constexpr double eps = std::numeric_limits<double>::epsilon();

  // summary.json: the contract's keys, and the scene hash of the copied scene as run.
  std::ifstream summary_file(dir + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  for (const char* key : {"particles", "steps", "t_end", "wall_seconds", "particle_steps_per_second", "status"})
    check(summary.contains(key), std::string("summary.json has '") + key + "'");
  for (const char* key : {"git_commit", "compiler", "cxx_flags", "threads", "seeds", "scene_hash"})
    check(summary["provenance"].contains(key), std::string("summary.json provenance has '") + key + "'");
  check(summary["status"] == "ok", "status is ok");
  const long long particles = summary["particles"];
  const long long steps = summary["steps"];
  const double t_end = summary["t_end"];
  const sphst::SceneDocument as_run = sphst::SceneDocument::load(dir + "/scene.toml");
  check(as_run.content_hash() == summary["provenance"]["scene_hash"], "scene.toml hashes to the summary's scene_hash");

  // diagnostics.csv: header, one row per step, free motion keeps KE, mass and momentum.
  std::string header;
  const auto rows = read_csv(dir + "/diagnostics.csv", header);
  check(header.rfind("step,t,dt,kinetic_energy,momentum_x,momentum_y,momentum_z,angular_momentum_z,mass,max_speed", 0) == 0,
        "diagnostics.csv header");
  check(static_cast<long long>(rows.size()) == steps + 1, "one diagnostics row per step (diagnostics_every = 1)");
  check(std::abs(rows.back()[1] - t_end) <= 4 * eps * t_end, "last row is at t_end");
  // Sums of N terms in a changing (cell-sorted) order agree to N eps relative.
  const double sum_tolerance = static_cast<double>(particles) * eps;
  const double speed = 0.05;  // the scene's initial speed
  for (const auto& row : rows) {
    check(std::abs(row[3] - rows[0][3]) <= sum_tolerance * rows[0][3], "kinetic energy unchanged by free motion");
    check(std::abs(row[8] - rows[0][8]) <= sum_tolerance * rows[0][8], "mass unchanged");
    for (int k : {4, 5}) check(std::abs(row[k]) <= 2 * sum_tolerance * speed * rows[0][8], "zero total momentum (mean subtracted)");
  }
  check(std::abs(rows[0][8] - 1.0 * 0.01 * 0.01 * static_cast<double>(particles)) <= sum_tolerance, "mass = rho0 dx^2 N");

  // particles.pvd lists every particle file with its time; free motion moves x by v t.
  std::ifstream pvd_file(dir + "/particles.pvd");
  const std::string pvd((std::istreambuf_iterator<char>(pvd_file)), std::istreambuf_iterator<char>());
  const std::regex entry("timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
  std::vector<Snapshot> snapshots;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), entry); it != std::sregex_iterator(); ++it)
    snapshots.push_back(read_vtp(dir + "/" + (*it)[2].str(), std::stod((*it)[1].str())));
  check(snapshots.size() >= 2, "particles.pvd lists at least the first and last step");
  check(pvd.find("particles_000000.vtp") != std::string::npos, "step 0 is written");
  if (snapshots.size() < 2) return 1;
  check(std::abs(snapshots.back().time - t_end) <= 4 * eps * t_end, "the last step is written");
  const Snapshot& first = snapshots.front();
  for (const Snapshot& s : snapshots) {
    check(s.points == particles, "every file holds every particle");
    // x accumulates one rounding per step of size ~|x| eps; the box is [0,0.5]x[0,1].
    const double position_tolerance = 4 * static_cast<double>(steps + 1) * eps;
    double worst = 0;
    for (const auto& [id, p0] : first.by_id) {
      const auto it = s.by_id.find(id);
      if (it == s.by_id.end()) { check(false, "particle id present in every file"); break; }
      const auto& p = it->second;
      check(p[3] == p0[3] && p[4] == p0[4] && p[5] == p0[5], "velocities unchanged (bitwise)");
      const double L[2] = {0.5, 1.0};
      for (int k = 0; k < 2; ++k) {
        double d = p[k] - (p0[k] + p0[3 + k] * s.time);
        d -= L[k] * std::nearbyint(d / L[k]);
        worst = std::max(worst, std::abs(d));
      }
      check(p[0] >= 0 && p[0] < 0.5 && p[1] >= 0 && p[1] < 1.0, "positions wrapped into the periodic box");
    }
    check(worst <= position_tolerance, "x(t) = x(0) + v t, worst error " + std::to_string(worst));
  }
  if (failures == 0) std::cout << "check_free_motion_run: all checks passed for " << dir << "\n";
  return failures == 0 ? 0 : 1;
}
