# The sources of the x86 ports (x86_64-sysv, i386-sysv) for the backend in
# MOCKITNOW_BACKEND: what every port shares from platform/x86 plus the port's
# own thunk and ABI file. Included by cmake/MockItNowPlatform.cmake with
# MOCKITNOW_ABI set; sets MOCKITNOW_PLATFORM_SOURCES.
set(_x86 ${CMAKE_CURRENT_LIST_DIR})
set(_abi ${CMAKE_CURRENT_LIST_DIR}/../${MOCKITNOW_ABI})
if(MOCKITNOW_BACKEND STREQUAL "fentry")
  set(MOCKITNOW_PLATFORM_SOURCES
    ${_x86}/code-x86.cpp
    ${_x86}/decode-x86.cpp
    ${_x86}/patch-x86.cpp
    ${_abi}/fentry-${MOCKITNOW_ABI}.S
    ${_abi}/platform-${MOCKITNOW_ABI}.cpp)
else()  # instrument-functions
  # Self-contained: no thunk, so no vector-width selection (platform-<abi>.cpp).
  # The DWARF argument reader may be more than one file (cyg-dwarf-*-<abi>.cpp).
  file(GLOB _dwarf_parts ${_abi}/cyg-dwarf-*${MOCKITNOW_ABI}.cpp)
  set(MOCKITNOW_PLATFORM_SOURCES
    ${_x86}/code-x86.cpp
    ${_x86}/cyg-x86.cpp
    ${_abi}/cyg-${MOCKITNOW_ABI}.S
    ${_dwarf_parts})
endif()
