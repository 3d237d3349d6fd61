#include "app/fingerprint_command.hpp"

#include <omp.h>

#include <cstdio>
#include <memory>

#include "app/cli.hpp"
#include "run/physics_fingerprint.hpp"

namespace sphst {

void add_fingerprint_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "fingerprint", "run the fixed short runs of every model, kernel and form and print the build's physics fingerprint "
                     "(its last line): stored results made by a build with another fingerprint are stale");
  auto threads = std::make_shared<int>(1);
  command->add_option("--threads", *threads, "OpenMP threads (the fingerprint is the same for any count)")
      ->check(cli::thread_count());
  command->callback([threads] {
    omp_set_num_threads(*threads);
    const PhysicsFingerprint fingerprint = physics_fingerprint();
    for (const FingerprintRun& run : fingerprint.runs)
      std::printf("%-34s %6lld particles %3lld steps  t %.6e  %s\n", run.name.c_str(), static_cast<long long>(run.particles),
                  static_cast<long long>(run.steps), static_cast<double>(run.t), run.hash.c_str());
    std::printf("%s\n", fingerprint.hash.c_str());
    throw CLI::RuntimeError(cli::exit_ok);
  });
}

}  // namespace sphst
