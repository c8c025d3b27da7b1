# 32-bit x86 Linux (i386 System V) on an x86-64 Debian host.
#
#   cmake -S . -B build/x86 --toolchain cmake/toolchains/i386-linux.cmake
#
# Needs gcc-multilib/g++-multilib (the -m32 runtime; clang uses the same
# one) and qemu-user: this VM cannot exec 32-bit binaries itself, so tests
# run under qemu-i386 as CMake's crosscompiling emulator, which ctest, add_test
# and gtest_discover_tests all honour. The compilers are chosen by the preset
# (CMAKE_C_COMPILER / CMAKE_CXX_COMPILER), CC / CXX or CMake's default, not
# here.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR i686)
set(CMAKE_LIBRARY_ARCHITECTURE i386-linux-gnu)

foreach(_lang C CXX ASM)
  set(CMAKE_${_lang}_FLAGS_INIT "-m32")
endforeach()
foreach(_kind EXE SHARED MODULE)
  set(CMAKE_${_kind}_LINKER_FLAGS_INIT "-m32")
endforeach()

# gcc refuses -mfentry together with -fpic on i386 ("'-mfentry' isn't
# supported for 32-bit in combination with '-fpic'"), and Debian's gcc
# builds PIE by default: compile everything -fno-pie and link -no-pie.
# Clang keeps its PIE default: it emits a plain PC32 call to __fentry__ and
# the thunk has a PIC variant, so that combination is exercised too.
# (The toolchain file runs before compiler detection, so the check is on the
# name of the compiler CMake is about to choose: CMAKE_<LANG>_COMPILER as the
# preset or command line gives it, else CC / CXX, else cc / c++, which CMake
# tries first; followed through its links, since Debian's cc and c++ are
# links to gcc and g++ unless clang was made the default.)
function(_mockitnow_chosen_compiler lang env default out)
  set(compiler "${CMAKE_${lang}_COMPILER}")
  if(NOT compiler)
    set(compiler "$ENV{${env}}")
    separate_arguments(compiler UNIX_COMMAND "${compiler}")  # "gcc -m32": the compiler
    if(compiler)
      list(GET compiler 0 compiler)
    endif()
  endif()
  if(NOT compiler)
    set(compiler ${default})
  endif()
  if(NOT IS_ABSOLUTE "${compiler}")
    find_program(_mockitnow_compiler_path NAMES ${compiler})
    if(_mockitnow_compiler_path)
      set(compiler "${_mockitnow_compiler_path}")
    endif()
    unset(_mockitnow_compiler_path CACHE)
  endif()
  # Both names: a link's own (/usr/lib/ccache/gcc leads to ccache) and what
  # it leads to (/usr/bin/cc to x86_64-linux-gnu-gcc-12).
  set(names "${compiler}")
  if(IS_ABSOLUTE "${compiler}")
    file(REAL_PATH "${compiler}" real)
    list(APPEND names "${real}")
  endif()
  set(${out} "${names}" PARENT_SCOPE)
endfunction()
_mockitnow_chosen_compiler(C CC cc _mockitnow_cc)
_mockitnow_chosen_compiler(CXX CXX c++ _mockitnow_cxx)
set(_mockitnow_gcc OFF)
foreach(_name IN LISTS _mockitnow_cc _mockitnow_cxx)
  if(_name MATCHES "(^|/)([^/]*-)?(gcc|g\\+\\+)(-[0-9.]+)?$")
    set(_mockitnow_gcc ON)
  endif()
endforeach()
if(_mockitnow_gcc)
  foreach(_lang C CXX ASM)
    string(APPEND CMAKE_${_lang}_FLAGS_INIT " -fno-pie")
  endforeach()
  string(APPEND CMAKE_EXE_LINKER_FLAGS_INIT " -no-pie")
endif()

find_program(MOCKITNOW_QEMU_I386 qemu-i386)
if(NOT MOCKITNOW_QEMU_I386)
  message(FATAL_ERROR "i386 toolchain: qemu-i386 not found; 32-bit test binaries "
                      "cannot run on this host without it (apt-get install qemu-user)")
endif()
set(CMAKE_CROSSCOMPILING_EMULATOR "${MOCKITNOW_QEMU_I386}" CACHE FILEPATH
    "Runs 32-bit binaries (tests, gtest discovery)")

# Headers and libraries come from the host's multilib/multiarch directories.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
