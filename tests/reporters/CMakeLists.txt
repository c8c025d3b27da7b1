# MockItNow's Catch2 and doctest reporters (<MockItNow/catch2.h>,
# <MockItNow/doctest.h>), ctest label `reporters`. Per framework: a suite
# that passes (a mock answering, record/replay), and a suite that fails on
# purpose whose whole output is compared with a golden file (the MockItNow
# message, the file:line of each failure, usage errors as failed test cases),
# plus a check that the comparison refuses a changed golden.
#
# Both frameworks are header-only, so the suites run on every leg, 32-bit
# ones included; a build of the tests without them is a configure error
# (tools/install-deps installs catch2 and doctest-dev).
find_path(MOCKITNOW_CATCH2_INCLUDE catch2/catch.hpp)
find_path(MOCKITNOW_DOCTEST_INCLUDE doctest/doctest.h)
# A mingw build finds the host's copies (header-only, target-neutral), but
# must not put the host's /usr/include on its include path (glibc's headers
# would shadow the target's): each framework's folder alone is linked into
# a directory of the build tree.
if(WIN32 AND CMAKE_CROSSCOMPILING)
  foreach(_pair "CATCH2|catch2/catch.hpp" "DOCTEST|doctest/doctest.h")
    string(REPLACE "|" ";" _pair "${_pair}")
    list(GET _pair 0 _fw)
    list(GET _pair 1 _hdr)
    if(NOT MOCKITNOW_${_fw}_INCLUDE)
      find_path(_host_${_fw} ${_hdr} NO_CMAKE_FIND_ROOT_PATH)
      if(_host_${_fw})
        get_filename_component(_sub ${_hdr} DIRECTORY)
        file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/host-${_sub})
        file(CREATE_LINK ${_host_${_fw}}/${_sub} ${CMAKE_CURRENT_BINARY_DIR}/host-${_sub}/${_sub}
             SYMBOLIC)
        set(MOCKITNOW_${_fw}_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/host-${_sub})
      endif()
    endif()
  endforeach()
endif()
foreach(_fw CATCH2 DOCTEST)
  if(NOT MOCKITNOW_${_fw}_INCLUDE)
    if(_fw STREQUAL "CATCH2")
      set(_what "Catch2 v2 (catch2/catch.hpp; Debian/Ubuntu: apt-get install catch2)")
    else()
      set(_what "doctest (doctest/doctest.h; Debian/Ubuntu: apt-get install doctest-dev)")
    endif()
    message(FATAL_ERROR "MockItNow's reporter tests need ${_what}; tools/install-deps "
                        "installs it, or configure with -DMOCKITNOW_BUILD_TESTS=OFF")
  endif()
endforeach()

set(_rep_dir ${CMAKE_CURRENT_SOURCE_DIR})
# name|framework include|exit status of the failing suite
# (Catch2 exits with the number of failed assertions, doctest with 1).
foreach(_case "catch2|CATCH2|5" "doctest|DOCTEST|1")
  string(REPLACE "|" ";" _case "${_case}")
  list(GET _case 0 _fw)
  list(GET _case 1 _inc)
  list(GET _case 2 _failing_status)
  foreach(_suite ${_fw} ${_fw}_failing)
    add_executable(test_${_suite} test_${_suite}.cpp)
    # The code under test of the core tests: mockitnow_cut is instrumented
    # (mockitnow_test_instrument in tests/CMakeLists.txt), mockitnow_cut_plain not.
    target_link_libraries(test_${_suite} PRIVATE mockitnow_cut mockitnow_cut_plain
                                                 MockItNow::MockItNow)
    target_include_directories(test_${_suite} PRIVATE ${MOCKITNOW_${_inc}_INCLUDE})
  endforeach()
  add_test(NAME reporters.${_fw}.passing COMMAND test_${_fw})
  set(_golden_args
    -DPROGRAM=$<TARGET_FILE:test_${_fw}_failing>
    "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}"
    -DEXPECTED=${_failing_status}
    -DGOLDEN=${_rep_dir}/${_fw}_failing.golden
    -DMARKERS=${_rep_dir}/failing_cases.h
    -DROOT=${PROJECT_SOURCE_DIR})
  add_test(NAME reporters.${_fw}.failures
    COMMAND ${CMAKE_COMMAND} ${_golden_args} -P ${_rep_dir}/CheckGolden.cmake)
  add_test(NAME reporters.${_fw}.golden_refuses_a_change
    COMMAND ${CMAKE_COMMAND} ${_golden_args} -DMUTATE=ON
            "-DMUTATE_FROM=Missing call to" "-DMUTATE_TO=Missing call of"
            -P ${_rep_dir}/CheckGolden.cmake)
  set_tests_properties(reporters.${_fw}.passing reporters.${_fw}.failures
                       reporters.${_fw}.golden_refuses_a_change
                       PROPERTIES LABELS reporters TIMEOUT 120)
endforeach()

# The README's "Using it with…" blocks are these suites' files (and
# examples/make/Makefile): each block must be its file, byte for byte.
add_test(NAME readme.blocks_match_tested_files
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
          -P ${PROJECT_SOURCE_DIR}/tests/CheckReadmeBlocks.cmake)
set_tests_properties(readme.blocks_match_tested_files PROPERTIES LABELS reporters)
