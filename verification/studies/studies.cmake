# Interface-geometry studies (issue 4): the shared case library (exact interfaces, particle
# arrangements, error measures), the study program, and its two CTest entries: the fast subset
# (label "unit", a few seconds) and the full sweep (label "study", excluded from CI), which
# writes build/studies/geometry_convergence/*.csv for reports/plot_geometry_convergence.py.
add_library(sphst_geometry_cases STATIC
            ${CMAKE_CURRENT_LIST_DIR}/exact_interfaces.cpp ${CMAKE_CURRENT_LIST_DIR}/particle_arrangements.cpp
            ${CMAKE_CURRENT_LIST_DIR}/geometry_errors.cpp ${CMAKE_CURRENT_LIST_DIR}/geometry_case.cpp)
target_include_directories(sphst_geometry_cases PUBLIC ${CMAKE_CURRENT_LIST_DIR}/..)
target_link_libraries(sphst_geometry_cases PUBLIC sphst_core)

add_executable(geometry_convergence ${CMAKE_CURRENT_LIST_DIR}/geometry_convergence.cpp)
target_link_libraries(geometry_convergence PRIVATE sphst_geometry_cases sphst_study_record CLI11::CLI11)

# The unit tests of the interface geometry use the case library too.
foreach(test test_interface_cases test_interface_exact test_interface_stages test_interface_convergence)
  if(TARGET ${test})
    target_link_libraries(${test} PRIVATE sphst_geometry_cases)
  endif()
endforeach()

set(GEOMETRY_STUDY_DIR ${PROJECT_BINARY_DIR}/studies/geometry_convergence)
add_test(NAME study.geometry_convergence.fast
         COMMAND geometry_convergence --subset fast --threads 2 --out ${GEOMETRY_STUDY_DIR}_fast)
set_tests_properties(study.geometry_convergence.fast PROPERTIES LABELS unit)
add_test(NAME study.geometry_convergence
         COMMAND geometry_convergence --subset full --out ${GEOMETRY_STUDY_DIR})
set_tests_properties(study.geometry_convergence PROPERTIES LABELS study TIMEOUT 7200)
