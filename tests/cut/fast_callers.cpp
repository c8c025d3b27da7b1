#include "cut/fast.h"

namespace Fast {
int CallTriple(int x) { return Triple(x) + 0; }
}  // namespace Fast
