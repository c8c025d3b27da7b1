# cmake -P script (test bench.builds_and_runs): the benchmark suite, its own
# CMake project, configures and builds with this build's compilers, and every
# benchmark whose name issue-tracked checks rely on runs once without an error
# (a mock that did not answer, a replay that reported failures). Timings are
# bench/run's business: here each runs for a few milliseconds.
# With TOOLCHAIN_FILE (test bench.win64_builds_and_runs): bench/win64, the
# Win64 column, built with that toolchain and run --quick under EMULATOR.
# Variables: SOURCE_DIR, WORK_DIR, C_COMPILER, CXX_COMPILER, LAUNCHER
#   [TOOLCHAIN_FILE EMULATOR]
cmake_minimum_required(VERSION 3.20)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "bench smoke: ${what} failed (${rc})\n${out}\n${err}")
  endif()
endfunction()

if(TOOLCHAIN_FILE)
  run("configure" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/bench/win64 -B ${WORK_DIR}
      -DCMAKE_BUILD_TYPE=Release --toolchain ${TOOLCHAIN_FILE}
      -DCMAKE_C_COMPILER_LAUNCHER=${LAUNCHER} -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
  run("build" ${CMAKE_COMMAND} --build ${WORK_DIR} -j2)
  execute_process(COMMAND ${EMULATOR} ${WORK_DIR}/mockitnow_bench_win64.exe --quick
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "bench smoke (win64): the benchmarks failed (${rc})\n${out}\n${err}")
  endif()
  foreach(name BM_Plain BM_Idle BM_IdlePatchable BM_MockedReturn BM_MockedReturnFast
               BM_ReplayStrict BM_HippoMocksFree)
    if(NOT out MATCHES "\n${name} +[0-9.]+ +[0-9.]+ +[0-9.]+")
      message(FATAL_ERROR "bench smoke (win64): no figures for ${name}:\n${out}")
    endif()
  endforeach()
  message(STATUS "bench smoke (win64):\n${out}")
  return()
endif()

run("configure" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/bench -B ${WORK_DIR} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
    "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG" "-DCMAKE_C_FLAGS_RELEASE=-O2 -DNDEBUG"
    -DCMAKE_C_COMPILER_LAUNCHER=${LAUNCHER} -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
run("build" ${CMAKE_COMMAND} --build ${WORK_DIR} -j2)

set(names BM_MockedReturn BM_MockedReturnFast BM_MockedReturnDeep BM_ReplayStrict BM_ReplayStrictFast
          BM_ReplayIgnoreArgs BM_Spy BM_GMock BM_GMockNiceOnCall BM_HippoMocksFree
          BM_HippoMocksInterface BM_HippoMocksReplay BM_Trompeloeil)
list(JOIN names "|" filter)
set(json ${WORK_DIR}/smoke.json)
run("the benchmarks" ${WORK_DIR}/mockitnow_bench "--benchmark_filter=^(${filter})(/|$)"
    --benchmark_min_time=0.01 --benchmark_out=${json} --benchmark_out_format=json)
file(READ ${json} report)
foreach(name IN LISTS names)
  if(NOT report MATCHES "\"name\": \"${name}[\"/]")
    message(FATAL_ERROR "bench smoke: ${name} did not run")
  endif()
endforeach()
if(report MATCHES "\"error_occurred\": true")
  string(REGEX MATCH "\"name\": \"[^\"]*\",[^}]*\"error_occurred\": true[^}]*" bad "${report}")
  message(FATAL_ERROR "bench smoke: a benchmark reported an error:\n${bad}")
endif()
list(LENGTH names n)
message(STATUS "bench smoke: ${n} benchmarks ran without an error")
