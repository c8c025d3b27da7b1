# MockItNow examples: each folder is a small legacy-code scenario with its
# own instrumented library and a Google Test file. Their tests carry the ctest
# label `examples`:  ctest --preset x64-gcc-release -L examples
#
# The pattern every example follows:
#   add_library(<code under test> ...)
#   mockitnow_instrument(<code under test>)       # -pg -mfentry, compile only
#   mockitnow_add_gtest(<test> SOURCES ... LIBS <code under test> LABELS examples)
# Examples are documentation: they must build without warnings.
add_compile_options(-Wall -Wextra)

set(MOCKITNOW_EXAMPLES
  config_file       # (a) free function in another TU that reads a file
  legacy_database   # (b) non-virtual member of a legacy class
  error_handling    # (c) make a dependency throw, check the error handling
  out_params        # (d) C-style API with out-pointers
  spy               # (e) call-through spy: real function runs, args captured
  gmock_comparison  # (f) the same test with Google Mock (needs a refactor)
  fake_clock        # direct Expect API and default behaviour at registration
)
foreach(example IN LISTS MOCKITNOW_EXAMPLES)
  add_subdirectory(${example})
endforeach()

# Install/export test (label `install`): installs this build into a temporary
# prefix, then configures, builds and runs examples/consumer against it with
# find_package(MockItNow CONFIG REQUIRED), using the same compilers and flags.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _mockitnow_build_type)
add_test(NAME install.consumer_builds_against_installed_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
    -DCONFIG=$<CONFIG>
    -DGENERATOR=${CMAKE_GENERATOR}
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DC_COMPILER=${CMAKE_C_COMPILER}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
    "-DCXX_FLAGS_CONFIG=${CMAKE_CXX_FLAGS_${_mockitnow_build_type}}"
    "-DEXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
    "-DTOOLCHAIN_FILE=${CMAKE_TOOLCHAIN_FILE}"
    -DCTEST_COMMAND=${CMAKE_CTEST_COMMAND}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/RunInstallTest.cmake)
set_tests_properties(install.consumer_builds_against_installed_package PROPERTIES
  LABELS install
  TIMEOUT 600
  RUN_SERIAL ON)  # it builds a project: do not compete with other tests
