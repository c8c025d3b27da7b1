# GoogleTest for MockItNow's own tests and examples.
#
# Debian ships 64-bit GoogleTest libraries only; for a 32-bit build the
# sources in /usr/src/googletest are compiled for the target instead. 32-bit
# binaries run under the toolchain's CMAKE_CROSSCOMPILING_EMULATOR
# (qemu-i386), which ctest and gtest_discover_tests both honour.
include_guard(GLOBAL)
include(GoogleTest)

if(CMAKE_SIZEOF_VOID_P EQUAL 8 AND NOT MOCKITNOW_GTEST_FROM_SOURCE)
  find_package(GTest REQUIRED)
else()
  set(_gtest_src "/usr/src/googletest")
  if(NOT EXISTS "${_gtest_src}/CMakeLists.txt")
    message(FATAL_ERROR "MockItNow: 32-bit tests need GoogleTest sources in "
                        "${_gtest_src} (apt-get install googletest)")
  endif()
  set(BUILD_GMOCK ON CACHE BOOL "" FORCE)
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  add_subdirectory(${_gtest_src} ${CMAKE_BINARY_DIR}/_googletest EXCLUDE_FROM_ALL)
  foreach(_t gtest gtest_main gmock gmock_main)
    if(NOT TARGET GTest::${_t})
      add_library(GTest::${_t} ALIAS ${_t})
    endif()
  endforeach()
endif()
if(NOT TARGET GTest::gmock AND TARGET GTest::GMock)
  add_library(GTest::gmock ALIAS GTest::GMock)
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
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS "${_labels}" TIMEOUT 300)
endfunction()
