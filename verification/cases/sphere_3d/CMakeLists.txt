# The 3D drops' gates, on the drop-case library of ../morris (case.json: studies of morris_study).
sphst_unit_test(test_sphere_3d.cpp sphst_morris_cases)
