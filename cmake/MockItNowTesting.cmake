# GoogleTest for MockItNow's own tests and examples (mockitnow_find_gtest,
# cmake/MockItNowGoogleTest.cmake), and mockitnow_add_gtest().
include_guard(GLOBAL)
include(GoogleTest)
include(${CMAKE_CURRENT_LIST_DIR}/MockItNowGoogleTest.cmake)
mockitnow_find_gtest()

# Build-only targets: cross-compiled with no emulator to run the result
# (32-bit Windows on this host; cmake/toolchains/win32-mingw-gcc.cmake).
# Every test program is still built. ctest runs what needs only the host:
# the compile-time refusals (compile_fail.*, hardcases.variadic_*), the
# README check, and the checks that read the built objects
# (tests/CheckBuiltObjects.cmake). Every other test is listed by
# build_only.tests_not_run, which fails if a test program is missing.
set(MOCKITNOW_BUILD_ONLY OFF)
if(CMAKE_CROSSCOMPILING AND NOT CMAKE_CROSSCOMPILING_EMULATOR)
  set(MOCKITNOW_BUILD_ONLY ON)
  message(STATUS "MockItNow: no emulator for ${CMAKE_SYSTEM_NAME} ${CMAKE_SYSTEM_PROCESSOR} "
                 "on this host: the tests are built, and ctest checks the built objects")
  # add_test() of this build's test programs records them instead; the
  # host-only tests above pass through (CMake keeps the original command
  # as _add_test).
  function(add_test)
    cmake_parse_arguments(_t "" "NAME" "COMMAND" ${ARGN})
    if(_t_NAME MATCHES "^(compile_fail\\.|hardcases\\.variadic_|readme\\.|build_only\\.)")
      _add_test(${ARGN})
    else()
      set_property(GLOBAL APPEND PROPERTY MOCKITNOW_NOT_RUN "${_t_NAME}")
    endif()
  endfunction()
  # ... and their properties are not set.
  function(set_tests_properties)
    get_property(_not_run GLOBAL PROPERTY MOCKITNOW_NOT_RUN)
    set(_names)
    set(_rest ${ARGV})
    while(_rest)
      list(POP_FRONT _rest _a)
      if(_a STREQUAL "PROPERTIES")
        break()
      endif()
      if(NOT _a IN_LIST _not_run)
        list(APPEND _names ${_a})
      endif()
    endwhile()
    if(_names)
      _set_tests_properties(${_names} PROPERTIES ${_rest})
    endif()
  endfunction()
endif()

# mockitnow_add_gtest(<name> SOURCES ... [LIBS ...] [LABELS ...])
# A GoogleTest executable whose tests ctest discovers one by one.
function(mockitnow_add_gtest name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "NO_MAIN" "" "SOURCES;LIBS;LABELS")
  add_executable(${name} ${ARG_SOURCES})
  set(_main GTest::gtest_main)
  if(ARG_NO_MAIN)
    set(_main GTest::gtest)
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} MockItNow::MockItNow ${_main})
  set(_labels ${ARG_LABELS})
  if(NOT _labels)
    set(_labels unit)
  endif()
  if(MOCKITNOW_BUILD_ONLY)
    # Listing its cases would mean running it.
    set_property(GLOBAL APPEND PROPERTY MOCKITNOW_NOT_RUN ${name})
    set_property(GLOBAL APPEND PROPERTY MOCKITNOW_NOT_RUN_PROGRAMS "$<TARGET_FILE:${name}>")
    return()
  endif()
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS "${_labels}" TIMEOUT 300)
endfunction()
