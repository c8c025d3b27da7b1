# mockitnow_find_gtest(): GoogleTest and GoogleMock for the ABI being built,
# as GTest::gtest, GTest::gtest_main, GTest::gmock and GTest::gmock_main.
# Installed with MockItNow; find_package(MockItNow) makes it available.
#
#   find_package(MockItNow CONFIG REQUIRED)
#   mockitnow_find_gtest()          # the one line a 32-bit consumer needs
#
# 64-bit: the system's GoogleTest (Debian: libgtest-dev libgmock-dev).
# 32-bit: Debian ships no 32-bit GoogleTest libraries, so the sources in
# /usr/src/googletest (Debian: googletest) are built for the target once per
# toolchain, into MOCKITNOW_GTEST_CACHE_DIR (default <build>/_gtest), and
# imported. 32-bit binaries run under the toolchain's
# CMAKE_CROSSCOMPILING_EMULATOR (qemu-i386), which ctest and
# gtest_discover_tests both honour.
include_guard(GLOBAL)

set(MOCKITNOW_GTEST_CACHE_DIR "${CMAKE_BINARY_DIR}/_gtest" CACHE PATH
  "Where 32-bit GoogleTest builds are kept; build trees that name the same directory share one build per toolchain")
set(MOCKITNOW_GTEST_SOURCE_DIR "/usr/src/googletest" CACHE PATH
  "GoogleTest sources, built for 32-bit targets")

# mockitnow_shared_gtest(<src>): builds GoogleTest from <src> once per
# toolchain into MOCKITNOW_GTEST_CACHE_DIR (Release, installed there) and
# imports it. Every build tree with the same compilers and base flags (the
# debug and release legs of one toolchain, say) reuses that one build
# instead of compiling GoogleTest again. The key names the compiler, its
# version and a hash of everything that changes the objects' ABI.
function(mockitnow_shared_gtest src)
  # The toolchain file counts by its content: an installed copy of the same
  # file finds the same build.
  set(_toolchain "")
  if(CMAKE_TOOLCHAIN_FILE AND EXISTS "${CMAKE_TOOLCHAIN_FILE}")
    file(SHA1 "${CMAKE_TOOLCHAIN_FILE}" _toolchain)
  endif()
  string(SHA1 _hash "${CMAKE_C_COMPILER};${CMAKE_CXX_COMPILER};${CMAKE_CXX_COMPILER_VERSION};${CMAKE_C_FLAGS};${CMAKE_CXX_FLAGS};${CMAKE_EXE_LINKER_FLAGS};${_toolchain};${CMAKE_SYSTEM_PROCESSOR}")
  string(SUBSTRING "${_hash}" 0 12 _hash)
  set(_dir "${MOCKITNOW_GTEST_CACHE_DIR}/${CMAKE_CXX_COMPILER_ID}-${CMAKE_CXX_COMPILER_VERSION}-${CMAKE_SYSTEM_PROCESSOR}-${_hash}")
  set(_stamp "${_dir}/install/.complete")
  file(MAKE_DIRECTORY "${MOCKITNOW_GTEST_CACHE_DIR}")
  # Build trees configured at the same time wait for each other here.
  file(LOCK "${_dir}.lock" GUARD FUNCTION TIMEOUT 1800 RESULT_VARIABLE _lock)
  if(NOT _lock EQUAL 0)
    message(FATAL_ERROR "MockItNow: cannot lock ${_dir}.lock: ${_lock}")
  endif()
  if(NOT EXISTS "${_stamp}")
    message(STATUS "MockItNow: building GoogleTest for ${CMAKE_CXX_COMPILER_ID} ${CMAKE_SYSTEM_PROCESSOR} in ${_dir}")
    file(REMOVE_RECURSE "${_dir}/build" "${_dir}/install")
    set(_args -S "${src}" -B "${_dir}/build" -G "${CMAKE_GENERATOR}"
      "-DCMAKE_MAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}"
      "-DCMAKE_BUILD_TYPE=Release"
      "-DCMAKE_INSTALL_PREFIX=${_dir}/install"
      "-DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}"
      "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
      "-DCMAKE_C_COMPILER_LAUNCHER=${CMAKE_C_COMPILER_LAUNCHER}"
      "-DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
      -DBUILD_GMOCK=ON -DINSTALL_GTEST=ON)
    if(CMAKE_TOOLCHAIN_FILE)
      list(APPEND _args "-DCMAKE_TOOLCHAIN_FILE=${CMAKE_TOOLCHAIN_FILE}")
    endif()
    execute_process(COMMAND "${CMAKE_COMMAND}" ${_args}
      OUTPUT_FILE "${_dir}.configure.log" ERROR_FILE "${_dir}.configure.log"
      RESULT_VARIABLE _rc)
    if(_rc EQUAL 0)
      execute_process(COMMAND "${CMAKE_COMMAND}" --build "${_dir}/build" --target install
        OUTPUT_FILE "${_dir}.build.log" ERROR_FILE "${_dir}.build.log"
        RESULT_VARIABLE _rc)
    endif()
    if(NOT _rc EQUAL 0)
      message(FATAL_ERROR "MockItNow: building GoogleTest from ${src} failed (${_rc}); "
                          "see ${_dir}.configure.log and ${_dir}.build.log")
    endif()
    file(TOUCH "${_stamp}")
  endif()
  find_package(GTest CONFIG REQUIRED PATHS "${_dir}/install" NO_DEFAULT_PATH
               NO_CMAKE_FIND_ROOT_PATH)  # a host path, also when cross-compiling
endfunction()

macro(mockitnow_find_gtest)
  if(CMAKE_SIZEOF_VOID_P EQUAL 8 AND NOT MOCKITNOW_GTEST_FROM_SOURCE)
    find_package(GTest REQUIRED)
  else()
    if(NOT EXISTS "${MOCKITNOW_GTEST_SOURCE_DIR}/CMakeLists.txt")
      message(FATAL_ERROR "MockItNow: a 32-bit GoogleTest needs its sources in "
                          "${MOCKITNOW_GTEST_SOURCE_DIR} (apt-get install googletest)")
    endif()
    mockitnow_shared_gtest("${MOCKITNOW_GTEST_SOURCE_DIR}")
  endif()
  if(NOT TARGET GTest::gmock AND TARGET GTest::GMock)
    add_library(GTest::gmock ALIAS GTest::GMock)
  endif()
endmacro()
