// __vectorcall on Windows x64 (clang; gcc has no such convention): the thunk
// keeps xmm4 and xmm5, which the default convention never uses for
// arguments, and the typed mock is declared __vectorcall too, so a mock,
// call-through and recorded matching see every argument bit for bit, and
// the caller gets the mock's vector result in xmm0.
#include <cstring>

#include "cut/vectorcall.h"
#include "test_support.h"

namespace {

bool Same(__m128 a, __m128 b) { return std::memcmp(&a, &b, sizeof a) == 0; }
__m128 V(float a, float b, float c, float d) { return _mm_setr_ps(a, b, c, d); }

// The real Blend, computed here, for call-through's expected result.
__m128 RealBlend(double a, __m128 b, int c, float d, __m128 e, double f) {
  return _mm_mul_ps(_mm_add_ps(b, e), _mm_set1_ps(static_cast<float>(a + c + d + f)));
}

}  // namespace

TEST(Vectorcall, TheMockSeesArgumentsInXmm0ToXmm5) {
  MockItNow::Mocker mocker;
  double seen_a = 0, seen_f = 0;
  int seen_c = 0;
  float seen_d = 0;
  __m128 seen_b = _mm_setzero_ps(), seen_e = _mm_setzero_ps();
  REGISTER(Vc::Blend).DefaultInvoke([&](double a, __m128 b, int c, float d, __m128 e, double f) {
    seen_a = a, seen_b = b, seen_c = c, seen_d = d, seen_e = e, seen_f = f;
    return V(-1.0f, -2.0f, -3.0f, -4.0f);
  });
  const __m128 b = V(1.5f, 2.5f, 3.5f, 4.5f), e = V(-0.0f, 1e-38f, 7.0f, 1e38f);
  const __m128 r = Vc::BlendTwice(0.125, b, 42, 3.25f, e, -6.5);
  EXPECT_EQ(seen_a, 0.125);
  EXPECT_TRUE(Same(seen_b, b));
  EXPECT_EQ(seen_c, 42);
  EXPECT_EQ(seen_d, 3.25f);
  EXPECT_TRUE(Same(seen_e, e));  // xmm4
  EXPECT_EQ(seen_f, -6.5);       // xmm5
  EXPECT_TRUE(Same(r, V(-2.0f, -4.0f, -6.0f, -8.0f)));  // the mock's result, doubled
}

TEST(Vectorcall, RecordedArgumentsMatchAndCallThroughRunsTheBody) {
  MockItNow::Mocker mocker;
  REGISTER(Vc::Blend);
  const __m128 b = V(1.0f, 2.0f, 3.0f, 4.0f), e = V(0.5f, 0.25f, 0.125f, 8.0f);
  RECORD {
    EXPECT_RETURN(Vc::Blend(1.0, b, 2, 3.0f, e, 4.0), V(9.0f, 9.0f, 9.0f, 9.0f));
    EXPECT_CALL_THROUGH(Vc::Blend(0.5, e, -1, 0.25f, b, 0.25));
  }
  REPLAY {
    EXPECT_TRUE(Same(Vc::BlendTwice(1.0, b, 2, 3.0f, e, 4.0), V(18.0f, 18.0f, 18.0f, 18.0f)));
    const __m128 real = RealBlend(0.5, e, -1, 0.25f, b, 0.25);
    EXPECT_TRUE(Same(Vc::BlendTwice(0.5, e, -1, 0.25f, b, 0.25), _mm_add_ps(real, real)));
  }
}

TEST(Vectorcall, AHomogeneousVectorAggregateArrivesInRegisters) {
  MockItNow::Mocker mocker;
  Vc::Pair seen{_mm_setzero_ps(), _mm_setzero_ps()};
  double seen_k = 0;
  REGISTER(Vc::SumPair).DefaultInvoke([&](Vc::Pair p, double k) {
    seen = p, seen_k = k;
    return 100.0f;
  });
  const Vc::Pair p{V(1, 2, 3, 4), V(10, 20, 30, 40)};
  EXPECT_EQ(Vc::SumPairPlusOne(p, 0.5), 101.0f);
  EXPECT_TRUE(Same(seen.x, p.x));
  EXPECT_TRUE(Same(seen.y, p.y));
  EXPECT_EQ(seen_k, 0.5);
}

TEST(Vectorcall, AMemberFunction) {
  MockItNow::Mocker mocker;
  REGISTER(Vc::Mixer::Mix);
  const Vc::Mixer m(2.0f);
  const __m128 v = V(3.0f, 0, 0, 0);
  RECORD {
    EXPECT_RETURN(m.Mix(v, 1.0), 77.0);
    EXPECT_CALL_THROUGH(m.Mix(v, 0.5));
  }
  REPLAY {
    EXPECT_EQ(Vc::MixFrom(m, v, 1.0), 77.0);
    EXPECT_EQ(Vc::MixFrom(m, v, 0.5), 6.5);  // the real body: 3 * 2 + 0.5
  }
}

TEST(Vectorcall, AnArgumentThatDiffersIsReportedByPosition) {
  mockitnow_test::CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Vc::Blend);
    const __m128 b = V(1, 2, 3, 4);
    RECORD { EXPECT_RETURN(Vc::Blend(1.0, b, 2, 3.0f, b, 4.0), b); }
    REPLAY { Vc::BlendTwice(1.0, b, 2, 3.0f, V(1, 2, 3, 5), 4.0); }  // e differs (xmm4)
  }
  ASSERT_FALSE(c.failures.empty());
  EXPECT_EQ(c.failures[0].kind, MockItNow::Failure::Kind::kWrongArguments) << c.All();
  EXPECT_TRUE(mockitnow_test::Contains(c.failures[0].message, "Mismatch: argument 4 is"))
      << c.All();
}
