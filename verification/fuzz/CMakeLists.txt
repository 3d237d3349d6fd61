# Fuzz targets of the scene reader, its --set overrides and the particle CSV reader (README.md here). With SPHST_FUZZ
# (Clang): libFuzzer executables and 10-second fuzz tests fuzz.* (labels fuzz, sanitize), each
# writing new inputs only into a corpus folder of the build tree, the repository corpus read-only.
# Without it: the same targets linked with replay_main.cpp replay the corpus (fuzz_replay.*, unit).
if(SPHST_FUZZ)
  # Coverage feedback for the code the targets reach (and the toml++ parser compiled into it).
  file(GLOB fuzzed_sources ${PROJECT_SOURCE_DIR}/solver/scene/*.cpp)
  set_source_files_properties(${fuzzed_sources} ${PROJECT_SOURCE_DIR}/solver/setup/particle_csv.cpp
                              DIRECTORY ${PROJECT_SOURCE_DIR}/solver PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endif()

# sphst_fuzz_target(NAME CORPUS): fuzz_NAME.cpp over corpus/CORPUS.
function(sphst_fuzz_target name corpus)
  set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus})
  if(SPHST_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus/${corpus})
    file(MAKE_DIRECTORY ${work})
    add_test(NAME fuzz.${name}
             COMMAND fuzz_${name} -max_total_time=10 -timeout=5 -rss_limit_mb=2048 -print_final_stats=1
                     -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${name}- ${ARGN} ${work} ${seeds})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS "fuzz;sanitize" TIMEOUT 120)
    add_dependencies(sphst_sanitize_subset fuzz_${name})
  else()
    add_executable(fuzz_${name} fuzz_${name}.cpp replay_main.cpp)
    add_test(NAME fuzz_replay.${name} COMMAND fuzz_${name} ${seeds})
    set_tests_properties(fuzz_replay.${name} PROPERTIES LABELS unit)
  endif()
  target_link_libraries(fuzz_${name} PRIVATE sphst_core)
endfunction()

sphst_fuzz_target(scene_reader scene -dict=${CMAKE_CURRENT_SOURCE_DIR}/toml.dict)
sphst_fuzz_target(scene_override scene_override -dict=${CMAKE_CURRENT_SOURCE_DIR}/toml.dict)
sphst_fuzz_target(particle_csv particle_csv)
