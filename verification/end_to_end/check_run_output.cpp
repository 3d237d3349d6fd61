// Checks the output folder of a run as a whole, for any 2D or 3D scene: the file contract
// (names, columns, arrays, ids, provenance, a self-contained scene.toml), the invariants of
// every scene without walls or body forces (mass exact, total momentum conserved to round-off
// by the pairwise-antisymmetric forces, unless its surface-tension model is not antisymmetric:
// CSF and the singularity-free form, whose momentum drifts by their net force), and with
// --free-motion the physics of a scene whose
// particles never meet (velocities unchanged, x(t) = x(0) + v t with periodic wrap, kinetic
// energy constant); the scene's [output] fields are in every particle file.
// Usage: check_run_output DIR [--free-motion]. Exit code 0 when every check holds.
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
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

#include "scene/scene_config.hpp"
#include "scene/scene_document.hpp"
#include "surface_tension/surface_tension.hpp"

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

// The [output] fields a scene asks for: present in every particle file, one finite tuple per
// point (3 components for the vectors), the reliable flag 0 or 1.
void check_output_fields(vtkPolyData* poly, const std::string& path, const sphst::SceneConfig& scene) {
  for (const sphst::OutputField field : scene.output_fields) {
    const std::string name(std::find_if(sphst::output_field_names.begin(), sphst::output_field_names.end(),
                                        [&](const auto& e) { return e.second == field; })->first);
    vtkDataArray* array = poly->GetPointData()->GetArray(name.c_str());
    check(array != nullptr, path + ": has the [output] field '" + name + "'");
    if (!array) continue;
    const bool vector = sphst::is_vector_field(field);
    check(array->GetNumberOfComponents() == (vector ? 3 : 1), path + ": '" + name + "' has its components");
    check(array->GetNumberOfTuples() == poly->GetNumberOfPoints(), path + ": '" + name + "' has a value per particle");
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
      for (int k = 0; k < array->GetNumberOfComponents(); ++k) {
        const double v = array->GetComponent(i, k);
        check(std::isfinite(v), path + ": '" + name + "' is finite");
        if (field == sphst::OutputField::reliable) check(v == 0 || v == 1, path + ": 'reliable' is 0 or 1");
      }
  }
}

Snapshot read_vtp(const std::string& path, double time, const sphst::SceneConfig& scene) {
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
  check_output_fields(poly, path, scene);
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
  if (argc < 2 || argc > 3 || (argc == 3 && std::string(argv[2]) != "--free-motion")) {
    std::cerr << "usage: check_run_output DIR [--free-motion]\n";
    return 2;
  }
  const bool free_motion = argc == 3;
  const std::string dir = argv[1];

  // summary.json: the contract's keys, and the scene hash of the copied scene as run.
  std::ifstream summary_file(dir + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  // The round-off unit of the run's arithmetic: its build's Real (a float build's sphst_f32).
  const bool float_run = summary["provenance"].value("real", "double") == "float";
  const double eps = float_run ? std::numeric_limits<float>::epsilon() : std::numeric_limits<double>::epsilon();
  for (const char* key : {"particles", "steps", "t_end", "wall_seconds", "particle_steps_per_second", "status"})
    check(summary.contains(key), std::string("summary.json has '") + key + "'");
  for (const char* key : {"git_commit", "compiler", "cxx_flags", "threads", "seeds", "scene_hash"})
    check(summary["provenance"].contains(key), std::string("summary.json provenance has '") + key + "'");
  check(summary["status"] == "ok", "status is ok");
  const long long particles = summary["particles"];
  const long long steps = summary["steps"];
  const double t_end = summary["t_end"];
  sphst::SceneDocument as_run = sphst::SceneDocument::load(dir + "/scene.toml");
  check(as_run.content_hash() == summary["provenance"]["scene_hash"], "scene.toml hashes to the summary's scene_hash");
  const sphst::SceneConfig scene = sphst::read_scene_config(as_run);  // self-contained: its particle file is there too

  // diagnostics.csv: header, one row per diagnostics step; mass and momentum conserved.
  std::string header;
  const auto rows = read_csv(dir + "/diagnostics.csv", header);
  check(header == "step,t,dt,kinetic_energy,momentum_x,momentum_y,momentum_z,angular_momentum_z,mass,max_speed,"
                  "compressional_energy,thermal_energy,surface_energy,potential_energy,total_energy,viscous_dissipation",
        "diagnostics.csv header");
  check(static_cast<long long>(rows.size()) == steps / scene.diagnostics_every + 1 + (steps % scene.diagnostics_every != 0),
        "one diagnostics row per diagnostics step, plus the last");
  check(std::abs(rows.back()[1] - t_end) <= 4 * eps * t_end, "last row is at t_end");
  check(std::abs(t_end - scene.t_end) <= 4 * eps * scene.t_end, "the run reached the scene's t_end");
  // Sums of N terms in a changing (cell-sorted) order agree to N eps relative to the sum of
  // the magnitudes; each |m v| term is at most M max_speed. Momentum: every step adds pairwise
  // antisymmetric impulses whose rounding is a few eps of |m v| per particle, so the drift
  // stays within (steps + 1) N eps M max_speed (a round-off bound; any force that is not
  // antisymmetric breaks it by orders of magnitude).
  const double n_eps = static_cast<double>(particles) * eps;
  double max_speed = 0;
  for (const auto& row : rows) max_speed = std::max(max_speed, row[9]);
  const double momentum_scale = rows[0][8] * max_speed;
  const sphst::SurfaceTensionModel model = scene.physics.surface_tension.model;
  const bool momentum_conserved =  // the registry's property of the model, the same in 2D and 3D
      model == sphst::SurfaceTensionModel::none || sphst::surface_tension_model<2>(model).pairwise_antisymmetric;
  for (const auto& row : rows) {
    check(std::abs(row[8] - rows[0][8]) <= n_eps * rows[0][8], "mass unchanged");
    for (int k : {4, 5, 6})
      check(!momentum_conserved || std::abs(row[k] - rows[0][k]) <= 2 * static_cast<double>(steps + 1) * n_eps * momentum_scale,
            "momentum conserved to round-off");
    if (!free_motion) continue;
    check(std::abs(row[3] - rows[0][3]) <= n_eps * rows[0][3], "kinetic energy unchanged by free motion");
    check(row[9] == rows[0][9], "max speed unchanged (bitwise)");
  }
  if (scene.initial_velocity.type == sphst::InitialVelocityConfig::Type::random)
    for (int k : {4, 5, 6}) check(std::abs(rows[0][k]) <= 2 * n_eps * momentum_scale, "zero total momentum (mean subtracted)");

  // particles.pvd lists every particle file with its time; free motion moves x by v t.
  std::ifstream pvd_file(dir + "/particles.pvd");
  const std::string pvd((std::istreambuf_iterator<char>(pvd_file)), std::istreambuf_iterator<char>());
  const std::regex entry("timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
  std::vector<Snapshot> snapshots;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), entry); it != std::sregex_iterator(); ++it)
    snapshots.push_back(read_vtp(dir + "/" + (*it)[2].str(), std::stod((*it)[1].str()), scene));
  const std::size_t expected_files = static_cast<std::size_t>(steps / scene.output_every + 1 + (steps % scene.output_every != 0));
  check(snapshots.size() == expected_files, "particles.pvd lists step 0, every output step and the last");
  check(pvd.find("particles_000000.vtp") != std::string::npos, "step 0 is written");
  if (snapshots.size() < 2) return 1;
  check(std::abs(snapshots.back().time - t_end) <= 4 * eps * t_end, "the last step is written");
  const Snapshot& first = snapshots.front();
  for (const Snapshot& s : snapshots) {
    check(s.points == particles, "every file holds every particle");
    double worst = 0, scale = 1;
    for (const auto& [id, p0] : first.by_id) {
      const auto it = s.by_id.find(id);
      if (it == s.by_id.end()) { check(false, "particle id present in every file"); break; }
      const auto& p = it->second;
      for (int k = scene.dim; k < 3; ++k) check(p[k] == 0 && p[3 + k] == 0, "unused components are zero");
      for (int k = 0; k < scene.dim; ++k)
        if (scene.periodic[k])
          check(p[k] >= scene.domain_min[k] && p[k] < scene.domain_max[k], "positions wrapped into the periodic box");
      if (!free_motion) continue;
      check(p[3] == p0[3] && p[4] == p0[4] && p[5] == p0[5], "velocities unchanged (bitwise)");
      for (int k = 0; k < scene.dim; ++k) {
        double d = p[k] - (p0[k] + p0[3 + k] * s.time);
        if (scene.periodic[k]) {
          const double L = scene.domain_max[k] - scene.domain_min[k];
          d -= L * std::nearbyint(d / L);
        }
        worst = std::max(worst, std::abs(d));
        scale = std::max(scale, std::abs(p[k]) + std::abs(p0[k]));
      }
    }
    if (!free_motion) continue;
    // x accumulates one rounding of size ~|x| eps per step (and per wrap).
    check(worst <= 4 * static_cast<double>(steps + 1) * eps * scale, "x(t) = x(0) + v t, worst error " + std::to_string(worst));
  }
  if (failures == 0)
    std::cout << "check_run_output: all checks passed for " << dir << " (" << (float_run ? "float" : "double") << " run)\n";
  return failures == 0 ? 0 : 1;
}
