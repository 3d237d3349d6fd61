# The energy budget (case.json): its study program (the gates are unit tests:
# test_flow_time_integration.cpp and test_variational_surface_energy.cpp).
add_executable(energy_budget_study study_main.cpp)
target_link_libraries(energy_budget_study PRIVATE sphst_core sphst_study_record)
target_include_directories(energy_budget_study PRIVATE ${PROJECT_SOURCE_DIR}/verification)
target_compile_definitions(energy_budget_study PRIVATE SPHST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
