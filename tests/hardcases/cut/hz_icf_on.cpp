// Instrumented, -O2, and (gcc) -fipa-icf put back after -fno-ipa-icf.
#include "cut/hazards.h"

namespace hz {
int IcfOnA(int x) { return x * 9 + 1; }
int IcfOnB(int x) { return x * 9 + 1; }
}  // namespace hz
