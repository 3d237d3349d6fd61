# End-to-end runs of the sphst program (label "e2e").
set(E2E_DIR ${CMAKE_CURRENT_BINARY_DIR}/e2e)
set(FLAT_SCENE ${PROJECT_SOURCE_DIR}/verification/cases/static_interface/static_flat_interface.toml)

add_executable(check_run_output end_to_end/check_run_output.cpp)
target_link_libraries(check_run_output PRIVATE sphst_core)

# A run through the sphst program, then its output folder checked as a whole
# (check_run_output CHECK_ARGS: "" or "--free-motion").
function(sphst_run_e2e name scene check_args)
  add_test(NAME e2e.${name}.run
           COMMAND sphst run ${scene} --out ${E2E_DIR}/${name} --overwrite --threads 2 ${ARGN})
  set_tests_properties(e2e.${name}.run PROPERTIES LABELS e2e FIXTURES_SETUP ${name})
  add_test(NAME e2e.${name}.output COMMAND check_run_output ${E2E_DIR}/${name} ${check_args})
  set_tests_properties(e2e.${name}.output PROPERTIES LABELS e2e FIXTURES_REQUIRED ${name})
endfunction()
# The default scene, shortened; and shortened further for the sanitizer job (ci/sanitize.sh).
sphst_run_e2e(flat_interface ${FLAT_SCENE} "" --set time.t_end=0.02 --set output.every=40)
sphst_run_e2e(flat_interface_short ${FLAT_SCENE} "" --set time.t_end=0.005 --set output.every=10)
set_tests_properties(e2e.flat_interface_short.run e2e.flat_interface_short.output PROPERTIES LABELS "e2e;sanitize")
# Every [output] field on the singularity-free rod (p* too), short.
sphst_run_e2e(rod_output_fields ${PROJECT_SOURCE_DIR}/verification/cases/morris/equilibrium_rod.toml ""
              --set discretization.dx=0.04 --set time.t_end=0.01 --set output.every=5
              "--set=physics.surface_tension={model='singularity_free', sigma=1.0}"
              "--set=output.fields=['color_smoothed','normal','curvature','reliable','volume','p_star','surface_tension_acceleration','acceleration']")
add_dependencies(sphst_sanitize_subset sphst check_run_output)
# The same with the single-precision program (SPHST_FLOAT): the same contract, its invariants to
# float round-off (check_run_output reads the run's real from summary.json).
if(TARGET sphst_f32)
  add_test(NAME e2e.flat_interface_f32.run
           COMMAND sphst_f32 run ${FLAT_SCENE} --out ${E2E_DIR}/flat_interface_f32 --overwrite --threads 2
                   --set time.t_end=0.02 --set output.every=40)
  set_tests_properties(e2e.flat_interface_f32.run PROPERTIES LABELS e2e FIXTURES_SETUP flat_interface_f32)
  add_test(NAME e2e.flat_interface_f32.output COMMAND check_run_output ${E2E_DIR}/flat_interface_f32)
  set_tests_properties(e2e.flat_interface_f32.output PROPERTIES LABELS e2e FIXTURES_REQUIRED flat_interface_f32)
endif()
# The remedy scene of the static-interface study, checked as a whole but for momentum (CSF is not
# pairwise antisymmetric: check_run_output leaves its momentum out); its KE is gated by
# test_static_interface_gate.
sphst_run_e2e(static_interface_csf_mu001 ${PROJECT_SOURCE_DIR}/verification/cases/static_interface/static_flat_interface_csf_mu001.toml ""
              --set time.t_end=0.01)
sphst_run_e2e(sphere_3d ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end/sphere_3d.toml "")
# A dilute cloud whose particles are farther apart than the kernel support: free motion.
sphst_run_e2e(csv_cloud_2d ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end/csv_cloud_2d.toml --free-motion)
# The scene as run, copied into the output folder, repeats the run (here: from the CSV scene).
add_test(NAME e2e.csv_cloud_2d.rerun_from_output
         COMMAND sphst run ${E2E_DIR}/csv_cloud_2d/scene.toml --out ${E2E_DIR}/csv_cloud_2d_rerun --overwrite)
set_tests_properties(e2e.csv_cloud_2d.rerun_from_output PROPERTIES LABELS e2e FIXTURES_REQUIRED csv_cloud_2d
                     FIXTURES_SETUP csv_cloud_2d_rerun)
add_test(NAME e2e.csv_cloud_2d.rerun_identical
         COMMAND ${CMAKE_COMMAND} -E compare_files ${E2E_DIR}/csv_cloud_2d/particles_000400.vtp
                 ${E2E_DIR}/csv_cloud_2d_rerun/particles_000400.vtp)
set_tests_properties(e2e.csv_cloud_2d.rerun_identical PROPERTIES LABELS e2e FIXTURES_REQUIRED csv_cloud_2d_rerun)

# Bad input stops the program with exit code 2, a message naming the file, the key and the
# reason, and no output: sphst_expect_error(NAME SUBCOMMAND SCENE KEY EXPECTED OVERRIDE).
function(sphst_expect_error name subcommand scene key regex)
  add_test(NAME e2e.bad_${subcommand}.${name}
           COMMAND ${CMAKE_COMMAND} -DSPHST=$<TARGET_FILE:sphst> -DSUBCOMMAND=${subcommand} -DSCENE=${scene}
                   -DOUT=${E2E_DIR}/bad_${subcommand}_${name} "-DSET=${ARGN}" "-DEXPECT=${regex}" -DKEY=${key}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end/expect_scene_error.cmake)
  set_tests_properties(e2e.bad_${subcommand}.${name} PROPERTIES LABELS e2e)
endfunction()
function(sphst_expect_scene_error name key regex)
  sphst_expect_error(${name} run ${FLAT_SCENE} ${key} "${regex}" "${ARGN}")
endfunction()
sphst_expect_scene_error(negative_dx discretization.dx "must be > 0" discretization.dx=-0.01)
sphst_expect_scene_error(zero_hdx discretization.hdx "must be > 0" discretization.hdx=0)
sphst_expect_scene_error(negative_density phase.1.rho0 "must be > 0" phase.1.rho0=-1.0)
sphst_expect_scene_error(unknown_key discretization.hddx "unknown key" discretization.hddx=1.5)
sphst_expect_scene_error(wrong_type time.t_end "expected" "time.t_end=\"long\"")
sphst_expect_scene_error(bad_kernel discretization.kernel "unknown kernel" "discretization.kernel=\"cubical\"")
sphst_expect_scene_error(dt_above_sound_limit time.dt "exceeds the sound limit" time.dt=0.01)
sphst_expect_scene_error(mu_without_viscosity_model phase.1.mu "needs [physics] viscosity" phase.1.mu=0.05)
sphst_expect_scene_error(dx_not_tiling discretization.dx "whole number" discretization.dx=0.03)

# A usage error (an unknown option, a missing argument, a bad --threads) is exit code 2 with a
# message, as a scene error is, and writes nothing: sphst_expect_usage_error(NAME EXPECTED ARG...),
# %OUT% in an ARG standing for the test's output folder.
function(sphst_expect_usage_error_of program name regex)
  set(out ${E2E_DIR}/usage_${name})
  string(REPLACE "%OUT%" "${out}" args "${ARGN}")
  add_test(NAME e2e.usage.${name}
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${program}> "-DARGS=${args}" "-DEXPECT=${regex}" -DOUT=${out}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end/expect_usage_error.cmake)
  set_tests_properties(e2e.usage.${name} PROPERTIES LABELS e2e)
endfunction()
function(sphst_expect_usage_error name regex)
  sphst_expect_usage_error_of(sphst ${name} ${regex} ${ARGN})
endfunction()
sphst_expect_usage_error(no_subcommand "A subcommand is required")
sphst_expect_usage_error(unknown_option "--bogus" run ${FLAT_SCENE} --out %OUT% --bogus)
sphst_expect_usage_error(missing_out "--out" run ${FLAT_SCENE})
sphst_expect_usage_error(zero_threads "must be a whole number of threads, at least 1 (got 0)"
                         run ${FLAT_SCENE} --out %OUT% --threads 0)
sphst_expect_usage_error(threads_not_a_number "(got two)" run ${FLAT_SCENE} --out %OUT% --threads two)
sphst_expect_usage_error(geometry_zero_threads "at least 1 (got 0)" geometry ${FLAT_SCENE} --out %OUT% --threads 0)
# The study programs parse their command lines the same way: an unknown option or a bad value
# stops them with exit 2 before a study starts or anything is written.
sphst_expect_usage_error_of(static_interface_study study_unknown_option "--bogus-arg" %OUT% --bogus-arg)
sphst_expect_usage_error_of(static_interface_study study_option_for_folder "out_dir is required" --bogus-arg)
sphst_expect_usage_error_of(morris_study study_resolution_not_a_number "(got abc)"
                            equilibrium_rod %OUT% --resolution abc)
sphst_expect_usage_error_of(morris_study study_unknown_case "unknown case 'rod'" rod %OUT%)
sphst_expect_usage_error_of(morris_study study_unknown_kernel "unknown kernel 'cubicc'" equilibrium_rod %OUT% --kernel cubicc)
sphst_expect_usage_error_of(capillary_wave_study study_unknown_model "unknown surface-tension model 'nope'"
                            %OUT% --model nope)
sphst_expect_usage_error_of(three_phase_study study_unknown_sigmas "--sigmas" %OUT% --sigmas unequl)
sphst_expect_usage_error_of(hydrostatic_study study_extra_argument "not expected: extra" %OUT% --quick extra)
sphst_expect_usage_error_of(flow_study study_unknown_flow_study "tg not in" tg %OUT%)
sphst_expect_usage_error_of(stability_study study_zero_jobs "at least 1 (got 0)" %OUT% --jobs 0)
sphst_expect_usage_error_of(geometry_convergence study_unknown_subset "--subset" --out %OUT% --subset fastest)
add_test(NAME e2e.usage.version COMMAND sphst --version)
set_tests_properties(e2e.usage.version PROPERTIES LABELS e2e PASS_REGULAR_EXPRESSION "^sphst [0-9]+\\.[0-9]+\\.[0-9]+ \\(commit ")
add_test(NAME e2e.usage.models COMMAND sphst models)
set_tests_properties(e2e.usage.models PROPERTIES LABELS e2e PASS_REGULAR_EXPRESSION
                     "surface-tension models [^\n]*: csf, stress, singularity_free, variational, stress_hu_adams\nkernels [^\n]*: cubic, quintic, wendland_c2, wendland_c4, gaussian\nnormal forms [^\n]*: raw, difference \\(default difference\\)\ncurvature forms [^\n]*: simple, difference, morris_corrected, adami2010 \\(default morris_corrected\\)")
# `sphst fingerprint` prints a line per run and the fingerprint alone as its last line (the runs'
# coverage and thread independence: test_fingerprint.cpp).
add_test(NAME e2e.fingerprint COMMAND sphst fingerprint --threads 2)
set_tests_properties(e2e.fingerprint PROPERTIES LABELS e2e PASS_REGULAR_EXPRESSION "sphere_stress_quintic [^\n]*\n[0-9a-f]+\n$")
# The installed package: find_package(sphst) from a prefix the build installs into, a consumer
# project built against sphst::core (verification/package_consumer).
add_test(NAME package.consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${PROJECT_BINARY_DIR}/package_test/prefix
                 -DWORK=${PROJECT_BINARY_DIR}/package_test/consumer -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/package_consumer
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/package_consumer/check_consumer.cmake)
set_tests_properties(package.consumer PROPERTIES LABELS e2e TIMEOUT 600)

# `sphst analyse` on a run of the equilibrium rod gives the drop study's numbers for the same run.
add_test(NAME e2e.analyse_matches_study
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end/analyse_matches_study.py $<TARGET_FILE:sphst>
                 $<TARGET_FILE:morris_study> ${PROJECT_SOURCE_DIR}/verification/cases/morris/equilibrium_rod.toml ${E2E_DIR}/analyse)
set_tests_properties(e2e.analyse_matches_study PROPERTIES LABELS e2e)
sphst_expect_usage_error(analyse_missing_folder "dir: Directory does not exist" analyse %OUT%/none)
add_test(NAME e2e.usage.help_lists_exit_codes COMMAND sphst run --help)
set_tests_properties(e2e.usage.help_lists_exit_codes PROPERTIES LABELS e2e PASS_REGULAR_EXPRESSION "Exit codes: 0 done.*3 the run blew up")

# 1 and 2 OpenMP threads give bitwise identical particle data and diagnostics (issue: speed):
# the three surface-tension models on the equilibrium rod (Morris viscosity), and the 3D scene.
function(sphst_thread_identity name scene)
  add_test(NAME e2e.threads_identical.${name}
           COMMAND ${CMAKE_COMMAND} -DSPHST=$<TARGET_FILE:sphst> -DSCENE=${scene} -DOUT=${E2E_DIR}/threads_${name}
                   "-DSET=${ARGN}" -P ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end/compare_thread_counts.cmake)
  set_tests_properties(e2e.threads_identical.${name} PROPERTIES LABELS e2e)
endfunction()
foreach(model csf stress singularity_free)
  sphst_thread_identity(rod_${model} ${PROJECT_SOURCE_DIR}/verification/cases/morris/equilibrium_rod.toml
                        --set time.t_end=0.02 --set output.every=20
                        --set "physics.surface_tension={model=\"${model}\", sigma=1.0}")
endforeach()
sphst_thread_identity(sphere_3d_csf ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end/sphere_3d.toml --set output.every=5
                      --set "physics.surface_tension={model=\"csf\", sigma=1.0}")
