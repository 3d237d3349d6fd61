# The Neumann-triangle lens of three phases (FORMULATION.md §6.7; Hu & Adams 2006): a library used
# by the ctest gate (test_three_phase.cpp) and the study program (label "study").
sphst_case_library(sphst_three_phase three_phase three_phase/neumann_lens_case.cpp)
add_executable(three_phase_study three_phase/study_main.cpp)
target_link_libraries(three_phase_study PRIVATE sphst_three_phase)
add_test(NAME study.three_phase COMMAND three_phase_study ${CMAKE_BINARY_DIR}/studies/three_phase)
set_tests_properties(study.three_phase PROPERTIES LABELS study)
target_link_libraries(test_three_phase PRIVATE sphst_three_phase)
