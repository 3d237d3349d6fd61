# The capillary wave against Prosperetti (1981) (case.json): the library of the gate and the study
# program, and the check that the reference table the C++ reads is what
# reference/capillary_wave_table.py writes from the scene.
sphst_case_library(sphst_capillary_wave capillary_wave_case.cpp)
add_executable(capillary_wave_study study_main.cpp)
target_link_libraries(capillary_wave_study PRIVATE sphst_capillary_wave)
sphst_unit_test(test_capillary_wave.cpp sphst_capillary_wave)
add_test(NAME reference.capillary_wave_table COMMAND ${Python3_EXECUTABLE} reference/capillary_wave_table.py --check
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(reference.capillary_wave_table PROPERTIES LABELS unit)
