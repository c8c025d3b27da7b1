// Instrumented, -O2: two functions with identical bodies.
#include "cut/hazards.h"

namespace hz {
int IcfA(int x) { return x * 7 + 3; }
int IcfB(int x) { return x * 7 + 3; }
}  // namespace hz
