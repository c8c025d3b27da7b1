# GoogleTest for MockItNow's own tests and examples.
#
# Debian ships 64-bit GoogleTest libraries only; for a 32-bit build the
# sources in /usr/src/googletest are compiled for the target instead. 32-bit
# binaries run under the toolchain's CMAKE_CROSSCOMPILING_EMULATOR
# (qemu-i386), which ctest and gtest_discover_tests both honour.
include_guard(GLOBAL)
include(GoogleTest)

set(MOCKITNOW_GTEST_CACHE_DIR "" CACHE PATH
  "Where 32-bit GoogleTest builds are kept and shared between build trees (one per toolchain); empty: build it inside this tree")

# mockitnow_shared_gtest(<src>): builds GoogleTest from <src> once per
# toolchain into MOCKITNOW_GTEST_CACHE_DIR (Release, installed there) and
# imports it. Every build tree with the same compilers and base flags (the
# debug and release legs of one toolchain, say) reuses that one build
# instead of compiling GoogleTest again. The key names the compiler, its
# version and a hash of everything that changes the objects' ABI.
function(mockitnow_shared_gtest src)
  string(SHA1 _hash "${CMAKE_C_COMPILER};${CMAKE_CXX_COMPILER};${CMAKE_CXX_COMPILER_VERSION};${CMAKE_C_FLAGS};${CMAKE_CXX_FLAGS};${CMAKE_EXE_LINKER_FLAGS};${CMAKE_TOOLCHAIN_FILE};${CMAKE_SYSTEM_PROCESSOR}")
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
  find_package(GTest CONFIG REQUIRED PATHS "${_dir}/install" NO_DEFAULT_PATH)
endfunction()

if(CMAKE_SIZEOF_VOID_P EQUAL 8 AND NOT MOCKITNOW_GTEST_FROM_SOURCE)
  find_package(GTest REQUIRED)
else()
  set(_gtest_src "/usr/src/googletest")
  if(NOT EXISTS "${_gtest_src}/CMakeLists.txt")
    message(FATAL_ERROR "MockItNow: 32-bit tests need GoogleTest sources in "
                        "${_gtest_src} (apt-get install googletest)")
  endif()
  if(MOCKITNOW_GTEST_CACHE_DIR)
    mockitnow_shared_gtest("${_gtest_src}")
  else()
    set(BUILD_GMOCK ON CACHE BOOL "" FORCE)
    set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
    add_subdirectory(${_gtest_src} ${CMAKE_BINARY_DIR}/_googletest EXCLUDE_FROM_ALL)
    foreach(_t gtest gtest_main gmock gmock_main)
      if(NOT TARGET GTest::${_t})
        add_library(GTest::${_t} ALIAS ${_t})
      endif()
    endforeach()
  endif()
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
