#include "run/progress.hpp"

#include <algorithm>

namespace sphst {

ProgressReporter::ProgressReporter(Index first_step, Real t_start, Real t_end, Index particles, bool terminal,
                                   double interval_seconds)
    : first_step_(first_step),
      t_start_(t_start),
      t_end_(t_end), particles_(particles), terminal_(terminal), interval_(interval_seconds) {}

void ProgressReporter::update(Index step, Real t) {
  if (std::chrono::duration<double>(Clock::now() - last_).count() >= interval_) print(step, t, false);
}

void ProgressReporter::finish(Index step, Real t) { print(step, t, true); }

void ProgressReporter::print(Index step, Real t, bool final_line) {
  last_ = Clock::now();
  const double elapsed = std::chrono::duration<double>(last_ - start_).count();
  const double rate =
      elapsed > 0 ? static_cast<double>(step - first_step_) * static_cast<double>(particles_) / elapsed : 0.0;
  const double fraction = t_end_ > 0 ? std::clamp<double>(t / t_end_, 0.0, 1.0) : 1.0;
  const double done = t_end_ > t_start_ ? std::clamp<double>((t - t_start_) / (t_end_ - t_start_), 0.0, 1.0) : 1.0;
  const double left = done > 0 ? elapsed * (1 - done) / done : 0.0;
  std::fprintf(stderr, "%sstep %8lld  t = %.5g / %.5g (%5.1f %%)  %.3g particle-steps/s  %.0f s left%s",
               terminal_ ? "\r" : "", static_cast<long long>(step), t, t_end_, 100 * fraction, rate, left,
               terminal_ && !final_line ? "   " : "\n");
  std::fflush(stderr);
}

}  // namespace sphst
