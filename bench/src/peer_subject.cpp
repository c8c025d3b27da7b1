// The free function HippoMocks patches (BM_HippoMocksFree): the same body as
// every Subject_*, uninstrumented. HippoMocks writes up to 14 bytes at its
// entry; the 16-byte alignment keeps those inside this function's slot.
#include "bench.h"

__attribute__((noinline, aligned(16))) int Subject_hippo(int x) { return x * 3 + 1; }
