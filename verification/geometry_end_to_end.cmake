# End-to-end runs of `sphst geometry` (label "e2e"): the program on a lattice disc scene, on the
# 3D sphere scene and the particle-file scene of end_to_end.cmake, each checked by
# check_geometry_output against the library; a second run refusing to replace geometry.csv; and
# bad scenes stopping with exit code 2.
set(GEOMETRY_E2E_DIR ${CMAKE_CURRENT_BINARY_DIR}/e2e)
set(GEOMETRY_DISC_SCENE ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end/disc_geometry.toml)

add_executable(check_geometry_output end_to_end/check_geometry_output.cpp)
target_link_libraries(check_geometry_output PRIVATE sphst_core)

# TOLERANCE: relative error allowed to the delta-weighted mean curvature. The accuracy of the
# geometry is gated by the unit tests (test_interface_*.cpp); here the program's output is checked
# bitwise against the library, and the mean curvature only has to catch what a bitwise check
# against the same library cannot: a sign (-200 %), the 2D value in 3D or the 3D value in 2D
# (-50 %, +100 %), a lost or doubled d in Adami's form (-50 %, +100 %). 25 % separates these from
# the correct value. (The disc scene's Adami form with h_curvature > h_normal is biased by +8 %:
# the study shows why, see docs/studies.md, "Interface geometry".)
function(sphst_geometry_e2e name scene tolerance)
  add_test(NAME e2e.geometry_${name}.run
           COMMAND sphst geometry ${scene} --out ${GEOMETRY_E2E_DIR}/geometry_${name} --overwrite --threads 2)
  set_tests_properties(e2e.geometry_${name}.run PROPERTIES LABELS e2e FIXTURES_SETUP geometry_${name})
  add_test(NAME e2e.geometry_${name}.output
           COMMAND check_geometry_output ${scene} ${GEOMETRY_E2E_DIR}/geometry_${name} --tolerance ${tolerance})
  set_tests_properties(e2e.geometry_${name}.output PROPERTIES LABELS e2e FIXTURES_REQUIRED geometry_${name})
endfunction()
sphst_geometry_e2e(disc ${GEOMETRY_DISC_SCENE} 0.25)
sphst_geometry_e2e(sphere_3d ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end/sphere_3d.toml 0.25)
# Particles from a CSV file (no exact curvature: the file contract and the library check only).
sphst_geometry_e2e(csv_cloud_2d ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end/csv_cloud_2d.toml 0)

# An existing geometry.csv is kept unless --overwrite, with a message saying so.
add_test(NAME e2e.geometry_disc.refuses_to_overwrite
         COMMAND sphst geometry ${GEOMETRY_DISC_SCENE} --out ${GEOMETRY_E2E_DIR}/geometry_disc)
set_tests_properties(e2e.geometry_disc.refuses_to_overwrite PROPERTIES LABELS e2e FIXTURES_REQUIRED geometry_disc
                     PASS_REGULAR_EXPRESSION "geometry.csv exists \\(pass --overwrite to replace it\\)")

sphst_expect_error(curvature_form geometry ${GEOMETRY_DISC_SCENE} interface.curvature "got \"mean\"" "interface.curvature=\"mean\"")
sphst_expect_error(reliable_eps geometry ${GEOMETRY_DISC_SCENE} interface.reliable_eps "must be > 0" interface.reliable_eps=0)
sphst_expect_error(hdx_curvature geometry ${GEOMETRY_DISC_SCENE} discretization.hdx_curvature "must be > 0" discretization.hdx_curvature=-1)
sphst_expect_error(walls geometry ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end/sphere_3d.toml domain.walls "run it without walls"
                   "domain.walls=[false, true, false]")
