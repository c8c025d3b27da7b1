# 64-bit Windows (the Microsoft x64 convention) with mingw-w64 gcc, on a
# Debian host; tests run under wine.
#
#   cmake -S . -B build/win64 --toolchain cmake/toolchains/win64-mingw-gcc.cmake
#
# Needs g++-mingw-w64-x86-64-posix (the posix thread model, for std::thread)
# and wine64. Everything is linked statically (libstdc++, libgcc,
# winpthread), so a test executable needs no DLL beside it under wine.
# GoogleTest is built from /usr/src/googletest (Debian: googletest) for this
# toolchain, as for i386.
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR AMD64)
set(MOCKITNOW_MINGW_TRIPLE x86_64-w64-mingw32)
set(CMAKE_C_COMPILER ${MOCKITNOW_MINGW_TRIPLE}-gcc-posix)
set(CMAKE_CXX_COMPILER ${MOCKITNOW_MINGW_TRIPLE}-g++-posix)
set(CMAKE_RC_COMPILER ${MOCKITNOW_MINGW_TRIPLE}-windres)
include(${CMAKE_CURRENT_LIST_DIR}/mingw-common.cmake)
