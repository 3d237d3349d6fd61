# The hydrostatic column between walls (case.json): the library of the gate (verification/test_walls.cpp)
# and the study program.
sphst_case_library(sphst_hydrostatic hydrostatic_column.cpp)
add_executable(hydrostatic_study study_main.cpp)
target_link_libraries(hydrostatic_study PRIVATE sphst_hydrostatic)
target_link_libraries(test_walls PRIVATE sphst_hydrostatic)
