# A C-only project (no C++ compiler enabled) that instruments its C library
# with an installed MockItNow, as a C code base would before its C++ tests
# link it. The install test (label `install`, MODE c-only) builds it and
# checks that the library's functions call the hook.
cmake_minimum_required(VERSION 3.20)
project(MockItNowConsumerC LANGUAGES C)

find_package(MockItNow CONFIG REQUIRED)

add_library(cparse STATIC cparse.c)
target_include_directories(cparse PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_instrument(cparse)
