# The stability map of issue 7 (stability_plan.hpp): a library of the map's cells and verdicts,
# the study program (label "study": the full map, about an hour on one core) and the
# corner gates (test_stability_corners.cpp, label "unit", seconds).
add_library(sphst_stability STATIC stability_plan.cpp stability_verdict.cpp)
target_link_libraries(sphst_stability PUBLIC sphst_morris_cases)
target_include_directories(sphst_stability PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(stability_study study_main.cpp)
target_link_libraries(stability_study PRIVATE sphst_stability)
add_test(NAME study.stability COMMAND stability_study ${PROJECT_BINARY_DIR}/studies/stability --jobs 2)
set_tests_properties(study.stability PROPERTIES LABELS study)

add_executable(test_stability_corners test_stability_corners.cpp)
target_link_libraries(test_stability_corners PRIVATE sphst_stability GTest::gtest_main)
target_compile_definitions(test_stability_corners PRIVATE SPHST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_stability_corners PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1 DISCOVERY_TIMEOUT 60)

# The report section's summary (reports/stability_map.py) on a small synthetic map.
add_test(NAME reports.stability_map COMMAND ${Python3_EXECUTABLE} -m unittest reports/test_stability_map.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(reports.stability_map PROPERTIES LABELS unit)
