# Regenerates build_info.hpp at every build (written only when its content changes), so the
# git commit in summary.json is the commit that was built, not the one that was configured.
execute_process(COMMAND git rev-parse HEAD WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE SPHST_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE git_result ERROR_QUIET)
if(NOT git_result EQUAL 0 OR NOT SPHST_GIT_COMMIT)
  set(SPHST_GIT_COMMIT "unknown")
endif()
execute_process(COMMAND git status --porcelain --untracked-files=no WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE git_dirty OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(git_dirty)
  string(APPEND SPHST_GIT_COMMIT "-dirty")
endif()
configure_file(${INPUT} ${OUTPUT} @ONLY)
