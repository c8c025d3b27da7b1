// Built KEEP_INLINING and always -O2, so the -O0 legs see inlining too.
// The lines of Api's call are pinned by inlined.h (kApiCallLine).
#include "cut/inlined.h"

namespace inl_o2 {

int Helper(const char* s) { return s[0] + 2; }
int Api(const char* s) { return 2 * Helper(s); }
__attribute__((noinline)) int Kept(int x) { return x + 9; }
int UsesKept(int x) { return 2 * Kept(x); }

int Meter::Step(const char* s) { return s[0] * 3; }
int Meter::Twice(const char* s) { return Step(s) + Step(s + 1); }

}  // namespace inl_o2
