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

# -fno-math-errno lets sqrt vectorise (without it a sqrt may set errno, which blocks vectorising); no -ffast-math: results must be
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
include(cmake/sanitizers.cmake)

# Provenance baked into the binary and written to every summary.json (cmake/build_info.cmake).
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
set(SPHST_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}} -fno-math-errno")
set(SPHST_BUILD_INFO ${PROJECT_BINARY_DIR}/generated/sphst/build_info.hpp)
set(SPHST_GIT_COMMIT "@SPHST_GIT_COMMIT@")  # left for the build-time step to fill
configure_file(solver/core/build_info.hpp.in ${PROJECT_BINARY_DIR}/build_info.hpp.in @ONLY)
add_custom_target(sphst_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DINPUT=${PROJECT_BINARY_DIR}/build_info.hpp.in
          -DOUTPUT=${SPHST_BUILD_INFO} -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${SPHST_BUILD_INFO}
  COMMENT "Recording the git commit of this build")

# The precisions the solver is built in; a target's name carries the suffix of its precision.
option(SPHST_FLOAT "Also build the single-precision core and programs (*_f32)" ON)
set(SPHST_PRECISIONS double)
if(SPHST_FLOAT)
  list(APPEND SPHST_PRECISIONS float)
endif()
function(sphst_precision_suffix precision out)  # "" for double, "_f32" for float
  if(precision STREQUAL "float")
    set(${out} "_f32" PARENT_SCOPE)
  else()
    set(${out} "" PARENT_SCOPE)
  endif()
endfunction()
add_subdirectory(solver)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(verification)
  add_subdirectory(reports)
endif()

option(SPHST_BENCHMARKS "Build the Google Benchmark executables" ON)
if(SPHST_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
