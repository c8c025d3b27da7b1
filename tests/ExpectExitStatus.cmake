# cmake -P script: runs PROGRAM (under EMULATOR when set) and fails unless
# its exit status is exactly EXPECTED. ctest's WILL_FAIL only tells zero from
# non-zero; a crash or std::terminate must not pass for "exits 1".
if(EMULATOR)
  set(cmd ${EMULATOR} ${PROGRAM})
else()
  set(cmd ${PROGRAM})
endif()
execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(NOT rc STREQUAL "${EXPECTED}")
  message(FATAL_ERROR "${PROGRAM} exited with '${rc}', expected ${EXPECTED}")
endif()
