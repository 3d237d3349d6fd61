// The static-interface KE study (docs/formulation.md §6.1; issue: surface tension):
//   static_interface_study OUT_DIR [--quick] [--kernel NAME] [--model NAME] [--seed N] [--base-h] [--stages LIST]
//                          [--mu MU] [--shifting A]
// sweeps kernel x (hdx, per-stage hdx) x model x seed, writes OUT_DIR/static_interface_summary.csv
// (one row per configuration), OUT_DIR/static_interface_series.csv (the recorded samples) and
// OUT_DIR/provenance.json (reports/SCHEMA.md).
// --quick: quintic and cubic, hdx 1.5 and 1.0, one seed, to t = 0.2. --model, --seed: only that
// surface-tension model (by its registered name), that seed. --kernel: only that kernel (to split the
// sweep over processes; the CSV files of the parts concatenate). --base-h: only hdx 1.5 for
// every stage; --stages: these h sets, e.g. "1.0/1.0/1.0,1.0/1.0/1.5" (hdx/normal/curvature). --mu, --shifting: the remedies studied beyond the report
// (Morris viscosity of both phases; particle shifting), added to every configuration.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "case_scene.hpp"
#include "static_interface.hpp"
#include "study_record.hpp"
#include "surface_tension/surface_tension.hpp"

using namespace sphst;
using namespace sphst::surface_tension_cases;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: static_interface_study OUT_DIR [--quick] [--kernel NAME] [--model NAME] [--seed N] [--base-h] "
                 "[--stages LIST] [--mu MU] [--shifting A]\n");
    return 2;
  }
  const std::filesystem::path out = argv[1];
  bool quick = false;
  bool base_h = false;
  std::string only_stages;
  std::string only_kernel;
  double mu = 0, shifting = 0;
  unsigned only_seed = 0;
  std::vector<SurfaceTensionModel> models = all_surface_tension_models();
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--quick") quick = true;
    else if (arg == "--kernel" && i + 1 < argc) only_kernel = argv[++i];
    else if (arg == "--seed" && i + 1 < argc) only_seed = static_cast<unsigned>(std::stoul(argv[++i]));
    else if (arg == "--model" && i + 1 < argc) {
      const auto model = cases::model_argument("static_interface_study", argv[++i]);
      if (!model) return 2;
      models = {*model};
    }
    else if (arg == "--base-h") base_h = true;
    else if (arg == "--stages" && i + 1 < argc) only_stages = argv[++i];
    else if (arg == "--mu" && i + 1 < argc) mu = std::stod(argv[++i]);
    else if (arg == "--shifting" && i + 1 < argc) shifting = std::stod(argv[++i]);
    else {
      std::fprintf(stderr, "static_interface_study: unknown argument '%s'\n", arg.c_str());
      return 2;
    }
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
      {{"static_interface_summary.csv", {"kernel", "hdx", "hdx_normal", "hdx_curvature", "model", "seed", "mu", "shifting"},
        "one run: kernel, stage smoothing lengths, model, seed, viscosity and shifting"},
       {"static_interface_series.csv", {"label", "t"}, "one sample of one run"}});
  std::ofstream summary(out / "static_interface_summary.csv"), series(out / "static_interface_series.csv");
  summary << "label,kernel,hdx,hdx_normal,hdx_curvature,model,seed,mu,shifting,status,t_final,steps,wall_seconds,log10_ke_growth,"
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
          c.seed = seed;
          if (quick) c.t_end = 0.2;
          c.mu = mu;
          c.shifting = shifting;
          const StaticInterfaceResult r = run_static_interface(c);
          const auto& last = r.samples.back();
          std::printf("%-48s %-9s t %.3f  dlog10KE %+.2f (max %+.2f)  crossed %d  vmax/vcap %.3f  thickness %.4f  %.0f s\n",
                      c.label().c_str(), r.blown_up ? "BLOWN_UP" : "ok", last.t, r.log10_ke_growth(), r.max_log10_ke_growth(),
                      r.max_crossed(), last.max_speed_over_capillary, last.thickness, r.wall_seconds);
          std::fflush(stdout);
          summary << c.label() << ',' << kernel_name(kernel) << ',' << s.hdx << ',' << s.normal << ',' << s.curvature << ','
                  << surface_tension_model<2>(model).name << ',' << seed << ',' << mu << ',' << shifting << ',' << (r.blown_up ? "blown_up" : "ok") << ',' << last.t << ',' << r.steps << ',' << r.wall_seconds << ','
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
