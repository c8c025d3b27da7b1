// Instrumented, -O2, its own TU: nothing can infer it does not throw.
#include "cut/exc.h"

namespace ex {
int Leaf(int x) { return x * 2; }
int NoexceptLeaf(int x) noexcept { return x * 3; }
}  // namespace ex
