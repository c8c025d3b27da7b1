// Built KEEP_INLINING at the build type's optimisation (tests/test_inlined.cpp).
// The lines of Api's call are pinned by inlined.h (kApiCallLine).
#include "cut/inlined.h"

namespace inl {

int Helper(const char* s) { return s[0] + 1; }
int Api(const char* s) { return 2 * Helper(s); }
__attribute__((noinline)) int Kept(int x) { return x + 7; }
int UsesKept(int x) { return 2 * Kept(x); }

}  // namespace inl
