# Picks the platform/<cpu>-<abi> port for the target being built.
# Adding an ABI = one folder under platform/ and one branch here.
include_guard(GLOBAL)

if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64|i[3-6]86|x86)$")
  if(CMAKE_SIZEOF_VOID_P EQUAL 8)
    set(MOCKITNOW_ABI x86_64-sysv)
  else()
    set(MOCKITNOW_ABI i386-sysv)
  endif()
else()
  message(FATAL_ERROR "MockItNow: no port for ${CMAKE_SYSTEM_PROCESSOR}")
endif()
if(WIN32)
  message(FATAL_ERROR "MockItNow: the Windows _penter ports are not built yet")
endif()

# The hook: `fentry` (-pg -mfentry, before the prologue) or
# `instrument-functions` (-finstrument-functions, after it; see docs/backends.md).
set(MOCKITNOW_BACKEND "fentry" CACHE STRING
    "How code under test calls MockItNow: fentry or instrument-functions")
set_property(CACHE MOCKITNOW_BACKEND PROPERTY STRINGS fentry instrument-functions)
set(_mockitnow_platform ${CMAKE_CURRENT_LIST_DIR}/../platform)
if(MOCKITNOW_BACKEND STREQUAL "fentry")
  set(MOCKITNOW_PLATFORM_SOURCES
    ${_mockitnow_platform}/x86/decode-x86.cpp
    ${_mockitnow_platform}/x86/patch-x86.cpp
    ${_mockitnow_platform}/${MOCKITNOW_ABI}/fentry-${MOCKITNOW_ABI}.S
    ${_mockitnow_platform}/${MOCKITNOW_ABI}/platform-${MOCKITNOW_ABI}.cpp)
elseif(MOCKITNOW_BACKEND STREQUAL "instrument-functions")
  # Self-contained: no thunk, so no vector-width selection (platform-<abi>.cpp).
  set(MOCKITNOW_PLATFORM_SOURCES
    ${_mockitnow_platform}/x86/cyg-x86.cpp
    ${_mockitnow_platform}/${MOCKITNOW_ABI}/cyg-${MOCKITNOW_ABI}.S
    ${_mockitnow_platform}/${MOCKITNOW_ABI}/cyg-dwarf-${MOCKITNOW_ABI}.cpp)
  if(MOCKITNOW_ABI STREQUAL "x86_64-sysv")
    # The hook reads x86-64 arguments through the DWARF locations (libdw).
    find_path(MOCKITNOW_LIBDW_INCLUDE elfutils/libdwfl.h)
    find_library(MOCKITNOW_LIBDW dw)
    if(NOT MOCKITNOW_LIBDW_INCLUDE OR NOT MOCKITNOW_LIBDW)
      message(FATAL_ERROR "MockItNow: MOCKITNOW_BACKEND=instrument-functions on x86-64 "
                          "needs libdw (elfutils) to read arguments: install libdw-dev "
                          "(Debian/Ubuntu: apt-get install libdw-dev)")
    endif()
    # Built against the found library, installed naming it (-ldw), so the
    # exported target works where libdw-dev lives elsewhere.
    set(MOCKITNOW_PLATFORM_LIBS
      $<BUILD_INTERFACE:${MOCKITNOW_LIBDW}> $<INSTALL_INTERFACE:dw>)
  endif()
else()
  message(FATAL_ERROR "MockItNow: MOCKITNOW_BACKEND must be fentry or "
                      "instrument-functions, not '${MOCKITNOW_BACKEND}'")
endif()
# Symbols and compiler clones, per object format (ELF on every port so far).
list(APPEND MOCKITNOW_PLATFORM_SOURCES ${_mockitnow_platform}/elf/symbols-elf.cpp)
message(STATUS "MockItNow: port ${MOCKITNOW_ABI}, backend ${MOCKITNOW_BACKEND}")
