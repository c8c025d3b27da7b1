# The Win64 column of the bench: the per-call benchmarks that mean something
# under wine (it runs x86-64 code natively, so a ratio measured there is the
# hardware's), built with a mingw-w64 toolchain file and run by
# `bench/run --win64`. Google Benchmark has no mingw build on this machine,
# so ratios.cpp times the same subjects (../src/subject.cpp, one copy per
# hook, as in ../CMakeLists.txt) with its own loop and prints each as a
# ratio to BM_Plain and to BM_HippoMocksFree, measured in the same run.
cmake_minimum_required(VERSION 3.20)
project(MockItNowBenchWin64 LANGUAGES C CXX ASM)

if(NOT WIN32)
  message(FATAL_ERROR "bench/win64 is built with a Windows toolchain file "
    "(cmake/toolchains/win64-mingw-gcc.cmake); bench/run --win64 does that")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(MOCKITNOW_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(MOCKITNOW_BUILD_EXAMPLES OFF CACHE BOOL "" FORCE)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../.. ${CMAKE_BINARY_DIR}/MockItNow)

# HippoMocks is header-only; only its own folder is put on the include path
# (the host's /usr/include would hide mingw's C library).
find_path(HIPPOMOCKS_INCLUDE_DIR HippoMocks/hippomocks.h NO_CMAKE_FIND_ROOT_PATH)
if(NOT HIPPOMOCKS_INCLUDE_DIR)
  message(FATAL_ERROR "bench/win64: HippoMocks not found (HippoMocks/hippomocks.h); "
    "install it with tools/install-deps (Debian package hippomocks)")
endif()

set(_src ${CMAKE_CURRENT_SOURCE_DIR}/../src)
set(BENCH_VARIANT_SOURCES ${_src}/subject.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/../variants.cmake)  # bench_variant()
bench_variant(plain NONE)
bench_variant(idle FENTRY KEEP_INLINING)
bench_variant(patch PATCHABLE KEEP_INLINING)
bench_variant(mocked FENTRY KEEP_INLINING)
bench_variant(fast PATCHABLE KEEP_INLINING)

add_executable(mockitnow_bench_win64 ratios.cpp ${_src}/peer_subject.cpp)
target_include_directories(mockitnow_bench_win64 PRIVATE ${_src})
target_include_directories(mockitnow_bench_win64 SYSTEM PRIVATE
  ${HIPPOMOCKS_INCLUDE_DIR}/HippoMocks)
target_link_libraries(mockitnow_bench_win64 PRIVATE
  bench_plain bench_idle bench_patch bench_mocked bench_fast MockItNow::MockItNow)
