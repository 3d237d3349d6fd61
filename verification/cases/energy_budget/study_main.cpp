// The energy-budget study (docs/formulation.md §2, §4; case README.md):
//   energy_budget_study OUT_DIR [--quick] [--model NAME] [--t-end T]
// runs the oscillating drop of oscillating_drop.toml for each surface-tension form (every registered
// model and the stabilised stress S*) x {inviscid, Morris mu = 0.05} x {p_b = 0, 10 sigma/h} at the fixed
// steps dt0, dt0/2 and dt0/4 (dt0 = 1e-4, 0.53 of the sound limit), and records the energy budget
// B = kinetic + compressional + surface + viscous dissipation: OUT_DIR/energy_budget_summary.csv (one row
// per run: max |B - B0| / B0 and (B - B0) / B0 at the end), OUT_DIR/energy_budget_series.csv (the parts of
// B every 0.002) and OUT_DIR/provenance.json (reports/SCHEMA.md). A force that is the exact gradient of
// its surface energy keeps B to O(dt^2); one that is not creates or destroys energy at a rate that does not
// fall with dt. --quick: to t = 0.02, dt0 and dt0/2 only. --model: only that form ("stress_stabilised"
// for S*; repeatable). --t-end: the end time (default 0.1, about a third of the mode-2 period).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "case_scene.hpp"
#include "run/time_loop.hpp"
#include "scene/scene_config.hpp"
#include "scene/scene_document.hpp"
#include "setup/make_particles.hpp"
#include "study_command_line.hpp"
#include "study_record.hpp"
#include "surface_tension/surface_tension.hpp"

using namespace sphst;

namespace {

struct Form {  // a surface-tension form: a registered model, stabilised or not
  SurfaceTensionModel model;
  bool stabilised;
  std::string name() const { return std::string(surface_tension_model<2>(model).name) + (stabilised ? "_stabilised" : ""); }
};

struct Run {
  Form form;
  double mu, background_pressure, dt;
  std::string label() const {
    char text[160];
    std::snprintf(text, sizeof text, "%s_mu%g_pb%g_dt%g", form.name().c_str(), mu, background_pressure, dt);
    return text;
  }
};

SceneConfig budget_scene(const Run& run, double t_end) {
  SceneDocument doc = SceneDocument::load(std::filesystem::path(SPHST_SOURCE_DIR) / "verification/cases/energy_budget/oscillating_drop.toml");
  cases::override_surface_tension(doc, run.form.model, 1.0);
  if (run.form.stabilised) doc.apply_override("physics.surface_tension.stabilised=true");
  if (run.mu > 0) cases::override_viscosity(doc, run.mu);
  if (run.background_pressure > 0) cases::override_number(doc, "physics.background_pressure", run.background_pressure);
  cases::override_number(doc, "time.dt", run.dt);
  cases::override_number(doc, "time.t_end", t_end);
  return read_scene_config(doc);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The energy-budget study (the comment atop study_main.cpp)"};
  std::filesystem::path out;
  bool quick = false;
  double t_end = 0.1;
  std::vector<std::string> names;
  app.add_option("out_dir", out, "output folder")->required();
  app.add_flag("--quick", quick, "to t = 0.02, dt0 and dt0/2 only");
  app.add_option("--model", names, "only this form (a registered model or stress_stabilised; repeatable)");
  app.add_option("--t-end", t_end, "end time")->check(sphst::cli::number_above(0));
  if (const int code = cli::parse(app, argc, argv); code >= 0) return code;
  if (quick) t_end = std::min(t_end, 0.02);

  std::vector<Form> forms;
  for (SurfaceTensionModel m : all_surface_tension_models()) {
    forms.push_back({m, false});
    if (m == SurfaceTensionModel::stress) forms.push_back({m, true});
  }
  if (!names.empty()) {
    std::vector<Form> chosen;
    for (const std::string& name : names) {
      bool found = false;
      for (const Form& f : forms)
        if (f.name() == name) chosen.push_back(f), found = true;
      if (!found) {
        std::fprintf(stderr, "energy_budget_study: --model: unknown form '%s'\n", name.c_str());
        return 2;
      }
    }
    forms = chosen;
  }
  const double dt0 = 1e-4, h = 1.5 * 0.02, p_b = 10 / h;  // the scene's dx and hdx, sigma = 1
  std::vector<double> steps = {dt0, dt0 / 2, dt0 / 4};
  if (quick) steps.pop_back();

  cases::StudyRecord record(
      out, quick ? "energy_budget_quick" : "energy_budget", argc, argv,
      {{"energy_budget_summary.csv", {"form", "mu", "background_pressure", "dt"}, "one run: form, viscosity, background pressure, step"},
       {"energy_budget_series.csv", {"label", "t"}, "one sample of one run"}});
  std::ofstream summary(out / "energy_budget_summary.csv"), series(out / "energy_budget_series.csv");
  summary << "label,form,mu,background_pressure,dt,status,t_final,steps,wall_seconds,budget0,surface0,kinetic0,"
             "max_budget_error,final_budget_error,final_dissipation\n";
  series << "label,t,kinetic,compressional,surface,dissipation\n";
  for (const Form& form : forms)
    for (double mu : {0.0, 0.05})
      for (double pb : {0.0, p_b})
        for (double dt : steps) {
          const Run run{form, mu, pb, dt};
          const SceneConfig scene = budget_scene(run, t_end);
          Simulation<2> sim(scene, make_particles<2>(scene));
          const Diagnostics d0 = sim.diagnostics();
          const double b0 = d0.energy_budget();
          double worst = 0;
          auto sample = [&](double t, const Diagnostics& d) {
            series << run.label() << ',' << t << ',' << d.kinetic_energy << ',' << d.compressional_energy << ','
                   << d.surface_energy << ',' << d.viscous_dissipation << '\n';
          };
          sample(0, d0);
          const int every = static_cast<int>(std::lround(0.002 / dt));
          const auto start = std::chrono::steady_clock::now();
          Diagnostics last = d0;
          const TimeLoop loop{.t_end = t_end, .blowup_ke_factor = scene.time.blowup_ke_factor, .fixed_dt = dt};
          const LoopEnd end = run_time_loop(sim, loop, [&](const StepReport& s) {
            last = s.diagnostics;
            if (!s.blow_up) worst = std::max(worst, std::abs(s.diagnostics.energy_budget() - b0));
            if (s.step % every == 0 || s.last()) sample(s.t, s.diagnostics);
          });
          const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          const char* status = end.blow_up ? "blown_up" : "ok";
          std::printf("%-44s %-8s t %.4f  max|dB|/B0 %.3e  final %+.3e  D/B0 %.3e  Es0/B0 %.3f  %.1f s\n", run.label().c_str(),
                      status, end.t, worst / b0, (last.energy_budget() - b0) / b0, last.viscous_dissipation / b0,
                      d0.surface_energy / b0, wall);
          std::fflush(stdout);
          summary << run.label() << ',' << form.name() << ',' << mu << ',' << pb << ',' << dt << ',' << status << ',' << end.t
                  << ',' << end.step << ',' << wall << ',' << b0 << ',' << d0.surface_energy << ',' << d0.kinetic_energy << ','
                  << worst / b0 << ',' << (last.energy_budget() - b0) / b0 << ',' << last.viscous_dissipation / b0 << '\n';
          summary.flush();
          series.flush();
        }
  record.complete();
  return 0;
}
