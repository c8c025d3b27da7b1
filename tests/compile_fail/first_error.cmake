# Compiles one case of a compile-fail snippet (cmake -P with COMPILER,
# INCLUDE, SOURCE, CASE and, for a refusal, MESSAGE) and passes if the
# compiler refuses it and the FIRST error carries MESSAGE: a regular
# expression over the whole output could be satisfied by a later error
# while something else broke first. Without MESSAGE the case must compile.
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env LC_ALL=C
          ${COMPILER} -std=c++17 -fsyntax-only -DMOCKITNOW_NO_GTEST -I${INCLUDE}
          -DCASE=${CASE} ${SOURCE}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT DEFINED MESSAGE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "case ${CASE} must compile:\n${err}")
  endif()
  return()
endif()
if(rc EQUAL 0)
  message(FATAL_ERROR "case ${CASE} compiled, but must be refused with: ${MESSAGE}")
endif()
string(REGEX MATCH "error: [^\n]*" first "${err}")
string(FIND "${first}" "${MESSAGE}" pos)
if(pos EQUAL -1)
  message(FATAL_ERROR "case ${CASE}: the first error is not ours:\n${first}\n"
                      "expected it to contain: ${MESSAGE}\n--- full output:\n${err}")
endif()
