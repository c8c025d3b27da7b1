# The i386 toolchain file decides gcc's flags before CMake has found a
# compiler, so it must guess the compiler CMake will find. A user who names
# none (the README's `cmake --toolchain .../i386-linux.cmake`) gets cc and
# c++, which are gcc on Debian. Configures tests/toolchain_probe three or four ways
# and lets the probe check the flags against the compiler it got: no
# compiler named, CC/CXX naming clang, CC/CXX naming gcc, and (where it is
# installed) ccache's link named gcc.
#   cmake -DTOOLCHAIN=<file> -DPROBE=<dir> -DWORK_DIR=<dir> -P CheckToolchainChoice.cmake
cmake_minimum_required(VERSION 3.20)
function(probe name expected_id)
  set(build ${WORK_DIR}/${name})
  file(REMOVE_RECURSE ${build})
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env --unset=CC --unset=CXX ${ARGN}
            ${CMAKE_COMMAND} -S ${PROBE} -B ${build} --toolchain ${TOOLCHAIN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "toolchain choice (${name}): configure failed (${rc}):\n${out}\n${err}")
  endif()
  if(NOT out MATCHES "toolchain probe: ${expected_id} ")
    message(FATAL_ERROR "toolchain choice (${name}): expected ${expected_id}:\n${out}")
  endif()
  string(REGEX MATCH "toolchain probe: [^\n]*" line "${out}")
  message(STATUS "${name}: ${line}")
endfunction()
execute_process(COMMAND cc --version OUTPUT_VARIABLE cc_version ERROR_QUIET)
if(cc_version MATCHES "clang")
  probe(no_compiler_named Clang)
else()
  probe(no_compiler_named GNU)
endif()
probe(cc_is_clang Clang CC=clang CXX=clang++)
probe(cc_is_gcc GNU CC=gcc CXX=g++)
# A compiler cache's link named gcc (Debian's ccache package) leads to ccache.
if(EXISTS /usr/lib/ccache/gcc AND EXISTS /usr/lib/ccache/g++)
  probe(cc_is_a_ccache_link GNU CC=/usr/lib/ccache/gcc CXX=/usr/lib/ccache/g++)
else()
  message(STATUS "cc_is_a_ccache_link: not run, /usr/lib/ccache/gcc is not installed")
endif()
