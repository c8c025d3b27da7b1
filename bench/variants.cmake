# bench_variant(<name> <mode> [KEEP_INLINING]): one build of the benchmark
# subject (and whatever else BENCH_VARIANT_SOURCES lists) as bench_<name>,
# with BENCH_VARIANT=<name> naming its copies. <mode>: NONE, FENTRY,
# PATCHABLE or CYG (-finstrument-functions). Shared by bench/ and bench/win64.
function(bench_variant name mode)
  add_library(bench_${name} STATIC ${BENCH_VARIANT_SOURCES})
  target_compile_definitions(bench_${name} PRIVATE BENCH_VARIANT=${name})
  target_include_directories(bench_${name} PRIVATE ${_src})
  if(mode STREQUAL "FENTRY")
    mockitnow_instrument(bench_${name} ${ARGN})
  elseif(mode STREQUAL "PATCHABLE")
    mockitnow_instrument(bench_${name} PATCHABLE ${ARGN})
  elseif(mode STREQUAL "CYG")
    target_compile_options(bench_${name} PRIVATE -finstrument-functions)
  endif()
endfunction()
