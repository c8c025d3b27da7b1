// Instrumented, -mavx512f: __m512d in zmm registers.
#include "cut/fp_avx.h"

#include <cstring>

#include "cut/fp.h"

__m512d hc_pick_m512d(__m512d a, __m512d b, int sel) {
  std::memcpy(hc_seen_a, &a, sizeof a);
  std::memcpy(hc_seen_b, &b, sizeof b);
  return sel ? b : a;
}
