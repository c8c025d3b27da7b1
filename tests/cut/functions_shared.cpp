// Built as a SHARED library with -pg -mfentry: every hook call here goes
// through the library's PLT/GOT to whichever __fentry__ the dynamic linker
// binds (MockItNow's in the executable, if it is exported; else glibc's).
#include "cut/functions.h"

namespace Shared {
namespace {
int g_calls = 0;
}
int Square(int x) {
  ++g_calls;
  return x * x;
}
std::string Name(int x) { return "shared-" + std::to_string(x); }
const void* SquareAddressInsideLibrary() { return reinterpret_cast<const void*>(&Square); }
int Calls() { return g_calls; }
}  // namespace Shared
