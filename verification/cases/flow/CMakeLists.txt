# Flow verification cases (case.json: Taylor-Green vortex, standing sound wave): a library used by
# the gates (test_flow_cases.cpp) and the study program.
sphst_case_library(sphst_flow_cases taylor_green.cpp acoustic_wave.cpp)
add_executable(flow_study study_main.cpp)
target_link_libraries(flow_study PRIVATE sphst_flow_cases)
sphst_unit_test(test_flow_cases.cpp sphst_flow_cases)
