# MockItNow's benchmark suite: its own CMake project, never part of the unit
# tests. Build and run it with bench/run (Release, -O2).
#
# The function every micro-benchmark calls, `int Subject_<variant>(int)`,
# lives in src/subject.cpp, compiled once per variant into its own library:
#   plain      no instrumentation                        (BM_Plain, BM_Virtual)
#   idle       -pg -mfentry                              (BM_Idle, BM_ActiveUnmocked)
#   patch      -fpatchable-function-entry=5 (PATCHABLE)  (BM_IdlePatchable)
#   mocked     -pg -mfentry                              (BM_MockedReturn, BM_Replay*, BM_Spy)
#   fast       PATCHABLE, registered with SetFastRedirect (BM_MockedReturnFast,
#              BM_ReplayStrictFast)
# The workload (src/workload.cpp) is compiled four times the same way, plus
# -finstrument-functions with empty hooks (src/cyg_hooks.cpp, uninstrumented).
# The peers (src/peer_*.cpp, uninstrumented): Google Mock, HippoMocks and
# trompeloeil, all required (tools/install-deps installs them).
cmake_minimum_required(VERSION 3.20)
project(MockItNowBench LANGUAGES C CXX ASM)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

set(MOCKITNOW_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(MOCKITNOW_BUILD_EXAMPLES OFF CACHE BOOL "" FORCE)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. ${CMAKE_BINARY_DIR}/MockItNow)

find_package(benchmark REQUIRED)
find_package(GTest REQUIRED)
if(NOT TARGET GTest::gmock AND TARGET GTest::GMock)
  add_library(GTest::gmock ALIAS GTest::GMock)
endif()

# The peers MockItNow is measured against (BM_HippoMocks*, BM_Trompeloeil),
# beside Google Mock. Both are required: a bench without them would print
# ratios to nothing, so a missing one stops the configure with the fix.
find_path(HIPPOMOCKS_INCLUDE_DIR HippoMocks/hippomocks.h)
if(NOT HIPPOMOCKS_INCLUDE_DIR)
  message(FATAL_ERROR "bench: HippoMocks not found (HippoMocks/hippomocks.h); "
    "install it with tools/install-deps (Debian package hippomocks) or set "
    "HIPPOMOCKS_INCLUDE_DIR to the directory that holds HippoMocks/")
endif()
find_package(trompeloeil CONFIG QUIET)
if(NOT TARGET trompeloeil::trompeloeil)
  message(FATAL_ERROR "bench: trompeloeil not found (its CMake package); "
    "install it with tools/install-deps (Debian package libtrompeloeil-cpp-dev) "
    "or set trompeloeil_DIR")
endif()

set(_src ${CMAKE_CURRENT_SOURCE_DIR}/src)

# bench_variant(<name> <mode> [KEEP_INLINING]): one build of the subject and
# the workload. The variants that measure a hook's cost (idle, patch, mocked)
# keep the compiler's inlining, so they differ from `plain` by the hook only;
# *_policy are the same hooks with mockitnow_instrument()'s default inlining
# policy, which is what BM_Workload/*_default_policy prices.
set(BENCH_VARIANT_SOURCES ${_src}/subject.cpp ${_src}/workload.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/variants.cmake)  # bench_variant()
bench_variant(plain NONE)
bench_variant(idle FENTRY KEEP_INLINING)
bench_variant(patch PATCHABLE KEEP_INLINING)
bench_variant(mocked FENTRY KEEP_INLINING)
bench_variant(cyg CYG)
bench_variant(idle_policy FENTRY)
bench_variant(patch_policy PATCHABLE)
bench_variant(fast PATCHABLE KEEP_INLINING)

# 1000 instrumented functions for BM_ActiveUnmocked.
add_library(bench_many STATIC ${_src}/many.cpp)
mockitnow_instrument(bench_many)

# Uninstrumented helpers: virtual-call targets, the empty cyg hooks.
add_library(bench_plain_helpers STATIC ${_src}/virtual.cpp ${_src}/cyg_hooks.cpp)
target_include_directories(bench_plain_helpers PRIVATE ${_src})

# Peers, uninstrumented, each in its own translation unit (their macros clash);
# an OBJECT library, so their BENCHMARK registrations are linked in.
add_library(bench_peers OBJECT ${_src}/peer_hippomocks.cpp ${_src}/peer_trompeloeil.cpp
  ${_src}/peer_subject.cpp)
target_include_directories(bench_peers PRIVATE ${_src} ${HIPPOMOCKS_INCLUDE_DIR})
target_link_libraries(bench_peers PRIVATE trompeloeil::trompeloeil benchmark::benchmark)

add_executable(mockitnow_bench ${_src}/bench_main.cpp)
target_include_directories(mockitnow_bench PRIVATE ${_src})
target_link_libraries(mockitnow_bench PRIVATE
  bench_plain bench_idle bench_patch bench_mocked bench_cyg bench_idle_policy bench_patch_policy bench_fast
  bench_many bench_plain_helpers bench_peers
  MockItNow::MockItNow GTest::gmock benchmark::benchmark)
