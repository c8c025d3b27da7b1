# Installs mockitnow.pc (pkg-config) for builds without CMake: Cflags/Libs for
# the tests, and instrument_cflags_gcc / instrument_cflags_clang for the code
# under test, with the install prefix (the one `cmake --install --prefix`
# is given, written at install time).
#
# The instrumentation flags are not a second list: they are read from what
# mockitnow_instrument() (cmake/MockItNowInstrument.cmake) gives a probe
# target, for the default fentry backend and the default inlining policy, so a
# flag added there reaches the .pc too. -g is always listed (the function
# adds it only when the build has no -g of its own). A 32-bit build installs a
# 32-bit library, so its gcc flags carry -fno-pie -fno-pic as CMake's do.
include_guard(GLOBAL)

# The options mockitnow_instrument(<probe>) sets, as the compile line of a C++
# file built by `id` (GNU or Clang) would get them, in `out` (a string).
function(_mockitnow_pc_instrument_flags out id)
  # The probe sees a fentry build with no -g of its own, and for the gcc flags
  # a gcc (a clang build's probe would otherwise leave out gcc's i386 flags).
  set(MOCKITNOW_BACKEND fentry)
  set(CMAKE_C_COMPILER_ID ${id})
  set(CMAKE_CXX_COMPILER_ID ${id})
  set(CMAKE_CXX_FLAGS "")
  set(CMAKE_C_FLAGS "")
  string(TOUPPER "${CMAKE_BUILD_TYPE}" _config)
  set(CMAKE_CXX_FLAGS_${_config} "")
  set(CMAKE_C_FLAGS_${_config} "")
  set(_probe mockitnow_pc_probe_${id})
  add_library(${_probe} INTERFACE)
  mockitnow_instrument(${_probe})
  get_target_property(_options ${_probe} INTERFACE_COMPILE_OPTIONS)
  # Items look like $<$<COMPILE_LANGUAGE:C,CXX>:-pg;-mfentry> and
  # $<$<COMPILE_LANG_AND_ID:CXX,GNU>:...>: keep those for C++ (and `id`).
  # (The list's own semicolons become | first: a match would be split at them.)
  string(REPLACE ";" "|" _joined "${_options}")
  string(REGEX MATCHALL "\\$<\\$<COMPILE_LANG[A-Z_]*:[^>]*>:[^>]*>" _items "${_joined}")
  set(_flags)
  foreach(_item IN LISTS _items)
    if(NOT _item MATCHES "^\\$<\\$<(COMPILE_LANGUAGE|COMPILE_LANG_AND_ID):([^>]*)>:(.*)>$")
      continue()
    endif()
    set(_kind ${CMAKE_MATCH_1})
    string(REPLACE "," ";" _cond "${CMAKE_MATCH_2}")
    string(REPLACE "|" ";" _values "${CMAKE_MATCH_3}")
    if(_kind STREQUAL "COMPILE_LANGUAGE")
      set(_take OFF)
      if("CXX" IN_LIST _cond)
        set(_take ON)
      endif()
    else()
      list(GET _cond 0 _lang)
      list(GET _cond 1 _cid)
      set(_take OFF)
      if(_lang STREQUAL "CXX" AND _cid STREQUAL id)
        set(_take ON)
      endif()
    endif()
    if(_take)
      list(APPEND _flags ${_values})
    endif()
  endforeach()
  if(NOT "-pg" IN_LIST _flags OR NOT "-mfentry" IN_LIST _flags)
    message(FATAL_ERROR "MockItNowPkgConfig: could not read mockitnow_instrument()'s "
                        "flags for ${id} (got '${_options}'); update "
                        "cmake/MockItNowPkgConfig.cmake to the way it sets them")
  endif()
  list(JOIN _flags " " _flags)
  set(${out} "${_flags}" PARENT_SCOPE)
endfunction()

_mockitnow_pc_instrument_flags(MOCKITNOW_PC_INSTRUMENT_GCC GNU)
_mockitnow_pc_instrument_flags(MOCKITNOW_PC_INSTRUMENT_CLANG Clang)

# Libs: what MockItNow::MockItNow links (its INSTALL_INTERFACE form: -ldw),
# and the load-time binding registration relies on.
set(MOCKITNOW_PC_LIBS)
foreach(_lib ${CMAKE_DL_LIBS} ${MOCKITNOW_PLATFORM_LIBS})
  if(_lib MATCHES "^\\$<BUILD_INTERFACE:")
    continue()
  endif()
  string(REGEX REPLACE "^\\$<INSTALL_INTERFACE:(.*)>$" "\\1" _lib "${_lib}")
  if(NOT _lib MATCHES "^-")
    set(_lib "-l${_lib}")
  endif()
  list(APPEND MOCKITNOW_PC_LIBS "${_lib}")
endforeach()
if(NOT WIN32)
  list(APPEND MOCKITNOW_PC_LIBS "-Wl,-z,now")  # ELF: bind at load (see CMakeLists.txt)
endif()
list(JOIN MOCKITNOW_PC_LIBS " " MOCKITNOW_PC_LIBS)

# Everything but the prefix now; the prefix when installing.
foreach(_dir INCLUDEDIR LIBDIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${_dir}}")
    set(MOCKITNOW_PC_${_dir} "${CMAKE_INSTALL_${_dir}}")
  else()
    set(MOCKITNOW_PC_${_dir} "\${prefix}/${CMAKE_INSTALL_${_dir}}")
  endif()
endforeach()
set(MOCKITNOW_PC_PREFIX "@CMAKE_INSTALL_PREFIX@")  # filled in by install(CODE)
configure_file(${CMAKE_CURRENT_LIST_DIR}/mockitnow.pc.in
               ${CMAKE_CURRENT_BINARY_DIR}/mockitnow.pc.in @ONLY)
install(CODE "configure_file(\"${CMAKE_CURRENT_BINARY_DIR}/mockitnow.pc.in\"
                \"${CMAKE_CURRENT_BINARY_DIR}/pkgconfig-install/mockitnow.pc\" @ONLY)")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pkgconfig-install/mockitnow.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
