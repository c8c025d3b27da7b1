// The __vectorcall code under test (cut/vectorcall.h).
#include "cut/vectorcall.h"

namespace Vc {

__m128 MOCKITNOW_TEST_VECTORCALL Blend(double a, __m128 b, int c, float d, __m128 e, double f) {
  const float s = static_cast<float>(a + c + d + f);
  return _mm_mul_ps(_mm_add_ps(b, e), _mm_set1_ps(s));
}

float MOCKITNOW_TEST_VECTORCALL SumPair(Pair p, double k) {
  alignas(16) float l[4];
  _mm_store_ps(l, _mm_add_ps(p.x, p.y));
  return static_cast<float>((l[0] + l[1] + l[2] + l[3]) * k);
}

double MOCKITNOW_TEST_VECTORCALL Mixer::Mix(__m128 v, double w) const {
  return _mm_cvtss_f32(v) * gain_ + w;
}

}  // namespace Vc
