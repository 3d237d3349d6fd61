#pragma once
// Progress of a run on stderr: a line rewritten in place on a terminal, plain periodic lines
// otherwise (logs, CI). Shows steps, simulated time, particle-steps per second, time left.
#include <chrono>
#include <cstdio>

#include "core/types.hpp"

namespace sphst {

class ProgressReporter {
 public:
  // The run goes from (first_step, t_start), 0 or a restart's checkpoint, to t_end.
  ProgressReporter(Index first_step, Real t_start, Real t_end, Index particles, bool terminal, double interval_seconds);
  void update(Index step, Real t);  // prints when the interval has passed
  void finish(Index step, Real t);  // always prints the final state (and ends the line)

 private:
  void print(Index step, Real t, bool final_line);
  using Clock = std::chrono::steady_clock;
  Index first_step_;
  Real t_start_, t_end_;
  Index particles_;
  bool terminal_;
  double interval_;
  Clock::time_point start_ = Clock::now(), last_ = Clock::now();
};

}  // namespace sphst
