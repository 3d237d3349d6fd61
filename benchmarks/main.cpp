// The main of every benchmark executable (benchmarks/CMakeLists.txt links it into each, so a
// bench_*.cpp has no BENCHMARK_MAIN): Google Benchmark's own main, with this build's provenance
// (build_info.hpp, the same as every summary.json carries) added to the JSON "context". Google
// Benchmark's own "library_build_type" there describes how the library was compiled, not sphst.
#include <benchmark/benchmark.h>

#include <cstddef>

#include "core/types.hpp"
#include "sphst/build_info.hpp"

int main(int argc, char** argv) {
  benchmark::AddCustomContext("sphst_git_commit", sphst::build_info::git_commit);
  benchmark::AddCustomContext("sphst_compiler", sphst::build_info::compiler);
  benchmark::AddCustomContext("sphst_cxx_flags", sphst::build_info::cxx_flags);
  benchmark::AddCustomContext("sphst_build_type", sphst::build_info::build_type);
  benchmark::AddCustomContext("sphst_real", sphst::real_name());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  // Unlike BENCHMARK_MAIN, a filter that matches no benchmark fails (the smoke tests rely on it).
  const std::size_t matched = benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return matched > 0 ? 0 : 1;
}
