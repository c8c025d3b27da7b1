# The backend comparison suite (docs/backends.md). With
# MOCKITNOW_BACKEND=instrument-functions it is the whole test list: the
# -mfentry suite in tests/ assumes what that backend can do on every ABI (read
# arguments, return structs in memory); what instrument-functions cannot do is
# tested as the error it reports. With fentry it runs next to that suite, so
# each row of the capability table is one test name on both backends.
add_compile_options(-Wall -Wextra)

add_library(mockitnow_cyg_cut STATIC cut/cyg_cut.cpp cut/cyg_callers.cpp cut/cyg_nodebug.cpp
  cut/cyg_o0.cpp)
# No debug information for this one, whatever mockitnow_instrument() adds.
set_source_files_properties(cut/cyg_nodebug.cpp PROPERTIES COMPILE_OPTIONS -g0)
# Unoptimised whatever the build type: clang -O0's DWARF is wrong at the hook.
set_source_files_properties(cut/cyg_o0.cpp PROPERTIES COMPILE_OPTIONS -O0)
target_include_directories(mockitnow_cyg_cut PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_test_instrument(mockitnow_cyg_cut)

# Built WITHOUT instrumentation: registering it must fail clearly.
add_library(mockitnow_cyg_cut_plain STATIC cut/cyg_plain.cpp)
target_include_directories(mockitnow_cyg_cut_plain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The code under test as a shared library: its calls into the hook go
# through its PLT to the executable's definition.
add_library(mockitnow_cyg_cut_shared SHARED cut/cyg_shared.cpp cut/cyg_shared_callers.cpp)
target_include_directories(mockitnow_cyg_cut_shared PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_test_instrument(mockitnow_cyg_cut_shared)

mockitnow_add_gtest(test_cyg_backend
  SOURCES test_cyg_backend.cpp test_cyg_backend_args.cpp
  LIBS mockitnow_cyg_cut mockitnow_cyg_cut_plain mockitnow_cyg_cut_shared
  LABELS "unit;cyg")
target_include_directories(test_cyg_backend PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
if(MOCKITNOW_BACKEND STREQUAL "instrument-functions")
  target_compile_definitions(test_cyg_backend PRIVATE MOCKITNOW_TEST_CYG=1)
  mockitnow_add_gtest(test_cyg_without_ends
    SOURCES test_cyg_without_ends.cpp
    LIBS mockitnow_cyg_cut
    LABELS "unit;cyg")
  target_include_directories(test_cyg_without_ends PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
else()
  target_compile_definitions(test_cyg_backend PRIVATE MOCKITNOW_TEST_CYG=0)
endif()
# 1: MockItNow looks for inlined copies (it has libdw for this target).
target_compile_definitions(test_cyg_backend PRIVATE
  MOCKITNOW_TEST_HAS_LIBDW=$<BOOL:${MOCKITNOW_HAS_LIBDW}>)
