# MockItNow: mock any free or member function of instrumented C++ code.
cmake_minimum_required(VERSION 3.20)
project(MockItNow VERSION 0.1.0 LANGUAGES C CXX ASM)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(MOCKITNOW_TOP_LEVEL ON)
else()
  set(MOCKITNOW_TOP_LEVEL OFF)
endif()
option(MOCKITNOW_BUILD_TESTS "Build MockItNow's tests" ${MOCKITNOW_TOP_LEVEL})
option(MOCKITNOW_BUILD_EXAMPLES "Build MockItNow's examples" ${MOCKITNOW_TOP_LEVEL})
# The tests check the inlined-copy report on every leg, so a build of them
# must not silently fall back to "not looked for" (32-bit: libdw-dev:i386).
option(MOCKITNOW_REQUIRE_LIBDW "Fail to configure without a libdw for the target"
       ${MOCKITNOW_BUILD_TESTS})
option(MOCKITNOW_PATCHABLE_TESTS
  "Instrument the tests' code under test with mockitnow_instrument(PATCHABLE)" OFF)
option(MOCKITNOW_FUZZ
  "Build the libFuzzer target over matching and printing and run it in ctest (Clang)" OFF)

if(NOT CMAKE_CXX_STANDARD)
  set(CMAKE_CXX_STANDARD 17)
endif()
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# Before any use of CMAKE_INSTALL_INCLUDEDIR / LIBDIR (the INSTALL_INTERFACE
# include directory below would otherwise be empty).
include(GNUInstallDirs)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(MockItNowPlatform)    # sets MOCKITNOW_ABI and MOCKITNOW_PLATFORM_SOURCES
include(MockItNowInstrument)  # mockitnow_instrument()
include(MockItNowGoogleTest)  # mockitnow_find_gtest(), also for projects that add_subdirectory() us

# The library's own sources, one responsibility each (MockItNow/src).
set(MOCKITNOW_CORE_SOURCES
  MockItNow/src/dispatch.cpp      # the thunks' dispatcher and its thread-safe state
  MockItNow/src/registration.cpp  # REGISTER's checks, a session's start and end
  MockItNow/src/site_table.cpp    # the dispatcher's lookup table
  MockItNow/src/expectations.cpp  # which expectation a call meets, the verdict if none
  MockItNow/src/replay_in_place.cpp  # an ordered replay's next call, answered by the thunk
  MockItNow/src/messages.cpp      # the text of every failure
  MockItNow/src/mocker.cpp        # the Mocker, RECORD/REPLAY, record scopes
  MockItNow/src/names.cpp         # demangled names and printed values
  MockItNow/src/symbol.cpp        # REGISTER_SYMBOL: functions found by name
  MockItNow/src/symbol_names.cpp  # how it compares names
  MockItNow/src/report.cpp)       # reporters, exit status, uncaught usage errors
add_library(MockItNow STATIC ${MOCKITNOW_CORE_SOURCES} ${MOCKITNOW_PLATFORM_SOURCES})
add_library(MockItNow::MockItNow ALIAS MockItNow)
target_include_directories(MockItNow PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(MockItNow PUBLIC cxx_std_17)
# The headers give each mocked signature the typed ends of this backend only
# (MockItNow/internal/backend.h): consumers see the same choice.
if(MOCKITNOW_BACKEND STREQUAL "instrument-functions")
  target_compile_definitions(MockItNow PUBLIC MOCKITNOW_BACKEND_INSTRUMENT_FUNCTIONS)
endif()
target_link_libraries(MockItNow PUBLIC ${CMAKE_DL_LIBS} ${MOCKITNOW_PLATFORM_LIBS})
if(MOCKITNOW_LIBDW_INCLUDE)
  target_include_directories(MockItNow PRIVATE ${MOCKITNOW_LIBDW_INCLUDE})
endif()
# Bind PLT entries at load time so registration can follow them.
if(NOT WIN32)
  # Bound at load, not lazily: a PLT slot not bound yet leads nowhere known.
  target_link_options(MockItNow INTERFACE "LINKER:-z,now")
endif()
# i386: MockItNow's own objects are position-independent, so they work in a
# PIE (the default executable of Debian's compilers) as well as in a -no-pie
# one. Only the code under test needs gcc's -fno-pie (with -mfentry); built
# -fno-pie, MockItNow's thread_local is an absolute TLS reference that a PIE
# never relocates (SIGSEGV in the first Mocker).
if(CMAKE_SIZEOF_VOID_P EQUAL 4)
  set_property(TARGET MockItNow PROPERTY POSITION_INDEPENDENT_CODE ON)
endif()
set_target_properties(MockItNow PROPERTIES EXPORT_NAME MockItNow)

# MockItNow::Hook: linked into every instrumented shared library (DLL) instead
# of MockItNow itself; mockitnow_instrument() adds it to SHARED and MODULE
# targets. On Windows it is a stub that finds the test executable's thunk
# when the DLL loads; on Linux it is empty (the dynamic linker does that).
if(MOCKITNOW_HOOK_SOURCES)
  add_library(MockItNow_hook STATIC ${MOCKITNOW_HOOK_SOURCES})
else()
  add_library(MockItNow_hook INTERFACE)
endif()
add_library(MockItNow::Hook ALIAS MockItNow_hook)
set_target_properties(MockItNow_hook PROPERTIES EXPORT_NAME Hook)

include(CMakePackageConfigHelpers)
install(TARGETS MockItNow MockItNow_hook EXPORT MockItNowTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY MockItNow/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/MockItNow
        FILES_MATCHING PATTERN "*.h" PATTERN "src" EXCLUDE)
install(EXPORT MockItNowTargets NAMESPACE MockItNow::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/MockItNow)
configure_package_config_file(cmake/MockItNowConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/MockItNowConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/MockItNow)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/MockItNowConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/MockItNowConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/MockItNowConfigVersion.cmake
              cmake/MockItNowInstrument.cmake
              cmake/MockItNowGoogleTest.cmake
              cmake/MockItNowNoPatchableRecords.ld
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/MockItNow)
# The i386 toolchain file, for 32-bit consumers on an x86-64 host:
#   cmake -S . -B build --toolchain <prefix>/lib/cmake/MockItNow/toolchains/i386-linux.cmake
install(FILES cmake/toolchains/i386-linux.cmake
              cmake/toolchains/win64-mingw-gcc.cmake
              cmake/toolchains/win64-mingw-clang.cmake
              cmake/toolchains/win32-mingw-gcc.cmake
              cmake/toolchains/mingw-common.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/MockItNow/toolchains)
install(PROGRAMS tools/wine-run
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/MockItNow/toolchains)
# mockitnow.pc for builds without CMake (make + pkg-config).
include(MockItNowPkgConfig)

if(MOCKITNOW_BUILD_TESTS OR MOCKITNOW_BUILD_EXAMPLES)
  enable_testing()
  include(MockItNowTesting)   # GoogleTest for this ABI, emulator for i386
endif()
if(MOCKITNOW_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(MOCKITNOW_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(MOCKITNOW_BUILD_ONLY AND MOCKITNOW_BUILD_TESTS)
  include(tests/BuildOnlyChecks.cmake)  # what ctest runs where nothing built can run
endif()
