# The stability map (case.json): the library of the map's cells and verdicts (stability_plan.hpp),
# the study program and the corner gates (label "unit", seconds).
add_library(sphst_stability STATIC stability_plan.cpp stability_verdict.cpp)
target_link_libraries(sphst_stability PUBLIC sphst_morris_cases)
target_include_directories(sphst_stability PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(stability_study study_main.cpp)
target_link_libraries(stability_study PRIVATE sphst_stability)
sphst_unit_test(test_stability_corners.cpp sphst_stability)

# The report section's summary (section.py) on a small synthetic map.
add_test(NAME reports.stability_map COMMAND ${Python3_EXECUTABLE} -m unittest test_section.py
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(reports.stability_map PROPERTIES LABELS unit)
