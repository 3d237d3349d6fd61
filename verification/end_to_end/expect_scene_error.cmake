# Runs `sphst SUBCOMMAND` (run or geometry) on a scene with one --set override that makes it
# invalid, and checks that it fails with exit code 2, names the scene file, the key and the
# reason, and writes nothing.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${SPHST} ${SUBCOMMAND} ${SCENE} --out ${OUT} --set ${SET}
                RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT code EQUAL 2)
  message(FATAL_ERROR "expected exit code 2, got ${code}: ${err}")
endif()
get_filename_component(scene_name ${SCENE} NAME)
foreach(expected ${scene_name} ${KEY} ${EXPECT})
  string(FIND "${err}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the message does not contain '${expected}': ${err}")
  endif()
endforeach()
if(EXISTS ${OUT})
  message(FATAL_ERROR "an invalid scene created its output folder ${OUT}")
endif()
message(STATUS "rejected as expected: ${err}")
