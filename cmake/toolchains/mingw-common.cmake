# What the mingw-w64 toolchain files share: where the target's headers and
# libraries are, static linking, GoogleTest from source, and wine as the
# emulator ctest runs the test executables with.
set(CMAKE_FIND_ROOT_PATH /usr/${MOCKITNOW_MINGW_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
# BOTH: a consumer names the MockItNow install (a host path) in CMAKE_PREFIX_PATH.
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
# The C and C++ runtimes are linked in statically, so wine needs no mingw
# DLLs next to the executables.
foreach(_kind EXE SHARED MODULE)
  string(APPEND CMAKE_${_kind}_LINKER_FLAGS_INIT " -static")
endforeach()
# A DLL that names no exports of its own exports every global it holds, the
# static runtime's too (_Unwind_Resume, pthread_mutex_lock...), and an
# executable linking its import library then finds them twice.
foreach(_kind SHARED MODULE)
  string(APPEND CMAKE_${_kind}_LINKER_FLAGS_INIT " -Wl,--exclude-libs,ALL")
endforeach()
set(MOCKITNOW_GTEST_FROM_SOURCE ON CACHE BOOL "GoogleTest built from source for this target")

# 64-bit targets run under wine64; tools/wine-run keeps one prefix per build
# tree and one wineserver for all the tests of a run. 32-bit Windows code
# cannot run on this VM (see the README): no emulator, the leg is build-only.
if(CMAKE_SYSTEM_PROCESSOR STREQUAL "AMD64")
  find_program(MOCKITNOW_WINE64 NAMES wine64 PATHS /usr/lib/wine NO_DEFAULT_PATH)
  find_program(MOCKITNOW_WINE64 NAMES wine64)
  if(NOT MOCKITNOW_WINE64)
    message(FATAL_ERROR "win64 toolchain: wine64 not found; Windows test executables cannot "
                        "run on this host without it (apt-get install wine64)")
  endif()
  # Beside this file when installed, in tools/ of the source tree.
  set(_mockitnow_wine_run "${CMAKE_CURRENT_LIST_DIR}/wine-run")
  if(NOT EXISTS "${_mockitnow_wine_run}")
    get_filename_component(_mockitnow_wine_run "${CMAKE_CURRENT_LIST_DIR}/../../tools/wine-run"
                           ABSOLUTE)
  endif()
  set(CMAKE_CROSSCOMPILING_EMULATOR "${_mockitnow_wine_run}"
      CACHE FILEPATH "Runs Windows executables (tests, gtest discovery)")
endif()
