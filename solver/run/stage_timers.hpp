#pragma once
// Wall time per named stage of the step (neighbour build, density, forces, integration, ...),
// reported in summary.json.
#include <chrono>
#include <map>
#include <string>

namespace sphst {

class StageTimers {
 public:
  template <class Fn>
  void time(const char* stage, Fn&& fn) {
    const auto start = std::chrono::steady_clock::now();
    fn();
    seconds_[stage] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  // Adds the stage times of an earlier part of the same run (a restart continues them).
  void add(const std::map<std::string, double>& earlier) {
    for (const auto& [stage, seconds] : earlier) seconds_[stage] += seconds;
  }
  const std::map<std::string, double>& seconds() const { return seconds_; }

 private:
  std::map<std::string, double> seconds_;
};

}  // namespace sphst
