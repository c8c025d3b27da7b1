// Instrumented code under test compiled with -O0 (tests/cyg/CMakeLists.txt):
// gcc stores the arguments where its DWARF says before the hook runs, clang
// only after it, so the x86-64 instrument-functions backend refuses clang's.
#include "cut/cyg_cut.h"

int CygUnoptimised(int a, int b) { return a * 100 + b; }
