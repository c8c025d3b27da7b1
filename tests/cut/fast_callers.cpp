#include "cut/fast.h"

namespace Fast {
int CallTriple(int x) { return Triple(x) + 0; }
// The widened value used as an int: a caller compiled to rely on the
// extension of a narrow return (clang does) sees a wrong sum if it is missing.
int SmallPlusOne(int x) { return Small(x) + 1; }
int TripleThroughWide(int x) { return Triple(x) + static_cast<int>(Wide(0) >> 33); }
}  // namespace Fast
