# mockitnow_instrument(<target> [PATCHABLE]): build <target>'s own sources
# with the hook MockItNow needs at the entry of every function.
#
# The flags are compile-only on purpose: linking with -pg would pull in
# gcrt1.o and write gmon.out. Link-time optimisation is switched off for the
# target because it lets callers see through the functions a test mocks.
include_guard(GLOBAL)

function(mockitnow_instrument target)
  cmake_parse_arguments(PARSE_ARGV 1 MIN "" "" "")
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
  set(_flags -pg -mfentry)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # Identical code folding would make two functions one, so mocking one
    # would mock both.
    list(APPEND _flags -fno-ipa-icf)
  endif()
  list(APPEND _flags -fno-lto)
  if(CMAKE_SIZEOF_VOID_P EQUAL 4 AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # gcc: "-mfentry isn't supported for 32-bit in combination with -fpic".
    list(APPEND _flags -fno-pie -fno-pic)
    set_property(TARGET ${target} PROPERTY POSITION_INDEPENDENT_CODE OFF)
  endif()
  target_compile_options(${target} ${_scope} $<$<COMPILE_LANGUAGE:C,CXX>:${_flags}>)
  if(_type STREQUAL "SHARED_LIBRARY" OR _type STREQUAL "MODULE_LIBRARY")
    # Bind the library's PLT at load time: clang's hook call goes through
    # __fentry__@plt, and registration must see where that slot leads.
    target_link_options(${target} PRIVATE "LINKER:-z,now")
  endif()
  set_property(TARGET ${target} PROPERTY INTERPROCEDURAL_OPTIMIZATION OFF)
  set_property(TARGET ${target} APPEND PROPERTY MOCKITNOW_INSTRUMENTED ON)
endfunction()
