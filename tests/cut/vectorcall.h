// Code under test for test_vectorcall (Windows x64, clang): functions
// declared __vectorcall, the Microsoft convention that passes vector and
// floating-point arguments in xmm0-5 by position (the default x64
// convention stops at xmm3) and a homogeneous vector aggregate in
// registers. What engine math libraries (DirectXMath's XM_CALLCONV) use.
#ifndef MOCKITNOW_TESTS_CUT_VECTORCALL_H_
#define MOCKITNOW_TESTS_CUT_VECTORCALL_H_

#include <immintrin.h>

#define MOCKITNOW_TEST_VECTORCALL __attribute__((vectorcall))

namespace Vc {
// Six arguments in xmm0..xmm5 (c in r8): b + e scaled by a + c + d + f.
__m128 MOCKITNOW_TEST_VECTORCALL Blend(double a, __m128 b, int c, float d, __m128 e, double f);
// A homogeneous vector aggregate, passed in xmm registers: sum of lanes * k.
struct Pair {
  __m128 x, y;
};
float MOCKITNOW_TEST_VECTORCALL SumPair(Pair p, double k);

class Mixer {
 public:
  explicit Mixer(float gain) : gain_(gain) {}
  // lane 0 of v * gain + w
  double MOCKITNOW_TEST_VECTORCALL Mix(__m128 v, double w) const;

 private:
  float gain_;
};

// cut/vectorcall_callers.cpp: callers in another file.
__m128 BlendTwice(double a, __m128 b, int c, float d, __m128 e, double f);  // 2 * Blend(...)
float SumPairPlusOne(Pair p, double k);                                     // SumPair + 1
double MixFrom(const Mixer& m, __m128 v, double w);                         // m.Mix(v, w)
}  // namespace Vc

#endif  // MOCKITNOW_TESTS_CUT_VECTORCALL_H_
