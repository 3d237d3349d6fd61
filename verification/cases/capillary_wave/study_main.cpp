// The capillary wave against Prosperetti (1981) over models and resolutions (docs/formulation.md §6.6):
//   capillary_wave_study OUT_DIR [--quick] [--model NAME] [--resolution N] [--t-end T]
// Every registered surface-tension model at 32, 64 and 128 particles per wavelength, the scene's
// t_end (2, about 3.5 inviscid periods); --quick: 32 per wavelength only. --model, --resolution:
// only that model, resolution; --t-end: instead of the scene's. Writes OUT_DIR/
// capillary_wave_summary.csv (one row per run: the rms of (a - a_ref) / a0 over the samples, the
// first trough's time and depth and the reference's, the t = 0 measure against a0, the initial
// time-step limits), OUT_DIR/capillary_wave_series.csv (a(t), KE, max speed) and
// OUT_DIR/provenance.json (reports/SCHEMA.md). verification/cases/capillary_wave/section.py makes the section.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "capillary_wave_case.hpp"
#include "case_scene.hpp"
#include "study_command_line.hpp"
#include "study_record.hpp"
#include "surface_tension/surface_tension.hpp"

using namespace sphst;
using namespace sphst::capillary_wave;

namespace {

std::string optional_number(std::optional<double> v) { return v ? std::to_string(*v) : ""; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The capillary wave against Prosperetti (1981) (the comment atop study_main.cpp)"};
  std::filesystem::path out;
  bool quick = false;
  std::vector<int> resolutions = {32, 64, 128};
  std::optional<double> t_end;
  std::vector<std::string> model_names;
  app.add_option("out_dir", out, "output folder")->required();
  app.add_flag("--quick", quick, "32 particles per wavelength only");
  app.add_option("--model", model_names, "only this surface-tension model (repeatable)")->check(cases::model_name());
  app.add_option_function<int>("--resolution", [&](int n) { resolutions = {n}; }, "only this many particles per wavelength")
      ->check(sphst::cli::whole_number_at_least(1, "particles per wavelength"));
  app.add_option("--t-end", t_end, "instead of the scene's end time")->check(sphst::cli::number_above(0));
  if (const int code = cli::parse(app, argc, argv); code >= 0) return code;
  const std::vector<SurfaceTensionModel> models = cases::models_named(model_names);
  if (quick) resolutions.resize(1);
  cases::StudyRecord record(out, quick ? "capillary_wave_quick" : "capillary_wave", argc, argv,
                            {{"capillary_wave_summary.csv", {"model", "kernel", "hdx", "resolution", "t_end"},
                              "one run: model, kernel, hdx, particles per wavelength, end time"},
                             {"capillary_wave_series.csv", {"label", "t"}, "one sample of one run"}});
  std::ofstream summary(out / "capillary_wave_summary.csv"), series(out / "capillary_wave_series.csv");
  summary << "label,model,kernel,hdx,resolution,t_end,dx,sigma,nu,a0,status,t_final,steps,particles,wall_seconds,"
             "dt_sound,dt_viscous,dt_capillary,amplitude_t0_error,rms_error,trough_time,trough_time_ref,"
             "trough_amplitude,trough_amplitude_ref,rms_doubled_sigma\n";
  series << "label,t,amplitude,kinetic_energy,max_speed\n";
  const ProsperettiTable table(ProsperettiTable::default_file());
  std::vector<double> table_t, table_a;
  for (double t = 0; t <= table.t_end(); t += 1e-3) table_t.push_back(t), table_a.push_back(table.amplitude(t));
  const auto trough_ref = first_minimum(table_t, table_a);
  for (SurfaceTensionModel model : models)
    for (int n : resolutions) {
      CapillaryWaveConfig c;
      c.model = model;
      c.resolution = n;
      c.t_end = t_end;
      c.record_every = std::max(1, n / 4);
      const CapillaryWaveResult r = run_capillary_wave(c);
      std::vector<double> t, a;
      for (const WaveSample& s : r.samples) t.push_back(s.t), a.push_back(s.amplitude / r.a0);
      const auto trough = first_minimum(t, a);
      const double rms = rms_amplitude_error(r, table), t0_error = a.front() - 1;
      std::printf("%-44s %-8s t %.3f  a(0)/a0-1 %+.2e  rms %.4f  trough %s (ref %.4f)  %ld steps  %.0f s\n",
                  c.label().c_str(), r.blown_up ? "BLOWN_UP" : "ok", t.back(), t0_error, rms,
                  trough ? (std::to_string(trough->t) + " " + std::to_string(trough->value)).c_str() : "-",
                  trough_ref ? trough_ref->t : 0.0, r.steps, r.wall_seconds);
      std::fflush(stdout);
      summary << c.label() << ',' << surface_tension_model<2>(model).name << ',' << kernel_name(c.kernel) << ',' << c.hdx
              << ',' << n << ',' << r.t_end << ',' << r.dx << ',' << r.sigma << ',' << r.nu << ',' << r.a0 << ','
              << (r.blown_up ? "blown_up" : "ok") << ',' << t.back() << ',' << r.steps << ',' << r.particles << ','
              << r.wall_seconds << ',' << r.initial_limits[0].dt << ',' << r.initial_limits[2].dt << ','
              << r.initial_limits[3].dt << ',' << t0_error << ',' << rms << ','
              << optional_number(trough ? std::optional(trough->t) : std::nullopt) << ','
              << optional_number(trough_ref ? std::optional(trough_ref->t) : std::nullopt) << ','
              << optional_number(trough ? std::optional(trough->value) : std::nullopt) << ','
              << optional_number(trough_ref ? std::optional(trough_ref->value) : std::nullopt) << ','
              << rms_doubled_sigma_difference(r, table) << '\n';
      for (const WaveSample& s : r.samples)
        series << c.label() << ',' << s.t << ',' << s.amplitude << ',' << s.kinetic_energy << ',' << s.max_speed << '\n';
      summary.flush();
      series.flush();
    }
  record.complete();
  return 0;
}
