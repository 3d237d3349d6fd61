# Google Benchmark executables: speed is measured here, never asserted in tests. The whole-step
# and per-stage benchmarks and the kernels are also built in single precision (bench_*_f32,
# SPHST_FLOAT). Each links main.cpp, which adds this build's provenance to the JSON context.
find_package(benchmark REQUIRED)
file(GLOB SPHST_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
set(SPHST_BENCH_IN_FLOAT bench_static_interface bench_stages bench_kernels)
foreach(source ${SPHST_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  foreach(precision IN LISTS SPHST_PRECISIONS)
    sphst_precision_suffix(${precision} suffix)
    if(suffix STREQUAL "" OR name IN_LIST SPHST_BENCH_IN_FLOAT)
      add_executable(${name}${suffix} ${source} main.cpp)
      target_link_libraries(${name}${suffix} PRIVATE sphst_core${suffix} benchmark::benchmark)
      target_compile_definitions(${name}${suffix} PRIVATE SPHST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    endif()
  endforeach()
endforeach()
