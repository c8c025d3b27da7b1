# mockitnow_instrument(<target> [PATCHABLE] [KEEP_INLINING]): build
# <target>'s own C and C++ sources with the hook MockItNow needs at the entry
# of every function: -pg -mfentry, or -finstrument-functions when
# MOCKITNOW_BACKEND is instrument-functions.
#
# Inlining policy. A call the compiler inlined never reaches the hook, so a
# mock of a function that was inlined into a caller in its own file would be
# bypassed there. By default the target keeps out of line every function its
# source did not ask to inline (gcc: -fno-inline-functions
# -fno-inline-small-functions -fno-inline-functions-called-once; clang:
# -finline-hint-functions, which unlike clang's -fno-inline-functions still
# inlines member functions defined in their class: -fno-inline-functions
# made template-heavy code 24x slower). Functions declared `inline` and member functions
# defined in their class stay the compiler's choice. KEEP_INLINING leaves the
# compiler's inlining as it is, for code under test whose speed is measured;
# then keep a mocked function out of line yourself (MOCKITNOW_MOCKABLE, or
# define it in another file than its callers).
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
# Debug information: -g unless the build already asks for some, so that
# registration can report where a mocked function was inlined anyway.
#
# The flags are compile-only on purpose: linking with -pg would pull in
# gcrt1.o and write gmon.out. Link-time optimisation is switched off for the
# target because it lets callers see through the functions a test mocks.
include_guard(GLOBAL)

function(mockitnow_instrument target)
  cmake_parse_arguments(PARSE_ARGV 1 MIN "PATCHABLE;KEEP_INLINING" "" "")
  if(NOT TARGET ${target})
    message(FATAL_ERROR "mockitnow_instrument: ${target} is not a target")
  endif()
  get_target_property(_type ${target} TYPE)
  set(_flags)
  set(_gnu_flags)
  set(_clang_flags)
  set(_scope PRIVATE)
  if(_type STREQUAL "INTERFACE_LIBRARY")
    set(_scope INTERFACE)
  endif()
  # Flags are chosen per language from that language's compiler, so a C-only
  # project (no C++ compiler) and a mixed C/C++ one both get the right ones.
  set(_ids)
  set(_debug_langs)
  string(TOUPPER "${CMAKE_BUILD_TYPE}" _config)
  get_target_property(_own_options ${target} COMPILE_OPTIONS)
  foreach(_lang C CXX)
    if(CMAKE_${_lang}_COMPILER_ID)
      # Debug information shows where the compiler inlined a mocked function
      # (registration reports it): -g where the build has no -g of its own
      # (never a second -g, which would lower -g3). -g1 is not enough: gcc
      # -g1 leaves out an inlined copy folded into its caller's arithmetic,
      # clang -g1 every linkage name (no parameter types in the caller's
      # name, no matching of an `inline` function's copies across files).
      # So a build whose own level is below 2 (-g0, -g1, -gline-tables-only,
      # -gmlt, -gline-directives-only; common to keep release binaries
      # small) gets -g too: it comes after the build's flags, and the last
      # level given wins, for the code under test only.
      set(_build_flags " ${CMAKE_${_lang}_FLAGS} ${CMAKE_${_lang}_FLAGS_${_config}} ${_own_options} ")
      if(_build_flags MATCHES "[ ;]-g(0|1|line-tables-only|mlt|line-directives-only)[ ;]"
         OR NOT _build_flags MATCHES "[ ;]-g")
        list(APPEND _debug_langs ${_lang})
      endif()
      if(NOT CMAKE_${_lang}_COMPILER_ID MATCHES "^(GNU|Clang)$")
        message(FATAL_ERROR "mockitnow_instrument: the ${_lang} compiler "
                            "${CMAKE_${_lang}_COMPILER_ID} is not supported "
                            "(GCC or Clang with -pg -mfentry are)")
      endif()
      list(APPEND _ids ${CMAKE_${_lang}_COMPILER_ID})
    endif()
  endforeach()
  if(NOT _ids)
    message(FATAL_ERROR "mockitnow_instrument(${target}): neither C nor C++ is enabled "
                        "in this project (project(... C) or project(... CXX))")
  endif()
  if(NOT DEFINED MOCKITNOW_BACKEND OR MOCKITNOW_BACKEND STREQUAL "fentry")
    if(MIN_PATCHABLE)
      set(_flags -fpatchable-function-entry=5)
    else()
      set(_flags -pg -mfentry)
      if(WIN32 AND CMAKE_SIZEOF_VOID_P EQUAL 4)
        # MSVC /Gh's hook as its x86 objects spell it (_penter with the
        # i386 underscore); gcc writes the name given as it is.
        list(APPEND _gnu_flags -mfentry-name=__penter)
      elseif(WIN32)
        # MSVC /Gh's name for the hook; clang has no such flag and calls
        # __fentry__, which the Windows thunk also answers to.
        list(APPEND _gnu_flags -mfentry-name=_penter)
      endif()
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
      list(APPEND _clang_flags -gdwarf-aranges -grecord-command-line)
    endif()
  else()
    message(FATAL_ERROR "mockitnow_instrument: unknown MOCKITNOW_BACKEND '${MOCKITNOW_BACKEND}'")
  endif()
  # Identical code folding would make two functions one, so mocking one
  # would mock both. Clones (F.constprop.N for constant arguments at -O3,
  # F.part.N after partial inlining) are called by F's same-TU callers
  # instead of F and would bypass its mock (MockItNow reports it if they
  # are made anyway; docs/hazards.md).
  list(APPEND _gnu_flags -fno-ipa-icf -fno-ipa-cp-clone -fno-partial-inlining)
  if(NOT MIN_KEEP_INLINING)
    list(APPEND _gnu_flags -fno-inline-functions -fno-inline-small-functions
                           -fno-inline-functions-called-once)
    list(APPEND _clang_flags -finline-hint-functions)
    # Out of line is not enough: a caller that can see the callee's body
    # may still delete a call whose result it does not use, merge two calls
    # with the same arguments, fold a constant return or drop the landing
    # pad around a callee it proved cannot throw. The hook is added after
    # those decisions, so the mock never hears of the call. gcc's
    # live-patching level inline-clone turns off exactly the
    # inter-procedural analyses that learn from a body (pure-const,
    # ipa-cp/vrp/bit-cp, ipa-ra, modref...) and keeps inlining of what is
    # declared inline (inline-only-static would stop std::vector's members
    # being inlined); -fno-ipa-sra stops the .isra clones it still allows.
    # clang has no such switch, so its functions are made
    # interposable (as if a shared library could replace them), which
    # forbids the same analyses. Calls stay direct when the code is linked
    # into an executable. (Not for gcc: there -fPIC would turn an
    # always_inline function that is not declared inline into a compile
    # error, and gcc refuses -fpic with -mfentry on i386.) Neither stops a
    # caller dropping the landing pad around a callee that cannot throw:
    # clang decides that in its front end, gcc in a local pass.
    list(APPEND _gnu_flags -flive-patching=inline-clone -fno-ipa-sra)
    list(APPEND _clang_flags -fPIC -fsemantic-interposition)
  endif()
  list(APPEND _flags -fno-lto)
  if(CMAKE_SIZEOF_VOID_P EQUAL 4 AND "GNU" IN_LIST _ids AND
     NOT MIN_PATCHABLE AND NOT MOCKITNOW_BACKEND STREQUAL "instrument-functions")
    # gcc: "-mfentry isn't supported for 32-bit in combination with -fpic".
    list(APPEND _gnu_flags -fno-pie -fno-pic)
    set_property(TARGET ${target} PROPERTY POSITION_INDEPENDENT_CODE OFF)
  endif()
  if(_debug_langs)
    string(REPLACE ";" "," _debug_langs "${_debug_langs}")
    target_compile_options(${target} ${_scope} $<$<COMPILE_LANGUAGE:${_debug_langs}>:-g>)
  endif()
  target_compile_options(${target} ${_scope}
    $<$<COMPILE_LANGUAGE:C,CXX>:${_flags}>
    $<$<COMPILE_LANG_AND_ID:C,GNU>:${_gnu_flags}>
    $<$<COMPILE_LANG_AND_ID:CXX,GNU>:${_gnu_flags}>
    $<$<COMPILE_LANG_AND_ID:C,Clang>:${_clang_flags}>
    $<$<COMPILE_LANG_AND_ID:CXX,Clang>:${_clang_flags}>)
  if(MIN_PATCHABLE AND "GNU" IN_LIST _ids)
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
    if(WIN32)
      # A DLL's hook calls are bound when it is linked: it carries
      # MockItNow::Hook, a stub that jumps to the executable's thunk (found
      # when the DLL loads). Never MockItNow itself: a second dispatcher.
      if(NOT TARGET MockItNow::Hook)
        message(FATAL_ERROR "mockitnow_instrument(${target}): a DLL under test links "
                            "MockItNow::Hook; find_package(MockItNow) or "
                            "add_subdirectory() MockItNow first")
      endif()
      target_link_libraries(${target} PRIVATE MockItNow::Hook)
    else()
      # Bind the library's PLT at load time: clang's hook call goes through
      # __fentry__@plt, and registration must see where that slot leads.
      target_link_options(${target} PRIVATE "LINKER:-z,now")
    endif()
  endif()
  set_property(TARGET ${target} PROPERTY INTERPROCEDURAL_OPTIMIZATION OFF)
  set_property(TARGET ${target} APPEND PROPERTY MOCKITNOW_INSTRUMENTED ON)
  if(MIN_PATCHABLE)
    set_property(TARGET ${target} PROPERTY MOCKITNOW_INSTRUMENTED_PATCHABLE ON)
  endif()
endfunction()
