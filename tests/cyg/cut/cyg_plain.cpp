// Deliberately built without instrumentation (see tests/cyg/CMakeLists.txt).
#include "cut/cyg_cut.h"

int CygNotInstrumented(int x) { return x + 1000; }
