// Deliberately built without instrumentation (see tests/CMakeLists.txt).
#include "cut/basics.h"

int NotInstrumented(int x) { return x + 1000; }
