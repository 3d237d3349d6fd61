# The capillary wave against Prosperetti (1981) (docs/formulation.md §6.6): a library used by the ctest
# gate (test_capillary_wave.cpp) and the study program (label "study"), and the check that the
# reference table the C++ reads is what reference/capillary_wave_table.py writes from the scene.
sphst_case_library(sphst_capillary_wave capillary_wave capillary_wave/capillary_wave_case.cpp)
sphst_study_program(capillary_wave_study sphst_capillary_wave capillary_wave/study_main.cpp capillary_wave)
target_link_libraries(test_capillary_wave PRIVATE sphst_capillary_wave)
add_test(NAME reference.capillary_wave_table COMMAND ${Python3_EXECUTABLE} reference/capillary_wave_table.py --check
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(reference.capillary_wave_table PROPERTIES LABELS unit)
