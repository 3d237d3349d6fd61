#include "run/run_scene.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <optional>

#include "core/content_hash.hpp"
#include "io/atomic_file.hpp"
#include "io/diagnostics_csv.hpp"
#include "io/vtk_output.hpp"
#include "run/diagnostics.hpp"
#include "run/fixed_time_step.hpp"
#include "run/progress.hpp"
#include "run/blow_up.hpp"
#include "run/simulation.hpp"
#include "setup/make_particles.hpp"

namespace sphst {
namespace {

using Clock = std::chrono::steady_clock;

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error("cannot read " + path.string());
  return bytes;
}

void prepare_output_folder(const std::filesystem::path& dir, bool overwrite) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && std::filesystem::is_directory(dir, ec) && !std::filesystem::is_empty(dir, ec)) {
    if (!overwrite)
      throw std::runtime_error("output folder " + dir.string() + " exists and is not empty (pass --overwrite to replace it)");
    for (const auto& entry : std::filesystem::directory_iterator(dir)) std::filesystem::remove_all(entry.path());
  }
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw std::runtime_error("cannot create output folder " + dir.string() + (ec ? ": " + ec.message() : ""));
}

template <int Dim>
RunSummary run(const SceneConfig& scene, const SceneDocument& document, const RunOptions& options) {
  omp_set_num_threads(options.threads);
  // Everything that can fail on the input fails here, before the output folder is touched.
  Simulation<Dim> sim(scene, make_particles<Dim>(scene));
  Diagnostics diagnostics = sim.diagnostics();
  check_fixed_time_step(scene, sim.time_step_limits(diagnostics.max_speed));

  prepare_output_folder(options.out_dir, options.overwrite);
  RunSummary summary;
  // The output folder is self-contained: scene.toml (the scene as run, after --set) and a copy
  // of the particle file that it names, so `sphst run DIR/scene.toml` repeats the run.
  SceneDocument as_run = document;
  if (scene.particle_file) {
    const std::string name = "input_particles.csv";
    const std::string bytes = read_file(*scene.particle_file);
    write_file_atomically(options.out_dir / name, bytes);
    as_run.apply_override("particles.file='" + name + "'");
    summary.particle_file_hash = content_hash(bytes);
  }
  write_file_atomically(options.out_dir / "scene.toml", as_run.to_toml());
  summary.particles = sim.particles().owned;
  summary.threads = options.threads;
  summary.scene_file = scene.file.string();
  summary.scene_hash = as_run.content_hash();
  if (scene.initial_velocity.type == InitialVelocityConfig::Type::random)
    summary.seeds.push_back(scene.initial_velocity.seed);

  DiagnosticsCsv diagnostics_csv(options.out_dir / "diagnostics.csv");
  PvdSeries pvd(options.out_dir);
  ProgressReporter progress(scene.t_end, summary.particles, options.terminal, options.progress_interval);
  const auto start = Clock::now();

  Index step = 0;
  Real t = 0;
  auto write_particles = [&] {
    sim.timers().time("output", [&] { pvd.add(t, write_particles_vtp(options.out_dir, step, t, sim.particles())); });
  };
  auto next_time_step = [&] {
    return scene.dt ? *scene.dt : smallest_limit(sim.time_step_limits(diagnostics.max_speed)).dt;
  };
  const Real initial_ke = diagnostics.kinetic_energy;
  const Real c_max = sim.model().max_sound_speed();
  Real dt = next_time_step();
  diagnostics_csv.append(step, t, dt, diagnostics);
  write_particles();

  const Real t_stop = scene.t_end * (1 - 1e-12);  // t accumulates round-off
  while (t < t_stop) {
    dt = std::min(next_time_step(), scene.t_end - t);
    sim.step(dt);
    t += dt;
    ++step;
    sim.timers().time("diagnostics", [&] { diagnostics = sim.diagnostics(); });
    if (const auto bad = blow_up_reason(diagnostics, initial_ke, scene.time.blowup_ke_factor, c_max)) {
      summary.blow_up = BlowUp{step, t, bad->first, bad->second};
      break;
    }
    const bool last = !(t < t_stop);
    if (step % scene.diagnostics_every == 0 || last) diagnostics_csv.append(step, t, dt, diagnostics);
    if (step % scene.output_every == 0 || last) {
      write_particles();
      diagnostics_csv.flush();
    }
    progress.update(step, t);
  }
  diagnostics_csv.flush();
  progress.finish(step, t);

  summary.steps = step;
  summary.t_end = t;
  summary.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  summary.particle_steps_per_second =
      summary.wall_seconds > 0 ? static_cast<double>(step) * static_cast<double>(summary.particles) / summary.wall_seconds : 0;
  summary.stage_seconds = sim.timers().seconds();
  write_run_summary(options.out_dir, summary);
  return summary;
}

}  // namespace

RunSummary run_scene(const SceneConfig& scene, const SceneDocument& document, const RunOptions& options) {
  return scene.dim == 2 ? run<2>(scene, document, options) : run<3>(scene, document, options);
}

}  // namespace sphst
