// Callers inside the shared library, in another translation unit than the
// callees (clang does not honour semantic interposition within one TU).
#include "cut/functions.h"

namespace Shared {
int SumOfSquares(int n) {
  int s = 0;
  for (int i = 0; i < n; ++i) s += Square(i);
  return s;
}
std::string NamePlusBang(int x) { return Name(x) + "!"; }
}  // namespace Shared
