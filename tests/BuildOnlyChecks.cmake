# What ctest runs for a build-only target (MOCKITNOW_BUILD_ONLY: 32-bit
# Windows on this host), after every test program has been built: checks
# that read the built code with the toolchain's objdump
# (tests/CheckBuiltObjects.cmake), beside the host-only tests that
# cmake/MockItNowTesting.cmake lets through. Included from the top-level
# CMakeLists.txt, once tests and examples are defined.
include_guard(GLOBAL)
if(NOT CMAKE_OBJDUMP)
  message(FATAL_ERROR "MockItNow: a build-only target needs the toolchain's objdump to check "
                      "the built objects (CMAKE_OBJDUMP is not set)")
endif()
set(_check ${CMAKE_CURRENT_LIST_DIR}/CheckBuiltObjects.cmake)

function(_mockitnow_all_targets dir out)
  get_property(_t DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(_subs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(_s IN LISTS _subs)
    _mockitnow_all_targets(${_s} _more)
    list(APPEND _t ${_more})
  endforeach()
  set(${out} ${_t} PARENT_SCOPE)
endfunction()
_mockitnow_all_targets(${PROJECT_SOURCE_DIR} _targets)

# The code under test: every instrumented library, its own hook form.
set(_calls)
set(_pads)
set(_dlls)
foreach(_t IN LISTS _targets)
  get_target_property(_type ${_t} TYPE)
  get_target_property(_inst ${_t} MOCKITNOW_INSTRUMENTED)
  if(NOT _inst OR NOT _type MATCHES "^(STATIC|SHARED|MODULE)_LIBRARY$")
    continue()
  endif()
  # An archive holds just the code under test; a DLL holds the runtime
  # linked into it too, so its own objects are read instead.
  set(_code "$<TARGET_FILE:${_t}>")
  if(_type MATCHES "^(SHARED|MODULE)_LIBRARY$")
    list(APPEND _dlls "$<TARGET_FILE:${_t}>")
    set(_code "$<JOIN:$<TARGET_OBJECTS:${_t}>,|>")
  endif()
  get_target_property(_pad ${_t} MOCKITNOW_INSTRUMENTED_PATCHABLE)
  if(_pad)
    list(APPEND _pads "${_code}")
  else()
    list(APPEND _calls "${_code}")
  endif()
endforeach()
if(NOT _calls OR NOT _dlls)
  message(FATAL_ERROR "MockItNow: the build-only checks found no instrumented library "
                      "(or no instrumented DLL) among this build's targets")
endif()
# The hook the code under test calls: what mockitnow_instrument() names.
if(CMAKE_SIZEOF_VOID_P EQUAL 4)
  set(_hook __penter)
else()
  set(_hook _penter)
endif()
string(JOIN "|" _calls ${_calls})
add_test(NAME build_only.every_function_begins_with_the_hook_call
  COMMAND ${CMAKE_COMMAND} -DMODE=hook_calls -DOBJDUMP=${CMAKE_OBJDUMP} -DHOOK=${_hook}
          "-DFILES=${_calls}" -P ${_check})
if(_pads)
  string(JOIN "|" _pads ${_pads})
  add_test(NAME build_only.every_patchable_function_begins_with_its_pad
    COMMAND ${CMAKE_COMMAND} -DMODE=hook_calls -DOBJDUMP=${CMAKE_OBJDUMP} -DHOOK=nop
            "-DFILES=${_pads}" -P ${_check})
endif()
# The thunk assembled into MockItNow, under each of its names; the hook
# stub into MockItNow::Hook.
add_test(NAME build_only.thunk_assembled
  COMMAND ${CMAKE_COMMAND} -DMODE=symbols -DOBJDUMP=${CMAKE_OBJDUMP}
          "-DFILES=$<TARGET_FILE:MockItNow::MockItNow>" "-DSYMBOLS=${_hook}|__fentry__|___fentry__"
          -P ${_check})
add_test(NAME build_only.hook_stub_assembled
  COMMAND ${CMAKE_COMMAND} -DMODE=symbols -DOBJDUMP=${CMAKE_OBJDUMP}
          "-DFILES=$<TARGET_FILE:MockItNow::Hook>"
          "-DSYMBOLS=${_hook}|__fentry__|_mockitnow_hook_unbound|_mockitnow_hook_target"
          -P ${_check})
# A test executable exports the thunk as `_penter`, which a DLL's stub
# looks up; no DLL exports its own stub.
get_property(_programs GLOBAL PROPERTY MOCKITNOW_NOT_RUN_PROGRAMS)
list(GET _programs 0 _exe)
add_test(NAME build_only.executable_exports_the_thunk
  COMMAND ${CMAKE_COMMAND} -DMODE=exports -DOBJDUMP=${CMAKE_OBJDUMP} -DEXPORT=_penter
          "-DFILES=${_exe}" -P ${_check})
string(JOIN "|" _dlls ${_dlls})
add_test(NAME build_only.dlls_keep_their_hook_stub_private
  COMMAND ${CMAKE_COMMAND} -DMODE=exports -DOBJDUMP=${CMAKE_OBJDUMP} -DEXPORT=_penter -DABSENT=ON
          "-DFILES=${_dlls}" -P ${_check})
# Every test program was built; the tests that would run them are named.
get_property(_not_run GLOBAL PROPERTY MOCKITNOW_NOT_RUN)
string(JOIN "|" _programs ${_programs})
string(JOIN "|" _not_run ${_not_run})
add_test(NAME build_only.tests_not_run
  COMMAND ${CMAKE_COMMAND} -DMODE=programs "-DFILES=${_programs}" "-DNAMES=${_not_run}"
          -P ${_check})
set_tests_properties(
  build_only.every_function_begins_with_the_hook_call build_only.thunk_assembled
  build_only.hook_stub_assembled build_only.executable_exports_the_thunk
  build_only.dlls_keep_their_hook_stub_private build_only.tests_not_run
  PROPERTIES LABELS build_only)
if(_pads)
  set_tests_properties(build_only.every_patchable_function_begins_with_its_pad
                       PROPERTIES LABELS build_only)
endif()
