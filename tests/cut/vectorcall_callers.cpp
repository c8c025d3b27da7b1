// Callers of the __vectorcall code under test, in a file of their own: they
// call through the convention as real code would.
#include "cut/vectorcall.h"

namespace Vc {

__m128 BlendTwice(double a, __m128 b, int c, float d, __m128 e, double f) {
  const __m128 r = Blend(a, b, c, d, e, f);
  return _mm_add_ps(r, r);
}

float SumPairPlusOne(Pair p, double k) { return SumPair(p, k) + 1.0f; }

double MixFrom(const Mixer& m, __m128 v, double w) { return m.Mix(v, w); }

}  // namespace Vc
