// Instrumented: the variadic wrapper and tail callers; their targets are in other TUs, so at -O2 the
// call is a `jmp` after the hook and nothing is inlined.
#include "cut/abi.h"

namespace hcabi {
int TailOuter(int x) {
  g_digest = Digest(x);
  return TailInner(x + 1);  // jmp
}
S32 TailSret(int x) {
  return PassS32(S32{x, x, x, x}, S32{1, 2, 3, 4});  // jmp, sret pointer passed on
}
// The printf-like wrapper, in another TU than VSum: clang -O2 inlines VSum
// into a same-TU caller (the same-TU hazard, docs/hazards.md).
int Sum(int n, ...) {
  va_list ap;
  va_start(ap, n);
  int s = VSum(n, ap);
  va_end(ap);
  return s;
}
}  // namespace hcabi
