// The static-interface KE study (docs/formulation.md §6.1; issue: surface tension):
//   static_interface_study OUT_DIR [--quick] [--kernel NAME] [--model NAME] [--seed N] [--base-h] [--stages LIST]
//                          [--mu MU] [--shifting A] [--pressure FORM] [--background-pressure PB] [--relax T] [--t-end T]
//                          [--stabilised]
// sweeps kernel x (hdx, per-stage hdx) x model x seed, writes OUT_DIR/static_interface_summary.csv
// (one row per configuration), OUT_DIR/static_interface_series.csv (the recorded samples) and
// OUT_DIR/provenance.json (reports/SCHEMA.md).
// --quick: quintic and cubic, hdx 1.5 and 1.0, one seed, to t = 0.2. --model, --seed: only that
// surface-tension model (by its registered name), that seed. --kernel: only that kernel (to split the
// sweep over processes; the CSV files of the parts concatenate). --base-h: only hdx 1.5 for
// every stage; --stages: these h sets, e.g. "1.0/1.0/1.0,1.0/1.0/1.5" (hdx/normal/curvature). --mu, --shifting: the remedies studied beyond the report
// (Morris viscosity of both phases; particle shifting), added to every configuration; --pressure,
// --background-pressure: the pressure form and a background pressure p_b (what the variational model
// needs: docs/formulation.md §4), added to every configuration; --relax T: start each run from the
// arrangement its scene relaxes to from rest with Morris viscosity 0.05 by t = T (not the lattice);
// --t-end: the end time. --stabilised: the stress form's S* (R 4.22; with --model stress), named
// "stress_stabilised" in the tables.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "case_scene.hpp"
#include "static_interface.hpp"
#include "study_command_line.hpp"
#include "study_record.hpp"
#include "surface_tension/surface_tension.hpp"

using namespace sphst;
using namespace sphst::surface_tension_cases;

int main(int argc, char** argv) {
  CLI::App app{"The static-interface KE study (the comment atop study_main.cpp)"};
  std::filesystem::path out;
  bool quick = false, base_h = false, stabilised = false;
  std::string only_stages, only_kernel;
  double mu = 0, shifting = 0, background_pressure = 0, t_end = 0, relax = 0;
  std::string pressure;
  unsigned only_seed = 0;
  std::vector<std::string> model_names;
  app.add_option("out_dir", out, "output folder")->required();
  app.add_flag("--quick", quick, "quintic and cubic, hdx 1.5 and 1.0, one seed, to t = 0.2");
  app.add_option("--kernel", only_kernel, "only this kernel")->check(cases::kernel_name_check());
  app.add_option("--model", model_names, "only this surface-tension model (repeatable)")->check(cases::model_name());
  app.add_option("--seed", only_seed, "only this seed")->check(sphst::cli::whole_number_at_least(1, "seeds"));
  app.add_flag("--base-h", base_h, "only hdx 1.5 for every stage");
  app.add_option("--stages", only_stages, "these h sets, e.g. 1.0/1.0/1.0,1.0/1.0/1.5 (hdx/normal/curvature)");
  app.add_option("--mu", mu, "Morris viscosity of both phases")->check(sphst::cli::number_above(0, true));
  app.add_option("--shifting", shifting, "particle shifting coefficient A")->check(sphst::cli::number_above(0, true));
  app.add_option("--pressure", pressure, "pressure form ([physics] pressure)")->check(CLI::IsMember({"symmetric", "rho2", "hu_adams"}));
  app.add_option("--background-pressure", background_pressure, "background pressure p_b")
      ->check(sphst::cli::number_above(0, true));
  app.add_option("--relax", relax, "start from the arrangement relaxed from rest with mu = 0.05 to this time")
      ->check(sphst::cli::number_above(0));
  app.add_flag("--stabilised", stabilised, "the stress form's S* (R 4.22; needs --model stress)");
  app.add_option("--t-end", t_end, "end time (default 0.5, 0.2 with --quick)")->check(sphst::cli::number_above(0));
  if (const int code = cli::parse(app, argc, argv); code >= 0) return code;
  const std::vector<SurfaceTensionModel> models = cases::models_named(model_names);
  if (stabilised && models != std::vector<SurfaceTensionModel>{SurfaceTensionModel::stress}) {
    std::fprintf(stderr, "static_interface_study: --stabilised applies only to --model stress\n");
    return 2;
  }
  struct Stages { double hdx, normal, curvature; };
  std::vector<KernelType> kernels = {KernelType::quintic, KernelType::cubic};
  std::vector<Stages> stages = {{1.5, 1.5, 1.5}, {1.0, 1.0, 1.0}};
  std::vector<unsigned> seeds = {1};
  if (!quick) {
    kernels.push_back(KernelType::wendland_c2);
    kernels.push_back(KernelType::wendland_c4);
    stages.push_back({1.0, 1.5, 1.0});  // (a) the report's set-up: larger h for the delta
    stages.push_back({1.0, 1.0, 1.5});  // (b) larger h for the curvature
    stages.push_back({1.5, 1.0, 1.0});  // (c) the report's code: smaller h for both
    seeds = {1, 2, 3};
  }
  if (!only_kernel.empty()) kernels = {parse_kernel_type(only_kernel)};
  if (only_seed > 0) seeds = {only_seed};
  if (base_h) stages = {{1.5, 1.5, 1.5}};
  if (!only_stages.empty()) {
    stages.clear();
    std::stringstream list(only_stages);
    for (std::string item; std::getline(list, item, ',');) {
      Stages s{};
      if (std::sscanf(item.c_str(), "%lf/%lf/%lf", &s.hdx, &s.normal, &s.curvature) != 3) {
        std::fprintf(stderr, "static_interface_study: --stages expects hdx/normal/curvature, got '%s'\n", item.c_str());
        return 2;
      }
      stages.push_back(s);
    }
  }
  cases::StudyRecord record(
      out, quick ? "static_interface_quick" : "static_interface", argc, argv,
      {{"static_interface_summary.csv",
        {"kernel", "hdx", "hdx_normal", "hdx_curvature", "model", "seed", "mu", "shifting", "pressure", "background_pressure",
         "relax"},
        "one run: kernel, stage smoothing lengths, model, seed, viscosity, shifting, pressure form, background pressure and "
        "relaxation time"},
       {"static_interface_series.csv", {"label", "t"}, "one sample of one run"}});
  std::ofstream summary(out / "static_interface_summary.csv"), series(out / "static_interface_series.csv");
  summary << "label,kernel,hdx,hdx_normal,hdx_curvature,model,seed,mu,shifting,pressure,background_pressure,relax,status,t_final,steps,wall_seconds,log10_ke_growth,"
             "max_log10_ke_growth,log10_ke_growth_at_gate,max_crossed,final_max_speed_over_capillary,final_thickness\n";
  series << "label,t,log10_mean_ke,max_speed_over_capillary,kinetic,compressional,surface,crossed,thickness\n";
  for (KernelType kernel : kernels)
    for (const Stages& s : stages)
      for (SurfaceTensionModel model : models)
        for (unsigned seed : seeds) {
          StaticInterfaceConfig c;
          c.kernel = kernel;
          c.hdx = s.hdx;
          c.hdx_normal = s.normal;
          c.hdx_curvature = s.curvature;
          c.model = model;
          c.stabilised = stabilised;
          c.seed = seed;
          if (quick) c.t_end = 0.2;
          if (t_end > 0) c.t_end = t_end;
          c.mu = mu;
          c.shifting = shifting;
          c.pressure = pressure;
          c.background_pressure = background_pressure;
          c.relax_time = relax;
          const StaticInterfaceResult r = run_static_interface(c);
          const auto& last = r.samples.back();
          std::printf("%-48s %-9s t %.3f  dlog10KE %+.2f (max %+.2f)  crossed %d  vmax/vcap %.3f  thickness %.4f  %.0f s\n",
                      c.label().c_str(), r.blown_up ? "BLOWN_UP" : "ok", last.t, r.log10_ke_growth(), r.max_log10_ke_growth(),
                      r.max_crossed(), last.max_speed_over_capillary, last.thickness, r.wall_seconds);
          std::fflush(stdout);
          summary << c.label() << ',' << kernel_name(kernel) << ',' << s.hdx << ',' << s.normal << ',' << s.curvature << ','
                  << c.model_name() << ',' << seed << ',' << mu << ',' << shifting << ','
                  << (pressure.empty() ? "symmetric" : pressure) << ',' << background_pressure << ',' << relax << ',' << (r.blown_up ? "blown_up" : "ok") << ',' << last.t << ',' << r.steps << ',' << r.wall_seconds << ','
                  << r.log10_ke_growth() << ',' << r.max_log10_ke_growth() << ',' << r.log10_ke_growth_at_gate << ',' << r.max_crossed() << ','
                  << last.max_speed_over_capillary << ',' << last.thickness << '\n';
          for (const auto& x : r.samples)
            series << c.label() << ',' << x.t << ',' << x.log10_mean_ke << ',' << x.max_speed_over_capillary << ','
                   << x.kinetic << ',' << x.compressional << ',' << x.surface << ',' << x.crossed << ',' << x.thickness << '\n';
          summary.flush();  // a long sweep's finished rows are readable while it runs
          series.flush();
        }
  record.complete();
  return 0;
}
