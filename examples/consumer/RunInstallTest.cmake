# cmake -P script run by the ctest test install.consumer_builds_against_installed_package:
#   1. cmake --install BUILD_DIR --prefix WORK_DIR/prefix
#   2. configure CONSUMER_SOURCE_DIR against that prefix with the same
#      compilers, flags and toolchain, build it, run its test.
# Variables: BUILD_DIR CONSUMER_SOURCE_DIR WORK_DIR GENERATOR BUILD_TYPE CONFIG
#   C_COMPILER CXX_COMPILER CXX_FLAGS CXX_FLAGS_CONFIG EXE_LINKER_FLAGS TOOLCHAIN_FILE
#   CTEST_COMMAND
cmake_minimum_required(VERSION 3.20)

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: ${step} failed (${rc}): ${ARGN}")
  endif()
endfunction()

set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/consumer-build)
file(REMOVE_RECURSE ${WORK_DIR})

set(config_args)
if(CONFIG)
  set(config_args --config ${CONFIG})
endif()
run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} ${config_args})

string(TOUPPER "${BUILD_TYPE}" build_type_upper)
set(configure_args
  -S ${CONSUMER_SOURCE_DIR} -B ${build} -G ${GENERATOR}
  -DCMAKE_PREFIX_PATH=${prefix}
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
  -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
  -DCMAKE_C_COMPILER=${C_COMPILER}
  -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
  "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}"
  "-DCMAKE_EXE_LINKER_FLAGS=${EXE_LINKER_FLAGS}")
if(build_type_upper)
  list(APPEND configure_args "-DCMAKE_CXX_FLAGS_${build_type_upper}=${CXX_FLAGS_CONFIG}")
endif()
if(TOOLCHAIN_FILE)
  list(APPEND configure_args -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN_FILE})
endif()
run("configure consumer" ${CMAKE_COMMAND} ${configure_args})

# The package must come from the prefix, not from anywhere else.
file(STRINGS ${build}/CMakeCache.txt found REGEX "^MockItNow_DIR:")
string(REGEX REPLACE "^[^=]*=" "" found "${found}")
file(REAL_PATH "${found}" found)
file(REAL_PATH "${prefix}" real_prefix)
string(FIND "${found}" "${real_prefix}/" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "install test: MockItNow found in '${found}', not under ${prefix}")
endif()

run("build consumer" ${CMAKE_COMMAND} --build ${build} --parallel 2 ${config_args})
run("run consumer test" ${CTEST_COMMAND} --test-dir ${build} --output-on-failure
    ${config_args})
message(STATUS "install test: consumer built and passed against ${prefix}")
