# Google Benchmark executables: speed is measured here, never asserted in tests. The whole-step
# and per-stage benchmarks and the kernels are also built in single precision (bench_*_f32,
# SPHST_FLOAT). Each links main.cpp, which adds this build's provenance to the JSON context.
find_package(benchmark REQUIRED)
file(GLOB SPHST_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
set(SPHST_BENCH_IN_FLOAT bench_static_interface bench_stages bench_kernels)

# The smoke test of each executable, benchmarks.NAME (label "unit", as verification's fast tests):
# its one-thread benchmarks below, each timed for 0.01 s (Google Benchmark 1.7 takes seconds
# without a unit), passing when it exits 0 (main.cpp fails a filter that matches nothing); about a
# second each. The --benchmark_filter of each:
set(SPHST_BENCH_SMOKE_bench_kernels ".")
set(SPHST_BENCH_SMOKE_bench_neighbours "/1/")
set(SPHST_BENCH_SMOKE_bench_stages "BM_Stage<2>/2/0/1/0/")  # every instance first runs 100 steps
set(SPHST_BENCH_SMOKE_bench_static_interface "BM_TargetStep/[01]/1/")
set(SPHST_BENCH_SMOKE_bench_step "/1/")
set(SPHST_BENCH_SMOKE_bench_sphere_3d "BM_StaticSphere/0/1/1/")  # 27 000 particles: CSF, reused list, 1 thread

foreach(source ${SPHST_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  if(NOT DEFINED SPHST_BENCH_SMOKE_${name})
    message(FATAL_ERROR "benchmarks/${name}.cpp: set SPHST_BENCH_SMOKE_${name}, its smoke test's filter")
  endif()
  foreach(precision IN LISTS SPHST_PRECISIONS)
    sphst_precision_suffix(${precision} suffix)
    if(suffix STREQUAL "" OR name IN_LIST SPHST_BENCH_IN_FLOAT)
      add_executable(${name}${suffix} ${source} main.cpp)
      target_link_libraries(${name}${suffix} PRIVATE sphst_core${suffix} benchmark::benchmark)
      target_compile_definitions(${name}${suffix} PRIVATE SPHST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
      add_test(NAME benchmarks.${name}${suffix} COMMAND ${name}${suffix} --benchmark_filter=${SPHST_BENCH_SMOKE_${name}}
                                                        --benchmark_min_time=0.01)
      set_tests_properties(benchmarks.${name}${suffix} PROPERTIES LABELS unit)
    endif()
  endforeach()
endforeach()
