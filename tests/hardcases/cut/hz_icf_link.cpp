// Instrumented, one section per function, linked into a test executable
// with gold's --icf=all: the linker folds the two identical functions into
// one address, whatever the compiler did.
#include "cut/hazards.h"

namespace hz {
int IcfLinkA(int x) { return x * 7 + 3; }
int IcfLinkB(int x) { return x * 7 + 3; }
}  // namespace hz
