#include "cut/threads.h"

namespace Work {
int Run(int n) {
  int s = 0;
  for (int i = 0; i < n; ++i) s += Step(i);
  return s;
}
}  // namespace Work
