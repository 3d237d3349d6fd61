#include "analysis/run_analysis.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/vtk_input.hpp"
#include "kernels/kernel_type.hpp"
#include "physics/evaluation_context.hpp"
#include "scene/scene_config.hpp"
#include "scene/scene_document.hpp"
#include "setup/scene_domain.hpp"

namespace sphst::analysis {
namespace {

std::optional<EnergyBudget> read_energy(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string header, line, first, last;
  if (!in || !std::getline(in, header)) return std::nullopt;
  while (std::getline(in, line))
    if (!line.empty()) (first.empty() ? first : last) = line;
  if (first.empty()) return std::nullopt;
  if (last.empty()) last = first;
  std::map<std::string, std::size_t> column;
  std::stringstream names(header);
  for (std::string name; std::getline(names, name, ',');) column.emplace(name, column.size());
  const auto value = [&](const std::string& row, const char* name) {
    std::stringstream cells(row);
    std::string cell;
    for (std::size_t i = 0; std::getline(cells, cell, ','); ++i)
      if (i == column.at(name)) return std::stod(cell);
    throw std::runtime_error(csv.string() + ": a row without column " + name);
  };
  EnergyBudget e;
  e.initial_total = value(first, "total_energy");
  e.final_total = value(last, "total_energy");
  e.final_kinetic = value(last, "kinetic_energy");
  e.final_surface = value(last, "surface_energy");
  if (column.count("viscous_dissipation")) e.final_dissipation = value(last, "viscous_dissipation");
  return e;
}

template <int Dim>
void measure_files(const std::filesystem::path& dir, const SceneConfig& scene, RunAnalysis& a) {
  const Domain<Dim> domain = make_domain<Dim>(scene);
  Vec<Dim> center = Vec<Dim>::Zero();
  if (a.has_drop) {
    const auto drop = nominal_drop(scene);
    for (int k = 0; k < Dim; ++k) center[k] = drop->center[static_cast<std::size_t>(k)];
  }
  for (const PvdSeries::Entry& entry : read_pvd(dir / "particles.pvd")) {
    const Particles<Dim> p = read_particles_vtp<Dim>(dir / entry.file);
    if (a.has_drop) {
      a.samples.push_back(measure_drop(p, domain, compute_diagnostics(p), entry.time, center, a.radius, a.support, scene.dx));
    } else {
      DropSample& s = a.samples.emplace_back();  // no drop: the time and the largest speed only
      s.t = entry.time;
      s.max_speed = compute_diagnostics(p).max_speed;
    }
    ++a.files;
  }
}

}  // namespace

RunAnalysis analyse_run(const std::filesystem::path& dir) {
  SceneDocument document = SceneDocument::load(dir / "scene.toml");
  const SceneConfig scene = read_scene_config(document);
  RunAnalysis a;
  a.dim = scene.dim;
  const std::optional<NominalDrop> drop = nominal_drop(scene);
  a.has_drop = drop.has_value() && scene.phases.size() == 2;
  if (a.has_drop) a.radius = drop->radius;
  a.support = make_evaluation_context(scene).support;
  a.sigma = scene.physics.surface_tension.sigma;
  a.mu = scene.phases.size() > 1 ? scene.phases[1].mu : scene.phases[0].mu;
  if (scene.dim == 2) measure_files<2>(dir, scene, a);
  else measure_files<3>(dir, scene, a);
  a.t_first = a.samples.front().t;
  a.t_last = a.samples.back().t;
  a.t_from = 0.5 * a.t_last;  // the second half: past the start-up transient
  std::vector<double> jumps, t, deformation;
  for (const DropSample& s : a.samples) {
    t.push_back(s.t), deformation.push_back(s.deformation);
    if (s.t < a.t_from) continue;
    if (std::isfinite(s.pressure_jump)) jumps.push_back(s.pressure_jump);
    a.max_speed_late = std::max(a.max_speed_late, s.max_speed);
  }
  if (a.has_drop) {
    a.pressure_jump = batch_mean(jumps);
    a.laplace = (a.dim - 1) * a.sigma / a.radius;
    const auto [lo, hi] = std::minmax_element(deformation.begin(), deformation.end());
    a.deformation_half_range = 0.5 * (*hi - *lo);
    // D summed over up to ~1e6 particles carries a round-off of ~N eps R^2 <= 2e-10 R^2: below 1e-9 R^2 it is
    // round-off (a symmetric drop), and its crossings would time noise.
    if (a.deformation_half_range > 1e-9 * a.radius * a.radius) a.deformation_period = period_from_crossings(t, deformation);
  }
  a.capillary_number = a.sigma > 0 ? a.mu * a.max_speed_late / a.sigma : 0;
  a.energy = read_energy(dir / "diagnostics.csv");
  return a;
}

void write_run_analysis(const std::filesystem::path& dir, const RunAnalysis& a) {
  nlohmann::ordered_json j;
  j["files"] = a.files;
  j["t"] = {a.t_first, a.t_last};
  j["estimates_from_t"] = a.t_from;
  j["max_speed_late"] = a.max_speed_late;
  j["capillary_number"] = a.capillary_number;
  if (a.has_drop) {
    j["drop"] = {{"radius", a.radius}, {"support_excluded", a.support}};
    j["pressure_jump"] = {{"mean", a.pressure_jump.mean},
                          {"standard_error", a.pressure_jump.standard_error ? nlohmann::json(*a.pressure_jump.standard_error) : nlohmann::json()},
                          {"batches", a.pressure_jump.batches},
                          {"laplace", a.laplace},
                          {"relative_error", a.pressure_jump.mean / a.laplace - 1}};
    j["deformation_period"] = a.deformation_period ? nlohmann::json(*a.deformation_period) : nlohmann::json();
    j["deformation_half_range"] = a.deformation_half_range;
  }
  if (a.energy)
    j["energy"] = {{"initial_total", a.energy->initial_total}, {"final_total", a.energy->final_total},
                   {"final_kinetic", a.energy->final_kinetic}, {"final_surface", a.energy->final_surface},
                   {"final_dissipation", a.energy->final_dissipation}};
  std::ostringstream csv;
  csv.precision(17);
  csv << "t,pressure_jump,deformation,equivalent_radius,max_speed\n";
  for (const DropSample& s : a.samples)
    csv << s.t << ',' << s.pressure_jump << ',' << s.deformation << ',' << s.equivalent_radius << ',' << s.max_speed << '\n';
  write_file_atomically(dir / "analysis_series.csv", csv.str());
  write_file_atomically(dir / "analysis.json", j.dump(2) + "\n");
}

}  // namespace sphst::analysis
