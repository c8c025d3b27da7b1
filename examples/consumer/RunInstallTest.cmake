# cmake -P script run by the consumer tests (label `install`): a project
# that uses MockItNow the way a user's would is configured, built and its
# tests run, with the compilers, flags and toolchain of this build.
#
# MODE:
#   (empty)          cmake --install BUILD_DIR into WORK_DIR/prefix, then
#                    find_package(MockItNow) from there (and only there); a
#                    TOOLCHAIN_FILE is taken from the installed package
#                    (lib/cmake/MockItNow/toolchains/), so the installed copy
#                    is what a 32-bit consumer is tested with
#   m32-pie          the same install, consumed by a 32-bit project without the
#                    toolchain file: plain -m32 and a position-independent
#                    executable (-fPIE -pie), tests run under EMULATOR; the
#                    executable must really be a PIE
#   add_subdirectory MockItNow's sources (SOURCE_DIR) added to the consumer
#   fetchcontent     FetchContent from SOURCE_DIR as a git URL, at its HEAD
#   shared           the install, with the code under test as a shared library
#                    (-DCONSUMER_SHARED=ON; on Windows a DLL carrying
#                    MockItNow::Hook), which must really be one
#   c-only           the install, consumed by a C-only project (CONSUMER_SOURCE_DIR
#                    is examples/consumer_c): mockitnow_instrument() on a C
#                    library, whose objects must then call the hook
# WITH_GTEST: the consumer also builds its Google Test test through
# mockitnow_find_gtest().
# Variables: BUILD_DIR SOURCE_DIR CONSUMER_SOURCE_DIR WORK_DIR GENERATOR
#   BUILD_TYPE CONFIG C_COMPILER CXX_COMPILER CXX_FLAGS CXX_FLAGS_CONFIG
#   EXE_LINKER_FLAGS TOOLCHAIN_FILE CTEST_COMMAND INSTALL_LIBDIR
#   [MODE EMULATOR WITH_GTEST GTEST_CACHE_DIR NM]
cmake_minimum_required(VERSION 3.20)

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer test (${MODE}): ${step} failed (${rc}): ${ARGN}")
  endif()
endfunction()

set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/consumer-build)
file(REMOVE_RECURSE ${WORK_DIR})

set(config_args)
if(CONFIG)
  set(config_args --config ${CONFIG})
endif()
set(from_install ON)
if(MODE STREQUAL "add_subdirectory" OR MODE STREQUAL "fetchcontent")
  set(from_install OFF)
endif()
if(from_install)
  run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} ${config_args})
endif()

string(TOUPPER "${BUILD_TYPE}" build_type_upper)
set(configure_args
  -S ${CONSUMER_SOURCE_DIR} -B ${build} -G ${GENERATOR}
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
  -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
  -DCMAKE_C_COMPILER=${C_COMPILER})
if(NOT MODE STREQUAL "c-only")
  list(APPEND configure_args -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()
if(from_install)
  list(APPEND configure_args -DCMAKE_PREFIX_PATH=${prefix})
endif()
if(MODE STREQUAL "m32-pie")
  list(APPEND configure_args
    "-DCMAKE_C_FLAGS=-m32 -fPIE" "-DCMAKE_CXX_FLAGS=-m32 -fPIE"
    "-DCMAKE_EXE_LINKER_FLAGS=-m32 -pie"
    "-DCMAKE_CROSSCOMPILING_EMULATOR=${EMULATOR}")
else()
  list(APPEND configure_args "-DCMAKE_C_FLAGS=${CXX_FLAGS}" "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}"
                             "-DCMAKE_EXE_LINKER_FLAGS=${EXE_LINKER_FLAGS}")
  if(build_type_upper)
    list(APPEND configure_args "-DCMAKE_CXX_FLAGS_${build_type_upper}=${CXX_FLAGS_CONFIG}"
                               "-DCMAKE_C_FLAGS_${build_type_upper}=${CXX_FLAGS_CONFIG}")
  endif()
  if(TOOLCHAIN_FILE)
    set(toolchain ${TOOLCHAIN_FILE})
    if(from_install)
      get_filename_component(toolchain_name "${TOOLCHAIN_FILE}" NAME)
      set(toolchain ${prefix}/${INSTALL_LIBDIR}/cmake/MockItNow/toolchains/${toolchain_name})
      if(NOT EXISTS "${toolchain}")
        message(FATAL_ERROR "consumer test: the package does not install ${toolchain_name} "
                            "(looked for ${toolchain})")
      endif()
    endif()
    list(APPEND configure_args -DCMAKE_TOOLCHAIN_FILE=${toolchain})
  endif()
endif()
if(MODE STREQUAL "add_subdirectory")
  list(APPEND configure_args -DCONSUMER_MOCKITNOW_SOURCE=${SOURCE_DIR})
elseif(MODE STREQUAL "fetchcontent")
  execute_process(COMMAND git -C ${SOURCE_DIR} rev-parse HEAD
                  RESULT_VARIABLE rc OUTPUT_VARIABLE head OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer test (fetchcontent): ${SOURCE_DIR} is not a git checkout")
  endif()
  list(APPEND configure_args -DCONSUMER_MOCKITNOW_GIT=${SOURCE_DIR}
                             -DCONSUMER_MOCKITNOW_GIT_TAG=${head})
endif()
if(MODE STREQUAL "shared")
  list(APPEND configure_args -DCONSUMER_SHARED=ON)
endif()
if(WITH_GTEST)
  list(APPEND configure_args -DCONSUMER_WITH_GTEST=ON)
  if(GTEST_CACHE_DIR)
    # A 32-bit GoogleTest this machine already built for the same toolchain
    # is found there instead of being compiled again.
    list(APPEND configure_args -DMOCKITNOW_GTEST_CACHE_DIR=${GTEST_CACHE_DIR})
  endif()
endif()
run("configure consumer" ${CMAKE_COMMAND} ${configure_args})

if(from_install)
  # The package must come from the prefix, not from anywhere else.
  file(STRINGS ${build}/CMakeCache.txt found REGEX "^MockItNow_DIR:")
  string(REGEX REPLACE "^[^=]*=" "" found "${found}")
  file(REAL_PATH "${found}" found)
  file(REAL_PATH "${prefix}" real_prefix)
  string(FIND "${found}" "${real_prefix}/" at)
  if(NOT at EQUAL 0)
    message(FATAL_ERROR "consumer test: MockItNow found in '${found}', not under ${prefix}")
  endif()
endif()

run("build consumer" ${CMAKE_COMMAND} --build ${build} --parallel 2 ${config_args})

if(MODE STREQUAL "c-only")
  # No C++ here, so no test to run: the C library's functions must call
  # the hook (an undefined __fentry__ in its objects; mingw gcc: _penter).
  file(GLOB_RECURSE lib LIST_DIRECTORIES false ${build}/libcparse.a)
  if(NOT lib)
    message(FATAL_ERROR "consumer test (c-only): no libcparse.a under ${build}")
  endif()
  execute_process(COMMAND ${NM} ${lib} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT symbols MATCHES "U (__fentry__|_penter)")
    message(FATAL_ERROR "consumer test (c-only): ${lib} does not call __fentry__:\n${symbols}")
  endif()
  message(STATUS "consumer test (c-only): the C library is instrumented")
  return()
endif()

if(MODE STREQUAL "shared")
  file(GLOB_RECURSE lib LIST_DIRECTORIES false ${build}/*greeting.dll ${build}/libgreeting.so)
  if(NOT lib)
    message(FATAL_ERROR "consumer test (shared): no greeting DLL or libgreeting.so under ${build}")
  endif()
endif()

if(MODE STREQUAL "m32-pie")
  # ELF e_type at offset 16: 3 (ET_DYN) for a PIE, 2 (ET_EXEC) otherwise.
  file(GLOB_RECURSE exe LIST_DIRECTORIES false ${build}/consumer_test)
  if(NOT exe)
    message(FATAL_ERROR "consumer test: no consumer_test under ${build}")
  endif()
  list(GET exe 0 exe)
  file(READ "${exe}" elf_type OFFSET 16 LIMIT 1 HEX)
  if(NOT elf_type STREQUAL "03")
    message(FATAL_ERROR "consumer test: ${exe} is not a PIE (ELF type ${elf_type})")
  endif()
endif()

run("run consumer test" ${CTEST_COMMAND} --test-dir ${build} --output-on-failure
    --no-tests=error ${config_args})
message(STATUS "consumer test (${MODE}): consumer built and passed")
