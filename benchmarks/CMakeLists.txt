# Google Benchmark executables: speed is measured here, never asserted in tests.
find_package(benchmark REQUIRED)
file(GLOB SPHST_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${SPHST_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE sphst_core benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE SPHST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()
