# `make report` (reports/make_report.py): runs the studies not yet run (or reuses results newer
# than their program and scenes) and writes reports/out/report.md, report.html and the figures.
# REPORT_QUICK=1 make report: the quick version; REPORT_RESULTS=reports/results make report: the
# stored results in place of running their studies.
set(REPORT_PROGRAMS morris_study static_interface_study geometry_convergence)
if(TARGET stability_study)  # the stability map (verification/stability)
  list(APPEND REPORT_PROGRAMS stability_study)
endif()
add_custom_target(report
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_report.py --build ${CMAKE_BINARY_DIR}
          --out ${CMAKE_CURRENT_SOURCE_DIR}/out
  DEPENDS ${REPORT_PROGRAMS}
  USES_TERMINAL VERBATIM)

# The quick report and the quick scorecard end to end (label "report"; a few minutes), and the
# checks of the report tools (compare, reuse).
add_test(NAME report.quick
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_report.py --quick --jobs 1
                 --build ${CMAKE_BINARY_DIR} --out ${CMAKE_BINARY_DIR}/report_quick)
set_tests_properties(report.quick PROPERTIES LABELS report TIMEOUT 1800)
add_test(NAME report.scorecard_quick
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scorecard.py csf --quick --jobs 1
                 --build ${CMAKE_BINARY_DIR} --out ${CMAKE_BINARY_DIR}/scorecard_quick)
set_tests_properties(report.scorecard_quick PROPERTIES LABELS report TIMEOUT 900)
# Which commit made each stored result and how much of the code has changed since (printed in
# the test log; reports/results/PROVENANCE.md is the stored table); fails when a result names no
# commit.
add_test(NAME report.results_provenance COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/results_provenance.py --check
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(report.results_provenance PROPERTIES LABELS report)
# The stored study results whose physics fingerprint is not this build's (stale: made by code that
# computes other numbers), listed in the test log; it fails only when the listing cannot be made.
add_test(NAME report.stale_results
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/results_provenance.py --stale --build ${CMAKE_BINARY_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(report.stale_results PROPERTIES LABELS report PASS_REGULAR_EXPRESSION "stored study results are stale")
add_test(NAME reports.tools COMMAND ${Python3_EXECUTABLE} -m unittest reports/test_reports.py WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(reports.tools PROPERTIES LABELS unit)
