# MockItNow's test suite: GoogleTest executables, one per component, over
# code under test ("cut") built with mockitnow_instrument().

# Every code-under-test library of the suite (here, cyg/ and hardcases/) is
# instrumented through this, so MOCKITNOW_PATCHABLE_TESTS=ON runs the whole
# behaviour suite over patchable NOP pads instead of -pg -mfentry.
# Extra arguments (KEEP_INLINING) are passed on.
function(mockitnow_test_instrument target)
  if(MOCKITNOW_PATCHABLE_TESTS)
    mockitnow_instrument(${target} PATCHABLE ${ARGN})
  else()
    mockitnow_instrument(${target} ${ARGN})
  endif()
endfunction()

# REGISTER_SYMBOL, internal-linkage functions by name. On every
# leg, the instrument-functions ones too (hence before the return below).
# The code under test: two files with a static parse_header, a C file, a
# file built KEEP_INLINING at -O2 whose helper is inlined everywhere, and
# one built without the hook.
add_library(mockitnow_cut_register_symbol STATIC
  cut/register_symbol_a.cpp cut/register_symbol_b.cpp cut/register_symbol_c.c)
target_include_directories(mockitnow_cut_register_symbol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_test_instrument(mockitnow_cut_register_symbol)
add_library(mockitnow_cut_register_symbol_inlined STATIC cut/register_symbol_inlined.cpp)
target_include_directories(mockitnow_cut_register_symbol_inlined PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_test_instrument(mockitnow_cut_register_symbol_inlined KEEP_INLINING)
target_compile_options(mockitnow_cut_register_symbol_inlined PRIVATE -O2)
add_library(mockitnow_cut_register_symbol_plain STATIC cut/register_symbol_plain.cpp)
target_include_directories(mockitnow_cut_register_symbol_plain PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_add_gtest(test_register_symbol SOURCES test_register_symbol.cpp
  LIBS mockitnow_cut_register_symbol mockitnow_cut_register_symbol_inlined
       mockitnow_cut_register_symbol_plain)
target_compile_definitions(test_register_symbol PRIVATE
  MOCKITNOW_TEST_HAS_LIBDW=$<BOOL:${MOCKITNOW_HAS_LIBDW}>
  MOCKITNOW_TEST_CYG=$<STREQUAL:${MOCKITNOW_BACKEND},instrument-functions>)

# Windows (mingw-w64, under wine): what is not built there yet, and why
# (the README's platform section lists the same):
#   cyg               the instrument-functions backend is Linux-only
#   functions, nopie, plugin, plugin_hidden
#                     ELF shared objects: PLT/GOT hooks, dlopen, -no-pie
#                     (test_dll is the Windows counterpart)
#   inlined           reads DWARF with libdw: ELF only
#   threads, stress, patchable, test_hc_hazards
#                     POSIX signals, setenv, fork/wait status macros
#   test_hc_icf_linked  gold's --icf=all (an ELF linker)

# MOCKITNOW_MOCKABLE is weak with clang, and GNU ld leaves weak definitions
# undefined in PE images (gcc spells it noipa there): with clang on Windows,
# what uses it (test_exceptions, test_hc_abi) is linked with lld, as the
# README tells users to.
function(mockitnow_link_mockable target)
  if(WIN32 AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    target_link_options(${target} PRIVATE -fuse-ld=lld)
  endif()
endfunction()

# The backend comparison suite (both backends); with instrument-functions it
# is the only one.
if(NOT WIN32)
  add_subdirectory(cyg)
endif()
if(MOCKITNOW_BACKEND STREQUAL "instrument-functions")
  return()
endif()

# The code under test, instrumented, in its own translation units so the
# optimiser cannot see through the functions the tests mock.
add_compile_options(-Wall -Wextra)

add_library(mockitnow_cut STATIC
  cut/basics.cpp
  cut/callers.cpp)
target_include_directories(mockitnow_cut PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_test_instrument(mockitnow_cut)

# Built WITHOUT instrumentation: registering these must fail clearly.
add_library(mockitnow_cut_plain STATIC cut/plain.cpp)
target_include_directories(mockitnow_cut_plain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

set(MOCKITNOW_TEST_LIBS mockitnow_cut mockitnow_cut_plain)

# i386-only calling conventions (regparm, fastcall, stdcall, thiscall, sret,
# x87 returns): their code under test, and callers in a TU of their own.
if(CMAKE_SIZEOF_VOID_P EQUAL 4)
  add_library(mockitnow_cut_i386 STATIC
    cut/i386_conventions.cpp
    cut/i386_conventions_callers.cpp)
  target_include_directories(mockitnow_cut_i386 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  mockitnow_test_instrument(mockitnow_cut_i386)
  list(APPEND MOCKITNOW_TEST_LIBS mockitnow_cut_i386)
endif()

# One executable per component. Extra code under test for a component goes
# in cut/<component>*.cpp (or .c) and is listed in MOCKITNOW_CUT_<component> (an
# instrumented static library of its own); extra test sources in
# MOCKITNOW_SRCS_<component>; extra libraries in MOCKITNOW_LIBS_<component>.
set(MOCKITNOW_TESTS
  record_replay
  messages
  misuse
  gtest_order
  functions
  members
  returns
  params
  direct_api
  spy
  exceptions
  threads
  multi_tu
  plugin
  nopie
  amalgam
  opaque
  overloads
  api_suite
  inlined
  matchers
  printers
)
if(CMAKE_SIZEOF_VOID_P EQUAL 4)
  list(APPEND MOCKITNOW_TESTS i386_conventions)
endif()
set(MOCKITNOW_SRCS_gtest_order test_gtest_order_b.cpp)
if(WIN32)
  list(REMOVE_ITEM MOCKITNOW_TESTS functions plugin nopie inlined threads)
  # __vectorcall (xmm0-5 by position, vector aggregates in registers): a
  # Microsoft convention clang has on Windows x64 and gcc does not.
  if(CMAKE_SIZEOF_VOID_P EQUAL 8 AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    list(APPEND MOCKITNOW_TESTS vectorcall)
    set(MOCKITNOW_CUT_vectorcall cut/vectorcall.cpp cut/vectorcall_callers.cpp)
  endif()
endif()

# --- functions: another TU, a static library and a shared library ----------
# Linked straight into the test executable, instrumented per source file.
set(MOCKITNOW_SRCS_functions cut/functions_tu.cpp)
if(MOCKITNOW_PATCHABLE_TESTS)
  set(_tu_hook "-fpatchable-function-entry=5")
else()
  set(_tu_hook "-pg;-mfentry")
endif()
set_source_files_properties(cut/functions_tu.cpp PROPERTIES
  COMPILE_OPTIONS "${_tu_hook};-fno-lto")
set(MOCKITNOW_CUT_functions cut/functions_static.cpp cut/functions_callers.cpp)
# The same-TU hazard itself: this file keeps the compiler's inlining
# (KEEP_INLINING), so at -O2 its caller inlines the callee.
add_library(mockitnow_cut_functions_keep_inlining STATIC cut/functions_same_tu.cpp)
target_include_directories(mockitnow_cut_functions_keep_inlining PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_test_instrument(mockitnow_cut_functions_keep_inlining KEEP_INLINING)
if(NOT WIN32)
# The code under test as a shared library: its hook calls go through its
# PLT/GOT to __fentry__, which the executable must define and export.
add_library(mockitnow_cut_shared SHARED cut/functions_shared.cpp
                                        cut/functions_shared_callers.cpp)
target_include_directories(mockitnow_cut_shared PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_test_instrument(mockitnow_cut_shared)
set(MOCKITNOW_LIBS_functions mockitnow_cut_shared mockitnow_cut_functions_keep_inlining
                             ${CMAKE_DL_LIBS})
# A plugin that is only dlopen()ed, not on the executable's link line.
# test_plugin needs no ENABLE_EXPORTS (ld exports the executable's
# __fentry__ because libc.so defines one); test_plugin_hidden hides it with
# --exclude-libs,ALL and must get a clear error.
add_library(mockitnow_cut_plugin MODULE cut/plugin.cpp cut/plugin_callers.cpp)
mockitnow_test_instrument(mockitnow_cut_plugin)
set(MOCKITNOW_LIBS_plugin ${CMAKE_DL_LIBS})
# The shared library again, from a non-PIE executable (see test_nopie.cpp).
set(MOCKITNOW_LIBS_nopie mockitnow_cut_shared)
endif()

# A C library with an opaque handle (C callers and C++ callers).
set(MOCKITNOW_CUT_opaque cut/opaque.c cut/opaque_c_callers.c cut/opaque_callers.cpp)
set(MOCKITNOW_CUT_overloads cut/overloads.cpp cut/overloads_callers.cpp)
# One function per kind of parameter and return type (the API suite).
set(MOCKITNOW_CUT_api_suite cut/api_suite.cpp)
# Google Mock's matchers and Google Test's printer (MockItNow/gmock.h).
set(MOCKITNOW_CUT_matchers cut/matchers.cpp cut/matchers_callers.cpp)
set(MOCKITNOW_LIBS_matchers GTest::gmock)
set(MOCKITNOW_LIBS_printers mockitnow_cut_matchers)
set(MOCKITNOW_CUT_members cut/members.cpp cut/members_callers.cpp)
set(MOCKITNOW_CUT_returns cut/returns.cpp cut/returns_callers.cpp)
set(MOCKITNOW_CUT_params cut/params.cpp cut/params_callers.cpp)
set(MOCKITNOW_CUT_direct_api cut/direct_api.cpp cut/direct_api_callers.cpp)
set(MOCKITNOW_CUT_spy cut/spy.cpp cut/spy_callers.cpp)
set(MOCKITNOW_CUT_exceptions cut/exceptions.cpp cut/exceptions_callers.cpp
                             cut/exceptions_same_tu.cpp cut/jumps.c)
set(MOCKITNOW_CUT_threads cut/threads.cpp cut/threads_callers.cpp)
# One-file library, C++ and C: helpers and their callers in the same file,
# under mockitnow_instrument()'s default inlining policy.
set(MOCKITNOW_CUT_amalgam cut/amalgam.cpp cut/amalgam_c.c cut/minijson.cpp)
# Inlined copies of a registered function are reported. Built
# KEEP_INLINING so an optimising compiler inlines the small helper into its
# same-file caller: inlined.cpp at the build type's level, inlined_o2.cpp
# always at -O2 (so the -O0 legs see an inlined copy too).
add_library(mockitnow_cut_inlined_o2 STATIC cut/inlined_o2.cpp)
target_include_directories(mockitnow_cut_inlined_o2 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_test_instrument(mockitnow_cut_inlined_o2 KEEP_INLINING)
target_compile_options(mockitnow_cut_inlined_o2 PRIVATE -O2)
set(MOCKITNOW_KEEP_INLINING_inlined ON)
set(MOCKITNOW_CUT_inlined cut/inlined.cpp)
add_library(mockitnow_cut_inlined_nodebug STATIC cut/inlined_nodebug.cpp)
target_include_directories(mockitnow_cut_inlined_nodebug PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_test_instrument(mockitnow_cut_inlined_nodebug)
target_compile_options(mockitnow_cut_inlined_nodebug PRIVATE -g0)  # after the hook's -g
set(MOCKITNOW_LIBS_inlined mockitnow_cut_inlined_o2 mockitnow_cut_inlined_nodebug)
set(MOCKITNOW_SRCS_multi_tu test_multi_tu_b.cpp)
set(MOCKITNOW_CUT_multi_tu cut/multi_tu.cpp cut/multi_tu_callers.cpp)

set(MOCKITNOW_CUT_LIBS_exceptions MockItNow::MockItNow)  # MOCKITNOW_MOCKABLE

foreach(t IN LISTS MOCKITNOW_TESTS)
  set(_libs ${MOCKITNOW_TEST_LIBS})
  if(MOCKITNOW_CUT_${t})
    add_library(mockitnow_cut_${t} STATIC ${MOCKITNOW_CUT_${t}})
    target_include_directories(mockitnow_cut_${t} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    set(_keep)
    if(MOCKITNOW_KEEP_INLINING_${t})
      set(_keep KEEP_INLINING)
    endif()
    target_link_libraries(mockitnow_cut_${t} PRIVATE ${MOCKITNOW_CUT_LIBS_${t}})
    mockitnow_test_instrument(mockitnow_cut_${t} ${_keep})
    list(APPEND _libs mockitnow_cut_${t})
  endif()
  mockitnow_add_gtest(test_${t} SOURCES test_${t}.cpp ${MOCKITNOW_SRCS_${t}}
                      LIBS ${_libs} ${MOCKITNOW_LIBS_${t}})
endforeach()
mockitnow_link_mockable(test_exceptions)
# Our headers give users no warnings at -Wall -Wextra: the direct API's test,
# which instantiates every verb over many signatures, is built with -Werror
# on every leg (test_hc_abi does the same for the ABI corpus, up to 20
# parameters).
target_compile_options(test_direct_api PRIVATE -Werror)
if(NOT WIN32)
# 1: MockItNow looks for inlined copies (it has libdw for this target).
target_compile_definitions(test_inlined PRIVATE
  MOCKITNOW_TEST_HAS_LIBDW=$<BOOL:${MOCKITNOW_HAS_LIBDW}>)

# Threads under load (label `stress`): Mockers ending and
# registering while other threads call, Mockers on several threads at once.
add_library(mockitnow_cut_stress STATIC cut/stress.cpp)
target_include_directories(mockitnow_cut_stress PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_test_instrument(mockitnow_cut_stress)
mockitnow_add_gtest(test_stress SOURCES test_stress.cpp LIBS mockitnow_cut_stress
                    LABELS stress)

# Patchable entries are tested in every configuration: test_patchable links
# its own PATCHABLE build of the basic code under test.
add_library(mockitnow_cut_patchable STATIC cut/basics.cpp cut/callers.cpp)
target_include_directories(mockitnow_cut_patchable PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_instrument(mockitnow_cut_patchable PATCHABLE)
mockitnow_add_gtest(test_patchable SOURCES test_patchable.cpp
                    LIBS mockitnow_cut_patchable mockitnow_cut_plain)
endif()

# The thunk's answers of an ordered replay, in every configuration, over
# both of its paths: the configuration's own hook (RipHook) and the fast
# redirect's entry (RipFast, PATCHABLE).
set(_rip cut/replay_in_place.cpp cut/replay_in_place_callers.cpp)
add_library(mockitnow_cut_rip_hook STATIC ${_rip})
target_include_directories(mockitnow_cut_rip_hook PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(mockitnow_cut_rip_hook PRIVATE RIP_NS=RipHook)
mockitnow_test_instrument(mockitnow_cut_rip_hook)
add_library(mockitnow_cut_rip_fast STATIC ${_rip})
target_include_directories(mockitnow_cut_rip_fast PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(mockitnow_cut_rip_fast PRIVATE RIP_NS=RipFast)
mockitnow_instrument(mockitnow_cut_rip_fast PATCHABLE)
mockitnow_add_gtest(test_replay_in_place SOURCES test_replay_in_place.cpp
                    LIBS mockitnow_cut_rip_hook mockitnow_cut_rip_fast)

# The fast redirect (Mocker::SetFastRedirect), also in every configuration,
# over its own PATCHABLE code under test (callers in a TU of their own).
add_library(mockitnow_cut_fast STATIC cut/fast.cpp cut/fast_callers.cpp)
target_include_directories(mockitnow_cut_fast PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_instrument(mockitnow_cut_fast PATCHABLE)
mockitnow_add_gtest(test_fast_redirect SOURCES test_fast_redirect.cpp LIBS mockitnow_cut_fast)

if(WIN32)
# Code under test in DLLs (Windows' counterpart of the shared-library suites
# above): one on the link line, one PATCHABLE, one only LoadLibrary()ed.
# mockitnow_instrument() links MockItNow::Hook into each.
add_library(mockitnow_cut_dll SHARED cut/dll.cpp cut/dll_callers.cpp)
target_include_directories(mockitnow_cut_dll PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_test_instrument(mockitnow_cut_dll)
add_library(mockitnow_cut_dll_patchable SHARED cut/dll_patchable.cpp cut/dll_patchable_callers.cpp)
target_include_directories(mockitnow_cut_dll_patchable PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_instrument(mockitnow_cut_dll_patchable PATCHABLE)
add_library(mockitnow_cut_dll_plugin MODULE cut/dll_plugin.cpp cut/dll_plugin_callers.cpp)
mockitnow_test_instrument(mockitnow_cut_dll_plugin)
mockitnow_add_gtest(test_dll SOURCES test_dll.cpp
  LIBS mockitnow_cut_dll mockitnow_cut_dll_patchable)
add_dependencies(test_dll mockitnow_cut_dll_plugin)
target_compile_definitions(test_dll PRIVATE
  MOCKITNOW_DLL_PLUGIN_PATH="$<TARGET_FILE_NAME:mockitnow_cut_dll_plugin>")
endif()

# REGISTER(Class::VirtualMethod) finds the vtable with dlsym: the
# executable's symbols must be in its dynamic symbol table.
set_target_properties(test_members PROPERTIES ENABLE_EXPORTS ON)
if(NOT WIN32)
mockitnow_add_gtest(test_plugin_hidden SOURCES test_plugin_hidden.cpp
                    LIBS ${CMAKE_DL_LIBS})
# A test about the hook's form (what -pg -mfentry calls, and how) checks
# the other behaviour under PATCHABLE instead of being skipped. Only the
# files that read the macro get it: every other test file then compiles to
# the same object on the PATCHABLE and the -pg legs (one compiler-cache entry).
if(MOCKITNOW_PATCHABLE_TESTS)
  target_compile_definitions(test_plugin_hidden PRIVATE MOCKITNOW_PATCHABLE_TESTS=1)
endif()
# Hide only MockItNow's symbols: hiding everything (ALL) would also hide a
# sanitizer runtime's interposed operator new/delete.
target_link_options(test_plugin_hidden PRIVATE "LINKER:--exclude-libs,libMockItNow.a")
set_target_properties(test_nopie PROPERTIES POSITION_INDEPENDENT_CODE OFF)
target_compile_options(test_nopie PRIVATE -fno-pie)
target_link_options(test_nopie PRIVATE -no-pie)
foreach(t test_plugin test_plugin_hidden)
  add_dependencies(${t} mockitnow_cut_plugin)
  target_compile_definitions(${t} PRIVATE
    MOCKITNOW_PLUGIN_PATH="$<TARGET_FILE:mockitnow_cut_plugin>")
endforeach()
endif()

# A libFuzzer target over matching, conversions and message
# printing (tests/fuzz), run for a bounded 60 s on the ASan leg, where
# MOCKITNOW_FUZZ is on. A compiler without libFuzzer fails the configure.
if(MOCKITNOW_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MOCKITNOW_FUZZ=ON needs Clang's libFuzzer; "
                        "the compiler is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_library(mockitnow_cut_fuzz STATIC fuzz/fuzz_cut.cpp)
  mockitnow_test_instrument(mockitnow_cut_fuzz)
  add_executable(fuzz_match_print fuzz/fuzz_match_print.cpp)
  target_link_libraries(fuzz_match_print PRIVATE mockitnow_cut_fuzz MockItNow::MockItNow)
  target_compile_options(fuzz_match_print PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_match_print PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz.match_and_print
    COMMAND fuzz_match_print -max_total_time=60 -max_len=8192 -print_final_stats=1)
  set_tests_properties(fuzz.match_and_print PROPERTIES LABELS fuzz TIMEOUT 300)
endif()

# The i386 toolchain file's guess of the compiler (gcc needs -fno-pie and
# -no-pie there): with no compiler named, and with CC naming one.
if(CMAKE_TOOLCHAIN_FILE MATCHES "i386-linux\\.cmake$")
  add_test(NAME toolchain.i386_flags_fit_the_compiler_cmake_finds
    COMMAND ${CMAKE_COMMAND} -DTOOLCHAIN=${CMAKE_TOOLCHAIN_FILE}
            -DPROBE=${CMAKE_CURRENT_SOURCE_DIR}/toolchain_probe
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/toolchain_probe
            -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckToolchainChoice.cmake)
  set_tests_properties(toolchain.i386_flags_fit_the_compiler_cmake_finds PROPERTIES
    LABELS unit TIMEOUT 300)
endif()

# Without a harness a failure goes to stderr and the process exits non-zero.
add_executable(no_harness no_harness.cpp)
target_link_libraries(no_harness PRIVATE mockitnow_cut MockItNow::MockItNow)
add_test(NAME no_harness.fails_the_process COMMAND no_harness)
set_tests_properties(no_harness.fails_the_process PROPERTIES
  LABELS unit
  PASS_REGULAR_EXPRESSION "Missing call to Basics::Add\\(int, int\\).*exiting with status 1")
add_test(NAME no_harness.exit_status_is_nonzero COMMAND no_harness)
set_tests_properties(no_harness.exit_status_is_nonzero PROPERTIES LABELS unit WILL_FAIL ON)
# A usage error (registering a function that is not instrumented) with no
# harness: the message and exit status 1, not std::terminate (status 134).
add_executable(no_harness_usage no_harness_usage.cpp)
target_link_libraries(no_harness_usage PRIVATE mockitnow_cut_plain MockItNow::MockItNow)
add_test(NAME no_harness.usage_error_is_reported COMMAND no_harness_usage)
set_tests_properties(no_harness.usage_error_is_reported PROPERTIES
  LABELS unit
  PASS_REGULAR_EXPRESSION "cannot mock NotInstrumented\\(int\\).*has no hook call.*exiting with status 1")
# The exit status itself, exactly 1 (a cmake -P wrapper, so an abort fails).
add_test(NAME no_harness.usage_error_exits_1
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:no_harness_usage>
          "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}" -DEXPECTED=1
          -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectExitStatus.cmake)
set_tests_properties(no_harness.usage_error_exits_1 PROPERTIES LABELS unit)
# MockItNow's own printer, with no Google Test in the program (golden; the
# exit status counts the mismatches).
add_executable(printers_plain printers_plain.cpp)
target_link_libraries(printers_plain PRIVATE mockitnow_cut_matchers MockItNow::MockItNow)
add_test(NAME printers_plain.golden COMMAND printers_plain)
set_tests_properties(printers_plain.golden PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "7 golden values printed as expected")

# The hard cases (label `hardcases`), in their own directory.
add_subdirectory(hardcases)

# The Catch2 and doctest reporters (label `reporters`).
add_subdirectory(reporters)

# The benchmark suite (bench/, its own project) still builds and its named
# benchmarks run without an error (label `bench`). On the x86-64 Release legs
# of the normal backend only: bench/run is an x86-64 -O2 build, and each
# compiler is covered once.
if(NOT WIN32 AND CMAKE_SIZEOF_VOID_P EQUAL 8 AND CMAKE_BUILD_TYPE STREQUAL "Release" AND
   MOCKITNOW_BACKEND STREQUAL "fentry" AND NOT MOCKITNOW_PATCHABLE_TESTS AND
   NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  add_test(NAME bench.builds_and_runs
    COMMAND ${CMAKE_COMMAND}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/bench_smoke
      -DC_COMPILER=${CMAKE_C_COMPILER}
      -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
      "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/RunBenchSmoke.cmake)
  set_tests_properties(bench.builds_and_runs PROPERTIES
    LABELS bench
    TIMEOUT 900
    RUN_SERIAL ON)  # it builds a project: do not compete with other tests
  # bench/compile-time's five files compile with this compiler and its table
  # is printed (one repetition at -O0: the figures are for bench/compile-time
  # itself to measure, not for a test).
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME bench.compile_time_runs
      COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/compile-time --quick
              --compilers ${CMAKE_CXX_COMPILER} --levels=-O0)
    set_tests_properties(bench.compile_time_runs PROPERTIES
      LABELS bench
      TIMEOUT 600
      # The table comes after every file compiled (a failed compile exits first).
      PASS_REGULAR_EXPRESSION "-O0 \\| [0-9.]+ s \\([0-9.]+x\\) \\| [0-9.]+ s \\(1\\.00x\\) \\|")
  else()
    message(FATAL_ERROR "the bench tests need python3 (tools/install-deps installs it)")
  endif()
endif()

# The Win64 column of the bench (bench/win64) builds and runs under wine:
# the gcc Release leg.
if(WIN32 AND CMAKE_BUILD_TYPE STREQUAL "Release" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_test(NAME bench.win64_builds_and_runs
    COMMAND ${CMAKE_COMMAND}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/bench_win64_smoke
      "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
      -DTOOLCHAIN_FILE=${CMAKE_TOOLCHAIN_FILE}
      "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/RunBenchSmoke.cmake)
  set_tests_properties(bench.win64_builds_and_runs PROPERTIES
    LABELS bench
    TIMEOUT 900
    RUN_SERIAL ON)
endif()

# The refusals are static_asserts in words, and the first error.
# They depend on the compiler only (not on the build type, the ABI or the
# backend), so they run on the Debug legs of the normal backend, where each
# compiler is covered, and not once per leg.
if(CMAKE_BUILD_TYPE STREQUAL "Debug" AND NOT MOCKITNOW_PATCHABLE_TESTS)
  set(MOCKITNOW_COMPILE_FAIL_TESTS ON)
else()
  set(MOCKITNOW_COMPILE_FAIL_TESTS OFF)
endif()
set(_cf_cases
  "0|"
  "1|SetArg<I>: argument I points to an incomplete type"
  "2|Out() cannot write a value through a pointer or reference to an incomplete type"
  "3|has no overload with the signature asked for"
  "4|has no overload with the signature asked for"
  "5|MockItNow: a variadic function (one declared with ...) cannot be mocked"
  "6|MockItNow: a variadic function (one declared with ...) cannot be mocked"
  "7|MockItNow: a lambda, std::function or other function object is not a function"
  "8|MockItNow: a lambda, std::function or other function object is not a function"
  "9|MockItNow: this names a data member, not a function"
  "10|cannot be converted to the function's return type"
  "11|cannot be converted to the function's return type"
  "12|cannot be converted to the function's return type")
set(_cf_names control_compiles setarg_through_opaque_pointer out_through_opaque_pointer
              overload_of_another_signature overload_noexcept_not_declared
              register_variadic spy_variadic register_lambda expect_std_function
              register_data_member expect_return_unconvertible
              default_return_unconvertible direct_return_unconvertible)
foreach(_cf IN LISTS _cf_cases)
  if(NOT MOCKITNOW_COMPILE_FAIL_TESTS)
    break()
  endif()
  list(POP_FRONT _cf_names _cf_name)
  string(REPLACE "|" ";" _cf "${_cf}")
  list(GET _cf 0 _cf_case)
  list(GET _cf 1 _cf_msg)
  set(_cf_msg_arg)
  if(_cf_msg)
    set(_cf_msg_arg "-DMESSAGE=${_cf_msg}")
  endif()
  add_test(NAME compile_fail.${_cf_name}
    COMMAND ${CMAKE_COMMAND} -DCOMPILER=${CMAKE_CXX_COMPILER} -DINCLUDE=${PROJECT_SOURCE_DIR}
            -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/refusals.cpp -DCASE=${_cf_case}
            ${_cf_msg_arg} -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/first_error.cmake)
  set_tests_properties(compile_fail.${_cf_name} PROPERTIES LABELS unit)
endforeach()
