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

set(MOCKITNOW_PLATFORM_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/../platform/x86/decode-x86.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../platform/x86/patch-x86.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../platform/${MOCKITNOW_ABI}/fentry-${MOCKITNOW_ABI}.S
  ${CMAKE_CURRENT_LIST_DIR}/../platform/${MOCKITNOW_ABI}/platform-${MOCKITNOW_ABI}.cpp)
message(STATUS "MockItNow: port ${MOCKITNOW_ABI}")
