# The Morris (2000) drop cases (case.json): the library of the drop cases of this folder and of
# sphere_3d/ and density_ratio/, used by their gates and by morris_study, the study program
# of all three, in every precision of SPHST_PRECISIONS (morris_study_f32: the float solver, for
# the precision study of reports/precision_study.py).
foreach(precision IN LISTS SPHST_PRECISIONS)
  sphst_precision_suffix(${precision} suffix)
  sphst_case_library(sphst_morris_cases${suffix} SUFFIX "${suffix}" morris_case.cpp)
  add_executable(morris_study${suffix} study_main.cpp)
  target_link_libraries(morris_study${suffix} PRIVATE sphst_morris_cases${suffix})
endforeach()
sphst_unit_test(test_morris_cases.cpp sphst_morris_cases)
