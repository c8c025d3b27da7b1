// The bit-exact floating-point suite, one template for every type.
//
// For a function `T Pick(T a, T b, int sel)` of the code under test (it copies
// `a` and `b` with memcpy into hc_seen_a / hc_seen_b and returns one of them)
// every pattern goes through:
//   1. RECORD/REPLAY: EXPECT_RETURN(Pick(a, b, s), r) is recorded, the same
//      call is replayed: the recorded arguments must match (bitwise for NaNs)
//      and the mocked return must arrive bit for bit;
//   2. a spy (call-through): the real body must see the caller's bits, the
//      real return must come back, and the spy must have kept the bits;
//   3. the direct API, Invoke(): the mock sees the caller's bits and its
//      return arrives bit for bit.
// Everything is compared with the unmocked call (what the real function saw
// and returned for the same inputs), so where hardware changes a value (x87
// loads quiet signalling NaNs of float/double on i386) MockItNow must do no
// worse than the real call.
//
// No Google Test in here: the AVX / AVX-512 drivers include this file.
#ifndef MOCKITNOW_TESTS_HARDCASES_FP_SUITE_H_
#define MOCKITNOW_TESTS_HARDCASES_FP_SUITE_H_

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <MockItNow/MockItNow.h>

#include "hc_support.h"

namespace hc {

// i386 keeps float/double in x87 registers: a load of a signalling NaN
// quiets it (sets the top mantissa bit). The real call does the same, so a
// quieted sNaN is accepted there, and only there.
#if defined(__i386__) && !defined(__SSE2_MATH__)
inline constexpr bool kX87Quiets = true;
#else
inline constexpr bool kX87Quiets = false;
#endif

template <class Lane>
void QuietLane(unsigned char* p) {
  if constexpr (sizeof(Lane) == 4) {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    if ((v & 0x7f800000u) == 0x7f800000u && (v & 0x007fffffu)) v |= 0x00400000u;
    std::memcpy(p, &v, 4);
  } else if constexpr (sizeof(Lane) == 8) {
    std::uint64_t v;
    std::memcpy(&v, p, 8);
    if ((v & 0x7ff0000000000000ull) == 0x7ff0000000000000ull &&
        (v & 0x000fffffffffffffull))
      v |= 0x0008000000000000ull;
    std::memcpy(p, &v, 8);
  }
}

// Lane: the scalar type inside T (float for std::complex<float> and __m128).
template <class T, class Lane>
bool Ok(const T& actual, const T& expected) {
  if (SameBits(actual, expected)) return true;
  if constexpr (kX87Quiets && sizeof(Lane) <= 8) {
    // Equal up to the quiet bit of NaN lanes: either side may have passed
    // through an x87 register (MockItNow's copy sometimes keeps the sNaN
    // the real call's load quiets, which is no worse).
    T q = expected, p = actual;
    auto* b = reinterpret_cast<unsigned char*>(&q);
    auto* c = reinterpret_cast<unsigned char*>(&p);
    for (std::size_t i = 0; i + sizeof(Lane) <= sizeof(T); i += sizeof(Lane)) {
      QuietLane<Lane>(b + i);
      QuietLane<Lane>(c + i);
    }
    return SameBits(p, q);
  }
  return false;
}

// Scalar specials: signed zeros, subnormals, infinities, quiet NaNs with
// payloads, signalling NaNs, extremes.
inline std::vector<float> SpecialsF32() {
  const std::uint32_t bits[] = {
      0x00000000, 0x80000000, 0x00000001, 0x80000001, 0x007fffff, 0x00400000,
      0x807fffff, 0x00800000, 0x7f7fffff, 0xff7fffff, 0x3f800000, 0xbf800000,
      0x7f800000, 0xff800000,                          // +-inf
      0x7fc00000, 0xffc00000, 0x7fc00001, 0x7fd2b4c1,  // quiet NaNs, payloads
      0xfff00abc, 0x7fffffff,
      0x7f800001, 0x7fa00000, 0xff812345, 0x7fbfffff,  // signalling NaNs
  };
  std::vector<float> v;
  for (std::uint32_t b : bits) {
    float f;
    std::memcpy(&f, &b, 4);
    v.push_back(f);
  }
  return v;
}

inline std::vector<double> SpecialsF64() {
  const std::uint64_t bits[] = {
      0x0000000000000000ull, 0x8000000000000000ull, 0x0000000000000001ull,
      0x8000000000000001ull, 0x000fffffffffffffull, 0x0008000000000000ull,
      0x0010000000000000ull, 0x7fefffffffffffffull, 0xffefffffffffffffull,
      0x3ff0000000000000ull, 0xbff0000000000000ull,
      0x7ff0000000000000ull, 0xfff0000000000000ull,               // +-inf
      0x7ff8000000000000ull, 0xfff8000000000000ull,               // quiet NaNs
      0x7ff8000000000001ull, 0x7ffc0ffee0c0ffeeull, 0xffffffffffffffffull,
      0x7ff0000000000001ull, 0x7ff4000000000000ull,               // signalling
      0xfff0deadbeef0001ull, 0x7ff7ffffffffffffull,
  };
  std::vector<double> v;
  for (std::uint64_t b : bits) {
    double d;
    std::memcpy(&d, &b, 8);
    v.push_back(d);
  }
  return v;
}

// x87 80-bit: {64-bit significand with explicit integer bit, sign+exponent}.
inline std::vector<long double> SpecialsF80() {
  struct P {
    std::uint64_t m;
    std::uint16_t se;
  };
  const P bits[] = {
      {0, 0x0000}, {0, 0x8000},                                  // +-0
      {1, 0x0000}, {0x7fffffffffffffffull, 0x8000},              // denormals
      {0x8000000000000000ull, 0x0000},                           // pseudo-denormal
      {0x8000000000000000ull, 0x0001}, {0xffffffffffffffffull, 0x7ffe},
      {0x8000000000000000ull, 0x3fff}, {0x8000000000000000ull, 0xbfff},
      {0x8000000000000000ull, 0x7fff}, {0x8000000000000000ull, 0xffff},  // inf
      {0xc000000000000000ull, 0x7fff}, {0xc000000000000000ull, 0xffff},  // qNaN
      {0xc000000000000001ull, 0x7fff}, {0xe123456789abcdefull, 0xffff},
      {0x8000000000000001ull, 0x7fff}, {0xa000000000000000ull, 0x7fff},  // sNaN
      {0xbfffffffffffffffull, 0xffff},
      {0x0000000000000001ull, 0x7fff},                           // pseudo-NaN
      {0x4000000000000000ull, 0x3fff},                           // unnormal
  };
  std::vector<long double> v;
  for (const P& p : bits) {
    long double x;
    std::memset(&x, 0, sizeof x);
    std::memcpy(&x, &p.m, 8);
    std::memcpy(reinterpret_cast<unsigned char*>(&x) + 8, &p.se, 2);
    v.push_back(x);
  }
  return v;
}

// Specials of a compound type from its lane's specials: every lane takes
// every special, in different combinations.
template <class T, class Lane>
std::vector<T> LaneSpecials(const std::vector<Lane>& s) {
  constexpr std::size_t kLanes = sizeof(T) / sizeof(Lane);
  std::vector<T> out;
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t stride : {std::size_t{0}, std::size_t{1}, std::size_t{5}}) {
      T v;
      std::memset(static_cast<void*>(&v), 0, sizeof v);
      for (std::size_t k = 0; k < kLanes; ++k)
        std::memcpy(reinterpret_cast<unsigned char*>(&v) + k * sizeof(Lane),
                    &s[(i + k * stride) % n], sizeof(Lane));
      out.push_back(v);
      if (kLanes == 1) break;
    }
  }
  return out;
}

template <class T>
T RandomValue(Rng& g) {
  T v;
  std::memset(static_cast<void*>(&v), 0, sizeof v);
  g.Fill(&v, SignificantBytes<T>());
  return v;
}

#define HC_CHECK(res, cond, msg)  \
  do {                            \
    ++(res).checks;               \
    if (!(cond)) (res).Fail(msg); \
  } while (0)

struct SuiteResult : Result {
  void Fail(const std::string& m) {
    if (++failures <= 5) first += m + "\n";
  }
};

template <class T, class Lane>
SuiteResult RunFpSuite(T (*fn)(T, T, int), const char* name, const void* seen_a,
                       const void* seen_b, const std::vector<T>& specials,
                       std::size_t random_count, std::uint64_t seed) {
  SuiteResult res;
  Rng rng(seed);
  const std::size_t ns = specials.size();
  const std::size_t total = ns + random_count;
  constexpr std::size_t kBatch = 4096;
  std::vector<T> a, b, r, ref_ret, ref_a, ref_b, ref_r;
  for (std::size_t base = 0; base < total; base += kBatch) {
    const std::size_t n = std::min(kBatch, total - base);
    a.resize(n), b.resize(n), r.resize(n);
    ref_ret.resize(n), ref_a.resize(n), ref_b.resize(n), ref_r.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t g = base + i;
      if (g < ns) {  // every special as a, b and return, paired differently
        a[i] = specials[g];
        b[i] = specials[(g * 7 + 3) % ns];
        r[i] = specials[(g * 3 + 1) % ns];
      } else {
        a[i] = RandomValue<T>(rng);
        b[i] = RandomValue<T>(rng);
        r[i] = RandomValue<T>(rng);
      }
    }
    auto sel = [](std::size_t i) { return static_cast<int>(i & 1); };
    auto at = [&](const char* what, std::size_t i, const T& got, const T& want) {
      return std::string(name) + " " + what + " pattern " + std::to_string(base + i) +
             ": got " + Hex(got) + ", expected " + Hex(want) + " (a=" + Hex(a[i]) +
             " b=" + Hex(b[i]) + " r=" + Hex(r[i]) + ")";
    };
    T seen;
    // The unmocked call: what the real function sees and returns.
    for (std::size_t i = 0; i < n; ++i) {
      ref_ret[i] = fn(a[i], b[i], sel(i));
      std::memcpy(&ref_a[i], seen_a, sizeof(T));
      std::memcpy(&ref_b[i], seen_b, sizeof(T));
      ref_r[i] = fn(r[i], r[i], 0);  // what returning r[i] really gives
      HC_CHECK(res, (Ok<T, Lane>(ref_ret[i], sel(i) ? b[i] : a[i])),
               at("unmocked return", i, ref_ret[i], sel(i) ? b[i] : a[i]));
    }

    // 1. RECORD / REPLAY: arguments captured and matched, return mocked.
    {
      CountingReporter rep;
      {
        MockItNow::Mocker mocker;
        mocker.Register(fn, name);
        MOCKITNOW_RECORD {
          for (std::size_t i = 0; i < n; ++i)
            MOCKITNOW_EXPECT_RETURN(fn(a[i], b[i], sel(i)), r[i]);
        }
        MOCKITNOW_REPLAY {
          for (std::size_t i = 0; i < n; ++i) {
            T got = fn(a[i], b[i], sel(i));
            HC_CHECK(res, (Ok<T, Lane>(got, ref_r[i])),
                     at("RECORD/REPLAY return", i, got, ref_r[i]));
          }
        }
      }
      res.Merge(rep, "RECORD/REPLAY");
    }

    // 2. Spy: call-through passes the bits in and out, and keeps them.
    {
      CountingReporter rep;
      {
        MockItNow::Mocker mocker;
        auto spy = mocker.MakeSpy(fn, name);
        for (std::size_t i = 0; i < n; ++i) {
          T got = fn(a[i], b[i], sel(i));
          HC_CHECK(res, (Ok<T, Lane>(got, ref_ret[i])),
                   at("call-through return", i, got, ref_ret[i]));
          std::memcpy(&seen, seen_a, sizeof(T));
          HC_CHECK(res, (Ok<T, Lane>(seen, ref_a[i])),
                   at("call-through arg a", i, seen, ref_a[i]));
          std::memcpy(&seen, seen_b, sizeof(T));
          HC_CHECK(res, (Ok<T, Lane>(seen, ref_b[i])),
                   at("call-through arg b", i, seen, ref_b[i]));
        }
        HC_CHECK(res, spy.CallCount() == n, std::string(name) + " spy count");
        for (std::size_t i = 0; i < n && i < spy.CallCount(); ++i) {
          HC_CHECK(res, (Ok<T, Lane>(spy.template Arg<0>(i), ref_a[i])),
                   at("spy arg a", i, spy.template Arg<0>(i), ref_a[i]));
          HC_CHECK(res, (Ok<T, Lane>(spy.template Arg<1>(i), ref_b[i])),
                   at("spy arg b", i, spy.template Arg<1>(i), ref_b[i]));
        }
      }
      res.Merge(rep, "spy");
    }

    // 3. Direct API: Invoke sees the arguments, its return arrives.
    {
      CountingReporter rep;
      {
        MockItNow::Mocker mocker;
        std::size_t k = 0;
        mocker.Expect(fn, name)
            .Invoke([&](const T& x, const T& y, int s) -> T {
              HC_CHECK(res, (Ok<T, Lane>(x, ref_a[k])), at("Invoke arg a", k, x, ref_a[k]));
              HC_CHECK(res, (Ok<T, Lane>(y, ref_b[k])), at("Invoke arg b", k, y, ref_b[k]));
              HC_CHECK(res, s == sel(k), std::string(name) + " Invoke sel");
              return r[k];
            })
            .AnyNumber();
        for (k = 0; k < n; ++k) {
          T got = fn(a[k], b[k], sel(k));
          HC_CHECK(res, (Ok<T, Lane>(got, ref_r[k])), at("Invoke return", k, got, ref_r[k]));
        }
      }
      res.Merge(rep, "Invoke");
    }

    // 4. EXPECT_CALL_THROUGH in RECORD, for the specials.
    if (base == 0) {
      CountingReporter rep;
      {
        MockItNow::Mocker mocker;
        mocker.Register(fn, name);
        const std::size_t m = std::min(ns, n);
        MOCKITNOW_RECORD {
          for (std::size_t i = 0; i < m; ++i)
            MOCKITNOW_EXPECT_CALL_THROUGH(fn(a[i], b[i], sel(i)));
        }
        MOCKITNOW_REPLAY {
          for (std::size_t i = 0; i < m; ++i) {
            T got = fn(a[i], b[i], sel(i));
            HC_CHECK(res, (Ok<T, Lane>(got, ref_ret[i])),
                     at("EXPECT_CALL_THROUGH return", i, got, ref_ret[i]));
            std::memcpy(&seen, seen_a, sizeof(T));
            HC_CHECK(res, (Ok<T, Lane>(seen, ref_a[i])),
                     at("EXPECT_CALL_THROUGH arg a", i, seen, ref_a[i]));
          }
        }
      }
      res.Merge(rep, "EXPECT_CALL_THROUGH");
    }
  }
  return res;
}

}  // namespace hc

#endif  // MOCKITNOW_TESTS_HARDCASES_FP_SUITE_H_
