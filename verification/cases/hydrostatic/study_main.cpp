// The hydrostatic column between walls over resolutions (verification/cases/hydrostatic/hydrostatic_column.toml):
//   hydrostatic_study OUT_DIR [--quick]
// dx = 0.02, 0.01, 0.005 (10, 20, 40 particles across the 0.2-wide column, 50 to 200 high; at 0.04
// the periodic width would be under two kernel supports) to t = 2, about 20 acoustic crossings
// H / c; --quick: dx = 0.02 and 0.01 to t = 1. Writes
// OUT_DIR/hydrostatic_summary.csv (one row per run), hydrostatic_series.csv (max |v| and the
// pressure error over time), hydrostatic_profile.csv (each fluid particle's p against the exact
// column at the end) and provenance.json (reports/SCHEMA.md).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "hydrostatic_column.hpp"
#include "study_command_line.hpp"
#include "study_record.hpp"

using namespace sphst;
using namespace sphst::hydrostatic;

int main(int argc, char** argv) {
  CLI::App app{"The hydrostatic column between walls over resolutions (the comment atop study_main.cpp)"};
  std::filesystem::path out;
  bool quick = false;
  app.add_option("out_dir", out, "output folder")->required();
  app.add_flag("--quick", quick, "dx = 0.02 and 0.01 to t = 1");
  if (const int code = cli::parse(app, argc, argv); code >= 0) return code;
  const std::vector<double> spacings = quick ? std::vector<double>{0.02, 0.01} : std::vector<double>{0.02, 0.01, 0.005};
  const double t_end = quick ? 1.0 : 2.0;
  cases::StudyRecord record(out, quick ? "hydrostatic_column_quick" : "hydrostatic_column", argc, argv,
                            {{"hydrostatic_summary.csv", {"dx", "t_end"}, "one run: particle spacing, end time"},
                             {"hydrostatic_series.csv", {"label", "t"}, "one sample of one run"},
                             {"hydrostatic_profile.csv", {"label", "particle"}, "one fluid particle at the end of one run"}});
  std::ofstream summary(out / "hydrostatic_summary.csv"), series(out / "hydrostatic_series.csv"),
      profile(out / "hydrostatic_profile.csv");
  summary << "label,dx,t_end,status,height,gravity,c,rho0,particles,wall_particles,steps,wall_seconds,lattice_offset,"
             "max_speed,max_speed_late,max_pressure_error_final,rho_g_h,mass_change,energy0,energy_change\n";
  series << "label,t,max_speed,max_pressure_error\n";
  profile << "label,particle,y,pressure,pressure_exact\n";
  for (double dx : spacings) {
    const ColumnResult r = run_hydrostatic_column(dx, t_end, 4);  // dt = 0.25 h / c: a sample per acoustic crossing of h
    double max_speed = 0, late = 0;
    for (const ColumnSample& s : r.samples) {
      max_speed = std::max(max_speed, static_cast<double>(s.max_speed));
      if (s.t >= 0.5 * r.t_end) late = std::max(late, static_cast<double>(s.max_speed));
    }
    const double final_error = r.samples.back().max_pressure_error;
    std::printf("%-28s %-8s t %.2f  max|v| %.3e (late %.3e)  max|p - exact - offset| %.3e (rho g H %.3g)  %ld steps  %.0f s\n",
                r.label().c_str(), r.blow_up.empty() ? "ok" : "BLOWN_UP", static_cast<double>(r.samples.back().t), max_speed,
                late, final_error, static_cast<double>(r.rho0 * r.gravity * r.height), r.steps, r.wall_seconds);
    std::fflush(stdout);
    summary << r.label() << ',' << r.dx << ',' << r.t_end << ',' << (r.blow_up.empty() ? "ok" : "blown_up") << ','
            << r.height << ',' << r.gravity << ',' << r.c << ',' << r.rho0 << ',' << r.particles << ',' << r.wall_particles
            << ',' << r.steps << ',' << r.wall_seconds << ',' << r.offset << ',' << max_speed << ',' << late << ','
            << final_error << ',' << r.rho0 * r.gravity * r.height << ',' << r.mass_change << ',' << r.energy0 << ','
            << r.energy_change << '\n';
    for (const ColumnSample& s : r.samples)
      series << r.label() << ',' << s.t << ',' << s.max_speed << ',' << s.max_pressure_error << '\n';
    for (std::size_t a = 0; a < r.y.size(); ++a)
      profile << r.label() << ',' << a << ',' << r.y[a] << ',' << r.pressure[a] << ',' << r.exact[a] << '\n';
    summary.flush();
  }
  record.complete();
  return 0;
}
