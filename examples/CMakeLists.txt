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

# mockitnow_add_example(<library> SOURCES ... TESTS ...)
# That pattern for an example whose code under test is one library with its
# headers in the example's folder, tested by <library>_test. Defined here and
# not in cmake/: the examples are this repository's own, and a user's project
# has its own layout (examples/consumer shows the calls to write).
function(mockitnow_add_example library)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;TESTS")
  add_library(${library} STATIC ${ARG_SOURCES})
  target_include_directories(${library} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  mockitnow_instrument(${library})
  mockitnow_add_gtest(${library}_test SOURCES ${ARG_TESTS} LIBS ${library} LABELS examples)
endfunction()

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

# Consumer tests (label `install`): a project that uses MockItNow as a
# user's would, configured, built and run with this build's compilers, flags
# and toolchain (consumer/RunInstallTest.cmake says what each MODE does).
string(TOUPPER "${CMAKE_BUILD_TYPE}" _mockitnow_build_type)
function(mockitnow_consumer_test name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "WITH_GTEST" "MODE;PROJECT" "")
  if(NOT ARG_PROJECT)
    set(ARG_PROJECT consumer)
  endif()
  add_test(NAME install.${name}
    COMMAND ${CMAKE_COMMAND}
      -DBUILD_DIR=${CMAKE_BINARY_DIR}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/${ARG_PROJECT}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_${name}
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
      -DINSTALL_LIBDIR=${CMAKE_INSTALL_LIBDIR}
      -DMODE=${ARG_MODE}
      -DWITH_GTEST=${ARG_WITH_GTEST}
      "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}"
      -DNM=${CMAKE_NM}
      -DGTEST_CACHE_DIR=${MOCKITNOW_GTEST_CACHE_DIR}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/RunInstallTest.cmake)
  set_tests_properties(install.${name} PROPERTIES
    LABELS install
    TIMEOUT 600
    RUN_SERIAL ON)  # each builds a project: do not compete with other tests
endfunction()

# find_package from an install, with a Google Test test (mockitnow_find_gtest).
mockitnow_consumer_test(consumer_builds_against_installed_package WITH_GTEST)
# add_subdirectory of the sources, and FetchContent from a local git URL.
mockitnow_consumer_test(consumer_add_subdirectory MODE add_subdirectory)
mockitnow_consumer_test(consumer_fetchcontent MODE fetchcontent)
# The code under test as a shared library (a DLL on Windows: MockItNow::Hook).
# Windows and the Release legs of the normal backend: one run per compiler
# and word size is enough, each costs a configure and a build.
if(WIN32 OR (CMAKE_BUILD_TYPE STREQUAL "Release" AND MOCKITNOW_BACKEND STREQUAL "fentry" AND
             NOT MOCKITNOW_PATCHABLE_TESTS AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize"))
  mockitnow_consumer_test(consumer_shared_library MODE shared WITH_GTEST)
endif()
# A C-only project instrumenting its C library.
mockitnow_consumer_test(consumer_c_only MODE c-only PROJECT consumer_c)
if(CMAKE_SIZEOF_VOID_P EQUAL 4 AND CMAKE_CROSSCOMPILING_EMULATOR)
  # A 32-bit consumer that only adds -m32 and links a PIE (the default of
  # Debian's compilers): MockItNow's own objects must work in it.
  mockitnow_consumer_test(consumer_m32_pie MODE m32-pie)
endif()

# make + pkg-config, no CMake (issue 16): examples/make built against an
# install of this build through its mockitnow.pc (RunMakeTest.cmake).
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set(_mockitnow_make_compiler clang)
else()
  set(_mockitnow_make_compiler gcc)
endif()
# A cross clang (the win64 clang toolchain) names its target and the
# libraries it needs by hand apart from the flags; make has only the flags.
set(_mockitnow_make_target "")
set(_mockitnow_make_libs "")
if(CMAKE_CXX_COMPILER_TARGET)
  set(_mockitnow_make_target "--target=${CMAKE_CXX_COMPILER_TARGET} ")
  set(_mockitnow_make_libs " ${CMAKE_CXX_STANDARD_LIBRARIES}")
endif()
add_test(NAME install.make_pkg_config
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/make
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/make_pkg_config
    -DCONFIG=$<CONFIG>
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DCOMPILER=${_mockitnow_make_compiler}
    "-DCXX_FLAGS=${_mockitnow_make_target}${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_mockitnow_build_type}}"
    "-DEXE_LINKER_FLAGS=${_mockitnow_make_target}${CMAKE_EXE_LINKER_FLAGS}${_mockitnow_make_libs}"
    -DINSTALL_LIBDIR=${CMAKE_INSTALL_LIBDIR}
    "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}"
    -DEXE_SUFFIX=${CMAKE_EXECUTABLE_SUFFIX}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/make/RunMakeTest.cmake)
set_tests_properties(install.make_pkg_config PROPERTIES
  LABELS install
  TIMEOUT 600
  RUN_SERIAL ON)  # installs and builds a project: do not compete with other tests
