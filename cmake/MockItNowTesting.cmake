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
