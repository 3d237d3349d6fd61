#include "run/run_scene.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>

#include "core/content_hash.hpp"
#include "io/atomic_file.hpp"
#include "io/diagnostics_csv.hpp"
#include "io/vtk_output.hpp"
#include "kernels/kernel.hpp"
#include "neighbours/cell_grid.hpp"
#include "run/diagnostics.hpp"
#include "run/progress.hpp"
#include "run/time_step.hpp"
#include "setup/make_particles.hpp"

namespace sphst {
namespace {

using Clock = std::chrono::steady_clock;

// Accumulates wall time per named stage of the step.
class StageTimers {
 public:
  template <class Fn>
  void time(const char* stage, Fn&& fn) {
    const auto start = Clock::now();
    fn();
    seconds_[stage] += std::chrono::duration<double>(Clock::now() - start).count();
  }
  const std::map<std::string, double>& seconds() const { return seconds_; }

 private:
  std::map<std::string, double> seconds_;
};

template <int Dim>
Domain<Dim> make_domain(const SceneConfig& scene) {
  Domain<Dim> d;
  for (int k = 0; k < Dim; ++k) {
    d.min[k] = scene.domain_min[k];
    d.max[k] = scene.domain_max[k];
    d.periodic[k] = scene.periodic[k];
  }
  return d;
}

template <int Dim>
class Simulation {
 public:
  Simulation(const SceneConfig& scene, Particles<Dim> particles)
      : scene_(scene),
        domain_(make_domain<Dim>(scene)),
        grid_(domain_, with_kernel<Dim>(scene.kernel, scene.h(), [](const auto& kernel) { return kernel.support(); })),
        particles_(std::move(particles)) {
    for (const PhaseConfig& phase : scene.phases) c_max_ = std::max(c_max_, phase.c);
    sort_by_cell();
  }

  const Particles<Dim>& particles() const { return particles_; }
  StageTimers& timers() { return timers_; }

  Real time_step(Real max_speed) const {
    return scene_.dt ? *scene_.dt : sound_time_step_limit(scene_.h(), c_max_, max_speed);
  }

  // One step of free motion (x += v dt); the flow physics of later issues plugs in here.
  void advance(Real dt) {
    timers_.time("integration", [&] {
#pragma omp parallel for schedule(static)
      for (Index i = 0; i < particles_.owned; ++i) {
        auto& x = particles_.position[static_cast<std::size_t>(i)];
        x = domain_.wrap(x + dt * particles_.velocity[static_cast<std::size_t>(i)]);
      }
    });
    sort_by_cell();
  }

 private:
  void sort_by_cell() {
    timers_.time("neighbour_build", [&] { reorder_.apply(particles_, grid_.build(particles_.position)); });
  }

  const SceneConfig& scene_;
  Domain<Dim> domain_;
  CellGrid<Dim> grid_;
  Particles<Dim> particles_;
  ParticleReorderer<Dim> reorder_;
  StageTimers timers_;
  Real c_max_ = 0;
};

// A run never mixes its files with an earlier run's: a non-empty folder is refused unless
// overwrite is set, in which case its contents are removed first.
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
  Simulation<Dim> sim(scene, make_particles<Dim>(scene));  // may throw SceneError: nothing written yet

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
  Diagnostics diagnostics = compute_diagnostics(sim.particles());
  auto write_particles = [&] {
    sim.timers().time("output", [&] { pvd.add(t, write_particles_vtp(options.out_dir, step, t, sim.particles())); });
  };
  Real dt = sim.time_step(diagnostics.max_speed);
  diagnostics_csv.append(step, t, dt, diagnostics);
  write_particles();

  const Real t_stop = scene.t_end * (1 - 1e-12);  // t accumulates round-off
  while (t < t_stop) {
    dt = std::min(sim.time_step(diagnostics.max_speed), scene.t_end - t);
    sim.advance(dt);
    t += dt;
    ++step;
    sim.timers().time("diagnostics", [&] { diagnostics = compute_diagnostics(sim.particles()); });
    if (diagnostics.first_non_finite) {
      summary.blow_up = BlowUp{step, t, *diagnostics.first_non_finite, "non-finite position, velocity, density or pressure"};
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
