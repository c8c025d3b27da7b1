# cmake -P script run by install.make_pkg_config (label `install`): installs
# this build into WORK_DIR/prefix, checks the mockitnow.pc it installs, and
# builds and runs this example (examples/make) with only make and pkg-config
# against that prefix, with this build's compiler and flags.
# Variables: BUILD_DIR SOURCE_DIR WORK_DIR CXX_COMPILER COMPILER (gcc|clang)
#   CXX_FLAGS EXE_LINKER_FLAGS INSTALL_LIBDIR [CONFIG EMULATOR EXE_SUFFIX]
#   (EXE_SUFFIX: the program's suffix, where `$(CXX) -dumpmachine` cannot
#   tell it: a cross clang given its target in CXXFLAGS)
cmake_minimum_required(VERSION 3.20)

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "make + pkg-config test: ${step} failed (${rc}): ${ARGN}\n${out}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
set(config_args)
if(CONFIG)
  set(config_args --config ${CONFIG})
endif()
run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} ${config_args})

# Only the installed mockitnow.pc may be found.
set(pcdir ${prefix}/${INSTALL_LIBDIR}/pkgconfig)
if(NOT EXISTS ${pcdir}/mockitnow.pc)
  message(FATAL_ERROR "make + pkg-config test: no ${pcdir}/mockitnow.pc")
endif()
set(ENV{PKG_CONFIG_LIBDIR} ${pcdir})
unset(ENV{PKG_CONFIG_PATH})

# The prefix is the one installed to, and both compilers' flags are there.
run("pkg-config prefix" pkg-config --variable=prefix mockitnow)
string(STRIP "${out}" got)
if(NOT got STREQUAL prefix)
  message(FATAL_ERROR "make + pkg-config test: mockitnow.pc says prefix=${got}, installed to ${prefix}")
endif()
foreach(cc gcc clang)
  run("pkg-config instrument_cflags_${cc}" pkg-config --variable=instrument_cflags_${cc} mockitnow)
  if(NOT out MATCHES "-pg -mfentry" OR NOT out MATCHES "(^| )-g( |$)")
    message(FATAL_ERROR "make + pkg-config test: instrument_cflags_${cc} is '${out}'")
  endif()
endforeach()

# The example, copied so that its objects stay out of the sources.
file(COPY ${SOURCE_DIR}/ DESTINATION ${WORK_DIR}/src PATTERN "*.cmake" EXCLUDE)
set(exe_arg)
if(EXE_SUFFIX)
  set(exe_arg "EXE=${EXE_SUFFIX}")
endif()
run("make check" make -C ${WORK_DIR}/src check
    "CXX=${CXX_COMPILER}" "COMPILER=${COMPILER}" "CXXFLAGS=${CXX_FLAGS}"
    "LDFLAGS=${EXE_LINKER_FLAGS}" "RUN=${EMULATOR}" ${exe_arg})
message(STATUS "${out}")
if(NOT out MATCHES "test_heating: passed")
  message(FATAL_ERROR "make + pkg-config test: the example's test did not report a pass")
endif()
# The code under test really got the hook, and the test did not.
execute_process(COMMAND nm ${WORK_DIR}/src/sensor.o OUTPUT_VARIABLE symbols)
if(NOT symbols MATCHES "U (__fentry__|_penter)")  # _penter: mingw gcc
  message(FATAL_ERROR "make + pkg-config test: sensor.o does not call the hook")
endif()
message(STATUS "make + pkg-config test: built with make and pkg-config and passed")
