#pragma once
// The analysis of a finished run folder (`sphst analyse DIR`): the drop measurements of
// analysis/drop_measure.hpp on every particle file of DIR/particles.pvd, their estimates over the
// second half of the run (the pressure jump with its standard error, the parasitic capillary
// number, the deformation period) and the energy budget of DIR/diagnostics.csv.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "analysis/drop_measure.hpp"
#include "analysis/series_estimates.hpp"

namespace sphst::analysis {

struct EnergyBudget {
  double initial_total = 0, final_total = 0;  // kinetic + compressional + surface + potential (diagnostics.csv)
  double final_kinetic = 0, final_surface = 0;
  double final_dissipation = 0;  // the viscous dissipation D at the end (0 without viscosity or in an older file)
};

struct RunAnalysis {
  int dim = 2;
  std::size_t files = 0;      // particle files read
  double t_first = 0, t_last = 0;
  bool has_drop = false;      // a phase-1 disc, sphere or box region to measure
  double radius = 0;          // the drop's nominal radius (the region's; a box's equal-area or -volume circle)
  double support = 0;         // excluded either side of the interface from the pressure averages
  double sigma = 0, mu = 0;   // the scene's two-phase sigma and the drop's viscosity
  std::vector<DropSample> samples;
  double t_from = 0;          // the estimates use the samples with t >= t_from (the second half)
  MeanEstimate pressure_jump;
  double laplace = 0;         // (dim - 1) sigma / radius
  double max_speed_late = 0, capillary_number = 0;
  std::optional<double> deformation_period;
  double deformation_half_range = 0;  // half of max D - min D over the run: a period of a static drop's noise is noise
  std::optional<EnergyBudget> energy;
};

// Reads DIR/scene.toml, DIR/particles.pvd and its files, DIR/diagnostics.csv. std::runtime_error
// (or SceneError) naming the file when one cannot be read.
RunAnalysis analyse_run(const std::filesystem::path& dir);

// DIR/analysis.json (the estimates) and DIR/analysis_series.csv (one row per particle file), each
// written whole or not at all.
void write_run_analysis(const std::filesystem::path& dir, const RunAnalysis& analysis);

}  // namespace sphst::analysis
