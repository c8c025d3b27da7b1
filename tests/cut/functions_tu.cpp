// Instrumented through its source-file properties, linked as an object of the
// test executable itself (no library in between).
#include "cut/functions.h"

namespace Tu {
int Scale(int x) { return x * 10; }
}  // namespace Tu
