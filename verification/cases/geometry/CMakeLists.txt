# Interface geometry (case.json): exact interfaces, particle arrangements and error measures as a
# library shared by the study program and the geometry unit tests; the study's fast subset runs
# in ctest (label "unit", a few seconds), the full sweep is study.geometry_convergence (case.json).
sphst_case_library(sphst_geometry_cases exact_interfaces.cpp particle_arrangements.cpp geometry_errors.cpp
                   geometry_case.cpp)

add_executable(geometry_convergence geometry_convergence.cpp)
target_link_libraries(geometry_convergence PRIVATE sphst_geometry_cases CLI11::CLI11)

sphst_unit_test(test_interface_cases.cpp sphst_geometry_cases)
sphst_unit_test(test_interface_convergence.cpp sphst_geometry_cases)
# The geometry unit tests of verification/ use the case library too.
target_link_libraries(test_interface_exact PRIVATE sphst_geometry_cases)
target_link_libraries(test_interface_stages PRIVATE sphst_geometry_cases)

add_test(NAME study.geometry_convergence.fast
         COMMAND geometry_convergence --subset fast --threads 2 --out ${PROJECT_BINARY_DIR}/studies/geometry_convergence_fast)
set_tests_properties(study.geometry_convergence.fast PROPERTIES LABELS unit)
