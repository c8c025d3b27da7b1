// NOT instrumented.
#include "cut/hazards.h"

namespace hz {
int NotInstrumentedHz(int x) { return x + 100; }
}  // namespace hz
