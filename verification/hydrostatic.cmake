# The hydrostatic column between walls (scenes/walls/hydrostatic_column.toml): a library used by
# the ctest gate (test_walls.cpp) and the study program (label "study", reports/hydrostatic_report.py).
sphst_case_library(sphst_hydrostatic hydrostatic hydrostatic/hydrostatic_column.cpp)
sphst_study_program(hydrostatic_study sphst_hydrostatic hydrostatic/study_main.cpp hydrostatic_column)
target_link_libraries(test_walls PRIVATE sphst_hydrostatic)
