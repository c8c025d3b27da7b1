# mockitnow_instrument(<target> [PATCHABLE]): build <target>'s own sources
# with the hook MockItNow needs at the entry of every function: -pg -mfentry,
# or -finstrument-functions when MOCKITNOW_BACKEND is instrument-functions.
#
# Default: -pg -mfentry, every function starts with `call __fentry__` (about
# one extra call and a byte test per call while nothing is mocked).
# PATCHABLE: -fpatchable-function-entry=5, every function starts with a
# 5-byte NOP pad (gcc: five 1-byte NOPs, clang: one 5-byte NOP on x86-64,
# 2+2+1 bytes of NOPs on i386) that costs
# next to nothing; registering a function patches its pad into a call to the
# hook and the end of the Mocker restores the NOPs (docs/performance.md has
# the threading rule).
#
# The flags are compile-only on purpose: linking with -pg would pull in
# gcrt1.o and write gmon.out. Link-time optimisation is switched off for the
# target because it lets callers see through the functions a test mocks.
include_guard(GLOBAL)

function(mockitnow_instrument target)
  cmake_parse_arguments(PARSE_ARGV 1 MIN "PATCHABLE" "" "")
  if(NOT TARGET ${target})
    message(FATAL_ERROR "mockitnow_instrument: ${target} is not a target")
  endif()
  get_target_property(_type ${target} TYPE)
  set(_scope PRIVATE)
  if(_type STREQUAL "INTERFACE_LIBRARY")
    set(_scope INTERFACE)
  endif()
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "mockitnow_instrument: ${CMAKE_CXX_COMPILER_ID} is not supported "
                        "(GCC or Clang with -pg -mfentry are)")
  endif()
  if(NOT DEFINED MOCKITNOW_BACKEND OR MOCKITNOW_BACKEND STREQUAL "fentry")
    if(MIN_PATCHABLE)
      set(_flags -fpatchable-function-entry=5)
    else()
      set(_flags -pg -mfentry)
    endif()
  elseif(MOCKITNOW_BACKEND STREQUAL "instrument-functions")
    if(MIN_PATCHABLE)
      message(FATAL_ERROR "mockitnow_instrument(${target} PATCHABLE): patchable pads need "
                          "MOCKITNOW_BACKEND=fentry")
    endif()
    # The hook runs after the prologue; MockItNow unwinds from it to the
    # caller with the unwind tables, so they must be complete (asynchronous).
    set(_flags -finstrument-functions -fasynchronous-unwind-tables)
    if(CMAKE_SIZEOF_VOID_P EQUAL 8)
      # x86-64 reads the arguments through the DWARF parameter locations.
      # clang: libdw finds the function by .debug_aranges, and the producer
      # string must carry -O (clang -O0 locations are wrong at the hook).
      list(APPEND _flags -g)
      if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        list(APPEND _flags -gdwarf-aranges -grecord-command-line)
      endif()
    endif()
  else()
    message(FATAL_ERROR "mockitnow_instrument: unknown MOCKITNOW_BACKEND '${MOCKITNOW_BACKEND}'")
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # Identical code folding would make two functions one, so mocking one
    # would mock both. Clones (F.constprop.N for constant arguments at -O3,
    # F.part.N after partial inlining) are called by F's same-TU callers
    # instead of F and would bypass its mock (MockItNow reports it if they
    # are made anyway; docs/hazards.md).
    list(APPEND _flags -fno-ipa-icf -fno-ipa-cp-clone -fno-partial-inlining)
  endif()
  list(APPEND _flags -fno-lto)
  if(CMAKE_SIZEOF_VOID_P EQUAL 4 AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND
     NOT MIN_PATCHABLE AND NOT MOCKITNOW_BACKEND STREQUAL "instrument-functions")
    # gcc: "-mfentry isn't supported for 32-bit in combination with -fpic".
    list(APPEND _flags -fno-pie -fno-pic)
    set_property(TARGET ${target} PROPERTY POSITION_INDEPENDENT_CODE OFF)
  endif()
  target_compile_options(${target} ${_scope} $<$<COMPILE_LANGUAGE:C,CXX>:${_flags}>)
  if(MIN_PATCHABLE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # gcc's pad records break links that drop a COMDAT copy from this target
    # (the script says why); whatever links the target gets the discard, so
    # a static library passes it on.
    set(_link_scope PRIVATE)
    if(_type MATCHES "^(STATIC|OBJECT|INTERFACE)_LIBRARY$")
      set(_link_scope INTERFACE)
    endif()
    target_link_options(${target} ${_link_scope}
      "LINKER:-T,${CMAKE_CURRENT_FUNCTION_LIST_DIR}/MockItNowNoPatchableRecords.ld")
  endif()
  if(_type STREQUAL "SHARED_LIBRARY" OR _type STREQUAL "MODULE_LIBRARY")
    # Bind the library's PLT at load time: clang's hook call goes through
    # __fentry__@plt, and registration must see where that slot leads.
    target_link_options(${target} PRIVATE "LINKER:-z,now")
  endif()
  set_property(TARGET ${target} PROPERTY INTERPROCEDURAL_OPTIMIZATION OFF)
  set_property(TARGET ${target} APPEND PROPERTY MOCKITNOW_INSTRUMENTED ON)
endfunction()
