// Instrumented code under test WITHOUT debug information (-g0, set in
// tests/cyg/CMakeLists.txt): the x86-64 instrument-functions backend can
// still return and throw for it, and says why it cannot read its arguments.
#include "cut/cyg_cut.h"

int CygNoDebug(int a, int b) { return a * 10 + b; }

const std::string& CygNoDebugName(int i) {
  static const std::string names[4] = {"zero", "one", "two", "three"};
  return names[i % 4];
}

int CygNoDebugTimes100(int a) { return a * 100; }
