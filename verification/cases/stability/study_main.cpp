// The stability map of issue 7 (verification/cases/stability/stability_plan.hpp):
//   stability_study OUT_DIR [--quick] [--model NAME] [--axis NAME] [--jobs N]
// Runs the equilibrium rod at 25 across with one parameter varied per axis (sigma, sound speed,
// density ratio, hdx, and a fixed dt = k x the capillary limit where the capillary limit binds and
// where the sound limit does), every registered surface-tension model, to t = 10 (--quick: the
// CI corners to t = 0.5), and judges each run stable, degraded or blown up (stability_verdict.hpp).
// A run that stands in several axes (the base case) runs once. Writes OUT_DIR/stability_map.csv
// (one row per cell: axis, value, model), OUT_DIR/stability_series.csv (the samples of each run)
// and OUT_DIR/provenance.json (reports/SCHEMA.md); verification/cases/stability/section.py summarises them.
// --model, --axis: only that model or axis (repeatable); --jobs N: N runs at a time, each on one
// thread (default 1).
#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "case_scene.hpp"
#include "io/atomic_file.hpp"
#include "stability_plan.hpp"
#include "stability_verdict.hpp"
#include "study_command_line.hpp"
#include "study_record.hpp"
#include "surface_tension/surface_tension.hpp"

using namespace sphst;
using namespace sphst::stability;

namespace {

struct Run {
  Cell cell;  // the first cell that names this run
  morris_cases::DropCaseResult result;
  Verdict verdict;
};

const char* map_header =
    "axis,value,model,label,sigma,sound_speed,density_ratio,hdx,particles_across,dx,t_end,dt_mode,dt,dt_over_capillary,"
    "dt_over_sound,dt_over_viscous,dt_over_force,status,degraded_reasons,blow_up_step,blow_up_time,blow_up_particle,"
    "blow_up_reason,t_final,steps,ke_early_max,ke_late_max,crossed_final,width_initial,width_final,pressure_jump,"
    "pressure_jump_expected,pressure_jump_error,capillary_number,wall_seconds\n";

std::string csv_text(const std::string& text) {  // quoted, for a reason with commas
  std::string quoted = "\"";
  for (char ch : text) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return quoted + "\"";
}

double limit(const morris_cases::DropCaseResult& r, const char* name) {
  for (const TimeStepLimit& l : r.initial_limits)
    if (std::string(l.name) == name) return l.dt;
  throw std::logic_error(std::string("no time-step limit named ") + name);
}

std::string map_row(const Cell& cell, const Run& run) {
  const auto& r = run.result;
  const Verdict& v = run.verdict;
  // The dt of the run: the fixed one, or the automatic one at t = 0 (the smallest limit).
  const double dt = r.fixed_dt ? *r.fixed_dt : smallest_limit(r.initial_limits).dt;
  std::ostringstream row;
  row.precision(9);
  row << axis_name(cell.axis) << ',' << cell.value << ',' << surface_tension_model<2>(cell.model).name << ','
      << run.cell.run_label() << ',' << cell.sigma << ',' << cell.sound_speed << ',' << cell.density_ratio << ','
      << cell.hdx << ',' << cell.particles_across << ',' << r.dx << ',' << cell.t_end << ','
      << (r.fixed_dt ? "fixed" : "auto") << ',' << dt << ',' << dt / limit(r, "capillary") << ','
      << dt / limit(r, "sound") << ',' << dt / limit(r, "viscous") << ',' << dt / limit(r, "force") << ','
      << status_name(v.status) << ',' << v.reasons() << ',';
  if (r.blown_up) row << r.steps << ',' << r.samples.back().t << ',' << r.blow_up_particle << ',' << csv_text(r.blow_up_reason);
  else row << ",,,";
  row << ',' << r.samples.back().t << ',' << r.steps << ',' << v.ke_early_max << ',' << v.ke_late_max << ','
      << v.crossed_final << ',' << v.width_initial << ',' << v.width_final << ',' << v.pressure_jump << ','
      << r.sigma / r.radius << ',' << v.pressure_jump_error << ',' << v.capillary_number << ',' << r.wall_seconds << '\n';
  return row.str();
}

std::string series_rows(const Run& run) {
  std::ostringstream rows;
  rows.precision(9);
  for (const auto& s : run.result.samples)
    rows << run.cell.run_label() << ',' << s.t << ',' << s.kinetic_energy << ',' << s.max_speed << ',' << s.pressure_jump
         << ',' << s.dividing_radius << ',' << s.crossed << ',' << s.transition_width << '\n';
  return rows.str();
}

const char* series_header = "label,t,kinetic_energy,max_speed,pressure_jump,dividing_radius,crossed,transition_width\n";

// The expected cost of a run, to order the runs: steps (~ 200 record_every) x neighbours (~ hdx^2).
double expected_cost(const Cell& cell, const morris_cases::DropCaseConfig& config) {
  return static_cast<double>(config.record_every) * cell.hdx * cell.hdx;  // record_every ~ steps / 200
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The stability map of the equilibrium rod (the comment atop study_main.cpp)"};
  std::filesystem::path out;
  bool quick = false;
  int jobs = 1;
  std::vector<std::string> model_names, axis_names;
  app.add_option("out_dir", out, "output folder")->required();
  app.add_flag("--quick", quick, "the quick map");
  app.add_option("--model", model_names, "only this surface-tension model (repeatable)")->check(cases::model_name());
  app.add_option("--axis", axis_names, "only this axis (repeatable)")
      ->check(cases::accepted_by([](const std::string& name) { parse_axis(name); }, "AXIS"));
  app.add_option("--jobs", jobs, "runs at a time")->check(sphst::cli::whole_number_at_least(1, "jobs"));
  if (const int code = cli::parse(app, argc, argv); code >= 0) return code;
  const std::vector<SurfaceTensionModel> models = cases::models_named(model_names);
  std::vector<Axis> axes;
  for (const std::string& name : axis_names) axes.push_back(parse_axis(name));
  const std::vector<Cell> cells = map_cells(quick, models, axes);

  // The distinct runs, each once: with several jobs the longest first (the last to finish are then
  // short), with one job the shortest first (the partial tables, written as runs finish, fill fastest).
  std::vector<Run> runs;
  std::vector<morris_cases::DropCaseConfig> configs;
  std::map<std::string, std::size_t> run_of_label;
  std::vector<std::size_t> run_of_cell;
  for (const Cell& cell : cells) {
    const auto [it, added] = run_of_label.emplace(cell.run_label(), runs.size());
    if (added) {
      runs.push_back({cell, {}, {}});
      configs.push_back(drop_case_config(cell));
    }
    run_of_cell.push_back(it->second);
  }
  std::vector<std::size_t> order(runs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double cost_a = expected_cost(runs[a].cell, configs[a]), cost_b = expected_cost(runs[b].cell, configs[b]);
    return jobs > 1 ? cost_a > cost_b : cost_a < cost_b;
  });
  std::printf("stability_study: %zu cells, %zu runs, %d at a time\n", cells.size(), runs.size(), jobs);
  std::fflush(stdout);

  cases::StudyRecord record(out, quick ? "stability_map_quick" : "stability_map", argc, argv,
                            {{"stability_map.csv", {"axis", "value", "model"}, "one cell: axis, value on it, model"},
                             {"stability_series.csv", {"label", "t"}, "one sample of one run"}});
  // While the study runs, each finished run's rows are appended (in finishing order); at the end
  // both tables are rewritten in table order.
  {
    std::ofstream(out / "stability_map.csv") << map_header;
    std::ofstream(out / "stability_series.csv") << series_header;
  }
  std::ofstream map_log(out / "stability_map.csv", std::ios::app), series_log(out / "stability_series.csv", std::ios::app);
  omp_set_max_active_levels(1);  // each run on one thread: the solver's parallel loops run serially inside a job
#pragma omp parallel for schedule(dynamic, 1) num_threads(jobs)
  for (std::size_t k = 0; k < order.size(); ++k) {
    Run& run = runs[order[k]];
    run.result = morris_cases::run_drop_case(configs[order[k]]);
    run.verdict = judge(run.result);
#pragma omp critical(stability_output)
    {
      for (std::size_t c = 0; c < cells.size(); ++c)
        if (run_of_cell[c] == order[k]) map_log << map_row(cells[c], run);
      series_log << series_rows(run);
      map_log.flush();
      series_log.flush();
      const Verdict& v = run.verdict;
      std::printf("%-56s %-9s %-18s t %6.3f  dp err %+.3f  Ca %.2e  width %.4f -> %.4f  crossed %d  %.0f s%s%s\n",
                  run.cell.run_label().c_str(), status_name(v.status), v.reasons().c_str(), run.result.samples.back().t,
                  v.pressure_jump_error, v.capillary_number, v.width_initial, v.width_final, v.crossed_final,
                  run.result.wall_seconds, run.result.blown_up ? "  " : "", run.result.blow_up_reason.c_str());
      std::fflush(stdout);
    }
  }
  map_log.close();
  series_log.close();
  std::string map = map_header, series = series_header;
  for (std::size_t c = 0; c < cells.size(); ++c) map += map_row(cells[c], runs[run_of_cell[c]]);
  for (const Run& run : runs) series += series_rows(run);
  write_file_atomically(out / "stability_map.csv", map);
  write_file_atomically(out / "stability_series.csv", series);
  record.complete();
  return 0;
}
