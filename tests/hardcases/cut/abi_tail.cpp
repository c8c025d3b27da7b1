// Instrumented, another TU: tail calls between translation units.
#include "cut/abi.h"

namespace hcabi {
std::uint64_t g_inner_digest = 0;
int TailInner(int x) {
  g_inner_digest = Digest(x);
  return x * 10;
}
}  // namespace hcabi
