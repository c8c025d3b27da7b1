// Instrumented, -mavx: __m256d in ymm registers.
#include "cut/fp_avx.h"

#include <cstring>

#include "cut/fp.h"

__m256d hc_pick_m256d(__m256d a, __m256d b, int sel) {
  std::memcpy(hc_seen_a, &a, sizeof a);
  std::memcpy(hc_seen_b, &b, sizeof b);
  return sel ? b : a;
}
