#include "run/run_scene.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>

#include "core/content_hash.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/diagnostics_csv.hpp"
#include "io/vtk_output.hpp"
#include "run/diagnostics.hpp"
#include "run/fixed_time_step.hpp"
#include "run/interrupt.hpp"
#include "run/output_folder.hpp"
#include "run/progress.hpp"
#include "run/simulation.hpp"
#include "run/time_loop.hpp"
#include "setup/make_particles.hpp"

namespace sphst {
namespace {

using Clock = std::chrono::steady_clock;
constexpr const char* copied_particle_file = "input_particles.csv";

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error("cannot read " + path.string());
  return bytes;
}

// The scene as the output folder records it: its particle file renamed to the copy beside it.
SceneDocument scene_as_run(const SceneConfig& scene, const SceneDocument& document) {
  SceneDocument as_run = document;
  if (scene.particle_file) as_run.apply_override(std::string("particles.file='") + copied_particle_file + "'");
  return as_run;
}

// A restart's checkpoint, checked against the scene and the output folder before anything is
// touched: a run continues only from its own checkpoint, in its own folder.
CheckpointFile open_restart(const std::filesystem::path& file, const SceneConfig& scene, const std::string& scene_hash,
                            const std::filesystem::path& out_dir) {
  CheckpointFile checkpoint(file, scene.dim);
  if (checkpoint.cursor().scene_hash != scene_hash)
    throw CheckpointError(file, "written by a run of another scene (scene hash " + checkpoint.cursor().scene_hash +
                                    ", this scene as run " + scene_hash + "); restart with the scene.toml beside it");
  std::error_code ec;
  if (!std::filesystem::equivalent(out_dir, std::filesystem::absolute(file).parent_path(), ec))
    throw CheckpointError(file, "a restart continues the run in the checkpoint's own folder, not in " + out_dir.string());
  return checkpoint;
}

// The point arrays of the scene's [output] fields at the simulation's current state (views of its
// arrays; the scratch arrays hold those that are computed: reliable, volume, the surface-tension acceleration).
template <int Dim>
ExtraPointArrays<Dim> output_arrays(const SceneConfig& scene, const Simulation<Dim>& sim,
                                    std::array<std::vector<Real>, 2>& scratch, std::vector<Vec<Dim>>& vector_scratch) {
  ExtraPointArrays<Dim> extra;
  const Particles<Dim>& p = sim.particles();
  const Rates<Dim>& r = sim.rates();
  const auto n = static_cast<std::size_t>(p.owned);
  const auto owned = [n](const auto& values) { return std::span(values.data(), n); };
  for (const OutputField field : scene.output_fields) {
    switch (field) {
      case OutputField::color_smoothed: extra.scalars.emplace_back("color_smoothed", owned(r.interface.color_smoothed)); break;
      case OutputField::normal: extra.vectors.emplace_back("normal", owned(r.interface.normal)); break;
      case OutputField::curvature: extra.scalars.emplace_back("curvature", owned(r.interface.kappa)); break;
      case OutputField::reliable:
        scratch[0].assign(r.interface.reliable.begin(), r.interface.reliable.begin() + static_cast<std::ptrdiff_t>(n));
        extra.scalars.emplace_back("reliable", scratch[0]);
        break;
      case OutputField::volume:
        scratch[1].resize(n);
        for (std::size_t a = 0; a < n; ++a) scratch[1][a] = p.mass[a] / p.density[a];
        extra.scalars.emplace_back("volume", scratch[1]);
        break;
      case OutputField::p_star: extra.scalars.emplace_back("p_star", owned(r.force_pressure)); break;
      case OutputField::surface_tension_acceleration:
        vector_scratch.resize(n);
        sim.model().surface_tension_acceleration(p, sim.neighbours(), r, vector_scratch);
        extra.vectors.emplace_back("surface_tension_acceleration", vector_scratch);
        break;
      case OutputField::acceleration: extra.vectors.emplace_back("acceleration", owned(r.acceleration)); break;
    }
  }
  return extra;
}

template <int Dim>
Simulation<Dim> make_simulation(const SceneConfig& scene, const std::optional<CheckpointFile>& checkpoint) {
  if (!checkpoint) return Simulation<Dim>(scene, make_particles<Dim>(scene));
  return Simulation<Dim>(scene, checkpoint->particles(), checkpoint->walls(),
                         [&](Particles<Dim>& particles, Rates<Dim>& rates) { checkpoint->read_arrays(particles, rates); });
}

template <int Dim>
RunSummary run(const SceneConfig& scene, const SceneDocument& document, const RunOptions& options) {
  omp_set_num_threads(options.threads);
  RunSummary summary;
  const SceneDocument as_run = scene_as_run(scene, document);
  summary.scene_hash = as_run.content_hash();
  // Everything that can fail on the input fails here, before the output folder is touched.
  std::optional<CheckpointFile> checkpoint;
  if (options.restart) checkpoint.emplace(open_restart(*options.restart, scene, summary.scene_hash, options.out_dir));
  Simulation<Dim> sim = make_simulation<Dim>(scene, checkpoint);
  Diagnostics diagnostics = sim.diagnostics();
  if (!checkpoint) check_fixed_time_step(scene, sim.time_step_limits(diagnostics.max_speed));
  const std::string particle_bytes = scene.particle_file ? read_file(*scene.particle_file) : std::string();

  RunCursor cursor;
  if (checkpoint) {
    cursor = checkpoint->cursor();
    summary.restarted_from = checkpoint->file().filename().string();
    const int removed = rewind_output_folder(options.out_dir, cursor);
    std::cerr << "sphst: restarting at step " << cursor.step << " (t = " << cursor.t << ") in " << options.out_dir.string()
              << "; removed " << removed << " files written after it\n";
  } else {
    cursor.initial_kinetic_energy = diagnostics.kinetic_energy;
    cursor.scene_hash = summary.scene_hash;
    prepare_output_folder(options.out_dir, options.overwrite);
    // The output folder is self-contained: scene.toml (the scene as run, after --set) and a
    // copy of the particle file that it names, so `sphst run DIR/scene.toml` repeats the run.
    if (scene.particle_file) write_file_atomically(options.out_dir / copied_particle_file, particle_bytes);
    write_file_atomically(options.out_dir / "scene.toml", as_run.to_toml());
  }
  if (scene.particle_file) summary.particle_file_hash = content_hash(particle_bytes);
  summary.particles = sim.particles().owned;
  summary.threads = options.threads;
  summary.scene_file = scene.file.string();
  if (scene.initial_velocity.type == InitialVelocityConfig::Type::random)
    summary.seeds.push_back(scene.initial_velocity.seed);

  const auto start = Clock::now();
  Index step = cursor.step;
  Real t = cursor.t;
  const auto wall_seconds = [&] { return cursor.wall_seconds + std::chrono::duration<double>(Clock::now() - start).count(); };
  const auto finish_summary = [&] {
    summary.steps = step;
    summary.t_end = t;
    summary.wall_seconds = wall_seconds();
    summary.particle_steps_per_second =
        summary.wall_seconds > 0 ? static_cast<double>(step) * static_cast<double>(summary.particles) / summary.wall_seconds : 0;
    summary.stage_seconds = sim.timers().seconds();
    summary.neighbour_list_builds = cursor.neighbour_list_builds + sim.neighbour_builds();
  };
  try {
    sim.timers().add(cursor.stage_seconds);
    DiagnosticsCsv diagnostics_csv = checkpoint ? DiagnosticsCsv(options.out_dir / "diagnostics.csv", cursor.diagnostics_bytes)
                                                : DiagnosticsCsv(options.out_dir / "diagnostics.csv");
    const bool walls = sim.particles().walls > 0;
    PvdSeries pvd = checkpoint ? PvdSeries(options.out_dir, walls, cursor.particle_files) : PvdSeries(options.out_dir, walls);
    ProgressReporter progress(step, t, scene.t_end, summary.particles, options.terminal, options.progress_interval);

    std::array<std::vector<Real>, 2> output_scratch;
    std::vector<Vec<Dim>> output_vector_scratch;
    auto write_particles = [&] {
      sim.timers().time("output", [&] {
        pvd.add(t, write_particles_vtp(options.out_dir, step, t, sim.particles(), sim.domain(),
                                       output_arrays(scene, sim, output_scratch, output_vector_scratch)));
      });
    };
    auto write_checkpoint_now = [&] {
      diagnostics_csv.flush();
      const RunCursor now{step, t, cursor.initial_kinetic_energy, wall_seconds(), sim.timers().seconds(),
                          cursor.neighbour_list_builds + sim.neighbour_builds(), cursor.scene_hash,
                          diagnostics_csv.bytes(), pvd.entries()};
      const std::filesystem::path name = checkpoint_file_name(step);
      sim.timers().time("checkpoint", [&] { write_checkpoint(options.out_dir / name, now, sim.particles(), sim.rates()); });
      summary.last_checkpoint = name.string();
    };
    if (!checkpoint) {
      diagnostics_csv.append(step, t, time_step(sim, scene.dt, diagnostics.max_speed), diagnostics);
      write_particles();
      diagnostics_csv.flush();
    }

    const StopOnSignal stop;
    const TimeLoop loop{.t_end = scene.t_end,
                        .blowup_ke_factor = scene.time.blowup_ke_factor,
                        .fixed_dt = scene.dt,
                        .start_step = cursor.step,
                        .start_t = cursor.t,
                        .initial_kinetic_energy = cursor.initial_kinetic_energy};
    const LoopEnd end = run_time_loop(sim, loop, [&](const StepReport& s) {
      step = s.step;
      t = s.t;
      if (s.blow_up) return LoopControl::stop;  // no output of a blown-up state
      const int signal = stop.signal();
      const bool final = s.at_end || signal != 0;  // the last step, or the one a signal ends
      if (step % scene.diagnostics_every == 0 || final) diagnostics_csv.append(step, t, s.dt, s.diagnostics);
      if (step % scene.output_every == 0 || final) {
        write_particles();
        diagnostics_csv.flush();
      }
      const bool checkpoint_step = scene.checkpoint_every > 0 && (step % scene.checkpoint_every == 0 || final);
      if (checkpoint_step || signal != 0) write_checkpoint_now();
      if (signal != 0) {
        summary.interrupted_by = signal_name(signal);
        return LoopControl::stop;
      }
      progress.update(step, t);
      return LoopControl::go_on;
    });
    summary.blow_up = end.blow_up;
    diagnostics_csv.flush();
    progress.finish(step, t);
  } catch (const std::exception& error) {
    // An output write failed: the files already written stay whole; summary.json says why.
    summary.error = error.what();
    finish_summary();
    try {
      write_run_summary(options.out_dir, summary);
    } catch (const std::exception&) {
      // the folder takes no more writes: the message on stderr is the record
    }
    throw;
  }
  finish_summary();
  write_run_summary(options.out_dir, summary);
  return summary;
}

}  // namespace

RunSummary run_scene(const SceneConfig& scene, const SceneDocument& document, const RunOptions& options) {
  return scene.dim == 2 ? run<2>(scene, document, options) : run<3>(scene, document, options);
}

}  // namespace sphst
