# The Neumann-triangle lens of three phases (docs/formulation.md §6.7; Hu & Adams 2006): a library used
# by the ctest gate (test_three_phase.cpp) and the study program (label "study").
sphst_case_library(sphst_three_phase three_phase three_phase/neumann_lens_case.cpp)
sphst_study_program(three_phase_study sphst_three_phase three_phase/study_main.cpp three_phase)
target_link_libraries(test_three_phase PRIVATE sphst_three_phase)
