# Flow verification cases (Taylor-Green vortex, standing sound wave): a library used by the
# ctest gates (test_flow_cases.cpp) and by the full study program (label "study").
sphst_case_library(sphst_flow_cases flow_cases flow_cases/taylor_green.cpp flow_cases/acoustic_wave.cpp)
target_link_libraries(test_flow_cases PRIVATE sphst_flow_cases)

add_executable(flow_study flow_cases/study_main.cpp)
target_link_libraries(flow_study PRIVATE sphst_flow_cases)
foreach(study taylor_green acoustic)
  add_test(NAME study.flow.${study} COMMAND flow_study ${study} ${PROJECT_BINARY_DIR}/studies/flow_${study})
  set_tests_properties(study.flow.${study} PROPERTIES LABELS study)
endforeach()
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/studies)
