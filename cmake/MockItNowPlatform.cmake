# Picks MockItNow's platform sources: one folder per axis, chosen from
# variables, as funchook and frida-gum do.
#   platform/isa/<isa>/                  instruction helpers (reading code,
#                                        following PLT stubs, decoding calls)
#   platform/abi/<abi>/<hook>-*.{S,cpp}  per backend: the thunk or resume
#                                        routine and the ABI's facts (fentry-*,
#                                        cyg-* for instrument-functions)
#   platform/backend/<backend>/*-<isa>.cpp  the hook's C++ side: finding the
#                                        hook call at an entry, arming it
#   platform/objfmt/<objfmt>/            symbols and debug information
#   platform/os/<os>/                    memory and page protection, holding
#                                        threads while code is patched
# Linux: x86_64-sysv / i386-sysv, elf, linux. Windows (mingw-w64):
# x86_64-win64 / i386-win32, pe, windows. Adding an ABI is one folder under platform/abi
# and one line below; what each must implement is in
# MockItNow/internal/platform.h.
include_guard(GLOBAL)

if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64|i[3-6]86|x86)$")
  set(MOCKITNOW_ISA x86)
else()
  message(FATAL_ERROR "MockItNow: no port for ${CMAKE_SYSTEM_PROCESSOR}")
endif()
if(WIN32 AND MSVC)
  message(FATAL_ERROR "MockItNow: the MSVC /Gh _penter thunk is not provided yet; "
                      "build for Windows with mingw-w64 gcc or clang "
                      "(cmake/toolchains/win64-mingw-gcc.cmake, win64-mingw-clang.cmake)")
elseif(WIN32)
  # mingw-w64: the Microsoft x64 convention, PE images, the Win32 API.
  if(CMAKE_SIZEOF_VOID_P EQUAL 8)
    set(MOCKITNOW_ABI x86_64-win64)
  else()
    set(MOCKITNOW_ABI i386-win32)
  endif()
  set(MOCKITNOW_OBJFMT pe)
  set(MOCKITNOW_OS windows)
else()
  if(CMAKE_SIZEOF_VOID_P EQUAL 8)
    set(MOCKITNOW_ABI x86_64-sysv)
  else()
    set(MOCKITNOW_ABI i386-sysv)
  endif()
  set(MOCKITNOW_OBJFMT elf)
  set(MOCKITNOW_OS linux)
endif()

# The hook: `fentry` (-pg -mfentry, before the prologue) or
# `instrument-functions` (-finstrument-functions, after it; see docs/backends.md).
set(MOCKITNOW_BACKEND "fentry" CACHE STRING
    "How code under test calls MockItNow: fentry or instrument-functions")
set_property(CACHE MOCKITNOW_BACKEND PROPERTY STRINGS fentry instrument-functions)
if(MOCKITNOW_BACKEND STREQUAL "fentry")
  set(_mockitnow_hook fentry)
elseif(MOCKITNOW_BACKEND STREQUAL "instrument-functions")
  set(_mockitnow_hook cyg)  # the hook's name: __cyg_profile_func_enter
else()
  message(FATAL_ERROR "MockItNow: MOCKITNOW_BACKEND must be fentry or "
                      "instrument-functions, not '${MOCKITNOW_BACKEND}'")
endif()
if(WIN32 AND NOT MOCKITNOW_BACKEND STREQUAL "fentry")
  message(FATAL_ERROR "MockItNow: on Windows the backend is fentry (_penter); "
                      "the instrument-functions backend is Linux-only")
endif()
set(_mockitnow_platform ${CMAKE_CURRENT_LIST_DIR}/../platform)
file(GLOB MOCKITNOW_PLATFORM_SOURCES CONFIGURE_DEPENDS
  ${_mockitnow_platform}/isa/${MOCKITNOW_ISA}/*.cpp
  ${_mockitnow_platform}/abi/${MOCKITNOW_ABI}/${_mockitnow_hook}-*.S
  ${_mockitnow_platform}/abi/${MOCKITNOW_ABI}/${_mockitnow_hook}-*.cpp
  ${_mockitnow_platform}/backend/${MOCKITNOW_BACKEND}/*-${MOCKITNOW_ISA}.cpp)
list(APPEND MOCKITNOW_PLATFORM_SOURCES
  ${_mockitnow_platform}/objfmt/${MOCKITNOW_OBJFMT}/symbols-${MOCKITNOW_OBJFMT}.cpp
  ${_mockitnow_platform}/os/${MOCKITNOW_OS}/memory-${MOCKITNOW_OS}.cpp)
# Where an OS keeps MockItNow's per-thread state itself (Windows: a TLS slot,
# internal/thread_state.h says why); elsewhere it is a C++ thread_local.
file(GLOB _mockitnow_thread_state CONFIGURE_DEPENDS
  ${_mockitnow_platform}/os/${MOCKITNOW_OS}/thread-state-${MOCKITNOW_OS}.cpp)
list(APPEND MOCKITNOW_PLATFORM_SOURCES ${_mockitnow_thread_state})
# MockItNow::Hook: what an instrumented shared library links where its hook
# calls cannot be bound to the executable's thunk at run time (PE: a DLL's
# calls are bound when it is linked). ELF needs none (the dynamic linker
# binds the library's __fentry__ to the executable's), so the list is empty.
file(GLOB MOCKITNOW_HOOK_SOURCES CONFIGURE_DEPENDS
  ${_mockitnow_platform}/abi/${MOCKITNOW_ABI}/hook-*.S
  ${_mockitnow_platform}/os/${MOCKITNOW_OS}/hook-${MOCKITNOW_OS}.cpp)
if(NOT MOCKITNOW_BACKEND STREQUAL "fentry")
  set(MOCKITNOW_HOOK_SOURCES)
endif()
# Holding the other threads while a patchable pad of several NOPs is
# rewritten: fentry only (the instrument-functions backend patches nothing).
if(MOCKITNOW_BACKEND STREQUAL "fentry")
  list(APPEND MOCKITNOW_PLATFORM_SOURCES
    ${_mockitnow_platform}/os/${MOCKITNOW_OS}/hold-threads-${MOCKITNOW_OS}.cpp)
endif()

# libdw (elfutils) reads the debug information: where registered functions
# were inlined (every ELF build), and where the instrument-functions hook
# finds x86-64 arguments. Linked only if it links for this target: the
# x86-64 libdw-dev of an x86-64 host is no use to an -m32 build.
set(_mockitnow_libdw_ok OFF)
if(NOT MOCKITNOW_OBJFMT STREQUAL "elf")
  # PE images: symbols from the COFF symbol table (objfmt/pe), and the
  # compile units' files from DWARF where COFF lost them; inlined copies
  # are not looked for yet.
  list(APPEND MOCKITNOW_PLATFORM_SOURCES ${_mockitnow_platform}/objfmt/pe/dwarf-units-pe.cpp)
  set(MOCKITNOW_HAS_LIBDW OFF)
  message(STATUS "MockItNow: port ${MOCKITNOW_ABI}, backend ${MOCKITNOW_BACKEND}")
  return()
endif()
find_path(MOCKITNOW_LIBDW_INCLUDE elfutils/libdwfl.h)
find_library(MOCKITNOW_LIBDW dw)
if(MOCKITNOW_LIBDW_INCLUDE AND MOCKITNOW_LIBDW)
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_INCLUDES ${MOCKITNOW_LIBDW_INCLUDE})
  set(CMAKE_REQUIRED_LIBRARIES ${MOCKITNOW_LIBDW})
  check_cxx_source_compiles("#include <elfutils/libdwfl.h>
    int main() { return dwfl_begin(nullptr) != nullptr; }" MOCKITNOW_LIBDW_LINKS)
  unset(CMAKE_REQUIRED_INCLUDES)
  unset(CMAKE_REQUIRED_LIBRARIES)
  set(_mockitnow_libdw_ok ${MOCKITNOW_LIBDW_LINKS})
endif()
if(_mockitnow_libdw_ok)
  # The DWARF index, the inlined copies found in it, the signatures read from it.
  set(_elf ${_mockitnow_platform}/objfmt/elf)
  list(APPEND MOCKITNOW_PLATFORM_SOURCES
    ${_elf}/dwarf-index-elf.cpp ${_elf}/inlined-dwarf-elf.cpp ${_elf}/signature-dwarf-elf.cpp)
  # Built against the found library, installed naming it (-ldw), so the
  # exported target works where libdw-dev lives elsewhere.
  set(MOCKITNOW_PLATFORM_LIBS
    $<BUILD_INTERFACE:${MOCKITNOW_LIBDW}> $<INSTALL_INTERFACE:dw>)
  set(MOCKITNOW_HAS_LIBDW ON)
elseif(CMAKE_SIZEOF_VOID_P EQUAL 8 OR MOCKITNOW_REQUIRE_LIBDW)
  # The x86-64 argument reader cannot do without it, and a 64-bit host has
  # no reason to lack it: required.
  message(FATAL_ERROR "MockItNow needs libdw (elfutils) to read debug information "
                      "(inlined copies of mocked functions; the instrument-functions "
                      "backend's arguments): install libdw-dev for this "
                      "${CMAKE_SIZEOF_VOID_P}-byte target (Debian/Ubuntu: apt-get install "
                      "libdw-dev, for -m32 libdw-dev:i386 after dpkg --add-architecture "
                      "i386; tools/install-deps does both)")
else()
  list(APPEND MOCKITNOW_PLATFORM_SOURCES ${_mockitnow_platform}/objfmt/elf/inlined-none-elf.cpp)
  set(MOCKITNOW_HAS_LIBDW OFF)
  message(STATUS "MockItNow: no libdw for this ${CMAKE_SIZEOF_VOID_P}-byte target "
                 "(libdw-dev for it): inlined copies of registered functions are not "
                 "looked for")
endif()
message(STATUS "MockItNow: port ${MOCKITNOW_ABI}, backend ${MOCKITNOW_BACKEND}")
