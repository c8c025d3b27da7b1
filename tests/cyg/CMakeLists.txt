# The backend comparison suite (docs/backends.md). With
# MOCKITNOW_BACKEND=instrument-functions it is the whole test list: the
# -mfentry suite in tests/ assumes what that backend can do on every ABI (read
# arguments, return structs in memory); what instrument-functions cannot do is
# tested as the error it reports. With fentry it runs next to that suite, so
# each row of the capability table is one test name on both backends.
add_compile_options(-Wall -Wextra)

add_library(mockitnow_cyg_cut STATIC cut/cyg_cut.cpp cut/cyg_callers.cpp)
target_include_directories(mockitnow_cyg_cut PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_test_instrument(mockitnow_cyg_cut)

# Built WITHOUT instrumentation: registering it must fail clearly.
add_library(mockitnow_cyg_cut_plain STATIC cut/cyg_plain.cpp)
target_include_directories(mockitnow_cyg_cut_plain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

mockitnow_add_gtest(test_cyg_backend
  SOURCES test_cyg_backend.cpp
  LIBS mockitnow_cyg_cut mockitnow_cyg_cut_plain
  LABELS "unit;cyg")
target_include_directories(test_cyg_backend PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
if(MOCKITNOW_BACKEND STREQUAL "instrument-functions")
  target_compile_definitions(test_cyg_backend PRIVATE MOCKITNOW_TEST_CYG=1)
else()
  target_compile_definitions(test_cyg_backend PRIVATE MOCKITNOW_TEST_CYG=0)
endif()
