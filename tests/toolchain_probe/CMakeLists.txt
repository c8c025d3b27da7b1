# Configured by tests/CheckToolchainChoice.cmake through an i386 toolchain
# file: fails unless the flags that file chose fit the compiler CMake then
# found (gcc: -fno-pie and -no-pie, which gcc's -mfentry needs on i386;
# clang: neither, it keeps its PIE default).
cmake_minimum_required(VERSION 3.20)
project(MockItNowToolchainProbe C CXX)
if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
  if(NOT CMAKE_C_FLAGS MATCHES "-fno-pie" OR NOT CMAKE_CXX_FLAGS MATCHES "-fno-pie" OR
     NOT CMAKE_EXE_LINKER_FLAGS MATCHES "-no-pie")
    message(FATAL_ERROR "toolchain probe: the compiler is gcc (${CMAKE_C_COMPILER}), but "
                        "the toolchain file did not add -fno-pie / -no-pie: C flags "
                        "'${CMAKE_C_FLAGS}', link flags '${CMAKE_EXE_LINKER_FLAGS}'")
  endif()
elseif(CMAKE_EXE_LINKER_FLAGS MATCHES "-no-pie")
  message(FATAL_ERROR "toolchain probe: the compiler is ${CMAKE_C_COMPILER_ID} "
                      "(${CMAKE_C_COMPILER}), but the toolchain file added gcc's -no-pie")
endif()
message(STATUS "toolchain probe: ${CMAKE_C_COMPILER_ID} ${CMAKE_C_COMPILER}, "
               "C flags '${CMAKE_C_FLAGS}', link flags '${CMAKE_EXE_LINKER_FLAGS}'")
