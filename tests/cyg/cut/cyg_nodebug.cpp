// Instrumented code under test WITHOUT debug information (-g0, set in
// tests/cyg/CMakeLists.txt): the x86-64 instrument-functions backend can
// still return and throw for it, and says why it cannot read its arguments.
#include "cut/cyg_cut.h"

int CygNoDebug(int a, int b) { return a * 10 + b; }

// (No std::string here: clang's -finstrument-functions leaves libstdc++ 12's
// always-inline string internals as calls the library does not export.)
const long& CygNoDebugSlot(int i) {
  static const long slots[4] = {0, 10, 20, 30};
  return slots[i % 4];
}

int CygNoDebugTimes100(int a) { return a * 100; }
