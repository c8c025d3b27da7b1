// Instrumented, -O2: callers in another TU than their callees (the rule).
#include "cut/hazards.h"

namespace hz {
int XtuCaller(int x) { return InlCallee(x) + 1; }
int DeclaredPureCaller(int x) { return DeclaredPure(x) + DeclaredPure(x); }
int Heavy(int x) { return x ^ 0x5a; }
}  // namespace hz
