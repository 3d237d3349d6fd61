cmake_minimum_required(VERSION 3.25)
project(sphst VERSION 0.1.0 LANGUAGES CXX)

# sphst: verification and benchmark suite for surface-tension SPH (Morris 2000).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# -fno-math-errno lets sqrt vectorise (see shared/STYLE.md); no -ffast-math: results must be
# reproducible and IEEE (NaN detection must work).
add_compile_options(-Wall -Wextra -Wpedantic -fno-math-errno)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

# Provenance baked into the binary and written to every summary.json.
execute_process(COMMAND git rev-parse HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE SPHST_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND git status --porcelain --untracked-files=no WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE SPHST_GIT_DIRTY OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SPHST_GIT_COMMIT)
  set(SPHST_GIT_COMMIT "unknown")
endif()
if(SPHST_GIT_DIRTY)
  set(SPHST_GIT_COMMIT "${SPHST_GIT_COMMIT}-dirty")
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
set(SPHST_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}} -fno-math-errno")
configure_file(solver/core/build_info.hpp.in ${CMAKE_BINARY_DIR}/generated/sphst/build_info.hpp @ONLY)

add_subdirectory(solver)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(verification)
endif()

option(SPHST_BENCHMARKS "Build the Google Benchmark executables" ON)
if(SPHST_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
