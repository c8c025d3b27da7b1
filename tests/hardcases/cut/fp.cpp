// Instrumented. Arguments are copied by memcpy so the body itself never
// changes a bit; the return is one argument, unchanged.
#include "cut/fp.h"

#include <cstring>

alignas(64) unsigned char hc_seen_a[64];
alignas(64) unsigned char hc_seen_b[64];

#define HC_PICK(T, name)                          \
  T name(T a, T b, int sel) {                     \
    std::memcpy(hc_seen_a, &a, sizeof a);         \
    std::memcpy(hc_seen_b, &b, sizeof b);         \
    return sel ? b : a;                           \
  }
HC_PICK(float, hc_pick_f32)
HC_PICK(double, hc_pick_f64)
HC_PICK(long double, hc_pick_f80)
HC_PICK(std::complex<float>, hc_pick_c32)
HC_PICK(std::complex<double>, hc_pick_c64)
HC_PICK(__m128, hc_pick_m128)
HC_PICK(__m128d, hc_pick_m128d)
