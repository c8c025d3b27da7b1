// Floating point, bit-exact, through arguments and returns.
// See fp_suite.h for what each pattern goes through.
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "cut/fp.h"
#include "cut/fp_avx.h"
#include "fp_suite.h"
#include "test_support.h"

namespace hc {
SuiteResult RunM256d(std::size_t n);  // fp_avx_driver.cpp, -mavx
SuiteResult RunM512d(std::size_t n);  // fp_avx512_driver.cpp, -mavx512f
}  // namespace hc

namespace {

void Expect(const hc::SuiteResult& r, const char* type) {
  std::printf("[ hardcases ] %s: %lu checks, %lu failures (%zu random patterns + specials)\n",
              type, r.checks, r.failures, hc::PatternCount());
  if (hc::kX87Quiets)
    std::printf("[ hardcases ] i386/x87: a signalling NaN of float/double is quieted by "
                "x87 loads; accepted only where the unmocked call does the same\n");
  EXPECT_EQ(r.failures, 0u) << r.first;
  EXPECT_GT(r.checks, 5 * hc::PatternCount());
}

}  // namespace

TEST(HardcasesFp, Float) {
  Expect(hc::RunFpSuite<float, float>(&hc_pick_f32, "hc_pick_f32", hc_seen_a, hc_seen_b,
                                      hc::SpecialsF32(), hc::PatternCount(), 0xf32),
         "float");
}

TEST(HardcasesFp, Double) {
  Expect(hc::RunFpSuite<double, double>(&hc_pick_f64, "hc_pick_f64", hc_seen_a,
                                        hc_seen_b, hc::SpecialsF64(), hc::PatternCount(),
                                        0xf64),
         "double");
}

// x87 80-bit extended: the 10 significant bytes are compared (the rest of
// the 12/16-byte object is padding). Random patterns include unnormals and
// pseudo-NaNs, which fld/fstp of m80 pass through unchanged.
TEST(HardcasesFp, LongDouble) {
  Expect(hc::RunFpSuite<long double, long double>(&hc_pick_f80, "hc_pick_f80", hc_seen_a,
                                                  hc_seen_b, hc::SpecialsF80(),
                                                  hc::PatternCount(), 0xf80),
         "long double");
}

TEST(HardcasesFp, ComplexFloat) {
  using C = std::complex<float>;
  Expect(hc::RunFpSuite<C, float>(&hc_pick_c32, "hc_pick_c32", hc_seen_a, hc_seen_b,
                                  hc::LaneSpecials<C>(hc::SpecialsF32()),
                                  hc::PatternCount(), 0xc32),
         "std::complex<float>");
}

TEST(HardcasesFp, ComplexDouble) {
  using C = std::complex<double>;
  Expect(hc::RunFpSuite<C, double>(&hc_pick_c64, "hc_pick_c64", hc_seen_a, hc_seen_b,
                                   hc::LaneSpecials<C>(hc::SpecialsF64()),
                                   hc::PatternCount(), 0xc64),
         "std::complex<double>");
}

TEST(HardcasesFp, M128) {
  Expect(hc::RunFpSuite<__m128, float>(&hc_pick_m128, "hc_pick_m128", hc_seen_a,
                                       hc_seen_b, hc::LaneSpecials<__m128>(hc::SpecialsF32()),
                                       hc::PatternCount(), 0x128),
         "__m128");
}

TEST(HardcasesFp, M128d) {
  Expect(hc::RunFpSuite<__m128d, double>(&hc_pick_m128d, "hc_pick_m128d", hc_seen_a,
                                         hc_seen_b,
                                         hc::LaneSpecials<__m128d>(hc::SpecialsF64()),
                                         hc::PatternCount(), 0x128d),
         "__m128d");
}

TEST(HardcasesFp, M256d) {
  if (!hc::CpuHas("avx")) {
    std::printf("[ hardcases ] this CPU has no AVX: __m256d leg not run\n");
    GTEST_SKIP() << "CPU lacks AVX: __m256d not tested on this leg";
  }
  Expect(hc::RunM256d(hc::PatternCount()), "__m256d");
}

TEST(HardcasesFp, M512d) {
#if defined(__x86_64__)
  if (!hc::CpuHas("avx512f")) {
    std::printf("[ hardcases ] this CPU has no AVX-512F: __m512d leg not run\n");
    GTEST_SKIP() << "CPU lacks AVX-512F: __m512d not tested on this leg";
  }
  Expect(hc::RunM512d(hc::PatternCount()), "__m512d");
#else
  // i386: the thunk keeps ymm0-2, not zmm0-2, so registering a function
  // that takes __m512d by value must be refused (never a clobbered upper
  // half). Only registered, never called: this leg's CPU (qemu) has no
  // AVX-512. Declared with GCC's own vector type, mangled as __m512d.
  typedef double V8d __attribute__((vector_size(64)));
  V8d hc_pick_m512d(V8d, V8d, int);
  MockItNow::Mocker mocker;
  const std::string m = mockitnow_test::UsageMessage([] { REGISTER(hc_pick_m512d); });
  std::printf("[ hardcases ] __m512d on i386: %s\n", m.c_str());
  EXPECT_TRUE(mockitnow_test::Contains(m, "cannot mock hc_pick_m512d")) << m;
  EXPECT_TRUE(mockitnow_test::Contains(m, "64-byte vector")) << m;
  EXPECT_TRUE(mockitnow_test::Contains(m, "zmm")) << m;
#endif
}

// Matching semantics the suite relies on, spelled out: a NaN matches only
// the same NaN bits; +0 and -0 compare equal (operator== semantics).
TEST(HardcasesFp, NanPayloadIsPartOfTheMatch) {
  const std::vector<double> s = hc::SpecialsF64();
  const double q1 = s[15], q2 = s[16];  // two quiet NaNs, different payloads
  ASSERT_TRUE(std::isnan(q1) && std::isnan(q2));
  mockitnow_test::CollectFailures failures;
  {
    MockItNow::Mocker mocker;
    REGISTER(hc_pick_f64);
    RECORD { EXPECT_RETURN(hc_pick_f64(q1, 1.0, 0), 2.0); }
    REPLAY { hc_pick_f64(q2, 1.0, 0); }
  }
  EXPECT_TRUE(failures.Has(MockItNow::Failure::Kind::kWrongArguments)) << failures.All();
}

TEST(HardcasesFp, SignedZerosMatchEachOther) {
  MockItNow::Mocker mocker;
  REGISTER(hc_pick_f64);
  RECORD { EXPECT_RETURN(hc_pick_f64(0.0, 1.0, 0), -0.0); }
  REPLAY {
    double r = hc_pick_f64(-0.0, 1.0, 0);
    EXPECT_TRUE(std::signbit(r));  // the mocked -0.0 arrives with its sign
  }
}
