# The hydrostatic column between walls (scenes/walls/hydrostatic_column.toml): a library used by
# the ctest gate (test_walls.cpp) and the study program (label "study", reports/hydrostatic_report.py).
sphst_case_library(sphst_hydrostatic hydrostatic hydrostatic/hydrostatic_column.cpp)
add_executable(hydrostatic_study hydrostatic/study_main.cpp)
target_link_libraries(hydrostatic_study PRIVATE sphst_hydrostatic)
add_test(NAME study.hydrostatic_column COMMAND hydrostatic_study ${CMAKE_BINARY_DIR}/studies/hydrostatic_column)
set_tests_properties(study.hydrostatic_column PROPERTIES LABELS study)
target_link_libraries(test_walls PRIVATE sphst_hydrostatic)
