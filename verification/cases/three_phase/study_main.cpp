// The Neumann-triangle lens over models, resolutions and coefficient sets (docs/formulation.md §6.7):
//   three_phase_study OUT_DIR [--quick] [--model NAME] [--resolution N] [--sigmas equal|unequal] [--t-end T]
// Every registered surface-tension model at 50, 100 and 150 particles across the unit box, both
// coefficient sets (verification/cases/three_phase/neumann_lens.toml: equal, 120 deg; neumann_lens_unequal.toml:
// 88.8 / 135.6 deg), the scene's t_end; --quick: 50 across only. --model, --resolution, --sigmas:
// only that one; --t-end: instead of the scene's. Writes OUT_DIR/neumann_lens_summary.csv (one row
// per run: the fitted arcs and line, the angles inside each phase at both triple points against
// the Neumann triangle's, the lens area and volume, the pressure jump against the arcs' Laplace
// pressures), OUT_DIR/neumann_lens_series.csv (KE, max speed, surface energy),
// OUT_DIR/neumann_lens_particles.csv (x, y, phase of every particle at the end) and
// OUT_DIR/provenance.json (reports/SCHEMA.md). verification/cases/three_phase/section.py makes the section.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "case_scene.hpp"
#include "neumann_lens_case.hpp"
#include "study_command_line.hpp"
#include "study_record.hpp"
#include "surface_tension/surface_tension.hpp"

using namespace sphst;
using namespace sphst::three_phase;

int main(int argc, char** argv) {
  CLI::App app{"The Neumann-triangle lens (the comment atop study_main.cpp)"};
  std::filesystem::path out;
  bool quick = false;
  std::vector<int> resolutions = {50, 100, 150};
  std::vector<SigmaSet> sets = {SigmaSet::equal, SigmaSet::unequal};
  std::optional<double> t_end;
  std::vector<std::string> model_names;
  app.add_option("out_dir", out, "output folder")->required();
  app.add_flag("--quick", quick, "50 across only");
  app.add_option("--model", model_names, "only this surface-tension model (repeatable)")->check(cases::model_name());
  app.add_option_function<int>("--resolution", [&](int n) { resolutions = {n}; }, "only this many particles across")
      ->check(sphst::cli::whole_number_at_least(1, "particles across"));
  app.add_option_function<std::string>("--sigmas", [&](const std::string& name) {
       sets = {name == "equal" ? SigmaSet::equal : SigmaSet::unequal};
     }, "only this coefficient set")->check(CLI::IsMember({"equal", "unequal"}));
  app.add_option("--t-end", t_end, "instead of the scene's end time")->check(sphst::cli::number_above(0));
  if (const int code = cli::parse(app, argc, argv); code >= 0) return code;
  const std::vector<SurfaceTensionModel> models = cases::models_named(model_names);
  if (quick) resolutions.resize(1);
  cases::StudyRecord record(out, quick ? "three_phase_quick" : "three_phase", argc, argv,
                            {{"neumann_lens_summary.csv", {"sigmas", "model", "resolution", "t_end"},
                              "one run: coefficient set, model, particles across the box, end time"},
                             {"neumann_lens_series.csv", {"label", "t"}, "one sample of one run"},
                             {"neumann_lens_particles.csv", {"label", "index"}, "one particle of one run at its end"}});
  std::ofstream summary(out / "neumann_lens_summary.csv"), series(out / "neumann_lens_series.csv"),
      particles(out / "neumann_lens_particles.csv");
  summary << "label,sigmas,model,resolution,t_end,dx,h,support,sigma_01,sigma_02,sigma_12,sigma_0,sigma_1,sigma_2,"
             "status,t_final,steps,particles,wall_seconds,neumann_0_deg,neumann_1_deg,neumann_2_deg,valid,"
             "left_0_deg,left_1_deg,left_2_deg,right_0_deg,right_1_deg,right_2_deg,"
             "r_02,rms_02,points_02,r_12,rms_12,points_12,line_y0,line_slope,line_rms,points_01,line_offset,"
             "triple_left_x,triple_left_y,triple_right_x,triple_right_y,"
             "initial_area,arc_area,lens_volume_t0,lens_volume,pressure_lens,pressure_outside,laplace_02,laplace_12,"
             "final_kinetic_energy,final_max_speed,cx_02,cy_02,cx_12,cy_12,largest_angle_error\n";
  series << "label,t,kinetic_energy,max_speed,surface_energy\n";
  particles << "label,index,x,y,phase\n";
  constexpr double deg = 180 / std::numbers::pi;
  for (SigmaSet set : sets)
    for (SurfaceTensionModel model : models)
      for (int n : resolutions) {
        LensConfig c;
        c.model = model;
        c.sigmas = set;
        c.resolution = n;
        c.t_end = t_end;
        c.record_every = std::max(1, n / 5);
        const LensResult r = run_lens(c);
        const LensShape& s = r.shape;
        const LensSample& last = r.samples.back();
        std::printf("%-40s %-8s t %.3f  angles L %.1f %.1f %.1f  R %.1f %.1f %.1f  (Neumann %.1f %.1f %.1f)  "
                    "area %.4f/%.4f  %ld steps  %.0f s\n",
                    c.label().c_str(), r.blown_up ? "BLOWN_UP" : s.valid ? "ok" : "no_lens", last.t,
                    s.angles[0][0] * deg, s.angles[0][1] * deg, s.angles[0][2] * deg, s.angles[1][0] * deg,
                    s.angles[1][1] * deg, s.angles[1][2] * deg, r.neumann[0] * deg, r.neumann[1] * deg,
                    r.neumann[2] * deg, s.area, r.initial_area, r.steps, r.wall_seconds);
        std::fflush(stdout);
        summary << c.label() << ',' << sigma_set_name(set) << ',' << surface_tension_model<2>(model).name << ',' << n
                << ',' << r.t_end << ',' << r.dx << ',' << r.h << ',' << r.support << ',' << r.sigma_pairs[0] << ','
                << r.sigma_pairs[1] << ',' << r.sigma_pairs[2] << ',' << r.phase_sigma[0] << ',' << r.phase_sigma[1]
                << ',' << r.phase_sigma[2] << ',' << (r.blown_up ? "blown_up" : "ok") << ',' << last.t << ','
                << r.steps << ',' << r.particles << ',' << r.wall_seconds << ',' << r.neumann[0] * deg << ','
                << r.neumann[1] * deg << ',' << r.neumann[2] * deg << ',' << (s.valid ? 1 : 0);
        for (const auto& side : s.angles)
          for (double angle : side) summary << ',' << angle * deg;
        summary << ',' << s.arc_02.radius << ',' << s.arc_02.rms << ',' << s.arc_02.points << ',' << s.arc_12.radius
                << ',' << s.arc_12.rms << ',' << s.arc_12.points << ',' << s.line_y0 << ',' << s.line_slope << ','
                << s.line_rms << ',' << s.line_points << ',' << s.line_offset << ',' << s.triple_points[0][0] << ','
                << s.triple_points[0][1] << ',' << s.triple_points[1][0] << ',' << s.triple_points[1][1] << ','
                << r.initial_area << ',' << s.area << ',' << r.lens_volume_t0 << ',' << r.lens_volume << ','
                << r.pressure_lens << ',' << r.pressure_outside << ',' << r.sigma_pairs[1] / s.arc_02.radius << ','
                << r.sigma_pairs[2] / s.arc_12.radius << ',' << last.kinetic_energy << ',' << last.max_speed << ','
                << s.arc_02.cx << ',' << s.arc_02.cy << ',' << s.arc_12.cx << ',' << s.arc_12.cy << ','
                << largest_angle_error(s, r.neumann) << '\n';
        for (const LensSample& x : r.samples)
          series << c.label() << ',' << x.t << ',' << x.kinetic_energy << ',' << x.max_speed << ',' << x.surface_energy
                 << '\n';
        for (std::size_t i = 0; i < r.final_particles.size(); ++i)
          particles << c.label() << ',' << i << ',' << r.final_particles[i][0] << ',' << r.final_particles[i][1] << ','
                    << r.final_particles[i][2] << '\n';
        summary.flush();
        series.flush();
        particles.flush();
      }
  record.complete();
  return 0;
}
