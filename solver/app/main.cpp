// The sphst program: `sphst run SCENE.toml --out DIR [--set key=value ...] [--threads N]
// [--overwrite] [--restart DIR/checkpoint_NNNNNN.ckpt]`, `sphst geometry ...` (app/geometry_command.hpp),
// `sphst models` (app/models_command.hpp), `sphst fingerprint` (app/fingerprint_command.hpp), `sphst analyse DIR` (app/analyse_command.hpp), `sphst --version`; the exit codes: app/cli.hpp.
#include <omp.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "app/analyse_command.hpp"
#include "app/cli.hpp"
#include "app/fingerprint_command.hpp"
#include "app/geometry_command.hpp"
#include "app/models_command.hpp"
#include "io/checkpoint.hpp"
#include "run/run_scene.hpp"
#include "scene/scene_config.hpp"
#include "scene/scene_document.hpp"
#include "sphst/build_info.hpp"

namespace {

int default_threads() {
  if (const char* env = std::getenv("OMP_NUM_THREADS"); env && std::atoi(env) > 0) return std::atoi(env);
  return omp_get_num_procs();
}

}  // namespace

int main(int argc, char** argv) {
  namespace cli = sphst::cli;
  CLI::App app{"sphst: verification and benchmark suite for surface-tension SPH"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("sphst ") + sphst::build_info::version + " (commit " +
                                        sphst::build_info::git_commit + ", " + sphst::build_info::build_type + ")");
  const std::string footer = std::string("Example: sphst run verification/cases/static_interface/static_flat_interface.toml --out out/flat "
                                         "--set time.t_end=0.1\n") + cli::exit_codes + "\n";
  app.footer(footer);

  CLI::App* run = app.add_subcommand("run", "run a scene and write its output folder");
  std::string scene_path, out_dir, restart;
  std::vector<std::string> overrides;
  int threads = default_threads();
  bool overwrite = false;
  run->add_option("scene", scene_path, "scene file (TOML)")->required()->check(CLI::ExistingFile);
  CLI::Option* out = run->add_option("--out", out_dir, "output folder (with --restart: the checkpoint's folder)");
  run->add_option("--set", overrides, "override a scene key, value in TOML syntax (e.g. discretization.hdx=1.5)");
  run->add_option("--threads", threads, "OpenMP threads (default: OMP_NUM_THREADS or all cores)")
      ->check(cli::thread_count());
  CLI::Option* replace = run->add_flag("--overwrite", overwrite, "replace the contents of a non-empty output folder");
  CLI::Option* resume = run->add_option("--restart", restart, "continue the run from this checkpoint, in its folder")
                            ->check(CLI::ExistingFile)
                            ->excludes(replace);
  run->footer(footer);
  run->callback([&] {
    if (out->count() == 0 && resume->count() == 0) throw CLI::RequiredError("--out");
  });

  sphst::add_geometry_command(app);
  sphst::add_models_command(app);
  sphst::add_fingerprint_command(app);
  sphst::add_analyse_command(app);

  if (const int code = cli::parse(app, argc, argv); code >= 0) return code;

  // A file-size limit (RLIMIT_FSIZE) then fails the write with an error instead of killing us.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    sphst::SceneDocument document = sphst::SceneDocument::load(scene_path);
    for (const std::string& assignment : overrides) document.apply_override(assignment);
    const sphst::SceneConfig scene = sphst::read_scene_config(document);
    sphst::RunOptions options;
    if (!restart.empty()) {
      options.restart = restart;
      if (out_dir.empty()) out_dir = std::filesystem::absolute(restart).parent_path().string();
    }
    options.out_dir = out_dir;
    options.threads = threads;
    options.overwrite = overwrite;
    options.terminal = isatty(fileno(stderr)) != 0;
    const sphst::RunSummary summary = sphst::run_scene(scene, document, options);
    if (summary.blow_up) {
      std::cerr << "sphst: run blew up at step " << summary.blow_up->step << " (t = " << summary.blow_up->time
                << "), particle " << summary.blow_up->particle << ": " << summary.blow_up->reason
                << "; output up to the previous output step is intact in " << out_dir << "\n";
      return cli::exit_blow_up;
    }
    if (!summary.interrupted_by.empty()) {
      std::cerr << "sphst: " << summary.interrupted_by << ": stopped at step " << summary.steps << " (t = " << summary.t_end
                << "); continue with --restart " << out_dir << "/" << summary.last_checkpoint << "\n";
      return 128 + (summary.interrupted_by == "SIGTERM" ? SIGTERM : SIGINT);
    }
    std::cerr << "sphst: " << summary.steps << " steps, " << summary.particles << " particles, "
              << summary.wall_seconds << " s; output in " << out_dir << "\n";
    return cli::exit_ok;
  } catch (const sphst::SceneError& e) {
    std::cerr << "sphst: error in scene: " << e.what() << "\n";
    return cli::exit_usage;
  } catch (const sphst::CheckpointError& e) {
    std::cerr << "sphst: error in checkpoint: " << e.what() << "\n";
    return cli::exit_usage;
  } catch (const std::exception& e) {
    std::cerr << "sphst: error: " << e.what() << "\n";
    return cli::exit_error;
  }
}
