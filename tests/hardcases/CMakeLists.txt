# The hard cases: bit-exact floating point, FP environment, an ABI
# corpus, optimiser hazards and exceptions. ctest label `hardcases`.
#
# Code under test lives in cut/ and is instrumented; each test file's driver
# calls it from another (uninstrumented) translation unit.

set(_hc_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(_hc_x86 OFF)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|i.86" OR CMAKE_SIZEOF_VOID_P EQUAL 4)
  set(_hc_x86 ON)
endif()
set(_hc_64 OFF)
if(CMAKE_SIZEOF_VOID_P EQUAL 8)
  set(_hc_64 ON)
endif()

# ---- 4.1 floating point --------------------------------------------------------
add_library(hc_cut_fp STATIC cut/fp.cpp cut/fp_avx.cpp)
set_source_files_properties(cut/fp_avx.cpp PROPERTIES COMPILE_OPTIONS "-mavx")
# __m512d: run on x86-64 when the CPU has AVX-512F; on i386 (whose thunk
# does not keep zmm registers) registering it must be refused, so it is
# built there too but never called (qemu-i386 has no AVX-512).
target_sources(hc_cut_fp PRIVATE cut/fp_avx512.cpp)
set_source_files_properties(cut/fp_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f")
target_include_directories(hc_cut_fp PUBLIC ${_hc_dir} ${_hc_dir}/..)
mockitnow_test_instrument(hc_cut_fp)

set(_hc_fp_srcs test_fp.cpp fp_avx_driver.cpp)
if(_hc_64)
  # Same driver source, AVX-512 variant.
  configure_file(fp_avx_driver.cpp ${CMAKE_CURRENT_BINARY_DIR}/fp_avx512_driver.cpp COPYONLY)
  list(APPEND _hc_fp_srcs ${CMAKE_CURRENT_BINARY_DIR}/fp_avx512_driver.cpp)
  set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/fp_avx512_driver.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx512f" COMPILE_DEFINITIONS HC_AVX512)
endif()
# The drivers come last on the link line so that inline functions they share
# with test_fp.cpp are taken from test_fp.cpp (built without -mavx).
set_source_files_properties(fp_avx_driver.cpp PROPERTIES COMPILE_OPTIONS "-mavx")
mockitnow_add_gtest(test_hc_fp SOURCES ${_hc_fp_srcs} LIBS hc_cut_fp LABELS hardcases)
target_include_directories(test_hc_fp PRIVATE ${_hc_dir} ${_hc_dir}/..)
if(NOT _hc_64)
  # The i386 refusal test names a 64-byte vector signature without -mavx512f.
  set_source_files_properties(test_fp.cpp PROPERTIES COMPILE_OPTIONS "-Wno-psabi")
endif()

# ---- 4.2 FP environment --------------------------------------------------------
add_library(hc_cut_fpenv STATIC cut/fpenv.cpp)
target_include_directories(hc_cut_fpenv PUBLIC ${_hc_dir} ${_hc_dir}/..)
mockitnow_test_instrument(hc_cut_fpenv)
mockitnow_add_gtest(test_hc_fpenv SOURCES test_fpenv.cpp LIBS hc_cut_fpenv LABELS hardcases)

# ---- 4.3 ABI corpus ------------------------------------------------------------
# (With clang on Windows linked by lld: MOCKITNOW_MOCKABLE, see tests/CMakeLists.txt.)
add_library(hc_cut_abi STATIC cut/abi.cpp cut/abi_tail.cpp cut/abi_tail2.cpp)
target_link_libraries(hc_cut_abi PUBLIC MockItNow::MockItNow)  # MOCKITNOW_MOCKABLE
target_include_directories(hc_cut_abi PUBLIC ${_hc_dir} ${_hc_dir}/..)
mockitnow_test_instrument(hc_cut_abi)
mockitnow_add_gtest(test_hc_abi
  SOURCES test_abi.cpp test_abi_aggregates.cpp test_abi_memory.cpp test_abi_misc.cpp test_abi_calls.cpp LIBS hc_cut_abi LABELS hardcases)
mockitnow_link_mockable(test_hc_abi)

# Variadic functions are refused at compile time, with a message saying so.
add_test(NAME hardcases.variadic_refused_at_compile_time
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -DMOCKITNOW_NO_GTEST
          -I${PROJECT_SOURCE_DIR} -I${_hc_dir} ${_hc_dir}/variadic_refused.cpp)
set_tests_properties(hardcases.variadic_refused_at_compile_time PROPERTIES
  LABELS hardcases
  PASS_REGULAR_EXPRESSION "MockItNow: a variadic function \\(one declared with \\.\\.\\.\\) cannot be mocked")

# ---- 4.4 optimiser hazards -----------------------------------------------------
# (Not on Windows yet: the hazard suite reads exit statuses with POSIX's
# wait macros, and the linker ICF case needs gold. See tests/CMakeLists.txt.)
if(NOT WIN32)
# Always -O2 (also on the debug legs): the hazards are the optimiser's.
add_library(hc_cut_hazards STATIC cut/hz_same_tu.cpp cut/hz_callers.cpp cut/hz_icf.cpp
                                  cut/hz_icf_on.cpp cut/hz_clones_on.cpp)
target_include_directories(hc_cut_hazards PUBLIC ${_hc_dir} ${_hc_dir}/..)
target_link_libraries(hc_cut_hazards PUBLIC MockItNow::MockItNow)  # MOCKITNOW_MOCKABLE
# The hazards are the compiler's own choices: keep its inlining (the
# default policy would hide same-TU inlining and gcc's partial inlining).
mockitnow_test_instrument(hc_cut_hazards KEEP_INLINING)
set_source_files_properties(cut/hz_same_tu.cpp cut/hz_callers.cpp cut/hz_icf.cpp
  PROPERTIES COMPILE_OPTIONS "-O2")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(cut/hz_icf_on.cpp PROPERTIES COMPILE_OPTIONS "-O2;-fipa-icf")
  set_source_files_properties(cut/hz_clones_on.cpp PROPERTIES
    COMPILE_OPTIONS "-O2;-fipa-cp-clone;-fpartial-inlining")
else()
  set_source_files_properties(cut/hz_icf_on.cpp PROPERTIES COMPILE_OPTIONS "-O2")
  set_source_files_properties(cut/hz_clones_on.cpp PROPERTIES COMPILE_OPTIONS "-O3")
endif()
add_library(hc_cut_hazards_plain STATIC cut/hz_plain.cpp)  # not instrumented
target_include_directories(hc_cut_hazards_plain PUBLIC ${_hc_dir} ${_hc_dir}/..)
# The same shapes under the default inlining policy: every call is kept.
add_library(hc_cut_hazards_policy STATIC cut/hz_policy.cpp)
target_include_directories(hc_cut_hazards_policy PUBLIC ${_hc_dir} ${_hc_dir}/..)
mockitnow_test_instrument(hc_cut_hazards_policy)
set_source_files_properties(cut/hz_policy.cpp PROPERTIES COMPILE_OPTIONS "-O2")
mockitnow_add_gtest(test_hc_hazards SOURCES test_hazards.cpp
  LIBS hc_cut_hazards hc_cut_hazards_plain hc_cut_hazards_policy LABELS hardcases)

# Identical code folding by the linker: gold --icf=all folds functions in
# their own sections even when the compiler did not, so two registered
# functions are one address and MockItNow must refuse the second.
add_library(hc_cut_icf_link STATIC cut/hz_icf_link.cpp)
target_include_directories(hc_cut_icf_link PUBLIC ${_hc_dir} ${_hc_dir}/..)
# Always -pg -mfentry (also on the PATCHABLE legs): gold, which does the
# folding, does not take the INSERT script PATCHABLE adds for gcc.
mockitnow_instrument(hc_cut_icf_link)
target_compile_options(hc_cut_icf_link PRIVATE -O2 -ffunction-sections)
if(CMAKE_CXX_FLAGS MATCHES "sanitize")
  # UBSan's checks point at per-function source locations, which makes the
  # two functions' relocations differ: the linker would not fold them.
  target_compile_options(hc_cut_icf_link PRIVATE -fno-sanitize=all)
endif()
mockitnow_add_gtest(test_hc_icf_linked SOURCES test_icf_linked.cpp LIBS hc_cut_icf_link
  LABELS hardcases)
target_link_options(test_hc_icf_linked PRIVATE -fuse-ld=gold -Wl,--icf=all)
endif()

# ---- 4.5 exceptions --------------------------------------------------------------
add_library(hc_cut_exc STATIC cut/exc_levels.cpp cut/exc_leaf.cpp)
target_include_directories(hc_cut_exc PUBLIC ${_hc_dir} ${_hc_dir}/..)
mockitnow_test_instrument(hc_cut_exc)
set_source_files_properties(cut/exc_levels.cpp cut/exc_leaf.cpp PROPERTIES COMPILE_OPTIONS "-O2")
mockitnow_add_gtest(test_hc_exceptions SOURCES test_exceptions.cpp LIBS hc_cut_exc
  LABELS hardcases)
if(TARGET test_hc_abi)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # va_list is __va_list_tag[1]; gcc warns about its attributes in templates.
    target_compile_options(test_hc_abi PRIVATE -Wno-attributes -Wno-ignored-attributes)
  endif()
  # No warning from MockItNow's headers for any signature of the ABI corpus.
  target_compile_options(test_hc_abi PRIVATE -Werror)
endif()
