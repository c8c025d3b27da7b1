# MockItNow's test suite: GoogleTest executables, one per component, over
# code under test ("cut") built with mockitnow_instrument().

# The code under test, instrumented, in its own translation units so the
# optimiser cannot see through the functions the tests mock.
add_compile_options(-Wall -Wextra)

add_library(mockitnow_cut STATIC
  cut/basics.cpp
  cut/callers.cpp)
target_include_directories(mockitnow_cut PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_instrument(mockitnow_cut)

# Built WITHOUT instrumentation: registering these must fail clearly.
add_library(mockitnow_cut_plain STATIC cut/plain.cpp)
target_include_directories(mockitnow_cut_plain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

set(MOCKITNOW_TEST_LIBS mockitnow_cut mockitnow_cut_plain)

# One executable per component. Extra code under test for a component goes
# in cut/<component>*.cpp and is listed in MOCKITNOW_CUT_<component>.
set(MOCKITNOW_TESTS
  record_replay
  messages
  misuse
  gtest_order
)
foreach(t IN LISTS MOCKITNOW_TESTS)
  set(_srcs test_${t}.cpp)
  if(t STREQUAL "gtest_order")
    list(APPEND _srcs test_gtest_order_b.cpp)
  endif()
  mockitnow_add_gtest(test_${t} SOURCES ${_srcs} LIBS ${MOCKITNOW_TEST_LIBS})
endforeach()

# Without a harness a failure goes to stderr and the process exits non-zero.
add_executable(no_harness no_harness.cpp)
target_link_libraries(no_harness PRIVATE mockitnow_cut MockItNow::MockItNow)
add_test(NAME no_harness.fails_the_process COMMAND no_harness)
set_tests_properties(no_harness.fails_the_process PROPERTIES
  LABELS unit
  PASS_REGULAR_EXPRESSION "Missing call to Basics::Add\\(int, int\\).*exiting with status 1")
add_test(NAME no_harness.exit_status_is_nonzero COMMAND no_harness)
set_tests_properties(no_harness.exit_status_is_nonzero PROPERTIES LABELS unit WILL_FAIL ON)

# Issue 4: the hard cases (label `hardcases`), in their own directory.
add_subdirectory(hardcases)
