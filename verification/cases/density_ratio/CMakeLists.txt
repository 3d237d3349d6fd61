# The density-ratio drops' gates, on the drop-case library of ../morris (case.json: studies of morris_study).
sphst_unit_test(test_density_ratio.cpp sphst_morris_cases)
