// The Morris (2000) drop cases over models and resolutions (docs/formulation.md §6.3-6.5):
//   morris_study CASE OUT_DIR [--quick] [--model NAME] [--kernel K] [--hdx H] [--resolution N] [--mu MU]
//                [--t-end T] [--study NAME] [--set KEY=VALUE ...]
// CASE: equilibrium_rod (pressure jump vs sigma/R, parasitic currents; 25/50/100 across, t = 2),
// square_droplet (final radius and jump vs the equal-area circle; 40/80 across, t = 3),
// oscillating_rod (periods of the deformation moment, quarter-drop centre and x semi-axis, with the
// inviscid mode-2 period for reference; 25/50/100 across, t = 1, the scene's mu = 0.005 and 0.05;
// verification/cases/morris/section.py compares them with the viscous reference), and the 3D cases
// static_sphere (pressure jump vs 2 sigma/R; 20/30/40 across, t = 1) and oscillating_sphere
// (periods against the inviscid 3D mode-2 period; 20/30/40 across, t = 1), and the drops at a
// density ratio of 1000, density_ratio_static_drop (jump; 25/50 across, t = 0.5) and
// density_ratio_oscillating_drop (periods; 25/50 across, t = 0.6; --quick: t = 0.3), each run three ways: the
// scene's number-density volumes at 1:1000, the same at ratio 1, and Morris' mass formulation at
// 1:1000.
// --quick: the coarsest resolution only, for a fifth of the time (the oscillating rod: all of
// it). Writes OUT_DIR/CASE_summary.csv (one row per run), OUT_DIR/CASE_series.csv (the samples)
// and OUT_DIR/provenance.json (reports/SCHEMA.md). --model, --resolution, --mu, --t-end: only that model, particles
// across the box, viscosity, end time (instead of the plan's; a gate's run: reports/gate_baselines.py); --kernel, --hdx: instead of the scene's (Morris: quintic, 1.5; 3D: wendland_c2, 1.5);
// --study: the study name its record gives (default morris_CASE, morris_CASE_quick), so that a
// study made of these runs (verification/cases/accuracy_cost/section.py) is not read as the Morris study itself.
// --set: scene overrides for every run (e.g. physics.background_pressure=333.3), not named in the labels.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "case_scene.hpp"
#include "morris_case.hpp"
#include "study_command_line.hpp"
#include "study_record.hpp"
#include "surface_tension/surface_tension.hpp"

using namespace sphst;
using namespace sphst::morris_cases;

namespace {

// A formulation a case runs in: a density ratio (nullopt: the scene's) and whether Morris' mass
// formulation replaces the scene's volume formulation.
struct Formulation {
  std::optional<double> density_ratio;
  bool mass_formulation = false;
};

struct Plan {
  std::vector<int> resolutions;
  double t_end, quick_t_end;
  std::vector<std::optional<double>> viscosities;  // the scene's (nullopt) and any others
  // The density-ratio cases: the scene's 1:1000 with number-density volumes, the same at ratio 1,
  // and 1:1000 with Morris' mass formulation (the control that fails).
  std::vector<Formulation> formulations = {Formulation{}};
};

Plan plan_for(DropCase c, bool quick) {
  Plan plan;
  switch (c) {
    case DropCase::equilibrium_rod: plan = {{25, 50, 100}, 2.0, 0.4, {std::nullopt}}; break;
    case DropCase::square_droplet: plan = {{40, 80}, 3.0, 0.6, {std::nullopt}}; break;
    case DropCase::oscillating_rod: plan = {{25, 50, 100}, 1.0, 1.0, {std::nullopt, 0.05}}; break;
    case DropCase::static_sphere: plan = {{20, 30, 40}, 1.0, 0.3, {std::nullopt}}; break;
    case DropCase::oscillating_sphere: plan = {{20, 30, 40}, 1.0, 1.0, {std::nullopt}}; break;
    case DropCase::density_ratio_static_drop: plan = {{25, 50}, 0.5, 0.2, {std::nullopt}}; break;
    case DropCase::density_ratio_oscillating_drop: plan = {{25, 50}, 0.6, 0.3, {std::nullopt}}; break;
  }
  if (c == DropCase::density_ratio_static_drop || c == DropCase::density_ratio_oscillating_drop)
    plan.formulations = {Formulation{}, Formulation{1.0, false}, Formulation{std::nullopt, true}};
  if (quick) {
    plan.resolutions.resize(1);
    plan.t_end = plan.quick_t_end;
  }
  return plan;
}

std::string optional_number(std::optional<double> v) { return v ? std::to_string(*v) : ""; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The Morris (2000) drop cases over models and resolutions (the comment atop study_main.cpp)"};
  std::string case_name, study;  // study: the record's name (reports/SCHEMA.md); a study built on these runs names its own
  std::filesystem::path out;
  bool quick = false;
  int only_resolution = 0;
  std::optional<double> only_mu, hdx, t_end;  // hdx, kernel: the scene's when not given
  std::string kernel_choice;
  std::vector<std::string> model_names, sets;
  app.add_option("case", case_name, "the drop case")
      ->required()
      ->check(cases::accepted_by([](const std::string& name) { parse_drop_case(name); }, "CASE"));
  app.add_option("out_dir", out, "output folder")->required();
  app.add_flag("--quick", quick, "the coarsest resolution only");
  app.add_option("--model", model_names, "only this surface-tension model (repeatable)")->check(cases::model_name());
  app.add_option("--kernel", kernel_choice, "instead of the scene's kernel")->check(cases::kernel_name_check());
  app.add_option("--hdx", hdx, "instead of the scene's h/dx")->check(sphst::cli::number_above(0));
  app.add_option("--resolution", only_resolution, "only this many particles across the box")->check(sphst::cli::whole_number_at_least(1, "particles across"));
  app.add_option("--mu", only_mu, "only this viscosity")->check(sphst::cli::number_above(0, true));
  app.add_option("--t-end", t_end, "this end time instead of the plan's")->check(sphst::cli::number_above(0));
  app.add_option("--study", study, "the study name its record gives");
  app.add_option("--set", sets, "a scene override KEY=VALUE applied to every run, as sphst run --set (repeatable; "
                                "not in the run labels: give the record its own --study)");
  if (const int code = cli::parse(app, argc, argv); code >= 0) return code;
  const DropCase drop_case = parse_drop_case(case_name);
  const std::optional<KernelType> kernel =
      kernel_choice.empty() ? std::nullopt : std::optional<KernelType>(parse_kernel_type(kernel_choice));
  const std::vector<SurfaceTensionModel> models = cases::models_named(model_names);
  const std::string name = drop_case_name(drop_case);
  if (study.empty()) study = "morris_" + name + (quick ? "_quick" : "");
  cases::StudyRecord record(out, study, argc, argv,
                            {{name + "_summary.csv", {"case", "model", "kernel", "hdx", "particles_across", "mu", "rho_out", "particle_volume"},
                              "one run: model, kernel, hdx, particles across the box, viscosity and formulation"},
                             {name + "_series.csv", {"label", "t"}, "one sample of one run"}});
  std::ofstream summary(out / (name + "_summary.csv")), series(out / (name + "_series.csv"));
  summary << "label,case,model,kernel,hdx,particles_across,dx,mu,sigma,radius,status,t_final,steps,particles,wall_seconds,"
             "pressure_jump,pressure_jump_expected,max_speed_late,capillary_number,equivalent_radius,corner_radius,"
             "period_deformation,period_quarter_com,period_x_semi_axis,period_inviscid,rho_in,rho_out,particle_volume\n";
  series << "label,t,kinetic_energy,max_speed,mean_speed,pressure_jump,deformation,x_semi_axis,quarter_com_x,"
            "equivalent_radius,corner_radius\n";
  Plan plan = plan_for(drop_case, quick);
  if (only_resolution > 0) plan.resolutions = {only_resolution};
  if (only_mu) plan.viscosities = {only_mu};
  if (t_end) plan.t_end = *t_end;
  for (SurfaceTensionModel model : models)
    for (const Formulation& formulation : plan.formulations)
      for (const std::optional<double>& mu : plan.viscosities)
        for (int n : plan.resolutions) {
          DropCaseConfig c;
          c.density_ratio = formulation.density_ratio;
          c.mass_formulation = formulation.mass_formulation;
          c.drop_case = drop_case;
          c.model = model;
          c.kernel = kernel;
          c.hdx = hdx;
          c.particles_across = n;
          c.mu = mu;
          c.t_end = plan.t_end;
          c.overrides = sets;
          c.record_every = study_record_every(c);
          const DropCaseResult r = run_drop_case(c);
          c = r.config;  // with the kernel and hdx it ran with
          const DropSample& last = r.samples.back();
          const double t_late = 0.5 * last.t;  // the second half of the run: past the start-up transient
          const double late_speed = late_max_speed(r, t_late), Ca = capillary_number(r, t_late);
          const double jump = mean_pressure_jump(r, t_late), expected = laplace_pressure_jump(r);
          const bool oscillating = drop_case == DropCase::oscillating_rod || drop_case == DropCase::oscillating_sphere ||
                                   drop_case == DropCase::density_ratio_oscillating_drop;
          const auto T_D = sample_period(r, &DropSample::deformation), T_Q = sample_period(r, &DropSample::quarter_com_x),
                     T_X = sample_period(r, &DropSample::x_semi_axis);
          std::printf("%-48s %-8s t %.3f  dp %.4f (Laplace %.4f)  vmax(late) %.3e  Ca %.2e  R_eq %.4f  corner %.4f  "
                      "T_D %s  %.0f s\n",
                      c.label().c_str(), r.blown_up ? "BLOWN_UP" : "ok", last.t, jump, expected, late_speed,
                      Ca, last.equivalent_radius, last.corner_radius,
                      T_D ? std::to_string(*T_D).c_str() : "-", r.wall_seconds);
          std::fflush(stdout);
          summary << c.label() << ',' << name << ',' << c.model_name() << ',' << kernel_name(*c.kernel)
                  << ',' << *c.hdx << ',' << n << ',' << r.dx << ',' << r.mu << ',' << r.sigma << ',' << r.radius << ','
                  << (r.blown_up ? "blown_up" : "ok") << ',' << last.t << ',' << r.steps << ',' << r.particles << ','
                  << r.wall_seconds << ',' << jump << ',' << expected << ',' << late_speed << ','
                  << Ca << ',' << last.equivalent_radius << ',' << last.corner_radius << ','
                  << optional_number(T_D) << ',' << optional_number(T_Q) << ',' << optional_number(T_X) << ','
                  << (oscillating ? std::to_string(inviscid_mode2_period(r)) : "") << ',' << r.rho_in << ',' << r.rho_out << ','
                  << (r.volume == ParticleVolume::mass_over_density ? "mass_over_density" : "inverse_number_density") << '\n';
          for (const DropSample& s : r.samples)
            series << c.label() << ',' << s.t << ',' << s.kinetic_energy << ',' << s.max_speed << ',' << s.mean_speed << ','
                   << s.pressure_jump << ',' << s.deformation << ',' << s.x_semi_axis << ',' << s.quarter_com_x << ','
                   << s.equivalent_radius << ',' << s.corner_radius << '\n';
          summary.flush();
          series.flush();
        }
  record.complete();
  return 0;
}
