# The Neumann-triangle lens of three phases (case.json): the library of the gate and the study program.
sphst_case_library(sphst_three_phase neumann_lens_case.cpp)
add_executable(three_phase_study study_main.cpp)
target_link_libraries(three_phase_study PRIVATE sphst_three_phase)
sphst_unit_test(test_three_phase.cpp sphst_three_phase)
