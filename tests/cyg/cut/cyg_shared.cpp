// Instrumented, in a shared library: see cyg_shared.h.
#include "cut/cyg_shared.h"

namespace CygShared {
int Scale(int x, int k) { return x * k; }
std::string Label(const std::string& s) { return "[" + s + "]"; }
}  // namespace CygShared
