# GoogleTest for MockItNow's own tests and examples (mockitnow_find_gtest,
# cmake/MockItNowGoogleTest.cmake), and mockitnow_add_gtest().
include_guard(GLOBAL)
include(GoogleTest)
include(${CMAKE_CURRENT_LIST_DIR}/MockItNowGoogleTest.cmake)
mockitnow_find_gtest()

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
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS "${_labels}" TIMEOUT 300)
endfunction()
