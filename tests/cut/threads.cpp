#include "cut/threads.h"

namespace Work {
int Step(int x) { return x + 1; }
}  // namespace Work
