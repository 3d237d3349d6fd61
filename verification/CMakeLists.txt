# Verification: every test_*.cpp here is one GoogleTest executable; its tests are registered
# with CTest one by one (label "unit"). End-to-end runs of the sphst program are added below
# (label "e2e"). Long studies carry the label "study" and are excluded from CI (ctest -LE study).
find_package(GTest REQUIRED)
include(GoogleTest)

# The sanitizer job (ci/sanitize.sh: ctest -L sanitize) runs a small fast subset: these unit-test
# executables, one short run of the program (end_to_end.cmake) and the fuzz tests (fuzz/); it
# builds only the target sphst_sanitize_subset, which depends on exactly what they need.
set(SPHST_SANITIZE_UNIT_TESTS test_kernels test_neighbours test_scene test_setup test_surface_tension test_blow_up
                              test_output test_walls)
add_custom_target(sphst_sanitize_subset)

# sphst_unit_test(SOURCE [LIBRARIES...]): the GoogleTest executable named after SOURCE (test_NAME.cpp),
# linked to the core and LIBRARIES, its tests registered one by one (label "unit"; "unit;sanitize"
# for those in SPHST_SANITIZE_UNIT_TESTS). Used here and by the cases' folders (cases/).
function(sphst_unit_test source)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE sphst_core GTest::gtest_main ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/verification)
  target_compile_definitions(${name} PRIVATE SPHST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # One OpenMP thread per test process: ctest runs tests in parallel, and oversubscribed
  # OpenMP barriers make a loaded machine crawl (tests that need threads set them themselves).
  gtest_discover_tests(${name} PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1 DISCOVERY_TIMEOUT 60)
  if(name IN_LIST SPHST_SANITIZE_UNIT_TESTS)
    # gtest_discover_tests cannot pass a list of labels: a file ctest includes after the
    # discovered tests (the list ${name}_TESTS) gives them both.
    set(label_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_sanitize_label.cmake)
    file(WRITE ${label_file} "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"unit;sanitize\")\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_file})
    add_dependencies(sphst_sanitize_subset ${name})
  endif()
endfunction()
file(GLOB SPHST_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${SPHST_TEST_SOURCES})
  sphst_unit_test(${source})
endforeach()

# The provenance.json every study program writes beside its tables (reports/SCHEMA.md), and the
# checks its command line shares (study_command_line.hpp).
# One per precision (SPHST_PRECISIONS): sphst_study_record, sphst_study_record_f32.
foreach(precision IN LISTS SPHST_PRECISIONS)
  sphst_precision_suffix(${precision} suffix)
  add_library(sphst_study_record${suffix} STATIC study_record/study_record.cpp)
  target_link_libraries(sphst_study_record${suffix} PUBLIC sphst_core${suffix} CLI11::CLI11)
  target_include_directories(sphst_study_record${suffix} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/study_record)
endforeach()

# A case's library (its gate tests and study program share it), in the case's folder:
# sphst_case_library(TARGET [SUFFIX _f32] SOURCES...): the folder's headers and the shared
# verification headers (case_scene.hpp) public, the source path private; SUFFIX links the core of
# that precision.
function(sphst_case_library target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "SUFFIX" "")
  add_library(${target} STATIC ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${target} PUBLIC sphst_core${arg_SUFFIX} sphst_study_record${arg_SUFFIX})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/verification)
  target_compile_definitions(${target} PRIVATE SPHST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

include(${CMAKE_CURRENT_SOURCE_DIR}/end_to_end.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/reliability.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/geometry_end_to_end.cmake)
# The verification cases, one folder each (cases/README.md), registered in cases/cases.txt.
add_subdirectory(cases)
add_subdirectory(fuzz)

# The analytic reference solutions (reference/*.py) against their own checks.
foreach(module analytic viscous_rod)
  add_test(NAME reference.${module} COMMAND ${Python3_EXECUTABLE} -m unittest reference/test_${module}.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(reference.${module} PROPERTIES LABELS unit)
endforeach()
