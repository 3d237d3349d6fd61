# Surface-tension cases: the static flat interface KE study (label "study"; the quick sweep is
# `static_interface_study DIR --quick`).
sphst_case_library(sphst_surface_tension_cases surface_tension_cases surface_tension_cases/static_interface.cpp)

sphst_study_program(static_interface_study sphst_surface_tension_cases surface_tension_cases/study_main.cpp static_interface)
target_link_libraries(test_static_interface_gate PRIVATE sphst_surface_tension_cases)
