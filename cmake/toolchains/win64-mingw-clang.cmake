# 64-bit Windows (the Microsoft x64 convention) with clang and the
# mingw-w64 runtime, on a Debian host; tests run under wine.
#
#   cmake -S . -B build/win64-clang --toolchain cmake/toolchains/win64-mingw-clang.cmake
#
# Needs clang, g++-mingw-w64-x86-64-posix (its headers, libstdc++ and
# runtime) and wine64. Debian's clang does not find that gcc's install
# (its folder is named 12-posix), so its C++ headers and libraries are
# named here: the newest /usr/lib/gcc/x86_64-w64-mingw32/*-posix.
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR AMD64)
set(MOCKITNOW_MINGW_TRIPLE x86_64-w64-mingw32)
set(CMAKE_C_COMPILER clang)
set(CMAKE_CXX_COMPILER clang++)
foreach(_lang C CXX ASM)
  set(CMAKE_${_lang}_COMPILER_TARGET ${MOCKITNOW_MINGW_TRIPLE})
endforeach()
set(CMAKE_RC_COMPILER ${MOCKITNOW_MINGW_TRIPLE}-windres)
file(GLOB _mockitnow_gcc_dirs LIST_DIRECTORIES true /usr/lib/gcc/${MOCKITNOW_MINGW_TRIPLE}/*-posix)
if(NOT _mockitnow_gcc_dirs)
  message(FATAL_ERROR "win64 clang toolchain: no /usr/lib/gcc/${MOCKITNOW_MINGW_TRIPLE}/*-posix "
                      "(apt-get install g++-mingw-w64-x86-64-posix)")
endif()
list(SORT _mockitnow_gcc_dirs COMPARE NATURAL ORDER DESCENDING)
list(GET _mockitnow_gcc_dirs 0 _gcc)
# gcc's libstdc++ keeps thread_local data (std::call_once's, say) in
# emulated TLS (__emutls_v.*): clang must use the same, not native TLS.
# --sysroot keeps the host's /usr/include (glibc's headers) off the path.
set(_sysroot "--sysroot=/usr/${MOCKITNOW_MINGW_TRIPLE}")
set(CMAKE_C_FLAGS_INIT "${_sysroot} -femulated-tls")
set(CMAKE_ASM_FLAGS_INIT "${_sysroot}")
set(CMAKE_CXX_FLAGS_INIT
    "${_sysroot} -femulated-tls -isystem ${_gcc}/include/c++ -isystem ${_gcc}/include/c++/${MOCKITNOW_MINGW_TRIPLE} -isystem ${_gcc}/include/c++/backward")
# -pthread: libgcc_eh's emulated TLS needs winpthreads after it on the link
# line (a static DLL fails with "undefined reference to pthread_key_create").
foreach(_kind EXE SHARED MODULE)
  set(CMAKE_${_kind}_LINKER_FLAGS_INIT "${_sysroot} -L${_gcc} -pthread")
endforeach()
# clang puts its own -lstdc++ last, after which winpthread (which libstdc++
# needs with the posix thread model) is not searched again: both are named
# here, before CMake's usual Windows libraries.
set(CMAKE_CXX_STANDARD_LIBRARIES
    "-lstdc++ -lwinpthread -lkernel32 -luser32 -lgdi32 -lwinspool -lshell32 -lole32 -loleaut32 -luuid -lcomdlg32 -ladvapi32"
    CACHE STRING "Libraries linked into every C++ executable and shared library")
include(${CMAKE_CURRENT_LIST_DIR}/mingw-common.cmake)
