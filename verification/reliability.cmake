# End-to-end reliability of the sphst program (issue: reliability; label "e2e"), driven by
# end_to_end/reliability.py: restart identity, interrupt, determinism, failing output, refusals.
set(RELIABILITY_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end/reliability.py)
set(ROD_SCENE ${PROJECT_SOURCE_DIR}/verification/cases/morris/equilibrium_rod.toml)
set(SPHERE_SCENE ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end/sphere_3d.toml)

# sphst_reliability(NAME COMMAND SCENE [script arguments ...])
function(sphst_reliability name command scene)
  add_test(NAME e2e.${command}.${name}
           COMMAND ${Python3_EXECUTABLE} ${RELIABILITY_SCRIPT} ${command} --sphst $<TARGET_FILE:sphst> --scene ${scene}
                   --out ${CMAKE_CURRENT_BINARY_DIR}/reliability/${command}_${name} ${ARGN})
  set_tests_properties(e2e.${command}.${name} PROPERTIES LABELS e2e)
endfunction()

# Restart from a checkpoint half way is bitwise the uninterrupted run: two scenes (2D rod, 3D
# sphere) times two surface-tension models, and the two-stage integrator with continuity density.
foreach(model csf stress)
  sphst_reliability(rod_${model} restart ${ROD_SCENE} --set time.t_end=0.03 --set output.every=20
                    --set "physics.surface_tension={model=\"${model}\", sigma=1.0}")
endforeach()
foreach(model csf singularity_free)
  sphst_reliability(sphere_3d_${model} restart ${SPHERE_SCENE} --set output.every=5
                    --set "physics.surface_tension={model=\"${model}\", sigma=1.0}")
endforeach()
# The sanitizer job (ci/sanitize.sh) runs one restart and the refusals as well.
set_tests_properties(e2e.restart.rod_csf PROPERTIES LABELS "e2e;sanitize")
sphst_reliability(rod_pec_continuity restart ${ROD_SCENE} --set time.t_end=0.03 --set output.every=20
                  --set time.integrator=\"pec\" --set physics.density=\"continuity\")
# Walls and gravity: the wall particles are part of the saved state (their once-sorted order,
# extrapolated pressure and mass), so the restart of the hydrostatic column is bitwise too.
sphst_reliability(hydrostatic_column restart ${PROJECT_SOURCE_DIR}/verification/cases/hydrostatic/hydrostatic_column.toml
                  --set time.t_end=0.06 --set output.every=20)
# Three phases: the per-phase geometries are saved with the rates (rates.phase_interface.K.*), and
# the singularity-free p* sums over the phases.
sphst_reliability(neumann_lens_singularity_free restart ${PROJECT_SOURCE_DIR}/verification/cases/three_phase/neumann_lens.toml
                  --set time.t_end=0.02 --set output.every=20 --set physics.surface_tension.model=\"singularity_free\")

# A signal's checkpoint falls at a step the uninterrupted run writes none: the restart rebuilds
# the Verlet lists of the last build from Particles::neighbour_origin, so it is bitwise at any step.
sphst_reliability(rod_sigint interrupt ${ROD_SCENE} --signal INT --set time.t_end=0.2 --set output.every=100)
sphst_reliability(sphere_3d_sigterm interrupt ${SPHERE_SCENE} --signal TERM --after-rows 10 --set time.t_end=0.12
                  --set output.every=50 --set "physics.surface_tension={model=\"csf\", sigma=1.0}")

sphst_reliability(rod_stress determinism ${ROD_SCENE} --set time.t_end=0.03 --set output.every=20
                  --set "physics.surface_tension={model=\"stress\", sigma=1.0}")
sphst_reliability(sphere_3d determinism ${SPHERE_SCENE} --set output.every=5)

sphst_reliability(rod failing-output ${ROD_SCENE} --set time.t_end=0.4 --set output.every=100000)
set(OTHER_PRECISION "")
if(TARGET sphst_f32)
  set(OTHER_PRECISION --other-precision $<TARGET_FILE:sphst_f32>)
endif()
sphst_reliability(rod refused ${ROD_SCENE} --set time.t_end=0.01 --set output.every=10 ${OTHER_PRECISION})
set_tests_properties(e2e.refused.rod PROPERTIES LABELS "e2e;sanitize")

# Soak (label "study", not in CI): the equilibrium rod to t = 10 with each model, checkpointed;
# writes reliability/soak_rod_MODEL/soak.json (steps, run time, drifts, restart identity).
foreach(model csf stress singularity_free)
  set(momentum conserved)
  if(model STREQUAL "csf")
    set(momentum reported)  # CSF's force is not pairwise antisymmetric: no round-off bound
  endif()
  sphst_reliability(rod_${model} soak ${ROD_SCENE} --checkpoint-every 5000 --momentum ${momentum}
                    --set "physics.surface_tension={model=\"${model}\", sigma=1.0}")
  set_tests_properties(e2e.soak.rod_${model} PROPERTIES LABELS study TIMEOUT 3600)
endforeach()
