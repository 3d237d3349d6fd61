# The static flat interface (case.json): the library of the KE study and its gate.
sphst_case_library(sphst_static_interface static_interface.cpp)
add_executable(static_interface_study study_main.cpp)
target_link_libraries(static_interface_study PRIVATE sphst_static_interface)
sphst_unit_test(test_static_interface_gate.cpp sphst_static_interface)
sphst_unit_test(test_variational_static.cpp sphst_static_interface)
