# `make report` (reports/make_report.py): the report from the stored results (reports/results),
# running nothing, into build/report/ (under a minute). `make report_quick` and `make report_full`
# run the short or the whole plan of every study (each study one thread, as many at a time as
# there are cores; the plan and its time estimate are printed first; a stopped plan resumes) into
# build/report_quick/ and build/report_full/. The source tree is never written.
get_property(REPORT_PROGRAMS GLOBAL PROPERTY SPHST_REPORT_PROGRAMS)  # every study program of the cases
set(REPORT_SCRIPT ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_report.py --build ${PROJECT_BINARY_DIR})
add_custom_target(report COMMAND ${REPORT_SCRIPT} --out ${PROJECT_BINARY_DIR}/report DEPENDS sphst USES_TERMINAL VERBATIM)
foreach(plan quick full)
  add_custom_target(report_${plan} COMMAND ${REPORT_SCRIPT} --plan ${plan} --out ${PROJECT_BINARY_DIR}/report_${plan}
                    DEPENDS sphst ${REPORT_PROGRAMS} USES_TERMINAL VERBATIM)
endforeach()

# The report end to end (label "report"): from the stored results (every section, no figure
# missing), and the pipeline plan (every study program's quick plan with one model, then every
# section: a few minutes). The whole quick plan is a study (label "study", not in CI).
add_test(NAME report.stored COMMAND ${REPORT_SCRIPT} --jobs 2 --out ${PROJECT_BINARY_DIR}/report_stored)
set_tests_properties(report.stored PROPERTIES LABELS report TIMEOUT 600 PROCESSORS 2)
add_test(NAME report.pipeline COMMAND ${REPORT_SCRIPT} --plan pipeline --jobs 2 --out ${PROJECT_BINARY_DIR}/report_pipeline)
set_tests_properties(report.pipeline PROPERTIES LABELS report TIMEOUT 900 PROCESSORS 2)
add_test(NAME study.report_quick COMMAND ${REPORT_SCRIPT} --plan quick --jobs 2 --out ${PROJECT_BINARY_DIR}/report_quick)
set_tests_properties(study.report_quick PROPERTIES LABELS study TIMEOUT 3600)
add_test(NAME report.scorecard_quick
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scorecard.py csf --quick --jobs 1
                 --build ${PROJECT_BINARY_DIR} --out ${PROJECT_BINARY_DIR}/scorecard_quick)
set_tests_properties(report.scorecard_quick PROPERTIES LABELS report TIMEOUT 900)
# Which commit made each stored result and how much of the code has changed since (printed in
# the test log; reports/results/PROVENANCE.md is the stored table); fails when a result names no
# commit.
add_test(NAME report.results_provenance COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/results_provenance.py --check
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(report.results_provenance PROPERTIES LABELS report)
# The stored study results whose physics fingerprint is not this build's (stale: made by code that
# computes other numbers), listed in the test log; it fails only when the listing cannot be made.
add_test(NAME report.stale_results
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/results_provenance.py --stale --build ${PROJECT_BINARY_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(report.stale_results PROPERTIES LABELS report PASS_REGULAR_EXPRESSION "stored study results are stale")
# make_report --regenerate end to end: a time budget spreads it, a stopped one resumes, a stale result is replaced.
add_test(NAME report.regenerate COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_regenerate.py ${PROJECT_BINARY_DIR})
set_tests_properties(report.regenerate PROPERTIES LABELS report PROCESSORS 2)
# The README's headline table is what the stored results give (reports/headline_table.py).
add_test(NAME report.readme_headline_table
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/headline_table.py --check ${PROJECT_SOURCE_DIR}/README.md)
set_tests_properties(report.readme_headline_table PROPERTIES LABELS report)
add_test(NAME reports.tools COMMAND ${Python3_EXECUTABLE} -m unittest reports/test_reports.py WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(reports.tools PROPERTIES LABELS unit)
# The estimators (time mean with its standard error, periods, observed orders with uncertainty) on synthetic series.
add_test(NAME reports.estimators COMMAND ${Python3_EXECUTABLE} -m unittest reports/test_estimators.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(reports.estimators PROPERTIES LABELS unit)
