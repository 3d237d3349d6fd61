# The Morris (2000) drop cases (equilibrium rod, square droplet, oscillating rod) and their 3D
# counterparts (static sphere, oscillating sphere): a library
# used by the ctest gates (test_morris_cases.cpp) and by the study program (label "study"), each
# in every precision of SPHST_PRECISIONS (morris_study_f32: the float solver, for the precision
# study of reports/precision_study.py).
foreach(precision IN LISTS SPHST_PRECISIONS)
  sphst_precision_suffix(${precision} suffix)
  sphst_case_library(sphst_morris_cases${suffix} morris_cases SUFFIX "${suffix}" morris_cases/morris_case.cpp)
  add_executable(morris_study${suffix} morris_cases/study_main.cpp)
  target_link_libraries(morris_study${suffix} PRIVATE sphst_morris_cases${suffix})
endforeach()
foreach(drop_case equilibrium_rod square_droplet oscillating_rod static_sphere oscillating_sphere
                  density_ratio_static_drop density_ratio_oscillating_drop)
  add_test(NAME study.morris.${drop_case} COMMAND morris_study ${drop_case} ${PROJECT_BINARY_DIR}/studies/morris)
  set_tests_properties(study.morris.${drop_case} PROPERTIES LABELS study)
endforeach()
target_link_libraries(test_morris_cases PRIVATE sphst_morris_cases)
