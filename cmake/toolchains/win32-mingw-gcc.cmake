# 32-bit Windows (Win32: cdecl, thiscall members, stdcall/fastcall) with
# mingw-w64 gcc, on a Debian host. Build-only: this VM cannot run 32-bit
# Windows code (wine's 32-bit half is an i386 ELF program, and i386 ELF
# runs here only under qemu-i386), so ctest runs no test executable; it
# runs the checks that read the built objects instead (see the README).
#
#   cmake -S . -B build/win32 --toolchain cmake/toolchains/win32-mingw-gcc.cmake
#
# Needs g++-mingw-w64-i686-posix (the posix thread model, for std::thread).
# Everything is linked statically, as for Win64. GoogleTest is built from
# /usr/src/googletest (Debian: googletest) for this toolchain.
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR i686)
set(MOCKITNOW_MINGW_TRIPLE i686-w64-mingw32)
set(CMAKE_C_COMPILER ${MOCKITNOW_MINGW_TRIPLE}-gcc-posix)
set(CMAKE_CXX_COMPILER ${MOCKITNOW_MINGW_TRIPLE}-g++-posix)
set(CMAKE_RC_COMPILER ${MOCKITNOW_MINGW_TRIPLE}-windres)
include(${CMAKE_CURRENT_LIST_DIR}/mingw-common.cmake)
